//! Figures, drawn from the aggregated tables on disk (never from in-memory state the
//! tables do not hold), as PNG and SVG under `figures/`, each with a sidecar JSON
//! naming the tables (and their BLAKE3) and the cells it came from. Text is rendered
//! from the bundled DejaVu Sans, so a PNG looks the same on every machine.

mod charts;
mod matrices;
mod runs;
pub(crate) mod search;

use charts::{ByDelay, BySize, CurvePanels, Curves, CurvesWithBatch, SearchProgress, ToEighty};
use matrices::Matrices;
use runs::{Hill, MountainCarRun, Pendulum, best_trace};

use std::collections::BTreeMap;
use std::fs::File;
use std::path::{Path, PathBuf};
use std::sync::Once;

use anyhow::{Context, Result, anyhow};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use polars::prelude::*;

use crate::targets::Target;

/// Pixel size of every figure.
pub const SIZE: (u32, u32) = (1000, 640);

static FONT: Once = Once::new();

fn register_font() {
    FONT.call_once(|| {
        plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            include_bytes!("../../assets/DejaVuSans.ttf"),
        )
        .map_err(|_| ())
        .expect("the bundled font parses");
    });
}

/// Read one aggregated table back from its Parquet file.
pub fn read_table(dir: &Path, name: &str) -> Result<DataFrame> {
    let path = dir.join(format!("{name}.parquet"));
    let f = File::open(&path).with_context(|| format!("reading {}", path.display()))?;
    Ok(ParquetReader::new(f).finish()?)
}

fn strings(df: &DataFrame, name: &str) -> Result<Vec<String>> {
    Ok(df
        .column(name)?
        .str()?
        .iter()
        .map(|s| s.unwrap_or_default().to_string())
        .collect())
}

fn ints(df: &DataFrame, name: &str) -> Result<Vec<Option<i64>>> {
    Ok(df.column(name)?.cast(&DataType::Int64)?.i64()?.iter().collect())
}

fn floats(df: &DataFrame, name: &str) -> Result<Vec<Option<f64>>> {
    Ok(df.column(name)?.cast(&DataType::Float64)?.f64()?.iter().collect())
}

/// Okabe–Ito colours (distinguishable with colour blindness), then grey.
const PALETTE: [RGBColor; 9] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(117, 60, 160),
    RGBColor(240, 228, 66),
    RGBColor(120, 120, 120),
];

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
fn group<'a, T: Default>(groups: &'a mut Vec<(String, T)>, key: &str) -> &'a mut T {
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

/// The i-th colour of the palette (series that are not learners: delays, searches).
fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Learners that keep one colour in every figure, whatever else is drawn beside them.
const LEARNER_COLOURS: [(&str, usize); 7] = [
    ("esfq", 0),
    ("esfq-searched", 1),
    ("esfq-washout-1", 2),
    ("esfq-action-feedback", 3),
    ("nfq-delay-line", 4),
    ("nfq-memoryless", 5),
    ("nfq-augmented", 6),
];

/// Colours for the learners of one figure, in order: the main learners their fixed
/// colour, every other one the next colour no learner of this figure uses.
fn learner_colours<S: AsRef<str>>(names: &[S]) -> Vec<RGBColor> {
    let fixed = |n: &str| LEARNER_COLOURS.iter().find(|(l, _)| *l == n).map(|p| p.1);
    let mut used: Vec<usize> = names.iter().filter_map(|n| fixed(n.as_ref())).collect();
    names
        .iter()
        .map(|n| {
            let i = fixed(n.as_ref()).unwrap_or_else(|| {
                let free = (0..PALETTE.len()).find(|i| !used.contains(i)).unwrap_or(used.len());
                used.push(free);
                free
            });
            colour(i)
        })
        .collect()
}

/// Something that draws itself on any backend.
trait Figure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static;
}

/// `stem` + `.ext` (`with_extension` would eat the `.7` of `fig5.7`).
fn with_suffix(stem: &Path, ext: &str) -> PathBuf {
    let mut s = stem.as_os_str().to_owned();
    s.push(".");
    s.push(ext);
    PathBuf::from(s)
}

