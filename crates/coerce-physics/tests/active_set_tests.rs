//! Tests of the active-set Newton method (the first stage of the inextensibility layer's
//! forward pass) and of the hard families of inputs of `coerce bench inextensible`: strong
//! stretches with half or more of the edges active (family 3) and a uniform stretch plus a
//! wave with nearly every edge active (family 4). Each against Clarabel, the KKT conditions
//! of Eq. 2 and central differences of the forward pass.
mod common;
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_physics::bench::uniform_stretch;
use coerce_physics::inextensible::reference::ConicForm;
use coerce_physics::{
    InextensibilityLayer, InextensibleParams, InextensibleSolution, SolverStatus,
};
use common::*;

/// A grid sheet of `nx × (nx − 1)` vertices 0.55 m wide and its layer (density 0.15).
fn sheet(nx: usize, params: InextensibleParams) -> (Vec<f64>, InextensibilityLayer) {
    let (x, f) = grid(nx, nx - 1, 0.55 / (nx - 1) as f64);
    let layer = InextensibilityLayer::from_rest_mesh(&x, &f, 0.15, params).unwrap();
    (x, layer)
}

/// A 20 × 19 sheet (every edge, no working set) with the default layer and one with `change`.
fn sheet_and_changed(
    change: impl Fn(&mut InextensibleParams),
) -> (Vec<f64>, InextensibilityLayer, InextensibilityLayer) {
    sheets(
        20,
        InextensibleParams::default().with_working_set(false),
        change,
    )
}

/// An `nx × (nx − 1)` sheet with the layer of `p` and one of `p` with `change`.
fn sheets(
    nx: usize,
    p: InextensibleParams,
    change: impl Fn(&mut InextensibleParams),
) -> (Vec<f64>, InextensibilityLayer, InextensibilityLayer) {
    let mut changed = p.clone();
    change(&mut changed);
    let (x, layer) = sheet(nx, p);
    let (_, other) = sheet(nx, changed);
    (x, layer, other)
}

/// The coarse shirt pressed flat and its layer (density 0.15).
fn coarse_shirt(params: InextensibleParams) -> (Vec<f64>, InextensibilityLayer) {
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let topo = g.topology().unwrap();
    let rest = g.rest_state(&topo).unwrap();
    let m = rest.masses(&topo, &g.faces, 0.15);
    let layer = InextensibilityLayer::new(&topo, &rest, &m, params).unwrap();
    (g.pressed_flat_positions(), layer)
}

/// A committed network output on the MakeHuman body (docs/bench_inputs, the benchmark's
/// network family) and a maker of layers on its rest mesh (density 0.15).
fn network_output(
    name: &str,
) -> (
    Vec<f64>,
    impl Fn(InextensibleParams) -> InextensibilityLayer,
) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/bench_inputs");
    let rest = coerce_mesh::obj::read_obj(dir.join("paper_mh_rest.obj"))
        .unwrap()
        .mesh()
        .unwrap();
    let rh = coerce_mesh::obj::read_obj(dir.join(name))
        .unwrap()
        .positions;
    let layer = move |p: InextensibleParams| {
        InextensibilityLayer::from_rest_mesh(&rest.positions, &rest.faces, 0.15, p).unwrap()
    };
    (rh, layer)
}

/// Clarabel's optimum, the KKT conditions and a JVP against central differences, printed and
/// bounded: objective within 1e-8 of Clarabel's, violation ≤ 1e-12, stationarity ≤ 1e-9,
/// the derivative within `jvp_bound` of the differences.
fn check_accuracy(
    layer: &InextensibilityLayer,
    rh: &[f64],
    sol: &InextensibleSolution,
    jvp_bound: f64,
) {
    let c = layer.solve_clarabel(rh, ConicForm::Quadratic).unwrap();
    let rel = (sol.stats.objective - c.objective) / c.objective;
    let stat = stationarity(layer, rh, sol);
    let (_, _, jerr) = jvp_against_differences(layer, rh, sol, 17);
    println!(
        "{:?}: {} active of {}, objective {rel:.1e} off Clarabel's, violation {:.1e}, \
         stationarity {stat:.1e}, JVP {jerr:.1e} off central differences",
        sol.stats.status,
        sol.stats.active_constraints,
        layer.edges().len(),
        sol.stats.max_violation
    );
    assert!(rel.abs() <= 1e-8, "objective {rel:e} off Clarabel's");
    assert!(sol.stats.max_violation <= 1e-12, "{:?}", sol.stats);
    assert!(stat <= 1e-9, "stationarity {stat:e}");
    assert!(jerr <= jvp_bound, "JVP {jerr:e} off central differences");
}

