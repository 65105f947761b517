//! The update product of a large reservoir (N ≥ [`PACKED_FROM`]): W_in·u + W·x for a
//! batch of states, with [W_in | W] packed once, when the reservoir is drawn.
//!
//! Why its own kernel. A general GEMM packs its right-hand matrix on every call: for
//! one trajectory (a batch of one state, stepped 200 times) that is a copy of all of W
//! per step, more work than the product itself. Here the weights sit in the kernel's
//! layout for the reservoir's life, so a step of one state streams W once and a step of
//! a hundred test rollouts runs at the FMA units' pace.
//!
//! Layout. Units are grouped in panels of [`TILE`]; for every input j of the joined
//! input [u | x] (M + N of them) a panel has a 16-bit mask of which of its units'
//! weights from j are non-zero, and those weights, in order. Half of a default W is
//! zero, and a step of one state is bound by reading the weights from memory: the
//! masks halve what it reads (ReservoirPy's CSR matrix reads 12 bytes per non-zero, this
//! layout 8 and 1/8). Block by block the weights are expanded back into a dense tile in
//! L1, zeros included, for the product.
//!
//! Numbers. Every element of the product is one chain of fused multiply-adds over the
//! joined input in order (u first, then x), started from 0. The tile shape, the batch
//! size, the blocking over inputs and the vector unit only decide which chains run side
//! by side, so a state stepped alone and the same state stepped in a batch of any size
//! get the same bits on every machine (tested). The chain differs from the general
//! GEMM's order used below `PACKED_FROM`, so results of large reservoirs are keyed by
//! their own version (`esfq::reservoir_kernel_version`).

use nalgebra::DMatrix;

use crate::isa::Isa;

/// Reservoirs of at least this many units step through this kernel. Every reservoir
/// with an MLP readout in the experiments (and every size the search may pick) is
/// smaller, so their results are untouched by it.
pub const PACKED_FROM: usize = 256;
/// f64 lanes of one vector.
const LANES: usize = 8;
/// Units per panel: two vectors.
pub(crate) const TILE: usize = 2 * LANES;
/// Inputs per block: a block of the panel (32 KiB) stays in L1 while every state of
/// the batch runs over it, and the batch's slice of inputs (2 KiB per state) in L2.
const KC: usize = 256;

/// [W_in | W] in panels of [`TILE`] units, zeros left out.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Packed {
    /// Units N.
    n: usize,
    /// Inputs M.
    m: usize,
    /// Panels ⌈N / TILE⌉.
    tiles: usize,
    /// Per panel t and input j (`t·K + j`): bit l set if unit t·TILE + l has a
    /// non-zero weight from input j.
    masks: Vec<u16>,
    /// The non-zero weights, by panel, input and unit; [`TILE`] zeros at the end, so an
    /// expansion may read a full vector past the last one.
    values: Vec<f64>,
    /// Per panel and block of [`KC`] inputs, where its weights start in `values`.
    starts: Vec<usize>,
}

impl Packed {
    pub(crate) fn new(w_in: &DMatrix<f64>, w: &DMatrix<f64>) -> Self {
        let (n, m) = (w.nrows(), w_in.ncols());
        let (k, tiles) = (m + n, n.div_ceil(TILE));
        let mut masks = vec![0u16; tiles * k];
        let mut values = Vec::new();
        let mut starts = Vec::with_capacity(tiles * k.div_ceil(KC));
        for t in 0..tiles {
            for j in 0..k {
                if j % KC == 0 {
                    starts.push(values.len());
                }
                for l in 0..TILE.min(n - t * TILE) {
                    let i = t * TILE + l;
                    let v = if j < m { w_in[(i, j)] } else { w[(i, j - m)] };
                    if v != 0.0 {
                        masks[t * k + j] |= 1 << l;
                        values.push(v);
                    }
                }
            }
        }
        values.extend([0.0; TILE]);
        Packed {
            n,
            m,
            tiles,
            masks,
            values,
            starts,
        }
    }

