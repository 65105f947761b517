//! A memory-capacity experiment (`[capacity]` and `[[reservoir]]`, issue 19): which
//! reservoirs to measure, under which protocol, per profile. No learning: the
//! measurements are made by `esfq::capacity` when the tables are written, and are
//! cheap enough not to be cached.

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::{Result, anyhow, bail};
use serde::Deserialize;
use toml::{Table, Value};

use esfq::capacity::CapacityConfig;
use esfq::esn::ReservoirParams;

use super::cells::Identity;
use super::searched::Searched;

/// `[capacity]`: the measurement protocol and its profiles.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CapacityDecl {
    /// Steps run before any is used (default: the library's).
    pub washout: Option<usize>,
    /// Steps the decoders are fitted on.
    pub train: Option<usize>,
    /// Later steps they are scored on.
    pub test: Option<usize>,
    /// The largest delay k.
    pub max_delay: Option<usize>,
    /// Ridge penalty of the decoders.
    pub ridge: Option<f64>,
    /// `[capacity.profile.<name>]`, one per profile.
    #[serde(default)]
    pub profile: BTreeMap<String, CapacityProfile>,
}

/// `[capacity.profile.<name>]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CapacityProfile {
    /// Reservoirs drawn per entry (each from its own hashed seed).
    pub draws: u64,
    /// Leave out reservoirs larger than this (the quick profile's bound on time).
    pub max_size: Option<usize>,
    /// Override the protocol's training and test lengths.
    pub train: Option<usize>,
    pub test: Option<usize>,
}

/// `[[reservoir]]`: one reservoir, or one family of them.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReservoirDecl {
    /// Its name in the tables.
    pub name: String,
    /// Input dimensions (the cart-pole's scaled state has 4). Default 1.
    #[serde(default = "one")]
    pub inputs: usize,
    /// Reservoir parameters over the library's defaults.
    #[serde(default)]
    pub reservoir: Table,
    /// One parameter over a list of values: `vary = { spectral_radius = [0.1, 0.5] }`.
    #[serde(default)]
    pub vary: Table,
    /// A search whose adopted incumbents (one per delay) are measured, e.g. `"hpo"`
    /// (`experiments/searched/<search>-<profile>.toml`).
    pub searched: Option<String>,
}

fn one() -> usize {
    1
}

/// One reservoir to measure.
#[derive(Debug, Clone)]
pub struct Measurement {
    /// The `[[reservoir]]` entry's name.
    pub reservoir: String,
    /// The varied parameter (`-` for none; `delay` for a searched incumbent).
    pub parameter: String,
    /// Its value (NaN for none).
    pub value: f64,
    pub params: ReservoirParams,
    pub inputs: usize,
    /// Seed of the reservoir's weights and of the input sequence (separate streams).
    pub seed: u64,
    pub protocol: CapacityConfig,
}

/// A validated memory-capacity experiment.
#[derive(Debug, Clone)]
pub struct Capacity {
    pub decl: CapacityDecl,
    pub reservoirs: Vec<ReservoirDecl>,
}

impl Capacity {
    /// Validate: every profile of `profiles` declared, every entry's parameters valid.
    pub fn new(path: &Path, decl: CapacityDecl, reservoirs: Vec<ReservoirDecl>, profiles: &[&str]) -> Result<Capacity> {
        let at = path.display();
        for p in profiles {
            if !decl.profile.contains_key(*p) {
                bail!(
                    "{at}: [capacity.profile.{p}] is missing (every profile needs one: {})",
                    profiles.join(", ")
                );
            }
        }
        if reservoirs.is_empty() {
            bail!("{at}: a [capacity] experiment needs at least one [[reservoir]]");
        }
        for r in &reservoirs {
            if r.vary.len() > 1 {
                bail!(
                    "{at}: reservoir `{}`: `vary` takes one parameter, got {}",
                    r.name,
                    r.vary.len()
                );
            }
            if r.searched.is_some() && !r.vary.is_empty() {
                bail!("{at}: reservoir `{}`: `searched` and `vary` exclude each other", r.name);
            }
            if r.inputs == 0 {
                bail!("{at}: reservoir `{}`: inputs = 0 (at least 1)", r.name);
            }
            for (k, v) in &r.vary {
                let values = v
                    .as_array()
                    .filter(|a| !a.is_empty())
                    .ok_or_else(|| anyhow!("{at}: reservoir `{}`: vary.{k} must be a non-empty list", r.name))?;
                for x in values {
                    params(&r.reservoir, Some((k, x)))
                        .map_err(|e| anyhow!("{at}: reservoir `{}`: vary.{k}: {e}", r.name))?;
                }
            }
            params(&r.reservoir, None).map_err(|e| anyhow!("{at}: reservoir `{}`: {e}", r.name))?;
        }
        Ok(Capacity { decl, reservoirs })
    }

