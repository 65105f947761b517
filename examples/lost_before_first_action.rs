//! How many of the fixed test starts are already lost before the first chosen action
//! can act: with delay d the plant runs d cycles under the null action, and a start
//! that leaves the working region in that time cannot be saved by any controller.
//! Prints one CSV row per delay for both plants; an optional argument narrows the
//! cart-pole's start angles to θ ~ U[−θmax, θmax] (the default is 0.5 rad).
//!
//! ```text
//! cargo run --release --example lost_before_first_action [θmax]
//! ```

use esfq::config::TestConfig;
use esfq::episode::Episode;
use esfq::evaluation::{TestSet, lost_before_first_action};
use esfq::plant::{CartPole, Plant};

fn main() {
    let test = TestConfig::default();
    println!("plant,delay,lost_pct");
    let theta_max: Option<f64> = std::env::args().nth(1).map(|a| a.parse().expect("θmax in rad"));
    for name in ["cartpole", "mountain-car"] {
        let plant = match (name, theta_max) {
            ("cartpole", Some(t)) => Plant::CartPole(CartPole {
                start_theta: [-t, t],
                ..CartPole::default()
            }),
            _ => Plant::by_name(name).expect("known plant"),
        };
        let tests = TestSet::draw(&plant, test.size, test.seed);
        for delay in 0..=30 {
            let lost = lost_before_first_action(&plant, &tests, &Episode::literal(plant.default_cycles(), delay, 0.0));
            println!("{name},{delay},{lost:.0}");
        }
    }
}
