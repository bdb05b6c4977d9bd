//! Training (Secs. 4.1, 6, 6.2): Adam on mini-batches; the vertex loss on r̂ (baseline) or on
//! the output of a physics layer (the priors), whose gradient enters the network's backward
//! pass as `(d · g)`-style injection: with `g = ∂E/∂d` computed outside the graph,
//! `backward((d ⊙ g.detach()).sum())` gives exactly the chain-rule parameter gradients. An
//! optional image loss compares the network's images with the rasterized targets. For the
//! quasistatic prior, μ is fixed, learned globally, or learned per vertex (optimizing log μ).
//!
//! Validation every epoch keeps the weights with the smallest validation SqrtMSE. Checkpoints
//! (weights, optimizer state, epoch, μ and its optimizer state) are written to a fresh folder
//! and swapped in by renames, and a run resumes from its last checkpoint. Same seed, same
//! weights: initialization is seeded and the batch order comes from `(seed, epoch)`.
//!
//! With the quasistatic prior, each training and validation example's equilibrium is kept
//! ([`WarmStarts`]) and the next epoch's solve of that example starts from it
//! ([`TrainConfig::warm_start`]); the kept solutions are part of the checkpoint, so resuming
//! stays exact.

use crate::model::{ClothNet, MapTensors, NetConfig};
use crate::pattern::PatternMap;
use crate::prior::{Prior, WarmStarts};
use crate::{NetError, Result};
use burn::module::Module;
use burn::optim::{AdamConfig, GradientsParams, ModuleOptimizer, OptimizerRecord};
use burn::prelude::*;
use burn::store::ModuleRecord;
use coerce_physics::Mu;
use coerce_sim::data::{DataSet, Split};
use rand::seq::SliceRandom;
use rand::SeedableRng;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Which loss the network trains with.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum Mode {
    /// Vertex loss on r̂ ([31]).
    Baseline,
    /// Vertex loss on the inextensibility projection (Sec. 4).
    Inextensible,
    /// Vertex loss on the quasistatic equilibrium (Sec. 6).
    Quasistatic,
}

/// How μ is treated in quasistatic mode.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum MuLearning {
    /// Fixed at the initial value.
    Fixed,
    /// One learned μ (Sec. 6.1).
    Global,
    /// One learned μ_i per vertex (Sec. 6.2).
    PerVertex,
}

/// Everything that defines a run.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TrainConfig {
    /// Loss.
    pub mode: Mode,
    /// μ (quasistatic): fixed value or initial value of the learned one.
    pub mu: f64,
    /// Whether and how μ is learned.
    pub learn_mu: MuLearning,
    /// Strain limit of the inextensibility layer.
    pub eps: f64,
    /// Epochs.
    pub epochs: usize,
    /// Mini-batch size.
    pub batch_size: usize,
    /// Adam learning rate of the network.
    pub lr: f64,
    /// Adam learning rate of log μ.
    pub mu_lr: f64,
    /// Weight of the image loss (0: off).
    pub image_loss_weight: f64,
    /// Weight of the face-normal loss on the output (0: off).
    #[serde(default)]
    pub normal_loss_weight: f64,
    /// Seed (initialization and batch order).
    pub seed: u64,
    /// Use only the first this many training samples (all if None).
    pub max_train: Option<usize>,
    /// Network shape (its `dofs` and `panels` are filled from the data set).
    pub net: NetConfig,
    /// Train the network in double precision (for gradient checks; the device's default
    /// float type is switched for the whole process).
    #[serde(default)]
    pub f64: bool,
    /// Quasistatic prior: start each example's solve from its equilibrium of the previous
    /// epoch (falling back to r̂ when that fails). Off: every solve starts from r̂.
    #[serde(default = "yes")]
    pub warm_start: bool,
    /// Linear solver of the quasistatic prior's Newton iterations.
    #[serde(default)]
    pub quasistatic_solver: QuasistaticSolver,
}

/// The quasistatic prior's linear solver (see
/// [`coerce_physics::quasistatic::LinearSolver`]); serialized in lower case.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum QuasistaticSolver {
    /// PCG while cheap, then Cholesky (the physics layer's default).
    #[default]
    Auto,
    /// Sparse Cholesky.
    Cholesky,
    /// Block-Jacobi PCG.
    Pcg,
    /// Cholesky kept as the preconditioner of CG.
    Reuse,
}

impl QuasistaticSolver {
    /// Parses `auto`, `cholesky`, `pcg` or `reuse`.
    pub fn parse(s: &str) -> Result<Self> {
        Ok(match s {
            "auto" => Self::Auto,
            "cholesky" => Self::Cholesky,
            "pcg" => Self::Pcg,
            "reuse" => Self::Reuse,
            _ => {
                return Err(NetError::Input(format!(
                    "unknown quasistatic solver {s:?} (auto, cholesky, pcg, reuse)"
                )))
            }
        })
    }
}

