//! Synthetic data sets for tests and benchmarks: the garment puffed up like a pillow as r̃,
//! identity frames, and smooth random displacements of a few centimetres as the targets. They
//! exercise the training loop and the physics layers at the real mesh size without the cost of
//! simulating ground truth.

use crate::{NetError, Result};
use coerce_sim::data::{DataSet, DataSpec, Meta, Split};

/// A synthetic data set of `count` training and 2 validation samples on a garment preset: r̃ the shirt
/// puffed up like a pillow, identity frames, and targets `r̃ + d` with smooth random `d` of a
/// few centimetres.
pub fn dataset(garment: &str, count: usize, seed: u64) -> Result<DataSet> {
    let g = coerce_sim::data::garment(garment, coerce_body::BodyKind::Procedural)?;
    let topo = g.topology().map_err(|e| NetError::Input(e.to_string()))?;
    let rest = g
        .rest_state(&topo)
        .map_err(|e| NetError::Input(e.to_string()))?;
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
    Ok(DataSet {
        meta: Meta {
            format: "coerce-data".into(),
            version: 1,
            spec: DataSpec {
                garment: garment.into(),
                body: coerce_body::BodyKind::Procedural,
                ..DataSpec::demo()
            },
            n_vertices: n,
            n_faces: g.faces.len(),
            dof_names: (0..20).map(|j| format!("dof{j}")).collect(),
            // not simulated
            simulator: String::new(),
        },
        faces: g.faces.clone(),
        corner_uv: g.corner_uv.clone(),
        face_panel: g.face_panel.clone(),
        rest_positions: g.pressed_flat_positions(),
        masses,
        splits: [split(count, seed), split(2, seed + 100), split(0, 0)],
    })
}
