//! The built-in procedural mannequin: primitives on the [`Skeleton::upper_body`] joints, meshed
//! once in the neutral pose by surface nets (then projected onto the zero level set), with
//! linear blend skinning weights from the per-joint distances.

use crate::shape::{Primitive, Shape};
use crate::{BodyError, BodyModel, Pose, Result, Skeleton};
use glam::{DAffine3, DVec3};

/// The procedural body.
#[derive(Clone, Debug)]
pub struct ProceduralBody {
    skeleton: Skeleton,
    shape: Shape,
    /// Neutral-pose surface vertices (flat).
    rest_vertices: Vec<f64>,
    faces: Vec<[usize; 3]>,
    /// Up to four `(joint, weight)` per vertex.
    weights: Vec<Vec<(usize, f64)>>,
    rest_inv: Vec<DAffine3>,
}

/// A body in one pose: joint transforms and their inverses, for fast SDF queries.
pub struct PosedBody<'a> {
    body: &'a ProceduralBody,
    fwd: Vec<DAffine3>,
    inv: Vec<DAffine3>,
}

impl PosedBody<'_> {
    /// Signed distance (negative inside) and gradient.
    pub fn sdf(&self, p: DVec3) -> (f64, DVec3) {
        self.body.shape.sdf(&self.fwd, &self.inv, p)
    }
    /// Joint transforms.
    pub fn transforms(&self) -> &[DAffine3] {
        &self.fwd
    }
    /// Their inverses (world → joint frame).
    pub fn inverses(&self) -> &[DAffine3] {
        &self.inv
    }
}

fn default_shape(s: &Skeleton) -> Shape {
    let j = |n: &str| s.joint(n).expect("joint");
    let e = |c: [f64; 3], r: [f64; 3]| Primitive::Ellipsoid {
        c: c.into(),
        r: r.into(),
    };
    let cap = |a: [f64; 3], b: [f64; 3], ra: f64, rb: f64| Primitive::Capsule {
        a: a.into(),
        b: b.into(),
        ra,
        rb,
    };
    let mut parts = vec![
        (j("pelvis"), e([0.0, -0.03, 0.0], [0.17, 0.13, 0.11])),
        (j("spine"), e([0.0, 0.08, 0.0], [0.145, 0.13, 0.10])),
        (j("chest"), e([0.0, 0.06, 0.005], [0.165, 0.15, 0.11])),
        (
            j("chest"),
            cap([-0.15, 0.135, -0.01], [0.15, 0.135, -0.01], 0.06, 0.06),
        ),
        (
            j("neck"),
            cap([0.0, -0.02, 0.0], [0.0, 0.09, 0.01], 0.055, 0.05),
        ),
        (j("neck"), e([0.0, 0.20, 0.02], [0.085, 0.11, 0.095])),
    ];
    for (side, sx) in [("l", 1.0), ("r", -1.0)] {
        let sh = j(&format!("{side}_shoulder"));
        let el = j(&format!("{side}_elbow"));
        parts.push((sh, e([sx * 0.03, 0.005, 0.0], [0.075, 0.06, 0.062])));
        parts.push((
            sh,
            cap([0.0, 0.0, 0.0], [sx * 0.28, 0.0, 0.0], 0.052, 0.040),
        ));
        parts.push((
            el,
            cap([0.0, 0.0, 0.0], [sx * 0.25, 0.0, 0.0], 0.038, 0.028),
        ));
        parts.push((el, e([sx * 0.32, 0.0, 0.0], [0.08, 0.025, 0.045])));
    }
    Shape { parts, blend: 0.03 }
}

/// The joint transforms of the neutral pose and their inverses.
type Frames<'a> = (&'a [DAffine3], &'a [DAffine3]);

/// The surface of `shape` in the neutral pose (`fwd`, `inv`), meshed by surface nets on a
/// grid of spacing `h` over the body's box, each vertex projected onto the zero level set,
/// the faces oriented outwards.
fn mesh_shape(shape: &Shape, (fwd, inv): Frames, h: f64) -> Result<(Vec<f64>, Vec<[usize; 3]>)> {
    let (lo, hi) = (DVec3::new(-0.95, 0.75, -0.22), DVec3::new(0.95, 1.85, 0.22));
    let dims = ((hi - lo) / h).ceil().as_uvec3() + glam::UVec3::splat(1);
    let shape_nd =
        fast_surface_nets::ndshape::RuntimeShape::<u32, 3>::new([dims.x, dims.y, dims.z]);
    let mut field = vec![0f32; (dims.x * dims.y * dims.z) as usize];
    for z in 0..dims.z {
        for y in 0..dims.y {
            for x in 0..dims.x {
                let p = lo + h * DVec3::new(x as f64, y as f64, z as f64);
                let idx = (x + dims.x * (y + dims.y * z)) as usize;
                field[idx] = shape.sdf(fwd, inv, p).0 as f32;
            }
        }
    }
    let mut buf = fast_surface_nets::SurfaceNetsBuffer::default();
    fast_surface_nets::surface_nets(
        &field,
        &shape_nd,
        [0; 3],
        [dims.x - 1, dims.y - 1, dims.z - 1],
        &mut buf,
    );
    if buf.indices.is_empty() {
        return Err(BodyError::Build("surface nets produced no surface".into()));
    }
    let mut verts = Vec::with_capacity(buf.positions.len() * 3);
    for q in &buf.positions {
        let mut p = lo + h * DVec3::new(q[0] as f64, q[1] as f64, q[2] as f64);
        for _ in 0..4 {
            let (d, g) = shape.sdf(fwd, inv, p);
            p -= d * g / g.length_squared().max(1e-12);
        }
        verts.extend_from_slice(&[p.x, p.y, p.z]);
    }
    let mut faces: Vec<[usize; 3]> = buf
        .indices
        .chunks_exact(3)
        .map(|t| [t[0] as usize, t[1] as usize, t[2] as usize])
        .collect();
    // orient outwards: compare with the SDF gradient at the centroid
    let mut outward = 0i64;
    for t in &faces {
        let v = |k: usize| DVec3::new(verts[3 * t[k]], verts[3 * t[k] + 1], verts[3 * t[k] + 2]);
        let nrm = (v(1) - v(0)).cross(v(2) - v(0));
        let g = shape.sdf(fwd, inv, (v(0) + v(1) + v(2)) / 3.0).1;
        outward += if nrm.dot(g) > 0.0 { 1 } else { -1 };
    }
    if outward < 0 {
        for t in &mut faces {
            t.swap(1, 2);
        }
    }
    Ok((verts, faces))
}

