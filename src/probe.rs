//! Task probes (issue 19): can what a delayed plant hides be read out of a memory's
//! features at all? Trajectories of the delayed plant under a fixed behaviour (uniformly
//! random forces, or a learned greedy policy, [`Behaviour`]) are fed to a memory, and
//! cross-validated linear decoders
//! ([`crate::decode`]) are fitted from its features to what the Markov state needs:
//! the current scaled plant state s_t, each force still in flight (chosen, not yet
//! applied, the part the plant does not show) and past states s_{t−k}. The augmented
//! state holds the first two exactly, so it is the reference; a learning curve cannot
//! tell a memory that lacks them from a readout that fails to use them, a probe can.

use nalgebra::DMatrix;
use rand::Rng;

use crate::decode::{Decoder, r_squared};
use crate::evaluation::scale_into;
use crate::learner::Actor;
use crate::memory::{Memory, MemoryConfig};
use crate::plant::{Delayed, Dynamics, Plant};
use crate::rng::{Stream, stream};
use crate::{Error, Result};

/// How a probe is run.
#[derive(Debug, Clone, PartialEq)]
pub struct ProbeConfig {
    /// Action delay d of the plant.
    pub delay: usize,
    /// Episodes of the behaviour policy.
    pub episodes: usize,
    /// Longest episode [cycles]; an episode also ends where the plant fails or
    /// reaches the goal.
    pub cycles: usize,
    /// The largest k of the past states decoded (s_{t−1} … s_{t−K}).
    pub max_past: usize,
    /// Contiguous folds of the cross-validation.
    pub folds: usize,
    /// Ridge penalty of the decoders.
    pub ridge: f64,
    /// Seed of the behaviour (starts and forces) and of the memory's own draw.
    pub seed: u64,
}

impl Default for ProbeConfig {
    fn default() -> Self {
        ProbeConfig {
            delay: 1,
            episodes: 100,
            cycles: 200,
            max_past: 5,
            folds: 5,
            ridge: 1e-6,
            seed: 0,
        }
    }
}

/// Who chooses the forces of the probed trajectories.
pub enum Behaviour<'a> {
    /// Uniformly random forces.
    Random,
    /// A learned greedy policy on its own memory's features (the [`Actor`] of a
    /// learner with its readout's weights set, run on the same plant and delay); with probability
    /// `epsilon` a uniformly random force instead. Its forces depend on the states
    /// it saw, so a memory of past states holds some of the forces in flight, which
    /// under random forces no memory of states can.
    Learned { actor: Actor<'a>, epsilon: f64 },
}

/// Cross-validated R² of each decoded quantity.
#[derive(Debug, Clone, PartialEq)]
pub struct ProbeResult {
    /// Rows (cycles) decoded from.
    pub rows: usize,
    /// s_t, per state variable.
    pub state: Vec<f64>,
    /// The forces in flight, the one to act next first (d entries).
    pub in_flight: Vec<f64>,
    /// s_{t−k} for k = 1 … K, the mean over the state variables.
    pub past: Vec<f64>,
}

