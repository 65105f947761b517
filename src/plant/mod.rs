//! Plants: the CLSquare cart-pole and mountain car, the action-delay wrapper, and
//! the cost model shared by both (thesis §5.2; spec §1–§2).
//!
//! A plant is a set of pure functions over a parameter struct: it advances a state by
//! one control cycle under a constant force and classifies a state as working, goal or
//! failure. Episode length and delay are wrappers around it, not part of it.

mod cartpole;
mod delay;
mod mountain_car;

pub use cartpole::CartPole;
pub use delay::{ActionDelay, Delayed, QueueStart, Transition};
pub use mountain_car::MountainCar;

use rand::Rng;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// The largest state dimension of any plant, so states fit in stack arrays.
pub const MAX_STATE_DIM: usize = 4;

/// Where a state lies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Region {
    /// Inside the working region, outside the goal: the episode goes on.
    Working,
    /// Inside the goal: the episode ends as a success.
    Goal,
    /// Outside the working region: the episode ends as a failure.
    Failure,
}

impl Region {
    /// Whether an episode ends on entering this region under the thesis' reading
    /// (the goal ends it); [`GoalReading::ends`] under either reading.
    pub fn is_terminal(self) -> bool {
        self != Region::Working
    }

    /// Lower-case name as printed in CSV output.
    pub fn as_str(self) -> &'static str {
        match self {
            Region::Working => "working",
            Region::Goal => "goal",
            Region::Failure => "failure",
        }
    }
}

/// Whether entering the goal ends an episode (issue 18: a reading of the thesis,
/// declared per run). The thesis text ends it; CLSquare's NFQ cart-pole demo does not:
/// there a cycle inside the goal costs the goal cost and the episode goes on until it
/// leaves the working region or runs out of cycles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GoalReading {
    /// Entering the goal ends the episode as a success (today's runs).
    #[default]
    Terminal,
    /// The goal is a zero-cost part of the working region.
    NonTerminal,
}

impl GoalReading {
    /// The names accepted in configs.
    pub const NAMES: &'static str = "terminal, non_terminal";

    /// Whether a transition into `region` ends the episode.
    pub fn ends(self, region: Region) -> bool {
        match self {
            GoalReading::Terminal => region.is_terminal(),
            GoalReading::NonTerminal => region == Region::Failure,
        }
    }

    /// Whether this is the default reading (left out of serialised configs).
    pub fn is_terminal(&self) -> bool {
        *self == GoalReading::Terminal
    }
}

/// What a plant must provide. Implemented by [`CartPole`], [`MountainCar`] and the
/// [`Plant`] enum that holds either.
pub trait Dynamics {
    /// Number of state variables.
    fn state_dim(&self) -> usize;
    /// Names of the state variables, in state order, with units.
    fn state_names(&self) -> &'static [&'static str];
    /// The discrete forces [N] the agent chooses from.
    fn actions(&self) -> &[f64];
    /// Advance `state` by one control cycle with `force` held constant.
    fn step(&self, state: &mut [f64], force: f64);
    /// Classify a state.
    fn region(&self, state: &[f64]) -> Region;
    /// Draw a start state from the training distribution into `out`.
    fn sample_start<R: Rng + ?Sized>(&self, rng: &mut R, out: &mut [f64]);
    /// Per-dimension factors that bring the state to roughly [−1, 1] over the
    /// working region before it enters a function approximator (spec §3, decision).
    fn input_scale(&self) -> &[f64];
    /// Draw a state inside the goal (for hint-to-goal patterns): the positions uniform
    /// over the goal, each velocity uniform over `velocity_fraction` times the range
    /// that [`Dynamics::input_scale`] maps to [−1, 1].
    fn sample_goal<R: Rng + ?Sized>(&self, rng: &mut R, velocity_fraction: f64, out: &mut [f64]);
    /// Draw a start state that is neither in the goal nor outside the working
    /// region (a start that ends the episode before any action is no test).
    fn sample_working_start<R: Rng + ?Sized>(&self, rng: &mut R, out: &mut [f64]) {
        loop {
            self.sample_start(rng, out);
            if self.region(out) == Region::Working {
                return;
            }
        }
    }
}

