//! Bootstrap intervals over seeds: for each learner and delay, a 95 % interval of the
//! mean over seeds of the maximum goal reach, and of the difference of that mean
//! between each learner and the thesis' baseline (delay-line NFQ). Seeds of different
//! learners are independent runs, so the two groups are resampled independently.
//!
//! The intervals are studentised (bootstrap-t): each resample's mean is divided by its
//! own standard error, and the interval is x̄ − t*·se at the 97.5 % and 2.5 % points of
//! those ratios, clipped to the values the statistic can take. With 10 seeds the
//! percentile interval is too short (simulated coverage of a nominal 95 % interval:
//! 70–91 %, lowest for values piled at a floor with rare high ones, which is what a
//! learner's best test per seed looks like), and so is BCa (81–93 %); the studentised
//! interval reaches 94–97 % on exponential and uniform samples and 90 % on the
//! floor-heavy ones, where 11 % of the samples lie wholly at the floor and no interval
//! built from them can cover (unit test `intervals_hold_their_coverage_with_ten_seeds`).
//!
//! For learners that run on another learner's seeds (`seeds_of`), the paired
//! differences per seed index are resampled as whole pairs instead ([`paired`]).
//!
//! Deterministic: each interval draws from its own PCG-64 stream, seeded by a hash of
//! what it is; sums run in index order.

pub(crate) mod holm;
pub(crate) mod intervals;
mod paired;

pub use paired::{paired, sensitivity, strategies};

use std::collections::BTreeMap;

use anyhow::Result;
use polars::prelude::*;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

/// Bootstrap resamples per interval.
pub const RESAMPLES: usize = 10_000;
/// The learner every other is compared with: the thesis' baseline.
pub const BASELINE: &str = "nfq-delay-line";
/// The learners every other is compared with in `bootstrap_differences`: the thesis'
/// baseline, then augmented-state NFQ, the learner told every force in flight, which
/// the write-up compares ESFQ with behind a delay (its rows follow the baseline's).
pub const BASELINES: [&str; 2] = [BASELINE, "nfq-augmented"];

fn rng_for(what: &str) -> Pcg64 {
    let h = blake3::hash(format!("bootstrap/{what}").as_bytes());
    Pcg64::seed_from_u64(u64::from_le_bytes(h.as_bytes()[..8].try_into().expect("8 bytes")))
}

pub(crate) fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

