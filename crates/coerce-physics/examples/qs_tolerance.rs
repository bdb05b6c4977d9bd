//! How the quasistatic solve's tolerance trades iterations for accuracy on a given
//! prediction: `cargo run --release -p coerce-physics --example qs_tolerance REST.obj PRED.obj
//! [mu] [density]`. Prints Newton iterations, time and the distance to the tightest solve.
use coerce_mesh::obj::read_obj;
use coerce_physics::{Mu, QuasistaticLayer, QuasistaticParams};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let rest = read_obj(std::path::Path::new(&args[1]))
        .unwrap()
        .mesh()
        .unwrap();
    let pred = read_obj(std::path::Path::new(&args[2]))
        .unwrap()
        .mesh()
        .unwrap();
    let mu: f64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let density: f64 = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(1.0);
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
