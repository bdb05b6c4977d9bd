//! Tests of the inextensibility layer (Sections 3–4): optimality (Eq. 2), agreement of our
//! interior-point method with Clarabel in both conic forms (Eq. 1 and Eq. 3–4), exact
//! derivatives against central finite differences, the degenerate active set of Fig. 11,
//! invariances and bad input.
mod common;
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_mesh::{RestState, Topology};
use coerce_physics::inextensible::reference::ConicForm;
use coerce_physics::{InextensibilityLayer, InextensibleParams, PhysicsError, SolverStatus};
use common::*;

fn layer_for(x: &[f64], f: &[[usize; 3]]) -> InextensibilityLayer {
    InextensibilityLayer::from_rest_mesh(x, f, 1.0, InextensibleParams::default()).unwrap()
}

/// The layer of a rest mesh (density 0.15) with `params`, solved on every edge, and with the
/// working set.
fn every_edge_and_working_set(
    x: &[f64],
    f: &[[usize; 3]],
    params: InextensibleParams,
) -> (InextensibilityLayer, InextensibilityLayer) {
    let layer = |working_set| {
        let p = params.clone().with_working_set(working_set);
        InextensibilityLayer::from_rest_mesh(x, f, 0.15, p).unwrap()
    };
    (layer(false), layer(true))
}

fn shirt_case(seed: u64) -> (InextensibilityLayer, Vec<f64>) {
    shirt_case_with(seed, InextensibleParams::default())
}

/// The coarse shirt with a smooth 25 % displacement, the layer with `params`.
fn shirt_case_with(seed: u64, params: InextensibleParams) -> (InextensibilityLayer, Vec<f64>) {
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let topo = g.topology().unwrap();
    let rest = g.rest_state(&topo).unwrap();
    let m = rest.masses(&topo, &g.faces, 0.15);
    let layer = InextensibilityLayer::new(&topo, &rest, &m, params).unwrap();
    let x = g.pressed_flat_positions();
    (layer, smooth_displacement(&x, 0.6, 0.25, seed))
}

/// Checks Eq. 2 from the public outputs: feasibility, λ ≥ 0, complementary slackness and
/// stationarity k_i (r_i − r̂_i) + Σ λ_e n_e = 0. Returns the relative stationarity residual.
fn kkt_residual(layer: &InextensibilityLayer, rh: &[f64], r: &[f64], lam: &[f64]) -> f64 {
    let k = layer.stiffnesses();
    let bounds = layer.edge_bounds();
    let mut res: Vec<f64> = (0..rh.len()).map(|q| k[q / 3] * (r[q] - rh[q])).collect();
    let fmax = max_abs(&res);
    for (e, &[i, j]) in layer.edges().iter().enumerate() {
        let d: Vec<f64> = (0..3).map(|a| r[3 * i + a] - r[3 * j + a]).collect();
        let l = d.iter().map(|v| v * v).sum::<f64>().sqrt();
        assert!(
            l <= bounds[e] * (1.0 + 1e-9),
            "edge {e} violated: {} > {}",
            l,
            bounds[e]
        );
        assert!(lam[e] >= -1e-12 * fmax, "negative multiplier {}", lam[e]);
        if lam[e] > 1e-9 * fmax {
            assert!(
                l >= bounds[e] * (1.0 - 1e-9),
                "slack edge {e} carries force {}",
                lam[e]
            );
        }
        for a in 0..3 {
            res[3 * i + a] += lam[e] * d[a] / l;
            res[3 * j + a] -= lam[e] * d[a] / l;
        }
    }
    max_abs(&res) / fmax
}

#[test]
fn solution_satisfies_kkt_conditions() {
    let (layer, rh) = shirt_case(3);
    let sol = layer.forward(&rh).unwrap();
    let st = &sol.stats;
    println!("{st:?}");
    assert_eq!(st.status, SolverStatus::Polished);
    assert!(st.input_max_violation > 0.1);
    assert!(st.max_violation <= 1e-9, "violation {}", st.max_violation);
    assert!(st.active_constraints > 50);
    let r = kkt_residual(&layer, &rh, &sol.r_star, &sol.multipliers());
    println!("relative stationarity residual {r:.3e}");
    assert!(r < 1e-9);
}

/// Every polish round used to run its eight Newton steps although the gradient of the
/// augmented Lagrangian had stopped falling after two or three (it sits at a round-off floor
/// of about ρ·1e-15), and every late interior-point direction was refined twice although the
/// first solve was already at the mat-vec's round-off floor. Both cost a solve each: 60
/// solves for 12 factorizations on the bench grid, against 33 now, for the same solution.
#[test]
fn regression_polish_and_refinement_spent_solves_that_changed_nothing() {
    // the rounds of the augmented Lagrangian (Newton steps first certify this polish in two
    // factorizations and two solves, without a round)
    let mut params = InextensibleParams::default().with_active_set(false);
    params.polish.newton_first = false;
    let (layer, rh) = shirt_case_with(3, params);
    let st = layer.forward(&rh).unwrap().stats;
    println!(
        "{} iterations: {} factorizations, {} solves; {} polish rounds: {} factorizations, {} solves",
        st.iterations,
        st.factorizations,
        st.solves,
        st.polish_iterations,
        st.polish_factorizations,
        st.polish_solves
    );
    assert_eq!(st.status, SolverStatus::Polished);
    // one factorization and two direction solves per interior-point iteration, at most two
    // refinement solves per direction
    assert_eq!(st.factorizations, st.iterations, "{st:?}");
    assert!(st.solves >= 2 * st.iterations, "{st:?}");
    assert!(st.solves <= 2 * st.iterations + 4, "{st:?}");
    // a factorization per polish, at least a solve per round, at most four
    assert!(st.polish_factorizations >= 1, "{st:?}");
    assert!(st.polish_solves >= st.polish_iterations, "{st:?}");
    assert!(
        st.polish_solves <= 4 * st.polish_iterations,
        "{} solves for {} polish rounds",
        st.polish_solves,
        st.polish_iterations
    );
}

