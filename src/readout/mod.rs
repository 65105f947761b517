//! Readouts: the trained part of a Q-function, mapping a feature vector (reservoir
//! state, delay line, …) and a discrete action to Q (thesis §4.4).
//!
//! - [`Ridge`]: one linear model per action, closed form (§4.4.1);
//! - [`MlpQ`]: an MLP over features ⊕ action, trained with Rprop (§4.4.2).

mod kernel;
mod mlp;
mod ridge;
mod rprop;

/// Rprop training in the f32 kernel (`precision = "f32"`).
pub use kernel::train as train_f32;
pub use kernel::{Net32, Packed};
pub use mlp::{FitReport, Mlp, MlpParams, OutputUnit, Precision, Workspace, train};

/// Patterns per block of the f32 kernel in training.
pub const F32_CHUNK: usize = kernel::CHUNK;
pub use ridge::{Ridge, RidgeParams};
pub use rprop::{Rprop, RpropParams, RpropVariant};

use rand_pcg::Pcg64;
use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::rng::{Stream, stream};

/// Which readout, with its parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ReadoutConfig {
    /// Ridge regression, one output per action.
    Ridge(RidgeParams),
    /// MLP with Rprop.
    Mlp(MlpParams),
}

impl Default for ReadoutConfig {
    fn default() -> Self {
        ReadoutConfig::Mlp(MlpParams::default())
    }
}

impl ReadoutConfig {
    /// Check every range.
    pub fn validate(&self) -> Result<()> {
        match self {
            ReadoutConfig::Ridge(p) => p.validate(),
            ReadoutConfig::Mlp(p) => p.validate(),
        }
    }
}

/// A Q-function readout over `features` inputs and a fixed list of actions.
#[derive(Debug, Clone)]
pub enum QReadout {
    /// Linear per action.
    Ridge(Ridge),
    /// MLP over features ⊕ action.
    Mlp(Box<MlpQ>),
}

impl QReadout {
    /// Build the readout for `features` inputs and the plant's `actions` [N];
    /// `q_bound` bounds every Q-value (it sets the MLP's target scaling).
    pub fn new(config: &ReadoutConfig, features: usize, actions: &[f64], q_bound: f64, seed: u64) -> Self {
        match config {
            ReadoutConfig::Ridge(p) => QReadout::Ridge(Ridge::new(p.clone(), features, actions.len())),
            ReadoutConfig::Mlp(p) => QReadout::Mlp(Box::new(MlpQ::new(p.clone(), features, actions, q_bound, seed))),
        }
    }

    /// Q-values of row-major `batch × features` into row-major `batch × actions`.
    pub fn q_values(&mut self, features: &[f64], out: &mut [f64]) {
        match self {
            QReadout::Ridge(r) => r.q_values(features, out),
            QReadout::Mlp(m) => m.q_values(features, out),
        }
    }

    /// Every trained parameter, enough to restore this Q-function exactly in a readout
    /// built from the same config (the ridge models, or the MLP's f64 master weights
    /// from which the f32 inference net is loaded).
    pub fn weights(&self) -> Vec<f64> {
        match self {
            QReadout::Ridge(r) => r.all_weights().to_vec(),
            QReadout::Mlp(m) => m.mlp.weights().to_vec(),
        }
    }

    /// Restore the parameters [`QReadout::weights`] returned; the length must match.
    pub fn set_weights(&mut self, weights: &[f64]) -> Result<()> {
        match self {
            QReadout::Ridge(r) => r.set_all_weights(weights),
            QReadout::Mlp(m) => {
                if weights.len() != m.mlp.num_weights() {
                    return Err(crate::error::Error::invalid(
                        "readout weights",
                        weights.len(),
                        &format!("{} numbers (the MLP's weights)", m.mlp.num_weights()),
                    ));
                }
                m.mlp.weights_mut().copy_from_slice(weights);
                m.infer_net.load(&m.mlp);
                Ok(())
            }
        }
    }

    /// Fit to `targets`: pattern i is feature row `patterns[i].0` of `rows` (row-major,
    /// `features` wide) with action index `patterns[i].1`.
    pub fn fit(&mut self, rows: &[f64], patterns: &[(usize, usize)], targets: &[f64]) -> Result<FitReport> {
        match self {
            QReadout::Ridge(r) => {
                r.fit(rows, patterns, targets)?;
                Ok(FitReport::default())
            }
            QReadout::Mlp(m) => Ok(m.fit(rows, patterns, targets)),
        }
    }
}

/// The MLP readout as a Q-function: input = features ⊕ (force / max |force|).
#[derive(Debug, Clone)]
pub struct MlpQ {
    params: MlpParams,
    mlp: Mlp,
    rprop: Rprop,
    rng: Pcg64,
    features: usize,
    /// The action input of each action, scaled to [−1, 1].
    action_inputs: Vec<f64>,
    q_bound: f64,
    train_inputs: Vec<f64>,
    train_targets: Vec<f64>,
    train_ws: Workspace,
    grad: Vec<f64>,
    infer_inputs: Vec<f64>,
    infer_ws: Workspace,
    /// The f32 path: the training set packed once per fit, the f32 network used for
    /// training, and one for inference (loaded after every fit).
    train_set: Packed,
    train_net: Net32,
    infer_set: Packed,
    infer_net: Net32,
    infer_out: Vec<f64>,
}

