//! `coerce export`: glTF 2.0 binaries (`.glb`) of what the project makes or reads: mesh files
//! (one, or several as the frames of an animation), a data set's sample with its posed body,
//! or a trained run's predictions along a smooth path between poses, animated.
//!
//! The cloth carries the stretch colours (the PNGs' scale, against its rest state) or the
//! pattern-space checkerboard, and its pattern coordinates; the body is a second, grey mesh
//! ([`coerce_render::gltf`]).

use crate::runs::{load_run, PoseSource, Postprocess, Predictor};
use crate::views::Coloring;
use crate::{ExperimentError, Result};
use coerce_body::{Body, BodyModel, Pose};
use coerce_mesh::obj::{read_obj, ObjData};
use coerce_mesh::{RestState, Topology};
use coerce_render::gltf::{glb, CornerUvs, GltfMesh, GltfPaint};
use coerce_render::vertex_stretch_colors;
use coerce_sim::data::{DataSet, SplitName};
use std::path::Path;

/// The body's colour in exports.
pub const BODY_COLOR: [f32; 3] = [0.62, 0.62, 0.62];
/// The side of a checkerboard square in exports (metres), as in the report's close-ups.
pub const CHECKER_SQUARE: f64 = 0.03;

/// What is exported.
pub struct Scene {
    /// The cloth: faces, pattern coordinates, one position list per frame.
    pub cloth: ObjData,
    /// Further frames of the cloth (the first is `cloth.positions`).
    pub cloth_frames: Vec<Vec<f64>>,
    /// Rest edges and lengths for the stretch colours, when known.
    pub rest: Option<(Vec<[usize; 2]>, Vec<f64>)>,
    /// The body, when exported.
    pub body: Option<BodyFrames>,
}

/// A body mesh in one pose or several.
pub struct BodyFrames {
    /// Its triangles.
    pub faces: Vec<[usize; 3]>,
    /// One position list (flat, metres) per frame.
    pub frames: Vec<Vec<f64>>,
}

/// Reads the mesh files `meshes` (frames of one cloth: same vertex count and faces), `rest`
/// (its rest state, for stretch colours) and `bodies` (none, one, or one per frame).
pub fn from_files(meshes: &[&Path], rest: Option<&Path>, bodies: &[&Path]) -> Result<Scene> {
    let Some((first, more)) = meshes.split_first() else {
        return Err(ExperimentError::Input("no --mesh given".into()));
    };
    let cloth = read_obj(first)?;
    cloth.mesh()?;
    let mut cloth_frames = Vec::new();
    for m in more {
        let d = read_obj(m)?;
        if d.faces != cloth.faces {
            return Err(ExperimentError::Input(format!(
                "{}: not the same mesh as {} (a frame must have the same vertices and faces)",
                m.display(),
                first.display()
            )));
        }
        coerce_mesh::mesh::check_finite(&d.positions)?;
        cloth_frames.push(d.positions);
    }
    let rest = match rest {
        Some(r) => {
            let d = read_obj(r)?;
            if d.positions.len() != cloth.positions.len() {
                return Err(ExperimentError::Input(format!(
                    "--rest {} has {} vertices, --mesh {} has {}",
                    r.display(),
                    d.positions.len() / 3,
                    first.display(),
                    cloth.positions.len() / 3
                )));
            }
            let topo = Topology::new(d.positions.len() / 3, &d.faces)?;
            let rs = RestState::from_positions(&topo, &d.faces, &d.positions)?;
            Some((topo.edges, rs.edge_lengths))
        }
        None => None,
    };
    let body = match bodies {
        [] => None,
        _ if bodies.len() != 1 && bodies.len() != meshes.len() => {
            return Err(ExperimentError::Input(format!(
                "{} --body files for {} --mesh frames: give one body, or one per frame",
                bodies.len(),
                meshes.len()
            )))
        }
        _ => {
            let b0 = read_obj(bodies[0])?;
            b0.mesh()?;
            let mut frames = vec![b0.positions];
            for b in &bodies[1..] {
                let d = read_obj(b)?;
                if d.faces != b0.faces {
                    return Err(ExperimentError::Input(format!(
                        "{}: not the same body mesh as {}",
                        b.display(),
                        bodies[0].display()
                    )));
                }
                coerce_mesh::mesh::check_finite(&d.positions)?;
                frames.push(d.positions);
            }
            Some(BodyFrames {
                faces: b0.faces,
                frames,
            })
        }
    };
    Ok(Scene {
        cloth,
        cloth_frames,
        rest,
        body,
    })
}

