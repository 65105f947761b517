//! Fig 5.8: ESFQ's mean over seeds against delay-line NFQ's, from the bootstrap
//! intervals of their difference at the delays whose ceiling leaves something to win.

use anyhow::{Result, bail};

use super::super::{Profiles, Results};
use super::{Claim, Verdict, delay_list};

/// ESFQ's mean above NFQ's; the better of the default and the searched reservoirs.
pub(super) fn fig5_8(r: &Results, p: &Profiles) -> Result<Claim> {
    // Only delays where the ceiling leaves at least 10 % of the starts to win count:
    // elsewhere both means sit at 0–1 % and an interval off 0 is noise (with 30
    // delays and 95 % intervals, one or two land off 0 by chance alone).
    let diffs = r.table("fig5.8", p.of("fig5.8"), "bootstrap_differences")?;
    let bound58 = r.table("fig5.7", p.of("fig5.8"), "upper_bound")?;
    // Per ESFQ learner: at the delays whose ceiling is ≥ 10 %, how often the interval
    // of its difference to NFQ lies above 0, below 0, or around it.
    let tally = |learner: &str| -> Result<(usize, usize, usize, Vec<i64>)> {
        let (mut better, mut worse, mut open) = (0, 0, 0);
        let mut better_at: Vec<i64> = Vec::new();
        for row in diffs.rows(&[("learner", learner)])? {
            let d = diffs.text("delay", row)?;
            let Some(ceiling) = bound58.at_delay("reachable_pct", &d)? else {
                bail!("fig5.7 upper_bound: no reachable_pct for delay {d}");
            };
            if ceiling < 10.0 {
                continue;
            }
            let (lo, hi) = (
                diffs.f("ci95_low", row)?.unwrap_or(0.0),
                diffs.f("ci95_high", row)?.unwrap_or(0.0),
            );
            if lo > 0.0 {
                better += 1;
                better_at.push(d.parse().unwrap_or(0));
            } else if hi < 0.0 {
                worse += 1;
            } else {
                open += 1;
            }
        }
        Ok((better, worse, open, better_at))
    };
    let seeds = r.table("fig5.8", p.of("fig5.8"), "bootstrap_means")?;
    let n_seeds = seeds
        .rows(&[("learner", "esfq")])?
        .first()
        .map_or(Ok(None), |&i| seeds.f("seeds", i))?;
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
            "ESFQ − NFQ, 95 % bootstrap interval over {} seeds, at the {} delays whose ceiling is ≥ 10 %: {}; {}",
            n_seeds.map_or("?".into(), |s| format!("{s:.0}")),
            plain.0 + plain.1 + plain.2,
            describe("defaults", &plain),
            describe("searched reservoirs", &tuned),
        ),
        verdict: verdict58,
        why: "from the intervals of the difference at delays with a ceiling ≥ 10 %, for the defaults and the searched reservoirs, the better of the two: confirmed if above 0 at all, partly if above 0 at more than below".into(),
    })
}
