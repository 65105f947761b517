//! Action delay (spec §2): the force chosen at cycle t acts on the plant at cycle
//! t + d. A FIFO of length d holds the chosen-but-not-yet-applied forces. What it holds
//! at an episode start the thesis does not say (spec §9); [`QueueStart`] names the
//! three readings. The literal one fills it with the null action, so for the first d
//! cycles the plant runs under that force whatever the agent does.

use std::collections::VecDeque;

use serde::{Deserialize, Serialize};

use super::{Dynamics, MAX_STATE_DIM, Region};

/// What the delay queue holds when an episode starts (issue 18: a reading, declared
/// per run).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum QueueStart {
    /// d copies of the null action: the plant moves from the first cycle, the agent's
    /// first choice acts at cycle d (today's runs).
    #[default]
    NullAction,
    /// Nothing: the plant stands still until the agent's first d choices are queued,
    /// then moves under them in order. The agent decides d cycles blind from the start
    /// state, and no start is lost before its first choice acts. An episode gets d
    /// decisions more than it has plant cycles (see [`QueueStart::decisions`]).
    Wait,
    /// d copies of the agent's first choice: that force acts at once and for the first
    /// d + 1 cycles.
    FirstChoice,
}

impl QueueStart {
    /// The names accepted in configs.
    pub const NAMES: &'static str = "null_action, wait, first_choice";

    /// Whether this is the default reading (left out of serialised configs).
    pub fn is_null_action(&self) -> bool {
        *self == QueueStart::NullAction
    }

    /// Decisions in an episode of `cycles` plant cycles behind `delay`: under
    /// [`QueueStart::Wait`] the d decisions while the plant stands still come on top,
    /// so that the plant runs as many cycles under every reading.
    pub fn decisions(self, cycles: usize, delay: usize) -> usize {
        match self {
            QueueStart::Wait => cycles + delay,
            QueueStart::NullAction | QueueStart::FirstChoice => cycles,
        }
    }
}

/// The FIFO of pending actions.
#[derive(Debug, Clone)]
pub struct ActionDelay {
    queue: VecDeque<f64>,
    delay: usize,
    null_action: f64,
    start: QueueStart,
    /// No choice queued since the last reset.
    fresh: bool,
}

impl ActionDelay {
    /// A delay of `delay` cycles, pre-filled with `null_action`.
    pub fn new(delay: usize, null_action: f64) -> Self {
        Self::with_start(delay, null_action, QueueStart::NullAction)
    }

    /// A delay of `delay` cycles whose queue starts as `start` says.
    pub fn with_start(delay: usize, null_action: f64, start: QueueStart) -> Self {
        let mut d = ActionDelay {
            queue: VecDeque::with_capacity(delay + 1),
            delay,
            null_action,
            start,
            fresh: true,
        };
        d.reset();
        d
    }

    /// Refill the queue for an episode start.
    pub fn reset(&mut self) {
        self.queue.clear();
        if self.start == QueueStart::NullAction {
            self.queue.extend(std::iter::repeat_n(self.null_action, self.delay));
        }
        self.fresh = true;
    }

    /// Queue the action chosen now; return the one that acts on the plant now, or
    /// `None` while the plant waits for the queue to fill ([`QueueStart::Wait`]).
    pub fn push(&mut self, chosen: f64) -> Option<f64> {
        if self.fresh && self.start == QueueStart::FirstChoice {
            self.queue.extend(std::iter::repeat_n(chosen, self.delay));
        }
        self.fresh = false;
        self.queue.push_back(chosen);
        if self.queue.len() > self.delay {
            self.queue.pop_front()
        } else {
            None
        }
    }

    /// How the queue starts.
    pub fn start(&self) -> QueueStart {
        self.start
    }

    /// The delay d in cycles.
    pub fn delay(&self) -> usize {
        self.delay
    }

    /// The pending actions, the one to act next first.
    pub fn pending(&self) -> impl ExactSizeIterator<Item = f64> + '_ {
        self.queue.iter().copied()
    }
}

/// What one cycle of a delayed plant did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition {
    /// The force that acted on the plant this cycle [N]; `None` if the plant stood
    /// still, waiting for its queue to fill ([`QueueStart::Wait`]).
    pub applied_force: Option<f64>,
    /// The region of the state after the cycle.
    pub region: Region,
}

/// Any plant behind an action delay: the object an agent interacts with.
#[derive(Debug, Clone)]
pub struct Delayed<P> {
    plant: P,
    delay: ActionDelay,
    state: [f64; MAX_STATE_DIM],
}

impl<P: Dynamics> Delayed<P> {
    /// Wrap `plant` with a delay of `delay` cycles and the given null action.
    pub fn new(plant: P, delay: usize, null_action: f64) -> Self {
        Self::with_start(plant, delay, null_action, QueueStart::NullAction)
    }

    /// Wrap `plant` with a delay whose queue starts as `start` says.
    pub fn with_start(plant: P, delay: usize, null_action: f64, start: QueueStart) -> Self {
        Delayed {
            plant,
            delay: ActionDelay::with_start(delay, null_action, start),
            state: [0.0; MAX_STATE_DIM],
        }
    }

