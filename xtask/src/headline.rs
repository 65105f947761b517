//! The first page's numbers (issue 40): the held-out means of the learners that carry
//! the thesis' question, with their intervals and best seed, at d = 0–10, under the
//! reading the write-up answers with and under the literal one; and beside them what
//! bounds them (ceiling, oracle, floor). Read from the two readings' committed tables,
//! never recomputed, so that the first page and the sections below cannot disagree.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use polars::prelude::*;
use polars_lazy::prelude::*;

/// The target whose tables the first page answers with: the declared working reading
/// (`experiments/working-reading.toml`, issue 38), the reading whose factors a rule that
/// survives multiplicity let in. The second reading stays beside it in its section.
pub const READING: &str = "working-reading";
/// The literal reading's tables: fig 5.8's (held-out means) and fig 5.7's bounds.
pub const LITERAL: &str = "fig5.8";
/// The learners the first page shows: the thesis' ESFQ (defaults, and washout 1), ESFQ
/// with the chosen force fed back (ours: the reservoir state alone at the readout, and
/// with the plant state beside it), delay-line NFQ (the thesis' baseline) and
/// augmented-state NFQ (told d and the forces in flight).
pub const LEARNERS: [&str; 6] = [
    "esfq",
    "esfq-washout-1",
    "esfq-action-feedback",
    "esfq-extended-action-feedback",
    "nfq-delay-line",
    "nfq-augmented",
];
/// The delays where something happens: from d = 10 on no learner is above its floor.
pub const MAX_DELAY: i64 = 10;

/// The `reading` column's two values: the reading the write-up answers with
/// ([`READING`], named in the `source` column) and the literal one.
pub const ANSWER: &str = "answer";
pub const LITERAL_READING: &str = "literal";

/// Writes `headline` (reading, source, learner, delay: held-out mean, interval, best
/// seed) and `headline_bounds` (reading, source, delay: ceiling, oracle, held-out
/// floor). `source` names the target a row was read from.
pub fn write(dir: &Path, profile: &str) -> Result<Vec<PathBuf>> {
    let results = dir
        .parent()
        .and_then(Path::parent)
        .context("results/headline/PROFILE has no results dir")?;
    let read = |target: &str, table: &str| {
        let from = results.join(target).join(profile);
        crate::figures::read_table(&from, table).with_context(|| {
            format!("the first page reads {target}'s {table} (profile {profile}): reproduce {target} first")
        })
    };
    let mut means = Vec::new();
    let mut bounds = Vec::new();
    for (reading, means_from, best_from) in [(ANSWER, READING, READING), (LITERAL_READING, LITERAL, "fig5.7")] {
        means.push(learners(
            (reading, means_from),
            read(means_from, "bootstrap_means")?,
            read(best_from, "max_goal_reach")?,
        )?);
        bounds.push(references(
            (reading, means_from),
            read(means_from, "upper_bound")?,
            read(means_from, "floors")?,
        )?);
    }
    let mut table = stacked(means)?;
    let mut limits = stacked(bounds)?;
    let mut written = crate::aggregate::write(dir, "headline", &mut table)?;
    written.extend(crate::aggregate::write(dir, "headline_bounds", &mut limits)?);
    Ok(written)
}

/// The readings' rows one below the other, in the order given.
fn stacked(parts: Vec<LazyFrame>) -> Result<DataFrame> {
    let mut out: Option<DataFrame> = None;
    for part in parts {
        let part = part.collect()?;
        match out.as_mut() {
            Some(o) => {
                o.vstack_mut(&part)?;
            }
            None => out = Some(part),
        }
    }
    out.context("no reading")
}

