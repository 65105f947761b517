//! Hyper-parameter search as the thesis did it (§4.5, spec §7): a sequential
//! model-based optimiser in the spirit of SMAC (Hutter, Hoos & Leyton-Brown 2011),
//! and random search at the same budget as its baseline.
//!
//! The optimiser is an ask/tell state machine that knows nothing of learning runs:
//! [`Search::ask`] names the evaluations of the next round (configuration, seed
//! index), [`Search::tell`] hands back their losses. Everything it does is a pure
//! function of its seed and of the losses told, so a search replayed against the
//! cell cache makes the same proposals and resumes exactly where it stopped.
//!
//! One round: the challengers still racing get their next seed, the incumbent gets
//! one more seed while it has fewer than `max_seeds`, and `batch` new configurations
//! are proposed (so both cores are busy). Proposals:
//! - a scrambled Sobol initial design (`sobol_burley`), `initial` points;
//! - then, with probability `random_share`, a uniformly random point; otherwise the
//!   maximiser of expected improvement under a random-forest surrogate fitted to
//!   every configuration's mean loss so far (`forest.rs`), found among `candidates`
//!   random points plus a local search from the best `local_starts` of them and of
//!   the evaluated configurations; the second and later proposals of a round see the
//!   earlier ones as already evaluated at the best loss so far ("constant liar").
//!
//! Intensification: a challenger is compared with the incumbent on the seeds both
//! have run (common random numbers: seed index s is the same run seed for every
//! configuration). Worse, and it is dropped; not worse, and it runs the next seed;
//! not worse on as many seeds as the incumbent has, and it becomes the incumbent.
//!
//! Exclusion (issue 39): a configuration the driver screens out before training on its
//! first seed is told as the worst loss, so that the surrogate learns to avoid its
//! region, but is marked [`Status::Excluded`] and does not count against
//! `evaluations`: the budget buys trained configurations. At most `max_excluded` are
//! excluded in one search, so that a space made almost wholly of excluded corners
//! still ends.

pub mod forest;
pub mod space;

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use serde::{Deserialize, Serialize};

use forest::{Forest, expected_improvement};
pub use space::Space;

/// How proposals are made.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, PartialOrd, Ord)]
#[serde(rename_all = "kebab-case")]
pub enum Strategy {
    /// Model-based (random forest + expected improvement).
    Smac,
    /// Uniformly random proposals, same budget and intensification.
    Random,
}

impl Strategy {
    pub fn name(self) -> &'static str {
        match self {
            Strategy::Smac => "smac",
            Strategy::Random => "random",
        }
    }
}

/// Budget and knobs of one search.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Settings {
    /// Configurations to propose in all (the initial design included).
    pub evaluations: usize,
    /// Points of the initial design.
    pub initial: usize,
    /// New configurations per round.
    pub batch: usize,
    /// Most seeds a configuration is run with.
    pub max_seeds: usize,
    /// Share of model-based rounds' proposals drawn uniformly at random.
    pub random_share: f64,
    /// Random candidates scored per proposal.
    pub candidates: usize,
    /// Local searches per proposal.
    pub local_starts: usize,
    /// Trees of the surrogate.
    pub trees: usize,
    /// Most configurations excluded before training (they do not count against
    /// `evaluations`): once a search has excluded this many it proposes nothing new
    /// (the round that reaches the bound may pass it by up to `batch` − 1).
    pub max_excluded: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            evaluations: 20,
            initial: 6,
            batch: 2,
            max_seeds: 3,
            random_share: 0.2,
            candidates: 500,
            local_starts: 5,
            trees: 20,
            max_excluded: 200,
        }
    }
}

