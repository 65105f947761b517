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

use crate::evaluation::TestSet;
use crate::plant::{CartPole, Delayed, Dynamics, Plant, Region};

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

/// The state after `delay` cycles of `null_action`, or the outcome if those cycles end
/// the episode already.
fn after_delay(cp: &CartPole, start: &[f64], delay: usize, null_action: f64) -> Result<[f64; 4], Outcome> {
    let mut s: [f64; 4] = start[..4].try_into().expect("cart-pole state");
    for t in 0..delay {
        cp.step(&mut s, null_action);
        match cp.region(&s) {
            Region::Goal => return Err(Outcome::Goal(t + 1)),
            Region::Failure => return Err(Outcome::NotReached),
            Region::Working => {}
        }
    }
    Ok(s)
}

/// Grid cell of a state, for the beam's diversity: 0.005 rad, 0.02 rad/s, 0.01 m,
/// 0.02 m/s.
fn cell(s: &[f64; 4]) -> [i64; 4] {
    let w = [0.005, 0.02, 0.01, 0.02];
    std::array::from_fn(|i| (s[i] / w[i]).floor() as i64)
}

/// Beam search of width `width` for forces that bring the cart-pole from `start` into
/// the goal within `cycles` cycles, the first `delay` of them under `null_action`.
pub fn beam_search(
    cp: &CartPole,
    start: &[f64],
    delay: usize,
    null_action: f64,
    cycles: usize,
    width: usize,
) -> Outcome {
    let s = match after_delay(cp, start, delay.min(cycles), null_action) {
        Ok(s) => s,
        Err(o) => return o,
    };
    let lqr = Lqr::new(cp);
    let mut beam = vec![s];
    for t in delay..cycles {
        // Best state per grid cell; BTreeMap so ties and order never depend on hashing.
        let mut next: BTreeMap<[i64; 4], (f64, [f64; 4])> = BTreeMap::new();
        for s in &beam {
            for &a in &cp.actions {
                let mut c = *s;
                cp.step(&mut c, a);
                match cp.region(&c) {
                    Region::Goal => return Outcome::Goal(t + 1),
                    Region::Failure => continue,
                    Region::Working => {}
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
/// the delay, run through the real delay wrapper.
pub fn bang_bang_lqr(cp: &CartPole, start: &[f64], delay: usize, null_action: f64, cycles: usize) -> Outcome {
    let lqr = Lqr::new(cp);
    let fmax = cp.actions.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    let mut env = Delayed::new(Plant::CartPole(cp.clone()), delay, null_action);
    env.reset(start);
    let mut queue: std::collections::VecDeque<f64> = std::iter::repeat_n(null_action, delay).collect();
    for t in 0..cycles {
        // Predict where the force chosen now will act.
        let mut s: [f64; 4] = env.state()[..4].try_into().expect("cart-pole state");
        for &f in &queue {
            cp.step(&mut s, f);
        }
        let u = -(lqr.k.transpose() * Vector4::from_column_slice(&s))[0];
        let force = if u >= 0.0 { fmax } else { -fmax };
        queue.push_back(force);
        queue.pop_front();
        let tr = env.step(force);
        match tr.region {
            Region::Goal => return Outcome::Goal(t + 1),
            Region::Failure => return Outcome::NotReached,
            Region::Working => {}
        }
    }
    Outcome::NotReached
}

/// Share [%] of `tests` an oracle brings to the goal; None for a plant it does not
/// know (only the cart-pole).
pub fn goal_reach(
    plant: &Plant,
    tests: &TestSet,
    delay: usize,
    null_action: f64,
    cycles: usize,
    oracle: impl Fn(&CartPole, &[f64], usize, f64, usize) -> Outcome,
) -> Option<f64> {
    let Plant::CartPole(cp) = plant else { return None };
    if tests.starts.is_empty() {
        return Some(0.0);
    }
    let hit = tests
        .starts
        .iter()
        .filter(|s| matches!(oracle(cp, s, delay, null_action, cycles), Outcome::Goal(_)))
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
        for delay in [0, 5, 10] {
            let ceiling = 100.0 - lost_before_first_action(&plant, &tests, delay, 0.0);
            let bang = goal_reach(&plant, &tests, delay, 0.0, 200, bang_bang_lqr).unwrap();
            let beam = goal_reach(&plant, &tests, delay, 0.0, 200, |c, s, d, n, t| {
                beam_search(c, s, d, n, t, 64)
            })
            .unwrap();
            assert!(
                bang <= beam + 1e-9 && beam <= ceiling + 1e-9,
                "d = {delay}: {bang} ≤ {beam} ≤ {ceiling}"
            );
        }
        // The search finds a way from an easy start at once.
        assert!(matches!(
            beam_search(cp, &[0.1, 0.0, 0.0, 0.0], 0, 0.0, 200, 16),
            Outcome::Goal(_)
        ));
        // A start lost during the delay is not reached.
        assert_eq!(
            beam_search(cp, &[0.5, 0.0, 0.0, 0.0], 25, 0.0, 200, 16),
            Outcome::NotReached
        );
    }
}
