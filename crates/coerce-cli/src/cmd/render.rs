//! `coerce render`: PNG images of the shirt on the body in sampled poses (front and back,
//! stretch colour map or checkerboard), or of any OBJ.

use anyhow::{bail, Context};
use coerce_body::placement::{Outfit, TSHIRT_HEM};
use coerce_body::sampler::sample_pose;
use coerce_body::{BodyModel, Pose, ProceduralBody};
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_mesh::obj::read_obj;
use coerce_mesh::{RestState, Topology};
use coerce_render::{checkerboard, vertex_stretch_colors, Camera, Image, Layer, Paint, View};
use std::path::PathBuf;

/// Arguments of `coerce render`.
#[derive(clap::Args)]
pub struct Args {
    /// Garment preset for the shirt-on-body renders.
    #[arg(long, default_value = "coarse")]
    preset: String,
    /// Pose seeds (one pair of images each); none means the neutral pose.
    #[arg(long)]
    pose_seed: Vec<u64>,
    /// Render this OBJ instead of the shirt on the body.
    #[arg(long)]
    mesh: Option<PathBuf>,
    /// Rest mesh for the stretch colours of --mesh.
    #[arg(long)]
    rest: Option<PathBuf>,
    /// Colouring: stretch, checker or plain.
    #[arg(long, default_value = "stretch")]
    color: String,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    /// Image height in pixels (each view).
    #[arg(long, default_value_t = 700)]
    size: u32,
}

const BODY: [f32; 3] = [0.80, 0.72, 0.62];

pub fn draw_views(
    size: u32,
    body: Option<(&[f64], &[[usize; 3]])>,
    cloth: &Layer,
    frame: &[f64],
) -> anyhow::Result<Image> {
    let mut views = Vec::new();
    for view in [View::Front, View::Back] {
        let cam = Camera::framing(view, frame, size * 3 / 4, size);
        let mut img = Image::new(cam.width_px, cam.height_px);
        if let Some((bx, bf)) = body {
            img.draw(
                &cam,
                &Layer {
                    positions: bx,
                    faces: bf,
                    paint: Paint::Flat(BODY),
                },
            )?;
        }
        img.draw(&cam, cloth)?;
        views.push(img);
    }
    Ok(views[0].beside(&views[1]))
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    std::fs::create_dir_all(&a.out).with_context(|| format!("creating {}", a.out.display()))?;
    if let Some(mesh) = &a.mesh {
        let d = read_obj(mesh)?;
        let colors = match &a.rest {
            Some(r) => {
                let rest = read_obj(r)?;
                if rest.positions.len() != d.positions.len() {
                    bail!("--rest has a different vertex count than --mesh");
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
        let img = draw_views(a.size, None, &layer, &d.positions)?;
        let stem = mesh
            .file_stem()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_else(|| "mesh".into());
        let p = a.out.join(format!("{stem}.png"));
        img.save_png(&p)?;
        println!("{}", p.display());
        return Ok(());
    }
    let preset =
        TShirtPreset::parse(&a.preset).with_context(|| format!("unknown preset `{}`", a.preset))?;
    let g = tshirt(preset)?;
    let topo = g.topology()?;
    let rest = g.rest_state(&topo)?;
    let body = ProceduralBody::new(0.012)?;
    let outfit = Outfit::new(&body, &g, TSHIRT_HEM, 0.01)?;
    let seeds: Vec<Option<u64>> = if a.pose_seed.is_empty() {
        vec![None]
    } else {
        a.pose_seed.iter().map(|s| Some(*s)).collect()
    };
    for seed in seeds {
        let pose = match seed {
            Some(s) => sample_pose(&body, s, 0.7)?,
            None => Pose::neutral(body.skeleton()),
        };
        let (cloth, bx) = outfit.in_pose(&body, &pose)?;
        let colors = vertex_stretch_colors(&cloth, &topo.edges, &rest.edge_lengths);
        let tex = |uv: [f64; 2]| checkerboard(uv, 0.04);
        let paint = match a.color.as_str() {
            "stretch" => Paint::Vertex(&colors),
            "checker" => Paint::Texture(&g.corner_uv, &tex),
            "plain" => Paint::Flat([0.45, 0.6, 0.85]),
            c => bail!("unknown --color `{c}` (stretch, checker, plain)"),
        };
        let layer = Layer {
            positions: &cloth,
            faces: &g.faces,
            paint,
        };
        let img = draw_views(a.size, Some((&bx, body.faces())), &layer, &bx)?;
        let name = match seed {
            Some(s) => format!("shirt_pose{s}_{}.png", a.color),
            None => format!("shirt_neutral_{}.png", a.color),
        };
        let p = a.out.join(name);
        img.save_png(&p)?;
        println!("{}", p.display());
    }
    Ok(())
}
