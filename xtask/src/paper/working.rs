//! The working reading (issue 38): which of the second reading's four factors fitted
//! Q iteration needs, chosen from the ablation by a rule that survives multiplicity.
//! Declared here, with its unit tests, before any cell of `experiments/ablation.toml`
//! was computed.
//!
//! The ablation runs, for each factor F of the second reading, the arm "the second
//! reading without F" (`second-without-<F>`) on the second reading's own run seeds
//! (`seeds_from`), so that the judge's held-out score pairs seed by seed with the
//! second reading's committed cells. F's effect at delay d is the mean over seeds of
//! (second reading − without F) less the shift of the held-out floor that F causes by
//! itself (only the delay queue's reading moves a floor): a factor must lift what the
//! learner reaches, not what a policy that learns nothing reaches. Every candidate ×
//! delay is one one-sided test (H0: effect ≤ 0) with a bootstrap-t p-value, and the
//! whole family of [`CANDIDATES`] × [`DELAYS`] is Holm-adjusted at family-wise
//! [`ALPHA`]; F enters if its adjusted p lies below [`ALPHA`] at one delay or more.
//!
//! The judge is augmented-state NFQ, told the delay and every force in flight, so that
//! the memory cannot be what fails; no ESFQ number plays a part. With no factor
//! entering, the working reading is the literal one.

use anyhow::{Result, bail};

use super::Results;
use crate::stats::holm::{holm, p_above};

/// The learner the rule judges on.
pub const JUDGE: &str = super::reading::JUDGE;
/// The per-seed column it reads, through the ablation's tables.
pub const MEASURE: &str = crate::ablation::MEASURE;
/// The delays it judges at: every delayed one the ablation runs.
pub const DELAYS: [i64; 3] = [1, 2, 3];
/// The factors that may enter: the second reading's, as it declares them.
pub const CANDIDATES: [&str; 4] = super::reading::DECLARED;
/// The family-wise error rate of the whole family of tests.
pub const ALPHA: f64 = 0.05;
/// The ablation arm that leaves a candidate out is named this, then the factor.
pub const WITHOUT: &str = "second-without-";
/// The working reading as `experiments/working-reading.toml` declares it: the factors
/// the rule let in on the ablation's 240 judge cells (every input the rule reads),
/// committed before any cell of that experiment. A test checks the file against this
/// list; the paper checks the list against the rule applied to the committed table.
pub const DECLARED: [&str; 2] = ["queue-first-choice", "mlp-reinit"];

/// One candidate at one delay: the judge's paired per-seed differences (second
/// reading − the arm without the factor), and the floor's own shift under the factor
/// (the second reading's best held-out floor − the arm's).
#[derive(Debug, Clone)]
pub struct Paired {
    pub factor: String,
    pub delay: i64,
    pub differences: Vec<f64>,
    pub floor_shift: f64,
}

/// One test of the family, as the rule decided it.
#[derive(Debug, Clone, PartialEq)]
pub struct Test {
    pub factor: String,
    pub delay: i64,
    pub pairs: usize,
    /// Mean paired difference [points].
    pub mean: f64,
    pub floor_shift: f64,
    /// One-sided bootstrap-t p of H0: mean difference ≤ the floor's shift.
    pub p: f64,
    /// Holm-adjusted over the whole family.
    pub p_holm: f64,
}

impl Test {
    /// Whether this test, on its own, lets its factor in.
    pub fn passes(&self) -> bool {
        self.p_holm < ALPHA
    }
}

/// What the rule chose, and every test it read.
#[derive(Debug, Clone, PartialEq)]
pub struct WorkingReading {
    /// The factors that entered, in the order of [`CANDIDATES`]; empty: the literal reading.
    pub factors: Vec<String>,
    /// Candidate by candidate, delay by delay.
    pub tests: Vec<Test>,
}

