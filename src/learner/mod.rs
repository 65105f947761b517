//! Growing-batch fitted-Q iteration (thesis Alg. 1 and 3; spec §5): one executor for
//! every learner. Each training episode adds its transitions to the batch; then one Q
//! iteration recomputes every target from the current Q-function and refits the
//! readout; then the greedy policy is tested. What differs between ESFQ and the NFQ
//! baselines is only the [`Memory`] that turns the history into features.
//!
//! Targets: c + γ·min_a′ Q_k(z′, a′) for a transition that stays in the working
//! region or runs out of time (a horizon is not a terminal state), c alone for one
//! that ends in the goal or in failure.

use std::time::Instant;

use rand::Rng;
use rand_pcg::Pcg64;

use crate::config::RunConfig;
use crate::error::Result;
use crate::evaluation::{Policy, TestResult, TestSet, Trace, evaluate, greedy, scale_into, trace};
use crate::memory::Memory;
use crate::plant::{Dynamics, MAX_STATE_DIM, Plant, Region};
use crate::readout::{FitReport, QReadout};
use crate::rng::{Stream, stream};

mod hints;
mod record;

pub use record::{EpisodeRecord, FirstReaching, HeldOutRecord, Outcome, RunRecord, Timing, Weights};

/// Receives progress from a run, without touching it (argmin-style observers).
pub trait Observer {
    /// Called after every episode.
    fn episode(&mut self, _record: &EpisodeRecord, _of: usize) {}
}

/// An observer that does nothing.
impl Observer for () {}

/// A learner in the middle of a run: plant, memory, readout and the growing batch.
pub struct Learner {
    config: RunConfig,
    plant: Plant,
    memory: Memory,
    readout: QReadout,
    test_set: TestSet,
    /// The second test set and its episode length, when the config has one.
    second: Option<(TestSet, usize)>,
    /// Every feature row of every trajectory, row-major `rows × feature_dim`.
    rows: Vec<f64>,
    /// (row of z_t, action index); z_{t+1} is the next row.
    patterns: Vec<(usize, usize)>,
    costs: Vec<f64>,
    terminal: Vec<bool>,
    starts_rng: Pcg64,
    explore_rng: Pcg64,
    max_force: f64,
    /// The first `hints` patterns are hint-to-goal patterns (none without the option).
    hints: usize,
}

/// A learner's greedy policy driven one decision at a time ([`Learner::actor`]):
/// [`Actor::start`] at an episode's first state, then [`Actor::choose`] and
/// [`Actor::observe`] every cycle, as a test episode runs it.
pub struct Actor<'a> {
    config: &'a RunConfig,
    memory: &'a Memory,
    readout: &'a mut QReadout,
    actions: Vec<f64>,
    max_force: f64,
    tracker: Option<crate::memory::Tracker>,
    q: Vec<f64>,
}

impl Actor<'_> {
    /// The run config of the learner it acts for.
    pub fn config(&self) -> &RunConfig {
        self.config
    }

    /// Begin an episode at the scaled state `scaled`.
    pub fn start(&mut self, scaled: &[f64]) {
        self.tracker = Some(self.memory.start(scaled));
    }

    /// The greedy action's index in the plant's actions (the first of equal Q-values).
    pub fn choose(&mut self) -> usize {
        let t = self.tracker.as_ref().expect("Actor::start before choose");
        self.readout.q_values(t.features(), &mut self.q);
        greedy(&self.q)
    }

    /// The next scaled state, after the action of index `action` was chosen.
    pub fn observe(&mut self, scaled: &[f64], action: usize) {
        let t = self.tracker.as_mut().expect("Actor::start before observe");
        self.memory.observe(t, scaled, &[self.actions[action] / self.max_force]);
    }
}

struct Interaction {
    length: usize,
    outcome: Outcome,
    cost: f64,
    patterns: usize,
}

impl Learner {
    /// Draws of W the reservoir took (1 for the first draw, and for memories without
    /// a reservoir): the search counts a configuration whose first draw is nilpotent
    /// as failed, where a learning run draws again.
    pub fn reservoir_draws(&self) -> u32 {
        self.memory.reservoir_draws()
    }

