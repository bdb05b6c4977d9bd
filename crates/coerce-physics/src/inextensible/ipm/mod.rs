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
//! Nesterov–Todd scaling ([`super::cone::Nt`], [`step`]). Eliminating `Δs` and `Δz` from the
//! Newton system leaves one SPD system over the `3n` position unknowns ([`kkt`]),
//!
//! ```text
//! M Δx = −r_x − Aᵀ W⁻² (r_z + W (λ \ d_s)),   M = P + Σ_e G_eᵀ (W_e⁻²)₁₁ G_e,
//! ```
//!
//! (`G_e x = x_i − x_j`), the matrix `M` of the paper's Appendix A. It has the sparsity of the
//! layer's edges in 3×3 blocks, so the symbolic Cholesky analysis is done once per layer: once
//! per mesh for the full problem, once per working set (a layer restricted to some edges, see
//! [`super::WorkingSetParams`]) for the default solve.
//!
//! The driver, [`InextensibilityLayer::ipm`], is a loop of: residuals, the best-iterate
//! safeguard, the convergence test, one step.

pub(crate) mod kkt;
pub(crate) mod residuals;
pub(crate) mod step;

use super::cone::{self, V4};
use super::layer::InextensibilityLayer;
use crate::linalg::Llt;
use crate::{PhysicsError, Result, SolverStatus};
use residuals::Residuals;
use std::sync::Arc;
use step::Direction;

/// An interior-point iterate (scaled units), and when it is returned, its residuals.
#[derive(Clone, Debug)]
pub(crate) struct IpmState {
    pub x: Vec<f64>,
    pub s: Vec<V4>,
    pub z: Vec<V4>,
    /// Iterations done (over all resumptions).
    pub iterations: usize,
    pub primal_residual: f64,
    pub dual_residual: f64,
    pub gap: f64,
    /// The factorization of `M` of the step that led here (at the previous iterate), kept
    /// for the backward pass of an answer without polish.
    pub factor: Option<Arc<Llt>>,
    /// Per edge, the dual `z_e₀` and the slack's margin of the iterate before this one (for
    /// Tapia's indicators, [`IpmState::active_set`]); empty where no step led here.
    pub previous: Vec<[f64; 2]>,
}

impl IpmState {
    /// An iterate to resume from (its residuals are computed again).
    pub fn resumed(x: Vec<f64>, s: Vec<V4>, z: Vec<V4>) -> IpmState {
        IpmState {
            x,
            s,
            z,
            iterations: 0,
            primal_residual: f64::NAN,
            dual_residual: f64::NAN,
            gap: f64::NAN,
            factor: None,
            previous: Vec::new(),
        }
    }

    /// This iterate as the result of iteration `it`, with its residuals.
    fn finished(mut self, it: usize, res: &Residuals) -> IpmState {
        self.iterations = it;
        self.primal_residual = res.pres;
        self.dual_residual = res.dres;
        self.gap = res.mu;
        self
    }

    /// The active set the polish starts from, with the edges' duals `z_e₀`: the edges whose
    /// dual exceeds the slack's distance to the cone boundary, or, with `indicators` (the
    /// clear ratio of [`super::PolishParams::by_indicators`]) where a step led here, by
    /// Tapia's indicators wherever that ratio is within the clear ratio of 1.
    pub fn active_set(&self, indicators: Option<f64>) -> Vec<(usize, f64)> {
        let clear = indicators.filter(|_| self.previous.len() == self.s.len());
        (0..self.s.len())
            .filter(|&e| {
                let (z, m) = (self.z[e][0], cone::margin(&self.s[e]));
                match clear {
                    Some(c) if z < c * m && m < c * z => {
                        let [z0, m0] = self.previous[e];
                        z * m0 > z0 * m
                    }
                    _ => z > m,
                }
            })
            .map(|e| (e, self.z[e][0]))
            .collect()
    }

    /// The edges whose dual and slack margin are within `ratio` of each other (either side of
    /// the classification of [`IpmState::active_set`]), as a fraction of the active edges
    /// (see [`super::PolishParams::ambiguity_ratio`]).
    pub fn ambiguous_fraction(&self, ratio: f64) -> f64 {
        let (mut active, mut ambiguous) = (0usize, 0usize);
        for (s, z) in self.s.iter().zip(&self.z) {
            let q = z[0] / cone::margin(s);
            active += usize::from(q > 1.0);
            ambiguous += usize::from(q > 1.0 / ratio && q < ratio);
        }
        ambiguous as f64 / active.max(1) as f64
    }

