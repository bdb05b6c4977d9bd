//! The result of a quasistatic solve, its figures, and the adjoint (Eq. 12–16).

use super::layer::QuasistaticLayer;
use crate::error::check_input;
use crate::linalg::{pcg, pcg_with, IncompleteLlt, Llt};
use crate::springs::{Curvature, EnergyTerms};
use crate::{PhysicsError, Result, SolverStatus};
use serde::Serialize;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::OnceLock;

/// Figures of one solve.
#[derive(Clone, Debug, Default, Serialize)]
pub struct QuasistaticStats {
    /// [`SolverStatus::Solved`], or [`SolverStatus::BudgetReached`] (only with
    /// [`super::OnIterationLimit::ReturnLast`]).
    pub status: SolverStatus,
    /// Newton iterations.
    pub newton_iterations: usize,
    /// Of which with the definiteness-fixed Hessian.
    pub fixed_hessian_iterations: usize,
    /// Numeric factorizations done.
    pub factorizations: usize,
    /// Total CG iterations (the PCG solvers).
    pub cg_iterations: usize,
    /// Incomplete Cholesky factorizations of the Newton steps' PCG (with an incomplete
    /// Cholesky [`super::QuasistaticParams::newton_preconditioner`]; shifted attempts that
    /// failed not counted).
    pub incomplete_factorizations: usize,
    /// With [`super::LinearSolver::Auto`]: the Newton iteration at which PCG was given up for
    /// Cholesky (`None`: PCG throughout, or another solver).
    pub switched_to_cholesky: Option<usize>,
    /// With [`super::LinearSolver::Auto`]: the relative force residual at which PCG was given
    /// up (where a solve within the budget failed, or the `cholesky_below` hint of
    /// [`super::Start`] that made it skip PCG). A later solve of a nearby problem can pass it
    /// as that hint.
    pub switched_at_residual: Option<f64>,
    /// Final relative force residual `‖∇E‖∞ / F`.
    pub residual: f64,
    /// Energy terms at the solution (the zero-length term included; serialized as the
    /// stats' own fields `stretching`, `compression`, `bending`, `axial`, `zero_length`).
    #[serde(flatten)]
    pub energy: EnergyTerms,
    /// Wall time, seconds.
    pub forward_seconds: f64,
}

impl QuasistaticStats {
    /// Whether the tolerance was reached (every status but
    /// [`SolverStatus::BudgetReached`]).
    pub fn converged(&self) -> bool {
        self.status.is_converged()
    }
}

/// Gradients returned by [`QuasistaticSolution::vjp`].
#[derive(Clone, Debug)]
pub struct QuasistaticGrad {
    /// `∂E/∂r̂` (flat).
    pub r_hat: Vec<f64>,
    /// `∂E/∂μ` for a global μ (the sum of the per-vertex terms).
    pub mu: f64,
    /// `∂E/∂μ_i` per vertex.
    pub mu_i: Vec<f64>,
    /// True when the exact Hessian at r* was used (exact gradients).
    pub exact_hessian: bool,
    /// How `H(r*) η = g` was solved.
    pub adjoint: AdjointSolve,
}

/// How the adjoint system `H(r*) η = g` was solved ([`QuasistaticSolution::vjp`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum AdjointSolve {
    /// CG preconditioned with the last Newton step's exact-Hessian factorization, in this many
    /// iterations.
    KeptFactor(usize),
    /// Block-Jacobi PCG, without a factorization, in this many iterations
    /// ([`super::QuasistaticParams::adjoint_pcg_tolerance`]).
    BlockJacobi(usize),
    /// PCG with an incomplete Cholesky factor of H(r*) ([`super::Preconditioner`]), without
    /// a factorization, in this many iterations.
    IncompleteCholesky(usize),
    /// A factorization of `H(r*)` (exact, or definiteness-fixed when the exact one is not
    /// positive definite: see [`QuasistaticGrad::exact_hessian`]).
    Factorization,
}