impl From<QuasistaticSolver> for coerce_physics::quasistatic::LinearSolver {
    fn from(s: QuasistaticSolver) -> Self {
        use coerce_physics::quasistatic::LinearSolver as L;
        match s {
            QuasistaticSolver::Auto => L::Auto,
            QuasistaticSolver::Cholesky => L::Cholesky,
            QuasistaticSolver::Pcg => L::Pcg,
            QuasistaticSolver::Reuse => L::CholeskyReuse,
        }
    }
}

fn yes() -> bool {
    true
}

impl Default for TrainConfig {
    fn default() -> Self {
        TrainConfig {
            mode: Mode::Baseline,
            mu: 1.0,
            learn_mu: MuLearning::Fixed,
            eps: 0.1,
            epochs: 50,
            batch_size: 16,
            lr: 1e-3,
            mu_lr: 0.05,
            image_loss_weight: 0.0,
            normal_loss_weight: 0.0,
            seed: 0,
            max_train: None,
            net: NetConfig {
                dofs: 0,
                hidden: 256,
                base_channels: 256,
                resolution: 64,
                panels: 0,
            },
            f64: false,
            warm_start: true,
            quasistatic_solver: QuasistaticSolver::Auto,
        }
    }
}

/// Mutable training state saved with each checkpoint.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TrainState {
    /// Epochs completed.
    pub epoch: usize,
    /// Best validation SqrtMSE (mm) so far and its epoch.
    pub best_val: f64,
    /// Epoch of the best validation SqrtMSE.
    pub best_epoch: usize,
    /// log μ (one value, or one per vertex).
    pub log_mu: Vec<f64>,
    /// Adam moments of log μ.
    pub mu_m: Vec<f64>,
    /// Adam second moments of log μ.
    pub mu_v: Vec<f64>,
    /// Adam steps of log μ.
    pub mu_t: u64,
}

/// One line of the log (`log.jsonl`).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct EpochLog {
    /// Epoch (1-based).
    pub epoch: usize,
    /// Mean training vertex loss as SqrtMSE (mm).
    pub train_sqrt_mse_mm: f64,
    /// Validation SqrtMSE of the mode's output (mm).
    pub val_sqrt_mse_mm: f64,
    /// Validation MaxDist (mm).
    pub val_max_dist_mm: f64,
    /// Mean μ.
    pub mu: f64,
    /// Wall time of the epoch (s).
    pub seconds: f64,
    /// Of which in the physics layers (s, summed over threads).
    pub physics_seconds: f64,
    /// Training examples per second.
    pub examples_per_second: f64,
    /// Training examples whose physics solve failed this epoch (left out of their batch).
    #[serde(default)]
    pub solver_failures: usize,
    /// Mean solver iterations per training example this epoch (Newton or interior-point).
    #[serde(default)]
    pub mean_iterations: f64,
    /// Training examples whose solve started from a kept solution this epoch.
    #[serde(default)]
    pub warm_started: usize,
}

/// SqrtMSE and MaxDist of one prediction (m): `sqrt(mean_i ‖r_i − t_i‖²)`, `max_i ‖r_i − t_i‖`.
pub fn errors(r: &[f64], t: &[f64]) -> (f64, f64) {
    let n = r.len() / 3;
    let (mut s, mut m) = (0.0, 0.0f64);
    for i in 0..n {
        let d2: f64 = (0..3).map(|a| (r[3 * i + a] - t[3 * i + a]).powi(2)).sum();
        s += d2;
        m = m.max(d2.sqrt());
    }
    ((s / n.max(1) as f64).sqrt(), m)
}

/// The trainer of one run.
pub struct Trainer {
    /// Configuration.
    pub cfg: TrainConfig,
    /// State.
    pub state: TrainState,
    /// The network.
    pub model: ClothNet,
    optim: ModuleOptimizer,
    /// The data set, shared: the runs of one `coerce reproduce` hold one copy between them.
    pub data: Arc<DataSet>,
    /// Pattern maps.
    pub map: PatternMap,
    taps: MapTensors,
    /// The layer between the network and the loss.
    pub prior: Prior,
    /// Per-channel scale of the local displacements (the network predicts d / σ).
    pub sigma: [f64; 3],
    device: Device,
    targets: Vec<Vec<f32>>,
    failures: std::sync::atomic::AtomicUsize,
    /// Kept equilibria of the training examples (warm starts).
    pub warm_train: WarmStarts,
    /// Kept equilibria of the validation examples.
    pub warm_val: WarmStarts,
    /// Solver iterations, solves and warm-started solves of training examples since the last
    /// epoch's log.
    counts: [std::sync::atomic::AtomicUsize; 3],
}