    /// `pre` (row-major `batch × N`) = W_in·u + W·x for each row of `inputs`
    /// (`batch × M`) and `states` (`batch × N`).
    pub(crate) fn product(&self, inputs: &[f64], states: &[f64], pre: &mut [f64]) {
        self.product_on(Isa::detect(), inputs, states, pre);
    }

    pub(crate) fn product_on(&self, isa: Isa, inputs: &[f64], states: &[f64], pre: &mut [f64]) {
        let (n, m) = (self.n, self.m);
        let batch = states.len() / n;
        assert_eq!(states.len(), batch * n, "states are not a whole number of rows");
        assert_eq!(inputs.len(), batch * m, "inputs: expected {batch}×{m} values");
        assert!(pre.len() >= batch * n, "pre: expected {batch}×{n} values");
        // The joined inputs [u | x], one row per state: a copy of O(batch · K) against
        // the product's O(batch · K · N).
        let k = m + n;
        let mut joined = vec![0.0; batch * k];
        for (r, row) in joined.chunks_exact_mut(k).enumerate() {
            row[..m].copy_from_slice(&inputs[r * m..(r + 1) * m]);
            row[m..].copy_from_slice(&states[r * n..(r + 1) * n]);
        }
        let job = Job {
            packed: self,
            joined: &joined,
            batch,
            pre: &mut pre[..batch * n],
        };
        match isa {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `Isa::Avx512` is only chosen when the CPU reports AVX-512F and FMA.
            Isa::Avx512 => unsafe { product_avx512(job) },
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `Isa::Avx2` is only chosen when the CPU reports AVX2 and FMA.
            Isa::Avx2 => unsafe { product_avx2(job) },
            _ => product_portable(job),
        }
    }
}

/// Panels side by side in a step of one state: 8 independent chains of 8 lanes, enough
/// to hide the FMA latency that a single panel's two chains would wait on.
const GROUP: usize = 4;
/// Inputs per expanded block of the one-state step: the group's tiles (32 KiB) in L1.
const KS: usize = 64;

/// A step of one state (a trajectory's features): [`GROUP`] panels at a time over all
/// inputs, the chains held in registers throughout. The chains are those of
/// [`blocks`], so the bits are too.
#[inline(always)]
fn single<S: Simd>(job: Job) {
    let Job {
        packed, joined, pre, ..
    } = job;
    let (n, k) = (packed.n, packed.m + packed.n);
    let x = &joined[..k];
    let mut dense = vec![0.0; GROUP * KS * TILE];
    for t0 in (0..packed.tiles).step_by(GROUP) {
        let g = GROUP.min(packed.tiles - t0);
        let mut at: [usize; GROUP] = std::array::from_fn(|q| {
            if q < g {
                packed.starts[(t0 + q) * k.div_ceil(KC)]
            } else {
                0
            }
        });
        if g < GROUP {
            dense[g * KS * TILE..].fill(0.0);
        }
        // SAFETY: loads and stores stay inside `dense` (GROUP · KS · TILE values) and
        // `x` (k values); the CPU has `S`'s features.
        unsafe {
            let zero = S::splat(0.0);
            let mut acc = [[zero; 2]; GROUP];
            for kb in (0..k).step_by(KS) {
                let len = KS.min(k - kb);
                for q in 0..g {
                    let t = t0 + q;
                    let masks = &packed.masks[t * k + kb..t * k + kb + len];
                    let tile = &mut dense[q * KS * TILE..(q * KS + len) * TILE];
                    at[q] += S::expand(masks, &packed.values[at[q]..], tile);
                }
                let d = dense.as_ptr();
                for j in 0..len {
                    let xj = S::splat(*x.get_unchecked(kb + j));
                    for (q, a) in acc.iter_mut().enumerate() {
                        let w = d.add((q * KS + j) * TILE);
                        a[0] = S::fma(xj, S::load_ptr(w), a[0]);
                        a[1] = S::fma(xj, S::load_ptr(w.add(LANES)), a[1]);
                    }
                }
            }
            for (q, a) in acc.iter().enumerate().take(g) {
                let mut out = [0.0; TILE];
                S::store(a[0], &mut out[..LANES]);
                S::store(a[1], &mut out[LANES..]);
                let t = t0 + q;
                let units = TILE.min(n - t * TILE);
                pre[t * TILE..t * TILE + units].copy_from_slice(&out[..units]);
            }
        }
    }
}

