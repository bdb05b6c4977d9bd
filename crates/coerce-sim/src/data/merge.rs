//! Merging the per-sample records of every shard into the split arrays.

use super::record::read_record;
use super::spec::read_meta;
use super::{io_err, npy, SplitName};
use crate::{Result, SimError};
use std::path::Path;

/// The split arrays being stacked.
#[derive(Default)]
struct Stacked {
    theta: Vec<f64>,
    r_t: Vec<f64>,
    r_tilde: Vec<f64>,
    frames: Vec<f64>,
    d_local: Vec<f64>,
    stats: String,
}

impl Stacked {
    /// Appends one record (θ, r_T, r̃, frames) and its local displacements
    /// `d = framesᵀ (r_T − r̃)`.
    fn push(&mut self, rec: &[f64], n: usize, dofs: usize) {
        let (th, rest) = rec.split_at(dofs);
        let (x, rest) = rest.split_at(3 * n);
        let (r0, f) = rest.split_at(3 * n);
        self.theta.extend_from_slice(th);
        self.r_t.extend_from_slice(x);
        self.r_tilde.extend_from_slice(r0);
        self.frames.extend_from_slice(f);
        for v in 0..n {
            let m = &f[9 * v..9 * v + 9];
            for c in 0..3 {
                let mut s = 0.0;
                for r in 0..3 {
                    s += m[3 * r + c] * (x[3 * v + r] - r0[3 * v + r]);
                }
                self.d_local.push(s);
            }
        }
    }

    /// Writes the arrays and `stats.jsonl` into `d`.
    fn write(&self, d: &Path, count: usize, n: usize, dofs: usize) -> Result<()> {
        let w = |name: &str, shape: &[usize], v: &[f64]| {
            npy::write_f64(&d.join(name), shape, v).map_err(|e| SimError::Input(e.to_string()))
        };
        w("theta.npy", &[count, dofs], &self.theta)?;
        w("r_T.npy", &[count, n, 3], &self.r_t)?;
        w("r_tilde.npy", &[count, n, 3], &self.r_tilde)?;
        w("frames.npy", &[count, n, 3, 3], &self.frames)?;
        w("d_local.npy", &[count, n, 3], &self.d_local)?;
        coerce_mesh::obj::write_atomic(&d.join("stats.jsonl"), self.stats.as_bytes())
            .map_err(|e| SimError::Input(e.to_string()))
    }
}

/// Stacks the per-sample records into the split arrays (every sample must be present).
pub fn merge(dir: &Path) -> Result<()> {
    let meta = read_meta(dir)?;
    let _lock = coerce_mesh::files::FolderLock::acquire(dir, "merge", "coerce data merge")
        .map_err(|e| SimError::Input(e.to_string()))?;
    let n = meta.n_vertices;
    let dofs = meta.dof_names.len();
    for split in SplitName::ALL {
        let count = meta.spec.count(split);
        let mut st = Stacked {
            theta: Vec::with_capacity(count * dofs),
            ..Default::default()
        };
        let mut missing = Vec::new();
        for i in 0..count {
            let Some((rec, figures)) = read_record(dir, split, i, n, dofs)? else {
                missing.push(i);
                continue;
            };
            st.push(&rec, n, dofs);
            let line = serde_json::to_string(&figures).map_err(|e| io_err(dir, e))?;
            st.stats.push_str(&line);
            st.stats.push('\n');
        }
        if !missing.is_empty() {
            return Err(SimError::Input(format!(
                "{}: {} {split} samples missing (first: {:?}); run `coerce data generate` for every shard first",
                dir.display(),
                missing.len(),
                &missing[..missing.len().min(5)]
            )));
        }
        st.write(&dir.join(split.as_str()), count, n, dofs)?;
    }
    Ok(())
}
