//! Every tunable of the quasistatic layer, with its documented default
//! ([`QuasistaticParams::default`]) and [`QuasistaticParams::validate`].
//!
//! The figures quoted with the defaults were measured with `coerce bench quasistatic` and
//! `coerce bench qs-sweep`; docs/BENCHMARKS.md holds the tables.

use crate::springs::Material;
use crate::validate::{at_least_one, nonnegative, positive, unit_open};
use crate::{PhysicsError, Result};
use serde::{Deserialize, Serialize};

/// Which linear solver the Newton iterations use ([`LinearSolver::Auto`] by default). On the
/// command line and in configuration files: `auto`, `cholesky`, `pcg`, `reuse`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LinearSolver {
    /// Sparse Cholesky (faer), symbolic analysis once per mesh.
    Cholesky,
    /// Block-Jacobi preconditioned conjugate gradients with inexact Newton tolerances.
    Pcg,
    /// Sparse Cholesky whose factor is kept across Newton iterations as the preconditioner of
    /// conjugate gradients on the current Hessian (inexact Newton tolerances), and replaced by
    /// a fresh factorization only when CG does not converge within
    /// [`QuasistaticParams::reuse_cg_iterations`].
    #[serde(rename = "reuse")]
    CholeskyReuse,
    /// Block-Jacobi PCG while it is cheap, Cholesky from the first Newton step where it is
    /// not: each PCG solve (truncated at negative curvature, as with [`LinearSolver::Pcg`])
    /// may take at most [`super::QuasistaticLayer::auto_cg_budget`] CG iterations (about 1.3
    /// factorizations' worth on the `paper` shirt); a solve that needs more is redone by
    /// Cholesky, and the remaining Newton steps use Cholesky too when that happens close to
    /// r* ([`QuasistaticParams::auto_final_below`]) or after
    /// [`QuasistaticParams::auto_retries`] such steps far from it. Deterministic: the switch
    /// depends on iteration counts, never on timings. PCG wins where the zero-length springs
    /// dominate the Newton matrix (large μ) and in the loose-tolerance early steps; Cholesky
    /// where CG needs hundreds of iterations (small μ, the tight final steps), and its last
    /// exact-Hessian factor then serves the backward pass.
    #[default]
    Auto,
}

impl LinearSolver {
    /// Every solver, in the order the benchmark lists them.
    pub const ALL: [LinearSolver; 4] = [
        LinearSolver::Cholesky,
        LinearSolver::CholeskyReuse,
        LinearSolver::Pcg,
        LinearSolver::Auto,
    ];

    /// The name used on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            LinearSolver::Cholesky => "cholesky",
            LinearSolver::Pcg => "pcg",
            LinearSolver::CholeskyReuse => "reuse",
            LinearSolver::Auto => "auto",
        }
    }
}

/// The choice among `all` whose `name` is `s`; otherwise an error naming `what` and listing
/// the names in alphabetical order.
fn parse_named<T: Copy, const N: usize>(
    all: [T; N],
    name: fn(T) -> &'static str,
    s: &str,
    what: &str,
) -> Result<T> {
    all.into_iter().find(|&c| name(c) == s).ok_or_else(|| {
        let mut names = all.map(name);
        names.sort_unstable();
        PhysicsError::Param(format!("unknown {what} {s:?} ({})", names.join(", ")))
    })
}

impl std::str::FromStr for LinearSolver {
    type Err = PhysicsError;
    fn from_str(s: &str) -> Result<Self> {
        parse_named(LinearSolver::ALL, LinearSolver::name, s, "linear solver")
    }
}

