//! Small cases of the simulator (Issue 5).

use coerce_mesh::RestState;
use coerce_physics::bench::grid_sheet;
use coerce_sim::{ClothSim, Sdf, SimParams, Sphere, Stepping};
use glam::DVec3;

fn square(n: usize, h: f64, lift: f64) -> (ClothSim, Vec<f64>) {
    let (x, f) = grid_sheet(n, n, h);
    let (topo, rest, m) = RestState::from_mesh(&x, &f, 0.15).unwrap();
    let sim = ClothSim::new(&topo, &f, &rest, &m, SimParams::default()).unwrap();
    // horizontal (xz plane), centred above the origin
    let c = 0.5 * (n - 1) as f64 * h;
    let y: Vec<f64> = x
        .chunks_exact(3)
        .flat_map(|p| [p[0] - c, lift, p[1] - c])
        .collect();
    (sim, y)
}

#[test]
fn square_dropped_on_a_sphere_comes_to_rest_without_penetration() {
    let (sim, mut x) = square(15, 0.03, 0.22);
    let mut v = vec![0.0; x.len()];
    let ball = Sphere {
        center: DVec3::ZERO,
        radius: 0.15,
    };
    let mut last = Default::default();
    for step in 0..300 {
        last = sim
            .step(&mut x, &mut v, Some(&ball), sim.params.stepping())
            .unwrap();
        if step % 50 == 0 {
            println!("step {step}: {last:?}");
        }
    }
    println!("final: {last:?}");
    let pen = (0..x.len() / 3)
        .map(|i| {
            -ball
                .eval(DVec3::new(x[3 * i], x[3 * i + 1], x[3 * i + 2]))
                .0
        })
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(pen < 1e-3, "penetration {pen}");
    assert!(
        last.max_speed < 0.05,
        "still moving at {} m/s",
        last.max_speed
    );
    assert!(
        last.max_stretch <= 0.1 + 1e-6,
        "strain limit: {}",
        last.max_stretch
    );
    assert!(last.contacts > 20);
    // draped: the centre rests on the top of the ball, the corners hang below it
    let centre = 7 * 15 + 7;
    assert!(
        (x[3 * centre + 1] - 0.15).abs() < 0.01,
        "centre at y = {}",
        x[3 * centre + 1]
    );
    assert!(x[1] < 0.05, "corner at y = {}", x[1]);
}

#[test]
fn energy_never_increases_when_nothing_drives_the_cloth() {
    // a stretched square, released without gravity: it oscillates and loses energy
    let (_, x0) = square(9, 0.05, 0.0);
    let (g, f) = grid_sheet(9, 9, 0.05);
    let (topo, rest, m) = RestState::from_mesh(&g, &f, 0.15).unwrap();
    // a tight Newton tolerance: the energy test is about the integrator, not the solve
    let params = SimParams {
        newton_tolerance: 1e-6,
        newton_budget: 50,
        ..SimParams::default()
    };
    let mut sim = ClothSim::new(&topo, &f, &rest, &m, params).unwrap();
    sim.params.gravity = DVec3::ZERO;
    sim.params.damping = 0.0;
    let mut x: Vec<f64> = x0
        .iter()
        .enumerate()
        .map(|(k, v)| if k % 3 != 1 { 1.06 * v } else { *v })
        .collect();
    let mut v = vec![0.0; x.len()];
    let mut e = sim.energy(&x, &v);
    let e0 = e;
    for step in 0..100 {
        sim.step(&mut x, &mut v, None, sim.params.stepping())
            .unwrap();
        let en = sim.energy(&x, &v);
        // round-off of the Newton solve (residual forces of 1e-6 m/s² per unit mass) allows
        // 1e-9 of e0
        assert!(
            en <= e + 1e-9 * e0,
            "step {step}: energy rose from {e} to {en}"
        );
        e = en;
    }
    println!("energy {e0:.4e} -> {e:.4e}");
    assert!(e < e0);
    // and in free fall under gravity the total (with potential energy) does not increase either
    let (sim, mut x) = square(9, 0.05, 1.0);
    let mut v = vec![0.0; x.len()];
    let mut e = sim.energy(&x, &v);
    for step in 0..50 {
        sim.step(&mut x, &mut v, None, sim.params.stepping())
            .unwrap();
        let en = sim.energy(&x, &v);
        assert!(
            en <= e + 1e-12 * e.abs().max(1.0),
            "free fall step {step}: {e} -> {en}"
        );
        e = en;
    }
    assert!(v[1] < -1.0, "it falls");
}