fn render(fig: &impl Figure, stem: &Path) -> Result<Vec<PathBuf>> {
    register_font();
    if let Some(dir) = stem.parent() {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let png = with_suffix(stem, "png");
    let svg = with_suffix(stem, "svg");
    {
        let root = BitMapBackend::new(&png, SIZE).into_drawing_area();
        root.fill(&WHITE)?;
        fig.draw(&root)?;
        root.present()?;
    }
    {
        let root = SVGBackend::new(&svg, SIZE).into_drawing_area();
        root.fill(&WHITE)?;
        fig.draw(&root)?;
        root.present()?;
    }
    Ok(vec![png, svg])
}

/// A chart over x ∈ [0, x_max + 1] and a percentage y ∈ [0, y_max], with the figures'
/// common fonts, integer tick labels and no minor grid.
fn percent_chart<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    title: &str,
    (x_max, y_max): (f64, f64),
    x_desc: &str,
    y_desc: &str,
) -> Result<ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>>
where
    DB::ErrorType: 'static,
{
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 20))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(0f64..x_max + 1.0, 0f64..y_max)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_label_formatter(&|y| format!("{y:.0}"))
        .light_line_style(WHITE.mix(0.0))
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .draw()?;
    Ok(chart)
}

/// One learner's (or delay's) points: a line, dots, and a ± bar where `e` is given,
/// clipped to [0, 100] %.
fn line_with_error_bars<'a, DB: DrawingBackend + 'a, X: Ranged<ValueType = f64>>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, RangedCoordf64>>,
    points: &[(f64, f64, Option<f64>)],
    label: &str,
    c: RGBColor,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    for &(x, y, e) in points {
        if let Some(e) = e {
            chart.draw_series(std::iter::once(PathElement::new(
                vec![(x, (y - e).max(0.0)), (x, (y + e).min(100.0))],
                c.stroke_width(2),
            )))?;
        }
    }
    chart
        .draw_series(LineSeries::new(points.iter().map(|p| (p.0, p.1)), c.stroke_width(2)))?
        .label(label)
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(3)));
    chart.draw_series(points.iter().map(|p| Circle::new((p.0, p.1), 4, c.filled())))?;
    Ok(())
}

/// The legend position that hides the least of what a chart draws. Each candidate box,
/// sized from the labels (about 6.5 px per character of the 15 px font, 21 px per row),
/// is scored by how many points sampled along the drawn polylines fall inside it;
/// ties keep the earlier candidate, so a chart whose upper right is free keeps its
/// legend there. `lines` are in data coordinates of the ranges `x` and `y`; `pixels`
/// is the plotting area's size.
fn clearest_legend_position(
    lines: &[Vec<(f64, f64)>],
    x: (f64, f64),
    y: (f64, f64),
    pixels: (f64, f64),
    labels: &[&str],
) -> SeriesLabelPosition {
    use SeriesLabelPosition::*;
    let chars = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0) as f64;
    let (w, h) = (
        ((chars * 6.5 + 50.0) / pixels.0).min(1.0),
        ((labels.len() as f64 * 21.0 + 10.0) / pixels.1).min(1.0),
    );
    let (mx, my) = (10.0 / pixels.0, 10.0 / pixels.1);
    let (left, centre, right) = (mx, 0.5 - w / 2.0, 1.0 - mx - w);
    let (top, middle, bottom) = (1.0 - my - h, 0.5 - h / 2.0, my);
    let candidates = [
        (UpperRight, right, top),
        (UpperMiddle, centre, top),
        (UpperLeft, left, top),
        (MiddleRight, right, middle),
        (MiddleMiddle, centre, middle),
        (MiddleLeft, left, middle),
        (LowerRight, right, bottom),
        (LowerMiddle, centre, bottom),
        (LowerLeft, left, bottom),
    ];
    // Sample every segment in the plot's unit square.
    let unit = |(a, b): (f64, f64)| ((a - x.0) / (x.1 - x.0), (b - y.0) / (y.1 - y.0));
    let mut samples = Vec::new();
    for line in lines {
        for pair in line.windows(2) {
            let (p, q) = (unit(pair[0]), unit(pair[1]));
            samples.extend((0..=32).map(|k| {
                let t = k as f64 / 32.0;
                (p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1))
            }));
        }
        if line.len() == 1 {
            samples.push(unit(line[0]));
        }
    }
    let covered = |x0: f64, y0: f64| {
        samples
            .iter()
            .filter(|(a, b)| (x0..=x0 + w).contains(a) && (y0..=y0 + h).contains(b))
            .count()
    };
    let mut best = (usize::MAX, UpperRight);
    for (pos, x0, y0) in candidates {
        let n = covered(x0, y0);
        if n < best.0 {
            best = (n, pos);
        }
    }
    best.1
}

/// The legend box every figure uses.
fn legend<'a, DB: DrawingBackend + 'a, X: Ranged<ValueType = f64>>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, RangedCoordf64>>,
    position: SeriesLabelPosition,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    chart
        .configure_series_labels()
        .position(position)
        .label_font(("sans-serif", 15))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