/// The SPD matrix of a Newton step where the exact Hessian may be indefinite.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum NewtonMatrix {
    /// The per-spring definiteness fix of Teran et al. 2005 ([`crate::springs::Curvature`]).
    /// Always SPD (the zero-length springs), but where a compressed region still has to buckle
    /// it overestimates the curvature, and Newton creeps.
    #[default]
    DefinitenessFix,
    /// The exact Hessian plus `τ · diag(k_i)` (`k_i` the summed spring stiffness at vertex
    /// `i`), with the smallest `τ` that factors, adapted across iterations (÷3 after a
    /// success, ×10 after a failure; after [`QuasistaticParams::shift_tries`] failures the
    /// definiteness fix is used). Keeps the negative curvature that drives buckling; only with
    /// the Cholesky solvers (PCG falls back to the definiteness fix), at the price of a failed
    /// factorization now and then. About half the iterations of the fix on network outputs,
    /// but it may end in another local minimum than the fix would, and neighbouring inputs may
    /// end in different ones (a finite-difference check of dE/dμ failed at 3e-5): not the
    /// default.
    ShiftedExact,
}

/// What a solve that reaches [`QuasistaticParams::max_iterations`] returns.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum OnIterationLimit {
    /// An error with [`crate::SolverStatus::IterationLimit`] (the physics layers).
    #[default]
    Fail,
    /// The last iterate, with [`crate::SolverStatus::BudgetReached`]: for time integrators
    /// that give each step a fixed Newton budget (the simulator).
    ReturnLast,
}

/// A preconditioner of the layer's conjugate gradients: of the Newton steps' PCG
/// ([`QuasistaticParams::newton_preconditioner`]) and of the adjoint's where the forward pass
/// kept no factorization ([`QuasistaticParams::adjoint_preconditioner`]). On the command line
/// and in configuration files: `ic0`, `ic1`, `ic2`, `jacobi`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Preconditioner {
    /// Incomplete Cholesky without fill in 3×3 blocks, in reverse Cuthill–McKee order
    /// ([`crate::linalg::IncompleteLlt`]): on the `paper` shirt's H(r*) at trained-network
    /// outputs (μ = 1), 23–34 CG iterations instead of 99–170, each about
    /// [`IC_ITERATION_COST`] times as costly, plus one incomplete factorization (1–3 ms).
    #[serde(rename = "ic0")]
    IncompleteCholesky,
    /// Incomplete Cholesky with one level of fill
    /// ([`crate::linalg::IncompleteSymbolic::with_level`]): 1.66× IC(0)'s blocks on the
    /// `paper` shirt; on ten trained-network outputs' H(r*), CG
    /// to 1e-8 in 144 / 403 / 1001 iterations (sums) at μ = 1 / 0.1 / 0.01 against IC(0)'s
    /// 264 / 865 / 2145, each 1.28× as costly, and a factorization about twice IC(0)'s.
    #[serde(rename = "ic1")]
    IncompleteCholeskyLevel1,
    /// Incomplete Cholesky with two levels of fill (2.58× IC(0)'s blocks): 88 / 213 / 579
    /// iterations on the same Hessians, each 1.68× as costly as IC(0)'s, and a factorization
    /// about 2.5–4× IC(0)'s.
    #[serde(rename = "ic2")]
    IncompleteCholeskyLevel2,
    /// The 3×3 diagonal blocks.
    #[serde(rename = "jacobi")]
    BlockJacobi,
}

/// The cost of one CG iteration preconditioned by IC(0) (a product and two triangular sweeps
/// over the same blocks) in block-Jacobi iterations (a product and the 3×3 diagonal blocks):
/// the unit of [`QuasistaticParams::auto_flop_ratio`]'s and
/// [`QuasistaticParams::adjoint_flop_ratio`]'s budgets. Measured on the `paper` shirt's
/// Hessians at ten trained-network outputs' equilibria (μ = 0.1): 0.23 ms against 0.13 ms.
pub const IC_ITERATION_COST: f64 = 1.8;

impl Preconditioner {
    /// Every preconditioner.
    pub const ALL: [Preconditioner; 4] = [
        Preconditioner::IncompleteCholesky,
        Preconditioner::IncompleteCholeskyLevel1,
        Preconditioner::IncompleteCholeskyLevel2,
        Preconditioner::BlockJacobi,
    ];

