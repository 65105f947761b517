//! `cargo xtask`: the reproduction pipeline. Data flows one way: declared experiments
//! (`experiments/*.toml`) → cells → cached cell results (`results/cells/`) →
//! aggregated tables (`results/<target>/<profile>/`).
//!
//! - `reproduce <target>`: compute the missing cells a target needs, then aggregate;
//! - `list`: every target, with its cell count per profile;
//! - `plan <target>` / `run-cell --plan F --index I`: the same work split for any
//!   scheduler (a Slurm job array, GNU parallel, …); `reproduce` then finds it cached.

mod aggregate;
mod bench;
mod cache;
mod capacity;
mod experiment;
mod figures;
mod hpo;
mod paper;
mod probes;
mod run;
mod search;
mod slurm;
mod stats;
mod summary;
mod targets;

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use clap::{Parser, Subcommand};
use serde::{Deserialize, Serialize};

use cache::{Cache, Lookup, Provenance};
use experiment::{Cell, Experiment, PROFILES};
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
        /// A figure or table (`cargo xtask list`), or `all`.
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

/// The workspace root.
pub fn repo() -> PathBuf {
    static ROOT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    ROOT.get_or_init(find_repo).clone()
}

/// The checkout this run works in, found at run time, never from the path the binary
/// was compiled in (one target directory shared by two checkouts, as with a global
/// `CARGO_TARGET_DIR` or git worktrees, hands either checkout the other's binary):
/// `ESFQ_REPO` if set (the Slurm scripts set it); else the workspace above
/// `CARGO_MANIFEST_DIR`, which cargo sets for the process `cargo xtask` runs, to the
/// checkout the command was typed in; else the nearest ancestor of the current
/// directory that holds `xtask/Cargo.toml`; else the current directory.
fn find_repo() -> PathBuf {
    if let Some(r) = std::env::var_os("ESFQ_REPO") {
        return PathBuf::from(r);
    }
    if let Some(m) = std::env::var_os("CARGO_MANIFEST_DIR") {
        let m = PathBuf::from(m);
        if let Some(root) = m.parent().filter(|r| is_checkout(r)) {
            return root.to_path_buf();
        }
    }
    let here = std::env::current_dir().unwrap_or_else(|_| PathBuf::from("."));
    here.ancestors()
        .find(|d| is_checkout(d))
        .map_or(here.clone(), Path::to_path_buf)
}

/// Whether `dir` looks like a checkout of this repository.
fn is_checkout(dir: &Path) -> bool {
    dir.join("xtask").join("Cargo.toml").is_file() && dir.join("Cargo.toml").is_file()
}

/// A plan: the missing cells of a target and profile.
#[derive(Serialize, Deserialize)]
struct Plan {
    target: String,
    profile: String,
    algorithm_version: u32,
    cells: Vec<Cell>,
}

fn main() -> Result<()> {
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
fn experiments_of<'a>(target: &Target, all: &'a BTreeMap<String, Experiment>) -> Result<Vec<&'a Experiment>> {
    target
        .experiments
        .iter()
        .map(|name| {
            all.get(*name)
                .ok_or_else(|| anyhow!("{} needs experiments/{name}.toml, which does not exist", target.name))
        })
        .collect()
}

fn cells_of(experiments: &[&Experiment], profile: &str) -> Result<Vec<Cell>> {
    let mut cells = Vec::new();
    for e in experiments {
        cells.extend(e.cells(profile)?);
    }
    Ok(cells)
}

