//! Our primal–dual interior-point method for Eq. 1, specialized to its structure.
//!
//! In scaled units (lengths by the mean edge bound, masses by the mean mass, positions centred),
//! the problem is the quadratic cone program
//!
//! ```text
//! min_x ½ (x − r̂)ᵀ P (x − r̂)   s.t.  s_e = b_e − A_e x ∈ Q⁴  for every edge e,
//! b_e = (l_e^max, 0, 0, 0),  A_e x = (0, −(x_i − x_j)),
//! ```
//!
//! with `P = diag(k^z) ⊗ I₃`. Each iteration is a Mehrotra predictor–corrector step with
//! Nesterov–Todd scaling ([`super::cone::Nt`]). Eliminating `Δs` and `Δz` from the Newton
//! system leaves one SPD system over the `3n` position unknowns,
//!
//! ```text
//! M Δx = −r_x − Aᵀ W⁻² (r_z + W (λ \ d_s)),   M = P + Σ_e G_eᵀ (W_e⁻²)₁₁ G_e,
//! ```
//!
//! (`G_e x = x_i − x_j`), the matrix `M` of the paper's Appendix A. It has the sparsity of the
//! layer's edges in 3×3 blocks, so the symbolic Cholesky analysis is done once per layer: once
//! per mesh for the full problem, once per working set (a layer restricted to some edges, see
//! [`super::InextensibleParams::working_set`]) for the default solve.

use super::cone::{self, Nt, V4};
use super::InextensibilityLayer;
use crate::linalg::{max_abs, Mat3};
use crate::{PhysicsError, Result};

/// The converged state of the interior-point method (scaled units).
#[derive(Clone, Debug)]
pub(crate) struct IpmState {
    pub x: Vec<f64>,
    pub s: Vec<V4>,
    pub z: Vec<V4>,
    pub iterations: usize,
    pub primal_residual: f64,
    pub dual_residual: f64,
    pub gap: f64,
}

/// Linear-algebra work of one forward solve, for [`super::InextensibleStats`].
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Work {
    /// Numeric sparse Cholesky factorizations of the mesh's pattern (interior point).
    pub factorizations: usize,
    /// Triangular solve pairs with those.
    pub solves: usize,
    /// Factorizations of the active edges' pattern (polish), far cheaper.
    pub polish_factorizations: usize,
    /// Solves with those.
    pub polish_solves: usize,
    /// Augmented-Lagrangian rounds over all polish attempts.
    pub polish_rounds: usize,
    /// Rounds of constraint generation.
    pub working_set_rounds: usize,
    /// Edges in the latest working set.
    pub working_set_edges: usize,
}

/// Merit `max(pres, dres, μ)` below which an iterate is good enough for the polish (and the
/// fallback of a breakdown).
const FLOOR_MERIT: f64 = 1e-5;

struct Residuals {
    rx: Vec<f64>,
    rz: Vec<V4>,
    pres: f64,
    dres: f64,
    mu: f64,
}