    /// The level of fill of an incomplete Cholesky preconditioner (`None`: block Jacobi).
    pub fn fill_level(self) -> Option<usize> {
        match self {
            Preconditioner::IncompleteCholesky => Some(0),
            Preconditioner::IncompleteCholeskyLevel1 => Some(1),
            Preconditioner::IncompleteCholeskyLevel2 => Some(2),
            Preconditioner::BlockJacobi => None,
        }
    }

    /// The cost of one CG iteration with this preconditioner, in block-Jacobi iterations
    /// ([`IC_ITERATION_COST`] for IC(0); with fill, its sweeps over more blocks: measured per
    /// iteration against IC(0) on the ten outputs' H(r*) at μ = 1, 0.1, 0.01, 1.26–1.30× for
    /// one level and 1.65–1.71× for two).
    pub fn iteration_cost(self) -> f64 {
        match self {
            Preconditioner::IncompleteCholesky => IC_ITERATION_COST,
            Preconditioner::IncompleteCholeskyLevel1 => 1.28 * IC_ITERATION_COST,
            Preconditioner::IncompleteCholeskyLevel2 => 1.68 * IC_ITERATION_COST,
            Preconditioner::BlockJacobi => 1.0,
        }
    }

    /// The cost of one incomplete factorization, failed shifted attempts included, in this
    /// preconditioner's own CG iterations: what the Newton steps' PCG weighs against the extra
    /// iterations of a factor kept from an earlier step. Measured on the ten outputs' H(r*)
    /// at μ = 1, 0.1, 0.01: 5.5–11 for IC(0), 9–17 for one level of fill, 13–17 for two; 0
    /// for block Jacobi (nothing to factor).
    pub fn factorization_cost(self) -> f64 {
        match self {
            Preconditioner::IncompleteCholesky => 9.0,
            Preconditioner::IncompleteCholeskyLevel1 => 13.0,
            Preconditioner::IncompleteCholeskyLevel2 => 15.0,
            Preconditioner::BlockJacobi => 0.0,
        }
    }

    /// The name used on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            Preconditioner::IncompleteCholesky => "ic0",
            Preconditioner::IncompleteCholeskyLevel1 => "ic1",
            Preconditioner::IncompleteCholeskyLevel2 => "ic2",
            Preconditioner::BlockJacobi => "jacobi",
        }
    }
}

