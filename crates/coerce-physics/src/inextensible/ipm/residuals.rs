//! The residuals of one interior-point iterate.

use super::super::cone::V4;
use super::super::layer::InextensibilityLayer;
use super::Tolerances;
use crate::linalg::{edge_vector, max_abs};

/// The residuals of an iterate `(x, s, z)`.
pub(crate) struct Residuals {
    /// Dual residual `P (x − x̂) + Aᵀ z`.
    pub rx: Vec<f64>,
    /// Primal residual `s − b + A x` per cone.
    pub rz: Vec<V4>,
    /// `max |r_z|`.
    pub pres: f64,
    /// `max |r_x| / (1 + max |P (x − x̂)|)`.
    pub dres: f64,
    /// Mean complementarity `sᵀz / m`.
    pub mu: f64,
}

impl Residuals {
    /// Whether every figure is finite.
    pub fn is_finite(&self) -> bool {
        self.pres.is_finite() && self.dres.is_finite() && self.mu.is_finite()
    }

    /// `max(primal, dual, gap)`.
    pub fn merit(&self) -> f64 {
        self.pres.max(self.dres).max(self.mu)
    }

    /// Whether the iterate meets the tolerances (the dual residual is only bounded loosely:
    /// the active-set polish restores stationarity exactly).
    pub fn converged(&self, tol: &Tolerances, dual_ratio: f64) -> bool {
        self.pres <= tol.primal && self.dres <= dual_ratio * tol.primal && self.mu <= tol.gap
    }
}

impl InextensibilityLayer {
    /// The residuals of `(x, s, z)` for the scaled prediction `xh`.
    pub(crate) fn residuals(&self, xh: &[f64], x: &[f64], s: &[V4], z: &[V4]) -> Residuals {
        let n = self.n;
        let mut rx = vec![0.0; 3 * n];
        let mut px_max: f64 = 0.0;
        for i in 0..n {
            for a in 0..3 {
                let v = self.k[i] * (x[3 * i + a] - xh[3 * i + a]);
                rx[3 * i + a] = v;
                px_max = px_max.max(v.abs());
            }
        }
        let mut rz = vec![[0.0; 4]; self.edges.len()];
        let mut gap = 0.0;
        for (e, &[i, j]) in self.edges.iter().enumerate() {
            let ze = &z[e];
            for a in 0..3 {
                // (Aᵀ z)_i = −z₁, (Aᵀ z)_j = +z₁
                rx[3 * i + a] -= ze[1 + a];
                rx[3 * j + a] += ze[1 + a];
            }
            let se = &s[e];
            let d = edge_vector(x, i, j);
            rz[e] = [
                se[0] - self.lmax[e],
                se[1] - d[0],
                se[2] - d[1],
                se[3] - d[2],
            ];
            gap += se[0] * ze[0] + se[1] * ze[1] + se[2] * ze[2] + se[3] * ze[3];
        }
        let pres = max_abs(rz.iter().flatten());
        let dres = max_abs(&rx) / (1.0 + px_max);
        Residuals {
            rx,
            rz,
            pres,
            dres,
            mu: gap / self.edges.len() as f64,
        }
    }
}
