//! The quasistatic layer (Sections 5–6.2): the cloth equilibrium
//!
//! ```text
//! r* = argmin_r E(r),  E = Σ_edges ½ k_L (l − l̄)² + Σ_bending ½ k_B (l − l̄)²
//!                        + Σ_axial ½ k_A ‖(1−u) r_a + u r_b − (1−v) r_c − v r_d‖²
//!                        + Σ_i ½ μ_i m_i ‖r_i − r̂_i‖²,
//! ```
//!
//! found by Newton's method with a line search ([`newton`]), and its adjoint (Eq. 12–16):
//! with `η = H⁻¹ ∂E_loss/∂r*` (H the Hessian of E at r*),
//! `∂E_loss/∂r̂_i = μ_i m_i η_i`, `∂E_loss/∂μ_i = −m_i (r*_i − r̂_i)·η_i` and
//! `∂E_loss/∂μ = Σ_i ∂E_loss/∂μ_i` for a global μ.
//!
//! The backward pass uses the **exact** Hessian at the solution, which gives exact gradients
//! at a minimum; it falls back to the definiteness-fixed Hessian (an approximation, flagged in
//! [`QuasistaticGrad::exact_hessian`]) only if the exact one is not positive definite there.

mod newton;

pub use newton::ExternalPotential;

use crate::error::check_input;
use crate::linalg::{pcg_with, Llt, LumpedPattern, SymbolicLlt};
use crate::springs::SpringModel;
pub use crate::springs::{EnergyTerms, Material, Stiffness};
use crate::{PhysicsError, Result};
use coerce_mesh::{RestState, Topology};
use rayon::prelude::*;
use std::sync::OnceLock;

/// Which linear solver the Newton iterations use ([`LinearSolver::Auto`] by default).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LinearSolver {
    /// Sparse Cholesky (faer), symbolic analysis once per mesh.
    Cholesky,
    /// Block-Jacobi preconditioned conjugate gradients with inexact Newton tolerances.
    Pcg,
    /// Sparse Cholesky whose factor is kept across Newton iterations as the preconditioner of
    /// conjugate gradients on the current Hessian (inexact Newton tolerances), and replaced by
    /// a fresh factorization only when CG does not converge within a few iterations.
    CholeskyReuse,
    /// Block-Jacobi PCG while it is cheap, Cholesky from the first Newton step where it is
    /// not: each PCG solve (truncated at negative curvature, as with [`LinearSolver::Pcg`])
    /// may take at most [`QuasistaticLayer::auto_cg_budget`] CG iterations (about 1.3
    /// factorizations' worth on the `paper` shirt); a solve that needs more is redone by
    /// Cholesky, and the remaining Newton steps use Cholesky too. Deterministic: the switch
    /// depends on iteration counts, never on timings. PCG wins where the zero-length springs
    /// dominate the Newton matrix (large μ) and in the loose-tolerance early steps; Cholesky
    /// where CG needs hundreds of iterations (small μ, the tight final steps), and its last
    /// exact-Hessian factor then serves the backward pass.
    #[default]
    Auto,
}

