//! The body a garment hangs on: the procedural mannequin or the MakeHuman mesh, chosen by
//! [`BodyKind`], behind one type with the queries the simulator, the placement and the pose
//! sampler need.

use crate::mesh_sdf::MeshSdf;
use crate::procedural::PosedBody;
use crate::rigged::RiggedBody;
use crate::{BodyError, BodyModel, Pose, ProceduralBody, Result, Skeleton};
use coerce_mesh::garment::TShirtParams;
use glam::DVec3;

/// Which body to build.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum BodyKind {
    /// The procedural mannequin of capsules and ellipsoids (fast; for tests).
    #[default]
    Procedural,
    /// The CC0 MakeHuman base mesh with the game_engine rig's weights.
    MakeHuman,
}

impl BodyKind {
    /// Parses `procedural` or `makehuman`.
    pub fn parse(s: &str) -> Result<BodyKind> {
        match s {
            "procedural" => Ok(BodyKind::Procedural),
            "makehuman" => Ok(BodyKind::MakeHuman),
            _ => Err(BodyError::Build(format!(
                "unknown body model {s:?} (procedural or makehuman)"
            ))),
        }
    }

    /// The T-shirt pattern sized to this body: the default for the procedural body (chest
    /// circumference about 0.87 m); for the MakeHuman body (chest about 0.80 m, shoulder joints
    /// 2.2 cm closer to the centre) the body of the shirt 5 cm narrower in circumference less
    /// than the default's ease would give, and the shoulder points 2 cm further in.
    pub fn tshirt_params(self) -> TShirtParams {
        match self {
            BodyKind::Procedural => TShirtParams::default(),
            BodyKind::MakeHuman => TShirtParams {
                half_width: 0.235,
                shoulder_x: 0.195,
                ..TShirtParams::default()
            },
        }
    }

    /// The name [`BodyKind::parse`] reads.
    pub fn name(self) -> &'static str {
        match self {
            BodyKind::Procedural => "procedural",
            BodyKind::MakeHuman => "makehuman",
        }
    }
}

/// A body.
#[derive(Clone, Debug)]
pub enum Body {
    /// The procedural mannequin.
    Procedural(ProceduralBody),
    /// A rigged mesh (MakeHuman).
    Rigged(RiggedBody),
}

/// A body in one pose, for repeated signed-distance queries.
pub enum Posed<'a> {
    /// The procedural body's smooth implicit surface.
    Procedural(PosedBody<'a>),
    /// The exact distance to the skinned mesh.
    Mesh(Box<MeshSdf>),
}

impl Posed<'_> {
    /// Signed distance (negative inside) and its gradient.
    pub fn sdf(&self, p: DVec3) -> (f64, DVec3) {
        match self {
            Posed::Procedural(b) => b.sdf(p),
            Posed::Mesh(m) => m.eval(p),
        }
    }
}

impl Body {
    /// Builds body `kind`; `resolution` is the procedural body's mesh spacing (metres).
    pub fn new(kind: BodyKind, resolution: f64) -> Result<Body> {
        Ok(match kind {
            BodyKind::Procedural => Body::Procedural(ProceduralBody::new(resolution)?),
            BodyKind::MakeHuman => Body::Rigged(crate::makehuman::makehuman()?),
        })
    }

    /// The body in pose θ.
    pub fn posed(&self, pose: &Pose) -> Result<Posed<'_>> {
        Ok(match self {
            Body::Procedural(b) => Posed::Procedural(b.posed(pose)?),
            Body::Rigged(b) => Posed::Mesh(Box::new(b.posed(pose)?)),
        })
    }

    /// Surface vertices in the neutral pose θ = 0.
    pub fn neutral_vertices(&self) -> &[f64] {
        match self {
            Body::Procedural(b) => b.rest_vertices(),
            Body::Rigged(b) => b.neutral_vertices(),
        }
    }

    /// Signed distances of `points` to the torso alone in pose θ (the pose sampler keeps
    /// elbows and wrists out of it).
    pub fn torso_distances(&self, pose: &Pose, points: &[DVec3]) -> Result<Vec<f64>> {
        match self {
            Body::Procedural(b) => b.torso_distances(pose, points),
            Body::Rigged(b) => b.torso_distances(pose, points),
        }
    }
}

impl BodyModel for Body {
    fn skeleton(&self) -> &Skeleton {
        match self {
            Body::Procedural(b) => b.skeleton(),
            Body::Rigged(b) => b.skeleton(),
        }
    }
    fn faces(&self) -> &[[usize; 3]] {
        match self {
            Body::Procedural(b) => BodyModel::faces(b),
            Body::Rigged(b) => b.faces(),
        }
    }
    fn skin(&self, pose: &Pose) -> Result<Vec<f64>> {
        match self {
            Body::Procedural(b) => b.skin(pose),
            Body::Rigged(b) => b.skin_pose(pose),
        }
    }
    fn sdf(&self, pose: &Pose, p: DVec3) -> (f64, DVec3) {
        match self.posed(pose) {
            Ok(b) => b.sdf(p),
            Err(_) => (f64::NAN, DVec3::ZERO),
        }
    }
}
