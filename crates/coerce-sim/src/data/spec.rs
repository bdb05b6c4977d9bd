//! What a data set is made from: its specification, `meta.json`, the fingerprint of the
//! simulator, and the scene they build.

use super::{io_err, npy, SplitName, FORMAT_VERSION};
use crate::{Result, SampleParams, Scene, SimError, SimParams};
use coerce_body::placement::TSHIRT_HEM;
use coerce_body::{Body, BodyKind};
use coerce_mesh::garment::{Garment, TShirtPreset};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The default of [`DataSpec::stretch_tolerance`].
fn default_stretch_tolerance() -> f64 {
    1e-4
}

fn is_default_stretch_tolerance(v: &f64) -> bool {
    *v == default_stretch_tolerance()
}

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
    /// Edge length of the body mesh (m; the procedural body's).
    pub body_resolution: f64,
    /// The body the garment hangs on. Written to `meta.json` only where it is not the
    /// procedural body, so that data sets from before the field existed keep their file.
    #[serde(default, skip_serializing_if = "is_procedural")]
    pub body: BodyKind,
    /// Strain limit ε of the ground truth.
    pub eps: f64,
    /// Largest accepted penetration (m) at the end of a sample.
    pub max_penetration: f64,
    /// Tries per sample (a rejected simulation is redone with the next pose).
    pub max_attempts: usize,
    /// How each sample is driven and settled.
    pub sample: SampleParams,
    /// Accepted excess stretch over ε at the end of a sample (the Gauss–Seidel limiter's
    /// convergence: 1e-4 of a 2 cm edge is 2 µm). Default 1e-4; written to `meta.json` only
    /// where it differs, so that data sets from before the field existed keep their file.
    #[serde(
        default = "default_stretch_tolerance",
        skip_serializing_if = "is_default_stretch_tolerance"
    )]
    pub stretch_tolerance: f64,
}

impl DataSpec {
    /// Checks the fields a data set cannot be made with (before anything is written, so that
    /// `meta.json` never holds a non-finite value).
    pub fn validate(&self) -> Result<()> {
        let bad = |m: String| Err(SimError::Input(m));
        coerce_body::sampler::check_scale(self.pose_scale)
            .map_err(|e| SimError::Input(e.to_string()))?;
        for (name, v) in [
            ("strain limit ε", self.eps),
            ("stretch tolerance", self.stretch_tolerance),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return bad(format!("the {name} must be finite and ≥ 0, got {v}"));
            }
        }
        // a threshold only: a negative one rejects every sample (the fail-fast test uses it)
        if !self.max_penetration.is_finite() {
            return bad(format!(
                "the largest penetration must be finite, got {}",
                self.max_penetration
            ));
        }
        if !(self.body_resolution.is_finite() && self.body_resolution >= 1e-3) {
            return bad(format!(
                "the body resolution must be at least 1 mm, got {} m",
                self.body_resolution
            ));
        }
        if self.max_attempts == 0 {
            return bad("at least one try per sample".into());
        }
        Ok(())
    }

    /// The `paper` data set: the paper's shirt on the MakeHuman body, 1000 / 200 / 200 samples.
    pub fn paper() -> Self {
        DataSpec {
            garment: "paper".into(),
            train: 1000,
            val: 200,
            test: 200,
            seed: 0,
            pose_scale: 0.45,
            body_resolution: 0.012,
            body: BodyKind::MakeHuman,
            eps: 0.1,
            max_penetration: 1e-3,
            max_attempts: 4,
            sample: SampleParams::default(),
            stretch_tolerance: default_stretch_tolerance(),
        }
    }

    /// The small `demo` data set: the coarse shirt on the MakeHuman body, 40 / 10 / 10 samples.
    pub fn demo() -> Self {
        DataSpec {
            garment: "coarse".into(),
            train: 40,
            val: 10,
            test: 10,
            ..Self::paper()
        }
    }

    /// The preset of a name: `paper` or `demo`.
    pub fn preset(name: &str) -> Result<Self> {
        match name {
            "paper" => Ok(DataSpec::paper()),
            "demo" => Ok(DataSpec::demo()),
            p => Err(SimError::Input(format!(
                "unknown preset {p:?} (paper, demo)"
            ))),
        }
    }

    /// Number of samples of a split.
    pub fn count(&self, split: SplitName) -> usize {
        match split {
            SplitName::Train => self.train,
            SplitName::Val => self.val,
            SplitName::Test => self.test,
        }
    }

    /// Global index of sample `i` of `split` (train, then val, then test).
    pub fn global_index(&self, split: SplitName, i: usize) -> usize {
        match split {
            SplitName::Train => i,
            SplitName::Val => self.train + i,
            SplitName::Test => self.train + self.val + i,
        }
    }
}

/// The contents of `meta.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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

/// splitmix64: the pose seed of a sample from the data-set seed, its global index and try.
pub(crate) fn mix(seed: u64, index: u64, attempt: u64) -> u64 {
    let mut z = seed
        ^ index.wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ attempt.wrapping_mul(0xD1B5_4A32_D192_ED03);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The garment of a preset name, its pattern sized to `body` ([`BodyKind::tshirt_params`]).
pub fn garment(name: &str, body: BodyKind) -> Result<Garment> {
    let p = TShirtPreset::parse(name)
        .ok_or_else(|| SimError::Input(format!("unknown garment {name:?} (paper, coarse)")))?;
    body.tshirt_params()
        .build_with_vertices(p.target_vertices())
        .map_err(|e| SimError::Input(e.to_string()))
}

/// The scene of a data set (the drape reused from `DIR/mesh/drape.npy` when present).
pub fn scene(dir: &Path, spec: &DataSpec) -> Result<Scene> {
    let g = garment(&spec.garment, spec.body)?;
    let body =
        Body::new(spec.body, spec.body_resolution).map_err(|e| SimError::Input(e.to_string()))?;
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
        thickness: contact_thickness(spec.body, &g)?,
        ..SimParams::default()
    };
    Scene::new(body, g, TSHIRT_HEM, sim, spec.sample.clone(), drape)
}

/// The cloth's contact thickness on `body`: the default 3 mm, and on the MakeHuman mesh at
/// least a fifth of the garment's mean edge length. Contact acts on cloth vertices; a coarse
/// shirt's 3 cm triangles span the mesh body's sharper features (nipples, the acromion), which
/// would show through them at 3 mm, while the procedural body's are blended smooth.
fn contact_thickness(body: BodyKind, g: &Garment) -> Result<f64> {
    let default = SimParams::default().thickness;
    if body == BodyKind::Procedural {
        return Ok(default);
    }
    let topo = g.topology().map_err(|e| SimError::Input(e.to_string()))?;
    let rest = g
        .rest_state(&topo)
        .map_err(|e| SimError::Input(e.to_string()))?;
    let mean = rest.edge_lengths.iter().sum::<f64>() / rest.edge_lengths.len().max(1) as f64;
    Ok(default.max(0.2 * mean))
}

fn is_procedural(b: &BodyKind) -> bool {
    *b == BodyKind::Procedural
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
