//! Implicit body shape: primitives attached to joints, blended by a smooth union.
//!
//! Each primitive has an exactly differentiable distance-like function (negative inside):
//! a tapered capsule `d = ‖p − c(t)‖ − r(t)`, `t` the clamped projection on its axis, with
//! `∇d = n − (r_b − r_a)(b − a)/‖b − a‖²`; a scaled sphere (ellipsoid)
//! `d = s_min (‖S⁻¹p‖ − 1)`. They are combined by the polynomial smooth minimum
//! `smin(a, b) = min(a, b) − h² k/4`, `h = max(k − |a − b|, 0)/k`, whose partial derivatives
//! are `½ ∓ (a − b)/(2k)` inside the blend band. The result is a smooth signed distance
//! approximation; its zero level set is the body surface.

use glam::{DAffine3, DVec3};

/// A primitive in its joint's frame.
#[derive(Clone, Debug)]
pub enum Primitive {
    /// Capsule from `a` (radius `ra`) to `b` (radius `rb`).
    Capsule {
        /// Start point.
        a: DVec3,
        /// End point.
        b: DVec3,
        /// Radius at `a`.
        ra: f64,
        /// Radius at `b`.
        rb: f64,
    },
    /// Axis-aligned ellipsoid.
    Ellipsoid {
        /// Centre.
        c: DVec3,
        /// Semi-axes.
        r: DVec3,
    },
}

impl Primitive {
    /// Whether the distance-like value at `p` (joint frame) is certainly at least `t`, from a
    /// bounding sphere, without evaluating it: for a capsule `d ≥ ‖p − m‖ − (½‖b − a‖₁ +
    /// max(r_a, r_b))` (`m` the axis midpoint; the 1-norm bounds the length), for an ellipsoid
    /// `d ≥ s_min (‖p − c‖ / r_max − 1)`. A margin of 1e-9 covers the round-off of both sides.
    #[inline]
    pub fn at_least(&self, p: DVec3, t: f64) -> bool {
        let t = t + 1e-9;
        match *self {
            Primitive::Capsule { a, b, ra, rb } => {
                let ab = b - a;
                let reach = 0.5 * (ab.x.abs() + ab.y.abs() + ab.z.abs()) + ra.max(rb);
                let need = t + reach;
                need <= 0.0 || (p - 0.5 * (a + b)).length_squared() >= need * need
            }
            Primitive::Ellipsoid { c, r } => {
                let need = r.max_element() * (t / r.min_element() + 1.0);
                need <= 0.0 || (p - c).length_squared() >= need * need
            }
        }
    }

    /// Distance-like value and gradient at `p` (joint frame).
    pub fn eval(&self, p: DVec3) -> (f64, DVec3) {
        match *self {
            Primitive::Capsule { a, b, ra, rb } => {
                let ab = b - a;
                let l2 = ab.length_squared();
                let t_raw = (p - a).dot(ab) / l2;
                let t = t_raw.clamp(0.0, 1.0);
                let c = a + t * ab;
                let v = p - c;
                let dist = v.length();
                let n = if dist > 1e-15 { v / dist } else { DVec3::Y };
                let d = dist - (ra + t * (rb - ra));
                let g = if t_raw > 0.0 && t_raw < 1.0 {
                    n - (rb - ra) * ab / l2
                } else {
                    n
                };
                (d, g)
            }
            Primitive::Ellipsoid { c, r } => {
                let q = (p - c) / r;
                let len = q.length().max(1e-15);
                let smin = r.min_element();
                let d = smin * (len - 1.0);
                let g = smin * q / (len * r);
                (d, g)
            }
        }
    }
}

/// Polynomial smooth minimum and its partial derivatives `(value, ∂/∂a, ∂/∂b)`.
#[inline]
pub fn smin(a: f64, b: f64, k: f64) -> (f64, f64, f64) {
    let u = a - b;
    if u.abs() >= k {
        return if a < b { (a, 1.0, 0.0) } else { (b, 0.0, 1.0) };
    }
    let h = (k - u.abs()) / k;
    let v = a.min(b) - h * h * k / 4.0;
    (v, 0.5 - u / (2.0 * k), 0.5 + u / (2.0 * k))
}

/// A body shape: primitives with the joint each one follows, and the blend width.
#[derive(Clone, Debug)]
pub struct Shape {
    /// `(joint, primitive)`.
    pub parts: Vec<(usize, Primitive)>,
    /// Smooth-union blend width (metres).
    pub blend: f64,
}

impl Shape {
    /// Signed distance and gradient at world point `p` for joint transforms `t` and their
    /// inverses `inv` (negative inside).
    pub fn sdf(&self, t: &[DAffine3], inv: &[DAffine3], p: DVec3) -> (f64, DVec3) {
        let mut acc: Option<(f64, DVec3)> = None;
        for (j, prim) in &self.parts {
            let local = inv[*j].transform_point3(p);
            // A primitive at least one blend width beyond the union so far leaves it as it is
            // (smin returns its first argument with weights 1 and 0): skipped, same result.
            if let Some((d0, _)) = acc {
                if prim.at_least(local, d0 + self.blend) {
                    continue;
                }
            }
            let (d, gl) = prim.eval(local);
            let g = t[*j].transform_vector3(gl);
            acc = Some(match acc {
                None => (d, g),
                Some((d0, g0)) => {
                    let (v, wa, wb) = smin(d0, d, self.blend);
                    (v, wa * g0 + wb * g)
                }
            });
        }
        acc.unwrap_or((f64::INFINITY, DVec3::ZERO))
    }

    /// Per-joint distances (the smallest over each joint's primitives), for skinning weights.
    pub fn joint_distances(&self, inv: &[DAffine3], p: DVec3, n_joints: usize) -> Vec<f64> {
        let mut d = vec![f64::INFINITY; n_joints];
        for (j, prim) in &self.parts {
            let local = inv[*j].transform_point3(p);
            d[*j] = d[*j].min(prim.eval(local).0);
        }
        d
    }
}
