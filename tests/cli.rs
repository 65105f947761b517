//! The `esfq` binary from outside: output shapes, and bad input that exits non-zero
//! with a message naming the field and the allowed values.

use std::path::PathBuf;
use std::process::{Command, Output};

fn esfq(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_esfq"))
        .args(args)
        .output()
        .expect("run esfq")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("esfq-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn simulate_prints_a_row_per_cycle_with_the_delayed_force() {
    let o = esfq(&[
        "simulate",
        "--plant",
        "cartpole",
        "--start",
        "0.1,0,0,0",
        "--actions",
        "10,-10,10",
        "--delay",
        "1",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "t,theta_rad,theta_dot_rad_s,x_m,x_dot_m_s,force_n,cost,region"
    );
    assert_eq!(lines.len(), 5);
    // delay 1: the null action first, then the first chosen force
    let force = |l: &str| l.split(',').nth(5).unwrap().parse::<f64>().unwrap();
    assert_eq!(force(lines[2]), 0.0);
    assert_eq!(force(lines[3]), 10.0);
    assert!(lines[1].ends_with(",working"));
}

#[test]
fn simulate_stops_when_the_episode_ends() {
    let forces = vec!["4"; 400].join(",");
    let o = esfq(&[
        "simulate",
        "--plant",
        "mountain-car",
        "--start",
        "0.69,1.0",
        "--actions",
        &forces,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.trim_end().ends_with(",goal"), "{text}");
    assert!(text.lines().count() < 10);
}

#[test]
fn unknown_plant_names_the_allowed_plants() {
    let o = esfq(&["simulate", "--plant", "acrobot", "--start", "0,0", "--actions", "1"]);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("acrobot") && e.contains("cartpole") && e.contains("mountain-car"),
        "{e}"
    );
}

#[test]
fn wrong_state_length_names_the_state_variables() {
    let o = esfq(&["simulate", "--plant", "cartpole", "--start", "0.1,0", "--actions", "10"]);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("--start") && e.contains("4 state variables") && e.contains("theta_rad"),
        "{e}"
    );
}

#[test]
fn non_numeric_action_is_located() {
    let o = esfq(&[
        "simulate",
        "--plant",
        "cartpole",
        "--start",
        "0,0,0,0",
        "--actions",
        "10,ten",
    ]);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("--actions") && e.contains("entry 2") && e.contains("ten"),
        "{e}"
    );
}

#[test]
fn reservoir_weights_saved_and_loaded_reproduce_the_states() {
    let dir = scratch("reservoir");
    let config = dir.join("r.toml");
    std::fs::write(&config, "seed = 4\n[memory]\nkind = \"reservoir\"\nsize = 5\n").unwrap();
    let inputs = dir.join("u.csv");
    std::fs::write(&inputs, "a,b\n0.1,0.2\n-0.3,0.4\n0.5,-0.6\n").unwrap();
    let weights = dir.join("w.json");
    let (c, i, w) = (
        config.to_str().unwrap(),
        inputs.to_str().unwrap(),
        weights.to_str().unwrap(),
    );
    let drawn = esfq(&["reservoir", "--config", c, "--inputs", i, "--save-weights", w]);
    assert!(drawn.status.success(), "{}", stderr(&drawn));
    let loaded = esfq(&["reservoir", "--inputs", i, "--load-weights", w]);
    assert!(loaded.status.success(), "{}", stderr(&loaded));
    assert_eq!(drawn.stdout, loaded.stdout);
    let text = String::from_utf8(drawn.stdout).unwrap();
    assert_eq!(text.lines().count(), 4);
    assert!(text.starts_with("t,x0,x1,x2,x3,x4\n"));
    let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&weights).unwrap()).unwrap();
    assert_eq!(json["w"].as_array().unwrap().len(), 5);
    assert_eq!(json["activation"], "logistic");
}

/// `esfq reservoir` on a config and an input CSV written to a scratch folder `name`.
fn reservoir_on(name: &str, config: &str, inputs: &str) -> Output {
    let dir = scratch(name);
    let (c, u) = (dir.join("r.toml"), dir.join("u.csv"));
    std::fs::write(&c, config).unwrap();
    std::fs::write(&u, inputs).unwrap();
    esfq(&[
        "reservoir",
        "--config",
        c.to_str().unwrap(),
        "--inputs",
        u.to_str().unwrap(),
    ])
}

#[test]
fn a_reservoir_is_drawn_as_a_learning_run_draws_it() {
    // Seed 16 leaves this very sparse W without a cycle on its first draw (nilpotent):
    // a learning run draws W again, and so must `esfq reservoir`.
    let o = reservoir_on(
        "redraw",
        "seed = 16\n[memory]\nkind = \"reservoir\"\nsize = 30\nspectral_radius = 0.31\nreservoir_sparsity = 0.9727\n",
        "0.1,0.2,0.3,0.4\n",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("W drawn 2 times (the first was nilpotent)"), "{e}");
}

#[test]
fn malformed_input_csv_is_located() {
    let o = reservoir_on("badcsv", "[memory]\nkind = \"reservoir\"\nsize = 5\n", "0.1,0.2\n0.3\n");
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(e.contains("u.csv") && e.contains("line 2"), "{e}");
}

#[test]
fn unknown_config_key_is_named_with_the_allowed_keys() {
    let dir = scratch("badkey");
    let config = dir.join("run.toml");
    std::fs::write(
        &config,
        "[plant]\nkind = \"cartpole\"\n[readout]\nkind = \"mlp\"\nepochz = 3\n",
    )
    .unwrap();
    let o = esfq(&[
        "train",
        "--config",
        config.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("run.toml") && e.contains("epochz") && e.contains("`epochs`"),
        "{e}"
    );
}

#[test]
fn train_writes_csv_and_json_records() {
    let dir = scratch("train");
    let config = dir.join("run.toml");
    std::fs::write(
        &config,
        "episodes = 3\ndelay = 1\n[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"reservoir\"\nwashout = 5\n\
         [readout]\nkind = \"mlp\"\nepochs = 20\n",
    )
    .unwrap();
    let o = esfq(&[
        "train",
        "--config",
        config.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
        "--seed",
        "7",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(dir.join("record.csv")).unwrap();
    assert_eq!(csv.lines().count(), 4);
    assert!(csv.starts_with("episode,train_length,"));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("record.json")).unwrap()).unwrap();
    assert_eq!(json["config"]["seed"], 7);
    assert_eq!(json["record"]["episodes"].as_array().unwrap().len(), 3);
    assert_eq!(json["record"]["learner"], "esfq");
}
