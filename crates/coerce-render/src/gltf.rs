//! glTF 2.0 binary (`.glb`) export of cloth and body meshes, for Blender and any glTF viewer.
//!
//! Every mesh is one primitive with smooth normals and, as asked, the stretch colours as
//! `COLOR_0` (the PNGs' colour scale, converted from sRGB to glTF's linear values), pattern
//! space as `TEXCOORD_0` (one texture repeat per two checkerboard squares) and the
//! checkerboard as its base-colour texture. A mesh with several frames is animated by morph
//! targets: frame 0 is the base, frame `k` the `k`-th target, and one animation blends from
//! each frame to the next (linear interpolation of one-hot weights). Vertices are split where
//! a face corner's pattern coordinate differs (the seams), so a frame keeps one position per
//! original vertex.
//!
//! The document is built with the `gltf` crate's typed JSON model and packed with its GLB
//! writer; the output is checked by the Khronos glTF validator in CI
//! (`tools/viewer/test/validate.mjs`).

use crate::RenderError;
use ::gltf::json;
use json::validation::{Checked::Valid, USize64};
use std::collections::HashMap;

/// How a mesh is painted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GltfPaint {
    /// One colour (sRGB, 0–1).
    Flat([f32; 3]),
    /// The mesh's per-vertex colours (sRGB, 0–1), e.g. the stretch map.
    VertexColors,
    /// The pattern-space checkerboard with squares of this side (metres), as a texture.
    Checker(f64),
}

/// Texture coordinates given per face corner, as OBJ files store them.
#[derive(Clone, Copy, Debug)]
pub struct CornerUvs<'a> {
    /// The coordinates (metres of pattern space for garments).
    pub uvs: &'a [[f64; 2]],
    /// For every triangle, the index into `uvs` of each corner.
    pub face_uvs: &'a [[usize; 3]],
}

/// One mesh of the exported scene.
#[derive(Clone, Debug)]
pub struct GltfMesh<'a> {
    /// Its name in the file (and in Blender's outliner).
    pub name: &'a str,
    /// Its positions (flat, metres), one slice per frame; the first is the still mesh.
    pub frames: Vec<&'a [f64]>,
    /// Triangles.
    pub faces: &'a [[usize; 3]],
    /// Per-vertex colours (sRGB, 0–1) of the first frame, written as `COLOR_0`.
    pub colors: Option<&'a [[f32; 3]]>,
    /// Pattern-space coordinates, written as `TEXCOORD_0`.
    pub uvs: Option<CornerUvs<'a>>,
    /// How it is painted.
    pub paint: GltfPaint,
}

/// Seconds between frames of an animated export unless told otherwise (24 frames a second).
pub const DEFAULT_FRAME_SECONDS: f32 = 1.0 / 24.0;

/// The checkerboard's two colours (sRGB), as [`crate::checkerboard`] paints them.
fn checker_colors() -> [[f32; 3]; 2] {
    [
        crate::checkerboard([0.5, 0.5], 1.0),
        crate::checkerboard([1.5, 0.5], 1.0),
    ]
}

/// The glTF binary of `meshes`, animated at `frame_seconds` per frame where a mesh has more
/// than one frame.
pub fn glb(meshes: &[GltfMesh], frame_seconds: f32) -> Result<Vec<u8>, RenderError> {
    if meshes.is_empty() {
        return Err(RenderError::Size("nothing to export".into()));
    }
    if !(frame_seconds > 0.0 && frame_seconds.is_finite()) {
        return Err(RenderError::Size(format!(
            "frame time {frame_seconds} s: must be positive"
        )));
    }
    let mut w = Writer::default();
    let mut nodes = Vec::new();
    for m in meshes {
        let node = w.mesh(m)?;
        if m.frames.len() > 1 {
            w.animate(node, m.frames.len(), frame_seconds);
        }
        nodes.push(node);
    }
    w.finish(nodes)
}