impl ProbeResult {
    /// The decoded quantities by name (`state`, `in_flight`, `past`), in that order.
    pub fn targets(&self) -> [(&'static str, &[f64]); 3] {
        [
            ("state", &self.state),
            ("in_flight", &self.in_flight),
            ("past", &self.past),
        ]
    }
}

/// Probe `memory` on `plant` behind `c.delay` cycles under uniformly random forces.
/// Rows are the cycles from max(washout, K) on, where every target exists within the
/// episode.
pub fn probe(memory: &MemoryConfig, plant: &Plant, c: &ProbeConfig) -> Result<ProbeResult> {
    probe_under(memory, plant, c, &mut Behaviour::Random)
}

/// As [`probe`], with the forces chosen by `behaviour`. The starts (and a learned
/// behaviour's ε draws) come from the probe's seed, so every memory probed with the
/// same seed and behaviour sees the same trajectories.
pub fn probe_under(
    memory: &MemoryConfig,
    plant: &Plant,
    c: &ProbeConfig,
    behaviour: &mut Behaviour,
) -> Result<ProbeResult> {
    if c.folds < 2 {
        return Err(Error::invalid("folds", c.folds, "at least 2"));
    }
    if let Behaviour::Learned { actor, epsilon } = behaviour {
        let lc = actor.config();
        if lc.delay != c.delay {
            return Err(Error::invalid(
                "learned behaviour: delay",
                format!("a run at d = {}", lc.delay),
                &format!("a run at the probe's d = {}", c.delay),
            ));
        }
        if lc.plant != *plant {
            return Err(Error::invalid(
                "learned behaviour: plant",
                format!("{:?}", lc.plant),
                &format!("the probe's plant, {plant:?}"),
            ));
        }
        if lc.null_action != 0.0 || lc.delay_queue != crate::plant::QueueStart::NullAction {
            return Err(Error::invalid(
                "learned behaviour: delay queue",
                format!("null action {} with queue reading {:?}", lc.null_action, lc.delay_queue),
                "the literal reading with null action 0, as the probe fills its queue",
            ));
        }
        if lc.goal != crate::plant::GoalReading::Terminal {
            return Err(Error::invalid(
                "learned behaviour: goal",
                "a run whose goal is not terminal",
                "a run under the terminal goal, as the probe ends an episode in the goal",
            ));
        }
        if !(0.0..=1.0).contains(epsilon) {
            return Err(Error::invalid("epsilon", *epsilon, "in [0, 1]"));
        }
    }
    let n = plant.state_dim();
    let forces = plant.actions().to_vec();
    let max_force = forces.iter().fold(0.0f64, |m, a| m.max(a.abs())).max(f64::MIN_POSITIVE);
    let mem = Memory::new(memory, n, c.delay, 0.0, c.seed)?;
    let first = mem.washout().max(c.max_past);
    let (d, k_max, f) = (c.delay, c.max_past, mem.feature_dim());
    let width = n + d + k_max * n;
    let (mut x, mut y): (Vec<f64>, Vec<f64>) = (Vec::new(), Vec::new());
    let mut rng = stream(c.seed, Stream::ProbeBehaviour);
    let mut start = vec![0.0; n];
    let mut scaled = vec![0.0; n];
    for _ in 0..c.episodes {
        plant.sample_working_start(&mut rng, &mut start);
        let mut env = Delayed::new(plant.clone(), d, 0.0);
        env.reset(&start);
        scale_into(env.state(), plant.input_scale(), &mut scaled);
        let mut tracker = mem.start(&scaled);
        if let Behaviour::Learned { actor, .. } = behaviour {
            actor.start(&scaled);
        }
        // The episode's scaled states so far, row-major (one allocation per episode).
        let mut history: Vec<f64> = scaled.clone();
        for t in 1..=c.cycles {
            let a = match behaviour {
                Behaviour::Random => rng.random_range(0..forces.len()),
                Behaviour::Learned { actor, epsilon } => {
                    let greedy = actor.choose();
                    if *epsilon > 0.0 && rng.random::<f64>() < *epsilon {
                        rng.random_range(0..forces.len())
                    } else {
                        greedy
                    }
                }
            };
            let force = forces[a];
            let region = env.step(force).region;
            scale_into(env.state(), plant.input_scale(), &mut scaled);
            mem.observe(&mut tracker, &scaled, &[force / max_force]);
            if let Behaviour::Learned { actor, .. } = behaviour {
                actor.observe(&scaled, a);
            }
            history.extend_from_slice(&scaled);
            if region.is_terminal() {
                break;
            }
            if t < first {
                continue;
            }
            x.extend_from_slice(tracker.features());
            y.extend_from_slice(&scaled);
            y.extend(env.delay().pending().map(|a| a / max_force));
            for k in 1..=k_max {
                y.extend_from_slice(&history[(t - k) * n..(t - k + 1) * n]);
            }
        }
    }
    let rows = x.len() / f.max(1);
    if rows < 2 * c.folds {
        return Err(Error::invalid(
            "probe rows",
            rows,
            "at least 2 per fold: more episodes or a shorter washout",
        ));
    }
    let xm = DMatrix::from_row_slice(rows, f, &x);
    let ym = DMatrix::from_row_slice(rows, width, &y);
    // Out-of-fold predictions over contiguous blocks of rows (whole stretches of
    // episodes, so a decoder is scored on cycles it was not fitted on).
    let mut predicted = DMatrix::zeros(rows, width);
    for fold in 0..c.folds {
        let (lo, hi) = (fold * rows / c.folds, (fold + 1) * rows / c.folds);
        let train: Vec<usize> = (0..rows).filter(|r| *r < lo || *r >= hi).collect();
        let dec = Decoder::fit(&xm.select_rows(&train), &ym.select_rows(&train), c.ridge)?;
        let held: Vec<usize> = (lo..hi).collect();
        let p = dec.predict(&xm.select_rows(&held));
        for (i, r) in held.iter().enumerate() {
            predicted.row_mut(*r).copy_from(&p.row(i));
        }
    }
    let r2 = |col: usize| {
        let yc: Vec<f64> = ym.column(col).iter().copied().collect();
        let pc: Vec<f64> = predicted.column(col).iter().copied().collect();
        r_squared(&yc, &pc)
    };
    let state = (0..n).map(r2).collect();
    let in_flight = (0..d).map(|j| r2(n + j)).collect();
    let past = (0..k_max)
        .map(|k| (0..n).map(|j| r2(n + d + k * n + j)).sum::<f64>() / n as f64)
        .collect();
    Ok(ProbeResult {
        rows,
        state,
        in_flight,
        past,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::esn::ReservoirParams;

    fn cartpole() -> Plant {
        Plant::by_name("cartpole").unwrap()
    }

    fn config(delay: usize) -> ProbeConfig {
        ProbeConfig {
            delay,
            episodes: 60,
            max_past: 4,
            ..ProbeConfig::default()
        }
    }

    #[test]
    fn the_augmented_state_decodes_the_state_and_its_forces_in_flight_exactly() {
        let p = probe(&MemoryConfig::AugmentedState { length: None }, &cartpole(), &config(3)).unwrap();
        assert_eq!(p.in_flight.len(), 3);
        for r in p.state.iter().chain(&p.in_flight) {
            assert!((r - 1.0).abs() < 1e-6, "{p:?}");
        }
    }

    /// A learner whose policy is bang-bang on the pole angle: a memoryless linear
    /// readout with Q(a₀) = θ and Q(a₁) = −θ (scaled), so the greedy force depends on
    /// θ only and the force in flight is a function of the last state.
    fn bang_bang(delay: usize) -> crate::learner::Learner {
        let c = crate::config::RunConfig::from_toml(&format!(
            "delay = {delay}\nmemory = {{ kind = \"delay_line\", length = 0 }}\nreadout = {{ kind = \"ridge\" }}\n[plant]\nkind = \"cartpole\"\n"
        ))
        .unwrap();
        let mut l = crate::learner::Learner::new(&c).unwrap();
        // actions × (4 features + bias); θ is the first state variable.
        let mut w = vec![0.0; 2 * 5];
        w[0] = 1.0;
        w[5] = -1.0;
        l.set_readout_weights(&w).unwrap();
        l
    }

    #[test]
    fn under_a_learned_policy_a_memory_of_states_holds_the_force_in_flight() {
        let c = ProbeConfig {
            episodes: 40,
            ..config(1)
        };
        let memory = MemoryConfig::DelayLine { length: Some(1) };
        let random = probe(&memory, &cartpole(), &c).unwrap();
        let mut l = bang_bang(1);
        let learned = probe_under(
            &memory,
            &cartpole(),
            &c,
            &mut Behaviour::Learned {
                actor: l.actor(),
                epsilon: 0.0,
            },
        )
        .unwrap();
        // Random forces are independent of every state; the policy's follow θ.
        assert!(random.in_flight[0] < 0.05, "{random:?}");
        assert!(learned.in_flight[0] > 0.3, "{learned:?}");
        assert_ne!(random.rows, learned.rows);
        // A run at another delay cannot be the behaviour of this probe.
        let mut other = bang_bang(2);
        let e = probe_under(
            &memory,
            &cartpole(),
            &c,
            &mut Behaviour::Learned {
                actor: other.actor(),
                epsilon: 0.0,
            },
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("learned behaviour: delay") && e.contains("d = 2"), "{e}");
    }

    #[test]
    fn the_delay_line_decodes_its_past_states_exactly() {
        let c = config(2);
        let p = probe(&MemoryConfig::DelayLine { length: Some(4) }, &cartpole(), &c).unwrap();
        // Exactly up to the decoders' small penalty.
        for r in p.state.iter().chain(&p.past) {
            assert!((r - 1.0).abs() < 1e-6, "{p:?}");
        }
        // A memoryless learner has only s_t: the forces in flight are not in it exactly.
        let m = probe(&MemoryConfig::DelayLine { length: Some(0) }, &cartpole(), &c).unwrap();
        assert!(m.in_flight.iter().all(|r| *r < 0.99), "{m:?}");
    }

    #[test]
    fn a_reservoir_probe_is_deterministic_and_bounded() {
        let c = config(1);
        let r = MemoryConfig::Reservoir(ReservoirParams::default());
        let a = probe(&r, &cartpole(), &c).unwrap();
        assert_eq!(a, probe(&r, &cartpole(), &c).unwrap());
        // Random forces topple the pole within a few dozen cycles from these starts,
        // and the washout of 10 drops each episode's first cycles.
        assert!(a.rows > 20, "{a:?}");
        assert!(
            a.state
                .iter()
                .chain(&a.in_flight)
                .chain(&a.past)
                .all(|v| *v <= 1.0 + 1e-12)
        );
        assert!(probe(&r, &cartpole(), &ProbeConfig { folds: 1, ..c }).is_err());
    }
}
