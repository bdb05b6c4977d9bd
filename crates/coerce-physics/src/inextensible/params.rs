//! Every tunable of the inextensibility layer, with its documented default
//! ([`InextensibleParams::default`]) and [`InextensibleParams::validate`].
//!
//! The figures quoted with the defaults were measured with `coerce bench inextensible` and
//! `coerce bench inext-sweep`; docs/BENCHMARKS.md holds the tables.

use crate::validate::{at_least_one, nonnegative, positive, unit_half_open, unit_open};
use crate::{PhysicsError, Result};

/// Parameters of the inextensibility projection (Eq. 1).
#[derive(Clone, Debug, PartialEq)]
pub struct InextensibleParams {
    /// Allowed stretch ε: edges may reach `(1 + ε)` times their rest length. Default 0.1.
    pub eps: f64,
    /// The interior-point phase.
    pub ipm: IpmParams,
    /// The active-set polish and the exact derivative.
    pub polish: PolishParams,
    /// Constraint generation: the solve on a working set of the edges near their bound.
    pub working_set: WorkingSetParams,
    /// The active-set Newton method tried before the interior point.
    pub active_set: ActiveSetParams,
}

/// The active-set Newton method ([`super::active_set`]): Newton steps on the KKT conditions of
/// Eq. 2 restricted to a guessed active set, the set corrected after each step (negative
/// multipliers dropped, violated edges added), from a strain-limited start. When it does not
/// certify the KKT conditions within its iterations, the interior point solves the problem
/// from the start. Scaled units.
#[derive(Clone, Debug, PartialEq)]
pub struct ActiveSetParams {
    /// Try it first (default). `false` starts with the interior point.
    pub enabled: bool,
    /// Sweeps of dual coordinate ascent (strain limiting that keeps and releases each edge's
    /// multiplier) of the start; the edges with a positive multiplier after them are the first
    /// active set. Default 50.
    pub sweeps: usize,
    /// Edges within this fraction of their bound after the sweeps join the pattern the Newton
    /// matrix is factored on (with every edge of a positive multiplier there), so that edges
    /// joining the active set later rarely need a new symbolic analysis. Default 0.05.
    pub pattern_margin: f64,
    /// A pattern holding more than this fraction of the edges is replaced by every edge.
    /// Where the first pattern (the edges with a positive multiplier or within
    /// [`ActiveSetParams::pattern_margin`] of their bound after the sweeps) already holds more,
    /// the method is not tried: the interior point starts at once from the sweeps' point, as
    /// it would after giving up (the same answer). Each step would factor every edge's
    /// pattern, the cost of an interior-point iteration, and the active edges are then mostly
    /// dependent, so the corrections cycle: on the benchmark the stretches by 60–70 % (60–63 %
    /// of the edges in the first pattern) and the uniform ones (99 %) gave up after 1–6 steps,
    /// and every input the method certified started at 52 % or less. Default 0.6; 1 always
    /// tries it, on the pattern it starts with.
    pub full_pattern_fraction: f64,
    /// Newton steps at most from the dual-ascent start; a harder problem goes to the
    /// interior point. Default 12.
    pub max_iterations: usize,
    /// Steps from the dual-ascent start in which the set is corrected after every step (the
    /// primal–dual active-set rule); afterwards it is kept until the point is certified on
    /// it, then corrected. Default 5.
    pub correcting_steps: usize,
    /// After the [`ActiveSetParams::correcting_steps`], at most this many more correcting
    /// steps, each taken only while the KKT residual is at most
    /// [`ActiveSetParams::continue_below`] and the step before lowered it. Default 3: on the
    /// MakeHuman body's network outputs the sets still settle there (residuals 3e-3–5e-2 after
    /// five steps, falling tenfold a step), where on strong and uniform stretches the residual
    /// after five steps is above 0.1 or rises.
    pub more_correcting_steps: usize,
    /// The largest KKT residual at which the correcting steps go on past
    /// [`ActiveSetParams::correcting_steps`]. Default 0.1.
    pub continue_below: f64,
    /// Penalty `ρ` of the inner iteration that solves each step's KKT system with one
    /// factorization of `H + ρ CᵀC` (as the backward pass does). Default 1e7.
    pub rho: f64,
    /// Solves at most of that inner iteration per step. Default 12.
    pub inner_solves: usize,
    /// The inner iteration stops once the linearized constraints hold to this fraction of the
    /// step's starting KKT residual (small enough to keep Newton's quadratic convergence).
    /// Default 1e-6.
    pub inner_tolerance: f64,
    /// A KKT residual above this after the last correcting step gives up (to the interior point):
    /// the set is still far from right, as on strong stretches with most edges active, where
    /// the corrections cycle among dependent edges. Default 1e-3.
    pub give_up_above: f64,
    /// A KKT residual above this after any step gives up at once (to the interior point):
    /// edges that far from their bound (scaled units: mean edge bounds) mean the set is far
    /// from right. Default 10: the outputs the method certifies stay below 1 at every step,
    /// where the uniform stretches and the SNUG T-shirt are at 25–1400 after the first.
    pub abandon_above: f64,
    /// Below this KKT residual the active set is kept until the point is certified on it
    /// (then negative multipliers are refitted before their edges leave); above it every step
    /// corrects the set. Default 1e-6.
    pub freeze_below: f64,
    /// A step that raises the KKT residual this many times gives up (to the interior point).
    /// Default 1e4.
    pub divergence: f64,
    /// When the method gives up, the interior point on every edge starts from the
    /// dual-ascent point and multipliers instead of its cold start: each slack
    /// `(max(l, l^max), x_i − x_j)` and dual `λ_e (1, −d̂_e)`, both moved this far along `e₀`
    /// into their cone (scaled units). Default 0.3: on the strong and uniform families 2–5
    /// fewer interior-point iterations than the cold start (0.03 and 1.0 within one of it).
    pub warm_shift: f64,
}

