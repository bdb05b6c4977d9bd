//! One time step of the cloth simulator.

use crate::contact::{BodyContact, Sdf};
use crate::{Result, SimError};
use coerce_mesh::{vec3, RestState, Topology};
use coerce_physics::quasistatic::{
    Both, ExternalPotential, LinearSolver, Material, OnIterationLimit, Start, Stiffness,
};
use coerce_physics::validate::{nonnegative, positive, unit_open};
use coerce_physics::{Mu, QuasistaticLayer, QuasistaticParams, SolverStatus};
use glam::DVec3;

/// Simulation parameters (SI units): every tunable of the simulator, with its default.
#[derive(Clone, PartialEq)]
pub struct SimParams {
    /// Time step (s). Default 0.01.
    pub dt: f64,
    /// Gravity (m/s²). Default (0, −9.81, 0).
    pub gravity: DVec3,
    /// Strain limit ε: no edge ends a step longer than `(1 + ε)` its rest length. Default 0.1.
    pub eps: f64,
    /// Gauss–Seidel sweeps of the final strain limiter. Default 200.
    pub strain_sweeps: usize,
    /// Stiffness per unit mass (s⁻²) of the one-sided strain-limit penalty. Default 1e6.
    pub strain_stiffness: f64,
    /// Fraction of ε at which the strain-limit penalty starts. Default 0.8.
    pub strain_onset: f64,
    /// Cloth thickness kept from the body (m). Default 0.003.
    pub thickness: f64,
    /// Contact penalty per unit mass (s⁻²). Default 1e6.
    pub contact_stiffness: f64,
    /// Coulomb friction coefficient against the body. Default 0.3.
    pub friction: f64,
    /// Velocity damping rate (1/s). Default 0.5.
    pub damping: f64,
    /// Spring material (per unit mass: stiffness in s⁻²). Default: edges 1e6, bending and
    /// axial springs 20.
    pub material: Material,
    /// Self-collision thickness (m); 0 turns the proximity repulsion off. Default 0.004.
    pub self_thickness: f64,
    /// Stiffness per unit mass (s⁻²) of the self-collision penalty in the implicit solve.
    /// Default 1e6.
    pub self_stiffness: f64,
    /// Newton tolerance of the implicit solve: the largest residual force per unit mass
    /// (m/s²) on any vertex. Default 0.1.
    pub newton_tolerance: f64,
    /// Newton iterations per step; a step that has not reached the tolerance by then keeps
    /// its last iterate (an inexact implicit step, counted in [`StepStats`]). Default 6.
    pub newton_budget: usize,
    /// Rounds of (strain limiting, contact projection, self-repulsion) after each solve.
    /// Default 8.
    pub projection_rounds: usize,
    /// Linear solver of the implicit solve's Newton iterations. Default Cholesky.
    pub linear_solver: LinearSolver,
    /// Newton matrices without the bending couplings (see
    /// [`coerce_physics::QuasistaticParams::lump_bending`]). Default `true`.
    pub lump_bending: bool,
    /// Relative force tolerance of the implicit solve's quasistatic layer
    /// ([`coerce_physics::QuasistaticParams::tolerance`]): the solve converges on
    /// [`SimParams::newton_tolerance`], and this only decides when a failed line search is
    /// round-off. Default 1e-10.
    pub relative_tolerance: f64,
    /// [`coerce_physics::QuasistaticParams::exact_cg_below`] of the implicit solve (it
    /// matters with the PCG solvers only). Default 1e-3, the threshold the data sets were
    /// generated with before the layer's default became 1e-2.
    pub exact_cg_below: f64,
    /// Self-collision candidates of the implicit solve's penalty are searched within this
    /// multiple of [`SimParams::self_thickness`]. Default 3.
    pub self_search_radius: f64,
    /// Passes of the proximity repulsion after each solve. Default 3.
    pub self_passes: usize,
    /// The last, contact-free pass of [`ClothSim::finalize`] takes this many times
    /// [`SimParams::strain_sweeps`]. Default 10.
    pub final_sweeps_factor: usize,
    /// A failed implicit solve is retried as two half steps, up to this many halvings.
    /// Default 3.
    pub max_halvings: usize,
}