fn seeds_label(df: &DataFrame) -> Result<String> {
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

fn by_delay(df: &DataFrame, value: &str, err: Option<&str>, title: String, y_desc: &str) -> Result<ByDelay> {
    let (learner, delay, v) = (strings(df, "learner")?, ints(df, "delay")?, floats(df, value)?);
    let e = match err {
        Some(c) => floats(df, c)?,
        None => vec![None; learner.len()],
    };
    let mut series: BTreeMap<String, Vec<(f64, f64, Option<f64>)>> = BTreeMap::new();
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
    })
}

/// Points of a line, (x, y).
type Line = Vec<(f64, f64)>;

/// The bound lines of fig 5.7 and 5.8, (delay, %): the ceiling (starts not lost during
/// the delay) and the oracle's reach (empty where the table has none).
fn bounds(table_dir: &Path) -> Result<(Line, Line)> {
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

/// The delay fig 5.9 shows: 27 if present, else the largest one run.
pub fn curve_delay(delays: &[i64]) -> Option<i64> {
    if delays.contains(&27) {
        Some(27)
    } else {
        delays.iter().copied().max()
    }
}

fn curves(df: &DataFrame, delay: Option<i64>, title: String) -> Result<Curves> {
    let (learner, d, ep, mean, std) = (
        strings(df, "learner")?,
        ints(df, "delay")?,
        ints(df, "episode")?,
        floats(df, "mean_goal_reach_pct")?,
        floats(df, "std_goal_reach_pct")?,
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
    })
}

/// Sidecar: the tables a figure was drawn from (with BLAKE3) and the cells behind them.
fn sidecar(stem: &Path, target: &Target, profile: &str, table_dir: &Path, tables: &[&str]) -> Result<PathBuf> {
    let mut used = Vec::new();
    for t in tables {
        let p = table_dir.join(format!("{t}.parquet"));
        let bytes = std::fs::read(&p).with_context(|| format!("reading {}", p.display()))?;
        used.push(serde_json::json!({ "path": p.strip_prefix(crate::repo()).unwrap_or(&p), "blake3": blake3::hash(&bytes).to_hex().to_string() }));
    }
    // Targets without learning runs (fig 5.3, tab 5.1) have no per-seed table.
    let cells: Vec<String> = if table_dir.join("per_seed.parquet").exists() {
        strings(&read_table(table_dir, "per_seed")?, "cell_key")?
    } else {
        Vec::new()
    };
    let json = serde_json::json!({ "figure": target.name, "profile": profile, "tables": used, "cells": cells });
    let path = with_suffix(stem, "json");
    std::fs::write(&path, serde_json::to_string_pretty(&json)?)?;
    Ok(path)
}

/// Whether a target has a drawing function.
pub fn has_figure(name: &str) -> bool {
    matches!(
        name,
        "fig5.1"
            | "fig5.2"
            | "fig5.3"
            | "tab5.1"
            | "fig5.7"
            | "fig5.8"
            | "fig5.9"
            | "fig5.10"
            | "fig5.11"
            | "ridge-pendulum"
            | "large-reservoir"
            | "input-scaling"
            | "precision"
            | "narrow-starts"
            | "nfq-sanity"
            | "exploration"
            | "hpo"
            | "fig5.4"
            | "fig5.5"
            | "fig5.6"
    )
}

