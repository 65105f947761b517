//! A memory chosen by probe, before any learning run (issue 39, the decoupling
//! experiment). A declared rule (`[probe.choice]`) picks one member of a declared grid
//! of reservoirs from its probes alone: the members whose linear decoders recover
//! every entry of the target (every force in flight) with R² ≥ `min_r2` at every probed
//! delay qualify, and the one with the smallest `by` value (the reservoir size) is
//! chosen; ties go to the highest least R² over delays and entries, then to the order
//! of declaration. One reservoir for every delay: unlike a search tuned per delay, it
//! is not told d. The choice is written as an adoptable file (`best_per_delay.toml`,
//! the same settings at every probed delay) for `cargo xtask adopt`, so that the
//! learners that run it (`experiments/probe-chosen.toml`) read it from
//! `experiments/searched/`, committed before any of their cells.

use std::collections::BTreeMap;

use anyhow::{Result, bail};
use polars::prelude::*;
use toml::{Table, Value};

use crate::experiment::{ChoiceDecl, MemoryDecl};

/// One grid member's probes, as the rule reads them.
#[derive(Debug, Clone, PartialEq)]
pub struct Member {
    pub name: String,
    /// (key, value) of its grid point.
    pub point: Vec<(String, Value)>,
    /// delay → the least over the target's entries of the mean R² over seeds.
    pub least_r2: BTreeMap<i64, f64>,
}

impl Member {
    /// Its least R² over every delay (NaN if any is undefined).
    pub fn worst(&self) -> f64 {
        self.least_r2.values().copied().fold(f64::INFINITY, nan_min)
    }

    /// Whether it clears `min_r2` at every one of `delays`.
    pub fn qualifies(&self, delays: &[i64], min_r2: f64) -> bool {
        delays
            .iter()
            .all(|d| self.least_r2.get(d).is_some_and(|r| *r >= min_r2))
    }

    /// Its value of grid key `key`, as a number (sizes and scales are numbers).
    fn value(&self, key: &str) -> f64 {
        self.point
            .iter()
            .find(|(k, _)| k == key)
            .and_then(|(_, v)| v.as_float().or(v.as_integer().map(|i| i as f64)))
            .unwrap_or(f64::INFINITY)
    }
}

/// The smaller of two values, NaN if either is: an undefined R² must not pass.
fn nan_min(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() { f64::NAN } else { a.min(b) }
}

/// The rule: the index into `members` of the chosen one, or None when none qualifies.
pub fn choose(members: &[Member], delays: &[i64], rule: &ChoiceDecl) -> Option<usize> {
    (0..members.len())
        .filter(|&i| members[i].qualifies(delays, rule.min_r2))
        .min_by(|&a, &b| {
            let (x, y) = (&members[a], &members[b]);
            x.value(&rule.by)
                .total_cmp(&y.value(&rule.by))
                .then(y.worst().total_cmp(&x.worst()))
                .then(a.cmp(&b))
        })
}

/// The grid members of `rule.memory` with their least R² per delay, from the long
/// `probes` table (random forces only: the choice is made before any learning). A
/// member above the profile's `max_size` is not probed and not a candidate; any other
/// member without probes is an error.
pub fn members(
    probes: &DataFrame,
    memories: &[MemoryDecl],
    rule: &ChoiceDecl,
    max_size: Option<usize>,
) -> Result<Vec<Member>> {
    let col = |n: &str| probes.column(n);
    let (name, behaviour, delay, seed, target, index, r2) = (
        col("memory")?.str()?,
        col("behaviour")?.str()?,
        col("delay")?.i64()?,
        col("seed")?.i64()?,
        col("target")?.str()?,
        col("index")?.i64()?,
        col("r2")?.f64()?,
    );
    // (member, delay, entry) → R² per seed.
    let mut by: BTreeMap<(String, i64, i64), Vec<f64>> = BTreeMap::new();
    for i in 0..probes.height() {
        if behaviour.get(i) != Some("random") || target.get(i) != Some(rule.target.as_str()) {
            continue;
        }
        let (Some(n), Some(d), Some(_), Some(k), Some(v)) =
            (name.get(i), delay.get(i), seed.get(i), index.get(i), r2.get(i))
        else {
            continue;
        };
        by.entry((n.to_string(), d, k)).or_default().push(v);
    }
    let mut out = Vec::new();
    for m in memories {
        let Some((grid, point)) = &m.point else { continue };
        if grid != &rule.memory {
            continue;
        }
        let mut least: BTreeMap<i64, f64> = BTreeMap::new();
        for ((n, d, _), v) in by.range((m.name.clone(), i64::MIN, i64::MIN)..) {
            if n != &m.name {
                break;
            }
            let mean = v.iter().sum::<f64>() / v.len() as f64;
            let e = least.entry(*d).or_insert(f64::INFINITY);
            *e = nan_min(*e, mean);
        }
        if least.is_empty() {
            let size = m.memory.get("size").and_then(toml::Value::as_integer).unwrap_or(0);
            if max_size.is_some_and(|max| size as usize > max) {
                continue; // not probed at this profile
            }
            bail!("probe choice: member `{}` has no `{}` probes", m.name, rule.target);
        }
        out.push(Member {
            name: m.name.clone(),
            point: point.clone(),
            least_r2: least,
        });
    }
    Ok(out)
}

