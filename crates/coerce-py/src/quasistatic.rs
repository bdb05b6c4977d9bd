//! The quasistatic postprocess (Sec. 5) and its adjoints for r̂, μ and μ_i (Eq. 12–16) for
//! Python.

use crate::arrays::{mesh, obj_mesh, positions, shaped, Batch};
use crate::{stats, to_py};
use coerce_physics as phys;
use coerce_physics::quasistatic::{LinearSolver, Material, Preconditioner, Start, Stiffness};
use numpy::{PyArrayDyn, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyList;
use rayon::prelude::*;
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

/// The solutions of one forward call, borrowing the layer they were solved with.
type Solutions<'a> = Vec<phys::QuasistaticSolution<'a>>;

self_cell::self_cell!(
    /// A layer and the solutions of one forward call.
    struct Tape {
        owner: Arc<phys::QuasistaticLayer>,
        #[covariant]
        dependent: Solutions,
    }
);

/// The quasistatic postprocess of one mesh: the equilibrium of edge, bending and axial
/// springs plus zero-length springs `μ_i m_i` to the prediction.
///
/// `QuasistaticLayer(rest, faces, *, density=1.0, k_edge=None, k_bend=None, k_axial=None,
/// tolerance=1e-10, solver="auto", max_iterations=200, preconditioner="jacobi")`: uniform
/// spring constants where given (default: 10, 1 and 1 s⁻² × the mean vertex mass), Newton to a
/// relative force residual of `tolerance`, the linear solver `auto`, `cholesky`, `pcg` or
/// `reuse`, the Newton steps' CG preconditioned by `jacobi` (block Jacobi) or `ic0`, `ic1`,
/// `ic2` (incomplete Cholesky with 0, 1, 2 levels of fill, the adjoint's too: cheaper
/// warm-started solves, but other local minima are more often found from a cold start). A forward call given example `ids` starts each solve from that example's last
/// equilibrium (falling back to the prediction when that fails) and keeps the new one.
#[pyclass(frozen, module = "coerce_cloth._native")]
pub struct QuasistaticLayer {
    inner: Arc<phys::QuasistaticLayer>,
    /// The last equilibrium of every example id a forward call was given.
    warm: Mutex<HashMap<i64, Vec<f64>>>,
}

/// The layer's settings from the keyword arguments.
struct Settings {
    density: f64,
    material: Material,
    tolerance: f64,
    solver: LinearSolver,
    max_iterations: usize,
    preconditioner: Preconditioner,
}

/// `k`: the edge, bending and axial spring constants where given.
fn settings(
    density: f64,
    (k_edge, k_bend, k_axial): (Option<f64>, Option<f64>, Option<f64>),
    tolerance: f64,
    solver: &str,
    max_iterations: usize,
    preconditioner: &str,
) -> PyResult<Settings> {
    let value_error = |e: phys::PhysicsError| PyValueError::new_err(e.to_string());
    let d = Material::default();
    let pick = |k: Option<f64>, def: Stiffness| k.map(Stiffness::Uniform).unwrap_or(def);
    Ok(Settings {
        density,
        material: Material {
            edge: pick(k_edge, d.edge),
            bend: pick(k_bend, d.bend),
            axial: pick(k_axial, d.axial),
        },
        tolerance,
        solver: solver.parse().map_err(value_error)?,
        max_iterations,
        preconditioner: preconditioner.parse().map_err(value_error)?,
    })
}

fn build(
    py: Python<'_>,
    (x, f): (Vec<f64>, Vec<[usize; 3]>),
    s: Settings,
) -> PyResult<QuasistaticLayer> {
    let params = phys::QuasistaticParams {
        material: s.material,
        tolerance: s.tolerance,
        solver: s.solver,
        max_iterations: s.max_iterations,
        ..Default::default()
    }
    .with_preconditioner(s.preconditioner);
    let layer = phys::QuasistaticLayer::from_rest_mesh(&x, &f, s.density, params)
        .map_err(|e| to_py(py, e, None))?;
    Ok(QuasistaticLayer {
        inner: Arc::new(layer),
        warm: Mutex::new(HashMap::new()),
    })
}

/// μ from Python: a number (global) or an (n,) array (per vertex).
fn mu_of(mu: &Bound<'_, PyAny>, n: usize) -> PyResult<phys::Mu> {
    if let Ok(m) = mu.extract::<f64>() {
        return Ok(phys::Mu::Global(m));
    }
    let a: PyReadonlyArrayDyn<'_, f64> = mu.extract().map_err(|_| {
        PyValueError::new_err("mu must be a number or a float64 array of shape (n,)")
    })?;
    if a.shape() != [n] {
        return Err(PyValueError::new_err(format!(
            "mu has shape {:?}; expected a number or ({n},)",
            a.shape()
        )));
    }
    Ok(phys::Mu::PerVertex(a.as_array().iter().copied().collect()))
}

