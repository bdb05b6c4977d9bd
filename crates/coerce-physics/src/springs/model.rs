//! The full spring model of a mesh and its assembled energy, gradient and Hessian.

use super::{AxialSpring, Curvature, LengthSpring};
use crate::linalg::BlockPattern;
use crate::{PhysicsError, Result};
use coerce_mesh::{RestState, Topology};
use std::collections::HashMap;

/// How the stiffness of one kind of spring is set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stiffness {
    /// The same constant `k` for every spring of the kind (used exactly as given).
    Uniform(f64),
    /// `k = s · m̄`, with `m̄` the mean lumped mass of the spring's vertices and `s` a stiffness
    /// per unit mass (s⁻²), directly comparable with μ of the zero-length springs
    /// (`k^z_i = μ_i m_i`). This keeps the balance between material and zero-length springs
    /// independent of the mesh resolution and of the areal density.
    PerUnitMass(f64),
}

/// Stiffnesses of the three spring kinds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Edge springs (in-plane stretching and compression).
    pub edge: Stiffness,
    /// Bending springs across every interior edge.
    pub bend: Stiffness,
    /// Axial bending springs.
    pub axial: Stiffness,
}

impl Default for Material {
    /// `10 s⁻²` per unit mass for edges, `1 s⁻²` for bending and axial springs: with these, the
    /// paper's μ = 1, 0.1 and 0.01 range from prediction-dominated to material-dominated.
    fn default() -> Self {
        Material {
            edge: Stiffness::PerUnitMass(10.0),
            bend: Stiffness::PerUnitMass(1.0),
            axial: Stiffness::PerUnitMass(1.0),
        }
    }
}

impl Stiffness {
    fn value(&self, masses: &[f64], verts: &[usize]) -> f64 {
        match *self {
            Stiffness::Uniform(k) => k,
            Stiffness::PerUnitMass(s) => {
                s * verts.iter().map(|&v| masses[v]).sum::<f64>() / verts.len() as f64
            }
        }
    }
    fn check(&self, what: &str) -> Result<()> {
        let v = match *self {
            Stiffness::Uniform(k) | Stiffness::PerUnitMass(k) => k,
        };
        if !(v >= 0.0 && v.is_finite()) {
            return Err(PhysicsError::Param(format!(
                "{what} stiffness {v} must be finite and ≥ 0"
            )));
        }
        Ok(())
    }
}

/// The energy split into the terms the paper reports (Table 4, Fig. 9).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct EnergyTerms {
    /// Edge springs longer than rest.
    pub stretching: f64,
    /// Edge springs shorter than rest.
    pub compression: f64,
    /// Bending springs.
    pub bending: f64,
    /// Axial bending springs.
    pub axial: f64,
    /// Zero-length springs to the prediction (0 when not part of the model).
    pub zero_length: f64,
}

impl EnergyTerms {
    /// Sum of all terms.
    pub fn total(&self) -> f64 {
        self.stretching + self.compression + self.bending + self.axial + self.zero_length
    }
}

/// All springs of a mesh, with the 3×3-block pattern of their Hessian.
#[derive(Clone, Debug)]
pub struct SpringModel {
    /// Number of vertices.
    pub n: usize,
    /// Edge springs, one per mesh edge (in [`Topology::edges`] order).
    pub edges: Vec<LengthSpring>,
    /// Bending springs, one per hinge.
    pub bends: Vec<LengthSpring>,
    /// Axial bending springs, one per hinge.
    pub axials: Vec<AxialSpring>,
    /// Hessian pattern: pairs are the mesh edges followed by the bending pairs.
    pub pattern: BlockPattern,
    edge_pair: Vec<usize>,
    bend_pair: Vec<usize>,
    /// For every axial spring, the pattern pair of each of its 6 vertex pairs
    /// (01, 02, 03, 12, 13, 23).
    axial_pairs: Vec<[usize; 6]>,
}

const QPAIRS: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];

