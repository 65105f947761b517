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
use serde::{Deserialize, Serialize};

use crate::config::RunConfig;
use crate::error::Result;
use crate::evaluation::{Policy, TestResult, TestSet, Trace, evaluate, greedy, scale_into, trace};
use crate::memory::Memory;
use crate::plant::{Dynamics, MAX_STATE_DIM, Plant, Region};
use crate::readout::{FitReport, QReadout};
use crate::rng::{Stream, stream};

/// How a training episode ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// Entered the goal (under a non-terminal goal: was inside it at the last cycle).
    Goal,
    /// Left the working region.
    Failure,
    /// Ran out of cycles.
    Timeout,
}

/// Wall time of the phases of one episode [s]. Not part of the results: it is the
/// only thing that differs between two runs of one config.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct Timing {
    /// The training episode.
    pub interaction_s: f64,
    /// The Q iteration (targets and fit).
    pub q_iteration_s: f64,
    /// The part of the Q iteration spent in the readout's fit (for the MLP: packing
    /// the batch once, then the Rprop epochs).
    #[serde(default)]
    pub fit_s: f64,
    /// The test rollouts.
    pub test_s: f64,
}

/// Everything recorded after one training episode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeRecord {
    /// 1-based episode number.
    pub episode: usize,
    /// Cycles of the training episode.
    pub train_length: usize,
    /// How the training episode ended.
    pub train_outcome: Outcome,
    /// Summed cost of the training episode.
    pub train_cost: f64,
    /// Patterns this episode added (its length minus the washout, at least 0): an
    /// episode that fails before the washout is over teaches nothing.
    pub patterns_added: usize,
    /// Patterns in the batch after this episode (not counting hint-to-goal patterns).
    pub batch_size: usize,
    /// Readout fit quality of this Q iteration (MLP only; 0 for ridge).
    pub fit: FitReport,
    /// Greedy test result after the Q iteration.
    pub test: TestResult,
    /// The same policy on the second test set (`test.second`), when the config has one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub second_test: Option<TestResult>,
    /// Wall time.
    pub timing: Timing,
}

/// The full record of one run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    /// Learner name (`esfq`, `nfq-delay-line`, …).
    pub learner: String,
    /// The test starts used after every episode.
    pub test_set: TestSet,
    /// One record per training episode.
    pub episodes: Vec<EpisodeRecord>,
    /// The final policy's greedy run from `trace_start`, when the config asks for it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trace: Option<Trace>,
    /// The best and the final policy on the held-out starts, when the config asks for
    /// them (`test.held_out`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub held_out: Option<HeldOutRecord>,
    /// Draws of the reservoir's W, when more than one: the first was nilpotent and
    /// could not be rescaled ([`crate::esn::Reservoir::generate_redrawing`]). Left out
    /// at 1, so a record of a first draw reads as before.
    #[serde(default = "one", skip_serializing_if = "is_one")]
    pub reservoir_draws: u32,
    /// With `screen` in the config: what the screen measured of the reservoir, and
    /// whether the run stopped there (then `episodes` is empty).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub screen: Option<crate::screen::ScreenRecord>,
}

fn one() -> u32 {
    1
}

fn is_one(n: &u32) -> bool {
    *n == 1
}

/// The held-out evaluation of one run: the policy a "best test" figure picks, and the
/// final one, on starts that picked neither.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HeldOutRecord {
    /// The episode whose policy reached the most goals on the test set (the first of
    /// equals): the one every best-run figure reports.
    pub best_episode: usize,
    /// That policy on the held-out starts.
    pub best: TestResult,
    /// The policy after the last episode on the held-out starts.
    pub last: TestResult,
    /// The best episode's readout parameters ([`QReadout::weights`]); with the run's
    /// config (which rebuilds the memory) they are the whole policy, so it can be
    /// evaluated on other starts without training again.
    pub best_weights: Weights,
    /// With `test.held_out.first_reaching`: the first episode whose test reached the
    /// threshold, and its policy on the held-out starts (absent when none did, and in
    /// runs without the option).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub first_reaching: Option<FirstReaching>,
}