fn io(path: &Path, e: impl std::fmt::Display) -> NetError {
    NetError::Io {
        path: path.display().to_string(),
        msg: e.to_string(),
    }
}

impl Trainer {
    /// Sets up a run on a data set (network freshly initialized from the seed). The data set
    /// may be given by value or shared (`Arc<DataSet>`): trainers of one data set need not
    /// copy it (on the `paper` set each copy is about 0.5 GB).
    pub fn new(mut cfg: TrainConfig, data: impl Into<Arc<DataSet>>) -> Result<Trainer> {
        let data: Arc<DataSet> = data.into();
        cfg.net.dofs = data.meta.dof_names.len();
        cfg.net.panels = data.face_panel.iter().copied().max().map_or(1, |p| p + 1);
        let r = cfg.net.resolution;
        if r < 8 || !r.is_power_of_two() {
            return Err(NetError::Input(format!(
                "resolution {r} must be a power of two ≥ 8"
            )));
        }
        if cfg.batch_size == 0 || !(cfg.lr >= 0.0) || !(cfg.mu > 0.0) {
            return Err(NetError::Input(
                "batch size, learning rate and μ must be positive".into(),
            ));
        }
        let n = data.meta.n_vertices;
        let g = coerce_sim::data::garment(&data.meta.spec.garment)?;
        if g.n_vertices != n {
            return Err(NetError::Input(format!(
                "data set has {n} vertices, the {} garment {}",
                data.meta.spec.garment, g.n_vertices
            )));
        }
        let topo = g.topology().map_err(|e| NetError::Input(e.to_string()))?;
        let rest = g
            .rest_state(&topo)
            .map_err(|e| NetError::Input(e.to_string()))?;
        let prior = match cfg.mode {
            Mode::Baseline => Prior::None,
            Mode::Inextensible => Prior::inextensible(&topo, &rest, &data.masses, cfg.eps)?,
            Mode::Quasistatic => {
                Prior::quasistatic_with(&topo, &rest, &data.masses, cfg.quasistatic_solver.into())?
            }
        };
        let map = PatternMap::for_dataset(&data, r);
        let data_val_len = data.splits.get(1).map_or(0, |s| s.len);
        let data_train_len = data.splits[0].len;
        let device = crate::device(cfg.f64)?;
        device.seed(cfg.seed);
        let model = ClothNet::new(&cfg.net, &device);
        let taps = MapTensors::new(&map, &device, cfg.f64);
        let optim = AdamConfig::new().with_epsilon(1e-8).init();
        // σ: RMS of each local component over the training set
        let tr = &data.splits[0];
        let mut sigma = [0.0; 3];
        for (k, v) in tr.d_local.iter().enumerate() {
            sigma[k % 3] += v * v;
        }
        let cnt = (tr.d_local.len() / 3).max(1) as f64;
        let sigma = sigma.map(|s| (s / cnt).sqrt().max(1e-4));
        let n_mu = match cfg.learn_mu {
            MuLearning::PerVertex => n,
            _ => 1,
        };
        let state = TrainState {
            epoch: 0,
            best_val: f64::INFINITY,
            best_epoch: 0,
            log_mu: vec![cfg.mu.ln(); n_mu],
            mu_m: vec![0.0; n_mu],
            mu_v: vec![0.0; n_mu],
            mu_t: 0,
        };
        let targets = if cfg.image_loss_weight > 0.0 {
            (0..tr.len)
                .map(|k| {
                    let d: Vec<f64> = tr.d_local[3 * n * k..3 * n * (k + 1)]
                        .iter()
                        .enumerate()
                        .map(|(j, v)| v / sigma[j % 3])
                        .collect();
                    // channel-major [3, P, R, R] → the network's [P, 3, R, R]
                    let img = map.rasterize(&d, 3);
                    let (p, rr) = (map.panels, r * r);
                    let mut out = vec![0.0f32; 3 * p * rr];
                    for c in 0..3 {
                        for q in 0..p {
                            for px in 0..rr {
                                out[(q * 3 + c) * rr + px] = img[c * p * rr + q * rr + px] as f32;
                            }
                        }
                    }
                    out
                })
                .collect()
        } else {
            Vec::new()
        };
        Ok(Trainer {
            cfg,
            state,
            model,
            optim,
            data,
            map,
            taps,
            prior,
            sigma,
            device,
            targets,
            failures: std::sync::atomic::AtomicUsize::new(0),
            warm_train: WarmStarts::new(data_train_len),
            warm_val: WarmStarts::new(data_val_len),
            counts: Default::default(),
        })
    }