/// Steps until the largest speed stays below `speed` for ten steps in a row.
fn steps_to_rest(damping: f64, speed: f64) -> usize {
    let (sim, mut x) = square(11, 0.03, 0.2);
    let mut v = vec![0.0; x.len()];
    let ball = Sphere {
        center: DVec3::ZERO,
        radius: 0.15,
    };
    let mut calm = 0;
    for step in 0..400 {
        let s = sim
            .step(
                &mut x,
                &mut v,
                Some(&ball),
                Stepping {
                    dt: sim.params.dt,
                    damping,
                },
            )
            .unwrap();
        calm = if s.max_speed < speed { calm + 1 } else { 0 };
        if calm == 10 {
            return step + 1;
        }
    }
    usize::MAX
}

#[test]
fn stronger_damping_brings_the_cloth_to_rest_in_fewer_steps() {
    // what the settling phase of a sample relies on (SampleParams::settle_damping)
    let light = steps_to_rest(0.5, 0.05);
    let strong = steps_to_rest(5.0, 0.05);
    println!("steps to rest: damping 0.5/s {light}, 5/s {strong}");
    assert!(strong < usize::MAX, "never came to rest with damping 5/s");
    assert!(
        strong < light,
        "damping 5/s: {strong} steps, 0.5/s: {light}"
    );
    // a negative rate is an error, not a growing motion
    let (sim, mut x) = square(5, 0.03, 0.2);
    let mut v = vec![0.0; x.len()];
    assert!(sim
        .step(
            &mut x,
            &mut v,
            None,
            Stepping {
                dt: 0.01,
                damping: -1.0
            }
        )
        .is_err());
}

#[test]
fn sample_params_from_before_settle_damping_read_as_the_simulator_damping() {
    // a meta.json written before the field existed: no settle_damping, which meant the
    // simulator's own damping; the current default is a different setting, so such a data set
    // cannot be resumed or extended by mistake with it
    let old = r#"{"drive_seconds":0.4,"drive_dt":0.04,"settle_dt":0.05,"settle_speed":0.05,
        "max_settle_seconds":1.0,"drape_seconds":1.5,"drape_dt":0.02}"#;
    let p: coerce_sim::SampleParams = serde_json::from_str(old).unwrap();
    assert_eq!(p.settle_damping, None);
    assert_ne!(p, coerce_sim::SampleParams::default());
    assert_eq!(
        coerce_sim::SampleParams::default().settle_damping,
        Some(5.0)
    );
}

/// The default drive (5 steps of 0.08 s) and settling steps (0.1 s) on the coarse shirt: the
/// sampler's first poses settle, end outside the body and within the strain limit. Drive
/// steps of 0.13 s (3 steps) let the body through the cloth (39–46 mm on the `paper` shirt,
/// docs/BENCHMARKS.md; 24 mm here on pose 0, checked): a default that moved the body too far
/// per step fails this test.
#[test]
fn default_sample_steps_settle_coarse_samples_outside_the_body() {
    use coerce_body::placement::TSHIRT_HEM;
    use coerce_mesh::garment::{tshirt, TShirtPreset};
    let p = coerce_sim::SampleParams::default();
    assert_eq!((p.drive_dt, p.settle_dt), (0.08, 0.1));
    let scene = coerce_sim::Scene::new(
        coerce_body::Body::new(coerce_body::BodyKind::Procedural, 0.012).unwrap(),
        tshirt(TShirtPreset::Coarse).unwrap(),
        TSHIRT_HEM,
        coerce_sim::SimParams::default(),
        p,
        None,
    )
    .unwrap();
    for s in 0..3 {
        let pose = coerce_body::sampler::sample_pose(&scene.body, s, 0.45).unwrap();
        let (x, st) = scene.simulate(&pose).unwrap();
        println!(
            "pose {s}: settled {} in {} steps, speed {:.3} m/s, penetration {:.3} mm, stretch {:.4}",
            st.settled,
            st.settle_steps,
            st.final_speed,
            st.max_penetration * 1e3,
            st.max_stretch
        );
        assert_eq!(st.drive_steps, 5);
        assert!(st.settled && st.final_speed < 0.05, "pose {s}: {st:?}");
        assert!(st.max_penetration < 1e-3, "pose {s}: {st:?}");
        assert!(st.max_stretch <= 0.1 + 1e-6, "pose {s}: {st:?}");
        assert!(x.iter().all(|v| v.is_finite()));
    }
}

