//! A user-supplied SMPL-family body model (Loper et al. 2015), read from its NumPy `.npz`
//! layout and posed with SMPL's own joint rotations. No SMPL file ships with coerce.
//!
//! Arrays read (`V` vertices, `K` joints):
//!
//! | key | shape | use |
//! |---|---|---|
//! | `v_template` | V × 3 | the template mesh, the rest pose |
//! | `f` | F × 3 | triangles (0-based) |
//! | `weights` | V × K | linear blend skinning weights |
//! | `J_regressor` | K × V | joint locations `J = J_regressor · v_template` |
//! | `kintree_table` | 2 × K | row 0 the parent of joint `row 1` (the root's parent is −1 or 2³²−1) |
//! | `posedirs` (optional) | V × 3 × 9(K−1) | pose-corrective blend shapes |
//! | `shapedirs` (optional) | V × 3 × B | shape blend shapes (β = 0 here: read, checked, unused) |
//!
//! Posing with axis-angle rotations `ω_k` (three numbers per joint, the model's joint order):
//! `R_k = exp([ω_k]×)` (Rodrigues); pose correctives `v_p = v_template + P · vec(R_k − I)_{k ≥ 1}`
//! (row-major 3 × 3 blocks, joints 1…K−1) when `posedirs` is present; global transforms
//! `G_root = [R_root | J_root]`, `G_k = G_parent(k) · [R_k | J_k − J_parent(k)]`; skinning
//! matrices `A_k = G_k · [I | −J_k]`; vertices `v_i = Σ_k w_ik A_k v_p,i`. The rest pose
//! (all ω = 0) gives `v_template` exactly (returned as it is, without the round-off of
//! `(x − J) + J`).

use crate::{BodyError, Result};
use coerce_mesh::npy::{NpyArray, Npz};
use glam::{DMat3, DVec3};
use std::path::Path;

/// An SMPL-family model.
#[derive(Clone, Debug)]
pub struct SmplModel {
    /// Template vertices (flat, V × 3).
    pub v_template: Vec<f64>,
    /// Triangles.
    pub faces: Vec<[usize; 3]>,
    /// Skinning weights, V × K row-major.
    pub weights: Vec<f64>,
    /// Joint locations in the rest pose.
    pub joints: Vec<DVec3>,
    /// Parent of every joint (`None` for the root).
    pub parents: Vec<Option<usize>>,
    /// Joints ordered so that parents come first.
    order: Vec<usize>,
    /// Pose-corrective blend shapes, (3V) × 9(K−1) row-major, when the file has them.
    pub posedirs: Option<Vec<f64>>,
}

fn bad(path: &str, msg: impl Into<String>) -> BodyError {
    BodyError::Build(format!("{path}: {}", msg.into()))
}

fn expect_shape(a: &NpyArray, key: &str, want: &[Option<usize>], path: &str) -> Result<()> {
    let ok = a.shape.len() == want.len()
        && a.shape
            .iter()
            .zip(want)
            .all(|(s, w)| w.is_none_or(|w| *s == w));
    if !ok {
        let w: Vec<String> = want
            .iter()
            .map(|d| d.map_or("*".into(), |v| v.to_string()))
            .collect();
        return Err(bad(
            path,
            format!(
                "'{key}' has shape {:?}, expected ({})",
                a.shape,
                w.join(", ")
            ),
        ));
    }
    if let Some(k) = a.data.iter().position(|v| !v.is_finite()) {
        return Err(bad(path, format!("'{key}' has a non-finite value at {k}")));
    }
    Ok(())
}

