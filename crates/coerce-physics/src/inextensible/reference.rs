//! Clarabel as an independent reference solver for Eq. 1, in two conic forms:
//!
//! - [`ConicForm::Quadratic`]: `min ½ xᵀPx + qᵀx` with one `Q⁴` cone per edge;
//! - [`ConicForm::Epigraph`]: the paper's Eq. 3–4, `min t` subject to
//!   `(t, √k_i (r_i − r̂_i), …) ∈ Q^{3n+1}`, `(α_e, r_i − r_j) ∈ Q⁴` and `α_e = l_e^max`.
//!
//! Both minimize the same function (the epigraph form its square root), so they share the
//! minimizer. The reference works on the same scaled data as our solver.

use super::InextensibilityLayer;
use crate::{PhysicsError, Result};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, SolverStatus as ClarabelStatus, SupportedConeT,
};
use std::time::Instant;

/// Which conic formulation to hand to Clarabel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConicForm {
    /// Quadratic objective, per-edge 4-dimensional cones.
    Quadratic,
    /// The paper's epigraph form (Eq. 3).
    Epigraph,
}

/// Clarabel's stopping tolerances.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClarabelAccuracy {
    /// Gap and feasibility 1e-12, KKT ratio 1e-10: the reference optimum of the tests.
    Tight,
    /// Clarabel's own defaults (gap and feasibility 1e-8): what a user of Clarabel runs, the
    /// peer of the speed benchmarks.
    Default,
}

/// What the reference solver returns.
#[derive(Clone, Debug)]
pub struct ReferenceSolution {
    /// Projected positions (input units).
    pub r_star: Vec<f64>,
    /// Clarabel iterations.
    pub iterations: u32,
    /// `Σ ½ k_i ‖r*_i − r̂_i‖²` (input units, scaled `k`).
    pub objective: f64,
    /// Wall time, seconds.
    pub seconds: f64,
}

fn csc_from_triplets(m: usize, n: usize, mut t: Vec<(usize, usize, f64)>) -> CscMatrix<f64> {
    t.sort_by_key(|&(r, c, _)| (c, r));
    let (i, j, v): (Vec<_>, Vec<_>, Vec<_>) = t.into_iter().fold(
        (vec![], vec![], vec![]),
        |(mut i, mut j, mut v), (r, c, x)| {
            i.push(r);
            j.push(c);
            v.push(x);
            (i, j, v)
        },
    );
    CscMatrix::new_from_triplets(m, n, i, j, v)
}

/// A conic program `min ½ xᵀPx + qᵀx  s.t.  Ax + s = b, s ∈ K` as Clarabel takes it: P, q,
/// A as triplets, b, the cones.
type Program = (
    CscMatrix<f64>,
    Vec<f64>,
    Vec<(usize, usize, f64)>,
    Vec<f64>,
    Vec<SupportedConeT<f64>>,
);

impl InextensibilityLayer {
    /// Solves Eq. 1 with Clarabel in the given form (tight tolerances).
    pub fn solve_clarabel(&self, r_hat: &[f64], form: ConicForm) -> Result<ReferenceSolution> {
        self.solve_clarabel_with(r_hat, form, ClarabelAccuracy::Tight)
    }

