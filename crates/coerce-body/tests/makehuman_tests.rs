//! The MakeHuman body: data, rig, skinning, signed distance, pose sampler.

mod common;

use coerce_body::makehuman::makehuman;
use coerce_body::sampler::sample_pose;
use coerce_body::{Body, BodyModel, Pose};
use coerce_mesh::{validate, Topology, TriMesh};
use glam::{DAffine3, DVec3};
use std::sync::OnceLock;

fn body() -> &'static Body {
    static B: OnceLock<Body> = OnceLock::new();
    B.get_or_init(|| Body::Rigged(makehuman().unwrap()))
}

fn rigged() -> &'static coerce_body::rigged::RiggedBody {
    match body() {
        Body::Rigged(r) => r,
        _ => unreachable!(),
    }
}

#[test]
fn makehuman_mesh_is_closed_outward_and_weights_sum_to_one() {
    let r = rigged();
    let x = r.bind_vertices();
    let m = TriMesh::new(x.to_vec(), r.faces().to_vec()).unwrap();
    let topo = Topology::new(m.n_vertices(), &m.faces).unwrap();
    assert_eq!((m.n_vertices(), m.faces.len()), (13380, 26756));
    assert_eq!(topo.boundary_edge_count(), 0, "closed");
    let rep = validate(&m);
    println!(
        "non-manifold edges {}, zero-area faces {}",
        rep.non_manifold_edges.len(),
        rep.zero_area_faces.len()
    );
    assert!(rep.non_manifold_edges.is_empty());
    // outward: positive enclosed volume of about a person's (50–90 litres)
    let v = |i: usize| m.vertex(i);
    let vol: f64 = m
        .faces
        .iter()
        .map(|t| v(t[0]).dot(v(t[1]).cross(v(t[2]))) / 6.0)
        .sum();
    println!("volume {:.1} l", vol * 1e3);
    assert!(vol > 0.04 && vol < 0.1, "{vol}");
    for (i, w) in r.weights().iter().enumerate() {
        let s: f64 = w.iter().map(|p| p.1).sum();
        assert!((s - 1.0).abs() < 1e-12 && w.len() <= 4, "vertex {i}: {w:?}");
    }
    // the height of an adult, pelvis at 1 m
    let (lo, hi) = x
        .chunks_exact(3)
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p[1]), b.max(p[1])));
    println!("from y = {lo:.3} to {hi:.3} m");
    assert!(hi - lo > 1.5 && hi - lo < 1.9);
}

#[test]
fn skinning_at_the_bind_transforms_is_the_identity_and_the_neutral_pose_moves_only_arms() {
    let r = rigged();
    let sk = r.skeleton();
    let bind: Vec<DAffine3> = r.bind_transforms();
    let y = r.skin_with(&bind);
    let d = y
        .iter()
        .zip(r.bind_vertices())
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(d < 1e-12, "{d}");
    let n = r.neutral_vertices();
    let arm: Vec<usize> = [
        "l_shoulder",
        "l_elbow",
        "l_wrist",
        "r_shoulder",
        "r_elbow",
        "r_wrist",
    ]
    .iter()
    .map(|j| sk.joint(j).unwrap())
    .collect();
    let mut moved_torso = 0.0f64;
    let mut moved_hand = 0.0f64;
    for (i, w) in r.weights().iter().enumerate() {
        let dv = (0..3)
            .map(|k| (n[3 * i + k] - y[3 * i + k]).powi(2))
            .sum::<f64>()
            .sqrt();
        if w.iter().all(|(j, _)| !arm.contains(j)) {
            moved_torso = moved_torso.max(dv);
        }
        if w.iter()
            .any(|(j, v)| *j == sk.joint("l_wrist").unwrap() && *v > 0.99)
        {
            moved_hand = moved_hand.max(dv);
        }
    }
    println!("neutral − bind: torso {moved_torso:.2e} m, hand {moved_hand:.3} m");
    assert!(moved_torso < 1e-12);
    assert!(moved_hand > 0.15, "the arms are raised from the A-pose");
    // the neutral upper arm is 20° below horizontal
    let t = sk.transforms(&Pose::neutral(sk)).unwrap();
    let u = t[sk.joint("l_elbow").unwrap()].translation
        - t[sk.joint("l_shoulder").unwrap()].translation;
    let drop = (-u.y).atan2(u.x.hypot(u.z)).to_degrees();
    println!("neutral arm {drop:.2}° below horizontal");
    assert!((drop - 20.0).abs() < 0.05);
}

