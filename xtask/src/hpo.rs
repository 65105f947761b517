//! `reproduce hpo`: the searches of a profile, each evaluation an ordinary cell.
//!
//! Every (delay, strategy, search index) is one [`Search`]. They advance in lockstep,
//! round by round: the cells all searches ask for in a round are computed together
//! (cached, resumable, `--jobs` in parallel), then each search is told its losses.
//! Because a search is a pure function of its seed and the losses it is told, and a
//! cell of its configuration and identity, an interrupted `reproduce hpo` replays the
//! finished rounds from the cache and goes on with the same proposals, for any
//! `--jobs`.
//!
//! Cells: experiment `hpo`, learner `esfq`, the delay, and the seed index of the
//! evaluation, so that seed index s is the same run seed for every configuration
//! (common random numbers, as SMAC compares configurations on the same instances);
//! the configuration enters the cache key through the resolved run config.
//!
//! The objective (spec §7): loss = 100 − the goal reach [%] averaged over the test
//! after every training episode (120 episodes on the delayed cart-pole); over several
//! seeds, the mean of that.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow, bail};
use polars::prelude::*;
use toml::{Table, Value};

use esfq::learner::RunRecord;

use crate::cache::{Cache, Lookup, Provenance, write_atomic};
use crate::experiment::{Cell, Experiment, Identity, merge};
use crate::search::{Ask, Search, Space, Strategy};

/// The learner label of every search cell.
const LEARNER: &str = "esfq";

/// A finished search with the statistics of each of its evaluations.
pub struct Finished {
    pub delay: usize,
    pub strategy: Strategy,
    pub index: u64,
    pub search: Search,
    /// (trial, seed index) → its evaluation.
    pub runs: BTreeMap<(usize, usize), Run>,
    /// In a replay from the cache alone: the cached cells of the round at which the
    /// search stopped for a missing cell. They are not told to the search (the round is
    /// incomplete), but they are finished work that `gc` must keep.
    pub unfinished_round: Vec<String>,
}

/// One evaluation of a configuration.
#[derive(Debug, Clone)]
pub struct Run {
    /// The cell's key.
    pub key: String,
    /// Mean and max over episodes of the test goal reach [%].
    pub mean: f64,
    pub max: f64,
    /// Why the configuration could not run (it then scores the worst loss, 100),
    /// e.g. a reservoir whose masked W is nilpotent and so cannot be rescaled.
    pub failed: Option<String>,
    /// What the run's screen measured (`screen` in the objective), and why it trained
    /// on nothing, if it did not: scored as the worst loss; on a first seed the
    /// configuration is excluded from the budget (`crate::search`).
    pub screen: Option<esfq::screen::ScreenRecord>,
}

impl Run {
    /// Why the screen stopped this run before training, if it did.
    pub fn rejected(&self) -> Option<&str> {
        self.screen.as_ref().and_then(|s| s.rejected.as_deref())
    }
}

/// The seed of one search: a hash of what it is, like a cell's.
fn search_seed(experiment: &str, delay: usize, strategy: Strategy, index: u64) -> u64 {
    let h = blake3::hash(format!("search/{experiment}/{delay}/{}/{index}", strategy.name()).as_bytes());
    u64::from_le_bytes(h.as_bytes()[..8].try_into().expect("8 bytes")) >> 1
}

/// The readout kind of a base config (`mlp` unless it says otherwise).
fn readout_kind(base: &Table) -> String {
    base.get("readout")
        .and_then(|r| r.get("kind"))
        .and_then(Value::as_str)
        .unwrap_or("mlp")
        .to_string()
}

/// The search space of a search experiment.
pub fn space(exp: &Experiment) -> Result<Space> {
    let (base, _) = exp.search_profile("default").or_else(|_| exp.search_profile("quick"))?;
    Space::new(exp.parameters(), &readout_kind(base)).map_err(|e| anyhow!("{}: {e}", exp.path.display()))
}

/// The cell evaluating point `u` with seed index `seed` at `delay`.
fn cell(exp: &Experiment, profile: &str, space: &Space, u: &[f64], delay: usize, seed: usize) -> Result<Cell> {
    let (base, p) = exp.search_profile(profile)?;
    let mut declared = base.clone();
    merge(&mut declared, &p.set);
    merge(&mut declared, &space.settings(u));
    let identity = Identity {
        experiment: exp.name.clone(),
        learner: LEARNER.into(),
        delay,
        seed: seed as u64,
    };
    Cell::build(identity, declared).map_err(|e| anyhow!("{}: a search point: {e}", exp.path.display()))
}

