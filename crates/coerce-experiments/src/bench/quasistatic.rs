//! `coerce bench quasistatic`: the quasistatic layer on the `paper` shirt with each linear
//! solver and μ, in units of one numeric factorization of the same Hessian measured in the
//! same run.

use super::{median, paper_shirt};
use crate::{ExperimentError, Progress, Result};
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_physics::bench::smooth_displacement;
use coerce_physics::quasistatic::{LinearSolver, NewtonMatrix, QuasistaticStats};
use coerce_physics::{Mu, QuasistaticLayer, QuasistaticParams};
use serde::Serialize;
use std::path::PathBuf;
use std::time::Instant;

/// What to run.
#[derive(Clone, Debug)]
pub struct Options {
    /// Repetitions (the median is reported).
    pub repeat: usize,
    /// A prediction of the `paper` shirt (OBJ, vertex order of `coerce garment --preset
    /// paper`) to use as r̂ instead of the synthetic distortion.
    pub input: Option<PathBuf>,
    /// The layer's parameters (their `solver` is replaced by each of `solvers`).
    pub params: QuasistaticParams,
    /// The linear solvers (all when empty).
    pub solvers: Vec<LinearSolver>,
    /// The μ (1, 0.1 and 0.01 when empty).
    pub mus: Vec<f64>,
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
    /// The linear solver.
    pub solver: LinearSolver,
    /// μ.
    pub mu: f64,
    /// The last repetition's figures (`forward_seconds` the median), absent on failure.
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub stats: Option<QuasistaticStats>,
    /// The CG budget of [`LinearSolver::Auto`].
    pub auto_cg_budget: usize,
    /// Median backward time (s).
    pub backward_seconds: f64,
    /// Median time of one numeric factorization of the exact Hessian at r* (s).
    pub factorization_seconds: f64,
    /// The error, when the solve failed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

const HEADER: &str = "| solver | μ | Newton its | factorizations | forward ms | backward ms | one factorization ms | forward / factorization | backward / factorization |\n|---|---|---|---|---|---|---|---|---|";

/// The prediction r̂: the input file, or the inflated shirt with a smooth distortion.
fn prediction(input: &Option<PathBuf>, n: usize) -> Result<Vec<f64>> {
    match input {
        Some(path) => {
            let m = coerce_mesh::obj::read_obj(path)?.mesh()?;
            if m.n_vertices() != n {
                return Err(ExperimentError::Input(format!(
                    "{} has {} vertices, the paper shirt {n}",
                    path.display(),
                    m.n_vertices()
                )));
            }
            Ok(m.positions)
        }
        None => {
            let x = tshirt(TShirtPreset::Paper)?.pillow_positions(0.1);
            Ok(smooth_displacement(&x, 0.6, 0.15, 3))
        }
    }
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
    let inst = paper_shirt()?;
    let rh = prediction(&o.input, inst.topo.n_vertices)?;
    progress.note(HEADER);
    let mut rows = Vec::new();
    for solver in solvers {
        let params = QuasistaticParams {
            solver,
            ..o.params.clone()
        };
        let layer = QuasistaticLayer::new(&inst.topo, &inst.rest, &inst.masses, params)?;
        for &mu in &mus {
            let row = one(&layer, &rh, mu, o.repeat)?;
            progress.note(&line(&row, &layer));
            rows.push(row);
        }
    }
    Ok(rows)
}

/// One solver and μ, `repeat` times; a failure is a result of the benchmark, not its end.
fn one(layer: &QuasistaticLayer, rh: &[f64], mu: f64, repeat: usize) -> Result<Row> {
    let solver = layer.params().solver;
    let (mut f, mut bw, mut fac) = (vec![], vec![], vec![]);
    let mut last = None;
    let mut row = Row {
        solver,
        mu,
        stats: None,
        auto_cg_budget: layer.auto_cg_budget(),
        backward_seconds: 0.0,
        factorization_seconds: 0.0,
        error: None,
    };
    for _ in 0..repeat {
        let t = Instant::now();
        let sol = match layer.forward(rh, &Mu::Global(mu)) {
            Ok(s) => s,
            Err(e) => {
                row.error = Some(e.to_string());
                return Ok(row);
            }
        };
        f.push(t.elapsed().as_secs_f64());
        let t = Instant::now();
        sol.vjp(rh)?;
        bw.push(t.elapsed().as_secs_f64());
        // one numeric factorization of the same matrix, same run
        let t = Instant::now();
        layer.factor_hessian_at(&sol.r_star, &vec![mu; layer.n_vertices()])?;
        fac.push(t.elapsed().as_secs_f64());
        last = Some(sol.stats.clone());
    }
    if let Some(mut s) = last {
        s.forward_seconds = median(f);
        row.stats = Some(s);
        row.backward_seconds = median(bw);
        row.factorization_seconds = median(fac);
    }
    Ok(row)
}

/// The table line(s) of a row.
fn line(r: &Row, layer: &QuasistaticLayer) -> String {
    let solver = format!("{:?}", r.solver);
    let mu = r.mu;
    let Some(s) = &r.stats else {
        let e = r.error.as_deref().unwrap_or("no repetition");
        return format!("| {solver} | {mu} | failed: {e} | | | | | | |");
    };
    let (fm, bm, cm) = (
        s.forward_seconds,
        r.backward_seconds,
        r.factorization_seconds,
    );
    let mut out = format!(
        "| {solver} | {mu} | {} | {} | {:.1} | {:.2} | {:.1} | {:.1} | {:.2} |",
        s.newton_iterations,
        s.factorizations,
        fm * 1e3,
        bm * 1e3,
        cm * 1e3,
        fm / cm,
        bm / cm
    );
    if r.solver == LinearSolver::Auto {
        out.push_str(&format!(
            "\n|  | (auto: CG budget {} per solve, PCG until Newton iteration {}, {} CG iterations) | | | | | | | |",
            layer.auto_cg_budget(),
            s.switched_to_cholesky.map_or("end".to_string(), |k| k.to_string()),
            s.cg_iterations
        ));
    }
    out
}
