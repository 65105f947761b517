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

use esfq::esn::{Reservoir, spectral_radius};
use esfq::learner::RunRecord;
use esfq::plant::Region;

use crate::cache::write_atomic;
use crate::experiment::{Cell, Experiment, MatrixDecl, ParameterDecl};
use crate::targets::Table;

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
    Ok(df!(
        "experiment" => experiment, "learner" => learner, "delay" => delay, "seed" => seed,
        "best_episode" => episode, "held_out_best_pct" => best, "held_out_last_pct" => last,
    )?)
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
    let lf = per_seed.clone().lazy().group_by_stable(keys.map(col)).agg([
        len().alias("seeds"),
        f.clone().count().alias("seeds_reached"),
        f.clone().cast(DataType::Float64).mean().alias("mean_first_episode_80"),
        f.clone().min().alias("min_first_episode_80"),
        f.max().alias("max_first_episode_80"),
    ]);
    Ok(sorted(lf, &keys).collect()?)
}

/// Every recorded test run, long form: one row per (cell, cycle, series), the series
/// being the state variables, `chosen_force_n`, `applied_force_n` (NaN at the last
/// state, which has no next cycle) and the features `f0`, `f1`, ….
pub fn traces(cells: &[(Cell, RunRecord)]) -> Result<DataFrame> {
    let (mut experiment, mut learner, mut delay, mut seed, mut t, mut series, mut value) =
        (vec![], vec![], vec![], vec![], vec![], vec![], vec![]);
    for (cell, record) in cells {
        let Some(tr) = &record.trace else { continue };
        let id = &cell.identity;
        let mut push = |k: usize, name: &str, v: f64| {
            experiment.push(id.experiment.clone());
            learner.push(id.learner.clone());
            delay.push(id.delay as i64);
            seed.push(id.seed as i64);
            t.push(k as i64);
            series.push(name.to_string());
            value.push(v);
        };
        for (k, s) in tr.states.iter().enumerate() {
            for (name, v) in tr.state_names.iter().zip(s) {
                push(k, name, *v);
            }
            push(k, "chosen_force_n", tr.chosen_force.get(k).copied().unwrap_or(f64::NAN));
            push(
                k,
                "applied_force_n",
                tr.applied_force.get(k).copied().flatten().unwrap_or(f64::NAN),
            );
            for (j, v) in tr.features[k].iter().enumerate() {
                push(k, &format!("f{j}"), *v);
            }
        }
    }
    Ok(df!(
        "experiment" => experiment, "learner" => learner, "delay" => delay, "seed" => seed,
        "t" => t, "series" => series, "value" => value,
    )?)
}

/// How each recorded test run ended: one row per cell with a trace, its test start,
/// the cycles it ran and the region it ended in (`goal`, `failure`, or `working` when
/// the episode's cycle limit stopped it).
pub fn trace_ends(cells: &[(Cell, RunRecord)]) -> Result<DataFrame> {
    let (mut experiment, mut learner, mut delay, mut seed, mut start, mut cycles, mut end) =
        (vec![], vec![], vec![], vec![], vec![], vec![], vec![]);
    for (cell, record) in cells {
        let Some(tr) = &record.trace else { continue };
        let id = &cell.identity;
        experiment.push(id.experiment.clone());
        learner.push(id.learner.clone());
        delay.push(id.delay as i64);
        seed.push(id.seed as i64);
        start.push(tr.start_index as i64);
        cycles.push(tr.states.len().saturating_sub(1) as i64);
        end.push(
            match tr.end {
                Region::Goal => "goal",
                Region::Failure => "failure",
                Region::Working => "working",
            }
            .to_string(),
        );
    }
    Ok(df!(
        "experiment" => experiment, "learner" => learner, "delay" => delay, "seed" => seed,
        "start_index" => start, "cycles" => cycles, "end" => end,
    )?)
}

