//! Sparse Cholesky `A = L Lᵀ` through faer: symbolic analysis (AMD ordering, elimination tree,
//! supernodes) once per pattern, numeric factorization per matrix.
//!
//! The pattern is permuted once, at analysis, into the fill-reducing order and faer is given
//! that permuted pattern with the identity ordering. Each factorization then only gathers the
//! values into place (one indexed copy), where a symbolic object holding the ordering would
//! have faer rebuild the permuted matrix, pattern included, on every call.

use super::BlockPattern;
use crate::{PhysicsError, Result};
use faer::dyn_stack::StackReq;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, LltRef, SymbolicCholesky,
    SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};

/// The symbolic Cholesky analysis of a [`BlockPattern`]; immutable and shareable across
/// threads.
#[derive(Debug)]
pub struct SymbolicLlt {
    symbolic: SymbolicCholesky<usize>,
    /// The lower triangle of `P A Pᵀ` (P the fill-reducing ordering), rows sorted per column;
    /// checked once here rather than on every factorization.
    lower: SymbolicSparseColMat<usize>,
    /// Scratch sizes of one numeric factorization and of one single-column solve.
    factor_req: StackReq,
    solve_req: StackReq,
    /// `gather[k]`: the index, in the pattern's own value order, of permuted value `k`.
    gather: Vec<usize>,
    /// `fwd[k]`: the original unknown at permuted position `k`.
    fwd: Vec<usize>,
}

/// A numeric factorization produced by [`SymbolicLlt::factor`].
///
/// When dropped, its storage goes to a small per-thread pool that the next factorization on
/// that thread takes from, so that a loop of factorizations (interior-point or Newton
/// iterations) does not allocate and zero megabytes each time.
#[derive(Clone, Debug)]
pub struct Llt {
    l_values: Vec<f64>,
}

/// Buffers kept per thread for [`Llt`] storage.
const POOL_SIZE: usize = 2;

thread_local! {
    static POOL: std::cell::RefCell<Vec<Vec<f64>>> = const { std::cell::RefCell::new(Vec::new()) };
}

impl Drop for Llt {
    fn drop(&mut self) {
        let v = std::mem::take(&mut self.l_values);
        if v.capacity() == 0 {
            return;
        }
        // `try_with`: a thread being torn down has no pool left
        let _ = POOL.try_with(|p| {
            let mut p = p.borrow_mut();
            if p.len() < POOL_SIZE {
                p.push(v);
            }
        });
    }
}

/// A buffer with room for `len` values (length and contents unspecified), from the pool when
/// one there is large enough, else empty.
fn pooled_buffer(len: usize) -> Vec<f64> {
    POOL.try_with(|p| {
        let mut p = p.borrow_mut();
        p.iter()
            .position(|b| b.capacity() >= len)
            .map(|k| p.swap_remove(k))
    })
    .ok()
    .flatten()
    .unwrap_or_default()
}

/// AMD ordering of the vertex graph of `p`, expanded to its `3n` unknowns.
fn block_amd(p: &BlockPattern) -> Result<(Vec<usize>, Vec<usize>)> {
    let nv = p.n_vertices();
    // vertex adjacency (both triangles) from the scalar pattern's first column of each block
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); nv];
    for i in 0..nv {
        let c = 3 * i;
        for &r in &p.row_idx()[p.col_ptr()[c]..p.col_ptr()[c + 1]] {
            let j = r / 3;
            if j != i && adj[i].last() != Some(&j) {
                adj[i].push(j);
                adj[j].push(i);
            }
        }
    }
    let mut col_ptr = vec![0usize; nv + 1];
    let mut row_idx = Vec::new();
    for i in 0..nv {
        adj[i].sort_unstable();
        adj[i].dedup();
        row_idx.extend_from_slice(&adj[i]);
        col_ptr[i + 1] = row_idx.len();
    }
    let g = SymbolicSparseColMatRef::new_checked(nv, nv, &col_ptr, None, &row_idx);
    let mut perm = vec![0usize; nv];
    let mut perm_inv = vec![0usize; nv];
    let req = faer::sparse::linalg::amd::order_scratch::<usize>(nv, row_idx.len());
    let mut buf = MemBuffer::new(req);
    faer::sparse::linalg::amd::order(
        &mut perm,
        &mut perm_inv,
        g,
        Default::default(),
        MemStack::new(&mut buf),
    )
    .map_err(|e| PhysicsError::Factorization(format!("ordering: {e:?}")))?;
    let fwd: Vec<usize> = perm
        .iter()
        .flat_map(|&v| [3 * v, 3 * v + 1, 3 * v + 2])
        .collect();
    let mut inv = vec![0usize; 3 * nv];
    for (k, &f) in fwd.iter().enumerate() {
        inv[f] = k;
    }
    Ok((fwd, inv))
}

