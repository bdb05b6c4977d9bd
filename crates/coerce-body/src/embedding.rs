//! The cloth embedding of Sec. 2 (Fig. 1d–e): every cloth vertex is bound, in the neutral pose,
//! to its nearest body triangle (parent triangle and barycentric coordinates), so that
//! `r̃_i(θ) = Σ_k β_ik B_k(θ)` follows the skinned body in any pose.
//!
//! Each vertex also gets a local frame `(t₁, t₂, n)` that rotates with the body: `n` is the
//! barycentric blend of the posed body's vertex normals; `t₁` is a rest tangent (the world up
//! direction projected onto the tangent plane, or x where that is degenerate) stored in the
//! parent triangle's edge basis, re-expressed with the posed edges and orthogonalized. Both
//! are linear in the posed body, so a rigid motion of the body moves `r̃` and the frames
//! exactly. A displacement `d = r − r̃` converts to `(Δu, Δv, Δn) = (t₁·d, t₂·d, n·d)`.

use crate::{BodyError, Result};
use coerce_mesh::mesh::vertex_normals;
use coerce_mesh::vec3;
use glam::{DMat3, DVec3};

/// Parent triangle and barycentric coordinates of every cloth vertex.
#[derive(Clone, Debug, PartialEq)]
pub struct Embedding {
    /// Body triangle of every cloth vertex.
    pub parent: Vec<usize>,
    /// Barycentric coordinates in the parent triangle.
    pub bary: Vec<[f64; 3]>,
    /// Rest tangent in the parent's edge basis: `t₁⁰ ≈ α e₁ + β e₂`.
    pub tangent: Vec<[f64; 2]>,
}

