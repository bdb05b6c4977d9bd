//! Generating a data set: sharded, resumable, in parallel over samples, deterministic.

use super::mesh_files::write_mesh;
use super::record::{read_record, simulate_one};
use super::spec::{scene, DataSpec};
use super::SplitName;
use crate::{Result, Scene, SimError};
use coerce_body::BodyModel;
use rayon::prelude::*;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};

/// Which part of a data set one call of [`generate`] makes, and when it gives up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GenerateOptions {
    /// This shard's index (0-based). Default 0.
    pub shard: usize,
    /// Number of shards: shard `s` makes the samples of global index `g ≡ s mod shards`.
    /// Default 1.
    pub shards: usize,
    /// Failures without any success after which the job stops, rather than spending every
    /// remaining sample's tries on a hopeless setting. Default 8.
    pub fail_fast: usize,
}

impl Default for GenerateOptions {
    fn default() -> Self {
        GenerateOptions {
            shard: 0,
            shards: 1,
            fail_fast: 8,
        }
    }
}

/// What one call of [`generate`] did.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct GenerateReport {
    /// Samples simulated now.
    pub simulated: usize,
    /// Samples found done and skipped.
    pub skipped: usize,
    /// Simulations rejected (penetration or stretch) and redone with another pose.
    pub rejected: usize,
    /// Wall time (s).
    pub seconds: f64,
}

/// Writes `meta.json` and `mesh/` of `spec` into `dir` (the neutral drape computed, or reused
/// when `dir` has it) and simulates nothing: a folder to seed shard folders with, so that no
/// shard computes the drape again (shards on other machines copy it before they start).
pub fn prepare(dir: &Path, spec: &DataSpec) -> Result<()> {
    spec.validate()?;
    let _lock = coerce_mesh::files::FolderLock::acquire(
        dir,
        "prepare",
        "coerce data generate --prepare-only",
    )
    .map_err(|e| SimError::Input(e.to_string()))?;
    let scene = scene(dir, spec)?;
    write_mesh(dir, spec, &scene)
}

/// Generates the samples of shard `opts.shard` of `opts.shards` (train then val then test)
/// into `dir`, skipping finished ones, in parallel over samples. `progress(done, total)` is
/// called after each sample. Same spec, same files, whatever the sharding or the
/// interruptions. A sample that cannot be simulated acceptably does not stop the others: the
/// job finishes what it can and then reports every failed sample (a rerun retries them),
/// unless nothing works ([`GenerateOptions::fail_fast`]).
pub fn generate(
    dir: &Path,
    spec: &DataSpec,
    opts: GenerateOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<GenerateReport> {
    spec.validate()?;
    let (shard, shards) = (opts.shard, opts.shards);
    if shards == 0 || shard >= shards {
        return Err(SimError::Input(format!("shard {shard} of {shards}")));
    }
    let t = std::time::Instant::now();
    let _lock = coerce_mesh::files::FolderLock::acquire(
        dir,
        &format!("generate-{shard}-of-{shards}"),
        &format!("coerce data generate, shard {shard} of {shards}"),
    )
    .map_err(|e| SimError::Input(e.to_string()))?;
    let scene = scene(dir, spec)?;
    write_mesh(dir, spec, &scene)?;
    let (todo, skipped) = pending(dir, spec, &scene, (shard, shards));
    let total = todo.len();
    let rejected = simulate_all(dir, spec, &scene, &todo, opts.fail_fast, progress)?;
    super::gather::mark_finished(dir, shard, shards, skipped + total)?;
    Ok(GenerateReport {
        simulated: total,
        skipped,
        rejected,
        seconds: t.elapsed().as_secs_f64(),
    })
}

/// The samples of this shard still to simulate (absent, truncated or corrupt records, see
/// `read_record`), and how many are already written.
fn pending(
    dir: &Path,
    spec: &DataSpec,
    scene: &Scene,
    (shard, shards): (usize, usize),
) -> (Vec<(SplitName, usize)>, usize) {
    let n = scene.garment.n_vertices;
    let dofs = scene.body.skeleton().dofs.len();
    let mut todo = Vec::new();
    let mut skipped = 0;
    for split in SplitName::ALL {
        for i in 0..spec.count(split) {
            if spec.global_index(split, i) % shards != shard {
                continue;
            }
            match read_record(dir, split, i, n, dofs) {
                Ok(Some(_)) => skipped += 1,
                _ => todo.push((split, i)),
            }
        }
    }
    (todo, skipped)
}

/// Simulates `todo` in parallel, reporting each finished sample to `progress`; returns the
/// rejected simulations redone with another pose, summed. Stops trying once the first
/// `fail_fast` samples all failed; any failure is an error naming up to five (the others are
/// written).
fn simulate_all(
    dir: &Path,
    spec: &DataSpec,
    scene: &Scene,
    todo: &[(SplitName, usize)],
    fail_fast: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<usize> {
    let total = todo.len();
    let (done, ok, bad) = (
        AtomicUsize::new(0),
        AtomicUsize::new(0),
        AtomicUsize::new(0),
    );
    let hopeless = || ok.load(Relaxed) == 0 && bad.load(Relaxed) >= fail_fast;
    let results: Vec<Result<usize>> = todo
        .par_iter()
        .map(|&(split, i)| {
            if hopeless() {
                return Err(SimError::Input(format!("{split} sample {i}: not tried")));
            }
            let r = simulate_one(dir, spec, scene, split, i);
            if r.is_ok() { &ok } else { &bad }.fetch_add(1, Relaxed);
            progress(done.fetch_add(1, Relaxed) + 1, total);
            r
        })
        .collect();
    if hopeless() {
        let first = results
            .iter()
            .find_map(|r| r.as_ref().err())
            .map(|e| e.to_string())
            .unwrap_or_default();
        return Err(SimError::Input(format!(
            "stopped: the first {} samples simulated all failed, none succeeded (first: {first})",
            bad.load(Relaxed)
        )));
    }
    let failures: Vec<String> = results
        .iter()
        .filter_map(|r| r.as_ref().err().map(|e| e.to_string()))
        .collect();
    if !failures.is_empty() {
        return Err(SimError::Input(format!(
            "{} of {total} samples failed (the others are written; a rerun retries these): {}",
            failures.len(),
            failures[..failures.len().min(5)].join("; ")
        )));
    }
    Ok(results.into_iter().map(|r| r.unwrap_or(0)).sum())
}