/// Parameters of the quasistatic solve.
#[derive(Clone, Debug)]
pub struct QuasistaticParams {
    /// Spring stiffnesses.
    pub material: Material,
    /// Convergence: `‖∇E‖∞ ≤ tolerance · F`, with `F` the force scale (largest per-vertex
    /// stiffness × mean rest edge length). r* is then accurate to about `tolerance` times the
    /// Hessian's condition number (relative): enough for training, but finite differences of
    /// r* at h = 1e-6 m see it (relative errors up to 3e-4 on the coarse shirt at μ ≈ 0.1);
    /// such checks, and one-off results, should ask for 1e-12 or below (`coerce project
    /// quasistatic` does).
    pub tolerance: f64,
    /// Newton iteration limit.
    pub max_iterations: usize,
    /// Linear solver ([`LinearSolver::Auto`] by default).
    pub solver: LinearSolver,
    /// Return the last iterate, with `stats.converged == false`, when the iteration limit is
    /// reached, instead of an error: for time integrators that give each step a fixed Newton
    /// budget (the simulator). Off for the physics layers.
    pub inexact_ok: bool,
    /// Newton matrices without the bending pairs' couplings: their off-diagonal blocks are
    /// lumped onto the diagonal (a majorizer of the Hessian, see
    /// [`crate::linalg::LumpedPattern`]), so each factorization has the mesh-edge pattern
    /// only, about three times cheaper on the shirt, at the price of linear convergence in the
    /// weak bending terms. For the simulator, whose steps carry a large mass term; the adjoint
    /// always uses the full Hessian.
    pub lump_bending: bool,
    /// Converge instead when every vertex's residual force over its mass,
    /// `max_a |∂E/∂x_ia| / m_i`, is at most this (an acceleration: m/s² for SI inputs). For
    /// the simulator, whose forces that matter (gravity) are tiny against the stiffness-based
    /// force scale of `tolerance`.
    pub acceleration_tolerance: Option<f64>,
    /// Extend an accepted full Newton step taken with the definiteness-fixed Hessian by
    /// doubling it (up to 16×) while the energy keeps decreasing. Network outputs are full of
    /// compressed, still-buckling regions where the fixed Hessian overestimates the curvature
    /// and plain Newton creeps (150+ iterations on a `paper` prediction at μ = 1).
    pub extrapolate: bool,
    /// The Newton matrix far from the solution (close to it the exact Hessian is always tried
    /// first).
    pub newton_matrix: NewtonMatrix,
    /// The relative force residual below which a Newton step solved by CG ([`LinearSolver::Pcg`],
    /// [`LinearSolver::Auto`] while on PCG) uses the exact Hessian, with CG truncated at
    /// negative curvature, instead of the definiteness-fixed one. (A step by factorization
    /// tries the exact Hessian below 1e-3.) Default 1e-2: on five trained-network outputs of
    /// the `paper` shirt, Auto did 9 % less work than with 1e-3 (CG iterations plus 150 per
    /// factorization) and 4.5 % more on 24 synthetic distortions (docs/BENCHMARKS.md, "When to
    /// try the exact Hessian"). The simulator keeps 1e-3, so that its data sets stay
    /// reproducible.
    pub exact_cg_below: f64,
}

/// The SPD matrix of a Newton step where the exact Hessian may be indefinite.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NewtonMatrix {
    /// The per-spring definiteness fix of Teran et al. 2005: a compressed spring's negative
    /// transverse stiffness `k (1 − l̄/l)(I − n nᵀ)` is dropped. Always SPD (the zero-length
    /// springs), but where a compressed region still has to buckle it overestimates the
    /// curvature, and Newton creeps.
    DefinitenessFix,
    /// The exact Hessian plus `τ · diag(k_i)` (`k_i` the summed spring stiffness at vertex
    /// `i`), with the smallest `τ` that factors, adapted across iterations (÷3 after a
    /// success, ×10 after a failure; after six failures the definiteness fix is used). Keeps
    /// the negative curvature that drives buckling; only with the Cholesky solvers (PCG falls
    /// back to the definiteness fix), at the price of a failed factorization now and then.
    /// About half the iterations of the fix on network outputs, but it may end in another
    /// local minimum than the fix would, and neighbouring inputs may end in different ones
    /// (a finite-difference check of dE/dμ failed at 3e-5): not the default.
    ShiftedExact,
}

impl Default for QuasistaticParams {
    fn default() -> Self {
        QuasistaticParams {
            material: Material::default(),
            tolerance: 1e-10,
            max_iterations: 200,
            solver: LinearSolver::Auto,
            inexact_ok: false,
            lump_bending: false,
            acceleration_tolerance: None,
            extrapolate: true,
            newton_matrix: NewtonMatrix::DefinitenessFix,
            exact_cg_below: 1e-2,
        }
    }
}

/// The zero-length spring scalings.
#[derive(Clone, Debug, PartialEq)]
pub enum Mu {
    /// One μ for every vertex.
    Global(f64),
    /// One μ_i per vertex.
    PerVertex(Vec<f64>),
}

