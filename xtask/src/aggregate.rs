//! Aggregation with polars: cached cell records → tidy tables per target, written as
//! CSV and Parquet under `results/<target>/<profile>/`, rows in a stable order.
//!
//! polars runs on one thread (`POLARS_MAX_THREADS=1`, set in `main`), so every
//! floating-point reduction happens in row order and the tables are bitwise the same
//! on any machine and for any `--jobs`.

use std::path::{Path, PathBuf};

use anyhow::Result;
use polars::prelude::*;
use polars_io::prelude::*;
use polars_lazy::prelude::*;

use esfq::learner::RunRecord;

use crate::cache::write_atomic;
use crate::experiment::{Cell, Experiment, MatrixDecl, ParameterDecl};
use crate::targets::Table;

mod bounds;
mod grid;
mod reservoir;
mod traces;

pub use bounds::{floors, upper_bound};
pub use grid::grid_choice;
pub use reservoir::{matrices, search_space};
pub use traces::{trace_ends, traces};

/// The episode number by which fig 5.10 asks for 80 % (thesis: 120 episodes).
pub const EPISODES_TO_80_WITHIN: i64 = 120;
/// The goal-reach threshold of fig 5.10 [%].
pub const SUCCESS_PCT: f64 = 80.0;

/// One row per (cell, episode).
pub fn episodes_frame(cells: &[(Cell, RunRecord)]) -> Result<DataFrame> {
    let rows: usize = cells.iter().map(|(_, r)| r.episodes.len()).sum();
    let mut experiment = Vec::with_capacity(rows);
    let mut learner = Vec::with_capacity(rows);
    let mut delay = Vec::with_capacity(rows);
    let mut seed = Vec::with_capacity(rows);
    let mut key = Vec::with_capacity(rows);
    let mut episode = Vec::with_capacity(rows);
    let mut goal = Vec::with_capacity(rows);
    let mut failure = Vec::with_capacity(rows);
    let mut test_cost = Vec::with_capacity(rows);
    let mut test_length = Vec::with_capacity(rows);
    let mut train_length = Vec::with_capacity(rows);
    let mut train_outcome = Vec::with_capacity(rows);
    let mut patterns_added = Vec::with_capacity(rows);
    let mut batch_size = Vec::with_capacity(rows);
    let mut reservoir_size = Vec::with_capacity(rows);
    for (cell, record) in cells {
        let id = &cell.identity;
        let n = match &cell.config.memory {
            esfq::memory::MemoryConfig::Reservoir(p) => p.size as i64,
            _ => 0,
        };
        for e in &record.episodes {
            experiment.push(id.experiment.clone());
            learner.push(id.learner.clone());
            delay.push(id.delay as i64);
            seed.push(id.seed as i64);
            key.push(cell.key.clone());
            episode.push(e.episode as i64);
            goal.push(e.test.goal_reach_pct);
            failure.push(e.test.failure_pct);
            test_cost.push(e.test.mean_cost);
            test_length.push(e.test.mean_length);
            train_length.push(e.train_length as i64);
            train_outcome.push(
                serde_json::to_value(e.train_outcome)?
                    .as_str()
                    .unwrap_or_default()
                    .to_string(),
            );
            patterns_added.push(e.patterns_added as i64);
            batch_size.push(e.batch_size as i64);
            reservoir_size.push(n);
        }
    }
    let df = df!(
        "experiment" => experiment,
        "learner" => learner,
        "delay" => delay,
        "seed" => seed,
        "cell_key" => key,
        "episode" => episode,
        "goal_reach_pct" => goal,
        "failure_pct" => failure,
        "mean_test_cost" => test_cost,
        "mean_test_length" => test_length,
        "train_length" => train_length,
        "train_outcome" => train_outcome,
        "patterns_added" => patterns_added,
        "batch_size" => batch_size,
        "reservoir_size" => reservoir_size,
    )?;
    let df = with_reading_columns(df, cells)?;
    Ok(sorted(df.lazy(), &["experiment", "learner", "delay", "seed", "episode"]).collect()?)
}