    /// Vertices.
    pub fn n(&self) -> usize {
        self.data.meta.n_vertices
    }

    /// The current μ as the layers take it.
    pub fn mu(&self) -> Mu {
        match self.cfg.learn_mu {
            MuLearning::PerVertex => {
                Mu::PerVertex(self.state.log_mu.iter().map(|l| l.exp()).collect())
            }
            _ => Mu::Global(self.state.log_mu[0].exp()),
        }
    }

    /// Mean of μ.
    pub fn mean_mu(&self) -> f64 {
        let v = &self.state.log_mu;
        v.iter().map(|l| l.exp()).sum::<f64>() / v.len() as f64
    }

    fn theta_tensor(&self, split: &Split, idx: &[usize]) -> Tensor<2> {
        let d = self.cfg.net.dofs;
        let v: Vec<f64> = idx
            .iter()
            .flat_map(|&k| split.theta[k * d..(k + 1) * d].iter().copied())
            .collect();
        self.floats(v, [idx.len(), d])
    }

    /// A float tensor of the run's precision.
    fn floats<const D: usize>(&self, v: Vec<f64>, shape: [usize; D]) -> Tensor<D> {
        if self.cfg.f64 {
            Tensor::<D>::from_data(TensorData::new(v, shape), &self.device)
        } else {
            let v: Vec<f32> = v.into_iter().map(|x| x as f32).collect();
            Tensor::<D>::from_data(TensorData::new(v, shape), &self.device)
        }
    }

    /// Normalized network output → r̂ = r̃ + F (σ ⊙ d) for sample `k` of `split`.
    fn r_hat(&self, split: &Split, k: usize, dn: &[f64]) -> Vec<f64> {
        let n = self.n();
        let rt = &split.r_tilde[3 * n * k..3 * n * (k + 1)];
        let fr = &split.frames[9 * n * k..9 * n * (k + 1)];
        let mut out = rt.to_vec();
        for v in 0..n {
            let d = [0, 1, 2].map(|c| self.sigma[c] * dn[3 * v + c]);
            for r in 0..3 {
                for c in 0..3 {
                    out[3 * v + r] += fr[9 * v + 3 * r + c] * d[c];
                }
            }
        }
        out
    }

    /// The network's predictions r̂ for samples `idx` of `split`.
    ///
    /// Runs without autodiff (`Module::valid`, the inputs on the inner device): a forward pass
    /// on the autodiff device that is never followed by `backward` kept its graph's saved
    /// activations, about 1 MB per predicted example, so evaluating all nine `paper` runs on
    /// the training set peaked at 17.5 GB.
    pub fn predict(&self, split: &Split, idx: &[usize]) -> Result<Vec<Vec<f64>>> {
        let n = self.n();
        let (d, _) = self.model.valid().forward(
            self.theta_tensor(split, idx).without_autodiff(),
            &self.taps.without_autodiff(),
        );
        let dn: Vec<f64> = d
            .into_data()
            .convert::<f64>()
            .try_to_vec::<f64>()
            .map_err(|e| NetError::Input(format!("{e:?}")))?;
        Ok(idx
            .iter()
            .enumerate()
            .map(|(b, &k)| self.r_hat(split, k, &dn[3 * n * b..3 * n * (b + 1)]))
            .collect())
    }

    /// The network's prediction for a pose: `(r̂, r̃, frames)` need the body, so this takes
    /// them from the caller: `r_tilde` and row-major `frames` of the pose.
    pub fn predict_pose(&self, theta: &[f64], r_tilde: &[f64], frames: &[f64]) -> Result<Vec<f64>> {
        let n = self.n();
        if theta.len() != self.cfg.net.dofs || r_tilde.len() != 3 * n || frames.len() != 9 * n {
            return Err(NetError::Input("predict_pose: wrong sizes".into()));
        }
        let split = Split {
            len: 1,
            theta: theta.to_vec(),
            r_t: vec![0.0; 3 * n],
            r_tilde: r_tilde.to_vec(),
            frames: frames.to_vec(),
            d_local: vec![0.0; 3 * n],
            stats: Vec::new(),
        };
        Ok(self.predict(&split, &[0])?.remove(0))
    }

