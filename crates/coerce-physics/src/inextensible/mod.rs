//! The inextensibility layer (Sections 3–4): the projection of Eq. 1,
//!
//! ```text
//! r* = argmin_r Σ_i ½ k_i^z ‖r_i − r̂_i‖²   s.t.  ‖r_i − r_j‖ ≤ (1 + ε) L_ij  for every edge,
//! ```
//!
//! with `k_i^z` the lumped vertex mass, solved by our interior-point method ([`ipm`]), and its
//! exact derivative (Eq. 7–11) by one solve with the reduced SPD matrix `M` of Appendix A
//! ([`InextensibleSolution::vjp`]).
//!
//! By default the interior point and the polish see only a working set of edges, those near
//! their bound at r̂ or after a cheap strain-limiting guess, and every other edge is checked at
//! the solution (constraint generation, [`InextensibleParams::working_set`]). Most edges of a
//! prediction are far from their bound, so `M` over the working set is far sparser: on the
//! `paper` shirt the forward pass is 2.0–3.4× faster on network outputs, with the same
//! optimum. A Clarabel reference ([`reference`]) solves the same problem in the quadratic
//! conic form and in the paper's epigraph form (Eq. 3–4).
//!
//! Setting the environment variable `COERCE_IPM_TRACE` prints every interior-point iteration
//! (residuals, gap, cone margin), every polish round and the time of each phase to stderr.
//! `COERCE_DUMP_NONFINITE=DIR` writes the input of a solve whose result is not finite (an
//! error) to `DIR/rhat_PID.txt`, one number per line, for a bug report.
//!
//! Everything is done in scaled units (positions centred and divided by the mean edge bound,
//! `k^z` divided by its mean), so the answer does not depend on the units of length or on a
//! global scaling of `k^z`.

pub mod cone;
mod ipm;
mod polish;
pub mod reference;

use crate::error::check_input;
use crate::linalg::{BlockPattern, Llt, SymbolicLlt};
use crate::{PhysicsError, Result};
use coerce_mesh::{edge_ratios, RestState, Topology};
use rayon::prelude::*;
use std::sync::OnceLock;
use std::time::Instant;

/// The tightest tolerance the interior point resumes to when polishes fail; its answer then
/// is the interior point's. 1e-10 until 2026-12-18, while the dual residual still grew as 1/μ
/// in the last iterations (see the Newton direction in `ipm.rs`); now that it stays below
/// about 1e-11 down to μ = 1e-11, resuming to 1e-12 pays: on strong stretches of the `paper`
/// shirt 40 of 40 polish, against 39 stopping at 1e-10 (and 32 before the fix).
pub const TIGHTEST_TOLERANCE: f64 = 1e-12;

/// The multiplier refit of a polish is tried only where its stationarity is at most this
/// (the case it certifies started at 5.3e-8; an augmented Lagrangian that ends far from
/// stationary has not found the point, whatever its multipliers).
const REFIT_BELOW: f64 = 1e-5;

/// Parameters of the inextensibility projection.
#[derive(Clone, Debug)]
pub struct InextensibleParams {
    /// Allowed stretch ε: edges may reach `(1 + ε)` times their rest length.
    pub eps: f64,
    /// Primal residual tolerance of the interior-point phase (scaled units; the dual residual
    /// is allowed 1000×). The active-set polish then takes the solution to machine precision;
    /// where it cannot certify the KKT conditions, the interior point resumes 100× tighter
    /// (down to [`TIGHTEST_TOLERANCE`]). Default 1e-8. At 1e-6 the bench instances and a
    /// `paper`-shirt network prediction need two or three fewer interior-point iterations,
    /// but the active set is identified less reliably: on the coarse test shirt four polish
    /// attempts failed before the interior point had to resume, and on the prediction three
    /// were needed (2026-12-17).
    pub tolerance: f64,
    /// Tolerance on the mean complementarity `sᵀz / m` of the interior-point phase.
    pub gap_tolerance: f64,
    /// Iteration limit of the interior-point method.
    pub max_iterations: usize,
    /// Solve on a working set of edges (constraint generation), the default: the interior
    /// point and the polish see only the edges within [`WORKING_SET_MARGIN`] of their bound at
    /// r̂; every other edge is checked at the solution, and any found beyond its bound joins
    /// the set for another round. Exact: the optimum of the reduced problem that satisfies
    /// every omitted constraint satisfies the KKT conditions of the full problem with zero
    /// multipliers for those. `false` solves on every edge from the start.
    pub working_set: bool,
}

impl Default for InextensibleParams {
    fn default() -> Self {
        InextensibleParams {
            eps: 0.1,
            tolerance: 1e-8,
            gap_tolerance: 1e-8,
            max_iterations: 80,
            working_set: true,
        }
    }
}

