//! PLY: ASCII output with per-vertex colours, and reading ASCII PLY triangle meshes (vertex
//! `x y z` and a face list; other properties are skipped, polygons fanned into triangles).

use crate::obj::{write_atomic, ObjData};
use crate::{MeshError, Result};
use std::fmt::Write as _;
use std::path::Path;

/// Writes a triangle mesh with per-vertex RGB colours (`colors.len()` must equal the vertex
/// count) as ASCII PLY, atomically.
pub fn write_ply(
    path: impl AsRef<Path>,
    positions: &[f64],
    faces: &[[usize; 3]],
    colors: &[[u8; 3]],
) -> Result<()> {
    let n = positions.len() / 3;
    if colors.len() != n {
        return Err(crate::MeshError::Size(format!(
            "{} colours for {n} vertices",
            colors.len()
        )));
    }
    let mut s = String::new();
    let _ = write!(
        s,
        "ply\nformat ascii 1.0\ncomment written by coerce\nelement vertex {n}\n\
         property double x\nproperty double y\nproperty double z\n\
         property uchar red\nproperty uchar green\nproperty uchar blue\n\
         element face {}\nproperty list uchar int vertex_indices\nend_header\n",
        faces.len()
    );
    for (p, c) in positions.chunks_exact(3).zip(colors) {
        let _ = writeln!(s, "{} {} {} {} {} {}", p[0], p[1], p[2], c[0], c[1], c[2]);
    }
    for f in faces {
        let _ = writeln!(s, "3 {} {} {}", f[0], f[1], f[2]);
    }
    write_atomic(path.as_ref(), s.as_bytes())
}

/// A PLY header element: its name, count, and property names (`true`: a list property).
type Element = (String, usize, Vec<(String, bool)>);

/// Parses an ASCII PLY file's text (`name` in errors): the `x`, `y`, `z` properties of the
/// vertex element and the vertex-index list of the face element. Binary PLY is refused with a
/// clear error.
pub fn parse_ply(text: &str, name: &str) -> Result<ObjData> {
    let err = |line: usize, msg: String| MeshError::Parse {
        path: name.to_string(),
        line,
        msg,
    };
    let mut lines = text.lines().enumerate().map(|(k, l)| (k + 1, l.trim()));
    if lines.next().map(|(_, l)| l) != Some("ply") {
        return Err(err(1, "not a PLY file (no `ply` line)".into()));
    }
    // the header: elements in order, each with its property names (`list` marks a list)
    let mut elements: Vec<Element> = Vec::new();
    let mut ended = false;
    for (ln, l) in lines.by_ref() {
        let w: Vec<&str> = l.split_whitespace().collect();
        match w.first().copied() {
            Some("format") if w.get(1) != Some(&"ascii") => {
                return Err(err(
                    ln,
                    format!(
                        "{} PLY is not read; save it as ASCII PLY or OBJ",
                        w.get(1).unwrap_or(&"unknown")
                    ),
                ));
            }
            Some("element") => {
                let count = w
                    .get(2)
                    .and_then(|c| c.parse().ok())
                    .ok_or_else(|| err(ln, format!("bad element line `{l}`")))?;
                elements.push((w.get(1).unwrap_or(&"").to_string(), count, Vec::new()));
            }
            Some("property") => {
                let Some(e) = elements.last_mut() else {
                    return Err(err(ln, "property before any element".into()));
                };
                let list = w.get(1) == Some(&"list");
                let pname = w.last().unwrap_or(&"").to_string();
                e.2.push((pname, list));
            }
            Some("end_header") => {
                ended = true;
                break;
            }
            _ => {}
        }
    }
    if !ended {
        return Err(err(0, "no `end_header` line".into()));
    }
    let mut d = ObjData::default();
    let mut nv = None;
    for (ename, count, props) in &elements {
        for _ in 0..*count {
            let Some((ln, l)) = lines.next() else {
                return Err(err(0, format!("file ends inside the {ename} element")));
            };
            let vals: Vec<&str> = l.split_whitespace().collect();
            if ename == "vertex" {
                let mut xyz = [f64::NAN; 3];
                if props.iter().any(|p| p.1) || vals.len() < props.len() {
                    return Err(err(ln, format!("expected {} vertex values", props.len())));
                }
                for (k, (pn, _)) in props.iter().enumerate() {
                    let axis = ["x", "y", "z"].iter().position(|a| a == pn);
                    if let Some(a) = axis {
                        let v: f64 = vals[k]
                            .parse()
                            .map_err(|_| err(ln, format!("`{}` is not a number", vals[k])))?;
                        if !v.is_finite() {
                            return Err(err(ln, format!("non-finite value `{}`", vals[k])));
                        }
                        xyz[a] = v;
                    }
                }
                if xyz.iter().any(|v| v.is_nan()) {
                    return Err(err(ln, "the vertex element lacks x, y or z".into()));
                }
                d.positions.extend_from_slice(&xyz);
            } else if ename == "face" {
                let n = nv.unwrap_or(d.positions.len() / 3);
                nv = Some(n);
                let idx: Vec<usize> = vals
                    .iter()
                    .map(|v| v.parse::<usize>())
                    .collect::<std::result::Result<_, _>>()
                    .map_err(|_| err(ln, format!("bad face `{l}`")))?;
                let Some((&k, corners)) = idx.split_first() else {
                    return Err(err(ln, "empty face line".into()));
                };
                if k < 3 || corners.len() < k {
                    return Err(err(ln, format!("face of {k} corners: `{l}`")));
                }
                let c = &corners[..k];
                if let Some(&bad) = c.iter().find(|&&v| v >= n) {
                    return Err(err(
                        ln,
                        format!("vertex index {bad}, but the file has {n} vertices"),
                    ));
                }
                for j in 1..k - 1 {
                    let f = [c[0], c[j], c[j + 1]];
                    if f[0] == f[1] || f[1] == f[2] || f[0] == f[2] {
                        return Err(err(ln, format!("face repeats a vertex: {f:?}")));
                    }
                    d.faces.push(f);
                }
            }
        }
    }
    if d.positions.is_empty() || d.faces.is_empty() {
        return Err(MeshError::Empty(format!(
            "{name}: {} vertices, {} faces",
            d.positions.len() / 3,
            d.faces.len()
        )));
    }
    d.face_groups = vec![None; d.faces.len()];
    Ok(d)
}