/// A mesh stretched by 30 %, where most edges end active (1624 of 2206 on the coarse shirt),
/// made the polish's multipliers converge at a rate of about 0.7 per round (nearly dependent
/// active constraints, Fig. 11 at scale). No polish converged within its 30 rounds, and the
/// solution came back unpolished from the interior-point method tightened to 1e-10 (22
/// factorizations of the mesh pattern). The penalty is now raised while the multipliers
/// converge slowly, and lowered again for the last rounds: 4 polishes (3 active-set
/// adjustments) of 8–9 rounds each.
#[test]
fn regression_polish_crept_on_a_mesh_stretched_so_far_that_most_edges_are_active() {
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let topo = g.topology().unwrap();
    let rest = g.rest_state(&topo).unwrap();
    let m = rest.masses(&topo, &g.faces, 1.0);
    let layer = InextensibilityLayer::new(&topo, &rest, &m, InextensibleParams::default()).unwrap();
    let mut rh = g.pillow_positions(0.1);
    for v in rh.chunks_exact_mut(3) {
        v[0] *= 1.15;
        v[1] *= 1.1;
    }
    let sol = layer.forward(&rh).unwrap();
    let st = &sol.stats;
    println!(
        "input stretch {:.3}, {} of {} edges active; {} polish rounds, {} factorizations, {} solves",
        st.input_max_violation,
        st.active_constraints,
        topo.edges.len(),
        st.polish_iterations,
        st.polish_factorizations,
        st.polish_solves
    );
    assert!(st.input_max_violation > 0.25);
    assert!(2 * st.active_constraints > topo.edges.len());
    assert_eq!(st.status, SolverStatus::Polished);
    assert!(st.max_violation <= 1e-9, "violation {}", st.max_violation);
    let r = kkt_residual(&layer, &rh, &sol.r_star, &sol.multipliers());
    println!("relative stationarity residual {r:.3e}");
    assert!(r < 1e-9);
    assert!(st.polish_iterations <= 40, "{st:?}");
    let c = layer.solve_clarabel(&rh, ConicForm::Quadratic).unwrap();
    let d = (st.objective - c.objective).abs() / st.objective;
    println!(
        "objective {:.10e}, Clarabel {:.10e}: {d:.2e}",
        st.objective, c.objective
    );
    assert!(d < 1e-7, "{d:.2e}");
}

#[test]
fn our_solver_agrees_with_clarabel_in_both_conic_forms() {
    for (name, (layer, rh)) in [
        ("grid", {
            let (x, f) = grid(14, 12, 0.02);
            let l = layer_for(&x, &f);
            (l, smooth_displacement(&x, 0.28, 0.3, 11))
        }),
        ("coarse shirt", shirt_case(5)),
    ] {
        let ours = layer.forward(&rh).unwrap();
        let quad = layer.solve_clarabel(&rh, ConicForm::Quadratic).unwrap();
        let epi = layer.solve_clarabel(&rh, ConicForm::Epigraph).unwrap();
        let o = ours.stats.objective;
        let dq = (o - quad.objective).abs() / o;
        let de = (o - epi.objective).abs() / o;
        let dx = max_abs_diff(&ours.r_star, &epi.r_star) / layer.edge_bounds()[0];
        println!(
            "{name}: ours {o:.12e} ({} it + {} polish), clarabel quadratic {:.12e} ({} it), epigraph {:.12e} ({} it); rel diff {dq:.2e} / {de:.2e}, max |Δr|/l {dx:.2e}",
            ours.stats.iterations, ours.stats.polish_iterations, quad.objective, quad.iterations, epi.objective, epi.iterations
        );
        assert!(dq < 1e-8 && de < 1e-8);
        // our optimum is never worse than the reference's (up to its feasibility tolerance)
        assert!(o <= epi.objective * (1.0 + 1e-9));
        assert!(dx < 1e-5);
    }
}

