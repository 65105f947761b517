//! Validation, expansion and keying of declared experiments, on small files written
//! for each test and on the repository's own `experiments/`.

use super::*;

/// Write `text` as `<name>.toml` in a folder of its own per `tag`: the experiment
/// name is the file stem, and tests run in parallel.
fn write_in(tag: &str, name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("xtask-exp-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(format!("{name}.toml"));
    std::fs::write(&p, text).unwrap();
    p
}

fn write(name: &str, text: &str) -> PathBuf {
    write_in(name, name, text)
}

const GOOD: &str = r#"description = "t"
[base]
episodes = 3
[base.plant]
kind = "cartpole"

[[learner]]
name = "esfq"
memory = { kind = "reservoir", size = 5 }
readout = { kind = "mlp", epochs = 5 }

[[learner]]
name = "nfq"
memory = { kind = "delay_line" }
readout = { kind = "mlp", epochs = 5 }

[profile.full]
delays = [1, 2]
seeds = 2
[profile.default]
delays = [1]
seeds = 1
learners = ["esfq"]
[profile.quick]
delays = [1]
seeds = 1
set = { episodes = 2, readout = { epochs = 3 } }
[profile.quick.override.esfq]
memory = { size = 4 }
"#;

#[test]
fn a_searched_learner_takes_the_nearest_searched_delay_and_names_a_missing_file() {
    let text = GOOD.replace(
        "name = \"nfq\"\nmemory = { kind = \"delay_line\" }",
        "name = \"nfq\"\nmemory = { kind = \"reservoir\", size = 5 }\nsearched = \"hpo\"",
    );
    let path = write_in("searched", "good", &text);
    // No adopted file for `full` (the only profile naming `nfq`): the file loads,
    // and asking for the cells names the file and the commands that make it.
    let e = Experiment::load(&path).unwrap();
    let err = e.cells("full").unwrap_err().to_string();
    assert!(
        err.contains("searched/hpo-full.toml") && err.contains("cargo xtask adopt hpo --profile full"),
        "{err}"
    );
    assert!(e.missing_searched("full").is_some() && e.missing_searched("default").is_none());
    let dir = path.parent().unwrap().join("searched");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("hpo-full.toml"),
        "profile = \"full\"\n[[delay]]\ndelay = 1\n[delay.settings]\n\"memory.spectral_radius\" = 0.11\n\
         [[delay]]\ndelay = 5\n[delay.settings]\n\"memory.spectral_radius\" = 0.55\n",
    )
    .unwrap();
    let e = Experiment::load(&path).unwrap();
    let cells = e.cells("full").unwrap();
    let rho = |d: usize| {
        cells
            .iter()
            .find(|c| c.identity.learner == "nfq" && c.identity.delay == d)
            .map(|c| match &c.config.memory {
                esfq::memory::MemoryConfig::Reservoir(p) => p.spectral_radius,
                _ => f64::NAN,
            })
            .unwrap()
    };
    // Delay 2 is nearer to 1 than to 5.
    assert_eq!((rho(1), rho(2)), (0.11, 0.11));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn searched_from_takes_another_profiles_search_and_must_name_a_profile() {
    let text = GOOD
        .replace(
            "name = \"nfq\"\nmemory = { kind = \"delay_line\" }",
            "name = \"nfq\"\nmemory = { kind = \"reservoir\", size = 5 }\nsearched = \"hpo\"",
        )
        .replace("[profile.full]\n", "[profile.full]\nsearched_from = \"default\"\n");
    let path = write_in("searched-from", "good", &text);
    let e = Experiment::load(&path).unwrap();
    let err = e.cells("full").unwrap_err().to_string();
    assert!(
        err.contains("searched/hpo-default.toml") && err.contains("cargo xtask adopt hpo --profile default"),
        "{err}"
    );
    let dir = path.parent().unwrap().join("searched");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("hpo-default.toml"),
        "profile = \"default\"\n[[delay]]\ndelay = 1\n[delay.settings]\n\"memory.spectral_radius\" = 0.23\n",
    )
    .unwrap();
    let cells = Experiment::load(&path).unwrap().cells("full").unwrap();
    let nfq: Vec<f64> = cells
        .iter()
        .filter(|c| c.identity.learner == "nfq")
        .map(|c| match &c.config.memory {
            esfq::memory::MemoryConfig::Reservoir(p) => p.spectral_radius,
            _ => f64::NAN,
        })
        .collect();
    assert!(!nfq.is_empty() && nfq.iter().all(|&r| r == 0.23), "{nfq:?}");
    std::fs::remove_dir_all(&dir).unwrap();

    let bad = text.replace("searched_from = \"default\"", "searched_from = \"fulll\"");
    let err = Experiment::load(&write_in("searched-from-bad", "good", &bad))
        .unwrap_err()
        .to_string();
    assert!(err.contains("searched_from") && err.contains("quick"), "{err}");
}

