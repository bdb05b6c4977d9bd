//! `coerce bench quasistatic`: the quasistatic layer on the `paper` shirt (or any rest mesh)
//! with each linear solver and μ, on one or many predictions, in units of one numeric
//! factorization of the same Hessian measured in the same run; with several predictions, the
//! median and worst forward and backward times per solver and μ.

use super::{from_obj, median, paper_shirt, Instance};
use crate::{ExperimentError, Progress, Result};
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_physics::bench::smooth_displacement;
use coerce_physics::quasistatic::{
    AdjointSolve, LinearSolver, NewtonMatrix, Preconditioner, QuasistaticStats,
};
use coerce_physics::{Mu, QuasistaticLayer, QuasistaticParams};
use serde::Serialize;
use std::path::PathBuf;
use std::time::Instant;

/// What to run.
#[derive(Clone, Debug)]
pub struct Options {
    /// Repetitions (the median is reported).
    pub repeat: usize,
    /// The rest mesh of the predictions (OBJ, pressed flat; masses at 0.15 kg/m²); `None`:
    /// the built-in `paper` shirt.
    pub rest: Option<PathBuf>,
    /// Predictions of that mesh (OBJ, its vertex order) to use as r̂; empty: the synthetic
    /// distortion of the inflated `paper` shirt.
    pub inputs: Vec<PathBuf>,
    /// The layer's parameters (their `solver` is replaced by each of `solvers`).
    pub params: QuasistaticParams,
    /// The linear solvers (all when empty).
    pub solvers: Vec<LinearSolver>,
    /// The μ (1, 0.1 and 0.01 when empty).
    pub mus: Vec<f64>,
    /// Where to write each solve's r* (`.npy`, `3n` float64 values, named by
    /// [`solution_name`]), to compare another build's equilibria with `against`.
    pub solutions: Option<PathBuf>,
    /// A folder of r* written by `solutions`: each row reports `max |r* − r*(against)|`.
    pub against: Option<PathBuf>,
}

impl Options {
    /// The defaults with these parameters' switches: no extrapolation, the shifted exact
    /// Hessian, lumped bending couplings.
    pub fn params(extrapolate: bool, shifted: bool, lump_bending: bool) -> QuasistaticParams {
        QuasistaticParams {
            extrapolate,
            lump_bending,
            newton_matrix: if shifted {
                NewtonMatrix::ShiftedExact
            } else {
                NewtonMatrix::DefinitenessFix
            },
            ..Default::default()
        }
    }
}

/// One solver and μ: its figures, or its error.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// The prediction: its file name, or `synthetic`.
    pub input: String,
    /// The linear solver.
    pub solver: LinearSolver,
    /// The preconditioner of the Newton steps' PCG.
    pub newton_preconditioner: Preconditioner,
    /// μ.
    pub mu: f64,
    /// The last repetition's figures (`forward_seconds` the median), absent on failure.
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub stats: Option<QuasistaticStats>,
    /// The CG budget of [`LinearSolver::Auto`].
    pub auto_cg_budget: usize,
    /// Median backward time (s).
    pub backward_seconds: f64,
    /// How the last repetition's backward pass solved its adjoint system.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub adjoint: Option<AdjointSolve>,
    /// Median time of one numeric factorization of the exact Hessian at r* (s).
    pub factorization_seconds: f64,
    /// The error, when the solve failed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// `max_i |r*_i − r*_i(against)|` (m, over all coordinates) against [`Options::against`].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub delta_r_star: Option<f64>,
    /// The backward pass's `∂L/∂r̂` (for the cotangent `∂L/∂r* = r̂`) against
    /// [`Options::against`]'s: `‖Δ‖∞ / ‖∂L/∂r̂(against)‖∞`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub delta_gradient: Option<f64>,
}