/// The document and its binary chunk as they are built.
#[derive(Default)]
struct Writer {
    root: json::Root,
    bin: Vec<u8>,
    checker: HashMap<u64, json::Index<json::Material>>,
    animation: Option<json::Animation>,
}

/// A mesh with its vertices split where a corner's pattern coordinate differs (the seams):
/// what glTF and WebGL need, one coordinate per vertex.
#[derive(Clone, Debug, PartialEq)]
pub struct SeamSplit {
    /// The original vertex of every split vertex.
    pub vertex_of: Vec<usize>,
    /// The coordinate of every split vertex (empty without coordinates).
    pub uv: Vec<[f32; 2]>,
    /// Triangles over the split vertices, flat.
    pub faces: Vec<u32>,
}

/// Splits the `n` vertices of `faces` where `uvs` gives a corner another coordinate; without
/// coordinates, every vertex stays as it is. Indices and coordinates are checked.
pub fn split_at_seams(
    n: usize,
    faces: &[[usize; 3]],
    uvs: Option<CornerUvs>,
) -> Result<SeamSplit, String> {
    if n > u32::MAX as usize {
        return Err("too many vertices".into());
    }
    let mut out = SeamSplit {
        vertex_of: Vec::new(),
        uv: Vec::new(),
        faces: Vec::with_capacity(3 * faces.len()),
    };
    let mut seen: HashMap<(usize, usize), u32> = HashMap::new();
    for (f, t) in faces.iter().enumerate() {
        for (k, &v) in t.iter().enumerate() {
            if v >= n {
                return Err(format!("face {f} names vertex {v} of {n}"));
            }
            let id = match uvs {
                None => v as u32,
                Some(cu) => {
                    let t = cu
                        .face_uvs
                        .get(f)
                        .ok_or_else(|| format!("no texture coordinates for face {f}"))?[k];
                    let uv = *cu
                        .uvs
                        .get(t)
                        .ok_or_else(|| format!("face {f} names coordinate {t}"))?;
                    if !(uv[0].is_finite() && uv[1].is_finite()) {
                        return Err(format!("texture coordinate {t} is not finite"));
                    }
                    *seen.entry((v, t)).or_insert_with(|| {
                        out.vertex_of.push(v);
                        out.uv.push([uv[0] as f32, uv[1] as f32]);
                        (out.vertex_of.len() - 1) as u32
                    })
                }
            };
            out.faces.push(id);
        }
    }
    if uvs.is_none() {
        out.vertex_of = (0..n).collect();
    }
    Ok(out)
}

/// A mesh primitive's vertex attributes, by semantic.
type Attributes = std::collections::BTreeMap<
    json::validation::Checked<json::mesh::Semantic>,
    json::Index<json::Accessor>,
>;

/// One frame's positions and vertex normals on the split vertices.
struct Frame {
    positions: Vec<[f32; 3]>,
    normals: Vec<[f32; 3]>,
}

impl SeamSplit {
    /// Frame `x` (flat positions of the original vertices of `faces`) on the split vertices.
    fn frame(&self, x: &[f64], faces: &[[usize; 3]]) -> Frame {
        let nv = normals(x, faces);
        Frame {
            positions: self
                .vertex_of
                .iter()
                .map(|&v| [x[3 * v] as f32, x[3 * v + 1] as f32, x[3 * v + 2] as f32])
                .collect(),
            normals: self.vertex_of.iter().map(|&v| nv[v]).collect(),
        }
    }
}

