//! The start of the active-set Newton method: sweeps of dual coordinate ascent from r̂, the
//! edges with a positive multiplier there as the first active set, and the pattern the Newton
//! matrix is factored on.
//!
//! Dual coordinate ascent is Gauss–Seidel strain limiting that keeps each edge's multiplier:
//! an edge beyond its bound is pulled to it (its multiplier grows by the impulse), an edge
//! whose multiplier is positive but that is shorter than its bound is let go again (the
//! multiplier shrinks, down to zero). Plain strain limiting only ever shortens edges and
//! leaves far more of them at their bound than the projection does; the ascent converges to
//! the projection and its multipliers.

use super::super::layer::InextensibilityLayer;
use super::super::polish::ActivePattern;
use crate::linalg::edge_vector;
use crate::Result;

/// See [`Sweeper`]: a squared length below `(1 − SQUARED_BAND)` times the squared bound is
/// below the bound whatever the round-off of the square root (a few ulps).
const SQUARED_BAND: f64 = 1e-9;

/// What the Gauss–Seidel sweeps (the dual ascent, the working set's strain limiting) read,
/// computed once per call: the inverse masses, and for every edge a squared length below which
/// it is shorter than its bound whatever the round-off of the square root. Most edges are such
/// in most sweeps; they are passed over without a square root, and the others are decided
/// exactly as before.
pub(crate) struct Sweeper {
    /// `1 / k_i` per vertex (scaled units).
    pub w: Vec<f64>,
    clearly_short: Vec<f64>,
}

impl Sweeper {
    /// Edge `e`'s vector and length at `x` (as [`InextensibilityLayer::edge_vector`], the same
    /// bits), or `None` where it is clearly shorter than its bound.
    pub fn unless_clearly_short(
        &self,
        layer: &InextensibilityLayer,
        x: &[f64],
        e: usize,
    ) -> Option<([f64; 3], f64)> {
        let [i, j] = layer.edges[e];
        let d = edge_vector(x, i, j);
        let l2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        (l2 > self.clearly_short[e]).then(|| (d, l2.sqrt()))
    }
}

/// The first iterate, active set and pattern.
pub(crate) struct Guess {
    /// r̂ after the sweeps (scaled units).
    pub x: Vec<f64>,
    /// Edges with a positive multiplier there, ascending, with it.
    pub active: Vec<(usize, f64)>,
    /// Edges of the Newton matrix's pattern: those with a positive multiplier or within
    /// `pattern_margin` of their bound there.
    pub in_pattern: Vec<bool>,
}

impl InextensibilityLayer {
    /// [`super::super::ActiveSetParams::sweeps`] sweeps of dual coordinate ascent from `xh`,
    /// and the sets read off them.
    pub(crate) fn active_guess(&self, xh: &[f64]) -> Guess {
        let p = &self.params.active_set;
        let (x, lam) = self.dual_ascent(xh, p.sweeps);
        let m = self.edges.len();
        let active = (0..m)
            .filter(|&e| lam[e] > 0.0)
            .map(|e| (e, lam[e]))
            .collect();
        let near = 1.0 - p.pattern_margin;
        // every edge with a positive multiplier is in the pattern, wherever its length ended;
        // not the edges near their bound only at r̂, which the sweeps let go: on the shirt
        // stretched by 50 % they put the first correction's pattern past
        // `full_pattern_fraction`, and each later Newton step's factorization on every edge
        // (122 M flops instead of 6)
        let in_pattern = (0..m)
            .map(|e| lam[e] > 0.0 || self.ratio(&x, e) > near)
            .collect();
        Guess {
            x,
            active,
            in_pattern,
        }
    }

    /// The [`Sweeper`] of this layer.
    pub(crate) fn sweeper(&self) -> Sweeper {
        Sweeper {
            w: self.k.iter().map(|k| 1.0 / k).collect(),
            clearly_short: self
                .lmax
                .iter()
                .map(|l| l * l * (1.0 - SQUARED_BAND))
                .collect(),
        }
    }

    /// `sweeps` sweeps of dual coordinate ascent over the edges from `xh` (see the module
    /// documentation): the positions and every edge's multiplier.
    pub(crate) fn dual_ascent(&self, xh: &[f64], sweeps: usize) -> (Vec<f64>, Vec<f64>) {
        let mut x = xh.to_vec();
        let mut lam = vec![0.0; self.edges.len()];
        let sw = self.sweeper();
        for _ in 0..sweeps {
            for (e, &[i, j]) in self.edges.iter().enumerate() {
                // an edge with a multiplier may have to let go, whatever its length
                let (d, l) = if lam[e] == 0.0 {
                    match sw.unless_clearly_short(self, &x, e) {
                        Some(dl) => dl,
                        None => continue,
                    }
                } else {
                    self.edge_vector(&x, e)
                };
                let c = l - self.lmax[e];
                // (a zero-length edge has no direction to pull along)
                if (c <= 0.0 && lam[e] == 0.0) || !(l > 0.0) {
                    continue;
                }
                let (wi, wj) = (sw.w[i], sw.w[j]);
                let delta = (c / (wi + wj)).max(-lam[e]);
                lam[e] += delta;
                let f = delta / l;
                for a in 0..3 {
                    x[3 * i + a] -= wi * f * d[a];
                    x[3 * j + a] += wj * f * d[a];
                }
            }
        }
        (x, lam)
    }

