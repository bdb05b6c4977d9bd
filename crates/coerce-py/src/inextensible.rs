//! The inextensibility projection (Eq. 1) and its exact derivative (Eq. 7–11) for Python.

use crate::arrays::{mesh, obj_mesh, positions, shaped};
use crate::{stats, to_py};
use coerce_physics as phys;
use numpy::{PyArrayDyn, PyReadonlyArrayDyn};
use pyo3::prelude::*;
use pyo3::types::PyList;
use rayon::prelude::*;
use std::sync::Arc;

/// The solutions of one forward call, borrowing the layer they were solved with.
type Solutions<'a> = Vec<phys::InextensibleSolution<'a>>;

self_cell::self_cell!(
    /// A layer and the solutions of one forward call (which keep what the backward pass
    /// needs).
    struct Tape {
        owner: Arc<phys::InextensibilityLayer>,
        #[covariant]
        dependent: Solutions,
    }
);

/// The inextensibility projection of one mesh (Eq. 1): move vertices as little as possible,
/// mass-weighted, so that no edge is longer than `(1 + eps)` its rest length.
///
/// `InextensibilityLayer(rest, faces, *, eps=0.1, density=1.0, tolerance=1e-8,
/// working_set=True, active_set=True, max_iterations=80)`: `rest` (n, 3) rest positions (they define the
/// rest lengths and the lumped masses, density × one third of the adjacent rest areas),
/// `faces` (f, 3) vertex indices. `tolerance` is the interior point's (the active-set polish
/// then takes the solution to machine precision); `active_set` tries the active-set Newton
/// method first (the default), `working_set` solves the interior point on the edges near their
/// bound.
#[pyclass(frozen, module = "coerce_cloth._native")]
pub struct InextensibilityLayer {
    inner: Arc<phys::InextensibilityLayer>,
}

/// The keyword arguments of the constructors.
struct Options {
    eps: f64,
    density: f64,
    tolerance: f64,
    working_set: bool,
    active_set: bool,
    max_iterations: usize,
}

fn build(
    py: Python<'_>,
    (x, f): (Vec<f64>, Vec<[usize; 3]>),
    o: Options,
) -> PyResult<InextensibilityLayer> {
    let mut params = phys::InextensibleParams {
        eps: o.eps,
        ..Default::default()
    }
    .with_working_set(o.working_set)
    .with_active_set(o.active_set);
    params.ipm.tolerance = o.tolerance;
    params.ipm.gap_tolerance = o.tolerance;
    params.ipm.max_iterations = o.max_iterations;
    let layer = phys::InextensibilityLayer::from_rest_mesh(&x, &f, o.density, params)
        .map_err(|e| to_py(py, e, None))?;
    Ok(InextensibilityLayer {
        inner: Arc::new(layer),
    })
}

#[pymethods]
impl InextensibilityLayer {
    #[new]
    #[pyo3(signature = (rest, faces, *, eps=0.1, density=1.0, tolerance=1e-8, working_set=true, active_set=true, max_iterations=80))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        rest: PyReadonlyArrayDyn<'_, f64>,
        faces: PyReadonlyArrayDyn<'_, i64>,
        eps: f64,
        density: f64,
        tolerance: f64,
        working_set: bool,
        active_set: bool,
        max_iterations: usize,
    ) -> PyResult<Self> {
        let m = mesh(&rest, &faces)?;
        let o = Options {
            eps,
            density,
            tolerance,
            working_set,
            active_set,
            max_iterations,
        };
        build(py, m, o)
    }

    /// The layer of the mesh in an OBJ file (its positions are the rest state).
    #[staticmethod]
    #[pyo3(signature = (path, *, eps=0.1, density=1.0, tolerance=1e-8, working_set=true, active_set=true, max_iterations=80))]
    #[allow(clippy::too_many_arguments)]
    fn from_obj(
        py: Python<'_>,
        path: &str,
        eps: f64,
        density: f64,
        tolerance: f64,
        working_set: bool,
        active_set: bool,
        max_iterations: usize,
    ) -> PyResult<Self> {
        let o = Options {
            eps,
            density,
            tolerance,
            working_set,
            active_set,
            max_iterations,
        };
        build(py, obj_mesh(path)?, o)
    }

    /// Number of vertices.
    #[getter]
    fn n_vertices(&self) -> usize {
        self.inner.n_vertices()
    }

    /// The constrained edges, (E, 2).
    #[getter]
    fn edges<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let e: Vec<Vec<f64>> = vec![self
            .inner
            .edges()
            .iter()
            .flat_map(|&[i, j]| [i as f64, j as f64])
            .collect()];
        shaped(py, e, false, &[self.inner.edges().len(), 2])
    }

    /// The edge bounds `(1 + eps) L_e`, (E,).
    #[getter]
    fn edge_bounds<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let b = self.inner.edge_bounds().to_vec();
        let len = b.len();
        shaped(py, vec![b], false, &[len])
    }

    /// Projects `r_hat`, (n, 3) or (B, n, 3) (a batch in parallel, the GIL released).
    /// Returns an [`InextensibleResult`] with `r_star` of the same shape.
    fn forward(
        &self,
        py: Python<'_>,
        r_hat: PyReadonlyArrayDyn<'_, f64>,
    ) -> PyResult<InextensibleResult> {
        let n = self.inner.n_vertices();
        let batch = positions(&r_hat, n, "r_hat")?;
        let owner = self.inner.clone();
        let items = batch.items;
        let tape = py.detach(move || {
            Tape::try_new(owner, |layer| {
                let sols: Vec<_> = items.par_iter().map(|r| layer.forward(r)).collect();
                sols.into_iter()
                    .enumerate()
                    .map(|(k, s)| s.map_err(|e| (k, e)))
                    .collect::<Result<Solutions, _>>()
            })
        });
        let tape = tape.map_err(|(k, e)| to_py(py, e, Some(k)))?;
        Ok(InextensibleResult {
            tape,
            batched: batch.batched,
        })
    }
}

