//! Poses: a deterministic sampler inside the joint limits that rejects arms deep inside the
//! torso, and smooth paths between poses.

use crate::{Body, BodyModel, Pose, Result};
use glam::DVec3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Checks a pose scale: a fraction of every joint's range, in [0, 1] (NaN refused).
pub fn check_scale(scale: f64) -> Result<()> {
    if !(0.0..=1.0).contains(&scale) {
        return Err(crate::BodyError::Pose(format!(
            "the pose scale must be in [0, 1] (a fraction of every joint's range), got {scale}"
        )));
    }
    Ok(())
}

/// Samples a pose with seed `seed`: every angle uniform in `scale` × its range (around the
/// neutral pose where the range contains it), rejecting poses whose elbows or wrists lie more
/// than 1 cm inside the torso.
pub fn sample_pose(body: &Body, seed: u64, scale: f64) -> Result<Pose> {
    check_scale(scale)?;
    let sk = body.skeleton();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let ends: Vec<usize> = ["l_elbow", "r_elbow", "l_wrist", "r_wrist"]
        .iter()
        .filter_map(|n| sk.joint(n))
        .collect();
    for _ in 0..1000 {
        let theta: Vec<f64> = sk
            .dofs
            .iter()
            .map(|d| {
                let (lo, hi) = (d.min.min(0.0) * scale, d.max.max(0.0) * scale);
                let (lo, hi) = (lo.max(d.min), hi.min(d.max));
                if hi > lo {
                    rng.random_range(lo..hi)
                } else {
                    lo
                }
            })
            .collect();
        let pose = Pose(theta);
        let t = sk.transforms(&pose)?;
        let points: Vec<DVec3> = ends.iter().map(|&j| t[j].translation).collect();
        if body
            .torso_distances(&pose, &points)?
            .iter()
            .all(|&d| d > -0.01)
        {
            return Ok(pose);
        }
    }
    Ok(Pose::neutral(sk))
}

/// The pose at `t ∈ [0, 1]` on the smooth path from `a` to `b`
/// (smoothstep easing: zero angular velocity at both ends).
pub fn path(a: &Pose, b: &Pose, t: f64) -> Pose {
    let t = t.clamp(0.0, 1.0);
    let s = t * t * (3.0 - 2.0 * t);
    Pose(a.0.iter().zip(&b.0).map(|(x, y)| x + s * (y - x)).collect())
}

/// A world point of a joint, for tests and rendering (its translation).
pub fn joint_position(body: &Body, pose: &Pose, joint: &str) -> Result<DVec3> {
    let sk = body.skeleton();
    let j = sk
        .joint(joint)
        .ok_or_else(|| crate::BodyError::Pose(format!("no joint {joint}")))?;
    Ok(sk.transforms(pose)?[j].translation)
}
