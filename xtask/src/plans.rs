//! Plans: the missing cells of a target and profile written to a file (`cargo xtask
//! plan`), and one cell of a plan computed by index (`cargo xtask run-cell`), so that
//! a sweep can run as separate processes or as a Slurm array.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use serde::{Deserialize, Serialize};

use crate::cache::{self, Cache, Lookup, Provenance};
use crate::experiment::{self, Cell};
use crate::{buildable, cells_of, repo, run};

/// A plan: the missing cells of a target and profile.
#[derive(Serialize, Deserialize)]
pub(crate) struct Plan {
    target: String,
    profile: String,
    algorithm_version: u32,
    cells: Vec<Cell>,
}

/// Which of a target's missing cells a plan holds (`plan --learners --delays`); empty
/// lists keep every cell.
#[derive(Debug, Default)]
pub(crate) struct Only {
    pub(crate) learners: Vec<String>,
    pub(crate) delays: Vec<usize>,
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

pub(crate) fn plan(
    exp_dir: &Path,
    results: &Path,
    name: &str,
    profile: &str,
    out: Option<PathBuf>,
    only: &Only,
) -> Result<()> {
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
pub(crate) fn write_plan(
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

pub(crate) fn run_cell(results: &Path, plan_path: &Path, index: usize) -> Result<()> {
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
