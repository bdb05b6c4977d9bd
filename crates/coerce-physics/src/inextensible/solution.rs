//! The result of a forward solve, its figures, and the exact derivative (Eq. 7–11): the
//! vector–Jacobian and Jacobian–vector products.

use super::cone::Nt;
use super::layer::InextensibilityLayer;
use super::polish::{ActivePattern, KeptFactor};
use crate::error::check_input;
use crate::linalg::Llt;
use crate::{PhysicsError, Result, SolverStatus};
use serde::Serialize;
use std::sync::{Arc, OnceLock};

/// Figures of one forward (and backward) solve.
#[derive(Clone, Debug, Default, Serialize)]
pub struct InextensibleStats {
    /// How the solve ended: [`SolverStatus::Polished`] (the usual case),
    /// [`SolverStatus::InteriorPointOnly`] (the polish could not certify the KKT conditions;
    /// the interior-point solution is returned) or [`SolverStatus::AlreadyFeasible`].
    pub status: SolverStatus,
    /// Interior-point iterations (over all rounds of the working set).
    pub iterations: usize,
    /// Numeric sparse Cholesky factorizations of the reduced matrix `M` (one per
    /// interior-point iteration): the forward pass's main cost. `M` is over the working set's
    /// edges ([`super::WorkingSetParams`]), or over all mesh edges.
    pub factorizations: usize,
    /// Triangular solve pairs with those (two per iteration, more where refined).
    pub solves: usize,
    /// Factorizations on the pattern of the active edges (or of the edges near their bound):
    /// the polish's (on the `paper` shirt about 25× cheaper than one of `M`) and the
    /// active-set Newton method's; the backward pass adds one more, or none where it solves
    /// with the polish's last Newton factorization.
    pub polish_factorizations: usize,
    /// Solves with those.
    pub polish_solves: usize,
    /// Steps of the active-set Newton method ([`super::ActiveSetParams`]), each one
    /// factorization on the pattern of the edges near their bound (counted in
    /// [`InextensibleStats::polish_factorizations`]); when it certifies the solution, no
    /// interior-point iteration is made.
    pub active_set_iterations: usize,
    /// Final primal residual (scaled, relative to the mean edge bound).
    pub primal_residual: f64,
    /// Final dual residual (relative).
    pub dual_residual: f64,
    /// Final mean complementarity of the interior-point phase.
    pub gap: f64,
    /// Augmented-Lagrangian rounds of the polish, over all its attempts (an attempt whose
    /// result fails the KKT check is followed by one on an adjusted active set).
    pub polish_iterations: usize,
    /// Largest KKT residual after the polish: constraint violation on the active set and
    /// relative stationarity, scaled units.
    pub kkt_residual: f64,
    /// Edges whose constraint is tight at the solution (within 1e-7 relative).
    pub active_constraints: usize,
    /// `max_e (‖r*_i − r*_j‖ / l_e^max − 1)`, positive when a constraint is violated.
    pub max_violation: f64,
    /// Largest relative stretch violation of the input, `max_e (‖r̂_i − r̂_j‖ / l_e^max − 1)`.
    pub input_max_violation: f64,
    /// `Σ ½ k_i ‖r*_i − r̂_i‖²` in input units.
    pub objective: f64,
    /// Wall time of the forward solve, seconds.
    pub forward_seconds: f64,
    /// Rounds of constraint generation; 0 when the problem was solved on every edge from the
    /// start.
    pub working_set_rounds: usize,
    /// Edges in the last interior-point problem solved (all of them without a working set; 0
    /// when the active-set Newton method answered).
    pub working_set_edges: usize,
}

impl InextensibleStats {
    /// Whether the active-set polish certified the solution ([`SolverStatus::Polished`]).
    pub fn polished(&self) -> bool {
        self.status == SolverStatus::Polished
    }
}

