//! The optimiser on a cheap synthetic objective over the real search space of
//! `experiments/hpo.toml`, where the optimum is known.

use super::*;
use crate::experiment::Experiment;

fn space() -> Space {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../experiments/hpo.toml");
    let e = Experiment::load(&path).unwrap();
    Space::new(e.parameters(), "mlp").unwrap()
}

/// A shifted quadratic in the unit cube (optimum at 0.3 in every real coordinate
/// and at the second value of every discrete one), plus seed noise of ±2, scaled
/// like a loss in [0, 100].
fn objective(space: &Space, u: &[f64], seed: usize) -> f64 {
    let mut f = 0.0;
    for (c, coord) in space.coords.iter().enumerate() {
        f += match coord.dim {
            space::Dim::Real { .. } => 150.0 * (u[c] - 0.3) * (u[c] - 0.3),
            _ => {
                if space.index(c, u[c]) == 1 {
                    0.0
                } else {
                    8.0
                }
            }
        };
    }
    let h = blake3::hash(format!("{u:?}/{seed}").as_bytes());
    let noise = (h.as_bytes()[0] as f64 / 255.0 - 0.5) * 4.0;
    f + noise
}

fn noise_free(space: &Space, u: &[f64]) -> f64 {
    (0..64).map(|s| objective(space, u, s)).sum::<f64>() / 64.0
}

/// Run a search to its end; returns it and the rounds' asks.
fn run(strategy: Strategy, seed: u64, settings: &Settings) -> (Search, Vec<Vec<Ask>>) {
    let space = space();
    let mut s = Search::new(space.clone(), strategy, settings.clone(), seed);
    let mut rounds = Vec::new();
    loop {
        let asks = s.ask();
        if asks.is_empty() {
            break;
        }
        let told: Vec<(Ask, f64)> = asks
            .iter()
            .map(|a| (*a, objective(&space, &s.trials()[a.trial].u, a.seed)))
            .collect();
        s.tell_screened(&told, &[]);
        rounds.push(asks);
    }
    (s, rounds)
}

fn settings() -> Settings {
    Settings {
        evaluations: 30,
        initial: 6,
        batch: 2,
        max_seeds: 2,
        candidates: 300,
        ..Settings::default()
    }
}

#[test]
fn model_based_search_beats_random_search_at_equal_budget() {
    let space = space();
    let mut smac = Vec::new();
    let mut random = Vec::new();
    for seed in 0..8 {
        let (s, _) = run(Strategy::Smac, seed, &settings());
        let (r, _) = run(Strategy::Random, seed, &settings());
        assert_eq!(s.trials().len(), 30);
        assert_eq!(r.trials().len(), 30);
        smac.push(noise_free(&space, &s.incumbent().unwrap().u));
        random.push(noise_free(&space, &r.incumbent().unwrap().u));
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let (m_smac, m_random) = (mean(&smac), mean(&random));
    let wins = smac.iter().zip(&random).filter(|(s, r)| s < r).count();
    // Measured (8 seeds, 30 evaluations each): model-based 17.81 vs random 25.22
    // (ratio 0.71), better in 6 of 8 searches; with 40 evaluations 17.20 vs 24.07.
    assert!(
        m_smac < 0.75 * m_random && wins >= 6,
        "model-based mean {m_smac:.2} vs random {m_random:.2}, wins {wins}/8: {smac:?} vs {random:?}"
    );
}

#[test]
fn the_same_seed_gives_the_same_proposals_and_another_seed_others() {
    let (a, ra) = run(Strategy::Smac, 3, &settings());
    let (b, rb) = run(Strategy::Smac, 3, &settings());
    assert_eq!(ra, rb);
    let ua: Vec<&Vec<f64>> = a.trials().iter().map(|t| &t.u).collect();
    let ub: Vec<&Vec<f64>> = b.trials().iter().map(|t| &t.u).collect();
    assert_eq!(ua, ub);
    let (c, _) = run(Strategy::Smac, 4, &settings());
    assert_ne!(a.trials()[0].u, c.trials()[0].u);
}

#[test]
fn a_replayed_search_resumes_with_the_proposals_it_would_have_made() {
    // Interrupt after 4 rounds: the losses told so far are what the cell cache
    // holds. A fresh search replays them and goes on; its proposals match those of
    // a search that was never interrupted.
    let space = space();
    let (whole, _) = run(Strategy::Smac, 11, &settings());
    let mut cache = std::collections::BTreeMap::new();
    let mut first = Search::new(space.clone(), Strategy::Smac, settings(), 11);
    for _ in 0..4 {
        let asks = first.ask();
        let told: Vec<(Ask, f64)> = asks
            .iter()
            .map(|a| {
                let u = first.trials()[a.trial].u.clone();
                let l = objective(&space, &u, a.seed);
                cache.insert(format!("{u:?}/{}", a.seed), l);
                (*a, l)
            })
            .collect();
        first.tell_screened(&told, &[]);
    }
    drop(first);
    let mut resumed = Search::new(space.clone(), Strategy::Smac, settings(), 11);
    let mut hits = 0;
    loop {
        let asks = resumed.ask();
        if asks.is_empty() {
            break;
        }
        let told: Vec<(Ask, f64)> = asks
            .iter()
            .map(|a| {
                let u = resumed.trials()[a.trial].u.clone();
                let key = format!("{u:?}/{}", a.seed);
                let l = match cache.get(&key) {
                    Some(&l) => {
                        hits += 1;
                        l
                    }
                    None => objective(&space, &u, a.seed),
                };
                (*a, l)
            })
            .collect();
        resumed.tell_screened(&told, &[]);
    }
    assert!(hits >= 8, "the replay found {hits} cached evaluations");
    let u = |s: &Search| s.trials().iter().map(|t| t.u.clone()).collect::<Vec<_>>();
    assert_eq!(u(&whole), u(&resumed));
}

#[test]
fn intensification_races_challengers_on_more_seeds() {
    let (s, _) = run(Strategy::Smac, 5, &settings());
    let inc = s.incumbent().unwrap();
    assert_eq!(inc.losses.len(), 2, "the incumbent ran max_seeds seeds");
    assert!(s.trials().iter().any(|t| t.losses.len() == 2 && t.id != inc.id));
    assert!(s.trials().iter().all(|t| t.status != Status::Racing));
    assert!(s.trials().iter().all(|t| !t.losses.is_empty() && t.losses.len() <= 2));
}

#[test]
fn settings_are_checked_with_the_field_named() {
    let bad = Settings {
        initial: 40,
        ..settings()
    };
    let e = bad
        .validate("experiments/hpo.toml [search.profile.default]")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("initial") && e.contains("hpo.toml") && e.contains("≤ evaluations"),
        "{e}"
    );
}

