//! The cell cache: one gzip-compressed JSON file per finished cell under
//! `results/cells/`, named by its key (`<key>.json.gz`), written atomically (temporary
//! file, fsync, rename, fsync of the folder). A file that does not parse, names another
//! key or fails its checksum is reported and recomputed; nothing else is ever
//! overwritten.
//!
//! Why compressed: a cell's JSON is ~50 KB (every episode's record and the test starts),
//! and a full protocol is thousands of cells committed to git; gzip shrinks a cell
//! about eightfold, and `zcat` still reads it. Cells written before the compressed
//! layout (`<key>.json`, plain) are read as they are, so no cached result moves and no
//! commit has to delete and re-add them; only a cell computed again (forced, or
//! damaged) replaces its plain file by a compressed one.

use std::fs::{self, File};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, Result, bail};
use serde::{Deserialize, Serialize};

use esfq::config::RunConfig;
use esfq::learner::RunRecord;

use crate::experiment::{Cell, Identity};

/// Version of the cell file layout (the JSON inside; compression is the extension's).
const FORMAT: u32 = 1;

/// The extension of a cell file written now.
const GZ: &str = ".json.gz";
/// The extension of a plain cell file, as written before compression.
const PLAIN: &str = ".json";

/// The key of a cell file's name (`<key>.json.gz` or `<key>.json`), or None for any
/// other file.
pub fn key_of(file_name: &str) -> Option<&str> {
    file_name
        .strip_suffix(GZ)
        .or_else(|| file_name.strip_suffix(PLAIN))
        .filter(|k| !k.starts_with('.'))
}

/// Read a cell file of either layout, by its extension.
pub fn read_cell(path: &Path) -> std::io::Result<String> {
    let bytes = fs::read(path)?;
    if path.to_string_lossy().ends_with(GZ) {
        let mut text = String::new();
        flate2::read::GzDecoder::new(&bytes[..]).read_to_string(&mut text)?;
        Ok(text)
    } else {
        String::from_utf8(bytes).map_err(|e| std::io::Error::new(std::io::ErrorKind::InvalidData, e))
    }
}

/// gzip at the best compression, with no file name or time in the header, so the
/// bytes depend on the text alone (for a given flate2 version and backend; a reader
/// never relies on the bytes, only on the JSON inside).
fn gzip(text: &str) -> Result<Vec<u8>> {
    let mut enc = flate2::GzBuilder::new().write(Vec::new(), flate2::Compression::best());
    enc.write_all(text.as_bytes())?;
    Ok(enc.finish()?)
}

/// Where and how a cell was computed.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Manifest {
    /// `esfq` crate version.
    pub esfq_version: String,
    /// `esfq::ALGORITHM_VERSION`.
    pub algorithm_version: u32,
    /// `esfq::readout_version` of the cell's readout, where it has one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub readout_version: Option<u32>,
    /// `esfq::reservoir_kernel_version` of the cell's memory, where it has one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reservoir_kernel_version: Option<u32>,
    /// `esfq::ridge_dual_version` of the cell's readout and memory, where it has one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ridge_dual_version: Option<u32>,
    /// `git rev-parse HEAD` of the checkout, if any.
    pub git_commit: Option<String>,
    /// Whether tracked files had uncommitted changes.
    pub git_dirty: Option<bool>,
    /// The commit the running binary was built from (`xtask/build.rs`). It differs
    /// from `git_commit` when a copy of a binary built earlier ran the cell; absent in
    /// cells from before it was recorded, or from a build outside a git checkout.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub build_commit: Option<String>,
    /// Whether the library or pipeline sources had uncommitted changes at that build.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub build_dirty: Option<bool>,
    /// `rustc --version`.
    pub rustc: Option<String>,
    /// Host name.
    pub host: String,
    /// SIMD features the matrix kernels chose from: bitwise identity of results
    /// holds between machines with the same features (FMA rounds differently).
    #[serde(default)]
    pub cpu_features: Vec<String>,
    /// Wall time of the run [s].
    pub wall_time_s: f64,
    /// When it finished, seconds since the Unix epoch.
    pub finished_unix_s: u64,
}

/// The facts about this process that go into every manifest.
#[derive(Debug, Clone)]
pub struct Provenance {
    git_commit: Option<String>,
    git_dirty: Option<bool>,
    rustc: Option<String>,
    host: String,
}

