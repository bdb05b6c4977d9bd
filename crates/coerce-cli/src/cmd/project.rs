//! `coerce project inextensible|quasistatic`: apply a physics postprocess to a predicted mesh,
//! optionally with the gradient of `E = ½ Σ ‖r*_i − t_i‖²` with respect to the prediction.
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

use super::write_text;
use anyhow::{bail, Context};
use coerce_mesh::obj::{read_obj, write_obj, ObjData};
use coerce_mesh::{RestState, Topology};
use coerce_physics::quasistatic::{Material, Stiffness};
use coerce_physics::{
    InextensibilityLayer, InextensibleParams, Mu, QuasistaticLayer, QuasistaticParams,
};
use serde_json::json;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

/// The postprocesses.
#[derive(clap::Subcommand)]
pub enum Project {
    /// The inextensibility projection (Eq. 1): no edge longer than (1 + eps) × rest.
    Inextensible {
        #[command(flatten)]
        io: Io,
        /// Allowed stretch ε.
        #[arg(long, default_value_t = 0.1)]
        eps: f64,
        /// Solve on every edge from the start instead of on a working set of the edges near
        /// their bound (same optimum; the working set is usually faster).
        #[arg(long)]
        no_working_set: bool,
    },
    /// The quasistatic postprocess (Sec. 5): springs plus zero-length springs μ m_i to the input.
    Quasistatic {
        #[command(flatten)]
        io: Io,
        /// Global scaling μ of the zero-length springs (k_i = μ m_i).
        #[arg(long)]
        mu: f64,
        /// Uniform edge spring constant (default: 10 s⁻² × mean vertex mass).
        #[arg(long)]
        k_edge: Option<f64>,
        /// Uniform bending spring constant (default: 1 s⁻² × mean vertex mass).
        #[arg(long)]
        k_bend: Option<f64>,
        /// Uniform axial bending spring constant (default: 1 s⁻² × mean vertex mass).
        #[arg(long)]
        k_axial: Option<f64>,
        /// Linear solver of the Newton iterations: cholesky, reuse (the factor kept as the
        /// preconditioner of CG across iterations), pcg (block-Jacobi) or auto (pcg while a
        /// solve costs less than about 1.3 factorizations, then cholesky; the default, chosen
        /// by measurement: docs/BENCHMARKS.md).
        #[arg(long, default_value = "auto")]
        solver: String,
        /// Convergence (0 < TOL < 1): largest residual force ≤ TOL × the force scale (largest per-vertex
        /// stiffness × mean rest edge length). Tighter than the library's default (1e-10,
        /// for training): a solve that stops just under 1e-10 can leave r* off by that
        /// residual times the Hessian's condition number, which finite differences of the
        /// result (h = 1e-6 m) see at 2e-5 relative; one Newton step more reaches 1e-12.
        #[arg(long, default_value_t = 1e-12)]
        tolerance: f64,
        /// Start Newton from this mesh (same faces) instead of from the input: e.g. the
        /// previous frame's result when postprocessing an animation, or a previous solve of a
        /// nearby prediction. The equilibrium is a local minimum: another start may reach
        /// another one.
        #[arg(long)]
        init: Option<PathBuf>,
    },
}

/// Inputs and outputs shared by both postprocesses.
#[derive(clap::Args)]
pub struct Io {
    /// Rest mesh (its positions define rest lengths and lumped masses).
    #[arg(long)]
    rest: PathBuf,
    /// Predicted mesh, same faces as REST.
    #[arg(long)]
    input: PathBuf,
    /// Output mesh.
    #[arg(long)]
    out: PathBuf,
    /// Areal density for the lumped masses.
    #[arg(long, default_value_t = 1.0)]
    density: f64,
    /// Target mesh t for the loss E = ½ Σ ‖r*_i − t_i‖².
    #[arg(long, requires = "grad_out")]
    target: Option<PathBuf>,
    /// Where to write dE/dr̂, one line of three numbers per vertex.
    #[arg(long, requires = "target")]
    grad_out: Option<PathBuf>,
    /// Where to write solver statistics as JSON.
    #[arg(long)]
    stats_json: Option<PathBuf>,
}

struct Loaded {
    input: ObjData,
    target: Option<Vec<f64>>,
    topo: Topology,
    rest_state: RestState,
    masses: Vec<f64>,
}

