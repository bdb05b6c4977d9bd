//! One time step of the cloth simulator.

use crate::contact::{BodyContact, Sdf};
use crate::{Result, SimError};
use coerce_mesh::{vec3, RestState, Topology};
use coerce_physics::linalg::Mat3;
use coerce_physics::quasistatic::ExternalPotential;
use coerce_physics::quasistatic::{LinearSolver, Material, Stiffness};
use coerce_physics::{Mu, QuasistaticLayer, QuasistaticParams};
use glam::DVec3;

/// Simulation parameters (SI units).
#[derive(Clone, Debug)]
pub struct SimParams {
    /// Time step (s).
    pub dt: f64,
    /// Gravity (m/s²).
    pub gravity: DVec3,
    /// Strain limit ε: no edge ends a step longer than `(1 + ε)` its rest length.
    pub eps: f64,
    /// Gauss–Seidel sweeps of the final strain limiter.
    pub strain_sweeps: usize,
    /// Stiffness per unit mass (s⁻²) of the one-sided strain-limit penalty.
    pub strain_stiffness: f64,
    /// Fraction of ε at which the strain-limit penalty starts.
    pub strain_onset: f64,
    /// Cloth thickness kept from the body (m).
    pub thickness: f64,
    /// Contact penalty per unit mass (s⁻²).
    pub contact_stiffness: f64,
    /// Coulomb friction coefficient against the body.
    pub friction: f64,
    /// Velocity damping rate (1/s).
    pub damping: f64,
    /// Spring material (per unit mass: stiffness in s⁻²).
    pub material: Material,
    /// Self-collision thickness (m); 0 turns the proximity repulsion off.
    pub self_thickness: f64,
    /// Stiffness per unit mass (s⁻²) of the self-collision penalty in the implicit solve.
    pub self_stiffness: f64,
    /// Newton tolerance of the implicit solve: the largest residual force per unit mass
    /// (m/s²) on any vertex.
    pub newton_tolerance: f64,
    /// Newton iterations per step; a step that has not reached the tolerance by then keeps
    /// its last iterate (an inexact implicit step, counted in [`StepStats`]).
    pub newton_budget: usize,
    /// Rounds of (strain limiting, contact projection, self-repulsion) after each solve.
    pub projection_rounds: usize,
    /// Linear solver of the implicit solve's Newton iterations.
    pub linear_solver: LinearSolver,
    /// Newton matrices without the bending couplings (see
    /// [`coerce_physics::QuasistaticParams::lump_bending`]).
    pub lump_bending: bool,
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
        }
    }
}

