//! Studies of the quasistatic solve on a given prediction (e.g.
//! docs/bench_inputs/paper_baseline_prediction.obj, with REST from `coerce garment --preset
//! paper`):
//!
//! ```text
//! cargo run --release -p coerce-physics --example qs_prediction -- tolerance REST.obj PRED.obj [mu] [density]
//! cargo run --release -p coerce-physics --example qs_prediction -- warm REST.obj PRED.obj [mu] [density]
//! cargo run --release -p coerce-physics --example qs_prediction -- lbfgs REST.obj PRED.obj [mu] [density]
//! ```
//!
//! `tolerance`: how the tolerance trades Newton iterations for accuracy (iterations, time and
//! the distance to the tightest solve). `warm`: would warm starts help the quasistatic prior in
//! training? The prediction is moved by a smooth displacement, as one training step would move
//! it, and solved from scratch and from the previous solution; the warm solve and its backward
//! pass are timed for each linear solver. `lbfgs`: an alternative first phase that was tried
//! and not kept (docs/BENCHMARKS.md, "L-BFGS first phase"): L-BFGS whose initial inverse
//! Hessian is a fixed, once-factored scalar spring Laplacian (Liu, Bouaziz & Kavan 2017), run
//! to a relative force residual of 1e-5 or 1e-6, then the layer's Newton from there; compared
//! with the layer's own solve from r̂. μ defaults to 1, the density (kg/m², for the lumped
//! masses) to 0.15.
use coerce_mesh::obj::read_obj;
use coerce_mesh::TriMesh;
use coerce_physics::bench::smooth_displacement;
use coerce_physics::linalg::max_abs;
use coerce_physics::{Mu, QuasistaticLayer, QuasistaticParams};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: qs_prediction tolerance|warm|lbfgs REST.obj PRED.obj [mu] [density]";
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
        "lbfgs" => lbfgs::compare(&rest, &pred, mu, density),
        _ => {
            eprintln!("{usage}");
            std::process::exit(2);
        }
    }
}

/// The largest entry of |a − b|, NaN if any is ([`max_abs`]).
fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
    max_abs(&d)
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
        let dmax = max_abs_diff(&r1, &r0);
        let cold = l.forward(&r1, &mu).unwrap();
        let warm = l.forward_from(&r1, &mu, &s0.r_star).unwrap();
        let diff = max_abs_diff(&cold.r_star, &warm.r_star);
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

mod lbfgs {
    //! The L-BFGS first phase, on the layer's public energy and gradient.
    use super::{max_abs, max_abs_diff};
    use coerce_mesh::TriMesh;
    use coerce_physics::quasistatic::LinearSolver;
    use coerce_physics::{Mu, QuasistaticLayer, QuasistaticParams};
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::cholesky::llt::factor::LltRegularization;
    use faer::sparse::linalg::cholesky::{
        factorize_symbolic_cholesky, CholeskySymbolicParams, LltRef, SymbolicCholesky,
        SymmetricOrdering,
    };
    use faer::sparse::{SparseColMat, Triplet};
    use faer::{Conj, MatMut, Par, Side};
    use std::time::Instant;

    /// The factored scalar matrix `Σ k (e_i − e_j)(e_i − e_j)ᵀ + Σ_axial k w wᵀ + diag(μ m)`
    /// (every spring as if of zero rest length), applied to each coordinate.
    struct SpringLaplacian {
        symbolic: SymbolicCholesky<usize>,
        l_values: Vec<f64>,
        buf: MemBuffer,
    }

