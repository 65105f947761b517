//! Multilayer perceptron readout (thesis §4.4.2, §5.3): input = features ⊕ action,
//! hidden layers of logistic units, one output Q, trained full-batch with Rprop.
//!
//! Patterns are rows; every layer's forward pass, weight gradient and back-propagated
//! error is one matrix product over the whole pattern set, into buffers that live as
//! long as the network, so an epoch allocates nothing.

use rand::Rng;
use serde::{Deserialize, Serialize};

use super::rprop::{Rprop, RpropParams};
use crate::error::{Error, Result};
use crate::esn::Activation;
use crate::linalg::{View, gemm};

/// The output unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum OutputUnit {
    /// Logistic output; targets are mapped affinely from [0, Q bound] into
    /// `target_range` (CLSquare scales targets into the logistic range too).
    #[default]
    Logistic,
    /// Identity output; targets as they are.
    Linear,
}

/// The float type of the MLP's forward and backward passes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Precision {
    /// f32 activations and products in the blocked kernel of `kernel.rs`; gradient
    /// sums across blocks, weights and Rprop state in f64. About 3–9× faster than f64
    /// on AVX-512, by batch shape (README, Performance); the same bits on every vector unit.
    #[default]
    F32,
    /// The reference path: f64 throughout, one GEMM per layer per pass over the
    /// whole batch. Bit-identical to the results of `ALGORITHM_VERSION` 1.
    F64,
}

/// How the chosen force enters the MLP (`readout.action_input`). `paper/setup.md`
/// states the default; the others are what another careful reader might build, kept
/// for the audit of the literal path (`experiments/literal-audit.toml`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ActionInput {
    /// force / max |force|: ±1 on the cart-pole.
    #[default]
    Signed,
    /// The action's index scaled to [0, 1]: 0 for the lowest force, 1 for the highest.
    ZeroOne,
    /// The force in newtons, unscaled (±10 on the cart-pole).
    Newtons,
}

impl ActionInput {
    fn is_signed(&self) -> bool {
        *self == ActionInput::Signed
    }

    /// The input of each of `actions` (forces, in the plant's order).
    pub fn inputs(self, actions: &[f64]) -> Vec<f64> {
        let max_force = actions
            .iter()
            .fold(0.0f64, |m, a| m.max(a.abs()))
            .max(f64::MIN_POSITIVE);
        let (lo, hi) = actions
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &a| (l.min(a), h.max(a)));
        actions
            .iter()
            .map(|&a| match self {
                ActionInput::Signed => a / max_force,
                ActionInput::ZeroOne if hi > lo => (a - lo) / (hi - lo),
                ActionInput::ZeroOne => 0.0,
                ActionInput::Newtons => a,
            })
            .collect()
    }
}

/// What the Rprop state (step sizes, last gradients) does between Q iterations
/// (`readout.rprop_between_iterations`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum RpropCarry {
    /// Reset to Δ0 at every Q iteration: each is a new regression problem.
    #[default]
    Reset,
    /// Kept from the previous Q iteration's last epoch, as if training went on.
    Keep,
}

impl RpropCarry {
    fn is_reset(&self) -> bool {
        *self == RpropCarry::Reset
    }
}

/// MLP hyper-parameters; defaults are the thesis' (2 × 20 logistic) and CLSquare's
/// (300 Rprop epochs per Q iteration, weights U[−0.5, 0.5]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MlpParams {
    /// Hidden layer sizes, each ≥ 1. Default [20, 20].
    pub hidden: Vec<usize>,
    /// Hidden unit non-linearity. Default logistic.
    pub activation: Activation,
    /// Output unit. Default logistic.
    pub output: OutputUnit,
    /// With a logistic output: where [0, Q bound] lands, inside (0, 1). Default [0.05, 0.95].
    pub target_range: [f64; 2],
    /// Rprop epochs per Q iteration, ≥ 1. Default 300.
    pub epochs: usize,
    /// Initial weights and biases ~ U[−init_range, init_range]. Default 0.5.
    pub init_range: f64,
    /// Draw fresh weights before every Q iteration instead of continuing from the
    /// previous Q-function. Default false: the thesis' Algorithm 3 initialises once.
    pub reinit_each_iteration: bool,
    /// Rprop constants.
    pub rprop: RpropParams,
    /// Float type of the passes. Default f32 (see `paper/setup.md` for the check that
    /// it changes no conclusion).
    pub precision: Precision,
    /// Rescale inputs and targets from the pattern set at every Q iteration (our
    /// reading of CLSquare's `autoscale_mode = 2`): each feature to mean 0 and standard
    /// deviation 1 over the patterns, the targets affinely from their least and largest
    /// value onto `target_range` (with a linear output, onto [0, 1]). Default false:
    /// the fixed maps above (left out of the serialised config).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub autoscale: bool,
    /// How the action enters the network. Default `signed` (left out of the
    /// serialised config at its default, as are the two fields below).
    #[serde(skip_serializing_if = "ActionInput::is_signed")]
    pub action_input: ActionInput,
    /// Clip every target into [0, Q bound] before it is mapped to the output range.
    /// Default false: a bootstrapped target c + γ·min Q keeps whatever the network
    /// says, and the logistic output can say a little below 0 or above the bound.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub clamp_targets: bool,
    /// Rprop's state between Q iterations. Default `reset`.
    #[serde(skip_serializing_if = "RpropCarry::is_reset")]
    pub rprop_between_iterations: RpropCarry,
}