/// The largest depth inside `body` in `pose` of the cloth `x`, at its vertices and at the
/// midpoints of `edges`.
fn depth_inside(
    body: &coerce_body::Body,
    pose: &coerce_body::Pose,
    x: &[f64],
    edges: &[[usize; 2]],
) -> (f64, f64) {
    let posed = body.posed(pose).unwrap();
    let v = |i: usize| glam::DVec3::new(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
    let at_vertices = (0..x.len() / 3)
        .map(|i| -posed.sdf(v(i)).0)
        .fold(f64::MIN, f64::max);
    let at_edges = edges
        .iter()
        .map(|&[i, j]| -posed.sdf(0.5 * (v(i) + v(j))).0)
        .fold(f64::MIN, f64::max);
    (at_vertices, at_edges)
}

/// The `paper` preset's neutral drape on the MakeHuman body ends outside the skinned mesh (the
/// exact mesh distance) by less than 1 mm at the cloth's vertices and at its edge midpoints.
#[test]
fn makehuman_paper_drape_does_not_penetrate_the_body() {
    let dir = std::env::temp_dir().join(format!("coerce_mh_paper_{}", std::process::id()));
    let spec = coerce_sim::data::DataSpec::paper();
    assert_eq!(spec.body, coerce_body::BodyKind::MakeHuman);
    let scene = coerce_sim::data::scene(&dir, &spec).unwrap();
    let neutral = coerce_body::Pose::neutral(coerce_body::BodyModel::skeleton(&scene.body));
    let (dv, de) = depth_inside(
        &scene.body,
        &neutral,
        &scene.outfit.placed,
        &scene.topo.edges,
    );
    println!(
        "paper drape: deepest vertex {:.3} mm, edge midpoint {:.3} mm",
        dv * 1e3,
        de * 1e3
    );
    assert!(dv < 1e-3 && de < 1e-3);
}

/// The demo preset's coarse shirt on the MakeHuman body: the drape and sampled poses end less
/// than 1 mm inside the skinned mesh at the cloth's vertices (contact acts on vertices; the
/// coarse shirt's 3 cm edges may cut a few millimetres into the body's sharper features, which
/// the thicker contact layer of this body keeps small), within the strain limit, settled.
#[test]
fn makehuman_demo_drape_and_samples_do_not_penetrate_the_body() {
    let dir = std::env::temp_dir().join(format!("coerce_mh_scene_{}", std::process::id()));
    let spec = coerce_sim::data::DataSpec::demo();
    assert_eq!(spec.body, coerce_body::BodyKind::MakeHuman);
    let scene = coerce_sim::data::scene(&dir, &spec).unwrap();
    let edges = &scene.topo.edges;
    let neutral = coerce_body::Pose::neutral(coerce_body::BodyModel::skeleton(&scene.body));
    let (dv, de) = depth_inside(&scene.body, &neutral, &scene.outfit.placed, edges);
    println!(
        "demo drape: deepest vertex {:.3} mm, edge midpoint {:.3} mm",
        dv * 1e3,
        de * 1e3
    );
    assert!(dv < 1e-3 && de < 3e-3);
    for s in 0..2 {
        let pose = coerce_body::sampler::sample_pose(&scene.body, s, spec.pose_scale).unwrap();
        let (x, st) = scene.simulate(&pose).unwrap();
        let (dv, de) = depth_inside(&scene.body, &pose, &x, edges);
        println!(
            "pose {s}: settled {}, deepest vertex {:.3} mm, edge midpoint {:.3} mm, stretch {:.4}",
            st.settled,
            dv * 1e3,
            de * 1e3,
            st.max_stretch
        );
        assert!(st.settled, "pose {s}: {st:?}");
        assert!(dv < 1e-3 && de < 3e-3, "pose {s}");
        assert!(st.max_stretch <= spec.eps + 1e-6);
    }
}
