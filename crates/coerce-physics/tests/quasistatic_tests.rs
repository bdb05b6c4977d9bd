//! Tests of the quasistatic layer (Sections 5–6.2): energy, forces and Hessian against finite
//! differences, stationarity, adjoint gradients for r̂, μ and μ_i against central finite
//! differences, robustness to what networks output, and the exact use of uniform constants.
mod common;
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_physics::quasistatic::{
    AdjointSolve, Curvature, LinearSolver, Material, Preconditioner, Start, Stiffness,
    IC_ITERATION_COST,
};
use coerce_physics::{Mu, QuasistaticLayer, QuasistaticParams, SolverStatus};

/// A solve's start at `init`, with the linear-solver hint `cholesky_below`.
fn start(init: &[f64], cholesky_below: Option<f64>) -> Start<'_> {
    Start {
        init: Some(init),
        cholesky_below,
    }
}
use common::*;

fn shirt_layer(params: QuasistaticParams) -> (QuasistaticLayer, Vec<f64>) {
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let topo = g.topology().unwrap();
    let rest = g.rest_state(&topo).unwrap();
    let m = rest.masses(&topo, &g.faces, 0.15);
    (
        QuasistaticLayer::new(&topo, &rest, &m, params).unwrap(),
        g.pillow_positions(0.1),
    )
}

/// A network-like prediction: smooth distortion plus out-of-plane waves.
fn prediction(x: &[f64], seed: u64) -> Vec<f64> {
    let mut r = smooth_displacement(x, 0.6, 0.25, seed);
    for i in 0..x.len() / 3 {
        r[3 * i + 2] += 0.01 * (x[3 * i] * 20.0).sin() * (x[3 * i + 1] * 15.0).cos();
    }
    r
}

#[test]
fn energy_forces_and_hessian_match_finite_differences() {
    let (layer, x) = shirt_layer(QuasistaticParams::default());
    let rh = prediction(&x, 1);
    let xr = prediction(&x, 2); // an evaluation point with stretched and compressed springs
    let mu = layer.mu_per_vertex(&Mu::Global(0.1)).unwrap();
    let terms = layer.energy_terms(&xr, &rh, &mu);
    println!("{terms:?}");
    assert!(
        terms.stretching > 0.0
            && terms.compression > 0.0
            && terms.bending > 0.0
            && terms.axial > 0.0
    );
    let e = |y: &[f64]| layer.energy_terms(y, &rh, &mu).total();
    let g = layer.gradient_at(&xr, &rh, &mu);
    let h = 1e-6;
    for s in 0..3 {
        let v = random_vec(xr.len(), 10 + s);
        let (p, m) = (along(&xr, &v, h), along(&xr, &v, -h));
        let fd = (e(&p) - e(&m)) / (2.0 * h);
        let an = dot(&g, &v);
        let rel = (fd - an).abs() / an.abs();
        // Hessian: H v against the difference of gradients
        let hv = layer.hessian_times(&xr, &mu, Curvature::Exact, &v);
        let gp = layer.gradient_at(&p, &rh, &mu);
        let gm = layer.gradient_at(&m, &rh, &mu);
        let fd: Vec<f64> = gp
            .iter()
            .zip(&gm)
            .map(|(a, b)| (a - b) / (2.0 * h))
            .collect();
        let hrel = max_abs_diff(&fd, &hv) / max_abs(&hv);
        println!("dir {s}: energy/force rel err {rel:.2e}, hessian rel err {hrel:.2e}");
        assert!(rel < 1e-7 && hrel < 1e-6);
    }
    // the definiteness fix only ever removes stiffness: vᵀ(H − H_fix)v ≤ 0 is wrong sign; H_fix ⪰ H
    let v = random_vec(xr.len(), 99);
    let hv = layer.hessian_times(&xr, &mu, Curvature::Exact, &v);
    let hfv = layer.hessian_times(&xr, &mu, Curvature::DefinitenessFix, &v);
    assert!(dot(&v, &hfv) >= dot(&v, &hv));
    assert!(dot(&v, &hfv) > 0.0);
}

#[test]
fn solution_is_stationary_and_solvers_agree() {
    let (layer, x) = shirt_layer(QuasistaticParams {
        solver: LinearSolver::Cholesky,
        ..Default::default()
    });
    let rh = prediction(&x, 3);
    for mu in [1.0, 0.1, 0.01] {
        let sol = layer.forward(&rh, &Mu::Global(mu)).unwrap();
        let mui = layer.mu_per_vertex(&Mu::Global(mu)).unwrap();
        let g = layer.gradient_at(&sol.r_star, &rh, &mui);
        let gmax = max_abs(&g);
        println!("mu {mu}: {:?}; max |∇E| {gmax:.2e}", sol.stats);
        assert!(sol.stats.residual <= 1e-10);
        assert!(sol.stats.energy.total() < layer.energy_terms(&rh, &rh, &mui).total());
    }
    // the other Newton linear solvers reach the same minimizer
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let topo = g.topology().unwrap();
    let rest = g.rest_state(&topo).unwrap();
    // (lumping converges linearly in the bending terms: meant for a large μ, as in the
    // simulator's time steps, μ = 1/dt²)
    let (jacobi, ic0) = (
        Preconditioner::BlockJacobi,
        Preconditioner::IncompleteCholesky,
    );
    for (name, solver, newton_preconditioner, lump_bending, mu) in [
        ("pcg", LinearSolver::Pcg, jacobi, false, 0.1),
        ("pcg by IC(0)", LinearSolver::Pcg, ic0, false, 0.1),
        (
            "cholesky-reuse",
            LinearSolver::CholeskyReuse,
            jacobi,
            false,
            0.1,
        ),
        ("auto", LinearSolver::Auto, jacobi, false, 0.1),
        ("auto by IC(0)", LinearSolver::Auto, ic0, false, 0.1),
        ("auto, small μ", LinearSolver::Auto, jacobi, false, 0.001),
        (
            "cholesky, lumped bending",
            LinearSolver::Cholesky,
            jacobi,
            true,
            100.0,
        ),
    ] {
        let a = layer.forward(&rh, &Mu::Global(mu)).unwrap();
        let other = QuasistaticLayer::new(
            &topo,
            &rest,
            layer.masses(),
            QuasistaticParams {
                solver,
                newton_preconditioner,
                lump_bending,
                ..Default::default()
            },
        )
        .unwrap();
        let b = other.forward(&rh, &Mu::Global(mu)).unwrap();
        let d = max_abs_diff(&a.r_star, &b.r_star);
        println!("cholesky vs {name}: max |Δr| {d:.2e} m; {:?}", b.stats);
        assert!(d < 1e-7, "{name}: {d}");
        assert!(b.stats.residual <= 1e-10);
        if solver == LinearSolver::CholeskyReuse {
            assert!(
                b.stats.factorizations < a.stats.factorizations,
                "reuse: {} factorizations against {}",
                b.stats.factorizations,
                a.stats.factorizations
            );
        }
        // the adjoint always uses the full Hessian at r* (the Cholesky path reuses the one of
        // its last Newton iterate, at a residual below 1e-6: differences of that order)
        let ga = a.vjp(&rh).unwrap();
        let gb = b.vjp(&rh).unwrap();
        let e = max_abs_diff(&ga.r_hat, &gb.r_hat) / max_abs(&ga.r_hat);
        println!("  adjoint difference {e:.2e} (relative)");
        assert!(e < 1e-5, "{name}: adjoint {e}");
    }
}

