//! The figures of the readings studies: the sensitivity study's forest plots, the
//! literal-path audit's (the same builder), the ablation of the second reading, and the
//! second and working readings, each set below the literal one. Split from `build.rs`, whose helpers and
//! job they use.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::Result;

use super::build::{Drawn, Job, THESIS_90, all_stem, fig5_9, fig5_10};
use super::charts::{ByDelay, Stacked};
use super::forest::Effects;
use super::*;

/// One panel per learner, in first-seen order: each arm's bars over delay.
type LearnerPanels = Vec<(String, BTreeMap<String, Vec<BarPoint>>)>;

/// The sensitivity study (issue 18): per learner, each factor's paired effect on the
/// mean best goal reach against the literal reading, with its 95 % interval, over delay
/// (`sensitivity-<profile>`); and the same for the best episode's policy on the
/// held-out starts (`sensitivity-held-out-<profile>`), the measure the second
/// reading's rule judges and the write-up quotes.
pub(super) fn sensitivity(job: &Job) -> Result<Drawn> {
    let df = read_table(job.table_dir, "sensitivity")?;
    let mut files = effects(
        job,
        &df,
        "best",
        "effect of each reading on the mean best goal reach (factor − literal, 95 % interval)",
        job.stem,
    )?;
    let held_out_stem = job.out_dir.join(format!("{}-held-out-{}", job.name, job.profile));
    files.extend(effects(
        job,
        &df,
        "held_out_best",
        "effect of each reading on held-out goal reach, best policy (factor − literal, 95 % interval)",
        &held_out_stem,
    )?);
    Ok((files, vec!["sensitivity"]))
}

/// One figure of the sensitivity table's rows of `measure`: a panel per learner.
fn effects(job: &Job, df: &DataFrame, measure: &str, what: &str, stem: &Path) -> Result<Vec<PathBuf>> {
    let (learner, factor, delay, measures) = (
        strings(df, "learner")?,
        strings(df, "factor")?,
        ints(df, "delay")?,
        strings(df, "measure")?,
    );
    let (m, lo, hi, n) = (
        floats(df, "mean_difference_pct")?,
        floats(df, "ci95_low")?,
        floats(df, "ci95_high")?,
        ints(df, "pairs")?,
    );
    let mut panels: LearnerPanels = Vec::new();
    let mut pairs = 0;
    for i in 0..learner.len() {
        if measures[i] != measure {
            continue;
        }
        pairs = pairs.max(n[i].unwrap_or(0));
        if !panels.iter().any(|p| p.0 == learner[i]) {
            panels.push((learner[i].clone(), BTreeMap::new()));
        }
        let panel = panels.iter_mut().find(|p| p.0 == learner[i]).expect("pushed");
        let (l, h) = (lo[i].unwrap_or(f64::NAN), hi[i].unwrap_or(f64::NAN));
        panel.1.entry(factor[i].clone()).or_default().push((
            delay[i].unwrap_or(0) as f64,
            m[i].unwrap_or(0.0),
            (l.is_finite() && h.is_finite()).then_some((l, h)),
        ));
    }
    if panels.is_empty() {
        anyhow::bail!(
            "{}: the sensitivity table has no row of measure {measure}",
            job.table_dir.display()
        );
    }
    let f = Effects {
        title: job.title(what, &format!("{pairs} seed pairs per point")),
        panels,
        range: None,
        x_desc: "effect [points of goal reach]",
        label_width: 120,
    };
    render_sized(&f, stem, f.size())
}

