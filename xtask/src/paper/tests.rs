//! The generator's tests: claims follow the results (sentinel tables), per-target
//! profiles, the committed paper is current, and placeholders expand or fail clearly.

use std::path::{Path, PathBuf};

use polars::prelude::*;

use super::claims::{claims, claims_table, delay_list};
use super::{Profiles, Results, render, run};
use crate::figures::read_table;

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
            assert_ne!(
                a.cell(),
                b.cell(),
                "`{}` ({profile}): its short cell does not come from the results",
                a.claim
            );
            // The claims table's cell stays short, on real and on sentinel tables.
            for c in [a, b] {
                let n = super::first_page::words(c.cell());
                assert!(n <= super::claims::SHORT_WORDS, "`{}` ({profile}): {n} words", c.id);
            }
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
    let err = |text: &str| format!("{:#}", render(text, &r).unwrap_err());
    let v = render("{{value fig5.7/default/upper_bound reachable_pct 0 delay=10}}", &r).unwrap();
    assert_eq!(v, "43");
    let e = err("{{value fig5.7/default/upper_bound reachable_pct 0}}");
    assert!(e.contains("rows match, need exactly one"), "{e}");
    let e = err("{{nonsense}}");
    assert!(e.contains("unknown placeholder"), "{e}");
    // An assertion that holds vanishes; one that fails names the sentence's fact.
    let ok = "{{assert fig5.7/default/upper_bound reachable_pct <= 100}}";
    assert_eq!(render(&format!("a{ok}b"), &r).unwrap(), "ab");
    let e = err("{{assert fig5.7/default/upper_bound reachable_pct > 50 delay=10}}");
    assert!(e.contains("revisit the sentence") && e.contains("43"), "{e}");
    let e = err("{{assert fig5.7/default/upper_bound reachable_pct ~ 5}}");
    assert!(e.contains("allowed: <"), "{e}");
    // A verdict named in prose: nothing when it is the claim's, a failure naming both
    // when it is not, and a clear error for a word that is no verdict.
    assert_eq!(
        render("{{verdict-is fig5.7-esfq full not-reproduced}}", &r).unwrap(),
        ""
    );
    // The two columns: the thesis' architecture and our extensions.
    assert_eq!(
        render(
            "{{verdict-under-is second-reading fig5.7-esfq full not-reproduced}}",
            &r
        )
        .unwrap(),
        ""
    );
    assert_eq!(
        render("{{verdict-under-ext-is second-reading fig5.7-esfq full partly}}", &r).unwrap(),
        ""
    );
    let e = err("{{verdict-under-is second-reading fig5.7-esfq full partly}}");
    assert!(
        e.contains("thesis' architecture") && e.contains("\"not reproduced\""),
        "{e}"
    );
    let e = err("{{verdict-ext-is fig5.7-nfq full partly}}");
    assert!(e.contains("not about ESFQ"), "{e}");
    let e = err("{{verdict-is fig5.7-esfq full confirmed}}");
    assert!(e.contains("\"confirmed\"") && e.contains("\"not reproduced\""), "{e}");
    let e = err("{{verdict-is fig5.7-esfq full maybe}}");
    assert!(e.contains("none of confirmed"), "{e}");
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
    // Every alternative of a filter must name rows that exist: a sentence over
    // d = 1 and 99 must not quietly read d = 1 alone.
    let e = format!(
        "{:#}",
        render("{{max fig5.7/default/upper_bound reachable_pct 0 delay=1|99}}", &r).unwrap_err()
    );
    assert!(e.contains("no row has delay = 99"), "{e}");
    // A null or NaN cell is never quoted, aggregated or bounded (memory-capacity's
    // `value` is undefined where no parameter is varied).
    for p in [
        "{{value memory-capacity/default/memory_capacity value 1 reservoir=default}}",
        "{{max memory-capacity/default/memory_capacity value 1 reservoir=default|size}}",
        "{{assert memory-capacity/default/memory_capacity value != 5 reservoir=default}}",
    ] {
        let e = format!("{:#}", render(p, &r).unwrap_err());
        assert!(e.contains("not a finite number"), "{p}: {e}");
    }
    // A verdict is the claims table's, with its profile.
    let v = render("{{verdict fig5.7-esfq default}}", &r).unwrap();
    assert!(v.starts_with("**Verdict: ") && v.contains("profile `default`"), "{v}");
    let e = format!("{:#}", render("{{verdict nope default}}", &r).unwrap_err());
    assert!(e.contains("fig5.7-esfq"), "{e}");
}

