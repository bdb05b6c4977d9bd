//! Newton–Raphson with a backtracking line search on E.
//!
//! Far from the solution the Newton matrix is the definiteness-fixed Hessian (Teran et al.
//! 2005: compressed springs lose their negative transverse stiffness), which is always SPD
//! thanks to the zero-length springs. Closer to it (relative residual below 1e-3 for a step by
//! factorization, below [`super::QuasistaticParams::exact_cg_below`] for a step by CG) the exact
//! Hessian is tried, for quadratic convergence; if it is not positive definite the fixed one
//! is used again. An accepted full step with the fixed Hessian is extended by doubling while
//! the energy keeps falling ([`super::QuasistaticParams::extrapolate`]): in compressed regions
//! that still have to buckle, the fixed Hessian's curvature is too high and its steps too
//! short.
//!
//! Setting `COERCE_NEWTON_TRACE` prints every iteration (residual, step, Hessian used, energy)
//! to stderr.

use super::{LinearSolver, NewtonMatrix, QuasistaticLayer, QuasistaticStats};
use crate::linalg::{pcg, pcg_with, Llt};
use crate::{PhysicsError, Result};
use std::time::Instant;

/// An extra energy term minimized together with the quasistatic energy (for the simulator:
/// body collisions). Its Hessian is given as per-vertex 3×3 blocks that must be positive
/// semi-definite.
pub trait ExternalPotential: Sync {
    /// Energy at `x`.
    fn energy(&self, x: &[f64]) -> f64;
    /// Adds the gradient at `x` to `g`.
    fn add_gradient(&self, x: &[f64], g: &mut [f64]);
    /// Calls `add(i, block)` for every vertex `i` with a nonzero Hessian block.
    fn add_hessian(&self, x: &[f64], add: &mut dyn FnMut(usize, &crate::linalg::Mat3));
    /// Calls `add(e, K)` for every mesh edge `e` (index in [`coerce_mesh::Topology::edges`])
    /// whose two vertices this term couples like a spring: `+K` on both diagonal blocks and
    /// `−K` off the diagonal. `K` must be positive semi-definite. None by default.
    fn add_edge_hessian(&self, _x: &[f64], _add: &mut dyn FnMut(usize, &crate::linalg::Mat3)) {}
}

/// First relative shift τ of [`NewtonMatrix::ShiftedExact`] (times each vertex's summed
/// spring stiffness k_i); divided by 3 after each SPD factorization, multiplied by 10 after
/// each failed one.
const INITIAL_SHIFT: f64 = 1e-2;
const MIN_SHIFT: f64 = 1e-8;
/// Shifts tried per iteration before falling back to the definiteness fix.
const MAX_SHIFTS: usize = 6;

/// The relative force residual below which a Newton step solved by factorization tries the
/// exact Hessian first. A failed attempt costs a factorization and the next three iterations
/// use the definiteness fix; on a 20 %-compressed coarse shirt with Cholesky steps, 3e-3 took
/// 84 Newton iterations against 62 (`regression_compressed_prediction_crept_one_short_newton_
/// step_at_a_time`). For steps by CG: [`super::QuasistaticParams::exact_cg_below`].
const EXACT_FACTOR_BELOW: f64 = 1e-3;

/// Doublings of an accepted full step tried by [`super::QuasistaticParams::extrapolate`].
const MAX_EXTRAPOLATIONS: usize = 4;

/// CG iterations allowed with a kept factorization before it is replaced by a fresh one.
const REUSE_CG_ITERATIONS: usize = 12;

type Ext<'a> = Option<&'a dyn ExternalPotential>;

/// Whether the force `f` on a vertex of mass `m` is within the acceleration tolerance `a`
/// ([`super::QuasistaticParams::acceleration_tolerance`]) in every component; false for NaN.
fn within_acceleration(f: &[f64], m: f64, a: f64) -> bool {
    f.iter().all(|v| v.abs() <= a * m)
}

pub(crate) struct NewtonOutcome {
    pub x: Vec<f64>,
    pub stats: QuasistaticStats,
    pub last_exact: Option<Llt>,
}

