//! What a run records: each episode's interaction, Q iteration and test, and after
//! training the held-out evaluation of the best and the final policy, with the best
//! policy's weights bit for bit, so that figures and probes need no rerun.

use serde::{Deserialize, Serialize};

use crate::evaluation::{TestResult, TestSet, Trace};
use crate::readout::FitReport;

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
