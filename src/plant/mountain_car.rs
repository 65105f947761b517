//! The mountain car of thesis §5.2.1, in CLSquare's form (not Sutton's).
//!
//! | index | variable | unit |
//! |---|---|---|
//! | 0 | s, horizontal position | m |
//! | 1 | ṡ | m/s |
//!
//! The car of mass m moves on the hill H(s) = s² + s for s < 0 and s/√(1 + 5s²) for
//! s ≥ 0. With E = 1 + H′², sin α = H′/√E, cos α = 1/√E and v = ṡ/cos α the speed
//! along the track:
//!
//! ```text
//! s̈ = −v²·H′·H″/E² + (u/m)·cos α − g·sin α·cos α
//! ```
//!
//! integrated with RK4, `substeps` per control cycle of `dt`. Episodes end in the
//! goal (s > `goal_position`: success) or past the left end (s < `failure_position`:
//! failure).

use rand::Rng;
use serde::{Deserialize, Serialize};

use super::cartpole::uniform;
use super::{Dynamics, Region, rk4};
use crate::error::{Error, Result};

/// Mountain-car parameters; defaults are CLSquare's and the thesis'.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MountainCar {
    /// Car mass [kg]. Default 1.
    pub mass: f64,
    /// Gravitational acceleration [m/s²]. Default 9.81.
    pub gravity: f64,
    /// Control cycle [s]. Default 0.05.
    pub dt: f64,
    /// RK4 sub-steps per control cycle. Default 10.
    pub substeps: usize,
    /// The discrete forces [N]. Default {−4, +4}.
    pub actions: Vec<f64>,
    /// Failure: s < failure_position [m]. Default −1.2.
    pub failure_position: f64,
    /// Goal: s > goal_position [m]. Default 0.7.
    pub goal_position: f64,
    /// Training starts: s ~ U[start_position]; default [−0.75, −0.25] m (CLSquare NFQ demo).
    pub start_position: [f64; 2],
    /// Training starts: ṡ ~ U[start_velocity]; default [−0.5, 0.5] m/s.
    pub start_velocity: [f64; 2],
    /// Factors applied to [s, ṡ] before they reach a learner. Default [1/1.2, 1/3]:
    /// the failure bound, and 3 m/s, about the speed gained rolling down the hill.
    pub input_scale: Vec<f64>,
}

impl Default for MountainCar {
    fn default() -> Self {
        MountainCar {
            mass: 1.0,
            gravity: 9.81,
            dt: 0.05,
            substeps: 10,
            actions: vec![-4.0, 4.0],
            failure_position: -1.2,
            goal_position: 0.7,
            start_position: [-0.75, -0.25],
            start_velocity: [-0.5, 0.5],
            input_scale: vec![1.0 / 1.2, 1.0 / 3.0],
        }
    }
}

impl MountainCar {
    /// Hill height H(s) [m].
    pub fn height(s: f64) -> f64 {
        if s < 0.0 {
            s * s + s
        } else {
            s / (1.0 + 5.0 * s * s).sqrt()
        }
    }

    /// H′(s) and H″(s).
    pub fn slope_and_curvature(s: f64) -> (f64, f64) {
        if s < 0.0 {
            (2.0 * s + 1.0, 2.0)
        } else {
            let q = 1.0 + 5.0 * s * s;
            (q.powf(-1.5), -15.0 * s * q.powf(-2.5))
        }
    }

    /// The time derivative of [s, ṡ] under force `u`.
    pub fn derivative(&self, y: &[f64; 2], u: f64) -> [f64; 2] {
        let [s, s_dot] = *y;
        let (h1, h2) = Self::slope_and_curvature(s);
        let e = 1.0 + h1 * h1;
        let sqrt_e = e.sqrt();
        let (sin_a, cos_a) = (h1 / sqrt_e, 1.0 / sqrt_e);
        let v = s_dot / cos_a;
        let acc = -v * v * h1 * h2 / (e * e) + u / self.mass * cos_a - self.gravity * sin_a * cos_a;
        [s_dot, acc]
    }

    pub(crate) fn validate(&self) -> Result<()> {
        use super::{validate_actions, validate_integration, validate_interval, validate_scale};
        for (field, v) in [("plant.mass", self.mass), ("plant.gravity", self.gravity)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::invalid(field, v, "a finite number > 0"));
            }
        }
        if self.failure_position.partial_cmp(&self.goal_position) != Some(std::cmp::Ordering::Less) {
            return Err(Error::invalid(
                "plant.failure_position",
                self.failure_position,
                "a position below plant.goal_position",
            ));
        }
        validate_integration(self.dt, self.substeps)?;
        validate_actions(&self.actions)?;
        validate_interval("plant.start_position", self.start_position)?;
        validate_interval("plant.start_velocity", self.start_velocity)?;
        validate_scale(&self.input_scale, 2)
    }
}