/// The inextensibility projection for one mesh: built once (rest state, masses, symbolic
/// factorization), applied to many predictions, shareable across threads.
pub struct InextensibilityLayer {
    pub(crate) n: usize,
    pub(crate) edges: Vec<[usize; 2]>,
    /// Scaled edge bounds `(1 + ε) L_e / ℓ`.
    pub(crate) lmax: Vec<f64>,
    /// Scaled zero-length spring stiffnesses `k_i / k̄`.
    pub(crate) k: Vec<f64>,
    /// Length scale ℓ (mean edge bound, input units).
    pub(crate) length_scale: f64,
    /// Stiffness scale k̄ (mean positive `k`, input units).
    pub(crate) kbar: f64,
    pub(crate) pattern: BlockPattern,
    pub(crate) symbolic: SymbolicLlt,
    pub(crate) params: InextensibleParams,
    lmax_input: Vec<f64>,
}

/// Figures of one forward (and backward) solve.
#[derive(Clone, Debug, Default)]
pub struct InextensibleStats {
    /// Interior-point iterations (over all rounds of the working set).
    pub iterations: usize,
    /// Numeric sparse Cholesky factorizations of the reduced matrix `M` (one per
    /// interior-point iteration): the forward pass's main cost. `M` is over the working set's
    /// edges ([`InextensibleParams::working_set`]), or over all mesh edges.
    pub factorizations: usize,
    /// Triangular solve pairs with those (two per iteration, more where refined).
    pub solves: usize,
    /// Factorizations in the polish, on the pattern of the active edges only (on the `paper`
    /// shirt about 25× cheaper than one of `M`); the backward pass adds one more.
    pub polish_factorizations: usize,
    /// Solves with those.
    pub polish_solves: usize,
    /// Final primal residual (scaled, relative to the mean edge bound).
    pub primal_residual: f64,
    /// Final dual residual (relative).
    pub dual_residual: f64,
    /// Final mean complementarity of the interior-point phase.
    pub gap: f64,
    /// True when the active-set polish converged and passed the KKT check (the usual case);
    /// false when the interior-point solution is returned as it is.
    pub polished: bool,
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
    /// Rounds of constraint generation ([`InextensibleParams::working_set`]); 0 when the
    /// problem was solved on every edge from the start.
    pub working_set_rounds: usize,
    /// Edges in the last problem solved (all of them without a working set).
    pub working_set_edges: usize,
}

/// The result of [`InextensibilityLayer::forward`]; keeps what the backward pass needs.
pub struct InextensibleSolution<'a> {
    layer: &'a InextensibilityLayer,
    /// The projected positions r* (flat, input units).
    pub r_star: Vec<f64>,
    /// Solver figures.
    pub stats: InextensibleStats,
    /// How the derivative is taken.
    deriv: Derivative,
    factor: OnceLock<Result<Llt>>,
}

/// Edges whose length at r̂ is within this fraction of their bound join the initial working
/// set ([`InextensibleParams::working_set`]).
pub const WORKING_SET_MARGIN_INPUT: f64 = 0.02;

/// Edges within this fraction of their bound after the strain-limiting sweeps, or at the
/// solution of a round, join the working set.
pub const WORKING_SET_MARGIN: f64 = 0.05;

/// Gauss–Seidel strain-limiting sweeps that guess the first working set.
pub const WORKING_SET_SWEEPS: usize = 100;

/// How far the previous round's cones are moved off the boundary (along `e₀`, scaled units)
/// when the interior point resumes on a larger working set.
pub const WARM_SHIFT: f64 = 0.1;

/// Tolerance (primal residual and gap) at which the first round's interior point pauses to
/// check the omitted edges at its iterate.
pub const PROBE_TOLERANCE: f64 = 1e-3;

/// The slack of an edge added to the working set mid-solve starts at this multiple of
/// `max(l, l^max)` along `e₀` (its length `l` at the iterate), just inside the cone.
pub const ADDED_SLACK: f64 = 1.02;

/// A working set larger than this fraction of the edges is not worth it: the problem is solved
/// on every edge instead.
pub const WORKING_SET_MAX_FRACTION: f64 = 0.6;

/// The most rounds of constraint generation before solving on every edge.
pub const WORKING_SET_ROUNDS: usize = 4;

/// The result of one solve on a layer's edges.
struct Core {
    x: Vec<f64>,
    deriv: Derivative,
    st: ipm::IpmState,
    /// Polish rounds and the KKT residual, when polished.
    polish: Option<(usize, f64)>,
}

/// What the backward pass differentiates.
enum Derivative {
    /// Input already feasible: r* = r̂, the Jacobian is the identity.
    Identity,
    /// Polished solution: exact derivative on the active set (scaled x and multipliers).
    Active {
        x: Vec<f64>,
        active: Vec<(usize, f64)>,
        pattern: Box<polish::ActivePattern>,
    },
    /// Interior-point solution only: the reduced Newton matrix at the final iterate, and the
    /// duals `z_e₀` (scaled multipliers).
    Interior(Vec<cone::Nt>, Vec<f64>),
}

