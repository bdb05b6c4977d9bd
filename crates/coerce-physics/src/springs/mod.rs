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
