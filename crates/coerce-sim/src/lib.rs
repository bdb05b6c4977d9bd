//! # coerce-sim
//!
//! The simulator that generates ground truth: backward Euler on the
//! spring material of `coerce-physics`, written as the minimization of the incremental
//! potential
//!
//! ```text
//! x_{n+1} = argmin_x Σ_i m_i/(2 dt²) ‖x_i − (x_n + dt v_n + dt² g)_i‖² + E_springs(x) + E_contact(x)
//! ```
//!
//! which is exactly the quasistatic solve of Sec. 5 with zero-length springs of scaling
//! `μ = 1/dt²` towards `x_n + dt v_n + dt² g`, plus a contact penalty ([`contact`]). Each step
//! then limits strain to `(1 + ε)` (the inextensibility limit of the postprocess, as in
//! Bridson et al. 2002 and Provot 1995), projects vertices out of the body, and applies
//! Coulomb friction to the contact velocities ([`step`]).

pub mod contact;
pub mod data;
pub mod sample;
pub mod selfcollision;
pub mod step;
pub mod strain;

pub use contact::{BodyContact, Sdf, Sphere};
pub use sample::{SampleParams, SampleStats, Scene};
pub use selfcollision::SelfRepulsion;
pub use step::{ClothSim, SimParams, StepStats, Stepping};

/// Errors of the simulator.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// A solver inside a step failed.
    #[error(transparent)]
    Physics(#[from] coerce_physics::PhysicsError),
    /// Bad parameters or inputs.
    #[error("{0}")]
    Input(String),
}

/// Result type of this crate.
pub type Result<T> = std::result::Result<T, SimError>;
