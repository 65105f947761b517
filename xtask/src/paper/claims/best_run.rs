//! Fig 5.7: the best run's goal reach per delay, for ESFQ (the central claim), for
//! delay-line NFQ, and again from near-upright starts where the oracle shows it possible.

use anyhow::Result;

use super::super::template::decimal;

use super::super::{Profiles, Results};
use super::{
    Architecture, Claim, Verdict, all_some_none, ceiling_allows, delay_list, delayed, has_held_out, oracle_allows, pct,
    range,
};

/// ESFQ's best run above 90 % at every delay; judged on the best of the learners of
/// `arch`.
pub(super) fn fig5_7_esfq(r: &Results, p: &Profiles, arch: Architecture) -> Result<Claim> {
    let max = r.table("fig5.7", p.of("fig5.7"), "max_goal_reach")?;
    let ceiling = r.table("fig5.7", p.of("fig5.7"), "upper_bound")?;
    let mut variants: Vec<(i64, f64)> = Vec::new();
    let mut ranges: Vec<String> = Vec::new();
    for &v in arch.learners() {
        let rows = delayed(max.by_delay(v, "max_over_seeds")?);
        if !rows.is_empty() {
            ranges.push(format!("`{v}` {}", range(&rows)));
        }
        variants.extend(rows);
    }
    let mut delays: Vec<i64> = variants.iter().map(|p| p.0).collect();
    delays.sort_unstable();
    delays.dedup();
    let below90: Vec<i64> = delays
        .iter()
        .copied()
        .filter(|&d| !ceiling_allows(&ceiling, d, 90.0))
        .collect();
    let oracle90: Vec<i64> = delays
        .iter()
        .copied()
        .filter(|&d| {
            ceiling
                .at_delay("oracle_beam_pct", d)
                .is_ok_and(|o| o.is_some_and(|o| o >= 90.0))
        })
        .collect();
    let best_esfq = variants.iter().map(|p| p.1).fold(0.0, f64::max);
    // The best run is picked among 200 evaluations on the same 100 test starts; the
    // verdict reads that run's policy on 1000 held-out starts instead, where the cells
    // have them (results aggregated before they existed have only the test set).
    // Only the variants' own held-out figures count: another learner's would not make
    // the verdict read the held-out starts.
    let held: Option<f64> = if has_held_out(&max)? {
        let mut h: Option<f64> = None;
        for &v in arch.learners() {
            for (_, x) in delayed(max.by_delay(v, "max_held_out_best")?) {
                if !x.is_nan() {
                    h = Some(h.map_or(x, |h| h.max(x)));
                }
            }
        }
        h
    } else {
        None
    };
    let floor_max = match r.table_if_any("fig5.7", p.of("fig5.7"), "floors")? {
        Some(floors) => Some(
            (0..floors.frame().height())
                .filter(|&row| floors.f("delay", row).is_ok_and(|d| d.is_some_and(|d| d >= 1.0)))
                .map(|row| floors.f("best_floor_pct", row).map(|f| f.unwrap_or(0.0)))
                .collect::<Result<Vec<f64>>>()?
                .into_iter()
                .fold(0.0, f64::max),
        ),
        None => None,
    };
    // How high a typical run gets, not only the luckiest: the variant and delay with
    // the highest mean over seeds (held out where the cells have it), with its 95 %
    // bootstrap interval. fig 5.8's tables aggregate the same cells as fig 5.7's, so
    // the profile of the claim (fig 5.7's) is the one they are read from.
    let means = r.table("fig5.8", p.of("fig5.7"), "bootstrap_means")?;
    let (mean_col, low_col, high_col) = if held.is_some() && means.has("mean_held_out_best_pct") {
        ("mean_held_out_best_pct", "held_out_ci95_low", "held_out_ci95_high")
    } else {
        ("mean_max_goal_reach_pct", "ci95_low", "ci95_high")
    };
    let mut top: Option<(f64, &str, i64, usize)> = None;
    for &v in arch.learners() {
        for row in means.rows(&[("learner", v)])? {
            let d = means.f("delay", row)?.unwrap_or(0.0) as i64;
            if d < 1 {
                continue;
            }
            if let Some(m) = means.f(mean_col, row)?.filter(|m| !m.is_nan())
                && top.is_none_or(|t| m > t.0)
            {
                top = Some((m, v, d, row));
            }
        }
    }
    let top_mean = match top {
        Some((m, v, d, row)) => format!(
            "the highest mean over seeds{}: {} % [{}, {}] (`{v}`, d = {d})",
            if mean_col == "mean_held_out_best_pct" {
                " on the held-out starts"
            } else {
                " of the best test"
            },
            decimal(m, 1),
            decimal(means.f(low_col, row)?.unwrap_or(f64::NAN), 1),
            decimal(means.f(high_col, row)?.unwrap_or(f64::NAN), 1),
        ),
        None => "no means over seeds in these results".into(),
    };
    // The same, for the claims table's short cell.
    let top_short = match top {
        Some((m, v, d, _)) => format!("best mean {} % (`{v}`, d = {d})", decimal(m, 1)),
        None => "no means over seeds".into(),
    };
    Ok(Claim {
        by_architecture: true,
        extended: None,
        id: "fig5.7-esfq",
        profile: p.of("fig5.7").to_string(),
        section: "Fig 5.7",
        claim: "ESFQ's best run reaches the goal from > 90 % of the test starts at every delay 1–30",
        thesis: "> 90 % at every delay",
        ours: format!(
            "best runs {} (best {}) over d = {}; {}; {top_mean}; {}; ceiling below 90 % from d = {}",
            if ranges.is_empty() {
                "—".to_string()
            } else {
                ranges.join(", ")
            },
            pct(best_esfq),
            delay_list(&delays),
            held.map_or("no held-out figures in these results".to_string(), |h| format!(
                "the seeds' best-episode policies on the held-out starts: at most {} %",
                decimal(h, 1)
            )),
            floor_max.map_or("no floors in these results".to_string(), |f| format!(
                "the best policy that learns nothing reaches up to {}",
                pct(f)
            )),
            below90.first().map_or("—".to_string(), |d| d.to_string())
        ),
        short: Some(format!(
            "best run {}; best-episode policies at most {} of the held-out starts; {top_short}",
            pct(best_esfq),
            held.map_or("—".to_string(), pct),
        )),
        verdict: if variants.is_empty() {
            Verdict::NotTestable
        } else if held.unwrap_or(best_esfq) > 90.0 {
            Verdict::Partly
        } else {
            Verdict::NotReproduced
        },
        why: format!(
            "judged on the held-out starts (on the test set where the results have none): partly if some seed's best-episode policy of one learner of {} exceeds 90 % there at some delay, else not reproduced (not testable if none of them ran); \
             at d ≥ {} no controller can exceed 90 % (starts lost during the delay); \
             a model-based oracle reaches ≥ 90 % at d = {}",
            arch.text(),
            below90.first().map_or("—".to_string(), |d| d.to_string()),
            delay_list(&oracle90)
        ),
    })
}

