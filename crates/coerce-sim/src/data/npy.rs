//! NumPy `.npy` files (format version 1.0, little-endian, C order): `numpy.load` reads what
//! [`write_f64`] and [`write_i64`] write, and [`read_f64`] / [`read_i64`] read what NumPy
//! writes with those dtypes (`<f8`, `<i8`; `<f4` and `<i4` are widened on read).
//!
//! Written by hand rather than with `npyz` or `ndarray-npy`: the format is a 10-byte preamble
//! and a Python-literal header, and doing it here gives atomic writes and errors that name the
//! file and what is wrong with it (a truncated shard, a wrong shape) at no dependency cost.

use std::path::Path;

/// Errors of `.npy` files.
#[derive(Debug, thiserror::Error)]
pub enum NpyError {
    /// Could not read or write.
    #[error("{path}: {source}")]
    Io {
        /// File.
        path: String,
        /// Cause.
        source: std::io::Error,
    },
    /// Not a valid `.npy` file of the expected kind.
    #[error("{path}: {msg}")]
    Format {
        /// File.
        path: String,
        /// What is wrong.
        msg: String,
    },
}

/// The preamble and header of a version-1.0 C-order array, padded so that the data starts at a
/// multiple of 64 bytes ([`coerce_mesh::npy::npy_bytes`] without data).
fn header(descr: &str, shape: &[usize]) -> Vec<u8> {
    coerce_mesh::npy::npy_bytes(descr, shape, &[])
}

fn write_bytes(path: &Path, bytes: &[u8]) -> Result<(), NpyError> {
    coerce_mesh::obj::write_atomic(path, bytes).map_err(|e| NpyError::Format {
        path: path.display().to_string(),
        msg: e.to_string(),
    })
}

fn check_len(path: &Path, shape: &[usize], len: usize) -> Result<(), NpyError> {
    let want: usize = shape.iter().product();
    if want != len {
        return Err(NpyError::Format {
            path: path.display().to_string(),
            msg: format!("shape {shape:?} needs {want} values, got {len}"),
        });
    }
    Ok(())
}

/// The bytes of a `<f8` file of `data` (C order) with `shape`.
pub fn f64_bytes(shape: &[usize], data: &[f64]) -> Vec<u8> {
    let mut out = header("<f8", shape);
    out.reserve(8 * data.len());
    for v in data {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out
}

/// Writes `data` (C order) with `shape` as `<f8`, atomically.
pub fn write_f64(path: &Path, shape: &[usize], data: &[f64]) -> Result<(), NpyError> {
    check_len(path, shape, data.len())?;
    write_bytes(path, &f64_bytes(shape, data))
}

/// Writes `data` (C order) with `shape` as `<i8`, atomically.
pub fn write_i64(path: &Path, shape: &[usize], data: &[i64]) -> Result<(), NpyError> {
    check_len(path, shape, data.len())?;
    let mut out = header("<i8", shape);
    for v in data {
        out.extend_from_slice(&v.to_le_bytes());
    }
    write_bytes(path, &out)
}

/// A parsed header: dtype descriptor, shape and the data's byte offset
/// ([`coerce_mesh::npy::parse_header`]; Fortran-order arrays are refused here).
fn parse(path: &Path, bytes: &[u8]) -> Result<(String, Vec<usize>, usize), NpyError> {
    let name = path.display().to_string();
    let bad = |msg: String| NpyError::Format {
        path: name.clone(),
        msg,
    };
    let (descr, fortran, shape, off) =
        coerce_mesh::npy::parse_header(bytes, &name).map_err(|e| match e {
            coerce_mesh::MeshError::Format { msg, .. } => bad(msg),
            other => bad(other.to_string()),
        })?;
    if fortran {
        return Err(bad("Fortran-order arrays are not supported".into()));
    }
    Ok((descr, shape, off))
}

fn read_bytes(path: &Path) -> Result<Vec<u8>, NpyError> {
    std::fs::read(path).map_err(|e| NpyError::Io {
        path: path.display().to_string(),
        source: e,
    })
}

fn payload<'a>(
    path: &Path,
    bytes: &'a [u8],
    off: usize,
    shape: &[usize],
    width: usize,
) -> Result<&'a [u8], NpyError> {
    let n: usize = shape.iter().product();
    let data = &bytes[off.min(bytes.len())..];
    if data.len() != n * width {
        return Err(NpyError::Format {
            path: path.display().to_string(),
            msg: format!(
                "truncated or oversized: shape {shape:?} needs {} bytes of data, file has {}",
                n * width,
                data.len()
            ),
        });
    }
    Ok(data)
}

/// Reads a float array (`<f8` or `<f4`): `(shape, values)`.
pub fn read_f64(path: &Path) -> Result<(Vec<usize>, Vec<f64>), NpyError> {
    parse_f64(path, &read_bytes(path)?)
}

/// Parses the bytes of a float array file (`<f8` or `<f4`); `path` names it in errors.
pub fn parse_f64(path: &Path, bytes: &[u8]) -> Result<(Vec<usize>, Vec<f64>), NpyError> {
    let (descr, shape, off) = parse(path, bytes)?;
    let v = match descr.as_str() {
        "<f8" => payload(path, bytes, off, &shape, 8)?
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
            .collect(),
        "<f4" => payload(path, bytes, off, &shape, 4)?
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes(c.try_into().unwrap()) as f64)
            .collect(),
        d => {
            return Err(NpyError::Format {
                path: path.display().to_string(),
                msg: format!("expected a float array (<f8 or <f4), found {d}"),
            })
        }
    };
    Ok((shape, v))
}

/// Reads an integer array (`<i8` or `<i4`): `(shape, values)`.
pub fn read_i64(path: &Path) -> Result<(Vec<usize>, Vec<i64>), NpyError> {
    let bytes = read_bytes(path)?;
    let (descr, shape, off) = parse(path, &bytes)?;
    let v = match descr.as_str() {
        "<i8" => payload(path, &bytes, off, &shape, 8)?
            .chunks_exact(8)
            .map(|c| i64::from_le_bytes(c.try_into().unwrap()))
            .collect(),
        "<i4" => payload(path, &bytes, off, &shape, 4)?
            .chunks_exact(4)
            .map(|c| i32::from_le_bytes(c.try_into().unwrap()) as i64)
            .collect(),
        d => {
            return Err(NpyError::Format {
                path: path.display().to_string(),
                msg: format!("expected an integer array (<i8 or <i4), found {d}"),
            })
        }
    };
    Ok((shape, v))
}