/// Run a search whose driver screens out every point with `excluded(u)` on its first
/// seed, as `crate::hpo` does with a screened objective.
fn run_screened(seed: u64, settings: &Settings, excluded: impl Fn(&[f64]) -> bool) -> Search {
    let space = space();
    let mut s = Search::new(space.clone(), Strategy::Smac, settings.clone(), seed);
    loop {
        let asks = s.ask();
        if asks.is_empty() {
            break;
        }
        let mut out = Vec::new();
        let told: Vec<(Ask, f64)> = asks
            .iter()
            .map(|a| {
                let u = &s.trials()[a.trial].u;
                if a.seed == 0 && excluded(u) {
                    out.push(a.trial);
                    (*a, 100.0)
                } else {
                    (*a, objective(&space, u, a.seed))
                }
            })
            .collect();
        s.tell_screened(&told, &out);
    }
    s
}

#[test]
fn excluded_configurations_do_not_count_against_the_budget_and_never_lead() {
    // The first coordinate's lower half is a degenerate corner.
    let corner = |u: &[f64]| u[0] < 0.5;
    let s = run_screened(7, &settings(), corner);
    let excluded: Vec<&Trial> = s.trials().iter().filter(|t| t.status == Status::Excluded).collect();
    assert!(!excluded.is_empty());
    assert!(excluded.iter().all(|t| corner(&t.u) && t.losses == [100.0]));
    let trained = s.trials().len() - excluded.len();
    assert_eq!(trained, 30, "the budget buys trained configurations");
    assert!(!corner(&s.incumbent().unwrap().u));
    // The surrogate learns the corner: fewer model proposals land there than the
    // initial design's share.
    let model: Vec<&Trial> = s.trials().iter().filter(|t| t.origin == "model").collect();
    let in_corner = model.iter().filter(|t| corner(&t.u)).count();
    assert!(
        in_corner * 4 < model.len(),
        "{in_corner} of {} model proposals in the corner",
        model.len()
    );
}

#[test]
fn a_search_whose_first_design_is_all_excluded_goes_on_and_one_that_excludes_everything_ends() {
    // Only the upper tenth of the first coordinate trains: the initial design may
    // miss it, and the search continues its design until some point trains.
    let s = run_screened(2, &settings(), |u| u[0] < 0.9);
    assert!(s.incumbent().is_some_and(|t| t.u[0] >= 0.9));
    let capped = Settings {
        max_excluded: 12,
        ..settings()
    };
    let none = run_screened(2, &capped, |_| true);
    assert!(none.incumbent().is_none());
    assert_eq!(none.trials().len(), 12);
    assert!(none.trials().iter().all(|t| t.status == Status::Excluded));
    // max_excluded = 0: a search that excludes nothing runs its whole budget.
    let strict = Settings {
        max_excluded: 0,
        ..settings()
    };
    assert_eq!(run_screened(2, &strict, |_| false).trials().len(), 30);
}

#[test]
fn without_exclusions_the_screened_tell_is_the_plain_one() {
    let (plain, _) = run(Strategy::Smac, 3, &settings());
    let screened = run_screened(3, &settings(), |_| false);
    let u = |s: &Search| {
        s.trials()
            .iter()
            .map(|t| (t.u.clone(), t.losses.clone()))
            .collect::<Vec<_>>()
    };
    assert_eq!(u(&plain), u(&screened));
}
