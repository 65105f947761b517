//! `cargo xtask paper`: regenerate the write-up in `paper/` from its sources in
//! `paper/src/` and the tables in `results/`, so that no result is typed by hand.
//!
//! A source is Markdown with placeholders:
//! - `{{claims PROFILE}}`: the claims table (spec §8), every "ours" cell computed by
//!   [`claims`] from the result tables of that profile, with its verdict;
//! - `{{value TARGET/PROFILE/TABLE COLUMN DECIMALS KEY=VALUE …}}`: one number, the
//!   column of the single row matching every KEY=VALUE;
//! - `{{figure TARGET PROFILE}}`: the figure's PNG, linked.
//!
//! The thesis' numbers in the claims table are quoted from the thesis (they are its
//! claims); ours come only from the tables (tested by replacing every result with a
//! sentinel and checking that every "ours" cell follows).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use polars::prelude::*;

use crate::figures::read_table;
use crate::figures::search::Evaluations;

/// The result tables under one `results/` folder.
pub struct Results {
    dir: PathBuf,
}

/// One loaded table with row lookups.
pub struct Tab {
    df: DataFrame,
    what: String,
}

impl Results {
    pub fn new(dir: &Path) -> Results {
        Results { dir: dir.to_path_buf() }
    }

    /// `results/<target>/<profile>/<name>.parquet`.
    pub fn table(&self, target: &str, profile: &str, name: &str) -> Result<Tab> {
        let dir = self.dir.join(target).join(profile);
        Ok(Tab {
            df: read_table(&dir, name)?,
            what: format!("{target}/{profile}/{name}"),
        })
    }
}

impl Tab {
    /// Rows whose string or integer columns equal the given values.
    pub fn rows(&self, filter: &[(&str, &str)]) -> Result<Vec<usize>> {
        let mut out = Vec::new();
        'row: for i in 0..self.df.height() {
            for (c, v) in filter {
                let cell =
                    Context::with_context(self.df.column(c), || format!("{}: no column {c}", self.what))?.get(i)?;
                let text = match cell {
                    AnyValue::String(s) => s.to_string(),
                    AnyValue::StringOwned(s) => s.to_string(),
                    other => other.to_string(),
                };
                if text != *v {
                    continue 'row;
                }
            }
            out.push(i);
        }
        Ok(out)
    }

    /// A float (or integer) cell; None for a null.
    pub fn f(&self, col: &str, row: usize) -> Result<Option<f64>> {
        let v = Context::with_context(self.df.column(col), || format!("{}: no column {col}", self.what))?.get(row)?;
        Ok(match v {
            AnyValue::Float64(x) => Some(x),
            AnyValue::Float32(x) => Some(x as f64),
            AnyValue::Int64(x) => Some(x as f64),
            AnyValue::Int32(x) => Some(x as f64),
            AnyValue::UInt32(x) => Some(x as f64),
            AnyValue::UInt64(x) => Some(x as f64),
            AnyValue::Null => None,
            other => bail!("{}: {col} holds {other}, not a number", self.what),
        })
    }

    /// (delay, value of `col`) for the rows of `learner`, by delay.
    pub fn by_delay(&self, learner: &str, col: &str) -> Result<Vec<(i64, f64)>> {
        let mut out = Vec::new();
        for r in self.rows(&[("learner", learner)])? {
            let d = self.f("delay", r)?.unwrap_or(0.0) as i64;
            out.push((d, self.f(col, r)?.unwrap_or(f64::NAN)));
        }
        out.sort_by_key(|p| p.0);
        Ok(out)
    }

    pub fn frame(&self) -> &DataFrame {
        &self.df
    }
}

/// How a claim fared.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    Confirmed,
    Partly,
    NotReproduced,
    NotTestable,
}

impl Verdict {
    fn text(self) -> &'static str {
        match self {
            Verdict::Confirmed => "confirmed",
            Verdict::Partly => "partly",
            Verdict::NotReproduced => "not reproduced",
            Verdict::NotTestable => "not testable",
        }
    }
}