/// The ablation of the second reading (issue 38): per learner, each arm's held-out
/// mean with its 95 % interval, one marker per delay (`ablation-<profile>`), and each
/// arm's difference to the second reading (`ablation-difference-<profile>`; paired
/// by seed for the computed arms, independent samples for the literal reading).
pub(super) fn ablation(job: &Job) -> Result<Drawn> {
    /// Room for "second-without-queue-first-choice" at the labels' 12 px.
    const ABLATION_LABELS: u32 = 215;
    let df = read_table(job.table_dir, "ablation")?;
    let (learner, arm, delay, seeds) = (
        strings(&df, "learner")?,
        strings(&df, "arm")?,
        ints(&df, "delay")?,
        ints(&df, "seeds")?,
    );
    let panels_of = |value: &str, low: &str, high: &str| -> Result<LearnerPanels> {
        let (v, lo, hi) = (floats(&df, value)?, floats(&df, low)?, floats(&df, high)?);
        let mut panels: Vec<(String, BTreeMap<String, Vec<BarPoint>>)> = Vec::new();
        for i in 0..learner.len() {
            let Some(m) = v[i] else { continue };
            if !panels.iter().any(|p| p.0 == learner[i]) {
                panels.push((learner[i].clone(), BTreeMap::new()));
            }
            let panel = panels.iter_mut().find(|p| p.0 == learner[i]).expect("pushed");
            let bar = lo[i].zip(hi[i]).filter(|(l, h)| l.is_finite() && h.is_finite());
            panel
                .1
                .entry(arm[i].clone())
                .or_default()
                .push((delay[i].unwrap_or(0) as f64, m, bar));
        }
        Ok(panels)
    };
    let n = seeds.iter().flatten().copied().max().unwrap_or(0);
    let means = Effects {
        title: job.title(
            "held-out goal reach of the best episodes' policies per arm (mean, 95 % interval)",
            &format!("up to {n} seeds per point"),
        ),
        panels: panels_of("held_out_mean_pct", "ci95_low", "ci95_high")?,
        range: Some((0.0, 100.0)),
        x_desc: "held-out goal reach [%]",
        label_width: ABLATION_LABELS,
    };
    let mut files = render(&means, job.stem)?;
    let diff = Effects {
        title: job.title(
            "difference to the second reading (arm − second, 95 % interval)",
            &format!("up to {n} seeds per point"),
        ),
        panels: panels_of(
            "difference_to_second_pct",
            "difference_ci95_low",
            "difference_ci95_high",
        )?,
        range: None,
        x_desc: "difference [points of held-out goal reach]",
        label_width: ABLATION_LABELS,
    };
    let diff_stem = job.out_dir.join(format!("{}-difference-{}", job.name, job.profile));
    files.extend(render(&diff, &diff_stem)?);
    Ok((files, vec!["ablation"]))
}

