//! Hint-to-goal patterns (the second reading's factor): goal states, drawn once per run
//! from their own stream, put at the head of the batch as terminal patterns of cost 0.

use rand::Rng;

use super::Learner;
use crate::evaluation::scale_into;
use crate::plant::{Dynamics, Plant};
use crate::rng::{Stream, stream};

/// The draws of a run's hint-to-goal patterns, from their own stream of the run's
/// seed: the goal states (as drawn, and scaled for the learner) and `k` scaled forces
/// per state, each uniform over the plant's forces.
pub(super) fn hint_draws(
    plant: &Plant,
    h: &crate::config::HintToGoal,
    seed: u64,
    k: usize,
    max_force: f64,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let (n, na) = (plant.state_dim(), plant.actions().len());
    let mut rng = stream(seed, Stream::HintToGoal);
    let mut raw = vec![0.0; h.states * n];
    let mut scaled = vec![0.0; h.states * n];
    let mut actions = Vec::with_capacity(h.states * k);
    for (s, z) in raw.chunks_exact_mut(n).zip(scaled.chunks_exact_mut(n)) {
        plant.sample_goal(&mut rng, h.velocity_fraction, s);
        scale_into(s, plant.input_scale(), z);
        for _ in 0..k {
            actions.push(plant.actions()[rng.random_range(0..na)] / max_force);
        }
    }
    (raw, scaled, actions)
}

impl Learner {
    /// Put the hint-to-goal patterns at the head of the batch, where every Q iteration
    /// fits them: `h.states` goal states, each with a pattern for every action, a
    /// terminal one of cost 0, so that its target is 0 whatever the Q-function says.
    pub(super) fn add_hints(&mut self, h: &crate::config::HintToGoal) {
        let na = self.plant.actions().len();
        let (_, states, actions) = hint_draws(
            &self.plant,
            h,
            self.config.seed,
            self.memory.hint_actions(),
            self.max_force,
        );
        self.rows = self.memory.hint_features(&states, &actions, self.config.cycles());
        for i in 0..h.states {
            for a in 0..na {
                self.patterns.push((i, a));
                self.costs.push(0.0);
                self.terminal.push(true);
            }
        }
        self.hints = self.patterns.len();
    }
}