#[test]
fn auto_solver_keeps_pcg_while_it_is_cheap_and_hands_over_to_cholesky() {
    let (layer, x) = shirt_layer(QuasistaticParams::default());
    let rh = prediction(&x, 3);
    let budget = layer.auto_cg_budget();
    // a large μ: the zero-length springs dominate and block-Jacobi CG converges fast
    let a = layer.forward(&rh, &Mu::Global(10.0)).unwrap();
    println!("budget {budget}; μ = 10: {:?}", a.stats);
    assert_eq!(a.stats.switched_to_cholesky, None);
    assert_eq!(a.stats.factorizations, 0);
    assert!(a.stats.cg_iterations <= budget * a.stats.newton_iterations);
    // a small μ: a solve needs more than the budget, Cholesky takes over for good
    let b = layer.forward(&rh, &Mu::Global(1e-3)).unwrap();
    println!("μ = 0.001: {:?}", b.stats);
    let k = b.stats.switched_to_cholesky.expect("a switch to Cholesky");
    assert!(k < b.stats.newton_iterations);
    // every Newton step from the switch on factors at least once
    assert!(b.stats.factorizations >= b.stats.newton_iterations - k);
    assert!(b.stats.cg_iterations <= budget * (k + 1));
    assert!(b.stats.residual <= 1e-10);
}

#[test]
fn newton_steps_by_ic0_pcg_take_fewer_cg_iterations_within_autos_budget_in_its_cost() {
    let rh_of = |x: &[f64]| prediction(x, 3);
    let mut cg = Vec::new();
    for pc in [
        Preconditioner::BlockJacobi,
        Preconditioner::IncompleteCholesky,
    ] {
        let (layer, x) = shirt_layer(QuasistaticParams {
            solver: LinearSolver::Pcg,
            newton_preconditioner: pc,
            ..Default::default()
        });
        let a = layer.forward(&rh_of(&x), &Mu::Global(0.1)).unwrap();
        println!("pcg, {}: {:?}", pc.name(), a.stats);
        assert!(a.stats.residual <= 1e-10 && a.stats.factorizations == 0);
        cg.push(a.stats.cg_iterations);
    }
    assert!(
        2 * cg[1] < cg[0],
        "IC(0) {} against block Jacobi {}",
        cg[1],
        cg[0]
    );
    // Auto's budget is in block-Jacobi iterations: IC(0) gets a share by its cost
    let (layer, x) = shirt_layer(QuasistaticParams {
        newton_preconditioner: Preconditioner::IncompleteCholesky,
        ..Default::default()
    });
    let share = (layer.auto_cg_budget() as f64 / IC_ITERATION_COST).ceil() as usize;
    let b = layer.forward(&rh_of(&x), &Mu::Global(1e-3)).unwrap();
    println!("auto, ic0, μ = 0.001 (share {share}): {:?}", b.stats);
    let k = b.stats.switched_to_cholesky.expect("a switch to Cholesky");
    assert!(b.stats.cg_iterations <= share * (k + 1));
    assert!(b.stats.residual <= 1e-10);
    // where the forward pass ends on IC(0) PCG, the adjoint's PCG matches a factored adjoint
    let c = layer.forward(&rh_of(&x), &Mu::Global(10.0)).unwrap();
    assert_eq!(c.stats.factorizations, 0, "{:?}", c.stats);
    let g: Vec<f64> = c.r_star.iter().zip(&x).map(|(p, q)| p - q).collect();
    let gc = c.vjp(&g).unwrap();
    let (factored, _) = shirt_layer(QuasistaticParams {
        newton_preconditioner: Preconditioner::IncompleteCholesky,
        adjoint_flop_ratio: 0.0,
        ..Default::default()
    });
    let d = factored.forward(&rh_of(&x), &Mu::Global(10.0)).unwrap();
    let gd = d.vjp(&g).unwrap();
    assert_eq!(gd.adjoint, AdjointSolve::Factorization);
    let rel = max_abs_diff(&gc.r_hat, &gd.r_hat) / max_abs(&gd.r_hat);
    println!("adjoint {:?}: {rel:.2e} from the factored one", gc.adjoint);
    assert!(matches!(gc.adjoint, AdjointSolve::IncompleteCholesky(_)));
    assert!(
        rel <= 20.0 * layer.params().adjoint_pcg_tolerance,
        "{rel:.2e}"
    );
}

