//! Bootstrap intervals over seeds (issue 7): for each learner and delay, a 95 %
//! percentile interval of the mean over seeds of the maximum goal reach, and of the
//! difference of that mean between each learner and the thesis' baseline
//! (delay-line NFQ). Seeds of different learners are independent runs, so the two
//! groups are resampled independently.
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

#[cfg(test)]
mod tests {
    use super::*;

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
}
