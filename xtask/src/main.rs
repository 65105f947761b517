//! `cargo xtask`: the reproduction pipeline. Data flows one way: declared experiments
//! (`experiments/*.toml`) → cells → cached cell results (`results/cells/`) →
//! aggregated tables (`results/<target>/<profile>/`).
//!
//! - `reproduce <target>`: compute the missing cells a target needs, then aggregate;
//! - `list`: every target, with its cell count per profile;
//! - `plan <target>` / `run-cell --plan F --index I`: the same work split for any
//!   scheduler (a Slurm job array, GNU parallel, …); `reproduce` then finds it cached.

mod ablation;
mod aggregate;
mod bench;
mod cache;
mod capacity;
mod checkout;
mod decoupling;
mod experiment;
mod figures;
mod headline;
mod hpo;
mod listing;
mod paper;
mod plans;
mod probe_choice;
mod probes;
mod run;
mod search;
mod slurm;
mod stats;
mod summary;
mod targets;

pub use checkout::repo;
use listing::list;
use plans::{Only, plan, run_cell, write_plan};

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};

use cache::{Cache, Lookup, Provenance};
use experiment::{Catalog, Cell, Experiment, PROFILES};
use targets::Target;

#[derive(Parser)]
#[command(
    name = "cargo xtask",
    about = "Reproduce the thesis' experiments, tables and figures"
)]
struct Cli {
    /// Folder of declared experiments.
    #[arg(long, global = true, default_value_os_t = repo().join("experiments"))]
    experiments: PathBuf,
    /// Folder of results (cell cache and tables).
    #[arg(long, global = true, default_value_os_t = repo().join("results"))]
    results: PathBuf,
    /// Folder of figures.
    #[arg(long, global = true, default_value_os_t = repo().join("figures"))]
    figures: PathBuf,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Compute what a target needs (only what is not cached) and aggregate it.
    Reproduce {
        /// A target of `cargo xtask list`: a thesis figure or table, a study, or a declared
        /// experiment by its file name; or `all`, every target but the declared
        /// experiments that are no target (run those by name).
        target: String,
        /// quick (CI), default (the README's main job) or full (the thesis' protocol).
        #[arg(long, default_value = "default", value_parser = PROFILES)]
        profile: String,
        /// Parallel cells (default: all cores).
        #[arg(long)]
        jobs: Option<usize>,
        /// Recompute cached cells.
        #[arg(long)]
        force: bool,
    },
    /// List the targets with a description and their cells per profile.
    List,
    /// Write the missing cells of a target as a JSON plan for an external scheduler.
    Plan {
        /// A target or `all`.
        target: String,
        #[arg(long, default_value = "default", value_parser = PROFILES)]
        profile: String,
        /// Where to write the plan (default: results/plans/<target>-<profile>.json).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Only these learners (comma-separated; a trailing `*` matches a prefix,
        /// e.g. `nfq-augmented*`), to run some cells of a long sweep first.
        #[arg(long, value_delimiter = ',')]
        learners: Vec<String>,
        /// Only these delays (comma-separated).
        #[arg(long, value_delimiter = ',')]
        delays: Vec<usize>,
    },
    /// Redraw a target's figures from its committed tables, computing nothing (after a
    /// change to a figure alone; a memory experiment's tables cost minutes to remake).
    Draw {
        /// A target or `all`.
        target: String,
        #[arg(long, default_value = "default", value_parser = PROFILES)]
        profile: String,
    },
    /// Print the performance figures: micro benchmarks, whole runs, an 8-cell sweep.
    Bench,
    /// Regenerate the write-up in paper/ from paper/src/ and results/.
    Paper,
    /// Write a Slurm job array for a target's missing cells (one `run-cell` per task)
    /// and a dependent merge job (`reproduce`); print the `sbatch` commands, or submit.
    Slurm {
        target: String,
        #[arg(long, default_value = "default", value_parser = PROFILES)]
        profile: String,
        /// Partition for both jobs (default: the cluster's default).
        #[arg(long)]
        partition: Option<String>,
        /// Most array tasks running at once (`--array=…%K`).
        #[arg(long, default_value_t = 64)]
        max_parallel: usize,
        /// Time limit per task, in Slurm's format.
        #[arg(long, default_value = "02:00:00")]
        time: String,
        /// Submit with sbatch instead of printing the commands.
        #[arg(long)]
        submit: bool,
    },
    /// Copy a search's best configuration per delay from results/<target>/<profile>/
    /// into experiments/searched/<target>-<profile>.toml, where learners declared
    /// with `searched = "<target>"` read it: a deliberate step, committed with the
    /// cells it names.
    Adopt {
        /// The search target (e.g. `hpo`).
        target: String,
        #[arg(long, default_value = "default", value_parser = PROFILES)]
        profile: String,
    },
    /// Recompute cached cells from the config stored in each file and compare the
    /// results bitwise (wall times aside): a check of reproducibility across
    /// machines, commits or float types.
    Verify {
        /// Cell files (`results/cells/<key>.json.gz`, or `.json` for older cells).
        files: Vec<PathBuf>,
        /// Run MLP readouts with this float type instead of the stored one (cells
        /// from before the f32 kernel store no `precision` and read as f32).
        #[arg(long, value_parser = ["f32", "f64"])]
        precision: Option<String>,
    },
    /// One learning run in this process, for `bench`: prints its wall time, time in
    /// the fit, final batch and the process's peak memory as one JSON line.
    #[command(hide = true)]
    BenchRun {
        /// The run config (TOML).
        config: PathBuf,
    },
    /// Delete cached cells that no profile of any declared experiment names any more
    /// (cells written while gc runs, e.g. by a sweep beside it, are kept).
    Gc {
        /// Only list what would be deleted.
        #[arg(long)]
        dry_run: bool,
    },
    /// Compute one cell of a plan (a no-op if it is cached already).
    RunCell {
        /// The plan file.
        #[arg(long)]
        plan: PathBuf,
        /// Index of the cell in the plan (0-based; e.g. $SLURM_ARRAY_TASK_ID).
        #[arg(long)]
        index: usize,
    },
}

