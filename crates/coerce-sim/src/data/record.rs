//! Per-sample records: one simulated sample with its rejection loop, written as
//! `samples/SPLIT/IIIIII.npy` (θ, r_T, r̃, frames) and `.json` (its figures).

use super::spec::{mix, DataSpec};
use super::{io_err, npy, SplitName};
use crate::{Result, SampleStats, Scene, SimError};
use coerce_body::{BodyModel, Pose};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Figures of one sample, as stored in `stats.jsonl`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SampleRecord {
    /// Split.
    pub split: SplitName,
    /// Index within the split.
    pub index: usize,
    /// Tries needed (1 = the first pose was accepted).
    pub attempts: usize,
    /// Seed of the accepted pose.
    pub pose_seed: u64,
    /// Wall time of the accepted simulation (s).
    pub seconds: f64,
    /// Simulation figures.
    pub sim: SampleStats,
    /// SHA-256 of the sample's `.npy` record (absent in records written before it was kept):
    /// a record whose bytes no longer match is corrupt, and `generate` makes it again.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub npy_sha256: Option<String>,
}

/// The largest coordinate magnitude (m) a plausible sample holds; beyond it a value is taken
/// for corruption (a garment kilometres away from its body).
pub const MAX_COORDINATE: f64 = 1e3;

/// The largest magnitude of a local frame's entry (unit columns, with round-off).
pub const MAX_FRAME_ENTRY: f64 = 1.0 + 1e-9;

/// The `.npy` and `.json` paths of sample `i` of `split`.
pub(crate) fn sample_paths(dir: &Path, split: SplitName, i: usize) -> (PathBuf, PathBuf) {
    let d = dir.join("samples").join(split.as_str());
    (
        d.join(format!("{i:06}.npy")),
        d.join(format!("{i:06}.json")),
    )
}

/// Length of a per-sample record: θ, r_T, r̃, frames.
fn record_len(n: usize, dofs: usize) -> usize {
    dofs + 3 * n + 3 * n + 9 * n
}

/// Checks a per-sample record and returns its values: the `.json` parses and names this
/// split and index, the `.npy` has the right length, finite and plausible values
/// ([`MAX_COORDINATE`]; frame entries within ±1), and its bytes match the SHA-256 the `.json`
/// recorded. `Ok(None)` if either file is absent; an error says what is wrong.
pub(crate) fn read_record(
    dir: &Path,
    split: SplitName,
    i: usize,
    n: usize,
    dofs: usize,
) -> Result<Option<(Vec<f64>, SampleRecord)>> {
    let (p, jp) = sample_paths(dir, split, i);
    if !p.exists() || !jp.exists() {
        return Ok(None);
    }
    let bad = |what: &Path, msg: String| {
        SimError::Input(format!("{split} sample {i} ({}): {msg}", what.display()))
    };
    let js = std::fs::read_to_string(&jp).map_err(|e| bad(&jp, e.to_string()))?;
    let rec: SampleRecord = serde_json::from_str(js.trim()).map_err(|e| bad(&jp, e.to_string()))?;
    if rec.split != split || rec.index != i {
        return Err(bad(
            &jp,
            format!("names {} sample {}", rec.split, rec.index),
        ));
    }
    let bytes = std::fs::read(&p).map_err(|e| bad(&p, e.to_string()))?;
    if let Some(sha) = &rec.npy_sha256 {
        if *sha != coerce_mesh::files::sha256_hex(&bytes) {
            return Err(bad(
                &p,
                "its bytes do not match the SHA-256 of its .json (corrupted)".into(),
            ));
        }
    }
    let (shape, v) = npy::parse_f64(&p, &bytes).map_err(|e| bad(&p, e.to_string()))?;
    if shape != [record_len(n, dofs)] {
        return Err(bad(
            &p,
            format!(
                "shape {shape:?}, expected [{}] for {n} vertices",
                record_len(n, dofs)
            ),
        ));
    }
    if let Some(k) = v.iter().position(|x| !x.is_finite()) {
        return Err(bad(&p, format!("non-finite value at {k}")));
    }
    let frames_from = dofs + 6 * n;
    if let Some(k) = v.iter().enumerate().position(|(k, x)| {
        let limit = if k >= frames_from {
            MAX_FRAME_ENTRY
        } else {
            MAX_COORDINATE
        };
        x.abs() > limit
    }) {
        return Err(bad(&p, format!("implausible value {} at {k}", v[k])));
    }
    Ok(Some((v, rec)))
}

