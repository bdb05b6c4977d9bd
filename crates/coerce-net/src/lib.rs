//! # coerce-net
//!
//! The pixel-based cloth network of the paper (Sec. 2) and its training with the physics
//! priors (Secs. 4 and 6): [`pattern`] maps vertex values to per-panel images in pattern space
//! and back, [`model`] is the network (burn), [`prior`] runs the physics layers of a batch in
//! parallel and returns the loss and its gradient with respect to the prediction, and
//! [`train`] is the training loop with checkpoints.
//!
//! The network runs on burn's `flex` CPU backend by default; building with
//! `--features coerce-net/cuda` trains on CUDA GPU 0 instead (see [`device`]).

pub mod model;
pub mod pattern;
pub mod prior;
pub mod synthetic;
pub mod train;

pub use model::{ClothNet, MapTensors, NetConfig};
pub use pattern::PatternMap;

/// Errors of this crate.
#[derive(Debug, thiserror::Error)]
pub enum NetError {
    /// A physics layer failed.
    #[error(transparent)]
    Physics(#[from] coerce_physics::PhysicsError),
    /// Data-set or simulator problem.
    #[error(transparent)]
    Data(#[from] coerce_sim::SimError),
    /// Reading or writing files.
    #[error("{path}: {msg}")]
    Io {
        /// File.
        path: String,
        /// What went wrong.
        msg: String,
    },
    /// Bad configuration or input.
    #[error("{0}")]
    Input(String),
    /// Training produced a non-finite loss or validation score; nothing of that epoch was
    /// saved.
    #[error("training stopped: {0}")]
    NonFinite(String),
    /// A run folder's checkpoint is missing, corrupt, inconsistent or of another run.
    #[error("{path}: {msg}")]
    Checkpoint {
        /// The run folder or file.
        path: String,
        /// What is wrong, and what to do.
        msg: String,
    },
}

/// Result type of this crate.
pub type Result<T> = std::result::Result<T, NetError>;

/// The backend chosen at build time: CUDA GPU 0 with the `cuda` feature, else the `flex` CPU
/// backend (the default feature).
fn base_device() -> burn::prelude::Device {
    #[cfg(feature = "cuda")]
    {
        burn::prelude::Device::cuda(0)
    }
    #[cfg(not(feature = "cuda"))]
    {
        burn::prelude::Device::flex()
    }
}

/// The training device (see [`base_device`]) with autodiff, in single precision, or in
/// double precision with `f64` (a process-wide choice, made by the first call: a later call
/// asking for the other precision is an error).
pub fn device(f64: bool) -> Result<burn::prelude::Device> {
    static PRECISION: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let mut d = base_device().autodiff();
    let chosen = *PRECISION.get_or_init(|| {
        if f64 {
            d.configure(burn::tensor::FloatDType::F64).is_ok()
        } else {
            false
        }
    });
    if chosen != f64 {
        return Err(NetError::Input(format!(
            "this process already trains in {}",
            if chosen { "f64" } else { "f32" }
        )));
    }
    Ok(d)
}
