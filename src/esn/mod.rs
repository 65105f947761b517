//! The echo state network that gives the Q-function its memory (thesis §4.2, §5.3.1,
//! Table 5.1; spec §3).
//!
//! With input u(t) (the scaled plant state), state x(t) of N units, leaking rate a
//! and activation f:
//!
//! ```text
//! x̃(t+1) = f(W_in·u(t+1) + W·x(t))
//! x(t+1) = (1 − a)·x(t) + a·x̃(t+1),      x(0) = 0 at every episode start
//! ```
//!
//! W_in and W are drawn once per run and never trained. W has N(0, 1) entries
//! (optionally orthogonalised first), a fraction `reservoir_sparsity` of them zeroed,
//! and is rescaled so that its largest |eigenvalue| equals `spectral_radius`: below 1
//! the state forgets its start and the input history fades at a rate set by it. As in
//! the thesis the action goes to the readout only, unless `action_feedback` (not in the
//! thesis) feeds the previous one in as one more input.

use nalgebra::DMatrix;
use rand::Rng;
use rand::seq::index;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::linalg::{View, gemm};
use crate::rng::{Stream, mix64, stream};

mod packed;
pub use packed::PACKED_FROM;
use packed::Packed;

/// Unit non-linearity of the reservoir (Table 5.1: logistic, tanh, rectifier).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Activation {
    /// 1 / (1 + e^(−z)).
    Logistic,
    /// tanh z.
    Tanh,
    /// max(0, z).
    Relu,
    /// z: a linear reservoir. Not in the thesis' search space; for the memory
    /// measurements (a shift register of identity units has a memory capacity known
    /// exactly).
    Identity,
}

impl Activation {
    /// The names accepted in configs.
    pub const NAMES: &'static str = "logistic, tanh, relu, identity";

    /// f(z).
    #[inline]
    pub fn apply(self, z: f64) -> f64 {
        match self {
            Activation::Logistic => 1.0 / (1.0 + (-z).exp()),
            Activation::Tanh => z.tanh(),
            Activation::Relu => z.max(0.0),
            Activation::Identity => z,
        }
    }
}

/// How W is drawn before masking and rescaling (Fig 5.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ReservoirInit {
    /// Entries i.i.d. N(0, 1) (Fig 5.3 left).
    #[default]
    Normal,
    /// The orthogonal factor Q of the real Schur decomposition of a N(0, 1) matrix
    /// (Fig 5.3 right): all singular values 1 before masking.
    Orthogonal,
}

/// Hyper-parameters of the reservoir (Table 5.1). Defaults: the thesis' §5.5.1
/// spectral radius and size, the middle of the successful sparsity range of Fig 5.5,
/// the activation that won 1514 of 1561 successful configurations.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ReservoirParams {
    /// Number of reservoir units N, ≥ 1. Default 20.
    pub size: usize,
    /// Target largest |eigenvalue| of W, ≥ 0. Default 0.4.
    pub spectral_radius: f64,
    /// Leaking rate a in (0, 1]: the share of the new activation mixed in per step. Default 0.5.
    pub leaking_rate: f64,
    /// Unit non-linearity. Default logistic.
    pub activation: Activation,
    /// Factor on the U[−1, 1] entries of W_in, > 0. Default 1.
    pub input_scaling: f64,
    /// Fraction of W_in entries set to zero, in [0, 1). Default 0.5.
    pub input_sparsity: f64,
    /// Fraction of W entries set to zero, in [0, 1). Default 0.5.
    pub reservoir_sparsity: f64,
    /// How W is drawn. Default normal.
    pub init: ReservoirInit,
    /// Washout ("transition steps", Table 5.1): the first `washout` states of every
    /// trajectory drive the reservoir but give no training pattern, so the readout never
    /// learns from a state that still remembers x(0) = 0. Default 10 (5 % of 200 cycles).
    pub washout: usize,
    /// Not in the thesis (its Fig 4.2 gives the action to the readout only): also feed
    /// the action chosen in the previous cycle into the reservoir, u(t) = s_t ⊕ a_{t−1}
    /// (scaled; the null action before the first choice). Under a delay the actions
    /// still in flight are what makes the state Markov; without this input the
    /// reservoir can only infer them from the states. Default false (left out of the
    /// serialised config then, so that the cache keys of earlier cells stay valid).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub action_feedback: bool,
    /// Not in the thesis (its Fig 4.2 gives the readout the reservoir state alone):
    /// the readout also sees the current scaled plant state, features x(t) ⊕ s_t, as
    /// standard echo state practice feeds the input beside the state (Lukoševičius
    /// 2012, [1; u(t); x(t)]). The reservoir then only has to add what s_t lacks, the
    /// history. Default false (left out of the serialised config then).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub state_to_readout: bool,
    /// Not in the thesis (issue 39): a factor on the fed-back action's column of W_in
    /// beside `input_scaling`, so that a search can weigh the action against the
    /// state; only with `action_feedback`. Default 1 (left out of the serialised
    /// config then, and the draw is the same: the column is scaled after it).
    #[serde(skip_serializing_if = "is_unit")]
    pub feedback_scaling: f64,
}

fn is_unit(x: &f64) -> bool {
    *x == 1.0
}

