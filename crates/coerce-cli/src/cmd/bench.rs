//! `coerce bench`: speed of the physics layers, with the reference measured in the same run
//! (Clarabel for the projection; one numeric Cholesky factorization of the same Hessian for the
//! quasistatic layer). Prints a Markdown table; `--json` also writes the figures.

use super::write_text;
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_mesh::{RestState, Topology};
use coerce_physics::bench::{grid_sheet, smooth_displacement, stretch_ratios};
use coerce_physics::inextensible::reference::ConicForm;
use coerce_physics::quasistatic::LinearSolver;
use coerce_physics::{
    InextensibilityLayer, InextensibleParams, InextensibleStats, Mu, QuasistaticLayer,
    QuasistaticParams,
};
use serde_json::json;
use std::path::PathBuf;
use std::time::Instant;

/// The benchmarks.
#[derive(clap::Subcommand)]
pub enum Bench {
    /// Inextensibility projection: ours vs Clarabel, forward and backward.
    Inextensible {
        /// Repetitions per instance (the median is reported).
        #[arg(long, default_value_t = 3)]
        repeat: usize,
        /// Skip the 4× larger grid.
        #[arg(long)]
        small: bool,
        /// Our solver on every edge from the start, without the working set.
        #[arg(long)]
        no_working_set: bool,
        /// Write the figures as JSON.
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// Quasistatic layer on the paper shirt, in units of one numeric factorization.
    Quasistatic {
        /// Repetitions (the median is reported).
        #[arg(long, default_value_t = 3)]
        repeat: usize,
        /// Write the figures as JSON.
        #[arg(long)]
        json: Option<PathBuf>,
        /// A prediction of the `paper` shirt (OBJ, vertex order of `coerce garment --preset
        /// paper`) to use as r̂ instead of the synthetic distortion, e.g.
        /// docs/bench_inputs/paper_baseline_prediction.obj (a trained network's output).
        #[arg(long)]
        input: Option<PathBuf>,
        /// Turn off the extrapolation of full Newton steps (QuasistaticParams::extrapolate).
        #[arg(long)]
        no_extrapolate: bool,
        /// Newton matrix NewtonMatrix::ShiftedExact instead of the definiteness fix.
        #[arg(long)]
        shifted: bool,
        /// Newton matrices on the edge pattern, the bending couplings lumped onto the diagonal
        /// (QuasistaticParams::lump_bending, the simulator's setting).
        #[arg(long)]
        lump_bending: bool,
        /// Only these linear solvers (repeatable: cholesky, reuse, pcg, auto; default all), e.g.
        /// to profile one of them.
        #[arg(long)]
        solver: Vec<String>,
        /// Only these μ (repeatable; default 1, 0.1 and 0.01).
        #[arg(long)]
        mu: Vec<f64>,
    },
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

struct Instance {
    name: String,
    topo: Topology,
    rest: RestState,
    masses: Vec<f64>,
    x: Vec<f64>,
    size: f64,
    /// Strain amplitude of the benchmark displacement (edges stretched by up to about this).
    amp: f64,
}

fn instances(small: bool) -> anyhow::Result<Vec<Instance>> {
    let g = tshirt(TShirtPreset::Paper)?;
    let topo = g.topology()?;
    let rest = g.rest_state(&topo)?;
    let masses = rest.masses(&topo, &g.faces, 0.15);
    let mut v = vec![Instance {
        name: "paper shirt".into(),
        topo,
        rest,
        masses,
        // exactly at rest lengths; the smooth displacement adds 3D waves
        x: g.pressed_flat_positions(),
        size: 0.6,
        amp: 0.25,
    }];
    let grids: &[(usize, usize)] = if small {
        &[(55, 54)]
    } else {
        &[(55, 54), (110, 108)]
    };
    for &(nx, ny) in grids {
        let h = 0.55 / (nx - 1) as f64;
        let (x, f) = grid_sheet(nx, ny, h);
        let topo = Topology::new(x.len() / 3, &f)?;
        let rest = RestState::from_positions(&topo, &f, &x)?;
        let masses = rest.masses(&topo, &f, 0.15);
        v.push(Instance {
            name: format!("grid {nx}×{ny}"),
            topo,
            rest,
            masses,
            x,
            size: 0.55,
            amp: 0.3,
        });
    }
    Ok(v)
}

/// Runs the command.
pub fn run(b: Bench) -> anyhow::Result<()> {
    match b {
        Bench::Inextensible {
            repeat,
            small,
            no_working_set,
            json: out,
        } => {
            let mut rows = Vec::new();
            println!("| instance | vertices | edges | edges > 1+ε (max stretch) | ours: working set rounds (edges) | ours: iterations | ours: factorizations + solves (polish) | ours: forward ms | ours: backward ms | Clarabel: iterations | Clarabel: ms | speed-up |");
            println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
            for inst in instances(small)? {
                let layer = InextensibilityLayer::new(
                    &inst.topo,
                    &inst.rest,
                    &inst.masses,
                    InextensibleParams {
                        working_set: !no_working_set,
                        ..Default::default()
                    },
                )?;
                let rh = smooth_displacement(&inst.x, inst.size, inst.amp, 7);
                let st = stretch_ratios(&rh, &inst.topo.edges, &inst.rest.edge_lengths);
                let over = st.iter().filter(|&&s| s > 1.1).count();
                let maxs = st.iter().cloned().fold(0.0, f64::max);
                let g: Vec<f64> = coerce_physics::bench::random_vec(rh.len(), 3);
                let (mut f, mut bw) = (vec![], vec![]);
                let mut stats = InextensibleStats::default();
                for _ in 0..repeat {
                    let t = Instant::now();
                    let sol = layer.forward(&rh)?;
                    f.push(t.elapsed().as_secs_f64());
                    let t = Instant::now();
                    sol.vjp(&g)?;
                    bw.push(t.elapsed().as_secs_f64());
                    stats = sol.stats;
                }
                let t = Instant::now();
                let c = layer.solve_clarabel(&rh, ConicForm::Quadratic)?;
                let ct = t.elapsed().as_secs_f64();
                let (fm, bm) = (median(f), median(bw));
                println!(
                    "| {} | {} | {} | {} ({:.2}) | {} ({}) | {} | {} + {} ({} + {}) | {:.1} | {:.1} | {} | {:.0} | {:.1}× |",
                    inst.name,
                    inst.topo.n_vertices,
                    inst.topo.edges.len(),
                    over,
                    maxs,
                    stats.working_set_rounds,
                    stats.working_set_edges,
                    stats.iterations,
                    stats.factorizations,
                    stats.solves,
                    stats.polish_factorizations,
                    stats.polish_solves,
                    fm * 1e3,
                    bm * 1e3,
                    c.iterations,
                    ct * 1e3,
                    ct / fm
                );
                rows.push(json!({"instance": inst.name, "vertices": inst.topo.n_vertices, "edges": inst.topo.edges.len(),
                    "stretched_edges": over, "max_stretch": maxs, "iterations": stats.iterations,
                    "working_set_rounds": stats.working_set_rounds, "working_set_edges": stats.working_set_edges,
                    "factorizations": stats.factorizations, "solves": stats.solves,
                    "polish_factorizations": stats.polish_factorizations, "polish_solves": stats.polish_solves, "forward_seconds": fm,
                    "backward_seconds": bm, "clarabel_iterations": c.iterations, "clarabel_seconds": ct}));
            }
            if rows.len() >= 3 {
                let (a, b) = (&rows[1], &rows[2]);
                let ratio = b["vertices"].as_f64().unwrap() / a["vertices"].as_f64().unwrap();
                let e = (b["forward_seconds"].as_f64().unwrap()
                    / a["forward_seconds"].as_f64().unwrap())
                .ln()
                    / ratio.ln();
                println!("\nforward cost grows as size^{e:.2} between the two grids");
            }
            if let Some(p) = out {
                write_text(&p, &serde_json::to_string_pretty(&rows)?)?;
            }
        }
        Bench::Quasistatic {
            repeat,
            json: out,
            input,
            no_extrapolate,
            shifted,
            lump_bending,
            solver: solver_names,
            mu: mus,
        } => {
            let solvers: Vec<LinearSolver> = if solver_names.is_empty() {
                vec![
                    LinearSolver::Cholesky,
                    LinearSolver::CholeskyReuse,
                    LinearSolver::Pcg,
                    LinearSolver::Auto,
                ]
            } else {
                solver_names
                    .iter()
                    .map(|n| coerce_net::train::QuasistaticSolver::parse(n).map(LinearSolver::from))
                    .collect::<Result<_, _>>()
                    .map_err(|e| anyhow::anyhow!("--solver: {e}"))?
            };
            let mus = if mus.is_empty() {
                vec![1.0, 0.1, 0.01]
            } else {
                mus
            };
            for &mu in &mus {
                anyhow::ensure!(mu.is_finite() && mu > 0.0, "--mu {mu}: must be positive");
            }
            let mut inst = instances(true)?.remove(0);
            let rh = match &input {
                Some(path) => {
                    let m = coerce_mesh::obj::read_obj(path)?.mesh()?;
                    anyhow::ensure!(
                        m.n_vertices() == inst.topo.n_vertices,
                        "{} has {} vertices, the paper shirt {}",
                        path.display(),
                        m.n_vertices(),
                        inst.topo.n_vertices
                    );
                    m.positions
                }
                None => {
                    // a synthetic input: the inflated shirt with a smooth distortion
                    inst.x = tshirt(TShirtPreset::Paper)?.pillow_positions(0.1);
                    smooth_displacement(&inst.x, inst.size, 0.15, 3)
                }
            };
            let mut rows = Vec::new();
            println!("| solver | μ | Newton its | factorizations | forward ms | backward ms | one factorization ms | forward / factorization | backward / factorization |");
            println!("|---|---|---|---|---|---|---|---|---|");
            for solver in solvers {
                let layer = QuasistaticLayer::new(
                    &inst.topo,
                    &inst.rest,
                    &inst.masses,
                    QuasistaticParams {
                        solver,
                        extrapolate: !no_extrapolate,
                        lump_bending,
                        newton_matrix: if shifted {
                            coerce_physics::quasistatic::NewtonMatrix::ShiftedExact
                        } else {
                            coerce_physics::quasistatic::NewtonMatrix::DefinitenessFix
                        },
                        ..Default::default()
                    },
                )?;
                for &mu in &mus {
                    let (mut f, mut bw, mut fac) = (vec![], vec![], vec![]);
                    let mut last = None;
                    for _ in 0..repeat {
                        let t = Instant::now();
                        let sol = match layer.forward(&rh, &Mu::Global(mu)) {
                            Ok(s) => s,
                            Err(e) => {
                                // a failure is a result of the benchmark, not its end
                                println!("| {solver:?} | {mu} | failed: {e} | | | | | | |");
                                rows.push(json!({"solver": format!("{solver:?}"), "mu": mu,
                                    "error": e.to_string()}));
                                break;
                            }
                        };
                        f.push(t.elapsed().as_secs_f64());
                        let t = Instant::now();
                        sol.vjp(&rh)?;
                        bw.push(t.elapsed().as_secs_f64());
                        // one numeric factorization of the same matrix, same run
                        let t = Instant::now();
                        layer.factor_hessian_at(&sol.r_star, &vec![mu; inst.topo.n_vertices])?;
                        fac.push(t.elapsed().as_secs_f64());
                        last = Some(sol.stats.clone());
                    }
                    let Some(s) = last else { continue };
                    let (fm, bm, cm) = (median(f), median(bw), median(fac));
                    println!(
                        "| {solver:?} | {mu} | {} | {} | {:.1} | {:.2} | {:.1} | {:.1} | {:.2} |",
                        s.newton_iterations,
                        s.factorizations,
                        fm * 1e3,
                        bm * 1e3,
                        cm * 1e3,
                        fm / cm,
                        bm / cm
                    );
                    if solver == LinearSolver::Auto {
                        println!(
                            "|  | (auto: CG budget {} per solve, PCG until Newton iteration {}, {} CG iterations) | | | | | | | |",
                            layer.auto_cg_budget(),
                            s.switched_to_cholesky.map_or("end".to_string(), |k| k.to_string()),
                            s.cg_iterations
                        );
                    }
                    rows.push(json!({"solver": format!("{solver:?}"), "mu": mu, "newton_iterations": s.newton_iterations,
                        "switched_to_cholesky": s.switched_to_cholesky, "auto_cg_budget": layer.auto_cg_budget(),
                        "factorizations": s.factorizations, "cg_iterations": s.cg_iterations, "forward_seconds": fm,
                        "backward_seconds": bm, "factorization_seconds": cm}));
                }
            }
            if let Some(p) = out {
                write_text(&p, &serde_json::to_string_pretty(&rows)?)?;
            }
        }
    }
    Ok(())
}