/// Central finite differences of E(r̂) = ½‖r*(r̂) − t‖² along random directions, against the
/// vector–Jacobian product; and of r* itself against the Jacobian–vector product.
fn check_gradients(layer: &InextensibilityLayer, rh: &[f64], seed: u64, label: &str) -> f64 {
    let n3 = rh.len();
    let sol = layer.forward(rh).unwrap();
    let target: Vec<f64> = sol
        .r_star
        .iter()
        .zip(random_vec(n3, seed))
        .map(|(r, n)| r + 0.01 * n)
        .collect();
    let energy = |r: &[f64]| -> f64 {
        0.5 * r
            .iter()
            .zip(&target)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
    };
    let g_star: Vec<f64> = sol.r_star.iter().zip(&target).map(|(a, b)| a - b).collect();
    let grad = sol.vjp(&g_star).unwrap();
    assert!(grad.iter().all(|v| v.is_finite()));
    let h = 1e-6 * layer.edge_bounds()[0];
    let mut worst: f64 = 0.0;
    for d in 0..4 {
        let v = random_vec(n3, seed * 100 + d);
        let plus: Vec<f64> = rh.iter().zip(&v).map(|(a, b)| a + h * b).collect();
        let minus: Vec<f64> = rh.iter().zip(&v).map(|(a, b)| a - h * b).collect();
        let sp = layer.forward(&plus).unwrap();
        let sm = layer.forward(&minus).unwrap();
        let fd = (energy(&sp.r_star) - energy(&sm.r_star)) / (2.0 * h);
        let an = dot(&grad, &v);
        let rel = (fd - an).abs() / an.abs().max(1e-300);
        // jvp against the finite difference of r*
        let jv = sol.jvp(&v).unwrap();
        let jv_fd: Vec<f64> = sp
            .r_star
            .iter()
            .zip(&sm.r_star)
            .map(|(p, m)| (p - m) / (2.0 * h))
            .collect();
        let jrel = max_abs_diff(&jv_fd, &jv) / max_abs(&jv);
        println!(
            "{label} dir {d}: fd {fd:.10e} vjp {an:.10e} rel err {rel:.2e}; jvp rel err {jrel:.2e}"
        );
        worst = worst.max(rel).max(jrel);
    }
    worst
}

#[test]
fn gradients_match_central_finite_differences_on_the_coarse_shirt() {
    let (layer, rh) = shirt_case(7);
    let worst = check_gradients(&layer, &rh, 1, "coarse shirt");
    assert!(worst <= 1e-5, "worst relative error {worst:.2e}");
}

#[test]
fn gradients_match_central_finite_differences_on_random_meshes() {
    for seed in 0..3u64 {
        // a grid with randomly jittered rest vertices: irregular triangles
        let (mut x, f) = grid(9 + seed as usize, 8, 0.05);
        let jit = random_vec(x.len(), 900 + seed);
        for (k, v) in x.iter_mut().enumerate() {
            if k % 3 != 2 {
                *v += 0.012 * jit[k];
            }
        }
        let layer = layer_for(&x, &f);
        let rh = smooth_displacement(&x, 0.45, 0.35, 40 + seed);
        let worst = check_gradients(&layer, &rh, 50 + seed, &format!("random mesh {seed}"));
        assert!(worst <= 1e-5, "worst relative error {worst:.2e}");
    }
}

/// Fig. 11: a triangle whose three edges are all maximally stretched in a line. The constraint
/// forces have a null space (λ₁₂, λ₂₃, λ₁₃ can trade off); the answer for r̂ must still be unique
/// and finite.
#[test]
fn fig11_degenerate_collinear_triangle() {
    let faces = [[0usize, 1, 2]];
    let topo = Topology::new(3, &faces).unwrap();
    // rest lengths 1, 1, 2 (a flat triangle), built directly
    let mut rest =
        RestState::from_positions(&topo, &faces, &[0., 0., 0., 1., 0.1, 0., 2., 0., 0.]).unwrap();
    for (e, &[i, j]) in topo.edges.iter().enumerate() {
        rest.edge_lengths[e] = if i == 0 && j == 2 { 2.0 } else { 1.0 };
    }
    let k = [1.0, 1.0, 1.0];
    let layer = InextensibilityLayer::new(&topo, &rest, &k, InextensibleParams::default()).unwrap();
    let rh = [-1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 1.5, 0.0, 0.0];
    let sol = layer.forward(&rh).unwrap();
    println!(
        "{:?}\nr* = {:?}, λ = {:?}",
        sol.stats,
        sol.r_star,
        sol.multipliers()
    );
    let expect = [-1.1, 0.0, 0.0, 0.0, 0.0, 0.0, 1.1, 0.0, 0.0];
    for (a, b) in sol.r_star.iter().zip(&expect) {
        assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    }
    assert_eq!(sol.stats.active_constraints, 3);
    // gradient: finite, and the projection is non-expansive in the k-norm
    let g = [0.3, -0.2, 0.5, 1.0, 0.7, -0.4, -0.6, 0.1, 0.2];
    let grad = sol.vjp(&g).unwrap();
    println!("dE/dr̂ = {grad:?}");
    assert!(grad.iter().all(|v| v.is_finite()));
    assert!(dot(&grad, &grad) <= dot(&g, &g) * (1.0 + 1e-9));
    // along the line, the map is smooth: compare with finite differences
    let v = [0.3, 0.0, 0.0, 0.1, 0.0, 0.0, 0.5, 0.0, 0.0];
    let h = 1e-6;
    let f = |s: f64| {
        let r: Vec<f64> = rh.iter().zip(&v).map(|(a, b)| a + s * b).collect();
        let rs = layer.forward(&r).unwrap().r_star;
        dot(&rs, &g)
    };
    let fd = (f(h) - f(-h)) / (2.0 * h);
    let an = dot(&grad, &v);
    println!("fig 11 along the line: fd {fd:.10e} vjp {an:.10e}");
    assert!((fd - an).abs() <= 1e-6 * an.abs().max(1e-3));
}