impl Default for ReservoirParams {
    fn default() -> Self {
        ReservoirParams {
            size: 20,
            spectral_radius: 0.4,
            leaking_rate: 0.5,
            activation: Activation::Logistic,
            input_scaling: 1.0,
            input_sparsity: 0.5,
            reservoir_sparsity: 0.5,
            init: ReservoirInit::Normal,
            washout: 10,
            action_feedback: false,
            state_to_readout: false,
            feedback_scaling: 1.0,
        }
    }
}

impl ReservoirParams {
    /// Check every range; the error names the field (under `memory.`) and what it accepts.
    pub fn validate(&self) -> Result<()> {
        self.validate_at("memory")
    }

    /// [`validate`](Self::validate) with the fields named under `table.`.
    pub fn validate_at(&self, table: &str) -> Result<()> {
        let field = |name: &str| format!("{table}.{name}");
        if self.size == 0 {
            return Err(Error::invalid(&field("size"), self.size, "an integer ≥ 1"));
        }
        if !(self.spectral_radius.is_finite() && self.spectral_radius >= 0.0) {
            return Err(Error::invalid(
                &field("spectral_radius"),
                self.spectral_radius,
                "a finite number ≥ 0",
            ));
        }
        if !(self.leaking_rate > 0.0 && self.leaking_rate <= 1.0) {
            return Err(Error::invalid(&field("leaking_rate"), self.leaking_rate, "(0, 1]"));
        }
        if !(self.input_scaling.is_finite() && self.input_scaling > 0.0) {
            return Err(Error::invalid(
                &field("input_scaling"),
                self.input_scaling,
                "a finite number > 0",
            ));
        }
        if !(self.feedback_scaling.is_finite() && self.feedback_scaling > 0.0) {
            return Err(Error::invalid(
                &field("feedback_scaling"),
                self.feedback_scaling,
                "a finite number > 0",
            ));
        }
        if self.feedback_scaling != 1.0 && !self.action_feedback {
            return Err(Error::invalid(
                &field("feedback_scaling"),
                self.feedback_scaling,
                "1 without action_feedback = true (it scales the fed-back action)",
            ));
        }
        for (name, v) in [
            ("input_sparsity", self.input_sparsity),
            ("reservoir_sparsity", self.reservoir_sparsity),
        ] {
            if !(0.0..1.0).contains(&v) {
                return Err(Error::invalid(&field(name), v, "[0, 1)"));
            }
        }
        Ok(())
    }
}

/// A drawn reservoir: the fixed weights and the update rule.
#[derive(Debug, Clone, PartialEq)]
pub struct Reservoir {
    w_in: DMatrix<f64>,
    w: DMatrix<f64>,
    leaking_rate: f64,
    activation: Activation,
    /// [W_in | W] in the large-reservoir kernel's layout, from [`PACKED_FROM`] units.
    packed: Option<Packed>,
}

/// The weights of a reservoir in a plain, language-neutral form (row-major nested
/// lists), so that another implementation can reproduce the states exactly.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReservoirWeights {
    /// W_in, N rows of M entries.
    pub w_in: Vec<Vec<f64>>,
    /// W, N rows of N entries.
    pub w: Vec<Vec<f64>>,
    /// Leaking rate a.
    pub leaking_rate: f64,
    /// Unit non-linearity.
    pub activation: Activation,
}

impl Reservoir {
    fn new(w_in: DMatrix<f64>, w: DMatrix<f64>, leaking_rate: f64, activation: Activation) -> Self {
        let packed = (w.nrows() >= PACKED_FROM).then(|| Packed::new(&w_in, &w));
        Reservoir {
            w_in,
            w,
            leaking_rate,
            activation,
            packed,
        }
    }

    /// Draw a reservoir for `inputs` input dimensions from the run's `seed`.
    pub fn generate(params: &ReservoirParams, inputs: usize, seed: u64) -> Result<Self> {
        Self::generate_draw(params, inputs, seed, 0)
    }

    /// Draw a reservoir as [`Reservoir::generate`] does, and if its masked W is
    /// nilpotent (spectral radius 0: a few units at high sparsity can lose every cycle
    /// of their graph, and no factor then reaches the asked radius), draw W again from
    /// [`w_seed`]`(seed, k)` for k = 1, 2, … up to [`MAX_DRAWS`] draws in all. Returns
    /// the reservoir and the number of draws it took. The first draw is
    /// [`Reservoir::generate`]'s, so every reservoir that draw can build keeps its
    /// weights; W_in always comes from `seed`. When every draw is degenerate, the
    /// first draw's error is returned; any other error (an invalid parameter, a
    /// failed decomposition) ends the drawing at once: it is a defect to report, not
    /// a property of one draw to skip.
    pub fn generate_redrawing(params: &ReservoirParams, inputs: usize, seed: u64) -> Result<(Self, u32)> {
        let mut first = None;
        for draw in 0..MAX_DRAWS {
            match Self::generate_draw(params, inputs, seed, draw) {
                Ok(r) => return Ok((r, draw + 1)),
                Err(e @ Error::DegenerateReservoir { .. }) => {
                    first.get_or_insert(e);
                }
                Err(e) => return Err(e),
            }
        }
        Err(first.expect("MAX_DRAWS > 0"))
    }

