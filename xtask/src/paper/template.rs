//! The template expander: every `{{…}}` placeholder of a `paper/src/*.md` source (see
//! the module above for the list) becomes text read from the result tables, and a
//! `{{assert …}}` fails the generation when a sentence stops being true. It knows the
//! placeholder syntax and table lookups; what a claim means lives in `claims`.

use anyhow::{Context, Result, anyhow, bail};

use super::Results;
use super::claims::{
    Architecture, check_verdict, claims_table, reading_table, reading_verdict, rules_table, verdict, verdict_word,
};
use super::pivot::pivot;
use super::profiles::Profiles;
use super::tables::Tab;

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
            "!=" => x != bound,
            _ => bail!("comparison `{op}` (allowed: <, <=, >, >=, ==, !=)"),
        })
    };
    for row in rows {
        let x = t.finite(column, row)?;
        if !holds(x)? {
            bail!(
                "the text around this assertion says every {column} of {path} {filters:?} is {op} {bound}, \
                 but row {row} holds {x}: the results changed, revisit the sentence"
            );
        }
    }
    Ok(String::new())
}

/// The table at `path` and its rows matching `filters`, at least one, with every
/// alternative of every filter present in the table.
pub(super) fn matching(r: &Results, path: &str, filters: &[&str]) -> Result<(Tab, Vec<usize>)> {
    let (target, profile, table) = split_path(path)?;
    let t = r.table(target, profile, table)?;
    let filters_kv = parse_filters(filters)?;
    t.check_alternatives(&filters_kv)?;
    let rows = t.rows(&filters_kv)?;
    if rows.is_empty() {
        bail!("{path} {filters:?}: no row matches");
    }
    Ok((t, rows))
}

/// `v` to `d` decimals, a tie rounded away from zero on the number's decimal value, not
/// its binary one: one mean summed in two orders (6.549999… in one table, 6.550000…2 in
/// another) prints the same digits in both. The value is first cut to 12 significant
/// digits, which absorbs the last bits a summation order moves.
pub(super) fn decimal(v: f64, d: usize) -> String {
    if !v.is_finite() || d > 15 {
        return format!("{v:.d$}");
    }
    let sci = format!("{:.11e}", v.abs());
    let Some((mantissa, exponent)) = sci.split_once('e') else {
        return format!("{v:.d$}");
    };
    let (Ok(m), Ok(e)) = (mantissa.replace('.', "").parse::<i128>(), exponent.parse::<i32>()) else {
        return format!("{v:.d$}");
    };
    // |v| = m · 10^(e − 11); the digits wanted are round(|v| · 10^d) = round(m · 10^k).
    let k = e - 11 + d as i32;
    let scaled = if k >= 0 {
        match 10i128.checked_pow(k as u32).and_then(|p| m.checked_mul(p)) {
            Some(x) => x,
            None => return format!("{v:.d$}"),
        }
    } else if -k > 30 {
        0
    } else {
        let q = 10i128.pow((-k) as u32);
        (m + q / 2) / q
    };
    let unit = 10i128.pow(d as u32);
    let sign = if v < 0.0 && scaled != 0 { "-" } else { "" };
    if d == 0 {
        format!("{sign}{scaled}")
    } else {
        format!("{sign}{}.{:0d$}", scaled / unit, scaled % unit)
    }
}

pub(super) fn parse_decimals(decimals: &str) -> Result<usize> {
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
        ["claims-rules", profiles @ ..] => rules_table(r, &Profiles::parse(profiles)?),
        ["verdict", id, profiles @ ..] => verdict(r, id, &Profiles::parse(profiles)?),
        ["claims-under", reading, profile] => reading_table(r, reading, profile),
        ["verdict-under", reading, id, profile] => reading_verdict(r, reading, id, profile),
        ["verdict-is", id, profile, word] => check_verdict(r, None, id, profile, word, Architecture::Thesis),
        ["verdict-ext-is", id, profile, word] => check_verdict(r, None, id, profile, word, Architecture::Extensions),
        ["verdict-under-is", reading, id, profile, word] => {
            check_verdict(r, Some(reading), id, profile, word, Architecture::Thesis)
        }
        ["verdict-under-ext-is", reading, id, profile, word] => {
            check_verdict(r, Some(reading), id, profile, word, Architecture::Extensions)
        }
        // The first page's reading: `answer` is the one it answers with
        // (`crate::headline::READING`), `literal` the thesis read literally.
        ["verdict-word", reading, id, profile, arch] => {
            let arch = match *arch {
                "thesis" => Architecture::Thesis,
                "ext" => Architecture::Extensions,
                a => bail!("verdict-word: `{a}` is no architecture (allowed: thesis, ext)"),
            };
            let reading = match *reading {
                "literal" => None,
                super::tables::ANSWER => Some(crate::headline::READING),
                other => Some(other),
            };
            verdict_word(r, reading, id, profile, arch)
        }
        ["headline-reading"] => Ok(crate::headline::READING.replace('-', " ")),
        ["assert", path, column, op, bound, filters @ ..] => assert_rows(r, path, column, op, bound, filters),
        [agg @ ("max" | "min" | "mean"), path, column, decimals, filters @ ..] => {
            let (t, rows) = matching(r, path, filters)?;
            let d = parse_decimals(decimals)?;
            let mut vals = Vec::new();
            for row in rows {
                vals.push(t.finite(column, row)?);
            }
            // `matching` returns at least one row.
            let v = match *agg {
                "max" => vals.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                "min" => vals.iter().copied().fold(f64::INFINITY, f64::min),
                // In row order, so the same tables give the same digits.
                _ => vals.iter().sum::<f64>() / vals.len() as f64,
            };
            Ok(decimal(v, d))
        }
        ["pivot", path, row_key, col_key, value, decimals, filters @ ..] => {
            pivot(r, path, row_key, col_key, value, decimals, filters)
        }
        ["second-reading", path] => {
            let (target, profile) = path
                .split_once('/')
                .ok_or_else(|| anyhow!("wants TARGET/PROFILE, got {path}"))?;
            super::reading::describe(r, target, profile)
        }
        ["working-reading", path] => {
            let (target, profile) = path
                .split_once('/')
                .ok_or_else(|| anyhow!("wants TARGET/PROFILE, got {path}"))?;
            super::working::describe(r, target, profile)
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
            Ok(decimal(t.finite(column, *row)?, d))
        }
        _ => bail!(
            "unknown placeholder (allowed: claims P [T=P…] | claims-rules P [T=P…] | verdict ID P [T=P…] | claims-under READING P | \
             verdict-under READING ID P | verdict-is ID P WORD | verdict-ext-is ID P WORD | verdict-under-is READING ID P WORD | \
             verdict-under-ext-is READING ID P WORD | verdict-word READING|answer|literal ID P thesis|ext | headline-reading | figure T P | \
             value T/P/TABLE COLUMN DECIMALS K=V… | max/min T/P/TABLE COLUMN DECIMALS K=V… | assert T/P/TABLE COLUMN OP BOUND K=V… | \
             pivot T/P/TABLE ROW_KEY COLUMN_KEY VALUE DECIMALS K=V… | second-reading T/P | working-reading T/P)"
        ),
    }
}