/// Write `bytes` to `dest` atomically: a temporary file in the same folder, fsync,
/// rename, fsync of the folder. A killed process leaves the old file or the new one,
/// never a truncated one.
pub fn write_atomic(dest: &Path, bytes: &[u8]) -> Result<()> {
    let dir = dest.parent().unwrap_or(Path::new("."));
    fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let name = dest.file_name().and_then(|n| n.to_str()).unwrap_or("out");
    let tmp = dir.join(format!(".tmp-{name}-{}-{}", host_name(), std::process::id()));
    {
        let mut f = File::create(&tmp).with_context(|| format!("writing {}", tmp.display()))?;
        f.write_all(bytes)?;
        f.sync_all()?;
    }
    fs::rename(&tmp, dest).with_context(|| format!("renaming to {}", dest.display()))?;
    File::open(dir).and_then(|d| d.sync_all()).ok();
    Ok(())
}

/// This machine's name (for manifests and temporary-file names).
pub fn host_name() -> String {
    fs::read_to_string("/etc/hostname")
        .ok()
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty())
        .or_else(|| std::env::var("HOSTNAME").ok())
        .unwrap_or_else(|| "unknown".into())
}

/// The x86 SIMD features that select matrixmultiply's kernel.
pub fn cpu_features() -> Vec<String> {
    let mut out = Vec::new();
    #[cfg(target_arch = "x86_64")]
    {
        for (name, on) in [
            ("avx", is_x86_feature_detected!("avx")),
            ("avx2", is_x86_feature_detected!("avx2")),
            ("fma", is_x86_feature_detected!("fma")),
            ("avx512f", is_x86_feature_detected!("avx512f")),
        ] {
            if on {
                out.push(name.to_string());
            }
        }
    }
    out
}

fn command_output(cmd: &str, args: &[&str], dir: &Path) -> Option<String> {
    let out = Command::new(cmd).args(args).current_dir(dir).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

impl Provenance {
    /// Read git, rustc and host once.
    pub fn gather(repo: &Path) -> Self {
        let git_commit = command_output("git", &["rev-parse", "HEAD"], repo);
        let git_dirty =
            command_output("git", &["status", "--porcelain", "--untracked-files=no"], repo).map(|s| !s.is_empty());
        let rustc = command_output(
            &std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into()),
            &["--version"],
            repo,
        );
        Provenance {
            git_commit,
            git_dirty,
            rustc,
            host: host_name(),
        }
    }

    /// The commit of the checkout, where git could read it.
    pub fn commit(&self) -> Option<&str> {
        self.git_commit.as_deref()
    }

    /// The manifest of a cell of `config` that took `wall_time_s`.
    pub fn manifest(&self, config: &RunConfig, wall_time_s: f64) -> Manifest {
        Manifest {
            esfq_version: env!("CARGO_PKG_VERSION").to_string(),
            algorithm_version: esfq::ALGORITHM_VERSION,
            readout_version: esfq::readout_version(&config.readout),
            reservoir_kernel_version: esfq::reservoir_kernel_version(&config.memory),
            ridge_dual_version: esfq::ridge_dual_version(config),
            git_commit: self.git_commit.clone(),
            git_dirty: self.git_dirty,
            build_commit: option_env!("ESFQ_BUILD_COMMIT").map(str::to_string),
            build_dirty: option_env!("ESFQ_BUILD_DIRTY").map(|d| d == "true"),
            rustc: self.rustc.clone(),
            host: self.host.clone(),
            cpu_features: cpu_features(),
            wall_time_s,
            finished_unix_s: std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_secs()),
        }
    }
}

/// One cell file.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CellFile {
    /// Layout version.
    pub format: u32,
    /// The cache key (also the file name).
    pub key: String,
    /// Who the cell is.
    pub identity: Identity,
    /// The run config it ran.
    pub config: RunConfig,
    /// Where and how.
    pub manifest: Manifest,
    /// BLAKE3 of the record's JSON: detects a file damaged in a way that still parses.
    pub checksum: String,
    /// The result.
    pub record: RunRecord,
}

/// What the cache holds for a cell.
pub enum Lookup {
    /// A valid result.
    Hit(Box<CellFile>),
    /// Nothing.
    Missing,
    /// A damaged file, with the reason.
    Corrupt(String),
}

