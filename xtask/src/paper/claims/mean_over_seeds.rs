//! Fig 5.8: ESFQ's mean over seeds against delay-line NFQ's, from the bootstrap
//! intervals of their difference at the delays where some learner learns at all.

use anyhow::Result;

use super::super::{Profiles, Results, Tab};
use super::{Claim, ESFQ_VARIANTS, Verdict, any_value, delay_list, floor_at, learns};

/// ESFQ's mean above NFQ's; the best of the ESFQ variants fig 5.7 is judged on.
pub(super) fn fig5_8(r: &Results, p: &Profiles) -> Result<Claim> {
    // Only delays where some learner's mean over seeds lies above what a policy that
    // learns nothing reaches count: elsewhere every learner sits at the floor and an
    // interval of a difference off 0 is noise.
    let diffs = r.table("fig5.8", p.of("fig5.8"), "bootstrap_differences")?;
    let means = r.table("fig5.8", p.of("fig5.8"), "bootstrap_means")?;
    let floors = r.table_if_any("fig5.8", p.of("fig5.8"), "floors")?;
    let max = r.table("fig5.8", p.of("fig5.8"), "max_goal_reach")?;
    let margins = informative_delays(&means, &max, floors.as_ref())?;
    let informative: Vec<i64> = margins.iter().map(|m| m.0).collect();
    // Delays that pass by a hair: the reader should know how thin the premise is there.
    let thin: Vec<i64> = margins.iter().filter(|m| m.1 < THIN_MARGIN).map(|m| m.0).collect();
    // Per ESFQ learner: at those delays, how often the interval of its difference to
    // NFQ lies above 0, below 0, or around it.
    let tally = |learner: &str| -> Result<Tally> {
        let (mut better, mut worse, mut open) = (0, 0, 0);
        let mut better_at: Vec<i64> = Vec::new();
        for row in diffs.rows(&[("learner", learner), ("versus", "nfq-delay-line")])? {
            let d = diffs.f("delay", row)?.unwrap_or(-1.0) as i64;
            if d < 1 || !informative.contains(&d) {
                continue;
            }
            // The held-out difference where the cells have it: the best episodes'
            // policies on starts no selection has seen, as fig 5.7 is judged.
            let held = (
                diffs.f("held_out_ci95_low", row).ok().flatten(),
                diffs.f("held_out_ci95_high", row).ok().flatten(),
            );
            let (lo, hi) = match held {
                (Some(lo), Some(hi)) => (lo, hi),
                _ => (
                    diffs.f("ci95_low", row)?.unwrap_or(0.0),
                    diffs.f("ci95_high", row)?.unwrap_or(0.0),
                ),
            };
            if lo > 0.0 {
                better += 1;
                better_at.push(d);
            } else if hi < 0.0 {
                worse += 1;
            } else {
                open += 1;
            }
        }
        Ok((better, worse, open, better_at))
    };
    let n_seeds = means
        .rows(&[("learner", "esfq")])?
        .first()
        .map_or(Ok(None), |&i| means.f("seeds", i))?;
    let rule = |(better, worse, open, _): &Tally| {
        if better + worse + open > 0 && *better == better + worse + open {
            Verdict::Confirmed
        } else if better > worse {
            Verdict::Partly
        } else {
            Verdict::NotReproduced
        }
    };
    // The thesis' ESFQ was tuned by its search: the searched reservoirs count as much
    // as the defaults, and so do the other variants; the verdict is the best of them.
    let tallies: Vec<(&str, Tally)> = ESFQ_VARIANTS
        .iter()
        .map(|&v| Ok((v, tally(v)?)))
        .collect::<Result<_>>()?;
    let verdict58 = tallies
        .iter()
        .map(|(_, t)| rule(t))
        .min_by_key(|v| match v {
            Verdict::Confirmed => 0,
            Verdict::Partly => 1,
            _ => 2,
        })
        .unwrap_or(Verdict::NotReproduced);
    let describe = |name: &str, (better, worse, open, at): &Tally| {
        let above = if at.is_empty() {
            "none".to_string()
        } else {
            format!("{better} (d = {})", delay_list(at))
        };
        format!("{name}: above 0 at {above}, below 0 at {worse}, containing 0 at {open}")
    };
    Ok(Claim {
        id: "fig5.8",
        profile: p.of("fig5.8").to_string(),
        section: "Fig 5.8",
        claim: "ESFQ's mean over seeds stays high and above delay-line NFQ's, which decays with delay",
        thesis: "ESFQ high and tight; NFQ decays",
        ours: format!(
            "ESFQ − NFQ {}, 95 % studentised bootstrap interval over {} seeds, at the {} delays where some learner learns, above the {} (d = {}{}): {}",
            if any_value(&diffs, "held_out_ci95_low")? {
                "on the best episodes' policies on the held-out starts"
            } else {
                "on the best test"
            },
            n_seeds.map_or("?".into(), |s| format!("{s:.0}")),
            informative.len(),
            if floors.is_some() { "floor" } else { "0 % line (no floors in these results)" },
            delay_list(&informative),
            if thin.is_empty() {
                String::new()
            } else {
                format!("; by less than {THIN_MARGIN} point at d = {}", delay_list(&thin))
            },
            tallies
                .iter()
                .filter(|(_, t)| t.0 + t.1 + t.2 > 0)
                .map(|(v, t)| describe(&format!("`{v}`"), t))
                .collect::<Vec<_>>()
                .join("; "),
        ),
        verdict: if informative.is_empty() {
            Verdict::NotTestable
        } else {
            verdict58
        },
        why: "at the delays where some learner learns (its held-out interval of the mean above the best held-out floor; without held-out figures, its mean over seeds and episodes above the best floor, a figure no best-of-200 selection inflates): from the intervals of the difference (of the held-out figures where the runs have them), for each of the four ESFQ variants whose Q-function sees reservoir features alone (`esfq`, `esfq-searched`, `esfq-washout-1`, `esfq-action-feedback`), the best of them: confirmed if above 0 at all, partly if above 0 at more than below; not testable at no such delay".into(),
    })
}

