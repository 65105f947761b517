//! A learner declared over a grid: which member the tables report under its name, and
//! every member's figures.

use anyhow::Result;
use polars::prelude::*;

use super::Run;
use esfq::learner::RunRecord;

use crate::experiment::{Cell, Experiment};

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
