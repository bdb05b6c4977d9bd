//! `coerce render`: PNG images, front and back, of the shirt on the body in sampled poses
//! (stretch colour map, checkerboard or plain), or of any mesh file.

use crate::{ExperimentError, Result};
use coerce_body::placement::{Outfit, TSHIRT_HEM};
use coerce_body::sampler::sample_pose;
use coerce_body::{Body, BodyKind, BodyModel, Pose};
use coerce_mesh::garment::TShirtPreset;
use coerce_mesh::obj::read_obj;
use coerce_mesh::{RestState, Topology};
use coerce_render::{checkerboard, front_and_back, vertex_stretch_colors, Layer, Paint};
use std::path::{Path, PathBuf};

/// How the cloth is coloured.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Coloring {
    /// The stretch colour map (Fig. 4a).
    Stretch,
    /// A pattern-space checkerboard of 4 cm squares.
    Checker,
    /// One colour.
    Plain,
}

impl std::str::FromStr for Coloring {
    type Err = ExperimentError;
    fn from_str(s: &str) -> Result<Self> {
        Ok(match s {
            "stretch" => Coloring::Stretch,
            "checker" => Coloring::Checker,
            "plain" => Coloring::Plain,
            c => {
                return Err(ExperimentError::Input(format!(
                    "unknown --color `{c}` (stretch, checker, plain)"
                )))
            }
        })
    }
}

/// Renders the mesh file `mesh` (stretch colours against `rest` when given) into
/// `out/STEM.png`; returns its path.
pub fn mesh_file(mesh: &Path, rest: Option<&Path>, size: u32, out: &Path) -> Result<PathBuf> {
    let d = read_obj(mesh)?;
    let colors = match rest {
        Some(r) => {
            let rest = read_obj(r)?;
            if rest.positions.len() != d.positions.len() {
                return Err(ExperimentError::Input(
                    "--rest has a different vertex count than --mesh".into(),
                ));
            }
            let topo = Topology::new(rest.positions.len() / 3, &rest.faces)?;
            let rs = RestState::from_positions(&topo, &rest.faces, &rest.positions)?;
            vertex_stretch_colors(&d.positions, &topo.edges, &rs.edge_lengths)
        }
        None => vec![[0.55, 0.65, 0.85]; d.positions.len() / 3],
    };
    let layer = Layer {
        positions: &d.positions,
        faces: &d.faces,
        paint: Paint::Vertex(&colors),
    };
    let img = front_and_back(size, None, &layer, &d.positions)?;
    let stem = mesh
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| "mesh".into());
    let p = out.join(format!("{stem}.png"));
    img.save_png(&p)?;
    Ok(p)
}

/// Renders the shirt of `preset` placed on the body (no simulation) in the poses of `seeds`
/// (the neutral pose for `None`) into `out`; returns the paths.
pub fn shirt_on_body(
    preset: &str,
    body: BodyKind,
    seeds: &[Option<u64>],
    coloring: Coloring,
    size: u32,
    out: &Path,
) -> Result<Vec<PathBuf>> {
    let preset = TShirtPreset::parse(preset)
        .ok_or_else(|| ExperimentError::Input(format!("unknown preset `{preset}`")))?;
    let g = body
        .tshirt_params()
        .build_with_vertices(preset.target_vertices())?;
    let topo = g.topology()?;
    let rest = g.rest_state(&topo)?;
    let body = Body::new(body, 0.012)?;
    let outfit = Outfit::new(&body, &g, TSHIRT_HEM, 0.01)?;
    let mut paths = Vec::new();
    for &seed in seeds {
        let pose = match seed {
            Some(s) => sample_pose(&body, s, 0.7)?,
            None => Pose::neutral(body.skeleton()),
        };
        let (cloth, bx) = outfit.in_pose(&body, &pose)?;
        let colors = vertex_stretch_colors(&cloth, &topo.edges, &rest.edge_lengths);
        let tex = |uv: [f64; 2]| checkerboard(uv, 0.04);
        let (paint, name) = match coloring {
            Coloring::Stretch => (Paint::Vertex(&colors), "stretch"),
            Coloring::Checker => (Paint::Texture(&g.corner_uv, &tex), "checker"),
            Coloring::Plain => (Paint::Flat([0.45, 0.6, 0.85]), "plain"),
        };
        let layer = Layer {
            positions: &cloth,
            faces: &g.faces,
            paint,
        };
        let img = front_and_back(size, Some((&bx, body.faces())), &layer, &bx)?;
        let file = match seed {
            Some(s) => format!("shirt_pose{s}_{name}.png"),
            None => format!("shirt_neutral_{name}.png"),
        };
        let p = out.join(file);
        img.save_png(&p)?;
        paths.push(p);
    }
    Ok(paths)
}
