//! Incomplete Cholesky in 3×3 blocks on a [`BlockPattern`], `A ≈ L Lᵀ`, as a preconditioner
//! of conjugate gradients: IC(0), with `L` on the block pattern of `A`'s lower triangle, and
//! IC(ℓ), with the fill of level at most ℓ too ([`IncompleteSymbolic::with_level`]).
//!
//! The symbolic step ([`IncompleteSymbolic`], once per pattern) orders the vertices by reverse
//! Cuthill–McKee, adds the fill of the chosen level, and lists, for every block column `k` of
//! the reordered factor and every pair of its blocks `(i, k)`, `(j, k)` with `i ≥ j`, the
//! block `(i, j)` that the update `L_ij −= L_ik L_jkᵀ` lands on (dropped where the factor's
//! pattern has none); the numeric step ([`IncompleteLlt::new`]) runs those updates. The
//! products of CG read the matrix's own blocks only, not the fill. The order matters for a
//! factorization without fill: on the Hessians of the `paper` shirt at trained-network outputs
//! (μ = 1), CG to 1e-8 took 23–34 iterations in this order, 31–42 in the mesh's own and 36–51
//! in a random one.

use super::{pcg_by, BlockPattern, Mat3, PcgInfo};
use std::collections::VecDeque;

/// No block of the pattern: the update is dropped.
const NONE: u32 = u32::MAX;

/// Shifts of the diagonal tried, in turn, where a pivot block is not positive definite.
const SHIFTS: [f64; 8] = [0.0, 1e-4, 1e-3, 1e-2, 3e-2, 1e-1, 3e-1, 1.0];

/// Where an off-diagonal block of the reordered matrix comes from: the pattern's vertex `i`,
/// the index `k` of its lower neighbour, and whether the block is that one transposed.
type Source = (u32, u32, bool);

/// The order, the factor's pattern and the update lists of IC(ℓ) on a pattern.
#[derive(Clone, Debug)]
pub struct IncompleteSymbolic {
    n: usize,
    /// The level of fill ℓ the factor keeps (0: the matrix's own pattern).
    level: usize,
    /// `perm[v]`: vertex `v`'s position in the factor's order.
    perm: Vec<usize>,
    /// The factor's off-diagonal blocks by column of the reordered matrix: rows
    /// `row[ptr[k]..ptr[k + 1]]` (ascending) of column `k`.
    ptr: Vec<usize>,
    row: Vec<u32>,
    /// The matrix's own off-diagonal blocks by column, in the same way (for level 0 the same
    /// columns as the factor's): the products of [`IncompleteLlt::pcg`] read only these.
    a_ptr: Vec<usize>,
    a_row: Vec<u32>,
    /// For each of the matrix's off-diagonal blocks, where it comes from in the pattern, and
    /// its index among the factor's blocks.
    source: Vec<Source>,
    a_slot: Vec<u32>,
    /// For column `k`, the targets of its pairs `(s, q)`, `q < s` (local indices), row by row:
    /// the block `(row[s], row[q])` or [`NONE`].
    target_ptr: Vec<usize>,
    target: Vec<u32>,
}

/// Rows and the source of every off-diagonal block, by column, of `p` in the order `perm`.
fn reordered_columns(p: &BlockPattern, perm: &[usize]) -> Vec<Vec<(u32, Source)>> {
    let mut cols: Vec<Vec<(u32, Source)>> = vec![Vec::new(); p.n_vertices()];
    for i in 0..p.n_vertices() {
        for (k, &j) in p.lower_neighbours(i).iter().enumerate() {
            let (a, b) = (perm[i], perm[j as usize]);
            // the stored block has the rows of j and the columns of i
            let (col, row, transposed) = if b > a { (a, b, false) } else { (b, a, true) };
            cols[col].push((row as u32, (i as u32, k as u32, transposed)));
        }
    }
    for c in &mut cols {
        c.sort_unstable_by_key(|e| e.0);
    }
    cols
}

