//! Newton–Raphson with a backtracking line search on E.
//!
//! Far from the solution the Newton matrix is the definiteness-fixed Hessian (Teran et al.
//! 2005: compressed springs lose their negative transverse stiffness), which is always SPD
//! thanks to the zero-length springs. Closer to it (relative residual below
//! [`super::QuasistaticParams::exact_factor_below`] for a step by factorization, below
//! [`super::QuasistaticParams::exact_cg_below`] for a step by CG) the exact Hessian is tried,
//! for quadratic convergence; if it is not positive definite the fixed one is used again
//! ([`direction`]). An accepted full step with the fixed Hessian is extended by doubling
//! while the energy keeps falling ([`line_search`]): in compressed regions that still have to
//! buckle, the fixed Hessian's curvature is too high and its steps too short.
//!
//! The driver, [`QuasistaticLayer::newton`], is a loop of: gradient and convergence test,
//! direction, line search, extrapolation. Every iteration is logged at trace level.

mod direction;
mod line_energy;
mod line_search;

use super::layer::{Ext, QuasistaticLayer};
use super::params::{OnIterationLimit, Preconditioner};
use super::solution::QuasistaticStats;
use crate::linalg::{max_abs, IncompleteLlt, Llt};
use crate::{PhysicsError, Result, SolverStatus};
use std::time::Instant;

/// A step whose line search fails is accepted as converged when the residual is within this
/// factor of the tolerance: at round-off level the energy cannot decrease any more.
const ROUNDOFF_ACCEPT: f64 = 1e3;

/// The fixed data of one solve.
pub(crate) struct Problem<'a> {
    pub r_hat: &'a [f64],
    pub mu: &'a [f64],
    pub ext: Ext<'a>,
    /// The force scale of the convergence test.
    pub fscale: f64,
}

/// The state of the Newton iterations.
pub(crate) struct Iterate {
    pub x: Vec<f64>,
    /// E(x).
    pub e: f64,
    pub stats: QuasistaticStats,
    /// The last step's exact-Hessian factor, kept for the adjoint.
    pub last_exact: Option<Llt>,
    /// Iteration at which the exact Hessian may be tried again after it failed.
    pub exact_after: usize,
    /// The factorization kept as a preconditioner ([`super::LinearSolver::CholeskyReuse`]).
    pub reused: Option<Llt>,
    /// The relative shift of [`super::NewtonMatrix::ShiftedExact`], adapted across iterations.
    pub tau: f64,
    /// [`super::LinearSolver::Auto`]: still on PCG.
    pub auto_pcg: bool,
    /// [`super::LinearSolver::Auto`]: steps far from r* redone by Cholesky so far.
    pub auto_retried: usize,
    /// The last step's PCG solve, `(iterations, relative residual, preconditioner)`; `None`
    /// when it was solved by a factorization.
    pub last_pcg: Option<(usize, f64, Preconditioner)>,
    /// The incomplete factor of an earlier step's Newton matrix, kept as the preconditioner
    /// of the next steps' PCG.
    pub incomplete: Option<KeptIncomplete>,
}

/// An incomplete Cholesky factor kept across Newton steps ([`Iterate::incomplete`]).
pub(crate) struct KeptIncomplete {
    pub factor: IncompleteLlt,
    /// `ln` of the residual reduction per CG iteration of the solve right after the factor
    /// was made (negative).
    pub fresh_rate: f64,
    /// The steps solved with it since it was made.
    pub reuses: usize,
    /// Their CG iterations over what the fresh factor's rate predicts, summed.
    pub extra: f64,
    /// The next step factors afresh: the last reuse's extra iterations exceeded the mean cost
    /// per step since the factorization (the factorization and the extra iterations).
    pub stale: bool,
}

impl KeptIncomplete {
    /// Records a solve with the kept factor that took `extra` iterations over the fresh
    /// factor's prediction, `factorization` the cost of a new factor (in iterations).
    pub fn record(&mut self, extra: f64, factorization: f64) {
        self.reuses += 1;
        self.extra += extra;
        self.stale = extra > (factorization + self.extra) / (self.reuses + 1) as f64;
    }
}

