//! §5.5.1, Fig 5.11: ridge ESFQ on the mountain car at delay 2, its learning and its
//! traced test run.

use anyhow::Result;

use super::super::{Profiles, Results};
use super::{Architecture, Claim, Verdict, pct};

/// 100 % after 17 episodes: the best seed and the seeds reaching 80 %.
pub(super) fn fig5_11(r: &Results, p: &Profiles, _arch: Architecture) -> Result<Claim> {
    let mc = r.table("fig5.11", p.of("fig5.11"), "per_seed")?;
    // The best episode's policy on the held-out starts where the runs have them: one
    // seed reached 86 % of the 100 test starts after a single episode.
    let held = mc.has("held_out_best_pct")
        && (0..mc.frame().height()).any(|row| mc.f("held_out_best_pct", row).ok().flatten().is_some());
    let (column, read) = if held {
        ("held_out_best_pct", "best-episode policy on 1000 held-out starts")
    } else {
        ("max_goal_reach_pct", "best test")
    };
    let mut best_mc: f64 = 0.0;
    let mut first80: Vec<f64> = Vec::new();
    let mut per_seed: Vec<f64> = Vec::new();
    for row in 0..mc.frame().height() {
        let m = mc.f(column, row)?.unwrap_or(0.0);
        best_mc = best_mc.max(m);
        per_seed.push(m);
        if let Some(e) = mc.f("first_episode_80", row)? {
            first80.push(e);
        }
    }
    // One lucky seed is not the learner: the rule reads the median seed.
    let median = crate::stats::median(&per_seed);
    Ok(Claim {
        by_architecture: false,
        extended: None,
        id: "fig5.11",
        profile: p.of("fig5.11").to_string(),
        section: "§5.5.1, Fig 5.11",
        claim: "ridge ESFQ on the mountain car, delay 2, reaches 100 % after 17 episodes",
        thesis: "100 % after 17 episodes",
        ours: format!(
            "median seed {} ({read}), best seed {}; {} of {} seeds reach 80 % of the test starts{}",
            pct(median),
            pct(best_mc),
            first80.len(),
            mc.frame().height(),
            first80
                .iter()
                .copied()
                .reduce(f64::min)
                .map_or(String::new(), |e| format!(", the earliest in episode {e:.0}"))
        ),
        short: Some(format!(
            "median seed {} ({read}), best seed {}; {} of {} seeds reach 80 %",
            pct(median),
            pct(best_mc),
            first80.len(),
            mc.frame().height(),
        )),
        verdict: if median >= 100.0 {
            Verdict::Confirmed
        } else if median >= 80.0 {
            Verdict::Partly
        } else {
            Verdict::NotReproduced
        },
        why: format!("on the median seed ({read}): confirmed at 100 %, partly at ≥ 80 %"),
    })
}

/// One test run reached the goal: how each seed's traced final run ended.
pub(super) fn fig5_11_trace(r: &Results, p: &Profiles, _arch: Architecture) -> Result<Claim> {
    // Fig 5.11's single test run: the final policy's run from the first test start,
    // one per seed, and how it ended.
    let ends = r.table("fig5.11", p.of("fig5.11"), "trace_ends")?;
    let runs = ends.frame().height();
    let mut to_goal: Vec<f64> = Vec::new();
    for row in ends.rows(&[("end", "goal")])? {
        to_goal.push(ends.f("cycles", row)?.unwrap_or(f64::NAN));
    }
    Ok(Claim {
        by_architecture: false,
        extended: None,
        id: "fig5.11-trace",
        profile: p.of("fig5.11").to_string(),
        section: "§5.5.1, Fig 5.11",
        claim: "one test run reached the goal in 290 cycles",
        thesis: "290 of the 300 cycles",
        ours: format!(
            "the final policy's run from the first test start reaches the goal in {} of {runs} seeds{}",
            to_goal.len(),
            match (
                to_goal.iter().copied().reduce(f64::min),
                to_goal.iter().copied().reduce(f64::max)
            ) {
                (Some(lo), Some(hi)) if lo == hi => format!(", after {lo:.0} cycles"),
                (Some(lo), Some(hi)) => format!(", after {lo:.0}–{hi:.0} cycles"),
                _ => String::new(),
            }
        ),
        short: None,
        verdict: if to_goal.is_empty() {
            Verdict::NotReproduced
        } else if 2 * to_goal.len() > runs {
            Verdict::Confirmed
        } else {
            Verdict::Partly
        },
        why: "a run counts if it ends in the goal (not past the left end, not at the cycle limit): confirmed if most seeds' traced runs do, partly if some".into(),
    })
}
