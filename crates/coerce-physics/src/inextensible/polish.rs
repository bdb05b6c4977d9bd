//! Polishing the interior-point solution on its active set, and the exact derivative there.
//!
//! The interior-point method stops once it has identified the active set (edges whose dual
//! `z_e₀` exceeds their slack margin), at a gap of about 1e-9: its last iterations would each
//! cost a factorization of the mesh's matrix and still leave the optimum to about the gap.
//! Polishing then solves the equality-constrained problem
//!
//! ```text
//! min ½ (x − x̂)ᵀ P (x − x̂)   s.t.  c_e(x) = ‖x_i − x_j‖ − l_e^max = 0,  e ∈ A,
//! ```
//!
//! by an augmented Lagrangian (`λ_e ← λ_e + ρ c_e`) whose inner Newton matrix
//! `H_ρ = P + Σ_A (λ_e + ρ c_e) ∇²c_e + ρ ∇c_e ∇c_eᵀ` couples only the vertices of active edges.
//! It is factored on the 3×3 block pattern of the active edges alone ([`ActivePattern`], one
//! symbolic analysis per polish), which fills far less than the mesh's: on the `paper` shirt
//! with 1047 of 8791 edges active, L has 28 k nonzeros instead of 914 k and a factorization
//! takes 0.5 ms instead of 13. The result is checked against the KKT conditions of the full
//! problem (Eq. 2): every inactive edge feasible, every multiplier non-negative.
//!
//! At the polished point the derivative of Eq. 1 is the derivative of the equality-constrained
//! problem: `dx = Z (Zᵀ H Z)⁻¹ Zᵀ P dr̂` with `H = P + Σ_A λ_e ∇²c_e` and `Z` a basis of the null
//! space of `C = [∇c_eᵀ]`. It is computed, without forming `Z`, by the same augmented-Lagrangian
//! iteration on `[H Cᵀ; C 0] [y; ν] = [g; 0]`, with one factorization of `H + ρ CᵀC`. When the
//! active constraints are degenerate (Fig. 11, `C` rank deficient), `ν` is not unique but `y`
//! is, and the iteration still converges to it.

use super::ipm::Work;
use super::InextensibilityLayer;
use crate::linalg::{max_abs, BlockPattern, Llt, Mat3, SymbolicLlt};
use crate::Result;

/// The sparsity of `P + Σ_A (…)`: the diagonal blocks and the blocks of the active edges, in
/// the order of the active list it was built from, with its symbolic factorization.
pub(crate) struct ActivePattern {
    pattern: BlockPattern,
    pub symbolic: SymbolicLlt,
}

/// Penalty of the augmented Lagrangian, in scaled units (k̄ = 1, mean edge bound = 1), at the
/// start of a polish.
pub(crate) const RHO: f64 = 1e4;

/// A polish passes when `max |c_e|` (scaled) is at most this…
pub(crate) const CONSTRAINT_TOLERANCE: f64 = 1e-12;
/// …and its stationarity ([`Polished::stationarity`]) at most this.
pub(crate) const STATIONARITY_TOLERANCE: f64 = 1e-10;

/// Passes of [`InextensibilityLayer::refit_multipliers`] (each fixes the negative multipliers
/// at zero and fits the others again).
pub(crate) const REFIT_PASSES: usize = 6;

/// At most this many CGLS iterations per pass of the multiplier refit: the case that needed
/// it converged in 150 (a few ms on the 55 × 53 grid), and fits that cannot succeed stall
/// within about 130.
pub(crate) const CGLS_MAX_ITERATIONS: usize = 500;

/// The largest penalty a polish raises `ρ` to when its multipliers converge slowly.
pub(crate) const RHO_MAX: f64 = 1e7;

/// Penalty of the backward pass's augmented-Lagrangian iteration. Unlike the polish, the
/// linear system has no round-off floor in its constraint values, so a large penalty makes the
/// iteration converge in two or three solves while `H + ρCᵀC` stays well within double
/// precision (scaled units).
pub(crate) const RHO_TANGENT: f64 = 1e7;

