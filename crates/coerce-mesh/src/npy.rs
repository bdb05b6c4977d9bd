//! Reading NumPy arrays from `.npy` bytes and `.npz` archives (a zip of `.npy` members, stored
//! or deflated, as `numpy.savez` and `numpy.savez_compressed` write them).
//!
//! Numeric dtypes of either byte order are read (`f4`, `f8`, `i1`–`i8`, `u1`–`u8`, `b1`) and
//! Fortran-order arrays are transposed to C order, so the values come out in NumPy's row-major
//! index order whatever the file's layout. Object arrays (pickles) are refused with a message
//! that says so.

use crate::{MeshError, Result};
use std::io::Read;
use std::path::Path;

/// A numeric array: its shape and its values, row-major, widened to `f64`.
#[derive(Clone, Debug, PartialEq)]
pub struct NpyArray {
    /// Dimensions.
    pub shape: Vec<usize>,
    /// Values in C (row-major) order.
    pub data: Vec<f64>,
    /// The file's dtype descriptor, e.g. `<f8`.
    pub descr: String,
}

impl NpyArray {
    /// Number of elements.
    pub fn len(&self) -> usize {
        self.data.len()
    }
    /// Whether the array has no elements.
    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }
    /// Whether the dtype is an integer or boolean type.
    pub fn is_integer(&self) -> bool {
        matches!(self.descr.as_bytes().get(1), Some(b'i' | b'u' | b'b'))
    }
}

fn format_err(name: &str, msg: impl Into<String>) -> MeshError {
    MeshError::Format {
        path: name.to_string(),
        msg: msg.into(),
    }
}

/// The header of a `.npy` file: `(descr, fortran_order, shape, offset of the data)`.
pub fn parse_header(bytes: &[u8], name: &str) -> Result<(String, bool, Vec<usize>, usize)> {
    let bad = |m: &str| format_err(name, m);
    if bytes.len() < 10 || &bytes[..6] != b"\x93NUMPY" {
        return Err(bad("not a .npy file (bad magic)"));
    }
    let (hlen, start) = match bytes[6] {
        1 => (u16::from_le_bytes([bytes[8], bytes[9]]) as usize, 10),
        2 | 3 if bytes.len() >= 12 => (
            u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]) as usize,
            12,
        ),
        v => return Err(format_err(name, format!("unsupported .npy version {v}"))),
    };
    let h = bytes
        .get(start..start + hlen)
        .ok_or_else(|| bad("truncated header"))?;
    let h = std::str::from_utf8(h).map_err(|_| bad("header is not text"))?;
    let field = |key: &str| -> Result<&str> {
        let k = h
            .find(&format!("'{key}'"))
            .ok_or_else(|| format_err(name, format!("header lacks '{key}'")))?;
        Ok(h[k + key.len() + 2..]
            .trim_start()
            .trim_start_matches(':')
            .trim_start())
    };
    let descr = field("descr")?;
    let descr = descr
        .strip_prefix('\'')
        .and_then(|d| d.split('\'').next())
        .ok_or_else(|| bad("bad descr (a structured dtype?)"))?
        .to_string();
    let fortran = field("fortran_order")?.starts_with("True");
    let inner = field("shape")?
        .strip_prefix('(')
        .and_then(|s| s.split(')').next())
        .ok_or_else(|| bad("bad shape"))?;
    let shape = inner
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| {
            s.parse::<usize>()
                .map_err(|_| format_err(name, format!("bad dimension {s:?}")))
        })
        .collect::<Result<Vec<_>>>()?;
    Ok((descr, fortran, shape, start + hlen))
}

/// Decodes one element of `width` bytes of kind `kind` (`f`, `i`, `u`, `b`).
fn decode(kind: u8, little: bool, c: &[u8]) -> Option<f64> {
    let mut b = [0u8; 8];
    let w = c.len();
    if little {
        b[..w].copy_from_slice(c);
    } else {
        for (k, v) in c.iter().rev().enumerate() {
            b[k] = *v;
        }
    }
    // `b` now holds the value little-endian in its first `w` bytes
    let neg = b[w - 1] & 0x80 != 0;
    Some(match (kind, w) {
        (b'f', 4) => f32::from_le_bytes(b[..4].try_into().ok()?) as f64,
        (b'f', 8) => f64::from_le_bytes(b),
        (b'u' | b'b', _) => u64::from_le_bytes(b) as f64,
        (b'i', _) => {
            if neg {
                for v in &mut b[w..] {
                    *v = 0xff;
                }
            }
            i64::from_le_bytes(b) as f64
        }
        _ => return None,
    })
}