#[test]
fn cells_expand_learners_delays_and_seeds_with_merged_overrides() {
    let e = Experiment::load(&write("good", GOOD)).unwrap();
    assert_eq!(e.cells("full").unwrap().len(), 8);
    assert_eq!(e.cells("default").unwrap().len(), 1);
    let quick = e.cells("quick").unwrap();
    assert_eq!(quick.len(), 2);
    let esfq = &quick[0].config;
    assert_eq!(esfq.episodes, 2);
    match (&esfq.memory, &esfq.readout) {
        (esfq::memory::MemoryConfig::Reservoir(r), esfq::readout::ReadoutConfig::Mlp(m)) => {
            assert_eq!((r.size, m.epochs), (4, 3));
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(quick[1].identity.learner, "nfq");
}

#[test]
fn cache_keys_are_stable_and_change_with_any_parameter() {
    let e = Experiment::load(&write_in("keys", "good", GOOD)).unwrap();
    let full = e.cells("full").unwrap();
    // Golden value: this key must not change unless the identity, the resolved
    // run config or esfq::ALGORITHM_VERSION does.
    assert_eq!(full[0].key, "93dbed7c21b872de8317628cb8347948");
    let again = Experiment::load(&write_in("keys-again", "good", GOOD))
        .unwrap()
        .cells("full")
        .unwrap();
    assert_eq!(
        full.iter().map(|c| &c.key).collect::<Vec<_>>(),
        again.iter().map(|c| &c.key).collect::<Vec<_>>()
    );
    let changed = GOOD.replace("size = 5", "size = 6");
    let other = Experiment::load(&write_in("keys-changed", "good", &changed))
        .unwrap()
        .cells("full")
        .unwrap();
    assert_ne!(full[0].key, other[0].key, "a reservoir parameter must change the key");
    assert_eq!(
        full[4].key, other[4].key,
        "the other learner's cells must keep their keys"
    );
    let mut keys: Vec<&String> = full.iter().map(|c| &c.key).collect();
    keys.sort();
    keys.dedup();
    assert_eq!(keys.len(), 8, "every cell has its own key");
}

#[test]
fn seeds_of_runs_a_learner_on_another_learners_seeds_and_names_bad_values() {
    let plain = Experiment::load(&write_in("seeds-of-plain", "good", GOOD))
        .unwrap()
        .cells("full")
        .unwrap();
    let text = GOOD.replace(
        "name = \"nfq\"\nmemory = { kind = \"delay_line\" }",
        "name = \"nfq\"\nseeds_of = \"esfq\"\nmemory = { kind = \"delay_line\" }",
    );
    let paired = Experiment::load(&write_in("seeds-of", "good", &text))
        .unwrap()
        .cells("full")
        .unwrap();
    let seeds = |cells: &[Cell], learner: &str| -> Vec<u64> {
        cells
            .iter()
            .filter(|c| c.identity.learner == learner)
            .map(|c| c.config.seed)
            .collect()
    };
    assert_eq!(seeds(&paired, "nfq"), seeds(&paired, "esfq"));
    assert_ne!(seeds(&plain, "nfq"), seeds(&plain, "esfq"));
    // The owner's cells are untouched; the paired learner's are new cells.
    assert_eq!(seeds(&paired, "esfq"), seeds(&plain, "esfq"));
    assert_eq!(paired[0].key, plain[0].key);
    assert_ne!(paired[4].key, plain[4].key);
    assert!(
        paired
            .iter()
            .all(|c| c.identity.learner == "esfq" || c.identity.learner == "nfq")
    );
    // A chain (here a cycle) is refused: nfq → esfq → nfq.
    let cycle = text.replace("name = \"esfq\"\nmemory", "name = \"esfq\"\nseeds_of = \"nfq\"\nmemory");
    let e = Experiment::load(&write_in("seeds-of-cycle", "good", &cycle))
        .unwrap_err()
        .to_string();
    assert!(e.contains("itself runs on") && e.contains("seeds_of"), "{e}");
    for bad in ["\"nfk\"", "\"nfq\"", "3"] {
        let t = GOOD.replace(
            "name = \"nfq\"\nmemory",
            &format!("name = \"nfq\"\nseeds_of = {bad}\nmemory"),
        );
        let e = Experiment::load(&write_in("seeds-of-bad", "good", &t))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("seeds-of-bad") && e.contains(":12:") && e.contains("seeds_of") && e.contains("allowed: esfq"),
            "{e}"
        );
    }
}

/// `seeds_from` draws every run seed as the named experiment's cell of the same
/// learner, delay and seed index would: another file's cells pair with it seed by seed.
#[test]
fn seeds_from_draws_the_run_seeds_of_another_experiment() {
    let other = Experiment::load(&write_in("seeds-from", "other", GOOD))
        .unwrap()
        .cells("full")
        .unwrap();
    let plain = Experiment::load(&write_in("seeds-from", "mine", GOOD))
        .unwrap()
        .cells("full")
        .unwrap();
    let text = GOOD.replace("description = \"t\"", "description = \"t\"\nseeds_from = \"other\"");
    let borrowed = Experiment::load(&write_in("seeds-from", "borrowing", &text))
        .unwrap()
        .cells("full")
        .unwrap();
    let seeds = |cells: &[Cell]| cells.iter().map(|c| c.config.seed).collect::<Vec<_>>();
    assert_eq!(seeds(&borrowed), seeds(&other));
    assert_ne!(seeds(&plain), seeds(&other));
    // The identity stays its own, so the cells are new cells.
    assert!(borrowed.iter().all(|c| c.identity.experiment == "borrowing"));
    assert!(borrowed.iter().zip(&other).all(|(a, b)| a.key != b.key));
    let bad = GOOD.replace("description = \"t\"", "description = \"t\"\nseeds_from = \"a b\"");
    let e = Experiment::load(&write_in("seeds-from", "bad", &bad))
        .unwrap_err()
        .to_string();
    assert!(e.contains("bad.toml") && e.contains("seeds_from"), "{e}");
}

#[test]
fn run_seed_is_a_pure_function_of_the_identity() {
    let id = Identity {
        experiment: "e".into(),
        learner: "l".into(),
        delay: 3,
        seed: 1,
    };
    assert_eq!(id.run_seed(), id.clone().run_seed());
    assert_ne!(id.run_seed(), Identity { seed: 2, ..id.clone() }.run_seed());
    assert_ne!(id.run_seed(), Identity { delay: 4, ..id }.run_seed());
}

#[test]
fn unknown_top_level_key_is_named_with_its_line() {
    let bad = GOOD.replace("description = \"t\"", "description = \"t\"\nepisodez = 4");
    let e = Experiment::load(&write("unknown-key", &bad)).unwrap_err().to_string();
    assert!(
        e.contains("unknown-key.toml") && e.contains("line 2") && e.contains("episodez"),
        "{e}"
    );
}

#[test]
fn unknown_run_config_key_in_a_learner_is_named_with_file_and_line() {
    let bad = GOOD.replace(
        "memory = { kind = \"reservoir\", size = 5 }",
        "memory = { kind = \"reservoir\", sise = 5 }",
    );
    let e = Experiment::load(&write("bad-field", &bad)).unwrap_err().to_string();
    assert!(
        // The key's own line (9), in the learner's table.
        e.contains("bad-field.toml:9") && e.contains("learner `esfq`") && e.contains("sise"),
        "{e}"
    );
}

#[test]
fn out_of_range_value_is_named() {
    let bad = GOOD.replace("size = 5 }", "size = 5, leaking_rate = 2.0 }");
    let e = Experiment::load(&write("range", &bad)).unwrap_err().to_string();
    assert!(
        e.contains("memory.leaking_rate") && e.contains("(0, 1]") && e.contains("range.toml"),
        "{e}"
    );
}

#[test]
fn unknown_learner_in_a_profile_lists_the_declared_ones() {
    let bad = GOOD.replace("learners = [\"esfq\"]", "learners = [\"esfk\"]");
    let e = Experiment::load(&write("unknown-learner", &bad))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("esfk") && e.contains("declared: esfq, nfq") && e.contains("unknown-learner.toml:"),
        "{e}"
    );
}

