//! `esfq`: make and check single runs from outside the library.
//!
//! - `esfq simulate`: drive a plant (behind a delay) with a given force sequence;
//! - `esfq reservoir`: print the reservoir states for an input sequence, or its
//!   short-term memory capacity (`--memory-capacity`), and
//!   save or load the weights as JSON so another implementation can reproduce them;
//! - `esfq train`: one learning run, written as CSV and JSON.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use serde::Deserialize;

use esfq::config::RunConfig;
use esfq::esn::{Reservoir, ReservoirParams, ReservoirWeights};
use esfq::learner::{EpisodeRecord, Learner, Observer, RunRecord};
use esfq::memory::MemoryConfig;
use esfq::plant::{Costs, Delayed, Dynamics, Plant};

#[derive(Parser)]
#[command(name = "esfq", version, about = "Echo state fitted-Q iteration on delayed plants")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Drive a plant with a force sequence; one CSV row per cycle on stdout.
    ///
    /// Row t holds the state after t cycles, the force that acted on the plant during
    /// cycle t (after the delay), the cost of that transition and the region of the
    /// state; row 0 is the start. Stops when the forces run out or the episode ends.
    Simulate {
        /// cartpole or mountain-car.
        #[arg(long)]
        plant: String,
        /// Start state, comma-separated in the plant's state order
        /// (cartpole: θ,θ̇,x,ẋ; mountain-car: s,ṡ).
        #[arg(long, allow_hyphen_values = true)]
        start: String,
        /// Chosen forces [N]: a comma-separated list, or a file with one force per line.
        #[arg(long, allow_hyphen_values = true)]
        actions: String,
        /// Action delay in cycles.
        #[arg(long, default_value_t = 0)]
        delay: usize,
        /// Force in the delay queue at the start [N].
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
        null_action: f64,
    },
    /// Print the reservoir states x(1..T) for an input CSV (one input vector per row).
    Reservoir {
        /// TOML with `seed` and a `[memory]` table of reservoir parameters, or a full
        /// run config. Not needed with --load-weights.
        #[arg(long)]
        config: Option<PathBuf>,
        /// CSV of inputs, one row per time step; a non-numeric first row is a header.
        #[arg(long, required_unless_present = "memory_capacity")]
        inputs: Option<PathBuf>,
        /// Write W_in, W, leaking rate and activation to this JSON file.
        #[arg(long)]
        save_weights: Option<PathBuf>,
        /// Use the weights in this JSON file instead of drawing them.
        #[arg(long)]
        load_weights: Option<PathBuf>,
        /// Instead of the states, print the reservoir's short-term memory capacity
        /// (Jaeger 2001): MC_k per input for k = 1..40 as CSV, the totals on stderr.
        #[arg(long, conflicts_with = "inputs")]
        memory_capacity: bool,
        /// With --memory-capacity and --config: the number of inputs to draw W_in for.
        #[arg(long, default_value_t = 1, requires = "memory_capacity")]
        input_dim: usize,
        /// With --memory-capacity: the seed of the i.i.d. U[-1, 1] input.
        #[arg(long, default_value_t = 0, requires = "memory_capacity")]
        input_seed: u64,
    },
    /// One learning run (plant, learner, delay, seed); writes record.csv and record.json.
    Train {
        /// Run config (TOML).
        #[arg(long)]
        config: PathBuf,
        /// Output directory.
        #[arg(long, default_value = ".")]
        out: PathBuf,
        /// Override the config's seed.
        #[arg(long)]
        seed: Option<u64>,
        /// Override the config's delay.
        #[arg(long)]
        delay: Option<usize>,
        /// Override the config's number of episodes.
        #[arg(long)]
        episodes: Option<usize>,
    },
}