#[test]
fn invariant_to_units_and_to_scaling_of_k() {
    let (x, f) = grid(10, 10, 0.03);
    let rh = smooth_displacement(&x, 0.3, 0.3, 21);
    let base =
        InextensibilityLayer::from_rest_mesh(&x, &f, 1.0, InextensibleParams::default()).unwrap();
    let r0 = base.forward(&rh).unwrap().r_star;
    // millimetres
    let xs: Vec<f64> = x.iter().map(|v| v * 1000.0).collect();
    let rhs: Vec<f64> = rh.iter().map(|v| v * 1000.0).collect();
    let mm =
        InextensibilityLayer::from_rest_mesh(&xs, &f, 1.0, InextensibleParams::default()).unwrap();
    let r1 = mm.forward(&rhs).unwrap().r_star;
    let du = r0
        .iter()
        .zip(&r1)
        .fold(0.0f64, |m, (a, b)| m.max((a * 1000.0 - b).abs()))
        / 30.0;
    // heavier cloth (k scaled by 37)
    let heavy =
        InextensibilityLayer::from_rest_mesh(&x, &f, 37.0, InextensibleParams::default()).unwrap();
    let r2 = heavy.forward(&rh).unwrap().r_star;
    let dk = max_abs_diff(&r0, &r2) / 0.03;
    println!("unit change: {du:.2e} edge lengths; k scaling: {dk:.2e} edge lengths");
    assert!(du < 1e-10 && dk < 1e-10);
}

#[test]
fn feasible_input_is_unchanged_and_projection_is_idempotent() {
    let (layer, rh) = shirt_case(9);
    let sol = layer.forward(&rh).unwrap();
    let again = layer.forward(&sol.r_star).unwrap();
    assert_eq!(again.r_star, sol.r_star);
    assert!(again.is_identity());
    assert_eq!(again.stats.iterations, 0);
    let g = random_vec(rh.len(), 4);
    assert_eq!(again.vjp(&g).unwrap(), g);
    // a shrunk input satisfies every constraint
    let g0 = tshirt(TShirtPreset::Coarse).unwrap();
    let flat: Vec<f64> = g0
        .pressed_flat_positions()
        .iter()
        .map(|v| 0.9 * v)
        .collect();
    assert_eq!(layer.forward(&flat).unwrap().r_star, flat);
}

#[test]
fn batch_equals_sequential() {
    let (layer, rh) = shirt_case(2);
    let inputs: Vec<Vec<f64>> = (0..3)
        .map(|s| rh.iter().map(|v| v * (1.0 + 0.05 * s as f64)).collect())
        .collect();
    let batch = layer.forward_batch(&inputs);
    for (b, r) in batch.into_iter().zip(&inputs) {
        assert_eq!(b.unwrap().r_star, layer.forward(r).unwrap().r_star);
    }
}

#[test]
fn bad_input_is_an_error() {
    let (layer, mut rh) = shirt_case(1);
    assert!(matches!(
        layer.forward(&rh[..rh.len() - 3]),
        Err(PhysicsError::Size(_))
    ));
    rh[7] = f64::NAN;
    assert!(matches!(
        layer.forward(&rh),
        Err(PhysicsError::NonFinite(_))
    ));
    rh[7] = f64::INFINITY;
    assert!(matches!(
        layer.forward(&rh),
        Err(PhysicsError::NonFinite(_))
    ));
    let (x, f) = grid(4, 4, 0.1);
    let bad = InextensibleParams {
        eps: -0.5,
        ..Default::default()
    };
    assert!(matches!(
        InextensibilityLayer::from_rest_mesh(&x, &f, 1.0, bad),
        Err(PhysicsError::Param(_))
    ));
    // an absurd stretch (100×) still converges to a feasible answer
    let l = layer_for(&x, &f);
    let big: Vec<f64> = x.iter().map(|v| v * 100.0).collect();
    let s = l.forward(&big).unwrap();
    assert!(s.stats.max_violation <= 1e-9, "{:?}", s.stats);
}

