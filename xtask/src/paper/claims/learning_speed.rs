//! Fig 5.10: how many episodes a learner needs to reach 80 % goal reach.

use anyhow::Result;

use super::super::template::decimal;

use super::super::{Profiles, Results, Tab};
use super::{Claim, ESFQ_VARIANTS, OUTSIDE, VARIANTS_TEXT, Verdict, oracle_allows, pct};

/// ESFQ reaches 80 % in about 100 episodes; counted where the oracle reaches 80 %, over
/// the ESFQ variants fig 5.7 is judged on.
pub(super) fn fig5_10_esfq(r: &Results, p: &Profiles) -> Result<Claim> {
    let to80 = r.table("fig5.10", p.of("fig5.10"), "episodes_to_80")?;
    let bound = r.table("fig5.7", p.of("fig5.10"), "upper_bound")?;
    // Only where a model-based controller reaches 80 % of the starts is 80 % shown
    // possible.
    let shown = |d: i64| d >= 1 && oracle_allows(&bound, d, 80.0);
    let (mut eh, mut ea, mut all_esfq) = (0.0, 0.0, 0.0);
    let mut which: Vec<String> = Vec::new();
    for v in ESFQ_VARIANTS {
        let (h, a) = reached(&to80, v, &shown)?;
        eh += h;
        ea += a;
        all_esfq += reached(&to80, v, &|d| d >= 1)?.1;
        if h > 0.0 {
            which.push(format!("`{v}` {h:.0} of {a:.0}{}", mean_first(&to80, v, &shown)?));
        }
    }
    let (oh, oa) = reached(&to80, OUTSIDE, &shown)?;
    Ok(Claim {
        id: "fig5.10-esfq",
        profile: p.of("fig5.10").to_string(),
        section: "Fig 5.10",
        claim: "ESFQ needs about 100 episodes on average to reach 80 %",
        thesis: "≈ 100 episodes",
        ours: format!(
            "{eh:.0} of the {ea:.0} runs of the four ESFQ variants at delays where the beam oracle reaches ≥ 80 % reach 80 % within 120 episodes ({all_esfq:.0} runs in all{}){}",
            if which.is_empty() {
                String::new()
            } else {
                format!("; {}", which.join("; "))
            },
            if oa > 0.0 {
                format!("; outside the rule, `{OUTSIDE}` {oh:.0} of {oa:.0}")
            } else {
                String::new()
            },
        ),
        verdict: if ea == 0.0 {
            Verdict::NotTestable
        } else if eh == 0.0 {
            Verdict::NotReproduced
        } else {
            Verdict::Partly
        },
        why: format!(
            "over the delays where the beam oracle reaches ≥ 80 %: not reproduced if no run of {VARIANTS_TEXT} reaches 80 % within 120 episodes, else partly"
        ),
    })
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
pub(super) fn fig5_10_nfq(r: &Results, p: &Profiles) -> Result<Claim> {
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