/// A user's mistake is not a crash: the error and its causes, without a backtrace even
/// when `RUST_BACKTRACE` is set.
fn main() -> std::process::ExitCode {
    match run_command() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

fn run_command() -> Result<()> {
    // SAFETY: no other thread exists yet. One polars thread keeps every aggregation
    // in row order (bitwise-stable tables); the tables are small.
    unsafe { std::env::set_var("POLARS_MAX_THREADS", "1") };
    let cli = Cli::parse();
    match cli.command {
        Command::Reproduce {
            target,
            profile,
            jobs,
            force,
        } => {
            let jobs = jobs
                .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
                .max(1);
            reproduce(
                &cli.experiments,
                &cli.results,
                &cli.figures,
                &target,
                &profile,
                jobs,
                force,
            )
        }
        Command::List => list(&cli.experiments, &cli.results),
        Command::Draw { target, profile } => draw(&cli.results, &cli.figures, &target, &profile),
        Command::Plan {
            target,
            profile,
            out,
            learners,
            delays,
        } => plan(
            &cli.experiments,
            &cli.results,
            &target,
            &profile,
            out,
            &Only { learners, delays },
        ),
        Command::RunCell { plan, index } => run_cell(&cli.results, &plan, index),
        Command::Gc { dry_run } => gc(&cli.experiments, &cli.results, dry_run),
        Command::Bench => bench::run(&repo()),
        Command::BenchRun { config } => bench::run_one(&config),
        Command::Verify { files, precision } => verify(&files, precision.as_deref()),
        Command::Slurm {
            target,
            profile,
            partition,
            max_parallel,
            time,
            submit,
        } => {
            let (plan_path, n) = write_plan(
                &cli.experiments,
                &cli.results,
                &target,
                &profile,
                None,
                &Only::default(),
            )?;
            let job = slurm::Job {
                target: &target,
                profile: &profile,
                plan: &plan_path,
                cells: n,
                partition: partition.as_deref(),
                max_parallel,
                time: &time,
                experiments: &cli.experiments,
                results: &cli.results,
                figures: &cli.figures,
            };
            slurm::run(&job, submit)
        }
        Command::Paper => {
            for f in paper::run(&repo(), &cli.results, &repo().join("paper"))? {
                eprintln!("wrote {}", f.display());
            }
            Ok(())
        }
        Command::Adopt { target, profile } => adopt(&cli.experiments, &cli.results, &target, &profile),
    }
}

/// The experiments of `target`, or why it cannot be made yet.
pub(crate) fn experiments_of<'a>(target: &Target, all: &'a Catalog) -> Result<Vec<&'a Experiment>> {
    target
        .experiments
        .iter()
        .map(|name| all.get(name).with_context(|| format!("{} cannot be made", target.name)))
        .collect()
}