/// Reservoir matrices drawn by the library, long form, and their measured spectra.
pub fn matrices(decls: &[MatrixDecl]) -> Result<(DataFrame, DataFrame)> {
    let (mut panel, mut row, mut column, mut weight) = (vec![], vec![], vec![], vec![]);
    let (mut names, mut sizes, mut radii, mut zeros, mut norms) = (vec![], vec![], vec![], vec![], vec![]);
    for d in decls {
        // The input dimension does not affect W; 4 is the cart-pole's.
        let r = Reservoir::generate(&d.reservoir, 4, d.seed)?;
        let w = r.w();
        for i in 0..w.nrows() {
            for j in 0..w.ncols() {
                panel.push(d.name.clone());
                row.push(i as i64);
                column.push(j as i64);
                weight.push(w[(i, j)]);
            }
        }
        names.push(d.name.clone());
        sizes.push(w.nrows() as i64);
        radii.push(spectral_radius(w)?);
        zeros.push(w.iter().filter(|v| **v == 0.0).count() as f64 / w.len() as f64);
        norms.push(w.norm());
    }
    let long = df!("panel" => panel, "row" => row, "col" => column, "weight" => weight)?;
    let summary = df!(
        "panel" => names,
        "size" => sizes,
        "spectral_radius" => radii,
        "zero_fraction" => zeros,
        "frobenius_norm" => norms,
    )?;
    Ok((long, summary))
}

/// The declared search space, one row per parameter (Table 5.1).
pub fn search_space(params: &[ParameterDecl]) -> Result<DataFrame> {
    let kind = |p: &ParameterDecl| {
        serde_json::to_value(p.kind)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string))
            .unwrap_or_default()
    };
    Ok(df!(
        "parameter" => params.iter().map(|p| p.name.clone()).collect::<Vec<_>>(),
        "values" => params.iter().map(ParameterDecl::values_text).collect::<Vec<_>>(),
        "kind" => params.iter().map(kind).collect::<Vec<_>>(),
        "optimized" => params.iter().map(ParameterDecl::is_optimized).collect::<Vec<_>>(),
        "only_with_readout" => params.iter().map(|p| p.when.clone().unwrap_or_default()).collect::<Vec<_>>(),
        "config_key" => params.iter().map(|p| p.key.clone()).collect::<Vec<_>>(),
        "description" => params.iter().map(|p| p.description.clone()).collect::<Vec<_>>(),
    )?)
}

/// For every delay from the smallest to the largest of `cells` (so that the lines are
/// exact between the delays run; plant, test set, null action and episode length of
/// the nearest cell at or below it), three bounds on the goal reach [%] any controller
/// can have: `reachable_pct`, the test starts still in the working region when the
/// first chosen action acts (from above); `oracle_beam_pct`, the starts a beam search
/// with the exact model brings to the goal, and `oracle_bang_bang_pct`, those the
/// bang-bang LQR controller with prediction through the delay does (both from below;
/// `esfq::oracle`, cart-pole only, else empty). Delays are computed in parallel; each
/// is a pure function of its inputs.
pub fn upper_bound(cells: &[(Cell, RunRecord)]) -> Result<DataFrame> {
    use rayon::prelude::*;
    /// Beam width of the search oracle (1024 gives the same numbers on the thesis' test set).
    const BEAM: usize = 256;
    let jobs = every_delay(cells);
    /// (delay, plant, reachable, beam oracle, bang-bang oracle)
    type Row = (i64, String, f64, Option<f64>, Option<f64>);
    let rows: Vec<Row> = jobs
        .par_iter()
        .map(|&(d, config)| {
            let tests = esfq::evaluation::TestSet::draw(&config.plant, config.test.size, config.test.seed);
            let episode = esfq::episode::Episode {
                delay: d,
                ..config.episode()
            };
            let lost = esfq::evaluation::lost_before_first_action(&config.plant, &tests, &episode);
            let beam = esfq::oracle::goal_reach(&config.plant, &tests, &episode, |c, s, e| {
                esfq::oracle::beam_search(c, s, e, BEAM)
            });
            let bang = esfq::oracle::goal_reach(&config.plant, &tests, &episode, esfq::oracle::bang_bang_lqr);
            (d as i64, config.plant.name().to_string(), 100.0 - lost, beam, bang)
        })
        .collect();
    Ok(df!(
        "delay" => rows.iter().map(|r| r.0).collect::<Vec<_>>(),
        "plant" => rows.iter().map(|r| r.1.clone()).collect::<Vec<_>>(),
        "reachable_pct" => rows.iter().map(|r| r.2).collect::<Vec<_>>(),
        "oracle_beam_pct" => rows.iter().map(|r| r.3).collect::<Vec<_>>(),
        "oracle_bang_bang_pct" => rows.iter().map(|r| r.4).collect::<Vec<_>>(),
    )?)
}

