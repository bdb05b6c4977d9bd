//! The physics priors as losses (Secs. 4 and 6): the vertex loss `‖r − r_T‖²` with `r` the
//! prediction r̂ itself (no prior), its inextensibility projection r*(r̂) (Eq. 1) or its
//! quasistatic equilibrium r*(r̂, μ) (Sec. 5), and the gradient of that loss with respect to
//! r̂ (and μ) through the layers' vector–Jacobian products (Eqs. 7–11, 14–16). The examples of
//! a batch run in parallel.
//!
//! The quasistatic solve is nonconvex and, on network outputs, long (tens of Newton iterations,
//! docs/BENCHMARKS.md): [`WarmStarts`] keeps each training example's last equilibrium so that
//! the next epoch's solve of the same example starts there, where its prediction has moved
//! little.

use crate::{NetError, Result};
use coerce_mesh::{RestState, Topology};
use coerce_physics::inextensible::{InextensibilityLayer, InextensibleParams};
use coerce_physics::quasistatic::{
    LinearSolver, Preconditioner, QuasistaticParams, QuasistaticSolution, Start,
};
use coerce_physics::{Mu, QuasistaticLayer};
use rayon::prelude::*;
use std::path::Path;
use std::sync::Mutex;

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

/// The quasistatic solve from `start.init` when given, else (or when that fails) from r̂,
/// with the linear-solver hint of [`Start::cholesky_below`]; whether the start was used.
fn solve_quasistatic<'a>(
    l: &'a QuasistaticLayer,
    r_hat: &[f64],
    mu: &Mu,
    start: Start<'_>,
) -> Result<(QuasistaticSolution<'a>, bool)> {
    let from_r_hat = Start {
        init: None,
        ..start
    };
    match start.init.map(|_| l.forward_with(r_hat, mu, start)) {
        Some(Ok(s)) => Ok((s, true)),
        _ => Ok((l.forward_with(r_hat, mu, from_r_hat)?, false)),
    }
}

/// What one example's loss adds, and where its quasistatic solve starts.
#[derive(Clone, Copy, Debug, Default)]
pub struct ExampleOptions<'a> {
    /// The face-normal loss of weight `w` on the same output: `(faces, w)`.
    pub normals: Option<(&'a [[usize; 3]], f64)>,
    /// The quasistatic solve's start (a kept solution; r̂ when that fails or is `None`) and
    /// its linear-solver hint; the other layers ignore it.
    pub start: Start<'a>,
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
#[derive(Clone, Debug, Default)]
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
    /// Solver iterations (Newton or interior-point; 0 without a layer).
    pub iterations: usize,
    /// Whether the solve started from a kept solution (and converged from it).
    pub warm: bool,
    /// The quasistatic solve's `switched_at_residual`
    /// ([`coerce_physics::quasistatic::QuasistaticStats`]), the hint for its next solve.
    pub switched_at_residual: Option<f64>,
}

impl ExampleGrad {
    /// The output `r`, its loss and `∂loss/∂r̂`; no μ gradient, no solver figures.
    fn new(r: Vec<f64>, loss: f64, g_r_hat: Vec<f64>) -> ExampleGrad {
        ExampleGrad {
            loss,
            r,
            g_r_hat,
            ..Default::default()
        }
    }
}

/// One kept solution per example (f32, empty = none), for warm-starting the quasistatic solve
/// of the same example in the next epoch, with the residual at which that solve gave up PCG
/// for Cholesky (the hint of [`QuasistaticLayer::forward_hinted`]: the next solve of the
/// example does not try PCG again below it). Stored in single precision: a start only, the
/// solve converges from it to its tolerance; the same values are written to and read from
/// checkpoints, so a resumed run starts exactly where the uninterrupted one would.
pub struct WarmStarts {
    slots: Mutex<Vec<Slot>>,
}

#[derive(Clone, Default)]
struct Slot {
    x: Vec<f32>,
    cholesky_below: Option<f64>,
}

/// Files without the hints (read as none).
const WARM_MAGIC_V1: &[u8; 8] = b"COEWARM1";
const WARM_MAGIC: &[u8; 8] = b"COEWARM2";

