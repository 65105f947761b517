//! The pipeline end to end on the `quick` profile of fig 5.7, through the real
//! `xtask` binary and the repository's experiment files, each run in its own
//! results folder.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn experiments() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../experiments")
}

/// A copy of the repository's experiments (with `searched/`) in `dir/experiments`.
fn copy_experiments(dir: &Path) -> PathBuf {
    let exp = dir.join("experiments");
    for sub in ["", "searched"] {
        std::fs::create_dir_all(exp.join(sub)).unwrap();
        for e in std::fs::read_dir(experiments().join(sub)).unwrap().flatten() {
            if e.path().is_file() {
                std::fs::copy(e.path(), exp.join(sub).join(e.file_name())).unwrap();
            }
        }
    }
    exp
}

/// The xtask binary on an experiments folder, with its results and figures elsewhere.
fn xtask_at(experiments: &Path, results: &Path, figures: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_xtask"));
    c.arg("--experiments")
        .arg(experiments)
        .arg("--results")
        .arg(results)
        .arg("--figures")
        .arg(figures);
    c
}

fn fresh(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("xtask-pipeline-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The binary on the repository's experiments, with results and figures in `results`
/// (a test must never write into the repository).
fn xtask(results: &Path, args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_xtask"));
    c.arg("--experiments")
        .arg(experiments())
        .arg("--results")
        .arg(results)
        .arg("--figures")
        .arg(results.join("figures"))
        .args(args);
    c
}

fn run(results: &Path, args: &[&str]) -> Output {
    let out = xtask(results, args).output().unwrap();
    assert!(
        out.status.success(),
        "xtask {args:?} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Every aggregated table of fig5.7/quick, by file name.
fn tables(results: &Path) -> BTreeMap<String, Vec<u8>> {
    let dir = results.join("fig5.7").join("quick");
    std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read(&p).unwrap(),
            )
        })
        .collect()
}

/// Every cell file (compressed `<key>.json.gz` or plain `<key>.json`).
fn cell_files(results: &Path) -> Vec<PathBuf> {
    match std::fs::read_dir(results.join("cells")) {
        Ok(d) => d
            .map(|e| e.unwrap().path())
            .filter(|p| {
                let name = p.file_name().unwrap().to_string_lossy();
                !name.starts_with('.') && (name.ends_with(".json.gz") || name.ends_with(".json"))
            })
            .collect(),
        Err(_) => Vec::new(),
    }
}

fn is_gz(path: &Path) -> bool {
    path.to_string_lossy().ends_with(".gz")
}

/// A cell file's JSON text, whatever its layout.
fn read_cell(path: &Path) -> String {
    use std::io::Read;
    let bytes = std::fs::read(path).unwrap();
    if !is_gz(path) {
        return String::from_utf8(bytes).unwrap();
    }
    let mut text = String::new();
    flate2::read::GzDecoder::new(&bytes[..])
        .read_to_string(&mut text)
        .unwrap();
    text
}

/// Overwrite a cell file with `text` (or any bytes), in the file's own layout.
fn write_cell(path: &Path, text: &[u8]) {
    use std::io::Write;
    if !is_gz(path) {
        return std::fs::write(path, text).unwrap();
    }
    let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    enc.write_all(text).unwrap();
    std::fs::write(path, enc.finish().unwrap()).unwrap();
}

const QUICK_CELLS: usize = 14; // 7 learners × 2 delays × 1 seed

#[test]
fn quick_fig5_7_gives_identical_tables_for_jobs_1_and_2() {
    let (a, b) = (fresh("jobs1"), fresh("jobs2"));
    run(&a, &["reproduce", "fig5.7", "--profile", "quick", "--jobs", "1"]);
    run(&b, &["reproduce", "fig5.7", "--profile", "quick", "--jobs", "2"]);
    let (ta, tb) = (tables(&a), tables(&b));
    for name in [
        "episodes.csv",
        "per_seed.csv",
        "max_goal_reach.csv",
        "max_goal_reach.parquet",
    ] {
        assert!(ta.contains_key(name), "missing {name}");
    }
    assert_eq!(ta, tb);
    assert_eq!(cell_files(&a).len(), QUICK_CELLS);
    let max = String::from_utf8(ta["max_goal_reach.csv"].clone()).unwrap();
    assert_eq!(max.lines().count(), 1 + QUICK_CELLS, "{max}");
    assert!(
        max.starts_with("experiment,learner,delay,seeds,max_over_seeds,"),
        "{max}"
    );
    // A second run finds everything cached.
    let again = run(&a, &["reproduce", "fig5.7", "--profile", "quick"]);
    assert!(String::from_utf8_lossy(&again.stderr).contains(&format!("all {QUICK_CELLS} cells cached")));
}

#[test]
fn killed_run_resumes_to_the_identical_result_and_damaged_cells_are_recomputed() {
    let reference = fresh("reference");
    run(
        &reference,
        &["reproduce", "fig5.7", "--profile", "quick", "--jobs", "1"],
    );

    let dir = fresh("killed");
    let mut child = xtask(&dir, &["reproduce", "fig5.7", "--profile", "quick", "--jobs", "1"])
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while cell_files(&dir).is_empty() && start.elapsed() < Duration::from_secs(120) {
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let survived = cell_files(&dir).len();
    assert!((1..QUICK_CELLS).contains(&survived), "killed after {survived} cells");
    let resumed = run(&dir, &["reproduce", "fig5.7", "--profile", "quick", "--jobs", "2"]);
    let msg = String::from_utf8_lossy(&resumed.stderr).into_owned();
    assert!(
        msg.contains(&format!("{} of {QUICK_CELLS} cells to compute", QUICK_CELLS - survived)),
        "{msg}"
    );
    assert_eq!(tables(&dir), tables(&reference));

    // Truncate one cell file and garble another that still parses: both detected.
    let files = cell_files(&dir);
    assert!(files.iter().all(|f| is_gz(f)), "new cells are written compressed");
    let bytes = std::fs::read(&files[0]).unwrap();
    std::fs::write(&files[0], &bytes[..bytes.len() / 2]).unwrap();
    let text = read_cell(&files[1]);
    let garbled = text.replacen("\"goal_reach_pct\":", "\"goal_reach_pct\":1", 1);
    assert_ne!(garbled, text);
    write_cell(&files[1], garbled.as_bytes());
    let healed = run(&dir, &["reproduce", "fig5.7", "--profile", "quick"]);
    let msg = String::from_utf8_lossy(&healed.stderr).into_owned();
    assert!(msg.contains("unreadable") && msg.contains("checksum mismatch"), "{msg}");
    assert!(msg.contains(&format!("2 of {QUICK_CELLS} cells to compute")), "{msg}");
    assert_eq!(tables(&dir), tables(&reference));
}

#[test]
fn plan_and_run_cell_in_separate_processes_and_shuffled_order_match_reproduce() {
    let reference = fresh("plan-reference");
    run(&reference, &["reproduce", "fig5.7", "--profile", "quick"]);

    let dir = fresh("plan");
    let out = run(&dir, &["plan", "fig5.7", "--profile", "quick"]);
    let plan_path = String::from_utf8(out.stdout).unwrap().trim().to_string();
    let plan: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&plan_path).unwrap()).unwrap();
    let n = plan["cells"].as_array().unwrap().len();
    assert_eq!(n, QUICK_CELLS);
    // A fixed shuffle: odd indices backwards, then even ones.
    let order: Vec<usize> = (0..n)
        .rev()
        .filter(|i| i % 2 == 1)
        .chain((0..n).filter(|i| i % 2 == 0))
        .collect();
    for i in order {
        run(&dir, &["run-cell", "--plan", &plan_path, "--index", &i.to_string()]);
    }
    let bad = xtask(&dir, &["run-cell", "--plan", &plan_path, "--index", "99"])
        .output()
        .unwrap();
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("out of range"));
    let merged = run(&dir, &["reproduce", "fig5.7", "--profile", "quick"]);
    assert!(String::from_utf8_lossy(&merged.stderr).contains(&format!("all {QUICK_CELLS} cells cached")));
    assert_eq!(tables(&dir), tables(&reference));
}

