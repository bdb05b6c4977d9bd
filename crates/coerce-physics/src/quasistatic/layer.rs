//! The quasistatic problem of one mesh: the spring model, the masses, the symbolic analysis
//! of the Hessian's pattern, and the energy `E`, its gradient and its Hessian.

use super::external::ExternalPotential;
use super::params::QuasistaticParams;
use super::solution::{QuasistaticSolution, QuasistaticStats};
use super::Mu;
use crate::error::check_input;
use crate::linalg::{BlockPattern, IncompleteSymbolic, Llt, LumpedPattern, SymbolicLlt};
use crate::springs::{Curvature, EnergyTerms, SpringModel};
use crate::{PhysicsError, Result};
use coerce_mesh::{RestState, Topology};
use rayon::prelude::*;
use std::sync::atomic::AtomicBool;
use std::sync::OnceLock;

/// An optional external potential (the simulator's collisions).
pub(crate) type Ext<'a> = Option<&'a dyn ExternalPotential>;

/// How one solve starts.
#[derive(Clone, Copy, Debug, Default)]
pub struct Start<'a> {
    /// Newton's starting point (flat, `3n`); `None`: the prediction r̂ itself. E.g. the
    /// previous frame's result, or the same example's equilibrium of the previous epoch. The
    /// equilibrium is a local minimum: another start may reach another one.
    pub init: Option<&'a [f64]>,
    /// A hint for [`super::LinearSolver::Auto`]: from the first Newton iteration whose
    /// relative force residual is at most this, PCG is not tried and Cholesky serves the
    /// remaining steps. Pass the [`QuasistaticStats::switched_at_residual`] of an earlier
    /// solve of a nearby problem: below the residual where PCG ran out of its budget there,
    /// it would again need tighter tolerances on about the same matrix. The result is the
    /// same up to the solver tolerance; other solvers ignore the hint.
    pub cholesky_below: Option<f64>,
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
    /// CG iterations one PCG solve of [`super::LinearSolver::Auto`] may take.
    pub(crate) auto_cg_budget: usize,
    /// CG iterations the adjoint by block-Jacobi PCG may be predicted to take.
    pub(crate) adjoint_cg_budget: usize,
    /// The symbolic steps of the incomplete Cholesky preconditioners, by level of fill, each
    /// made the first time it is used.
    pub(crate) incomplete: [OnceLock<IncompleteSymbolic>; 3],
}

/// A CG budget in units of one factorization: `κ · flops(L) / nnz(A)`, with
/// `flops(L) = Σ_j c_j²` ([`SymbolicLlt::factor_flops`]), `nnz(A)` the scalar nonzeros of
/// the full matrix (one sparse product per CG iteration) and κ =
/// [`QuasistaticParams::auto_flop_ratio`] (one [`super::LinearSolver::Auto`] solve) or
/// [`QuasistaticParams::adjoint_flop_ratio`] (the adjoint); clamped to
/// [`QuasistaticParams::auto_budget_range`].
fn cg_budget(kappa: f64, factor_flops: f64, p: &BlockPattern, params: &QuasistaticParams) -> usize {
    let full = (2 * p.nnz()).saturating_sub(3 * p.n_vertices()).max(1) as f64;
    let (lo, hi) = params.auto_budget_range;
    (kappa * factor_flops / full)
        .round()
        .clamp(lo as f64, hi as f64) as usize
}

