//! The lower-triangular CSC pattern of a symmetric matrix made of 3×3 blocks, one per vertex
//! and one per coupled vertex pair, with O(1) block addressing for assembly.

/// A 3×3 block, row major.
pub type Mat3 = [[f64; 3]; 3];

/// Pattern of a symmetric `3n × 3n` matrix with diagonal blocks and the off-diagonal blocks of
/// the given vertex pairs. Values live in a separate `Vec<f64>` of length [`BlockPattern::nnz`]
/// (the lower triangle, column major), so one pattern serves many matrices.
#[derive(Clone, Debug)]
pub struct BlockPattern {
    n: usize,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    /// `diag[3i + a]`: index of entry `(3i + a, 3i + a)`; entry `(3i + b, 3i + a)`, `b ≥ a`,
    /// is at `diag[3i + a] + b − a`.
    diag: Vec<usize>,
    /// For every pair `p = (i, j)` with `i < j`, `pair[p][a]` is the index of entry
    /// `(3j, 3i + a)`; entry `(3j + b, 3i + a)` is at `pair[p][a] + b`.
    pair: Vec<[usize; 3]>,
    pairs: Vec<[usize; 2]>,
    /// The lower neighbours `j > i` of every vertex `i`, `nbr[nbr_ptr[i]..nbr_ptr[i + 1]]`, in
    /// storage order: [`BlockPattern::mul`] reads these instead of the scalar row indices.
    nbr: Vec<u32>,
    nbr_ptr: Vec<usize>,
}

impl BlockPattern {
    /// Builds the pattern over `n` vertices for the given pairs (any order, duplicates and
    /// self-pairs allowed; each pair `(i, j)` keeps its position for [`BlockPattern::add_pair`]).
    pub fn new(n: usize, pairs: &[[usize; 2]]) -> Self {
        let mut nbr: Vec<Vec<usize>> = vec![Vec::new(); n];
        for &[i, j] in pairs {
            if i != j {
                nbr[i.min(j)].push(i.max(j));
            }
        }
        for l in &mut nbr {
            l.sort_unstable();
            l.dedup();
        }
        let mut col_ptr = Vec::with_capacity(3 * n + 1);
        let mut row_idx = Vec::new();
        let mut diag = Vec::with_capacity(3 * n);
        col_ptr.push(0);
        for i in 0..n {
            for a in 0..3 {
                diag.push(row_idx.len());
                for b in a..3 {
                    row_idx.push(3 * i + b);
                }
                for &j in &nbr[i] {
                    for b in 0..3 {
                        row_idx.push(3 * j + b);
                    }
                }
                col_ptr.push(row_idx.len());
            }
        }
        let pair = pairs
            .iter()
            .map(|&[i, j]| {
                let (lo, hi) = (i.min(j), i.max(j));
                if lo == hi {
                    return [usize::MAX; 3];
                }
                let k = nbr[lo].binary_search(&hi).expect("pair in pattern");
                [0, 1, 2].map(|a| col_ptr[3 * lo + a] + (3 - a) + 3 * k)
            })
            .collect();
        let mut nbr_ptr = Vec::with_capacity(n + 1);
        nbr_ptr.push(0);
        let mut flat = Vec::new();
        for l in &nbr {
            // vertex counts fit in u32: 2³² vertices would need 96 GiB for their positions alone
            flat.extend(l.iter().map(|&j| j as u32));
            nbr_ptr.push(flat.len());
        }
        BlockPattern {
            n,
            col_ptr,
            row_idx,
            diag,
            pair,
            pairs: pairs.to_vec(),
            nbr: flat,
            nbr_ptr,
        }
    }