    impl SpringLaplacian {
        fn new(l: &QuasistaticLayer, mu: f64) -> Self {
            let (m, n) = (l.model(), l.n_vertices());
            let mut t: Vec<(usize, usize, f64)> = Vec::new();
            let mut push = |a: usize, b: usize, v: f64| {
                t.push((a, b, v));
                if a != b {
                    t.push((b, a, v));
                }
            };
            for (i, mi) in l.masses().iter().enumerate() {
                push(i, i, mu * mi);
            }
            for s in m.edges.iter().chain(&m.bends) {
                push(s.i, s.i, s.k);
                push(s.j, s.j, s.k);
                push(s.i, s.j, -s.k);
            }
            for s in &m.axials {
                for p in 0..4 {
                    for q in 0..p {
                        push(s.v[p], s.v[q], s.k * s.w[p] * s.w[q]);
                    }
                    push(s.v[p], s.v[p], s.k * s.w[p] * s.w[p]);
                }
            }
            // sum the duplicates, column by column
            t.sort_by_key(|a| (a.1, a.0));
            let mut merged: Vec<Triplet<usize, usize, f64>> = Vec::new();
            for (r, c, v) in t {
                match merged.last_mut() {
                    Some(e) if e.row == r && e.col == c => e.val += v,
                    _ => merged.push(Triplet::new(r, c, v)),
                }
            }
            let a = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &merged).unwrap();
            let symbolic = factorize_symbolic_cholesky(
                a.symbolic(),
                Side::Lower,
                SymmetricOrdering::Amd,
                CholeskySymbolicParams::default(),
            )
            .unwrap();
            let mut l_values = vec![0.0; symbolic.len_val()];
            let req = symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default());
            symbolic
                .factorize_numeric_llt(
                    &mut l_values,
                    a.as_ref(),
                    Side::Lower,
                    LltRegularization::default(),
                    Par::Seq,
                    MemStack::new(&mut MemBuffer::new(req)),
                    Default::default(),
                )
                .unwrap();
            let buf = MemBuffer::new(symbolic.solve_in_place_scratch::<f64>(3, Par::Seq));
            SpringLaplacian {
                symbolic,
                l_values,
                buf,
            }
        }

        /// `x ← A⁻¹ x` for the three coordinates of flat `x`.
        fn solve(&mut self, x: &mut [f64]) {
            let n = x.len() / 3;
            let mut cols = vec![0.0; 3 * n];
            for (k, v) in x.iter().enumerate() {
                cols[(k % 3) * n + k / 3] = *v;
            }
            LltRef::<'_, usize, f64>::new(&self.symbolic, &self.l_values).solve_in_place_with_conj(
                Conj::No,
                MatMut::from_column_major_slice_mut(&mut cols, n, 3),
                Par::Seq,
                MemStack::new(&mut self.buf),
            );
            for (k, v) in x.iter_mut().enumerate() {
                *v = cols[(k % 3) * n + k / 3];
            }
        }
    }

    fn dot(a: &[f64], b: &[f64]) -> f64 {
        a.iter().zip(b).map(|(x, y)| x * y).sum()
    }

    /// L-BFGS (memory 8, Armijo backtracking from the unit step) from `x` to a relative
    /// residual `stop`; returns the iterations and energy evaluations.
    fn run(
        l: &QuasistaticLayer,
        h0: &mut SpringLaplacian,
        r_hat: &[f64],
        mu: f64,
        x: &mut Vec<f64>,
        stop: f64,
    ) -> (usize, usize) {
        let mu_i = vec![mu; l.n_vertices()];
        let energy = |x: &[f64]| l.energy_terms(x, r_hat, &mu_i).total();
        let fscale = l.force_scale(&Mu::Global(mu)).unwrap();
        let mut g = l.gradient_at(x, r_hat, &mu_i);
        let mut e = energy(x);
        let (mut ss, mut ys): (Vec<Vec<f64>>, Vec<Vec<f64>>) = (Vec::new(), Vec::new());
        let (mut it, mut evals) = (0, 0);
        while it < 5000 && max_abs(&g) / fscale > stop {
            // the two-loop recursion
            let mut q = g.clone();
            let mut alpha = vec![0.0; ss.len()];
            for j in (0..ss.len()).rev() {
                alpha[j] = dot(&ss[j], &q) / dot(&ys[j], &ss[j]);
                q.iter_mut()
                    .zip(&ys[j])
                    .for_each(|(a, y)| *a -= alpha[j] * y);
            }
            h0.solve(&mut q);
            for j in 0..ss.len() {
                let b = dot(&ys[j], &q) / dot(&ys[j], &ss[j]);
                q.iter_mut()
                    .zip(&ss[j])
                    .for_each(|(a, s)| *a += (alpha[j] - b) * s);
            }
            let slope = -dot(&g, &q);
            let mut a = 1.0;
            let mut trial = x.clone();
            let mut accepted = None;
            for _ in 0..30 {
                trial
                    .iter_mut()
                    .zip(x.iter())
                    .zip(&q)
                    .for_each(|((t, xi), d)| *t = xi - a * d);
                let et = energy(&trial);
                evals += 1;
                if et <= e + 1e-4 * a * slope {
                    accepted = Some(et);
                    break;
                }
                a *= 0.5;
            }
            let Some(et) = accepted else { break };
            let gt = l.gradient_at(&trial, r_hat, &mu_i);
            let s: Vec<f64> = trial.iter().zip(x.iter()).map(|(a, b)| a - b).collect();
            let y: Vec<f64> = gt.iter().zip(&g).map(|(a, b)| a - b).collect();
            if dot(&s, &y) > 1e-12 * dot(&s, &s).sqrt() * dot(&y, &y).sqrt() {
                if ss.len() == 8 {
                    ss.remove(0);
                    ys.remove(0);
                }
                ss.push(s);
                ys.push(y);
            }
            (*x, g, e) = (trial, gt, et);
            it += 1;
        }
        (it, evals)
    }

    pub fn compare(rest: &TriMesh, pred: &TriMesh, mu: f64, density: f64) {
        for solver in [LinearSolver::Auto, LinearSolver::Cholesky] {
            let params = QuasistaticParams {
                solver,
                ..Default::default()
            };
            let l = QuasistaticLayer::from_rest_mesh(&rest.positions, &rest.faces, density, params)
                .unwrap();
            let r_hat = &pred.positions;
            let t = Instant::now();
            let cold = l.forward(r_hat, &Mu::Global(mu)).unwrap();
            println!(
                "{solver:?}, μ = {mu}: from r̂ {} Newton iterations, {} factorizations, {:.0} ms",
                cold.stats.newton_iterations,
                cold.stats.factorizations,
                t.elapsed().as_secs_f64() * 1e3
            );
            for stop in [1e-5, 1e-6] {
                let t = Instant::now();
                let mut h0 = SpringLaplacian::new(&l, mu);
                let tf = t.elapsed().as_secs_f64();
                let mut x = r_hat.clone();
                let (it, evals) = run(&l, &mut h0, r_hat, mu, &mut x, stop);
                let tl = t.elapsed().as_secs_f64();
                let s = l.forward_from(r_hat, &Mu::Global(mu), &x).unwrap();
                let d = max_abs_diff(&s.r_star, &cold.r_star);
                println!(
                    "    L-BFGS to {stop:.0e}: {it} iterations ({evals} energies, H0 factor {:.0} ms), {:.0} ms; then {} Newton iterations, {} factorizations: {:.0} ms in all; max |Δr*| against the solve from r̂ {:.3} mm",
                    tf * 1e3,
                    tl * 1e3,
                    s.stats.newton_iterations,
                    s.stats.factorizations,
                    t.elapsed().as_secs_f64() * 1e3,
                    d * 1e3
                );
            }
        }
    }
}