#[test]
fn list_counts_cells_per_profile() {
    let out = run(&fresh("list"), &["list"]);
    let text = String::from_utf8(out.stdout).unwrap();
    let fig57 = text.lines().find(|l| l.starts_with("fig5.7 ")).expect("fig5.7 listed");
    let counts: Vec<&str> = fig57.split_whitespace().skip(1).take(3).collect();
    assert_eq!(counts, ["14", "72", "2790"], "{fig57}");
    let hpo = text.lines().find(|l| l.starts_with("hpo ")).expect("hpo listed");
    assert!(hpo.contains(" 8* ") && hpo.contains(" 288* "), "{hpo}");
    // The memory-capacity target counts the reservoirs it measures, per profile.
    let mc = text
        .lines()
        .find(|l| l.starts_with("memory-capacity "))
        .expect("memory-capacity listed");
    let counts: Vec<&str> = mc.split_whitespace().skip(1).take(3).collect();
    assert!(counts.iter().all(|c| c.ends_with('m') && c.len() > 1), "{mc}");
}

#[test]
fn list_says_which_cells_are_not_yet_cached() {
    let dir = fresh("list-cached");
    let line = |text: &str| {
        text.lines()
            .find(|l| l.trim_start().starts_with("fig5.7, fig5.8, fig5.9, fig5.10") && l.contains(" default "))
            .map(str::to_string)
    };
    let text = String::from_utf8(run(&dir, &["list"]).stdout).unwrap();
    let row = line(&text).unwrap_or_else(|| panic!("fig 5.7-5.10 default not reported:\n{text}"));
    assert!(row.ends_with("72 of 72 cells"), "{row}");
    // The quick profile's cells are never committed, so they are not reported.
    assert!(
        !text.lines().any(|l| l.contains(" quick ") && l.ends_with(" cells")),
        "{text}"
    );
    // A cell file present counts as cached (its contents are checked when read).
    let out = run(&dir, &["plan", "fig5.7", "--profile", "default"]);
    let plan_path = String::from_utf8(out.stdout).unwrap().trim().to_string();
    let plan: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&plan_path).unwrap()).unwrap();
    let key = plan["cells"][0]["key"].as_str().unwrap();
    std::fs::create_dir_all(dir.join("cells")).unwrap();
    std::fs::write(dir.join("cells").join(format!("{key}.json.gz")), b"").unwrap();
    let text = String::from_utf8(run(&dir, &["list"]).stdout).unwrap();
    let row = line(&text).unwrap_or_else(|| panic!("fig 5.7-5.10 default not reported:\n{text}"));
    assert!(row.ends_with("71 of 72 cells"), "{row}");
}

