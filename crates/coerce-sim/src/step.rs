//! One time step of the cloth simulator.

use crate::contact::{BodyContact, Sdf};
use crate::{Result, SimError};
use coerce_mesh::{RestState, Topology};
use coerce_physics::quasistatic::{Material, Stiffness};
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
    /// Gauss–Seidel sweeps of the strain limiter.
    pub strain_sweeps: usize,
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
}

impl Default for SimParams {
    fn default() -> Self {
        SimParams {
            dt: 1.0 / 100.0,
            gravity: DVec3::new(0.0, -9.81, 0.0),
            eps: 0.1,
            strain_sweeps: 100,
            thickness: 0.003,
            contact_stiffness: 1e6,
            friction: 0.3,
            damping: 0.5,
            material: Material {
                edge: Stiffness::PerUnitMass(2e4),
                bend: Stiffness::PerUnitMass(20.0),
                axial: Stiffness::PerUnitMass(20.0),
            },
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
}

/// A cloth mesh ready to simulate.
pub struct ClothSim {
    layer: QuasistaticLayer,
    edges: Vec<[usize; 2]>,
    rest_lengths: Vec<f64>,
    masses: Vec<f64>,
    /// Parameters.
    pub params: SimParams,
}

impl ClothSim {
    /// Builds the simulator for a mesh with the given rest state and lumped masses.
    pub fn new(
        topo: &Topology,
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
            tolerance: 1e-8,
            max_iterations: 100,
            ..Default::default()
        };
        Ok(ClothSim {
            layer: QuasistaticLayer::new(topo, rest, masses, qp)?,
            edges: topo.edges.clone(),
            rest_lengths: rest.edge_lengths.clone(),
            masses: masses.to_vec(),
            params,
        })
    }

    /// Kinetic + spring + gravitational energy of a state (the conserved quantity of the
    /// undamped continuous system).
    pub fn energy(&self, x: &[f64], v: &[f64]) -> f64 {
        let springs = self.layer.model().energy(x);
        let mut e = springs;
        for (i, m) in self.masses.iter().enumerate() {
            let p = DVec3::new(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
            let w = DVec3::new(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
            e += 0.5 * m * w.length_squared() - m * self.params.gravity.dot(p);
        }
        e
    }

    /// Advances `(x, v)` by one step against the body `sdf` (or no body).
    pub fn step(&self, x: &mut [f64], v: &mut [f64], sdf: Option<&dyn Sdf>) -> Result<StepStats> {
        let p = &self.params;
        let (dt, n) = (p.dt, self.masses.len());
        let keep = (1.0 - p.damping * dt).max(0.0);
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
        let contact = BodyContact {
            sdf: body,
            thickness: p.thickness,
            k: self
                .masses
                .iter()
                .map(|m| p.contact_stiffness * m)
                .collect(),
        };
        let (mut xn, qs) =
            self.layer
                .minimize_with(&target, &Mu::Global(1.0 / (dt * dt)), &pred, &contact)?;
        let mut st = StepStats {
            newton_iterations: qs.newton_iterations,
            ..Default::default()
        };
        // strain limiting and the contact projection pull against each other: alternate them
        let mut normals = vec![None; n];
        for _ in 0..4 {
            let c = self.limit_strain(&mut xn);
            st.strain_corrections += c;
            if sdf.is_some() {
                normals = contact.project(&mut xn);
            }
            if c == 0 {
                break;
            }
        }
        for i in 0..n {
            let xi = DVec3::new(xn[3 * i], xn[3 * i + 1], xn[3 * i + 2]);
            let mut vi = (xi - DVec3::new(x[3 * i], x[3 * i + 1], x[3 * i + 2])) / dt;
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
            st.max_speed = st.max_speed.max(vi.length());
            if let Some(s) = sdf {
                st.max_penetration = st.max_penetration.max(-s.eval(xi).0);
            }
        }
        x.copy_from_slice(&xn);
        st.max_stretch = coerce_mesh::edge_ratios(x, &self.edges, &self.rest_lengths)
            .into_iter()
            .fold(f64::NEG_INFINITY, f64::max)
            - 1.0;
        Ok(st)
    }

    /// Gauss–Seidel strain limiting: every edge longer than `(1 + ε) l_rest` is shortened to
    /// the limit, the correction split by inverse mass. Returns the number of corrections.
    fn limit_strain(&self, x: &mut [f64]) -> usize {
        let lim = 1.0 + self.params.eps;
        let mut count = 0;
        for _ in 0..self.params.strain_sweeps {
            let mut any = false;
            for (&[i, j], l0) in self.edges.iter().zip(&self.rest_lengths) {
                let d = [
                    x[3 * i] - x[3 * j],
                    x[3 * i + 1] - x[3 * j + 1],
                    x[3 * i + 2] - x[3 * j + 2],
                ];
                let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                let lmax = lim * l0;
                if l > lmax * (1.0 + 1e-9) {
                    let (wi, wj) = (1.0 / self.masses[i], 1.0 / self.masses[j]);
                    let c = (l - lmax) / l / (wi + wj);
                    for a in 0..3 {
                        x[3 * i + a] -= wi * c * d[a];
                        x[3 * j + a] += wj * c * d[a];
                    }
                    count += 1;
                    any = true;
                }
            }
            if !any {
                break;
            }
        }
        count
    }
}
