//! # coerce-body
//!
//! The body of Sec. 2 (Fig. 1): an articulated upper-body skeleton with a fixed pelvis and a
//! pose vector θ of joint angles ([`skeleton`]); a built-in procedural mannequin made of
//! tapered capsules and ellipsoids blended by a smooth union, meshed once and skinned by linear
//! blend skinning ([`procedural`]); its signed distance and gradient in any pose ([`shape`]);
//! a pose sampler and smooth pose paths ([`sampler`]); and the cloth embedding that makes
//! r̃(θ) follow the skinned body, with per-vertex local frames ([`embedding`]).
//!
//! The default realistic body is the CC0 MakeHuman base mesh with its game_engine rig
//! ([`makehuman`]), a [`rigged::RiggedBody`] whose contact level set is the exact signed
//! distance to the skinned mesh ([`mesh_sdf`]); [`Body`] holds either. A user's own SMPL-family
//! model can be posed with its own joint rotations ([`smpl`]).

pub mod body;
pub mod embedding;
pub mod error;
pub mod makehuman;
pub mod mesh_sdf;
pub mod placement;
pub mod procedural;
pub mod rigged;
pub mod sampler;
pub mod shape;
pub mod skeleton;
pub mod smpl;

pub use body::{Body, BodyKind, Posed};
pub use embedding::Embedding;
pub use error::BodyError;
pub use procedural::ProceduralBody;
pub use skeleton::{Pose, Skeleton};

/// Result type of this crate.
pub type Result<T> = std::result::Result<T, BodyError>;

/// What the rest of the system needs from a body.
pub trait BodyModel: Sync {
    /// The skeleton (degrees of freedom, limits).
    fn skeleton(&self) -> &Skeleton;
    /// Triangles of the body surface.
    fn faces(&self) -> &[[usize; 3]];
    /// Surface vertex positions (flat) in pose θ.
    fn skin(&self, pose: &Pose) -> Result<Vec<f64>>;
    /// Signed distance (negative inside) and its gradient at `p` in pose θ.
    fn sdf(&self, pose: &Pose, p: glam::DVec3) -> (f64, glam::DVec3);
}
