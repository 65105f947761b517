//! Paired comparisons over seeds: a learner against the learner whose run seeds it
//! shares (`seeds_of`, the one-at-a-time factors of a sensitivity study), and the two
//! search strategies delay by delay. Each resamples whole pairs, so the spread the two
//! sides share cancels.

use std::collections::BTreeMap;

use anyhow::Result;
use polars::prelude::*;

use super::{PERCENT_DIFFERENCE, RESAMPLES, holm, mean, mean_interval, replicates, rng_for, sample_std};

/// Paired differences: for each (learner, the learner whose seeds it runs on) in
/// `pairs` and each delay, the per-seed difference of the max goal reach (learner −
/// versus) over the seed indices both ran, its mean and standard deviation (ddof 1),
/// and a 95 % bootstrap interval of the mean that resamples whole pairs, so the
/// spread the two share (the same reservoir, weights and starts) cancels. Needs the
/// `per_seed` table.
pub fn paired(per_seed: &DataFrame, pairs: &[(String, String)]) -> Result<DataFrame> {
    let rows = paired_rows(per_seed, "max_goal_reach_pct", pairs, "paired")?;
    Ok(df!(
        "learner" => rows.iter().map(|r| r.learner.clone()).collect::<Vec<_>>(),
        "versus" => rows.iter().map(|r| r.versus.clone()).collect::<Vec<_>>(),
        "delay" => rows.iter().map(|r| r.delay).collect::<Vec<_>>(),
        "pairs" => rows.iter().map(|r| r.pairs).collect::<Vec<_>>(),
        "mean_difference_pct" => rows.iter().map(|r| r.mean).collect::<Vec<_>>(),
        "std_difference_pct" => rows.iter().map(|r| r.sd).collect::<Vec<_>>(),
        "ci95_low" => rows.iter().map(|r| r.lo).collect::<Vec<_>>(),
        "ci95_high" => rows.iter().map(|r| r.hi).collect::<Vec<_>>(),
    )?)
}

/// One paired comparison at one delay.
struct PairRow {
    learner: String,
    versus: String,
    delay: i64,
    pairs: i64,
    mean: f64,
    sd: f64,
    lo: f64,
    hi: f64,
    /// Means of each side over the pairs.
    mean_learner: f64,
    mean_versus: f64,
    /// The per-seed differences themselves.
    diffs: Vec<f64>,
}

/// The paired differences of `column` of `per_seed` for each pair and delay; the
/// bootstrap stream of each is named by `tag`, the pair and the delay.
fn paired_rows(per_seed: &DataFrame, column: &str, pairs: &[(String, String)], tag: &str) -> Result<Vec<PairRow>> {
    let learner = per_seed.column("learner")?.str()?.clone();
    let delay = per_seed.column("delay")?.i64()?.clone();
    let seed = per_seed.column("seed")?.i64()?.clone();
    let value = per_seed.column(column)?.f64()?.clone();
    let mut by: BTreeMap<(String, i64, i64), f64> = BTreeMap::new();
    for i in 0..per_seed.height() {
        if let (Some(l), Some(d), Some(s), Some(v)) = (learner.get(i), delay.get(i), seed.get(i), value.get(i)) {
            by.insert((l.to_string(), d, s), v);
        }
    }
    let mut delays: Vec<i64> = by.keys().map(|k| k.1).collect();
    delays.sort_unstable();
    delays.dedup();
    let mut rows = Vec::new();
    for (l, versus) in pairs {
        for &d in &delays {
            let both: Vec<(f64, f64)> = by
                .range((l.clone(), d, i64::MIN)..=(l.clone(), d, i64::MAX))
                .filter_map(|((_, _, s), v)| by.get(&(versus.clone(), d, *s)).map(|w| (*v, *w)))
                .collect();
            if both.is_empty() {
                continue;
            }
            let diffs: Vec<f64> = both.iter().map(|(v, w)| v - w).collect();
            let m = mean(&diffs);
            let sd = sample_std(&diffs);
            let reps = replicates(&diffs, &mut rng_for(&format!("{tag}/{l}/{versus}/{d}")), RESAMPLES);
            let (lo, hi) = mean_interval(&diffs, &reps, PERCENT_DIFFERENCE);
            rows.push(PairRow {
                learner: l.clone(),
                versus: versus.clone(),
                delay: d,
                pairs: diffs.len() as i64,
                mean: m,
                sd,
                lo,
                hi,
                mean_learner: mean(&both.iter().map(|p| p.0).collect::<Vec<_>>()),
                mean_versus: mean(&both.iter().map(|p| p.1).collect::<Vec<_>>()),
                diffs,
            });
        }
    }
    Ok(rows)
}

