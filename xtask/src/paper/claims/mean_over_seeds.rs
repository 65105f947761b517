//! Fig 5.8: ESFQ's mean over seeds against delay-line NFQ's, from the bootstrap
//! intervals of their difference at the delays where some learner learns at all.

use anyhow::Result;

use super::super::{Profiles, Results, Tab};
use super::{Claim, Verdict, delay_list, floor_at, learns};

/// ESFQ's mean above NFQ's; the better of the default and the searched reservoirs.
pub(super) fn fig5_8(r: &Results, p: &Profiles) -> Result<Claim> {
    // Only delays where some learner's mean over seeds lies above what a policy that
    // learns nothing reaches count: elsewhere every learner sits at the floor and an
    // interval of a difference off 0 is noise.
    let diffs = r.table("fig5.8", p.of("fig5.8"), "bootstrap_differences")?;
    let means = r.table("fig5.8", p.of("fig5.8"), "bootstrap_means")?;
    let floors = r.table_if_any("fig5.7", p.of("fig5.8"), "floors")?;
    let informative = informative_delays(&means, floors.as_ref())?;
    // Per ESFQ learner: at those delays, how often the interval of its difference to
    // NFQ lies above 0, below 0, or around it.
    let tally = |learner: &str| -> Result<(usize, usize, usize, Vec<i64>)> {
        let (mut better, mut worse, mut open) = (0, 0, 0);
        let mut better_at: Vec<i64> = Vec::new();
        for row in diffs.rows(&[("learner", learner)])? {
            let d = diffs.f("delay", row)?.unwrap_or(-1.0) as i64;
            if d < 1 || !informative.contains(&d) {
                continue;
            }
            let (lo, hi) = (
                diffs.f("ci95_low", row)?.unwrap_or(0.0),
                diffs.f("ci95_high", row)?.unwrap_or(0.0),
            );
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
    let rule = |(better, worse, open, _): &(usize, usize, usize, Vec<i64>)| {
        if better + worse + open > 0 && *better == better + worse + open {
            Verdict::Confirmed
        } else if better > worse {
            Verdict::Partly
        } else {
            Verdict::NotReproduced
        }
    };
    // The thesis' ESFQ was tuned by its search: the searched reservoirs count as much
    // as the defaults, and the verdict is the better of the two.
    let (plain, tuned) = (tally("esfq")?, tally("esfq-searched")?);
    let verdict58 = [rule(&plain), rule(&tuned)]
        .into_iter()
        .min_by_key(|v| match v {
            Verdict::Confirmed => 0,
            Verdict::Partly => 1,
            _ => 2,
        })
        .unwrap_or(Verdict::NotReproduced);
    let describe = |name: &str, (better, worse, open, at): &(usize, usize, usize, Vec<i64>)| {
        format!(
            "{name}: above 0 at {better} (d = {}), below 0 at {worse}, containing 0 at {open}",
            delay_list(at)
        )
    };
    Ok(Claim {
        id: "fig5.8",
        profile: p.of("fig5.8").to_string(),
        section: "Fig 5.8",
        claim: "ESFQ's mean over seeds stays high and above delay-line NFQ's, which decays with delay",
        thesis: "ESFQ high and tight; NFQ decays",
        ours: format!(
            "ESFQ − NFQ, 95 % studentised bootstrap interval over {} seeds, at the {} delays where some learner is above the {} (d = {}): {}; {}",
            n_seeds.map_or("?".into(), |s| format!("{s:.0}")),
            informative.len(),
            if floors.is_some() { "floor" } else { "0 % line (no floors in these results)" },
            delay_list(&informative),
            describe("defaults", &plain),
            describe("searched reservoirs", &tuned),
        ),
        verdict: verdict58,
        why: "from the intervals of the difference at the delays where some learner's interval of the mean lies above the best floor (held-out figures where the cells have them), for the defaults and the searched reservoirs, the better of the two: confirmed if above 0 at all, partly if above 0 at more than below".into(),
    })
}

/// The delays at which some learner of `means` (a `bootstrap_means` table) learns:
/// its interval of the mean lies above the best floor, both on the held-out starts
/// where the cells have them.
/// Without a floors table (results aggregated before it existed) the floor is 0.
fn informative_delays(means: &Tab, floors: Option<&Tab>) -> Result<Vec<i64>> {
    let mut out: Vec<i64> = Vec::new();
    for row in 0..means.frame().height() {
        let d = means.f("delay", row)?.unwrap_or(-1.0) as i64;
        let held = means.f("held_out_ci95_low", row).ok().flatten();
        let low = match held {
            Some(h) => h,
            None => means.f("ci95_low", row)?.unwrap_or(0.0),
        };
        let floor = match floors {
            Some(f) => floor_at(f, d, held.is_some())?,
            None => Some(0.0),
        };
        if let Some(floor) = floor
            && learns(low, floor)
            && !out.contains(&d)
        {
            out.push(d);
        }
    }
    out.sort_unstable();
    Ok(out)
}