/// The polished solution.
pub(crate) struct Polished {
    pub x: Vec<f64>,
    /// Active edges and their multipliers λ_e ≥ 0.
    pub active: Vec<(usize, f64)>,
    /// Their pattern, for the backward pass.
    pub pattern: ActivePattern,
    /// max |c_e| over active edges (scaled).
    pub constraint_residual: f64,
    /// ‖P (x − x̂) + Σ λ_e ∇c_e‖∞ / (1 + ‖P(x − x̂)‖∞).
    pub stationarity: f64,
}

impl InextensibilityLayer {
    fn edge_dir(&self, x: &[f64], e: usize) -> ([f64; 3], f64) {
        let (d, l) = self.edge_vector(x, e);
        (d.map(|v| v / l), l)
    }

    /// The pattern of the active edges `active` (in that order).
    pub(crate) fn active_pattern(&self, active: &[(usize, f64)]) -> Result<ActivePattern> {
        let pairs: Vec<[usize; 2]> = active.iter().map(|&(e, _)| self.edges[e]).collect();
        let pattern = BlockPattern::new(self.n, &pairs);
        // supernodal from 10 flops per nonzero of L on: large active sets (most edges of a
        // strongly stretched mesh) factor 1.6× faster than with faer's default, small ones
        // (the benchmarks' 12–19 %) stay simplicial, where that is faster
        let symbolic = SymbolicLlt::with_supernodal_threshold(&pattern, 0.25)?;
        Ok(ActivePattern { pattern, symbolic })
    }

    /// Factors `P + Σ_A (w_e ∇²c_e + ρ ∇c_e∇c_eᵀ)` at `x`, with `w_e = max(λ_e + ρ c_e, 0)`,
    /// on the pattern `ap` of `active`.
    pub(crate) fn factor_active(
        &self,
        x: &[f64],
        active: &[(usize, f64)],
        rho: f64,
        ap: &ActivePattern,
    ) -> Result<Llt> {
        let mut vals = vec![0.0; ap.pattern.nnz()];
        for i in 0..self.n {
            ap.pattern.add_diag_scalar(&mut vals, i, self.k[i]);
        }
        for (p, &(e, lam)) in active.iter().enumerate() {
            let (nv, l) = self.edge_dir(x, e);
            let c = l - self.lmax[e];
            let w = (lam + rho * c).max(0.0) / l;
            let mut b: Mat3 = [[0.0; 3]; 3];
            for a in 0..3 {
                for bb in 0..3 {
                    let id = if a == bb { 1.0 } else { 0.0 };
                    b[a][bb] = w * (id - nv[a] * nv[bb]) + rho * nv[a] * nv[bb];
                }
            }
            ap.pattern.add_edge_block(&mut vals, p, &b);
        }
        ap.symbolic.factor(&vals)
    }

    /// Gradient of the augmented Lagrangian, and the constraint values.
    fn al_gradient(
        &self,
        xh: &[f64],
        x: &[f64],
        active: &[(usize, f64)],
        rho: f64,
    ) -> (Vec<f64>, Vec<f64>, f64) {
        let mut g: Vec<f64> = (0..3 * self.n)
            .map(|k| self.k[k / 3] * (x[k] - xh[k]))
            .collect();
        let pmax = max_abs(&g);
        let mut cs = Vec::with_capacity(active.len());
        for &(e, lam) in active {
            let [i, j] = self.edges[e];
            let (nv, l) = self.edge_dir(x, e);
            let c = l - self.lmax[e];
            cs.push(c);
            let f = lam + rho * c;
            for a in 0..3 {
                g[3 * i + a] += f * nv[a];
                g[3 * j + a] -= f * nv[a];
            }
        }
        (g, cs, pmax)
    }

