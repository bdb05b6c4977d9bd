//! Studies of the quasistatic solve on a given prediction (e.g.
//! docs/bench_inputs/paper_baseline_prediction.obj, with REST from `coerce garment --preset
//! paper`):
//!
//! ```text
//! cargo run --release -p coerce-physics --example qs_prediction -- tolerance REST.obj PRED.obj [mu] [density]
//! cargo run --release -p coerce-physics --example qs_prediction -- warm REST.obj PRED.obj [mu] [density]
//! ```
//!
//! `tolerance`: how the tolerance trades Newton iterations for accuracy (iterations, time and
//! the distance to the tightest solve). `warm`: would warm starts help the quasistatic prior in
//! training? The prediction is moved by a smooth displacement, as one training step would move
//! it, and solved from scratch and from the previous solution; the warm solve and its backward
//! pass are timed for each linear solver. μ defaults to 1, the density
//! (kg/m², for the lumped masses) to 0.15.
use coerce_mesh::obj::read_obj;
use coerce_mesh::TriMesh;
use coerce_physics::bench::smooth_displacement;
use coerce_physics::{Mu, QuasistaticLayer, QuasistaticParams};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: qs_prediction tolerance|warm REST.obj PRED.obj [mu] [density]";
    let (Some(mode), Some(rest), Some(pred)) = (args.get(1), args.get(2), args.get(3)) else {
        eprintln!("{usage}");
        std::process::exit(2);
    };
    let load = |p: &str| -> TriMesh { read_obj(p).unwrap().mesh().unwrap() };
    let (rest, pred) = (load(rest), load(pred));
    let mu: f64 = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let density: f64 = args.get(5).and_then(|s| s.parse().ok()).unwrap_or(0.15);
    match mode.as_str() {
        "tolerance" => tolerance(&rest, &pred, mu, density),
        "warm" => warm(&rest, &pred, Mu::Global(mu), density),
        _ => {
            eprintln!("{usage}");
            std::process::exit(2);
        }
    }
}

fn tolerance(rest: &TriMesh, pred: &TriMesh, mu: f64, density: f64) {
    let mut sols = Vec::new();
    for (tol, extrapolate) in [
        (1e-10, true),
        (1e-8, true),
        (1e-8, false),
        (1e-6, true),
        (1e-5, true),
        (1e-4, true),
        (1e-3, true),
    ] {
        let params = QuasistaticParams {
            tolerance: tol,
            extrapolate,
            ..Default::default()
        };
        let l = QuasistaticLayer::from_rest_mesh(&rest.positions, &rest.faces, density, params)
            .unwrap();
        let t = Instant::now();
        let s = l.forward(&pred.positions, &Mu::Global(mu)).unwrap();
        let ms = t.elapsed().as_secs_f64() * 1e3;
        let x = s.r_star.clone();
        let (rms, max) = match sols.first() {
            None => (0.0, 0.0),
            Some(x0) => {
                let d: Vec<f64> = x
                    .chunks_exact(3)
                    .zip(<Vec<f64> as AsRef<[f64]>>::as_ref(x0).chunks_exact(3))
                    .map(|(a, b)| {
                        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2))
                            .sqrt()
                    })
                    .collect();
                (
                    (d.iter().map(|v| v * v).sum::<f64>() / d.len() as f64).sqrt(),
                    d.iter().cloned().fold(0.0, f64::max),
                )
            }
        };
        println!(
            "tol {tol:.0e} extrapolate {extrapolate}: {} Newton, {} factorizations, {ms:.0} ms, vs tightest: rms {:.4} mm max {:.4} mm",
            s.stats.newton_iterations,
            s.stats.factorizations,
            rms * 1e3,
            max * 1e3
        );
        sols.push(x);
    }
}

fn warm(rest: &TriMesh, pred: &TriMesh, mu: Mu, density: f64) {
    use coerce_physics::quasistatic::LinearSolver;
    let solvers = [
        LinearSolver::Cholesky,
        LinearSolver::Pcg,
        LinearSolver::Auto,
    ];
    let layers: Vec<QuasistaticLayer> = solvers
        .iter()
        .map(|&solver| {
            QuasistaticLayer::from_rest_mesh(
                &rest.positions,
                &rest.faces,
                density,
                QuasistaticParams {
                    solver,
                    ..Default::default()
                },
            )
            .unwrap()
        })
        .collect();
    let l = &layers[0];
    let r0 = pred.positions.clone();
    let s0 = l.forward(&r0, &mu).unwrap();
    // the hint a training epoch keeps for the next: where the default solver's cold solve
    // gave up PCG
    let hint = layers[2]
        .forward(&r0, &mu)
        .unwrap()
        .stats
        .switched_at_residual;
    println!(
        "cold solve of r̂: {} Newton iterations; Auto gave up PCG at residual {hint:?}",
        s0.stats.newton_iterations
    );
    for amp in [0.0005, 0.002, 0.01, 0.05] {
        // a smooth change of r̂ with strain amplitude `amp` (about amp × 0.6 m in position)
        let r1 = smooth_displacement(&r0, 0.6, amp, 9);
        let dmax = r1
            .iter()
            .zip(&r0)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        let cold = l.forward(&r1, &mu).unwrap();
        let warm = l.forward_from(&r1, &mu, &s0.r_star).unwrap();
        let diff = cold
            .r_star
            .iter()
            .zip(&warm.r_star)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        println!(
            "r̂ moved by up to {:.2} mm: cold {} iterations, warm {} iterations; results differ by up to {:.3} mm",
            dmax * 1e3,
            cold.stats.newton_iterations,
            warm.stats.newton_iterations,
            diff * 1e3
        );
        // the warm solve and its backward pass, as a training step does them, per solver
        let runs = solvers
            .iter()
            .zip(&layers)
            .map(|(s, l)| (format!("{s:?}"), l, None))
            .chain([("Auto, hinted".to_string(), &layers[2], hint)]);
        for (solver, layer, h) in runs {
            let t = Instant::now();
            let w = layer.forward_hinted(&r1, &mu, &s0.r_star, h).unwrap();
            let fwd = t.elapsed().as_secs_f64();
            let t = Instant::now();
            w.vjp(&r1).unwrap();
            println!(
                "    {solver}: warm {} Newton iterations, {} factorizations, {} CG iterations: forward {:.1} ms, backward {:.1} ms",
                w.stats.newton_iterations,
                w.stats.factorizations,
                w.stats.cg_iterations,
                fwd * 1e3,
                t.elapsed().as_secs_f64() * 1e3
            );
        }
    }
}
