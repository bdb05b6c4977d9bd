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
    SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};

/// The symbolic Cholesky analysis of a [`BlockPattern`]; immutable and shareable across
/// threads.
#[derive(Debug)]
pub struct SymbolicLlt {
    symbolic: SymbolicCholesky<usize>,
    /// The triangle of `P A Pᵀ` (P the fill-reducing ordering) that the numeric factorization
    /// reads, rows sorted per column, checked once here rather than on every factorization:
    /// the lower one for a supernodal factor, the upper one for a simplicial factor.
    triangle: SymbolicSparseColMat<usize>,
    /// Which triangle `triangle` is.
    side: Side,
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

/// AMD ordering of the vertex graph of `p`: `perm[k]` is the vertex at position `k`,
/// `perm_inv` its inverse.
fn vertex_amd(p: &BlockPattern) -> Result<(Vec<usize>, Vec<usize>)> {
    let nv = p.n_vertices();
    // both triangles, each column's rows ascending: visiting the vertices in order, a column
    // receives its upper neighbours (from earlier vertices) before its own lower ones
    let mut col_ptr = vec![0usize; nv + 1];
    for i in 0..nv {
        for &j in p.lower_neighbours(i) {
            col_ptr[i + 1] += 1;
            col_ptr[j as usize + 1] += 1;
        }
    }
    for i in 0..nv {
        col_ptr[i + 1] += col_ptr[i];
    }
    let mut next = col_ptr.clone();
    let mut row_idx = vec![0usize; col_ptr[nv]];
    for i in 0..nv {
        for &j in p.lower_neighbours(i) {
            let j = j as usize;
            row_idx[next[i]] = j;
            next[i] += 1;
            row_idx[next[j]] = i;
            next[j] += 1;
        }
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
    Ok((perm, perm_inv))
}

/// An off-diagonal block of `P A Pᵀ` (P the vertex ordering): the vertex positions `lo < hi`
/// of its column and row, and the block it is in `A`'s pattern, the `k`-th lower neighbour
/// of vertex `u`, where `u` is the vertex at `lo` (`u_is_lo`) or at `hi`.
#[derive(Clone, Copy)]
struct PermutedBlock {
    lo: usize,
    hi: usize,
    u: usize,
    k: usize,
    u_is_lo: bool,
}

/// A triangle of a sparse matrix: column pointers, rows (sorted per column), and for each
/// entry its index in the values of the pattern it was permuted from.
struct Triangle {
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    gather: Vec<usize>,
}

impl Triangle {
    fn with_capacity(n: usize, nnz: usize) -> Triangle {
        let mut col_ptr = Vec::with_capacity(n + 1);
        col_ptr.push(0);
        Triangle {
            col_ptr,
            row_idx: Vec::with_capacity(nnz),
            gather: Vec::with_capacity(nnz),
        }
    }
    fn push(&mut self, row: usize, index: usize) {
        self.row_idx.push(row);
        self.gather.push(index);
    }
    fn end_column(&mut self) {
        self.col_ptr.push(self.row_idx.len());
    }
}

/// `P A Pᵀ` of a [`BlockPattern`] for a vertex ordering, block by block. The ordering keeps
/// each vertex's three unknowns together, so a block of A is a block of `P A Pᵀ`: the
/// triangles are written out in order from the off-diagonal blocks (a ninth of the entries)
/// grouped by column or by row.
struct Permutation<'a> {
    p: &'a BlockPattern,
    /// `perm[k]`: the vertex at position `k`.
    perm: &'a [usize],
    blocks: Vec<PermutedBlock>,
}

impl<'a> Permutation<'a> {
    fn new(p: &'a BlockPattern, perm: &'a [usize], perm_inv: &[usize]) -> Self {
        let mut blocks = Vec::with_capacity(p.row_idx().len() / 9);
        for u in 0..p.n_vertices() {
            for (k, &v) in p.lower_neighbours(u).iter().enumerate() {
                let (pu, pv) = (perm_inv[u], perm_inv[v as usize]);
                blocks.push(PermutedBlock {
                    lo: pu.min(pv),
                    hi: pu.max(pv),
                    u,
                    k,
                    u_is_lo: pu < pv,
                });
            }
        }
        Permutation { p, perm, blocks }
    }

    /// The index in A's values of entry `(3 hi + r, 3 lo + c)` of block `b`: A stores entry
    /// `(3v + b, 3u + a)` of `u`'s `k`-th lower neighbour `v` at
    /// `col_ptr[3u + a] + 3 − a + 3k + b`.
    fn index(&self, b: &PermutedBlock, r: usize, c: usize) -> usize {
        let (a, bb) = if b.u_is_lo { (c, r) } else { (r, c) };
        self.p.col_ptr()[3 * b.u + a] + 3 - a + 3 * b.k + bb
    }