/// The file name of one solve's r* in [`Options::solutions`] (input, solver and μ); its
/// backward pass's `∂L/∂r̂` has `_grad` before the extension.
pub fn solution_name(input: &str, solver: LinearSolver, mu: f64) -> String {
    let stem = input.strip_suffix(".obj").unwrap_or(input);
    format!("{stem}_{solver:?}_mu{mu}.npy").to_lowercase()
}

/// `max |a − b|` and `max |b|` over the values of a saved array `path` (`b`) and `a`.
fn max_difference(path: &std::path::Path, a: &[f64]) -> Result<(f64, f64)> {
    let bytes = std::fs::read(path).map_err(|e| ExperimentError::io(path, e))?;
    let old = coerce_mesh::npy::parse_npy(&bytes, &path.display().to_string())?;
    if old.data.len() != a.len() {
        return Err(ExperimentError::Input(format!(
            "{}: {} values, this solve {}",
            path.display(),
            old.data.len(),
            a.len()
        )));
    }
    Ok(a.iter()
        .zip(&old.data)
        .fold((0.0f64, 0.0f64), |(m, s), (x, y)| {
            (m.max((x - y).abs()), s.max(y.abs()))
        }))
}

/// Writes `values` as a float64 `.npy` file, atomically.
fn save_npy(path: &std::path::Path, values: &[f64]) -> Result<()> {
    let data: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
    let bytes = coerce_mesh::npy::npy_bytes("<f8", &[values.len()], &data);
    Ok(coerce_mesh::files::write_atomic(path, &bytes)?)
}

const HEADER: &str = "| input | solver | μ | Newton its | factorizations | CG its | forward ms | backward ms | adjoint | one factorization ms | forward / factorization | backward / factorization |\n|---|---|---|---|---|---|---|---|---|---|---|---|";

/// The predictions r̂ with their names: the input files (each with the rest mesh's vertex
/// count), or the inflated `paper` shirt with a smooth distortion.
fn predictions(inputs: &[PathBuf], mesh: &Instance) -> Result<Vec<(String, Vec<f64>)>> {
    let n = mesh.topo.n_vertices;
    if inputs.is_empty() {
        let x = tshirt(TShirtPreset::Paper)?.pillow_positions(0.1);
        return Ok(vec![(
            "synthetic".into(),
            smooth_displacement(&x, 0.6, 0.15, 3),
        )]);
    }
    inputs
        .iter()
        .map(|path| {
            let m = coerce_mesh::obj::read_obj(path)?.mesh()?;
            if m.n_vertices() != n {
                return Err(ExperimentError::Input(format!(
                    "{} has {} vertices, the rest mesh ({}) {n}",
                    path.display(),
                    m.n_vertices(),
                    mesh.name
                )));
            }
            let name = path.file_name().map_or_else(
                || path.display().to_string(),
                |f| f.to_string_lossy().into(),
            );
            Ok((name, m.positions))
        })
        .collect()
}

/// Runs the benchmark; notes the table.
pub fn run(o: &Options, progress: &dyn Progress) -> Result<Vec<Row>> {
    let solvers = if o.solvers.is_empty() {
        LinearSolver::ALL.to_vec()
    } else {
        o.solvers.clone()
    };
    let mus = if o.mus.is_empty() {
        vec![1.0, 0.1, 0.01]
    } else {
        o.mus.clone()
    };
    if let Some(mu) = mus.iter().find(|m| !(m.is_finite() && **m > 0.0)) {
        return Err(ExperimentError::Input(format!(
            "--mu {mu}: must be positive"
        )));
    }
    // the synthetic distortion belongs to the built-in shirt: a rest mesh needs predictions
    if o.rest.is_some() && o.inputs.is_empty() {
        return Err(ExperimentError::Input(
            "--rest needs --input: the synthetic distortion is of the built-in shirt".into(),
        ));
    }
    let inst = match &o.rest {
        Some(path) => from_obj(path)?,
        None => paper_shirt()?,
    };
    let inputs = predictions(&o.inputs, &inst)?;
    progress.note(HEADER);
    let mut rows = Vec::new();
    for solver in solvers {
        let params = QuasistaticParams {
            solver,
            ..o.params.clone()
        };
        let layer = QuasistaticLayer::new(&inst.topo, &inst.rest, &inst.masses, params)?;
        for (name, rh) in &inputs {
            for &mu in &mus {
                let (mut row, r_star) = one(&layer, rh, mu, o.repeat)?;
                row.input = name.clone();
                if let Some(r) = &r_star {
                    compare_and_save(o, &mut row, r)?;
                }
                progress.note(&line(&row, &layer));
                rows.push(row);
            }
        }
    }
    if inputs.len() > 1 {
        progress.note(&summary(&rows));
    }
    Ok(rows)
}

