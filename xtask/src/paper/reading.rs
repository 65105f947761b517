//! The second reading of the thesis (issue 18): which of the readings the thesis leaves
//! open make the NFQ baseline learn, chosen by a rule fixed in advance from the
//! `sensitivity` table, so that ESFQ's numbers cannot steer the choice.
//!
//! The rule was declared (paper/src/replication.md, "Which reading?") before any
//! sensitivity cell was computed. It reads only augmented-state NFQ, the learner that
//! is told every force in flight, so the reading is judged where the memory cannot be
//! what fails.

use anyhow::{Context, Result, bail};

use super::Results;

/// The learner the rule judges on.
pub const JUDGE: &str = "nfq-augmented";
/// The measure: the best episode's policy on the held-out starts (no best-of-200
/// selection on the starts it is scored on).
pub const MEASURE: &str = "held_out_best";
/// The delays it judges at: delayed, and where the beam oracle reaches most starts.
pub const DELAYS: [i64; 3] = [1, 3, 5];
/// The factors that may enter. Not candidates: what the thesis states (its control
/// cycle of 0.05 s and 200 episodes, so `cycle-0-02s` and `episodes-1000`), and a
/// change of the start set (`narrow-starts`), which changes the task the verdicts are
/// about rather than the reading of it.
pub const CANDIDATES: [&str; 8] = [
    "hint-to-goal",
    "goal-not-terminal",
    "queue-wait",
    "queue-first-choice",
    "mlp-reinit",
    "mlp-autoscale",
    "epsilon-0-1",
    "failure-cost-1",
];
/// Readings of one choice that exclude each other: at most one of them enters.
const EXCLUSIVE: [[&str; 2]; 1] = [["queue-wait", "queue-first-choice"]];
/// Without a factor that passes, CLSquare's demo reading (issue 18's reference).
pub const FALLBACK: [&str; 2] = ["hint-to-goal", "goal-not-terminal"];

/// The second reading as `experiments/second-reading.toml` declares it: what
/// [`choose`] picked from the full sweep's table. [`describe`] fails on the full table
/// if the rule picks anything else, and a test checks the experiment file against it.
pub const DECLARED: [&str; 4] = ["hint-to-goal", "queue-first-choice", "mlp-reinit", "mlp-autoscale"];

/// One row of the `sensitivity` table the rule reads: a factor's paired effect on
/// the judge at one delay.
#[derive(Debug, Clone)]
pub struct Effect {
    pub factor: String,
    pub delay: i64,
    pub mean: f64,
    pub low: f64,
    pub high: f64,
}

/// What the rule chose, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct Reading {
    /// The factors of the second reading, in the order of [`CANDIDATES`].
    pub factors: Vec<String>,
    /// True when no factor passed and the reading is [`FALLBACK`].
    pub fallback: bool,
}

/// The rule: a candidate enters if its 95 % interval lies above 0 at one or more of
/// [`DELAYS`] and below 0 at none; of exclusive readings that both pass, the one with
/// the larger mean effect over those delays enters. Every delay must be present for a
/// factor to be judged, so a half-run sweep chooses nothing.
pub fn choose(effects: &[Effect]) -> Result<Reading> {
    let mut passed: Vec<(&str, f64)> = Vec::new();
    for factor in CANDIDATES {
        let rows: Vec<&Effect> = effects
            .iter()
            .filter(|e| e.factor == factor && DELAYS.contains(&e.delay))
            .collect();
        if DELAYS.iter().any(|d| !rows.iter().any(|e| e.delay == *d)) {
            bail!(
                "the sensitivity table lacks {factor} for {JUDGE} ({MEASURE}) at one of d = {DELAYS:?}: \
                 the rule needs every one (finish the sweep)"
            );
        }
        let above = rows.iter().any(|e| e.low > 0.0);
        let below = rows.iter().any(|e| e.high < 0.0);
        if above && !below {
            let mean = rows.iter().map(|e| e.mean).sum::<f64>() / rows.len() as f64;
            passed.push((factor, mean));
        }
    }
    for pair in EXCLUSIVE {
        let both: Vec<(&str, f64)> = passed.iter().copied().filter(|p| pair.contains(&p.0)).collect();
        if let [a, b] = both.as_slice() {
            // The smaller leaves; on a tie, the first of the pair stays.
            let loser = if b.1 > a.1 { a.0 } else { b.0 };
            passed.retain(|p| p.0 != loser);
        }
    }
    Ok(if passed.is_empty() {
        Reading {
            factors: FALLBACK.iter().map(|f| f.to_string()).collect(),
            fallback: true,
        }
    } else {
        Reading {
            factors: passed.iter().map(|p| p.0.to_string()).collect(),
            fallback: false,
        }
    })
}

