//! A task-probe experiment (`[probe]` and `[[memory]]`, issue 19): which memories to
//! probe, behind which delays, under which protocol, per profile. No learning: the
//! probes are run by `esfq::probe` when the tables are written and are not cached.

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::{Result, anyhow, bail};
use serde::Deserialize;
use toml::{Table, Value};

use esfq::memory::MemoryConfig;
use esfq::probe::ProbeConfig;

use super::Experiment;
use super::cells::{Cell, Identity};
use super::searched::Searched;

/// `[probe]`: the protocol and its profiles.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProbeDecl {
    /// Behaviour episodes per probe.
    pub episodes: Option<usize>,
    /// Longest episode [cycles].
    pub cycles: Option<usize>,
    /// Past states decoded, s_{t−1} … s_{t−K}.
    pub max_past: Option<usize>,
    /// Contiguous cross-validation folds.
    pub folds: Option<usize>,
    /// Ridge penalty of the decoders.
    pub ridge: Option<f64>,
    /// The plant (a `[plant]` run-config table; default the cart-pole).
    #[serde(default)]
    pub plant: Table,
    /// `[probe.profile.<name>]`, one per profile.
    #[serde(default)]
    pub profile: BTreeMap<String, ProbeProfile>,
    /// `[probe.learned]`: every memory is also probed on the trajectories of a
    /// learned policy.
    pub learned: Option<LearnedDecl>,
    /// `[probe.choice]`: a rule that picks one member of a grid memory from the
    /// probes (`crate::probe_choice`), before any learning run on it.
    pub choice: Option<ChoiceDecl>,
}

/// `[probe.choice]`: among the members of the grid memory `memory`, those whose
/// decoders recover every entry of `target` with R² ≥ `min_r2` at every probed delay
/// (the mean over seeds, entry by entry) qualify; the one with the smallest `by`
/// value is chosen, ties going to the highest least R², then to declaration order.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChoiceDecl {
    /// The `[[memory]]` with a `grid` to choose from.
    pub memory: String,
    /// `in_flight` (every force in flight) or `state` (every state variable).
    pub target: String,
    /// The least R² every entry must reach at every delay.
    pub min_r2: f64,
    /// The grid key the smallest value of which is preferred, e.g. `size`.
    pub by: String,
}

/// `[probe.learned]`: a second behaviour, the best episode's greedy policy of a
/// learning experiment's run at the same delay and seed index (its held-out record
/// stores the readout's weights), from that experiment's profile of the probe's name.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LearnedDecl {
    /// The learning experiment (file stem), e.g. `esfq-vs-nfq`.
    pub experiment: String,
    /// Its learner whose policy acts.
    pub learner: String,
    /// The probability of a uniformly random force instead of the policy's.
    #[serde(default)]
    pub epsilon: f64,
}

/// `[probe.profile.<name>]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProbeProfile {
    pub delays: Vec<usize>,
    /// Behaviour seeds (and reservoir draws) per memory and delay.
    pub seeds: u64,
    /// Override the protocol's episode count.
    pub episodes: Option<usize>,
    /// Probe only reservoirs of at most this many units (a quick profile's grid).
    pub max_size: Option<usize>,
}

/// `[[memory]]`: one memory to probe.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MemoryDecl {
    pub name: String,
    /// A `[memory]` run-config table (`kind = "reservoir"` …); with `searched`, the
    /// reservoir parameters the search's settings are merged over.
    #[serde(default)]
    pub memory: Table,
    /// A search whose adopted incumbent nearest each delay is probed (`"hpo"`).
    pub searched: Option<String>,
    /// Reservoir parameters, each over a list of values: the memory is probed at every
    /// point of their product, as members named `<name>@<i>` (from 1, in the order of
    /// the product with the keys sorted).
    pub grid: Option<Table>,
    /// For a member of a grid: the grid's name and this point's values.
    #[serde(skip)]
    pub point: Option<(String, Vec<(String, Value)>)>,
}

/// Expand every memory declared with a `grid` into its members, in place.
fn expand_grids(at: &impl std::fmt::Display, memories: Vec<MemoryDecl>) -> Result<Vec<MemoryDecl>> {
    let mut out = Vec::new();
    for m in memories {
        let Some(grid) = &m.grid else {
            out.push(m);
            continue;
        };
        if m.searched.is_some() {
            bail!("{at}: memory `{}`: `grid` and `searched` cannot be combined", m.name);
        }
        let mut points: Vec<Vec<(String, Value)>> = vec![Vec::new()];
        for (k, v) in grid {
            let values = match v {
                Value::Array(a) if !a.is_empty() => a,
                _ => bail!("{at}: memory `{}`: grid.{k} must be a non-empty list of values", m.name),
            };
            points = points
                .into_iter()
                .flat_map(|p| {
                    values.iter().map(move |v| {
                        let mut q = p.clone();
                        q.push((k.clone(), v.clone()));
                        q
                    })
                })
                .collect();
        }
        let width = points.len().to_string().len();
        for (i, point) in points.into_iter().enumerate() {
            let mut memory = m.memory.clone();
            for (k, v) in &point {
                memory.insert(k.clone(), v.clone());
            }
            out.push(MemoryDecl {
                name: format!("{}@{:0width$}", m.name, i + 1),
                memory,
                searched: None,
                grid: None,
                point: Some((m.name.clone(), point)),
            });
        }
    }
    Ok(out)
}