/// The columns only some readings record, added only where some cell has them (so
/// the tables of every experiment under the literal reading keep their shape): under
/// a non-terminal goal the share of test runs that entered the goal and of test
/// cycles spent in it; with a second test set (`test.second`) its goal reach, failures
/// and, under a non-terminal goal, its goal time.
fn with_reading_columns(mut df: DataFrame, cells: &[(Cell, RunRecord)]) -> Result<DataFrame> {
    type Get = fn(&esfq::learner::EpisodeRecord) -> Option<f64>;
    let optional: [(&str, Get); 5] = [
        ("entered_goal_pct", |e| e.test.entered_goal_pct),
        ("goal_time_pct", |e| e.test.goal_time_pct),
        ("second_goal_reach_pct", |e| e.second_test.map(|t| t.goal_reach_pct)),
        ("second_failure_pct", |e| e.second_test.map(|t| t.failure_pct)),
        ("second_goal_time_pct", |e| e.second_test.and_then(|t| t.goal_time_pct)),
    ];
    for (name, get) in optional {
        let values: Vec<Option<f64>> = cells.iter().flat_map(|(_, r)| r.episodes.iter().map(get)).collect();
        if values.iter().any(Option::is_some) {
            df.with_column(Column::new(name.into(), values))?;
        }
    }
    Ok(df)
}

fn sorted(lf: LazyFrame, by: &[&str]) -> LazyFrame {
    let by: Vec<PlSmallStr> = by.iter().map(|s| PlSmallStr::from(*s)).collect();
    lf.sort(
        by,
        SortMultipleOptions::default()
            .with_maintain_order(true)
            .with_multithreaded(false),
    )
}

/// Per (learner, delay, seed): the statistics of one run.
pub fn per_seed(episodes: &DataFrame) -> Result<DataFrame> {
    let keys = ["experiment", "learner", "delay", "seed"];
    let goal = col("goal_reach_pct");
    let reached = goal
        .clone()
        .gt_eq(lit(SUCCESS_PCT))
        .and(col("episode").lt_eq(lit(EPISODES_TO_80_WITHIN)));
    let mut aggs = vec![
        goal.clone().max().alias("max_goal_reach_pct"),
        col("episode")
            .filter(goal.clone().eq(goal.clone().max()))
            .min()
            .alias("first_episode_at_max"),
        goal.clone()
            .sort_by([col("episode")], SortMultipleOptions::default())
            .last()
            .alias("final_goal_reach_pct"),
        goal.clone().mean().alias("mean_goal_reach_pct"),
        col("episode").filter(reached).min().alias("first_episode_80"),
        col("episode").max().alias("episodes"),
        col("batch_size").max().alias("final_batch_size"),
        col("cell_key").first().alias("cell_key"),
        col("reservoir_size").first().alias("reservoir_size"),
    ];
    // With a second test set (`test.second`, e.g. CLSquare's own test in
    // nfq-reference): its best over episodes, and its figure at the episode the first
    // test set picked (what the best episode's policy does on the other test).
    if episodes.column("second_goal_reach_pct").is_ok() {
        let second = col("second_goal_reach_pct");
        aggs.push(second.clone().max().alias("second_max_goal_reach_pct"));
        aggs.push(
            second
                .filter(goal.clone().eq(goal.clone().max()))
                .first()
                .alias("second_at_best_episode_pct"),
        );
    }
    let lf = episodes.clone().lazy().group_by_stable(keys.map(col)).agg(aggs);
    Ok(sorted(lf, &keys).collect()?)
}

