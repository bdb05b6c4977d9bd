//! Wavefront OBJ: `v`, `vt`, `f` (in the forms `a`, `a/b`, `a/b/c`, `a//c`, negative indices
//! allowed; polygons are fan-triangulated) and `g`/`o` groups. Other statements are skipped.
//! Every error names the line and the problem.

use crate::{MeshError, Result, TriMesh};
use std::fmt::Write as _;
use std::path::Path;

/// The contents of an OBJ file.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ObjData {
    /// Vertex positions, flat.
    pub positions: Vec<f64>,
    /// Texture coordinates `(u, v)`.
    pub uvs: Vec<[f64; 2]>,
    /// Triangles (vertex indices).
    pub faces: Vec<[usize; 3]>,
    /// Texture-coordinate indices of every triangle's corners, when the file gives them for every
    /// face.
    pub face_uvs: Option<Vec<[usize; 3]>>,
    /// Group (or object) names, in order of first appearance.
    pub groups: Vec<String>,
    /// Group index of every face (`None` before the first `g`/`o`).
    pub face_groups: Vec<Option<usize>>,
}

impl ObjData {
    /// The triangle mesh, checked.
    pub fn mesh(&self) -> Result<TriMesh> {
        TriMesh::new(self.positions.clone(), self.faces.clone())
    }
}

/// Reads a triangle mesh: an OBJ file, or an ASCII PLY file (told by its first line,
/// whatever its name; [`crate::ply::parse_ply`]).
pub fn read_obj(path: impl AsRef<Path>) -> Result<ObjData> {
    let p = path.as_ref();
    let text = std::fs::read_to_string(p).map_err(|e| MeshError::Io {
        path: p.display().to_string(),
        source: e,
    })?;
    let name = p.display().to_string();
    let body = text.strip_prefix('\u{feff}').unwrap_or(&text);
    if body.lines().next().map(str::trim) == Some("ply") {
        return crate::ply::parse_ply(body, &name);
    }
    parse_obj(&text, &name)
}

/// Parses OBJ text; `name` is used in error messages. A byte-order mark at the start is
/// skipped.
pub fn parse_obj(text: &str, name: &str) -> Result<ObjData> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut p = Parser {
        name,
        d: ObjData::default(),
        group: None,
        raw_faces: Vec::new(),
    };
    for (k, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let mut it = line.split_whitespace();
        let tag = it.next().unwrap_or("");
        let rest: Vec<&str> = it.collect();
        p.statement(k + 1, tag, &rest)?;
    }
    p.finish()
}

/// A face as read: its line, and its corners as resolved (vertex, texture) indices.
type RawFace = (usize, Vec<(usize, Option<usize>)>);

/// The state of [`parse_obj`].
struct Parser<'a> {
    name: &'a str,
    d: ObjData,
    /// The current group.
    group: Option<usize>,
    /// Faces are triangulated at the end.
    raw_faces: Vec<RawFace>,
}

