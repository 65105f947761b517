//! The decoupling experiment's table (issue 39, `experiments/probe-chosen.toml`): is
//! the echo state memory what fails behind a delay, or fitted Q iteration on its
//! features? For each learner on the reservoir chosen by probe and each delay: its
//! held-out mean with an interval, augmented-state NFQ's under the working reading
//! and the paired difference to it (the learners run on its seeds, so seed index s
//! pairs with its cell s), the default feedback reservoir's (`esfq-action-feedback`,
//! its own seeds: a difference of independent samples), and the chosen reservoir's
//! memory: its total memory capacity and the least R² of decoding the forces in
//! flight that the choice read. The other learners' numbers are working-reading's
//! committed per-seed table at the same profile, read, not recomputed.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use esfq::learner::RunRecord;
use esfq::plant::Dynamics;
use polars::prelude::*;

use crate::ablation::MEASURE;
use crate::experiment::Cell;
use crate::stats::intervals::{difference_ci, mean_ci, paired_ci};
use crate::stats::mean;

/// The target whose per-seed table holds the learners compared with.
pub const READS: &str = "working-reading";
/// The learner whose seeds the chosen reservoir's learners run on.
pub const JUDGE: &str = "nfq-augmented";
/// The thesis-side reference: the default feedback reservoir.
pub const DEFAULT_FEEDBACK: &str = "esfq-action-feedback";

/// (learner, delay) → seed index → the measure.
type BySeed = BTreeMap<(String, i64), BTreeMap<i64, f64>>;

fn by_seed(per_seed: &DataFrame) -> Result<BySeed> {
    let mut out: BySeed = BTreeMap::new();
    for ((l, d, s), v) in crate::ablation::by_seed(per_seed)? {
        out.entry((l, d)).or_default().insert(s, v);
    }
    Ok(out)
}

/// The table from this experiment's per-seed table, working-reading's, and each
/// (learner, delay)'s memory measurements.
pub fn table(ours: &DataFrame, working: &DataFrame, memory: &BTreeMap<(String, i64), (f64, f64)>) -> Result<DataFrame> {
    let (ours, working) = (by_seed(ours)?, by_seed(working)?);
    let mut cols: BTreeMap<&str, Vec<f64>> = BTreeMap::new();
    let (mut learner, mut delay, mut seeds, mut pairs) = (vec![], vec![], vec![], vec![]);
    let nan = (f64::NAN, f64::NAN);
    for ((l, d), values) in &ours {
        let v: Vec<f64> = values.values().copied().collect();
        let what = format!("decoupling/{l}/{d}");
        let (lo, hi) = mean_ci(&v, &what);
        let judge = working.get(&(JUDGE.to_string(), *d));
        let paired: Vec<f64> = judge
            .map(|j| values.iter().filter_map(|(s, x)| j.get(s).map(|y| x - y)).collect())
            .unwrap_or_default();
        let (plo, phi) = if paired.len() >= 2 {
            paired_ci(&paired, &format!("{what}/paired"))
        } else {
            nan
        };
        let feedback: Vec<f64> = working
            .get(&(DEFAULT_FEEDBACK.to_string(), *d))
            .map(|f| f.values().copied().collect())
            .unwrap_or_default();
        let (flo, fhi) = if feedback.len() >= 2 {
            difference_ci(&v, &feedback, &format!("{what}/feedback"))
        } else {
            nan
        };
        let j: Vec<f64> = judge.map(|j| j.values().copied().collect()).unwrap_or_default();
        let (mc, r2) = memory.get(&(l.clone(), *d)).copied().unwrap_or(nan);
        learner.push(l.clone());
        delay.push(*d);
        seeds.push(v.len() as i64);
        pairs.push(paired.len() as i64);
        for (name, x) in [
            ("held_out_mean_pct", mean(&v)),
            ("ci95_low", lo),
            ("ci95_high", hi),
            ("nfq_augmented_mean_pct", if j.is_empty() { f64::NAN } else { mean(&j) }),
            (
                "difference_to_nfq_augmented",
                if paired.is_empty() { f64::NAN } else { mean(&paired) },
            ),
            ("difference_ci95_low", plo),
            ("difference_ci95_high", phi),
            (
                "default_feedback_mean_pct",
                if feedback.is_empty() { f64::NAN } else { mean(&feedback) },
            ),
            (
                "difference_to_default_feedback",
                if feedback.is_empty() {
                    f64::NAN
                } else {
                    mean(&v) - mean(&feedback)
                },
            ),
            ("feedback_difference_ci95_low", flo),
            ("feedback_difference_ci95_high", fhi),
            ("memory_capacity", mc),
            ("in_flight_least_r2", r2),
        ] {
            cols.entry(name).or_default().push(x);
        }
    }
    let mut columns = vec![
        Column::new("learner".into(), learner),
        Column::new("delay".into(), delay),
        Column::new("seeds".into(), seeds),
        Column::new("pairs".into(), pairs),
    ];
    // In a reader's order, not the map's.
    for name in [
        "held_out_mean_pct",
        "ci95_low",
        "ci95_high",
        "nfq_augmented_mean_pct",
        "difference_to_nfq_augmented",
        "difference_ci95_low",
        "difference_ci95_high",
        "default_feedback_mean_pct",
        "difference_to_default_feedback",
        "feedback_difference_ci95_low",
        "feedback_difference_ci95_high",
        "memory_capacity",
        "in_flight_least_r2",
    ] {
        columns.push(Column::new(name.into(), cols.remove(name).unwrap_or_default()));
    }
    Ok(DataFrame::new_infer_height(columns)?)
}

