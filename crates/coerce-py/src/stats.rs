//! Solver figures as Python dictionaries (their serialized form: the keys of STATS.json).

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::Value;

/// The Python object of a JSON value.
fn to_object<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => match (n.as_i64(), n.as_f64()) {
            (Some(i), _) => i.into_pyobject(py)?.into_any(),
            (None, Some(f)) => f.into_pyobject(py)?.into_any(),
            _ => py.None().into_bound(py),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(a) => {
            let items: Vec<Bound<'py, PyAny>> = a
                .iter()
                .map(|x| to_object(py, x))
                .collect::<PyResult<_>>()?;
            PyList::new(py, items)?.into_any()
        }
        Value::Object(m) => {
            let d = PyDict::new(py);
            for (k, x) in m {
                d.set_item(k, to_object(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// The dictionary of a serializable stats struct.
pub(crate) fn dict<'py, T: serde::Serialize>(
    py: Python<'py>,
    s: &T,
) -> PyResult<Bound<'py, PyAny>> {
    let v = serde_json::to_value(s)
        .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
    to_object(py, &v)
}
