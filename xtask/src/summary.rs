//! Numeric summaries: the statistics a target's figure shows, as YAML with floats
//! rounded to two decimals, read back from the aggregated tables. `cargo test`
//! compares the `quick` profile's summary of every target with its insta snapshot
//! under `snapshots/`.

use std::fmt::Write;
use std::path::Path;

use anyhow::Result;
use polars::prelude::*;
use polars_lazy::prelude::*;

use crate::figures::read_table;
use crate::targets::Target;

/// Decimal places of every float in a summary.
pub const DECIMALS: usize = 2;

fn fmt(v: Option<f64>) -> String {
    match v {
        Some(x) if x.is_finite() => {
            let s = format!("{x:.DECIMALS$}");
            if s == "-0.00" { "0.00".into() } else { s }
        }
        // YAML's own spellings: a bare `NaN` or `inf` would read back as a string. An
        // undefined number (a std over one row, no parameter varied) is null.
        Some(x) if x.is_nan() => "null".into(),
        Some(x) => (if x > 0.0 { ".inf" } else { "-.inf" }).into(),
        None => "null".into(),
    }
}

/// One YAML list: a row per table row, the named columns of each.
fn rows(out: &mut String, df: &DataFrame, title: &str, columns: &[&str]) -> Result<()> {
    writeln!(out, "{title}:")?;
    let cols: Vec<&Column> = columns.iter().map(|c| df.column(c)).collect::<PolarsResult<_>>()?;
    for i in 0..df.height() {
        let mut first = true;
        for (name, col) in columns.iter().zip(&cols) {
            let v = col.get(i)?;
            let text = match v {
                AnyValue::Float64(x) => fmt(Some(x)),
                AnyValue::Float32(x) => fmt(Some(x as f64)),
                AnyValue::Null => "null".into(),
                AnyValue::String(s) => s.to_string(),
                AnyValue::StringOwned(s) => s.to_string(),
                other => other.to_string(),
            };
            writeln!(out, "  {} {name}: {text}", if first { "-" } else { " " })?;
            first = false;
        }
    }
    Ok(())
}

/// The summary of `target` from the tables in `dir`.
pub fn summarise(target: &Target, profile: &str, dir: &Path) -> Result<String> {
    let mut out = String::new();
    writeln!(
        out,
        "# {} ({profile} profile): the numbers its figure shows; floats to {DECIMALS} decimals",
        target.name
    )?;
    writeln!(out, "target: {}", target.name)?;
    writeln!(out, "profile: {profile}")?;
    match target.name {
        "fig5.9" | "fig5.11" => {
            // The curves at the delay the figure draws.
            let df = read_table(dir, "learning_curves")?;
            let delays: Vec<i64> = df.column("delay")?.i64()?.iter().flatten().collect();
            let d = crate::figures::curve_delay(&delays).unwrap_or(0);
            let picked = df.clone().lazy().filter(col("delay").eq(lit(d))).collect()?;
            rows(&mut out, &picked, "learning_curves", CURVES)?;
            if target.name == "fig5.11" {
                section(&mut out, dir, &EPISODES_TO_80)?;
            }
        }
        "fig5.4" | "fig5.5" | "fig5.6" => search_figures(&mut out, target.name, dir)?,
        "hpo" | "hpo-working" | "hpo-working-extended" => hpo(&mut out, dir)?,
        name => {
            for s in sections(name) {
                section(&mut out, dir, s)?;
            }
        }
    }
    Ok(out)
}

/// One list of a summary: the table it is read from, its title and its columns.
struct Section {
    table: &'static str,
    title: &'static str,
    columns: &'static [&'static str],
}

