//! The intervals of [`super`] as plain functions of value lists, for tables built
//! outside this module (the ablation). Each draws from its own stream, named by the
//! caller after what it is, so that the same data always gives the same interval.

use super::{PERCENT, PERCENT_DIFFERENCE, RESAMPLES, difference_interval, mean_interval, replicates, rng_for};

/// The 95 % studentised interval of the mean of the shares `v` [%].
pub(crate) fn mean_ci(v: &[f64], what: &str) -> (f64, f64) {
    let reps = replicates(v, &mut rng_for(what), RESAMPLES);
    mean_interval(v, &reps, PERCENT)
}

/// The 95 % studentised interval of the mean of the paired differences `d` [points],
/// resampling whole pairs.
pub(crate) fn paired_ci(d: &[f64], what: &str) -> (f64, f64) {
    let reps = replicates(d, &mut rng_for(what), RESAMPLES);
    mean_interval(d, &reps, PERCENT_DIFFERENCE)
}

/// The 95 % studentised interval of mean(a) − mean(b) [points], a and b independent
/// samples, each resampled on its own.
pub(crate) fn difference_ci(a: &[f64], b: &[f64], what: &str) -> (f64, f64) {
    let ra = replicates(a, &mut rng_for(&format!("{what}/a")), RESAMPLES);
    let rb = replicates(b, &mut rng_for(&format!("{what}/b")), RESAMPLES);
    difference_interval(a, b, &ra, &rb, PERCENT_DIFFERENCE)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_intervals_bracket_their_means_and_are_reproducible() {
        let a = [10.0, 30.0, 20.0, 50.0, 40.0];
        let b = [5.0, 6.0, 7.0, 8.0, 9.0];
        let (lo, hi) = mean_ci(&a, "t/a");
        assert!(lo < 30.0 && 30.0 < hi && lo >= 10.0 && hi <= 50.0, "{lo} {hi}");
        assert_eq!(mean_ci(&a, "t/a"), (lo, hi));
        let (lo, hi) = difference_ci(&a, &b, "t/ab");
        assert!(lo < 23.0 && 23.0 < hi, "{lo} {hi}");
        let d: Vec<f64> = a.iter().zip(&b).map(|(x, y)| x - y).collect();
        let (lo, hi) = paired_ci(&d, "t/d");
        assert!(lo < 23.0 && 23.0 < hi, "{lo} {hi}");
    }
}