/// The rows, by column, of the level-`level` incomplete factor of a matrix whose lower
/// off-diagonal rows of column `k` are `a_row[a_ptr[k]..a_ptr[k + 1]]` (reordered): an
/// entry's level is 0 on the matrix's pattern and `ℓ(i, k) + ℓ(j, k) + 1` (the smallest over
/// `k`) for the fill that the update of block `(i, j)` by column `k` creates; entries of level
/// at most `level` are kept.
fn fill_columns(a_ptr: &[usize], a_row: &[u32], level: usize) -> Vec<Vec<u32>> {
    let a_col = |k: usize| &a_row[a_ptr[k]..a_ptr[k + 1]];
    let n = a_ptr.len() - 1;
    if level == 0 {
        return (0..n).map(|k| a_col(k).to_vec()).collect();
    }
    let mut cols: Vec<std::collections::BTreeMap<u32, usize>> = (0..n)
        .map(|k| a_col(k).iter().map(|&r| (r, 0)).collect())
        .collect();
    for k in 0..cols.len() {
        let col: Vec<(u32, usize)> = cols[k].iter().map(|(&r, &l)| (r, l)).collect();
        for (s, &(i, li)) in col.iter().enumerate() {
            for &(j, lj) in &col[..s] {
                let l = li + lj + 1;
                if l <= level {
                    let e = cols[j as usize].entry(i).or_insert(l);
                    *e = (*e).min(l);
                }
            }
        }
    }
    cols.into_iter().map(|c| c.into_keys().collect()).collect()
}

impl IncompleteSymbolic {
    /// The order and update lists of IC(0) on `p`.
    pub fn new(p: &BlockPattern) -> Self {
        Self::with_level(p, 0)
    }

    /// The order, the level-`level` fill and the update lists of IC(ℓ) on `p`, ℓ = `level`.
    /// On the `paper` shirt's Hessians at ten trained-network outputs' equilibria, one level
    /// of fill (1.66× the blocks) halved the CG iterations to 1e-8 at μ = 1, 0.1 and 0.01.
    pub fn with_level(p: &BlockPattern, level: usize) -> Self {
        let n = p.n_vertices();
        let perm = reverse_cuthill_mckee(p);
        let cols = reordered_columns(p, &perm);
        let mut a_ptr = vec![0usize];
        let mut a_row = Vec::new();
        let mut source = Vec::new();
        for c in &cols {
            a_row.extend(c.iter().map(|e| e.0));
            source.extend(c.iter().map(|e| e.1));
            a_ptr.push(a_row.len());
        }
        let mut ptr = vec![0usize];
        let mut row = Vec::new();
        for c in fill_columns(&a_ptr, &a_row, level) {
            row.extend(c);
            ptr.push(row.len());
        }
        let mut a_slot = Vec::with_capacity(a_row.len());
        for k in 0..n {
            let fc = &row[ptr[k]..ptr[k + 1]];
            for &i in &a_row[a_ptr[k]..a_ptr[k + 1]] {
                let pos = fc
                    .binary_search(&i)
                    .expect("the factor's pattern holds the matrix's");
                a_slot.push((ptr[k] + pos) as u32);
            }
        }
        let mut target_ptr = vec![0usize];
        let mut target = Vec::new();
        for k in 0..n {
            let col = &row[ptr[k]..ptr[k + 1]];
            for (s, &i) in col.iter().enumerate() {
                for &j in &col[..s] {
                    // block (i, j), i > j: row i in column j
                    let cj = &row[ptr[j as usize]..ptr[j as usize + 1]];
                    let t = cj
                        .binary_search(&i)
                        .map_or(NONE, |pos| (ptr[j as usize] + pos) as u32);
                    target.push(t);
                }
            }
            target_ptr.push(target.len());
        }
        IncompleteSymbolic {
            n,
            level,
            perm,
            ptr,
            row,
            a_ptr,
            a_row,
            source,
            a_slot,
            target_ptr,
            target,
        }
    }

    /// The level of fill ℓ.
    pub fn level(&self) -> usize {
        self.level
    }

    /// The number of the factor's off-diagonal blocks (the matrix's lower off-diagonal blocks
    /// for level 0).
    pub fn factor_blocks(&self) -> usize {
        self.row.len()
    }
}

/// The reverse Cuthill–McKee order of the vertex graph of `p` (`perm[v]` = position of `v`):
/// breadth-first from a pseudo-peripheral vertex of every component, neighbours by ascending
/// degree, reversed.
fn reverse_cuthill_mckee(p: &BlockPattern) -> Vec<usize> {
    let n = p.n_vertices();
    let mut adj = vec![Vec::new(); n];
    for i in 0..n {
        for &j in p.lower_neighbours(i) {
            adj[i].push(j as usize);
            adj[j as usize].push(i);
        }
    }
    let mut order = Vec::with_capacity(n);
    let mut placed = vec![false; n];
    // the last vertex a breadth-first search from `s` reaches (within s's component); `stamp`
    // marks the vertices of search number `pass`, so that each search costs its component's
    // size, not n (a mesh may have many components, e.g. isolated vertices)
    let mut stamp = vec![0u32; n];
    let mut pass = 0u32;
    let mut farthest = |s: usize| {
        pass += 1;
        let mut queue = VecDeque::from([s]);
        stamp[s] = pass;
        let mut last = s;
        while let Some(u) = queue.pop_front() {
            last = u;
            for &w in &adj[u] {
                if stamp[w] != pass {
                    stamp[w] = pass;
                    queue.push_back(w);
                }
            }
        }
        last
    };
    let mut by_degree: Vec<usize> = (0..n).collect();
    by_degree.sort_by_key(|&v| (adj[v].len(), v));
    for &seed in &by_degree {
        if placed[seed] {
            continue;
        }
        let first = farthest(seed);
        let start = farthest(first);
        let mut queue = VecDeque::from([start]);
        placed[start] = true;
        while let Some(u) = queue.pop_front() {
            order.push(u);
            let mut next: Vec<usize> = adj[u].iter().copied().filter(|&w| !placed[w]).collect();
            next.sort_by_key(|&w| (adj[w].len(), w));
            for w in next {
                placed[w] = true;
                queue.push_back(w);
            }
        }
    }
    let mut perm = vec![0; n];
    for (pos, &v) in order.iter().rev().enumerate() {
        perm[v] = pos;
    }
    perm
}