/// Linear-blend-skinning weights of every vertex: the four joints whose parts are nearest,
/// weighted by `exp(−(d − d_min) / 1.5 cm)` and normalized.
fn skinning_weights(
    shape: &Shape,
    inv: &[DAffine3],
    verts: &[f64],
    nj: usize,
) -> Vec<Vec<(usize, f64)>> {
    (0..verts.len() / 3)
        .map(|i| {
            let p = DVec3::new(verts[3 * i], verts[3 * i + 1], verts[3 * i + 2]);
            let d = shape.joint_distances(inv, p, nj);
            let dmin = d.iter().cloned().fold(f64::INFINITY, f64::min);
            let mut w: Vec<(usize, f64)> = d
                .iter()
                .enumerate()
                .filter(|(_, v)| v.is_finite())
                .map(|(j, v)| (j, (-(v - dmin) / 0.015).exp()))
                .collect();
            w.sort_by(|a, b| b.1.partial_cmp(&a.1).unwrap());
            w.truncate(4);
            let s: f64 = w.iter().map(|x| x.1).sum();
            w.iter().map(|&(j, v)| (j, v / s)).collect()
        })
        .collect()
}

impl ProceduralBody {
    /// Builds the default mannequin, meshed at grid spacing `h` (metres; 0.012 gives about
    /// 20 k triangles, 0.02 suits tests).
    pub fn new(h: f64) -> Result<Self> {
        if !(h > 0.002 && h < 0.1) {
            return Err(BodyError::Build(format!(
                "mesh spacing {h} outside (0.002, 0.1) m"
            )));
        }
        let skeleton = Skeleton::upper_body();
        let shape = default_shape(&skeleton);
        let neutral = Pose::neutral(&skeleton);
        let fwd = skeleton.transforms(&neutral)?;
        let inv: Vec<DAffine3> = fwd.iter().map(|t| t.inverse()).collect();
        let (rest_vertices, faces) = mesh_shape(&shape, (&fwd, &inv), h)?;
        let weights = skinning_weights(&shape, &inv, &rest_vertices, skeleton.joints.len());
        Ok(ProceduralBody {
            skeleton,
            shape,
            rest_vertices,
            faces,
            weights,
            rest_inv: inv,
        })
    }

    /// The body in pose θ, for repeated SDF queries.
    pub fn posed(&self, pose: &Pose) -> Result<PosedBody<'_>> {
        let fwd = self.skeleton.transforms(pose)?;
        let inv = fwd.iter().map(|t| t.inverse()).collect();
        Ok(PosedBody {
            body: self,
            fwd,
            inv,
        })
    }

    /// Distances of `points` to the union of the torso's primitives (pelvis, spine, chest) in
    /// pose θ.
    pub fn torso_distances(&self, pose: &Pose, points: &[DVec3]) -> Result<Vec<f64>> {
        let inv: Vec<DAffine3> = self
            .skeleton
            .transforms(pose)?
            .iter()
            .map(|t| t.inverse())
            .collect();
        let torso: Vec<usize> = crate::skeleton::TORSO
            .iter()
            .filter_map(|n| self.skeleton.joint(n))
            .collect();
        Ok(points
            .iter()
            .map(|&p| {
                self.shape
                    .parts
                    .iter()
                    .filter(|(j, _)| torso.contains(j))
                    .map(|(j, prim)| prim.eval(inv[*j].transform_point3(p)).0)
                    .fold(f64::INFINITY, f64::min)
            })
            .collect())
    }

    /// Neutral-pose surface vertices.
    pub fn rest_vertices(&self) -> &[f64] {
        &self.rest_vertices
    }

    /// The implicit shape.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    /// Skinning weights of every surface vertex.
    pub fn weights(&self) -> &[Vec<(usize, f64)>] {
        &self.weights
    }

    /// Linear blend skinning with given joint transforms.
    pub fn skin_with(&self, fwd: &[DAffine3]) -> Vec<f64> {
        let m = crate::rigged::skinning_matrices(fwd, &self.rest_inv);
        crate::rigged::blend(&self.rest_vertices, &self.weights, &m)
    }
}

impl BodyModel for ProceduralBody {
    fn skeleton(&self) -> &Skeleton {
        &self.skeleton
    }
    fn faces(&self) -> &[[usize; 3]] {
        &self.faces
    }
    fn skin(&self, pose: &Pose) -> Result<Vec<f64>> {
        Ok(self.skin_with(&self.skeleton.transforms(pose)?))
    }
    fn sdf(&self, pose: &Pose, p: DVec3) -> (f64, DVec3) {
        match self.posed(pose) {
            Ok(b) => b.sdf(p),
            Err(_) => (f64::NAN, DVec3::ZERO),
        }
    }
}
