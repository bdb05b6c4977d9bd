//! Test meshes and inputs shared by the physics tests.
#![allow(dead_code)]

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A flat `nx × ny` vertex grid of spacing `h` in the xy plane, alternating diagonals.
pub fn grid(nx: usize, ny: usize, h: f64) -> (Vec<f64>, Vec<[usize; 3]>) {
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

/// A smooth random deformation of `x`: a sum of a few low-frequency sinusoids scaled so that
/// edges stretch by up to about `amp`, plus small noise.
pub fn smooth_displacement(x: &[f64], size: f64, amp: f64, seed: u64) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = x.to_vec();
    let n = x.len() / 3;
    let mut waves = Vec::new();
    for _ in 0..4 {
        let k = [rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0)];
        let dir: [f64; 3] = [
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        ];
        let ph: f64 = rng.random_range(0.0..6.28);
        waves.push((k, dir, ph));
    }
    for i in 0..n {
        let (px, py) = (x[3 * i] / size, x[3 * i + 1] / size);
        for (k, dir, ph) in &waves {
            let arg = 6.283 * (k[0] * px + k[1] * py) + ph;
            for a in 0..3 {
                out[3 * i + a] += amp * size / 6.283 / 3.0 * dir[a] * arg.sin();
            }
        }
        for a in 0..3 {
            out[3 * i + a] += rng.random_range(-1.0..1.0) * 0.02 * amp * size / (n as f64).sqrt();
        }
    }
    out
}

/// Uniform random vector in [-1, 1]^len.
pub fn random_vec(len: usize, seed: u64) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..len).map(|_| rng.random_range(-1.0..1.0)).collect()
}

pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