/// Parses a whole `.npy` array from its bytes; `name` is used in error messages.
pub fn parse_npy(bytes: &[u8], name: &str) -> Result<NpyArray> {
    let (descr, fortran, shape, off) = parse_header(bytes, name)?;
    let d = descr.as_bytes();
    if d.get(1) == Some(&b'O') {
        return Err(format_err(
            name,
            "an object array (a pickle); save it as a numeric array",
        ));
    }
    if d.len() < 3 || !matches!(d[0], b'<' | b'>' | b'|' | b'=') {
        return Err(format_err(name, format!("unsupported dtype {descr}")));
    }
    let kind = d[1];
    let width: usize = descr[2..]
        .parse()
        .map_err(|_| format_err(name, format!("unsupported dtype {descr}")))?;
    let ok = match kind {
        b'f' => width == 4 || width == 8,
        b'i' | b'u' => matches!(width, 1 | 2 | 4 | 8),
        b'b' => width == 1,
        _ => false,
    };
    if !ok {
        return Err(format_err(name, format!("unsupported dtype {descr}")));
    }
    let little = d[0] != b'>';
    let n: usize = shape.iter().product();
    let data = &bytes[off.min(bytes.len())..];
    if data.len() != n * width {
        return Err(format_err(
            name,
            format!(
                "truncated or oversized: shape {shape:?} of {descr} needs {} bytes, found {}",
                n * width,
                data.len()
            ),
        ));
    }
    let flat: Vec<f64> = data
        .chunks_exact(width)
        .map(|c| decode(kind, little, c).unwrap_or(f64::NAN))
        .collect();
    let data = if fortran && shape.len() > 1 {
        fortran_to_c(&flat, &shape)
    } else {
        flat
    };
    Ok(NpyArray { shape, data, descr })
}

/// Reorders column-major values of `shape` into row-major order.
fn fortran_to_c(f: &[f64], shape: &[usize]) -> Vec<f64> {
    let nd = shape.len();
    let mut out = vec![0.0; f.len()];
    let mut idx = vec![0usize; nd];
    for v in out.iter_mut() {
        // column-major offset of the current row-major index
        let mut off = 0;
        let mut stride = 1;
        for k in 0..nd {
            off += idx[k] * stride;
            stride *= shape[k];
        }
        *v = f[off];
        for k in (0..nd).rev() {
            idx[k] += 1;
            if idx[k] < shape[k] {
                break;
            }
            idx[k] = 0;
        }
    }
    out
}

/// An opened `.npz` archive.
pub struct Npz {
    archive: zip::ZipArchive<std::io::Cursor<Vec<u8>>>,
    name: String,
}

impl Npz {
    /// Opens an `.npz` file.
    pub fn open(path: &Path) -> Result<Npz> {
        let name = path.display().to_string();
        let bytes = std::fs::read(path).map_err(|e| MeshError::Io {
            path: name.clone(),
            source: e,
        })?;
        Npz::from_bytes(bytes, &name)
    }

    /// Opens an `.npz` archive held in memory.
    pub fn from_bytes(bytes: Vec<u8>, name: &str) -> Result<Npz> {
        let archive = zip::ZipArchive::new(std::io::Cursor::new(bytes))
            .map_err(|e| format_err(name, format!("not an .npz (zip) archive: {e}")))?;
        Ok(Npz {
            archive,
            name: name.to_string(),
        })
    }

    /// Names of the arrays in the archive (without `.npy`).
    pub fn names(&self) -> Vec<String> {
        let mut v: Vec<String> = self
            .archive
            .file_names()
            .map(|n| n.strip_suffix(".npy").unwrap_or(n).to_string())
            .collect();
        v.sort();
        v
    }

    /// Reads array `key`; `Ok(None)` when the archive has no such member.
    pub fn get(&mut self, key: &str) -> Result<Option<NpyArray>> {
        let member = format!("{key}.npy");
        let label = format!("{}:{key}", self.name);
        let mut f = match self.archive.by_name(&member) {
            Ok(f) => f,
            Err(zip::result::ZipError::FileNotFound) => return Ok(None),
            Err(e) => return Err(format_err(&label, e.to_string())),
        };
        let mut bytes = Vec::with_capacity(f.size() as usize);
        f.read_to_end(&mut bytes)
            .map_err(|e| format_err(&label, format!("cannot read member: {e}")))?;
        parse_npy(&bytes, &label).map(Some)
    }

    /// Reads array `key`, which must be present.
    pub fn require(&mut self, key: &str) -> Result<NpyArray> {
        let have = self.names().join(", ");
        self.get(key)?.ok_or_else(|| {
            format_err(
                &self.name,
                format!("no array '{key}' in the archive (it has: {have})"),
            )
        })
    }
}

