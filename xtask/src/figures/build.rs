//! One function per drawable target: read its tables, build its figure, render it.
//! Each returns the files written and the tables they were drawn from (for the
//! sidecar); `draw` in the module above dispatches a target to its function.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::Result;

use super::charts::{BySize, CurvePanels, CurvesWithBatch, SearchProgress, ToEighty};
use super::runs::{Hill, MountainCarRun, Pendulum, best_trace};
use super::*;

/// What one target's drawing needs: its name and profile, where its tables are and
/// where its files go (`stem` + extension).
#[derive(Clone, Copy)]
pub(super) struct Job<'a> {
    pub(super) name: &'a str,
    pub(super) profile: &'a str,
    pub(super) table_dir: &'a Path,
    pub(super) out_dir: &'a Path,
    pub(super) stem: &'a Path,
}

impl Job<'_> {
    /// `<target> · <what> · profile <profile>, <seeds>`.
    pub(super) fn title(&self, what: &str, seeds: &str) -> String {
        format!("{} · {what} · profile {}, {seeds}", self.name, self.profile)
    }
}

/// The thesis' statement for fig 5.7, drawn at its level.
pub(super) const THESIS_90: &str = "thesis: ESFQ's best run > 90 % at every delay";

/// The files drawn and the tables they were drawn from.
pub(super) type Drawn = (Vec<PathBuf>, Vec<&'static str>);

/// Fig 5.7: the best run's goal reach per delay, with the ceiling and the oracle.
pub(super) fn fig5_7(job: &Job) -> Result<Drawn> {
    let df = read_table(job.table_dir, "max_goal_reach")?;
    let mut f = by_delay(
        &df,
        "max_over_seeds",
        Bars::None,
        job.title("best run's max goal reach", &seeds_label(&df)?),
        "max over seeds and episodes of goal reach [%]",
    )?;
    (f.bound, f.oracle) = bounds(job.table_dir)?;
    f.floor = floor(job.table_dir)?;
    f.thesis = Some((90.0, THESIS_90));
    f.zoom = Some(10.0);
    let mut files = render_main_and_all(&f, job.stem, &all_stem(job, ""))?;
    // What the verdict reads: the best seed's best-episode policy on the held-out starts.
    if has_values(&df, "max_held_out_best") {
        let mut h = by_delay(
            &df,
            "max_held_out_best",
            Bars::None,
            job.title(
                "held-out goal reach, best seed's best-episode policy",
                &seeds_label(&df)?,
            ),
            "max over seeds of held-out goal reach [%]",
        )?;
        (h.bound, h.oracle) = bounds(job.table_dir)?;
        h.floor = floor_held_out(job.table_dir)?;
        h.thesis = Some((90.0, THESIS_90));
        h.zoom = Some(10.0);
        files.extend(render_main_and_all(
            &h,
            &held_out_stem(job),
            &all_stem(job, "-held-out"),
        )?);
    }
    Ok((files, vec!["max_goal_reach", "upper_bound", "floors"]))
}

/// Main panels span d ≤ the zoom (10), where something happens, with the zoom's
/// fitted y axis beside; the whole range (d = 0–30, the thesis' layout) is drawn too,
/// at `all`, for the appendix. Without a zoom, or when the delays end inside it, one
/// figure.
pub(super) fn render_main_and_all(f: &super::charts::ByDelay, stem: &Path, all: &Path) -> Result<Vec<PathBuf>> {
    match f.zoom {
        Some(z) if f.x_max > z => {
            let mut files = render(&f.up_to(z), stem)?;
            files.extend(render(f, all)?);
            Ok(files)
        }
        _ => render(f, stem),
    }
}

/// `<target><part>-all-<profile>`: a figure over every delay, for the appendix.
pub(super) fn all_stem(job: &Job, part: &str) -> PathBuf {
    job.out_dir.join(format!("{}{part}-all-{}", job.name, job.profile))
}

/// `<target>-held-out-<profile>`: the figure of the held-out figures beside the main one.
fn held_out_stem(job: &Job) -> PathBuf {
    job.out_dir.join(format!("{}-held-out-{}", job.name, job.profile))
}

/// §5.5.3: ridge ESFQ's goal reach against the reservoir size, a line per delay.
pub(super) fn large_reservoir(job: &Job) -> Result<Drawn> {
    let df = read_table(job.table_dir, "max_goal_reach")?;
    let (delay, size, mean, std) = (
        ints(&df, "delay")?,
        ints(&df, "reservoir_size")?,
        floats(&df, "mean_over_seeds")?,
        floats(&df, "std_over_seeds")?,
    );
    let mut series: BTreeMap<i64, Vec<(f64, f64, f64)>> = BTreeMap::new();
    for i in 0..delay.len() {
        let n = size[i].unwrap_or(0) as f64;
        series
            .entry(delay[i].unwrap_or(0))
            .or_default()
            .push((n, mean[i].unwrap_or(0.0), std[i].unwrap_or(0.0)));
    }
    for pts in series.values_mut() {
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    let max_size = series.values().flatten().map(|p| p.0).fold(20.0, f64::max);
    let f = BySize {
        title: job.title(
            if job.table_dir.join("grid_choice.parquet").exists() {
                "ridge ESFQ (β chosen per size from a grid): goal reach against reservoir size"
            } else {
                "ridge ESFQ: goal reach against reservoir size"
            },
            &seeds_label(&df)?,
        ),
        series,
        max_size,
    };
    Ok((render(&f, job.stem)?, vec!["max_goal_reach"]))
}

/// Fig 5.8 and the other per-delay comparisons: mean ± std over seeds per delay.
pub(super) fn mean_by_delay(job: &Job) -> Result<Drawn> {
    // Fig 5.8 and narrow-starts are judged on bootstrap intervals of the mean, and
    // draw those; the others draw mean ± std.
    let judged = matches!(job.name, "fig5.8" | "narrow-starts");
    let (table, value, bars, what) = if judged {
        (
            "bootstrap_means",
            "mean_max_goal_reach_pct",
            Bars::Interval("ci95_low", "ci95_high"),
            "max goal reach, mean over seeds and 95 % bootstrap-t interval",
        )
    } else {
        (
            "max_goal_reach",
            "mean_over_seeds",
            Bars::Spread("std_over_seeds"),
            "max goal reach, mean ± std",
        )
    };
    let df = read_table(job.table_dir, table)?;
    let mut f = by_delay(
        &df,
        value,
        bars,
        job.title(what, &seeds_label(&df)?),
        "max over episodes of goal reach [%]",
    )?;
    let mut used = vec![table];
    if judged {
        (f.bound, f.oracle) = bounds(job.table_dir)?;
        f.floor = floor(job.table_dir)?;
        used.extend(["upper_bound", "floors"]);
        // A zoom on d <= 10 also puts the legend outside every plotting area: on the
        // near-upright starts the ceiling runs along the top and the curves fill the
        // middle, and no place inside the chart hides nothing.
        if job.name == "fig5.8" || job.name == "narrow-starts" {
            f.zoom = Some(10.0);
        }
    }
    // Near-upright starts are where the claim is possible up to d = 27: their main
    // panel keeps every delay.
    let split = job.name != "narrow-starts";
    let mut files = if split {
        render_main_and_all(&f, job.stem, &all_stem(job, ""))?
    } else {
        render(&f, job.stem)?
    };
    // The held-out means with their intervals, which the verdicts read.
    if judged && has_values(&df, "mean_held_out_best_pct") {
        let mut h = by_delay(
            &df,
            "mean_held_out_best_pct",
            Bars::Interval("held_out_ci95_low", "held_out_ci95_high"),
            job.title(
                "held-out goal reach of the best-episode policies, mean, 95 % interval",
                &seeds_label(&df)?,
            ),
            "held-out goal reach [%]",
        )?;
        (h.bound, h.oracle) = bounds(job.table_dir)?;
        h.floor = floor_held_out(job.table_dir)?;
        h.zoom = Some(10.0);
        files.extend(if split {
            render_main_and_all(&h, &held_out_stem(job), &all_stem(job, "-held-out"))?
        } else {
            render(&h, &held_out_stem(job))?
        });
    }
    Ok((files, used))
}

/// Fig 5.4–5.6: what the search's evaluations say about its parameters.
pub(super) fn search_evaluations(job: &Job) -> Result<Drawn> {
    search_figure(job, job.name)
}

/// Figure `fig` (fig5.4, fig5.5 or fig5.6) of the search target `job.name`.
fn search_figure(job: &Job, fig: &str) -> Result<Drawn> {
    let profile = job.profile;
    let df = read_table(job.table_dir, "evaluations")?;
    let e = search::Evaluations::read(&df)?;
    let what = match fig {
        "fig5.4" => "Pearson correlations",
        "fig5.5" => "where the searched values fell",
        _ => "goal reach against each parameter",
    };
    let seeds: Vec<i64> = ints(&df, "seeds")?.into_iter().flatten().collect();
    let (lo, hi) = (
        seeds.iter().copied().min().unwrap_or(0),
        seeds.iter().copied().max().unwrap_or(0),
    );
    let name = if job.name == fig {
        fig.to_string()
    } else {
        format!("{} · {fig}", job.name)
    };
    let t = format!(
        "{name} · {what} · profile {profile}, each configuration on {lo}–{hi} seeds\n{}",
        e.rule
    );
    let files = match fig {
        "fig5.4" => render(&search::Correlations::new(t, &e), job.stem)?,
        "fig5.5" => render(&search::Histograms::new(t, &e), job.stem)?,
        _ => render(&search::Trends::new(t, &e), job.stem)?,
    };
    Ok((files, vec!["evaluations"]))
}

/// The search's progress: best so far against proposals, and each search's incumbent per delay.
pub(super) fn hpo(job: &Job) -> Result<Drawn> {
    let df = read_table(job.table_dir, "evaluations")?;
    // Progress is over trained configurations: one screened out before training
    // (`excluded`) does not count against the budget.
    let df = if df.schema().contains("status") {
        use polars_lazy::prelude::{IntoLazy, col, lit};
        df.lazy().filter(col("status").neq(lit("excluded"))).collect()?
    } else {
        df
    };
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
    let best = read_table(job.table_dir, "best_per_delay")?;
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
        title: job.title("SMAC-style (thick) vs random search", &format!("{delays} delays")),
        progress,
        per_delay,
        x_max,
        d_max,
        y_max: ((top * 1.1 / 10.0).ceil() * 10.0).min(105.0),
    };
    Ok((render(&f, job.stem)?, vec!["evaluations", "best_per_delay"]))
}

/// A search of ours (`hpo-working`, `hpo-working-extended`): its progress, and fig
/// 5.4-5.6 drawn from its evaluations as `<target>-fig5.N-<profile>`.
pub(super) fn hpo_with_figures(job: &Job) -> Result<Drawn> {
    let (mut files, mut used) = hpo(job)?;
    for fig in ["fig5.4", "fig5.5", "fig5.6"] {
        let stem = job.out_dir.join(format!("{}-{fig}-{}", job.name, job.profile));
        let sub = Job { stem: &stem, ..*job };
        let (f, u) = search_figure(&sub, fig)?;
        files.extend(f);
        used.extend(u);
    }
    used.dedup();
    Ok((files, used))
}

/// Learning curves, one panel per delay (precision, nfq-sanity, exploration).
pub(super) fn curve_panels(job: &Job) -> Result<Drawn> {
    let df = read_table(job.table_dir, "learning_curves")?;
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
    let what = match job.name {
        "precision" => "learning curves, f32 kernel vs f64 reference, mean ± std",
        "exploration" => "augmented NFQ, greedy vs ε = 0.1, mean ± std",
        "nfq-sanity" => "no delay: NFQ and ESFQ variants, mean ± std",
        _ => "learning curves, mean ± std",
    };
    let f = CurvePanels {
        title: job.title(what, &seeds),
        panels,
    };
    Ok((render(&f, job.stem)?, vec!["learning_curves"]))
}

/// CLSquare's NFQ demo (issue 18): the learning curves on our test set (inside the
/// goal at the last cycle), on the demo's own test (10 starts of 500 cycles), and the
/// share of our test's cycles spent in the goal.
pub(super) fn nfq_reference(job: &Job) -> Result<Drawn> {
    let df = read_table(job.table_dir, "learning_curves")?;
    // Each seed's curve under the mean: one seed of ten learned, and a mean ± std
    // over ten seeds hides which.
    let episodes = read_table(job.table_dir, "episodes")?;
    let seeds = seeds_label(&df)?;
    let mut panels = Vec::new();
    for (title, measure) in [
        ("our test: in the goal at the end", "goal_reach_pct"),
        ("CLSquare's test: in the goal at the end", "second_goal_reach_pct"),
        ("our test: share of cycles in the goal", "goal_time_pct"),
    ] {
        // The first always; the others where the runs record them.
        if !panels.is_empty() && df.column(&format!("mean_{measure}")).is_err() {
            continue;
        }
        let mut p = curves_of(&df, None, title.into(), measure)?;
        p.legend = panels.is_empty();
        p.seeds = per_seed_curves(&episodes, measure)?;
        panels.push(p);
    }
    let f = CurvePanels {
        title: job.title("CLSquare's NFQ cart-pole demo, mean ± std and each seed", &seeds),
        panels,
    };
    Ok((render(&f, job.stem)?, vec!["learning_curves", "episodes"]))
}

/// A declared experiment run under its own name: goal reach against delay (mean over
/// seeds with its bootstrap interval), and beside it `<name>-curves-<profile>` with
/// the learning curves, one panel per delay.
pub(super) fn generic(job: &Job) -> Result<Drawn> {
    let df = read_table(job.table_dir, "bootstrap_means")?;
    let f = by_delay(
        &df,
        "mean_max_goal_reach_pct",
        Bars::Interval("ci95_low", "ci95_high"),
        job.title(
            "max goal reach, mean over seeds and 95 % bootstrap-t interval",
            &seeds_label(&df)?,
        ),
        "max over episodes of goal reach [%]",
    )?;
    let mut files = render(&f, job.stem)?;
    let curves_stem = job.out_dir.join(format!("{}-curves-{}", job.name, job.profile));
    let curves_job = Job {
        stem: &curves_stem,
        ..*job
    };
    files.extend(curve_panels(&curves_job)?.0);
    Ok((files, vec!["bootstrap_means", "learning_curves"]))
}

/// Fig 5.1 and 5.2: the best seed's recorded final test run.
pub(super) fn test_run(job: &Job) -> Result<Drawn> {
    let profile = job.profile;
    let trace = best_trace(job.table_dir)?;
    let title = format!(
        "{} · {} d = {}, seed {}: final policy's test run · profile {profile}",
        job.name, trace.learner, trace.delay, trace.seed
    );
    let files = if job.name == "fig5.1" {
        render(&Hill { title, trace }, job.stem)?
    } else {
        render(&Pendulum { title, trace }, job.stem)?
    };
    Ok((files, vec!["per_seed", "traces"]))
}

/// Fig 5.11: ridge ESFQ on the mountain car, its learning curve and a test run.
pub(super) fn fig5_11(job: &Job) -> Result<Drawn> {
    let profile = job.profile;
    let df = read_table(job.table_dir, "learning_curves")?;
    let delays: Vec<i64> = ints(&df, "delay")?.into_iter().flatten().collect();
    let d = curve_delay(&delays);
    let curve = curves(&df, d, format!("learning curve, {}", seeds_label(&df)?))?;
    let trace = best_trace(job.table_dir)?;
    let title = format!(
        "{} · ridge ESFQ, mountain car, d = {}: seed {}'s final test run · profile {profile}",
        job.name, trace.delay, trace.seed
    );
    Ok((
        render(&MountainCarRun { title, trace, curve }, job.stem)?,
        vec!["learning_curves", "per_seed", "traces"],
    ))
}

/// Fig 5.9: learning curves at delay 27 (or the largest run), with the batch size.
pub(super) fn fig5_9(job: &Job) -> Result<Drawn> {
    let df = read_table(job.table_dir, "learning_curves")?;
    let delays: Vec<i64> = ints(&df, "delay")?.into_iter().flatten().collect();
    let d = curve_delay(&delays);
    let label = format!("learning curves at d = {}", d.map_or("?".into(), |d| d.to_string()));
    let mut curves = curves(&df, d, job.title(&label, &seeds_label(&df)?))?;
    // Where almost no start survives the delay the curves sit near 0: the axis ends
    // just above the highest band and the ceiling, so that both can be read.
    let (bound, _) = bounds(job.table_dir)?;
    curves.ceiling = d.and_then(|d| bound.iter().find(|p| p.0 == d as f64).map(|p| p.1));
    let top = curves
        .series
        .values()
        .flatten()
        .map(|p| p.1 + p.2)
        .chain(curves.ceiling)
        .fold(4.0f64, f64::max);
    curves.y_max = ((top * 1.2 / 5.0).ceil() * 5.0).min(105.0);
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
    Ok((
        render(&CurvesWithBatch { curves, batch }, job.stem)?,
        vec!["learning_curves", "upper_bound"],
    ))
}

/// Fig 5.10: episodes to 80 % goal reach, a dot per seed.
pub(super) fn fig5_10(job: &Job) -> Result<Drawn> {
    let df = read_table(job.table_dir, "per_seed")?;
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
    let seeds = read_table(job.table_dir, "episodes_to_80")?;
    let f = ToEighty {
        title: job.title("episodes to 80 % goal reach (each dot a seed)", &seeds_label(&seeds)?),
        series,
        x_max,
        within: crate::aggregate::EPISODES_TO_80_WITHIN as f64,
    };
    Ok((render(&f, job.stem)?, vec!["per_seed", "episodes_to_80"]))
}
