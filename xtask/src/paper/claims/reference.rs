//! Not a thesis claim but the premise of every NFQ baseline (issue 18): does our NFQ,
//! run as CLSquare's cart-pole demo is configured, learn the plant as the lab's did?

use anyhow::Result;

use super::super::template::decimal;

use super::super::{Profiles, Results};
use super::{Architecture, Claim, Verdict};
use crate::aggregate::{EPISODES_TO_80_WITHIN, SUCCESS_PCT};

/// "CLSquare's NFQ learns the cart-pole within about 100 episodes", judged per seed
/// on the first episode whose test reaches 80 % (within fig 5.10's horizon of 120).
pub(super) fn nfq_reference(r: &Results, p: &Profiles, _arch: Architecture) -> Result<Claim> {
    let per_seed = r.table("nfq-reference", p.of("nfq-reference"), "per_seed")?;
    let rows = per_seed.rows(&[])?;
    let (mut fast, mut best, mut held, mut second) = (0usize, Vec::new(), Vec::new(), Vec::new());
    for &row in &rows {
        if per_seed.f("first_episode_80", row)?.is_some() {
            fast += 1;
        }
        best.push(per_seed.f("max_goal_reach_pct", row)?.unwrap_or(f64::NAN));
        if let Some(h) = per_seed.f("held_out_best_pct", row).ok().flatten() {
            held.push(h);
        }
        if let Some(s) = per_seed.f("second_at_best_episode_pct", row).ok().flatten() {
            second.push(s);
        }
    }
    let seeds = rows.len();
    let spread = |v: &[f64]| -> String {
        let mut v = v.to_vec();
        v.sort_by(f64::total_cmp);
        match (v.first(), v.last()) {
            (Some(lo), Some(hi)) => format!(
                "{}–{} % (median seed {} %)",
                decimal(*lo, 1),
                decimal(*hi, 1),
                decimal(crate::stats::median(&v), 1)
            ),
            _ => "—".into(),
        }
    };
    Ok(Claim {
        by_architecture: false,
        extended: None,
        id: "nfq-reference",
        profile: p.of("nfq-reference").to_string(),
        section: "CLSquare's NFQ demo (ours, issue 18)",
        claim: "NFQ as CLSquare's cart-pole demo runs it (hint-to-goal, goal not terminal, its costs, net and test) learns the plant within about 100 episodes",
        thesis: "not a thesis claim: our spec's reading of the demo's README, which names net 97 of the 99 its run saved, one per episode, as keeping the pole up, usually inside the goal",
        ours: format!(
            "{fast} of {seeds} seeds reach {SUCCESS_PCT:.0} % of the test starts (in the goal at the last cycle) by episode {EPISODES_TO_80_WITHIN}; per seed, best test {}; the best episode's policy on 1000 held-out starts {}; on the demo's own test (10 starts, 500 cycles) at that episode {}",
            spread(&best),
            spread(&held),
            spread(&second),
        ),
        short: Some(format!(
            "{fast} of {seeds} seeds reach {SUCCESS_PCT:.0} % by episode {EPISODES_TO_80_WITHIN}; best-episode policies on the held-out starts {}",
            spread(&held)
        )),
        verdict: if seeds == 0 {
            Verdict::NotTestable
        } else if 2 * fast >= seeds {
            Verdict::Confirmed
        } else if fast > 0 {
            Verdict::Partly
        } else {
            Verdict::NotReproduced
        },
        why: format!(
            "confirmed if at least half the seeds reach {SUCCESS_PCT:.0} % of the test starts by episode {EPISODES_TO_80_WITHIN}, partly if some do, else not reproduced"
        ),
    })
}
