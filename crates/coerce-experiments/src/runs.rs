//! Training runs on disk: training one into its folder (resuming, or fine-tuning from another
//! run), loading a finished one, and predicting the shirt in a pose with it.

use crate::files::{run_data, write_run_data};
use crate::{ExperimentError, Progress, Result};
use coerce_body::placement::Outfit;
use coerce_body::{Body, BodyModel, Pose};
use coerce_net::prior::Prior;
use coerce_net::train::{read_json, Checkpoint, EpochLog, TrainConfig, Trainer};
use coerce_sim::data::{npy, DataSet};
use std::path::Path;
use std::sync::Arc;

/// Where a run's weights start when its folder holds no checkpoint.
pub enum Init<'a> {
    /// Freshly initialized from the seed.
    Fresh,
    /// The weights of a trainer in memory (the pipeline's baseline).
    From(&'a Trainer),
    /// The best weights of another run folder (`coerce train --init-from`).
    BestOf(&'a Path),
}

/// The line of one epoch, as `coerce train` prints it.
pub fn epoch_line(log: &EpochLog, epochs: usize, threads: usize) -> String {
    format!(
        "epoch {}/{epochs}: train {:.2} mm, val SqrtMSE {:.2} mm MaxDist {:.2} mm, μ {:.4}, {:.1} ex/s ({:.0}% in physics, {:.1} solver iterations per example, {} warm-started)",
        log.epoch,
        log.train_sqrt_mse_mm,
        log.val_sqrt_mse_mm,
        log.val_max_dist_mm,
        log.mu,
        log.examples_per_second,
        100.0 * log.physics_seconds / log.seconds / threads as f64,
        log.mean_iterations,
        log.warm_started
    )
}

/// Trains `cfg` on `ds` (whose folder is `data_dir`) into `dir`: resumes from the folder's
/// checkpoint when it holds one, else starts from `init`; records the data folder in
/// `dir/data.json`; after each epoch calls `on_epoch`, and reports the batches to `progress`.
/// Returns the trainer with its best weights loaded.
pub fn train_into(
    cfg: TrainConfig,
    (ds, data_dir): (&Arc<DataSet>, &Path),
    dir: &Path,
    init: Init<'_>,
    on_epoch: &mut dyn FnMut(&EpochLog),
    progress: &dyn Progress,
) -> Result<Trainer> {
    let mut t = Trainer::new(cfg, ds.clone())?;
    let _lock = coerce_mesh::files::FolderLock::acquire(dir, "train", "coerce train")?;
    Trainer::recover_interrupted_save(dir)?;
    if !Trainer::has_checkpoint(dir) && run_started(dir) {
        return Err(ExperimentError::Input(format!(
            "{} holds a run without its checkpoint (checkpoint/state.json missing): resuming is impossible, and starting anew would replace its best weights and log; pass --restart to start over, or use a new --out",
            dir.display()
        )));
    }
    if Trainer::has_checkpoint(dir) {
        t.resume(dir, Checkpoint::Latest)?;
        progress.note(&format!(
            "resuming {} after epoch {} of {}",
            dir.display(),
            t.state.epoch,
            t.cfg.epochs
        ));
    } else {
        match init {
            Init::Fresh => {}
            Init::From(b) => t.model = b.model.clone(),
            Init::BestOf(run) => {
                t.model = best_weights_of(run, &t)?.model;
                progress.note(&format!(
                    "starting from the best weights of {}",
                    run.display()
                ));
            }
        }
    }
    write_run_data(dir, data_dir)?;
    let mut epoch = t.state.epoch;
    t.fit(dir, on_epoch, &mut |done, total| {
        if done == 1 {
            epoch += 1;
        }
        progress.advance(&format!("epoch {epoch}"), done, total)
    })?;
    progress.finish();
    t.resume(dir, Checkpoint::Best)?;
    Ok(t)
}

/// The files of a run folder that a start from scratch would replace.
const RUN_FILES: [&str; 6] = [
    "checkpoint",
    "best",
    "log.jsonl",
    "config.json",
    "normalization.json",
    "data.json",
];

/// Whether `dir` holds anything of a run (a checkpoint, best weights, a log, a configuration:
/// the first four of [`RUN_FILES`]; `data.json` alone is written before the first epoch, by a
/// run that may have failed in it).
pub fn run_started(dir: &Path) -> bool {
    RUN_FILES[..4].iter().any(|f| dir.join(f).exists())
}

/// Removes a run's files from `dir` (`coerce train --restart`): its checkpoint, best weights,
/// log, configuration and data record; other files stay. Takes the folder's lock.
pub fn clear_run(dir: &Path) -> Result<()> {
    if !dir.exists() {
        return Ok(());
    }
    let _lock = coerce_mesh::files::FolderLock::acquire(dir, "train", "coerce train")?;
    for f in RUN_FILES {
        let p = dir.join(f);
        let r = if p.is_dir() {
            std::fs::remove_dir_all(&p)
        } else if p.exists() {
            std::fs::remove_file(&p)
        } else {
            Ok(())
        };
        r.map_err(|e| ExperimentError::io(&p, e))?;
    }
    Ok(())
}

/// The best weights of the run folder `run`, which must have the network shape of `like`.
fn best_weights_of(run: &Path, like: &Trainer) -> Result<Trainer> {
    let saved: TrainConfig = read_json(&run.join("config.json"))?;
    if saved.net != like.cfg.net {
        return Err(ExperimentError::Input(format!(
            "{} has another network shape",
            run.display()
        )));
    }
    let mut donor = Trainer::new(saved, like.data.clone())?;
    donor.resume(run, Checkpoint::Best)?;
    Ok(donor)
}

/// A finished run of `cfg` in `dir`, with its best weights, or why not (absent, or trained
/// for fewer epochs than `cfg` asks).
pub fn load_finished(cfg: TrainConfig, ds: &Arc<DataSet>, dir: &Path) -> Result<Result<Trainer>> {
    let mut t = Trainer::new(cfg, ds.clone())?;
    Trainer::recover_interrupted_save(dir)?;
    if !Trainer::has_checkpoint(dir) {
        return Ok(Err(ExperimentError::Input(format!(
            "no run in {}",
            dir.display()
        ))));
    }
    t.resume(dir, Checkpoint::Latest)?;
    if t.state.epoch < t.cfg.epochs {
        return Ok(Err(ExperimentError::Input(format!(
            "trained {} of {} epochs in {}",
            t.state.epoch,
            t.cfg.epochs,
            dir.display()
        ))));
    }
    t.resume(dir, Checkpoint::Best)?;
    Ok(Ok(t))
}

/// A run folder's trainer with its best weights, on its own data folder (`data: None`) or
/// another one.
pub fn load_run(run: &Path, data: Option<&Path>) -> Result<Trainer> {
    let cfg: TrainConfig = read_json(&run.join("config.json")).map_err(|e| {
        ExperimentError::Input(format!("{} is not a training run ({e})", run.display()))
    })?;
    let data = match data {
        Some(d) => d.to_path_buf(),
        None => run_data(run)?,
    };
    let ds = DataSet::load(&data)
        .map_err(|e| ExperimentError::Input(format!("loading {}: {e}", data.display())))?;
    let mut t = Trainer::new(cfg, ds)?;
    t.resume(run, Checkpoint::Best)?;
    Ok(t)
}

/// Where a prediction's pose comes from.
pub enum PoseSource {
    /// The neutral pose.
    Neutral,
    /// The data set's pose sampler with this seed.
    Seed(u64),
    /// Joint angles (radians), in the skeleton's degree-of-freedom order.
    Angles(Vec<f64>),
}

/// Which postprocess follows a prediction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Postprocess {
    /// The inextensibility projection (the run's ε).
    Inextensible,
    /// The quasistatic solve (the run's μ).
    Quasistatic,
}