/// Checks the frames and colours of `m` and splits it at its seams.
fn split(m: &GltfMesh) -> Result<SeamSplit, RenderError> {
    let n = m.frames[0].len() / 3;
    let bad = |what: String| RenderError::Size(format!("mesh `{}`: {what}", m.name));
    if m.frames[0].len() != 3 * n || n == 0 {
        return Err(bad("positions are not a non-empty list of 3-vectors".into()));
    }
    for (k, f) in m.frames.iter().enumerate() {
        if f.len() != 3 * n {
            return Err(bad(format!(
                "frame {k} has {} values, not {}",
                f.len(),
                3 * n
            )));
        }
        if let Some(i) = f.iter().position(|v| !v.is_finite()) {
            return Err(bad(format!("frame {k}: coordinate {i} is not finite")));
        }
    }
    if let Some(c) = m.colors {
        if c.len() != n {
            return Err(bad(format!("{} colours for {n} vertices", c.len())));
        }
    }
    split_at_seams(n, m.faces, m.uvs).map_err(bad)
}

/// sRGB (0–1) to glTF's linear colour values.
fn linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// Componentwise bounds of 3-vectors, as the `min` / `max` glTF asks of positions.
fn bounds(v: &[[f32; 3]]) -> (json::Value, json::Value) {
    let mut lo = [f32::INFINITY; 3];
    let mut hi = [f32::NEG_INFINITY; 3];
    for p in v {
        for a in 0..3 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    (
        json::Value::from(lo.to_vec()),
        json::Value::from(hi.to_vec()),
    )
}

/// Unit vertex normals of `x` on the original mesh (smooth across seams), area-weighted; a
/// vertex with none (isolated, or only degenerate faces) gets +z.
fn normals(x: &[f64], faces: &[[usize; 3]]) -> Vec<[f32; 3]> {
    coerce_mesh::mesh::vertex_normals(x, faces)
        .into_iter()
        .map(|n| {
            let l = n.length();
            if l > 0.0 && l.is_finite() {
                [(n.x / l) as f32, (n.y / l) as f32, (n.z / l) as f32]
            } else {
                [0.0, 0.0, 1.0]
            }
        })
        .collect()
}

impl Writer {
    /// Appends `bytes` as a buffer view (4-byte aligned) and returns it.
    fn view(
        &mut self,
        bytes: &[u8],
        target: Option<json::buffer::Target>,
    ) -> json::Index<json::buffer::View> {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        let offset = self.bin.len();
        self.bin.extend_from_slice(bytes);
        self.root.push(json::buffer::View {
            buffer: json::Index::new(0),
            byte_length: USize64::from(bytes.len()),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            name: None,
            target: target.map(Valid),
            extensions: None,
            extras: Default::default(),
        })
    }

    /// An accessor of `count` elements of `type_` over float or u32 `bytes`.
    fn accessor(
        &mut self,
        bytes: &[u8],
        count: usize,
        (component, type_): (json::accessor::ComponentType, json::accessor::Type),
        target: Option<json::buffer::Target>,
        min_max: Option<(json::Value, json::Value)>,
    ) -> json::Index<json::Accessor> {
        let view = self.view(bytes, target);
        let (min, max) = match min_max {
            Some((a, b)) => (Some(a), Some(b)),
            None => (None, None),
        };
        self.root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64::from(count),
            component_type: Valid(json::accessor::GenericComponentType(component)),
            extensions: None,
            extras: Default::default(),
            type_: Valid(type_),
            min,
            max,
            name: None,
            normalized: false,
            sparse: None,
        })
    }

    /// A float VEC3 vertex attribute (with bounds when asked).
    fn vec3(&mut self, v: &[[f32; 3]], with_bounds: bool) -> json::Index<json::Accessor> {
        let bytes: Vec<u8> = v.iter().flatten().flat_map(|c| c.to_le_bytes()).collect();
        let mm = with_bounds.then(|| bounds(v));
        self.accessor(
            &bytes,
            v.len(),
            (
                json::accessor::ComponentType::F32,
                json::accessor::Type::Vec3,
            ),
            Some(json::buffer::Target::ArrayBuffer),
            mm,
        )
    }

    /// The material of `paint`.
    fn material(&mut self, paint: GltfPaint, name: &str) -> json::Index<json::Material> {
        let (base, texture) = match paint {
            GltfPaint::Flat(c) => ([linear(c[0]), linear(c[1]), linear(c[2]), 1.0], None),
            GltfPaint::VertexColors => ([1.0; 4], None),
            GltfPaint::Checker(size) => {
                if let Some(&m) = self.checker.get(&size.to_bits()) {
                    return m;
                }
                ([1.0; 4], Some(self.checker_texture()))
            }
        };
        let m = self.root.push(json::Material {
            double_sided: true,
            name: Some(format!("{name} ({})", paint_name(paint))),
            pbr_metallic_roughness: json::material::PbrMetallicRoughness {
                base_color_factor: json::material::PbrBaseColorFactor(base),
                base_color_texture: texture.map(|index| json::texture::Info {
                    index,
                    tex_coord: 0,
                    extensions: None,
                    extras: Default::default(),
                }),
                metallic_factor: json::material::StrengthFactor(0.0),
                roughness_factor: json::material::StrengthFactor(0.9),
                ..Default::default()
            },
            ..Default::default()
        });
        if let GltfPaint::Checker(size) = paint {
            self.checker.insert(size.to_bits(), m);
        }
        m
    }

    /// The 2 × 2 checkerboard as an embedded PNG, sampled nearest and repeated.
    fn checker_texture(&mut self) -> json::Index<json::Texture> {
        let [light, dark] = checker_colors();
        let px = |c: [f32; 3]| image::Rgb(c.map(|v| (v * 255.0).round() as u8));
        let img = image::RgbImage::from_fn(2, 2, |x, y| {
            if (x + y).is_multiple_of(2) {
                px(light)
            } else {
                px(dark)
            }
        });
        let mut png = Vec::new();
        img.write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
            .expect("encoding a 2 × 2 PNG in memory cannot fail");
        let view = self.view(&png, None);
        let source = self.root.push(json::Image {
            buffer_view: Some(view),
            mime_type: Some(json::image::MimeType("image/png".into())),
            name: Some("checkerboard".into()),
            uri: None,
            extensions: None,
            extras: Default::default(),
        });
        use json::texture::{MagFilter, MinFilter, WrappingMode};
        let sampler = self.root.push(json::texture::Sampler {
            mag_filter: Some(Valid(MagFilter::Nearest)),
            min_filter: Some(Valid(MinFilter::Nearest)),
            name: None,
            wrap_s: Valid(WrappingMode::Repeat),
            wrap_t: Valid(WrappingMode::Repeat),
            extensions: None,
            extras: Default::default(),
        });
        self.root.push(json::Texture {
            name: Some("checkerboard".into()),
            sampler: Some(sampler),
            source,
            extensions: None,
            extras: Default::default(),
        })
    }

    /// Adds `m` as a mesh and a node; returns the node.
    fn mesh(&mut self, m: &GltfMesh) -> Result<json::Index<json::Node>, RenderError> {
        if m.frames.is_empty() {
            return Err(RenderError::Size(format!(
                "mesh `{}` has no frames",
                m.name
            )));
        }
        let s = split(m)?;
        let first = s.frame(m.frames[0], m.faces);
        let attributes = self.attributes(m, &s, &first);
        let indices = self.indices(&s);
        let targets: Vec<json::mesh::MorphTarget> = m.frames[1..]
            .iter()
            .map(|x| self.morph_target(&s.frame(x, m.faces), &first))
            .collect();
        let material = self.material(m.paint, m.name);
        let n_targets = targets.len();
        let mesh = self.root.push(json::Mesh {
            extensions: None,
            extras: Default::default(),
            name: Some(m.name.to_string()),
            primitives: vec![json::mesh::Primitive {
                attributes,
                extensions: None,
                extras: Default::default(),
                indices: Some(indices),
                material: Some(material),
                mode: Valid(json::mesh::Mode::Triangles),
                targets: (n_targets > 0).then_some(targets),
            }],
            weights: (n_targets > 0).then(|| vec![0.0; n_targets]),
        });
        Ok(self.root.push(json::Node {
            mesh: Some(mesh),
            name: Some(m.name.to_string()),
            ..Default::default()
        }))
    }

    /// The vertex attributes of the first frame: positions, normals, and colours and
    /// pattern-space coordinates where `m` has them.
    fn attributes(&mut self, m: &GltfMesh, s: &SeamSplit, first: &Frame) -> Attributes {
        let mut attributes = Attributes::new();
        let positions = self.vec3(&first.positions, true);
        attributes.insert(Valid(json::mesh::Semantic::Positions), positions);
        let normals = self.vec3(&first.normals, false);
        attributes.insert(Valid(json::mesh::Semantic::Normals), normals);
        if let Some(c) = m.colors {
            let lin: Vec<[f32; 3]> = s
                .vertex_of
                .iter()
                .map(|&v| c[v].map(|x| linear(x.clamp(0.0, 1.0))))
                .collect();
            attributes.insert(
                Valid(json::mesh::Semantic::Colors(0)),
                self.vec3(&lin, false),
            );
        }
        if m.uvs.is_some() {
            let scale = match m.paint {
                GltfPaint::Checker(size) => 1.0 / (2.0 * size as f32),
                _ => 1.0,
            };
            let bytes: Vec<u8> =
                s.uv.iter()
                    .flat_map(|t| [t[0] * scale, t[1] * scale])
                    .flat_map(|c| c.to_le_bytes())
                    .collect();
            let a = self.accessor(
                &bytes,
                s.uv.len(),
                (
                    json::accessor::ComponentType::F32,
                    json::accessor::Type::Vec2,
                ),
                Some(json::buffer::Target::ArrayBuffer),
                None,
            );
            attributes.insert(Valid(json::mesh::Semantic::TexCoords(0)), a);
        }
        attributes
    }

    /// The triangles' index accessor.
    fn indices(&mut self, s: &SeamSplit) -> json::Index<json::Accessor> {
        let idx: Vec<u8> = s.faces.iter().flat_map(|i| i.to_le_bytes()).collect();
        self.accessor(
            &idx,
            s.faces.len(),
            (
                json::accessor::ComponentType::U32,
                json::accessor::Type::Scalar,
            ),
            Some(json::buffer::Target::ElementArrayBuffer),
            None,
        )
    }

    /// A later frame as a morph target: its positions and normals less the first frame's.
    fn morph_target(&mut self, frame: &Frame, first: &Frame) -> json::mesh::MorphTarget {
        let minus = |a: &[[f32; 3]], b: &[[f32; 3]]| -> Vec<[f32; 3]> {
            a.iter()
                .zip(b)
                .map(|(a, b)| [a[0] - b[0], a[1] - b[1], a[2] - b[2]])
                .collect()
        };
        json::mesh::MorphTarget {
            positions: Some(self.vec3(&minus(&frame.positions, &first.positions), true)),
            normals: Some(self.vec3(&minus(&frame.normals, &first.normals), false)),
            tangents: None,
        }
    }

    /// Animates the morph weights of `node` (a mesh of `frames` frames): frame `k` at time
    /// `k · dt`, linearly blended to the next.
    fn animate(&mut self, node: json::Index<json::Node>, frames: usize, dt: f32) {
        let t: Vec<f32> = (0..frames).map(|k| k as f32 * dt).collect();
        let tb: Vec<u8> = t.iter().flat_map(|v| v.to_le_bytes()).collect();
        let scalar = (
            json::accessor::ComponentType::F32,
            json::accessor::Type::Scalar,
        );
        let last = *t.last().expect("an animation has frames");
        let input = self.accessor(
            &tb,
            frames,
            scalar,
            None,
            Some((
                json::Value::from(vec![0.0f32]),
                json::Value::from(vec![last]),
            )),
        );
        let targets = frames - 1;
        let mut wts = vec![0.0f32; frames * targets];
        for k in 1..frames {
            wts[k * targets + (k - 1)] = 1.0;
        }
        let wb: Vec<u8> = wts.iter().flat_map(|v| v.to_le_bytes()).collect();
        let output = self.accessor(&wb, frames * targets, scalar, None, None);
        let a = self.animation.get_or_insert_with(|| json::Animation {
            extensions: None,
            extras: Default::default(),
            channels: Vec::new(),
            name: Some("frames".into()),
            samplers: Vec::new(),
        });
        let sampler = json::Index::push(
            &mut a.samplers,
            json::animation::Sampler {
                extensions: None,
                extras: Default::default(),
                input,
                interpolation: Valid(json::animation::Interpolation::Linear),
                output,
            },
        );
        a.channels.push(json::animation::Channel {
            sampler,
            target: json::animation::Target {
                extensions: None,
                extras: Default::default(),
                node,
                path: Valid(json::animation::Property::MorphTargetWeights),
            },
            extensions: None,
            extras: Default::default(),
        });
    }

    /// The scene of `nodes`, the buffer, and the GLB container.
    fn finish(mut self, nodes: Vec<json::Index<json::Node>>) -> Result<Vec<u8>, RenderError> {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        if let Some(a) = self.animation.take() {
            self.root.animations.push(a);
        }
        self.root.buffers.push(json::Buffer {
            byte_length: USize64::from(self.bin.len()),
            name: None,
            uri: None,
            extensions: None,
            extras: Default::default(),
        });
        self.root.asset = json::Asset {
            generator: Some(format!("coerce {}", env!("CARGO_PKG_VERSION"))),
            ..Default::default()
        };
        let scene = self.root.push(json::Scene {
            extensions: None,
            extras: Default::default(),
            name: Some("coerce".into()),
            nodes,
        });
        self.root.scene = Some(scene);
        let text = json::serialize::to_vec(&self.root)
            .map_err(|e| RenderError::Size(format!("glTF document: {e}")))?;
        let glb = ::gltf::binary::Glb {
            header: ::gltf::binary::Header {
                magic: *b"glTF",
                version: 2,
                length: 0,
            },
            json: std::borrow::Cow::Owned(text),
            bin: Some(std::borrow::Cow::Owned(self.bin)),
        };
        glb.to_vec()
            .map_err(|e| RenderError::Size(format!("packing the glTF binary: {e}")))
    }
}

