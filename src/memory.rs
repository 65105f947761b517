//! What a learner sees of the past (spec §3, §5). The action delay makes the plant
//! state alone non-Markovian; each memory turns the observed history into a feature
//! vector for the readout:
//!
//! - [`MemoryConfig::Reservoir`]: the echo state network's state (ESFQ);
//! - [`MemoryConfig::DelayLine`]: s_t, s_{t−1}, …, s_{t−L} (delay-line NFQ; L = 0 is
//!   memoryless NFQ). Before the episode start the history repeats the first state;
//! - [`MemoryConfig::AugmentedState`]: s_t ⊕ a_{t−1} … a_{t−L}, the chosen actions
//!   still in flight (Katsikopoulos & Engelbrecht 2003); before the start, the null action.
//!
//! States enter scaled by the plant's `input_scale`, actions scaled by the largest
//! |force|. A memory tracks a batch of independent episodes at once, so the 100 test
//! rollouts advance together with one matrix product per step.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::esn::{Reservoir, ReservoirParams};
use crate::plant::QueueStart;

/// Which memory, with its parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum MemoryConfig {
    /// An echo state network.
    Reservoir(ReservoirParams),
    /// A tapped delay line of plant states (`delay-line` accepted too).
    #[serde(alias = "delay-line")]
    DelayLine {
        /// Number of past states L beside the current one; absent: the run's delay d
        /// (the delay is known to the learner).
        #[serde(default)]
        length: Option<usize>,
    },
    /// The current state and the last L chosen actions (`augmented-state` accepted too).
    #[serde(alias = "augmented-state")]
    AugmentedState {
        /// Number of past actions L; absent: the run's delay d.
        #[serde(default)]
        length: Option<usize>,
    },
}

impl Default for MemoryConfig {
    fn default() -> Self {
        MemoryConfig::Reservoir(ReservoirParams::default())
    }
}

impl MemoryConfig {
    /// Width of the feature vectors this memory will give for a plant of `state_dim`
    /// variables behind a delay of `delay` cycles, known without building it (a large
    /// reservoir costs seconds to draw): what [`Memory::feature_dim`] returns.
    pub fn feature_dim(&self, state_dim: usize, delay: usize) -> usize {
        match self {
            MemoryConfig::Reservoir(r) => r.size + if r.state_to_readout { state_dim } else { 0 },
            MemoryConfig::DelayLine { length } => (length.unwrap_or(delay) + 1) * state_dim,
            MemoryConfig::AugmentedState { length } => state_dim + length.unwrap_or(delay),
        }
    }

    /// Check every range.
    pub fn validate(&self) -> Result<()> {
        match self {
            MemoryConfig::Reservoir(reservoir) => reservoir.validate(),
            MemoryConfig::DelayLine { length } | MemoryConfig::AugmentedState { length } => match length {
                Some(l) if *l > 10_000 => Err(Error::invalid("memory.length", l, "0 … 10000")),
                _ => Ok(()),
            },
        }
    }

    /// The learner's conventional name, as used in tables and figures.
    pub fn learner_name(&self, readout_is_mlp: bool) -> String {
        match (self, readout_is_mlp) {
            (MemoryConfig::Reservoir(_), true) => "esfq".into(),
            (MemoryConfig::Reservoir(_), false) => "esfq-ridge".into(),
            (MemoryConfig::DelayLine { length: Some(0) }, _) => "nfq-memoryless".into(),
            (MemoryConfig::DelayLine { .. }, _) => "nfq-delay-line".into(),
            (MemoryConfig::AugmentedState { .. }, _) => "nfq-augmented".into(),
        }
    }
}

#[derive(Debug, Clone)]
enum Kind {
    Reservoir(Reservoir),
    DelayLine(usize),
    Augmented(usize),
}

/// A built memory: fixed for the run.
#[derive(Debug, Clone)]
pub struct Memory {
    kind: Kind,
    state_dim: usize,
    washout: usize,
    null_action: f64,
    /// The delay queue starts filled with the first choice, so the augmented state's
    /// actions in flight are all that choice after the first cycle.
    first_choice_fills: bool,
    /// A reservoir's features are x(t) ⊕ s_t (`state_to_readout`).
    state_to_readout: bool,
    /// Draws of W the reservoir took (1 unless the first was nilpotent); 1 for the
    /// other memories.
    reservoir_draws: u32,
}

