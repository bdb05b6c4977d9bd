//! Strain limiting (Provot 1995; Bridson et al. 2002): no edge longer than `(1 + ε)` its rest
//! length.
//!
//! Two parts work together. Inside the implicit solve, [`StrainPenalty`] adds a stiff
//! one-sided spring `½ k_s (l − l_s)²` to every edge longer than `l_s = (1 + s ε) l̄`
//! (`s < 1`, so the penalty starts just below the limit): the equilibrium then already
//! respects the limit nearly everywhere, and the solve stays one smooth minimization with
//! nothing fighting it afterwards. At the end of a sample, [`limit_strain`] (Gauss–Seidel
//! projection of the remaining long edges, split by inverse mass, never into the body) makes
//! the limit exact.

use coerce_physics::linalg::Mat3;
use coerce_physics::quasistatic::ExternalPotential;
use coerce_physics::springs::Curvature;
use coerce_physics::springs::LengthSpring;
use glam::DVec3;

/// The one-sided penalty on edges longer than `(1 + s ε)` their rest length.
pub struct StrainPenalty {
    /// One spring per edge, rest length `(1 + s ε) l̄`.
    springs: Vec<LengthSpring>,
}

impl StrainPenalty {
    /// Penalty with stiffness `k[e]` on edge `e`, starting at `onset` × the limit `ε`.
    pub fn new(edges: &[[usize; 2]], rest: &[f64], k: &[f64], eps: f64, onset: f64) -> Self {
        StrainPenalty {
            springs: edges
                .iter()
                .zip(rest)
                .zip(k)
                .map(|((&[i, j], &l), &k)| LengthSpring {
                    i,
                    j,
                    rest: (1.0 + onset * eps) * l,
                    k,
                })
                .collect(),
        }
    }
}

impl ExternalPotential for StrainPenalty {
    fn energy(&self, x: &[f64]) -> f64 {
        self.springs
            .iter()
            .filter(|s| s.geometry(x).1 > s.rest)
            .map(|s| s.energy(x))
            .sum()
    }
    fn add_gradient(&self, x: &[f64], g: &mut [f64]) {
        for s in &self.springs {
            if s.geometry(x).1 > s.rest {
                s.add_gradient(x, g);
            }
        }
    }
    fn add_hessian(&self, _x: &[f64], _add: &mut dyn FnMut(usize, &Mat3)) {}
    fn add_edge_hessian(&self, x: &[f64], add: &mut dyn FnMut(usize, &Mat3)) {
        for (e, s) in self.springs.iter().enumerate() {
            if s.geometry(x).1 > s.rest {
                add(e, &s.hessian_block(x, Curvature::DefinitenessFix));
            }
        }
    }
}

/// Gauss–Seidel strain limiting: every edge longer than `(1 + ε) l̄` is shortened to the
/// limit, the correction split by inverse mass; a vertex with a contact normal is not moved
/// into the body. Returns the number of corrections.
pub fn limit_strain(
    x: &mut [f64],
    edges: &[[usize; 2]],
    rest: &[f64],
    masses: &[f64],
    eps: f64,
    sweeps: usize,
    normals: &[Option<DVec3>],
) -> usize {
    let lim = 1.0 + eps;
    let mut count = 0;
    for _ in 0..sweeps {
        let mut any = false;
        for (&[i, j], l0) in edges.iter().zip(rest) {
            let d = DVec3::new(
                x[3 * i] - x[3 * j],
                x[3 * i + 1] - x[3 * j + 1],
                x[3 * i + 2] - x[3 * j + 2],
            );
            let l = d.length();
            let lmax = lim * l0;
            if l > lmax * (1.0 + 1e-9) {
                let (wi, wj) = (1.0 / masses[i], 1.0 / masses[j]);
                let c = (l - lmax) / l / (wi + wj);
                let mut di = -wi * c * d;
                let mut dj = wj * c * d;
                for (k, dk) in [(i, &mut di), (j, &mut dj)] {
                    if let Some(nrm) = normals[k] {
                        let into = dk.dot(nrm);
                        if into < 0.0 {
                            *dk -= into * nrm;
                        }
                    }
                }
                for a in 0..3 {
                    x[3 * i + a] += di[a];
                    x[3 * j + a] += dj[a];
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
