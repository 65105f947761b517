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
mod params;
mod spectral;

pub use packed::PACKED_FROM;
use packed::Packed;
pub use params::{Activation, ReservoirInit, ReservoirParams};
use spectral::orthogonal_factor;
pub use spectral::{
    DENSE_RADIUS_MAX_UNITS, gelfand_estimate, scale_to_spectral_radius, spectral_radius, spectral_radius_by_components,
    spectral_radius_krylov, strongly_connected_components,
};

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

#[cfg(test)]
mod tests;