impl Default for SimParams {
    fn default() -> Self {
        SimParams {
            dt: 1.0 / 100.0,
            gravity: DVec3::new(0.0, -9.81, 0.0),
            eps: 0.1,
            strain_sweeps: 200,
            strain_stiffness: 1e6,
            strain_onset: 0.8,
            thickness: 0.003,
            contact_stiffness: 1e6,
            friction: 0.3,
            damping: 0.5,
            material: Material {
                edge: Stiffness::PerUnitMass(1e6),
                bend: Stiffness::PerUnitMass(20.0),
                axial: Stiffness::PerUnitMass(20.0),
            },
            self_thickness: 0.004,
            self_stiffness: 1e6,
            newton_tolerance: 0.1,
            newton_budget: 6,
            projection_rounds: 8,
            linear_solver: LinearSolver::Cholesky,
            lump_bending: true,
            relative_tolerance: 1e-10,
            exact_cg_below: 1e-3,
            self_search_radius: 3.0,
            self_passes: 3,
            final_sweeps_factor: 10,
            max_halvings: 3,
        }
    }
}

impl std::fmt::Debug for SimParams {
    /// The fields of the first data-set format in their order, then each field added since
    /// only where it differs from its default: the printed form is what
    /// [`crate::data::simulator_fingerprint`] hashes, and data sets made before a field
    /// existed keep their fingerprint.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let d = SimParams::default();
        let mut s = f.debug_struct("SimParams");
        s.field("dt", &self.dt)
            .field("gravity", &self.gravity)
            .field("eps", &self.eps)
            .field("strain_sweeps", &self.strain_sweeps)
            .field("strain_stiffness", &self.strain_stiffness)
            .field("strain_onset", &self.strain_onset)
            .field("thickness", &self.thickness)
            .field("contact_stiffness", &self.contact_stiffness)
            .field("friction", &self.friction)
            .field("damping", &self.damping)
            .field("material", &self.material)
            .field("self_thickness", &self.self_thickness)
            .field("self_stiffness", &self.self_stiffness)
            .field("newton_tolerance", &self.newton_tolerance)
            .field("newton_budget", &self.newton_budget)
            .field("projection_rounds", &self.projection_rounds)
            .field("linear_solver", &self.linear_solver)
            .field("lump_bending", &self.lump_bending);
        let later: [(&str, &dyn std::fmt::Debug, bool); 6] = [
            (
                "relative_tolerance",
                &self.relative_tolerance,
                self.relative_tolerance != d.relative_tolerance,
            ),
            (
                "exact_cg_below",
                &self.exact_cg_below,
                self.exact_cg_below != d.exact_cg_below,
            ),
            (
                "self_search_radius",
                &self.self_search_radius,
                self.self_search_radius != d.self_search_radius,
            ),
            (
                "self_passes",
                &self.self_passes,
                self.self_passes != d.self_passes,
            ),
            (
                "final_sweeps_factor",
                &self.final_sweeps_factor,
                self.final_sweeps_factor != d.final_sweeps_factor,
            ),
            (
                "max_halvings",
                &self.max_halvings,
                self.max_halvings != d.max_halvings,
            ),
        ];
        for (name, value, changed) in later {
            if changed {
                s.field(name, value);
            }
        }
        s.finish()
    }
}

impl SimParams {
    /// Checks every field's domain; [`ClothSim::new`] calls it.
    pub fn validate(&self) -> Result<()> {
        let check = |r: coerce_physics::Result<()>| r.map_err(|e| SimError::Input(e.to_string()));
        check(positive("dt", self.dt))?;
        for (name, v) in [
            ("eps", self.eps),
            ("thickness", self.thickness),
            ("strain_stiffness", self.strain_stiffness),
            ("contact_stiffness", self.contact_stiffness),
            ("friction", self.friction),
            ("damping", self.damping),
            ("self_thickness", self.self_thickness),
            ("self_stiffness", self.self_stiffness),
            ("self_search_radius", self.self_search_radius),
        ] {
            check(nonnegative(name, v))?;
        }
        check(unit_open("strain_onset", self.strain_onset))?;
        check(positive("newton_tolerance", self.newton_tolerance))?;
        if !self.gravity.is_finite() {
            return Err(SimError::Input(format!(
                "gravity {:?} must be finite",
                self.gravity
            )));
        }
        Ok(())
    }

