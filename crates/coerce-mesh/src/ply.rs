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

/// Numbered, trimmed lines of a PLY file.
type Lines<'a> = dyn Iterator<Item = (usize, &'a str)> + 'a;

fn parse_err(name: &str, line: usize, msg: String) -> MeshError {
    MeshError::Parse {
        path: name.to_string(),
        line,
        msg,
    }
}

/// Parses an ASCII PLY file's text (`name` in errors): the `x`, `y`, `z` properties of the
/// vertex element and the vertex-index list of the face element. Binary PLY is refused with a
/// clear error.
pub fn parse_ply(text: &str, name: &str) -> Result<ObjData> {
    let mut lines = text.lines().enumerate().map(|(k, l)| (k + 1, l.trim()));
    if lines.next().map(|(_, l)| l) != Some("ply") {
        return Err(parse_err(name, 1, "not a PLY file (no `ply` line)".into()));
    }
    let elements = header(&mut lines, name)?;
    let mut d = ObjData::default();
    for (ename, count, props) in &elements {
        for _ in 0..*count {
            let Some((ln, l)) = lines.next() else {
                return Err(parse_err(
                    name,
                    0,
                    format!("file ends inside the {ename} element"),
                ));
            };
            let err = |msg: String| parse_err(name, ln, msg);
            match ename.as_str() {
                "vertex" => d.positions.extend_from_slice(&vertex_row(l, props, &err)?),
                "face" => face_row(l, d.positions.len() / 3, &mut d.faces, &err)?,
                _ => {}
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

/// The header after the `ply` line, up to `end_header`: elements in order, each with its
/// property names. A format other than ASCII is an error.
fn header(lines: &mut Lines<'_>, name: &str) -> Result<Vec<Element>> {
    let mut elements: Vec<Element> = Vec::new();
    for (ln, l) in &mut *lines {
        let err = |msg: String| parse_err(name, ln, msg);
        let w: Vec<&str> = l.split_whitespace().collect();
        match w.first().copied() {
            Some("format") if w.get(1) != Some(&"ascii") => {
                return Err(err(format!(
                    "{} PLY is not read; save it as ASCII PLY or OBJ",
                    w.get(1).unwrap_or(&"unknown")
                )));
            }
            Some("element") => {
                let count = w
                    .get(2)
                    .and_then(|c| c.parse().ok())
                    .ok_or_else(|| err(format!("bad element line `{l}`")))?;
                elements.push((w.get(1).unwrap_or(&"").to_string(), count, Vec::new()));
            }
            Some("property") => {
                let Some(e) = elements.last_mut() else {
                    return Err(err("property before any element".into()));
                };
                let list = w.get(1) == Some(&"list");
                e.2.push((w.last().unwrap_or(&"").to_string(), list));
            }
            Some("end_header") => return Ok(elements),
            _ => {}
        }
    }
    Err(parse_err(name, 0, "no `end_header` line".into()))
}

/// One vertex line: its `x`, `y`, `z` (finite), other properties skipped.
fn vertex_row(
    l: &str,
    props: &[(String, bool)],
    err: &dyn Fn(String) -> MeshError,
) -> Result<[f64; 3]> {
    let vals: Vec<&str> = l.split_whitespace().collect();
    if props.iter().any(|p| p.1) || vals.len() < props.len() {
        return Err(err(format!("expected {} vertex values", props.len())));
    }
    let mut xyz = [f64::NAN; 3];
    for (k, (pn, _)) in props.iter().enumerate() {
        if let Some(a) = ["x", "y", "z"].iter().position(|a| a == pn) {
            let v: f64 = vals[k]
                .parse()
                .map_err(|_| err(format!("`{}` is not a number", vals[k])))?;
            if !v.is_finite() {
                return Err(err(format!("non-finite value `{}`", vals[k])));
            }
            xyz[a] = v;
        }
    }
    if xyz.iter().any(|v| v.is_nan()) {
        return Err(err("the vertex element lacks x, y or z".into()));
    }
    Ok(xyz)
}

/// One face line (`k i₀ … i_{k−1}`) over `n` vertices, fanned into triangles pushed onto
/// `faces`.
fn face_row(
    l: &str,
    n: usize,
    faces: &mut Vec<[usize; 3]>,
    err: &dyn Fn(String) -> MeshError,
) -> Result<()> {
    let idx: Vec<usize> = l
        .split_whitespace()
        .map(|v| v.parse::<usize>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|_| err(format!("bad face `{l}`")))?;
    let Some((&k, corners)) = idx.split_first() else {
        return Err(err("empty face line".into()));
    };
    if k < 3 || corners.len() < k {
        return Err(err(format!("face of {k} corners: `{l}`")));
    }
    let c = &corners[..k];
    if let Some(&bad) = c.iter().find(|&&v| v >= n) {
        return Err(err(format!(
            "vertex index {bad}, but the file has {n} vertices"
        )));
    }
    for j in 1..k - 1 {
        let f = [c[0], c[j], c[j + 1]];
        if f[0] == f[1] || f[1] == f[2] || f[0] == f[2] {
            return Err(err(format!("face repeats a vertex: {f:?}")));
        }
        faces.push(f);
    }
    Ok(())
}