/// Figures of one solve.
#[derive(Clone, Debug, Default)]
pub struct QuasistaticStats {
    /// Newton iterations.
    pub newton_iterations: usize,
    /// Of which with the definiteness-fixed Hessian.
    pub fixed_hessian_iterations: usize,
    /// Numeric factorizations done (Cholesky) or total CG iterations (PCG).
    pub factorizations: usize,
    /// Total CG iterations (PCG solver).
    pub cg_iterations: usize,
    /// With [`LinearSolver::Auto`]: the Newton iteration at which PCG was given up for
    /// Cholesky (`None`: PCG throughout, or another solver).
    pub switched_to_cholesky: Option<usize>,
    /// With [`LinearSolver::Auto`]: the relative force residual at which PCG was given up
    /// (where a solve within the budget failed, or the `cholesky_below` hint of
    /// [`QuasistaticLayer::forward_hinted`] that made it skip PCG). A later solve of a nearby
    /// problem can pass it as that hint.
    pub switched_at_residual: Option<f64>,
    /// Final relative force residual `‖∇E‖∞ / F`.
    pub residual: f64,
    /// Whether the tolerance was reached (false only with `inexact_ok`).
    pub converged: bool,
    /// Energy terms at the solution (the zero-length term included).
    pub energy: EnergyTerms,
    /// Wall time, seconds.
    pub forward_seconds: f64,
}

/// The quasistatic layer of one mesh: built once, applied to many predictions.
pub struct QuasistaticLayer {
    pub(crate) model: SpringModel,
    pub(crate) masses: Vec<f64>,
    pub(crate) symbolic: SymbolicLlt,
    /// With [`QuasistaticParams::lump_bending`]: the edge-only Newton pattern and its analysis.
    pub(crate) lumped: Option<(LumpedPattern, SymbolicLlt)>,
    pub(crate) params: QuasistaticParams,
    /// Mean rest edge length.
    pub(crate) length_scale: f64,
    /// Per-vertex material stiffness sum (for the force scale).
    pub(crate) vertex_stiffness: Vec<f64>,
    /// CG iterations one PCG solve of [`LinearSolver::Auto`] may take.
    pub(crate) auto_cg_budget: usize,
}

/// The result of [`QuasistaticLayer::forward`]; keeps what the adjoint needs.
pub struct QuasistaticSolution<'a> {
    layer: &'a QuasistaticLayer,
    /// The equilibrium r* (flat).
    pub r_star: Vec<f64>,
    /// Solver figures.
    pub stats: QuasistaticStats,
    r_hat: Vec<f64>,
    mu: Vec<f64>,
    /// Exact-Hessian factorization from the last Newton step, when it was taken close enough
    /// to r* to precondition the adjoint solve.
    last_exact: Option<Llt>,
    /// The exact Hessian at r* (values), for the preconditioned adjoint solve.
    hessian_at_solution: OnceLock<Vec<f64>>,
    /// A fresh factorization at r* (exact, or definiteness-fixed when the exact one is not
    /// positive definite).
    factor: OnceLock<Result<(Llt, bool)>>,
}

/// Relative residual of the adjoint solve `H(r*) η = g` when it is done by CG preconditioned
/// with the last Newton iterate's factorization.
const ADJOINT_TOLERANCE: f64 = 1e-13;
/// CG iterations allowed for it before a fresh factorization at r* is used instead.
const ADJOINT_CG_ITERATIONS: usize = 20;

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
}

/// Scale κ of [`auto_cg_budget`]. Chosen by measurement (docs/BENCHMARKS.md, "Which linear
/// solver"): on the `paper` shirt it gives a budget of 191 CG iterations per solve, about 1.3
/// factorizations' worth since the block-wise sparse product (one factorization costs about
/// 150 CG iterations there). With the scalar product 0.08 (128) was fastest of the sweep
/// 0.03–0.12; with the block-wise one, 0.12 makes a network output at μ = 0.1 1.9× faster
/// (it then stays on PCG) for 4 % more at μ = 0.01, and the same at μ = 1.
const AUTO_FLOP_RATIO: f64 = 0.12;