    /// The step of these parameters: [`SimParams::dt`] and [`SimParams::damping`].
    pub fn stepping(&self) -> Stepping {
        Stepping {
            dt: self.dt,
            damping: self.damping,
        }
    }

    /// The quasistatic layer of the implicit solve: μ = 1/dt², a fixed Newton budget per
    /// step, converged on the residual acceleration.
    fn implicit_solve(&self) -> QuasistaticParams {
        QuasistaticParams {
            material: self.material,
            tolerance: self.relative_tolerance,
            acceleration_tolerance: Some(self.newton_tolerance),
            max_iterations: self.newton_budget.max(1),
            on_iteration_limit: OnIterationLimit::ReturnLast,
            solver: self.linear_solver,
            lump_bending: self.lump_bending,
            // the simulator's steps are dominated by the mass term; kept off so that the data
            // sets generated before the option existed stay reproducible
            extrapolate: false,
            newton_matrix: coerce_physics::quasistatic::NewtonMatrix::DefinitenessFix,
            exact_cg_below: self.exact_cg_below,
            ..QuasistaticParams::default()
        }
    }
}

/// A time step and the velocity damping rate (1/s) it applies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stepping {
    /// Time step (s).
    pub dt: f64,
    /// Velocity damping rate (1/s).
    pub damping: f64,
}

/// What one step did.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct StepStats {
    /// Newton iterations of the implicit solve.
    pub newton_iterations: usize,
    /// Edge corrections made by the strain limiter.
    pub strain_corrections: usize,
    /// Largest relative stretch `l / l_rest − 1` after the step.
    pub max_stretch: f64,
    /// Vertices in contact with the body.
    pub contacts: usize,
    /// Deepest penetration after the step (m, ≥ 0).
    pub max_penetration: f64,
    /// Largest vertex speed after the step (m/s).
    pub max_speed: f64,
    /// Vertex–triangle pairs pushed apart by the self-collision repulsion.
    pub self_collisions: usize,
    /// The fastest vertex.
    pub fastest: usize,
    /// How the implicit solve ended: [`SolverStatus::Solved`], or
    /// [`SolverStatus::BudgetReached`] when it used its whole Newton budget (an inexact step).
    pub solve_status: SolverStatus,
}

/// A cloth mesh ready to simulate.
pub struct ClothSim {
    layer: QuasistaticLayer,
    edges: Vec<[usize; 2]>,
    rest_lengths: Vec<f64>,
    masses: Vec<f64>,
    repulsion: crate::SelfRepulsion,
    strain: crate::strain::StrainPenalty,
    /// Parameters.
    pub params: SimParams,
}

impl ClothSim {
    /// Builds the simulator for a mesh with the given rest state and lumped masses.
    pub fn new(
        topo: &Topology,
        faces: &[[usize; 3]],
        rest: &RestState,
        masses: &[f64],
        params: SimParams,
    ) -> Result<Self> {
        params.validate()?;
        let strain_k: Vec<f64> = topo
            .edges
            .iter()
            .map(|&[i, j]| params.strain_stiffness * 0.5 * (masses[i] + masses[j]))
            .collect();
        let strain = crate::strain::StrainPenalty::new(
            &topo.edges,
            &rest.edge_lengths,
            &strain_k,
            params.eps,
            params.strain_onset,
        );
        let mut repulsion = crate::SelfRepulsion::new(topo, faces, masses, params.self_thickness);
        repulsion.passes = params.self_passes;
        Ok(ClothSim {
            layer: QuasistaticLayer::new(topo, rest, masses, params.implicit_solve())?,
            edges: topo.edges.clone(),
            rest_lengths: rest.edge_lengths.clone(),
            masses: masses.to_vec(),
            repulsion,
            strain,
            params,
        })
    }