/// An IC(0) factor: the diagonal blocks' Cholesky factors and the off-diagonal blocks of `L`,
/// and the relative diagonal shift it needed (`A + α diag(A)` was factored).
#[derive(Clone, Debug)]
pub struct IncompleteLlt {
    /// The inverses of the diagonal blocks' (lower) Cholesky factors.
    dinv: Vec<Mat3>,
    off: Vec<Mat3>,
    /// The matrix itself in the factor's order (diagonal blocks, and its own off-diagonal
    /// ones by column), for [`IncompleteLlt::pcg`]'s products.
    a_diag: Vec<Mat3>,
    a_off: Vec<Mat3>,
    /// The relative diagonal shift the factorization needed (0 where none).
    pub shift: f64,
    /// The level of fill of the symbolic step it was made with.
    level: usize,
}

/// Lower Cholesky factor of a symmetric 3×3 block, `None` if it is not positive definite.
fn chol3(m: &Mat3) -> Option<Mat3> {
    let l00 = m[0][0];
    if !(l00 > 0.0) {
        return None;
    }
    let l00 = l00.sqrt();
    let l10 = m[1][0] / l00;
    let l20 = m[2][0] / l00;
    let d1 = m[1][1] - l10 * l10;
    if !(d1 > 0.0) {
        return None;
    }
    let l11 = d1.sqrt();
    let l21 = (m[2][1] - l20 * l10) / l11;
    let d2 = m[2][2] - l20 * l20 - l21 * l21;
    if !(d2 > 0.0) || !d2.is_finite() {
        return None;
    }
    Some([[l00, 0.0, 0.0], [l10, l11, 0.0], [l20, l21, d2.sqrt()]])
}

/// `X = B L⁻ᵀ` (each row `x` of `X` solves `L x = b`).
fn right_solve_t(b: &Mat3, l: &Mat3) -> Mat3 {
    b.map(|r| lower_solve(l, r))
}

#[inline]
fn lower_solve(l: &Mat3, r: [f64; 3]) -> [f64; 3] {
    let x0 = r[0] / l[0][0];
    let x1 = (r[1] - l[1][0] * x0) / l[1][1];
    let x2 = (r[2] - l[2][0] * x0 - l[2][1] * x1) / l[2][2];
    [x0, x1, x2]
}

/// The inverse of a lower-triangular block (itself lower triangular).
fn lower_inverse(l: &Mat3) -> Mat3 {
    let cols = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]].map(|e| lower_solve(l, e));
    let mut m = [[0.0; 3]; 3];
    for (c, col) in cols.iter().enumerate() {
        for (r, v) in col.iter().enumerate() {
            m[r][c] = *v;
        }
    }
    m
}

/// `t −= a bᵀ`.
#[inline]
fn sub_abt(t: &mut Mat3, a: &Mat3, b: &Mat3) {
    for r in 0..3 {
        for c in 0..3 {
            t[r][c] -= a[r][0] * b[c][0] + a[r][1] * b[c][1] + a[r][2] * b[c][2];
        }
    }
}

impl IncompleteLlt {
    /// The IC(0) factor of the SPD matrix with lower-triangle `values` on `p` (whose update
    /// lists are `sym`), with the smallest of the diagonal shifts `0, 1e-4, …, 1` that keeps
    /// every pivot block positive definite; `None` where none does (or a value is not finite).
    pub fn new(p: &BlockPattern, sym: &IncompleteSymbolic, values: &[f64]) -> Option<Self> {
        let (a_diag, a_off) = blocks(p, sym, values);
        for &shift in &SHIFTS {
            let (mut diag, mut off) = (a_diag.clone(), scatter(sym, &a_off));
            for d in &mut diag {
                for (a, row) in d.iter_mut().enumerate() {
                    row[a] *= 1.0 + shift;
                }
            }
            if factor(sym, &mut diag, &mut off) {
                let dinv = diag.iter().map(lower_inverse).collect();
                return Some(IncompleteLlt {
                    dinv,
                    off,
                    a_diag,
                    a_off,
                    shift,
                    level: sym.level,
                });
            }
        }
        None
    }

