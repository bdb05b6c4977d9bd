//! Profiling driver: the inextensibility forward and backward passes on an instance of `coerce
//! bench inextensible` (the 55 × 54 grid, the `paper` shirt with `shirt`, or a prediction of
//! that shirt given as an OBJ), repeated:
//! `cargo run --release -p coerce-physics --example inext_profile [repeats] [grid|shirt|PRED.obj]`,
//! e.g. under `perf record`. `COERCE_IPM_TOL` sets both interior-point tolerances (for
//! experiments with the hand-over to the polish); `COERCE_IPM_TRACE` prints the iterations.
use coerce_mesh::garment::{tshirt, TShirtPreset};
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
    let which = std::env::args().nth(2).unwrap_or_default();
    let shirt = which == "shirt" || which.ends_with(".obj");
    // the instances and displacements of `coerce bench inextensible`
    let (layer, rh) = if shirt {
        let g = tshirt(TShirtPreset::Paper).unwrap();
        let topo = g.topology().unwrap();
        let rest = g.rest_state(&topo).unwrap();
        let masses = rest.masses(&topo, &g.faces, 0.15);
        let layer = InextensibilityLayer::new(&topo, &rest, &masses, params()).unwrap();
        let rh = if which.ends_with(".obj") {
            // a prediction of the `paper` shirt, e.g. docs/bench_inputs/paper_baseline_prediction.obj
            coerce_mesh::obj::read_obj(&which).unwrap().positions
        } else {
            smooth_displacement(&g.pressed_flat_positions(), 0.6, 0.25, 7)
        };
        (layer, rh)
    } else {
        let (nx, ny) = (55, 54);
        let h = 0.55 / (nx - 1) as f64;
        let (x, f) = grid_sheet(nx, ny, h);
        let topo = Topology::new(x.len() / 3, &f).unwrap();
        let rest = RestState::from_positions(&topo, &f, &x).unwrap();
        let masses = rest.masses(&topo, &f, 0.15);
        let layer = InextensibilityLayer::new(&topo, &rest, &masses, params()).unwrap();
        (layer, smooth_displacement(&x, 0.55, 0.3, 7))
    };
    let g = coerce_physics::bench::random_vec(rh.len(), 3);
    for _ in 0..reps {
        let t = Instant::now();
        let sol = layer.forward(&rh).unwrap();
        let fw = t.elapsed().as_secs_f64() * 1e3;
        let t = Instant::now();
        sol.vjp(&g).unwrap();
        println!(
            "forward {fw:.1} ms, {} iterations, {} + {} factorizations + solves, polish {} + {}; backward {:.1} ms",
            sol.stats.iterations,
            sol.stats.factorizations,
            sol.stats.solves,
            sol.stats.polish_factorizations,
            sol.stats.polish_solves,
            t.elapsed().as_secs_f64() * 1e3
        );
    }
}