impl Default for MlpParams {
    fn default() -> Self {
        MlpParams {
            hidden: vec![20, 20],
            activation: Activation::Logistic,
            output: OutputUnit::Logistic,
            target_range: [0.05, 0.95],
            epochs: 300,
            init_range: 0.5,
            reinit_each_iteration: false,
            rprop: RpropParams::default(),
            precision: Precision::F32,
            autoscale: false,
            action_input: ActionInput::Signed,
            clamp_targets: false,
            rprop_between_iterations: RpropCarry::Reset,
        }
    }
}

impl MlpParams {
    pub(crate) fn validate(&self) -> Result<()> {
        if self.hidden.contains(&0) {
            return Err(Error::invalid(
                "readout.hidden",
                format!("{:?}", self.hidden),
                "layer sizes ≥ 1",
            ));
        }
        if self.epochs == 0 {
            return Err(Error::invalid("readout.epochs", 0, "an integer ≥ 1"));
        }
        if !(self.init_range.is_finite() && self.init_range > 0.0) {
            return Err(Error::invalid(
                "readout.init_range",
                self.init_range,
                "a finite number > 0",
            ));
        }
        let [lo, hi] = self.target_range;
        if !(0.0 < lo && lo < hi && hi < 1.0) {
            return Err(Error::invalid(
                "readout.target_range",
                format!("[{lo}, {hi}]"),
                "0 < low < high < 1",
            ));
        }
        self.rprop.validate()
    }
}

/// Derivative of an activation from its output value a = f(z).
#[inline]
fn derivative_from_output(act: Activation, a: f64) -> f64 {
    match act {
        Activation::Logistic => a * (1.0 - a),
        Activation::Tanh => 1.0 - a * a,
        Activation::Relu => (a > 0.0) as u8 as f64,
        Activation::Identity => 1.0,
    }
}

/// A fully connected feed-forward network with all weights in one flat vector
/// (per layer: W row-major `out × in`, then b), which is what Rprop updates.
#[derive(Debug, Clone)]
pub struct Mlp {
    sizes: Vec<usize>,
    activation: Activation,
    output: OutputUnit,
    weights: Vec<f64>,
    /// Per layer: offset of W and of b in `weights`.
    offsets: Vec<(usize, usize)>,
}

/// Buffers for one batch size: activations and errors per layer.
#[derive(Debug, Clone, Default)]
pub struct Workspace {
    acts: Vec<Vec<f64>>,
    deltas: Vec<Vec<f64>>,
}

impl Mlp {
    /// A network `sizes[0] → … → sizes[last]` with weights from `init`.
    pub fn new(sizes: &[usize], activation: Activation, output: OutputUnit) -> Self {
        let mut offsets = Vec::new();
        let mut n = 0;
        for l in 1..sizes.len() {
            let w = n;
            n += sizes[l] * sizes[l - 1];
            offsets.push((w, n));
            n += sizes[l];
        }
        Mlp {
            sizes: sizes.to_vec(),
            activation,
            output,
            weights: vec![0.0; n],
            offsets,
        }
    }

    /// Draw every weight and bias from U[−range, range].
    pub fn init<R: Rng + ?Sized>(&mut self, rng: &mut R, range: f64) {
        for w in &mut self.weights {
            *w = rng.random_range(-range..=range);
        }
    }

    /// Number of trainable parameters.
    pub fn num_weights(&self) -> usize {
        self.weights.len()
    }

    /// All parameters, flat.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// All parameters, flat, mutable.
    pub fn weights_mut(&mut self) -> &mut [f64] {
        &mut self.weights
    }

    /// Input width.
    pub fn inputs(&self) -> usize {
        self.sizes[0]
    }

    /// Layer sizes, inputs first.
    pub fn sizes(&self) -> &[usize] {
        &self.sizes
    }

