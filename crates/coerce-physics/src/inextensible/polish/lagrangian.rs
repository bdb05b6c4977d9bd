//! The augmented Lagrangian of the equality-constrained problem on the active set, its
//! gradient, and its Newton matrix on the active edges' pattern.

use super::super::layer::InextensibilityLayer;
use super::ActivePattern;
use crate::linalg::{max_abs, Llt, Mat3};
use crate::Result;

/// The gradient of the augmented Lagrangian at a point.
pub(crate) struct AlGradient {
    /// `P (x − x̂) + Σ_A (λ_e + ρ c_e) ∇c_e`.
    pub g: Vec<f64>,
    /// The constraint values `c_e = ‖x_i − x_j‖ − l_e^max` of the active edges.
    pub c: Vec<f64>,
    /// `max |P (x − x̂)|`, the scale of the stationarity test.
    pub pmax: f64,
}

impl InextensibilityLayer {
    /// The pattern of the active edges `active`, with its symbolic analysis: supernodal from
    /// [`super::super::PolishParams::supernodal_threshold`] on.
    pub(crate) fn active_pattern(&self, active: &[(usize, f64)]) -> Result<ActivePattern> {
        let edges: Vec<usize> = active.iter().map(|a| a.0).collect();
        let threshold = self.params.polish.supernodal_threshold;
        let t = std::time::Instant::now();
        let ap = ActivePattern::new(self.n, &self.edges, &edges, threshold);
        if let Ok(a) = &ap {
            tracing::debug!(
                "active pattern of {} edges: {:.2} ms, L {} nonzeros, {:.0} M flops",
                edges.len(),
                t.elapsed().as_secs_f64() * 1e3,
                a.symbolic.l_nnz(),
                a.symbolic.factor_flops() / 1e6
            );
        }
        ap
    }

    /// Factors `P + Σ_A (w_e ∇²c_e + ρ ∇c_e∇c_eᵀ)` at `x`, with `w_e = max(λ_e + ρ c_e, 0)`
    /// (the augmented Lagrangian's Hessian), on the pattern `ap` (which holds every edge of
    /// `active`).
    pub(crate) fn factor_active(
        &self,
        x: &[f64],
        active: &[(usize, f64)],
        rho: f64,
        ap: &ActivePattern,
    ) -> Result<Llt> {
        ap.symbolic
            .factor(&self.assemble_active(x, active, rho, ap, |lam, c| (lam + rho * c).max(0.0)))
    }

    /// The values of `P + Σ_A (w_e ∇²c_e + ρ ∇c_e∇c_eᵀ)` at `x` on the pattern `ap`, with
    /// `w_e = weight(λ_e, c_e)` and `∇²c_e = (I − n_e n_eᵀ) / l_e` on the edge's
    /// blocks.
    pub(crate) fn assemble_active(
        &self,
        x: &[f64],
        active: &[(usize, f64)],
        rho: f64,
        ap: &ActivePattern,
        weight: impl Fn(f64, f64) -> f64,
    ) -> Vec<f64> {
        let mut vals = vec![0.0; ap.pattern.nnz()];
        for i in 0..self.n {
            ap.pattern.add_diag_scalar(&mut vals, i, self.k[i]);
        }
        for &(e, lam) in active {
            let (nv, l) = self.edge_dir(x, e);
            let c = l - self.lmax[e];
            let w = weight(lam, c) / l;
            let mut b: Mat3 = [[0.0; 3]; 3];
            for a in 0..3 {
                for bb in 0..3 {
                    let id = if a == bb { 1.0 } else { 0.0 };
                    b[a][bb] = w * (id - nv[a] * nv[bb]) + rho * nv[a] * nv[bb];
                }
            }
            ap.pattern.add_edge_block(&mut vals, ap.block_of[e], &b);
        }
        vals
    }

    /// Gradient of the augmented Lagrangian, and the constraint values.
    pub(crate) fn al_gradient(
        &self,
        xh: &[f64],
        x: &[f64],
        active: &[(usize, f64)],
        rho: f64,
    ) -> AlGradient {
        let mut g: Vec<f64> = (0..3 * self.n)
            .map(|k| self.k[k / 3] * (x[k] - xh[k]))
            .collect();
        let pmax = max_abs(&g);
        let mut cs = Vec::with_capacity(active.len());
        for &(e, lam) in active {
            let [i, j] = self.edges[e];
            let (nv, l) = self.edge_dir(x, e);
            let c = l - self.lmax[e];
            cs.push(c);
            let f = lam + rho * c;
            for a in 0..3 {
                g[3 * i + a] += f * nv[a];
                g[3 * j + a] -= f * nv[a];
            }
        }
        AlGradient { g, c: cs, pmax }
    }

    /// The augmented Lagrangian `Φ(x) = ½ (x − x̂)ᵀP(x − x̂) + Σ_A (λ_e c_e + ρ/2 c_e²)`.
    pub(crate) fn al_value(&self, xh: &[f64], x: &[f64], active: &[(usize, f64)], rho: f64) -> f64 {
        let mut v: f64 = (0..3 * self.n)
            .map(|k| 0.5 * self.k[k / 3] * (x[k] - xh[k]).powi(2))
            .sum();
        for &(e, lam) in active {
            let c = self.edge_dir(x, e).1 - self.lmax[e];
            v += lam * c + 0.5 * rho * c * c;
        }
        v
    }

    /// Stationarity of the plain Lagrangian at `x` with the multipliers of `active`:
    /// `‖P (x − x̂) + Σ λ_e ∇c_e‖∞ / (1 + ‖P(x − x̂)‖∞)`.
    pub(crate) fn stationarity(&self, xh: &[f64], x: &[f64], active: &[(usize, f64)]) -> f64 {
        let gr = self.al_gradient(xh, x, active, 0.0);
        max_abs(&gr.g) / (1.0 + gr.pmax)
    }
}
