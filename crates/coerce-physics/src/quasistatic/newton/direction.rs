//! The Newton direction `d = −H⁻¹ g` of one iteration, by the linear solver the parameters
//! name: PCG (block Jacobi or IC(0)), a fresh sparse Cholesky factorization (exact Hessian
//! when tried and positive definite, a shifted exact Hessian, or the definiteness fix), or CG
//! preconditioned with a kept factorization.

use super::super::params::{LinearSolver, NewtonMatrix, Preconditioner};
use super::super::QuasistaticLayer;
use super::{Iterate, KeptIncomplete, Problem};
use crate::linalg::{pcg, pcg_with, IncompleteLlt, IncompleteSymbolic, Llt, PcgInfo};
use crate::springs::Curvature;
use crate::Result;

/// The inexact-Newton CG tolerance is `min(CG_FORCING_MAX, √res)`, at least `CG_FORCING_MIN`.
const CG_FORCING_MAX: f64 = 0.5;
/// See [`CG_FORCING_MAX`].
const CG_FORCING_MIN: f64 = 1e-12;

/// A search direction, and whether it was solved with the exact Hessian.
pub(crate) struct Step {
    pub d: Vec<f64>,
    pub exact: bool,
}

/// Whether this iteration tries the exact Hessian: in a step by CG (truncated at negative
/// curvature: always a descent direction), and in a step that factors (Cholesky, or the CG of
/// `CholeskyReuse` that falls back to a factorization), where an indefinite matrix costs a
/// whole factorization.
#[derive(Clone, Copy)]
struct Tries {
    exact_cg: bool,
    exact_factor: bool,
}

impl QuasistaticLayer {
    /// The direction of iteration `it` at residual `res` (see the module documentation).
    pub(crate) fn direction(
        &self,
        pb: &Problem,
        s: &mut Iterate,
        g: &[f64],
        res: f64,
        it: usize,
    ) -> Result<Step> {
        let p = &self.params;
        let tries = Tries {
            exact_cg: it >= s.exact_after && res < p.exact_cg_below,
            exact_factor: it >= s.exact_after && res < p.exact_factor_below,
        };
        let rhs: Vec<f64> = g.iter().map(|v| -v).collect();
        let cg_tol = CG_FORCING_MAX.min(res.sqrt()).max(CG_FORCING_MIN);
        s.last_pcg = None;
        if let Some(d) = self.pcg_direction(pb, s, &rhs, cg_tol, (res, it), tries.exact_cg) {
            s.last_exact = None;
            return Ok(Step {
                d,
                exact: tries.exact_cg,
            });
        }
        match p.solver {
            LinearSolver::CholeskyReuse => self.reuse_direction(pb, s, rhs, cg_tol, it, tries),
            // Cholesky, or Auto once it has switched (Pcg always has a step)
            _ => {
                let (f, exact) = self.fresh_factor(pb, s, it, tries)?;
                let mut d = rhs;
                self.newton_solve(&f, &mut d);
                let keep = exact && res <= p.keep_factor_below && self.lumped.is_none();
                s.last_exact = keep.then_some(f);
                Ok(Step { d, exact })
            }
        }
    }

    /// PCG: [`LinearSolver::Pcg`] with up to its iteration limit; [`LinearSolver::Auto`]
    /// within its budget, and when that is not enough (`None`), Cholesky for this step, and
    /// for good close to r* ([`super::super::QuasistaticParams::auto_final_below`]).
    fn pcg_direction(
        &self,
        pb: &Problem,
        s: &mut Iterate,
        rhs: &[f64],
        cg_tol: f64,
        (res, it): (f64, usize),
        exact: bool,
    ) -> Option<Vec<f64>> {
        let p = &self.params;
        let cap = match p.solver {
            LinearSolver::Pcg => p.pcg_max_iterations,
            LinearSolver::Auto if s.auto_pcg => self.auto_cg_budget,
            _ => return None,
        };
        let vals = self.hessian_values(&s.x, pb.mu, Curvature::exact_if(exact), pb.ext);
        let (sol, info, pc) = self.newton_pcg(s, &vals, rhs, cg_tol, cap);
        s.stats.cg_iterations += info.iterations;
        if p.solver == LinearSolver::Pcg || info.breakdown || info.residual <= cg_tol {
            s.last_pcg = (!info.breakdown).then_some((info.iterations, info.residual, pc));
            return Some(sol);
        }
        // out of budget: this step by Cholesky; the remaining ones too close to r* (or after
        // too many such steps)
        if res <= p.auto_final_below || s.auto_retried >= p.auto_retries {
            s.auto_pcg = false;
            s.stats.switched_to_cholesky = Some(it);
            s.stats.switched_at_residual = Some(res);
        } else {
            s.auto_retried += 1;
        }
        None
    }