pub(crate) fn cells_of(experiments: &[&Experiment], profile: &str) -> Result<Vec<Cell>> {
    let mut cells = Vec::new();
    for e in experiments {
        cells.extend(e.cells(profile)?);
    }
    Ok(cells)
}

/// The name of `known` nearest to `name` by edit distance, if a typo away (at most a
/// third of its length, and 3, edits).
fn closest<'a>(name: &str, known: &'a [String]) -> Option<&'a str> {
    fn distance(a: &str, b: &str) -> usize {
        let b: Vec<char> = b.chars().collect();
        let mut row: Vec<usize> = (0..=b.len()).collect();
        for (i, ca) in a.chars().enumerate() {
            let mut prev = row[0];
            row[0] = i + 1;
            for (j, &cb) in b.iter().enumerate() {
                let cur = row[j + 1];
                row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
                prev = cur;
            }
        }
        row[b.len()]
    }
    let limit = (name.chars().count() / 3).clamp(1, 3);
    known
        .iter()
        .map(|k| (distance(name, k), k))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, k)| k.as_str())
}

/// Targets that can be made, and the reasons for those that cannot (only `all` may skip).
pub(crate) fn buildable<'a>(name: &str, all: &'a Catalog) -> Result<Vec<(Target, Vec<&'a Experiment>)>> {
    let mut out = Vec::new();
    // A declared learning experiment that is no thesis target runs under its own name.
    let resolved = match targets::resolve(name) {
        Ok(t) => t,
        Err(_) => match all.experiments.get(name) {
            Some(exp) if matches!(exp.body, experiment::Body::Learning(_)) => {
                vec![targets::generic(name, &exp.description)]
            }
            _ if all.broken.contains_key(name) => return Err(all.get(name).unwrap_err()),
            _ => {
                let mut known: Vec<String> = targets::TARGETS.iter().map(|t| t.name.to_string()).collect();
                known.extend(all.experiments.keys().cloned());
                let hint = closest(name, &known).map_or(String::new(), |k| format!("; did you mean `{k}`?"));
                bail!(
                    "unknown target `{name}`{hint} (targets: {}; declared experiments: {})",
                    targets::names(),
                    all.experiments.keys().cloned().collect::<Vec<_>>().join(", ")
                );
            }
        },
    };
    for t in resolved {
        match experiments_of(&t, all) {
            Ok(e) => out.push((t, e)),
            Err(why) if name == "all" => eprintln!("skipping {}: {why}", t.name),
            Err(why) => return Err(why),
        }
    }
    Ok(out)
}