    /// Kinetic + spring (with the strain-limit penalty) + gravitational energy of a state (the
    /// conserved quantity of the undamped continuous system).
    pub fn energy(&self, x: &[f64], v: &[f64]) -> f64 {
        let springs = self.layer.model().energy(x) + self.strain.energy(x);
        let mut e = springs;
        for (i, m) in self.masses.iter().enumerate() {
            let p = vec3(x, i);
            let w = vec3(v, i);
            e += 0.5 * m * w.length_squared() - m * self.params.gravity.dot(p);
        }
        e
    }

    /// Advances `(x, v)` by one step of `step.dt` with velocity damping `step.damping`
    /// against the body `sdf` (or no body): the implicit solve with the contact, strain-limit
    /// and self-collision penalties, the contact projection and self-repulsion, then the
    /// velocities with Coulomb friction. [`SimParams::stepping`] gives the parameters' step;
    /// the settling phase of a sample damps harder ([`crate::SampleParams::settle_damping`]).
    pub fn step(
        &self,
        x: &mut [f64],
        v: &mut [f64],
        sdf: Option<&dyn Sdf>,
        step: Stepping,
    ) -> Result<StepStats> {
        let n = self.masses.len();
        let Stepping { dt, damping } = step;
        if !(dt > 0.0 && damping >= 0.0) || x.len() != 3 * n || v.len() != 3 * n {
            return Err(SimError::Input(format!(
                "step: dt = {dt}, damping = {damping}, {} positions and {} velocities for {n} vertices",
                x.len() / 3,
                v.len() / 3
            )));
        }
        let body: &dyn Sdf = sdf.unwrap_or(&NoBody);
        let contact = self.contact(body);
        let (mut xn, mut st) = self.implicit_solve(x, v, &contact, step)?;
        // contact projection, then the self-repulsion (and the projection again for a vertex
        // it pushed into the body). The velocities come from the positions before the
        // repulsion: its push is a position correction, not a motion that would keep the cloth
        // from settling
        let (mut normals, mut pen) = match sdf {
            Some(_) => contact.project(&mut xn),
            None => (vec![None; n], 0.0),
        };
        let xv = xn.clone();
        st.self_collisions = self.repulsion.apply(&mut xn);
        if st.self_collisions > 0 && sdf.is_some() {
            (normals, pen) = contact.project(&mut xn);
        }
        st.max_penetration = pen;
        self.update_velocities(x, &xv, v, &normals, dt, &mut st);
        x.copy_from_slice(&xn);
        st.max_stretch = self.max_stretch(x);
        Ok(st)
    }