impl Settings {
    /// Check the knobs; `what` names them in the message.
    pub fn validate(&self, what: &str) -> anyhow::Result<()> {
        let bad =
            |field: &str, v: String, allowed: &str| anyhow::anyhow!("{what}: `{field}` = {v}; allowed: {allowed}");
        if self.evaluations == 0 {
            return Err(bad("evaluations", "0".into(), "an integer ≥ 1"));
        }
        if self.initial == 0 || self.initial > self.evaluations {
            return Err(bad("initial", self.initial.to_string(), "1 ≤ initial ≤ evaluations"));
        }
        if self.batch == 0 {
            return Err(bad("batch", "0".into(), "an integer ≥ 1"));
        }
        if self.max_seeds == 0 {
            return Err(bad("max_seeds", "0".into(), "an integer ≥ 1"));
        }
        if !(0.0..=1.0).contains(&self.random_share) {
            return Err(bad("random_share", self.random_share.to_string(), "[0, 1]"));
        }
        if self.candidates == 0 || self.trees == 0 {
            return Err(bad("candidates/trees", "0".into(), "integers ≥ 1"));
        }
        Ok(())
    }
}

/// Where a configuration stands in the race.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Status {
    /// Still being compared with the incumbent.
    Racing,
    /// The best so far.
    Incumbent,
    /// Lost to the incumbent.
    Rejected,
    /// Was the incumbent, then beaten.
    Retired,
    /// Screened out before any training; not counted against the budget.
    Excluded,
}

/// One proposed configuration and what is known of it.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Trial {
    /// 0-based, in order of proposal.
    pub id: usize,
    /// Round it was proposed in.
    pub round: usize,
    /// How it was proposed: `initial`, `random` or `model`.
    pub origin: String,
    /// Unit-cube coordinates (snapped).
    pub u: Vec<f64>,
    /// Loss per seed index, in order.
    pub losses: Vec<f64>,
    pub status: Status,
}

impl Trial {
    /// Mean loss over its first `n` seeds.
    pub fn mean(&self, n: usize) -> f64 {
        let n = n.min(self.losses.len()).max(1);
        self.losses[..n].iter().sum::<f64>() / n as f64
    }

    /// Mean loss over every seed it has run.
    pub fn mean_all(&self) -> f64 {
        self.mean(self.losses.len())
    }
}

/// One evaluation: run configuration `trial` with seed index `seed`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Ask {
    pub trial: usize,
    pub seed: usize,
}

/// One search (one strategy, one delay, one search seed).
pub struct Search {
    space: Space,
    strategy: Strategy,
    settings: Settings,
    sobol_seed: u32,
    rng: Pcg64,
    trials: Vec<Trial>,
    incumbent: Option<usize>,
    round: usize,
    asked: Vec<Ask>,
}

impl Search {
    /// A fresh search; `seed` fixes every random choice it will make.
    pub fn new(space: Space, strategy: Strategy, settings: Settings, seed: u64) -> Search {
        Search {
            space,
            strategy,
            settings,
            sobol_seed: (seed >> 32) as u32 ^ seed as u32,
            rng: Pcg64::seed_from_u64(seed),
            trials: Vec::new(),
            incumbent: None,
            round: 0,
            asked: Vec::new(),
        }
    }

    /// Every configuration so far.
    pub fn trials(&self) -> &[Trial] {
        &self.trials
    }

    /// The space searched.
    pub fn space(&self) -> &Space {
        &self.space
    }

    /// The best configuration so far.
    pub fn incumbent(&self) -> Option<&Trial> {
        self.incumbent.map(|i| &self.trials[i])
    }

