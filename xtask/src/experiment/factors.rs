//! One factor at a time (`[factor.<name>]` tables in an experiment file): every
//! learner also runs as `<learner>+<name>`, with the factor's keys merged over its own
//! and on its seeds, so that each member differs from its learner by that factor
//! alone. This is how the sensitivity study (issue 18) declares its readings; the
//! paired differences are computed after the runs (`crate::stats::sensitivity`).

use std::fmt::Display;

use anyhow::{Result, bail};
use toml::{Table, Value};

use super::cells::merge;

/// One expanded member: the learner it varies and the factor it varies by.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FactorMember {
    /// `<learner>+<factor>`.
    pub member: String,
    /// The learner as declared (the literal reading it is compared with).
    pub learner: String,
    /// The factor's name.
    pub factor: String,
}

/// (name, declared keys, line) of each learner, in declaration order.
type Learners = Vec<(String, Table, usize)>;

/// Add every learner's factor members after it. `factors` maps each factor's name to
/// the run-config keys it sets.
pub(super) fn expand(
    file: &impl Display,
    learners: Learners,
    factors: &Table,
    has_grid: bool,
) -> Result<(Learners, Vec<FactorMember>)> {
    if factors.is_empty() {
        return Ok((learners, Vec::new()));
    }
    if has_grid {
        bail!("{file}: [factor.*] and a learner's `grid` cannot be combined (declare them in separate experiments)");
    }
    for (name, v) in factors {
        if !name
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
            || name.is_empty()
        {
            bail!("{file}: factor `{name}`: a factor's name uses lower-case letters, digits and `-` only");
        }
        let Value::Table(t) = v else {
            bail!("{file}: [factor.{name}] must be a table of run-config keys, got {v}");
        };
        if t.is_empty() {
            bail!("{file}: [factor.{name}] sets nothing");
        }
        if t.contains_key("seeds_of") || t.contains_key("name") {
            bail!("{file}: [factor.{name}] may not set `name` or `seeds_of` (a member runs on its learner's seeds)");
        }
    }
    let mut out = Vec::with_capacity(learners.len() * (factors.len() + 1));
    let mut members = Vec::new();
    for (name, table, line) in learners {
        let owner = match table.get("seeds_of") {
            Some(Value::String(s)) => s.clone(),
            _ => name.clone(),
        };
        let mut expanded = vec![(name.clone(), table.clone(), line)];
        for (factor, keys) in factors {
            let Value::Table(keys) = keys else {
                unreachable!("checked above")
            };
            let member = format!("{name}+{factor}");
            let mut t = table.clone();
            merge(&mut t, keys);
            t.insert("seeds_of".into(), Value::String(owner.clone()));
            expanded.push((member.clone(), t, line));
            members.push(FactorMember {
                member,
                learner: name.clone(),
                factor: factor.clone(),
            });
        }
        out.extend(expanded);
    }
    Ok((out, members))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(text: &str) -> Table {
        toml::from_str(text).unwrap()
    }

    #[test]
    fn every_learner_gains_one_member_per_factor_on_its_own_seeds() {
        let learners = vec![
            ("a".to_string(), table("epsilon = 0.0\nreadout = { kind = \"mlp\" }"), 3),
            ("b".to_string(), table("seeds_of = \"a\""), 7),
        ];
        let factors = table("[eps]\nepsilon = 0.1\n[scaled]\nreadout = { autoscale = true }\n");
        let (out, members) = expand(&"f.toml", learners, &factors, false).unwrap();
        let names: Vec<&str> = out.iter().map(|l| l.0.as_str()).collect();
        assert_eq!(names, ["a", "a+eps", "a+scaled", "b", "b+eps", "b+scaled"]);
        assert_eq!(out[1].1["epsilon"].as_float(), Some(0.1));
        assert_eq!(out[1].1["seeds_of"].as_str(), Some("a"));
        // Merged table by table: the readout keeps its kind.
        assert_eq!(out[2].1["readout"]["kind"].as_str(), Some("mlp"));
        assert_eq!(out[2].1["readout"]["autoscale"].as_bool(), Some(true));
        // A learner on another's seeds passes them on.
        assert_eq!(out[4].1["seeds_of"].as_str(), Some("a"));
        assert_eq!(members.len(), 4);
        assert_eq!(
            members[3],
            FactorMember {
                member: "b+scaled".into(),
                learner: "b".into(),
                factor: "scaled".into()
            }
        );
        let bad = expand(&"f.toml", vec![], &table("[Big]\nepsilon = 0.1\n"), false).unwrap_err();
        assert!(bad.to_string().contains("factor `Big`"), "{bad}");
        let grid = expand(&"f.toml", vec![], &factors, true).unwrap_err();
        assert!(grid.to_string().contains("grid"), "{grid}");
    }
}
