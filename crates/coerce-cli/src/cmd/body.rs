//! `coerce body`: the procedural body in a sampled (or neutral) pose, as OBJ.

use coerce_body::sampler::sample_pose;
use coerce_body::{BodyModel, Pose, ProceduralBody};
use coerce_mesh::obj::write_mesh_obj;
use std::path::PathBuf;

/// Arguments of `coerce body`.
#[derive(clap::Args)]
pub struct Args {
    /// Seed of the pose sampler; without it, the neutral pose.
    #[arg(long)]
    pose_seed: Option<u64>,
    /// Scale of the sampled joint ranges (0–1).
    #[arg(long, default_value_t = 0.7)]
    pose_scale: f64,
    /// Mesh spacing of the body surface (metres).
    #[arg(long, default_value_t = 0.012)]
    resolution: f64,
    /// Output OBJ.
    #[arg(long)]
    out: PathBuf,
    /// Also print the pose vector as JSON.
    #[arg(long)]
    print_pose: bool,
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    let body = ProceduralBody::new(a.resolution)?;
    let pose = match a.pose_seed {
        Some(s) => sample_pose(&body, s, a.pose_scale)?,
        None => Pose::neutral(body.skeleton()),
    };
    let x = body.skin(&pose)?;
    write_mesh_obj(&a.out, &x, body.faces())?;
    println!(
        "body: {} vertices, {} faces, {} degrees of freedom -> {}",
        x.len() / 3,
        body.faces().len(),
        pose.0.len(),
        a.out.display()
    );
    if a.print_pose {
        let named: serde_json::Map<String, serde_json::Value> = body
            .skeleton()
            .dofs
            .iter()
            .zip(&pose.0)
            .map(|(d, v)| (d.name.clone(), (*v).into()))
            .collect();
        println!("{}", serde_json::to_string_pretty(&named)?);
    }
    Ok(())
}