/// One row of the claims table.
pub struct Claim {
    pub section: &'static str,
    pub claim: &'static str,
    pub thesis: &'static str,
    pub ours: String,
    pub verdict: Verdict,
    pub why: String,
}

fn pct(x: f64) -> String {
    format!("{x:.0} %")
}

fn range(v: &[(i64, f64)]) -> String {
    let lo = v.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let hi = v.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    format!("{}–{}", pct(lo), pct(hi))
}

/// Every claim of spec §8 measured on `profile`'s tables.
pub fn claims(r: &Results, profile: &str) -> Result<Vec<Claim>> {
    let mut out = Vec::new();
    let max = r.table("fig5.7", profile, "max_goal_reach")?;
    let ceiling = r.table("fig5.7", profile, "upper_bound")?;
    let esfq = max.by_delay("esfq", "max_over_seeds")?;
    let nfq = max.by_delay("nfq-delay-line", "max_over_seeds")?;
    let delays: Vec<i64> = esfq.iter().map(|p| p.0).collect();
    let ceil_at = |d: i64| -> Result<f64> {
        let rows = ceiling.rows(&[("delay", &d.to_string())])?;
        let row = *rows.first().ok_or_else(|| anyhow!("no upper bound at delay {d}"))?;
        Ok(ceiling.f("reachable_pct", row)?.unwrap_or(f64::NAN))
    };
    let below90: Vec<i64> = delays
        .iter()
        .copied()
        .filter(|&d| ceil_at(d).is_ok_and(|c| c < 90.0))
        .collect();
    let oracle_at = |d: i64| -> Result<Option<f64>> {
        let rows = ceiling.rows(&[("delay", &d.to_string())])?;
        rows.first().map_or(Ok(None), |&row| ceiling.f("oracle_beam_pct", row))
    };
    let oracle90: Vec<i64> = delays
        .iter()
        .copied()
        .filter(|&d| oracle_at(d).is_ok_and(|o| o.is_some_and(|o| o >= 90.0)))
        .collect();
    let best_esfq = esfq.iter().map(|p| p.1).fold(0.0, f64::max);
    out.push(Claim {
        section: "Fig 5.7",
        claim: "ESFQ's best run reaches the goal from > 90 % of the test starts at every delay 1–30",
        thesis: "> 90 % at every delay",
        ours: format!(
            "ESFQ {} over d = {:?}; ceiling below 90 % from d = {}",
            range(&esfq),
            delays,
            below90.first().map_or("—".to_string(), |d| d.to_string())
        ),
        verdict: if best_esfq > 90.0 {
            Verdict::Partly
        } else {
            Verdict::NotReproduced
        },
        why: format!(
            "best {} at any delay; at d ≥ {} no controller can exceed 90 % (starts lost during the delay); \
             a model-based oracle reaches ≥ 90 % at d = {:?}",
            pct(best_esfq),
            below90.first().map_or("—".to_string(), |d| d.to_string()),
            oracle90
        ),
    });
    let nfq_low: Vec<(i64, f64)> = nfq.iter().copied().filter(|p| p.0 <= 10).collect();
    let nfq_high: Vec<(i64, f64)> = nfq.iter().copied().filter(|p| p.0 > 10).collect();
    out.push(Claim {
        section: "Fig 5.7",
        claim: "delay-line NFQ holds up to delay 10, then falls to about 40 %",
        thesis: "high up to d = 10, ≈ 40 % beyond",
        ours: format!(
            "{} at d ≤ 10, {} at d > 10",
            if nfq_low.is_empty() {
                "—".into()
            } else {
                range(&nfq_low)
            },
            if nfq_high.is_empty() {
                "—".into()
            } else {
                range(&nfq_high)
            }
        ),
        verdict: if nfq_low.iter().all(|p| p.1 >= 80.0) {
            Verdict::Partly
        } else {
            Verdict::NotReproduced
        },
        why: "partly if NFQ's best run is ≥ 80 % at every d ≤ 10, else not reproduced".into(),
    });
    let diffs = r.table("fig5.8", profile, "bootstrap_differences")?;
    let (mut better, mut worse, mut open) = (0, 0, 0);
    for row in diffs.rows(&[("learner", "esfq")])? {
        let (lo, hi) = (
            diffs.f("ci95_low", row)?.unwrap_or(0.0),
            diffs.f("ci95_high", row)?.unwrap_or(0.0),
        );
        if lo > 0.0 {
            better += 1;
        } else if hi < 0.0 {
            worse += 1;
        } else {
            open += 1;
        }
    }
    let seeds = r.table("fig5.8", profile, "bootstrap_means")?;
    let n_seeds = seeds
        .rows(&[("learner", "esfq")])?
        .first()
        .map_or(Ok(None), |&i| seeds.f("seeds", i))?;
    out.push(Claim {
        section: "Fig 5.8",
        claim: "ESFQ's mean over seeds stays high and above delay-line NFQ's, which decays with delay",
        thesis: "ESFQ high and tight; NFQ decays",
        ours: format!(
            "ESFQ − NFQ, 95 % bootstrap interval over {} seeds: above 0 at {better}, below 0 at {worse}, containing 0 at {open} of {} delays",
            n_seeds.map_or("?".into(), |s| format!("{s:.0}")),
            better + worse + open
        ),
        verdict: if better + worse + open > 0 && better == better + worse + open {
            Verdict::Confirmed
        } else if better > 0 {
            Verdict::Partly
        } else {
            Verdict::NotReproduced
        },
        why: "verdict from the intervals of the difference, not from the means".into(),
    });
    let to80 = r.table("fig5.10", profile, "episodes_to_80")?;
    let reached = |learner: &str, min_delay: i64| -> Result<(f64, f64)> {
        let (mut hit, mut all) = (0.0, 0.0);
        for row in to80.rows(&[("learner", learner)])? {
            if to80.f("delay", row)?.unwrap_or(0.0) as i64 > min_delay {
                hit += to80.f("seeds_reached", row)?.unwrap_or(0.0);
                all += to80.f("seeds", row)?.unwrap_or(0.0);
            }
        }
        Ok((hit, all))
    };
    let (eh, ea) = reached("esfq", 0)?;
    out.push(Claim {
        section: "Fig 5.10",
        claim: "ESFQ needs about 100 episodes on average to reach 80 %",
        thesis: "≈ 100 episodes",
        ours: format!("{eh:.0} of {ea:.0} ESFQ runs reach 80 % within 120 episodes"),
        verdict: if eh == 0.0 {
            Verdict::NotReproduced
        } else {
            Verdict::Partly
        },
        why: "not reproduced if no ESFQ run reaches 80 % within 120 episodes, else partly".into(),
    });
    let (nh, na) = reached("nfq-delay-line", 15)?;
    out.push(Claim {
        section: "Fig 5.10",
        claim: "delay-line NFQ never reaches 80 % for most delays above 15",
        thesis: "never, for most d > 15",
        ours: format!("{nh:.0} of {na:.0} NFQ runs at d > 15 reach 80 %"),
        verdict: if na == 0.0 {
            Verdict::NotTestable
        } else if nh == 0.0 {
            Verdict::Confirmed
        } else {
            Verdict::Partly
        },
        why: "confirmed if no NFQ run at d > 15 reaches 80 % (compare the ceiling there, fig 5.7)".into(),
    });
    let mc = r.table("fig5.11", profile, "per_seed")?;
    let mut best_mc: f64 = 0.0;
    let mut first80: Vec<f64> = Vec::new();
    for row in 0..mc.frame().height() {
        best_mc = best_mc.max(mc.f("max_goal_reach_pct", row)?.unwrap_or(0.0));
        if let Some(e) = mc.f("first_episode_80", row)? {
            first80.push(e);
        }
    }
    out.push(Claim {
        section: "§5.5.1, Fig 5.11",
        claim: "ridge ESFQ on the mountain car, delay 2, reaches 100 % after 17 episodes",
        thesis: "100 % after 17 episodes",
        ours: format!(
            "best seed {}; {} of {} seeds reach 80 %{}",
            pct(best_mc),
            first80.len(),
            mc.frame().height(),
            first80
                .iter()
                .copied()
                .reduce(f64::min)
                .map_or(String::new(), |e| format!(", the earliest in episode {e:.0}"))
        ),
        verdict: if best_mc >= 100.0 {
            Verdict::Confirmed
        } else if best_mc >= 80.0 {
            Verdict::Partly
        } else {
            Verdict::NotReproduced
        },
        why: "confirmed at 100 %, partly at ≥ 80 %".into(),
    });
    let rp = r.table("ridge-pendulum", profile, "max_goal_reach")?;
    let ridge = rp.by_delay("esfq-ridge", "max_over_seeds")?;
    let mlp = rp.by_delay("esfq", "max_over_seeds")?;
    let (rb, mb) = (
        ridge.iter().map(|p| p.1).fold(0.0, f64::max),
        mlp.iter().map(|p| p.1).fold(0.0, f64::max),
    );
    out.push(Claim {
        section: "§5.5.2",
        claim: "a ridge readout fails on the pendulum",
        thesis: "fails (title only)",
        ours: format!("ridge best {} vs MLP best {}", pct(rb), pct(mb)),
        verdict: if rb < 20.0 {
            Verdict::Confirmed
        } else {
            Verdict::NotReproduced
        },
        why: "fails = best ridge run below 20 %".into(),
    });
    let lr = r.table("large-reservoir", profile, "max_goal_reach")?;
    let (mut best_by_n, mut largest): (Vec<(f64, f64)>, f64) = (Vec::new(), 0.0);
    for row in 0..lr.frame().height() {
        let n = lr.f("reservoir_size", row)?.unwrap_or(0.0);
        let v = lr.f("max_over_seeds", row)?.unwrap_or(0.0);
        largest = largest.max(n);
        best_by_n.push((n, v));
    }
    let at_largest = best_by_n
        .iter()
        .filter(|p| p.0 == largest)
        .map(|p| p.1)
        .fold(0.0, f64::max);
    out.push(Claim {
        section: "§5.5.3",
        claim: "a very large reservoir with a linear readout does not rescue ESFQ",
        thesis: "does not (title only)",
        ours: format!("N = {largest:.0}: best {}", pct(at_largest)),
        verdict: if at_largest < 20.0 {
            Verdict::Confirmed
        } else {
            Verdict::NotReproduced
        },
        why: "rescue = best run ≥ 20 %".into(),
    });
    let e = Evaluations::read(r.table("hpo", profile, "evaluations")?.frame())?;
    let n = e.selected.len();
    let hit = e.columns["max_goal_reach_pct"].iter().filter(|&&m| m >= 80.0).count();
    out.push(Claim {
        section: "Fig 5.5",
        claim: "1561 of 5600 searched configurations reached > 80 %",
        thesis: "1561 of 5600 (28 %)",
        ours: format!("{hit} of {n} ({})", pct(100.0 * hit as f64 / n.max(1) as f64)),
        verdict: if (hit as f64) < 0.05 * n as f64 {
            Verdict::NotReproduced
        } else {
            Verdict::Partly
        },
        why: "not reproduced below 5 % of the configurations".into(),
    });
    let fallback = hit < crate::figures::search::MIN_SUCCESSES;
    out.push(Claim {
        section: "§5.3.2, Fig 5.4",
        claim: "among successful configurations: leaking rate and spectral radius weakly inversely correlated, and more (spec §8)",
        thesis: "signs of seven correlations",
        ours: if fallback {
            format!("no successful set ({hit} ≥ 80 %); over the best quarter see fig 5.4")
        } else {
            "see fig 5.4".into()
        },
        verdict: if fallback { Verdict::NotTestable } else { Verdict::Partly },
        why: "the correlations are defined over configurations that reached 80 %".into(),
    });
    Ok(out)
}

