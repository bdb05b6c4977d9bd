//! An axial bending spring: a zero-length spring between the point `(1−u) x_a + u x_b` on the
//! shared edge and the point `(1−v) x_c + v x_d` on the bending edge (Fig. 6),
//!
//! `E = ½ k ‖Σ_q w_q x_q‖²`, with weights `w = (1−u, u, −(1−v), −v)` for `(a, b, c, d)`.
//!
//! Its Hessian `k w wᵀ ⊗ I₃` is positive semi-definite: no fix is needed.

/// An axial bending spring over four vertices.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxialSpring {
    /// Vertices `a, b` (shared edge) and `c, d` (bending edge).
    pub v: [usize; 4],
    /// Weights `(1−u, u, −(1−v), −v)`.
    pub w: [f64; 4],
    /// Stiffness k.
    pub k: f64,
}

impl AxialSpring {
    /// Builds the spring from the closest-point parameters `(u, v)`.
    pub fn new(ab: [usize; 2], cd: [usize; 2], uv: [f64; 2], k: f64) -> Self {
        let [u, v] = uv;
        AxialSpring {
            v: [ab[0], ab[1], cd[0], cd[1]],
            w: [1.0 - u, u, -(1.0 - v), -v],
            k,
        }
    }

    /// The separation vector `Σ w_q x_q`.
    #[inline]
    pub fn separation(&self, x: &[f64]) -> [f64; 3] {
        let mut s = [0.0; 3];
        for q in 0..4 {
            for (a, sa) in s.iter_mut().enumerate() {
                *sa += self.w[q] * x[3 * self.v[q] + a];
            }
        }
        s
    }

    /// Energy.
    #[inline]
    pub fn energy(&self, x: &[f64]) -> f64 {
        let s = self.separation(x);
        0.5 * self.k * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2])
    }

    /// Adds the gradient `k w_q s` to `g`.
    #[inline]
    pub fn add_gradient(&self, x: &[f64], g: &mut [f64]) {
        let s = self.separation(x);
        for q in 0..4 {
            for (a, sa) in s.iter().enumerate() {
                g[3 * self.v[q] + a] += self.k * self.w[q] * sa;
            }
        }
    }
}