/// Delay-line NFQ high up to d = 10, about 40 % beyond; judged where the oracle reaches 80 %.
pub(super) fn fig5_7_nfq(r: &Results, p: &Profiles, _arch: Architecture) -> Result<Claim> {
    let max = r.table("fig5.7", p.of("fig5.7"), "max_goal_reach")?;
    let ceiling = r.table("fig5.7", p.of("fig5.7"), "upper_bound")?;
    let nfq = delayed(max.by_delay("nfq-delay-line", "max_over_seeds")?);
    let nfq_low: Vec<(i64, f64)> = nfq.iter().copied().filter(|p| p.0 <= 10).collect();
    // "Holds" can only be asked where a model-based controller reaches 80 % of the
    // starts; there it is judged on the best run's policy on the held-out starts.
    let column = if has_held_out(&max)? {
        "max_held_out_best"
    } else {
        "max_over_seeds"
    };
    let held = delayed(max.by_delay("nfq-delay-line", column)?);
    let nfq_testable: Vec<(i64, f64)> = held
        .iter()
        .copied()
        .filter(|p| p.0 <= 10 && oracle_allows(&ceiling, p.0, 80.0))
        .collect();
    let nfq_high: Vec<(i64, f64)> = nfq.iter().copied().filter(|p| p.0 > 10).collect();
    Ok(Claim {
        by_architecture: false,
        extended: None,
        id: "fig5.7-nfq",
        profile: p.of("fig5.7").to_string(),
        section: "Fig 5.7",
        claim: "delay-line NFQ holds up to delay 10, then falls to about 40 %",
        thesis: "high up to d = 10, ≈ 40 % beyond",
        ours: format!(
            "{} at d ≤ 10 ({}: {} at the d = {} where the oracle reaches ≥ 80 %), {} at d > 10",
            if nfq_low.is_empty() {
                "—".into()
            } else {
                range(&nfq_low)
            },
            if column == "max_over_seeds" { "test set, no held-out figures in these results" } else { "held out" },
            if nfq_testable.is_empty() {
                "—".into()
            } else {
                range(&nfq_testable)
            },
            delay_list(&nfq_testable.iter().map(|p| p.0).collect::<Vec<_>>()),
            if nfq_high.is_empty() {
                "—".into()
            } else {
                range(&nfq_high)
            }
        ),
        short: None,
        verdict: if nfq_testable.is_empty() {
            Verdict::NotTestable
        } else if nfq_testable.iter().all(|p| p.1 >= 80.0) {
            Verdict::Partly
        } else {
            Verdict::NotReproduced
        },
        why: "at the delays d ≤ 10 where the beam oracle reaches ≥ 80 %: partly if NFQ's best run's policy reaches ≥ 80 % of the held-out starts (of the test starts where the results have none) at each (the fall beyond d = 10 is below the ceiling anyway), else not reproduced".into(),
    })
}

