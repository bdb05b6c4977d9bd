//! `coerce train` and `coerce predict` (Issue 6).

use anyhow::{bail, Context};
use coerce_body::placement::Outfit;
use coerce_body::{BodyModel, Pose, ProceduralBody};
use coerce_net::train::{Mode, MuLearning, TrainConfig, Trainer};
use coerce_sim::data::{npy, DataSet};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};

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
    qs_solver: String,
}

pub fn mode(s: &str) -> anyhow::Result<Mode> {
    Ok(match s {
        "baseline" => Mode::Baseline,
        "inextensible" => Mode::Inextensible,
        "quasistatic" => Mode::Quasistatic,
        m => bail!("unknown mode {m:?} (baseline, inextensible, quasistatic)"),
    })
}

pub fn train(a: TrainArgs) -> anyhow::Result<()> {
    let mode = mode(&a.mode)?;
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
        quasistatic_solver: coerce_net::train::QuasistaticSolver::parse(&a.qs_solver)
            .context("--qs-solver")?,
        ..TrainConfig::default()
    };
    cfg.net.resolution = a.resolution;
    let ds = DataSet::load(&a.data).with_context(|| format!("loading {}", a.data.display()))?;
    let mut t = Trainer::new(cfg, ds)?;
    std::fs::create_dir_all(&a.out)?;
    super::write_text(
        &a.out.join("data.json"),
        &serde_json::to_string_pretty(&serde_json::json!({
            "data": std::fs::canonicalize(&a.data)?.display().to_string()
        }))?,
    )?;
    if Trainer::has_checkpoint(&a.out) {
        t.resume(&a.out, false)?;
        println!(
            "resuming {} after epoch {} of {}",
            a.out.display(),
            t.state.epoch,
            t.cfg.epochs
        );
    } else if let Some(init) = &a.init_from {
        let saved: TrainConfig = coerce_net::train::read_json(&init.join("config.json"))?;
        if saved.net != t.cfg.net {
            bail!("{} has another network shape", init.display());
        }
        let mut donor = Trainer::new(saved, t.data.clone())?;
        donor.resume(init, true)?;
        t.model = donor.model;
        println!("starting from the best weights of {}", init.display());
    }
    let bar = ProgressBar::new(0);
    bar.set_style(
        ProgressStyle::with_template("epoch {prefix} {bar:30} {pos}/{len} batches {msg}").unwrap(),
    );
    let epochs = t.cfg.epochs;
    let out = a.out.clone();
    t.fit(
        &out,
        &mut |log| {
            bar.suspend(|| {
                println!(
                "epoch {}/{epochs}: train {:.2} mm, val SqrtMSE {:.2} mm MaxDist {:.2} mm, μ {:.4}, {:.1} ex/s ({:.0}% in physics, {:.1} solver iterations per example, {} warm-started)",
                log.epoch,
                log.train_sqrt_mse_mm,
                log.val_sqrt_mse_mm,
                log.val_max_dist_mm,
                log.mu,
                log.examples_per_second,
                100.0 * log.physics_seconds / log.seconds / rayon::current_num_threads() as f64,
                log.mean_iterations,
                log.warm_started
            );
            });
            bar.set_prefix(format!("{}", log.epoch + 1));
        },
        &mut |done, total| {
            bar.set_length(total as u64);
            bar.set_position(done as u64);
        },
    )?;
    bar.finish_and_clear();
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

/// Loads a run's trainer with its best weights.
pub fn load_run(run: &Path) -> anyhow::Result<Trainer> {
    load_run_with(run, None)
}

/// [`load_run`] on another data folder than the run's own.
pub fn load_run_with(run: &Path, data: Option<&Path>) -> anyhow::Result<Trainer> {
    let cfg: TrainConfig = coerce_net::train::read_json(&run.join("config.json"))
        .with_context(|| format!("{} is not a training run", run.display()))?;
    let data = match data {
        Some(d) => d.to_path_buf(),
        None => {
            let d: serde_json::Value = coerce_net::train::read_json(&run.join("data.json"))?;
            PathBuf::from(d["data"].as_str().unwrap_or_default())
        }
    };
    let ds = DataSet::load(&data).with_context(|| format!("loading {}", data.display()))?;
    let mut t = Trainer::new(cfg, ds)?;
    t.resume(run, true)?;
    Ok(t)
}

pub fn predict(a: PredictArgs) -> anyhow::Result<()> {
    let t = load_run(&a.run)?;
    let spec = &t.data.meta.spec;
    let body = ProceduralBody::new(spec.body_resolution)?;
    let pose = match (&a.pose, a.pose_seed) {
        (Some(s), _) => Pose(
            s.split(',')
                .map(|v| v.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .context("--pose: comma-separated numbers")?,
        ),
        (None, Some(seed)) => coerce_body::sampler::sample_pose(&body, seed, spec.pose_scale)?,
        (None, None) => Pose::neutral(body.skeleton()),
    };
    body.skeleton().check(&pose)?;
    let d: serde_json::Value = coerce_net::train::read_json(&a.run.join("data.json"))?;
    let data = PathBuf::from(d["data"].as_str().unwrap_or_default());
    let (_, drape) = npy::read_f64(&data.join("mesh/drape.npy"))?;
    let outfit = Outfit::bind(&body, drape)?;
    let bv = body.skin(&pose)?;
    let rt = outfit.embedding.positions(&bv, body.faces());
    let frames =
        coerce_body::Embedding::frames_row_major(&outfit.embedding.frames(&bv, body.faces()));
    let r_hat = t.predict_pose(&pose.0, &rt, &frames)?;
    let g = coerce_sim::data::garment(&spec.garment)?;
    let topo = g.topology()?;
    let rest = g.rest_state(&topo)?;
    let x = match a.postprocess.as_deref() {
        None => r_hat,
        Some("inextensible") => {
            coerce_net::prior::Prior::inextensible(&topo, &rest, &t.data.masses, t.cfg.eps)?
                .apply(&r_hat, &t.mu())?
        }
        Some("quasistatic") => coerce_net::prior::Prior::quasistatic(&topo, &rest, &t.data.masses)?
            .apply(&r_hat, &t.mu())?,
        Some(p) => bail!("unknown postprocess {p:?} (inextensible, quasistatic)"),
    };
    coerce_mesh::obj::write_obj(&a.out, &g.obj_data(&x))?;
    println!("wrote {}", a.out.display());
    Ok(())
}
