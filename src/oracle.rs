//! Controllers that know the plant model and the delay (spec §8): how much of the test
//! set *can* be brought to the goal, as a yardstick for the learners.
//!
//! - [`beam_search`]: for one start, a search over force sequences with the exact model.
//!   The plant is deterministic, so an open-loop sequence that reaches the goal is as
//!   good as any closed-loop policy; finding one proves the start reachable. The search
//!   is a beam search (keep the `width` most promising states per cycle, ranked by the
//!   LQR cost-to-go of the cart-pole linearised upright, one state per cell of a grid
//!   for diversity), so a start it does not solve may still be reachable: the share it
//!   solves bounds the true ceiling from below, as `evaluation::lost_before_first_action`
//!   bounds it from above.
//! - [`bang_bang_lqr`]: a cheaper closed-loop controller that predicts the state at which
//!   its force will act (the current state advanced through the queued forces) and
//!   applies ±F by the sign of the LQR law there. A weaker lower bound.
//!
//! Cart-pole only: the mountain car loses no start during the delay, and its ceiling is
//! 100 % (a start can always wait out the delay).

use std::collections::BTreeMap;

use nalgebra::{Matrix4, Vector4};

use crate::episode::Episode;
use crate::evaluation::TestSet;
use crate::plant::{CartPole, Dynamics, GoalReading, Plant, QueueStart, Region};

/// The discrete-time LQR of the cart-pole linearised about upright at its control
/// cycle: gain K (u = −K·s) and cost-to-go matrix P (sᵀPs).
#[derive(Debug, Clone)]
pub struct Lqr {
    pub k: Vector4<f64>,
    pub p: Matrix4<f64>,
}

impl Lqr {
    /// State weights 100, 1, 10, 1 on (θ, θ̇, x, ẋ), force weight 0.01: the upright
    /// pole matters most, then the cart's position.
    pub fn new(cp: &CartPole) -> Lqr {
        let (m, mp, l, g) = (cp.cart_mass + cp.pole_mass, cp.pole_mass, cp.half_length, cp.gravity);
        let denom = (4.0 / 3.0) * m * l - mp * l;
        // θ̈ = (M g θ − u) / denom, ẍ = (u − m_p l θ̈) / M, state [θ, θ̇, x, ẋ]
        #[rustfmt::skip]
        let a = Matrix4::new(
            0.0, 1.0, 0.0, 0.0,
            m * g / denom, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 1.0,
            -mp * l * (m * g / denom) / m, 0.0, 0.0, 0.0,
        );
        let b = Vector4::new(0.0, -1.0 / denom, 0.0, (1.0 + mp * l / denom) / m);
        let dt = cp.dt;
        let ad = Matrix4::identity() + a * dt + a * a * (dt * dt / 2.0);
        let bd = b * dt + a * b * (dt * dt / 2.0);
        let q = Matrix4::from_diagonal(&Vector4::new(100.0, 1.0, 10.0, 1.0));
        let r = 0.01;
        let mut p = q;
        for _ in 0..5000 {
            let s = r + (bd.transpose() * p * bd)[0];
            let k = (bd.transpose() * p * ad) / s;
            p = q + ad.transpose() * p * ad - (ad.transpose() * p * bd) * k;
        }
        let s = r + (bd.transpose() * p * bd)[0];
        Lqr {
            k: ((bd.transpose() * p * ad) / s).transpose(),
            p,
        }
    }

    fn cost(&self, s: &[f64; 4]) -> f64 {
        let v = Vector4::from_column_slice(s);
        (v.transpose() * self.p * v)[0]
    }
}

/// How a start fared under an oracle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// In the goal after this many cycles.
    Goal(usize),
    /// Every continuation left the working region (or none was found in time).
    NotReached,
}

