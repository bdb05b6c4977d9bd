//! The exact derivative at a polished point: `y = Z (Zᵀ H Z)⁻¹ Zᵀ g`, from
//! `[H Cᵀ; C 0] [y; ν] = [g; 0]` by conjugate gradients on its multipliers' Schur complement,
//! with one factorization of `H + ρ CᵀC`.

use super::super::layer::InextensibilityLayer;
use super::ActivePattern;
use crate::linalg::{max_abs, Llt};

/// The iteration has converged at its tolerance
/// ([`super::super::PolishParams::tangent_tolerance`]), or is at the round-off floor of the
/// solves once two solves in a row have not brought it below this fraction of its best
/// (conjugate gradients need not shrink it every step); the best iterate is the answer.
const NO_PROGRESS: f64 = 0.5;
/// See [`NO_PROGRESS`].
const NO_PROGRESS_SOLVES: usize = 2;
impl InextensibilityLayer {
    /// `y = Z (Zᵀ H Z)⁻¹ Zᵀ g` at a polished point, with the factorization `llt` of
    /// `K = H + ρ CᵀC` on the pattern `ap` (from [`InextensibilityLayer::factor_active`] at the
    /// polished point with [`super::super::PolishParams::rho_tangent`], where `c_e = 0`).
    ///
    /// `y(ν) = K⁻¹ (g − Cᵀν)` for the multipliers `ν` that solve `S ν = C K⁻¹ g`, `S = C K⁻¹ Cᵀ`
    /// (then `C y = 0`, and `y` is unique even where `ν` is not: a degenerate active set).
    /// Conjugate gradients on that system, one solve with `K` each: the augmented-Lagrangian
    /// update `ν ← ν + ρ C y` is Richardson's iteration on it, which converges linearly at the
    /// rate of `S`'s smallest eigenvalue on the range of `C` (on the SNUG T-shirt under the
    /// uniform stretch about 0.07 a solve: ten solves; conjugate gradients take six).
    pub(crate) fn tangent_solve(
        &self,
        x: &[f64],
        active: &[(usize, f64)],
        ap: &ActivePattern,
        llt: &Llt,
        g: &[f64],
    ) -> Vec<f64> {
        let t = std::time::Instant::now();
        let dirs = self.active_dirs(x, active);
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        let mut y = g.to_vec();
        ap.symbolic.solve_in_place(llt, &mut y);
        // the residual of S ν = C K⁻¹ g is C y(ν)
        let mut r = self.c_apply(active, &dirs, &y);
        let mut p = r.clone();
        let mut rr = dot(&r, &r);
        let (mut best, mut best_cmax, mut since_best) = (y.clone(), f64::INFINITY, 0);
        let mut solves = 1;
        let mut w = vec![0.0; g.len()];
        loop {
            let cmax = max_abs(&r);
            let ymax = max_abs(&y).max(1e-300);
            tracing::trace!("tangent solve {solves}: |Cy| {cmax:.2e} (|y| {ymax:.2e})");
            if cmax < NO_PROGRESS * best_cmax {
                (best_cmax, since_best) = (cmax, 0);
                best.copy_from_slice(&y);
            } else {
                since_best += 1;
                if cmax < best_cmax {
                    best_cmax = cmax;
                    best.copy_from_slice(&y);
                }
            }
            let done = cmax <= self.params.polish.tangent_tolerance * ymax
                || since_best >= NO_PROGRESS_SOLVES;
            if done || solves >= self.params.polish.tangent_max_solves {
                tracing::debug!(
                    "tangent solve: {solves} solves, |Cy| {best_cmax:.1e} (|y| {ymax:.1e}), {:.2} ms",
                    t.elapsed().as_secs_f64() * 1e3
                );
                return best;
            }
            // w = K⁻¹ Cᵀ p, S p = C w
            w.fill(0.0);
            self.add_ct(active, &dirs, &p, 1.0, &mut w);
            ap.symbolic.solve_in_place(llt, &mut w);
            solves += 1;
            let sp = self.c_apply(active, &dirs, &w);
            let curvature = dot(&p, &sp);
            if !(curvature > 0.0) {
                tracing::debug!("tangent solve: {solves} solves, S not positive along p");
                return best;
            }
            let alpha = rr / curvature;
            for (yk, wk) in y.iter_mut().zip(&w) {
                *yk -= alpha * wk;
            }
            r = self.c_apply(active, &dirs, &y);
            let rr_new = dot(&r, &r);
            let beta = rr_new / rr;
            rr = rr_new;
            for (pk, rk) in p.iter_mut().zip(&r) {
                *pk = rk + beta * *pk;
            }
        }
    }
}