/// The result of [`QuasistaticLayer::forward`]; keeps what the adjoint needs.
pub struct QuasistaticSolution<'a> {
    pub(crate) layer: &'a QuasistaticLayer,
    /// The equilibrium r* (flat).
    pub r_star: Vec<f64>,
    /// Solver figures.
    pub stats: QuasistaticStats,
    pub(crate) r_hat: Vec<f64>,
    pub(crate) mu: Vec<f64>,
    /// Exact-Hessian factorization from the last Newton step, when it was taken close enough
    /// to r* to precondition the adjoint solve.
    pub(crate) last_exact: Option<Llt>,
    /// The residual reduction per block-Jacobi iteration's worth of work of the last Newton
    /// step's PCG solve, when it was one: predicts the cost of the adjoint by PCG.
    pub(crate) pcg_rate: Option<f64>,
    /// The adjoint by PCG did not converge once: factor from then on.
    pub(crate) pcg_failed: AtomicBool,
    /// The exact Hessian at r* (values), for the preconditioned adjoint solve.
    pub(crate) hessian_at_solution: OnceLock<Vec<f64>>,
    /// Its incomplete Cholesky factor (`None`: not at any shift), for the adjoint's PCG.
    pub(crate) incomplete: OnceLock<Option<IncompleteLlt>>,
    /// The incomplete factor of the Newton steps' last PCG solve, taken by the adjoint's
    /// preconditioner (instead of a factorization of H(r*)) when its level of fill is the
    /// adjoint's.
    pub(crate) newton_incomplete: std::sync::Mutex<Option<IncompleteLlt>>,
    /// A fresh factorization at r* (exact, or definiteness-fixed when the exact one is not
    /// positive definite).
    pub(crate) factor: OnceLock<Result<(Llt, bool)>>,
}

