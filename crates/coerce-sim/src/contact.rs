//! Contact with a collision body given by a signed distance function.
//!
//! The penalty `E = Σ_i ½ k_i max(0, δ − φ(x_i))²`, `φ` the body's signed distance and `δ` the
//! cloth thickness, keeps vertices `δ` away from the body during the implicit solve; its
//! Hessian is taken as `k_i ∇φ ∇φᵀ` (Gauss–Newton, positive semi-definite). After the solve,
//! [`BodyContact::project`] moves any vertex still inside the body back onto the surface.

use coerce_mesh::vec3 as pos;
use coerce_physics::linalg::Mat3;
use coerce_physics::quasistatic::ExternalPotential;
use glam::DVec3;

/// A signed distance (negative inside) with its gradient.
pub trait Sdf: Sync {
    /// `(φ(p), ∇φ(p))`.
    fn eval(&self, p: DVec3) -> (f64, DVec3);
}

impl Sdf for coerce_body::Posed<'_> {
    fn eval(&self, p: DVec3) -> (f64, DVec3) {
        self.sdf(p)
    }
}

/// A sphere, for tests.
#[derive(Clone, Copy, Debug)]
pub struct Sphere {
    /// Centre.
    pub center: DVec3,
    /// Radius.
    pub radius: f64,
}

impl Sdf for Sphere {
    fn eval(&self, p: DVec3) -> (f64, DVec3) {
        let d = p - self.center;
        let l = d.length();
        (l - self.radius, if l > 0.0 { d / l } else { DVec3::Y })
    }
}

/// The contact penalty of one step.
pub struct BodyContact<'a> {
    /// The body.
    pub sdf: &'a dyn Sdf,
    /// Cloth thickness δ (metres).
    pub thickness: f64,
    /// Penalty stiffness per vertex.
    pub k: Vec<f64>,
    /// The last evaluation (see [`BodyContact::new`]).
    cache: Cache,
}

type Cache = std::sync::Mutex<Option<(Vec<f64>, std::sync::Arc<Vec<(f64, DVec3)>>)>>;

impl<'a> BodyContact<'a> {
    /// The penalty of body `sdf` at thickness `thickness` with per-vertex stiffness `k`.
    pub fn new(sdf: &'a dyn Sdf, thickness: f64, k: Vec<f64>) -> Self {
        BodyContact {
            sdf,
            thickness,
            k,
            cache: Default::default(),
        }
    }
}

impl ExternalPotential for BodyContact<'_> {
    fn energy(&self, x: &[f64]) -> f64 {
        let e = self.eval_all(x);
        (0..self.k.len())
            .map(|i| {
                let g = self.thickness - e[i].0;
                if g > 0.0 {
                    0.5 * self.k[i] * g * g
                } else {
                    0.0
                }
            })
            .sum()
    }
    fn add_gradient(&self, x: &[f64], grad: &mut [f64]) {
        let e = self.eval_all(x);
        for i in 0..self.k.len() {
            let (phi, n) = e[i];
            let g = self.thickness - phi;
            if g > 0.0 {
                for a in 0..3 {
                    grad[3 * i + a] -= self.k[i] * g * n[a];
                }
            }
        }
    }
    fn add_hessian(&self, x: &[f64], add: &mut dyn FnMut(usize, &Mat3)) {
        let e = self.eval_all(x);
        for i in 0..self.k.len() {
            let (phi, n) = e[i];
            if self.thickness - phi > 0.0 {
                let n = n.to_array();
                let mut b = [[0.0; 3]; 3];
                for a in 0..3 {
                    for c in 0..3 {
                        b[a][c] = self.k[i] * n[a] * n[c];
                    }
                }
                add(i, &b);
            }
        }
    }
}

impl BodyContact<'_> {
    /// Moves every vertex with `φ < 0` onto the surface along `∇φ` (a few Newton steps).
    /// Returns the outward normals of the vertices within `2δ` of the body (contacts) and the
    /// deepest penetration left (m, ≥ 0).
    pub fn project(&self, x: &mut [f64]) -> (Vec<Option<DVec3>>, f64) {
        let mut deepest: f64 = 0.0;
        let normals = (0..self.k.len())
            .map(|i| {
                let mut p = pos(x, i);
                let (mut phi, mut n) = self.sdf.eval(p);
                for _ in 0..4 {
                    if phi >= 0.0 {
                        break;
                    }
                    p -= phi * n / n.length_squared().max(1e-12);
                    (phi, n) = self.sdf.eval(p);
                }
                deepest = deepest.max(-phi);
                x[3 * i..3 * i + 3].copy_from_slice(&p.to_array());
                (phi < 2.0 * self.thickness).then(|| n.normalize_or_zero())
            })
            .collect();
        (normals, deepest)
    }

    /// `(φ, ∇φ)` of every vertex, memoized for the last `x` (the Newton solver asks for the
    /// energy, gradient and Hessian at the same point).
    fn eval_all(&self, x: &[f64]) -> std::sync::Arc<Vec<(f64, DVec3)>> {
        let mut c = self.cache.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((cx, v)) = c.as_ref() {
            if cx.as_slice() == x {
                return v.clone();
            }
        }
        let v = std::sync::Arc::new(
            (0..self.k.len())
                .map(|i| self.sdf.eval(pos(x, i)))
                .collect::<Vec<_>>(),
        );
        *c = Some((x.to_vec(), v.clone()));
        v
    }
}