/// The folder of cell files.
#[derive(Debug, Clone)]
pub struct Cache {
    dir: PathBuf,
}

fn checksum(record: &RunRecord) -> String {
    blake3::hash(serde_json::to_string(record).expect("json").as_bytes())
        .to_hex()
        .to_string()
}

impl Cache {
    /// The cache under `results/cells`.
    pub fn new(results: &Path) -> Self {
        Cache {
            dir: results.join("cells"),
        }
    }

    /// Path of a cell's file: the compressed one if it exists (where a new cell is
    /// written, and which wins should a crash leave both), else the plain file of an
    /// older cell, else the compressed path.
    pub fn path(&self, key: &str) -> PathBuf {
        let gz = self.dir.join(format!("{key}{GZ}"));
        let plain = self.dir.join(format!("{key}{PLAIN}"));
        if !gz.exists() && plain.exists() { plain } else { gz }
    }

    /// Whether a file for the cell exists (not whether it is valid: [`Cache::lookup`]
    /// reads and checks it).
    pub fn contains(&self, key: &str) -> bool {
        self.path(key).exists()
    }

    /// The directory of the cell files.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Look a cell up and check it.
    pub fn lookup(&self, cell: &Cell) -> Lookup {
        let path = self.path(&cell.key);
        let text = match read_cell(&path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Lookup::Missing,
            Err(e) => return Lookup::Corrupt(format!("unreadable: {e}")),
        };
        let file: CellFile = match serde_json::from_str(&text) {
            Ok(f) => f,
            Err(e) => return Lookup::Corrupt(format!("not a cell file ({e})")),
        };
        if file.format != FORMAT || file.key != cell.key || file.identity != cell.identity {
            return Lookup::Corrupt("names another cell or layout".into());
        }
        if checksum(&file.record) != file.checksum {
            return Lookup::Corrupt("checksum mismatch".into());
        }
        if file.config != cell.config {
            // The key hashes the resolved config, so this takes a hash collision or a
            // hand-edited file; never serve such a cell.
            return Lookup::Corrupt("stored run config differs from the cell's".into());
        }
        Lookup::Hit(Box::new(file))
    }

    /// Store a finished cell atomically.
    pub fn store(&self, cell: &Cell, record: RunRecord, manifest: Manifest) -> Result<()> {
        let file = CellFile {
            format: FORMAT,
            key: cell.key.clone(),
            identity: cell.identity.clone(),
            config: cell.config.clone(),
            manifest,
            checksum: checksum(&record),
            record,
        };
        let text = serde_json::to_string(&file)?;
        // JSON writes NaN and ±∞ as null, which would never read back: refuse them now
        // rather than recompute the cell forever.
        if serde_json::from_str::<CellFile>(&text).is_err() {
            bail!(
                "cell {}: the record holds a non-finite number; not cached",
                cell.identity.label()
            );
        }
        // A cell computed again (forced, or its old file was damaged) replaces any
        // plain file of the same key by the compressed one.
        let gz = self.dir.join(format!("{}{GZ}", cell.key));
        write_atomic(&gz, &gzip(&text)?)?;
        let plain = self.dir.join(format!("{}{PLAIN}", cell.key));
        if plain.exists() {
            fs::remove_file(&plain).with_context(|| format!("removing {}", plain.display()))?;
            File::open(&self.dir).and_then(|d| d.sync_all()).ok();
        }
        Ok(())
    }

    /// Remove temporary files left by killed runs of this host. A file of a process
    /// that still runs (here, or on another host sharing the folder) is left alone.
    pub fn sweep_temporaries(&self) {
        let host = host_name();
        let Ok(entries) = fs::read_dir(&self.dir) else { return };
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            let Some(rest) = name.strip_prefix(".tmp-") else {
                continue;
            };
            // .tmp-<key>-<host>-<pid>
            let mut parts = rest.rsplitn(2, '-');
            let (Some(pid), Some(key_host)) = (parts.next(), parts.next()) else {
                continue;
            };
            let alive = Path::new("/proc").join(pid).exists();
            if key_host.ends_with(&format!("-{host}")) && !alive {
                fs::remove_file(e.path()).ok();
            }
        }
    }
}