/// Where the agent's free choices begin: the states the plant can be in at that
/// plant cycle, and the cycle; or the outcome, if the forced cycles decide it already.
/// Under [`QueueStart::NullAction`] the first d cycles run under the null action;
/// under [`QueueStart::Wait`] nothing is forced (the plant waits for the queue); under
/// [`QueueStart::FirstChoice`] one free choice is held for d + 1 cycles, so each force
/// gives one state.
fn free_from(cp: &CartPole, start: &[f64], episode: &Episode) -> Result<(Vec<[f64; 4]>, usize), Outcome> {
    let s: [f64; 4] = start[..4].try_into().expect("cart-pole state");
    let hold = |force: f64, cycles: usize| -> Result<[f64; 4], Outcome> {
        let mut s = s;
        for t in 0..cycles {
            cp.step(&mut s, force);
            let region = cp.region(&s);
            if region == Region::Goal && episode.goal.ends(region) {
                return Err(Outcome::Goal(t + 1));
            }
            if region == Region::Failure {
                return Err(Outcome::NotReached);
            }
        }
        Ok(s)
    };
    let cycles = episode.cycles;
    match episode.queue {
        QueueStart::NullAction => {
            let d = episode.delay.min(cycles);
            hold(episode.null_action, d).map(|s| (vec![s], d))
        }
        QueueStart::Wait => Ok((vec![s], 0)),
        QueueStart::FirstChoice => {
            let d = (episode.delay + 1).min(cycles);
            let mut states = Vec::new();
            for &a in &cp.actions {
                match hold(a, d) {
                    Ok(s) => states.push(s),
                    Err(Outcome::Goal(t)) => return Err(Outcome::Goal(t)),
                    Err(Outcome::NotReached) => {}
                }
            }
            if states.is_empty() {
                Err(Outcome::NotReached)
            } else {
                Ok((states, d))
            }
        }
    }
}

/// Grid cell of a state, for the beam's diversity: 0.005 rad, 0.02 rad/s, 0.01 m,
/// 0.02 m/s.
fn cell(s: &[f64; 4]) -> [i64; 4] {
    let w = [0.005, 0.02, 0.01, 0.02];
    std::array::from_fn(|i| (s[i] / w[i]).floor() as i64)
}

/// Beam search of width `width` for forces that bring the cart-pole from `start` to
/// success under `episode`'s rules: into the goal within its cycles, or, when the goal
/// does not end an episode, into the goal at its last cycle (goal states then stay in
/// the beam like any other).
pub fn beam_search(cp: &CartPole, start: &[f64], episode: &Episode, width: usize) -> Outcome {
    let (mut beam, from) = match free_from(cp, start, episode) {
        Ok(b) => b,
        Err(o) => return o,
    };
    let cycles = episode.cycles;
    let terminal = episode.goal == GoalReading::Terminal;
    if from >= cycles {
        let in_goal = !terminal && beam.iter().any(|s| cp.region(s) == Region::Goal);
        return if in_goal {
            Outcome::Goal(cycles)
        } else {
            Outcome::NotReached
        };
    }
    let lqr = Lqr::new(cp);
    for t in from..cycles {
        // Best state per grid cell; BTreeMap so ties and order never depend on hashing.
        let mut next: BTreeMap<[i64; 4], (f64, [f64; 4])> = BTreeMap::new();
        for s in &beam {
            for &a in &cp.actions {
                let mut c = *s;
                cp.step(&mut c, a);
                match cp.region(&c) {
                    Region::Goal if terminal => return Outcome::Goal(t + 1),
                    Region::Goal if t + 1 == cycles => return Outcome::Goal(t + 1),
                    Region::Failure => continue,
                    Region::Goal | Region::Working => {}
                }
                let h = lqr.cost(&c);
                let e = next.entry(cell(&c)).or_insert((h, c));
                if h < e.0 {
                    *e = (h, c);
                }
            }
        }
        if next.is_empty() {
            return Outcome::NotReached;
        }
        let mut ranked: Vec<(f64, [i64; 4], [f64; 4])> = next.into_iter().map(|(k, (h, s))| (h, k, s)).collect();
        ranked.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        beam = ranked.into_iter().take(width.max(1)).map(|r| r.2).collect();
    }
    Outcome::NotReached
}

