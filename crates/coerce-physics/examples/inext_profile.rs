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
    if std::env::var_os("COERCE_NO_WORKING_SET").is_some() {
        p.working_set = false;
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
        let (nx, ny) = if which == "grid110" {
            (110, 108)
        } else {
            (55, 54)
        };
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
        if std::env::var_os("HIST").is_some() {
            histogram(&layer, &rh, &sol);
        }
        let t = Instant::now();
        sol.vjp(&g).unwrap();
        println!(
            "forward {fw:.1} ms, {} iterations, {} + {} factorizations + solves, polish {} + {}, working set {} rounds {} edges, objective {:.15e}; backward {:.1} ms",
            sol.stats.iterations,
            sol.stats.factorizations,
            sol.stats.solves,
            sol.stats.polish_factorizations,
            sol.stats.polish_solves,
            sol.stats.working_set_rounds,
            sol.stats.working_set_edges,
            sol.stats.objective,
            t.elapsed().as_secs_f64() * 1e3
        );
    }
}

/// With `HIST` set: how far below their bound at r̂ the edges active at r* started (what a
/// working set must take in).
fn histogram(layer: &InextensibilityLayer, rh: &[f64], sol: &coerce_physics::InextensibleSolution) {
    let lam = sol.multipliers();
    let ratios = coerce_mesh::edge_ratios(rh, layer.edges(), layer.edge_bounds());
    let mut min_active = f64::INFINITY;
    let cuts = [0.8, 0.85, 0.9, 0.93, 0.95, 0.97, 0.98, 0.99, 1.0];
    let mut n_above = vec![0usize; cuts.len()];
    let mut act_above = vec![0usize; cuts.len()];
    let n_act = lam.iter().filter(|&&l| l > 0.0).count();
    for e in 0..lam.len() {
        let r = ratios[e];
        for (k, c) in cuts.iter().enumerate() {
            if r > *c {
                n_above[k] += 1;
                if lam[e] > 0.0 {
                    act_above[k] += 1;
                }
            }
        }
        if lam[e] > 0.0 {
            min_active = min_active.min(r);
        }
    }
    println!("active {n_act}, min r̂ ratio of an active edge {min_active:.4}");
    for k in 0..cuts.len() {
        println!(
            "  ratio > {}: {} edges, {} active",
            cuts[k], n_above[k], act_above[k]
        );
    }
}