/// An accepted simulation of one sample.
struct Accepted {
    pose: Pose,
    x: Vec<f64>,
    attempts: usize,
    pose_seed: u64,
    seconds: f64,
    sim: SampleStats,
}

/// Simulates sample `i` of `split` (with rejection: a simulation that fails, penetrates or
/// stretches too far is redone with the next pose, up to [`DataSpec::max_attempts`]) and
/// writes its record. Returns how many simulations were rejected.
pub(crate) fn simulate_one(
    dir: &Path,
    spec: &DataSpec,
    scene: &Scene,
    split: SplitName,
    i: usize,
) -> Result<usize> {
    let g = spec.global_index(split, i) as u64;
    let mut rejected = 0;
    let mut last_err = String::new();
    let tries = spec.max_attempts.max(1);
    for attempt in 0..tries {
        let seed = mix(spec.seed, g, attempt as u64);
        let pose = coerce_body::sampler::sample_pose(&scene.body, seed, spec.pose_scale)
            .map_err(|e| SimError::Input(e.to_string()))?;
        let t = std::time::Instant::now();
        let (x, st) = match scene.simulate(&pose) {
            Ok(r) => r,
            Err(e) => {
                rejected += 1;
                last_err = e.to_string();
                continue;
            }
        };
        let seconds = t.elapsed().as_secs_f64();
        let ok = st.max_penetration <= spec.max_penetration
            && st.max_stretch <= spec.eps + spec.stretch_tolerance
            && x.iter().all(|v| v.is_finite());
        if !ok && attempt + 1 < tries {
            rejected += 1;
            continue;
        }
        if !ok {
            return Err(SimError::Input(format!(
                "{split} sample {i}: no acceptable simulation in {} tries (last: penetration {:.2e} m, stretch {:.4})",
                spec.max_attempts, st.max_penetration, st.max_stretch
            )));
        }
        let acc = Accepted {
            pose,
            x,
            attempts: attempt + 1,
            pose_seed: seed,
            seconds,
            sim: st,
        };
        write_record(dir, scene, split, i, acc)?;
        return Ok(rejected);
    }
    Err(SimError::Input(format!(
        "{split} sample {i}: every simulation failed in {} tries (last: {last_err})",
        spec.max_attempts
    )))
}

/// Writes the record of an accepted sample: its figures, then its arrays (θ, r_T, and the
/// embedding's r̃ and frames in its pose).
fn write_record(dir: &Path, scene: &Scene, split: SplitName, i: usize, a: Accepted) -> Result<()> {
    let bv = scene
        .body
        .skin(&a.pose)
        .map_err(|e| SimError::Input(e.to_string()))?;
    let faces = scene.body.faces();
    let rt = scene.outfit.embedding.positions(&bv, faces);
    let frames = scene.outfit.embedding.frames(&bv, faces);
    let mut rec = a.pose.0.clone();
    rec.extend_from_slice(&a.x);
    rec.extend_from_slice(&rt);
    rec.extend(coerce_body::Embedding::frames_row_major(&frames));
    let bytes = npy::f64_bytes(&[rec.len()], &rec);
    let (np, jp) = sample_paths(dir, split, i);
    let r = SampleRecord {
        split,
        index: i,
        attempts: a.attempts,
        pose_seed: a.pose_seed,
        seconds: a.seconds,
        sim: a.sim,
        npy_sha256: Some(coerce_mesh::files::sha256_hex(&bytes)),
    };
    let js = serde_json::to_string(&r).map_err(|e| io_err(&jp, e))?;
    // the arrays first, then the figures that vouch for them: a record is done when both are
    coerce_mesh::obj::write_atomic(&np, &bytes).map_err(|e| SimError::Input(e.to_string()))?;
    coerce_mesh::obj::write_atomic(&jp, js.as_bytes()).map_err(|e| SimError::Input(e.to_string()))
}
