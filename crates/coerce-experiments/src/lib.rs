//! # coerce-experiments
//!
//! What the `coerce` binary runs, as a library: the pipeline of `coerce demo` and `coerce
//! reproduce` ([`pipeline`]: data, a typed training [`plan`], [`evaluate`] with its
//! [`cache`], the [`report`] of Tables 1–4 and the figures), the benchmarks of the physics
//! layers ([`bench`]), the postprocess of mesh files ([`project`]), the statistics of a data
//! set ([`data_stats`]) and predictions of trained runs ([`runs`]).
//!
//! Long work reports through a [`Progress`] observer; nothing here prints.

pub mod bench;
pub mod cache;
pub mod data_stats;
pub mod evaluate;
pub mod export;
pub mod files;
pub mod pipeline;
pub mod plan;
pub mod progress;
pub mod project;
pub mod report;
pub mod runs;
pub mod views;

pub use progress::{Progress, Silent};

/// Errors of the experiments.
#[derive(Debug, thiserror::Error)]
pub enum ExperimentError {
    /// A physics layer failed.
    #[error(transparent)]
    Physics(#[from] coerce_physics::PhysicsError),
    /// The simulator or the data set.
    #[error(transparent)]
    Sim(#[from] coerce_sim::SimError),
    /// The network or its training.
    #[error(transparent)]
    Net(#[from] coerce_net::NetError),
    /// A mesh.
    #[error(transparent)]
    Mesh(#[from] coerce_mesh::MeshError),
    /// The body.
    #[error(transparent)]
    Body(#[from] coerce_body::BodyError),
    /// Rendering.
    #[error(transparent)]
    Render(#[from] coerce_render::RenderError),
    /// Reading or writing a file.
    #[error("{path}: {msg}")]
    Io {
        /// The file.
        path: String,
        /// What went wrong.
        msg: String,
    },
    /// Bad options or inputs.
    #[error("{0}")]
    Input(String),
}

impl ExperimentError {
    /// An I/O error about `path`.
    pub fn io(path: &std::path::Path, e: impl std::fmt::Display) -> Self {
        ExperimentError::Io {
            path: path.display().to_string(),
            msg: e.to_string(),
        }
    }
}

/// Result type of this crate.
pub type Result<T> = std::result::Result<T, ExperimentError>;
