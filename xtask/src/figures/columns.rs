//! Reading the aggregated tables into what the figures draw: typed columns, the
//! per-delay series, learning curves, the ceiling and oracle lines, and the search's
//! progress. They know the tables' columns, not how a figure is laid out.

use std::collections::BTreeMap;
use std::fs::File;
use std::path::Path;

use anyhow::{Context, Result};
use polars::prelude::*;
use polars_io::prelude::*;

use super::canvas::BarPoint;
use super::charts::{ByDelay, Curves};

/// Read one aggregated table back from its Parquet file.
pub fn read_table(dir: &Path, name: &str) -> Result<DataFrame> {
    let path = dir.join(format!("{name}.parquet"));
    let f = File::open(&path).with_context(|| format!("reading {}", path.display()))?;
    Ok(ParquetReader::new(f).finish()?)
}

pub(super) fn strings(df: &DataFrame, name: &str) -> Result<Vec<String>> {
    Ok(df
        .column(name)?
        .str()?
        .iter()
        .map(|s| s.unwrap_or_default().to_string())
        .collect())
}

pub(super) fn ints(df: &DataFrame, name: &str) -> Result<Vec<Option<i64>>> {
    Ok(df.column(name)?.cast(&DataType::Int64)?.i64()?.iter().collect())
}

pub(super) fn floats(df: &DataFrame, name: &str) -> Result<Vec<Option<f64>>> {
    Ok(df.column(name)?.cast(&DataType::Float64)?.f64()?.iter().collect())
}

/// The columns of the search's `evaluations` table the progress figure reads; rows
/// in order of proposal within each search.
pub(super) struct ProgressRows {
    pub(super) strategy: Vec<String>,
    pub(super) delay: Vec<i64>,
    pub(super) search: Vec<i64>,
    /// Seeds the configuration was evaluated on by the end of the search.
    pub(super) seeds: Vec<i64>,
    pub(super) goal: Vec<f64>,
}

/// A labelled polyline: (label, points).
pub(super) type NamedLine = (String, Vec<(f64, f64)>);

/// The entry of `key` in `groups`, appended (empty) on its first appearance, so that
/// groups keep the order in which their keys first appear.
pub(super) fn group<'a, T: Default>(groups: &'a mut Vec<(String, T)>, key: &str) -> &'a mut T {
    let at = match groups.iter().position(|(k, _)| k == key) {
        Some(at) => at,
        None => {
            groups.push((key.to_string(), T::default()));
            groups.len() - 1
        }
    };
    &mut groups[at].1
}

/// Per strategy (in order of first appearance): the best mean goal reach after k
/// proposed configurations, averaged over delays (a search that has ended keeps its
/// final best). Only configurations raced on every seed of their search count: a
/// configuration rejected after one lucky seed has a noisy mean the search itself
/// never trusted, and counting it would draw a best the adopted incumbent is not.
/// Only the first search (index 0) of each strategy and delay counts, as in the
/// adopted file.
pub(super) fn search_progress(rows: &ProgressRows) -> Vec<NamedLine> {
    // (strategy, delay) → the most seeds any configuration got: the search's budget
    let mut full: BTreeMap<(&str, i64), i64> = BTreeMap::new();
    for i in 0..rows.strategy.len() {
        if rows.search[i] == 0 {
            let m = full.entry((rows.strategy[i].as_str(), rows.delay[i])).or_default();
            *m = (*m).max(rows.seeds[i]);
        }
    }
    // strategy → delay → best so far after each configuration
    let mut curves: Vec<(String, BTreeMap<i64, Vec<f64>>)> = Vec::new();
    for i in 0..rows.strategy.len() {
        if rows.search[i] != 0 {
            continue;
        }
        let s = &rows.strategy[i];
        let counts = rows.seeds[i] == full[&(s.as_str(), rows.delay[i])];
        let c = group(&mut curves, s).entry(rows.delay[i]).or_default();
        let before = c.last().copied().unwrap_or(0.0);
        c.push(if counts { before.max(rows.goal[i]) } else { before });
    }
    curves
        .into_iter()
        .map(|(s, by_delay)| {
            let len = by_delay.values().map(Vec::len).max().unwrap_or(0);
            let n = by_delay.len().max(1) as f64;
            let mean = (0..len)
                .map(|k| {
                    let sum: f64 = by_delay.values().map(|c| c[k.min(c.len() - 1)]).sum();
                    (k as f64 + 1.0, sum / n)
                })
                .collect();
            (s, mean)
        })
        .collect()
}

