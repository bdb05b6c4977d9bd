//! `coerce body`: a body in a pose, as OBJ — the procedural mannequin, the MakeHuman body, or
//! the user's own SMPL-family model.

use anyhow::Context;
use coerce_body::sampler::sample_pose;
use coerce_body::smpl::SmplModel;
use coerce_body::{Body, BodyKind, BodyModel, Pose};
use coerce_mesh::obj::write_mesh_obj;
use std::path::PathBuf;

/// Which body `coerce body` poses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Model {
    /// The CC0 MakeHuman base body with the game_engine rig.
    Makehuman,
    /// The procedural mannequin.
    Procedural,
    /// A SMPL-family model file of your own (`--smpl-model`).
    Smpl,
}

/// How the makehuman body's vertices follow the joints.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Skinning {
    /// Linear blend skinning.
    Linear,
    /// Dual-quaternion skinning.
    DualQuaternion,
}

/// Arguments of `coerce body`.
#[derive(clap::Args)]
pub struct Args {
    /// The body.
    #[arg(long, value_enum, default_value_t = Model::Makehuman)]
    model: Model,
    /// The SMPL-family model (.npz with v_template, f, weights, J_regressor, kintree_table;
    /// posedirs and shapedirs optional), for `--model smpl`.
    #[arg(long)]
    smpl_model: Option<PathBuf>,
    /// The pose, comma-separated: for `smpl` three axis-angle numbers per joint in the model's
    /// joint order; for the other models one angle per degree of freedom (see `--print-pose`).
    /// Without it (and without `--pose-seed`): the rest pose.
    #[arg(long, allow_hyphen_values = true, value_delimiter = ',', num_args = 1)]
    pose: Option<Vec<f64>>,
    /// Seed of the pose sampler (makehuman and procedural).
    #[arg(long, conflicts_with = "pose")]
    pose_seed: Option<u64>,
    /// Scale of the sampled joint ranges (0–1).
    #[arg(long, default_value_t = 0.7)]
    pose_scale: f64,
    /// Mesh spacing of the procedural body's surface (metres).
    #[arg(long, default_value_t = 0.012)]
    resolution: f64,
    /// Skinning of the makehuman body: linear (the simulator's) or dual-quaternion (for
    /// comparison).
    #[arg(long, value_enum, default_value_t = Skinning::Linear)]
    skinning: Skinning,
    /// Output OBJ.
    #[arg(long)]
    out: PathBuf,
    /// Also print the pose vector as JSON (makehuman and procedural).
    #[arg(long)]
    print_pose: bool,
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    if a.model == Model::Smpl {
        return run_smpl(&a);
    }
    anyhow::ensure!(a.smpl_model.is_none(), "--smpl-model is for --model smpl");
    let kind = match a.model {
        Model::Procedural => BodyKind::Procedural,
        _ => BodyKind::MakeHuman,
    };
    let body = Body::new(kind, a.resolution)?;
    let pose = match (&a.pose, a.pose_seed) {
        (Some(v), _) => Pose(v.clone()),
        (None, Some(s)) => sample_pose(&body, s, a.pose_scale)?,
        (None, None) => Pose::neutral(body.skeleton()),
    };
    let x = match (&body, a.skinning) {
        (_, Skinning::Linear) => body.skin(&pose)?,
        (Body::Rigged(r), Skinning::DualQuaternion) => r.skin_pose_dual_quaternion(&pose)?,
        (_, Skinning::DualQuaternion) => {
            anyhow::bail!("--skinning dual-quaternion is for the makehuman body")
        }
    };
    write_mesh_obj(&a.out, &x, body.faces())?;
    println!(
        "body ({}): {} vertices, {} faces, {} degrees of freedom -> {}",
        kind.name(),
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

fn run_smpl(a: &Args) -> anyhow::Result<()> {
    let path = a
        .smpl_model
        .as_ref()
        .context("--model smpl needs --smpl-model FILE (no SMPL model ships with coerce)")?;
    anyhow::ensure!(
        a.pose_seed.is_none() && !a.print_pose,
        "--pose-seed and --print-pose are for the makehuman and procedural models; give SMPL \
         poses with --pose"
    );
    let model = SmplModel::load(path)?;
    let pose = a
        .pose
        .clone()
        .unwrap_or_else(|| vec![0.0; 3 * model.n_joints()]);
    let x = model.pose(&pose)?;
    write_mesh_obj(&a.out, &x, &model.faces)?;
    println!(
        "body (smpl, {}): {} vertices, {} faces, {} joints -> {}",
        path.display(),
        model.n_vertices(),
        model.faces.len(),
        model.n_joints(),
        a.out.display()
    );
    Ok(())
}