/// A reading of the thesis' experiment (`second-reading`, issue 18; `working-reading`,
/// issue 38), in five figures: fig 5.8's means with their intervals
/// (`<target>-<profile>`), fig 5.7's best runs (`<target>-max-<profile>`) and the
/// held-out means (`<target>-held-out-<profile>`), each under the literal reading (fig
/// 5.8's and fig 5.7's own tables, same profile) above this one, each reading with its
/// own ceiling, oracle and floor; and under this reading fig 5.9's learning curves
/// (`-curves-`) and fig 5.10's episodes to 80 % (`-to80-`).
pub(super) fn reading(job: &Job) -> Result<Drawn> {
    // "second-reading" → "second reading": the row label of this target's reading.
    let label = job.name.replace('-', " ");
    let literal8 = sibling(job, "fig5.8");
    let literal7 = sibling(job, "fig5.7");
    let mean_row = |dir: &Path, reading: &str| -> Result<ByDelay> {
        let df = read_table(dir, "bootstrap_means")?;
        let mut f = by_delay(
            &df,
            "mean_max_goal_reach_pct",
            Bars::Interval("ci95_low", "ci95_high"),
            format!(
                "{reading} · mean over seeds, 95 % bootstrap-t interval · {}",
                seeds_label(&df)?
            ),
            "max over episodes of goal reach [%]",
        )?;
        (f.bound, f.oracle) = bounds(dir)?;
        f.floor = floor(dir)?;
        f.zoom = Some(10.0);
        Ok(f)
    };
    let max_row = |dir: &Path, reading: &str| -> Result<ByDelay> {
        let df = read_table(dir, "max_goal_reach")?;
        let mut f = by_delay(
            &df,
            "max_over_seeds",
            Bars::None,
            format!("{reading} · best run over seeds · {}", seeds_label(&df)?),
            "max over seeds and episodes of goal reach [%]",
        )?;
        (f.bound, f.oracle) = bounds(dir)?;
        f.floor = floor(dir)?;
        f.thesis = Some((90.0, THESIS_90));
        f.zoom = Some(10.0);
        Ok(f)
    };
    let means = Stacked {
        title: format!("{} · fig 5.8 under both readings · profile {}", job.name, job.profile),
        rows: vec![
            mean_row(&literal8, "literal reading")?,
            mean_row(job.table_dir, &label)?,
        ],
    };
    let mut files = stacked_main_and_all(&means, job.stem, &all_stem(job, ""))?;
    let best = Stacked {
        title: format!("{} · fig 5.7 under both readings · profile {}", job.name, job.profile),
        rows: vec![max_row(&literal7, "literal reading")?, max_row(job.table_dir, &label)?],
    };
    let max_stem = job.out_dir.join(format!("{}-max-{}", job.name, job.profile));
    files.extend(stacked_main_and_all(&best, &max_stem, &all_stem(job, "-max"))?);
    // The held-out means with their intervals, which the verdicts read.
    let held_row = |dir: &Path, reading: &str| -> Result<ByDelay> {
        let df = read_table(dir, "bootstrap_means")?;
        let mut f = by_delay(
            &df,
            "mean_held_out_best_pct",
            Bars::Interval("held_out_ci95_low", "held_out_ci95_high"),
            format!(
                "{reading} · held-out mean over seeds, 95 % interval · {}",
                seeds_label(&df)?
            ),
            "held-out goal reach [%]",
        )?;
        (f.bound, f.oracle) = bounds(dir)?;
        f.floor = floor_held_out(dir)?;
        f.zoom = Some(10.0);
        Ok(f)
    };
    let means_df = read_table(job.table_dir, "bootstrap_means")?;
    if has_values(&means_df, "mean_held_out_best_pct") {
        let held = Stacked {
            title: format!(
                "{} · held-out goal reach under both readings · profile {}",
                job.name, job.profile
            ),
            rows: vec![
                held_row(&literal8, "literal reading")?,
                held_row(job.table_dir, &label)?,
            ],
        };
        let held_stem = job.out_dir.join(format!("{}-held-out-{}", job.name, job.profile));
        files.extend(stacked_main_and_all(&held, &held_stem, &all_stem(job, "-held-out"))?);
    }
    let curves_stem = job.out_dir.join(format!("{}-curves-{}", job.name, job.profile));
    files.extend(
        fig5_9(&Job {
            stem: &curves_stem,
            ..*job
        })?
        .0,
    );
    let to80_stem = job.out_dir.join(format!("{}-to80-{}", job.name, job.profile));
    files.extend(
        fig5_10(&Job {
            stem: &to80_stem,
            ..*job
        })?
        .0,
    );
    Ok((
        files,
        vec![
            "bootstrap_means",
            "max_goal_reach",
            "upper_bound",
            "floors",
            "learning_curves",
            "per_seed",
            "episodes_to_80",
            "@fig5.8/bootstrap_means",
            "@fig5.8/upper_bound",
            "@fig5.8/floors",
            "@fig5.7/max_goal_reach",
            "@fig5.7/upper_bound",
            "@fig5.7/floors",
        ],
    ))
}

/// As `build::render_main_and_all`, for readings stacked above each other: the main
/// figure at d ≤ 10, the whole range for the appendix.
fn stacked_main_and_all(f: &Stacked<ByDelay>, stem: &Path, all: &Path) -> Result<Vec<PathBuf>> {
    /// Two panels stacked: 1000 wide, 560 per panel and a title.
    const STACKED: (u32, u32) = (1000, 1160);
    let zoom = f.rows.iter().filter_map(|r| r.zoom.map(|z| (z, r.x_max))).next();
    match zoom {
        Some((z, x_max)) if x_max > z => {
            let main = Stacked {
                title: f.title.clone(),
                rows: f.rows.iter().map(|r| r.up_to(z)).collect(),
            };
            let mut files = render_sized(&main, stem, STACKED)?;
            files.extend(render_sized(f, all, STACKED)?);
            Ok(files)
        }
        _ => render_sized(f, stem, STACKED),
    }
}

/// The table folder of another target at the same profile (`results/<target>/<profile>`).
fn sibling(job: &Job, target: &str) -> PathBuf {
    sibling_dir(job.table_dir, target)
}