    /// `x += α Δx`, `s += α Δs`, `z += α Δz`.
    fn advance(&mut self, d: &Direction) {
        let alpha = d.alpha;
        for (xi, dx) in self.x.iter_mut().zip(&d.dx) {
            *xi += alpha * dx;
        }
        for e in 0..self.s.len() {
            for k in 0..4 {
                self.s[e][k] += alpha * d.ds[e][k];
                self.z[e][k] += alpha * d.dz[e][k];
            }
        }
    }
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
    /// Steps of the active-set Newton method.
    pub active_set_iterations: usize,
}

/// Where the interior point stops: primal residual and mean complementarity.
pub(crate) struct Tolerances {
    pub primal: f64,
    pub gap: f64,
}

/// The iterate with the smallest merit `max(pres, dres, μ)`: on a breakdown it is good enough
/// for the polish if that merit is at most the floor ([`super::IpmParams::floor_merit`]).
struct Best {
    floor: f64,
    growth: f64,
    kept: Option<(f64, IpmState)>,
}

impl Best {
    /// Records iterate `cur` (iteration `it`) if it is the best so far; returns the best one
    /// when the merit has grown [`super::IpmParams::merit_growth`] times past a good iterate
    /// (the dual residual can grow again while the gap shrinks: seen on a network prediction,
    /// 4e-8 → 0.5 over nine iterations, then NaN).
    fn observe(&mut self, cur: &IpmState, res: &Residuals, it: usize) -> Option<IpmState> {
        let merit = res.merit();
        let best = self.kept.as_ref().map_or(f64::INFINITY, |b| b.0);
        if best <= self.floor && merit > self.growth * best {
            tracing::trace!(
                "it {it:2} merit {merit:.2e} > {} × best {best:.2e}: stopping at the best iterate",
                self.growth
            );
            return self.kept.take().map(|b| b.1);
        }
        if merit < best {
            // without the factorization: holding it would keep one more buffer of L alive
            // through every iteration (a fresh allocation of megabytes each time)
            let kept = IpmState {
                factor: None,
                ..cur.clone()
            };
            self.kept = Some((merit, kept.finished(it, res)));
        }
        None
    }

    /// The best iterate if it is good enough, else `err`.
    fn or(self, err: PhysicsError) -> Result<IpmState> {
        match self.kept {
            Some((m, st)) if m <= self.floor => Ok(st),
            _ => Err(err),
        }
    }
}

fn failure(status: SolverStatus, iterations: usize, residual: f64) -> PhysicsError {
    PhysicsError::NotConverged {
        solver: "coerce-ipm",
        status,
        iterations,
        residual,
    }
}

impl InextensibilityLayer {
    /// The standard starting point at the scaled prediction `xh` ([`Self::cold_cone`]).
    fn cold_start(&self, xh: &[f64]) -> IpmState {
        let (s, z) = (0..self.edges.len()).map(|e| self.cold_cone(xh, e)).unzip();
        IpmState::resumed(xh.to_vec(), s, z)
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
        let p = &self.params.ipm;
        let tol = Tolerances {
            primal: tol,
            gap: gap_tol,
        };
        let mut cur = start.unwrap_or_else(|| self.cold_start(xh));
        let mut best = Best {
            floor: p.floor_merit,
            growth: p.merit_growth,
            kept: None,
        };
        let mut last = (f64::NAN, f64::NAN, f64::NAN);
        for it in cur.iterations..p.max_iterations {
            let res = self.residuals(xh, &cur.x, &cur.s, &cur.z);
            last = (res.pres, res.dres, res.mu);
            if !res.is_finite() {
                // a breakdown (f64::max would ignore the NaN and call this the best iterate)
                return best.or(failure(SolverStatus::NumericalError, it, f64::NAN));
            }
            if let Some(st) = best.observe(&cur, &res, it) {
                return Ok(st);
            }
            if res.converged(&tol, p.dual_tolerance_ratio) {
                return Ok(cur.finished(it, &res));
            }
            trace_iteration(it, &res, &cur);
            let dir = match self.mehrotra_step(&cur.s, &cur.z, &res, work) {
                Ok(d) => d,
                Err(e) => return best.or(e),
            };
            if !(dir.alpha > p.min_step) {
                let residual = res.pres.max(res.dres);
                return best.or(failure(SolverStatus::StepTooShort, it, residual));
            }
            let previous = cur
                .z
                .iter()
                .zip(&cur.s)
                .map(|(z, s)| [z[0], cone::margin(s)]);
            cur.previous.clear();
            cur.previous.extend(previous);
            cur.advance(&dir);
            cur.factor = Some(Arc::new(dir.llt));
        }
        let residual = last.0.max(last.1);
        best.or(failure(
            SolverStatus::IterationLimit,
            p.max_iterations,
            residual,
        ))
    }
}

