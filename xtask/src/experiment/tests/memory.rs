//! Validation and expansion of the memory experiments: memory capacity and task probes.

use super::*;

const CAPACITY: &str = r#"description = "mc"
[capacity]
train = 300
test = 200
[capacity.profile.full]
draws = 3
[capacity.profile.default]
draws = 2
[capacity.profile.quick]
draws = 1
max_size = 30

[[reservoir]]
name = "plain"

[[reservoir]]
name = "sizes"
inputs = 4
vary = { size = [10, 50] }
"#;

#[test]
fn a_capacity_experiment_expands_entries_values_and_draws_with_distinct_seeds() {
    let e = Experiment::load(&write("capacity-good", CAPACITY)).unwrap();
    let full = e.measurements("full").unwrap();
    // plain ×3, sizes 10 ×3, sizes 50 ×3.
    assert_eq!(full.len(), 9);
    let seeds: std::collections::BTreeSet<u64> = full.iter().map(|m| m.seed).collect();
    assert_eq!(seeds.len(), 9, "every draw has its own seed");
    assert_eq!(full[3].params.size, 10);
    assert_eq!(full[3].inputs, 4);
    assert_eq!((full[3].parameter.as_str(), full[3].value), ("size", 10.0));
    assert_eq!(full[0].protocol.train, 300);
    // quick leaves out the 50-unit reservoir; the same identity keeps its seed.
    let quick = e.measurements("quick").unwrap();
    assert_eq!(quick.len(), 2);
    assert_eq!(quick[1].seed, full[3].seed);
    // Not a learning experiment: no cells.
    assert!(e.cells("full").unwrap().is_empty());
}

#[test]
fn a_bad_capacity_experiment_names_the_file_and_what_is_wrong() {
    let two = CAPACITY.replace(
        "vary = { size = [10, 50] }",
        "vary = { size = [10], leaking_rate = [0.5] }",
    );
    let e = Experiment::load(&write("capacity-two", &two)).unwrap_err().to_string();
    assert!(e.contains("capacity-two.toml") && e.contains("one parameter"), "{e}");
    let bad = CAPACITY.replace("vary = { size = [10, 50] }", "vary = { spectral_radius = [-1.0] }");
    let e = format!("{:#}", Experiment::load(&write("capacity-bad", &bad)).unwrap_err());
    assert!(e.contains("capacity-bad.toml") && e.contains("spectral_radius"), "{e}");
    let no_profile = CAPACITY.replace("[capacity.profile.quick]\ndraws = 1\nmax_size = 30\n", "");
    let e = Experiment::load(&write("capacity-profile", &no_profile))
        .unwrap_err()
        .to_string();
    assert!(e.contains("[capacity.profile.quick]"), "{e}");
    let orphan = "description = \"x\"\n[[reservoir]]\nname = \"a\"\n";
    let e = Experiment::load(&write("capacity-orphan", orphan))
        .unwrap_err()
        .to_string();
    assert!(e.contains("[capacity]"), "{e}");
    let orphan = "description = \"x\"\n[[memory]]\nname = \"a\"\n";
    let e = Experiment::load(&write("probe-orphan", orphan))
        .unwrap_err()
        .to_string();
    assert!(e.contains("[probe]"), "{e}");
    // Two kinds in one file are named, not half ignored.
    let mixed = format!("{CAPACITY}\n[probe]\n");
    let e = Experiment::load(&write("capacity-mixed", &mixed))
        .unwrap_err()
        .to_string();
    assert!(e.contains("[capacity]/[[reservoir]] and [probe]/[[memory]]"), "{e}");
}

#[test]
fn a_probe_experiment_expands_memories_delays_and_seeds_and_shares_the_behaviour() {
    let text = r#"description = "p"
[probe]
episodes = 20
[probe.profile.full]
delays = [1, 3]
seeds = 2
[probe.profile.default]
delays = [1]
seeds = 1
[probe.profile.quick]
delays = [1]
seeds = 1

[[memory]]
name = "r"
memory = { kind = "reservoir" }

[[memory]]
name = "a"
memory = { kind = "augmented_state" }
"#;
    let e = Experiment::load(&write("probes-good", text)).unwrap();
    let jobs = e.probe_jobs("full").unwrap();
    assert_eq!(jobs.len(), 2 * 2 * 2);
    assert_eq!((jobs[0].config.delay, jobs[2].config.delay), (1, 3));
    assert_eq!(jobs[0].config.episodes, 20);
    // The same (delay, seed) gives every memory the same behaviour seed.
    assert_eq!(jobs[0].config.seed, jobs[4].config.seed);
    assert_ne!(jobs[0].config.seed, jobs[1].config.seed);
    let bad = text.replace("kind = \"augmented_state\"", "kind = \"reservoir\", size = 0");
    let err = format!("{:#}", Experiment::load(&write("probes-bad", &bad)).unwrap_err());
    assert!(err.contains("probes-bad.toml") && err.contains("memory `a`"), "{err}");
}

#[test]
fn a_learned_behaviour_probes_every_memory_again_on_the_named_runs_policy() {
    // GOOD's full profile runs learners esfq and nfq at delays 1 and 2, seeds 0 and 1.
    let learning = write_in("probes-learned", "runs", GOOD);
    let probe = |delays: &str| {
        format!(
            r#"description = "p"
[probe]
episodes = 20
[probe.learned]
experiment = "runs"
learner = "nfq"
[probe.profile.full]
delays = {delays}
seeds = 1
[probe.profile.default]
delays = [1]
seeds = 1
[probe.profile.quick]
delays = [1]
seeds = 1

[[memory]]
name = "r"
memory = {{ kind = "reservoir" }}
"#
        )
    };
    let e = Experiment::load(&write_in("probes-learned", "p", &probe("[1]"))).unwrap();
    let jobs = e.probe_jobs("full").unwrap();
    let names: Vec<&str> = jobs.iter().map(|j| j.behaviour.name()).collect();
    assert_eq!(names, ["random", "nfq"]);
    let runs = Experiment::load(&learning).unwrap().cells("full").unwrap();
    let BehaviourJob::Learned { cell, epsilon, .. } = &jobs[1].behaviour else {
        panic!("learned")
    };
    let expected = runs
        .iter()
        .find(|c| c.identity.learner == "nfq" && c.identity.delay == 1 && c.identity.seed == 0)
        .unwrap();
    assert_eq!((&cell.key, *epsilon), (&expected.key, 0.0));
    // Both behaviours start from the same seed: the memory's draw is the same.
    assert_eq!(jobs[0].config.seed, jobs[1].config.seed);
    // A probed delay the runs do not cover is named.
    let e = Experiment::load(&write_in("probes-learned", "q", &probe("[1, 7]"))).unwrap();
    let err = format!("{:#}", e.probe_jobs("full").unwrap_err());
    assert!(
        err.contains("d = 7") && err.contains("runs.toml") && err.contains("`nfq`"),
        "{err}"
    );
}