/// The interior-point method ([`super::ipm`]). Tolerances are in scaled units (lengths by
/// the mean edge bound).
#[derive(Clone, Debug, PartialEq)]
pub struct IpmParams {
    /// Primal residual tolerance (the dual residual is allowed
    /// [`IpmParams::dual_tolerance_ratio`] times more). The polish then takes the solution to
    /// machine precision; where it cannot certify the KKT conditions, the interior point
    /// resumes [`IpmParams::tightening`] times tighter, down to
    /// [`IpmParams::tightest_tolerance`]. Default 1e-8: at 1e-6 the active set is identified
    /// less reliably (more failed polishes on the coarse shirt and on network outputs).
    pub tolerance: f64,
    /// Tolerance on the mean complementarity `sᵀz / m`. Default 1e-8.
    pub gap_tolerance: f64,
    /// Iteration limit over all resumptions. Default 80.
    pub max_iterations: usize,
    /// The tightest tolerance the interior point resumes to when polishes fail; its answer
    /// is then the interior point's ([`crate::SolverStatus::InteriorPointOnly`]). Default
    /// 1e-12: with the cancellation-free Newton direction the dual residual stays below about
    /// 1e-11 down to a gap of 1e-11, and on strong stretches of the `paper` shirt 40 of 40
    /// then polish, against 39 stopping at 1e-10.
    pub tightest_tolerance: f64,
    /// Factor applied to both tolerances at each resumption. Default 1e-2.
    pub tightening: f64,
    /// Where no polish has been tried (the active set not identified,
    /// [`PolishParams::max_ambiguous_fraction`]), the interior point's iterate is the answer
    /// as soon as its bound on the objective's relative distance to the optimum, `sᵀz / f(x)`,
    /// is at most this and its primal residual at most [`IpmParams::tightest_tolerance`] (so
    /// `x` is feasible): it resumes to tighter tolerances only while the bound is above it.
    /// After a polish that failed it goes on to the tightest tolerance, where a polish can
    /// still certify (the 4× grid stretched by 60 %). Default 1e-9, ten times Clarabel's
    /// default relative gap (which Clarabel measures against an objective without the
    /// constant `½ r̂ᵀ P r̂`, so several orders looser in `f`). On the uniform stretches of the
    /// benchmark, whose degenerate active sets no polish certifies, the bound is 2–4e-8 at
    /// 1e-8 and 1–7e-10 at 1e-10: two interior-point iterations and a failing polish fewer.
    /// 0 runs it to the tightest tolerance.
    pub answer_gap: f64,
    /// The dual residual may be this many times the primal tolerance at convergence (the
    /// polish restores stationarity exactly). Default 1e3.
    pub dual_tolerance_ratio: f64,
    /// An iterate whose merit `max(primal, dual, gap)` is at most this is good enough for the
    /// polish: it is returned when the iterations break down later. Default 1e-5.
    pub floor_merit: f64,
    /// Once the merit has grown this many times past a good iterate's (the dual residual can
    /// grow again while the gap shrinks), that iterate is returned. Default 100.
    pub merit_growth: f64,
    /// Fraction of the step to the cone boundary taken. Default 0.99.
    pub step_fraction: f64,
    /// A step length below this ends the iterations ([`crate::SolverStatus::StepTooShort`]).
    /// Default 1e-12.
    pub min_step: f64,
    /// Below this gap the solves with `M` check their residual and refine. Default 1e-6.
    pub refine_below_gap: f64,
    /// Iterative-refinement steps at most per solve. Default 2.
    pub refinement_steps: usize,
}

