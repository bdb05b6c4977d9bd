//! The optimiser of log μ: Adam (β₁ = 0.9, β₂ = 0.999, ε = 1e-8) on one value or one per
//! vertex, its moments part of the checkpoint. burn's Adam works on a module's tensors; μ
//! lives outside the network, in f64, beside the physics layers.

use serde::{Deserialize, Serialize};

const BETA1: f64 = 0.9;
const BETA2: f64 = 0.999;
const EPSILON: f64 = 1e-8;

/// Adam's state for log μ (serialized as `mu_m`, `mu_v`, `mu_t` in `state.json`).
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct MuAdam {
    /// First moments.
    #[serde(rename = "mu_m")]
    pub m: Vec<f64>,
    /// Second moments.
    #[serde(rename = "mu_v")]
    pub v: Vec<f64>,
    /// Steps taken.
    #[serde(rename = "mu_t")]
    pub t: u64,
}

impl MuAdam {
    /// Zero moments for `count` values.
    pub fn new(count: usize) -> MuAdam {
        MuAdam {
            m: vec![0.0; count],
            v: vec![0.0; count],
            t: 0,
        }
    }

    /// One step on `log_mu` with gradient `g` and learning rate `lr`.
    pub fn step(&mut self, log_mu: &mut [f64], g: &[f64], lr: f64) {
        self.t += 1;
        for i in 0..g.len() {
            let gi = g[i];
            self.m[i] = BETA1 * self.m[i] + (1.0 - BETA1) * gi;
            self.v[i] = BETA2 * self.v[i] + (1.0 - BETA2) * gi * gi;
            let mh = self.m[i] / (1.0 - BETA1.powi(self.t as i32));
            let vh = self.v[i] / (1.0 - BETA2.powi(self.t as i32));
            log_mu[i] -= lr * mh / (vh.sqrt() + EPSILON);
        }
    }
}
