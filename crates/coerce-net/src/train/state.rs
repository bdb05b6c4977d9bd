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

impl TrainState {
    /// Checks a saved state against the run that loads it: `n_mu` values of log μ (one, or
    /// one per vertex), all finite, μ's optimizer of the same length, a best validation score
    /// that is finite once an epoch is done (a `best/` state always has one). `at` names the
    /// folder in the error.
    pub fn check(&self, n_mu: usize, best: bool, at: &std::path::Path) -> crate::Result<()> {
        let bad = |msg: String| crate::NetError::Checkpoint {
            path: at.display().to_string(),
            msg: format!("state.json: {msg}"),
        };
        if self.log_mu.len() != n_mu {
            return Err(bad(format!(
                "{} values of log μ, the run has {n_mu}",
                self.log_mu.len()
            )));
        }
        if self.mu_adam.m.len() != n_mu || self.mu_adam.v.len() != n_mu {
            return Err(bad(format!(
                "the optimizer of log μ holds {} and {} moments for {n_mu} values",
                self.mu_adam.m.len(),
                self.mu_adam.v.len()
            )));
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !finite(&self.log_mu) || !finite(&self.mu_adam.m) || !finite(&self.mu_adam.v) {
            return Err(bad("log μ or its optimizer is not finite".into()));
        }
        if self.mu_adam.v.iter().any(|&v| v < 0.0) {
            return Err(bad("negative second moment of log μ".into()));
        }
        let scored = self.epoch > 0 || best;
        if (scored && !self.best_val.is_finite()) || self.best_val.is_nan() || self.best_val < 0.0 {
            return Err(bad(format!(
                "best validation SqrtMSE {} after {} epochs",
                self.best_val, self.epoch
            )));
        }
        if self.best_epoch > self.epoch || (scored && self.best_epoch == 0) {
            return Err(bad(format!(
                "best epoch {} of {} epochs",
                self.best_epoch, self.epoch
            )));
        }
        Ok(())
    }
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