/// (`probe_choice` table, the adoptable TOML): one row per member with its grid
/// point, least R² per delay, whether it qualifies and whether it was chosen; and the
/// chosen member's settings at every delay, or why none was chosen.
pub type Written = (DataFrame, std::result::Result<String, String>);

/// See [`Written`].
pub fn write(members: &[Member], delays: &[i64], rule: &ChoiceDecl, profile: &str) -> Result<Written> {
    let chosen = choose(members, delays, rule);
    let mut columns: Vec<Column> = vec![Column::new(
        "member".into(),
        members.iter().map(|m| m.name.clone()).collect::<Vec<_>>(),
    )];
    let keys: Vec<String> = members
        .first()
        .map(|m| m.point.iter().map(|(k, _)| k.clone()).collect())
        .unwrap_or_default();
    for (j, k) in keys.iter().enumerate() {
        let vals: Vec<&Value> = members.iter().map(|m| &m.point[j].1).collect();
        if vals.iter().all(|v| v.as_str().is_some() || v.as_bool().is_some()) {
            let s: Vec<String> = vals
                .iter()
                .map(|v| v.as_str().map_or_else(|| v.to_string(), str::to_string))
                .collect();
            columns.push(Column::new(k.as_str().into(), s));
        } else {
            let f: Vec<f64> = vals
                .iter()
                .map(|v| v.as_float().or(v.as_integer().map(|i| i as f64)).unwrap_or(f64::NAN))
                .collect();
            columns.push(Column::new(k.as_str().into(), f));
        }
    }
    for d in delays {
        let v: Vec<f64> = members
            .iter()
            .map(|m| m.least_r2.get(d).copied().unwrap_or(f64::NAN))
            .collect();
        columns.push(Column::new(format!("least_r2_d{d}").into(), v));
    }
    columns.push(Column::new(
        "least_r2".into(),
        members.iter().map(Member::worst).collect::<Vec<_>>(),
    ));
    columns.push(Column::new("min_r2".into(), vec![rule.min_r2; members.len()]));
    columns.push(Column::new(
        "qualifies".into(),
        members
            .iter()
            .map(|m| m.qualifies(delays, rule.min_r2))
            .collect::<Vec<_>>(),
    ));
    columns.push(Column::new(
        "chosen".into(),
        (0..members.len()).map(|i| Some(i) == chosen).collect::<Vec<_>>(),
    ));
    let df = DataFrame::new_infer_height(columns)?;
    let Some(c) = chosen else {
        return Ok((
            df,
            Err(format!(
                "probe choice ({profile}): no member of `{}` recovers every `{}` entry with R² ≥ {} at every delay {delays:?}; \
             the rule chooses nothing (see the probe_choice table)",
                rule.memory, rule.target, rule.min_r2
            )),
        ));
    };
    let m = &members[c];
    let mut text = format!(
        "# The reservoir chosen by probe, profile `{profile}`: member `{}` of grid `{}`, the\n\
         # smallest `{}` whose decoders recover every `{}` entry with R² ≥ {} at every\n\
         # delay {delays:?} (least R² {:.4}). One reservoir for every delay.\n\
         # Written by `cargo xtask reproduce probe-choice --profile {profile}`; do not edit by hand.\n\
         profile = \"{profile}\"\n",
        m.name,
        rule.memory,
        rule.by,
        rule.target,
        rule.min_r2,
        m.worst()
    );
    let mut settings = Table::new();
    for (k, v) in &m.point {
        settings.insert(format!("memory.{k}"), v.clone());
    }
    for d in delays {
        let mut entry = Table::new();
        entry.insert("delay".into(), Value::Integer(*d));
        entry.insert("member".into(), Value::String(m.name.clone()));
        entry.insert("least_r2".into(), Value::Float(m.worst()));
        entry.insert("settings".into(), Value::Table(settings.clone()));
        let mut wrap = Table::new();
        wrap.insert("delay".into(), Value::Array(vec![Value::Table(entry)]));
        text.push('\n');
        text.push_str(&toml::to_string(&wrap)?);
    }
    Ok((df, Ok(text)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rule() -> ChoiceDecl {
        ChoiceDecl {
            memory: "feedback".into(),
            target: "in_flight".into(),
            min_r2: 0.95,
            by: "size".into(),
        }
    }

    fn member(name: &str, size: i64, r2: &[f64]) -> Member {
        Member {
            name: name.into(),
            point: vec![
                ("leaking_rate".into(), Value::Float(1.0)),
                ("size".into(), Value::Integer(size)),
            ],
            least_r2: r2.iter().enumerate().map(|(i, r)| (i as i64 + 1, *r)).collect(),
        }
    }

    const D: [i64; 3] = [1, 2, 3];

    #[test]
    fn the_smallest_reservoir_that_recovers_every_force_at_every_delay_is_chosen() {
        let m = [
            member("a", 200, &[0.99, 0.99, 0.99]),
            member("b", 20, &[0.99, 0.97, 0.94]), // fails at d = 3
            member("c", 50, &[0.99, 0.96, 0.95]),
            member("d", 50, &[0.99, 0.98, 0.97]), // the same size, a higher least R²
            member("e", 100, &[1.0, 1.0, 1.0]),
        ];
        assert_eq!(choose(&m, &D, &rule()), Some(3));
        // A member probed at fewer delays than the rule reads does not qualify.
        let short = [member("f", 10, &[0.99, 0.99])];
        assert_eq!(choose(&short, &D, &rule()), None);
        // An undefined R² does not pass, at any delay.
        let undefined = [
            member("n", 10, &[0.99, f64::NAN, 0.99]),
            member("m", 20, &[0.96, 0.96, 0.96]),
        ];
        assert_eq!(choose(&undefined, &D, &rule()), Some(1));
        assert!(undefined[0].worst().is_nan());
        // Exact ties go to the first declared.
        let tie = [
            member("g", 50, &[0.97, 0.97, 0.97]),
            member("h", 50, &[0.97, 0.97, 0.97]),
        ];
        assert_eq!(choose(&tie, &D, &rule()), Some(0));
    }

    #[test]
    fn the_choice_is_written_for_adoption_with_the_same_settings_at_every_delay() {
        let m = [member("x", 20, &[0.9, 0.9, 0.9]), member("y", 100, &[0.96, 0.97, 0.99])];
        let (df, text) = write(&m, &D, &rule(), "full").unwrap();
        let text = text.unwrap();
        assert_eq!(df.height(), 2);
        let chosen: Vec<Option<bool>> = df.column("chosen").unwrap().bool().unwrap().iter().collect();
        assert_eq!(chosen, [Some(false), Some(true)]);
        let dir = std::env::temp_dir().join(format!("probe-choice-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("best_per_delay.toml");
        std::fs::write(&path, &text).unwrap();
        let s = crate::experiment::Searched::read(&path).unwrap();
        assert_eq!(s.by_delay.keys().copied().collect::<Vec<_>>(), [1, 2, 3]);
        for t in s.by_delay.values() {
            assert_eq!(t["memory.size"], Value::Integer(100));
            assert_eq!(t["memory.leaking_rate"], Value::Float(1.0));
        }
        let none = [member("x", 20, &[0.9, 0.9, 0.9])];
        let e = write(&none, &D, &rule(), "full").unwrap().1.unwrap_err();
        assert!(e.contains("chooses nothing") && e.contains("0.95"), "{e}");
    }
}
