//! Action delay (spec §2): the force chosen at cycle t acts on the plant at cycle
//! t + d. A FIFO of length d holds the chosen-but-not-yet-applied forces; at every
//! episode start it is filled with the null action, so for the first d cycles the
//! plant runs under that force whatever the agent does.

use std::collections::VecDeque;

use super::{Dynamics, MAX_STATE_DIM, Region};

/// The FIFO of pending actions.
#[derive(Debug, Clone)]
pub struct ActionDelay {
    queue: VecDeque<f64>,
    delay: usize,
    null_action: f64,
}

impl ActionDelay {
    /// A delay of `delay` cycles, pre-filled with `null_action`.
    pub fn new(delay: usize, null_action: f64) -> Self {
        let mut d = ActionDelay {
            queue: VecDeque::with_capacity(delay + 1),
            delay,
            null_action,
        };
        d.reset();
        d
    }

    /// Refill the queue with the null action (episode start).
    pub fn reset(&mut self) {
        self.queue.clear();
        self.queue.extend(std::iter::repeat_n(self.null_action, self.delay));
    }

    /// Queue the action chosen now; return the one that acts on the plant now.
    pub fn push(&mut self, chosen: f64) -> f64 {
        self.queue.push_back(chosen);
        self.queue.pop_front().expect("queue holds delay + 1 actions here")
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
    /// The force that acted on the plant this cycle [N].
    pub applied_force: f64,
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
        Delayed {
            plant,
            delay: ActionDelay::new(delay, null_action),
            state: [0.0; MAX_STATE_DIM],
        }
    }

    /// Start an episode in `start`; the delay queue is refilled with the null action.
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
    /// cycles ago.
    pub fn step(&mut self, force: f64) -> Transition {
        let applied_force = self.delay.push(force);
        let n = self.plant.state_dim();
        self.plant.step(&mut self.state[..n], applied_force);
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
        (1..=10).map(|a| q.push(a as f64)).collect()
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
        assert_eq!(q.push(10.0), -10.0);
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
                assert_eq!(tr.applied_force, expected, "d = {d}, t = {t}");
                plant.step(&mut s, expected);
                assert_eq!(env.state(), &s[..], "d = {d}, t = {t}");
            }
        }
    }
}
