use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_mesh::{RestState, Topology};
use coerce_physics::bench::{grid_sheet, smooth_displacement, stretch_ratios};
use coerce_physics::inextensible::reference::ConicForm;
use coerce_physics::{InextensibilityLayer, InextensibleParams};
use std::time::Instant;

fn run(name: &str, topo: &Topology, rest: &RestState, m: &[f64], x: &[f64], size: f64, amp: f64) {
    let layer = InextensibilityLayer::new(topo, rest, m, InextensibleParams::default()).unwrap();
    let rh = smooth_displacement(x, size, amp, 7);
    let st = stretch_ratios(&rh, &topo.edges, &rest.edge_lengths);
    let over = st.iter().filter(|&&s| s > 1.1).count();
    let mx = st.iter().cloned().fold(0.0, f64::max);
    for _ in 0..2 {
        let t = Instant::now();
        let sol = layer.forward(&rh).unwrap();
        let f = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let _ = sol.vjp(&rh).unwrap();
        let b = t.elapsed().as_secs_f64();
        println!("{name}: {} v, {over}/{} edges >10% (max {:.2}); fwd {:.1} ms bwd {:.1} ms it {} polish {} active {} polished {}", topo.n_vertices, topo.edges.len(), mx, f * 1e3, b * 1e3, sol.stats.iterations, sol.stats.polish_iterations, sol.stats.active_constraints, sol.stats.polished);
    }
    if std::env::var_os("NO_CLARABEL").is_none() {
        let t = Instant::now();
        let q = layer.solve_clarabel(&rh, ConicForm::Quadratic).unwrap();
        println!(
            "{name}: clarabel quad {:.1} ms it {}",
            t.elapsed().as_secs_f64() * 1e3,
            q.iterations
        );
    }
}

fn main() {
    let amp: f64 = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(0.3);
    let g = tshirt(TShirtPreset::Paper).unwrap();
    let topo = g.topology().unwrap();
    let rest = g.rest_state(&topo).unwrap();
    let m = rest.masses(&topo, &g.faces, 0.15);
    run(
        "shirt",
        &topo,
        &rest,
        &m,
        &g.pressed_flat_positions(),
        0.6,
        amp,
    );
    let (x, f) = grid_sheet(55, 54, 0.01);
    let topo = Topology::new(x.len() / 3, &f).unwrap();
    let rest = RestState::from_positions(&topo, &f, &x).unwrap();
    let m = rest.masses(&topo, &f, 0.15);
    run("grid", &topo, &rest, &m, &x, 0.55, amp);
}