/// The result of the iterations.
pub(crate) struct NewtonOutcome {
    pub x: Vec<f64>,
    pub stats: QuasistaticStats,
    pub last_exact: Option<Llt>,
    /// The residual reduction per block-Jacobi iteration's worth of work of the last step's
    /// PCG solve.
    pub pcg_rate: Option<f64>,
    /// The incomplete factor that preconditioned the last step's PCG, when it was kept
    /// ([`Iterate::incomplete`]): the adjoint's preconditioner at the same level of fill.
    pub last_incomplete: Option<IncompleteLlt>,
}

/// Whether the force `f` on a vertex of mass `m` is within the acceleration tolerance `a`
/// ([`super::QuasistaticParams::acceleration_tolerance`]) in every component; false for NaN.
fn within_acceleration(f: &[f64], m: f64, a: f64) -> bool {
    f.iter().all(|v| v.abs() <= a * m)
}

/// The residual reduction per block-Jacobi iteration's worth of work of a CG solve that
/// reached relative residual `r` in `k` iterations of `cost` each
/// ([`Preconditioner::iteration_cost`]); `None` when that says nothing (no iteration, or no
/// reduction).
fn rate(k: usize, r: f64, cost: f64) -> Option<f64> {
    (k > 0 && r > 0.0 && r < 1.0).then(|| r.powf(1.0 / (k as f64 * cost)))
}

fn failure(status: SolverStatus, iterations: usize, residual: f64) -> PhysicsError {
    PhysicsError::NotConverged {
        solver: "quasistatic-newton",
        status,
        iterations,
        residual,
    }
}

