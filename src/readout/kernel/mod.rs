//! The single-precision MLP kernel behind `precision = "f32"`: one Rprop epoch is a
//! sweep over blocks of [`CHUNK`] patterns, each taken through the forward pass, the
//! error and the backward pass while its activations are still in cache, so the
//! pattern set is read once per epoch and nothing but it has to live in memory.
//!
//! Layout. Inside a block everything is *feature-major*: row k of a block holds
//! feature k of its patterns, so a SIMD register holds one feature of 16 patterns
//! and every product is a broadcast weight times a vector of patterns. The last row
//! of every layer's input is constant 1, which turns each bias into one more weight.
//!
//! Numbers. Activations and products are f32 with fused multiply-adds; every weight
//! gradient is summed per block in f32 (16 lane sums, combined by a fixed tree) and
//! across blocks in f64; weights and Rprop state stay f64 (the caller's [`Mlp`]).
//! Each output element is computed by one fixed sequence of FMAs whatever the SIMD
//! width, so the AVX-512, AVX2 and portable paths give the same bits: a result does
//! not depend on the machine's vector unit (tested below).

use super::mlp::{FitReport, Mlp, OutputUnit};
use super::rprop::Rprop;
use crate::esn::Activation;
pub(crate) use crate::isa::Isa;

mod block;

use block::{Backward, dispatch};

/// Patterns per block in training. A block of 41 inputs is 42 KiB: it and all of a
/// 2 × 20 network's activations fit in L2 with room to spare.
pub(crate) const CHUNK: usize = 256;
/// Logical lanes of a gradient sum: fixed, so the summation order never depends on
/// the vector unit.
const LANES: usize = 16;
/// Columns of a block are padded to a multiple of this (the widest product tile).
const GROUP: usize = 32;

/// A pattern set in the kernel's block layout, with its targets.
#[derive(Debug, Clone, Default)]
pub struct Packed {
    rows: usize,
    /// Inputs + 1 (the constant row).
    width: usize,
    /// Columns per block.
    cols: usize,
    data: Vec<f32>,
    targets: Vec<f32>,
}

impl Packed {
    /// Pack row-major `inputs` (`n_in` per pattern) into blocks of at most `chunk`
    /// columns (a multiple of 32); a set smaller than a block gets one block just wide
    /// enough. Targets are needed for training only.
    pub fn pack(&mut self, inputs: &[f64], n_in: usize, targets: Option<&[f64]>, chunk: usize) {
        let rows = inputs.len() / n_in;
        let (width, cols, blocks) = self.lay_out(rows, n_in + 1, chunk);
        for b in 0..blocks {
            let block = &mut self.data[b * width * cols..(b + 1) * width * cols];
            let first = b * cols;
            let valid = cols.min(rows - first.min(rows));
            for c in 0..valid {
                let row = &inputs[(first + c) * n_in..(first + c + 1) * n_in];
                for (k, &v) in row.iter().enumerate() {
                    block[k * cols + c] = v as f32;
                }
            }
            block[n_in * cols..].fill(1.0);
        }
        self.targets.clear();
        if let Some(targets) = targets {
            assert_eq!(targets.len(), rows, "one target per pattern");
            self.targets.resize(blocks * cols, 0.0);
            for (t, &v) in self.targets.iter_mut().zip(targets) {
                *t = v as f32;
            }
        }
    }

    /// Pack the training set of a Q readout without an f64 copy: pattern i is feature
    /// row `patterns[i].0` of `features` (row-major, `f` wide) followed by the action
    /// input `actions[patterns[i].1]`, with target `targets[i]`.
    pub fn pack_patterns(
        &mut self,
        features: &[f64],
        f: usize,
        patterns: &[(usize, usize)],
        actions: &[f64],
        targets: &[f64],
        chunk: usize,
    ) {
        assert_eq!(patterns.len(), targets.len(), "one target per pattern");
        let (width, cols, blocks) = self.lay_out(patterns.len(), f + 2, chunk);
        for (i, &(r, a)) in patterns.iter().enumerate() {
            let (b, c) = (i / cols, i % cols);
            let block = &mut self.data[b * width * cols..(b + 1) * width * cols];
            for (k, &v) in features[r * f..(r + 1) * f].iter().enumerate() {
                block[k * cols + c] = v as f32;
            }
            block[f * cols + c] = actions[a] as f32;
        }
        for b in 0..blocks {
            self.data[(b * width + f + 1) * cols..(b + 1) * width * cols].fill(1.0);
        }
        self.targets.clear();
        self.targets.resize(blocks * cols, 0.0);
        for (t, &v) in self.targets.iter_mut().zip(targets) {
            *t = v as f32;
        }
    }

