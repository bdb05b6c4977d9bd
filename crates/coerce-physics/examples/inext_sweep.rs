//! Robustness sweep of the inextensibility layer: the forward pass on many smooth random
//! displacements (seeds 1..=N, amplitudes 0.2 and 0.3 of the size, wavelength 0.55) of the
//! `paper` shirt (`shirt`), the coarse shirt (`coarse`) or a grid sheet (`grid` 55 × 53,
//! `grid25` 25 × 23, `grid110` 110 × 108), one line per case and the totals: interior-point
//! plus polish factorizations, working-set rounds, how many cases were polished, time.
//!
//! ```text
//! cargo run --release -p coerce-physics --example inext_sweep -- shirt [N [FIRST]]
//! ```
//!
//! `AMPS=0.2,0.3,0.4` sets the amplitudes. The counts are deterministic, so the sweep also
//! compares builds on a busy machine. `CLARABEL=1` also solves every case with Clarabel (the
//! tests' reference, 1–2 s a case) and prints our objective relative to its, and the extremes.
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_mesh::{RestState, Topology};
use coerce_physics::bench::{grid_sheet, smooth_displacement};
use coerce_physics::inextensible::reference::ConicForm;
use coerce_physics::{InextensibilityLayer, InextensibleParams};
use std::time::Instant;

fn main() {
    let which = std::env::args().nth(1).unwrap_or_else(|| "shirt".into());
    let n_seeds: u64 = std::env::args()
        .nth(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(8);
    // an optional third argument: the first seed (to rerun one case, e.g. `shirt 5 5`)
    let first_seed: u64 = std::env::args()
        .nth(3)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    let amps: Vec<f64> = std::env::var("AMPS")
        .ok()
        .map(|s| s.split(',').filter_map(|a| a.parse().ok()).collect())
        .unwrap_or_else(|| vec![0.2, 0.3]);
    let (layer, base) = match which.as_str() {
        "shirt" | "coarse" => {
            let preset = if which == "coarse" {
                TShirtPreset::Coarse
            } else {
                TShirtPreset::Paper
            };
            let g = tshirt(preset).unwrap();
            let topo = g.topology().unwrap();
            let rest = g.rest_state(&topo).unwrap();
            let masses = rest.masses(&topo, &g.faces, 0.15);
            let layer =
                InextensibilityLayer::new(&topo, &rest, &masses, InextensibleParams::default())
                    .unwrap();
            (layer, g.pressed_flat_positions())
        }
        _ => {
            let nx = match which.as_str() {
                "grid25" => 25,
                "grid110" => 110,
                _ => 55,
            };
            let (x, f) = grid_sheet(nx, nx - 2, 0.55 / (nx - 1) as f64);
            let topo = Topology::new(x.len() / 3, &f).unwrap();
            let rest = RestState::from_positions(&topo, &f, &x).unwrap();
            let masses = rest.masses(&topo, &f, 0.15);
            let layer =
                InextensibilityLayer::new(&topo, &rest, &masses, InextensibleParams::default())
                    .unwrap();
            (layer, x)
        }
    };
    let (mut factorizations, mut rounds, mut polished, mut seconds) = (0, 0, 0, 0.0);
    let mut cases = 0;
    let clarabel = std::env::var_os("CLARABEL").is_some();
    let (mut dmin, mut dmax) = (f64::INFINITY, f64::NEG_INFINITY);
    for seed in first_seed..=n_seeds {
        for &amp in &amps {
            let rh = smooth_displacement(&base, 0.55, amp, seed);
            let t0 = Instant::now();
            let sol = layer.forward(&rh).unwrap();
            let dt = t0.elapsed().as_secs_f64();
            cases += 1;
            let s = &sol.stats;
            seconds += dt;
            factorizations += s.factorizations + s.polish_factorizations;
            rounds += s.working_set_rounds;
            polished += s.polished as usize;
            println!(
                "seed {seed} amplitude {amp}: polished {}, {} + {} factorizations, {} rounds on {} \
                 edges, objective {:.12e}, max violation {:.1e}, {:.0} ms",
                s.polished,
                s.factorizations,
                s.polish_factorizations,
                s.working_set_rounds,
                s.working_set_edges,
                s.objective,
                s.max_violation,
                dt * 1e3
            );
            if clarabel && !sol.is_identity() {
                let c = layer.solve_clarabel(&rh, ConicForm::Quadratic).unwrap();
                let theirs = layer.objective(&c.r_star, &rh);
                let d = (s.objective - theirs) / theirs;
                (dmin, dmax) = (dmin.min(d), dmax.max(d));
                println!("    objective minus Clarabel's, relative: {d:.2e}");
            }
        }
    }
    if clarabel {
        println!("objective minus Clarabel's, relative: from {dmin:.2e} to {dmax:.2e}");
    }
    println!(
        "{which}: {factorizations} factorizations, {rounds} rounds, {polished} of {cases} polished, {:.0} ms",
        seconds * 1e3
    );
}
