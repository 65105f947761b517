//! Read access to the result tables for the write-up: a table under `results/` by
//! target, profile and name, and lookups of its rows by key columns. It knows the
//! tables' layout on disk (through `figures::read_table`), not what any claim means.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use polars::prelude::*;

use crate::figures::read_table;

/// The result tables under one `results/` folder.
pub struct Results {
    dir: PathBuf,
    /// (target, the target whose tables are read in its place): a reading of the
    /// thesis' experiment declared as a target of its own (`second-reading`) stands
    /// in for fig 5.7–5.10, so that the claims are judged under it unchanged.
    instead: Vec<(String, String)>,
}

/// One loaded table with row lookups.
pub struct Tab {
    df: DataFrame,
    what: String,
}

/// The alias of the first page's reading in a placeholder's TARGET.
pub const ANSWER: &str = "answer";

impl Results {
    pub fn new(dir: &Path) -> Results {
        Results {
            dir: dir.to_path_buf(),
            instead: Vec::new(),
        }
    }

    /// The same results with the tables of each of `targets` read from `reading`'s
    /// (which must write every table those targets' claims read).
    pub fn under(&self, reading: &str, targets: &[&str]) -> Results {
        Results {
            dir: self.dir.clone(),
            instead: targets.iter().map(|t| (t.to_string(), reading.to_string())).collect(),
        }
    }

    /// The target whose folder holds `target`'s tables here. `answer` stands for the
    /// reading the first page answers with (`crate::headline::READING`), so that its
    /// sentences follow the declared working reading when that reading's tables land.
    fn source<'a>(&'a self, target: &'a str) -> &'a str {
        let alias = |t: &'a str| if t == ANSWER { crate::headline::READING } else { t };
        let target = alias(target);
        alias(
            self.instead
                .iter()
                .find(|(t, _)| t == target)
                .map_or(target, |(_, r)| r.as_str()),
        )
    }

    /// `results/<target>/<profile>/<name>.parquet` (`answer`: see [`Results::source`]).
    pub fn table(&self, target: &str, profile: &str, name: &str) -> Result<Tab> {
        let target = self.source(target);
        let dir = self.dir.join(target).join(profile);
        Ok(Tab {
            df: read_table(&dir, name)?,
            what: format!("{target}/{profile}/{name}"),
        })
    }

    /// As [`Results::table`], or None where that profile's results have no such table
    /// (tables added since they were aggregated, e.g. `floors`).
    pub fn table_if_any(&self, target: &str, profile: &str, name: &str) -> Result<Option<Tab>> {
        let dir = self.dir.join(self.source(target)).join(profile);
        if !dir.join(format!("{name}.parquet")).exists() {
            return Ok(None);
        }
        self.table(target, profile, name).map(Some)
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

    /// Fails if an alternative of a filter (`delay=1|3|5`) appears in no row of its
    /// column: a placeholder over a table that lacks one of the rows its sentence is
    /// about (a sweep not finished, a renamed learner) must not quietly read the rest.
    pub fn check_alternatives(&self, filter: &[(&str, &str)]) -> Result<()> {
        for (c, v) in filter {
            let mut present = std::collections::BTreeSet::new();
            for i in 0..self.df.height() {
                present.insert(self.text(c, i)?);
            }
            let absent: Vec<&str> = v.split('|').filter(|alt| !present.contains(*alt)).collect();
            if !absent.is_empty() {
                bail!("{}: no row has {c} = {}", self.what, absent.join(" or "));
            }
        }
        Ok(())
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

    /// A finite float (or integer) cell: a sentence never quotes, bounds or
    /// aggregates a null or NaN cell without saying so.
    pub fn finite(&self, col: &str, row: usize) -> Result<f64> {
        match self.f(col, row)? {
            Some(x) if x.is_finite() => Ok(x),
            other => bail!(
                "{}: {col} of row {row} is {}, not a finite number",
                self.what,
                other.map_or("null".to_string(), |x| x.to_string())
            ),
        }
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

    /// Whether the table has column `col` (columns added since it was aggregated
    /// are absent from older results).
    pub fn has(&self, col: &str) -> bool {
        self.df.column(col).is_ok()
    }

    pub fn frame(&self) -> &DataFrame {
        &self.df
    }
}