/// The working-set solve (constraint generation, the default) and the solve on every edge
/// reach the same optimum and the same derivative; cases with one round, with more rounds
/// (an omitted edge pulled past its bound), and the fallback to every edge (most edges near
/// their bound) are all covered.
#[test]
fn working_set_solve_equals_the_solve_on_every_edge() {
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let topo = g.topology().unwrap();
    let rest = g.rest_state(&topo).unwrap();
    let m = rest.masses(&topo, &g.faces, 0.15);
    let full = InextensibilityLayer::new(
        &topo,
        &rest,
        &m,
        InextensibleParams::default()
            .with_working_set(false)
            .with_active_set(false),
    )
    .unwrap();
    let ws_params = InextensibleParams::default().with_active_set(false);
    let ws = InextensibilityLayer::new(&topo, &rest, &m, ws_params).unwrap();
    let x = g.pressed_flat_positions();
    let mut rounds_seen = Vec::new();
    // (amplitude, wavelength, seed) of the smooth displacement: mild to strong stretches
    let cases: Vec<Vec<f64>> = vec![
        smooth_displacement(&x, 0.6, 0.25, 3),
        smooth_displacement(&x, 0.6, 0.25, 11),
        smooth_displacement(&x, 0.3, 0.6, 5),
        smooth_displacement(&x, 0.15, 0.25, 8),
        x.iter().map(|v| 1.3 * v).collect(),
    ];
    for (c, rh) in cases.iter().enumerate() {
        let a = full.forward(rh).unwrap();
        let b = ws.forward(rh).unwrap();
        let scale = max_abs(rh);
        let dx = max_abs_diff(&a.r_star, &b.r_star);
        let dobj = (a.stats.objective - b.stats.objective).abs() / a.stats.objective;
        let gr = random_vec(rh.len(), 40 + c as u64);
        let (ga, gb) = (a.vjp(&gr).unwrap(), b.vjp(&gr).unwrap());
        let dg = max_abs_diff(&ga, &gb) / max_abs(&ga);
        println!(
            "case {c}: {} rounds on {} of {} edges ({} / {} active); |Δr*| {:.1e} of {scale:.2}, \
             objective {dobj:.1e} relative, vjp {dg:.1e} relative; {} against {} factorizations",
            b.stats.working_set_rounds,
            b.stats.working_set_edges,
            full.edges().len(),
            b.multipliers().iter().filter(|&&l| l > 0.0).count(),
            a.multipliers().iter().filter(|&&l| l > 0.0).count(),
            dx,
            b.stats.factorizations,
            a.stats.factorizations
        );
        assert_eq!(b.stats.status, SolverStatus::Polished);
        assert!(dx <= 1e-9 * scale, "case {c}: r* differs by {dx:e}");
        assert!(dobj <= 1e-10, "case {c}: objectives differ by {dobj:e}");
        // the backward pass's augmented-Lagrangian iteration is accurate to about 1e-7
        assert!(dg <= 1e-6, "case {c}: derivatives differ by {dg:e}");
        assert!(b.stats.max_violation <= 1e-9, "{:?}", b.stats);
        rounds_seen.push(b.stats.working_set_rounds);
    }
    assert_eq!(full.forward(&cases[0]).unwrap().stats.working_set_rounds, 0);
    assert!(rounds_seen.contains(&1), "{rounds_seen:?}");
    assert!(rounds_seen.iter().any(|&r| r >= 2), "{rounds_seen:?}");
    assert!(
        rounds_seen.contains(&0),
        "no fallback case: {rounds_seen:?}"
    );
}

/// A validation prediction of the `paper` shirt from a network fine-tuned one epoch with the
/// inextensibility prior (edges up to 4.5× their rest length; 71 KB of little-endian f64 in
/// tests/data). Solved on every edge, the interior point's dual residual grew past the
/// normal equations' accuracy floor (4e-8 → 0.5 in nine iterations) until the iterate was
/// NaN; `max` ignored the NaN merit, so that iterate became the "best" one, the polish of its
/// empty active set "converged", and `forward` returned NaN positions as a success. Now the
/// interior point stops at its best iterate once the merit has grown a hundredfold past it, a
/// non-finite iterate is a breakdown, and a non-finite polish never passes.
#[test]
fn regression_dual_residual_grew_until_the_iterate_was_nan_and_nan_was_returned() {
    let bytes = include_bytes!("data/fine_tuned_prediction_paper_shirt.f64");
    let rh: Vec<f64> = bytes
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    let g = tshirt(TShirtPreset::Paper).unwrap();
    assert_eq!(rh.len(), 3 * g.n_vertices);
    let (all, ws) = every_edge_and_working_set(
        &g.pressed_flat_positions(),
        &g.faces,
        InextensibleParams::default(),
    );
    let a = all.forward(&rh).unwrap();
    let b = ws.forward(&rh).unwrap();
    println!(
        "every edge: {} iterations, objective {:.15e}; working set: {} iterations, {:.15e}; input max violation {:.2}",
        a.stats.iterations, a.stats.objective, b.stats.iterations, b.stats.objective,
        a.stats.input_max_violation
    );
    assert!(a.r_star.iter().all(|v| v.is_finite()));
    assert_eq!(a.stats.status, SolverStatus::Polished, "{:?}", a.stats);
    assert!(a.stats.max_violation <= 1e-9, "{:?}", a.stats);
    assert!(a.stats.active_constraints > 1000, "{:?}", a.stats);
    let d = (a.stats.objective - b.stats.objective).abs() / b.stats.objective;
    assert!(d <= 1e-10, "objectives differ by {d:e}");
}