struct Job<'a> {
    packed: &'a Packed,
    joined: &'a [f64],
    batch: usize,
    pre: &'a mut [f64],
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx2,fma")]
fn product_avx512(job: Job) {
    // 6 states × 16 units = 12 zmm accumulators.
    product_with::<x86::Avx512, 6>(job)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn product_avx2(job: Job) {
    // 3 states × 16 units = 12 ymm accumulators.
    product_with::<x86::Avx2, 3>(job)
}

fn product_portable(job: Job) {
    product_with::<Portable, 4>(job)
}

/// One state through [`single`], a batch through [`blocks`] in groups of `R`.
#[inline(always)]
fn product_with<S: Simd, const R: usize>(job: Job) {
    if job.batch == 1 {
        single::<S>(job)
    } else {
        blocks::<S, R>(job)
    }
}

/// The loop over input blocks, panels and groups of `R` states (fewer for the last
/// group). A chain's partial sum is carried from one input block to the next through
/// `pre`, so the blocking never splits a chain.
#[inline(always)]
fn blocks<S: Simd, const R: usize>(job: Job) {
    let Job {
        packed,
        joined,
        batch,
        pre,
    } = job;
    let (n, k) = (packed.n, packed.m + packed.n);
    let blocks_per_tile = k.div_ceil(KC);
    let mut dense = vec![0.0; KC * TILE];
    for (b, kb) in (0..k).step_by(KC).enumerate() {
        let len = KC.min(k - kb);
        for t in 0..packed.tiles {
            let masks = &packed.masks[t * k + kb..t * k + kb + len];
            let values = &packed.values[packed.starts[t * blocks_per_tile + b]..];
            let panel = &mut dense[..len * TILE];
            // SAFETY: `values` holds every weight the masks name, plus TILE zeros.
            unsafe { S::expand(masks, values, panel) };
            let panel = &*panel;
            let units = TILE.min(n - t * TILE);
            let mut r0 = 0;
            while r0 < batch {
                let rows = R.min(batch - r0);
                let mut acc = [[0.0; TILE]; R];
                if kb > 0 {
                    for (r, a) in acc.iter_mut().enumerate().take(rows) {
                        let at = (r0 + r) * n + t * TILE;
                        a[..units].copy_from_slice(&pre[at..at + units]);
                    }
                }
                let x = |r: usize| {
                    let at = (r0 + r) * k + kb;
                    &joined[at..at + len]
                };
                // SAFETY (all arms): every `x(r)` and `panel` hold `len` inputs.
                match rows {
                    1 => unsafe { chains::<S, 1>(panel, [x(0)], &mut acc) },
                    2 => unsafe { chains::<S, 2>(panel, [x(0), x(1)], &mut acc) },
                    3 => unsafe { chains::<S, 3>(panel, [x(0), x(1), x(2)], &mut acc) },
                    4 => unsafe { chains::<S, 4>(panel, [x(0), x(1), x(2), x(3)], &mut acc) },
                    5 => unsafe { chains::<S, 5>(panel, [x(0), x(1), x(2), x(3), x(4)], &mut acc) },
                    _ => unsafe { chains::<S, 6>(panel, [x(0), x(1), x(2), x(3), x(4), x(5)], &mut acc) },
                }
                for (r, a) in acc.iter().enumerate().take(rows) {
                    let at = (r0 + r) * n + t * TILE;
                    pre[at..at + units].copy_from_slice(&a[..units]);
                }
                r0 += rows;
            }
        }
    }
}

/// `Q` states against one block of one panel: acc[r][l] += x_r[j]·panel[j][l] for j in
/// order, one fused multiply-add at a time.
///
/// # Safety
/// `panel` holds `x[r].len() · TILE` weights and every `x[r]` the same length; the
/// CPU has `S`'s features. `Q ≤ acc.len()`.
#[inline(always)]
unsafe fn chains<S: Simd, const Q: usize>(panel: &[f64], x: [&[f64]; Q], acc: &mut [[f64; TILE]]) {
    let len = x[0].len();
    debug_assert!(panel.len() == len * TILE && x.iter().all(|r| r.len() == len) && Q <= acc.len());
    unsafe {
        let mut a: [[S::V; 2]; Q] = std::array::from_fn(|r| [S::load(&acc[r][..LANES]), S::load(&acc[r][LANES..])]);
        for j in 0..len {
            let w = panel.as_ptr().add(j * TILE);
            let (w0, w1) = (S::load_ptr(w), S::load_ptr(w.add(LANES)));
            for r in 0..Q {
                let xr = S::splat(*x[r].get_unchecked(j));
                a[r][0] = S::fma(xr, w0, a[r][0]);
                a[r][1] = S::fma(xr, w1, a[r][1]);
            }
        }
        for r in 0..Q {
            S::store(a[r][0], &mut acc[r][..LANES]);
            S::store(a[r][1], &mut acc[r][LANES..]);
        }
    }
}

/// 8 f64 lanes and the operations the kernel needs; implementations differ only in
/// how many registers hold the lanes, so every path computes the same chains. Callers
/// must run on a CPU with the implementation's features.
trait Simd {
    type V: Copy;
    unsafe fn splat(x: f64) -> Self::V;
    /// Lanes from `p[0..8]`.
    unsafe fn load(p: &[f64]) -> Self::V;
    /// Lanes from `p[0..8]`, unchecked.
    unsafe fn load_ptr(p: *const f64) -> Self::V;
    /// a·b + c, fused, per lane.
    unsafe fn fma(a: Self::V, b: Self::V, c: Self::V) -> Self::V;
    /// Lanes into `p[0..8]`.
    unsafe fn store(v: Self::V, p: &mut [f64]);
    /// Expand a block of a panel: row j of `out` (TILE wide) gets the next weights of
    /// `values` where `masks[j]` has its bits, 0 elsewhere.
    ///
    /// # Safety
    /// `values` holds at least the masks' set bits plus TILE more values. Returns how
    /// many values it used.
    #[inline(always)]
    unsafe fn expand(masks: &[u16], values: &[f64], out: &mut [f64]) -> usize {
        let mut p = 0;
        for (&mask, row) in masks.iter().zip(out.chunks_exact_mut(TILE)) {
            for (l, o) in row.iter_mut().enumerate() {
                let bit = ((mask >> l) & 1) as usize;
                let v = values[p];
                *o = if bit == 1 { v } else { 0.0 };
                p += bit;
            }
        }
        p
    }
}

/// Plain Rust; `mul_add` is an exact FMA in hardware or in software.
struct Portable;

impl Simd for Portable {
    type V = [f64; LANES];
    #[inline(always)]
    unsafe fn splat(x: f64) -> Self::V {
        [x; LANES]
    }
    #[inline(always)]
    unsafe fn load(p: &[f64]) -> Self::V {
        p[..LANES].try_into().unwrap()
    }
    #[inline(always)]
    unsafe fn load_ptr(p: *const f64) -> Self::V {
        // SAFETY: the caller guarantees 8 readable values at `p`.
        unsafe { std::ptr::read_unaligned(p as *const [f64; LANES]) }
    }
    #[inline(always)]
    unsafe fn fma(a: Self::V, b: Self::V, c: Self::V) -> Self::V {
        std::array::from_fn(|l| a[l].mul_add(b[l], c[l]))
    }
    #[inline(always)]
    unsafe fn store(v: Self::V, p: &mut [f64]) {
        p[..LANES].copy_from_slice(&v);
    }
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::{LANES, Simd, TILE};
    use std::arch::x86_64::*;

    /// One zmm register.
    pub(super) struct Avx512;
    /// Two ymm registers.
    pub(super) struct Avx2;

    // SAFETY (all methods): slices are checked to hold 8 lanes, pointers are the
    // caller's promise; the callers run only where the features exist.
    impl Simd for Avx512 {
        type V = __m512d;
        #[inline(always)]
        unsafe fn splat(x: f64) -> __m512d {
            unsafe { _mm512_set1_pd(x) }
        }
        #[inline(always)]
        unsafe fn load(p: &[f64]) -> __m512d {
            assert!(p.len() >= LANES);
            unsafe { _mm512_loadu_pd(p.as_ptr()) }
        }
        #[inline(always)]
        unsafe fn load_ptr(p: *const f64) -> __m512d {
            unsafe { _mm512_loadu_pd(p) }
        }
        #[inline(always)]
        unsafe fn fma(a: __m512d, b: __m512d, c: __m512d) -> __m512d {
            unsafe { _mm512_fmadd_pd(a, b, c) }
        }
        #[inline(always)]
        unsafe fn store(v: __m512d, p: &mut [f64]) {
            assert!(p.len() >= LANES);
            unsafe { _mm512_storeu_pd(p.as_mut_ptr(), v) }
        }
        /// Per input two loads, each expanded by its half of the mask.
        #[inline(always)]
        unsafe fn expand(masks: &[u16], values: &[f64], out: &mut [f64]) -> usize {
            assert!(out.len() >= masks.len() * TILE);
            let mut p = values.as_ptr();
            let o = out.as_mut_ptr();
            for (j, &mask) in masks.iter().enumerate() {
                let (lo, hi) = (mask as u8, (mask >> 8) as u8);
                unsafe {
                    let w0 = _mm512_maskz_expand_pd(lo, _mm512_loadu_pd(p));
                    p = p.add(lo.count_ones() as usize);
                    let w1 = _mm512_maskz_expand_pd(hi, _mm512_loadu_pd(p));
                    p = p.add(hi.count_ones() as usize);
                    _mm512_storeu_pd(o.add(j * TILE), w0);
                    _mm512_storeu_pd(o.add(j * TILE + LANES), w1);
                }
            }
            // SAFETY: both pointers are into `values`.
            unsafe { p.offset_from(values.as_ptr()) as usize }
        }
    }

    impl Simd for Avx2 {
        type V = [__m256d; 2];
        #[inline(always)]
        unsafe fn splat(x: f64) -> Self::V {
            unsafe { [_mm256_set1_pd(x); 2] }
        }
        #[inline(always)]
        unsafe fn load(p: &[f64]) -> Self::V {
            assert!(p.len() >= LANES);
            unsafe { [_mm256_loadu_pd(p.as_ptr()), _mm256_loadu_pd(p.as_ptr().add(4))] }
        }
        #[inline(always)]
        unsafe fn load_ptr(p: *const f64) -> Self::V {
            unsafe { [_mm256_loadu_pd(p), _mm256_loadu_pd(p.add(4))] }
        }
        #[inline(always)]
        unsafe fn fma(a: Self::V, b: Self::V, c: Self::V) -> Self::V {
            unsafe { [_mm256_fmadd_pd(a[0], b[0], c[0]), _mm256_fmadd_pd(a[1], b[1], c[1])] }
        }
        #[inline(always)]
        unsafe fn store(v: Self::V, p: &mut [f64]) {
            assert!(p.len() >= LANES);
            unsafe {
                _mm256_storeu_pd(p.as_mut_ptr(), v[0]);
                _mm256_storeu_pd(p.as_mut_ptr().add(4), v[1]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{Stream, stream};
    use rand::Rng;

    fn random(rows: usize, cols: usize, zeros: f64, seed: u64) -> DMatrix<f64> {
        let mut rng = stream(seed, Stream::Reservoir);
        DMatrix::from_fn(rows, cols, |_, _| {
            if rng.random::<f64>() < zeros {
                0.0
            } else {
                rng.random_range(-1.0..1.0)
            }
        })
    }

    /// (N, M, batch, share of zero weights) covering a partial last panel, several
    /// input blocks, every remainder of the state groups, and dense to very sparse W.
    const SHAPES: [(usize, usize, usize, f64); 5] = [
        (300, 4, 1, 0.5),
        (37, 5, 13, 0.0),
        (260, 1, 7, 0.95),
        (520, 3, 12, 0.5),
        (40, 2, 3, 1.0),
    ];

    fn problem(
        n: usize,
        m: usize,
        batch: usize,
        zeros: f64,
    ) -> (Packed, Vec<f64>, Vec<f64>, DMatrix<f64>, DMatrix<f64>) {
        let (w_in, w) = (random(n, m, zeros.min(0.5), 1), random(n, n, zeros, 2));
        let mut rng = stream(3, Stream::TestSet);
        let u: Vec<f64> = (0..batch * m).map(|_| rng.random_range(-1.0..1.0)).collect();
        let x: Vec<f64> = (0..batch * n).map(|_| rng.random_range(0.0..1.0)).collect();
        (Packed::new(&w_in, &w), u, x, w_in, w)
    }

    #[test]
    fn product_is_the_fma_chain_over_u_then_x() {
        for (n, m, batch, zeros) in SHAPES {
            let (p, u, x, w_in, w) = problem(n, m, batch, zeros);
            let mut pre = vec![f64::NAN; batch * n];
            p.product(&u, &x, &mut pre);
            for r in 0..batch {
                for i in 0..n {
                    let mut z = 0.0f64;
                    for j in 0..m {
                        z = u[r * m + j].mul_add(w_in[(i, j)], z);
                    }
                    for j in 0..n {
                        z = x[r * n + j].mul_add(w[(i, j)], z);
                    }
                    assert_eq!(pre[r * n + i].to_bits(), z.to_bits(), "N={n} row {r} unit {i}");
                }
            }
        }
    }

    #[test]
    fn a_state_in_a_batch_gets_the_bits_it_gets_alone() {
        for (n, m, batch, zeros) in SHAPES {
            let (p, u, x, _, _) = problem(n, m, batch, zeros);
            let mut all = vec![0.0; batch * n];
            p.product(&u, &x, &mut all);
            for r in 0..batch {
                let mut one = vec![0.0; n];
                p.product(&u[r * m..(r + 1) * m], &x[r * n..(r + 1) * n], &mut one);
                assert!(one == all[r * n..(r + 1) * n], "N={n} row {r}");
            }
        }
    }

    #[test]
    fn every_vector_unit_gives_the_same_bits() {
        for (n, m, batch, zeros) in SHAPES {
            let (p, u, x, _, _) = problem(n, m, batch, zeros);
            let run = |isa: Isa| {
                let mut pre = vec![0.0; batch * n];
                p.product_on(isa, &u, &x, &mut pre);
                pre.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
            };
            let portable = run(Isa::Portable);
            let best = Isa::detect();
            for isa in [Isa::Avx2, Isa::Avx512] {
                let usable = match isa {
                    Isa::Avx512 => best == Isa::Avx512,
                    _ => best != Isa::Portable,
                };
                if usable {
                    assert!(run(isa) == portable, "{isa:?} differs from the portable path at N={n}");
                }
            }
        }
    }
}