/// What the backward pass differentiates.
pub(crate) enum Derivative {
    /// Input already feasible: r* = r̂, the Jacobian is the identity.
    Identity,
    /// Polished solution: exact derivative on the active set (scaled x and multipliers), with
    /// the polish's last Newton factorization where it kept one.
    Active {
        x: Vec<f64>,
        active: Vec<(usize, f64)>,
        pattern: ActivePattern,
        kept: Option<Arc<KeptFactor>>,
    },
    /// Interior-point solution only: the reduced Newton matrix `M` at the final iterate, the
    /// duals `z_e₀` (scaled multipliers), and the factorization of `M` of the interior point's
    /// last step (at the iterate before, whose gap is only a few times larger) where it kept
    /// one: the backward pass then solves with it instead of factoring `M` at the answer.
    Interior(Vec<Nt>, Vec<f64>, Option<Arc<Llt>>),
}

/// The result of [`InextensibilityLayer::forward`]; keeps what the backward pass needs.
pub struct InextensibleSolution<'a> {
    pub(crate) layer: &'a InextensibilityLayer,
    /// The projected positions r* (flat, input units).
    pub r_star: Vec<f64>,
    /// Solver figures.
    pub stats: InextensibleStats,
    pub(crate) deriv: Derivative,
    pub(crate) factor: OnceLock<Result<Llt>>,
}

