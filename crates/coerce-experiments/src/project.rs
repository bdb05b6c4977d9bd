//! `coerce project`: a physics postprocess of a predicted mesh file, optionally with the
//! gradient of `E = ½ Σ ‖r*_i − t_i‖²` with respect to the prediction, and the solver's
//! figures as JSON.
//!
//! Contract (kept exactly; checked against independent implementations):
//!
//! ```text
//! coerce project inextensible --rest REST.obj --input PRED.obj --out OUT.obj [--eps 0.1]
//!     [--density 1] [--target TARGET.obj --grad-out GRAD.txt] [--stats-json STATS.json]
//! coerce project quasistatic --rest REST.obj --input PRED.obj --out OUT.obj --mu 0.1
//!     [--k-edge K --k-bend K --k-axial K] [--density 1] [--target TARGET.obj --grad-out GRAD.txt]
//!     [--stats-json STATS.json]
//! ```

use crate::files::write_together;
use crate::{ExperimentError, Result};
use coerce_mesh::obj::{obj_string, read_obj, ObjData};
use coerce_mesh::{RestState, Topology};
use coerce_physics::quasistatic::{LinearSolver, Material, Start, Stiffness};
use coerce_physics::{
    InextensibilityLayer, InextensibleParams, Mu, QuasistaticLayer, QuasistaticParams, SolverStatus,
};
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The files of one postprocess.
#[derive(Clone, Debug)]
pub struct Files {
    /// Rest mesh (its positions define rest lengths and lumped masses).
    pub rest: PathBuf,
    /// Predicted mesh, same faces as `rest`.
    pub input: PathBuf,
    /// Output mesh.
    pub out: PathBuf,
    /// Areal density for the lumped masses.
    pub density: f64,
    /// Target mesh t for the loss E = ½ Σ ‖r*_i − t_i‖², with where to write dE/dr̂ (one
    /// line of three numbers per vertex).
    pub gradient: Option<(PathBuf, PathBuf)>,
    /// Where to write the solver's figures as JSON.
    pub stats_json: Option<PathBuf>,
}

/// The meshes of a postprocess, read and checked.
struct Loaded {
    input: ObjData,
    target: Option<Vec<f64>>,
    topo: Topology,
    rest_state: RestState,
    masses: Vec<f64>,
}

fn read(path: &Path, what: &str) -> Result<ObjData> {
    read_obj(path)
        .map_err(|e| ExperimentError::Input(format!("reading {what} {}: {e}", path.display())))
}

fn load(f: &Files) -> Result<Loaded> {
    if !(f.density > 0.0 && f.density.is_finite()) {
        return Err(ExperimentError::Input(format!(
            "--density must be a positive number, got {}",
            f.density
        )));
    }
    check_outputs(f)?;
    let rest = read(&f.rest, "--rest")?;
    let input = read(&f.input, "--input")?;
    plausible(&input.positions, "--input", &f.input)?;
    let nv = rest.positions.len() / 3;
    if input.positions.len() != rest.positions.len() {
        return Err(ExperimentError::Input(format!(
            "--input has {} vertices but --rest has {nv}",
            input.positions.len() / 3
        )));
    }
    if input.faces != rest.faces {
        return Err(ExperimentError::Input(format!(
            "--input and --rest must share their faces ({} vs {} triangles, or different indices)",
            input.faces.len(),
            rest.faces.len()
        )));
    }
    let target = match &f.gradient {
        Some((p, _)) => {
            let t = read(p, "--target")?;
            plausible(&t.positions, "--target", p)?;
            if t.positions.len() != rest.positions.len() {
                return Err(ExperimentError::Input(format!(
                    "--target has {} vertices but --rest has {nv}",
                    t.positions.len() / 3
                )));
            }
            Some(t.positions)
        }
        None => None,
    };
    let (topo, rest_state, masses) = RestState::from_mesh(&rest.positions, &rest.faces, f.density)
        .map_err(|e| ExperimentError::Input(format!("rest state of {}: {e}", f.rest.display())))?;
    Ok(Loaded {
        input,
        target,
        topo,
        rest_state,
        masses,
    })
}

