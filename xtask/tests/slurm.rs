//! Issue 8 end to end on a real Slurm: `.ci/slurm-test` installs (if needed) and starts a
//! single-node Slurm on this host, submits the quick profile of fig 5.7 as a job array
//! through `cargo xtask slurm --submit`, and checks the merged summary against a local
//! `reproduce`. It needs root; where it cannot run it says so and the test passes as
//! skipped. Its log goes straight to stderr (not captured), so CI shows the array tasks.

use std::io::Write;
use std::path::Path;
use std::process::Command;

#[test]
fn a_real_slurm_runs_the_quick_fig5_7_array_and_merges_it_bitwise() {
    if std::env::var("ESFQ_SLURM_TEST").as_deref() != Ok("1") {
        let _ = writeln!(
            std::io::stderr(),
            "SKIPPED: the real-Slurm test is opt-in: ESFQ_SLURM_TEST=1 cargo test --workspace --test slurm (as root; it installs slurm-wlm and munge)"
        );
        return;
    }
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../.ci/slurm-test");
    let out = Command::new(&script)
        .env("XTASK_BIN", env!("CARGO_BIN_EXE_xtask"))
        .output()
        .expect("running .ci/slurm-test");
    let log = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let mut err = std::io::stderr();
    let _ = writeln!(err, "---- .ci/slurm-test ----\n{log}---- end of .ci/slurm-test ----");
    match out.status.code() {
        Some(0) => assert!(log.contains("PASSED"), "{log}"),
        Some(77) => {
            let _ = writeln!(
                err,
                "SKIPPED: the Slurm integration test could not run here (see above)"
            );
        }
        other => panic!(".ci/slurm-test failed ({other:?}):\n{log}"),
    }
}