#[test]
fn bad_experiment_file_fails_with_file_line_and_field() {
    let exp = fresh("bad-experiments");
    std::fs::write(
        exp.join("broken.toml"),
        "description = \"x\"\n[base]\n[base.plant]\nkind = \"cartpole\"\n[[learner]]\nname = \"a\"\nmemory = { kind = \"reservoir\", spectral_radius = -1.0 }\n\
         [profile.quick]\ndelays = [1]\nseeds = 1\n[profile.default]\ndelays = [1]\nseeds = 1\n[profile.full]\ndelays = [1]\nseeds = 1\n",
    )
    .unwrap();
    let results = fresh("bad-results");
    // The broken file's own target reports it (other targets are not blocked by it:
    // `a_broken_experiment_file_blocks_only_its_own_target`).
    let out = xtask_at(&exp, &results, &results.join("figures"))
        .args(["reproduce", "broken", "--profile", "quick"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(
        // The line of the key itself (7), not of its `[[learner]]` header.
        e.contains("broken.toml:7:") && e.contains("memory.spectral_radius") && e.contains("≥ 0"),
        "{e}"
    );
}

#[test]
fn gc_removes_only_cells_no_experiment_names() {
    let dir = fresh("gc");
    run(&dir, &["reproduce", "fig5.7", "--profile", "quick"]);
    let stale = [
        dir.join("cells").join("0123456789abcdef0123456789abcdef.json"),
        dir.join("cells").join("fedcba9876543210fedcba9876543210.json.gz"),
    ];
    for s in &stale {
        std::fs::write(s, "{}").unwrap();
    }
    // Just written: as if a sweep beside gc had made them, they are kept.
    let dry = run(&dir, &["gc", "--dry-run"]);
    assert!(String::from_utf8_lossy(&dry.stdout).trim().is_empty());
    let a_minute_ago = std::time::SystemTime::now() - Duration::from_secs(60);
    for s in &stale {
        let f = std::fs::File::options().write(true).open(s).unwrap();
        f.set_modified(a_minute_ago).unwrap();
    }
    let dry = run(&dir, &["gc", "--dry-run"]);
    let listed = String::from_utf8_lossy(&dry.stdout);
    assert!(
        listed.contains("0123456789abcdef") && listed.contains("fedcba9876543210"),
        "{listed}"
    );
    assert!(stale.iter().all(|s| s.exists()));
    run(&dir, &["gc"]);
    assert!(stale.iter().all(|s| !s.exists()));
    assert_eq!(cell_files(&dir).len(), QUICK_CELLS);
}

/// Cells cached before the compressed layout (plain `<key>.json`) are served as they
/// are, with bitwise the same tables; one computed again is written compressed and its
/// plain file goes.
#[test]
fn plain_cells_of_the_older_layout_are_still_served() {
    let reference = fresh("plain-reference");
    run(&reference, &["reproduce", "fig5.7", "--profile", "quick"]);
    let dir = fresh("plain");
    run(&dir, &["reproduce", "fig5.7", "--profile", "quick"]);
    let files = cell_files(&dir);
    for f in &files {
        let plain = PathBuf::from(f.to_string_lossy().strip_suffix(".gz").unwrap());
        std::fs::write(&plain, read_cell(f)).unwrap();
        std::fs::remove_file(f).unwrap();
    }
    assert!(cell_files(&dir).iter().all(|f| !is_gz(f)));
    let out = run(&dir, &["reproduce", "fig5.7", "--profile", "quick"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains(&format!("all {QUICK_CELLS} cells cached")));
    assert_eq!(tables(&dir), tables(&reference));
    // Damage one plain cell: it is recomputed into the compressed layout.
    let victim = cell_files(&dir).remove(0);
    std::fs::write(&victim, "{").unwrap();
    let out = run(&dir, &["reproduce", "fig5.7", "--profile", "quick"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains(&format!("1 of {QUICK_CELLS} cells to compute")));
    assert!(!victim.exists());
    assert!(PathBuf::from(format!("{}.gz", victim.display())).exists());
    assert_eq!(cell_files(&dir).len(), QUICK_CELLS);
    assert_eq!(tables(&dir), tables(&reference));
}

#[test]
fn a_cells_manifest_names_the_commit_its_binary_was_built_from() {
    let head = Command::new("git")
        .args(["rev-parse", "HEAD"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8(o.stdout).unwrap().trim().to_string());
    let Some(head) = head else {
        eprintln!("not a git checkout: no build commit to compare");
        return;
    };
    let dir = fresh("build-commit");
    run(&dir, &["reproduce", "fig5.1", "--profile", "quick"]);
    let file = cell_files(&dir).into_iter().next().expect("a cell");
    let cell: serde_json::Value = serde_json::from_str(&read_cell(&file)).unwrap();
    // The test binary was built from this checkout's HEAD (cargo rebuilt it if HEAD moved).
    assert_eq!(cell["manifest"]["build_commit"], head.as_str(), "{}", cell["manifest"]);
    assert!(cell["manifest"]["build_dirty"].is_boolean(), "{}", cell["manifest"]);
}

#[test]
fn cell_whose_stored_config_differs_from_todays_resolution_is_recomputed() {
    let dir = fresh("stale-config");
    run(&dir, &["reproduce", "fig5.7", "--profile", "quick"]);
    let file = cell_files(&dir).into_iter().next().unwrap();
    let text = read_cell(&file);
    // A cell file whose stored config is not the one its key stands for (edited by
    // hand, or a key collision) must never be served.
    let stale = text.replacen("\"gamma\":0.98", "\"gamma\":0.97", 1);
    assert_ne!(stale, text);
    write_cell(&file, stale.as_bytes());
    let out = run(&dir, &["reproduce", "fig5.7", "--profile", "quick"]);
    let msg = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        msg.contains("stored run config differs") && msg.contains(&format!("1 of {QUICK_CELLS} cells to compute")),
        "{msg}"
    );
}

/// The search tables of `hpo/quick`, by file name.
fn search_tables(results: &Path) -> BTreeMap<String, Vec<u8>> {
    let dir = results.join("hpo").join("quick");
    [
        "evaluations.csv",
        "best_per_delay.csv",
        "strategy_comparison.csv",
        "best_per_delay.toml",
    ]
    .iter()
    .map(|n| (n.to_string(), std::fs::read(dir.join(n)).unwrap()))
    .collect()
}

#[test]
fn the_search_makes_the_same_proposals_for_jobs_1_and_2_and_resumes_to_them() {
    let (a, b) = (fresh("hpo-jobs1"), fresh("hpo-jobs2"));
    run(&a, &["reproduce", "hpo", "--profile", "quick", "--jobs", "1"]);
    run(&b, &["reproduce", "hpo", "--profile", "quick", "--jobs", "2"]);
    let (ta, tb) = (search_tables(&a), search_tables(&b));
    assert_eq!(ta, tb, "jobs 1 and jobs 2 searched differently");
    let evaluations = String::from_utf8(ta["evaluations.csv"].clone()).unwrap();
    assert!(evaluations.lines().any(|l| l.starts_with("smac,1,")));
    assert!(evaluations.lines().any(|l| l.starts_with("random,1,")));
    // Interrupted: lose the later cells; the rerun replays the rest from the cache
    // and recomputes only what is missing, with the same proposals.
    let mut files = cell_files(&a);
    files.sort_by_key(|p| std::fs::metadata(p).unwrap().modified().unwrap());
    let total = files.len();
    // Interrupted inside the last round (one of its cells lost): gc must keep the
    // round's other finished cells, though the replay cannot tell them to the search.
    // Each of the four newest cells in turn, so that some lost cell is asked before
    // others of its round (the order in which a round's cells finish is not the
    // order in which the search asked for them).
    for lost in files.iter().rev().take(4) {
        let kept = std::fs::read(lost).unwrap();
        std::fs::remove_file(lost).unwrap();
        let dry = run(&a, &["gc", "--dry-run"]);
        let listed = String::from_utf8_lossy(&dry.stdout);
        assert!(
            listed.trim().is_empty(),
            "gc would remove finished cells of an unfinished round:\n{listed}"
        );
        std::fs::write(lost, kept).unwrap();
    }
    for f in &files[total / 2..] {
        std::fs::remove_file(f).unwrap();
    }
    let out = run(&a, &["reproduce", "hpo", "--profile", "quick", "--jobs", "2"]);
    let log = String::from_utf8_lossy(&out.stderr);
    assert!(log.contains("cells cached") || log.contains("of"), "{log}");
    assert_eq!(search_tables(&a), tb, "the resumed search differs");
    assert_eq!(cell_files(&a).len(), total);
    // gc keeps a search's cells (it finds them by replaying the search).
    run(&a, &["gc"]);
    assert_eq!(cell_files(&a).len(), total, "gc removed search cells");
}

#[test]
fn verify_recomputes_cached_cells_bitwise() {
    let dir = fresh("verify");
    run(&dir, &["reproduce", "fig5.7", "--profile", "quick"]);
    let files = cell_files(&dir);
    let mut args = vec!["verify".to_string()];
    args.extend(files.iter().take(3).map(|p| p.display().to_string()));
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = run(&dir, &refs);
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(text.matches("identical").count(), 3, "{text}");
    assert_eq!(text.matches("same key").count(), 3, "{text}");
    // A tampered result is caught.
    let f = &files[0];
    let body = read_cell(f);
    let tampered = body.replacen("\"goal_reach_pct\":", "\"goal_reach_pct\":1", 1);
    write_cell(f, tampered.as_bytes());
    let out = xtask(&dir, &["verify", &f.display().to_string()]).output().unwrap();
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stdout).contains("DIFFERENT"));
}

/// The binary finds its checkout at run time: run from (or by cargo for) another
/// checkout, it reads that checkout's experiments, not the ones of the checkout it was
/// built in (a target directory shared by two checkouts hands either the other's
/// binary).
#[test]
fn the_binary_works_in_the_checkout_it_is_run_from() {
    let other = fresh("second-checkout");
    std::fs::create_dir_all(other.join("xtask")).unwrap();
    std::fs::write(other.join("Cargo.toml"), "[workspace]\n").unwrap();
    std::fs::write(other.join("xtask").join("Cargo.toml"), "").unwrap();
    let exp = copy_experiments(&other);
    std::fs::copy(exp.join("nfq-sanity.toml"), exp.join("second-checkout-study.toml")).unwrap();
    let list = |c: &mut Command| {
        let out = c.arg("list").output().unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8(out.stdout).unwrap()
    };
    // From a directory inside the other checkout, without cargo's variable.
    let inside = other.join("experiments");
    let mut c = Command::new(env!("CARGO_BIN_EXE_xtask"));
    c.current_dir(&inside)
        .env_remove("CARGO_MANIFEST_DIR")
        .env_remove("ESFQ_REPO");
    assert!(list(&mut c).contains("second-checkout-study"));
    // As `cargo xtask` would run it there: cargo's variable names the other checkout.
    let mut c = Command::new(env!("CARGO_BIN_EXE_xtask"));
    c.current_dir(std::env::temp_dir())
        .env("CARGO_MANIFEST_DIR", other.join("xtask"))
        .env_remove("ESFQ_REPO");
    assert!(list(&mut c).contains("second-checkout-study"));
    // And this checkout's binary, run for this checkout, does not see it.
    let mut c = Command::new(env!("CARGO_BIN_EXE_xtask"));
    c.env_remove("ESFQ_REPO");
    assert!(!list(&mut c).contains("second-checkout-study"));
    // Outside any checkout, with neither variable: an error naming both ways to point
    // it at one, not a run in the current directory that records no commit.
    let out = Command::new(env!("CARGO_BIN_EXE_xtask"))
        .current_dir(std::env::temp_dir())
        .env_remove("CARGO_MANIFEST_DIR")
        .env_remove("ESFQ_REPO")
        .arg("list")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{err}");
    assert!(err.contains("ESFQ_REPO") && err.contains("inside a checkout"), "{err}");
    std::fs::remove_dir_all(&other).ok();
}

/// A newly declared experiment is a target of its own name: listed with its cell
/// counts, and reproduced end to end into the generic tables, summary and figures.
#[test]
fn a_new_experiment_reproduces_under_its_own_name() {
    let dir = fresh("new-experiment");
    let exp = copy_experiments(&dir);
    std::fs::write(
        exp.join("my-study.toml"),
        r#"description = "A study a researcher adds"
[base]
episodes = 3
cycles = 40
[base.plant]
kind = "cartpole"
[[learner]]
name = "nfq-delay-line"
memory = { kind = "delay_line" }
readout = { kind = "mlp", epochs = 10 }
[[learner]]
name = "esfq-washout-1"
memory = { kind = "reservoir", washout = 1 }
readout = { kind = "mlp", epochs = 10 }
[profile.quick]
delays = [0, 2]
seeds = 2
set = { test = { size = 10 } }
[profile.default]
delays = [0, 2]
seeds = 3
[profile.full]
delays = [0, 1, 2]
seeds = 10
"#,
    )
    .unwrap();
    let results = dir.join("results");
    let with = |args: &[&str]| {
        let out = xtask_at(&exp, &results, &dir.join("figures"))
            .args(args)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    let list = with(&["list"]);
    let row = list
        .lines()
        .find(|l| l.starts_with("my-study "))
        .expect("listed as a target");
    let counts: Vec<&str> = row.split_whitespace().skip(1).take(3).collect();
    assert_eq!(counts, ["8", "12", "60"], "{row}");
    with(&["reproduce", "my-study", "--profile", "quick"]);
    let tables = results.join("my-study").join("quick");
    for t in [
        "episodes",
        "per_seed",
        "max_goal_reach",
        "learning_curves",
        "bootstrap_means",
    ] {
        assert!(tables.join(format!("{t}.parquet")).is_file(), "{t}");
    }
    let summary = std::fs::read_to_string(tables.join("summary.yaml")).unwrap();
    assert!(
        summary.contains("target: my-study") && summary.contains("esfq-washout-1"),
        "{summary}"
    );
    for f in ["my-study-quick.png", "my-study-quick.svg", "my-study-curves-quick.png"] {
        assert!(dir.join("figures").join(f).is_file(), "{f}");
    }
    // An unknown name still names what exists.
    let out = Command::new(env!("CARGO_BIN_EXE_xtask"))
        .arg("--experiments")
        .arg(&exp)
        .args(["reproduce", "no-such-study", "--profile", "quick"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("my-study") && err.contains("fig5.7"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_grid_learner_is_reported_at_its_best_point_and_every_point_is_listed() {
    let dir = fresh("grid-experiment");
    let exp = copy_experiments(&dir);
    std::fs::write(
        exp.join("my-grid.toml"),
        r#"description = "A ridge learner over two penalties"
[base]
episodes = 3
cycles = 40
[base.test]
size = 10
held_out = { size = 20 }
[base.plant]
kind = "cartpole"
[[learner]]
name = "ridge"
memory = { kind = "reservoir", washout = 1 }
readout = { kind = "ridge" }
grid = { "readout.regularization" = [0.01, 100.0] }
[profile.quick]
delays = [0, 2]
seeds = 2
[profile.default]
delays = [0]
seeds = 1
[profile.full]
delays = [0]
seeds = 1
"#,
    )
    .unwrap();
    let results = dir.join("results");
    let out = xtask_at(&exp, &results, &dir.join("figures"))
        .args(["reproduce", "my-grid", "--profile", "quick"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let tables = results.join("my-grid").join("quick");
    let csv = |name: &str| -> Vec<BTreeMap<String, String>> {
        let text = std::fs::read_to_string(tables.join(format!("{name}.csv"))).unwrap();
        let mut lines = text.lines();
        let head: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
        lines
            .map(|l| head.iter().cloned().zip(l.split(',').map(String::from)).collect())
            .collect()
    };
    let choice = csv("grid_choice");
    let members: Vec<&str> = choice.iter().map(|r| r["member"].as_str()).collect();
    assert_eq!(members, ["ridge@regularization=0.01", "ridge@regularization=100.0"]);
    let chosen: Vec<&BTreeMap<String, String>> = choice.iter().filter(|r| r["chosen"] == "true").collect();
    assert_eq!(chosen.len(), 1, "{choice:?}");
    let crit = |r: &BTreeMap<String, String>| r["mean_max_goal_reach_pct"].parse::<f64>().unwrap();
    assert!(choice.iter().all(|r| crit(r) <= crit(chosen[0])), "{choice:?}");
    // The other tables hold the grid learner under its own name, at the chosen point.
    let per_seed = csv("per_seed");
    assert_eq!(per_seed.len(), 4, "2 delays x 2 seeds of the chosen point only");
    assert!(per_seed.iter().all(|r| r["learner"] == "ridge"));
    assert!(per_seed.iter().all(|r| !r["held_out_best_pct"].is_empty()));
    let mean = per_seed
        .iter()
        .map(|r| r["max_goal_reach_pct"].parse::<f64>().unwrap())
        .sum::<f64>()
        / 4.0;
    assert!((mean - crit(chosen[0])).abs() < 1e-9, "{mean} vs {chosen:?}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_plan_can_hold_only_some_learners_and_delays() {
    let dir = fresh("plan-only");
    let out = dir.join("p.json");
    let o = out.to_str().unwrap();
    let cells = |extra: &[&str]| -> Vec<(String, u64)> {
        let mut args = vec!["plan", "sensitivity", "--profile", "quick", "--out", o];
        args.extend_from_slice(extra);
        run(&dir, &args);
        let plan: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
        plan["cells"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| {
                let id = &c["identity"];
                (
                    id["learner"].as_str().unwrap().to_string(),
                    id["delay"].as_u64().unwrap(),
                )
            })
            .collect()
    };
    let all = cells(&[]);
    let some = cells(&["--learners", "nfq-augmented*,esfq-washout-1", "--delays", "2"]);
    assert!(!some.is_empty() && some.len() < all.len());
    assert!(
        some.iter()
            .all(|(l, d)| *d == 2 && (l.starts_with("nfq-augmented") || l == "esfq-washout-1")),
        "{some:?}"
    );
    // Every matching cell of the whole plan is in the filtered one.
    let expected = all
        .iter()
        .filter(|(l, d)| *d == 2 && (l.starts_with("nfq-augmented") || l == "esfq-washout-1"))
        .count();
    assert_eq!(some.len(), expected);
}

/// One broken declaration fails only its own target: `list` shows it as broken with
/// its error, other targets reproduce, and its own target names the file's error.
#[test]
fn a_broken_experiment_file_blocks_only_its_own_target() {
    let dir = fresh("broken-file");
    let exp = copy_experiments(&dir);
    std::fs::write(
        exp.join("my-study.toml"),
        "description = \"broken\"\n[base]\nepisodez = 3\n[base.plant]\nkind = \"cartpole\"\n[[learner]]\nname = \"a\"\n\
         [profile.quick]\ndelays = [1]\nseeds = 1\n[profile.default]\ndelays = [1]\nseeds = 1\n[profile.full]\ndelays = [1]\nseeds = 1\n",
    )
    .unwrap();
    let (results, figures) = (dir.join("results"), dir.join("figures"));
    let run = |args: &[&str]| xtask_at(&exp, &results, &figures).args(args).output().unwrap();
    let list = run(&["list"]);
    let out = String::from_utf8_lossy(&list.stdout);
    assert!(list.status.success(), "{}", String::from_utf8_lossy(&list.stderr));
    assert!(
        out.contains("my-study") && out.contains("broken") && out.contains("episodez"),
        "{out}"
    );
    let other = run(&["reproduce", "fig5.3", "--profile", "quick"]);
    assert!(other.status.success(), "{}", String::from_utf8_lossy(&other.stderr));
    let own = xtask_at(&exp, &results, &figures)
        .args(["reproduce", "my-study", "--profile", "quick"])
        .env("RUST_BACKTRACE", "1")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&own.stderr);
    assert!(
        !own.status.success() && err.contains("my-study.toml") && err.contains("episodez"),
        "{err}"
    );
    // A configuration error is a message, not a crash: no backtrace.
    assert!(
        !err.contains("Stack backtrace") && !err.contains("backtrace::"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}