/// Writes r* (with the input's faces, texture coordinates and groups), the gradient and the
/// figures.
fn write_outputs(
    f: &Files,
    l: &Loaded,
    r_star: &[f64],
    grad: Option<&[f64]>,
    stats: &Value,
) -> Result<()> {
    if let Some(k) = r_star.iter().position(|v| !v.is_finite()) {
        return Err(ExperimentError::Input(format!(
            "the solve returned a non-finite position (vertex {}); nothing written",
            k / 3
        )));
    }
    let mut out = l.input.clone();
    out.positions = r_star.to_vec();
    // all together (a failure on the way leaves the old files, or none); `-` is stdout
    let mesh = obj_string(&out);
    let mut files: Vec<(&Path, Vec<u8>)> = vec![(&f.out, mesh.into_bytes())];
    if let (Some((_, p)), Some(g)) = (&f.gradient, grad) {
        let mut s = String::with_capacity(g.len() * 24);
        for v in g.chunks_exact(3) {
            let _ = writeln!(s, "{} {} {}", v[0], v[1], v[2]);
        }
        files.push((p, s.into_bytes()));
    }
    if let Some(p) = &f.stats_json {
        let text = serde_json::to_string_pretty(stats).map_err(|e| ExperimentError::io(p, e))?;
        files.push((p, text.into_bytes()));
    }
    let refs: Vec<(&Path, &[u8])> = files.iter().map(|(p, b)| (*p, b.as_slice())).collect();
    write_together(&refs)
}

/// Checks that the outputs of a postprocess can be written (regular files or new paths, or
/// `-`) before anything is solved.
fn check_outputs(f: &Files) -> Result<()> {
    let grad = f.gradient.as_ref().map(|g| g.1.as_path());
    for p in std::iter::once(f.out.as_path())
        .chain(grad)
        .chain(f.stats_json.as_deref())
    {
        if p != Path::new("-") {
            coerce_mesh::files::check_output(p)
                .map_err(|e| ExperimentError::Input(e.to_string()))?;
        }
    }
    Ok(())
}

/// Checks that every coordinate of a mesh read as `what` is within
/// ±[`coerce_mesh::mesh::MAX_COORDINATE`].
fn plausible(x: &[f64], what: &str, path: &Path) -> Result<()> {
    coerce_mesh::mesh::check_magnitude(x)
        .map_err(|e| ExperimentError::Input(format!("{what} {}: {e}", path.display())))
}

/// `½ Σ ‖r − t‖²` and its gradient `r − t`.
fn loss_and_grad(r: &[f64], t: &[f64]) -> (f64, Vec<f64>) {
    let g: Vec<f64> = r.iter().zip(t).map(|(a, b)| a - b).collect();
    (0.5 * g.iter().map(|v| v * v).sum::<f64>(), g)
}

/// Adds `extra`'s fields to the object `v`.
fn with(mut v: Value, extra: Value) -> Value {
    if let (Some(m), Value::Object(e)) = (v.as_object_mut(), extra) {
        m.extend(e);
    }
    v
}

/// The inextensibility projection (Eq. 1) of `files.input`; returns the line to print.
pub fn inextensible(files: &Files, params: InextensibleParams) -> Result<String> {
    let l = load(files)?;
    let eps = params.eps;
    let layer = InextensibilityLayer::new(&l.topo, &l.rest_state, &l.masses, params)?;
    let sol = layer.forward(&l.input.positions).map_err(|e| {
        ExperimentError::Input(format!("the inextensibility projection failed: {e}"))
    })?;
    let st = &sol.stats;
    let (mut loss, mut grad, mut bwd) = (None, None, 0.0);
    if let Some(t) = &l.target {
        let (e, g) = loss_and_grad(&sol.r_star, t);
        let t0 = Instant::now();
        grad = Some(sol.vjp(&g)?);
        bwd = t0.elapsed().as_secs_f64();
        loss = Some(e);
    }
    let stats = with(
        serde_json::to_value(st).map_err(|e| ExperimentError::Input(e.to_string()))?,
        json!({
            "solver": "coerce-ipm",
            "polished": st.status == SolverStatus::Polished,
            "backward_seconds": bwd,
            "loss": loss,
            "eps": eps,
            "vertices": l.topo.n_vertices,
            "edges": l.topo.edges.len(),
        }),
    );
    write_outputs(files, &l, &sol.r_star, grad.as_deref(), &stats)?;
    Ok(format!(
        "inextensible: {} iterations + {} polish, {} active of {} edges, max violation {:.2e} (input {:.3}), {:.1} ms -> {}",
        st.iterations,
        st.polish_iterations,
        st.active_constraints,
        l.topo.edges.len(),
        st.max_violation,
        st.input_max_violation,
        st.forward_seconds * 1e3,
        files.out.display()
    ))
}

