//! Constraint generation ([`super::WorkingSetParams`]): the interior point and the polish on a
//! layer restricted to the edges near their bound, every omitted edge checked at the solution.
//!
//! The first round's interior point starts from `warm` where given (the active-set Newton
//! method's dual-ascent start, restricted to the set), else cold. The first working set holds
//! the edges within `input_margin` of their bound at r̂ and those
//! within `margin` of it after `sweeps` Gauss–Seidel strain-limiting sweeps
//! ([`InextensibilityLayer::strain_limited`]), a cheap guess of which edges the projection
//! pulls tight. After each solve (interior point and polish on the working set's own pattern
//! and symbolic analysis), every omitted edge is checked at the solution. When one is beyond
//! its bound, it joins the set with the one-ring of its vertices and every edge within the
//! margin of its bound, and the interior point resumes from the previous round's iterate
//! (`warm_shift`). The first round's interior point also pauses once at `probe_tolerance` for
//! the same check at its iterate, and continues on the grown set from there (`probe_shift`).
//! At most `max_rounds` rounds.
//!
//! The answer is `None` (solve on every edge instead) when the set grows past `max_fraction`
//! of the edges, when a round fails or ends unpolished with an omitted edge violated, or when
//! the rounds run out. A round that ends unpolished (a degenerate active set on which the
//! polish fails) with every omitted edge feasible is the answer: its interior point, extended
//! to every edge ([`InextensibilityLayer::interior_on_every_edge`]).

use super::cone::{self, V4};
use super::forward::Core;
use super::ipm::{IpmState, Work};
use super::layer::InextensibilityLayer;
use super::solution::Derivative;
use crate::Result;
use std::time::Instant;

/// An omitted edge counts as violated at a round's solution when it is longer than this
/// times its bound (round-off of the polished lengths).
const VIOLATION_SLACK: f64 = 1.0 + 1e-13;

/// The dual of an omitted edge's cone in the extended interior-point data: this times its
/// bound, along the axis (a negligible term of `M`).
const OMITTED_DUAL: f64 = 1e-12;

/// The slack of an omitted edge is kept at least this times its length inside its cone.
const OMITTED_SLACK: f64 = 1.000_001;

/// The previous round's final interior-point state, its working set, and the shift of its
/// cones off the boundary for the next round.
type Carry = (IpmState, Vec<usize>, f64);

/// What the first round's early pause found.
enum Probe {
    /// Its interior point failed: solve on every edge.
    Failed,
    /// Omitted edges were violated at its iterate: the set grew.
    Grew(IpmState),
    /// None was: continue from the iterate.
    Clean(IpmState),
}

impl InextensibilityLayer {
    /// The driver of constraint generation (see the module documentation).
    pub(crate) fn solve_working_set(
        &self,
        xh: &[f64],
        warm: Option<&IpmState>,
        work: &mut Work,
    ) -> Result<Option<Core>> {
        let wp = &self.params.working_set;
        let m = self.edges.len();
        let too_many = |count: usize| count as f64 > wp.max_fraction * m as f64;
        // a prediction with most edges near their bound (an untrained network's) is solved on
        // every edge: no sweeps spent on it
        if too_many(self.near_bound(xh, wp.input_margin).len()) {
            return Ok(None);
        }
        let mut in_set = self.initial_working_set(xh);
        let mut last: Option<Carry> = None;
        let mut probed = false;
        // interior-point iterations of the earlier rounds
        let mut iterations = 0;
        for _ in 0..wp.max_rounds {
            let ws: Vec<usize> = (0..m).filter(|&e| in_set[e]).collect();
            if too_many(ws.len()) {
                return Ok(None);
            }
            work.working_set_rounds += 1;
            work.working_set_edges = ws.len();
            let t_r = Instant::now();
            let sub = self.restricted(&ws)?;
            debug_elapsed("working set's pattern and symbolic analysis", t_r);
            let mut start = last
                .take()
                .map(|(pst, pws, tau)| self.map_ipm_state(pst, &pws, &ws, tau))
                .or_else(|| (!probed).then(|| warm.map(|w| restrict(w, &ws))).flatten());
            if !probed {
                probed = true;
                match self.probe(&sub, xh, &mut in_set, start.take(), work) {
                    Probe::Failed => return Ok(None),
                    Probe::Grew(st) => {
                        iterations += st.iterations;
                        last = Some((st, ws, wp.probe_shift));
                        continue;
                    }
                    Probe::Clean(st) => start = Some(st),
                }
            }
            let t_c = Instant::now();
            let Ok(core) = sub.solve_core(xh, start, work) else {
                return Ok(None);
            };
            debug_elapsed("solve on the working set", t_c);
            let violated = self.omitted_violated(&in_set, &core.x, VIOLATION_SLACK);
            tracing::debug!(
                "working set of {} edges: {} omitted edges violated",
                ws.len(),
                violated.len()
            );
            if violated.is_empty() {
                return Ok(self.finish(core, &ws, iterations));
            }
            if !matches!(core.deriv, Derivative::Active { .. }) {
                return Ok(None);
            }
            self.grow_working_set(&mut in_set, &core.x, &violated, wp.margin);
            iterations += core.st.iterations;
            last = Some((core.st, ws, wp.warm_shift));
        }
        Ok(None)
    }

