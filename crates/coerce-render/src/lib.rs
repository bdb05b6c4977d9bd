//! # coerce-render
//!
//! Headless rendering of body and cloth to PNG: a small software rasterizer with a z-buffer
//! and two-sided Lambert shading ([`raster`]), the paper's stretch colour map and a
//! pattern-space checkerboard ([`colormap`]), views composed side by side ([`compose`]), and
//! SVG bar charts ([`chart`]); glTF 2.0 binary export of meshes, stretch colours,
//! checkerboard texture and morph-target animation ([`gltf`]).

pub mod chart;
pub mod colormap;
pub mod compose;
pub mod gltf;
pub mod raster;

pub use chart::BarChart;
pub use colormap::{checkerboard, stretch_color, vertex_stretch_colors};
pub use compose::{front_and_back, strip};
pub use gltf::{glb, split_at_seams, CornerUvs, GltfMesh, GltfPaint, SeamSplit};
pub use raster::{Camera, Image, Layer, Paint, View};

/// Errors of the renderer.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// Array sizes disagree.
    #[error("size mismatch: {0}")]
    Size(String),
    /// Writing the image failed.
    #[error("writing {path}: {msg}")]
    Write {
        /// File.
        path: String,
        /// What went wrong.
        msg: String,
    },
}