/// The active-set polish and the backward pass ([`super::polish`]), in scaled units
/// (`k̄ = 1`, mean edge bound 1).
#[derive(Clone, Debug, PartialEq)]
pub struct PolishParams {
    /// Penalty of the augmented Lagrangian at the start of a polish. Default 1e4.
    pub rho: f64,
    /// The largest penalty a polish raises `ρ` to when its multipliers converge slowly
    /// (tenfold after each round that did not shrink `max |c_e|` tenfold). Default 1e7.
    pub rho_max: f64,
    /// Penalty of the backward pass's matrix `H + ρCᵀC`: the linear system has no round-off
    /// floor in its constraint values, so with a large penalty the conjugate gradients on its
    /// multipliers converge in two or three solves while `H + ρCᵀC` stays well conditioned.
    /// Default 1e7.
    pub rho_tangent: f64,
    /// A polish passes when `max |c_e|` is at most this… Default 1e-12.
    pub constraint_tolerance: f64,
    /// …and its stationarity at most this. Default 1e-10.
    pub stationarity_tolerance: f64,
    /// Augmented-Lagrangian rounds per polish. Default 30.
    pub max_rounds: usize,
    /// Newton steps per round (each minimizing the augmented Lagrangian). Default 8.
    pub newton_steps: usize,
    /// Halvings of a Newton step's line search. Default 30.
    pub line_search_halvings: usize,
    /// Once `max |c_e|` has reached the tolerance, this many rounds without a better merit
    /// end the polish (a degenerate active set whose multipliers wander). Default 3.
    pub stall_rounds: usize,
    /// A multiplier below minus this after the first round (scaled units), with the
    /// constraints not yet met, ends the polish as not converged: an edge of the set pushes
    /// where it should pull, so the set holds edges that must leave, and the check does not
    /// adjust the set of an unconverged polish. The interior point then goes on to its
    /// tightest tolerance, as after any polish that did not converge. On the benchmark every
    /// polish that certified had a smallest first-round multiplier of −1.3e-2 or more; the 4×
    /// grid stretched by 60 % had −0.14 and ran 412 ms before failing (32 factorizations of the
    /// active pattern against 10 with this rule, the same answer). Default 0.05; a huge value
    /// (1e300: every setting must be finite) never ends a polish this way.
    pub wrong_set_multiplier: f64,
    /// Polish attempts on an adjusted active set (negative multipliers dropped, violated
    /// edges added) after a converged polish fails the KKT check. Default 4.
    pub attempts: usize,
    /// A later attempt (on a set adjusted after a converged polish failed the check) first
    /// takes up to this many Newton steps on the KKT conditions of the adjusted set, from the
    /// previous attempt's point and multipliers (the active-set Newton method's step: one
    /// factorization each); the augmented Lagrangian runs, as in the first attempt, only
    /// where they do not certify. 0: always the augmented Lagrangian. Default 6.
    pub newton_retry_steps: usize,
    /// The first attempt also starts with those Newton steps, from the interior point's
    /// iterate and duals, where no polish failed before: once the interior point has
    /// identified the set they converge quadratically where the augmented Lagrangian's rounds
    /// converge linearly (the 4× grid stretched by 60 %: 16 → 5 factorizations of the active
    /// pattern; the SNUG T-shirt under the uniform stretch 10 → 5), and where they do not
    /// certify, the rounds run as before. Default true.
    pub newton_first: bool,
    /// Where a round at the largest penalty brings `max |c_e|` to at most this, and below 0.3
    /// times the round before (the augmented Lagrangian converging, but linearly; the
    /// polish's `NEWTON_FINISH_RATE`), the polish tries to finish by the
    /// same Newton steps as [`PolishParams::newton_retry_steps`] from that point and its
    /// multipliers, once; the rounds go on where they do not certify. 0: never. Default 1e-6.
    pub newton_finish_below: f64,
    /// The multiplier refit is tried only where the stationarity is at most this (an
    /// augmented Lagrangian that ends far from stationary has not found the point). Default
    /// 1e-5.
    pub refit_below: f64,
    /// An edge is ambiguous at an interior-point iterate when its dual `z_e₀` and its slack's
    /// margin to the cone boundary are within this factor of each other: strict
    /// complementarity does not tell yet whether it is active. Default 10.
    pub ambiguity_ratio: f64,
    /// Above the tightest tolerance, the polish is skipped (the interior point goes on
    /// tighter) while the ambiguous edges are more than this fraction of the active ones: the
    /// active set is not identified, and the polish fails or costs more than the interior
    /// point's next iterations. On the benchmark's families at the first tolerance: 0.2–0.9 %
    /// where it certifies at once (network outputs, strong stretches, the SNUG T-shirt
    /// stretched by 50 %), 1.6 % on the SNUG T-shirt under the uniform stretch (certified
    /// there after four attempts and 26 factorizations; at the next tolerance 0.2 %, two
    /// attempts and 13), 6–9 % on the uniform shirt and grid (never certified). Default 0.01.
    pub max_ambiguous_fraction: f64,
    /// The polish's active set from an interior-point iterate by Tapia's indicators
    /// where the interior point took a step to reach it: an edge whose ratio `z_e₀ / m_e`
    /// (dual over slack margin) is within [`PolishParams::indicator_clear_ratio`] of 1 is
    /// active when its dual fell less, relatively, than its margin over that step
    /// (`z₀ / z₀⁻ > m / m⁻`: on an active edge the margin shrinks like μ while the dual
    /// settles, on an inactive one the reverse); every other edge by the ratio alone. The
    /// ambiguity test ([`PolishParams::max_ambiguous_fraction`]) stays the ratio's. On the
    /// strong stretches of the benchmark the indicators err on 0–8 edges two iterations
    /// before the ratio does on 16–17. `false`: the ratio alone. Default `true`.
    pub by_indicators: bool,
    /// See [`PolishParams::by_indicators`]. Default 100.
    pub indicator_clear_ratio: f64,
    /// After a polish certified on its augmented-Lagrangian rounds, one Newton step of the
    /// active-set method from its point at the tangent penalty
    /// [`PolishParams::rho_tangent`]: where the point certifies again, that step's
    /// factorization serves the backward pass, which otherwise factors `H + ρCᵀC` afresh.
    /// The forward pass then pays the factorization instead; on the SNUG T-shirt's uniform
    /// stretch the backward pass stays on one factorization and its tangent solves. Default
    /// `true`.
    pub end_on_newton_step: bool,
    /// Passes of the non-negative multiplier refit (each fixes the negative multipliers at
    /// zero and fits the others again). Default 6.
    pub refit_passes: usize,
    /// CGLS iterations at most per refit pass: the case that needed the refit converged in
    /// 150; fits that cannot succeed stall within about 130. Default 500.
    pub cgls_max_iterations: usize,
    /// CGLS stops after this many iterations without taking a tenth off its best residual.
    /// Default 100.
    pub cgls_stall: usize,
    /// Solves at most of the backward pass's conjugate-gradient iteration on the tangent
    /// system. Default 30.
    pub tangent_max_solves: usize,
    /// The backward pass's conjugate-gradient iteration on the tangent system has converged
    /// once `max |C y| ≤ tangent_tolerance · max |y|`: the derivative `y` lies in the
    /// tangent space of the active constraints to that relative accuracy (Eq. 7–11). Each
    /// solve takes the residual down 20–100× on the benchmark's hardest rows; on the SNUG
    /// T-shirt under the uniform stretch 1e-11 takes five solves where 1e-13 took six, and
    /// its VJP is within 1.1e-10 (relative) of the one at 1e-15, 2.2e-11 on it stretched by
    /// 50 %. Default 1e-11.
    pub tangent_tolerance: f64,
    /// Supernodal factorization of the active pattern from this many flops per nonzero of L
    /// on (large active sets factor 1.6× faster; small ones stay simplicial). Default 0.25
    /// (in units of 40 flops per nonzero, see [`crate::linalg::SymbolicLlt`]).
    pub supernodal_threshold: f64,
}

