//! Self-collision: a proximity repulsion between cloth vertices and cloth triangles
//! (Bridson, Fedkiw and Anderson 2002, Sec. 7.2, applied to positions).
//!
//! After each step every vertex closer than the thickness `h` to a triangle it does not belong
//! to is pushed away from the triangle's closest point, the correction split between the vertex
//! and the triangle's corners by inverse mass and barycentric weight, until the pair is `h`
//! apart. It keeps folds and armpits from passing through themselves as long as no vertex
//! crosses a triangle within one step; it does not untangle an already crossed state.

use coerce_mesh::vec3 as pos;
use coerce_physics::linalg::Mat3;
use coerce_physics::quasistatic::ExternalPotential;
use glam::DVec3;

/// The repulsion of one mesh.
pub struct SelfRepulsion {
    faces: Vec<[usize; 3]>,
    /// Sorted neighbours of every vertex (excluded from its repulsion with a triangle that
    /// contains one of them: at seams and creases they are legitimately close).
    neighbours: Vec<Vec<usize>>,
    inv_mass: Vec<f64>,
    /// Repulsion thickness (m).
    pub thickness: f64,
    /// Gauss–Seidel passes.
    pub passes: usize,
}

/// Barycentric coordinates of the point of triangle `abc` closest to `p`.
fn closest_bary(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> [f64; 3] {
    coerce_body::embedding::closest_on_triangle(p, a, b, c)
}

impl SelfRepulsion {
    /// Builds the repulsion for `faces` with lumped `masses`.
    pub fn new(
        topo: &coerce_mesh::Topology,
        faces: &[[usize; 3]],
        masses: &[f64],
        thickness: f64,
    ) -> Self {
        let mut neighbours = vec![Vec::new(); masses.len()];
        for &[i, j] in &topo.edges {
            neighbours[i].push(j);
            neighbours[j].push(i);
        }
        for nb in &mut neighbours {
            nb.sort_unstable();
        }
        SelfRepulsion {
            faces: faces.to_vec(),
            neighbours,
            inv_mass: masses
                .iter()
                .map(|&m| if m > 0.0 { 1.0 / m } else { 0.0 })
                .collect(),
            thickness,
            passes: 3,
        }
    }

    /// Pushes apart every vertex–triangle pair closer than the thickness; returns how many
    /// pairs were corrected (over all passes). The candidate pairs are found once, with a
    /// margin of one more thickness, and revisited by every pass.
    pub fn apply(&self, x: &mut [f64]) -> usize {
        let h = self.thickness;
        if !(h > 0.0) || self.faces.is_empty() {
            return 0;
        }
        let pairs = self.candidates(x, 2.0 * h);
        let mut total = 0;
        for _ in 0..self.passes {
            let mut count = 0;
            for &(v, f) in &pairs {
                let [a, b, c] = self.faces[f];
                let p = pos(x, v);
                let (pa, pb, pc) = (pos(x, a), pos(x, b), pos(x, c));
                let w = closest_bary(p, pa, pb, pc);
                let q = w[0] * pa + w[1] * pb + w[2] * pc;
                let mut d = p - q;
                let dist = d.length();
                if dist >= h {
                    continue;
                }
                let nrm = (pb - pa).cross(pc - pa);
                if dist > 1e-12 {
                    d /= dist;
                } else if nrm.length_squared() > 0.0 {
                    d = nrm.normalize();
                } else {
                    continue;
                }
                // impulse-like split: Δp = s·w_v·d, Δcorner_k = −s·w_k·b_k·d with
                // s = (h − dist) / (w_v + Σ b_k² w_k)
                let wv = self.inv_mass[v];
                let wsum = wv
                    + w[0] * w[0] * self.inv_mass[a]
                    + w[1] * w[1] * self.inv_mass[b]
                    + w[2] * w[2] * self.inv_mass[c];
                if !(wsum > 0.0) {
                    continue;
                }
                let s = (h - dist) / wsum;
                let upd = |x: &mut [f64], i: usize, k: f64| {
                    for ax in 0..3 {
                        x[3 * i + ax] += k * d[ax];
                    }
                };
                upd(x, v, s * wv);
                upd(x, a, -s * w[0] * self.inv_mass[a]);
                upd(x, b, -s * w[1] * self.inv_mass[b]);
                upd(x, c, -s * w[2] * self.inv_mass[c]);
                count += 1;
            }
            total += count;
            if count == 0 {
                break;
            }
        }
        total
    }

    /// The penalty `Σ ½ k_v (h − d)²₊` over `pairs` (from [`SelfRepulsion::candidates`]),
    /// for the implicit solve: `k_v = stiffness × m_v`.
    pub fn penalty<'a>(&'a self, pairs: Vec<(usize, usize)>, stiffness: f64) -> SelfPenalty<'a> {
        SelfPenalty {
            rep: self,
            pairs,
            stiffness,
        }
    }

    /// Vertex–triangle pairs (the vertex not in the triangle nor next to one of its corners)
    /// whose bounding boxes, grown by `margin`, overlap: a uniform grid of the triangles kept
    /// as a sorted list of (cell, triangle). Sorted output: deterministic.
    pub fn candidates(&self, x: &[f64], margin: f64) -> Vec<(usize, usize)> {
        let n = x.len() / 3;
        let mut ext = 0.0;
        for &[a, b, c] in &self.faces {
            ext += (pos(x, a) - pos(x, b))
                .length()
                .max((pos(x, b) - pos(x, c)).length());
        }
        let cell = (ext / self.faces.len() as f64).max(2.0 * margin);
        // cell (i, j, k) packed into one u64, 21 bits per axis: sorting plain integers is
        // several times faster than sorting coordinate triples, and within a cell the faces
        // keep their increasing order, so the output is the same
        let key = |p: DVec3| -> [i64; 3] {
            [
                (p.x / cell).floor() as i64,
                (p.y / cell).floor() as i64,
                (p.z / cell).floor() as i64,
            ]
        };
        let pack = |[i, j, k]: [i64; 3]| -> u64 {
            let b = |v: i64| ((v + (1 << 20)) as u64) & 0x1f_ffff;
            (b(i) << 42) | (b(j) << 21) | b(k)
        };
        let mut cells: Vec<(u64, u32)> = Vec::with_capacity(4 * self.faces.len());
        let mut boxes = Vec::with_capacity(self.faces.len());
        for (f, &[a, b, c]) in self.faces.iter().enumerate() {
            let (pa, pb, pc) = (pos(x, a), pos(x, b), pos(x, c));
            let lo = pa.min(pb).min(pc) - DVec3::splat(margin);
            let hi = pa.max(pb).max(pc) + DVec3::splat(margin);
            boxes.push((lo, hi));
            let (kl, kh) = (key(lo), key(hi));
            for i in kl[0]..=kh[0] {
                for j in kl[1]..=kh[1] {
                    for k in kl[2]..=kh[2] {
                        cells.push((pack([i, j, k]), f as u32));
                    }
                }
            }
        }
        cells.sort_unstable();
        let mut out = Vec::new();
        for v in 0..n {
            let p = pos(x, v);
            let kv = pack(key(p));
            let start = cells.partition_point(|(c, _)| *c < kv);
            for &(c, f) in &cells[start..] {
                if c != kv {
                    break;
                }
                let f = f as usize;
                let t = self.faces[f];
                if t.iter()
                    .any(|c| *c == v || self.neighbours[v].binary_search(c).is_ok())
                {
                    continue;
                }
                let (lo, hi) = boxes[f];
                if p.cmpge(lo).all() && p.cmple(hi).all() {
                    out.push((v, f));
                }
            }
        }
        out
    }
}

