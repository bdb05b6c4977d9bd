//! Shared helpers of the network tests: synthetic data sets and a tiny network.
#![allow(dead_code)]

use burn::module::{ModuleMapper, ModuleVisitor, Param};
use burn::optim::GradientsParams;
use burn::prelude::*;
use coerce_net::train::{Mode, TrainConfig};
use coerce_net::NetConfig;
use coerce_sim::data::{DataSet, DataSpec, Meta, Split};

/// A data set of `count` training and 2 validation samples on the coarse shirt: r̃ the shirt
/// puffed up like a pillow, identity frames, and targets `r̃ + d` with smooth random `d` of a
/// few centimetres.
pub fn synthetic(count: usize, seed: u64) -> DataSet {
    let g = coerce_sim::data::garment("coarse").unwrap();
    let topo = g.topology().unwrap();
    let rest = g.rest_state(&topo).unwrap();
    let masses = rest.masses(&topo, &g.faces, 0.15);
    let n = g.n_vertices;
    let base = g.pillow_positions(0.12);
    let split = |len: usize, s: u64| {
        let mut theta = Vec::new();
        let (mut rt, mut rtil, mut fr, mut dl) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for k in 0..len {
            let a = (s * 31 + k as u64) as f64;
            theta.extend((0..20).map(|j| 0.3 * ((a + 1.0) * (j as f64 + 0.7)).sin()));
            for v in 0..n {
                let p = &base[3 * v..3 * v + 3];
                let d = [
                    0.02 * (7.0 * p[1] + a).sin(),
                    0.015 * (5.0 * p[0] - 0.5 * a).cos(),
                    0.01 * (9.0 * p[0] * p[1] + a).sin(),
                ];
                rtil.extend_from_slice(p);
                rt.extend((0..3).map(|c| p[c] + d[c]));
                dl.extend_from_slice(&d);
                fr.extend_from_slice(&[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
            }
        }
        Split {
            len,
            theta,
            r_t: rt,
            r_tilde: rtil,
            frames: fr,
            d_local: dl,
            stats: Vec::new(),
        }
    };
    DataSet {
        meta: Meta {
            format: "coerce-data".into(),
            version: 1,
            spec: DataSpec::demo(),
            n_vertices: n,
            n_faces: g.faces.len(),
            dof_names: (0..20).map(|j| format!("dof{j}")).collect(),
        },
        faces: g.faces.clone(),
        corner_uv: g.corner_uv.clone(),
        face_panel: g.face_panel.clone(),
        rest_positions: g.pressed_flat_positions(),
        masses,
        splits: [split(count, seed), split(2, seed + 100), split(0, 0)],
    }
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