#[test]
fn newton_steps_keep_an_incomplete_factor_across_steps_and_reach_the_same_equilibrium() {
    // PCG by IC(1) and IC(2): with the factor kept across Newton steps, fewer incomplete
    // factorizations than steps, the same r* as a factorization at every step, and an
    // adjoint (from the last step's factor where it is recent) that matches a factored one
    let rh_of = |x: &[f64]| prediction(x, 3);
    for pc in [
        Preconditioner::IncompleteCholeskyLevel1,
        Preconditioner::IncompleteCholeskyLevel2,
    ] {
        let solve = |reuse: bool, mu: f64| {
            let (layer, x) = shirt_layer(
                QuasistaticParams {
                    solver: LinearSolver::Pcg,
                    reuse_incomplete_factor: reuse,
                    ..Default::default()
                }
                .with_preconditioner(pc),
            );
            let sol = layer.forward(&rh_of(&x), &Mu::Global(mu)).unwrap();
            let g: Vec<f64> = sol.r_star.iter().zip(&x).map(|(p, q)| p - q).collect();
            let grad = sol.vjp(&g).unwrap();
            (sol.r_star.clone(), sol.stats.clone(), grad)
        };
        let (r_kept, kept, g_kept) = solve(true, 0.1);
        let (r_each, each, _) = solve(false, 0.1);
        println!("{}: kept {kept:?}\n  each step {each:?}", pc.name());
        assert!(kept.residual <= 1e-10 && each.residual <= 1e-10);
        assert_eq!(each.incomplete_factorizations, each.newton_iterations);
        assert!(
            2 * kept.incomplete_factorizations < kept.newton_iterations,
            "{} factorizations in {} steps",
            kept.incomplete_factorizations,
            kept.newton_iterations
        );
        let d = max_abs_diff(&r_kept, &r_each);
        println!("  max |Δr*| {d:.2e} m; adjoint {:?}", g_kept.adjoint);
        assert!(d < 1e-7, "{d:e}");
        let g_factored = {
            let (layer, x) = shirt_layer(QuasistaticParams {
                solver: LinearSolver::Pcg,
                adjoint_flop_ratio: 0.0,
                ..Default::default()
            });
            let sol = layer.forward(&rh_of(&x), &Mu::Global(0.1)).unwrap();
            let g: Vec<f64> = sol.r_star.iter().zip(&x).map(|(p, q)| p - q).collect();
            sol.vjp(&g).unwrap()
        };
        assert_eq!(g_factored.adjoint, AdjointSolve::Factorization);
        assert!(matches!(
            g_kept.adjoint,
            AdjointSolve::IncompleteCholesky(_)
        ));
        let rel = max_abs_diff(&g_kept.r_hat, &g_factored.r_hat) / max_abs(&g_factored.r_hat);
        println!("  adjoint {rel:.2e} from the factored one");
        assert!(rel <= 1e-6, "{rel:.2e}");
    }
}

#[test]
fn auto_solver_redoes_a_step_far_from_the_solution_by_cholesky_and_returns_to_pcg() {
    // A PCG solve that runs out of budget far from r* (relative residual above
    // auto_final_below) is redone by Cholesky for that step only; with auto_retries = 0 Auto
    // hands over for good at the first such solve (the behaviour before the rule). Both must
    // reach the same r*; on long solves the retrying one factors far less often (ten network
    // outputs of the `paper` shirt: 67 → 13 factorizations at μ = 0.1, docs/BENCHMARKS.md).
    let params = |retries: usize, final_below: f64| QuasistaticParams {
        auto_retries: retries,
        auto_final_below: final_below,
        ..Default::default()
    };
    let (at_once, x) = shirt_layer(params(0, 1e-5));
    let (retrying, _) = shirt_layer(params(3, 1e-5));
    let rh = prediction(&x, 3);
    let mu = Mu::Global(1e-2);
    let a = at_once.forward(&rh, &mu).unwrap();
    let b = retrying.forward(&rh, &mu).unwrap();
    println!(
        "budget {}\nat once: {:?}\nretrying: {:?}",
        at_once.auto_cg_budget(),
        a.stats,
        b.stats
    );
    let k = a.stats.switched_to_cholesky.expect("a switch");
    let at = a.stats.switched_at_residual.expect("its residual");
    assert!(
        at > 1e-5,
        "the first failure must be far from r* for this test: {at:.1e}"
    );
    assert!(a.stats.factorizations >= a.stats.newton_iterations - k);
    // the retrying solve went back to PCG and gave it up for good later, close to r*
    let j = b.stats.switched_to_cholesky.expect("a final switch");
    assert!(j > k);
    assert!(b.stats.switched_at_residual.is_some_and(|r| r <= 1e-5));
    assert!(b.stats.cg_iterations > a.stats.cg_iterations);
    assert!(b.stats.factorizations >= 1);
    assert!(b.stats.factorizations <= a.stats.factorizations);
    let d = max_abs_diff(&a.r_star, &b.r_star);
    println!("max |Δr*| {d:.2e} m");
    assert!(d < 1e-8, "{d:.2e}");
    assert!(b.stats.residual <= 1e-10);
    // a threshold above every residual: the first failure is final, as with no retries
    let (final_at_once, _) = shirt_layer(params(3, 1.0));
    let c = final_at_once.forward(&rh, &mu).unwrap();
    assert_eq!(c.stats.switched_to_cholesky, Some(k));
    assert_eq!(c.stats.factorizations, a.stats.factorizations);
}

#[test]
fn auto_solver_hint_skips_the_pcg_attempt_that_ran_out_of_budget_before() {
    // a warm start at small μ begins at a residual where PCG already failed once: with the
    // first solve's `switched_at_residual` as the hint, the warm solve goes straight to
    // Cholesky (no CG spent) and ends at the same equilibrium
    let (layer, x) = shirt_layer(QuasistaticParams::default());
    let rh = prediction(&x, 3);
    let mu = Mu::Global(1e-3);
    let cold = layer.forward(&rh, &mu).unwrap();
    let h = cold
        .stats
        .switched_at_residual
        .expect("the cold solve switches");
    println!("cold: {:?}", cold.stats);
    // the next "epoch": the prediction moved a little, the solve starts at the last r*
    let rh2: Vec<f64> = rh
        .iter()
        .enumerate()
        .map(|(k, v)| v + 2e-5 * ((k as f64) * 0.618).sin())
        .collect();
    let plain = layer
        .forward_with(&rh2, &mu, start(&cold.r_star, None))
        .unwrap();
    let hinted = layer
        .forward_with(&rh2, &mu, start(&cold.r_star, Some(h)))
        .unwrap();
    println!("warm: {:?}\nwarm, hinted: {:?}", plain.stats, hinted.stats);
    assert_eq!(plain.stats.switched_to_cholesky, Some(0));
    assert!(plain.stats.cg_iterations >= layer.auto_cg_budget());
    assert_eq!(hinted.stats.switched_to_cholesky, Some(0));
    assert_eq!(hinted.stats.cg_iterations, 0);
    assert_eq!(hinted.stats.switched_at_residual, Some(h));
    let d = max_abs_diff(&plain.r_star, &hinted.r_star);
    println!("max |Δr*| {d:.2e} m");
    assert!(d < 1e-9, "{d}");
    // a hint below the start's residual leaves PCG its chance
    let late = layer
        .forward_with(&rh2, &mu, start(&cold.r_star, Some(0.0)))
        .unwrap();
    assert_eq!(late.stats.cg_iterations, plain.stats.cg_iterations);
    // other solvers ignore it
    let (chol, _) = shirt_layer(QuasistaticParams {
        solver: LinearSolver::Cholesky,
        ..Default::default()
    });
    let c = chol
        .forward_with(&rh2, &mu, start(&cold.r_star, Some(h)))
        .unwrap();
    assert_eq!(c.stats.switched_to_cholesky, None);
}