impl InextensibilityLayer {
    /// Builds the layer from a topology, a rest state and the zero-length spring stiffnesses
    /// `k` (normally the lumped masses; zero entries, e.g. isolated vertices, are replaced by
    /// the mean, which does not change r*).
    pub fn new(
        topo: &Topology,
        rest: &RestState,
        k: &[f64],
        params: InextensibleParams,
    ) -> Result<Self> {
        let n = topo.n_vertices;
        check_input("k", k, n)?;
        if !(params.eps >= 0.0 && params.eps.is_finite()) {
            return Err(PhysicsError::Param(format!(
                "eps = {} must be ≥ 0",
                params.eps
            )));
        }
        if k.iter().any(|&v| v < 0.0) {
            return Err(PhysicsError::Param("negative zero-length stiffness".into()));
        }
        let kbar = k.iter().sum::<f64>() / k.iter().filter(|&&v| v > 0.0).count().max(1) as f64;
        if !(kbar > 0.0) {
            return Err(PhysicsError::Param(
                "all zero-length stiffnesses are zero".into(),
            ));
        }
        let lmax_input: Vec<f64> = rest
            .edge_lengths
            .iter()
            .map(|l| (1.0 + params.eps) * l)
            .collect();
        let length_scale = lmax_input.iter().sum::<f64>() / lmax_input.len().max(1) as f64;
        if !(length_scale > 0.0) {
            return Err(PhysicsError::Param("mesh has no edges".into()));
        }
        let pattern = BlockPattern::new(n, &topo.edges);
        let symbolic = SymbolicLlt::new(&pattern)?;
        Ok(InextensibilityLayer {
            n,
            edges: topo.edges.clone(),
            lmax: lmax_input.iter().map(|l| l / length_scale).collect(),
            k: k.iter()
                .map(|&v| if v > 0.0 { v / kbar } else { 1.0 })
                .collect(),
            length_scale,
            kbar,
            pattern,
            symbolic,
            params,
            lmax_input,
        })
    }

    /// Builds the layer for a mesh in its rest positions, with `k^z` the lumped masses
    /// (`density` × one third of the adjacent rest triangle areas).
    pub fn from_rest_mesh(
        rest_positions: &[f64],
        faces: &[[usize; 3]],
        density: f64,
        params: InextensibleParams,
    ) -> Result<Self> {
        let (topo, rest, m) = RestState::from_mesh(rest_positions, faces, density)?;
        Self::new(&topo, &rest, &m, params)
    }

    /// Number of vertices.
    pub fn n_vertices(&self) -> usize {
        self.n
    }
    /// The constrained edges.
    pub fn edges(&self) -> &[[usize; 2]] {
        &self.edges
    }
    /// Edge bounds `(1 + ε) L_e` in input units.
    pub fn edge_bounds(&self) -> &[f64] {
        &self.lmax_input
    }
    /// The parameters.
    pub fn params(&self) -> &InextensibleParams {
        &self.params
    }

    /// Largest relative violation `max_e (‖x_i − x_j‖ / l_e^max − 1)` of positions `x`.
    pub fn max_violation(&self, x: &[f64]) -> f64 {
        edge_ratios(x, &self.edges, &self.lmax_input)
            .into_iter()
            .fold(f64::NEG_INFINITY, f64::max)
            - 1.0
    }

    /// `Σ ½ k_i ‖x_i − r̂_i‖²` in input units.
    pub fn objective(&self, x: &[f64], r_hat: &[f64]) -> f64 {
        (0..self.n)
            .map(|i| {
                0.5 * self.kbar
                    * self.k[i]
                    * (0..3)
                        .map(|a| (x[3 * i + a] - r_hat[3 * i + a]).powi(2))
                        .sum::<f64>()
            })
            .sum()
    }

    /// The zero-length spring stiffnesses `k_i` used (input units).
    pub fn stiffnesses(&self) -> Vec<f64> {
        self.k.iter().map(|v| v * self.kbar).collect()
    }

    pub(crate) fn scale(&self, r: &[f64]) -> (Vec<f64>, [f64; 3]) {
        let mut c = [0.0; 3];
        for i in 0..self.n {
            for a in 0..3 {
                c[a] += r[3 * i + a] / self.n as f64;
            }
        }
        let x = r
            .iter()
            .enumerate()
            .map(|(k, v)| (v - c[k % 3]) / self.length_scale)
            .collect();
        (x, c)
    }