/// One reading's rows of [`LEARNERS`] at d ≤ [`MAX_DELAY`], in the order of [`LEARNERS`].
fn learners((reading, source): (&str, &str), means: DataFrame, best: DataFrame) -> Result<LazyFrame> {
    let order = Series::new("learner".into(), LEARNERS.to_vec());
    let rank = Series::new("rank".into(), (0..LEARNERS.len() as i64).collect::<Vec<_>>());
    let ranks = DataFrame::new(LEARNERS.len(), vec![order.into(), rank.into()])?.lazy();
    let best = best.lazy().select([
        col("learner"),
        col("delay"),
        col("max_held_out_best").alias("best_seed_held_out_pct"),
    ]);
    Ok(means
        .lazy()
        .filter(col("delay").lt_eq(lit(MAX_DELAY)))
        .join(
            ranks,
            [col("learner")],
            [col("learner")],
            JoinArgs::new(JoinType::Inner),
        )
        .join(
            best,
            [col("learner"), col("delay")],
            [col("learner"), col("delay")],
            JoinArgs::new(JoinType::Left),
        )
        .sort(["rank", "delay"], SortMultipleOptions::default())
        .select([
            lit(reading).alias("reading"),
            lit(source).alias("source"),
            col("learner"),
            col("delay"),
            col("seeds"),
            col("mean_held_out_best_pct").alias("held_out_mean_pct"),
            col("held_out_ci95_low").alias("ci95_low"),
            col("held_out_ci95_high").alias("ci95_high"),
            col("best_seed_held_out_pct"),
        ]))
}

/// One reading's ceiling, oracle and held-out floor at d ≤ [`MAX_DELAY`].
fn references((reading, source): (&str, &str), upper: DataFrame, floors: DataFrame) -> Result<LazyFrame> {
    let floors = floors.lazy().select([col("delay"), col("best_floor_held_out_pct")]);
    Ok(upper
        .lazy()
        .filter(col("delay").lt_eq(lit(MAX_DELAY)))
        .join(floors, [col("delay")], [col("delay")], JoinArgs::new(JoinType::Left))
        .sort(["delay"], SortMultipleOptions::default())
        .select([
            lit(reading).alias("reading"),
            lit(source).alias("source"),
            col("delay"),
            col("reachable_pct"),
            col("oracle_beam_pct"),
            col("best_floor_held_out_pct").alias("floor_held_out_pct"),
        ]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_headline_learners_up_to_d_10_in_their_order_with_their_best_seed() {
        let means = df!(
            "learner" => ["nfq-augmented", "esfq", "nfq-memoryless", "esfq", "esfq"],
            "delay" => [1i64, 1, 1, 0, 11],
            "seeds" => [10i64, 10, 10, 10, 10],
            "mean_held_out_best_pct" => [90.0, 5.0, 3.0, 60.0, 1.0],
            "held_out_ci95_low" => [85.0, 4.0, 2.0, 40.0, 0.5],
            "held_out_ci95_high" => [95.0, 6.0, 4.0, 80.0, 1.5],
        )
        .unwrap();
        let best = df!(
            "learner" => ["nfq-augmented", "esfq", "esfq"],
            "delay" => [1i64, 1, 0],
            "max_held_out_best" => [99.0, 9.0, 95.0],
        )
        .unwrap();
        let t = learners(("answer", "second-reading"), means, best)
            .unwrap()
            .collect()
            .unwrap();
        let learner: Vec<&str> = t.column("learner").unwrap().str().unwrap().iter().flatten().collect();
        let delay: Vec<i64> = t.column("delay").unwrap().i64().unwrap().iter().flatten().collect();
        let best: Vec<f64> = t
            .column("best_seed_held_out_pct")
            .unwrap()
            .f64()
            .unwrap()
            .into_no_null_iter()
            .collect();
        assert_eq!(learner, ["esfq", "esfq", "nfq-augmented"]);
        assert_eq!(delay, [0, 1, 1]);
        assert_eq!(best, [95.0, 9.0, 99.0]);
        let reading = t.column("reading").unwrap().str().unwrap().get(0);
        assert_eq!(reading, Some("answer"));
    }

    #[test]
    fn the_bounds_carry_the_held_out_floor_of_each_delay() {
        let upper = df!(
            "delay" => [0i64, 5, 12],
            "plant" => ["cartpole", "cartpole", "cartpole"],
            "reachable_pct" => [100.0, 98.0, 20.0],
            "oracle_beam_pct" => [100.0, 50.0, 5.0],
        )
        .unwrap();
        let floors = df!("delay" => [5i64, 0, 12], "best_floor_held_out_pct" => [3.0, 4.0, 2.0]).unwrap();
        let t = references(("literal", "fig5.8"), upper, floors)
            .unwrap()
            .collect()
            .unwrap();
        let floor: Vec<f64> = t
            .column("floor_held_out_pct")
            .unwrap()
            .f64()
            .unwrap()
            .iter()
            .flatten()
            .collect();
        assert_eq!(floor, [4.0, 3.0]);
        assert_eq!(t.height(), 2);
    }
}