#[test]
fn regression_adjoint_solved_with_the_last_newton_iterates_hessian() {
    // The adjoint reused the factorization of the last Newton iterate, a matrix close to but
    // not equal to H(r*): gradients were off by up to 3e-5 relative (a CLI finite-difference
    // check failed). η must solve H(r*) η = g to round-off, for every solver.
    let (_, x) = shirt_layer(QuasistaticParams::default());
    let rh = prediction(&x, 4);
    for solver in [
        LinearSolver::Cholesky,
        LinearSolver::Auto,
        LinearSolver::Pcg,
    ] {
        let (layer, _) = shirt_layer(QuasistaticParams {
            solver,
            ..Default::default()
        });
        for mu in [1.0, 0.1, 0.001] {
            let sol = layer.forward(&rh, &Mu::Global(mu)).unwrap();
            let g: Vec<f64> = sol.r_star.iter().zip(&x).map(|(a, b)| a - b).collect();
            let gr = sol.vjp(&g).unwrap();
            assert!(gr.exact_hessian);
            // ∂E/∂r̂_i = μ m_i η_i
            let eta: Vec<f64> = gr
                .r_hat
                .iter()
                .enumerate()
                .map(|(k, v)| v / (mu * layer.masses()[k / 3]))
                .collect();
            let mui = layer.mu_per_vertex(&Mu::Global(mu)).unwrap();
            let h_eta = layer.hessian_times(&sol.r_star, &mui, Curvature::Exact, &eta);
            let res = max_abs_diff(&h_eta, &g) / max_abs(&g);
            println!("{solver:?}, μ = {mu}: ‖H(r*) η − g‖∞ / ‖g‖∞ = {res:.2e}");
            assert!(res <= 1e-10, "{solver:?}, μ = {mu}: {res:.2e}");
        }
    }
}

#[test]
fn adjoint_by_pcg_where_the_forward_pass_left_no_factor_matches_the_factored_one() {
    // a large μ: Auto stays on block-Jacobi PCG to the end, so no factorization is left for
    // the adjoint; the last step's CG rate predicts a PCG adjoint within its budget, which must
    // give the factored adjoint's gradients (forced with adjoint_flop_ratio = 0), with either
    // preconditioner, the incomplete Cholesky one (the default) in fewer iterations
    let (factored, x) = shirt_layer(QuasistaticParams {
        adjoint_flop_ratio: 0.0,
        ..Default::default()
    });
    assert_eq!(factored.adjoint_cg_budget(), 0);
    let rh = prediction(&x, 6);
    let mu = Mu::Global(10.0);
    let b = factored.forward(&rh, &mu).unwrap();
    let g: Vec<f64> = b.r_star.iter().zip(&x).map(|(p, q)| p - q).collect();
    let gb = b.vjp(&g).unwrap();
    assert_eq!(gb.adjoint, AdjointSolve::Factorization);
    let mut iterations = Vec::new();
    for pc in [
        Preconditioner::IncompleteCholesky,
        Preconditioner::BlockJacobi,
    ] {
        let (layer, _) = shirt_layer(QuasistaticParams {
            adjoint_preconditioner: pc,
            ..Default::default()
        });
        let a = layer.forward(&rh, &mu).unwrap();
        assert_eq!(a.stats.factorizations, 0, "{:?}", a.stats);
        assert_eq!(max_abs_diff(&a.r_star, &b.r_star), 0.0);
        let ga = a.vjp(&g).unwrap();
        println!(
            "{pc:?}: adjoint {:?} (budget {}) against {:?}",
            ga.adjoint,
            layer.adjoint_cg_budget(),
            gb.adjoint
        );
        let k = match (pc, ga.adjoint) {
            (Preconditioner::IncompleteCholesky, AdjointSolve::IncompleteCholesky(k)) => k,
            (Preconditioner::BlockJacobi, AdjointSolve::BlockJacobi(k)) => k,
            (_, other) => panic!("{pc:?}: expected the adjoint by its PCG, got {other:?}"),
        };
        assert!(k <= layer.adjoint_cg_budget() * 5 / 4);
        iterations.push(k);
        assert!(ga.exact_hessian && gb.exact_hessian);
        let rel = max_abs_diff(&ga.r_hat, &gb.r_hat) / max_abs(&gb.r_hat);
        let rel_mu = ((ga.mu - gb.mu) / gb.mu).abs();
        println!("relative difference to the factored adjoint: r̂ {rel:.2e}, μ {rel_mu:.2e}");
        // the gradient's error is about 5 × the PCG tolerance (QuasistaticParams docs)
        let bound = 20.0 * layer.params().adjoint_pcg_tolerance;
        assert!(
            rel <= bound && rel_mu <= bound,
            "{rel:.2e} {rel_mu:.2e} > {bound:.1e}"
        );
        // a second product with the same solution takes the same path
        assert_eq!(a.vjp(&g).unwrap().adjoint, ga.adjoint);
        // where the forward pass ended on a factorization, that factor serves the adjoint
        let c = layer.forward(&rh, &Mu::Global(1e-3)).unwrap();
        assert!(matches!(
            c.vjp(&g).unwrap().adjoint,
            AdjointSolve::KeptFactor(_)
        ));
    }
    assert!(
        iterations[0] < iterations[1],
        "incomplete Cholesky {} iterations, block Jacobi {}",
        iterations[0],
        iterations[1]
    );
}

/// `x + t v`, a point of a central difference along `v`.
fn along(x: &[f64], v: &[f64], t: f64) -> Vec<f64> {
    x.iter().zip(v).map(|(a, b)| a + t * b).collect()
}

/// A target for the loss of the gradient checks: `r` moved by a fixed random offset of about
/// a centimetre.
fn target_near(r: &[f64]) -> Vec<f64> {
    r.iter()
        .zip(random_vec(r.len(), 7))
        .map(|(a, b)| a + 0.01 * b)
        .collect()
}

/// The loss `½ ‖r − t‖²`.
fn half_squared_distance(r: &[f64], t: &[f64]) -> f64 {
    0.5 * r.iter().zip(t).map(|(a, b)| (a - b).powi(2)).sum::<f64>()
}

