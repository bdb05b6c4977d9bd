//! The forward solve: the driver over the named steps (scale, working set or every edge,
//! interior point, polish, tighten, unscale, figures).

use super::active_set::Outcome;
use super::cone;
use super::ipm::{IpmState, Work};
use super::layer::InextensibilityLayer;
use super::polish::check::PolishFailure;
use super::polish::Polished;
use super::solution::{Derivative, InextensibleSolution, InextensibleStats};
use crate::error::check_input;
use crate::{PhysicsError, Result, SolverStatus};
use std::sync::OnceLock;
use std::time::Instant;

/// An input whose largest relative violation is at most this is returned unchanged.
const FEASIBLE_INPUT: f64 = 1e-12;

/// The result of one solve on a layer's edges (scaled units).
pub(crate) struct Core {
    pub x: Vec<f64>,
    pub deriv: Derivative,
    pub st: IpmState,
    /// Polish rounds and the KKT residual, when polished.
    pub polish: Option<(usize, f64)>,
}

impl Core {
    fn polished(p: Polished, st: IpmState, work: &Work) -> Core {
        let kkt = p.constraint_residual.max(p.stationarity);
        Core {
            x: p.x.clone(),
            deriv: Derivative::Active {
                x: p.x,
                active: p.active,
                pattern: p.pattern,
                kept: p.kept,
            },
            polish: Some((work.polish_rounds, kkt)),
            st,
        }
    }

    fn interior(mut st: IpmState) -> Core {
        let nt =
            st.s.iter()
                .zip(&st.z)
                .map(|(s, z)| cone::Nt::new(s, z))
                .collect();
        let z0 = st.z.iter().map(|z| z[0]).collect();
        let x = std::mem::take(&mut st.x);
        let factor = st.factor.take();
        Core {
            x,
            deriv: Derivative::Interior(nt, z0, factor),
            polish: None,
            st,
        }
    }
}