/// The features of a batch of episodes, row-major `batch × feature_dim`.
#[derive(Debug, Clone)]
pub struct Tracker {
    features: Vec<f64>,
    scratch: Vec<f64>,
    /// The reservoir's inputs s ⊕ a, when the action is fed back.
    inputs: Vec<f64>,
    /// The reservoir states, row-major `batch × N`, when the features are more than
    /// the state (`state_to_readout`); otherwise the features are the states.
    states: Vec<f64>,
    batch: usize,
    /// Cycles observed since the start (the same for every row).
    cycles: usize,
}

impl Tracker {
    /// Row-major `batch × feature_dim`.
    pub fn features(&self) -> &[f64] {
        &self.features
    }

    /// Number of episodes tracked.
    pub fn batch(&self) -> usize {
        self.batch
    }

    /// Keep only the episodes with `keep[i]`, in their order. Every row's features
    /// depend on its own episode alone, so dropping finished ones changes no other row.
    pub fn retain(&mut self, keep: &[bool]) {
        assert_eq!(keep.len(), self.batch, "retain: one flag per tracked episode");
        let kept = compact_rows(&mut self.features, self.batch, keep);
        if !self.states.is_empty() {
            compact_rows(&mut self.states, self.batch, keep);
        }
        self.batch = kept;
    }
}

/// Keep the rows of `buf` (`rows` equal rows, row-major) whose `keep` flag is set, in
/// their order; returns how many are left.
fn compact_rows(buf: &mut Vec<f64>, rows: usize, keep: &[bool]) -> usize {
    let w = buf.len() / rows.max(1);
    let mut to = 0;
    for (from, _) in keep.iter().enumerate().filter(|(_, k)| **k) {
        if from != to {
            buf.copy_within(from * w..(from + 1) * w, to * w);
        }
        to += 1;
    }
    buf.truncate(to * w);
    to
}

impl Memory {
    /// Build for a plant with `state_dim` variables behind a delay of `delay` cycles;
    /// `null_action` is the scaled null action; `seed` draws the reservoir.
    pub fn new(config: &MemoryConfig, state_dim: usize, delay: usize, null_action: f64, seed: u64) -> Result<Self> {
        config.validate()?;
        let state_to_readout = matches!(config, MemoryConfig::Reservoir(r) if r.state_to_readout);
        let (kind, washout, reservoir_draws) = match config {
            MemoryConfig::Reservoir(reservoir) => {
                let (r, draws) =
                    Reservoir::generate_redrawing(reservoir, state_dim + usize::from(reservoir.action_feedback), seed)?;
                (Kind::Reservoir(r), reservoir.washout, draws)
            }
            MemoryConfig::DelayLine { length } => (Kind::DelayLine(length.unwrap_or(delay)), 0, 1),
            MemoryConfig::AugmentedState { length } => (Kind::Augmented(length.unwrap_or(delay)), 0, 1),
        };
        Ok(Memory {
            kind,
            state_dim,
            washout,
            null_action,
            first_choice_fills: false,
            state_to_readout,
            reservoir_draws,
        })
    }

    /// Draws of W the reservoir took: more than 1 only when the first draw's masked W
    /// was nilpotent and could not be rescaled ([`Reservoir::generate_redrawing`]).
    pub fn reservoir_draws(&self) -> u32 {
        self.reservoir_draws
    }

    /// Follow the delay queue's start reading: under [`QueueStart::FirstChoice`] the
    /// augmented state records the first choice in every slot of the actions in
    /// flight, as the queue holds it; the other memories do not see the queue.
    pub fn with_queue_start(mut self, queue: QueueStart) -> Self {
        self.first_choice_fills = queue == QueueStart::FirstChoice;
        self
    }

    /// Scaled actions a hint-to-goal pattern needs beside its plant state: the
    /// augmented state's actions in flight, or the held action of a reservoir with
    /// action feedback; none for the others.
    pub fn hint_actions(&self) -> usize {
        match &self.kind {
            Kind::Reservoir(r) => r.input_dim() - self.state_dim,
            Kind::DelayLine(_) => 0,
            Kind::Augmented(l) => *l,
        }
    }

