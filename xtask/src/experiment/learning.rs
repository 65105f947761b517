//! A learning experiment (`[base]`, `[[learner]]`, `[profile.*]`) validated: the
//! learners in declaration order, who runs on whose seeds, and each profile's delays,
//! seeds, learners and overrides. It resolves the declaration; the expansion into
//! cells lives in `cells`, the searched settings in `searched`.

use std::collections::BTreeMap;
use std::fmt::Display;
use std::path::Path;

use anyhow::{Result, anyhow, bail};
use toml::{Spanned, Table, Value};

use super::PROFILES;
use super::decl::{FileDecl, ProfileDecl, line_of};
use super::factors::{self, FactorMember};
use super::grid::{self, Grid};
use super::more_seeds::{MoreSeeds, more_seeds};
use super::searched;

/// A learning experiment.
#[derive(Debug, Clone)]
pub struct Learning {
    pub(super) base: Table,
    /// (name, declared keys, line) in declaration order.
    pub(super) learners: Vec<(String, Table, usize)>,
    pub(super) profiles: BTreeMap<String, Profile>,
    /// learner → the learner whose run seeds it takes (`seeds_of`), for paired
    /// comparisons: both then draw the same reservoirs, initial weights and starts.
    pub(super) seeds_of: BTreeMap<String, String>,
    /// learner → profile → searched settings per delay (learners with `searched`),
    /// or why they are missing (reported when that profile's cells are asked for, so
    /// that the search itself can still run).
    pub(super) searched: searched::ByLearner,
    /// Learners declared over a grid of one parameter, each expanded into its members
    /// (which `learners` holds in its place).
    pub(super) grids: Vec<Grid>,
    /// The one-at-a-time factor members (`[factor.*]`), in expansion order.
    pub(super) factors: Vec<FactorMember>,
    /// The experiment whose name the run seeds hash instead of this one's
    /// (`seeds_from`); none: its own.
    pub(super) seeds_from: Option<String>,
}

/// One validated profile of a learning experiment.
#[derive(Debug, Clone)]
pub(super) struct Profile {
    pub(super) delays: Vec<usize>,
    pub(super) seeds: u64,
    pub(super) learners: Vec<String>,
    pub(super) searched_from: Option<String>,
    pub(super) set: Table,
    pub(super) overrides: BTreeMap<String, Table>,
    pub(super) more_seeds: Vec<MoreSeeds>,
    pub(super) line: usize,
}

impl Profile {
    /// How many seeds `learner` runs at `delay`: the profile's, or more where a
    /// `more_seeds` entry names both.
    pub(super) fn seeds_of(&self, learner: &str, delay: usize) -> u64 {
        self.more_seeds
            .iter()
            .filter(|m| m.learners.iter().any(|n| n == learner) && m.delays.contains(&delay))
            .map(|m| m.seeds)
            .fold(self.seeds, u64::max)
    }
}

/// (name, declared keys, line) of each learner, in declaration order.
type Learners = Vec<(String, Table, usize)>;

/// Validate a learning experiment's declaration.
pub(super) fn learning(path: &Path, text: &str, decl: FileDecl) -> Result<Learning> {
    let file = path.display();
    let seeds_from = decl.seeds_from.clone();
    if let Some(other) = &seeds_from
        && (other.is_empty() || !other.chars().all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '.'))
    {
        bail!("{file}: `seeds_from` = {other:?} must name an experiment (a file stem in experiments/)");
    }
    let base = decl
        .base
        .map(Spanned::into_inner)
        .ok_or_else(|| anyhow!("{file}: missing [base] (the shared run config)"))?;
    let (learners, grids) = grid::expand(&file, learners(&file, text, decl.learner)?)?;
    let (mut learners, factors) = factors::expand(&file, learners, &decl.factor, !grids.is_empty())?;
    let names: Vec<&str> = learners.iter().map(|(n, _, _)| n.as_str()).collect();
    let seeds_of = seeds_of(&file, &learners, &names)?;
    let profiles = profiles(&file, text, decl.profile, &names, &grids)?;
    // Read above; not a run-config key.
    for (_, table, _) in &mut learners {
        table.remove("seeds_of");
    }
    let searched = searched::resolve(path, &mut learners, &profiles)?;
    Ok(Learning {
        base,
        learners,
        seeds_of,
        profiles,
        searched,
        grids,
        factors,
        seeds_from,
    })
}

/// The `[[learner]]` tables, each with its name taken out; names are unique.
fn learners(file: &impl Display, text: &str, declared: Vec<Spanned<Table>>) -> Result<Learners> {
    if declared.is_empty() {
        bail!("{file}: no [[learner]] declared");
    }
    let mut learners: Learners = Vec::new();
    for l in declared {
        let line = line_of(text, l.span().start);
        let mut table = l.into_inner();
        let name = match table.remove("name") {
            Some(Value::String(s)) => s,
            Some(other) => bail!("{file}:{line}: learner `name` must be a string, got {other}"),
            None => bail!("{file}:{line}: [[learner]] without a `name`"),
        };
        if learners.iter().any(|(n, _, _)| *n == name) {
            bail!("{file}:{line}: learner `{name}` is declared twice");
        }
        learners.push((name, table, line));
    }
    Ok(learners)
}