/// The rule. Every candidate must be present at every delay with at least two pairs,
/// so that a half-run sweep chooses nothing.
pub fn choose(paired: &[Paired]) -> Result<WorkingReading> {
    let mut tests = Vec::new();
    for factor in CANDIDATES {
        for delay in DELAYS {
            let Some(row) = paired.iter().find(|p| p.factor == factor && p.delay == delay) else {
                bail!(
                    "the ablation lacks {WITHOUT}{factor} for {JUDGE} at d = {delay}: \
                     the working reading's rule needs every candidate at d = {DELAYS:?} (finish the sweep)"
                );
            };
            if row.differences.len() < 2 || row.differences.iter().any(|d| !d.is_finite()) {
                bail!(
                    "{WITHOUT}{factor} at d = {delay}: {} paired values ({:?}); the rule needs two or more, all finite",
                    row.differences.len(),
                    row.differences
                );
            }
            let what = format!("working-reading/{factor}/{delay}");
            tests.push(Test {
                factor: factor.to_string(),
                delay,
                pairs: row.differences.len(),
                mean: crate::stats::mean(&row.differences),
                floor_shift: row.floor_shift,
                p: p_above(&row.differences, row.floor_shift, &what),
                p_holm: f64::NAN,
            });
        }
    }
    let adjusted = holm(&tests.iter().map(|t| t.p).collect::<Vec<_>>());
    for (t, a) in tests.iter_mut().zip(adjusted) {
        t.p_holm = a;
    }
    let factors = CANDIDATES
        .iter()
        .filter(|f| tests.iter().any(|t| t.factor == **f && t.passes()))
        .map(|f| f.to_string())
        .collect();
    Ok(WorkingReading { factors, tests })
}

/// The rule's inputs from `TARGET/PROFILE`'s `ablation_pairs` and `ablation` tables:
/// per candidate and delay, the judge's (second reading − arm) per seed, and the
/// floors' difference.
pub fn paired_from(r: &Results, target: &str, profile: &str) -> Result<Vec<Paired>> {
    let pairs = r.table(target, profile, "ablation_pairs")?;
    let table = r.table(target, profile, "ablation")?;
    let floor = |arm: &str, d: i64| -> Result<f64> {
        let rows = table.rows(&[("arm", arm), ("learner", JUDGE), ("delay", &d.to_string())])?;
        let [row] = rows.as_slice() else {
            bail!(
                "{target}/{profile}/ablation: {} rows for {arm}, {JUDGE}, d = {d}; need one",
                rows.len()
            );
        };
        table.finite("floor_held_out_pct", *row)
    };
    let mut out = Vec::new();
    for factor in CANDIDATES {
        let arm = format!("{WITHOUT}{factor}");
        for delay in DELAYS {
            let rows = pairs.rows(&[("arm", &arm), ("learner", JUDGE), ("delay", &delay.to_string())])?;
            if rows.is_empty() {
                continue;
            }
            let mut differences = Vec::new();
            for row in rows {
                differences.push(-pairs.finite("difference_pct", row)?);
            }
            out.push(Paired {
                factor: factor.to_string(),
                delay,
                differences,
                floor_shift: floor(crate::ablation::SECOND, delay)? - floor(&arm, delay)?,
            });
        }
    }
    Ok(out)
}

