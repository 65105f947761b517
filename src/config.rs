//! The one configuration of a learning run: plant, delay, memory, readout, protocol
//! and seed. Every field has a documented default; [`RunConfig::validate`] checks
//! every range in one place, and unknown keys are rejected when parsing.
//!
//! ```toml
//! seed = 0
//! delay = 10
//! episodes = 120
//!
//! [plant]
//! kind = "cartpole"
//!
//! [memory]
//! kind = "reservoir"
//! size = 20
//! spectral_radius = 0.4
//!
//! [readout]
//! kind = "mlp"
//! ```

use serde::{Deserialize, Serialize};

use crate::episode::Episode;
use crate::error::{Error, Result};
use crate::memory::MemoryConfig;
use crate::plant::{Costs, GoalReading, Plant, QueueStart};
use crate::readout::ReadoutConfig;

/// The fixed test set and how often it is run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TestConfig {
    /// Number of test start states, ≥ 1. Default 100 (thesis).
    pub size: usize,
    /// Seed of the test set: shared by every run, independent of the run's seed. Default 2015.
    pub seed: u64,
    /// A second, held-out set of test starts on which, after the last episode, the
    /// policy of the best episode (chosen on the test set above) and the final policy
    /// are evaluated: the best of many evaluations on one set is biased upwards, an
    /// evaluation on starts the choice never saw is not. Default: none (left out of
    /// the serialised config, so runs without it keep their cache keys).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub held_out: Option<HeldOutConfig>,
    /// A second test run after every episode beside the first, with starts of its own
    /// and its own episode length: another lab's test protocol (CLSquare's NFQ demo
    /// tests 10 starts of 500 cycles), reported beside ours. Default: none (left out
    /// of the serialised config).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub second: Option<SecondTestConfig>,
    /// Which of several episodes with the same best test is "the best episode" whose
    /// policy the held-out set evaluates. Default `first` (left out of the serialised
    /// config at its default). Training never depends on it.
    #[serde(skip_serializing_if = "BestTie::is_first")]
    pub best_tie: BestTie,
}

/// Among episodes whose test goal reach ties for the best (`test.best_tie`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum BestTie {
    /// The earliest: the policy that first reached the best score.
    #[default]
    First,
    /// The latest: the policy fitted to the most data among the equals.
    Last,
}

impl BestTie {
    fn is_first(&self) -> bool {
        *self == BestTie::First
    }

    /// Whether an episode scoring `score` replaces the best so far, `best`.
    pub fn replaces(self, score: f64, best: f64) -> bool {
        match self {
            BestTie::First => score > best,
            BestTie::Last => score >= best,
        }
    }
}

impl Default for TestConfig {
    fn default() -> Self {
        TestConfig {
            size: 100,
            seed: 2015,
            held_out: None,
            second: None,
            best_tie: BestTie::First,
        }
    }
}

/// The second test set: `size` starts drawn uniformly from `start_box` (one
/// [low, high] per state variable, in the plant's state order; a draw outside the
/// working region or in the goal is redrawn), each run for `cycles` cycles.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SecondTestConfig {
    /// Number of starts, ≥ 1.
    pub size: usize,
    /// Its seed.
    pub seed: u64,
    /// Cycles per test episode, ≥ 1.
    pub cycles: usize,
    /// One [low, high] per state variable.
    pub start_box: Vec<[f64; 2]>,
}

/// The held-out test set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct HeldOutConfig {
    /// Number of held-out starts, ≥ 1. Default 1000 (so that one start is 0.1 %).
    pub size: usize,
    /// Its seed, which must differ from the test set's. Default 2016.
    pub seed: u64,
    /// A goal-reach threshold [%]: the policy of the first episode whose test reaches
    /// it is evaluated on the held-out starts too, so that "reaches 80 % after E
    /// episodes" (fig 5.10) can be checked on starts that did not pick the episode.
    /// Default: none (left out of the serialised config, so no cell changed its key).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub first_reaching: Option<f64>,
}

impl Default for HeldOutConfig {
    fn default() -> Self {
        HeldOutConfig {
            size: 1000,
            seed: 2016,
            first_reaching: None,
        }
    }
}

