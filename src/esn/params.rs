//! The reservoir's parameters (Table 5.1 and our extensions), their defaults and
//! their ranges: what a run config's `[memory]` of kind `reservoir` says.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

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