/// The JVP along a random direction (`seed`) and its relative distance to central
/// differences of the forward pass at a step of 1e-7 of `max |r̂|`: `(v, J v, error)`.
fn jvp_against_differences(
    layer: &InextensibilityLayer,
    rh: &[f64],
    sol: &InextensibleSolution,
    seed: u64,
) -> (Vec<f64>, Vec<f64>, f64) {
    let v = random_vec(rh.len(), seed);
    let jv = sol.jvp(&v).unwrap();
    let h = 1e-7 * max_abs(rh);
    let at = |t: f64| {
        let r: Vec<f64> = rh.iter().zip(&v).map(|(a, b)| a + t * h * b).collect();
        layer.forward(&r).unwrap().r_star
    };
    let (p, m) = (at(1.0), at(-1.0));
    let fd: Vec<f64> = p.iter().zip(&m).map(|(a, b)| (a - b) / (2.0 * h)).collect();
    let err = max_abs_diff(&jv, &fd) / max_abs(&fd);
    (v, jv, err)
}

/// `‖k ⊙ (r* − r̂) + Σ λ_e n_e‖∞ / (1 + ‖k ⊙ (r* − r̂)‖∞)` from the public outputs.
fn stationarity(layer: &InextensibilityLayer, rh: &[f64], sol: &InextensibleSolution) -> f64 {
    let k = layer.stiffnesses();
    let r = &sol.r_star;
    let mut g: Vec<f64> = (0..r.len()).map(|i| k[i / 3] * (r[i] - rh[i])).collect();
    let pmax = max_abs(&g);
    for (&[i, j], &lam) in layer.edges().iter().zip(&sol.multipliers()) {
        let d: Vec<f64> = (0..3).map(|a| r[3 * i + a] - r[3 * j + a]).collect();
        let l = d.iter().map(|v| v * v).sum::<f64>().sqrt();
        for a in 0..3 {
            g[3 * i + a] += lam * d[a] / l;
            g[3 * j + a] -= lam * d[a] / l;
        }
    }
    max_abs(&g) / (1.0 + pmax)
}

#[test]
fn a_smooth_stretch_is_solved_by_the_active_set_newton_method_without_interior_point() {
    let (x, layer) = coarse_shirt(InextensibleParams::default());
    let rh = smooth_displacement(&x, 0.6, 0.25, 3);
    let sol = layer.forward(&rh).unwrap();
    println!("{:?}", sol.stats);
    assert_eq!(sol.stats.status, SolverStatus::Polished);
    assert_eq!(sol.stats.iterations, 0, "no interior-point iteration");
    assert!(sol.stats.active_set_iterations >= 1);
    check_accuracy(&layer, &rh, &sol, 1e-5);
    // the interior point on the same input: the same solution
    let (_, ipm) = coarse_shirt(InextensibleParams::default().with_active_set(false));
    let other = ipm.forward(&rh).unwrap();
    assert!(other.stats.iterations > 0);
    let dx = max_abs_diff(&sol.r_star, &other.r_star);
    println!("|Δr*| against the interior point {dx:.1e}");
    assert!(dx <= 1e-10 * max_abs(&rh), "{dx:e}");
    let g = random_vec(rh.len(), 3);
    let (a, b) = (sol.vjp(&g).unwrap(), other.vjp(&g).unwrap());
    assert!(max_abs_diff(&a, &b) <= 1e-7 * max_abs(&a));
}