#[test]
fn adjoint_gradients_match_central_finite_differences() {
    let (layer, x) = shirt_layer(QuasistaticParams::default());
    let rh = prediction(&x, 5);
    let n = rh.len() / 3;
    // per-vertex μ_i, varied
    let mu0: Vec<f64> = (0..n)
        .map(|i| 0.1 * (1.0 + 0.5 * ((i as f64) * 0.3).sin()))
        .collect();
    let sol = layer.forward(&rh, &Mu::PerVertex(mu0.clone())).unwrap();
    let target = target_near(&sol.r_star);
    let loss = |r: &[f64]| half_squared_distance(r, &target);
    let g: Vec<f64> = sol.r_star.iter().zip(&target).map(|(a, b)| a - b).collect();
    let grad = sol.vjp(&g).unwrap();
    assert!(grad.exact_hessian);
    // The finite differences are taken of solves converged far below the default tolerance.
    // A solve stopped at a residual just under 1e-10 leaves r* off by about that residual times
    // the Hessian's condition number, and of two neighbouring solves one may land at 1e-10 and
    // the other at 1e-16 (quadratic convergence overshoots by chance): their difference over
    // 2h then reads relative errors of 3e-4 that are the forward solves' noise, not the
    // adjoint's error. The adjoint itself is the default layer's.
    let (fd_layer, _) = shirt_layer(QuasistaticParams {
        tolerance: 1e-13,
        ..Default::default()
    });
    let forward_fd = |r: &[f64], mu: &Mu| {
        let s = fd_layer.forward(r, mu).unwrap();
        assert!(s.stats.residual <= 1e-13, "{:.1e}", s.stats.residual);
        s.r_star
    };
    let solve = |r: &[f64], mu: &[f64]| forward_fd(r, &Mu::PerVertex(mu.to_vec()));
    let mut worst: f64 = 0.0;
    // r̂ directions
    for s in 0..3 {
        let v = random_vec(rh.len(), 20 + s);
        let h = 1e-6;
        let (p, m) = (along(&rh, &v, h), along(&rh, &v, -h));
        let fd = (loss(&solve(&p, &mu0)) - loss(&solve(&m, &mu0))) / (2.0 * h);
        let an = dot(&grad.r_hat, &v);
        let rel = (fd - an).abs() / an.abs();
        println!("dE/dr̂ dir {s}: fd {fd:.10e} adjoint {an:.10e} rel {rel:.2e}");
        worst = worst.max(rel);
    }
    // μ_i directions
    for s in 0..2 {
        let v = random_vec(n, 30 + s);
        let h = 1e-6;
        let p: Vec<f64> = mu0.iter().zip(&v).map(|(a, b)| a * (1.0 + h * b)).collect();
        let m: Vec<f64> = mu0.iter().zip(&v).map(|(a, b)| a * (1.0 - h * b)).collect();
        let fd = (loss(&solve(&rh, &p)) - loss(&solve(&rh, &m))) / (2.0 * h);
        let an: f64 = grad
            .mu_i
            .iter()
            .zip(&v)
            .zip(&mu0)
            .map(|((g, v), m)| g * v * m)
            .sum();
        let rel = (fd - an).abs() / an.abs();
        println!("dE/dμ_i dir {s}: fd {fd:.10e} adjoint {an:.10e} rel {rel:.2e}");
        worst = worst.max(rel);
    }
    // global μ
    for mu in [1.0, 0.1, 0.01] {
        let s = layer.forward(&rh, &Mu::Global(mu)).unwrap();
        let gg: Vec<f64> = s.r_star.iter().zip(&target).map(|(a, b)| a - b).collect();
        let an = s.vjp(&gg).unwrap().mu;
        let h = 1e-6 * mu;
        let lp = loss(&forward_fd(&rh, &Mu::Global(mu + h)));
        let lm = loss(&forward_fd(&rh, &Mu::Global(mu - h)));
        let fd = (lp - lm) / (2.0 * h);
        let rel = (fd - an).abs() / an.abs();
        println!("dE/dμ at μ = {mu}: fd {fd:.10e} adjoint {an:.10e} rel {rel:.2e}");
        worst = worst.max(rel);
    }
    // jvp against finite differences of r*
    let v = random_vec(rh.len(), 40);
    let jv = sol.jvp(&v, &vec![0.0; n]).unwrap();
    let h = 1e-6;
    let (p, m) = (along(&rh, &v, h), along(&rh, &v, -h));
    let (sp, sm) = (solve(&p, &mu0), solve(&m, &mu0));
    let fd: Vec<f64> = sp
        .iter()
        .zip(&sm)
        .map(|(a, b)| (a - b) / (2.0 * h))
        .collect();
    let jrel = max_abs_diff(&fd, &jv) / max_abs(&jv);
    println!("jvp rel {jrel:.2e}");
    worst = worst.max(jrel);
    assert!(worst <= 1e-5, "worst relative error {worst:.2e}");
}

#[test]
fn adjoint_by_incomplete_cholesky_with_fill_from_the_newton_steps_factor_matches_central_differences(
) {
    // Newton steps by PCG with IC(1) and IC(2), their factor kept across steps and taken by
    // the adjoint's PCG: dL/dr̂ and dL/dμ against central differences of solves to 1e-13
    let rh = {
        let (_, x) = shirt_layer(QuasistaticParams::default());
        prediction(&x, 5)
    };
    let (fd_layer, _) = shirt_layer(QuasistaticParams {
        tolerance: 1e-13,
        ..Default::default()
    });
    let mu = 0.1;
    let forward_fd = |r: &[f64], mu: f64| {
        let s = fd_layer.forward(r, &Mu::Global(mu)).unwrap();
        assert!(s.stats.residual <= 1e-13, "{:.1e}", s.stats.residual);
        s.r_star
    };
    let target = target_near(&forward_fd(&rh, mu));
    let loss = |r: &[f64]| half_squared_distance(r, &target);
    for pc in [
        Preconditioner::IncompleteCholeskyLevel1,
        Preconditioner::IncompleteCholeskyLevel2,
    ] {
        let params = QuasistaticParams {
            solver: LinearSolver::Pcg,
            ..Default::default()
        };
        let (layer, _) = shirt_layer(params.with_preconditioner(pc));
        let sol = layer.forward(&rh, &Mu::Global(mu)).unwrap();
        let g: Vec<f64> = sol.r_star.iter().zip(&target).map(|(a, b)| a - b).collect();
        let grad = sol.vjp(&g).unwrap();
        println!("{}: {:?}, adjoint {:?}", pc.name(), sol.stats, grad.adjoint);
        assert!(matches!(grad.adjoint, AdjointSolve::IncompleteCholesky(_)));
        let mut worst: f64 = 0.0;
        for s in 0..2 {
            let v = random_vec(rh.len(), 20 + s);
            let h = 1e-6;
            let (p, m) = (along(&rh, &v, h), along(&rh, &v, -h));
            let fd = (loss(&forward_fd(&p, mu)) - loss(&forward_fd(&m, mu))) / (2.0 * h);
            let an = dot(&grad.r_hat, &v);
            let rel = (fd - an).abs() / an.abs();
            println!("  dL/dr̂ dir {s}: fd {fd:.10e} adjoint {an:.10e} rel {rel:.2e}");
            worst = worst.max(rel);
        }
        let h = 1e-6 * mu;
        let fd = (loss(&forward_fd(&rh, mu + h)) - loss(&forward_fd(&rh, mu - h))) / (2.0 * h);
        let rel = (fd - grad.mu).abs() / grad.mu.abs();
        println!(
            "  dL/dμ: fd {fd:.10e} adjoint {:.10e} rel {rel:.2e}",
            grad.mu
        );
        worst = worst.max(rel);
        assert!(
            worst <= 1e-5,
            "{}: worst relative error {worst:.2e}",
            pc.name()
        );
    }
}