/// Targets that can be made, and the reasons for those that cannot (only `all` may skip).
fn buildable<'a>(name: &str, all: &'a BTreeMap<String, Experiment>) -> Result<Vec<(Target, Vec<&'a Experiment>)>> {
    let mut out = Vec::new();
    // A declared learning experiment that is no thesis target runs under its own name.
    let resolved = match targets::resolve(name) {
        Ok(t) => t,
        Err(e) => match all.get(name) {
            Some(exp) if matches!(exp.body, experiment::Body::Learning(_)) => {
                vec![targets::generic(name, &exp.description)]
            }
            _ => {
                return Err(e.context(format!(
                    "nor is `{name}` a learning experiment in {} ({})",
                    "experiments/",
                    all.keys().cloned().collect::<Vec<_>>().join(", ")
                )));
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

fn list(exp_dir: &Path, results: &Path) -> Result<()> {
    let all = experiment::load_all(exp_dir)?;
    let cache = Cache::new(results);
    // The default and full cells not yet cached, per target (`Uncached`).
    let mut open: Vec<Uncached> = Vec::new();
    // Targets marked "-" (a search not yet adopted) have no cells to count.
    let mut unadopted = false;
    println!(
        "{:<16} {:>7} {:>7} {:>7}  description",
        "target", "quick", "default", "full"
    );
    for t in targets::TARGETS {
        let exps = experiments_of(t, &all)?;
        let counts: Vec<String> = PROFILES
            .iter()
            .map(|p| {
                if t.tables.contains(&targets::Table::Evaluations) {
                    // A search: the configurations it proposes (its cells depend on
                    // the race, 1 to max_seeds per configuration).
                    let n: usize = exps
                        .iter()
                        .filter_map(|e| e.search_profile(p).ok())
                        .map(|(_, s)| {
                            s.delays.len() * s.strategies.len() * s.searches as usize * s.settings.evaluations
                        })
                        .sum();
                    Ok(format!("{n}*"))
                } else if t.tables.contains(&targets::Table::MemoryCapacity)
                    || t.tables.contains(&targets::Table::Probes)
                {
                    // Measurements, made when the tables are written (not cached cells).
                    let mut n = 0;
                    for e in &exps {
                        n += e.measurements(p)?.len() + e.probe_jobs(p)?.len();
                    }
                    Ok(format!("{n}m"))
                } else if exps.iter().any(|e| e.missing_searched(p).is_some()) {
                    unadopted = true;
                    Ok("-".to_string())
                } else {
                    let cells = cells_of(&exps, p)?;
                    let names: Vec<&str> = exps.iter().map(|e| e.name.as_str()).collect();
                    note_uncached(&mut open, &cache, t.name, names.join(","), p, &cells);
                    Ok(cells.len().to_string())
                }
            })
            .collect::<Result<_>>()?;
        // PROFILES is quick, default, full.
        println!(
            "{:<16} {:>7} {:>7} {:>7}  {}",
            t.name, counts[0], counts[1], counts[2], t.description
        );
    }
    println!("{:<16} {:>7} {:>7} {:>7}  every target above", "all", "", "", "");
    // Declared learning experiments no thesis target reads run under their own name.
    let used: BTreeSet<&str> = targets::TARGETS
        .iter()
        .flat_map(|t| t.experiments.iter().copied())
        .collect();
    for e in all.values() {
        if used.contains(e.name.as_str()) || !matches!(e.body, experiment::Body::Learning(_)) {
            continue;
        }
        let counts: Vec<String> = PROFILES
            .iter()
            .map(|p| {
                if e.missing_searched(p).is_some() {
                    unadopted = true;
                    Ok("-".to_string())
                } else {
                    let cells = e.cells(p)?;
                    note_uncached(&mut open, &cache, &e.name, e.name.clone(), p, &cells);
                    Ok(cells.len().to_string())
                }
            })
            .collect::<Result<_>>()?;
        println!(
            "{:<16} {:>7} {:>7} {:>7}  {} (declared experiment: generic tables and figures)",
            e.name, counts[0], counts[1], counts[2], e.description
        );
    }
    if open.is_empty() {
        let which = if unadopted {
            "of the default and full profiles counted above (not those marked -)"
        } else {
            "of the default and full profiles"
        };
        println!("\nevery cell {which} is in {}", cache.dir().display());
    } else {
        println!(
            "\nnot yet in {} (`reproduce` computes them first; `cargo xtask plan` lists them;\nquick cells are not committed and take seconds):",
            cache.dir().display()
        );
        for u in &open {
            println!(
                "  {:<32} {:<8} {} of {} cells",
                u.names.join(", "),
                u.profile,
                u.absent,
                u.total
            );
        }
    }
    println!(
        "\n(cells: learning runs; *: configurations the search proposes, each run on 1 to max_seeds seeds;\n m: reservoirs measured or memories probed when the tables are written, not cached;\n -: needs a search's results adopted first, see `cargo xtask adopt`)\n\nexperiments:"
    );
    for e in all.values() {
        println!("  {:<20} {}", e.name, e.description);
    }
    Ok(())
}

/// Cells of a `list` line not yet in the cache (their file's presence is what is
/// counted: opening 26 000 cells would make `list` slow; `reproduce` checks each one
/// it reads).
struct Uncached {
    /// The targets of the line: those reading the same experiments (fig 5.7-5.10)
    /// share one.
    names: Vec<String>,
    experiments: String,
    profile: &'static str,
    absent: usize,
    total: usize,
}

/// Add `name`'s `cells` at `profile` to `open` if some are not cached. The quick
/// profile's cells are never committed (each computes in seconds): not reported.
fn note_uncached(
    open: &mut Vec<Uncached>,
    cache: &Cache,
    name: &str,
    experiments: String,
    profile: &'static str,
    cells: &[Cell],
) {
    if profile == "quick" {
        return;
    }
    let keys: BTreeSet<&str> = cells.iter().map(|c| c.key.as_str()).collect();
    let absent = keys.iter().filter(|k| !cache.contains(k)).count();
    if absent == 0 {
        return;
    }
    match open
        .iter_mut()
        .find(|u| u.experiments == experiments && u.profile == profile)
    {
        Some(u) => u.names.push(name.to_string()),
        None => open.push(Uncached {
            names: vec![name.to_string()],
            experiments,
            profile,
            absent,
            total: keys.len(),
        }),
    }
}

/// Which of a target's missing cells a plan holds (`plan --learners --delays`); empty
/// lists keep every cell.
#[derive(Debug, Default)]
struct Only {
    learners: Vec<String>,
    delays: Vec<usize>,
}

impl Only {
    fn keeps(&self, c: &Cell) -> bool {
        let learner = &c.identity.learner;
        let named = self.learners.is_empty()
            || self.learners.iter().any(|p| match p.strip_suffix('*') {
                Some(prefix) => learner.starts_with(prefix),
                None => learner == p,
            });
        named && (self.delays.is_empty() || self.delays.contains(&c.identity.delay))
    }
}

fn plan(exp_dir: &Path, results: &Path, name: &str, profile: &str, out: Option<PathBuf>, only: &Only) -> Result<()> {
    let (path, n) = write_plan(exp_dir, results, name, profile, out, only)?;
    println!("{}", path.display());
    eprintln!(
        "{n} missing cells; run each with: cargo xtask run-cell --plan {} --index I   (I = 0 … {})",
        path.display(),
        n.saturating_sub(1)
    );
    Ok(())
}

/// Write the plan of `name`'s missing cells; returns its path and the number of cells.
fn write_plan(
    exp_dir: &Path,
    results: &Path,
    name: &str,
    profile: &str,
    out: Option<PathBuf>,
    only: &Only,
) -> Result<(PathBuf, usize)> {
    let all = experiment::load_all(exp_dir)?;
    let cache = Cache::new(results);
    let mut seen = BTreeSet::new();
    let mut missing = Vec::new();
    for (_, exps) in buildable(name, &all)? {
        for c in cells_of(&exps, profile)? {
            if only.keeps(&c) && seen.insert(c.key.clone()) && !matches!(cache.lookup(&c), Lookup::Hit(_)) {
                missing.push(c);
            }
        }
    }
    let path = out.unwrap_or_else(|| results.join("plans").join(format!("{name}-{profile}.json")));
    let n = missing.len();
    let plan = Plan {
        target: name.into(),
        profile: profile.into(),
        algorithm_version: esfq::ALGORITHM_VERSION,
        cells: missing,
    };
    cache::write_atomic(&path, serde_json::to_string_pretty(&plan)?.as_bytes())?;
    Ok((path, n))
}

fn gc(exp_dir: &Path, results: &Path, dry_run: bool) -> Result<()> {
    // A run going on beside gc writes cells that the replay below cannot have seen:
    // anything written after gc started is kept.
    // (Two seconds of margin: file times come from a coarser clock than `now`.)
    let started = std::time::SystemTime::now() - std::time::Duration::from_secs(2);
    let all = experiment::load_all(exp_dir)?;
    let mut live = BTreeSet::new();
    let cache = Cache::new(results);
    for e in all.values() {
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

fn run_cell(results: &Path, plan_path: &Path, index: usize) -> Result<()> {
    let text = std::fs::read_to_string(plan_path).with_context(|| format!("reading {}", plan_path.display()))?;
    let plan: Plan =
        serde_json::from_str(&text).with_context(|| format!("{}: not a plan file", plan_path.display()))?;
    if plan.algorithm_version != esfq::ALGORITHM_VERSION {
        bail!(
            "{}: planned for algorithm version {}, this build is {}; write a new plan",
            plan_path.display(),
            plan.algorithm_version,
            esfq::ALGORITHM_VERSION
        );
    }
    let cell = plan.cells.get(index).ok_or_else(|| {
        anyhow!(
            "{}: index {index} out of range (the plan has {} cells: 0 … {})",
            plan_path.display(),
            plan.cells.len(),
            plan.cells.len().saturating_sub(1)
        )
    })?;
    let cache = Cache::new(results);
    if let Lookup::Hit(_) = cache.lookup(cell) {
        eprintln!("{}: cached", cell.identity.label());
        return Ok(());
    }
    let secs = run::compute(cell, &cache, &Provenance::gather(&repo()))?;
    eprintln!(
        "{}: done in {secs:.1} s → {}",
        cell.identity.label(),
        cache.path(&cell.key).display()
    );
    Ok(())
}