#[test]
fn a_strong_stretch_with_half_the_edges_active_matches_clarabel_and_differences() {
    let (x, layer) = sheet(16, InextensibleParams::default());
    let rh = smooth_displacement(&x, 0.55, 0.6, 5);
    let sol = layer.forward(&rh).unwrap();
    let frac = sol.stats.active_constraints as f64 / layer.edges().len() as f64;
    println!("{:?}", sol.stats);
    assert!(
        frac >= 0.3,
        "a strong stretch: {frac:.2} of the edges active"
    );
    assert!(sol.stats.status.is_converged());
    check_accuracy(&layer, &rh, &sol, 1e-5);
}

#[test]
fn a_uniform_stretch_with_nearly_every_edge_active_matches_clarabel_and_differences() {
    let (x, layer) = sheet(12, InextensibleParams::default());
    let rh = uniform_stretch(&x, 1.15, 0.05, 0.55, 7);
    let sol = layer.forward(&rh).unwrap();
    let frac = sol.stats.active_constraints as f64 / layer.edges().len() as f64;
    println!("{:?}", sol.stats);
    assert!(
        frac >= 0.6,
        "a uniform stretch: {frac:.2} of the edges active"
    );
    assert!(sol.stats.status.is_converged());
    check_accuracy(&layer, &rh, &sol, 1e-5);
}

#[test]
fn the_active_set_newton_method_gives_up_to_the_interior_point_without_changing_the_answer() {
    // too few steps to certify anything: the interior point answers, started from the dual
    // ascent's guess, with the answer of the interior point's cold start
    // (on every edge: the working set's interior point starts cold)
    let mut p = InextensibleParams::default().with_working_set(false);
    p.active_set.max_iterations = 1;
    p.active_set.correcting_steps = 1;
    let (x, layer) = sheet(14, p.clone());
    let (_, ipm) = sheet(14, p.with_active_set(false));
    let rh = smooth_displacement(&x, 0.55, 0.4, 2);
    let (a, b) = (layer.forward(&rh).unwrap(), ipm.forward(&rh).unwrap());
    println!("{:?}\n{:?}", a.stats, b.stats);
    assert_eq!(a.stats.active_set_iterations, 1);
    assert!(a.stats.iterations > 0);
    let dx = max_abs_diff(&a.r_star, &b.r_star);
    println!(
        "|Δr*| {dx:.1e}; interior-point iterations warm {} cold {}",
        a.stats.iterations, b.stats.iterations
    );
    assert!(dx <= 1e-10 * max_abs(&rh), "{dx:e}");
    assert!((a.stats.objective - b.stats.objective).abs() <= 1e-10 * b.stats.objective);
}

#[test]
fn an_answer_without_polish_has_the_interior_points_derivative_from_its_last_factorization() {
    // a uniform stretch on a 20 × 19 sheet, every edge: the polish fails on its degenerate
    // active set, and the backward pass solves with the factorization of the interior
    // point's last step instead of factoring M at the answer
    let (x, layer) = sheet(20, InextensibleParams::default().with_working_set(false));
    let rh = uniform_stretch(&x, 1.15, 0.05, 0.55, 7);
    let sol = layer.forward(&rh).unwrap();
    println!("{:?}", sol.stats);
    assert_eq!(sol.stats.status, SolverStatus::InteriorPointOnly);
    let c = layer.solve_clarabel(&rh, ConicForm::Quadratic).unwrap();
    let rel = (sol.stats.objective - c.objective) / c.objective;
    assert!(rel.abs() <= 1e-8, "objective {rel:e} off Clarabel's");
    // the derivative against central differences, as good as the interior point's at the
    // answer: 2.7e-2 here (2.3e-2 at the tightest tolerance, 2.1e-2 there with M factored at
    // the answer; at a degenerate active set the projection is barely differentiable)
    let (v, jv, jerr) = jvp_against_differences(&layer, &rh, &sol, 5);
    // and the VJP is its adjoint: gᵀ (J v) = (Jᵀ g)ᵀ v
    let g = random_vec(rh.len(), 6);
    let jtg = sol.vjp(&g).unwrap();
    let lhs: f64 = g.iter().zip(&jv).map(|(a, b)| a * b).sum();
    let rhs: f64 = jtg.iter().zip(&v).map(|(a, b)| a * b).sum();
    println!(
        "JVP {jerr:.1e} off central differences; adjoint identity {:.1e}",
        (lhs - rhs).abs() / lhs.abs()
    );
    assert!(jerr <= 5e-2, "JVP {jerr:e} off central differences");
    assert!((lhs - rhs).abs() <= 1e-9 * lhs.abs(), "{lhs} vs {rhs}");
}

