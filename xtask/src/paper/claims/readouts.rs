//! §5.5.2 and §5.5.3: the linear (ridge) readout, on the pendulum and with a very
//! large reservoir.

use anyhow::{Result, bail};

use super::super::{Profiles, Results, Tab};
use super::{Architecture, Claim, Verdict, comparative, has_held_out, pct};

/// The column a best-run rule reads in a `max_goal_reach` table, and how to name it:
/// the best episodes' policies on the held-out starts where the runs have them (a best
/// of 120 tests on one set is biased upwards), else the best test.
fn best_column(t: &Tab) -> Result<(&'static str, &'static str)> {
    Ok(if has_held_out(t)? {
        (
            "max_held_out_best",
            "best-episode policy on the held-out starts, best seed",
        )
    } else {
        ("max_over_seeds", "best test, best seed")
    })
}

/// A ridge readout fails on the pendulum (best ridge run below 20 %).
pub(super) fn ridge_pendulum(r: &Results, p: &Profiles, _arch: Architecture) -> Result<Claim> {
    let rp = r.table("ridge-pendulum", p.of("ridge-pendulum"), "max_goal_reach")?;
    let (column, read) = best_column(&rp)?;
    let grid = r
        .table_if_any("ridge-pendulum", p.of("ridge-pendulum"), "grid_choice")?
        .is_some();
    let ridge = rp.by_delay("esfq-ridge", column)?;
    let mlp = rp.by_delay("esfq", column)?;
    if ridge.is_empty() || mlp.is_empty() {
        bail!(
            "ridge-pendulum/{}/max_goal_reach: no rows of learner `esfq-ridge` or `esfq`",
            p.of("ridge-pendulum")
        );
    }
    let (rb, mb) = (
        ridge.iter().map(|p| p.1).fold(0.0, f64::max),
        mlp.iter().map(|p| p.1).fold(0.0, f64::max),
    );
    Ok(Claim {
        by_architecture: false,
        extended: None,
        id: "ridge-pendulum",
        profile: p.of("ridge-pendulum").to_string(),
        section: "§5.5.2",
        claim: "a ridge readout fails on the pendulum",
        thesis: "fails (the §5.5 opening; the section survives as a title)",
        ours: format!(
            "ridge ({}) {} vs MLP {} ({read}){}",
            if grid { "β chosen from the grid" } else { "β = 1" },
            pct(rb),
            pct(mb),
            if mb < 20.0 {
                "; the MLP readout fails as well, so this does not tell the readouts apart"
            } else {
                ""
            }
        ),
        short: Some(format!(
            "ridge {} vs MLP {} ({read}){}",
            pct(rb),
            pct(mb),
            if mb < 20.0 { "; both fail" } else { "" }
        )),
        verdict: comparative(
            mb >= 20.0,
            if rb < 20.0 {
                Verdict::Confirmed
            } else {
                Verdict::NotReproduced
            },
        ),
        why: "the claim is that ridge fails where the MLP works: not testable if the MLP's best run is below 20 % too; else confirmed if ridge's best run is below 20 % (a best run: the best seed's best-episode policy on the held-out starts where the runs have them, else its best test)".into(),
    })
}

/// A very large reservoir with a ridge readout does not rescue ESFQ.
pub(super) fn large_reservoir(r: &Results, p: &Profiles, _arch: Architecture) -> Result<Claim> {
    let lr = r.table("large-reservoir", p.of("large-reservoir"), "max_goal_reach")?;
    let (column, read) = best_column(&lr)?;
    let beta = match r.table_if_any("large-reservoir", p.of("large-reservoir"), "grid_choice")? {
        Some(_) => "β chosen per N from the grid",
        None => "β = 1",
    };
    let (mut best_by_n, mut largest): (Vec<(f64, f64)>, f64) = (Vec::new(), 0.0);
    for row in 0..lr.frame().height() {
        let n = lr.f("reservoir_size", row)?.unwrap_or(0.0);
        let v = lr.f(column, row)?.unwrap_or(0.0);
        largest = largest.max(n);
        best_by_n.push((n, v));
    }
    let at_largest = best_by_n
        .iter()
        .filter(|p| p.0 == largest)
        .map(|p| p.1)
        .fold(0.0, f64::max);
    let smallest = best_by_n.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
    let at_smallest = best_by_n
        .iter()
        .filter(|p| p.0 == smallest)
        .map(|p| p.1)
        .fold(0.0, f64::max);
    // The premise: ESFQ with its MLP readout works on the cart-pole where the linear
    // readout needs rescuing: the 20-unit MLP ESFQ of §5.5.2 (120 episodes, as here).
    let rp = r.table("ridge-pendulum", p.of("large-reservoir"), "max_goal_reach")?;
    let mlp = rp.by_delay("esfq", best_column(&rp)?.0)?;
    let mlp_best = mlp.iter().map(|p| p.1).fold(0.0, f64::max);
    Ok(Claim {
        by_architecture: false,
        extended: None,
        id: "large-reservoir",
        profile: p.of("large-reservoir").to_string(),
        section: "§5.5.3",
        claim: "a very large reservoir with a linear readout does not rescue ESFQ",
        thesis: "inferred from the title \"Very Large Reservoir\" and the §5.5 opening",
        ours: format!(
            "N = {largest:.0}: {} (N = {smallest:.0}: {}; {read}, {beta}); ESFQ with the MLP readout (§5.5.2's runs): {}",
            pct(at_largest),
            pct(at_smallest),
            pct(mlp_best)
        ),
        short: Some(format!(
            "linear readout, N = {largest:.0}: {} (N = {smallest:.0}: {}); MLP readout: {} ({read})",
            pct(at_largest),
            pct(at_smallest),
            pct(mlp_best)
        )),
        verdict: comparative(
            mlp_best >= 20.0,
            if at_largest < 20.0 {
                Verdict::Confirmed
            } else {
                Verdict::NotReproduced
            },
        ),
        why: "rescue = best run ≥ 20 % (the best seed's best-episode policy on the held-out starts where the runs have them, else its best test); the claim presumes the MLP readout works where the linear one fails: not testable if ESFQ's MLP best run is below 20 % too".into(),
    })
}
