//! Polishing the interior-point solution on its active set, and the exact derivative there.
//!
//! The interior-point method stops once it has identified the active set (edges whose dual
//! `z_e₀` exceeds their slack margin), at a gap of about 1e-9: its last iterations would each
//! cost a factorization of the mesh's matrix and still leave the optimum to about the gap.
//! Polishing then solves the equality-constrained problem
//!
//! ```text
//! min ½ (x − x̂)ᵀ P (x − x̂)   s.t.  c_e(x) = ‖x_i − x_j‖ − l_e^max = 0,  e ∈ A,
//! ```
//!
//! by an augmented Lagrangian (`λ_e ← λ_e + ρ c_e`, [`lagrangian`], [`minimize`]) whose inner
//! Newton matrix `H_ρ = P + Σ_A (λ_e + ρ c_e) ∇²c_e + ρ ∇c_e ∇c_eᵀ` couples only the vertices
//! of active edges. It is factored on the 3×3 block pattern of the active edges alone
//! ([`ActivePattern`], one symbolic analysis per polish), which fills far less than the
//! mesh's: on the `paper` shirt with 1047 of 8791 edges active, L has 28 k nonzeros instead of
//! 914 k and a factorization takes 0.5 ms instead of 13. The result is checked against the
//! KKT conditions of the full problem (Eq. 2, [`check`]): every inactive edge feasible, every
//! multiplier non-negative; a non-negative refit of the multipliers ([`refit`]) certifies
//! points whose dependent active edges leave the augmented Lagrangian short of stationarity.
//!
//! At the polished point the derivative of Eq. 1 is the derivative of the equality-constrained
//! problem: `dx = Z (Zᵀ H Z)⁻¹ Zᵀ P dr̂` with `H = P + Σ_A λ_e ∇²c_e` and `Z` a basis of the null
//! space of `C = [∇c_eᵀ]`. It is computed, without forming `Z`, from
//! `[H Cᵀ; C 0] [y; ν] = [g; 0]` by conjugate gradients on the multipliers' Schur complement,
//! with one factorization of `H + ρ CᵀC` ([`tangent`]). When the active constraints are
//! degenerate (Fig. 11, `C` rank deficient), `ν` is not unique but `y` is, and the iteration
//! still converges to it.

pub(crate) mod check;
pub(crate) mod lagrangian;
pub(crate) mod minimize;
pub(crate) mod refit;
pub(crate) mod tangent;

use super::ipm::Work;
use super::layer::InextensibilityLayer;
use super::params::PolishParams;
use crate::linalg::{max_abs, BlockPattern, Llt, SymbolicLlt};
use crate::Result;
use minimize::AlState;
use std::sync::Arc;

/// A round that brings `max |c_e|` to this and the stationarity to [`DONE_STATIONARITY`]
/// ends the polish.
const DONE_CONSTRAINT: f64 = 1e-13;
/// See [`DONE_CONSTRAINT`].
const DONE_STATIONARITY: f64 = 1e-10;
/// `ρ` is raised tenfold after a round that did not shrink `max |c_e|` by this factor.
const PENALTY_PROGRESS: f64 = 0.1;
/// See [`PolishParams::newton_finish_below`]: a round at the largest penalty that shrinks
/// `max |c_e|` below this fraction of the round before may hand over to Newton steps.
const NEWTON_FINISH_RATE: f64 = 0.3;
/// The Newton finish gives up at the first step after its first that does not shrink the KKT
/// residual tenfold: a set on which Newton converges only linearly (seen on the 4× grid
/// stretched by 60 %: about 2× a step for six steps, then the rounds anyway) is left to the
/// rounds after two factorizations instead of six.
const NEWTON_FINISH_SHRINK: f64 = 0.1;

/// The sparsity of `P + Σ_A (…)`: the diagonal blocks and the blocks of a set of edges (the
/// active ones, or a superset), with its symbolic factorization. Edges of the set that are not
/// active contribute nothing to the values.
#[derive(Clone)]
pub(crate) struct ActivePattern {
    pub pattern: Arc<BlockPattern>,
    pub symbolic: Arc<SymbolicLlt>,
    /// For every edge of the layer, its block pair in `pattern`, or `usize::MAX`.
    pub block_of: Vec<usize>,
}

