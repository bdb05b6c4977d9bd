//! The default realistic body: the MakeHuman "hm08" base mesh (CC0) with the game_engine rig's
//! skinning weights (CC0), as extracted by `tools/makehuman/extract.py` into
//! `data/makehuman/` and compiled into the library (nothing is read or downloaded at run time).
//!
//! The mesh (13 380 vertices, 26 756 triangles, closed) is in metres, y up, facing +z, with
//! its pelvis joint at (0, 1, 0) like the procedural body's. The game_engine bones are merged
//! into the twelve joints of [`Skeleton::upper_body`] (legs into the pelvis, the spine's lower
//! two bones into `spine`, the head into `neck`, the fingers into the wrists), each joint at
//! the centre of the base mesh's joint cube. The pose vector θ has the same twenty degrees of
//! freedom, names, order and meaning as the procedural body's (see [`crate::skeleton`]), with
//! these differences that the mesh's bind pose (an A-pose) brings:
//!
//! - θ = 0 raises the arms from the bind pose's ≈ 50° to 20° below horizontal (the T-shirt's
//!   sleeve angle), by a fixed rotation of each shoulder about z;
//! - the shoulder twist turns about the upper arm's own axis, and the elbow flexes about the
//!   normal of the plane of upper arm and forearm (the forearm is bent by `β` ≈ 45° in the bind
//!   pose), both taken from the mesh and mirrored for the right side;
//! - the elbow's range is `−β + 0.05 … 2.2 − β`: from almost straight to 2.2 rad of flexion.

use crate::rigged::{RiggedBody, SkinWeights};
use crate::skeleton::{UpperBodyGeometry, TORSO};
use crate::{BodyError, Result, Skeleton};
use glam::{DAffine3, DVec3};
use serde::Deserialize;

const BODY_OBJ: &str = include_str!("../data/makehuman/body.obj");
const SKIN_JSON: &str = include_str!("../data/makehuman/skin.json");

/// The sleeve angle below horizontal that θ = 0 gives the upper arms.
const NEUTRAL_ARM_ANGLE: f64 = 20.0 * std::f64::consts::PI / 180.0;

#[derive(Deserialize)]
struct SkinFile {
    joints: Vec<JointFile>,
    weights: Vec<Vec<f64>>,
}

#[derive(Deserialize)]
struct JointFile {
    name: String,
    parent: Option<usize>,
    head: [f64; 3],
}

/// Builds the MakeHuman body.
pub fn makehuman() -> Result<RiggedBody> {
    let obj = coerce_mesh::obj::parse_obj(BODY_OBJ, "data/makehuman/body.obj")?;
    let skin: SkinFile = serde_json::from_str(SKIN_JSON)
        .map_err(|e| BodyError::Build(format!("data/makehuman/skin.json: {e}")))?;
    let heads: Vec<DVec3> = skin.joints.iter().map(|j| DVec3::from(j.head)).collect();
    let (skeleton, names) = skeleton(&skin.joints, &heads)?;
    // the file's joint order → the skeleton's
    let to_sk: Vec<usize> = names
        .iter()
        .map(|n| skeleton.joint(n).expect("built from the same names"))
        .collect();
    let weights: SkinWeights = skin
        .weights
        .iter()
        .map(|w| {
            let pairs: Vec<(usize, f64)> = w
                .chunks_exact(2)
                .map(|c| {
                    (
                        to_sk.get(c[0] as usize).copied().unwrap_or(usize::MAX),
                        c[1],
                    )
                })
                .collect();
            let s: f64 = pairs.iter().map(|p| p.1).sum();
            pairs.into_iter().map(|(j, v)| (j, v / s)).collect()
        })
        .collect();
    let mut bind = vec![DAffine3::IDENTITY; skeleton.joints.len()];
    for (k, h) in heads.iter().enumerate() {
        bind[to_sk[k]] = DAffine3::from_translation(*h);
    }
    RiggedBody::new(skeleton, obj.positions, obj.faces, weights, &bind, &TORSO)
}

/// The skeleton of the module table, from the joint heads of the file.
fn skeleton(joints: &[JointFile], heads: &[DVec3]) -> Result<(Skeleton, Vec<String>)> {
    let idx = |n: &str| {
        joints
            .iter()
            .position(|j| j.name == n)
            .ok_or_else(|| BodyError::Build(format!("skin.json has no joint {n}")))
    };
    let head = |n: &str| idx(n).map(|k| heads[k]);
    let offset = |n: &str| -> Result<DVec3> {
        let k = idx(n)?;
        let p = joints[k]
            .parent
            .ok_or_else(|| BodyError::Build(format!("joint {n} has no parent")))?;
        Ok(heads[k] - heads[p])
    };
    let arm = |side: &str| -> Result<[DVec3; 4]> {
        Ok([
            offset(&format!("{side}_clavicle"))?,
            offset(&format!("{side}_shoulder"))?,
            offset(&format!("{side}_elbow"))?,
            offset(&format!("{side}_wrist"))?,
        ])
    };
    // left-arm geometry; the right side mirrors its axes
    let upper = head("l_elbow")? - head("l_shoulder")?;
    let fore = head("l_wrist")? - head("l_elbow")?;
    let bind_drop = (-upper.y).atan2(upper.x.hypot(upper.z));
    let bent = upper.angle_between(fore);
    let g = UpperBodyGeometry {
        pelvis: head("pelvis")?,
        trunk: [offset("spine")?, offset("chest")?, offset("neck")?],
        arms: [arm("l")?, arm("r")?],
        shoulder_rest: bind_drop - NEUTRAL_ARM_ANGLE,
        twist_axis: upper.normalize(),
        elbow_axis: upper.cross(fore).normalize(),
        elbow_range: (-bent + 0.05, 2.2 - bent),
    };
    let names = joints.iter().map(|j| j.name.clone()).collect();
    Ok((Skeleton::upper_body_with(&g), names))
}