impl std::str::FromStr for Preconditioner {
    type Err = PhysicsError;
    fn from_str(s: &str) -> Result<Self> {
        parse_named(
            Preconditioner::ALL,
            Preconditioner::name,
            s,
            "preconditioner",
        )
    }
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
    /// quasistatic` does). Default 1e-10.
    pub tolerance: f64,
    /// Converge instead when every vertex's residual force over its mass,
    /// `max_a |∂E/∂x_ia| / m_i`, is at most this (an acceleration: m/s² for SI inputs). For
    /// the simulator, whose forces that matter (gravity) are tiny against the stiffness-based
    /// force scale of `tolerance`. Default `None`.
    pub acceleration_tolerance: Option<f64>,
    /// Newton iteration limit. Default 200.
    pub max_iterations: usize,
    /// What reaching the limit returns. Default [`OnIterationLimit::Fail`].
    pub on_iteration_limit: OnIterationLimit,
    /// Linear solver ([`LinearSolver::Auto`] by default).
    pub solver: LinearSolver,
    /// Newton matrices without the bending pairs' couplings: their off-diagonal blocks are
    /// lumped onto the diagonal (a majorizer of the Hessian, see
    /// [`crate::linalg::LumpedPattern`]), so each factorization has the mesh-edge pattern
    /// only, about three times cheaper on the shirt, at the price of linear convergence in the
    /// weak bending terms. For the simulator, whose steps carry a large mass term; the adjoint
    /// always uses the full Hessian. Default `false`.
    pub lump_bending: bool,
    /// Extend an accepted full Newton step taken with the definiteness-fixed Hessian by
    /// doubling it (up to [`QuasistaticParams::max_extrapolations`] times) while the energy
    /// keeps decreasing. Network outputs are full of compressed, still-buckling regions where
    /// the fixed Hessian overestimates the curvature and plain Newton creeps (150+ iterations
    /// on a `paper` prediction at μ = 1). Default `true`.
    pub extrapolate: bool,
    /// Doublings of an accepted full step tried by [`QuasistaticParams::extrapolate`].
    /// Default 4.
    pub max_extrapolations: usize,
    /// The Newton matrix far from the solution (close to it the exact Hessian is always tried
    /// first). Default [`NewtonMatrix::DefinitenessFix`].
    pub newton_matrix: NewtonMatrix,
    /// The relative force residual below which a Newton step solved by CG
    /// ([`LinearSolver::Pcg`], [`LinearSolver::Auto`] while on PCG) uses the exact Hessian,
    /// with CG truncated at negative curvature. Default 1e-2: on five trained-network outputs
    /// of the `paper` shirt, Auto did 9 % less work than with 1e-3 (CG iterations plus 150 per
    /// factorization) and 4.5 % more on 24 synthetic distortions (docs/BENCHMARKS.md, "When to
    /// try the exact Hessian"). The simulator keeps 1e-3, so that its data sets stay
    /// reproducible.
    pub exact_cg_below: f64,
    /// The relative force residual below which a Newton step solved by factorization tries
    /// the exact Hessian first. A failed attempt costs a factorization; on a 20 %-compressed
    /// coarse shirt with Cholesky steps, 3e-3 took 84 Newton iterations against 62. Default
    /// 1e-3.
    pub exact_factor_below: f64,
    /// After the exact Hessian failed (not positive definite, or no descent), it is tried
    /// again only this many iterations later. Default 3.
    pub exact_retry_after: usize,
    /// The last Newton step's exact-Hessian factor is kept for the adjoint (as the
    /// preconditioner of CG on `H(r*)`) when that step's residual was at most this. Default
    /// 1e-6.
    pub keep_factor_below: f64,
    /// First relative shift τ of [`NewtonMatrix::ShiftedExact`]. Default 1e-2.
    pub shift_initial: f64,
    /// Smallest relative shift τ. Default 1e-8.
    pub shift_min: f64,
    /// Shifts tried per iteration before falling back to the definiteness fix. Default 6.
    pub shift_tries: usize,
    /// CG iterations allowed with a kept factorization ([`LinearSolver::CholeskyReuse`])
    /// before it is replaced by a fresh one. Default 12.
    pub reuse_cg_iterations: usize,
    /// CG iteration limit of [`LinearSolver::Pcg`]. Default 2000.
    pub pcg_max_iterations: usize,
    /// Scale κ of [`LinearSolver::Auto`]'s CG budget, `κ · flops(L) / nnz(A)` (see
    /// [`super::QuasistaticLayer::auto_cg_budget`]). Default 0.12: on the `paper` shirt a
    /// budget of 191 CG iterations per solve, about 1.3 factorizations' worth; it makes a
    /// network output at μ = 0.1 1.9× faster than 0.08 (it then stays on PCG) for 4 % more
    /// at μ = 0.01, and the same at μ = 1.
    pub auto_flop_ratio: f64,
    /// Bounds of that budget. Default (10, 2000).
    pub auto_budget_range: (usize, usize),
    /// [`LinearSolver::Auto`]: a PCG solve that runs out of its budget at a relative force
    /// residual at or below this hands over to Cholesky for every remaining Newton step (the
    /// last, tight steps, whose factor then serves the adjoint); above it, far from r*, only
    /// that step is redone by Cholesky and the next one tries PCG again, up to
    /// [`QuasistaticParams::auto_retries`] times. Default 1e-5.
    pub auto_final_below: f64,
    /// [`LinearSolver::Auto`]: how many steps far from r* may be redone by Cholesky before
    /// Cholesky serves every remaining step. Default 3.
    pub auto_retries: usize,
    /// Halvings of the Armijo line search. Default 40.
    pub line_search_halvings: usize,
    /// Sufficient decrease of the Armijo test, `E(x + αd) ≤ E(x) + c α gᵀd`. Default 1e-4.
    pub armijo: f64,
    /// Relative residual of the adjoint solve `H(r*) η = g` when it is done by CG
    /// preconditioned with the last Newton iterate's factorization. Default 1e-13.
    pub adjoint_tolerance: f64,
    /// CG iterations allowed for it before a fresh factorization at r* is used instead.
    /// Default 20.
    pub adjoint_cg_iterations: usize,
    /// Relative residual of the adjoint solve `H(r*) η = g` by PCG (preconditioned by
    /// [`QuasistaticParams::adjoint_preconditioner`]), tried where the forward pass left no
    /// exact-Hessian factorization (its last Newton step was a PCG step) and the convergence
    /// rate of that step predicts that block Jacobi needs at most
    /// [`super::QuasistaticLayer::adjoint_cg_budget`] iterations; otherwise, or when PCG does
    /// not get there, `H(r*)` is factored. Default 1e-8: on ten trained-network outputs of
    /// the `paper` shirt at μ = 1 the gradient's error (relative, max norm, against a solve to
    /// 1e-13) was about 5 × the tolerance (6.5e-9 at 1e-9, 4.9e-8 at 1e-8, 6.1e-7 at 1e-7),
    /// below the 1.8e-7 that the forward pass's own tolerance of 1e-10 leaves; 1e-8 took
    /// 99–170 block-Jacobi iterations (median backward 22 ms) where 1e-11 took 136–215
    /// (31 ms).
    pub adjoint_pcg_tolerance: f64,
    /// Scale κ of the adjoint's PCG budget (in block-Jacobi iterations, predicted from the
    /// forward pass's last PCG solve), `κ · flops(L) / nnz(A)` like
    /// [`QuasistaticParams::auto_flop_ratio`]'s (see
    /// [`super::QuasistaticLayer::adjoint_cg_budget`]); `0` never tries PCG (the adjoint then
    /// factors `H(r*)` wherever the forward pass kept no factorization). Default 0.16: 255
    /// iterations on the `paper` shirt, where one CG iteration took 0.19 ms and one
    /// factorization 35–60 ms.
    pub adjoint_flop_ratio: f64,
    /// The adjoint PCG's preconditioner. Default [`Preconditioner::IncompleteCholesky`].
    pub adjoint_preconditioner: Preconditioner,
    /// The preconditioner of the Newton steps' PCG ([`LinearSolver::Pcg`], and
    /// [`LinearSolver::Auto`] while on PCG, whose budget is then
    /// `auto_cg_budget / Preconditioner::iteration_cost` iterations). Default
    /// [`Preconditioner::BlockJacobi`]. IC(0) halves the quasistatic prior's cost in training
    /// at μ = 0.1 (warm-started solves: 234 → 114 ms an example on the small `paper` set, the
    /// validation error within 0.04 mm), but its different Newton path ends cold solves of
    /// network outputs in other local minima (8, 10 and 9 of ten at μ = 1, 0.1, 0.01; at 0.01
    /// mostly of higher energy, up to +16 %; docs/BENCHMARKS.md, "The Newton steps' PCG by
    /// IC(0)"), so it is the user's choice.
    pub newton_preconditioner: Preconditioner,
    /// With an incomplete Cholesky [`QuasistaticParams::newton_preconditioner`]: keep a Newton
    /// step's incomplete factor as the preconditioner of the next steps' PCG (on their own
    /// matrices) until one solve's extra CG iterations, over what the fresh factor's rate
    /// predicts, exceed the mean cost per step since it was made (the factorization,
    /// [`Preconditioner::factorization_cost`], and the extra iterations); `false` factors at
    /// every step. Default `true`.
    pub reuse_incomplete_factor: bool,
}