#[test]
fn robust_to_inverted_degenerate_and_overstretched_input() {
    let (layer, x) = shirt_layer(QuasistaticParams::default());
    let n = x.len() / 3;
    let base = prediction(&x, 8);
    let mut cases: Vec<(&str, Vec<f64>)> = Vec::new();
    // inverted: mirror a band of vertices through their neighbours (flips triangles)
    let mut inv = base.clone();
    for i in 0..n {
        if x[3 * i + 1] > 0.3 && x[3 * i + 1] < 0.35 {
            inv[3 * i] = -inv[3 * i];
        }
    }
    cases.push(("inverted triangles", inv));
    // degenerate: collapse every 7th vertex onto its predecessor (zero-length edges)
    let mut deg = base.clone();
    for i in (1..n).step_by(7) {
        for a in 0..3 {
            deg[3 * i + a] = deg[3 * (i - 1) + a];
        }
    }
    cases.push(("vertices on top of one another", deg));
    // a whole region collapsed onto one point: degenerate (zero-area) triangles
    let mut col = base.clone();
    let c = [base[0], base[1], base[2]];
    let mut collapsed = 0;
    for i in 0..n {
        let d2: f64 = (0..3).map(|a| (x[3 * i + a] - x[a]).powi(2)).sum();
        if d2 < 0.06f64.powi(2) {
            col[3 * i..3 * i + 3].copy_from_slice(&c);
            collapsed += 1;
        }
    }
    assert!(collapsed > 5);
    cases.push(("a region collapsed to a point", col));
    // 3× stretch
    cases.push(("edges stretched 3×", x.iter().map(|v| 3.0 * v).collect()));
    for (name, r) in cases {
        let sol = layer.forward(&r, &Mu::Global(0.1)).unwrap();
        println!(
            "{name}: {} Newton its, residual {:.1e}, {} fixed",
            sol.stats.newton_iterations, sol.stats.residual, sol.stats.fixed_hessian_iterations
        );
        assert!(sol.stats.residual <= 1e-10);
        assert!(sol.r_star.iter().all(|v| v.is_finite()));
        let g = sol.vjp(&r).unwrap();
        assert!(g.r_hat.iter().all(|v| v.is_finite()));
    }
}

#[test]
fn uniform_constants_enter_the_energy_exactly_as_written() {
    // one hinge: two triangles
    let x = vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 1., 1., 0.];
    let f = vec![[0, 1, 3], [0, 3, 2]];
    let (ke, kb, ka) = (3.0, 0.5, 0.25);
    let params = QuasistaticParams {
        material: Material {
            edge: Stiffness::Uniform(ke),
            bend: Stiffness::Uniform(kb),
            axial: Stiffness::Uniform(ka),
        },
        ..Default::default()
    };
    let layer = QuasistaticLayer::from_rest_mesh(&x, &f, 2.0, params).unwrap();
    let y = vec![
        0.1, -0.2, 0.05, 1.3, 0.1, -0.1, -0.1, 0.9, 0.3, 1.0, 1.2, -0.2,
    ];
    let rh = vec![0.0; 12];
    let mu = vec![0.7; 4];
    let t = layer.energy_terms(&y, &rh, &mu);
    let p = |i: usize| [y[3 * i], y[3 * i + 1], y[3 * i + 2]];
    let dist = |a: [f64; 3], b: [f64; 3]| {
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    };
    let mut edge = 0.0;
    for (i, j, l0) in [
        (0, 1, 1.0),
        (1, 3, 1.0),
        (0, 3, 2f64.sqrt()),
        (3, 2, 1.0),
        (2, 0, 1.0),
    ] {
        edge += 0.5 * ke * (dist(p(i), p(j)) - l0).powi(2);
    }
    let bend = 0.5 * kb * (dist(p(1), p(2)) - 2f64.sqrt()).powi(2);
    // the shared edge 0–3 and the bending edge 1–2 cross at their midpoints: u = v = 1/2
    let s: Vec<f64> = (0..3)
        .map(|a| 0.5 * (y[a] + y[9 + a]) - 0.5 * (y[3 + a] + y[6 + a]))
        .collect();
    let axial = 0.5 * ka * s.iter().map(|v| v * v).sum::<f64>();
    let masses = layer.masses();
    let zl: f64 = (0..4)
        .map(|i| {
            0.5 * 0.7 * masses[i] * (y[3 * i].powi(2) + y[3 * i + 1].powi(2) + y[3 * i + 2].powi(2))
        })
        .sum();
    println!("{t:?}");
    assert!((t.stretching + t.compression - edge).abs() < 1e-14);
    assert!((t.bending - bend).abs() < 1e-14);
    assert!((t.axial - axial).abs() < 1e-14);
    assert!((t.zero_length - zl).abs() < 1e-14);
    assert!((masses.iter().sum::<f64>() - 2.0).abs() < 1e-14);
}

#[test]
fn bad_input_is_an_error() {
    let (layer, x) = shirt_layer(QuasistaticParams::default());
    assert!(layer.forward(&x[..9], &Mu::Global(0.1)).is_err());
    let mut y = x.clone();
    y[4] = f64::NAN;
    assert!(layer.forward(&y, &Mu::Global(0.1)).is_err());
    assert!(layer.forward(&x, &Mu::Global(0.0)).is_err());
    assert!(layer.forward(&x, &Mu::Global(f64::INFINITY)).is_err());
    assert!(layer.forward(&x, &Mu::PerVertex(vec![0.1; 5])).is_err());
    assert!(layer.force_scale(&Mu::PerVertex(vec![0.1; 5])).is_err());
    assert!(layer.force_scale(&Mu::Global(-1.0)).is_err());
    // a relative force tolerance outside (0, 1)
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let topo = g.topology().unwrap();
    let rest = g.rest_state(&topo).unwrap();
    let m = rest.masses(&topo, &g.faces, 0.15);
    let bad_tolerances = [0.0, 1.0, 2.0, f64::NAN, -1e-8].map(|tolerance| QuasistaticParams {
        tolerance,
        ..Default::default()
    });
    let bad_thresholds =
        [0.0, -1e-3, f64::NAN, f64::INFINITY].map(|exact_cg_below| QuasistaticParams {
            exact_cg_below,
            ..Default::default()
        });
    for p in bad_tolerances.into_iter().chain(bad_thresholds) {
        let what = format!(
            "tolerance {}, exact_cg_below {}",
            p.tolerance, p.exact_cg_below
        );
        assert!(
            matches!(
                QuasistaticLayer::new(&topo, &rest, &m, p),
                Err(coerce_physics::PhysicsError::Param(_))
            ),
            "{what} accepted"
        );
    }
}