/// Per solver and μ over the predictions: median and worst forward and backward ms of the
/// solves that succeeded, the failed ones counted apart, and Newton iterations,
/// factorizations and CG iterations summed.
fn summary(rows: &[Row]) -> String {
    let against = rows.iter().any(|r| r.delta_r_star.is_some());
    let mut out = String::from(
        "| solver | μ | predictions | failed | forward ms: median / worst | backward ms: median / worst | Newton its (sum) | factorizations (sum) | CG its (sum) |",
    );
    out.push_str(if against {
        " against: ‖Δr*‖∞ > 0.01 mm | max ‖Δr*‖∞ (m) | max gradient Δ (relative) |\n|---|---|---|---|---|---|---|---|---|---|---|---|"
    } else {
        "\n|---|---|---|---|---|---|---|---|---|"
    });
    let mut keys: Vec<(LinearSolver, f64)> = Vec::new();
    for r in rows {
        if !keys.contains(&(r.solver, r.mu)) {
            keys.push((r.solver, r.mu));
        }
    }
    for (solver, mu) in keys {
        let group: Vec<&Row> = rows
            .iter()
            .filter(|r| r.solver == solver && r.mu == mu)
            .collect();
        let ok: Vec<(&Row, &QuasistaticStats)> = group
            .iter()
            .filter_map(|r| r.stats.as_ref().map(|s| (*r, s)))
            .collect();
        let failed = group.len() - ok.len();
        let fw: Vec<f64> = ok.iter().map(|(_, s)| s.forward_seconds * 1e3).collect();
        let bw: Vec<f64> = ok.iter().map(|(r, _)| r.backward_seconds * 1e3).collect();
        let worst = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
        let med = |v: &[f64]| {
            if v.is_empty() {
                f64::NAN
            } else {
                median(v.to_vec())
            }
        };
        let sum = |f: fn(&QuasistaticStats) -> usize| ok.iter().map(|(_, s)| f(s)).sum::<usize>();
        out.push_str(&format!(
            "\n| {solver:?} | {mu} | {} | {failed} | {:.1} / {:.1} | {:.2} / {:.2} | {} | {} | {} |",
            group.len(),
            med(&fw),
            worst(&fw),
            med(&bw),
            worst(&bw),
            sum(|s| s.newton_iterations),
            sum(|s| s.factorizations),
            sum(|s| s.cg_iterations),
        ));
        if against {
            out.push_str(&against_columns(&group));
        }
    }
    out
}

/// The summary's columns against [`Options::against`]: how many solves moved by more than
/// 0.01 mm (another local minimum, or the same one less accurately), the largest |Δr*| and
/// gradient difference.
fn against_columns(group: &[&Row]) -> String {
    let d: Vec<f64> = group.iter().filter_map(|r| r.delta_r_star).collect();
    let g = group
        .iter()
        .filter_map(|r| r.delta_gradient)
        .fold(0.0, f64::max);
    let moved = d.iter().filter(|&&v| v > 1e-5).count();
    let max = d.iter().copied().fold(0.0, f64::max);
    format!(" {moved} of {} | {max:.2e} | {g:.2e} |", d.len())
}

/// One solve's r* and its backward pass's `∂L/∂r̂` (for the cotangent r̂).
type Solved = (Vec<f64>, Vec<f64>);