#[test]
fn an_answer_without_polish_stops_once_its_gap_bounds_the_objective_to_the_answer_gap() {
    // the uniform stretch of the 20 × 19 sheet: no polish certifies its degenerate set. With
    // the default answer gap (1e-9) the interior point stops where sᵀz / f(x) ≤ 1e-9; with
    // none (0) it runs to its tightest tolerance. Both are feasible, the looser one's
    // objective is within its bound of the tighter one's, and it needs fewer iterations.
    // (The set by the dual-over-margin ratio: at the tightest tolerance the indicators' set
    // certifies this sheet.)
    let mut base = InextensibleParams::default().with_working_set(false);
    base.polish.by_indicators = false;
    let (x, layer) = sheet(20, base.clone());
    let mut tight = base;
    tight.ipm.answer_gap = 0.0;
    let (_, tight) = sheet(20, tight);
    let rh = uniform_stretch(&x, 1.15, 0.05, 0.55, 7);
    let (a, b) = (layer.forward(&rh).unwrap(), tight.forward(&rh).unwrap());
    println!("{:?}\n{:?}", a.stats, b.stats);
    assert_eq!(a.stats.status, SolverStatus::InteriorPointOnly);
    assert_eq!(b.stats.status, SolverStatus::InteriorPointOnly);
    assert!(a.stats.iterations < b.stats.iterations, "{:?}", a.stats);
    assert!(a.stats.max_violation <= 1e-12 && b.stats.max_violation <= 1e-12);
    let rel = (a.stats.objective - b.stats.objective) / b.stats.objective;
    println!("objective {rel:.2e} above the tightest interior point's");
    assert!((-1e-12..=1e-9).contains(&rel), "{rel:e}");
    assert!(a.stats.dual_residual <= 1e-9, "{:?}", a.stats);
}

#[test]
fn a_network_output_whose_set_settles_after_five_steps_is_certified_without_interior_point() {
    // A trained network's output on the MakeHuman body (docs/bench_inputs, the benchmark's
    // baseline pose 15): after the five correcting steps the KKT residual is 3e-3 and falls
    // tenfold a step, so the correcting steps go on and the method certifies it. With only the
    // five it gives up, and the interior point and its polish find the same projection.
    let (rh, layer) = network_output("paper_mh_baseline_pose15.obj");
    let newton = layer(InextensibleParams::default());
    let sol = newton.forward(&rh).unwrap();
    let mut five = InextensibleParams::default();
    five.active_set.more_correcting_steps = 0;
    let five = layer(five);
    let ipm = five.forward(&rh).unwrap();
    println!("{:?}\n{:?}", sol.stats, ipm.stats);
    assert_eq!(sol.stats.status, SolverStatus::Polished);
    assert_eq!(sol.stats.iterations, 0, "no interior-point iteration");
    assert!(sol.stats.active_set_iterations > 5);
    assert!(ipm.stats.iterations > 0, "with five steps it gives up");
    assert_eq!(ipm.stats.status, SolverStatus::Polished);
    let dx = max_abs_diff(&sol.r_star, &ipm.r_star);
    let stat = stationarity(&newton, &rh, &sol);
    println!("|Δr*| {dx:.1e}, stationarity {stat:.1e}");
    assert!(dx <= 1e-9 * max_abs(&rh), "{dx:e}");
    assert!(sol.stats.max_violation <= 1e-12, "{:?}", sol.stats);
    assert!(stat <= 1e-9, "stationarity {stat:e}");
}