#[test]
fn exact_hessian_is_tried_by_cg_below_its_threshold_only() {
    // With the threshold under the tolerance every CG step uses the definiteness fix; with the
    // default the last steps use the exact Hessian and converge quadratically, to the same
    // equilibrium.
    let solve = |below: f64| {
        let (layer, x) = shirt_layer(QuasistaticParams {
            solver: LinearSolver::Pcg,
            exact_cg_below: below,
            ..Default::default()
        });
        let r_hat = prediction(&x, 7);
        let s = layer.forward(&r_hat, &Mu::Global(0.1)).unwrap();
        // the reported residual is ‖∇E(r*)‖∞ / F
        let g = layer.gradient_at(&s.r_star, &r_hat, &vec![0.1; layer.n_vertices()]);
        let f = layer.force_scale(&Mu::Global(0.1)).unwrap();
        let res = max_abs(&g) / f;
        assert!((res - s.stats.residual).abs() <= 1e-12 * s.stats.residual.max(1e-300));
        (s.r_star.clone(), s.stats.clone())
    };
    let (x_fix, fix) = solve(1e-11);
    let (x_def, def) = solve(QuasistaticParams::default().exact_cg_below);
    let dmax = max_abs_diff(&x_fix, &x_def);
    println!(
        "fix only: {} Newton iterations ({} fixed); default: {} ({} fixed); max |Δr*| {dmax:.2e} m",
        fix.newton_iterations,
        fix.fixed_hessian_iterations,
        def.newton_iterations,
        def.fixed_hessian_iterations
    );
    assert_eq!(fix.fixed_hessian_iterations, fix.newton_iterations);
    assert!(def.fixed_hessian_iterations < def.newton_iterations);
    assert!(def.newton_iterations < fix.newton_iterations);
    assert!(dmax < 1e-6, "different equilibria: {dmax:.2e} m");
}

#[test]
fn regression_isolated_vertex_made_the_hessian_singular() {
    // a mesh file with a vertex that no face uses: zero lumped mass, no springs
    let x = vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 1., 1., 0., 5., 5., 5.];
    let f = vec![[0, 1, 3], [0, 3, 2]];
    let layer =
        QuasistaticLayer::from_rest_mesh(&x, &f, 1.0, QuasistaticParams::default()).unwrap();
    let rh = vec![0., 0., 0., 1.5, 0., 0., 0., 1., 0., 1., 1.4, 0., 5., 5., 6.];
    let sol = layer.forward(&rh, &Mu::Global(0.1)).unwrap();
    assert_eq!(
        &sol.r_star[12..],
        &rh[12..],
        "the isolated vertex stays where it was predicted"
    );
    let g = sol.vjp(&[1.0; 15]).unwrap();
    assert!(g.r_hat.iter().all(|v| v.is_finite()));
    assert!(
        (g.r_hat[12] - 1.0).abs() < 1e-12,
        "identity Jacobian for the isolated vertex"
    );
}

/// A prediction with compressed regions: the shirt `x` shrunk in its plane by `shrink` about its
/// centre, distorted like [`prediction`], plus uniform noise of amplitude `noise` (m).
fn compressed_prediction(x: &[f64], shrink: f64, seed: u64, noise: f64) -> Vec<f64> {
    let n = x.len() / 3;
    let c: Vec<f64> = (0..3)
        .map(|a| (0..n).map(|i| x[3 * i + a]).sum::<f64>() / n as f64)
        .collect();
    let mut xs = x.to_vec();
    for i in 0..n {
        for a in 0..2 {
            xs[3 * i + a] = c[a] + shrink * (x[3 * i + a] - c[a]);
        }
    }
    let mut rh = prediction(&xs, seed);
    for (v, r) in rh.iter_mut().zip(random_vec(3 * n, seed + 100)) {
        *v += noise * r;
    }
    rh
}

#[test]
fn regression_compressed_prediction_crept_one_short_newton_step_at_a_time() {
    // Network outputs are compressed in places (their compression energy is many times the
    // truth's), and a compressed region must buckle out of plane. The definiteness-fixed
    // Hessian overestimates the curvature there, so plain Newton steps were too short and the
    // solve crept: 158 iterations on a `paper` prediction at μ = 1, and past the 200-iteration
    // limit on the first case below. Extending accepted full steps must converge, in fewer
    // iterations, to an equilibrium. The comparison is of Newton steps with the
    // definiteness-fixed Hessian, so it is made with Cholesky steps: PCG steps on the exact
    // Hessian, truncated at negative curvature, are another method (with the default solver
    // plain Newton takes 48 iterations on the first case, and the extrapolated one 44; 47 and
    // 65 when CG steps tried the exact Hessian only below a residual of 1e-3).
    let solve_with = |solver, extrapolate: bool, shrink: f64, seed: u64, noise: f64| {
        let (layer, x) = shirt_layer(QuasistaticParams {
            extrapolate,
            solver,
            ..Default::default()
        });
        let rh = compressed_prediction(&x, shrink, seed, noise);
        layer
            .forward(&rh, &Mu::Global(1.0))
            .map(|s| (s.r_star.clone(), s.stats.clone()))
    };
    let solve = |extrapolate: bool, shrink: f64, seed: u64, noise: f64| {
        solve_with(LinearSolver::Cholesky, extrapolate, shrink, seed, noise)
    };
    // with the default solver it converges too
    let (_, auto) = solve_with(LinearSolver::Auto, true, 0.8, 3, 0.0).unwrap();
    assert!(auto.status == SolverStatus::Solved && auto.residual <= 1e-10);
    // 20 % compression: plain Newton does not converge in 200 iterations
    let plain = solve(false, 0.8, 3, 0.0);
    let (_, ext) = solve(true, 0.8, 3, 0.0).expect("extrapolated Newton converges");
    println!(
        "20 % compression: plain {}, extrapolated {} iterations (residual {:.1e})",
        match &plain {
            Ok((_, s)) => format!("{} iterations", s.newton_iterations),
            Err(e) => format!("failed ({e})"),
        },
        ext.newton_iterations,
        ext.residual
    );
    assert!(ext.status == SolverStatus::Solved && ext.residual <= 1e-10);
    if let Ok((_, p)) = &plain {
        assert!(ext.newton_iterations < p.newton_iterations);
    }
    // 10 % compression and 3 mm noise: both converge, to the same equilibrium
    let (xp, p) = solve(false, 0.9, 5, 0.003).unwrap();
    let (xe, e) = solve(true, 0.9, 5, 0.003).unwrap();
    let dmax = max_abs_diff(&xp, &xe);
    println!(
        "10 % compression + noise: plain {} iterations, extrapolated {}; max |Δr*| {dmax:.2e} m",
        p.newton_iterations, e.newton_iterations
    );
    assert!(e.newton_iterations < p.newton_iterations);
    assert!(dmax < 1e-6, "different equilibria: {dmax:.2e} m");
}