/// Closest point on triangle `abc` to `p`, as barycentric coordinates (Ericson 5.1.5).
pub fn closest_on_triangle(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> [f64; 3] {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(ap), ac.dot(ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return [1.0, 0.0, 0.0];
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(bp), ac.dot(bp));
    if d3 >= 0.0 && d4 <= d3 {
        return [0.0, 1.0, 0.0];
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return [1.0 - v, v, 0.0];
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(cp), ac.dot(cp));
    if d6 >= 0.0 && d5 <= d6 {
        return [0.0, 0.0, 1.0];
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return [1.0 - w, 0.0, w];
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return [0.0, 1.0 - w, w];
    }
    let denom = 1.0 / (va + vb + vc);
    let (v, w) = (vb * denom, vc * denom);
    [1.0 - v - w, v, w]
}

/// A uniform grid over triangles, for nearest-triangle queries.
struct TriGrid {
    lo: DVec3,
    cell: f64,
    dims: [usize; 3],
    cells: Vec<Vec<usize>>,
}

impl TriGrid {
    fn new(x: &[f64], faces: &[[usize; 3]], cell: f64) -> TriGrid {
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for i in 0..x.len() / 3 {
            lo = lo.min(vec3(x, i));
            hi = hi.max(vec3(x, i));
        }
        let dims = (((hi - lo) / cell).floor().as_uvec3() + glam::UVec3::ONE)
            .to_array()
            .map(|v| v as usize);
        let mut cells = vec![Vec::new(); dims[0] * dims[1] * dims[2]];
        for (f, t) in faces.iter().enumerate() {
            let (a, b, c) = (vec3(x, t[0]), vec3(x, t[1]), vec3(x, t[2]));
            // zero-area triangles carry no frame; their neighbours cover the same surface
            if (b - a).cross(c - a).length() <= 1e-14 * (b - a).length_squared().max(1e-300) {
                continue;
            }
            let (l, h) = (a.min(b).min(c), a.max(b).max(c));
            let il = ((l - lo) / cell).floor().as_uvec3();
            let ih = ((h - lo) / cell).floor().as_uvec3();
            for k in il.z..=ih.z {
                for j in il.y..=ih.y {
                    for i in il.x..=ih.x {
                        cells[i as usize + dims[0] * (j as usize + dims[1] * k as usize)].push(f);
                    }
                }
            }
        }
        TriGrid {
            lo,
            cell,
            dims,
            cells,
        }
    }

    fn nearest(&self, x: &[f64], faces: &[[usize; 3]], p: DVec3) -> (usize, [f64; 3]) {
        let c = ((p - self.lo) / self.cell).floor();
        let ci = [c.x as i64, c.y as i64, c.z as i64];
        let mut best = (f64::INFINITY, 0usize, [1.0, 0.0, 0.0]);
        let maxr = self.dims.iter().copied().max().unwrap() as i64 + 1;
        let mut r = 1i64;
        loop {
            for k in ci[2] - r..=ci[2] + r {
                for j in ci[1] - r..=ci[1] + r {
                    for i in ci[0] - r..=ci[0] + r {
                        if i < 0
                            || j < 0
                            || k < 0
                            || i >= self.dims[0] as i64
                            || j >= self.dims[1] as i64
                            || k >= self.dims[2] as i64
                        {
                            continue;
                        }
                        for &f in &self.cells
                            [i as usize + self.dims[0] * (j as usize + self.dims[1] * k as usize)]
                        {
                            let t = faces[f];
                            let (a, b, cc) = (vec3(x, t[0]), vec3(x, t[1]), vec3(x, t[2]));
                            let w = closest_on_triangle(p, a, b, cc);
                            let q = w[0] * a + w[1] * b + w[2] * cc;
                            let d = (p - q).length_squared();
                            if d < best.0 {
                                best = (d, f, w);
                            }
                        }
                    }
                }
            }
            // every triangle within distance (r − 1)·cell of p has been seen
            if best.0.sqrt() <= (r - 1) as f64 * self.cell || r > maxr {
                return (best.1, best.2);
            }
            r += 1;
        }
    }
}

impl Embedding {
    /// Binds every cloth vertex of `cloth` (flat) to its nearest non-degenerate triangle of the
    /// body mesh `(body, faces)`, both in the neutral pose.
    pub fn bind(body: &[f64], faces: &[[usize; 3]], cloth: &[f64]) -> Result<Self> {
        if !body.len().is_multiple_of(3) || !cloth.len().is_multiple_of(3) || faces.is_empty() {
            return Err(BodyError::Size(
                "body or cloth positions not a multiple of 3, or no faces".into(),
            ));
        }
        coerce_mesh::mesh::check_finite(cloth)?;
        let grid = TriGrid::new(body, faces, 0.03);
        let normals = vertex_normals(body, faces);
        let mut e = Embedding {
            parent: Vec::new(),
            bary: Vec::new(),
            tangent: Vec::new(),
        };
        for i in 0..cloth.len() / 3 {
            let (f, w) = grid.nearest(body, faces, vec3(cloth, i));
            let t = faces[f];
            let n = (w[0] * normals[t[0]] + w[1] * normals[t[1]] + w[2] * normals[t[2]])
                .normalize_or_zero();
            let up = if n.cross(DVec3::Y).length() > 0.3 {
                DVec3::Y
            } else {
                DVec3::X
            };
            let t0 = (up - up.dot(n) * n).normalize_or_zero();
            let (a, b, c) = (vec3(body, t[0]), vec3(body, t[1]), vec3(body, t[2]));
            let (e1, e2) = (b - a, c - a);
            // least squares t0 ≈ α e1 + β e2
            let (g11, g12, g22) = (e1.dot(e1), e1.dot(e2), e2.dot(e2));
            let (r1, r2) = (e1.dot(t0), e2.dot(t0));
            let det = g11 * g22 - g12 * g12;
            let (al, be) = ((r1 * g22 - r2 * g12) / det, (g11 * r2 - g12 * r1) / det);
            e.parent.push(f);
            e.bary.push(w);
            e.tangent.push([al, be]);
        }
        Ok(e)
    }

    /// Number of embedded vertices.
    pub fn len(&self) -> usize {
        self.parent.len()
    }
    /// True when nothing is embedded.
    pub fn is_empty(&self) -> bool {
        self.parent.is_empty()
    }

    /// The embedded positions r̃ for posed body vertices `body` (flat).
    pub fn positions(&self, body: &[f64], faces: &[[usize; 3]]) -> Vec<f64> {
        let mut out = Vec::with_capacity(3 * self.len());
        for (f, w) in self.parent.iter().zip(&self.bary) {
            let t = faces[*f];
            let p = w[0] * vec3(body, t[0]) + w[1] * vec3(body, t[1]) + w[2] * vec3(body, t[2]);
            out.extend_from_slice(&[p.x, p.y, p.z]);
        }
        out
    }

    /// Local frames (columns t₁, t₂, n) for posed body vertices `body`.
    pub fn frames(&self, body: &[f64], faces: &[[usize; 3]]) -> Vec<DMat3> {
        let normals = vertex_normals(body, faces);
        self.parent
            .iter()
            .zip(&self.bary)
            .zip(&self.tangent)
            .map(|((f, w), tg)| {
                let t = faces[*f];
                let n = (w[0] * normals[t[0]] + w[1] * normals[t[1]] + w[2] * normals[t[2]])
                    .normalize_or_zero();
                let (a, b, c) = (vec3(body, t[0]), vec3(body, t[1]), vec3(body, t[2]));
                let t0 = tg[0] * (b - a) + tg[1] * (c - a);
                let t1 = (t0 - t0.dot(n) * n).normalize_or_zero();
                DMat3::from_cols(t1, n.cross(t1), n)
            })
            .collect()
    }

    /// Frames as 9 values each, row-major (`m[3r + c]` is row `r` of column `c`), the layout
    /// of the data set's `frames.npy`.
    pub fn frames_row_major(frames: &[DMat3]) -> Vec<f64> {
        frames
            .iter()
            .flat_map(|f| f.transpose().to_cols_array())
            .collect()
    }

    /// World displacements `d` (flat) → local `(Δu, Δv, Δn)` (flat).
    pub fn to_local(frames: &[DMat3], d: &[f64]) -> Vec<f64> {
        frames
            .iter()
            .enumerate()
            .flat_map(|(i, m)| (m.transpose() * vec3(d, i)).to_array())
            .collect()
    }

    /// Local `(Δu, Δv, Δn)` → world displacements.
    pub fn to_world(frames: &[DMat3], l: &[f64]) -> Vec<f64> {
        frames
            .iter()
            .enumerate()
            .flat_map(|(i, m)| (*m * vec3(l, i)).to_array())
            .collect()
    }
}
