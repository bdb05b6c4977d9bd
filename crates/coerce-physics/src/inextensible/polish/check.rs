//! The KKT check of a polish against the full problem (Eq. 2), and the adjustments of the
//! active set after a converged polish that fails it.

use super::super::ipm::Work;
use super::super::layer::InextensibilityLayer;
use super::{min_multiplier, ActivePattern, KeptFactor, Polished};
use crate::linalg::max_abs;
use std::collections::HashSet;
use std::sync::Arc;

/// An inactive edge longer than this times its bound violates the check (round-off of the
/// polished lengths).
const VIOLATION_SLACK: f64 = 1.0 + 1e-13;
/// How far the first Newton step of [`InextensibilityLayer::newton_polish`] may raise the
/// KKT residual.
const FIRST_STEP_GROWTH: f64 = 1e3;
/// On a first attempt's Newton steps ([`super::super::PolishParams::newton_first`]) each
/// step after the first must shrink the KKT residual at least this much: once the set is
/// right they converge quadratically, and where it is not (the 16× grid stretched by 60 %,
/// whose polish fails) they give way to the augmented Lagrangian after three steps instead
/// of six.
const FIRST_ATTEMPT_SHRINK: f64 = 0.1;
/// A multiplier below minus this fails the check.
const NEGATIVE_MULTIPLIER: f64 = 1e-12;
/// The last Newton step's factorization is kept for the backward pass ([`KeptFactor`]) only
/// where that step is at most this long (`max |Δx|`, scaled units): its derivative differs
/// from the polished point's by about the step's length times the tangent system's
/// sensitivity, 20–60 in the cases measured (2.6e-6 relative after a step of 4.9e-8 on a
/// 16 × 15 sheet under the uniform stretch; below 2e-8 after 1.1e-9 on the SNUG T-shirt under
/// it), so at most about 3e-7 here.
const KEEP_STEP_BELOW: f64 = 5e-9;
/// See [`InextensibilityLayer::attempt_pattern`].
const PATTERN_SLACK: f64 = 1.1;

/// Why a checked polish gave no answer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum PolishFailure {
    /// A polish did not converge on its set (the augmented Lagrangian stalled, ran out of
    /// rounds or its values were not finite).
    NotConverged,
    /// Every polish converged, but the KKT check of the full problem failed after the last
    /// adjustment of the set.
    Rejected,
}

impl InextensibilityLayer {
    /// Polishes and checks the KKT conditions of the full problem, adjusting the active set
    /// after a converged polish that fails (dropping negative multipliers, adding violated
    /// edges), up to [`super::super::PolishParams::attempts`] polishes in all; why not, when
    /// the check does not pass or a polish does not converge. The attempts after the first
    /// start with Newton steps on the adjusted set ([`Self::newton_retry`]): from the
    /// previous attempt's point they converge quadratically where the augmented Lagrangian,
    /// restarting at its base penalty, needed about 12 rounds (on the SNUG T-shirt under a
    /// uniform stretch 3–4 steps instead of about 18 factorizations per attempt). With
    /// `newton_first` ([`super::super::PolishParams::newton_first`]) the first attempt does
    /// too, from `x0` and the duals in `active` (there: 10 → 5 factorizations).
    pub(crate) fn polish_checked(
        &self,
        xh: &[f64],
        x0: &[f64],
        mut active: Vec<(usize, f64)>,
        newton_first: bool,
        work: &mut Work,
    ) -> Result<Polished, PolishFailure> {
        let p = &self.params.polish;
        // each adjustment restarts from the previous polish, which is nearer than x0
        let mut start = x0.to_vec();
        let mut pattern: Option<ActivePattern> = None;
        for attempt in 0..p.attempts {
            let Ok(ap) = self.attempt_pattern(&active, pattern.take()) else {
                return Err(PolishFailure::NotConverged);
            };
            let retried = if attempt > 0 {
                self.newton_retry(xh, &start, &active, &ap, 1.0, work)
            } else if newton_first {
                self.newton_retry(xh, &start, &active, &ap, FIRST_ATTEMPT_SHRINK, work)
            } else {
                None
            };
            let polished = match retried {
                Some(pol) => Ok(pol),
                None => self.polish(xh, &start, active.clone(), ap, work),
            };
            let Ok(mut pol) = polished else {
                return Err(PolishFailure::NotConverged);
            };
            self.refit_if_short(xh, &mut pol);
            let lam_min = min_multiplier(&pol.active);
            let violated = self.inactive_violated(&pol);
            // (NaN compares false: a non-finite polish never passes)
            let converged = pol.constraint_residual <= p.constraint_tolerance
                && pol.stationarity <= p.stationarity_tolerance
                && pol.x.iter().all(|v| v.is_finite());
            tracing::debug!(
                "polish check: converged {converged} ({:.1e}, {:.1e}), {} violated, min λ {lam_min:.2e}",
                pol.constraint_residual,
                pol.stationarity,
                violated.len()
            );
            if converged && violated.is_empty() && !(lam_min < -NEGATIVE_MULTIPLIER) {
                if pol.kept.is_none() && p.end_on_newton_step {
                    return Ok(self.end_on_newton_step(xh, &pol, work).unwrap_or(pol));
                }
                return Ok(pol);
            }
            // An unconverged polish's multipliers and constraint values say little about
            // which edges to drop or add: on 136 strongly stretched instances no adjustment
            // after one ever led to a polish that passed, and each cost up to 30 rounds.
            if !converged {
                return Err(PolishFailure::NotConverged);
            }
            active = pol.active.iter().copied().filter(|a| a.1 >= 0.0).collect();
            active.extend(violated.into_iter().map(|e| (e, 0.0)));
            start = pol.x;
            pattern = Some(pol.pattern);
        }
        Err(PolishFailure::Rejected)
    }

