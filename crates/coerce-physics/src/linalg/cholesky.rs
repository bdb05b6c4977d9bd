//! Sparse Cholesky `A = L Lᵀ` through faer: symbolic analysis (AMD ordering, elimination tree,
//! supernodes) once per pattern, numeric factorization per matrix.

use super::BlockPattern;
use crate::{PhysicsError, Result};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, LltRef, SymbolicCholesky,
    SymmetricOrdering,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};

/// The symbolic Cholesky analysis of a [`BlockPattern`]; immutable and shareable across
/// threads.
#[derive(Debug)]
pub struct SymbolicLlt {
    symbolic: SymbolicCholesky<usize>,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
}

/// A numeric factorization produced by [`SymbolicLlt::factor`].
#[derive(Clone, Debug)]
pub struct Llt {
    l_values: Vec<f64>,
}

impl SymbolicLlt {
    /// Analyses the pattern.
    pub fn new(p: &BlockPattern) -> Result<Self> {
        let n = 3 * p.n_vertices();
        let sym = SymbolicSparseColMatRef::new_checked(n, n, p.col_ptr(), None, p.row_idx());
        let symbolic = factorize_symbolic_cholesky(
            sym,
            Side::Lower,
            SymmetricOrdering::Amd,
            CholeskySymbolicParams::default(),
        )
        .map_err(|e| PhysicsError::Factorization(format!("symbolic analysis: {e:?}")))?;
        Ok(SymbolicLlt {
            symbolic,
            col_ptr: p.col_ptr().to_vec(),
            row_idx: p.row_idx().to_vec(),
        })
    }

    /// Number of nonzeros of L.
    pub fn l_nnz(&self) -> usize {
        self.symbolic.len_val()
    }

    /// Factors the matrix with lower-triangle `values` (in the pattern's order). Fails when the
    /// matrix is not numerically positive definite.
    pub fn factor(&self, values: &[f64]) -> Result<Llt> {
        let n = self.symbolic.nrows();
        let a = SparseColMatRef::new(
            SymbolicSparseColMatRef::new_checked(n, n, &self.col_ptr, None, &self.row_idx),
            values,
        );
        let mut l_values = vec![0.0; self.symbolic.len_val()];
        let req = self
            .symbolic
            .factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default());
        let mut buf = MemBuffer::new(req);
        self.symbolic
            .factorize_numeric_llt(
                &mut l_values,
                a,
                Side::Lower,
                LltRegularization::default(),
                Par::Seq,
                MemStack::new(&mut buf),
                Default::default(),
            )
            .map_err(|e| PhysicsError::Factorization(format!("{e:?}")))?;
        Ok(Llt { l_values })
    }

    /// Solves `A x = rhs` in place with a factorization of this pattern.
    pub fn solve_in_place(&self, llt: &Llt, rhs: &mut [f64]) {
        let n = self.symbolic.nrows();
        let req = self.symbolic.solve_in_place_scratch::<f64>(1, Par::Seq);
        let mut buf = MemBuffer::new(req);
        let l = LltRef::new(&self.symbolic, &llt.l_values);
        let m = MatMut::from_column_major_slice_mut(rhs, n, 1);
        l.solve_in_place_with_conj(Conj::No, m, Par::Seq, MemStack::new(&mut buf));
    }
}
