//! The problem data of one mesh: its edges and bounds, the zero-length spring stiffnesses, the
//! scaled units, and the symbolic analysis of `M`'s pattern.

use super::params::InextensibleParams;
use super::polish::ActivePattern;
use super::solution::InextensibleSolution;
use crate::error::check_input;
use crate::linalg::{edge_vector, BlockPattern, SymbolicLlt};
use crate::{PhysicsError, Result};
use coerce_mesh::{edge_ratios, RestState, Topology};
use rayon::prelude::*;
use std::sync::OnceLock;

/// Edges within this fraction of their bound at the solution count as active in
/// [`super::InextensibleStats::active_constraints`].
const ACTIVE_FRACTION: f64 = 1e-7;

/// The inextensibility projection for one mesh: built once (rest state, masses, symbolic
/// factorization), applied to many predictions, shareable across threads.
pub struct InextensibilityLayer {
    pub(crate) n: usize,
    pub(crate) edges: Vec<[usize; 2]>,
    /// Scaled edge bounds `(1 + ε) L_e / ℓ`.
    pub(crate) lmax: Vec<f64>,
    /// Scaled zero-length spring stiffnesses `k_i / k̄`.
    pub(crate) k: Vec<f64>,
    /// Length scale ℓ (mean edge bound, input units).
    pub(crate) length_scale: f64,
    /// Stiffness scale k̄ (mean positive `k`, input units).
    pub(crate) kbar: f64,
    pub(crate) pattern: BlockPattern,
    pub(crate) symbolic: SymbolicLlt,
    pub(crate) params: InextensibleParams,
    pub(crate) lmax_input: Vec<f64>,
    /// The pattern of every edge for the active-set Newton method, analysed on first use.
    pub(crate) full_pattern: OnceLock<ActivePattern>,
}

impl InextensibilityLayer {
    /// Builds the layer from a topology, a rest state and the zero-length spring stiffnesses
    /// `k` (normally the lumped masses; zero entries, e.g. isolated vertices, are replaced by
    /// the mean, which does not change r*).
    pub fn new(
        topo: &Topology,
        rest: &RestState,
        k: &[f64],
        params: InextensibleParams,
    ) -> Result<Self> {
        let n = topo.n_vertices;
        check_input("k", k, n)?;
        params.validate()?;
        if k.iter().any(|&v| v < 0.0) {
            return Err(PhysicsError::Param("negative zero-length stiffness".into()));
        }
        let kbar = k.iter().sum::<f64>() / k.iter().filter(|&&v| v > 0.0).count().max(1) as f64;
        if !(kbar > 0.0) {
            return Err(PhysicsError::Param(
                "all zero-length stiffnesses are zero".into(),
            ));
        }
        let lmax_input: Vec<f64> = rest
            .edge_lengths
            .iter()
            .map(|l| (1.0 + params.eps) * l)
            .collect();
        let length_scale = lmax_input.iter().sum::<f64>() / lmax_input.len().max(1) as f64;
        if !(length_scale > 0.0) {
            return Err(PhysicsError::Param("mesh has no edges".into()));
        }
        let pattern = BlockPattern::new(n, &topo.edges);
        let symbolic = SymbolicLlt::new(&pattern)?;
        Ok(InextensibilityLayer {
            n,
            edges: topo.edges.clone(),
            lmax: lmax_input.iter().map(|l| l / length_scale).collect(),
            k: k.iter()
                .map(|&v| if v > 0.0 { v / kbar } else { 1.0 })
                .collect(),
            length_scale,
            kbar,
            pattern,
            symbolic,
            params,
            lmax_input,
            full_pattern: OnceLock::new(),
        })
    }

    /// Builds the layer for a mesh in its rest positions, with `k^z` the lumped masses
    /// (`density` × one third of the adjacent rest triangle areas).
    pub fn from_rest_mesh(
        rest_positions: &[f64],
        faces: &[[usize; 3]],
        density: f64,
        params: InextensibleParams,
    ) -> Result<Self> {
        let (topo, rest, m) = RestState::from_mesh(rest_positions, faces, density)?;
        Self::new(&topo, &rest, &m, params)
    }

    /// The layer restricted to the edges `ws` (same vertices, masses and scales), with its
    /// own pattern and symbolic analysis: the problem of one working-set round.
    pub(crate) fn restricted(&self, ws: &[usize]) -> Result<InextensibilityLayer> {
        let edges: Vec<[usize; 2]> = ws.iter().map(|&e| self.edges[e]).collect();
        let pattern = BlockPattern::new(self.n, &edges);
        let symbolic = SymbolicLlt::new(&pattern)?;
        Ok(InextensibilityLayer {
            n: self.n,
            lmax: ws.iter().map(|&e| self.lmax[e]).collect(),
            lmax_input: ws.iter().map(|&e| self.lmax_input[e]).collect(),
            edges,
            k: self.k.clone(),
            length_scale: self.length_scale,
            kbar: self.kbar,
            pattern,
            symbolic,
            params: self.params.clone(),
            full_pattern: OnceLock::new(),
        })
    }