    /// The contact penalty of `body` for one step.
    fn contact<'a>(&self, body: &'a dyn Sdf) -> BodyContact<'a> {
        let p = &self.params;
        let k = self
            .masses
            .iter()
            .map(|m| p.contact_stiffness * m)
            .collect();
        BodyContact::new(body, p.thickness, k)
    }

    /// The backward-Euler solve: the quasistatic minimization with `μ = 1/dt²` towards the
    /// inertial target `x + dt v' + dt² g` (`v'` the damped velocity), from `x + dt v'`, with
    /// the contact, strain-limit and self-collision penalties.
    fn implicit_solve(
        &self,
        x: &[f64],
        v: &[f64],
        contact: &BodyContact,
        step: Stepping,
    ) -> Result<(Vec<f64>, StepStats)> {
        let p = &self.params;
        let dt = step.dt;
        let keep = (1.0 - step.damping * dt).max(0.0);
        let pred: Vec<f64> = x.iter().zip(v).map(|(a, b)| a + dt * keep * b).collect();
        let target: Vec<f64> = pred
            .iter()
            .enumerate()
            .map(|(k, a)| a + dt * dt * p.gravity[k % 3])
            .collect();
        let candidates = self
            .repulsion
            .candidates(x, p.self_search_radius * p.self_thickness);
        let selfpen = self.repulsion.penalty(candidates, p.self_stiffness);
        let inner = Both(&self.strain, &selfpen);
        let both = Both(contact, &inner);
        let start = Start {
            init: Some(&pred),
            cholesky_below: None,
        };
        let mu = Mu::Global(1.0 / (dt * dt));
        let (xn, qs) = self.layer.minimize(&target, &mu, start, &both)?;
        let st = StepStats {
            newton_iterations: qs.newton_iterations,
            solve_status: qs.status,
            ..Default::default()
        };
        Ok((xn, st))
    }

    /// `v = (xv − x) / dt`, with Coulomb friction on the contact vertices (`normals`).
    fn update_velocities(
        &self,
        x: &[f64],
        xv: &[f64],
        v: &mut [f64],
        normals: &[Option<DVec3>],
        dt: f64,
        st: &mut StepStats,
    ) {
        let p = &self.params;
        for i in 0..self.masses.len() {
            let mut vi = (vec3(xv, i) - vec3(x, i)) / dt;
            if let Some(nrm) = normals[i] {
                st.contacts += 1;
                let vn = vi.dot(nrm);
                let mut vt = vi - vn * nrm;
                let vn_new = vn.max(0.0);
                // Coulomb: the normal impulse of this step (the approach velocity removed, plus
                // gravity's push into the surface for resting contact) bounds the tangential
                // velocity removed
                let dvn = (vn_new - vn) + (-p.gravity.dot(nrm)).max(0.0) * dt;
                let t = vt.length();
                if t > 0.0 {
                    vt *= (1.0 - p.friction * dvn / t).max(0.0);
                }
                vi = vt + vn_new * nrm;
            }
            v[3 * i..3 * i + 3].copy_from_slice(&vi.to_array());
            if vi.length() > st.max_speed {
                st.max_speed = vi.length();
                st.fastest = i;
            }
        }
    }

    /// Number of vertices.
    pub fn n_vertices(&self) -> usize {
        self.masses.len()
    }

    /// Largest relative stretch `l / l_rest − 1` of a state.
    pub fn max_stretch(&self, x: &[f64]) -> f64 {
        coerce_mesh::edge_ratios(x, &self.edges, &self.rest_lengths)
            .into_iter()
            .fold(f64::NEG_INFINITY, f64::max)
            - 1.0
    }

    /// Makes the strain limit and the body contact exact at the end of a sample: rounds of
    /// Gauss–Seidel strain limiting (never into the body) and contact projection. Returns the
    /// number of edge corrections.
    pub fn finalize(&self, x: &mut [f64], sdf: Option<&dyn Sdf>) -> usize {
        let p = &self.params;
        let n = self.masses.len();
        let contact = sdf.map(|body| BodyContact::new(body, p.thickness, vec![0.0; n]));
        let mut normals = match &contact {
            Some(c) => c.project(x).0,
            None => vec![None; n],
        };
        let limit = |x: &mut [f64], sweeps: usize, normals: &[Option<DVec3>]| {
            let (edges, rest) = (&self.edges, &self.rest_lengths);
            crate::strain::limit_strain(x, edges, rest, &self.masses, p.eps, sweeps, normals)
        };
        let mut total = 0;
        for _ in 0..p.projection_rounds.max(1) {
            let c = limit(x, p.strain_sweeps, &normals);
            total += c;
            if let Some(ct) = &contact {
                normals = ct.project(x).0;
            }
            if c == 0 {
                break;
            }
        }
        // where the body leaves no room (cloth pinched between arm and torso) the limit wins:
        // a last pass free of the contact constraint, whose push into the body the caller
        // measures
        total += limit(x, p.final_sweeps_factor * p.strain_sweeps, &vec![None; n]);
        total
    }
}

/// No body: every point infinitely far outside.
struct NoBody;

impl Sdf for NoBody {
    fn eval(&self, _: DVec3) -> (f64, DVec3) {
        (f64::INFINITY, DVec3::Y)
    }
}