/// The median of `v` (the mean of the middle two for an even count; NaNs sort last);
/// 0 for none. One definition for every "median seed" the write-up quotes.
pub(crate) fn median(v: &[f64]) -> f64 {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => 0.0,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

/// Sample standard deviation (ddof 1); NaN for fewer than two values.
pub(crate) fn sample_std(v: &[f64]) -> f64 {
    if v.len() < 2 {
        return f64::NAN;
    }
    let m = mean(v);
    (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt()
}

#[cfg(test)]
/// Means of `RESAMPLES` resamples (with replacement, same size) of `v`.
fn resampled_means(v: &[f64], rng: &mut Pcg64) -> Vec<f64> {
    resampled_means_of(v, rng, RESAMPLES)
}

#[cfg(test)]
/// Means of `count` resamples (with replacement, same size) of `v`.
fn resampled_means_of(v: &[f64], rng: &mut Pcg64, count: usize) -> Vec<f64> {
    let n = v.len();
    (0..count)
        .map(|_| (0..n).map(|_| v[rng.random_range(0..n)]).sum::<f64>() / n as f64)
        .collect()
}

#[cfg(test)]
/// Φ, the standard normal distribution function.
fn phi(z: f64) -> f64 {
    0.5 * libm::erfc(-z / std::f64::consts::SQRT_2)
}

#[cfg(test)]
/// Φ⁻¹ by bisection: Φ is monotone, and 200 halvings of [−40, 40] reach the
/// resolution of f64; it is called twice per interval.
fn phi_inv(p: f64) -> f64 {
    if p <= 0.0 {
        return f64::NEG_INFINITY;
    }
    if p >= 1.0 {
        return f64::INFINITY;
    }
    let (mut lo, mut hi) = (-40.0, 40.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if phi(mid) < p {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The q-quantile (nearest rank) of sorted `v`.
fn quantile(v: &[f64], q: f64) -> f64 {
    v[((q * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1]
}

#[cfg(test)]
/// The 95 % bias-corrected and accelerated (BCa) interval (Efron 1987) from the
/// bootstrap replicates `boot` of a statistic whose value on the data is `theta` and
/// whose empirical influence values are `influence` (for a mean, (x_i − x̄)/n): the
/// percentiles are moved by the replicates' median bias z₀ and by the skewness a of
/// the statistic, which the plain percentile interval ignores and which makes it
/// too short for small, skewed samples.
fn bca(mut boot: Vec<f64>, theta: f64, influence: &[f64]) -> (f64, f64) {
    boot.sort_by(f64::total_cmp);
    let b = boot.len() as f64;
    let below = boot.iter().filter(|&&x| x < theta).count() as f64;
    let equal = boot.iter().filter(|&&x| x == theta).count() as f64;
    // Ties count half; the share is kept inside (0, 1) so that z₀ stays finite.
    let share = ((below + 0.5 * equal) / b).clamp(0.5 / b, 1.0 - 0.5 / b);
    let z0 = phi_inv(share);
    let (s2, s3) = influence
        .iter()
        .fold((0.0, 0.0), |(s2, s3), l| (s2 + l * l, s3 + l * l * l));
    let a = if s2 > 0.0 { s3 / (6.0 * s2.powf(1.5)) } else { 0.0 };
    let at = |alpha: f64| {
        let z = phi_inv(alpha);
        let w = z0 + z;
        quantile(&boot, phi(z0 + w / (1.0 - a * w)))
    };
    (at(0.025), at(0.975))
}

#[cfg(test)]
/// Empirical influence values of the mean of `v`: (v_i − v̄)/n.
fn influence_of_mean(v: &[f64]) -> Vec<f64> {
    let (m, n) = (mean(v), v.len().max(1) as f64);
    v.iter().map(|x| (x - m) / n).collect()
}

#[cfg(test)]
/// The 95 % BCa interval of the mean of `v` from its resampled means.
fn bca_mean(v: &[f64], means: Vec<f64>) -> (f64, f64) {
    bca(means, mean(v), &influence_of_mean(v))
}

/// The standard error of the mean of `v` (ddof 1); 0 for fewer than two values.
fn standard_error(v: &[f64]) -> f64 {
    let n = v.len();
    if n < 2 {
        return 0.0;
    }
    let m = mean(v);
    (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1) as f64 / n as f64).sqrt()
}

/// The studentised statistic of one replicate: (estimate − theta) / se; a replicate
/// with se = 0 (every resampled value equal) is 0 where it equals theta and ±∞
/// beyond, its limit.
fn studentised(estimate: f64, theta: f64, se: f64) -> f64 {
    let d = estimate - theta;
    if se > 0.0 {
        d / se
    } else if d == 0.0 {
        0.0
    } else {
        d.signum() * f64::INFINITY
    }
}

/// The 95 % studentised (bootstrap-t) interval from the data's estimate `theta`, its
/// standard error `se` and the replicates' studentised statistics `t`.
fn bootstrap_t(theta: f64, se: f64, mut t: Vec<f64>) -> (f64, f64) {
    if se == 0.0 {
        return (theta, theta);
    }
    t.sort_by(f64::total_cmp);
    (theta - quantile(&t, 0.975) * se, theta - quantile(&t, 0.025) * se)
}

/// `count` resamples (with replacement, same size) of `v`: each one's mean and the
/// standard error of that mean.
fn replicates(v: &[f64], rng: &mut Pcg64, count: usize) -> Vec<(f64, f64)> {
    let n = v.len();
    let mut r = vec![0.0; n];
    (0..count)
        .map(|_| {
            for x in r.iter_mut() {
                *x = v[rng.random_range(0..n)];
            }
            (mean(&r), standard_error(&r))
        })
        .collect()
}

/// The 95 % studentised interval of a mean from the data `v` and its replicates,
/// clipped to `range`, the values the mean can take (a share of test starts lies in
/// [0, 100] %), and to the span of the data: a replicate whose values are all equal
/// has no spread and sends an end to infinity, which says only that the data cannot
/// bound that side, and no resample reaches beyond the data's smallest and largest
/// value.
fn mean_interval(v: &[f64], reps: &[(f64, f64)], range: (f64, f64)) -> (f64, f64) {
    let m = mean(v);
    let t = reps.iter().map(|&(mb, se)| studentised(mb, m, se)).collect();
    let (lo, hi) = bootstrap_t(m, standard_error(v), t);
    clip((lo, hi), range, span(v))
}

/// The smallest and largest value of `v`: no resampled mean leaves this span.
fn span(v: &[f64]) -> (f64, f64) {
    v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
        (lo.min(x), hi.max(x))
    })
}

/// An interval clipped to `range` (what the statistic can be) and to `reach` (what any
/// resample of the data can give: an end beyond it comes from resamples without
/// spread, not from the data).
fn clip((lo, hi): (f64, f64), range: (f64, f64), reach: (f64, f64)) -> (f64, f64) {
    let (a, b) = (range.0.max(reach.0), range.1.min(reach.1));
    (lo.clamp(a, b.max(a)), hi.clamp(a, b.max(a)))
}

/// The 95 % studentised interval of mean(a) − mean(b), a and b independent, from
/// their replicates paired by index (each resampled on its own), clipped to `range`.
fn difference_interval(a: &[f64], b: &[f64], ra: &[(f64, f64)], rb: &[(f64, f64)], range: (f64, f64)) -> (f64, f64) {
    let d = mean(a) - mean(b);
    let se = (standard_error(a).powi(2) + standard_error(b).powi(2)).sqrt();
    let t = ra
        .iter()
        .zip(rb)
        .map(|(&(ma, sa), &(mb, sb))| studentised(ma - mb, d, (sa * sa + sb * sb).sqrt()))
        .collect();
    let (lo, hi) = bootstrap_t(d, se, t);
    let ((a_lo, a_hi), (b_lo, b_hi)) = (span(a), span(b));
    clip((lo, hi), range, (a_lo - b_hi, a_hi - b_lo))
}

/// What a mean of goal reach [%] can be.
pub const PERCENT: (f64, f64) = (0.0, 100.0);
/// What a difference of two such means can be.
pub const PERCENT_DIFFERENCE: (f64, f64) = (-100.0, 100.0);

#[cfg(test)]
/// The 2.5 % and 97.5 % percentiles (nearest rank) of `v`.
fn interval(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(f64::total_cmp);
    let at = |q: f64| v[((q * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1];
    (at(0.025), at(0.975))
}

/// Per (learner, delay): seeds, mean of the per-seed max goal reach and its 95 %
/// bootstrap interval, and the same for the best episode's policy on the held-out
/// starts (null where the cells have none); and per baseline of [`BASELINES`] and
/// (learner ≠ that baseline, delay) the difference of the means to it with its
/// interval. Needs the `per_seed` table.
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
    // The best episode's policy on the held-out starts, where the cells have it.
    let mut held: BTreeMap<(String, i64), Vec<f64>> = BTreeMap::new();
    if let Ok(c) = per_seed.column("held_out_best_pct") {
        let c = c.f64()?.clone();
        for i in 0..per_seed.height() {
            if let (Some(l), Some(d), Some(v)) = (learner.get(i), delay.get(i), c.get(i)) {
                held.entry((l.to_string(), d)).or_default().push(v);
            }
        }
    }
    let (mut ml, mut md, mut mn, mut mm, mut mlo, mut mhi) = (vec![], vec![], vec![], vec![], vec![], vec![]);
    let (mut hm, mut hlo, mut hhi) = (vec![], vec![], vec![]);
    let mut boot: BTreeMap<(String, i64), Vec<(f64, f64)>> = BTreeMap::new();
    let mut held_boot: BTreeMap<(String, i64), Vec<(f64, f64)>> = BTreeMap::new();
    for ((l, d), v) in &groups {
        let reps = replicates(v, &mut rng_for(&format!("{l}/{d}")), RESAMPLES);
        let (lo, hi) = mean_interval(v, &reps, PERCENT);
        ml.push(l.clone());
        md.push(*d);
        mn.push(v.len() as i64);
        mm.push(mean(v));
        mlo.push(lo);
        mhi.push(hi);
        boot.insert((l.clone(), *d), reps);
        let h = held.get(&(l.clone(), *d)).filter(|h| h.len() == v.len());
        let (m, lo, hi) = match h {
            Some(h) => {
                let reps = replicates(h, &mut rng_for(&format!("held-out/{l}/{d}")), RESAMPLES);
                let (lo, hi) = mean_interval(h, &reps, PERCENT);
                held_boot.insert((l.clone(), *d), reps);
                (Some(mean(h)), Some(lo), Some(hi))
            }
            None => (None, None, None),
        };
        hm.push(m);
        hlo.push(lo);
        hhi.push(hi);
    }
    let means = df!(
        "learner" => ml, "delay" => md, "seeds" => mn,
        "mean_max_goal_reach_pct" => mm, "ci95_low" => mlo, "ci95_high" => mhi,
        "mean_held_out_best_pct" => hm, "held_out_ci95_low" => hlo, "held_out_ci95_high" => hhi,
    )?;
    let (mut dl, mut dv, mut dd, mut dm, mut dlo, mut dhi) = (vec![], vec![], vec![], vec![], vec![], vec![]);
    let (mut hdm, mut hdlo, mut hdhi) = (vec![], vec![], vec![]);
    for baseline in BASELINES {
        for ((l, d), v) in &groups {
            let Some(base) = groups.get(&(baseline.to_string(), *d)) else {
                continue;
            };
            if l == baseline {
                continue;
            }
            let (ra, rb) = (&boot[&(l.clone(), *d)], &boot[&(baseline.to_string(), *d)]);
            let (lo, hi) = difference_interval(v, base, ra, rb, PERCENT_DIFFERENCE);
            dl.push(l.clone());
            dv.push(baseline.to_string());
            dd.push(*d);
            dm.push(mean(v) - mean(base));
            dlo.push(lo);
            dhi.push(hi);
            // The same difference for the best episodes' policies on the held-out starts,
            // from the replicates of the two held-out means (the same resamples as their
            // `bootstrap_means` intervals), where both learners have them for every seed.
            let (hk, hb) = ((l.clone(), *d), (baseline.to_string(), *d));
            match (held.get(&hk), held.get(&hb), held_boot.get(&hk), held_boot.get(&hb)) {
                (Some(h), Some(hbase), Some(ra), Some(rb)) => {
                    let (lo, hi) = difference_interval(h, hbase, ra, rb, PERCENT_DIFFERENCE);
                    hdm.push(Some(mean(h) - mean(hbase)));
                    hdlo.push(Some(lo));
                    hdhi.push(Some(hi));
                }
                _ => {
                    hdm.push(None);
                    hdlo.push(None);
                    hdhi.push(None);
                }
            }
        }
    }
    let diffs = df!(
        "learner" => dl, "versus" => dv, "delay" => dd,
        "difference_pct" => dm, "ci95_low" => dlo, "ci95_high" => dhi,
        "held_out_difference_pct" => hdm, "held_out_ci95_low" => hdlo, "held_out_ci95_high" => hdhi,
    )?;
    Ok((means, diffs))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An even count takes the mean of the middle two (not the upper one, which
    /// nfq-reference quoted before), an odd count the middle value, in any order.
    #[test]
    fn median_of_even_and_odd_counts() {
        assert_eq!(median(&[0.0, 94.0, 1.0, 0.5]), 0.75);
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[]), 0.0);
    }

    /// Coverage of the 95 % intervals of a mean over 10 draws, by simulation: the share
    /// of 1000 samples whose interval contains the true mean, for the percentile, the
    /// BCa and the studentised interval (2000 resamples each).
    fn coverage(draw: &dyn Fn(&mut Pcg64) -> f64, truth: f64) -> [f64; 3] {
        let mut rng = rng_for("coverage");
        let mut hits = [0usize; 3];
        let reps = 1000;
        for _ in 0..reps {
            let v: Vec<f64> = (0..10).map(|_| draw(&mut rng)).collect();
            let means = resampled_means_of(&v, &mut rng, 2000);
            let boot = replicates(&v, &mut rng, 2000);
            let unbounded = (f64::NEG_INFINITY, f64::INFINITY);
            for (k, (lo, hi)) in [
                interval(means.clone()),
                bca_mean(&v, means),
                mean_interval(&v, &boot, unbounded),
            ]
            .into_iter()
            .enumerate()
            {
                hits[k] += usize::from(lo <= truth && truth <= hi);
            }
        }
        hits.map(|h| h as f64 / reps as f64)
    }

    #[test]
    fn intervals_hold_their_coverage_with_ten_seeds() {
        // Like a learner's best test per seed: mostly at a floor, now and then far up.
        let floor = |r: &mut Pcg64| {
            let u = r.random::<f64>();
            if u < 0.8 {
                0.0
            } else if u < 0.95 {
                7.0
            } else {
                40.0
            }
        };
        let exponential = |r: &mut Pcg64| -(1.0 - r.random::<f64>()).ln();
        let uniform = |r: &mut Pcg64| r.random::<f64>();
        for (name, draw, truth) in [
            ("floor", &floor as &dyn Fn(&mut Pcg64) -> f64, 0.15 * 7.0 + 0.05 * 40.0),
            ("exponential", &exponential, 1.0),
            ("uniform", &uniform, 0.5),
        ] {
            let [percentile, bca, studentised] = coverage(draw, truth);
            eprintln!("{name}: percentile {percentile:.3}, BCa {bca:.3}, studentised {studentised:.3}");
            // 1000 samples: a coverage of 95 % is measured within about ±1.4 points. On
            // the floor-heavy data 0.8^10 = 10.7 % of the samples are all 0, a point
            // interval that cannot cover: at most about 89 % is possible there.
            let bar = if name == "floor" { 0.87 } else { 0.92 };
            assert!(studentised >= bar, "{name}: studentised covers {studentised}");
            assert!(studentised >= percentile && studentised >= bca, "{name}");
        }
        // The percentile interval, used before, under-covers the floor-heavy case badly.
        assert!(coverage(&floor, 3.05)[0] < 0.8);
    }

    #[test]
    fn the_normal_distribution_and_its_inverse_agree() {
        assert!((phi(1.959963984540054) - 0.975).abs() < 1e-12);
        assert!((phi_inv(0.025) + 1.959963984540054).abs() < 1e-9);
        assert_eq!(phi(0.0), 0.5);
    }

    #[test]
    fn studentised_intervals_are_clipped_to_what_the_statistic_can_be() {
        // Nine runs at 0 and one at 7: many resamples have no spread, so the upper end
        // is unbounded by the t ratios and stops at the largest value, 7; the lower
        // end stays at or above 0.
        let mut v = vec![0.0; 9];
        v.push(7.0);
        let reps = replicates(&v, &mut rng_for("clip"), RESAMPLES);
        let (lo, hi) = mean_interval(&v, &reps, PERCENT);
        assert!((0.0..=0.7).contains(&lo) && hi == 7.0, "{lo} {hi}");
        // A constant has the interval of a point.
        let c = vec![7.0; 5];
        assert_eq!(
            mean_interval(&c, &replicates(&c, &mut rng_for("c"), 100), PERCENT),
            (7.0, 7.0)
        );
    }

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
        // Two seeds a side: wide, but around the difference and inside what it can be.
        assert!(
            (-100.0..40.0).contains(&lo) && (40.0..=100.0).contains(&hi) && hi > lo,
            "{lo} {hi}"
        );
        // Deterministic.
        let (_, again) = bootstrap(&df).unwrap();
        assert!(diffs.equals_missing(&again));
    }

    /// Differences to augmented-state NFQ follow those to the baseline, which its
    /// presence leaves bit for bit as they were.
    #[test]
    fn differences_to_augmented_state_nfq_follow_the_baselines_unchanged() {
        let rows = |with: bool| {
            let mut l = vec!["esfq", "esfq", "nfq-delay-line", "nfq-delay-line"];
            let mut v = vec![50.0, 60.0, 10.0, 20.0];
            if with {
                l.extend(["nfq-augmented", "nfq-augmented"]);
                v.extend([70.0, 90.0]);
            }
            df!(
                "learner" => l.iter().map(|s| s.to_string()).collect::<Vec<_>>(),
                "delay" => vec![1i64; l.len()],
                "max_goal_reach_pct" => v,
            )
            .unwrap()
        };
        let (_, plain) = bootstrap(&rows(false)).unwrap();
        let (_, both) = bootstrap(&rows(true)).unwrap();
        let text = |c: &str| -> Vec<String> {
            let col = both.column(c).unwrap().str().unwrap().clone();
            (0..col.len()).map(|i| col.get(i).unwrap().to_string()).collect()
        };
        let (versus, learner) = (text("versus"), text("learner"));
        assert_eq!(
            versus,
            ["nfq-delay-line", "nfq-delay-line", "nfq-augmented", "nfq-augmented"]
        );
        assert_eq!(learner, ["esfq", "nfq-augmented", "esfq", "nfq-delay-line"]);
        let at = |df: &DataFrame, i: usize| df.column("ci95_low").unwrap().f64().unwrap().get(i);
        assert_eq!(at(&plain, 0), at(&both, 0));
        let d = both.column("difference_pct").unwrap().f64().unwrap().get(2).unwrap();
        assert_eq!(d, 55.0 - 80.0);
    }

    #[test]
    fn held_out_differences_follow_the_held_out_column_and_are_null_without_it() {
        let df = df!(
            "learner" => ["esfq", "esfq", "esfq", "nfq-delay-line", "nfq-delay-line", "nfq-delay-line"].map(String::from).to_vec(),
            "delay" => [1i64, 1, 1, 1, 1, 1],
            "max_goal_reach_pct" => [50.0, 60.0, 55.0, 10.0, 20.0, 15.0],
            "held_out_best_pct" => [5.0, 7.0, 6.0, 9.0, 11.0, 10.0],
        )
        .unwrap();
        let (_, diffs) = bootstrap(&df).unwrap();
        let col = |c: &str| diffs.column(c).unwrap().f64().unwrap().get(0);
        // On the test set ESFQ is 40 points ahead; held out it is 4 points behind.
        assert_eq!(col("difference_pct"), Some(40.0));
        assert!((col("held_out_difference_pct").unwrap() + 4.0).abs() < 1e-12);
        let (lo, hi) = (col("held_out_ci95_low").unwrap(), col("held_out_ci95_high").unwrap());
        assert!(lo < -4.0 && -4.0 < hi && hi < 40.0, "{lo} {hi}");
        // Without held-out figures the columns exist and are null.
        let plain = df.drop("held_out_best_pct").unwrap();
        let (_, diffs) = bootstrap(&plain).unwrap();
        assert_eq!(diffs.column("held_out_ci95_low").unwrap().f64().unwrap().get(0), None);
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
        assert!(f("ci95_low") < -1.0 && f("ci95_high") > -1.0 && f("ci95_low") >= -100.0 && f("ci95_high") <= 100.0);
        assert_eq!((i("delays"), i("better"), i("worse"), i("equal")), (3, 2, 1, 0));
        // A delay only one strategy searched is not compared.
        let t = strategies(&df.slice(0, 5), "random").unwrap();
        assert_eq!(t.column("delays").unwrap().i64().unwrap().get(0), Some(2));
    }
}
