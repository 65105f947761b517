//! One block of patterns through the network: the forward pass, the error and the
//! backward pass, with the products in SIMD tiles (AVX-512, AVX2 or portable Rust,
//! each the same per-lane FMA chains, so the same bits).

use super::super::mlp::OutputUnit;
use super::{Isa, LANES, Net32};
use crate::esn::Activation;

/// What the backward pass of one block needs besides the network.
pub(super) struct Backward<'a> {
    pub(super) targets: &'a [f32],
    pub(super) valid: usize,
    pub(super) grad: &'a mut [f64],
    pub(super) offsets: &'a [(usize, usize)],
}

pub(super) fn dispatch(isa: Isa, net: &mut Net32, x: &[f32], back: Option<Backward>) -> f64 {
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
pub(super) fn activate(f: Activation, v: &mut [f32]) {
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