    /// The augmented Lagrangian `Φ(x) = ½ (x − x̂)ᵀP(x − x̂) + Σ_A (λ_e c_e + ρ/2 c_e²)`.
    fn al_value(&self, xh: &[f64], x: &[f64], active: &[(usize, f64)], rho: f64) -> f64 {
        let mut v: f64 = (0..3 * self.n)
            .map(|k| 0.5 * self.k[k / 3] * (x[k] - xh[k]).powi(2))
            .sum();
        for &(e, lam) in active {
            let c = self.edge_dir(x, e).1 - self.lmax[e];
            v += lam * c + 0.5 * rho * c * c;
        }
        v
    }

    /// Polishes `x` on the active set `active` (edge, initial multiplier).
    ///
    /// Each round minimizes `Φ` for the current multipliers by Newton steps with a backtracking
    /// line search (the factorization is kept while full steps succeed and renewed when one
    /// does not), then updates `λ_e ← λ_e + ρ c_e`.
    ///
    /// The multipliers converge linearly, at a rate of about `1 / (1 + ρ σ)` with `σ` the
    /// smallest eigenvalue of `C H⁻¹ Cᵀ` on the constraints' range. Where the active edges are
    /// nearly dependent (strongly stretched regions in which almost every edge is active,
    /// Fig. 11 at scale), `σ` is tiny and `ρ = 1e4` gains less than a factor of two per round;
    /// so `ρ` is raised tenfold, up to [`RHO_MAX`], after every round that did not shrink
    /// `max |c_e|` tenfold.
    pub(crate) fn polish(
        &self,
        xh: &[f64],
        x0: &[f64],
        mut active: Vec<(usize, f64)>,
        work: &mut Work,
    ) -> Result<Polished> {
        let mut x = x0.to_vec();
        let ap = self.active_pattern(&active)?;
        let mut rho = RHO;
        let mut prev_cres = f64::INFINITY;
        let mut finishing = false;
        let mut llt = self.factor_active(&x, &active, rho, &ap)?;
        work.polish_factorizations += 1;
        let mut fresh = true;
        let mut iterations = 0;
        let mut best = (f64::INFINITY, f64::INFINITY);
        // the best round so far by `merit` (1 where both of polish_checked's tests are just
        // met), and how many rounds since it
        let merit =
            |cres: f64, stat: f64| (cres / CONSTRAINT_TOLERANCE).max(stat / STATIONARITY_TOLERANCE);
        let (mut best_merit, mut since_best, mut armed) = (f64::INFINITY, 0usize, false);
        let trace = std::env::var_os("COERCE_IPM_TRACE").is_some();
        for outer in 0..30 {
            iterations = outer + 1;
            let mut prev_gmax = f64::INFINITY;
            let mut stepped_fresh = false;
            for _ in 0..8 {
                let (g, _, pmax) = self.al_gradient(xh, &x, &active, rho);
                let gmax = max_abs(&g);
                if trace {
                    eprintln!("  inner: gmax {gmax:.2e} fresh {fresh}");
                }
                if gmax <= 1e-14 * (1.0 + pmax) {
                    break;
                }
                if gmax > 0.1 * prev_gmax {
                    // No tenfold progress. Near the round-off floor of Φ's gradient (about
                    // ρ · 1e-14 in scaled units), or after a step with a factorization made at
                    // its own starting point, more steps change nothing (before 2026-12-17
                    // each round spent its remaining steps there). Otherwise the
                    // factorization is stale: on the active pattern a new one costs a few
                    // solves, and Newton's quadratic convergence returns.
                    if (stepped_fresh && gmax > 0.5 * prev_gmax) || gmax <= 1e-9 * (1.0 + pmax) {
                        break;
                    }
                    if !fresh {
                        llt = self.factor_active(&x, &active, rho, &ap)?;
                        work.polish_factorizations += 1;
                        fresh = true;
                    }
                }
                prev_gmax = gmax;
                stepped_fresh = fresh;
                let mut d = g;
                ap.symbolic.solve_in_place(&llt, &mut d);
                work.polish_solves += 1;
                let phi0 = self.al_value(xh, &x, &active, rho);
                let mut alpha = 1.0;
                let mut accepted = false;
                for _ in 0..30 {
                    let trial: Vec<f64> = x.iter().zip(&d).map(|(a, b)| a - alpha * b).collect();
                    if self.al_value(xh, &trial, &active, rho)
                        <= phi0 + 1e-14 * phi0.abs().max(1e-300)
                    {
                        x = trial;
                        accepted = true;
                        break;
                    }
                    alpha *= 0.5;
                }
                if !accepted || alpha < 1.0 {
                    if !accepted && fresh {
                        break; // no descent even with a fresh Hessian: at the floor
                    }
                    llt = self.factor_active(&x, &active, rho, &ap)?;
                    work.polish_factorizations += 1;
                    fresh = true;
                } else {
                    fresh = false;
                }
            }
            let (_, cs, _) = self.al_gradient(xh, &x, &active, rho);
            for ((_, lam), c) in active.iter_mut().zip(&cs) {
                *lam += rho * c;
            }
            let cres = max_abs(&cs);
            // stationarity of the plain Lagrangian with the updated multipliers
            let (g, _, pmax) = self.al_gradient(xh, &x, &active, 0.0);
            let stat = max_abs(&g) / (1.0 + pmax);
            best = (cres, stat);
            if trace {
                eprintln!(
                    "polish {outer}: |c| {cres:.2e} stationarity {stat:.2e} active {}",
                    active.len()
                );
            }
            if !(cres.is_finite() && stat.is_finite()) {
                break;
            }
            // A degenerate active set (nearly dependent edges, or one that should not be
            // active) can leave the multipliers wandering once the constraints hold: on a
            // strongly stretched shirt |c| reached 1e-12 in 10 rounds and the merit its best,
            // 20, in 12, and then it rose for the remaining 18 rounds. Once |c| has reached
            // 1e-12, three rounds without a new best end the polish (it then fails
            // polish_checked's test, as it would have after all 30). Before that the merit
            // is not monotone: it rises while ρ is raised.
            let mr = merit(cres, stat);
            if mr < best_merit {
                (best_merit, since_best) = (mr, 0);
            } else if armed {
                since_best += 1;
                if since_best >= 3 {
                    break;
                }
            }
            armed |= cres <= CONSTRAINT_TOLERANCE;
            if cres <= 1e-13 && stat <= 1e-10 {
                break;
            }
            // the finish at the base penalty only has to meet `polish_checked`'s test
            if finishing && cres <= CONSTRAINT_TOLERANCE && stat <= STATIONARITY_TOLERANCE {
                break;
            }
            // a large ρ leaves round-off of about ρ·1e-16 in the multipliers, which the
            // stationarity test sees: once the constraints hold, finish at the base penalty
            let new_rho = if finishing {
                rho
            } else if cres <= 1e-13 && rho > RHO {
                finishing = true;
                RHO
            } else if cres > 0.1 * prev_cres && rho < RHO_MAX {
                (10.0 * rho).min(RHO_MAX)
            } else {
                rho
            };
            if new_rho != rho {
                rho = new_rho;
                llt = self.factor_active(&x, &active, rho, &ap)?;
                work.polish_factorizations += 1;
                fresh = true;
            }
            prev_cres = cres;
        }
        work.polish_rounds += iterations;
        Ok(Polished {
            x,
            active,
            pattern: ap,
            constraint_residual: best.0,
            stationarity: best.1,
        })
    }