/// Central finite difference of `gr · r*` along `v` at `rh` (step `1e-6` of the size), and the
/// relative error of the layer's vjp against it.
fn directional_check(
    layer: &InextensibilityLayer,
    rh: &[f64],
    gr: &[f64],
    vjp: &[f64],
    seed: u64,
) -> f64 {
    let v = random_vec(rh.len(), seed);
    let hh = 1e-6 * max_abs(rh);
    let at = |sgn: f64| {
        let r: Vec<f64> = rh.iter().zip(&v).map(|(a, b)| a + sgn * hh * b).collect();
        dot(gr, &layer.forward(&r).unwrap().r_star)
    };
    let fd = (at(1.0) - at(-1.0)) / (2.0 * hh);
    let rel = (dot(vjp, &v) - fd).abs() / fd.abs();
    println!(
        "directional derivative: vjp {:.8e}, central difference {fd:.8e}, relative error {rel:.1e}",
        dot(vjp, &v)
    );
    rel
}

/// A grid sheet of `nx × (nx − 2)` vertices and the sweep's smooth displacement of it
/// (`coerce bench inext-sweep`: wavelength 0.55, amplitude `amp`, seed 5): rest positions,
/// faces, prediction.
fn stretched_grid(nx: usize, amp: f64) -> (Vec<f64>, Vec<[usize; 3]>, Vec<f64>) {
    let (x, f) = grid(nx, nx - 2, 0.55 / (nx - 1) as f64);
    let rh = smooth_displacement(&x, 0.55, amp, 5);
    (x, f, rh)
}

/// Clarabel's objective on the same instance, and ours relative to it.
fn against_clarabel(layer: &InextensibilityLayer, rh: &[f64], ours: f64) -> (f64, f64) {
    let c = layer.solve_clarabel(rh, ConicForm::Quadratic).unwrap();
    let theirs = layer.objective(&c.r_star, rh);
    (theirs, (ours - theirs) / theirs)
}

/// The interior point's dual residual grew as 1/μ in its last iterations (on this strongly
/// stretched 25 × 23 grid from 1e-10 to 1e-7), because the Newton direction applied `W⁻²`,
/// whose entries grow as 1/μ on active cones, to `W (λ \ d_s)`, which has O(1) components
/// along the cone boundary that cancel. The interior point then stopped about 1e-6 above the
/// optimum with the wrong weakly active edges, and the polish cycled and failed. This case
/// used to end unpolished, its derivative 0.6–0.8 % from a finite difference.
/// Computing `W⁻¹ (λ \ d_s)` instead keeps the dual residual near 1e-13; the case polishes.
#[test]
fn regression_dual_residual_grew_as_one_over_mu_and_the_polish_failed() {
    let (x, f, rh) = stretched_grid(25, 0.3);
    let layer = layer_for(&x, &f);
    let sol = layer.forward(&rh).unwrap();
    let ours = sol.stats.objective;
    let (theirs, dobj) = against_clarabel(&layer, &rh, ours);
    println!(
        "status {}, {} + {} factorizations, interior-point dual residual {:.1e}, objective \
         {ours:.15e}, Clarabel {theirs:.15e} ({dobj:.1e} relative)",
        sol.stats.status,
        sol.stats.factorizations,
        sol.stats.polish_factorizations,
        sol.stats.dual_residual
    );
    assert_eq!(sol.stats.status, SolverStatus::Polished, "{:?}", sol.stats);
    assert!(sol.stats.dual_residual <= 1e-11, "{:?}", sol.stats);
    assert!(sol.stats.max_violation <= 1e-9, "{:?}", sol.stats);
    assert!(dobj <= 1e-8, "objective {dobj:e} above Clarabel's");
    let gr = random_vec(rh.len(), 77);
    let rel = directional_check(&layer, &rh, &gr, &sol.vjp(&gr).unwrap(), 78);
    assert!(rel <= 1e-6, "{rel:e}");
}

/// A strongly stretched 55 × 53 grid where most edges of a region end active, so that their
/// constraints are dependent and the multipliers are not unique: the polish met its constraints
/// (|c| 5e-13) but its augmented-Lagrangian multipliers left a stationarity of 5.3e-8, short of
/// 1e-10, and the answer used to be the interior point's. A non-negative
/// least-squares refit of the multipliers at the polished point certifies it.
#[test]
fn regression_dependent_active_constraints_left_the_polish_short_of_stationarity() {
    let (x, f, rh) = stretched_grid(55, 0.2);
    let layer = layer_for(&x, &f);
    let sol = layer.forward(&rh).unwrap();
    let ours = sol.stats.objective;
    let (theirs, dobj) = against_clarabel(&layer, &rh, ours);
    let lam = sol.multipliers();
    let lam_min = lam.iter().cloned().fold(f64::INFINITY, f64::min);
    println!(
        "status {}, {} polish factorizations, kkt residual {:.1e}, smallest multiplier \
         {lam_min:.1e}, objective {ours:.15e}, Clarabel {theirs:.15e} ({dobj:.1e} relative)",
        sol.stats.status, sol.stats.polish_factorizations, sol.stats.kkt_residual
    );
    assert_eq!(sol.stats.status, SolverStatus::Polished, "{:?}", sol.stats);
    assert!(lam_min >= 0.0, "{lam_min:e}");
    assert!(sol.stats.max_violation <= 1e-9, "{:?}", sol.stats);
    assert!(dobj.abs() <= 1e-8, "objective {dobj:e} from Clarabel's");
    let gr = random_vec(rh.len(), 77);
    let rel = directional_check(&layer, &rh, &gr, &sol.vjp(&gr).unwrap(), 78);
    assert!(rel <= 1e-2, "{rel:e}");
}