    /// PCG on the Newton matrix `vals` with
    /// [`super::super::QuasistaticParams::newton_preconditioner`] (block Jacobi where the
    /// incomplete factorization fails at every shift), within `cap` block-Jacobi iterations'
    /// worth of work for [`LinearSolver::Auto`] (`cap` iterations for [`LinearSolver::Pcg`]);
    /// the solution, the solve's figures and its preconditioner. An incomplete factor is
    /// kept for the next steps ([`Self::kept_incomplete_pcg`]).
    fn newton_pcg(
        &self,
        s: &mut Iterate,
        vals: &[f64],
        rhs: &[f64],
        tol: f64,
        cap: usize,
    ) -> (Vec<f64>, PcgInfo, Preconditioner) {
        let p = &self.params;
        let pattern = &self.model.pattern;
        let pc = p.newton_preconditioner;
        let Some(level) = pc.fill_level() else {
            let (x, info) = pcg(pattern, vals, rhs, tol, cap);
            return (x, info, pc);
        };
        let ic_cap = match p.solver {
            LinearSolver::Pcg => cap,
            _ => ((cap as f64 / pc.iteration_cost()).ceil() as usize).max(1),
        };
        let sym = self.incomplete_symbolic(level);
        if let Some(found) = self.kept_incomplete_pcg(s, sym, vals, rhs, tol, ic_cap) {
            return (found.0, found.1, pc);
        }
        let Some(factor) = IncompleteLlt::new(pattern, sym, vals) else {
            let (x, info) = pcg(pattern, vals, rhs, tol, cap);
            return (x, info, Preconditioner::BlockJacobi);
        };
        s.stats.incomplete_factorizations += 1;
        let (x, info) = factor.pcg(sym, rhs, tol, ic_cap);
        let converged = !info.breakdown && info.residual <= tol;
        if p.reuse_incomplete_factor && converged && info.iterations > 0 && info.residual > 0.0 {
            s.incomplete = Some(KeptIncomplete {
                factor,
                fresh_rate: info.residual.ln() / info.iterations as f64,
                reuses: 0,
                extra: 0.0,
                stale: false,
            });
        }
        (x, info, pc)
    }

    /// PCG on `vals` preconditioned with the incomplete factor kept from an earlier Newton
    /// step, when there is one and it is not stale; `None` (the step factors afresh) when
    /// there is none, or CG with it does not converge within `cap` iterations nor within the
    /// fresh factor's iterations plus a factorization's worth
    /// ([`Preconditioner::factorization_cost`]). It goes stale when a solve's extra iterations
    /// over the fresh factor's rate exceed the mean cost per step since the factorization
    /// ([`KeptIncomplete::record`]: refactor when the marginal cost exceeds the average).
    fn kept_incomplete_pcg(
        &self,
        s: &mut Iterate,
        sym: &IncompleteSymbolic,
        vals: &[f64],
        rhs: &[f64],
        tol: f64,
        cap: usize,
    ) -> Option<(Vec<f64>, PcgInfo)> {
        let pc = self.params.newton_preconditioner;
        let mut kept = s.incomplete.take().filter(|k| !k.stale)?;
        kept.factor.set_matrix(&self.model.pattern, sym, vals);
        let fresh = tol.ln() / kept.fresh_rate;
        let limit = cap.min((fresh + pc.factorization_cost()).ceil() as usize);
        let (x, info) = kept.factor.pcg(sym, rhs, tol, limit);
        if !info.breakdown && !(info.residual <= tol) {
            // not worth it: these iterations are lost, the step factors afresh
            s.stats.cg_iterations += info.iterations;
            return None;
        }
        if !info.breakdown {
            let predicted = info.residual.max(f64::MIN_POSITIVE).ln() / kept.fresh_rate;
            kept.record(info.iterations as f64 - predicted, pc.factorization_cost());
        }
        s.incomplete = Some(kept);
        Some((x, info))
    }