    /// Number of vertices (the matrix is `3n × 3n`).
    pub fn n_vertices(&self) -> usize {
        self.n
    }
    /// Number of stored (lower-triangle) entries.
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }
    /// Column pointers of the lower triangle.
    pub fn col_ptr(&self) -> &[usize] {
        &self.col_ptr
    }
    /// Row indices of the lower triangle.
    pub fn row_idx(&self) -> &[usize] {
        &self.row_idx
    }

    /// Adds the symmetric block `h` (only its lower triangle is read) to diagonal block `i`.
    #[inline]
    pub fn add_diag(&self, values: &mut [f64], i: usize, h: &Mat3) {
        for a in 0..3 {
            let base = self.diag[3 * i + a] - a;
            for (b, row) in h.iter().enumerate().skip(a) {
                values[base + b] += row[a];
            }
        }
    }

    /// Adds `s` to the three diagonal entries of vertex `i`.
    #[inline]
    pub fn add_diag_scalar(&self, values: &mut [f64], i: usize, s: f64) {
        for a in 0..3 {
            values[self.diag[3 * i + a]] += s;
        }
    }

    /// Adds block `h` = ∂²/∂x_i∂x_j (rows of vertex `i`, columns of vertex `j`) of pair number
    /// `p` (as given to [`BlockPattern::new`]), and implicitly its transpose.
    #[inline]
    pub fn add_pair(&self, values: &mut [f64], p: usize, h: &Mat3) {
        let [i, j] = self.pairs[p];
        let base = self.pair[p];
        if i < j {
            // stored entry (3j + b, 3i + a) = H_ji[b][a] = H_ij[a][b]
            for a in 0..3 {
                for b in 0..3 {
                    values[base[a] + b] += h[a][b];
                }
            }
        } else {
            for a in 0..3 {
                for b in 0..3 {
                    values[base[a] + b] += h[b][a];
                }
            }
        }
    }

    /// Adds `c·I` to the off-diagonal block of pair `p` (and implicitly its transpose): what
    /// [`BlockPattern::add_pair`] does with `c·I`, without adding the six zeros.
    #[inline]
    pub fn add_pair_scalar(&self, values: &mut [f64], p: usize, c: f64) {
        let base = self.pair[p];
        for a in 0..3 {
            values[base[a] + a] += c;
        }
    }

    /// Adds the four blocks of a spring-like term between `i` and `j` (pair `p`):
    /// `+k` on both diagonals and `−k` off the diagonal.
    #[inline]
    pub fn add_edge_block(&self, values: &mut [f64], p: usize, k: &Mat3) {
        let [i, j] = self.pairs[p];
        self.add_diag(values, i, k);
        self.add_diag(values, j, k);
        let neg = k.map(|r| r.map(|v| -v));
        self.add_pair(values, p, &neg);
    }

    /// `y = A x` for the symmetric matrix with the given lower-triangle values.
    ///
    /// Works block by block: the three columns of vertex `i` share their rows, so each stored
    /// 3×3 block `B` (rows of `j > i`, columns of `i`) is read once and applied both ways,
    /// `y_j += B x_i` and `y_i += Bᵀ x_j`. (The scalar loop over entries that this replaced,
    /// kept in the tests as a reference, took about 2.5× as long: it was a fifth of the
    /// quasistatic benchmark's profile.)
    pub fn mul(&self, values: &[f64], x: &[f64], y: &mut [f64]) {
        let n = self.n;
        assert!(
            values.len() == self.nnz() && x.len() == 3 * n && y.len() == 3 * n,
            "BlockPattern::mul: sizes"
        );
        y.fill(0.0);
        for i in 0..n {
            let [c0, c1, c2] = [0, 1, 2].map(|a| self.col_ptr[3 * i + a]);
            let xi = [x[3 * i], x[3 * i + 1], x[3 * i + 2]];
            // the diagonal block's lower triangle: column a holds rows a..3
            let (d00, d10, d20) = (values[c0], values[c0 + 1], values[c0 + 2]);
            let (d11, d21, d22) = (values[c1], values[c1 + 1], values[c2]);
            let mut yi = [
                d00 * xi[0] + d10 * xi[1] + d20 * xi[2],
                d10 * xi[0] + d11 * xi[1] + d21 * xi[2],
                d20 * xi[0] + d21 * xi[1] + d22 * xi[2],
            ];
            // neighbour block k of column a starts at col_ptr[3i + a] + (3 − a) + 3k
            let rows = &self.nbr[self.nbr_ptr[i]..self.nbr_ptr[i + 1]];
            let (v0, v1, v2) = (
                &values[c0 + 3..c1],
                &values[c1 + 2..c2],
                &values[c2 + 1..self.col_ptr[3 * i + 3]],
            );
            for (k, &j) in rows.iter().enumerate() {
                let j = j as usize;
                // B[b][a] = entry (3j + b, 3i + a)
                let (b0, b1, b2) = (
                    &v0[3 * k..3 * k + 3],
                    &v1[3 * k..3 * k + 3],
                    &v2[3 * k..3 * k + 3],
                );
                let yj = &mut y[3 * j..3 * j + 3];
                let xj = &x[3 * j..3 * j + 3];
                for b in 0..3 {
                    yj[b] += b0[b] * xi[0] + b1[b] * xi[1] + b2[b] * xi[2];
                }
                yi[0] += b0[0] * xj[0] + b0[1] * xj[1] + b0[2] * xj[2];
                yi[1] += b1[0] * xj[0] + b1[1] * xj[1] + b1[2] * xj[2];
                yi[2] += b2[0] * xj[0] + b2[1] * xj[1] + b2[2] * xj[2];
            }
            for a in 0..3 {
                y[3 * i + a] += yi[a];
            }
        }
    }

    /// The 3×3 diagonal block of vertex `i`.
    pub fn diag_block(&self, values: &[f64], i: usize) -> Mat3 {
        let mut m = [[0.0; 3]; 3];
        for a in 0..3 {
            let base = self.diag[3 * i + a] - a;
            for b in a..3 {
                m[b][a] = values[base + b];
                m[a][b] = values[base + b];
            }
        }
        m
    }

    /// The lower neighbours `j > i` of vertex `i` (ascending): the off-diagonal blocks stored
    /// in the columns of `i`.
    pub fn lower_neighbours(&self, i: usize) -> &[u32] {
        &self.nbr[self.nbr_ptr[i]..self.nbr_ptr[i + 1]]
    }

    /// The off-diagonal block of vertex `i`'s `k`-th lower neighbour `j`: entry `[b][a]` is
    /// the matrix entry `(3j + b, 3i + a)`.
    pub fn lower_block(&self, values: &[f64], i: usize, k: usize) -> Mat3 {
        let mut m = [[0.0; 3]; 3];
        for a in 0..3 {
            let base = self.col_ptr[3 * i + a] + (3 - a) + 3 * k;
            for (b, row) in m.iter_mut().enumerate() {
                row[a] = values[base + b];
            }
        }
        m
    }

    /// The diagonal of the matrix.
    pub fn diagonal(&self, values: &[f64]) -> Vec<f64> {
        self.diag.iter().map(|&k| values[k]).collect()
    }
}