    /// The mean vertex loss (m²) on training samples `idx`, forward only.
    pub fn loss(&self, idx: &[usize]) -> Result<f64> {
        let tr = &self.data.splits[0];
        let n = self.n();
        let rh = self.predict(tr, idx)?;
        let mu = self.mu();
        let mut l = 0.0;
        for (r, &k) in rh.iter().zip(idx) {
            let out = self.prior.apply(r, &mu)?;
            let t = &tr.r_t[3 * n * k..3 * n * (k + 1)];
            l += out
                .iter()
                .zip(t)
                .map(|(a, b)| (a - b) * (a - b))
                .sum::<f64>()
                / n as f64;
            if self.cfg.normal_loss_weight > 0.0 {
                let mut g = vec![0.0; 3 * n];
                l += crate::prior::normal_loss(
                    &self.data.faces,
                    &out,
                    t,
                    self.cfg.normal_loss_weight,
                    &mut g,
                );
            }
        }
        Ok(l / idx.len() as f64 + self.image_loss(idx)?)
    }

    /// Mean squared difference between the network's images and the rasterized targets of
    /// training samples `idx`.
    fn image_mse(&self, img: Tensor<4>, idx: &[usize]) -> Tensor<1> {
        let shape = img.dims();
        let t: Vec<f64> = idx
            .iter()
            .flat_map(|&k| self.targets[k].iter().map(|&x| x as f64))
            .collect();
        let diff = img - self.floats(t, shape);
        (diff.clone() * diff).mean()
    }

    fn image_loss(&self, idx: &[usize]) -> Result<f64> {
        if self.cfg.image_loss_weight == 0.0 {
            return Ok(0.0);
        }
        let img = self
            .model
            .images(self.theta_tensor(&self.data.splits[0], idx));
        let v: Vec<f64> = self
            .image_mse(img, idx)
            .into_data()
            .convert::<f64>()
            .try_to_vec::<f64>()
            .map_err(|e| NetError::Input(format!("{e:?}")))?;
        Ok(self.cfg.image_loss_weight * v[0])
    }

    /// One optimization step on training samples `idx`; returns (mean vertex loss m², physics
    /// seconds).
    pub fn step(&mut self, idx: &[usize]) -> Result<(f64, f64)> {
        let (loss, phys, gp, g_mu) = self.gradients(idx)?;
        self.model = self.optim.step(self.cfg.lr, self.model.clone(), gp);
        // μ: Adam on log μ
        if let Some(gl) = g_mu {
            let st = &mut self.state;
            st.mu_t += 1;
            let (b1, b2, eps) = (0.9, 0.999, 1e-8);
            for i in 0..gl.len() {
                let gi = gl[i];
                st.mu_m[i] = b1 * st.mu_m[i] + (1.0 - b1) * gi;
                st.mu_v[i] = b2 * st.mu_v[i] + (1.0 - b2) * gi * gi;
                let mh = st.mu_m[i] / (1.0 - b1.powi(st.mu_t as i32));
                let vh = st.mu_v[i] / (1.0 - b2.powi(st.mu_t as i32));
                st.log_mu[i] -= self.cfg.mu_lr * mh / (vh.sqrt() + eps);
            }
        }
        Ok((loss, phys))
    }

