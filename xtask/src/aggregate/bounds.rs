//! The bounds every learner is judged against, per delay: the ceiling and the oracles
//! (`upper_bound`) and the floors of policies that learn nothing (`floors`).

use anyhow::Result;
use polars::prelude::*;

use esfq::learner::RunRecord;

use crate::experiment::Cell;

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