    /// Hidden unit non-linearity.
    pub fn activation(&self) -> Activation {
        self.activation
    }

    /// Output unit.
    pub fn output(&self) -> OutputUnit {
        self.output
    }

    /// Per layer: where W and b start in [`Mlp::weights`].
    pub(crate) fn offsets(&self) -> &[(usize, usize)] {
        &self.offsets
    }

    fn layers(&self) -> usize {
        self.sizes.len() - 1
    }

    /// Size the buffers for exactly `rows` patterns. `Vec::resize` keeps the capacity,
    /// so alternating batch sizes (one state while acting, the whole batch while
    /// fitting) allocate only when a batch is larger than any before; every pass
    /// rewrites the buffers completely, so no stale value survives a resize.
    fn prepare(&self, ws: &mut Workspace, rows: usize) {
        if ws.acts.len() != self.layers() {
            ws.acts = vec![Vec::new(); self.layers()];
            ws.deltas = vec![Vec::new(); self.layers()];
        }
        for (l, &s) in self.sizes[1..].iter().enumerate() {
            ws.acts[l].resize(rows * s, 0.0);
            ws.deltas[l].resize(rows * s, 0.0);
        }
    }

    /// Forward pass over row-major `rows × inputs`; the output column is returned.
    pub fn forward<'w>(&self, inputs: &[f64], ws: &'w mut Workspace) -> &'w [f64] {
        let rows = inputs.len() / self.inputs();
        self.prepare(ws, rows);
        for l in 0..self.layers() {
            let (n_in, n_out) = (self.sizes[l], self.sizes[l + 1]);
            let (w_off, b_off) = self.offsets[l];
            let w = View::row_major(&self.weights[w_off..b_off], n_out, n_in);
            let bias = &self.weights[b_off..b_off + n_out];
            let (before, after) = ws.acts.split_at_mut(l);
            let out = &mut after[0];
            for row in out.chunks_exact_mut(n_out) {
                row.copy_from_slice(bias);
            }
            let x = if l == 0 { inputs } else { &before[l - 1] };
            gemm(1.0, View::row_major(x, rows, n_in), w.t(), 1.0, out);
            let act = if l + 1 == self.layers() {
                None
            } else {
                Some(self.activation)
            };
            match (act, self.output) {
                (Some(f), _) => out.iter_mut().for_each(|v| *v = f.apply(*v)),
                (None, OutputUnit::Logistic) => out.iter_mut().for_each(|v| *v = Activation::Logistic.apply(*v)),
                (None, OutputUnit::Linear) => {}
            }
        }
        &ws.acts[self.layers() - 1]
    }

    /// Forward and backward pass: fills `grad` with ∂E/∂w of E = ½ Σ (o − t)² and
    /// returns E. Needs a single-output network.
    pub fn gradient(&self, inputs: &[f64], targets: &[f64], ws: &mut Workspace, grad: &mut [f64]) -> f64 {
        assert_eq!(*self.sizes.last().unwrap(), 1, "gradient needs one output unit");
        self.forward(inputs, ws);
        let rows = targets.len();
        let top = self.layers() - 1;
        let mut loss = 0.0;
        {
            let (o, d) = (&ws.acts[top], &mut ws.deltas[top]);
            for i in 0..rows {
                let e = o[i] - targets[i];
                loss += 0.5 * e * e;
                d[i] = match self.output {
                    OutputUnit::Logistic => e * o[i] * (1.0 - o[i]),
                    OutputUnit::Linear => e,
                };
            }
        }
        for l in (0..self.layers()).rev() {
            let (n_in, n_out) = (self.sizes[l], self.sizes[l + 1]);
            let (w_off, b_off) = self.offsets[l];
            let delta = &ws.deltas[l];
            let x = if l == 0 { inputs } else { &ws.acts[l - 1] };
            // ∂E/∂W = δᵀ·X  (out × in), ∂E/∂b = Σ_rows δ
            gemm(
                1.0,
                View::row_major(delta, rows, n_out).t(),
                View::row_major(x, rows, n_in),
                0.0,
                &mut grad[w_off..b_off],
            );
            let gb = &mut grad[b_off..b_off + n_out];
            gb.fill(0.0);
            for row in delta.chunks_exact(n_out) {
                for (g, d) in gb.iter_mut().zip(row) {
                    *g += d;
                }
            }
            if l > 0 {
                // δ_{l−1} = (δ_l·W_l) ⊙ f′(a_{l−1})
                let w = View::row_major(&self.weights[w_off..b_off], n_out, n_in);
                let (lower, upper) = ws.deltas.split_at_mut(l);
                let prev = &mut lower[l - 1];
                gemm(1.0, View::row_major(&upper[0], rows, n_out), w, 0.0, prev);
                for (d, &a) in prev.iter_mut().zip(ws.acts[l - 1].iter()) {
                    *d *= derivative_from_output(self.activation, a);
                }
            }
        }
        loss
    }
}

