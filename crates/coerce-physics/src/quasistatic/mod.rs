//! The quasistatic layer (Sections 5–6.2): the cloth equilibrium
//!
//! ```text
//! r* = argmin_r E(r),  E = Σ_edges ½ k_L (l − l̄)² + Σ_bending ½ k_B (l − l̄)²
//!                        + Σ_axial ½ k_A ‖(1−u) r_a + u r_b − (1−v) r_c − v r_d‖²
//!                        + Σ_i ½ μ_i m_i ‖r_i − r̂_i‖²,
//! ```
//!
//! found by Newton's method with a line search ([`newton`]), and its adjoint (Eq. 12–16):
//! with `η = H⁻¹ ∂E_loss/∂r*` (H the Hessian of E at r*),
//! `∂E_loss/∂r̂_i = μ_i m_i η_i`, `∂E_loss/∂μ_i = −m_i (r*_i − r̂_i)·η_i` and
//! `∂E_loss/∂μ = Σ_i ∂E_loss/∂μ_i` for a global μ.
//!
//! The backward pass uses the **exact** Hessian at the solution, which gives exact gradients
//! at a minimum; it falls back to the definiteness-fixed Hessian (an approximation, flagged in
//! [`QuasistaticGrad::exact_hessian`]) only if the exact one is not positive definite there.
//!
//! One concept per file: [`params`] (every tunable), `layer.rs` (the problem of one mesh: its
//! energy, gradient and Hessian), [`newton`] (the solver: driver, direction, line search),
//! `solution.rs` (the solution, its [`QuasistaticStats`], the adjoint), [`external`] (extra
//! potentials the simulator adds).

pub mod external;
mod layer;
pub(crate) mod newton;
pub mod params;
mod solution;

pub use crate::springs::{Curvature, EnergyTerms, Material, Stiffness};
pub use external::{Both, ExternalPotential};
pub use layer::{QuasistaticLayer, Start};
pub use params::{
    LinearSolver, NewtonMatrix, OnIterationLimit, Preconditioner, QuasistaticParams,
    IC_ITERATION_COST,
};
pub use solution::{AdjointSolve, QuasistaticGrad, QuasistaticSolution, QuasistaticStats};

/// The zero-length spring scalings.
#[derive(Clone, Debug, PartialEq)]
pub enum Mu {
    /// One μ for every vertex.
    Global(f64),
    /// One μ_i per vertex.
    PerVertex(Vec<f64>),
}
