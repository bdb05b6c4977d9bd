//! Verifying a data-set folder (`coerce data verify`): every per-sample record, the merged
//! split arrays, and their agreement.

use super::load::DataSet;
use super::record::read_record;
use super::spec::read_meta;
use super::SplitName;
use crate::Result;
use serde::Serialize;
use std::path::Path;

/// What [`verify`] found.
#[derive(Clone, Debug, Default, Serialize)]
pub struct VerifyReport {
    /// Per-sample records that passed every check.
    pub records_ok: usize,
    /// Per-sample records absent (a folder merged elsewhere may hold none).
    pub records_missing: usize,
    /// Per-sample records rejected, with why (`generate` makes these again).
    pub records_bad: Vec<String>,
    /// Whether the merged split arrays load (every shape, range and line checked).
    pub merged_ok: bool,
    /// Why they do not, when they do not.
    pub merged_error: Option<String>,
    /// Largest `|d_local − framesᵀ (r_T − r̃)|` (m) over the merged samples (when they load).
    pub max_d_local_mismatch: f64,
    /// Merged samples whose arrays differ from their per-sample record.
    pub merged_differs: Vec<String>,
}

impl VerifyReport {
    /// Whether the folder is a complete, consistent data set.
    pub fn ok(&self) -> bool {
        self.records_bad.is_empty()
            && self.merged_ok
            && self.merged_differs.is_empty()
            && self.max_d_local_mismatch <= 1e-9
    }
}

/// Checks the data set in `dir`: `meta.json` must parse (an error otherwise); every
/// per-sample record and the merged arrays are checked and the findings reported.
pub fn verify(dir: &Path) -> Result<VerifyReport> {
    let meta = read_meta(dir)?;
    let (n, dofs) = (meta.n_vertices, meta.dof_names.len());
    let mut rep = VerifyReport::default();
    let mut records = Vec::new();
    for split in SplitName::ALL {
        for i in 0..meta.spec.count(split) {
            match read_record(dir, split, i, n, dofs) {
                Ok(Some((v, _))) => {
                    rep.records_ok += 1;
                    records.push((split, i, Some(v)));
                }
                Ok(None) => {
                    rep.records_missing += 1;
                    records.push((split, i, None));
                }
                Err(e) => {
                    rep.records_bad.push(e.to_string());
                    records.push((split, i, None));
                }
            }
        }
    }
    match DataSet::load(dir) {
        Ok(ds) => {
            rep.merged_ok = true;
            for (split, i, rec) in &records {
                let sp = ds.split(*split);
                let (off, th) = (3 * n * i, dofs * i);
                let mut worst = 0.0f64;
                for v in 0..n {
                    let f = &sp.frames[9 * (n * i + v)..9 * (n * i + v) + 9];
                    for c in 0..3 {
                        let d: f64 = (0..3)
                            .map(|r| {
                                let k = off + 3 * v + r;
                                f[3 * r + c] * (sp.r_t[k] - sp.r_tilde[k])
                            })
                            .sum();
                        worst = worst.max((d - sp.d_local[off + 3 * v + c]).abs());
                    }
                }
                rep.max_d_local_mismatch = rep.max_d_local_mismatch.max(worst);
                let Some(rec) = rec else { continue };
                let merged = [
                    &sp.theta[th..th + dofs],
                    &sp.r_t[off..off + 3 * n],
                    &sp.r_tilde[off..off + 3 * n],
                    &sp.frames[3 * off..3 * off + 9 * n],
                ]
                .concat();
                if merged != *rec {
                    rep.merged_differs.push(format!("{split} sample {i}"));
                }
            }
        }
        Err(e) => rep.merged_error = Some(e.to_string()),
    }
    Ok(rep)
}