    /// The first round's interior point stopped early, at the probe tolerance, to check the
    /// omitted edges at its iterate: edges pulled past their bound show up there already,
    /// and joining them now costs less than a second round.
    fn probe(
        &self,
        sub: &InextensibilityLayer,
        xh: &[f64],
        in_set: &mut [bool],
        start: Option<IpmState>,
        work: &mut Work,
    ) -> Probe {
        let tol = self.params.working_set.probe_tolerance;
        let Ok(st) = sub.ipm(xh, tol, tol, start, work) else {
            return Probe::Failed;
        };
        let violated = self.omitted_violated(in_set, &st.x, 1.0);
        tracing::debug!(
            "probe after {} iterations: {} omitted edges violated",
            st.iterations,
            violated.len()
        );
        if violated.is_empty() {
            return Probe::Clean(st);
        }
        let margin = self.params.working_set.margin;
        self.grow_working_set(in_set, &st.x, &violated, margin);
        Probe::Grew(st)
    }

    /// A round whose solution leaves every omitted edge feasible: its derivative data back in
    /// this layer's edge indices, `None` for an identity (which a round never returns).
    fn finish(&self, core: Core, ws: &[usize], iterations: usize) -> Option<Core> {
        let Core {
            x,
            deriv,
            mut st,
            polish,
        } = core;
        let deriv = match deriv {
            Derivative::Active {
                x: xa,
                active,
                pattern,
                kept,
            } => Derivative::Active {
                x: xa,
                active: active.into_iter().map(|(e, l)| (ws[e], l)).collect(),
                pattern: pattern.renumbered(ws, self.edges.len()),
                kept,
            },
            // The polish did not pass its check (a degenerate active set, on which it can
            // cycle), so the working set's interior point is the answer. Every omitted edge is
            // strictly feasible there: its constraint is inactive, with a zero multiplier, so
            // solving again on every edge would repeat the same interior point and the same
            // failing polish, at about 20× the cost.
            // (a factorization of the working set's M is not one of this layer's)
            Derivative::Interior(nt, z0, _) => {
                let (nt, z0) = self.interior_on_every_edge(&x, ws, nt, z0);
                Derivative::Interior(nt, z0, None)
            }
            Derivative::Identity => return None,
        };
        st.iterations += iterations;
        Some(Core {
            x,
            deriv,
            st,
            polish,
        })
    }

    /// The edges within `margin` of their bound at `x` (ratio above `1 − margin`).
    fn near_bound(&self, x: &[f64], margin: f64) -> Vec<usize> {
        (0..self.edges.len())
            .filter(|&e| self.ratio(x, e) > 1.0 - margin)
            .collect()
    }

    /// The first working set: near the bound at `xh`, or after the strain-limiting sweeps.
    fn initial_working_set(&self, xh: &[f64]) -> Vec<bool> {
        let wp = &self.params.working_set;
        let t_gs = Instant::now();
        let xg = self.strain_limited(xh, wp.sweeps);
        debug_elapsed("strain-limiting sweeps", t_gs);
        (0..self.edges.len())
            .map(|e| {
                self.ratio(xh, e) > 1.0 - wp.input_margin || self.ratio(&xg, e) > 1.0 - wp.margin
            })
            .collect()
    }

    /// The omitted edges longer than `bound` times their limit at `x`.
    fn omitted_violated(&self, in_set: &[bool], x: &[f64], bound: f64) -> Vec<usize> {
        (0..self.edges.len())
            .filter(|&e| !in_set[e] && self.ratio(x, e) > bound)
            .collect()
    }

    /// Gauss–Seidel strain limiting of `xh` (scaled units): `sweeps` passes over the edges,
    /// each moving the two ends of an edge longer than its bound towards each other, in inverse
    /// proportion to their stiffnesses, until it is at its bound. An approximation of the
    /// projection, used to guess its active set.
    pub(crate) fn strain_limited(&self, xh: &[f64], sweeps: usize) -> Vec<f64> {
        let mut x = xh.to_vec();
        let sw = self.sweeper();
        for _ in 0..sweeps {
            for (e, &[i, j]) in self.edges.iter().enumerate() {
                let Some((d, l)) = sw.unless_clearly_short(self, &x, e) else {
                    continue;
                };
                if l > self.lmax[e] {
                    let (wi, wj) = (sw.w[i], sw.w[j]);
                    let f = (l - self.lmax[e]) / (l * (wi + wj));
                    for a in 0..3 {
                        x[3 * i + a] -= wi * f * d[a];
                        x[3 * j + a] += wj * f * d[a];
                    }
                }
            }
        }
        x
    }

