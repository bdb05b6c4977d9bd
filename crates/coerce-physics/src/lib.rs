//! # coerce-physics
//!
//! The two differentiable physics layers of the paper, usable on any triangle mesh:
//!
//! - [`inextensible`]: the SOCP projection that keeps every edge within `(1 + ε)` of its rest
//!   length (Eq. 1), solved by our own interior-point method, with its exact vector–Jacobian
//!   product (Eq. 7–11, Appendix A) and a Clarabel reference;
//! - [`quasistatic`] (Sec. 5–6.2): springs plus zero-length springs to the prediction,
//!   minimized by Newton's method, with adjoint gradients for r̂, μ and μ_i.
//!
//! Positions are flat `[f64]` slices of length `3n`. Layers are built once per mesh and are
//! `Sync`: apply them to many predictions in parallel.

pub mod bench;
pub mod error;
pub mod inextensible;
pub mod linalg;
pub mod quasistatic;
pub mod springs;

pub use error::{PhysicsError, Result};
pub use inextensible::{
    InextensibilityLayer, InextensibleParams, InextensibleSolution, InextensibleStats,
};
pub use quasistatic::{Mu, QuasistaticLayer, QuasistaticParams, QuasistaticSolution};