    /// The level of fill of the symbolic step it was made with
    /// ([`IncompleteSymbolic::with_level`]).
    pub fn level(&self) -> usize {
        self.level
    }

    /// Replaces the matrix that [`IncompleteLlt::pcg`] solves by the one with lower-triangle
    /// `values` on `p` (the same pattern), keeping the factor: the factor of one matrix then
    /// preconditions CG on a nearby one (the Newton steps' Hessians), without a factorization.
    pub fn set_matrix(&mut self, p: &BlockPattern, sym: &IncompleteSymbolic, values: &[f64]) {
        assert!(
            sym.level == self.level && sym.row.len() == self.off.len(),
            "IncompleteLlt::set_matrix: another symbolic step"
        );
        (self.a_diag, self.a_off) = blocks(p, sym, values);
    }

    /// `out = (L Lᵀ)⁻¹ r` (in the pattern's vertex order); `work` is scratch space (resized to
    /// `r`'s length: one buffer kept across the calls of a PCG solve allocates once).
    pub fn solve(&self, sym: &IncompleteSymbolic, r: &[f64], out: &mut [f64], work: &mut Vec<f64>) {
        work.resize(r.len(), 0.0);
        let z = &mut work[..];
        for (v, &k) in sym.perm.iter().enumerate() {
            z[3 * k..3 * k + 3].copy_from_slice(&r[3 * v..3 * v + 3]);
        }
        self.solve_ordered(sym, z);
        for (v, &k) in sym.perm.iter().enumerate() {
            out[3 * v..3 * v + 3].copy_from_slice(&z[3 * k..3 * k + 3]);
        }
    }

    /// `z ← (L Lᵀ)⁻¹ z`, in the factor's order.
    fn solve_ordered(&self, sym: &IncompleteSymbolic, z: &mut [f64]) {
        for k in 0..sym.n {
            let d = &self.dinv[k];
            let zk = &z[3 * k..3 * k + 3];
            let yk = [
                d[0][0] * zk[0],
                d[1][0] * zk[0] + d[1][1] * zk[1],
                d[2][0] * zk[0] + d[2][1] * zk[1] + d[2][2] * zk[2],
            ];
            z[3 * k..3 * k + 3].copy_from_slice(&yk);
            let (lo, hi) = (sym.ptr[k], sym.ptr[k + 1]);
            for (b, &j) in self.off[lo..hi].iter().zip(&sym.row[lo..hi]) {
                let zj = &mut z[3 * j as usize..3 * j as usize + 3];
                for (a, za) in zj.iter_mut().enumerate() {
                    *za -= b[a][0] * yk[0] + b[a][1] * yk[1] + b[a][2] * yk[2];
                }
            }
        }
        for k in (0..sym.n).rev() {
            let mut s = [z[3 * k], z[3 * k + 1], z[3 * k + 2]];
            let (lo, hi) = (sym.ptr[k], sym.ptr[k + 1]);
            for (b, &j) in self.off[lo..hi].iter().zip(&sym.row[lo..hi]) {
                let zj = &z[3 * j as usize..3 * j as usize + 3];
                for (a, sa) in s.iter_mut().enumerate() {
                    *sa -= b[0][a] * zj[0] + b[1][a] * zj[1] + b[2][a] * zj[2];
                }
            }
            let d = &self.dinv[k];
            // Lₖₖ⁻ᵀ s
            let x = [
                d[0][0] * s[0] + d[1][0] * s[1] + d[2][0] * s[2],
                d[1][1] * s[1] + d[2][1] * s[2],
                d[2][2] * s[2],
            ];
            z[3 * k..3 * k + 3].copy_from_slice(&x);
        }
    }