    /// Draw number `draw` (from 0) of W, with W_in from the run's `seed`.
    fn generate_draw(params: &ReservoirParams, inputs: usize, seed: u64, draw: u32) -> Result<Self> {
        params.validate()?;
        if inputs == 0 {
            return Err(Error::invalid("inputs", 0, "at least one input dimension"));
        }
        let n = params.size;
        let w = scale_to_spectral_radius(unscaled_w(params, w_seed(seed, draw))?, params.spectral_radius)?;

        let mut rng_in = stream(seed, Stream::ReservoirInput);
        let mut w_in = DMatrix::from_fn(n, inputs, |_, _| params.input_scaling * rng_in.random_range(-1.0..=1.0));
        zero_fraction(w_in.as_mut_slice(), params.input_sparsity, &mut rng_in);
        if params.action_feedback && params.feedback_scaling != 1.0 {
            // The fed-back action is the last input (u = s ⊕ a).
            w_in.column_mut(inputs - 1).scale_mut(params.feedback_scaling);
        }
        Ok(Reservoir::new(w_in, w, params.leaking_rate, params.activation))
    }

    /// A reservoir from given weights (e.g. loaded from JSON).
    pub fn from_weights(weights: &ReservoirWeights) -> Result<Self> {
        let n = weights.w.len();
        if n == 0 {
            return Err(Error::invalid("w", "[]", "a non-empty N×N matrix"));
        }
        let m = weights.w_in.first().map_or(0, Vec::len);
        if m == 0 {
            return Err(Error::invalid("w_in", "[]", "a non-empty N×M matrix"));
        }
        check_rows("w", &weights.w, n, n)?;
        check_rows("w_in", &weights.w_in, n, m)?;
        if !(weights.leaking_rate > 0.0 && weights.leaking_rate <= 1.0) {
            return Err(Error::invalid("leaking_rate", weights.leaking_rate, "(0, 1]"));
        }
        Ok(Reservoir::new(
            DMatrix::from_fn(n, m, |i, j| weights.w_in[i][j]),
            DMatrix::from_fn(n, n, |i, j| weights.w[i][j]),
            weights.leaking_rate,
            weights.activation,
        ))
    }

    /// The weights as nested row-major lists.
    pub fn weights(&self) -> ReservoirWeights {
        let rows = |m: &DMatrix<f64>| (0..m.nrows()).map(|i| m.row(i).iter().copied().collect()).collect();
        ReservoirWeights {
            w_in: rows(&self.w_in),
            w: rows(&self.w),
            leaking_rate: self.leaking_rate,
            activation: self.activation,
        }
    }

    /// N, the number of units.
    pub fn size(&self) -> usize {
        self.w.nrows()
    }

    /// M, the number of inputs.
    pub fn input_dim(&self) -> usize {
        self.w_in.ncols()
    }

    /// The recurrent matrix W.
    pub fn w(&self) -> &DMatrix<f64> {
        &self.w
    }

    /// The input matrix W_in.
    pub fn w_in(&self) -> &DMatrix<f64> {
        &self.w_in
    }

    /// Advance `batch` independent reservoir states by one step.
    ///
    /// `states` is row-major `batch × N` and is updated in place; `inputs` is
    /// row-major `batch × M`; `scratch` must hold `batch × N` values. Below
    /// [`PACKED_FROM`] units one general product per matrix for the whole batch, with no
    /// allocation; from there the packed kernel (`packed.rs`), whose per-step copy of
    /// the joined inputs is small beside its product.
    pub fn step_batch(&self, states: &mut [f64], inputs: &[f64], scratch: &mut [f64]) {
        let (n, m) = (self.size(), self.input_dim());
        let batch = states.len() / n;
        assert_eq!(states.len(), batch * n, "states are not a whole number of rows");
        assert_eq!(inputs.len(), batch * m, "inputs: expected {batch}×{m} values");
        let pre = &mut scratch[..batch * n];
        // pre = U·W_inᵀ + X·Wᵀ  (batch × N)
        if let Some(packed) = &self.packed {
            packed.product(inputs, states, pre);
        } else {
            let w_in_t = View::col_major(self.w_in.as_slice(), n, m).t();
            let w_t = View::col_major(self.w.as_slice(), n, n).t();
            gemm(1.0, View::row_major(inputs, batch, m), w_in_t, 0.0, pre);
            gemm(1.0, View::row_major(states, batch, n), w_t, 1.0, pre);
        }
        let a = self.leaking_rate;
        for (x, &z) in states.iter_mut().zip(pre.iter()) {
            *x = (1.0 - a) * *x + a * self.activation.apply(z);
        }
    }

    /// Run from x(0) = 0 over a whole input sequence (row-major `T × M`) and return
    /// the T states after each input (row-major `T × N`).
    pub fn run(&self, inputs: &[f64]) -> Vec<f64> {
        let (n, m) = (self.size(), self.input_dim());
        let steps = inputs.len() / m;
        let mut x = vec![0.0; n];
        let mut scratch = vec![0.0; n];
        let mut out = Vec::with_capacity(steps * n);
        for u in inputs.chunks_exact(m) {
            self.step_batch(&mut x, u, &mut scratch);
            out.extend_from_slice(&x);
        }
        out
    }
}

fn check_rows(field: &str, rows: &[Vec<f64>], n: usize, m: usize) -> Result<()> {
    if rows.len() != n {
        return Err(Error::Dimension {
            what: format!("{field} rows"),
            expected: n,
            actual: rows.len(),
        });
    }
    for r in rows {
        if r.len() != m {
            return Err(Error::Dimension {
                what: format!("{field} columns"),
                expected: m,
                actual: r.len(),
            });
        }
        if r.iter().any(|v| !v.is_finite()) {
            return Err(Error::invalid(field, "a non-finite entry", "finite numbers"));
        }
    }
    Ok(())
}

