//! Linear decoding of a signal from features: the ridge readout reservoir computing
//! uses to ask what a state holds (memory capacity, task probes), not a learner.
//!
//! The bias is left out of the penalty (features and targets are centred on the
//! training rows, and the bias is the training mean), so that a decodable signal with
//! an offset, such as a logistic unit's 0.5, costs nothing to shift.

use nalgebra::{DMatrix, DVector};

use crate::{Error, Result};

/// A fitted linear decoder: ŷ = bias + w·x for each of several targets.
#[derive(Debug, Clone)]
pub struct Decoder {
    /// Feature means of the training rows.
    mean_x: DVector<f64>,
    /// Target means of the training rows (the biases).
    mean_y: DVector<f64>,
    /// Weights, features × targets.
    w: DMatrix<f64>,
}

impl Decoder {
    /// Fit every target column of `y` (rows × targets) on `x` (rows × features) by ridge
    /// regression with penalty `ridge` ≥ 0 on the weights only.
    pub fn fit(x: &DMatrix<f64>, y: &DMatrix<f64>, ridge: f64) -> Result<Decoder> {
        if x.nrows() != y.nrows() {
            return Err(Error::Dimension {
                what: "decoder target rows".into(),
                expected: x.nrows(),
                actual: y.nrows(),
            });
        }
        if x.nrows() < 2 {
            return Err(Error::invalid("decoder rows", x.nrows(), "at least 2"));
        }
        if !(ridge >= 0.0 && ridge.is_finite()) {
            return Err(Error::invalid("ridge", ridge, "a finite number ≥ 0"));
        }
        let mean_x = x.row_mean().transpose();
        let mean_y = y.row_mean().transpose();
        let mut xc = x.clone();
        for mut r in xc.row_iter_mut() {
            r -= mean_x.transpose();
        }
        let mut yc = y.clone();
        for mut r in yc.row_iter_mut() {
            r -= mean_y.transpose();
        }
        let mut gram = xc.transpose() * &xc;
        // A tiny floor keeps the system positive definite when ridge = 0 and a
        // feature is constant (a masked unit); it moves no decodable signal.
        let floor = 1e-12 * gram.diagonal().max().max(1.0);
        for i in 0..gram.nrows() {
            gram[(i, i)] += ridge + floor;
        }
        let xty = xc.transpose() * &yc;
        let chol = gram
            .cholesky()
            .ok_or_else(|| Error::invalid("decoder Gram matrix", "not positive definite", "finite features"))?;
        Ok(Decoder {
            mean_x,
            mean_y,
            w: chol.solve(&xty),
        })
    }

    /// Predictions for the rows of `x`, rows × targets.
    pub fn predict(&self, x: &DMatrix<f64>) -> DMatrix<f64> {
        let mut xc = x.clone();
        for mut r in xc.row_iter_mut() {
            r -= self.mean_x.transpose();
        }
        let mut out = xc * &self.w;
        for mut r in out.row_iter_mut() {
            r += self.mean_y.transpose();
        }
        out
    }
}

/// Squared Pearson correlation of two equally long series (Jaeger's MC_k); 0 when
/// either is constant, as a constant prediction carries nothing of the target.
pub fn squared_correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len()) as f64;
    if n < 2.0 {
        return 0.0;
    }
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma) * (x - ma);
        sbb += (y - mb) * (y - mb);
    }
    if saa <= 0.0 || sbb <= 0.0 {
        0.0
    } else {
        (sab * sab) / (saa * sbb)
    }
}

/// Coefficient of determination of predictions `p` for targets `y`: 1 − SSE/SST,
/// which, unlike the squared correlation, also charges a biased or mis-scaled
/// prediction, and is negative for one worse than the target's mean. NaN for a
/// constant target.
pub fn r_squared(y: &[f64], p: &[f64]) -> f64 {
    let n = y.len() as f64;
    let m = y.iter().sum::<f64>() / n;
    let sst: f64 = y.iter().map(|v| (v - m) * (v - m)).sum();
    let sse: f64 = y.iter().zip(p).map(|(v, q)| (v - q) * (v - q)).sum();
    if sst <= 0.0 { f64::NAN } else { 1.0 - sse / sst }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_affine_signal_is_decoded_exactly_and_its_offset_is_not_penalised() {
        // y = 3 + 2·x0 − x1, decoded with a large penalty: centring leaves the bias free,
        // so only the slopes shrink, not the offset.
        let rows = 50;
        let x = DMatrix::from_fn(rows, 2, |i, j| ((i * (j + 3)) % 7) as f64 - 3.0 + 0.1 * j as f64);
        let y = DMatrix::from_fn(rows, 1, |i, _| 3.0 + 2.0 * x[(i, 0)] - x[(i, 1)]);
        let d = Decoder::fit(&x, &y, 0.0).unwrap();
        let p = d.predict(&x);
        for i in 0..rows {
            assert!((p[(i, 0)] - y[(i, 0)]).abs() < 1e-9);
        }
        let col = |m: &DMatrix<f64>| m.column(0).iter().copied().collect::<Vec<_>>();
        assert!((r_squared(&col(&y), &col(&p)) - 1.0).abs() < 1e-12);
        let shrunk = Decoder::fit(&x, &y, 1e6).unwrap().predict(&x);
        let mean_p: f64 = col(&shrunk).iter().sum::<f64>() / rows as f64;
        let mean_y: f64 = col(&y).iter().sum::<f64>() / rows as f64;
        assert!((mean_p - mean_y).abs() < 1e-9, "{mean_p} {mean_y}");
    }

    #[test]
    fn correlation_and_r2_of_known_series() {
        let a = [1.0, 2.0, 3.0, 4.0];
        assert!((squared_correlation(&a, &[2.0, 4.0, 6.0, 8.0]) - 1.0).abs() < 1e-12);
        assert!((squared_correlation(&a, &[-1.0, -2.0, -3.0, -4.0]) - 1.0).abs() < 1e-12);
        assert_eq!(squared_correlation(&a, &[5.0; 4]), 0.0);
        // The mean as prediction: R² = 0; a biased but correlated one: R² < 1.
        assert!(r_squared(&a, &[2.5; 4]).abs() < 1e-12);
        assert!(r_squared(&a, &[2.0, 3.0, 4.0, 5.0]) < 1.0);
        assert!(r_squared(&[1.0; 3], &[1.0; 3]).is_nan());
    }

    #[test]
    fn bad_shapes_and_penalties_are_errors() {
        let x = DMatrix::zeros(5, 2);
        assert!(Decoder::fit(&x, &DMatrix::zeros(4, 1), 1.0).is_err());
        assert!(Decoder::fit(&x, &DMatrix::zeros(5, 1), -1.0).is_err());
        assert!(Decoder::fit(&DMatrix::zeros(1, 2), &DMatrix::zeros(1, 1), 1.0).is_err());
    }
}