/// Draw the figure of `target` from the tables in `table_dir` into `out_dir`.
pub fn draw(target: &Target, profile: &str, table_dir: &Path, out_dir: &Path) -> Result<Vec<PathBuf>> {
    let stem = out_dir.join(format!("{}-{profile}", target.name));
    let title = |what: &str, seeds: &str| format!("{} · {what} · profile {profile}, {seeds}", target.name);
    let (files, tables): (Vec<PathBuf>, Vec<&str>) = match target.name {
        "fig5.7" => {
            let df = read_table(table_dir, "max_goal_reach")?;
            let mut f = by_delay(
                &df,
                "max_over_seeds",
                None,
                title("best run's max goal reach", &seeds_label(&df)?),
                "max over seeds and episodes of goal reach [%]",
            )?;
            (f.bound, f.oracle) = bounds(table_dir)?;
            (render(&f, &stem)?, vec!["max_goal_reach", "upper_bound"])
        }
        "large-reservoir" => {
            let df = read_table(table_dir, "max_goal_reach")?;
            let (delay, size, mean, std) = (
                ints(&df, "delay")?,
                ints(&df, "reservoir_size")?,
                floats(&df, "mean_over_seeds")?,
                floats(&df, "std_over_seeds")?,
            );
            let mut series: BTreeMap<i64, Vec<(f64, f64, f64)>> = BTreeMap::new();
            for i in 0..delay.len() {
                let n = size[i].unwrap_or(0) as f64;
                series.entry(delay[i].unwrap_or(0)).or_default().push((
                    n,
                    mean[i].unwrap_or(0.0),
                    std[i].unwrap_or(0.0),
                ));
            }
            for pts in series.values_mut() {
                pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            }
            let max_size = series.values().flatten().map(|p| p.0).fold(20.0, f64::max);
            let f = BySize {
                title: title("ridge ESFQ: goal reach against reservoir size", &seeds_label(&df)?),
                series,
                max_size,
            };
            (render(&f, &stem)?, vec!["max_goal_reach"])
        }
        "fig5.8" | "ridge-pendulum" | "input-scaling" | "narrow-starts" => {
            let df = read_table(table_dir, "max_goal_reach")?;
            let mut f = by_delay(
                &df,
                "mean_over_seeds",
                Some("std_over_seeds"),
                title("max goal reach, mean ± std", &seeds_label(&df)?),
                "max over episodes of goal reach [%]",
            )?;
            let mut used = vec!["max_goal_reach"];
            if matches!(target.name, "fig5.8" | "narrow-starts") {
                (f.bound, f.oracle) = bounds(table_dir)?;
                used.push("upper_bound");
            }
            (render(&f, &stem)?, used)
        }
        "fig5.4" | "fig5.5" | "fig5.6" => {
            let df = read_table(table_dir, "evaluations")?;
            let e = search::Evaluations::read(&df)?;
            let what = match target.name {
                "fig5.4" => "Pearson correlations",
                "fig5.5" => "where the searched values fell",
                _ => "goal reach against each parameter",
            };
            let seeds: Vec<i64> = ints(&df, "seeds")?.into_iter().flatten().collect();
            let (lo, hi) = (
                seeds.iter().copied().min().unwrap_or(0),
                seeds.iter().copied().max().unwrap_or(0),
            );
            let t = format!(
                "{} · {what} · profile {profile}, each configuration on {lo}–{hi} seeds\n{}",
                target.name, e.rule
            );
            let files = match target.name {
                "fig5.4" => render(&search::Correlations::new(t, &e), &stem)?,
                "fig5.5" => render(&search::Histograms::new(t, &e), &stem)?,
                _ => render(&search::Trends::new(t, &e), &stem)?,
            };
            (files, vec!["evaluations"])
        }
        "hpo" => {
            let df = read_table(table_dir, "evaluations")?;
            let rows = ProgressRows {
                strategy: strings(&df, "strategy")?,
                delay: ints(&df, "delay")?.into_iter().map(|d| d.unwrap_or(0)).collect(),
                search: ints(&df, "search")?.into_iter().map(|s| s.unwrap_or(0)).collect(),
                seeds: ints(&df, "seeds")?.into_iter().map(|s| s.unwrap_or(0)).collect(),
                goal: floats(&df, "mean_goal_reach_pct")?
                    .into_iter()
                    .map(|g| g.unwrap_or(0.0))
                    .collect(),
            };
            let progress = search_progress(&rows);
            let best = read_table(table_dir, "best_per_delay")?;
            let mut per_delay = incumbents(
                &strings(&best, "strategy")?,
                &ints(&best, "delay")?
                    .into_iter()
                    .map(|d| d.unwrap_or(0))
                    .collect::<Vec<_>>(),
                &floats(&best, "loss")?
                    .into_iter()
                    .map(|l| l.unwrap_or(100.0))
                    .collect::<Vec<_>>(),
            );
            // The same strategy keeps the same colour in both panels.
            per_delay.sort_by_key(|(s, _)| progress.iter().position(|(p, _)| p == s));
            let delays = per_delay.first().map_or(0, |(_, v)| v.len());
            let x_max = progress.iter().map(|(_, v)| v.len() as f64).fold(1.0, f64::max);
            let d_max = per_delay.iter().flat_map(|(_, v)| v).map(|p| p.0).fold(1.0, f64::max);
            let top = per_delay.iter().flat_map(|(_, v)| v).map(|p| p.1).fold(5.0, f64::max);
            let f = SearchProgress {
                title: title("SMAC-style (thick) vs random search", &format!("{delays} delays")),
                progress,
                per_delay,
                x_max,
                d_max,
                y_max: ((top * 1.1 / 10.0).ceil() * 10.0).min(105.0),
            };
            (render(&f, &stem)?, vec!["evaluations", "best_per_delay"])
        }
        "precision" | "nfq-sanity" | "exploration" => {
            let df = read_table(table_dir, "learning_curves")?;
            let mut delays: Vec<i64> = ints(&df, "delay")?.into_iter().flatten().collect();
            delays.sort_unstable();
            delays.dedup();
            let seeds = seeds_label(&df)?;
            let mut panels = delays
                .iter()
                .map(|&d| curves(&df, Some(d), format!("d = {d}")))
                .collect::<Result<Vec<_>>>()?;
            // One y range for all panels, just above the highest band: the learners
            // may stay far below 100 %, and a shared scale keeps panels comparable.
            let top = panels
                .iter()
                .flat_map(|c| c.series.values().flatten())
                .map(|p| p.1 + p.2)
                .fold(10.0f64, f64::max);
            let y_max = ((top * 1.1 / 10.0).ceil() * 10.0).min(105.0);
            for (i, p) in panels.iter_mut().enumerate() {
                p.y_max = y_max;
                p.legend = i == 0;
            }
            let what = match target.name {
                "precision" => "learning curves, f32 kernel vs f64 reference, mean ± std",
                "exploration" => "augmented NFQ, greedy vs ε = 0.1, mean ± std",
                _ => "no delay: NFQ and ESFQ variants, mean ± std",
            };
            let f = CurvePanels {
                title: title(what, &seeds),
                panels,
            };
            (render(&f, &stem)?, vec!["learning_curves"])
        }
        "fig5.1" | "fig5.2" => {
            let trace = best_trace(table_dir)?;
            let title = format!(
                "{} · {} d = {}, seed {}: final policy's test run · profile {profile}",
                target.name, trace.learner, trace.delay, trace.seed
            );
            let files = if target.name == "fig5.1" {
                render(&Hill { title, trace }, &stem)?
            } else {
                render(&Pendulum { title, trace }, &stem)?
            };
            (files, vec!["per_seed", "traces"])
        }
        "fig5.11" => {
            let df = read_table(table_dir, "learning_curves")?;
            let delays: Vec<i64> = ints(&df, "delay")?.into_iter().flatten().collect();
            let d = curve_delay(&delays);
            let curve = curves(&df, d, format!("learning curve, {}", seeds_label(&df)?))?;
            let trace = best_trace(table_dir)?;
            let title = format!(
                "{} · ridge ESFQ, mountain car, d = {}: seed {}'s final test run · profile {profile}",
                target.name, trace.delay, trace.seed
            );
            (
                render(&MountainCarRun { title, trace, curve }, &stem)?,
                vec!["learning_curves", "per_seed", "traces"],
            )
        }
        "fig5.9" => {
            let df = read_table(table_dir, "learning_curves")?;
            let delays: Vec<i64> = ints(&df, "delay")?.into_iter().flatten().collect();
            let d = curve_delay(&delays);
            let label = format!("learning curves at d = {}", d.map_or("?".into(), |d| d.to_string()));
            let curves = curves(&df, d, title(&label, &seeds_label(&df)?))?;
            let (learner, delay, ep, size) = (
                strings(&df, "learner")?,
                ints(&df, "delay")?,
                ints(&df, "episode")?,
                floats(&df, "mean_batch_size")?,
            );
            let mut batch: BTreeMap<String, Vec<(f64, f64)>> = BTreeMap::new();
            for i in 0..learner.len() {
                if d.is_some() && delay[i] == d {
                    batch
                        .entry(learner[i].clone())
                        .or_default()
                        .push((ep[i].unwrap_or(0) as f64, size[i].unwrap_or(0.0)));
                }
            }
            (
                render(&CurvesWithBatch { curves, batch }, &stem)?,
                vec!["learning_curves"],
            )
        }
        "fig5.10" => {
            let df = read_table(table_dir, "per_seed")?;
            let (learner, delay, first) = (
                strings(&df, "learner")?,
                ints(&df, "delay")?,
                floats(&df, "first_episode_80")?,
            );
            let mut series: BTreeMap<String, Vec<(f64, Option<f64>)>> = BTreeMap::new();
            let mut x_max: f64 = 1.0;
            for i in 0..learner.len() {
                let d = delay[i].unwrap_or(0) as f64;
                x_max = x_max.max(d);
                series.entry(learner[i].clone()).or_default().push((d, first[i]));
            }
            let seeds = read_table(table_dir, "episodes_to_80")?;
            let f = ToEighty {
                title: title("episodes to 80 % goal reach (each dot a seed)", &seeds_label(&seeds)?),
                series,
                x_max,
                within: crate::aggregate::EPISODES_TO_80_WITHIN as f64,
            };
            (render(&f, &stem)?, vec!["per_seed", "episodes_to_80"])
        }
        "fig5.3" => {
            let long = read_table(table_dir, "matrices")?;
            let spectra = read_table(table_dir, "matrix_spectra")?;
            let (panel, row, col, w) = (
                strings(&long, "panel")?,
                ints(&long, "row")?,
                ints(&long, "col")?,
                floats(&long, "weight")?,
            );
            let mut panels = Vec::new();
            let (names, sizes, rhos, zeros) = (
                strings(&spectra, "panel")?,
                ints(&spectra, "size")?,
                floats(&spectra, "spectral_radius")?,
                floats(&spectra, "zero_fraction")?,
            );
            for k in 0..names.len() {
                let n = sizes[k].unwrap_or(0) as usize;
                let mut m = vec![0.0; n * n];
                for i in 0..panel.len() {
                    if panel[i] == names[k] {
                        m[row[i].unwrap_or(0) as usize * n + col[i].unwrap_or(0) as usize] = w[i].unwrap_or(0.0);
                    }
                }
                panels.push((names[k].clone(), n, m, rhos[k].unwrap_or(0.0), zeros[k].unwrap_or(0.0)));
            }
            let f = Matrices {
                title: format!("{} · reservoir weight matrices W, 20 units (no learning)", target.name),
                panels,
            };
            (render(&f, &stem)?, vec!["matrices", "matrix_spectra"])
        }
        "tab5.1" => {
            let df = read_table(table_dir, "search_space")?;
            let (name, values, optimized, when, key) = (
                strings(&df, "parameter")?,
                strings(&df, "values")?,
                df.column("optimized")?
                    .bool()?
                    .iter()
                    .map(|b| b.unwrap_or(false))
                    .collect::<Vec<_>>(),
                strings(&df, "only_with_readout")?,
                strings(&df, "config_key")?,
            );
            let mut md = format!(
                "<!-- generated by `cargo xtask reproduce tab5.1` from experiments/hpo.toml; do not edit -->\n\n\
                 Table 5.1 (profile {profile}): the searched echo state parameters.\n\n\
                 | parameter | values | searched | config key |\n|---|---|---|---|\n"
            );
            for i in 0..name.len() {
                let cond = if when[i].is_empty() {
                    String::new()
                } else {
                    format!(" (only with a {} readout)", when[i])
                };
                md.push_str(&format!(
                    "| {} | {}{cond} | {} | `{}` |\n",
                    name[i],
                    values[i],
                    if optimized[i] { "yes" } else { "no" },
                    key[i]
                ));
            }
            std::fs::create_dir_all(out_dir)?;
            let path = with_suffix(&stem, "md");
            std::fs::write(&path, md)?;
            (vec![path], vec!["search_space"])
        }
        other => return Err(anyhow!("no drawing function for {other} yet")),
    };
    let mut all = files;
    all.push(sidecar(&stem, target, profile, table_dir, &tables)?);
    Ok(all)
}

