//! The cart-pole ("inverted pendulum") of thesis §5.2.2, as CLSquare simulates it.
//!
//! | index | variable | unit |
//! |---|---|---|
//! | 0 | θ, pole angle from upright | rad |
//! | 1 | θ̇ | rad/s |
//! | 2 | x, cart position | m |
//! | 3 | ẋ | m/s |
//!
//! Dynamics (Barto et al. 1983 / Florian 2007, no friction), with M = m_c + m_p,
//! l the pole half-length and u the force on the cart:
//!
//! ```text
//! h  = u + m_p·l·θ̇²·sin θ
//! θ̈ = (M·g·sin θ − cos θ·h) / ((4/3)·M·l − m_p·l·cos²θ)
//! ẍ = (h − m_p·l·θ̈·cos θ) / M
//! ```
//!
//! integrated with RK4, `substeps` per control cycle of `dt`; θ is wrapped to
//! [−π, π] after each cycle. Episodes end in the goal (|θ| < `goal_theta` and
//! |x| < `goal_x`: success) or outside the working region (|θ| > `theta_limit` or
//! |x| > `x_limit`: failure).

use rand::Rng;
use serde::{Deserialize, Serialize};

use super::{Dynamics, Region, rk4};
use crate::error::Result;

/// Cart-pole parameters; defaults are CLSquare's and the thesis'.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CartPole {
    /// Cart mass m_c [kg]. Default 1.0.
    pub cart_mass: f64,
    /// Pole mass m_p [kg]. Default 0.1.
    pub pole_mass: f64,
    /// Pole half-length l [m]. Default 0.5.
    pub half_length: f64,
    /// Gravitational acceleration g [m/s²]. Default 9.81.
    pub gravity: f64,
    /// Control cycle [s]. Default 0.05.
    pub dt: f64,
    /// RK4 sub-steps per control cycle. Default 10.
    pub substeps: usize,
    /// The discrete forces [N]. Default {−10, +10}.
    pub actions: Vec<f64>,
    /// Working region: |θ| ≤ theta_limit [rad]. Default 0.7.
    pub theta_limit: f64,
    /// Working region: |x| ≤ x_limit [m]. Default 2.4.
    pub x_limit: f64,
    /// Goal: |θ| < goal_theta [rad]. Default 0.05.
    pub goal_theta: f64,
    /// Goal: |x| < goal_x [m]. Default 0.05.
    pub goal_x: f64,
    /// Training starts: θ ~ U[start_theta]; default [−0.5, 0.5] rad (CLSquare NFQ demo).
    pub start_theta: [f64; 2],
    /// Training starts: x ~ U[start_x]; default [−0.5, 0.5] m. θ̇ = ẋ = 0.
    pub start_x: [f64; 2],
    /// Factors applied to [θ, θ̇, x, ẋ] before they reach a learner.
    /// Default [1/0.7, 1/3, 1/2.4, 1/3]: the working-region limits, and 3 (rad|m)/s
    /// for the velocities, which a pole falling from 0.7 rad barely exceeds.
    pub input_scale: Vec<f64>,
}

impl Default for CartPole {
    fn default() -> Self {
        CartPole {
            cart_mass: 1.0,
            pole_mass: 0.1,
            half_length: 0.5,
            gravity: 9.81,
            dt: 0.05,
            substeps: 10,
            actions: vec![-10.0, 10.0],
            theta_limit: 0.7,
            x_limit: 2.4,
            goal_theta: 0.05,
            goal_x: 0.05,
            start_theta: [-0.5, 0.5],
            start_x: [-0.5, 0.5],
            input_scale: vec![1.0 / 0.7, 1.0 / 3.0, 1.0 / 2.4, 1.0 / 3.0],
        }
    }
}

