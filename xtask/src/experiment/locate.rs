//! Where in the user's own file a bad value of a merged run config was written
//! (issue 41). A cell's config is the merge of several tables of one file (`[base]`,
//! a `[[learner]]`, a profile's `set` and `override`); the library parses the merged
//! text, so its messages name lines of that text. This module maps a failing key back
//! to the line of the file that set it last, so that the message names the user's
//! line and table, once.

use toml::{Table, Value};

/// One table merged into a cell's config, in merge order: what to call it and the
/// path of its root among the file's keys ([`index`]).
pub(super) struct Layer {
    pub(super) what: String,
    pub(super) root: Vec<String>,
}

/// Every key the file sets, as (full path, 1-based line). A `[[name]]` header is the
/// path element `name@LINE`, so that each array entry has a root of its own; keys of
/// an inline table sit on its line (TOML keeps inline tables on one line).
pub(super) fn index(text: &str) -> Vec<(Vec<String>, usize)> {
    let mut out = Vec::new();
    let mut header: Vec<String> = Vec::new();
    let mut open_brackets = 0i32;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let code = strip_comment(raw).trim();
        if open_brackets > 0 {
            open_brackets += balance(code);
            continue;
        }
        if let Some(name) = code.strip_prefix("[[").and_then(|c| c.strip_suffix("]]")) {
            let mut parts = dotted(name);
            if let Some(last) = parts.last_mut() {
                *last = format!("{last}@{line}");
            }
            header = parts;
            continue;
        }
        if let Some(name) = code.strip_prefix('[').and_then(|c| c.strip_suffix(']')) {
            header = dotted(name);
            continue;
        }
        let Some((key, value)) = code.split_once('=') else {
            continue;
        };
        let mut path = header.clone();
        path.extend(dotted(key));
        let value = value.trim();
        if value.starts_with('{')
            && let Ok(t) = toml::from_str::<Table>(&format!("x = {value}"))
            && let Some(Value::Table(inner)) = t.get("x")
        {
            nested(&path, inner, line, &mut out);
        }
        out.push((path, line));
        open_brackets = balance(value);
    }
    out
}

/// The keys of an inline table, each at its path.
fn nested(at: &[String], t: &Table, line: usize, out: &mut Vec<(Vec<String>, usize)>) {
    for (k, v) in t {
        let mut p = at.to_vec();
        p.push(k.clone());
        if let Value::Table(inner) = v {
            nested(&p, inner, line, out);
        }
        out.push((p, line));
    }
}

/// `a.b."c d"` as its parts.
fn dotted(key: &str) -> Vec<String> {
    key.split('.')
        .map(|p| p.trim().trim_matches('"').trim_matches('\'').to_string())
        .filter(|p| !p.is_empty())
        .collect()
}

/// `[` less `]` outside strings: a multi-line array's lines carry no keys.
fn balance(code: &str) -> i32 {
    let mut n = 0;
    let mut quoted = false;
    for c in code.chars() {
        match c {
            '"' => quoted = !quoted,
            '[' if !quoted => n += 1,
            ']' if !quoted => n -= 1,
            _ => {}
        }
    }
    n
}

fn strip_comment(line: &str) -> &str {
    let mut quoted = false;
    for (i, c) in line.char_indices() {
        match c {
            '"' => quoted = !quoted,
            '#' if !quoted => return &line[..i],
            _ => {}
        }
    }
    line
}

/// The config path a library message is about: the dotted path it names
/// (`memory.leaking_rate: …`, ``invalid value for `episodes` ``), or the key on the
/// merged text's line it names (`TOML parse error at line N`), with an unknown field's
/// name appended.
pub(super) fn path_of(message: &str, merged: &str) -> Option<Vec<String>> {
    if let Some(rest) = message.split("at line ").nth(1) {
        let n: usize = rest.split(|c: char| !c.is_ascii_digit()).next()?.parse().ok()?;
        let lines: Vec<&str> = merged.lines().collect();
        let at = lines.get(n.checked_sub(1)?)?.trim();
        let header = lines[..n - 1]
            .iter()
            .rev()
            .map(|l| l.trim())
            .find(|l| l.starts_with('['))
            .map(|l| dotted(l.trim_matches(|c| c == '[' || c == ']')))
            .unwrap_or_default();
        let mut path = if let Some(h) = at.strip_prefix('[') {
            dotted(h.trim_end_matches(']'))
        } else {
            let mut p = header;
            p.extend(dotted(at.split('=').next()?));
            p
        };
        if let Some(field) = backticked(message, "unknown field `") {
            path.push(field);
        }
        return Some(path);
    }
    if let Some(field) = backticked(message, "`") {
        return Some(dotted(&field));
    }
    let first = message.split(':').next()?.trim();
    (!first.is_empty() && !first.contains(' ')).then(|| dotted(first))
}

fn backticked(message: &str, after: &str) -> Option<String> {
    let start = message.find(after)? + after.len();
    let end = message[start..].find('`')?;
    Some(message[start..start + end].to_string())
}

/// The layer that set `path` last, and the line of the file where it did.
pub(super) fn origin<'a>(
    path: &[String],
    layers: &'a [Layer],
    keys: &[(Vec<String>, usize)],
) -> Option<(&'a Layer, usize)> {
    layers.iter().rev().find_map(|layer| {
        let mut full = layer.root.clone();
        full.extend(path.iter().cloned());
        keys.iter().find(|(p, _)| *p == full).map(|(_, line)| (layer, *line))
    })
}