/// The CG budget of one [`LinearSolver::Auto`] solve: `κ · flops(L) / nnz(A)`, with
/// `flops(L) = Σ_j c_j²` ([`SymbolicLlt::factor_flops`]), `nnz(A)` the scalar nonzeros of
/// the full matrix (one sparse product per CG iteration) and κ = [`AUTO_FLOP_RATIO`];
/// clamped to 10–2000.
fn auto_cg_budget(factor_flops: f64, p: &crate::linalg::BlockPattern) -> usize {
    let full = (2 * p.nnz()).saturating_sub(3 * p.n_vertices()).max(1) as f64;
    (AUTO_FLOP_RATIO * factor_flops / full)
        .round()
        .clamp(10.0, 2000.0) as usize
}

impl QuasistaticLayer {
    /// Builds the layer from a topology, rest state and lumped masses (zero masses, e.g. of
    /// isolated vertices, are replaced by the mean).
    pub fn new(
        topo: &Topology,
        rest: &RestState,
        masses: &[f64],
        params: QuasistaticParams,
    ) -> Result<Self> {
        check_input("masses", masses, topo.n_vertices)?;
        if masses.iter().any(|&m| m < 0.0) {
            return Err(PhysicsError::Param("negative vertex mass".into()));
        }
        // Vertices of zero mass (isolated vertices of a mesh file) carry no springs; giving
        // their zero-length spring the mean mass keeps the Hessian definite and leaves
        // r*_i = r̂_i there, as in the inextensibility layer.
        let positive: Vec<f64> = masses.iter().copied().filter(|&m| m > 0.0).collect();
        if positive.is_empty() {
            return Err(PhysicsError::Param("all vertex masses are zero".into()));
        }
        let mbar = positive.iter().sum::<f64>() / positive.len() as f64;
        let masses: Vec<f64> = masses
            .iter()
            .map(|&m| if m > 0.0 { m } else { mbar })
            .collect();
        let masses = &masses[..];
        // a relative force tolerance of 1 or more would accept any starting point
        if !(params.tolerance > 0.0 && params.tolerance < 1.0) {
            return Err(PhysicsError::Param(format!(
                "tolerance must be in (0, 1), got {}",
                params.tolerance
            )));
        }
        if !(params.exact_cg_below > 0.0 && params.exact_cg_below.is_finite()) {
            return Err(PhysicsError::Param(format!(
                "exact_cg_below must be finite and > 0, got {}",
                params.exact_cg_below
            )));
        }
        let model = SpringModel::new(topo, rest, masses, &params.material)?;
        let symbolic = SymbolicLlt::new(&model.pattern)?;
        let lumped = if params.lump_bending {
            // the pattern's pairs are the mesh edges followed by the bending pairs
            let ne = topo.edges.len();
            let lp = LumpedPattern::new(&model.pattern, |p| p < ne);
            let sym = SymbolicLlt::new(&lp.pattern)?;
            Some((lp, sym))
        } else {
            None
        };
        let length_scale =
            rest.edge_lengths.iter().sum::<f64>() / rest.edge_lengths.len().max(1) as f64;
        let mut vertex_stiffness = vec![0.0; topo.n_vertices];
        for s in model.edges.iter().chain(&model.bends) {
            vertex_stiffness[s.i] += s.k;
            vertex_stiffness[s.j] += s.k;
        }
        for s in &model.axials {
            for q in 0..4 {
                vertex_stiffness[s.v[q]] += s.k * s.w[q].abs();
            }
        }
        let auto_cg_budget = auto_cg_budget(symbolic.factor_flops(), &model.pattern);
        Ok(QuasistaticLayer {
            model,
            masses: masses.to_vec(),
            symbolic,
            lumped,
            params,
            length_scale,
            vertex_stiffness,
            auto_cg_budget,
        })
    }

    /// Builds the layer for a mesh in its rest positions (masses lumped with `density`).
    pub fn from_rest_mesh(
        rest_positions: &[f64],
        faces: &[[usize; 3]],
        density: f64,
        params: QuasistaticParams,
    ) -> Result<Self> {
        let (topo, rest, m) = RestState::from_mesh(rest_positions, faces, density)?;
        Self::new(&topo, &rest, &m, params)
    }

