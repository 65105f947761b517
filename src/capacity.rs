//! Short-term memory capacity (Jaeger 2001): how much of its input history a reservoir
//! holds in a form a linear readout can use, measured before any learning.
//!
//! The reservoir is driven by i.i.d. U[−1, 1] input; after a washout a ridge decoder
//! ([`crate::decode`]) is fitted on training steps to each delayed input u_j(t − k)
//! from x(t) and scored on later, held-out steps by the squared correlation: MC_k of
//! input j. The total MC = Σ_j Σ_k MC_k is bounded by N for a linear reservoir with
//! one input, and the bound is what the measurement is judged against.

use nalgebra::DMatrix;
use rand::Rng;

use crate::decode::{Decoder, squared_correlation};
use crate::esn::Reservoir;
use crate::rng::{Stream, stream};
use crate::{Error, Result};

/// How a memory capacity is measured.
#[derive(Debug, Clone, PartialEq)]
pub struct CapacityConfig {
    /// Steps run from x(0) = 0 before any is used. Default 200.
    pub washout: usize,
    /// Steps the decoders are fitted on. Default 2000.
    pub train: usize,
    /// Later steps they are scored on. Default 1000.
    pub test: usize,
    /// The largest delay k (MC_1 … MC_K). Default 40.
    pub max_delay: usize,
    /// Ridge penalty of the decoders. Default 1e-6.
    pub ridge: f64,
    /// Seed of the input sequence.
    pub seed: u64,
}

impl Default for CapacityConfig {
    fn default() -> Self {
        CapacityConfig {
            washout: 200,
            train: 2000,
            test: 1000,
            max_delay: 40,
            ridge: 1e-6,
            seed: 0,
        }
    }
}

/// The measured capacity of one reservoir.
#[derive(Debug, Clone, PartialEq)]
pub struct MemoryCapacity {
    /// MC_k per input: `per_input[j][k − 1]` for input j and delay k.
    pub per_input: Vec<Vec<f64>>,
}

impl MemoryCapacity {
    /// MC_k summed over the inputs, k = 1 … K.
    pub fn per_delay(&self) -> Vec<f64> {
        let k = self.per_input.first().map_or(0, Vec::len);
        (0..k).map(|i| self.per_input.iter().map(|v| v[i]).sum()).collect()
    }

    /// Σ_k MC_k of each input.
    pub fn per_input_total(&self) -> Vec<f64> {
        self.per_input.iter().map(|v| v.iter().sum()).collect()
    }

    /// The total MC over inputs and delays.
    pub fn total(&self) -> f64 {
        self.per_input_total().iter().sum()
    }
}

/// Measure `reservoir`'s memory capacity for each of its inputs.
pub fn memory_capacity(reservoir: &Reservoir, c: &CapacityConfig) -> Result<MemoryCapacity> {
    if c.max_delay == 0 {
        return Err(Error::invalid("max_delay", 0, "at least 1"));
    }
    if c.washout < c.max_delay {
        return Err(Error::invalid(
            "washout",
            c.washout,
            &format!("at least max_delay ({}), so every target u(t − k) exists", c.max_delay),
        ));
    }
    if c.train < 2 || c.test < 2 {
        return Err(Error::invalid(
            "train/test",
            format!("{}/{}", c.train, c.test),
            "at least 2 steps each",
        ));
    }
    let (n, m) = (reservoir.size(), reservoir.input_dim());
    let steps = c.washout + c.train + c.test;
    let mut rng = stream(c.seed, Stream::CapacityInput);
    let u: Vec<f64> = (0..steps * m).map(|_| rng.random_range(-1.0..=1.0)).collect();
    let states = reservoir.run(&u);
    let rows = |from: usize, len: usize| DMatrix::from_fn(len, n, |i, j| states[(from + i) * n + j]);
    // Targets: column j·K + (k − 1) holds u_j(t − k).
    let k_max = c.max_delay;
    let targets = |from: usize, len: usize| {
        DMatrix::from_fn(len, m * k_max, |i, col| {
            u[(from + i - 1 - col % k_max) * m + col / k_max]
        })
    };
    let (train_from, test_from) = (c.washout, c.washout + c.train);
    let decoder = Decoder::fit(&rows(train_from, c.train), &targets(train_from, c.train), c.ridge)?;
    let predicted = decoder.predict(&rows(test_from, c.test));
    let truth = targets(test_from, c.test);
    let per_input = (0..m)
        .map(|j| {
            (0..k_max)
                .map(|k| {
                    let col = j * k_max + k;
                    let p: Vec<f64> = predicted.column(col).iter().copied().collect();
                    let y: Vec<f64> = truth.column(col).iter().copied().collect();
                    squared_correlation(&p, &y)
                })
                .collect()
        })
        .collect();
    Ok(MemoryCapacity { per_input })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::esn::{Activation, ReservoirParams, ReservoirWeights};

    /// Identity units, leaking rate 1, ones just below the diagonal and the input into
    /// unit 0: x_i(t) = u(t − i), a delay line of N taps. Its spectral radius is 0, so
    /// it is built from weights, not drawn.
    fn shift_register(n: usize) -> Reservoir {
        let w = (0..n)
            .map(|i| (0..n).map(|j| if i == j + 1 { 1.0 } else { 0.0 }).collect())
            .collect();
        let w_in = (0..n).map(|i| vec![if i == 0 { 1.0 } else { 0.0 }]).collect();
        Reservoir::from_weights(&ReservoirWeights {
            w_in,
            w,
            leaking_rate: 1.0,
            activation: Activation::Identity,
        })
        .unwrap()
    }

    #[test]
    fn a_shift_register_remembers_exactly_its_length() {
        let n = 10;
        let mc = memory_capacity(&shift_register(n), &CapacityConfig::default()).unwrap();
        let per_k = mc.per_delay();
        for (i, v) in per_k.iter().enumerate() {
            let k = i + 1;
            if k < n {
                assert!((v - 1.0).abs() < 1e-6, "MC_{k} = {v}");
            } else {
                assert!(*v < 0.02, "MC_{k} = {v}");
            }
        }
        assert!((mc.total() - (n - 1) as f64).abs() < 0.3, "{}", mc.total());
    }

    #[test]
    fn a_drawn_reservoir_stays_below_its_size_and_is_deterministic() {
        let p = ReservoirParams {
            size: 30,
            activation: Activation::Tanh,
            spectral_radius: 0.9,
            ..ReservoirParams::default()
        };
        let r = Reservoir::generate(&p, 2, 3).unwrap();
        let c = CapacityConfig {
            seed: 5,
            ..CapacityConfig::default()
        };
        let a = memory_capacity(&r, &c).unwrap();
        assert_eq!(a.per_input.len(), 2);
        assert!(a.total() > 1.0 && a.total() < 30.0, "{}", a.total());
        assert!(a.per_input.iter().flatten().all(|v| (0.0..=1.0 + 1e-12).contains(v)));
        assert!(a.per_delay().iter().all(|v| (0.0..=2.0 + 1e-12).contains(v)));
        assert_eq!(a, memory_capacity(&r, &c).unwrap());
    }

    #[test]
    fn a_washout_shorter_than_the_delays_is_an_error() {
        let c = CapacityConfig {
            washout: 10,
            ..CapacityConfig::default()
        };
        let e = memory_capacity(&shift_register(4), &c).unwrap_err().to_string();
        assert!(e.contains("washout"), "{e}");
    }
}