impl QuasistaticLayer {
    /// Total energy E(x).
    pub(crate) fn total_energy(&self, x: &[f64], r_hat: &[f64], mu: &[f64], ext: Ext) -> f64 {
        self.energy_terms(x, r_hat, mu).total() + ext.map_or(0.0, |p| p.energy(x))
    }

    /// ∇E(x).
    pub(crate) fn gradient(&self, x: &[f64], r_hat: &[f64], mu: &[f64], ext: Ext) -> Vec<f64> {
        let mut g: Vec<f64> = (0..x.len())
            .map(|k| mu[k / 3] * self.masses[k / 3] * (x[k] - r_hat[k]))
            .collect();
        self.model.add_gradient(x, &mut g);
        if let Some(p) = ext {
            p.add_gradient(x, &mut g);
        }
        g
    }

    /// Lower-triangle values of the Hessian (exact, or definiteness-fixed).
    pub(crate) fn hessian_values(&self, x: &[f64], mu: &[f64], fix: bool, ext: Ext) -> Vec<f64> {
        let mut v = vec![0.0; self.model.pattern.nnz()];
        for i in 0..self.model.n {
            self.model
                .pattern
                .add_diag_scalar(&mut v, i, mu[i] * self.masses[i]);
        }
        self.model.add_hessian(x, fix, &mut v);
        if let Some(p) = ext {
            let pat = &self.model.pattern;
            p.add_hessian(x, &mut |i, b| pat.add_diag(&mut v, i, b));
            p.add_edge_hessian(x, &mut |e, b| pat.add_edge_block(&mut v, e, b));
        }
        v
    }

    pub(crate) fn factor_hessian(&self, x: &[f64], mu: &[f64], fix: bool, ext: Ext) -> Result<Llt> {
        self.symbolic.factor(&self.hessian_values(x, mu, fix, ext))
    }

    /// The Newton matrix's factorization: the Hessian's, or with
    /// [`super::QuasistaticParams::lump_bending`] that of its edge-only majorizer.
    fn newton_factor(&self, x: &[f64], mu: &[f64], fix: bool, ext: Ext) -> Result<Llt> {
        match &self.lumped {
            None => self.factor_hessian(x, mu, fix, ext),
            Some((lp, sym)) => sym.factor(&lp.lump(&self.hessian_values(x, mu, fix, ext))),
        }
    }

    /// Solves with a factorization from [`Self::newton_factor`].
    fn newton_solve(&self, f: &Llt, rhs: &mut [f64]) {
        match &self.lumped {
            None => self.symbolic.solve_in_place(f, rhs),
            Some((_, sym)) => sym.solve_in_place(f, rhs),
        }
    }

    /// Force scale F of the convergence test ([`super::QuasistaticParams::tolerance`]): the
    /// largest per-vertex stiffness `μ_i m_i + Σ k` times the mean rest edge length. The
    /// relative force residual of positions `x` is `‖∇E(x)‖∞ / F`.
    pub fn force_scale(&self, mu: &super::Mu) -> Result<f64> {
        Ok(self.force_scale_of(&self.mu_per_vertex(mu)?))
    }

    /// [`Self::force_scale`] for checked per-vertex `mu`.
    fn force_scale_of(&self, mu: &[f64]) -> f64 {
        (0..self.model.n)
            .map(|i| mu[i] * self.masses[i] + self.vertex_stiffness[i])
            .fold(0.0, f64::max)
            * self.length_scale
    }

    /// Moves the vertices of zero-length material springs apart by a deterministic offset of
    /// 1e-3 of the mean rest length: a fully collapsed input is a stationary point of E by
    /// symmetry, and Newton's method would stop there.
    fn nudge_degenerate(&self, x: &mut [f64]) {
        let tiny = 1e-9 * self.length_scale;
        let mut hit = vec![false; self.model.n];
        for s in self.model.edges.iter().chain(&self.model.bends) {
            if s.geometry(x).1 <= tiny {
                hit[s.i] = true;
                hit[s.j] = true;
            }
        }
        for (i, h) in hit.iter().enumerate() {
            if *h {
                for a in 0..3 {
                    // a fixed irrational sequence: no randomness, no symmetry
                    let t = ((3 * i + a) as f64 * 0.754_877_666_246_692_7).fract() - 0.5;
                    x[3 * i + a] += 2e-3 * self.length_scale * t;
                }
            }
        }
    }

