//! A search experiment (thesis §4.5, Table 5.1): the declared search space, the
//! objective's run config and the search profiles, validated. How the search runs
//! lives in `crate::search` and `crate::hpo`; this module only reads the declaration.

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::{Result, anyhow, bail};
use serde::{Deserialize, Serialize};
use toml::{Table, Value};

use super::derived::{Located, Resolved};
use super::{Body, PROFILES, merge};
use esfq::config::RunConfig;

/// One profile of a search: where, how often and how hard to search.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SearchProfile {
    /// Delays searched, each separately (the thesis tuned per delay).
    pub delays: Vec<usize>,
    /// Independent searches per delay and strategy.
    #[serde(default = "one")]
    pub searches: u64,
    /// Strategies run side by side at the same budget.
    #[serde(default = "both_strategies")]
    pub strategies: Vec<crate::search::Strategy>,
    /// Run-config keys for every evaluation (e.g. shorter runs in `quick`).
    #[serde(default)]
    pub set: Table,
    /// Budget and knobs of the optimiser.
    #[serde(default)]
    pub settings: crate::search::Settings,
}

fn one() -> u64 {
    1
}

fn both_strategies() -> Vec<crate::search::Strategy> {
    vec![crate::search::Strategy::Smac, crate::search::Strategy::Random]
}

/// How a searched parameter varies (Table 5.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ParameterKind {
    /// Uniform over an interval.
    Real,
    /// Log-uniform over an interval.
    LogReal,
    /// One of a list of numbers.
    Choice,
    /// One of a list of names.
    Categorical,
    /// Not searched; the values are descriptive.
    Fixed,
}

/// One parameter of the search space.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterDecl {
    /// Name as in the thesis' table.
    pub name: String,
    /// Run-config key it sets, e.g. `memory.spectral_radius`.
    pub key: String,
    /// How it varies.
    pub kind: ParameterKind,
    /// Interval of a real parameter.
    pub range: Option<[f64; 2]>,
    /// Values of a choice, categorical or fixed parameter.
    pub choices: Option<Vec<Value>>,
    /// The interval excludes its low end.
    #[serde(default)]
    pub open_low: bool,
    /// The interval excludes its high end.
    #[serde(default)]
    pub open_high: bool,
    /// Whether the search varies it (default: all but `fixed`).
    pub optimized: Option<bool>,
    /// Readout kind it applies to (e.g. `ridge`), if not every one.
    pub when: Option<String>,
    /// The value a parameter that is not optimised is held at.
    pub value: Option<Value>,
    /// Settings of parameters declared before it under which it applies, e.g.
    /// `{ "memory.action_feedback" = true }`; elsewhere a point leaves it out.
    pub requires: Option<Table>,
    /// What it does.
    pub description: String,
}

impl ParameterDecl {
    /// Whether the search varies it.
    pub fn is_optimized(&self) -> bool {
        self.optimized.unwrap_or(self.kind != ParameterKind::Fixed)
    }

    /// Its values as the table prints them.
    pub fn values_text(&self) -> String {
        let num = |v: f64| {
            if v != 0.0 && (v.abs() < 1e-2 || v.abs() >= 1e3) {
                format!("{v:e}")
            } else {
                format!("{v}")
            }
        };
        match (self.kind, self.range, &self.choices) {
            (ParameterKind::Real | ParameterKind::LogReal, Some([lo, hi]), _) => format!(
                "{}{}, {}{}{}",
                if self.open_low { "(" } else { "[" },
                num(lo),
                num(hi),
                if self.open_high { ")" } else { "]" },
                if self.kind == ParameterKind::LogReal {
                    ", log scale"
                } else {
                    ""
                }
            ),
            (_, _, Some(c)) => {
                let items: Vec<String> = c
                    .iter()
                    .map(|v| v.as_str().map_or_else(|| v.to_string(), str::to_string))
                    .collect();
                format!("{{{}}}", items.join(", "))
            }
            _ => String::new(),
        }
    }