#[test]
fn missing_profile_is_reported() {
    let bad = GOOD.replace(
        "[profile.default]\ndelays = [1]\nseeds = 1\nlearners = [\"esfq\"]\n",
        "",
    );
    let e = Experiment::load(&write("no-default", &bad)).unwrap_err().to_string();
    assert!(e.contains("[profile.default]"), "{e}");
}

const SEARCH: &str = r#"description = "s"
[search.base]
[search.base.plant]
kind = "cartpole"
[search.base.memory]
kind = "reservoir"

[[parameter]]
name = "spectral radius"
key = "memory.spectral_radius"
kind = "real"
range = [0.0, 1.0]
description = "memory"

[[parameter]]
name = "regularization"
key = "readout.regularization"
kind = "log-real"
range = [1e-3, 1e3]
when = "ridge"
description = "beta"
"#;

#[test]
fn search_space_parses_and_prints_its_ranges() {
    let e = Experiment::load(&write("search", SEARCH)).unwrap();
    let p = e.parameters();
    assert_eq!(p.len(), 2);
    assert_eq!(p[0].values_text(), "[0, 1]");
    assert_eq!(p[1].values_text(), "[1e-3, 1e3], log scale");
    assert!(e.cells("quick").unwrap().is_empty());
}

#[test]
fn search_parameter_with_an_unknown_key_is_named_with_its_line() {
    let bad = SEARCH.replace("key = \"memory.spectral_radius\"", "key = \"memory.spectral_raduis\"");
    let e = Experiment::load(&write("search-bad", &bad)).unwrap_err().to_string();
    assert!(
        e.contains("search-bad.toml:8") && e.contains("spectral radius") && e.contains("spectral_raduis"),
        "{e}"
    );
}

