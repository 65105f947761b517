//! Bootstrap intervals over seeds (issue 7): for each learner and delay, a 95 %
//! percentile interval of the mean over seeds of the maximum goal reach, and of the
//! difference of that mean between each learner and the thesis' baseline
//! (delay-line NFQ). Seeds of different learners are independent runs, so the two
//! groups are resampled independently.
//!
//! For learners that run on another learner's seeds (`seeds_of`), the paired
//! differences per seed index are resampled as whole pairs instead ([`paired`]).
//!
//! Deterministic: each interval draws from its own PCG-64 stream, seeded by a hash of
//! what it is; sums run in index order.

use std::collections::BTreeMap;

use anyhow::Result;
use polars::prelude::*;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

/// Bootstrap resamples per interval.
pub const RESAMPLES: usize = 10_000;
/// The learner every other is compared with.
pub const BASELINE: &str = "nfq-delay-line";

fn rng_for(what: &str) -> Pcg64 {
    let h = blake3::hash(format!("bootstrap/{what}").as_bytes());
    Pcg64::seed_from_u64(u64::from_le_bytes(h.as_bytes()[..8].try_into().expect("8 bytes")))
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

/// Means of `RESAMPLES` resamples (with replacement, same size) of `v`.
fn resampled_means(v: &[f64], rng: &mut Pcg64) -> Vec<f64> {
    let n = v.len();
    (0..RESAMPLES)
        .map(|_| (0..n).map(|_| v[rng.random_range(0..n)]).sum::<f64>() / n as f64)
        .collect()
}

/// The 2.5 % and 97.5 % percentiles (nearest rank) of `v`.
fn interval(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(f64::total_cmp);
    let at = |q: f64| v[((q * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1];
    (at(0.025), at(0.975))
}

/// Per (learner, delay): seeds, mean of the per-seed max goal reach and its 95 %
/// bootstrap interval; and per (learner ≠ baseline, delay) the difference of the
/// means to the baseline with its interval. Needs the `per_seed` table.
pub fn bootstrap(per_seed: &DataFrame) -> Result<(DataFrame, DataFrame)> {
    let learner = per_seed.column("learner")?.str()?.clone();
    let delay = per_seed.column("delay")?.i64()?.clone();
    let value = per_seed.column("max_goal_reach_pct")?.f64()?.clone();
    let mut groups: BTreeMap<(String, i64), Vec<f64>> = BTreeMap::new();
    for i in 0..per_seed.height() {
        if let (Some(l), Some(d), Some(v)) = (learner.get(i), delay.get(i), value.get(i)) {
            groups.entry((l.to_string(), d)).or_default().push(v);
        }
    }
    let (mut ml, mut md, mut mn, mut mm, mut mlo, mut mhi) = (vec![], vec![], vec![], vec![], vec![], vec![]);
    let mut boot: BTreeMap<(String, i64), Vec<f64>> = BTreeMap::new();
    for ((l, d), v) in &groups {
        let means = resampled_means(v, &mut rng_for(&format!("{l}/{d}")));
        let (lo, hi) = interval(means.clone());
        ml.push(l.clone());
        md.push(*d);
        mn.push(v.len() as i64);
        mm.push(mean(v));
        mlo.push(lo);
        mhi.push(hi);
        boot.insert((l.clone(), *d), means);
    }
    let means = df!(
        "learner" => ml, "delay" => md, "seeds" => mn,
        "mean_max_goal_reach_pct" => mm, "ci95_low" => mlo, "ci95_high" => mhi,
    )?;
    let (mut dl, mut dd, mut dm, mut dlo, mut dhi) = (vec![], vec![], vec![], vec![], vec![]);
    for ((l, d), v) in &groups {
        let Some(base) = groups.get(&(BASELINE.to_string(), *d)) else {
            continue;
        };
        if l == BASELINE {
            continue;
        }
        let (a, b) = (&boot[&(l.clone(), *d)], &boot[&(BASELINE.to_string(), *d)]);
        let diffs: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
        let (lo, hi) = interval(diffs);
        dl.push(l.clone());
        dd.push(*d);
        dm.push(mean(v) - mean(base));
        dlo.push(lo);
        dhi.push(hi);
    }
    let diffs = df!(
        "learner" => dl, "versus" => vec![BASELINE.to_string(); dd.len()], "delay" => dd,
        "difference_pct" => dm, "ci95_low" => dlo, "ci95_high" => dhi,
    )?;
    Ok((means, diffs))
}

/// Paired differences: for each (learner, the learner whose seeds it runs on) in
/// `pairs` and each delay, the per-seed difference of the max goal reach (learner −
/// versus) over the seed indices both ran, its mean and standard deviation (ddof 1),
/// and a 95 % bootstrap interval of the mean that resamples whole pairs, so the
/// spread the two share (the same reservoir, weights and starts) cancels. Needs the
/// `per_seed` table.
pub fn paired(per_seed: &DataFrame, pairs: &[(String, String)]) -> Result<DataFrame> {
    let learner = per_seed.column("learner")?.str()?.clone();
    let delay = per_seed.column("delay")?.i64()?.clone();
    let seed = per_seed.column("seed")?.i64()?.clone();
    let value = per_seed.column("max_goal_reach_pct")?.f64()?.clone();
    let mut by: BTreeMap<(String, i64, i64), f64> = BTreeMap::new();
    for i in 0..per_seed.height() {
        if let (Some(l), Some(d), Some(s), Some(v)) = (learner.get(i), delay.get(i), seed.get(i), value.get(i)) {
            by.insert((l.to_string(), d, s), v);
        }
    }
    let mut delays: Vec<i64> = by.keys().map(|k| k.1).collect();
    delays.sort_unstable();
    delays.dedup();
    let (mut ll, mut lv, mut ld, mut ln, mut lm, mut lsd, mut llo, mut lhi) =
        (vec![], vec![], vec![], vec![], vec![], vec![], vec![], vec![]);
    for (l, versus) in pairs {
        for &d in &delays {
            let diffs: Vec<f64> = by
                .range((l.clone(), d, i64::MIN)..=(l.clone(), d, i64::MAX))
                .filter_map(|((_, _, s), v)| by.get(&(versus.clone(), d, *s)).map(|w| v - w))
                .collect();
            if diffs.is_empty() {
                continue;
            }
            let m = mean(&diffs);
            let sd = if diffs.len() > 1 {
                (diffs.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (diffs.len() - 1) as f64).sqrt()
            } else {
                f64::NAN
            };
            let (lo, hi) = interval(resampled_means(
                &diffs,
                &mut rng_for(&format!("paired/{l}/{versus}/{d}")),
            ));
            ll.push(l.clone());
            lv.push(versus.clone());
            ld.push(d);
            ln.push(diffs.len() as i64);
            lm.push(m);
            lsd.push(sd);
            llo.push(lo);
            lhi.push(hi);
        }
    }
    Ok(df!(
        "learner" => ll, "versus" => lv, "delay" => ld, "pairs" => ln,
        "mean_difference_pct" => lm, "std_difference_pct" => lsd, "ci95_low" => llo, "ci95_high" => lhi,
    )?)
}

/// The search strategies side by side: for each strategy other than `versus`, over
/// the delays both searched, the per-delay difference of the final incumbents' losses
/// (strategy − versus; negative = the strategy found the better configuration), its
/// mean with a 95 % bootstrap interval that resamples whole delays, and how many
/// delays each side won. Needs the `best_per_delay` table (strategy, delay, loss).
///
/// An incumbent's loss is the search's own estimate on the seeds it ran, so both
/// sides are optimistic; they are equally so, since both strategies share the budget
/// and the intensification.
pub fn strategies(best: &DataFrame, versus: &str) -> Result<DataFrame> {
    let strategy = best.column("strategy")?.str()?.clone();
    let delay = best.column("delay")?.i64()?.clone();
    let loss = best.column("loss")?.f64()?.clone();
    let mut by: BTreeMap<(String, i64), f64> = BTreeMap::new();
    for i in 0..best.height() {
        if let (Some(s), Some(d), Some(l)) = (strategy.get(i), delay.get(i), loss.get(i)) {
            by.insert((s.to_string(), d), l);
        }
    }
    let names: std::collections::BTreeSet<String> = by.keys().map(|k| k.0.clone()).collect();
    let (mut sn, mut sv, mut sd, mut sm, mut slo, mut shi, mut sw, mut sl, mut st) =
        (vec![], vec![], vec![], vec![], vec![], vec![], vec![], vec![], vec![]);
    for name in names.iter().filter(|n| n.as_str() != versus) {
        let diffs: Vec<f64> = by
            .iter()
            .filter(|((s, _), _)| s == name)
            .filter_map(|((_, d), l)| by.get(&(versus.to_string(), *d)).map(|w| l - w))
            .collect();
        if diffs.is_empty() {
            continue;
        }
        let (lo, hi) = interval(resampled_means(
            &diffs,
            &mut rng_for(&format!("strategies/{name}/{versus}")),
        ));
        sn.push(name.clone());
        sv.push(versus.to_string());
        sd.push(diffs.len() as i64);
        sm.push(mean(&diffs));
        slo.push(lo);
        shi.push(hi);
        sw.push(diffs.iter().filter(|&&x| x < 0.0).count() as i64);
        sl.push(diffs.iter().filter(|&&x| x > 0.0).count() as i64);
        st.push(diffs.iter().filter(|&&x| x == 0.0).count() as i64);
    }
    Ok(df!(
        "strategy" => sn, "versus" => sv, "delays" => sd, "mean_loss_difference" => sm,
        "ci95_low" => slo, "ci95_high" => shi, "better" => sw, "worse" => sl, "equal" => st,
    )?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paired_differences_cancel_what_the_pair_shares() {
        // Seeds differ wildly (0 … 90) but the f64 twin is always 2 points better: the
        // paired interval is exactly [2, 2], where an unpaired one would span tens.
        let l = |n: &str| vec![n.to_string(); 4];
        let df = df!(
            "learner" => [l("a-f32"), l("a-f64")].concat(),
            "delay" => vec![1i64; 8],
            "seed" => [0i64, 1, 2, 3, 0, 1, 2, 3],
            "max_goal_reach_pct" => [0.0, 30.0, 60.0, 90.0, 2.0, 32.0, 62.0, 92.0],
        )
        .unwrap();
        let t = paired(&df, &[("a-f64".into(), "a-f32".into())]).unwrap();
        assert_eq!(t.height(), 1);
        let f = |c: &str| t.column(c).unwrap().f64().unwrap().get(0).unwrap();
        assert_eq!(
            (f("mean_difference_pct"), f("ci95_low"), f("ci95_high")),
            (2.0, 2.0, 2.0)
        );
        assert_eq!(f("std_difference_pct"), 0.0);
        assert_eq!(t.column("pairs").unwrap().i64().unwrap().get(0), Some(4));
        // A learner without its twin at some seed pairs only the seeds both ran.
        let short = df.slice(0, 7);
        let t = paired(&short, &[("a-f64".into(), "a-f32".into())]).unwrap();
        assert_eq!(t.column("pairs").unwrap().i64().unwrap().get(0), Some(3));
    }

    #[test]
    fn interval_of_a_known_spread_and_of_a_constant() {
        // 10 seeds, values 0..9: the mean is 4.5 and the bootstrap 95 % interval of
        // the mean is about ±1.8 (σ/√n = 2.87/3.16 = 0.91, times 1.96).
        let v: Vec<f64> = (0..10).map(f64::from).collect();
        let (lo, hi) = interval(resampled_means(&v, &mut rng_for("t")));
        assert!((lo - 2.7).abs() < 0.4 && (hi - 6.3).abs() < 0.4, "{lo} {hi}");
        let c = vec![7.0; 5];
        assert_eq!(interval(resampled_means(&c, &mut rng_for("c"))), (7.0, 7.0));
    }

    #[test]
    fn differences_to_the_baseline_are_computed_per_delay() {
        let df = df!(
            "learner" => ["esfq", "esfq", "nfq-delay-line", "nfq-delay-line"].map(String::from).to_vec(),
            "delay" => [1i64, 1, 1, 1],
            "max_goal_reach_pct" => [50.0, 60.0, 10.0, 20.0],
        )
        .unwrap();
        let (means, diffs) = bootstrap(&df).unwrap();
        assert_eq!(means.height(), 2);
        let d = diffs.column("difference_pct").unwrap().f64().unwrap().get(0).unwrap();
        assert_eq!(d, 40.0);
        let lo = diffs.column("ci95_low").unwrap().f64().unwrap().get(0).unwrap();
        let hi = diffs.column("ci95_high").unwrap().f64().unwrap().get(0).unwrap();
        assert!((30.0..=40.0).contains(&lo) && (40.0..=50.0).contains(&hi), "{lo} {hi}");
        // Deterministic.
        let (_, again) = bootstrap(&df).unwrap();
        assert!(diffs.equals(&again));
    }

    #[test]
    fn strategies_are_compared_delay_by_delay() {
        // smac beats random by 2 at delays 1 and 2 and loses by 1 at delay 3.
        let df = df!(
            "strategy" => ["smac", "random", "smac", "random", "smac", "random"].map(String::from).to_vec(),
            "delay" => [1i64, 1, 2, 2, 3, 3],
            "loss" => [90.0, 92.0, 80.0, 82.0, 71.0, 70.0],
        )
        .unwrap();
        let t = strategies(&df, "random").unwrap();
        assert_eq!(t.height(), 1);
        let f = |c: &str| t.column(c).unwrap().f64().unwrap().get(0).unwrap();
        let i = |c: &str| t.column(c).unwrap().i64().unwrap().get(0).unwrap();
        assert_eq!(f("mean_loss_difference"), -1.0);
        assert!(f("ci95_low") >= -2.0 && f("ci95_high") <= 1.0 && f("ci95_low") < f("ci95_high"));
        assert_eq!((i("delays"), i("better"), i("worse"), i("equal")), (3, 2, 1, 0));
        // A delay only one strategy searched is not compared.
        let t = strategies(&df.slice(0, 5), "random").unwrap();
        assert_eq!(t.column("delays").unwrap().i64().unwrap().get(0), Some(2));
    }
}
