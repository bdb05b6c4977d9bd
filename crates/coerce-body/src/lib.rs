//! # coerce-body
//!
//! The body of Sec. 2 (Fig. 1): an articulated upper-body skeleton with a fixed pelvis and a
//! pose vector θ of joint angles ([`skeleton`]); a built-in procedural mannequin made of
//! tapered capsules and ellipsoids blended by a smooth union, meshed once and skinned by linear
//! blend skinning ([`procedural`]); its signed distance and gradient in any pose ([`shape`]);
//! a pose sampler and smooth pose paths ([`sampler`]); and the cloth embedding that makes
//! r̃(θ) follow the skinned body, with per-vertex local frames ([`embedding`]).
//!
//! Other body sources (a realistic mesh with its own rig) implement [`BodyModel`].

pub mod embedding;
pub mod error;
pub mod placement;
pub mod procedural;
pub mod sampler;
pub mod shape;
pub mod skeleton;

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
