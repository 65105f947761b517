//! Computing cells: the missing ones only, in parallel over `--jobs` threads. Each
//! cell is an independent pure function of its config, so the thread count and the
//! order change nothing but the wall time.

use std::io::IsTerminal;
use std::sync::Mutex;
use std::time::Instant;

use anyhow::{Context, Result, anyhow};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use esfq::learner::Learner;

use crate::cache::{Cache, Lookup, Provenance};
use crate::experiment::Cell;

/// Compute one cell and store it.
pub fn compute(cell: &Cell, cache: &Cache, provenance: &Provenance) -> Result<f64> {
    // A cell is never written without the commit that computed it.
    if provenance.commit().is_none() {
        anyhow::bail!(
            "cell {}: the checkout's git commit cannot be read (is git installed, and is {} a git checkout?); \
             no cell is written without the commit that computed it",
            cell.identity.label(),
            crate::repo().display()
        );
    }
    let start = Instant::now();
    let record = Learner::run(&cell.config, &mut ()).with_context(|| format!("cell {}", cell.identity.label()))?;
    let secs = start.elapsed().as_secs_f64();
    cache.store(cell, record, provenance.manifest(&cell.config, secs))?;
    Ok(secs)
}

/// Bring every cell into the cache; returns how many were computed.
pub fn ensure(cells: &[Cell], cache: &Cache, provenance: &Provenance, jobs: usize, force: bool) -> Result<usize> {
    cache.sweep_temporaries();
    let mut todo = Vec::new();
    for cell in cells {
        match cache.lookup(cell) {
            Lookup::Hit(_) if !force => {}
            Lookup::Corrupt(why) => {
                eprintln!(
                    "{}: {why}; recomputing {}",
                    cache.path(&cell.key).display(),
                    cell.identity.label()
                );
                todo.push(cell);
            }
            _ => todo.push(cell),
        }
    }
    if todo.is_empty() {
        // A target without learning runs (a figure of matrices, a measurement) has
        // no cells to speak of.
        if !cells.is_empty() {
            eprintln!("all {} cells cached", cells.len());
        }
        return Ok(0);
    }
    eprintln!("{} of {} cells to compute, {} jobs", todo.len(), cells.len(), jobs);
    let terminal = std::io::stderr().is_terminal();
    let bar = if terminal {
        let b = ProgressBar::new(todo.len() as u64);
        b.set_style(ProgressStyle::with_template(
            "[{elapsed_precise}] [{bar:30}] {pos}/{len} cells, eta {eta}  {msg}",
        )?);
        b
    } else {
        ProgressBar::hidden()
    };
    let done = Mutex::new(0usize);
    let started = Instant::now();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| anyhow!("thread pool: {e}"))?;
    pool.install(|| {
        todo.par_iter().try_for_each(|cell| -> Result<()> {
            let secs = compute(cell, cache, provenance)?;
            let n = {
                let mut d = done.lock().expect("progress lock");
                *d += 1;
                *d
            };
            if terminal {
                bar.set_message(cell.identity.label());
                bar.inc(1);
            } else {
                let elapsed = started.elapsed().as_secs_f64();
                let eta = elapsed / n as f64 * (todo.len() - n) as f64;
                eprintln!(
                    "[{n}/{}] {} ({secs:.1} s; eta {eta:.0} s)",
                    todo.len(),
                    cell.identity.label()
                );
            }
            Ok(())
        })
    })?;
    bar.finish_and_clear();
    eprintln!(
        "computed {} cells in {:.1} s",
        todo.len(),
        started.elapsed().as_secs_f64()
    );
    Ok(todo.len())
}
