//! The ground-truth data set: generation (sharded, resumable, deterministic by seed), merging,
//! loading and statistics (Issue 5).
//!
//! # On-disk format (version 1)
//!
//! Everything is NumPy `.npy` (little-endian `<f8` / `<i8`, C order) or JSON, readable
//! without this code (`numpy.load`). Units are metres and radians. `n` vertices, `F` faces,
//! `E` edges, `D` pose degrees of freedom.
//!
//! ```text
//! DIR/meta.json                 what was generated: garment, counts, seed, parameters, DOF names,
//!                               simulator fingerprint
//! DIR/mesh/faces.npy            (F, 3) int64   triangles (vertex indices)
//! DIR/mesh/corner_uv.npy        (F, 3, 2)      pattern-space coordinates (m) of each face corner
//! DIR/mesh/face_panel.npy       (F,) int64     panel of each face (0 front, 1 back)
//! DIR/mesh/vertex_uv.npy        (n, 2)         pattern coordinates of each vertex (first panel)
//! DIR/mesh/rest_positions.npy   (n, 3)         the pattern pressed flat: reproduces every rest length
//! DIR/mesh/edges.npy            (E, 2) int64   sorted unique edges
//! DIR/mesh/rest_lengths.npy     (E,)           rest lengths (from the pattern)
//! DIR/mesh/masses.npy           (n,)           lumped masses (kg)
//! DIR/mesh/drape.npy            (n, 3)         the neutral drape (the embedding's reference)
//! DIR/mesh/rest.obj, drape.obj  the same meshes as OBJ, with the pattern as `vt`
//! DIR/{train,val,test}/theta.npy    (N, D)       joint angles θ
//! DIR/{train,val,test}/r_T.npy      (N, n, 3)    simulated positions (the ground truth)
//! DIR/{train,val,test}/r_tilde.npy  (N, n, 3)    skinned reference r̃(θ) (embedding of the drape)
//! DIR/{train,val,test}/frames.npy   (N, n, 3, 3) local frames: columns t₁, t₂, n
//! DIR/{train,val,test}/d_local.npy  (N, n, 3)    displacements (Δu, Δv, Δn) = framesᵀ (r_T − r̃)
//! DIR/{train,val,test}/stats.jsonl  one line of simulation figures per sample
//! DIR/samples/SPLIT/IIIIII.npy      per-sample records before merging (internal)
//! ```
//!
//! So `r_T = r_tilde + frames @ d_local` per vertex.

pub mod npy;

use crate::{Result, SampleParams, SampleStats, Scene, SimError, SimParams};
use coerce_body::placement::TSHIRT_HEM;
use coerce_body::{BodyModel, Pose, ProceduralBody};
use coerce_mesh::garment::{tshirt, Garment, TShirtPreset};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The three splits.
pub const SPLITS: [&str; 3] = ["train", "val", "test"];

/// Accepted excess stretch over ε at the end of a sample (the Gauss–Seidel limiter's
/// convergence: 1e-4 of a 2 cm edge is 2 µm).
pub const STRETCH_TOLERANCE: f64 = 1e-4;

/// Failures without any success after which [`generate`] stops.
pub const FAIL_FAST: usize = 8;

/// Format version written to `meta.json`.
pub const FORMAT_VERSION: u32 = 1;

/// What to generate.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct DataSpec {
    /// Garment preset (`paper` or `coarse`).
    pub garment: String,
    /// Training samples.
    pub train: usize,
    /// Validation samples.
    pub val: usize,
    /// Test samples.
    pub test: usize,
    /// Seed of the pose sampler.
    pub seed: u64,
    /// Fraction of every joint range the poses are drawn from.
    pub pose_scale: f64,
    /// Edge length of the body mesh (m).
    pub body_resolution: f64,
    /// Strain limit ε of the ground truth.
    pub eps: f64,
    /// Largest accepted penetration (m) at the end of a sample.
    pub max_penetration: f64,
    /// Tries per sample (a rejected simulation is redone with the next pose).
    pub max_attempts: usize,
    /// How each sample is driven and settled.
    pub sample: SampleParams,
}