/// Draws of W [`Reservoir::generate_redrawing`] tries before it gives up.
pub const MAX_DRAWS: u32 = 100;

/// The seed W's draw number `draw` (from 0) comes from: the run's seed for the first,
/// then seeds hashed from the run's seed and the draw's number.
pub fn w_seed(seed: u64, draw: u32) -> u64 {
    if draw == 0 {
        seed
    } else {
        // "W redraw" in ASCII, mixed with the draw's number: no nearby run seed lands on it.
        mix64(seed ^ mix64(0x5720_7265_6472_6177 ^ u64::from(draw)))
    }
}

/// W before its rescaling to the spectral radius: drawn (and orthogonalised, if asked)
/// from the run's reservoir stream, then masked to the reservoir sparsity.
pub fn unscaled_w(params: &ReservoirParams, seed: u64) -> Result<DMatrix<f64>> {
    let n = params.size;
    let mut rng_w = stream(seed, Stream::Reservoir);
    let mut w = DMatrix::from_fn(n, n, |_, _| StandardNormal.sample(&mut rng_w));
    if params.init == ReservoirInit::Orthogonal {
        w = orthogonal_factor(w)?;
    }
    zero_fraction(w.as_mut_slice(), params.reservoir_sparsity, &mut rng_w);
    Ok(w)
}

/// Set exactly round(fraction · len) entries, chosen uniformly, to zero.
fn zero_fraction<R: Rng + ?Sized>(entries: &mut [f64], fraction: f64, rng: &mut R) {
    let count = (fraction * entries.len() as f64).round() as usize;
    for i in index::sample(rng, entries.len(), count.min(entries.len())) {
        entries[i] = 0.0;
    }
}

/// The largest |eigenvalue| of a square matrix, from its real Schur form.
///
/// Very sparse reservoirs (most of W masked) can make the QR iteration stall: their
/// graph falls apart into loose cycles, whose eigenvalues all share one modulus, the
/// textbook case where shifts make no progress. Only then, so that every reservoir
/// the direct path handles keeps its bits, the radius is taken block by block
/// ([`spectral_radius_by_components`]).
///
/// Above [`DENSE_RADIUS_MAX_UNITS`] units only the largest modulus is computed, by a
/// Krylov–Schur iteration (faer's `partial_eigen`, what scipy's `eigs(k=1,
/// which="LM")` does for ReservoirPy): a few hundred products W·v instead of the
/// O(N³) dense form, which takes minutes at N = 5000. Up to that size the dense path
/// is kept, so every reservoir of the committed runs keeps its bits.
pub fn spectral_radius(m: &DMatrix<f64>) -> Result<f64> {
    if m.iter().all(|v| *v == 0.0) {
        return Ok(0.0);
    }
    if m.nrows() > DENSE_RADIUS_MAX_UNITS
        && let Some(rho) = spectral_radius_krylov(m)
    {
        return Ok(rho);
    }
    match schur(m.clone()) {
        Ok(schur) => Ok(max_modulus(&schur)),
        Err(_) => spectral_radius_by_components(m),
    }
}

/// The largest reservoir whose spectral radius comes from the dense Schur form.
pub const DENSE_RADIUS_MAX_UNITS: usize = 1000;

/// The largest |eigenvalue| by Krylov–Schur (single-threaded, from the fixed start
/// vector (1, …, 1)), or None if it does not converge (then the dense path decides).
pub fn spectral_radius_krylov(m: &DMatrix<f64>) -> Option<f64> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::matrix_free::eigen::{PartialEigenParams, partial_eigen, partial_eigen_scratch};
    use faer::{Col, Mat, MatRef, Par, c64};
    let n = m.nrows();
    let a = MatRef::from_column_major_slice(m.as_slice(), n, n);
    let params = PartialEigenParams {
        max_restarts: 1000,
        ..Default::default()
    };
    let mut buf = MemBuffer::new(partial_eigen_scratch(&a, 1, Par::Seq, params));
    let mut vectors = Mat::<c64>::zeros(n, 1);
    let mut values = [c64::new(0.0, 0.0)];
    let start = Col::<f64>::from_fn(n, |_| 1.0);
    // The tolerance is on the residual ‖Wv − λv‖: relative to W's size.
    let tol = 1e-13 * m.norm().max(f64::MIN_POSITIVE);
    let info = partial_eigen(
        vectors.as_mut(),
        &mut values,
        &a,
        start.as_ref(),
        tol,
        Par::Seq,
        MemStack::new(&mut buf),
        params,
    );
    (info.n_converged_eigen >= 1).then(|| values[0].re.hypot(values[0].im))
}

fn max_modulus(schur: &nalgebra::linalg::Schur<f64, nalgebra::Dyn>) -> f64 {
    schur.complex_eigenvalues().iter().map(|z| z.norm()).fold(0.0, f64::max)
}