    /// Build everything a run needs from its config.
    pub fn new(config: &RunConfig) -> Result<Self> {
        config.validate()?;
        let plant = config.plant.clone();
        let actions = plant.actions();
        let max_force = actions
            .iter()
            .fold(0.0f64, |m, a| m.max(a.abs()))
            .max(f64::MIN_POSITIVE);
        let memory = Memory::new(
            &config.memory,
            plant.state_dim(),
            config.delay,
            config.null_action / max_force,
            config.seed,
        )?
        .with_queue_start(config.delay_queue);
        let q_bound = config.costs.q_bound(config.gamma);
        let readout = QReadout::new(&config.readout, memory.feature_dim(), actions, q_bound, config.seed);
        let second = config
            .test
            .second
            .as_ref()
            .map(|t| (TestSet::draw_box(&plant, &t.start_box, t.size, t.seed), t.cycles));
        let mut learner = Learner {
            test_set: TestSet::draw(&plant, config.test.size, config.test.seed),
            second,
            config: config.clone(),
            plant,
            memory,
            readout,
            rows: Vec::new(),
            patterns: Vec::new(),
            costs: Vec::new(),
            terminal: Vec::new(),
            starts_rng: stream(config.seed, Stream::TrainingStarts),
            explore_rng: stream(config.seed, Stream::Exploration),
            max_force,
            hints: 0,
        };
        if let Some(h) = &config.hint_to_goal {
            learner.add_hints(h);
        }
        Ok(learner)
    }

    /// Run the whole protocol: `episodes` × (interaction, Q iteration, test).
    pub fn run(config: &RunConfig, observer: &mut dyn Observer) -> Result<RunRecord> {
        let mut learner = Learner::new(config)?;
        let screen = match &config.screen {
            Some(s) => Some(crate::screen::screen(config, s)?),
            None => None,
        };
        if let Some(rejected) = screen.as_ref().filter(|s| s.rejected.is_some()) {
            return Ok(RunRecord {
                learner: config.learner_name(),
                test_set: learner.test_set.clone(),
                episodes: Vec::new(),
                trace: None,
                held_out: None,
                reservoir_draws: learner.reservoir_draws(),
                screen: Some(rejected.clone()),
            });
        }
        let mut episodes = Vec::with_capacity(config.episodes);
        // (episode, goal reach on the test set, readout weights) of the best so far,
        // kept only when a held-out evaluation will need the policy.
        let mut best: Option<(usize, f64, Vec<f64>)> = None;
        // (episode, readout weights) of the first to reach the threshold, if asked.
        let threshold = config.test.held_out.as_ref().and_then(|h| h.first_reaching);
        let mut first: Option<(usize, Vec<f64>)> = None;
        for episode in 1..=config.episodes {
            let record = learner.episode(episode)?;
            observer.episode(&record, config.episodes);
            if let Some(t) = threshold
                && first.is_none()
                && record.test.goal_reach_pct >= t
            {
                first = Some((episode, learner.readout.weights()));
            }
            let tie = config.test.best_tie;
            if config.test.held_out.is_some()
                && best
                    .as_ref()
                    .is_none_or(|b| tie.replaces(record.test.goal_reach_pct, b.1))
            {
                best = Some((episode, record.test.goal_reach_pct, learner.readout.weights()));
            }
            episodes.push(record);
        }
        let trace = config.trace_start.map(|i| learner.trace(i));
        // After training, so that it changes nothing the episodes recorded.
        let held_out = match (&config.test.held_out, best) {
            (Some(h), Some((best_episode, _, weights))) => {
                let starts = TestSet::draw(&learner.plant, h.size, h.seed);
                let last = learner.evaluate_on(&starts);
                let first_reaching = match (threshold, first) {
                    (Some(threshold), Some((episode, w))) => {
                        learner.readout.set_weights(&w)?;
                        Some(FirstReaching {
                            threshold,
                            episode,
                            held_out: learner.evaluate_on(&starts),
                        })
                    }
                    _ => None,
                };
                learner.readout.set_weights(&weights)?;
                let best = learner.evaluate_on(&starts);
                Some(HeldOutRecord {
                    best_episode,
                    best,
                    last,
                    best_weights: Weights(weights),
                    first_reaching,
                })
            }
            _ => None,
        };
        Ok(RunRecord {
            learner: config.learner_name(),
            test_set: learner.test_set.clone(),
            episodes,
            trace,
            held_out,
            reservoir_draws: learner.reservoir_draws(),
            screen,
        })
    }

