//! The inextensibility layer (Sections 3–4): the projection of Eq. 1,
//!
//! ```text
//! r* = argmin_r Σ_i ½ k_i^z ‖r_i − r̂_i‖²   s.t.  ‖r_i − r_j‖ ≤ (1 + ε) L_ij  for every edge,
//! ```
//!
//! with `k_i^z` the lumped vertex mass, solved first by an active-set Newton method
//! (`active_set/`) and, where it cannot certify the answer, by our interior-point method
//! ([`ipm`]) and an active-set polish ([`polish`]); its exact derivative (Eq. 7–11) on the
//! active set ([`InextensibleSolution::vjp`]).
//!
//! One concept per file:
//!
//! | file | what |
//! |---|---|
//! | [`params`] | every tunable, documented defaults, `validate()` |
//! | `layer.rs` | the problem data of one mesh (edges, bounds, masses, scaled units) |
//! | `forward.rs` | the forward driver: active-set Newton, else working set or every edge, interior point, polish |
//! | `active_set/` | the active-set Newton method: the dual-ascent start (`guess.rs`), one KKT step (`step.rs`), the driver |
//! | `working_set.rs` | constraint generation on the edges near their bound |
//! | [`ipm`] | the interior point: residuals, the reduced system `M`, the Mehrotra step |
//! | [`polish`] | the augmented-Lagrangian polish, its KKT check, the multiplier refit, the tangent solve |
//! | `solution.rs` | the solution, its [`InextensibleStats`], the VJP and JVP |
//! | [`cone`] | the second-order cone `Q⁴`, Nesterov–Todd scaling |
//! | [`reference`] | Clarabel on the same problem, in both conic forms |
//!
//! The active-set Newton method answers most inputs (network outputs, smooth stretches, strong
//! stretches of the shirt up to about 50 %) in 3–8 factorizations on the pattern of the edges
//! near their bound, with no interior-point iteration; it gives up within a few steps where
//! the set does not settle (most edges active), and the interior point solves the problem.
//!
//! The interior point and the polish see only a working set of edges, those near
//! their bound at r̂ or after a cheap strain-limiting guess, and every other edge is checked at
//! the solution (constraint generation, [`WorkingSetParams`]). Most edges of a prediction are
//! far from their bound, so `M` over the working set is far sparser: on the `paper` shirt the
//! forward pass is 2.0–3.4× faster on network outputs, with the same optimum.
//!
//! Everything is done in scaled units (positions centred and divided by the mean edge bound,
//! `k^z` divided by its mean), so the answer does not depend on the units of length or on a
//! global scaling of `k^z`. The solver's progress is logged with `tracing` (interior-point
//! iterations and polish rounds at trace level, phases and their times at debug level).

mod active_set;
pub mod cone;
mod forward;
pub(crate) mod ipm;
mod layer;
pub mod params;
pub(crate) mod polish;
pub mod reference;
mod solution;
mod working_set;

pub use layer::InextensibilityLayer;
pub use params::{ActiveSetParams, InextensibleParams, IpmParams, PolishParams, WorkingSetParams};
pub use solution::{InextensibleSolution, InextensibleStats};
