//! Declared experiments (`experiments/*.toml`) and the cells they expand to.
//!
//! A learning experiment has a `[base]` run config shared by all cells, one
//! `[[learner]]` table per learner (run-config keys that differ between learners) and
//! three profiles, `quick`, `default` and `full`, each naming the delays, the number
//! of seeds, optionally a subset of the learners, `set` (run-config keys for every
//! learner) and `override.<learner>` (keys for one learner). A cell's declared config
//! is base ← learner ← profile.set ← profile.override.<learner> ← {delay, seed},
//! merged table by table.//!
//! The modules follow a reader's questions: [`decl`] is the file as serde reads it,
//! [`learning`] validates a learning experiment's learners and profiles, [`searched`]
//! reads the settings a search found and adopted, [`space`] validates a search
//! experiment's space and profiles, and [`cells`] expands a learning experiment into
//! keyed cells. This module knows declarations only: it runs, caches and draws nothing.

mod capacity;
mod cells;
mod decl;
mod derived;
mod factors;
mod grid;
mod learning;
mod locate;
mod more_seeds;
mod probes;
mod searched;
mod space;
#[cfg(test)]
mod tests;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use toml::Table;

pub use capacity::{Capacity, Measurement};
pub use cells::{Cell, Identity, cache_key, merge};
use decl::FileDecl;
pub use decl::MatrixDecl;
pub use factors::FactorMember;
pub use grid::Grid;
pub use learning::Learning;
pub use probes::{BehaviourJob, ChoiceDecl, MemoryDecl, ProbeJob, Probes};
pub use searched::Searched;
pub use space::{ParameterDecl, ParameterKind, SearchProfile};

/// The profiles every learning experiment declares.
pub const PROFILES: [&str; 3] = ["quick", "default", "full"];

/// A validated experiment file.
#[derive(Debug, Clone)]
pub struct Experiment {
    /// The file stem, e.g. `esfq-vs-nfq`.
    pub name: String,
    /// Where it was read from.
    pub path: PathBuf,
    /// One line for listings.
    pub description: String,
    /// What it declares.
    pub body: Body,
}

/// The two kinds of experiment.
#[derive(Debug, Clone)]
pub enum Body {
    /// Learning runs over learners × delays × seeds.
    Learning(Learning),
    /// Reservoir matrices drawn directly (no learning).
    Matrices(Vec<MatrixDecl>),
    /// Reservoirs measured as memories (no learning; `esfq::capacity`).
    Capacity(Capacity),
    /// Memories probed for what the delayed plant hides (no learning; `esfq::probe`).
    Probes(Probes),
    /// A hyper-parameter search: the space, the objective's run config and the
    /// profiles (run by `crate::hpo`).
    Search {
        /// The space, in declaration order.
        parameters: Vec<ParameterDecl>,
        /// The objective's run config (`[search.base]`).
        base: Table,
        /// `[search.profile.<name>]`.
        profiles: BTreeMap<String, SearchProfile>,
    },
}

impl Experiment {
    /// Read and validate one file: every cell of every profile must build.
    pub fn load(path: &Path) -> Result<Experiment> {
        let text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or_default()
            .to_string();
        let decl: FileDecl = toml::from_str(&text).map_err(|e| anyhow!("{}: {e}", path.display()))?;
        let description = decl.description.clone();
        // A file is one kind of experiment; its tables say which, and a mixture (or a
        // table without its kind's header, such as [[reservoir]] without [capacity])
        // is named rather than half ignored.
        let kinds: Vec<&str> = [
            (
                decl.search.is_some() || !decl.parameter.is_empty(),
                "[search]/[[parameter]]",
            ),
            (
                decl.capacity.is_some() || !decl.reservoir.is_empty(),
                "[capacity]/[[reservoir]]",
            ),
            (decl.probe.is_some() || !decl.memory.is_empty(), "[probe]/[[memory]]"),
            (!decl.matrix.is_empty(), "[[matrix]]"),
            (
                decl.base.is_some() || !decl.learner.is_empty() || !decl.profile.is_empty(),
                "[base]/[[learner]]/[profile.*]",
            ),
        ]
        .into_iter()
        .filter_map(|(declared, kind)| declared.then_some(kind))
        .collect();
        if kinds.len() > 1 {
            bail!(
                "{}: a file declares one kind of experiment, this one {}",
                path.display(),
                kinds.join(" and ")
            );
        }
        let body = if let Some(search) = decl.search {
            space::search(path, derived::resolve(path, &text, search, decl.parameter)?)?
        } else if !decl.reservoir.is_empty() || decl.capacity.is_some() {
            let capacity = decl.capacity.ok_or_else(|| {
                anyhow!(
                    "{}: [[reservoir]] entries need a [capacity] table (the measurement protocol)",
                    path.display()
                )
            })?;
            Body::Capacity(Capacity::new(path, capacity, decl.reservoir, &PROFILES)?)
        } else if !decl.memory.is_empty() || decl.probe.is_some() {
            let probe = decl.probe.ok_or_else(|| {
                anyhow!(
                    "{}: [[memory]] entries need a [probe] table (the probe protocol)",
                    path.display()
                )
            })?;
            Body::Probes(Probes::new(path, probe, decl.memory, &PROFILES)?)
        } else if !decl.matrix.is_empty() {
            for m in &decl.matrix {
                m.reservoir
                    .validate_at("matrix.reservoir")
                    .map_err(|e| anyhow!("{}: matrix `{}`: {e}", path.display(), m.name))?;
            }
            Body::Matrices(decl.matrix)
        } else {
            Body::Learning(learning::learning(path, &text, decl)?)
        };
        let experiment = Experiment {
            name,
            path: path.to_path_buf(),
            description,
            body,
        };
        for p in PROFILES {
            if experiment.missing_searched(p).is_none() {
                experiment.cells(p)?;
            }
        }
        Ok(experiment)
    }

