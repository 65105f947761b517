//! The reservoir: draws, sparsity, the spectral radius, the update and its kernels.

use super::spectral::{max_modulus, schur};
use super::*;

#[test]
fn the_krylov_radius_agrees_with_the_dense_one() {
    // Reservoir-like matrices: N(0, 1) entries, half or 95 % of them zero; and a
    // non-negative one, whose radius is a real eigenvalue.
    let mut rng = crate::rng::stream(7, crate::rng::Stream::Reservoir);
    for (n, zero, signed) in [(300, 0.5, true), (400, 0.95, true), (250, 0.5, false)] {
        let m = DMatrix::from_fn(n, n, |_, _| {
            if rng.random::<f64>() < zero {
                0.0
            } else {
                let x: f64 = rng.sample(rand_distr::StandardNormal);
                if signed { x } else { x.abs() }
            }
        });
        let dense = max_modulus(&schur(m.clone()).unwrap());
        let krylov = spectral_radius_krylov(&m).expect("converges");
        assert!(
            (krylov - dense).abs() < 1e-9 * dense,
            "N = {n}, {zero} zero: {krylov} vs {dense}"
        );
    }
}

#[test]
fn a_large_reservoir_is_scaled_to_its_spectral_radius_through_the_krylov_path() {
    let p = ReservoirParams {
        size: DENSE_RADIUS_MAX_UNITS + 200,
        spectral_radius: 0.9,
        ..Default::default()
    };
    let r = Reservoir::generate(&p, 4, 3).unwrap();
    let got = spectral_radius_krylov(r.w()).expect("converges");
    assert!((got - 0.9).abs() < 1e-9, "{got}");
}

#[test]
fn spectral_radius_after_scaling_is_within_1e9_of_target() {
    for (init, size, rho) in [
        (ReservoirInit::Normal, 20, 0.54),
        (ReservoirInit::Orthogonal, 20, 0.54),
        (ReservoirInit::Normal, 200, 0.9),
        (ReservoirInit::Normal, 7, 0.01),
    ] {
        let p = ReservoirParams {
            size,
            spectral_radius: rho,
            init,
            reservoir_sparsity: 0.4,
            ..Default::default()
        };
        let r = Reservoir::generate(&p, 4, 3).unwrap();
        let got = spectral_radius(r.w()).unwrap();
        assert!((got - rho).abs() < 1e-9, "{init:?} N={size}: {got} vs {rho}");
    }
}

#[test]
fn spectral_radius_of_a_known_matrix() {
    // Rotation by 90° scaled by 2: eigenvalues ±2i.
    let m = DMatrix::from_row_slice(2, 2, &[0.0, -2.0, 2.0, 0.0]);
    assert!((spectral_radius(&m).unwrap() - 2.0).abs() < 1e-12);
}

#[test]
fn sparsity_zeroes_the_declared_fraction() {
    let p = ReservoirParams {
        size: 20,
        reservoir_sparsity: 0.4,
        input_sparsity: 0.25,
        ..Default::default()
    };
    let r = Reservoir::generate(&p, 4, 11).unwrap();
    assert_eq!(r.w().iter().filter(|v| **v == 0.0).count(), 160);
    assert_eq!(r.w_in().iter().filter(|v| **v == 0.0).count(), 20);
}

#[test]
fn orthogonal_init_is_orthogonal_before_masking() {
    let w = DMatrix::from_fn(10, 10, |i, j| ((i * 7 + j * 3) % 11) as f64 - 5.0);
    let q = orthogonal_factor(w).unwrap();
    let eye = &q.transpose() * &q;
    assert!((eye - DMatrix::identity(10, 10)).abs().max() < 1e-10);
}

#[test]
fn same_seed_same_reservoir_other_seed_other_reservoir() {
    let p = ReservoirParams::default();
    let a = Reservoir::generate(&p, 4, 5).unwrap();
    assert_eq!(a, Reservoir::generate(&p, 4, 5).unwrap());
    assert_ne!(a, Reservoir::generate(&p, 4, 6).unwrap());
}

#[test]
fn step_matches_the_update_equation() {
    let weights = ReservoirWeights {
        w_in: vec![vec![0.5, -1.0], vec![0.0, 2.0]],
        w: vec![vec![0.1, 0.2], vec![-0.3, 0.4]],
        leaking_rate: 0.3,
        activation: Activation::Tanh,
    };
    let r = Reservoir::from_weights(&weights).unwrap();
    let states = r.run(&[1.0, 2.0, -1.0, 0.5]);
    // by hand: x1 = 0.3·tanh(W_in·u1), x2 = 0.7·x1 + 0.3·tanh(W_in·u2 + W·x1)
    let x1 = [0.3 * (0.5f64 - 2.0).tanh(), 0.3 * 4.0f64.tanh()];
    let z2 = [-0.5 - 0.5 + 0.1 * x1[0] + 0.2 * x1[1], 1.0 - 0.3 * x1[0] + 0.4 * x1[1]];
    let x2 = [0.7 * x1[0] + 0.3 * z2[0].tanh(), 0.7 * x1[1] + 0.3 * z2[1].tanh()];
    for (got, want) in states.iter().zip(x1.iter().chain(x2.iter())) {
        assert!((got - want).abs() < 1e-15, "{got} vs {want}");
    }
}

