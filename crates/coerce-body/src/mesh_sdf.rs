//! The exact signed distance to a closed triangle mesh (the level set of the posed body that
//! the paper's contact uses, Sec. 2): the distance to the nearest point of the surface, found
//! through parry3d's bounding-volume hierarchy, with its sign from the angle-weighted
//! pseudo-normal of the nearest feature (Bærentzen & Aanæs 2005), which is exact for points
//! near a closed, consistently oriented mesh even where the skinned surface folds.
//!
//! The gradient is `∇φ = sign · (p − q)/‖p − q‖` (`q` the nearest point), the outward unit
//! direction; on the surface itself it is the nearest triangle's normal.

use crate::{BodyError, Result};
use glam::DVec3;
use parry3d_f64::query::PointQueryWithLocation;
use parry3d_f64::shape::{TriMesh, TriMeshFlags};

/// A signed-distance query structure over one posed mesh.
pub struct MeshSdf {
    mesh: TriMesh,
}

fn to_p(v: DVec3) -> parry3d_f64::math::Vector {
    parry3d_f64::math::Vector::new(v.x, v.y, v.z)
}

fn from_p(v: parry3d_f64::math::Vector) -> DVec3 {
    DVec3::new(v.x, v.y, v.z)
}

impl MeshSdf {
    /// Builds the hierarchy over `vertices` (flat) and outward-oriented `faces`.
    pub fn new(vertices: &[f64], faces: &[[usize; 3]]) -> Result<MeshSdf> {
        let n = vertices.len() / 3;
        if !vertices.len().is_multiple_of(3) || n == 0 || faces.is_empty() {
            return Err(BodyError::Size(format!(
                "a mesh SDF needs vertices and faces ({} coordinates, {} faces)",
                vertices.len(),
                faces.len()
            )));
        }
        if let Some(k) = vertices.iter().position(|v| !v.is_finite()) {
            return Err(BodyError::Build(format!(
                "body vertex {} has a non-finite coordinate",
                k / 3
            )));
        }
        let pts = vertices
            .chunks_exact(3)
            .map(|c| to_p(DVec3::new(c[0], c[1], c[2])))
            .collect();
        let mut idx = Vec::with_capacity(faces.len());
        for (f, t) in faces.iter().enumerate() {
            if t.iter().any(|&i| i >= n) {
                return Err(BodyError::Size(format!(
                    "body face {f} references a vertex beyond {n}"
                )));
            }
            idx.push([t[0] as u32, t[1] as u32, t[2] as u32]);
        }
        let mesh = TriMesh::with_flags(pts, idx, TriMeshFlags::ORIENTED)
            .map_err(|e| BodyError::Build(format!("body mesh: {e:?}")))?;
        Ok(MeshSdf { mesh })
    }

    /// Signed distance (negative inside) and its gradient at `p`.
    pub fn eval(&self, p: DVec3) -> (f64, DVec3) {
        let (proj, (tri, _)) = self
            .mesh
            .project_local_point_and_get_location(to_p(p), false);
        let q = from_p(proj.point);
        let d = p - q;
        let len = d.length();
        let sign = if proj.is_inside { -1.0 } else { 1.0 };
        if !len.is_finite() {
            return (f64::NAN, DVec3::ZERO);
        }
        if len > 1e-12 {
            return (sign * len, sign * d / len);
        }
        let t = self.mesh.triangle(tri);
        let nrm = from_p((t.b - t.a).cross(t.c - t.a)).normalize_or_zero();
        (0.0, nrm)
    }
}