#[test]
fn a_residual_far_above_any_certified_path_gives_up_at_once_with_the_same_answer() {
    // a uniform stretch on a 20 × 19 sheet (tried although every edge starts near its
    // bound): the Newton residual passes abandon_above within a few steps, and giving up then
    // leaves the interior point the same start, so the same answer bit for bit, for fewer
    // steps
    let mut always = InextensibleParams::default().with_working_set(false);
    always.active_set.full_pattern_fraction = 1.0;
    let (x, layer, patient) = sheets(20, always, |p| p.active_set.abandon_above = 1e300);
    let rh = uniform_stretch(&x, 1.15, 0.05, 0.55, 7);
    let (a, b) = same_answer_in_fewer_steps(&layer, &patient, &rh);
    assert!(a < b);
}

#[test]
fn where_most_edges_start_near_their_bound_the_interior_point_starts_at_once_with_the_same_answer()
{
    // the same uniform stretch: after the sweeps nearly every edge is near its bound, so the
    // method is not tried, and the interior point's start and answer are those it has after
    // the method gives up
    let (x, layer, tried) = sheet_and_changed(|p| p.active_set.full_pattern_fraction = 1.0);
    let rh = uniform_stretch(&x, 1.15, 0.05, 0.55, 7);
    let (a, b) = same_answer_in_fewer_steps(&layer, &tried, &rh);
    assert_eq!(a, 0);
    assert!(b > 0);
}

/// Both layers project `rh` to the same answer, bit for bit, after the same interior-point
/// iterations; their active-set Newton steps.
fn same_answer_in_fewer_steps(
    layer: &InextensibilityLayer,
    other: &InextensibilityLayer,
    rh: &[f64],
) -> (usize, usize) {
    let (a, b) = (layer.forward(rh).unwrap(), other.forward(rh).unwrap());
    println!(
        "active-set steps {} (other {}), interior-point iterations {} ({})",
        a.stats.active_set_iterations,
        b.stats.active_set_iterations,
        a.stats.iterations,
        b.stats.iterations
    );
    assert_eq!(a.stats.iterations, b.stats.iterations);
    assert_eq!(a.r_star, b.r_star);
    (a.stats.active_set_iterations, b.stats.active_set_iterations)
}

/// Both layers polish `rh` to the same projection, `layer` with fewer factorizations on the
/// active pattern, and its answer passes Clarabel, the KKT conditions and differences.
fn polished_alike_for_fewer_factorizations(
    layer: &InextensibilityLayer,
    other: &InextensibilityLayer,
    rh: &[f64],
) {
    let (a, b) = (layer.forward(rh).unwrap(), other.forward(rh).unwrap());
    println!(
        "polish factorizations: {} against {}",
        a.stats.polish_factorizations, b.stats.polish_factorizations
    );
    assert_eq!(a.stats.status, SolverStatus::Polished);
    assert_eq!(b.stats.status, SolverStatus::Polished);
    assert!(a.stats.polish_factorizations < b.stats.polish_factorizations);
    let dx = max_abs_diff(&a.r_star, &b.r_star);
    println!("|Δr*| {dx:.1e}");
    assert!(dx <= 1e-10 * max_abs(rh), "{dx:e}");
    check_accuracy(layer, rh, &a, 1e-5);
}

#[test]
fn a_later_polish_attempt_by_newton_steps_finds_the_same_projection_for_fewer_factorizations() {
    // a 20 × 19 sheet stretched by up to 60 % (every edge, no working set): the first polish
    // converges with negative multipliers on dependent edges, and the attempts on the adjusted
    // sets start from its point; Newton steps there instead of the augmented Lagrangian (the
    // first set by the dual-over-margin ratio: the indicators' set certifies at once)
    let mut base = InextensibleParams::default().with_working_set(false);
    base.polish.by_indicators = false;
    let (x, layer, al) = sheets(20, base, |p| p.polish.newton_retry_steps = 0);
    let rh = smooth_displacement(&x, 0.55, 0.6, 5);
    polished_alike_for_fewer_factorizations(&layer, &al, &rh);
}

