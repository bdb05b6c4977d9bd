//! The rest state: rest lengths of edges and bending edges, rest areas, lumped masses, and the
//! closest-point parameters of the axial bending springs (Sec. 5, Fig. 6).

use crate::mesh::{triangle_area, vec3};
use crate::{MeshError, Result, Topology};
use glam::{DVec2, DVec3};
/// Rest geometry of a mesh, from 3D rest positions or from a flat 2D pattern.
#[derive(Clone, Debug)]
pub struct RestState {
    /// Rest length of every edge of [`Topology::edges`].
    pub edge_lengths: Vec<f64>,
    /// Rest area of every face.
    pub face_areas: Vec<f64>,
    /// Rest length of the bending edge `c–d` of every hinge of [`Topology::hinges`].
    pub hinge_lengths: Vec<f64>,
    /// Axial spring parameters `(u, v)`: the point `(1−u) a + u b` on the shared edge and
    /// `(1−v) c + v d` on the bending edge that are closest in the rest state.
    pub hinge_uv: Vec<[f64; 2]>,
}

impl RestState {
    /// Rest state of the mesh in its 3D rest positions `x` (flat, `3n`).
    pub fn from_positions(topo: &Topology, faces: &[[usize; 3]], x: &[f64]) -> Result<Self> {
        if x.len() != 3 * topo.n_vertices {
            return Err(MeshError::Size(format!(
                "{} rest coordinates for {} vertices",
                x.len(),
                topo.n_vertices
            )));
        }
        crate::mesh::check_finite(x)?;
        crate::mesh::check_magnitude(x)?;
        let edge_lengths = topo
            .edges
            .iter()
            .map(|e| (vec3(x, e[0]) - vec3(x, e[1])).length())
            .collect();
        let face_areas = faces.iter().map(|&t| triangle_area(x, t)).collect();
        let mut hinge_lengths = Vec::with_capacity(topo.hinges.len());
        let mut hinge_uv = Vec::with_capacity(topo.hinges.len());
        for h in &topo.hinges {
            let (a, b) = (vec3(x, h.ab[0]), vec3(x, h.ab[1]));
            let (c, d) = (vec3(x, h.cd[0]), vec3(x, h.cd[1]));
            hinge_lengths.push((c - d).length());
            hinge_uv.push(segment_closest_params(a, b, c, d));
        }
        let rest = RestState {
            edge_lengths,
            face_areas,
            hinge_lengths,
            hinge_uv,
        };
        rest.check()?;
        Ok(rest)
    }

    /// Topology, rest state and lumped masses (`density` × one third of the adjacent rest
    /// triangle areas) of a mesh in its 3D rest positions: everything a physics layer needs
    /// from a rest mesh.
    pub fn from_mesh(
        x: &[f64],
        faces: &[[usize; 3]],
        density: f64,
    ) -> Result<(Topology, RestState, Vec<f64>)> {
        let topo = Topology::new(x.len() / 3, faces)?;
        let rest = RestState::from_positions(&topo, faces, x)?;
        let m = rest.masses(&topo, faces, density);
        Ok((topo, rest, m))
    }

