//! `cargo xtask bench`: the performance figures in one place. It runs the micro
//! benchmarks (`cargo bench --bench core`: FMA peak, Rprop epochs, plant, reservoir,
//! ridge), then times whole runs: one ESFQ and one delay-line NFQ cell (cart-pole,
//! delay 10, 120 episodes, both float types) with the share of wall time spent
//! outside the readout's fit (the Rprop epochs),
//! and a sweep of 8 cells with `--jobs 1` and `--jobs 2`. It prints numbers, not
//! verdicts.

use std::path::Path;
use std::process::Command;
use std::time::Instant;

use anyhow::{Context, Result, bail};

use esfq::learner::Learner;

use crate::cache::{Cache, Provenance};
use crate::experiment::Experiment;

/// The sweep: 8 cells of a few seconds each, in a file of its own so that no target
/// or cache of the repository is touched.
const SWEEP: &str = r#"description = "bench sweep"
[base]
episodes = 25
[base.plant]
kind = "cartpole"
[[learner]]
name = "esfq"
memory = { kind = "reservoir", size = 20, washout = 1 }
readout = { kind = "mlp" }
[[learner]]
name = "nfq"
memory = { kind = "delay_line" }
readout = { kind = "mlp" }
[profile.full]
delays = [1, 2]
seeds = 2
[profile.default]
delays = [1, 2]
seeds = 2
[profile.quick]
delays = [1]
seeds = 1
"#;

fn run_config(text: &str) -> Result<esfq::config::RunConfig> {
    Ok(esfq::config::RunConfig::from_toml(text)?)
}

/// Run everything and print the tables.
pub fn run(repo: &Path) -> Result<()> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    println!("== micro benchmarks (cargo bench --bench core) ==");
    let status = Command::new(&cargo)
        .args(["bench", "--package", "esfq", "--bench", "core"])
        .current_dir(repo)
        .status()
        .context("running cargo bench")?;
    if !status.success() {
        bail!("cargo bench failed");
    }

    println!("\n== whole runs: cart-pole, delay 10, MLP readout, 120 episodes, one thread ==");
    println!(
        "{:<16} {:>9} {:>9} {:>10} {:>16} {:>12}",
        "learner", "precision", "wall [s]", "fit [s]", "outside fit [%]", "final batch"
    );
    for (name, memory) in [
        ("esfq", "kind = \"reservoir\"\nsize = 20"),
        ("nfq-delay-line", "kind = \"delay_line\""),
    ] {
        for precision in ["f32", "f64"] {
            let config = run_config(&format!(
                "delay = 10\nepisodes = 120\n[plant]\nkind = \"cartpole\"\n[memory]\n{memory}\n[readout]\nkind = \"mlp\"\nprecision = \"{precision}\"\n"
            ))?;
            let start = Instant::now();
            let record = Learner::run(&config, &mut ())?;
            let wall = start.elapsed().as_secs_f64();
            let fit: f64 = record.episodes.iter().map(|e| e.timing.fit_s).sum();
            let batch = record.episodes.last().map_or(0, |e| e.batch_size);
            println!(
                "{name:<16} {precision:>9} {wall:>9.1} {fit:>10.1} {:>16.1} {batch:>12}",
                100.0 * (1.0 - fit / wall)
            );
        }
    }

    println!("\n== sweep of 8 cells ==");
    let tmp = std::env::temp_dir().join(format!("esfq-bench-{}", std::process::id()));
    std::fs::create_dir_all(&tmp)?;
    let file = tmp.join("bench-sweep.toml");
    std::fs::write(&file, SWEEP)?;
    let cells = Experiment::load(&file)?.cells("default")?;
    let provenance = Provenance::gather(repo);
    let mut times = Vec::new();
    for jobs in [1usize, 2] {
        let cache = Cache::new(&tmp.join(format!("jobs{jobs}")));
        let start = Instant::now();
        crate::run::ensure(&cells, &cache, &provenance, jobs, true)?;
        times.push(start.elapsed().as_secs_f64());
    }
    std::fs::remove_dir_all(&tmp).ok();
    println!("{:<8} {:>9}", "jobs", "wall [s]");
    println!("{:<8} {:>9.1}", 1, times[0]);
    println!("{:<8} {:>9.1}", 2, times[1]);
    println!("speed-up with 2 jobs: {:.2}x", times[0] / times[1]);
    Ok(())
}