    /// The measurements of `profile`, in declaration order; `experiment` names the
    /// seeds, `dir` is where `searched/` lies.
    pub fn measurements(&self, experiment: &str, dir: &Path, profile: &str) -> Result<Vec<Measurement>> {
        let p = self
            .decl
            .profile
            .get(profile)
            .ok_or_else(|| anyhow!("{experiment}: no [capacity.profile.{profile}]"))?;
        let defaults = CapacityConfig::default();
        let protocol = |seed| CapacityConfig {
            washout: self.decl.washout.unwrap_or(defaults.washout),
            train: p.train.or(self.decl.train).unwrap_or(defaults.train),
            test: p.test.or(self.decl.test).unwrap_or(defaults.test),
            max_delay: self.decl.max_delay.unwrap_or(defaults.max_delay),
            ridge: self.decl.ridge.unwrap_or(defaults.ridge),
            seed,
        };
        let mut out = Vec::new();
        for r in &self.reservoirs {
            // (parameter, value, params) of each member of this entry.
            let mut members: Vec<(String, f64, ReservoirParams)> = Vec::new();
            if let Some(search) = &r.searched {
                let who = format!("{experiment}: reservoir `{}`", r.name);
                for (d, settings) in Searched::adopted(dir, search, profile, &who)?.by_delay {
                    let mut t = r.reservoir.clone();
                    Searched::merge_memory(&mut t, &settings);
                    members.push(("delay".into(), d as f64, params(&t, None)?));
                }
            } else if let Some((k, values)) = r.vary.iter().next() {
                for v in values.as_array().into_iter().flatten() {
                    let value = v.as_float().or(v.as_integer().map(|i| i as f64)).unwrap_or(f64::NAN);
                    members.push((k.clone(), value, params(&r.reservoir, Some((k, v)))?));
                }
            } else {
                members.push(("-".into(), f64::NAN, params(&r.reservoir, None)?));
            }
            for (parameter, value, params) in members {
                if p.max_size.is_some_and(|m| params.size > m) {
                    continue;
                }
                for draw in 0..p.draws {
                    let seed = Identity {
                        experiment: experiment.to_string(),
                        learner: format!("{}/{parameter}={value}", r.name),
                        delay: 0,
                        seed: draw,
                    }
                    .run_seed();
                    out.push(Measurement {
                        reservoir: r.name.clone(),
                        parameter: parameter.clone(),
                        value,
                        params: params.clone(),
                        inputs: r.inputs,
                        seed,
                        protocol: protocol(seed),
                    });
                }
            }
        }
        Ok(out)
    }
}

/// The library's reservoir parameters with `over` (and one varied key) merged in.
fn params(over: &Table, varied: Option<(&String, &Value)>) -> Result<ReservoirParams> {
    let mut t = over.clone();
    if let Some((k, v)) = varied {
        t.insert(k.clone(), v.clone());
    }
    let p: ReservoirParams = Value::Table(t).try_into().map_err(|e| anyhow!("{e}"))?;
    p.validate_at("reservoir").map_err(|e| anyhow!("{e}"))?;
    Ok(p)
}