    /// The greedy policy with the readout's current weights on `starts`.
    pub fn evaluate_on(&mut self, starts: &TestSet) -> TestResult {
        let (mut policy, _, config) = self.policy();
        evaluate(&mut policy, starts, &config.costs)
    }

    /// Replace the readout's weights (as a [`HeldOutRecord`] stores them), e.g. to
    /// evaluate a stored policy on other starts without training.
    pub fn set_readout_weights(&mut self, weights: &[f64]) -> Result<()> {
        self.readout.set_weights(weights)
    }

    /// One step of the protocol: a training episode, one Q iteration over the whole
    /// batch, and the greedy test. `episode` is only the number written in the record.
    pub fn episode(&mut self, episode: usize) -> Result<EpisodeRecord> {
        let t0 = Instant::now();
        let it = self.interact();
        let t1 = Instant::now();
        let (fit, fit_s) = self.q_iteration()?;
        let t2 = Instant::now();
        let test = self.test();
        let second_test = self.second_test();
        let t3 = Instant::now();
        Ok(EpisodeRecord {
            episode,
            train_length: it.length,
            train_outcome: it.outcome,
            train_cost: it.cost,
            patterns_added: it.patterns,
            batch_size: self.patterns.len() - self.hints,
            fit,
            test,
            second_test,
            timing: Timing {
                interaction_s: (t1 - t0).as_secs_f64(),
                q_iteration_s: (t2 - t1).as_secs_f64(),
                fit_s,
                test_s: (t3 - t2).as_secs_f64(),
            },
        })
    }

    /// Number of patterns in the batch (not counting hint-to-goal patterns).
    pub fn batch_size(&self) -> usize {
        self.patterns.len() - self.hints
    }

    /// One training episode with the current Q-function (greedy, or ε-greedy),
    /// appending its transitions to the batch.
    fn interact(&mut self) -> Interaction {
        let plant = &self.plant;
        let (n, f) = (plant.state_dim(), self.memory.feature_dim());
        let actions = plant.actions().to_vec();
        let mut start = [0.0; MAX_STATE_DIM];
        plant.sample_working_start(&mut self.starts_rng, &mut start[..n]);
        let rules = self.config.episode();
        let mut env = rules.env(plant.clone());
        env.reset(&start[..n]);
        let mut scaled = [0.0; MAX_STATE_DIM];
        scale_into(env.state(), plant.input_scale(), &mut scaled[..n]);
        let mut tracker = self.memory.start(&scaled[..n]);
        let row0 = self.rows.len() / f;
        self.rows.extend_from_slice(tracker.features());
        let mut q = vec![0.0; actions.len()];
        let (washout, before) = (self.memory.washout(), self.patterns.len());
        let mut cost = 0.0;
        let mut outcome = Outcome::Timeout;
        let mut length = 0;
        let mut last = Region::Working;
        for t in 0..rules.decisions() {
            self.readout.q_values(tracker.features(), &mut q);
            let mut a = greedy(&q);
            if self.config.epsilon > 0.0 && self.explore_rng.random::<f64>() < self.config.epsilon {
                a = self.explore_rng.random_range(0..actions.len());
            }
            let tr = env.step(actions[a]);
            let c = self.config.costs.of(tr.region);
            cost += c;
            length += 1;
            scale_into(env.state(), plant.input_scale(), &mut scaled[..n]);
            self.memory
                .observe(&mut tracker, &scaled[..n], &[actions[a] / self.max_force]);
            self.rows.extend_from_slice(tracker.features());
            let ends = rules.goal.ends(tr.region);
            if t >= washout {
                self.patterns.push((row0 + t, a));
                self.costs.push(c);
                self.terminal.push(ends);
            }
            last = tr.region;
            if ends {
                break;
            }
        }
        match last {
            Region::Goal => outcome = Outcome::Goal,
            Region::Failure => outcome = Outcome::Failure,
            Region::Working => {}
        }
        Interaction {
            length,
            outcome,
            cost,
            patterns: self.patterns.len() - before,
        }
    }