/// Logs one iteration's residuals and its smallest cone margin at trace level.
fn trace_iteration(it: usize, res: &Residuals, cur: &IpmState) {
    if tracing::enabled!(tracing::Level::TRACE) {
        let minm = cur
            .s
            .iter()
            .chain(&cur.z)
            .map(cone::margin)
            .fold(f64::INFINITY, f64::min);
        tracing::trace!(
            "it {it:2} pres {:.2e} dres {:.2e} mu {:.2e} min-margin {minm:.2e}",
            res.pres,
            res.dres,
            res.mu
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edges_whose_dual_and_slack_margin_are_alike_are_ambiguous() {
        // margins (s₀ − |s⃗|) 1, 1e-6, 1e-6, 1e-3 and duals 1e-9, 1, 6e-7, 5e-3: dual over
        // margin 1e-9, 1e6 (clearly inactive and active), 0.6 (inactive, ambiguous) and 5
        // (active, ambiguous within 10, not within 2)
        let s = vec![
            [1.0, 0.0, 0.0, 0.0],
            [1.0 + 1e-6, 1.0, 0.0, 0.0],
            [1.0 + 1e-6, 0.0, 1.0, 0.0],
            [1.0 + 1e-3, 0.0, 0.0, 1.0],
        ];
        let z = vec![
            [1e-9, 0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0, 0.0],
            [6e-7, 0.0, 0.0, 0.0],
            [5e-3, 0.0, 0.0, 0.0],
        ];
        let st = IpmState::resumed(vec![0.0; 3], s, z);
        // active (z₀ > margin): the second and the fourth; ambiguous edges are counted on either
        // side, as a fraction of the active ones
        assert_eq!(st.active_set(None).len(), 2);
        let within_ten = st.ambiguous_fraction(10.0);
        assert!((within_ten - 1.0).abs() < 1e-12, "{within_ten}");
        let within_two = st.ambiguous_fraction(2.0);
        assert!((within_two - 0.5).abs() < 1e-12, "{within_two}");
    }

    #[test]
    fn tapia_indicators_take_an_edge_whose_margin_falls_faster_than_its_dual_as_active() {
        // margins 1e-6, 1e-6, 1e-6, 1e-3 and duals 1e-9, 6e-7, 2e-6, 5e-3 (ratios 1e-3, 0.6, 2,
        // 5); over the last step the second edge's margin fell tenfold and its dual held
        // (active, though its dual is below its margin), the third's dual fell tenfold and its
        // margin held (inactive, though its dual is above it); the first edge's ratio is past
        // the clear ratio of 100 (inactive whatever its history), and the fourth's indicators
        // agree with its ratio (its margin halved, its dual fell by a sixth)
        let m = |x: f64| [1.0 + x, 1.0, 0.0, 0.0];
        let s = vec![m(1e-6), m(1e-6), m(1e-6), m(1e-3)];
        let z = [1e-9, 6e-7, 2e-6, 5e-3]
            .map(|v| [v, 0.0, 0.0, 0.0])
            .to_vec();
        let mut st = IpmState::resumed(vec![0.0; 3], s, z);
        let edges = |set: Vec<(usize, f64)>| set.iter().map(|a| a.0).collect::<Vec<_>>();
        // without a step that led here: the ratio alone
        assert_eq!(edges(st.active_set(Some(100.0))), vec![2, 3]);
        st.previous = vec![[1e-6, 1e-6], [6e-7, 1e-5], [2e-5, 1e-6], [6e-3, 2e-3]];
        let margins: Vec<f64> = st.s.iter().map(cone::margin).collect();
        assert!((margins[1] - 1e-6).abs() < 1e-12);
        assert_eq!(edges(st.active_set(None)), vec![2, 3]);
        assert_eq!(edges(st.active_set(Some(100.0))), vec![1, 3]);
        // a clear ratio of 1 leaves every edge to the ratio
        assert_eq!(edges(st.active_set(Some(1.0))), vec![2, 3]);
    }
}
