//! SMPL-family models: a tiny synthetic model in SMPL's .npz layout, posed and checked against
//! a hand computation.

use coerce_body::smpl::SmplModel;
use coerce_mesh::npy::{write_npz, NpzMember};
use std::f64::consts::FRAC_PI_2;
use std::path::{Path, PathBuf};

/// A three-joint chain along x (joints at 0, 1, 2) and six vertices: one on each bone, one
/// shared by joints 1 and 2, and three joint markers that the regressor averages.
fn write_chain(path: &Path, posedirs: Option<&[f64]>, root_parent: i64) {
    let v = [
        0.5, 0.1, 0.0, // v0 on the root
        1.5, 0.0, 0.1, // v1 on joint 1
        2.5, 0.0, 0.0, // v2 half joint 1, half joint 2
        0.0, 0.0, 0.0, // markers
        1.0, 0.0, 0.0, //
        2.0, 0.0, 0.0,
    ];
    let w = [
        1.0, 0.0, 0.0, //
        0.0, 1.0, 0.0, //
        0.0, 0.5, 0.5, //
        1.0, 0.0, 0.0, //
        0.0, 1.0, 0.0, //
        0.0, 0.0, 1.0,
    ];
    let mut jr = vec![0.0; 3 * 6];
    jr[3] = 1.0; // J0 = v3
    jr[6 + 4] = 1.0; // J1 = v4
    jr[12 + 5] = 1.0; // J2 = v5
    let f = [0i64, 1, 2, 3, 4, 5];
    let kt = [root_parent, 0, 1, 0, 1, 2];
    let mut m = vec![
        NpzMember::F64("v_template", &[6, 3], &v),
        NpzMember::I64("f", &[2, 3], &f),
        NpzMember::F64("weights", &[6, 3], &w),
        NpzMember::F64("J_regressor", &[3, 6], &jr),
        NpzMember::I64("kintree_table", &[2, 3], &kt),
    ];
    if let Some(p) = posedirs {
        m.push(NpzMember::F64("posedirs", &[6, 3, 18], p));
    }
    write_npz(path, &m).unwrap();
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("coerce-smpl-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn close(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

/// Root 90° about z, joint 1 90° about y, joint 2 unrotated.
const POSE: [f64; 9] = [0.0, 0.0, FRAC_PI_2, 0.0, FRAC_PI_2, 0.0, 0.0, 0.0, 0.0];

#[test]
fn smpl_rest_pose_is_the_template_and_a_posed_chain_matches_a_hand_computation() {
    let p = tmp("chain.npz");
    write_chain(&p, None, 4294967295);
    let m = SmplModel::load(&p).unwrap();
    assert_eq!((m.n_joints(), m.n_vertices()), (3, 6));
    let rest = m.pose(&[0.0; 9]).unwrap();
    assert_eq!(rest, m.v_template, "the rest pose is v_template exactly");
    // (on coordinates where (x − J) + J rounds, too)
    let mut odd = m.clone();
    for (k, v) in odd.v_template.iter_mut().enumerate() {
        *v += 0.1 * (k as f64 * 0.7).sin();
    }
    assert_eq!(odd.pose(&[0.0; 9]).unwrap(), odd.v_template);
    let x = m.pose(&POSE).unwrap();
    // R0 = Rz(90°): (x, y, z) → (−y, x, z); R1 = Ry(90°): (x, y, z) → (z, y, −x).
    // v0 = R0 v0 = (−0.1, 0.5, 0); J1 moves to R0 (1, 0, 0) = (0, 1, 0);
    // v1 = R0 R1 (0.5, 0, 0.1) + (0, 1, 0) = R0 (0.1, 0, −0.5) + (0, 1, 0) = (0, 1.1, −0.5);
    // v2 (both joints agree, the chain is rigid past joint 1) = (0, 1, −1.5);
    // markers: J0 = 0, J1 = (0, 1, 0), J2 = (0, 1, −1).
    let want = [
        -0.1, 0.5, 0.0, 0.0, 1.1, -0.5, 0.0, 1.0, -1.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0,
        -1.0,
    ];
    let e = close(&x, &want);
    println!("largest difference from the hand computation {e:.1e}");
    assert!(e < 1e-12, "{x:?}");
}

#[test]
fn smpl_pose_correctives_use_row_major_rotation_entries_of_joints_after_the_root() {
    let p = tmp("chain_posedirs.npz");
    // posedirs[v, c, k]: v0.y gets 0.2·(R1[0,0] − 1), v1.x gets 0.3·R1[0,2]
    let mut pd = vec![0.0; 6 * 3 * 18];
    let at = |v: usize, c: usize, k: usize| (3 * v + c) * 18 + k;
    pd[at(0, 1, 0)] = 0.2;
    pd[at(1, 0, 2)] = 0.3;
    write_chain(&p, Some(&pd), -1);
    let m = SmplModel::load(&p).unwrap();
    assert_eq!(m.pose(&[0.0; 9]).unwrap(), m.v_template);
    let x = m.pose(&POSE).unwrap();
    // R1 = Ry(90°) has R1[0,0] = 0 and R1[0,2] = 1 (R1[2,0] = −1 would be the transposed reading)
    // v0 = (0.5, 0.1 − 0.2, 0) → R0 → (0.1, 0.5, 0)
    // v1 = (1.8, 0, 0.1) → (0, 1, 0) + R0 R1 (0.8, 0, 0.1) = (0, 1.1, −0.8)
    let e = close(&x[..6], &[0.1, 0.5, 0.0, 0.0, 1.1, -0.8]);
    assert!(e < 1e-12, "{:?}", &x[..6]);
}

#[test]
fn smpl_files_that_are_wrong_are_refused_with_the_reason() {
    let p = tmp("chain_ok.npz");
    write_chain(&p, None, -1);
    let m = SmplModel::load(&p).unwrap();
    let e = m.pose(&[0.0; 8]).unwrap_err().to_string();
    assert!(e.contains("three axis-angle numbers per joint"), "{e}");
    assert!(m.pose(&[f64::NAN; 9]).is_err());
    // a missing array, a wrong shape, two roots, a corrupt archive
    let bad = tmp("missing.npz");
    write_npz(&bad, &[NpzMember::F64("v_template", &[1, 3], &[0.0; 3])]).unwrap();
    let e = SmplModel::load(&bad).unwrap_err().to_string();
    assert!(e.contains("no array 'f'"), "{e}");
    let bad = tmp("roots.npz");
    write_chain(&bad, None, -1);
    {
        // rewrite with a kintree whose joint 1 has no parent either
        let v = SmplModel::load(&bad).unwrap().v_template;
        write_npz(
            &bad,
            &[
                NpzMember::F64("v_template", &[6, 3], &v),
                NpzMember::I64("f", &[1, 3], &[0, 1, 2]),
                NpzMember::F64("weights", &[6, 3], &[1.0 / 3.0; 18]),
                NpzMember::F64("J_regressor", &[3, 6], &[1.0 / 6.0; 18]),
                NpzMember::I64("kintree_table", &[2, 3], &[-1, -1, 1, 0, 1, 2]),
            ],
        )
        .unwrap();
    }
    let e = SmplModel::load(&bad).unwrap_err().to_string();
    assert!(e.contains("2 roots"), "{e}");
    let bad = tmp("corrupt.npz");
    std::fs::write(&bad, b"PK\x03\x04 truncated").unwrap();
    assert!(SmplModel::load(&bad).is_err());
}
