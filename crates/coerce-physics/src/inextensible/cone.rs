//! The second-order cone `Q⁴ = {(q₀, q₁) : ‖q₁‖ ≤ q₀}` of one edge constraint, with the
//! operations a primal–dual interior-point method needs: the Jordan product `q ∘ p`
//! (Sec. 4: `q ∘ p = (qᵀp, q₀p₁ + p₀q₁)`), its inverse, Nesterov–Todd scaling and the largest
//! step that stays in the cone.
//!
//! With `J = diag(1, −1, −1, −1)`, the NT scaling point of `(s, z)` is
//! `w̄ = (s̄ + J z̄) / (2γ)`, `s̄ = s/√(sᵀJs)`, `z̄ = z/√(zᵀJz)`, `γ = √((1 + s̄ᵀz̄)/2)`, and
//! `W = η W̄` with `η = (sᵀJs / zᵀJz)^{1/4}`, `W̄ = [w̄₀ w̄₁ᵀ; w̄₁ I + w̄₁w̄₁ᵀ/(1 + w̄₀)]`.
//! It satisfies `W z = W⁻¹ s = λ`, and `W⁻² = η⁻² (2 (Jw̄)(Jw̄)ᵀ − J)`.

/// A vector of the 4-dimensional cone space.
pub type V4 = [f64; 4];

