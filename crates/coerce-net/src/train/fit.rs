//! The training loop: epochs of shuffled mini-batches, validation after each, the best
//! weights kept, a checkpoint after each epoch.

use super::{errors, EpochLog, Mode, Trainer};
use crate::prior::WarmStarts;
use crate::{NetError, Result};
use coerce_physics::quasistatic::Start;
use coerce_sim::data::Split;
use rand::seq::SliceRandom;
use rand::SeedableRng;
use rayon::prelude::*;
use std::path::Path;
use std::sync::atomic::Ordering::Relaxed;

/// Which output an evaluation measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Through {
    /// The network's prediction r̂.
    Network,
    /// The run's layer applied to it (r* for the priors, r̂ for the baseline).
    Prior,
}

/// Predictions evaluated per chunk (the network's forward pass batches them).
const EVAL_CHUNK: usize = 32;

impl Trainer {
    /// Mean SqrtMSE and MaxDist (m) of `through`'s output over `split`. With `warm`, one slot
    /// per example of `split`, the quasistatic solves start from (and keep their results in)
    /// it. A failed solve is left out of the means (and counted); all of them failing is an
    /// error.
    pub fn evaluate(
        &self,
        split: &Split,
        through: Through,
        warm: Option<&WarmStarts>,
    ) -> Result<(f64, f64)> {
        let warm = warm.filter(|w| w.len() == split.len && self.prior.takes_warm_starts());
        let n = self.n();
        let mu = self.mu();
        let (mut s, mut m) = (0.0, 0.0);
        let mut failed = 0;
        for chunk in (0..split.len).collect::<Vec<_>>().chunks(EVAL_CHUNK) {
            let rh = self.predict(split, chunk)?;
            let outs: Vec<Result<Vec<f64>>> = rh
                .par_iter()
                .zip(chunk.par_iter())
                .map(|(r, &k)| {
                    if through == Through::Network {
                        return Ok(r.clone());
                    }
                    let init = warm.and_then(|w| w.get(k));
                    let start = Start {
                        init: init.as_deref(),
                        cholesky_below: warm.and_then(|w| w.hint(k)),
                    };
                    let out = self.prior.apply_from(r, &mu, start);
                    if let Some(w) = warm {
                        match &out {
                            Ok((x, h)) => w.set(k, x, *h),
                            Err(_) => w.set(k, &[], None),
                        }
                    }
                    out.map(|o| o.0)
                })
                .collect();
            for (j, &k) in chunk.iter().enumerate() {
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
        self.failures.fetch_add(failed, Relaxed);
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
        if self.data.splits[1].len == 0 {
            return Err(NetError::Input(
                "the data set has no validation samples: training keeps the weights of the best validation epoch (generate it with --val 1 or more)".into(),
            ));
        }
        while self.state.epoch < self.cfg.epochs {
            let log = self.epoch(count, batch)?;
            if !log.val_sqrt_mse_mm.is_finite() {
                return Err(NetError::NonFinite(format!(
                    "epoch {}: the validation SqrtMSE is {} (weights or data not finite; the last checkpoint is kept)",
                    log.epoch, log.val_sqrt_mse_mm
                )));
            }
            let better = log.val_sqrt_mse_mm < self.state.best_val;
            if better {
                self.state.best_val = log.val_sqrt_mse_mm;
                self.state.best_epoch = self.state.epoch;
            }
            self.checkpoint(dir, better, &log)?;
            progress(&log);
        }
        Ok(())
    }

    /// The batches of the next epoch: the first `count` training samples shuffled by
    /// `(seed, epoch)`.
    fn batches(&self, count: usize) -> Vec<Vec<usize>> {
        let mut order: Vec<usize> = (0..count).collect();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(
            self.cfg.seed ^ (self.state.epoch as u64 + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15),
        );
        order.shuffle(&mut rng);
        order
            .chunks(self.cfg.batch_size)
            .map(|c| c.to_vec())
            .collect()
    }

    /// One epoch of training and its validation; returns its log line (the epoch counted).
    fn epoch(&mut self, count: usize, batch: &mut dyn FnMut(usize, usize)) -> Result<EpochLog> {
        let t = std::time::Instant::now();
        let batches = self.batches(count);
        let (mut loss, mut phys, mut steps) = (0.0, 0.0, 0);
        for (k, bidx) in batches.iter().enumerate() {
            let (l, p) = self.step(bidx)?;
            if !l.is_finite() {
                return Err(NetError::NonFinite(format!(
                    "epoch {}, batch {}: the training loss is {l} (learning rate {} too large, or absurd values in the data set: `coerce data verify`); the last checkpoint is kept",
                    self.state.epoch + 1,
                    k + 1,
                    self.cfg.lr
                )));
            }
            loss += l * bidx.len() as f64;
            phys += p;
            steps += bidx.len();
            batch(k + 1, batches.len());
        }
        let secs = t.elapsed().as_secs_f64();
        let through = match self.cfg.mode {
            Mode::Baseline => Through::Network,
            _ => Through::Prior,
        };
        let val = &self.data.splits[1];
        let (vs, vm) = if val.len > 0 {
            let warm = self.cfg.warm_start.then_some(&self.warm_val);
            self.evaluate(val, through, warm)?
        } else {
            (f64::NAN, f64::NAN)
        };
        self.state.epoch += 1;
        let take = |i: usize| self.counts[i].swap(0, Relaxed);
        let (its, solves) = (take(0), take(1));
        Ok(EpochLog {
            epoch: self.state.epoch,
            train_sqrt_mse_mm: 1e3 * (loss / steps as f64).sqrt(),
            val_sqrt_mse_mm: 1e3 * vs,
            val_max_dist_mm: 1e3 * vm,
            mu: self.mean_mu(),
            seconds: secs,
            physics_seconds: phys,
            examples_per_second: steps as f64 / secs,
            solver_failures: self.failures.swap(0, Relaxed),
            mean_iterations: its as f64 / solves.max(1) as f64,
            warm_started: take(2),
        })
    }
}
