//! Loading a merged data set, every array checked.

use super::record::{SampleRecord, MAX_COORDINATE, MAX_FRAME_ENTRY};
use super::spec::{read_meta, Meta};
use super::{io_err, npy, SplitName};
use crate::{Result, SimError};
use std::path::Path;

/// One split in memory.
#[derive(Clone, Debug)]
pub struct Split {
    /// Samples.
    pub len: usize,
    /// θ, `len × D`.
    pub theta: Vec<f64>,
    /// Ground truth, `len × 3n`.
    pub r_t: Vec<f64>,
    /// Skinned reference, `len × 3n`.
    pub r_tilde: Vec<f64>,
    /// Frames, `len × 9n` (row-major 3×3 per vertex, columns t₁, t₂, n).
    pub frames: Vec<f64>,
    /// Local displacements, `len × 3n`.
    pub d_local: Vec<f64>,
    /// Per-sample figures.
    pub stats: Vec<SampleRecord>,
}

/// A merged data set in memory.
#[derive(Clone, Debug)]
pub struct DataSet {
    /// `meta.json`.
    pub meta: Meta,
    /// Triangles.
    pub faces: Vec<[usize; 3]>,
    /// Pattern coordinates per face corner.
    pub corner_uv: Vec<[[f64; 2]; 3]>,
    /// Panel per face.
    pub face_panel: Vec<usize>,
    /// Pressed-flat rest positions.
    pub rest_positions: Vec<f64>,
    /// Masses.
    pub masses: Vec<f64>,
    /// Train, val, test (in [`SplitName::ALL`] order).
    pub splits: [Split; 3],
}

/// A float array of shape `want`, every value finite and at most `limit` in magnitude (an
/// error names the file and the first bad sample, the array's first axis).
fn bounded(p: &Path, want: &[usize], limit: f64) -> Result<Vec<f64>> {
    let v = floats(p, want)?;
    let per = want[1..].iter().product::<usize>().max(1);
    if let Some(k) = v.iter().position(|x| x.abs() > limit) {
        return Err(io_err(
            p,
            format!(
                "implausible value {} in sample (row) {} (beyond ±{limit}): corrupted?",
                v[k],
                k / per
            ),
        ));
    }
    Ok(v)
}

/// A float array of shape `want`, every value finite (an error names the file and the first
/// bad sample, the array's first axis).
fn floats(p: &Path, want: &[usize]) -> Result<Vec<f64>> {
    let (shape, v) = npy::read_f64(p).map_err(|e| SimError::Input(e.to_string()))?;
    if shape != want {
        return Err(io_err(p, format!("shape {shape:?}, expected {want:?}")));
    }
    let per = want[1..].iter().product::<usize>().max(1);
    if let Some(k) = v.iter().position(|x| !x.is_finite()) {
        return Err(io_err(
            p,
            format!("non-finite value in sample (row) {}", k / per),
        ));
    }
    Ok(v)
}

/// An integer array of shape `want`.
fn ints(p: &Path, want: &[usize]) -> Result<Vec<i64>> {
    let (shape, v) = npy::read_i64(p).map_err(|e| SimError::Input(e.to_string()))?;
    if shape != want {
        return Err(io_err(p, format!("shape {shape:?}, expected {want:?}")));
    }
    Ok(v)
}

impl DataSet {
    /// Loads a merged data set, checking every array's shape and finiteness; an error names
    /// the file and, for sample arrays, the first bad sample.
    pub fn load(dir: &Path) -> Result<DataSet> {
        let meta = read_meta(dir)?;
        let (n, nf) = (meta.n_vertices, meta.n_faces);
        let m = dir.join("mesh");
        let fv = ints(&m.join("faces.npy"), &[nf, 3])?;
        if fv.iter().any(|&v| v < 0 || v as usize >= n) {
            return Err(io_err(&m.join("faces.npy"), "vertex index out of range"));
        }
        let faces = fv
            .chunks_exact(3)
            .map(|c| [c[0] as usize, c[1] as usize, c[2] as usize])
            .collect();
        let cuv = floats(&m.join("corner_uv.npy"), &[nf, 3, 2])?;
        let corner_uv = cuv
            .chunks_exact(6)
            .map(|c| [[c[0], c[1]], [c[2], c[3]], [c[4], c[5]]])
            .collect();
        let face_panel = ints(&m.join("face_panel.npy"), &[nf])?
            .into_iter()
            .map(|p| p.max(0) as usize)
            .collect();
        let rest_positions = bounded(&m.join("rest_positions.npy"), &[n, 3], MAX_COORDINATE)?;
        let mp = m.join("masses.npy");
        let masses = bounded(&mp, &[n], MAX_COORDINATE)?;
        if let Some(k) = masses.iter().position(|&w| !(w > 0.0)) {
            return Err(io_err(&mp, format!("vertex {k} has mass {}", masses[k])));
        }
        Ok(DataSet {
            splits: [
                load_split(dir, &meta, SplitName::Train)?,
                load_split(dir, &meta, SplitName::Val)?,
                load_split(dir, &meta, SplitName::Test)?,
            ],
            meta,
            faces,
            corner_uv,
            face_panel,
            rest_positions,
            masses,
        })
    }

    /// A fingerprint of what the data set is ([`super::fingerprint`] of its `meta.json`
    /// content: garment, body, counts, seed, simulator): a run's checkpoint records it, and a
    /// resume on another data set is refused.
    pub fn fingerprint(&self) -> String {
        super::fingerprint(&serde_json::to_string(&self.meta).unwrap_or_default())
    }

    /// The split `name`.
    pub fn split(&self, name: SplitName) -> &Split {
        &self.splits[name.index()]
    }
}

/// One split's arrays and `stats.jsonl`.
fn load_split(dir: &Path, meta: &Meta, split: SplitName) -> Result<Split> {
    let (n, dofs) = (meta.n_vertices, meta.dof_names.len());
    let d = dir.join(split.as_str());
    let c = meta.spec.count(split);
    let sp = d.join("stats.jsonl");
    let txt = std::fs::read_to_string(&sp).map_err(|e| io_err(&sp, e))?;
    let stats = txt
        .lines()
        .enumerate()
        .map(|(k, l)| {
            serde_json::from_str(l).map_err(|e| io_err(&sp, format!("line {}: {e}", k + 1)))
        })
        .collect::<Result<Vec<SampleRecord>>>()?;
    if stats.len() != c {
        return Err(io_err(
            &sp,
            format!("{} lines for {c} samples", stats.len()),
        ));
    }
    if let Some(k) = (0..c).find(|&k| stats[k].split != split || stats[k].index != k) {
        return Err(io_err(
            &sp,
            format!(
                "line {} is {} sample {}",
                k + 1,
                stats[k].split,
                stats[k].index
            ),
        ));
    }
    let pos = |f: &str| bounded(&d.join(f), &[c, n, 3], MAX_COORDINATE);
    Ok(Split {
        len: c,
        theta: bounded(&d.join("theta.npy"), &[c, dofs], MAX_COORDINATE)?,
        r_t: pos("r_T.npy")?,
        r_tilde: pos("r_tilde.npy")?,
        frames: bounded(&d.join("frames.npy"), &[c, n, 3, 3], MAX_FRAME_ENTRY)?,
        d_local: pos("d_local.npy")?,
        stats,
    })
}