/// Parses a sample reference `SPLIT:INDEX` (`test:0`).
pub fn parse_sample(s: &str) -> Result<(SplitName, usize)> {
    let bad =
        || ExperimentError::Input(format!("--sample {s:?}: expected SPLIT:INDEX, e.g. test:0"));
    let (split, i) = s.split_once(':').ok_or_else(bad)?;
    let split = SplitName::ALL
        .into_iter()
        .find(|n| n.as_str() == split)
        .ok_or_else(|| {
            ExperimentError::Input(format!(
                "--sample {s:?}: unknown split {split:?} (train, val, test)"
            ))
        })?;
    Ok((split, i.parse().map_err(|_| bad())?))
}

/// Sample `index` of `split` in the data set at `data`: the data set, its pose and its r_T.
fn load_sample(data: &Path, split: SplitName, index: usize) -> Result<(DataSet, Pose, Vec<f64>)> {
    let ds = DataSet::load(data)?;
    let sp = &ds.splits[split.index()];
    if index >= sp.len {
        return Err(ExperimentError::Input(format!(
            "--sample {}:{index}: the {} split has {} samples",
            split.as_str(),
            split.as_str(),
            sp.len
        )));
    }
    let n = ds.meta.n_vertices;
    let dofs = ds.meta.dof_names.len();
    let pose = Pose(sp.theta[index * dofs..(index + 1) * dofs].to_vec());
    let r_t = sp.r_t[index * 3 * n..(index + 1) * 3 * n].to_vec();
    Ok((ds, pose, r_t))
}

/// The ground truth of sample `index` of `split` in the data set at `data`, on its body in
/// the sample's pose.
pub fn from_sample(data: &Path, split: SplitName, index: usize) -> Result<Scene> {
    let (ds, pose, r_t) = load_sample(data, split, index)?;
    let spec = &ds.meta.spec;
    let body = Body::new(spec.body, spec.body_resolution)?;
    let bx = body.skin(&pose)?;
    let g = coerce_sim::data::garment(&spec.garment, spec.body)?;
    let topo = g.topology()?;
    let rest = g.rest_state(&topo)?;
    Ok(Scene {
        cloth: g.obj_data(&r_t),
        cloth_frames: Vec::new(),
        rest: Some((topo.edges, rest.edge_lengths)),
        body: Some(BodyFrames {
            faces: body.faces().to_vec(),
            frames: vec![bx],
        }),
    })
}

/// The simulation of sample `index` of `split` in the data set at `data`, made again from its
/// pose (the simulator is deterministic): the drape, every drive and settling step, and r_T,
/// with the body in each frame's pose. Also returns the largest difference (m) between the
/// last frame and the sample's stored r_T (0 with the simulator that made the data set).
pub fn from_sample_simulation(data: &Path, split: SplitName, index: usize) -> Result<(Scene, f64)> {
    let (ds, pose, r_t) = load_sample(data, split, index)?;
    let scene = coerce_sim::data::scene(data, &ds.meta.spec)?;
    let mut cloth: Vec<Vec<f64>> = Vec::new();
    let mut poses: Vec<Pose> = Vec::new();
    scene.simulate_observed(&pose, &mut |x, p| {
        cloth.push(x.to_vec());
        poses.push(p.clone());
    })?;
    let body = poses
        .iter()
        .map(|p| scene.body.skin(p))
        .collect::<std::result::Result<Vec<_>, _>>()?;
    let stored = &r_t;
    let last = cloth.last().expect("a simulation has frames");
    let diff = last
        .iter()
        .zip(stored)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let first = cloth.remove(0);
    Ok((
        Scene {
            cloth: scene.garment.obj_data(&first),
            cloth_frames: cloth,
            rest: Some((scene.topo.edges.clone(), scene.rest.edge_lengths.clone())),
            body: Some(BodyFrames {
                faces: scene.body.faces().to_vec(),
                frames: body,
            }),
        },
        diff,
    ))
}

/// The joint angles along a smooth path through `poses`: `frames` frames from each pose to
/// the next (eased in and out, so the motion starts and stops at rest), the last pose
/// included.
pub fn pose_path(poses: &[Pose], frames: usize) -> Result<Vec<Pose>> {
    if poses.len() < 2 || frames == 0 {
        return Err(ExperimentError::Input(
            "a pose path needs two poses or more and at least one frame between them".into(),
        ));
    }
    let mut out = Vec::with_capacity((poses.len() - 1) * frames + 1);
    for w in poses.windows(2) {
        for k in 0..frames {
            let s = k as f64 / frames as f64;
            let e = s * s * (3.0 - 2.0 * s);
            out.push(Pose(
                w[0].0
                    .iter()
                    .zip(&w[1].0)
                    .map(|(a, b)| a + e * (b - a))
                    .collect(),
            ));
        }
    }
    out.push(poses[poses.len() - 1].clone());
    Ok(out)
}

