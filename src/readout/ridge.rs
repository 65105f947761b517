//! Ridge-regression readout (thesis §4.4.1): one linear model per discrete action,
//! each fitted on the patterns where that action was taken,
//! w_a = (Φ_aᵀΦ_a + βI)⁻¹ Φ_aᵀ y_a, solved by Cholesky factorisation (faer,
//! single-threaded, so a fit is the same bits whatever else runs).

use faer::linalg::matmul::matmul;
use faer::linalg::solvers::Solve;
use faer::{Accum, ColRef, Mat, MatRef, Par, Side};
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

/// Readouts at least this wide (features, without the bias) solve in the dual while an
/// action has fewer patterns than weights: a large reservoir sees a few hundred
/// patterns, so its w × w normal equations (5 001² at N = 5 000) are mostly a rank
/// deficit, while the n × n kernel system of the same ridge problem is small. Narrower
/// readouts keep the primal path exactly as before, so their cells keep their numbers.
pub const DUAL_FROM: usize = 256;

/// What a ridge readout keeps of one action's patterns between fits.
#[derive(Debug, Clone)]
enum Normal {
    /// ΦₐᵀΦₐ (w × w, the bias column included), without β: the primal normal equations.
    Primal(Mat<f64>),
    /// ΦₐΦₐᵀ (n × n, over the features only): the kernel matrix of the dual, where the
    /// unpenalised bias enters as the constraint Σ α = 0.
    Dual(Mat<f64>),
}

/// A fitted (or zero-initialised) ridge readout.
#[derive(Debug, Clone)]
pub struct Ridge {
    params: RidgeParams,
    features: usize,
    /// Row-major `actions × (features + bias)`.
    weights: Vec<f64>,
    actions: usize,
    /// Per action, its normal matrix over the first `seen` patterns, and how many of
    /// them took that action.
    normal: Vec<Normal>,
    count: Vec<usize>,
    seen: usize,
    /// The last pattern the normal matrices hold, to notice a batch that was not grown.
    last_seen: (usize, usize),
    /// The width from which the dual is used ([`DUAL_FROM`]; lower in tests).
    dual_from: usize,
    /// Scratch: the rows of one action.
    block: Vec<f64>,
}

impl Ridge {
    /// All-zero weights: every action has Q = 0 until the first fit.
    pub fn new(params: RidgeParams, features: usize, actions: usize) -> Self {
        let width = features + params.bias as usize;
        let mut ridge = Ridge {
            params,
            features,
            weights: vec![0.0; actions * width],
            actions,
            normal: Vec::new(),
            count: vec![0; actions],
            seen: 0,
            last_seen: (0, 0),
            dual_from: DUAL_FROM,
            block: Vec::new(),
        };
        ridge.forget();
        ridge
    }