impl ActivePattern {
    /// The pattern of `edges` (indices into the layer's `all` edges) among `n` vertices,
    /// supernodal from `threshold` on ([`SymbolicLlt::with_supernodal_threshold`]).
    pub fn new(n: usize, all: &[[usize; 2]], edges: &[usize], threshold: f64) -> Result<Self> {
        let pairs: Vec<[usize; 2]> = edges.iter().map(|&e| all[e]).collect();
        let pattern = BlockPattern::new(n, &pairs);
        let symbolic = SymbolicLlt::with_supernodal_threshold(&pattern, threshold)?;
        let mut block_of = vec![usize::MAX; all.len()];
        for (p, &e) in edges.iter().enumerate() {
            block_of[e] = p;
        }
        Ok(ActivePattern {
            pattern: Arc::new(pattern),
            symbolic: Arc::new(symbolic),
            block_of,
        })
    }

    /// Edges in the pattern.
    pub fn pattern_edges(&self) -> usize {
        self.block_of.iter().filter(|&&b| b != usize::MAX).count()
    }

    /// The same pattern for a layer whose edge `ws[e]` is this one's edge `e` (`m` edges).
    pub fn renumbered(&self, ws: &[usize], m: usize) -> ActivePattern {
        let mut block_of = vec![usize::MAX; m];
        for (e, &b) in self.block_of.iter().enumerate() {
            block_of[ws[e]] = b;
        }
        ActivePattern {
            pattern: Arc::clone(&self.pattern),
            symbolic: Arc::clone(&self.symbolic),
            block_of,
        }
    }
}

/// The factorization of `K = H + ρ CᵀC` (ρ = [`super::ActiveSetParams::rho`]) that the last
/// Newton step of a polish made at `x`, one step from the polished point: the backward pass
/// solves its tangent system with it and with `C` at `x`, instead of factoring `K` at the
/// polished point. The derivative is then the one at `x`, whose distance from the polished
/// point is that last step's (kept only where it is at most 5e-9, `check.rs`); using `C` of
/// the polished point instead would leave `ρ (C − C_x) y`, about 1e7 times that distance, in
/// the tangent equation.
pub(crate) struct KeptFactor {
    pub x: Vec<f64>,
    pub llt: Llt,
    /// `max |Δx|` of the step from `x`.
    pub step: f64,
}

/// The polished solution.
pub(crate) struct Polished {
    pub x: Vec<f64>,
    /// Active edges and their multipliers λ_e ≥ 0.
    pub active: Vec<(usize, f64)>,
    /// Their pattern, for the backward pass.
    pub pattern: ActivePattern,
    /// max |c_e| over active edges (scaled).
    pub constraint_residual: f64,
    /// ‖P (x − x̂) + Σ λ_e ∇c_e‖∞ / (1 + ‖P(x − x̂)‖∞).
    pub stationarity: f64,
    /// The last Newton step's factorization, where the polish ended on Newton steps with
    /// the multipliers they made.
    pub kept: Option<Arc<KeptFactor>>,
}

/// When a polish stops early: the best round so far by its merit (1 where both of the
/// check's tests are just met), and how many rounds since it. A degenerate active set
/// (nearly dependent edges, or one that should not be active) can leave the multipliers
/// wandering once the constraints hold: on a strongly stretched shirt |c| reached 1e-12 in
/// 10 rounds and the merit its best, 20, in 12, and then it rose for the remaining 18 rounds.
/// Once |c| has reached the tolerance, [`PolishParams::stall_rounds`] rounds without a new
/// best end the polish. Before that the merit is not monotone: it rises while ρ is raised
/// (and at ρ_max the stationarity can stay far above its tolerance while |c| converges: a
/// refit of the multipliers certifies such points, so the count is not started there).
///
/// At ρ_max the constraint residual of a dependent set shrinks linearly, often by only 10–20 %
/// a round (seen from 2.9e-8 to 1.6e-9 in 25 rounds, 1.1–1.8 s, never reaching 1e-12): once
/// two rounds at ρ_max project, at the rate of the last of them, more than
/// [`LATE_MARGIN`] times the rounds left to reach the tolerance, the polish ends too.
struct Stall {
    best_merit: f64,
    since_best: usize,
    armed: bool,
    /// `max |c_e|` of the previous round, when it ran at ρ_max.
    prev_at_max: Option<f64>,
}

