//! Sparse symmetric linear algebra over 3×3 vertex blocks: the pattern of a mesh's stiffness-like
//! matrices ([`BlockPattern`]) and its Cholesky factorization with the symbolic analysis done
//! once ([`SymbolicLlt`], [`Llt`]), and its incomplete factorization as a preconditioner of
//! conjugate gradients ([`IncompleteLlt`]).

mod cholesky;
mod ichol;
mod pattern;
mod pcg;

pub use cholesky::{Llt, SymbolicLlt};
pub use ichol::{IncompleteLlt, IncompleteSymbolic};
pub use pattern::{BlockPattern, LumpedPattern, Mat3};
pub use pcg::{pcg, pcg_by, pcg_with, PcgInfo};

/// The vector `x_i − x_j` between vertices `i` and `j` of flat positions `x`.
#[inline]
pub fn edge_vector(x: &[f64], i: usize, j: usize) -> [f64; 3] {
    [
        x[3 * i] - x[3 * j],
        x[3 * i + 1] - x[3 * j + 1],
        x[3 * i + 2] - x[3 * j + 2],
    ]
}

/// `max_k |v_k|`, NaN as soon as any entry is NaN (a fold with `f64::max` skips NaN, and a
/// residual computed that way can call a broken iterate converged).
pub fn max_abs<'a>(v: impl IntoIterator<Item = &'a f64>) -> f64 {
    let mut m = 0.0f64;
    for x in v {
        let a = x.abs();
        if a.is_nan() {
            return f64::NAN;
        }
        if a > m {
            m = a;
        }
    }
    m
}

#[cfg(test)]
mod tests {
    #[test]
    fn max_abs_propagates_nan() {
        assert_eq!(super::max_abs(&[1.0, -3.0, 2.0]), 3.0);
        assert!(super::max_abs(&[1.0, f64::NAN, 2.0]).is_nan());
        assert!(super::max_abs(&[f64::NAN, 5.0]).is_nan());
        assert_eq!(super::max_abs(&[]), 0.0);
    }
}