impl DataSpec {
    /// The `paper` data set: the paper's shirt, 1000 / 200 / 200 samples.
    pub fn paper() -> Self {
        DataSpec {
            garment: "paper".into(),
            train: 1000,
            val: 200,
            test: 200,
            seed: 0,
            pose_scale: 0.45,
            body_resolution: 0.012,
            eps: 0.1,
            max_penetration: 1e-3,
            max_attempts: 4,
            sample: SampleParams::default(),
        }
    }

    /// The small `demo` data set: the coarse shirt, 40 / 10 / 10 samples.
    pub fn demo() -> Self {
        DataSpec {
            garment: "coarse".into(),
            train: 40,
            val: 10,
            test: 10,
            ..Self::paper()
        }
    }

    /// Number of samples of a split.
    pub fn count(&self, split: &str) -> usize {
        match split {
            "train" => self.train,
            "val" => self.val,
            _ => self.test,
        }
    }

    /// Global index of sample `i` of `split` (train, then val, then test).
    pub fn global_index(&self, split: &str, i: usize) -> usize {
        match split {
            "train" => i,
            "val" => self.train + i,
            _ => self.train + self.val + i,
        }
    }
}

/// The contents of `meta.json`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Meta {
    /// `"coerce-data"`.
    pub format: String,
    /// [`FORMAT_VERSION`].
    pub version: u32,
    /// What was asked for.
    pub spec: DataSpec,
    /// Vertices of the garment.
    pub n_vertices: usize,
    /// Faces of the garment.
    pub n_faces: usize,
    /// Pose degrees of freedom.
    pub dof_names: Vec<String>,
    /// Fingerprint of the simulator parameters the samples were made with
    /// ([`simulator_fingerprint`]); empty in data sets from before it was recorded.
    #[serde(default)]
    pub simulator: String,
}

/// A fingerprint (FNV-1a of their printed form) of simulator parameters: a resumed or sharded
/// job refuses to add samples made with other parameters to a data set.
pub fn simulator_fingerprint(p: &SimParams) -> String {
    fingerprint(&format!("{p:?}"))
}