impl SmplModel {
    /// Reads a model from an `.npz` file.
    pub fn load(path: &Path) -> Result<SmplModel> {
        let name = path.display().to_string();
        let mut z = Npz::open(path)?;
        let v = z.require("v_template")?;
        expect_shape(&v, "v_template", &[None, Some(3)], &name)?;
        let nv = v.shape[0];
        if nv == 0 {
            return Err(bad(&name, "'v_template' has no vertices"));
        }
        let f = z.require("f")?;
        expect_shape(&f, "f", &[None, Some(3)], &name)?;
        if !f.is_integer() {
            return Err(bad(
                &name,
                format!("'f' must be integer, found {}", f.descr),
            ));
        }
        let mut faces = Vec::with_capacity(f.shape[0]);
        for (k, t) in f.data.chunks_exact(3).enumerate() {
            if t.iter().any(|&i| i < 0.0 || i >= nv as f64) {
                return Err(bad(
                    &name,
                    format!("face {k} has a vertex index outside 0..{nv}: {t:?}"),
                ));
            }
            faces.push([t[0] as usize, t[1] as usize, t[2] as usize]);
        }
        let w = z.require("weights")?;
        expect_shape(&w, "weights", &[Some(nv), None], &name)?;
        let nj = w.shape[1];
        if nj == 0 {
            return Err(bad(&name, "'weights' has no joints"));
        }
        let jr = z.require("J_regressor")?;
        expect_shape(&jr, "J_regressor", &[Some(nj), Some(nv)], &name)?;
        let kt = z.require("kintree_table")?;
        expect_shape(&kt, "kintree_table", &[Some(2), Some(nj)], &name)?;
        let parents = parents_of(&kt.data, nj).map_err(|m| bad(&name, m))?;
        let order = topological(&parents).map_err(|m| bad(&name, m))?;
        let joints: Vec<DVec3> = (0..nj)
            .map(|k| {
                let row = &jr.data[k * nv..(k + 1) * nv];
                (0..nv).fold(DVec3::ZERO, |acc, i| {
                    acc + row[i] * DVec3::new(v.data[3 * i], v.data[3 * i + 1], v.data[3 * i + 2])
                })
            })
            .collect();
        let posedirs = match z.get("posedirs")? {
            None => None,
            Some(p) => {
                expect_shape(
                    &p,
                    "posedirs",
                    &[Some(nv), Some(3), Some(9 * (nj - 1))],
                    &name,
                )?;
                Some(p.data)
            }
        };
        if let Some(s) = z.get("shapedirs")? {
            expect_shape(&s, "shapedirs", &[Some(nv), Some(3), None], &name)?;
        }
        Ok(SmplModel {
            v_template: v.data,
            faces,
            weights: w.data,
            joints,
            parents,
            order,
            posedirs,
        })
    }

    /// Number of joints `K`; a pose has `3K` numbers.
    pub fn n_joints(&self) -> usize {
        self.joints.len()
    }

    /// Number of vertices.
    pub fn n_vertices(&self) -> usize {
        self.v_template.len() / 3
    }