/// The run at `run`'s predictions (optionally postprocessed) along [`pose_path`] through the
/// poses `stops`, with the body in each frame.
pub fn from_run(
    run: &Path,
    stops: Vec<PoseSource>,
    frames: usize,
    post: Option<Postprocess>,
) -> Result<Scene> {
    let t = load_run(run, None)?;
    let p = Predictor::new(&t, run)?;
    let poses = stops
        .into_iter()
        .map(|s| p.pose(s))
        .collect::<Result<Vec<_>>>()?;
    let path = pose_path(&poses, frames)?;
    let mut cloth = Vec::with_capacity(path.len());
    let mut body = Vec::with_capacity(path.len());
    for pose in &path {
        let (x, b) = p.at(pose, post)?;
        cloth.push(x);
        body.push(b);
    }
    let first = cloth.remove(0);
    Ok(Scene {
        cloth: p.garment.obj_data(&first),
        cloth_frames: cloth,
        rest: Some((p.topology.edges.clone(), p.rest.edge_lengths.clone())),
        body: Some(BodyFrames {
            faces: p.body.faces().to_vec(),
            frames: body,
        }),
    })
}

/// The colouring of `scene` when none is asked for: the stretch colours where the rest state
/// is known, else the checkerboard where the cloth has pattern coordinates, else plain.
pub fn default_coloring(scene: &Scene) -> Coloring {
    if scene.rest.is_some() {
        Coloring::Stretch
    } else if scene.cloth.face_uvs.is_some() {
        Coloring::Checker
    } else {
        Coloring::Plain
    }
}

/// The glTF binary of `scene`, the cloth painted by `coloring`, at `fps` frames a second.
pub fn to_glb(scene: &Scene, coloring: Coloring, fps: f64) -> Result<Vec<u8>> {
    if !(fps > 0.0 && fps.is_finite()) {
        return Err(ExperimentError::Input(format!(
            "--fps {fps}: must be positive"
        )));
    }
    let c = &scene.cloth;
    let colors = match (&scene.rest, coloring) {
        (Some((edges, lengths)), Coloring::Stretch) => {
            Some(vertex_stretch_colors(&c.positions, edges, lengths))
        }
        (None, Coloring::Stretch) => return Err(ExperimentError::Input(
            "stretch colours need the rest state: give --rest REST.obj, or --color checker / plain"
                .into(),
        )),
        _ => None,
    };
    let uvs = c.face_uvs.as_ref().map(|fu| CornerUvs {
        uvs: &c.uvs,
        face_uvs: fu,
    });
    let paint = match coloring {
        Coloring::Stretch => GltfPaint::VertexColors,
        Coloring::Checker if uvs.is_some() => GltfPaint::Checker(CHECKER_SQUARE),
        Coloring::Checker => {
            return Err(ExperimentError::Input(
                "the checkerboard needs pattern coordinates (vt lines in the OBJ; coerce's garments, predictions and postprocesses have them)".into(),
            ))
        }
        Coloring::Plain => GltfPaint::Flat([0.45, 0.6, 0.85]),
    };
    let mut frames: Vec<&[f64]> = vec![&c.positions];
    frames.extend(scene.cloth_frames.iter().map(|f| &f[..]));
    let mut meshes = vec![GltfMesh {
        name: "cloth",
        frames,
        faces: &c.faces,
        colors: colors.as_deref(),
        uvs,
        paint,
    }];
    if let Some(b) = &scene.body {
        meshes.push(GltfMesh {
            name: "body",
            frames: b.frames.iter().map(|f| &f[..]).collect(),
            faces: &b.faces,
            colors: None,
            uvs: None,
            paint: GltfPaint::Flat(BODY_COLOR),
        });
    }
    Ok(glb(&meshes, (1.0 / fps) as f32)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pose_path_starts_and_ends_at_its_stops_and_eases_between() {
        let a = Pose(vec![0.0, 1.0]);
        let b = Pose(vec![1.0, 1.0]);
        let p = pose_path(&[a.clone(), b.clone()], 4).unwrap();
        assert_eq!(p.len(), 5);
        assert_eq!(p[0].0, a.0);
        assert_eq!(p[4].0, b.0);
        assert!((p[2].0[0] - 0.5).abs() < 1e-12);
        // eased: the first step is shorter than the middle one
        assert!(p[1].0[0] < 0.25 && p[1].0[0] > 0.0);
        assert!(pose_path(&[a], 4).is_err());
    }

    #[test]
    fn sample_references_are_parsed_and_bad_ones_named() {
        assert_eq!(parse_sample("test:3").unwrap(), (SplitName::Test, 3));
        let e = parse_sample("tset:3").unwrap_err().to_string();
        assert!(e.contains("unknown split"), "{e}");
        assert!(parse_sample("test").is_err());
        assert!(parse_sample("test:-1").is_err());
    }
}
