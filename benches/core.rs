//! Micro-benchmarks of the hot paths (divan). Run with `cargo bench --bench core`.
//!
//! Counters: for `rprop_epoch` one "item" is one floating-point operation of the
//! three matrix products per layer (forward, weight gradient, back-propagated error),
//! so divan's `item/s` column reads as FLOP/s. The bench also prints one plain line
//! with the achieved GFLOP/s of an epoch on 20 000 patterns × 41 inputs before the
//! table.

use std::hint::black_box;
use std::time::Instant;

use divan::counter::ItemsCount;
use esfq::config::RunConfig;
use esfq::esn::Activation;
use esfq::esn::{Reservoir, ReservoirParams};
use esfq::learner::Learner;
use esfq::plant::{CartPole, Dynamics, MountainCar};
use esfq::readout::{Mlp, OutputUnit, Ridge, RidgeParams, Rprop, RpropParams, Workspace, train};
use rand::Rng;

fn main() {
    report_rprop_gflops(20_000, 41);
    divan::main();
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

fn report_rprop_gflops(rows: usize, inputs: usize) {
    let (mut mlp, x, t) = problem(rows, inputs);
    let mut rprop = Rprop::new(RpropParams::default(), mlp.num_weights());
    let (mut ws, mut grad) = (Workspace::default(), Vec::new());
    train(&mut mlp, &mut rprop, &x, &t, 3, &mut ws, &mut grad); // warm-up, buffers sized
    let epochs = 30;
    let start = Instant::now();
    train(&mut mlp, &mut rprop, &x, &t, epochs, &mut ws, &mut grad);
    // `train` adds one forward pass for its report: count it.
    let secs = start.elapsed().as_secs_f64();
    let flops = epochs as f64 * epoch_flops(rows, &[inputs, 20, 20, 1]) as f64
        + (2 * rows * (inputs * 20 + 20 * 20 + 20)) as f64;
    println!(
        "rprop epoch, {rows} patterns x {inputs} inputs, 2x20 logistic: {:.2} ms/epoch, {:.2} GFLOP/s",
        1e3 * secs / epochs as f64,
        flops / secs / 1e9
    );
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