/// Constraint generation ([`super::working_set`]): the interior point and the polish see only
/// the edges near their bound; every other edge is checked at the solution, and any found
/// beyond its bound joins the set for another round. Exact: the optimum of the reduced
/// problem that satisfies every omitted constraint satisfies the KKT conditions of the full
/// problem with zero multipliers for those.
#[derive(Clone, Debug, PartialEq)]
pub struct WorkingSetParams {
    /// Solve on a working set (default). `false` solves on every edge from the start.
    pub enabled: bool,
    /// Edges whose length at r̂ is within this fraction of their bound join the first set.
    /// Default 0.02.
    pub input_margin: f64,
    /// Edges within this fraction of their bound after the strain-limiting sweeps, or at the
    /// solution of a round, join the set. Default 0.05.
    pub margin: f64,
    /// Gauss–Seidel strain-limiting sweeps that guess the first set. Default 100.
    pub sweeps: usize,
    /// How far the previous round's cones are moved off the boundary (along `e₀`, scaled
    /// units) when the interior point resumes on a larger set. Default 0.1.
    pub warm_shift: f64,
    /// Tolerance (primal residual and gap) at which the first round's interior point pauses
    /// to check the omitted edges at its iterate. Default 1e-3.
    pub probe_tolerance: f64,
    /// How far the kept cones are moved off the boundary (along `e₀`, scaled units) when the
    /// first round's interior point continues on the set grown at the probe: the added
    /// edges' cones start near `μ ≈ 1`, the kept ones at the probe's gap (about 1e-3, some
    /// within 1e-5 of the boundary), and unshifted the next steps were 1–5 % of the way.
    /// Default 0.03: 114 → 100 interior-point iterations over the six MakeHuman network
    /// outputs and the SNUG T-shirt that grow there (0.01: 104, 0.1: 103).
    pub probe_shift: f64,
    /// The slack of an edge added mid-solve starts at this multiple of `max(l, l^max)` along
    /// `e₀`, just inside the cone: 15 % fewer interior-point iterations over 14 network
    /// outputs than the cold start's `l + l^max`. Default 1.02.
    pub added_slack: f64,
    /// A set larger than this fraction of the edges is not worth it: the problem is solved on
    /// every edge instead. Default 0.6.
    pub max_fraction: f64,
    /// Rounds at most before solving on every edge. Default 4.
    pub max_rounds: usize,
}