/// The material of uniform spring constants where given, the default elsewhere.
pub fn material(k_edge: Option<f64>, k_bend: Option<f64>, k_axial: Option<f64>) -> Material {
    let d = Material::default();
    let pick = |k: Option<f64>, def: Stiffness| k.map(Stiffness::Uniform).unwrap_or(def);
    Material {
        edge: pick(k_edge, d.edge),
        bend: pick(k_bend, d.bend),
        axial: pick(k_axial, d.axial),
    }
}

/// The `solver` field of STATS.json for a quasistatic solve.
fn solver_name(s: LinearSolver) -> &'static str {
    match s {
        LinearSolver::Cholesky => "newton-cholesky",
        LinearSolver::CholeskyReuse => "newton-cholesky-reuse",
        LinearSolver::Pcg => "newton-pcg",
        LinearSolver::Auto => "newton-auto",
    }
}

/// Newton's start: the mesh `init` (same faces as the input), or the input itself.
fn start_positions(init: Option<&Path>, input: &ObjData) -> Result<Vec<f64>> {
    let Some(p) = init else {
        return Ok(input.positions.clone());
    };
    let m = read(p, "--init")?;
    plausible(&m.positions, "--init", p)?;
    if m.positions.len() != input.positions.len() || m.faces != input.faces {
        return Err(ExperimentError::Input(format!(
            "--init has {} vertices and {} triangles, --input {} and {} (the faces must be the same)",
            m.positions.len() / 3,
            m.faces.len(),
            input.positions.len() / 3,
            input.faces.len()
        )));
    }
    Ok(m.positions)
}

/// The quasistatic postprocess (Sec. 5) of `files.input` at global `mu`, from `init` when
/// given; returns the line to print.
pub fn quasistatic(
    files: &Files,
    params: QuasistaticParams,
    mu: f64,
    init: Option<&Path>,
) -> Result<String> {
    let l = load(files)?;
    let start = start_positions(init, &l.input)?;
    if !(mu > 0.0 && mu.is_finite()) {
        return Err(ExperimentError::Input(format!(
            "--mu must be a positive number, got {mu}"
        )));
    }
    let solver = params.solver;
    let layer = QuasistaticLayer::new(&l.topo, &l.rest_state, &l.masses, params)?;
    let from = Start {
        init: Some(&start),
        cholesky_below: None,
    };
    let sol = layer
        .forward_with(&l.input.positions, &Mu::Global(mu), from)
        .map_err(|e| ExperimentError::Input(format!("the quasistatic solve failed: {e}")))?;
    let st = &sol.stats;
    let (mut loss, mut grad, mut dmu, mut bwd) = (None, None, None, 0.0);
    if let Some(t) = &l.target {
        let (e, g) = loss_and_grad(&sol.r_star, t);
        let t0 = Instant::now();
        let gr = sol.vjp(&g)?;
        bwd = t0.elapsed().as_secs_f64();
        loss = Some(e);
        dmu = Some(gr.mu);
        grad = Some(gr.r_hat);
    }
    let ratios = coerce_physics::bench::stretch_ratios(
        &sol.r_star,
        &l.topo.edges,
        &l.rest_state.edge_lengths,
    );
    let max_stretch = ratios.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - 1.0;
    let e = st.energy;
    let stats = with(
        serde_json::to_value(st).map_err(|e| ExperimentError::Input(e.to_string()))?,
        json!({
            "solver": solver_name(solver),
            "iterations": st.newton_iterations,
            "backward_seconds": bwd,
            "objective": e.total(),
            "active_constraints": 0,
            "max_violation": max_stretch,
            "dE_dmu": dmu,
            "loss": loss,
            "mu": mu,
            "warm_start": init.is_some(),
            "vertices": l.topo.n_vertices,
            "edges": l.topo.edges.len(),
        }),
    );
    write_outputs(files, &l, &sol.r_star, grad.as_deref(), &stats)?;
    Ok(format!(
        "quasistatic: {} Newton iterations, residual {:.1e}, energy {:.4e} (stretching {:.3e}, compression {:.3e}), {:.1} ms -> {}",
        st.newton_iterations,
        st.residual,
        e.total(),
        e.stretching,
        e.compression,
        st.forward_seconds * 1e3,
        files.out.display()
    ))
}
