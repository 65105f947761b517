//! `cargo xtask paper`: regenerate the write-up in `paper/` from its sources in
//! `paper/src/` and the tables in `results/`, so that no result is typed by hand.
//!
//! A source is Markdown with placeholders:
//! - `{{claims PROFILE [TARGET=PROFILE …]}}`: the claims table (spec §8), every "ours"
//!   cell computed by [`claims`] from the result tables of that profile (or, per target,
//!   of the one named), with its verdict and the profile it was read from;
//! - `{{verdict ID PROFILE [TARGET=PROFILE …]}}`: one claim's verdict and rule, for the
//!   section that discusses it;
//! - `{{assert TARGET/PROFILE/TABLE COLUMN OP BOUND KEY=VALUE …}}`: expands to nothing,
//!   but fails the generation when a matching row breaks `COLUMN OP BOUND`; it guards a
//!   sentence that states a result in words ("no run reaches 80 %");
//! - `{{value TARGET/PROFILE/TABLE COLUMN DECIMALS KEY=VALUE …}}`: one number, the
//!   column of the single row matching every KEY=VALUE;
//! - `{{max …}}`, `{{min …}}`: as `value`, the largest or smallest over every matching row;
//! - `{{pivot TARGET/PROFILE/TABLE ROW_KEY COLUMN_KEY VALUE DECIMALS KEY=VALUE …}}`: a
//!   Markdown table of VALUE, one row per ROW_KEY and one column per COLUMN_KEY; VALUE
//!   may be `COL[LOW,HIGH]` (with its interval) or `COL±SD`, and with COLUMN_KEY `-` a
//!   comma-separated list of such columns, side by side;
//! - `{{figure TARGET PROFILE}}`: the figure's PNG, linked.
//!
//! A filter's value may list alternatives, `delay=1|5|10`.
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
                let text = self.text(c, i)?;
                // `a|b|c` matches any of the alternatives.
                if !v.split('|').any(|alt| alt == text) {
                    continue 'row;
                }
            }
            out.push(i);
        }
        Ok(out)
    }

    /// A cell as text (strings as they are, numbers as polars prints them).
    pub fn text(&self, col: &str, row: usize) -> Result<String> {
        let cell =
            Context::with_context(self.df.column(col), || format!("{}: no column {col}", self.what))?.get(row)?;
        Ok(match cell {
            AnyValue::String(s) => s.to_string(),
            AnyValue::StringOwned(s) => s.to_string(),
            other => other.to_string(),
        })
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

    /// `col` in the first row for `delay` (per-delay tables such as `upper_bound`);
    /// None when no row has that delay or the cell is null.
    pub fn at_delay(&self, col: &str, delay: impl std::fmt::Display) -> Result<Option<f64>> {
        match self.rows(&[("delay", &delay.to_string())])?.first() {
            Some(&row) => self.f(col, row),
            None => Ok(None),
        }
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
    /// Short name for `{{verdict ID …}}`.
    pub id: &'static str,
    /// The profile its numbers come from.
    pub profile: String,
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

/// Delays as text, runs of consecutive ones as ranges: `1–5, 10, 20`; `—` for none.
fn delay_list(d: &[i64]) -> String {
    let mut parts: Vec<String> = Vec::new();
    let mut i = 0;
    while i < d.len() {
        let mut j = i;
        while j + 1 < d.len() && d[j + 1] == d[j] + 1 {
            j += 1;
        }
        parts.push(match j - i {
            0 => d[i].to_string(),
            1 => format!("{}, {}", d[i], d[j]),
            _ => format!("{}–{}", d[i], d[j]),
        });
        i = j + 1;
    }
    if parts.is_empty() {
        "—".into()
    } else {
        parts.join(", ")
    }
}

fn range(v: &[(i64, f64)]) -> String {
    let lo = v.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let hi = v.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    format!("{}–{}", pct(lo), pct(hi))
}

/// Which profile's tables each target is read from: a default and per-target
/// exceptions, written `default fig5.7=full fig5.8=full` in a placeholder.
#[derive(Debug, Clone)]
pub struct Profiles {
    default: String,
    by_target: Vec<(String, String)>,
}

impl Profiles {
    /// Every target from one profile.
    #[cfg(test)]
    pub fn all(profile: &str) -> Profiles {
        Profiles {
            default: profile.to_string(),
            by_target: Vec::new(),
        }
    }

    /// Parse `DEFAULT [TARGET=PROFILE …]`.
    pub fn parse(words: &[&str]) -> Result<Profiles> {
        let [default, rest @ ..] = words else {
            bail!("wants a profile, then TARGET=PROFILE exceptions, e.g. `default fig5.7=full`");
        };
        if default.contains('=') {
            bail!("the first word must be the default profile, not `{default}`");
        }
        let mut by_target = Vec::new();
        for w in rest {
            let (t, p) = w
                .split_once('=')
                .ok_or_else(|| anyhow!("`{w}` is not TARGET=PROFILE"))?;
            by_target.push((t.to_string(), p.to_string()));
        }
        Ok(Profiles {
            default: default.to_string(),
            by_target,
        })
    }

    /// The profile `target` is read from.
    pub fn of(&self, target: &str) -> &str {
        self.by_target
            .iter()
            .find(|(t, _)| t == target)
            .map_or(self.default.as_str(), |(_, p)| p.as_str())
    }
}

/// Every claim of spec §8 measured on the tables `p` names.
pub fn claims(r: &Results, p: &Profiles) -> Result<Vec<Claim>> {
    let mut out = Vec::new();
    let max = r.table("fig5.7", p.of("fig5.7"), "max_goal_reach")?;
    let ceiling = r.table("fig5.7", p.of("fig5.7"), "upper_bound")?;
    let esfq = max.by_delay("esfq", "max_over_seeds")?;
    // The thesis ran ESFQ with the reservoir SMAC found per delay; ours runs the spec's
    // defaults, the search's incumbents and two variants, and the claim is judged on
    // the best of them.
    const ESFQ_VARIANTS: [&str; 4] = ["esfq", "esfq-searched", "esfq-washout-1", "esfq-action-feedback"];
    let searched = max.by_delay("esfq-searched", "max_over_seeds")?;
    let mut variants: Vec<(i64, f64)> = Vec::new();
    for v in ESFQ_VARIANTS {
        variants.extend(max.by_delay(v, "max_over_seeds")?);
    }
    let nfq = max.by_delay("nfq-delay-line", "max_over_seeds")?;
    let delays: Vec<i64> = esfq.iter().map(|p| p.0).collect();
    let below90: Vec<i64> = delays
        .iter()
        .copied()
        .filter(|&d| !ceiling_allows(&ceiling, d, 90.0))
        .collect();
    let oracle90: Vec<i64> = delays
        .iter()
        .copied()
        .filter(|&d| {
            ceiling
                .at_delay("oracle_beam_pct", d)
                .is_ok_and(|o| o.is_some_and(|o| o >= 90.0))
        })
        .collect();
    let best_esfq = variants.iter().map(|p| p.1).fold(0.0, f64::max);
    // How high a typical run gets, not only the luckiest: the upper end of the
    // bootstrap interval of the mean best test over seeds, over every ESFQ variant.
    // fig 5.8's tables aggregate the same cells as fig 5.7's, so the profile of the
    // claim (fig 5.7's) is the one they are read from.
    let means = r.table("fig5.8", p.of("fig5.7"), "bootstrap_means")?;
    let mut mean_high: f64 = 0.0;
    for v in ESFQ_VARIANTS {
        mean_high = means
            .by_delay(v, "ci95_high")?
            .iter()
            .map(|p| p.1)
            .fold(mean_high, f64::max);
    }
    out.push(Claim {
        id: "fig5.7-esfq",
        profile: p.of("fig5.7").to_string(),
        section: "Fig 5.7",
        claim: "ESFQ's best run reaches the goal from > 90 % of the test starts at every delay 1–30",
        thesis: "> 90 % at every delay",
        ours: format!(
            "ESFQ {} (searched reservoirs {}; best of all four ESFQ variants {}) over d = {}; the 95 % bootstrap interval of the variants' mean over seeds ends at or below {mean_high:.1} % at every delay; ceiling below 90 % from d = {}",
            range(&esfq),
            range(&searched),
            pct(best_esfq),
            delay_list(&delays),
            below90.first().map_or("—".to_string(), |d| d.to_string())
        ),
        verdict: if best_esfq > 90.0 {
            Verdict::Partly
        } else {
            Verdict::NotReproduced
        },
        why: format!(
            "partly if the best run of any ESFQ variant exceeds 90 % at some delay, else not reproduced; \
             at d ≥ {} no controller can exceed 90 % (starts lost during the delay); \
             a model-based oracle reaches ≥ 90 % at d = {}",
            below90.first().map_or("—".to_string(), |d| d.to_string()),
            delay_list(&oracle90)
        ),
    });
    let nfq_low: Vec<(i64, f64)> = nfq.iter().copied().filter(|p| p.0 <= 10).collect();
    // "Holds" can only be asked where the ceiling leaves 80 % of the starts to win.
    let nfq_testable: Vec<(i64, f64)> = nfq_low
        .iter()
        .copied()
        .filter(|p| ceiling_allows(&ceiling, p.0, 80.0))
        .collect();
    let nfq_high: Vec<(i64, f64)> = nfq.iter().copied().filter(|p| p.0 > 10).collect();
    out.push(Claim {
        id: "fig5.7-nfq",
        profile: p.of("fig5.7").to_string(),
        section: "Fig 5.7",
        claim: "delay-line NFQ holds up to delay 10, then falls to about 40 %",
        thesis: "high up to d = 10, ≈ 40 % beyond",
        ours: format!(
            "{} at d ≤ 10 ({} at the d = {} whose ceiling is ≥ 80 %), {} at d > 10",
            if nfq_low.is_empty() {
                "—".into()
            } else {
                range(&nfq_low)
            },
            if nfq_testable.is_empty() {
                "—".into()
            } else {
                range(&nfq_testable)
            },
            delay_list(&nfq_testable.iter().map(|p| p.0).collect::<Vec<_>>()),
            if nfq_high.is_empty() {
                "—".into()
            } else {
                range(&nfq_high)
            }
        ),
        verdict: if nfq_testable.is_empty() {
            Verdict::NotTestable
        } else if nfq_testable.iter().all(|p| p.1 >= 80.0) {
            Verdict::Partly
        } else {
            Verdict::NotReproduced
        },
        why: "at the delays d ≤ 10 whose ceiling is ≥ 80 %: partly if NFQ's best run is ≥ 80 % at each (the fall beyond d = 10 is below the ceiling anyway), else not reproduced".into(),
    });
    // Only delays where the ceiling leaves at least 10 % of the starts to win count:
    // elsewhere both means sit at 0–1 % and an interval off 0 is noise (with 30
    // delays and 95 % intervals, one or two land off 0 by chance alone).
    let diffs = r.table("fig5.8", p.of("fig5.8"), "bootstrap_differences")?;
    let bound58 = r.table("fig5.7", p.of("fig5.8"), "upper_bound")?;
    // Per ESFQ learner: at the delays whose ceiling is ≥ 10 %, how often the interval
    // of its difference to NFQ lies above 0, below 0, or around it.
    let tally = |learner: &str| -> Result<(usize, usize, usize, Vec<i64>)> {
        let (mut better, mut worse, mut open) = (0, 0, 0);
        let mut better_at: Vec<i64> = Vec::new();
        for row in diffs.rows(&[("learner", learner)])? {
            let d = diffs.text("delay", row)?;
            let Some(ceiling) = bound58.at_delay("reachable_pct", &d)? else {
                bail!("fig5.7 upper_bound: no reachable_pct for delay {d}");
            };
            if ceiling < 10.0 {
                continue;
            }
            let (lo, hi) = (
                diffs.f("ci95_low", row)?.unwrap_or(0.0),
                diffs.f("ci95_high", row)?.unwrap_or(0.0),
            );
            if lo > 0.0 {
                better += 1;
                better_at.push(d.parse().unwrap_or(0));
            } else if hi < 0.0 {
                worse += 1;
            } else {
                open += 1;
            }
        }
        Ok((better, worse, open, better_at))
    };
    let seeds = r.table("fig5.8", p.of("fig5.8"), "bootstrap_means")?;
    let n_seeds = seeds
        .rows(&[("learner", "esfq")])?
        .first()
        .map_or(Ok(None), |&i| seeds.f("seeds", i))?;
    let rule = |(better, worse, open, _): &(usize, usize, usize, Vec<i64>)| {
        if better + worse + open > 0 && *better == better + worse + open {
            Verdict::Confirmed
        } else if better > worse {
            Verdict::Partly
        } else {
            Verdict::NotReproduced
        }
    };
    // The thesis' ESFQ was tuned by its search: the searched reservoirs count as much
    // as the defaults, and the verdict is the better of the two.
    let (plain, tuned) = (tally("esfq")?, tally("esfq-searched")?);
    let verdict58 = [rule(&plain), rule(&tuned)]
        .into_iter()
        .min_by_key(|v| match v {
            Verdict::Confirmed => 0,
            Verdict::Partly => 1,
            _ => 2,
        })
        .unwrap_or(Verdict::NotReproduced);
    let describe = |name: &str, (better, worse, open, at): &(usize, usize, usize, Vec<i64>)| {
        format!(
            "{name}: above 0 at {better} (d = {}), below 0 at {worse}, containing 0 at {open}",
            delay_list(at)
        )
    };
    out.push(Claim {
        id: "fig5.8",
        profile: p.of("fig5.8").to_string(),
        section: "Fig 5.8",
        claim: "ESFQ's mean over seeds stays high and above delay-line NFQ's, which decays with delay",
        thesis: "ESFQ high and tight; NFQ decays",
        ours: format!(
            "ESFQ − NFQ, 95 % bootstrap interval over {} seeds, at the {} delays whose ceiling is ≥ 10 %: {}; {}",
            n_seeds.map_or("?".into(), |s| format!("{s:.0}")),
            plain.0 + plain.1 + plain.2,
            describe("defaults", &plain),
            describe("searched reservoirs", &tuned),
        ),
        verdict: verdict58,
        why: "from the intervals of the difference at delays with a ceiling ≥ 10 %, for the defaults and the searched reservoirs, the better of the two: confirmed if above 0 at all, partly if above 0 at more than below".into(),
    });
    let to80 = r.table("fig5.10", p.of("fig5.10"), "episodes_to_80")?;
    let bound = r.table("fig5.7", p.of("fig5.10"), "upper_bound")?;
    // Runs at the delays `keep` accepts: (reached 80 %, all).
    let reached = |learner: &str, keep: &dyn Fn(i64) -> bool| -> Result<(f64, f64)> {
        let (mut hit, mut all) = (0.0, 0.0);
        for row in to80.rows(&[("learner", learner)])? {
            if keep(to80.f("delay", row)?.unwrap_or(0.0) as i64) {
                hit += to80.f("seeds_reached", row)?.unwrap_or(0.0);
                all += to80.f("seeds", row)?.unwrap_or(0.0);
            }
        }
        Ok((hit, all))
    };
    // Only where the ceiling leaves 80 % of the starts to win can a run reach 80 %.
    let (eh, ea) = reached("esfq", &|d| ceiling_allows(&bound, d, 80.0))?;
    let (_, all_esfq) = reached("esfq", &|_| true)?;
    out.push(Claim {
        id: "fig5.10-esfq",
        profile: p.of("fig5.10").to_string(),
        section: "Fig 5.10",
        claim: "ESFQ needs about 100 episodes on average to reach 80 %",
        thesis: "≈ 100 episodes",
        ours: format!(
            "{eh:.0} of the {ea:.0} ESFQ runs at delays whose ceiling is ≥ 80 % reach 80 % within 120 episodes ({all_esfq:.0} runs in all)"
        ),
        verdict: if ea == 0.0 {
            Verdict::NotTestable
        } else if eh == 0.0 {
            Verdict::NotReproduced
        } else {
            Verdict::Partly
        },
        why: "over the delays whose ceiling is ≥ 80 %: not reproduced if no ESFQ run reaches 80 % within 120 episodes, else partly".into(),
    });
    let (nh, na) = reached("nfq-delay-line", &|d| d > 15)?;
    // Above d = 15 the ceiling may already forbid 80 % to every controller; then the
    // claim says nothing about NFQ.
    let mut ceiling_above15: f64 = 0.0;
    for row in 0..bound.frame().height() {
        if bound.f("delay", row)?.unwrap_or(0.0) > 15.0 {
            ceiling_above15 = ceiling_above15.max(bound.f("reachable_pct", row)?.unwrap_or(0.0));
        }
    }
    out.push(Claim {
        id: "fig5.10-nfq",
        profile: p.of("fig5.10").to_string(),
        section: "Fig 5.10",
        claim: "delay-line NFQ never reaches 80 % for most delays above 15",
        thesis: "never, for most d > 15",
        ours: format!(
            "{nh:.0} of {na:.0} NFQ runs at d > 15 reach 80 %; ceiling there ≤ {}",
            pct(ceiling_above15)
        ),
        verdict: if na == 0.0 || ceiling_above15 < 80.0 {
            Verdict::NotTestable
        } else if nh == 0.0 {
            Verdict::Confirmed
        } else {
            Verdict::Partly
        },
        why: "not testable where the ceiling at d > 15 is below 80 % (no controller could); else confirmed if no NFQ run reaches 80 %".into(),
    });
    let mc = r.table("fig5.11", p.of("fig5.11"), "per_seed")?;
    let mut best_mc: f64 = 0.0;
    let mut first80: Vec<f64> = Vec::new();
    for row in 0..mc.frame().height() {
        best_mc = best_mc.max(mc.f("max_goal_reach_pct", row)?.unwrap_or(0.0));
        if let Some(e) = mc.f("first_episode_80", row)? {
            first80.push(e);
        }
    }
    out.push(Claim {
        id: "fig5.11",
        profile: p.of("fig5.11").to_string(),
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
    // Fig 5.11's single test run: the final policy's run from the first test start,
    // one per seed, and how it ended.
    let ends = r.table("fig5.11", p.of("fig5.11"), "trace_ends")?;
    let runs = ends.frame().height();
    let mut to_goal: Vec<f64> = Vec::new();
    for row in ends.rows(&[("end", "goal")])? {
        to_goal.push(ends.f("cycles", row)?.unwrap_or(f64::NAN));
    }
    out.push(Claim {
        id: "fig5.11-trace",
        profile: p.of("fig5.11").to_string(),
        section: "§5.5.1, Fig 5.11",
        claim: "one test run reached the goal in 290 cycles",
        thesis: "290 of the 300 cycles",
        ours: format!(
            "the final policy's run from the first test start reaches the goal in {} of {runs} seeds{}",
            to_goal.len(),
            match (
                to_goal.iter().copied().reduce(f64::min),
                to_goal.iter().copied().reduce(f64::max)
            ) {
                (Some(lo), Some(hi)) => format!(", after {lo:.0}–{hi:.0} cycles"),
                _ => String::new(),
            }
        ),
        verdict: if to_goal.is_empty() {
            Verdict::NotReproduced
        } else if 2 * to_goal.len() > runs {
            Verdict::Confirmed
        } else {
            Verdict::Partly
        },
        why: "a run counts if it ends in the goal (not past the left end, not at the cycle limit): confirmed if most seeds' traced runs do, partly if some".into(),
    });
    let rp = r.table("ridge-pendulum", p.of("ridge-pendulum"), "max_goal_reach")?;
    let ridge = rp.by_delay("esfq-ridge", "max_over_seeds")?;
    let mlp = rp.by_delay("esfq", "max_over_seeds")?;
    let (rb, mb) = (
        ridge.iter().map(|p| p.1).fold(0.0, f64::max),
        mlp.iter().map(|p| p.1).fold(0.0, f64::max),
    );
    out.push(Claim {
        id: "ridge-pendulum",
        profile: p.of("ridge-pendulum").to_string(),
        section: "§5.5.2",
        claim: "a ridge readout fails on the pendulum",
        thesis: "fails (the §5.5 opening; the section survives as a title)",
        ours: format!(
            "ridge best {} vs MLP best {}{}",
            pct(rb),
            pct(mb),
            if mb < 20.0 {
                "; the MLP readout fails as well, so this does not tell the readouts apart"
            } else {
                ""
            }
        ),
        verdict: if rb < 20.0 {
            Verdict::Confirmed
        } else {
            Verdict::NotReproduced
        },
        why: "fails = best ridge run below 20 %".into(),
    });
    let lr = r.table("large-reservoir", p.of("large-reservoir"), "max_goal_reach")?;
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
    let smallest = best_by_n.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
    let at_smallest = best_by_n
        .iter()
        .filter(|p| p.0 == smallest)
        .map(|p| p.1)
        .fold(0.0, f64::max);
    out.push(Claim {
        id: "large-reservoir",
        profile: p.of("large-reservoir").to_string(),
        section: "§5.5.3",
        claim: "a very large reservoir with a linear readout does not rescue ESFQ",
        thesis: "inferred from the title \"Very Large Reservoir\" and the §5.5 opening",
        ours: format!(
            "N = {largest:.0}: best {} (N = {smallest:.0}: {})",
            pct(at_largest),
            pct(at_smallest)
        ),
        verdict: if at_largest < 20.0 {
            Verdict::Confirmed
        } else {
            Verdict::NotReproduced
        },
        why: "rescue = best run ≥ 20 %".into(),
    });
    let e = Evaluations::read(r.table("hpo", p.of("hpo"), "evaluations")?.frame())?;
    let n = e.selected.len();
    let hit = e.columns["max_goal_reach_pct"].iter().filter(|&&m| m >= 80.0).count();
    out.push(Claim {
        id: "fig5.5",
        profile: p.of("hpo").to_string(),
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
    let (agree, of, listed) = fig54_signs(&e);
    out.push(Claim {
        id: "fig5.4",
        profile: p.of("hpo").to_string(),
        section: "§5.3.2, Fig 5.4",
        claim: "among successful configurations: leaking rate and spectral radius weakly inversely correlated, and more (spec §8)",
        thesis: "signs of seven correlations",
        ours: format!(
            "{}: {agree} of {of} signs as stated ({listed})",
            if fallback {
                format!("no successful set ({hit} ≥ 80 %); over the best quarter instead")
            } else {
                format!("over the {hit} successful configurations")
            }
        ),
        verdict: if fallback {
            Verdict::NotTestable
        } else if agree == of {
            Verdict::Confirmed
        } else if 2 * agree >= of {
            Verdict::Partly
        } else {
            Verdict::NotReproduced
        },
        why: "the correlations are defined over configurations that reached 80 %; with such a set: confirmed if all signs hold, partly if at least half; a signed correlation counts from r = ±0.1 in its direction, ≈ 0 means r within ±0.1".into(),
    });
    // Fig 5.6's count: logistic units among the successful configurations.
    let ev = r.table("hpo", p.of("hpo"), "evaluations")?;
    let act: Vec<String> = ev
        .frame()
        .column("activation")?
        .str()?
        .iter()
        .map(|a| a.unwrap_or("").to_string())
        .collect();
    let logistic = |sel: &dyn Fn(usize) -> bool| {
        let n = (0..act.len()).filter(|&i| sel(i)).count();
        let l = (0..act.len()).filter(|&i| sel(i) && act[i] == "logistic").count();
        (l, n)
    };
    let (ls, ns) = logistic(&|i| e.selected[i]);
    let (la, na) = logistic(&|_| true);
    out.push(Claim {
        id: "fig5.6",
        profile: p.of("hpo").to_string(),
        section: "Fig 5.6",
        claim: "logistic units in nearly all successful configurations",
        thesis: "1514 of 1561 (97 %)",
        ours: format!(
            "{ls} of {ns} {} ({}), vs {la} of {na} of all ({})",
            if fallback { "of the best quarter" } else { "successful" },
            pct(100.0 * ls as f64 / ns.max(1) as f64),
            pct(100.0 * la as f64 / na.max(1) as f64)
        ),
        verdict: if fallback {
            Verdict::NotTestable
        } else if ls as f64 >= 0.9 * ns as f64 {
            Verdict::Confirmed
        } else {
            Verdict::NotReproduced
        },
        why: "needs configurations that reached 80 %; confirmed if ≥ 90 % of them are logistic".into(),
    });
    // Fig 5.5's ranges: the share of the selected configurations inside each range the
    // thesis calls typical of successful ones, beside the share among all evaluated
    // configurations (what the search's own sampling puts there).
    let inside = |v: &[f64], lo: f64, hi: f64| {
        100.0 * v.iter().filter(|&&x| (lo..=hi).contains(&x)).count() as f64 / v.len().max(1) as f64
    };
    let share = |col: &str, lo: f64, hi: f64, all: bool| {
        if all {
            inside(&e.columns[col], lo, hi)
        } else {
            inside(&e.picked(col), lo, hi)
        }
    };
    let ranges = [
        ("ρ", "spectral_radius", 0.0001, 0.3),
        ("a", "leaking_rate", 0.0001, 0.9),
        ("W sparsity", "reservoir_sparsity", 0.4, 0.8),
        ("W_in sparsity", "input_sparsity", 0.4, 0.8),
    ]
    .map(|(name, col, lo, hi)| (name, lo, hi, share(col, lo, hi, false), share(col, lo, hi, true)));
    let mostly = ranges.iter().filter(|r| r.3 > 50.0 && r.3 > r.4).count();
    out.push(Claim {
        id: "fig5.5-ranges",
        profile: p.of("hpo").to_string(),
        section: "Fig 5.5",
        claim: "successful configurations: spectral radius mostly in [0.0001, 0.3], leaking rate in [0.0001, 0.9], both sparsities mostly in [0.4, 0.8]",
        thesis: "mostly inside those ranges",
        ours: format!(
            "{}, against all configurations: {}",
            if fallback { "over the best quarter (no successful set)" } else { "over the successful set" },
            ranges
                .iter()
                .map(|(name, lo, hi, sel, all)| format!("{name} in [{lo}, {hi}] {} vs {}", pct(*sel), pct(*all)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        verdict: if fallback {
            Verdict::NotTestable
        } else {
            all_some_none(mostly, ranges.len())
        },
        why: "needs configurations that reached 80 %; with them: a range holds if more than half of them lie in it and more than of all configurations; confirmed if every range holds, partly if some".into(),
    });
    // Fig 5.9: where the ceiling at d = 27 leaves something to learn, compare the mean
    // learning curves after episode 60.
    let curves = r.table("fig5.9", p.of("fig5.9"), "learning_curves")?;
    // A column of a learner's d = 27 curve, averaged over the episodes `from`–`to`.
    let at27 = |learner: &str, column: &str, from: f64, to: f64| -> Result<Option<f64>> {
        let mut v = Vec::new();
        for row in curves.rows(&[("learner", learner), ("delay", "27")])? {
            let ep = curves.f("episode", row)?.unwrap_or(0.0);
            if (from..=to).contains(&ep) {
                v.push(curves.f(column, row)?.unwrap_or(f64::NAN));
            }
        }
        Ok((!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64))
    };
    let late = |learner: &str| at27(learner, "mean_goal_reach_pct", 61.0, 120.0);
    let ceiling27 = r
        .table("fig5.7", p.of("fig5.9"), "upper_bound")?
        .at_delay("reachable_pct", 27)?;
    let (le, ln) = (late("esfq")?, late("nfq-delay-line")?);
    let fmt = |x: Option<f64>| x.map_or("—".to_string(), |x| format!("{x:.1} %"));
    out.push(Claim {
        id: "fig5.9",
        profile: p.of("fig5.9").to_string(),
        section: "Fig 5.9",
        claim: "at delay 27, NFQ leads early; after about 60 episodes ESFQ keeps improving and passes it",
        thesis: "NFQ ahead early, ESFQ ahead later",
        ours: format!(
            "ceiling at d = 27: {}; mean goal reach over episodes 61–120: ESFQ {}, NFQ {}",
            fmt(ceiling27),
            fmt(le),
            fmt(ln)
        ),
        verdict: esfq_above_at27(ceiling27, le, ln),
        why: "not testable if < 10 % of the starts survive the delay; else confirmed if ESFQ's mean over episodes 61–120 is above NFQ's".into(),
    });
    // Fig 5.9's spread: the standard deviation over seeds, averaged over the episodes.
    let spread = |learner: &str| at27(learner, "std_goal_reach_pct", 1.0, f64::INFINITY);
    let (se, sn) = (spread("esfq")?, spread("nfq-delay-line")?);
    let pts = |x: Option<f64>| x.map_or("—".to_string(), |x| format!("{x:.1} points"));
    out.push(Claim {
        id: "fig5.9-spread",
        profile: p.of("fig5.9").to_string(),
        section: "Fig 5.9",
        claim: "at delay 27, ESFQ's spread over seeds is the larger",
        thesis: "ESFQ's standard deviation larger",
        ours: format!(
            "standard deviation over seeds, mean over episodes: ESFQ {}, NFQ {}",
            pts(se),
            pts(sn)
        ),
        verdict: esfq_above_at27(ceiling27, se, sn),
        why: "not testable if < 10 % of the starts survive the delay; else confirmed if ESFQ's mean standard deviation is the larger".into(),
    });
    // The central claim again, from near-upright starts where the oracle shows it possible.
    let narrow = r.table("narrow-starts", p.of("narrow-starts"), "max_goal_reach")?;
    let ne = narrow.by_delay("esfq", "max_over_seeds")?;
    // With the thesis' washout of 10, `esfq` gets few patterns from short episodes;
    // the verdict takes, per delay, the best of the ESFQ variants run here.
    let mut nb: Vec<(i64, f64)> = ne.clone();
    for v in ["esfq-washout-1", "esfq-action-feedback"] {
        for (d, x) in narrow.by_delay(v, "max_over_seeds")? {
            match nb.iter_mut().find(|p| p.0 == d) {
                Some(p) => p.1 = p.1.max(x),
                None => nb.push((d, x)),
            }
        }
    }
    let nu = r.table("narrow-starts", p.of("narrow-starts"), "upper_bound")?;
    let (mut oracle_min, mut oracle_max) = (f64::INFINITY, f64::NEG_INFINITY);
    for row in 0..nu.frame().height() {
        let v = nu.f("oracle_beam_pct", row)?.unwrap_or(f64::NAN);
        oracle_min = oracle_min.min(v);
        oracle_max = oracle_max.max(v);
    }
    out.push(Claim {
        id: "fig5.7-narrow",
        profile: p.of("narrow-starts").to_string(),
        section: "Fig 5.7, near-upright starts (ours)",
        claim: "the same claim where it is physically possible: θ₀ ~ U[−0.003, 0.003] rad",
        thesis: "> 90 % at every delay",
        ours: format!(
            "ESFQ (`esfq`) {}, best of the ESFQ variants {} over d = {}; the beam oracle reaches {}–{}",
            range(&ne),
            range(&nb),
            delay_list(&nb.iter().map(|p| p.0).collect::<Vec<_>>()),
            pct(oracle_min),
            pct(oracle_max)
        ),
        verdict: all_some_none(nb.iter().filter(|p| p.1 > 90.0).count(), nb.len()),
        why: "confirmed if the best run of an ESFQ variant is > 90 % at every delay, partly if at some".into(),
    });
    Ok(out)
}

/// Whether at delay `d` at least `pct` % of the test starts survive the delay (the
/// `reachable_pct` of an `upper_bound` table): only there can a learner reach `pct`.
fn ceiling_allows(bound: &Tab, d: i64, pct: f64) -> bool {
    bound
        .at_delay("reachable_pct", d)
        .is_ok_and(|c| c.is_some_and(|c| c >= pct))
}

/// The verdict of a claim made of `of` parts of which `held` hold: all, some, none.
fn all_some_none(held: usize, of: usize) -> Verdict {
    if of > 0 && held == of {
        Verdict::Confirmed
    } else if held > 0 {
        Verdict::Partly
    } else {
        Verdict::NotReproduced
    }
}

/// Fig 5.9's rule: not testable where fewer than 10 % of the starts survive the 27
/// cycles of delay, else whether ESFQ's figure is above NFQ's.
fn esfq_above_at27(ceiling: Option<f64>, esfq: Option<f64>, nfq: Option<f64>) -> Verdict {
    match (ceiling, esfq, nfq) {
        (Some(c), _, _) if c < 10.0 => Verdict::NotTestable,
        (_, Some(a), Some(b)) if a > b => Verdict::Confirmed,
        _ => Verdict::NotReproduced,
    }
}

/// Fig 5.4's seven statements (spec §8) about Pearson correlations over the selected
/// configurations: (pair, expected sign: −1 or +1, holding from |r| ≥ 0.1 in that
/// direction, or 0 for "about zero", |r| < 0.1).
const FIG54_SIGNS: [(&str, &str, &str, i8); 7] = [
    ("leaking_rate", "spectral_radius", "a–ρ", -1),
    ("input_sparsity", "reservoir_sparsity", "W_in–W sparsity", 1),
    ("delay", "spectral_radius", "d–ρ", -1),
    ("delay", "leaking_rate", "d–a", -1),
    ("delay", "input_sparsity", "d–W_in sparsity", -1),
    ("delay", "size", "d–N", 0),
    ("size", "spectral_radius", "N–ρ", 1),
];

/// How many of fig 5.4's statements hold over `e`'s selected configurations, of how
/// many, and each correlation as `a–ρ −0.12 ✓`.
fn fig54_signs(e: &crate::figures::search::Evaluations) -> (usize, usize, String) {
    let mut agree = 0;
    let mut listed = Vec::new();
    for (a, b, label, sign) in FIG54_SIGNS {
        let r = crate::figures::search::pearson(&e.picked(a), &e.picked(b));
        // "Weakly correlated" still means distinguishable from zero: a signed statement
        // holds from |r| ≥ 0.1 in its direction, the bound below which one counts as ≈ 0.
        let holds = match sign {
            0 => r.abs() < 0.1,
            s => r * f64::from(s) >= 0.1,
        };
        agree += usize::from(holds);
        listed.push(format!("{label} {r:.2}{}", if holds { " ✓" } else { " ✗" }));
    }
    (agree, FIG54_SIGNS.len(), listed.join(", "))
}

/// The claims table in Markdown.
pub fn claims_table(r: &Results, p: &Profiles) -> Result<String> {
    let mut s =
        "| where | claim | thesis | ours | profile | verdict | rule |\n|---|---|---|---|---|---|---|\n".to_string();
    for c in claims(r, p)? {
        s.push_str(&format!(
            "| {} | {} | {} | {} | `{}` | {} | {} |\n",
            c.section,
            c.claim,
            c.thesis,
            c.ours,
            c.profile,
            c.verdict.text(),
            c.why
        ));
    }
    Ok(s)
}

/// One claim's verdict, for the section that discusses it.
fn verdict(r: &Results, id: &str, p: &Profiles) -> Result<String> {
    let all = claims(r, p)?;
    let ids: Vec<&str> = all.iter().map(|c| c.id).collect();
    let c = all
        .into_iter()
        .find(|c| c.id == id)
        .ok_or_else(|| anyhow!("no claim `{id}` (claims: {})", ids.join(", ")))?;
    Ok(format!(
        "**Verdict: {}.** {} (profile `{}`; rule: {}.)",
        c.verdict.text(),
        c.ours,
        c.profile,
        c.why
    ))
}

/// `{{assert …}}`: a sentence of prose states a fact about the results in words; the
/// assertion makes `cargo xtask paper` fail, naming it, once the results stop saying it.
fn assert_rows(r: &Results, path: &str, column: &str, op: &str, bound: &str, filters: &[&str]) -> Result<String> {
    let (t, rows) = matching(r, path, filters)?;
    let bound: f64 = bound.parse().map_err(|_| anyhow!("bound `{bound}` is not a number"))?;
    let holds = |x: f64| -> Result<bool> {
        Ok(match op {
            "<" => x < bound,
            "<=" => x <= bound,
            ">" => x > bound,
            ">=" => x >= bound,
            "==" => x == bound,
            _ => bail!("comparison `{op}` (allowed: <, <=, >, >=, ==)"),
        })
    };
    for row in rows {
        let x = t.f(column, row)?.unwrap_or(f64::NAN);
        if !holds(x)? {
            bail!(
                "the text around this assertion says every {column} of {path} {filters:?} is {op} {bound}, \
                 but row {row} holds {x}: the results changed, revisit the sentence"
            );
        }
    }
    Ok(String::new())
}

/// `{{pivot …}}`: a Markdown table with one row per value of `row_key` and one column
/// per value of `col_key` (in order of first appearance; numeric row keys in numeric
/// order), holding `value`, or
/// for `value` = `COLUMN[LOW,HIGH]` the value with its interval, `6.5 [6.0, 7.0]`.
fn pivot(
    r: &Results,
    path: &str,
    row_key: &str,
    col_key: &str,
    value: &str,
    decimals: &str,
    filters: &[&str],
) -> Result<String> {
    let (t, rows) = matching(r, path, filters)?;
    let d = parse_decimals(decimals)?;
    // With COLUMN_KEY `-`, VALUE lists the columns themselves: `max,mean±std`.
    let specs: Vec<Spec> = if col_key == "-" {
        split_specs(value).into_iter().map(Spec::parse).collect::<Result<_>>()?
    } else {
        vec![Spec::parse(value)?]
    };
    let (mut keys, mut cols): (Vec<String>, Vec<String>) = (Vec::new(), Vec::new());
    if col_key == "-" {
        cols = specs.iter().map(|s| s.main.to_string()).collect();
    }
    let mut cells = std::collections::BTreeMap::new();
    for &row in &rows {
        let k = t.text(row_key, row)?;
        if !keys.contains(&k) {
            keys.push(k.clone());
        }
        let here: Vec<(String, &Spec)> = if col_key == "-" {
            cols.iter().cloned().zip(&specs).collect()
        } else {
            let c = t.text(col_key, row)?;
            if !cols.contains(&c) {
                cols.push(c.clone());
            }
            vec![(c, &specs[0])]
        };
        for (c, spec) in here {
            let v = spec.render(&t, row, d)?;
            if cells.insert((k.clone(), c.clone()), v).is_some() {
                bail!("{path} {filters:?}: two rows for {row_key} = {k}, {col_key} = {c}");
            }
        }
    }
    // Numeric row keys (delays, sizes) in numeric order.
    if keys.iter().all(|k| k.parse::<f64>().is_ok()) {
        keys.sort_by(|a, b| a.parse::<f64>().unwrap().total_cmp(&b.parse::<f64>().unwrap()));
    }
    let mut out = format!(
        "| {row_key} | {} |\n|---|{}\n",
        cols.join(" | "),
        "---|".repeat(cols.len())
    );
    for k in &keys {
        let line: Vec<&str> = cols
            .iter()
            .map(|c| cells.get(&(k.clone(), c.clone())).map_or("", String::as_str))
            .collect();
        out.push_str(&format!("| {k} | {} |\n", line.join(" | ")));
    }
    Ok(out)
}

/// One pivot cell's content: `COLUMN`, `COLUMN[LOW,HIGH]` (with its interval) or
/// `COLUMN±SPREAD`.
struct Spec<'a> {
    main: &'a str,
    interval: Option<(&'a str, &'a str)>,
    spread: Option<&'a str>,
}

impl<'a> Spec<'a> {
    fn parse(value: &'a str) -> Result<Spec<'a>> {
        if let Some((m, rest)) = value.split_once('[') {
            let bad = || anyhow!("`{value}`: an interval is written COLUMN[LOW,HIGH]");
            let (lo, hi) = rest
                .strip_suffix(']')
                .ok_or_else(bad)?
                .split_once(',')
                .ok_or_else(bad)?;
            return Ok(Spec {
                main: m,
                interval: Some((lo, hi)),
                spread: None,
            });
        }
        if let Some((m, sd)) = value.split_once('±') {
            return Ok(Spec {
                main: m,
                interval: None,
                spread: Some(sd),
            });
        }
        Ok(Spec {
            main: value,
            interval: None,
            spread: None,
        })
    }

    fn render(&self, t: &Tab, row: usize, d: usize) -> Result<String> {
        let num = |col: &str| -> Result<String> { Ok(t.f(col, row)?.map_or("—".into(), |v| format!("{v:.d$}"))) };
        Ok(match (self.interval, self.spread) {
            (Some((lo, hi)), _) => format!("{} [{}, {}]", num(self.main)?, num(lo)?, num(hi)?),
            (None, Some(sd)) => format!("{} ± {}", num(self.main)?, num(sd)?),
            (None, None) => num(self.main)?,
        })
    }
}

/// Split `a,b[c,d],e` at the commas outside brackets.
fn split_specs(value: &str) -> Vec<&str> {
    let (mut out, mut depth, mut start) = (Vec::new(), 0, 0);
    for (i, ch) in value.char_indices() {
        match ch {
            '[' => depth += 1,
            ']' => depth -= 1,
            ',' if depth == 0 => {
                out.push(&value[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(&value[start..]);
    out
}

/// The table at `path` and its rows matching `filters`, at least one.
fn matching(r: &Results, path: &str, filters: &[&str]) -> Result<(Tab, Vec<usize>)> {
    let (target, profile, table) = split_path(path)?;
    let t = r.table(target, profile, table)?;
    let rows = t.rows(&parse_filters(filters)?)?;
    if rows.is_empty() {
        bail!("{path} {filters:?}: no row matches");
    }
    Ok((t, rows))
}

fn parse_decimals(decimals: &str) -> Result<usize> {
    decimals
        .parse()
        .map_err(|_| anyhow!("decimals `{decimals}` is not an integer"))
}

fn split_path(path: &str) -> Result<(&str, &str, &str)> {
    let parts: Vec<&str> = path.split('/').collect();
    let [target, profile, table] = parts.as_slice() else {
        bail!("wants TARGET/PROFILE/TABLE, got {path}");
    };
    Ok((target, profile, table))
}

fn parse_filters<'a>(filters: &[&'a str]) -> Result<Vec<(&'a str, &'a str)>> {
    filters
        .iter()
        .map(|kv| {
            kv.split_once('=')
                .ok_or_else(|| anyhow!("filter {kv} is not KEY=VALUE"))
        })
        .collect()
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
        ["claims", profiles @ ..] => claims_table(r, &Profiles::parse(profiles)?),
        ["verdict", id, profiles @ ..] => verdict(r, id, &Profiles::parse(profiles)?),
        ["assert", path, column, op, bound, filters @ ..] => assert_rows(r, path, column, op, bound, filters),
        [agg @ ("max" | "min"), path, column, decimals, filters @ ..] => {
            let (t, rows) = matching(r, path, filters)?;
            let d = parse_decimals(decimals)?;
            let mut vals = Vec::new();
            for row in rows {
                vals.extend(t.f(column, row)?);
            }
            let v = if *agg == "max" {
                vals.iter().copied().reduce(f64::max)
            } else {
                vals.iter().copied().reduce(f64::min)
            };
            Ok(v.map_or("—".into(), |v| format!("{v:.d$}")))
        }
        ["pivot", path, row_key, col_key, value, decimals, filters @ ..] => {
            pivot(r, path, row_key, col_key, value, decimals, filters)
        }
        ["figure", target, profile] => Ok(format!(
            "![{target}, profile {profile}](../figures/{target}-{profile}.png)"
        )),
        ["value", path, column, decimals, filters @ ..] => {
            let (target, profile, table) = split_path(path)?;
            let t = r.table(target, profile, table)?;
            let f = parse_filters(filters)?;
            let rows = t.rows(&f)?;
            let [row] = rows.as_slice() else {
                bail!("{path} {filters:?}: {} rows match, need exactly one", rows.len());
            };
            let d = parse_decimals(decimals)?;
            Ok(t.f(column, *row)?.map_or("—".into(), |v| format!("{v:.d$}")))
        }
        _ => bail!(
            "unknown placeholder (allowed: claims P [T=P…] | verdict ID P [T=P…] | figure T P | \
             value T/P/TABLE COLUMN DECIMALS K=V… | max/min T/P/TABLE COLUMN DECIMALS K=V… | assert T/P/TABLE COLUMN OP BOUND K=V… | \
             pivot T/P/TABLE ROW_KEY COLUMN_KEY VALUE DECIMALS K=V…)"
        ),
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

    /// Copy the `from_profile` tables of `results/` (of `only` that target, if given)
    /// into `to`, under profile `as_profile`, with every float replaced by `sentinel`.
    fn sentinel_results(to: &Path, sentinel: Option<f64>, only: Option<&str>, from_profile: &str, as_profile: &str) {
        let from = repo().join("results");
        for target in std::fs::read_dir(&from).unwrap().flatten() {
            let dir = target.path().join(from_profile);
            if !dir.is_dir() || only.is_some_and(|o| target.file_name() != o) {
                continue;
            }
            let dest = to.join(target.file_name()).join(as_profile);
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
                for (name, dtype) in columns.into_iter().filter(|_| sentinel.is_some()) {
                    if dtype == DataType::Float64 {
                        df.with_column(Column::new(name.into(), vec![sentinel.unwrap(); n]))
                            .unwrap();
                    } else if dtype.is_integer() && !keys.contains(&name.as_str()) {
                        df.with_column(Column::new(name.into(), vec![7i64; n])).unwrap();
                    }
                }
                crate::aggregate::write(&dest, &name, &mut df).unwrap();
            }
        }
    }

    #[test]
    fn a_per_target_profile_reads_that_profiles_tables_and_says_so() {
        let tmp = std::env::temp_dir().join(format!("xtask-paper-profiles-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&tmp);
        sentinel_results(&tmp, None, None, "default", "default");
        sentinel_results(&tmp, Some(95.5), Some("fig5.8"), "default", "full");
        // fig 5.8's verdict also reads the ceiling, from fig 5.7's tables of its profile.
        sentinel_results(&tmp, None, Some("fig5.7"), "default", "full");
        let r = Results::new(&tmp);
        let plain = claims(&r, &Profiles::all("default")).unwrap();
        let mixed = claims(&r, &Profiles::parse(&["default", "fig5.8=full"]).unwrap()).unwrap();
        for (a, b) in plain.iter().zip(&mixed) {
            if a.id == "fig5.8" {
                assert_ne!(a.ours, b.ours);
                assert_eq!(b.profile, "full");
            } else {
                assert_eq!((&a.ours, a.profile.as_str()), (&b.ours, "default"), "{}", a.id);
            }
        }
        let table = claims_table(&r, &Profiles::parse(&["default", "fig5.8=full"]).unwrap()).unwrap();
        assert!(table.contains("| `full` |") && table.contains("| `default` |"));
        assert!(Profiles::parse(&["fig5.8=full"]).is_err() && Profiles::parse(&["default", "full"]).is_err());
        std::fs::remove_dir_all(&tmp).ok();
    }

    /// For each profile that has results (the paper reads `full`), every "ours" cell
    /// changes when every float of the tables does: none of them is typed in.
    #[test]
    fn every_ours_cell_of_the_claims_table_follows_the_results() {
        for profile in ["default", "full"] {
            let real = claims(&Results::new(&repo().join("results")), &Profiles::all(profile)).unwrap();
            let tmp = std::env::temp_dir().join(format!("xtask-paper-{profile}-{}", std::process::id()));
            let _ = std::fs::remove_dir_all(&tmp);
            sentinel_results(&tmp, Some(95.5), None, profile, profile);
            let fake = claims(&Results::new(&tmp), &Profiles::all(profile)).unwrap();
            assert_eq!(real.len(), fake.len());
            for (a, b) in real.iter().zip(&fake) {
                assert_ne!(
                    a.ours, b.ours,
                    "`{}` ({profile}): its value does not come from the results",
                    a.claim
                );
            }
            std::fs::remove_dir_all(&tmp).ok();
        }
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
    fn delay_lists_fold_runs_into_ranges() {
        assert_eq!(delay_list(&[1, 2, 3, 4, 5, 10, 20, 21]), "1–5, 10, 20, 21");
        assert_eq!(delay_list(&[1, 3, 5]), "1, 3, 5");
        assert_eq!(delay_list(&[]), "—");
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
        // An assertion that holds vanishes; one that fails names the sentence's fact.
        let ok = "{{assert fig5.7/default/upper_bound reachable_pct <= 100}}";
        assert_eq!(render(&format!("a{ok}b"), &r).unwrap(), "ab");
        let e = format!(
            "{:#}",
            render("{{assert fig5.7/default/upper_bound reachable_pct > 50 delay=10}}", &r).unwrap_err()
        );
        assert!(e.contains("revisit the sentence") && e.contains("43"), "{e}");
        let e = format!(
            "{:#}",
            render("{{assert fig5.7/default/upper_bound reachable_pct ~ 5}}", &r).unwrap_err()
        );
        assert!(e.contains("allowed: <"), "{e}");
        // A pivot lays one value out by two keys; alternatives in a filter select rows.
        let t = render(
            "{{pivot fig5.7/default/max_goal_reach delay learner max_over_seeds 0 delay=1|10 learner=esfq|nfq-delay-line}}",
            &r,
        )
        .unwrap();
        let lines: Vec<&str> = t.lines().collect();
        assert_eq!(lines[0], "| delay | esfq | nfq-delay-line |");
        assert_eq!(lines.len(), 4, "{t}");
        assert!(lines[2].starts_with("| 1 | ") && lines[3].starts_with("| 10 | "), "{t}");
        let t = render(
            "{{pivot fig5.8/default/bootstrap_means delay learner mean_max_goal_reach_pct[ci95_low,ci95_high] 1 delay=1 learner=esfq}}",
            &r,
        )
        .unwrap();
        let row = t.lines().nth(2).unwrap();
        assert!(
            row.starts_with("| 1 | ") && row.contains(" [") && row.ends_with("] |"),
            "{t}"
        );
        let m = render(
            "{{max fig5.7/default/upper_bound reachable_pct 0}} {{min fig5.7/default/upper_bound reachable_pct 0}}",
            &r,
        )
        .unwrap();
        assert_eq!(m, "100 1");
        // A verdict is the claims table's, with its profile.
        let v = render("{{verdict fig5.7-esfq default}}", &r).unwrap();
        assert!(v.starts_with("**Verdict: ") && v.contains("profile `default`"), "{v}");
        let e = format!("{:#}", render("{{verdict nope default}}", &r).unwrap_err());
        assert!(e.contains("fig5.7-esfq"), "{e}");
    }
}