/// One probe to run.
#[derive(Debug, Clone)]
pub struct ProbeJob {
    pub memory_name: String,
    pub memory: MemoryConfig,
    pub plant: esfq::plant::Plant,
    pub config: ProbeConfig,
    pub seed_index: u64,
    pub behaviour: BehaviourJob,
}

/// Who chooses the forces of a probe's trajectories.
#[derive(Debug, Clone)]
pub enum BehaviourJob {
    /// Uniformly random forces.
    Random,
    /// The best episode's policy of `cell` (a cached learning run), ε-greedy.
    Learned {
        learner: String,
        cell: Box<Cell>,
        epsilon: f64,
    },
}

impl BehaviourJob {
    /// Its name in the tables: `random`, or the learner whose policy acts.
    pub fn name(&self) -> &str {
        match self {
            BehaviourJob::Random => "random",
            BehaviourJob::Learned { learner, .. } => learner,
        }
    }
}

/// A validated probe experiment.
#[derive(Debug, Clone)]
pub struct Probes {
    pub decl: ProbeDecl,
    pub memories: Vec<MemoryDecl>,
}

impl Probes {
    pub fn new(path: &Path, decl: ProbeDecl, memories: Vec<MemoryDecl>, profiles: &[&str]) -> Result<Probes> {
        let at = path.display();
        for p in profiles {
            if !decl.profile.contains_key(*p) {
                bail!(
                    "{at}: [probe.profile.{p}] is missing (every profile needs one: {})",
                    profiles.join(", ")
                );
            }
        }
        if memories.is_empty() {
            bail!("{at}: a [probe] experiment needs at least one [[memory]]");
        }
        let memories = expand_grids(&at, memories)?;
        if let Some(c) = &decl.choice {
            let members: Vec<&MemoryDecl> = memories
                .iter()
                .filter(|m| m.point.as_ref().is_some_and(|p| p.0 == c.memory))
                .collect();
            let Some(first) = members.first() else {
                bail!(
                    "{at}: probe.choice.memory = \"{}\": no [[memory]] of that name with a `grid`",
                    c.memory
                );
            };
            if !["in_flight", "state"].contains(&c.target.as_str()) {
                bail!(
                    "{at}: probe.choice.target = \"{}\": allowed values are in_flight, state",
                    c.target
                );
            }
            if !(c.min_r2 > 0.0 && c.min_r2 <= 1.0) {
                bail!("{at}: probe.choice.min_r2 = {}: allowed values are (0, 1]", c.min_r2);
            }
            let keys: Vec<&str> = first
                .point
                .as_ref()
                .expect("a member")
                .1
                .iter()
                .map(|(k, _)| k.as_str())
                .collect();
            if !keys.contains(&c.by.as_str()) {
                bail!(
                    "{at}: probe.choice.by = \"{}\": not a key of the grid (allowed: {})",
                    c.by,
                    keys.join(", ")
                );
            }
        }
        plant(&decl.plant).map_err(|e| anyhow!("{at}: probe.plant: {e}"))?;
        if let Some(l) = &decl.learned
            && !(0.0..=1.0).contains(&l.epsilon)
        {
            bail!("{at}: probe.learned.epsilon = {}: allowed values are 0 to 1", l.epsilon);
        }
        for m in &memories {
            if m.searched.is_none() {
                memory(&m.memory).map_err(|e| anyhow!("{at}: memory `{}`: {e}", m.name))?;
            }
        }
        Ok(Probes { decl, memories })
    }