#[pymethods]
impl QuasistaticLayer {
    #[new]
    #[pyo3(signature = (rest, faces, *, density=1.0, k_edge=None, k_bend=None, k_axial=None, tolerance=1e-10, solver="auto", max_iterations=200, preconditioner="jacobi"))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        rest: PyReadonlyArrayDyn<'_, f64>,
        faces: PyReadonlyArrayDyn<'_, i64>,
        density: f64,
        k_edge: Option<f64>,
        k_bend: Option<f64>,
        k_axial: Option<f64>,
        tolerance: f64,
        solver: &str,
        max_iterations: usize,
        preconditioner: &str,
    ) -> PyResult<Self> {
        let s = settings(
            density,
            (k_edge, k_bend, k_axial),
            tolerance,
            solver,
            max_iterations,
            preconditioner,
        )?;
        build(py, mesh(&rest, &faces)?, s)
    }

    /// The layer of the mesh in an OBJ file (its positions are the rest state).
    #[staticmethod]
    #[pyo3(signature = (path, *, density=1.0, k_edge=None, k_bend=None, k_axial=None, tolerance=1e-10, solver="auto", max_iterations=200, preconditioner="jacobi"))]
    #[allow(clippy::too_many_arguments)]
    fn from_obj(
        py: Python<'_>,
        path: &str,
        density: f64,
        k_edge: Option<f64>,
        k_bend: Option<f64>,
        k_axial: Option<f64>,
        tolerance: f64,
        solver: &str,
        max_iterations: usize,
        preconditioner: &str,
    ) -> PyResult<Self> {
        let s = settings(
            density,
            (k_edge, k_bend, k_axial),
            tolerance,
            solver,
            max_iterations,
            preconditioner,
        )?;
        build(py, obj_mesh(path)?, s)
    }

    /// Number of vertices.
    #[getter]
    fn n_vertices(&self) -> usize {
        self.inner.n_vertices()
    }

    /// The lumped masses, (n,).
    #[getter]
    fn masses<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let m = self.inner.masses().to_vec();
        shaped(py, vec![m], false, &[self.inner.n_vertices()])
    }

    /// How many examples' equilibria are kept (warm starts).
    #[getter]
    fn warm_starts(&self) -> usize {
        self.warm.lock().map_or(0, |m| m.len())
    }

    /// Forgets every kept equilibrium.
    fn clear_warm_starts(&self) {
        self.warm.lock().unwrap_or_else(|e| e.into_inner()).clear();
    }

    /// Solves for the equilibria of `r_hat`, (n, 3) or (B, n, 3), at `mu` (a number or an
    /// (n,) array), from `init` (the shape of `r_hat`) when given, else from the kept
    /// equilibria of `ids` (one int per example), else from `r_hat`. A batch runs in parallel,
    /// the GIL released. Returns a [`QuasistaticResult`].
    #[pyo3(signature = (r_hat, mu, init=None, ids=None))]
    fn forward(
        &self,
        py: Python<'_>,
        r_hat: PyReadonlyArrayDyn<'_, f64>,
        mu: &Bound<'_, PyAny>,
        init: Option<PyReadonlyArrayDyn<'_, f64>>,
        ids: Option<Vec<i64>>,
    ) -> PyResult<QuasistaticResult> {
        let n = self.inner.n_vertices();
        let mu = mu_of(mu, n)?;
        let batch = positions(&r_hat, n, "r_hat")?;
        let starts = self.starts(&batch, init, ids.as_deref())?;
        let owner = self.inner.clone();
        let items = batch.items;
        let tape = py.detach(move || {
            Tape::try_new(owner, |layer| {
                let sols: Vec<_> = items
                    .par_iter()
                    .zip(&starts)
                    .map(|(r, s)| solve(layer, r, &mu, s.as_deref()))
                    .collect();
                sols.into_iter()
                    .enumerate()
                    .map(|(k, s)| s.map_err(|e| (k, e)))
                    .collect::<Result<Solutions, _>>()
            })
        });
        let tape = tape.map_err(|(k, e)| to_py(py, e, Some(k)))?;
        if let Some(ids) = &ids {
            let mut w = self.warm.lock().unwrap_or_else(|e| e.into_inner());
            for (id, s) in ids.iter().zip(tape.borrow_dependent()) {
                w.insert(*id, s.r_star.clone());
            }
        }
        Ok(QuasistaticResult {
            tape,
            batched: batch.batched,
        })
    }
}