/// The run `t`'s prediction of the shirt in a pose, optionally postprocessed; the mesh of its
/// garment with those positions. `run` is the run folder (its data folder holds the drape).
pub fn predict(
    t: &Trainer,
    run: &Path,
    pose: PoseSource,
    post: Option<Postprocess>,
) -> Result<coerce_mesh::obj::ObjData> {
    let p = Predictor::new(t, run)?;
    let pose = p.pose(pose)?;
    let (x, _) = p.at(&pose, post)?;
    Ok(p.garment.obj_data(&x))
}

/// A run's predictions in many poses: the body, the drape's embedding, the garment and its
/// rest state loaded once.
pub struct Predictor<'a> {
    t: &'a Trainer,
    /// The body the run's data set was simulated on.
    pub body: Body,
    outfit: Outfit,
    /// The garment (faces, pattern coordinates).
    pub garment: coerce_mesh::garment::Garment,
    /// Its topology.
    pub topology: coerce_mesh::Topology,
    /// Its rest state.
    pub rest: coerce_mesh::RestState,
    /// The postprocesses, built on first use and kept for every later pose.
    inextensible: std::cell::OnceCell<Prior>,
    quasistatic: std::cell::OnceCell<Prior>,
}

impl<'a> Predictor<'a> {
    /// Loads what the predictions of `t` (run folder `run`) need.
    pub fn new(t: &'a Trainer, run: &Path) -> Result<Self> {
        let spec = &t.data.meta.spec;
        let body = Body::new(spec.body, spec.body_resolution)?;
        let drape_path = run_data(run)?.join("mesh/drape.npy");
        let (_, drape) =
            npy::read_f64(&drape_path).map_err(|e| ExperimentError::io(&drape_path, e))?;
        let outfit = Outfit::bind(&body, drape)?;
        let garment = coerce_sim::data::garment(&spec.garment, spec.body)?;
        let topology = garment.topology()?;
        let rest = garment.rest_state(&topology)?;
        Ok(Predictor {
            t,
            body,
            outfit,
            garment,
            topology,
            rest,
            inextensible: std::cell::OnceCell::new(),
            quasistatic: std::cell::OnceCell::new(),
        })
    }

