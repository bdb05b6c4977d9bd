//! Error values of the body crate.

use thiserror::Error;

/// What can go wrong with a body, a pose or an embedding.
#[derive(Debug, Error)]
pub enum BodyError {
    /// A pose vector of the wrong length or with non-finite values.
    #[error("bad pose: {0}")]
    Pose(String),
    /// Array sizes disagree.
    #[error("size mismatch: {0}")]
    Size(String),
    /// Meshing or binding failed.
    #[error("{0}")]
    Build(String),
    /// Mesh error.
    #[error(transparent)]
    Mesh(#[from] coerce_mesh::MeshError),
}
