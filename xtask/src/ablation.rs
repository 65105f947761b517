//! The ablation of the second reading (issue 38, `experiments/ablation.toml`): for each
//! arm, learner and delay, the held-out mean of the best episodes' policies with its
//! interval, the arm's floor, and the difference to the second reading; and the
//! per-seed pairs the working reading's rule reads (`crate::paper::working`).
//!
//! Two arms come from other targets' committed tables, not from cells of their own:
//! the literal reading (fig 5.7's `per_seed` and `floors`) and the second reading
//! (second-reading's). The computed arms draw the second reading's run seeds
//! (`seeds_from`), so their difference to it is paired by seed index; the literal
//! reading's seeds are its own, so its difference is one of independent samples.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use esfq::learner::RunRecord;
use polars::prelude::*;

use crate::experiment::{Cell, Experiment, FactorMember};
use crate::stats::intervals::{difference_ci, mean_ci, paired_ci};
use crate::stats::mean;

/// The arm read from fig 5.7's tables.
pub const LITERAL: &str = "literal";
/// The arm read from second-reading's tables.
pub const SECOND: &str = "second";
/// The per-seed column every arm is judged on: the best episode's policy on the
/// held-out starts (the working reading's rule reads it too).
pub const MEASURE: &str = "held_out_best_pct";

/// (learner, delay, seed index) → the measure.
pub(crate) type BySeed = BTreeMap<(String, i64, i64), f64>;

/// One reading's per-seed table and its floors.
pub struct Reading<'a> {
    pub per_seed: &'a DataFrame,
    pub floors: &'a DataFrame,
}

/// What the tables are built from.
pub struct Inputs<'a> {
    /// The ablation's own `per_seed` (learners named `<learner>+<arm>`).
    pub arms: &'a DataFrame,
    pub members: &'a [FactorMember],
    /// (arm, delay) → the best floor on the held-out starts, for the computed arms.
    pub arm_floors: &'a BTreeMap<(String, i64), f64>,
    pub literal: Reading<'a>,
    pub second: Reading<'a>,
}

pub(crate) fn by_seed(per_seed: &DataFrame) -> Result<BySeed> {
    let learner = per_seed.column("learner")?.str()?.clone();
    let delay = per_seed.column("delay")?.i64()?.clone();
    let seed = per_seed.column("seed")?.i64()?.clone();
    let value = per_seed.column(MEASURE)?.f64()?.clone();
    let mut out = BTreeMap::new();
    for i in 0..per_seed.height() {
        if let (Some(l), Some(d), Some(s), Some(v)) = (learner.get(i), delay.get(i), seed.get(i), value.get(i)) {
            out.insert((l.to_string(), d, s), v);
        }
    }
    Ok(out)
}

/// delay → best floor on the held-out starts.
fn floors_by_delay(floors: &DataFrame) -> Result<BTreeMap<i64, f64>> {
    let delay = floors.column("delay")?.i64()?.clone();
    let best = floors.column("best_floor_held_out_pct")?.f64()?.clone();
    Ok((0..floors.height())
        .filter_map(|i| Some((delay.get(i)?, best.get(i)?)))
        .collect())
}

/// The values of `learner` at `delay`, by seed index.
fn at(values: &BySeed, learner: &str, delay: i64) -> BTreeMap<i64, f64> {
    values
        .range((learner.to_string(), delay, i64::MIN)..=(learner.to_string(), delay, i64::MAX))
        .map(|((_, _, s), v)| (*s, *v))
        .collect()
}

/// Column builders of the `ablation` table.
#[derive(Default)]
struct Rows {
    arm: Vec<String>,
    learner: Vec<String>,
    delay: Vec<i64>,
    seeds: Vec<i64>,
    mean: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    floor: Vec<Option<f64>>,
    diff: Vec<Option<f64>>,
    diff_lo: Vec<Option<f64>>,
    diff_hi: Vec<Option<f64>>,
    paired: Vec<bool>,
}

/// Column builders of the `ablation_pairs` table.
#[derive(Default)]
struct Pairs {
    arm: Vec<String>,
    learner: Vec<String>,
    delay: Vec<i64>,
    seed: Vec<i64>,
    arm_pct: Vec<f64>,
    second_pct: Vec<f64>,
}