    /// The index in A's values of entry `(3h + r, 3h + c)`, `r ≥ c`, of the diagonal block at
    /// position `h` (A stores it at `col_ptr[3w + c] + r − c`, `w` the vertex there).
    fn diagonal_index(&self, h: usize, r: usize, c: usize) -> usize {
        self.p.col_ptr()[3 * self.perm[h] + c] + r - c
    }

    /// The blocks grouped by `key` (a vertex position), each group sorted by `within`: the
    /// start of each group and the grouped blocks.
    fn grouped(
        &self,
        key: impl Fn(&PermutedBlock) -> usize,
        within: impl Fn(&PermutedBlock) -> usize,
    ) -> (Vec<usize>, Vec<PermutedBlock>) {
        let nv = self.perm.len();
        let mut ptr = vec![0usize; nv + 1];
        for b in &self.blocks {
            ptr[key(b) + 1] += 1;
        }
        for c in 0..nv {
            ptr[c + 1] += ptr[c];
        }
        let mut next = ptr.clone();
        let mut out = self.blocks.clone();
        for b in &self.blocks {
            let k = key(b);
            out[next[k]] = *b;
            next[k] += 1;
        }
        for c in 0..nv {
            out[ptr[c]..ptr[c + 1]].sort_unstable_by_key(&within);
        }
        (ptr, out)
    }

    /// The lower triangle, by columns: each column's diagonal block, then its blocks below.
    fn lower(&self) -> Triangle {
        let nv = self.perm.len();
        let (ptr, by_lo) = self.grouped(|b| b.lo, |b| b.hi);
        let mut t = Triangle::with_capacity(3 * nv, self.p.nnz());
        for c in 0..nv {
            let below = &by_lo[ptr[c]..ptr[c + 1]];
            for a in 0..3 {
                for r in a..3 {
                    t.push(3 * c + r, self.diagonal_index(c, r, a));
                }
                for b in below {
                    for r in 0..3 {
                        t.push(3 * b.hi + r, self.index(b, r, a));
                    }
                }
                t.end_column();
            }
        }
        t
    }