/// Either plant, chosen by configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum Plant {
    /// The cart-pole of thesis §5.2.2 (`cart-pole` and `cart_pole` are accepted too).
    #[serde(rename = "cartpole", alias = "cart-pole", alias = "cart_pole")]
    CartPole(CartPole),
    /// The mountain car of thesis §5.2.1 (`mountain_car` accepted too).
    #[serde(alias = "mountain_car")]
    MountainCar(MountainCar),
}

impl Plant {
    /// The names accepted for a plant.
    pub const NAMES: &'static str = "cartpole, mountain-car";

    /// A plant with default parameters by name.
    pub fn by_name(name: &str) -> Result<Plant> {
        match name {
            "cartpole" | "cart-pole" => Ok(Plant::CartPole(CartPole::default())),
            "mountain-car" | "mountaincar" => Ok(Plant::MountainCar(MountainCar::default())),
            other => Err(Error::invalid("plant", other, Plant::NAMES)),
        }
    }

    /// The plant's name as used in configs.
    pub fn name(&self) -> &'static str {
        match self {
            Plant::CartPole(_) => "cartpole",
            Plant::MountainCar(_) => "mountain-car",
        }
    }

    /// The thesis' number of cycles per episode for this plant.
    pub fn default_cycles(&self) -> usize {
        match self {
            Plant::CartPole(_) => 200,
            Plant::MountainCar(_) => 300,
        }
    }

    /// Check the parameters.
    pub fn validate(&self) -> Result<()> {
        match self {
            Plant::CartPole(p) => p.validate(),
            Plant::MountainCar(p) => p.validate(),
        }
    }
}

macro_rules! delegate {
    ($self:ident, $p:ident => $e:expr) => {
        match $self {
            Plant::CartPole($p) => $e,
            Plant::MountainCar($p) => $e,
        }
    };
}

impl Dynamics for Plant {
    fn state_dim(&self) -> usize {
        delegate!(self, p => p.state_dim())
    }
    fn state_names(&self) -> &'static [&'static str] {
        delegate!(self, p => p.state_names())
    }
    fn actions(&self) -> &[f64] {
        delegate!(self, p => p.actions())
    }
    fn step(&self, state: &mut [f64], force: f64) {
        delegate!(self, p => p.step(state, force))
    }
    fn region(&self, state: &[f64]) -> Region {
        delegate!(self, p => p.region(state))
    }
    fn sample_start<R: Rng + ?Sized>(&self, rng: &mut R, out: &mut [f64]) {
        delegate!(self, p => p.sample_start(rng, out))
    }
    fn input_scale(&self) -> &[f64] {
        delegate!(self, p => p.input_scale())
    }
    fn sample_goal<R: Rng + ?Sized>(&self, rng: &mut R, velocity_fraction: f64, out: &mut [f64]) {
        delegate!(self, p => p.sample_goal(rng, velocity_fraction, out))
    }
}

/// Immediate costs of a transition, by the region it enters (thesis; CLSquare).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Costs {
    /// Cost of a transition that stays in the working region. Default 0.01.
    pub step: f64,
    /// Cost of the transition that enters the goal. Default 0.
    pub goal: f64,
    /// Cost of the transition that leaves the working region. Default 1.01.
    pub failure: f64,
}

impl Default for Costs {
    fn default() -> Self {
        Costs {
            step: 0.01,
            goal: 0.0,
            failure: 1.01,
        }
    }
}

impl Costs {
    /// The cost of a transition that ends in `region`.
    pub fn of(&self, region: Region) -> f64 {
        match region {
            Region::Working => self.step,
            Region::Goal => self.goal,
            Region::Failure => self.failure,
        }
    }