    /// Refits the multipliers of a polish whose constraints hold but whose stationarity does
    /// not, keeping them non-negative: where the active constraints are dependent (most edges
    /// of a region active, Fig. 11 at scale) they are not unique, the augmented Lagrangian
    /// converges to them slowly, and the least-squares fit may pick negative ones where
    /// non-negative ones exist. Each pass fits `min ‖Cᵀλ + P(x − x̂)‖` over the free
    /// multipliers by CGLS (from the current ones: the minimum-norm correction), then fixes
    /// the negative ones at zero; up to [`REFIT_PASSES`] passes. The multipliers are replaced
    /// when the result is non-negative and more stationary. Returns the stationarity.
    pub(crate) fn refit_multipliers(&self, xh: &[f64], p: &mut Polished) -> f64 {
        let dirs: Vec<[f64; 3]> = p
            .active
            .iter()
            .map(|&(e, _)| self.edge_dir(&p.x, e).0)
            .collect();
        let mut lam: Vec<f64> = p.active.iter().map(|a| a.1.max(0.0)).collect();
        let mut free = vec![true; lam.len()];
        let mut stat = f64::INFINITY;
        for _ in 0..REFIT_PASSES {
            let trial: Vec<(usize, f64)> =
                p.active.iter().zip(&lam).map(|(a, &l)| (a.0, l)).collect();
            let (r0, _, pmax) = self.al_gradient(xh, &p.x, &trial, 0.0);
            let (delta, res) = self.cgls(&p.active, &dirs, &free, &r0, 1e-13 * (1.0 + pmax));
            for (l, d) in lam.iter_mut().zip(&delta) {
                *l += d;
            }
            stat = res / (1.0 + pmax);
            let mut negative = false;
            for (l, f) in lam.iter_mut().zip(free.iter_mut()) {
                if *l < 0.0 {
                    *l = 0.0;
                    *f = false;
                    negative = true;
                }
            }
            if !negative {
                break;
            }
            stat = f64::INFINITY; // clipped: not the fitted residual any more
        }
        if stat < p.stationarity {
            for ((_, l), v) in p.active.iter_mut().zip(&lam) {
                *l = *v;
            }
            p.stationarity = stat;
        }
        p.stationarity
    }

