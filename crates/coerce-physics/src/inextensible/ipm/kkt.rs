//! The Newton system of one interior-point iteration, reduced to `M` (Appendix A): assembly,
//! factorization, refined solves, and the direction `(Δx, Δs, Δz)` for a given `d_s`.

use super::super::cone::{self, Nt, V4};
use super::super::layer::InextensibilityLayer;
use super::residuals::Residuals;
use super::Work;
use crate::linalg::{edge_vector, max_abs, Llt, Mat3};
use crate::Result;

/// Iterative refinement stops once the solve's residual is at most this times `‖rhs‖∞`…
const REFINE_TOLERANCE: f64 = 1e-10;
/// …or when a step no longer reduces it by this factor.
const REFINE_PROGRESS: f64 = 0.1;

/// `M` at one iterate: its values (for refinement) and its factorization.
pub(crate) struct ReducedSystem {
    pub vals: Vec<f64>,
    pub llt: Llt,
}

impl InextensibilityLayer {
    /// Assembles `M = P + Σ G_eᵀ (W_e⁻²)₁₁ G_e` and factors it.
    pub(crate) fn factor_reduced(&self, nt: &[Nt]) -> Result<Llt> {
        Ok(self.assemble_and_factor(nt)?.llt)
    }

    /// Assembles `M` (keeping its values, for iterative refinement) and factors it.
    pub(crate) fn assemble_and_factor(&self, nt: &[Nt]) -> Result<ReducedSystem> {
        let mut vals = vec![0.0; self.pattern.nnz()];
        for i in 0..self.n {
            self.pattern.add_diag_scalar(&mut vals, i, self.k[i]);
        }
        for (e, w) in nt.iter().enumerate() {
            let b: Mat3 = w.inv_sq_block();
            self.pattern.add_edge_block(&mut vals, e, &b);
        }
        let llt = self.symbolic.factor(&vals)?;
        Ok(ReducedSystem { vals, llt })
    }

    /// Solves `M y = rhs` in place. When `refine` (late iterations, where `M` is
    /// ill-conditioned) the residual is checked and, if it is above `1e-10 ‖rhs‖∞`, up to
    /// [`super::super::IpmParams::refinement_steps`] steps of iterative refinement are taken,
    /// stopping when a step no longer reduces the residual tenfold. On the instances of
    /// `coerce bench inextensible` the first solve already reaches about 1e-12, at the
    /// round-off floor of the mat-vec, so refinement steps are rarely taken.
    fn refined_solve(&self, m: &ReducedSystem, rhs: &mut [f64], refine: bool, work: &mut Work) {
        let b = if refine { rhs.to_vec() } else { Vec::new() };
        self.symbolic.solve_in_place(&m.llt, rhs);
        work.solves += 1;
        if !refine {
            return;
        }
        let bn = max_abs(&b);
        let mut r = vec![0.0; b.len()];
        let mut prev = f64::INFINITY;
        for _ in 0..self.params.ipm.refinement_steps {
            self.pattern.mul(&m.vals, rhs, &mut r);
            for (ri, bi) in r.iter_mut().zip(&b) {
                *ri = bi - *ri;
            }
            let rn = max_abs(&r);
            if !(rn > REFINE_TOLERANCE * bn) || rn > REFINE_PROGRESS * prev {
                break;
            }
            prev = rn;
            self.symbolic.solve_in_place(&m.llt, &mut r);
            work.solves += 1;
            for (x, d) in rhs.iter_mut().zip(&r) {
                *x += d;
            }
        }
    }

    /// Solves the eliminated Newton system for the given `d_s` and residuals, returning
    /// `(Δx, Δs, Δz)`.
    pub(crate) fn newton_direction(
        &self,
        m: &ReducedSystem,
        (nt, lambda): (&[Nt], &[V4]),
        ds: &[V4],
        res: &Residuals,
        work: &mut Work,
    ) -> (Vec<f64>, Vec<V4>, Vec<V4>) {
        let ne = self.edges.len();
        // u_e = W⁻² (r_z + W (λ \ d_s)) = W⁻² r_z + W⁻¹ (λ \ d_s), and the second form is the
        // one computed: W⁻²'s entries grow as 1/μ on active cones, where W (λ \ d_s) (about
        // −s in the predictor) has O(1) components along the cone boundary that W⁻² would
        // cancel, leaving errors of about ε/μ in u and so in the dual residual; W⁻¹'s entries
        // grow only as 1/√μ, and r_z is small.
        let mut wl = Vec::with_capacity(ne);
        let mut u = Vec::with_capacity(ne);
        for e in 0..ne {
            let y = nt[e].apply_inv(&cone::inv_circ(&lambda[e], &ds[e]));
            let a = nt[e].apply_inv_sq(&res.rz[e]);
            u.push([a[0] + y[0], a[1] + y[1], a[2] + y[2], a[3] + y[3]]);
            wl.push(y);
        }
        let mut dx: Vec<f64> = res.rx.iter().map(|v| -v).collect();
        for (e, &[i, j]) in self.edges.iter().enumerate() {
            for a in 0..3 {
                // −Aᵀ u: +u₁ on i, −u₁ on j
                dx[3 * i + a] += u[e][1 + a];
                dx[3 * j + a] -= u[e][1 + a];
            }
        }
        let refine = res.mu < self.params.ipm.refine_below_gap;
        self.refined_solve(m, &mut dx, refine, work);
        let mut dz = Vec::with_capacity(ne);
        let mut dsv = Vec::with_capacity(ne);
        for (e, &[i, j]) in self.edges.iter().enumerate() {
            // Δz = W⁻² (A Δx + r_z + W(λ\d_s)),  A Δx = (0, −(Δx_i − Δx_j))
            let d = edge_vector(&dx, i, j);
            let adx = [0.0, -d[0], -d[1], -d[2]];
            // Δz = W⁻² (A Δx + r_z) + W⁻¹ (λ \ d_s), for the same reason as u
            let rz = &res.rz[e];
            let t = [
                adx[0] + rz[0],
                adx[1] + rz[1],
                adx[2] + rz[2],
                adx[3] + rz[3],
            ];
            let a = nt[e].apply_inv_sq(&t);
            let w = &wl[e];
            dz.push([a[0] + w[0], a[1] + w[1], a[2] + w[2], a[3] + w[3]]);
            // Δs = W(λ\d_s) − W²Δz = −r_z − AΔx, taken in the form that keeps the primal
            // equation exact instead of cancelling W² against W⁻².
            dsv.push([
                -rz[0] - adx[0],
                -rz[1] - adx[1],
                -rz[2] - adx[2],
                -rz[3] - adx[3],
            ]);
        }
        (dx, dsv, dz)
    }

    /// The standard starting point of edge `e`'s cone pair at positions `x`: the slack
    /// `(l + l_e^max, x_i − x_j)`, strictly inside Q⁴ whatever the edge's length `l`, and the
    /// dual `e₀`.
    pub(crate) fn cold_cone(&self, x: &[f64], e: usize) -> (V4, V4) {
        let (d, l) = self.edge_vector(x, e);
        ([l + self.lmax[e], d[0], d[1], d[2]], [1.0, 0.0, 0.0, 0.0])
    }
}