    /// Size the blocks for `rows` patterns of `width` rows (inputs + 1), zeroed;
    /// returns (width, columns per block, blocks).
    fn lay_out(&mut self, rows: usize, width: usize, chunk: usize) -> (usize, usize, usize) {
        debug_assert!(chunk.is_multiple_of(GROUP));
        let cols = rows.next_multiple_of(GROUP).clamp(GROUP, chunk);
        let blocks = rows.div_ceil(cols).max(1);
        self.rows = rows;
        self.width = width;
        self.cols = cols;
        self.data.clear();
        self.data.resize(blocks * width * cols, 0.0);
        (width, cols, blocks)
    }

    /// Number of patterns.
    pub fn rows(&self) -> usize {
        self.rows
    }

    fn blocks(&self) -> usize {
        self.data.len() / (self.width * self.cols).max(1)
    }

    fn block(&self, b: usize) -> &[f32] {
        &self.data[b * self.width * self.cols..(b + 1) * self.width * self.cols]
    }

    fn valid(&self, b: usize) -> usize {
        self.cols.min(self.rows.saturating_sub(b * self.cols))
    }
}

/// An f32 copy of an [`Mlp`]'s weights in the kernel's layout, with the buffers of one
/// block. Rebuilt from the f64 weights before every epoch ([`Net32::load`]).
#[derive(Debug, Clone, Default)]
pub struct Net32 {
    sizes: Vec<usize>,
    activation: Option<Activation>,
    output: OutputUnit,
    /// Per layer, k-major for the forward product: row k holds the weights from
    /// input k to every output, `(in + 1) × out`, the biases in the last row.
    w: Vec<Vec<f32>>,
    /// Per layer, k-major for back-propagation (`out × in`: W itself without the
    /// bias), whose product runs over the outputs.
    wt: Vec<Vec<f32>>,
    /// Per layer: `(out + 1) × cols`, the last row constant 1.
    acts: Vec<Vec<f32>>,
    /// Per layer: `out × cols`.
    deltas: Vec<Vec<f32>>,
    cols: usize,
}

impl Net32 {
    /// Copy `mlp`'s weights (rounded to f32) into the kernel layout.
    pub fn load(&mut self, mlp: &Mlp) {
        let sizes = mlp.sizes();
        if self.sizes != sizes {
            self.sizes = sizes.to_vec();
            self.w = (1..sizes.len())
                .map(|l| vec![0.0; sizes[l] * (sizes[l - 1] + 1)])
                .collect();
            self.wt = (1..sizes.len()).map(|l| vec![0.0; sizes[l] * sizes[l - 1]]).collect();
            self.cols = 0;
        }
        self.activation = Some(mlp.activation());
        self.output = mlp.output();
        let weights = mlp.weights();
        for l in 0..sizes.len() - 1 {
            let (n_in, n_out) = (sizes[l], sizes[l + 1]);
            let (w_off, b_off) = mlp.offsets()[l];
            let (w, wt) = (&mut self.w[l], &mut self.wt[l]);
            for i in 0..n_out {
                for j in 0..n_in {
                    let v = weights[w_off + i * n_in + j] as f32;
                    w[j * n_out + i] = v;
                    wt[i * n_in + j] = v;
                }
                w[n_in * n_out + i] = weights[b_off + i] as f32;
            }
        }
    }

