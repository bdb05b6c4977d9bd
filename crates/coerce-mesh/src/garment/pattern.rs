//! Panel outlines and their triangulation.
//!
//! A panel is a closed counter-clockwise outline made of segments, each either a seam (sewn to
//! the segment of the same id on another panel) or an opening (neck, waist, cuff). Each
//! segment is resampled at a target edge length `h`; the inside is filled with a hexagonal
//! lattice of spacing `h` and triangulated by a constrained Delaunay triangulation, refined
//! (Ruppert/Chew, via `spade`) to a minimum angle, without splitting the boundary so that seams
//! of two panels stay point-for-point identical.

use crate::{MeshError, Result};
use glam::DVec2;
use spade::{
    AngleLimit, ConstrainedDelaunayTriangulation, Point2, RefinementParameters, Triangulation,
};

/// The openings of a garment.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Opening {
    /// Neckline.
    Neck,
    /// Bottom hem.
    Waist,
    /// Left sleeve cuff.
    LeftCuff,
    /// Right sleeve cuff.
    RightCuff,
}

/// What a segment of an outline is.
#[derive(Clone, Debug, PartialEq)]
pub enum SegmentKind {
    /// Sewn to the segment with the same name on another panel.
    Seam(String),
    /// Left open.
    Opening(Opening),
}

/// One piece of a panel outline: a polyline from its first to its last point.
#[derive(Clone, Debug)]
pub struct Segment {
    /// The curve, as a polyline (dense enough to be resampled).
    pub curve: Vec<DVec2>,
    /// Seam or opening.
    pub kind: SegmentKind,
}

/// A closed, counter-clockwise panel outline.
#[derive(Clone, Debug)]
pub struct PanelOutline {
    /// Panel name (`front`, `back`, …).
    pub name: String,
    /// Segments in order; each ends where the next begins.
    pub segments: Vec<Segment>,
    /// True when the panel faces away from the viewer of its pattern space (a back panel drawn
    /// in the front view): its triangles are reversed so that normals point outwards.
    pub flip: bool,
}

/// A triangulated panel.
#[derive(Clone, Debug)]
pub struct PanelMesh {
    /// 2D vertex positions.
    pub points: Vec<DVec2>,
    /// Counter-clockwise triangles (before any flip).
    pub triangles: Vec<[usize; 3]>,
    /// For every segment of the outline, the vertex indices along it, first to last.
    pub segment_vertices: Vec<Vec<usize>>,
}

/// Resamples a polyline into `n` pieces of equal arc length (n + 1 points, ends kept exactly).
pub fn resample(curve: &[DVec2], n: usize) -> Vec<DVec2> {
    let mut cum = vec![0.0];
    for w in curve.windows(2) {
        cum.push(cum.last().unwrap() + (w[1] - w[0]).length());
    }
    let total = *cum.last().unwrap();
    let mut out = Vec::with_capacity(n + 1);
    out.push(curve[0]);
    let mut j = 0;
    for k in 1..n {
        let s = total * k as f64 / n as f64;
        while j + 1 < cum.len() - 1 && cum[j + 1] < s {
            j += 1;
        }
        let t = (s - cum[j]) / (cum[j + 1] - cum[j]).max(1e-300);
        out.push(curve[j].lerp(curve[j + 1], t));
    }
    out.push(*curve.last().unwrap());
    out
}

/// Arc length of a polyline.
pub fn curve_length(curve: &[DVec2]) -> f64 {
    curve.windows(2).map(|w| (w[1] - w[0]).length()).sum()
}

fn point_in_polygon(p: DVec2, poly: &[DVec2]) -> bool {
    let mut inside = false;
    let n = poly.len();
    let mut j = n - 1;
    for i in 0..n {
        let (a, b) = (poly[i], poly[j]);
        if (a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x {
            inside = !inside;
        }
        j = i;
    }
    inside
}

fn distance_to_polygon(p: DVec2, poly: &[DVec2]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            let t = ((p - a).dot(b - a) / (b - a).length_squared().max(1e-300)).clamp(0.0, 1.0);
            (p - a.lerp(b, t)).length()
        })
        .fold(f64::INFINITY, f64::min)
}

impl PanelOutline {
    /// Checks that the segments join up into a closed loop.
    pub fn check(&self) -> Result<()> {
        let n = self.segments.len();
        if n < 2 {
            return Err(MeshError::Pattern(format!(
                "panel {}: fewer than 2 segments",
                self.name
            )));
        }
        for i in 0..n {
            let a = *self.segments[i].curve.last().unwrap();
            let b = self.segments[(i + 1) % n].curve[0];
            if (a - b).length() > 1e-9 {
                return Err(MeshError::Pattern(format!(
                    "panel {}: segment {i} ends at {a} but segment {} starts at {b}",
                    self.name,
                    (i + 1) % n
                )));
            }
        }
        Ok(())
    }

