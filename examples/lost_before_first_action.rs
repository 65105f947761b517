//! How many of the fixed test starts are already lost before the first chosen action
//! can act: with delay d the plant runs d cycles under the null action, and a start
//! that leaves the working region in that time cannot be saved by any controller.
//! Prints one CSV row per delay for both plants.
//!
//! ```text
//! cargo run --release --example lost_before_first_action
//! ```

use esfq::config::TestConfig;
use esfq::evaluation::TestSet;
use esfq::plant::{Delayed, Plant, Region};

fn main() {
    let test = TestConfig::default();
    println!("plant,delay,lost_pct");
    for name in ["cartpole", "mountain-car"] {
        let plant = Plant::by_name(name).expect("known plant");
        let tests = TestSet::draw(&plant, test.size, test.seed);
        for delay in 0..=30 {
            let lost = tests
                .starts
                .iter()
                .filter(|s| {
                    let mut env = Delayed::new(plant.clone(), delay, 0.0);
                    env.reset(s);
                    // d cycles run under the queued null action, whatever is chosen now.
                    (0..delay).any(|_| env.step(0.0).region == Region::Failure)
                })
                .count();
            println!("{name},{delay},{:.0}", 100.0 * lost as f64 / tests.starts.len() as f64);
        }
    }
}