/// A strongly stretched 55 × 53 grid whose active set on the working set is degenerate even
/// with an accurate interior point: the polish cycles (an edge with a negative multiplier
/// dropped, its neighbours then violated, added back…) and fails its check, so the answer is
/// the interior point's. Such a working-set solve used to be thrown away and the
/// problem solved again on every edge, where the interior point and the polish failed the
/// same way, at 10× the time (first seen on a 25 × 23 grid, which now polishes: see the test
/// above). Now the working set's interior point is kept (every omitted edge is strictly
/// feasible, so it is the optimum of the whole problem), a polish whose merit stops improving
/// once its constraints hold ends early, and an unchanged active set is not polished twice.
#[test]
fn regression_degenerate_polish_was_repeated_on_every_edge() {
    let (x, f, rh) = stretched_grid(55, 0.3);
    // the polish's set by the dual-over-margin ratio: the indicators' set certifies this grid
    let mut ratio = InextensibleParams::default();
    ratio.polish.by_indicators = false;
    let (all, ws) = every_edge_and_working_set(&x, &f, ratio);
    let a = all.forward(&rh).unwrap();
    let b = ws.forward(&rh).unwrap();
    let (_, dref) = against_clarabel(&ws, &rh, b.stats.objective);
    let scale = max_abs(&rh);
    let dx = max_abs_diff(&a.r_star, &b.r_star);
    let dobj = (a.stats.objective - b.stats.objective).abs() / a.stats.objective;
    let gr = random_vec(rh.len(), 77);
    let (ga, gb) = (a.vjp(&gr).unwrap(), b.vjp(&gr).unwrap());
    let dg = max_abs_diff(&ga, &gb) / max_abs(&ga);
    println!(
        "every edge: status {}, {} polish factorizations, objective {:.15e}; working set: \
         status {}, {} rounds on {} of {} edges, {} polish factorizations, objective \
         {:.15e} ({dref:.1e} from Clarabel's); |Δr*| {dx:.1e} of {scale:.2}, objective \
         {dobj:.1e}, vjp {dg:.1e} relative",
        a.stats.status,
        a.stats.polish_factorizations,
        a.stats.objective,
        b.stats.status,
        b.stats.working_set_rounds,
        b.stats.working_set_edges,
        all.edges().len(),
        b.stats.polish_factorizations,
        b.stats.objective
    );
    // the case this is about: a polish that fails on the working set
    assert_eq!(
        b.stats.status,
        SolverStatus::InteriorPointOnly,
        "no longer degenerate: {:?}",
        b.stats
    );
    // kept on the working set, not solved again on every edge
    assert!(b.stats.working_set_rounds >= 1, "{:?}", b.stats);
    assert!(
        b.stats.working_set_edges < all.edges().len(),
        "{:?}",
        b.stats
    );
    assert!(b.stats.polish_factorizations <= 250, "{:?}", b.stats);
    // the optimum: Clarabel's, and the interior point's on every edge
    assert!(b.stats.max_violation <= 1e-9, "{:?}", b.stats);
    assert!(dref.abs() <= 1e-8, "objective {dref:e} from Clarabel's");
    assert!(dobj <= 1e-8, "objectives differ by {dobj:e}");
    assert!(dx <= 1e-6 * scale, "r* differs by {dx:e}");
    // At a degenerate active set the projection is barely differentiable, and the interior
    // point's derivative (its Newton matrix at the last iterate) approximates it.
    assert!(dg <= 1e-2, "derivatives differ by {dg:e}");
    let rel = directional_check(&ws, &rh, &gr, &gb, 78);
    assert!(rel <= 2e-2, "{rel:e}");
}

#[test]
fn an_interior_point_out_of_iterations_is_an_error_with_its_status() {
    let (x, f) = grid(12, 10, 0.05);
    let mut p = InextensibleParams::default().with_active_set(false);
    p.ipm.max_iterations = 1;
    let layer = InextensibilityLayer::from_rest_mesh(&x, &f, 1.0, p).unwrap();
    let rh = smooth_displacement(&x, 0.55, 0.3, 1);
    let e = layer
        .forward(&rh)
        .err()
        .expect("one iteration is not enough");
    assert_eq!(e.status(), Some(SolverStatus::IterationLimit), "{e}");
    // a feasible input needs no iteration at all
    let s = layer.forward(&x).unwrap();
    assert_eq!(s.stats.status, SolverStatus::AlreadyFeasible);
}