/// A coarser pattern that keeps some of a [`BlockPattern`]'s pairs and lumps the others onto
/// the diagonal: the off-diagonal block `C` of a dropped pair `(i, j)` is removed and
/// `‖C‖_F · I` is added to both diagonal blocks. Since `‖C‖_F ≥ ‖C‖₂`, the result majorizes
/// the original matrix (`A_lumped − A` is positive semi-definite), so it stays SPD and a
/// Newton step taken with it is a descent step that does not overshoot along the dropped
/// couplings.
#[derive(Clone, Debug)]
pub struct LumpedPattern {
    /// The kept pattern.
    pub pattern: BlockPattern,
    /// For every entry of the kept pattern, its index in the full pattern.
    source: Vec<usize>,
    /// For every dropped pair: its vertices and the full-pattern index of each of the three
    /// columns of its block (`(3j + b, 3i + a)` at `cols[a] + b`).
    dropped: Vec<([usize; 2], [usize; 3])>,
}

impl LumpedPattern {
    /// Keeps the pairs `p` of `full` with `keep(p)` (indices as given to
    /// [`BlockPattern::new`]).
    pub fn new(full: &BlockPattern, keep: impl Fn(usize) -> bool) -> Self {
        let kept: Vec<[usize; 2]> = (0..full.pairs.len())
            .filter(|&p| keep(p))
            .map(|p| full.pairs[p])
            .collect();
        let pattern = BlockPattern::new(full.n, &kept);
        let mut source = vec![usize::MAX; pattern.nnz()];
        for c in 0..3 * full.n {
            let (a0, a1) = (pattern.col_ptr[c], pattern.col_ptr[c + 1]);
            let rows = &full.row_idx[full.col_ptr[c]..full.col_ptr[c + 1]];
            for k in a0..a1 {
                let r = pattern.row_idx[k];
                let off = rows
                    .binary_search(&r)
                    .expect("kept entry in the full pattern");
                source[k] = full.col_ptr[c] + off;
            }
        }
        // a pair kept under another index (duplicate pairs) is not dropped
        let kept_set: std::collections::HashSet<[usize; 2]> =
            kept.iter().map(|&[i, j]| [i.min(j), i.max(j)]).collect();
        let mut seen = std::collections::HashSet::new();
        let mut dropped = Vec::new();
        for p in (0..full.pairs.len()).filter(|&p| !keep(p)) {
            let [i, j] = full.pairs[p];
            let key = [i.min(j), i.max(j)];
            if i == j || kept_set.contains(&key) || !seen.insert(key) {
                continue;
            }
            dropped.push((key, full.pair[p]));
        }
        LumpedPattern {
            pattern,
            source,
            dropped,
        }
    }