/// Writes r* and `∂L/∂r̂` into [`Options::solutions`] and compares them with
/// [`Options::against`].
fn compare_and_save(o: &Options, row: &mut Row, (r_star, grad): &Solved) -> Result<()> {
    let name = solution_name(&row.input, row.solver, row.mu);
    let grad_name = name.replace(".npy", "_grad.npy");
    if let Some(dir) = &o.against {
        row.delta_r_star = Some(max_difference(&dir.join(&name), r_star)?.0);
        let (d, scale) = max_difference(&dir.join(&grad_name), grad)?;
        row.delta_gradient = Some(d / scale.max(f64::MIN_POSITIVE));
    }
    if let Some(dir) = &o.solutions {
        std::fs::create_dir_all(dir).map_err(|e| ExperimentError::io(dir, e))?;
        save_npy(&dir.join(&name), r_star)?;
        save_npy(&dir.join(&grad_name), grad)?;
    }
    Ok(())
}

/// One solver and μ, `repeat` times, with the last repetition's r*; a failure is a result of
/// the benchmark, not its end.
fn one(
    layer: &QuasistaticLayer,
    rh: &[f64],
    mu: f64,
    repeat: usize,
) -> Result<(Row, Option<Solved>)> {
    let solver = layer.params().solver;
    let (mut f, mut bw, mut fac) = (vec![], vec![], vec![]);
    let mut last = None;
    let mut row = Row {
        input: String::new(),
        solver,
        newton_preconditioner: layer.params().newton_preconditioner,
        mu,
        stats: None,
        auto_cg_budget: layer.auto_cg_budget(),
        backward_seconds: 0.0,
        adjoint: None,
        factorization_seconds: 0.0,
        error: None,
        delta_r_star: None,
        delta_gradient: None,
    };
    let mut r_star = None;
    for _ in 0..repeat {
        let t = Instant::now();
        let sol = match layer.forward(rh, &Mu::Global(mu)) {
            Ok(s) => s,
            Err(e) => {
                row.error = Some(e.to_string());
                return Ok((row, None));
            }
        };
        f.push(t.elapsed().as_secs_f64());
        let t = Instant::now();
        let grad = sol.vjp(rh)?;
        bw.push(t.elapsed().as_secs_f64());
        row.adjoint = Some(grad.adjoint);
        // one numeric factorization of the same matrix, same run
        let t = Instant::now();
        layer.factor_hessian_at(&sol.r_star, &vec![mu; layer.n_vertices()])?;
        fac.push(t.elapsed().as_secs_f64());
        last = Some(sol.stats.clone());
        r_star = Some((sol.r_star.clone(), grad.r_hat));
    }
    if let Some(mut s) = last {
        s.forward_seconds = median(f);
        row.stats = Some(s);
        row.backward_seconds = median(bw);
        row.factorization_seconds = median(fac);
    }
    Ok((row, r_star))
}

/// The table line(s) of a row.
fn line(r: &Row, layer: &QuasistaticLayer) -> String {
    let solver = format!("{:?}", r.solver);
    let (mu, input) = (r.mu, &r.input);
    let Some(s) = &r.stats else {
        let e = r.error.as_deref().unwrap_or("no repetition");
        return format!("| {input} | {solver} | {mu} | failed: {e} | | | | | | | | |");
    };
    let (fm, bm, cm) = (
        s.forward_seconds,
        r.backward_seconds,
        r.factorization_seconds,
    );
    let mut out = format!(
        "| {input} | {solver} | {mu} | {} | {} | {} | {:.1} | {:.2} | {} | {:.1} | {:.1} | {:.2} |",
        s.newton_iterations,
        s.factorizations,
        s.cg_iterations,
        fm * 1e3,
        bm * 1e3,
        adjoint_name(r.adjoint),
        cm * 1e3,
        fm / cm,
        bm / cm
    );
    if let (Some(d), Some(dg)) = (r.delta_r_star, r.delta_gradient) {
        out.push_str(&format!(
            "\n|  | | (against: ‖Δr*‖∞ = {d:.2e} m, gradient {dg:.2e} relative) | | | | | | | | | |"
        ));
    }
    if r.solver == LinearSolver::Auto {
        out.push_str(&format!(
            "\n|  | | (auto: CG budget {} per solve, PCG until Newton iteration {}) | | | | | | | | | |",
            layer.auto_cg_budget(),
            s.switched_to_cholesky.map_or("end".to_string(), |k| k.to_string()),
        ));
    }
    out
}

