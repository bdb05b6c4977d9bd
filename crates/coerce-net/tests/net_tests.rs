//! The network and its training (Issue 6) on small synthetic data sets on the coarse shirt:
//! the pattern-space round trip, overfitting, resuming, and learning μ (the gradient check is
//! in `grad_tests.rs`).

mod common;
use burn::module::{Module, ModuleVisitor, Param};
use burn::prelude::*;
use coerce_net::train::{Checkpoint, Mode, MuLearning, Through, TrainConfig, Trainer};
use coerce_net::PatternMap;
use coerce_physics::quasistatic::{LinearSolver, Preconditioner};
use coerce_physics::Mu;
use common::*;

#[test]
fn pattern_round_trip_reproduces_vertex_values() {
    let ds = synthetic(1, 3);
    let n = ds.meta.n_vertices;
    // a smooth field over the pattern (the displacements of the first sample)
    let vals = &ds.splits[0].d_local[..3 * n];
    for r in [32, 64, 128] {
        let map = PatternMap::for_dataset(&ds, r);
        let img = map.rasterize(vals, 3);
        let back = map.sample(&img, 3);
        let scale = vals.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let err = vals
            .iter()
            .zip(&back)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        let rms = (vals
            .iter()
            .zip(&back)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
            / vals.len() as f64)
            .sqrt();
        println!(
            "R = {r}: max error {:.2e} ({:.2} % of max value), rms {rms:.2e}",
            err,
            100.0 * err / scale
        );
        // the documented tolerance at the default resolution (64): 2 % of the field's range
        if r >= 64 {
            assert!(err < 0.02 * scale, "R = {r}: {err} vs {scale}");
        }
        // sampling weights: every vertex's sum to 1
        for v in 0..n {
            let w: f64 = map.weight[v * map.taps..(v + 1) * map.taps].iter().sum();
            assert!((w - 1.0).abs() < 1e-12);
        }
    }
}

#[test]
fn overfitting_a_few_samples_drives_the_loss_down_by_orders_of_magnitude() {
    let mut cfg = tiny(Mode::Baseline);
    cfg.lr = 3e-3;
    let mut t = Trainer::new(cfg, synthetic(2, 5)).unwrap();
    let l0 = t.loss(&[0, 1]).unwrap();
    for _ in 0..400 {
        t.step(&[0, 1]).unwrap();
    }
    let l1 = t.loss(&[0, 1]).unwrap();
    println!("loss {l0:.3e} -> {l1:.3e} (ratio {:.1e})", l1 / l0);
    assert!(l1 < 1e-2 * l0, "{l0} -> {l1}");
}

fn weights(m: &coerce_net::ClothNet) -> Vec<f32> {
    struct All(Vec<f32>);
    impl ModuleVisitor for All {
        fn visit_float<const D: usize>(&mut self, p: &Param<Tensor<D>>) {
            self.0.extend(
                p.val()
                    .into_data()
                    .convert::<f32>()
                    .try_to_vec::<f32>()
                    .unwrap(),
            );
        }
    }
    let mut a = All(Vec::new());
    m.visit(&mut a);
    a.0
}