impl Parser<'_> {
    fn err(&self, line: usize, msg: String) -> MeshError {
        MeshError::Parse {
            path: self.name.to_string(),
            line,
            msg,
        }
    }

    /// A finite number.
    fn num(&self, ln: usize, s: &str) -> Result<f64> {
        let v: f64 = s
            .parse()
            .map_err(|_| self.err(ln, format!("`{s}` is not a number")))?;
        if !v.is_finite() {
            return Err(self.err(ln, format!("non-finite value `{s}`")));
        }
        Ok(v)
    }

    /// One statement of line `ln`.
    fn statement(&mut self, ln: usize, tag: &str, rest: &[&str]) -> Result<()> {
        match tag {
            "v" => {
                if rest.len() < 3 {
                    let msg = format!("vertex needs 3 coordinates, got {}", rest.len());
                    return Err(self.err(ln, msg));
                }
                for s in &rest[..3] {
                    let v = self.num(ln, s)?;
                    self.d.positions.push(v);
                }
                for s in &rest[3..] {
                    self.num(ln, s)?; // w or colour: checked, ignored
                }
            }
            "vt" => {
                if rest.is_empty() {
                    let msg = "texture coordinate needs at least 1 value".into();
                    return Err(self.err(ln, msg));
                }
                let u = self.num(ln, rest[0])?;
                let v = if rest.len() > 1 {
                    self.num(ln, rest[1])?
                } else {
                    0.0
                };
                self.d.uvs.push([u, v]);
            }
            "f" => self.face(ln, rest)?,
            "g" | "o" => {
                let gname = rest.join(" ");
                let idx = match self.d.groups.iter().position(|g| *g == gname) {
                    Some(i) => i,
                    None => {
                        self.d.groups.push(gname);
                        self.d.groups.len() - 1
                    }
                };
                self.group = Some(idx);
            }
            t if !t.chars().all(|c| c.is_ascii_graphic()) => {
                let msg = format!(
                    "statement `{}` holds invisible or non-ASCII characters (a byte-order mark inside the file?)",
                    t.escape_unicode()
                );
                return Err(self.err(ln, msg));
            }
            _ => {}
        }
        Ok(())
    }

    /// A face: its corners `v`, `v/t`, `v/t/n` or `v//n`, relative indices resolved against
    /// the counts so far.
    fn face(&mut self, ln: usize, rest: &[&str]) -> Result<()> {
        if rest.len() < 3 {
            let msg = format!("face needs at least 3 vertices, got {}", rest.len());
            return Err(self.err(ln, msg));
        }
        let nv = (self.d.positions.len() / 3) as i64;
        let nt = self.d.uvs.len() as i64;
        let mut resolved = Vec::with_capacity(rest.len());
        for s in rest {
            let mut parts = s.split('/');
            let vi: i64 = parts
                .next()
                .unwrap_or("")
                .parse()
                .map_err(|_| self.err(ln, format!("bad face vertex `{s}`")))?;
            let ti = match parts.next() {
                Some("") | None => None,
                Some(t) => Some(
                    t.parse::<i64>()
                        .map_err(|_| self.err(ln, format!("bad texture index in `{s}`")))?,
                ),
            };
            let v = resolve(vi, nv).ok_or_else(|| {
                self.err(
                    ln,
                    format!("vertex index {vi} out of range (1..={nv} so far)"),
                )
            })?;
            let t = match ti {
                Some(t) => Some(resolve(t, nt).ok_or_else(|| {
                    self.err(
                        ln,
                        format!("texture index {t} out of range (1..={nt} so far)"),
                    )
                })?),
                None => None,
            };
            resolved.push((v, t));
        }
        self.raw_faces.push((ln, resolved));
        self.d
            .face_groups
            .extend(std::iter::repeat_n(self.group, rest.len() - 2));
        Ok(())
    }

    /// Fan-triangulates the faces and checks that the mesh is not empty.
    fn finish(mut self) -> Result<ObjData> {
        let mut face_uvs: Vec<[usize; 3]> = Vec::new();
        let mut all_have_uv = true;
        for (ln, corners) in std::mem::take(&mut self.raw_faces) {
            for k in 1..corners.len() - 1 {
                let tri = [corners[0], corners[k], corners[k + 1]];
                let f = [tri[0].0, tri[1].0, tri[2].0];
                if f[0] == f[1] || f[1] == f[2] || f[0] == f[2] {
                    let msg = format!("face repeats a vertex: {:?}", f.map(|v| v + 1));
                    return Err(self.err(ln, msg));
                }
                self.d.faces.push(f);
                match (tri[0].1, tri[1].1, tri[2].1) {
                    (Some(a), Some(b), Some(c)) => face_uvs.push([a, b, c]),
                    _ => all_have_uv = false,
                }
            }
        }
        if self.d.positions.is_empty() {
            return Err(self.err(0, "empty mesh: no vertices".into()));
        }
        if self.d.faces.is_empty() {
            return Err(self.err(0, "empty mesh: no faces".into()));
        }
        if all_have_uv && !face_uvs.is_empty() {
            self.d.face_uvs = Some(face_uvs);
        }
        Ok(self.d)
    }
}

fn resolve(i: i64, n: i64) -> Option<usize> {
    let r = if i > 0 {
        i - 1
    } else if i < 0 {
        n + i
    } else {
        return None;
    };
    (r >= 0 && r < n).then_some(r as usize)
}

/// Writes `data` as OBJ text. Numbers are written in Rust's shortest round-trip form, so reading
/// the file back gives the same bits.
pub fn obj_string(data: &ObjData) -> String {
    let mut s = String::with_capacity(data.positions.len() * 12 + data.faces.len() * 20);
    s.push_str("# written by coerce\n");
    for p in data.positions.chunks_exact(3) {
        let _ = writeln!(s, "v {} {} {}", p[0], p[1], p[2]);
    }
    for t in &data.uvs {
        let _ = writeln!(s, "vt {} {}", t[0], t[1]);
    }
    let mut cur: Option<usize> = None;
    for (f, tri) in data.faces.iter().enumerate() {
        let g = data.face_groups.get(f).copied().flatten();
        if g != cur {
            if let Some(gi) = g {
                let _ = writeln!(s, "g {}", data.groups[gi]);
            }
            cur = g;
        }
        match &data.face_uvs {
            Some(fu) => {
                let t = fu[f];
                let _ = writeln!(
                    s,
                    "f {}/{} {}/{} {}/{}",
                    tri[0] + 1,
                    t[0] + 1,
                    tri[1] + 1,
                    t[1] + 1,
                    tri[2] + 1,
                    t[2] + 1
                );
            }
            None => {
                let _ = writeln!(s, "f {} {} {}", tri[0] + 1, tri[1] + 1, tri[2] + 1);
            }
        }
    }
    s
}

/// Writes an OBJ file atomically (to a temporary file beside it, then renamed).
pub fn write_obj(path: impl AsRef<Path>, data: &ObjData) -> Result<()> {
    write_atomic(path.as_ref(), obj_string(data).as_bytes())
}

/// Writes a plain mesh (positions and faces only) as OBJ, atomically.
pub fn write_mesh_obj(
    path: impl AsRef<Path>,
    positions: &[f64],
    faces: &[[usize; 3]],
) -> Result<()> {
    let d = ObjData {
        positions: positions.to_vec(),
        faces: faces.to_vec(),
        face_groups: vec![None; faces.len()],
        ..Default::default()
    };
    write_obj(path, &d)
}

pub use crate::files::write_atomic;
