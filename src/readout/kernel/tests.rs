//! The kernel against the f64 reference and across vector units.

use super::block::logistic;
use super::*;
use crate::readout::mlp::Workspace;
use crate::rng::{Stream, stream};
use rand::Rng;

fn problem(rows: usize, n_in: usize, hidden: &[usize], act: Activation, out: OutputUnit) -> (Mlp, Vec<f64>, Vec<f64>) {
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