    pub(crate) fn newton(
        &self,
        r_hat: &[f64],
        mu: &[f64],
        init: &[f64],
        ext: Ext,
        cholesky_below: Option<f64>,
    ) -> Result<NewtonOutcome> {
        let t0 = Instant::now();
        let p = &self.params;
        let fscale = self.force_scale_of(mu).max(f64::MIN_POSITIVE);
        let mut x = init.to_vec();
        self.nudge_degenerate(&mut x);
        let mut e = self.total_energy(&x, r_hat, mu, ext);
        let mut stats = QuasistaticStats::default();
        let mut last_exact: Option<Llt> = None;
        // iteration at which the exact Hessian may be tried again after it failed
        let mut exact_after = 0usize;
        // the factorization kept as a preconditioner (LinearSolver::CholeskyReuse)
        let mut reused: Option<Llt> = None;
        // the relative shift of NewtonMatrix::ShiftedExact, adapted across iterations
        let tau = std::cell::Cell::new(INITIAL_SHIFT);
        // LinearSolver::Auto: still on PCG
        let mut auto_pcg = true;
        for it in 0..p.max_iterations {
            let g = self.gradient(&x, r_hat, mu, ext);
            // NaN-propagating: a fold with f64::max would skip a NaN force and call the solve
            // done
            let res = crate::linalg::max_abs(&g) / fscale;
            stats.residual = res;
            if !res.is_finite() {
                return Err(PhysicsError::NonFinite(format!(
                    "force residual at Newton iteration {it}"
                )));
            }
            let done = match p.acceleration_tolerance {
                Some(a) => g
                    .chunks_exact(3)
                    .zip(&self.masses)
                    .all(|(f, &m)| within_acceleration(f, m, a)),
                None => res <= p.tolerance,
            };
            if done {
                stats.newton_iterations = it;
                stats.energy = self.energy_terms(&x, r_hat, mu);
                stats.forward_seconds = t0.elapsed().as_secs_f64();
                stats.converged = true;
                return Ok(NewtonOutcome {
                    x,
                    stats,
                    last_exact,
                });
            }
            // the exact Hessian for a step by block-Jacobi CG (truncated at negative curvature:
            // always a descent direction), and for a step that factors (Cholesky, or the CG of
            // `CholeskyReuse` that falls back to a factorization), where an indefinite matrix
            // costs a whole factorization
            let try_exact_cg = it >= exact_after && res < p.exact_cg_below;
            let try_exact_chol = it >= exact_after && res < EXACT_FACTOR_BELOW;
            if let Some(h) = cholesky_below {
                if p.solver == LinearSolver::Auto && auto_pcg && res <= h {
                    // where PCG ran out of its budget on a nearby problem: skip the attempt
                    auto_pcg = false;
                    stats.switched_to_cholesky = Some(it);
                    stats.switched_at_residual = Some(h);
                }
            }
            // Newton direction d = −H⁻¹ g
            let mut d: Vec<f64>;
            let mut exact_used = false;
            // a fresh factorization: the exact Hessian when it is tried and positive
            // definite, the definiteness-fixed one otherwise
            let factor = |stats: &mut QuasistaticStats, exact_after: &mut usize| {
                if p.newton_matrix == NewtonMatrix::ShiftedExact
                    && self.lumped.is_none()
                    && !try_exact_chol
                {
                    // the exact Hessian plus the smallest shift τ·diag(k_i) found SPD
                    let base = self.hessian_values(&x, mu, false, ext);
                    for _ in 0..MAX_SHIFTS {
                        let mut v = base.clone();
                        let t = tau.get();
                        for i in 0..self.model.n {
                            self.model.pattern.add_diag_scalar(
                                &mut v,
                                i,
                                t * self.vertex_stiffness[i],
                            );
                        }
                        stats.factorizations += 1;
                        if let Ok(f) = self.symbolic.factor(&v) {
                            tau.set((t / 3.0).max(MIN_SHIFT));
                            return Ok((f, false));
                        }
                        tau.set(t * 10.0);
                    }
                    // no SPD shift found: the definiteness fix below
                }
                if try_exact_chol {
                    stats.factorizations += 1;
                    if let Ok(f) = self.newton_factor(&x, mu, false, ext) {
                        return Ok((f, true));
                    }
                    *exact_after = it + 3;
                }
                stats.factorizations += 1;
                self.newton_factor(&x, mu, true, ext).map(|f| (f, false))
            };
            // right-hand side −g, and the inexact-Newton CG tolerance of the iterative solvers
            let rhs: Vec<f64> = g.iter().map(|v| -v).collect();
            let cg_tol = (0.5f64).min(res.sqrt()).max(1e-12);
            // PCG: Pcg with up to 2000 iterations; Auto within its budget, and when that is not
            // enough, Cholesky for good. On the exact Hessian, CG stopped by negative
            // curvature still gives a descent direction (truncated Newton).
            let pcg_cap = match p.solver {
                LinearSolver::Pcg => Some(2000),
                LinearSolver::Auto if auto_pcg => Some(self.auto_cg_budget),
                _ => None,
            };
            let mut pcg_step = None;
            if let Some(cap) = pcg_cap {
                let vals = self.hessian_values(&x, mu, !try_exact_cg, ext);
                let (sol, info) = pcg(&self.model.pattern, &vals, &rhs, cg_tol, cap);
                stats.cg_iterations += info.iterations;
                if p.solver == LinearSolver::Pcg || info.breakdown || info.residual <= cg_tol {
                    pcg_step = Some(sol);
                } else {
                    auto_pcg = false;
                    stats.switched_to_cholesky = Some(it);
                    stats.switched_at_residual = Some(res);
                }
            }
            match (p.solver, pcg_step) {
                (_, Some(sol)) => {
                    d = sol;
                    exact_used = try_exact_cg;
                    last_exact = None;
                }
                // Cholesky, or Auto once it has switched (Pcg always has a step)
                (LinearSolver::Cholesky | LinearSolver::Auto | LinearSolver::Pcg, None) => {
                    let (f, exact) = factor(&mut stats, &mut exact_after)?;
                    exact_used = exact;
                    d = rhs;
                    self.newton_solve(&f, &mut d);
                    last_exact = if exact_used && res <= 1e-6 && self.lumped.is_none() {
                        Some(f)
                    } else {
                        None
                    };
                }
                (LinearSolver::CholeskyReuse, None) => {
                    let mut sol = None;
                    if let Some(f) = &reused {
                        let vals = self.hessian_values(&x, mu, !try_exact_chol, ext);
                        let (s, info) = pcg_with(
                            &self.model.pattern,
                            &vals,
                            &rhs,
                            cg_tol,
                            REUSE_CG_ITERATIONS,
                            |r, z| {
                                z.copy_from_slice(r);
                                self.newton_solve(f, z);
                            },
                        );
                        stats.cg_iterations += info.iterations;
                        if !info.breakdown && info.residual <= cg_tol {
                            sol = Some(s);
                            exact_used = try_exact_chol;
                        }
                    }
                    d = match sol {
                        Some(s) => s,
                        None => {
                            let (f, exact) = factor(&mut stats, &mut exact_after)?;
                            exact_used = exact;
                            let mut s = rhs;
                            self.newton_solve(&f, &mut s);
                            reused = Some(f);
                            s
                        }
                    };
                    last_exact = None;
                }
            }
            if !exact_used {
                stats.fixed_hessian_iterations += 1;
            }
            // backtracking line search (Armijo)
            let slope: f64 = g.iter().zip(&d).map(|(a, b)| a * b).sum();
            if !(slope < 0.0) {
                if exact_used {
                    exact_after = it + 3; // the exact Hessian was indefinite along d
                    continue;
                }
                return Err(PhysicsError::NotConverged {
                    solver: "quasistatic-newton",
                    iterations: it,
                    residual: res,
                    reason: "no descent direction".into(),
                });
            }
            let mut alpha = 1.0;
            let mut accepted = false;
            for _ in 0..40 {
                let trial: Vec<f64> = x.iter().zip(&d).map(|(a, b)| a + alpha * b).collect();
                let et = self.total_energy(&trial, r_hat, mu, ext);
                // Close to the minimum, energy differences drop below the round-off of E; there
                // the step is judged by the force residual instead.
                let roundoff = (et - e).abs() <= 1e-12 * e.abs().max(f64::MIN_POSITIVE);
                let ok = if roundoff {
                    let gt = self.gradient(&trial, r_hat, mu, ext);
                    let rt = crate::linalg::max_abs(&gt) / fscale;
                    rt < (1.0 - 1e-4 * alpha) * res
                } else {
                    et <= e + 1e-4 * alpha * slope
                };
                if ok {
                    x = trial;
                    e = et;
                    accepted = true;
                    break;
                }
                alpha *= 0.5;
            }
            // A full step that the definiteness fix made too short (a compressed region still
            // buckling: its true curvature is below the fixed Hessian's) is extended while the
            // energy keeps falling; otherwise such regions creep by one short step per
            // factorization.
            if accepted && alpha == 1.0 && p.extrapolate && !exact_used {
                for _ in 0..MAX_EXTRAPOLATIONS {
                    let a2 = 2.0 * alpha;
                    let trial: Vec<f64> = x
                        .iter()
                        .zip(&d)
                        .map(|(a, b)| a + (a2 - alpha) * b)
                        .collect();
                    let et = self.total_energy(&trial, r_hat, mu, ext);
                    if !(et < e) || (e - et).abs() <= 1e-12 * e.abs() {
                        break;
                    }
                    x = trial;
                    e = et;
                    alpha = a2;
                }
            }
            if !accepted {
                // at round-off level the energy cannot decrease any more
                if res <= 1e3 * p.tolerance {
                    stats.newton_iterations = it + 1;
                    stats.energy = self.energy_terms(&x, r_hat, mu);
                    stats.forward_seconds = t0.elapsed().as_secs_f64();
                    stats.converged = true;
                    return Ok(NewtonOutcome {
                        x,
                        stats,
                        last_exact,
                    });
                }
                return Err(PhysicsError::NotConverged {
                    solver: "quasistatic-newton",
                    iterations: it,
                    residual: res,
                    reason: "line search failed".into(),
                });
            }
            if std::env::var_os("COERCE_NEWTON_TRACE").is_some() {
                // the vertex with the largest residual acceleration, and how many exceed the
                // acceleration tolerance
                let acc: Vec<f64> = g
                    .chunks_exact(3)
                    .zip(&self.masses)
                    .map(|(f, m)| crate::linalg::max_abs(f) / m)
                    .collect();
                let worst = (0..acc.len()).max_by(|&a, &b| acc[a].total_cmp(&acc[b]));
                let over = p.acceleration_tolerance.map_or(0, |t| {
                    g.chunks_exact(3)
                        .zip(&self.masses)
                        .filter(|(f, &m)| !within_acceleration(f, m, t))
                        .count()
                });
                eprintln!(
                    "newton {it}: worst vertex {worst:?} at {:.3e} m/s², {over} over the tolerance",
                    worst.map_or(0.0, |w| acc[w])
                );
                eprintln!(
                    "newton {it}: res {res:.3e} alpha {alpha:.3e} exact {exact_used} E {e:.12e} factorizations {} cg {}",
                    stats.factorizations,
                    stats.cg_iterations
                );
            }
            if alpha < 1.0 {
                last_exact = None;
            }
        }
        if p.inexact_ok {
            stats.newton_iterations = p.max_iterations;
            stats.energy = self.energy_terms(&x, r_hat, mu);
            stats.forward_seconds = t0.elapsed().as_secs_f64();
            return Ok(NewtonOutcome {
                x,
                stats,
                last_exact: None,
            });
        }
        Err(PhysicsError::NotConverged {
            solver: "quasistatic-newton",
            iterations: p.max_iterations,
            residual: stats.residual,
            reason: "iteration limit".into(),
        })
    }
}