    /// `out += s · Cᵀv`: each active edge's `v_k` along its direction `dirs[k]`, on its two
    /// ends with opposite signs.
    fn add_ct(
        &self,
        active: &[(usize, f64)],
        dirs: &[[f64; 3]],
        v: &[f64],
        s: f64,
        out: &mut [f64],
    ) {
        for (k, &(e, _)) in active.iter().enumerate() {
            let [i, j] = self.edges[e];
            let f = s * v[k];
            for a in 0..3 {
                out[3 * i + a] += f * dirs[k][a];
                out[3 * j + a] -= f * dirs[k][a];
            }
        }
    }

    /// `C u`: each active edge's rate of stretch `dirs[k] · (u_i − u_j)`.
    fn c_apply(&self, active: &[(usize, f64)], dirs: &[[f64; 3]], u: &[f64]) -> Vec<f64> {
        active
            .iter()
            .enumerate()
            .map(|(k, &(e, _))| {
                let [i, j] = self.edges[e];
                (0..3)
                    .map(|a| dirs[k][a] * (u[3 * i + a] - u[3 * j + a]))
                    .sum()
            })
            .collect()
    }

    /// CGLS for `min ‖Cᵀδ + r0‖` over the multipliers marked `free` (the others stay zero),
    /// from δ = 0, until `‖Cᵀδ + r0‖∞ ≤ tol`, 100 iterations without a tenth off the best
    /// residual, or [`CGLS_MAX_ITERATIONS`]. Returns the best δ seen and its residual
    /// (∞-norm).
    fn cgls(
        &self,
        active: &[(usize, f64)],
        dirs: &[[f64; 3]],
        free: &[bool],
        r0: &[f64],
        tol: f64,
    ) -> (Vec<f64>, f64) {
        let ct = |v: &[f64]| {
            let mut out = vec![0.0; 3 * self.n];
            self.add_ct(active, dirs, v, 1.0, &mut out);
            out
        };
        // C restricted to the free multipliers
        let c = |u: &[f64]| -> Vec<f64> {
            let mut cu = self.c_apply(active, dirs, u);
            for (v, &f) in cu.iter_mut().zip(free) {
                if !f {
                    *v = 0.0;
                }
            }
            cu
        };
        let mut delta = vec![0.0; active.len()];
        let mut r: Vec<f64> = r0.iter().map(|v| -v).collect();
        let mut sv = c(&r);
        let mut q = sv.clone();
        let mut gamma: f64 = sv.iter().map(|v| v * v).sum();
        let (mut best, mut best_delta) = (max_abs(r0), delta.clone());
        let mut since_best = 0;
        for it in 0..CGLS_MAX_ITERATIONS {
            // converged, or 100 iterations without taking a tenth off the best residual (the
            // floor, or a residual that Cᵀ's range cannot reach)
            if best <= tol || since_best >= 100 {
                if std::env::var_os("COERCE_IPM_TRACE").is_some() {
                    eprintln!("cgls: {it} iterations, residual {best:.1e}");
                }
                break;
            }
            since_best += 1;
            let t = ct(&q);
            let tt: f64 = t.iter().map(|v| v * v).sum();
            if !(tt > 0.0) {
                break;
            }
            let alpha = gamma / tt;
            for (d, qk) in delta.iter_mut().zip(&q) {
                *d += alpha * qk;
            }
            for (ri, ti) in r.iter_mut().zip(&t) {
                *ri -= alpha * ti;
            }
            let rn = max_abs(&r);
            if rn < 0.9 * best {
                since_best = 0;
            }
            if rn < best {
                best = rn;
                best_delta.clone_from(&delta);
            }
            sv = c(&r);
            let gnew: f64 = sv.iter().map(|v| v * v).sum();
            let beta = gnew / gamma;
            gamma = gnew;
            for (qk, sk) in q.iter_mut().zip(&sv) {
                *qk = sk + beta * *qk;
            }
        }
        (best_delta, best)
    }