    /// `y = A x` for the matrix this factor was made of, in the factor's order.
    fn mul_ordered(&self, sym: &IncompleteSymbolic, x: &[f64], y: &mut [f64]) {
        for (k, d) in self.a_diag.iter().enumerate() {
            let xk = &x[3 * k..3 * k + 3];
            for (a, row) in d.iter().enumerate() {
                y[3 * k + a] = row[0] * xk[0] + row[1] * xk[1] + row[2] * xk[2];
            }
        }
        for k in 0..sym.n {
            let xk = [x[3 * k], x[3 * k + 1], x[3 * k + 2]];
            let mut yk = [0.0; 3];
            let (lo, hi) = (sym.a_ptr[k], sym.a_ptr[k + 1]);
            for (b, &i) in self.a_off[lo..hi].iter().zip(&sym.a_row[lo..hi]) {
                let i = 3 * i as usize;
                let xi = [x[i], x[i + 1], x[i + 2]];
                for a in 0..3 {
                    y[i + a] += b[a][0] * xk[0] + b[a][1] * xk[1] + b[a][2] * xk[2];
                    yk[a] += b[0][a] * xi[0] + b[1][a] * xi[1] + b[2][a] * xi[2];
                }
            }
            for a in 0..3 {
                y[3 * k + a] += yk[a];
            }
        }
    }

    /// Solves `A x = b` (the matrix this factor was made of; `b` and `x` in the pattern's
    /// vertex order) by conjugate gradients preconditioned with this factor, to relative
    /// residual `tol` from `x = 0` ([`super::pcg_with`]'s iteration). The iterations run in
    /// the factor's order, on its own copy of the matrix: no reordering per iteration, and
    /// the reverse Cuthill–McKee order's locality for the products.
    pub fn pcg(
        &self,
        sym: &IncompleteSymbolic,
        b: &[f64],
        tol: f64,
        max_iter: usize,
    ) -> (Vec<f64>, PcgInfo) {
        assert_eq!(b.len(), 3 * sym.n, "IncompleteLlt::pcg: sizes");
        let mut bp = vec![0.0; b.len()];
        for (v, &k) in sym.perm.iter().enumerate() {
            bp[3 * k..3 * k + 3].copy_from_slice(&b[3 * v..3 * v + 3]);
        }
        let (xp, info) = pcg_by(
            |x, y| self.mul_ordered(sym, x, y),
            &bp,
            tol,
            max_iter,
            |r, z| {
                z.copy_from_slice(r);
                self.solve_ordered(sym, z);
            },
        );
        let mut x = vec![0.0; b.len()];
        for (v, &k) in sym.perm.iter().enumerate() {
            x[3 * v..3 * v + 3].copy_from_slice(&xp[3 * k..3 * k + 3]);
        }
        (x, info)
    }
}

/// The matrix's off-diagonal blocks `a_off` (by its own columns) in the factor's layout, zero
/// on the fill.
fn scatter(sym: &IncompleteSymbolic, a_off: &[Mat3]) -> Vec<Mat3> {
    let mut off = vec![[[0.0; 3]; 3]; sym.row.len()];
    for (b, &slot) in a_off.iter().zip(&sym.a_slot) {
        off[slot as usize] = *b;
    }
    off
}

/// The blocks of the matrix with lower-triangle `values` on `p` in the factor's order: the
/// diagonal ones and the off-diagonal ones of [`IncompleteSymbolic`]'s columns of the matrix.
fn blocks(p: &BlockPattern, sym: &IncompleteSymbolic, values: &[f64]) -> (Vec<Mat3>, Vec<Mat3>) {
    let mut diag = vec![[[0.0; 3]; 3]; sym.n];
    for (v, &k) in sym.perm.iter().enumerate() {
        diag[k] = p.diag_block(values, v);
    }
    let off = sym
        .source
        .iter()
        .map(|&(i, k, transposed)| {
            let b = p.lower_block(values, i as usize, k as usize);
            if transposed {
                [0, 1, 2].map(|r| [0, 1, 2].map(|c| b[c][r]))
            } else {
                b
            }
        })
        .collect();
    (diag, off)
}

