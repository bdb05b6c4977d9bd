//! The rasterizer: orthographic cameras from the front (+z) or back (−z), a z-buffer, and
//! two-sided Lambert shading of per-vertex colours or of a texture looked up from per-corner
//! pattern coordinates.

use crate::RenderError;
use glam::{DVec2, DVec3};

/// Which side the camera looks from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum View {
    /// From +z towards −z (the body faces the camera).
    Front,
    /// From −z towards +z.
    Back,
}

/// An orthographic camera framing a box.
#[derive(Clone, Copy, Debug)]
pub struct Camera {
    /// Viewing side.
    pub view: View,
    /// World point at the image centre.
    pub center: DVec3,
    /// World height shown by the image (metres).
    pub height: f64,
    /// Image size in pixels.
    pub width_px: u32,
    /// Image height in pixels.
    pub height_px: u32,
}

impl Camera {
    /// A camera framing the bounding box of `x` (flat), with 5 % margin.
    pub fn framing(view: View, x: &[f64], width_px: u32, height_px: u32) -> Camera {
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for p in x.chunks_exact(3) {
            let v = DVec3::new(p[0], p[1], p[2]);
            lo = lo.min(v);
            hi = hi.max(v);
        }
        let size = hi - lo;
        let aspect = width_px as f64 / height_px as f64;
        let height = (size.y.max(size.x / aspect)) * 1.05;
        Camera {
            view,
            center: 0.5 * (lo + hi),
            height,
            width_px,
            height_px,
        }
    }

    /// Screen position (pixels) and depth (larger is nearer) of a world point.
    fn project(&self, p: DVec3) -> (DVec2, f64) {
        let s = self.height_px as f64 / self.height;
        let d = p - self.center;
        let (sx, depth) = match self.view {
            View::Front => (d.x, d.z),
            View::Back => (-d.x, -d.z),
        };
        (
            DVec2::new(
                self.width_px as f64 / 2.0 + sx * s,
                self.height_px as f64 / 2.0 - d.y * s,
            ),
            depth,
        )
    }

    fn toward_viewer(&self) -> DVec3 {
        match self.view {
            View::Front => DVec3::Z,
            View::Back => -DVec3::Z,
        }
    }
}

/// How a layer is coloured.
#[derive(Clone, Copy)]
pub enum Paint<'a> {
    /// One colour for the whole mesh.
    Flat([f32; 3]),
    /// One colour per vertex, interpolated.
    Vertex(&'a [[f32; 3]]),
    /// Per-corner texture coordinates and a texture function.
    Texture(&'a [[[f64; 2]; 3]], &'a dyn Fn([f64; 2]) -> [f32; 3]),
}

/// A mesh to draw.
pub struct Layer<'a> {
    /// Positions (flat).
    pub positions: &'a [f64],
    /// Triangles.
    pub faces: &'a [[usize; 3]],
    /// Colouring.
    pub paint: Paint<'a>,
}

/// An RGB image with a depth buffer.
pub struct Image {
    /// Width.
    pub width: u32,
    /// Height.
    pub height: u32,
    rgb: Vec<[f32; 3]>,
    depth: Vec<f64>,
}

impl Image {
    /// A blank image with a light background.
    pub fn new(width: u32, height: u32) -> Image {
        let n = (width * height) as usize;
        Image {
            width,
            height,
            rgb: vec![[0.97, 0.97, 0.97]; n],
            depth: vec![f64::NEG_INFINITY; n],
        }
    }

    /// Colour of pixel `(x, y)`.
    pub fn pixel(&self, x: u32, y: u32) -> [f32; 3] {
        self.rgb[(y * self.width + x) as usize]
    }