impl Default for InextensibleParams {
    fn default() -> Self {
        InextensibleParams {
            eps: 0.1,
            ipm: IpmParams::default(),
            polish: PolishParams::default(),
            working_set: WorkingSetParams::default(),
            active_set: ActiveSetParams::default(),
        }
    }
}

impl Default for ActiveSetParams {
    fn default() -> Self {
        ActiveSetParams {
            enabled: true,
            sweeps: 50,
            pattern_margin: 0.05,
            full_pattern_fraction: 0.6,
            max_iterations: 12,
            correcting_steps: 5,
            more_correcting_steps: 3,
            continue_below: 0.1,
            rho: 1e7,
            inner_solves: 12,
            inner_tolerance: 1e-6,
            give_up_above: 1e-3,
            abandon_above: 10.0,
            freeze_below: 1e-6,
            divergence: 1e4,
            warm_shift: 0.3,
        }
    }
}

impl Default for IpmParams {
    fn default() -> Self {
        IpmParams {
            tolerance: 1e-8,
            gap_tolerance: 1e-8,
            max_iterations: 80,
            tightest_tolerance: 1e-12,
            tightening: 1e-2,
            answer_gap: 1e-9,
            dual_tolerance_ratio: 1e3,
            floor_merit: 1e-5,
            merit_growth: 100.0,
            step_fraction: 0.99,
            min_step: 1e-12,
            refine_below_gap: 1e-6,
            refinement_steps: 2,
        }
    }
}

