//! `cargo xtask slurm`: a target's missing cells as a Slurm job array, one `run-cell`
//! per task, and a merge job that starts when every task has succeeded and runs
//! `reproduce` to aggregate and draw.
//!
//! Tasks call this very xtask binary by its absolute path (a shared file system is
//! assumed, as for `results/cells/`), so the nodes need no cargo. A task writes its
//! cell atomically; a failed or pre-empted task leaves nothing behind, and submitting
//! the same scripts again recomputes only the cells still missing (`run-cell` on a
//! cached cell is a no-op).

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, Result, bail};

/// What to submit.
pub struct Job<'a> {
    pub target: &'a str,
    pub profile: &'a str,
    pub plan: &'a Path,
    pub cells: usize,
    pub partition: Option<&'a str>,
    pub max_parallel: usize,
    pub time: &'a str,
    pub experiments: &'a Path,
    pub results: &'a Path,
    pub figures: &'a Path,
}

fn abs(p: &Path) -> Result<PathBuf> {
    std::path::absolute(p).with_context(|| format!("resolving {}", p.display()))
}

/// Quote for a POSIX shell.
fn q(p: &Path) -> String {
    format!("'{}'", p.display().to_string().replace('\'', r"'\''"))
}

/// The two scripts' text: (array, merge).
pub fn scripts(job: &Job, exe: &Path) -> Result<(String, String)> {
    let (e, r, f, plan) = (
        abs(job.experiments)?,
        abs(job.results)?,
        abs(job.figures)?,
        abs(job.plan)?,
    );
    let logs = r.join("slurm").join("logs");
    let partition = job
        .partition
        .map_or(String::new(), |p| format!("#SBATCH --partition={p}\n"));
    let common = format!(
        "{} --experiments {} --results {} --figures {}",
        q(exe),
        q(&e),
        q(&r),
        q(&f)
    );
    let name = format!("esfq-{}-{}", job.target, job.profile);
    let array = format!(
        "#!/bin/bash\n\
         # {n} cells of {t} ({p}), one per task; written by `cargo xtask slurm`.\n\
         #SBATCH --job-name={name}\n\
         #SBATCH --array=0-{last}%{k}\n\
         #SBATCH --cpus-per-task=1\n\
         #SBATCH --time={time}\n\
         {partition}#SBATCH --output={logs}/{name}-%A_%a.out\n\
         set -euo pipefail\n\
         export ESFQ_REPO={repo}\n\
         exec {common} run-cell --plan {plan} --index \"$SLURM_ARRAY_TASK_ID\"\n",
        n = job.cells,
        t = job.target,
        p = job.profile,
        last = job.cells.saturating_sub(1),
        k = job.max_parallel.max(1),
        time = job.time,
        logs = logs.display(),
        plan = q(&plan),
        repo = q(&crate::repo()),
    );
    let merge = format!(
        "#!/bin/bash\n\
         # Aggregate and draw {t} ({p}) once every cell is in; written by `cargo xtask slurm`.\n\
         #SBATCH --job-name={name}-merge\n\
         #SBATCH --cpus-per-task=1\n\
         #SBATCH --time={time}\n\
         {partition}#SBATCH --output={logs}/{name}-merge-%j.out\n\
         set -euo pipefail\n\
         export ESFQ_REPO={repo}\n\
         exec {common} reproduce {t} --profile {p} --jobs 1\n",
        t = job.target,
        p = job.profile,
        time = job.time,
        logs = logs.display(),
        repo = q(&crate::repo()),
    );
    Ok((array, merge))
}

/// Write the scripts under `results/slurm/`, then print or run the submission.
pub fn run(job: &Job, submit: bool) -> Result<()> {
    let exe = std::env::current_exe().context("locating the xtask binary")?;
    let (array, merge) = scripts(job, &exe)?;
    let dir = abs(job.results)?.join("slurm");
    std::fs::create_dir_all(dir.join("logs"))?;
    let stem = format!("{}-{}", job.target, job.profile);
    let (a, m) = (
        dir.join(format!("{stem}.sbatch")),
        dir.join(format!("{stem}-merge.sbatch")),
    );
    crate::cache::write_atomic(&a, array.as_bytes())?;
    crate::cache::write_atomic(&m, merge.as_bytes())?;
    eprintln!(
        "{} cells to compute; scripts {} and {}",
        job.cells,
        a.display(),
        m.display()
    );
    if !submit {
        if job.cells > 0 {
            println!("jid=$(sbatch --parsable {})", q(&a));
            println!("sbatch --dependency=afterok:$jid {}", q(&m));
        } else {
            println!("sbatch {}", q(&m));
        }
        return Ok(());
    }
    let sbatch = |args: &[&str]| -> Result<String> {
        let out = Command::new("sbatch")
            .args(args)
            .output()
            .context("running sbatch (is Slurm installed?)")?;
        if !out.status.success() {
            bail!("sbatch {args:?}: {}", String::from_utf8_lossy(&out.stderr));
        }
        Ok(String::from_utf8_lossy(&out.stdout).trim().to_string())
    };
    let (a_s, m_s) = (a.display().to_string(), m.display().to_string());
    if job.cells > 0 {
        let jid = sbatch(&["--parsable", &a_s])?;
        let jid = jid.split(';').next().unwrap_or(&jid).to_string();
        let dep = format!("--dependency=afterok:{jid}");
        let mid = sbatch(&["--parsable", &dep, &m_s])?;
        println!("array job {jid} ({} tasks), merge job {mid}", job.cells);
    } else {
        let mid = sbatch(&["--parsable", &m_s])?;
        println!("no cell missing; merge job {mid}");
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_array_script_runs_one_cell_per_task_and_the_merge_aggregates() {
        let job = Job {
            target: "fig5.7",
            profile: "quick",
            plan: Path::new("/shared/results/plans/fig5.7-quick.json"),
            cells: 12,
            partition: Some("short"),
            max_parallel: 4,
            time: "00:10:00",
            experiments: Path::new("/shared/experiments"),
            results: Path::new("/shared/results"),
            figures: Path::new("/shared/figures"),
        };
        let (a, m) = scripts(&job, Path::new("/shared/target/debug/xtask")).unwrap();
        assert!(
            a.contains("#SBATCH --array=0-11%4") && a.contains("#SBATCH --partition=short"),
            "{a}"
        );
        assert!(
            a.contains("run-cell --plan '/shared/results/plans/fig5.7-quick.json' --index \"$SLURM_ARRAY_TASK_ID\"")
        );
        assert!(m.contains("reproduce fig5.7 --profile quick"), "{m}");
        assert!(a.contains("--results '/shared/results'") && m.contains("--experiments '/shared/experiments'"));
    }
}
