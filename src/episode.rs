//! The rules of an episode around a plant: its length, the action delay and how the
//! delay's queue starts, and whether the goal ends it. Training, the test rollouts, the
//! floors, the oracles and the ceiling all run under one [`Episode`], so a reading of
//! the thesis (issue 18) reaches every one of them alike.
//!
//! What counts as success follows the goal reading: under [`GoalReading::Terminal`] an
//! episode succeeds when it enters the goal; under [`GoalReading::NonTerminal`], where
//! the goal does not end it, when it is inside the goal at its last cycle (so a policy
//! that swings through the goal and out again does not count).

use crate::plant::{Delayed, Dynamics, GoalReading, QueueStart, Region};

/// How an episode runs around a plant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Episode {
    /// Plant cycles per episode.
    pub cycles: usize,
    /// Action delay d [cycles].
    pub delay: usize,
    /// The force that fills the queue under [`QueueStart::NullAction`] [N].
    pub null_action: f64,
    /// What the delay queue holds at the start.
    pub queue: QueueStart,
    /// Whether entering the goal ends the episode.
    pub goal: GoalReading,
}

impl Episode {
    /// The literal reading: the queue starts with `null_action`, the goal ends an episode.
    pub fn literal(cycles: usize, delay: usize, null_action: f64) -> Self {
        Episode {
            cycles,
            delay,
            null_action,
            queue: QueueStart::NullAction,
            goal: GoalReading::Terminal,
        }
    }

    /// Decisions per episode (more than `cycles` when a waiting queue holds the plant).
    pub fn decisions(&self) -> usize {
        self.queue.decisions(self.cycles, self.delay)
    }

    /// The plant behind this episode's delay, not yet reset.
    pub fn env<P: Dynamics>(&self, plant: P) -> Delayed<P> {
        Delayed::with_start(plant, self.delay, self.null_action, self.queue)
    }

    /// Run one episode from `start`, the force at each decision chosen by
    /// `choose(env, t)` from the delayed plant as it stands (state and pending queue).
    pub fn run<P: Dynamics>(
        &self,
        plant: P,
        start: &[f64],
        mut choose: impl FnMut(&Delayed<P>, usize) -> f64,
    ) -> Ending {
        let mut env = self.env(plant);
        env.reset(start);
        let mut ending = Ending {
            last: Region::Working,
            entered_goal: false,
            goal_decisions: 0,
            decisions: 0,
        };
        for t in 0..self.decisions() {
            let force = choose(&env, t);
            let region = env.step(force).region;
            ending.decisions += 1;
            ending.last = region;
            if region == Region::Goal {
                ending.entered_goal = true;
                ending.goal_decisions += 1;
            }
            if self.goal.ends(region) {
                break;
            }
        }
        ending
    }

    /// Whether an episode that ended this way succeeded under this goal reading.
    pub fn success(&self, ending: &Ending) -> bool {
        match self.goal {
            GoalReading::Terminal => ending.entered_goal,
            GoalReading::NonTerminal => ending.last == Region::Goal,
        }
    }
}

/// How one episode ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ending {
    /// The region after the last decision.
    pub last: Region,
    /// Whether the plant was inside the goal after some decision.
    pub entered_goal: bool,
    /// Decisions after which the plant was inside the goal.
    pub goal_decisions: usize,
    /// Decisions taken before the episode ended.
    pub decisions: usize,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::CartPole;

    #[test]
    fn a_non_terminal_goal_lets_the_episode_go_on_and_judges_its_end() {
        // A pole leaning right, pushed right: it swings through upright and falls the
        // other way, so it enters the goal and leaves it again.
        let plant = CartPole {
            goal_x: 1.0,
            ..CartPole::default()
        };
        let start = [0.3, 0.0, 0.0, 0.0];
        let terminal = Episode::literal(200, 0, 0.0);
        let free = Episode {
            goal: GoalReading::NonTerminal,
            ..terminal
        };
        let a = terminal.run(plant.clone(), &start, |_, _| 10.0);
        let b = free.run(plant, &start, |_, _| 10.0);
        assert!(a.entered_goal && a.last == Region::Goal && terminal.success(&a));
        assert!(b.entered_goal && b.decisions > a.decisions && b.goal_decisions >= 1);
        assert_eq!(b.last, Region::Failure, "it swings out and falls");
        assert!(
            !free.success(&b),
            "passing through the goal is no success when it goes on"
        );
    }
}
