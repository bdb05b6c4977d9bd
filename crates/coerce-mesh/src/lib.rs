//! # coerce-mesh
//!
//! The geometry everything else stands on: an indexed triangle mesh ([`TriMesh`]), its derived
//! [`Topology`] (unique edges, the bending pairs of the paper's Fig. 6, boundary loops,
//! vertex–face adjacency), the [`RestState`] (rest lengths, areas, lumped masses), OBJ/PLY I/O,
//! validation, and sewn garments built from 2D patterns ([`garment`]).
//!
//! Positions cross crate boundaries as flat `[f64]` slices of length `3n`
//! (`x0, y0, z0, x1, …`), in metres.

pub mod error;
pub mod files;
pub mod garment;
pub mod mesh;
pub mod npy;
pub mod obj;
pub mod ply;
pub mod rest;
pub mod topology;
pub mod validate;

pub use error::MeshError;
pub use mesh::{edge_ratios, vec3, TriMesh};
pub use rest::{lumped_masses, RestState};
pub use topology::{Hinge, Topology};
pub use validate::{validate, ValidationReport};

/// Result type of this crate.
pub type Result<T> = std::result::Result<T, MeshError>;