    /// Adds to the working set the `violated` edges, the edges between vertices of their
    /// one-ring (what pulls an edge past its bound usually pulls its neighbours next), and
    /// every edge within `margin` of its bound at `x`.
    pub(crate) fn grow_working_set(
        &self,
        in_set: &mut [bool],
        x: &[f64],
        violated: &[usize],
        margin: f64,
    ) {
        let mut near = vec![false; self.n];
        for &e in violated {
            let [i, j] = self.edges[e];
            near[i] = true;
            near[j] = true;
        }
        let mut ring = near.clone();
        for &[i, j] in &self.edges {
            if near[i] || near[j] {
                ring[i] = true;
                ring[j] = true;
            }
        }
        for (e, v) in in_set.iter_mut().enumerate() {
            let [i, j] = self.edges[e];
            if (ring[i] && ring[j]) || self.edge_vector(x, e).1 > (1.0 - margin) * self.lmax[e] {
                *v = true;
            }
        }
    }

    /// The interior-point state `pst` of the working set `pws` carried over to the working set
    /// `ws` (full edge indices): kept cones moved off the boundary by `tau` along `e₀`, added
    /// edges started just inside their cone at `pst.x` (`added_slack`).
    fn map_ipm_state(&self, pst: IpmState, pws: &[usize], ws: &[usize], tau: f64) -> IpmState {
        let pos = self.positions_in(pws);
        let slack = self.params.working_set.added_slack;
        let (mut sv, mut zv): (Vec<V4>, Vec<V4>) =
            (Vec::with_capacity(ws.len()), Vec::with_capacity(ws.len()));
        for &e in ws {
            if pos[e] != usize::MAX {
                let (mut se, mut ze) = (pst.s[pos[e]], pst.z[pos[e]]);
                se[0] += tau;
                ze[0] += tau;
                sv.push(se);
                zv.push(ze);
            } else {
                let (d, l) = self.edge_vector(&pst.x, e);
                sv.push([slack * l.max(self.lmax[e]), d[0], d[1], d[2]]);
                zv.push([1.0, 0.0, 0.0, 0.0]);
            }
        }
        IpmState::resumed(pst.x, sv, zv)
    }

    /// The interior-point derivative data of a working set's solution (`nt`, `z0` per edge of
    /// `ws`) extended to every edge of this layer. An omitted edge is strictly inside its
    /// bound at `x`: it gets a zero multiplier and the scaling of an inactive cone, slack
    /// `(max(l^max, (1 + 1e-6) l), x_i − x_j)` with a dual of `1e-12 · l^max` on its axis,
    /// whose term in `M` (about `z₀ / (l^max − l)`) is negligible against the mass term.
    fn interior_on_every_edge(
        &self,
        x: &[f64],
        ws: &[usize],
        nt: Vec<cone::Nt>,
        z0: Vec<f64>,
    ) -> (Vec<cone::Nt>, Vec<f64>) {
        let m = self.edges.len();
        let pos = self.positions_in(ws);
        let mut nt_full = Vec::with_capacity(m);
        let mut z_full = vec![0.0; m];
        for e in 0..m {
            if pos[e] != usize::MAX {
                nt_full.push(nt[pos[e]]);
                z_full[e] = z0[pos[e]];
            } else {
                // (an omitted edge may sit within 1e-13 of its bound: keep the slack inside)
                let (d, l) = self.edge_vector(x, e);
                let s = [self.lmax[e].max(OMITTED_SLACK * l), d[0], d[1], d[2]];
                let z = [OMITTED_DUAL * self.lmax[e], 0.0, 0.0, 0.0];
                nt_full.push(cone::Nt::new(&s, &z));
            }
        }
        (nt_full, z_full)
    }
}

/// Logs the time since `t` at debug level.
/// The every-edge interior-point state `st` on the edges `ws`.
fn restrict(st: &IpmState, ws: &[usize]) -> IpmState {
    let s = ws.iter().map(|&e| st.s[e]).collect();
    let z = ws.iter().map(|&e| st.z[e]).collect();
    IpmState::resumed(st.x.clone(), s, z)
}

fn debug_elapsed(what: &str, t: Instant) {
    tracing::debug!("{what}: {:.2} ms", t.elapsed().as_secs_f64() * 1e3);
}