impl Default for PolishParams {
    fn default() -> Self {
        PolishParams {
            rho: 1e4,
            rho_max: 1e7,
            rho_tangent: 1e7,
            constraint_tolerance: 1e-12,
            stationarity_tolerance: 1e-10,
            max_rounds: 30,
            newton_steps: 8,
            line_search_halvings: 30,
            stall_rounds: 3,
            wrong_set_multiplier: 0.05,
            attempts: 4,
            newton_retry_steps: 6,
            newton_first: true,
            newton_finish_below: 1e-6,
            refit_below: 1e-5,
            ambiguity_ratio: 10.0,
            max_ambiguous_fraction: 0.01,
            by_indicators: true,
            indicator_clear_ratio: 100.0,
            end_on_newton_step: true,
            refit_passes: 6,
            cgls_max_iterations: 500,
            cgls_stall: 100,
            tangent_max_solves: 30,
            tangent_tolerance: 1e-11,
            supernodal_threshold: 0.25,
        }
    }
}

impl Default for WorkingSetParams {
    fn default() -> Self {
        WorkingSetParams {
            enabled: true,
            input_margin: 0.02,
            margin: 0.05,
            sweeps: 100,
            warm_shift: 0.1,
            probe_tolerance: 1e-3,
            probe_shift: 0.03,
            added_slack: 1.02,
            max_fraction: 0.6,
            max_rounds: 4,
        }
    }
}

impl InextensibleParams {
    /// The defaults with the active-set Newton method switched on or off.
    pub fn with_active_set(mut self, enabled: bool) -> Self {
        self.active_set.enabled = enabled;
        self
    }

    /// The defaults with the working set switched on or off.
    pub fn with_working_set(mut self, enabled: bool) -> Self {
        self.working_set.enabled = enabled;
        self
    }

    /// Checks every field's domain; the layer's constructor calls it.
    pub fn validate(&self) -> Result<()> {
        nonnegative("eps", self.eps)?;
        self.ipm.validate()?;
        self.polish.validate()?;
        self.working_set.validate()?;
        self.active_set.validate()
    }
}

impl IpmParams {
    fn validate(&self) -> Result<()> {
        for (name, v) in [
            ("ipm.tolerance", self.tolerance),
            ("ipm.gap_tolerance", self.gap_tolerance),
            ("ipm.tightest_tolerance", self.tightest_tolerance),
            ("ipm.tightening", self.tightening),
            ("ipm.step_fraction", self.step_fraction),
        ] {
            unit_open(name, v)?;
        }
        for (name, v) in [
            ("ipm.dual_tolerance_ratio", self.dual_tolerance_ratio),
            ("ipm.floor_merit", self.floor_merit),
            ("ipm.merit_growth", self.merit_growth),
            ("ipm.min_step", self.min_step),
            ("ipm.refine_below_gap", self.refine_below_gap),
        ] {
            positive(name, v)?;
        }
        nonnegative("ipm.answer_gap", self.answer_gap)?;
        at_least_one("ipm.max_iterations", self.max_iterations)
    }
}

