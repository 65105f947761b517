//! `cargo xtask list`: every target with its cells per profile, the declared
//! experiments, the broken declarations, and which default and full cells are not
//! cached yet.

use std::collections::BTreeSet;
use std::path::Path;

use anyhow::Result;

use crate::cache::Cache;
use crate::experiment::{self, Cell, PROFILES};
use crate::targets;
use crate::{cells_of, experiments_of};

pub(crate) fn list(exp_dir: &Path, results: &Path) -> Result<()> {
    let all = experiment::load_all(exp_dir)?;
    let cache = Cache::new(results);
    // The default and full cells not yet cached, per target (`Uncached`).
    let mut open: Vec<Uncached> = Vec::new();
    // Targets marked "-" (a search not yet adopted) have no cells to count.
    let mut unadopted = false;
    println!(
        "{:<16} {:>7} {:>7} {:>7}  description",
        "target", "quick", "default", "full"
    );
    for t in targets::TARGETS {
        let exps = match experiments_of(t, &all) {
            Ok(e) => e,
            Err(_) => {
                // Its file's error is listed below the table.
                println!("{:<16} {:>7} {:>7} {:>7}  {}", t.name, "broken", "", "", t.description);
                continue;
            }
        };
        let counts: Vec<String> = PROFILES
            .iter()
            .map(|p| {
                if t.tables.contains(&targets::Table::Evaluations) {
                    // A search: the configurations it proposes (its cells depend on
                    // the race, 1 to max_seeds per configuration).
                    let n: usize = exps
                        .iter()
                        .filter_map(|e| e.search_profile(p).ok())
                        .map(|(_, s)| {
                            s.delays.len() * s.strategies.len() * s.searches as usize * s.settings.evaluations
                        })
                        .sum();
                    Ok(format!("{n}*"))
                } else if t.tables.contains(&targets::Table::MemoryCapacity)
                    || t.tables.contains(&targets::Table::Probes)
                {
                    // Measurements, made when the tables are written (not cached cells).
                    let mut n = 0;
                    for e in &exps {
                        n += e.measurements(p)?.len() + e.probe_jobs(p)?.len();
                    }
                    Ok(format!("{n}m"))
                } else if exps.iter().any(|e| e.missing_searched(p).is_some()) {
                    unadopted = true;
                    Ok("-".to_string())
                } else {
                    let cells = cells_of(&exps, p)?;
                    let names: Vec<&str> = exps.iter().map(|e| e.name.as_str()).collect();
                    note_uncached(&mut open, &cache, t.name, names.join(","), p, &cells);
                    Ok(cells.len().to_string())
                }
            })
            .collect::<Result<_>>()?;
        // PROFILES is quick, default, full.
        println!(
            "{:<16} {:>7} {:>7} {:>7}  {}",
            t.name, counts[0], counts[1], counts[2], t.description
        );
    }
    println!(
        "{:<16} {:>7} {:>7} {:>7}  every target above; not the declared experiments below (run each by its name)",
        "all", "", "", ""
    );
    // Declared learning experiments no thesis target reads run under their own name.
    let used: BTreeSet<&str> = targets::TARGETS
        .iter()
        .flat_map(|t| t.experiments.iter().copied())
        .collect();
    for e in all.experiments.values() {
        if used.contains(e.name.as_str()) || !matches!(e.body, experiment::Body::Learning(_)) {
            continue;
        }
        let counts: Vec<String> = PROFILES
            .iter()
            .map(|p| {
                if e.missing_searched(p).is_some() {
                    unadopted = true;
                    Ok("-".to_string())
                } else {
                    let cells = e.cells(p)?;
                    note_uncached(&mut open, &cache, &e.name, e.name.clone(), p, &cells);
                    Ok(cells.len().to_string())
                }
            })
            .collect::<Result<_>>()?;
        println!(
            "{:<16} {:>7} {:>7} {:>7}  {} (declared experiment: generic tables and figures)",
            e.name, counts[0], counts[1], counts[2], e.description
        );
    }
    for name in all.broken.keys() {
        if !used.contains(name.as_str()) {
            println!(
                "{name:<16} {:>7} {:>7} {:>7}  (declared experiment that does not load)",
                "broken", "", ""
            );
        }
    }
    if !all.broken.is_empty() {
        println!("\nbroken declarations (every other target still works):");
        for (name, why) in &all.broken {
            println!("  experiments/{name}.toml: {why}");
        }
    }
    if open.is_empty() {
        let which = if unadopted {
            "of the default and full profiles counted above (not those marked -)"
        } else {
            "of the default and full profiles"
        };
        println!("\nevery cell {which} is in {}", cache.dir().display());
    } else {
        println!(
            "\nnot yet in {} (`reproduce` computes them first; `cargo xtask plan` lists them;\nquick cells are not committed and take seconds):",
            cache.dir().display()
        );
        for u in &open {
            println!(
                "  {:<32} {:<8} {} of {} cells",
                u.names.join(", "),
                u.profile,
                u.absent,
                u.total
            );
        }
    }
    println!(
        "\n(cells: learning runs; *: configurations the search proposes, each run on 1 to max_seeds seeds;\n m: reservoirs measured or memories probed when the tables are written, not cached;\n -: needs a search's results adopted first, see `cargo xtask adopt`)\n\nexperiments:"
    );
    for e in all.experiments.values() {
        println!("  {:<20} {}", e.name, e.description);
    }
    Ok(())
}

/// Cells of a `list` line not yet in the cache (their file's presence is what is
/// counted: opening 26 000 cells would make `list` slow; `reproduce` checks each one
/// it reads).
struct Uncached {
    /// The targets of the line: those reading the same experiments (fig 5.7-5.10)
    /// share one.
    names: Vec<String>,
    experiments: String,
    profile: &'static str,
    absent: usize,
    total: usize,
}

/// Add `name`'s `cells` at `profile` to `open` if some are not cached. The quick
/// profile's cells are never committed (each computes in seconds): not reported.
fn note_uncached(
    open: &mut Vec<Uncached>,
    cache: &Cache,
    name: &str,
    experiments: String,
    profile: &'static str,
    cells: &[Cell],
) {
    if profile == "quick" {
        return;
    }
    let keys: BTreeSet<&str> = cells.iter().map(|c| c.key.as_str()).collect();
    let absent = keys.iter().filter(|k| !cache.contains(k)).count();
    if absent == 0 {
        return;
    }
    match open
        .iter_mut()
        .find(|u| u.experiments == experiments && u.profile == profile)
    {
        Some(u) => u.names.push(name.to_string()),
        None => open.push(Uncached {
            names: vec![name.to_string()],
            experiments,
            profile,
            absent,
            total: keys.len(),
        }),
    }
}
