//! `[[profile.P.more_seeds]]`: more seeds for some learners at some delays of a
//! profile, where a verdict rests on learners whose outcomes are bimodal. The extra
//! seed indices hash like any other, so a cell's key and seed do not depend on whether
//! it came from the profile's seeds or from an entry here.

use std::fmt::Display;

use anyhow::{Result, bail};
use toml::Spanned;

use super::decl::{MoreSeedsDecl, line_of};

/// One validated entry: `learners` at `delays` run seed indices 0 … `seeds` − 1.
#[derive(Debug, Clone)]
pub(super) struct MoreSeeds {
    pub(super) learners: Vec<String>,
    pub(super) delays: Vec<usize>,
    pub(super) seeds: u64,
}

/// A profile's `more_seeds` entries, validated: each names learners of the profile,
/// delays of the profile, and more seeds than the profile's own.
pub(super) fn more_seeds(
    file: &impl Display,
    text: &str,
    pname: &str,
    declared: Vec<Spanned<MoreSeedsDecl>>,
    learners: &[String],
    delays: &[i64],
    seeds: u64,
) -> Result<Vec<MoreSeeds>> {
    let mut out = Vec::new();
    for m in declared {
        let line = line_of(text, m.span().start);
        let m = m.into_inner();
        let at = format!("{file}:{line}: profile `{pname}`, more_seeds");
        if m.learners.is_empty() || m.delays.is_empty() {
            bail!("{at}: `learners` and `delays` must be non-empty");
        }
        if let Some(l) = m.learners.iter().find(|l| !learners.contains(l)) {
            bail!(
                "{at}: learner `{l}` is not in the profile (its learners: {})",
                learners.join(", ")
            );
        }
        if let Some(d) = m.delays.iter().find(|d| !delays.contains(d)) {
            bail!("{at}: delay {d} is not in the profile (its delays: {delays:?})");
        }
        if m.seeds <= seeds {
            bail!(
                "{at}: seeds = {} adds none (allowed: more than the profile's {seeds})",
                m.seeds
            );
        }
        out.push(MoreSeeds {
            learners: m.learners,
            delays: m.delays.iter().map(|&d| d as usize).collect(),
            seeds: m.seeds,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use crate::experiment::Experiment;

    fn load(tag: &str, more: &str) -> anyhow::Result<Experiment> {
        let dir = std::env::temp_dir().join(format!("xtask-more-seeds-{}-{tag}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("m.toml");
        let text = format!(
            r#"description = "t"
[base]
episodes = 3
[base.plant]
kind = "cartpole"
[[learner]]
name = "a"
memory = {{ kind = "delay_line" }}
readout = {{ kind = "mlp", epochs = 5 }}
[[learner]]
name = "b"
memory = {{ kind = "augmented_state" }}
readout = {{ kind = "mlp", epochs = 5 }}
[profile.full]
delays = [0, 1, 2]
seeds = 2
{more}
[profile.default]
delays = [1]
seeds = 1
[profile.quick]
delays = [1]
seeds = 1
"#
        );
        std::fs::write(&p, text).unwrap();
        Experiment::load(&p)
    }

    #[test]
    fn named_learners_run_more_seeds_at_named_delays_only() {
        let e = load(
            "ok",
            "[[profile.full.more_seeds]]\nlearners = [\"b\"]\ndelays = [0, 2]\nseeds = 5",
        )
        .unwrap();
        let cells = e.cells("full").unwrap();
        let n = |l: &str, d: usize| {
            cells
                .iter()
                .filter(|c| c.identity.learner == l && c.identity.delay == d)
                .count()
        };
        assert_eq!([n("a", 0), n("a", 2), n("b", 0), n("b", 1), n("b", 2)], [2, 2, 5, 2, 5]);
        // The first seeds are the profile's own, unchanged by the entry.
        let plain = load("plain", "").unwrap().cells("full").unwrap();
        for c in &plain {
            assert!(
                cells
                    .iter()
                    .any(|d| d.identity == c.identity && d.config.seed == c.config.seed)
            );
        }
        let seeds: std::collections::BTreeSet<u64> = cells.iter().map(|c| c.config.seed).collect();
        assert_eq!(seeds.len(), cells.len(), "every cell its own seed");
    }

    #[test]
    fn an_entry_that_cannot_mean_what_it_says_is_named_with_its_line() {
        for (tag, more, says) in [
            (
                "learner",
                "learners = [\"c\"]\ndelays = [0]\nseeds = 5",
                "learner `c` is not in the profile",
            ),
            (
                "delay",
                "learners = [\"a\"]\ndelays = [7]\nseeds = 5",
                "delay 7 is not in the profile",
            ),
            (
                "fewer",
                "learners = [\"a\"]\ndelays = [0]\nseeds = 2",
                "adds none (allowed: more than the profile's 2)",
            ),
            ("empty", "learners = []\ndelays = [0]\nseeds = 5", "must be non-empty"),
            ("key", "learners = [\"a\"]\ndelays = [0]\nseed = 5", "unknown field"),
        ] {
            let e = load(tag, &format!("[[profile.full.more_seeds]]\n{more}")).unwrap_err();
            let e = format!("{e:#}");
            assert!(e.contains(says) && e.contains("m.toml:"), "{tag}: {e}");
        }
    }
}
