//! One Newton step on the KKT conditions of the active set: one factorization of
//! `K = H + ρ CᵀC`, then the augmented-Lagrangian iteration on `[H Cᵀ; C 0]` that the
//! backward pass uses too ([`super::super::polish::tangent`]).
//!
//! `K Δx = −P(x − x̂) − ρ Cᵀc − Cᵀμ` is `H Δx + Cᵀ(μ + ρ (C Δx + c)) = −P(x − x̂)`: with
//! `μ ← μ + ρ (C Δx + c)` every solve leaves the stationarity of the linearization exact and
//! shrinks its constraint residual `C Δx + c`, by about `1 / (1 + ρ σ)` with `σ` the smallest
//! eigenvalue of `C H⁻¹ Cᵀ` on the constraints' range.

use super::super::ipm::Work;
use super::super::layer::InextensibilityLayer;
use super::super::polish::ActivePattern;
use super::Kkt;
use crate::linalg::Llt;
use crate::Result;

/// The inner iteration stops once a solve no longer halves the constraint residual (its
/// round-off floor).
const NO_PROGRESS: f64 = 0.5;
/// The inner iteration's absolute floor on `max |C Δx + c|` (scaled units).
const FLOOR: f64 = 1e-15;

/// A Newton step and the multipliers it comes with.
pub(crate) struct Step {
    /// `Δx`.
    pub dx: Vec<f64>,
    /// `λ⁺`, one per active edge, in the order of the set.
    pub lambda: Vec<f64>,
    /// Solves with the factorization.
    pub solves: usize,
    /// The factorization of `K` at the step's starting point.
    pub llt: Llt,
}

impl InextensibilityLayer {
    /// The Newton step at `x` on `active` (edges with their current multipliers), on the
    /// pattern `ap`; `merit` is the step's starting KKT residual, which sets how exactly the
    /// linearized constraints are solved ([`super::super::ActiveSetParams::inner_tolerance`]).
    pub(crate) fn newton_step(
        &self,
        xh: &[f64],
        x: &[f64],
        active: &[(usize, f64)],
        ap: &ActivePattern,
        merit: f64,
        work: &mut Work,
    ) -> Result<Step> {
        let p = &self.params.active_set;
        let rho = p.rho;
        // The Hessian of the Lagrangian with the multipliers as they are: negative ones (an
        // edge about to leave the set, or dependent edges on the way) keep Newton's
        // convergence on the set; where they make the matrix indefinite, they are clipped.
        let vals = self.assemble_active(x, active, rho, ap, |lam, _| lam);
        work.polish_factorizations += 1;
        let llt = match ap.symbolic.factor(&vals) {
            Ok(llt) => llt,
            Err(_) => {
                work.polish_factorizations += 1;
                let vals = self.assemble_active(x, active, rho, ap, |lam, _| lam.max(0.0));
                ap.symbolic.factor(&vals)?
            }
        };
        let dirs = self.active_dirs(x, active);
        let c: Vec<f64> = active
            .iter()
            .map(|&(e, _)| self.edge_vector(x, e).1 - self.lmax[e])
            .collect();
        // −P(x − x̂) − ρ Cᵀc
        let mut base: Vec<f64> = (0..3 * self.n)
            .map(|k| -self.k[k / 3] * (x[k] - xh[k]))
            .collect();
        self.add_ct(active, &dirs, &c, -rho, &mut base);
        let mut mu: Vec<f64> = active.iter().map(|a| a.1).collect();
        let tol = (p.inner_tolerance * merit).max(FLOOR);
        let (mut dx, mut solves, mut prev) = (Vec::new(), 0, f64::INFINITY);
        for _ in 0..p.inner_solves {
            let mut rhs = base.clone();
            self.add_ct(active, &dirs, &mu, -1.0, &mut rhs);
            ap.symbolic.solve_in_place(&llt, &mut rhs);
            solves += 1;
            work.polish_solves += 1;
            let cdx = self.c_apply(active, &dirs, &rhs);
            let mut rmax: f64 = 0.0;
            for ((m, cd), ck) in mu.iter_mut().zip(&cdx).zip(&c) {
                let r = cd + ck;
                *m += rho * r;
                rmax = rmax.max(r.abs());
            }
            dx = rhs;
            if !(rmax > tol) || rmax >= NO_PROGRESS * prev {
                break;
            }
            prev = rmax;
        }
        Ok(Step {
            dx,
            lambda: mu,
            solves,
            llt,
        })
    }

    /// Takes `step`: `x ← x + Δx`, the multipliers of `active` ← `λ⁺`; the KKT residuals at
    /// the new point.
    pub(crate) fn apply_step(
        &self,
        xh: &[f64],
        x: &mut [f64],
        active: &mut [(usize, f64)],
        step: &Step,
    ) -> Kkt {
        for (xi, d) in x.iter_mut().zip(&step.dx) {
            *xi += d;
        }
        for (a, l) in active.iter_mut().zip(&step.lambda) {
            a.1 = *l;
        }
        self.kkt(xh, x, active)
    }
}