#[test]
fn log_real_parameter_needs_a_positive_range() {
    let bad = SEARCH.replace("range = [1e-3, 1e3]", "range = [0.0, 1e3]");
    let e = Experiment::load(&write("search-log", &bad)).unwrap_err().to_string();
    assert!(e.contains("regularization") && e.contains("0 < low < high"), "{e}");
}

#[test]
fn dotted_keys_merge_as_nested_tables() {
    let mut a: Table = toml::from_str("[readout]\nkind = \"mlp\"\nepochs = 300\n").unwrap();
    let b: Table = toml::from_str("\"readout.epochs\" = 20\n").unwrap();
    merge(&mut a, &b);
    assert_eq!(a["readout"]["epochs"].as_integer(), Some(20));
    assert_eq!(a["readout"]["kind"].as_str(), Some("mlp"));
}

#[test]
fn the_repository_experiments_all_validate() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../experiments");
    let all = load_all(&dir).unwrap();
    assert!(all.broken.is_empty(), "{:?}", all.broken);
    let all = all.experiments;
    assert!(all.contains_key("esfq-vs-nfq") && all.contains_key("reservoir-matrices"));
    assert_eq!(all["hpo"].parameters().len(), 8, "Table 5.1 has eight rows");
}

/// One broken declaration is listed with its own error and fails only what needs it.
#[test]
fn a_broken_file_is_set_aside_with_its_error_and_the_others_load() {
    let good = write_in("catalog", "good", GOOD);
    let dir = good.parent().unwrap();
    std::fs::write(
        dir.join("my-study.toml"),
        GOOD.replace("[base]", "[base]\nepisodez = 3"),
    )
    .unwrap();
    let all = load_all(dir).unwrap();
    assert!(all.experiments.contains_key("good"));
    let why = &all.broken["my-study"];
    assert!(why.contains("my-study.toml") && why.contains("episodez"), "{why}");
    let e = all.get("my-study").unwrap_err().to_string();
    assert!(e.contains("does not load") && e.contains("episodez"), "{e}");
    assert!(all.get("good").is_ok());
    assert!(all.get("nothing").unwrap_err().to_string().contains("does not exist"));
}