/// Zero masses (isolated vertices of a mesh file) replaced by the mean of the positive ones:
/// such vertices carry no springs, and the mean keeps the Hessian definite and leaves
/// `r*_i = r̂_i` there, as in the inextensibility layer.
fn fill_zero_masses(masses: &[f64]) -> Result<Vec<f64>> {
    if masses.iter().any(|&m| m < 0.0) {
        return Err(PhysicsError::Param("negative vertex mass".into()));
    }
    let positive: Vec<f64> = masses.iter().copied().filter(|&m| m > 0.0).collect();
    if positive.is_empty() {
        return Err(PhysicsError::Param("all vertex masses are zero".into()));
    }
    let mbar = positive.iter().sum::<f64>() / positive.len() as f64;
    Ok(masses
        .iter()
        .map(|&m| if m > 0.0 { m } else { mbar })
        .collect())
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
        let masses = fill_zero_masses(masses)?;
        params.validate()?;
        let model = SpringModel::new(topo, rest, &masses, &params.material)?;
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
        let flops = symbolic.factor_flops();
        let auto_cg_budget = cg_budget(params.auto_flop_ratio, flops, &model.pattern, &params);
        let adjoint_cg_budget = if params.adjoint_flop_ratio > 0.0 {
            cg_budget(params.adjoint_flop_ratio, flops, &model.pattern, &params)
        } else {
            0
        };
        Ok(QuasistaticLayer {
            model,
            masses,
            symbolic,
            lumped,
            params,
            length_scale,
            vertex_stiffness,
            auto_cg_budget,
            adjoint_cg_budget,
            incomplete: Default::default(),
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

    /// CG iterations one PCG solve of [`super::LinearSolver::Auto`] may take before Cholesky
    /// takes over (see [`cg_budget`]).
    pub fn auto_cg_budget(&self) -> usize {
        self.auto_cg_budget
    }

    /// The most CG iterations the adjoint by block-Jacobi PCG may be predicted to take
    /// (from the convergence rate of the forward pass's last PCG solve) for it to be tried
    /// instead of a factorization (see [`cg_budget`] and
    /// [`QuasistaticParams::adjoint_pcg_tolerance`]); 0 with
    /// [`QuasistaticParams::adjoint_flop_ratio`] 0.
    pub fn adjoint_cg_budget(&self) -> usize {
        self.adjoint_cg_budget
    }

    /// The symbolic step of incomplete Cholesky with `level` levels of fill (at most 2, see
    /// [`super::Preconditioner::fill_level`]) on the Hessian's pattern.
    pub(crate) fn incomplete_symbolic(&self, level: usize) -> &IncompleteSymbolic {
        self.incomplete[level]
            .get_or_init(|| IncompleteSymbolic::with_level(&self.model.pattern, level))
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
    /// The parameters.
    pub fn params(&self) -> &QuasistaticParams {
        &self.params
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

    /// Solves for the equilibrium starting from the prediction itself.
    pub fn forward(&self, r_hat: &[f64], mu: &Mu) -> Result<QuasistaticSolution<'_>> {
        self.forward_with(r_hat, mu, Start::default())
    }

    /// Solves for the equilibrium from `start`.
    pub fn forward_with(
        &self,
        r_hat: &[f64],
        mu: &Mu,
        start: Start<'_>,
    ) -> Result<QuasistaticSolution<'_>> {
        let (mu, init) = self.check_solve(r_hat, mu, &start)?;
        let out = self.newton(r_hat, &mu, init, None, start.cholesky_below)?;
        Ok(QuasistaticSolution {
            layer: self,
            r_star: out.x,
            stats: out.stats,
            r_hat: r_hat.to_vec(),
            mu,
            last_exact: out.last_exact,
            pcg_rate: out.pcg_rate,
            pcg_failed: AtomicBool::new(false),
            hessian_at_solution: OnceLock::new(),
            incomplete: OnceLock::new(),
            newton_incomplete: std::sync::Mutex::new(out.last_incomplete),
            factor: OnceLock::new(),
        })
    }

    /// Minimizes the quasistatic energy plus an external potential, from `start`; returns the
    /// minimizer and the solver figures (no adjoint: the external term is not differentiated).
    /// One backward-Euler step of a cloth simulator is this with `μ = 1/dt²`, `r̂ = x + dt v +
    /// dt² g` and a collision potential.
    pub fn minimize(
        &self,
        r_hat: &[f64],
        mu: &Mu,
        start: Start<'_>,
        ext: &dyn ExternalPotential,
    ) -> Result<(Vec<f64>, QuasistaticStats)> {
        let (mu, init) = self.check_solve(r_hat, mu, &start)?;
        let out = self.newton(r_hat, &mu, init, Some(ext), start.cholesky_below)?;
        Ok((out.x, out.stats))
    }

    /// Checks a solve's inputs; returns the per-vertex μ and the starting point.
    fn check_solve<'a>(
        &self,
        r_hat: &'a [f64],
        mu: &Mu,
        start: &Start<'a>,
    ) -> Result<(Vec<f64>, &'a [f64])> {
        let n3 = 3 * self.model.n;
        check_input("r_hat", r_hat, n3)?;
        let init = start.init.unwrap_or(r_hat);
        check_input("init", init, n3)?;
        Ok((self.mu_per_vertex(mu)?, init))
    }

    /// [`QuasistaticLayer::forward`] over many predictions in parallel.
    pub fn forward_batch(
        &self,
        r_hats: &[Vec<f64>],
        mu: &Mu,
    ) -> Vec<Result<QuasistaticSolution<'_>>> {
        r_hats.par_iter().map(|r| self.forward(r, mu)).collect()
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

    /// `H v` with the Hessian of E at `x`, exact or definiteness-fixed.
    pub fn hessian_times(
        &self,
        x: &[f64],
        mu_i: &[f64],
        curvature: Curvature,
        v: &[f64],
    ) -> Vec<f64> {
        let vals = self.hessian_values(x, mu_i, curvature, None);
        let mut y = vec![0.0; v.len()];
        self.model.pattern.mul(&vals, v, &mut y);
        y
    }

    /// One numeric factorization of the exact Hessian at `x` (for benchmarks: the unit in which
    /// the solver's cost is reported).
    pub fn factor_hessian_at(&self, x: &[f64], mu_i: &[f64]) -> Result<()> {
        self.factor_hessian(x, mu_i, Curvature::Exact, None)
            .map(|_| ())
    }

    /// Force scale F of the convergence test ([`QuasistaticParams::tolerance`]): the largest
    /// per-vertex stiffness `μ_i m_i + Σ k` times the mean rest edge length. The relative
    /// force residual of positions `x` is `‖∇E(x)‖∞ / F`.
    pub fn force_scale(&self, mu: &Mu) -> Result<f64> {
        Ok(self.force_scale_of(&self.mu_per_vertex(mu)?))
    }

    /// [`Self::force_scale`] for checked per-vertex `mu`.
    pub(crate) fn force_scale_of(&self, mu: &[f64]) -> f64 {
        (0..self.model.n)
            .map(|i| mu[i] * self.masses[i] + self.vertex_stiffness[i])
            .fold(0.0, f64::max)
            * self.length_scale
    }

    /// Total energy E(x).
    pub(crate) fn total_energy(&self, x: &[f64], r_hat: &[f64], mu: &[f64], ext: Ext) -> f64 {
        self.energy_terms(x, r_hat, mu).total() + ext.map_or(0.0, |p| p.energy(x))
    }

    /// ∇E(x).
    pub(crate) fn gradient(&self, x: &[f64], r_hat: &[f64], mu: &[f64], ext: Ext) -> Vec<f64> {
        let mut g: Vec<f64> = (0..x.len())
            .map(|k| mu[k / 3] * self.masses[k / 3] * (x[k] - r_hat[k]))
            .collect();
        self.model.add_gradient(x, &mut g);
        if let Some(p) = ext {
            p.add_gradient(x, &mut g);
        }
        g
    }

    /// Lower-triangle values of the Hessian, exact or definiteness-fixed.
    pub(crate) fn hessian_values(
        &self,
        x: &[f64],
        mu: &[f64],
        curvature: Curvature,
        ext: Ext,
    ) -> Vec<f64> {
        let mut v = vec![0.0; self.model.pattern.nnz()];
        for i in 0..self.model.n {
            self.model
                .pattern
                .add_diag_scalar(&mut v, i, mu[i] * self.masses[i]);
        }
        self.model.add_hessian(x, curvature, &mut v);
        if let Some(p) = ext {
            let pat = &self.model.pattern;
            p.add_hessian(x, &mut |i, b| pat.add_diag(&mut v, i, b));
            p.add_edge_hessian(x, &mut |e, b| pat.add_edge_block(&mut v, e, b));
        }
        v
    }

    pub(crate) fn factor_hessian(
        &self,
        x: &[f64],
        mu: &[f64],
        curvature: Curvature,
        ext: Ext,
    ) -> Result<Llt> {
        self.symbolic
            .factor(&self.hessian_values(x, mu, curvature, ext))
    }

    /// The Newton matrix's factorization: the Hessian's, or with
    /// [`QuasistaticParams::lump_bending`] that of its edge-only majorizer.
    pub(crate) fn newton_factor(
        &self,
        x: &[f64],
        mu: &[f64],
        curvature: Curvature,
        ext: Ext,
    ) -> Result<Llt> {
        match &self.lumped {
            None => self.factor_hessian(x, mu, curvature, ext),
            Some((lp, sym)) => sym.factor(&lp.lump(&self.hessian_values(x, mu, curvature, ext))),
        }
    }

    /// Solves with a factorization from [`Self::newton_factor`].
    pub(crate) fn newton_solve(&self, f: &Llt, rhs: &mut [f64]) {
        match &self.lumped {
            None => self.symbolic.solve_in_place(f, rhs),
            Some((_, sym)) => sym.solve_in_place(f, rhs),
        }
    }
}