    /// The features of hint-to-goal patterns for the scaled goal states `states`
    /// (row-major) with `actions` (row-major, [`Memory::hint_actions`] per state):
    /// what the memory would hold had the plant stayed in that state, as the delay
    /// line holds at an episode start. The delay line repeats the state; the augmented
    /// state appends the actions as the ones in flight; a reservoir runs from an
    /// episode's start on the state (and the action) held for `cycles` cycles, which
    /// brings it close to its fixed point for that input, the only reservoir state
    /// that follows from a plant state alone.
    pub fn hint_features(&self, states: &[f64], actions: &[f64], cycles: usize) -> Vec<f64> {
        let m = self.state_dim;
        let (batch, k) = (states.len() / m, self.hint_actions());
        assert_eq!(actions.len(), batch * k, "hint_features: {k} actions per state");
        match &self.kind {
            Kind::Reservoir(_) => {
                let mut t = self.start(states);
                for _ in 1..cycles.max(1) {
                    self.observe(&mut t, states, actions);
                }
                // With `state_to_readout` the features carry the hint state itself.
                t.features
            }
            Kind::DelayLine(_) => self.start(states).features,
            Kind::Augmented(_) => {
                let mut out = Vec::with_capacity(batch * (m + k));
                for i in 0..batch {
                    out.extend_from_slice(&states[i * m..(i + 1) * m]);
                    out.extend_from_slice(&actions[i * k..(i + 1) * k]);
                }
                out
            }
        }
    }

    /// Width of a feature vector.
    pub fn feature_dim(&self) -> usize {
        match &self.kind {
            Kind::Reservoir(r) => r.size() + if self.state_to_readout { self.state_dim } else { 0 },
            Kind::DelayLine(l) => (l + 1) * self.state_dim,
            Kind::Augmented(l) => self.state_dim + l,
        }
    }

    /// Leading states of a trajectory that give no pattern.
    pub fn washout(&self) -> usize {
        self.washout
    }

    /// The reservoir, if this memory is one.
    pub fn reservoir(&self) -> Option<&Reservoir> {
        match &self.kind {
            Kind::Reservoir(r) => Some(r),
            _ => None,
        }
    }

    /// Start `starts.len() / state_dim` episodes from their scaled first states.
    pub fn start(&self, starts: &[f64]) -> Tracker {
        let m = self.state_dim;
        let batch = starts.len() / m;
        let f = self.feature_dim();
        let n = self.reservoir().map_or(0, Reservoir::size);
        let mut t = Tracker {
            features: vec![0.0; batch * f],
            scratch: vec![0.0; batch * f],
            inputs: Vec::new(),
            states: if self.state_to_readout {
                vec![0.0; batch * n]
            } else {
                Vec::new()
            },
            batch,
            cycles: 0,
        };
        match &self.kind {
            Kind::Reservoir(r) => {
                // The null action is the fed-back action before the first choice; a
                // reservoir without action feedback reads none.
                let nulls = if r.input_dim() > m {
                    vec![self.null_action; batch]
                } else {
                    Vec::new()
                };
                self.step_reservoir(r, &mut t, starts, &nulls);
            }
            Kind::DelayLine(l) => {
                for (row, s) in t.features.chunks_exact_mut(f).zip(starts.chunks_exact(m)) {
                    for k in 0..=*l {
                        row[k * m..(k + 1) * m].copy_from_slice(s);
                    }
                }
            }
            Kind::Augmented(_) => {
                for (row, s) in t.features.chunks_exact_mut(f).zip(starts.chunks_exact(m)) {
                    row[..m].copy_from_slice(s);
                    row[m..].fill(self.null_action);
                }
            }
        }
        t
    }

    /// One reservoir step on the scaled `states` (and, with `action_feedback`, the
    /// reservoir drawn with one input more than the plant has states, inputs s ⊕ a);
    /// with `state_to_readout` the features become x(t) ⊕ s_t.
    fn step_reservoir(&self, r: &Reservoir, t: &mut Tracker, states: &[f64], actions: &[f64]) {
        let m = self.state_dim;
        let x = if self.state_to_readout {
            &mut t.states
        } else {
            &mut t.features
        };
        if r.input_dim() > m {
            t.inputs.clear();
            for (s, &a) in states.chunks_exact(m).zip(actions) {
                t.inputs.extend_from_slice(s);
                t.inputs.push(a);
            }
            r.step_batch(x, &t.inputs, &mut t.scratch);
        } else {
            r.step_batch(x, states, &mut t.scratch);
        }
        if self.state_to_readout {
            let n = r.size();
            for ((row, x), s) in t
                .features
                .chunks_exact_mut(n + m)
                .zip(t.states.chunks_exact(n))
                .zip(states.chunks_exact(m))
            {
                row[..n].copy_from_slice(x);
                row[n..].copy_from_slice(s);
            }
        }
    }