/// See [`Stall`]: a polish whose projected rounds exceed this many times the rounds it has
/// left ends. The rounds at ρ_max converge linearly and did not speed up in any polish of the
/// benchmark's families, so a margin of 1 suffices; with 2, the polish of the 4× grid stretched
/// by 60 % ran eleven more rounds at 0.73 a round and failed anyway (54 factorizations on the
/// active pattern against 33, the same answer; the uniform shirt 11 against 8, the 16× grid 35
/// against 28).
const LATE_MARGIN: f64 = 1.0;

impl Stall {
    /// Before the first round.
    fn new() -> Self {
        Stall {
            best_merit: f64::INFINITY,
            since_best: 0,
            armed: false,
            prev_at_max: None,
        }
    }

    /// Records a round; whether the polish should stop.
    fn stalled(&mut self, cres: f64, stat: f64, rho: f64, left: usize, p: &PolishParams) -> bool {
        let mr = (cres / p.constraint_tolerance).max(stat / p.stationarity_tolerance);
        let mut stop = false;
        let at_max = rho >= p.rho_max;
        if let (true, Some(prev)) = (at_max, self.prev_at_max) {
            let rate = cres / prev;
            if cres > p.constraint_tolerance && rate > 0.0 && rate < 1.0 {
                let needed = (p.constraint_tolerance / cres).ln() / rate.ln();
                stop = needed > LATE_MARGIN * left as f64;
            }
        }
        self.prev_at_max = at_max.then_some(cres);
        if mr < self.best_merit {
            (self.best_merit, self.since_best) = (mr, 0);
        } else if self.armed {
            self.since_best += 1;
            stop |= self.since_best >= p.stall_rounds;
        }
        self.armed |= cres <= p.constraint_tolerance;
        stop
    }
}

/// The smallest multiplier of an active set (edge, multiplier); +∞ for an empty one.
pub(crate) fn min_multiplier(active: &[(usize, f64)]) -> f64 {
    active.iter().map(|a| a.1).fold(f64::INFINITY, f64::min)
}

/// Whether the multipliers after a polish's first round, with `max |c_e|` at `cres`, show a
/// wrong set ([`PolishParams::wrong_set_multiplier`]).
fn wrong_set(active: &[(usize, f64)], cres: f64, p: &PolishParams) -> bool {
    cres > p.constraint_tolerance && min_multiplier(active) < -p.wrong_set_multiplier
}

