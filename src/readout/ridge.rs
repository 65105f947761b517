//! Ridge-regression readout (thesis §4.4.1): one linear model per discrete action,
//! each fitted on the patterns where that action was taken,
//! w_a = (Φ_aᵀΦ_a + βI)⁻¹ Φ_aᵀ y_a, solved by Cholesky factorisation.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::linalg::{View, gemm};

/// Ridge parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RidgeParams {
    /// Regularisation coefficient β > 0 (Table 5.1 searches [1e−3, 1e3]). Default 1.
    pub regularization: f64,
    /// Append a constant feature 1 (a bias, not penalised by β). Default true: Q-values
    /// sit far from 0 (≈ 0.01/(1 − γ)), which an unbiased linear map of reservoir states
    /// near 0.5 can only reach through large weights.
    pub bias: bool,
}

impl Default for RidgeParams {
    fn default() -> Self {
        RidgeParams {
            regularization: 1.0,
            bias: true,
        }
    }
}

impl RidgeParams {
    pub(crate) fn validate(&self) -> Result<()> {
        if !(self.regularization.is_finite() && self.regularization > 0.0) {
            return Err(Error::invalid(
                "readout.regularization",
                self.regularization,
                "a finite number > 0",
            ));
        }
        Ok(())
    }
}

/// A fitted (or zero-initialised) ridge readout.
#[derive(Debug, Clone)]
pub struct Ridge {
    params: RidgeParams,
    features: usize,
    /// Row-major `actions × (features + bias)`.
    weights: Vec<f64>,
    actions: usize,
}

impl Ridge {
    /// All-zero weights: every action has Q = 0 until the first fit.
    pub fn new(params: RidgeParams, features: usize, actions: usize) -> Self {
        let width = features + params.bias as usize;
        Ridge {
            params,
            features,
            weights: vec![0.0; actions * width],
            actions,
        }
    }

    fn width(&self) -> usize {
        self.features + self.params.bias as usize
    }

    /// The weights of action `a`, the bias last.
    pub fn weights(&self, a: usize) -> &[f64] {
        let w = self.width();
        &self.weights[a * w..(a + 1) * w]
    }

    /// Every action's weights, row-major `actions × (features + bias)`: the whole
    /// fitted model.
    pub fn all_weights(&self) -> &[f64] {
        &self.weights
    }

    /// Replace the whole model by `weights` (as [`Ridge::all_weights`] returns them).
    pub fn set_all_weights(&mut self, weights: &[f64]) -> Result<()> {
        if weights.len() != self.weights.len() {
            return Err(crate::error::Error::invalid(
                "readout weights",
                weights.len(),
                &format!("{} numbers (actions × (features + bias))", self.weights.len()),
            ));
        }
        self.weights.copy_from_slice(weights);
        Ok(())
    }

    /// Q-values of row-major `batch × features` into row-major `batch × actions`.
    pub fn q_values(&self, features: &[f64], out: &mut [f64]) {
        let f = self.features;
        let batch = features.len() / f;
        let w = self.width();
        let weights = View::row_major(&self.weights, self.actions, w);
        let lin = View {
            data: weights.data,
            rows: f,
            cols: self.actions,
            rs: 1,
            cs: w,
        };
        gemm(
            1.0,
            View::row_major(features, batch, f),
            lin,
            0.0,
            &mut out[..batch * self.actions],
        );
        if self.params.bias {
            for row in out[..batch * self.actions].chunks_exact_mut(self.actions) {
                for (a, q) in row.iter_mut().enumerate() {
                    *q += self.weights[a * w + f];
                }
            }
        }
    }