/// The sensitivity study's table: for every factor member (`[factor.*]`) against its
/// learner under the literal reading, per delay and measure (`best`: the best test;
/// `final`: the last episode's test; `held_out_best`: the best episode's policy on
/// the held-out starts, where the runs have them), the paired per-seed difference
/// (factor − literal), its mean with a 95 % bootstrap-t interval over the seed
/// pairs, and both sides' means; and the two-sided bootstrap-t p of each effect with
/// its Holm adjustment over the learner's whole family at that measure (every factor
/// × delay), so that a reader can tell an effect from the chance of 55 looks. Needs the
/// `per_seed` table.
pub fn sensitivity(per_seed: &DataFrame, members: &[crate::experiment::FactorMember]) -> Result<DataFrame> {
    let mut measures = vec![("best", "max_goal_reach_pct"), ("final", "final_goal_reach_pct")];
    if per_seed.column("held_out_best_pct").is_ok() {
        measures.push(("held_out_best", "held_out_best_pct"));
    }
    let pairs: Vec<(String, String)> = members.iter().map(|m| (m.member.clone(), m.learner.clone())).collect();
    let factor_of: BTreeMap<&str, &str> = members.iter().map(|m| (m.member.as_str(), m.factor.as_str())).collect();
    let (mut learner, mut factor, mut delay, mut measure, mut n) = (vec![], vec![], vec![], vec![], vec![]);
    let (mut m, mut sd, mut lo, mut hi, mut lit, mut fac) = (vec![], vec![], vec![], vec![], vec![], vec![]);
    let (mut p2, mut holm_p) = (vec![], vec![]);
    for (name, column) in measures {
        let rows = paired_rows(per_seed, column, &pairs, &format!("sensitivity/{name}"))?;
        // Holm over each learner's family at this measure: every factor × delay.
        let p: Vec<f64> = rows
            .iter()
            .map(|r| holm::p_two_sided(&r.diffs, &format!("sensitivity-p/{name}/{}/{}", r.learner, r.delay)))
            .collect();
        let mut adjusted = vec![f64::NAN; rows.len()];
        let mut learners: Vec<&str> = rows.iter().map(|r| r.versus.as_str()).collect();
        learners.sort_unstable();
        learners.dedup();
        for l in learners {
            let at: Vec<usize> = (0..rows.len()).filter(|&i| rows[i].versus == l).collect();
            let a = holm::holm(&at.iter().map(|&i| p[i]).collect::<Vec<_>>());
            for (i, v) in at.into_iter().zip(a) {
                adjusted[i] = v;
            }
        }
        p2.extend(p);
        holm_p.extend(adjusted);
        for r in rows {
            learner.push(r.versus.clone());
            factor.push(
                factor_of
                    .get(r.learner.as_str())
                    .copied()
                    .unwrap_or_default()
                    .to_string(),
            );
            delay.push(r.delay);
            measure.push(name.to_string());
            n.push(r.pairs);
            m.push(r.mean);
            sd.push(r.sd);
            lo.push(r.lo);
            hi.push(r.hi);
            lit.push(r.mean_versus);
            fac.push(r.mean_learner);
        }
    }
    Ok(df!(
        "learner" => learner, "factor" => factor, "delay" => delay, "measure" => measure, "pairs" => n,
        "mean_literal_pct" => lit, "mean_factor_pct" => fac,
        "mean_difference_pct" => m, "std_difference_pct" => sd, "ci95_low" => lo, "ci95_high" => hi,
        "p_two_sided" => p2, "p_holm" => holm_p,
    )?)
}

/// The search strategies side by side: for each strategy other than `versus`, over
/// the delays both searched, the per-delay difference of the final incumbents' losses
/// (strategy − versus; negative = the strategy found the better configuration), its
/// mean with a 95 % bootstrap interval that resamples whole delays, and how many
/// delays each side won. Needs the `best_per_delay` table (strategy, delay, loss).
///
/// An incumbent's loss is the search's own estimate on the seeds it ran, so both
/// sides are optimistic; they are equally so, since both strategies share the budget
/// and the intensification.
pub fn strategies(best: &DataFrame, versus: &str) -> Result<DataFrame> {
    let strategy = best.column("strategy")?.str()?.clone();
    let delay = best.column("delay")?.i64()?.clone();
    let loss = best.column("loss")?.f64()?.clone();
    let mut by: BTreeMap<(String, i64), f64> = BTreeMap::new();
    for i in 0..best.height() {
        if let (Some(s), Some(d), Some(l)) = (strategy.get(i), delay.get(i), loss.get(i)) {
            by.insert((s.to_string(), d), l);
        }
    }
    let names: std::collections::BTreeSet<String> = by.keys().map(|k| k.0.clone()).collect();
    let (mut sn, mut sv, mut sd, mut sm, mut slo, mut shi, mut sw, mut sl, mut st) =
        (vec![], vec![], vec![], vec![], vec![], vec![], vec![], vec![], vec![]);
    for name in names.iter().filter(|n| n.as_str() != versus) {
        let diffs: Vec<f64> = by
            .iter()
            .filter(|((s, _), _)| s == name)
            .filter_map(|((_, d), l)| by.get(&(versus.to_string(), *d)).map(|w| l - w))
            .collect();
        if diffs.is_empty() {
            continue;
        }
        let reps = replicates(&diffs, &mut rng_for(&format!("strategies/{name}/{versus}")), RESAMPLES);
        let (lo, hi) = mean_interval(&diffs, &reps, PERCENT_DIFFERENCE);
        sn.push(name.clone());
        sv.push(versus.to_string());
        sd.push(diffs.len() as i64);
        sm.push(mean(&diffs));
        slo.push(lo);
        shi.push(hi);
        sw.push(diffs.iter().filter(|&&x| x < 0.0).count() as i64);
        sl.push(diffs.iter().filter(|&&x| x > 0.0).count() as i64);
        st.push(diffs.iter().filter(|&&x| x == 0.0).count() as i64);
    }
    Ok(df!(
        "strategy" => sn, "versus" => sv, "delays" => sd, "mean_loss_difference" => sm,
        "ci95_low" => slo, "ci95_high" => shi, "better" => sw, "worse" => sl, "equal" => st,
    )?)
}