    /// The evaluations of the next round; empty when the search is over.
    /// Panics if the previous round's losses were not told.
    pub fn ask(&mut self) -> Vec<Ask> {
        assert!(self.asked.is_empty(), "tell the last round's losses first");
        let mut asks = Vec::new();
        let excluded = self.trials.iter().filter(|t| t.status == Status::Excluded).count();
        let left = (self.settings.evaluations + excluded).saturating_sub(self.trials.len());
        // Once `max_excluded` configurations have been excluded, nothing new is proposed
        // (0: the first exclusion ends the search).
        let budget_left = if excluded > 0 && excluded >= self.settings.max_excluded {
            0
        } else {
            left
        };
        if self.incumbent.is_none() {
            // The initial design; again, further along its sequence, while every
            // configuration so far was excluded.
            let want = if self.round == 0 {
                self.settings.initial
            } else {
                self.settings.batch
            };
            for _ in 0..want.min(budget_left) {
                let u = self.initial_point(self.trials.len());
                asks.push(Ask {
                    trial: self.push(u, "initial"),
                    seed: 0,
                });
            }
        } else {
            let inc = self.incumbent.expect("checked above");
            let inc_seeds = self.trials[inc].losses.len();
            for t in &self.trials {
                if t.status == Status::Racing {
                    asks.push(Ask {
                        trial: t.id,
                        seed: t.losses.len(),
                    });
                }
            }
            if inc_seeds < self.settings.max_seeds {
                asks.push(Ask {
                    trial: inc,
                    seed: inc_seeds,
                });
            }
            let mut liars = Vec::new();
            for _ in 0..self.settings.batch.min(budget_left) {
                let (u, origin) = self.propose(&liars);
                liars.push(u.clone());
                asks.push(Ask {
                    trial: self.push(u, origin),
                    seed: 0,
                });
            }
        }
        if !asks.is_empty() {
            self.round += 1;
        }
        self.asked = asks.clone();
        asks
    }

    /// The losses of the round [`Search::ask`] named, in any order, with the trials
    /// among them that were screened out before training on their first seed (their
    /// loss is the worst): they are [`Status::Excluded`] and never the incumbent.
    pub fn tell_screened(&mut self, losses: &[(Ask, f64)], excluded: &[usize]) {
        let mut asked = std::mem::take(&mut self.asked);
        asked.sort_by_key(|a| (a.trial, a.seed));
        let mut told: Vec<(Ask, f64)> = losses.to_vec();
        told.sort_by_key(|(a, _)| (a.trial, a.seed));
        assert_eq!(
            asked,
            told.iter().map(|(a, _)| *a).collect::<Vec<_>>(),
            "tell exactly the asked evaluations"
        );
        for (a, loss) in &told {
            let t = &mut self.trials[a.trial];
            assert_eq!(t.losses.len(), a.seed, "seeds are told in order");
            t.losses.push(*loss);
        }
        for &id in excluded {
            assert_eq!(self.trials[id].losses.len(), 1, "only a first seed is screened out");
            self.trials[id].status = Status::Excluded;
        }
        match self.incumbent {
            None => {
                // After the initial design: the best on seed 0 leads (ties: first);
                // excluded configurations never do.
                let Some(best) = (0..self.trials.len())
                    .filter(|&i| self.trials[i].status != Status::Excluded)
                    .min_by(|&a, &b| {
                        self.trials[a]
                            .mean(1)
                            .total_cmp(&self.trials[b].mean(1))
                            .then(a.cmp(&b))
                    })
                else {
                    return;
                };
                for t in self.trials.iter_mut().filter(|t| t.status != Status::Excluded) {
                    t.status = Status::Rejected;
                }
                self.trials[best].status = Status::Incumbent;
                self.incumbent = Some(best);
            }
            Some(_) => self.race(),
        }
    }

    /// Compare every racing challenger with the incumbent on their common seeds.
    fn race(&mut self) {
        let ids: Vec<usize> = self
            .trials
            .iter()
            .filter(|t| t.status == Status::Racing)
            .map(|t| t.id)
            .collect();
        for id in ids {
            let inc = self.incumbent.expect("incumbent");
            let n = self.trials[id].losses.len();
            let inc_n = self.trials[inc].losses.len();
            let common = n.min(inc_n);
            let (c, i) = (self.trials[id].mean(common), self.trials[inc].mean(common));
            if c > i || (c == i && n >= inc_n) {
                // Worse, or only tied with all of the incumbent's evidence: the
                // incumbent stays.
                self.trials[id].status = Status::Rejected;
            } else if n >= inc_n {
                // Not worse on every seed the incumbent has run: it takes over.
                self.trials[inc].status = Status::Retired;
                self.trials[id].status = Status::Incumbent;
                self.incumbent = Some(id);
            }
            // Otherwise it is not worse so far and runs its next seed next round.
        }
    }

