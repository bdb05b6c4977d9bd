//! Arrays across the boundary: predictions `(n, 3)` or `(B, n, 3)` in, the same shape out;
//! a mesh as rest positions and faces.

use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// A batch of flat positions, and whether it came as `(B, n, 3)` (else `(n, 3)`).
pub(crate) struct Batch {
    pub items: Vec<Vec<f64>>,
    pub batched: bool,
}

/// Reads `x` (`what` in messages) as `(n, 3)` or `(B, n, 3)` positions of `n` vertices.
pub(crate) fn positions(x: &PyReadonlyArrayDyn<'_, f64>, n: usize, what: &str) -> PyResult<Batch> {
    let shape = x.shape().to_vec();
    let (b, batched) = match shape.as_slice() {
        [nv, 3] if *nv == n => (1, false),
        [b, nv, 3] if *nv == n => (*b, true),
        _ => {
            return Err(PyValueError::new_err(format!(
                "{what} has shape {shape:?}; expected ({n}, 3) or (B, {n}, 3) for this mesh"
            )))
        }
    };
    let flat: Vec<f64> = x.as_array().iter().copied().collect();
    if let Some(k) = flat.iter().position(|v| !v.is_finite()) {
        let (e, i) = (k / (3 * n), (k % (3 * n)) / 3);
        return Err(PyValueError::new_err(format!(
            "{what}: non-finite value {} at example {e}, vertex {i}",
            flat[k]
        )));
    }
    let items = flat.chunks_exact(3 * n).map(<[f64]>::to_vec).collect();
    debug_assert_eq!(b, flat.len() / (3 * n).max(1));
    Ok(Batch { items, batched })
}

/// Like `like`: `(n, 3)` for an unbatched input, `(B, n, 3)` for a batch.
pub(crate) fn shaped<'py>(
    py: Python<'py>,
    items: Vec<Vec<f64>>,
    batched: bool,
    trailing: &[usize],
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let b = items.len();
    let flat: Vec<f64> = items.into_iter().flatten().collect();
    let mut shape = if batched { vec![b] } else { Vec::new() };
    shape.extend_from_slice(trailing);
    PyArray1::from_vec(py, flat).reshape(shape)
}

/// A mesh from rest positions `(n, 3)` and faces `(f, 3)`.
pub(crate) fn mesh(
    rest: &PyReadonlyArrayDyn<'_, f64>,
    faces: &PyReadonlyArrayDyn<'_, i64>,
) -> PyResult<(Vec<f64>, Vec<[usize; 3]>)> {
    let rs = rest.shape();
    if rs.len() != 2 || rs[1] != 3 || rs[0] == 0 {
        return Err(PyValueError::new_err(format!(
            "rest positions have shape {rs:?}; expected (n, 3)"
        )));
    }
    let n = rs[0];
    let x: Vec<f64> = rest.as_array().iter().copied().collect();
    if let Some(k) = x.iter().position(|v| !v.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "rest positions: non-finite value {} at vertex {}",
            x[k],
            k / 3
        )));
    }
    let fs = faces.shape();
    if fs.len() != 2 || fs[1] != 3 || fs[0] == 0 {
        return Err(PyValueError::new_err(format!(
            "faces have shape {fs:?}; expected (f, 3) vertex indices"
        )));
    }
    let fv: Vec<i64> = faces.as_array().iter().copied().collect();
    if let Some(k) = fv.iter().position(|&v| v < 0 || v as usize >= n) {
        return Err(PyValueError::new_err(format!(
            "face {} has vertex index {}, out of range for {n} vertices",
            k / 3,
            fv[k]
        )));
    }
    let f = fv
        .chunks_exact(3)
        .map(|c| [c[0] as usize, c[1] as usize, c[2] as usize])
        .collect();
    Ok((x, f))
}

/// A mesh from an OBJ file.
pub(crate) fn obj_mesh(path: &str) -> PyResult<(Vec<f64>, Vec<[usize; 3]>)> {
    let d = coerce_mesh::obj::read_obj(path).map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok((d.positions, d.faces))
}