/// One row per cell with a held-out evaluation (`test.held_out`): the episode whose
/// policy did best on the test set, that policy's and the final policy's goal reach on
/// the held-out starts.
pub fn held_out(cells: &[(Cell, RunRecord)]) -> Result<DataFrame> {
    let (mut experiment, mut learner, mut delay, mut seed) = (vec![], vec![], vec![], vec![]);
    let (mut episode, mut best, mut last) = (vec![], vec![], vec![]);
    for (cell, record) in cells {
        let Some(h) = &record.held_out else { continue };
        let id = &cell.identity;
        experiment.push(id.experiment.clone());
        learner.push(id.learner.clone());
        delay.push(id.delay as i64);
        seed.push(id.seed as i64);
        episode.push(h.best_episode as i64);
        best.push(h.best.goal_reach_pct);
        last.push(h.last.goal_reach_pct);
    }
    let mut df = df!(
        "experiment" => experiment, "learner" => learner, "delay" => delay, "seed" => seed,
        "best_episode" => episode, "held_out_best_pct" => best, "held_out_last_pct" => last,
    )?;
    // Where the runs judged their first policy at 80 % on the held-out starts
    // (`test.held_out.first_reaching`): its episode and held-out goal reach, null for a
    // run that never got there. Absent otherwise, so older tables keep their columns.
    let first: Vec<Option<&esfq::learner::FirstReaching>> = cells
        .iter()
        .filter_map(|(_, r)| r.held_out.as_ref())
        .map(|h| h.first_reaching.as_ref())
        .collect();
    let asked = cells.iter().filter(|(_, r)| r.held_out.is_some()).any(|(c, _)| {
        c.config
            .test
            .held_out
            .as_ref()
            .is_some_and(|h| h.first_reaching.is_some())
    });
    if asked {
        df.with_column(Column::new(
            "first_reaching_episode".into(),
            first.iter().map(|f| f.map(|f| f.episode as i64)).collect::<Vec<_>>(),
        ))?;
        df.with_column(Column::new(
            "first_reaching_held_out_pct".into(),
            first
                .iter()
                .map(|f| f.map(|f| f.held_out.goal_reach_pct))
                .collect::<Vec<_>>(),
        ))?;
    }
    Ok(df)
}

/// `per_seed` with the cells' held-out columns (null for cells without them).
pub fn with_held_out(per_seed: DataFrame, held_out: DataFrame) -> Result<DataFrame> {
    let keys = ["experiment", "learner", "delay", "seed"].map(col);
    let mut args = JoinArgs::new(JoinType::Left);
    args.maintain_order = MaintainOrderJoin::Left;
    Ok(per_seed
        .lazy()
        .join(held_out.lazy(), keys.clone(), keys, args)
        .collect()?)
}

/// Per (learner, delay): max, mean and std (ddof 1) over seeds of the max goal reach
/// (fig 5.7 and 5.8), and beside it what is not picked on the test set: the mean over
/// seeds of the final goal reach and of the mean over episodes, and the max and mean
/// over seeds of the best episode's policy on the held-out starts and the mean of the
/// final policy's there (null without them).
pub fn max_goal_reach(per_seed: &DataFrame) -> Result<DataFrame> {
    let keys = ["experiment", "learner", "delay"];
    let m = col("max_goal_reach_pct");
    let lf = per_seed.clone().lazy().group_by_stable(keys.map(col)).agg([
        len().alias("seeds"),
        m.clone().max().alias("max_over_seeds"),
        m.clone().mean().alias("mean_over_seeds"),
        m.clone().std(1).alias("std_over_seeds"),
        m.min().alias("min_over_seeds"),
        col("final_goal_reach_pct").mean().alias("mean_final_over_seeds"),
        col("mean_goal_reach_pct").mean().alias("mean_over_episodes_and_seeds"),
        col("held_out_best_pct").max().alias("max_held_out_best"),
        col("held_out_best_pct").mean().alias("mean_held_out_best"),
        col("held_out_last_pct").mean().alias("mean_held_out_last"),
        col("reservoir_size").first().alias("reservoir_size"),
    ]);
    Ok(sorted(lf, &keys).collect()?)
}