    /// The pattern of the edges marked `in_pattern`: every edge's (shared by every solve on
    /// this layer) once they are more than
    /// [`super::super::ActiveSetParams::full_pattern_fraction`] of them.
    pub(crate) fn newton_pattern(&self, in_pattern: &[bool]) -> Result<ActivePattern> {
        let edges: Vec<usize> = (0..self.edges.len()).filter(|&e| in_pattern[e]).collect();
        let threshold = self.params.polish.supernodal_threshold;
        if self.past_full_pattern(edges.len()) {
            return self.full_active_pattern();
        }
        ActivePattern::new(self.n, &self.edges, &edges, threshold)
    }

    /// Whether `count` edges are more than
    /// [`super::super::ActiveSetParams::full_pattern_fraction`] of the layer's: past that, a
    /// pattern is every edge's.
    pub(crate) fn past_full_pattern(&self, count: usize) -> bool {
        count as f64 > self.params.active_set.full_pattern_fraction * self.edges.len() as f64
    }

    /// The pattern of every edge, analysed once per layer.
    pub(crate) fn full_active_pattern(&self) -> Result<ActivePattern> {
        if let Some(ap) = self.full_pattern.get() {
            return Ok(ap.clone());
        }
        let all: Vec<usize> = (0..self.edges.len()).collect();
        let threshold = self.params.polish.supernodal_threshold;
        let ap = ActivePattern::new(self.n, &self.edges, &all, threshold)?;
        Ok(self.full_pattern.get_or_init(|| ap).clone())
    }

    /// Adds to the pattern the `violated` edges, the edges among their one-ring, and every edge
    /// within the pattern margin of its bound at `x`.
    pub(crate) fn grow_pattern(&self, in_pattern: &mut [bool], x: &[f64], violated: &[usize]) {
        let margin = self.params.active_set.pattern_margin;
        self.grow_working_set(in_pattern, x, violated, margin);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bench::{grid_sheet, smooth_displacement};
    use crate::inextensible::InextensibleParams;

    /// The sweeps without passing over clearly short edges: every edge's length by its square
    /// root.
    fn plain_dual_ascent(l: &InextensibilityLayer, xh: &[f64], sweeps: usize) -> Vec<f64> {
        let mut x = xh.to_vec();
        let mut lam = vec![0.0; l.edges.len()];
        for _ in 0..sweeps {
            for (e, &[i, j]) in l.edges.iter().enumerate() {
                let (d, len) = l.edge_vector(&x, e);
                let c = len - l.lmax[e];
                if (c <= 0.0 && lam[e] == 0.0) || !(len > 0.0) {
                    continue;
                }
                let (wi, wj) = (1.0 / l.k[i], 1.0 / l.k[j]);
                let delta = (c / (wi + wj)).max(-lam[e]);
                lam[e] += delta;
                let f = delta / len;
                for a in 0..3 {
                    x[3 * i + a] -= wi * f * d[a];
                    x[3 * j + a] += wj * f * d[a];
                }
            }
        }
        x.extend(lam);
        x
    }

    /// The layer of an `nx × ny` grid sheet with default parameters, and its rest positions.
    fn grid_layer(nx: usize, ny: usize) -> (InextensibilityLayer, Vec<f64>) {
        let (x0, f) = grid_sheet(nx, ny, 0.1);
        let layer =
            InextensibilityLayer::from_rest_mesh(&x0, &f, 1.0, InextensibleParams::default())
                .unwrap();
        (layer, x0)
    }

    #[test]
    fn passing_over_clearly_short_edges_changes_no_bit_of_the_dual_ascent() {
        let (layer, x0) = grid_layer(14, 12);
        for (amp, seed) in [(0.3, 1), (0.6, 2)] {
            let (xh, _) = layer.scale(&smooth_displacement(&x0, 1.4, amp, seed));
            let (x, lam) = layer.dual_ascent(&xh, 50);
            let plain = plain_dual_ascent(&layer, &xh, 50);
            let (px, plam) = plain.split_at(x.len());
            assert!(
                lam.iter().filter(|&&l| l > 0.0).count() > 10,
                "edges pulled"
            );
            assert!(x.iter().zip(px).all(|(a, b)| a.to_bits() == b.to_bits()));
            assert!(lam
                .iter()
                .zip(plam)
                .all(|(a, b)| a.to_bits() == b.to_bits()));
        }
    }

    #[test]
    fn the_newton_pattern_leaves_out_edges_near_their_bound_only_at_the_prediction() {
        // a strong stretch: many edges near their bound at r̂ end well inside it after the
        // sweeps, with no multiplier
        let (layer, x0) = grid_layer(20, 18);
        let (xh, _) = layer.scale(&smooth_displacement(&x0, 1.4, 0.5, 3));
        let g = layer.active_guess(&xh);
        let near = 1.0 - layer.params.active_set.pattern_margin;
        let mut multiplier = vec![false; layer.edges.len()];
        for &(e, _) in &g.active {
            multiplier[e] = true;
        }
        let mut left_out = 0;
        for e in 0..layer.edges.len() {
            let wanted = multiplier[e] || layer.ratio(&g.x, e) > near;
            assert_eq!(g.in_pattern[e], wanted, "edge {e}");
            left_out += usize::from(!wanted && layer.ratio(&xh, e) > near);
        }
        assert!(left_out > 10, "{left_out} edges near their bound only at r̂");
    }
}
