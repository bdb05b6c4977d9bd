//! An initial placement of a garment around the body in the neutral pose, without
//! interpenetration: the starting state that the simulator drapes.
//!
//! The pattern frame is the front view (x to the body's left, y up), so a vertex at pattern
//! `(u, v)` goes to `x = u`, `y = hem + v`. Its depth `z` comes from a ray along ∓z from in front
//! of (front panel) or behind (back panel) the body, stopping where the body's signed
//! distance reaches `margin`; vertices whose ray misses the body, and seam vertices, stay at
//! `z = 0`. A few smoothing passes then only move vertices outwards.

use crate::body::Posed;
use coerce_mesh::garment::Garment;
use glam::DVec3;

/// Places `g` around `body` with its hem at height `hem`, at least `margin` from the body.
pub fn place_garment(g: &Garment, body: &Posed, hem: f64, margin: f64) -> Vec<f64> {
    let n = g.n_vertices;
    // panel side: +1 for panels facing the viewer, −1 for flipped ones
    let mut side = vec![0.0f64; n];
    for (f, t) in g.faces.iter().enumerate() {
        let [a, b, c] = g.corner_uv[f].map(glam::DVec2::from);
        let s = (b - a).perp_dot(c - a).signum();
        for &v in t {
            side[v] = s;
        }
    }
    let seam: Vec<bool> = (0..n).map(|v| g.vertex_panels[v].len() > 1).collect();
    let mut zmin = vec![0.0f64; n];
    let mut x = vec![0.0f64; 3 * n];
    for v in 0..n {
        let p = g.vertex_panels[v][0].1;
        x[3 * v] = p[0];
        x[3 * v + 1] = hem + p[1];
        if seam[v] {
            continue;
        }
        let s = side[v];
        let at = |z: f64| body.sdf(DVec3::new(p[0], hem + p[1], s * z)).0;
        let (mut z0, step) = (0.45, 0.004);
        let mut hit = None;
        while z0 > 0.0 {
            if at(z0) <= margin {
                hit = Some(z0);
                break;
            }
            z0 -= step;
        }
        if let Some(z) = hit {
            let (mut lo, mut hi) = (z, z + step);
            for _ in 0..30 {
                let mid = 0.5 * (lo + hi);
                if at(mid) <= margin {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            zmin[v] = hi;
        }
    }
    // outward-only smoothing of |z| over the mesh neighbours
    let mut nbr: Vec<Vec<usize>> = vec![Vec::new(); n];
    for t in &g.faces {
        for k in 0..3 {
            nbr[t[k]].push(t[(k + 1) % 3]);
            nbr[t[k]].push(t[(k + 2) % 3]);
        }
    }
    let mut z = zmin.clone();
    for _ in 0..20 {
        let prev = z.clone();
        for v in 0..n {
            if seam[v] {
                continue;
            }
            let m = nbr[v].iter().map(|&w| prev[w]).sum::<f64>() / nbr[v].len().max(1) as f64;
            z[v] = zmin[v].max(0.5 * (prev[v] + m));
        }
    }
    for v in 0..n {
        x[3 * v + 2] = side[v] * z[v];
    }
    x
}

/// A garment placed on the body and bound to it: in any pose its vertices are
/// `r̃(θ) + R(θ) Δ`, with `Δ` the placement offsets in the local frames (the skinned garment,
/// before any simulation).
#[derive(Clone, Debug)]
pub struct Outfit {
    /// The placed positions in the neutral pose.
    pub placed: Vec<f64>,
    /// The binding to the body.
    pub embedding: crate::Embedding,
    /// Offsets `(Δu, Δv, Δn)` of the placed positions from r̃ in the neutral pose.
    pub local_offsets: Vec<f64>,
}

impl Outfit {
    /// Places `g` on the body (neutral pose) and binds it.
    pub fn new(body: &crate::Body, g: &Garment, hem: f64, margin: f64) -> crate::Result<Outfit> {
        use crate::BodyModel;
        let neutral = crate::Pose::neutral(body.skeleton());
        let posed = body.posed(&neutral)?;
        Outfit::bind(body, place_garment(g, &posed, hem, margin))
    }

    /// Binds garment positions `placed` given in the neutral pose (for example the neutral
    /// drape, the shrink-wrap reference of the embedding) to the body.
    pub fn bind(body: &crate::Body, placed: Vec<f64>) -> crate::Result<Outfit> {
        use crate::BodyModel;
        let bv = body.neutral_vertices();
        let embedding = crate::Embedding::bind(bv, body.faces(), &placed)?;
        let rt = embedding.positions(bv, body.faces());
        let frames = embedding.frames(bv, body.faces());
        let d: Vec<f64> = placed.iter().zip(&rt).map(|(a, b)| a - b).collect();
        let local_offsets = crate::Embedding::to_local(&frames, &d);
        Ok(Outfit {
            placed,
            embedding,
            local_offsets,
        })
    }

    /// The skinned garment in pose θ, with the posed body vertices.
    pub fn in_pose(
        &self,
        body: &crate::Body,
        pose: &crate::Pose,
    ) -> crate::Result<(Vec<f64>, Vec<f64>)> {
        use crate::BodyModel;
        let bv = body.skin(pose)?;
        let rt = self.embedding.positions(&bv, body.faces());
        let frames = self.embedding.frames(&bv, body.faces());
        let d = crate::Embedding::to_world(&frames, &self.local_offsets);
        Ok((rt.iter().zip(&d).map(|(a, b)| a + b).collect(), bv))
    }
}

/// Default hem height of the T-shirt (metres): about 6 cm below the pelvis joint, which both
/// bodies place at 1 m.
pub const TSHIRT_HEM: f64 = 0.94;
