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
//!
//! Both layers from one's own code (this is the README's example, compiled and run as a test):
//!
//! ```
//! use coerce_physics::bench::{grid_sheet, smooth_displacement};
//! use coerce_physics::{InextensibilityLayer, InextensibleParams};
//! use coerce_physics::{Mu, QuasistaticLayer, QuasistaticParams};
//!
//! // a rest mesh (any triangle mesh: positions and faces), and a prediction of it
//! let (rest_positions, faces) = grid_sheet(12, 10, 0.05);
//! let r_hat = smooth_displacement(&rest_positions, 0.55, 0.2, 1);
//! let density = 0.15; // kg/m²: masses are density × one third of the adjacent rest areas
//!
//! let layer = InextensibilityLayer::from_rest_mesh(
//!     &rest_positions, &faces, density, InextensibleParams::default())?;
//! let sol = layer.forward(&r_hat)?;
//! assert!(sol.stats.max_violation <= 1e-9); // no edge beyond (1 + ε) its rest length
//! // the loss E = ½‖r* − r̂‖² and its gradient with respect to the prediction
//! let de_dr_star: Vec<f64> = sol.r_star.iter().zip(&r_hat).map(|(a, b)| a - b).collect();
//! let de_dr_hat = sol.vjp(&de_dr_star)?;
//! assert_eq!(de_dr_hat.len(), r_hat.len());
//! let _all = layer.forward_batch(&[r_hat.clone(), sol.r_star.clone()]);
//!
//! let qs = QuasistaticLayer::from_rest_mesh(
//!     &rest_positions, &faces, density, QuasistaticParams::default())?;
//! let sol = qs.forward(&r_hat, &Mu::Global(0.1))?;
//! let g = sol.vjp(&de_dr_star)?; // g.r_hat, g.mu (global μ), g.mu_i (per vertex)
//! assert!(g.r_hat.iter().all(|v| v.is_finite()) && g.mu.is_finite());
//! # Ok::<(), coerce_physics::PhysicsError>(())
//! ```

pub mod bench;
pub mod error;
pub mod inextensible;
pub mod linalg;
pub mod quasistatic;
pub mod springs;
pub mod status;
pub mod validate;

pub use error::{PhysicsError, Result};
pub use inextensible::{
    InextensibilityLayer, InextensibleParams, InextensibleSolution, InextensibleStats,
};
pub use quasistatic::{Mu, QuasistaticLayer, QuasistaticParams, QuasistaticSolution};
pub use status::SolverStatus;