fn main() -> Result<()> {
    match Cli::parse().command {
        Command::Simulate {
            plant,
            start,
            actions,
            delay,
            null_action,
        } => simulate(&plant, &start, &actions, delay, null_action),
        Command::Reservoir {
            config,
            inputs,
            save_weights,
            load_weights,
            memory_capacity,
            input_dim,
            input_seed,
        } => {
            let (config, save, load) = (config.as_deref(), save_weights.as_deref(), load_weights.as_deref());
            match inputs {
                Some(inputs) => reservoir(config, &inputs, save, load),
                None if memory_capacity => capacity(config, input_dim, input_seed, save, load),
                None => bail!("give --inputs, or --memory-capacity"),
            }
        }
        Command::Train {
            config,
            out,
            seed,
            delay,
            episodes,
        } => train(&config, &out, seed, delay, episodes),
    }
}

/// Parse a comma-separated list of numbers, naming the field and position on error.
fn parse_list(field: &str, text: &str) -> Result<Vec<f64>> {
    text.split(',')
        .enumerate()
        .map(|(i, v)| {
            let v = v.trim();
            match v.parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(x),
                _ => bail!("--{field}: entry {} is `{v}`, expected a finite number", i + 1),
            }
        })
        .collect()
}

fn read_actions(arg: &str) -> Result<Vec<f64>> {
    let path = Path::new(arg);
    if !path.is_file() {
        return parse_list("actions", arg);
    }
    let text = fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, l)| match l.trim().parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => bail!(
                "{}: line {} is `{}`, expected one finite force [N] per line",
                path.display(),
                i + 1,
                l.trim()
            ),
        })
        .collect()
}

fn simulate(plant: &str, start: &str, actions: &str, delay: usize, null_action: f64) -> Result<()> {
    let plant = Plant::by_name(plant).context("--plant")?;
    let start = parse_list("start", start)?;
    if start.len() != plant.state_dim() {
        bail!(
            "--start: {} has {} state variables ({}), got {}",
            plant.name(),
            plant.state_dim(),
            plant.state_names().join(", "),
            start.len()
        );
    }
    let forces = read_actions(actions)?;
    let costs = Costs::default();
    let mut env = Delayed::new(plant.clone(), delay, null_action);
    env.reset(&start);
    let mut out = csv::Writer::from_writer(std::io::stdout().lock());
    let mut header = vec!["t".to_string()];
    header.extend(plant.state_names().iter().map(|s| s.to_string()));
    header.extend(["force_n", "cost", "region"].map(String::from));
    out.write_record(&header)?;
    let row = |t: usize, s: &[f64], rest: [String; 3]| {
        let mut r = vec![t.to_string()];
        r.extend(s.iter().map(|v| format!("{v:e}")));
        r.extend(rest);
        r
    };
    let region = plant.region(&start);
    out.write_record(row(0, &start, [String::new(), String::new(), region.as_str().into()]))?;
    if region.is_terminal() {
        return Ok(out.flush()?);
    }
    for (t, &force) in forces.iter().enumerate() {
        let tr = env.step(force);
        let fields = [
            tr.applied_force.map(|f| format!("{f:e}")).unwrap_or_default(),
            format!("{:e}", costs.of(tr.region)),
            tr.region.as_str().into(),
        ];
        out.write_record(row(t + 1, env.state(), fields))?;
        if tr.region.is_terminal() {
            break;
        }
    }
    Ok(out.flush()?)
}

/// The `esfq reservoir` config: a seed and a `[memory]` table.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ReservoirFile {
    #[serde(default)]
    seed: u64,
    memory: MemoryConfig,
}

fn reservoir_from_config(path: &Path, inputs: usize) -> Result<Reservoir> {
    let text = fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let table: toml::Table = toml::from_str(&text).with_context(|| format!("{}", path.display()))?;
    let (seed, memory) = if table.contains_key("plant") {
        let c = RunConfig::from_toml(&text).with_context(|| format!("{}", path.display()))?;
        (c.seed, c.memory)
    } else {
        let f: ReservoirFile = toml::from_str(&text).with_context(|| format!("{}", path.display()))?;
        (f.seed, f.memory)
    };
    let params: ReservoirParams = match memory {
        MemoryConfig::Reservoir(p) => p,
        other => bail!(
            "{}: memory.kind is `{}`, this command needs `reservoir`",
            path.display(),
            toml::to_string(&other)
                .unwrap_or_default()
                .lines()
                .next()
                .unwrap_or("?")
        ),
    };
    // As a learning run draws it: W again while it is nilpotent (`reservoir_draws`).
    let (reservoir, draws) =
        Reservoir::generate_redrawing(&params, inputs, seed).with_context(|| format!("{}", path.display()))?;
    if draws > 1 {
        let failed = match draws - 1 {
            1 => "the first was".to_string(),
            n => format!("the first {n} were"),
        };
        eprintln!(
            "{}: W drawn {draws} times ({failed} nilpotent), as a learning run draws it",
            path.display()
        );
    }
    Ok(reservoir)
}