    /// The upper triangle, by columns: each column's blocks above, then its diagonal block
    /// (upper entry `(i, j)` is lower entry `(j, i)`).
    fn upper(&self) -> Triangle {
        let nv = self.perm.len();
        let (ptr, by_hi) = self.grouped(|b| b.hi, |b| b.lo);
        let mut t = Triangle::with_capacity(3 * nv, self.p.nnz());
        for h in 0..nv {
            let above = &by_hi[ptr[h]..ptr[h + 1]];
            for a in 0..3 {
                for b in above {
                    for r in 0..3 {
                        t.push(3 * b.lo + r, self.index(b, a, r));
                    }
                }
                for r in 0..=a {
                    t.push(3 * h + r, self.diagonal_index(h, a, r));
                }
                t.end_column();
            }
        }
        t
    }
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
        let nv = p.n_vertices();
        let n = 3 * nv;
        let (perm, perm_inv) = vertex_amd(p)?;
        let permuted = Permutation::new(p, &perm, &perm_inv);
        // faer's symbolic analysis with the identity ordering reads its input as the upper
        // triangle whatever the side, and its simplicial factorization takes the upper one
        // (given the lower, it would transpose it on every factorization)
        let upper = permuted.upper();
        let sym = SymbolicSparseColMatRef::new_checked(n, n, &upper.col_ptr, None, &upper.row_idx);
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
        let (side, t) = match symbolic.raw() {
            SymbolicCholeskyRaw::Simplicial(_) => (Side::Upper, upper),
            SymbolicCholeskyRaw::Supernodal(_) => (Side::Lower, permuted.lower()),
        };
        let triangle = SymbolicSparseColMat::new_checked(n, n, t.col_ptr, None, t.row_idx);
        let gather = t.gather;
        let fwd: Vec<usize> = perm
            .iter()
            .flat_map(|&v| [3 * v, 3 * v + 1, 3 * v + 2])
            .collect();
        let factor_req =
            symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default());
        let solve_req = symbolic.solve_in_place_scratch::<f64>(1, Par::Seq);
        Ok(SymbolicLlt {
            symbolic,
            side,
            triangle,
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
        let a = SparseColMatRef::new(self.triangle.as_ref(), &permuted[..]);
        // faer zeroes the values itself: only the length matters here (a pooled buffer
        // already as long is only truncated, not filled)
        llt.l_values.resize(self.symbolic.len_val(), 0.0);
        let mut buf = MemBuffer::new(self.factor_req);
        self.symbolic
            .factorize_numeric_llt(
                &mut llt.l_values,
                a,
                self.side,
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

    /// A triangle's column pointers, rows and gather.
    type Triangle = (Vec<usize>, Vec<usize>, Vec<usize>);

    /// The permuted lower and upper triangles built entry by entry: every scalar entry of A
    /// placed at its permuted position, then sorted.
    fn entrywise_permuted(p: &BlockPattern, fwd: &[usize]) -> (Triangle, Triangle) {
        let n = 3 * p.n_vertices();
        let mut inv = vec![0usize; n];
        for (k, &f) in fwd.iter().enumerate() {
            inv[f] = k;
        }
        let (cp, ri) = (p.col_ptr(), p.row_idx());
        // (column, row, value index)
        let mut lower: Vec<(usize, usize, usize)> = Vec::new();
        for c in 0..n {
            for (k, &r) in ri.iter().enumerate().take(cp[c + 1]).skip(cp[c]) {
                let (a, b) = (inv[r], inv[c]);
                lower.push((a.min(b), a.max(b), k));
            }
        }
        let to_csc = |mut e: Vec<(usize, usize, usize)>| {
            e.sort_unstable();
            let mut ptr = vec![0usize; n + 1];
            for x in &e {
                ptr[x.0 + 1] += 1;
            }
            for c in 0..n {
                ptr[c + 1] += ptr[c];
            }
            let rows = e.iter().map(|x| x.1).collect::<Vec<_>>();
            let gather = e.iter().map(|x| x.2).collect::<Vec<_>>();
            (ptr, rows, gather)
        };
        let upper = lower.iter().map(|&(c, r, k)| (r, c, k)).collect();
        (to_csc(lower), to_csc(upper))
    }

    #[test]
    fn the_blockwise_analysis_places_every_entry_where_an_entrywise_one_does() {
        let (x, f) = crate::bench::grid_sheet(11, 8, 0.1);
        let topo = coerce_mesh::Topology::new(x.len() / 3, &f).unwrap();
        let mut pairs = topo.edges.clone();
        pairs.extend(topo.hinges.iter().map(|h| [h.cd[0], h.cd[1]]));
        // duplicates, reversed pairs and a self pair change nothing
        pairs.push([pairs[3][1], pairs[3][0]]);
        pairs.push([5, 5]);
        let p = BlockPattern::new(topo.n_vertices, &pairs);
        let mut sides = Vec::new();
        for threshold in [0.0, 1e9] {
            let s = SymbolicLlt::with_supernodal_threshold(&p, threshold).unwrap();
            sides.push(s.side);
            let (lower, upper) = entrywise_permuted(&p, &s.fwd);
            let (ptr, rows, gather) = match s.side {
                Side::Lower => &lower,
                Side::Upper => &upper,
            };
            assert_eq!(s.triangle.col_ptr(), &ptr[..]);
            assert_eq!(s.triangle.row_idx(), &rows[..]);
            assert_eq!(&s.gather, gather);
            // the upper triangle given to faer's analysis: the same factor structure
            let n = ptr.len() - 1;
            let reference = factorize_symbolic_cholesky(
                SymbolicSparseColMatRef::new_checked(n, n, &upper.0, None, &upper.1),
                Side::Lower,
                SymmetricOrdering::Identity,
                CholeskySymbolicParams {
                    supernodal_flop_ratio_threshold: SupernodalThreshold(threshold),
                    ..Default::default()
                },
            )
            .unwrap();
            assert_eq!(s.l_nnz(), reference.len_val());
        }
        // a supernodal factor reads the lower triangle, a simplicial one the upper
        assert!(matches!(sides[..], [Side::Lower, Side::Upper]), "{sides:?}");
        // the ordering is a permutation that keeps each vertex's unknowns together, in order
        let s = SymbolicLlt::new(&p).unwrap();
        for k in 0..s.fwd.len() / 3 {
            let v = s.fwd[3 * k] / 3;
            assert_eq!(&s.fwd[3 * k..3 * k + 3], &[3 * v, 3 * v + 1, 3 * v + 2]);
        }
        let mut sorted = s.fwd.clone();
        sorted.sort_unstable();
        assert!(sorted.iter().enumerate().all(|(k, &v)| k == v));
    }

    /// The factor of the permuted pattern solves the matrix in the caller's order. Random,
    /// non-symmetric 3×3 off-diagonal blocks on an irregular pattern (edges and bending pairs)
    /// catch a gather or a transposition done wrong.
    #[test]
    fn solve_through_the_permuted_pattern_matches_the_matrix() {
        // supernodal and simplicial
        for threshold in [0.0, 1e9] {
            solves_through_the_permuted_pattern(threshold);
        }
    }

    fn solves_through_the_permuted_pattern(threshold: f64) {
        let (x, f) = crate::bench::grid_sheet(9, 7, 0.1);
        let topo = coerce_mesh::Topology::new(x.len() / 3, &f).unwrap();
        let mut pairs = topo.edges.clone();
        pairs.extend(topo.hinges.iter().map(|h| [h.cd[0], h.cd[1]]));
        let p = BlockPattern::new(topo.n_vertices, &pairs);
        let s = SymbolicLlt::with_supernodal_threshold(&p, threshold).unwrap();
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
