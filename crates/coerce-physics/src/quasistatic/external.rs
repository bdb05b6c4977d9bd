//! Extra energy terms minimized together with the quasistatic energy (the simulator's body
//! contact, strain-limit and self-collision penalties).

use crate::linalg::Mat3;

/// An extra energy term minimized together with the quasistatic energy (for the simulator:
/// body collisions). Its Hessian is given as per-vertex 3×3 blocks that must be positive
/// semi-definite.
pub trait ExternalPotential: Sync {
    /// Energy at `x`.
    fn energy(&self, x: &[f64]) -> f64;
    /// Adds the gradient at `x` to `g`.
    fn add_gradient(&self, x: &[f64], g: &mut [f64]);
    /// Calls `add(i, block)` for every vertex `i` with a nonzero Hessian block.
    fn add_hessian(&self, x: &[f64], add: &mut dyn FnMut(usize, &Mat3));
    /// Calls `add(e, K)` for every mesh edge `e` (index in [`coerce_mesh::Topology::edges`])
    /// whose two vertices this term couples like a spring: `+K` on both diagonal blocks and
    /// `−K` off the diagonal. `K` must be positive semi-definite. None by default.
    fn add_edge_hessian(&self, _x: &[f64], _add: &mut dyn FnMut(usize, &Mat3)) {}
}

/// The sum of two external potentials.
pub struct Both<'a>(pub &'a dyn ExternalPotential, pub &'a dyn ExternalPotential);

impl ExternalPotential for Both<'_> {
    fn energy(&self, x: &[f64]) -> f64 {
        self.0.energy(x) + self.1.energy(x)
    }
    fn add_gradient(&self, x: &[f64], g: &mut [f64]) {
        self.0.add_gradient(x, g);
        self.1.add_gradient(x, g);
    }
    fn add_hessian(&self, x: &[f64], add: &mut dyn FnMut(usize, &Mat3)) {
        self.0.add_hessian(x, add);
        self.1.add_hessian(x, add);
    }
    fn add_edge_hessian(&self, x: &[f64], add: &mut dyn FnMut(usize, &Mat3)) {
        self.0.add_edge_hessian(x, add);
        self.1.add_edge_hessian(x, add);
    }
}