    /// One Q iteration over the whole batch: targets from the current Q, then a fit;
    /// also returns the fit's wall time [s].
    fn q_iteration(&mut self) -> Result<(FitReport, f64)> {
        if self.patterns.is_empty() {
            return Ok((FitReport::default(), 0.0));
        }
        let targets = self.targets();
        let start = Instant::now();
        let report = self.readout.fit(&self.rows, &self.patterns, &targets)?;
        Ok((report, start.elapsed().as_secs_f64()))
    }

    /// Every pattern's target under the current Q-function.
    fn targets(&mut self) -> Vec<f64> {
        let f = self.memory.feature_dim();
        let na = self.plant.actions().len();
        let total_rows = self.rows.len() / f;
        // min_a′ Q(z, a′) for every row, in chunks to bound the scratch size.
        const CHUNK: usize = 4096;
        let mut min_q = vec![0.0; total_rows];
        let mut q = vec![0.0; CHUNK * na];
        for (c, rows) in self.rows.chunks(CHUNK * f).enumerate() {
            let m = rows.len() / f;
            self.readout.q_values(rows, &mut q[..m * na]);
            for (i, qa) in q[..m * na].chunks_exact(na).enumerate() {
                min_q[c * CHUNK + i] = qa.iter().copied().fold(f64::INFINITY, f64::min);
            }
        }
        let gamma = self.config.gamma;
        self.patterns
            .iter()
            .zip(self.costs.iter().zip(&self.terminal))
            .map(|(&(row, _), (&c, &term))| if term { c } else { c + gamma * min_q[row + 1] })
            .collect()
    }

    /// How much the current Q-function separates the actions on the batch's states:
    /// (mean over the patterns' states of max_a Q − min_a Q, mean of |Q|). A diagnostic,
    /// not part of a run's record: a small gap against the values means the greedy
    /// choice rests on differences the readout may not resolve.
    pub fn action_gap(&mut self) -> (f64, f64) {
        let (f, na) = (self.memory.feature_dim(), self.plant.actions().len());
        let (mut gap, mut size, mut n) = (0.0, 0.0, 0usize);
        let mut q = vec![0.0; na];
        for &(row, _) in &self.patterns[self.hints..] {
            self.readout.q_values(&self.rows[row * f..(row + 1) * f], &mut q);
            let (lo, hi) = q
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
            gap += hi - lo;
            size += q.iter().map(|v| v.abs()).sum::<f64>() / na as f64;
            n += 1;
        }
        let n = n.max(1) as f64;
        (gap / n, size / n)
    }

    /// The greedy run of the current policy from test start `index`, recorded.
    pub fn trace(&mut self, index: usize) -> Trace {
        let (mut policy, tests, config) = self.policy();
        trace(&mut policy, tests, index, &config.costs)
    }

    /// The greedy policy on the second test set, under the run's rules but its own
    /// episode length.
    fn second_test(&mut self) -> Option<TestResult> {
        let (starts, cycles) = self.second.clone()?;
        let (mut policy, _, config) = self.policy();
        policy.episode.cycles = cycles;
        Some(evaluate(&mut policy, &starts, &config.costs))
    }

    /// The greedy policy on the fixed test set.
    fn test(&mut self) -> TestResult {
        let (mut policy, tests, config) = self.policy();
        evaluate(&mut policy, tests, &config.costs)
    }

    /// The readout's greedy policy (its current weights) acting one cycle at a time
    /// on its own memory's features: a learned behaviour for task probes
    /// (`crate::probe`). The delay and queue start are the run config's.
    pub fn actor(&mut self) -> Actor<'_> {
        let na = self.plant.actions().len();
        Actor {
            config: &self.config,
            memory: &self.memory,
            readout: &mut self.readout,
            actions: self.plant.actions().to_vec(),
            max_force: self.max_force,
            tracker: None,
            q: vec![0.0; na],
        }
    }

    /// The current greedy policy, with the test set and config it is tested under.
    fn policy(&mut self) -> (Policy<'_>, &TestSet, &RunConfig) {
        let policy = Policy {
            plant: &self.plant,
            episode: self.config.episode(),
            memory: &self.memory,
            readout: &mut self.readout,
        };
        (policy, &self.test_set, &self.config)
    }
}

#[cfg(test)]
mod tests;
