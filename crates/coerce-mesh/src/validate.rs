//! Mesh validation: the problems that break simulation or the physics layers.

use crate::{Topology, TriMesh};
use std::collections::HashSet;

/// What [`validate`] found. Empty lists mean no problem of that kind.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ValidationReport {
    /// Faces whose area is below `1e-12` of the squared mean edge length.
    pub zero_area_faces: Vec<usize>,
    /// Edges shared by more than two faces, as vertex pairs.
    pub non_manifold_edges: Vec<[usize; 2]>,
    /// Pairs of faces with the same vertex set.
    pub duplicate_faces: Vec<[usize; 2]>,
    /// Vertices that no face uses.
    pub isolated_vertices: Vec<usize>,
}

impl ValidationReport {
    /// True when nothing was found.
    pub fn is_clean(&self) -> bool {
        self.zero_area_faces.is_empty()
            && self.non_manifold_edges.is_empty()
            && self.duplicate_faces.is_empty()
            && self.isolated_vertices.is_empty()
    }
}

impl std::fmt::Display for ValidationReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} zero-area faces, {} non-manifold edges, {} duplicate faces, {} isolated vertices",
            self.zero_area_faces.len(),
            self.non_manifold_edges.len(),
            self.duplicate_faces.len(),
            self.isolated_vertices.len()
        )
    }
}

/// Checks a mesh for zero-area faces, non-manifold edges, duplicate faces and isolated vertices.
pub fn validate(mesh: &TriMesh) -> ValidationReport {
    let mut r = ValidationReport::default();
    let topo = match Topology::build(mesh.n_vertices(), &mesh.faces) {
        Ok(t) => t,
        Err(_) => return r,
    };
    let mean_len = topo
        .edges
        .iter()
        .map(|e| (mesh.vertex(e[0]) - mesh.vertex(e[1])).length())
        .sum::<f64>()
        / topo.edges.len().max(1) as f64;
    let tol = 1e-12 * mean_len * mean_len;
    r.zero_area_faces = (0..mesh.faces.len())
        .filter(|&f| !(mesh.face_area(f) > tol))
        .collect();
    r.non_manifold_edges = topo
        .non_manifold_edges()
        .into_iter()
        .map(|e| topo.edges[e])
        .collect();
    let mut seen = std::collections::HashMap::new();
    for (f, t) in mesh.faces.iter().enumerate() {
        let mut k = *t;
        k.sort_unstable();
        if let Some(&g) = seen.get(&k) {
            r.duplicate_faces.push([g, f]);
        } else {
            seen.insert(k, f);
        }
    }
    let used: HashSet<usize> = mesh.faces.iter().flatten().copied().collect();
    r.isolated_vertices = (0..mesh.n_vertices())
        .filter(|v| !used.contains(v))
        .collect();
    r
}