/// Mean and max over episodes of the test goal reach [%].
fn goal_stats(record: &RunRecord) -> (f64, f64) {
    if record.episodes.is_empty() {
        // Screened out before training (an empty sum would be −0).
        return (0.0, 0.0);
    }
    let n = record.episodes.len() as f64;
    let mean = record.episodes.iter().map(|e| e.test.goal_reach_pct).sum::<f64>() / n;
    (mean, record.max_goal_reach())
}

/// Run every search of `profile` to its end.
pub fn run(
    exp: &Experiment,
    profile: &str,
    cache: &Cache,
    provenance: &Provenance,
    jobs: usize,
) -> Result<Vec<Finished>> {
    drive(exp, profile, cache, Some((provenance, jobs)))
}

/// Replay the searches of `profile` from the cache alone, computing nothing; each
/// search stops at its first round with a missing cell. Returns the keys of every
/// cell the replay read (what `gc` must keep).
pub fn cached_keys(exp: &Experiment, profile: &str, cache: &Cache) -> Result<Vec<String>> {
    let searches = drive(exp, profile, cache, None)?;
    Ok(searches
        .iter()
        .flat_map(|f| {
            f.runs
                .values()
                .filter(|r| r.failed.is_none())
                .map(|r| r.key.clone())
                .chain(f.unfinished_round.iter().cloned())
        })
        .collect())
}

/// The search loop; `compute` = None replays from the cache only.
fn drive(
    exp: &Experiment,
    profile: &str,
    cache: &Cache,
    compute: Option<(&Provenance, usize)>,
) -> Result<Vec<Finished>> {
    let (_, p) = exp.search_profile(profile)?;
    let space = space(exp)?;
    let mut searches = Vec::new();
    for &delay in &p.delays {
        for &strategy in &p.strategies {
            for index in 0..p.searches {
                let seed = search_seed(&exp.name, delay, strategy, index);
                searches.push(Finished {
                    delay,
                    strategy,
                    index,
                    search: Search::new(space.clone(), strategy, p.settings.clone(), seed),
                    runs: BTreeMap::new(),
                    unfinished_round: Vec::new(),
                });
            }
        }
    }
    let mut round = 0;
    let mut stopped = vec![false; searches.len()];
    loop {
        let mut pending: Vec<(usize, Vec<(Ask, Cell)>)> = Vec::new();
        for (i, f) in searches.iter_mut().enumerate() {
            if stopped[i] {
                continue;
            }
            let asks = f.search.ask();
            if asks.is_empty() {
                continue;
            }
            let mut cells = Vec::new();
            for a in asks {
                let u = f.search.trials()[a.trial].u.clone();
                cells.push((a, cell(exp, profile, &space, &u, f.delay, a.seed)?));
            }
            pending.push((i, cells));
        }
        if pending.is_empty() {
            break;
        }
        round += 1;
        let (cells, infeasible) = feasible(&pending);
        if let Some((provenance, jobs)) = compute {
            eprint!("hpo ({profile}) round {round}: ");
            crate::run::ensure(&cells, cache, provenance, jobs, false)?;
        }
        'search: for (i, asked) in pending {
            // Each cell read once (a full replay reads thousands of compressed files);
            // None for a configuration the library refused.
            let looked: Vec<Option<Lookup>> = asked
                .iter()
                .map(|(_, c)| (!infeasible.contains_key(&c.key)).then(|| cache.lookup(c)))
                .collect();
            let hit = |l: &Option<Lookup>| matches!(l, Some(Lookup::Hit(_)));
            if compute.is_none() && looked.iter().any(|l| l.is_some() && !hit(l)) {
                // Replay only, and this round of the search is incomplete (a cell is
                // missing or damaged): stop it here, keeping the round's finished cells
                // for gc.
                stopped[i] = true;
                searches[i].unfinished_round = asked
                    .iter()
                    .zip(&looked)
                    .filter(|(_, l)| hit(l))
                    .map(|((_, c), _)| c.key.clone())
                    .collect();
                continue 'search;
            }
            let mut told = Vec::new();
            let mut excluded = Vec::new();
            for ((a, c), looked) in asked.into_iter().zip(looked) {
                let record = match looked {
                    None => {
                        let why = infeasible.get(&c.key).cloned().unwrap_or_default();
                        let run = Run {
                            key: c.key.clone(),
                            mean: 0.0,
                            max: 0.0,
                            failed: Some(why),
                            screen: None,
                        };
                        searches[i].runs.insert((a.trial, a.seed), run);
                        told.push((a, 100.0));
                        continue;
                    }
                    Some(Lookup::Hit(file)) => file.record,
                    Some(Lookup::Missing) => bail!("cell {} vanished from the cache", c.identity.label()),
                    Some(Lookup::Corrupt(why)) => bail!("{}: {why}", cache.path(&c.key).display()),
                };
                let (mean, max) = goal_stats(&record);
                let run = Run {
                    key: c.key.clone(),
                    mean,
                    max,
                    failed: None,
                    screen: record.screen,
                };
                if run.rejected().is_some() && a.seed == 0 {
                    excluded.push(a.trial);
                }
                searches[i].runs.insert((a.trial, a.seed), run);
                told.push((a, 100.0 - mean));
            }
            searches[i].search.tell_screened(&told, &excluded);
        }
    }
    Ok(searches)
}