    /// A value inside the space, to check that `key` is a valid run-config key.
    fn representative(&self) -> Option<Value> {
        match (self.kind, self.range, &self.choices) {
            (ParameterKind::Real, Some([lo, hi]), _) => Some(Value::Float((lo + hi) / 2.0)),
            (ParameterKind::LogReal, Some([lo, hi]), _) => Some(Value::Float((lo * hi).sqrt())),
            (ParameterKind::Choice | ParameterKind::Categorical, _, Some(c)) => c.first().cloned(),
            _ => None,
        }
    }
}

/// Validate a search experiment (its inheritance resolved): every parameter's shape
/// and key, the objective's base config and every profile. Errors name the file and
/// line each entry was declared at.
pub(super) fn search(path: &Path, resolved: Resolved) -> Result<Body> {
    let file = path.display();
    let Resolved {
        base,
        base_at,
        parameters,
        profiles: declared,
    } = resolved;
    if parameters.is_empty() {
        bail!("{file}: a [search] declares at least one [[parameter]]");
    }
    let mut out: Vec<ParameterDecl> = Vec::new();
    for Located { value: p, at } in parameters {
        let shape_ok = match p.kind {
            ParameterKind::Real => p.range.is_some_and(|[lo, hi]| lo < hi),
            ParameterKind::LogReal => p.range.is_some_and(|[lo, hi]| 0.0 < lo && lo < hi),
            _ => p.choices.as_ref().is_some_and(|c| !c.is_empty()),
        };
        if !shape_ok {
            bail!(
                "{at}: parameter `{}`: kind `{:?}` needs {}",
                p.name,
                p.kind,
                match p.kind {
                    ParameterKind::Real => "range = [low, high] with low < high",
                    ParameterKind::LogReal => "range = [low, high] with 0 < low < high",
                    _ => "a non-empty `choices` list",
                }
            );
        }
        for (k, v) in p.requires.iter().flatten() {
            let Some(q) = out
                .iter()
                .find(|q| &q.key == k && q.is_optimized() && q.when.is_none() && q.requires.is_none())
            else {
                bail!(
                    "{at}: parameter `{}`: `requires` names `{k}`, which no parameter declared before it sets \
                     (allowed: a searched parameter without `when` or `requires` of its own)",
                    p.name
                );
            };
            if !q.choices.as_ref().is_some_and(|c| c.contains(v)) {
                bail!(
                    "{at}: parameter `{}`: `requires` {k} = {v}, which is not among `{}`'s choices",
                    p.name,
                    q.name
                );
            }
        }
        if let Some(v) = p.representative() {
            let mut table = base.clone();
            if let Some(kind) = &p.when {
                let mut readout = Table::new();
                readout.insert("kind".into(), Value::String(kind.clone()));
                table.insert("readout".into(), Value::Table(readout));
            }
            let mut set = p.requires.clone().unwrap_or_default();
            set.insert(p.key.clone(), v);
            merge(&mut table, &set);
            RunConfig::from_toml(&toml::to_string(&table)?)
                .map_err(|e| anyhow!("{at}: parameter `{}` (key `{}`): {e}", p.name, p.key))?;
        }
        out.push(p);
    }
    RunConfig::from_toml(&toml::to_string(&base)?).map_err(|e| anyhow!("{base_at}: {e}"))?;
    let mut profiles = BTreeMap::new();
    for (name, Located { value, at }) in declared {
        if !PROFILES.contains(&name.as_str()) {
            bail!(
                "{at}: [search.profile.{name}]: unknown profile (allowed: {})",
                PROFILES.join(", ")
            );
        }
        let at = format!("{at}: [search.profile.{name}]");
        let p = SearchProfile::deserialize(Value::Table(value)).map_err(|e| anyhow!("{at}: {e}"))?;
        if p.delays.is_empty() || p.strategies.is_empty() || p.searches == 0 {
            bail!("{at}: `delays` and `strategies` need at least one entry, `searches` ≥ 1");
        }
        p.settings.validate(&at)?;
        let mut table = base.clone();
        merge(&mut table, &p.set);
        RunConfig::from_toml(&toml::to_string(&table)?).map_err(|e| anyhow!("{at}: `set`: {e}"))?;
        profiles.insert(name, p);
    }
    Ok(Body::Search {
        parameters: out,
        base,
        profiles,
    })
}
