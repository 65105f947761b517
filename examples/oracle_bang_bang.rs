//! What controllers that know the model and the delay can do on the cart-pole's 100
//! test starts (spec §8; `esfq::oracle`): the bang-bang LQR controller with prediction
//! through the delay, the beam search over force sequences, and the ceiling set by the
//! starts lost during the delay. One CSV row per delay.
//!
//! ```text
//! cargo run --release --example oracle_bang_bang [beam width, default 256]
//! ```

use esfq::config::TestConfig;
use esfq::episode::Episode;
use esfq::evaluation::{TestSet, lost_before_first_action};
use esfq::oracle::{bang_bang_lqr, beam_search, goal_reach};
use esfq::plant::Plant;

fn main() {
    let width: usize = std::env::args()
        .nth(1)
        .map_or(256, |a| a.parse().expect("a beam width"));
    let plant = Plant::by_name("cartpole").expect("known plant");
    let test = TestConfig::default();
    let tests = TestSet::draw(&plant, test.size, test.seed);
    println!("delay,bang_bang_lqr_pct,beam_search_pct,ceiling_pct");
    for delay in 0..=30 {
        let episode = Episode::literal(200, delay, 0.0);
        let bang = goal_reach(&plant, &tests, &episode, bang_bang_lqr).expect("cart-pole");
        let beam = goal_reach(&plant, &tests, &episode, |c, s, e| beam_search(c, s, e, width)).expect("cart-pole");
        let ceiling = 100.0 - lost_before_first_action(&plant, &tests, &episode);
        println!("{delay},{bang:.0},{beam:.0},{ceiling:.0}");
    }
}