impl InextensibilityLayer {
    /// Polishes `x0` on the active set `active` (edge, initial multiplier), on the pattern
    /// `ap` (which holds every edge of the set).
    ///
    /// Each round minimizes `Φ` for the current multipliers ([`Self::minimize_al`]), then
    /// updates `λ_e ← λ_e + ρ c_e`. The multipliers converge linearly, at a rate of about
    /// `1 / (1 + ρ σ)` with `σ` the smallest eigenvalue of `C H⁻¹ Cᵀ` on the constraints'
    /// range. Where the active edges are nearly dependent (strongly stretched regions in
    /// which almost every edge is active, Fig. 11 at scale), `σ` is tiny and `ρ = 1e4` gains
    /// less than a factor of two per round; so `ρ` is raised tenfold, up to
    /// [`PolishParams::rho_max`], after every round that did not shrink `max |c_e|` tenfold
    /// ([`Self::next_penalty`]).
    pub(crate) fn polish(
        &self,
        xh: &[f64],
        x0: &[f64],
        active: Vec<(usize, f64)>,
        ap: ActivePattern,
        work: &mut Work,
    ) -> Result<Polished> {
        let p = &self.params.polish;
        let llt = self.factor_active(x0, &active, p.rho, &ap)?;
        work.polish_factorizations += 1;
        let mut st = AlState {
            x: x0.to_vec(),
            active,
            rho: p.rho,
            llt,
            fresh: true,
        };
        let (mut prev_cres, mut finishing, mut rounds) = (f64::INFINITY, false, 0);
        let mut best = (f64::INFINITY, f64::INFINITY);
        let (mut newton_tried, mut by_newton) = (false, None);
        let mut stall = Stall::new();
        for round in 0..p.max_rounds {
            rounds = round + 1;
            self.minimize_al(xh, &mut st, &ap, work)?;
            let (cres, stat) = self.update_multipliers(xh, &mut st);
            best = (cres, stat);
            tracing::trace!(
                "polish {round}: |c| {cres:.2e} stationarity {stat:.2e} active {}",
                st.active.len()
            );
            if !(cres.is_finite() && stat.is_finite())
                || stall.stalled(cres, stat, st.rho, p.max_rounds - rounds, p)
            {
                break;
            }
            if round == 0 && wrong_set(&st.active, cres, p) {
                tracing::debug!(
                    "polish: a multiplier below −{} after the first round: a wrong set",
                    p.wrong_set_multiplier
                );
                break;
            }
            let done = cres <= DONE_CONSTRAINT && stat <= DONE_STATIONARITY;
            // the finish at the base penalty only has to meet the check's test
            let finished =
                finishing && cres <= p.constraint_tolerance && stat <= p.stationarity_tolerance;
            if done || finished {
                break;
            }
            // converging linearly at the largest penalty: Newton steps from here, once
            if !newton_tried
                && st.rho >= p.rho_max
                && cres <= p.newton_finish_below
                && cres < NEWTON_FINISH_RATE * prev_cres
            {
                newton_tried = true;
                by_newton = self.newton_finish(xh, &st, &ap, round, work);
                if by_newton.is_some() {
                    break;
                }
            }
            let new_rho = self.next_penalty(&mut finishing, st.rho, cres, prev_cres);
            if new_rho != st.rho {
                st.rho = new_rho;
                self.refactor_al(&mut st, &ap, work)?;
            }
            prev_cres = cres;
        }
        work.polish_rounds += rounds;
        if let Some(pol) = by_newton {
            return Ok(pol);
        }
        Ok(Polished {
            x: st.x,
            active: st.active,
            pattern: ap,
            constraint_residual: best.0,
            stationarity: best.1,
            kept: None,
        })
    }

    /// The Newton finish after round `round` ([`PolishParams::newton_finish_below`]): the
    /// point certified on the set, or `None`.
    fn newton_finish(
        &self,
        xh: &[f64],
        st: &AlState,
        ap: &ActivePattern,
        round: usize,
        work: &mut Work,
    ) -> Option<Polished> {
        let t = std::time::Instant::now();
        let done = self.newton_polish(
            xh,
            &st.x,
            &st.active,
            ap.clone(),
            NEWTON_FINISH_SHRINK,
            work,
        );
        tracing::debug!(
            "polish by Newton after round {round}: {} ({:.1} ms)",
            if done.is_some() {
                "certified on the set"
            } else {
                "no"
            },
            t.elapsed().as_secs_f64() * 1e3
        );
        done
    }

    /// `λ_e ← λ_e + ρ c_e`; returns `max |c_e|` and the plain Lagrangian's stationarity with
    /// the updated multipliers.
    fn update_multipliers(&self, xh: &[f64], st: &mut AlState) -> (f64, f64) {
        let cs = self.al_gradient(xh, &st.x, &st.active, st.rho).c;
        for ((_, lam), c) in st.active.iter_mut().zip(&cs) {
            *lam += st.rho * c;
        }
        (max_abs(&cs), self.stationarity(xh, &st.x, &st.active))
    }