/// The first policy to reach a goal-reach threshold on the test set, judged again on
/// the held-out starts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FirstReaching {
    /// The threshold [%] (`test.held_out.first_reaching`).
    pub threshold: f64,
    /// The first episode whose test reached it.
    pub episode: usize,
    /// That episode's policy on the held-out starts.
    pub held_out: TestResult,
}

/// Readout parameters stored bit for bit: little-endian f64, base64.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Weights(pub Vec<f64>);

impl Serialize for Weights {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use base64::Engine;
        let bytes: Vec<u8> = self.0.iter().flat_map(|w| w.to_le_bytes()).collect();
        s.serialize_str(&base64::engine::general_purpose::STANDARD.encode(bytes))
    }
}

impl<'de> Deserialize<'de> for Weights {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        use base64::Engine;
        let text = String::deserialize(d)?;
        let bytes = base64::engine::general_purpose::STANDARD
            .decode(text.as_bytes())
            .map_err(serde::de::Error::custom)?;
        if bytes.len() % 8 != 0 {
            return Err(serde::de::Error::custom("weights: not a whole number of f64"));
        }
        Ok(Weights(
            bytes
                .chunks_exact(8)
                .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
                .collect(),
        ))
    }
}

impl RunRecord {
    /// The record without wall times: what must be bitwise identical between runs.
    pub fn without_timing(&self) -> RunRecord {
        let mut r = self.clone();
        r.episodes.iter_mut().for_each(|e| e.timing = Timing::default());
        r
    }

    /// Largest goal-reach % over episodes.
    pub fn max_goal_reach(&self) -> f64 {
        self.episodes.iter().map(|e| e.test.goal_reach_pct).fold(0.0, f64::max)
    }
}