/// The mean memory capacity of the reservoirs the cells of each (learner, delay) ran
/// (each drawn from its cell's seed, measured with that seed's input sequence, as the
/// screen measures a run's reservoir), and the least in-flight R² the choice read.
fn memory(cells: &[(Cell, RunRecord)], least_r2: f64) -> Result<BTreeMap<(String, i64), (f64, f64)>> {
    let mut sums: BTreeMap<(String, i64), (f64, usize)> = BTreeMap::new();
    for (c, _) in cells {
        // The reservoir the run drew (the library's own construction, draws and all).
        let memory = esfq::memory::Memory::new(
            &c.config.memory,
            c.config.plant.state_dim(),
            c.config.delay,
            0.0,
            c.config.seed,
        )?;
        let Some(r) = memory.reservoir() else {
            continue;
        };
        let capacity = esfq::capacity::CapacityConfig {
            seed: c.config.seed,
            ..esfq::capacity::CapacityConfig::default()
        };
        let mc = esfq::capacity::memory_capacity(r, &capacity)?.total();
        let e = sums
            .entry((c.identity.learner.clone(), c.identity.delay as i64))
            .or_insert((0.0, 0));
        *e = (e.0 + mc, e.1 + 1);
    }
    Ok(sums
        .into_iter()
        .map(|(at, (sum, n))| (at, (sum / n as f64, least_r2)))
        .collect())
}

/// The least in-flight R² the adopted choice of `profile` records (what the learners
/// read: `experiments/searched/probe-choice-<profile>.toml`).
fn adopted_least_r2(exp_dir: &Path, profile: &str) -> Result<f64> {
    let path = exp_dir.join("searched").join(format!("probe-choice-{profile}.toml"));
    let text = std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    let t: toml::Table = toml::from_str(&text).with_context(|| path.display().to_string())?;
    Ok(t.get("delay")
        .and_then(|d| d.as_array())
        .and_then(|d| d.first())
        .and_then(|e| e.get("least_r2"))
        .and_then(toml::Value::as_float)
        .unwrap_or(f64::NAN))
}

/// Build and write `decoupling` into `dir` (results/probe-chosen/PROFILE).
pub fn write(
    dir: &Path,
    exp_dir: &Path,
    profile: &str,
    cells: &[(Cell, RunRecord)],
    per_seed: &DataFrame,
) -> Result<Vec<PathBuf>> {
    let results = dir
        .parent()
        .and_then(Path::parent)
        .context("results/<target>/PROFILE has no results dir")?;
    let working = crate::figures::read_table(&results.join(READS).join(profile), "per_seed").with_context(|| {
        format!("the decoupling table reads {READS}'s per_seed (profile {profile}): reproduce {READS} first")
    })?;
    let mut t = table(per_seed, &working, &memory(cells, adopted_least_r2(exp_dir, profile)?)?)?;
    crate::aggregate::write(dir, "decoupling", &mut t)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn per_seed(rows: &[(&str, i64, i64, f64)]) -> DataFrame {
        df!(
            "learner" => rows.iter().map(|r| r.0).collect::<Vec<_>>(),
            "delay" => rows.iter().map(|r| r.1).collect::<Vec<_>>(),
            "seed" => rows.iter().map(|r| r.2).collect::<Vec<_>>(),
            MEASURE => rows.iter().map(|r| r.3).collect::<Vec<_>>(),
        )
        .unwrap()
    }

    #[test]
    fn the_chosen_reservoirs_learners_pair_with_augmented_state_nfq_seed_by_seed() {
        let ours = per_seed(&[
            ("esfq-probe-chosen", 2, 0, 60.0),
            ("esfq-probe-chosen", 2, 1, 80.0),
            ("esfq-probe-chosen", 2, 2, 70.0),
        ]);
        let working = per_seed(&[
            (JUDGE, 2, 0, 90.0),
            (JUDGE, 2, 1, 85.0),
            (JUDGE, 2, 2, 95.0),
            (JUDGE, 2, 3, 10.0), // no partner: in the judge's mean, not in a pair
            (DEFAULT_FEEDBACK, 2, 7, 20.0),
            (DEFAULT_FEEDBACK, 2, 8, 40.0),
        ]);
        let mut memory = BTreeMap::new();
        memory.insert(("esfq-probe-chosen".to_string(), 2), (12.5, 0.97));
        let t = table(&ours, &working, &memory).unwrap();
        let f = |c: &str| t.column(c).unwrap().f64().unwrap().get(0).unwrap();
        assert_eq!(t.column("pairs").unwrap().i64().unwrap().get(0), Some(3));
        assert!((f("held_out_mean_pct") - 70.0).abs() < 1e-9);
        assert!((f("nfq_augmented_mean_pct") - 70.0).abs() < 1e-9);
        // Pairs: −30, −5, −25.
        assert!((f("difference_to_nfq_augmented") + 20.0).abs() < 1e-9);
        assert!(f("difference_ci95_low") < -20.0 && f("difference_ci95_high") > -20.0);
        assert!((f("difference_to_default_feedback") - 40.0).abs() < 1e-9);
        assert_eq!((f("memory_capacity"), f("in_flight_least_r2")), (12.5, 0.97));
    }
}