/// The self-collision penalty of one step (see [`SelfRepulsion::penalty`]): with `q` the
/// closest point of the triangle, `w` its barycentric weights and `n = (p − q)/d`, the gradient
/// is `−k (h − d) n` on the vertex and `+k (h − d) w_c n` on corner `c` (the closest point
/// moves with the triangle, the envelope theorem); the Hessian is approximated by its
/// positive semi-definite diagonal blocks `k nnᵀ`, `k w_c² nnᵀ`, which keeps the Newton
/// matrix's sparsity (the pairs are not mesh edges) and its steps descent directions.
pub struct SelfPenalty<'a> {
    rep: &'a SelfRepulsion,
    pairs: Vec<(usize, usize)>,
    stiffness: f64,
}

impl SelfPenalty<'_> {
    /// Active pairs at `x`: `(v, corners, weights, n, gap h − d, k)`.
    fn each(&self, x: &[f64], mut f: impl FnMut(usize, [usize; 3], [f64; 3], DVec3, f64, f64)) {
        let h = self.rep.thickness;
        for &(v, fc) in &self.pairs {
            let t = self.rep.faces[fc];
            let p = pos(x, v);
            let (pa, pb, pc) = (pos(x, t[0]), pos(x, t[1]), pos(x, t[2]));
            let w = closest_bary(p, pa, pb, pc);
            let d = p - (w[0] * pa + w[1] * pb + w[2] * pc);
            let dist = d.length();
            if dist >= h || dist <= 1e-12 {
                continue;
            }
            let m = self.rep.inv_mass[v];
            let k = if m > 0.0 { self.stiffness / m } else { 0.0 };
            f(v, t, w, d / dist, h - dist, k);
        }
    }
}

impl ExternalPotential for SelfPenalty<'_> {
    fn energy(&self, x: &[f64]) -> f64 {
        let mut e = 0.0;
        self.each(x, |_, _, _, _, g, k| e += 0.5 * k * g * g);
        e
    }
    fn add_gradient(&self, x: &[f64], grad: &mut [f64]) {
        self.each(x, |v, t, w, n, g, k| {
            for a in 0..3 {
                grad[3 * v + a] -= k * g * n[a];
                for c in 0..3 {
                    grad[3 * t[c] + a] += k * g * w[c] * n[a];
                }
            }
        });
    }
    fn add_hessian(&self, x: &[f64], add: &mut dyn FnMut(usize, &Mat3)) {
        self.each(x, |v, t, w, n, _, k| {
            let n = n.to_array();
            let block = |s: f64| {
                let mut b = [[0.0; 3]; 3];
                for a in 0..3 {
                    for c in 0..3 {
                        b[a][c] = s * n[a] * n[c];
                    }
                }
                b
            };
            add(v, &block(k));
            for c in 0..3 {
                add(t[c], &block(k * w[c] * w[c]));
            }
        });
    }
}
