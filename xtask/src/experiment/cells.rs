//! The expansion of a learning experiment into cells: who a cell is ([`Identity`]),
//! its seed (a hash of the identity), its declared config (base ← learner ← searched ←
//! profile.set ← profile.override ← {delay, seed}, merged table by table) and its
//! cache key. It knows nothing of how a cell is run or cached.

use anyhow::{Result, anyhow, bail};
use serde::{Deserialize, Serialize};
use toml::{Table, Value};

use super::{Body, Experiment};
use esfq::config::RunConfig;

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
    pub fn build(identity: Identity, mut declared: Table) -> Result<Cell> {
        let seed = identity.run_seed();
        Self::build_with_seed(identity, seed, &mut declared)
    }

    /// As [`Cell::build`], with the run seed given (another identity's, for a learner
    /// that runs on another learner's seeds). `declared` is left as the library parsed
    /// it, delay and seed set, for a message that names where a bad value came from.
    pub fn build_with_seed(identity: Identity, seed: u64, declared: &mut Table) -> Result<Cell> {
        declared.insert("delay".into(), Value::Integer(identity.delay as i64));
        declared.insert("seed".into(), Value::Integer(seed as i64));
        let config = RunConfig::from_toml(&toml::to_string(&*declared)?)?;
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
/// `esfq::ALGORITHM_VERSION` (every cell) or of the readout's own version
/// (`esfq::readout_version`: its cells only; absent from the key where there is none,
/// so the keys of the other cells stay as they were), or of the large reservoir's
/// kernel (`esfq::reservoir_kernel_version`, likewise) or of the wide ridge readout's
/// dual (`esfq::ridge_dual_version`, likewise).
pub fn cache_key(identity: &Identity, config: &RunConfig) -> String {
    let mut canonical = serde_json::json!({
        "algorithm_version": esfq::ALGORITHM_VERSION,
        "identity": identity,
        "config": config,
    });
    if let Some(v) = esfq::readout_version(&config.readout) {
        canonical["readout_version"] = v.into();
    }
    if let Some(v) = esfq::reservoir_kernel_version(&config.memory) {
        canonical["reservoir_kernel_version"] = v.into();
    }
    if let Some(v) = esfq::ridge_dual_version(config) {
        canonical["ridge_dual_version"] = v.into();
    }
    let text = serde_json::to_string(&canonical).expect("json");
    blake3::hash(text.as_bytes()).to_hex()[..32].to_string()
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
                for seed in 0..p.seeds_of(name, delay) {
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
                    // A grid member runs on its grid learner's seeds.
                    let grid_of = l.grids.iter().find(|g| g.members.iter().any(|m| m.0 == *name));
                    let seed_owner = l.seeds_of.get(name).or(grid_of.map(|g| &g.learner)).unwrap_or(name);
                    let run_seed = Identity {
                        experiment: l.seeds_from.clone().unwrap_or_else(|| self.name.clone()),
                        learner: seed_owner.clone(),
                        ..identity.clone()
                    }
                    .run_seed();
                    let cell = Cell::build_with_seed(identity, run_seed, &mut declared)
                        .map_err(|e| self.blame(&e.to_string(), &declared, name, *line, profile, p.line))?;
                    cells.push(cell);
                }
            }
        }
        Ok(cells)
    }

    /// A cell's config error as the user's file has it (`merged`: the config as the
    /// library parsed it): the line and table that set
    /// the failing key last ([`super::locate`]), else the learner and profile it arose
    /// in.
    fn blame(
        &self,
        e: &str,
        merged: &Table,
        name: &str,
        line: usize,
        profile: &str,
        profile_line: usize,
    ) -> anyhow::Error {
        use super::locate::{Layer, index, origin, path_of, plain};
        let file = self.path.display();
        let located = std::fs::read_to_string(&self.path).ok().and_then(|text| {
            let mut path = path_of(e, &toml::to_string(merged).ok()?)?;
            let at = |p: &[&str]| p.iter().map(|s| s.to_string()).collect::<Vec<_>>();
            let mut layers = vec![
                Layer {
                    what: "[base]".into(),
                    root: at(&["base"]),
                },
                Layer {
                    what: format!("learner `{name}`"),
                    root: vec![format!("learner@{line}")],
                },
                Layer {
                    what: format!("profile `{profile}`, set"),
                    root: at(&["profile", profile, "set"]),
                },
                Layer {
                    what: format!("profile `{profile}`, override of `{name}`"),
                    root: at(&["profile", profile, "override", name]),
                },
            ];
            // A cell's delay is one of its profile's.
            if path == ["delay"] {
                path = vec!["delays".into()];
                layers = vec![Layer {
                    what: format!("profile `{profile}`"),
                    root: at(&["profile", profile]),
                }];
            }
            let (layer, at_line) = origin(&path, &layers, &index(&text))?;
            Some(anyhow!(
                "{file}:{at_line}: {}, `{}`: {}",
                layer.what,
                path.join("."),
                plain(e)
            ))
        });
        located.unwrap_or_else(|| {
            anyhow!("{file}:{line}: learner `{name}` in profile `{profile}` (line {profile_line}): {e}")
        })
    }

    /// The learners declared over a grid (none for other bodies).
    pub fn grids(&self) -> &[super::Grid] {
        match &self.body {
            Body::Learning(l) => &l.grids,
            _ => &[],
        }
    }

    /// The one-at-a-time factor members (none for other bodies).
    pub fn factor_members(&self) -> &[super::FactorMember] {
        match &self.body {
            Body::Learning(l) => &l.factors,
            _ => &[],
        }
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
}
