//! Floors: what a policy that learns nothing reaches on the test set. Beside the
//! ceiling (the starts not lost during the delay) and the oracles, they bound a
//! learner's goal reach from the other side: a learner whose greedy choice collapses
//! to one force scores the constant-force floor, not 0, and only a result above the
//! best floor says that something was learned. Each floor runs the plant behind the
//! same delay, null action and cycle limit as the learners' tests.

use rand::Rng;

use crate::episode::Episode;
use crate::evaluation::TestSet;
use crate::plant::{Dynamics, Plant};
use crate::rng::{Stream, stream};

/// A policy that ignores what it observes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FixedPolicy {
    /// The same force at every cycle [N].
    Constant(f64),
    /// One of the plant's forces at every cycle, uniformly and independently; test
    /// start i draws from its own stream of `seed` + i, so the floor is a pure function
    /// of the seed and does not depend on the order the starts are run in.
    Random { seed: u64 },
}

/// The floors every experiment reports, by name: the plant's two extreme forces held
/// constant, a uniformly random choice among its forces, and the null force.
pub fn standard(plant: &Plant, null_action: f64) -> Vec<(&'static str, FixedPolicy)> {
    let actions = plant.actions();
    let lo = actions.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = actions.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    vec![
        ("constant_low", FixedPolicy::Constant(lo)),
        ("constant_high", FixedPolicy::Constant(hi)),
        (
            "random",
            FixedPolicy::Random {
                seed: RANDOM_FLOOR_SEED,
            },
        ),
        ("null", FixedPolicy::Constant(null_action)),
    ]
}

/// The seed of the random floor's streams (fixed, so that every table agrees).
pub const RANDOM_FLOOR_SEED: u64 = 0x000f_100f;

/// Share [%] of `tests` on which `policy` succeeds under `episode`'s rules (enters
/// the goal, or ends inside it when the goal is not terminal; [`Episode::success`]).
pub fn goal_reach(plant: &Plant, tests: &TestSet, episode: &Episode, policy: FixedPolicy) -> f64 {
    if tests.starts.is_empty() {
        return 0.0;
    }
    let actions = plant.actions();
    let hit = tests
        .starts
        .iter()
        .enumerate()
        .filter(|(i, start)| {
            let mut rng = match policy {
                FixedPolicy::Random { seed } => Some(stream(seed.wrapping_add(*i as u64), Stream::Exploration)),
                FixedPolicy::Constant(_) => None,
            };
            let ending = episode.run(plant.clone(), start, |_, _| match (policy, rng.as_mut()) {
                (FixedPolicy::Constant(f), _) => f,
                (FixedPolicy::Random { .. }, Some(r)) => actions[r.random_range(0..actions.len())],
                (FixedPolicy::Random { .. }, None) => unreachable!("a random policy has a stream"),
            });
            episode.success(&ending)
        })
        .count();
    100.0 * hit as f64 / tests.starts.len() as f64
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::evaluation::lost_before_first_action;

    #[test]
    fn floors_are_deterministic_and_below_the_ceiling() {
        let plant = Plant::by_name("cartpole").unwrap();
        let tests = TestSet::draw(&plant, 100, 2015);
        for d in [0, 3, 10] {
            let e = Episode::literal(200, d, 0.0);
            let ceiling = 100.0 - lost_before_first_action(&plant, &tests, &e);
            for (name, p) in standard(&plant, 0.0) {
                let a = goal_reach(&plant, &tests, &e, p);
                assert_eq!(a, goal_reach(&plant, &tests, &e, p), "{name}");
                assert!(
                    (0.0..=ceiling).contains(&a),
                    "{name} at d = {d}: {a} > ceiling {ceiling}"
                );
            }
        }
    }

    #[test]
    fn a_constant_push_reaches_the_goal_from_some_cart_pole_starts() {
        // A pole leaning the way the cart is pushed swings through upright: a few
        // starts pass the goal box on the way (setup.md's 7 % on the thesis' starts).
        let plant = Plant::by_name("cartpole").unwrap();
        let tests = TestSet::draw(&plant, 100, 2015);
        let e = Episode::literal(200, 0, 0.0);
        let lo = goal_reach(&plant, &tests, &e, FixedPolicy::Constant(-10.0));
        let hi = goal_reach(&plant, &tests, &e, FixedPolicy::Constant(10.0));
        assert!(lo + hi > 0.0 && lo < 50.0 && hi < 50.0, "{lo} {hi}");
    }

    #[test]
    fn the_random_floor_changes_with_its_seed_and_not_otherwise() {
        let plant = Plant::by_name("mountain-car").unwrap();
        let tests = TestSet::draw(&plant, 200, 7);
        let at = |seed| {
            goal_reach(
                &plant,
                &tests,
                &Episode::literal(300, 2, 0.0),
                FixedPolicy::Random { seed },
            )
        };
        assert_eq!(at(1), at(1));
        assert!((0..5).any(|s| at(s) != at(s + 1)), "five seeds, one floor");
    }
}
