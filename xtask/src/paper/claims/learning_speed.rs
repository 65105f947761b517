//! Fig 5.10: how many episodes a learner needs to reach 80 % goal reach.

use anyhow::Result;

use super::super::template::decimal;

use super::super::{Profiles, Results, Tab};
use super::{Architecture, Claim, Verdict, oracle_allows, pct};

/// ESFQ reaches 80 % in about 100 episodes; counted where the oracle reaches 80 %, over
/// fig 5.10's learners of `arch` ([`Architecture::fig5_10_learners`]).
pub(super) fn fig5_10_esfq(r: &Results, p: &Profiles, arch: Architecture) -> Result<Claim> {
    let to80 = r.table("fig5.10", p.of("fig5.10"), "episodes_to_80")?;
    let bound = r.table("fig5.7", p.of("fig5.10"), "upper_bound")?;
    // Only where a model-based controller reaches 80 % of the starts is 80 % shown
    // possible.
    let shown = |d: i64| d >= 1 && oracle_allows(&bound, d, 80.0);
    let (mut eh, mut ea, mut all_esfq) = (0.0, 0.0, 0.0);
    // Where the runs judged their first 80 % policy on the held-out starts, a run
    // counts only if that policy holds 80 % there too; the test-set count is beside.
    let held = to80.has("seeds_reached_held_out");
    let mut on_test = 0.0;
    let mut which: Vec<String> = Vec::new();
    let learners = arch.fig5_10_learners();
    for &v in learners {
        let (t, a) = reached(&to80, v, &shown)?;
        let h = if held { reached_held_out(&to80, v, &shown)? } else { t };
        on_test += t;
        eh += h;
        ea += a;
        all_esfq += reached(&to80, v, &|d| d >= 1)?.1;
        if h > 0.0 {
            which.push(format!("`{v}` {h:.0} of {a:.0}{}", mean_first(&to80, v, &shown)?));
        }
    }
    Ok(Claim {
        by_architecture: true,
        extended: None,
        id: "fig5.10-esfq",
        profile: p.of("fig5.10").to_string(),
        section: "Fig 5.10",
        claim: "ESFQ needs about 100 episodes on average to reach 80 %",
        thesis: "≈ 100 episodes",
        ours: format!(
            "{eh:.0} of the {ea:.0} runs of {} at delays where the beam oracle reaches ≥ 80 % reach 80 % within 120 episodes{} ({all_esfq:.0} runs in all{})",
            names(learners),
            if held {
                format!(
                    " with a policy that also holds 80 % of the held-out starts ({on_test:.0} on the test set alone)"
                )
            } else {
                String::new()
            },
            if which.is_empty() {
                String::new()
            } else {
                format!("; {}", which.join("; "))
            },
        ),
        short: Some(format!(
            "{eh:.0} of {ea:.0} runs reach 80 % within 120 episodes{}, at the delays where the beam oracle does",
            if held { ", held out too" } else { "" }
        )),
        verdict: if ea == 0.0 {
            Verdict::NotTestable
        } else if eh == 0.0 {
            Verdict::NotReproduced
        } else {
            Verdict::Partly
        },
        why: format!(
            "over the delays where the beam oracle reaches ≥ 80 %: not reproduced if no run of {} reaches 80 % within 120 episodes (where the runs judged it there, with a first 80 % policy that also holds 80 % of the held-out starts), else partly; not testable where none ran there",
            match arch {
                Architecture::Thesis => "`esfq` (the rule's set before a review widened it; the official one)",
                Architecture::Extensions => arch.text(),
            }
        ),
    })
}

/// The learners as `a`, `b`, `c`.
fn names(learners: &[&str]) -> String {
    learners.iter().map(|v| format!("`{v}`")).collect::<Vec<_>>().join(", ")
}

