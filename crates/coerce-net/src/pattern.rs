//! The pixel representation of Sec. 2 (Fig. 2): per-vertex values live on images of the
//! garment's panels in 2D pattern space.
//!
//! Each panel gets an `R × R` image covering its pattern bounding box (square pixels, a
//! margin of [`MARGIN`] pixels). [`PatternMap::rasterize`] paints vertex values onto the images
//! by barycentric interpolation over the pattern triangles (pixel centres inside a triangle;
//! just outside the pattern, the nearest triangle's linear extension), then fills the rest by
//! dilation, so that bilinear lookups near the boundary read consistent values. [`PatternMap::sample`] reads the images back at the vertices' pattern coordinates by
//! bilinear interpolation; a seam vertex, which has coordinates in two panels, averages them.
//! Sampling is linear in the images, given once per mesh as `K` (pixel, weight) pairs per
//! vertex, so the network applies it as a gather and a weighted sum (differentiable).
//!
//! Round-trip accuracy (rasterize, then sample), measured by the tests on a smooth field of a
//! few centimetres on the coarse shirt: the largest vertex error is 1.25 %, 0.52 % and 0.25 %
//! of the field's largest value at R = 32, 64 (the default) and 128; the documented tolerance
//! at R ≥ 64 is 2 %.

use coerce_sim::data::DataSet;

/// Margin around each panel's bounding box, in pixels.
pub const MARGIN: f64 = 2.0;

/// The vertex ↔ pixel maps of one garment at one resolution.
#[derive(Clone, Debug)]
pub struct PatternMap {
    /// Image side `R`.
    pub resolution: usize,
    /// Number of panels `P`.
    pub panels: usize,
    /// Vertices.
    pub n: usize,
    /// Taps per vertex (4 bilinear taps × the most panels a vertex is on).
    pub taps: usize,
    /// `n × taps` pixel indices into a stack of panel images `[P, R, R]` (flattened).
    pub index: Vec<usize>,
    /// `n × taps` weights (zero for unused taps; each vertex's weights sum to 1).
    pub weight: Vec<f64>,
    /// Per panel: `(u0, v0, pixels per metre)`.
    frames: Vec<(f64, f64, f64)>,
    faces: Vec<[usize; 3]>,
    corner_px: Vec<[[f64; 2]; 3]>,
    face_panel: Vec<usize>,
}

/// Per panel `(u0, v0, pixels per metre)`: the panel's pattern bounding box, square pixels,
/// centred in the `r × r` image with a margin of [`MARGIN`] pixels.
fn panel_frames(
    corner_uv: &[[[f64; 2]; 3]],
    face_panel: &[usize],
    panels: usize,
    r: f64,
) -> Vec<(f64, f64, f64)> {
    let mut frames = Vec::with_capacity(panels);
    for p in 0..panels {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for (f, uv) in corner_uv.iter().enumerate() {
            if face_panel[f] == p {
                for c in uv {
                    for a in 0..2 {
                        lo[a] = lo[a].min(c[a]);
                        hi[a] = hi[a].max(c[a]);
                    }
                }
            }
        }
        let ext = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-9);
        let s = (r - 2.0 * MARGIN) / ext;
        // centre the box in the image
        let u0 = 0.5 * (lo[0] + hi[0]) - 0.5 * r / s;
        let v0 = 0.5 * (lo[1] + hi[1]) - 0.5 * r / s;
        frames.push((u0, v0, s));
    }
    frames
}

