//! The physics priors as losses (Secs. 4 and 6): the vertex loss `‖r − r_T‖²` with `r` the
//! prediction r̂ itself (no prior), its inextensibility projection r*(r̂) (Eq. 1) or its
//! quasistatic equilibrium r*(r̂, μ) (Sec. 5), and the gradient of that loss with respect to
//! r̂ (and μ) through the layers' vector–Jacobian products (Eqs. 7–11, 14–16). The examples of
//! a batch run in parallel.

use crate::{NetError, Result};
use coerce_mesh::{RestState, Topology};
use coerce_physics::inextensible::{InextensibilityLayer, InextensibleParams};
use coerce_physics::quasistatic::QuasistaticParams;
use coerce_physics::{Mu, QuasistaticLayer};
use rayon::prelude::*;

/// The face-normal loss of [31]: `w · mean_f ‖n_f(r) − n_f(t)‖²` with `n_f` the unit normal
/// of face `f`, and its gradient with respect to `r` added to `g`. With `c = (b − a) × (c − a)`
/// and `n = c/|c|`, `∂n/∂c = (I − n nᵀ)/|c|`; for a covector `γ` on `c`, `b` receives
/// `e₂ × γ`, the third corner `γ × e₁`, and `a` minus their sum.
pub fn normal_loss(faces: &[[usize; 3]], r: &[f64], t: &[f64], w: f64, g: &mut [f64]) -> f64 {
    let p = coerce_mesh::vec3;
    let nf = faces.len().max(1) as f64;
    let mut loss = 0.0;
    for f in faces {
        let (a, b, c) = (p(r, f[0]), p(r, f[1]), p(r, f[2]));
        let (e1, e2) = (b - a, c - a);
        let cr = e1.cross(e2);
        let len = cr.length();
        let ct = (p(t, f[1]) - p(t, f[0])).cross(p(t, f[2]) - p(t, f[0]));
        if len < 1e-300 || ct.length() < 1e-300 {
            continue;
        }
        let n = cr / len;
        let d = n - ct / ct.length();
        loss += w * d.length_squared() / nf;
        let gn = 2.0 * w / nf * d;
        let gc = (gn - n * n.dot(gn)) / len;
        let gb = e2.cross(gc);
        let gcv = gc.cross(e1);
        let ga = -(gb + gcv);
        for (i, v) in [(f[0], ga), (f[1], gb), (f[2], gcv)] {
            for k in 0..3 {
                g[3 * i + k] += v[k];
            }
        }
    }
    loss
}

/// Which layer sits between the network and the loss.
pub enum Prior {
    /// None: the vertex loss on r̂.
    None,
    /// The inextensibility projection.
    Inextensible(Box<InextensibilityLayer>),
    /// The quasistatic solve.
    Quasistatic(Box<QuasistaticLayer>),
}

/// Loss and gradients of one example.
#[derive(Clone, Debug)]
pub struct ExampleGrad {
    /// `mean_i ‖r_i − r_T,i‖²` (m²).
    pub loss: f64,
    /// The output `r` (r̂ or r*).
    pub r: Vec<f64>,
    /// `∂loss/∂r̂`.
    pub g_r_hat: Vec<f64>,
    /// `∂loss/∂μ_i` (quasistatic only; empty otherwise).
    pub g_mu_i: Vec<f64>,
    /// Solver time (s).
    pub seconds: f64,
}

impl Prior {
    /// The layer for a garment (rest state from its pattern, lumped masses).
    pub fn inextensible(
        topo: &Topology,
        rest: &RestState,
        masses: &[f64],
        eps: f64,
    ) -> Result<Prior> {
        let l = InextensibilityLayer::new(
            topo,
            rest,
            masses,
            InextensibleParams {
                eps,
                ..Default::default()
            },
        )?;
        Ok(Prior::Inextensible(Box::new(l)))
    }

    /// The quasistatic layer with the default material, solved to a relative force residual
    /// of 1e-8 (ample for a loss in millimetres).
    pub fn quasistatic(topo: &Topology, rest: &RestState, masses: &[f64]) -> Result<Prior> {
        let params = QuasistaticParams {
            tolerance: 1e-8,
            ..QuasistaticParams::default()
        };
        let l = QuasistaticLayer::new(topo, rest, masses, params)?;
        Ok(Prior::Quasistatic(Box::new(l)))
    }

    /// Applies the layer to one prediction without gradients.
    pub fn apply(&self, r_hat: &[f64], mu: &Mu) -> Result<Vec<f64>> {
        Ok(match self {
            Prior::None => r_hat.to_vec(),
            Prior::Inextensible(l) => l.forward(r_hat)?.r_star,
            Prior::Quasistatic(l) => l.forward(r_hat, mu)?.r_star,
        })
    }

    /// Loss and gradient for one example (the vertex loss only).
    pub fn example(&self, r_hat: &[f64], r_t: &[f64], mu: &Mu) -> Result<ExampleGrad> {
        self.example_with(r_hat, r_t, mu, None)
    }

    /// Loss and gradient for one example, with the face-normal loss of weight `w` on the same
    /// output when `normals = Some((faces, w))`.
    pub fn example_with(
        &self,
        r_hat: &[f64],
        r_t: &[f64],
        mu: &Mu,
        normals: Option<(&[[usize; 3]], f64)>,
    ) -> Result<ExampleGrad> {
        if r_hat.len() != r_t.len() {
            return Err(NetError::Input(format!(
                "prediction has {} values, target {}",
                r_hat.len(),
                r_t.len()
            )));
        }
        let t = std::time::Instant::now();
        let n = r_hat.len() / 3;
        let loss_grad = |r: &[f64]| {
            let mut loss = 0.0;
            let mut g: Vec<f64> = r
                .iter()
                .zip(r_t)
                .map(|(a, b)| {
                    loss += (a - b) * (a - b);
                    2.0 * (a - b) / n as f64
                })
                .collect();
            loss /= n as f64;
            if let Some((faces, w)) = normals {
                loss += normal_loss(faces, r, r_t, w, &mut g);
            }
            (loss, g)
        };
        let (r, loss, g_r_hat, g_mu_i) = match self {
            Prior::None => {
                let (loss, g) = loss_grad(r_hat);
                (r_hat.to_vec(), loss, g, Vec::new())
            }
            Prior::Inextensible(l) => {
                let sol = l.forward(r_hat)?;
                let (loss, g) = loss_grad(&sol.r_star);
                let gr = sol.vjp(&g)?;
                (sol.r_star, loss, gr, Vec::new())
            }
            Prior::Quasistatic(l) => {
                let sol = l.forward(r_hat, mu)?;
                let (loss, g) = loss_grad(&sol.r_star);
                let gr = sol.vjp(&g)?;
                (sol.r_star.clone(), loss, gr.r_hat, gr.mu_i)
            }
        };
        Ok(ExampleGrad {
            loss,
            r,
            g_r_hat,
            g_mu_i,
            seconds: t.elapsed().as_secs_f64(),
        })
    }

    /// [`Prior::example`] over a batch, in parallel; one result per example (a solver that
    /// fails on one example does not fail the batch).
    pub fn batch(
        &self,
        r_hats: &[Vec<f64>],
        r_ts: &[&[f64]],
        mu: &Mu,
        normals: Option<(&[[usize; 3]], f64)>,
    ) -> Vec<Result<ExampleGrad>> {
        r_hats
            .par_iter()
            .zip(r_ts.par_iter())
            .map(|(a, b)| self.example_with(a, b, mu, normals))
            .collect()
    }
}