    /// CG iterations one PCG solve of [`LinearSolver::Auto`] may take before Cholesky takes
    /// over (see [`auto_cg_budget`]).
    pub fn auto_cg_budget(&self) -> usize {
        self.auto_cg_budget
    }

    /// Number of vertices.
    pub fn n_vertices(&self) -> usize {
        self.model.n
    }
    /// The lumped masses.
    pub fn masses(&self) -> &[f64] {
        &self.masses
    }
    /// The spring model.
    pub fn model(&self) -> &SpringModel {
        &self.model
    }

    /// Expands `mu` to one value per vertex, checking it.
    pub fn mu_per_vertex(&self, mu: &Mu) -> Result<Vec<f64>> {
        let v = match mu {
            Mu::Global(m) => vec![*m; self.model.n],
            Mu::PerVertex(v) => {
                check_input("mu_i", v, self.model.n)?;
                v.clone()
            }
        };
        if let Some(k) = v.iter().position(|m| !(*m > 0.0 && m.is_finite())) {
            return Err(PhysicsError::Param(format!(
                "mu[{k}] = {} must be finite and > 0",
                v[k]
            )));
        }
        Ok(v)
    }

    /// All energy terms of positions `x` for prediction `r_hat` and scalings `mu_i`.
    pub fn energy_terms(&self, x: &[f64], r_hat: &[f64], mu_i: &[f64]) -> EnergyTerms {
        let mut t = self.model.energy_terms(x);
        t.zero_length = (0..self.model.n)
            .map(|i| {
                0.5 * mu_i[i]
                    * self.masses[i]
                    * (0..3)
                        .map(|a| (x[3 * i + a] - r_hat[3 * i + a]).powi(2))
                        .sum::<f64>()
            })
            .sum();
        t
    }

    /// ∇E at `x` (all terms), for prediction `r_hat` and per-vertex `mu_i`.
    pub fn gradient_at(&self, x: &[f64], r_hat: &[f64], mu_i: &[f64]) -> Vec<f64> {
        self.gradient(x, r_hat, mu_i, None)
    }

    /// `H v` with the Hessian of E at `x` (exact, or definiteness-fixed with `fix`).
    pub fn hessian_times(&self, x: &[f64], mu_i: &[f64], fix: bool, v: &[f64]) -> Vec<f64> {
        let vals = self.hessian_values(x, mu_i, fix, None);
        let mut y = vec![0.0; v.len()];
        self.model.pattern.mul(&vals, v, &mut y);
        y
    }

    /// One numeric factorization of the exact Hessian at `x` (for benchmarks: the unit in which
    /// the solver's cost is reported).
    pub fn factor_hessian_at(&self, x: &[f64], mu_i: &[f64]) -> Result<()> {
        self.factor_hessian(x, mu_i, false, None).map(|_| ())
    }