    pub(crate) fn unscale(&self, x: &[f64], c: [f64; 3]) -> Vec<f64> {
        x.iter()
            .enumerate()
            .map(|(k, v)| v * self.length_scale + c[k % 3])
            .collect()
    }

    /// Projects the prediction `r_hat` (flat, `3n`) onto the inextensible set (Eq. 1).
    ///
    /// An input that already satisfies every constraint (within 1e-12 relative) comes back
    /// unchanged. A solver failure is an error value.
    pub fn forward(&self, r_hat: &[f64]) -> Result<InextensibleSolution<'_>> {
        check_input("r_hat", r_hat, 3 * self.n)?;
        let t0 = Instant::now();
        let input_violation = self.max_violation(r_hat);
        let mut stats = InextensibleStats {
            input_max_violation: input_violation,
            ..Default::default()
        };
        if input_violation <= 1e-12 {
            stats.max_violation = input_violation;
            stats.active_constraints = self.count_active(r_hat);
            stats.forward_seconds = t0.elapsed().as_secs_f64();
            return Ok(InextensibleSolution {
                layer: self,
                r_star: r_hat.to_vec(),
                stats,
                deriv: Derivative::Identity,
                factor: OnceLock::new(),
            });
        }
        let (xh, c) = self.scale(r_hat);
        let mut work = ipm::Work::default();
        let core = match self.params.working_set {
            true => self.solve_working_set(&xh, &mut work)?,
            false => None,
        };
        let (core, working_set_edges) = match core {
            Some(core) => (core, work.working_set_edges),
            None => (self.solve_core(&xh, None, &mut work)?, self.edges.len()),
        };
        let Core {
            x,
            deriv,
            st,
            polish,
        } = core;
        if let Some((rounds, kkt)) = polish {
            stats.polished = true;
            stats.polish_iterations = rounds;
            stats.kkt_residual = kkt;
        }
        stats.working_set_rounds = work.working_set_rounds;
        stats.working_set_edges = working_set_edges;
        stats.iterations = st.iterations;
        stats.factorizations = work.factorizations;
        stats.solves = work.solves;
        stats.polish_factorizations = work.polish_factorizations;
        stats.polish_solves = work.polish_solves;
        stats.primal_residual = st.primal_residual;
        stats.dual_residual = st.dual_residual;
        stats.gap = st.gap;
        let r_star = self.unscale(&x, c);
        if r_star.iter().any(|v| !v.is_finite()) {
            if let Some(dir) = std::env::var_os("COERCE_DUMP_NONFINITE") {
                let p = std::path::Path::new(&dir).join(format!("rhat_{}.txt", std::process::id()));
                let txt: String = r_hat.iter().map(|v| format!("{v:e}\n")).collect();
                let _ = std::fs::write(p, txt);
            }
            return Err(PhysicsError::NotConverged {
                solver: "coerce-ipm",
                iterations: stats.iterations,
                residual: stats.primal_residual,
                reason: "the solution is not finite".into(),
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
            deriv,
            factor: OnceLock::new(),
        })
    }

    /// Interior point to a moderate tolerance, then the active-set polish; if the polish cannot
    /// certify the KKT conditions, the interior point resumes 100× tighter and retries.
    fn solve_core(
        &self,
        xh: &[f64],
        start: Option<ipm::IpmState>,
        work: &mut ipm::Work,
    ) -> Result<Core> {
        let (mut tol, mut gap_tol) = (self.params.tolerance, self.params.gap_tolerance);
        let t_ipm = Instant::now();
        let mut st = self.ipm(xh, tol, gap_tol, start, work)?;
        let trace = std::env::var_os("COERCE_IPM_TRACE").is_some();
        if trace {
            eprintln!(
                "ipm on {} edges: {:.1} ms",
                self.edges.len(),
                t_ipm.elapsed().as_secs_f64() * 1e3
            );
        }
        // the active set of the last polish that failed
        let mut failed: Option<Vec<usize>> = None;
        loop {
            // Active set: the dual exceeds the slack's distance to the cone boundary.
            let active: Vec<(usize, f64)> = (0..self.edges.len())
                .filter(|&e| st.z[e][0] > cone::margin(&st.s[e]))
                .map(|e| (e, st.z[e][0]))
                .collect();
            let edges: Vec<usize> = active.iter().map(|a| a.0).collect();
            // A tighter interior point with the same active set gives the polish the same
            // problem from a nearer start, and it fails the same way (seen on degenerate
            // active sets: the same rounds, to the digit): skip it.
            let polished = if failed.as_ref() == Some(&edges) {
                None
            } else {
                let t_pol = Instant::now();
                let p = self.polish_checked(xh, &st.x, active, work);
                if trace {
                    eprintln!("polish {:.1} ms", t_pol.elapsed().as_secs_f64() * 1e3);
                }
                p
            };
            failed = Some(edges);
            if let Some(p) = polished {
                return Ok(Core {
                    x: p.x.clone(),
                    deriv: Derivative::Active {
                        x: p.x,
                        active: p.active,
                        pattern: Box::new(p.pattern),
                    },
                    polish: Some((
                        work.polish_rounds,
                        p.constraint_residual.max(p.stationarity),
                    )),
                    st,
                });
            }
            if tol <= TIGHTEST_TOLERANCE {
                let nt =
                    st.s.iter()
                        .zip(&st.z)
                        .map(|(s, z)| cone::Nt::new(s, z))
                        .collect();
                let z0 = st.z.iter().map(|z| z[0]).collect();
                let x = std::mem::take(&mut st.x);
                return Ok(Core {
                    x,
                    deriv: Derivative::Interior(nt, z0),
                    polish: None,
                    st,
                });
            }
            tol *= 1e-2;
            gap_tol *= 1e-2;
            st = self.ipm(xh, tol, gap_tol, Some(st), work)?;
        }
    }