    /// The vertex loss on training samples `idx` (m², mean over the batch), the physics
    /// seconds, the network's parameter gradients (the layer's gradient injected), and the
    /// gradient with respect to log μ when μ is learned (`∂E/∂log μ_i = μ_i ∂E/∂μ_i`).
    #[allow(clippy::type_complexity)]
    pub fn gradients(
        &self,
        idx: &[usize],
    ) -> Result<(f64, f64, GradientsParams, Option<Vec<f64>>)> {
        let n = self.n();
        let b = idx.len();
        let tr = &self.data.splits[0];
        let (d, img) = self.model.forward(self.theta_tensor(tr, idx), &self.taps);
        let dn: Vec<f64> = d
            .clone()
            .into_data()
            .convert::<f64>()
            .try_to_vec::<f64>()
            .map_err(|e| NetError::Input(format!("{e:?}")))?;
        let r_hats: Vec<Vec<f64>> = idx
            .iter()
            .enumerate()
            .map(|(j, &k)| self.r_hat(tr, k, &dn[3 * n * j..3 * n * (j + 1)]))
            .collect();
        let r_ts: Vec<&[f64]> = idx
            .iter()
            .map(|&k| &tr.r_t[3 * n * k..3 * n * (k + 1)])
            .collect();
        let mu = self.mu();
        // an example whose physics solve fails contributes no gradient (counted; the batch
        // mean is over the others)
        let normals = (self.cfg.normal_loss_weight > 0.0)
            .then_some((&self.data.faces[..], self.cfg.normal_loss_weight));
        let warm = self.cfg.warm_start.then_some((&self.warm_train, idx));
        let results = self.prior.batch(&r_hats, &r_ts, &mu, normals, warm);
        let failed = results.iter().filter(|r| r.is_err()).count();
        {
            use std::sync::atomic::Ordering::Relaxed;
            for r in results.iter().flatten() {
                self.counts[0].fetch_add(r.iterations, Relaxed);
                self.counts[1].fetch_add(1, Relaxed);
                self.counts[2].fetch_add(r.warm as usize, Relaxed);
            }
        }
        if failed == b {
            return Err(results.into_iter().find_map(|r| r.err()).unwrap());
        }
        let zero = crate::prior::ExampleGrad {
            loss: 0.0,
            r: Vec::new(),
            g_r_hat: vec![0.0; 3 * n],
            g_mu_i: Vec::new(),
            seconds: 0.0,
            iterations: 0,
            warm: false,
            switched_at_residual: None,
        };
        let grads: Vec<crate::prior::ExampleGrad> = results
            .into_iter()
            .map(|r| r.unwrap_or(zero.clone()))
            .collect();
        let b_ok = b - failed;
        self.failures
            .fetch_add(failed, std::sync::atomic::Ordering::Relaxed);
        let loss = grads.iter().map(|g| g.loss).sum::<f64>() / b_ok as f64;
        let phys: f64 = grads.iter().map(|g| g.seconds).sum();
        // ∂E/∂d_norm = σ ⊙ Fᵀ ∂E/∂r̂, averaged over the batch
        let mut gd = vec![0.0f64; b * n * 3];
        for (j, &k) in idx.iter().enumerate() {
            let fr = &tr.frames[9 * n * k..9 * n * (k + 1)];
            let g = &grads[j].g_r_hat;
            for v in 0..n {
                for c in 0..3 {
                    let mut s = 0.0;
                    for r in 0..3 {
                        s += fr[9 * v + 3 * r + c] * g[3 * v + r];
                    }
                    gd[(j * n + v) * 3 + c] = self.sigma[c] * s / b_ok as f64;
                }
            }
        }
        let g = self.floats(gd, [b, n, 3]);
        let mut surrogate = (d * g.detach()).sum();
        if self.cfg.image_loss_weight > 0.0 {
            surrogate = surrogate + self.image_mse(img, idx) * self.cfg.image_loss_weight;
        }
        let gp = GradientsParams::from_grads(surrogate.backward(), &self.model);
        let g_mu = if self.cfg.mode == Mode::Quasistatic && self.cfg.learn_mu != MuLearning::Fixed {
            let nm = self.state.log_mu.len();
            let mut gl = vec![0.0; nm];
            for g in &grads {
                for (i, v) in g.g_mu_i.iter().enumerate() {
                    let j = if nm == 1 { 0 } else { i };
                    gl[j] += v / b_ok as f64 * self.state.log_mu[j].exp();
                }
            }
            Some(gl)
        } else {
            None
        };
        Ok((loss, phys, gp, g_mu))
    }

    /// Mean SqrtMSE and MaxDist (m) of the mode's output (r̂, or the layer's result) over
    /// `split`.
    pub fn evaluate(&self, split: &Split, through_prior: bool) -> Result<(f64, f64)> {
        self.evaluate_warm(split, through_prior, None)
    }

    /// [`Trainer::evaluate`], the quasistatic solves starting from (and keeping their results
    /// in) `warm`, one slot per example of `split`.
    pub fn evaluate_warm(
        &self,
        split: &Split,
        through_prior: bool,
        warm: Option<&WarmStarts>,
    ) -> Result<(f64, f64)> {
        let warm = warm.filter(|w| w.len() == split.len && self.prior.takes_warm_starts());
        let n = self.n();
        let mu = self.mu();
        let (mut s, mut m) = (0.0, 0.0);
        let mut failed = 0;
        for chunk in (0..split.len).collect::<Vec<_>>().chunks(32) {
            let rh = self.predict(split, chunk)?;
            let outs: Vec<Result<Vec<f64>>> = {
                use rayon::prelude::*;
                rh.par_iter()
                    .zip(chunk.par_iter())
                    .map(|(r, &k)| {
                        if !through_prior {
                            return Ok(r.clone());
                        }
                        let init = warm.and_then(|w| w.get(k));
                        let hint = warm.and_then(|w| w.hint(k));
                        let out = self.prior.apply_hinted(r, &mu, init.as_deref(), hint);
                        if let Some(w) = warm {
                            match &out {
                                Ok((x, h)) => w.set(k, x, *h),
                                Err(_) => w.set(k, &[], None),
                            }
                        }
                        out.map(|o| o.0)
                    })
                    .collect()
            };
            for (j, &k) in chunk.iter().enumerate() {
                // a failed solve is left out of the means (and counted)
                let Ok(r) = outs[j].as_ref() else {
                    failed += 1;
                    continue;
                };
                let (a, b) = errors(r, &split.r_t[3 * n * k..3 * n * (k + 1)]);
                s += a;
                m += b;
            }
        }
        if failed == split.len && failed > 0 {
            return Err(NetError::Input(format!(
                "the physics layer failed on all {failed} examples"
            )));
        }
        self.failures
            .fetch_add(failed, std::sync::atomic::Ordering::Relaxed);
        let c = (split.len - failed).max(1) as f64;
        Ok((s / c, m / c))
    }

