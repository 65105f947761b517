//! `cargo xtask …` runs this launcher (the alias in `.cargo/config.toml`), not the
//! pipeline itself. The launcher has no dependencies, so cargo builds it in a second
//! and quietly; it then builds the pipeline binary (`xtask`, which pulls in polars and
//! plotters: minutes on two cores the first time) and, only when that build compiles
//! something, says so and shows each crate as it finishes. An up-to-date pipeline
//! starts as silently as before. The pipeline then runs with `ESFQ_REPO` set to this
//! checkout, found at run time, so a target directory shared between checkouts never
//! makes one checkout's `cargo xtask` work in another.

use std::ffi::OsString;
use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::{Command, ExitCode, Stdio};
use std::time::Instant;

/// Variables cargo sets for the process it runs; passed on, they would describe the
/// launcher to the nested build and to the build scripts that watch them.
const SET_BY_CARGO_RUN: &[&str] = &[
    "CARGO_MANIFEST_DIR",
    "CARGO_MANIFEST_PATH",
    "CARGO_CRATE_NAME",
    "CARGO_BIN_NAME",
    "CARGO_PRIMARY_PACKAGE",
    "CARGO_RUSTC_CURRENT_DIR",
];

fn main() -> ExitCode {
    match launch() {
        Ok(code) => code,
        Err(e) => {
            eprintln!("cargo xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

fn launch() -> Result<ExitCode, String> {
    let root = checkout()?;
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| OsString::from("cargo"));
    let mut build = Command::new(&cargo);
    build
        .args([
            "build",
            "--quiet",
            "--package",
            "xtask",
            "--message-format=json-render-diagnostics",
        ])
        .current_dir(&root)
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit());
    for (k, _) in std::env::vars_os() {
        let k = k.to_string_lossy().into_owned();
        if SET_BY_CARGO_RUN.contains(&k.as_str()) || k.starts_with("CARGO_PKG_") {
            build.env_remove(&k);
        }
    }
    let mut child = build
        .spawn()
        .map_err(|e| format!("cannot run {}: {e}", cargo.to_string_lossy()))?;
    let stdout = child.stdout.take().expect("piped");
    let start = Instant::now();
    let (mut compiled, mut executable) = (0usize, None::<PathBuf>);
    for line in BufReader::new(stdout).lines() {
        let line = line.map_err(|e| format!("reading cargo's messages: {e}"))?;
        if !line.contains("\"reason\":\"compiler-artifact\"") {
            continue;
        }
        if let Some(exe) = field(&line, "executable").filter(|p| is_pipeline(p)) {
            executable = Some(PathBuf::from(exe));
        }
        if line.contains("\"fresh\":false") {
            if compiled == 0 {
                eprintln!(
                    "cargo xtask: building the pipeline (from an empty target directory about 10 minutes on 2 cores; an up-to-date one starts at once)"
                );
            }
            compiled += 1;
            let name = field(&line, "name").unwrap_or_default();
            eprintln!(
                "  [{compiled:>3} compiled, {:>4.0} s] {name}",
                start.elapsed().as_secs_f64()
            );
        }
    }
    let status = child.wait().map_err(|e| format!("waiting for cargo: {e}"))?;
    if !status.success() {
        return Ok(ExitCode::from(status.code().unwrap_or(1).clamp(1, 255) as u8));
    }
    if compiled > 0 {
        eprintln!("cargo xtask: built in {:.0} s", start.elapsed().as_secs_f64());
    }
    std::io::stderr().flush().ok();
    let exe = executable.ok_or("cargo built the pipeline but named no `xtask` executable")?;
    let status = Command::new(&exe)
        .args(std::env::args_os().skip(1))
        .env("ESFQ_REPO", &root)
        .status()
        .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
    Ok(match status.code() {
        Some(c) => ExitCode::from(c.clamp(0, 255) as u8),
        None => ExitCode::FAILURE,
    })
}

/// The checkout this `cargo xtask` was started in: cargo sets `CARGO_MANIFEST_DIR` to
/// the launcher's folder (`<checkout>/xtask/launch`) for the process it runs.
fn checkout() -> Result<PathBuf, String> {
    let dir =
        std::env::var_os("CARGO_MANIFEST_DIR").ok_or("CARGO_MANIFEST_DIR is not set: run me as `cargo xtask …`")?;
    let dir = PathBuf::from(dir);
    dir.ancestors()
        .nth(2)
        .map(PathBuf::from)
        .filter(|r| r.join("xtask").join("Cargo.toml").is_file())
        .ok_or_else(|| format!("{} is not <checkout>/xtask/launch", dir.display()))
}

/// Whether `path` is the pipeline binary (`…/xtask`, `…\xtask.exe`).
fn is_pipeline(path: &str) -> bool {
    let file = path.rsplit(['/', '\\']).next().unwrap_or(path);
    file == "xtask" || file == "xtask.exe"
}

/// The string value of the first `"key":"…"` in a line of cargo's JSON messages (no
/// JSON parser: the launcher has no dependencies; escapes are undone for `\\` and `\"`).
fn field(line: &str, key: &str) -> Option<String> {
    let pat = format!("\"{key}\":\"");
    let start = line.find(&pat)? + pat.len();
    let mut out = String::new();
    let mut chars = line[start..].chars();
    while let Some(c) = chars.next() {
        match c {
            '"' => return Some(out),
            '\\' => out.push(chars.next()?),
            c => out.push(c),
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_and_the_pipeline_binary_are_read_from_cargos_messages() {
        let msg = r#"{"reason":"compiler-artifact","package_id":"path+file:///a/b#xtask@0.1.0","target":{"kind":["bin"],"name":"xtask"},"executable":"/t/debug/xtask","fresh":true}"#;
        assert_eq!(field(msg, "name").as_deref(), Some("xtask"));
        assert_eq!(field(msg, "executable").as_deref(), Some("/t/debug/xtask"));
        assert_eq!(
            field(r#"{"executable":"C:\\t\\xtask.exe"}"#, "executable").as_deref(),
            Some(r"C:\t\xtask.exe")
        );
        assert_eq!(field(msg, "missing"), None);
        assert!(is_pipeline("/t/debug/xtask") && is_pipeline(r"C:\t\xtask.exe"));
        assert!(!is_pipeline("/t/debug/xtask-launch") && !is_pipeline("/t/debug/esfq"));
    }
}