    /// Size the block buffers for `cols` columns; capacity is kept, so alternating
    /// block widths (acting, testing, fitting) stop allocating after the first round.
    fn ensure_cols(&mut self, cols: usize) {
        let layers = self.sizes.len() - 1;
        if self.cols == cols && self.acts.len() == layers {
            return;
        }
        self.cols = cols;
        self.acts.resize_with(layers, Vec::new);
        self.deltas.resize_with(layers, Vec::new);
        for (l, &m) in self.sizes[1..].iter().enumerate() {
            self.acts[l].resize((m + 1) * cols, 0.0);
            self.acts[l][m * cols..].fill(1.0);
            self.deltas[l].resize(m * cols, 0.0);
        }
    }

    /// Network outputs of every pattern of `set` into `out` (one per pattern).
    pub fn forward(&mut self, set: &Packed, out: &mut [f64]) {
        self.forward_on(Isa::detect(), set, out);
    }

    pub(crate) fn forward_on(&mut self, isa: Isa, set: &Packed, out: &mut [f64]) {
        assert_eq!(
            set.width,
            self.sizes[0] + 1,
            "packed width differs from the network's inputs"
        );
        self.ensure_cols(set.cols);
        let top = self.sizes.len() - 2;
        for b in 0..set.blocks() {
            dispatch(isa, self, set.block(b), None);
            let valid = set.valid(b);
            for (o, &a) in out[b * set.cols..b * set.cols + valid].iter_mut().zip(&self.acts[top]) {
                *o = a as f64;
            }
        }
    }

    /// ∂E/∂w of E = ½ Σ (o − t)² over `set` into `grad` (the [`Mlp`]'s flat layout);
    /// returns E. Needs one output unit and targets in `set`.
    pub fn gradient(&mut self, mlp: &Mlp, set: &Packed, grad: &mut [f64]) -> f64 {
        self.gradient_on(Isa::detect(), mlp, set, grad)
    }

    pub(crate) fn gradient_on(&mut self, isa: Isa, mlp: &Mlp, set: &Packed, grad: &mut [f64]) -> f64 {
        assert_eq!(*self.sizes.last().unwrap(), 1, "gradient needs one output unit");
        assert_eq!(
            set.width,
            self.sizes[0] + 1,
            "packed width differs from the network's inputs"
        );
        assert_eq!(set.targets.len(), set.blocks() * set.cols, "gradient needs targets");
        self.ensure_cols(set.cols);
        grad.fill(0.0);
        let mut loss = 0.0;
        let offsets = mlp.offsets();
        for b in 0..set.blocks() {
            let targets = &set.targets[b * set.cols..(b + 1) * set.cols];
            let back = Backward {
                targets,
                valid: set.valid(b),
                grad: &mut *grad,
                offsets,
            };
            loss += dispatch(isa, self, set.block(b), Some(back));
        }
        loss
    }
}

/// Train `mlp` full-batch with Rprop for `epochs` epochs on the packed `set`, the
/// passes in f32 (`net` holds the f32 copy and the block buffers). Same contract as
/// [`super::train`].
pub fn train(
    mlp: &mut Mlp,
    rprop: &mut Rprop,
    set: &Packed,
    epochs: usize,
    net: &mut Net32,
    grad: &mut Vec<f64>,
) -> FitReport {
    let isa = Isa::detect();
    grad.resize(mlp.num_weights(), 0.0);
    let n = set.rows().max(1) as f64;
    let mut initial = f64::NAN;
    for epoch in 0..epochs {
        net.load(mlp);
        let loss = net.gradient_on(isa, mlp, set, grad);
        if epoch == 0 {
            initial = 2.0 * loss / n;
        }
        rprop.step(mlp.weights_mut(), grad);
    }
    net.load(mlp);
    let mut out = vec![0.0; set.rows()];
    net.forward_on(isa, set, &mut out);
    let final_mse = out
        .iter()
        .zip(&set.targets)
        .map(|(&o, &t)| (o - t as f64) * (o - t as f64))
        .sum::<f64>()
        / n;
    FitReport {
        initial_mse: initial,
        final_mse,
    }
}

#[cfg(test)]
mod tests;