/// The distinct cells a round asks for, and (key → why) those the library refuses.
/// A configuration the library refuses (a degenerate reservoir, or one whose
/// eigenvalues no solver finds) is a failed evaluation, scored as the worst loss, as
/// SMAC scores a crashed run, rather than ending hours of search.
fn feasible(pending: &[(usize, Vec<(Ask, Cell)>)]) -> (Vec<Cell>, BTreeMap<String, String>) {
    let mut infeasible: BTreeMap<String, String> = BTreeMap::new();
    let mut unique: BTreeMap<String, Cell> = BTreeMap::new();
    for (_, cells) in pending {
        for (_, c) in cells {
            if unique.contains_key(&c.key) || infeasible.contains_key(&c.key) {
                continue;
            }
            match esfq::learner::Learner::new(&c.config) {
                Err(e @ (esfq::Error::DegenerateReservoir { .. } | esfq::Error::LinearAlgebra(_))) => {
                    infeasible.insert(c.key.clone(), e.to_string());
                }
                // The search keeps the rule it was run under: a configuration whose
                // first draw of W is nilpotent fails on that seed, although a
                // learning run outside the search would draw W again.
                Ok(l) if l.reservoir_draws() > 1 => {
                    let target = match &c.config.memory {
                        esfq::memory::MemoryConfig::Reservoir(r) => r.spectral_radius,
                        _ => unreachable!("only a reservoir is drawn again"),
                    };
                    infeasible.insert(c.key.clone(), esfq::Error::DegenerateReservoir { target }.to_string());
                }
                _ => {
                    unique.insert(c.key.clone(), c.clone());
                }
            }
        }
    }
    (unique.into_values().collect(), infeasible)
}