impl CartPole {
    /// The time derivative of [θ, θ̇, x, ẋ] under force `u`.
    pub fn derivative(&self, s: &[f64; 4], u: f64) -> [f64; 4] {
        let [theta, theta_dot, _, x_dot] = *s;
        let (mc, mp, l, g) = (self.cart_mass, self.pole_mass, self.half_length, self.gravity);
        let m = mc + mp;
        let (sin, cos) = theta.sin_cos();
        let h = u + mp * l * theta_dot * theta_dot * sin;
        let theta_acc = (m * g * sin - cos * h) / ((4.0 / 3.0) * m * l - mp * l * cos * cos);
        let x_acc = (h - mp * l * theta_acc * cos) / m;
        [theta_dot, theta_acc, x_dot, x_acc]
    }

    pub(crate) fn validate(&self) -> Result<()> {
        use super::{validate_actions, validate_integration, validate_interval, validate_scale};
        use crate::error::Error;
        for (field, v) in [
            ("plant.cart_mass", self.cart_mass),
            ("plant.pole_mass", self.pole_mass),
            ("plant.half_length", self.half_length),
            ("plant.gravity", self.gravity),
            ("plant.theta_limit", self.theta_limit),
            ("plant.x_limit", self.x_limit),
            ("plant.goal_theta", self.goal_theta),
            ("plant.goal_x", self.goal_x),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::invalid(field, v, "a finite number > 0"));
            }
        }
        validate_integration(self.dt, self.substeps)?;
        validate_actions(&self.actions)?;
        validate_interval("plant.start_theta", self.start_theta)?;
        validate_interval("plant.start_x", self.start_x)?;
        validate_scale(&self.input_scale, 4)
    }
}

impl Dynamics for CartPole {
    fn state_dim(&self) -> usize {
        4
    }

    fn state_names(&self) -> &'static [&'static str] {
        &["theta_rad", "theta_dot_rad_s", "x_m", "x_dot_m_s"]
    }

    fn actions(&self) -> &[f64] {
        &self.actions
    }

    fn step(&self, state: &mut [f64], force: f64) {
        let mut s: [f64; 4] = state[..4].try_into().expect("cart-pole state has 4 entries");
        rk4(|y| self.derivative(y, force), &mut s, self.dt, self.substeps);
        s[0] = wrap_angle(s[0]);
        state[..4].copy_from_slice(&s);
    }

    fn region(&self, s: &[f64]) -> Region {
        let (theta, x) = (s[0], s[2]);
        if theta.abs() > self.theta_limit || x.abs() > self.x_limit {
            Region::Failure
        } else if theta.abs() < self.goal_theta && x.abs() < self.goal_x {
            Region::Goal
        } else {
            Region::Working
        }
    }

    fn sample_start<R: Rng + ?Sized>(&self, rng: &mut R, out: &mut [f64]) {
        out[0] = uniform(rng, self.start_theta);
        out[1] = 0.0;
        out[2] = uniform(rng, self.start_x);
        out[3] = 0.0;
    }

    fn input_scale(&self) -> &[f64] {
        &self.input_scale
    }

    fn sample_goal<R: Rng + ?Sized>(&self, rng: &mut R, velocity_fraction: f64, out: &mut [f64]) {
        // Rejection keeps the open bounds of the goal exact (a draw on the edge is redrawn).
        loop {
            out[0] = uniform(rng, [-self.goal_theta, self.goal_theta]);
            out[2] = uniform(rng, [-self.goal_x, self.goal_x]);
            if out[0].abs() < self.goal_theta && out[2].abs() < self.goal_x {
                break;
            }
        }
        let v = |k: usize| velocity_fraction / self.input_scale[k];
        out[1] = uniform(rng, [-v(1), v(1)]);
        out[3] = uniform(rng, [-v(3), v(3)]);
    }
}

/// A draw from U[lo, hi]; a degenerate interval gives its one value.
pub(crate) fn uniform<R: Rng + ?Sized>(rng: &mut R, [lo, hi]: [f64; 2]) -> f64 {
    lo + (hi - lo) * rng.random::<f64>()
}