/// The claims table in Markdown.
pub fn claims_table(r: &Results, profile: &str) -> Result<String> {
    let mut s = format!(
        "| where | claim | thesis | ours (profile `{profile}`) | verdict | rule |\n|---|---|---|---|---|---|\n"
    );
    for c in claims(r, profile)? {
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} |\n",
            c.section,
            c.claim,
            c.thesis,
            c.ours,
            c.verdict.text(),
            c.why
        ));
    }
    Ok(s)
}

/// Expand every placeholder of `source`.
pub fn render(source: &str, r: &Results) -> Result<String> {
    let mut out = String::new();
    let mut rest = source;
    while let Some(start) = rest.find("{{") {
        out.push_str(&rest[..start]);
        let end = rest[start..].find("}}").ok_or_else(|| {
            anyhow!(
                "unclosed placeholder near `{}`",
                &rest[start..(start + 40).min(rest.len())]
            )
        })?;
        let inner = rest[start + 2..start + end].trim();
        out.push_str(&Context::with_context(expand(inner, r), || {
            format!("placeholder {{{{{inner}}}}}")
        })?);
        rest = &rest[start + end + 2..];
    }
    out.push_str(rest);
    Ok(out)
}

fn expand(inner: &str, r: &Results) -> Result<String> {
    let words: Vec<&str> = inner.split_whitespace().collect();
    match words.as_slice() {
        ["claims", profile] => claims_table(r, profile),
        ["figure", target, profile] => Ok(format!(
            "![{target}, profile {profile}](../figures/{target}-{profile}.png)"
        )),
        ["value", path, column, decimals, filters @ ..] => {
            let parts: Vec<&str> = path.split('/').collect();
            let [target, profile, table] = parts.as_slice() else {
                bail!("`value` wants TARGET/PROFILE/TABLE, got {path}");
            };
            let t = r.table(target, profile, table)?;
            let f: Vec<(&str, &str)> = filters
                .iter()
                .map(|kv| {
                    kv.split_once('=')
                        .ok_or_else(|| anyhow!("filter {kv} is not KEY=VALUE"))
                })
                .collect::<Result<_>>()?;
            let rows = t.rows(&f)?;
            let [row] = rows.as_slice() else {
                bail!("{path} {filters:?}: {} rows match, need exactly one", rows.len());
            };
            let d: usize = decimals
                .parse()
                .map_err(|_| anyhow!("decimals `{decimals}` is not an integer"))?;
            Ok(t.f(column, *row)?.map_or("—".into(), |v| format!("{v:.d$}")))
        }
        _ => bail!("unknown placeholder (allowed: claims P | figure T P | value T/P/TABLE COLUMN DECIMALS K=V…)"),
    }
}

