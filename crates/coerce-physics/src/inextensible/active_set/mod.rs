//! The active-set Newton method, tried before the interior point
//! ([`super::ActiveSetParams`]).
//!
//! On a guessed active set `A` the projection is the equality-constrained problem
//!
//! ```text
//! min ½ (x − x̂)ᵀ P (x − x̂)   s.t.  c_e(x) = ‖x_i − x_j‖ − l_e^max = 0,  e ∈ A,
//! ```
//!
//! whose KKT conditions Newton's method solves with one factorization per step
//! ([`step`]): `[H Cᵀ; C 0] [Δx; λ⁺] = [−P(x − x̂); −c]`, `H = P + Σ_A max(λ_e, 0) ∇²c_e`.
//! The Hessian carries the multipliers as they are (clipped at zero only where negative ones
//! make it indefinite). During the first steps the set is corrected after every step as in a
//! primal–dual active-set method: edges whose multiplier came out negative leave it, edges
//! beyond their bound join it. Near the solution the set is kept until the point is certified
//! on it, so that dependent edges, whose multipliers are not unique and may come out negative
//! on the way, are refitted (non-negative least squares) before they leave. The start is
//! dual coordinate ascent from r̂ ([`guess`]), whose edges with a positive multiplier are the
//! first set. When the KKT conditions of the full problem (Eq. 2) hold to the polish's
//! tolerances, the answer is certified as the polish's is, and the backward pass is the same.
//! Where most edges are near their bound after the sweeps
//! ([`super::ActiveSetParams::full_pattern_fraction`]) it is not tried at all, and the
//! interior point starts there on every edge (no working set: one would be as large).
//! Otherwise (the residual still large after the correcting steps, or above
//! [`super::ActiveSetParams::abandon_above`] after any step, a diverging step, a set seen
//! before, the iterations run out) the method gives up and the interior point solves the
//! problem, started from the dual ascent's point and multipliers
//! ([`super::ActiveSetParams::warm_shift`]): on strong stretches with most edges active the
//! corrections cycle among dependent edges.
//!
//! Unlike the interior point, whose every iteration factors the matrix of all the constrained
//! edges, the method costs a few factorizations on the pattern of the edges near their bound:
//! it wins most where the interior point is slowest, on strong stretches with most edges
//! active.

pub(crate) mod guess;
pub(crate) mod step;

use super::forward::Core;
use super::ipm::{IpmState, Work};
use super::layer::InextensibilityLayer;
use super::polish::{min_multiplier, ActivePattern, Polished};
use super::solution::Derivative;
use crate::linalg::max_abs;
use crate::Result;
use std::time::Instant;

/// An inactive edge longer than this times its bound is violated (round-off of lengths at
/// their bound).
const VIOLATION_SLACK: f64 = 1.0 + 1e-13;
/// See [`InextensibilityLayer::derivative_pattern`].
const DERIVATIVE_PATTERN_SLACK: f64 = 1.5;
/// A multiplier below minus this leaves the set.
const NEGATIVE_MULTIPLIER: f64 = 1e-12;

/// The KKT residuals of a point on its active set.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Kkt {
    /// `max_A |c_e|`.
    pub constraint: f64,
    /// `‖P (x − x̂) + Σ_A λ_e ∇c_e‖∞ / (1 + ‖P(x − x̂)‖∞)`.
    pub stationarity: f64,
}

impl Kkt {
    pub(crate) fn merit(&self) -> f64 {
        self.constraint.max(self.stationarity)
    }
}

/// The state of the iterations: the point, the active set with its multipliers (ascending by
/// edge), the pattern and the sets seen before.
struct Iterate {
    x: Vec<f64>,
    active: Vec<(usize, f64)>,
    in_pattern: Vec<bool>,
    ap: ActivePattern,
    seen: Vec<Vec<usize>>,
}

/// What the method ends with.
pub(crate) enum Outcome {
    /// A certified solution.
    Certified(Core),
    /// It gave up: the interior point's start built from the dual-ascent guess.
    GaveUp(IpmState),
    /// It was not tried: most edges start near their bound. The interior point's start as for
    /// [`Outcome::GaveUp`], on every edge (a working set would be as large).
    NotTried(IpmState),
}

/// Which steps are followed by a correction of the set: the first
/// [`super::ActiveSetParams::correcting_steps`], then up to
/// [`super::ActiveSetParams::more_correcting_steps`] more while the KKT residual is small and
/// falling.
struct Window {
    steps: usize,
    min_steps: usize,
    max_steps: usize,
    continue_below: f64,
    last: f64,
    open: bool,
}