fn load(io: &Io) -> anyhow::Result<Loaded> {
    if !(io.density > 0.0 && io.density.is_finite()) {
        bail!("--density must be a positive number, got {}", io.density);
    }
    let rest =
        read_obj(&io.rest).with_context(|| format!("reading --rest {}", io.rest.display()))?;
    let input =
        read_obj(&io.input).with_context(|| format!("reading --input {}", io.input.display()))?;
    let nv = rest.positions.len() / 3;
    if input.positions.len() != rest.positions.len() {
        bail!(
            "--input has {} vertices but --rest has {nv}",
            input.positions.len() / 3
        );
    }
    if input.faces != rest.faces {
        bail!(
            "--input and --rest must share their faces ({} vs {} triangles, or different indices)",
            input.faces.len(),
            rest.faces.len()
        );
    }
    let target = match &io.target {
        Some(p) => {
            let t = read_obj(p).with_context(|| format!("reading --target {}", p.display()))?;
            if t.positions.len() != rest.positions.len() {
                bail!(
                    "--target has {} vertices but --rest has {nv}",
                    t.positions.len() / 3
                );
            }
            Some(t.positions)
        }
        None => None,
    };
    let (topo, rest_state, masses) = RestState::from_mesh(&rest.positions, &rest.faces, io.density)
        .with_context(|| format!("rest state of {}", io.rest.display()))?;
    Ok(Loaded {
        input,
        target,
        topo,
        rest_state,
        masses,
    })
}

fn write_outputs(
    io: &Io,
    input: &ObjData,
    r_star: &[f64],
    grad: Option<&[f64]>,
    stats: serde_json::Value,
) -> anyhow::Result<()> {
    let mut out = input.clone();
    out.positions = r_star.to_vec();
    write_obj(&io.out, &out).with_context(|| format!("writing {}", io.out.display()))?;
    if let (Some(p), Some(g)) = (&io.grad_out, grad) {
        let mut s = String::with_capacity(g.len() * 24);
        for v in g.chunks_exact(3) {
            let _ = writeln!(s, "{} {} {}", v[0], v[1], v[2]);
        }
        write_text(p, &s)?;
    }
    if let Some(p) = &io.stats_json {
        write_text(p, &serde_json::to_string_pretty(&stats)?)?;
    }
    Ok(())
}

fn loss_and_grad(r: &[f64], t: &[f64]) -> (f64, Vec<f64>) {
    let g: Vec<f64> = r.iter().zip(t).map(|(a, b)| a - b).collect();
    (0.5 * g.iter().map(|v| v * v).sum::<f64>(), g)
}

