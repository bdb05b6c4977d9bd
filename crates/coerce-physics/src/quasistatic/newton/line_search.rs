//! The backtracking (Armijo) line search on E, and the extrapolation of full steps.

use super::super::QuasistaticLayer;
use super::line_energy::LineEnergy;
use super::{Iterate, Problem};
use crate::linalg::max_abs;

/// Energy differences below this fraction of |E| are round-off: the step is then judged by
/// the force residual instead (close to the minimum).
const ENERGY_ROUNDOFF: f64 = 1e-12;

impl QuasistaticLayer {
    /// Backtracks from the full step along `d` until the Armijo condition holds (or, at
    /// round-off level of E, until the force residual falls); moves `s.x` there and returns
    /// the step length, `None` after [`super::super::QuasistaticParams::line_search_halvings`]
    /// halvings. `line` is E along `d` from `s.x` where there is one.
    pub(crate) fn line_search(
        &self,
        pb: &Problem,
        s: &mut Iterate,
        d: &[f64],
        (slope, res): (f64, f64),
        line: Option<&LineEnergy>,
    ) -> Option<f64> {
        let c = self.params.armijo;
        let e0 = line.map_or(s.e, |l| l.at(0.0));
        let mut alpha = 1.0;
        for _ in 0..self.params.line_search_halvings {
            let trial = || -> Vec<f64> { s.x.iter().zip(d).map(|(a, b)| a + alpha * b).collect() };
            let (et, x) = match line {
                Some(l) => (l.at(alpha), None),
                None => {
                    let x = trial();
                    (self.total_energy(&x, pb.r_hat, pb.mu, pb.ext), Some(x))
                }
            };
            let roundoff = (et - e0).abs() <= ENERGY_ROUNDOFF * e0.abs().max(f64::MIN_POSITIVE);
            let mut x = x;
            let ok = if roundoff {
                let xt = x.get_or_insert_with(trial);
                let gt = self.gradient(xt, pb.r_hat, pb.mu, pb.ext);
                let rt = max_abs(&gt) / pb.fscale;
                rt < (1.0 - c * alpha) * res
            } else {
                et <= e0 + c * alpha * slope
            };
            if ok {
                s.x = x.unwrap_or_else(trial);
                s.e = et;
                return Some(alpha);
            }
            alpha *= 0.5;
        }
        None
    }

    /// A full step that the definiteness fix made too short (a compressed region still
    /// buckling: its true curvature is below the fixed Hessian's) is extended by doubling
    /// while the energy keeps falling; otherwise such regions creep by one short step per
    /// factorization. Returns the final step length.
    pub(crate) fn extrapolate(
        &self,
        pb: &Problem,
        s: &mut Iterate,
        d: &[f64],
        line: Option<&LineEnergy>,
    ) -> f64 {
        let mut alpha = 1.0;
        for _ in 0..self.params.max_extrapolations {
            let a2 = 2.0 * alpha;
            // s.x is at alpha along d (from the line's origin where there is a line)
            let step = |x: &[f64]| -> Vec<f64> {
                x.iter().zip(d).map(|(a, b)| a + (a2 - alpha) * b).collect()
            };
            let (et, trial) = match line {
                Some(l) => (l.at(a2), None),
                None => {
                    let t = step(&s.x);
                    (self.total_energy(&t, pb.r_hat, pb.mu, pb.ext), Some(t))
                }
            };
            if !(et < s.e) || (s.e - et).abs() <= ENERGY_ROUNDOFF * s.e.abs() {
                break;
            }
            s.x = trial.unwrap_or_else(|| step(&s.x));
            s.e = et;
            alpha = a2;
        }
        alpha
    }
}
