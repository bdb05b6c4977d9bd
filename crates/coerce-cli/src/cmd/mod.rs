//! One module per subcommand.

pub mod bench;
pub mod body;
pub mod data;
pub mod demo;
pub mod eval;
pub mod garment;
pub mod project;
pub mod render;
pub mod train;

use anyhow::Context;
use std::path::Path;

/// Writes text atomically (temporary file, then rename).
pub fn write_text(path: &Path, text: &str) -> anyhow::Result<()> {
    coerce_mesh::obj::write_atomic(path, text.as_bytes())
        .with_context(|| format!("writing {}", path.display()))
}