/// The draws of a run's hint-to-goal patterns, from their own stream of the run's
/// seed: the goal states (as drawn, and scaled for the learner) and `k` scaled forces
/// per state, each uniform over the plant's forces.
fn hint_draws(
    plant: &Plant,
    h: &crate::config::HintToGoal,
    seed: u64,
    k: usize,
    max_force: f64,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let (n, na) = (plant.state_dim(), plant.actions().len());
    let mut rng = stream(seed, Stream::HintToGoal);
    let mut raw = vec![0.0; h.states * n];
    let mut scaled = vec![0.0; h.states * n];
    let mut actions = Vec::with_capacity(h.states * k);
    for (s, z) in raw.chunks_exact_mut(n).zip(scaled.chunks_exact_mut(n)) {
        plant.sample_goal(&mut rng, h.velocity_fraction, s);
        scale_into(s, plant.input_scale(), z);
        for _ in 0..k {
            actions.push(plant.actions()[rng.random_range(0..na)] / max_force);
        }
    }
    (raw, scaled, actions)
}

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

    /// Put the hint-to-goal patterns at the head of the batch, where every Q iteration
    /// fits them: `h.states` goal states, each with a pattern for every action, a
    /// terminal one of cost 0, so that its target is 0 whatever the Q-function says.
    fn add_hints(&mut self, h: &crate::config::HintToGoal) {
        let na = self.plant.actions().len();
        let (_, states, actions) = hint_draws(
            &self.plant,
            h,
            self.config.seed,
            self.memory.hint_actions(),
            self.max_force,
        );
        self.rows = self.memory.hint_features(&states, &actions, self.config.cycles());
        for i in 0..h.states {
            for a in 0..na {
                self.patterns.push((i, a));
                self.costs.push(0.0);
                self.terminal.push(true);
            }
        }
        self.hints = self.patterns.len();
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
mod tests {
    use super::*;

    /// The held-out evaluation runs after training and changes nothing the episodes
    /// recorded; its stored weights restore the best episode's policy exactly, for
    /// every readout kind.
    #[test]
    fn the_held_out_evaluation_restores_the_best_policy_and_leaves_training_alone() {
        for readout in [
            "kind = \"mlp\"",
            "kind = \"mlp\"\nprecision = \"f64\"",
            "kind = \"ridge\"",
        ] {
            let mut c = RunConfig::from_toml(&format!(
                "delay = 1\nepisodes = 6\n[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"delay_line\"\n[readout]\n{readout}\n"
            ))
            .unwrap();
            c.test.size = 30;
            if let crate::readout::ReadoutConfig::Mlp(m) = &mut c.readout {
                m.epochs = 40;
            }
            let plain = Learner::run(&c, &mut ()).unwrap();
            assert!(plain.held_out.is_none());
            c.test.held_out = Some(crate::config::HeldOutConfig {
                size: 50,
                seed: 99,
                first_reaching: None,
            });
            let with = Learner::run(&c, &mut ()).unwrap();
            assert_eq!(
                plain.without_timing().episodes,
                with.without_timing().episodes,
                "{readout}"
            );
            let h = with.held_out.clone().expect("asked for");
            // The best episode is the first one at the maximum.
            let first_max = with
                .episodes
                .iter()
                .find(|e| e.test.goal_reach_pct == with.max_goal_reach())
                .unwrap()
                .episode;
            assert_eq!(h.best_episode, first_max, "{readout}");
            // The stored weights, in a learner that never trained, give the same result.
            let starts = TestSet::draw(&c.plant, 50, 99);
            let mut fresh = Learner::new(&c).unwrap();
            fresh.set_readout_weights(&h.best_weights.0).unwrap();
            assert_eq!(fresh.evaluate_on(&starts), h.best, "{readout}");
            // And they survive the cell file's JSON bit for bit.
            let back: HeldOutRecord = serde_json::from_str(&serde_json::to_string(&h).unwrap()).unwrap();
            assert_eq!(back, h);
            assert!(fresh.set_readout_weights(&h.best_weights.0[1..]).is_err());
        }
    }

    /// `test.held_out.first_reaching` evaluates the first policy to reach the threshold
    /// on the held-out starts, exactly as the stored weights of that episode would, and
    /// changes nothing else in the record; absent, it leaves no trace in config or record.
    #[test]
    fn the_first_policy_to_reach_a_threshold_is_judged_on_the_held_out_starts() {
        let mut c = RunConfig::from_toml(
            "delay = 0\nepisodes = 8\n[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"augmented_state\"\n[test.held_out]\nsize = 40\nseed = 7\n",
        )
        .unwrap();
        c.test.size = 10;
        if let crate::readout::ReadoutConfig::Mlp(m) = &mut c.readout {
            m.epochs = 10;
        }
        assert!(!c.to_toml().contains("first_reaching"));
        let plain = Learner::run(&c, &mut ()).unwrap();
        assert!(plain.held_out.as_ref().unwrap().first_reaching.is_none());
        assert!(!serde_json::to_string(&plain).unwrap().contains("first_reaching"));
        // A threshold the run reaches: its best test.
        let t = plain.max_goal_reach();
        assert!(t > 0.0, "the test needs a run that reaches some goal");
        c.test.held_out.as_mut().unwrap().first_reaching = Some(t);
        let with = Learner::run(&c, &mut ()).unwrap();
        assert_eq!(plain.without_timing().episodes, with.without_timing().episodes);
        let h = with.held_out.clone().unwrap();
        let f = h.first_reaching.clone().expect("reached");
        let first = with
            .episodes
            .iter()
            .find(|e| e.test.goal_reach_pct >= t)
            .unwrap()
            .episode;
        assert_eq!((f.threshold, f.episode), (t, first));
        // The best-episode record is untouched by it.
        let ph = plain.held_out.unwrap();
        assert_eq!(
            (ph.best_episode, &ph.best, &ph.last),
            (h.best_episode, &h.best, &h.last)
        );
        // At the first of the best episodes the two policies are one.
        if f.episode == h.best_episode {
            assert_eq!(f.held_out, h.best);
        }
        // A threshold no episode reaches records nothing.
        c.test.held_out.as_mut().unwrap().first_reaching = Some(100.0);
        if with.max_goal_reach() < 100.0 {
            assert!(
                Learner::run(&c, &mut ())
                    .unwrap()
                    .held_out
                    .unwrap()
                    .first_reaching
                    .is_none()
            );
        }
        c.test.held_out.as_mut().unwrap().first_reaching = Some(0.0);
        assert!(c.validate().unwrap_err().to_string().contains("first_reaching"));
    }

    /// `test.best_tie = "last"` moves the held-out evaluation to the last episode at
    /// the best test score and leaves training bit for bit alone; at its default it
    /// is absent from the serialised config (no cell re-keyed).
    #[test]
    fn the_best_tie_rule_picks_the_last_equal_episode_and_changes_no_training() {
        let mut c = RunConfig::from_toml(
            "delay = 1\nepisodes = 12\n[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"augmented_state\"\n[test.held_out]\nsize = 40\nseed = 7\n",
        )
        .unwrap();
        c.test.size = 10;
        if let crate::readout::ReadoutConfig::Mlp(m) = &mut c.readout {
            m.epochs = 10;
        }
        assert!(!c.to_toml().contains("best_tie"));
        let first = Learner::run(&c, &mut ()).unwrap();
        c.test.best_tie = crate::config::BestTie::Last;
        assert!(c.to_toml().contains("best_tie = \"last\""));
        let last = Learner::run(&c, &mut ()).unwrap();
        assert_eq!(first.without_timing().episodes, last.without_timing().episodes);
        let max = first.max_goal_reach();
        let at_max: Vec<usize> = first
            .episodes
            .iter()
            .filter(|e| e.test.goal_reach_pct == max)
            .map(|e| e.episode)
            .collect();
        assert!(at_max.len() >= 2, "the test needs a tie at the best score: {at_max:?}");
        assert_eq!(first.held_out.unwrap().best_episode, at_max[0]);
        assert_eq!(last.held_out.unwrap().best_episode, *at_max.last().unwrap());
    }

    /// The test rollout steps its episodes as one batch and drops the finished ones;
    /// each episode must come out as if it ran alone (the readout's and the memory's
    /// rows never mix), bitwise, for every memory and readout kind.
    #[test]
    fn a_test_episode_does_not_depend_on_the_others_in_its_batch() {
        let memories = [
            "kind = \"reservoir\"\nwashout = 1",
            "kind = \"reservoir\"\nwashout = 1\naction_feedback = true",
            "kind = \"delay_line\"",
            "kind = \"augmented_state\"",
        ];
        let readouts = [
            "kind = \"mlp\"",
            "kind = \"mlp\"\nprecision = \"f64\"",
            "kind = \"ridge\"",
        ];
        for memory in memories {
            for readout in readouts {
                let mut c = RunConfig::from_toml(&format!(
                    "delay = 2\nepisodes = 3\n[plant]\nkind = \"cartpole\"\n[memory]\n{memory}\n[readout]\n{readout}\n"
                ))
                .unwrap();
                c.test.size = 40;
                if let crate::readout::ReadoutConfig::Mlp(m) = &mut c.readout {
                    m.epochs = 30;
                }
                let mut learner = Learner::new(&c).unwrap();
                for e in 1..=3 {
                    learner.episode(e).unwrap();
                }
                let (mut policy, tests, config) = learner.policy();
                let together = evaluate(&mut policy, tests, &config.costs);
                let (mut goal, mut failure, mut cost, mut length) = (0.0, 0.0, 0.0, 0.0);
                for start in &tests.starts {
                    let alone = TestSet {
                        starts: vec![start.clone()],
                    };
                    let r = evaluate(&mut policy, &alone, &config.costs);
                    goal += r.goal_reach_pct / 100.0;
                    failure += r.failure_pct / 100.0;
                    cost += r.mean_cost;
                    length += r.mean_length;
                }
                let n = tests.starts.len() as f64;
                let what = format!("{memory} / {readout}");
                assert_eq!(together.goal_reach_pct, 100.0 * goal / n, "{what}");
                assert_eq!(together.failure_pct, 100.0 * failure / n, "{what}");
                assert_eq!(together.mean_cost.to_bits(), (cost / n).to_bits(), "{what}");
                assert_eq!(together.mean_length, length / n, "{what}");
                assert!(
                    together.mean_length < config.cycles() as f64,
                    "{what}: some episodes end early"
                );
            }
        }
    }

    #[test]
    fn action_gap_is_the_mean_spread_of_the_q_values_over_the_batch() {
        let config = RunConfig::from_toml(
            "delay = 1\nepisodes = 2\n[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"augmented_state\"\n\
             [readout]\nkind = \"mlp\"\nepochs = 5\n",
        )
        .unwrap();
        let mut learner = Learner::new(&config).unwrap();
        for e in 1..=2 {
            learner.episode(e).unwrap();
        }
        let (gap, size) = learner.action_gap();
        // The same from one batched evaluation of every pattern's state.
        let f = learner.memory.feature_dim();
        let states: Vec<f64> = learner
            .patterns
            .iter()
            .flat_map(|&(r, _)| learner.rows[r * f..(r + 1) * f].to_vec())
            .collect();
        let mut q = vec![0.0; learner.patterns.len() * 2];
        learner.readout.q_values(&states, &mut q);
        let n = learner.patterns.len() as f64;
        let want_gap = q.chunks(2).map(|p| (p[0] - p[1]).abs()).sum::<f64>() / n;
        let want_size = q.chunks(2).map(|p| (p[0].abs() + p[1].abs()) / 2.0).sum::<f64>() / n;
        assert!((gap - want_gap).abs() < 1e-12 && (size - want_size).abs() < 1e-12);
        assert!(gap > 0.0 && size > 0.0);
    }

    /// Every stored pattern (z_t, a_t, c_t, z_{t+1}) of a delayed episode must be what
    /// the delayed plant did: replaying the stored actions through a fresh delayed plant
    /// from the stored first state gives the stored next states, costs and terminal
    /// flags, and the actions in flight recorded in z_{t+1} are the queue's. Run at
    /// d = 1 and 3 with the augmented state, whose features expose both the state and
    /// the pending actions, and at d = 2 with the delay line, under each reading of the
    /// queue's start.
    #[test]
    fn delayed_episodes_are_stored_as_the_plant_ran_them() {
        use crate::plant::QueueStart;
        for queue in [QueueStart::NullAction, QueueStart::Wait, QueueStart::FirstChoice] {
            for (delay, memory) in [(1, "augmented_state"), (3, "augmented_state"), (2, "delay_line")] {
                let mut config = RunConfig::from_toml(&format!(
                    "delay = {delay}\nepisodes = 3\nepsilon = 0.5\n[plant]\nkind = \"cartpole\"\n\
                     [memory]\nkind = \"{memory}\"\n[readout]\nkind = \"mlp\"\nepochs = 5\n"
                ))
                .unwrap();
                config.delay_queue = queue;
                let what = format!("{queue:?}, d = {delay}, {memory}");
                let mut learner = Learner::new(&config).unwrap();
                for episode in 1..=3 {
                    learner.episode(episode).unwrap();
                }
                let (n, f) = (learner.plant.state_dim(), learner.memory.feature_dim());
                let scale = learner.plant.input_scale().to_vec();
                let actions = learner.plant.actions().to_vec();
                let row = |i: usize| &learner.rows[i * f..(i + 1) * f];
                // A pattern whose row does not follow the previous one's starts an episode
                // (the washout is 0, and each episode also stores its final next state).
                let mut env = config.episode().env(learner.plant.clone());
                let mut episodes = 0;
                let mut waited = 0;
                for (k, &(r, a)) in learner.patterns.iter().enumerate() {
                    if k == 0 || learner.patterns[k - 1].0 + 1 != r {
                        let s0: Vec<f64> = row(r)[..n].iter().zip(&scale).map(|(x, s)| x / s).collect();
                        env.reset(&s0);
                        episodes += 1;
                    }
                    let before = env.state().to_vec();
                    let tr = env.step(actions[a]);
                    if tr.applied_force.is_none() {
                        waited += 1;
                        assert_eq!(env.state(), &before[..], "{what}: the plant stood still");
                    }
                    let next = row(r + 1);
                    for (j, (&x, &s)) in env.state().iter().zip(&scale).enumerate() {
                        assert!(
                            (next[j] - x * s).abs() <= 1e-12 * (1.0 + x.abs()),
                            "{what}, pattern {k}: z_(t+1) is not the state the plant reached"
                        );
                    }
                    if memory == "augmented_state" {
                        let mut in_flight: Vec<f64> = env
                            .delay()
                            .pending()
                            .collect::<Vec<_>>()
                            .iter()
                            .rev()
                            .map(|p| p / learner.max_force)
                            .collect();
                        // A waiting queue not yet full: the empty slots hold the null action.
                        in_flight.resize(delay, config.null_action);
                        assert_eq!(
                            &next[n..],
                            &in_flight[..],
                            "{what}: z_(t+1) holds the actions in flight"
                        );
                    }
                    assert_eq!(learner.costs[k], config.costs.of(tr.region), "pattern {k}");
                    assert_eq!(learner.terminal[k], tr.region.is_terminal(), "pattern {k}");
                }
                assert_eq!(episodes, 3, "{what}: three episodes");
                let expect_wait = if queue == QueueStart::Wait { 3 * delay } else { 0 };
                assert_eq!(waited, expect_wait, "{what}: d waiting cycles per episode");
            }
        }
    }

    fn config(text: &str) -> RunConfig {
        let mut c = RunConfig::from_toml(&format!("{text}\n[plant]\nkind = \"cartpole\"\n")).unwrap();
        c.test.size = 20;
        if let crate::readout::ReadoutConfig::Mlp(m) = &mut c.readout {
            m.epochs = 5;
        }
        c
    }

    /// Hint-to-goal patterns for every memory: as many as asked (one per action for
    /// each state), at the head of the batch, terminal with cost 0 so that their
    /// target is 0, their states inside the goal, and the features what the memory
    /// holds for that state held still.
    #[test]
    fn hint_patterns_lie_in_the_goal_with_target_zero_for_every_action_and_memory() {
        let memories = [
            "kind = \"reservoir\"\nwashout = 1",
            "kind = \"reservoir\"\nwashout = 1\naction_feedback = true",
            "kind = \"delay_line\"",
            "kind = \"delay_line\"\nlength = 0",
            "kind = \"augmented_state\"",
        ];
        for memory in memories {
            let mut c = config(&format!(
                "delay = 3\nepisodes = 2\n[memory]\n{memory}\n[hint_to_goal]\nstates = 12\n"
            ));
            let mut learner = Learner::new(&c).unwrap();
            let (n, f, na) = (learner.plant.state_dim(), learner.memory.feature_dim(), 2);
            assert_eq!((learner.hints, learner.patterns.len()), (24, 24), "{memory}");
            assert_eq!(learner.rows.len(), 12 * f, "{memory}: one feature row per hint state");
            for (k, &(row, a)) in learner.patterns.iter().enumerate() {
                assert_eq!((row, a), (k / na, k % na), "{memory}: every action of every state");
                assert!(learner.terminal[k] && learner.costs[k] == 0.0, "{memory}");
            }
            let k = learner.memory.hint_actions();
            let h = c.hint_to_goal.clone().unwrap();
            let (raw, scaled, actions) = hint_draws(&learner.plant, &h, c.seed, k, learner.max_force);
            for i in 0..12 {
                let (s, u) = (&raw[i * n..(i + 1) * n], &scaled[i * n..(i + 1) * n]);
                let z = &learner.rows[i * f..(i + 1) * f];
                assert_eq!(learner.plant.region(s), Region::Goal, "{memory}: {s:?}");
                assert!(s[1].abs() <= 1.0 && s[3].abs() <= 1.0, "{memory}: ±1 (rad|m)/s");
                let a = &actions[i * k..(i + 1) * k];
                match learner.memory.reservoir() {
                    None if memory.contains("delay_line") => {
                        assert!(z.chunks(n).all(|c| c == u), "{memory}: the state repeated")
                    }
                    None => {
                        assert_eq!(
                            (&z[..n], &z[n..]),
                            (u, a),
                            "{memory}: the state and the forces in flight"
                        );
                        assert!(a.len() == 3 && a.iter().all(|x| x.abs() == 1.0), "{memory}");
                    }
                    Some(r) => {
                        // The reservoir run from an episode's start on the input held for
                        // the episode's 200 cycles (with feedback, the first input carries
                        // the null action), and then settled: one more step barely moves it.
                        let held: Vec<f64> = u.iter().chain(a).copied().collect();
                        let first: Vec<f64> = u.iter().copied().chain(a.iter().map(|_| 0.0)).collect();
                        let inputs: Vec<f64> = first
                            .iter()
                            .chain(held.iter().cycle().take(199 * held.len()))
                            .copied()
                            .collect();
                        let run = r.run(&inputs);
                        let last = &run[run.len() - f..];
                        assert!(z.iter().zip(last).all(|(x, y)| (x - y).abs() < 1e-12), "{memory}");
                        let again = r.run(&inputs.iter().chain(&held).copied().collect::<Vec<_>>());
                        let moved = again[again.len() - f..]
                            .iter()
                            .zip(z)
                            .map(|(x, y)| (x - y).abs())
                            .fold(0.0, f64::max);
                        assert!(moved < 1e-9, "{memory}: settled, moved {moved:e}");
                    }
                }
            }
            // The targets of the hint patterns stay 0 after learning has begun.
            for e in 1..=2 {
                learner.episode(e).unwrap();
            }
            let targets = learner.targets();
            assert!(targets[..24].iter().all(|&t| t == 0.0), "{memory}");
            assert!(
                targets[24..].iter().any(|&t| t != 0.0),
                "{memory}: real patterns follow"
            );
            assert_eq!(learner.batch_size(), learner.patterns.len() - 24);
            // Without the option, no hint pattern and the same serialised config as before.
            c.hint_to_goal = None;
            assert_eq!(Learner::new(&c).unwrap().patterns.len(), 0);
        }
    }

    /// Under a non-terminal goal a cycle inside the goal costs the goal cost and ends
    /// nothing; only a failure is terminal. The test metric is the share of starts
    /// inside the goal at the last cycle, beside the share that entered it and the
    /// share of cycles spent inside, each checked start by start against its trace.
    #[test]
    fn a_non_terminal_goal_costs_nothing_ends_nothing_and_is_judged_at_the_end() {
        let mut c = config(
            "episodes = 4\nepsilon = 0.3\ngoal = \"non_terminal\"\n[memory]\nkind = \"delay_line\"\nlength = 0\n",
        );
        // A goal wide enough that training and tests pass through it.
        if let Plant::CartPole(p) = &mut c.plant {
            p.goal_theta = 0.2;
            p.goal_x = 1.0;
        }
        let mut learner = Learner::new(&c).unwrap();
        for e in 1..=4 {
            learner.episode(e).unwrap();
        }
        let (n, f) = (learner.plant.state_dim(), learner.memory.feature_dim());
        let scale = learner.plant.input_scale().to_vec();
        let mut inside = 0;
        for (k, &(r, _)) in learner.patterns.iter().enumerate() {
            let next: Vec<f64> = learner.rows[(r + 1) * f..(r + 1) * f + n]
                .iter()
                .zip(&scale)
                .map(|(x, s)| x / s)
                .collect();
            match learner.plant.region(&next) {
                Region::Goal => {
                    inside += 1;
                    assert!(!learner.terminal[k] && learner.costs[k] == c.costs.goal, "pattern {k}");
                }
                Region::Failure => assert!(learner.terminal[k] && learner.costs[k] == c.costs.failure),
                Region::Working => assert!(!learner.terminal[k] && learner.costs[k] == c.costs.step),
            }
        }
        assert!(inside > 0, "training passed through the goal");
        let decisions = c.episode().decisions() as f64;
        let (mut at_end, mut entered) = (0, 0);
        for i in 0..c.test.size {
            let t = learner.trace(i);
            let alone = TestSet {
                starts: vec![learner.test_set.starts[i].clone()],
            };
            let r = learner.evaluate_on(&alone);
            let in_goal = t.states[1..]
                .iter()
                .filter(|s| learner.plant.region(s) == Region::Goal)
                .count();
            let end = t.end == Region::Goal;
            assert_eq!(r.goal_reach_pct, if end { 100.0 } else { 0.0 }, "start {i}");
            assert_eq!(r.entered_goal_pct, Some(if in_goal > 0 { 100.0 } else { 0.0 }));
            assert_eq!(r.goal_time_pct, Some(100.0 * in_goal as f64 / decisions), "start {i}");
            assert!(t.end == Region::Failure || t.chosen_force.len() == decisions as usize);
            at_end += usize::from(end);
            entered += usize::from(in_goal > 0);
        }
        let all = learner.test();
        let size = c.test.size as f64;
        assert_eq!(all.goal_reach_pct, 100.0 * at_end as f64 / size);
        assert_eq!(all.entered_goal_pct, Some(100.0 * entered as f64 / size));
        assert!(entered > 0, "some test runs enter the goal");
        // Under the thesis' reading the new fields stay out of the record.
        c.goal = crate::plant::GoalReading::Terminal;
        let r = Learner::new(&c).unwrap().test();
        assert_eq!((r.entered_goal_pct, r.goal_time_pct), (None, None));
        assert!(!serde_json::to_string(&r).unwrap().contains("goal_time"));
    }

    /// The second test set: its starts are drawn from its own box, every episode
    /// records the policy on it with its own episode length, and it changes nothing
    /// else the run records.
    #[test]
    fn a_second_test_runs_after_every_episode_on_its_own_starts_and_length() {
        let mut c = config("episodes = 3\n[memory]\nkind = \"delay_line\"\nlength = 0\n");
        let plain = Learner::run(&c, &mut ()).unwrap();
        c.test.second = Some(crate::config::SecondTestConfig {
            size: 4,
            seed: 77,
            cycles: 30,
            start_box: vec![[-0.5, 0.5], [0.0, 0.0], [-1.0, 1.0], [0.0, 0.0]],
        });
        c.validate().unwrap();
        let with = Learner::run(&c, &mut ()).unwrap();
        let strip = |r: &RunRecord| {
            let mut r = r.without_timing();
            r.episodes.iter_mut().for_each(|e| e.second_test = None);
            r
        };
        assert_eq!(strip(&plain), strip(&with), "the first test and training are untouched");
        assert!(plain.episodes.iter().all(|e| e.second_test.is_none()));
        let starts = TestSet::draw_box(&c.plant, &c.test.second.as_ref().unwrap().start_box, 4, 77);
        assert!(
            starts
                .starts
                .iter()
                .all(|s| s[0].abs() <= 0.5 && s[2].abs() <= 1.0 && s[1] == 0.0)
        );
        assert!(
            starts.starts.iter().any(|s| s[2].abs() > 0.5),
            "x beyond the training box"
        );
        for e in &with.episodes {
            let r = e.second_test.expect("asked for");
            assert!(r.mean_length <= 30.0 && r.mean_length >= 1.0);
        }
        // The last episode's entry is the final policy on those starts, 30 cycles each.
        let mut learner = Learner::new(&c).unwrap();
        for e in 1..=3 {
            learner.episode(e).unwrap();
        }
        let (mut policy, _, config) = learner.policy();
        policy.episode.cycles = 30;
        let direct = evaluate(&mut policy, &starts, &config.costs);
        assert_eq!(with.episodes[2].second_test, Some(direct));
        // A box of the wrong dimension is refused, naming the field.
        c.test.second.as_mut().unwrap().start_box.pop();
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains("test.second.start_box") && e.contains("4 intervals"), "{e}");
    }
}
