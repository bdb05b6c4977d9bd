//! One Mehrotra predictor–corrector step with Nesterov–Todd scaling: the affine predictor,
//! the centering parameter, the corrector, and the step length to the cone boundary.

use super::super::cone::{self, Nt, V4};
use super::super::layer::InextensibilityLayer;
use super::residuals::Residuals;
use super::Work;
use crate::linalg::Llt;
use crate::Result;

/// A search direction and the step length to take along it.
pub(crate) struct Direction {
    pub dx: Vec<f64>,
    pub ds: Vec<V4>,
    pub dz: Vec<V4>,
    pub alpha: f64,
    /// The factorization of `M` the direction was solved with.
    pub llt: Llt,
}

/// The largest step `α ≤ cap` that keeps every `s + α Δs` and `z + α Δz` in its cone.
fn max_step_all(s: &[V4], z: &[V4], ds: &[V4], dz: &[V4], cap: f64) -> f64 {
    let mut alpha = cap;
    for e in 0..s.len() {
        alpha = cone::max_step(&s[e], &ds[e], alpha);
        alpha = cone::max_step(&z[e], &dz[e], alpha);
    }
    alpha
}

/// Mehrotra's centering `σ = (gap after the affine step / gap)³`, clamped to [0, 1].
fn centering(s: &[V4], z: &[V4], dsa: &[V4], dza: &[V4], alpha_a: f64) -> f64 {
    let mut gap_a = 0.0;
    let mut gap = 0.0;
    for e in 0..s.len() {
        for k in 0..4 {
            gap_a += (s[e][k] + alpha_a * dsa[e][k]) * (z[e][k] + alpha_a * dza[e][k]);
            gap += s[e][k] * z[e][k];
        }
    }
    (gap_a / gap).clamp(0.0, 1.0).powi(3)
}

impl InextensibilityLayer {
    /// The predictor–corrector direction at `(s, z)` with residuals `res`: one factorization
    /// of `M`, two solves (more where refined).
    pub(crate) fn mehrotra_step(
        &self,
        s: &[V4],
        z: &[V4],
        res: &Residuals,
        work: &mut Work,
    ) -> Result<Direction> {
        let nt: Vec<Nt> = s.iter().zip(z).map(|(s, z)| Nt::new(s, z)).collect();
        let lambda: Vec<V4> = nt.iter().zip(z).map(|(w, z)| w.apply(z)).collect();
        let sys = self.assemble_and_factor(&nt)?;
        work.factorizations += 1;
        let scaling = (&nt[..], &lambda[..]);
        // predictor (affine scaling)
        let ds_aff: Vec<V4> = lambda
            .iter()
            .map(|l| cone::circ(l, l).map(|v| -v))
            .collect();
        let (_, dsa, dza) = self.newton_direction(&sys, scaling, &ds_aff, res, work);
        let alpha_a = max_step_all(s, z, &dsa, &dza, 1.0);
        let sigma = centering(s, z, &dsa, &dza, alpha_a);
        // corrector: d_s = −λ∘λ − (W⁻¹Δs_a)∘(WΔz_a) + σμe
        let ds_c: Vec<V4> = (0..s.len())
            .map(|e| {
                let ll = cone::circ(&lambda[e], &lambda[e]);
                let cc = cone::circ(&nt[e].apply_inv(&dsa[e]), &nt[e].apply(&dza[e]));
                [
                    -ll[0] - cc[0] + sigma * res.mu,
                    -ll[1] - cc[1],
                    -ll[2] - cc[2],
                    -ll[3] - cc[3],
                ]
            })
            .collect();
        let (dx, ds, dz) = self.newton_direction(&sys, scaling, &ds_c, res, work);
        let fraction = self.params.ipm.step_fraction;
        let alpha = (fraction * max_step_all(s, z, &ds, &dz, 1.0 / fraction)).min(1.0);
        tracing::trace!("   alpha_aff {alpha_a:.3} sigma {sigma:.2e} alpha {alpha:.3}");
        Ok(Direction {
            dx,
            ds,
            dz,
            alpha,
            llt: sys.llt,
        })
    }
}