/// ", after E episodes on average": the mean first episode at 80 % over the runs of
/// `learner` that got there, at the delays `keep` accepts (weighted by those runs).
fn mean_first(to80: &Tab, learner: &str, keep: &dyn Fn(i64) -> bool) -> Result<String> {
    let (mut sum, mut n) = (0.0, 0.0);
    for row in to80.rows(&[("learner", learner)])? {
        if !keep(to80.f("delay", row)?.unwrap_or(0.0) as i64) {
            continue;
        }
        let hit = to80.f("seeds_reached", row)?.unwrap_or(0.0);
        if let Some(m) = to80.f("mean_first_episode_80", row)?.filter(|m| !m.is_nan())
            && hit > 0.0
        {
            sum += m * hit;
            n += hit;
        }
    }
    Ok(if n > 0.0 {
        format!(", after {} episodes on average", decimal(sum / n, 0))
    } else {
        String::new()
    })
}

/// Delay-line NFQ never reaches 80 % for most d > 15; counted where the oracle reaches
/// 80 %, not testable at no such delay.
pub(super) fn fig5_10_nfq(r: &Results, p: &Profiles, _arch: Architecture) -> Result<Claim> {
    let to80 = r.table("fig5.10", p.of("fig5.10"), "episodes_to_80")?;
    let bound = r.table("fig5.7", p.of("fig5.10"), "upper_bound")?;
    let (nh, na) = reached(&to80, "nfq-delay-line", &|d| d > 15 && oracle_allows(&bound, d, 80.0))?;
    // Above d = 15 the ceiling may already forbid 80 % to every controller; then the
    // claim says nothing about NFQ.
    let (mut ceiling_above15, mut oracle_above15): (f64, f64) = (0.0, 0.0);
    for row in 0..bound.frame().height() {
        if bound.f("delay", row)?.unwrap_or(0.0) > 15.0 {
            ceiling_above15 = ceiling_above15.max(bound.f("reachable_pct", row)?.unwrap_or(0.0));
            oracle_above15 = oracle_above15.max(bound.f("oracle_beam_pct", row)?.unwrap_or(0.0));
        }
    }
    Ok(Claim {
        by_architecture: false,
        extended: None,
        id: "fig5.10-nfq",
        profile: p.of("fig5.10").to_string(),
        section: "Fig 5.10",
        claim: "delay-line NFQ never reaches 80 % for most delays above 15",
        thesis: "never, for most d > 15",
        ours: format!(
            "{nh:.0} of {na:.0} NFQ runs at the d > 15 where the beam oracle reaches 80 % reach 80 %; ceiling there ≤ {}, beam oracle ≤ {}",
            pct(ceiling_above15),
            pct(oracle_above15)
        ),
        // `oracle_allows` decides which delays count (the ceiling where the oracle was not
        // run); the maxima above only describe them.
        short: None,
        verdict: if na == 0.0 {
            Verdict::NotTestable
        } else if nh == 0.0 {
            Verdict::Confirmed
        } else {
            Verdict::Partly
        },
        why: "over the d > 15 where the beam oracle reaches 80 %: not testable at none (no controller is shown to), else confirmed if no NFQ run there reaches 80 %, partly if some do".into(),
    })
}

/// The runs of `learner` at the delays `keep` accepts that reached 80 % within 120
/// episodes with a policy that also holds 80 % of the held-out starts.
fn reached_held_out(to80: &Tab, learner: &str, keep: &dyn Fn(i64) -> bool) -> Result<f64> {
    let mut hit = 0.0;
    for row in to80.rows(&[("learner", learner)])? {
        if keep(to80.f("delay", row)?.unwrap_or(0.0) as i64) {
            hit += to80.f("seeds_reached_held_out", row)?.unwrap_or(0.0);
        }
    }
    Ok(hit)
}

/// The runs of `learner` at the delays `keep` accepts: (reached 80 %, all).
fn reached(to80: &Tab, learner: &str, keep: &dyn Fn(i64) -> bool) -> Result<(f64, f64)> {
    let (mut hit, mut all) = (0.0, 0.0);
    for row in to80.rows(&[("learner", learner)])? {
        if keep(to80.f("delay", row)?.unwrap_or(0.0) as i64) {
            hit += to80.f("seeds_reached", row)?.unwrap_or(0.0);
            all += to80.f("seeds", row)?.unwrap_or(0.0);
        }
    }
    Ok((hit, all))
}