#[test]
fn mesh_sdf_sign_and_gradient_agree_with_finite_differences() {
    let b = body();
    let pose = sample_pose(b, 3, 0.7).unwrap();
    let posed = b.posed(&pose).unwrap();
    let sk = b.skeleton();
    let t = sk.transforms(&pose).unwrap();
    let chest = t[sk.joint("chest").unwrap()].translation;
    println!("chest joint at {chest}: {:?}", posed.sdf(chest));
    assert!(posed.sdf(chest).0 < -0.04, "the chest joint is inside");
    assert!(posed.sdf(DVec3::new(0.0, 1.3, 2.0)).0 > 1.5, "far in front");
    // the posed vertices lie on the zero level set
    let x = b.skin(&pose).unwrap();
    let worst_v = x
        .chunks_exact(3)
        .step_by(7)
        .map(|p| posed.sdf(DVec3::new(p[0], p[1], p[2])).0.abs())
        .fold(0.0, f64::max);
    assert!(worst_v < 1e-12, "{worst_v}");
    // sign: along each vertex normal, outside at +5 mm and inside at −2 mm, over the part a
    // T-shirt touches (torso and arms below the chin; the face, fingers and toes hold thin
    // parts and crevices narrower than that; the elbow's inner fold a few exceptions)
    let normals = coerce_mesh::mesh::vertex_normals(&x, b.faces());
    let shirt: Vec<usize> = [
        "pelvis",
        "spine",
        "chest",
        "l_clavicle",
        "l_shoulder",
        "l_elbow",
    ]
    .iter()
    .chain(&["r_clavicle", "r_shoulder", "r_elbow"])
    .map(|n| sk.joint(n).unwrap())
    .collect();
    let dominant = |i: usize| {
        rigged().weights()[i]
            .iter()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap()
            .0
    };
    let (mut ok, mut all) = (0, 0);
    for (i, nrm) in normals.iter().enumerate() {
        let p = DVec3::new(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
        if !shirt.contains(&dominant(i)) || p.y < 0.85 || p.y > 1.6 {
            continue;
        }
        all += 1;
        if posed.sdf(p + 0.005 * *nrm).0 > 0.0 && posed.sdf(p - 0.002 * *nrm).0 < 0.0 {
            ok += 1;
        }
    }
    println!("sign right at {ok} of {all} vertices");
    assert!(ok as f64 > 0.99 * all as f64);
    let h = 1e-6;
    let mut worst: f64 = 0.0;
    for k in 0..300 {
        let f = k as f64;
        let p = DVec3::new(
            0.5 * (f * 0.37).sin(),
            1.25 + 0.35 * (f * 0.53).cos(),
            0.05 + 0.2 * (f * 0.71).sin(),
        );
        let (d, g) = posed.sdf(p);
        let fd = common::central_gradient(|q| posed.sdf(q).0, p, h);
        assert!((g.length() - 1.0).abs() < 1e-9, "unit gradient at {p}");
        let err = (fd - g).length();
        if d.abs() > 0.003 {
            // away from the medial axis, where the nearest point jumps
            worst = worst.max(err.min(1.0));
        }
    }
    println!("worst gradient error {worst:.2e}");
    assert!(worst < 1e-6);
}

#[test]
fn makehuman_pose_sampler_respects_limits_and_keeps_arms_out_of_the_torso() {
    let b = body();
    let sk = b.skeleton();
    assert_eq!(sk.dofs.len(), 20);
    let a = sample_pose(b, 42, 0.8).unwrap();
    assert_eq!(a, sample_pose(b, 42, 0.8).unwrap());
    for s in 0..12 {
        let p = sample_pose(b, s, 1.0).unwrap();
        for (v, d) in p.0.iter().zip(&sk.dofs) {
            assert!(*v >= d.min && *v <= d.max, "{} = {v}", d.name);
        }
        let t = sk.transforms(&p).unwrap();
        let ends: Vec<DVec3> = ["l_elbow", "r_elbow", "l_wrist", "r_wrist"]
            .iter()
            .map(|n| t[sk.joint(n).unwrap()].translation)
            .collect();
        let d = b.torso_distances(&p, &ends).unwrap();
        assert!(d.iter().all(|&v| v > -0.01), "seed {s}: {d:?}");
    }
}

/// Enclosed volume of a closed mesh.
fn volume(x: &[f64], faces: &[[usize; 3]]) -> f64 {
    let v = |i: usize| DVec3::new(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
    faces
        .iter()
        .map(|t| v(t[0]).dot(v(t[1]).cross(v(t[2]))) / 6.0)
        .sum()
}

#[test]
fn dual_quaternion_skinning_agrees_on_rigid_parts_and_keeps_twisted_arms_fuller() {
    let r = rigged();
    let sk = r.skeleton();
    // shoulders twisted by ±1 rad, raised and swung forward, elbows bent
    let mut theta = vec![0.0; 20];
    for (name, v) in [
        ("l_shoulder.abduction", 0.6),
        ("l_shoulder.flexion", 0.8),
        ("l_shoulder.twist", 1.0),
        ("l_elbow.flex", 1.3),
        ("r_shoulder.abduction", 0.6),
        ("r_shoulder.flexion", 0.8),
        ("r_shoulder.twist", -1.0),
        ("r_elbow.flex", 1.3),
    ] {
        theta[sk.dofs.iter().position(|d| d.name == name).unwrap()] = v;
    }
    let pose = Pose(theta);
    let lbs = r.skin_pose(&pose).unwrap();
    let dqs = r.skin_pose_dual_quaternion(&pose).unwrap();
    // a vertex on one joint alone moves rigidly under both
    let mut rigid = 0.0f64;
    for (i, w) in r.weights().iter().enumerate() {
        if w.len() == 1 {
            for k in 0..3 {
                rigid = rigid.max((lbs[3 * i + k] - dqs[3 * i + k]).abs());
            }
        }
    }
    assert!(rigid < 1e-12, "{rigid}");
    let neutral = r.neutral_vertices();
    let dq0 = r.skin_pose_dual_quaternion(&Pose::neutral(sk)).unwrap();
    let d0 = dq0
        .iter()
        .zip(neutral)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    // the neutral pose only raises the arms: blended vertices differ a little between the two
    println!("neutral pose, DQS − LBS: {:.2} mm", d0 * 1e3);
    let (v0, vl, vd) = (
        volume(neutral, r.faces()),
        volume(&lbs, r.faces()),
        volume(&dqs, r.faces()),
    );
    println!(
        "volume: neutral {:.3} l, twisted LBS {:.3} l ({:+.3}), DQS {:.3} l ({:+.3})",
        v0 * 1e3,
        vl * 1e3,
        (vl - v0) * 1e3,
        vd * 1e3,
        (vd - v0) * 1e3
    );
    assert!(
        (vd - v0).abs() < (vl - v0).abs(),
        "DQS keeps more of the volume"
    );
}