/// What the window says of a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum StepRole {
    /// A correcting step, with more to come.
    Correcting,
    /// The last correcting step: the window closed with it.
    LastCorrecting,
    /// A step after the window closed.
    Settled,
}

impl StepRole {
    fn correcting(self) -> bool {
        self != StepRole::Settled
    }
}

impl Window {
    fn new(p: &super::ActiveSetParams) -> Window {
        Window {
            steps: 0,
            min_steps: p.correcting_steps,
            max_steps: p.correcting_steps + p.more_correcting_steps,
            continue_below: p.continue_below,
            last: f64::INFINITY,
            open: true,
        }
    }

    /// Records a step ending at KKT residual `merit`: its role.
    fn after_step(&mut self, merit: f64) -> StepRole {
        self.steps += 1;
        let role = if !self.open {
            StepRole::Settled
        } else if self.steps < self.min_steps {
            StepRole::Correcting
        } else {
            let falling = self.steps == self.min_steps || merit < self.last;
            let more = self.steps < self.max_steps && merit <= self.continue_below && falling;
            if more {
                StepRole::Correcting
            } else {
                self.open = false;
                StepRole::LastCorrecting
            }
        };
        self.last = merit;
        role
    }
}

/// What a correction of the set did.
enum Correction {
    Kept,
    Changed,
    /// The new set was seen before.
    Cycles,
}

impl InextensibilityLayer {
    /// The driver (see the module documentation): the certified solution, or the interior
    /// point's start.
    pub(crate) fn solve_active_set(&self, xh: &[f64], work: &mut Work) -> Result<Outcome> {
        let p = &self.params.active_set;
        let t = Instant::now();
        let g = self.active_guess(xh);
        let warm = self.warm_state(&g.x, &g.active, p.warm_shift);
        let start = g.in_pattern.iter().filter(|&&e| e).count();
        if self.past_full_pattern(start) {
            tracing::debug!(
                "dual ascent: {:.2} ms, {start} of {} edges near their bound: the interior point at once",
                t.elapsed().as_secs_f64() * 1e3,
                self.edges.len()
            );
            return Ok(Outcome::NotTried(warm));
        }
        let gave_up = Outcome::GaveUp(warm);
        let ap = self.newton_pattern(&g.in_pattern)?;
        tracing::debug!(
            "dual ascent and pattern: {:.2} ms, {} edges with a positive multiplier, {start} near their bound, {} in the pattern, {:.0} M flops",
            t.elapsed().as_secs_f64() * 1e3,
            g.active.len(),
            ap.pattern_edges(),
            ap.symbolic.factor_flops() / 1e6
        );
        let mut it = Iterate {
            x: g.x,
            active: g.active,
            in_pattern: g.in_pattern,
            ap,
            seen: Vec::new(),
        };
        let mut kkt = self.kkt(xh, &it.x, &it.active);
        let mut window = Window::new(p);
        for k in 0..p.max_iterations {
            work.active_set_iterations += 1;
            let start = kkt.merit();
            let step = self.newton_step(xh, &it.x, &it.active, &it.ap, start, work)?;
            kkt = self.apply_step(xh, &mut it.x, &mut it.active, &step);
            tracing::trace!(
                "active-set Newton: |c| {:.2e} stationarity {:.2e}, {} active, {} inner solves",
                kkt.constraint,
                kkt.stationarity,
                it.active.len(),
                step.solves
            );
            let violated = self.violated_outside(&it.x, &it.active);
            let certified = self.certified(&kkt);
            if certified && violated.is_empty() {
                if let Some(done) = self.accept(xh, &it, kkt) {
                    return Ok(Outcome::Certified(done));
                }
            }
            let diverged = !(kkt.merit() <= p.divergence * start.max(1e-300));
            let role = window.after_step(kkt.merit());
            let far = (role == StepRole::LastCorrecting && kkt.merit() > p.give_up_above)
                || !(kkt.merit() <= p.abandon_above);
            if diverged || far {
                tracing::debug!(
                    "active-set Newton: {:.1e} after {} steps",
                    kkt.merit(),
                    k + 1
                );
                return Ok(gave_up);
            }
            let correcting = role.correcting() && kkt.merit() > p.freeze_below;
            if certified || correcting {
                match self.correct(&mut it, &violated)? {
                    Correction::Kept => {}
                    Correction::Changed => kkt = self.kkt(xh, &it.x, &it.active),
                    Correction::Cycles => {
                        tracing::debug!("active-set Newton: the set cycles");
                        return Ok(gave_up);
                    }
                }
            }
        }
        tracing::debug!(
            "active-set Newton: iterations exhausted ({:.1e})",
            kkt.merit()
        );
        Ok(gave_up)
    }