/// How a fit went.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct FitReport {
    /// Mean squared error (in the network's output units) before training.
    pub initial_mse: f64,
    /// Mean squared error after training.
    pub final_mse: f64,
}

/// Train `mlp` full-batch with Rprop for `epochs` epochs.
pub fn train(
    mlp: &mut Mlp,
    rprop: &mut Rprop,
    inputs: &[f64],
    targets: &[f64],
    epochs: usize,
    ws: &mut Workspace,
    grad: &mut Vec<f64>,
) -> FitReport {
    grad.resize(mlp.num_weights(), 0.0);
    let n = targets.len().max(1) as f64;
    let mut initial = f64::NAN;
    for epoch in 0..epochs {
        let loss = mlp.gradient(inputs, targets, ws, grad);
        if epoch == 0 {
            initial = 2.0 * loss / n;
        }
        rprop.step(&mut mlp.weights, grad);
    }
    let out = mlp.forward(inputs, ws);
    let final_mse = out.iter().zip(targets).map(|(o, t)| (o - t) * (o - t)).sum::<f64>() / n;
    FitReport {
        initial_mse: initial,
        final_mse,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{Stream, stream};

    fn net(output: OutputUnit, act: Activation) -> Mlp {
        let mut m = Mlp::new(&[3, 5, 4, 1], act, output);
        m.init(&mut stream(1, Stream::ReadoutInit), 0.5);
        m
    }

    fn data() -> (Vec<f64>, Vec<f64>) {
        let mut rng = stream(2, Stream::TestSet);
        let x: Vec<f64> = (0..30 * 3).map(|_| rng.random_range(-1.0..1.0)).collect();
        let t = x
            .chunks(3)
            .map(|r| 0.5 + 0.3 * (2.0 * r[0]).sin() * r[1] - 0.1 * r[2])
            .collect();
        (x, t)
    }

    #[test]
    fn backward_pass_matches_finite_differences() {
        let (x, t) = data();
        for (output, act) in [
            (OutputUnit::Logistic, Activation::Logistic),
            (OutputUnit::Linear, Activation::Tanh),
        ] {
            let mut m = net(output, act);
            let mut ws = Workspace::default();
            let mut grad = vec![0.0; m.num_weights()];
            m.gradient(&x, &t, &mut ws, &mut grad);
            let h = 1e-6;
            for i in 0..m.num_weights() {
                let w0 = m.weights[i];
                m.weights[i] = w0 + h;
                let up = m.gradient(&x, &t, &mut ws, &mut vec![0.0; grad.len()]);
                m.weights[i] = w0 - h;
                let down = m.gradient(&x, &t, &mut ws, &mut vec![0.0; grad.len()]);
                m.weights[i] = w0;
                let fd = (up - down) / (2.0 * h);
                assert!(
                    (fd - grad[i]).abs() < 1e-7 * (1.0 + fd.abs()),
                    "{output:?} weight {i}: fd {fd} vs {}",
                    grad[i]
                );
            }
        }
    }

    #[test]
    fn rprop_reduces_the_loss_on_a_small_regression() {
        let (x, t) = data();
        let mut m = net(OutputUnit::Logistic, Activation::Logistic);
        let mut rprop = Rprop::new(RpropParams::default(), m.num_weights());
        let report = train(
            &mut m,
            &mut rprop,
            &x,
            &t,
            300,
            &mut Workspace::default(),
            &mut Vec::new(),
        );
        // Measured: the MSE falls from ~2e-2 to ~1e-4; require a tenfold drop.
        assert!(report.final_mse < 0.1 * report.initial_mse, "{report:?}");
    }

    #[test]
    fn forward_of_a_hand_sized_network() {
        // 1 → 1 → 1, logistic hidden, linear output: o = v·σ(w·x + b) + c
        let mut m = Mlp::new(&[1, 1, 1], Activation::Logistic, OutputUnit::Linear);
        m.weights_mut().copy_from_slice(&[2.0, -1.0, 3.0, 0.5]);
        let out = m.forward(&[0.25, 1.0], &mut Workspace::default()).to_vec();
        let s = |z: f64| 1.0 / (1.0 + (-z).exp());
        assert!((out[0] - (3.0 * s(-0.5) + 0.5)).abs() < 1e-15);
        assert!((out[1] - (3.0 * s(1.0) + 0.5)).abs() < 1e-15);
    }
}