/// Wrap an angle to [−π, π].
fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::PI;
    if (-PI..=PI).contains(&a) {
        a
    } else {
        (a + PI).rem_euclid(2.0 * PI) - PI
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn upright_at_rest_stays_put_without_force() {
        let p = CartPole::default();
        let mut s = [0.0; 4];
        for _ in 0..100 {
            p.step(&mut s, 0.0);
        }
        assert_eq!(s, [0.0; 4]);
    }

    #[test]
    fn one_cycle_matches_a_hand_computed_rk4_step() {
        // One RK4 step of h = 0.05 (substeps = 1) from θ = 0.1, written out by hand
        // from the equations in the module docs.
        let p = CartPole {
            substeps: 1,
            ..CartPole::default()
        };
        let y0 = [0.1, 0.0, 0.0, 0.0];
        let u = 10.0;
        let f = |s: [f64; 4]| {
            let (m, mp, l, g) = (1.1, 0.1, 0.5, 9.81);
            let h = u + mp * l * s[1] * s[1] * s[0].sin();
            let ta = (m * g * s[0].sin() - s[0].cos() * h) / (4.0 / 3.0 * m * l - mp * l * s[0].cos() * s[0].cos());
            [s[1], ta, s[3], (h - mp * l * ta * s[0].cos()) / m]
        };
        let h = 0.05;
        let add =
            |a: [f64; 4], k: [f64; 4], c: f64| [a[0] + c * k[0], a[1] + c * k[1], a[2] + c * k[2], a[3] + c * k[3]];
        let k1 = f(y0);
        let k2 = f(add(y0, k1, h / 2.0));
        let k3 = f(add(y0, k2, h / 2.0));
        let k4 = f(add(y0, k3, h));
        let expected: Vec<f64> = (0..4)
            .map(|i| y0[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
            .collect();
        let mut s = y0;
        p.step(&mut s, u);
        for i in 0..4 {
            assert!(
                (s[i] - expected[i]).abs() < 1e-14,
                "index {i}: {} vs {}",
                s[i],
                expected[i]
            );
        }
        // Pushing right tips the pole left (θ decreases) and moves the cart right.
        assert!(s[1] < 0.0 && s[3] > 0.0);
    }

    #[test]
    fn tilted_pole_falls_to_its_side() {
        let p = CartPole::default();
        let mut s = [0.2, 0.0, 0.0, 0.0];
        let mut cycles = 0;
        while p.region(&s) == Region::Working {
            p.step(&mut s, 0.0);
            cycles += 1;
            assert!(cycles < 100, "pole did not fall");
        }
        assert_eq!(p.region(&s), Region::Failure);
        assert!(s[0] > 0.7);
    }

    #[test]
    fn regions_follow_the_thesis_limits() {
        let p = CartPole::default();
        assert_eq!(p.region(&[0.01, 5.0, 0.01, 5.0]), Region::Goal);
        assert_eq!(p.region(&[0.06, 0.0, 0.0, 0.0]), Region::Working);
        assert_eq!(p.region(&[0.0, 0.0, 0.06, 0.0]), Region::Working);
        assert_eq!(p.region(&[0.7, 0.0, 0.0, 0.0]), Region::Working);
        assert_eq!(p.region(&[0.71, 0.0, 0.0, 0.0]), Region::Failure);
        assert_eq!(p.region(&[0.0, 0.0, -2.41, 0.0]), Region::Failure);
    }

    #[test]
    fn angle_wraps_to_minus_pi_pi() {
        assert!((wrap_angle(3.5) - (3.5 - 2.0 * std::f64::consts::PI)).abs() < 1e-12);
        assert_eq!(wrap_angle(1.0), 1.0);
    }

    #[test]
    fn starts_lie_in_the_declared_box_at_rest() {
        let p = CartPole::default();
        let mut rng = crate::rng::stream(1, crate::rng::Stream::TrainingStarts);
        let mut s = [0.0; 4];
        for _ in 0..1000 {
            p.sample_start(&mut rng, &mut s);
            assert!(s[0].abs() <= 0.5 && s[2].abs() <= 0.5 && s[1] == 0.0 && s[3] == 0.0);
        }
    }
}
