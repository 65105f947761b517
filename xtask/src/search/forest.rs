//! The surrogate of the model-based search: a random forest over the unit-cube
//! coordinates (the `randomforest` crate grows the trees), whose mean over trees
//! predicts a point's loss and whose spread over trees is the uncertainty, as in
//! SMAC (Hutter et al. 2011). Expected improvement turns the two into the
//! acquisition value.

use std::num::NonZeroUsize;

use anyhow::{Result, anyhow};
use randomforest::criterion::Mse;
use randomforest::table::{ColumnType, TableBuilder};
use randomforest::{RandomForestRegressor, RandomForestRegressorOptions};

/// A fitted forest.
pub struct Forest {
    rf: RandomForestRegressor,
}

/// The smallest predictive spread: keeps EI finite and positive where all trees agree.
const MIN_STD: f64 = 1e-6;

impl Forest {
    /// Fit `trees` trees to points `x` (rows in [0, 1]^d) and losses `y`; every tree
    /// sees a bootstrap sample and 5/6 of the coordinates per split (SMAC's
    /// default ratio). `categorical[c]` marks coordinates split one value against
    /// the rest. Deterministic in `seed`.
    pub fn fit(x: &[Vec<f64>], y: &[f64], categorical: &[bool], trees: usize, seed: u64) -> Result<Forest> {
        let mut tb = TableBuilder::new();
        let types: Vec<ColumnType> = categorical
            .iter()
            .map(|&c| {
                if c {
                    ColumnType::Categorical
                } else {
                    ColumnType::Numerical
                }
            })
            .collect();
        tb.set_feature_column_types(&types)
            .map_err(|e| anyhow!("surrogate columns: {e:?}"))?;
        for (row, &v) in x.iter().zip(y) {
            // Categorical coordinates go in as their value index, so equal values
            // compare equal exactly.
            let enc: Vec<f64> = row
                .iter()
                .zip(categorical)
                .map(|(&u, &c)| if c { (u * 1000.0).round() } else { u })
                .collect();
            tb.add_row(&enc, v).map_err(|e| anyhow!("surrogate row: {e:?}"))?;
        }
        let table = tb.build().map_err(|e| anyhow!("surrogate table: {e:?}"))?;
        let d = categorical.len().max(1);
        let features = (d * 5).div_ceil(6).max(1);
        let rf = RandomForestRegressorOptions::new()
            .seed(seed)
            .trees(NonZeroUsize::new(trees.max(1)).expect("≥ 1"))
            .max_features(NonZeroUsize::new(features).expect("≥ 1"))
            .fit(Mse, table);
        Ok(Forest { rf })
    }

    /// Mean and standard deviation over the trees of the predicted loss at `u`.
    pub fn predict(&self, u: &[f64], categorical: &[bool]) -> (f64, f64) {
        let enc: Vec<f64> = u
            .iter()
            .zip(categorical)
            .map(|(&u, &c)| if c { (u * 1000.0).round() } else { u })
            .collect();
        let preds: Vec<f64> = self.rf.predict_individuals(&enc).collect();
        let n = preds.len().max(1) as f64;
        let mean = preds.iter().sum::<f64>() / n;
        let var = preds.iter().map(|p| (p - mean) * (p - mean)).sum::<f64>() / n;
        (mean, var.sqrt().max(MIN_STD))
    }
}

/// Expected improvement below `best` of a normal prediction (mean, std), for a
/// loss to be minimised.
pub fn expected_improvement(best: f64, mean: f64, std: f64) -> f64 {
    let z = (best - mean) / std;
    (best - mean) * normal_cdf(z) + std * normal_pdf(z)
}

fn normal_pdf(z: f64) -> f64 {
    (-0.5 * z * z).exp() / (std::f64::consts::TAU).sqrt()
}

/// Φ(z) from erfc by the Numerical Recipes rational Chebyshev fit (relative error
/// below 1.2·10⁻⁷ everywhere): std has no erf, and EI needs no more.
fn normal_cdf(z: f64) -> f64 {
    0.5 * erfc(-z / std::f64::consts::SQRT_2)
}

fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98 + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    let r = t * poly.exp();
    if x >= 0.0 { r } else { 2.0 - r }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_cdf_matches_known_values() {
        for (z, p) in [
            (0.0, 0.5),
            (1.0, 0.841_344_746),
            (-1.96, 0.024_997_895),
            (3.0, 0.998_650_102),
        ] {
            assert!((normal_cdf(z) - p).abs() < 1e-6, "Φ({z}) = {} vs {p}", normal_cdf(z));
        }
    }

    #[test]
    fn expected_improvement_prefers_low_mean_and_high_spread() {
        let best = 10.0;
        assert!(expected_improvement(best, 8.0, 1.0) > expected_improvement(best, 9.0, 1.0));
        assert!(expected_improvement(best, 11.0, 3.0) > expected_improvement(best, 11.0, 1.0));
        assert!(expected_improvement(best, 30.0, 1.0) < 1e-12);
    }

    #[test]
    fn forest_fits_a_step_and_is_deterministic_in_its_seed() {
        let x: Vec<Vec<f64>> = (0..40).map(|i| vec![i as f64 / 40.0, 0.5]).collect();
        let y: Vec<f64> = x.iter().map(|r| if r[0] < 0.5 { 1.0 } else { 5.0 }).collect();
        let f = Forest::fit(&x, &y, &[false, false], 20, 7).unwrap();
        let (lo, _) = f.predict(&[0.1, 0.5], &[false, false]);
        let (hi, _) = f.predict(&[0.9, 0.5], &[false, false]);
        assert!(lo < 2.0 && hi > 4.0, "{lo} {hi}");
        let g = Forest::fit(&x, &y, &[false, false], 20, 7).unwrap();
        assert_eq!(
            f.predict(&[0.47, 0.2], &[false, false]),
            g.predict(&[0.47, 0.2], &[false, false])
        );
    }
}