#[test]
fn batch_step_equals_single_steps() {
    let r = Reservoir::generate(&ReservoirParams::default(), 2, 1).unwrap();
    let inputs = [0.1, -0.2, 0.7, 0.3, -0.5, 0.9];
    let mut batch = vec![0.0; 3 * 20];
    let mut scratch = vec![0.0; 3 * 20];
    r.step_batch(&mut batch, &inputs, &mut scratch);
    for b in 0..3 {
        let single = r.run(&inputs[2 * b..2 * b + 2]);
        for (x, y) in single.iter().zip(&batch[20 * b..20 * b + 20]) {
            assert!((x - y).abs() < 1e-14);
        }
    }
}

#[test]
fn weights_round_trip_through_the_plain_form() {
    let r = Reservoir::generate(&ReservoirParams::default(), 3, 2).unwrap();
    assert_eq!(Reservoir::from_weights(&r.weights()).unwrap(), r);
}

#[test]
fn leaking_rate_out_of_range_is_named() {
    let p = ReservoirParams {
        leaking_rate: 1.5,
        ..Default::default()
    };
    let e = p.validate().unwrap_err().to_string();
    assert!(e.contains("memory.leaking_rate") && e.contains("(0, 1]"), "{e}");
}

#[test]
fn spectral_radius_by_components_agrees_with_the_direct_schur_form() {
    let mut checked = 0;
    for (n, sparsity) in [(10, 0.5), (20, 0.9), (40, 0.95), (60, 0.97), (30, 0.0)] {
        for seed in 0..6 {
            let p = ReservoirParams {
                size: n,
                reservoir_sparsity: sparsity,
                ..Default::default()
            };
            let w = unscaled_w(&p, seed).unwrap();
            let Ok(direct) = schur(w.clone()) else { continue };
            let direct = max_modulus(&direct);
            let by = spectral_radius_by_components(&w).unwrap();
            assert!(
                (by - direct).abs() <= 1e-9 * direct.max(1.0),
                "n={n} sparsity={sparsity} seed={seed}: {by} vs {direct}"
            );
            checked += 1;
        }
    }
    assert!(checked >= 25, "{checked}");
}

#[test]
fn spectral_radius_by_components_of_a_known_graph() {
    // Units 0-2: a 3-cycle with weight product -8 (radius 2); unit 3: a self-loop
    // of 1.5 fed by the cycle; units 4-5: a dense block with eigenvalues 3 ± i
    // (radius √10) fed by unit 3; unit 6: a chain end with no cycle.
    let mut m = DMatrix::zeros(7, 7);
    m[(1, 0)] = 2.0;
    m[(2, 1)] = -1.0;
    m[(0, 2)] = 4.0;
    m[(3, 2)] = 0.7;
    m[(3, 3)] = 1.5;
    m[(4, 3)] = 5.0;
    m[(4, 4)] = 3.0;
    m[(4, 5)] = -1.0;
    m[(5, 4)] = 1.0;
    m[(5, 5)] = 3.0;
    m[(6, 5)] = 9.0;
    let mut components = strongly_connected_components(&m);
    components.sort();
    assert_eq!(components, vec![vec![0, 1, 2], vec![3], vec![4, 5], vec![6]]);
    let rho = spectral_radius_by_components(&m).unwrap();
    assert!((rho - 10f64.sqrt()).abs() < 1e-12, "{rho}");
    // Without the dense block the cycle dominates: |-8|^(1/3) = 2.
    for (i, j) in [(4, 4), (4, 5), (5, 4), (5, 5)] {
        m[(i, j)] = 0.0;
    }
    assert!((spectral_radius_by_components(&m).unwrap() - 2.0).abs() < 1e-12);
    assert!((spectral_radius(&m).unwrap() - 2.0).abs() < 1e-9);
}

/// A reservoir on which nalgebra's QR iteration stalls (found by
/// `examples/spectral_scan.rs`): 60 units, 99 % of W masked, seed 0. Before the
/// fallback, drawing it failed with "Schur decomposition did not converge", which
/// ended a full search.
#[test]
fn a_reservoir_that_stalls_the_schur_form_gets_its_spectral_radius() {
    let p = ReservoirParams {
        size: 60,
        reservoir_sparsity: 0.9 + 0.0995 * 182.0 / 200.0,
        ..Default::default()
    };
    let w = unscaled_w(&p, 0).unwrap();
    assert!(
        schur(w.clone()).is_err(),
        "the direct path converges now: pick another matrix"
    );
    let rho = spectral_radius(&w).unwrap();
    let gelfand = gelfand_estimate(&w, 14);
    assert!(
        rho > 1.0 && (rho - gelfand).abs() < 1e-3 * gelfand,
        "{rho} vs {gelfand}"
    );
    let r = Reservoir::generate(&p, 4, 0).unwrap();
    assert!((spectral_radius(r.w()).unwrap() - p.spectral_radius).abs() < 1e-9);
}

