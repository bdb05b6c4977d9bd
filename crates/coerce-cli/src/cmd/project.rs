//! `coerce project inextensible|quasistatic`: a physics postprocess of a predicted mesh
//! ([`coerce_experiments::project`], whose documentation states the contract).

use coerce_experiments::project::{self, material, Files};
use coerce_physics::quasistatic::{LinearSolver, Preconditioner};
use coerce_physics::{InextensibleParams, QuasistaticParams};
use std::path::PathBuf;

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
        /// Start with the interior point instead of the active-set Newton method (same
        /// optimum; the active-set method is faster where it certifies the answer).
        #[arg(long)]
        no_active_set: bool,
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
        solver: LinearSolver,
        /// Preconditioner of the Newton steps' CG (pcg, and auto while on it): jacobi (block
        /// Jacobi, the default) or ic0, ic1, ic2 (incomplete Cholesky with 0, 1, 2 levels of
        /// fill, the factor kept across Newton steps, and the adjoint's preconditioner too:
        /// fewer, costlier iterations and a different Newton path, which on network outputs
        /// often ends in another local minimum; docs/BENCHMARKS.md, "The Newton steps' PCG by
        /// IC(0)" and "Incomplete Cholesky with fill").
        #[arg(long, default_value = "jacobi")]
        preconditioner: Preconditioner,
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

impl Io {
    fn files(self) -> Files {
        Files {
            rest: self.rest,
            input: self.input,
            out: self.out,
            density: self.density,
            gradient: self.target.zip(self.grad_out),
            stats_json: self.stats_json,
        }
    }
}

/// Runs the command.
pub fn run(p: Project) -> anyhow::Result<()> {
    let io = match &p {
        Project::Inextensible { io, .. } | Project::Quasistatic { io, .. } => io,
    };
    let dash = std::path::Path::new("-");
    // an output on standard output: the summary line goes to standard error
    let to_stdout = io.out == dash
        || io.grad_out.as_deref() == Some(dash)
        || io.stats_json.as_deref() == Some(dash);
    let line = match p {
        Project::Inextensible {
            io,
            eps,
            no_working_set,
            no_active_set,
        } => {
            let params = InextensibleParams {
                eps,
                ..Default::default()
            }
            .with_working_set(!no_working_set)
            .with_active_set(!no_active_set);
            project::inextensible(&io.files(), params)?
        }
        Project::Quasistatic {
            io,
            mu,
            k_edge,
            k_bend,
            k_axial,
            solver,
            preconditioner,
            tolerance,
            init,
        } => {
            let params = QuasistaticParams {
                material: material(k_edge, k_bend, k_axial),
                solver,
                tolerance,
                ..Default::default()
            }
            .with_preconditioner(preconditioner);
            project::quasistatic(&io.files(), params, mu, init.as_deref())?
        }
    };
    if to_stdout {
        eprintln!("{line}");
    } else {
        println!("{line}");
    }
    Ok(())
}