/// The library's message without the merged text's snippet: its last line.
pub(super) fn plain(message: &str) -> &str {
    message
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| !l.is_empty())
        .unwrap_or(message)
}

#[cfg(test)]
mod tests {
    use super::*;

    const FILE: &str = r#"description = "t"
[base]
episodes = 3
[base.plant]
kind = "cartpole"   # a comment

[[learner]]
name = "esfq"
memory = { kind = "reservoir", size = 5, inner = { a = 1 } }
readout.kind = "mlp"

[profile.quick]
delays = [
  1,
]
set = { episodes = 2 }
"#;

    fn p(s: &str) -> Vec<String> {
        s.split('.').map(String::from).collect()
    }

    #[test]
    fn every_key_is_indexed_with_its_line_and_array_entries_by_their_header() {
        let keys = index(FILE);
        let line = |path: &str| keys.iter().find(|(k, _)| *k == p(path)).map(|k| k.1);
        assert_eq!(line("base.episodes"), Some(3));
        assert_eq!(line("base.plant.kind"), Some(5));
        assert_eq!(line("learner@7.memory.size"), Some(9));
        assert_eq!(line("learner@7.memory.inner.a"), Some(9));
        assert_eq!(line("learner@7.readout.kind"), Some(10));
        assert_eq!(line("profile.quick.set.episodes"), Some(16));
        assert_eq!(line("profile.quick.delays"), Some(13));
        assert!(keys.iter().all(|(k, _)| k.last().is_some_and(|l| l != "1,")));
    }

    #[test]
    fn the_last_layer_that_sets_a_key_is_blamed() {
        let keys = index(FILE);
        let layers = [
            Layer {
                what: "[base]".into(),
                root: p("base"),
            },
            Layer {
                what: "learner `esfq`".into(),
                root: p("learner@7"),
            },
            Layer {
                what: "profile `quick`'s set".into(),
                root: p("profile.quick.set"),
            },
        ];
        let (l, line) = origin(&p("episodes"), &layers, &keys).unwrap();
        assert_eq!((l.what.as_str(), line), ("profile `quick`'s set", 16));
        let (l, line) = origin(&p("plant.kind"), &layers, &keys).unwrap();
        assert_eq!((l.what.as_str(), line), ("[base]", 5));
        assert!(origin(&p("memory.leak"), &layers, &keys).is_none());
    }

    #[test]
    fn a_message_names_its_path_by_dots_backticks_or_the_merged_line() {
        let merged = "delay = 1\nepisodes = 3\n\n[memory]\nkind = \"reservoir\"\nsize = 5\n";
        assert_eq!(
            path_of("memory.leaking_rate: 1.5 (allowed: (0, 1])", merged),
            Some(p("memory.leaking_rate"))
        );
        assert_eq!(
            path_of("invalid value for `episodes`: 0 (allowed: ≥ 1)", merged),
            Some(p("episodes"))
        );
        let unknown = "TOML parse error at line 4, column 1\n  |\n4 | [memory]\n  | ^^^\nunknown field `spectral_radus`, expected one of `kind`";
        assert_eq!(path_of(unknown, merged), Some(p("memory.spectral_radus")));
        let bad = "TOML parse error at line 5, column 8\n  |\n5 | kind = \"x\"\n  |  ^^^\nunknown variant `x`";
        assert_eq!(path_of(bad, merged), Some(p("memory.kind")));
        assert_eq!(plain(unknown), "unknown field `spectral_radus`, expected one of `kind`");
    }

    /// The three cases a new user met (issue 41): each names the user's own line and
    /// table, and no other line.
    #[test]
    fn a_cells_bad_value_is_blamed_on_the_line_of_the_users_file_that_set_it() {
        let good = r#"description = "t"
[base]
episodes = 3
[base.plant]
kind = "cartpole"

[[learner]]
name = "esfq"
memory = { kind = "reservoir", size = 5 }
readout = { kind = "mlp", epochs = 5 }

[profile.full]
delays = [1]
seeds = 1
[profile.default]
delays = [1]
seeds = 1
[profile.quick]
delays = [1]
seeds = 1
set = { readout = { epochs = 3 } }
"#;
        let dir = std::env::temp_dir().join(format!("xtask-locate-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for (tag, from, to, want) in [
            (
                "typo",
                "size = 5 }",
                "size = 5, spectral_radus = 0.5 }",
                ":9: learner `esfq`, `memory.spectral_radus`: unknown field",
            ),
            (
                "kind",
                "kind = \"cartpole\"",
                "kind = \"cart-pol\"",
                ":5: [base], `plant.kind`: unknown variant",
            ),
            (
                "episodes",
                "episodes = 3",
                "episodes = 0",
                ":3: [base], `episodes`: invalid value",
            ),
            (
                "set",
                "epochs = 3 }",
                "epochs = 0 }",
                ":21: profile `quick`, set, `readout.epochs`",
            ),
        ] {
            let p = dir.join(format!("{tag}.toml"));
            std::fs::write(&p, good.replacen(from, to, 1)).unwrap();
            let e = crate::experiment::Experiment::load(&p)
                .and_then(|x| x.cells("quick"))
                .unwrap_err();
            let e = format!("{e:#}");
            assert!(e.contains(want), "{tag}: {e}");
            assert!(!e.contains("line "), "{tag}: one line number only: {e}");
        }
    }
}
