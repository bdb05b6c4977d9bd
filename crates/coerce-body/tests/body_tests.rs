mod common;

use coerce_body::placement::{place_garment, Outfit, TSHIRT_HEM};
use coerce_body::sampler::path;
use coerce_body::{Body, BodyModel, Embedding, Pose, Posed, ProceduralBody};
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_mesh::{validate, Topology, TriMesh};
use glam::{DAffine3, DQuat, DVec3};

fn body() -> ProceduralBody {
    ProceduralBody::new(0.02).unwrap()
}

fn sample_pose(b: &ProceduralBody, seed: u64, scale: f64) -> coerce_body::Result<Pose> {
    coerce_body::sampler::sample_pose(&Body::Procedural(b.clone()), seed, scale)
}

#[test]
fn body_surface_is_a_closed_manifold() {
    let b = body();
    let x = b.rest_vertices();
    let m = TriMesh::new(x.to_vec(), b.faces().to_vec()).unwrap();
    let topo = Topology::new(m.n_vertices(), &m.faces).unwrap();
    println!(
        "body: {} vertices, {} faces, χ = {}",
        m.n_vertices(),
        m.faces.len(),
        topo.euler_characteristic(m.faces.len())
    );
    assert_eq!(topo.boundary_edge_count(), 0, "the body surface is closed");
    // surface nets can pinch a few edges at thin features; they do not affect skinning
    let nm = validate(&m).non_manifold_edges.len();
    println!("{nm} non-manifold edges of {}", topo.edges.len());
    assert!(nm * 200 < topo.edges.len());
    // vertices lie on the zero level set
    let pose = Pose::neutral(b.skeleton());
    let worst = (0..m.n_vertices())
        .map(|i| b.sdf(&pose, m.vertex(i)).0.abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-6, "{worst}");
}

#[test]
fn skinning_is_the_identity_at_the_neutral_pose() {
    let b = body();
    let x = b.skin(&Pose::neutral(b.skeleton())).unwrap();
    let d = x
        .iter()
        .zip(b.rest_vertices())
        .fold(0.0f64, |m, (a, c)| m.max((a - c).abs()));
    assert!(d < 1e-12, "{d}");
    // and not the identity elsewhere
    let p = sample_pose(&b, 5, 0.7).unwrap();
    let y = b.skin(&p).unwrap();
    assert!(y.iter().zip(&x).any(|(a, c)| (a - c).abs() > 0.01));
}

#[test]
fn sdf_sign_and_gradient_agree_with_finite_differences() {
    let b = body();
    let pose = sample_pose(&b, 2, 0.7).unwrap();
    let posed = b.posed(&pose).unwrap();
    let t = posed.transforms();
    let chest = t[b.skeleton().joint("chest").unwrap()].translation;
    assert!(
        posed.sdf(chest + DVec3::new(0.0, 0.06, 0.0)).0 < -0.05,
        "inside the chest"
    );
    assert!(
        posed.sdf(DVec3::new(0.0, 1.3, 2.0)).0 > 0.5,
        "well in front of the body"
    );
    let h = 1e-6;
    let mut worst: f64 = 0.0;
    for k in 0..200 {
        let f = k as f64;
        let p = DVec3::new(
            0.6 * (f * 0.37).sin(),
            1.3 + 0.4 * (f * 0.53).cos(),
            0.2 * (f * 0.71).sin(),
        );
        let (d, g) = posed.sdf(p);
        let fd = common::central_gradient(|q| posed.sdf(q).0, p, h);
        let err = (fd - g).length() / g.length().max(1e-3);
        if d.abs() < 0.3 {
            worst = worst.max(err);
        }
    }
    println!("worst relative gradient error {worst:.2e}");
    assert!(worst < 1e-5);
}

#[test]
fn pose_sampler_is_deterministic_and_inside_limits() {
    let b = body();
    let a = sample_pose(&b, 42, 0.8).unwrap();
    assert_eq!(a, sample_pose(&b, 42, 0.8).unwrap());
    assert_ne!(a, sample_pose(&b, 43, 0.8).unwrap());
    for s in 0..20 {
        let p = sample_pose(&b, s, 1.0).unwrap();
        for (v, d) in p.0.iter().zip(&b.skeleton().dofs) {
            assert!(*v >= d.min && *v <= d.max, "{} = {v}", d.name);
        }
    }
    let n = Pose::neutral(b.skeleton());
    assert_eq!(path(&n, &a, 0.0), n);
    assert_eq!(path(&n, &a, 1.0), a);
    assert!(b.skeleton().check(&Pose(vec![0.0; 3])).is_err());
    assert!(b.skeleton().check(&Pose(vec![f64::NAN; 20])).is_err());
}

