//! Micro-benchmarks of the hot paths (divan). Run with `cargo bench --bench core`.
//!
//! Counters: for `rprop_epoch` one "item" is one floating-point operation of the
//! three matrix products per layer (forward, weight gradient, back-propagated error),
//! so divan's `item/s` column reads as FLOP/s. Before divan's table the bench prints
//! the machine's single-core peak (an FMA-bound kernel) and the Rprop epoch at 1 000,
//! 10 000 and 40 000 patterns × 5, 41 and 201 inputs as GFLOP/s and share of that peak.

use std::hint::black_box;
use std::time::Instant;

use divan::counter::ItemsCount;
use esfq::config::RunConfig;
use esfq::esn::Activation;
use esfq::esn::{Reservoir, ReservoirParams};
use esfq::learner::Learner;
use esfq::plant::{CartPole, Dynamics, MountainCar};
use esfq::readout::{F32_CHUNK, Mlp, Net32, OutputUnit, Packed, Ridge, RidgeParams, Rprop, RpropParams, Workspace};
use rand::Rng;

fn main() {
    let peaks = Peaks::measure();
    println!("single-core peak (FMA-bound kernels; the best vector unit is the peak):");
    for (name, p) in &peaks.rows {
        println!("  {name:<14} {p:>7.1} GFLOP/s");
    }
    println!(
        "\n{:>9} {:>7} | {:>10} {:>8} {:>7} | {:>10} {:>8} {:>7} | {:>7}",
        "patterns", "inputs", "f64 ms", "GFLOP/s", "peak", "f32 ms", "GFLOP/s", "peak", "f64/f32"
    );
    for rows in [1_000, 10_000, 40_000] {
        for inputs in [5, 41, 201] {
            let (ms64, g64) = rprop_epoch_f64(rows, inputs);
            let (ms32, g32) = rprop_epoch_f32(rows, inputs);
            let share = |g: f64, peak: Option<f64>| peak.map_or("-".to_string(), |p| format!("{:.0} %", 100.0 * g / p));
            println!(
                "{rows:>9} {inputs:>7} | {ms64:>10.3} {g64:>8.2} {:>7} | {ms32:>10.3} {g32:>8.2} {:>7} | {:>6.2}x",
                share(g64, peaks.f64),
                share(g32, peaks.f32),
                ms64 / ms32
            );
        }
    }
    println!("(f64 = the reference GEMM path, f32 = the blocked kernel; one thread)");
    divan::main();
}

/// The machine's single-core FMA peaks, per float type the best vector unit's.
struct Peaks {
    rows: Vec<(&'static str, f64)>,
    f64: Option<f64>,
    f32: Option<f64>,
}

impl Peaks {
    fn measure() -> Self {
        let mut rows = Vec::new();
        #[cfg(target_arch = "x86_64")]
        {
            let iters = 20_000_000;
            let time = |f: &dyn Fn(usize) -> f64, lanes: f64| {
                f(iters / 10);
                let start = Instant::now();
                black_box(f(iters));
                iters as f64 * 12.0 * lanes * 2.0 / start.elapsed().as_secs_f64() / 1e9
            };
            if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
                // SAFETY (all four): each kernel runs only after its features were detected.
                rows.push(("AVX2 f64", time(&|n| unsafe { fma_avx2_f64(n) }, 4.0)));
                rows.push(("AVX2 f32", time(&|n| unsafe { fma_avx2_f32(n) }, 8.0)));
            }
            if is_x86_feature_detected!("avx512f") {
                rows.push(("AVX-512 f64", time(&|n| unsafe { fma_avx512_f64(n) }, 8.0)));
                rows.push(("AVX-512 f32", time(&|n| unsafe { fma_avx512_f32(n) }, 16.0)));
            }
        }
        let best = |suffix: &str| {
            rows.iter()
                .filter(|(n, _)| n.ends_with(suffix))
                .map(|&(_, p)| p)
                .fold(None, |m: Option<f64>, p| Some(m.map_or(p, |m| m.max(p))))
        };
        let (f64, f32) = (best("f64"), best("f32"));
        Peaks { rows, f64, f32 }
    }
}

