//! A search declared from another (`[search] from`, `factors`, replaced and added
//! parameters, `requires`), on small files and on the repository's working-reading
//! searches (issue 39), whose declaration these tests fix before any of their cells.

use super::*;
use crate::search::Space;

const PARENT: &str = r#"description = "parent"
[search.base]
episodes = 3
[search.base.plant]
kind = "cartpole"
[search.base.memory]
kind = "reservoir"
[search.base.readout]
kind = "mlp"
[search.profile.full]
delays = [1, 2, 3]
settings = { evaluations = 9, initial = 3, max_seeds = 4 }

[[parameter]]
name = "spectral radius"
key = "memory.spectral_radius"
kind = "real"
range = [0.0, 1.0]
description = "rho"

[[parameter]]
name = "reservoir size"
key = "memory.size"
kind = "choice"
choices = [10, 20]
description = "N"
"#;

const FACTORS: &str = r#"description = "factors"
[base]
[base.plant]
kind = "cartpole"
[[learner]]
name = "esfq"
[profile.full]
delays = [1]
seeds = 1
[factor.reinit]
readout = { reinit_each_iteration = true }
[factor.queue]
delay_queue = "first_choice"
"#;

/// Write the parent, the factors file and `child` into one folder; load the child.
fn load_child(tag: &str, child: &str) -> Result<Experiment> {
    write_in(tag, "parent", PARENT);
    write_in(tag, "factors", FACTORS);
    Experiment::load(&write_in(tag, "child", child))
}

const CHILD: &str = r#"description = "child"
[search]
from = "parent"
factors_from = "factors"
factors = ["reinit", "queue"]
[search.base]
gamma = 0.9
[search.profile.full]
delays = [4]

[[parameter]]
name = "reservoir size"
key = "memory.size"
kind = "choice"
choices = [10, 20, 500]
description = "N, wider"

[[parameter]]
name = "action feedback"
key = "memory.action_feedback"
kind = "categorical"
choices = [false, true]
description = "a"

[[parameter]]
name = "feedback scaling"
key = "memory.feedback_scaling"
kind = "log-real"
range = [0.1, 10.0]
requires = { "memory.action_feedback" = true }
description = "s"
"#;

#[test]
fn a_derived_search_inherits_merges_factors_and_replaces_parameters_by_key() {
    let e = load_child("derived-ok", CHILD).unwrap();
    let (base, full) = e.search_profile("full").unwrap();
    let config = esfq::config::RunConfig::from_toml(&toml::to_string(base).unwrap()).unwrap();
    assert_eq!((config.episodes, config.gamma), (3, 0.9));
    assert_eq!(config.delay_queue, esfq::plant::QueueStart::FirstChoice);
    assert!(matches!(config.readout, esfq::readout::ReadoutConfig::Mlp(ref m) if m.reinit_each_iteration));
    // The profile's own key over the parent's; the parent's budget kept.
    assert_eq!(full.delays, [4]);
    assert_eq!((full.settings.evaluations, full.settings.max_seeds), (9, 4));
    let keys: Vec<&str> = e.parameters().iter().map(|p| p.key.as_str()).collect();
    assert_eq!(
        keys,
        [
            "memory.spectral_radius",
            "memory.size",
            "memory.action_feedback",
            "memory.feedback_scaling"
        ]
    );
    assert_eq!(e.parameters()[1].choices.as_ref().unwrap().len(), 3);
}

