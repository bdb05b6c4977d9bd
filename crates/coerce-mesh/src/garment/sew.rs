//! Sewing triangulated panels into one garment mesh.

use super::pattern::{min_angle_deg, Opening, PanelMesh, PanelOutline, SegmentKind};
use crate::obj::ObjData;
use crate::{MeshError, RestState, Result, Topology};
use glam::DVec2;
use std::collections::HashMap;

/// A panel of a sewn garment.
#[derive(Clone, Debug)]
pub struct PanelInfo {
    /// Panel name.
    pub name: String,
    /// Lower-left corner of the panel's pattern bounding box (metres).
    pub min: [f64; 2],
    /// Upper-right corner.
    pub max: [f64; 2],
}

/// A garment mesh sewn from flat panels.
#[derive(Clone, Debug)]
pub struct Garment {
    /// Garment name.
    pub name: String,
    /// Number of (sewn) vertices.
    pub n_vertices: usize,
    /// Triangles, oriented with outward normals.
    pub faces: Vec<[usize; 3]>,
    /// Panel of every face.
    pub face_panel: Vec<usize>,
    /// Pattern coordinates of every face corner (the rest state).
    pub corner_uv: Vec<[[f64; 2]; 3]>,
    /// The panels.
    pub panels: Vec<PanelInfo>,
    /// For every vertex, its `(panel, pattern coordinates)` in each panel it belongs to.
    pub vertex_panels: Vec<Vec<(usize, [f64; 2])>>,
    /// For every opening, its vertices.
    pub openings: Vec<(Opening, Vec<usize>)>,
    /// Smallest triangle angle in the patterns, degrees.
    pub min_angle_deg: f64,
}

impl Garment {
    /// Topology of the sewn mesh.
    pub fn topology(&self) -> Result<Topology> {
        Topology::new(self.n_vertices, &self.faces)
    }

    /// Rest state from the flat patterns (hinges unfolded flat, also across seams).
    pub fn rest_state(&self, topo: &Topology) -> Result<RestState> {
        RestState::from_pattern(topo, &self.faces, &self.corner_uv)
    }

    /// Total pattern area (m²).
    pub fn area(&self) -> f64 {
        self.corner_uv
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(DVec2::from);
                0.5 * (b - a).perp_dot(c - a).abs()
            })
            .sum()
    }

    /// Positions of the garment "pressed flat": every vertex at its pattern coordinates of its
    /// first panel, `z = 0`. Edge lengths equal the rest lengths exactly when all panels share
    /// one pattern frame (as the T-shirt's do), so this file can serve as a rest mesh.
    pub fn pressed_flat_positions(&self) -> Vec<f64> {
        self.vertex_panels
            .iter()
            .flat_map(|p| [p[0].1[0], p[0].1[1], 0.0])
            .collect()
    }

    /// A simple 3D shape without a body: the pressed-flat garment inflated like a pillow,
    /// each panel pushed out along its normal (+z for unflipped panels, −z for flipped ones) by
    /// `depth · (1 − exp(−d²/σ²))`, with `d` the pattern distance to the nearest seam vertex and
    /// `σ = 0.1 m`. Seams stay at `z = 0`; every hinge is far from folded. For tests and
    /// benchmarks of the physics layers.
    pub fn pillow_positions(&self, depth: f64) -> Vec<f64> {
        let seam: Vec<[f64; 2]> = self
            .seam_vertices()
            .iter()
            .map(|&v| self.vertex_panels[v][0].1)
            .collect();
        let mut face_sign = vec![0.0f64; self.n_vertices];
        for (f, t) in self.faces.iter().enumerate() {
            // winding in pattern space tells the panel's side
            let [a, b, c] = self.corner_uv[f].map(DVec2::from);
            let s = (b - a).perp_dot(c - a).signum();
            for &v in t {
                face_sign[v] = s;
            }
        }
        let mut x = self.pressed_flat_positions();
        for v in 0..self.n_vertices {
            if self.vertex_panels[v].len() > 1 {
                continue;
            }
            let p = self.vertex_panels[v][0].1;
            let d2 = seam
                .iter()
                .map(|q| (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2))
                .fold(f64::INFINITY, f64::min);
            x[3 * v + 2] = face_sign[v] * depth * (1.0 - (-d2 / 0.01).exp());
        }
        x
    }

    /// OBJ data with the given positions, the pattern as texture coordinates (one per face
    /// corner) and one group per panel.
    pub fn obj_data(&self, positions: &[f64]) -> ObjData {
        let mut uvs = Vec::new();
        let mut uv_index: HashMap<(usize, usize), usize> = HashMap::new();
        let mut face_uvs = Vec::with_capacity(self.faces.len());
        for (f, t) in self.faces.iter().enumerate() {
            let p = self.face_panel[f];
            let mut fu = [0; 3];
            for k in 0..3 {
                fu[k] = *uv_index.entry((t[k], p)).or_insert_with(|| {
                    uvs.push(self.corner_uv[f][k]);
                    uvs.len() - 1
                });
            }
            face_uvs.push(fu);
        }
        ObjData {
            positions: positions.to_vec(),
            uvs,
            faces: self.faces.clone(),
            face_uvs: Some(face_uvs),
            groups: self.panels.iter().map(|p| p.name.clone()).collect(),
            face_groups: self.face_panel.iter().map(|&p| Some(p)).collect(),
        }
    }

    /// Vertices on any seam (those in more than one panel).
    pub fn seam_vertices(&self) -> Vec<usize> {
        (0..self.n_vertices)
            .filter(|&v| self.vertex_panels[v].len() > 1)
            .collect()
    }
}