#[test]
fn embedding_reproduces_bound_positions_and_follows_rigid_motion_exactly() {
    let b = Body::Procedural(body());
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let outfit = Outfit::new(&b, &g, TSHIRT_HEM, 0.01).unwrap();
    let bv = b.neutral_vertices();
    let e = &outfit.embedding;
    // at the neutral pose r̃ is the bound (closest) point, and r̃ + R Δ is the placed shirt
    let rt = e.positions(bv, b.faces());
    let (cloth, _) = outfit.in_pose(&b, &Pose::neutral(b.skeleton())).unwrap();
    let d = cloth
        .iter()
        .zip(&outfit.placed)
        .fold(0.0f64, |m, (a, c)| m.max((a - c).abs()));
    assert!(d < 1e-12, "{d}");
    let rebound = Embedding::bind(bv, b.faces(), &rt).unwrap();
    let rt2 = rebound.positions(bv, b.faces());
    assert!(rt.iter().zip(&rt2).all(|(a, c)| (a - c).abs() < 1e-9));
    // a rigid motion of the body moves r̃ and the frames rigidly
    let m = DAffine3::from_rotation_translation(
        DQuat::from_euler(glam::EulerRot::XYZ, 0.3, -1.1, 0.7),
        DVec3::new(0.2, -0.5, 1.0),
    );
    let moved: Vec<f64> = bv
        .chunks_exact(3)
        .flat_map(|p| m.transform_point3(DVec3::new(p[0], p[1], p[2])).to_array())
        .collect();
    let rtm = e.positions(&moved, b.faces());
    let f0 = e.frames(bv, b.faces());
    let f1 = e.frames(&moved, b.faces());
    let mut worst: f64 = 0.0;
    for i in 0..e.len() {
        let p = DVec3::new(rt[3 * i], rt[3 * i + 1], rt[3 * i + 2]);
        let q = DVec3::new(rtm[3 * i], rtm[3 * i + 1], rtm[3 * i + 2]);
        worst = worst.max((m.transform_point3(p) - q).length());
        let r = m.matrix3 * f0[i];
        worst = worst.max(
            (r - f1[i])
                .to_cols_array()
                .iter()
                .fold(0.0f64, |a, v| a.max(v.abs())),
        );
    }
    println!("rigid-motion error {worst:.2e}");
    assert!(worst < 1e-12);
    // local ↔ world round trip
    let dl = Embedding::to_local(&f0, &outfit.placed);
    let back = Embedding::to_world(&f0, &dl);
    assert!(back
        .iter()
        .zip(&outfit.placed)
        .all(|(a, c)| (a - c).abs() < 1e-12));
}

#[test]
fn initial_placement_does_not_penetrate_the_body() {
    let b = body();
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let posed = Posed::Procedural(b.posed(&Pose::neutral(b.skeleton())).unwrap());
    let x = place_garment(&g, &posed, TSHIRT_HEM, 0.01);
    let topo = g.topology().unwrap();
    let v = |i: usize| DVec3::new(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
    let vmin = (0..g.n_vertices)
        .map(|i| posed.sdf(v(i)).0)
        .fold(f64::INFINITY, f64::min);
    let emin = topo
        .edges
        .iter()
        .map(|&[i, j]| posed.sdf(0.5 * (v(i) + v(j))).0)
        .fold(f64::INFINITY, f64::min);
    println!("closest vertex {vmin:.4} m, closest edge midpoint {emin:.4} m");
    assert!(vmin >= 0.0099 && emin > 0.0);
}

/// The smooth union without skipping any primitive (the definition).
fn sdf_every_primitive(
    shape: &coerce_body::shape::Shape,
    t: &[DAffine3],
    inv: &[DAffine3],
    p: DVec3,
) -> (f64, DVec3) {
    let mut acc: Option<(f64, DVec3)> = None;
    for (j, prim) in &shape.parts {
        let (d, gl) = prim.eval(inv[*j].transform_point3(p));
        let g = t[*j].transform_vector3(gl);
        acc = Some(match acc {
            None => (d, g),
            Some((d0, g0)) => {
                let (v, wa, wb) = coerce_body::shape::smin(d0, d, shape.blend);
                (v, wa * g0 + wb * g)
            }
        });
    }
    acc.unwrap()
}

#[test]
fn sdf_that_skips_far_primitives_equals_the_full_smooth_union() {
    // `Shape::sdf` skips primitives whose bounding sphere lies a blend width beyond the union
    // so far; the value and gradient must be those of the full union, to the bit (up to the
    // sign of a zero gradient component).
    let b = body();
    let shape = b.shape();
    let mut skipped_somewhere = 0;
    for seed in 0..4 {
        let pose = sample_pose(&b, seed, 0.7).unwrap();
        let posed = b.posed(&pose).unwrap();
        let (t, inv) = (posed.transforms(), posed.inverses());
        for k in 0..3000 {
            let f = k as f64;
            let p = DVec3::new(
                0.9 * (f * 0.37 + seed as f64).sin(),
                1.2 + 0.7 * (f * 0.53).cos(),
                0.4 * (f * 0.71).sin(),
            );
            let (d, g) = posed.sdf(p);
            let (dr, gr) = sdf_every_primitive(shape, t, inv, p);
            assert_eq!(d.to_bits(), dr.to_bits(), "value at {p}: {d} against {dr}");
            assert!(g == gr, "gradient at {p}: {g} against {gr}");
            // every bound that is claimed holds
            for (j, prim) in &shape.parts {
                let local = inv[*j].transform_point3(p);
                let dj = prim.eval(local).0;
                for th in [dj - 0.05, dj - 1e-3, dj + 1e-3, dj + 0.05] {
                    if prim.at_least(local, th) {
                        assert!(dj >= th, "bound claimed {th} > {dj}");
                        skipped_somewhere += 1;
                    }
                }
            }
        }
    }
    println!("{skipped_somewhere} bounds claimed");
    assert!(skipped_somewhere > 1000);
}
