//! Records which commit the pipeline binary was built from, for the cells' manifests:
//! a sweep may run a copy of a binary built before later commits, and the checkout's
//! HEAD at run time would then name code that did not compute the cell.

use std::path::Path;
use std::process::Command;

fn git(root: &Path, args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).current_dir(root).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn main() {
    let manifest = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let root = Path::new(&manifest).join("..");
    // The code a build compiles: the library and the pipeline.
    for dir in ["src", "Cargo.toml", "Cargo.lock", "xtask/src", "xtask/Cargo.toml"] {
        println!("cargo:rerun-if-changed={}", root.join(dir).display());
    }
    let Some(commit) = git(&root, &["rev-parse", "HEAD"]) else {
        return; // not a git checkout: the manifests then name no build commit
    };
    if let Some(git_dir) = git(&root, &["rev-parse", "--absolute-git-dir"]) {
        let git_dir = Path::new(&git_dir);
        println!("cargo:rerun-if-changed={}", git_dir.join("HEAD").display());
        if let Some(head_ref) = git(&root, &["symbolic-ref", "-q", "HEAD"]) {
            println!("cargo:rerun-if-changed={}", git_dir.join(head_ref).display());
        }
        println!("cargo:rerun-if-changed={}", git_dir.join("packed-refs").display());
    }
    // Uncommitted changes to the compiled code only (cells and papers change all the time).
    let dirty = git(
        &root,
        &[
            "status",
            "--porcelain",
            "--untracked-files=no",
            "--",
            "src",
            "Cargo.toml",
            "Cargo.lock",
            "xtask/src",
            "xtask/Cargo.toml",
        ],
    )
    .is_some_and(|s| !s.is_empty());
    println!("cargo:rustc-env=ESFQ_BUILD_COMMIT={commit}");
    println!("cargo:rustc-env=ESFQ_BUILD_DIRTY={dirty}");
}
