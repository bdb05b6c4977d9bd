//! Error values of the mesh crate.

use thiserror::Error;

/// Everything that can go wrong while reading, building or checking a mesh.
#[derive(Debug, Error)]
pub enum MeshError {
    /// A line of a text file could not be understood.
    #[error("{path}:{line}: {msg}")]
    Parse {
        /// File name (or `<memory>`).
        path: String,
        /// One-based line number.
        line: usize,
        /// What is wrong with it.
        msg: String,
    },
    /// A file that is not of the expected format (no line to point at).
    #[error("{path}: {msg}")]
    Format {
        /// File (or archive member).
        path: String,
        /// What is wrong.
        msg: String,
    },
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// File name.
        path: String,
        /// Underlying error.
        #[source]
        source: std::io::Error,
    },
    /// The mesh has no vertices or no faces.
    #[error("empty mesh: {0}")]
    Empty(String),
    /// A face references a vertex that does not exist.
    #[error("face {face} references vertex {index}, but the mesh has {n} vertices")]
    BadIndex {
        /// Face number.
        face: usize,
        /// Offending index.
        index: usize,
        /// Number of vertices.
        n: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("vertex {0} has a non-finite coordinate")]
    NonFinite(usize),
    /// Array sizes do not agree.
    #[error("size mismatch: {0}")]
    Size(String),
    /// Geometry that cannot be used (zero-area rest triangle, repeated vertex in a face, …).
    #[error("degenerate geometry: {0}")]
    Degenerate(String),
    /// The pattern could not be triangulated or sewn.
    #[error("pattern: {0}")]
    Pattern(String),
}