/// 12 independent chains of FMAs, enough to hide the FMA latency on current x86 cores.
macro_rules! fma_chains {
    ($name:ident, $feat:literal, $t:ty, $set1:ident, $fma:ident, $add:ident, $zero:ident, $store:ident, $lanes:literal) => {
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = $feat)]
        unsafe fn $name(iters: usize) -> f64 {
            use std::arch::x86_64::*;
            let a = $set1(0.999_999_9);
            let b = $set1(1e-9);
            let mut acc = [$set1(1.0); 12];
            for _ in 0..iters {
                for x in acc.iter_mut() {
                    *x = $fma(*x, a, b);
                }
            }
            let mut total = $zero();
            for x in acc {
                total = $add(total, x);
            }
            let mut out = [0.0 as $t; $lanes];
            // SAFETY: `out` holds one vector.
            unsafe { $store(out.as_mut_ptr(), total) };
            out.iter().map(|&v| v as f64).sum()
        }
    };
}
fma_chains!(
    fma_avx2_f64,
    "avx2,fma",
    f64,
    _mm256_set1_pd,
    _mm256_fmadd_pd,
    _mm256_add_pd,
    _mm256_setzero_pd,
    _mm256_storeu_pd,
    4
);
fma_chains!(
    fma_avx2_f32,
    "avx2,fma",
    f32,
    _mm256_set1_ps,
    _mm256_fmadd_ps,
    _mm256_add_ps,
    _mm256_setzero_ps,
    _mm256_storeu_ps,
    8
);
fma_chains!(
    fma_avx512_f64,
    "avx512f",
    f64,
    _mm512_set1_pd,
    _mm512_fmadd_pd,
    _mm512_add_pd,
    _mm512_setzero_pd,
    _mm512_storeu_pd,
    8
);
fma_chains!(
    fma_avx512_f32,
    "avx512f",
    f32,
    _mm512_set1_ps,
    _mm512_fmadd_ps,
    _mm512_add_ps,
    _mm512_setzero_ps,
    _mm512_storeu_ps,
    16
);

/// FLOPs of one full-batch epoch: 2·n·in·out per product, three products per layer
/// except the first (whose input error is not needed).
fn epoch_flops(rows: usize, sizes: &[usize]) -> u64 {
    (1..sizes.len())
        .map(|l| {
            let products = if l == 1 { 2 } else { 3 };
            products * 2 * rows as u64 * (sizes[l - 1] * sizes[l]) as u64
        })
        .sum()
}

fn problem(rows: usize, inputs: usize) -> (Mlp, Vec<f64>, Vec<f64>) {
    let mut rng = esfq::rng::stream(0, esfq::rng::Stream::TestSet);
    let x: Vec<f64> = (0..rows * inputs).map(|_| rng.random_range(-1.0..1.0)).collect();
    let t: Vec<f64> = (0..rows).map(|_| rng.random_range(0.05..0.95)).collect();
    let mut mlp = Mlp::new(&[inputs, 20, 20, 1], Activation::Logistic, OutputUnit::Logistic);
    mlp.init(&mut rng, 0.5);
    (mlp, x, t)
}

/// Time per Rprop epoch (forward, backward, update) and achieved GFLOP/s, reference
/// f64 path.
fn rprop_epoch_f64(rows: usize, inputs: usize) -> (f64, f64) {
    let (mut mlp, x, t) = problem(rows, inputs);
    let mut rprop = Rprop::new(RpropParams::default(), mlp.num_weights());
    let (mut ws, mut grad) = (Workspace::default(), vec![0.0; mlp.num_weights()]);
    time_epochs(rows, inputs, || {
        mlp.gradient(&x, &t, &mut ws, &mut grad);
        rprop.step(mlp.weights_mut(), &grad);
    })
}

/// The same with the f32 kernel: what one epoch of `esfq::readout::train_f32` does
/// (f32 copy of the weights, forward and backward per block, f64 Rprop step).
fn rprop_epoch_f32(rows: usize, inputs: usize) -> (f64, f64) {
    let (mut mlp, x, t) = problem(rows, inputs);
    let mut rprop = Rprop::new(RpropParams::default(), mlp.num_weights());
    let mut set = Packed::default();
    set.pack(&x, inputs, Some(&t), F32_CHUNK);
    let (mut net, mut grad) = (Net32::default(), vec![0.0; mlp.num_weights()]);
    time_epochs(rows, inputs, || {
        net.load(&mlp);
        net.gradient(&mlp, &set, &mut grad);
        rprop.step(mlp.weights_mut(), &grad);
    })
}

fn time_epochs(rows: usize, inputs: usize, mut epoch: impl FnMut()) -> (f64, f64) {
    epoch(); // buffers sized
    let epochs = (2_000_000 / rows).clamp(5, 300);
    let start = Instant::now();
    for _ in 0..epochs {
        epoch();
    }
    let secs = start.elapsed().as_secs_f64() / epochs as f64;
    (1e3 * secs, epoch_flops(rows, &[inputs, 20, 20, 1]) as f64 / secs / 1e9)
}

#[divan::bench]
fn cartpole_step(bencher: divan::Bencher) {
    let p = CartPole::default();
    let mut s = [0.1, 0.0, 0.0, 0.0];
    bencher.bench_local(|| {
        p.step(black_box(&mut s), black_box(10.0));
        if s[0].abs() > 0.7 {
            s = [0.1, 0.0, 0.0, 0.0];
        }
    });
}