/// The bilinear taps of every vertex over its panels (`occ`: (panel, pixel position) per
/// vertex), each panel's share equal: the number of taps per vertex, the pixel indices into
/// `[P, R, R]` and the weights (`n × taps` each).
fn bilinear_taps(
    occ: &[Vec<(usize, [f64; 2])>],
    resolution: usize,
) -> (usize, Vec<usize>, Vec<f64>) {
    let (n, r) = (occ.len(), resolution as f64);
    let most = occ.iter().map(Vec::len).max().unwrap_or(1).max(1);
    let taps = 4 * most;
    let mut index = vec![0; n * taps];
    let mut weight = vec![0.0; n * taps];
    for (v, o) in occ.iter().enumerate() {
        let share = 1.0 / o.len().max(1) as f64;
        for (k, &(p, px)) in o.iter().enumerate() {
            // pixel centres at integer + 0.5
            let fx = (px[0] - 0.5).clamp(0.0, r - 1.0);
            let fy = (px[1] - 0.5).clamp(0.0, r - 1.0);
            let (i0, j0) = (
                (fx.floor() as usize).min(resolution - 2),
                (fy.floor() as usize).min(resolution - 2),
            );
            let (tx, ty) = (fx - i0 as f64, fy - j0 as f64);
            let base = p * resolution * resolution;
            let taps4 = [
                (i0, j0, (1.0 - tx) * (1.0 - ty)),
                (i0 + 1, j0, tx * (1.0 - ty)),
                (i0, j0 + 1, (1.0 - tx) * ty),
                (i0 + 1, j0 + 1, tx * ty),
            ];
            for (q, (i, j, w)) in taps4.into_iter().enumerate() {
                // row j (v), column i (u)
                index[v * taps + 4 * k + q] = base + j * resolution + i;
                weight[v * taps + 4 * k + q] = share * w;
            }
        }
    }
    (taps, index, weight)
}

impl PatternMap {
    /// Builds the maps from the pattern triangles: `corner_uv[f][c]` are the pattern
    /// coordinates (m) of corner `c` of face `f`, on panel `face_panel[f]`.
    pub fn new(
        n: usize,
        faces: &[[usize; 3]],
        corner_uv: &[[[f64; 2]; 3]],
        face_panel: &[usize],
        resolution: usize,
    ) -> Self {
        let panels = face_panel.iter().copied().max().map_or(0, |p| p + 1);
        let frames = panel_frames(corner_uv, face_panel, panels, resolution as f64);
        let to_px = |p: usize, uv: [f64; 2]| {
            let (u0, v0, s) = frames[p];
            [(uv[0] - u0) * s, (uv[1] - v0) * s]
        };
        let corner_px: Vec<[[f64; 2]; 3]> = corner_uv
            .iter()
            .enumerate()
            .map(|(f, uv)| uv.map(|c| to_px(face_panel[f], c)))
            .collect();
        // the distinct (panel, pixel position) of each vertex
        let mut occ: Vec<Vec<(usize, [f64; 2])>> = vec![Vec::new(); n];
        for (f, t) in faces.iter().enumerate() {
            for c in 0..3 {
                let p = face_panel[f];
                if !occ[t[c]].iter().any(|(q, _)| *q == p) {
                    occ[t[c]].push((p, corner_px[f][c]));
                }
            }
        }
        let (taps, index, weight) = bilinear_taps(&occ, resolution);
        PatternMap {
            resolution,
            panels,
            n,
            taps,
            index,
            weight,
            frames,
            faces: faces.to_vec(),
            corner_px,
            face_panel: face_panel.to_vec(),
        }
    }

    /// The maps of a data set's garment.
    pub fn for_dataset(ds: &DataSet, resolution: usize) -> Self {
        PatternMap::new(
            ds.meta.n_vertices,
            &ds.faces,
            &ds.corner_uv,
            &ds.face_panel,
            resolution,
        )
    }

    /// Pixels per image stack `[P, R, R]`.
    pub fn pixels(&self) -> usize {
        self.panels * self.resolution * self.resolution
    }

    /// Pixels per metre of panel `p`.
    pub fn pixels_per_metre(&self, p: usize) -> f64 {
        self.frames[p].2
    }

    /// Paints `values` (`n × c`, vertex-major) onto `c` image stacks, returned channel-major
    /// as `c × [P, R, R]`.
    pub fn rasterize(&self, values: &[f64], c: usize) -> Vec<f64> {
        let np = self.pixels();
        let mut img = vec![0.0; c * np];
        let mut painted = vec![false; np];
        // each pixel takes the linear function of the triangle it is "most inside" (largest
        // smallest barycentric coordinate): inside a triangle, barycentric interpolation; within
        // two pixels outside the pattern, the nearest triangle's linear extension, so that
        // bilinear lookups at boundary vertices read a consistent field
        let mut best = vec![f64::NEG_INFINITY; np];
        for f in 0..self.faces.len() {
            self.paint_face(f, (values, c), (&mut img, &mut painted, &mut best));
        }
        // dilation: unpainted pixels next to painted ones take their mean, a few rings out
        for _ in 0..(2.0 * MARGIN) as usize + 2 {
            self.dilate(&mut img, &mut painted, c);
        }
        img
    }

