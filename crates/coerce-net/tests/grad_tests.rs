//! The injected gradient of one training step against central finite differences of the
//! whole loss (network + physics layer), for a tiny network in double precision. Its own test
//! binary: switching the device to f64 is process-wide.

mod common;
use burn::module::Module;
use coerce_net::train::{Mode, Trainer};

/// The two checks share the device's random generator: run them one at a time so that each
/// gets the same initialization on every run (a ReLU kink within the finite-difference step
/// of another initialization would blur the comparison).
static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());
use common::*;

#[test]
fn injected_gradient_matches_finite_differences_of_the_whole_loss() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    for mode in [Mode::Baseline, Mode::Inextensible, Mode::Quasistatic] {
        let mut cfg = tiny(mode);
        cfg.f64 = true;
        cfg.mu = 0.3;
        cfg.image_loss_weight = if mode == Mode::Baseline { 0.01 } else { 0.0 };
        cfg.normal_loss_weight = if mode == Mode::Inextensible {
            1e-3
        } else {
            0.0
        };
        let t = Trainer::new(cfg, synthetic(2, 1)).unwrap();
        let idx = [0, 1];
        let grads = t.gradients(&idx).unwrap();
        let loss = grads.loss;
        let mut dot = Dot {
            grads: &grads.params,
            k: 12345,
            sum: 0.0,
        };
        t.model.visit(&mut dot);
        let analytic = dot.sum;
        let at = |s: f64| {
            let mut tt = Trainer::new(t.cfg.clone(), t.data.clone()).unwrap();
            tt.model = t.model.clone().map(&mut Shift { h: s, k: 12345 });
            tt.loss(&idx).unwrap()
        };
        let h = 1e-6;
        let fd = (at(h) - at(-h)) / (2.0 * h);
        let rel = (fd - analytic).abs() / fd.abs().max(1e-30);
        println!("{mode:?}: loss {loss:.4e}, dL/dV analytic {analytic:.6e}, central FD {fd:.6e}, relative error {rel:.2e}");
        assert!(rel < 1e-5, "{mode:?}: relative error {rel}");
    }
}

#[test]
fn log_mu_gradient_matches_finite_differences() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    use coerce_net::train::MuLearning;
    for learn in [MuLearning::Global, MuLearning::PerVertex] {
        let mut cfg = tiny(Mode::Quasistatic);
        cfg.f64 = true;
        cfg.mu = 0.3;
        cfg.learn_mu = learn;
        let mut t = Trainer::new(cfg, synthetic(2, 4)).unwrap();
        if learn == MuLearning::PerVertex {
            // a non-uniform μ_i
            for (i, l) in t.state.log_mu.iter_mut().enumerate() {
                *l += 0.5 * ((i as f64) * 0.37).sin();
            }
        }
        let idx = [0, 1];
        let g = t.gradients(&idx).unwrap().log_mu.unwrap();
        // directional derivative along a fixed direction of log μ
        let mut k = 99u64;
        let v = direction(&mut k, g.len());
        let analytic: f64 = g.iter().zip(&v).map(|(a, b)| a * b).sum();
        let base = t.state.log_mu.clone();
        let h = 1e-5;
        let mut at = |s: f64| {
            for (l, (b, d)) in t.state.log_mu.iter_mut().zip(base.iter().zip(&v)) {
                *l = b + s * d;
            }
            t.loss(&idx).unwrap()
        };
        let fd = (at(h) - at(-h)) / (2.0 * h);
        let rel = (fd - analytic).abs() / fd.abs();
        println!("{learn:?}: dL/dlogμ·V analytic {analytic:.6e}, central FD {fd:.6e}, relative error {rel:.2e}");
        assert!(rel < 1e-5, "{learn:?}: {rel}");
    }
}
