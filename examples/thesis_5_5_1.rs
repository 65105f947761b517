//! The thesis' §5.5.1 setting: ridge-readout ESFQ on the mountain car with an action
//! delay of 2 cycles (ρ = 0.40, N = 20, β = 10, 30 washout steps, γ = 0.98, ε = 0.1,
//! 300 cycles per episode). The thesis reports 100 % of 100 test starts after 17
//! episodes. Prints the learning curve of seeds 0..S (default 3).
//!
//! ```text
//! cargo run --release --example thesis_5_5_1 -- [EPISODES] [SEEDS]
//! ```

use esfq::config::RunConfig;
use esfq::learner::Learner;

const CONFIG: &str = r#"
delay = 2
gamma = 0.98
epsilon = 0.1

[plant]
kind = "mountain-car"

[memory]
kind = "reservoir"
size = 20
spectral_radius = 0.40
washout = 30

[readout]
kind = "ridge"
regularization = 10.0
"#;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let episodes: usize = args.next().map_or(Ok(40), |a| a.parse())?;
    let seeds: u64 = args.next().map_or(Ok(3), |a| a.parse())?;
    let mut config = RunConfig::from_toml(CONFIG)?;
    config.episodes = episodes;
    println!("seed,episode,train_length,train_outcome,batch_size,goal_reach_pct,mean_test_length");
    for seed in 0..seeds {
        config.seed = seed;
        let record = Learner::run(&config, &mut ())?;
        for e in &record.episodes {
            println!(
                "{seed},{},{},{:?},{},{:.0},{:.1}",
                e.episode, e.train_length, e.train_outcome, e.batch_size, e.test.goal_reach_pct, e.test.mean_length
            );
        }
        let first100 = record
            .episodes
            .iter()
            .find(|e| e.test.goal_reach_pct >= 100.0)
            .map(|e| e.episode);
        eprintln!(
            "seed {seed}: max goal reach {:.0} %, first episode at 100 %: {first100:?}",
            record.max_goal_reach()
        );
    }
    Ok(())
}