/// Hint-to-goal (Riedmiller 2005; CLSquare's `hint2goal`): artificial patterns whose
/// state lies in the goal, with target 0 for every action, added to the pattern set of
/// every Q iteration, so that the Q-function is anchored at the goal before the
/// learner has reached it. The count and the velocities are our choices (the NFQ
/// papers do not give them): the states are drawn once per run from their own random
/// stream, positions uniform over the goal and velocities uniform over a share of the
/// range the input scaling maps to [−1, 1]. What a hint's features are for each memory
/// is [`crate::memory::Memory::hint_features`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct HintToGoal {
    /// Hint states, each one pattern per action, ≥ 1. Default 100.
    pub states: usize,
    /// Velocities uniform in ±`velocity_fraction` / input scale, in (0, 1]. Default
    /// 1/3: ±1 rad/s and ±1 m/s on the cart-pole, ±1 m/s on the mountain car.
    pub velocity_fraction: f64,
}

impl Default for HintToGoal {
    fn default() -> Self {
        HintToGoal {
            states: 100,
            velocity_fraction: 1.0 / 3.0,
        }
    }
}

/// One learning run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunConfig {
    /// The plant and its parameters.
    pub plant: Plant,
    /// Action delay d in cycles. Default 0.
    #[serde(default)]
    pub delay: usize,
    /// The force that fills the delay queue at every episode start [N]. Default 0.
    #[serde(default)]
    pub null_action: f64,
    /// What the delay queue holds at an episode start: `null_action` (default; left out
    /// of the serialised config), `wait` or `first_choice` ([`QueueStart`]).
    #[serde(default, skip_serializing_if = "QueueStart::is_null_action")]
    pub delay_queue: QueueStart,
    /// Whether entering the goal ends an episode: `terminal` (default; left out of the
    /// serialised config) or `non_terminal` ([`GoalReading`]).
    #[serde(default, skip_serializing_if = "GoalReading::is_terminal")]
    pub goal: GoalReading,
    /// Hint-to-goal patterns. Default: none (left out of the serialised config).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hint_to_goal: Option<HintToGoal>,
    /// The run's seed: draws the reservoir, the MLP's initial weights, the training
    /// starts and the exploration. Default 0.
    #[serde(default)]
    pub seed: u64,
    /// Training episodes (one Q iteration after each), ≥ 1. Default 120.
    #[serde(default = "default_episodes")]
    pub episodes: usize,
    /// Cycles per episode (training and test), ≥ 1. Default: the plant's (cart-pole 200,
    /// mountain car 300).
    #[serde(default)]
    pub cycles: Option<usize>,
    /// Discount γ in [0, 1). Default 0.98.
    #[serde(default = "default_gamma")]
    pub gamma: f64,
    /// Probability of a uniformly random action while training, in [0, 1]. Default 0.
    #[serde(default)]
    pub epsilon: f64,
    /// Transition costs.
    #[serde(default)]
    pub costs: Costs,
    /// What the learner remembers. Default: a reservoir.
    #[serde(default)]
    pub memory: MemoryConfig,
    /// The trained part of the Q-function. Default: MLP.
    #[serde(default)]
    pub readout: ReadoutConfig,
    /// The test set.
    #[serde(default)]
    pub test: TestConfig,
    /// After the last episode, record the greedy test run from this test start (an
    /// index into the test set) in the run record, for figures of a learned policy.
    /// Default: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trace_start: Option<usize>,
    /// Not in the thesis (issue 39): measure the reservoir before the first episode and
    /// train on nothing when it carries none of its input ([`crate::screen`]).
    /// Default: none (left out of the serialised config).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub screen: Option<crate::screen::ScreenConfig>,
}

fn default_episodes() -> usize {
    120
}

fn default_gamma() -> f64 {
    0.98
}

impl RunConfig {
    /// A run with every default on `plant`.
    pub fn new(plant: Plant) -> Self {
        RunConfig {
            plant,
            delay: 0,
            null_action: 0.0,
            delay_queue: QueueStart::NullAction,
            goal: GoalReading::Terminal,
            hint_to_goal: None,
            seed: 0,
            episodes: default_episodes(),
            cycles: None,
            gamma: default_gamma(),
            epsilon: 0.0,
            costs: Costs::default(),
            memory: MemoryConfig::default(),
            readout: ReadoutConfig::default(),
            test: TestConfig::default(),
            trace_start: None,
            screen: None,
        }
    }

