//! The spectral radius W is rescaled to: the dense real Schur form, block by block
//! where the QR iteration stalls on a sparse W's loose cycles, a Krylov–Schur
//! iteration above 1000 units, and the orthogonal factor of the orthogonal init.

use nalgebra::DMatrix;

use crate::error::{Error, Result};

/// The largest |eigenvalue| of a square matrix, from its real Schur form.
///
/// Very sparse reservoirs (most of W masked) can make the QR iteration stall: their
/// graph falls apart into loose cycles, whose eigenvalues all share one modulus, the
/// textbook case where shifts make no progress. Only then, so that every reservoir
/// the direct path handles keeps its bits, the radius is taken block by block
/// ([`spectral_radius_by_components`]).
///
/// Above [`DENSE_RADIUS_MAX_UNITS`] units only the largest modulus is computed, by a
/// Krylov–Schur iteration (faer's `partial_eigen`, what scipy's `eigs(k=1,
/// which="LM")` does for ReservoirPy): a few hundred products W·v instead of the
/// O(N³) dense form, which takes minutes at N = 5000. Up to that size the dense path
/// is kept, so every reservoir of the committed runs keeps its bits.
pub fn spectral_radius(m: &DMatrix<f64>) -> Result<f64> {
    if m.iter().all(|v| *v == 0.0) {
        return Ok(0.0);
    }
    if m.nrows() > DENSE_RADIUS_MAX_UNITS
        && let Some(rho) = spectral_radius_krylov(m)
    {
        return Ok(rho);
    }
    match schur(m.clone()) {
        Ok(schur) => Ok(max_modulus(&schur)),
        Err(_) => spectral_radius_by_components(m),
    }
}

/// The largest reservoir whose spectral radius comes from the dense Schur form.
pub const DENSE_RADIUS_MAX_UNITS: usize = 1000;

/// The largest |eigenvalue| by Krylov–Schur (single-threaded, from the fixed start
/// vector (1, …, 1)), or None if it does not converge (then the dense path decides).
pub fn spectral_radius_krylov(m: &DMatrix<f64>) -> Option<f64> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::matrix_free::eigen::{PartialEigenParams, partial_eigen, partial_eigen_scratch};
    use faer::{Col, Mat, MatRef, Par, c64};
    let n = m.nrows();
    let a = MatRef::from_column_major_slice(m.as_slice(), n, n);
    let params = PartialEigenParams {
        max_restarts: 1000,
        ..Default::default()
    };
    let mut buf = MemBuffer::new(partial_eigen_scratch(&a, 1, Par::Seq, params));
    let mut vectors = Mat::<c64>::zeros(n, 1);
    let mut values = [c64::new(0.0, 0.0)];
    let start = Col::<f64>::from_fn(n, |_| 1.0);
    // The tolerance is on the residual ‖Wv − λv‖: relative to W's size.
    let tol = 1e-13 * m.norm().max(f64::MIN_POSITIVE);
    let info = partial_eigen(
        vectors.as_mut(),
        &mut values,
        &a,
        start.as_ref(),
        tol,
        Par::Seq,
        MemStack::new(&mut buf),
        params,
    );
    (info.n_converged_eigen >= 1).then(|| values[0].re.hypot(values[0].im))
}

pub(super) fn max_modulus(schur: &nalgebra::linalg::Schur<f64, nalgebra::Dyn>) -> f64 {
    schur.complex_eigenvalues().iter().map(|z| z.norm()).fold(0.0, f64::max)
}

/// The spectral radius from the strongly connected components of W's graph (an edge
/// j → i where w_ij ≠ 0). Ordered by components, W is block triangular, so its
/// eigenvalues are those of the diagonal blocks:
/// - a lone unit contributes |w_ii|;
/// - a plain cycle of k units (each with one successor inside the block) has
///   characteristic polynomial λ^k − ∏w, so all its eigenvalues have modulus
///   |∏w|^(1/k), computed exactly here;
/// - any other block goes through the Schur form, of the block itself and, should
///   that stall as well, of a fixed Householder reflection H·B·H of it (same
///   eigenvalues, different Hessenberg form).
pub fn spectral_radius_by_components(m: &DMatrix<f64>) -> Result<f64> {
    let n = m.nrows();
    let mut rho = 0.0f64;
    for block in strongly_connected_components(m) {
        let k = block.len();
        let r = if k == 1 {
            m[(block[0], block[0])].abs()
        } else if let Some(cycle) = plain_cycle_product(m, &block) {
            cycle.abs().powf(1.0 / k as f64)
        } else {
            let b = DMatrix::from_fn(k, k, |i, j| m[(block[i], block[j])]);
            match schur(b.clone()) {
                Ok(s) => max_modulus(&s),
                Err(_) => {
                    let h = householder(k);
                    max_modulus(&schur(&h * b * &h).map_err(|_| {
                        Error::LinearAlgebra(format!(
                            "Schur decomposition did not converge on a {k}-unit block of a {n}×{n} reservoir"
                        ))
                    })?)
                }
            }
        };
        rho = rho.max(r);
    }
    Ok(rho)
}

