//! Test meshes and inputs shared by the physics tests.
#![allow(dead_code, unused_imports)]

pub use coerce_physics::bench::{grid_sheet as grid, random_vec, smooth_displacement};
pub use coerce_physics::linalg::max_abs;

pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// `max_k |a_k − b_k|`, NaN if any difference is ([`max_abs`]).
pub fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
    max_abs(&d)
}