    /// [`LinearSolver::CholeskyReuse`]: CG preconditioned with the kept factorization, a fresh
    /// one (kept from then on) when CG does not converge within its budget.
    fn reuse_direction(
        &self,
        pb: &Problem,
        s: &mut Iterate,
        rhs: Vec<f64>,
        cg_tol: f64,
        it: usize,
        tries: Tries,
    ) -> Result<Step> {
        let mut found = None;
        if let Some(f) = &s.reused {
            let curvature = Curvature::exact_if(tries.exact_factor);
            let vals = self.hessian_values(&s.x, pb.mu, curvature, pb.ext);
            let (sol, info) = pcg_with(
                &self.model.pattern,
                &vals,
                &rhs,
                cg_tol,
                self.params.reuse_cg_iterations,
                |r, z| {
                    z.copy_from_slice(r);
                    self.newton_solve(f, z);
                },
            );
            s.stats.cg_iterations += info.iterations;
            if !info.breakdown && info.residual <= cg_tol {
                found = Some(Step {
                    d: sol,
                    exact: tries.exact_factor,
                });
            }
        }
        s.last_exact = None;
        if let Some(step) = found {
            return Ok(step);
        }
        let (f, exact) = self.fresh_factor(pb, s, it, tries)?;
        let mut d = rhs;
        self.newton_solve(&f, &mut d);
        s.reused = Some(f);
        Ok(Step { d, exact })
    }

    /// A fresh factorization: the exact Hessian when it is tried and positive definite, a
    /// shifted exact Hessian ([`NewtonMatrix::ShiftedExact`]) far from the solution, the
    /// definiteness-fixed one otherwise. Whether it is the exact Hessian.
    fn fresh_factor(
        &self,
        pb: &Problem,
        s: &mut Iterate,
        it: usize,
        tries: Tries,
    ) -> Result<(Llt, bool)> {
        let p = &self.params;
        let shifted = p.newton_matrix == NewtonMatrix::ShiftedExact && self.lumped.is_none();
        if shifted && !tries.exact_factor {
            if let Some(f) = self.shifted_factor(pb, s) {
                return Ok((f, false));
            }
            // no SPD shift found: the definiteness fix below
        }
        if tries.exact_factor {
            s.stats.factorizations += 1;
            if let Ok(f) = self.newton_factor(&s.x, pb.mu, Curvature::Exact, pb.ext) {
                return Ok((f, true));
            }
            s.exact_after = it + p.exact_retry_after;
        }
        s.stats.factorizations += 1;
        self.newton_factor(&s.x, pb.mu, Curvature::DefinitenessFix, pb.ext)
            .map(|f| (f, false))
    }

    /// The exact Hessian plus the smallest shift `τ·diag(k_i)` found SPD, `τ` adapted across
    /// iterations (÷3 after a success, ×10 after a failure), up to
    /// [`super::super::QuasistaticParams::shift_tries`] tries.
    fn shifted_factor(&self, pb: &Problem, s: &mut Iterate) -> Option<Llt> {
        let p = &self.params;
        let base = self.hessian_values(&s.x, pb.mu, Curvature::Exact, pb.ext);
        for _ in 0..p.shift_tries {
            let mut v = base.clone();
            let t = s.tau;
            for i in 0..self.model.n {
                self.model
                    .pattern
                    .add_diag_scalar(&mut v, i, t * self.vertex_stiffness[i]);
            }
            s.stats.factorizations += 1;
            if let Ok(f) = self.symbolic.factor(&v) {
                s.tau = (t / 3.0).max(p.shift_min);
                return Some(f);
            }
            s.tau = t * 10.0;
        }
        None
    }
}
