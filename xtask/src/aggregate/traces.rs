//! Recorded greedy test runs (`trace_start`), long form, and how each ended (fig 5.1,
//! 5.2, 5.11).

use anyhow::Result;
use polars::prelude::*;

use esfq::learner::RunRecord;
use esfq::plant::Region;

use crate::experiment::Cell;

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
