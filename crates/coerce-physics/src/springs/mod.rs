//! The spring material of Sec. 5 (Fig. 6), shared by the quasistatic layer and the simulator:
//! edge springs, bending springs on the fictitious edge across every interior edge, axial
//! bending springs between the bending edge and the shared edge (Selle et al. 2008), each with
//! energy, gradient and Hessian (exact, or with the definiteness fix of Teran et al. 2005).

mod axial;
mod length;
mod model;

pub use axial::AxialSpring;
pub use length::LengthSpring;
pub use model::{EnergyTerms, Material, SpringModel, Stiffness};

/// Which second derivative of the springs a Newton matrix holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Curvature {
    /// The exact Hessian (indefinite where springs are compressed).
    Exact,
    /// The definiteness fix of Teran et al. 2005: a compressed spring's negative transverse
    /// stiffness `k (1 − l̄/l)(I − n nᵀ)` is dropped, so every spring block is positive
    /// semi-definite.
    DefinitenessFix,
}

impl Curvature {
    /// The exact Hessian when `exact`, else the definiteness fix.
    pub fn exact_if(exact: bool) -> Curvature {
        if exact {
            Curvature::Exact
        } else {
            Curvature::DefinitenessFix
        }
    }
}
