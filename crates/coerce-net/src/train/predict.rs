//! The network's output as positions: `r̂ = r̃ + F (σ ⊙ d)`, for data-set samples and for a
//! pose; the forward-only loss.

use super::Trainer;
use crate::{NetError, Result};
use burn::prelude::*;
use coerce_sim::data::Split;

impl Trainer {
    /// Normalized network output → r̂ = r̃ + F (σ ⊙ d) for sample `k` of `split`.
    pub(crate) fn r_hat(&self, split: &Split, k: usize, dn: &[f64]) -> Vec<f64> {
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
    pub(crate) fn image_mse(&self, img: Tensor<4>, idx: &[usize]) -> Tensor<1> {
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
}