#[cfg(test)]
mod legend_tests {
    use super::*;

    fn name(p: SeriesLabelPosition) -> &'static str {
        match p {
            SeriesLabelPosition::UpperRight => "upper right",
            SeriesLabelPosition::UpperMiddle => "upper middle",
            SeriesLabelPosition::UpperLeft => "upper left",
            SeriesLabelPosition::MiddleRight => "middle right",
            SeriesLabelPosition::MiddleMiddle => "middle middle",
            SeriesLabelPosition::LowerRight => "lower right",
            _ => "other",
        }
    }

    #[test]
    fn the_legend_avoids_what_it_would_hide() {
        let labels = ["a label of twenty-five c", "b", "c"];
        let at = |lines: &[Vec<(f64, f64)>]| {
            name(clearest_legend_position(
                lines,
                (0.0, 31.0),
                (0.0, 105.0),
                (900.0, 520.0),
                &labels,
            ))
        };
        // A curve falling from the upper left leaves the upper right free: kept there.
        assert_eq!(at(&[vec![(1.0, 100.0), (5.0, 50.0), (30.0, 0.0)]]), "upper right");
        // A ceiling along the top that drops at the right end (fig 5.7 on near-upright
        // starts) above learners near the bottom: only the middle is free.
        let mut ceiling: Vec<(f64, f64)> = (1..=27).map(|d| (d as f64, 100.0)).collect();
        ceiling.extend([(28.0, 87.0), (29.0, 70.0), (30.0, 58.0)]);
        let learner: Vec<(f64, f64)> = (1..=30).map(|d| (d as f64, 10.0)).collect();
        assert_eq!(at(&[ceiling, learner]), "middle middle");
        // Lines across the top and the middle: the lower row is free, its right first.
        let across = |y: f64| vec![(0.0, y), (31.0, y)];
        assert_eq!(at(&[across(100.0), across(52.0)]), "lower right");
        // Nothing drawn: the default.
        assert_eq!(at(&[]), "upper right");
    }
}

