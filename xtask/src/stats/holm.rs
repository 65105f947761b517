//! Multiplicity: one-sided studentised-bootstrap p-values of a mean effect, and Holm's
//! step-down adjustment over a family of them, for rules that read many (factor,
//! delay) effects at once and must not let one in by the chance of having looked at
//! many (the working reading, `crate::paper::working`).
//!
//! The p-value is the bootstrap-t one of the intervals in [`super`]: the share of
//! resampled studentised means at or beyond the data's own, (m − shift)/se, with the
//! usual +1 in numerator and denominator so that it is never 0. Holm (1979) controls the
//! family-wise error at α for any dependence between the tests, and rejects everything
//! Bonferroni does and more.

use super::{RESAMPLES, mean, replicates, rng_for, standard_error, studentised};

/// One-sided p-value of H0: E[v] ≤ `shift` against E[v] > `shift`, from [`RESAMPLES`]
/// bootstrap-t replicates of `v` drawn from the stream named `what`. Values without
/// spread decide by their mean alone: the smallest p a resampling can give if it lies
/// above `shift`, 1 otherwise; no values, 1.
pub(crate) fn p_above(v: &[f64], shift: f64, what: &str) -> f64 {
    let floor = 1.0 / (RESAMPLES as f64 + 1.0);
    if v.is_empty() {
        return 1.0;
    }
    let (m, se) = (mean(v), standard_error(v));
    if se == 0.0 {
        return if m > shift { floor } else { 1.0 };
    }
    let observed = (m - shift) / se;
    let reps = replicates(v, &mut rng_for(what), RESAMPLES);
    let beyond = reps
        .iter()
        .filter(|&&(mb, s)| studentised(mb, m, s) >= observed)
        .count();
    (beyond as f64 + 1.0) / (RESAMPLES as f64 + 1.0)
}

/// Two-sided p-value of H0: E[v] = 0, from the same kind of replicates as
/// [`p_above`]: twice the smaller tail share of the studentised means at or beyond the
/// data's own, capped at 1. Values without spread: the smallest p if their mean is
/// not 0, else 1.
pub(crate) fn p_two_sided(v: &[f64], what: &str) -> f64 {
    let floor = 1.0 / (RESAMPLES as f64 + 1.0);
    if v.is_empty() {
        return 1.0;
    }
    let (m, se) = (mean(v), standard_error(v));
    if se == 0.0 {
        return if m != 0.0 { floor } else { 1.0 };
    }
    let observed = m / se;
    let reps = replicates(v, &mut rng_for(what), RESAMPLES);
    let (mut above, mut below) = (0usize, 0usize);
    for &(mb, s) in &reps {
        let t = studentised(mb, m, s);
        above += (t >= observed) as usize;
        below += (t <= observed) as usize;
    }
    let tail = (above.min(below) as f64 + 1.0) / (RESAMPLES as f64 + 1.0);
    (2.0 * tail).min(1.0)
}

/// Holm's adjusted p-values, in the order of `p`: the i-th smallest is multiplied by
/// (m − i + 1), capped at 1, and made monotone; a test is rejected at family-wise α
/// when its adjusted p is below α. Ties keep their input order.
pub(crate) fn holm(p: &[f64]) -> Vec<f64> {
    let m = p.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| p[a].total_cmp(&p[b]).then(a.cmp(&b)));
    let mut adjusted = vec![0.0; m];
    let mut running = 0.0f64;
    for (rank, &i) in order.iter().enumerate() {
        running = running.max(((m - rank) as f64 * p[i]).min(1.0));
        adjusted[i] = running;
    }
    adjusted
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};
    use rand_pcg::Pcg64;

    use super::*;

    #[test]
    fn holm_adjusts_a_known_family() {
        let adjusted = holm(&[0.01, 0.04, 0.03, 0.005]);
        // Sorted: 0.005·4 = 0.02, 0.01·3 = 0.03, 0.03·2 = 0.06, 0.04·1 → 0.06 (monotone).
        let expected = [0.03, 0.06, 0.06, 0.02];
        for (a, e) in adjusted.iter().zip(expected) {
            assert!((a - e).abs() < 1e-12, "{adjusted:?}");
        }
        assert_eq!(holm(&[0.6, 0.7]), [1.0, 1.0]);
        assert!(holm(&[]).is_empty());
    }

    #[test]
    fn p_above_separates_clear_effects_from_none_and_respects_the_shift() {
        let clear = [12.0, 15.0, 9.0, 20.0, 14.0, 11.0, 17.0, 13.0, 10.0, 16.0];
        assert!(p_above(&clear, 0.0, "t/clear") < 0.001);
        // The same effect judged against a shift as large as itself is no effect.
        let p = p_above(&clear, 13.7, "t/shifted");
        assert!((0.3..0.7).contains(&p), "{p}");
        assert!(p_above(&clear, 30.0, "t/beyond") > 0.99);
        assert_eq!(p_above(&[3.0; 10], 0.0, "t/flat"), 1.0 / (RESAMPLES as f64 + 1.0));
        assert_eq!(p_above(&[3.0; 10], 3.0, "t/flat-at-shift"), 1.0);
        assert_eq!(p_above(&[], 0.0, "t/none"), 1.0);
    }

    #[test]
    fn the_two_sided_p_is_symmetric_in_the_sign_of_the_effect() {
        let up = [12.0, 15.0, 9.0, 20.0, 14.0, 11.0, 17.0, 13.0, 10.0, 16.0];
        let down: Vec<f64> = up.iter().map(|x| -x).collect();
        assert!(p_two_sided(&up, "t/two") < 0.002);
        assert!(p_two_sided(&down, "t/two-down") < 0.002);
        let centred: Vec<f64> = up.iter().map(|x| x - 13.7).collect();
        assert!(p_two_sided(&centred, "t/two-centred") > 0.6);
        assert_eq!(p_two_sided(&[0.0; 4], "t/zeros"), 1.0);
    }

    /// Under H0 (mean exactly at the shift) a one-sided test at 5 % must reject about
    /// 5 % of samples of 10, not the 10 % or more a too-short bootstrap gives.
    #[test]
    fn p_above_holds_its_level_with_ten_values() {
        let mut rng = Pcg64::seed_from_u64(38);
        let trials = 200;
        let mut rejected = 0;
        for k in 0..trials {
            let v: Vec<f64> = (0..10).map(|_| rng.random::<f64>() - 0.5).collect();
            if p_above(&v, 0.0, &format!("t/level/{k}")) < 0.05 {
                rejected += 1;
            }
        }
        // Binomial(200, 0.05): mean 10, sd 3.1; 22 is beyond 3.8 sd.
        assert!(rejected <= 22, "{rejected} of {trials}");
        assert!(
            rejected >= 2,
            "{rejected} of {trials}: a test that never rejects cannot fail"
        );
    }
}