    /// The pose of `source`, checked against the skeleton's limits.
    pub fn pose(&self, source: PoseSource) -> Result<Pose> {
        let pose = match source {
            PoseSource::Angles(a) => Pose(a),
            PoseSource::Seed(seed) => coerce_body::sampler::sample_pose(
                &self.body,
                seed,
                self.t.data.meta.spec.pose_scale,
            )?,
            PoseSource::Neutral => Pose::neutral(self.body.skeleton()),
        };
        self.body.skeleton().check_limits(&pose)?;
        Ok(pose)
    }

    /// The shirt's positions in `pose` (optionally postprocessed) and the posed body's.
    pub fn at(&self, pose: &Pose, post: Option<Postprocess>) -> Result<(Vec<f64>, Vec<f64>)> {
        let t = self.t;
        let bv = self.body.skin(pose)?;
        let rt = self.outfit.embedding.positions(&bv, self.body.faces());
        let frames = coerce_body::Embedding::frames_row_major(
            &self.outfit.embedding.frames(&bv, self.body.faces()),
        );
        let r_hat = t.predict_pose(&pose.0, &rt, &frames)?;
        let (topo, rest, masses) = (&self.topology, &self.rest, &t.data.masses);
        let prior = match post {
            None => None,
            Some(Postprocess::Inextensible) => Some(get_or_build(&self.inextensible, || {
                Prior::inextensible(topo, rest, masses, t.cfg.eps)
            })?),
            Some(Postprocess::Quasistatic) => Some(get_or_build(&self.quasistatic, || {
                Prior::default_quasistatic(topo, rest, masses)
            })?),
        };
        let x = match prior {
            None => r_hat,
            Some(p) => p.apply(&r_hat, &t.mu())?,
        };
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            return Err(ExperimentError::Input(format!(
                "the prediction is not finite (vertex {}): the run's best weights hold non-finite values",
                k / 3
            )));
        }
        Ok((x, bv))
    }
}

/// The value in `cell`, built by `build` the first time.
fn get_or_build<T, E>(
    cell: &std::cell::OnceCell<T>,
    build: impl FnOnce() -> std::result::Result<T, E>,
) -> std::result::Result<&T, E> {
    if let Some(v) = cell.get() {
        return Ok(v);
    }
    let v = build()?;
    Ok(cell.get_or_init(|| v))
}