impl QuasistaticLayer {
    /// Minimizes E from `init` (see the module documentation).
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
        let pb = Problem {
            r_hat,
            mu,
            ext,
            fscale: self.force_scale_of(mu).max(f64::MIN_POSITIVE),
        };
        let mut s = self.start(&pb, init);
        for it in 0..p.max_iterations {
            let g = self.gradient(&s.x, r_hat, mu, ext);
            // NaN-propagating: a fold with f64::max would skip a NaN force and call the solve
            // done
            let res = max_abs(&g) / pb.fscale;
            s.stats.residual = res;
            if !res.is_finite() {
                return Err(PhysicsError::NonFinite(format!(
                    "force residual at Newton iteration {it}"
                )));
            }
            if self.converged(&g, res) {
                return Ok(self.finish(&pb, s, it, t0, SolverStatus::Solved));
            }
            if let Some(h) = cholesky_below {
                self.apply_hint(&mut s, it, res, h);
            }
            let step = self.direction(&pb, &mut s, &g, res, it)?;
            if !step.exact {
                s.stats.fixed_hessian_iterations += 1;
            }
            let slope: f64 = g.iter().zip(&step.d).map(|(a, b)| a * b).sum();
            if !(slope < 0.0) {
                if step.exact {
                    // the exact Hessian was indefinite along d
                    s.exact_after = it + p.exact_retry_after;
                    continue;
                }
                return Err(failure(SolverStatus::NoDescentDirection, it, res));
            }
            let line = self.line_energy(&pb, &s.x, &step.d);
            let found = self.line_search(&pb, &mut s, &step.d, (slope, res), line.as_ref());
            let Some(mut alpha) = found else {
                if res <= ROUNDOFF_ACCEPT * p.tolerance {
                    return Ok(self.finish(&pb, s, it + 1, t0, SolverStatus::Solved));
                }
                return Err(failure(SolverStatus::LineSearchFailed, it, res));
            };
            if alpha == 1.0 && p.extrapolate && !step.exact {
                alpha = self.extrapolate(&pb, &mut s, &step.d, line.as_ref());
            }
            self.trace_iteration(&g, it, res, alpha, step.exact, &s);
            if alpha < 1.0 {
                s.last_exact = None;
            }
        }
        match p.on_iteration_limit {
            OnIterationLimit::ReturnLast => {
                s.last_exact = None;
                let status = SolverStatus::BudgetReached;
                Ok(self.finish(&pb, s, p.max_iterations, t0, status))
            }
            OnIterationLimit::Fail => Err(failure(
                SolverStatus::IterationLimit,
                p.max_iterations,
                s.stats.residual,
            )),
        }
    }

    /// The state at `init`, degenerate springs nudged apart.
    fn start(&self, pb: &Problem, init: &[f64]) -> Iterate {
        let mut x = init.to_vec();
        self.nudge_degenerate(&mut x);
        let e = self.total_energy(&x, pb.r_hat, pb.mu, pb.ext);
        Iterate {
            x,
            e,
            stats: QuasistaticStats::default(),
            last_exact: None,
            exact_after: 0,
            reused: None,
            tau: self.params.shift_initial,
            auto_pcg: true,
            auto_retried: 0,
            last_pcg: None,
            incomplete: None,
        }
    }

    /// The outcome after `iterations`, with `status`.
    fn finish(
        &self,
        pb: &Problem,
        s: Iterate,
        iterations: usize,
        t0: Instant,
        status: SolverStatus,
    ) -> NewtonOutcome {
        let mut stats = s.stats;
        stats.newton_iterations = iterations;
        stats.energy = self.energy_terms(&s.x, pb.r_hat, pb.mu);
        stats.forward_seconds = t0.elapsed().as_secs_f64();
        stats.status = status;
        let last_incomplete = match s.last_pcg {
            // a factor made at the last step or the one before: of a matrix close to H(r*)
            Some((_, _, pc)) if pc == self.params.newton_preconditioner => {
                s.incomplete.filter(|k| k.reuses <= 1).map(|k| k.factor)
            }
            _ => None,
        };
        NewtonOutcome {
            x: s.x,
            stats,
            last_exact: s.last_exact,
            last_incomplete,
            pcg_rate: s
                .last_pcg
                .and_then(|(k, r, pc)| rate(k, r, pc.iteration_cost())),
        }
    }

    /// The convergence test: the force residual, or every vertex's acceleration.
    fn converged(&self, g: &[f64], res: f64) -> bool {
        match self.params.acceleration_tolerance {
            Some(a) => g
                .chunks_exact(3)
                .zip(&self.masses)
                .all(|(f, &m)| within_acceleration(f, m, a)),
            None => res <= self.params.tolerance,
        }
    }

    /// [`super::Start::cholesky_below`]: where PCG ran out of its budget on a nearby problem,
    /// skip the attempt.
    fn apply_hint(&self, s: &mut Iterate, it: usize, res: f64, below: f64) {
        if self.params.solver == super::LinearSolver::Auto && s.auto_pcg && res <= below {
            s.auto_pcg = false;
            s.stats.switched_to_cholesky = Some(it);
            s.stats.switched_at_residual = Some(below);
        }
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

    /// Logs one accepted step at trace level: the residual, the step, the Hessian used, the
    /// energy, and the vertex with the largest residual acceleration.
    fn trace_iteration(
        &self,
        g: &[f64],
        it: usize,
        res: f64,
        alpha: f64,
        exact: bool,
        s: &Iterate,
    ) {
        if !tracing::enabled!(tracing::Level::TRACE) {
            return;
        }
        let acc: Vec<f64> = g
            .chunks_exact(3)
            .zip(&self.masses)
            .map(|(f, m)| max_abs(f) / m)
            .collect();
        let worst = (0..acc.len()).max_by(|&a, &b| acc[a].total_cmp(&acc[b]));
        let over = self.params.acceleration_tolerance.map_or(0, |t| {
            g.chunks_exact(3)
                .zip(&self.masses)
                .filter(|(f, &m)| !within_acceleration(f, m, t))
                .count()
        });
        tracing::trace!(
            "newton {it}: worst vertex {worst:?} at {:.3e} m/s², {over} over the tolerance",
            worst.map_or(0.0, |w| acc[w])
        );
        tracing::trace!(
            "newton {it}: res {res:.3e} alpha {alpha:.3e} exact {exact} E {:.12e} factorizations {} cg {} incomplete {}",
            s.e,
            s.stats.factorizations,
            s.stats.cg_iterations,
            s.stats.incomplete_factorizations
        );
    }
}