    /// Whether this readout is wide enough for the dual.
    fn wide(&self) -> bool {
        self.features >= self.dual_from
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
    ///
    /// Fitted Q iteration only ever appends patterns, and a pattern's feature row never
    /// changes once recorded; only the targets move. So the normal matrices are kept
    /// between calls and only the patterns added since the last call enter them
    /// (O(new · w²) instead of O(all · w²) for ΦₐᵀΦₐ, O(new · n · w) for ΦₐΦₐᵀ); the
    /// right-hand side and the solve are redone each time. A call whose pattern list
    /// does not extend the previous one (shorter, or another last-seen pattern) starts
    /// afresh; [`Ridge::forget`] does so explicitly, for a caller that rewrites rows.
    ///
    /// A readout of at least [`DUAL_FROM`] features solves action a in the dual while
    /// it has fewer patterns nₐ than weights w: (ΦₐΦₐᵀ + βI) α + b 1 = y, Σ α = 0, then
    /// w = Φₐᵀα and the bias b, the same minimiser as the primal (to rounding) at
    /// O(nₐ³ + nₐ w) instead of O(w³). Once nₐ reaches w it turns to the primal for good.
    pub fn fit(&mut self, rows: &[f64], patterns: &[(usize, usize)], targets: &[f64]) -> Result<()> {
        let (f, w) = (self.features, self.width());
        let extends = self.seen <= patterns.len() && (self.seen == 0 || patterns[self.seen - 1] == self.last_seen);
        if !extends || self.normal.is_empty() {
            self.forget();
        }
        let fresh = &patterns[self.seen..];
        // Per action, every pattern's row index and target, in pattern order.
        let mut members: Vec<Vec<usize>> = vec![Vec::new(); self.actions];
        let mut ys: Vec<Vec<f64>> = vec![Vec::new(); self.actions];
        for (&(r, a), &t) in patterns.iter().zip(targets) {
            members[a].push(r);
            ys[a].push(t);
        }
        let mut primal = vec![false; self.actions];
        for a in 0..self.actions {
            let (old, n) = (self.count[a], members[a].len());
            if let Normal::Dual(_) = self.normal[a] {
                if n < w {
                    self.grow_kernel(a, rows, &members[a], old);
                    continue;
                }
                // Too many patterns for the dual: the primal from all of them, from now on.
                self.normal[a] = Normal::Primal(Mat::zeros(w, w));
                self.gram_add(a, rows, members[a].iter().copied());
            } else {
                // ΦₐᵀΦₐ += (new rows of action a)ᵀ(new rows of action a).
                self.gram_add(a, rows, fresh.iter().filter(|p| p.1 == a).map(|p| p.0));
            }
            primal[a] = true;
        }
        self.count = members.iter().map(Vec::len).collect();
        self.seen = patterns.len();
        if let Some(&p) = patterns.last() {
            self.last_seen = p;
        }
        // Φₐᵀy over every pattern, in pattern order (targets change every iteration).
        let mut rhs = vec![0.0; self.actions * w];
        for (&(r, a), &t) in patterns.iter().zip(targets) {
            if !primal[a] {
                continue;
            }
            let y = &mut rhs[a * w..(a + 1) * w];
            for (yj, &x) in y.iter_mut().zip(&rows[r * f..(r + 1) * f]) {
                *yj += x * t;
            }
            if self.params.bias {
                y[f] += t;
            }
        }
        for a in 0..self.actions {
            if self.count[a] == 0 {
                self.weights[a * w..(a + 1) * w].fill(0.0);
                continue;
            }
            let beta = self.params.regularization;
            let refused = || Error::LinearAlgebra(format!("ridge Gram matrix of action {a} is not positive definite"));
            match &self.normal[a] {
                Normal::Primal(gram) => {
                    // G = ΦᵀΦ + βI' (I' leaves the bias unpenalised).
                    let mut g = gram.clone();
                    for j in 0..f {
                        g[(j, j)] += beta;
                    }
                    let chol = g.llt(Side::Lower).map_err(|_| refused())?;
                    let x = chol.solve(ColRef::from_slice(&rhs[a * w..(a + 1) * w]));
                    for (c, v) in self.weights[a * w..(a + 1) * w].iter_mut().zip(x.iter()) {
                        *c = *v;
                    }
                }
                Normal::Dual(kernel) => {
                    let n = kernel.nrows();
                    let mut k = kernel.clone();
                    for i in 0..n {
                        k[(i, i)] += beta;
                    }
                    let chol = k.llt(Side::Lower).map_err(|_| refused())?;
                    let mut alpha = chol.solve(ColRef::from_slice(&ys[a]));
                    let mut bias = 0.0;
                    if self.params.bias {
                        // b = 1ᵀA⁻¹y / 1ᵀA⁻¹1, α = A⁻¹(y − b 1): the constraint Σ α = 0.
                        let ones = vec![1.0; n];
                        let a1 = chol.solve(ColRef::from_slice(&ones));
                        bias = alpha.iter().sum::<f64>() / a1.iter().sum::<f64>();
                        for (x, o) in alpha.iter_mut().zip(a1.iter()) {
                            *x -= bias * o;
                        }
                    }
                    self.gather(rows, members[a].iter().copied(), false);
                    let phi = MatRef::from_row_major_slice(&self.block, n, f);
                    let coef = &mut self.weights[a * w..(a + 1) * w];
                    let out = faer::ColMut::from_slice_mut(&mut coef[..f]);
                    matmul(
                        out.as_mat_mut(),
                        Accum::Replace,
                        phi.transpose(),
                        alpha.as_mat(),
                        1.0,
                        Par::Seq,
                    );
                    if self.params.bias {
                        coef[f] = bias;
                    }
                }
            }
        }
        Ok(())
    }

    /// Copy `members`' feature rows into the scratch block, with the bias column if
    /// `with_bias` (and the readout has one).
    fn gather(&mut self, rows: &[f64], members: impl IntoIterator<Item = usize>, with_bias: bool) {
        let f = self.features;
        self.block.clear();
        for r in members {
            self.block.extend_from_slice(&rows[r * f..(r + 1) * f]);
            if with_bias && self.params.bias {
                self.block.push(1.0);
            }
        }
    }

    /// ΦₐᵀΦₐ += ΦᵀΦ over the rows `members` (the bias column included).
    fn gram_add(&mut self, a: usize, rows: &[f64], members: impl Iterator<Item = usize>) {
        let w = self.width();
        self.gather(rows, members, true);
        let k = self.block.len() / w;
        if let (true, Normal::Primal(gram)) = (k > 0, &mut self.normal[a]) {
            let phi = MatRef::from_row_major_slice(&self.block, k, w);
            matmul(gram.as_mut(), Accum::Add, phi.transpose(), phi, 1.0, Par::Seq);
        }
    }

    /// Extend action a's kernel matrix from its first `old` patterns to all `members`:
    /// the new rows against every row, mirrored into the upper triangle.
    fn grow_kernel(&mut self, a: usize, rows: &[f64], members: &[usize], old: usize) {
        let (f, n) = (self.features, members.len());
        if n == old {
            return;
        }
        self.gather(rows, members.iter().copied(), false);
        let phi = MatRef::from_row_major_slice(&self.block, n, f);
        let Normal::Dual(kernel) = &mut self.normal[a] else {
            unreachable!("grow_kernel on a primal action")
        };
        let mut grown = Mat::zeros(n, n);
        grown.as_mut().submatrix_mut(0, 0, old, old).copy_from(kernel.as_ref());
        matmul(
            grown.as_mut().submatrix_mut(old, 0, n - old, n),
            Accum::Replace,
            phi.subrows(old, n - old),
            phi.transpose(),
            1.0,
            Par::Seq,
        );
        for i in old..n {
            for j in 0..i {
                grown[(j, i)] = grown[(i, j)];
            }
        }
        *kernel = grown;
    }

    /// Drop the accumulated normal matrices: the next [`Ridge::fit`] builds them from
    /// every pattern it is given.
    pub fn forget(&mut self) {
        let w = self.width();
        let wide = self.wide();
        self.normal = (0..self.actions)
            .map(|_| {
                if wide {
                    Normal::Dual(Mat::zeros(0, 0))
                } else {
                    Normal::Primal(Mat::zeros(w, w))
                }
            })
            .collect();
        self.count = vec![0; self.actions];
        self.seen = 0;
        self.last_seen = (0, 0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    /// Rows and patterns of a small synthetic batch, appended episode by episode.
    fn batch(episodes: usize) -> (Vec<f64>, Vec<(usize, usize)>, Vec<f64>) {
        let (f, per) = (3, 7);
        let mut rows = Vec::new();
        let mut patterns = Vec::new();
        let mut targets = Vec::new();
        for e in 0..episodes {
            for t in 0..per {
                let i = e * per + t;
                let x = i as f64;
                rows.extend([(0.3 * x).sin(), (0.7 * x + 1.0).cos(), 0.01 * x]);
                patterns.push((rows.len() / f - 1, (i * 5 + e) % 2));
                targets.push((0.11 * x).sin() + 0.5);
            }
        }
        (rows, patterns, targets)
    }

    #[test]
    fn growing_the_batch_gives_the_fit_of_the_whole_batch() {
        // Fitted Q iteration's use: the batch grows, the targets of old patterns change.
        let (rows, patterns, targets) = batch(6);
        let mut grown = Ridge::new(RidgeParams::default(), 3, 2);
        for e in 1..=6 {
            let n = e * 7;
            let moved: Vec<f64> = targets[..n].iter().map(|t| t * e as f64).collect();
            grown.fit(&rows[..n * 3], &patterns[..n], &moved).unwrap();
        }
        let moved: Vec<f64> = targets.iter().map(|t| t * 6.0).collect();
        let mut whole = Ridge::new(RidgeParams::default(), 3, 2);
        whole.fit(&rows, &patterns, &moved).unwrap();
        for (g, w) in grown.all_weights().iter().zip(whole.all_weights()) {
            assert!((g - w).abs() < 1e-10 * w.abs().max(1.0), "{g} vs {w}");
        }
    }

    /// `episodes` episodes of 5 patterns of `f` features, deterministic and irregular.
    fn wide_batch(f: usize, episodes: usize) -> (Vec<f64>, Vec<(usize, usize)>, Vec<f64>) {
        let mut rows = Vec::new();
        let mut patterns = Vec::new();
        let mut targets = Vec::new();
        for i in 0..episodes * 5 {
            rows.extend((0..f).map(|j| ((i * 31 + j * 17) as f64 * 0.37).sin() * 0.5 + 0.5));
            patterns.push((i, (i * i + i / 3) % 2));
            targets.push(((i as f64) * 0.23).cos() + 1.5);
        }
        (rows, patterns, targets)
    }

    /// A ridge readout that takes the dual from `dual_from` features.
    fn ridge_from(params: RidgeParams, f: usize, dual_from: usize) -> Ridge {
        let mut r = Ridge::new(params, f, 2);
        r.dual_from = dual_from;
        r.forget();
        r
    }

    fn assert_close(got: &[f64], want: &[f64], tol: f64) {
        for (j, (g, w)) in got.iter().zip(want).enumerate() {
            assert!((g - w).abs() <= tol * w.abs().max(1.0), "weight {j}: {g} vs {w}");
        }
    }

    #[test]
    fn the_dual_solves_the_same_ridge_problem_as_the_primal() {
        let f = 40;
        for bias in [true, false] {
            for regularization in [1e-3, 1.0, 100.0] {
                let params = RidgeParams { regularization, bias };
                // 3 episodes: 15 patterns, 7 or 8 per action, against 40 (41) weights.
                let (rows, patterns, targets) = wide_batch(f, 3);
                let mut dual = ridge_from(params.clone(), f, 8);
                let mut primal = ridge_from(params, f, usize::MAX);
                dual.fit(&rows, &patterns, &targets).unwrap();
                primal.fit(&rows, &patterns, &targets).unwrap();
                assert!(matches!(dual.normal[0], Normal::Dual(_)));
                assert!(matches!(primal.normal[0], Normal::Primal(_)));
                assert_close(dual.all_weights(), primal.all_weights(), 1e-8);
                // And the Q-values the policy reads.
                let (mut qd, mut qp) = (vec![0.0; 30], vec![0.0; 30]);
                dual.q_values(&rows[..15 * f], &mut qd);
                primal.q_values(&rows[..15 * f], &mut qp);
                assert_close(&qd, &qp, 1e-9);
            }
        }
    }

    #[test]
    fn a_wide_readout_grows_its_kernel_then_turns_primal_with_the_same_fit() {
        // 12 features: an action turns primal once it has 13 patterns (with the bias).
        let f = 12;
        let (rows, patterns, targets) = wide_batch(f, 8);
        let mut grown = ridge_from(RidgeParams::default(), f, 8);
        for e in 1..=8 {
            let n = e * 5;
            let moved: Vec<f64> = targets[..n].iter().map(|t| t * e as f64).collect();
            grown.fit(&rows[..n * f], &patterns[..n], &moved).unwrap();
            let mut scratch = ridge_from(RidgeParams::default(), f, usize::MAX);
            scratch.fit(&rows[..n * f], &patterns[..n], &moved).unwrap();
            assert_close(grown.all_weights(), scratch.all_weights(), 1e-8);
            for a in 0..2 {
                let na = patterns[..n].iter().filter(|p| p.1 == a).count();
                match &grown.normal[a] {
                    Normal::Dual(k) => assert!(na < 13 && k.nrows() == na, "episode {e}, action {a}"),
                    Normal::Primal(_) => assert!(na >= 13, "episode {e}, action {a}"),
                }
            }
        }
        assert!(grown.normal.iter().all(|n| matches!(n, Normal::Primal(_))));
        // Below DUAL_FROM nothing is dual: the narrow readouts keep the primal path.
        assert!(!Ridge::new(RidgeParams::default(), DUAL_FROM - 1, 2).wide());
        assert!(Ridge::new(RidgeParams::default(), DUAL_FROM, 2).wide());
    }

    #[test]
    fn a_batch_that_does_not_extend_the_last_one_is_fitted_from_scratch() {
        let (rows, patterns, targets) = batch(4);
        let mut r = Ridge::new(RidgeParams::default(), 3, 2);
        r.fit(&rows, &patterns, &targets).unwrap();
        // Another, shorter batch: the first 10 patterns with their actions swapped.
        let other: Vec<(usize, usize)> = patterns[..10].iter().map(|&(row, a)| (row, 1 - a)).collect();
        r.fit(&rows, &other, &targets[..10]).unwrap();
        let mut fresh = Ridge::new(RidgeParams::default(), 3, 2);
        fresh.fit(&rows, &other, &targets[..10]).unwrap();
        assert_eq!(r.all_weights(), fresh.all_weights());
        // Same length, another last pattern.
        let mut swapped = patterns.clone();
        let last = swapped.len() - 1;
        swapped[last].1 = 1 - swapped[last].1;
        r.fit(&rows, &patterns, &targets).unwrap();
        r.fit(&rows, &swapped, &targets).unwrap();
        let mut fresh = Ridge::new(RidgeParams::default(), 3, 2);
        fresh.fit(&rows, &swapped, &targets).unwrap();
        assert_eq!(r.all_weights(), fresh.all_weights());
    }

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