/// Gelfand's formula ρ = lim ‖W^k‖^(1/k) at k = 2^`squarings`, by repeated squaring with
/// renormalisation (nothing overflows). Slow and approached from above (within ~1e-3 at
/// k = 2^14 for reservoir-like matrices), but it needs no eigen solver: a cross-check of
/// [`spectral_radius`] where the Schur form struggles.
pub fn gelfand_estimate(m: &DMatrix<f64>, squarings: u32) -> f64 {
    let mut p = m.clone();
    let mut log_rho = 0.0f64;
    let mut power = 1.0f64;
    for _ in 0..=squarings {
        let norm = p.norm();
        if norm == 0.0 {
            return 0.0;
        }
        log_rho += norm.ln() / power;
        if power >= 2f64.powi(squarings as i32) {
            break;
        }
        p /= norm;
        p = &p * &p;
        power *= 2.0;
    }
    log_rho.exp()
}

/// The product of the weights around the block if the block is one plain cycle
/// (every unit has exactly one successor inside it), else None.
fn plain_cycle_product(m: &DMatrix<f64>, block: &[usize]) -> Option<f64> {
    let mut product = 1.0;
    for &j in block {
        let mut successors = block.iter().filter(|&&i| m[(i, j)] != 0.0);
        let &i = successors.next()?;
        if successors.next().is_some() {
            return None;
        }
        product *= m[(i, j)];
    }
    Some(product)
}

/// I − 2vvᵀ/‖v‖² for v = (1, 2, …, k): symmetric and orthogonal, a fixed choice so the
/// result stays a pure function of the matrix.
fn householder(k: usize) -> DMatrix<f64> {
    let v = nalgebra::DVector::from_fn(k, |i, _| (i + 1) as f64);
    DMatrix::identity(k, k) - (&v * v.transpose()) * (2.0 / v.norm_squared())
}

/// Strongly connected components of the graph with an edge j → i wherever
/// m[(i, j)] ≠ 0 (Kosaraju's two passes, iterative so large reservoirs cannot overflow
/// the stack). Each component lists its units in increasing order.
pub fn strongly_connected_components(m: &DMatrix<f64>) -> Vec<Vec<usize>> {
    let n = m.nrows();
    let out: Vec<Vec<usize>> = (0..n).map(|j| (0..n).filter(|&i| m[(i, j)] != 0.0).collect()).collect();
    let inc: Vec<Vec<usize>> = (0..n).map(|i| (0..n).filter(|&j| m[(i, j)] != 0.0).collect()).collect();
    // First pass: units in order of finishing a depth-first search along `out`.
    let mut seen = vec![false; n];
    let mut order = Vec::with_capacity(n);
    for root in 0..n {
        if seen[root] {
            continue;
        }
        seen[root] = true;
        let mut stack = vec![(root, 0usize)];
        while let Some((u, next)) = stack.pop() {
            if let Some(&v) = out[u].get(next) {
                stack.push((u, next + 1));
                if !seen[v] {
                    seen[v] = true;
                    stack.push((v, 0));
                }
            } else {
                order.push(u);
            }
        }
    }
    // Second pass: along `inc`, in reverse finishing order, each tree one component.
    let mut component = vec![usize::MAX; n];
    let mut components = Vec::new();
    for &root in order.iter().rev() {
        if component[root] != usize::MAX {
            continue;
        }
        let id = components.len();
        let mut members = vec![root];
        component[root] = id;
        let mut stack = vec![root];
        while let Some(u) = stack.pop() {
            for &v in &inc[u] {
                if component[v] == usize::MAX {
                    component[v] = id;
                    members.push(v);
                    stack.push(v);
                }
            }
        }
        members.sort_unstable();
        components.push(members);
    }
    components
}

/// Real Schur decomposition; if QR iteration stalls at machine precision, retry with
/// a tolerance of 1e-13 relative to the largest entry.
pub(super) fn schur(m: DMatrix<f64>) -> Result<nalgebra::linalg::Schur<f64, nalgebra::Dyn>> {
    use nalgebra::linalg::Schur;
    let scale = m.amax();
    Schur::try_new(m.clone(), f64::EPSILON, 100_000)
        .or_else(|| Schur::try_new(m, 1e-13 * scale.max(1.0), 100_000))
        .ok_or_else(|| Error::LinearAlgebra("Schur decomposition did not converge".into()))
}

/// Rescale `w` so that its spectral radius equals `target`.
pub fn scale_to_spectral_radius(w: DMatrix<f64>, target: f64) -> Result<DMatrix<f64>> {
    if target == 0.0 {
        return Ok(w * 0.0);
    }
    let rho = spectral_radius(&w)?;
    // A nilpotent W (no cycles in its graph, likely when very sparse) has spectral
    // radius 0, which the eigen solver reports as rounding noise of order ε^(1/k);
    // scaling that noise up would blow W up by orders of magnitude.
    if rho <= 1e-8 * w.norm() || rho <= f64::MIN_POSITIVE {
        return Err(Error::DegenerateReservoir { target });
    }
    Ok(w * (target / rho))
}

pub(super) fn orthogonal_factor(w: DMatrix<f64>) -> Result<DMatrix<f64>> {
    Ok(schur(w)?.unpack().0)
}
