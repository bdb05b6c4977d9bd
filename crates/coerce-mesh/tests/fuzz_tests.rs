//! Property-based fuzzing of the readers (Issue 32): on any bytes, the OBJ, PLY and `.npy`
//! readers return a value or an error, never panic; a mesh they return is well formed. Inputs
//! are built from the formats' own tokens, mutated, so that deep paths are reached; the
//! number of cases is fixed (CI runs the same bounded budget every time).

use coerce_mesh::npy::{npy_bytes, parse_npy};
use coerce_mesh::obj::{parse_obj, ObjData};
use coerce_mesh::ply::parse_ply;
use proptest::prelude::*;

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 4096,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// A read mesh is well formed: indices in range, finite coordinates, no repeated vertex.
fn well_formed(d: &ObjData) {
    let n = d.positions.len() / 3;
    assert_eq!(d.positions.len() % 3, 0);
    assert!(d.positions.iter().all(|v| v.is_finite()));
    for f in &d.faces {
        assert!(f.iter().all(|&v| v < n), "{f:?} of {n}");
        assert!(f[0] != f[1] && f[1] != f[2] && f[0] != f[2]);
    }
}

/// OBJ-like text: lines of statements and numbers, some of them broken.
fn obj_text() -> impl Strategy<Value = String> {
    let token = prop_oneof![
        Just("v".to_string()),
        Just("vt".to_string()),
        Just("f".to_string()),
        Just("g".to_string()),
        Just("o".to_string()),
        Just("#".to_string()),
        Just("\u{feff}".to_string()),
        Just("nan".to_string()),
        Just("1e400".to_string()),
        Just("-0".to_string()),
        Just("1/2/3".to_string()),
        Just("1//2".to_string()),
        Just("/".to_string()),
        (-5i64..12).prop_map(|k| k.to_string()),
        any::<f64>().prop_map(|x| x.to_string()),
        "[ -~]{0,6}",
    ];
    let line = prop::collection::vec(token, 0..6).prop_map(|t| t.join(" "));
    prop::collection::vec(line, 0..24).prop_map(|l| l.join("\n"))
}

/// PLY-like text: a plausible header (sometimes wrong) and a body of numbers.
fn ply_text() -> impl Strategy<Value = String> {
    (
        0usize..6,
        0usize..4,
        prop::bool::ANY,
        prop::collection::vec(prop::collection::vec(-2i64..8, 0..6), 0..14),
        "[ -~]{0,8}",
    )
        .prop_map(|(nv, nf, ascii, rows, junk)| {
            let fmt = if ascii {
                "ascii"
            } else {
                "binary_little_endian"
            };
            let mut s = format!(
                "ply\nformat {fmt} 1.0\nelement vertex {nv}\nproperty float x\nproperty float y\nproperty float z\nelement face {nf}\nproperty list uchar int vertex_indices\n{junk}\nend_header\n"
            );
            for r in rows {
                let t: Vec<String> = r.iter().map(|v| v.to_string()).collect();
                s.push_str(&t.join(" "));
                s.push('\n');
            }
            s
        })
}

/// `.npy`-like bytes: a valid file of some dtype and shape, then bytes flipped, cut or added.
fn npy_file() -> impl Strategy<Value = Vec<u8>> {
    (
        prop_oneof![
            Just("<f8"),
            Just("<f4"),
            Just(">f8"),
            Just("<i8"),
            Just("<u4"),
            Just("|u1"),
            Just("<c16")
        ],
        prop::collection::vec(0usize..5, 0..4),
        prop::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 0..4),
        prop::option::of(any::<prop::sample::Index>()),
        prop::collection::vec(any::<u8>(), 0..16),
    )
        .prop_map(|(descr, shape, flips, cut, extra)| {
            let n: usize = shape.iter().product();
            let width = descr[2..].parse::<usize>().unwrap_or(1);
            let mut b = npy_bytes(descr, &shape, &vec![7u8; n * width]);
            for (i, v) in flips {
                let k = i.index(b.len());
                b[k] = v;
            }
            if let Some(c) = cut {
                b.truncate(c.index(b.len() + 1));
            }
            b.extend(extra);
            b
        })
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn obj_reader_never_panics_and_returns_well_formed_meshes(text in obj_text()) {
        if let Ok(d) = parse_obj(&text, "fuzz.obj") {
            well_formed(&d);
        }
    }

    #[test]
    fn obj_reader_never_panics_on_arbitrary_text(text in "\\PC{0,200}") {
        if let Ok(d) = parse_obj(&text, "fuzz.obj") {
            well_formed(&d);
        }
    }

    #[test]
    fn ply_reader_never_panics_and_returns_well_formed_meshes(text in ply_text()) {
        if let Ok(d) = parse_ply(&text, "fuzz.ply") {
            well_formed(&d);
        }
    }

    #[test]
    fn npy_reader_never_panics_and_sizes_agree(bytes in npy_file()) {
        if let Ok(a) = parse_npy(&bytes, "fuzz.npy") {
            let n: usize = a.shape.iter().product();
            prop_assert_eq!(a.len(), n);
        }
    }

    #[test]
    fn npy_reader_never_panics_on_arbitrary_bytes(bytes in prop::collection::vec(any::<u8>(), 0..200)) {
        let mut b = b"\x93NUMPY\x01\x00".to_vec();
        b.extend(bytes);
        let _ = parse_npy(&b, "fuzz.npy");
    }
}
