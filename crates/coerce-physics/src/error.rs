//! Error values of the physics layers.

use thiserror::Error;

/// What can go wrong in a physics layer.
#[derive(Debug, Error)]
pub enum PhysicsError {
    /// An input array has the wrong length.
    #[error("size mismatch: {0}")]
    Size(String),
    /// An input contains NaN or infinity.
    #[error("non-finite input: {0}")]
    NonFinite(String),
    /// A parameter is out of its domain.
    #[error("invalid parameter: {0}")]
    Param(String),
    /// The mesh cannot be used.
    #[error(transparent)]
    Mesh(#[from] coerce_mesh::MeshError),
    /// A solver stopped without meeting its tolerances.
    #[error("{solver} did not converge after {iterations} iterations (residual {residual:.3e}): {status}")]
    NotConverged {
        /// Which solver.
        solver: &'static str,
        /// Why it stopped (never a success variant).
        status: crate::SolverStatus,
        /// Iterations done.
        iterations: usize,
        /// Final residual (solver-specific, relative).
        residual: f64,
    },
    /// The reference solver (Clarabel) failed.
    #[error("reference solver failed: {0}")]
    Reference(String),
    /// A sparse factorization failed (matrix not positive definite).
    #[error("factorization failed: {0}")]
    Factorization(String),
}

impl PhysicsError {
    /// The solver status of a [`PhysicsError::NotConverged`], `None` for other errors.
    pub fn status(&self) -> Option<crate::SolverStatus> {
        match self {
            PhysicsError::NotConverged { status, .. } => Some(*status),
            _ => None,
        }
    }
}

/// Result type of this crate.
pub type Result<T> = std::result::Result<T, PhysicsError>;

/// Checks that `x` has `n` entries, all finite.
pub fn check_input(name: &str, x: &[f64], n: usize) -> Result<()> {
    if x.len() != n {
        return Err(PhysicsError::Size(format!(
            "{name} has {} numbers, expected {n}",
            x.len()
        )));
    }
    if let Some(k) = x.iter().position(|v| !v.is_finite()) {
        return Err(PhysicsError::NonFinite(format!("{name}[{k}] = {}", x[k])));
    }
    Ok(())
}