    /// Start an episode in `start`; the delay queue is reset.
    pub fn reset(&mut self, start: &[f64]) {
        let n = self.plant.state_dim();
        assert_eq!(
            start.len(),
            n,
            "start state has {} entries, plant needs {n}",
            start.len()
        );
        self.state[..n].copy_from_slice(start);
        self.delay.reset();
    }

    /// Choose `force` now; the plant advances one cycle under the force chosen d
    /// cycles ago (or stands still while a waiting queue fills).
    pub fn step(&mut self, force: f64) -> Transition {
        let applied_force = self.delay.push(force);
        let n = self.plant.state_dim();
        if let Some(f) = applied_force {
            self.plant.step(&mut self.state[..n], f);
        }
        Transition {
            applied_force,
            region: self.plant.region(&self.state[..n]),
        }
    }

    /// The current true plant state.
    pub fn state(&self) -> &[f64] {
        &self.state[..self.plant.state_dim()]
    }

    /// The wrapped plant.
    pub fn plant(&self) -> &P {
        &self.plant
    }

    /// The delay queue.
    pub fn delay(&self) -> &ActionDelay {
        &self.delay
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::CartPole;

    fn applied_sequence(d: usize) -> Vec<f64> {
        let mut q = ActionDelay::new(d, 0.0);
        (1..=10)
            .map(|a| q.push(a as f64).expect("the null queue is full"))
            .collect()
    }

    #[test]
    fn delay_zero_applies_immediately() {
        assert_eq!(applied_sequence(0), (1..=10).map(f64::from).collect::<Vec<_>>());
    }

    #[test]
    fn delay_one_shifts_by_one_cycle() {
        assert_eq!(
            applied_sequence(1),
            vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]
        );
    }

    #[test]
    fn delay_five_applies_null_action_first_then_in_order() {
        assert_eq!(
            applied_sequence(5),
            vec![0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0]
        );
    }

    #[test]
    fn configured_null_action_fills_the_queue_and_reset_refills_it() {
        let mut q = ActionDelay::new(2, -10.0);
        assert_eq!(q.push(10.0), Some(-10.0));
        q.reset();
        assert_eq!(q.pending().collect::<Vec<_>>(), vec![-10.0, -10.0]);
    }

    #[test]
    fn delayed_plant_matches_plant_driven_by_shifted_actions() {
        let chosen = [10.0, -10.0, -10.0, 10.0, 10.0, 10.0, -10.0, 10.0];
        let start = [0.1, 0.0, 0.0, 0.0];
        for d in [0usize, 1, 5] {
            let mut env = Delayed::new(CartPole::default(), d, 0.0);
            env.reset(&start);
            let plant = CartPole::default();
            let mut s = start;
            for (t, &a) in chosen.iter().enumerate() {
                let tr = env.step(a);
                let expected = if t >= d { chosen[t - d] } else { 0.0 };
                assert_eq!(tr.applied_force, Some(expected), "d = {d}, t = {t}");
                plant.step(&mut s, expected);
                assert_eq!(env.state(), &s[..], "d = {d}, t = {t}");
            }
        }
    }

    #[test]
    fn a_waiting_queue_holds_the_plant_still_until_the_first_choice_acts() {
        let start = [0.3, 0.0, 0.2, 0.0];
        let plant = CartPole::default();
        for d in [0usize, 1, 4, 30] {
            let mut env = Delayed::with_start(plant.clone(), d, 0.0, QueueStart::Wait);
            env.reset(&start);
            let chosen: Vec<f64> = (0..d + 5).map(|t| if t % 3 == 0 { 10.0 } else { -10.0 }).collect();
            let mut s = start;
            for (t, &a) in chosen.iter().enumerate() {
                let tr = env.step(a);
                if t < d {
                    // Untouched, bit for bit, and in the working region: nothing is lost.
                    assert_eq!(tr.applied_force, None, "d = {d}, t = {t}");
                    assert_eq!(env.state(), &start[..]);
                    assert_eq!(tr.region, Region::Working);
                } else {
                    // Then the choices act in order, the first on the start state.
                    assert_eq!(tr.applied_force, Some(chosen[t - d]), "d = {d}, t = {t}");
                    plant.step(&mut s, chosen[t - d]);
                    assert_eq!(env.state(), &s[..]);
                }
            }
            env.reset(&start);
            assert_eq!(env.delay().pending().count(), 0, "reset empties a waiting queue");
        }
        assert_eq!(QueueStart::Wait.decisions(200, 7), 207);
        assert_eq!(QueueStart::NullAction.decisions(200, 7), 200);
    }

    #[test]
    fn a_first_choice_queue_repeats_the_first_choice_for_d_plus_one_cycles() {
        for d in [0usize, 1, 3] {
            let mut q = ActionDelay::with_start(d, 0.0, QueueStart::FirstChoice);
            let chosen = [10.0, -10.0, -10.0, 10.0, -10.0, 10.0];
            for round in 0..2 {
                let applied: Vec<f64> = chosen.iter().map(|&a| q.push(a).unwrap()).collect();
                let expected: Vec<f64> = (0..chosen.len())
                    .map(|t| if t <= d { chosen[0] } else { chosen[t - d] })
                    .collect();
                assert_eq!(applied, expected, "d = {d}, episode {round}");
                q.reset();
            }
        }
    }
}
