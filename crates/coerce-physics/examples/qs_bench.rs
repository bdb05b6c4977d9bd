use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_physics::bench::smooth_displacement;
use coerce_physics::quasistatic::LinearSolver;
use coerce_physics::{Mu, QuasistaticLayer, QuasistaticParams};
use std::time::Instant;
fn main() {
    let g = tshirt(TShirtPreset::Paper).unwrap();
    let topo = g.topology().unwrap();
    let rest = g.rest_state(&topo).unwrap();
    let m = rest.masses(&topo, &g.faces, 0.15);
    let x = g.pillow_positions(0.1);
    let rh = smooth_displacement(&x, 0.6, 0.15, 3);
    for solver in [LinearSolver::Cholesky, LinearSolver::Pcg] {
        let layer = QuasistaticLayer::new(
            &topo,
            &rest,
            &m,
            QuasistaticParams {
                solver,
                ..Default::default()
            },
        )
        .unwrap();
        for mu in [1.0, 0.1, 0.01] {
            let t = Instant::now();
            let sol = layer.forward(&rh, &Mu::Global(mu)).unwrap();
            let f = t.elapsed().as_secs_f64();
            let t = Instant::now();
            let _ = sol.vjp(&rh).unwrap();
            let b = t.elapsed().as_secs_f64();
            let mui = vec![mu; topo.n_vertices];
            let vals_t = Instant::now();
            let _ = layer.hessian_times(&x, &mui, true, &rh);
            let _ = vals_t;
            println!(
                "{solver:?} mu {mu}: fwd {:.1} ms ({} its, {} fixed, {} fact, {} cg) bwd {:.1} ms",
                f * 1e3,
                sol.stats.newton_iterations,
                sol.stats.fixed_hessian_iterations,
                sol.stats.factorizations,
                sol.stats.cg_iterations,
                b * 1e3
            );
        }
    }
}