/// The spectral radius from the strongly connected components of W's graph (an edge
/// j → i where w_ij ≠ 0). Ordered by components, W is block triangular, so its
/// eigenvalues are those of the diagonal blocks:
/// - a lone unit contributes |w_ii|;
/// - a plain cycle of k units (each with one successor inside the block) has
///   characteristic polynomial λ^k − ∏w, so all its eigenvalues have modulus
///   |∏w|^(1/k), computed exactly here;
/// - any other block goes through the Schur form, of the block itself and, should
///   that stall as well, of a fixed Householder reflection H·B·H of it (same
///   eigenvalues, different Hessenberg form).
pub fn spectral_radius_by_components(m: &DMatrix<f64>) -> Result<f64> {
    let n = m.nrows();
    let mut rho = 0.0f64;
    for block in strongly_connected_components(m) {
        let k = block.len();
        let r = if k == 1 {
            m[(block[0], block[0])].abs()
        } else if let Some(cycle) = plain_cycle_product(m, &block) {
            cycle.abs().powf(1.0 / k as f64)
        } else {
            let b = DMatrix::from_fn(k, k, |i, j| m[(block[i], block[j])]);
            match schur(b.clone()) {
                Ok(s) => max_modulus(&s),
                Err(_) => {
                    let h = householder(k);
                    max_modulus(&schur(&h * b * &h).map_err(|_| {
                        Error::LinearAlgebra(format!(
                            "Schur decomposition did not converge on a {k}-unit block of a {n}×{n} reservoir"
                        ))
                    })?)
                }
            }
        };
        rho = rho.max(r);
    }
    Ok(rho)
}

/// Gelfand's formula ρ = lim ‖W^k‖^(1/k) at k = 2^`squarings`, by repeated squaring with
/// renormalisation (nothing overflows). Slow and approached from above (within ~1e-3 at
/// k = 2^14 for reservoir-like matrices), but it needs no eigen solver: a cross-check of
/// [`spectral_radius`] where the Schur form struggles.
pub fn gelfand_estimate(m: &DMatrix<f64>, squarings: u32) -> f64 {
    let mut p = m.clone();
    let mut log_rho = 0.0f64;
    let mut power = 1.0f64;
    for _ in 0..=squarings {
        let norm = p.norm();
        if norm == 0.0 {
            return 0.0;
        }
        log_rho += norm.ln() / power;
        if power >= 2f64.powi(squarings as i32) {
            break;
        }
        p /= norm;
        p = &p * &p;
        power *= 2.0;
    }
    log_rho.exp()
}

/// The product of the weights around the block if the block is one plain cycle
/// (every unit has exactly one successor inside it), else None.
fn plain_cycle_product(m: &DMatrix<f64>, block: &[usize]) -> Option<f64> {
    let mut product = 1.0;
    for &j in block {
        let mut successors = block.iter().filter(|&&i| m[(i, j)] != 0.0);
        let &i = successors.next()?;
        if successors.next().is_some() {
            return None;
        }
        product *= m[(i, j)];
    }
    Some(product)
}

/// I − 2vvᵀ/‖v‖² for v = (1, 2, …, k): symmetric and orthogonal, a fixed choice so the
/// result stays a pure function of the matrix.
fn householder(k: usize) -> DMatrix<f64> {
    let v = nalgebra::DVector::from_fn(k, |i, _| (i + 1) as f64);
    DMatrix::identity(k, k) - (&v * v.transpose()) * (2.0 / v.norm_squared())
}

/// Strongly connected components of the graph with an edge j → i wherever
/// m[(i, j)] ≠ 0 (Kosaraju's two passes, iterative so large reservoirs cannot overflow
/// the stack). Each component lists its units in increasing order.
pub fn strongly_connected_components(m: &DMatrix<f64>) -> Vec<Vec<usize>> {
    let n = m.nrows();
    let out: Vec<Vec<usize>> = (0..n).map(|j| (0..n).filter(|&i| m[(i, j)] != 0.0).collect()).collect();
    let inc: Vec<Vec<usize>> = (0..n).map(|i| (0..n).filter(|&j| m[(i, j)] != 0.0).collect()).collect();
    // First pass: units in order of finishing a depth-first search along `out`.
    let mut seen = vec![false; n];
    let mut order = Vec::with_capacity(n);
    for root in 0..n {
        if seen[root] {
            continue;
        }
        seen[root] = true;
        let mut stack = vec![(root, 0usize)];
        while let Some((u, next)) = stack.pop() {
            if let Some(&v) = out[u].get(next) {
                stack.push((u, next + 1));
                if !seen[v] {
                    seen[v] = true;
                    stack.push((v, 0));
                }
            } else {
                order.push(u);
            }
        }
    }
    // Second pass: along `inc`, in reverse finishing order, each tree one component.
    let mut component = vec![usize::MAX; n];
    let mut components = Vec::new();
    for &root in order.iter().rev() {
        if component[root] != usize::MAX {
            continue;
        }
        let id = components.len();
        let mut members = vec![root];
        component[root] = id;
        let mut stack = vec![root];
        while let Some(u) = stack.pop() {
            for &v in &inc[u] {
                if component[v] == usize::MAX {
                    component[v] = id;
                    members.push(v);
                    stack.push(v);
                }
            }
        }
        members.sort_unstable();
        components.push(members);
    }
    components
}

/// Real Schur decomposition; if QR iteration stalls at machine precision, retry with
/// a tolerance of 1e-13 relative to the largest entry.
fn schur(m: DMatrix<f64>) -> Result<nalgebra::linalg::Schur<f64, nalgebra::Dyn>> {
    use nalgebra::linalg::Schur;
    let scale = m.amax();
    Schur::try_new(m.clone(), f64::EPSILON, 100_000)
        .or_else(|| Schur::try_new(m, 1e-13 * scale.max(1.0), 100_000))
        .ok_or_else(|| Error::LinearAlgebra("Schur decomposition did not converge".into()))
}

