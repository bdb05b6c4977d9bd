//! Test meshes and inputs shared by the physics tests.
#![allow(dead_code, unused_imports)]

pub use coerce_physics::bench::{grid_sheet as grid, random_vec, smooth_displacement};

pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
