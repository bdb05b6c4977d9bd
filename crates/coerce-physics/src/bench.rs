//! Benchmark and test instances: grid sheets and smooth random stretches, deterministic by
//! seed. Used by the test suites, `coerce bench` and the examples.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A flat `nx × ny` vertex grid of spacing `h` in the xy plane, alternating diagonals.
pub fn grid_sheet(nx: usize, ny: usize, h: f64) -> (Vec<f64>, Vec<[usize; 3]>) {
    let mut x = Vec::with_capacity(3 * nx * ny);
    for j in 0..ny {
        for i in 0..nx {
            x.extend_from_slice(&[i as f64 * h, j as f64 * h, 0.0]);
        }
    }
    let mut f = Vec::new();
    for j in 0..ny - 1 {
        for i in 0..nx - 1 {
            let v = j * nx + i;
            if (i + j) % 2 == 0 {
                f.push([v, v + 1, v + nx + 1]);
                f.push([v, v + nx + 1, v + nx]);
            } else {
                f.push([v, v + 1, v + nx]);
                f.push([v + 1, v + nx + 1, v + nx]);
            }
        }
    }
    (x, f)
}

/// A smooth random deformation of `x` (flat, `3n`): four random low-frequency sine waves over a
/// domain of size `size`, with strain amplitude about `amp` (so edges stretch by up to roughly
/// `amp`), plus noise of 2 % of that. Deterministic by `seed`.
pub fn smooth_displacement(x: &[f64], size: f64, amp: f64, seed: u64) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = x.to_vec();
    let n = x.len() / 3;
    let tau = std::f64::consts::TAU;
    let waves: Vec<([f64; 3], [f64; 3], f64)> = (0..4)
        .map(|_| {
            let k = [
                rng.random_range(-3.0..3.0),
                rng.random_range(-3.0..3.0),
                rng.random_range(-1.0..1.0),
            ];
            let d = [
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            ];
            (k, d, rng.random_range(0.0..tau))
        })
        .collect();
    for i in 0..n {
        let p = [x[3 * i] / size, x[3 * i + 1] / size, x[3 * i + 2] / size];
        for (k, d, ph) in &waves {
            let arg = tau * (k[0] * p[0] + k[1] * p[1] + k[2] * p[2]) + ph;
            for a in 0..3 {
                out[3 * i + a] += amp * size / tau / 3.0 * d[a] * arg.sin();
            }
        }
        for a in 0..3 {
            out[3 * i + a] += rng.random_range(-1.0..1.0) * 0.02 * amp * size / (n as f64).sqrt();
        }
    }
    out
}

/// A uniform stretch of `x` (flat, `3n`) by `factor` about its centroid plus a smooth wave of
/// strain amplitude `wave` ([`smooth_displacement`] over a domain of size `size`): with
/// `factor − 1` above the allowed stretch, nearly every edge ends at its bound. Deterministic
/// by `seed`.
pub fn uniform_stretch(x: &[f64], factor: f64, wave: f64, size: f64, seed: u64) -> Vec<f64> {
    let n = x.len() / 3;
    let mut c = [0.0; 3];
    for i in 0..n {
        for a in 0..3 {
            c[a] += x[3 * i + a] / n as f64;
        }
    }
    let waved = smooth_displacement(x, size, wave, seed);
    (0..x.len())
        .map(|k| c[k % 3] + factor * (waved[k] - c[k % 3]))
        .collect()
}

/// Edge length ratios `l / l_rest` (re-exported from `coerce-mesh`).
pub use coerce_mesh::edge_ratios as stretch_ratios;

/// Uniform random vector in `[-1, 1]^len`.
pub fn random_vec(len: usize, seed: u64) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..len).map(|_| rng.random_range(-1.0..1.0)).collect()
}
