//! Random streams. A run has one seed; every purpose that draws random numbers
//! (reservoir input weights, reservoir weights, readout initialisation, training
//! starts, exploration, the test set) gets its own PCG stream from that seed, so that
//! adding draws for one purpose never shifts the numbers of another.

use rand_pcg::Pcg64;

/// What a random stream is used for. The discriminant is the PCG stream id, so
/// it must never change for an existing variant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum Stream {
    /// W_in of the echo state network.
    ReservoirInput = 1,
    /// W of the echo state network.
    Reservoir = 2,
    /// Initial weights of the MLP readout.
    ReadoutInit = 3,
    /// Start states of the training episodes.
    TrainingStarts = 4,
    /// ε-greedy exploration.
    Exploration = 5,
    /// The fixed test set of start states.
    TestSet = 6,
    /// The goal states (and actions) of hint-to-goal patterns.
    HintToGoal = 7,
    /// The i.i.d. input of a memory-capacity measurement.
    CapacityInput = 8,
    /// Start states and random forces of a probe's behaviour policy.
    ProbeBehaviour = 9,
}

/// SplitMix64 finaliser: spreads nearby seeds (0, 1, 2 …) over the whole state space.
pub fn mix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The generator for `stream` of the run seeded with `seed`.
pub fn stream(seed: u64, stream: Stream) -> Pcg64 {
    let hi = mix64(seed) as u128;
    let lo = mix64(seed ^ 0x5851_f42d_4c95_7f2d) as u128;
    let state = (hi << 64) | lo;
    Pcg64::new(state, stream as u128)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    #[test]
    fn same_seed_and_stream_give_same_numbers() {
        let (mut r1, mut r2) = (stream(7, Stream::Reservoir), stream(7, Stream::Reservoir));
        for _ in 0..4 {
            assert_eq!(r1.random::<u64>(), r2.random::<u64>());
        }
    }

    #[test]
    fn streams_and_seeds_differ() {
        let x: u64 = stream(7, Stream::Reservoir).random();
        let y: u64 = stream(7, Stream::ReservoirInput).random();
        let z: u64 = stream(8, Stream::Reservoir).random();
        assert_ne!(x, y);
        assert_ne!(x, z);
    }
}