    /// An interior-point start at the positions `x` with the multipliers of `active` (the
    /// other edges' are zero): each slack `(max(l, l^max), x_i − x_j)` and dual `λ_e (1, −d̂_e)`
    /// (stationary where the multipliers are), both moved `shift` along `e₀` into their cone.
    pub(crate) fn warm_state(&self, x: &[f64], active: &[(usize, f64)], shift: f64) -> IpmState {
        let mut lam = vec![0.0; self.edges.len()];
        for &(e, l) in active {
            lam[e] = l.max(0.0);
        }
        let (s, z) = (0..self.edges.len())
            .map(|e| {
                let (d, l) = self.edge_vector(x, e);
                let s = [l.max(self.lmax[e]) + shift, d[0], d[1], d[2]];
                let f = if l > 0.0 { lam[e] / l } else { 0.0 };
                let z = [lam[e] + shift, -f * d[0], -f * d[1], -f * d[2]];
                (s, z)
            })
            .unzip();
        IpmState::resumed(x.to_vec(), s, z)
    }

    /// The primal–dual active-set correction: negative multipliers leave, the `violated`
    /// edges join (the pattern grows where they are outside it).
    fn correct(&self, it: &mut Iterate, violated: &[usize]) -> Result<Correction> {
        let before: Vec<usize> = it.active.iter().map(|a| a.0).collect();
        it.active.retain(|a| a.1 >= -NEGATIVE_MULTIPLIER);
        if violated.iter().any(|&e| !it.in_pattern[e]) {
            self.grow_pattern(&mut it.in_pattern, &it.x, violated);
            it.ap = self.newton_pattern(&it.in_pattern)?;
            tracing::debug!(
                "active-set Newton: pattern grown to {} edges, {:.0} M flops",
                it.ap.pattern_edges(),
                it.ap.symbolic.factor_flops() / 1e6
            );
        }
        it.active.extend(violated.iter().map(|&e| (e, 0.0)));
        it.active.sort_unstable_by_key(|a| a.0);
        let after: Vec<usize> = it.active.iter().map(|a| a.0).collect();
        if after == before {
            return Ok(Correction::Kept);
        }
        if it.seen.contains(&after) {
            return Ok(Correction::Cycles);
        }
        it.seen.push(before);
        Ok(Correction::Changed)
    }

    /// The KKT residuals of `x` with the multipliers of `active`.
    pub(crate) fn kkt(&self, xh: &[f64], x: &[f64], active: &[(usize, f64)]) -> Kkt {
        let cs: Vec<f64> = active
            .iter()
            .map(|&(e, _)| self.edge_vector(x, e).1 - self.lmax[e])
            .collect();
        Kkt {
            constraint: max_abs(&cs),
            stationarity: self.stationarity(xh, x, active),
        }
    }

    /// Whether the residuals meet the polish's tolerances.
    pub(crate) fn certified(&self, kkt: &Kkt) -> bool {
        let p = &self.params.polish;
        kkt.constraint <= p.constraint_tolerance && kkt.stationarity <= p.stationarity_tolerance
    }

    /// The edges outside `active` beyond their bound at `x`.
    fn violated_outside(&self, x: &[f64], active: &[(usize, f64)]) -> Vec<usize> {
        let mut inside = vec![false; self.edges.len()];
        for a in active {
            inside[a.0] = true;
        }
        (0..self.edges.len())
            .filter(|&e| !inside[e] && self.ratio(x, e) > VIOLATION_SLACK)
            .collect()
    }