/// The `ablation` table (one row per arm, learner and delay, arms in declaration
/// order between the literal and the second reading) and `ablation_pairs` (each
/// computed arm's per-seed value beside the second reading's of the same seed index).
pub fn tables(inp: &Inputs) -> Result<(DataFrame, DataFrame)> {
    let arms = by_seed(inp.arms)?;
    let (literal, second) = (by_seed(inp.literal.per_seed)?, by_seed(inp.second.per_seed)?);
    let (literal_floor, second_floor) = (
        floors_by_delay(inp.literal.floors)?,
        floors_by_delay(inp.second.floors)?,
    );
    let mut learners: Vec<&str> = Vec::new();
    let mut arm_names: Vec<&str> = Vec::new();
    // The learners and arms this profile ran (a profile may run a subset).
    let ran = |member: &str| arms.keys().any(|k| k.0 == member);
    for m in inp.members.iter().filter(|m| ran(&m.member)) {
        if !learners.contains(&m.learner.as_str()) {
            learners.push(&m.learner);
        }
        if !arm_names.contains(&m.factor.as_str()) {
            arm_names.push(&m.factor);
        }
    }
    let mut delays: Vec<i64> = arms.keys().map(|k| k.1).collect();
    delays.sort_unstable();
    delays.dedup();
    let (mut rows, mut pairs) = (Rows::default(), Pairs::default());
    for &learner in &learners {
        for &d in &delays {
            let base = at(&second, learner, d);
            let mut push = |arm: &str, v: &BTreeMap<i64, f64>, floor: Option<f64>, paired: bool| {
                if v.is_empty() {
                    return;
                }
                let values: Vec<f64> = v.values().copied().collect();
                let (lo, hi) = mean_ci(&values, &format!("ablation/{arm}/{learner}/{d}"));
                let what = format!("ablation/{arm}-second/{learner}/{d}");
                let (diff, dlo, dhi) = match (arm == SECOND, paired, base.is_empty()) {
                    (true, _, _) | (_, _, true) => (None, None, None),
                    (false, true, false) => {
                        let d: Vec<f64> = v.iter().filter_map(|(s, x)| base.get(s).map(|b| x - b)).collect();
                        let (lo, hi) = paired_ci(&d, &what);
                        (Some(mean(&d)), Some(lo), Some(hi))
                    }
                    (false, false, false) => {
                        let b: Vec<f64> = base.values().copied().collect();
                        let (lo, hi) = difference_ci(&values, &b, &what);
                        (Some(mean(&values) - mean(&b)), Some(lo), Some(hi))
                    }
                };
                rows.arm.push(arm.to_string());
                rows.learner.push(learner.to_string());
                rows.delay.push(d);
                rows.seeds.push(values.len() as i64);
                rows.mean.push(mean(&values));
                rows.lo.push(lo);
                rows.hi.push(hi);
                rows.floor.push(floor);
                rows.diff.push(diff);
                rows.diff_lo.push(dlo);
                rows.diff_hi.push(dhi);
                rows.paired.push(paired);
            };
            push(
                LITERAL,
                &at(&literal, learner, d),
                literal_floor.get(&d).copied(),
                false,
            );
            for &arm in &arm_names {
                let member = format!("{learner}+{arm}");
                let v = at(&arms, &member, d);
                let floor = inp.arm_floors.get(&(arm.to_string(), d)).copied();
                push(arm, &v, floor, true);
                for (s, x) in &v {
                    let Some(b) = base.get(s) else { continue };
                    pairs.arm.push(arm.to_string());
                    pairs.learner.push(learner.to_string());
                    pairs.delay.push(d);
                    pairs.seed.push(*s);
                    pairs.arm_pct.push(*x);
                    pairs.second_pct.push(*b);
                }
            }
            push(SECOND, &base, second_floor.get(&d).copied(), true);
        }
    }
    if rows.arm.is_empty() {
        bail!("the ablation has no held-out values to tabulate (do its cells carry test.held_out?)");
    }
    let difference: Vec<f64> = pairs
        .arm_pct
        .iter()
        .zip(&pairs.second_pct)
        .map(|(a, b)| a - b)
        .collect();
    let table = df!(
        "arm" => rows.arm, "learner" => rows.learner, "delay" => rows.delay, "seeds" => rows.seeds,
        "held_out_mean_pct" => rows.mean, "ci95_low" => rows.lo, "ci95_high" => rows.hi,
        "floor_held_out_pct" => rows.floor,
        "difference_to_second_pct" => rows.diff, "difference_ci95_low" => rows.diff_lo,
        "difference_ci95_high" => rows.diff_hi, "paired" => rows.paired,
    )?;
    let pairs = df!(
        "arm" => pairs.arm, "learner" => pairs.learner, "delay" => pairs.delay, "seed" => pairs.seed,
        "arm_pct" => pairs.arm_pct, "second_pct" => pairs.second_pct, "difference_pct" => difference,
    )?;
    Ok((table, pairs))
}