    /// The probes of `profile`: every memory × behaviour (random, then the learned
    /// one where declared) × delay × seed, in that order.
    pub fn jobs(&self, experiment: &str, dir: &Path, profile: &str) -> Result<Vec<ProbeJob>> {
        let p = self
            .decl
            .profile
            .get(profile)
            .ok_or_else(|| anyhow!("{experiment}: no [probe.profile.{profile}]"))?;
        let defaults = ProbeConfig::default();
        let plant = plant(&self.decl.plant)?;
        let behaviours = self.behaviours(experiment, dir, profile, &p.delays, p.seeds)?;
        let mut out = Vec::new();
        for (m, (behaviour, by_job)) in self
            .memories
            .iter()
            .flat_map(|m| behaviours.iter().map(move |b| (m, b)))
        {
            if let (Some(max), Some(n)) = (p.max_size, m.memory.get("size").and_then(Value::as_integer))
                && n as usize > max
            {
                continue;
            }
            let who = format!("{experiment}: memory `{}`", m.name);
            let searched = match &m.searched {
                Some(search) => Some(Searched::adopted(dir, search, profile, &who)?),
                None => None,
            };
            for &delay in &p.delays {
                let config = match &searched {
                    Some(s) => {
                        let mut t = m.memory.clone();
                        t.insert("kind".into(), Value::String("reservoir".into()));
                        Searched::merge_memory(&mut t, s.nearest(delay).1);
                        memory(&t)?
                    }
                    None => memory(&m.memory)?,
                };
                for seed_index in 0..p.seeds {
                    // One seed per (delay, seed index) for every memory: they see the
                    // same trajectories, and the reservoirs among them are the same
                    // draw, so the memories are compared pair by pair.
                    let seed = Identity {
                        experiment: experiment.to_string(),
                        learner: "behaviour".into(),
                        delay,
                        seed: seed_index,
                    }
                    .run_seed();
                    let behaviour = match behaviour {
                        None => BehaviourJob::Random,
                        Some((learner, epsilon)) => BehaviourJob::Learned {
                            learner: learner.clone(),
                            cell: Box::new(by_job[&(delay, seed_index)].clone()),
                            epsilon: *epsilon,
                        },
                    };
                    out.push(ProbeJob {
                        behaviour,
                        memory_name: m.name.clone(),
                        memory: config.clone(),
                        plant: plant.clone(),
                        config: ProbeConfig {
                            delay,
                            episodes: p.episodes.or(self.decl.episodes).unwrap_or(defaults.episodes),
                            cycles: self.decl.cycles.unwrap_or(defaults.cycles),
                            max_past: self.decl.max_past.unwrap_or(defaults.max_past),
                            folds: self.decl.folds.unwrap_or(defaults.folds),
                            ridge: self.decl.ridge.unwrap_or(defaults.ridge),
                            seed,
                        },
                        seed_index,
                    });
                }
            }
        }
        Ok(out)
    }
}

/// A behaviour (None: random; else the learner and ε) and its learning run per
/// (delay, seed index).
type Behaviours = (Option<(String, f64)>, BTreeMap<(usize, u64), Cell>);

impl Probes {
    /// The behaviours of `profile`: random forces, and the declared learned policy
    /// with its learning run per (delay, seed index), from the learning experiment's
    /// profile of the same name (every probed delay and seed must be there).
    fn behaviours(
        &self,
        experiment: &str,
        dir: &Path,
        profile: &str,
        delays: &[usize],
        seeds: u64,
    ) -> Result<Vec<Behaviours>> {
        let mut out: Vec<Behaviours> = vec![(None, BTreeMap::new())];
        let Some(l) = &self.decl.learned else {
            return Ok(out);
        };
        let path = dir.join(format!("{}.toml", l.experiment));
        let source = Experiment::load(&path)
            .map_err(|e| anyhow!("{experiment}: probe.learned.experiment = \"{}\": {e:#}", l.experiment))?;
        let cells = source.cells(profile)?;
        if !cells.iter().any(|c| c.identity.learner == l.learner) {
            let mut names: Vec<&str> = cells.iter().map(|c| c.identity.learner.as_str()).collect();
            names.dedup();
            bail!(
                "{experiment}: probe.learned.learner = \"{}\": {} profile `{profile}` runs no such learner (it runs: {})",
                l.learner,
                path.display(),
                names.join(", ")
            );
        }
        let plant = plant(&self.decl.plant)?;
        let mut by_job = BTreeMap::new();
        for &delay in delays {
            for seed in 0..seeds {
                let cell = cells
                    .iter()
                    .find(|c| c.identity.learner == l.learner && c.identity.delay == delay && c.identity.seed == seed)
                    .ok_or_else(|| {
                        anyhow!(
                            "{experiment}: probe.learned: {} profile `{profile}` has no cell of learner `{}` at d = {delay}, seed {seed} \
                             (its profile must cover every probed delay and seed)",
                            path.display(),
                            l.learner
                        )
                    })?;
                // What the probe's trajectories assume of the behaviour's run.
                let c = &cell.config;
                if c.plant != plant
                    || c.null_action != 0.0
                    || c.delay_queue != esfq::plant::QueueStart::NullAction
                    || c.goal != esfq::plant::GoalReading::Terminal
                {
                    bail!(
                        "{experiment}: probe.learned: {} `{}` at d = {delay}, seed {seed} runs another plant or reading \
                         (allowed: probe.plant, null action 0, the literal delay queue and the terminal goal)",
                        path.display(),
                        l.learner
                    );
                }
                by_job.insert((delay, seed), cell.clone());
            }
        }
        out.push((Some((l.learner.clone(), l.epsilon)), by_job));
        Ok(out)
    }
}

fn memory(t: &Table) -> Result<MemoryConfig> {
    let m: MemoryConfig = Value::Table(t.clone()).try_into().map_err(|e| anyhow!("{e}"))?;
    m.validate().map_err(|e| anyhow!("{e}"))?;
    Ok(m)
}

fn plant(t: &Table) -> Result<esfq::plant::Plant> {
    let mut t = t.clone();
    t.entry("kind").or_insert(Value::String("cartpole".into()));
    let p: esfq::plant::Plant = Value::Table(t).try_into().map_err(|e| anyhow!("{e}"))?;
    p.validate().map_err(|e| anyhow!("{e}"))?;
    Ok(p)
}