impl InextensibleSolution<'_> {
    fn factor(&self) -> Result<&Llt> {
        let l = self.layer;
        let f = self.factor.get_or_init(|| {
            let t = std::time::Instant::now();
            let f = match &self.deriv {
                Derivative::Identity => unreachable!("identity needs no factorization"),
                Derivative::Active {
                    x, active, pattern, ..
                } => l.factor_active(x, active, l.params.polish.rho_tangent, pattern),
                Derivative::Interior(nt, _, _) => l.factor_reduced(nt),
            };
            tracing::debug!(
                "backward factorization: {:.2} ms",
                t.elapsed().as_secs_f64() * 1e3
            );
            f
        });
        f.as_ref()
            .map_err(|e| PhysicsError::Factorization(e.to_string()))
    }

    /// `K v` with `K = dx/d(P x̂)` in scaled units: the tangent-space inverse on the active set,
    /// or `M⁻¹` of the interior-point matrix.
    fn apply_k(&self, v: &[f64]) -> Result<Vec<f64>> {
        let l = self.layer;
        match &self.deriv {
            Derivative::Identity => unreachable!(),
            Derivative::Active {
                active,
                pattern,
                kept: Some(k),
                ..
            } => {
                tracing::debug!(
                    "backward on the polish's last Newton factorization, a step of {:.1e} away",
                    k.step
                );
                Ok(l.tangent_solve(&k.x, active, pattern, &k.llt, v))
            }
            Derivative::Active {
                x, active, pattern, ..
            } => Ok(l.tangent_solve(x, active, pattern, self.factor()?, v)),
            Derivative::Interior(_, _, kept) => {
                let f = match kept {
                    Some(f) => f,
                    None => self.factor()?,
                };
                let mut y = v.to_vec();
                l.symbolic.solve_in_place(f, &mut y);
                Ok(y)
            }
        }
    }

    /// The Lagrange multipliers λ_e of Eq. 2 (input units: force), one per edge; zero for
    /// inactive edges.
    pub fn multipliers(&self) -> Vec<f64> {
        let l = self.layer;
        let mut lam = vec![0.0; l.edges.len()];
        match &self.deriv {
            Derivative::Identity => {}
            Derivative::Active { active, .. } => {
                for &(e, v) in active {
                    lam[e] = v * l.kbar * l.length_scale;
                }
            }
            Derivative::Interior(_, z0, _) => {
                for (e, v) in z0.iter().enumerate() {
                    lam[e] = v * l.kbar * l.length_scale;
                }
            }
        }
        lam
    }

    /// Whether r* = r̂ (input already feasible).
    pub fn is_identity(&self) -> bool {
        matches!(self.deriv, Derivative::Identity)
    }

    /// Vector–Jacobian product: given `g = ∂E/∂r*`, returns `∂E/∂r̂ = P K g` (Eq. 11).
    ///
    /// `K` is the derivative of the solution with respect to `P r̂`. At a polished solution it
    /// is the exact `Z (Zᵀ H Z)⁻¹ Zᵀ` of the active set (see [`super::polish`]); this is the
    /// limit of the Schur complement `M⁻¹ = (P + Aᵀ S⁻¹Z A)⁻¹` of the symmetrized KKT system of
    /// Eq. 8 as the interior-point iterates reach the optimum, without its conditioning. The
    /// factorization is made on the first call and reused. The null space of Appendix A lives
    /// in the multipliers only: the answer for r̂ is unique and never NaN.
    pub fn vjp(&self, g: &[f64]) -> Result<Vec<f64>> {
        let l = self.layer;
        check_input("dE/dr*", g, 3 * l.n)?;
        if self.is_identity() {
            return Ok(g.to_vec());
        }
        let mut y = self.apply_k(g)?;
        for (k, v) in y.iter_mut().enumerate() {
            *v *= l.k[k / 3];
        }
        Ok(y)
    }

    /// Jacobian–vector product: `dr* = K P dr̂`.
    pub fn jvp(&self, dr_hat: &[f64]) -> Result<Vec<f64>> {
        let l = self.layer;
        check_input("dr_hat", dr_hat, 3 * l.n)?;
        if self.is_identity() {
            return Ok(dr_hat.to_vec());
        }
        let y: Vec<f64> = dr_hat
            .iter()
            .enumerate()
            .map(|(k, v)| v * l.k[k / 3])
            .collect();
        self.apply_k(&y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bench::{grid_sheet, random_vec, smooth_displacement, uniform_stretch};
    use crate::inextensible::InextensibleParams;

    fn rel(a: &[f64], b: &[f64]) -> f64 {
        let d: f64 = a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum();
        let n: f64 = b.iter().map(|y| y * y).sum();
        (d / n).sqrt()
    }

    #[test]
    fn the_polishs_last_newton_factorization_gives_the_derivative_of_a_fresh_one() {
        // a 24 × 23 sheet under a uniform stretch by 1.1: its polish ends on Newton steps and
        // keeps the last factorization, one step (9.4e-11 long) from the polished point
        let (x, f) = grid_sheet(24, 23, 0.55 / 23.0);
        let layer =
            InextensibilityLayer::from_rest_mesh(&x, &f, 1.0, InextensibleParams::default())
                .unwrap();
        let rh = uniform_stretch(&x, 1.1, 0.05, 0.55, 3);
        let sol = layer.forward(&rh).unwrap();
        assert_eq!(sol.stats.status, SolverStatus::Polished);
        let Derivative::Active {
            x: xa,
            active,
            pattern,
            kept: Some(k),
        } = &sol.deriv
        else {
            panic!("no kept factorization: {:?}", sol.stats);
        };
        // the same solution differentiated with K factored at the polished point
        let fresh = InextensibleSolution {
            layer: &layer,
            r_star: sol.r_star.clone(),
            stats: sol.stats.clone(),
            deriv: Derivative::Active {
                x: xa.clone(),
                active: active.clone(),
                pattern: pattern.clone(),
                kept: None,
            },
            factor: OnceLock::new(),
        };
        let g = random_vec(rh.len(), 5);
        let dg = rel(&sol.vjp(&g).unwrap(), &fresh.vjp(&g).unwrap());
        // and against central differences
        let v = random_vec(rh.len(), 6);
        let jv = sol.jvp(&v).unwrap();
        let h = 1e-6 * 0.55 / 23.0;
        let at = |s: f64| -> Vec<f64> {
            let p: Vec<f64> = rh.iter().zip(&v).map(|(a, d)| a + s * h * d).collect();
            layer.forward(&p).unwrap().r_star
        };
        let (p, m) = (at(1.0), at(-1.0));
        let fd: Vec<f64> = p.iter().zip(&m).map(|(a, b)| (a - b) / (2.0 * h)).collect();
        let derr = rel(&jv, &fd);
        let ferr = rel(&fresh.jvp(&v).unwrap(), &fd);
        println!("VJP {dg:.1e} from a fresh factorization's; JVP {derr:.1e} from differences (fresh {ferr:.1e}), kept one step of {:.1e} away", k.step);
        assert!(k.step <= 5e-9, "{}", k.step);
        assert!(dg <= 1e-7, "{dg:e}");
        assert!(derr <= 1e-5, "{derr:e}");
    }

    #[test]
    fn a_polish_certified_on_its_rounds_ends_on_a_newton_step_whose_factorization_the_backward_pass_keeps(
    ) {
        // a 16 × 15 sheet stretched by up to 80 %: the polish certifies on its
        // augmented-Lagrangian rounds; one Newton step more costs one factorization in the
        // forward pass and gives the backward pass its factorization, with the derivative of
        // a fresh one
        let (x, f) = grid_sheet(16, 15, 0.55 / 15.0);
        let at = |end: bool| {
            let mut p = InextensibleParams::default();
            p.polish.end_on_newton_step = end;
            InextensibilityLayer::from_rest_mesh(&x, &f, 1.0, p).unwrap()
        };
        let (layer, without) = (at(true), at(false));
        let rh = smooth_displacement(&x, 0.55, 0.8, 5);
        let (sol, other) = (layer.forward(&rh).unwrap(), without.forward(&rh).unwrap());
        println!("{:?}\n{:?}", sol.stats, other.stats);
        assert_eq!(sol.stats.status, SolverStatus::Polished);
        assert!(matches!(other.deriv, Derivative::Active { kept: None, .. }));
        let Derivative::Active { kept: Some(k), .. } = &sol.deriv else {
            panic!("no kept factorization: {:?}", sol.stats);
        };
        assert_eq!(
            sol.stats.polish_factorizations,
            other.stats.polish_factorizations + 1
        );
        let dx = sol
            .r_star
            .iter()
            .zip(&other.r_star)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(dx <= 1e-12, "{dx:e}");
        let g = random_vec(rh.len(), 5);
        let dg = rel(&sol.vjp(&g).unwrap(), &other.vjp(&g).unwrap());
        println!(
            "VJP {dg:.1e} from the fresh factorization's, kept one step of {:.1e} away",
            k.step
        );
        assert!(dg <= 1e-7, "{dg:e}");
    }

    #[test]
    fn the_tangent_tolerance_bounds_how_far_the_derivative_is_from_a_fully_converged_one() {
        // a 24 × 23 sheet under a uniform stretch (nearly every edge active, a degenerate set
        // whose tangent iteration needs several solves): the default tolerance's VJP is
        // within about its tolerance (times the system's sensitivity) of one converged to
        // round-off, and a tolerance of 1e-3 visibly farther
        let (x, f) = grid_sheet(24, 23, 0.55 / 23.0);
        let rh = uniform_stretch(&x, 1.1, 0.05, 0.55, 3);
        let g = random_vec(rh.len(), 5);
        let vjp = |tol: f64| {
            let mut p = InextensibleParams::default();
            p.polish.tangent_tolerance = tol;
            let layer = InextensibilityLayer::from_rest_mesh(&x, &f, 1.0, p).unwrap();
            let sol = layer.forward(&rh).unwrap();
            assert_eq!(sol.stats.status, SolverStatus::Polished);
            sol.vjp(&g).unwrap()
        };
        let exact = vjp(1e-15);
        let d_default = rel(
            &vjp(InextensibleParams::default().polish.tangent_tolerance),
            &exact,
        );
        let d_loose = rel(&vjp(1e-3), &exact);
        println!("VJP at the default tolerance {d_default:.1e} from the converged one, at 1e-3 {d_loose:.1e}");
        assert!(d_default <= 1e-8, "{d_default:e}");
        assert!(d_loose > d_default, "{d_loose:e} {d_default:e}");
    }
}
