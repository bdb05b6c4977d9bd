//! The energy restricted to the line of one Newton step, `φ(α) = E(x + α d)`, evaluated in
//! O(1) per length spring and O(1) for everything else.
//!
//! Along the line, a length spring's vector is `u + α v` (`u = x_i − x_j`, `v = d_i − d_j`),
//! so its squared length is the quadratic `uu + 2α uv + α² vv`: three numbers per spring,
//! stored contiguously, replace two random reads of `x` and `d` per evaluation. The axial
//! springs' separations and the zero-length springs' offsets are linear in α, so their
//! energies sum to one quadratic in α for the whole mesh. A backtracking line search that
//! halves α ten times, or an extrapolation that doubles it, then costs about one energy
//! evaluation to set up and a fifth of one per trial.

use super::super::QuasistaticLayer;
use super::Problem;

/// `φ(α) = E(x + α d)` for one `x` and `d`.
pub(crate) struct LineEnergy {
    /// Per length spring (edges, then bending springs): `(uu, uv, vv)`.
    quad: Vec<[f64; 3]>,
    /// Per length spring: stiffness and rest length.
    spring: Vec<[f64; 2]>,
    /// Axial and zero-length energies: `c0 + c1 α + c2 α²`.
    poly: [f64; 3],
}

impl LineEnergy {
    /// `φ(α)`.
    pub(crate) fn at(&self, alpha: f64) -> f64 {
        let mut e = 0.0;
        for (q, &[k, rest]) in self.quad.iter().zip(&self.spring) {
            let l2 = (q[0] + alpha * (2.0 * q[1] + alpha * q[2])).max(0.0);
            let dl = l2.sqrt() - rest;
            e += 0.5 * k * dl * dl;
        }
        let [c0, c1, c2] = self.poly;
        e + c0 + alpha * (c1 + alpha * c2)
    }
}

impl QuasistaticLayer {
    /// The restriction of E to `x + α d`, or `None` where an external potential (the
    /// simulator's) is part of E: it is evaluated directly then.
    pub(crate) fn line_energy(&self, pb: &Problem, x: &[f64], d: &[f64]) -> Option<LineEnergy> {
        if pb.ext.is_some() {
            return None;
        }
        let m = &self.model;
        let springs = m.edges.iter().chain(&m.bends);
        let n_springs = m.edges.len() + m.bends.len();
        let mut quad = Vec::with_capacity(n_springs);
        let mut spring = Vec::with_capacity(n_springs);
        for s in springs {
            let (mut uu, mut uv, mut vv) = (0.0, 0.0, 0.0);
            for a in 0..3 {
                let u = x[3 * s.i + a] - x[3 * s.j + a];
                let v = d[3 * s.i + a] - d[3 * s.j + a];
                uu += u * u;
                uv += u * v;
                vv += v * v;
            }
            quad.push([uu, uv, vv]);
            spring.push([s.k, s.rest]);
        }
        let mut poly = [0.0; 3];
        let mut add = |k: f64, s0: [f64; 3], s1: [f64; 3]| {
            // ½ k ‖s0 + α s1‖²
            let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
            poly[0] += 0.5 * k * dot(s0, s0);
            poly[1] += k * dot(s0, s1);
            poly[2] += 0.5 * k * dot(s1, s1);
        };
        for s in &m.axials {
            let (mut s0, mut s1) = ([0.0; 3], [0.0; 3]);
            for q in 0..4 {
                for a in 0..3 {
                    s0[a] += s.w[q] * x[3 * s.v[q] + a];
                    s1[a] += s.w[q] * d[3 * s.v[q] + a];
                }
            }
            add(s.k, s0, s1);
        }
        for i in 0..m.n {
            let s0 = [0, 1, 2].map(|a| x[3 * i + a] - pb.r_hat[3 * i + a]);
            let s1 = [0, 1, 2].map(|a| d[3 * i + a]);
            add(pb.mu[i] * self.masses[i], s0, s1);
        }
        Some(LineEnergy { quad, spring, poly })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bench::{grid_sheet, smooth_displacement};
    use crate::QuasistaticParams;

    /// φ(α) is E(x + α d) evaluated directly, at the line's origin, inside the step, at the
    /// full step and at an extrapolated one, for a stretched and buckled sheet with zero-length
    /// springs to another shape.
    #[test]
    fn energy_along_the_line_matches_the_energy_at_the_moved_positions() {
        let (x0, f) = grid_sheet(9, 7, 0.05);
        let layer =
            QuasistaticLayer::from_rest_mesh(&x0, &f, 0.15, QuasistaticParams::default()).unwrap();
        let x = smooth_displacement(&x0, 0.4, 0.3, 1);
        let r_hat = smooth_displacement(&x0, 0.4, 0.2, 2);
        let d: Vec<f64> = smooth_displacement(&x0, 0.4, 0.2, 3)
            .iter()
            .zip(&x0)
            .map(|(a, b)| a - b)
            .collect();
        let mu: Vec<f64> = (0..x.len() / 3).map(|i| 0.1 + 0.01 * i as f64).collect();
        let pb = Problem {
            r_hat: &r_hat,
            mu: &mu,
            ext: None,
            fscale: 1.0,
        };
        let line = layer.line_energy(&pb, &x, &d).unwrap();
        for alpha in [0.0, 1.0 / 512.0, 0.37, 1.0, 4.0] {
            let xa: Vec<f64> = x.iter().zip(&d).map(|(a, b)| a + alpha * b).collect();
            let direct = layer.total_energy(&xa, &r_hat, &mu, None);
            let rel = (line.at(alpha) - direct).abs() / direct;
            println!(
                "α = {alpha}: φ {:.15e}, E {direct:.15e}, relative {rel:.1e}",
                line.at(alpha)
            );
            assert!(rel < 1e-13, "α = {alpha}: {rel:.1e}");
        }
    }
}