impl InextensibilityLayer {
    fn residuals(&self, xh: &[f64], x: &[f64], s: &[V4], z: &[V4]) -> Residuals {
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
            rz[e] = [
                se[0] - self.lmax[e],
                se[1] - (x[3 * i] - x[3 * j]),
                se[2] - (x[3 * i + 1] - x[3 * j + 1]),
                se[3] - (x[3 * i + 2] - x[3 * j + 2]),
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

    /// Assembles `M = P + Σ G_eᵀ (W_e⁻²)₁₁ G_e` and factors it.
    pub(crate) fn factor_reduced(&self, nt: &[Nt]) -> Result<crate::linalg::Llt> {
        Ok(self.assemble_and_factor(nt)?.1)
    }

    /// Assembles `M` (returning its values too, for iterative refinement) and factors it.
    pub(crate) fn assemble_and_factor(&self, nt: &[Nt]) -> Result<(Vec<f64>, crate::linalg::Llt)> {
        let mut vals = vec![0.0; self.pattern.nnz()];
        for i in 0..self.n {
            self.pattern.add_diag_scalar(&mut vals, i, self.k[i]);
        }
        for (e, w) in nt.iter().enumerate() {
            let b: Mat3 = w.inv_sq_block();
            self.pattern.add_edge_block(&mut vals, e, &b);
        }
        let llt = self.symbolic.factor(&vals)?;
        Ok((vals, llt))
    }

    /// Solves `M y = rhs` in place. When `refine` (late iterations, where `M` is
    /// ill-conditioned) the residual is checked and, if it is above `1e-10 ‖rhs‖∞`, up to two
    /// steps of iterative refinement are taken, stopping when a step no longer reduces the
    /// residual tenfold.
    ///
    /// On the instances of `coerce bench inextensible` the first solve already reaches a
    /// relative residual of about 1e-12, at the round-off floor of the mat-vec, so refinement
    /// steps are rarely taken; they were taken unconditionally until 2026-12-17 and did not
    /// lower the residual there.
    pub(crate) fn refined_solve(
        &self,
        vals: &[f64],
        llt: &crate::linalg::Llt,
        rhs: &mut [f64],
        refine: bool,
        work: &mut Work,
    ) {
        let b = if refine { rhs.to_vec() } else { Vec::new() };
        self.symbolic.solve_in_place(llt, rhs);
        work.solves += 1;
        if !refine {
            return;
        }
        let bn = max_abs(&b);
        let mut r = vec![0.0; b.len()];
        let mut prev = f64::INFINITY;
        for _ in 0..2 {
            self.pattern.mul(vals, rhs, &mut r);
            for (ri, bi) in r.iter_mut().zip(&b) {
                *ri = bi - *ri;
            }
            let rn = max_abs(&r);
            if !(rn > 1e-10 * bn) || rn > 0.1 * prev {
                break;
            }
            prev = rn;
            self.symbolic.solve_in_place(llt, &mut r);
            work.solves += 1;
            for (x, d) in rhs.iter_mut().zip(&r) {
                *x += d;
            }
        }
    }

    /// Solves the eliminated Newton system for the given `d_s` and residuals, returning
    /// `(Δx, Δs, Δz)`.
    fn newton_direction(
        &self,
        (vals, llt): (&[f64], &crate::linalg::Llt),
        nt: &[Nt],
        lambda: &[V4],
        ds: &[V4],
        res: &Residuals,
        work: &mut Work,
    ) -> (Vec<f64>, Vec<V4>, Vec<V4>) {
        let m = self.edges.len();
        // u_e = W⁻² (r_z + W (λ \ d_s)) = W⁻² r_z + W⁻¹ (λ \ d_s), and the second form is the
        // one computed: W⁻²'s entries grow as 1/μ on active cones, where W (λ \ d_s) (about
        // −s in the predictor) has O(1) components along the cone boundary that W⁻² would
        // cancel, leaving errors of about ε/μ in u and so in the dual residual; W⁻¹'s entries
        // grow only as 1/√μ, and r_z is small.
        let mut wl = Vec::with_capacity(m);
        let mut u = Vec::with_capacity(m);
        for e in 0..m {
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
        self.refined_solve(vals, llt, &mut dx, res.mu < 1e-6, work);
        let mut dz = Vec::with_capacity(m);
        let mut dsv = Vec::with_capacity(m);
        for (e, &[i, j]) in self.edges.iter().enumerate() {
            // Δz = W⁻² (A Δx + r_z + W(λ\d_s)),  A Δx = (0, −(Δx_i − Δx_j))
            let adx = [
                0.0,
                -(dx[3 * i] - dx[3 * j]),
                -(dx[3 * i + 1] - dx[3 * j + 1]),
                -(dx[3 * i + 2] - dx[3 * j + 2]),
            ];
            // Δz = W⁻² (A Δx + r_z) + W⁻¹ (λ \ d_s), for the same reason as u
            let t = [
                adx[0] + res.rz[e][0],
                adx[1] + res.rz[e][1],
                adx[2] + res.rz[e][2],
                adx[3] + res.rz[e][3],
            ];
            let a = nt[e].apply_inv_sq(&t);
            dz.push([
                a[0] + wl[e][0],
                a[1] + wl[e][1],
                a[2] + wl[e][2],
                a[3] + wl[e][3],
            ]);
            // Δs = W(λ\d_s) − W²Δz = −r_z − AΔx, taken in the form that keeps the primal
            // equation exact instead of cancelling W² against W⁻².
            dsv.push([
                -res.rz[e][0] - adx[0],
                -res.rz[e][1] - adx[1],
                -res.rz[e][2] - adx[2],
                -res.rz[e][3] - adx[3],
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

    /// Runs the interior-point method from the scaled prediction `xh` until the primal
    /// residual is below `tol` and the mean complementarity below `gap_tol`, either from the
    /// standard starting point or resuming from `start`.
    pub(crate) fn ipm(
        &self,
        xh: &[f64],
        tol: f64,
        gap_tol: f64,
        start: Option<IpmState>,
        work: &mut Work,
    ) -> Result<IpmState> {
        let m = self.edges.len();
        let p = &self.params;
        let (mut x, mut s, mut z, it0) = match start {
            Some(st) => (st.x, st.s, st.z, st.iterations),
            None => {
                let (s, z) = (0..m).map(|e| self.cold_cone(xh, e)).unzip();
                (xh.to_vec(), s, z, 0)
            }
        };
        let trace = std::env::var_os("COERCE_IPM_TRACE").is_some();
        let mut last = (f64::NAN, f64::NAN, f64::NAN);
        // The iterate with the smallest merit max(pres, dres, μ): on a breakdown it is good
        // enough for the polish if that merit is small.
        let mut best: Option<(f64, IpmState)> = None;
        let fallback = |best: Option<(f64, IpmState)>, err: PhysicsError| match best {
            Some((m, st)) if m <= FLOOR_MERIT => Ok(st),
            _ => Err(err),
        };
        for it in it0..p.max_iterations {
            let res = self.residuals(xh, &x, &s, &z);
            last = (res.pres, res.dres, res.mu);
            if !(res.pres.is_finite() && res.dres.is_finite() && res.mu.is_finite()) {
                // a breakdown (f64::max would ignore the NaN and call this the best iterate)
                return fallback(
                    best,
                    PhysicsError::NotConverged {
                        solver: "coerce-ipm",
                        iterations: it,
                        residual: f64::NAN,
                        reason: "non-finite residuals".into(),
                    },
                );
            }
            let merit = res.pres.max(res.dres).max(res.mu);
            let best_merit = best.as_ref().map_or(f64::INFINITY, |b| b.0);
            // The dual residual can grow again while the gap shrinks (seen on a network
            // prediction: 4e-8 → 0.5 over nine iterations, then NaN; until 2026-12-18 it grew
            // as 1/μ on every strongly stretched instance, see `newton_direction`). Once it has
            // grown a hundredfold past a good iterate, that iterate is what the polish gets.
            if best_merit <= FLOOR_MERIT && merit > 100.0 * best_merit {
                if trace {
                    eprintln!(
                        "it {it:2} merit {merit:.2e} > 100 × best {best_merit:.2e}: stopping at the best iterate"
                    );
                }
                return Ok(best.expect("a best iterate").1);
            }
            if merit < best_merit {
                best = Some((
                    merit,
                    IpmState {
                        x: x.clone(),
                        s: s.clone(),
                        z: z.clone(),
                        iterations: it,
                        primal_residual: res.pres,
                        dual_residual: res.dres,
                        gap: res.mu,
                    },
                ));
            }
            // The dual residual stays below about 1e-11 (it had a floor of 1e-9 to 1e-7 before
            // the cancellation-free direction of 2026-12-18); the active-set polish restores
            // stationarity exactly, so it is only bounded loosely here.
            if res.pres <= tol && res.dres <= 1e3 * tol && res.mu <= gap_tol {
                return Ok(IpmState {
                    x,
                    s,
                    z,
                    iterations: it,
                    primal_residual: res.pres,
                    dual_residual: res.dres,
                    gap: res.mu,
                });
            }
            if trace {
                let minm = s
                    .iter()
                    .chain(&z)
                    .map(cone::margin)
                    .fold(f64::INFINITY, f64::min);
                eprintln!(
                    "it {it:2} pres {:.2e} dres {:.2e} mu {:.2e} min-margin {minm:.2e}",
                    res.pres, res.dres, res.mu
                );
            }
            let nt: Vec<Nt> = s.iter().zip(&z).map(|(s, z)| Nt::new(s, z)).collect();
            let lambda: Vec<V4> = nt.iter().zip(&z).map(|(w, z)| w.apply(z)).collect();
            let (vals, llt) = match self.assemble_and_factor(&nt) {
                Ok(v) => v,
                Err(e) => return fallback(best, e),
            };
            work.factorizations += 1;
            // predictor (affine scaling)
            let ds_aff: Vec<V4> = lambda
                .iter()
                .map(|l| cone::circ(l, l).map(|v| -v))
                .collect();
            let (_, dsa, dza) =
                self.newton_direction((&vals, &llt), &nt, &lambda, &ds_aff, &res, work);
            let mut alpha_a: f64 = 1.0;
            for e in 0..m {
                alpha_a = cone::max_step(&s[e], &dsa[e], alpha_a);
                alpha_a = cone::max_step(&z[e], &dza[e], alpha_a);
            }
            let mut gap_a = 0.0;
            let mut gap = 0.0;
            for e in 0..m {
                for k in 0..4 {
                    gap_a += (s[e][k] + alpha_a * dsa[e][k]) * (z[e][k] + alpha_a * dza[e][k]);
                    gap += s[e][k] * z[e][k];
                }
            }
            let sigma = (gap_a / gap).clamp(0.0, 1.0).powi(3);
            // corrector: d_s = −λ∘λ − (W⁻¹Δs_a)∘(WΔz_a) + σμe
            let ds_c: Vec<V4> = (0..m)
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
            let (dx, dsv, dz) =
                self.newton_direction((&vals, &llt), &nt, &lambda, &ds_c, &res, work);
            let mut alpha: f64 = 1.0 / 0.99;
            for e in 0..m {
                alpha = cone::max_step(&s[e], &dsv[e], alpha);
                alpha = cone::max_step(&z[e], &dz[e], alpha);
            }
            alpha = (0.99 * alpha).min(1.0);
            if trace {
                eprintln!("   alpha_aff {alpha_a:.3} sigma {sigma:.2e} alpha {alpha:.3}");
            }
            if !(alpha > 1e-12) {
                return fallback(
                    best,
                    PhysicsError::NotConverged {
                        solver: "coerce-ipm",
                        iterations: it,
                        residual: res.pres.max(res.dres),
                        reason: format!("step length {alpha:.2e} (gap {:.2e})", res.mu),
                    },
                );
            }
            for (xi, d) in x.iter_mut().zip(&dx) {
                *xi += alpha * d;
            }
            for e in 0..m {
                for k in 0..4 {
                    s[e][k] += alpha * dsv[e][k];
                    z[e][k] += alpha * dz[e][k];
                }
            }
        }
        fallback(
            best,
            PhysicsError::NotConverged {
                solver: "coerce-ipm",
                iterations: p.max_iterations,
                residual: last.0.max(last.1),
                reason: format!("iteration limit (gap {:.2e})", last.2),
            },
        )
    }
}