/// Regenerate every `paper/src/*.md` into `out` (normally `paper/`).
pub fn run(repo: &Path, results: &Path, out: &Path) -> Result<Vec<PathBuf>> {
    let src = repo.join("paper").join("src");
    let r = Results::new(results);
    let mut written = Vec::new();
    let mut files: Vec<PathBuf> = std::fs::read_dir(&src)
        .map_err(|e| anyhow!("reading {}: {e}", src.display()))?
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    files.sort();
    for f in files {
        let text = std::fs::read_to_string(&f)?;
        let body = Context::with_context(render(&text, &r), || format!("{}", f.display()))?;
        let name = f.file_name().expect("a file");
        let header = format!(
            "<!-- Generated by `cargo xtask paper` from paper/src/{}; edit that file, not this one. -->\n\n",
            name.to_string_lossy()
        );
        let dest = out.join(name);
        crate::cache::write_atomic(&dest, format!("{header}{body}").as_bytes())?;
        written.push(dest);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn repo() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
    }

    /// Copy every default-profile table of `results/` with every float replaced by
    /// `sentinel`.
    fn sentinel_results(to: &Path, sentinel: f64) {
        let from = repo().join("results");
        for target in std::fs::read_dir(&from).unwrap().flatten() {
            let dir = target.path().join("default");
            if !dir.is_dir() {
                continue;
            }
            let dest = to.join(target.file_name()).join("default");
            std::fs::create_dir_all(&dest).unwrap();
            for f in std::fs::read_dir(&dir).unwrap().flatten() {
                let p = f.path();
                if p.extension().is_none_or(|e| e != "parquet") {
                    continue;
                }
                let name = p.file_stem().unwrap().to_string_lossy().into_owned();
                let mut df = read_table(&dir, &name).unwrap();
                // Counts too; the columns rows are found by stay.
                let keys = ["delay", "seed", "trial", "search", "episode", "round", "reservoir_size"];
                let columns: Vec<(String, DataType)> = df
                    .columns()
                    .iter()
                    .map(|c| (c.name().to_string(), c.dtype().clone()))
                    .collect();
                let n = df.height();
                for (name, dtype) in columns {
                    if dtype == DataType::Float64 {
                        df.with_column(Column::new(name.into(), vec![sentinel; n])).unwrap();
                    } else if dtype.is_integer() && !keys.contains(&name.as_str()) {
                        df.with_column(Column::new(name.into(), vec![7i64; n])).unwrap();
                    }
                }
                crate::aggregate::write(&dest, &name, &mut df).unwrap();
            }
        }
    }

    #[test]
    fn every_ours_cell_of_the_claims_table_follows_the_results() {
        let real = claims(&Results::new(&repo().join("results")), "default").unwrap();
        let tmp = std::env::temp_dir().join(format!("xtask-paper-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&tmp);
        sentinel_results(&tmp, 95.5);
        let fake = claims(&Results::new(&tmp), "default").unwrap();
        assert_eq!(real.len(), fake.len());
        for (a, b) in real.iter().zip(&fake) {
            assert_ne!(
                a.ours, b.ours,
                "`{}`: its value does not come from the results",
                a.claim
            );
        }
        std::fs::remove_dir_all(&tmp).ok();
    }

    #[test]
    fn the_committed_paper_is_what_the_generator_writes() {
        let tmp = std::env::temp_dir().join(format!("xtask-paper-out-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&tmp);
        std::fs::create_dir_all(&tmp).unwrap();
        let written = run(&repo(), &repo().join("results"), &tmp).unwrap();
        assert!(!written.is_empty());
        for f in written {
            let committed = repo().join("paper").join(f.file_name().unwrap());
            assert_eq!(
                std::fs::read_to_string(&f).unwrap(),
                std::fs::read_to_string(&committed).unwrap_or_default(),
                "{} is stale: run `cargo xtask paper`",
                committed.display()
            );
        }
        std::fs::remove_dir_all(&tmp).ok();
    }

    #[test]
    fn placeholders_expand_or_fail_with_a_clear_message() {
        let r = Results::new(&repo().join("results"));
        let v = render("{{value fig5.7/default/upper_bound reachable_pct 0 delay=10}}", &r).unwrap();
        assert_eq!(v, "43");
        let e = format!(
            "{:#}",
            render("{{value fig5.7/default/upper_bound reachable_pct 0}}", &r).unwrap_err()
        );
        assert!(e.contains("rows match, need exactly one"), "{e}");
        let e = format!("{:#}", render("{{nonsense}}", &r).unwrap_err());
        assert!(e.contains("unknown placeholder"), "{e}");
    }
}