#[test]
fn a_first_draw_that_can_be_rescaled_is_kept_as_it_is() {
    for (p, seed) in [
        (ReservoirParams::default(), 3),
        (
            ReservoirParams {
                size: 50,
                ..Default::default()
            },
            11,
        ),
    ] {
        let (r, draws) = Reservoir::generate_redrawing(&p, 4, seed).unwrap();
        assert_eq!(draws, 1);
        assert_eq!(r, Reservoir::generate(&p, 4, seed).unwrap());
    }
}

/// The searched reservoir of fig 5.7's d = 1 (30 units, 97 % of W masked): some
/// seeds leave its graph without a cycle.
#[test]
fn a_nilpotent_first_draw_is_drawn_again_with_the_same_input_weights() {
    let p = ReservoirParams {
        size: 30,
        spectral_radius: 0.31,
        reservoir_sparsity: 0.9727,
        ..Default::default()
    };
    let seed = (0..1000u64)
        .find(|&s| matches!(Reservoir::generate(&p, 4, s), Err(Error::DegenerateReservoir { .. })))
        .expect("some seed leaves W without a cycle");
    let (r, draws) = Reservoir::generate_redrawing(&p, 4, seed).unwrap();
    assert!(draws > 1);
    assert!((spectral_radius(r.w()).unwrap() - 0.31).abs() < 1e-9);
    assert_eq!(r.w(), Reservoir::generate_draw(&p, 4, seed, draws - 1).unwrap().w());
    // W_in comes from the run's seed whatever W's draw: the same as beside any W.
    let dense = ReservoirParams {
        reservoir_sparsity: 0.5,
        ..p.clone()
    };
    assert_eq!(r.w_in(), Reservoir::generate(&dense, 4, seed).unwrap().w_in());
    // Reproducible, and the redraws' seeds differ from each other and from the run's.
    assert_eq!(Reservoir::generate_redrawing(&p, 4, seed).unwrap(), (r, draws));
    let seeds: std::collections::BTreeSet<u64> = (0..MAX_DRAWS).map(|k| w_seed(seed, k)).collect();
    assert_eq!(seeds.len(), MAX_DRAWS as usize);
}

#[test]
fn a_reservoir_without_any_weight_fails_after_every_draw() {
    let p = ReservoirParams {
        size: 2,
        reservoir_sparsity: 0.99,
        ..Default::default()
    };
    let err = Reservoir::generate_redrawing(&p, 1, 0).unwrap_err();
    assert!(matches!(err, Error::DegenerateReservoir { .. }), "{err}");
}

#[test]
fn gelfand_estimate_of_known_matrices() {
    let m = DMatrix::from_row_slice(2, 2, &[3.0, -1.0, 1.0, 3.0]);
    // A scaled rotation: ‖M^k‖_F = √2·√10^k, so the estimate is √10·2^(1/2k).
    let expected = 10f64.sqrt() * 2f64.powf(1.0 / 32768.0);
    assert!((gelfand_estimate(&m, 14) - expected).abs() < 1e-9);
    let nilpotent = DMatrix::from_row_slice(2, 2, &[0.0, 5.0, 0.0, 0.0]);
    assert_eq!(gelfand_estimate(&nilpotent, 14), 0.0);
}

#[test]
fn nilpotent_matrix_cannot_be_rescaled() {
    // Strictly upper triangular: every eigenvalue is 0, whatever the entries.
    let w = DMatrix::from_fn(6, 6, |i, j| if j > i { 1.0 + (i * 6 + j) as f64 } else { 0.0 });
    assert_eq!(
        scale_to_spectral_radius(w, 0.5),
        Err(Error::DegenerateReservoir { target: 0.5 })
    );
}

#[test]
fn everything_masked_cannot_be_rescaled() {
    let w = DMatrix::zeros(3, 3);
    assert_eq!(
        scale_to_spectral_radius(w, 0.5),
        Err(Error::DegenerateReservoir { target: 0.5 })
    );
}

#[test]
fn feedback_scaling_scales_the_fed_back_actions_weights_alone() {
    let fed = ReservoirParams {
        action_feedback: true,
        ..ReservoirParams::default()
    };
    let scaled = ReservoirParams {
        feedback_scaling: 3.0,
        ..fed.clone()
    };
    let (a, b) = (
        Reservoir::generate(&fed, 5, 7).unwrap(),
        Reservoir::generate(&scaled, 5, 7).unwrap(),
    );
    assert_eq!(a.w(), b.w());
    for j in 0..4 {
        assert_eq!(a.w_in().column(j), b.w_in().column(j));
    }
    assert_eq!(a.w_in().column(4) * 3.0, b.w_in().column(4));
    assert!(a.w_in().column(4).iter().any(|w| *w != 0.0));
    // Without action feedback it has nothing to scale.
    let e = ReservoirParams {
        feedback_scaling: 3.0,
        ..ReservoirParams::default()
    }
    .validate()
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("memory.feedback_scaling") && e.contains("action_feedback"),
        "{e}"
    );
    // At its default the field is left out of the serialised config.
    assert!(!toml::to_string(&fed).unwrap().contains("feedback_scaling"));
}
