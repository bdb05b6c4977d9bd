//! One optimization step: the network's forward pass, the physics layer of every example
//! (in parallel), the layer's gradient injected into the network's backward pass, Adam on
//! the weights and on log μ.

use super::{Mode, MuLearning, Trainer};
use crate::prior::ExampleGrad;
use crate::{NetError, Result};
use burn::optim::GradientsParams;
use coerce_sim::data::Split;
use std::sync::atomic::Ordering::Relaxed;

/// What one batch's backward pass gives.
pub struct Gradients {
    /// The vertex loss (m², mean over the batch's examples whose solve succeeded).
    pub loss: f64,
    /// Seconds in the physics layers, summed over examples.
    pub physics_seconds: f64,
    /// The network's parameter gradients (the layer's gradient injected).
    pub params: GradientsParams,
    /// The gradient with respect to log μ when μ is learned (`∂E/∂log μ_i = μ_i ∂E/∂μ_i`).
    pub log_mu: Option<Vec<f64>>,
}

impl Trainer {
    /// One optimization step on training samples `idx`; returns (mean vertex loss m², physics
    /// seconds).
    pub fn step(&mut self, idx: &[usize]) -> Result<(f64, f64)> {
        let g = self.gradients(idx)?;
        self.model = self.optim.step(self.cfg.lr, self.model.clone(), g.params);
        if let Some(gl) = g.log_mu {
            let st = &mut self.state;
            st.mu_adam.step(&mut st.log_mu, &gl, self.cfg.mu_lr);
        }
        Ok((g.loss, g.physics_seconds))
    }

    /// The gradients of the loss on training samples `idx` (see [`Gradients`]).
    pub fn gradients(&self, idx: &[usize]) -> Result<Gradients> {
        let (b, n) = (idx.len(), self.n());
        let tr = &self.data.splits[0];
        let (d, img) = self.model.forward(self.theta_tensor(tr, idx), &self.taps);
        let dn: Vec<f64> = d
            .clone()
            .into_data()
            .convert::<f64>()
            .try_to_vec::<f64>()
            .map_err(|e| NetError::Input(format!("{e:?}")))?;
        let (grads, b_ok) = self.physics(tr, idx, &dn)?;
        let loss = grads.iter().map(|g| g.loss).sum::<f64>() / b_ok as f64;
        let physics_seconds: f64 = grads.iter().map(|g| g.seconds).sum();
        let g = self.floats(self.injected(tr, idx, &grads, b_ok), [b, n, 3]);
        let mut surrogate = (d * g.detach()).sum();
        if self.cfg.image_loss_weight > 0.0 {
            surrogate = surrogate + self.image_mse(img, idx) * self.cfg.image_loss_weight;
        }
        let params = GradientsParams::from_grads(surrogate.backward(), &self.model);
        Ok(Gradients {
            loss,
            physics_seconds,
            params,
            log_mu: self.log_mu_gradient(&grads, b_ok),
        })
    }

    /// The layer's loss and gradient of every example of the batch (`dn` the network's
    /// normalized output), with the number of examples whose solve succeeded. An example
    /// whose physics solve fails contributes no gradient (counted; the batch mean is over the
    /// others); a batch where every solve fails is an error.
    fn physics(&self, tr: &Split, idx: &[usize], dn: &[f64]) -> Result<(Vec<ExampleGrad>, usize)> {
        let n = self.n();
        let r_hats: Vec<Vec<f64>> = idx
            .iter()
            .enumerate()
            .map(|(j, &k)| self.r_hat(tr, k, &dn[3 * n * j..3 * n * (j + 1)]))
            .collect();
        let r_ts: Vec<&[f64]> = idx
            .iter()
            .map(|&k| &tr.r_t[3 * n * k..3 * n * (k + 1)])
            .collect();
        let normals = (self.cfg.normal_loss_weight > 0.0)
            .then_some((&self.data.faces[..], self.cfg.normal_loss_weight));
        let warm = self.cfg.warm_start.then_some((&self.warm_train, idx));
        let results = self.prior.batch(&r_hats, &r_ts, &self.mu(), normals, warm);
        let failed = results.iter().filter(|r| r.is_err()).count();
        for r in results.iter().flatten() {
            self.counts[0].fetch_add(r.iterations, Relaxed);
            self.counts[1].fetch_add(1, Relaxed);
            self.counts[2].fetch_add(r.warm as usize, Relaxed);
        }
        if failed == idx.len() {
            return Err(results.into_iter().find_map(|r| r.err()).unwrap());
        }
        self.failures.fetch_add(failed, Relaxed);
        let zero = ExampleGrad {
            g_r_hat: vec![0.0; 3 * n],
            ..Default::default()
        };
        let grads = results
            .into_iter()
            .map(|r| r.unwrap_or(zero.clone()))
            .collect();
        Ok((grads, idx.len() - failed))
    }

    /// `∂E/∂d_norm = σ ⊙ Fᵀ ∂E/∂r̂`, averaged over the batch's `b_ok` successful examples.
    fn injected(&self, tr: &Split, idx: &[usize], grads: &[ExampleGrad], b_ok: usize) -> Vec<f64> {
        let n = self.n();
        let mut gd = vec![0.0f64; idx.len() * n * 3];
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
        gd
    }

    /// `∂E/∂log μ_i = μ_i ∂E/∂μ_i` (summed over vertices for a global μ), averaged over the
    /// batch; `None` unless μ is learned.
    fn log_mu_gradient(&self, grads: &[ExampleGrad], b_ok: usize) -> Option<Vec<f64>> {
        if self.cfg.mode != Mode::Quasistatic || self.cfg.learn_mu == MuLearning::Fixed {
            return None;
        }
        let nm = self.state.log_mu.len();
        let mut gl = vec![0.0; nm];
        for g in grads {
            for (i, v) in g.g_mu_i.iter().enumerate() {
                let j = if nm == 1 { 0 } else { i };
                gl[j] += v / b_ok as f64 * self.state.log_mu[j].exp();
            }
        }
        Some(gl)
    }
}
