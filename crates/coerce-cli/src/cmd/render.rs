//! `coerce render`: PNG images of the shirt on the body in sampled poses (front and back,
//! stretch colour map or checkerboard), or of any OBJ ([`coerce_experiments::views`]).

use anyhow::Context;
use coerce_experiments::views::{self, Coloring};
use std::path::PathBuf;

/// Arguments of `coerce render`.
#[derive(clap::Args)]
pub struct Args {
    /// Garment preset for the shirt-on-body renders.
    #[arg(long, default_value = "coarse")]
    preset: String,
    /// The body: makehuman or procedural.
    #[arg(long, default_value = "makehuman")]
    model: String,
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

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    std::fs::create_dir_all(&a.out).with_context(|| format!("creating {}", a.out.display()))?;
    let paths = match &a.mesh {
        Some(mesh) => vec![views::mesh_file(mesh, a.rest.as_deref(), a.size, &a.out)?],
        None => {
            let coloring: Coloring = a.color.parse()?;
            let seeds: Vec<Option<u64>> = if a.pose_seed.is_empty() {
                vec![None]
            } else {
                a.pose_seed.iter().map(|s| Some(*s)).collect()
            };
            views::shirt_on_body(
                &a.preset,
                coerce_body::BodyKind::parse(&a.model)?,
                &seeds,
                coloring,
                a.size,
                &a.out,
            )?
        }
    };
    for p in paths {
        println!("{}", p.display());
    }
    Ok(())
}
