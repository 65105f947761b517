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

/// What the backward pass of one block needs besides the network.
struct Backward<'a> {
    targets: &'a [f32],
    valid: usize,
    grad: &'a mut [f64],
    offsets: &'a [(usize, usize)],
}

fn dispatch(isa: Isa, net: &mut Net32, x: &[f32], back: Option<Backward>) -> f64 {
    match isa {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: `Isa::Avx512` is only chosen when the CPU reports AVX-512F and FMA.
        Isa::Avx512 => unsafe { block_avx512(net, x, back) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: `Isa::Avx2` is only chosen when the CPU reports AVX2 and FMA.
        Isa::Avx2 => unsafe { block_avx2(net, x, back) },
        _ => block::<Portable, 4, 1, 2, 2>(net, x, back),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx2,fma")]
fn block_avx512(net: &mut Net32, x: &[f32], back: Option<Backward>) -> f64 {
    // 10 × 32 product tile = 20 zmm accumulators; 4 × 4 gradient tile = 16.
    block::<x86::Avx512, 10, 2, 4, 4>(net, x, back)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn block_avx2(net: &mut Net32, x: &[f32], back: Option<Backward>) -> f64 {
    // 5 × 16 product tile = 10 ymm accumulators; 2 × 3 gradient tile = 12.
    block::<x86::Avx2, 5, 1, 2, 3>(net, x, back)
}

/// 16 f32 lanes and the four operations the kernel needs. Implementations differ
/// only in how many registers hold the 16 lanes, so every path computes the same
/// per-lane FMA chains. Callers must run on a CPU with the implementation's features.
trait Simd {
    type V: Copy;
    unsafe fn splat(x: f32) -> Self::V;
    /// Lanes from `p[0..16]`.
    unsafe fn load(p: &[f32]) -> Self::V;
    /// a·b + c, fused, per lane.
    unsafe fn fma(a: Self::V, b: Self::V, c: Self::V) -> Self::V;
    /// Lanes into `p[0..16]`.
    unsafe fn store(v: Self::V, p: &mut [f32]);
}

/// Plain Rust; `mul_add` is an exact FMA in hardware or in software.
struct Portable;

impl Simd for Portable {
    type V = [f32; LANES];
    #[inline(always)]
    unsafe fn splat(x: f32) -> Self::V {
        [x; LANES]
    }
    #[inline(always)]
    unsafe fn load(p: &[f32]) -> Self::V {
        p[..LANES].try_into().unwrap()
    }
    #[inline(always)]
    unsafe fn fma(a: Self::V, b: Self::V, c: Self::V) -> Self::V {
        std::array::from_fn(|l| a[l].mul_add(b[l], c[l]))
    }
    #[inline(always)]
    unsafe fn store(v: Self::V, p: &mut [f32]) {
        p[..LANES].copy_from_slice(&v);
    }
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::{LANES, Simd};
    use std::arch::x86_64::*;

    /// One zmm register.
    pub(super) struct Avx512;
    /// Two ymm registers.
    pub(super) struct Avx2;

    // SAFETY (all methods): the slices are checked to hold 16 lanes; the callers run
    // only where the features exist (see `dispatch`).
    impl Simd for Avx512 {
        type V = __m512;
        #[inline(always)]
        unsafe fn splat(x: f32) -> __m512 {
            unsafe { _mm512_set1_ps(x) }
        }
        #[inline(always)]
        unsafe fn load(p: &[f32]) -> __m512 {
            assert!(p.len() >= LANES);
            unsafe { _mm512_loadu_ps(p.as_ptr()) }
        }
        #[inline(always)]
        unsafe fn fma(a: __m512, b: __m512, c: __m512) -> __m512 {
            unsafe { _mm512_fmadd_ps(a, b, c) }
        }
        #[inline(always)]
        unsafe fn store(v: __m512, p: &mut [f32]) {
            assert!(p.len() >= LANES);
            unsafe { _mm512_storeu_ps(p.as_mut_ptr(), v) }
        }
    }

    impl Simd for Avx2 {
        type V = [__m256; 2];
        #[inline(always)]
        unsafe fn splat(x: f32) -> Self::V {
            unsafe { [_mm256_set1_ps(x); 2] }
        }
        #[inline(always)]
        unsafe fn load(p: &[f32]) -> Self::V {
            assert!(p.len() >= LANES);
            unsafe { [_mm256_loadu_ps(p.as_ptr()), _mm256_loadu_ps(p.as_ptr().add(8))] }
        }
        #[inline(always)]
        unsafe fn fma(a: Self::V, b: Self::V, c: Self::V) -> Self::V {
            unsafe { [_mm256_fmadd_ps(a[0], b[0], c[0]), _mm256_fmadd_ps(a[1], b[1], c[1])] }
        }
        #[inline(always)]
        unsafe fn store(v: Self::V, p: &mut [f32]) {
            assert!(p.len() >= LANES);
            unsafe {
                _mm256_storeu_ps(p.as_mut_ptr(), v[0]);
                _mm256_storeu_ps(p.as_mut_ptr().add(8), v[1]);
            }
        }
    }
}

/// Forward pass of one block and, with `back`, its error and backward pass; returns
/// the block's ½ Σ (o − t)² (0 without `back`). `TJ × 16·NV` is the product tile
/// (outputs × columns), `TI × TK` the gradient tile: they set speed, never the result.
#[inline(always)]
fn block<S: Simd, const TJ: usize, const NV: usize, const TI: usize, const TK: usize>(
    net: &mut Net32,
    x: &[f32],
    back: Option<Backward>,
) -> f64 {
    let cols = net.cols;
    let layers = net.sizes.len() - 1;
    let hidden = net.activation.unwrap_or(Activation::Logistic);
    for l in 0..layers {
        let (n_in, n_out) = (net.sizes[l], net.sizes[l + 1]);
        let (before, after) = net.acts.split_at_mut(l);
        let input = if l == 0 { x } else { &before[l - 1][..] };
        let out = &mut after[0][..n_out * cols];
        dense::<S, TJ, NV>(&net.w[l], n_out, n_in + 1, input, cols, out);
        if l + 1 < layers {
            activate(hidden, out);
        } else if net.output == OutputUnit::Logistic {
            for v in out.iter_mut() {
                *v = logistic(*v);
            }
        }
    }
    let Some(back) = back else {
        return 0.0;
    };
    // Output error: δ = (o − t)·f′(o); padded columns get δ = 0 and so add nothing.
    let top = layers - 1;
    let mut loss = 0.0f64;
    {
        let (o, d) = (&net.acts[top][..cols], &mut net.deltas[top][..cols]);
        for c in 0..cols {
            if c < back.valid {
                let e = o[c] - back.targets[c];
                loss += 0.5 * (e as f64) * (e as f64);
                d[c] = flush(match net.output {
                    OutputUnit::Logistic => e * (o[c] * (1.0 - o[c])),
                    OutputUnit::Linear => e,
                });
            } else {
                d[c] = 0.0;
            }
        }
    }
    for l in (0..layers).rev() {
        let (n_in, n_out) = (net.sizes[l], net.sizes[l + 1]);
        let input = if l == 0 { x } else { &net.acts[l - 1][..] };
        let (w_off, b_off) = back.offsets[l];
        outer::<S, TI, TK>(&net.deltas[l], n_out, input, n_in + 1, cols, back.grad, |i, k| {
            if k < n_in { w_off + i * n_in + k } else { b_off + i }
        });
        if l > 0 {
            let (lower, upper) = net.deltas.split_at_mut(l);
            let prev = &mut lower[l - 1][..n_in * cols];
            dense::<S, TJ, NV>(&net.wt[l], n_in, n_out, &upper[0], cols, prev);
            let a = &net.acts[l - 1][..n_in * cols];
            // `for` loops, not `for_each`: the adapter's `fold` may stay out of line
            // and be compiled without the block's vector features (seen in a profile).
            match hidden {
                Activation::Logistic => {
                    for (d, &a) in prev.iter_mut().zip(a) {
                        *d = flush(*d * (a * (1.0 - a)));
                    }
                }
                Activation::Tanh => {
                    for (d, &a) in prev.iter_mut().zip(a) {
                        *d = flush(*d * (1.0 - a * a));
                    }
                }
                Activation::Relu => {
                    for (d, &a) in prev.iter_mut().zip(a) {
                        *d = flush(*d * (a > 0.0) as u8 as f32);
                    }
                }
                Activation::Identity => {
                    for d in prev.iter_mut() {
                        *d = flush(*d);
                    }
                }
            }
        }
    }
    loss
}

/// y[j, c] = Σ_k w[k, j]·x[k, c] for j < m, c < cols (`w` k-major kn × m, `x` and
/// `y` feature-major with `cols` columns), each sum one FMA chain in k order.
#[inline(always)]
fn dense<S: Simd, const TJ: usize, const NV: usize>(
    w: &[f32],
    m: usize,
    kn: usize,
    x: &[f32],
    cols: usize,
    y: &mut [f32],
) {
    let width = NV * LANES;
    assert!(cols.is_multiple_of(width) && w.len() >= m * kn && x.len() >= kn * cols && y.len() >= m * cols);
    let full = m - m % TJ;
    for v in (0..cols).step_by(width) {
        let mut j = 0;
        while j < full {
            dense_tile::<S, TJ, NV>(w, m, kn, x, cols, (j, v), y);
            j += TJ;
        }
        while j < m {
            dense_tile::<S, 1, NV>(w, m, kn, x, cols, (j, v), y);
            j += 1;
        }
    }
}

#[inline(always)]
fn dense_tile<S: Simd, const TJ: usize, const NV: usize>(
    w: &[f32],
    m: usize,
    kn: usize,
    x: &[f32],
    cols: usize,
    (j0, v): (usize, usize),
    y: &mut [f32],
) {
    // SAFETY: see `Simd`; every slice passed to `load` and `store` holds 16 lanes.
    unsafe {
        let mut acc = [[S::splat(0.0); NV]; TJ];
        for k in 0..kn {
            let xk = &x[k * cols + v..k * cols + v + NV * LANES];
            let xs: [S::V; NV] = std::array::from_fn(|q| S::load(&xk[q * LANES..]));
            let wk: &[f32; TJ] = w[k * m + j0..k * m + j0 + TJ].try_into().unwrap();
            for t in 0..TJ {
                let wv = S::splat(wk[t]);
                for q in 0..NV {
                    acc[t][q] = S::fma(wv, xs[q], acc[t][q]);
                }
            }
        }
        for (t, row) in acc.iter().enumerate() {
            for (q, &lanes) in row.iter().enumerate() {
                let at = (j0 + t) * cols + v + q * LANES;
                S::store(lanes, &mut y[at..at + LANES]);
            }
        }
    }
}

/// g[index(i, k)] += Σ_c d[i, c]·a[k, c] for i < m, k < n (`d`, `a` feature-major with
/// `cols` columns): per pair 16 lane sums (lane l takes the columns c ≡ l mod 16, in
/// order), then a fixed tree over the lanes, then one f64 addition.
#[inline(always)]
fn outer<S: Simd, const TI: usize, const TK: usize>(
    d: &[f32],
    m: usize,
    a: &[f32],
    n: usize,
    cols: usize,
    g: &mut [f64],
    index: impl Fn(usize, usize) -> usize + Copy,
) {
    assert!(cols.is_multiple_of(LANES) && d.len() >= m * cols && a.len() >= n * cols);
    let (full_i, full_k) = (m - m % TI, n - n % TK);
    let mut i = 0;
    while i < m {
        let ti = if i < full_i { TI } else { 1 };
        let mut k = 0;
        while k < n {
            let tk = if k < full_k { TK } else { 1 };
            match (ti == TI, tk == TK) {
                (true, true) => outer_tile::<S, TI, TK>(d, i, a, k, cols, g, index),
                (true, false) => outer_tile::<S, TI, 1>(d, i, a, k, cols, g, index),
                (false, true) => outer_tile::<S, 1, TK>(d, i, a, k, cols, g, index),
                (false, false) => outer_tile::<S, 1, 1>(d, i, a, k, cols, g, index),
            }
            k += tk;
        }
        i += ti;
    }
}

#[inline(always)]
fn outer_tile<S: Simd, const TI: usize, const TK: usize>(
    d: &[f32],
    i0: usize,
    a: &[f32],
    k0: usize,
    cols: usize,
    g: &mut [f64],
    index: impl Fn(usize, usize) -> usize,
) {
    let drows: [&[f32]; TI] = std::array::from_fn(|t| &d[(i0 + t) * cols..(i0 + t + 1) * cols]);
    let arows: [&[f32]; TK] = std::array::from_fn(|t| &a[(k0 + t) * cols..(k0 + t + 1) * cols]);
    let mut lanes = [0.0f32; LANES];
    // SAFETY: see `Simd`; every slice passed to `load` and `store` holds 16 lanes.
    unsafe {
        let mut acc = [[S::splat(0.0); TK]; TI];
        for v in (0..cols).step_by(LANES) {
            let xs: [S::V; TK] = std::array::from_fn(|t| S::load(&arows[t][v..v + LANES]));
            for s in 0..TI {
                let ds = S::load(&drows[s][v..v + LANES]);
                for t in 0..TK {
                    acc[s][t] = S::fma(ds, xs[t], acc[s][t]);
                }
            }
        }
        for s in 0..TI {
            for t in 0..TK {
                S::store(acc[s][t], &mut lanes);
                let mut width = LANES / 2;
                while width > 0 {
                    for l in 0..width {
                        lanes[l] += lanes[l + width];
                    }
                    width /= 2;
                }
                g[index(i0 + s, k0 + t)] += lanes[0] as f64;
            }
        }
    }
}

/// Errors smaller than this are set to zero. A saturated network makes errors and
/// activations of 10⁻³⁰ and below, whose products are subnormal floats; x86 cores
/// take a microcode assist of ~100 cycles on every such FMA (measured: a delay-line
/// NFQ run went 4× slower than in f64). With the error floor and the logistic's
/// floor of 1.6·10⁻¹⁸ (see [`logistic`]) no product of the kernel is subnormal. What
/// is dropped is below 10⁻³⁵ per pattern, far under f32's resolution of any gradient
/// that Rprop's sign test could see.
const DELTA_FLOOR: f32 = 1e-18;

#[inline(always)]
fn flush(d: f32) -> f32 {
    if d.abs() < DELTA_FLOOR { 0.0 } else { d }
}

#[inline(always)]
fn activate(f: Activation, v: &mut [f32]) {
    match f {
        Activation::Logistic => {
            for z in v.iter_mut() {
                *z = logistic(*z);
            }
        }
        // tanh z = 2σ(2z) − 1
        Activation::Tanh => {
            for z in v.iter_mut() {
                *z = 2.0 * logistic(2.0 * *z) - 1.0;
            }
        }
        Activation::Relu => {
            for z in v.iter_mut() {
                *z = z.max(0.0);
            }
        }
        Activation::Identity => {}
    }
}

/// σ(z) = 1 / (1 + e^(−z)) with an exponential built from FMAs and bit operations
/// only, so that it vectorises and gives the same bits on every machine (a libm `exp`
/// does neither). e^x = 2^n·e^r with n = round(x / ln 2), |r| ≤ ln 2 / 2, and e^r
/// from its Taylor polynomial of degree 6 (relative error < 2·10⁻⁷, about 1 ulp).
/// The argument is clamped to |z| ≤ 41: σ(41) rounds to 1 in f32 anyway, and σ(−41)
/// = 1.6·10⁻¹⁸ is the output's floor, which keeps every intermediate and every
/// product with it out of the subnormal range (see [`DELTA_FLOOR`]).
#[inline(always)]
pub(crate) fn logistic(z: f32) -> f32 {
    const LOG2E: f32 = std::f32::consts::LOG2_E;
    const LN2_HI: f32 = 0.693_145_75;
    const LN2_LO: f32 = 1.428_606_8e-6;
    // 1.5·2²³: adding it rounds to an integer held in the low mantissa bits.
    const MAGIC: f32 = 12_582_912.0;
    let x = (-z).clamp(-41.0, 41.0);
    let t = x.mul_add(LOG2E, MAGIC);
    let n = t - MAGIC;
    let r = n.mul_add(-LN2_HI, x);
    let r = n.mul_add(-LN2_LO, r);
    let mut p: f32 = 1.0 / 720.0;
    p = p.mul_add(r, 1.0 / 120.0);
    p = p.mul_add(r, 1.0 / 24.0);
    p = p.mul_add(r, 1.0 / 6.0);
    p = p.mul_add(r, 0.5);
    p = p.mul_add(r, 1.0);
    p = p.mul_add(r, 1.0);
    let ni = t.to_bits().wrapping_sub(MAGIC.to_bits());
    let scale = f32::from_bits(ni.wrapping_add(127) << 23);
    1.0 / p.mul_add(scale, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::readout::mlp::Workspace;
    use crate::rng::{Stream, stream};
    use rand::Rng;

    fn problem(
        rows: usize,
        n_in: usize,
        hidden: &[usize],
        act: Activation,
        out: OutputUnit,
    ) -> (Mlp, Vec<f64>, Vec<f64>) {
        let mut rng = stream(7, Stream::TestSet);
        let mut sizes = vec![n_in];
        sizes.extend(hidden);
        sizes.push(1);
        let mut mlp = Mlp::new(&sizes, act, out);
        mlp.init(&mut rng, 0.5);
        let x = (0..rows * n_in).map(|_| rng.random_range(-1.0..1.0)).collect();
        let t = (0..rows).map(|_| rng.random_range(0.05..0.95)).collect();
        (mlp, x, t)
    }

    #[test]
    fn logistic_is_within_a_few_ulp_of_the_exact_one() {
        let mut worst = 0.0f64;
        for i in -410_000..=410_000 {
            let z = (i as f64 * 1e-4) as f32;
            let exact = 1.0 / (1.0 + (-(z as f64)).exp());
            let ours = logistic(z) as f64;
            worst = worst.max(((ours - exact) / exact).abs());
        }
        // Measured 1.6e-7; f32's ulp is 6e-8 relative.
        assert!(worst < 3e-7, "worst relative error {worst:e}");
        assert_eq!(logistic(-200.0), logistic(-41.0));
        assert_eq!(logistic(200.0), 1.0);
        assert!(logistic(-200.0) > 1e-18 && logistic(-41.0) < 2e-18);
    }

    #[test]
    fn forward_and_gradient_match_the_f64_reference() {
        // Sizes that exercise every tile remainder and a partial last block.
        for (rows, n_in, hidden, act, out) in [
            (300, 7, vec![20, 20], Activation::Logistic, OutputUnit::Logistic),
            (45, 3, vec![5, 11], Activation::Tanh, OutputUnit::Linear),
            (530, 41, vec![13], Activation::Relu, OutputUnit::Logistic),
        ] {
            let (mlp, x, t) = problem(rows, n_in, &hidden, act, out);
            let mut ws = Workspace::default();
            let reference_out = mlp.forward(&x, &mut ws).to_vec();
            let mut reference_grad = vec![0.0; mlp.num_weights()];
            let reference_loss = mlp.gradient(&x, &t, &mut ws, &mut reference_grad);

            let mut net = Net32::default();
            net.load(&mlp);
            let mut set = Packed::default();
            set.pack(&x, n_in, Some(&t), CHUNK);
            let mut grad = vec![0.0; mlp.num_weights()];
            let loss = net.gradient(&mlp, &set, &mut grad);
            let mut outs = vec![0.0; rows];
            let mut infer = Packed::default();
            infer.pack(&x, n_in, None, CHUNK);
            net.forward(&infer, &mut outs);

            for (a, b) in outs.iter().zip(&reference_out) {
                assert!((a - b).abs() < 2e-5 * (1.0 + b.abs()), "{act:?}: output {a} vs {b}");
            }
            assert!(
                (loss - reference_loss).abs() < 1e-4 * reference_loss,
                "{loss} vs {reference_loss}"
            );
            let scale = reference_grad.iter().fold(0.0f64, |m, g| m.max(g.abs()));
            for (i, (a, b)) in grad.iter().zip(&reference_grad).enumerate() {
                assert!(
                    (a - b).abs() < 1e-4 * scale,
                    "{act:?}: weight {i}: {a} vs {b} (scale {scale})"
                );
            }
        }
    }

    #[test]
    fn every_vector_unit_gives_the_same_bits() {
        let (mlp, x, t) = problem(700, 41, &[20, 20], Activation::Logistic, OutputUnit::Logistic);
        let mut set = Packed::default();
        set.pack(&x, 41, Some(&t), CHUNK);
        let run = |isa: Isa| {
            let mut net = Net32::default();
            net.load(&mlp);
            let mut grad = vec![0.0; mlp.num_weights()];
            let loss = net.gradient_on(isa, &mlp, &set, &mut grad);
            let mut outs = vec![0.0; 700];
            net.forward_on(isa, &set, &mut outs);
            (
                loss.to_bits(),
                grad.iter().map(|g| g.to_bits()).collect::<Vec<_>>(),
                outs,
            )
        };
        let portable = run(Isa::Portable);
        for isa in [Isa::Avx2, Isa::Avx512] {
            let usable = match isa {
                Isa::Avx512 => Isa::detect() == Isa::Avx512,
                Isa::Avx2 => Isa::detect() != Isa::Portable,
                Isa::Portable => true,
            };
            if usable {
                assert!(run(isa) == portable, "{isa:?} differs from the portable path");
            }
        }
    }

    #[test]
    fn packing_patterns_equals_packing_their_rows() {
        let features: Vec<f64> = (0..40 * 3).map(|i| (i as f64 * 0.37).sin()).collect();
        let patterns: Vec<(usize, usize)> = (0..70).map(|i| ((i * 7) % 40, i % 2)).collect();
        let actions = [-1.0, 1.0];
        let targets: Vec<f64> = (0..70).map(|i| i as f64 / 70.0).collect();
        let mut rows = Vec::new();
        for &(r, a) in &patterns {
            rows.extend_from_slice(&features[r * 3..(r + 1) * 3]);
            rows.push(actions[a]);
        }
        let (mut one, mut two) = (Packed::default(), Packed::default());
        one.pack(&rows, 4, Some(&targets), 64);
        two.pack_patterns(&features, 3, &patterns, &actions, &targets, 64);
        assert_eq!((one.rows, one.width, one.cols), (two.rows, two.width, two.cols));
        assert_eq!(one.data, two.data);
        assert_eq!(one.targets, two.targets);
    }

    #[test]
    fn inference_does_not_depend_on_how_the_set_is_blocked() {
        let (mlp, x, _) = problem(100, 5, &[20, 20], Activation::Logistic, OutputUnit::Logistic);
        let mut net = Net32::default();
        net.load(&mlp);
        let mut whole = vec![0.0; 100];
        let mut set = Packed::default();
        set.pack(&x, 5, None, CHUNK);
        net.forward(&set, &mut whole);
        for (r, &expected) in whole.iter().enumerate() {
            let mut one = [0.0];
            set.pack(&x[r * 5..(r + 1) * 5], 5, None, CHUNK);
            net.forward(&set, &mut one);
            assert_eq!(one[0].to_bits(), expected.to_bits(), "row {r}");
        }
    }
}