    /// One Newton step from a certified polish `pol`
    /// ([`super::super::PolishParams::end_on_newton_step`]): the point it reaches where that
    /// passes the check again with the step's factorization kept for the backward pass, else
    /// `None` (`pol` stands).
    fn end_on_newton_step(&self, xh: &[f64], pol: &Polished, work: &mut Work) -> Option<Polished> {
        let next = self.newton_polish(xh, &pol.x, &pol.active, pol.pattern.clone(), 1.0, work)?;
        let passes = next.kept.is_some()
            && self.inactive_violated(&next).is_empty()
            && !(min_multiplier(&next.active) < -NEGATIVE_MULTIPLIER);
        tracing::debug!("polish's Newton step to end on: kept {passes}");
        passes.then_some(next)
    }

    /// The pattern of an attempt on `active`: the previous attempt's, `prev`, where it holds
    /// every edge of the set (an adjustment that only drops edges), else one over the edges of
    /// both (the edges an adjustment drops often return in the next: on the SNUG T-shirt under
    /// the uniform stretch, four attempts on sets of 10 221–10 293 edges, one analysis instead
    /// of four). A pattern of more than [`PATTERN_SLACK`] times the set's edges is not kept:
    /// its factorizations would cost more than the analysis saves.
    fn attempt_pattern(
        &self,
        active: &[(usize, f64)],
        prev: Option<ActivePattern>,
    ) -> crate::Result<ActivePattern> {
        let Some(prev) = prev else {
            return self.active_pattern(active);
        };
        let missing: Vec<(usize, f64)> = active
            .iter()
            .filter(|a| prev.block_of[a.0] == usize::MAX)
            .map(|a| (a.0, 0.0))
            .collect();
        if (prev.pattern_edges() + missing.len()) as f64 > PATTERN_SLACK * active.len() as f64 {
            return self.active_pattern(active);
        }
        if missing.is_empty() {
            return Ok(prev);
        }
        let mut union: Vec<(usize, f64)> = (0..self.edges.len())
            .filter(|&e| prev.block_of[e] != usize::MAX)
            .map(|e| (e, 0.0))
            .collect();
        union.extend(missing);
        self.active_pattern(&union)
    }

    /// A polish of an adjusted set by Newton steps from the previous attempt's point `x0`
    /// (or the interior point's) and the multipliers of `active`, on the pattern `ap`
    /// ([`super::super::PolishParams::newton_retry_steps`]):
    /// the point once its KKT residuals meet the check's tolerances, or `None` where a step
    /// after the first does not shrink them to `shrink` times the step before or the steps
    /// run out (the augmented Lagrangian then runs).
    fn newton_retry(
        &self,
        xh: &[f64],
        x0: &[f64],
        active: &[(usize, f64)],
        ap: &ActivePattern,
        shrink: f64,
        work: &mut Work,
    ) -> Option<Polished> {
        if self.params.polish.newton_retry_steps == 0 {
            return None;
        }
        self.newton_polish(xh, x0, active, ap.clone(), shrink, work)
    }

