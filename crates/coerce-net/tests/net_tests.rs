//! The network and its training (Issue 6) on small synthetic data sets on the coarse shirt:
//! the pattern-space round trip, overfitting, resuming, and learning μ (the gradient check is
//! in `grad_tests.rs`).

mod common;
use burn::module::{Module, ModuleVisitor, Param};
use burn::prelude::*;
use coerce_net::train::{Mode, MuLearning, TrainConfig, Trainer};
use coerce_net::PatternMap;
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
    b2.resume(&base.join("b"), false).unwrap();
    assert_eq!(b2.state.epoch, 1);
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
    let val = |t: &Trainer| t.evaluate(&t.data.splits[1], true).unwrap().0;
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