    /// Fit every action's model on its patterns. `rows` is row-major `R × features`,
    /// pattern i uses row `patterns[i].0` and action `patterns[i].1`. An action with no
    /// pattern keeps weights 0.
    pub fn fit(&mut self, rows: &[f64], patterns: &[(usize, usize)], targets: &[f64]) -> Result<()> {
        let (f, w) = (self.features, self.width());
        for a in 0..self.actions {
            let mine: Vec<usize> = (0..patterns.len()).filter(|&i| patterns[i].1 == a).collect();
            let coef = &mut self.weights[a * w..(a + 1) * w];
            if mine.is_empty() {
                coef.fill(0.0);
                continue;
            }
            let mut phi = vec![0.0; mine.len() * w];
            let mut y = DVector::zeros(w);
            for (k, &i) in mine.iter().enumerate() {
                let r = patterns[i].0;
                let dst = &mut phi[k * w..(k + 1) * w];
                dst[..f].copy_from_slice(&rows[r * f..(r + 1) * f]);
                if self.params.bias {
                    dst[f] = 1.0;
                }
                for (yj, &x) in y.iter_mut().zip(dst.iter()) {
                    *yj += x * targets[i];
                }
            }
            // G = ΦᵀΦ + βI' (I' leaves the bias unpenalised). G is symmetric; the
            // product fills it row-major, which is also its column-major layout.
            let mut gram = vec![0.0; w * w];
            let phi_v = View::row_major(&phi, mine.len(), w);
            gemm(1.0, phi_v.t(), phi_v, 0.0, &mut gram);
            let mut g = DMatrix::from_vec(w, w, gram);
            for j in 0..f {
                g[(j, j)] += self.params.regularization;
            }
            let chol = g.cholesky().ok_or_else(|| {
                Error::LinearAlgebra(format!("ridge Gram matrix of action {a} is not positive definite"))
            })?;
            coef.copy_from_slice(chol.solve(&y).as_slice());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ridge_matches_the_normal_equations() {
        // 6 patterns, 2 features, 2 actions; reference solution by LU on the same
        // normal equations, written out independently.
        let rows = [0.1, 0.5, 0.9, -0.2, 0.4, 0.4, -0.7, 0.3, 0.2, 0.8, 0.6, -0.1];
        let patterns = [(0, 0), (1, 1), (2, 0), (3, 1), (4, 0), (5, 1)];
        let targets = [1.0, 0.5, 0.2, 0.9, -0.3, 0.1];
        let beta = 0.7;
        let mut ridge = Ridge::new(
            RidgeParams {
                regularization: beta,
                bias: true,
            },
            2,
            2,
        );
        ridge.fit(&rows, &patterns, &targets).unwrap();
        for a in 0..2 {
            let idx: Vec<usize> = (0..6).filter(|&i| patterns[i].1 == a).collect();
            let x = DMatrix::from_fn(idx.len(), 3, |k, j| if j < 2 { rows[idx[k] * 2 + j] } else { 1.0 });
            let y = DVector::from_iterator(idx.len(), idx.iter().map(|&i| targets[i]));
            let mut lhs = x.transpose() * &x;
            lhs[(0, 0)] += beta;
            lhs[(1, 1)] += beta;
            let want = lhs.lu().solve(&(x.transpose() * y)).unwrap();
            for j in 0..3 {
                assert!((ridge.weights(a)[j] - want[j]).abs() < 1e-12, "action {a} weight {j}");
            }
        }
        let mut q = [0.0; 2];
        ridge.q_values(&rows[0..2], &mut q);
        let w0 = ridge.weights(0);
        assert!((q[0] - (w0[0] * 0.1 + w0[1] * 0.5 + w0[2])).abs() < 1e-14);
    }

    #[test]
    fn action_without_patterns_keeps_zero_weights() {
        let mut ridge = Ridge::new(RidgeParams::default(), 1, 2);
        ridge.fit(&[1.0, 2.0], &[(0, 0), (1, 0)], &[1.0, 2.0]).unwrap();
        assert!(ridge.weights(1).iter().all(|w| *w == 0.0));
        assert!(ridge.weights(0).iter().any(|w| *w != 0.0));
    }

    #[test]
    fn non_positive_regularization_is_rejected_by_name() {
        let e = RidgeParams {
            regularization: 0.0,
            bias: true,
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert!(e.contains("readout.regularization"), "{e}");
    }
}
