//! Scan very sparse reservoirs for matrices on which the direct Schur form of W does
//! not converge, and check the component-wise spectral radius on each against
//! Gelfand's formula ρ = lim ‖W^k‖^(1/k) (k = 2^14 by repeated squaring).
//!
//! `cargo run --example spectral_scan -- [seeds]` (default: seeds 0–3; a few minutes
//! per seed on one core).
//! Prints one line per failure of the direct path and a count per size; a figure,
//! not a verdict.

use esfq::esn::{ReservoirParams, gelfand_estimate, spectral_radius, spectral_radius_by_components, unscaled_w};

fn main() {
    let seeds: u64 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(4);
    let sizes = [20usize, 40, 60, 100, 200, 400];
    let mut total = 0;
    let mut worst = 0.0f64;
    println!("size  matrices  direct_failures");
    for &n in &sizes {
        let mut failures = 0;
        let mut count = 0;
        for step in 0..200 {
            // Sparsities from 0.9 to just below 1, where W's graph breaks into cycles.
            let sparsity = 0.9 + 0.0995 * step as f64 / 200.0;
            for seed in 0..seeds {
                let params = ReservoirParams {
                    size: n,
                    reservoir_sparsity: sparsity,
                    ..Default::default()
                };
                let Ok(w) = unscaled_w(&params, seed) else { continue };
                count += 1;
                let direct = nalgebra::linalg::Schur::try_new(w.clone(), f64::EPSILON, 100_000)
                    .or_else(|| nalgebra::linalg::Schur::try_new(w.clone(), 1e-13 * w.amax().max(1.0), 100_000));
                if direct.is_none() {
                    failures += 1;
                    let by = spectral_radius_by_components(&w).expect("fallback");
                    let g = gelfand_estimate(&w, 14);
                    let rel = if g > 0.0 { (by - g).abs() / g } else { by };
                    worst = worst.max(rel);
                    assert_eq!(spectral_radius(&w).expect("spectral_radius"), by);
                    println!("  n={n} sparsity={sparsity:.5} seed={seed}: components {by:.6}, Gelfand {g:.6}");
                }
            }
        }
        total += failures;
        println!("{n:>4}  {count:>8}  {failures:>15}");
    }
    println!("direct-path failures: {total}; worst relative gap to Gelfand: {worst:.2e}");
}
