//! `{{pivot …}}`: one value of a result table laid out by two keys as a Markdown
//! table, optionally with its interval or spread. It knows table rows, not claims.

use anyhow::{Result, anyhow, bail};

use super::Results;
use super::tables::Tab;
use super::template::{decimal, matching, parse_decimals};

/// `{{pivot …}}`: a Markdown table with one row per value of `row_key` and one column
/// per value of `col_key` (in order of first appearance; numeric row keys in numeric
/// order), holding `value`, or
/// for `value` = `COLUMN[LOW,HIGH]` the value with its interval, `6.5 [6.0, 7.0]`.
pub(super) fn pivot(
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
        let num = |col: &str| -> Result<String> { Ok(t.f(col, row)?.map_or("—".into(), |v| decimal(v, d))) };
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
