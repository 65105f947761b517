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
use esfq::readout::{Mlp, OutputUnit, Ridge, RidgeParams, Rprop, RpropParams, Workspace};
use rand::Rng;

fn main() {
    let peak = measure_peak_gflops();
    match peak {
        Some(p) => println!("single-core peak (AVX2 FMA kernel, f64): {p:.1} GFLOP/s"),
        None => println!("single-core peak: no AVX2+FMA on this CPU, not measured"),
    }
    println!(
        "{:>9} {:>7} {:>12} {:>9} {:>8}",
        "patterns", "inputs", "ms/epoch", "GFLOP/s", "of peak"
    );
    for rows in [1_000, 10_000, 40_000] {
        for inputs in [5, 41, 201] {
            let (ms, gflops) = rprop_epoch_gflops(rows, inputs);
            let share = peak.map_or("-".to_string(), |p| format!("{:.0} %", 100.0 * gflops / p));
            println!("{rows:>9} {inputs:>7} {ms:>12.3} {gflops:>9.2} {share:>8}");
        }
    }
    divan::main();
}

/// The machine's single-core f64 peak: 12 independent chains of 4-wide FMAs, enough
/// to hide the FMA latency on current x86 cores. None without AVX2 and FMA.
fn measure_peak_gflops() -> Option<f64> {
    #[cfg(target_arch = "x86_64")]
    {
        if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
            let iters = 20_000_000;
            // SAFETY: the features were detected just above.
            unsafe { fma_chains(iters / 10) };
            let start = Instant::now();
            let sink = unsafe { fma_chains(iters) };
            let secs = start.elapsed().as_secs_f64();
            black_box(sink);
            return Some(iters as f64 * 12.0 * 4.0 * 2.0 / secs / 1e9);
        }
    }
    None
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn fma_chains(iters: usize) -> f64 {
    use std::arch::x86_64::*;
    let a = _mm256_set1_pd(0.999_999_9);
    let b = _mm256_set1_pd(1e-9);
    let mut acc = [_mm256_set1_pd(1.0); 12];
    for _ in 0..iters {
        for x in acc.iter_mut() {
            *x = _mm256_fmadd_pd(*x, a, b);
        }
    }
    let mut out = [0.0f64; 4];
    let mut total = _mm256_setzero_pd();
    for x in acc {
        total = _mm256_add_pd(total, x);
    }
    // SAFETY: `out` holds four f64.
    unsafe { _mm256_storeu_pd(out.as_mut_ptr(), total) };
    out.iter().sum()
}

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

/// Time per Rprop epoch (forward, backward, update) and achieved GFLOP/s.
fn rprop_epoch_gflops(rows: usize, inputs: usize) -> (f64, f64) {
    let (mut mlp, x, t) = problem(rows, inputs);
    let mut rprop = Rprop::new(RpropParams::default(), mlp.num_weights());
    let (mut ws, mut grad) = (Workspace::default(), vec![0.0; mlp.num_weights()]);
    let mut epoch = || {
        mlp.gradient(&x, &t, &mut ws, &mut grad);
        rprop.step(mlp.weights_mut(), &grad);
    };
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

#[divan::bench(args = [20, 200, 1000])]
fn reservoir_step(bencher: divan::Bencher, n: usize) {
    let params = ReservoirParams {
        size: n,
        ..Default::default()
    };
    let r = Reservoir::generate(&params, 4, 0).unwrap();
    let mut x = vec![0.0; n];
    let mut scratch = vec![0.0; n];
    let u = [0.1, -0.2, 0.3, 0.0];
    bencher.bench_local(|| r.step_batch(black_box(&mut x), black_box(&u), &mut scratch));
}

#[divan::bench(args = [20, 200], sample_count = 10)]
fn ridge_fit_20000_patterns(bencher: divan::Bencher, n: usize) {
    let mut rng = esfq::rng::stream(1, esfq::rng::Stream::TestSet);
    let rows: Vec<f64> = (0..20_000 * n).map(|_| rng.random::<f64>()).collect();
    let patterns: Vec<(usize, usize)> = (0..20_000).map(|i| (i, i % 2)).collect();
    let targets: Vec<f64> = (0..20_000).map(|_| rng.random::<f64>()).collect();
    let mut ridge = Ridge::new(RidgeParams::default(), n, 2);
    bencher.bench_local(|| ridge.fit(black_box(&rows), &patterns, &targets).unwrap());
}

#[divan::bench(sample_count = 10)]
fn rprop_epoch_20000x41(bencher: divan::Bencher) {
    let (rows, inputs) = (20_000, 41);
    let (mut mlp, x, t) = problem(rows, inputs);
    let mut rprop = Rprop::new(RpropParams::default(), mlp.num_weights());
    let (mut ws, mut grad) = (Workspace::default(), vec![0.0; mlp.num_weights()]);
    bencher
        .counter(ItemsCount::new(epoch_flops(rows, &[inputs, 20, 20, 1])))
        .bench_local(|| {
            mlp.gradient(black_box(&x), &t, &mut ws, &mut grad);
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
