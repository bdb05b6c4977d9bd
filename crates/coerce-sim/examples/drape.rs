//! The neutral drape and a few samples of the T-shirt, timed and rendered.
//! `cargo run --release -p coerce-sim --example drape [coarse|paper] [samples]`
use coerce_body::placement::TSHIRT_HEM;
use coerce_body::{BodyModel, ProceduralBody};
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_render::{vertex_stretch_colors, Camera, Image, Layer, Paint, View};
use coerce_sim::{SampleParams, Scene, SimParams};
use std::time::Instant;

fn main() {
    let preset = std::env::args().nth(1).unwrap_or("coarse".into());
    let samples: u64 = std::env::args()
        .nth(2)
        .map(|s| s.parse().unwrap())
        .unwrap_or(3);
    let g = tshirt(TShirtPreset::parse(&preset).unwrap()).unwrap();
    let body = ProceduralBody::new(0.012).unwrap();
    let t = Instant::now();
    let env = |k: &str, d: f64| {
        std::env::var(k)
            .ok()
            .map(|v| v.parse::<f64>().unwrap())
            .unwrap_or(d)
    };
    let mut sp = SimParams::default();
    sp.contact_stiffness = env("CONTACT", sp.contact_stiffness);
    if let Ok(v) = std::env::var("EDGE") {
        sp.material.edge = coerce_physics::quasistatic::Stiffness::PerUnitMass(v.parse().unwrap());
    }
    sp.newton_tolerance = env("TOL", sp.newton_tolerance);
    sp.strain_stiffness = env("STRAIN", sp.strain_stiffness);
    sp.friction = env("FRICTION", sp.friction);
    sp.damping = env("DAMPING", sp.damping);
    sp.self_thickness = env("SELF_T", sp.self_thickness);
    sp.thickness = env("THICK", sp.thickness);
    sp.lump_bending = std::env::var("LUMP").map_or(sp.lump_bending, |v| v == "1");
    sp.newton_budget = env("BUDGET", sp.newton_budget as f64) as usize;
    if let Ok(v) = std::env::var("SOLVER") {
        sp.linear_solver = match v.as_str() {
            "cholesky" => coerce_physics::quasistatic::LinearSolver::Cholesky,
            "pcg" => coerce_physics::quasistatic::LinearSolver::Pcg,
            "auto" => coerce_physics::quasistatic::LinearSolver::Auto,
            _ => coerce_physics::quasistatic::LinearSolver::CholeskyReuse,
        };
    }
    let mut pp = SampleParams::default();
    pp.settle_dt = env("SETTLE_DT", pp.settle_dt);
    pp.drive_dt = env("DRIVE_DT", pp.drive_dt);
    if let Ok(v) = std::env::var("SETTLE_DAMPING") {
        pp.settle_damping = v.parse().ok();
    }
    let scene = Scene::new(body, g, TSHIRT_HEM, sp, pp, None).unwrap();
    println!(
        "drape: {:.2} s, stretch {:.4}",
        t.elapsed().as_secs_f64(),
        scene.sim.max_stretch(scene.drape())
    );
    let mut shots = vec![scene.drape().to_vec()];
    let mut poses = vec![coerce_body::Pose::neutral(scene.body.skeleton())];
    for s in 0..samples {
        let pose = coerce_body::sampler::sample_pose(
            &scene.body,
            s,
            env("POSE_SCALE", coerce_sim::data::DataSpec::paper().pose_scale),
        )
        .unwrap();
        let t = Instant::now();
        let (x, st) = scene.simulate(&pose).unwrap();
        println!("sample {s}: {:.2} s {st:?}", t.elapsed().as_secs_f64());
        shots.push(x);
        poses.push(pose);
    }
    let mut row: Option<Image> = None;
    for (x, pose) in shots.iter().zip(&poses) {
        let bx = scene.body.skin(pose).unwrap();
        let c = vertex_stretch_colors(x, &scene.topo.edges, &scene.rest.edge_lengths);
        for view in [View::Front, View::Back] {
            let cam = Camera::framing(view, &bx, 300, 400);
            let mut img = Image::new(cam.width_px, cam.height_px);
            img.draw(
                &cam,
                &Layer {
                    positions: &bx,
                    faces: scene.body.faces(),
                    paint: Paint::Flat([0.8, 0.72, 0.62]),
                },
            )
            .unwrap();
            img.draw(
                &cam,
                &Layer {
                    positions: x,
                    faces: &scene.garment.faces,
                    paint: Paint::Vertex(&c),
                },
            )
            .unwrap();
            row = Some(match row {
                None => img,
                Some(r) => r.beside(&img),
            });
        }
    }
    row.unwrap()
        .save_png(std::path::Path::new("/tmp/drape.png"))
        .unwrap();
    println!("/tmp/drape.png: drape, then the samples (front, back)");
}