/// FNV-1a of `text`, as 16 hex digits: a cheap, stable key for "made from the same inputs".
pub fn fingerprint(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

fn io_err(path: &Path, e: impl std::fmt::Display) -> SimError {
    SimError::Input(format!("{}: {e}", path.display()))
}

/// splitmix64: the pose seed of a sample from the data-set seed, its global index and try.
fn mix(seed: u64, index: u64, attempt: u64) -> u64 {
    let mut z = seed
        ^ index.wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ attempt.wrapping_mul(0xD1B5_4A32_D192_ED03);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The garment of a preset name.
pub fn garment(name: &str) -> Result<Garment> {
    let p = TShirtPreset::parse(name)
        .ok_or_else(|| SimError::Input(format!("unknown garment {name:?} (paper, coarse)")))?;
    tshirt(p).map_err(|e| SimError::Input(e.to_string()))
}

/// The scene of a data set (the drape reused from `DIR/mesh/drape.npy` when present).
pub fn scene(dir: &Path, spec: &DataSpec) -> Result<Scene> {
    let g = garment(&spec.garment)?;
    let body =
        ProceduralBody::new(spec.body_resolution).map_err(|e| SimError::Input(e.to_string()))?;
    let drape_path = dir.join("mesh/drape.npy");
    let drape = if drape_path.exists() {
        let (shape, d) = npy::read_f64(&drape_path).map_err(|e| io_err(&drape_path, e))?;
        if shape != [g.n_vertices, 3] {
            return Err(io_err(
                &drape_path,
                format!("shape {shape:?}, the garment has {} vertices", g.n_vertices),
            ));
        }
        Some(d)
    } else {
        None
    };
    let sim = SimParams {
        eps: spec.eps,
        ..SimParams::default()
    };
    Scene::new(body, g, TSHIRT_HEM, sim, spec.sample.clone(), drape)
}

/// Writes `meta.json` and `mesh/` (once; checks that an existing `meta.json` matches).
pub fn write_mesh(dir: &Path, spec: &DataSpec, scene: &Scene) -> Result<()> {
    let meta_path = dir.join("meta.json");
    if meta_path.exists() {
        let m = read_meta(dir)?;
        if m.spec != *spec {
            return Err(SimError::Input(format!(
                "{} was generated with {:?}, not {:?}: use another --out",
                meta_path.display(),
                m.spec,
                spec
            )));
        }
        let fp = simulator_fingerprint(&scene.sim.params);
        if !m.simulator.is_empty() && m.simulator != fp {
            return Err(SimError::Input(format!(
                "{} was generated by a simulator with other parameters (fingerprint {}, this one {fp}): use another --out",
                meta_path.display(),
                m.simulator
            )));
        }
    }
    let g = &scene.garment;
    let n = g.n_vertices;
    let m = dir.join("mesh");
    let w = |name: &str, shape: &[usize], d: &[f64]| {
        npy::write_f64(&m.join(name), shape, d).map_err(|e| SimError::Input(e.to_string()))
    };
    let wi = |name: &str, shape: &[usize], d: &[i64]| {
        npy::write_i64(&m.join(name), shape, d).map_err(|e| SimError::Input(e.to_string()))
    };
    let nf = g.faces.len();
    wi(
        "faces.npy",
        &[nf, 3],
        &g.faces
            .iter()
            .flatten()
            .map(|&v| v as i64)
            .collect::<Vec<_>>(),
    )?;
    let cuv: Vec<f64> = g.corner_uv.iter().flatten().flatten().copied().collect();
    w("corner_uv.npy", &[nf, 3, 2], &cuv)?;
    wi(
        "face_panel.npy",
        &[nf],
        &g.face_panel.iter().map(|&p| p as i64).collect::<Vec<_>>(),
    )?;
    let mut vuv = vec![0.0; 2 * n];
    let mut seen = vec![false; n];
    for (f, t) in g.faces.iter().enumerate() {
        for c in 0..3 {
            if !seen[t[c]] {
                seen[t[c]] = true;
                vuv[2 * t[c]] = g.corner_uv[f][c][0];
                vuv[2 * t[c] + 1] = g.corner_uv[f][c][1];
            }
        }
    }
    w("vertex_uv.npy", &[n, 2], &vuv)?;
    let flat = g.pressed_flat_positions();
    w("rest_positions.npy", &[n, 3], &flat)?;
    let ne = scene.topo.edges.len();
    wi(
        "edges.npy",
        &[ne, 2],
        &scene
            .topo
            .edges
            .iter()
            .flatten()
            .map(|&v| v as i64)
            .collect::<Vec<_>>(),
    )?;
    w("rest_lengths.npy", &[ne], &scene.rest.edge_lengths)?;
    w("masses.npy", &[n], &scene.masses)?;
    w("drape.npy", &[n, 3], scene.drape())?;
    for (name, x) in [("rest.obj", &flat[..]), ("drape.obj", scene.drape())] {
        coerce_mesh::obj::write_obj(m.join(name), &g.obj_data(x))
            .map_err(|e| SimError::Input(e.to_string()))?;
    }
    let meta = Meta {
        format: "coerce-data".into(),
        version: FORMAT_VERSION,
        spec: spec.clone(),
        n_vertices: n,
        n_faces: nf,
        simulator: simulator_fingerprint(&scene.sim.params),
        dof_names: scene
            .body
            .skeleton()
            .dofs
            .iter()
            .map(|d| d.name.to_string())
            .collect(),
    };
    let js = serde_json::to_string_pretty(&meta).map_err(|e| io_err(&meta_path, e))?;
    coerce_mesh::obj::write_atomic(&meta_path, js.as_bytes())
        .map_err(|e| SimError::Input(e.to_string()))
}

/// Reads `DIR/meta.json`.
pub fn read_meta(dir: &Path) -> Result<Meta> {
    let p = dir.join("meta.json");
    let s = std::fs::read_to_string(&p).map_err(|e| io_err(&p, e))?;
    let m: Meta = serde_json::from_str(&s).map_err(|e| io_err(&p, e))?;
    if m.format != "coerce-data" || m.version != FORMAT_VERSION {
        return Err(io_err(
            &p,
            format!(
                "format {} version {}, expected coerce-data {FORMAT_VERSION}",
                m.format, m.version
            ),
        ));
    }
    Ok(m)
}

/// Figures of one sample, as stored in `stats.jsonl`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SampleRecord {
    /// Split.
    pub split: String,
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

fn sample_paths(dir: &Path, split: &str, i: usize) -> (PathBuf, PathBuf) {
    let d = dir.join("samples").join(split);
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
fn read_record(
    dir: &Path,
    split: &str,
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

/// What one call of [`generate`] did.
#[derive(Clone, Debug, Default)]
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

/// Simulates one sample (with rejection) and writes its record.
fn simulate_one(
    dir: &Path,
    spec: &DataSpec,
    scene: &Scene,
    split: &str,
    i: usize,
) -> Result<usize> {
    let g = spec.global_index(split, i) as u64;
    let mut rejected = 0;
    let mut last_err = String::new();
    for attempt in 0..spec.max_attempts.max(1) {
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
        let secs = t.elapsed().as_secs_f64();
        let ok = st.max_penetration <= spec.max_penetration
            && st.max_stretch <= spec.eps + STRETCH_TOLERANCE
            && x.iter().all(|v| v.is_finite());
        if !ok && attempt + 1 < spec.max_attempts.max(1) {
            rejected += 1;
            continue;
        }
        if !ok {
            return Err(SimError::Input(format!(
                "{split} sample {i}: no acceptable simulation in {} tries (last: penetration {:.2e} m, stretch {:.4})",
                spec.max_attempts, st.max_penetration, st.max_stretch
            )));
        }
        write_record(dir, scene, split, i, &pose, &x, attempt + 1, seed, secs, st)?;
        return Ok(rejected);
    }
    Err(SimError::Input(format!(
        "{split} sample {i}: every simulation failed in {} tries (last: {last_err})",
        spec.max_attempts
    )))
}

#[allow(clippy::too_many_arguments)]
fn write_record(
    dir: &Path,
    scene: &Scene,
    split: &str,
    i: usize,
    pose: &Pose,
    x: &[f64],
    attempts: usize,
    pose_seed: u64,
    seconds: f64,
    sim: SampleStats,
) -> Result<()> {
    let bv = scene
        .body
        .skin(pose)
        .map_err(|e| SimError::Input(e.to_string()))?;
    let faces = scene.body.faces();
    let rt = scene.outfit.embedding.positions(&bv, faces);
    let frames = scene.outfit.embedding.frames(&bv, faces);
    let mut rec = pose.0.clone();
    rec.extend_from_slice(x);
    rec.extend_from_slice(&rt);
    rec.extend(coerce_body::Embedding::frames_row_major(&frames));
    let (np, jp) = sample_paths(dir, split, i);
    let r = SampleRecord {
        split: split.into(),
        index: i,
        attempts,
        pose_seed,
        seconds,
        sim,
    };
    let js = serde_json::to_string(&r).map_err(|e| io_err(&jp, e))?;
    coerce_mesh::obj::write_atomic(&jp, js.as_bytes())
        .map_err(|e| SimError::Input(e.to_string()))?;
    npy::write_f64(&np, &[rec.len()], &rec).map_err(|e| SimError::Input(e.to_string()))
}

/// Generates the samples of shard `shard` of `shards` (global indices `g ≡ shard mod
/// shards`, train then val then test) into `dir`, skipping finished ones, in parallel over
/// samples. `progress(done, total)` is called after each sample. Same spec, same files,
/// whatever the sharding or the interruptions.
pub fn generate(
    dir: &Path,
    spec: &DataSpec,
    shard: usize,
    shards: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<GenerateReport> {
    if shards == 0 || shard >= shards {
        return Err(SimError::Input(format!("shard {shard} of {shards}")));
    }
    let t = std::time::Instant::now();
    let scene = scene(dir, spec)?;
    write_mesh(dir, spec, &scene)?;
    let n = scene.garment.n_vertices;
    let dofs = scene.body.skeleton().dofs.len();
    let mut todo = Vec::new();
    let mut skipped = 0;
    for split in SPLITS {
        for i in 0..spec.count(split) {
            if spec.global_index(split, i) % shards != shard {
                continue;
            }
            match read_record(dir, split, i, n, dofs) {
                Ok(Some(_)) => skipped += 1,
                // absent, truncated or corrupt: (re)simulate
                _ => todo.push((split, i)),
            }
        }
    }
    let total = todo.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    // a sample that cannot be simulated acceptably does not stop the others: the job
    // finishes what it can and then reports every failed sample (a rerun retries them)
    // … unless nothing works: after FAIL_FAST failures without a single success the job
    // stops, rather than spending every remaining sample's tries on a hopeless setting
    use std::sync::atomic::Ordering::Relaxed;
    let (ok, bad) = (
        std::sync::atomic::AtomicUsize::new(0),
        std::sync::atomic::AtomicUsize::new(0),
    );
    let results: Vec<Result<usize>> = todo
        .par_iter()
        .map(|&(split, i)| {
            if ok.load(Relaxed) == 0 && bad.load(Relaxed) >= FAIL_FAST {
                return Err(SimError::Input(format!("{split} sample {i}: not tried")));
            }
            let r = simulate_one(dir, spec, &scene, split, i);
            if r.is_ok() { &ok } else { &bad }.fetch_add(1, Relaxed);
            let d = done.fetch_add(1, Relaxed) + 1;
            progress(d, total);
            r
        })
        .collect();
    if ok.load(Relaxed) == 0 && bad.load(Relaxed) >= FAIL_FAST {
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
    let rejected: Vec<usize> = results.into_iter().map(|r| r.unwrap_or(0)).collect();
    Ok(GenerateReport {
        simulated: total,
        skipped,
        rejected: rejected.iter().sum(),
        seconds: t.elapsed().as_secs_f64(),
    })
}

/// Stacks the per-sample records into the split arrays (every sample must be present).
pub fn merge(dir: &Path) -> Result<()> {
    let meta = read_meta(dir)?;
    let n = meta.n_vertices;
    let dofs = meta.dof_names.len();
    for split in SPLITS {
        let count = meta.spec.count(split);
        let mut theta = Vec::with_capacity(count * dofs);
        let (mut rt, mut rtil, mut fr, mut dl) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let mut stats = String::new();
        let mut missing = Vec::new();
        for i in 0..count {
            let Some(rec) = read_record(dir, split, i, n, dofs)? else {
                missing.push(i);
                continue;
            };
            let (th, rest) = rec.split_at(dofs);
            let (x, rest) = rest.split_at(3 * n);
            let (r0, f) = rest.split_at(3 * n);
            theta.extend_from_slice(th);
            rt.extend_from_slice(x);
            rtil.extend_from_slice(r0);
            fr.extend_from_slice(f);
            for v in 0..n {
                let m = &f[9 * v..9 * v + 9];
                for c in 0..3 {
                    let mut s = 0.0;
                    for r in 0..3 {
                        s += m[3 * r + c] * (x[3 * v + r] - r0[3 * v + r]);
                    }
                    dl.push(s);
                }
            }
            let (_, jp) = sample_paths(dir, split, i);
            let js = std::fs::read_to_string(&jp).map_err(|e| io_err(&jp, e))?;
            stats.push_str(js.trim());
            stats.push('\n');
        }
        if !missing.is_empty() {
            return Err(SimError::Input(format!(
                "{}: {} {split} samples missing (first: {:?}); run `coerce data generate` for every shard first",
                dir.display(),
                missing.len(),
                &missing[..missing.len().min(5)]
            )));
        }
        let d = dir.join(split);
        let w = |name: &str, shape: &[usize], v: &[f64]| {
            npy::write_f64(&d.join(name), shape, v).map_err(|e| SimError::Input(e.to_string()))
        };
        w("theta.npy", &[count, dofs], &theta)?;
        w("r_T.npy", &[count, n, 3], &rt)?;
        w("r_tilde.npy", &[count, n, 3], &rtil)?;
        w("frames.npy", &[count, n, 3, 3], &fr)?;
        w("d_local.npy", &[count, n, 3], &dl)?;
        coerce_mesh::obj::write_atomic(&d.join("stats.jsonl"), stats.as_bytes())
            .map_err(|e| SimError::Input(e.to_string()))?;
    }
    Ok(())
}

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
    /// Train, val, test.
    pub splits: [Split; 3],
}

impl DataSet {
    /// Loads a merged data set, checking every array's shape and finiteness; an error names
    /// the file and, for sample arrays, the first bad sample.
    pub fn load(dir: &Path) -> Result<DataSet> {
        let meta = read_meta(dir)?;
        let n = meta.n_vertices;
        let nf = meta.n_faces;
        let dofs = meta.dof_names.len();
        let rf = |p: PathBuf, want: &[usize]| -> Result<Vec<f64>> {
            let (shape, v) = npy::read_f64(&p).map_err(|e| SimError::Input(e.to_string()))?;
            if shape != want {
                return Err(io_err(&p, format!("shape {shape:?}, expected {want:?}")));
            }
            let per = want[1..].iter().product::<usize>().max(1);
            if let Some(k) = v.iter().position(|x| !x.is_finite()) {
                return Err(io_err(
                    &p,
                    format!("non-finite value in sample (row) {}", k / per),
                ));
            }
            Ok(v)
        };
        let ri = |p: PathBuf, want: &[usize]| -> Result<Vec<i64>> {
            let (shape, v) = npy::read_i64(&p).map_err(|e| SimError::Input(e.to_string()))?;
            if shape != want {
                return Err(io_err(&p, format!("shape {shape:?}, expected {want:?}")));
            }
            Ok(v)
        };
        let m = dir.join("mesh");
        let fv = ri(m.join("faces.npy"), &[nf, 3])?;
        if fv.iter().any(|&v| v < 0 || v as usize >= n) {
            return Err(io_err(&m.join("faces.npy"), "vertex index out of range"));
        }
        let faces = fv
            .chunks_exact(3)
            .map(|c| [c[0] as usize, c[1] as usize, c[2] as usize])
            .collect();
        let cuv = rf(m.join("corner_uv.npy"), &[nf, 3, 2])?;
        let corner_uv = cuv
            .chunks_exact(6)
            .map(|c| [[c[0], c[1]], [c[2], c[3]], [c[4], c[5]]])
            .collect();
        let face_panel = ri(m.join("face_panel.npy"), &[nf])?
            .into_iter()
            .map(|p| p.max(0) as usize)
            .collect();
        let rest_positions = rf(m.join("rest_positions.npy"), &[n, 3])?;
        let masses = rf(m.join("masses.npy"), &[n])?;
        let load_split = |split: &str| -> Result<Split> {
            let d = dir.join(split);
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
            Ok(Split {
                len: c,
                theta: rf(d.join("theta.npy"), &[c, dofs])?,
                r_t: rf(d.join("r_T.npy"), &[c, n, 3])?,
                r_tilde: rf(d.join("r_tilde.npy"), &[c, n, 3])?,
                frames: rf(d.join("frames.npy"), &[c, n, 3, 3])?,
                d_local: rf(d.join("d_local.npy"), &[c, n, 3])?,
                stats,
            })
        };
        Ok(DataSet {
            splits: [
                load_split("train")?,
                load_split("val")?,
                load_split("test")?,
            ],
            meta,
            faces,
            corner_uv,
            face_panel,
            rest_positions,
            masses,
        })
    }

    /// The split named `name`.
    pub fn split(&self, name: &str) -> Option<&Split> {
        SPLITS
            .iter()
            .position(|s| *s == name)
            .map(|k| &self.splits[k])
    }
}

/// Percentiles (0, 50, 90, 99, 100) of a list.
pub fn percentiles(v: &[f64]) -> [f64; 5] {
    let mut s: Vec<f64> = v.to_vec();
    s.sort_by(f64::total_cmp);
    let at = |q: f64| {
        if s.is_empty() {
            f64::NAN
        } else {
            s[((q * (s.len() - 1) as f64).round() as usize).min(s.len() - 1)]
        }
    };
    [at(0.0), at(0.5), at(0.9), at(0.99), at(1.0)]
}
