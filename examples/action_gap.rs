//! The action gap of a learner's Q-function over its learning run: after each
//! episode's Q iteration, the mean over the batch's states of max_a Q − min_a Q,
//! against the mean |Q|, beside the test's goal reach. A diagnostic for why fitted-Q
//! learns the undelayed cart-pole and struggles one cycle later (paper, exploration).
//! Prints CSV: seed, episode, goal_reach_pct, gap, mean_abs_q, gap_over_q.
//!
//! ```text
//! cargo run --release --example action_gap -- <delay> <memory: augmented_state|delay_line|reservoir> [seeds] [episodes]
//! ```

use esfq::config::RunConfig;
use esfq::learner::Learner;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let delay: usize = args.first().map_or(1, |a| a.parse().expect("delay: an integer"));
    let memory = args.get(1).map_or("augmented_state", String::as_str);
    let seeds: u64 = args.get(2).map_or(3, |a| a.parse().expect("seeds: an integer"));
    let episodes: usize = args.get(3).map_or(200, |a| a.parse().expect("episodes: an integer"));
    let memory_table = match memory {
        "reservoir" => "kind = \"reservoir\"\nsize = 20\nwashout = 1".to_string(),
        "delay_line" | "augmented_state" => format!("kind = \"{memory}\""),
        other => panic!("memory `{other}`: allowed augmented_state, delay_line, reservoir"),
    };
    println!("seed,episode,goal_reach_pct,gap,mean_abs_q,gap_over_q");
    for seed in 0..seeds {
        let config = RunConfig::from_toml(&format!(
            "delay = {delay}\nseed = {seed}\nepisodes = {episodes}\n[plant]\nkind = \"cartpole\"\n\
             [memory]\n{memory_table}\n[readout]\nkind = \"mlp\"\n"
        ))
        .expect("a valid config");
        let mut learner = Learner::new(&config).expect("a learner");
        for episode in 1..=episodes {
            let record = learner.episode(episode).expect("an episode");
            let (gap, q) = learner.action_gap();
            println!(
                "{seed},{episode},{},{gap:.6},{q:.6},{:.6}",
                record.test.goal_reach_pct,
                gap / q.max(1e-12)
            );
        }
    }
}