/// Triangulates every panel at edge length `h` and sews seams of the same name together.
pub fn sew_panels(
    name: &str,
    outlines: &[PanelOutline],
    h: f64,
    min_angle: f64,
) -> Result<Garment> {
    let meshes: Vec<PanelMesh> = outlines
        .iter()
        .map(|o| o.triangulate(h, min_angle))
        .collect::<Result<_>>()?;
    let mut sw = Sewing::new(&meshes);
    let mut seams: HashMap<&str, Vec<(usize, usize)>> = HashMap::new();
    for (pi, o) in outlines.iter().enumerate() {
        for (si, s) in o.segments.iter().enumerate() {
            if let SegmentKind::Seam(id) = &s.kind {
                seams.entry(id.as_str()).or_default().push((pi, si));
            }
        }
    }
    let mut seam_names: Vec<&&str> = seams.keys().collect();
    seam_names.sort();
    for id in seam_names {
        sw.sew(id, &seams[*id], outlines)?;
    }
    let (global, n) = sw.numbering();
    let mut g = Garment {
        name: name.to_string(),
        n_vertices: n,
        faces: Vec::new(),
        face_panel: Vec::new(),
        corner_uv: Vec::new(),
        panels: Vec::new(),
        vertex_panels: vec![Vec::new(); n],
        openings: Vec::new(),
        min_angle_deg: 180.0,
    };
    for (pi, (m, o)) in meshes.iter().zip(outlines).enumerate() {
        add_panel(&mut g, pi, (m, o), |v| global[sw.offsets[pi] + v]);
    }
    g.openings = openings(outlines, &meshes, |pi, v| global[sw.offsets[pi] + v]);
    Ok(g)
}

/// Union–find over (panel, local vertex): the vertices of every panel, merged along seams.
struct Sewing<'a> {
    meshes: &'a [PanelMesh],
    /// Index of each panel's first vertex.
    offsets: Vec<usize>,
    parent: Vec<usize>,
}

impl<'a> Sewing<'a> {
    fn new(meshes: &'a [PanelMesh]) -> Self {
        let offsets: Vec<usize> = meshes
            .iter()
            .scan(0, |acc, m| {
                let o = *acc;
                *acc += m.points.len();
                Some(o)
            })
            .collect();
        let total: usize = meshes.iter().map(|m| m.points.len()).sum();
        Sewing {
            meshes,
            offsets,
            parent: (0..total).collect(),
        }
    }

    fn find(&mut self, mut x: usize) -> usize {
        let p = &mut self.parent;
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }

    /// Sews seam `id` of the two `sides` (panel, segment): their points pair up in order or
    /// reversed, whichever matches the piece lengths.
    fn sew(&mut self, id: &str, sides: &[(usize, usize)], outlines: &[PanelOutline]) -> Result<()> {
        if sides.len() != 2 {
            return Err(MeshError::Pattern(format!(
                "seam `{id}` appears on {} segments, expected 2",
                sides.len()
            )));
        }
        let (pa, sa) = sides[0];
        let (pb, sb) = sides[1];
        let meshes = self.meshes;
        let va = &meshes[pa].segment_vertices[sa];
        let vb = &meshes[pb].segment_vertices[sb];
        if va.len() != vb.len() {
            return Err(MeshError::Pattern(format!(
                "seam `{id}`: {} points on {} but {} on {}",
                va.len(),
                outlines[pa].name,
                vb.len(),
                outlines[pb].name
            )));
        }
        let lens = |m: &PanelMesh, v: &[usize]| -> Vec<f64> {
            v.windows(2)
                .map(|w| (m.points[w[0]] - m.points[w[1]]).length())
                .collect()
        };
        let la = lens(&meshes[pa], va);
        let lb = lens(&meshes[pb], vb);
        let mismatch = |rev: bool| -> f64 {
            la.iter()
                .enumerate()
                .map(|(k, l)| (l - if rev { lb[lb.len() - 1 - k] } else { lb[k] }).abs())
                .fold(0.0, f64::max)
        };
        let rev = mismatch(true) < mismatch(false);
        let m = mismatch(rev);
        if m > 1e-9 {
            return Err(MeshError::Pattern(format!(
                "seam `{id}`: piece lengths differ by {m:.3e} between its two sides"
            )));
        }
        for k in 0..va.len() {
            let kb = if rev { vb.len() - 1 - k } else { k };
            let x = self.find(self.offsets[pa] + va[k]);
            let y = self.find(self.offsets[pb] + vb[kb]);
            if x != y {
                self.parent[x.max(y)] = x.min(y);
            }
        }
        Ok(())
    }

    /// The garment's vertex of every (panel, local vertex), numbered in order of first
    /// appearance, and their count.
    fn numbering(&mut self) -> (Vec<usize>, usize) {
        let total = self.parent.len();
        let mut global = vec![usize::MAX; total];
        let mut n = 0;
        for i in 0..total {
            let r = self.find(i);
            if global[r] == usize::MAX {
                global[r] = n;
                n += 1;
            }
            global[i] = global[r];
        }
        (global, n)
    }
}

/// Adds panel `pi`'s triangles (flipped where the panel is), corner coordinates, vertex
/// pattern coordinates and bounds to `g`; `global` numbers its local vertices.
fn add_panel(
    g: &mut Garment,
    pi: usize,
    (m, o): (&PanelMesh, &PanelOutline),
    global: impl Fn(usize) -> usize,
) {
    g.min_angle_deg = g.min_angle_deg.min(min_angle_deg(&m.points, &m.triangles));
    for (li, p) in m.points.iter().enumerate() {
        let vp = &mut g.vertex_panels[global(li)];
        if !vp.iter().any(|(q, _)| *q == pi) {
            vp.push((pi, [p.x, p.y]));
        }
    }
    for t in &m.triangles {
        let t = if o.flip { [t[0], t[2], t[1]] } else { *t };
        g.faces.push(t.map(&global));
        g.corner_uv.push(t.map(|v| [m.points[v].x, m.points[v].y]));
        g.face_panel.push(pi);
    }
    let (lo, hi) = m.points.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    g.panels.push(PanelInfo {
        name: o.name.clone(),
        min: lo.into(),
        max: hi.into(),
    });
}

/// The vertices of every opening (hem, neck, sleeves), gathered over the panels.
fn openings(
    outlines: &[PanelOutline],
    meshes: &[PanelMesh],
    global: impl Fn(usize, usize) -> usize,
) -> Vec<(Opening, Vec<usize>)> {
    let mut openings: Vec<(Opening, Vec<usize>)> = Vec::new();
    for (pi, o) in outlines.iter().enumerate() {
        for (si, s) in o.segments.iter().enumerate() {
            let SegmentKind::Opening(op) = s.kind else {
                continue;
            };
            let vs: Vec<usize> = meshes[pi].segment_vertices[si]
                .iter()
                .map(|&v| global(pi, v))
                .collect();
            match openings.iter_mut().find(|(q, _)| *q == op) {
                Some((_, list)) => {
                    for v in vs {
                        if !list.contains(&v) {
                            list.push(v);
                        }
                    }
                }
                None => openings.push((op, vs)),
            }
        }
    }
    openings
}
