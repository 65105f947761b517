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
pub use mlp::{ActionInput, FitReport, Mlp, MlpParams, OutputUnit, Precision, RpropCarry, Workspace, train};

/// Patterns per block of the f32 kernel in training.
pub const F32_CHUNK: usize = kernel::CHUNK;
pub use ridge::{DUAL_FROM, Ridge, RidgeParams};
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
            QReadout::Mlp(m) => {
                let mut w = m.mlp.weights().to_vec();
                // With autoscale the scaling is part of the Q-function.
                if let Some(s) = &m.scaling {
                    w.extend(&s.shift);
                    w.extend(&s.gain);
                    w.extend([s.targets.0, s.targets.1]);
                }
                w
            }
        }
    }

    /// Restore the parameters [`QReadout::weights`] returned; the length must match.
    pub fn set_weights(&mut self, weights: &[f64]) -> Result<()> {
        match self {
            QReadout::Ridge(r) => r.set_all_weights(weights),
            QReadout::Mlp(m) => {
                let (n, f) = (m.mlp.num_weights(), m.features);
                let extra = if m.params.autoscale { 2 * f + 2 } else { 0 };
                if weights.len() != n + extra {
                    return Err(crate::error::Error::invalid(
                        "readout weights",
                        weights.len(),
                        &format!(
                            "{} numbers (the MLP's weights, and its scaling with autoscale)",
                            n + extra
                        ),
                    ));
                }
                m.mlp.weights_mut().copy_from_slice(&weights[..n]);
                if m.params.autoscale {
                    let rest = &weights[n..];
                    m.scaling = Some(Scaling {
                        shift: rest[..f].to_vec(),
                        gain: rest[f..2 * f].to_vec(),
                        targets: (rest[2 * f], rest[2 * f + 1]),
                    });
                }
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

/// The input and target scaling of an autoscaled MLP, fitted to the pattern set of
/// the last Q iteration.
#[derive(Debug, Clone, PartialEq)]
struct Scaling {
    /// Per feature: subtracted, then multiplied by `gain`.
    shift: Vec<f64>,
    gain: Vec<f64>,
    /// The least and the largest target, mapped onto the output range.
    targets: (f64, f64),
}

impl Scaling {
    /// Mean and standard deviation of every feature over the patterns' rows (in
    /// pattern order), and the targets' range; a constant feature or target keeps a
    /// gain (or span) of 1.
    fn fit(rows: &[f64], f: usize, patterns: &[(usize, usize)], targets: &[f64]) -> Scaling {
        let n = patterns.len().max(1) as f64;
        let mut mean = vec![0.0; f];
        for &(r, _) in patterns {
            for (m, x) in mean.iter_mut().zip(&rows[r * f..(r + 1) * f]) {
                *m += x;
            }
        }
        mean.iter_mut().for_each(|m| *m /= n);
        let mut var = vec![0.0; f];
        for &(r, _) in patterns {
            for ((v, x), m) in var.iter_mut().zip(&rows[r * f..(r + 1) * f]).zip(&mean) {
                *v += (x - m) * (x - m);
            }
        }
        let gain = var
            .iter()
            .map(|v| {
                let sd = (v / n).sqrt();
                if sd > 1e-12 { 1.0 / sd } else { 1.0 }
            })
            .collect();
        let lo = targets.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = targets.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let targets = if lo.is_finite() && hi - lo > 1e-12 {
            (lo, hi)
        } else if lo.is_finite() {
            (lo, lo + 1.0)
        } else {
            (0.0, 1.0)
        };
        Scaling {
            shift: mean,
            gain,
            targets,
        }
    }

    fn apply(&self, rows: &[f64], out: &mut Vec<f64>) {
        let f = self.shift.len();
        out.clear();
        out.extend(
            rows.iter()
                .enumerate()
                .map(|(i, x)| (x - self.shift[i % f]) * self.gain[i % f]),
        );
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
    /// The action input of each action (`MlpParams::action_input`; default scaled to [−1, 1]).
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
    /// With `autoscale`, after the first fit.
    scaling: Option<Scaling>,
    scaled_rows: Vec<f64>,
}

impl MlpQ {
    fn new(params: MlpParams, features: usize, actions: &[f64], q_bound: f64, seed: u64) -> Self {
        let mut sizes = vec![features + 1];
        sizes.extend(&params.hidden);
        sizes.push(1);
        let mut mlp = Mlp::new(&sizes, params.activation, params.output);
        let mut rng = stream(seed, Stream::ReadoutInit);
        mlp.init(&mut rng, params.init_range);
        let mut infer_net = Net32::default();
        infer_net.load(&mlp);
        MlpQ {
            rprop: Rprop::new(params.rprop.clone(), mlp.num_weights()),
            action_inputs: params.action_input.inputs(actions),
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
            scaling: None,
            scaled_rows: Vec::new(),
        }
    }

    /// The network.
    pub fn mlp(&self) -> &Mlp {
        &self.mlp
    }

    fn q_to_output(&self, q: f64) -> f64 {
        if let Some(s) = &self.scaling {
            let (a, b) = s.targets;
            let unit = (q - a) / (b - a);
            return match self.params.output {
                OutputUnit::Linear => unit,
                OutputUnit::Logistic => {
                    let [lo, hi] = self.params.target_range;
                    lo + (hi - lo) * unit
                }
            };
        }
        match self.params.output {
            OutputUnit::Linear => q,
            OutputUnit::Logistic => {
                let [lo, hi] = self.params.target_range;
                lo + (hi - lo) * q / self.q_bound
            }
        }
    }

    fn output_to_q(&self, o: f64) -> f64 {
        if let Some(s) = &self.scaling {
            let (a, b) = s.targets;
            let unit = match self.params.output {
                OutputUnit::Linear => o,
                OutputUnit::Logistic => {
                    let [lo, hi] = self.params.target_range;
                    (o - lo) / (hi - lo)
                }
            };
            return a + unit * (b - a);
        }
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
        let mut scaled = std::mem::take(&mut self.scaled_rows);
        let features = match &self.scaling {
            Some(s) => {
                s.apply(features, &mut scaled);
                &scaled[..]
            }
            None => features,
        };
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
        self.scaled_rows = scaled;
    }

    fn fit(&mut self, rows: &[f64], patterns: &[(usize, usize)], targets: &[f64]) -> FitReport {
        let f = self.features;
        let clamped: Vec<f64>;
        let targets = if self.params.clamp_targets {
            clamped = targets.iter().map(|t| t.clamp(0.0, self.q_bound)).collect();
            &clamped[..]
        } else {
            targets
        };
        let mut scaled_rows = std::mem::take(&mut self.scaled_rows);
        let rows = if self.params.autoscale {
            let s = Scaling::fit(rows, f, patterns, targets);
            s.apply(rows, &mut scaled_rows);
            self.scaling = Some(s);
            &scaled_rows[..]
        } else {
            rows
        };
        let report = self.fit_scaled(rows, patterns, targets);
        self.scaled_rows = scaled_rows;
        report
    }

    /// The fit on rows already scaled (or not, without autoscale).
    fn fit_scaled(&mut self, rows: &[f64], patterns: &[(usize, usize)], targets: &[f64]) -> FitReport {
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
        if self.params.rprop_between_iterations == RpropCarry::Reset {
            self.rprop.reset();
        }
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

    /// The literal path's alternatives of `experiments/literal-audit.toml`, each absent
    /// from the serialised config at its default: the action's input, the targets'
    /// clip into [0, Q bound], and Rprop's state kept between Q iterations. Each does
    /// exactly what it says and nothing else.
    #[test]
    fn literal_path_alternatives_do_what_they_say_and_serialise_only_when_set() {
        let plain = serde_json::to_string(&ReadoutConfig::default()).unwrap();
        for key in ["action_input", "clamp_targets", "rprop_between_iterations"] {
            assert!(!plain.contains(key), "{plain}");
        }
        assert_eq!(ActionInput::Signed.inputs(&[-10.0, 10.0]), [-1.0, 1.0]);
        assert_eq!(ActionInput::ZeroOne.inputs(&[-10.0, 10.0]), [0.0, 1.0]);
        assert_eq!(ActionInput::ZeroOne.inputs(&[-4.0, 0.0, 4.0]), [0.0, 0.5, 1.0]);
        assert_eq!(ActionInput::Newtons.inputs(&[-10.0, 10.0]), [-10.0, 10.0]);
        let rows: Vec<f64> = (0..30).map(|i| i as f64 / 30.0).collect();
        let patterns: Vec<(usize, usize)> = (0..30).map(|i| (i, i % 2)).collect();
        // Targets a bootstrapped Q can produce: a little below 0 and above the bound.
        let wild: Vec<f64> = (0..30).map(|i| -0.05 + 1.1 * i as f64 / 29.0).collect();
        let clipped: Vec<f64> = wild.iter().map(|t| t.clamp(0.0, 1.01)).collect();
        let fit = |params: MlpParams, targets: &[f64], twice: bool| {
            let mut q = QReadout::new(&ReadoutConfig::Mlp(params), 1, &[-10.0, 10.0], 1.01, 4);
            q.fit(&rows, &patterns, targets).unwrap();
            if twice {
                q.fit(&rows, &patterns, targets).unwrap();
            }
            q.weights()
        };
        let small = MlpParams {
            epochs: 30,
            ..MlpParams::default()
        };
        let clamp = MlpParams {
            clamp_targets: true,
            ..small.clone()
        };
        assert!(
            serde_json::to_string(&ReadoutConfig::Mlp(clamp.clone()))
                .unwrap()
                .contains("clamp_targets")
        );
        assert_eq!(fit(clamp.clone(), &wild, false), fit(small.clone(), &clipped, false));
        assert_ne!(fit(clamp, &wild, false), fit(small.clone(), &wild, false));
        // Kept Rprop state changes the second fit only.
        let keep = MlpParams {
            rprop_between_iterations: RpropCarry::Keep,
            ..small.clone()
        };
        assert_eq!(fit(keep.clone(), &wild, false), fit(small.clone(), &wild, false));
        assert_ne!(fit(keep, &wild, true), fit(small.clone(), &wild, true));
        // The action input is the network's last input.
        let zero_one = MlpParams {
            action_input: ActionInput::ZeroOne,
            ..small.clone()
        };
        let QReadout::Mlp(m) = QReadout::new(&ReadoutConfig::Mlp(zero_one), 1, &[-10.0, 10.0], 1.01, 4) else {
            unreachable!()
        };
        assert_eq!(m.action_inputs, [0.0, 1.0]);
        let config: ReadoutConfig =
            toml::from_str("kind = \"mlp\"\naction_input = \"newtons\"\nrprop_between_iterations = \"keep\"").unwrap();
        let ReadoutConfig::Mlp(p) = config else { unreachable!() };
        assert_eq!(
            (p.action_input, p.rprop_between_iterations),
            (ActionInput::Newtons, RpropCarry::Keep)
        );
        let bad = toml::from_str::<ReadoutConfig>("kind = \"mlp\"\naction_input = \"one_hot\"").unwrap_err();
        assert!(bad.to_string().contains("signed"), "{bad}");
    }

    /// With `autoscale` the inputs are standardised and the targets mapped from their
    /// own range, both from the patterns of the fit; the scaling travels with the
    /// weights, so a stored policy is restored exactly. Off, it is absent from the
    /// serialised config.
    #[test]
    fn autoscale_fits_its_scaling_to_the_patterns_and_is_restored_with_the_weights() {
        let plain = serde_json::to_string(&ReadoutConfig::default()).unwrap();
        assert!(!plain.contains("autoscale"), "{plain}");
        // Reservoir-like features: 0.5 ± 0.1, which a fixed map leaves nearly constant.
        let rows: Vec<f64> = (0..60)
            .flat_map(|i| [0.5 + 0.1 * ((i % 7) as f64 / 3.0 - 1.0), 0.45 + 0.002 * i as f64])
            .collect();
        let patterns: Vec<(usize, usize)> = (0..60).map(|i| (i, i % 2)).collect();
        let targets: Vec<f64> = (0..60).map(|i| 0.2 + 0.01 * (i % 13) as f64).collect();
        for precision in [Precision::F32, Precision::F64] {
            let params = MlpParams {
                autoscale: true,
                epochs: 50,
                precision,
                ..MlpParams::default()
            };
            let config = ReadoutConfig::Mlp(params);
            assert!(serde_json::to_string(&config).unwrap().contains("\"autoscale\":true"));
            let mut q = QReadout::new(&config, 2, &[-10.0, 10.0], 1.01, 5);
            q.fit(&rows, &patterns, &targets).unwrap();
            let QReadout::Mlp(m) = &q else { unreachable!() };
            let s = m.scaling.clone().expect("fitted");
            // Standardised inputs: mean 0 and standard deviation 1 over the patterns.
            let mut z = Vec::new();
            s.apply(&rows, &mut z);
            for k in 0..2 {
                let col: Vec<f64> = z.iter().skip(k).step_by(2).copied().collect();
                let mean = col.iter().sum::<f64>() / 60.0;
                let var = col.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / 60.0;
                assert!(
                    mean.abs() < 1e-12 && (var - 1.0).abs() < 1e-9,
                    "{precision:?} feature {k}: {mean} {var}"
                );
            }
            assert_eq!(s.targets, (0.2, 0.2 + 0.01 * 12.0));
            // The targets' extremes land on the ends of the output range.
            assert!((m.q_to_output(0.2) - 0.05).abs() < 1e-15 && (m.q_to_output(0.32) - 0.95).abs() < 1e-12);
            assert!((m.output_to_q(m.q_to_output(0.27)) - 0.27).abs() < 1e-14);
            // A fresh readout given the stored weights computes the same Q-values.
            let _ = m;
            let mut out = vec![0.0; 120];
            q.q_values(&rows, &mut out);
            let mut fresh = QReadout::new(&config, 2, &[-10.0, 10.0], 1.01, 9);
            let w = q.weights();
            let QReadout::Mlp(m) = &q else { unreachable!() };
            assert_eq!(w.len(), m.mlp.num_weights() + 2 * 2 + 2);
            fresh.set_weights(&w).unwrap();
            let mut again = vec![0.0; 120];
            fresh.q_values(&rows, &mut again);
            assert_eq!(out, again, "{precision:?}");
            assert!(fresh.set_weights(&w[..w.len() - 1]).is_err());
        }
    }
}