/// One solve from `init` when given (falling back to r̂ when that fails), else from r̂.
fn solve<'a>(
    layer: &'a phys::QuasistaticLayer,
    r_hat: &[f64],
    mu: &phys::Mu,
    init: Option<&[f64]>,
) -> phys::Result<phys::QuasistaticSolution<'a>> {
    if let Some(x) = init {
        let start = Start {
            init: Some(x),
            cholesky_below: None,
        };
        if let Ok(s) = layer.forward_with(r_hat, mu, start) {
            return Ok(s);
        }
    }
    layer.forward(r_hat, mu)
}

impl QuasistaticLayer {
    /// Each example's start: `init`'s, the kept equilibrium of its id, or none.
    fn starts(
        &self,
        batch: &Batch,
        init: Option<PyReadonlyArrayDyn<'_, f64>>,
        ids: Option<&[i64]>,
    ) -> PyResult<Vec<Option<Vec<f64>>>> {
        let b = batch.items.len();
        if let Some(init) = init {
            let i = positions(&init, self.inner.n_vertices(), "init")?;
            if i.items.len() != b || i.batched != batch.batched {
                return Err(PyValueError::new_err("init must have the shape of r_hat"));
            }
            return Ok(i.items.into_iter().map(Some).collect());
        }
        let Some(ids) = ids else {
            return Ok(vec![None; b]);
        };
        if ids.len() != b {
            return Err(PyValueError::new_err(format!(
                "{} ids for {b} examples",
                ids.len()
            )));
        }
        let w = self.warm.lock().unwrap_or_else(|e| e.into_inner());
        Ok(ids.iter().map(|id| w.get(id).cloned()).collect())
    }
}

/// The result of [`QuasistaticLayer::forward`]: `r_star`, `stats`, and the adjoints.
#[pyclass(frozen, module = "coerce_cloth._native")]
pub struct QuasistaticResult {
    tape: Tape,
    batched: bool,
}

