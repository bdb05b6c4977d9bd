//! The contract of `coerce export`: glTF 2.0 binaries read back by an independent reader (the
//! `gltf` crate's), and clear errors on bad input. The Khronos validator checks the same files
//! in CI (`tools/viewer/test/validate.mjs`).

use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_mesh::obj::write_obj;
use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_coerce"))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("coerce_export_{}_{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(c: &mut Command) -> (bool, String) {
    let o = c.output().unwrap();
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    (o.status.success(), text)
}

/// The coarse shirt: its rest state (flat) and a frame stretched by 10 % along x, and one
/// moved up by 5 cm.
fn shirt(dir: &Path) -> (PathBuf, PathBuf, PathBuf, usize) {
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let x = g.pillow_positions(0.1);
    let stretched: Vec<f64> = x
        .iter()
        .enumerate()
        .map(|(i, v)| if i % 3 == 0 { 1.1 * v } else { *v })
        .collect();
    let up: Vec<f64> = x
        .iter()
        .enumerate()
        .map(|(i, v)| if i % 3 == 1 { v + 0.05 } else { *v })
        .collect();
    let (r, a, b) = (dir.join("rest.obj"), dir.join("a.obj"), dir.join("b.obj"));
    write_obj(&r, &g.obj_data(&x)).unwrap();
    write_obj(&a, &g.obj_data(&stretched)).unwrap();
    write_obj(&b, &g.obj_data(&up)).unwrap();
    (r, a, b, x.len() / 3)
}

#[test]
fn a_mesh_with_its_rest_state_exports_stretch_colours_pattern_coordinates_and_animation() {
    let d = tmp("contract");
    let (rest, a, b, n) = shirt(&d);
    let out = d.join("a.glb");
    let (ok, text) = run(bin()
        .args(["export", "--mesh"])
        .arg(&a)
        .arg("--rest")
        .arg(&rest)
        .arg("--out")
        .arg(&out));
    assert!(ok, "{text}");
    let bytes = std::fs::read(&out).unwrap();
    let doc = gltf::Gltf::from_slice(&bytes).unwrap();
    let blob = doc.blob.as_deref().unwrap();
    let prim = doc.meshes().next().unwrap().primitives().next().unwrap();
    let r = prim.reader(|_| Some(blob));
    let p: Vec<[f32; 3]> = r.read_positions().unwrap().collect();
    // split at the seams: more vertices than the shirt, never fewer
    assert!(p.len() >= n, "{} < {n}", p.len());
    assert_eq!(r.read_tex_coords(0).unwrap().into_f32().count(), p.len());
    // stretched by 10 % along x: horizontal edges are red (R = 1, G and B < 1), none blue
    let c: Vec<[f32; 3]> = r.read_colors(0).unwrap().into_rgb_f32().collect();
    assert!(c.iter().all(|c| c[0] >= c[2] - 1e-6));
    assert!(c.iter().filter(|c| c[2] < 0.9).count() > p.len() / 4);

    // two frames: one morph target, one animation, the target's offsets 5 cm up minus the
    // stretch
    let anim = d.join("ab.glb");
    let (ok, text) = run(bin()
        .args(["export", "--mesh"])
        .arg(&a)
        .arg("--mesh")
        .arg(&b)
        .arg("--color")
        .arg("checker")
        .arg("--out")
        .arg(&anim));
    assert!(ok, "{text}");
    assert!(text.contains("2 frames"), "{text}");
    let bytes = std::fs::read(&anim).unwrap();
    let doc = gltf::Gltf::from_slice(&bytes).unwrap();
    let blob = doc.blob.as_deref().unwrap();
    assert_eq!(doc.animations().count(), 1);
    assert_eq!(doc.textures().count(), 1);
    let prim = doc.meshes().next().unwrap().primitives().next().unwrap();
    let r = prim.reader(|_| Some(blob));
    let t: Vec<_> = r.read_morph_targets().collect();
    assert_eq!(t.len(), 1);
    let dy: Vec<[f32; 3]> = t[0].0.clone().unwrap().collect();
    assert!(dy.iter().all(|v| (v[1] - 0.05).abs() < 1e-5), "{:?}", dy[0]);
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn bad_export_inputs_are_refused_with_clear_errors() {
    let d = tmp("bad");
    let (rest, a, _, _) = shirt(&d);
    let out = d.join("x.glb");
    let tri = d.join("tri.obj");
    std::fs::write(&tri, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let cases: Vec<(Vec<&std::ffi::OsStr>, &str)> = vec![
        (vec![], "exactly one of --mesh, --data"),
        (
            vec![
                "--mesh".as_ref(),
                a.as_os_str(),
                "--rest".as_ref(),
                tri.as_os_str(),
            ],
            "--rest",
        ),
        (
            vec![
                "--mesh".as_ref(),
                tri.as_os_str(),
                "--color".as_ref(),
                "checker".as_ref(),
            ],
            "pattern coordinates",
        ),
        (
            vec![
                "--mesh".as_ref(),
                tri.as_os_str(),
                "--color".as_ref(),
                "stretch".as_ref(),
            ],
            "rest state",
        ),
        (
            vec![
                "--mesh".as_ref(),
                a.as_os_str(),
                "--mesh".as_ref(),
                tri.as_os_str(),
            ],
            "not the same mesh",
        ),
        (
            vec![
                "--mesh".as_ref(),
                a.as_os_str(),
                "--fps".as_ref(),
                "0".as_ref(),
            ],
            "--fps",
        ),
        (
            vec![
                "--mesh".as_ref(),
                a.as_os_str(),
                "--rest".as_ref(),
                rest.as_os_str(),
                "--body".as_ref(),
                tri.as_os_str(),
                "--body".as_ref(),
                tri.as_os_str(),
            ],
            "one body, or one per frame",
        ),
    ];
    for (args, expect) in cases {
        let (ok, text) = run(bin().arg("export").args(&args).arg("--out").arg(&out));
        assert!(!ok, "{args:?} succeeded");
        assert!(text.contains(expect), "{args:?}: {text}");
        assert!(!text.contains("panicked"), "{text}");
        assert!(!out.exists(), "{args:?} wrote a file");
    }
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn a_samples_simulation_is_made_again_to_its_stored_bytes_and_exported_animated() {
    let d = tmp("simulate");
    let data = d.join("data");
    let (ok, text) = run(bin()
        .args([
            "data",
            "generate",
            "--preset",
            "demo",
            "--train",
            "1",
            "--val",
            "0",
            "--test",
            "1",
            "--body",
            "procedural",
            "--out",
        ])
        .arg(&data));
    assert!(ok, "{text}");
    let out = d.join("sim.glb");
    let (ok, text) = run(bin()
        .args(["export", "--data"])
        .arg(&data)
        .args(["--sample", "test:0", "--simulate", "--out"])
        .arg(&out));
    assert!(ok, "{text}");
    // the simulator is deterministic: the last frame is the data set's r_T to the bit
    assert!(text.contains("exactly the stored r_T"), "{text}");
    let bytes = std::fs::read(&out).unwrap();
    let doc = gltf::Gltf::from_slice(&bytes).unwrap();
    let names: Vec<&str> = doc.meshes().filter_map(|m| m.name()).collect();
    assert_eq!(names, ["cloth", "body"]);
    assert_eq!(doc.animations().count(), 1);
    let blob = doc.blob.as_deref().unwrap();
    for m in doc.meshes() {
        let prim = m.primitives().next().unwrap();
        let targets = prim.reader(|_| Some(blob)).read_morph_targets().count();
        // the drape, the drive steps, the settling steps and r_T
        assert!(
            targets >= 3,
            "{}: {targets} morph targets",
            m.name().unwrap()
        );
    }
    let (ok, text) = run(bin()
        .args(["export", "--mesh"])
        .arg(d.join("none.obj"))
        .args(["--simulate", "--out"])
        .arg(d.join("x.glb")));
    assert!(!ok && text.contains("--simulate needs --data"), "{text}");
    let _ = std::fs::remove_dir_all(d);
}