impl MlpQ {
    fn new(params: MlpParams, features: usize, actions: &[f64], q_bound: f64, seed: u64) -> Self {
        let mut sizes = vec![features + 1];
        sizes.extend(&params.hidden);
        sizes.push(1);
        let mut mlp = Mlp::new(&sizes, params.activation, params.output);
        let mut rng = stream(seed, Stream::ReadoutInit);
        mlp.init(&mut rng, params.init_range);
        let max_force = actions
            .iter()
            .fold(0.0f64, |m, a| m.max(a.abs()))
            .max(f64::MIN_POSITIVE);
        let mut infer_net = Net32::default();
        infer_net.load(&mlp);
        MlpQ {
            rprop: Rprop::new(params.rprop.clone(), mlp.num_weights()),
            action_inputs: actions.iter().map(|a| a / max_force).collect(),
            params,
            mlp,
            rng,
            features,
            q_bound,
            train_inputs: Vec::new(),
            train_targets: Vec::new(),
            train_ws: Workspace::default(),
            grad: Vec::new(),
            infer_inputs: Vec::new(),
            infer_ws: Workspace::default(),
            train_set: Packed::default(),
            train_net: Net32::default(),
            infer_set: Packed::default(),
            infer_net,
            infer_out: Vec::new(),
        }
    }

    /// The network.
    pub fn mlp(&self) -> &Mlp {
        &self.mlp
    }

    fn q_to_output(&self, q: f64) -> f64 {
        match self.params.output {
            OutputUnit::Linear => q,
            OutputUnit::Logistic => {
                let [lo, hi] = self.params.target_range;
                lo + (hi - lo) * q / self.q_bound
            }
        }
    }

    fn output_to_q(&self, o: f64) -> f64 {
        match self.params.output {
            OutputUnit::Linear => o,
            OutputUnit::Logistic => {
                let [lo, hi] = self.params.target_range;
                (o - lo) / (hi - lo) * self.q_bound
            }
        }
    }

    fn q_values(&mut self, features: &[f64], out: &mut [f64]) {
        let (f, na) = (self.features, self.action_inputs.len());
        let batch = features.len() / f;
        self.infer_inputs.clear();
        for row in features.chunks_exact(f) {
            for &a in &self.action_inputs {
                self.infer_inputs.extend_from_slice(row);
                self.infer_inputs.push(a);
            }
        }
        match self.params.precision {
            Precision::F64 => {
                out[..batch * na].copy_from_slice(self.mlp.forward(&self.infer_inputs, &mut self.infer_ws));
            }
            Precision::F32 => {
                self.infer_set.pack(&self.infer_inputs, f + 1, None, kernel::CHUNK);
                self.infer_out.resize(batch * na, 0.0);
                self.infer_net.forward(&self.infer_set, &mut self.infer_out);
                out[..batch * na].copy_from_slice(&self.infer_out);
            }
        }
        for q in &mut out[..batch * na] {
            *q = self.output_to_q(*q);
        }
    }

    fn fit(&mut self, rows: &[f64], patterns: &[(usize, usize)], targets: &[f64]) -> FitReport {
        let f = self.features;
        self.train_inputs.clear();
        self.train_targets.clear();
        let mut scaled = std::mem::take(&mut self.train_targets);
        scaled.extend(targets.iter().map(|&t| self.q_to_output(t)));
        self.train_targets = scaled;
        if self.params.precision == Precision::F64 {
            for &(r, a) in patterns {
                self.train_inputs.extend_from_slice(&rows[r * f..(r + 1) * f]);
                self.train_inputs.push(self.action_inputs[a]);
            }
        }
        if self.params.reinit_each_iteration {
            self.mlp.init(&mut self.rng, self.params.init_range);
        }
        self.rprop.reset();
        match self.params.precision {
            Precision::F64 => train(
                &mut self.mlp,
                &mut self.rprop,
                &self.train_inputs,
                &self.train_targets,
                self.params.epochs,
                &mut self.train_ws,
                &mut self.grad,
            ),
            Precision::F32 => {
                self.train_set.pack_patterns(
                    rows,
                    f,
                    patterns,
                    &self.action_inputs,
                    &self.train_targets,
                    kernel::CHUNK,
                );
                let report = kernel::train(
                    &mut self.mlp,
                    &mut self.rprop,
                    &self.train_set,
                    self.params.epochs,
                    &mut self.train_net,
                    &mut self.grad,
                );
                self.infer_net.load(&self.mlp);
                report
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mlp_q_round_trips_targets_through_the_output_scaling() {
        let q = MlpQ::new(MlpParams::default(), 3, &[-10.0, 10.0], 1.01, 0);
        for v in [0.0, 0.3, 1.01] {
            assert!((q.output_to_q(q.q_to_output(v)) - v).abs() < 1e-14);
        }
        assert!((q.q_to_output(0.0) - 0.05).abs() < 1e-15 && (q.q_to_output(1.01) - 0.95).abs() < 1e-15);
    }

    #[test]
    fn mlp_q_learns_action_dependent_targets() {
        // Q(z, a) = 0.2 + 0.5·z for the first action, 0.8 − 0.5·z for the second.
        let rows: Vec<f64> = (0..40).map(|i| i as f64 / 40.0).collect();
        let mut patterns = Vec::new();
        let mut targets = Vec::new();
        for (r, z) in rows.iter().enumerate() {
            patterns.push((r, 0));
            targets.push(0.2 + 0.5 * z);
            patterns.push((r, 1));
            targets.push(0.8 - 0.5 * z);
        }
        let mut q = QReadout::new(&ReadoutConfig::default(), 1, &[-10.0, 10.0], 1.01, 3);
        q.fit(&rows, &patterns, &targets).unwrap();
        let mut out = [0.0; 4];
        q.q_values(&[0.1, 0.9], &mut out);
        assert!(out[0] < out[1] && out[2] > out[3], "{out:?}");
        assert!((out[0] - 0.25).abs() < 0.05 && (out[3] - 0.35).abs() < 0.05, "{out:?}");
    }
}