#[divan::bench]
fn mountain_car_step(bencher: divan::Bencher) {
    let p = MountainCar::default();
    let mut s = [-0.5, 0.0];
    bencher.bench_local(|| p.step(black_box(&mut s), black_box(4.0)));
}

/// Reservoir features of one 200-step trajectory (cart-pole inputs: 4 state
/// variables), as a learner computes them once per episode. From N = 256 the packed
/// kernel (`src/esn/packed.rs`); `benches/reservoir_run_reservoirpy.py` is ReservoirPy's
/// side of this row.
#[divan::bench(args = [20, 200, 1000, 2000, 5000], sample_count = 10, sample_size = 1)]
fn reservoir_trajectory_200_steps(bencher: divan::Bencher, n: usize) {
    let params = ReservoirParams {
        size: n,
        ..Default::default()
    };
    let r = Reservoir::generate(&params, 4, 0).unwrap();
    let inputs: Vec<f64> = (0..200 * 4).map(|i| ((i % 37) as f64 / 37.0 - 0.5) * 0.4).collect();
    bencher.bench_local(|| r.run(black_box(&inputs)));
}

/// One step of 100 reservoir states in lockstep, as the 100 greedy test rollouts
/// after every episode take it.
#[divan::bench(args = [200, 1000, 2000, 5000], sample_count = 5, sample_size = 1)]
fn reservoir_step_100_states(bencher: divan::Bencher, n: usize) {
    let params = ReservoirParams {
        size: n,
        ..Default::default()
    };
    let r = Reservoir::generate(&params, 4, 0).unwrap();
    let inputs: Vec<f64> = (0..100 * 4).map(|i| ((i % 37) as f64 / 37.0 - 0.5) * 0.4).collect();
    let mut states = vec![0.5; 100 * n];
    let mut scratch = vec![0.0; 100 * n];
    bencher.bench_local(|| r.step_batch(black_box(&mut states), &inputs, &mut scratch));
}

/// The spectral radius of a default N-unit W (N(0, 1), half zero): the dense Schur
/// form (what N ≤ 1000 uses) and the Krylov–Schur iteration (what larger N use).
#[divan::bench(args = [200, 1000], sample_count = 3, sample_size = 1)]
fn spectral_radius_dense(bencher: divan::Bencher, n: usize) {
    let w = reservoir_like(n);
    bencher.bench_local(|| esfq::esn::spectral_radius(black_box(&w)).unwrap());
}

#[divan::bench(args = [200, 1000, 2000, 5000], sample_count = 3, sample_size = 1)]
fn spectral_radius_krylov(bencher: divan::Bencher, n: usize) {
    let w = reservoir_like(n);
    bencher.bench_local(|| esfq::esn::spectral_radius_krylov(black_box(&w)).unwrap());
}

fn reservoir_like(n: usize) -> nalgebra::DMatrix<f64> {
    let mut rng = esfq::rng::stream(2, esfq::rng::Stream::Reservoir);
    nalgebra::DMatrix::from_fn(n, n, |_, _| {
        if rng.random::<f64>() < 0.5 {
            0.0
        } else {
            rng.random::<f64>() * 2.0 - 1.0
        }
    })
}

/// 40 000 random patterns (the largest batch of the full protocol) of N features, two
/// actions.
fn ridge_problem(n: usize) -> (Vec<f64>, Vec<(usize, usize)>, Vec<f64>) {
    let mut rng = esfq::rng::stream(1, esfq::rng::Stream::TestSet);
    let rows: Vec<f64> = (0..40_000 * n).map(|_| rng.random::<f64>()).collect();
    let patterns: Vec<(usize, usize)> = (0..40_000).map(|i| (i, i % 2)).collect();
    let targets: Vec<f64> = (0..40_000).map(|_| rng.random::<f64>()).collect();
    (rows, patterns, targets)
}

/// A ridge fit from nothing over 40 000 patterns: every Gram matrix built whole.
#[divan::bench(args = [20, 200, 1000, 2000, 5000], sample_count = 3, sample_size = 1)]
fn ridge_fit_40000_patterns(bencher: divan::Bencher, n: usize) {
    let (rows, patterns, targets) = ridge_problem(n);
    let mut ridge = Ridge::new(RidgeParams::default(), n, 2);
    bencher.bench_local(|| {
        ridge.forget();
        ridge.fit(black_box(&rows), &patterns, &targets).unwrap()
    });
}

