//! Fig 5.8: ESFQ's mean over seeds against delay-line NFQ's, from the bootstrap
//! intervals of their difference at the delays where some learner learns at all.

use anyhow::Result;

use super::super::{Profiles, Results, Tab};
use super::{Architecture, Claim, Verdict, any_value, delay_list, floor_at, learns};

/// ESFQ's mean above NFQ's; the best of the learners of `arch`.
pub(super) fn fig5_8(r: &Results, p: &Profiles, arch: Architecture) -> Result<Claim> {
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
    let tally_at = |learner: &str, at: &[i64]| -> Result<Tally> {
        let (mut better, mut worse, mut open) = (0, 0, 0);
        let mut better_at: Vec<i64> = Vec::new();
        for row in diffs.rows(&[("learner", learner), ("versus", "nfq-delay-line")])? {
            let d = diffs.f("delay", row)?.unwrap_or(-1.0) as i64;
            if d < 1 || !at.contains(&d) {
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
    let tally = |learner: &str| tally_at(learner, &informative);
    // The same tally only where the oracle clears the floor by at least
    // ORACLE_MARGIN points: where it does not, "some learner learns" can rest on a
    // margin of a point over a floor that the delay queue's reading has lifted.
    let roomy = roomy_delays(r, p, &informative, floors.as_ref())?;
    let n_seeds = arch
        .learners()
        .iter()
        .find_map(|v| means.rows(&[("learner", v)]).ok()?.first().copied())
        .map_or(Ok(None), |i| means.f("seeds", i))?;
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
    // as the defaults, and so does washout 1; the verdict is the best of them.
    let tallies: Vec<(&str, Tally)> = arch
        .learners()
        .iter()
        .map(|&v| Ok((v, tally(v)?)))
        .collect::<Result<Vec<_>>>()?
        .into_iter()
        .filter(|(_, t)| t.0 + t.1 + t.2 > 0)
        .collect();
    let verdict58 = tallies
        .iter()
        .map(|(_, t)| rule(t))
        .min_by_key(|v| match v {
            Verdict::Confirmed => 0,
            Verdict::Partly => 1,
            _ => 2,
        })
        .unwrap_or(Verdict::NotReproduced);
    let roomy_tallies: Vec<String> = tallies
        .iter()
        .map(|(v, _)| {
            let (b, w, o, _) = tally_at(v, &roomy)?;
            Ok(format!("`{v}` {b} above, {w} below, {o} containing 0"))
        })
        .collect::<Result<_>>()?;
    let describe = |name: &str, (better, worse, open, at): &Tally| {
        let above = if at.is_empty() {
            "none".to_string()
        } else {
            format!("{better} (d = {})", delay_list(at))
        };
        format!("{name}: above 0 at {above}, below 0 at {worse}, containing 0 at {open}")
    };
    Ok(Claim {
        by_architecture: true,
        extended: None,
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
            if floors.is_some() {
                "floor"
            } else {
                "0 % line (no floors in these results)"
            },
            delay_list(&informative),
            if thin.is_empty() {
                String::new()
            } else {
                format!("; by less than {THIN_MARGIN} point at d = {}", delay_list(&thin))
            },
            tallies
                .iter()
                .map(|(v, t)| describe(&format!("`{v}`"), t))
                .collect::<Vec<_>>()
                .join("; "),
        ) + &format!(
            "; at the {} of them where the beam oracle clears the floor by ≥ {ORACLE_MARGIN:.0} points (d = {}): {}",
            roomy.len(),
            delay_list(&roomy),
            if roomy_tallies.is_empty() {
                "—".to_string()
            } else {
                roomy_tallies.join("; ")
            }
        ),
        short: Some(
            match tallies.iter().max_by_key(|(_, t)| (t.0, std::cmp::Reverse(t.1))) {
                Some((v, (b, w, o, _))) => format!(
                    "ESFQ − delay-line NFQ at {} delays: `{v}` above 0 at {b}, below 0 at {w}, interval containing 0 at {o}",
                    informative.len()
                ),
                None => "no delay where some learner learns".into(),
            },
        ),
        verdict: if informative.is_empty() || tallies.is_empty() {
            Verdict::NotTestable
        } else {
            verdict58
        },
        why: format!(
            "at the delays where some learner learns (its held-out interval of the mean above the best held-out floor; without held-out figures, its mean over seeds and episodes above the best floor, a figure no best-of-200 selection inflates): from the intervals of the difference (of the held-out figures where the runs have them), for each learner of {}, the best of them: confirmed if above 0 at all, partly if above 0 at more than below; not testable at no such delay or where none of them ran",
            arch.text()
        ),
    })
}

/// The margin [points] by which the beam oracle must clear the floor at a delay for
/// the second tally of fig 5.8's row.
const ORACLE_MARGIN: f64 = 10.0;

/// The delays of `informative` at which the beam oracle (fig 5.8's `upper_bound`)
/// reaches at least [`ORACLE_MARGIN`] points above the best floor (on the test set,
/// where the oracle is measured).
fn roomy_delays(r: &Results, p: &Profiles, informative: &[i64], floors: Option<&Tab>) -> Result<Vec<i64>> {
    let bound = r.table("fig5.8", p.of("fig5.8"), "upper_bound")?;
    let mut out = Vec::new();
    for &d in informative {
        let oracle = bound.at_delay("oracle_beam_pct", d)?;
        let floor = match floors {
            Some(f) => floor_at(f, d, false)?,
            None => Some(0.0),
        };
        if let (Some(o), Some(f)) = (oracle, floor)
            && o - f >= ORACLE_MARGIN
        {
            out.push(d);
        }
    }
    Ok(out)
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
