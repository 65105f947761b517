//! Settings a search found, as adopted into `experiments/searched/<search>-<profile>.toml`
//! (`cargo xtask adopt`), and which learners of a learning experiment take them
//! (`searched = "<search>"`). It reads adopted files; it never runs a search.

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::{Context, Result, anyhow, bail};
use toml::{Table, Value};

use super::learning::Profile;

/// Settings a search found, per searched delay, as adopted into
/// `experiments/searched/<search>-<profile>.toml` (`cargo xtask adopt`).
#[derive(Debug, Clone)]
pub struct Searched {
    /// delay → run-config settings (dotted keys).
    pub by_delay: BTreeMap<usize, Table>,
}

impl Searched {
    /// Read an adopted best-per-delay file.
    pub fn read(path: &Path) -> Result<Searched> {
        let text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        let t: Table = toml::from_str(&text).map_err(|e| anyhow!("{}: {e}", path.display()))?;
        let mut by_delay = BTreeMap::new();
        for entry in t.get("delay").and_then(Value::as_array).into_iter().flatten() {
            let d = entry
                .get("delay")
                .and_then(Value::as_integer)
                .ok_or_else(|| anyhow!("{}: a [[delay]] without an integer `delay`", path.display()))?;
            let settings = entry
                .get("settings")
                .and_then(Value::as_table)
                .cloned()
                .ok_or_else(|| anyhow!("{}: delay {d} has no [delay.settings]", path.display()))?;
            by_delay.insert(d as usize, settings);
        }
        if by_delay.is_empty() {
            bail!("{}: no [[delay]] entries", path.display());
        }
        Ok(Searched { by_delay })
    }

    /// The adopted search `search` of `profile` in `exp_dir/searched/`, for the entry
    /// `who` of a non-learning experiment, or an error saying how to make it.
    pub fn adopted(exp_dir: &Path, search: &str, profile: &str, who: &str) -> Result<Searched> {
        let file = exp_dir.join("searched").join(format!("{search}-{profile}.toml"));
        if !file.exists() {
            bail!(
                "{who} reads {}, which does not exist: run `cargo xtask adopt {search} --profile {profile}`",
                file.display()
            );
        }
        Searched::read(&file)
    }

    /// `settings`' reservoir keys (`memory.*`, without the prefix) merged over `into`,
    /// a reservoir parameter table.
    pub fn merge_memory(into: &mut Table, settings: &Table) {
        for (k, v) in settings {
            if let Some(k) = k.strip_prefix("memory.") {
                into.insert(k.to_string(), v.clone());
            }
        }
    }

    /// The settings searched at the delay nearest to `delay` (ties: the smaller).
    pub fn nearest(&self, delay: usize) -> (usize, &Table) {
        self.by_delay
            .iter()
            .min_by_key(|(d, _)| (d.abs_diff(delay), **d))
            .map(|(d, t)| (*d, t))
            .expect("non-empty")
    }
}

/// learner → profile → its searched settings, or why they are missing (reported when
/// that profile's cells are asked for, so that the search itself can still run).
pub(super) type ByLearner = BTreeMap<String, BTreeMap<String, std::result::Result<Searched, String>>>;

/// Resolve the learners whose reservoir comes from a search, taking `searched` out of
/// their tables (it is not a run-config key).
pub(super) fn resolve(
    path: &Path,
    learners: &mut [(String, Table, usize)],
    profiles: &BTreeMap<String, Profile>,
) -> Result<ByLearner> {
    let file = path.display();
    // Learners whose reservoir comes from a search: `searched = "<search>"` reads
    // experiments/searched/<search>-<profile>.toml for every profile naming them.
    let mut searched = BTreeMap::new();
    for (name, table, line) in learners.iter_mut() {
        let Some(v) = table.remove("searched") else { continue };
        let Value::String(search) = v else {
            bail!("{file}:{line}: learner `{name}`: `searched` names a search target, e.g. \"hpo\"");
        };
        let dir = path.parent().unwrap_or(Path::new(".")).join("searched");
        let mut per_profile = BTreeMap::new();
        for (pname, p) in profiles {
            if !p.learners.contains(name) {
                continue;
            }
            let from = p.searched_from.as_deref().unwrap_or(pname);
            let f = dir.join(format!("{search}-{from}.toml"));
            let found = if f.exists() {
                Ok(Searched::read(&f)?)
            } else {
                Err(format!(
                    "{file}:{line}: learner `{name}` takes its reservoir from {}, which does not exist; \
                     make it with `cargo xtask reproduce {search} --profile {from}` and \
                     `cargo xtask adopt {search} --profile {from}`, or leave `{name}` out of profile `{pname}`",
                    f.display()
                ))
            };
            per_profile.insert(pname.clone(), found);
        }
        searched.insert(name.clone(), per_profile);
    }
    Ok(searched)
}