/// The rule applied to `TARGET/PROFILE`'s ablation, as a sentence with its tests; an
/// error if it does not pick the declared working reading.
pub fn describe(r: &Results, target: &str, profile: &str) -> Result<String> {
    let reading = choose(&paired_from(r, target, profile)?)?;
    let names = if reading.factors.is_empty() {
        "none: the working reading is the literal one".to_string()
    } else {
        reading
            .factors
            .iter()
            .map(|f| format!("`{f}`"))
            .collect::<Vec<_>>()
            .join(" + ")
    };
    let passed: Vec<String> = reading
        .tests
        .iter()
        .filter(|t| t.passes())
        .map(|t| {
            format!(
                "{} at d = {} (+{:.1} points, Holm p = {:.4})",
                t.factor,
                t.delay,
                t.mean - t.floor_shift,
                t.p_holm
            )
        })
        .collect();
    if reading.factors != DECLARED {
        bail!(
            "{target}/{profile}: the working reading's rule picks {:?}, but experiments/working-reading.toml \
             declares {DECLARED:?} (working::DECLARED): the committed table and the declaration disagree",
            reading.factors
        );
    }
    Ok(format!(
        "the factors that enter by the working reading's rule ({} tests of {JUDGE}'s {MEASURE}, family-wise {:.0} %): {names}{}",
        reading.tests.len(),
        ALPHA * 100.0,
        if passed.is_empty() {
            String::new()
        } else {
            format!("; passing: {}", passed.join(", "))
        }
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Ten paired differences with mean `m` and a spread of about ±`s`.
    fn sample(m: f64, s: f64) -> Vec<f64> {
        [-1.5, -1.0, -0.6, -0.3, 0.0, 0.1, 0.4, 0.7, 1.0, 1.2]
            .iter()
            .map(|z| m + s * z)
            .collect()
    }

    fn family(at: impl Fn(&str, i64) -> (Vec<f64>, f64)) -> Vec<Paired> {
        let mut out = Vec::new();
        for f in CANDIDATES {
            for d in DELAYS {
                let (differences, floor_shift) = at(f, d);
                out.push(Paired {
                    factor: f.into(),
                    delay: d,
                    differences,
                    floor_shift,
                });
            }
        }
        out
    }

    /// The situation the referee described: `mlp-reinit` lifts the judge by tens of
    /// points everywhere, and each other factor clears 0 at one delay by a hair, which
    /// an unadjusted 95 % rule lets in and this one must not.
    #[test]
    fn only_the_robust_factor_enters_when_the_others_pass_by_a_hair_at_one_delay() {
        let hair = |f: &str, d: i64| match (f, d) {
            ("mlp-reinit", _) => (sample(50.0, 15.0), 0.0),
            ("hint-to-goal", 3) | ("mlp-autoscale", 2) => (sample(4.0, 6.0), 0.0),
            ("queue-first-choice", 3) => (sample(5.0, 6.0), 1.0),
            _ => (sample(0.0, 6.0), 0.0),
        };
        let r = choose(&family(hair)).unwrap();
        assert_eq!(r.factors, ["mlp-reinit"]);
        // The hairs do pass at 5 % unadjusted: the adjustment is what keeps them out.
        let hairs: Vec<&Test> = r
            .tests
            .iter()
            .filter(|t| t.factor != "mlp-reinit" && t.mean > 3.0)
            .collect();
        assert_eq!(hairs.len(), 3);
        assert!(hairs.iter().all(|t| t.p < ALPHA && !t.passes()), "{hairs:#?}");
        assert!(r.tests.iter().filter(|t| t.factor == "mlp-reinit").all(Test::passes));
        assert_eq!(r.tests.len(), CANDIDATES.len() * DELAYS.len());
    }

    /// A lift that is only the floor's own rise is no lift; the same lift over a
    /// floor that stays put enters.
    #[test]
    fn a_factor_that_lifts_only_the_floor_stays_out() {
        let floor_only = |f: &str, _d: i64| match f {
            "queue-first-choice" => (sample(8.0, 2.0), 8.0),
            "mlp-reinit" => (sample(50.0, 15.0), 0.0),
            _ => (sample(0.0, 6.0), 0.0),
        };
        assert_eq!(choose(&family(floor_only)).unwrap().factors, ["mlp-reinit"]);
        let real = |f: &str, d: i64| match f {
            "queue-first-choice" => (sample(8.0, 2.0), 0.0),
            _ => floor_only(f, d),
        };
        assert_eq!(
            choose(&family(real)).unwrap().factors,
            ["queue-first-choice", "mlp-reinit"]
        );
    }

    #[test]
    fn nothing_entering_leaves_the_literal_reading() {
        let r = choose(&family(|_, _| (sample(0.0, 5.0), 0.0))).unwrap();
        assert!(r.factors.is_empty());
        assert!(r.tests.iter().all(|t| t.p_holm >= t.p));
    }

    /// Every ablation cell is fig 5.7's cell of its learner, delay and seed index with
    /// exactly its arm's factors merged (as sensitivity.toml declares them), and it runs
    /// on the second reading's run seed of that learner, delay and seed index.
    #[test]
    fn the_ablation_arms_are_fig5_7s_cells_with_their_factors_on_the_second_readings_seeds() {
        use super::super::reading::tests::unseeded;
        use crate::experiment::{Experiment, merge};
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../experiments");
        let literal = Experiment::load(&dir.join("esfq-vs-nfq.toml")).unwrap();
        let second = Experiment::load(&dir.join("second-reading.toml")).unwrap();
        let ablation = Experiment::load(&dir.join("ablation.toml")).unwrap();
        let text = std::fs::read_to_string(dir.join("sensitivity.toml")).unwrap();
        let file: toml::Table = toml::from_str(&text).unwrap();
        let declared = file["factor"].as_table().unwrap();
        let arm_factors = |arm: &str| -> Vec<&str> {
            match arm {
                "mlp-reinit" => vec!["mlp-reinit"],
                "reinit-autoscale" => vec!["mlp-reinit", "mlp-autoscale"],
                a => {
                    let left_out = a.strip_prefix(WITHOUT).expect("an arm of the ablation");
                    assert!(CANDIDATES.contains(&left_out), "{a}");
                    CANDIDATES.iter().copied().filter(|f| *f != left_out).collect()
                }
            }
        };
        let members = ablation.factor_members();
        for profile in crate::experiment::PROFILES {
            let key = |c: &crate::experiment::Cell| (c.identity.learner.clone(), c.identity.delay, c.identity.seed);
            let lit: std::collections::BTreeMap<_, _> = literal
                .cells(profile)
                .unwrap()
                .into_iter()
                .map(|c| (key(&c), c))
                .collect();
            let sec: std::collections::BTreeMap<_, _> = second
                .cells(profile)
                .unwrap()
                .into_iter()
                .map(|c| (key(&c), c))
                .collect();
            let cells = ablation.cells(profile).unwrap();
            assert!(!cells.is_empty(), "{profile}");
            for cell in cells {
                let m = members
                    .iter()
                    .find(|m| m.member == cell.identity.learner)
                    .expect("only arms run");
                let at = (m.learner.clone(), cell.identity.delay, cell.identity.seed);
                let mut expected = unseeded(&lit[&at].config);
                for f in arm_factors(&m.factor) {
                    merge(&mut expected, declared[f].as_table().unwrap());
                }
                let expected = esfq::config::RunConfig::from_toml(&toml::to_string(&expected).unwrap()).unwrap();
                assert_eq!(
                    unseeded(&expected),
                    unseeded(&cell.config),
                    "{profile}: {}",
                    cell.identity.label()
                );
                assert_eq!(
                    cell.config.seed,
                    sec[&at].config.seed,
                    "{profile}: {}",
                    cell.identity.label()
                );
                assert_ne!(cell.config.seed, lit[&at].config.seed);
            }
        }
    }

    /// Every working-reading cell is fig 5.7's cell of its learner, delay and seed index
    /// (the extra seeds: of the seed index less fig 5.7's seeds) with exactly the
    /// declared factors merged and fig 5.10's held-out threshold set, on seeds of its
    /// own: neither fig 5.7's nor the second reading's, which the rule chose on.
    #[test]
    fn the_working_reading_experiment_is_fig5_7s_with_exactly_the_declared_factors() {
        use super::super::reading::tests::unseeded;
        use crate::experiment::{Experiment, merge};
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../experiments");
        let literal = Experiment::load(&dir.join("esfq-vs-nfq.toml")).unwrap();
        let second = Experiment::load(&dir.join("second-reading.toml")).unwrap();
        let working = Experiment::load(&dir.join("working-reading.toml")).unwrap();
        let text = std::fs::read_to_string(dir.join("sensitivity.toml")).unwrap();
        let file: toml::Table = toml::from_str(&text).unwrap();
        let factors = file["factor"].as_table().unwrap();
        let threshold: toml::Table = toml::from_str(&format!(
            "test = {{ held_out = {{ first_reaching = {:.1} }} }}",
            crate::aggregate::SUCCESS_PCT
        ))
        .unwrap();
        for profile in crate::experiment::PROFILES {
            let key = |c: &crate::experiment::Cell| (c.identity.learner.clone(), c.identity.delay, c.identity.seed);
            let lit: std::collections::BTreeMap<_, _> = literal
                .cells(profile)
                .unwrap()
                .into_iter()
                .map(|c| (key(&c), c))
                .collect();
            let seeds_of_second: std::collections::BTreeSet<u64> =
                second.cells(profile).unwrap().iter().map(|c| c.config.seed).collect();
            let per_learner = lit.keys().map(|k| k.2).max().unwrap() + 1;
            let cells = working.cells(profile).unwrap();
            assert!(cells.len() >= lit.len(), "{profile}");
            for cell in &cells {
                let at = (
                    cell.identity.learner.clone(),
                    cell.identity.delay,
                    cell.identity.seed % per_learner,
                );
                let mut expected = unseeded(&lit[&at].config);
                for f in DECLARED {
                    merge(&mut expected, factors[f].as_table().unwrap());
                }
                merge(&mut expected, &threshold);
                let expected = esfq::config::RunConfig::from_toml(&toml::to_string(&expected).unwrap()).unwrap();
                assert_eq!(
                    unseeded(&expected),
                    unseeded(&cell.config),
                    "{profile}: {}",
                    cell.identity.label()
                );
                assert!(
                    !seeds_of_second.contains(&cell.config.seed),
                    "{}",
                    cell.identity.label()
                );
                if cell.identity.seed < per_learner {
                    assert_ne!(cell.config.seed, lit[&at].config.seed);
                }
            }
            // Every fig 5.7 cell has its working-reading twin.
            for k in lit.keys() {
                assert!(cells.iter().any(|c| key(c) == *k), "{profile}: {k:?}");
            }
            if profile == "full" {
                // The headline learners run 20 seeds at d <= 3, the others 10.
                let n = |l: &str, d: usize| {
                    cells
                        .iter()
                        .filter(|c| c.identity.learner == l && c.identity.delay == d)
                        .count()
                };
                for l in [
                    "esfq-washout-1",
                    "esfq-action-feedback",
                    "esfq-extended-action-feedback",
                    JUDGE,
                ] {
                    assert_eq!((n(l, 0), n(l, 3), n(l, 4)), (20, 20, 10), "{l}");
                }
                assert_eq!((n("esfq", 0), n("nfq-delay-line", 3)), (10, 10));
            }
        }
        assert!(DECLARED.iter().all(|f| CANDIDATES.contains(f)));
    }

    #[test]
    fn a_half_run_sweep_chooses_nothing() {
        let mut f = family(|_, _| (sample(50.0, 5.0), 0.0));
        f.retain(|p| !(p.factor == "mlp-autoscale" && p.delay == 2));
        let e = choose(&f).unwrap_err().to_string();
        assert!(
            e.contains("second-without-mlp-autoscale") && e.contains("finish the sweep"),
            "{e}"
        );
        let mut f = family(|_, _| (sample(50.0, 5.0), 0.0));
        f[0].differences = vec![1.0];
        assert!(choose(&f).unwrap_err().to_string().contains("two or more"));
    }
}