/// The result of [`InextensibilityLayer::forward`]: `r_star`, `stats`, and the derivative.
#[pyclass(frozen, module = "coerce_cloth._native")]
pub struct InextensibleResult {
    tape: Tape,
    batched: bool,
}

impl InextensibleResult {
    fn n(&self) -> usize {
        self.tape.borrow_owner().n_vertices()
    }

    /// Applies `f` (VJP or JVP) to every example's slice of `v`, in parallel.
    fn apply<'py>(
        &self,
        py: Python<'py>,
        v: PyReadonlyArrayDyn<'_, f64>,
        what: &str,
        f: impl Fn(&phys::InextensibleSolution<'_>, &[f64]) -> phys::Result<Vec<f64>> + Sync,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let n = self.n();
        let b = positions(&v, n, what)?;
        let sols = self.tape.borrow_dependent();
        if b.batched != self.batched || b.items.len() != sols.len() {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "{what} must have the shape of r_star"
            )));
        }
        let out: Vec<phys::Result<Vec<f64>>> = py.detach(|| {
            sols.par_iter()
                .zip(&b.items)
                .map(|(s, g)| f(s, g))
                .collect()
        });
        let out = out
            .into_iter()
            .enumerate()
            .map(|(k, r)| r.map_err(|e| to_py(py, e, Some(k))))
            .collect::<PyResult<Vec<_>>>()?;
        shaped(py, out, self.batched, &[n, 3])
    }
}

#[pymethods]
impl InextensibleResult {
    /// The projected positions r*, the shape of the input.
    #[getter]
    fn r_star<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let items = self
            .tape
            .borrow_dependent()
            .iter()
            .map(|s| s.r_star.clone())
            .collect();
        shaped(py, items, self.batched, &[self.n(), 3])
    }

    /// The solver's figures: a dict (status, iterations, factorizations, residuals, active
    /// constraints, objective, timings…), or a list of them for a batch.
    #[getter]
    fn stats<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let sols = self.tape.borrow_dependent();
        if !self.batched {
            return stats::dict(py, &sols[0].stats);
        }
        let items: Vec<Bound<'py, PyAny>> = sols
            .iter()
            .map(|s| stats::dict(py, &s.stats))
            .collect::<PyResult<_>>()?;
        Ok(PyList::new(py, items)?.into_any())
    }

    /// The Lagrange multipliers λ_e of Eq. 2 (force units), (E,) or (B, E); zero for
    /// inactive edges.
    #[getter]
    fn multipliers<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let sols = self.tape.borrow_dependent();
        let e = self.tape.borrow_owner().edges().len();
        let items = sols.iter().map(|s| s.multipliers()).collect();
        shaped(py, items, self.batched, &[e])
    }

    /// `∂E/∂r̂` from `g = ∂E/∂r*` (the shape of r_star): the exact vector–Jacobian product
    /// (Eq. 11).
    fn vjp<'py>(
        &self,
        py: Python<'py>,
        g: PyReadonlyArrayDyn<'_, f64>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        self.apply(py, g, "g", |s, v| s.vjp(v))
    }

    /// `dr*` from a perturbation `dr_hat` of the prediction: the Jacobian–vector product.
    fn jvp<'py>(
        &self,
        py: Python<'py>,
        dr_hat: PyReadonlyArrayDyn<'_, f64>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        self.apply(py, dr_hat, "dr_hat", |s, v| s.jvp(v))
    }
}
