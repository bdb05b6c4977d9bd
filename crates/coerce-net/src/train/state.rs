//! What changes during a run: the training state saved with each checkpoint, the log line of
//! each epoch, and the error measures.

use super::mu_adam::MuAdam;
use serde::{Deserialize, Serialize};

/// Mutable training state saved with each checkpoint (`state.json`).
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
    /// The optimiser of log μ.
    #[serde(flatten)]
    pub mu_adam: MuAdam,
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