/// The closed-loop bang-bang LQR controller with the model-based prediction through
/// the delay (the current state advanced through the forces still queued), run
/// through the real delay wrapper under `episode`'s rules.
pub fn bang_bang_lqr(cp: &CartPole, start: &[f64], episode: &Episode) -> Outcome {
    let lqr = Lqr::new(cp);
    let fmax = cp.actions.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    let ending = episode.run(cp.clone(), start, |env, _| {
        // Predict where the force chosen now will act.
        let mut s: [f64; 4] = env.state()[..4].try_into().expect("cart-pole state");
        for f in env.delay().pending() {
            cp.step(&mut s, f);
        }
        let u = -(lqr.k.transpose() * Vector4::from_column_slice(&s))[0];
        if u >= 0.0 { fmax } else { -fmax }
    });
    if episode.success(&ending) {
        Outcome::Goal(ending.decisions)
    } else {
        Outcome::NotReached
    }
}

/// Share [%] of `tests` an oracle brings to success under `episode`; None for a plant
/// it does not know (only the cart-pole).
pub fn goal_reach(
    plant: &Plant,
    tests: &TestSet,
    episode: &Episode,
    oracle: impl Fn(&CartPole, &[f64], &Episode) -> Outcome,
) -> Option<f64> {
    let Plant::CartPole(cp) = plant else { return None };
    if tests.starts.is_empty() {
        return Some(0.0);
    }
    let hit = tests
        .starts
        .iter()
        .filter(|s| matches!(oracle(cp, s, episode), Outcome::Goal(_)))
        .count();
    Some(100.0 * hit as f64 / tests.starts.len() as f64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::evaluation::lost_before_first_action;

    #[test]
    fn the_oracles_sit_between_each_other_and_the_ceiling() {
        let plant = Plant::by_name("cartpole").unwrap();
        let Plant::CartPole(cp) = &plant else { unreachable!() };
        let tests = TestSet::draw(&plant, 30, 2015);
        for queue in [QueueStart::NullAction, QueueStart::Wait, QueueStart::FirstChoice] {
            for delay in [0, 5, 10] {
                let e = Episode {
                    queue,
                    ..Episode::literal(200, delay, 0.0)
                };
                let ceiling = 100.0 - lost_before_first_action(&plant, &tests, &e);
                let bang = goal_reach(&plant, &tests, &e, bang_bang_lqr).unwrap();
                let beam = goal_reach(&plant, &tests, &e, |c, s, e| beam_search(c, s, e, 64)).unwrap();
                assert!(
                    bang <= beam + 1e-9 && beam <= ceiling + 1e-9,
                    "{queue:?}, d = {delay}: {bang} ≤ {beam} ≤ {ceiling}"
                );
                if queue == QueueStart::Wait {
                    assert_eq!(ceiling, 100.0, "a waiting queue loses no start");
                }
            }
        }
        let literal = |d| Episode::literal(200, d, 0.0);
        // The search finds a way from an easy start at once.
        assert!(matches!(
            beam_search(cp, &[0.1, 0.0, 0.0, 0.0], &literal(0), 16),
            Outcome::Goal(_)
        ));
        // A start lost during the delay is not reached, unless the plant waits.
        let far = [0.5, 0.0, 0.0, 0.0];
        assert_eq!(beam_search(cp, &far, &literal(25), 16), Outcome::NotReached);
        let wait = Episode {
            queue: QueueStart::Wait,
            ..literal(25)
        };
        assert!(matches!(beam_search(cp, &far, &wait, 16), Outcome::Goal(_)));
    }

    #[test]
    fn with_a_non_terminal_goal_the_oracles_must_end_inside_it() {
        let plant = Plant::by_name("cartpole").unwrap();
        let Plant::CartPole(cp) = &plant else { unreachable!() };
        let e = Episode {
            goal: GoalReading::NonTerminal,
            ..Episode::literal(200, 0, 0.0)
        };
        // From an easy start a closed-loop controller can hold the goal to the end.
        let start = [0.1, 0.0, 0.0, 0.0];
        assert_eq!(beam_search(cp, &start, &e, 64), Outcome::Goal(200));
        // And a run that ends inside the goal is what the episode's rules call success.
        let ending = e.run(cp.clone(), &start, |env, _| {
            let lqr = Lqr::new(cp);
            let u = -(lqr.k.transpose() * Vector4::from_column_slice(env.state()))[0];
            if u >= 0.0 { 10.0 } else { -10.0 }
        });
        assert_eq!(e.success(&ending), ending.last == Region::Goal);
        assert_eq!(ending.decisions, 200, "only a failure ends it early");
    }
}
