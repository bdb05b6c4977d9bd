//! Colour maps.

/// The paper's stretch colour map (Fig. 4a): white at `l/l_rest = 1`, pure red at 1.25, pure
/// blue at 0.75, linear in between and clamped outside.
pub fn stretch_color(ratio: f64) -> [f32; 3] {
    let t = ((ratio - 1.0) / 0.25).clamp(-1.0, 1.0) as f32;
    if t >= 0.0 {
        [1.0, 1.0 - t, 1.0 - t]
    } else {
        [1.0 + t, 1.0 + t, 1.0]
    }
}

/// Per-vertex stretch colours: every vertex takes the mean length ratio of its edges.
pub fn vertex_stretch_colors(x: &[f64], edges: &[[usize; 2]], rest: &[f64]) -> Vec<[f32; 3]> {
    let n = x.len() / 3;
    let mut sum = vec![0.0; n];
    let mut cnt = vec![0usize; n];
    for (&[i, j], r) in edges.iter().zip(coerce_mesh::edge_ratios(x, edges, rest)) {
        for v in [i, j] {
            sum[v] += r;
            cnt[v] += 1;
        }
    }
    (0..n)
        .map(|v| {
            stretch_color(if cnt[v] > 0 {
                sum[v] / cnt[v] as f64
            } else {
                1.0
            })
        })
        .collect()
}

/// A checkerboard in pattern space with squares of side `size` (metres).
pub fn checkerboard(uv: [f64; 2], size: f64) -> [f32; 3] {
    let k = ((uv[0] / size).floor() as i64 + (uv[1] / size).floor() as i64).rem_euclid(2);
    if k == 0 {
        [0.95, 0.95, 0.92]
    } else {
        [0.25, 0.35, 0.6]
    }
}