impl QuasistaticSolution<'_> {
    /// The μ_i used.
    pub fn mu(&self) -> &[f64] {
        &self.mu
    }

    fn hessian_factor(&self) -> Result<&(Llt, bool)> {
        let l = self.layer;
        let f = self.factor.get_or_init(|| {
            let (x, mu) = (&self.r_star, &self.mu);
            match l.factor_hessian(x, mu, Curvature::Exact, None) {
                Ok(f) => Ok((f, true)),
                Err(_) => Ok((
                    l.factor_hessian(x, mu, Curvature::DefinitenessFix, None)?,
                    false,
                )),
            }
        });
        f.as_ref()
            .map_err(|e| PhysicsError::Factorization(e.to_string()))
    }

    /// The exact Hessian at r* (values), assembled once.
    fn hessian_values(&self) -> &[f64] {
        let l = self.layer;
        self.hessian_at_solution
            .get_or_init(|| l.hessian_values(&self.r_star, &self.mu, Curvature::Exact, None))
    }

    /// Solves `H(r*) x = b`; returns `x`, whether H was the exact Hessian, and how. In order:
    /// - with the last Newton iterate's exact-Hessian factorization at hand (a matrix close to,
    ///   but not equal to, H(r*): using it directly left gradient errors of order 1e-5), CG on
    ///   the exact H(r*) preconditioned with it, which converges in a few iterations;
    /// - where the last Newton step was a PCG solve whose convergence rate predicts at most
    ///   [`QuasistaticLayer::adjoint_cg_budget`] block-Jacobi iterations' worth of work (an
    ///   IC(0) iteration counts [`super::IC_ITERATION_COST`]), PCG on H(r*)
    ///   to [`super::QuasistaticParams::adjoint_pcg_tolerance`], within 5/4 of that budget,
    ///   preconditioned by [`super::QuasistaticParams::adjoint_preconditioner`] (block
    ///   Jacobi where the incomplete factorization fails at every shift);
    /// - otherwise, or if CG does not get there, a fresh factorization at r*.
    fn hessian_solve(&self, b: &[f64]) -> Result<(Vec<f64>, bool, AdjointSolve)> {
        let l = self.layer;
        let p = &l.params;
        if let Some(f) = &self.last_exact {
            let (x, info) = pcg_with(
                &l.model.pattern,
                self.hessian_values(),
                b,
                p.adjoint_tolerance,
                p.adjoint_cg_iterations,
                |r, z| {
                    z.copy_from_slice(r);
                    l.symbolic.solve_in_place(f, z);
                },
            );
            if !info.breakdown && info.residual <= p.adjoint_tolerance {
                return Ok((x, true, AdjointSolve::KeptFactor(info.iterations)));
            }
        } else if let Some((x, how)) = self.pcg_solve(b) {
            return Ok((x, true, how));
        }
        let (f, exact) = self.hessian_factor()?;
        let mut x = b.to_vec();
        l.symbolic.solve_in_place(f, &mut x);
        Ok((x, *exact, AdjointSolve::Factorization))
    }

    /// The adjoint by PCG on the exact H(r*), and how it was solved, when the forward pass's
    /// last PCG solve predicts that block Jacobi converges within the budget
    /// (`None`: not tried, or it did not converge).
    fn pcg_solve(&self, b: &[f64]) -> Option<(Vec<f64>, AdjointSolve)> {
        let l = self.layer;
        let tol = l.params.adjoint_pcg_tolerance;
        let budget = l.adjoint_cg_budget;
        let rate = self.pcg_rate?;
        let predicted = tol.ln() / rate.ln();
        if !(predicted <= budget as f64) || self.pcg_failed.load(Ordering::Relaxed) {
            return None;
        }
        // the prediction is good to about ±20 % (ten network outputs of the `paper` shirt)
        let limit = budget + budget / 4;
        let (pattern, h) = (&l.model.pattern, self.hessian_values());
        let incomplete = l
            .params
            .adjoint_preconditioner
            .fill_level()
            .and_then(|level| {
                let sym = l.incomplete_symbolic(level);
                self.incomplete
                    .get_or_init(|| {
                        let kept = self.newton_incomplete.lock().map(|mut k| k.take()).ok();
                        match kept.flatten() {
                            Some(mut f) if f.level() == level => {
                                f.set_matrix(pattern, sym, h);
                                Some(f)
                            }
                            _ => IncompleteLlt::new(pattern, sym, h),
                        }
                    })
                    .as_ref()
                    .map(|f| (f, sym))
            });
        let (x, info, how): (_, _, fn(usize) -> AdjointSolve) = match incomplete {
            Some((ic, sym)) => {
                let (x, info) = ic.pcg(sym, b, tol, limit);
                (x, info, AdjointSolve::IncompleteCholesky)
            }
            None => {
                let (x, info) = pcg(pattern, h, b, tol, limit);
                (x, info, AdjointSolve::BlockJacobi)
            }
        };
        if info.breakdown || !(info.residual <= tol) {
            self.pcg_failed.store(true, Ordering::Relaxed);
            return None;
        }
        Some((x, how(info.iterations)))
    }

    /// The adjoint (Eq. 14–16): one solve `H η = g` with the Hessian at r*, then the
    /// gradients for r̂, the global μ and every μ_i.
    pub fn vjp(&self, g: &[f64]) -> Result<QuasistaticGrad> {
        let l = self.layer;
        check_input("dE/dr*", g, 3 * l.model.n)?;
        let (eta, exact, adjoint) = self.hessian_solve(g)?;
        tracing::trace!("adjoint: {adjoint:?}");
        let mut r_hat = vec![0.0; eta.len()];
        let mut mu_i = vec![0.0; l.model.n];
        for i in 0..l.model.n {
            let m = l.masses[i];
            let mut d = 0.0;
            for a in 0..3 {
                let k = 3 * i + a;
                r_hat[k] = self.mu[i] * m * eta[k];
                d += (self.r_star[k] - self.r_hat[k]) * eta[k];
            }
            mu_i[i] = -m * d;
        }
        Ok(QuasistaticGrad {
            mu: mu_i.iter().sum(),
            r_hat,
            mu_i,
            exact_hessian: exact,
            adjoint,
        })
    }

    /// Jacobian–vector product: `dr* = H⁻¹ (diag(μ m) dr̂ − diag(m (r* − r̂)) dμ)` for
    /// perturbations `dr_hat` (flat) and `dmu` (per vertex).
    pub fn jvp(&self, dr_hat: &[f64], dmu: &[f64]) -> Result<Vec<f64>> {
        let l = self.layer;
        check_input("dr_hat", dr_hat, 3 * l.model.n)?;
        check_input("dmu", dmu, l.model.n)?;
        let y: Vec<f64> = (0..dr_hat.len())
            .map(|k| {
                let i = k / 3;
                l.masses[i] * (self.mu[i] * dr_hat[k] - dmu[i] * (self.r_star[k] - self.r_hat[k]))
            })
            .collect();
        Ok(self.hessian_solve(&y)?.0)
    }
}