/// Right-looking block IC(0) in place; whether every pivot block was positive definite.
fn factor(sym: &IncompleteSymbolic, diag: &mut [Mat3], off: &mut [Mat3]) -> bool {
    for k in 0..sym.n {
        let Some(lkk) = chol3(&diag[k]) else {
            return false;
        };
        diag[k] = lkk;
        let (lo, hi) = (sym.ptr[k], sym.ptr[k + 1]);
        for b in &mut off[lo..hi] {
            *b = right_solve_t(b, &lkk);
        }
        let mut t = sym.target_ptr[k];
        for s in lo..hi {
            let i = sym.row[s] as usize;
            let lik = off[s];
            for q in lo..s {
                let target = sym.target[t];
                t += 1;
                if target != NONE {
                    let ljk = off[q];
                    sub_abt(&mut off[target as usize], &lik, &ljk);
                }
            }
            sub_abt(&mut diag[i], &lik, &lik);
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    fn path_matrix() -> (BlockPattern, Vec<f64>) {
        let pairs = [[0, 1], [1, 2], [2, 3]];
        let p = BlockPattern::new(4, &pairs);
        let mut v = vec![0.0; p.nnz()];
        for i in 0..4 {
            p.add_diag(
                &mut v,
                i,
                &[[4.0, 0.5, 0.0], [0.5, 4.0, 0.2], [0.0, 0.2, 4.0]],
            );
        }
        for (k, _) in pairs.iter().enumerate() {
            p.add_pair(
                &mut v,
                k,
                &[[-1.0, 0.1, 0.0], [0.0, -1.0, 0.3], [0.2, 0.0, -1.0]],
            );
        }
        (p, v)
    }

    #[test]
    fn on_a_pattern_without_fill_ic0_is_the_exact_cholesky_factor() {
        // a path of 4 vertices (tridiagonal blocks): no fill, so IC(0) = Cholesky and one
        // preconditioner application solves the system
        let (p, v) = path_matrix();
        let sym = IncompleteSymbolic::new(&p);
        let ic = IncompleteLlt::new(&p, &sym, &v).unwrap();
        assert_eq!(ic.shift, 0.0);
        let b: Vec<f64> = (0..12).map(|k| (k as f64 * 0.7).sin()).collect();
        let mut x = vec![0.0; 12];
        ic.solve(&sym, &b, &mut x, &mut Vec::new());
        let mut ax = vec![0.0; 12];
        p.mul(&v, &x, &mut ax);
        let err = ax
            .iter()
            .zip(&b)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(err < 1e-12, "{err:e}");
    }

    /// A grid of `nx × nx` vertices with its edges and diagonals, each a stiff spring along
    /// its direction plus a weak isotropic coupling, and a small anchor: SPD, with fill.
    fn grid_matrix(nx: usize, anchor: f64) -> (BlockPattern, Vec<f64>, usize) {
        let id = |i: usize, j: usize| i * nx + j;
        let mut pairs = Vec::new();
        let mut dirs = Vec::new();
        for i in 0..nx {
            for j in 0..nx {
                for (di, dj) in [(0, 1), (1, 0), (1, 1)] {
                    if i + di < nx && j + dj < nx {
                        pairs.push([id(i, j), id(i + di, j + dj)]);
                        let n = ((di * di + dj * dj) as f64).sqrt();
                        dirs.push([di as f64 / n, dj as f64 / n, 0.0]);
                    }
                }
            }
        }
        let p = BlockPattern::new(nx * nx, &pairs);
        let mut v = vec![0.0; p.nnz()];
        for (k, d) in dirs.iter().enumerate() {
            let mut b = [[0.0; 3]; 3];
            for r in 0..3 {
                for c in 0..3 {
                    b[r][c] = 100.0 * d[r] * d[c] + if r == c { 1.0 } else { 0.0 };
                }
            }
            p.add_edge_block(&mut v, k, &b);
        }
        for i in 0..nx * nx {
            p.add_diag_scalar(&mut v, i, anchor);
        }
        (p, v, pairs.len())
    }

    /// `max |a − b| / max |a|`.
    fn max_diff_relative(a: &[f64], b: &[f64]) -> f64 {
        let d = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        d / a.iter().fold(0.0f64, |m, v| m.max(v.abs()))
    }

    #[test]
    fn on_a_mesh_pattern_ic0_takes_fewer_cg_iterations_than_block_jacobi() {
        let (p, v, _) = grid_matrix(20, 1e-2);
        let sym = IncompleteSymbolic::new(&p);
        let ic = IncompleteLlt::new(&p, &sym, &v).unwrap();
        assert_eq!(ic.shift, 0.0);
        let b: Vec<f64> = (0..v.len().min(3 * 400))
            .map(|k| (k as f64 * 0.37).sin())
            .collect();
        let (x_bj, bj) = crate::linalg::pcg(&p, &v, &b, 1e-10, 5000);
        let mut work = Vec::new();
        let (x_ic, icr) = crate::linalg::pcg_with(&p, &v, &b, 1e-10, 5000, |r, z| {
            ic.solve(&sym, r, z, &mut work)
        });
        println!(
            "block Jacobi {} iterations, IC(0) {}",
            bj.iterations, icr.iterations
        );
        assert!(bj.residual <= 1e-10 && icr.residual <= 1e-10);
        assert!(
            3 * icr.iterations < bj.iterations,
            "IC(0) {} against block Jacobi {}",
            icr.iterations,
            bj.iterations
        );
        let dx = max_diff_relative(&x_bj, &x_ic);
        assert!(dx <= 1e-7, "{dx:e}");
    }

    #[test]
    fn pcg_in_the_factors_order_takes_the_steps_of_pcg_with_the_factor_as_preconditioner() {
        // the same iteration on a reordered copy of the matrix: the same count (up to
        // round-off in the last one) and the same solution
        let (p, v, _) = grid_matrix(16, 1e-2);
        let sym = IncompleteSymbolic::new(&p);
        let ic = IncompleteLlt::new(&p, &sym, &v).unwrap();
        let b: Vec<f64> = (0..3 * 256).map(|k| (k as f64 * 0.61).cos()).collect();
        let mut work = Vec::new();
        let (x_with, with) = crate::linalg::pcg_with(&p, &v, &b, 1e-10, 5000, |r, z| {
            ic.solve(&sym, r, z, &mut work)
        });
        let (x_ord, ord) = ic.pcg(&sym, &b, 1e-10, 5000);
        println!("{} against {} iterations", ord.iterations, with.iterations);
        assert!(ord.iterations.abs_diff(with.iterations) <= 1);
        assert!(ord.residual <= 1e-10 && !ord.breakdown);
        let mut ax = vec![0.0; b.len()];
        p.mul(&v, &x_ord, &mut ax);
        let bn = b.iter().map(|x| x * x).sum::<f64>().sqrt();
        let rn = ax
            .iter()
            .zip(&b)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>()
            .sqrt();
        assert!(rn <= 1.01e-10 * bn, "true residual {:e}", rn / bn);
        let dx = max_diff_relative(&x_with, &x_ord);
        assert!(dx <= 1e-8, "{dx:e}");
    }

    #[test]
    fn a_matrix_whose_incomplete_pivots_fail_is_factored_with_a_shift_and_says_so() {
        // the diagonal lowered by 5 %: the matrix is indefinite (its anchor is small), and the
        // pivots of IC(0) fail without a shift; the preconditioner must stay definite
        let (p, mut v, _) = grid_matrix(6, 1e-2);
        for i in 0..36 {
            let d = p.diag_block(&v, i);
            let lower =
                [0, 1, 2].map(|a| [0, 1, 2].map(|b| if a == b { -0.05 * d[a][a] } else { 0.0 }));
            p.add_diag(&mut v, i, &lower);
        }
        let sym = IncompleteSymbolic::new(&p);
        let ic = IncompleteLlt::new(&p, &sym, &v).expect("a shift that works");
        let unshifted = {
            let (mut diag, off) = blocks(&p, &sym, &v);
            factor(&sym, &mut diag, &mut scatter(&sym, &off))
        };
        assert!(!unshifted, "IC(0) without a shift should fail here");
        println!("shift {}", ic.shift);
        assert!(ic.shift > 0.0);
        let r = vec![1.0; 3 * 36];
        let mut z = vec![0.0; 3 * 36];
        ic.solve(&sym, &r, &mut z, &mut Vec::new());
        assert!(z.iter().all(|v| v.is_finite()));
    }

    #[test]
    fn on_a_four_cycle_one_level_of_fill_is_the_exact_cholesky_factor_and_none_is_not() {
        // a cycle of 4 vertices: eliminating the first one (in any order) joins its two
        // neighbours, from two of the matrix's own blocks (level 1), and leaves a triangle,
        // which fills no more: IC(1) is the exact factor, IC(0) is not
        let pairs = [[0, 1], [1, 2], [2, 3], [3, 0]];
        let p = BlockPattern::new(4, &pairs);
        let mut v = vec![0.0; p.nnz()];
        for i in 0..4 {
            p.add_diag(
                &mut v,
                i,
                &[[3.0, 0.2, 0.0], [0.2, 3.0, 0.1], [0.0, 0.1, 3.0]],
            );
        }
        for k in 0..pairs.len() {
            p.add_pair(
                &mut v,
                k,
                &[[-1.0, 0.1, 0.0], [0.0, -1.0, 0.2], [0.1, 0.0, -1.0]],
            );
        }
        let b: Vec<f64> = (0..12).map(|k| (k as f64 * 0.9).cos()).collect();
        let mut err = Vec::new();
        for level in [0, 1] {
            let sym = IncompleteSymbolic::with_level(&p, level);
            let ic = IncompleteLlt::new(&p, &sym, &v).unwrap();
            assert_eq!((ic.shift, ic.level(), sym.level()), (0.0, level, level));
            let mut x = vec![0.0; 12];
            ic.solve(&sym, &b, &mut x, &mut Vec::new());
            let mut ax = vec![0.0; 12];
            p.mul(&v, &x, &mut ax);
            err.push(max_diff_relative(&b, &ax));
            println!(
                "level {level}: {} blocks, one application leaves {:.1e}",
                sym.factor_blocks(),
                err[level]
            );
        }
        assert!(err[1] < 1e-12, "IC(1) {:e}", err[1]);
        assert!(err[0] > 1e-3, "IC(0) {:e}", err[0]);
    }

    #[test]
    fn on_a_mesh_pattern_each_level_of_fill_takes_fewer_cg_iterations_to_the_same_solution() {
        let (p, v, _) = grid_matrix(24, 1e-3);
        let b: Vec<f64> = (0..3 * 576).map(|k| (k as f64 * 0.37).sin()).collect();
        let mut runs = Vec::new();
        for level in 0..3 {
            let sym = IncompleteSymbolic::with_level(&p, level);
            let ic = IncompleteLlt::new(&p, &sym, &v).unwrap();
            let (x, info) = ic.pcg(&sym, &b, 1e-10, 5000);
            println!(
                "IC({level}): {} factor blocks, {} iterations",
                sym.factor_blocks(),
                info.iterations
            );
            assert!(info.residual <= 1e-10 && !info.breakdown);
            runs.push((sym.factor_blocks(), info.iterations, x));
        }
        for w in runs.windows(2) {
            assert!(w[1].0 > w[0].0, "more fill, more blocks");
            assert!(w[1].1 < w[0].1, "{} against {} iterations", w[1].1, w[0].1);
            let dx = max_diff_relative(&w[0].2, &w[1].2);
            assert!(dx <= 1e-7, "{dx:e}");
        }
        // the product reads the matrix's own blocks only: the solution solves A, not L Lᵀ
        let mut ax = vec![0.0; b.len()];
        p.mul(&v, &runs[2].2, &mut ax);
        assert!(max_diff_relative(&b, &ax) <= 1e-8);
    }

    #[test]
    fn a_factor_kept_for_another_matrix_on_its_pattern_preconditions_cg_on_that_matrix() {
        // the factor of one grid matrix, given a stiffer anchor's matrix: CG solves the new
        // matrix (its true residual), not the old one
        let (p, v, _) = grid_matrix(16, 1e-3);
        let (_, w, _) = grid_matrix(16, 1e-1);
        let sym = IncompleteSymbolic::with_level(&p, 1);
        let mut kept = IncompleteLlt::new(&p, &sym, &v).unwrap();
        kept.set_matrix(&p, &sym, &w);
        let own = IncompleteLlt::new(&p, &sym, &w).unwrap();
        let b: Vec<f64> = (0..3 * 256).map(|k| (k as f64 * 0.61).cos()).collect();
        let (x, k) = kept.pcg(&sym, &b, 1e-10, 5000);
        let (_, o) = own.pcg(&sym, &b, 1e-10, 5000);
        println!(
            "kept factor {} iterations, own {}",
            k.iterations, o.iterations
        );
        assert!(k.residual <= 1e-10 && !k.breakdown);
        let mut ax = vec![0.0; b.len()];
        p.mul(&w, &x, &mut ax);
        assert!(max_diff_relative(&b, &ax) <= 1e-8);
        p.mul(&v, &x, &mut ax);
        assert!(
            max_diff_relative(&b, &ax) > 1e-3,
            "not the old matrix's solution"
        );
    }

    #[test]
    #[should_panic(expected = "another symbolic step")]
    fn a_kept_factor_refuses_a_symbolic_step_of_another_level() {
        let (p, v, _) = grid_matrix(4, 1e-2);
        let mut ic = IncompleteLlt::new(&p, &IncompleteSymbolic::new(&p), &v).unwrap();
        ic.set_matrix(&p, &IncompleteSymbolic::with_level(&p, 1), &v);
    }

    #[test]
    fn a_matrix_with_a_nan_has_no_incomplete_factor() {
        let (p, mut v) = path_matrix();
        v[0] = f64::NAN;
        let sym = IncompleteSymbolic::new(&p);
        assert!(IncompleteLlt::new(&p, &sym, &v).is_none());
    }

    #[test]
    fn the_reverse_cuthill_mckee_order_of_a_shuffled_path_and_a_lone_vertex_has_bandwidth_one() {
        // a path 3 – 0 – 4 – 1 – 2 and vertex 5 alone: a permutation, path neighbours adjacent
        let pairs = [[3, 0], [0, 4], [4, 1], [1, 2]];
        let p = BlockPattern::new(6, &pairs);
        let perm = reverse_cuthill_mckee(&p);
        let mut sorted = perm.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, (0..6).collect::<Vec<_>>());
        for [i, j] in pairs {
            assert_eq!(perm[i].abs_diff(perm[j]), 1, "{perm:?}");
        }
    }
}