/// What one step did.
#[derive(Clone, Debug, Default)]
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
    /// Whether the implicit solve reached its tolerance within the Newton budget.
    pub converged: bool,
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
        if !(params.dt > 0.0 && params.eps >= 0.0 && params.thickness >= 0.0) {
            return Err(SimError::Input(
                "dt must be > 0, eps and thickness ≥ 0".into(),
            ));
        }
        let qp = QuasistaticParams {
            material: params.material,
            tolerance: 1e-10,
            acceleration_tolerance: Some(params.newton_tolerance),
            max_iterations: params.newton_budget.max(1),
            inexact_ok: true,
            solver: params.linear_solver,
            lump_bending: params.lump_bending,
            // the simulator's steps are dominated by the mass term; kept off so that the data
            // sets generated before the option existed stay reproducible
            extrapolate: false,
            newton_matrix: coerce_physics::quasistatic::NewtonMatrix::DefinitenessFix,
            // the threshold of the data sets generated before the layer's default became 1e-2
            // (it matters with the PCG solvers only)
            exact_cg_below: 1e-3,
        };
        Ok(ClothSim {
            layer: QuasistaticLayer::new(topo, rest, masses, qp)?,
            edges: topo.edges.clone(),
            rest_lengths: rest.edge_lengths.clone(),
            masses: masses.to_vec(),
            repulsion: crate::SelfRepulsion::new(topo, faces, masses, params.self_thickness),
            strain: crate::strain::StrainPenalty::new(
                &topo.edges,
                &rest.edge_lengths,
                &topo
                    .edges
                    .iter()
                    .map(|&[i, j]| params.strain_stiffness * 0.5 * (masses[i] + masses[j]))
                    .collect::<Vec<_>>(),
                params.eps,
                params.strain_onset,
            ),
            params,
        })
    }

    /// Kinetic + spring (with the strain-limit penalty) + gravitational energy of a state (the conserved quantity of the
    /// undamped continuous system).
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

    /// Advances `(x, v)` by one step against the body `sdf` (or no body).
    pub fn step(&self, x: &mut [f64], v: &mut [f64], sdf: Option<&dyn Sdf>) -> Result<StepStats> {
        self.step_dt(x, v, sdf, self.params.dt)
    }

    /// [`ClothSim::step`] with time step `dt` instead of the parameters' one.
    pub fn step_dt(
        &self,
        x: &mut [f64],
        v: &mut [f64],
        sdf: Option<&dyn Sdf>,
        dt: f64,
    ) -> Result<StepStats> {
        self.step_damped(x, v, sdf, dt, self.params.damping)
    }

    /// [`ClothSim::step_dt`] with the velocity damping rate `damping` (1/s) instead of the
    /// parameters' one (the settling phase of a sample damps harder: see
    /// [`crate::SampleParams::settle_damping`]).
    pub fn step_damped(
        &self,
        x: &mut [f64],
        v: &mut [f64],
        sdf: Option<&dyn Sdf>,
        dt: f64,
        damping: f64,
    ) -> Result<StepStats> {
        let p = &self.params;
        let n = self.masses.len();
        if !(dt > 0.0 && damping >= 0.0) || x.len() != 3 * n || v.len() != 3 * n {
            return Err(SimError::Input(format!(
                "step: dt = {dt}, damping = {damping}, {} positions and {} velocities for {n} vertices",
                x.len() / 3,
                v.len() / 3
            )));
        }
        let keep = (1.0 - damping * dt).max(0.0);
        let pred: Vec<f64> = x
            .iter()
            .zip(v.iter())
            .map(|(a, b)| a + dt * keep * b)
            .collect();
        let target: Vec<f64> = pred
            .iter()
            .enumerate()
            .map(|(k, a)| a + dt * dt * p.gravity[k % 3])
            .collect();
        struct NoBody;
        impl Sdf for NoBody {
            fn eval(&self, _: DVec3) -> (f64, DVec3) {
                (f64::INFINITY, DVec3::Y)
            }
        }
        let body: &dyn Sdf = sdf.unwrap_or(&NoBody);
        let contact = BodyContact::new(
            body,
            p.thickness,
            self.masses
                .iter()
                .map(|m| p.contact_stiffness * m)
                .collect(),
        );
        let selfpen = self.repulsion.penalty(
            self.repulsion.candidates(x, 3.0 * p.self_thickness),
            p.self_stiffness,
        );
        let inner = Both(&self.strain, &selfpen);
        let both = Both(&contact, &inner);
        let (mut xn, qs) =
            self.layer
                .minimize_with(&target, &Mu::Global(1.0 / (dt * dt)), &pred, &both)?;
        let mut st = StepStats {
            newton_iterations: qs.newton_iterations,
            converged: qs.converged,
            ..Default::default()
        };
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
        for i in 0..n {
            let xi = vec3(&xv, i);
            let mut vi = (xi - vec3(x, i)) / dt;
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
        x.copy_from_slice(&xn);
        st.max_stretch = coerce_mesh::edge_ratios(x, &self.edges, &self.rest_lengths)
            .into_iter()
            .fold(f64::NEG_INFINITY, f64::max)
            - 1.0;
        Ok(st)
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
        let mut total = 0;
        for _ in 0..p.projection_rounds.max(1) {
            let c = crate::strain::limit_strain(
                x,
                &self.edges,
                &self.rest_lengths,
                &self.masses,
                p.eps,
                p.strain_sweeps,
                &normals,
            );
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
        total += crate::strain::limit_strain(
            x,
            &self.edges,
            &self.rest_lengths,
            &self.masses,
            p.eps,
            10 * p.strain_sweeps,
            &vec![None; n],
        );
        total
    }
}

/// The sum of two external potentials.
struct Both<'a>(&'a dyn ExternalPotential, &'a dyn ExternalPotential);

impl ExternalPotential for Both<'_> {
    fn energy(&self, x: &[f64]) -> f64 {
        self.0.energy(x) + self.1.energy(x)
    }
    fn add_gradient(&self, x: &[f64], g: &mut [f64]) {
        self.0.add_gradient(x, g);
        self.1.add_gradient(x, g);
    }
    fn add_hessian(&self, x: &[f64], add: &mut dyn FnMut(usize, &Mat3)) {
        self.0.add_hessian(x, add);
        self.1.add_hessian(x, add);
    }
    fn add_edge_hessian(&self, x: &[f64], add: &mut dyn FnMut(usize, &Mat3)) {
        self.0.add_edge_hessian(x, add);
        self.1.add_edge_hessian(x, add);
    }
}
