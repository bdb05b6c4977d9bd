//! The exact derivative at a polished point: `y = Z (Zᵀ H Z)⁻¹ Zᵀ g`, by augmented-Lagrangian
//! iterations on `[H Cᵀ; C 0] [y; ν] = [g; 0]` with one factorization of `H + ρ CᵀC`.

use super::super::layer::InextensibilityLayer;
use super::ActivePattern;
use crate::linalg::{max_abs, Llt};

/// The iteration has converged once `max |C y| ≤ CONVERGED max |y|`…
const CONVERGED: f64 = 1e-15;
/// …or is at the round-off floor of the solve once a solve no longer halves it.
const NO_PROGRESS: f64 = 0.5;
impl InextensibilityLayer {
    /// `y = Z (Zᵀ H Z)⁻¹ Zᵀ g` at a polished point, with the factorization `llt` of
    /// `H + ρ CᵀC` on the pattern `ap` (from [`InextensibilityLayer::factor_active`] at the
    /// polished point with [`super::super::PolishParams::rho_tangent`], where `c_e = 0`).
    pub(crate) fn tangent_solve(
        &self,
        x: &[f64],
        active: &[(usize, f64)],
        ap: &ActivePattern,
        llt: &Llt,
        g: &[f64],
    ) -> Vec<f64> {
        let rho = self.params.polish.rho_tangent;
        let dirs = self.active_dirs(x, active);
        let mut nu = vec![0.0; active.len()];
        let mut y = vec![0.0; g.len()];
        let mut prev_cmax = f64::INFINITY;
        for it in 0..self.params.polish.tangent_max_solves {
            let mut rhs = g.to_vec();
            self.add_ct(active, &dirs, &nu, -1.0, &mut rhs);
            ap.symbolic.solve_in_place(llt, &mut rhs);
            y = rhs;
            let mut cmax: f64 = 0.0;
            for (n, cy) in nu.iter_mut().zip(self.c_apply(active, &dirs, &y)) {
                *n += rho * cy;
                cmax = cmax.max(cy.abs());
            }
            let ymax = max_abs(&y).max(1e-300);
            if cmax <= CONVERGED * ymax || cmax >= NO_PROGRESS * prev_cmax {
                tracing::debug!(
                    "tangent solve: {} solves, |Cy| {cmax:.1e} (|y| {ymax:.1e})",
                    it + 1
                );
                break;
            }
            prev_cmax = cmax;
        }
        y
    }
}