fn reproduce(
    exp_dir: &Path,
    results: &Path,
    figures_dir: &Path,
    name: &str,
    profile: &str,
    jobs: usize,
    force: bool,
) -> Result<()> {
    let all = experiment::load_all(exp_dir)?;
    let targets = buildable(name, &all)?;
    let cache = Cache::new(results);
    let mut seen = BTreeSet::new();
    let mut cells = Vec::new();
    for (_, exps) in &targets {
        for c in cells_of(exps, profile)? {
            if seen.insert(c.key.clone()) {
                cells.push(c);
            }
        }
    }
    let provenance = Provenance::gather(&repo());
    run::ensure(&cells, &cache, &provenance, jobs, force)?;
    for (target, exps) in &targets {
        let mut loaded = Vec::new();
        for cell in cells_of(exps, profile)? {
            match cache.lookup(&cell) {
                Lookup::Hit(file) => loaded.push((cell, file.record)),
                Lookup::Missing => bail!("cell {} vanished from the cache", cell.identity.label()),
                Lookup::Corrupt(why) => bail!("{}: {why}", cache.path(&cell.key).display()),
            }
        }
        let dir = results.join(target.name).join(profile);
        let mut written = Vec::new();
        if target.tables.contains(&targets::Table::Evaluations) {
            let Some(exp) = exps.iter().find(|e| e.search_profile(profile).is_ok()) else {
                bail!("{}: no search experiment with a `{profile}` profile", target.name);
            };
            let searches = hpo::run(exp, profile, &cache, &provenance, jobs)?;
            let best = dir.join("best_per_delay.toml");
            written.extend(hpo::write(&dir, &best, profile, &searches)?);
        }
        written.extend(
            aggregate::write_tables(&dir, profile, target.tables, &loaded, exps, &cache)
                .with_context(|| format!("aggregating {}", target.name))?,
        );
        eprintln!(
            "{} ({profile}): {} cells → {} tables in {}",
            target.name,
            loaded.len(),
            written.len() / 2,
            dir.display()
        );
        cache::write_atomic(
            &dir.join("summary.yaml"),
            summary::summarise(target, profile, &dir)?.as_bytes(),
        )?;
        if figures::has_figure(target.name) || targets::is_generic(target) {
            let files = figures::draw(target, profile, &dir, figures_dir)
                .with_context(|| format!("drawing {}", target.name))?;
            eprintln!("{} ({profile}): drew {}", target.name, files[0].display());
        } else {
            eprintln!("{}: no drawing function yet (tables and summary only)", target.name);
        }
    }
    Ok(())
}

fn draw(results: &Path, figures_dir: &Path, target: &str, profile: &str) -> Result<()> {
    for t in targets::resolve(target)? {
        if !figures::has_figure(t.name) {
            continue;
        }
        let dir = results.join(t.name).join(profile);
        if !dir.exists() {
            bail!(
                "{}: no tables at {}: run `cargo xtask reproduce {} --profile {profile}` first",
                t.name,
                dir.display(),
                t.name
            );
        }
        let files = figures::draw(&t, profile, &dir, figures_dir).with_context(|| format!("drawing {}", t.name))?;
        eprintln!("{} ({profile}): drew {}", t.name, files[0].display());
    }
    Ok(())
}