#[test]
fn resuming_from_a_checkpoint_gives_the_same_weights_as_an_uninterrupted_run() {
    let base = std::env::temp_dir().join(format!("coerce-net-resume-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    let mut cfg = tiny(Mode::Quasistatic);
    cfg.learn_mu = MuLearning::Global;
    // small enough that the default solver gives up PCG: the kept solver hints matter too
    cfg.mu = 1e-3;
    cfg.epochs = 2;
    let data = synthetic(4, 7);
    let mut a = Trainer::new(cfg.clone(), data.clone()).unwrap();
    a.fit(&base.join("a"), &mut |_| {}, &mut |_, _| {}).unwrap();
    // the interrupted run: one epoch, then a fresh process resumes it for the second
    let mut b = Trainer::new(
        TrainConfig {
            epochs: 1,
            ..cfg.clone()
        },
        data.clone(),
    )
    .unwrap();
    b.fit(&base.join("b"), &mut |_| {}, &mut |_, _| {}).unwrap();
    let mut b2 = Trainer::new(cfg.clone(), data.clone()).unwrap();
    b2.resume(&base.join("b"), Checkpoint::Latest).unwrap();
    assert_eq!(b2.state.epoch, 1);
    let hints = |t: &Trainer| (0..4).map(|k| t.warm_train.hint(k)).collect::<Vec<_>>();
    println!("solver hints after epoch 1: {:?}", hints(&b));
    assert!(hints(&b).iter().any(|h| h.is_some()));
    assert_eq!(hints(&b2), hints(&b));
    b2.fit(&base.join("b"), &mut |_| {}, &mut |_, _| {})
        .unwrap();
    let (wa, wb) = (weights(&a.model), weights(&b2.model));
    assert_eq!(wa.len(), wb.len());
    let diff = wa
        .iter()
        .zip(&wb)
        .fold(0.0f32, |m, (x, y)| m.max((x - y).abs()));
    println!(
        "{} weights, largest difference {diff:e}; μ {} vs {}",
        wa.len(),
        a.mean_mu(),
        b2.mean_mu()
    );
    assert_eq!(diff, 0.0);
    assert_eq!(a.state, b2.state);
    // a different seed gives different weights
    let c = Trainer::new(
        TrainConfig {
            seed: 9,
            ..cfg.clone()
        },
        data.clone(),
    )
    .unwrap();
    assert_ne!(
        weights(&c.model),
        weights(&Trainer::new(cfg, data).unwrap().model)
    );
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn learned_mu_moves_toward_the_value_that_minimizes_validation_error() {
    // targets made by the quasistatic layer at μ* = 0.2 from the network's own (frozen)
    // predictions: the validation error is smallest at μ = μ*, and learning μ from 1 must
    // approach it
    let mu_star = 0.2;
    let mut cfg = tiny(Mode::Quasistatic);
    cfg.learn_mu = MuLearning::Global;
    cfg.lr = 0.0;
    cfg.mu = 1.0;
    cfg.mu_lr = 0.1;
    let mut data = synthetic(2, 11);
    let t0 = Trainer::new(cfg.clone(), data.clone()).unwrap();
    let n = t0.n();
    for s in 0..2 {
        let split = &data.splits[s];
        let rh = t0
            .predict(split, &(0..split.len).collect::<Vec<_>>())
            .unwrap();
        let mut rt = Vec::new();
        for r in &rh {
            rt.extend(t0.prior.apply(r, &Mu::Global(mu_star)).unwrap());
        }
        data.splits[s].r_t = rt;
    }
    assert_eq!(data.splits[0].r_t.len(), 2 * 3 * n);
    let mut t = Trainer::new(cfg, data).unwrap();
    let val = |t: &Trainer| {
        t.evaluate(&t.data.splits[1], Through::Prior, None)
            .unwrap()
            .0
    };
    let e0 = val(&t);
    for _ in 0..40 {
        t.step(&[0, 1]).unwrap();
    }
    let e1 = val(&t);
    println!(
        "μ 1 → {:.4} (μ* = {mu_star}); validation SqrtMSE {:.3} mm → {:.3} mm",
        t.mean_mu(),
        1e3 * e0,
        1e3 * e1
    );
    assert!(
        (t.mean_mu() - mu_star).abs() < 0.3 * (1.0 - mu_star),
        "μ = {}",
        t.mean_mu()
    );
    assert!(e1 < 0.3 * e0);
}

#[test]
fn warm_starts_cut_the_newton_iterations_of_later_epochs() {
    // the same run with and without warm starts: the first epoch is identical (nothing is kept
    // yet), later epochs start every training example from its previous equilibrium and need
    // fewer Newton iterations, for the same validation error
    let base = std::env::temp_dir().join(format!("coerce-net-warm-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    let data = synthetic(6, 3);
    let mut logs = Vec::new();
    for warm in [false, true] {
        let mut cfg = tiny(Mode::Quasistatic);
        cfg.epochs = 3;
        cfg.mu = 0.1;
        cfg.warm_start = warm;
        let mut t = Trainer::new(cfg, data.clone()).unwrap();
        let mut l = Vec::new();
        t.fit(
            &base.join(format!("{warm}")),
            &mut |e| l.push(e.clone()),
            &mut |_, _| {},
        )
        .unwrap();
        assert_eq!(
            t.warm_train.filled(),
            if warm { t.data.splits[0].len } else { 0 }
        );
        logs.push(l);
    }
    let (cold, warm) = (&logs[0], &logs[1]);
    for (c, w) in cold.iter().zip(warm) {
        println!(
            "epoch {}: Newton iterations per example cold {:.2}, warm {:.2} ({} warm-started); val SqrtMSE {:.4} / {:.4} mm",
            c.epoch, c.mean_iterations, w.mean_iterations, w.warm_started, c.val_sqrt_mse_mm, w.val_sqrt_mse_mm
        );
    }
    assert_eq!(cold[0].mean_iterations, warm[0].mean_iterations);
    assert_eq!(cold[0].warm_started, 0);
    assert_eq!(warm[0].warm_started, 0);
    assert!(cold[0].mean_iterations > 2.0);
    for e in 1..3 {
        assert_eq!(warm[e].warm_started, 6);
        assert_eq!(cold[e].warm_started, 0);
        assert!(
            warm[e].mean_iterations < 0.7 * cold[e].mean_iterations,
            "epoch {}: {} vs {}",
            e + 1,
            warm[e].mean_iterations,
            cold[e].mean_iterations
        );
        let rel =
            (warm[e].val_sqrt_mse_mm - cold[e].val_sqrt_mse_mm).abs() / cold[e].val_sqrt_mse_mm;
        assert!(rel < 1e-3, "epoch {}: validation differs by {rel:e}", e + 1);
    }
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn a_truncated_warm_start_file_is_an_error_naming_it() {
    use coerce_net::prior::WarmStarts;
    let dir = std::env::temp_dir().join(format!("coerce-net-warmfile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("warm.bin");
    let w = WarmStarts::new(3);
    w.set(1, &[1.0, 2.0, 3.0], Some(2.5e-3));
    w.set(2, &[4.0, 5.0, 6.0], None);
    w.write(&p).unwrap();
    let back = WarmStarts::read(&p, 3, 3).unwrap();
    assert_eq!(back.get(1), Some(vec![1.0, 2.0, 3.0]));
    assert_eq!(back.hint(1), Some(2.5e-3));
    assert_eq!(back.hint(2), None);
    assert_eq!(back.get(0), None);
    assert_eq!(back.filled(), 2);
    // files written before the solver hints (COEWARM1: no hint fields) still read
    let mut v1 = b"COEWARM1".to_vec();
    v1.extend_from_slice(&2u64.to_le_bytes());
    v1.extend_from_slice(&0u64.to_le_bytes());
    v1.extend_from_slice(&3u64.to_le_bytes());
    for x in [7.0f32, 8.0, 9.0] {
        v1.extend_from_slice(&x.to_le_bytes());
    }
    let p1 = dir.join("warm_v1.bin");
    std::fs::write(&p1, &v1).unwrap();
    let old = WarmStarts::read(&p1, 2, 3).unwrap();
    assert_eq!(old.get(1), Some(vec![7.0, 8.0, 9.0]));
    assert_eq!(old.hint(1), None);
    // wrong expectations and a cut file are errors that name the file
    for (count, len) in [(4, 3), (3, 6)] {
        let e = WarmStarts::read(&p, count, len).err().unwrap().to_string();
        assert!(e.contains("warm.bin"), "{e}");
    }
    let b = std::fs::read(&p).unwrap();
    std::fs::write(&p, &b[..b.len() - 2]).unwrap();
    let e = WarmStarts::read(&p, 3, 3).err().unwrap().to_string();
    assert!(e.contains("truncated") && e.contains("warm.bin"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_quasistatic_solver_option_changes_the_cost_not_the_result() {
    // one epoch with Cholesky and with the default (Auto): the same equilibria, so the same
    // validation error; the option round-trips through the saved config, and configs written
    // before it existed read as the default
    let base = std::env::temp_dir().join(format!("coerce-net-solver-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    let data = synthetic(6, 3);
    let mut vals = Vec::new();
    let (jacobi, ic0) = (
        Preconditioner::BlockJacobi,
        Preconditioner::IncompleteCholesky,
    );
    for (solver, pc) in [
        (LinearSolver::Cholesky, jacobi),
        (LinearSolver::Auto, jacobi),
        (LinearSolver::Auto, ic0),
    ] {
        let mut cfg = tiny(Mode::Quasistatic);
        cfg.epochs = 1;
        cfg.mu = 0.1;
        cfg.quasistatic_solver = solver;
        cfg.quasistatic_preconditioner = pc;
        let json = serde_json::to_string(&cfg).unwrap();
        let back: TrainConfig = serde_json::from_str(&json).unwrap();
        assert_eq!(back.quasistatic_solver, solver);
        assert_eq!(back.quasistatic_preconditioner, pc);
        let mut t = Trainer::new(cfg, data.clone()).unwrap();
        let mut l = Vec::new();
        t.fit(
            &base.join(format!("{solver:?}-{}", pc.name())),
            &mut |e| l.push(e.clone()),
            &mut |_, _| {},
        )
        .unwrap();
        println!("{solver:?}, {}: {:?}", pc.name(), l[0]);
        vals.push(l[0].val_sqrt_mse_mm);
    }
    for (k, v) in vals.iter().enumerate().skip(1) {
        let rel = (vals[0] - v).abs() / vals[0];
        println!(
            "validation SqrtMSE {:.6} / {v:.6} mm, relative difference {rel:.1e}",
            vals[0]
        );
        assert!(rel < 1e-4, "run {k}: {rel:e}");
    }
    // an old config: no `quasistatic_solver` or `quasistatic_preconditioner` field
    let mut v = serde_json::to_value(tiny(Mode::Quasistatic)).unwrap();
    v.as_object_mut().unwrap().remove("quasistatic_solver");
    v.as_object_mut()
        .unwrap()
        .remove("quasistatic_preconditioner");
    let old: TrainConfig = serde_json::from_value(v).unwrap();
    assert_eq!(old.quasistatic_solver, LinearSolver::Auto);
    assert_eq!(old.quasistatic_preconditioner, jacobi);
    assert_eq!(serde_json::to_value(ic0).unwrap(), "ic0");
    assert_eq!("ic0".parse::<Preconditioner>().unwrap(), ic0);
    assert!("lu".parse::<LinearSolver>().is_err());
    // the names in config.json are the command line's
    for (solver, name) in [
        (LinearSolver::CholeskyReuse, "reuse"),
        (LinearSolver::Pcg, "pcg"),
    ] {
        assert_eq!(serde_json::to_value(solver).unwrap(), name);
        assert_eq!(name.parse::<LinearSolver>().unwrap(), solver);
    }
    let _ = std::fs::remove_dir_all(&base);
}
