//! Screening a reservoir before any training (not in the thesis; issue 39). A search
//! over Table 5.1's space spends most of its budget in corners where the reservoir
//! carries none of its input (a leaking rate near 0, input weights almost all zero):
//! every learner on such features fails, and the search learns nothing from the
//! failure. A run with `screen` set first measures the reservoir it is about to train
//! on, with the run's own seed, and stops before the first episode when
//! - its short-term memory capacity ([`crate::capacity`], summed over its inputs) is
//!   below `min_memory_capacity`, or
//! - a linear decoder of the current plant state from its features
//!   ([`crate::probe`], under uniformly random forces, cross-validated) scores an R²
//!   below `min_state_r2` on any state variable.
//!
//! The measurements are recorded either way, so that a search's incumbent can be set
//! beside its memory. The probe runs the plant as `esfq::probe` does, with the delay
//! queue holding the null force at a start (the literal reading), whatever the run's
//! queue reading: under random forces that changes only the forces pending in the
//! first d cycles of each probe episode. The probe reads the reservoir's own state: a readout that also
//! sees the plant state (`state_to_readout`) would decode it trivially.

use serde::{Deserialize, Serialize};

use crate::capacity::{CapacityConfig, memory_capacity};
use crate::config::RunConfig;
use crate::error::{Error, Result};
use crate::memory::{Memory, MemoryConfig};
use crate::plant::Dynamics;
use crate::probe::{ProbeConfig, probe};

/// Episodes of random forces the state probe reads: a random-force episode on the
/// delayed cart-pole lasts 10-30 cycles, so that this gives a few thousand rows, more
/// than the widest reservoir searched (500 units) has features.
pub const PROBE_EPISODES: usize = 400;
/// Ridge penalty of the probe's decoders: enough to keep a 500-unit decoder fitted on
/// a few thousand rows from fitting noise.
pub const PROBE_RIDGE: f64 = 1e-4;

/// The thresholds a reservoir must clear before a run trains on it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScreenConfig {
    /// Least total memory capacity (Σ over inputs and delays k ≥ 1), ≥ 0.
    pub min_memory_capacity: f64,
    /// Least cross-validated R² of decoding each plant state variable, in [0, 1].
    pub min_state_r2: f64,
}

impl ScreenConfig {
    /// Check the thresholds; the error names the field under `screen.`.
    pub fn validate(&self) -> Result<()> {
        if !(self.min_memory_capacity.is_finite() && self.min_memory_capacity >= 0.0) {
            return Err(Error::invalid(
                "screen.min_memory_capacity",
                self.min_memory_capacity,
                "a finite number ≥ 0",
            ));
        }
        if !(0.0..=1.0).contains(&self.min_state_r2) {
            return Err(Error::invalid("screen.min_state_r2", self.min_state_r2, "[0, 1]"));
        }
        Ok(())
    }
}

/// What the screen measured, and whether the run stopped there.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScreenRecord {
    /// Total memory capacity of the run's reservoir.
    pub memory_capacity: f64,
    /// Cross-validated R² of each plant state variable under random forces.
    pub state_r2: Vec<f64>,
    /// The same for each force in flight (the next to act first); near 0 without
    /// action feedback, since random forces leave no trace in the states yet.
    pub in_flight_r2: Vec<f64>,
    /// Why the run trained on nothing, when it did not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rejected: Option<String>,
}