impl InextensibilityLayer {
    /// Projects the prediction `r_hat` (flat, `3n`) onto the inextensible set (Eq. 1).
    ///
    /// An input that already satisfies every constraint (within 1e-12 relative) comes back
    /// unchanged. A solver failure is an error value.
    pub fn forward(&self, r_hat: &[f64]) -> Result<InextensibleSolution<'_>> {
        check_input("r_hat", r_hat, 3 * self.n)?;
        let t0 = Instant::now();
        let input_violation = self.max_violation(r_hat);
        if input_violation <= FEASIBLE_INPUT {
            return Ok(self.identity(r_hat, input_violation, t0));
        }
        let (xh, c) = self.scale(r_hat);
        let mut work = Work::default();
        let outcome = match self.params.active_set.enabled {
            true => Some(self.solve_active_set(&xh, &mut work)?),
            false => None,
        };
        let (core, working_set_edges) = match outcome {
            Some(Outcome::Certified(core)) => (core, 0),
            Some(Outcome::GaveUp(start)) => self.solve_interior(&xh, Some(start), &mut work)?,
            Some(Outcome::NotTried(start)) => (
                self.solve_core(&xh, Some(start), &mut work)?,
                self.edges.len(),
            ),
            None => self.solve_interior(&xh, None, &mut work)?,
        };
        let mut stats = self.solve_stats(&core, &work, working_set_edges);
        stats.input_max_violation = input_violation;
        let r_star = self.unscale(&core.x, c);
        if r_star.iter().any(|v| !v.is_finite()) {
            return Err(PhysicsError::NotConverged {
                solver: "coerce-ipm",
                status: SolverStatus::NumericalError,
                iterations: stats.iterations,
                residual: stats.primal_residual,
            });
        }
        stats.max_violation = self.max_violation(&r_star);
        stats.active_constraints = self.count_active(&r_star);
        stats.objective = self.objective(&r_star, r_hat);
        stats.forward_seconds = t0.elapsed().as_secs_f64();
        Ok(InextensibleSolution {
            layer: self,
            r_star,
            stats,
            deriv: core.deriv,
            factor: OnceLock::new(),
        })
    }

    /// The interior point and its polish, on a working set or every edge (from `start` where
    /// given, restricted to the working set's edges there, else its cold start); the edges of
    /// the last problem solved.
    fn solve_interior(
        &self,
        xh: &[f64],
        start: Option<IpmState>,
        work: &mut Work,
    ) -> Result<(Core, usize)> {
        let core = match self.params.working_set.enabled {
            true => self.solve_working_set(xh, start.as_ref(), work)?,
            false => None,
        };
        Ok(match core {
            Some(core) => (core, work.working_set_edges),
            None => (self.solve_core(xh, start, work)?, self.edges.len()),
        })
    }

    /// `sᵀz / f(x)`: a bound on the interior point's relative distance to the optimal
    /// objective (the primal residual being at round-off).
    pub(crate) fn relative_gap(&self, xh: &[f64], st: &IpmState) -> f64 {
        let f: f64 = (0..3 * self.n)
            .map(|k| 0.5 * self.k[k / 3] * (st.x[k] - xh[k]).powi(2))
            .sum();
        st.gap * self.edges.len() as f64 / f.max(f64::MIN_POSITIVE)
    }

    /// The solution of a feasible input: r* = r̂.
    fn identity(&self, r_hat: &[f64], violation: f64, t0: Instant) -> InextensibleSolution<'_> {
        let stats = InextensibleStats {
            status: SolverStatus::AlreadyFeasible,
            input_max_violation: violation,
            max_violation: violation,
            active_constraints: self.count_active(r_hat),
            forward_seconds: t0.elapsed().as_secs_f64(),
            ..Default::default()
        };
        InextensibleSolution {
            layer: self,
            r_star: r_hat.to_vec(),
            stats,
            deriv: Derivative::Identity,
            factor: OnceLock::new(),
        }
    }

    /// The solver's figures of a solve (those of the solution are filled in by the caller).
    fn solve_stats(&self, core: &Core, work: &Work, working_set_edges: usize) -> InextensibleStats {
        let (status, polish_iterations, kkt_residual) = match core.polish {
            Some((rounds, kkt)) => (SolverStatus::Polished, rounds, kkt),
            None => (SolverStatus::InteriorPointOnly, 0, 0.0),
        };
        InextensibleStats {
            status,
            polish_iterations,
            kkt_residual,
            working_set_rounds: work.working_set_rounds,
            working_set_edges,
            iterations: core.st.iterations,
            factorizations: work.factorizations,
            solves: work.solves,
            polish_factorizations: work.polish_factorizations,
            polish_solves: work.polish_solves,
            active_set_iterations: work.active_set_iterations,
            primal_residual: core.st.primal_residual,
            dual_residual: core.st.dual_residual,
            gap: core.st.gap,
            ..Default::default()
        }
    }

    /// Interior point to a moderate tolerance, then the active-set polish; if the polish cannot
    /// certify the KKT conditions, the interior point is the answer once its relative gap is
    /// at most [`super::IpmParams::answer_gap`] where no polish was tried yet (an active set
    /// the interior point has not identified), and otherwise resumes tighter
    /// ([`super::IpmParams::tightening`]) and retries, down to
    /// [`super::IpmParams::tightest_tolerance`], whose interior point is then the answer.
    /// After a polish that did not converge (a degenerate active set), the polish is tried
    /// again only at the tightest tolerance; above it, no polish is tried while the active
    /// set is not identified ([`super::PolishParams::max_ambiguous_fraction`]).
    pub(crate) fn solve_core(
        &self,
        xh: &[f64],
        start: Option<IpmState>,
        work: &mut Work,
    ) -> Result<Core> {
        let p = &self.params.ipm;
        let mut tight = Tightening::new(p.tolerance, p.gap_tolerance);
        let t_ipm = Instant::now();
        let mut st = self.ipm(xh, tight.tol, tight.gap_tol, start, work)?;
        tracing::debug!(
            "ipm on {} edges: {:.1} ms",
            self.edges.len(),
            t_ipm.elapsed().as_secs_f64() * 1e3
        );
        loop {
            if let Some(polished) = self.try_polish(xh, &st, &mut tight, work) {
                return Ok(Core::polished(polished, st, work));
            }
            if self.interior_answer(xh, &st, &tight) {
                return Ok(Core::interior(st));
            }
            tight.tol *= p.tightening;
            tight.gap_tol *= p.tightening;
            st = self.ipm(xh, tight.tol, tight.gap_tol, Some(st), work)?;
        }
    }

    /// The polish of the interior point's iterate `st` at the current tolerance, where it is
    /// worth trying; a failure is recorded in `tight`.
    fn try_polish(
        &self,
        xh: &[f64],
        st: &IpmState,
        tight: &mut Tightening,
        work: &mut Work,
    ) -> Option<Polished> {
        let pp = &self.params.polish;
        let tightest = self.at_tightest(tight);
        // an active set that strict complementarity does not identify yet: tighter first
        let ambiguous = st.ambiguous_fraction(pp.ambiguity_ratio);
        let identified = tightest || ambiguous <= pp.max_ambiguous_fraction;
        if !identified {
            tracing::debug!(
                "polish skipped: {:.1} % of the active edges ambiguous",
                100.0 * ambiguous
            );
            return None;
        }
        tracing::debug!(
            "polish at tolerance {:.0e}: {:.1} % of the active edges ambiguous",
            tight.tol,
            100.0 * ambiguous
        );
        // the polish's set: by Tapia's indicators where the setting says so, else by the
        // dual-over-margin ratio
        let active = st.active_set(pp.by_indicators.then_some(pp.indicator_clear_ratio));
        let edges: Vec<usize> = active.iter().map(|a| a.0).collect();
        // A set that failed before fails the same way from a nearer start (seen on
        // degenerate active sets: the same rounds, to the digit): skip it, except at the
        // tightest tolerance, whose start can bring the constraints within the refit's
        // reach (the 55 × 53 grid stretched by 20 %: |c| 1.5e-10 from the 1e-10 point,
        // certified from the 1e-12 one). After a polish that did not converge, the next
        // waits for the tightest interior point (a tighter one can still certify, as on
        // the foreign garment under a uniform stretch).
        let retry = !tight.failed.contains(&edges) || tightest;
        if !retry || (tight.unconverged && !tightest) {
            return None;
        }
        let t_pol = Instant::now();
        // Newton steps first, unless a polish failed before (its set's Newton steps would
        // fail the same way)
        let newton_first = pp.newton_first && tight.failed.is_empty();
        let polished = self.polish_checked(xh, &st.x, active, newton_first, work);
        let ms = t_pol.elapsed().as_secs_f64() * 1e3;
        match polished {
            Ok(p) => {
                tracing::debug!("polish {ms:.1} ms: certified");
                return Some(p);
            }
            Err(f) => {
                tracing::debug!("polish {ms:.1} ms: {f:?}");
                tight.unconverged |= f == PolishFailure::NotConverged;
            }
        }
        tight.failed.push(edges);
        None
    }

    /// Whether the interior point's iterate `st` is the answer: at the tightest tolerance,
    /// or, where no polish has failed (its active set not identified yet), at the answer gap
    /// if it is feasible to the tightest tolerance (not a best iterate kept through a
    /// breakdown). After a polish that failed, a tighter interior point can still certify
    /// (the 4× grid stretched by 60 %, at 1e-12).
    fn interior_answer(&self, xh: &[f64], st: &IpmState, tight: &Tightening) -> bool {
        let p = &self.params.ipm;
        let tightest = self.at_tightest(tight);
        let gap = self.relative_gap(xh, st);
        let feasible = st.primal_residual <= p.tightest_tolerance;
        let answer = tightest || (tight.failed.is_empty() && feasible && gap <= p.answer_gap);
        if answer {
            tracing::debug!(
                "interior-point answer at tolerance {:.0e}: relative gap {gap:.2e}",
                tight.tol
            );
        }
        answer
    }

    /// Whether the interior point has reached [`super::IpmParams::tightest_tolerance`].
    fn at_tightest(&self, tight: &Tightening) -> bool {
        tight.tol <= self.params.ipm.tightest_tolerance
    }
}

/// Where [`InextensibilityLayer::solve_core`] stands: the interior point's tolerances, the
/// active sets of the polishes that failed, and whether one did not converge.
struct Tightening {
    tol: f64,
    gap_tol: f64,
    failed: Vec<Vec<usize>>,
    unconverged: bool,
}

impl Tightening {
    fn new(tol: f64, gap_tol: f64) -> Tightening {
        Tightening {
            tol,
            gap_tol,
            failed: Vec::new(),
            unconverged: false,
        }
    }
}