#[cfg(test)]
mod colour_tests {
    use super::*;

    #[test]
    fn main_learners_keep_their_colour_and_others_take_free_ones() {
        let a = learner_colours(&["esfq", "nfq-delay-line"]);
        let b = learner_colours(&["esfq-searched", "esfq", "ridge-n20", "nfq-delay-line", "ridge-n100"]);
        assert_eq!((a[0], a[1]), (b[1], b[3]));
        let all: Vec<RGBColor> = b.clone();
        for (i, c) in all.iter().enumerate() {
            assert!(!all[..i].contains(c), "two learners of one figure share a colour");
        }
    }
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
mod tests {
    use super::*;
    use crate::targets::TARGETS;

    fn png_size(path: &Path) -> (u32, u32) {
        let b = std::fs::read(path).unwrap();
        assert_eq!(&b[1..4], b"PNG");
        let be = |i: usize| u32::from_be_bytes(b[i..i + 4].try_into().unwrap());
        (be(16), be(20))
    }

    /// Small hand-made tables in the aggregated layout.
    fn tables(dir: &Path) {
        use crate::aggregate::write;
        let learners = || ["esfq", "esfq", "nfq", "nfq"].map(String::from).to_vec();
        let mut max = df!(
            "experiment" => vec!["e".to_string(); 4], "learner" => learners(), "delay" => [1i64, 27, 1, 27],
            "seeds" => [2u32, 2, 2, 2], "max_over_seeds" => [90.0, 40.0, 70.0, 10.0],
            "mean_over_seeds" => [80.0, 30.0, 60.0, 5.0], "std_over_seeds" => [5.0, 10.0, 3.0, 1.0],
            "min_over_seeds" => [70.0, 20.0, 57.0, 4.0], "reservoir_size" => [20i64, 20, 100, 100],
        )
        .unwrap();
        write(dir, "max_goal_reach", &mut max).unwrap();
        let mut curves = df!(
            "experiment" => vec!["e".to_string(); 4], "learner" => learners(), "delay" => [27i64, 27, 27, 27],
            "episode" => [1i64, 2, 1, 2], "seeds" => [2u32, 2, 2, 2], "mean_goal_reach_pct" => [10.0, 30.0, 5.0, 8.0],
            "std_goal_reach_pct" => [2.0, 4.0, 1.0, 1.0], "mean_batch_size" => [10.0, 20.0, 10.0, 20.0],
        )
        .unwrap();
        write(dir, "learning_curves", &mut curves).unwrap();
        let mut per_seed = df!(
            "experiment" => vec!["e".to_string(); 4], "learner" => learners(), "delay" => [1i64, 27, 1, 27],
            "seed" => [0i64, 0, 0, 0], "max_goal_reach_pct" => [90.0, 40.0, 85.0, 10.0],
            "final_goal_reach_pct" => [88.0, 30.0, 80.0, 5.0],
            "first_episode_80" => [Some(12i64), None, Some(40), None], "cell_key" => ["a", "b", "c", "d"].map(String::from).to_vec(),
        )
        .unwrap();
        write(dir, "per_seed", &mut per_seed).unwrap();
        // One recorded run (esfq, d = 1, seed 0) with the series of both plants.
        let names = ["s_m", "s_dot_m_s", "theta_rad", "x_m", "applied_force_n", "f0", "f1"];
        let (mut t, mut series, mut value) = (vec![], vec![], vec![]);
        for k in 0..30i64 {
            for (j, n) in names.iter().enumerate() {
                t.push(k);
                series.push(n.to_string());
                value.push(((k as f64) * 0.1 + j as f64).sin() * 0.4);
            }
        }
        let rows = t.len();
        let mut traces = df!(
            "experiment" => vec!["e".to_string(); rows], "learner" => vec!["esfq".to_string(); rows],
            "delay" => vec![1i64; rows], "seed" => vec![0i64; rows], "t" => t, "series" => series, "value" => value,
        )
        .unwrap();
        write(dir, "traces", &mut traces).unwrap();
        let mut space = df!(
            "parameter" => ["spectral radius"].map(String::from).to_vec(), "values" => ["[0, 1]"].map(String::from).to_vec(),
            "kind" => ["real"].map(String::from).to_vec(), "optimized" => [true],
            "only_with_readout" => [""].map(String::from).to_vec(),
            "config_key" => ["memory.spectral_radius"].map(String::from).to_vec(),
            "description" => ["memory"].map(String::from).to_vec(),
        )
        .unwrap();
        write(dir, "search_space", &mut space).unwrap();
        let mut to80 = df!(
            "experiment" => vec!["e".to_string(); 4], "learner" => learners(), "delay" => [1i64, 27, 1, 27],
            "seeds" => [1u32, 1, 1, 1], "seeds_reached" => [1u32, 0, 1, 0],
        )
        .unwrap();
        write(dir, "episodes_to_80", &mut to80).unwrap();
        let decl = crate::experiment::MatrixDecl {
            name: "normal".into(),
            seed: 0,
            reservoir: esfq::esn::ReservoirParams {
                size: 5,
                ..Default::default()
            },
        };
        let (mut long, mut spectra) = crate::aggregate::matrices(&[decl]).unwrap();
        write(dir, "matrices", &mut long).unwrap();
        write(dir, "matrix_spectra", &mut spectra).unwrap();
        let mut evaluations = df!(
            "strategy" => ["smac", "smac", "random", "random"].map(String::from).to_vec(),
            "delay" => [1i64, 1, 5, 5], "search" => [0i64, 0, 0, 0], "trial" => [0i64, 1, 0, 1],
            "seeds" => [1i64, 2, 1, 3],
            "mean_goal_reach_pct" => [5.0, 12.0, 3.0, 4.0], "max_goal_reach_pct" => [20.0, 85.0, 9.0, 11.0],
            "loss" => [95.0, 88.0, 97.0, 96.0], "spectral_radius" => [0.1, 0.5, 0.9, 0.3],
            "leaking_rate" => [0.2, 0.4, 0.6, 0.8], "size" => [10.0, 20.0, 50.0, 200.0],
            "reservoir_sparsity" => [0.3, 0.5, 0.7, 0.9], "input_sparsity" => [0.9, 0.7, 0.5, 0.3],
        )
        .unwrap();
        write(dir, "evaluations", &mut evaluations).unwrap();
        let mut best = df!(
            "strategy" => ["smac", "random", "smac", "random"].map(String::from).to_vec(),
            "delay" => [1i64, 1, 5, 5], "trial" => [1i64, 0, 0, 1], "seeds" => [2i64, 1, 1, 3],
            "loss" => [88.0, 97.0, 95.0, 96.0],
        )
        .unwrap();
        write(dir, "best_per_delay", &mut best).unwrap();
        let mut bound = df!("delay" => [1i64, 27], "plant" => ["cartpole", "cartpole"].map(String::from).to_vec(),
            "reachable_pct" => [100.0, 0.0], "oracle_beam_pct" => [99.0, 0.0])
        .unwrap();
        write(dir, "upper_bound", &mut bound).unwrap();
    }