impl SpringModel {
    /// Builds the springs of a mesh from its rest state, lumped masses and material.
    pub fn new(topo: &Topology, rest: &RestState, masses: &[f64], mat: &Material) -> Result<Self> {
        mat.edge.check("edge")?;
        mat.bend.check("bending")?;
        mat.axial.check("axial")?;
        crate::error::check_input("masses", masses, topo.n_vertices)?;
        let mut pairs: Vec<[usize; 2]> = topo.edges.clone();
        let mut index: HashMap<[usize; 2], usize> = topo
            .edges
            .iter()
            .enumerate()
            .map(|(k, e)| (*e, k))
            .collect();
        let mut bend_pair = Vec::with_capacity(topo.hinges.len());
        for h in &topo.hinges {
            let key = [h.cd[0].min(h.cd[1]), h.cd[0].max(h.cd[1])];
            let p = *index.entry(key).or_insert_with(|| {
                pairs.push(key);
                pairs.len() - 1
            });
            bend_pair.push(p);
        }
        let edges: Vec<LengthSpring> = topo
            .edges
            .iter()
            .zip(&rest.edge_lengths)
            .map(|(&[i, j], &l)| LengthSpring {
                i,
                j,
                rest: l,
                k: mat.edge.value(masses, &[i, j]),
            })
            .collect();
        let bends: Vec<LengthSpring> = topo
            .hinges
            .iter()
            .zip(&rest.hinge_lengths)
            .map(|(h, &l)| LengthSpring {
                i: h.cd[0],
                j: h.cd[1],
                rest: l,
                k: mat.bend.value(masses, &h.cd),
            })
            .collect();
        let axials: Vec<AxialSpring> = topo
            .hinges
            .iter()
            .zip(&rest.hinge_uv)
            .map(|(h, &uv)| {
                let k = mat
                    .axial
                    .value(masses, &[h.ab[0], h.ab[1], h.cd[0], h.cd[1]]);
                AxialSpring::new(h.ab, h.cd, uv, k)
            })
            .collect();
        let axial_pairs = axials
            .iter()
            .map(|s| {
                QPAIRS.map(|(q, r)| {
                    let (a, b) = (s.v[q], s.v[r]);
                    index[&[a.min(b), a.max(b)]]
                })
            })
            .collect();
        let pattern = BlockPattern::new(topo.n_vertices, &pairs);
        Ok(SpringModel {
            n: topo.n_vertices,
            edges,
            bends,
            axials,
            pattern,
            edge_pair: (0..topo.edges.len()).collect(),
            bend_pair,
            axial_pairs,
        })
    }

    /// Material energy by term (no zero-length springs).
    pub fn energy_terms(&self, x: &[f64]) -> EnergyTerms {
        let mut t = EnergyTerms::default();
        for s in &self.edges {
            let l = s.geometry(x).1;
            let e = 0.5 * s.k * (l - s.rest).powi(2);
            if l > s.rest {
                t.stretching += e;
            } else {
                t.compression += e;
            }
        }
        t.bending = self.bends.iter().map(|s| s.energy(x)).sum();
        t.axial = self.axials.iter().map(|s| s.energy(x)).sum();
        t
    }

    /// Total material energy.
    pub fn energy(&self, x: &[f64]) -> f64 {
        self.energy_terms(x).total()
    }

    /// Adds the material gradient to `g`.
    pub fn add_gradient(&self, x: &[f64], g: &mut [f64]) {
        for s in self.edges.iter().chain(&self.bends) {
            s.add_gradient(x, g);
        }
        for s in &self.axials {
            s.add_gradient(x, g);
        }
    }

    /// Adds the material Hessian (lower triangle, in [`SpringModel::pattern`]'s layout) to
    /// `values`; with [`Curvature::DefinitenessFix`], compressed length springs drop their
    /// negative transverse term.
    pub fn add_hessian(&self, x: &[f64], curvature: Curvature, values: &mut [f64]) {
        let p = &self.pattern;
        for (s, &pi) in self.edges.iter().zip(&self.edge_pair) {
            p.add_edge_block(values, pi, &s.hessian_block(x, curvature));
        }
        for (s, &pi) in self.bends.iter().zip(&self.bend_pair) {
            p.add_edge_block(values, pi, &s.hessian_block(x, curvature));
        }
        for (s, pairs) in self.axials.iter().zip(&self.axial_pairs) {
            for q in 0..4 {
                p.add_diag_scalar(values, s.v[q], s.k * s.w[q] * s.w[q]);
            }
            for (t, &(q, r)) in QPAIRS.iter().enumerate() {
                // c·I: symmetric, so the pair's (min, max) storage does not matter; adding only
                // its diagonal gives the same values as adding the whole block (x + 0 = x)
                p.add_pair_scalar(values, pairs[t], s.k * s.w[q] * s.w[r]);
            }
        }
    }
}