/// Every evaluated configuration as one row: search, configuration, its values,
/// seeds, goal-reach statistics, loss and race status. Rows in search order, then
/// in order of proposal.
pub fn evaluations(searches: &[Finished]) -> Result<DataFrame> {
    let Some(first) = searches.first() else {
        bail!("no search ran");
    };
    let space = first.search.space();
    let mut strategy = Vec::new();
    let mut delay = Vec::new();
    let mut index = Vec::new();
    let mut trial = Vec::new();
    let mut round = Vec::new();
    let mut origin = Vec::new();
    let mut status = Vec::new();
    let mut seeds = Vec::new();
    let mut goal_mean = Vec::new();
    let mut goal_max = Vec::new();
    let mut loss = Vec::new();
    let mut keys = Vec::new();
    let mut failed = Vec::new();
    let mut screened = Screened::default();
    // None where a coordinate does not apply (its `requires` do not hold).
    let mut values: Vec<Vec<Option<Value>>> = vec![Vec::new(); space.dims()];
    for f in searches {
        for t in f.search.trials() {
            strategy.push(f.strategy.name().to_string());
            delay.push(f.delay as i64);
            index.push(f.index as i64);
            trial.push(t.id as i64);
            round.push(t.round as i64);
            origin.push(t.origin.clone());
            status.push(format!("{:?}", t.status).to_lowercase());
            seeds.push(t.losses.len() as i64);
            let runs: Vec<&Run> = (0..t.losses.len()).filter_map(|s| f.runs.get(&(t.id, s))).collect();
            let n = runs.len().max(1) as f64;
            goal_mean.push(runs.iter().map(|r| r.mean).sum::<f64>() / n);
            goal_max.push(runs.iter().map(|r| r.max).fold(0.0f64, f64::max));
            loss.push(t.mean_all());
            keys.push(
                runs.iter()
                    .filter(|r| r.failed.is_none())
                    .map(|r| r.key.as_str())
                    .collect::<Vec<_>>()
                    .join(";"),
            );
            failed.push(runs.iter().find_map(|r| r.failed.clone()).unwrap_or_default());
            screened.push(&runs);
            for ((v, x), on) in values.iter_mut().zip(space.decode(&t.u)).zip(space.active(&t.u)) {
                v.push(on.then_some(x));
            }
        }
    }
    let mut columns: Vec<Column> = vec![
        Column::new("strategy".into(), strategy),
        Column::new("delay".into(), delay),
        Column::new("search".into(), index),
        Column::new("trial".into(), trial),
        Column::new("round".into(), round),
        Column::new("origin".into(), origin),
        Column::new("status".into(), status),
        Column::new("seeds".into(), seeds),
        Column::new("mean_goal_reach_pct".into(), goal_mean),
        Column::new("max_goal_reach_pct".into(), goal_max),
        Column::new("loss".into(), loss),
    ];
    for (c, vals) in space.coords.iter().zip(values) {
        let name = column_name(&c.key);
        if vals
            .iter()
            .flatten()
            .all(|v| v.as_str().is_some() || v.as_bool().is_some())
        {
            let s: Vec<String> = vals
                .iter()
                .map(|v| match v {
                    Some(v) => v.as_str().map_or_else(|| v.to_string(), str::to_string),
                    None => String::new(),
                })
                .collect();
            columns.push(Column::new(name.into(), s));
        } else {
            let f: Vec<f64> = vals
                .iter()
                .map(|v| {
                    v.as_ref()
                        .and_then(|v| v.as_float().or(v.as_integer().map(|i| i as f64)))
                        .unwrap_or(f64::NAN)
                })
                .collect();
            columns.push(Column::new(name.into(), f));
        }
    }
    columns.push(Column::new("failed".into(), failed));
    if screened.any {
        columns.extend(screened.columns());
    }
    columns.push(Column::new("cell_keys".into(), keys));
    Ok(DataFrame::new_infer_height(columns)?)
}

/// The screen's measurements per configuration, as columns of the evaluations table
/// (only in searches whose objective screens: the others' tables stay as they were).
#[derive(Default)]
struct Screened {
    any: bool,
    rejected: Vec<String>,
    memory_capacity: Vec<f64>,
    state_r2_min: Vec<f64>,
    in_flight_r2_mean: Vec<f64>,
}

impl Screened {
    /// One configuration's runs: the means over its screened seeds, the first reason.
    fn push(&mut self, runs: &[&Run]) {
        let screens: Vec<&esfq::screen::ScreenRecord> = runs.iter().filter_map(|r| r.screen.as_ref()).collect();
        self.any |= !screens.is_empty();
        let mean = |f: &dyn Fn(&esfq::screen::ScreenRecord) -> f64| {
            if screens.is_empty() {
                f64::NAN
            } else {
                screens.iter().map(|s| f(s)).sum::<f64>() / screens.len() as f64
            }
        };
        let avg = |v: &[f64]| {
            if v.is_empty() {
                f64::NAN
            } else {
                v.iter().sum::<f64>() / v.len() as f64
            }
        };
        self.memory_capacity.push(mean(&|s| s.memory_capacity));
        self.state_r2_min
            .push(mean(&|s| s.state_r2.iter().copied().fold(f64::INFINITY, f64::min)));
        self.in_flight_r2_mean.push(mean(&|s| avg(&s.in_flight_r2)));
        self.rejected
            .push(runs.iter().find_map(|r| r.rejected()).unwrap_or_default().to_string());
    }

    fn columns(self) -> Vec<Column> {
        vec![
            Column::new("screened_out".into(), self.rejected),
            Column::new("memory_capacity".into(), self.memory_capacity),
            Column::new("state_r2_min".into(), self.state_r2_min),
            Column::new("in_flight_r2_mean".into(), self.in_flight_r2_mean),
        ]
    }
}

/// `memory.spectral_radius` → `spectral_radius`.
pub fn column_name(key: &str) -> String {
    key.rsplit('.').next().unwrap_or(key).to_string()
}

