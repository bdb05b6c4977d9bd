//! Profiling driver: the inextensibility forward pass on the 55 × 54 grid of `coerce bench
//! inextensible`, repeated (`cargo run --release -p coerce-physics --example inext_profile
//! [repeats]`, e.g. under `perf record`).
use coerce_mesh::{RestState, Topology};
use coerce_physics::bench::{grid_sheet, smooth_displacement};
use coerce_physics::{InextensibilityLayer, InextensibleParams};
use std::time::Instant;

/// Default parameters, or the IPM tolerances from `COERCE_IPM_TOL` (both at once).
fn params() -> InextensibleParams {
    let mut p = InextensibleParams::default();
    if let Some(t) = std::env::var("COERCE_IPM_TOL")
        .ok()
        .and_then(|s| s.parse().ok())
    {
        p.tolerance = t;
        p.gap_tolerance = t;
    }
    p
}

fn main() {
    let reps: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(5);
    let (nx, ny) = (55, 54);
    let h = 0.55 / (nx - 1) as f64;
    let (x, f) = grid_sheet(nx, ny, h);
    let topo = Topology::new(x.len() / 3, &f).unwrap();
    let rest = RestState::from_positions(&topo, &f, &x).unwrap();
    let masses = rest.masses(&topo, &f, 0.15);
    let layer = InextensibilityLayer::new(&topo, &rest, &masses, params()).unwrap();
    let rh = smooth_displacement(&x, 0.55, 0.3, 7);
    let g = coerce_physics::bench::random_vec(rh.len(), 3);
    for _ in 0..reps {
        let t = Instant::now();
        let sol = layer.forward(&rh).unwrap();
        let fw = t.elapsed().as_secs_f64() * 1e3;
        let t = Instant::now();
        sol.vjp(&g).unwrap();
        println!(
            "forward {fw:.1} ms, {} iterations, {} factorizations, {} solves; backward {:.1} ms",
            sol.stats.iterations,
            sol.stats.factorizations,
            sol.stats.solves,
            t.elapsed().as_secs_f64() * 1e3
        );
    }
}