/// Build and write `ablation` and `ablation_pairs` into `dir` (results/ablation/PROFILE)
/// from the ablation's cells and the same profile's tables of [`READS`].
pub fn write(
    dir: &Path,
    profile: &str,
    cells: &[(Cell, RunRecord)],
    per_seed: &DataFrame,
    experiments: &[&Experiment],
) -> Result<Vec<PathBuf>> {
    let members: Vec<FactorMember> = experiments
        .iter()
        .flat_map(|e| e.factor_members().iter().cloned())
        .collect();
    // Each arm's floors from one of its cells per delay: its own queue reading.
    let mut arm_floors = BTreeMap::new();
    // Members come learner by learner, so each arm recurs: one floor per arm.
    let arms: std::collections::BTreeSet<&str> = members.iter().map(|m| m.factor.as_str()).collect();
    for arm in arms {
        let mut one_per_delay: BTreeMap<usize, (Cell, RunRecord)> = BTreeMap::new();
        for (c, r) in cells {
            if members
                .iter()
                .any(|m| m.factor == arm && m.member == c.identity.learner)
            {
                one_per_delay
                    .entry(c.identity.delay)
                    .or_insert_with(|| (c.clone(), r.clone()));
            }
        }
        let sample: Vec<(Cell, RunRecord)> = one_per_delay.into_values().collect();
        let f = crate::aggregate::floors(&sample)?;
        for (d, best) in floors_by_delay(&f)? {
            arm_floors.insert((arm.to_string(), d), best);
        }
    }
    let results = dir
        .parent()
        .and_then(Path::parent)
        .context("results/ablation/PROFILE has no results dir")?;
    let read = |target: &str, table: &str| {
        let from = results.join(target).join(profile);
        crate::figures::read_table(&from, table).with_context(|| {
            format!("the ablation reads {target}'s {table} (profile {profile}): reproduce {target} first")
        })
    };
    let (lp, lf) = (read("fig5.7", "per_seed")?, read("fig5.7", "floors")?);
    let (sp, sf) = (read("second-reading", "per_seed")?, read("second-reading", "floors")?);
    let (mut table, mut pairs) = tables(&Inputs {
        arms: per_seed,
        members: &members,
        arm_floors: &arm_floors,
        literal: Reading {
            per_seed: &lp,
            floors: &lf,
        },
        second: Reading {
            per_seed: &sp,
            floors: &sf,
        },
    })?;
    let mut written = crate::aggregate::write(dir, "ablation", &mut table)?;
    written.extend(crate::aggregate::write(dir, "ablation_pairs", &mut pairs)?);
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn per_seed(rows: &[(&str, i64, i64, f64)]) -> DataFrame {
        df!(
            "learner" => rows.iter().map(|r| r.0).collect::<Vec<_>>(),
            "delay" => rows.iter().map(|r| r.1).collect::<Vec<_>>(),
            "seed" => rows.iter().map(|r| r.2).collect::<Vec<_>>(),
            "held_out_best_pct" => rows.iter().map(|r| r.3).collect::<Vec<_>>(),
        )
        .unwrap()
    }

    fn floors(best: f64) -> DataFrame {
        df!("delay" => [1i64], "best_floor_held_out_pct" => [best]).unwrap()
    }

    /// Arms pair with the second reading by seed index (the differences per seed are
    /// in the pairs table), the literal reading does not; every arm carries its own floor.
    #[test]
    fn arms_are_paired_with_the_second_reading_by_seed_and_the_literal_one_is_not() {
        let arms = per_seed(&[("nfq+a", 1, 0, 50.0), ("nfq+a", 1, 1, 70.0), ("nfq+a", 1, 2, 60.0)]);
        let literal = per_seed(&[("nfq", 1, 0, 10.0), ("nfq", 1, 1, 30.0), ("nfq", 1, 2, 20.0)]);
        let second = per_seed(&[("nfq", 1, 0, 90.0), ("nfq", 1, 1, 80.0), ("nfq", 1, 2, 100.0)]);
        let members = [FactorMember {
            member: "nfq+a".into(),
            learner: "nfq".into(),
            factor: "a".into(),
        }];
        let arm_floors = BTreeMap::from([(("a".to_string(), 1), 4.0)]);
        let (lf, sf) = (floors(2.0), floors(4.0));
        let (table, pairs) = tables(&Inputs {
            arms: &arms,
            members: &members,
            arm_floors: &arm_floors,
            literal: Reading {
                per_seed: &literal,
                floors: &lf,
            },
            second: Reading {
                per_seed: &second,
                floors: &sf,
            },
        })
        .unwrap();
        let s = table.column("arm").unwrap().str().unwrap().clone();
        let arm: Vec<&str> = (0..s.len()).map(|i| s.get(i).unwrap()).collect();
        assert_eq!(arm, ["literal", "a", "second"]);
        let f64s = |c: &str| -> Vec<Option<f64>> {
            let v = table.column(c).unwrap().f64().unwrap().clone();
            (0..v.len()).map(|i| v.get(i)).collect()
        };
        assert_eq!(f64s("held_out_mean_pct"), [Some(20.0), Some(60.0), Some(90.0)]);
        assert_eq!(f64s("floor_held_out_pct"), [Some(2.0), Some(4.0), Some(4.0)]);
        assert_eq!(f64s("difference_to_second_pct"), [Some(-70.0), Some(-30.0), None]);
        let (lo, hi) = (f64s("difference_ci95_low"), f64s("difference_ci95_high"));
        for (i, m) in [(0, -70.0), (1, -30.0)] {
            assert!(lo[i].unwrap() < m && m < hi[i].unwrap(), "{lo:?} {hi:?}");
        }
        assert_eq!((lo[2], hi[2]), (None, None));
        let d = pairs.column("difference_pct").unwrap().f64().unwrap().clone();
        let d: Vec<f64> = (0..d.len()).map(|i| d.get(i).unwrap()).collect();
        assert_eq!(d, [-40.0, -10.0, -40.0]);
    }
}
