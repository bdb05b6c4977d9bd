//! The inner loop of a polish round: Newton steps with a backtracking line search on the
//! augmented Lagrangian for fixed multipliers, the factorization kept while full steps succeed
//! and renewed when one does not.

use super::super::ipm::Work;
use super::super::layer::InextensibilityLayer;
use super::ActivePattern;
use crate::linalg::{max_abs, Llt};
use crate::Result;

/// The gradient is at its floor once `‖∇Φ‖∞ ≤ GRADIENT_FLOOR (1 + ‖P(x − x̂)‖∞)`.
const GRADIENT_FLOOR: f64 = 1e-14;
/// A step that does not shrink the gradient by this factor made no (tenfold) progress…
const PROGRESS: f64 = 0.1;
/// …and after a step with a fresh factorization, one that leaves more than this fraction of
/// it, or a gradient below [`NEAR_FLOOR`], ends the round (more steps change nothing there).
const STALLED: f64 = 0.5;
/// See [`STALLED`]: about the round-off floor of Φ's gradient for `ρ` up to 1e5.
const NEAR_FLOOR: f64 = 1e-9;
/// The line search accepts `Φ(trial) ≤ Φ(x) + LINE_SEARCH_SLACK |Φ(x)|` (round-off).
const LINE_SEARCH_SLACK: f64 = 1e-14;

/// The state of an augmented-Lagrangian minimization: the point, the active edges with their
/// multipliers, the penalty, and the factorization of the Newton matrix.
pub(crate) struct AlState {
    pub x: Vec<f64>,
    pub active: Vec<(usize, f64)>,
    pub rho: f64,
    pub llt: Llt,
    /// Whether `llt` was made at `x` (no step taken since).
    pub fresh: bool,
}

impl InextensibilityLayer {
    /// Renews the factorization at the current point.
    pub(crate) fn refactor_al(
        &self,
        st: &mut AlState,
        ap: &ActivePattern,
        work: &mut Work,
    ) -> Result<()> {
        st.llt = self.factor_active(&st.x, &st.active, st.rho, ap)?;
        work.polish_factorizations += 1;
        st.fresh = true;
        Ok(())
    }

    /// Minimizes `Φ` for the current multipliers by up to
    /// [`super::super::PolishParams::newton_steps`] Newton steps.
    pub(crate) fn minimize_al(
        &self,
        xh: &[f64],
        st: &mut AlState,
        ap: &ActivePattern,
        work: &mut Work,
    ) -> Result<()> {
        let mut prev_gmax = f64::INFINITY;
        let mut stepped_fresh = false;
        for _ in 0..self.params.polish.newton_steps {
            let gr = self.al_gradient(xh, &st.x, &st.active, st.rho);
            let (gmax, pmax) = (max_abs(&gr.g), gr.pmax);
            tracing::trace!("  inner: gmax {gmax:.2e} fresh {}", st.fresh);
            if gmax <= GRADIENT_FLOOR * (1.0 + pmax) {
                break;
            }
            if gmax > PROGRESS * prev_gmax {
                // No tenfold progress. Near the round-off floor of Φ's gradient (about
                // ρ · 1e-14 in scaled units), or after a step with a factorization made at
                // its own starting point, more steps change nothing. Otherwise the
                // factorization is stale: on the active pattern a new one costs a few
                // solves, and Newton's quadratic convergence returns.
                if (stepped_fresh && gmax > STALLED * prev_gmax)
                    || gmax <= NEAR_FLOOR * (1.0 + pmax)
                {
                    break;
                }
                if !st.fresh {
                    self.refactor_al(st, ap, work)?;
                }
            }
            prev_gmax = gmax;
            stepped_fresh = st.fresh;
            let mut d = gr.g;
            ap.symbolic.solve_in_place(&st.llt, &mut d);
            work.polish_solves += 1;
            match self.al_line_search(xh, st, &d) {
                Some(1.0) => st.fresh = false,
                // a shortened step: the factorization is stale
                Some(_) => self.refactor_al(st, ap, work)?,
                // no descent even with a fresh Hessian: at the floor
                None if st.fresh => break,
                None => self.refactor_al(st, ap, work)?,
            }
        }
        Ok(())
    }

    /// Backtracking along `−d`: the first of `1, ½, ¼, …` whose `Φ` is not above the current
    /// one (within round-off). Moves `st.x` there and returns the step, or `None`.
    fn al_line_search(&self, xh: &[f64], st: &mut AlState, d: &[f64]) -> Option<f64> {
        let phi0 = self.al_value(xh, &st.x, &st.active, st.rho);
        let bound = phi0 + LINE_SEARCH_SLACK * phi0.abs().max(1e-300);
        let mut alpha = 1.0;
        for _ in 0..self.params.polish.line_search_halvings {
            let trial: Vec<f64> = st.x.iter().zip(d).map(|(a, b)| a - alpha * b).collect();
            if self.al_value(xh, &trial, &st.active, st.rho) <= bound {
                st.x = trial;
                return Some(alpha);
            }
            alpha *= 0.5;
        }
        None
    }
}
