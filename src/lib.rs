//! # esfq
//!
//! A replication of *Echo State Fitted-Q Iteration Approach To Learn Delayed Control
//! Systems* (Zohouri, MSc thesis, Freiburg 2015). The modules follow the thesis:
//!
//! - [`plant`]: the CLSquare cart-pole and mountain car, costs, and the action delay;
//! - [`episode`]: the rules of an episode (length, delay queue, goal reading);
//! - [`esn`]: the echo state network that gives the Q-function a memory;
//! - [`readout`]: ridge regression and the MLP trained with Rprop;
//! - [`memory`]: what a learner sees of the past (reservoir, delay line, augmented state);
//! - [`learner`]: growing-batch fitted-Q iteration (ESFQ and the NFQ baselines);
//! - [`evaluation`]: the fixed test set and greedy test rollouts;
//! - [`oracle`]: controllers that know the model and the delay (a yardstick);
//! - [`capacity`], [`probe`] and [`decode`]: the reservoir as a memory, measured before
//!   learning (Jaeger's memory capacity; what of the delayed plant's hidden state a
//!   linear decoder reads from a memory's features);
//! - [`screen`]: a reservoir that carries none of its input, rejected before training;
//! - [`config`]: the one validated configuration of a learning run.
//!
//! The library does no file I/O; the `esfq` binary and `xtask` do.

pub mod capacity;
pub mod config;
pub mod decode;
pub mod episode;
pub mod error;
pub mod esn;
pub mod evaluation;
pub mod floor;
mod isa;
pub mod learner;
mod linalg;
pub mod memory;
pub mod oracle;
pub mod plant;
pub mod probe;
pub mod readout;
pub mod rng;
pub mod screen;

pub use error::{Error, Result};

/// Version of the algorithms' numerical behaviour. Cached results are keyed by it and
/// by the fully resolved run config: bump it in any change of the code that alters a
/// single number of a run under an unchanged config (a reordered floating-point sum, a
/// different random draw, another update rule), and only then. A changed default, or
/// a new config field, changes the resolved config and so the keys by itself.
pub const ALGORITHM_VERSION: u32 = 1;

/// Version of the ridge readout's numbers, keyed into the cells of ridge runs only (see
/// [`readout_version`]), so that a change of the ridge kernels re-runs those cells and
/// leaves every MLP run's key alone. 2: the Gram matrices kept across Q iterations and
/// the products and Cholesky solves in faer (another summation order than version 1's
/// one product over all patterns through matrixmultiply and nalgebra).
pub const RIDGE_VERSION: u32 = 2;

/// Version of the large-reservoir update's numbers (reservoirs of
/// [`esn::PACKED_FROM`] units or more, whose product runs through `esn`'s packed
/// kernel: one FMA chain per element over [u | x], another summation order than the
/// general GEMM below that size), keyed into the cells of those reservoirs only (see
/// [`reservoir_kernel_version`]). 1: the packed kernel.
pub const RESERVOIR_KERNEL_VERSION: u32 = 1;

/// `Some(RESERVOIR_KERNEL_VERSION)` for a reservoir of at least [`esn::PACKED_FROM`]
/// units, `None` (nothing to key) for smaller reservoirs and the other memories.
pub fn reservoir_kernel_version(memory: &memory::MemoryConfig) -> Option<u32> {
    match memory {
        memory::MemoryConfig::Reservoir(p) if p.size >= esn::PACKED_FROM => Some(RESERVOIR_KERNEL_VERSION),
        _ => None,
    }
}

/// Version of the wide ridge readout's dual solve (readouts of at least
/// [`readout::DUAL_FROM`] features, which solve in the dual while an action has
/// fewer patterns than weights: another computation of the same minimiser, so other
/// rounding), keyed into those cells only (see [`ridge_dual_version`]). 1: the dual.
pub const RIDGE_DUAL_VERSION: u32 = 1;

/// `Some(RIDGE_DUAL_VERSION)` for a ridge readout at least
/// [`readout::DUAL_FROM`] features wide, `None` (nothing to key) otherwise.
pub fn ridge_dual_version(config: &config::RunConfig) -> Option<u32> {
    use plant::Dynamics;
    let width = config.memory.feature_dim(config.plant.state_dim(), config.delay);
    match config.readout {
        readout::ReadoutConfig::Ridge(_) if width >= readout::DUAL_FROM => Some(RIDGE_DUAL_VERSION),
        _ => None,
    }
}

/// The readout's own numbers version, where it has one beside [`ALGORITHM_VERSION`]:
/// `Some(RIDGE_VERSION)` for a ridge readout, `None` (nothing to key) for the MLP.
pub fn readout_version(readout: &readout::ReadoutConfig) -> Option<u32> {
    match readout {
        readout::ReadoutConfig::Ridge(_) => Some(RIDGE_VERSION),
        readout::ReadoutConfig::Mlp(_) => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_wide_ridge_readouts_key_the_dual() {
        let key = |memory: &str, readout: &str, delay: usize| {
            let text =
                format!("delay = {delay}\nmemory = {memory}\nreadout = {readout}\n[plant]\nkind = \"cartpole\"\n");
            ridge_dual_version(&config::RunConfig::from_toml(&text).unwrap())
        };
        let ridge = "{ kind = \"ridge\" }";
        assert_eq!(
            key("{ kind = \"reservoir\", size = 300 }", ridge, 1),
            Some(RIDGE_DUAL_VERSION)
        );
        assert_eq!(
            key("{ kind = \"reservoir\", size = 256 }", ridge, 1),
            Some(RIDGE_DUAL_VERSION)
        );
        assert_eq!(key("{ kind = \"reservoir\", size = 255 }", ridge, 1), None);
        // 252 units and the 4 plant variables: 256 features.
        let extended = "{ kind = \"reservoir\", size = 252, state_to_readout = true }";
        assert_eq!(key(extended, ridge, 1), Some(RIDGE_DUAL_VERSION));
        assert_eq!(
            key("{ kind = \"reservoir\", size = 1000 }", "{ kind = \"mlp\" }", 1),
            None
        );
        assert_eq!(key("{ kind = \"delay_line\" }", ridge, 30), None);
        // (63 + 1) · 4 = 256 features.
        assert_eq!(key("{ kind = \"delay_line\" }", ridge, 63), Some(RIDGE_DUAL_VERSION));
    }
}
