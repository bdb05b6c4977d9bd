//! A triangle mesh rigged to a [`Skeleton`]: the body `B(θ)` of Sec. 2 as linear blend
//! skinning, `x_i(θ) = Σ_j w_ij T_j(θ) T_j(bind)⁻¹ x̄_i`, with `x̄` the bind-pose vertices and
//! `T_j` the joints' world transforms ([`Skeleton::transforms`]); its contact level set is the
//! exact signed distance to the skinned mesh ([`MeshSdf`]).

use crate::mesh_sdf::MeshSdf;
use crate::{BodyError, Pose, Result, Skeleton};
use glam::{DAffine3, DVec3};

/// Up to four `(joint, weight)` pairs per vertex, summing to one.
pub type SkinWeights = Vec<Vec<(usize, f64)>>;

/// The per-joint skinning matrices `T_j(θ) T_j(bind)⁻¹` (bind → posed) from the joints' world
/// transforms `fwd` and the inverses of their bind transforms.
pub fn skinning_matrices(fwd: &[DAffine3], bind_inv: &[DAffine3]) -> Vec<DAffine3> {
    fwd.iter().zip(bind_inv).map(|(t, b)| *t * *b).collect()
}

/// Linear blend skinning of `vertices` (flat) with per-joint matrices `m` (bind → posed).
pub fn blend(vertices: &[f64], weights: &[Vec<(usize, f64)>], m: &[DAffine3]) -> Vec<f64> {
    let mut out = Vec::with_capacity(vertices.len());
    for (i, w) in weights.iter().enumerate() {
        let p = DVec3::new(vertices[3 * i], vertices[3 * i + 1], vertices[3 * i + 2]);
        let q = w.iter().fold(DVec3::ZERO, |acc, &(j, wt)| {
            acc + wt * m[j].transform_point3(p)
        });
        out.extend_from_slice(&[q.x, q.y, q.z]);
    }
    out
}

/// Dual-quaternion skinning (Kavan et al. 2008) of `vertices` with rigid per-joint matrices
/// `m`: the joints' unit dual quaternions blended by the weights (each on the hemisphere of the
/// vertex's heaviest joint), normalized, applied as a rotation and a translation. It keeps the
/// volume that linear blending loses where a joint twists (the candy wrapper).
pub fn blend_dual_quaternion(
    vertices: &[f64],
    weights: &[Vec<(usize, f64)>],
    m: &[DAffine3],
) -> Vec<f64> {
    use glam::DQuat;
    let dq: Vec<(DQuat, DQuat)> = m
        .iter()
        .map(|a| {
            let r = DQuat::from_mat3(&a.matrix3).normalize();
            let t = a.translation;
            (r, DQuat::from_xyzw(t.x, t.y, t.z, 0.0) * r * 0.5)
        })
        .collect();
    let mut out = Vec::with_capacity(vertices.len());
    for (i, w) in weights.iter().enumerate() {
        let p = DVec3::new(vertices[3 * i], vertices[3 * i + 1], vertices[3 * i + 2]);
        let pivot = w
            .iter()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .map_or(DQuat::IDENTITY, |&(j, _)| dq[j].0);
        let (mut br, mut bd) = (
            DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0),
            DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0),
        );
        for &(j, wt) in w {
            let s = if dq[j].0.dot(pivot) < 0.0 { -wt } else { wt };
            br = br + dq[j].0 * s;
            bd = bd + dq[j].1 * s;
        }
        let n = br.length();
        let (cr, cd) = (br * (1.0 / n), bd * (1.0 / n));
        let t = cd * cr.conjugate() * 2.0;
        let q = cr * p + DVec3::new(t.x, t.y, t.z);
        out.extend_from_slice(&[q.x, q.y, q.z]);
    }
    out
}

/// A rigged mesh body.
#[derive(Clone, Debug)]
pub struct RiggedBody {
    skeleton: Skeleton,
    bind_vertices: Vec<f64>,
    faces: Vec<[usize; 3]>,
    weights: SkinWeights,
    bind_inv: Vec<DAffine3>,
    /// Surface vertices whose largest weight is on a torso joint, for the pose sampler.
    torso_faces: Vec<[usize; 3]>,
    /// Neutral-pose vertices (θ = 0), cached.
    neutral: Vec<f64>,
}