    /// Number of vertices.
    pub fn n_vertices(&self) -> usize {
        self.n
    }
    /// The constrained edges.
    pub fn edges(&self) -> &[[usize; 2]] {
        &self.edges
    }
    /// Edge bounds `(1 + ε) L_e` in input units.
    pub fn edge_bounds(&self) -> &[f64] {
        &self.lmax_input
    }
    /// The parameters.
    pub fn params(&self) -> &InextensibleParams {
        &self.params
    }

    /// Largest relative violation `max_e (‖x_i − x_j‖ / l_e^max − 1)` of positions `x`.
    pub fn max_violation(&self, x: &[f64]) -> f64 {
        edge_ratios(x, &self.edges, &self.lmax_input)
            .into_iter()
            .fold(f64::NEG_INFINITY, f64::max)
            - 1.0
    }

    /// `Σ ½ k_i ‖x_i − r̂_i‖²` in input units.
    pub fn objective(&self, x: &[f64], r_hat: &[f64]) -> f64 {
        (0..self.n)
            .map(|i| {
                0.5 * self.kbar
                    * self.k[i]
                    * (0..3)
                        .map(|a| (x[3 * i + a] - r_hat[3 * i + a]).powi(2))
                        .sum::<f64>()
            })
            .sum()
    }

    /// The zero-length spring stiffnesses `k_i` used (input units).
    pub fn stiffnesses(&self) -> Vec<f64> {
        self.k.iter().map(|v| v * self.kbar).collect()
    }

    /// [`InextensibilityLayer::forward`] over many predictions, in parallel.
    pub fn forward_batch(&self, r_hats: &[Vec<f64>]) -> Vec<Result<InextensibleSolution<'_>>> {
        r_hats.par_iter().map(|r| self.forward(r)).collect()
    }

    /// Positions in scaled units (centred, divided by ℓ), and the centre.
    pub(crate) fn scale(&self, r: &[f64]) -> (Vec<f64>, [f64; 3]) {
        let mut c = [0.0; 3];
        for i in 0..self.n {
            for a in 0..3 {
                c[a] += r[3 * i + a] / self.n as f64;
            }
        }
        let x = r
            .iter()
            .enumerate()
            .map(|(k, v)| (v - c[k % 3]) / self.length_scale)
            .collect();
        (x, c)
    }

    /// The inverse of [`Self::scale`].
    pub(crate) fn unscale(&self, x: &[f64], c: [f64; 3]) -> Vec<f64> {
        x.iter()
            .enumerate()
            .map(|(k, v)| v * self.length_scale + c[k % 3])
            .collect()
    }

    /// Edge `e`'s vector `x_i − x_j` and its length.
    pub(crate) fn edge_vector(&self, x: &[f64], e: usize) -> ([f64; 3], f64) {
        let [i, j] = self.edges[e];
        let d = edge_vector(x, i, j);
        (d, (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt())
    }

    /// Edge `e`'s unit direction and its length.
    pub(crate) fn edge_dir(&self, x: &[f64], e: usize) -> ([f64; 3], f64) {
        let (d, l) = self.edge_vector(x, e);
        (d.map(|v| v / l), l)
    }

    /// `‖x_i − x_j‖ / l_e^max` of edge `e` (scaled units).
    pub(crate) fn ratio(&self, x: &[f64], e: usize) -> f64 {
        self.edge_vector(x, e).1 / self.lmax[e]
    }

    /// Edges at their bound (within [`ACTIVE_FRACTION`]) in `x` (input units).
    pub(crate) fn count_active(&self, x: &[f64]) -> usize {
        edge_ratios(x, &self.edges, &self.lmax_input)
            .into_iter()
            .filter(|&r| r >= 1.0 - ACTIVE_FRACTION)
            .count()
    }

    /// For every edge of this layer, its position in `ws` (edge indices of this layer), or
    /// `usize::MAX` where it is not in it.
    pub(crate) fn positions_in(&self, ws: &[usize]) -> Vec<usize> {
        let mut pos = vec![usize::MAX; self.edges.len()];
        for (k, &e) in ws.iter().enumerate() {
            pos[e] = k;
        }
        pos
    }
}