/// An ESFQ learner's intervals of its difference to NFQ at the informative delays:
/// (above 0, below 0, containing 0, the delays where above 0).
type Tally = (usize, usize, usize, Vec<i64>);

/// A margin over the floor [points] below which a delay counts, but the claims table
/// says that it passes by a hair.
const THIN_MARGIN: f64 = 0.5;

/// The delays at which some learner learns, each with the largest margin by which a
/// learner's lower bound clears the floor there: where the cells have held-out figures,
/// the interval of its held-out mean (`means`, a `bootstrap_means` table) lies above
/// the best held-out floor; without them, its mean over seeds and episodes (`max`, a
/// `max_goal_reach` table; not inflated by picking the best of 200 tests) lies above
/// the best floor. Without a floors table (results aggregated before it existed) the
/// floor is 0.
fn informative_delays(means: &Tab, max: &Tab, floors: Option<&Tab>) -> Result<Vec<(i64, f64)>> {
    let mut out: Vec<(i64, f64)> = Vec::new();
    for row in 0..means.frame().height() {
        let d = means.f("delay", row)?.unwrap_or(-1.0) as i64;
        // The claim is about the delayed plant (fig 5.8's d = 1–30), not d = 0.
        if d < 1 {
            continue;
        }
        let held = means.f("held_out_ci95_low", row).ok().flatten();
        let low = match held {
            Some(h) => h,
            None => {
                let learner = means.text("learner", row)?;
                let at = max.rows(&[("learner", &learner), ("delay", &d.to_string())])?;
                match at.first() {
                    Some(&i) => max.f("mean_over_episodes_and_seeds", i)?.unwrap_or(0.0),
                    None => 0.0,
                }
            }
        };
        let floor = match floors {
            Some(f) => floor_at(f, d, held.is_some())?,
            None => Some(0.0),
        };
        if let Some(floor) = floor
            && learns(low, floor)
        {
            match out.iter_mut().find(|m| m.0 == d) {
                Some(m) => m.1 = m.1.max(low - floor),
                None => out.push((d, low - floor)),
            }
        }
    }
    out.sort_unstable_by_key(|m| m.0);
    Ok(out)
}