    /// `y = Z (Zᵀ H Z)⁻¹ Zᵀ g` at a polished point, by augmented-Lagrangian iterations with
    /// the factorization `llt` of `H + ρ CᵀC` on the pattern `ap` (from
    /// [`InextensibilityLayer::factor_active`] at the polished point, where `c_e = 0`).
    pub(crate) fn tangent_solve(
        &self,
        x: &[f64],
        active: &[(usize, f64)],
        ap: &ActivePattern,
        llt: &Llt,
        g: &[f64],
    ) -> Vec<f64> {
        let dirs: Vec<[f64; 3]> = active.iter().map(|&(e, _)| self.edge_dir(x, e).0).collect();
        let mut nu = vec![0.0; active.len()];
        let mut y = vec![0.0; g.len()];
        let mut prev_cmax = f64::INFINITY;
        for _it in 0..30 {
            let mut rhs = g.to_vec();
            self.add_ct(active, &dirs, &nu, -1.0, &mut rhs);
            ap.symbolic.solve_in_place(llt, &mut rhs);
            y = rhs;
            let mut cmax: f64 = 0.0;
            for (n, cy) in nu.iter_mut().zip(self.c_apply(active, &dirs, &y)) {
                *n += RHO_TANGENT * cy;
                cmax = cmax.max(cy.abs());
            }
            let ymax = max_abs(&y).max(1e-300);
            // converged, or at the round-off floor of the solve (no more progress)
            if cmax <= 1e-15 * ymax || cmax >= 0.5 * prev_cmax {
                if std::env::var_os("COERCE_IPM_TRACE").is_some() {
                    eprintln!(
                        "tangent solve: {} solves, |Cy| {cmax:.1e} (|y| {ymax:.1e})",
                        _it + 1
                    );
                }
                break;
            }
            prev_cmax = cmax;
        }
        y
    }
}