/// `qᵀ J q = q₀² − ‖q₁‖²`.
#[inline]
pub fn jdot(q: &V4) -> f64 {
    // (q₀ − ‖q₁‖)(q₀ + ‖q₁‖): no cancellation between q₀² and ‖q₁‖² near the boundary
    let n1 = (q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    (q[0] - n1) * (q[0] + n1)
}

/// `(q₀ − ‖q₁‖)`: how far inside the cone `q` is (negative outside).
#[inline]
pub fn margin(q: &V4) -> f64 {
    q[0] - (q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt()
}

#[inline]
fn dot(a: &V4, b: &V4) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

/// Jordan product `q ∘ p`.
#[inline]
pub fn circ(q: &V4, p: &V4) -> V4 {
    [
        dot(q, p),
        q[0] * p[1] + p[0] * q[1],
        q[0] * p[2] + p[0] * q[2],
        q[0] * p[3] + p[0] * q[3],
    ]
}

/// Solves `λ ∘ u = v` for `u` (λ in the interior).
#[inline]
pub fn inv_circ(l: &V4, v: &V4) -> V4 {
    let det = jdot(l);
    let u0 = (l[0] * v[0] - l[1] * v[1] - l[2] * v[2] - l[3] * v[3]) / det;
    [
        u0,
        (v[1] - u0 * l[1]) / l[0],
        (v[2] - u0 * l[2]) / l[0],
        (v[3] - u0 * l[3]) / l[0],
    ]
}

/// Nesterov–Todd scaling of one cone.
#[derive(Clone, Copy, Debug)]
pub struct Nt {
    /// Normalized scaling point `w̄` (`w̄ᵀJw̄ = 1`).
    pub w: V4,
    /// Scale `η`.
    pub eta: f64,
}

impl Nt {
    /// Scaling of an interior pair `(s, z)`.
    pub fn new(s: &V4, z: &V4) -> Nt {
        let a = jdot(s).max(f64::MIN_POSITIVE).sqrt();
        let b = jdot(z).max(f64::MIN_POSITIVE).sqrt();
        let sb = s.map(|v| v / a);
        let zb = z.map(|v| v / b);
        let gamma = ((1.0 + dot(&sb, &zb)) / 2.0).sqrt();
        let w = [
            (sb[0] + zb[0]) / (2.0 * gamma),
            (sb[1] - zb[1]) / (2.0 * gamma),
            (sb[2] - zb[2]) / (2.0 * gamma),
            (sb[3] - zb[3]) / (2.0 * gamma),
        ];
        Nt {
            w,
            eta: (a / b).sqrt(),
        }
    }

    /// `W v`.
    #[inline]
    pub fn apply(&self, v: &V4) -> V4 {
        self.apply_bar(v, 1.0).map(|x| x * self.eta)
    }

    /// `W⁻¹ v`.
    #[inline]
    pub fn apply_inv(&self, v: &V4) -> V4 {
        self.apply_bar(v, -1.0).map(|x| x / self.eta)
    }

    /// `W̄ v` (sign = 1) or `W̄⁻¹ v = J W̄ J v` (sign = −1).
    #[inline]
    fn apply_bar(&self, v: &V4, sign: f64) -> V4 {
        let w = &self.w;
        let w1v1 = w[1] * v[1] + w[2] * v[2] + w[3] * v[3];
        let first = w[0] * v[0] + sign * w1v1;
        let c = sign * v[0] + w1v1 / (1.0 + w[0]);
        [first, v[1] + c * w[1], v[2] + c * w[2], v[3] + c * w[3]]
    }

    /// `W² v = η² (2 w̄ (w̄ᵀv) − J v)`.
    #[inline]
    pub fn apply_sq(&self, v: &V4) -> V4 {
        let e2 = self.eta * self.eta;
        let wv = 2.0 * dot(&self.w, v);
        [
            e2 * (wv * self.w[0] - v[0]),
            e2 * (wv * self.w[1] + v[1]),
            e2 * (wv * self.w[2] + v[2]),
            e2 * (wv * self.w[3] + v[3]),
        ]
    }

    /// `W⁻² v = η⁻² (2 (Jw̄)((Jw̄)ᵀv) − J v)`.
    #[inline]
    pub fn apply_inv_sq(&self, v: &V4) -> V4 {
        let e2 = 1.0 / (self.eta * self.eta);
        let jw = [self.w[0], -self.w[1], -self.w[2], -self.w[3]];
        let wv = 2.0 * dot(&jw, v);
        [
            e2 * (wv * jw[0] - v[0]),
            e2 * (wv * jw[1] + v[1]),
            e2 * (wv * jw[2] + v[2]),
            e2 * (wv * jw[3] + v[3]),
        ]
    }

    /// The lower-right 3×3 block of `W⁻²`: `η⁻² (I + 2 w̄₁w̄₁ᵀ)`.
    #[inline]
    pub fn inv_sq_block(&self) -> [[f64; 3]; 3] {
        let e2 = 1.0 / (self.eta * self.eta);
        let w1 = [self.w[1], self.w[2], self.w[3]];
        let mut m = [[0.0; 3]; 3];
        for a in 0..3 {
            for b in 0..3 {
                m[a][b] = e2 * (2.0 * w1[a] * w1[b] + if a == b { 1.0 } else { 0.0 });
            }
        }
        m
    }
}

/// Largest `α ≥ 0` (capped at `cap`) with `q + α dq` in the cone, for `q` in the interior.
///
/// When `q + cap·dq` is inside, so is the whole segment (the cone is convex) and `cap` is the
/// answer without the quadratic: the interior-point loops pass the running minimum over all
/// cones as `cap`, so most calls end there.
pub fn max_step(q: &V4, dq: &V4, cap: f64) -> f64 {
    let end = [
        q[0] + cap * dq[0],
        q[1] + cap * dq[1],
        q[2] + cap * dq[2],
        q[3] + cap * dq[3],
    ];
    if end[0] > 0.0 && end[0] * end[0] > end[1] * end[1] + end[2] * end[2] + end[3] * end[3] {
        return cap;
    }
    // q₀ + α dq₀ ≥ ‖q₁ + α dq₁‖  ⇔  a α² + 2 b α + c ≥ 0 and q₀ + α dq₀ ≥ 0
    let a = jdot(dq);
    let b = q[0] * dq[0] - q[1] * dq[1] - q[2] * dq[2] - q[3] * dq[3];
    let c = jdot(q).max(0.0);
    let mut alpha = cap;
    if dq[0] < 0.0 {
        alpha = alpha.min(-q[0] / dq[0]);
    }
    // smallest positive root of a α² + 2 b α + c
    let disc = b * b - a * c;
    if a.abs() < 1e-300 {
        if b < 0.0 {
            alpha = alpha.min(-c / (2.0 * b));
        }
    } else if disc >= 0.0 {
        let sq = disc.sqrt();
        // roots (−b ± sq)/a, computed stably
        let t = -b - b.signum() * sq;
        let r1 = if t != 0.0 { t / a } else { f64::INFINITY };
        let r2 = if t != 0.0 { c / t } else { f64::INFINITY };
        for r in [r1, r2] {
            if r > 0.0 {
                alpha = alpha.min(r);
            }
        }
    }
    alpha.max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `max_step` stays in the cone and is maximal below its cap, whether it ends at the cap
    /// (the convexity shortcut) or at a root of the quadratic.
    #[test]
    fn max_step_is_feasible_and_maximal() {
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        let (mut at_cap, mut at_root) = (0, 0);
        for _ in 0..20000 {
            let q1 = [rnd(), rnd(), rnd()];
            let n1 = (q1[0] * q1[0] + q1[1] * q1[1] + q1[2] * q1[2]).sqrt();
            let q = [n1 + 0.01 + rnd().abs(), q1[0], q1[1], q1[2]];
            let dq = [rnd(), rnd(), rnd(), rnd()];
            let cap = [0.3, 1.0, 5.0][(rnd().abs() * 2.99) as usize];
            let a = max_step(&q, &dq, cap);
            let at = |t: f64| margin(&[0, 1, 2, 3].map(|k| q[k] + t * dq[k]));
            assert!(a >= 0.0 && a <= cap);
            assert!(at(a) >= -1e-12, "outside at {a}: {}", at(a));
            if a < cap {
                at_root += 1;
                assert!(at(a * (1.0 + 1e-6) + 1e-9) < 0.0, "not maximal: {a}");
            } else {
                at_cap += 1;
            }
        }
        println!("ended at the cap {at_cap}, at a root {at_root}");
        assert!(at_cap > 1000 && at_root > 1000);
    }
}