/// Rescale `w` so that its spectral radius equals `target`.
pub fn scale_to_spectral_radius(w: DMatrix<f64>, target: f64) -> Result<DMatrix<f64>> {
    if target == 0.0 {
        return Ok(w * 0.0);
    }
    let rho = spectral_radius(&w)?;
    // A nilpotent W (no cycles in its graph, likely when very sparse) has spectral
    // radius 0, which the eigen solver reports as rounding noise of order ε^(1/k);
    // scaling that noise up would blow W up by orders of magnitude.
    if rho <= 1e-8 * w.norm() || rho <= f64::MIN_POSITIVE {
        return Err(Error::DegenerateReservoir { target });
    }
    Ok(w * (target / rho))
}

fn orthogonal_factor(w: DMatrix<f64>) -> Result<DMatrix<f64>> {
    Ok(schur(w)?.unpack().0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_krylov_radius_agrees_with_the_dense_one() {
        // Reservoir-like matrices: N(0, 1) entries, half or 95 % of them zero; and a
        // non-negative one, whose radius is a real eigenvalue.
        let mut rng = crate::rng::stream(7, crate::rng::Stream::Reservoir);
        for (n, zero, signed) in [(300, 0.5, true), (400, 0.95, true), (250, 0.5, false)] {
            let m = DMatrix::from_fn(n, n, |_, _| {
                if rng.random::<f64>() < zero {
                    0.0
                } else {
                    let x: f64 = rng.sample(rand_distr::StandardNormal);
                    if signed { x } else { x.abs() }
                }
            });
            let dense = max_modulus(&schur(m.clone()).unwrap());
            let krylov = spectral_radius_krylov(&m).expect("converges");
            assert!(
                (krylov - dense).abs() < 1e-9 * dense,
                "N = {n}, {zero} zero: {krylov} vs {dense}"
            );
        }
    }

    #[test]
    fn a_large_reservoir_is_scaled_to_its_spectral_radius_through_the_krylov_path() {
        let p = ReservoirParams {
            size: DENSE_RADIUS_MAX_UNITS + 200,
            spectral_radius: 0.9,
            ..Default::default()
        };
        let r = Reservoir::generate(&p, 4, 3).unwrap();
        let got = spectral_radius_krylov(r.w()).expect("converges");
        assert!((got - 0.9).abs() < 1e-9, "{got}");
    }

    #[test]
    fn spectral_radius_after_scaling_is_within_1e9_of_target() {
        for (init, size, rho) in [
            (ReservoirInit::Normal, 20, 0.54),
            (ReservoirInit::Orthogonal, 20, 0.54),
            (ReservoirInit::Normal, 200, 0.9),
            (ReservoirInit::Normal, 7, 0.01),
        ] {
            let p = ReservoirParams {
                size,
                spectral_radius: rho,
                init,
                reservoir_sparsity: 0.4,
                ..Default::default()
            };
            let r = Reservoir::generate(&p, 4, 3).unwrap();
            let got = spectral_radius(r.w()).unwrap();
            assert!((got - rho).abs() < 1e-9, "{init:?} N={size}: {got} vs {rho}");
        }
    }

    #[test]
    fn spectral_radius_of_a_known_matrix() {
        // Rotation by 90° scaled by 2: eigenvalues ±2i.
        let m = DMatrix::from_row_slice(2, 2, &[0.0, -2.0, 2.0, 0.0]);
        assert!((spectral_radius(&m).unwrap() - 2.0).abs() < 1e-12);
    }

    #[test]
    fn sparsity_zeroes_the_declared_fraction() {
        let p = ReservoirParams {
            size: 20,
            reservoir_sparsity: 0.4,
            input_sparsity: 0.25,
            ..Default::default()
        };
        let r = Reservoir::generate(&p, 4, 11).unwrap();
        assert_eq!(r.w().iter().filter(|v| **v == 0.0).count(), 160);
        assert_eq!(r.w_in().iter().filter(|v| **v == 0.0).count(), 20);
    }

    #[test]
    fn orthogonal_init_is_orthogonal_before_masking() {
        let w = DMatrix::from_fn(10, 10, |i, j| ((i * 7 + j * 3) % 11) as f64 - 5.0);
        let q = orthogonal_factor(w).unwrap();
        let eye = &q.transpose() * &q;
        assert!((eye - DMatrix::identity(10, 10)).abs().max() < 1e-10);
    }

    #[test]
    fn same_seed_same_reservoir_other_seed_other_reservoir() {
        let p = ReservoirParams::default();
        let a = Reservoir::generate(&p, 4, 5).unwrap();
        assert_eq!(a, Reservoir::generate(&p, 4, 5).unwrap());
        assert_ne!(a, Reservoir::generate(&p, 4, 6).unwrap());
    }

    #[test]
    fn step_matches_the_update_equation() {
        let weights = ReservoirWeights {
            w_in: vec![vec![0.5, -1.0], vec![0.0, 2.0]],
            w: vec![vec![0.1, 0.2], vec![-0.3, 0.4]],
            leaking_rate: 0.3,
            activation: Activation::Tanh,
        };
        let r = Reservoir::from_weights(&weights).unwrap();
        let states = r.run(&[1.0, 2.0, -1.0, 0.5]);
        // by hand: x1 = 0.3·tanh(W_in·u1), x2 = 0.7·x1 + 0.3·tanh(W_in·u2 + W·x1)
        let x1 = [0.3 * (0.5f64 - 2.0).tanh(), 0.3 * 4.0f64.tanh()];
        let z2 = [-0.5 - 0.5 + 0.1 * x1[0] + 0.2 * x1[1], 1.0 - 0.3 * x1[0] + 0.4 * x1[1]];
        let x2 = [0.7 * x1[0] + 0.3 * z2[0].tanh(), 0.7 * x1[1] + 0.3 * z2[1].tanh()];
        for (got, want) in states.iter().zip(x1.iter().chain(x2.iter())) {
            assert!((got - want).abs() < 1e-15, "{got} vs {want}");
        }
    }

    #[test]
    fn batch_step_equals_single_steps() {
        let r = Reservoir::generate(&ReservoirParams::default(), 2, 1).unwrap();
        let inputs = [0.1, -0.2, 0.7, 0.3, -0.5, 0.9];
        let mut batch = vec![0.0; 3 * 20];
        let mut scratch = vec![0.0; 3 * 20];
        r.step_batch(&mut batch, &inputs, &mut scratch);
        for b in 0..3 {
            let single = r.run(&inputs[2 * b..2 * b + 2]);
            for (x, y) in single.iter().zip(&batch[20 * b..20 * b + 20]) {
                assert!((x - y).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn weights_round_trip_through_the_plain_form() {
        let r = Reservoir::generate(&ReservoirParams::default(), 3, 2).unwrap();
        assert_eq!(Reservoir::from_weights(&r.weights()).unwrap(), r);
    }

    #[test]
    fn leaking_rate_out_of_range_is_named() {
        let p = ReservoirParams {
            leaking_rate: 1.5,
            ..Default::default()
        };
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("memory.leaking_rate") && e.contains("(0, 1]"), "{e}");
    }

    #[test]
    fn spectral_radius_by_components_agrees_with_the_direct_schur_form() {
        let mut checked = 0;
        for (n, sparsity) in [(10, 0.5), (20, 0.9), (40, 0.95), (60, 0.97), (30, 0.0)] {
            for seed in 0..6 {
                let p = ReservoirParams {
                    size: n,
                    reservoir_sparsity: sparsity,
                    ..Default::default()
                };
                let w = unscaled_w(&p, seed).unwrap();
                let Ok(direct) = schur(w.clone()) else { continue };
                let direct = max_modulus(&direct);
                let by = spectral_radius_by_components(&w).unwrap();
                assert!(
                    (by - direct).abs() <= 1e-9 * direct.max(1.0),
                    "n={n} sparsity={sparsity} seed={seed}: {by} vs {direct}"
                );
                checked += 1;
            }
        }
        assert!(checked >= 25, "{checked}");
    }

    #[test]
    fn spectral_radius_by_components_of_a_known_graph() {
        // Units 0-2: a 3-cycle with weight product -8 (radius 2); unit 3: a self-loop
        // of 1.5 fed by the cycle; units 4-5: a dense block with eigenvalues 3 ± i
        // (radius √10) fed by unit 3; unit 6: a chain end with no cycle.
        let mut m = DMatrix::zeros(7, 7);
        m[(1, 0)] = 2.0;
        m[(2, 1)] = -1.0;
        m[(0, 2)] = 4.0;
        m[(3, 2)] = 0.7;
        m[(3, 3)] = 1.5;
        m[(4, 3)] = 5.0;
        m[(4, 4)] = 3.0;
        m[(4, 5)] = -1.0;
        m[(5, 4)] = 1.0;
        m[(5, 5)] = 3.0;
        m[(6, 5)] = 9.0;
        let mut components = strongly_connected_components(&m);
        components.sort();
        assert_eq!(components, vec![vec![0, 1, 2], vec![3], vec![4, 5], vec![6]]);
        let rho = spectral_radius_by_components(&m).unwrap();
        assert!((rho - 10f64.sqrt()).abs() < 1e-12, "{rho}");
        // Without the dense block the cycle dominates: |-8|^(1/3) = 2.
        for (i, j) in [(4, 4), (4, 5), (5, 4), (5, 5)] {
            m[(i, j)] = 0.0;
        }
        assert!((spectral_radius_by_components(&m).unwrap() - 2.0).abs() < 1e-12);
        assert!((spectral_radius(&m).unwrap() - 2.0).abs() < 1e-9);
    }

    /// A reservoir on which nalgebra's QR iteration stalls (found by
    /// `examples/spectral_scan.rs`): 60 units, 99 % of W masked, seed 0. Before the
    /// fallback, drawing it failed with "Schur decomposition did not converge", which
    /// ended a full search.
    #[test]
    fn a_reservoir_that_stalls_the_schur_form_gets_its_spectral_radius() {
        let p = ReservoirParams {
            size: 60,
            reservoir_sparsity: 0.9 + 0.0995 * 182.0 / 200.0,
            ..Default::default()
        };
        let w = unscaled_w(&p, 0).unwrap();
        assert!(
            schur(w.clone()).is_err(),
            "the direct path converges now: pick another matrix"
        );
        let rho = spectral_radius(&w).unwrap();
        let gelfand = gelfand_estimate(&w, 14);
        assert!(
            rho > 1.0 && (rho - gelfand).abs() < 1e-3 * gelfand,
            "{rho} vs {gelfand}"
        );
        let r = Reservoir::generate(&p, 4, 0).unwrap();
        assert!((spectral_radius(r.w()).unwrap() - p.spectral_radius).abs() < 1e-9);
    }

    #[test]
    fn a_first_draw_that_can_be_rescaled_is_kept_as_it_is() {
        for (p, seed) in [
            (ReservoirParams::default(), 3),
            (
                ReservoirParams {
                    size: 50,
                    ..Default::default()
                },
                11,
            ),
        ] {
            let (r, draws) = Reservoir::generate_redrawing(&p, 4, seed).unwrap();
            assert_eq!(draws, 1);
            assert_eq!(r, Reservoir::generate(&p, 4, seed).unwrap());
        }
    }

    /// The searched reservoir of fig 5.7's d = 1 (30 units, 97 % of W masked): some
    /// seeds leave its graph without a cycle.
    #[test]
    fn a_nilpotent_first_draw_is_drawn_again_with_the_same_input_weights() {
        let p = ReservoirParams {
            size: 30,
            spectral_radius: 0.31,
            reservoir_sparsity: 0.9727,
            ..Default::default()
        };
        let seed = (0..1000u64)
            .find(|&s| matches!(Reservoir::generate(&p, 4, s), Err(Error::DegenerateReservoir { .. })))
            .expect("some seed leaves W without a cycle");
        let (r, draws) = Reservoir::generate_redrawing(&p, 4, seed).unwrap();
        assert!(draws > 1);
        assert!((spectral_radius(r.w()).unwrap() - 0.31).abs() < 1e-9);
        assert_eq!(r.w(), Reservoir::generate_draw(&p, 4, seed, draws - 1).unwrap().w());
        // W_in comes from the run's seed whatever W's draw: the same as beside any W.
        let dense = ReservoirParams {
            reservoir_sparsity: 0.5,
            ..p.clone()
        };
        assert_eq!(r.w_in(), Reservoir::generate(&dense, 4, seed).unwrap().w_in());
        // Reproducible, and the redraws' seeds differ from each other and from the run's.
        assert_eq!(Reservoir::generate_redrawing(&p, 4, seed).unwrap(), (r, draws));
        let seeds: std::collections::BTreeSet<u64> = (0..MAX_DRAWS).map(|k| w_seed(seed, k)).collect();
        assert_eq!(seeds.len(), MAX_DRAWS as usize);
    }

    #[test]
    fn a_reservoir_without_any_weight_fails_after_every_draw() {
        let p = ReservoirParams {
            size: 2,
            reservoir_sparsity: 0.99,
            ..Default::default()
        };
        let err = Reservoir::generate_redrawing(&p, 1, 0).unwrap_err();
        assert!(matches!(err, Error::DegenerateReservoir { .. }), "{err}");
    }

    #[test]
    fn gelfand_estimate_of_known_matrices() {
        let m = DMatrix::from_row_slice(2, 2, &[3.0, -1.0, 1.0, 3.0]);
        // A scaled rotation: ‖M^k‖_F = √2·√10^k, so the estimate is √10·2^(1/2k).
        let expected = 10f64.sqrt() * 2f64.powf(1.0 / 32768.0);
        assert!((gelfand_estimate(&m, 14) - expected).abs() < 1e-9);
        let nilpotent = DMatrix::from_row_slice(2, 2, &[0.0, 5.0, 0.0, 0.0]);
        assert_eq!(gelfand_estimate(&nilpotent, 14), 0.0);
    }

    #[test]
    fn nilpotent_matrix_cannot_be_rescaled() {
        // Strictly upper triangular: every eigenvalue is 0, whatever the entries.
        let w = DMatrix::from_fn(6, 6, |i, j| if j > i { 1.0 + (i * 6 + j) as f64 } else { 0.0 });
        assert_eq!(
            scale_to_spectral_radius(w, 0.5),
            Err(Error::DegenerateReservoir { target: 0.5 })
        );
    }

    #[test]
    fn everything_masked_cannot_be_rescaled() {
        let w = DMatrix::zeros(3, 3);
        assert_eq!(
            scale_to_spectral_radius(w, 0.5),
            Err(Error::DegenerateReservoir { target: 0.5 })
        );
    }

    #[test]
    fn feedback_scaling_scales_the_fed_back_actions_weights_alone() {
        let fed = ReservoirParams {
            action_feedback: true,
            ..ReservoirParams::default()
        };
        let scaled = ReservoirParams {
            feedback_scaling: 3.0,
            ..fed.clone()
        };
        let (a, b) = (
            Reservoir::generate(&fed, 5, 7).unwrap(),
            Reservoir::generate(&scaled, 5, 7).unwrap(),
        );
        assert_eq!(a.w(), b.w());
        for j in 0..4 {
            assert_eq!(a.w_in().column(j), b.w_in().column(j));
        }
        assert_eq!(a.w_in().column(4) * 3.0, b.w_in().column(4));
        assert!(a.w_in().column(4).iter().any(|w| *w != 0.0));
        // Without action feedback it has nothing to scale.
        let e = ReservoirParams {
            feedback_scaling: 3.0,
            ..ReservoirParams::default()
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("memory.feedback_scaling") && e.contains("action_feedback"),
            "{e}"
        );
        // At its default the field is left out of the serialised config.
        assert!(!toml::to_string(&fed).unwrap().contains("feedback_scaling"));
    }
}