    /// Parse TOML and validate. Syntax errors, unknown keys and wrong types come back
    /// with line and column; range errors name the field.
    pub fn from_toml(text: &str) -> Result<Self> {
        let config: RunConfig = toml::from_str(text).map_err(|e| Error::Parse(e.to_string()))?;
        config.validate()?;
        Ok(config)
    }

    /// The TOML form of this config.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a run config always serialises")
    }

    /// Cycles per episode.
    pub fn cycles(&self) -> usize {
        self.cycles.unwrap_or_else(|| self.plant.default_cycles())
    }

    /// The rules of this run's episodes (training and test).
    pub fn episode(&self) -> Episode {
        Episode {
            cycles: self.cycles(),
            delay: self.delay,
            null_action: self.null_action,
            queue: self.delay_queue,
            goal: self.goal,
        }
    }

    /// The learner's conventional name (`esfq`, `nfq-delay-line`, …).
    pub fn learner_name(&self) -> String {
        self.memory.learner_name(matches!(self.readout, ReadoutConfig::Mlp(_)))
    }

    /// Check every range; the error names the field and the allowed values.
    pub fn validate(&self) -> Result<()> {
        self.plant.validate()?;
        self.costs.validate()?;
        self.memory.validate()?;
        self.readout.validate()?;
        if let Some(s) = &self.screen {
            s.validate()?;
            if !matches!(self.memory, MemoryConfig::Reservoir(_)) {
                return Err(Error::invalid(
                    "screen",
                    "set for a memory that is not a reservoir",
                    "a reservoir memory (the screen measures an echo state network)",
                ));
            }
        }
        if self.delay > 10_000 {
            return Err(Error::invalid("delay", self.delay, "0 … 10000 cycles"));
        }
        if !self.null_action.is_finite() {
            return Err(Error::invalid("null_action", self.null_action, "a finite force [N]"));
        }
        if self.episodes == 0 {
            return Err(Error::invalid("episodes", 0, "an integer ≥ 1"));
        }
        if self.cycles == Some(0) {
            return Err(Error::invalid("cycles", 0, "an integer ≥ 1"));
        }
        // Under the null-action queue the first chosen force acts at cycle d: at or
        // beyond the episode's length no choice ever acts, and the run measures nothing.
        if self.delay_queue == QueueStart::NullAction && self.delay >= self.cycles() {
            return Err(Error::invalid(
                "delay",
                self.delay,
                &format!(
                    "0 … {}: below the episode's {} cycles, or no chosen force ever acts (delay_queue = \"null_action\")",
                    self.cycles() - 1,
                    self.cycles()
                ),
            ));
        }
        if !(0.0..1.0).contains(&self.gamma) {
            return Err(Error::invalid("gamma", self.gamma, "[0, 1)"));
        }
        if !(0.0..=1.0).contains(&self.epsilon) {
            return Err(Error::invalid("epsilon", self.epsilon, "[0, 1]"));
        }
        if let Some(h) = &self.hint_to_goal {
            if h.states == 0 {
                return Err(Error::invalid("hint_to_goal.states", 0, "an integer ≥ 1"));
            }
            if !(h.velocity_fraction > 0.0 && h.velocity_fraction <= 1.0) {
                return Err(Error::invalid(
                    "hint_to_goal.velocity_fraction",
                    h.velocity_fraction,
                    "(0, 1]",
                ));
            }
        }
        if self.test.size == 0 {
            return Err(Error::invalid("test.size", 0, "an integer ≥ 1"));
        }
        if let Some(h) = &self.test.held_out {
            if h.size == 0 {
                return Err(Error::invalid("test.held_out.size", 0, "an integer ≥ 1"));
            }
            if let Some(t) = h.first_reaching
                && !(t > 0.0 && t <= 100.0)
            {
                return Err(Error::invalid(
                    "test.held_out.first_reaching",
                    t,
                    "(0, 100] % of the test starts",
                ));
            }
            if h.seed == self.test.seed {
                return Err(Error::invalid(
                    "test.held_out.seed",
                    h.seed,
                    &format!(
                        "a seed other than test.seed = {} (else it is the same set)",
                        self.test.seed
                    ),
                ));
            }
        }
        if let Some(t) = &self.test.second {
            if t.size == 0 {
                return Err(Error::invalid("test.second.size", 0, "an integer ≥ 1"));
            }
            if t.cycles == 0 {
                return Err(Error::invalid("test.second.cycles", 0, "an integer ≥ 1"));
            }
            use crate::plant::Dynamics;
            let n = self.plant.state_dim();
            if t.start_box.len() != n {
                return Err(Error::invalid(
                    "test.second.start_box",
                    format!("{} intervals", t.start_box.len()),
                    &format!(
                        "{n} intervals, one per state variable ({})",
                        self.plant.state_names().join(", ")
                    ),
                ));
            }
            for iv in &t.start_box {
                crate::plant::validate_interval("test.second.start_box", *iv)?;
            }
        }
        if let Some(i) = self.trace_start
            && i >= self.test.size
        {
            return Err(Error::invalid(
                "trace_start",
                i,
                &format!("an index below test.size = {}", self.test.size),
            ));
        }
        if let MemoryConfig::Reservoir(reservoir) = &self.memory
            && reservoir.washout >= self.cycles()
        {
            return Err(Error::invalid(
                "memory.washout",
                reservoir.washout,
                &format!("fewer than the {} cycles of an episode", self.cycles()),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::esn::Activation;

    #[test]
    fn minimal_config_takes_every_default() {
        let c = RunConfig::from_toml("[plant]\nkind = \"cartpole\"\n").unwrap();
        assert_eq!(c, RunConfig::new(Plant::by_name("cartpole").unwrap()));
        assert_eq!(c.cycles(), 200);
        assert_eq!(c.learner_name(), "esfq");
    }

    #[test]
    fn nested_fields_parse() {
        let c = RunConfig::from_toml(
            "delay = 2\nepsilon = 0.1\n[plant]\nkind = \"mountain-car\"\nstart_position = [-0.6, -0.4]\n\
             [memory]\nkind = \"reservoir\"\nsize = 20\nactivation = \"tanh\"\nwashout = 30\n\
             [readout]\nkind = \"ridge\"\nregularization = 10.0\n",
        )
        .unwrap();
        assert_eq!(c.cycles(), 300);
        assert_eq!(c.learner_name(), "esfq-ridge");
        match &c.memory {
            MemoryConfig::Reservoir(reservoir) => {
                assert_eq!(reservoir.activation, Activation::Tanh);
                assert_eq!(reservoir.washout, 30);
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn unknown_key_is_named_with_its_line() {
        let e = RunConfig::from_toml(
            "[plant]\nkind = \"cartpole\"\n\n[memory]\nkind = \"reservoir\"\nspectral_raduis = 0.5\n",
        )
        .unwrap_err()
        .to_string();
        // The table is located, and the message lists the keys it accepts.
        assert!(
            e.contains("spectral_raduis") && e.contains("line 4") && e.contains("`spectral_radius`"),
            "{e}"
        );
    }

    #[test]
    fn unknown_plant_kind_lists_the_allowed_kinds() {
        let e = RunConfig::from_toml("[plant]\nkind = \"acrobot\"\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("acrobot") && e.contains("cartpole") && e.contains("mountain-car"),
            "{e}"
        );
    }

    /// Kinds are accepted in either spelling the prose uses (hyphen or underscore) and
    /// serialised in one, so no cell's key depends on how its file spelled them.
    #[test]
    fn kinds_accept_hyphens_and_underscores_and_serialise_one_spelling() {
        let canonical =
            RunConfig::from_toml("[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"delay_line\"\n").unwrap();
        for (plant, memory) in [("cart-pole", "delay-line"), ("cart_pole", "delay_line")] {
            let c =
                RunConfig::from_toml(&format!("[plant]\nkind = \"{plant}\"\n[memory]\nkind = \"{memory}\"\n")).unwrap();
            assert_eq!(c, canonical);
            assert_eq!(c.to_toml(), canonical.to_toml());
        }
        let m =
            RunConfig::from_toml("[plant]\nkind = \"mountain_car\"\n[memory]\nkind = \"augmented-state\"\n").unwrap();
        assert!(m.to_toml().contains("mountain-car") && m.to_toml().contains("augmented_state"));
    }

    #[test]
    fn gamma_must_be_below_one() {
        let e = RunConfig::from_toml("gamma = 1.0\n[plant]\nkind = \"cartpole\"\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("gamma") && e.contains("[0, 1)"), "{e}");
    }

    /// Values that would make a run measure nothing are refused by field, with the
    /// bound: a delay no chosen force outlives, and empty test sets or trainings.
    #[test]
    fn inputs_that_cannot_mean_what_they_say_are_refused_by_field() {
        let e = |text: &str| {
            RunConfig::from_toml(&format!("{text}\n[plant]\nkind = \"cartpole\"\n"))
                .unwrap_err()
                .to_string()
        };
        let d = e("delay = 400");
        assert!(
            d.contains("delay") && d.contains("400") && d.contains("0 … 199") && d.contains("200 cycles"),
            "{d}"
        );
        let d = e("delay = 30\ncycles = 30");
        assert!(d.contains("0 … 29"), "{d}");
        // Under the first-choice queue the first choice acts at once: allowed.
        assert!(
            RunConfig::from_toml("delay = 400\ndelay_queue = \"first_choice\"\n[plant]\nkind = \"cartpole\"\n").is_ok()
        );
        assert!(RunConfig::from_toml("delay = 199\n[plant]\nkind = \"cartpole\"\n").is_ok());
        assert!(e("episodes = 0").contains("episodes"));
        assert!(e("[test]\nsize = 0").contains("test.size"));
        assert!(e("[test.held_out]\nsize = 0").contains("test.held_out.size"));
        assert!(e("cycles = 0").contains("cycles"));
    }

    #[test]
    fn sparsity_of_one_is_rejected() {
        let e = RunConfig::from_toml(
            "[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"reservoir\"\nreservoir_sparsity = 1.0\n",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("memory.reservoir_sparsity") && e.contains("[0, 1)"), "{e}");
    }

    #[test]
    fn washout_must_leave_patterns() {
        let e = RunConfig::from_toml(
            "cycles = 20\n[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"reservoir\"\nwashout = 20\n",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("memory.washout"), "{e}");
    }

    #[test]
    fn a_held_out_set_is_left_out_until_asked_for_and_must_differ_from_the_test_set() {
        let mut c = RunConfig::new(Plant::by_name("cartpole").unwrap());
        assert!(
            !c.to_toml().contains("held_out"),
            "a run without it keeps its cache key"
        );
        c.test.held_out = Some(HeldOutConfig::default());
        assert_eq!(RunConfig::from_toml(&c.to_toml()).unwrap(), c);
        c.test.held_out = Some(HeldOutConfig {
            size: 10,
            seed: 2015,
            first_reaching: None,
        });
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains("test.held_out.seed") && e.contains("2015"), "{e}");
    }

    #[test]
    fn the_readings_are_left_out_at_their_defaults_and_parse_by_name() {
        let c = RunConfig::new(Plant::by_name("cartpole").unwrap());
        let text = c.to_toml();
        for key in ["delay_queue =", "goal = \"", "hint_to_goal"] {
            assert!(!text.contains(key), "{key} in {text}");
        }
        let r = RunConfig::from_toml(
            "delay_queue = \"wait\"\ngoal = \"non_terminal\"\n[hint_to_goal]\nstates = 7\n[plant]\nkind = \"cartpole\"\n",
        )
        .unwrap();
        assert_eq!((r.delay_queue, r.goal), (QueueStart::Wait, GoalReading::NonTerminal));
        assert_eq!(r.hint_to_goal.as_ref().map(|h| h.states), Some(7));
        assert_eq!(r.episode().decisions(), 200, "no delay, nothing to wait for");
        assert_eq!(RunConfig::from_toml(&r.to_toml()).unwrap(), r);
        let e = RunConfig::from_toml("delay_queue = \"later\"\n[plant]\nkind = \"cartpole\"\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("later") && e.contains("first_choice"), "{e}");
        let e = RunConfig::from_toml("[hint_to_goal]\nvelocity_fraction = 2.0\n[plant]\nkind = \"cartpole\"\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("hint_to_goal.velocity_fraction") && e.contains("(0, 1]"),
            "{e}"
        );
    }

    #[test]
    fn config_round_trips_through_toml() {
        let mut c = RunConfig::new(Plant::by_name("mountain-car").unwrap());
        c.memory = MemoryConfig::DelayLine { length: Some(3) };
        assert_eq!(RunConfig::from_toml(&c.to_toml()).unwrap(), c);
    }
}
