//! Robustness sweep of the quasistatic layer: the forward pass (default parameters) on many
//! smooth random distortions of the inflated `paper` shirt (seeds 1..=N, strain amplitudes
//! 0.15 and 0.3, wavelength 0.6), at μ = 1, 0.1 and 0.01; one line per case and the totals.
//!
//! ```text
//! cargo run --release -p coerce-physics --example qs_sweep -- [N]
//! ```
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_physics::bench::smooth_displacement;
use coerce_physics::{Mu, QuasistaticLayer, QuasistaticParams};
use std::time::Instant;

fn main() {
    let n_seeds: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(4);
    let g = tshirt(TShirtPreset::Paper).unwrap();
    let topo = g.topology().unwrap();
    let rest = g.rest_state(&topo).unwrap();
    let masses = rest.masses(&topo, &g.faces, 0.15);
    let layer = QuasistaticLayer::new(&topo, &rest, &masses, QuasistaticParams::default()).unwrap();
    let base = g.pillow_positions(0.1);
    for mu in [1.0, 0.1, 0.01] {
        let (mut its, mut failed, mut seconds, mut cases) = (0, 0, 0.0, 0);
        for seed in 1..=n_seeds {
            for amp in [0.15, 0.3] {
                cases += 1;
                let rh = smooth_displacement(&base, 0.6, amp, seed);
                let t0 = Instant::now();
                match layer.forward(&rh, &Mu::Global(mu)) {
                    Ok(sol) => {
                        let dt = t0.elapsed().as_secs_f64();
                        seconds += dt;
                        its += sol.stats.newton_iterations;
                        println!(
                            "μ {mu} seed {seed} amplitude {amp}: {} Newton iterations, {} \
                             factorizations, {} CG iterations, {:.0} ms",
                            sol.stats.newton_iterations,
                            sol.stats.factorizations,
                            sol.stats.cg_iterations,
                            dt * 1e3
                        );
                    }
                    Err(e) => {
                        failed += 1;
                        println!("μ {mu} seed {seed} amplitude {amp}: failed: {e}");
                    }
                }
            }
        }
        println!(
            "μ {mu}: {cases} cases, {failed} failed, {its} Newton iterations, {:.0} ms",
            seconds * 1e3
        );
    }
}
