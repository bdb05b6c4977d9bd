//! Shared helpers of the network tests: synthetic data sets and a tiny network.
#![allow(dead_code)]

use burn::module::{ModuleMapper, ModuleVisitor, Param};
use burn::optim::GradientsParams;
use burn::prelude::*;
use coerce_net::train::{Mode, TrainConfig};
use coerce_net::NetConfig;
use coerce_sim::data::DataSet;

/// The coarse shirt's synthetic data set.
pub fn synthetic(count: usize, seed: u64) -> DataSet {
    coerce_net::synthetic::dataset("coarse", count, seed).unwrap()
}

pub fn tiny(mode: Mode) -> TrainConfig {
    TrainConfig {
        mode,
        batch_size: 2,
        lr: 1e-3,
        epochs: 2,
        net: NetConfig {
            dofs: 0,
            hidden: 16,
            base_channels: 16,
            resolution: 16,
            panels: 0,
        },
        ..TrainConfig::default()
    }
}

/// Adds `h · V` to every float parameter, `V` a fixed pseudo-random direction.
pub struct Shift {
    pub h: f64,
    pub k: u64,
}
pub fn direction(k: &mut u64, len: usize) -> Vec<f64> {
    (0..len)
        .map(|_| {
            *k = k
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (*k >> 33) as f64 / (1u64 << 31) as f64 * 2.0 - 1.0
        })
        .collect()
}
impl ModuleMapper for Shift {
    fn map_float<const D: usize>(&mut self, p: Param<Tensor<D>>) -> Param<Tensor<D>> {
        let h = self.h;
        let k = &mut self.k;
        p.map(|t| {
            let shape = t.shape();
            let v = direction(k, shape.num_elements());
            let dev = t.device();
            let dt = t.dtype();
            t + Tensor::<D>::from_data(TensorData::new(v, shape), &dev).cast(dt) * h
        })
    }
}
/// `Σ ∂L/∂p · V` over the parameters.
pub struct Dot<'a> {
    pub grads: &'a GradientsParams,
    pub k: u64,
    pub sum: f64,
}
impl ModuleVisitor for Dot<'_> {
    fn visit_float<const D: usize>(&mut self, p: &Param<Tensor<D>>) {
        let t = p.val();
        let v = direction(&mut self.k, t.shape().num_elements());
        if let Some(g) = self.grads.get::<D>(p.id) {
            let g: Vec<f64> = g.into_data().convert::<f64>().try_to_vec::<f64>().unwrap();
            self.sum += g.iter().zip(&v).map(|(a, b)| a * b).sum::<f64>();
        }
    }
}