impl WarmStarts {
    /// `count` empty slots.
    pub fn new(count: usize) -> WarmStarts {
        WarmStarts {
            slots: Mutex::new(vec![Slot::default(); count]),
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Vec<Slot>> {
        self.slots.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Number of slots.
    pub fn len(&self) -> usize {
        self.lock().len()
    }

    /// Whether there are no slots.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// How many slots hold a solution.
    pub fn filled(&self) -> usize {
        self.lock().iter().filter(|v| !v.x.is_empty()).count()
    }

    /// The kept solution of example `k`, if any.
    pub fn get(&self, k: usize) -> Option<Vec<f64>> {
        let s = self.lock();
        s.get(k)
            .filter(|v| !v.x.is_empty())
            .map(|v| v.x.iter().map(|&x| x as f64).collect())
    }

    /// The linear-solver hint kept for example `k`, if any.
    pub fn hint(&self, k: usize) -> Option<f64> {
        self.lock().get(k).and_then(|v| v.cholesky_below)
    }

    /// Keeps `r` and the hint for example `k` (an empty `r` clears the slot).
    pub fn set(&self, k: usize, r: &[f64], cholesky_below: Option<f64>) {
        if let Some(slot) = self.lock().get_mut(k) {
            *slot = Slot {
                x: r.iter().map(|&x| x as f32).collect(),
                cholesky_below: cholesky_below.filter(|_| !r.is_empty()),
            };
        }
    }

    /// Writes the slots to `path` atomically: magic `COEWARM2`, slot count (u64), then per
    /// slot its length (u64), whether it has a hint (u8), the hint (f64) and the values
    /// (f32), little-endian. ([`WarmStarts::read`] also reads `COEWARM1` files, which have
    /// no hint fields.)
    pub fn write(&self, path: &Path) -> Result<()> {
        let s = self.lock();
        let total: usize = s.iter().map(|v| 17 + 4 * v.x.len()).sum();
        let mut out = Vec::with_capacity(16 + total);
        out.extend_from_slice(WARM_MAGIC);
        out.extend_from_slice(&(s.len() as u64).to_le_bytes());
        for v in s.iter() {
            out.extend_from_slice(&(v.x.len() as u64).to_le_bytes());
            out.push(v.cholesky_below.is_some() as u8);
            out.extend_from_slice(&v.cholesky_below.unwrap_or(0.0).to_le_bytes());
            for x in &v.x {
                out.extend_from_slice(&x.to_le_bytes());
            }
        }
        coerce_mesh::obj::write_atomic(path, &out).map_err(|e| NetError::Io {
            path: path.display().to_string(),
            msg: e.to_string(),
        })
    }

    /// Reads what [`WarmStarts::write`] wrote; `count` slots of `len` values each (or empty)
    /// are expected, anything else is an error naming the file.
    pub fn read(path: &Path, count: usize, len: usize) -> Result<WarmStarts> {
        let bad = |msg: String| NetError::Io {
            path: path.display().to_string(),
            msg,
        };
        let b = std::fs::read(path).map_err(|e| bad(e.to_string()))?;
        let mut at = 0usize;
        let mut take = |n: usize| -> Result<&[u8]> {
            let r = b
                .get(at..at + n)
                .ok_or_else(|| bad(format!("truncated at byte {at}")))?;
            at += n;
            Ok(r)
        };
        let hints = match take(8)? {
            m if m == WARM_MAGIC => true,
            m if m == WARM_MAGIC_V1 => false,
            _ => return Err(bad("not a warm-start file".into())),
        };
        let u64_at = |s: &[u8]| u64::from_le_bytes(s.try_into().unwrap_or([0; 8])) as usize;
        let c = u64_at(take(8)?);
        if c != count {
            return Err(bad(format!("{c} slots, expected {count}")));
        }
        let mut slots = Vec::with_capacity(count);
        for k in 0..count {
            let l = u64_at(take(8)?);
            if l != 0 && l != len {
                return Err(bad(format!("slot {k} holds {l} values, expected {len}")));
            }
            let cholesky_below = if hints {
                let has = take(1)?[0];
                let h = f64::from_le_bytes(take(8)?.try_into().unwrap_or([0; 8]));
                match has {
                    0 => None,
                    1 if h.is_finite() && h >= 0.0 => Some(h),
                    _ => return Err(bad(format!("slot {k} holds a bad solver hint"))),
                }
            } else {
                None
            };
            let v: Vec<f32> = take(4 * l)?
                .chunks_exact(4)
                .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                .collect();
            if v.iter().any(|x| !x.is_finite()) {
                return Err(bad(format!("slot {k} holds a non-finite value")));
            }
            slots.push(Slot {
                x: v,
                cholesky_below,
            });
        }
        if at != b.len() {
            return Err(bad(format!("{} bytes after the last slot", b.len() - at)));
        }
        Ok(WarmStarts {
            slots: Mutex::new(slots),
        })
    }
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

    /// The quasistatic layer with the default material and the given linear solver and PCG
    /// preconditioner ([`QuasistaticParams::with_preconditioner`]), solved to a relative force
    /// residual of 1e-8 (ample for a loss in millimetres).
    pub fn quasistatic(
        topo: &Topology,
        rest: &RestState,
        masses: &[f64],
        solver: LinearSolver,
        preconditioner: Preconditioner,
    ) -> Result<Prior> {
        let params = QuasistaticParams {
            tolerance: 1e-8,
            solver,
            ..QuasistaticParams::default()
        }
        .with_preconditioner(preconditioner);
        let l = QuasistaticLayer::new(topo, rest, masses, params)?;
        Ok(Prior::Quasistatic(Box::new(l)))
    }

    /// [`Prior::quasistatic`] with the default linear solver and preconditioner, as the
    /// postprocess of evaluations and reports.
    pub fn default_quasistatic(topo: &Topology, rest: &RestState, masses: &[f64]) -> Result<Prior> {
        let d = QuasistaticParams::default();
        Self::quasistatic(topo, rest, masses, d.solver, d.newton_preconditioner)
    }

    /// Applies the layer to one prediction without gradients.
    pub fn apply(&self, r_hat: &[f64], mu: &Mu) -> Result<Vec<f64>> {
        Ok(self.apply_from(r_hat, mu, Start::default())?.0)
    }

    /// [`Prior::apply`] with the quasistatic solve starting from `start` (falling back to r̂
    /// when that fails); also returns the solve's `switched_at_residual`, the hint for the
    /// next solve of the same example.
    pub fn apply_from(
        &self,
        r_hat: &[f64],
        mu: &Mu,
        start: Start<'_>,
    ) -> Result<(Vec<f64>, Option<f64>)> {
        Ok(match self {
            Prior::None => (r_hat.to_vec(), None),
            Prior::Inextensible(l) => (l.forward(r_hat)?.r_star, None),
            Prior::Quasistatic(l) => {
                let s = solve_quasistatic(l, r_hat, mu, start)?.0;
                (s.r_star, s.stats.switched_at_residual)
            }
        })
    }

    /// Loss and gradient for one example: the vertex loss `mean_i ‖r_i − r_T,i‖²` on the
    /// layer's output, plus the options' face-normal loss.
    pub fn example(
        &self,
        r_hat: &[f64],
        r_t: &[f64],
        mu: &Mu,
        opts: &ExampleOptions<'_>,
    ) -> Result<ExampleGrad> {
        if r_hat.len() != r_t.len() {
            return Err(NetError::Input(format!(
                "prediction has {} values, target {}",
                r_hat.len(),
                r_t.len()
            )));
        }
        let t = std::time::Instant::now();
        let loss_grad = |r: &[f64]| vertex_loss(r, r_t, opts.normals);
        let mut out = match self {
            Prior::None => {
                let (loss, g) = loss_grad(r_hat);
                ExampleGrad::new(r_hat.to_vec(), loss, g)
            }
            Prior::Inextensible(l) => {
                let sol = l.forward(r_hat)?;
                let (loss, g) = loss_grad(&sol.r_star);
                let gr = sol.vjp(&g)?;
                let mut e = ExampleGrad::new(sol.r_star, loss, gr);
                e.iterations = sol.stats.iterations;
                e
            }
            Prior::Quasistatic(l) => {
                let (sol, warm) = solve_quasistatic(l, r_hat, mu, opts.start)?;
                let (loss, g) = loss_grad(&sol.r_star);
                let gr = sol.vjp(&g)?;
                let mut e = ExampleGrad::new(sol.r_star.clone(), loss, gr.r_hat);
                e.g_mu_i = gr.mu_i;
                e.iterations = sol.stats.newton_iterations;
                e.warm = warm;
                e.switched_at_residual = sol.stats.switched_at_residual;
                e
            }
        };
        out.seconds = t.elapsed().as_secs_f64();
        Ok(out)
    }

    /// Whether [`WarmStarts`] change anything for this layer (only the quasistatic solve takes
    /// a start).
    pub fn takes_warm_starts(&self) -> bool {
        matches!(self, Prior::Quasistatic(_))
    }

    /// [`Prior::example`] over a batch, in parallel; one result per example (a solver that
    /// fails on one example does not fail the batch). With `warm = Some((starts, ids))`, example
    /// `j` starts from the kept solution of slot `ids[j]` and its result is kept there (a
    /// failure clears the slot).
    pub fn batch(
        &self,
        r_hats: &[Vec<f64>],
        r_ts: &[&[f64]],
        mu: &Mu,
        normals: Option<(&[[usize; 3]], f64)>,
        warm: Option<(&WarmStarts, &[usize])>,
    ) -> Vec<Result<ExampleGrad>> {
        let warm = warm.filter(|_| self.takes_warm_starts());
        let inits: Vec<(Option<Vec<f64>>, Option<f64>)> = (0..r_hats.len())
            .map(|j| warm.map_or((None, None), |(w, ids)| (w.get(ids[j]), w.hint(ids[j]))))
            .collect();
        let out: Vec<Result<ExampleGrad>> = r_hats
            .par_iter()
            .zip(r_ts.par_iter())
            .zip(inits.par_iter())
            .map(|((a, b), (i, h))| {
                let opts = ExampleOptions {
                    normals,
                    start: Start {
                        init: i.as_deref(),
                        cholesky_below: *h,
                    },
                };
                self.example(a, b, mu, &opts)
            })
            .collect();
        if let Some((w, ids)) = warm {
            for (j, r) in out.iter().enumerate() {
                match r {
                    Ok(g) => w.set(ids[j], &g.r, g.switched_at_residual),
                    Err(_) => w.set(ids[j], &[], None),
                }
            }
        }
        out
    }
}

/// The vertex loss `mean_i ‖r_i − t_i‖²` and its gradient, plus the face-normal loss of
/// `normals = Some((faces, w))`.
fn vertex_loss(r: &[f64], r_t: &[f64], normals: Option<(&[[usize; 3]], f64)>) -> (f64, Vec<f64>) {
    let n = r.len() / 3;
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
}