/// Every delay from the smallest to the largest of `cells`, each with the config of
/// the nearest cell at or below it (its plant, test set, null action and cycles).
fn every_delay(cells: &[(Cell, RunRecord)]) -> Vec<(usize, &esfq::config::RunConfig)> {
    let mut seen = std::collections::BTreeMap::new();
    for (cell, _) in cells {
        seen.entry(cell.identity.delay).or_insert(&cell.config);
    }
    let (lo, hi) = match (seen.keys().next(), seen.keys().next_back()) {
        (Some(&lo), Some(&hi)) => (lo, hi),
        _ => (0, 0),
    };
    (lo..=hi)
        .filter_map(|d| seen.range(..=d).next_back().map(|(_, c)| (d, *c)))
        .collect()
}

/// For every delay as in [`upper_bound`], what policies that learn nothing reach on
/// the test set [%] (`esfq::floor`): the plant's lowest and highest force held
/// constant, a uniformly random force, and the null force; `best_floor_pct` is the
/// largest of them, the level a learner must clear before it is said to learn;
/// `best_floor_held_out_pct` the same on the held-out starts (null without them).
pub fn floors(cells: &[(Cell, RunRecord)]) -> Result<DataFrame> {
    use rayon::prelude::*;
    let jobs = every_delay(cells);
    /// (delay, plant, one goal reach per standard floor, best floor on the held-out starts)
    type Row = (i64, String, Vec<f64>, Option<f64>);
    let rows: Vec<Row> = jobs
        .par_iter()
        .map(|&(d, config)| {
            let tests = esfq::evaluation::TestSet::draw(&config.plant, config.test.size, config.test.seed);
            let null = config.null_action;
            let episode = esfq::episode::Episode {
                delay: d,
                ..config.episode()
            };
            let reach = esfq::floor::standard(&config.plant, null)
                .into_iter()
                .map(|(_, p)| esfq::floor::goal_reach(&config.plant, &tests, &episode, p))
                .collect();
            // The same floors on the held-out starts, where the runs have them.
            let held = config.test.held_out.as_ref().map(|h| {
                let starts = esfq::evaluation::TestSet::draw(&config.plant, h.size, h.seed);
                esfq::floor::standard(&config.plant, null)
                    .into_iter()
                    .map(|(_, p)| esfq::floor::goal_reach(&config.plant, &starts, &episode, p))
                    .fold(0.0, f64::max)
            });
            (d as i64, config.plant.name().to_string(), reach, held)
        })
        .collect();
    let names: Vec<&str> = match jobs.first() {
        Some((_, c)) => esfq::floor::standard(&c.plant, c.null_action)
            .into_iter()
            .map(|(n, _)| n)
            .collect(),
        None => vec!["constant_low", "constant_high", "random", "null"],
    };
    let mut columns = vec![
        Column::new("delay".into(), rows.iter().map(|r| r.0).collect::<Vec<_>>()),
        Column::new("plant".into(), rows.iter().map(|r| r.1.clone()).collect::<Vec<_>>()),
    ];
    for (k, name) in names.iter().enumerate() {
        columns.push(Column::new(
            format!("{name}_pct").into(),
            rows.iter().map(|r| r.2[k]).collect::<Vec<_>>(),
        ));
    }
    columns.push(Column::new(
        "best_floor_pct".into(),
        rows.iter()
            .map(|r| r.2.iter().copied().fold(0.0, f64::max))
            .collect::<Vec<_>>(),
    ));
    columns.push(Column::new(
        "best_floor_held_out_pct".into(),
        rows.iter().map(|r| r.3).collect::<Vec<_>>(),
    ));
    Ok(DataFrame::new(rows.len(), columns)?)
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

/// Every declared grid (`crate::experiment::Grid`) judged on its runs: per member, the
/// mean over its runs (every delay and seed of the profile) of the run's best test on
/// the test set, and which member is chosen (the highest; the first declared among
/// equals). Returns every cell the other tables see: the cells of learners without a
/// grid, and the chosen member's relabelled as the grid's learner, so that every table
/// reports the chosen point under the declared name (its held-out columns were not used
/// to choose); every member's figures are in the returned `grid_choice` table only.
/// Members without runs in the profile are left out; a grid none of whose members ran
/// gives no row.
pub fn grid_choice(cells: &[Run], experiments: &[&Experiment]) -> Result<(Vec<Run>, Option<DataFrame>)> {
    let (mut exp, mut learner, mut parameter, mut value, mut member, mut runs, mut crit, mut chosen) =
        (vec![], vec![], vec![], vec![], vec![], vec![], vec![], vec![]);
    let (mut held, mut last) = (vec![], vec![]);
    let is_member = |c: &Cell| {
        experiments.iter().any(|e| {
            e.name == c.identity.experiment
                && e.grids()
                    .iter()
                    .any(|g| g.members.iter().any(|m| m.0 == c.identity.learner))
        })
    };
    let mut kept: Vec<Run> = cells.iter().filter(|(c, _)| !is_member(c)).cloned().collect();
    for e in experiments {
        for g in e.grids() {
            // (member, value, its runs, mean best test)
            let mut scored: Vec<(&str, f64, Vec<&Run>, f64)> = Vec::new();
            for (m, x) in &g.members {
                let mut mine: Vec<&Run> = cells
                    .iter()
                    .filter(|(c, _)| c.identity.experiment == e.name && c.identity.learner == *m)
                    .collect();
                if mine.is_empty() {
                    continue;
                }
                mine.sort_by_key(|(c, _)| (c.identity.delay, c.identity.seed));
                let best = |r: &RunRecord| r.episodes.iter().map(|ep| ep.test.goal_reach_pct).fold(0.0, f64::max);
                let mean = mine.iter().map(|(_, r)| best(r)).sum::<f64>() / mine.len() as f64;
                scored.push((m, *x, mine, mean));
            }
            let Some(top) = scored
                .iter()
                .enumerate()
                .fold(None::<(usize, f64)>, |acc, (i, s)| match acc {
                    Some((_, m)) if m >= s.3 => acc,
                    _ => Some((i, s.3)),
                })
                .map(|(i, _)| i)
            else {
                continue;
            };
            for (i, (m, x, mine, mean)) in scored.iter().enumerate() {
                exp.push(e.name.clone());
                learner.push(g.learner.clone());
                parameter.push(g.parameter.clone());
                value.push(*x);
                member.push(m.to_string());
                runs.push(mine.len() as i64);
                crit.push(*mean);
                chosen.push(i == top);
                let n = mine.len() as f64;
                let on_held_out: Option<Vec<f64>> = mine
                    .iter()
                    .map(|(_, r)| r.held_out.as_ref().map(|h| h.best.goal_reach_pct))
                    .collect();
                held.push(on_held_out.map(|v| v.iter().sum::<f64>() / n));
                last.push(
                    mine.iter()
                        .map(|(_, r)| r.episodes.last().map_or(0.0, |e| e.test.goal_reach_pct))
                        .sum::<f64>()
                        / n,
                );
                if i == top {
                    for (c, r) in mine {
                        let mut c = c.clone();
                        c.identity.learner = g.learner.clone();
                        kept.push((c, r.clone()));
                    }
                }
            }
        }
    }
    if exp.is_empty() {
        return Ok((kept, None));
    }
    let df = df!(
        "experiment" => exp,
        "learner" => learner,
        "parameter" => parameter,
        "value" => value,
        "member" => member,
        "runs" => runs,
        "mean_max_goal_reach_pct" => crit,
        "mean_final_goal_reach_pct" => last,
        "mean_held_out_best_pct" => held,
        "chosen" => chosen,
    )?;
    Ok((kept, Some(df)))
}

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