impl RiggedBody {
    /// A rigged body from its skeleton, bind-pose vertices (flat), outward-oriented faces,
    /// weights, and the joints' bind-pose world transforms; `torso` names the joints whose
    /// surface the pose sampler keeps the arms out of.
    pub fn new(
        skeleton: Skeleton,
        bind_vertices: Vec<f64>,
        faces: Vec<[usize; 3]>,
        weights: SkinWeights,
        bind: &[DAffine3],
        torso: &[&str],
    ) -> Result<RiggedBody> {
        let n = bind_vertices.len() / 3;
        let nj = skeleton.joints.len();
        if weights.len() != n || bind.len() != nj {
            return Err(BodyError::Size(format!(
                "{} weight lists for {n} vertices, {} bind transforms for {nj} joints",
                weights.len(),
                bind.len()
            )));
        }
        if let Some(t) = faces.iter().find(|t| t.iter().any(|&i| i >= n)) {
            return Err(BodyError::Size(format!("face {t:?} beyond {n} vertices")));
        }
        for (i, w) in weights.iter().enumerate() {
            let s: f64 = w.iter().map(|x| x.1).sum();
            if w.is_empty()
                || w.iter().any(|&(j, v)| j >= nj || !(v >= 0.0))
                || (s - 1.0).abs() > 1e-9
            {
                return Err(BodyError::Build(format!(
                    "vertex {i}: skinning weights {w:?} must be non-negative on known joints and sum to 1"
                )));
            }
        }
        let torso_j: Vec<usize> = torso.iter().filter_map(|n| skeleton.joint(n)).collect();
        let dominant = |v: usize| {
            weights[v]
                .iter()
                .max_by(|a, b| a.1.total_cmp(&b.1))
                .map(|x| x.0)
        };
        let torso_faces = faces
            .iter()
            .filter(|t| {
                t.iter()
                    .all(|&v| dominant(v).is_some_and(|j| torso_j.contains(&j)))
            })
            .copied()
            .collect();
        let mut body = RiggedBody {
            bind_inv: bind.iter().map(|t| t.inverse()).collect(),
            skeleton,
            bind_vertices,
            faces,
            weights,
            torso_faces,
            neutral: Vec::new(),
        };
        body.neutral = body.skin_pose(&Pose::neutral(&body.skeleton))?;
        Ok(body)
    }

    /// The skeleton.
    pub fn skeleton(&self) -> &Skeleton {
        &self.skeleton
    }

    /// Triangles.
    pub fn faces(&self) -> &[[usize; 3]] {
        &self.faces
    }

    /// Skinning weights.
    pub fn weights(&self) -> &[Vec<(usize, f64)>] {
        &self.weights
    }

    /// Bind-pose vertices (the mesh as it was modelled).
    pub fn bind_vertices(&self) -> &[f64] {
        &self.bind_vertices
    }

    /// The joints' bind-pose world transforms.
    pub fn bind_transforms(&self) -> Vec<DAffine3> {
        self.bind_inv.iter().map(|t| t.inverse()).collect()
    }

    /// Vertices in the neutral pose θ = 0.
    pub fn neutral_vertices(&self) -> &[f64] {
        &self.neutral
    }

    /// Vertices in pose θ (linear blend skinning).
    pub fn skin_pose(&self, pose: &Pose) -> Result<Vec<f64>> {
        Ok(self.skin_with(&self.skeleton.transforms(pose)?))
    }

    /// Vertices for given joint world transforms.
    pub fn skin_with(&self, fwd: &[DAffine3]) -> Vec<f64> {
        let m = skinning_matrices(fwd, &self.bind_inv);
        blend(&self.bind_vertices, &self.weights, &m)
    }

    /// Vertices in pose θ by dual-quaternion skinning ([`blend_dual_quaternion`]), for
    /// comparison; the simulator and the data sets use linear blend skinning.
    pub fn skin_pose_dual_quaternion(&self, pose: &Pose) -> Result<Vec<f64>> {
        let m = skinning_matrices(&self.skeleton.transforms(pose)?, &self.bind_inv);
        Ok(blend_dual_quaternion(
            &self.bind_vertices,
            &self.weights,
            &m,
        ))
    }

    /// The signed distance to the body in pose θ.
    pub fn posed(&self, pose: &Pose) -> Result<MeshSdf> {
        MeshSdf::new(&self.skin_pose(pose)?, &self.faces)
    }

    /// Signed distances of `points` to the torso's surface alone (open at the neck, the arms
    /// and the waist; the sign is that of the nearest feature's pseudo-normal).
    pub fn torso_distances(&self, pose: &Pose, points: &[DVec3]) -> Result<Vec<f64>> {
        let sdf = MeshSdf::new(&self.skin_pose(pose)?, &self.torso_faces)?;
        Ok(points.iter().map(|&p| sdf.eval(p).0).collect())
    }
}