impl Section {
    /// A list titled by its table.
    const fn of(table: &'static str, columns: &'static [&'static str]) -> Self {
        Section {
            table,
            title: table,
            columns,
        }
    }
}

fn section(out: &mut String, dir: &Path, s: &Section) -> Result<()> {
    rows(out, &read_table(dir, s.table)?, s.title, s.columns)
}

const CURVES: &[&str] = &[
    "learner",
    "delay",
    "episode",
    "seeds",
    "mean_goal_reach_pct",
    "std_goal_reach_pct",
];
const EPISODES_TO_80: Section = Section::of(
    "episodes_to_80",
    &["learner", "delay", "seeds", "seeds_reached", "mean_first_episode_80"],
);
/// With `first_reaching`: also the runs whose first 80 % policy holds 80 % of the
/// held-out starts.
const EPISODES_TO_80_HELD_OUT: Section = Section::of(
    "episodes_to_80",
    &[
        "learner",
        "delay",
        "seeds",
        "seeds_reached",
        "seeds_reached_held_out",
        "mean_first_episode_80",
    ],
);
const HEADLINE: Section = Section::of(
    "headline",
    &[
        "reading",
        "source",
        "learner",
        "delay",
        "seeds",
        "held_out_mean_pct",
        "ci95_low",
        "ci95_high",
        "best_seed_held_out_pct",
    ],
);
const HEADLINE_BOUNDS: Section = Section::of(
    "headline_bounds",
    &[
        "reading",
        "source",
        "delay",
        "reachable_pct",
        "oracle_beam_pct",
        "floor_held_out_pct",
    ],
);
const EPISODES_TO_80_RANGE: Section = Section::of(
    "episodes_to_80",
    &[
        "learner",
        "delay",
        "seeds",
        "seeds_reached",
        "mean_first_episode_80",
        "min_first_episode_80",
        "max_first_episode_80",
    ],
);
const UPPER_BOUND: Section = Section::of(
    "upper_bound",
    &[
        "delay",
        "plant",
        "reachable_pct",
        "oracle_beam_pct",
        "oracle_bang_bang_pct",
    ],
);
const FLOORS: Section = Section::of(
    "floors",
    &[
        "delay",
        "constant_low_pct",
        "constant_high_pct",
        "random_pct",
        "null_pct",
        "best_floor_pct",
    ],
);
const PAIRED_DIFFERENCES: Section = Section::of(
    "paired_differences",
    &[
        "learner",
        "versus",
        "delay",
        "pairs",
        "mean_difference_pct",
        "ci95_low",
        "ci95_high",
    ],
);
const BOOTSTRAP_MEANS: Section = Section::of(
    "bootstrap_means",
    &[
        "learner",
        "delay",
        "seeds",
        "mean_max_goal_reach_pct",
        "ci95_low",
        "ci95_high",
    ],
);
const BOOTSTRAP_DIFFERENCES: Section = Section::of(
    "bootstrap_differences",
    &["learner", "versus", "delay", "difference_pct", "ci95_low", "ci95_high"],
);
const MAX_GOAL_REACH: Section = Section::of(
    "max_goal_reach",
    &[
        "learner",
        "delay",
        "seeds",
        "max_over_seeds",
        "mean_over_seeds",
        "std_over_seeds",
        "mean_final_over_seeds",
        "mean_over_episodes_and_seeds",
        "mean_held_out_best",
        "mean_held_out_last",
    ],
);
const ABLATION: Section = Section::of(
    "ablation",
    &[
        "arm",
        "learner",
        "delay",
        "seeds",
        "held_out_mean_pct",
        "ci95_low",
        "ci95_high",
        "floor_held_out_pct",
        "difference_to_second_pct",
        "difference_ci95_low",
        "difference_ci95_high",
    ],
);
const SENSITIVITY: Section = Section::of(
    "sensitivity",
    &[
        "learner",
        "factor",
        "delay",
        "measure",
        "pairs",
        "mean_difference_pct",
        "ci95_low",
        "ci95_high",
        "p_holm",
    ],
);
const SEARCH_SPACE: Section = Section::of(
    "search_space",
    &["parameter", "values", "optimized", "only_with_readout", "config_key"],
);
const PROBES: Section = Section::of(
    "probe_summary",
    &["memory", "behaviour", "delay", "target", "seeds", "mean_r2", "std_r2"],
);
const PROBE_CHOICE: Section = Section::of("probe_choice", &["member", "size", "least_r2", "qualifies", "chosen"]);
const DECOUPLING: Section = Section::of(
    "decoupling",
    &[
        "learner",
        "delay",
        "seeds",
        "pairs",
        "held_out_mean_pct",
        "ci95_low",
        "ci95_high",
        "nfq_augmented_mean_pct",
        "difference_to_nfq_augmented",
        "difference_ci95_low",
        "difference_ci95_high",
        "default_feedback_mean_pct",
        "difference_to_default_feedback",
        "memory_capacity",
        "in_flight_least_r2",
    ],
);
const MEMORY_CAPACITY: Section = Section::of(
    "memory_capacity",
    &[
        "reservoir",
        "parameter",
        "value",
        "size",
        "inputs",
        "draws",
        "mean_mc",
        "std_mc",
        "bound",
    ],
);
const MATRICES: Section = Section {
    table: "matrix_spectra",
    title: "matrices",
    columns: &["panel", "size", "spectral_radius", "zero_fraction", "frobenius_norm"],
};
const PER_SEED: Section = Section::of(
    "per_seed",
    &[
        "learner",
        "delay",
        "seed",
        "max_goal_reach_pct",
        "final_goal_reach_pct",
        "first_episode_80",
    ],
);

/// The lists of a target's summary, in order (all but the curves and the search).
fn sections(name: &str) -> Vec<&'static Section> {
    match name {
        // The per-delay targets: bounds, intervals and best runs.
        "fig5.7" | "fig5.8" | "ridge-pendulum" | "large-reservoir" | "input-scaling" | "precision"
        | "narrow-starts" | "second-reading" | "working-reading" => {
            let mut s = Vec::new();
            if matches!(
                name,
                "fig5.7" | "fig5.8" | "narrow-starts" | "second-reading" | "working-reading"
            ) {
                s.extend([&UPPER_BOUND, &FLOORS]);
            }
            if name == "precision" {
                s.push(&PAIRED_DIFFERENCES);
            }
            if matches!(name, "fig5.8" | "narrow-starts" | "second-reading" | "working-reading") {
                s.extend([&BOOTSTRAP_MEANS, &BOOTSTRAP_DIFFERENCES]);
            }
            s.push(&MAX_GOAL_REACH);
            // Fig 5.10's numbers under the second reading (its fig 5.9 curves are in
            // its learning_curves table, as fig 5.9's are).
            if name == "second-reading" {
                s.push(&EPISODES_TO_80);
            }
            if name == "working-reading" {
                s.push(&EPISODES_TO_80_HELD_OUT);
            }
            s
        }
        "fig5.10" => vec![&EPISODES_TO_80_RANGE],
        "tab5.1" => vec![&SEARCH_SPACE],
        "sensitivity" | "literal-audit" | "literal-audit-confirm" => vec![&SENSITIVITY],
        "ablation" => vec![&ABLATION],
        "headline" => vec![&HEADLINE, &HEADLINE_BOUNDS],
        "probes" => vec![&PROBES],
        "probe-choice" => vec![&PROBE_CHOICE],
        "probe-chosen" => vec![&DECOUPLING],
        "memory-capacity" => vec![&MEMORY_CAPACITY],
        "fig5.3" => vec![&MATRICES],
        _ => vec![&PER_SEED],
    }
}