#[test]
fn shifted_exact_hessian_reaches_a_local_minimum_in_fewer_iterations() {
    use coerce_physics::quasistatic::NewtonMatrix;
    // the 20 %-compressed case of the test above, with Cholesky steps (the shift applies to
    // factorizations only)
    let run = |newton_matrix| {
        let (layer, x) = shirt_layer(QuasistaticParams {
            newton_matrix,
            solver: LinearSolver::Cholesky,
            ..Default::default()
        });
        let n = x.len() / 3;
        let rh = compressed_prediction(&x, 0.8, 3, 0.0);
        let s = layer.forward(&rh, &Mu::Global(1.0)).unwrap();
        // a minimum, not a saddle: the exact Hessian at the solution is SPD
        let h = layer.factor_hessian_at(&s.r_star, &vec![1.0; n]);
        (s.stats.clone(), h.is_ok())
    };
    let (fix, fix_min) = run(NewtonMatrix::DefinitenessFix);
    let (shift, shift_min) = run(NewtonMatrix::ShiftedExact);
    println!(
        "definiteness fix: {} iterations, {} factorizations, E {:.6e}; shifted exact: {} iterations, {} factorizations, E {:.6e}",
        fix.newton_iterations,
        fix.factorizations,
        fix.energy.total(),
        shift.newton_iterations,
        shift.factorizations,
        shift.energy.total()
    );
    assert!(
        fix.status == SolverStatus::Solved
            && shift.status == SolverStatus::Solved
            && shift.residual <= 1e-10
    );
    assert!(fix_min && shift_min, "ended at a saddle");
    assert!(shift.newton_iterations < fix.newton_iterations);
}

/// An external potential whose force is NaN at one vertex (a stand-in for any term that breaks
/// down). The force residual was a max over |g| by `f64::max`, which skips NaN: a solve whose
/// other forces were small was "converged". Now a NaN force is an error.
#[test]
fn regression_nan_force_was_skipped_by_the_residual_max() {
    struct NanAt(usize);
    impl coerce_physics::quasistatic::ExternalPotential for NanAt {
        fn energy(&self, _x: &[f64]) -> f64 {
            0.0
        }
        fn add_gradient(&self, _x: &[f64], g: &mut [f64]) {
            g[3 * self.0] = f64::NAN;
        }
        fn add_hessian(
            &self,
            _x: &[f64],
            _add: &mut dyn FnMut(usize, &coerce_physics::linalg::Mat3),
        ) {
        }
    }
    let (layer, x) = shirt_layer(QuasistaticParams::default());
    // at r̂ = the rest-like pillow every other force is tiny: the solve would stop at once
    let (r, _) = layer
        .forward(&x, &Mu::Global(1.0))
        .map(|s| (s.r_star, s.stats))
        .unwrap();
    let out = layer.minimize(&x, &Mu::Global(1.0), start(&r, None), &NanAt(7));
    println!("{:?}", out.as_ref().map(|o| o.1.newton_iterations));
    assert!(
        matches!(out, Err(coerce_physics::PhysicsError::NonFinite(_))),
        "{:?}",
        out.map(|o| o.1)
    );
}

#[test]
fn an_iteration_limit_is_an_error_with_its_status_or_the_last_iterate_when_asked() {
    use coerce_physics::quasistatic::OnIterationLimit;
    let limited = |on_iteration_limit| QuasistaticParams {
        max_iterations: 2,
        on_iteration_limit,
        ..Default::default()
    };
    let (layer, x) = shirt_layer(limited(OnIterationLimit::Fail));
    let rh = prediction(&x, 3);
    let e = layer
        .forward(&rh, &Mu::Global(0.1))
        .err()
        .expect("2 iterations are not enough");
    assert_eq!(e.status(), Some(SolverStatus::IterationLimit), "{e}");
    let (layer, _) = shirt_layer(limited(OnIterationLimit::ReturnLast));
    let s = layer.forward(&rh, &Mu::Global(0.1)).unwrap();
    assert_eq!(s.stats.status, SolverStatus::BudgetReached);
    assert_eq!(s.stats.newton_iterations, 2);
    assert!(!s.stats.converged());
}

#[test]
fn every_setting_is_validated_by_name() {
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let topo = g.topology().unwrap();
    let rest = g.rest_state(&topo).unwrap();
    let m = rest.masses(&topo, &g.faces, 0.15);
    let bad = [
        QuasistaticParams {
            armijo: 1.5,
            ..Default::default()
        },
        QuasistaticParams {
            shift_tries: 0,
            ..Default::default()
        },
        QuasistaticParams {
            auto_budget_range: (50, 10),
            ..Default::default()
        },
        QuasistaticParams {
            acceleration_tolerance: Some(f64::NAN),
            ..Default::default()
        },
        QuasistaticParams {
            adjoint_pcg_tolerance: 0.0,
            ..Default::default()
        },
        QuasistaticParams {
            adjoint_flop_ratio: -1.0,
            ..Default::default()
        },
        QuasistaticParams {
            auto_final_below: 0.0,
            ..Default::default()
        },
    ];
    for (p, name) in bad.into_iter().zip([
        "armijo",
        "shift_tries",
        "auto_budget_range",
        "acceleration_tolerance",
        "adjoint_pcg_tolerance",
        "adjoint_flop_ratio",
        "auto_final_below",
    ]) {
        let e = QuasistaticLayer::new(&topo, &rest, &m, p)
            .err()
            .expect("rejected");
        assert!(matches!(e, coerce_physics::PhysicsError::Param(_)));
        assert!(e.to_string().contains(name), "{e}");
    }
}