impl Default for QuasistaticParams {
    fn default() -> Self {
        QuasistaticParams {
            material: Material::default(),
            tolerance: 1e-10,
            acceleration_tolerance: None,
            max_iterations: 200,
            on_iteration_limit: OnIterationLimit::Fail,
            solver: LinearSolver::Auto,
            lump_bending: false,
            extrapolate: true,
            max_extrapolations: 4,
            newton_matrix: NewtonMatrix::DefinitenessFix,
            exact_cg_below: 1e-2,
            exact_factor_below: 1e-3,
            exact_retry_after: 3,
            keep_factor_below: 1e-6,
            shift_initial: 1e-2,
            shift_min: 1e-8,
            shift_tries: 6,
            reuse_cg_iterations: 12,
            pcg_max_iterations: 2000,
            auto_flop_ratio: 0.12,
            auto_budget_range: (10, 2000),
            auto_final_below: 1e-5,
            auto_retries: 3,
            line_search_halvings: 40,
            armijo: 1e-4,
            adjoint_tolerance: 1e-13,
            adjoint_cg_iterations: 20,
            adjoint_pcg_tolerance: 1e-8,
            adjoint_flop_ratio: 0.16,
            adjoint_preconditioner: Preconditioner::IncompleteCholesky,
            newton_preconditioner: Preconditioner::BlockJacobi,
            reuse_incomplete_factor: true,
        }
    }
}