/// Measure the reservoir of `config` (as its run would draw it) against `s`.
pub fn screen(config: &RunConfig, s: &ScreenConfig) -> Result<ScreenRecord> {
    let MemoryConfig::Reservoir(params) = &config.memory else {
        return Err(Error::invalid(
            "screen",
            "a memory that is not a reservoir",
            "a reservoir memory (the screen measures an echo state network)",
        ));
    };
    let plant = &config.plant;
    // The reservoir alone: without the plant state beside it in the features.
    let mut own = params.clone();
    own.state_to_readout = false;
    let own = MemoryConfig::Reservoir(own);
    let memory = Memory::new(&own, plant.state_dim(), config.delay, 0.0, config.seed)?;
    let reservoir = memory.reservoir().expect("a reservoir memory has a reservoir");
    let capacity = memory_capacity(
        reservoir,
        &CapacityConfig {
            seed: config.seed,
            ..CapacityConfig::default()
        },
    )?
    .total();
    let probed = probe(
        &own,
        plant,
        &ProbeConfig {
            delay: config.delay,
            episodes: PROBE_EPISODES,
            cycles: config.cycles(),
            max_past: 0,
            folds: 5,
            ridge: PROBE_RIDGE,
            seed: config.seed,
        },
    )?;
    // An undefined measurement (a constant target, a decoder that failed) rejects,
    // and is recorded as 0: a cell holds finite numbers only.
    let undefined = probed.state.iter().position(|r| !r.is_finite());
    let worst = probed
        .state
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .map(|(i, r)| (i, *r));
    let rejected = if !capacity.is_finite() {
        Some("memory capacity undefined (screen.min_memory_capacity)".to_string())
    } else if capacity < s.min_memory_capacity {
        Some(format!(
            "memory capacity {capacity:.3} < {} (screen.min_memory_capacity)",
            s.min_memory_capacity
        ))
    } else if let Some(i) = undefined {
        Some(format!("state variable {i}: R² undefined (screen.min_state_r2)"))
    } else if let Some((i, r2)) = worst.filter(|(_, r)| *r < s.min_state_r2) {
        Some(format!(
            "state variable {i} decoded with R² {r2:.3} < {} (screen.min_state_r2)",
            s.min_state_r2
        ))
    } else {
        None
    };
    let finite = |v: Vec<f64>| v.into_iter().map(|r| if r.is_finite() { r } else { 0.0 }).collect();
    Ok(ScreenRecord {
        memory_capacity: if capacity.is_finite() { capacity } else { 0.0 },
        state_r2: finite(probed.state),
        in_flight_r2: finite(probed.in_flight),
        rejected,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::esn::ReservoirParams;
    use crate::plant::Plant;

    fn run_with(params: ReservoirParams) -> RunConfig {
        let mut c = RunConfig::new(Plant::by_name("cartpole").unwrap());
        c.delay = 2;
        c.memory = MemoryConfig::Reservoir(params);
        c
    }

    const RULE: ScreenConfig = ScreenConfig {
        min_memory_capacity: 0.5,
        min_state_r2: 0.9,
    };

    #[test]
    fn the_default_reservoir_passes_and_a_frozen_one_does_not() {
        let fine = screen(&run_with(ReservoirParams::default()), &RULE).unwrap();
        assert_eq!(fine.rejected, None, "{fine:?}");
        assert!(fine.memory_capacity > 0.5 && fine.state_r2.iter().all(|r| *r >= 0.9));
        assert_eq!(fine.in_flight_r2.len(), 2);
        // A leaking rate of 0.001 leaves the state at x(0) for the whole probe.
        let frozen = ReservoirParams {
            leaking_rate: 1e-3,
            ..ReservoirParams::default()
        };
        let r = screen(&run_with(frozen), &RULE).unwrap();
        assert!(r.rejected.is_some(), "{r:?}");
    }

    #[test]
    fn a_reservoir_blind_to_one_variable_fails_the_state_probe() {
        // Two units, almost every input weight zero: some state variable has no way in.
        let blind = ReservoirParams {
            size: 2,
            input_sparsity: 0.9,
            ..ReservoirParams::default()
        };
        let r = screen(&run_with(blind), &RULE).unwrap();
        let why = r.rejected.clone().expect("rejected");
        assert!(why.contains("R²") || why.contains("memory capacity"), "{why}");
        assert!(r.state_r2.iter().any(|v| *v < 0.9), "{r:?}");
    }

    #[test]
    fn the_plant_state_beside_the_reservoir_does_not_pass_the_probe_for_it() {
        let blind = ReservoirParams {
            size: 2,
            input_sparsity: 0.9,
            state_to_readout: true,
            ..ReservoirParams::default()
        };
        assert!(screen(&run_with(blind), &RULE).unwrap().rejected.is_some());
    }

    #[test]
    fn a_screen_needs_a_reservoir_and_sane_thresholds() {
        let mut c = run_with(ReservoirParams::default());
        c.memory = MemoryConfig::AugmentedState { length: None };
        assert!(screen(&c, &RULE).unwrap_err().to_string().contains("screen"));
        let bad = ScreenConfig {
            min_state_r2: 1.5,
            ..RULE
        };
        assert!(bad.validate().unwrap_err().to_string().contains("screen.min_state_r2"));
    }
}
