//! Fig 5.9: the learning curves at delay 27, where the thesis says ESFQ overtakes
//! delay-line NFQ after about 60 episodes.

use anyhow::Result;

use super::super::template::decimal;

use super::super::{Profiles, Results, Tab};
use super::{Architecture, Claim, Verdict};

/// ESFQ ahead of NFQ over episodes 61–120 at d = 27.
pub(super) fn fig5_9(r: &Results, p: &Profiles, _arch: Architecture) -> Result<Claim> {
    // Where the ceiling at d = 27 leaves something to learn, compare the mean learning
    // curves after episode 60.
    let curves = r.table("fig5.9", p.of("fig5.9"), "learning_curves")?;
    let late = |learner: &str| at27(&curves, learner, "mean_goal_reach_pct", 61.0, 120.0);
    let ceiling27 = ceiling27(r, p)?;
    let (le, ln) = (late("esfq")?, late("nfq-delay-line")?);
    let fmt = |x: Option<f64>| x.map_or("—".to_string(), |x| format!("{} %", decimal(x, 1)));
    Ok(Claim {
        by_architecture: false,
        extended: None,
        id: "fig5.9",
        profile: p.of("fig5.9").to_string(),
        section: "Fig 5.9",
        claim: "at delay 27, NFQ leads early; after about 60 episodes ESFQ keeps improving and passes it",
        thesis: "NFQ ahead early, ESFQ ahead later",
        ours: format!(
            "ceiling at d = 27: {}; mean goal reach over episodes 61–120: ESFQ {}, NFQ {}",
            fmt(ceiling27),
            fmt(le),
            fmt(ln)
        ),
        short: None,
        verdict: esfq_above_at27(ceiling27, le, ln),
        why: "not testable if < 10 % of the starts survive the delay (or a learner has no d = 27 curve); else confirmed if ESFQ's mean over episodes 61–120 is above NFQ's".into(),
    })
}

/// ESFQ's spread over seeds the larger at d = 27.
pub(super) fn fig5_9_spread(r: &Results, p: &Profiles, _arch: Architecture) -> Result<Claim> {
    let curves = r.table("fig5.9", p.of("fig5.9"), "learning_curves")?;
    let ceiling27 = ceiling27(r, p)?;
    // The standard deviation over seeds, averaged over the episodes.
    let spread = |learner: &str| at27(&curves, learner, "std_goal_reach_pct", 1.0, f64::INFINITY);
    let (se, sn) = (spread("esfq")?, spread("nfq-delay-line")?);
    let pts = |x: Option<f64>| x.map_or("—".to_string(), |x| format!("{} points", decimal(x, 1)));
    Ok(Claim {
        by_architecture: false,
        extended: None,
        id: "fig5.9-spread",
        profile: p.of("fig5.9").to_string(),
        section: "Fig 5.9",
        claim: "at delay 27, ESFQ's spread over seeds is the larger",
        thesis: "ESFQ's standard deviation larger",
        ours: format!(
            "standard deviation over seeds, mean over episodes: ESFQ {}, NFQ {}",
            pts(se),
            pts(sn)
        ),
        short: None,
        verdict: esfq_above_at27(ceiling27, se, sn),
        why: "not testable if < 10 % of the starts survive the delay (or a learner has no d = 27 curve); else confirmed if ESFQ's mean standard deviation is the larger".into(),
    })
}

/// Fig 5.9's rule: not testable where fewer than 10 % of the starts survive the 27
/// cycles of delay or a curve is missing, else whether ESFQ's figure is above NFQ's.
fn esfq_above_at27(ceiling: Option<f64>, esfq: Option<f64>, nfq: Option<f64>) -> Verdict {
    match (ceiling, esfq, nfq) {
        (Some(c), _, _) if c < 10.0 => Verdict::NotTestable,
        (_, Some(a), Some(b)) if a > b => Verdict::Confirmed,
        (_, Some(_), Some(_)) => Verdict::NotReproduced,
        // A learner without a d = 27 curve in these results: nothing to compare.
        _ => Verdict::NotTestable,
    }
}

/// A column of a learner's d = 27 curve, averaged over the episodes `from`–`to`.
fn at27(curves: &Tab, learner: &str, column: &str, from: f64, to: f64) -> Result<Option<f64>> {
    let mut v = Vec::new();
    for row in curves.rows(&[("learner", learner), ("delay", "27")])? {
        let ep = curves.f("episode", row)?.unwrap_or(0.0);
        if (from..=to).contains(&ep) {
            v.push(curves.f(column, row)?.unwrap_or(f64::NAN));
        }
    }
    Ok((!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64))
}

/// The share of the test starts that survive 27 cycles of delay (fig 5.7's ceiling).
fn ceiling27(r: &Results, p: &Profiles) -> Result<Option<f64>> {
    r.table("fig5.7", p.of("fig5.9"), "upper_bound")?
        .at_delay("reachable_pct", 27)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fig5_9_is_not_testable_without_both_curves_or_behind_a_low_ceiling() {
        assert_eq!(esfq_above_at27(Some(50.0), None, Some(1.0)), Verdict::NotTestable);
        assert_eq!(esfq_above_at27(Some(50.0), Some(1.0), None), Verdict::NotTestable);
        assert_eq!(esfq_above_at27(Some(5.0), Some(2.0), Some(1.0)), Verdict::NotTestable);
        assert_eq!(esfq_above_at27(Some(50.0), Some(2.0), Some(1.0)), Verdict::Confirmed);
        assert_eq!(esfq_above_at27(None, Some(1.0), Some(2.0)), Verdict::NotReproduced);
    }
}
