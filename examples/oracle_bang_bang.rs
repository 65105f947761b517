//! A first look at what a controller that knows the model and the delay can do on the
//! cart-pole (spec §8; the pipeline's oracle is issue 7's). At every cycle it predicts,
//! with the exact model, the state at which the force chosen now will act (the current
//! state advanced through the d forces still in the queue), and applies bang-bang LQR
//! there: ±10 N by the sign of −K·ŝ, K from the discrete Riccati equation of the plant
//! linearised upright. Prints goal-reach % on the 100 test starts per delay.
//!
//! ```text
//! cargo run --release --example oracle_bang_bang
//! ```

use esfq::config::TestConfig;
use esfq::evaluation::TestSet;
use esfq::plant::{CartPole, Delayed, Dynamics, Plant, Region};
use nalgebra::{Matrix4, Vector4};

/// LQR gain of the cart-pole linearised about upright, discretised at its control cycle.
fn lqr_gain(p: &CartPole) -> Vector4<f64> {
    let (m, mp, l, g) = (p.cart_mass + p.pole_mass, p.pole_mass, p.half_length, p.gravity);
    let denom = (4.0 / 3.0) * m * l - mp * l;
    // θ̈ = (M g θ − u) / denom, ẍ = (u − m_p l θ̈) / M, state [θ, θ̇, x, ẋ]
    let a = Matrix4::new(
        0.0,
        1.0,
        0.0,
        0.0, //
        m * g / denom,
        0.0,
        0.0,
        0.0, //
        0.0,
        0.0,
        0.0,
        1.0, //
        -mp * l * (m * g / denom) / m,
        0.0,
        0.0,
        0.0,
    );
    let b = Vector4::new(0.0, -1.0 / denom, 0.0, (1.0 + mp * l / denom) / m);
    let dt = p.dt;
    let ad = Matrix4::identity() + a * dt + a * a * (dt * dt / 2.0);
    let bd = b * dt + a * b * (dt * dt / 2.0);
    let q = Matrix4::from_diagonal(&Vector4::new(100.0, 1.0, 10.0, 1.0));
    let r = 0.01;
    let mut pm = q;
    for _ in 0..5000 {
        let s = r + (bd.transpose() * pm * bd)[0];
        let k = (bd.transpose() * pm * ad) / s;
        pm = q + ad.transpose() * pm * ad - (ad.transpose() * pm * bd) * k;
    }
    let s = r + (bd.transpose() * pm * bd)[0];
    ((bd.transpose() * pm * ad) / s).transpose()
}

fn main() {
    let cp = CartPole::default();
    let k = lqr_gain(&cp);
    let plant = Plant::CartPole(cp.clone());
    let tests = TestSet::draw(&plant, TestConfig::default().size, TestConfig::default().seed);
    println!("delay,goal_reach_pct,failure_pct");
    for delay in [0usize, 1, 2, 3, 5, 7, 10, 15, 20, 25, 27, 30] {
        let mut goals = 0;
        let mut fails = 0;
        for start in &tests.starts {
            let mut env = Delayed::new(plant.clone(), delay, 0.0);
            env.reset(start);
            for _ in 0..200 {
                // Predict where the force chosen now will act.
                let mut s = [0.0; 4];
                s.copy_from_slice(env.state());
                for f in env.delay().pending() {
                    cp.step(&mut s, f);
                }
                let u = -(k[0] * s[0] + k[1] * s[1] + k[2] * s[2] + k[3] * s[3]);
                let force = if u >= 0.0 { 10.0 } else { -10.0 };
                match env.step(force).region {
                    Region::Goal => {
                        goals += 1;
                        break;
                    }
                    Region::Failure => {
                        fails += 1;
                        break;
                    }
                    Region::Working => {}
                }
            }
        }
        let n = tests.starts.len() as f64;
        println!(
            "{delay},{:.0},{:.0}",
            100.0 * goals as f64 / n,
            100.0 * fails as f64 / n
        );
    }
}