    /// Up to [`super::super::PolishParams::newton_retry_steps`] Newton steps on the KKT
    /// conditions of `active` from `x0` and its multipliers, on the pattern `ap`: the point
    /// once its residuals meet the check's tolerances, or `None` where a step after the first
    /// does not shrink them to `shrink` times the step before (1: any decrease) or the steps
    /// run out.
    pub(super) fn newton_polish(
        &self,
        xh: &[f64],
        x0: &[f64],
        active: &[(usize, f64)],
        ap: ActivePattern,
        shrink: f64,
        work: &mut Work,
    ) -> Option<Polished> {
        let steps = self.params.polish.newton_retry_steps;
        let mut x = x0.to_vec();
        let mut act = active.to_vec();
        let mut kkt = self.kkt(xh, &x, &act);
        for k in 0..steps {
            let step = self
                .newton_step(xh, &x, &act, &ap, kkt.merit(), work)
                .ok()?;
            // the step's starting point, for the backward pass where the step is short
            let at_step = max_abs(&step.dx);
            let at = (at_step <= KEEP_STEP_BELOW).then(|| x.clone());
            let next = self.apply_step(xh, &mut x, &mut act, &step);
            tracing::trace!(
                "polish by Newton {k}: |c| {:.2e} stationarity {:.2e}",
                next.constraint,
                next.stationarity
            );
            // the first step may raise the residual (the stationarity, where a dependent
            // set's multipliers are not unique) by up to FIRST_STEP_GROWTH; later ones must
            // shrink it
            let bound = if k == 0 { FIRST_STEP_GROWTH } else { shrink };
            if !(next.merit() < bound * kkt.merit()) {
                return None;
            }
            kkt = next;
            if self.certified(&kkt) {
                return Some(Polished {
                    x,
                    active: act,
                    pattern: ap,
                    constraint_residual: kkt.constraint,
                    stationarity: kkt.stationarity,
                    kept: at.map(|x| {
                        Arc::new(KeptFactor {
                            x,
                            llt: step.llt,
                            step: at_step,
                        })
                    }),
                });
            }
        }
        None
    }

    /// Constraints that hold with multipliers that do not (yet) make the point stationary:
    /// where the active edges are dependent the multipliers are not unique and the augmented
    /// Lagrangian converges to them slowly; a non-negative least-squares fit can certify the
    /// point (on a strongly stretched 55 × 53 grid, stationarity 5.3e-8 → 5.1e-13 with every
    /// multiplier positive). Tried only below [`super::super::PolishParams::refit_below`].
    fn refit_if_short(&self, xh: &[f64], pol: &mut Polished) {
        let p = &self.params.polish;
        if pol.constraint_residual <= p.constraint_tolerance
            && pol.stationarity > p.stationarity_tolerance
            && pol.stationarity <= p.refit_below
        {
            let before = pol.stationarity;
            // the kept factorization holds the multipliers before the refit
            pol.kept = None;
            let after = self.refit_multipliers(xh, pol);
            tracing::debug!("refit multipliers: stationarity {before:.1e} -> {after:.1e}");
        }
    }

    /// The edges outside the polish's active set that are beyond their bound at its point.
    fn inactive_violated(&self, pol: &Polished) -> Vec<usize> {
        let in_set: HashSet<usize> = pol.active.iter().map(|a| a.0).collect();
        (0..self.edges.len())
            .filter(|e| !in_set.contains(e))
            .filter(|&e| self.edge_vector(&pol.x, e).1 > self.lmax[e] * VIOLATION_SLACK)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::inextensible::InextensibleParams;
    use std::sync::Arc;

    fn sheet() -> InextensibilityLayer {
        let (x, f) = crate::bench::grid_sheet(8, 7, 0.1);
        InextensibilityLayer::from_rest_mesh(&x, &f, 1.0, InextensibleParams::default()).unwrap()
    }

    fn set(edges: impl IntoIterator<Item = usize>) -> Vec<(usize, f64)> {
        edges.into_iter().map(|e| (e, 1.0)).collect()
    }

    fn edges_of(ap: &ActivePattern) -> Vec<usize> {
        (0..ap.block_of.len())
            .filter(|&e| ap.block_of[e] != usize::MAX)
            .collect()
    }

    #[test]
    fn an_attempt_keeps_the_previous_pattern_where_it_holds_the_set_or_nearly() {
        let layer = sheet();
        let first = layer.attempt_pattern(&set(0..60), None).unwrap();
        assert_eq!(edges_of(&first), (0..60).collect::<Vec<_>>());
        // edges dropped: the same analysis
        let dropped = layer
            .attempt_pattern(&set(0..57), Some(first.clone()))
            .unwrap();
        assert!(Arc::ptr_eq(&dropped.symbolic, &first.symbolic));
        // edges dropped and others added: both, in one new pattern
        let grown = layer
            .attempt_pattern(&set((3..60).chain([70, 71])), Some(first.clone()))
            .unwrap();
        assert!(!Arc::ptr_eq(&grown.symbolic, &first.symbolic));
        assert_eq!(
            edges_of(&grown),
            (0..60).chain([70, 71]).collect::<Vec<_>>()
        );
        // most of the pattern no longer in the set: the set's own pattern
        let shrunk = layer.attempt_pattern(&set(0..30), Some(first)).unwrap();
        assert_eq!(edges_of(&shrunk), (0..30).collect::<Vec<_>>());
    }
}