/// One array to write into an `.npz`: float (`<f8`) or integer (`<i8`) values.
pub enum NpzMember<'a> {
    /// A float array.
    F64(&'a str, &'a [usize], &'a [f64]),
    /// An integer array.
    I64(&'a str, &'a [usize], &'a [i64]),
}

/// The bytes of a `.npy` file (version 1.0, C order) with dtype `descr` and raw `data`.
pub fn npy_bytes(descr: &str, shape: &[usize], data: &[u8]) -> Vec<u8> {
    let dims = match shape.len() {
        1 => format!("{},", shape[0]),
        _ => shape
            .iter()
            .map(|d| d.to_string())
            .collect::<Vec<_>>()
            .join(", "),
    };
    let mut h = format!("{{'descr': '{descr}', 'fortran_order': False, 'shape': ({dims}), }}");
    while (10 + h.len() + 1) % 64 != 0 {
        h.push(' ');
    }
    h.push('\n');
    let mut out = b"\x93NUMPY\x01\x00".to_vec();
    out.extend_from_slice(&(h.len() as u16).to_le_bytes());
    out.extend_from_slice(h.as_bytes());
    out.extend_from_slice(data);
    out
}

/// Writes an `.npz` archive (stored, as `numpy.savez` does) atomically.
pub fn write_npz(path: &Path, members: &[NpzMember]) -> Result<()> {
    use std::io::Write;
    let name = path.display().to_string();
    let zerr = |e: zip::result::ZipError| format_err(&name, e.to_string());
    let mut w = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let opts =
        zip::write::FileOptions::default().compression_method(zip::CompressionMethod::Stored);
    for m in members {
        let (key, bytes) = match m {
            NpzMember::F64(k, s, d) => {
                let raw: Vec<u8> = d.iter().flat_map(|v| v.to_le_bytes()).collect();
                (k, npy_bytes("<f8", s, &raw))
            }
            NpzMember::I64(k, s, d) => {
                let raw: Vec<u8> = d.iter().flat_map(|v| v.to_le_bytes()).collect();
                (k, npy_bytes("<i8", s, &raw))
            }
        };
        w.start_file(format!("{key}.npy"), opts).map_err(zerr)?;
        w.write_all(&bytes).map_err(|e| MeshError::Io {
            path: name.clone(),
            source: e,
        })?;
    }
    let bytes = w.finish().map_err(zerr)?.into_inner();
    crate::obj::write_atomic(path, &bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fortran_order_and_big_endian_arrays_read_in_c_order() {
        // a 2 × 3 array [[0, 1, 2], [3, 4, 5]] stored column-major as big-endian f4
        let vals = [0f32, 3., 1., 4., 2., 5.];
        let raw: Vec<u8> = vals.iter().flat_map(|v| v.to_be_bytes()).collect();
        let mut b = npy_bytes(">f4", &[2, 3], &raw);
        let k = b.windows(5).position(|w| w == b"False").unwrap();
        b[k..k + 5].copy_from_slice(b"True ");
        let a = parse_npy(&b, "t").unwrap();
        assert_eq!(a.shape, vec![2, 3]);
        assert_eq!(a.data, vec![0., 1., 2., 3., 4., 5.]);
        // unsigned 32-bit (SMPL's kintree_table) and negative 64-bit integers
        let raw: Vec<u8> = [u32::MAX, 0, 7]
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .collect();
        assert_eq!(
            parse_npy(&npy_bytes("<u4", &[3], &raw), "t").unwrap().data,
            vec![4294967295., 0., 7.]
        );
        let raw: Vec<u8> = [-1i64, 5].iter().flat_map(|v| v.to_le_bytes()).collect();
        assert_eq!(
            parse_npy(&npy_bytes("<i8", &[2], &raw), "t").unwrap().data,
            vec![-1., 5.]
        );
        let raw: Vec<u8> = [-2i16, 3].iter().flat_map(|v| v.to_le_bytes()).collect();
        assert_eq!(
            parse_npy(&npy_bytes("<i2", &[2], &raw), "t").unwrap().data,
            vec![-2., 3.]
        );
    }

    #[test]
    fn object_truncated_and_foreign_arrays_are_refused_with_a_reason() {
        let e = parse_npy(&npy_bytes("|O", &[1], &[0; 8]), "t").unwrap_err();
        assert!(e.to_string().contains("object array"), "{e}");
        let e = parse_npy(&npy_bytes("<f8", &[4], &[0; 16]), "t").unwrap_err();
        assert!(e.to_string().contains("truncated"), "{e}");
        let e = parse_npy(&npy_bytes("<c16", &[1], &[0; 16]), "t").unwrap_err();
        assert!(e.to_string().contains("unsupported dtype"), "{e}");
        assert!(parse_npy(b"PK\x03\x04 not npy", "t").is_err());
        assert!(Npz::from_bytes(b"not a zip".to_vec(), "t").is_err());
    }
}