#[test]
fn grid_members_run_on_their_learners_seeds_and_profiles_may_name_the_learner() {
    let grid = "grid = { \"readout.regularization\" = [0.1, 10] }";
    let text = GOOD
        .replace(
            "name = \"nfq\"\nmemory = { kind = \"delay_line\" }\nreadout = { kind = \"mlp\", epochs = 5 }",
            &format!("name = \"nfq\"\nmemory = {{ kind = \"delay_line\" }}\nreadout = {{ kind = \"ridge\" }}\n{grid}"),
        )
        .replace("learners = [\"esfq\"]", "learners = [\"nfq\"]")
        .replace("[profile.quick.override.esfq]", "[profile.quick.override.nfq]")
        .replace("memory = { size = 4 }", "memory = { length = 3 }")
        .replace(
            "set = { episodes = 2, readout = { epochs = 3 } }",
            "set = { episodes = 2 }",
        );
    let e = Experiment::load(&write_in("grid", "good", &text)).unwrap();
    assert_eq!(e.grids().len(), 1);
    let plain = Experiment::load(&write_in("grid-plain", "good", &text.replace(&format!("\n{grid}"), ""))).unwrap();
    let seed_of = |e: &Experiment, p: &str, l: &str| -> Vec<u64> {
        e.cells(p)
            .unwrap()
            .iter()
            .filter(|c| c.identity.learner == l)
            .map(|c| c.config.seed)
            .collect()
    };
    let a = seed_of(&e, "full", "nfq@regularization=0.1");
    assert_eq!(a.len(), 4);
    assert_eq!(a, seed_of(&e, "full", "nfq@regularization=10.0"));
    assert_eq!(a, seed_of(&plain, "full", "nfq"), "the learner's own seeds");
    // `learners = ["nfq"]` and `override.nfq` reach every member.
    let default: Vec<String> = e
        .cells("default")
        .unwrap()
        .iter()
        .map(|c| c.identity.learner.clone())
        .collect();
    assert_eq!(default, ["nfq@regularization=0.1", "nfq@regularization=10.0"]);
    let quick = e.cells("quick").unwrap();
    let members: Vec<&Cell> = quick
        .iter()
        .filter(|c| c.identity.learner.starts_with("nfq@"))
        .collect();
    assert_eq!(members.len(), 2);
    for c in members {
        assert!(
            matches!(
                &c.config.memory,
                esfq::memory::MemoryConfig::DelayLine { length: Some(3) }
            ),
            "{:?}",
            c.config.memory
        );
    }
}

#[test]
fn a_negative_delay_is_named_as_no_delay_with_the_allowed_values() {
    let bad = GOOD.replace("delays = [1, 2]", "delays = [-1, 2]");
    let e = Experiment::load(&write_in("negative-delay", "good", &bad))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("good.toml:") && e.contains("profile `full`") && e.contains("-1 is no delay") && e.contains("≥ 0"),
        "{e}"
    );
}

/// The memory experiments (capacity, probes): their own file, beside these.
mod memory;

/// Searches declared from another (`[search] from`), and the working-reading searches.
mod derived;

/// The memory chosen by probe and the learners that train on it.
mod decoupling;