impl Dynamics for MountainCar {
    fn state_dim(&self) -> usize {
        2
    }

    fn state_names(&self) -> &'static [&'static str] {
        &["s_m", "s_dot_m_s"]
    }

    fn actions(&self) -> &[f64] {
        &self.actions
    }

    fn step(&self, state: &mut [f64], force: f64) {
        let mut y: [f64; 2] = state[..2].try_into().expect("mountain-car state has 2 entries");
        rk4(|y| self.derivative(y, force), &mut y, self.dt, self.substeps);
        state[..2].copy_from_slice(&y);
    }

    fn region(&self, s: &[f64]) -> Region {
        if s[0] < self.failure_position {
            Region::Failure
        } else if s[0] > self.goal_position {
            Region::Goal
        } else {
            Region::Working
        }
    }

    fn sample_start<R: Rng + ?Sized>(&self, rng: &mut R, out: &mut [f64]) {
        out[0] = uniform(rng, self.start_position);
        out[1] = uniform(rng, self.start_velocity);
    }

    fn input_scale(&self) -> &[f64] {
        &self.input_scale
    }

    fn sample_goal<R: Rng + ?Sized>(&self, rng: &mut R, velocity_fraction: f64, out: &mut [f64]) {
        // The goal is open to the right: positions from its edge to where the input
        // scaling reaches 1 (at least 0.1 m), each drawn again if on the edge.
        let top = (1.0 / self.input_scale[0]).max(self.goal_position + 0.1);
        loop {
            out[0] = uniform(rng, [self.goal_position, top]);
            if out[0] > self.goal_position {
                break;
            }
        }
        let v = velocity_fraction / self.input_scale[1];
        out[1] = uniform(rng, [-v, v]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn descends_from_rest_on_a_slope() {
        // At s = −0.25 the hill rises to the right (H′ = 0.5): the car rolls left.
        let p = MountainCar::default();
        let mut y = [-0.25, 0.0];
        p.step(&mut y, 0.0);
        assert!(y[1] < 0.0 && y[0] < -0.25, "{y:?}");
        // On the right side (s = 0.3) the hill also rises: the car rolls left too.
        let mut y = [0.3, 0.0];
        p.step(&mut y, 0.0);
        assert!(y[1] < 0.0, "{y:?}");
    }

    #[test]
    fn rests_at_the_valley_bottom() {
        // H′(−0.5) = 0: no force, no motion.
        let p = MountainCar::default();
        let mut y = [-0.5, 0.0];
        for _ in 0..50 {
            p.step(&mut y, 0.0);
        }
        assert!(y[0].abs() - 0.5 < 1e-12 && y[1].abs() < 1e-12, "{y:?}");
    }

    #[test]
    fn hill_is_continuous_with_matching_slope_at_zero() {
        let eps = 1e-9;
        assert!((MountainCar::height(-eps) - MountainCar::height(eps)).abs() < 1e-8);
        let (left, _) = MountainCar::slope_and_curvature(-eps);
        let (right, _) = MountainCar::slope_and_curvature(0.0);
        assert!((left - right).abs() < 1e-8);
    }

    #[test]
    fn slope_matches_finite_difference_of_height() {
        for s in [-1.0, -0.3, 0.2, 0.6] {
            let h = 1e-6;
            let fd = (MountainCar::height(s + h) - MountainCar::height(s - h)) / (2.0 * h);
            let (d1, d2) = MountainCar::slope_and_curvature(s);
            let fd2 =
                (MountainCar::slope_and_curvature(s + h).0 - MountainCar::slope_and_curvature(s - h).0) / (2.0 * h);
            assert!((fd - d1).abs() < 1e-6 && (fd2 - d2).abs() < 1e-5, "s = {s}");
        }
    }

    #[test]
    fn full_throttle_alone_cannot_climb_the_right_hill() {
        // 4 N against g·sin α: the car must swing back first, which is what makes it a
        // control problem.
        let p = MountainCar::default();
        let mut y = [-0.5, 0.0];
        for _ in 0..300 {
            p.step(&mut y, 4.0);
        }
        assert_eq!(p.region(&y), Region::Working, "{y:?}");
    }

    #[test]
    fn regions_follow_the_thesis_limits() {
        let p = MountainCar::default();
        assert_eq!(p.region(&[-1.21, 0.0]), Region::Failure);
        assert_eq!(p.region(&[0.71, 0.0]), Region::Goal);
        assert_eq!(p.region(&[0.0, 0.0]), Region::Working);
    }
}
