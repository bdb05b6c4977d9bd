//! `coerce_cloth._native`: the physics layers of `coerce-physics` for Python, on numpy arrays.
//!
//! A layer is built once per mesh (rest positions `(n, 3)` and faces `(f, 3)`, or an OBJ
//! file) and applied to predictions of shape `(n, 3)` or `(B, n, 3)`; a batch runs in
//! parallel (rayon) with the GIL released. `forward` returns a result object holding `r*`,
//! the solver's figures and what the backward pass needs (`vjp`, `jvp`). The PyTorch
//! autograd functions of `coerce_cloth.torch` are built on these.
//!
//! Bad input (shapes, NaN/inf, vertex counts, faces out of range, parameters) raises
//! `ValueError`; a solve that fails raises `coerce_cloth.SolverError`, carrying the status,
//! the iterations, the residual and the example's index in the batch.

mod arrays;
mod inextensible;
mod quasistatic;
mod stats;

use coerce_physics::PhysicsError;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    _native,
    SolverError,
    PyRuntimeError,
    "A physics solve failed: its `status`, `iterations`, `residual` and `example` (index in the batch) are attributes."
);

/// The Python exception of a physics error for example `example` of a batch: `SolverError`
/// for a failed solve, `ValueError` for bad input.
pub(crate) fn to_py(py: Python<'_>, e: PhysicsError, example: Option<usize>) -> PyErr {
    let at = example.map_or(String::new(), |k| format!("example {k}: "));
    match &e {
        PhysicsError::NotConverged {
            status,
            iterations,
            residual,
            ..
        } => {
            let err = SolverError::new_err(format!("{at}{e}"));
            let v = err.value(py);
            let _ = v.setattr("status", status_name(*status));
            let _ = v.setattr("iterations", *iterations);
            let _ = v.setattr("residual", *residual);
            let _ = v.setattr("example", example);
            err
        }
        PhysicsError::Factorization(_) | PhysicsError::Reference(_) => {
            let err = SolverError::new_err(format!("{at}{e}"));
            let v = err.value(py);
            let _ = v.setattr("status", "numerical_error");
            let _ = v.setattr("iterations", py.None());
            let _ = v.setattr("residual", py.None());
            let _ = v.setattr("example", example);
            err
        }
        _ => PyValueError::new_err(format!("{at}{e}")),
    }
}

/// The snake-case name of a status, as in the stats dictionaries.
pub(crate) fn status_name(s: coerce_physics::SolverStatus) -> String {
    serde_json::to_value(s)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

/// Positions (n, 3) and triangles (f, 3) as numpy arrays.
type MeshArrays<'py> = (
    Bound<'py, numpy::PyArrayDyn<f64>>,
    Bound<'py, numpy::PyArrayDyn<i64>>,
);

/// Reads an OBJ file: its positions, (n, 3) float64, and its triangles, (f, 3) int64
/// (polygons fan-triangulated). Errors name the line.
#[pyfunction]
fn read_obj<'py>(py: Python<'py>, path: &str) -> PyResult<MeshArrays<'py>> {
    use numpy::{PyArray1, PyArrayMethods};
    let (x, f) = arrays::obj_mesh(path)?;
    let n = x.len() / 3;
    let nf = f.len();
    let faces: Vec<i64> = f.iter().flatten().map(|&v| v as i64).collect();
    Ok((
        PyArray1::from_vec(py, x).reshape(vec![n, 3])?,
        PyArray1::from_vec(py, faces).reshape(vec![nf, 3])?,
    ))
}

/// The module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(read_obj, m)?)?;
    m.add("SolverError", m.py().get_type::<SolverError>())?;
    m.add_class::<inextensible::InextensibilityLayer>()?;
    m.add_class::<inextensible::InextensibleResult>()?;
    m.add_class::<quasistatic::QuasistaticLayer>()?;
    m.add_class::<quasistatic::QuasistaticResult>()?;
    Ok(())
}