/// Per (learner, delay, episode): mean and std (ddof 1) over seeds (fig 5.9).
pub fn learning_curves(episodes: &DataFrame) -> Result<DataFrame> {
    let keys = ["experiment", "learner", "delay", "episode"];
    let g = col("goal_reach_pct");
    let mut aggs = vec![
        len().alias("seeds"),
        g.clone().mean().alias("mean_goal_reach_pct"),
        g.std(1).alias("std_goal_reach_pct"),
        col("batch_size").mean().alias("mean_batch_size"),
    ];
    // The reading columns, where the runs have them (`with_reading_columns`).
    for name in ["goal_time_pct", "second_goal_reach_pct", "second_goal_time_pct"] {
        if episodes.column(name).is_ok() {
            aggs.push(col(name).mean().alias(format!("mean_{name}")));
            aggs.push(col(name).std(1).alias(format!("std_{name}")));
        }
    }
    let lf = episodes.clone().lazy().group_by_stable(keys.map(col)).agg(aggs);
    Ok(sorted(lf, &keys).collect()?)
}

/// Per (learner, delay): how many seeds reach 80 % within 120 episodes, and when
/// (fig 5.10). Seeds that never do are counted, not dropped.
pub fn episodes_to_80(per_seed: &DataFrame) -> Result<DataFrame> {
    let keys = ["experiment", "learner", "delay"];
    let f = col("first_episode_80");
    let mut aggs = vec![
        len().alias("seeds"),
        f.clone().count().alias("seeds_reached"),
        f.clone().cast(DataType::Float64).mean().alias("mean_first_episode_80"),
        f.clone().min().alias("min_first_episode_80"),
        f.max().alias("max_first_episode_80"),
    ];
    // With the first 80 % policy judged on the held-out starts: the runs that reached
    // 80 % within the episodes fig 5.10 counts and whose policy then also holds 80 %
    // of the held-out starts.
    if per_seed.column("first_reaching_held_out_pct").is_ok() {
        let held = col("first_episode_80")
            .is_not_null()
            .and(col("first_reaching_held_out_pct").gt_eq(lit(SUCCESS_PCT)));
        aggs.push(held.cast(DataType::UInt32).sum().alias("seeds_reached_held_out"));
    }
    let lf = per_seed.clone().lazy().group_by_stable(keys.map(col)).agg(aggs);
    Ok(sorted(lf, &keys).collect()?)
}

/// Tables longer than this get no CSV mirror: the full profile's per-episode table
/// (≈ 360 000 rows) would be ≈ 35 MB of text per target, 20× its Parquet file.
pub const CSV_MAX_ROWS: usize = 50_000;

/// Write `df` as `<name>.parquet`, and as `<name>.csv` when it is at most
/// [`CSV_MAX_ROWS`] long.
pub fn write(dir: &Path, name: &str, df: &mut DataFrame) -> Result<Vec<PathBuf>> {
    let csv = dir.join(format!("{name}.csv"));
    let mut written = Vec::new();
    if df.height() <= CSV_MAX_ROWS {
        let mut bytes = Vec::new();
        CsvWriter::new(&mut bytes)
            .finish(df)
            .map_err(|e| anyhow::anyhow!("encoding {}: {e}", csv.display()))?;
        write_atomic(&csv, &bytes)?;
        written.push(csv);
    } else if csv.exists() {
        // A stale mirror from a smaller run would contradict the Parquet file.
        std::fs::remove_file(&csv).map_err(|e| anyhow::anyhow!("removing {}: {e}", csv.display()))?;
    }
    let pq = dir.join(format!("{name}.parquet"));
    let mut bytes = Vec::new();
    ParquetWriter::new(&mut bytes)
        .finish(df)
        .map_err(|e| anyhow::anyhow!("encoding {}: {e}", pq.display()))?;
    write_atomic(&pq, &bytes)?;
    written.push(pq);
    Ok(written)
}

/// A cell with its cached record.
type Run = (Cell, RunRecord);