    /// Why the cells of `profile` cannot be built yet: a learner's searched settings
    /// have not been adopted (`cargo xtask adopt`).
    pub fn missing_searched(&self, profile: &str) -> Option<&str> {
        let Body::Learning(l) = &self.body else { return None };
        l.searched
            .values()
            .filter_map(|m| m.get(profile))
            .find_map(|r| r.as_ref().err().map(String::as_str))
    }

    /// The objective's base config and the profile `profile` of a search experiment.
    pub fn search_profile(&self, profile: &str) -> Result<(&Table, &SearchProfile)> {
        match &self.body {
            Body::Search { base, profiles, .. } => {
                let p = profiles
                    .get(profile)
                    .ok_or_else(|| anyhow!("{}: no [search.profile.{profile}]", self.path.display()))?;
                Ok((base, p))
            }
            _ => bail!("{}: not a search experiment", self.path.display()),
        }
    }

    /// The search space, for a search experiment.
    pub fn parameters(&self) -> &[ParameterDecl] {
        match &self.body {
            Body::Search { parameters, .. } => parameters,
            _ => &[],
        }
    }

    /// The memory-capacity measurements of `profile`, for a capacity experiment.
    pub fn measurements(&self, profile: &str) -> Result<Vec<Measurement>> {
        match &self.body {
            Body::Capacity(c) => c.measurements(&self.name, self.path.parent().unwrap_or(Path::new(".")), profile),
            _ => Ok(Vec::new()),
        }
    }

    /// The probes of `profile`, for a probe experiment.
    pub fn probe_jobs(&self, profile: &str) -> Result<Vec<ProbeJob>> {
        match &self.body {
            Body::Probes(p) => p.jobs(&self.name, self.path.parent().unwrap_or(Path::new(".")), profile),
            _ => Ok(Vec::new()),
        }
    }

    /// A probe experiment's choice rule and its memories (grid members expanded), if
    /// it declares `[probe.choice]`.
    pub fn probe_choice(&self) -> Option<(&ChoiceDecl, &[MemoryDecl])> {
        match &self.body {
            Body::Probes(p) => p.decl.choice.as_ref().map(|c| (c, p.memories.as_slice())),
            _ => None,
        }
    }

    /// The largest reservoir a probe experiment's profile probes, if it caps them.
    pub fn probe_max_size(&self, profile: &str) -> Option<usize> {
        match &self.body {
            Body::Probes(p) => p.decl.profile.get(profile).and_then(|q| q.max_size),
            _ => None,
        }
    }

    /// The delays a probe experiment's profile probes.
    pub fn probe_delays(&self, profile: &str) -> Vec<i64> {
        match &self.body {
            Body::Probes(p) => p
                .decl
                .profile
                .get(profile)
                .map(|q| q.delays.iter().map(|&d| d as i64).collect())
                .unwrap_or_default(),
            _ => Vec::new(),
        }
    }

    /// The reservoir matrices, for a matrices experiment.
    pub fn matrices(&self) -> &[MatrixDecl] {
        match &self.body {
            Body::Matrices(m) => m,
            _ => &[],
        }
    }
}

/// Every experiment in `dir`, by name.
pub fn load_all(dir: &Path) -> Result<Catalog> {
    let mut out = Catalog::default();
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .with_context(|| format!("reading {}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    for p in paths {
        match Experiment::load(&p) {
            Ok(e) => {
                out.experiments.insert(e.name.clone(), e);
            }
            // One broken declaration fails only the targets that need it.
            Err(e) => {
                let stem = p
                    .file_stem()
                    .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
                out.broken.insert(stem, format!("{e:#}"));
            }
        }
    }
    Ok(out)
}

/// Every declaration in `experiments/`: those that load, by name, and those that do
/// not, by file stem, with their error.
#[derive(Debug, Default)]
pub struct Catalog {
    pub experiments: BTreeMap<String, Experiment>,
    pub broken: BTreeMap<String, String>,
}

impl Catalog {
    /// The experiment `name`, or why it cannot be had: a broken file's own error, or
    /// that there is no such file.
    pub fn get(&self, name: &str) -> Result<&Experiment> {
        if let Some(e) = self.experiments.get(name) {
            return Ok(e);
        }
        match self.broken.get(name) {
            Some(why) => Err(anyhow::anyhow!("experiments/{name}.toml does not load: {why}")),
            None => Err(anyhow::anyhow!("experiments/{name}.toml does not exist")),
        }
    }
}
