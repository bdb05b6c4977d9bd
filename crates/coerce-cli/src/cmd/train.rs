//! `coerce train` and `coerce predict`.

use super::Terminal;
use anyhow::{bail, Context};
use coerce_experiments::runs::{
    clear_run, epoch_line, load_run, predict as predict_pose, train_into, Init, PoseSource,
    Postprocess,
};
use coerce_net::train::{Mode, MuLearning, TrainConfig};
use coerce_physics::quasistatic::{LinearSolver, Preconditioner};
use coerce_sim::data::DataSet;
use std::path::PathBuf;
use std::sync::Arc;

/// Arguments of `coerce train`.
#[derive(clap::Args)]
pub struct TrainArgs {
    /// A merged data folder (`coerce data generate`).
    #[arg(long)]
    data: PathBuf,
    /// baseline, inextensible or quasistatic.
    #[arg(long, default_value = "baseline")]
    mode: String,
    /// μ of the quasistatic prior (the initial value when learned).
    #[arg(long, default_value_t = 1.0)]
    mu: f64,
    /// Learn one global μ (quasistatic).
    #[arg(long)]
    learn_mu: bool,
    /// Learn one μ_i per vertex (quasistatic).
    #[arg(long)]
    learn_mu_per_vertex: bool,
    /// Run folder (resumed if it holds a checkpoint).
    #[arg(long)]
    out: PathBuf,
    /// Start over: remove the run folder's checkpoint, best weights, log and configuration
    /// first (without it, a folder holding a run that cannot be resumed is refused).
    #[arg(long)]
    restart: bool,
    /// Epochs.
    #[arg(long, default_value_t = 50)]
    epochs: usize,
    /// Mini-batch size.
    #[arg(long, default_value_t = 16)]
    batch: usize,
    /// Learning rate.
    #[arg(long, default_value_t = 1e-3)]
    lr: f64,
    /// Learning rate of log μ.
    #[arg(long, default_value_t = 0.05)]
    mu_lr: f64,
    /// Image side of each panel.
    #[arg(long, default_value_t = 64)]
    resolution: usize,
    /// Weight of the image loss.
    #[arg(long, default_value_t = 0.0)]
    image_loss: f64,
    /// Weight of the face-normal loss.
    #[arg(long, default_value_t = 0.0)]
    normal_loss: f64,
    /// Seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Train on the first N training samples only.
    #[arg(long)]
    max_train: Option<usize>,
    /// Start from the best weights of another run (fine-tuning a baseline).
    #[arg(long)]
    init_from: Option<PathBuf>,
    /// Strain limit ε of the inextensibility prior.
    #[arg(long, default_value_t = 0.1)]
    eps: f64,
    /// Quasistatic prior: start every solve from the prediction instead of from the example's
    /// equilibrium of the previous epoch.
    #[arg(long)]
    cold_start: bool,
    /// Quasistatic prior: linear solver of the Newton iterations (auto, cholesky, pcg,
    /// reuse; see `coerce project quasistatic --solver`).
    #[arg(long, default_value = "auto")]
    qs_solver: LinearSolver,
    /// Quasistatic prior: preconditioner of the Newton steps' CG and of the adjoint's, jacobi
    /// (block Jacobi for the Newton steps) or ic0, ic1, ic2 (incomplete Cholesky with 0, 1, 2
    /// levels of fill: about half the physics time of warm-started solves at μ = 0.1 on the
    /// `paper` shirt, ic1 the least at μ ≤ 0.1, but solves may end in other local minima;
    /// docs/BENCHMARKS.md, "The Newton steps' PCG by IC(0)" and "Incomplete Cholesky with
    /// fill").
    #[arg(long, default_value = "jacobi")]
    qs_preconditioner: Preconditioner,
}

/// Runs `coerce train`.
pub fn train(a: TrainArgs) -> anyhow::Result<()> {
    let mode: Mode = a.mode.parse()?;
    if (a.learn_mu || a.learn_mu_per_vertex) && mode != Mode::Quasistatic {
        bail!("--learn-mu and --learn-mu-per-vertex need --mode quasistatic");
    }
    let mut cfg = TrainConfig {
        mode,
        mu: a.mu,
        learn_mu: if a.learn_mu_per_vertex {
            MuLearning::PerVertex
        } else if a.learn_mu {
            MuLearning::Global
        } else {
            MuLearning::Fixed
        },
        eps: a.eps,
        epochs: a.epochs,
        batch_size: a.batch,
        lr: a.lr,
        mu_lr: a.mu_lr,
        image_loss_weight: a.image_loss,
        normal_loss_weight: a.normal_loss,
        seed: a.seed,
        max_train: a.max_train,
        warm_start: !a.cold_start,
        quasistatic_solver: a.qs_solver,
        quasistatic_preconditioner: a.qs_preconditioner,
        ..TrainConfig::default()
    };
    cfg.net.resolution = a.resolution;
    cfg.validate()?;
    let ds = DataSet::load(&a.data).with_context(|| format!("loading {}", a.data.display()))?;
    if a.restart {
        clear_run(&a.out)?;
    }
    let init = match &a.init_from {
        Some(run) => Init::BestOf(run),
        None => Init::Fresh,
    };
    let epochs = cfg.epochs;
    let threads = rayon::current_num_threads();
    let bars = Terminal::default();
    let mut on_epoch = |log: &coerce_net::train::EpochLog| {
        coerce_experiments::Progress::note(&bars, &epoch_line(log, epochs, threads))
    };
    let data = (&Arc::new(ds), a.data.as_path());
    let t = train_into(cfg, data, &a.out, init, &mut on_epoch, &bars)?;
    println!(
        "best validation SqrtMSE {:.3} mm at epoch {}; weights in {}/best",
        t.state.best_val,
        t.state.best_epoch,
        a.out.display()
    );
    Ok(())
}

/// Arguments of `coerce predict`.
#[derive(clap::Args)]
pub struct PredictArgs {
    /// A run folder (`coerce train`).
    #[arg(long)]
    run: PathBuf,
    /// Pose from the sampler with this seed …
    #[arg(long)]
    pose_seed: Option<u64>,
    /// … or joint angles (radians), comma separated, in the skeleton's DOF order.
    #[arg(long)]
    pose: Option<String>,
    /// Output OBJ.
    #[arg(long)]
    out: PathBuf,
    /// Postprocess: inextensible or quasistatic.
    #[arg(long)]
    postprocess: Option<String>,
}

/// Runs `coerce predict`.
pub fn predict(a: PredictArgs) -> anyhow::Result<()> {
    let t = load_run(&a.run, None)?;
    let pose = match (&a.pose, a.pose_seed) {
        (Some(s), _) => PoseSource::Angles(
            s.split(',')
                .map(|v| v.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .context("--pose: comma-separated numbers")?,
        ),
        (None, Some(seed)) => PoseSource::Seed(seed),
        (None, None) => PoseSource::Neutral,
    };
    let post = match a.postprocess.as_deref() {
        None => None,
        Some("inextensible") => Some(Postprocess::Inextensible),
        Some("quasistatic") => Some(Postprocess::Quasistatic),
        Some(p) => bail!("unknown postprocess {p:?} (inextensible, quasistatic)"),
    };
    let mesh = predict_pose(&t, &a.run, pose, post)?;
    coerce_mesh::obj::write_obj(&a.out, &mesh)?;
    println!("wrote {}", a.out.display());
    Ok(())
}
