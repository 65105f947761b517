//! Declared experiments (`experiments/*.toml`) and the cells they expand to.
//!
//! A learning experiment has a `[base]` run config shared by all cells, one
//! `[[learner]]` table per learner (run-config keys that differ between learners) and
//! three profiles, `quick`, `default` and `full`, each naming the delays, the number
//! of seeds, optionally a subset of the learners, `set` (run-config keys for every
//! learner) and `override.<learner>` (keys for one learner). A cell's declared config
//! is base ← learner ← profile.set ← profile.override.<learner> ← {delay, seed},
//! merged table by table.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use serde::{Deserialize, Serialize};
use toml::{Spanned, Table, Value};

use esfq::config::RunConfig;
use esfq::esn::ReservoirParams;

/// The profiles every learning experiment declares.
pub const PROFILES: [&str; 3] = ["quick", "default", "full"];

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileDecl {
    description: String,
    base: Option<Spanned<Table>>,
    #[serde(default)]
    learner: Vec<Spanned<Table>>,
    #[serde(default)]
    matrix: Vec<MatrixDecl>,
    #[serde(default)]
    profile: BTreeMap<String, Spanned<ProfileDecl>>,
    search: Option<SearchDecl>,
    #[serde(default)]
    parameter: Vec<Spanned<ParameterDecl>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SearchDecl {
    base: Table,
    #[serde(default)]
    profile: BTreeMap<String, Spanned<SearchProfile>>,
}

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

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ProfileDecl {
    delays: Vec<usize>,
    seeds: u64,
    learners: Option<Vec<String>>,
    /// The profile whose adopted search results this profile's searched learners use
    /// (default: this profile), e.g. a full sweep using the default-profile search.
    #[serde(default)]
    searched_from: Option<String>,
    #[serde(default)]
    set: Table,
    #[serde(default, rename = "override")]
    overrides: BTreeMap<String, Table>,
}

/// One reservoir matrix to draw (figure 5.3).
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct MatrixDecl {
    /// Panel name.
    pub name: String,
    /// Seed of the draw.
    pub seed: u64,
    /// Reservoir parameters.
    pub reservoir: ReservoirParams,
}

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

/// A learning experiment.
#[derive(Debug, Clone)]
pub struct Learning {
    base: Table,
    /// (name, declared keys, line) in declaration order.
    learners: Vec<(String, Table, usize)>,
    profiles: BTreeMap<String, Profile>,
    /// learner → the learner whose run seeds it takes (`seeds_of`), for paired
    /// comparisons: both then draw the same reservoirs, initial weights and starts.
    seeds_of: BTreeMap<String, String>,
    /// learner → profile → searched settings per delay (learners with `searched`),
    /// or why they are missing (reported when that profile's cells are asked for, so
    /// that the search itself can still run).
    searched: BTreeMap<String, BTreeMap<String, std::result::Result<Searched, String>>>,
}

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

    /// The settings searched at the delay nearest to `delay` (ties: the smaller).
    pub fn nearest(&self, delay: usize) -> (usize, &Table) {
        self.by_delay
            .iter()
            .min_by_key(|(d, _)| (d.abs_diff(delay), **d))
            .map(|(d, t)| (*d, t))
            .expect("non-empty")
    }
}

#[derive(Debug, Clone)]
struct Profile {
    delays: Vec<usize>,
    seeds: u64,
    learners: Vec<String>,
    searched_from: Option<String>,
    set: Table,
    overrides: BTreeMap<String, Table>,
    line: usize,
}

/// Who a cell is: hashed into its seed and, with its resolved config, its cache key.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize, Hash)]
pub struct Identity {
    /// Experiment name.
    pub experiment: String,
    /// Learner name.
    pub learner: String,
    /// Action delay.
    pub delay: usize,
    /// Seed index (0 … seeds − 1).
    pub seed: u64,
}

/// One learning run of an experiment.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Cell {
    /// Who it is.
    pub identity: Identity,
    /// Its cache key.
    pub key: String,
    /// The resolved run config, with the derived seed.
    pub config: RunConfig,
}

impl Cell {
    /// The cell of `identity` with the declared run config `declared` (its delay and
    /// derived seed are set here), resolved and keyed.
    pub fn build(identity: Identity, declared: Table) -> Result<Cell> {
        let seed = identity.run_seed();
        Self::build_with_seed(identity, seed, declared)
    }