#[test]
fn every_setting_is_validated_by_name() {
    let (x, f) = grid(4, 4, 0.1);
    let case = |set: fn(&mut InextensibleParams), name: &'static str| {
        let mut p = InextensibleParams::default();
        set(&mut p);
        (p, name)
    };
    let cases = [
        case(|p| p.ipm.step_fraction = 1.0, "ipm.step_fraction"),
        case(|p| p.polish.rho_max = 1.0, "polish.rho_max"),
        case(
            |p| p.working_set.added_slack = 0.5,
            "working_set.added_slack",
        ),
        case(|p| p.polish.attempts = 0, "polish.attempts"),
        case(|p| p.polish.ambiguity_ratio = 0.5, "polish.ambiguity_ratio"),
        case(|p| p.active_set.warm_shift = 0.0, "active_set.warm_shift"),
        case(
            |p| p.active_set.continue_below = -1.0,
            "active_set.continue_below",
        ),
        case(
            |p| p.active_set.abandon_above = 0.0,
            "active_set.abandon_above",
        ),
        case(
            |p| p.working_set.probe_shift = -0.1,
            "working_set.probe_shift",
        ),
    ];
    for (p, name) in cases {
        let e = InextensibilityLayer::from_rest_mesh(&x, &f, 1.0, p)
            .err()
            .expect("rejected");
        assert!(matches!(e, PhysicsError::Param(_)));
        assert!(e.to_string().contains(name), "{e}");
    }
}

#[test]
fn the_working_set_grown_at_the_probe_resumes_with_its_cones_off_the_boundary() {
    // a 20 × 19 sheet stretched by up to 40 % (interior point first): the probe finds omitted
    // edges pulled past their bound and the set grows; moving the kept cones 0.03 off the
    // boundary before resuming takes two iterations off, with the same projection
    let (x, f) = grid(20, 19, 0.55 / 19.0);
    let p = InextensibleParams::default().with_active_set(false);
    let mut unshifted = p.clone();
    unshifted.working_set.probe_shift = 0.0;
    let layer = InextensibilityLayer::from_rest_mesh(&x, &f, 0.15, p).unwrap();
    let unshifted = InextensibilityLayer::from_rest_mesh(&x, &f, 0.15, unshifted).unwrap();
    let rh = smooth_displacement(&x, 0.55, 0.4, 3);
    let (a, b) = (layer.forward(&rh).unwrap(), unshifted.forward(&rh).unwrap());
    println!(
        "interior-point iterations {} (unshifted {}), rounds {} ({})",
        a.stats.iterations,
        b.stats.iterations,
        a.stats.working_set_rounds,
        b.stats.working_set_rounds
    );
    assert_eq!(a.stats.status, SolverStatus::Polished);
    assert_eq!(b.stats.status, SolverStatus::Polished);
    assert!(a.stats.working_set_rounds >= 2, "the probe grew the set");
    assert!(a.stats.iterations < b.stats.iterations);
    let dx = max_abs_diff(&a.r_star, &b.r_star);
    assert!(dx <= 1e-10 * max_abs(&rh), "{dx:e}");
}

/// Newton steps on the interior point's set from its iterate and duals certify the polish
/// in fewer factorizations than the augmented Lagrangian's rounds, with the same answer and
/// an exact derivative: on a 16 × 15 sheet under the uniform stretch (its polish waits for a
/// tighter interior point, more than 1 % of the active edges ambiguous at the first
/// tolerance; the steps alone certify it, without a round) and on a 30 × 29 sheet stretched
/// by up to 80 %.
#[test]
fn newton_steps_first_certify_a_polish_in_fewer_factorizations_than_the_rounds() {
    for n in [16usize, 30] {
        let (x, f) = grid(n, n - 1, 0.55 / (n - 1) as f64);
        let rh = match n {
            16 => coerce_physics::bench::uniform_stretch(&x, 1.15, 0.05, 0.55, 7),
            _ => smooth_displacement(&x, 0.55, 0.8, 2),
        };
        let solve = |newton_first: bool| {
            let mut p = InextensibleParams::default();
            p.polish.newton_first = newton_first;
            let layer = InextensibilityLayer::from_rest_mesh(&x, &f, 0.15, p).unwrap();
            let sol = layer.forward(&rh).unwrap();
            let (r, stats) = (sol.r_star.clone(), sol.stats);
            (layer, r, stats)
        };
        let (_, r_al, al) = solve(false);
        let (layer, r_nt, nt) = solve(true);
        println!("{n} × {}: rounds first {al:?}\nNewton first {nt:?}", n - 1);
        assert_eq!(al.status, SolverStatus::Polished);
        assert_eq!(nt.status, SolverStatus::Polished);
        // the same interior point, then fewer factorizations of the active pattern
        assert_eq!(nt.iterations, al.iterations);
        assert!(
            nt.polish_factorizations < al.polish_factorizations,
            "{} polish factorizations against {}",
            nt.polish_factorizations,
            al.polish_factorizations
        );
        if n == 16 {
            // the steps alone, without a round of the augmented Lagrangian
            assert!(al.polish_iterations > 0);
            assert_eq!(nt.polish_iterations, 0);
        }
        let d = max_abs_diff(&r_nt, &r_al);
        assert!(d <= 1e-12, "the answers differ by {d:.1e}");
        let sol = layer.forward(&rh).unwrap();
        let kkt = kkt_residual(&layer, &rh, &sol.r_star, &sol.multipliers());
        assert!(kkt <= 1e-9, "KKT residual {kkt:.1e}");
        let worst = check_gradients(&layer, &rh, 3, &format!("{n} × {} sheet", n - 1));
        assert!(worst <= 1e-5, "worst relative error {worst:.2e}");
    }
}
