//! Which checkout a run works in: its experiments, results and figures, and the git
//! commit every cell it writes records. Found at run time and never guessed: with no
//! checkout to point at, `cargo xtask` stops and says how to name one.

use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow, bail};

/// The workspace root ([`find_repo`]); `main` has stopped with an error before any
/// caller asks where there is none.
pub fn repo() -> PathBuf {
    static ROOT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    ROOT.get_or_init(|| {
        let cwd = std::env::current_dir().unwrap_or_else(|_| PathBuf::from("."));
        find_repo(
            std::env::var_os("ESFQ_REPO"),
            std::env::var_os("CARGO_MANIFEST_DIR"),
            &cwd,
        )
        .unwrap_or_else(|e| {
            eprintln!("error: {e}");
            std::process::exit(2)
        })
    })
    .clone()
}

/// The checkout this run works in, found at run time, never from the path the binary
/// was compiled in (one target directory shared by two checkouts, as with a global
/// `CARGO_TARGET_DIR` or git worktrees, hands either checkout the other's binary):
/// `ESFQ_REPO` if set (the Slurm scripts set it; it must be a checkout); else the
/// workspace above `CARGO_MANIFEST_DIR`, which cargo sets for the process `cargo xtask`
/// runs, to the checkout the command was typed in; else the nearest ancestor of the
/// current directory that holds `xtask/Cargo.toml`. Nothing else: a copied binary run
/// elsewhere would otherwise record no commit in the cells it writes.
fn find_repo(
    env_repo: Option<std::ffi::OsString>,
    manifest: Option<std::ffi::OsString>,
    cwd: &Path,
) -> Result<PathBuf> {
    if let Some(r) = env_repo {
        let r = PathBuf::from(r);
        if !is_checkout(&r) {
            bail!(
                "ESFQ_REPO = {} is not a checkout of esfq-replication (it holds no xtask/Cargo.toml)",
                r.display()
            );
        }
        return Ok(r);
    }
    if let Some(root) = manifest
        .map(PathBuf::from)
        .and_then(|m| m.parent().map(Path::to_path_buf))
        && is_checkout(&root)
    {
        return Ok(root);
    }
    cwd.ancestors()
        .find(|d| is_checkout(d))
        .map(Path::to_path_buf)
        .ok_or_else(|| {
            anyhow!(
                "no checkout of esfq-replication in {} or above it: run `cargo xtask …` inside a checkout, \
             or set ESFQ_REPO=/path/to/the/checkout",
                cwd.display()
            )
        })
}

/// Whether `dir` looks like a checkout of this repository.
fn is_checkout(dir: &Path) -> bool {
    dir.join("xtask").join("Cargo.toml").is_file() && dir.join("Cargo.toml").is_file()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_checkout_is_found_from_the_variable_the_manifest_or_the_current_directory_and_nowhere_else() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf();
        let inside = root.join("xtask").join("src");
        let outside = std::env::temp_dir();
        assert_eq!(find_repo(Some(root.clone().into()), None, &outside).unwrap(), root);
        assert_eq!(
            find_repo(None, Some(root.join("xtask").into()), &outside).unwrap(),
            root
        );
        assert_eq!(find_repo(None, None, &inside).unwrap(), root);
        // Outside a checkout, with nothing set: an error naming both ways, not the cwd.
        let e = find_repo(None, None, &outside).unwrap_err().to_string();
        assert!(e.contains("ESFQ_REPO") && e.contains("inside a checkout"), "{e}");
        // A variable that names no checkout is refused.
        let e = find_repo(Some(outside.clone().into()), None, &inside)
            .unwrap_err()
            .to_string();
        assert!(e.contains("ESFQ_REPO") && e.contains("not a checkout"), "{e}");
    }
}