impl QuasistaticParams {
    /// These parameters with `pc` as the Newton steps' PCG preconditioner, and, where it is an
    /// incomplete Cholesky one, as the adjoint's too (whose PCG then takes the Newton steps'
    /// last factor where it is recent, [`QuasistaticParams::reuse_incomplete_factor`]);
    /// with block Jacobi the adjoint's stays as it is. What the command line's and the Python
    /// package's single preconditioner option sets.
    pub fn with_preconditioner(mut self, pc: Preconditioner) -> Self {
        self.newton_preconditioner = pc;
        if pc.fill_level().is_some() {
            self.adjoint_preconditioner = pc;
        }
        self
    }

    /// Checks every field's domain; the layer's constructor calls it.
    pub fn validate(&self) -> Result<()> {
        // a relative force tolerance of 1 or more would accept any starting point
        unit_open("tolerance", self.tolerance)?;
        if let Some(a) = self.acceleration_tolerance {
            positive("acceleration_tolerance", a)?;
        }
        for (name, v) in [
            ("exact_cg_below", self.exact_cg_below),
            ("exact_factor_below", self.exact_factor_below),
            ("keep_factor_below", self.keep_factor_below),
            ("shift_initial", self.shift_initial),
            ("shift_min", self.shift_min),
            ("auto_flop_ratio", self.auto_flop_ratio),
            ("auto_final_below", self.auto_final_below),
        ] {
            positive(name, v)?;
        }
        unit_open("armijo", self.armijo)?;
        unit_open("adjoint_tolerance", self.adjoint_tolerance)?;
        unit_open("adjoint_pcg_tolerance", self.adjoint_pcg_tolerance)?;
        nonnegative("adjoint_flop_ratio", self.adjoint_flop_ratio)?;
        for (name, v) in [
            ("max_iterations", self.max_iterations),
            ("shift_tries", self.shift_tries),
            ("pcg_max_iterations", self.pcg_max_iterations),
            ("line_search_halvings", self.line_search_halvings),
        ] {
            at_least_one(name, v)?;
        }
        let (lo, hi) = self.auto_budget_range;
        if lo == 0 || hi < lo {
            return Err(PhysicsError::Param(format!(
                "auto_budget_range = ({lo}, {hi}) must satisfy 1 ≤ low ≤ high"
            )));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solver_and_preconditioner_names_round_trip_and_an_unknown_one_lists_them() {
        for l in LinearSolver::ALL {
            assert_eq!(l.name().parse::<LinearSolver>().unwrap(), l);
        }
        for p in Preconditioner::ALL {
            assert_eq!(p.name().parse::<Preconditioner>().unwrap(), p);
        }
        let e = "lu".parse::<LinearSolver>().unwrap_err().to_string();
        assert!(
            e.ends_with("unknown linear solver \"lu\" (auto, cholesky, pcg, reuse)"),
            "{e}"
        );
        let e = "ilu".parse::<Preconditioner>().unwrap_err().to_string();
        assert!(
            e.ends_with("unknown preconditioner \"ilu\" (ic0, ic1, ic2, jacobi)"),
            "{e}"
        );
    }
}
