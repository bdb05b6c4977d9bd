//! Sparse symmetric linear algebra over 3×3 vertex blocks: the pattern of a mesh's stiffness-like
//! matrices ([`BlockPattern`]) and its Cholesky factorization with the symbolic analysis done
//! once ([`SymbolicLlt`], [`Llt`]).

mod cholesky;
mod pattern;
mod pcg;

pub use cholesky::{Llt, SymbolicLlt};
pub use pattern::{BlockPattern, LumpedPattern, Mat3};
pub use pcg::{pcg, pcg_with, PcgInfo};
