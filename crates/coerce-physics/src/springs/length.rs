//! A length spring `E = ½ k (l − l̄)²` between two vertices.
//!
//! With `n = (x_i − x_j)/l`, the gradient is `∂E/∂x_i = k (l − l̄) n = −∂E/∂x_j` and the
//! 3×3 Hessian block is `K = k [n nᵀ + (1 − l̄/l)(I − n nᵀ)]` (`+K` on both diagonal blocks,
//! `−K` off the diagonal). Under compression (`l < l̄`) the transverse term is negative; the
//! definiteness fix (Teran et al. 2005) clamps `1 − l̄/l` at zero so that every spring block
//! is positive semi-definite.

use super::Curvature;
use crate::linalg::{edge_vector, Mat3};

/// A spring between vertices `i` and `j`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LengthSpring {
    /// First vertex.
    pub i: usize,
    /// Second vertex.
    pub j: usize,
    /// Rest length l̄.
    pub rest: f64,
    /// Stiffness k.
    pub k: f64,
}

impl LengthSpring {
    /// Current vector `x_i − x_j` and length.
    #[inline]
    pub fn geometry(&self, x: &[f64]) -> ([f64; 3], f64) {
        let d = edge_vector(x, self.i, self.j);
        (d, (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt())
    }

    /// Energy.
    #[inline]
    pub fn energy(&self, x: &[f64]) -> f64 {
        let l = self.geometry(x).1;
        0.5 * self.k * (l - self.rest).powi(2)
    }

    /// Adds the gradient to `g`. At zero length the direction is undefined and the
    /// (sub)gradient zero is used.
    #[inline]
    pub fn add_gradient(&self, x: &[f64], g: &mut [f64]) {
        let (d, l) = self.geometry(x);
        if l <= 1e-14 * self.rest {
            return;
        }
        let f = self.k * (l - self.rest) / l;
        for a in 0..3 {
            g[3 * self.i + a] += f * d[a];
            g[3 * self.j + a] -= f * d[a];
        }
    }

    /// The 3×3 block `K`, exact or definiteness-fixed.
    #[inline]
    pub fn hessian_block(&self, x: &[f64], curvature: Curvature) -> Mat3 {
        let (d, l) = self.geometry(x);
        if l <= 1e-14 * self.rest {
            // degenerate: an isotropic stiffness keeps the Newton matrix definite
            let s = self.k / 3.0;
            return [[s, 0.0, 0.0], [0.0, s, 0.0], [0.0, 0.0, s]];
        }
        let n = d.map(|v| v / l);
        let mut t = 1.0 - self.rest / l;
        if curvature == Curvature::DefinitenessFix {
            t = t.max(0.0);
        }
        let mut m = [[0.0; 3]; 3];
        for a in 0..3 {
            for b in 0..3 {
                let id = if a == b { 1.0 } else { 0.0 };
                m[a][b] = self.k * (n[a] * n[b] + t * (id - n[a] * n[b]));
            }
        }
        m
    }
}