    /// Runs epochs until `cfg.epochs` are done, checkpointing into `dir` after each; calls
    /// `progress(epoch_log)` after each epoch and `batch(done, total)` after each step.
    pub fn fit(
        &mut self,
        dir: &Path,
        progress: &mut dyn FnMut(&EpochLog),
        batch: &mut dyn FnMut(usize, usize),
    ) -> Result<()> {
        let count = self
            .cfg
            .max_train
            .unwrap_or(usize::MAX)
            .min(self.data.splits[0].len);
        if count == 0 {
            return Err(NetError::Input("no training samples".into()));
        }
        while self.state.epoch < self.cfg.epochs {
            let t = std::time::Instant::now();
            let mut order: Vec<usize> = (0..count).collect();
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(
                self.cfg.seed ^ (self.state.epoch as u64 + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15),
            );
            order.shuffle(&mut rng);
            let (mut loss, mut phys, mut steps) = (0.0, 0.0, 0);
            let batches: Vec<Vec<usize>> = order
                .chunks(self.cfg.batch_size)
                .map(|c| c.to_vec())
                .collect();
            for (k, bidx) in batches.iter().enumerate() {
                let (l, p) = self.step(bidx)?;
                loss += l * bidx.len() as f64;
                phys += p;
                steps += bidx.len();
                batch(k + 1, batches.len());
            }
            let secs = t.elapsed().as_secs_f64();
            let through = self.cfg.mode != Mode::Baseline;
            let val = &self.data.splits[1];
            let (vs, vm) = if val.len > 0 {
                let warm = self.cfg.warm_start.then_some(&self.warm_val);
                self.evaluate_warm(val, through, warm)?
            } else {
                (f64::NAN, f64::NAN)
            };
            self.state.epoch += 1;
            let log = EpochLog {
                epoch: self.state.epoch,
                train_sqrt_mse_mm: 1e3 * (loss / steps as f64).sqrt(),
                val_sqrt_mse_mm: 1e3 * vs,
                val_max_dist_mm: 1e3 * vm,
                mu: self.mean_mu(),
                seconds: secs,
                physics_seconds: phys,
                examples_per_second: steps as f64 / secs,
                solver_failures: self.failures.swap(0, std::sync::atomic::Ordering::Relaxed),
                mean_iterations: {
                    let take =
                        |i: usize| self.counts[i].swap(0, std::sync::atomic::Ordering::Relaxed);
                    let (it, solves) = (take(0), take(1));
                    it as f64 / solves.max(1) as f64
                },
                warm_started: self.counts[2].swap(0, std::sync::atomic::Ordering::Relaxed),
            };
            let better = !(1e3 * vs >= self.state.best_val);
            if better {
                self.state.best_val = 1e3 * vs;
                self.state.best_epoch = self.state.epoch;
            }
            self.checkpoint(dir, better, &log)?;
            progress(&log);
        }
        Ok(())
    }

