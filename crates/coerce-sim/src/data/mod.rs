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
//! DIR/samples/SPLIT/IIIIII.npy      per-sample records before merging (internal); the .json
//!                               beside each holds its figures and the SHA-256 of the .npy
//! DIR/shards/SSSS-of-NNNN.json  a finished shard: {"shard", "shards", "samples"}
//! ```
//!
//! So `r_T = r_tilde + frames @ d_local` per vertex.
mod gather;
mod generate;
mod load;
mod merge;
mod mesh_files;
pub mod npy;
mod record;
mod spec;
mod verify;

pub use gather::{finished_shards, gather, GatherReport, ShardMark};
pub use generate::{generate, prepare, GenerateOptions, GenerateReport};
pub use load::{DataSet, Split};
pub use merge::merge;
pub use mesh_files::write_mesh;
pub use record::SampleRecord;
pub use record::MAX_COORDINATE;
pub use spec::{fingerprint, garment, read_meta, scene, simulator_fingerprint, DataSpec, Meta};
pub use verify::{verify, VerifyReport};

use crate::SimError;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Format version written to `meta.json`.
pub const FORMAT_VERSION: u32 = 1;

/// One of the three splits of a data set.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SplitName {
    /// The training set.
    Train,
    /// The validation set.
    Val,
    /// The test set.
    Test,
}

impl SplitName {
    /// train, val, test, in that order (the order of the global sample indices).
    pub const ALL: [SplitName; 3] = [SplitName::Train, SplitName::Val, SplitName::Test];

    /// `train`, `val` or `test`: the folder name, and the name on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            SplitName::Train => "train",
            SplitName::Val => "val",
            SplitName::Test => "test",
        }
    }

    /// Its position in [`SplitName::ALL`] (and in [`DataSet::splits`]).
    pub fn index(self) -> usize {
        self as usize
    }
}

impl std::fmt::Display for SplitName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl std::str::FromStr for SplitName {
    type Err = SimError;
    fn from_str(s: &str) -> crate::Result<Self> {
        SplitName::ALL
            .into_iter()
            .find(|n| n.as_str() == s)
            .ok_or_else(|| SimError::Input(format!("unknown split {s:?} (train, val, test)")))
    }
}

fn io_err(path: &Path, e: impl std::fmt::Display) -> SimError {
    SimError::Input(format!("{}: {e}", path.display()))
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