#[test]
fn where_the_newton_method_gives_up_the_working_set_starts_from_the_dual_ascent() {
    // A MakeHuman network output (docs/bench_inputs, baseline pose 11) on which the active-set
    // Newton method gives up: the interior point on the working set starts from the dual
    // ascent's point and multipliers restricted to the set, in fewer iterations than its cold
    // start (the solver without the Newton method), to the same projection.
    let (rh, layer) = network_output("paper_mh_baseline_pose11.obj");
    let (with_newton, without) = (
        layer(InextensibleParams::default()),
        layer(InextensibleParams::default().with_active_set(false)),
    );
    let (warm, cold) = (
        with_newton.forward(&rh).unwrap(),
        without.forward(&rh).unwrap(),
    );
    println!(
        "interior-point iterations: warm {} (working set {} edges), cold {} ({})",
        warm.stats.iterations,
        warm.stats.working_set_edges,
        cold.stats.iterations,
        cold.stats.working_set_edges
    );
    assert!(warm.stats.active_set_iterations > 0 && warm.stats.iterations > 0);
    assert!(warm.stats.working_set_edges > 0, "solved on a working set");
    assert!(warm.stats.iterations < cold.stats.iterations);
    assert_eq!(warm.stats.status, SolverStatus::Polished);
    let dx = max_abs_diff(&warm.r_star, &cold.r_star);
    println!("|Δr*| {dx:.1e}");
    assert!(dx <= 1e-9 * max_abs(&rh), "{dx:e}");
}

#[test]
fn a_polish_converging_linearly_at_the_largest_penalty_finishes_by_newton_steps() {
    // a 24 × 23 sheet under a uniform stretch plus a wave: the first polish's augmented
    // Lagrangian reaches the largest penalty and then shrinks |c| about tenfold a round;
    // Newton steps from there certify the same projection for fewer factorizations (the
    // rounds run only without Newton steps first, which certify this sheet before them)
    let mut default = InextensibleParams::default();
    default.polish.newton_first = false;
    let (x, layer, rounds) = sheets(24, default, |p| p.polish.newton_finish_below = 0.0);
    let rh = uniform_stretch(&x, 1.15, 0.05, 0.55, 3);
    polished_alike_for_fewer_factorizations(&layer, &rounds, &rh);
}

#[test]
fn where_most_edges_start_near_their_bound_no_working_set_is_tried() {
    // a strong stretch of a 20 × 19 sheet: after the sweeps most edges are near their bound,
    // so neither the active-set Newton method nor a working set (which would be as large) is
    // tried: the interior point on every edge, the answer of the layer without working set
    let (x, layer, every_edge) = sheets(20, InextensibleParams::default(), |p| {
        p.working_set.enabled = false
    });
    let rh = smooth_displacement(&x, 0.55, 0.8, 5);
    let (a, b) = same_answer_in_fewer_steps(&layer, &every_edge, &rh);
    assert_eq!((a, b), (0, 0), "the active-set Newton method is not tried");
    let sol = layer.forward(&rh).unwrap();
    assert_eq!(sol.stats.working_set_edges, layer.edges().len());
    assert!(sol.stats.iterations > 0);
}

#[test]
fn the_polish_on_the_indicators_set_certifies_the_same_projection_for_fewer_factorizations() {
    // a 20 × 19 sheet stretched by up to 70 %: the interior point's last step tells the
    // active edges apart better than its dual-over-margin ratio, so the polish certifies in
    // fewer factorizations, with the projection of the ratio's set (and Clarabel's, the KKT
    // conditions and differences)
    let (x, layer, ratio) = sheets(20, InextensibleParams::default(), |p| {
        p.polish.by_indicators = false
    });
    let rh = smooth_displacement(&x, 0.55, 0.7, 5);
    polished_alike_for_fewer_factorizations(&layer, &ratio, &rh);
}