    /// The posed vertices (flat) for axis-angle rotations `pose` (3 per joint).
    pub fn pose(&self, pose: &[f64]) -> Result<Vec<f64>> {
        let nj = self.n_joints();
        if pose.len() != 3 * nj {
            return Err(BodyError::Pose(format!(
                "{} numbers for {nj} joints: SMPL poses are three axis-angle numbers per joint \
                 ({} in all)",
                pose.len(),
                3 * nj
            )));
        }
        if let Some(k) = pose.iter().position(|v| !v.is_finite()) {
            return Err(BodyError::Pose(format!("pose value {k} is not finite")));
        }
        if pose.iter().all(|&v| v == 0.0) {
            // the rest pose: v_template itself, without the round-off of (x − J) + J
            return Ok(self.v_template.clone());
        }
        let rot: Vec<DMat3> = pose
            .chunks_exact(3)
            .map(|w| rodrigues(DVec3::new(w[0], w[1], w[2])))
            .collect();
        let mut vp = self.v_template.clone();
        if let Some(pd) = &self.posedirs {
            let feat: Vec<f64> = rot[1..]
                .iter()
                .flat_map(|r| {
                    let (c0, c1, c2) = (r.x_axis, r.y_axis, r.z_axis);
                    // row-major entries of R − I
                    [
                        c0.x - 1.0,
                        c1.x,
                        c2.x,
                        c0.y,
                        c1.y - 1.0,
                        c2.y,
                        c0.z,
                        c1.z,
                        c2.z - 1.0,
                    ]
                })
                .collect();
            let np = feat.len();
            for (r, out) in vp.iter_mut().enumerate() {
                let row = &pd[r * np..(r + 1) * np];
                *out += row.iter().zip(&feat).map(|(a, b)| a * b).sum::<f64>();
            }
        }
        // global rotations and translations of the joints
        let mut g_rot = vec![DMat3::IDENTITY; nj];
        let mut g_pos = vec![DVec3::ZERO; nj];
        for &k in &self.order {
            match self.parents[k] {
                None => {
                    g_rot[k] = rot[k];
                    g_pos[k] = self.joints[k];
                }
                Some(p) => {
                    g_rot[k] = g_rot[p] * rot[k];
                    g_pos[k] = g_pos[p] + g_rot[p] * (self.joints[k] - self.joints[p]);
                }
            }
        }
        // A_k x = G_rot,k (x − J_k) + G_pos,k
        let mut out = vec![0.0; vp.len()];
        for i in 0..self.n_vertices() {
            let x = DVec3::new(vp[3 * i], vp[3 * i + 1], vp[3 * i + 2]);
            let w = &self.weights[i * nj..(i + 1) * nj];
            let mut y = DVec3::ZERO;
            for k in 0..nj {
                if w[k] != 0.0 {
                    y += w[k] * (g_rot[k] * (x - self.joints[k]) + g_pos[k]);
                }
            }
            out[3 * i..3 * i + 3].copy_from_slice(&[y.x, y.y, y.z]);
        }
        Ok(out)
    }
}

/// The rotation `exp([ω]×)` of axis-angle vector `ω` (Rodrigues' formula; the identity at 0).
pub fn rodrigues(w: DVec3) -> DMat3 {
    let t = w.length();
    if t < 1e-12 {
        // first order: I + [ω]×
        return DMat3::from_cols(
            DVec3::new(1.0, w.z, -w.y),
            DVec3::new(-w.z, 1.0, w.x),
            DVec3::new(w.y, -w.x, 1.0),
        );
    }
    DMat3::from_axis_angle(w / t, t)
}

/// Parents from a 2 × K kintree table (row 0 parent ids, row 1 joint ids).
fn parents_of(kt: &[f64], nj: usize) -> std::result::Result<Vec<Option<usize>>, String> {
    let (par, ids) = kt.split_at(nj);
    let mut parents = vec![None; nj];
    let mut seen = vec![false; nj];
    let mut roots = 0;
    for c in 0..nj {
        let id = ids[c];
        if !(id >= 0.0 && id < nj as f64 && id.fract() == 0.0) || seen[id as usize] {
            return Err(format!(
                "kintree_table row 1 must list the joints 0..{nj} once each (column {c}: {id})"
            ));
        }
        seen[id as usize] = true;
        let p = par[c];
        parents[id as usize] = if p >= 0.0 && p < nj as f64 {
            Some(p as usize)
        } else {
            roots += 1;
            None
        };
    }
    if roots != 1 {
        return Err(format!(
            "kintree_table has {roots} roots (joints whose parent is not a joint); SMPL has one"
        ));
    }
    Ok(parents)
}

/// Joints in an order where every parent precedes its children; an error on a cycle.
fn topological(parents: &[Option<usize>]) -> std::result::Result<Vec<usize>, String> {
    let n = parents.len();
    let mut depth = vec![usize::MAX; n];
    for k in 0..n {
        let mut chain = vec![k];
        let mut cur = k;
        while let Some(p) = parents[cur] {
            if depth[p] != usize::MAX {
                break;
            }
            chain.push(p);
            if chain.len() > n {
                return Err("kintree_table has a cycle".into());
            }
            cur = p;
        }
        for &j in chain.iter().rev() {
            depth[j] = match parents[j] {
                None => 0,
                Some(p) => depth[p] + 1,
            };
        }
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by_key(|&k| (depth[k], k));
    Ok(order)
}