    /// Advance every episode by one cycle: `states` are the new scaled plant states,
    /// `actions` the scaled actions chosen in the cycle that led to them.
    pub fn observe(&self, t: &mut Tracker, states: &[f64], actions: &[f64]) {
        let (m, f) = (self.state_dim, self.feature_dim());
        match &self.kind {
            Kind::Reservoir(r) => self.step_reservoir(r, t, states, actions),
            Kind::DelayLine(_) => {
                for (row, s) in t.features.chunks_exact_mut(f).zip(states.chunks_exact(m)) {
                    row.copy_within(0..f - m, m);
                    row[..m].copy_from_slice(s);
                }
            }
            Kind::Augmented(l) => {
                let fill = self.first_choice_fills && t.cycles == 0;
                for ((row, s), &a) in t.features.chunks_exact_mut(f).zip(states.chunks_exact(m)).zip(actions) {
                    if fill {
                        row[m..].fill(a);
                    } else if *l > 0 {
                        row.copy_within(m..f - 1, m + 1);
                        row[m] = a;
                    }
                    row[..m].copy_from_slice(s);
                }
            }
        }
        t.cycles += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delay_line_holds_current_then_past_states_and_repeats_the_first() {
        let mem = Memory::new(&MemoryConfig::DelayLine { length: Some(2) }, 1, 5, 0.0, 0).unwrap();
        let mut t = mem.start(&[1.0]);
        assert_eq!(t.features(), &[1.0, 1.0, 1.0]);
        mem.observe(&mut t, &[2.0], &[0.0]);
        mem.observe(&mut t, &[3.0], &[0.0]);
        assert_eq!(t.features(), &[3.0, 2.0, 1.0]);
        mem.observe(&mut t, &[4.0], &[0.0]);
        assert_eq!(t.features(), &[4.0, 3.0, 2.0]);
    }

    #[test]
    fn delay_line_length_defaults_to_the_delay() {
        let mem = Memory::new(&MemoryConfig::DelayLine { length: None }, 4, 3, 0.0, 0).unwrap();
        assert_eq!(mem.feature_dim(), 16);
    }

    #[test]
    fn the_configured_feature_width_is_the_built_memorys() {
        let reservoir = |state_to_readout, action_feedback| {
            MemoryConfig::Reservoir(ReservoirParams {
                size: 30,
                state_to_readout,
                action_feedback,
                ..ReservoirParams::default()
            })
        };
        for config in [
            MemoryConfig::DelayLine { length: None },
            MemoryConfig::DelayLine { length: Some(2) },
            MemoryConfig::AugmentedState { length: None },
            MemoryConfig::AugmentedState { length: Some(7) },
            reservoir(false, false),
            reservoir(true, false),
            reservoir(true, true),
        ] {
            for (state_dim, delay) in [(4, 0), (4, 3), (2, 10)] {
                let built = Memory::new(&config, state_dim, delay, 0.0, 1).unwrap();
                assert_eq!(config.feature_dim(state_dim, delay), built.feature_dim(), "{config:?}");
            }
        }
    }

    #[test]
    fn augmented_state_holds_the_actions_in_flight_most_recent_first() {
        let mem = Memory::new(&MemoryConfig::AugmentedState { length: None }, 1, 2, -0.5, 0).unwrap();
        let mut t = mem.start(&[1.0]);
        assert_eq!(t.features(), &[1.0, -0.5, -0.5]);
        mem.observe(&mut t, &[2.0], &[1.0]);
        assert_eq!(t.features(), &[2.0, 1.0, -0.5]);
        mem.observe(&mut t, &[3.0], &[-1.0]);
        assert_eq!(t.features(), &[3.0, -1.0, 1.0]);
    }

    #[test]
    fn action_feedback_feeds_the_chosen_action_into_the_reservoir() {
        let cfg = MemoryConfig::Reservoir(ReservoirParams {
            action_feedback: true,
            ..ReservoirParams::default()
        });
        let mem = Memory::new(&cfg, 2, 1, -0.25, 4).unwrap();
        let r = mem.reservoir().unwrap();
        assert_eq!(r.input_dim(), 3);
        let mut t = mem.start(&[0.1, 0.2, -0.3, 0.4]);
        mem.observe(&mut t, &[0.5, 0.6, 0.7, -0.8], &[1.0, -1.0]);
        // Episode 0 saw (0.1, 0.2, null) then (0.5, 0.6, +1): the same as a lone run.
        let single = r.run(&[0.1, 0.2, -0.25, 0.5, 0.6, 1.0]);
        let close = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-14);
        assert!(close(&single[20..], &t.features()[..20]));
        // The action changes the state: the same states with the other action differ.
        let other = r.run(&[0.1, 0.2, -0.25, 0.5, 0.6, -1.0]);
        assert!(!close(&other[20..], &t.features()[..20]));
        // Off by default, and then absent from the serialised config (cache keys).
        let plain = serde_json::to_string(&MemoryConfig::default()).unwrap();
        assert!(!plain.contains("action_feedback"), "{plain}");
        assert!(
            serde_json::to_string(&cfg)
                .unwrap()
                .contains("\"action_feedback\":true")
        );
    }