    fn push(&mut self, u: Vec<f64>, origin: &str) -> usize {
        let id = self.trials.len();
        self.trials.push(Trial {
            id,
            round: self.round,
            origin: origin.to_string(),
            u,
            losses: Vec::new(),
            status: Status::Racing,
        });
        id
    }

    fn initial_point(&mut self, i: usize) -> Vec<f64> {
        let u: Vec<f64> = match self.strategy {
            Strategy::Smac => (0..self.space.dims())
                .map(|d| sobol_burley::sample(i as u32, d as u32, self.sobol_seed) as f64)
                .collect(),
            Strategy::Random => self.random_point(),
        };
        self.space.snap(&u)
    }

    fn random_point(&mut self) -> Vec<f64> {
        let u: Vec<f64> = (0..self.space.dims()).map(|_| self.rng.random::<f64>()).collect();
        self.space.snap(&u)
    }

    /// One new configuration, distinct from every earlier one.
    fn propose(&mut self, liars: &[Vec<f64>]) -> (Vec<f64>, &'static str) {
        let (u, origin) = match self.strategy {
            Strategy::Random => (self.random_point(), "random"),
            Strategy::Smac => {
                if self.rng.random::<f64>() < self.settings.random_share {
                    (self.random_point(), "random")
                } else {
                    (self.maximise_ei(liars), "model")
                }
            }
        };
        if self.is_new(&u) {
            return (u, origin);
        }
        // A repeat (a discrete space nearly exhausted, or EI's argmax already
        // evaluated): a random point instead, as many tries as it takes.
        for _ in 0..1000 {
            let r = self.random_point();
            if self.is_new(&r) {
                return (r, "random");
            }
        }
        (u, origin)
    }

    fn is_new(&self, u: &[f64]) -> bool {
        self.trials.iter().all(|t| t.u != u)
    }

    fn maximise_ei(&mut self, liars: &[Vec<f64>]) -> Vec<f64> {
        let cat = self.space.categorical();
        let mut x: Vec<Vec<f64>> = Vec::new();
        let mut y: Vec<f64> = Vec::new();
        for t in self.trials.iter().filter(|t| !t.losses.is_empty()) {
            x.push(t.u.clone());
            y.push(t.mean_all());
        }
        let best = y.iter().copied().fold(f64::INFINITY, f64::min);
        for l in liars {
            x.push(l.clone());
            y.push(best);
        }
        let forest = match Forest::fit(&x, &y, &cat, self.settings.trees, self.rng.random()) {
            Ok(f) => f,
            Err(_) => return self.random_point(),
        };
        let ei = |u: &[f64]| {
            let (m, s) = forest.predict(u, &cat);
            expected_improvement(best, m, s)
        };
        // Many random candidates, then local search from the best of them and of
        // the evaluated points.
        let mut scored: Vec<(f64, Vec<f64>)> = (0..self.settings.candidates)
            .map(|_| {
                let u = self.random_point();
                (ei(&u), u)
            })
            .collect();
        scored.extend(x.iter().map(|u| (ei(u), u.clone())));
        scored.sort_by(|a, b| b.0.total_cmp(&a.0));
        let starts: Vec<(f64, Vec<f64>)> = scored.iter().take(self.settings.local_starts).cloned().collect();
        let mut best_point = scored[0].clone();
        for (mut value, mut u) in starts {
            // First-improvement hill climbing over one coordinate at a time.
            let mut stale = 0;
            while stale < 2 * self.space.dims() {
                let c = self.rng.random_range(0..self.space.dims());
                let v = self.space.neighbour(&u, c, 0.1, &mut self.rng);
                let e = ei(&v);
                if e > value {
                    (value, u) = (e, v);
                    stale = 0;
                } else {
                    stale += 1;
                }
            }
            if value > best_point.0 {
                best_point = (value, u);
            }
        }
        best_point.1
    }
}

#[cfg(test)]
mod tests;
