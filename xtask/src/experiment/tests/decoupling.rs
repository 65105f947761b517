//! The decoupling experiment's declarations (issue 39): the grid and the rule of
//! `probe-choice.toml`, and `probe-chosen.toml`'s learners under the working reading
//! on augmented-state NFQ's seeds. Fixed here before any learning cell that reads the
//! choice.

use super::*;

fn repo(name: &str) -> Experiment {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../experiments");
    Experiment::load(&dir.join(format!("{name}.toml"))).unwrap()
}

#[test]
fn the_probe_choice_grid_and_rule_are_the_declared_ones() {
    let e = repo("probe-choice");
    let (rule, memories) = e.probe_choice().expect("a choice rule");
    assert_eq!(
        (
            rule.memory.as_str(),
            rule.target.as_str(),
            rule.min_r2,
            rule.by.as_str()
        ),
        ("feedback", "in_flight", 0.95, "size")
    );
    let members: Vec<_> = memories.iter().filter(|m| m.point.is_some()).collect();
    assert_eq!(members.len(), 5 * 2 * 2 * 2 * 2);
    let values = |key: &str| {
        let mut v: Vec<String> = members
            .iter()
            .map(|m| {
                let p = &m.point.as_ref().unwrap().1;
                p.iter().find(|(k, _)| k == key).unwrap().1.to_string()
            })
            .collect();
        v.sort();
        v.dedup();
        v
    };
    assert_eq!(values("size"), ["100", "20", "200", "50", "500"]);
    assert_eq!(values("activation"), ["\"logistic\"", "\"tanh\""]);
    assert_eq!(values("spectral_radius"), ["0.9", "0.99"]);
    assert_eq!(values("leaking_rate"), ["0.5", "1.0"]);
    assert_eq!(values("feedback_scaling"), ["1.0", "3.0"]);
    // Every member is the feedback reservoir of esfq-action-feedback at its point.
    for m in &members {
        assert_eq!(m.memory["washout"], toml::Value::Integer(1));
        assert_eq!(m.memory["action_feedback"], toml::Value::Boolean(true));
    }
    assert_eq!(e.probe_delays("full"), [1, 2, 3, 4, 5]);
    let jobs = e.probe_jobs("full").unwrap();
    assert_eq!(jobs.len(), 80 * 5 * 3, "every member at d = 1-5, 3 seeds");
    assert!(
        jobs.iter()
            .all(|j| j.behaviour.name() == "random" && j.config.episodes == 600)
    );
}

/// The learners that train on the choice run under the working reading (the same
/// base as working-reading.toml) and on working-reading's nfq-augmented run seeds,
/// with the chosen reservoir's settings and nothing else of it changed.
#[test]
fn probe_chosen_runs_on_augmented_state_nfqs_working_reading_seeds() {
    let chosen = repo("probe-chosen");
    let working = repo("working-reading");
    let Body::Learning(c) = &chosen.body else { panic!() };
    let Body::Learning(w) = &working.body else { panic!() };
    assert_eq!(c.base, w.base, "the working reading's base");
    for profile in PROFILES {
        if chosen.missing_searched(profile).is_some() {
            continue; // the choice of this profile is not adopted yet
        }
        let nfq: std::collections::BTreeMap<(usize, u64), u64> = working
            .cells(profile)
            .unwrap()
            .into_iter()
            .filter(|x| x.identity.learner == "nfq-augmented")
            .map(|x| ((x.identity.delay, x.identity.seed), x.config.seed))
            .collect();
        let cells = chosen.cells(profile).unwrap();
        assert!(!cells.is_empty());
        for cell in &cells {
            assert!(cell.identity.learner.starts_with("esfq-probe-chosen"));
            let at = (cell.identity.delay, cell.identity.seed);
            if let Some(seed) = nfq.get(&at) {
                assert_eq!(cell.config.seed, *seed, "{}", cell.identity.label());
            }
            let esfq::memory::MemoryConfig::Reservoir(r) = &cell.config.memory else {
                panic!()
            };
            assert!(r.action_feedback && r.washout == 1);
            assert_eq!(
                r.state_to_readout,
                cell.identity.learner == "esfq-probe-chosen-extended"
            );
        }
        if profile == "full" {
            for d in 0..=5 {
                let n = cells
                    .iter()
                    .filter(|x| x.identity.learner == "esfq-probe-chosen" && x.identity.delay == d)
                    .count();
                assert_eq!(n, if d <= 3 { 20 } else { 10 }, "d = {d}");
            }
            // Every cell pairs with a committed working-reading nfq-augmented cell.
            assert!(
                cells
                    .iter()
                    .all(|x| nfq.contains_key(&(x.identity.delay, x.identity.seed)))
            );
        }
    }
}

/// The adopted choice of every profile is the rule applied to that profile's
/// committed probes: what the learners read is what the rule picks.
#[test]
fn each_adopted_choice_is_the_rule_applied_to_the_committed_probes() {
    let e = repo("probe-choice");
    let (rule, memories) = e.probe_choice().unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    for profile in ["default", "full"] {
        let table = root.join("results/probe-choice").join(profile);
        if !table.join("probes.parquet").exists() {
            continue;
        }
        let probes = crate::figures::read_table(&table, "probes").unwrap();
        let members = crate::probe_choice::members(&probes, memories, rule, e.probe_max_size(profile)).unwrap();
        let delays = e.probe_delays(profile);
        let chosen = crate::probe_choice::choose(&members, &delays, rule).expect("a member qualifies");
        let adopted = root.join(format!("experiments/searched/probe-choice-{profile}.toml"));
        let text = std::fs::read_to_string(&adopted).unwrap();
        let t: toml::Table = toml::from_str(&text).unwrap();
        let entries = t["delay"].as_array().unwrap();
        assert_eq!(entries.len(), delays.len(), "{profile}: one entry per probed delay");
        for entry in entries {
            assert_eq!(
                entry["member"].as_str(),
                Some(members[chosen].name.as_str()),
                "{profile}"
            );
        }
    }
}
