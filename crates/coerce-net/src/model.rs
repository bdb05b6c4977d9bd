//! The network (Sec. 2, after [31]): θ → fully connected layers → transposed convolutions →
//! per-panel displacement images → bilinear samples at the vertices.

use crate::pattern::PatternMap;
use burn::nn::conv::{Conv2d, Conv2dConfig, ConvTranspose2d, ConvTranspose2dConfig};
use burn::nn::{Linear, LinearConfig, PaddingConfig2d};
use burn::prelude::*;
use burn::tensor::activation::relu;
use serde::{Deserialize, Serialize};

/// Shape of the network.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct NetConfig {
    /// Pose degrees of freedom (input size).
    pub dofs: usize,
    /// Width of the hidden fully connected layer.
    pub hidden: usize,
    /// Channels of the first 4 × 4 feature map (halved by every transposed convolution,
    /// down to 16).
    pub base_channels: usize,
    /// Output image side (a power of two ≥ 8).
    pub resolution: usize,
    /// Panels (output images; 3 channels each).
    pub panels: usize,
}

impl NetConfig {
    /// Transposed convolutions from 4 × 4 to the resolution.
    pub fn upsamplings(&self) -> usize {
        (self.resolution / 4).trailing_zeros() as usize
    }
}

/// Gives a module's parameters the ids 1, 2, 3, … in visiting order, in place of burn's
/// random ones: the ids are saved with the weights (and key the optimizer's state), so with
/// them the same seed writes the same checkpoint bytes, in one process or resumed in another.
struct NumberParams(u64);

impl burn::module::ModuleMapper for NumberParams {
    fn map_float<const D: usize>(
        &mut self,
        param: burn::module::Param<Tensor<D>>,
    ) -> burn::module::Param<Tensor<D>> {
        let (_, value, mapper) = param.consume();
        self.0 += 1;
        burn::module::Param::from_mapped_value(burn::module::ParamId::from(self.0), value, mapper)
    }
}

/// The network.
#[derive(Module, Debug)]
pub struct ClothNet {
    fc1: Linear,
    fc2: Linear,
    ups: Vec<ConvTranspose2d>,
    out: Conv2d,
    base: usize,
    panels: usize,
    resolution: usize,
}

impl ClothNet {
    /// A freshly initialized network (seed the device first for reproducible weights).
    pub fn new(cfg: &NetConfig, device: &Device) -> Self {
        let mut ups = Vec::new();
        let mut c = cfg.base_channels;
        for _ in 0..cfg.upsamplings() {
            let next = (c / 2).max(16);
            ups.push(
                ConvTranspose2dConfig::new([c, next], [4, 4])
                    .with_stride([2, 2])
                    .with_padding([1, 1])
                    .init(device),
            );
            c = next;
        }
        let net = ClothNet {
            fc1: LinearConfig::new(cfg.dofs, cfg.hidden).init(device),
            fc2: LinearConfig::new(cfg.hidden, cfg.base_channels * 16).init(device),
            ups,
            out: Conv2dConfig::new([c, 3 * cfg.panels], [3, 3])
                .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
                .init(device),
            base: cfg.base_channels,
            panels: cfg.panels,
            resolution: cfg.resolution,
        };
        net.map(&mut NumberParams(0))
    }

    /// Panel images `[B, 3·P, R, R]` (channel `3p + c` is component `c` of panel `p`).
    pub fn images(&self, theta: Tensor<2>) -> Tensor<4> {
        let b = theta.dims()[0];
        let h = relu(self.fc1.forward(theta));
        let h = relu(self.fc2.forward(h));
        let mut x = h.reshape([b, self.base, 4, 4]);
        for up in &self.ups {
            x = relu(up.forward(x));
        }
        self.out.forward(x)
    }

    /// Samples images `[B, 3·P, R, R]` at the vertices: `[B, n, 3]`.
    pub fn sample(&self, img: Tensor<4>, map: &MapTensors) -> Tensor<3> {
        let [b, _, r, _] = img.dims();
        let p = self.panels;
        // [B, P, 3, R, R] → [B, 3, P, R, R] → [B, 3, P·R·R]
        let flat = img
            .reshape([b, p, 3, r * r])
            .swap_dims(1, 2)
            .reshape([b, 3, p * r * r]);
        let g = flat.select(2, map.index.clone()); // [B, 3, n·K]
        let g = g.reshape([b, 3, map.n, map.taps]) * map.weight.clone();
        g.sum_dim(3).reshape([b, 3, map.n]).swap_dims(1, 2)
    }

    /// θ `[B, D]` → normalized local displacements `[B, n, 3]` and the images.
    pub fn forward(&self, theta: Tensor<2>, map: &MapTensors) -> (Tensor<3>, Tensor<4>) {
        let img = self.images(theta);
        (self.sample(img.clone(), map), img)
    }

    /// Output resolution.
    pub fn resolution(&self) -> usize {
        self.resolution
    }
}

/// A [`PatternMap`]'s sampling taps as tensors on a device.
#[derive(Clone, Debug)]
pub struct MapTensors {
    /// `[n·K]` pixel indices.
    pub index: Tensor<1, Int>,
    /// `[1, 1, n, K]` weights.
    pub weight: Tensor<4>,
    /// Vertices.
    pub n: usize,
    /// Taps per vertex.
    pub taps: usize,
}

impl MapTensors {
    /// Uploads the taps (as `f64` when the network runs in double precision).
    pub fn new(map: &PatternMap, device: &Device, f64: bool) -> Self {
        let idx: Vec<i64> = map.index.iter().map(|&i| i as i64).collect();
        let shape = [1, 1, map.n, map.taps];
        let weight = if f64 {
            Tensor::<4>::from_data(TensorData::new(map.weight.clone(), shape), device)
        } else {
            let w: Vec<f32> = map.weight.iter().map(|&w| w as f32).collect();
            Tensor::<4>::from_data(TensorData::new(w, shape), device)
        };
        MapTensors {
            index: Tensor::<1, Int>::from_data(TensorData::new(idx, [map.n * map.taps]), device),
            weight,
            n: map.n,
            taps: map.taps,
        }
    }

    /// The same taps on the device without autodiff (for inference with `Module::valid`).
    pub fn without_autodiff(&self) -> Self {
        MapTensors {
            index: self.index.clone().without_autodiff(),
            weight: self.weight.clone().without_autodiff(),
            n: self.n,
            taps: self.taps,
        }
    }
}