    /// As [`Cell::build`], with the run seed given (another identity's, for a learner
    /// that runs on another learner's seeds).
    pub fn build_with_seed(identity: Identity, seed: u64, mut declared: Table) -> Result<Cell> {
        declared.insert("delay".into(), Value::Integer(identity.delay as i64));
        declared.insert("seed".into(), Value::Integer(seed as i64));
        let config = RunConfig::from_toml(&toml::to_string(&declared)?)?;
        let key = cache_key(&identity, &config);
        Ok(Cell { identity, key, config })
    }
}

impl Identity {
    /// The run seed: the first 8 bytes of BLAKE3 over the identity, cut to 63 bits so
    /// that it is a valid TOML integer in configs.
    pub fn run_seed(&self) -> u64 {
        let mut h = blake3::Hasher::new();
        h.update(b"esfq cell seed v1\0");
        for part in [self.experiment.as_bytes(), self.learner.as_bytes()] {
            h.update(part);
            h.update(b"\0");
        }
        h.update(&(self.delay as u64).to_le_bytes());
        h.update(&self.seed.to_le_bytes());
        let bytes: [u8; 8] = h.finalize().as_bytes()[..8].try_into().expect("8 bytes");
        u64::from_le_bytes(bytes) >> 1
    }

    /// A short label for progress lines.
    pub fn label(&self) -> String {
        format!(
            "{}/{} d={} seed={}",
            self.experiment, self.learner, self.delay, self.seed
        )
    }
}

/// The cache key: BLAKE3 over the algorithm version, the identity and the run config
/// as the library resolves it (every field, defaults included), as 32 hex digits. A
/// changed default therefore changes the key of exactly the cells it reaches; only a
/// change of the code's numbers under an unchanged config needs a bump of
/// `esfq::ALGORITHM_VERSION`.
pub fn cache_key(identity: &Identity, config: &RunConfig) -> String {
    let canonical = serde_json::json!({
        "algorithm_version": esfq::ALGORITHM_VERSION,
        "identity": identity,
        "config": config,
    });
    let text = serde_json::to_string(&canonical).expect("json");
    blake3::hash(text.as_bytes()).to_hex()[..32].to_string()
}

fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// Merge `from` into `into`, table by table; a dotted key `a.b` is the nested key.
pub fn merge(into: &mut Table, from: &Table) {
    for (k, v) in from {
        if let Some((head, rest)) = k.split_once('.') {
            let mut nested = Table::new();
            nested.insert(rest.to_string(), v.clone());
            let mut outer = Table::new();
            outer.insert(head.to_string(), Value::Table(nested));
            merge(into, &outer);
            continue;
        }
        match (into.get_mut(k), v) {
            (Some(Value::Table(a)), Value::Table(b)) => merge(a, b),
            _ => {
                into.insert(k.clone(), v.clone());
            }
        }
    }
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
        let body = if let Some(search) = decl.search {
            Self::search(path, &text, search, decl.parameter)?
        } else if !decl.matrix.is_empty() {
            if !decl.learner.is_empty() || decl.base.is_some() || !decl.profile.is_empty() {
                bail!(
                    "{}: a file declares either [[matrix]] or [base]/[[learner]]/[profile.*], not both",
                    path.display()
                );
            }
            for m in &decl.matrix {
                m.reservoir
                    .validate_at("matrix.reservoir")
                    .map_err(|e| anyhow!("{}: matrix `{}`: {e}", path.display(), m.name))?;
            }
            Body::Matrices(decl.matrix)
        } else {
            Body::Learning(Self::learning(path, &text, decl)?)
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

    fn search(path: &Path, text: &str, search: SearchDecl, parameters: Vec<Spanned<ParameterDecl>>) -> Result<Body> {
        let file = path.display();
        if parameters.is_empty() {
            bail!("{file}: a [search] declares at least one [[parameter]]");
        }
        let mut out = Vec::new();
        for p in parameters {
            let line = line_of(text, p.span().start);
            let p = p.into_inner();
            let shape_ok = match p.kind {
                ParameterKind::Real => p.range.is_some_and(|[lo, hi]| lo < hi),
                ParameterKind::LogReal => p.range.is_some_and(|[lo, hi]| 0.0 < lo && lo < hi),
                _ => p.choices.as_ref().is_some_and(|c| !c.is_empty()),
            };
            if !shape_ok {
                bail!(
                    "{file}:{line}: parameter `{}`: kind `{:?}` needs {}",
                    p.name,
                    p.kind,
                    match p.kind {
                        ParameterKind::Real => "range = [low, high] with low < high",
                        ParameterKind::LogReal => "range = [low, high] with 0 < low < high",
                        _ => "a non-empty `choices` list",
                    }
                );
            }
            if let Some(v) = p.representative() {
                let mut table = search.base.clone();
                if let Some(kind) = &p.when {
                    let mut readout = Table::new();
                    readout.insert("kind".into(), Value::String(kind.clone()));
                    table.insert("readout".into(), Value::Table(readout));
                }
                let mut set = Table::new();
                set.insert(p.key.clone(), v);
                merge(&mut table, &set);
                RunConfig::from_toml(&toml::to_string(&table)?)
                    .map_err(|e| anyhow!("{file}:{line}: parameter `{}` (key `{}`): {e}", p.name, p.key))?;
            }
            out.push(p);
        }
        RunConfig::from_toml(&toml::to_string(&search.base)?).map_err(|e| anyhow!("{file}: [search.base]: {e}"))?;
        let mut profiles = BTreeMap::new();
        for (name, p) in search.profile {
            let line = line_of(text, p.span().start);
            let p = p.into_inner();
            if !PROFILES.contains(&name.as_str()) {
                bail!(
                    "{file}:{line}: [search.profile.{name}]: unknown profile (allowed: {})",
                    PROFILES.join(", ")
                );
            }
            let at = format!("{file}:{line}: [search.profile.{name}]");
            if p.delays.is_empty() || p.strategies.is_empty() || p.searches == 0 {
                bail!("{at}: `delays` and `strategies` need at least one entry, `searches` ≥ 1");
            }
            p.settings.validate(&at)?;
            let mut table = search.base.clone();
            merge(&mut table, &p.set);
            RunConfig::from_toml(&toml::to_string(&table)?).map_err(|e| anyhow!("{at}: `set`: {e}"))?;
            profiles.insert(name, p);
        }
        Ok(Body::Search {
            parameters: out,
            base: search.base,
            profiles,
        })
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

    fn learning(path: &Path, text: &str, decl: FileDecl) -> Result<Learning> {
        let file = path.display();
        let base = decl
            .base
            .map(Spanned::into_inner)
            .ok_or_else(|| anyhow!("{file}: missing [base] (the shared run config)"))?;
        if decl.learner.is_empty() {
            bail!("{file}: no [[learner]] declared");
        }
        let mut learners: Vec<(String, Table, usize)> = Vec::new();
        for l in decl.learner {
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
        let names: Vec<&str> = learners.iter().map(|(n, _, _)| n.as_str()).collect();
        let mut seeds_of: BTreeMap<String, String> = BTreeMap::new();
        for (name, table, line) in &learners {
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
        let mut profiles = BTreeMap::new();
        for (pname, p) in decl.profile {
            let line = line_of(text, p.span().start);
            if !PROFILES.contains(&pname.as_str()) {
                bail!(
                    "{file}:{line}: unknown profile `{pname}` (allowed: {})",
                    PROFILES.join(", ")
                );
            }
            let p = p.into_inner();
            if p.delays.is_empty() || p.seeds == 0 {
                bail!(
                    "{file}:{line}: profile `{pname}`: `delays` and `seeds` must be non-empty (seeds is a count ≥ 1)"
                );
            }
            let chosen = p
                .learners
                .unwrap_or_else(|| names.iter().map(|s| s.to_string()).collect());
            if let Some(from) = &p.searched_from
                && !PROFILES.contains(&from.as_str())
            {
                bail!(
                    "{file}:{line}: profile `{pname}`: searched_from = \"{from}\" is not a profile (allowed: {})",
                    PROFILES.join(", ")
                );
            }
            for l in chosen.iter().chain(p.overrides.keys()) {
                if !names.contains(&l.as_str()) {
                    bail!(
                        "{file}:{line}: profile `{pname}` names unknown learner `{l}` (declared: {})",
                        names.join(", ")
                    );
                }
            }
            profiles.insert(
                pname,
                Profile {
                    delays: p.delays,
                    seeds: p.seeds,
                    learners: chosen,
                    searched_from: p.searched_from,
                    set: p.set,
                    overrides: p.overrides,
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
        // Learners whose reservoir comes from a search: `searched = "<search>"` reads
        // experiments/searched/<search>-<profile>.toml for every profile naming them.
        let mut searched = BTreeMap::new();
        for (name, table, line) in &mut learners {
            // Read above; not a run-config key.
            table.remove("seeds_of");
            let Some(v) = table.remove("searched") else { continue };
            let Value::String(search) = v else {
                bail!("{file}:{line}: learner `{name}`: `searched` names a search target, e.g. \"hpo\"");
            };
            let dir = path.parent().unwrap_or(Path::new(".")).join("searched");
            let mut per_profile = BTreeMap::new();
            for (pname, p) in &profiles {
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
        Ok(Learning {
            base,
            learners,
            seeds_of,
            profiles,
            searched,
        })
    }

    /// The cells of `profile`, in a stable order (learner as declared, delay, seed).
    pub fn cells(&self, profile: &str) -> Result<Vec<Cell>> {
        let Body::Learning(l) = &self.body else {
            return Ok(Vec::new());
        };
        let file = self.path.display();
        let p = l
            .profiles
            .get(profile)
            .ok_or_else(|| anyhow!("{file}: no profile `{profile}`"))?;
        let mut cells = Vec::new();
        for (name, table, line) in l.learners.iter().filter(|(n, _, _)| p.learners.contains(n)) {
            for &delay in &p.delays {
                for seed in 0..p.seeds {
                    let identity = Identity {
                        experiment: self.name.clone(),
                        learner: name.clone(),
                        delay,
                        seed,
                    };
                    let mut declared = l.base.clone();
                    merge(&mut declared, table);
                    match l.searched.get(name).and_then(|m| m.get(profile)) {
                        Some(Ok(found)) => merge(&mut declared, found.nearest(delay).1),
                        Some(Err(missing)) => bail!("{missing}"),
                        None => {}
                    }
                    merge(&mut declared, &p.set);
                    if let Some(o) = p.overrides.get(name) {
                        merge(&mut declared, o);
                    }
                    let seed_owner = l.seeds_of.get(name).unwrap_or(name);
                    let run_seed = Identity {
                        learner: seed_owner.clone(),
                        ..identity.clone()
                    }
                    .run_seed();
                    let cell = Cell::build_with_seed(identity, run_seed, declared).map_err(|e| {
                        anyhow!(
                            "{file}:{line}: learner `{name}` in profile `{profile}` (line {}): {e}",
                            p.line
                        )
                    })?;
                    cells.push(cell);
                }
            }
        }
        Ok(cells)
    }

    /// (learner, the learner whose seeds it runs on) for every `seeds_of` learner, in
    /// declaration order.
    pub fn paired_learners(&self) -> Vec<(String, String)> {
        let Body::Learning(l) = &self.body else {
            return Vec::new();
        };
        l.learners
            .iter()
            .filter_map(|(n, _, _)| l.seeds_of.get(n).map(|o| (n.clone(), o.clone())))
            .collect()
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
pub fn load_all(dir: &Path) -> Result<BTreeMap<String, Experiment>> {
    let mut out = BTreeMap::new();
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .with_context(|| format!("reading {}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    for p in paths {
        let e = Experiment::load(&p)?;
        out.insert(e.name.clone(), e);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Write `text` as `<name>.toml` in a folder of its own per `tag`: the experiment
    /// name is the file stem, and tests run in parallel.
    fn write_in(tag: &str, name: &str, text: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("xtask-exp-{}-{tag}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(format!("{name}.toml"));
        std::fs::write(&p, text).unwrap();
        p
    }

    fn write(name: &str, text: &str) -> PathBuf {
        write_in(name, name, text)
    }

    const GOOD: &str = r#"description = "t"
[base]
episodes = 3
[base.plant]
kind = "cartpole"

[[learner]]
name = "esfq"
memory = { kind = "reservoir", size = 5 }
readout = { kind = "mlp", epochs = 5 }

[[learner]]
name = "nfq"
memory = { kind = "delay_line" }
readout = { kind = "mlp", epochs = 5 }

[profile.full]
delays = [1, 2]
seeds = 2
[profile.default]
delays = [1]
seeds = 1
learners = ["esfq"]
[profile.quick]
delays = [1]
seeds = 1
set = { episodes = 2, readout = { epochs = 3 } }
[profile.quick.override.esfq]
memory = { size = 4 }
"#;

    #[test]
    fn a_searched_learner_takes_the_nearest_searched_delay_and_names_a_missing_file() {
        let text = GOOD.replace(
            "name = \"nfq\"\nmemory = { kind = \"delay_line\" }",
            "name = \"nfq\"\nmemory = { kind = \"reservoir\", size = 5 }\nsearched = \"hpo\"",
        );
        let path = write_in("searched", "good", &text);
        // No adopted file for `full` (the only profile naming `nfq`): the file loads,
        // and asking for the cells names the file and the commands that make it.
        let e = Experiment::load(&path).unwrap();
        let err = e.cells("full").unwrap_err().to_string();
        assert!(
            err.contains("searched/hpo-full.toml") && err.contains("cargo xtask adopt hpo --profile full"),
            "{err}"
        );
        assert!(e.missing_searched("full").is_some() && e.missing_searched("default").is_none());
        let dir = path.parent().unwrap().join("searched");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(
            dir.join("hpo-full.toml"),
            "profile = \"full\"\n[[delay]]\ndelay = 1\n[delay.settings]\n\"memory.spectral_radius\" = 0.11\n\
             [[delay]]\ndelay = 5\n[delay.settings]\n\"memory.spectral_radius\" = 0.55\n",
        )
        .unwrap();
        let e = Experiment::load(&path).unwrap();
        let cells = e.cells("full").unwrap();
        let rho = |d: usize| {
            cells
                .iter()
                .find(|c| c.identity.learner == "nfq" && c.identity.delay == d)
                .map(|c| match &c.config.memory {
                    esfq::memory::MemoryConfig::Reservoir(p) => p.spectral_radius,
                    _ => f64::NAN,
                })
                .unwrap()
        };
        // Delay 2 is nearer to 1 than to 5.
        assert_eq!((rho(1), rho(2)), (0.11, 0.11));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn searched_from_takes_another_profiles_search_and_must_name_a_profile() {
        let text = GOOD
            .replace(
                "name = \"nfq\"\nmemory = { kind = \"delay_line\" }",
                "name = \"nfq\"\nmemory = { kind = \"reservoir\", size = 5 }\nsearched = \"hpo\"",
            )
            .replace("[profile.full]\n", "[profile.full]\nsearched_from = \"default\"\n");
        let path = write_in("searched-from", "good", &text);
        let e = Experiment::load(&path).unwrap();
        let err = e.cells("full").unwrap_err().to_string();
        assert!(
            err.contains("searched/hpo-default.toml") && err.contains("cargo xtask adopt hpo --profile default"),
            "{err}"
        );
        let dir = path.parent().unwrap().join("searched");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(
            dir.join("hpo-default.toml"),
            "profile = \"default\"\n[[delay]]\ndelay = 1\n[delay.settings]\n\"memory.spectral_radius\" = 0.23\n",
        )
        .unwrap();
        let cells = Experiment::load(&path).unwrap().cells("full").unwrap();
        let nfq: Vec<f64> = cells
            .iter()
            .filter(|c| c.identity.learner == "nfq")
            .map(|c| match &c.config.memory {
                esfq::memory::MemoryConfig::Reservoir(p) => p.spectral_radius,
                _ => f64::NAN,
            })
            .collect();
        assert!(!nfq.is_empty() && nfq.iter().all(|&r| r == 0.23), "{nfq:?}");
        std::fs::remove_dir_all(&dir).unwrap();

        let bad = text.replace("searched_from = \"default\"", "searched_from = \"fulll\"");
        let err = Experiment::load(&write_in("searched-from-bad", "good", &bad))
            .unwrap_err()
            .to_string();
        assert!(err.contains("searched_from") && err.contains("quick"), "{err}");
    }

    #[test]
    fn cells_expand_learners_delays_and_seeds_with_merged_overrides() {
        let e = Experiment::load(&write("good", GOOD)).unwrap();
        assert_eq!(e.cells("full").unwrap().len(), 8);
        assert_eq!(e.cells("default").unwrap().len(), 1);
        let quick = e.cells("quick").unwrap();
        assert_eq!(quick.len(), 2);
        let esfq = &quick[0].config;
        assert_eq!(esfq.episodes, 2);
        match (&esfq.memory, &esfq.readout) {
            (esfq::memory::MemoryConfig::Reservoir(r), esfq::readout::ReadoutConfig::Mlp(m)) => {
                assert_eq!((r.size, m.epochs), (4, 3));
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(quick[1].identity.learner, "nfq");
    }

    #[test]
    fn cache_keys_are_stable_and_change_with_any_parameter() {
        let e = Experiment::load(&write_in("keys", "good", GOOD)).unwrap();
        let full = e.cells("full").unwrap();
        // Golden value: this key must not change unless the identity, the resolved
        // run config or esfq::ALGORITHM_VERSION does.
        assert_eq!(full[0].key, "93dbed7c21b872de8317628cb8347948");
        let again = Experiment::load(&write_in("keys-again", "good", GOOD))
            .unwrap()
            .cells("full")
            .unwrap();
        assert_eq!(
            full.iter().map(|c| &c.key).collect::<Vec<_>>(),
            again.iter().map(|c| &c.key).collect::<Vec<_>>()
        );
        let changed = GOOD.replace("size = 5", "size = 6");
        let other = Experiment::load(&write_in("keys-changed", "good", &changed))
            .unwrap()
            .cells("full")
            .unwrap();
        assert_ne!(full[0].key, other[0].key, "a reservoir parameter must change the key");
        assert_eq!(
            full[4].key, other[4].key,
            "the other learner's cells must keep their keys"
        );
        let mut keys: Vec<&String> = full.iter().map(|c| &c.key).collect();
        keys.sort();
        keys.dedup();
        assert_eq!(keys.len(), 8, "every cell has its own key");
    }

    #[test]
    fn seeds_of_runs_a_learner_on_another_learners_seeds_and_names_bad_values() {
        let plain = Experiment::load(&write_in("seeds-of-plain", "good", GOOD))
            .unwrap()
            .cells("full")
            .unwrap();
        let text = GOOD.replace(
            "name = \"nfq\"\nmemory = { kind = \"delay_line\" }",
            "name = \"nfq\"\nseeds_of = \"esfq\"\nmemory = { kind = \"delay_line\" }",
        );
        let paired = Experiment::load(&write_in("seeds-of", "good", &text))
            .unwrap()
            .cells("full")
            .unwrap();
        let seeds = |cells: &[Cell], learner: &str| -> Vec<u64> {
            cells
                .iter()
                .filter(|c| c.identity.learner == learner)
                .map(|c| c.config.seed)
                .collect()
        };
        assert_eq!(seeds(&paired, "nfq"), seeds(&paired, "esfq"));
        assert_ne!(seeds(&plain, "nfq"), seeds(&plain, "esfq"));
        // The owner's cells are untouched; the paired learner's are new cells.
        assert_eq!(seeds(&paired, "esfq"), seeds(&plain, "esfq"));
        assert_eq!(paired[0].key, plain[0].key);
        assert_ne!(paired[4].key, plain[4].key);
        assert!(
            paired
                .iter()
                .all(|c| c.identity.learner == "esfq" || c.identity.learner == "nfq")
        );
        // A chain (here a cycle) is refused: nfq → esfq → nfq.
        let cycle = text.replace("name = \"esfq\"\nmemory", "name = \"esfq\"\nseeds_of = \"nfq\"\nmemory");
        let e = Experiment::load(&write_in("seeds-of-cycle", "good", &cycle))
            .unwrap_err()
            .to_string();
        assert!(e.contains("itself runs on") && e.contains("seeds_of"), "{e}");
        for bad in ["\"nfk\"", "\"nfq\"", "3"] {
            let t = GOOD.replace(
                "name = \"nfq\"\nmemory",
                &format!("name = \"nfq\"\nseeds_of = {bad}\nmemory"),
            );
            let e = Experiment::load(&write_in("seeds-of-bad", "good", &t))
                .unwrap_err()
                .to_string();
            assert!(
                e.contains("seeds-of-bad")
                    && e.contains(":12:")
                    && e.contains("seeds_of")
                    && e.contains("allowed: esfq"),
                "{e}"
            );
        }
    }

    #[test]
    fn run_seed_is_a_pure_function_of_the_identity() {
        let id = Identity {
            experiment: "e".into(),
            learner: "l".into(),
            delay: 3,
            seed: 1,
        };
        assert_eq!(id.run_seed(), id.clone().run_seed());
        assert_ne!(id.run_seed(), Identity { seed: 2, ..id.clone() }.run_seed());
        assert_ne!(id.run_seed(), Identity { delay: 4, ..id }.run_seed());
    }

    #[test]
    fn unknown_top_level_key_is_named_with_its_line() {
        let bad = GOOD.replace("description = \"t\"", "description = \"t\"\nepisodez = 4");
        let e = Experiment::load(&write("unknown-key", &bad)).unwrap_err().to_string();
        assert!(
            e.contains("unknown-key.toml") && e.contains("line 2") && e.contains("episodez"),
            "{e}"
        );
    }

    #[test]
    fn unknown_run_config_key_in_a_learner_is_named_with_file_and_line() {
        let bad = GOOD.replace(
            "memory = { kind = \"reservoir\", size = 5 }",
            "memory = { kind = \"reservoir\", sise = 5 }",
        );
        let e = Experiment::load(&write("bad-field", &bad)).unwrap_err().to_string();
        assert!(
            e.contains("bad-field.toml:7") && e.contains("learner `esfq`") && e.contains("sise"),
            "{e}"
        );
    }

    #[test]
    fn out_of_range_value_is_named() {
        let bad = GOOD.replace("size = 5 }", "size = 5, leaking_rate = 2.0 }");
        let e = Experiment::load(&write("range", &bad)).unwrap_err().to_string();
        assert!(
            e.contains("memory.leaking_rate") && e.contains("(0, 1]") && e.contains("range.toml"),
            "{e}"
        );
    }

    #[test]
    fn unknown_learner_in_a_profile_lists_the_declared_ones() {
        let bad = GOOD.replace("learners = [\"esfq\"]", "learners = [\"esfk\"]");
        let e = Experiment::load(&write("unknown-learner", &bad))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("esfk") && e.contains("declared: esfq, nfq") && e.contains("unknown-learner.toml:"),
            "{e}"
        );
    }

    #[test]
    fn missing_profile_is_reported() {
        let bad = GOOD.replace(
            "[profile.default]\ndelays = [1]\nseeds = 1\nlearners = [\"esfq\"]\n",
            "",
        );
        let e = Experiment::load(&write("no-default", &bad)).unwrap_err().to_string();
        assert!(e.contains("[profile.default]"), "{e}");
    }

    const SEARCH: &str = r#"description = "s"
[search.base]
[search.base.plant]
kind = "cartpole"
[search.base.memory]
kind = "reservoir"

[[parameter]]
name = "spectral radius"
key = "memory.spectral_radius"
kind = "real"
range = [0.0, 1.0]
description = "memory"

[[parameter]]
name = "regularization"
key = "readout.regularization"
kind = "log-real"
range = [1e-3, 1e3]
when = "ridge"
description = "beta"
"#;

    #[test]
    fn search_space_parses_and_prints_its_ranges() {
        let e = Experiment::load(&write("search", SEARCH)).unwrap();
        let p = e.parameters();
        assert_eq!(p.len(), 2);
        assert_eq!(p[0].values_text(), "[0, 1]");
        assert_eq!(p[1].values_text(), "[1e-3, 1e3], log scale");
        assert!(e.cells("quick").unwrap().is_empty());
    }

    #[test]
    fn search_parameter_with_an_unknown_key_is_named_with_its_line() {
        let bad = SEARCH.replace("key = \"memory.spectral_radius\"", "key = \"memory.spectral_raduis\"");
        let e = Experiment::load(&write("search-bad", &bad)).unwrap_err().to_string();
        assert!(
            e.contains("search-bad.toml:8") && e.contains("spectral radius") && e.contains("spectral_raduis"),
            "{e}"
        );
    }

    #[test]
    fn log_real_parameter_needs_a_positive_range() {
        let bad = SEARCH.replace("range = [1e-3, 1e3]", "range = [0.0, 1e3]");
        let e = Experiment::load(&write("search-log", &bad)).unwrap_err().to_string();
        assert!(e.contains("regularization") && e.contains("0 < low < high"), "{e}");
    }

    #[test]
    fn dotted_keys_merge_as_nested_tables() {
        let mut a: Table = toml::from_str("[readout]\nkind = \"mlp\"\nepochs = 300\n").unwrap();
        let b: Table = toml::from_str("\"readout.epochs\" = 20\n").unwrap();
        merge(&mut a, &b);
        assert_eq!(a["readout"]["epochs"].as_integer(), Some(20));
        assert_eq!(a["readout"]["kind"].as_str(), Some("mlp"));
    }

    #[test]
    fn the_repository_experiments_all_validate() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../experiments");
        let all = load_all(&dir).unwrap();
        assert!(all.contains_key("esfq-vs-nfq") && all.contains_key("reservoir-matrices"));
        assert_eq!(all["hpo"].parameters().len(), 8, "Table 5.1 has eight rows");
    }
}
