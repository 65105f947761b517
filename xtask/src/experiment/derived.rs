//! A search declared from another (`[search] from = "<search>"`, issue 39): the same
//! space, objective and profiles, read from that file rather than copied, with
//! - `factors`: one-at-a-time factors merged into the objective's run config, as
//!   `factors_from`'s `[factor.<name>]` tables declare them (a reading of the thesis,
//!   e.g. the working reading's);
//! - `[search.base]`: more run-config keys over those (e.g. a `screen`);
//! - `[search.profile.<name>]`: keys over the parent's profile of that name (e.g.
//!   other delays, the parent's budget kept);
//! - `[[parameter]]`: a parameter with a parent's key replaces it in place; others
//!   are appended (a wider space).
//!
//! Every inherited entry keeps the file and line it was declared at, so that an error
//! points at the line to edit, in whichever file holds it.

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::{Context, Result, anyhow, bail};
use toml::{Spanned, Table, Value};

use super::decl::{FileDecl, SearchDecl, line_of};
use super::merge;
use super::space::ParameterDecl;

/// A declared entry and where: `path:line`.
#[derive(Debug, Clone)]
pub(super) struct Located<T> {
    pub(super) value: T,
    pub(super) at: String,
}

/// A search declaration with everything it inherits resolved.
pub(super) struct Resolved {
    /// The objective's run config: the parent's, the factors, then this file's keys.
    pub(super) base: Table,
    /// Where the base's last layer was declared (for its errors).
    pub(super) base_at: String,
    pub(super) parameters: Vec<Located<ParameterDecl>>,
    pub(super) profiles: BTreeMap<String, Located<Table>>,
}

/// Longest chain of `from` (a cycle ends here with an error).
const MAX_DEPTH: usize = 8;

/// Resolve `search` (declared in `path`, whose text is `text`) and its parameters.
pub(super) fn resolve(
    path: &Path,
    text: &str,
    search: SearchDecl,
    parameters: Vec<Spanned<ParameterDecl>>,
) -> Result<Resolved> {
    resolve_at(path, text, search, parameters, 0)
}

fn resolve_at(
    path: &Path,
    text: &str,
    search: SearchDecl,
    parameters: Vec<Spanned<ParameterDecl>>,
    depth: usize,
) -> Result<Resolved> {
    let file = path.display().to_string();
    let dir = path.parent().unwrap_or(Path::new("."));
    let own_params: Vec<Located<ParameterDecl>> = parameters
        .into_iter()
        .map(|p| {
            let at = format!("{file}:{}", line_of(text, p.span().start));
            Located {
                value: p.into_inner(),
                at,
            }
        })
        .collect();
    let own_profiles: BTreeMap<String, Located<Table>> = search
        .profile
        .into_iter()
        .map(|(name, p)| {
            let at = format!("{file}:{}", line_of(text, p.span().start));
            (
                name,
                Located {
                    value: p.into_inner(),
                    at,
                },
            )
        })
        .collect();
    let mut resolved = match &search.from {
        None => Resolved {
            base: Table::new(),
            base_at: format!("{file}: [search.base]"),
            parameters: Vec::new(),
            profiles: BTreeMap::new(),
        },
        Some(parent) => {
            if depth >= MAX_DEPTH {
                bail!("{file}: [search] from = \"{parent}\": a chain of more than {MAX_DEPTH} `from` (a cycle?)");
            }
            let parent_path = dir.join(format!("{parent}.toml"));
            let parent_text = std::fs::read_to_string(&parent_path).with_context(|| {
                format!(
                    "{file}: [search] from = \"{parent}\": reading {}",
                    parent_path.display()
                )
            })?;
            let decl: FileDecl = toml::from_str(&parent_text).map_err(|e| anyhow!("{}: {e}", parent_path.display()))?;
            let Some(parent_search) = decl.search else {
                bail!(
                    "{file}: [search] from = \"{parent}\": {} is not a search experiment (it has no [search])",
                    parent_path.display()
                );
            };
            resolve_at(&parent_path, &parent_text, parent_search, decl.parameter, depth + 1)?
        }
    };
    if !search.factors.is_empty() {
        let factors = factor_tables(dir, &file, search.factors_from.as_deref(), &search.factors)?;
        for f in &factors {
            merge(&mut resolved.base, f);
        }
    } else if search.factors_from.is_some() {
        bail!("{file}: [search] `factors_from` without `factors`: name the factors to merge");
    }
    if !search.base.is_empty() {
        merge(&mut resolved.base, &search.base);
        resolved.base_at = format!("{file}: [search.base]");
    }
    for p in own_params {
        match resolved.parameters.iter_mut().find(|q| q.value.key == p.value.key) {
            Some(q) => *q = p,
            None => resolved.parameters.push(p),
        }
    }
    for (name, p) in own_profiles {
        match resolved.profiles.get_mut(&name) {
            Some(q) => {
                merge(&mut q.value, &p.value);
                q.at = p.at;
            }
            None => {
                resolved.profiles.insert(name, p);
            }
        }
    }
    Ok(resolved)
}

/// The run-config keys of each named factor, as `factors_from`'s `[factor.<name>]`
/// tables declare them, in the order named.
fn factor_tables(dir: &Path, file: &str, from: Option<&str>, names: &[String]) -> Result<Vec<Table>> {
    let Some(from) = from else {
        bail!(
            "{file}: [search] `factors` needs `factors_from = \"<experiment>\"`, the file whose [factor.*] tables declare them"
        );
    };
    let path = dir.join(format!("{from}.toml"));
    let text = std::fs::read_to_string(&path)
        .with_context(|| format!("{file}: [search] factors_from = \"{from}\": reading {}", path.display()))?;
    let t: Table = toml::from_str(&text).map_err(|e| anyhow!("{}: {e}", path.display()))?;
    let declared = t.get("factor").and_then(Value::as_table).cloned().unwrap_or_default();
    names
        .iter()
        .map(|n| match declared.get(n) {
            Some(Value::Table(keys)) => Ok(keys.clone()),
            _ => Err(anyhow!(
                "{file}: [search] factors: `{n}` is not a [factor.*] of {} (allowed: {})",
                path.display(),
                declared.keys().cloned().collect::<Vec<_>>().join(", ")
            )),
        })
        .collect()
}