/// Build and write every table `tables` asks for.
pub fn write_tables(
    dir: &Path,
    profile: &str,
    tables: &[Table],
    cells: &[(Cell, RunRecord)],
    experiments: &[&Experiment],
    cache: &crate::cache::Cache,
) -> Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    let any_grid = experiments.iter().any(|e| !e.grids().is_empty());
    let (seen, choice) = if any_grid {
        grid_choice(cells, experiments)?
    } else {
        (Vec::new(), None)
    };
    let cells = if any_grid { &seen[..] } else { cells };
    let needs_cells = tables.iter().any(|t| {
        !matches!(
            t,
            Table::Matrices
                | Table::SearchSpace
                | Table::Evaluations
                | Table::UpperBound
                | Table::Floors
                | Table::GridChoice
                | Table::MemoryCapacity
                | Table::Probes
        )
    });
    let (episodes, seeds) = if needs_cells {
        let e = episodes_frame(cells)?;
        let s = with_held_out(per_seed(&e)?, held_out(cells)?)?;
        (Some(e), Some(s))
    } else {
        (None, None)
    };
    for t in tables {
        match t {
            Table::Episodes => written.extend(write(dir, "episodes", &mut episodes.clone().expect("built"))?),
            Table::PerSeed => written.extend(write(dir, "per_seed", &mut seeds.clone().expect("built"))?),
            Table::MaxGoalReach => written.extend(write(
                dir,
                "max_goal_reach",
                &mut max_goal_reach(seeds.as_ref().expect("built"))?,
            )?),
            Table::LearningCurves => written.extend(write(
                dir,
                "learning_curves",
                &mut learning_curves(episodes.as_ref().expect("built"))?,
            )?),
            Table::EpisodesTo80 => written.extend(write(
                dir,
                "episodes_to_80",
                &mut episodes_to_80(seeds.as_ref().expect("built"))?,
            )?),
            Table::Traces => {
                written.extend(write(dir, "traces", &mut traces(cells)?)?);
                written.extend(write(dir, "trace_ends", &mut trace_ends(cells)?)?);
            }
            Table::SearchSpace => {
                let params: Vec<ParameterDecl> = experiments
                    .iter()
                    .flat_map(|e| e.parameters().iter().cloned())
                    .collect();
                written.extend(write(dir, "search_space", &mut search_space(&params)?)?)
            }
            // Written by the search driver (`crate::hpo::write`) before aggregation.
            Table::Evaluations => {}
            Table::UpperBound => written.extend(write(dir, "upper_bound", &mut upper_bound(cells)?)?),
            Table::Floors => written.extend(write(dir, "floors", &mut floors(cells)?)?),
            Table::GridChoice => {
                if let Some(mut t) = choice.clone() {
                    written.extend(write(dir, "grid_choice", &mut t)?);
                }
            }
            Table::Bootstrap => {
                let (mut means, mut diffs) = crate::stats::bootstrap(seeds.as_ref().expect("built"))?;
                written.extend(write(dir, "bootstrap_means", &mut means)?);
                written.extend(write(dir, "bootstrap_differences", &mut diffs)?);
            }
            Table::PairedDifferences => {
                let pairs: Vec<(String, String)> = experiments.iter().flat_map(|e| e.paired_learners()).collect();
                let mut t = crate::stats::paired(seeds.as_ref().expect("built"), &pairs)?;
                written.extend(write(dir, "paired_differences", &mut t)?);
            }
            Table::Sensitivity => {
                let members: Vec<crate::experiment::FactorMember> = experiments
                    .iter()
                    .flat_map(|e| e.factor_members().iter().cloned())
                    .collect();
                let mut t = crate::stats::sensitivity(seeds.as_ref().expect("built"), &members)?;
                written.extend(write(dir, "sensitivity", &mut t)?);
            }
            Table::Headline => written.extend(crate::headline::write(dir, profile)?),
            Table::Decoupling => written.extend(crate::decoupling::write(
                dir,
                &experiments
                    .first()
                    .and_then(|e| e.path.parent())
                    .map_or_else(|| Path::new(".").to_path_buf(), Path::to_path_buf),
                profile,
                cells,
                seeds.as_ref().expect("built"),
            )?),
            Table::Ablation => written.extend(crate::ablation::write(
                dir,
                profile,
                cells,
                seeds.as_ref().expect("built"),
                experiments,
            )?),
            Table::MemoryCapacity => {
                let mut measurements = Vec::new();
                for e in experiments {
                    measurements.extend(e.measurements(profile)?);
                }
                let (mut summary, mut per_k) = crate::capacity::tables(&measurements)?;
                written.extend(write(dir, "memory_capacity", &mut summary)?);
                written.extend(write(dir, "memory_capacity_k", &mut per_k)?);
            }
            Table::Probes => {
                let mut jobs = Vec::new();
                for e in experiments {
                    jobs.extend(e.probe_jobs(profile)?);
                }
                let (mut long, mut summary) = crate::probes::tables(&jobs, cache)?;
                written.extend(write(dir, "probes", &mut long)?);
                written.extend(write(dir, "probe_summary", &mut summary)?);
                for e in experiments {
                    if let Some((rule, memories)) = e.probe_choice() {
                        let delays = e.probe_delays(profile);
                        let members = crate::probe_choice::members(&long, memories, rule, e.probe_max_size(profile))?;
                        let (mut table, adoptable) = crate::probe_choice::write(&members, &delays, rule, profile)?;
                        written.extend(write(dir, "probe_choice", &mut table)?);
                        // The table first: it says why, when the rule chooses nothing.
                        let adoptable = adoptable.map_err(anyhow::Error::msg)?;
                        let best = dir.join("best_per_delay.toml");
                        crate::cache::write_atomic(&best, adoptable.as_bytes())?;
                        written.push(best);
                    }
                }
            }
            Table::Matrices => {
                let decls: Vec<MatrixDecl> = experiments.iter().flat_map(|e| e.matrices().iter().cloned()).collect();
                let (mut long, mut summary) = matrices(&decls)?;
                written.extend(write(dir, "matrices", &mut long)?);
                written.extend(write(dir, "matrix_spectra", &mut summary)?);
            }
        }
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A run counts as reaching 80 % on the held-out starts only if it reached it on
    /// the test set within 120 episodes and that policy holds 80 % held out; without
    /// the column the table keeps its old columns.
    #[test]
    fn episodes_to_80_counts_held_out_reaches_only_where_the_runs_judged_them() {
        let per_seed = df!(
            "experiment" => ["e"; 4].map(String::from).to_vec(), "learner" => ["a"; 4].map(String::from).to_vec(),
            "delay" => [1i64; 4], "seed" => [0i64, 1, 2, 3],
            "first_episode_80" => [Some(30i64), Some(90), None, Some(50)],
            "first_reaching_held_out_pct" => [Some(85.0), Some(79.9), Some(90.0), None],
        )
        .unwrap();
        let t = episodes_to_80(&per_seed).unwrap();
        let get = |c: &str| {
            t.column(c)
                .unwrap()
                .cast(&DataType::Float64)
                .unwrap()
                .f64()
                .unwrap()
                .get(0)
        };
        assert_eq!(get("seeds_reached"), Some(3.0));
        // Seed 0 only: seed 1 falls short held out, seed 2 never reached it in 120
        // episodes on the test set, seed 3 has no held-out figure.
        assert_eq!(get("seeds_reached_held_out"), Some(1.0));
        let plain = episodes_to_80(&per_seed.drop("first_reaching_held_out_pct").unwrap()).unwrap();
        assert!(plain.column("seeds_reached_held_out").is_err());
    }

    #[test]
    fn long_tables_get_no_csv_mirror_and_a_stale_one_is_removed() {
        let dir = std::env::temp_dir().join(format!("xtask-aggregate-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut short = df!("x" => vec![1.0f64; 3]).unwrap();
        let files = write(&dir, "t", &mut short).unwrap();
        assert_eq!(files.len(), 2);
        assert!(dir.join("t.csv").exists());
        let mut long = df!("x" => vec![1.0f64; CSV_MAX_ROWS + 1]).unwrap();
        let files = write(&dir, "t", &mut long).unwrap();
        assert_eq!(files, vec![dir.join("t.parquet")]);
        assert!(
            !dir.join("t.csv").exists(),
            "the short run's CSV would contradict the Parquet"
        );
        assert_eq!(
            crate::figures::read_table(&dir, "t").unwrap().height(),
            CSV_MAX_ROWS + 1
        );
        std::fs::remove_dir_all(&dir).ok();
    }
}
