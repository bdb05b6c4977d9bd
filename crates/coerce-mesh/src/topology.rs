//! Topology derived from the face list: unique edges, bending pairs (hinges), boundary loops and
//! vertex–face adjacency.

use crate::{MeshError, Result};
use std::collections::HashMap;

/// An interior edge `(a, b)` with the two vertices `c` and `d` opposite to it in its two faces.
///
/// The fictitious edge `c–d` carries the bending spring of the paper's Fig. 6, and the point
/// pair on `a–b` and `c–d` the axial bending spring.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Hinge {
    /// Index into [`Topology::edges`] of the shared edge.
    pub edge: usize,
    /// The shared edge, `a < b`.
    pub ab: [usize; 2],
    /// The opposite vertices: `c` in `faces[0]`, `d` in `faces[1]`.
    pub cd: [usize; 2],
    /// The two faces.
    pub faces: [usize; 2],
}

/// Mesh connectivity, derived once from the faces.
#[derive(Clone, Debug)]
pub struct Topology {
    /// Number of vertices.
    pub n_vertices: usize,
    /// Unique edges, each `[i, j]` with `i < j`, sorted.
    pub edges: Vec<[usize; 2]>,
    /// The faces adjacent to each edge (one for boundary edges, two for interior ones, more for
    /// non-manifold edges).
    pub edge_faces: Vec<Vec<usize>>,
    /// One hinge per interior (two-face) edge.
    pub hinges: Vec<Hinge>,
    /// Boundary loops as vertex cycles, each following the orientation of its faces.
    pub boundary_loops: Vec<Vec<usize>>,
    /// CSR offsets into [`Topology::vertex_face_list`].
    pub vertex_face_offsets: Vec<usize>,
    /// Faces around each vertex, concatenated.
    pub vertex_face_list: Vec<usize>,
}

impl Topology {
    /// Derives the topology of `faces` over `n_vertices` vertices. Two faces over the same
    /// three vertices (in either orientation) are an error: the layers' springs need one face
    /// per triangle.
    pub fn new(n_vertices: usize, faces: &[[usize; 3]]) -> Result<Self> {
        no_repeated_faces(faces)?;
        Topology::build(n_vertices, faces)
    }

    /// [`Topology::new`] that also takes repeated faces (for [`crate::validate()`], which
    /// reports them).
    pub(crate) fn build(n_vertices: usize, faces: &[[usize; 3]]) -> Result<Self> {
        if n_vertices == 0 || faces.is_empty() {
            return Err(MeshError::Empty(format!(
                "{n_vertices} vertices, {} faces",
                faces.len()
            )));
        }
        let (edges, map) = unique_edges(n_vertices, faces)?;
        let mut edge_faces = vec![Vec::with_capacity(2); edges.len()];
        for (f, t) in faces.iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                edge_faces[map[&[a.min(b), a.max(b)]]].push(f);
            }
        }
        let hinges = hinges(faces, &edges, &edge_faces);
        let boundary = |a: usize, b: usize| edge_faces[map[&[a.min(b), a.max(b)]]].len() == 1;
        let boundary_loops = boundary_loops(faces, boundary);
        let (vertex_face_offsets, vertex_face_list) = vertex_faces(n_vertices, faces);
        Ok(Topology {
            n_vertices,
            edges,
            edge_faces,
            hinges,
            boundary_loops,
            vertex_face_offsets,
            vertex_face_list,
        })
    }

    /// Faces adjacent to vertex `v`.
    pub fn vertex_faces(&self, v: usize) -> &[usize] {
        &self.vertex_face_list[self.vertex_face_offsets[v]..self.vertex_face_offsets[v + 1]]
    }

    /// Euler characteristic `V − E + F`.
    pub fn euler_characteristic(&self, n_faces: usize) -> i64 {
        self.n_vertices as i64 - self.edges.len() as i64 + n_faces as i64
    }

    /// Edges with only one adjacent face.
    pub fn boundary_edge_count(&self) -> usize {
        self.edge_faces.iter().filter(|f| f.len() == 1).count()
    }

    /// Edges with more than two adjacent faces.
    pub fn non_manifold_edges(&self) -> Vec<usize> {
        (0..self.edges.len())
            .filter(|&e| self.edge_faces[e].len() > 2)
            .collect()
    }

    /// Index of edge `(i, j)` in [`Topology::edges`], if it exists.
    pub fn edge_index(&self, i: usize, j: usize) -> Option<usize> {
        self.edges.binary_search(&[i.min(j), i.max(j)]).ok()
    }
}