    /// Rest state of a mesh cut from flat patterns: `corner_uv[f][k]` is the 2D pattern position
    /// of corner `k` of face `f` (a seam vertex has one per panel). Every hinge is unfolded flat,
    /// so seams are flat at rest too.
    pub fn from_pattern(
        topo: &Topology,
        faces: &[[usize; 3]],
        corner_uv: &[[[f64; 2]; 3]],
    ) -> Result<Self> {
        if corner_uv.len() != faces.len() {
            return Err(MeshError::Size(format!(
                "{} corner-uv triples for {} faces",
                corner_uv.len(),
                faces.len()
            )));
        }
        let uv_of = |f: usize, v: usize| -> DVec2 {
            let k = faces[f]
                .iter()
                .position(|&w| w == v)
                .expect("vertex in face");
            DVec2::from(corner_uv[f][k])
        };
        let mut edge_lengths = Vec::with_capacity(topo.edges.len());
        for (e, fs) in topo.edges.iter().zip(&topo.edge_faces) {
            let l0 = (uv_of(fs[0], e[0]) - uv_of(fs[0], e[1])).length();
            for &f in &fs[1..] {
                let l = (uv_of(f, e[0]) - uv_of(f, e[1])).length();
                if (l - l0).abs() > 1e-9 * l0.max(1e-12) + 1e-12 {
                    return Err(MeshError::Pattern(format!(
                        "edge {e:?} has length {l0} in face {} but {l} in face {f}: seam lengths differ",
                        fs[0]
                    )));
                }
            }
            edge_lengths.push(l0);
        }
        let face_areas = (0..faces.len())
            .map(|f| {
                let [a, b, c] = corner_uv[f].map(DVec2::from);
                0.5 * (b - a).perp_dot(c - a).abs()
            })
            .collect();
        let mut hinge_lengths = Vec::with_capacity(topo.hinges.len());
        let mut hinge_uv = Vec::with_capacity(topo.hinges.len());
        for h in &topo.hinges {
            // Unfold: a at the origin, b on the +x axis, c above and d below.
            let place = |f: usize, o: usize| -> DVec3 {
                let (a, b, p) = (uv_of(f, h.ab[0]), uv_of(f, h.ab[1]), uv_of(f, o));
                let ex = (b - a).normalize();
                let q = p - a;
                DVec3::new(q.dot(ex), ex.perp_dot(q).abs(), 0.0)
            };
            let l = edge_lengths[h.edge];
            let (a, b) = (DVec3::ZERO, DVec3::new(l, 0.0, 0.0));
            let c = place(h.faces[0], h.cd[0]);
            let mut d = place(h.faces[1], h.cd[1]);
            d.y = -d.y;
            hinge_lengths.push((c - d).length());
            hinge_uv.push(segment_closest_params(a, b, c, d));
        }
        let rest = RestState {
            edge_lengths,
            face_areas,
            hinge_lengths,
            hinge_uv,
        };
        rest.check()?;
        Ok(rest)
    }

    /// Rejects zero-length edges and zero-area faces, which no spring model can use.
    fn check(&self) -> Result<()> {
        let scale = self.edge_lengths.iter().cloned().fold(0.0, f64::max);
        if let Some(e) = self
            .edge_lengths
            .iter()
            .position(|&l| !(l > 1e-12 * scale.max(1e-300)))
        {
            return Err(MeshError::Degenerate(format!(
                "edge {e} has zero rest length"
            )));
        }
        if let Some(f) = self
            .face_areas
            .iter()
            .position(|&a| !(a > 1e-14 * scale * scale.max(1e-300)))
        {
            return Err(MeshError::Degenerate(format!(
                "rest triangle {f} has zero area"
            )));
        }
        Ok(())
    }

    /// Lumped masses: `density` × one third of the adjacent rest triangle areas.
    pub fn masses(&self, topo: &Topology, faces: &[[usize; 3]], density: f64) -> Vec<f64> {
        let mut m = vec![0.0; topo.n_vertices];
        for (t, a) in faces.iter().zip(&self.face_areas) {
            for &v in t {
                m[v] += density * a / 3.0;
            }
        }
        m
    }
}

/// Lumped vertex masses of a mesh in rest positions `x`: `density` × one third of the adjacent
/// triangle areas. Isolated vertices get zero mass.
pub fn lumped_masses(x: &[f64], faces: &[[usize; 3]], density: f64) -> Vec<f64> {
    let mut m = vec![0.0; x.len() / 3];
    for &t in faces {
        let a = triangle_area(x, t);
        for v in t {
            m[v] += density * a / 3.0;
        }
    }
    m
}

/// Parameters `(u, v)` in `[0, 1]²` of the closest points `(1−u) a + u b` and `(1−v) c + v d`
/// of two segments (Ericson, Real-Time Collision Detection, 5.1.9).
pub fn segment_closest_params(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> [f64; 2] {
    let d1 = b - a;
    let d2 = d - c;
    let r = a - c;
    let (aa, ee, f) = (d1.dot(d1), d2.dot(d2), d2.dot(r));
    let eps = 1e-300;
    if aa <= eps && ee <= eps {
        return [0.0, 0.0];
    }
    let (s, t);
    if aa <= eps {
        s = 0.0;
        t = (f / ee).clamp(0.0, 1.0);
    } else {
        let cc = d1.dot(r);
        if ee <= eps {
            t = 0.0;
            s = (-cc / aa).clamp(0.0, 1.0);
        } else {
            let bb = d1.dot(d2);
            let denom = aa * ee - bb * bb;
            let mut s0 = if denom > 1e-14 * aa * ee {
                ((bb * f - cc * ee) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t0 = (bb * s0 + f) / ee;
            if t0 < 0.0 {
                t0 = 0.0;
                s0 = (-cc / aa).clamp(0.0, 1.0);
            } else if t0 > 1.0 {
                t0 = 1.0;
                s0 = ((bb - cc) / aa).clamp(0.0, 1.0);
            }
            s = s0;
            t = t0;
        }
    }
    [s, t]
}