/// The central claim from near-upright starts, on the best ESFQ variant per delay.
pub(super) fn fig5_7_narrow(r: &Results, p: &Profiles, arch: Architecture) -> Result<Claim> {
    // The central claim again, from near-upright starts where the oracle shows it possible.
    let narrow = r.table("narrow-starts", p.of("narrow-starts"), "max_goal_reach")?;
    // Judged on the held-out starts where the runs have them, as fig 5.7 is.
    let (column, read) = if has_held_out(&narrow)? {
        (
            "max_held_out_best",
            "the seeds' best-episode policies on 1000 held-out starts",
        )
    } else {
        (
            "max_over_seeds",
            "the test set's best of 200; these runs have no held-out set",
        )
    };
    // With the thesis' washout of 10, `esfq` gets few patterns from short episodes;
    // the verdict takes, per delay, the best of the learners of `arch` run here (the
    // experiment need not run all of them: it has no searched reservoirs).
    let mut present: Vec<&str> = Vec::new();
    let mut nb: Vec<(i64, f64)> = Vec::new();
    for &v in arch.learners() {
        let rows = delayed(narrow.by_delay(v, column)?);
        if !rows.is_empty() {
            present.push(v);
        }
        for (d, x) in rows {
            match nb.iter_mut().find(|p| p.0 == d) {
                Some(p) => p.1 = p.1.max(x),
                None => nb.push((d, x)),
            }
        }
    }
    let nu = r.table("narrow-starts", p.of("narrow-starts"), "upper_bound")?;
    let (mut oracle_min, mut oracle_max) = (f64::INFINITY, f64::NEG_INFINITY);
    for row in 0..nu.frame().height() {
        if nu.f("delay", row)?.is_none_or(|d| d < 1.0) {
            continue;
        }
        let v = nu.f("oracle_beam_pct", row)?.unwrap_or(f64::NAN);
        oracle_min = oracle_min.min(v);
        oracle_max = oracle_max.max(v);
    }
    Ok(Claim {
        by_architecture: true,
        extended: None,
        id: "fig5.7-narrow",
        profile: p.of("narrow-starts").to_string(),
        section: "Fig 5.7, near-upright starts (ours)",
        claim: "the same claim where it is physically possible: θ₀ ~ U[−0.003, 0.003] rad",
        thesis: "> 90 % at every delay",
        ours: format!(
            "best of {} {} over d = {} ({read}); the beam oracle reaches {}–{}",
            present.iter().map(|v| format!("`{v}`")).collect::<Vec<_>>().join(", "),
            range(&nb),
            delay_list(&nb.iter().map(|p| p.0).collect::<Vec<_>>()),
            pct(oracle_min),
            pct(oracle_max),
        ),
        short: Some(format!(
            "best run per delay {} over d = {}; the beam oracle {}–{}",
            range(&nb),
            delay_list(&nb.iter().map(|p| p.0).collect::<Vec<_>>()),
            pct(oracle_min),
            pct(oracle_max),
        )),
        verdict: if nb.is_empty() {
            Verdict::NotTestable
        } else {
            all_some_none(nb.iter().filter(|p| p.1 > 90.0).count(), nb.len())
        },
        why: format!(
            "confirmed if the best run of one learner of {} run from these starts is > 90 % at every delay, partly if at some ({read}); not testable if none of them ran",
            arch.text()
        ),
    })
}