impl PolishParams {
    fn validate(&self) -> Result<()> {
        for (name, v) in [
            ("polish.rho", self.rho),
            ("polish.rho_max", self.rho_max),
            ("polish.rho_tangent", self.rho_tangent),
            ("polish.constraint_tolerance", self.constraint_tolerance),
            ("polish.stationarity_tolerance", self.stationarity_tolerance),
            ("polish.refit_below", self.refit_below),
        ] {
            positive(name, v)?;
        }
        nonnegative("polish.supernodal_threshold", self.supernodal_threshold)?;
        nonnegative("polish.wrong_set_multiplier", self.wrong_set_multiplier)?;
        nonnegative("polish.newton_finish_below", self.newton_finish_below)?;
        nonnegative("polish.max_ambiguous_fraction", self.max_ambiguous_fraction)?;
        if !(self.tangent_tolerance > 0.0 && self.tangent_tolerance < 1.0) {
            return Err(PhysicsError::Param(format!(
                "polish.tangent_tolerance = {} must be in (0, 1)",
                self.tangent_tolerance
            )));
        }
        if !(self.indicator_clear_ratio >= 1.0 && self.indicator_clear_ratio.is_finite()) {
            return Err(PhysicsError::Param(format!(
                "polish.indicator_clear_ratio = {} must be finite and ≥ 1",
                self.indicator_clear_ratio
            )));
        }
        if !(self.ambiguity_ratio >= 1.0) {
            return Err(PhysicsError::Param(format!(
                "polish.ambiguity_ratio = {} must be ≥ 1",
                self.ambiguity_ratio
            )));
        }
        if self.rho_max < self.rho {
            return Err(PhysicsError::Param(format!(
                "polish.rho_max = {} must be ≥ polish.rho = {}",
                self.rho_max, self.rho
            )));
        }
        for (name, v) in [
            ("polish.max_rounds", self.max_rounds),
            ("polish.newton_steps", self.newton_steps),
            ("polish.line_search_halvings", self.line_search_halvings),
            ("polish.stall_rounds", self.stall_rounds),
            ("polish.attempts", self.attempts),
            ("polish.tangent_max_solves", self.tangent_max_solves),
        ] {
            at_least_one(name, v)?;
        }
        Ok(())
    }
}

impl ActiveSetParams {
    fn validate(&self) -> Result<()> {
        for (name, v) in [
            ("active_set.pattern_margin", self.pattern_margin),
            ("active_set.inner_tolerance", self.inner_tolerance),
        ] {
            unit_open(name, v)?;
        }
        unit_half_open(
            "active_set.full_pattern_fraction",
            self.full_pattern_fraction,
        )?;
        positive("active_set.rho", self.rho)?;
        positive("active_set.divergence", self.divergence)?;
        positive("active_set.warm_shift", self.warm_shift)?;
        positive("active_set.freeze_below", self.freeze_below)?;
        positive("active_set.give_up_above", self.give_up_above)?;
        positive("active_set.continue_below", self.continue_below)?;
        positive("active_set.abandon_above", self.abandon_above)?;
        at_least_one("active_set.max_iterations", self.max_iterations)?;
        at_least_one("active_set.inner_solves", self.inner_solves)
    }
}

impl WorkingSetParams {
    fn validate(&self) -> Result<()> {
        for (name, v) in [
            ("working_set.input_margin", self.input_margin),
            ("working_set.margin", self.margin),
            ("working_set.probe_tolerance", self.probe_tolerance),
            ("working_set.max_fraction", self.max_fraction),
        ] {
            unit_open(name, v)?;
        }
        nonnegative("working_set.warm_shift", self.warm_shift)?;
        nonnegative("working_set.probe_shift", self.probe_shift)?;
        if !(self.added_slack >= 1.0 && self.added_slack.is_finite()) {
            return Err(PhysicsError::Param(format!(
                "working_set.added_slack = {} must be finite and ≥ 1",
                self.added_slack
            )));
        }
        at_least_one("working_set.max_rounds", self.max_rounds)
    }
}