    #[test]
    fn every_listed_figure_draws_from_small_tables_at_the_declared_size() {
        let dir = std::env::temp_dir().join(format!("xtask-fig-{}", std::process::id()));
        let (tdir, fdir) = (dir.join("tables"), dir.join("figures"));
        tables(&tdir);
        for t in TARGETS.iter().filter(|t| has_figure(t.name)) {
            let files = draw(t, "test", &tdir, &fdir).unwrap_or_else(|e| panic!("{}: {e:#}", t.name));
            if t.name == "tab5.1" {
                let md = std::fs::read_to_string(&files[0]).unwrap();
                assert!(
                    md.contains("| spectral radius | [0, 1] | yes | `memory.spectral_radius` |"),
                    "{md}"
                );
                continue;
            }
            assert_eq!(png_size(&files[0]), SIZE, "{}", t.name);
            let svg = std::fs::read_to_string(&files[1]).unwrap();
            assert!(svg.contains("<svg") && svg.len() > 1000, "{}", t.name);
            let side: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&files[2]).unwrap()).unwrap();
            assert_eq!(side["figure"], t.name);
            assert!(!side["tables"].as_array().unwrap().is_empty());
        }
    }

    #[test]
    fn fig5_9_shows_delay_27_or_else_the_largest() {
        assert_eq!(curve_delay(&[1, 27, 30]), Some(27));
        assert_eq!(curve_delay(&[1, 10]), Some(10));
        assert_eq!(curve_delay(&[]), None);
    }
}