    /// The penalty of the next round. A large ρ leaves round-off of about ρ·1e-16 in the
    /// multipliers, which the stationarity test sees: once the constraints hold, the polish
    /// finishes at the base penalty (`finishing`, kept from then on).
    fn next_penalty(&self, finishing: &mut bool, rho: f64, cres: f64, prev_cres: f64) -> f64 {
        let p = &self.params.polish;
        if *finishing {
            rho
        } else if cres <= DONE_CONSTRAINT && rho > p.rho {
            *finishing = true;
            p.rho
        } else if cres > PENALTY_PROGRESS * prev_cres && rho < p.rho_max {
            (10.0 * rho).min(p.rho_max)
        } else {
            rho
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Feeds rounds of `max |c|` shrinking by `rate` from `c0` at penalty `rho` with the
    /// stationarity met, until `max |c|` meets the tolerance (where the polish is done); the
    /// round at which the polish stops early, if any.
    fn stops_at(rate: f64, c0: f64, rho: f64, p: &PolishParams) -> Option<usize> {
        let mut s = Stall::new();
        let mut c = c0;
        for round in 0..p.max_rounds {
            if c <= p.constraint_tolerance {
                return None;
            }
            if s.stalled(c, 1e-12, rho, p.max_rounds - round - 1, p) {
                return Some(round);
            }
            c *= rate;
        }
        None
    }

    #[test]
    fn a_strongly_negative_first_round_multiplier_short_of_the_constraints_is_a_wrong_set() {
        let p = PolishParams::default();
        // the 4× grid stretched by 60 %: −0.14 with |c| 1.4e-5
        assert!(wrong_set(&[(0, 0.3), (1, -0.14)], 1.4e-5, &p));
        // the SNUG T-shirt under the uniform stretch, which certified: −1.3e-2
        assert!(!wrong_set(&[(0, 0.3), (1, -1.32e-2)], 1.3e-6, &p));
        // the constraints already met: the check adjusts the set instead
        assert!(!wrong_set(&[(0, 0.3), (1, -0.14)], 1e-13, &p));
        let never = PolishParams {
            wrong_set_multiplier: 1e300,
            ..Default::default()
        };
        assert!(!wrong_set(&[(1, -1e9)], 1.0, &never));
    }

    #[test]
    fn a_slow_linear_residual_at_the_largest_penalty_ends_the_polish_early() {
        let p = PolishParams::default();
        // 10 % a round from 3e-8 needs ~100 rounds to reach 1e-12: it stops at once
        let at = stops_at(0.9, 3e-8, p.rho_max, &p).expect("stops");
        assert!(at <= 2, "stopped at round {at}");
    }

    #[test]
    fn a_residual_that_needs_more_rounds_than_are_left_ends_the_polish_at_once() {
        let p = PolishParams::default();
        // 27 % a round from 6e-8 (the 4× grid at 60 %) needs ~35 rounds of the 28 left
        let at = stops_at(0.73, 6e-8, p.rho_max, &p).expect("stops");
        assert!(at <= 2, "stopped at round {at}");
    }

    #[test]
    fn a_residual_that_will_reach_the_tolerance_in_time_is_left_alone() {
        let p = PolishParams::default();
        // tenfold a round from 1e-6 reaches 1e-12 in 6 rounds
        assert_eq!(stops_at(0.1, 1e-6, p.rho_max, &p), None);
    }

    #[test]
    fn below_the_largest_penalty_the_rate_does_not_end_the_polish() {
        let p = PolishParams::default();
        // ρ is still raised there, which changes the rate; only the stall count applies
        assert_eq!(stops_at(0.9, 3e-8, p.rho, &p), None);
    }

    #[test]
    fn once_the_constraints_hold_the_stall_rounds_without_a_new_best_end_the_polish() {
        let p = PolishParams::default();
        let mut s = Stall::new();
        let stopped = (0..10).find(|_| s.stalled(1e-13, 5e-8, p.rho_max, 100, &p));
        assert_eq!(stopped, Some(p.stall_rounds));
    }

    #[test]
    fn short_of_the_constraints_a_residual_that_does_not_move_is_not_cut() {
        // the stationarity can be far off while |c| converges; a refit certifies such points
        let p = PolishParams::default();
        let mut s = Stall::new();
        assert!(!(0..20).any(|_| s.stalled(1e-6, 5e-8, p.rho_max, 100, &p)));
    }
}