/// A paint's name in material names.
fn paint_name(p: GltfPaint) -> &'static str {
    match p {
        GltfPaint::Flat(_) => "plain",
        GltfPaint::VertexColors => "stretch colours",
        GltfPaint::Checker(_) => "checkerboard",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Positions, faces, coordinates and corner indices of a test mesh.
    type Square = (Vec<f64>, Vec<[usize; 3]>, Vec<[f64; 2]>, Vec<[usize; 3]>);

    /// A unit square of two triangles with a seam: corner coordinates differ on vertex 0.
    fn square() -> Square {
        let x = vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0];
        let faces = vec![[0, 1, 2], [0, 2, 3]];
        let uvs = vec![[0.0, 0.0], [0.1, 0.0], [0.1, 0.1], [0.0, 0.1], [0.5, 0.5]];
        let fuv = vec![[0, 1, 2], [4, 2, 3]];
        (x, faces, uvs, fuv)
    }

    #[test]
    fn a_seam_splits_its_vertex_and_frames_become_morph_targets() {
        let (x, faces, uvs, fuv) = square();
        let x1: Vec<f64> = x.iter().map(|v| v + 0.25).collect();
        let colors = vec![[1.0, 0.0, 0.0]; 4];
        let m = GltfMesh {
            name: "cloth",
            frames: vec![&x, &x1],
            faces: &faces,
            colors: Some(&colors),
            uvs: Some(CornerUvs {
                uvs: &uvs,
                face_uvs: &fuv,
            }),
            paint: GltfPaint::Checker(0.03),
        };
        let bytes = glb(&[m], DEFAULT_FRAME_SECONDS).unwrap();
        let doc = ::gltf::Gltf::from_slice(&bytes).unwrap();
        let blob = doc.blob.as_deref().unwrap();
        let mesh = doc.meshes().next().unwrap();
        let prim = mesh.primitives().next().unwrap();
        let reader = prim.reader(|_| Some(blob));
        let p: Vec<[f32; 3]> = reader.read_positions().unwrap().collect();
        // vertex 0 appears twice (two coordinates), the others once
        assert_eq!(p.len(), 5);
        let idx: Vec<u32> = reader.read_indices().unwrap().into_u32().collect();
        assert_eq!(idx.len(), 6);
        for (k, &i) in idx.iter().enumerate() {
            let v = faces[k / 3][k % 3];
            assert_eq!(
                p[i as usize],
                [x[3 * v] as f32, x[3 * v + 1] as f32, x[3 * v + 2] as f32]
            );
        }
        let t: Vec<[f32; 2]> = reader.read_tex_coords(0).unwrap().into_f32().collect();
        // one repeat per two 3 cm squares
        assert!((t[1][0] - 0.1 / 0.06).abs() < 1e-5, "{:?}", t[1]);
        let morphs: Vec<_> = reader.read_morph_targets().collect();
        assert_eq!(morphs.len(), 1);
        let d: Vec<[f32; 3]> = morphs[0].0.clone().unwrap().collect();
        assert!(d.iter().flatten().all(|v| (v - 0.25).abs() < 1e-6));
        let c: Vec<[f32; 3]> = reader.read_colors(0).unwrap().into_rgb_f32().collect();
        assert_eq!(c[0], [1.0, 0.0, 0.0]);
        assert_eq!(doc.animations().count(), 1);
        assert_eq!(doc.textures().count(), 1);
        assert_eq!(mesh.weights(), Some(&[0.0f32][..]));
    }

    #[test]
    fn wrong_sizes_and_non_finite_positions_are_refused() {
        let (x, faces, _, _) = square();
        let short = &x[..9];
        let m = GltfMesh {
            name: "m",
            frames: vec![&x, short],
            faces: &faces,
            colors: None,
            uvs: None,
            paint: GltfPaint::Flat([0.5; 3]),
        };
        let e = glb(std::slice::from_ref(&m), DEFAULT_FRAME_SECONDS)
            .unwrap_err()
            .to_string();
        assert!(e.contains("frame 1 has 9 values"), "{e}");
        let mut nan = x.clone();
        nan[4] = f64::NAN;
        let m2 = GltfMesh {
            frames: vec![&nan],
            ..m.clone()
        };
        let e = glb(&[m2], DEFAULT_FRAME_SECONDS).unwrap_err().to_string();
        assert!(e.contains("coordinate 4 is not finite"), "{e}");
        let bad_faces = [[0, 1, 7]];
        let m3 = GltfMesh {
            frames: vec![&x],
            faces: &bad_faces,
            ..m
        };
        let e = glb(&[m3], DEFAULT_FRAME_SECONDS).unwrap_err().to_string();
        assert!(e.contains("names vertex 7"), "{e}");
    }

    #[test]
    fn the_same_meshes_give_the_same_bytes() {
        let (x, faces, _, _) = square();
        let m = GltfMesh {
            name: "m",
            frames: vec![&x],
            faces: &faces,
            colors: None,
            uvs: None,
            paint: GltfPaint::Flat([0.5; 3]),
        };
        let a = glb(std::slice::from_ref(&m), DEFAULT_FRAME_SECONDS).unwrap();
        let b = glb(&[m], DEFAULT_FRAME_SECONDS).unwrap();
        assert_eq!(a, b);
        assert_eq!(&a[..4], b"glTF");
    }
}
