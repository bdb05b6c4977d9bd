//! Training (Secs. 4.1, 6, 6.2): Adam on mini-batches; the vertex loss on r̂ (baseline) or on
//! the output of a physics layer (the priors), whose gradient enters the network's backward
//! pass as `(d · g)`-style injection: with `g = ∂E/∂d` computed outside the graph,
//! `backward((d ⊙ g.detach()).sum())` gives exactly the chain-rule parameter gradients. An
//! optional image loss compares the network's images with the rasterized targets. For the
//! quasistatic prior, μ is fixed, learned globally, or learned per vertex (optimizing log μ,
//! [`MuAdam`]).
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
//!
//! One concept per file: [`config`] (what defines a run), [`state`] (what changes: state,
//! log, errors), [`mu_adam`] (the optimiser of log μ), `predict.rs` (the network's output as
//! r̂), `step.rs` (one optimization step: gradients through the layer), `fit.rs` (the epoch
//! loop and evaluation), [`checkpoint`] (saving and resuming).

pub mod checkpoint;
pub mod config;
mod fit;
pub mod mu_adam;
mod predict;
mod state;
mod step;

pub use checkpoint::{read_json, run_file, Checkpoint};
pub use config::{Mode, MuLearning, TrainConfig};
pub use fit::Through;
pub use mu_adam::MuAdam;
pub use state::{errors, EpochLog, TrainState};
pub use step::Gradients;

use crate::model::{ClothNet, MapTensors};
use crate::pattern::PatternMap;
use crate::prior::{Prior, WarmStarts};
use crate::{NetError, Result};
use burn::optim::{AdamConfig, ModuleOptimizer};
use burn::prelude::*;
use coerce_physics::Mu;
use coerce_sim::data::{DataSet, Split};
use std::sync::atomic::AtomicUsize;
use std::sync::Arc;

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
    failures: AtomicUsize,
    /// Kept equilibria of the training examples (warm starts).
    pub warm_train: WarmStarts,
    /// Kept equilibria of the validation examples.
    pub warm_val: WarmStarts,
    /// Solver iterations, solves and warm-started solves of training examples since the last
    /// epoch's log.
    counts: [AtomicUsize; 3],
}

pub(crate) fn io(path: &std::path::Path, e: impl std::fmt::Display) -> NetError {
    NetError::Io {
        path: path.display().to_string(),
        msg: e.to_string(),
    }
}

/// σ: the RMS of each local displacement component over the training set (at least 0.1 mm).
fn sigma_of(train: &Split) -> [f64; 3] {
    let mut sigma = [0.0; 3];
    for (k, v) in train.d_local.iter().enumerate() {
        sigma[k % 3] += v * v;
    }
    let cnt = (train.d_local.len() / 3).max(1) as f64;
    sigma.map(|s| (s / cnt).sqrt().max(1e-4))
}

/// The layer of a run's mode on the data set's garment.
fn prior_for(cfg: &TrainConfig, data: &DataSet) -> Result<Prior> {
    let n = data.meta.n_vertices;
    let g = coerce_sim::data::garment(&data.meta.spec.garment, data.meta.spec.body)?;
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
    Ok(match cfg.mode {
        Mode::Baseline => Prior::None,
        Mode::Inextensible => Prior::inextensible(&topo, &rest, &data.masses, cfg.eps)?,
        Mode::Quasistatic => Prior::quasistatic(
            &topo,
            &rest,
            &data.masses,
            cfg.quasistatic_solver,
            cfg.quasistatic_preconditioner,
        )?,
    })
}

/// The image-loss targets: each training sample's `d / σ` rasterized to the network's image
/// layout `[P, 3, R, R]`.
fn image_targets(map: &PatternMap, train: &Split, n: usize, sigma: [f64; 3]) -> Vec<Vec<f32>> {
    let r = map.resolution;
    (0..train.len)
        .map(|k| {
            let d: Vec<f64> = train.d_local[3 * n * k..3 * n * (k + 1)]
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
}

impl Trainer {
    /// Sets up a run on a data set (network freshly initialized from the seed). The data set
    /// may be given by value or shared (`Arc<DataSet>`): trainers of one data set need not
    /// copy it (on the `paper` set each copy is about 0.5 GB).
    pub fn new(mut cfg: TrainConfig, data: impl Into<Arc<DataSet>>) -> Result<Trainer> {
        let data: Arc<DataSet> = data.into();
        cfg.net.dofs = data.meta.dof_names.len();
        cfg.net.panels = data.face_panel.iter().copied().max().map_or(1, |p| p + 1);
        cfg.validate()?;
        let n = data.meta.n_vertices;
        let prior = prior_for(&cfg, &data)?;
        let map = PatternMap::for_dataset(&data, cfg.net.resolution);
        let device = crate::device(cfg.f64)?;
        device.seed(cfg.seed);
        let model = ClothNet::new(&cfg.net, &device);
        let taps = MapTensors::new(&map, &device, cfg.f64);
        let optim = AdamConfig::new().with_epsilon(1e-8).init();
        let tr = &data.splits[0];
        let sigma = sigma_of(tr);
        let n_mu = match cfg.learn_mu {
            MuLearning::PerVertex => n,
            _ => 1,
        };
        let state = TrainState {
            epoch: 0,
            best_val: f64::INFINITY,
            best_epoch: 0,
            log_mu: vec![cfg.mu.ln(); n_mu],
            mu_adam: MuAdam::new(n_mu),
        };
        let targets = if cfg.image_loss_weight > 0.0 {
            image_targets(&map, tr, n, sigma)
        } else {
            Vec::new()
        };
        let (train_len, val_len) = (tr.len, data.splits.get(1).map_or(0, |s| s.len));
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
            failures: AtomicUsize::new(0),
            warm_train: WarmStarts::new(train_len),
            warm_val: WarmStarts::new(val_len),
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
}