/// Edge `[i, j]` (`i < j`) → its index in the sorted edge list.
type EdgeIndex = HashMap<[usize; 2], usize>;

/// The unique edges of `faces`, each `[i, j]` with `i < j`, sorted, and the index of each;
/// an error for a vertex index out of range or a face that repeats a vertex.
fn unique_edges(n_vertices: usize, faces: &[[usize; 3]]) -> Result<(Vec<[usize; 2]>, EdgeIndex)> {
    let mut map: EdgeIndex = HashMap::with_capacity(faces.len() * 2);
    let mut edges: Vec<[usize; 2]> = Vec::with_capacity(faces.len() * 2);
    for (f, t) in faces.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            if a >= n_vertices || b >= n_vertices {
                return Err(MeshError::BadIndex {
                    face: f,
                    index: a.max(b),
                    n: n_vertices,
                });
            }
            if a == b {
                return Err(MeshError::Degenerate(format!(
                    "face {f} repeats vertex {a}"
                )));
            }
            let key = [a.min(b), a.max(b)];
            if let std::collections::hash_map::Entry::Vacant(v) = map.entry(key) {
                v.insert(edges.len());
                edges.push(key);
            }
        }
    }
    edges.sort_unstable();
    for (i, e) in edges.iter().enumerate() {
        map.insert(*e, i);
    }
    Ok((edges, map))
}

/// An error for two faces over the same three vertices, in either orientation (a duplicated
/// face, or a double-sided sheet): their hinge would join a vertex to itself, and the two
/// copies would carry every spring twice.
fn no_repeated_faces(faces: &[[usize; 3]]) -> Result<()> {
    let mut seen: HashMap<[usize; 3], usize> = HashMap::with_capacity(faces.len());
    for (f, t) in faces.iter().enumerate() {
        let mut key = *t;
        key.sort_unstable();
        if let Some(g) = seen.insert(key, f) {
            return Err(MeshError::Degenerate(format!(
                "faces {g} and {f} have the same three vertices {key:?} (a repeated face or a double-sided sheet); keep one of them"
            )));
        }
    }
    Ok(())
}

/// One hinge per edge with exactly two faces.
fn hinges(faces: &[[usize; 3]], edges: &[[usize; 2]], edge_faces: &[Vec<usize>]) -> Vec<Hinge> {
    let opposite = |f: usize, e: [usize; 2]| -> usize {
        *faces[f]
            .iter()
            .find(|&&v| v != e[0] && v != e[1])
            .expect("triangle")
    };
    let mut hinges = Vec::new();
    for (i, (e, fs)) in edges.iter().zip(edge_faces).enumerate() {
        if fs.len() == 2 {
            hinges.push(Hinge {
                edge: i,
                ab: *e,
                cd: [opposite(fs[0], *e), opposite(fs[1], *e)],
                faces: [fs[0], fs[1]],
            });
        }
    }
    hinges
}

/// Boundary loops: the directed boundary half-edges (`boundary(a, b)`), chained head to tail.
fn boundary_loops(
    faces: &[[usize; 3]],
    boundary: impl Fn(usize, usize) -> bool,
) -> Vec<Vec<usize>> {
    let mut next: HashMap<usize, Vec<usize>> = HashMap::new();
    for t in faces {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            if boundary(a, b) {
                next.entry(a).or_default().push(b);
            }
        }
    }
    let mut starts: Vec<usize> = next.keys().copied().collect();
    starts.sort_unstable();
    let mut loops = Vec::new();
    for s in starts {
        while next.get(&s).is_some_and(|v| !v.is_empty()) {
            let mut lp = vec![s];
            let mut cur = s;
            while let Some(nx) = next.get_mut(&cur).and_then(|v| v.pop()) {
                if nx == s {
                    break;
                }
                lp.push(nx);
                cur = nx;
            }
            loops.push(lp);
        }
    }
    loops
}

/// The faces around each vertex in CSR form: offsets and the concatenated list.
fn vertex_faces(n_vertices: usize, faces: &[[usize; 3]]) -> (Vec<usize>, Vec<usize>) {
    let mut counts = vec![0usize; n_vertices + 1];
    for t in faces {
        for &v in t {
            counts[v + 1] += 1;
        }
    }
    for i in 0..n_vertices {
        counts[i + 1] += counts[i];
    }
    let mut fill = counts.clone();
    let mut list = vec![0; counts[n_vertices]];
    for (f, t) in faces.iter().enumerate() {
        for &v in t {
            list[fill[v]] = f;
            fill[v] += 1;
        }
    }
    (counts, list)
}