    /// Draws a layer.
    pub fn draw(&mut self, cam: &Camera, layer: &Layer) -> Result<(), RenderError> {
        let n = layer.positions.len() / 3;
        match &layer.paint {
            Paint::Vertex(c) if c.len() != n => {
                return Err(RenderError::Size(format!(
                    "{} colours for {n} vertices",
                    c.len()
                )))
            }
            Paint::Texture(uv, _) if uv.len() != layer.faces.len() => {
                return Err(RenderError::Size(format!(
                    "{} uv triples for {} faces",
                    uv.len(),
                    layer.faces.len()
                )))
            }
            _ => {}
        }
        let v = |i: usize| {
            DVec3::new(
                layer.positions[3 * i],
                layer.positions[3 * i + 1],
                layer.positions[3 * i + 2],
            )
        };
        let light = (cam.toward_viewer() + DVec3::new(0.3, 0.5, 0.0)).normalize();
        for (f, t) in layer.faces.iter().enumerate() {
            let (a, b, c) = (v(t[0]), v(t[1]), v(t[2]));
            let nrm = (b - a).cross(c - a).normalize_or_zero();
            let shade = (0.35 + 0.65 * nrm.dot(light).abs()) as f32;
            let (pa, za) = cam.project(a);
            let (pb, zb) = cam.project(b);
            let (pc, zc) = cam.project(c);
            let area = (pb - pa).perp_dot(pc - pa);
            if area.abs() < 1e-12 {
                continue;
            }
            let lo = pa.min(pb).min(pc).floor().max(DVec2::ZERO);
            let hi = pa.max(pb).max(pc).ceil().min(DVec2::new(
                self.width as f64 - 1.0,
                self.height as f64 - 1.0,
            ));
            for py in lo.y as u32..=hi.y.max(0.0) as u32 {
                for px in lo.x as u32..=hi.x.max(0.0) as u32 {
                    let p = DVec2::new(px as f64 + 0.5, py as f64 + 0.5);
                    let w0 = (pb - p).perp_dot(pc - p) / area;
                    let w1 = (pc - p).perp_dot(pa - p) / area;
                    let w2 = 1.0 - w0 - w1;
                    if w0 < 0.0 || w1 < 0.0 || w2 < 0.0 {
                        continue;
                    }
                    let z = w0 * za + w1 * zb + w2 * zc;
                    let k = (py * self.width + px) as usize;
                    if z <= self.depth[k] {
                        continue;
                    }
                    self.depth[k] = z;
                    let base = match &layer.paint {
                        Paint::Flat(c) => *c,
                        Paint::Vertex(cs) => {
                            let (ca, cb, cc) = (cs[t[0]], cs[t[1]], cs[t[2]]);
                            [0, 1, 2]
                                .map(|q| w0 as f32 * ca[q] + w1 as f32 * cb[q] + w2 as f32 * cc[q])
                        }
                        Paint::Texture(uv, tex) => {
                            let u = uv[f];
                            tex([
                                w0 * u[0][0] + w1 * u[1][0] + w2 * u[2][0],
                                w0 * u[0][1] + w1 * u[1][1] + w2 * u[2][1],
                            ])
                        }
                    };
                    self.rgb[k] = base.map(|c| c * shade);
                }
            }
        }
        Ok(())
    }

    /// Places `other` to the right of this image (same height).
    pub fn beside(&self, other: &Image) -> Image {
        let h = self.height.max(other.height);
        let mut out = Image::new(self.width + other.width, h);
        for y in 0..h {
            for x in 0..out.width {
                let c = if x < self.width {
                    if y < self.height {
                        self.pixel(x, y)
                    } else {
                        [1.0; 3]
                    }
                } else if y < other.height {
                    other.pixel(x - self.width, y)
                } else {
                    [1.0; 3]
                };
                out.rgb[(y * out.width + x) as usize] = c;
            }
        }
        out
    }

    /// Writes the image as PNG (atomically).
    pub fn save_png(&self, path: &std::path::Path) -> Result<(), RenderError> {
        let err = |m: String| RenderError::Write {
            path: path.display().to_string(),
            msg: m,
        };
        let mut img = image::RgbImage::new(self.width, self.height);
        for (k, c) in self.rgb.iter().enumerate() {
            let px = c.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8);
            img.put_pixel(k as u32 % self.width, k as u32 / self.width, image::Rgb(px));
        }
        let mut bytes = Vec::new();
        img.write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )
        .map_err(|e| err(e.to_string()))?;
        coerce_mesh::obj::write_atomic(path, &bytes).map_err(|e| err(e.to_string()))
    }
}