    /// Gauss–Seidel strain limiting of `xh` (scaled units): `sweeps` passes over the edges,
    /// each moving the two ends of an edge longer than its bound towards each other, in inverse
    /// proportion to their stiffnesses, until it is at its bound. An approximation of the
    /// projection, used to guess its active set.
    fn strain_limited(&self, xh: &[f64], sweeps: usize) -> Vec<f64> {
        let mut x = xh.to_vec();
        for _ in 0..sweeps {
            for (e, &[i, j]) in self.edges.iter().enumerate() {
                let (d, l) = self.edge_vector(&x, e);
                if l > self.lmax[e] {
                    let (wi, wj) = (1.0 / self.k[i], 1.0 / self.k[j]);
                    let f = (l - self.lmax[e]) / (l * (wi + wj));
                    for a in 0..3 {
                        x[3 * i + a] -= wi * f * d[a];
                        x[3 * j + a] += wj * f * d[a];
                    }
                }
            }
        }
        x
    }

    /// Edge `e`'s vector `x_i − x_j` and its length.
    pub(crate) fn edge_vector(&self, x: &[f64], e: usize) -> ([f64; 3], f64) {
        let [i, j] = self.edges[e];
        let d = [
            x[3 * i] - x[3 * j],
            x[3 * i + 1] - x[3 * j + 1],
            x[3 * i + 2] - x[3 * j + 2],
        ];
        (d, (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt())
    }

    /// The layer restricted to the edges `ws` (same vertices, masses and scales).
    fn restricted(&self, ws: &[usize]) -> Result<InextensibilityLayer> {
        let edges: Vec<[usize; 2]> = ws.iter().map(|&e| self.edges[e]).collect();
        let pattern = BlockPattern::new(self.n, &edges);
        let symbolic = SymbolicLlt::new(&pattern)?;
        Ok(InextensibilityLayer {
            n: self.n,
            lmax: ws.iter().map(|&e| self.lmax[e]).collect(),
            lmax_input: ws.iter().map(|&e| self.lmax_input[e]).collect(),
            edges,
            k: self.k.clone(),
            length_scale: self.length_scale,
            kbar: self.kbar,
            pattern,
            symbolic,
            params: self.params.clone(),
        })
    }

    /// Constraint generation ([`InextensibleParams::working_set`]).
    ///
    /// The first working set holds the edges within [`WORKING_SET_MARGIN_INPUT`] of their
    /// bound at `xh` and those within [`WORKING_SET_MARGIN`] of it after
    /// [`WORKING_SET_SWEEPS`] Gauss–Seidel strain-limiting sweeps ([`Self::strain_limited`]),
    /// a cheap guess of which edges the projection pulls tight. After each solve (interior
    /// point and polish on the working set's own pattern and symbolic analysis), every omitted
    /// edge is checked at the solution. When one is beyond its bound, it joins the set with
    /// the one-ring of its vertices and every edge within the margin of its bound, and the
    /// interior point resumes from the previous round's iterate ([`WARM_SHIFT`]). The first
    /// round's interior point also pauses once at [`PROBE_TOLERANCE`] for the same check at
    /// its iterate, and continues on the grown set from there. At most
    /// [`WORKING_SET_ROUNDS`] rounds. `None` (solve on every edge instead) when the set grows
    /// past [`WORKING_SET_MAX_FRACTION`] of the edges, when a round fails or ends unpolished
    /// with an omitted edge violated, or when the rounds run out. A round that ends unpolished
    /// (a degenerate active set on which the polish fails) with every omitted edge feasible is
    /// the answer: its interior point, extended to every edge
    /// ([`Self::interior_on_every_edge`]).
    fn solve_working_set(&self, xh: &[f64], work: &mut ipm::Work) -> Result<Option<Core>> {
        let m = self.edges.len();
        let ratio = |x: &[f64], e: usize| self.edge_vector(x, e).1 / self.lmax[e];
        // the omitted edges longer than `bound` times their limit at `x`
        let violated_at = |in_set: &[bool], x: &[f64], bound: f64| -> Vec<usize> {
            (0..m)
                .filter(|&e| !in_set[e] && ratio(x, e) > bound)
                .collect()
        };
        let (d1, d2) = (WORKING_SET_MARGIN_INPUT, WORKING_SET_MARGIN);
        let trace = std::env::var_os("COERCE_IPM_TRACE").is_some();
        let trace_t = |what: &str, t: Instant| {
            if trace {
                eprintln!("{what}: {:.2} ms", t.elapsed().as_secs_f64() * 1e3)
            }
        };
        // a prediction with most edges near their bound (an untrained network's) is solved on
        // every edge: no sweeps spent on it
        let near_at_input = (0..m).filter(|&e| ratio(xh, e) > 1.0 - d1).count();
        if near_at_input as f64 > WORKING_SET_MAX_FRACTION * m as f64 {
            return Ok(None);
        }
        let t_gs = Instant::now();
        let xg = self.strain_limited(xh, WORKING_SET_SWEEPS);
        trace_t("strain-limiting sweeps", t_gs);
        let mut in_set: Vec<bool> = (0..m)
            .map(|e| ratio(xh, e) > 1.0 - d1 || ratio(&xg, e) > 1.0 - d2)
            .collect();
        // the previous round's final interior-point state and working set
        let mut last: Option<(ipm::IpmState, Vec<usize>, f64)> = None;
        let mut probed = false;
        // interior-point iterations of the earlier rounds
        let mut iterations = 0;
        for _ in 0..WORKING_SET_ROUNDS {
            let ws: Vec<usize> = (0..m).filter(|&e| in_set[e]).collect();
            if ws.len() as f64 > WORKING_SET_MAX_FRACTION * m as f64 {
                return Ok(None);
            }
            work.working_set_rounds += 1;
            work.working_set_edges = ws.len();
            let t_r = Instant::now();
            let sub = self.restricted(&ws)?;
            trace_t("working set's pattern and symbolic analysis", t_r);
            // from the second round on, the interior point resumes from the previous round's
            // iterate (its cones moved off the boundary by WARM_SHIFT when that round had
            // converged); added edges start just inside their cone (ADDED_SLACK)
            let mut start = last
                .take()
                .map(|(pst, pws, tau)| self.map_ipm_state(pst, &pws, &ws, tau));
            // the first round's interior point stops early, at PROBE_TOLERANCE, to check the
            // omitted edges at its iterate: edges pulled past their bound show up there
            // already, and joining them now costs less than a second round
            if !probed {
                probed = true;
                let st = match sub.ipm(xh, PROBE_TOLERANCE, PROBE_TOLERANCE, start.take(), work) {
                    Ok(st) => st,
                    Err(_) => return Ok(None),
                };
                let violated = violated_at(&in_set, &st.x, 1.0);
                if trace {
                    eprintln!(
                        "probe after {} iterations: {} omitted edges violated",
                        st.iterations,
                        violated.len()
                    );
                }
                if !violated.is_empty() {
                    self.grow_working_set(&mut in_set, &st.x, &violated, d2);
                    iterations += st.iterations;
                    last = Some((st, ws, 0.0));
                    continue;
                }
                start = Some(st);
            }
            let t_c = Instant::now();
            let core = match sub.solve_core(xh, start, work) {
                Ok(c) => c,
                Err(_) => return Ok(None),
            };
            let Core {
                x,
                deriv,
                st,
                polish,
            } = core;
            trace_t("solve on the working set", t_c);
            let violated = violated_at(&in_set, &x, 1.0 + 1e-13);
            if trace {
                eprintln!(
                    "working set of {} edges: {} omitted edges violated",
                    ws.len(),
                    violated.len()
                );
            }
            if violated.is_empty() {
                // back to the full layer's edge indices
                let deriv = match deriv {
                    Derivative::Active {
                        x: xa,
                        active,
                        pattern,
                    } => Derivative::Active {
                        x: xa,
                        active: active.into_iter().map(|(e, l)| (ws[e], l)).collect(),
                        pattern,
                    },
                    // The polish did not pass its check (a degenerate active set, on which
                    // it can cycle), so the working set's interior point, at its tightest
                    // tolerance, is the answer. Every omitted edge is strictly feasible
                    // there: its constraint is inactive, with a zero multiplier, so solving
                    // again on every edge (as this did until 2026-12-18) repeats the same
                    // interior point and the same failing polish, at about 20× the cost.
                    Derivative::Interior(nt, z0) => {
                        let (nt, z0) = self.interior_on_every_edge(&x, &ws, nt, z0);
                        Derivative::Interior(nt, z0)
                    }
                    Derivative::Identity => return Ok(None),
                };
                let mut st = st;
                st.iterations += iterations;
                return Ok(Some(Core {
                    x,
                    deriv,
                    st,
                    polish,
                }));
            }
            if !matches!(deriv, Derivative::Active { .. }) {
                return Ok(None);
            }
            self.grow_working_set(&mut in_set, &x, &violated, d2);
            iterations += st.iterations;
            last = Some((st, ws, WARM_SHIFT));
        }
        Ok(None)
    }

    /// The interior-point derivative data of a working set's solution (`nt`, `z0` per edge of
    /// `ws`) extended to every edge of this layer. An omitted edge is strictly inside its
    /// bound at `x`: it gets a zero multiplier and the scaling of an inactive cone, slack
    /// `(max(l^max, (1 + 1e-6) l), x_i − x_j)` with a dual of `1e-12 · l^max` on its axis, whose term in `M`
    /// (about `z₀ / (l^max − l)`) is negligible against the mass term.
    fn interior_on_every_edge(
        &self,
        x: &[f64],
        ws: &[usize],
        nt: Vec<cone::Nt>,
        z0: Vec<f64>,
    ) -> (Vec<cone::Nt>, Vec<f64>) {
        let m = self.edges.len();
        let pos = self.positions_in(ws);
        let mut nt_full = Vec::with_capacity(m);
        let mut z_full = vec![0.0; m];
        for e in 0..m {
            if pos[e] != usize::MAX {
                nt_full.push(nt[pos[e]]);
                z_full[e] = z0[pos[e]];
            } else {
                // (an omitted edge may sit within 1e-13 of its bound: keep the slack inside)
                let (d, l) = self.edge_vector(x, e);
                let s = [self.lmax[e].max(1.000_001 * l), d[0], d[1], d[2]];
                let z = [1e-12 * self.lmax[e], 0.0, 0.0, 0.0];
                nt_full.push(cone::Nt::new(&s, &z));
            }
        }
        (nt_full, z_full)
    }

    /// For every edge of this layer, its position in the working set `ws` (edge indices of
    /// this layer), or `usize::MAX` where it is not in it.
    fn positions_in(&self, ws: &[usize]) -> Vec<usize> {
        let mut pos = vec![usize::MAX; self.edges.len()];
        for (k, &e) in ws.iter().enumerate() {
            pos[e] = k;
        }
        pos
    }

    /// Adds to the working set the `violated` edges, the edges between vertices of their
    /// one-ring (what pulls an edge past its bound usually pulls its neighbours next), and
    /// every edge within `margin` of its bound at `x`.
    fn grow_working_set(&self, in_set: &mut [bool], x: &[f64], violated: &[usize], margin: f64) {
        let mut near = vec![false; self.n];
        for &e in violated {
            let [i, j] = self.edges[e];
            near[i] = true;
            near[j] = true;
        }
        let mut ring = near.clone();
        for &[i, j] in &self.edges {
            if near[i] || near[j] {
                ring[i] = true;
                ring[j] = true;
            }
        }
        for (e, v) in in_set.iter_mut().enumerate() {
            let [i, j] = self.edges[e];
            if (ring[i] && ring[j]) || self.edge_vector(x, e).1 > (1.0 - margin) * self.lmax[e] {
                *v = true;
            }
        }
    }

    /// The interior-point state `pst` of the working set `pws` carried over to the working set
    /// `ws` (full edge indices): kept cones moved off the boundary by `tau` along `e₀`, added
    /// edges started just inside their cone at `pst.x` ([`ADDED_SLACK`]).
    fn map_ipm_state(
        &self,
        pst: ipm::IpmState,
        pws: &[usize],
        ws: &[usize],
        tau: f64,
    ) -> ipm::IpmState {
        let pos = self.positions_in(pws);
        let (mut sv, mut zv) = (Vec::with_capacity(ws.len()), Vec::with_capacity(ws.len()));
        for &e in ws {
            if pos[e] != usize::MAX {
                let (mut se, mut ze) = (pst.s[pos[e]], pst.z[pos[e]]);
                se[0] += tau;
                ze[0] += tau;
                sv.push(se);
                zv.push(ze);
            } else {
                // the slack just inside the cone, `(1.02 max(l, l^max), x_i − x_j)`, rather than
                // the cold start's `l + l^max`: 15 % fewer interior-point iterations over 14
                // network outputs (214 against 251), 21 against 23 on the large bench grid
                let (d, l) = self.edge_vector(&pst.x, e);
                let se = [ADDED_SLACK * l.max(self.lmax[e]), d[0], d[1], d[2]];
                let ze = [1.0, 0.0, 0.0, 0.0];
                sv.push(se);
                zv.push(ze);
            }
        }
        ipm::IpmState {
            x: pst.x,
            s: sv,
            z: zv,
            iterations: 0,
            primal_residual: f64::NAN,
            dual_residual: f64::NAN,
            gap: f64::NAN,
        }
    }

    /// Polishes and checks the KKT conditions of the full problem, adjusting the active set up
    /// to three times after a converged polish (dropping negative multipliers, adding
    /// violated edges). `None` when the check does not pass, or when a polish does not
    /// converge.
    fn polish_checked(
        &self,
        xh: &[f64],
        x0: &[f64],
        mut active: Vec<(usize, f64)>,
        work: &mut ipm::Work,
    ) -> Option<polish::Polished> {
        // each adjustment restarts from the previous polish, which is nearer than x0
        let mut start = x0.to_vec();
        for _ in 0..4 {
            let mut p = self.polish(xh, &start, active.clone(), work).ok()?;
            // Constraints that hold with multipliers that do not (yet) make the point
            // stationary: where the active edges are dependent the multipliers are not
            // unique and the augmented Lagrangian converges to them slowly; a non-negative
            // least-squares fit can certify the point (on a strongly stretched 55 × 53 grid,
            // stationarity 5.3e-8 → 5.1e-13 with every multiplier positive).
            if p.constraint_residual <= polish::CONSTRAINT_TOLERANCE
                && p.stationarity > polish::STATIONARITY_TOLERANCE
                && p.stationarity <= REFIT_BELOW
            {
                let before = p.stationarity;
                let after = self.refit_multipliers(xh, &mut p);
                if std::env::var_os("COERCE_IPM_TRACE").is_some() {
                    eprintln!("refit multipliers: stationarity {before:.1e} -> {after:.1e}");
                }
            }
            let lam_min = p.active.iter().map(|a| a.1).fold(f64::INFINITY, f64::min);
            let in_set: std::collections::HashSet<usize> = p.active.iter().map(|a| a.0).collect();
            let violated: Vec<usize> = (0..self.edges.len())
                .filter(|e| !in_set.contains(e))
                .filter(|&e| self.edge_vector(&p.x, e).1 > self.lmax[e] * (1.0 + 1e-13))
                .collect();
            // (NaN compares false: a non-finite polish never passes)
            let converged = p.constraint_residual <= polish::CONSTRAINT_TOLERANCE
                && p.stationarity <= polish::STATIONARITY_TOLERANCE
                && p.x.iter().all(|v| v.is_finite());
            if std::env::var_os("COERCE_IPM_TRACE").is_some() {
                eprintln!(
                    "polish check: converged {converged} ({:.1e}, {:.1e}), {} violated, min λ {lam_min:.2e}",
                    p.constraint_residual,
                    p.stationarity,
                    violated.len()
                );
            }
            if converged && violated.is_empty() && !(lam_min < -1e-12) {
                return Some(p);
            }
            // An unconverged polish's multipliers and constraint values say little about
            // which edges to drop or add: on 136 strongly stretched instances
            // (`examples/inext_sweep.rs`) no adjustment after one ever led to a polish that
            // passed, and each cost up to 30 rounds.
            if !converged {
                return None;
            }
            active = p.active.iter().copied().filter(|a| a.1 >= 0.0).collect();
            active.extend(violated.into_iter().map(|e| (e, 0.0)));
            start = p.x;
        }
        None
    }

    /// [`InextensibilityLayer::forward`] over many predictions, in parallel.
    pub fn forward_batch(&self, r_hats: &[Vec<f64>]) -> Vec<Result<InextensibleSolution<'_>>> {
        r_hats.par_iter().map(|r| self.forward(r)).collect()
    }

    fn count_active(&self, x: &[f64]) -> usize {
        edge_ratios(x, &self.edges, &self.lmax_input)
            .into_iter()
            .filter(|&r| r >= 1.0 - 1e-7)
            .count()
    }
}

impl InextensibleSolution<'_> {
    fn factor(&self) -> Result<&Llt> {
        let l = self.layer;
        let f = self.factor.get_or_init(|| match &self.deriv {
            Derivative::Identity => unreachable!("identity needs no factorization"),
            Derivative::Active { x, active, pattern } => {
                l.factor_active(x, active, polish::RHO_TANGENT, pattern)
            }
            Derivative::Interior(nt, _) => l.factor_reduced(nt),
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
            Derivative::Active { x, active, pattern } => {
                Ok(l.tangent_solve(x, active, pattern, self.factor()?, v))
            }
            Derivative::Interior(..) => {
                let mut y = v.to_vec();
                l.symbolic.solve_in_place(self.factor()?, &mut y);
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
            Derivative::Interior(_, z0) => {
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
    /// is the exact `Z (Zᵀ H Z)⁻¹ Zᵀ` of the active set (see [`polish`](self)); this is the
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