/// Per strategy (in order of first appearance): the adopted incumbent's mean goal
/// reach per delay (100 − its loss), from the `best_per_delay` table.
pub(super) fn incumbents(strategy: &[String], delay: &[i64], loss: &[f64]) -> Vec<NamedLine> {
    let mut out: Vec<NamedLine> = Vec::new();
    for ((s, &d), &l) in strategy.iter().zip(delay).zip(loss) {
        group(&mut out, s).push((d as f64, 100.0 - l));
    }
    for (_, points) in &mut out {
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    out
}

pub(super) fn seeds_label(df: &DataFrame) -> Result<String> {
    let s: Vec<i64> = ints(df, "seeds")?.into_iter().flatten().collect();
    let (lo, hi) = (
        s.iter().min().copied().unwrap_or(0),
        s.iter().max().copied().unwrap_or(0),
    );
    Ok(if lo == hi {
        format!("{lo} seeds per point")
    } else {
        format!("{lo}-{hi} seeds per point")
    })
}

/// The bars a per-delay chart draws at each point.
pub(super) enum Bars<'a> {
    None,
    /// ± the named column (a standard deviation).
    Spread(&'a str),
    /// From one column to another (an interval).
    Interval(&'a str, &'a str),
}

/// The fewest seeds an interval over seeds is drawn from.
pub(super) const MIN_SEEDS_FOR_INTERVAL: i64 = 5;

pub(super) fn by_delay(df: &DataFrame, value: &str, bars: Bars, title: String, y_desc: &str) -> Result<ByDelay> {
    let (learner, delay, v) = (strings(df, "learner")?, ints(df, "delay")?, floats(df, value)?);
    let e: Vec<Option<(f64, f64)>> = match bars {
        Bars::None => vec![None; learner.len()],
        Bars::Spread(c) => floats(df, c)?
            .into_iter()
            .zip(&v)
            .map(|(e, v)| e.zip(*v).map(|(e, v)| (v - e, v + e)))
            .collect(),
        Bars::Interval(lo, hi) => floats(df, lo)?
            .into_iter()
            .zip(floats(df, hi)?)
            .map(|(lo, hi)| lo.zip(hi))
            .collect(),
    };
    // An interval over fewer than MIN_SEEDS_FOR_INTERVAL seeds says nothing: none is
    // drawn, and the title says so.
    let seeds = if df.column("seeds").is_ok() {
        ints(df, "seeds")?
    } else {
        vec![None; learner.len()]
    };
    let interval = matches!(bars, Bars::Interval(..));
    let thin = |i: usize| interval && seeds[i].is_some_and(|s| s < MIN_SEEDS_FOR_INTERVAL);
    let e: Vec<Option<(f64, f64)>> = e.into_iter().enumerate().map(|(i, e)| e.filter(|_| !thin(i))).collect();
    let title = if !(0..learner.len()).any(thin) {
        title
    } else {
        format!("{title} · no interval below {MIN_SEEDS_FOR_INTERVAL} seeds")
    };
    let mut series: BTreeMap<String, Vec<BarPoint>> = BTreeMap::new();
    let mut x_max: f64 = 1.0;
    for i in 0..learner.len() {
        let d = delay[i].unwrap_or(0) as f64;
        x_max = x_max.max(d);
        series
            .entry(learner[i].clone())
            .or_default()
            .push((d, v[i].unwrap_or(0.0), e[i]));
    }
    Ok(ByDelay {
        title,
        y_desc: y_desc.into(),
        series,
        x_max,
        bound: Vec::new(),
        oracle: Vec::new(),
        floor: Vec::new(),
        thesis: None,
        zoom: None,
    })
}

/// Points of a line, (x, y).
pub(super) type Line = Vec<(f64, f64)>;

/// The bound lines of fig 5.7 and 5.8, (delay, %): the ceiling (starts not lost during
/// the delay) and the oracle's reach (empty where the table has none).
pub(super) fn bounds(table_dir: &Path) -> Result<(Line, Line)> {
    let df = read_table(table_dir, "upper_bound")?;
    let d = ints(&df, "delay")?;
    let line = |col: &str| -> Result<Vec<(f64, f64)>> {
        Ok(d.iter()
            .zip(floats(&df, col)?)
            .filter_map(|(d, v)| v.map(|v| (d.unwrap_or(0) as f64, v)))
            .collect())
    };
    Ok((line("reachable_pct")?, line("oracle_beam_pct")?))
}

/// The floor line of fig 5.7, 5.8 and narrow-starts, (delay, %): the best policy that
/// learns nothing, from the `floors` table.
pub(super) fn floor(table_dir: &Path) -> Result<Line> {
    floor_of(table_dir, "best_floor_pct")
}

/// The same floor on the held-out starts (empty where the table has none).
pub(super) fn floor_held_out(table_dir: &Path) -> Result<Line> {
    floor_of(table_dir, "best_floor_held_out_pct")
}

fn floor_of(table_dir: &Path, column: &str) -> Result<Line> {
    let df = read_table(table_dir, "floors")?;
    if df.column(column).is_err() {
        return Ok(Vec::new());
    }
    Ok(ints(&df, "delay")?
        .iter()
        .zip(floats(&df, column)?)
        .filter_map(|(d, v)| v.map(|v| (d.unwrap_or(0) as f64, v)))
        .collect())
}

/// Whether `column` of `df` holds a value in some row (cells without a held-out set
/// leave the held-out columns null).
pub(super) fn has_values(df: &DataFrame, column: &str) -> bool {
    df.column(column).is_ok_and(|c| c.null_count() < c.len())
}

/// The delay fig 5.9 shows: 27 if present, else the largest one run.
pub fn curve_delay(delays: &[i64]) -> Option<i64> {
    if delays.contains(&27) {
        Some(27)
    } else {
        delays.iter().copied().max()
    }
}

pub(super) fn curves(df: &DataFrame, delay: Option<i64>, title: String) -> Result<Curves> {
    curves_of(df, delay, title, "goal_reach_pct")
}

/// The learning curves of `mean_<measure>` ± `std_<measure>` of a `learning_curves`
/// table (the goal reach, or a reading's other measures).
pub(super) fn curves_of(df: &DataFrame, delay: Option<i64>, title: String, measure: &str) -> Result<Curves> {
    let (learner, d, ep, mean, std) = (
        strings(df, "learner")?,
        ints(df, "delay")?,
        ints(df, "episode")?,
        floats(df, &format!("mean_{measure}"))?,
        floats(df, &format!("std_{measure}"))?,
    );
    let mut series: BTreeMap<String, Vec<(f64, f64, f64)>> = BTreeMap::new();
    let mut episodes: f64 = 1.0;
    for i in 0..learner.len() {
        if delay.is_some() && d[i] != delay {
            continue;
        }
        let e = ep[i].unwrap_or(0) as f64;
        episodes = episodes.max(e);
        series
            .entry(learner[i].clone())
            .or_default()
            .push((e, mean[i].unwrap_or(0.0), std[i].unwrap_or(0.0)));
    }
    Ok(Curves {
        title,
        series,
        episodes,
        y_max: 105.0,
        legend: true,
        ceiling: None,
        seeds: Vec::new(),
        y_desc: if measure.ends_with("goal_time_pct") {
            "test cycles inside the goal [%]"
        } else {
            "goal reach on the test starts [%]"
        },
    })
}

/// Per seed, the (episode, `measure`) points of an `episodes` table (one learner), by
/// seed; rows without the measure are skipped.
pub(super) fn per_seed_curves(episodes: &DataFrame, measure: &str) -> Result<Vec<Vec<(f64, f64)>>> {
    let (seed, ep, v) = (
        ints(episodes, "seed")?,
        ints(episodes, "episode")?,
        floats(episodes, measure)?,
    );
    let mut by: BTreeMap<i64, Vec<(f64, f64)>> = BTreeMap::new();
    for i in 0..seed.len() {
        if let (Some(s), Some(e), Some(v)) = (seed[i], ep[i], v[i]) {
            by.entry(s).or_default().push((e as f64, v));
        }
    }
    Ok(by
        .into_values()
        .map(|mut pts| {
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            pts
        })
        .collect())
}

#[cfg(test)]
mod search_progress_tests {
    use super::*;

    #[test]
    fn best_so_far_is_averaged_over_delays_and_counts_only_fully_raced_configurations() {
        let rows = ProgressRows {
            strategy: [
                "smac", "smac", "smac", "smac", "smac", "smac", "random", "random", "smac",
            ]
            .map(String::from)
            .to_vec(),
            delay: vec![1, 1, 1, 1, 2, 2, 1, 1, 1],
            search: vec![0, 0, 0, 0, 0, 0, 0, 0, 1],
            seeds: vec![3, 3, 1, 3, 3, 3, 2, 2, 3],
            goal: vec![10.0, 5.0, 80.0, 30.0, 2.0, 4.0, 7.0, 3.0, 99.0],
        };
        let progress = search_progress(&rows);
        // smac d=1: 10, 10, 10 (80 was rejected after one seed), 30; d=2: 2, 4 (then
        // holds 4). The second search is ignored.
        assert_eq!(progress[0].0, "smac");
        assert_eq!(progress[0].1, vec![(1.0, 6.0), (2.0, 7.0), (3.0, 7.0), (4.0, 17.0)]);
        assert_eq!(progress[1], ("random".to_string(), vec![(1.0, 7.0), (2.0, 7.0)]));
    }

    #[test]
    fn incumbents_are_grouped_by_strategy_and_sorted_by_delay() {
        let s = ["smac", "random", "smac", "random"].map(String::from);
        let lines = incumbents(&s, &[2, 1, 1, 2], &[97.0, 95.5, 95.0, 100.0]);
        assert_eq!(lines[0], ("smac".to_string(), vec![(1.0, 5.0), (2.0, 3.0)]));
        assert_eq!(lines[1], ("random".to_string(), vec![(1.0, 4.5), (2.0, 0.0)]));
    }
}

#[cfg(test)]
mod interval_tests {
    use super::*;

    #[test]
    fn an_interval_over_fewer_than_five_seeds_is_not_drawn_and_the_title_says_so() {
        let df = df!(
            "learner" => ["a", "a", "b"], "delay" => [1i64, 2, 1], "seeds" => [2i64, 2, 10],
            "m" => [50.0, 40.0, 60.0], "lo" => [10.0, 5.0, 55.0], "hi" => [90.0, 80.0, 65.0],
        )
        .unwrap();
        let f = by_delay(&df, "m", Bars::Interval("lo", "hi"), "t".into(), "y").unwrap();
        assert_eq!(f.series["a"].iter().map(|p| p.2).collect::<Vec<_>>(), [None, None]);
        assert_eq!(f.series["b"][0].2, Some((55.0, 65.0)));
        assert_eq!(f.title, "t · no interval below 5 seeds");
        let wide = df.slice(2, 1);
        assert_eq!(
            by_delay(&wide, "m", Bars::Interval("lo", "hi"), "t".into(), "y")
                .unwrap()
                .title,
            "t"
        );
    }
}