    /// An upper bound on any discounted cost-to-go: every step costs at most
    /// `step`, or the episode ends with `failure` or `goal`.
    pub fn q_bound(&self, gamma: f64) -> f64 {
        let running = self.step / (1.0 - gamma);
        running.max(self.failure).max(self.goal).max(self.step)
    }

    pub(crate) fn validate(&self) -> Result<()> {
        for (field, v) in [
            ("costs.step", self.step),
            ("costs.goal", self.goal),
            ("costs.failure", self.failure),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::invalid(field, v, "a finite number ≥ 0"));
            }
        }
        Ok(())
    }
}

/// Classic fourth-order Runge–Kutta over `substeps` equal sub-steps of a control
/// cycle of length `dt`, the force held constant (CLSquare integrates this way).
pub(crate) fn rk4<const N: usize>(deriv: impl Fn(&[f64; N]) -> [f64; N], y: &mut [f64; N], dt: f64, substeps: usize) {
    let h = dt / substeps as f64;
    for _ in 0..substeps {
        let k1 = deriv(y);
        let k2 = deriv(&add_scaled(y, &k1, h / 2.0));
        let k3 = deriv(&add_scaled(y, &k2, h / 2.0));
        let k4 = deriv(&add_scaled(y, &k3, h));
        for i in 0..N {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
}

fn add_scaled<const N: usize>(y: &[f64; N], k: &[f64; N], h: f64) -> [f64; N] {
    std::array::from_fn(|i| y[i] + h * k[i])
}

/// Check the common integration fields of a plant.
pub(crate) fn validate_integration(dt: f64, substeps: usize) -> Result<()> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(Error::invalid("plant.dt", dt, "a finite number > 0 [s]"));
    }
    if substeps == 0 {
        return Err(Error::invalid("plant.substeps", substeps, "an integer ≥ 1"));
    }
    Ok(())
}

/// Check that an interval is ordered and finite; the error names `field`.
pub fn validate_interval(field: &str, iv: [f64; 2]) -> Result<()> {
    if !(iv[0].is_finite() && iv[1].is_finite() && iv[0] <= iv[1]) {
        return Err(Error::invalid(
            field,
            format!("[{}, {}]", iv[0], iv[1]),
            "[low, high] with finite low ≤ high",
        ));
    }
    Ok(())
}

/// Check a list of actions.
pub(crate) fn validate_actions(actions: &[f64]) -> Result<()> {
    if actions.len() < 2 || actions.iter().any(|a| !a.is_finite()) {
        return Err(Error::invalid(
            "plant.actions",
            format!("{actions:?}"),
            "at least two finite forces [N]",
        ));
    }
    Ok(())
}

/// Check a per-dimension input scale.
pub(crate) fn validate_scale(scale: &[f64], dim: usize) -> Result<()> {
    if scale.len() != dim {
        return Err(Error::Dimension {
            what: "plant.input_scale".into(),
            expected: dim,
            actual: scale.len(),
        });
    }
    if scale.iter().any(|s| !(s.is_finite() && *s > 0.0)) {
        return Err(Error::invalid(
            "plant.input_scale",
            format!("{scale:?}"),
            "finite factors > 0",
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rk4_integrates_exponential_decay_to_fourth_order() {
        // y' = −y, y(0) = 1: exact y(1) = e^{-1}; RK4 with h = 0.1 errs by ~1e-7.
        let mut y = [1.0];
        rk4(|y| [-y[0]], &mut y, 1.0, 10);
        assert!((y[0] - (-1.0f64).exp()).abs() < 1e-6, "{}", y[0]);
    }

    #[test]
    fn q_bound_covers_running_and_failure_costs() {
        let c = Costs::default();
        assert!((c.q_bound(0.98) - 1.01).abs() < 1e-12);
        assert!((c.q_bound(0.995) - 2.0).abs() < 1e-9);
    }

    #[test]
    fn unknown_plant_name_lists_allowed_names() {
        let e = Plant::by_name("acrobot").unwrap_err().to_string();
        assert!(
            e.contains("acrobot") && e.contains("cartpole") && e.contains("mountain-car"),
            "{e}"
        );
    }
}
