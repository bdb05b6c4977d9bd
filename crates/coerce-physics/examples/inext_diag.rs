//! Diagnosis of one case of the robustness sweep (`inext_sweep`): our forward pass against a
//! tight Clarabel solve of the same `paper` shirt instance, edge by edge.
//!
//! ```text
//! cargo run --release -p coerce-physics --example inext_diag -- SEED AMPLITUDE [grid]
//! ```
//!
//! With `grid`, the 55 × 53 grid sheet of the sweep instead of the shirt.
//!
//! Prints both objectives, the largest position difference, the edges within 1e-4 of their
//! bound sorted by their multiplier (ours, relative to the largest) with their relative slack
//! in both solutions, and a histogram of the multipliers. `NOWS=1` solves on every edge instead
//! of a working set; `EDGES=3153,7241` prints those edges too.
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_mesh::{RestState, Topology};
use coerce_physics::bench::{grid_sheet, smooth_displacement};
use coerce_physics::inextensible::reference::ConicForm;
use coerce_physics::{InextensibilityLayer, InextensibleParams};

fn main() {
    let arg = |k: usize| {
        std::env::args()
            .nth(k)
            .expect("usage: inext_diag SEED AMPLITUDE")
    };
    let seed: u64 = arg(1).parse().expect("a seed");
    let amp: f64 = arg(2).parse().expect("an amplitude");
    let (topo, rest, masses, base) = if std::env::args().nth(3).as_deref() == Some("grid") {
        let (x, f) = grid_sheet(55, 53, 0.55 / 54.0);
        let topo = Topology::new(x.len() / 3, &f).unwrap();
        let rest = RestState::from_positions(&topo, &f, &x).unwrap();
        let masses = rest.masses(&topo, &f, 0.15);
        (topo, rest, masses, x)
    } else {
        let g = tshirt(TShirtPreset::Paper).unwrap();
        let topo = g.topology().unwrap();
        let rest = g.rest_state(&topo).unwrap();
        let masses = rest.masses(&topo, &g.faces, 0.15);
        (topo, rest, masses, g.pressed_flat_positions())
    };
    let params = InextensibleParams {
        working_set: std::env::var_os("NOWS").is_none(),
        ..Default::default()
    };
    let layer = InextensibilityLayer::new(&topo, &rest, &masses, params).unwrap();
    let rh = smooth_displacement(&base, 0.55, amp, seed);
    let sol = layer.forward(&rh).unwrap();
    let rf = layer.solve_clarabel(&rh, ConicForm::Quadratic).unwrap();
    println!(
        "ours: objective {:.15e}, polished {}; Clarabel: objective {:.15e}, {} iterations",
        sol.stats.objective,
        sol.stats.polished,
        layer.objective(&rf.r_star, &rh),
        rf.iterations
    );
    let lam = sol.multipliers();
    let lmax = layer.edge_bounds();
    let slack = |x: &[f64], e: usize| {
        let [i, j] = layer.edges()[e];
        let d: f64 = (0..3).map(|a| (x[3 * i + a] - x[3 * j + a]).powi(2)).sum();
        d.sqrt() / lmax[e] - 1.0
    };
    let lam_max = lam.iter().cloned().fold(0.0, f64::max);
    let mut rows: Vec<(usize, f64, f64, f64)> = (0..lmax.len())
        .map(|e| {
            (
                e,
                lam[e] / lam_max,
                slack(&sol.r_star, e),
                slack(&rf.r_star, e),
            )
        })
        .filter(|r| r.2 > -1e-4)
        .collect();
    rows.sort_by(|a, b| a.1.total_cmp(&b.1));
    let dx = sol
        .r_star
        .iter()
        .zip(&rf.r_star)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let moved = sol
        .r_star
        .iter()
        .zip(&rh)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    println!(
        "max |ours − Clarabel| {dx:.2e} (max |r* − r̂| {moved:.2e}); {} edges within 1e-4 of \
         their bound",
        rows.len()
    );
    let print = |(e, l, s, c): (usize, f64, f64, f64)| {
        println!("edge {e:5}: λ/λmax {l:.3e}, slack ours {s:.3e}, Clarabel {c:.3e}")
    };
    rows.iter().take(25).copied().for_each(print);
    if let Ok(list) = std::env::var("EDGES") {
        for e in list
            .split(',')
            .filter_map(|t| t.trim().parse::<usize>().ok())
        {
            print((
                e,
                lam[e] / lam_max,
                slack(&sol.r_star, e),
                slack(&rf.r_star, e),
            ));
        }
    }
    let count = |lo: f64, hi: f64| rows.iter().filter(|r| r.1 >= lo && r.1 < hi).count();
    println!(
        "λ/λmax in [0, 1e-6): {}, [1e-6, 1e-4): {}, [1e-4, 1e-2): {}, ≥ 1e-2: {}",
        count(0.0, 1e-6),
        count(1e-6, 1e-4),
        count(1e-4, 1e-2),
        count(1e-2, 10.0)
    );
}
