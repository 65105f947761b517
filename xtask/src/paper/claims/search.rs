//! §5.3.2, Fig 5.4–5.6: what the hyper-parameter search found, over the configurations
//! that reached 80 % (or, with none, the best quarter, which no verdict is drawn from).

use anyhow::Result;

use super::super::template::decimal;

use super::super::{Profiles, Results};
use super::{Architecture, Claim, Verdict, all_some_none, pct};
use crate::figures::search::{Evaluations, MIN_SUCCESSES};

/// 1561 of 5600 configurations above 80 %: the share of ours.
pub(super) fn fig5_5(r: &Results, p: &Profiles, _arch: Architecture) -> Result<Claim> {
    let (e, hit, _) = selection(r, p)?;
    let n = e.selected.len();
    Ok(Claim {
        by_architecture: false,
        extended: None,
        id: "fig5.5",
        profile: p.of("hpo").to_string(),
        section: "Fig 5.5",
        claim: "1561 of 5600 searched configurations reached > 80 %",
        thesis: "1561 of 5600 (28 %)",
        ours: format!("{hit} of {n} ({})", pct(100.0 * hit as f64 / n.max(1) as f64)),
        short: None,
        verdict: if n == 0 {
            Verdict::NotTestable
        } else if (hit as f64) < 0.05 * n as f64 {
            Verdict::NotReproduced
        } else {
            Verdict::Partly
        },
        why: "a configuration counts if its best test reaches ≥ 80 % (the thesis writes both \"80 % or more\" and \"more than 80 %\"); not reproduced below 5 % of the configurations, else partly; not testable without evaluations".into(),
    })
}

/// The signs of fig 5.4's seven correlations over the successful configurations.
pub(super) fn fig5_4(r: &Results, p: &Profiles, _arch: Architecture) -> Result<Claim> {
    let (e, hit, fallback) = selection(r, p)?;
    let (agree, of, listed) = fig54_signs(&e);
    Ok(Claim {
        by_architecture: false,
        extended: None,
        id: "fig5.4",
        profile: p.of("hpo").to_string(),
        section: "§5.3.2, Fig 5.4",
        claim: "among successful configurations: leaking rate and spectral radius weakly inversely correlated, and more (spec §8)",
        thesis: "signs of seven correlations",
        ours: format!(
            "{}: {agree} of {of} signs as stated ({listed})",
            if fallback {
                format!("no successful set ({hit} ≥ 80 %); over the best quarter of each delay instead")
            } else {
                format!("over the {hit} successful configurations")
            }
        ),
        short: Some(format!(
            "{agree} of {of} signs as stated, {}",
            if fallback {
                "over the best quarter of each delay (no successful configuration)"
            } else {
                "over the successful configurations"
            }
        )),
        verdict: if fallback {
            Verdict::NotTestable
        } else if agree == of {
            Verdict::Confirmed
        } else if 2 * agree >= of {
            Verdict::Partly
        } else {
            Verdict::NotReproduced
        },
        why: format!(
            "the correlations are defined over configurations that reached 80 %; with at least {MIN_SUCCESSES} of them: confirmed if all signs hold, partly if at least half; a signed correlation counts from r = ±0.1 in its direction, ≈ 0 means r within ±0.1"
        ),
    })
}

/// Logistic units in nearly all successful configurations.
pub(super) fn fig5_6(r: &Results, p: &Profiles, _arch: Architecture) -> Result<Claim> {
    let (e, _, fallback) = selection(r, p)?;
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
    Ok(Claim {
        by_architecture: false,
        extended: None,
        id: "fig5.6",
        profile: p.of("hpo").to_string(),
        section: "Fig 5.6",
        claim: "logistic units in nearly all successful configurations",
        thesis: "1514 of 1561 (97 %)",
        ours: format!(
            "{ls} of {ns} {} ({}), vs {la} of {na} of all ({})",
            if fallback {
                "of the best quarters per delay"
            } else {
                "successful"
            },
            pct(100.0 * ls as f64 / ns.max(1) as f64),
            pct(100.0 * la as f64 / na.max(1) as f64)
        ),
        short: None,
        verdict: if fallback {
            Verdict::NotTestable
        } else if ls as f64 >= 0.9 * ns as f64 {
            Verdict::Confirmed
        } else {
            Verdict::NotReproduced
        },
        why: format!(
            "needs at least {MIN_SUCCESSES} configurations that reached 80 %; confirmed if ≥ 90 % of them are logistic, else not reproduced"
        ),
    })
}

/// Fig 5.5's typical ranges of the successful configurations.
pub(super) fn fig5_5_ranges(r: &Results, p: &Profiles, _arch: Architecture) -> Result<Claim> {
    let (e, _, fallback) = selection(r, p)?;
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
    Ok(Claim {
        by_architecture: false,
        extended: None,
        id: "fig5.5-ranges",
        profile: p.of("hpo").to_string(),
        section: "Fig 5.5",
        claim: "successful configurations: spectral radius mostly in [0.0001, 0.3], leaking rate in [0.0001, 0.9], both sparsities mostly in [0.4, 0.8]",
        thesis: "mostly inside those ranges",
        ours: format!(
            "{}, against all configurations: {}",
            if fallback {
                "over the best quarter of each delay (no successful set)"
            } else {
                "over the successful set"
            },
            ranges
                .iter()
                .map(|(name, lo, hi, sel, all)| format!("{name} in [{lo}, {hi}] {} vs {}", pct(*sel), pct(*all)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        short: Some(format!(
            "{} of the {} ranges hold more of the {} than of all configurations",
            ranges.iter().filter(|(_, _, _, sel, all)| sel > all).count(),
            ranges.len(),
            if fallback { "best quarters" } else { "successful set" }
        )),
        verdict: if fallback {
            Verdict::NotTestable
        } else {
            all_some_none(mostly, ranges.len())
        },
        why: format!(
            "needs at least {MIN_SUCCESSES} configurations that reached 80 %; with them: a range holds if more than half of them lie in it, a larger share than of all configurations; confirmed if every range holds, partly if some"
        ),
    })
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
fn fig54_signs(e: &Evaluations) -> (usize, usize, String) {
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
        listed.push(format!("{label} {}{}", decimal(r, 2), if holds { " ✓" } else { " ✗" }));
    }
    (agree, FIG54_SIGNS.len(), listed.join(", "))
}

/// The search's evaluations, how many configurations reached 80 %, and whether that
/// is too few to be the selected set (fig 5.4–5.6 then use the best quarter, which no
/// verdict is drawn from).
fn selection(r: &Results, p: &Profiles) -> Result<(Evaluations, usize, bool)> {
    let e = Evaluations::read(r.table("hpo", p.of("hpo"), "evaluations")?.frame())?;
    let hit = e.columns["max_goal_reach_pct"].iter().filter(|&&m| m >= 80.0).count();
    Ok((e, hit, hit < MIN_SUCCESSES))
}