/// fig 5.4–5.6: what the search's evaluations show about each parameter.
fn search_figures(out: &mut String, name: &str, dir: &Path) -> Result<()> {
    use crate::figures::search::{Correlations, Evaluations, Histograms, Trends};
    let e = Evaluations::read(&read_table(dir, "evaluations")?)?;
    writeln!(out, "selection: \"{}\"", e.rule)?;
    let f = |x: f64| fmt(if x.is_nan() { None } else { Some(x) });
    match name {
        "fig5.4" => {
            let c = Correlations::new(String::new(), &e);
            writeln!(out, "pearson:")?;
            for (label, row) in c.labels.iter().zip(&c.r) {
                let cells: Vec<String> = row.iter().map(|&x| f(x)).collect();
                writeln!(out, "  {label}: [{}]", cells.join(", "))?;
            }
        }
        "fig5.5" => {
            let h = Histograms::new(String::new(), &e);
            writeln!(out, "tenths_of_the_range:")?;
            for (label, all, sel) in &h.panels {
                writeln!(out, "  - parameter: {label}\n    all: {all:?}\n    selected: {sel:?}")?;
            }
        }
        _ => {
            let t = Trends::new(String::new(), &e);
            writeln!(out, "mean_goal_reach_by_tenth:")?;
            for (label, pts) in &t.panels {
                writeln!(out, "  - parameter: {label}")?;
                for (x, m, sd, n) in pts {
                    writeln!(
                        out,
                        "    - {{ bin_centre: {}, mean: {}, std: {}, n: {n} }}",
                        f(*x),
                        f(*m),
                        f(*sd)
                    )?;
                }
            }
        }
    }
    Ok(())
}

/// The search: the incumbents, the strategies compared and every evaluation.
fn hpo(out: &mut String, dir: &Path) -> Result<()> {
    let df = read_table(dir, "best_per_delay")?;
    rows(
        out,
        &df,
        "best_per_delay",
        &["strategy", "delay", "trial", "seeds", "loss"],
    )?;
    let df = read_table(dir, "strategy_comparison")?;
    rows(
        out,
        &df,
        "strategy_comparison",
        &[
            "strategy",
            "versus",
            "delays",
            "mean_loss_difference",
            "ci95_low",
            "ci95_high",
            "better",
            "worse",
            "equal",
        ],
    )?;
    let e = read_table(dir, "evaluations")?;
    let mut cols: Vec<String> = [
        "strategy",
        "delay",
        "trial",
        "origin",
        "status",
        "seeds",
        "mean_goal_reach_pct",
        "loss",
    ]
    .map(String::from)
    .to_vec();
    // The searched values, every column between `loss` and `failed`.
    let names: Vec<String> = e.get_column_names().iter().map(|n| n.to_string()).collect();
    let from = names.iter().position(|n| n == "loss").map_or(names.len(), |i| i + 1);
    let to = names.iter().position(|n| n == "failed").unwrap_or(names.len());
    cols.extend(names[from..to].iter().cloned());
    // A screened search's measurements of each reservoir (`esfq::screen`).
    for c in ["screened_out", "memory_capacity", "state_r2_min", "in_flight_r2_mean"] {
        if names.iter().any(|n| n == c) {
            cols.push(c.to_string());
        }
    }
    let refs: Vec<&str> = cols.iter().map(String::as_str).collect();
    rows(out, &e, "evaluations", &refs)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::fmt;

    #[test]
    fn floats_are_written_as_yaml_reads_them() {
        assert_eq!(fmt(Some(1.234)), "1.23");
        assert_eq!(fmt(Some(-0.001)), "0.00");
        assert_eq!(fmt(Some(f64::NAN)), "null");
        assert_eq!(fmt(None), "null");
        assert_eq!(fmt(Some(f64::INFINITY)), ".inf");
        assert_eq!(fmt(Some(f64::NEG_INFINITY)), "-.inf");
    }
}
