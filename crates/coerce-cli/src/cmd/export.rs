//! `coerce export`: glTF 2.0 binaries of meshes, data-set samples and trained runs'
//! predictions along a pose path ([`coerce_experiments::export`]).

use anyhow::bail;
use coerce_experiments::export::{self, Scene};
use coerce_experiments::files::write_together;
use coerce_experiments::runs::{PoseSource, Postprocess};
use coerce_experiments::views::Coloring;
use std::path::{Path, PathBuf};

/// Arguments of `coerce export`. The cloth comes from exactly one of: `--mesh` files,
/// `--data` with `--sample`, or `--run` with `--pose-path`.
#[derive(clap::Args)]
pub struct Args {
    /// A cloth mesh (OBJ or PLY); repeat it for the frames of an animation (same vertices
    /// and faces in every file).
    #[arg(long)]
    mesh: Vec<PathBuf>,
    /// The cloth's rest mesh, for the stretch colours of --mesh.
    #[arg(long)]
    rest: Option<PathBuf>,
    /// A body mesh exported beside --mesh: one, or one per --mesh frame.
    #[arg(long)]
    body: Vec<PathBuf>,
    /// A data set folder: export the ground truth of --sample on its posed body.
    #[arg(long)]
    data: Option<PathBuf>,
    /// The sample of --data, as SPLIT:INDEX (e.g. test:0).
    #[arg(long, default_value = "test:0")]
    sample: String,
    /// With --data: the sample's simulation, made again from its pose, every step a frame
    /// (the drive from the neutral drape, the settling, the final projection), animated.
    #[arg(long)]
    simulate: bool,
    /// A run folder (`coerce train`): export its predictions along --pose-path, animated.
    #[arg(long)]
    run: Option<PathBuf>,
    /// The poses the path of --run passes through, comma separated: sampler seeds or
    /// `neutral`, e.g. `neutral,3,7`.
    #[arg(long, default_value = "neutral,1")]
    pose_path: String,
    /// Frames from each pose of --pose-path to the next.
    #[arg(long, default_value_t = 24)]
    frames: usize,
    /// Postprocess of the --run predictions: inextensible or quasistatic.
    #[arg(long)]
    postprocess: Option<String>,
    /// Cloth colouring: stretch (needs the rest state), checker (needs pattern coordinates)
    /// or plain; by default stretch where the rest state is known, else checker, else plain.
    #[arg(long)]
    color: Option<String>,
    /// Frames a second of an animation.
    #[arg(long, default_value_t = 24.0)]
    fps: f64,
    /// Output .glb (`-` for standard output).
    #[arg(long)]
    out: PathBuf,
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    if a.simulate && a.data.is_none() {
        bail!("--simulate needs --data (and --sample)");
    }
    let scene: Scene = match (&a.mesh[..], &a.data, &a.run) {
        (m, None, None) if !m.is_empty() => {
            let meshes: Vec<&Path> = m.iter().map(PathBuf::as_path).collect();
            let bodies: Vec<&Path> = a.body.iter().map(PathBuf::as_path).collect();
            export::from_files(&meshes, a.rest.as_deref(), &bodies)?
        }
        ([], Some(d), None) if a.simulate => {
            let (split, i) = export::parse_sample(&a.sample)?;
            let (scene, diff) = export::from_sample_simulation(d, split, i)?;
            println!(
                "simulated {} again: its last frame is {} the stored r_T (largest difference {diff:.3e} m)",
                a.sample,
                if diff == 0.0 { "exactly" } else { "not exactly" }
            );
            scene
        }
        ([], Some(d), None) => {
            let (split, i) = export::parse_sample(&a.sample)?;
            export::from_sample(d, split, i)?
        }
        ([], None, Some(r)) => {
            let stops = a
                .pose_path
                .split(',')
                .map(|s| match s.trim() {
                    "neutral" => Ok(PoseSource::Neutral),
                    t => t.parse().map(PoseSource::Seed).map_err(|_| {
                        anyhow::anyhow!("--pose-path: {t:?} is neither a seed nor `neutral`")
                    }),
                })
                .collect::<anyhow::Result<Vec<_>>>()?;
            let post = match a.postprocess.as_deref() {
                None => None,
                Some("inextensible") => Some(Postprocess::Inextensible),
                Some("quasistatic") => Some(Postprocess::Quasistatic),
                Some(p) => bail!("unknown postprocess {p:?} (inextensible, quasistatic)"),
            };
            export::from_run(r, stops, a.frames, post)?
        }
        _ => bail!("give the cloth by exactly one of --mesh, --data (with --sample) or --run (with --pose-path)"),
    };
    let coloring: Coloring = match &a.color {
        Some(c) => c.parse()?,
        None => export::default_coloring(&scene),
    };
    let bytes = export::to_glb(&scene, coloring, a.fps)?;
    write_together(&[(&a.out, &bytes)])?;
    if a.out != Path::new("-") {
        println!(
            "wrote {} ({} frame{}, {} bytes)",
            a.out.display(),
            1 + scene.cloth_frames.len(),
            if scene.cloth_frames.is_empty() {
                ""
            } else {
                "s"
            },
            bytes.len()
        );
    }
    Ok(())
}