/// learner → the learner whose run seeds it takes (`seeds_of`); chains are refused.
fn seeds_of(file: &impl Display, learners: &Learners, names: &[&str]) -> Result<BTreeMap<String, String>> {
    let mut seeds_of: BTreeMap<String, String> = BTreeMap::new();
    for (name, table, line) in learners {
        let Some(v) = table.get("seeds_of") else { continue };
        match v {
            Value::String(other) if other != name && names.contains(&other.as_str()) => {
                seeds_of.insert(name.clone(), other.clone());
            }
            other => bail!(
                "{file}:{line}: learner `{name}`: `seeds_of` = {other} must name another declared learner (allowed: {})",
                names
                    .iter()
                    .filter(|n| **n != name.as_str())
                    .copied()
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        }
    }
    // A chain (a → b → c) would pair a with b's own seeds, not the ones b runs on.
    for (name, owner) in &seeds_of {
        if let Some(next) = seeds_of.get(owner) {
            let line = learners.iter().find(|(n, _, _)| n == name).map_or(0, |l| l.2);
            bail!(
                "{file}:{line}: learner `{name}`: `seeds_of` = \"{owner}\" names a learner that itself runs on \"{next}\"'s seeds; name \"{next}\" directly"
            );
        }
    }
    Ok(seeds_of)
}

/// Every `[profile.*]`, validated; all of [`PROFILES`] must be declared.
fn profiles(
    file: &impl Display,
    text: &str,
    declared: BTreeMap<String, Spanned<ProfileDecl>>,
    names: &[&str],
    grids: &[Grid],
) -> Result<BTreeMap<String, Profile>> {
    // A grid's learner stands for all its members, in `learners` and `override`.
    let members = |l: &str| -> Option<Vec<String>> {
        grids
            .iter()
            .find(|g| g.learner == l)
            .map(|g| g.members.iter().map(|m| m.0.clone()).collect())
    };
    let mut profiles = BTreeMap::new();
    for (pname, p) in declared {
        let line = line_of(text, p.span().start);
        if !PROFILES.contains(&pname.as_str()) {
            bail!(
                "{file}:{line}: unknown profile `{pname}` (allowed: {})",
                PROFILES.join(", ")
            );
        }
        let p = p.into_inner();
        if p.delays.is_empty() || p.seeds == 0 {
            bail!("{file}:{line}: profile `{pname}`: `delays` and `seeds` must be non-empty (seeds is a count ≥ 1)");
        }
        if let Some(bad) = p.delays.iter().find(|d| **d < 0) {
            bail!(
                "{file}:{line}: profile `{pname}`: delays = {:?}: {bad} is no delay (allowed: whole numbers of cycles ≥ 0)",
                p.delays
            );
        }
        let chosen: Vec<String> = match p.learners {
            Some(listed) => listed
                .into_iter()
                .flat_map(|l| members(&l).unwrap_or_else(|| vec![l]))
                .collect(),
            None => names.iter().map(|s| s.to_string()).collect(),
        };
        let mut overrides = BTreeMap::new();
        for (l, o) in p.overrides {
            for m in members(&l).unwrap_or_else(|| vec![l]) {
                overrides.insert(m, o.clone());
            }
        }
        if let Some(from) = &p.searched_from
            && !PROFILES.contains(&from.as_str())
        {
            bail!(
                "{file}:{line}: profile `{pname}`: searched_from = \"{from}\" is not a profile (allowed: {})",
                PROFILES.join(", ")
            );
        }
        for l in chosen.iter().chain(overrides.keys()) {
            if !names.contains(&l.as_str()) {
                bail!(
                    "{file}:{line}: profile `{pname}` names unknown learner `{l}` (declared: {})",
                    names.join(", ")
                );
            }
        }
        let more_seeds = more_seeds(file, text, &pname, p.more_seeds, &chosen, &p.delays, p.seeds)?;
        profiles.insert(
            pname,
            Profile {
                delays: p.delays.iter().map(|&d| d as usize).collect(),
                seeds: p.seeds,
                learners: chosen,
                searched_from: p.searched_from,
                set: p.set,
                overrides,
                more_seeds,
                line,
            },
        );
    }
    for p in PROFILES {
        if !profiles.contains_key(p) {
            bail!(
                "{file}: missing [profile.{p}] (every experiment declares {})",
                PROFILES.join(", ")
            );
        }
    }
    Ok(profiles)
}