    /// Triangulates the panel with target edge length `h` and minimum angle `min_angle_deg`:
    /// the outline resampled at `h` as constraints, an interior hexagonal lattice, Delaunay
    /// refinement (spade), the inside faces renumbered boundary first.
    pub fn triangulate(&self, h: f64, min_angle_deg: f64) -> Result<PanelMesh> {
        self.check()?;
        let err = |m: String| MeshError::Pattern(format!("panel {}: {m}", self.name));
        // Boundary points, segment by segment (shared end points once).
        let mut boundary: Vec<DVec2> = Vec::new();
        let mut seg_ranges = Vec::new();
        for s in &self.segments {
            let n = ((curve_length(&s.curve) / h).round() as usize).max(1);
            let pts = resample(&s.curve, n);
            let start = boundary.len();
            boundary.extend_from_slice(&pts[..n]);
            seg_ranges.push((start, n));
        }
        let nb = boundary.len();
        let mut cdt: Cdt = ConstrainedDelaunayTriangulation::new();
        let handles = constrain_outline(&mut cdt, &boundary).map_err(err)?;
        fill_lattice(&mut cdt, &boundary, h).map_err(err)?;
        let ideal_area = 3f64.sqrt() / 4.0 * h * h;
        let params = RefinementParameters::<f64>::new()
            .exclude_outer_faces(true)
            .keep_constraint_edges()
            .with_angle_limit(AngleLimit::from_deg(min_angle_deg))
            .with_max_allowed_area(1.6 * ideal_area)
            .with_min_required_area(0.05 * ideal_area);
        let res = cdt.refine(params);
        let excluded: std::collections::HashSet<_> = res.excluded_faces.iter().copied().collect();
        let (points, triangles) = inside_faces(&cdt, &handles, &boundary, &excluded);
        if triangles.is_empty() {
            return Err(err("triangulation is empty".into()));
        }
        let segment_vertices = seg_ranges
            .iter()
            .map(|&(s, n)| (0..=n).map(|k| (s + k) % nb).collect())
            .collect();
        Ok(PanelMesh {
            points,
            triangles,
            segment_vertices,
        })
    }
}

type Cdt = ConstrainedDelaunayTriangulation<Point2<f64>>;
type Handle = spade::handles::FixedVertexHandle;

/// Inserts the closed outline `boundary` as constraint edges; its vertex handles.
fn constrain_outline(
    cdt: &mut Cdt,
    boundary: &[DVec2],
) -> std::result::Result<Vec<Handle>, String> {
    let nb = boundary.len();
    let mut handles = Vec::with_capacity(nb);
    for p in boundary {
        handles.push(
            cdt.insert(Point2::new(p.x, p.y))
                .map_err(|e| format!("{e:?}"))?,
        );
    }
    for i in 0..nb {
        let (a, b) = (handles[i], handles[(i + 1) % nb]);
        if a == b {
            return Err(format!("boundary point {i} repeats"));
        }
        if !cdt.can_add_constraint(a, b) {
            return Err("outline crosses itself".into());
        }
        cdt.add_constraint(a, b);
    }
    Ok(handles)
}

/// Inserts a hexagonal lattice of spacing `h` inside the outline, at least `0.6 h` from it.
fn fill_lattice(cdt: &mut Cdt, boundary: &[DVec2], h: f64) -> std::result::Result<(), String> {
    let (lo, hi) = boundary.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let dy = h * 3f64.sqrt() / 2.0;
    let mut row = 0;
    let mut y = lo.y + 0.5 * dy;
    while y < hi.y {
        let mut x = lo.x + if row % 2 == 1 { 0.5 * h } else { 0.0 };
        while x < hi.x {
            let p = DVec2::new(x, y);
            if point_in_polygon(p, boundary) && distance_to_polygon(p, boundary) > 0.6 * h {
                cdt.insert(Point2::new(x, y))
                    .map_err(|e| format!("{e:?}"))?;
            }
            x += h;
        }
        y += dy;
        row += 1;
    }
    Ok(())
}

/// The refined triangulation's faces inside the outline (not `excluded`, centroid inside),
/// counter-clockwise, with their vertices renumbered: the boundary first, in order, then the
/// others as they appear.
fn inside_faces(
    cdt: &Cdt,
    handles: &[Handle],
    boundary: &[DVec2],
    excluded: &std::collections::HashSet<spade::handles::FixedFaceHandle<spade::handles::InnerTag>>,
) -> (Vec<DVec2>, Vec<[usize; 3]>) {
    let mut index = vec![usize::MAX; cdt.num_vertices()];
    let mut points = Vec::with_capacity(cdt.num_vertices());
    for (i, hnd) in handles.iter().enumerate() {
        index[hnd.index()] = i;
        points.push(boundary[i]);
    }
    let mut triangles = Vec::new();
    for f in cdt.inner_faces() {
        if excluded.contains(&f.fix()) {
            continue;
        }
        let vs = f.vertices();
        let ps: Vec<DVec2> = vs
            .iter()
            .map(|v| DVec2::new(v.position().x, v.position().y))
            .collect();
        let centroid = (ps[0] + ps[1] + ps[2]) / 3.0;
        if !point_in_polygon(centroid, boundary) {
            continue;
        }
        let mut tri = [0; 3];
        for k in 0..3 {
            let vi = vs[k].fix().index();
            if index[vi] == usize::MAX {
                index[vi] = points.len();
                points.push(ps[k]);
            }
            tri[k] = index[vi];
        }
        if (ps[1] - ps[0]).perp_dot(ps[2] - ps[0]) < 0.0 {
            tri.swap(1, 2);
        }
        triangles.push(tri);
    }
    (points, triangles)
}

/// The smallest interior angle, in degrees, over the given 2D triangles.
pub fn min_angle_deg(points: &[DVec2], triangles: &[[usize; 3]]) -> f64 {
    let mut m = 180.0f64;
    for t in triangles {
        for k in 0..3 {
            let (a, b, c) = (points[t[k]], points[t[(k + 1) % 3]], points[t[(k + 2) % 3]]);
            let ang = (b - a).angle_to(c - a).abs().to_degrees();
            m = m.min(ang);
        }
    }
    m
}