    /// Solves Eq. 1 with Clarabel in the given form and to the given accuracy.
    pub fn solve_clarabel_with(
        &self,
        r_hat: &[f64],
        form: ConicForm,
        accuracy: ClarabelAccuracy,
    ) -> Result<ReferenceSolution> {
        crate::error::check_input("r_hat", r_hat, 3 * self.n)?;
        let t0 = Instant::now();
        let (xh, c) = self.scale(r_hat);
        let n3 = 3 * self.n;
        let settings = match accuracy {
            ClarabelAccuracy::Tight => DefaultSettings::<f64> {
                verbose: false,
                tol_gap_abs: 1e-12,
                tol_gap_rel: 1e-12,
                tol_feas: 1e-12,
                tol_ktratio: 1e-10,
                max_iter: 200,
                ..Default::default()
            },
            ClarabelAccuracy::Default => DefaultSettings::<f64> {
                verbose: false,
                ..Default::default()
            },
        };
        let (p, q, a, b, cones) = match form {
            ConicForm::Quadratic => self.quadratic_form(&xh),
            ConicForm::Epigraph => self.epigraph_form(&xh),
        };
        let nvar = q.len();
        let rows = b.len();
        let amat = csc_from_triplets(rows, nvar, a);
        let mut solver = DefaultSolver::new(&p, &q, &amat, &b, &cones, settings)
            .map_err(|e| PhysicsError::Param(format!("clarabel setup: {e:?}")))?;
        solver.solve();
        let sol = &solver.solution;
        if !matches!(
            sol.status,
            ClarabelStatus::Solved | ClarabelStatus::AlmostSolved
        ) {
            return Err(PhysicsError::Reference(format!(
                "clarabel: {:?} after {} iterations (residual {:.3e})",
                sol.status,
                sol.iterations,
                sol.r_prim.max(sol.r_dual)
            )));
        }
        let r_star = self.unscale(&sol.x[..n3], c);
        let objective = self.objective(&r_star, r_hat);
        Ok(ReferenceSolution {
            r_star,
            iterations: sol.iterations,
            objective,
            seconds: t0.elapsed().as_secs_f64(),
        })
    }

    /// [`ConicForm::Quadratic`] of the scaled prediction `xh`: `P = diag(k)`, one `Q⁴` cone
    /// per edge.
    fn quadratic_form(&self, xh: &[f64]) -> Program {
        let (n3, m) = (3 * self.n, self.edges.len());
        let p = csc_from_triplets(n3, n3, (0..n3).map(|k| (k, k, self.k[k / 3])).collect());
        let q = (0..n3).map(|k| -self.k[k / 3] * xh[k]).collect::<Vec<_>>();
        let mut a = Vec::with_capacity(6 * m);
        let mut b = vec![0.0; 4 * m];
        for (e, &[i, j]) in self.edges.iter().enumerate() {
            b[4 * e] = self.lmax[e];
            for d in 0..3 {
                a.push((4 * e + 1 + d, 3 * i + d, -1.0));
                a.push((4 * e + 1 + d, 3 * j + d, 1.0));
            }
        }
        (p, q, a, b, vec![SupportedConeT::SecondOrderConeT(4); m])
    }

    /// [`ConicForm::Epigraph`] of the scaled prediction `xh`: `x = [r (3n), t, α (m)]`; rows:
    /// `m` zero-cone rows, the `3n+1` cone, `4m` edge cones.
    fn epigraph_form(&self, xh: &[f64]) -> Program {
        let (n3, m) = (3 * self.n, self.edges.len());
        let nvar = n3 + 1 + m;
        let p = CscMatrix::zeros((nvar, nvar));
        let mut q = vec![0.0; nvar];
        q[n3] = 1.0;
        let mut a = Vec::with_capacity(7 * m + n3 + 1);
        let mut b = vec![0.0; m + n3 + 1 + 4 * m];
        for e in 0..m {
            a.push((e, n3 + 1 + e, 1.0));
            b[e] = self.lmax[e];
        }
        a.push((m, n3, -1.0));
        for k in 0..n3 {
            let sk = self.k[k / 3].sqrt();
            a.push((m + 1 + k, k, -sk));
            b[m + 1 + k] = -sk * xh[k];
        }
        let base = m + 1 + n3;
        for (e, &[i, j]) in self.edges.iter().enumerate() {
            a.push((base + 4 * e, n3 + 1 + e, -1.0));
            for d in 0..3 {
                a.push((base + 4 * e + 1 + d, 3 * i + d, -1.0));
                a.push((base + 4 * e + 1 + d, 3 * j + d, 1.0));
            }
        }
        let mut cones = vec![
            SupportedConeT::ZeroConeT(m),
            SupportedConeT::SecondOrderConeT(n3 + 1),
        ];
        cones.extend(std::iter::repeat_n(SupportedConeT::SecondOrderConeT(4), m));
        (p, q, a, b, cones)
    }
}
