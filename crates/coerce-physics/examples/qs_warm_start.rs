//! Would warm starts help the quasistatic prior in training? Solves a prediction, perturbs it
//! as one training step would (a smooth displacement of a fraction of a millimetre), and
//! solves the perturbed prediction from scratch and from the previous solution:
//! `cargo run --release -p coerce-physics --example qs_warm_start REST.obj PRED.obj [mu]
//! [density]`.
use coerce_mesh::obj::read_obj;
use coerce_physics::bench::smooth_displacement;
use coerce_physics::{Mu, QuasistaticLayer, QuasistaticParams};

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
    let mu = Mu::Global(args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1.0));
    let density: f64 = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(0.15);
    let l = QuasistaticLayer::from_rest_mesh(
        &rest.positions,
        &rest.faces,
        density,
        QuasistaticParams::default(),
    )
    .unwrap();
    let r0 = pred.positions.clone();
    let s0 = l.forward(&r0, &mu).unwrap();
    println!(
        "cold solve of r̂: {} Newton iterations",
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
    }
}
