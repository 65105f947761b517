//! `cargo xtask bench`: the performance figures in one place. It runs the micro
//! benchmarks (`cargo bench --bench core`: FMA peak, Rprop epochs, plant, reservoir,
//! ridge), then times whole runs, each in a child process so that its peak memory
//! is its own: ESFQ and delay-line NFQ (cart-pole, delay 10, 120 episodes, both
//! float types) and the full protocol's largest batch (NFQ, delay 1, 200 episodes),
//! with the share of wall time spent outside the readout's fit (the Rprop epochs),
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
episodes = 80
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

/// `bench-run`: one run of `config`, reported as a JSON line on stdout.
pub fn run_one(config: &Path) -> Result<()> {
    let text = std::fs::read_to_string(config).with_context(|| format!("reading {}", config.display()))?;
    let config = run_config(&text)?;
    let start = Instant::now();
    let record = Learner::run(&config, &mut ())?;
    let wall = start.elapsed().as_secs_f64();
    let sum = |f: fn(&esfq::learner::Timing) -> f64| record.episodes.iter().map(|e| f(&e.timing)).sum::<f64>();
    let fit = sum(|t| t.fit_s);
    let batch = record.episodes.last().map_or(0, |e| e.batch_size);
    // Where the time outside the fit goes: the training episodes (plant, memory,
    // acting), the Q iteration's targets (min over actions of Q on every stored row)
    // and the greedy test rollouts.
    let json = serde_json::json!({
        "wall_s": wall,
        "fit_s": fit,
        "interaction_s": sum(|t| t.interaction_s),
        "targets_s": sum(|t| t.q_iteration_s - t.fit_s),
        "test_s": sum(|t| t.test_s),
        "final_batch": batch,
        "peak_mib": peak_rss_mib(),
    });
    println!("{json}");
    Ok(())
}

/// This process's peak resident memory (VmHWM) in MiB, on Linux.
fn peak_rss_mib() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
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

    println!("\n== ReservoirPy side by side: one 200-step trajectory (benches/reservoir_run_reservoirpy.py) ==");
    let script = repo.join("benches/reservoir_run_reservoirpy.py");
    match Command::new("python3").arg(&script).current_dir(repo).output() {
        Ok(out) if out.status.success() => print!("{}", String::from_utf8_lossy(&out.stdout)),
        Ok(out) => println!(
            "(skipped: {} failed; it needs `pip install reservoirpy==0.4.2`: {})",
            script.display(),
            String::from_utf8_lossy(&out.stderr).lines().last().unwrap_or("")
        ),
        Err(e) => println!("(skipped: no python3: {e})"),
    }
    println!("(esfq's side: reservoir_trajectory_200_steps in the table above)");

    println!("\n== whole runs: cart-pole, one thread, each in its own process ==");
    println!(
        "{:<16} {:>5} {:>8} {:>9} {:>9} {:>9} {:>13} {:>24} {:>11} {:>9}",
        "learner",
        "delay",
        "episodes",
        "precision",
        "wall [s]",
        "fit [s]",
        "outside [%]",
        "train / targets / test [%]",
        "final batch",
        "peak MiB"
    );
    let tmp = std::env::temp_dir().join(format!("esfq-bench-runs-{}", std::process::id()));
    std::fs::create_dir_all(&tmp)?;
    let exe = std::env::current_exe().context("locating the xtask binary")?;
    // (readout table, float type of the readout)
    let mlp = |precision: &'static str| (format!("kind = \"mlp\"\nprecision = \"{precision}\""), precision);
    let ridge = ("kind = \"ridge\"\nregularization = 10.0".to_string(), "f64");
    let runs = [
        ("esfq", "kind = \"reservoir\"\nsize = 20", 10, 120, mlp("f32")),
        ("esfq", "kind = \"reservoir\"\nsize = 20", 10, 120, mlp("f64")),
        // The thesis' other washout reading: the batch grows, so the fit's share does.
        (
            "esfq-washout-1",
            "kind = \"reservoir\"\nsize = 20\nwashout = 1",
            10,
            120,
            mlp("f32"),
        ),
        ("nfq-delay-line", "kind = \"delay_line\"", 10, 120, mlp("f32")),
        ("nfq-delay-line", "kind = \"delay_line\"", 10, 120, mlp("f64")),
        // The full protocol's largest batches: NFQ at delay 1 keeps the pole up longest.
        ("nfq-delay-line", "kind = \"delay_line\"", 1, 200, mlp("f32")),
        // §5.5.3's very large reservoirs with the ridge readout (large-reservoir.toml's
        // protocol, held-out test included).
        (
            "ridge-n1000",
            "kind = \"reservoir\"\nsize = 1000\nwashout = 10",
            1,
            120,
            ridge.clone(),
        ),
        (
            "ridge-n5000",
            "kind = \"reservoir\"\nsize = 5000\nwashout = 10",
            1,
            120,
            ridge.clone(),
        ),
    ];
    for (i, (name, memory, delay, episodes, (readout, precision))) in runs.into_iter().enumerate() {
        let held_out = if name.starts_with("ridge") {
            "[test.held_out]\nsize = 1000\nseed = 2016\n"
        } else {
            ""
        };
        let file = tmp.join(format!("run{i}.toml"));
        std::fs::write(
            &file,
            format!(
                "delay = {delay}\nepisodes = {episodes}\n[plant]\nkind = \"cartpole\"\n[memory]\n{memory}\n[readout]\n{readout}\n{held_out}"
            ),
        )?;
        let out = Command::new(&exe).arg("bench-run").arg(&file).output()?;
        if !out.status.success() {
            bail!("bench-run failed: {}", String::from_utf8_lossy(&out.stderr));
        }
        let m: serde_json::Value = serde_json::from_slice(&out.stdout)?;
        let f = |k: &str| m[k].as_f64().unwrap_or(f64::NAN);
        let pct = |k: &str| 100.0 * f(k) / f("wall_s");
        println!(
            "{name:<16} {delay:>5} {episodes:>8} {precision:>9} {:>9.1} {:>9.1} {:>13.1} {:>24} {:>11} {:>9.1}",
            f("wall_s"),
            f("fit_s"),
            100.0 * (1.0 - f("fit_s") / f("wall_s")),
            format!(
                "{:.1} / {:.1} / {:.1}",
                pct("interaction_s"),
                pct("targets_s"),
                pct("test_s")
            ),
            f("final_batch"),
            f("peak_mib")
        );
    }
    std::fs::remove_dir_all(&tmp).ok();
    println!(
        "(outside = share of wall time not spent in the readout's fit; its parts: the training episodes, the Q targets, the 100 greedy test rollouts per episode)"
    );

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