    /// Paints face `f`'s linear interpolation of `values` on the pixels where it scores best.
    fn paint_face(
        &self,
        f: usize,
        (values, c): (&[f64], usize),
        (img, painted, best): (&mut [f64], &mut [bool], &mut [f64]),
    ) {
        let (r, np, reach) = (self.resolution, self.pixels(), 2.0);
        let t = self.faces[f];
        let p = self.face_panel[f];
        let [a, b, cc] = self.corner_px[f];
        let lo = [
            a[0].min(b[0]).min(cc[0]) - reach,
            a[1].min(b[1]).min(cc[1]) - reach,
        ];
        let hi = [
            a[0].max(b[0]).max(cc[0]) + reach,
            a[1].max(b[1]).max(cc[1]) + reach,
        ];
        let det = (b[0] - a[0]) * (cc[1] - a[1]) - (cc[0] - a[0]) * (b[1] - a[1]);
        if det.abs() < 1e-18 {
            return;
        }
        let i_lo = (lo[0] - 0.5).ceil().max(0.0) as usize;
        let i_hi = ((hi[0] - 0.5).floor() as isize).min(r as isize - 1);
        let j_lo = (lo[1] - 0.5).ceil().max(0.0) as usize;
        let j_hi = ((hi[1] - 0.5).floor() as isize).min(r as isize - 1);
        if i_hi < 0 || j_hi < 0 {
            return;
        }
        // scale of a barycentric coordinate per pixel: the triangle's size
        let size = det.abs().sqrt().max(1e-9);
        for j in j_lo..=j_hi as usize {
            for i in i_lo..=i_hi as usize {
                let (x, y) = (i as f64 + 0.5, j as f64 + 0.5);
                let l1 = ((x - a[0]) * (cc[1] - a[1]) - (cc[0] - a[0]) * (y - a[1])) / det;
                let l2 = ((b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1])) / det;
                let l0 = 1.0 - l1 - l2;
                // distance-like score: ≥ 0 inside, −(pixels outside) roughly, outside
                let score = l0.min(l1).min(l2) * size;
                let px = p * r * r + j * r + i;
                if score < -reach || score <= best[px] {
                    continue;
                }
                best[px] = score;
                painted[px] = true;
                for ch in 0..c {
                    img[ch * np + px] = l0 * values[t[0] * c + ch]
                        + l1 * values[t[1] * c + ch]
                        + l2 * values[t[2] * c + ch];
                }
            }
        }
    }

    /// One ring of dilation: every unpainted pixel next to painted ones takes their mean.
    fn dilate(&self, img: &mut [f64], painted: &mut [bool], c: usize) {
        let (r, np) = (self.resolution, self.pixels());
        let before = painted.to_vec();
        for p in 0..self.panels {
            for j in 0..r {
                for i in 0..r {
                    let px = p * r * r + j * r + i;
                    if before[px] {
                        continue;
                    }
                    let mut sum = vec![0.0; c];
                    let mut cnt = 0;
                    for (di, dj) in [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)] {
                        let (ii, jj) = (i as i64 + di, j as i64 + dj);
                        if ii < 0 || jj < 0 || ii >= r as i64 || jj >= r as i64 {
                            continue;
                        }
                        let q = p * r * r + jj as usize * r + ii as usize;
                        if before[q] {
                            cnt += 1;
                            for ch in 0..c {
                                sum[ch] += img[ch * np + q];
                            }
                        }
                    }
                    if cnt > 0 {
                        painted[px] = true;
                        for ch in 0..c {
                            img[ch * np + px] = sum[ch] / cnt as f64;
                        }
                    }
                }
            }
        }
    }

    /// Reads `c` channel-major image stacks back at the vertices: `n × c`, vertex-major.
    pub fn sample(&self, img: &[f64], c: usize) -> Vec<f64> {
        let np = self.pixels();
        let mut out = vec![0.0; self.n * c];
        for v in 0..self.n {
            for k in 0..self.taps {
                let (px, w) = (
                    self.index[v * self.taps + k],
                    self.weight[v * self.taps + k],
                );
                for ch in 0..c {
                    out[v * c + ch] += w * img[ch * np + px];
                }
            }
        }
        out
    }
}