    /// A point whose residuals meet the tolerances with every inactive edge feasible: its
    /// solution when the multipliers are non-negative, or once a non-negative refit of them
    /// keeps it stationary (dependent active edges: the multipliers are not unique).
    fn accept(&self, xh: &[f64], it: &Iterate, kkt: Kkt) -> Option<Core> {
        let lam_min = min_multiplier(&it.active);
        let mut pol = Polished {
            x: it.x.clone(),
            active: it.active.clone(),
            pattern: it.ap.clone(),
            constraint_residual: kkt.constraint,
            stationarity: kkt.stationarity,
            kept: None,
        };
        if lam_min < -NEGATIVE_MULTIPLIER {
            let before = pol.stationarity;
            pol.stationarity = f64::INFINITY;
            let after = self.refit_multipliers(xh, &mut pol);
            let lam_min = min_multiplier(&pol.active);
            tracing::debug!("active-set Newton refit: stationarity {before:.1e} -> {after:.1e}");
            if !(after <= self.params.polish.stationarity_tolerance && lam_min >= 0.0) {
                return None;
            }
        }
        // no interior point ran: its residuals are the KKT residuals
        let st = IpmState {
            x: Vec::new(),
            s: Vec::new(),
            z: Vec::new(),
            iterations: 0,
            primal_residual: pol.constraint_residual,
            dual_residual: pol.stationarity,
            gap: 0.0,
            factor: None,
            previous: Vec::new(),
        };
        let pattern = self.derivative_pattern(&pol.active, pol.pattern);
        Some(Core {
            x: pol.x.clone(),
            polish: Some((0, pol.constraint_residual.max(pol.stationarity))),
            deriv: Derivative::Active {
                x: pol.x,
                active: pol.active,
                pattern,
                kept: None,
            },
            st,
        })
    }

    /// The pattern the backward pass factors on: the active edges' own where the Newton
    /// pattern `ap` holds more than [`DERIVATIVE_PATTERN_SLACK`] times as many edges (it holds
    /// every edge that was near its bound), else (or where that analysis fails) `ap`.
    fn derivative_pattern(&self, active: &[(usize, f64)], ap: ActivePattern) -> ActivePattern {
        if (ap.pattern_edges() as f64) <= DERIVATIVE_PATTERN_SLACK * active.len() as f64 {
            return ap;
        }
        self.active_pattern(active).unwrap_or(ap)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::inextensible::ActiveSetParams;

    /// The steps (1-based) that the window calls correcting, and the step at which it closed,
    /// for a history of KKT residuals.
    fn run(p: &ActiveSetParams, merits: &[f64]) -> (Vec<usize>, Option<usize>) {
        let mut w = Window::new(p);
        let mut correcting = Vec::new();
        let mut closed = None;
        for (k, &m) in merits.iter().enumerate() {
            let role = w.after_step(m);
            if role.correcting() {
                correcting.push(k + 1);
            }
            if role == StepRole::LastCorrecting {
                assert_eq!(closed, None, "the window closes once");
                closed = Some(k + 1);
            }
        }
        (correcting, closed)
    }

    #[test]
    fn without_more_steps_the_window_closes_after_the_correcting_steps() {
        let p = ActiveSetParams {
            more_correcting_steps: 0,
            ..Default::default()
        };
        let (c, closed) = run(&p, &[1e-1, 5e-2, 2e-2, 1e-2, 5e-3, 1e-3, 1e-5]);
        assert_eq!(c, vec![1, 2, 3, 4, 5]);
        assert_eq!(closed, Some(5));
    }

    #[test]
    fn a_small_falling_residual_keeps_correcting_up_to_the_limit() {
        // a MakeHuman network output's history (baseline pose 14): 2.7e-2 after five steps,
        // then falling tenfold a step
        let p = ActiveSetParams::default();
        let h = [
            1.2e-1, 5.3e-2, 3.0e-2, 5.9e-2, 2.7e-2, 2.9e-3, 1.3e-4, 1.4e-5, 1.2e-9,
        ];
        let (c, closed) = run(&p, &h);
        assert_eq!(c, (1..=8).collect::<Vec<_>>());
        assert_eq!(closed, Some(8));
    }

    #[test]
    fn a_residual_that_rises_after_the_correcting_steps_closes_the_window() {
        // the shirt stretched by 70 %: 5.1e-2 after five steps, then 8.9e-2
        let p = ActiveSetParams::default();
        let h = [2.4e-1, 2.7e-1, 3.5e-1, 8.6e-2, 5.1e-2, 8.9e-2, 2.8e-2];
        let (c, closed) = run(&p, &h);
        assert_eq!(c, vec![1, 2, 3, 4, 5, 6]);
        assert_eq!(closed, Some(6));
    }

    #[test]
    fn a_large_residual_after_the_correcting_steps_closes_the_window() {
        // the grid stretched by 60 %: 1.3 after five steps
        let p = ActiveSetParams::default();
        let (c, closed) = run(&p, &[1.1, 5.3e-1, 2.4, 1.7, 1.3, 2.3e1]);
        assert_eq!(c, vec![1, 2, 3, 4, 5]);
        assert_eq!(closed, Some(5));
    }
}