/// Write `evaluations` and `best_per_delay` under `dir`, and the model-based search's
/// best configuration per delay, with its provenance, to `best` (a TOML file that
/// experiments can name, so fig 5.7 need not rerun the search).
pub fn write(dir: &Path, best: &Path, profile: &str, searches: &[Finished]) -> Result<Vec<PathBuf>> {
    let mut written = crate::aggregate::write(dir, "evaluations", &mut evaluations(searches)?)?;
    let mut strategy = Vec::new();
    let mut delay = Vec::new();
    let mut trial = Vec::new();
    let mut seeds = Vec::new();
    let mut loss = Vec::new();
    let mut text = format!(
        "# The model-based (SMAC-style) search's incumbent per delay, profile `{profile}`.\n\
         # Written by `cargo xtask reproduce hpo --profile {profile}`; do not edit by hand.\n\
         # Provenance: each entry names the cells (results/cells/<key>.json[.gz]) its loss is\n\
         # the mean of; their manifests say where, when and by which commit they ran.\n\
         profile = \"{profile}\"\n"
    );
    for f in searches {
        let Some(inc) = f.search.incumbent() else { continue };
        strategy.push(f.strategy.name().to_string());
        delay.push(f.delay as i64);
        trial.push(inc.id as i64);
        seeds.push(inc.losses.len() as i64);
        loss.push(inc.mean_all());
        if f.strategy == Strategy::Smac && f.index == 0 {
            let mut entry = Table::new();
            entry.insert("delay".into(), Value::Integer(f.delay as i64));
            entry.insert("trial".into(), Value::Integer(inc.id as i64));
            entry.insert("seeds".into(), Value::Integer(inc.losses.len() as i64));
            entry.insert("loss".into(), Value::Float(inc.mean_all()));
            let keys: Vec<Value> = (0..inc.losses.len())
                .filter_map(|s| f.runs.get(&(inc.id, s)).map(|r| Value::String(r.key.clone())))
                .collect();
            entry.insert("cells".into(), Value::Array(keys));
            entry.insert("settings".into(), Value::Table(f.search.space().settings(&inc.u)));
            let mut wrap = Table::new();
            wrap.insert("delay".into(), Value::Array(vec![Value::Table(entry)]));
            text.push('\n');
            text.push_str(&toml::to_string(&wrap)?);
        }
    }
    let mut df = DataFrame::new_infer_height(vec![
        Column::new("strategy".into(), strategy),
        Column::new("delay".into(), delay),
        Column::new("trial".into(), trial),
        Column::new("seeds".into(), seeds),
        Column::new("loss".into(), loss),
    ])?;
    written.extend(crate::aggregate::write(dir, "best_per_delay", &mut df)?);
    let mut versus = crate::stats::strategies(&df, Strategy::Random.name())?;
    written.extend(crate::aggregate::write(dir, "strategy_comparison", &mut versus)?);
    write_atomic(best, text.as_bytes())?;
    written.push(best.to_path_buf());
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A learning run draws a nilpotent W again; the search keeps the rule its
    /// committed results were computed under: such a configuration fails on that seed,
    /// with the library's message.
    #[test]
    fn a_configuration_whose_first_draw_of_w_is_nilpotent_fails_in_the_search() {
        let memory = "[memory]\nkind = \"reservoir\"\nsize = 30\nspectral_radius = 0.31\nreservoir_sparsity = 0.9727";
        let cell = |seed: u64| {
            let mut config =
                esfq::config::RunConfig::from_toml(&format!("{memory}\n[plant]\nkind = \"cartpole\"\n")).unwrap();
            config.seed = seed;
            Cell {
                identity: Identity {
                    experiment: "hpo".into(),
                    learner: "esfq".into(),
                    delay: 1,
                    seed,
                },
                key: format!("key-{seed}"),
                config,
            }
        };
        let draws = |seed: u64| {
            esfq::learner::Learner::new(&cell(seed).config)
                .unwrap()
                .reservoir_draws()
        };
        let redrawn = (0..1000)
            .find(|&s| draws(s) > 1)
            .expect("some seed leaves W without a cycle");
        let kept = (0..1000).find(|&s| draws(s) == 1).unwrap();
        let ask = Ask { trial: 0, seed: 0 };
        let (run, failed) = feasible(&[(0, vec![(ask, cell(redrawn)), (ask, cell(kept))])]);
        assert_eq!(
            run.iter().map(|c| c.key.as_str()).collect::<Vec<_>>(),
            [format!("key-{kept}")]
        );
        assert_eq!(
            failed.get(&format!("key-{redrawn}")).map(String::as_str),
            Some(esfq::Error::DegenerateReservoir { target: 0.31 }.to_string().as_str())
        );
    }
}
