//! Writing results: atomic text files, and the `data.json` that names a run's data set.

use crate::{ExperimentError, Result};
use std::path::{Path, PathBuf};

/// Writes text atomically (a temporary file beside it, then a rename).
pub fn write_text(path: &Path, text: &str) -> Result<()> {
    coerce_mesh::obj::write_atomic(path, text.as_bytes()).map_err(|e| ExperimentError::io(path, e))
}

/// Writes `value` as pretty JSON, atomically.
pub fn write_json<T: serde::Serialize>(path: &Path, value: &T) -> Result<()> {
    let text = serde_json::to_string_pretty(value).map_err(|e| ExperimentError::io(path, e))?;
    write_text(path, &text)
}

/// Writes one command's output files together: each to a temporary name, then all renamed (a
/// failure on the way leaves none of them changed). A path `-` is standard output, written
/// once the files are in place.
pub fn write_together(files: &[(&Path, &[u8])]) -> Result<()> {
    let mut staged = coerce_mesh::files::Staged::new();
    let mut stdout = Vec::new();
    for (p, bytes) in files {
        if *p == Path::new("-") {
            stdout.extend_from_slice(bytes);
        } else {
            staged
                .add(p, bytes)
                .map_err(|e| ExperimentError::io(p, e))?;
        }
    }
    staged
        .commit()
        .map_err(|e| ExperimentError::Input(e.to_string()))?;
    if !stdout.is_empty() {
        use std::io::Write;
        std::io::stdout()
            .write_all(&stdout)
            .map_err(|e| ExperimentError::io(Path::new("-"), e))?;
    }
    Ok(())
}

/// Records in `run/data.json` which data folder a run trains on (so that `coerce eval --run`
/// and `coerce predict --run` find it).
pub fn write_run_data(run: &Path, data: &Path) -> Result<()> {
    std::fs::create_dir_all(run).map_err(|e| ExperimentError::io(run, e))?;
    let abs = std::fs::canonicalize(data).map_err(|e| ExperimentError::io(data, e))?;
    let v = serde_json::json!({ "data": abs.display().to_string() });
    write_json(&run.join("data.json"), &v)
}

/// The data folder a run was trained on (its `data.json`).
pub fn run_data(run: &Path) -> Result<PathBuf> {
    let d: serde_json::Value = coerce_net::train::read_json(&run.join("data.json"))?;
    Ok(PathBuf::from(d["data"].as_str().unwrap_or_default()))
}