/// A stable counting sort of `items` by `key` (in `0..n`): the start of each key's run
/// (`n + 1` offsets) and the sorted items.
fn counting_sort<T: Copy>(
    items: &[T],
    n: usize,
    key: impl Fn(&T) -> usize,
) -> (Vec<usize>, Vec<T>) {
    let mut ptr = vec![0usize; n + 1];
    for it in items {
        ptr[key(it) + 1] += 1;
    }
    for c in 0..n {
        ptr[c + 1] += ptr[c];
    }
    let mut next = ptr.clone();
    // every slot is overwritten: the counts place each item exactly once
    let mut out = items.to_vec();
    for it in items {
        let k = key(it);
        out[next[k]] = *it;
        next[k] += 1;
    }
    (ptr, out)
}

impl SymbolicLlt {
    /// Analyses the pattern. The fill-reducing ordering is approximate minimum degree on the
    /// vertex graph, expanded to the 3×3 blocks (each vertex's three unknowns stay together,
    /// which suits supernodes).
    pub fn new(p: &BlockPattern) -> Result<Self> {
        Self::with_supernodal_threshold(p, 1.0)
    }

    /// [`SymbolicLlt::new`] with faer's choice between a simplicial and a supernodal
    /// factorization scaled by `threshold`: supernodal when the factorization's flops per
    /// nonzero of L exceed `40 · threshold` (1 is faer's default, 0 always supernodal).
    ///
    /// For matrices of 3×3 blocks faer's default keeps the simplicial kernel longer than it
    /// pays: on the pattern of 1612 active edges of the coarse shirt (73 k nonzeros in L) the
    /// supernodal factorization made an inextensibility polish 1.6× faster.
    pub fn with_supernodal_threshold(p: &BlockPattern, threshold: f64) -> Result<Self> {
        let n = 3 * p.n_vertices();
        let (fwd, inv) = block_amd(p)?;
        // the lower triangle of P A Pᵀ: entry (r, c), r ≥ c, of A lands at
        // (max(inv r, inv c), min(inv r, inv c))
        let (cp, ri) = (p.col_ptr(), p.row_idx());
        let mut entries: Vec<(usize, usize, usize)> = Vec::with_capacity(ri.len());
        for c in 0..n {
            for (k, &r) in ri.iter().enumerate().take(cp[c + 1]).skip(cp[c]) {
                let (a, b) = (inv[r], inv[c]);
                entries.push((a.min(b), a.max(b), k));
            }
        }
        // Both triangles with their rows sorted, by three stable counting sorts (linear; a
        // comparison sort of the entries was three quarters of the analysis on a 12 000-vertex
        // grid): by column, then by row (the upper triangle, columns = rows of the lower one,
        // each sorted by the stability), then by column again (the lower triangle).
        let by_col = counting_sort(&entries, n, |e| e.0);
        let by_row = counting_sort(&by_col.1, n, |e| e.1);
        let (col_ptr, lower_entries) = counting_sort(&by_row.1, n, |e| e.0);
        let row_idx: Vec<usize> = lower_entries.iter().map(|e| e.1).collect();
        let gather: Vec<usize> = lower_entries.iter().map(|e| e.2).collect();
        // with the identity ordering faer's symbolic analysis reads its input as the upper
        // triangle whatever the side (the numeric factorization takes the lower one): give it
        // the transpose
        let (up_ptr, upper) = by_row;
        let up_idx: Vec<usize> = upper.iter().map(|e| e.0).collect();
        let sym = SymbolicSparseColMatRef::new_checked(n, n, &up_ptr, None, &up_idx);
        let symbolic = factorize_symbolic_cholesky(
            sym,
            Side::Lower,
            SymmetricOrdering::Identity,
            CholeskySymbolicParams {
                supernodal_flop_ratio_threshold: SupernodalThreshold(threshold),
                ..Default::default()
            },
        )
        .map_err(|e| PhysicsError::Factorization(format!("symbolic analysis: {e:?}")))?;
        let lower = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
        let factor_req =
            symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default());
        let solve_req = symbolic.solve_in_place_scratch::<f64>(1, Par::Seq);
        Ok(SymbolicLlt {
            symbolic,
            lower,
            factor_req,
            solve_req,
            gather,
            fwd,
        })
    }

    /// Number of nonzeros of L.
    pub fn l_nnz(&self) -> usize {
        self.symbolic.len_val()
    }

    /// An estimate of one numeric factorization's multiply–adds, `Σ_j c_j²` over the columns
    /// of L (`c_j` the nonzeros of column `j`): the cost model that
    /// [`crate::quasistatic::LinearSolver::Auto`] weighs CG iterations against.
    pub fn factor_flops(&self) -> f64 {
        use faer::sparse::linalg::cholesky::SymbolicCholeskyRaw;
        match self.symbolic.raw() {
            SymbolicCholeskyRaw::Simplicial(s) => s
                .col_ptr()
                .windows(2)
                .map(|w| ((w[1] - w[0]) as f64).powi(2))
                .sum(),
            SymbolicCholeskyRaw::Supernodal(s) => {
                let (b, e, rp) = (
                    s.supernode_begin(),
                    s.supernode_end(),
                    s.col_ptr_for_row_idx(),
                );
                (0..s.n_supernodes())
                    .map(|k| {
                        let w = e[k] - b[k];
                        let r = rp[k + 1] - rp[k];
                        // column c of the supernode holds (w − c) + r entries
                        (0..w).map(|c| ((w - c + r) as f64).powi(2)).sum::<f64>()
                    })
                    .sum()
            }
        }
    }

    /// Factors the matrix with lower-triangle `values` (in the pattern's order). Fails when the
    /// matrix is not numerically positive definite.
    pub fn factor(&self, values: &[f64]) -> Result<Llt> {
        let mut llt = Llt {
            l_values: pooled_buffer(self.symbolic.len_val()),
        };
        self.refactor(values, &mut llt)?;
        Ok(llt)
    }

    /// [`SymbolicLlt::factor`] into an existing factorization of this pattern, reusing its
    /// storage (the factor of an earlier matrix is overwritten; on an error its contents are
    /// unspecified, but it stays usable for another `refactor`).
    pub fn refactor(&self, values: &[f64], llt: &mut Llt) -> Result<()> {
        if values.len() != self.gather.len() {
            return Err(PhysicsError::Factorization(format!(
                "{} values for a pattern of {}",
                values.len(),
                self.gather.len()
            )));
        }
        let permuted: Vec<f64> = self.gather.iter().map(|&k| values[k]).collect();
        let a = SparseColMatRef::new(self.lower.as_ref(), &permuted[..]);
        // faer zeroes the values itself: only the length matters here (a pooled buffer
        // already as long is only truncated, not filled)
        llt.l_values.resize(self.symbolic.len_val(), 0.0);
        let mut buf = MemBuffer::new(self.factor_req);
        self.symbolic
            .factorize_numeric_llt(
                &mut llt.l_values,
                a,
                Side::Lower,
                LltRegularization::default(),
                Par::Seq,
                MemStack::new(&mut buf),
                Default::default(),
            )
            .map_err(|e| PhysicsError::Factorization(format!("{e:?}")))?;
        Ok(())
    }

    /// Solves `A x = rhs` in place with a factorization of this pattern.
    pub fn solve_in_place(&self, llt: &Llt, rhs: &mut [f64]) {
        let n = self.symbolic.nrows();
        let mut buf = MemBuffer::new(self.solve_req);
        let l = LltRef::new(&self.symbolic, &llt.l_values);
        let mut y: Vec<f64> = self.fwd.iter().map(|&k| rhs[k]).collect();
        let m = MatMut::from_column_major_slice_mut(&mut y, n, 1);
        l.solve_in_place_with_conj(Conj::No, m, Par::Seq, MemStack::new(&mut buf));
        for (k, &o) in self.fwd.iter().enumerate() {
            rhs[o] = y[k];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::Mat3;

    /// The factor of the permuted pattern solves the matrix in the caller's order. Random,
    /// non-symmetric 3×3 off-diagonal blocks on an irregular pattern (edges and bending pairs)
    /// catch a gather or a transposition done wrong.
    #[test]
    fn solve_through_the_permuted_pattern_matches_the_matrix() {
        let (x, f) = crate::bench::grid_sheet(9, 7, 0.1);
        let topo = coerce_mesh::Topology::new(x.len() / 3, &f).unwrap();
        let mut pairs = topo.edges.clone();
        pairs.extend(topo.hinges.iter().map(|h| [h.cd[0], h.cd[1]]));
        let p = BlockPattern::new(topo.n_vertices, &pairs);
        let s = SymbolicLlt::new(&p).unwrap();
        let mut v = vec![0.0; p.nnz()];
        let mut seed = 1u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 33) as f64 / (1u64 << 31) as f64 - 0.5
        };
        for e in 0..pairs.len() {
            let mut b: Mat3 = [[0.0; 3]; 3];
            for r in b.iter_mut() {
                for c in r.iter_mut() {
                    *c = rnd();
                }
            }
            p.add_pair(&mut v, e, &b);
        }
        // diagonally dominant: SPD
        for i in 0..topo.n_vertices {
            p.add_diag_scalar(&mut v, i, 20.0);
        }
        let n3 = 3 * topo.n_vertices;
        let b: Vec<f64> = (0..n3).map(|_| rnd()).collect();
        let llt = s.factor(&v).unwrap();
        let mut xs = b.clone();
        s.solve_in_place(&llt, &mut xs);
        let mut ax = vec![0.0; n3];
        p.mul(&v, &xs, &mut ax);
        let res = ax
            .iter()
            .zip(&b)
            .fold(0.0f64, |m, (a, c)| m.max((a - c).abs()));
        println!("‖Ax − b‖∞ = {res:.2e}");
        assert!(res < 1e-12, "{res}");
        // a wrong number of values is an error, not a panic
        assert!(s.factor(&v[1..]).is_err());

        // Storage reuse: a factorization made into the pooled buffer of a dropped one, and a
        // `refactor` over an existing factor of another matrix, both solve their own matrix
        // (faer must not read what the buffer held before).
        let residual = |vals: &[f64], llt: &Llt| {
            let mut xs = b.clone();
            s.solve_in_place(llt, &mut xs);
            let mut ax = vec![0.0; n3];
            p.mul(vals, &xs, &mut ax);
            ax.iter()
                .zip(&b)
                .fold(0.0f64, |m, (a, c)| m.max((a - c).abs()))
        };
        let mut v2 = v.clone();
        for i in 0..topo.n_vertices {
            p.add_diag_scalar(&mut v2, i, 7.0);
        }
        drop(llt);
        let llt2 = s.factor(&v2).unwrap(); // from the pool: it held the factor of v
        let r2 = residual(&v2, &llt2);
        let mut llt3 = llt2.clone();
        s.refactor(&v, &mut llt3).unwrap();
        let r3 = residual(&v, &llt3);
        println!("pooled ‖Ax − b‖∞ = {r2:.2e}, refactored {r3:.2e}");
        assert!(r2 < 1e-12 && r3 < 1e-12, "{r2} {r3}");
        assert!(
            residual(&v2, &llt3) > 1e-6,
            "llt3 must now factor v, not v2"
        );
    }
}