/// The same fit from nothing as before faer: one product Φₐᵀ Φₐ per action through
/// matrixmultiply over the row-major feature rows, then nalgebra's Cholesky, for the
/// README's side-by-side figures.
#[divan::bench(args = [20, 200, 1000, 2000, 5000], sample_count = 3, sample_size = 1)]
fn ridge_fit_40000_patterns_matrixmultiply(bencher: divan::Bencher, n: usize) {
    let (rows, patterns, targets) = ridge_problem(n);
    let w = n + 1;
    bencher.bench_local(|| {
        let mut weights = Vec::new();
        for a in 0..2 {
            let mut phi = Vec::new();
            let mut rhs = vec![0.0; w];
            for (&(r, pa), &t) in patterns.iter().zip(&targets) {
                if pa == a {
                    let row = &rows[r * n..(r + 1) * n];
                    phi.extend_from_slice(row);
                    phi.push(1.0);
                    for (y, &x) in rhs.iter_mut().zip(row) {
                        *y += x * t;
                    }
                    rhs[n] += t;
                }
            }
            let k = phi.len() / w;
            let mut gram = vec![0.0; w * w];
            // SAFETY: Φᵀ (w × k, strides 1 and w), Φ (k × w, strides w and 1) and the
            // w × w row-major Gram matrix all lie inside their buffers.
            unsafe {
                matrixmultiply::dgemm(
                    w,
                    k,
                    w,
                    1.0,
                    phi.as_ptr(),
                    1,
                    w as isize,
                    phi.as_ptr(),
                    w as isize,
                    1,
                    0.0,
                    gram.as_mut_ptr(),
                    w as isize,
                    1,
                );
            }
            let mut g = nalgebra::DMatrix::from_row_slice(w, w, &gram);
            for j in 0..n {
                g[(j, j)] += 1.0;
            }
            let chol = g.cholesky().expect("positive definite");
            weights.push(chol.solve(&nalgebra::DVector::from_vec(rhs)));
        }
        weights
    });
}

/// What a Q iteration costs: the fit after one more episode (200 patterns) on a
/// readout that holds the Gram matrices of the 39 800 before it.
#[divan::bench(args = [20, 200, 1000, 2000, 5000], sample_count = 3, sample_size = 1)]
fn ridge_refit_after_one_episode(bencher: divan::Bencher, n: usize) {
    let (rows, patterns, targets) = ridge_problem(n);
    let mut fitted = Ridge::new(RidgeParams::default(), n, 2);
    fitted.fit(&rows, &patterns[..39_800], &targets[..39_800]).unwrap();
    bencher
        .with_inputs(|| fitted.clone())
        .bench_local_values(|mut ridge| ridge.fit(black_box(&rows), &patterns, &targets).unwrap());
}

/// One Rprop epoch at 40 000 × 41 in the f32 kernel (the default), for divan's table.
#[divan::bench(sample_count = 20)]
fn rprop_epoch_40000x41_f32(bencher: divan::Bencher) {
    let (rows, inputs) = (40_000, 41);
    let (mut mlp, x, t) = problem(rows, inputs);
    let mut rprop = Rprop::new(RpropParams::default(), mlp.num_weights());
    let mut set = Packed::default();
    set.pack(&x, inputs, Some(&t), F32_CHUNK);
    let (mut net, mut grad) = (Net32::default(), vec![0.0; mlp.num_weights()]);
    bencher
        .counter(ItemsCount::new(epoch_flops(rows, &[inputs, 20, 20, 1])))
        .bench_local(|| {
            net.load(&mlp);
            net.gradient(&mlp, black_box(&set), &mut grad);
            rprop.step(mlp.weights_mut(), &grad);
        });
}

/// One full protocol step of ESFQ (training episode, Q iteration with 300 Rprop
/// epochs, 100 greedy test rollouts) on the cart-pole with delay 2, after 30
/// episodes of batch (delay 10 starves the batch: most poles fall within the washout).
#[divan::bench(sample_count = 5, sample_size = 1)]
fn esfq_episode_update(bencher: divan::Bencher) {
    let config = RunConfig::from_toml(
        "delay = 2\nseed = 0\n[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"reservoir\"\nsize = 20\n[readout]\nkind = \"mlp\"\n",
    )
    .unwrap();
    bencher
        .with_inputs(|| {
            let mut learner = Learner::new(&config).unwrap();
            for e in 1..=30 {
                learner.episode(e).unwrap();
            }
            learner
        })
        .bench_local_values(|mut learner| learner.episode(31).unwrap());
}

/// The logistic non-linearity over the hidden activations of a 40 000-pattern epoch
/// (2 layers × 20 units): `exp` is a large share of an epoch next to the products.
#[divan::bench(sample_count = 10)]
fn logistic_40000x40(bencher: divan::Bencher) {
    let mut z: Vec<f64> = (0..40_000 * 40).map(|i| ((i % 977) as f64 - 488.0) / 100.0).collect();
    bencher.counter(ItemsCount::new(z.len())).bench_local(|| {
        for v in z.iter_mut() {
            *v = Activation::Logistic.apply(black_box(*v)) - 0.5;
        }
    });
}