fn gc(exp_dir: &Path, results: &Path, dry_run: bool) -> Result<()> {
    // A run going on beside gc writes cells that the replay below cannot have seen:
    // anything written after gc started is kept.
    // (Two seconds of margin: file times come from a coarser clock than `now`.)
    let started = std::time::SystemTime::now() - std::time::Duration::from_secs(2);
    let all = experiment::load_all(exp_dir)?;
    // A broken file's cells are live too, and gc cannot know them: refuse.
    if let Some((name, why)) = all.broken.iter().next() {
        bail!(
            "gc needs every declaration to load, or it would remove the cells of a broken one: \
             experiments/{name}.toml: {why}"
        );
    }
    let mut live = BTreeSet::new();
    let cache = Cache::new(results);
    for e in all.experiments.values() {
        for p in PROFILES {
            live.extend(e.cells(p)?.into_iter().map(|c| c.key));
            if e.search_profile(p).is_ok() {
                // A search's cells are known only by replaying it from the cache.
                live.extend(hpo::cached_keys(e, p, &cache)?);
            }
        }
    }
    let dir = results.join("cells");
    let mut removed = 0;
    for entry in std::fs::read_dir(&dir)
        .with_context(|| format!("reading {}", dir.display()))?
        .flatten()
    {
        let path = entry.path();
        let Some(key) = path.file_name().and_then(|n| n.to_str()).and_then(cache::key_of) else {
            continue;
        };
        let fresh = entry.metadata().and_then(|m| m.modified()).is_ok_and(|t| t >= started);
        if !live.contains(key) && !fresh {
            if !dry_run {
                match std::fs::remove_file(&path) {
                    Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
                        return Err(e).with_context(|| format!("removing {}", path.display()));
                    }
                    _ => {}
                }
            }
            println!("{}", path.display());
            removed += 1;
        }
    }
    eprintln!(
        "{removed} cells {} (no declared experiment names them)",
        if dry_run { "would be removed" } else { "removed" }
    );
    Ok(())
}

fn adopt(exp_dir: &Path, results: &Path, target: &str, profile: &str) -> Result<()> {
    let from = results.join(target).join(profile).join("best_per_delay.toml");
    if !from.exists() {
        bail!(
            "{} does not exist: run `cargo xtask reproduce {target} --profile {profile}` first",
            from.display()
        );
    }
    let found = experiment::Searched::read(&from)?;
    let to = exp_dir.join("searched").join(format!("{target}-{profile}.toml"));
    cache::write_atomic(&to, &std::fs::read(&from)?)?;
    eprintln!(
        "adopted {} ({} delays: {:?}) as {}",
        from.display(),
        found.by_delay.len(),
        found.by_delay.keys().collect::<Vec<_>>(),
        to.display()
    );
    Ok(())
}

fn verify(files: &[PathBuf], precision: Option<&str>) -> Result<()> {
    let mut differ = 0;
    for path in files {
        let text = cache::read_cell(path).with_context(|| format!("reading {}", path.display()))?;
        let file: cache::CellFile =
            serde_json::from_str(&text).with_context(|| format!("{}: not a cell file", path.display()))?;
        let mut config = file.config.clone();
        if let (Some(p), esfq::readout::ReadoutConfig::Mlp(m)) = (precision, &mut config.readout) {
            m.precision = if p == "f64" {
                esfq::readout::Precision::F64
            } else {
                esfq::readout::Precision::F32
            };
        }
        let mut fresh = esfq::learner::Learner::run(&config, &mut ())?;
        let mut stored = file.record.clone();
        for r in [&mut fresh, &mut stored] {
            for e in &mut r.episodes {
                e.timing = Default::default();
            }
        }
        let same = serde_json::to_string(&fresh)? == serde_json::to_string(&stored)?;
        if !same {
            differ += 1;
        }
        // Whether today's code still files this config under the same key (a new option
        // left out of the serialised config at its default keeps every key).
        let key = if experiment::cache_key(&file.identity, &file.config) == file.key {
            "same key"
        } else {
            "another key today"
        };
        println!(
            "{} {}: {}, {key}",
            path.display(),
            file.identity.label(),
            if same { "identical" } else { "DIFFERENT" }
        );
    }
    if differ > 0 {
        bail!("{differ} of {} cells differ", files.len());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::closest;

    #[test]
    fn an_unknown_target_a_typo_away_gets_a_suggestion_and_a_distant_one_none() {
        let known: Vec<String> = ["fig5.7", "fig5.10", "my-study", "ablation"].map(String::from).to_vec();
        assert_eq!(closest("my-studdy", &known), Some("my-study"));
        assert_eq!(closest("fig5.77", &known), Some("fig5.7"));
        assert_eq!(closest("ablatoin", &known), Some("ablation"));
        assert_eq!(closest("xyzzy", &known), None);
    }
}
