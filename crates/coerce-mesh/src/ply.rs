//! ASCII PLY output with per-vertex colours.

use crate::obj::write_atomic;
use crate::Result;
use std::fmt::Write as _;
use std::path::Path;

/// Writes a triangle mesh with per-vertex RGB colours (`colors.len()` must equal the vertex
/// count) as ASCII PLY, atomically.
pub fn write_ply(
    path: impl AsRef<Path>,
    positions: &[f64],
    faces: &[[usize; 3]],
    colors: &[[u8; 3]],
) -> Result<()> {
    let n = positions.len() / 3;
    if colors.len() != n {
        return Err(crate::MeshError::Size(format!(
            "{} colours for {n} vertices",
            colors.len()
        )));
    }
    let mut s = String::new();
    let _ = write!(
        s,
        "ply\nformat ascii 1.0\ncomment written by coerce\nelement vertex {n}\n\
         property double x\nproperty double y\nproperty double z\n\
         property uchar red\nproperty uchar green\nproperty uchar blue\n\
         element face {}\nproperty list uchar int vertex_indices\nend_header\n",
        faces.len()
    );
    for (p, c) in positions.chunks_exact(3).zip(colors) {
        let _ = writeln!(s, "{} {} {} {} {} {}", p[0], p[1], p[2], c[0], c[1], c[2]);
    }
    for f in faces {
        let _ = writeln!(s, "3 {} {} {}", f[0], f[1], f[2]);
    }
    write_atomic(path.as_ref(), s.as_bytes())
}