fn read_inputs(path: &Path) -> Result<(Vec<f64>, usize)> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_path(path)
        .with_context(|| format!("reading {}", path.display()))?;
    let mut data = Vec::new();
    let mut width = None;
    for (i, rec) in reader.records().enumerate() {
        let rec = rec.with_context(|| format!("{}: malformed CSV", path.display()))?;
        let parsed: Result<Vec<f64>, _> = rec.iter().map(str::parse::<f64>).collect();
        let values = match parsed {
            Ok(v) => v,
            Err(_) if i == 0 => continue, // a header
            Err(_) => bail!("{}: line {} has a non-numeric entry: {:?}", path.display(), i + 1, rec),
        };
        match width {
            None => width = Some(values.len()),
            Some(w) if w != values.len() => {
                bail!(
                    "{}: line {} has {} columns, earlier lines {w}",
                    path.display(),
                    i + 1,
                    values.len()
                )
            }
            _ => {}
        }
        data.extend(values);
    }
    match width {
        Some(w) if w > 0 => Ok((data, w)),
        _ => bail!("{}: no numeric rows", path.display()),
    }
}

/// The reservoir of `esfq reservoir`: loaded from weights, or drawn from a config for
/// `width` inputs; its weights saved where asked.
fn load_or_draw(config: Option<&Path>, width: usize, save: Option<&Path>, load: Option<&Path>) -> Result<Reservoir> {
    let res = match (load, config) {
        (Some(w), _) => {
            let text = fs::read_to_string(w).with_context(|| format!("reading {}", w.display()))?;
            let weights: ReservoirWeights =
                serde_json::from_str(&text).with_context(|| format!("{}: not a weights file", w.display()))?;
            Reservoir::from_weights(&weights).with_context(|| format!("{}", w.display()))?
        }
        (None, Some(c)) => reservoir_from_config(c, width)?,
        (None, None) => bail!("give --config (to draw a reservoir) or --load-weights"),
    };
    if let Some(path) = save {
        fs::write(path, serde_json::to_string_pretty(&res.weights())?)
            .with_context(|| format!("writing {}", path.display()))?;
    }
    Ok(res)
}

/// `esfq reservoir --memory-capacity`: MC_k per input as CSV, totals on stderr.
fn capacity(config: Option<&Path>, inputs: usize, seed: u64, save: Option<&Path>, load: Option<&Path>) -> Result<()> {
    let res = load_or_draw(config, inputs, save, load)?;
    let c = esfq::capacity::CapacityConfig {
        seed,
        ..Default::default()
    };
    let mc = esfq::capacity::memory_capacity(&res, &c)?;
    let mut out = csv::Writer::from_writer(std::io::stdout().lock());
    out.write_record(["input", "k", "mc"])?;
    for (j, per_k) in mc.per_input.iter().enumerate() {
        for (k, v) in per_k.iter().enumerate() {
            out.write_record([j.to_string(), (k + 1).to_string(), format!("{v:.6}")])?;
        }
    }
    out.flush()?;
    let per_input: Vec<String> = mc.per_input_total().iter().map(|v| format!("{v:.3}")).collect();
    eprintln!(
        "memory capacity (k = 1..{}): total {:.3}, per input [{}]; bound N = {} per input for a linear reservoir",
        c.max_delay,
        mc.total(),
        per_input.join(", "),
        res.size()
    );
    Ok(())
}