#[pymethods]
impl QuasistaticResult {
    /// The equilibria r*, the shape of the input.
    #[getter]
    fn r_star<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let n = self.tape.borrow_owner().n_vertices();
        let items = self
            .tape
            .borrow_dependent()
            .iter()
            .map(|s| s.r_star.clone())
            .collect();
        shaped(py, items, self.batched, &[n, 3])
    }

    /// The solver's figures: a dict (status, Newton iterations, factorizations, CG
    /// iterations, residual, energy terms, timing…), or a list of them for a batch.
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

    /// The adjoint (Eq. 14–16) of `g = ∂E/∂r*` (the shape of r_star): `(∂E/∂r̂, ∂E/∂μ,
    /// ∂E/∂μ_i)`, with `∂E/∂r̂` the shape of r_star, `∂E/∂μ` a number (a (B,) array for a
    /// batch) for a global μ and `∂E/∂μ_i` an (n,) array ((B, n)).
    #[allow(clippy::type_complexity)]
    fn vjp<'py>(
        &self,
        py: Python<'py>,
        g: PyReadonlyArrayDyn<'_, f64>,
    ) -> PyResult<(
        Bound<'py, PyArrayDyn<f64>>,
        Bound<'py, PyAny>,
        Bound<'py, PyArrayDyn<f64>>,
    )> {
        let n = self.tape.borrow_owner().n_vertices();
        let b = positions(&g, n, "g")?;
        let sols = self.tape.borrow_dependent();
        if b.batched != self.batched || b.items.len() != sols.len() {
            return Err(PyValueError::new_err("g must have the shape of r_star"));
        }
        let out: Vec<phys::Result<phys::quasistatic::QuasistaticGrad>> = py.detach(|| {
            sols.par_iter()
                .zip(&b.items)
                .map(|(s, g)| s.vjp(g))
                .collect()
        });
        let out = out
            .into_iter()
            .enumerate()
            .map(|(k, r)| r.map_err(|e| to_py(py, e, Some(k))))
            .collect::<PyResult<Vec<_>>>()?;
        let mus: Vec<f64> = out.iter().map(|g| g.mu).collect();
        let mu_i: Vec<Vec<f64>> = out.iter().map(|g| g.mu_i.clone()).collect();
        let r_hat: Vec<Vec<f64>> = out.into_iter().map(|g| g.r_hat).collect();
        let g_mu = if self.batched {
            let len = mus.len();
            shaped(py, vec![mus], false, &[len])?.into_any()
        } else {
            mus[0].into_pyobject(py)?.into_any()
        };
        Ok((
            shaped(py, r_hat, self.batched, &[n, 3])?,
            g_mu,
            shaped(py, mu_i, self.batched, &[n])?,
        ))
    }

    /// `dr*` from perturbations `dr_hat` (the shape of r_star) and, optionally, `dmu` of the
    /// per-vertex μ_i ((n,) or (B, n)).
    #[pyo3(signature = (dr_hat, dmu=None))]
    fn jvp<'py>(
        &self,
        py: Python<'py>,
        dr_hat: PyReadonlyArrayDyn<'_, f64>,
        dmu: Option<PyReadonlyArrayDyn<'_, f64>>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let n = self.tape.borrow_owner().n_vertices();
        let b = positions(&dr_hat, n, "dr_hat")?;
        let sols = self.tape.borrow_dependent();
        if b.batched != self.batched || b.items.len() != sols.len() {
            return Err(PyValueError::new_err(
                "dr_hat must have the shape of r_star",
            ));
        }
        let dmu: Vec<Vec<f64>> = match dmu {
            None => vec![vec![0.0; n]; sols.len()],
            Some(d) => {
                let v: Vec<f64> = d.as_array().iter().copied().collect();
                if v.len() != n * sols.len() {
                    return Err(PyValueError::new_err(format!(
                        "dmu has {} values; expected {} ({} examples × {n} vertices)",
                        v.len(),
                        n * sols.len(),
                        sols.len()
                    )));
                }
                v.chunks_exact(n).map(<[f64]>::to_vec).collect()
            }
        };
        let out: Vec<phys::Result<Vec<f64>>> = py.detach(|| {
            sols.par_iter()
                .zip(&b.items)
                .zip(&dmu)
                .map(|((s, d), m)| s.jvp(d, m))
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
