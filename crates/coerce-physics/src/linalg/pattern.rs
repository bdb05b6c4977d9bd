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
        BlockPattern {
            n,
            col_ptr,
            row_idx,
            diag,
            pair,
            pairs: pairs.to_vec(),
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
    pub fn mul(&self, values: &[f64], x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        for c in 0..3 * self.n {
            for k in self.col_ptr[c]..self.col_ptr[c + 1] {
                let r = self.row_idx[k];
                y[r] += values[k] * x[c];
                if r != c {
                    y[c] += values[k] * x[r];
                }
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

    /// The diagonal of the matrix.
    pub fn diagonal(&self, values: &[f64]) -> Vec<f64> {
        self.diag.iter().map(|&k| values[k]).collect()
    }
}