#[test]
fn the_second_reading_rule_refuses_an_undefined_effect() {
    let tmp = std::env::temp_dir().join(format!("xtask-paper-reading-nan-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    sentinel_results(&tmp, Some(f64::NAN), Some("sensitivity"), "default", "default");
    let e = format!(
        "{:#}",
        render("{{second-reading sensitivity/default}}", &Results::new(&tmp)).unwrap_err()
    );
    assert!(e.contains("finite effect and interval"), "{e}");
    let _ = std::fs::remove_dir_all(&tmp);
}

#[test]
fn decimals_round_ties_on_the_decimal_value() {
    use super::template::decimal;
    // One mean in two summation orders: the f64 nearest 6.55 lies just below it (and
    // `format!` rounds it down), the other just above; both print 6.6.
    assert_eq!(format!("{:.1}", 6.55), "6.5");
    assert_eq!(decimal(6.55, 1), "6.6");
    assert_eq!(decimal(6.550_000_000_000_002, 1), "6.6");
    assert_eq!(decimal(-2.25, 1), "-2.3");
    assert_eq!(decimal(99.95, 1), "100.0");
    assert_eq!(decimal(1234.5, 0), "1235");
    assert_eq!(decimal(0.04, 0), "0");
    assert_eq!(decimal(-0.04, 1), "0.0");
    assert_eq!(decimal(3.0, 2), "3.00");
    assert_eq!(decimal(0.012_5, 3), "0.013");
    assert_eq!(decimal(1e-20, 2), "0.00");
    assert_eq!(decimal(2.5e20, 1), "250000000000000000000.0");
    assert_eq!(decimal(f64::NAN, 1), "NaN");
}

/// Fig 5.8 compares the ESFQ variants with delay-line NFQ only: rows of a difference
/// against another learner, however far above 0, leave its verdict and text alone.
#[test]
fn fig5_8_reads_only_the_differences_against_delay_line_nfq() {
    let tmp = std::env::temp_dir().join(format!("xtask-paper-versus-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    sentinel_results(&tmp, None, None, "default", "default");
    let before = claims(&Results::new(&tmp), &Profiles::all("default")).unwrap();
    let dir = tmp.join("fig5.8").join("default");
    let mut df = read_table(&dir, "bootstrap_differences").unwrap();
    let n = df.height();
    let mut other = df.clone();
    other
        .with_column(Column::new("versus".into(), vec!["nfq-augmented"; n]))
        .unwrap();
    for (col, v) in [
        ("ci95_low", 50.0),
        ("ci95_high", 60.0),
        ("held_out_ci95_low", 50.0),
        ("held_out_ci95_high", 60.0),
    ] {
        other.with_column(Column::new(col.into(), vec![v; n])).unwrap();
    }
    df.vstack_mut(&other).unwrap();
    crate::aggregate::write(&dir, "bootstrap_differences", &mut df).unwrap();
    let after = claims(&Results::new(&tmp), &Profiles::all("default")).unwrap();
    let (b, a) = [&before, &after]
        .map(|c| c.iter().find(|c| c.id == "fig5.8").unwrap())
        .into();
    assert_eq!((&b.ours, b.verdict), (&a.ours, a.verdict));
    std::fs::remove_dir_all(&tmp).ok();
}
