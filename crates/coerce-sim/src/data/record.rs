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
}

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

/// Checks a per-sample record: right length, finite. `Ok(None)` if absent.
pub(crate) fn read_record(
    dir: &Path,
    split: SplitName,
    i: usize,
    n: usize,
    dofs: usize,
) -> Result<Option<Vec<f64>>> {
    let (p, _) = sample_paths(dir, split, i);
    if !p.exists() {
        return Ok(None);
    }
    let (shape, v) =
        npy::read_f64(&p).map_err(|e| SimError::Input(format!("{split} sample {i}: {e}")))?;
    if shape != [record_len(n, dofs)] {
        return Err(SimError::Input(format!(
            "{split} sample {i} ({}): shape {shape:?}, expected [{}] for {n} vertices",
            p.display(),
            record_len(n, dofs)
        )));
    }
    if let Some(k) = v.iter().position(|x| !x.is_finite()) {
        return Err(SimError::Input(format!(
            "{split} sample {i} ({}): non-finite value at {k}",
            p.display()
        )));
    }
    Ok(Some(v))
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
    let (np, jp) = sample_paths(dir, split, i);
    let r = SampleRecord {
        split,
        index: i,
        attempts: a.attempts,
        pose_seed: a.pose_seed,
        seconds: a.seconds,
        sim: a.sim,
    };
    let js = serde_json::to_string(&r).map_err(|e| io_err(&jp, e))?;
    coerce_mesh::obj::write_atomic(&jp, js.as_bytes())
        .map_err(|e| SimError::Input(e.to_string()))?;
    npy::write_f64(&np, &[rec.len()], &rec).map_err(|e| SimError::Input(e.to_string()))
}
