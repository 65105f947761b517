//! Thin, checked wrappers over `matrixmultiply`'s strided GEMM: the one matrix
//! kernel behind the reservoir's batch update, the ridge Gram matrix and the MLP's
//! forward and backward passes. Strides make transposes free, so no pass allocates.
//! `matrixmultiply` without its threading feature is deterministic: the same inputs
//! give the same bits on any machine state.

/// A read-only strided matrix view: element (i, j) is `data[i·rs + j·cs]`.
#[derive(Clone, Copy)]
pub(crate) struct View<'a> {
    pub data: &'a [f64],
    pub rows: usize,
    pub cols: usize,
    pub rs: usize,
    pub cs: usize,
}

impl<'a> View<'a> {
    /// A row-major `rows × cols` matrix.
    pub fn row_major(data: &'a [f64], rows: usize, cols: usize) -> Self {
        View {
            data,
            rows,
            cols,
            rs: cols,
            cs: 1,
        }
    }

    /// A column-major `rows × cols` matrix (nalgebra's layout).
    pub fn col_major(data: &'a [f64], rows: usize, cols: usize) -> Self {
        View {
            data,
            rows,
            cols,
            rs: 1,
            cs: rows,
        }
    }

    /// The transpose, without copying.
    pub fn t(self) -> Self {
        View {
            data: self.data,
            rows: self.cols,
            cols: self.rows,
            rs: self.cs,
            cs: self.rs,
        }
    }

    fn check(&self, what: &str) {
        if self.rows > 0 && self.cols > 0 {
            let last = (self.rows - 1) * self.rs + (self.cols - 1) * self.cs;
            assert!(last < self.data.len(), "{what}: view exceeds its buffer");
        }
    }
}

/// C ← α·A·B + β·C, with C row-major `a.rows × b.cols` in `c`.
pub(crate) fn gemm(alpha: f64, a: View, b: View, beta: f64, c: &mut [f64]) {
    assert_eq!(a.cols, b.rows, "gemm: inner dimensions differ");
    let (m, k, n) = (a.rows, a.cols, b.cols);
    assert!(c.len() >= m * n, "gemm: output buffer too small");
    a.check("gemm lhs");
    b.check("gemm rhs");
    if m == 0 || n == 0 {
        return;
    }
    // SAFETY: every index the kernel touches was bounds-checked above through the
    // views' extents, and `c` holds m·n elements in row-major order.
    unsafe {
        matrixmultiply::dgemm(
            m,
            k,
            n,
            alpha,
            a.data.as_ptr(),
            a.rs as isize,
            a.cs as isize,
            b.data.as_ptr(),
            b.rs as isize,
            b.cs as isize,
            beta,
            c.as_mut_ptr(),
            n as isize,
            1,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gemm_matches_naive_product_with_transposes() {
        // A is 2×3 row-major, B is 3×2 stored column-major; C = A·B and Aᵀ-views.
        let a = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let b = [7.0, 9.0, 11.0, 8.0, 10.0, 12.0]; // columns (7,9,11), (8,10,12)
        let mut c = [0.0; 4];
        gemm(1.0, View::row_major(&a, 2, 3), View::col_major(&b, 3, 2), 0.0, &mut c);
        assert_eq!(c, [58.0, 64.0, 139.0, 154.0]);
        // (Aᵀ)ᵀ = A: C = 2·A·B + C
        let at = View::row_major(&a, 2, 3).t();
        gemm(2.0, at.t(), View::col_major(&b, 3, 2), 1.0, &mut c);
        assert_eq!(c, [174.0, 192.0, 417.0, 462.0]);
    }
}