/// The rule applied to `TARGET/PROFILE`'s `sensitivity` table, as a sentence.
pub fn describe(r: &Results, target: &str, profile: &str) -> Result<String> {
    let t = r.table(target, profile, "sensitivity")?;
    let mut effects = Vec::new();
    for row in t.rows(&[("learner", JUDGE), ("measure", MEASURE)])? {
        // A null or NaN interval (one pair) would read as "contains 0" and let a
        // factor pass "below 0 at none" at a delay never judged: refuse it.
        let finite = |col: &str| {
            t.finite(col, row).with_context(|| {
                format!("the rule needs a finite effect and interval at every delay it judges ({JUDGE}, {MEASURE})")
            })
        };
        effects.push(Effect {
            factor: t.text("factor", row)?,
            delay: finite("delay")? as i64,
            mean: finite("mean_difference_pct")?,
            low: finite("ci95_low")?,
            high: finite("ci95_high")?,
        });
    }
    let reading = choose(&effects)?;
    // The experiment was declared from the full sweep; it must still be what the rule picks.
    if profile == "full" && reading.factors != DECLARED {
        bail!(
            "{target}/{profile}: the rule picks {:?}, but experiments/second-reading.toml declares {DECLARED:?} \
             (reading::DECLARED): declare the rule's choice there and rerun it",
            reading.factors
        );
    }
    let names = reading
        .factors
        .iter()
        .map(|f| format!("`{f}`"))
        .collect::<Vec<_>>()
        .join(" + ");
    Ok(if reading.fallback {
        format!("no candidate passes the rule, so the second reading is the fallback, CLSquare's demo reading: {names}")
    } else {
        format!("the factors that pass the rule: {names}")
    })
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    /// A factor and its (mean, low, high) at each of [`DELAYS`].
    type Row = (&'static str, [(f64, f64, f64); 3]);

    fn effects(f: &[Row]) -> Vec<Effect> {
        let mut out = Vec::new();
        for (factor, at) in f {
            for (d, (mean, low, high)) in DELAYS.iter().zip(at) {
                out.push(Effect {
                    factor: factor.to_string(),
                    delay: *d,
                    mean: *mean,
                    low: *low,
                    high: *high,
                });
            }
        }
        out
    }

    /// Every candidate with no effect (an interval around 0 at each delay).
    fn neutral() -> Vec<Row> {
        CANDIDATES.iter().map(|f| (*f, [(0.0, -1.0, 1.0); 3])).collect()
    }

    #[test]
    fn a_factor_enters_only_above_zero_somewhere_and_below_nowhere() {
        let mut f = neutral();
        f[0].1 = [(5.0, 1.0, 9.0), (0.0, -1.0, 1.0), (0.0, -1.0, 1.0)]; // hint-to-goal: enters
        f[1].1 = [(5.0, 1.0, 9.0), (-5.0, -9.0, -1.0), (0.0, -1.0, 1.0)]; // goal: mixed, out
        f[7].1 = [(0.5, -0.5, 1.5); 3]; // failure cost: never above 0, out
        let r = choose(&effects(&f)).unwrap();
        assert_eq!(
            r,
            Reading {
                factors: vec!["hint-to-goal".into()],
                fallback: false
            }
        );
    }

    #[test]
    fn of_two_queue_readings_the_larger_mean_enters() {
        let mut f = neutral();
        f[2].1 = [(2.0, 0.5, 4.0); 3]; // queue-wait
        f[3].1 = [(3.0, 0.5, 6.0); 3]; // queue-first-choice
        f[5].1 = [(1.0, 0.1, 2.0); 3]; // mlp-autoscale
        let r = choose(&effects(&f)).unwrap();
        assert_eq!(
            r.factors,
            vec!["queue-first-choice".to_string(), "mlp-autoscale".to_string()]
        );
    }

    #[test]
    fn without_a_passing_factor_the_demo_reading_is_the_fallback() {
        let r = choose(&effects(&neutral())).unwrap();
        assert!(r.fallback);
        assert_eq!(r.factors, FALLBACK.map(String::from).to_vec());
    }

    #[test]
    fn a_sweep_with_a_missing_delay_chooses_nothing() {
        let mut e = effects(&neutral());
        e.retain(|x| !(x.factor == "mlp-reinit" && x.delay == 3));
        let err = choose(&e).unwrap_err().to_string();
        assert!(err.contains("mlp-reinit") && err.contains("finish the sweep"), "{err}");
    }

    /// The run config of `cell` as a TOML table, its seed removed.
    pub(in crate::paper) fn unseeded(c: &esfq::config::RunConfig) -> toml::Table {
        let mut t = toml::Table::try_from(c).unwrap();
        t.remove("seed");
        t
    }

    #[test]
    fn the_second_reading_experiment_is_fig5_7s_with_exactly_the_declared_factors() {
        use crate::experiment::{Experiment, merge};
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../experiments");
        let literal = Experiment::load(&dir.join("esfq-vs-nfq.toml")).unwrap();
        let second = Experiment::load(&dir.join("second-reading.toml")).unwrap();
        // The factors as the sensitivity study declares them.
        let text = std::fs::read_to_string(dir.join("sensitivity.toml")).unwrap();
        let file: toml::Table = toml::from_str(&text).unwrap();
        let factors = file["factor"].as_table().unwrap();
        for profile in crate::experiment::PROFILES {
            let (l, s) = (literal.cells(profile).unwrap(), second.cells(profile).unwrap());
            assert_eq!(l.len(), s.len(), "{profile}");
            for (a, b) in l.iter().zip(&s) {
                assert_eq!(
                    (&a.identity.learner, a.identity.delay, a.identity.seed),
                    (&b.identity.learner, b.identity.delay, b.identity.seed)
                );
                let mut expected = unseeded(&a.config);
                for f in DECLARED {
                    merge(&mut expected, factors[f].as_table().unwrap());
                }
                // Through the library's parser, so that defaults compare as defaults.
                let expected = esfq::config::RunConfig::from_toml(&toml::to_string(&expected).unwrap()).unwrap();
                assert_eq!(
                    unseeded(&expected),
                    unseeded(&b.config),
                    "{profile}: {}",
                    b.identity.label()
                );
            }
        }
        // And the declared reading is one the rule can pick: candidates, one queue reading.
        assert!(DECLARED.iter().all(|f| CANDIDATES.contains(f)));
    }

    #[test]
    fn factors_that_are_not_candidates_never_enter() {
        let mut e = effects(&neutral());
        e.extend(effects(&[
            ("episodes-1000", [(30.0, 20.0, 40.0); 3]),
            ("narrow-starts", [(30.0, 20.0, 40.0); 3]),
        ]));
        assert!(choose(&e).unwrap().fallback);
    }

    /// Fig 5.10's held-out replays (issue 38): every cell is its source reading's cell of
    /// the same learner, delay and seed index, on the same run seed, with 120 episodes and
    /// the first 80 % policy judged on the held-out starts, and nothing else changed.
    #[test]
    fn the_fig5_10_replays_are_their_readings_cells_cut_to_120_episodes_with_first_reaching() {
        use crate::experiment::{Experiment, merge};
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../experiments");
        // Fig 5.10's first 120 episodes (a profile that runs fewer keeps its own).
        let extra = |episodes: usize| -> toml::Table {
            toml::from_str(&format!(
                "episodes = {}\ntest = {{ held_out = {{ first_reaching = {:.1} }} }}",
                episodes.min(crate::aggregate::EPISODES_TO_80_WITHIN as usize),
                crate::aggregate::SUCCESS_PCT
            ))
            .unwrap()
        };
        for (replay, source) in [
            ("fig5.10-held-out", "esfq-vs-nfq"),
            ("fig5.10-held-out-second", "second-reading"),
        ] {
            let r = Experiment::load(&dir.join(format!("{replay}.toml"))).unwrap();
            let s = Experiment::load(&dir.join(format!("{source}.toml"))).unwrap();
            for profile in crate::experiment::PROFILES {
                let key = |c: &crate::experiment::Cell| (c.identity.learner.clone(), c.identity.delay, c.identity.seed);
                let src: std::collections::BTreeMap<_, _> =
                    s.cells(profile).unwrap().into_iter().map(|c| (key(&c), c)).collect();
                let cells = r.cells(profile).unwrap();
                assert!(!cells.is_empty(), "{replay} {profile}");
                for c in &cells {
                    let from = &src[&key(c)];
                    assert_eq!(
                        c.config.seed,
                        from.config.seed,
                        "{replay} {profile}: {}",
                        c.identity.label()
                    );
                    let mut expected = unseeded(&from.config);
                    merge(&mut expected, &extra(from.config.episodes));
                    let expected = esfq::config::RunConfig::from_toml(&toml::to_string(&expected).unwrap()).unwrap();
                    assert_eq!(
                        unseeded(&expected),
                        unseeded(&c.config),
                        "{replay} {profile}: {}",
                        c.identity.label()
                    );
                }
            }
        }
    }
}