fn reservoir(config: Option<&Path>, inputs: &Path, save: Option<&Path>, load: Option<&Path>) -> Result<()> {
    let (data, width) = read_inputs(inputs)?;
    let res = load_or_draw(config, width, None, load)?;
    if res.input_dim() != width {
        bail!(
            "{}: rows have {width} columns, the reservoir takes {} inputs",
            inputs.display(),
            res.input_dim()
        );
    }
    if let Some(path) = save {
        fs::write(path, serde_json::to_string_pretty(&res.weights())?)
            .with_context(|| format!("writing {}", path.display()))?;
    }
    let states = res.run(&data);
    let mut out = csv::Writer::from_writer(std::io::stdout().lock());
    let mut header = vec!["t".to_string()];
    header.extend((0..res.size()).map(|i| format!("x{i}")));
    out.write_record(&header)?;
    for (t, x) in states.chunks_exact(res.size()).enumerate() {
        let mut r = vec![(t + 1).to_string()];
        r.extend(x.iter().map(|v| format!("{v:e}")));
        out.write_record(&r)?;
    }
    Ok(out.flush()?)
}

struct Progress(ProgressBar);

impl Observer for Progress {
    fn episode(&mut self, r: &EpisodeRecord, _of: usize) {
        self.0.set_message(format!(
            "goal reach {:>5.1} %  batch {}",
            r.test.goal_reach_pct, r.batch_size
        ));
        self.0.inc(1);
    }
}

fn train(path: &Path, out: &Path, seed: Option<u64>, delay: Option<usize>, episodes: Option<usize>) -> Result<()> {
    let text = fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let mut config = RunConfig::from_toml(&text).with_context(|| format!("{}", path.display()))?;
    config.seed = seed.unwrap_or(config.seed);
    config.delay = delay.unwrap_or(config.delay);
    config.episodes = episodes.unwrap_or(config.episodes);
    config
        .validate()
        .with_context(|| format!("{} with the command-line overrides", path.display()))?;
    let bar = ProgressBar::new(config.episodes as u64);
    bar.set_style(ProgressStyle::with_template(
        "{prefix} [{bar:30}] {pos}/{len} episodes, eta {eta}  {msg}",
    )?);
    bar.set_prefix(format!(
        "{} d={} seed={}",
        config.learner_name(),
        config.delay,
        config.seed
    ));
    let record = Learner::run(&config, &mut Progress(bar.clone()))?;
    bar.finish();
    fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    write_record_csv(&out.join("record.csv"), &record)?;
    let json = serde_json::json!({ "config": config, "record": record });
    fs::write(out.join("record.json"), serde_json::to_string_pretty(&json)?)
        .with_context(|| format!("writing {}", out.join("record.json").display()))?;
    let mut stderr = std::io::stderr().lock();
    writeln!(
        stderr,
        "{}: max goal reach {:.1} % over {} episodes; wrote {}/record.{{csv,json}}",
        record.learner,
        record.max_goal_reach(),
        record.episodes.len(),
        out.display()
    )?;
    Ok(())
}

fn write_record_csv(path: &Path, record: &RunRecord) -> Result<()> {
    let mut w = csv::Writer::from_path(path).with_context(|| format!("writing {}", path.display()))?;
    w.write_record([
        "episode",
        "train_length",
        "train_outcome",
        "train_cost",
        "patterns_added",
        "batch_size",
        "fit_initial_mse",
        "fit_final_mse",
        "goal_reach_pct",
        "failure_pct",
        "mean_test_cost",
        "mean_test_length",
        "interaction_s",
        "q_iteration_s",
        "test_s",
    ])?;
    for e in &record.episodes {
        w.write_record([
            e.episode.to_string(),
            e.train_length.to_string(),
            serde_json::to_value(e.train_outcome)?
                .as_str()
                .unwrap_or_default()
                .to_string(),
            e.train_cost.to_string(),
            e.patterns_added.to_string(),
            e.batch_size.to_string(),
            e.fit.initial_mse.to_string(),
            e.fit.final_mse.to_string(),
            e.test.goal_reach_pct.to_string(),
            e.test.failure_pct.to_string(),
            e.test.mean_cost.to_string(),
            e.test.mean_length.to_string(),
            e.timing.interaction_s.to_string(),
            e.timing.q_iteration_s.to_string(),
            e.timing.test_s.to_string(),
        ])?;
    }
    Ok(w.flush()?)
}