    #[test]
    fn state_to_readout_appends_the_state_to_the_plain_reservoir_bit_for_bit() {
        for feedback in [false, true] {
            let plain = ReservoirParams {
                action_feedback: feedback,
                ..ReservoirParams::default()
            };
            let extended = ReservoirParams {
                state_to_readout: true,
                ..plain.clone()
            };
            let (a, b) = (
                Memory::new(&MemoryConfig::Reservoir(plain), 2, 1, -0.25, 9).unwrap(),
                Memory::new(&MemoryConfig::Reservoir(extended.clone()), 2, 1, -0.25, 9).unwrap(),
            );
            assert_eq!((a.feature_dim(), b.feature_dim()), (20, 22));
            let starts = [0.1, 0.2, -0.3, 0.4, 0.5, -0.6];
            let (mut ta, mut tb) = (a.start(&starts), b.start(&starts));
            let steps: [([f64; 6], [f64; 3]); 2] = [
                ([0.2, 0.1, 0.0, -0.1, 0.3, 0.3], [1.0, -1.0, 1.0]),
                ([0.3, 0.0, 0.1, -0.2, 0.2, 0.4], [-1.0, -1.0, 1.0]),
            ];
            let check = |ta: &Tracker, tb: &Tracker, s: &[f64]| {
                for (i, (x, z)) in ta.features().chunks(20).zip(tb.features().chunks(22)).enumerate() {
                    assert_eq!(&z[..20], x, "row {i}: the reservoir part, bit for bit");
                    assert_eq!(&z[20..], &s[2 * i..2 * i + 2], "row {i}: the current state");
                }
            };
            check(&ta, &tb, &starts);
            a.observe(&mut ta, &steps[0].0, &steps[0].1);
            b.observe(&mut tb, &steps[0].0, &steps[0].1);
            check(&ta, &tb, &steps[0].0);
            // Dropping a finished episode keeps the others' reservoir states too.
            ta.retain(&[true, false, true]);
            tb.retain(&[true, false, true]);
            let (s, u) = (&steps[1].0, &steps[1].1);
            let (s2, u2) = ([s[0], s[1], s[4], s[5]], [u[0], u[2]]);
            a.observe(&mut ta, &s2, &u2);
            b.observe(&mut tb, &s2, &u2);
            check(&ta, &tb, &s2);
            // Off by default, and then absent from the serialised config (cache keys).
            let text = serde_json::to_string(&MemoryConfig::default()).unwrap();
            assert!(!text.contains("state_to_readout"), "{text}");
            let on = serde_json::to_string(&MemoryConfig::Reservoir(extended)).unwrap();
            assert!(on.contains("\"state_to_readout\":true"), "{on}");
        }
    }

    #[test]
    fn reservoir_memory_tracks_a_batch_like_single_runs() {
        let cfg = MemoryConfig::default();
        let mem = Memory::new(&cfg, 2, 0, 0.0, 4).unwrap();
        let mut t = mem.start(&[0.1, 0.2, -0.3, 0.4]);
        mem.observe(&mut t, &[0.5, 0.6, 0.7, -0.8], &[0.0, 0.0]);
        let r = mem.reservoir().unwrap();
        let single = r.run(&[0.1, 0.2, 0.5, 0.6]);
        for (a, b) in single[20..].iter().zip(&t.features()[..20]) {
            assert!((a - b).abs() < 1e-14);
        }
    }
}
