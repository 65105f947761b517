//! Figures, drawn from the aggregated tables on disk (never from in-memory state the
//! tables do not hold), as PNG and SVG under `figures/`, each with a sidecar JSON
//! naming the tables (and their BLAKE3) and the cells it came from. Text is rendered
//! from the bundled DejaVu Sans, so a PNG looks the same on every machine.//!
//! This module dispatches a target to its drawing function in [`build`]; the shared
//! drawing helpers live in [`canvas`] and the table readers in [`columns`], and each
//! kind of chart in `charts`, `runs`, `search` and `matrices`. Nothing here knows how
//! the tables were computed.

mod build;
mod canvas;
mod capacity;
mod charts;
mod choice;
mod columns;
mod forest;
mod headline;
mod looks;
mod matrices;
mod probes;
mod readings;
mod reservoir;
mod runs;
pub(crate) mod search;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use polars::prelude::*;

use crate::targets::Target;
use build::Job;
pub use canvas::SIZE;
use canvas::*;
use columns::*;
pub use columns::{curve_delay, read_table};

/// Sidecar: the tables a figure was drawn from (with BLAKE3) and the cells behind them.
fn sidecar(stem: &Path, target: &Target, profile: &str, table_dir: &Path, tables: &[&str]) -> Result<PathBuf> {
    let mut used = Vec::new();
    for t in tables {
        // `@<target>/<table>`: another target's table at the same profile.
        let p = match t.strip_prefix('@').and_then(|t| t.split_once('/')) {
            Some((target, name)) => sibling_dir(table_dir, target).join(format!("{name}.parquet")),
            None => table_dir.join(format!("{t}.parquet")),
        };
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

/// The table folder of `target` at the profile of `table_dir`
/// (`results/<target>/<profile>` beside `results/<this target>/<profile>`).
fn sibling_dir(table_dir: &Path, target: &str) -> PathBuf {
    let profile = table_dir.file_name().unwrap_or_default();
    let results = table_dir.parent().and_then(Path::parent).unwrap_or(Path::new("."));
    results.join(target).join(profile)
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
            | "nfq-reference"
            | "memory-capacity"
            | "probes"
            | "probe-choice"
            | "probe-chosen"
            | "sensitivity"
            | "literal-audit"
            | "literal-audit-confirm"
            | "ablation"
            | "second-reading"
            | "working-reading"
            | "headline"
            | "hpo"
            | "hpo-working"
            | "hpo-working-extended"
            | "fig5.4"
            | "fig5.5"
            | "fig5.6"
    )
}

/// Draw the figure of `target` from the tables in `table_dir` into `out_dir`.
pub fn draw(target: &Target, profile: &str, table_dir: &Path, out_dir: &Path) -> Result<Vec<PathBuf>> {
    let stem = out_dir.join(format!("{}-{profile}", target.name));
    let job = Job {
        name: target.name,
        profile,
        table_dir,
        out_dir,
        stem: &stem,
    };
    let (files, tables) = match target.name {
        "fig5.7" => build::fig5_7(&job)?,
        "large-reservoir" => build::large_reservoir(&job)?,
        "fig5.8" | "ridge-pendulum" | "input-scaling" | "narrow-starts" => build::mean_by_delay(&job)?,
        "fig5.4" | "fig5.5" | "fig5.6" => build::search_evaluations(&job)?,
        "hpo" => build::hpo(&job)?,
        "hpo-working" | "hpo-working-extended" => build::hpo_with_figures(&job)?,
        "precision" | "nfq-sanity" | "exploration" => build::curve_panels(&job)?,
        "nfq-reference" => build::nfq_reference(&job)?,
        "sensitivity" | "literal-audit" | "literal-audit-confirm" => readings::sensitivity(&job)?,
        "ablation" => readings::ablation(&job)?,
        "second-reading" | "working-reading" => readings::reading(&job)?,
        "headline" => headline::headline(&job)?,
        "memory-capacity" => reservoir::memory_capacity(&job)?,
        "probes" => reservoir::probes(&job)?,
        "probe-choice" => choice::probe_choice(&job)?,
        "probe-chosen" => choice::probe_chosen(&job)?,
        "fig5.1" | "fig5.2" => build::test_run(&job)?,
        "fig5.11" => build::fig5_11(&job)?,
        "fig5.9" => build::fig5_9(&job)?,
        "fig5.10" => build::fig5_10(&job)?,
        "fig5.3" => reservoir::fig5_3(&job)?,
        "tab5.1" => reservoir::tab5_1(&job)?,
        _ if crate::targets::is_generic(target) => build::generic(&job)?,
        other => return Err(anyhow!("no drawing function for {other} yet")),
    };
    let mut all = files;
    all.push(sidecar(&stem, target, profile, table_dir, &tables)?);
    Ok(all)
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
        let mut means = df!(
            "learner" => learners(), "delay" => [1i64, 27, 1, 27], "seeds" => [2i64, 2, 2, 2],
            "mean_max_goal_reach_pct" => [80.0, 30.0, 60.0, 5.0],
            "ci95_low" => [70.0, 20.0, 55.0, 4.0], "ci95_high" => [90.0, 40.0, 65.0, 6.0],
        )
        .unwrap();
        write(dir, "bootstrap_means", &mut means).unwrap();
        let mut curves = df!(
            "experiment" => vec!["e".to_string(); 4], "learner" => learners(), "delay" => [27i64, 27, 27, 27],
            "episode" => [1i64, 2, 1, 2], "seeds" => [2u32, 2, 2, 2], "mean_goal_reach_pct" => [10.0, 30.0, 5.0, 8.0],
            "std_goal_reach_pct" => [2.0, 4.0, 1.0, 1.0], "mean_batch_size" => [10.0, 20.0, 10.0, 20.0],
        )
        .unwrap();
        write(dir, "learning_curves", &mut curves).unwrap();
        let mut episodes = df!(
            "experiment" => vec!["e".to_string(); 4], "learner" => vec!["nfq".to_string(); 4],
            "delay" => [0i64, 0, 0, 0], "seed" => [0i64, 0, 1, 1], "episode" => [1i64, 2, 1, 2],
            "goal_reach_pct" => [0.0, 40.0, 0.0, 5.0],
        )
        .unwrap();
        write(dir, "episodes", &mut episodes).unwrap();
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
        let mut floors = df!("delay" => [1i64, 27], "best_floor_pct" => [7.0, 0.0]).unwrap();
        write(dir, "floors", &mut floors).unwrap();
        // Both measures the study draws: the best test and the held-out best.
        let twice = |v: Vec<String>| [v.clone(), v].concat();
        let mut sensitivity = df!(
            "learner" => twice(learners()),
            "factor" => twice(["hint", "hint", "wait", "wait"].map(String::from).to_vec()),
            "delay" => [1i64, 27, 1, 27, 1, 27, 1, 27],
            "measure" => [vec!["best".to_string(); 4], vec!["held_out_best".to_string(); 4]].concat(),
            "pairs" => [10i64; 8],
            "mean_difference_pct" => [3.0, -2.0, 0.0, 8.0, 2.0, -1.0, 0.0, 6.0],
            "ci95_low" => [1.0, -5.0, 0.0, 2.0, 0.5, -4.0, 0.0, 1.0],
            "ci95_high" => [5.0, 1.0, 0.0, 14.0, 4.0, 1.5, 0.0, 11.0],
        )
        .unwrap();
        write(dir, "sensitivity", &mut sensitivity).unwrap();
        let arms = || {
            ["literal", "second-without-mlp-reinit", "second"]
                .map(String::from)
                .to_vec()
        };
        let mut ablation = df!(
            "arm" => [arms(), arms()].concat(), "learner" => [vec!["nfq".to_string(); 3], vec!["esfq".to_string(); 3]].concat(),
            "delay" => [1i64; 6], "seeds" => [10i64; 6],
            "held_out_mean_pct" => [20.0, 30.0, 95.0, 5.0, 6.0, 40.0],
            "ci95_low" => [10.0, 20.0, 90.0, 2.0, 3.0, 30.0], "ci95_high" => [30.0, 40.0, 99.0, 8.0, 9.0, 50.0],
            "floor_held_out_pct" => [2.0; 6],
            "difference_to_second_pct" => [Some(-75.0), Some(-65.0), None, Some(-35.0), Some(-34.0), None],
            "difference_ci95_low" => [Some(-85.0), Some(-75.0), None, Some(-45.0), Some(-44.0), None],
            "difference_ci95_high" => [Some(-65.0), Some(-55.0), None, Some(-25.0), Some(-24.0), None],
            "paired" => [false, true, true, false, true, true],
        )
        .unwrap();
        write(dir, "ablation", &mut ablation).unwrap();
        let readings = || ["answer", "answer", "literal", "literal"].map(String::from).to_vec();
        let mut headline = df!(
            "reading" => readings(), "source" => ["s", "s", "fig5.8", "fig5.8"].map(String::from).to_vec(),
            "learner" => ["esfq", "nfq-augmented", "esfq", "nfq-augmented"].map(String::from).to_vec(),
            "delay" => [1i64; 4], "seeds" => [10i64; 4], "held_out_mean_pct" => [10.0, 95.0, 5.0, 20.0],
            "ci95_low" => [8.0, 90.0, 4.0, 10.0], "ci95_high" => [12.0, 98.0, 6.0, 40.0],
            "best_seed_held_out_pct" => [15.0, 99.0, 8.0, 60.0],
        )
        .unwrap();
        write(dir, "headline", &mut headline).unwrap();
        let mut limits = df!(
            "reading" => ["answer", "literal"].map(String::from).to_vec(), "source" => ["s", "fig5.8"].map(String::from).to_vec(),
            "delay" => [1i64, 1], "reachable_pct" => [100.0, 100.0], "oracle_beam_pct" => [100.0, 99.0],
            "floor_held_out_pct" => [4.0, 3.0],
        )
        .unwrap();
        write(dir, "headline_bounds", &mut limits).unwrap();
        let mut mc = df!(
            "reservoir" => ["default", "size", "size"].map(String::from).to_vec(),
            "parameter" => ["-", "size", "size"].map(String::from).to_vec(), "value" => [f64::NAN, 10.0, 100.0],
            "size" => [20i64, 10, 100], "inputs" => [1i64, 1, 1], "draws" => [2i64, 2, 2],
            "mean_mc" => [3.0, 2.0, 5.0], "std_mc" => [0.5, 0.2, 1.0], "min_mc" => [2.5, 1.8, 4.0],
            "max_mc" => [3.5, 2.2, 6.0], "bound" => [20.0, 10.0, 100.0],
        )
        .unwrap();
        write(dir, "memory_capacity", &mut mc).unwrap();
        let mut mc_k = df!(
            "reservoir" => vec!["default".to_string(); 3], "parameter" => vec!["-".to_string(); 3],
            "value" => vec![f64::NAN; 3], "input" => vec!["0".to_string(); 3], "k" => [1i64, 2, 3],
            "mean_mc_k" => [0.9, 0.5, 0.1], "std_mc_k" => [0.1, 0.1, 0.05],
        )
        .unwrap();
        write(dir, "memory_capacity_k", &mut mc_k).unwrap();
        let mut probes = df!(
            "memory" => ["reservoir", "reservoir", "augmented-state"].map(String::from).to_vec(),
            "behaviour" => ["random", "random", "nfq-augmented"].map(String::from).to_vec(),
            "delay" => [1i64, 3, 1], "target" => ["in_flight", "in_flight", "state"].map(String::from).to_vec(),
            "seeds" => [2i64, 2, 2], "mean_r2" => [0.1, -0.5, 1.0], "std_r2" => [0.05, 0.1, 0.0],
            "mean_rows" => [100.0, 90.0, 300.0],
        )
        .unwrap();
        write(dir, "probe_summary", &mut probes).unwrap();
        let mut choice = df!(
            "member" => ["g@1", "g@2", "g@3"].map(String::from).to_vec(), "size" => [20.0, 50.0, 100.0],
            "least_r2_d1" => [0.99, 0.99, 1.0], "least_r2_d2" => [0.6, 0.97, -0.2],
            "least_r2" => [0.6, 0.97, -0.2], "min_r2" => [0.95; 3],
            "qualifies" => [false, true, false], "chosen" => [false, true, false],
        )
        .unwrap();
        write(dir, "probe_choice", &mut choice).unwrap();
        let mut decoupling = df!(
            "learner" => ["esfq-probe-chosen", "esfq-probe-chosen"].map(String::from).to_vec(),
            "delay" => [1i64, 3], "seeds" => [10i64, 10], "pairs" => [10i64, 10],
            "held_out_mean_pct" => [95.0, 40.0], "ci95_low" => [90.0, 30.0], "ci95_high" => [98.0, 50.0],
            "nfq_augmented_mean_pct" => [99.0, 70.0], "difference_to_nfq_augmented" => [-4.0, -30.0],
            "difference_ci95_low" => [-8.0, -40.0], "difference_ci95_high" => [-1.0, -20.0],
            "default_feedback_mean_pct" => [75.0, 9.0], "difference_to_default_feedback" => [20.0, 31.0],
            "feedback_difference_ci95_low" => [10.0, 20.0], "feedback_difference_ci95_high" => [30.0, 40.0],
            "memory_capacity" => [10.0, 10.0], "in_flight_least_r2" => [0.96, 0.96],
        )
        .unwrap();
        write(dir, "decoupling", &mut decoupling).unwrap();
    }

    #[test]
    fn every_listed_figure_draws_from_small_tables_at_the_declared_size() {
        // results/<target>/<profile>, as on disk: the second reading also draws the
        // tables of fig 5.7 and 5.8 at the same profile.
        let dir = std::env::temp_dir().join(format!("xtask-fig-{}", std::process::id()));
        let (tdir, fdir) = (dir.join("this").join("test"), dir.join("figures"));
        for t in [
            &tdir,
            &dir.join("fig5.7").join("test"),
            &dir.join("fig5.8").join("test"),
        ] {
            tables(t);
        }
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
            // Two readings stacked: twice the panel height and a title.
            let size = if matches!(t.name, "second-reading" | "working-reading" | "headline") {
                (1000, 1160)
            } else if matches!(t.name, "sensitivity" | "literal-audit" | "literal-audit-confirm") {
                // A panel per learner and delay: 2 learners × 2 delays in these tables.
                (120 + 230 * 2, 70 + 300 * 2)
            } else {
                SIZE
            };
            assert_eq!(png_size(&files[0]), size, "{}", t.name);
            let svg = std::fs::read_to_string(&files[1]).unwrap();
            assert!(svg.contains("<svg") && svg.len() > 1000, "{}", t.name);
            let side: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(files.last().unwrap()).unwrap()).unwrap();
            assert_eq!(side["figure"], t.name);
            assert!(!side["tables"].as_array().unwrap().is_empty());
            if t.name == "second-reading" {
                let names: Vec<String> = files.iter().map(|f| f.display().to_string()).collect();
                for part in [
                    "second-reading-max-test.png",
                    "second-reading-curves-test.png",
                    "second-reading-to80-test.png",
                ] {
                    assert!(names.iter().any(|n| n.ends_with(part)), "{part}: {names:?}");
                }
                // The literal reading's tables are named in the sidecar by their path.
                let used = side["tables"].to_string();
                assert!(used.contains("fig5.8/test/bootstrap_means.parquet"), "{used}");
            }
            if t.name == "sensitivity" {
                let held_out = fdir.join("sensitivity-held-out-test.png");
                assert!(files.contains(&held_out), "{files:?}");
                assert_eq!(png_size(&held_out), size);
            }
        }
    }

    #[test]
    fn fig5_9_shows_delay_27_or_else_the_largest() {
        assert_eq!(curve_delay(&[1, 27, 30]), Some(27));
        assert_eq!(curve_delay(&[1, 10]), Some(10));
        assert_eq!(curve_delay(&[]), None);
    }
}