#[test]
fn a_parameter_that_requires_another_is_left_out_where_the_requirement_fails() {
    let e = load_child("derived-requires", CHILD).unwrap();
    let space = Space::new(e.parameters(), "mlp").unwrap();
    // Coordinates: radius, size, feedback (false | true), scaling.
    let off = space.snap(&[0.5, 0.5, 0.25, 0.5]);
    let on = space.snap(&[0.5, 0.5, 0.75, 0.5]);
    assert!(!space.settings(&off).contains_key("memory.feedback_scaling"));
    assert_eq!(space.active(&off), [true, true, true, false]);
    let s = space.settings(&on);
    assert_eq!(s["memory.action_feedback"], toml::Value::Boolean(true));
    assert!((s["memory.feedback_scaling"].as_float().unwrap() - 1.0).abs() < 1e-9);
    // Where it does not apply, its coordinate takes one canonical value: two points of
    // the same configuration are one point (one trial), not two.
    assert_eq!(space.snap(&[0.5, 0.5, 0.25, 0.1]), space.snap(&[0.5, 0.5, 0.25, 0.9]));
    assert_ne!(space.snap(&[0.5, 0.5, 0.75, 0.1]), space.snap(&[0.5, 0.5, 0.75, 0.9]));
}

#[test]
fn requires_names_a_searched_parameter_only() {
    // A fixed parameter's `choices` are descriptive: it sets nothing a point can test.
    let child = CHILD.replace(
        "name = \"action feedback\"\nkey = \"memory.action_feedback\"\nkind = \"categorical\"\nchoices = [false, true]",
        "name = \"action feedback\"\nkey = \"memory.action_feedback\"\nkind = \"fixed\"\nchoices = [false, true]\noptimized = false\nvalue = true",
    );
    assert_ne!(child, CHILD);
    let e = load_child("derived-requires-fixed", &child).unwrap_err().to_string();
    assert!(e.contains("a searched parameter"), "{e}");
}

#[test]
fn a_derived_search_names_the_file_and_line_of_what_is_wrong() {
    let err = |tag: &str, child: String| load_child(tag, &child).unwrap_err().to_string();
    let e = err(
        "derived-factor",
        CHILD.replace("\"reinit\", \"queue\"", "\"reinit\", \"nope\""),
    );
    assert!(
        e.contains("child.toml") && e.contains("`nope`") && e.contains("queue, reinit"),
        "{e}"
    );
    let e = err("derived-from", CHILD.replace("from = \"parent\"", "from = \"factors\""));
    assert!(
        e.contains("factors.toml") && e.contains("not a search experiment"),
        "{e}"
    );
    let e = err(
        "derived-requires-bad",
        CHILD.replace("\"memory.action_feedback\" = true", "\"memory.washout\" = 1"),
    );
    assert!(
        e.contains("child.toml:") && e.contains("memory.washout") && e.contains("no parameter declared before it"),
        "{e}"
    );
    // An inherited parameter's error points into the parent, at its own line.
    write_in("derived-parent-line", "factors", FACTORS);
    write_in(
        "derived-parent-line",
        "parent",
        &PARENT.replace("range = [0.0, 1.0]", "range = [1.0, 0.0]"),
    );
    let e = Experiment::load(&write_in("derived-parent-line", "child", CHILD))
        .unwrap_err()
        .to_string();
    assert!(e.contains("parent.toml:") && e.contains("low < high"), "{e}");
    // A cycle of `from` ends with an error, not a stack overflow.
    let cyclic = CHILD.replace("from = \"parent\"", "from = \"child\"");
    let e = err("derived-cycle", cyclic);
    assert!(e.contains("a chain of more than"), "{e}");
}

fn repo_experiment(name: &str) -> Experiment {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../experiments");
    Experiment::load(&dir.join(format!("{name}.toml"))).unwrap()
}