    /// Writes `dir/config.json`, `dir/checkpoint/` (swapped in atomically), `dir/best/` when
    /// `better`, and appends the epoch to `dir/log.jsonl`.
    fn checkpoint(&self, dir: &Path, better: bool, log: &EpochLog) -> Result<()> {
        std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
        write_json(&dir.join("config.json"), &self.cfg)?;
        let extra = serde_json::json!({ "sigma": self.sigma });
        write_json(&dir.join("normalization.json"), &extra)?;
        let save = |name: &str, with_optim: bool| -> Result<()> {
            let tmp = dir.join(format!(".{name}.tmp"));
            let _ = std::fs::remove_dir_all(&tmp);
            std::fs::create_dir_all(&tmp).map_err(|e| io(&tmp, e))?;
            self.model
                .clone()
                .save_file(tmp.join("model.bpk"))
                .map_err(|e| io(&tmp, format!("{e:?}")))?;
            if with_optim {
                self.optim
                    .to_record()
                    .save(tmp.join("optim.bpk"))
                    .map_err(|e| io(&tmp, format!("{e:?}")))?;
            }
            write_json(&tmp.join("state.json"), &self.state)?;
            if with_optim && self.keeps_warm_starts() {
                self.warm_train.write(&tmp.join("warm_train.bin"))?;
                self.warm_val.write(&tmp.join("warm_val.bin"))?;
            }
            let fin = dir.join(name);
            let old = dir.join(format!(".{name}.old"));
            let _ = std::fs::remove_dir_all(&old);
            if fin.exists() {
                std::fs::rename(&fin, &old).map_err(|e| io(&fin, e))?;
            }
            std::fs::rename(&tmp, &fin).map_err(|e| io(&fin, e))?;
            let _ = std::fs::remove_dir_all(&old);
            Ok(())
        };
        if better {
            save("best", false)?;
        }
        save("checkpoint", true)?;
        // the log is rewritten whole (atomically) from the previous lines up to this epoch
        let lp = dir.join("log.jsonl");
        let mut lines: Vec<String> = std::fs::read_to_string(&lp)
            .unwrap_or_default()
            .lines()
            .filter(|l| serde_json::from_str::<EpochLog>(l).is_ok_and(|e| e.epoch < log.epoch))
            .map(str::to_string)
            .collect();
        lines.push(serde_json::to_string(log).map_err(|e| io(&lp, e))?);
        coerce_mesh::obj::write_atomic(&lp, (lines.join("\n") + "\n").as_bytes())
            .map_err(|e| io(&lp, e))
    }

    /// Resumes from `dir/checkpoint` (or `dir/best` with `best`): weights, optimizer state,
    /// epoch and μ. The run's configuration must match the saved one.
    pub fn resume(&mut self, dir: &Path, best: bool) -> Result<()> {
        let saved: TrainConfig = read_json(&dir.join("config.json"))?;
        if best {
            // evaluation and prediction need only the network shape
            if saved.net != self.cfg.net {
                return Err(NetError::Input(format!(
                    "{}: saved network {:?} differs from {:?}",
                    dir.display(),
                    saved.net,
                    self.cfg.net
                )));
            }
        } else if (TrainConfig {
            epochs: self.cfg.epochs,
            ..saved.clone()
        }) != self.cfg
        {
            return Err(NetError::Input(format!(
                "{} was trained with another configuration; use a new --out or the same options",
                dir.display()
            )));
        }
        let c = dir.join(if best { "best" } else { "checkpoint" });
        let rec = ModuleRecord::load(c.join("model.bpk")).map_err(|e| io(&c, format!("{e:?}")))?;
        self.model = self
            .model
            .clone()
            .try_load_record(rec)
            .map_err(|e| io(&c, format!("{e:?}")))?;
        if !best {
            let o =
                OptimizerRecord::load(c.join("optim.bpk")).map_err(|e| io(&c, format!("{e:?}")))?;
            self.optim =
                std::mem::replace(&mut self.optim, AdamConfig::new().init()).load_record(o);
        }
        self.state = read_json(&c.join("state.json"))?;
        if !best && self.keeps_warm_starts() {
            // checkpoints from before warm starts have none: the next solves start cold
            let len = 3 * self.n();
            for (name, split, slot) in [
                ("warm_train.bin", 0, &mut self.warm_train),
                ("warm_val.bin", 1, &mut self.warm_val),
            ] {
                let p = c.join(name);
                if p.exists() {
                    let count = self.data.splits.get(split).map_or(0, |s| s.len);
                    *slot = WarmStarts::read(&p, count, len)?;
                }
            }
        }
        Ok(())
    }

    /// Whether this run keeps (and checkpoints) warm starts.
    fn keeps_warm_starts(&self) -> bool {
        self.cfg.warm_start && self.prior.takes_warm_starts()
    }

    /// Whether `dir` holds a checkpoint to resume from.
    pub fn has_checkpoint(dir: &Path) -> bool {
        dir.join("checkpoint/state.json").exists()
    }
}

fn write_json<T: Serialize>(p: &Path, v: &T) -> Result<()> {
    let s = serde_json::to_string_pretty(v).map_err(|e| io(p, e))?;
    coerce_mesh::obj::write_atomic(p, s.as_bytes()).map_err(|e| io(p, e))
}

/// Reads a JSON file.
pub fn read_json<T: for<'de> Deserialize<'de>>(p: &Path) -> Result<T> {
    let s = std::fs::read_to_string(p).map_err(|e| io(p, e))?;
    serde_json::from_str(&s).map_err(|e| io(p, e))
}

/// The run folder layout: where a run's files are.
pub fn run_file(dir: &Path, name: &str) -> PathBuf {
    dir.join(name)
}