    /// The lumped values (in [`LumpedPattern::pattern`]'s layout) of a matrix with the full
    /// pattern's `values`.
    pub fn lump(&self, values: &[f64]) -> Vec<f64> {
        let mut out: Vec<f64> = self.source.iter().map(|&k| values[k]).collect();
        for &([i, j], cols) in &self.dropped {
            let f = cols
                .iter()
                .flat_map(|&c| (0..3).map(move |b| values[c + b].powi(2)))
                .sum::<f64>()
                .sqrt();
            self.pattern.add_diag_scalar(&mut out, i, f);
            self.pattern.add_diag_scalar(&mut out, j, f);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The scalar product `y = A x` over the stored entries (what `mul` did before it worked
    /// by blocks).
    fn mul_by_entries(p: &BlockPattern, values: &[f64], x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; x.len()];
        for c in 0..x.len() {
            for k in p.col_ptr[c]..p.col_ptr[c + 1] {
                let r = p.row_idx[k];
                y[r] += values[k] * x[c];
                if r != c {
                    y[c] += values[k] * x[r];
                }
            }
        }
        y
    }

    /// The simulator's data sets stay bit-identical only if this holds exactly.
    #[test]
    fn scalar_pair_adds_exactly_what_the_scalar_block_adds() {
        let pairs = [[0, 1], [2, 1], [1, 3]];
        let p = BlockPattern::new(4, &pairs);
        let start: Vec<f64> = (0..p.nnz()).map(|k| (k as f64 * 0.37).sin()).collect();
        for (q, c) in [(0, 0.3), (1, -1.7e-3), (2, 1e5)] {
            let (mut a, mut b) = (start.clone(), start.clone());
            p.add_pair(&mut a, q, &[[c, 0.0, 0.0], [0.0, c, 0.0], [0.0, 0.0, c]]);
            p.add_pair_scalar(&mut b, q, c);
            assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
            assert_ne!(a, start);
        }
    }

    #[test]
    fn block_product_matches_the_product_over_entries() {
        // 7 vertices, pairs in both orientations, a duplicate, a self pair, vertex 6 isolated
        let pairs = [
            [0, 1],
            [2, 1],
            [1, 3],
            [4, 0],
            [3, 4],
            [2, 5],
            [1, 2],
            [5, 5],
            [0, 5],
        ];
        let p = BlockPattern::new(7, &pairs);
        let mut seed = 0.61f64;
        let mut rnd = || {
            seed = (seed * 991.0 + 0.217).fract();
            2.0 * seed - 1.0
        };
        let vals: Vec<f64> = (0..p.nnz()).map(|_| rnd()).collect();
        for _ in 0..5 {
            let x: Vec<f64> = (0..21).map(|_| rnd()).collect();
            let mut y = vec![f64::NAN; 21];
            p.mul(&vals, &x, &mut y);
            let r = mul_by_entries(&p, &vals, &x);
            for k in 0..21 {
                assert!(
                    (y[k] - r[k]).abs() <= 1e-14 * (1.0 + r[k].abs()),
                    "{k}: {} vs {}",
                    y[k],
                    r[k]
                );
            }
        }
    }

    #[test]
    fn lumping_majorizes_any_symmetric_matrix() {
        // 4 vertices, pairs 01 12 23 and 02 13 (the last two dropped)
        let pairs = [[0, 1], [1, 2], [2, 3], [0, 2], [3, 1]];
        let full = BlockPattern::new(4, &pairs);
        let lp = LumpedPattern::new(&full, |p| p < 3);
        assert_eq!(lp.pattern.nnz() + 2 * 9, full.nnz());
        let mut seed = 0.37f64;
        let mut rnd = || {
            seed = (seed * 997.0 + 0.123).fract();
            2.0 * seed - 1.0
        };
        let vals: Vec<f64> = (0..full.nnz()).map(|_| rnd()).collect();
        let lumped = lp.lump(&vals);
        for _ in 0..50 {
            let v: Vec<f64> = (0..12).map(|_| rnd()).collect();
            let (mut a, mut b) = (vec![0.0; 12], vec![0.0; 12]);
            full.mul(&vals, &v, &mut a);
            lp.pattern.mul(&lumped, &v, &mut b);
            let q: f64 = v
                .iter()
                .zip(b.iter().zip(&a))
                .map(|(x, (p, q))| x * (p - q))
                .sum();
            assert!(q >= -1e-12, "vᵀ(Ã − A)v = {q}");
        }
        // the kept couplings are copied exactly
        let v: Vec<f64> = (0..12).map(|k| if k < 3 { 1.0 } else { 0.0 }).collect();
        let (mut a, mut b) = (vec![0.0; 12], vec![0.0; 12]);
        full.mul(&vals, &v, &mut a);
        lp.pattern.mul(&lumped, &v, &mut b);
        for k in 3..6 {
            assert_eq!(a[k], b[k]);
        }
    }
}
