//! The indexed triangle mesh.

use crate::{MeshError, Result};
use glam::DVec3;

/// Reads vertex `i` of a flat position array as a vector.
#[inline]
pub fn vec3(x: &[f64], i: usize) -> DVec3 {
    DVec3::new(x[3 * i], x[3 * i + 1], x[3 * i + 2])
}

/// An indexed triangle mesh with flat positions (`3n` numbers, metres).
#[derive(Clone, Debug, PartialEq)]
pub struct TriMesh {
    /// Vertex positions, `x0, y0, z0, x1, …`.
    pub positions: Vec<f64>,
    /// Triangles as vertex indices, counter-clockwise seen from the outside.
    pub faces: Vec<[usize; 3]>,
}

impl TriMesh {
    /// Builds a mesh and checks it: non-empty, finite, indices in range, no face repeating a vertex.
    pub fn new(positions: Vec<f64>, faces: Vec<[usize; 3]>) -> Result<Self> {
        let m = TriMesh { positions, faces };
        m.check()?;
        Ok(m)
    }

    /// Number of vertices.
    pub fn n_vertices(&self) -> usize {
        self.positions.len() / 3
    }

    /// Position of vertex `i`.
    pub fn vertex(&self, i: usize) -> DVec3 {
        vec3(&self.positions, i)
    }

    /// Checks the invariants that [`TriMesh::new`] promises.
    pub fn check(&self) -> Result<()> {
        if !self.positions.len().is_multiple_of(3) {
            return Err(MeshError::Size(format!(
                "{} position numbers is not a multiple of 3",
                self.positions.len()
            )));
        }
        let n = self.n_vertices();
        if n == 0 || self.faces.is_empty() {
            return Err(MeshError::Empty(format!(
                "{n} vertices, {} faces",
                self.faces.len()
            )));
        }
        check_finite(&self.positions)?;
        for (f, tri) in self.faces.iter().enumerate() {
            for &v in tri {
                if v >= n {
                    return Err(MeshError::BadIndex {
                        face: f,
                        index: v,
                        n,
                    });
                }
            }
            if tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] {
                return Err(MeshError::Degenerate(format!(
                    "face {f} repeats a vertex: {tri:?}"
                )));
            }
        }
        Ok(())
    }

    /// Area of face `f` in the current positions.
    pub fn face_area(&self, f: usize) -> f64 {
        triangle_area(&self.positions, self.faces[f])
    }

    /// Total surface area.
    pub fn area(&self) -> f64 {
        (0..self.faces.len()).map(|f| self.face_area(f)).sum()
    }

    /// Per-vertex normals, area-weighted averages of the adjacent face normals.
    pub fn vertex_normals(&self) -> Vec<DVec3> {
        vertex_normals(&self.positions, &self.faces)
    }
}

/// Area of a triangle given flat positions.
pub fn triangle_area(x: &[f64], t: [usize; 3]) -> f64 {
    let (a, b, c) = (vec3(x, t[0]), vec3(x, t[1]), vec3(x, t[2]));
    0.5 * (b - a).cross(c - a).length()
}

/// Area-weighted vertex normals for flat positions `x` (zero vectors stay zero).
pub fn vertex_normals(x: &[f64], faces: &[[usize; 3]]) -> Vec<DVec3> {
    let mut n = vec![DVec3::ZERO; x.len() / 3];
    for t in faces {
        let (a, b, c) = (vec3(x, t[0]), vec3(x, t[1]), vec3(x, t[2]));
        let fnorm = (b - a).cross(c - a);
        for &v in t {
            n[v] += fnorm;
        }
    }
    for v in &mut n {
        *v = v.normalize_or_zero();
    }
    n
}

/// Errors with the vertex index of the first NaN or infinite coordinate.
pub fn check_finite(x: &[f64]) -> Result<()> {
    match x.iter().position(|v| !v.is_finite()) {
        Some(k) => Err(MeshError::NonFinite(k / 3)),
        None => Ok(()),
    }
}

/// The largest coordinate magnitude (m) accepted in a mesh: beyond it lengths and areas lose
/// every digit (or overflow), and a mesh is taken for one in the wrong units or corrupt.
pub const MAX_COORDINATE: f64 = 1e6;

/// An error naming the first vertex with a coordinate beyond ±[`MAX_COORDINATE`].
pub fn check_magnitude(x: &[f64]) -> Result<()> {
    match x.iter().position(|v| v.abs() > MAX_COORDINATE) {
        Some(k) => Err(MeshError::Degenerate(format!(
            "vertex {} has coordinate {}, beyond ±{MAX_COORDINATE:e} m (meshes are in metres)",
            k / 3,
            x[k]
        ))),
        None => Ok(()),
    }
}

/// Length ratios `‖x_i − x_j‖ / L_e` of every edge `e = (i, j)` of flat positions `x` against
/// reference lengths `lengths` (rest lengths for stretch, `(1 + ε)` rest for the inextensibility
/// bound).
pub fn edge_ratios(x: &[f64], edges: &[[usize; 2]], lengths: &[f64]) -> Vec<f64> {
    edges
        .iter()
        .zip(lengths)
        .map(|(&[i, j], l)| (vec3(x, i) - vec3(x, j)).length() / l)
        .collect()
}
