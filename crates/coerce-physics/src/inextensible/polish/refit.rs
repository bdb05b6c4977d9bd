//! The non-negative least-squares refit of a polish's multipliers, and the products with the
//! constraint Jacobian `C` it (and the backward pass) needs.

use super::super::layer::InextensibilityLayer;
use super::Polished;
use crate::linalg::max_abs;

/// CGLS stops at `‖Cᵀδ + r₀‖∞ ≤ CGLS_TOLERANCE (1 + ‖P(x − x̂)‖∞)`.
const CGLS_TOLERANCE: f64 = 1e-13;
/// A CGLS iteration that takes this fraction off the best residual counts as progress.
const CGLS_PROGRESS: f64 = 0.9;

impl InextensibilityLayer {
    /// The unit directions of the active edges at `x`.
    pub(crate) fn active_dirs(&self, x: &[f64], active: &[(usize, f64)]) -> Vec<[f64; 3]> {
        active.iter().map(|&(e, _)| self.edge_dir(x, e).0).collect()
    }

    /// Refits the multipliers of a polish whose constraints hold but whose stationarity does
    /// not, keeping them non-negative: where the active constraints are dependent (most edges
    /// of a region active, Fig. 11 at scale) they are not unique, the augmented Lagrangian
    /// converges to them slowly, and the least-squares fit may pick negative ones where
    /// non-negative ones exist. Each pass fits `min ‖Cᵀλ + P(x − x̂)‖` over the free
    /// multipliers by CGLS (from the current ones: the minimum-norm correction), then fixes
    /// the negative ones at zero; up to [`super::super::PolishParams::refit_passes`] passes.
    /// The multipliers are replaced when the result is non-negative and more stationary.
    /// Returns the stationarity.
    pub(crate) fn refit_multipliers(&self, xh: &[f64], p: &mut Polished) -> f64 {
        let dirs = self.active_dirs(&p.x, &p.active);
        let mut lam: Vec<f64> = p.active.iter().map(|a| a.1.max(0.0)).collect();
        let mut free = vec![true; lam.len()];
        let mut stat = f64::INFINITY;
        for _ in 0..self.params.polish.refit_passes {
            let trial: Vec<(usize, f64)> =
                p.active.iter().zip(&lam).map(|(a, &l)| (a.0, l)).collect();
            let gr = self.al_gradient(xh, &p.x, &trial, 0.0);
            let tol = CGLS_TOLERANCE * (1.0 + gr.pmax);
            let (delta, res) = self.cgls(&p.active, &dirs, &free, &gr.g, tol);
            for (l, d) in lam.iter_mut().zip(&delta) {
                *l += d;
            }
            stat = res / (1.0 + gr.pmax);
            let mut negative = false;
            for (l, f) in lam.iter_mut().zip(free.iter_mut()) {
                if *l < 0.0 {
                    *l = 0.0;
                    *f = false;
                    negative = true;
                }
            }
            if !negative {
                break;
            }
            stat = f64::INFINITY; // clipped: not the fitted residual any more
        }
        if stat < p.stationarity {
            for ((_, l), v) in p.active.iter_mut().zip(&lam) {
                *l = *v;
            }
            p.stationarity = stat;
        }
        p.stationarity
    }

    /// `out += s · Cᵀv`: each active edge's `v_k` along its direction `dirs[k]`, on its two
    /// ends with opposite signs.
    pub(crate) fn add_ct(
        &self,
        active: &[(usize, f64)],
        dirs: &[[f64; 3]],
        v: &[f64],
        s: f64,
        out: &mut [f64],
    ) {
        for (k, &(e, _)) in active.iter().enumerate() {
            let [i, j] = self.edges[e];
            let f = s * v[k];
            for a in 0..3 {
                out[3 * i + a] += f * dirs[k][a];
                out[3 * j + a] -= f * dirs[k][a];
            }
        }
    }

    /// `C u`: each active edge's rate of stretch `dirs[k] · (u_i − u_j)`.
    pub(crate) fn c_apply(
        &self,
        active: &[(usize, f64)],
        dirs: &[[f64; 3]],
        u: &[f64],
    ) -> Vec<f64> {
        active
            .iter()
            .enumerate()
            .map(|(k, &(e, _))| {
                let [i, j] = self.edges[e];
                (0..3)
                    .map(|a| dirs[k][a] * (u[3 * i + a] - u[3 * j + a]))
                    .sum()
            })
            .collect()
    }

    /// CGLS for `min ‖Cᵀδ + r0‖` over the multipliers marked `free` (the others stay zero),
    /// from δ = 0, until `‖Cᵀδ + r0‖∞ ≤ tol`, [`super::super::PolishParams::cgls_stall`]
    /// iterations without a tenth off the best residual, or
    /// [`super::super::PolishParams::cgls_max_iterations`]. Returns the best δ seen and its
    /// residual (∞-norm).
    fn cgls(
        &self,
        active: &[(usize, f64)],
        dirs: &[[f64; 3]],
        free: &[bool],
        r0: &[f64],
        tol: f64,
    ) -> (Vec<f64>, f64) {
        let p = &self.params.polish;
        let ct = |v: &[f64]| {
            let mut out = vec![0.0; 3 * self.n];
            self.add_ct(active, dirs, v, 1.0, &mut out);
            out
        };
        // C restricted to the free multipliers
        let c = |u: &[f64]| -> Vec<f64> {
            let mut cu = self.c_apply(active, dirs, u);
            for (v, &f) in cu.iter_mut().zip(free) {
                if !f {
                    *v = 0.0;
                }
            }
            cu
        };
        let mut delta = vec![0.0; active.len()];
        let mut r: Vec<f64> = r0.iter().map(|v| -v).collect();
        let mut sv = c(&r);
        let mut q = sv.clone();
        let mut gamma: f64 = sv.iter().map(|v| v * v).sum();
        let (mut best, mut best_delta) = (max_abs(r0), delta.clone());
        let mut since_best = 0;
        for it in 0..p.cgls_max_iterations {
            // converged, or no tenth off the best residual for a while (the floor, or a
            // residual that Cᵀ's range cannot reach)
            if best <= tol || since_best >= p.cgls_stall {
                tracing::debug!("cgls: {it} iterations, residual {best:.1e}");
                break;
            }
            since_best += 1;
            let t = ct(&q);
            let tt: f64 = t.iter().map(|v| v * v).sum();
            if !(tt > 0.0) {
                break;
            }
            let alpha = gamma / tt;
            for (d, qk) in delta.iter_mut().zip(&q) {
                *d += alpha * qk;
            }
            for (ri, ti) in r.iter_mut().zip(&t) {
                *ri -= alpha * ti;
            }
            let rn = max_abs(&r);
            if rn < CGLS_PROGRESS * best {
                since_best = 0;
            }
            if rn < best {
                best = rn;
                best_delta.clone_from(&delta);
            }
            sv = c(&r);
            let gnew: f64 = sv.iter().map(|v| v * v).sum();
            let beta = gnew / gamma;
            gamma = gnew;
            for (qk, sk) in q.iter_mut().zip(&sv) {
                *qk = sk + beta * *qk;
            }
        }
        (best_delta, best)
    }
}
