//! Conjugate gradients on a [`BlockPattern`] matrix, with a block-Jacobi (3×3) or any other
//! preconditioner.

use super::BlockPattern;

/// Outcome of a PCG solve.
#[derive(Clone, Copy, Debug)]
pub struct PcgInfo {
    /// Iterations done.
    pub iterations: usize,
    /// Final relative residual `‖b − A x‖₂ / ‖b‖₂`.
    pub residual: f64,
    /// A search direction had non-positive curvature: the matrix is not positive definite.
    pub breakdown: bool,
}

fn inv3(m: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    let d = 1.0 / det;
    [
        [
            (m[1][1] * m[2][2] - m[1][2] * m[2][1]) * d,
            (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * d,
            (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * d,
        ],
        [
            (m[1][2] * m[2][0] - m[1][0] * m[2][2]) * d,
            (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * d,
            (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * d,
        ],
        [
            (m[1][0] * m[2][1] - m[1][1] * m[2][0]) * d,
            (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * d,
            (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * d,
        ],
    ]
}

/// Solves `A x = b` (A SPD, lower-triangle `values` in `p`'s layout) to relative residual
/// `tol`, starting from `x` = 0, with the block-Jacobi preconditioner.
pub fn pcg(
    p: &BlockPattern,
    values: &[f64],
    b: &[f64],
    tol: f64,
    max_iter: usize,
) -> (Vec<f64>, PcgInfo) {
    let n = p.n_vertices();
    let blocks: Vec<[[f64; 3]; 3]> = (0..n).map(|i| inv3(p.diag_block(values, i))).collect();
    let prec = |r: &[f64], z: &mut [f64]| {
        for i in 0..n {
            let m = &blocks[i];
            for a in 0..3 {
                z[3 * i + a] = m[a][0] * r[3 * i] + m[a][1] * r[3 * i + 1] + m[a][2] * r[3 * i + 2];
            }
        }
    };
    pcg_with(p, values, b, tol, max_iter, prec)
}

/// Preconditioned conjugate gradients with any SPD preconditioner `prec(r, z)` (z = P⁻¹ r),
/// for example a Cholesky factorization of a nearby matrix. Stops early, with
/// [`PcgInfo::breakdown`] set, when a search direction has non-positive curvature (A not
/// positive definite along it).
pub fn pcg_with(
    p: &BlockPattern,
    values: &[f64],
    b: &[f64],
    tol: f64,
    max_iter: usize,
    prec: impl FnMut(&[f64], &mut [f64]),
) -> (Vec<f64>, PcgInfo) {
    pcg_by(|x, y| p.mul(values, x, y), b, tol, max_iter, prec)
}

/// [`pcg_with`] for a matrix given by its product `apply(x, y)` (`y = A x`), e.g. one stored
/// in another vertex order.
pub fn pcg_by(
    mut apply: impl FnMut(&[f64], &mut [f64]),
    b: &[f64],
    tol: f64,
    max_iter: usize,
    mut prec: impl FnMut(&[f64], &mut [f64]),
) -> (Vec<f64>, PcgInfo) {
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let bnorm = dot(b, b).sqrt();
    let mut x = vec![0.0; b.len()];
    if bnorm == 0.0 {
        return (
            x,
            PcgInfo {
                iterations: 0,
                residual: 0.0,
                breakdown: false,
            },
        );
    }
    let mut r = b.to_vec();
    let mut z = vec![0.0; b.len()];
    prec(&r, &mut z);
    let mut d = z.clone();
    let mut rz = dot(&r, &z);
    let mut q = vec![0.0; b.len()];
    let mut res = 1.0;
    for it in 0..max_iter {
        apply(&d, &mut q);
        let curvature = dot(&d, &q);
        if !(curvature > 0.0) {
            return (
                x,
                PcgInfo {
                    iterations: it,
                    residual: res,
                    breakdown: true,
                },
            );
        }
        let alpha = rz / curvature;
        // the update and ‖r‖² in one pass (the same sum, in the same order, as a second pass)
        let mut rr = 0.0;
        for (((xk, rk), dk), qk) in x.iter_mut().zip(r.iter_mut()).zip(&d).zip(&q) {
            *xk += alpha * dk;
            *rk -= alpha * qk;
            rr += *rk * *rk;
        }
        res = rr.sqrt() / bnorm;
        if res <= tol {
            return (
                x,
                PcgInfo {
                    iterations: it + 1,
                    residual: res,
                    breakdown: false,
                },
            );
        }
        prec(&r, &mut z);
        let rz_new = dot(&r, &z);
        let beta = rz_new / rz;
        rz = rz_new;
        for k in 0..d.len() {
            d[k] = z[k] + beta * d[k];
        }
    }
    (
        x,
        PcgInfo {
            iterations: max_iter,
            residual: res,
            breakdown: false,
        },
    )
}