/// Runs the command.
pub fn run(p: Project) -> anyhow::Result<()> {
    match p {
        Project::Inextensible {
            io,
            eps,
            no_working_set,
        } => {
            let l = load(&io)?;
            let params = InextensibleParams {
                eps,
                working_set: !no_working_set,
                ..Default::default()
            };
            let layer = InextensibilityLayer::new(&l.topo, &l.rest_state, &l.masses, params)?;
            let sol = layer
                .forward(&l.input.positions)
                .context("the inextensibility projection failed")?;
            let st = &sol.stats;
            let (mut loss, mut grad, mut bwd) = (None, None, 0.0);
            if let Some(t) = &l.target {
                let (e, g) = loss_and_grad(&sol.r_star, t);
                let t0 = Instant::now();
                grad = Some(sol.vjp(&g)?);
                bwd = t0.elapsed().as_secs_f64();
                loss = Some(e);
            }
            let stats = json!({
                "solver": "coerce-ipm",
                "iterations": st.iterations,
                "polish_iterations": st.polish_iterations,
                "factorizations": st.factorizations,
                "solves": st.solves,
                "polish_factorizations": st.polish_factorizations,
                "polish_solves": st.polish_solves,
                "polished": st.polished,
                "forward_seconds": st.forward_seconds,
                "backward_seconds": bwd,
                "active_constraints": st.active_constraints,
                "max_violation": st.max_violation,
                "input_max_violation": st.input_max_violation,
                "objective": st.objective,
                "primal_residual": st.primal_residual,
                "dual_residual": st.dual_residual,
                "kkt_residual": st.kkt_residual,
                "working_set_rounds": st.working_set_rounds,
                "working_set_edges": st.working_set_edges,
                "loss": loss,
                "eps": eps,
                "vertices": l.topo.n_vertices,
                "edges": l.topo.edges.len(),
            });
            write_outputs(&io, &l.input, &sol.r_star, grad.as_deref(), stats)?;
            println!(
                "inextensible: {} iterations + {} polish, {} active of {} edges, max violation {:.2e} (input {:.3}), {:.1} ms -> {}",
                st.iterations,
                st.polish_iterations,
                st.active_constraints,
                l.topo.edges.len(),
                st.max_violation,
                st.input_max_violation,
                st.forward_seconds * 1e3,
                io.out.display()
            );
        }
        Project::Quasistatic {
            io,
            mu,
            k_edge,
            k_bend,
            k_axial,
            solver,
            tolerance,
            init,
        } => {
            let l = load(&io)?;
            let start = match &init {
                Some(p) => {
                    let m =
                        read_obj(p).with_context(|| format!("reading --init {}", p.display()))?;
                    if m.positions.len() != l.input.positions.len() || m.faces != l.input.faces {
                        bail!(
                            "--init has {} vertices and {} triangles, --input {} and {} (the faces must be the same)",
                            m.positions.len() / 3,
                            m.faces.len(),
                            l.input.positions.len() / 3,
                            l.input.faces.len()
                        );
                    }
                    m.positions
                }
                None => l.input.positions.clone(),
            };
            if !(mu > 0.0 && mu.is_finite()) {
                bail!("--mu must be a positive number, got {mu}");
            }
            let d = Material::default();
            let pick = |k: Option<f64>, def: Stiffness| k.map(Stiffness::Uniform).unwrap_or(def);
            let material = Material {
                edge: pick(k_edge, d.edge),
                bend: pick(k_bend, d.bend),
                axial: pick(k_axial, d.axial),
            };
            let solver = coerce_net::train::QuasistaticSolver::parse(&solver)
                .context("--solver")?
                .into();
            let params = QuasistaticParams {
                material,
                solver,
                tolerance,
                ..Default::default()
            };
            let layer = QuasistaticLayer::new(&l.topo, &l.rest_state, &l.masses, params)?;
            let sol = layer
                .forward_from(&l.input.positions, &Mu::Global(mu), &start)
                .context("the quasistatic solve failed")?;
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
            let stats = json!({
                "solver": solver_name(solver),
                "switched_to_cholesky": st.switched_to_cholesky,
                "iterations": st.newton_iterations,
                "newton_iterations": st.newton_iterations,
                "fixed_hessian_iterations": st.fixed_hessian_iterations,
                "factorizations": st.factorizations,
                "cg_iterations": st.cg_iterations,
                "residual": st.residual,
                "forward_seconds": st.forward_seconds,
                "backward_seconds": bwd,
                "objective": e.total(),
                "active_constraints": 0,
                "max_violation": max_stretch,
                "stretching": e.stretching,
                "compression": e.compression,
                "bending": e.bending,
                "axial": e.axial,
                "zero_length": e.zero_length,
                "dE_dmu": dmu,
                "loss": loss,
                "mu": mu,
                "warm_start": init.is_some(),
                "vertices": l.topo.n_vertices,
                "edges": l.topo.edges.len(),
            });
            write_outputs(&io, &l.input, &sol.r_star, grad.as_deref(), stats)?;
            println!(
                "quasistatic: {} Newton iterations, residual {:.1e}, energy {:.4e} (stretching {:.3e}, compression {:.3e}), {:.1} ms -> {}",
                st.newton_iterations,
                st.residual,
                e.total(),
                e.stretching,
                e.compression,
                st.forward_seconds * 1e3,
                io.out.display()
            );
        }
    }
    Ok(())
}

/// The `solver` field of STATS.json for a quasistatic solve.
fn solver_name(s: coerce_physics::quasistatic::LinearSolver) -> &'static str {
    use coerce_physics::quasistatic::LinearSolver as L;
    match s {
        L::Cholesky => "newton-cholesky",
        L::CholeskyReuse => "newton-cholesky-reuse",
        L::Pcg => "newton-pcg",
        L::Auto => "newton-auto",
    }
}