/// The adjoint column: how `H(r*) η = g` was solved, with its CG iterations.
fn adjoint_name(a: Option<AdjointSolve>) -> String {
    match a {
        Some(AdjointSolve::KeptFactor(k)) => format!("kept factor + {k} CG"),
        Some(AdjointSolve::BlockJacobi(k)) => format!("block-Jacobi PCG, {k} its"),
        Some(AdjointSolve::IncompleteCholesky(k)) => format!("incomplete Cholesky PCG, {k} its"),
        Some(AdjointSolve::Factorization) => "factorization".into(),
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Silent;

    /// `--solutions` writes what `--against` reads back: the same settings give zero
    /// differences, a looser forward tolerance gives small positive ones, and a folder of
    /// another mesh's solutions is an error naming the file.
    #[test]
    fn solutions_written_by_one_run_are_compared_by_the_next() {
        let dir = std::env::temp_dir().join(format!("coerce_qs_against_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let (x, f) = coerce_physics::bench::grid_sheet(9, 8, 0.05);
        let rest = dir.join("rest.obj");
        let pred = dir.join("pred.obj");
        coerce_mesh::obj::write_mesh_obj(&rest, &x, &f).unwrap();
        let rh = smooth_displacement(&x, 0.4, 0.2, 1);
        coerce_mesh::obj::write_mesh_obj(&pred, &rh, &f).unwrap();
        let opts = |tolerance: f64, solutions: Option<PathBuf>, against: Option<PathBuf>| Options {
            repeat: 1,
            rest: Some(rest.clone()),
            inputs: vec![pred.clone()],
            params: QuasistaticParams {
                tolerance,
                ..Default::default()
            },
            solvers: vec![LinearSolver::Cholesky],
            mus: vec![0.1],
            solutions,
            against,
        };
        let reference = dir.join("ref");
        let rows = run(&opts(1e-12, Some(reference.clone()), None), &Silent).unwrap();
        assert!(rows[0].delta_r_star.is_none());
        let name = solution_name("pred.obj", LinearSolver::Cholesky, 0.1);
        assert!(reference.join(&name).exists());
        assert!(reference.join(name.replace(".npy", "_grad.npy")).exists());
        let same = run(&opts(1e-12, None, Some(reference.clone())), &Silent).unwrap();
        assert_eq!(same[0].delta_r_star, Some(0.0));
        assert_eq!(same[0].delta_gradient, Some(0.0));
        let table = summary(&same);
        assert!(table.contains("| 0 of 1 | 0.00e0 | 0.00e0 |"), "{table}");
        let loose = run(&opts(1e-3, None, Some(reference.clone())), &Silent).unwrap();
        let (d, g) = (
            loose[0].delta_r_star.unwrap(),
            loose[0].delta_gradient.unwrap(),
        );
        println!("tolerance 1e-3 against 1e-12: |Δr*| {d:.2e} m, gradient {g:.2e}");
        assert!(d > 0.0 && d < 1e-2 && g > 0.0, "{d} {g}");
        // solutions of a mesh with other vertex counts
        let other = dir.join("other");
        std::fs::create_dir_all(&other).unwrap();
        save_npy(&other.join(&name), &[0.0; 6]).unwrap();
        let err = run(&opts(1e-12, None, Some(other)), &Silent).unwrap_err();
        assert!(err.to_string().contains(&name), "{err}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