/// The working-reading search (issue 39) is hpo's search, read from hpo.toml: the
/// same space and budget, the objective's run config with exactly the working
/// reading's factors merged, as sensitivity.toml declares them, and the declared
/// screen; at delays 1-5.
#[test]
fn hpo_working_is_hpos_search_under_the_working_reading_with_the_screen() {
    use crate::paper::working::DECLARED;
    let hpo = repo_experiment("hpo");
    let working = repo_experiment("hpo-working");
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../experiments");
    let sens: toml::Table = toml::from_str(&std::fs::read_to_string(dir.join("sensitivity.toml")).unwrap()).unwrap();
    for profile in PROFILES {
        let (hb, hp) = hpo.search_profile(profile).unwrap();
        let (wb, wp) = working.search_profile(profile).unwrap();
        let mut expected = hb.clone();
        for f in DECLARED {
            merge(&mut expected, sens["factor"][f].as_table().unwrap());
        }
        let screen: toml::Table = toml::from_str("screen = { min_memory_capacity = 0.5, min_state_r2 = 0.9 }").unwrap();
        merge(&mut expected, &screen);
        let run = |t: &toml::Table, set: &toml::Table| {
            let mut t = t.clone();
            merge(&mut t, set);
            esfq::config::RunConfig::from_toml(&toml::to_string(&t).unwrap()).unwrap()
        };
        assert_eq!(run(&expected, &hp.set), run(wb, &wp.set), "{profile}");
        let config = run(wb, &wp.set);
        assert_eq!(
            config.screen,
            Some(esfq::screen::ScreenConfig {
                min_memory_capacity: 0.5,
                min_state_r2: 0.9
            })
        );
        if profile != "default" {
            assert_eq!(hp.settings, wp.settings, "{profile}: hpo's budget");
        }
    }
    assert_eq!(working.search_profile("full").unwrap().1.delays, [1, 2, 3, 4, 5]);
    let keys = |e: &Experiment| {
        e.parameters()
            .iter()
            .map(|p| serde_json::to_string(p).unwrap())
            .collect::<Vec<_>>()
    };
    assert_eq!(keys(&hpo), keys(&working), "Table 5.1's space, unchanged");
}

/// The extended space is Table 5.1's with the size's choices widened to 500, the
/// washout searched over {1, 10}, and action feedback (with its own input scaling,
/// only when on) and the plant state to the readout added; the rest of the search is
/// hpo-working's.
#[test]
fn hpo_working_extended_widens_table_5_1s_space_and_keeps_the_rest() {
    let working = repo_experiment("hpo-working");
    let extended = repo_experiment("hpo-working-extended");
    for profile in PROFILES {
        let (wb, wp) = working.search_profile(profile).unwrap();
        let (eb, ep) = extended.search_profile(profile).unwrap();
        assert_eq!(wb, eb, "{profile}");
        assert_eq!((&wp.delays, &wp.settings), (&ep.delays, &ep.settings), "{profile}");
    }
    let by_key = |e: &Experiment| {
        e.parameters()
            .iter()
            .map(|p| (p.key.clone(), p.clone()))
            .collect::<std::collections::BTreeMap<_, _>>()
    };
    let (a, b) = (by_key(&working), by_key(&extended));
    for (k, p) in &a {
        if k != "memory.size" && k != "memory.washout" {
            assert_eq!(serde_json::to_string(p).unwrap(), serde_json::to_string(&b[k]).unwrap());
        }
    }
    let ints = |p: &ParameterDecl| {
        p.choices
            .as_ref()
            .unwrap()
            .iter()
            .map(|v| v.as_integer().unwrap())
            .collect::<Vec<_>>()
    };
    assert_eq!(ints(&b["memory.size"]), [10, 20, 30, 40, 50, 100, 200, 500]);
    assert!(b["memory.washout"].is_optimized());
    assert_eq!(ints(&b["memory.washout"]), [1, 10]);
    let added: Vec<&str> = b.keys().filter(|k| !a.contains_key(*k)).map(String::as_str).collect();
    assert_eq!(
        added,
        [
            "memory.action_feedback",
            "memory.feedback_scaling",
            "memory.state_to_readout"
        ]
    );
    assert_eq!(b["memory.feedback_scaling"].kind, ParameterKind::LogReal);
    assert_eq!(b["memory.feedback_scaling"].range, Some([0.1, 10.0]));
    let space = Space::new(extended.parameters(), "mlp").unwrap();
    assert_eq!(
        space.dims(),
        10,
        "Table 5.1's six optimised, washout, and three of ours"
    );
}
