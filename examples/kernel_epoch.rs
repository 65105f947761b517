//! Time the f32 kernel's Rprop epoch at one shape (for profiling with perf).
//! `cargo run --release --example kernel_epoch -- 40000 41 100`
use esfq::esn::Activation;
use esfq::readout::{F32_CHUNK, Mlp, Net32, OutputUnit, Packed, Rprop, RpropParams};
use rand::Rng;
use std::time::Instant;

fn main() {
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("an integer"))
        .collect();
    let (rows, inputs, epochs) = (
        args.first().copied().unwrap_or(40_000),
        args.get(1).copied().unwrap_or(41),
        args.get(2).copied().unwrap_or(100),
    );
    let mut rng = esfq::rng::stream(0, esfq::rng::Stream::TestSet);
    let x: Vec<f64> = (0..rows * inputs).map(|_| rng.random_range(-1.0..1.0)).collect();
    let t: Vec<f64> = (0..rows).map(|_| rng.random_range(0.05..0.95)).collect();
    let mut mlp = Mlp::new(&[inputs, 20, 20, 1], Activation::Logistic, OutputUnit::Logistic);
    mlp.init(&mut rng, 0.5);
    let mut rprop = Rprop::new(RpropParams::default(), mlp.num_weights());
    let mut set = Packed::default();
    set.pack(&x, inputs, Some(&t), F32_CHUNK);
    let (mut net, mut grad) = (Net32::default(), vec![0.0; mlp.num_weights()]);
    let start = Instant::now();
    for _ in 0..epochs {
        net.load(&mlp);
        net.gradient(&mlp, &set, &mut grad);
        rprop.step(mlp.weights_mut(), &grad);
    }
    println!("{:.3} ms/epoch", 1e3 * start.elapsed().as_secs_f64() / epochs as f64);
}