    /// Solves for the equilibrium starting from the prediction itself.
    pub fn forward(&self, r_hat: &[f64], mu: &Mu) -> Result<QuasistaticSolution<'_>> {
        self.forward_from(r_hat, mu, r_hat)
    }

    /// Solves for the equilibrium starting from `init`.
    pub fn forward_from(
        &self,
        r_hat: &[f64],
        mu: &Mu,
        init: &[f64],
    ) -> Result<QuasistaticSolution<'_>> {
        self.forward_hinted(r_hat, mu, init, None)
    }

    /// [`QuasistaticLayer::forward_from`] with a hint for [`LinearSolver::Auto`]: from the
    /// first Newton iteration whose relative force residual is at most `cholesky_below`, PCG
    /// is not tried and Cholesky serves the remaining steps. Pass the
    /// [`QuasistaticStats::switched_at_residual`] of an earlier solve of a nearby problem
    /// (the same example in the previous epoch): below the residual where PCG ran out of its
    /// budget there, it would again need tighter tolerances on about the same matrix, and
    /// the attempt only wastes the budget. The result is the same up to the solver
    /// tolerance; other solvers ignore the hint.
    pub fn forward_hinted(
        &self,
        r_hat: &[f64],
        mu: &Mu,
        init: &[f64],
        cholesky_below: Option<f64>,
    ) -> Result<QuasistaticSolution<'_>> {
        let n3 = 3 * self.model.n;
        check_input("r_hat", r_hat, n3)?;
        check_input("init", init, n3)?;
        let mu = self.mu_per_vertex(mu)?;
        let out = self.newton(r_hat, &mu, init, None, cholesky_below)?;
        Ok(QuasistaticSolution {
            layer: self,
            r_star: out.x,
            stats: out.stats,
            r_hat: r_hat.to_vec(),
            mu,
            last_exact: out.last_exact,
            hessian_at_solution: OnceLock::new(),
            factor: OnceLock::new(),
        })
    }

    /// Minimizes the quasistatic energy plus an external potential, from `init`; returns the
    /// minimizer and the solver figures (no adjoint: the external term is not differentiated).
    /// One backward-Euler step of a cloth simulator is this with `μ = 1/dt²`, `r̂ = x + dt v +
    /// dt² g` and a collision potential.
    pub fn minimize_with(
        &self,
        r_hat: &[f64],
        mu: &Mu,
        init: &[f64],
        ext: &dyn ExternalPotential,
    ) -> Result<(Vec<f64>, QuasistaticStats)> {
        let n3 = 3 * self.model.n;
        check_input("r_hat", r_hat, n3)?;
        check_input("init", init, n3)?;
        let mu = self.mu_per_vertex(mu)?;
        let out = self.newton(r_hat, &mu, init, Some(ext), None)?;
        Ok((out.x, out.stats))
    }

    /// [`QuasistaticLayer::forward`] over many predictions in parallel.
    pub fn forward_batch(
        &self,
        r_hats: &[Vec<f64>],
        mu: &Mu,
    ) -> Vec<Result<QuasistaticSolution<'_>>> {
        r_hats.par_iter().map(|r| self.forward(r, mu)).collect()
    }
}

impl QuasistaticSolution<'_> {
    /// The μ_i used.
    pub fn mu(&self) -> &[f64] {
        &self.mu
    }

    fn hessian_factor(&self) -> Result<&(Llt, bool)> {
        let l = self.layer;
        let f = self.factor.get_or_init(|| {
            match l.factor_hessian(&self.r_star, &self.mu, false, None) {
                Ok(f) => Ok((f, true)),
                Err(_) => Ok((l.factor_hessian(&self.r_star, &self.mu, true, None)?, false)),
            }
        });
        f.as_ref()
            .map_err(|e| PhysicsError::Factorization(e.to_string()))
    }

    /// Solves `H(r*) x = b`; returns `x` and whether H was the exact Hessian. With the last
    /// Newton iterate's exact-Hessian factorization at hand (a matrix close to, but not equal
    /// to, H(r*): using it directly left gradient errors of order 1e-5), CG on the exact
    /// H(r*) preconditioned with it converges in a few iterations; otherwise, or if CG does
    /// not get there, a fresh factorization at r* is used.
    fn hessian_solve(&self, b: &[f64]) -> Result<(Vec<f64>, bool)> {
        let l = self.layer;
        if let Some(f) = &self.last_exact {
            let vals = self
                .hessian_at_solution
                .get_or_init(|| l.hessian_values(&self.r_star, &self.mu, false, None));
            let (x, info) = pcg_with(
                &l.model.pattern,
                vals,
                b,
                ADJOINT_TOLERANCE,
                ADJOINT_CG_ITERATIONS,
                |r, z| {
                    z.copy_from_slice(r);
                    l.symbolic.solve_in_place(f, z);
                },
            );
            if !info.breakdown && info.residual <= ADJOINT_TOLERANCE {
                return Ok((x, true));
            }
        }
        let (f, exact) = self.hessian_factor()?;
        let mut x = b.to_vec();
        l.symbolic.solve_in_place(f, &mut x);
        Ok((x, *exact))
    }

    /// The adjoint (Eq. 14–16): one solve `H η = g` with the Hessian at r*, then the
    /// gradients for r̂, the global μ and every μ_i.
    pub fn vjp(&self, g: &[f64]) -> Result<QuasistaticGrad> {
        let l = self.layer;
        check_input("dE/dr*", g, 3 * l.model.n)?;
        let (eta, exact) = self.hessian_solve(g)?;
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
