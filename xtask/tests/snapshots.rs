//! The `quick` profile of every target that can be made, through the real binary,
//! compared with its numeric summary in `snapshots/` (insta; CI fails on any
//! difference). A snapshot changes only in a commit that says why the numbers moved.

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn quick_summary(target: &str) -> String {
    let tmp = std::env::temp_dir().join(format!("xtask-snap-{}-{target}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let out = Command::new(env!("CARGO_BIN_EXE_xtask"))
        .arg("--experiments")
        .arg(root().join("experiments"))
        .arg("--results")
        .arg(tmp.join("results"))
        .arg("--figures")
        .arg(tmp.join("figures"))
        .args(["reproduce", target, "--profile", "quick", "--jobs", "2"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "reproduce {target}:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // A figure is a PNG; a table (tab5.1) is Markdown.
    let ext = if target.starts_with("tab") { "md" } else { "png" };
    let drawn = tmp.join("figures").join(format!("{target}-quick.{ext}"));
    let size = std::fs::metadata(&drawn).map_or(0, |m| m.len());
    assert!(size > 200, "{} not drawn", drawn.display());
    std::fs::read_to_string(tmp.join("results").join(target).join("quick").join("summary.yaml")).unwrap()
}

macro_rules! snapshot_tests {
    ($($test:ident => $target:literal),* $(,)?) => {$(
        #[test]
        fn $test() {
            let text = quick_summary($target);
            insta::with_settings!({ snapshot_path => root().join("snapshots"), prepend_module_to_snapshot => false }, {
                insta::assert_snapshot!($target, text);
            });
        }
    )*};
}

snapshot_tests! {
    fig5_1 => "fig5.1",
    fig5_2 => "fig5.2",
    fig5_3 => "fig5.3",
    fig5_4 => "fig5.4",
    fig5_5 => "fig5.5",
    fig5_6 => "fig5.6",
    tab5_1 => "tab5.1",
    fig5_7 => "fig5.7",
    fig5_8 => "fig5.8",
    fig5_9 => "fig5.9",
    fig5_10 => "fig5.10",
    fig5_11 => "fig5.11",
    ridge_pendulum => "ridge-pendulum",
    large_reservoir => "large-reservoir",
    input_scaling => "input-scaling",
    precision => "precision",
    narrow_starts => "narrow-starts",
    nfq_sanity => "nfq-sanity",
    exploration => "exploration",
    nfq_reference => "nfq-reference",
    sensitivity => "sensitivity",
    literal_audit => "literal-audit",
    literal_audit_confirm => "literal-audit-confirm",
    ablation => "ablation",
    second_reading => "second-reading",
    working_reading => "working-reading",
    headline => "headline",
    memory_capacity => "memory-capacity",
    probes => "probes",
    hpo => "hpo",
    hpo_working => "hpo-working",
    hpo_working_extended => "hpo-working-extended",
    probe_choice => "probe-choice",
    probe_chosen => "probe-chosen",
}
