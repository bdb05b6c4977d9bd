//! The injected gradient of one training step against central finite differences of the
//! whole loss (network + physics layer), for a tiny network in double precision. Its own test
//! binary: switching the device to f64 is process-wide.

mod common;
use burn::module::Module;
use coerce_net::train::{Mode, Trainer};
use common::*;

#[test]
fn injected_gradient_matches_finite_differences_of_the_whole_loss() {
    for mode in [Mode::Baseline, Mode::Inextensible, Mode::Quasistatic] {
        let mut cfg = tiny(mode);
        cfg.f64 = true;
        cfg.mu = 0.3;
        cfg.image_loss_weight = if mode == Mode::Baseline { 0.01 } else { 0.0 };
        let t = Trainer::new(cfg, synthetic(2, 1)).unwrap();
        let idx = [0, 1];
        let (loss, _, gp, _) = t.gradients(&idx).unwrap();
        let mut dot = Dot {
            grads: &gp,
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
        let h = 1e-5;
        let fd = (at(h) - at(-h)) / (2.0 * h);
        let rel = (fd - analytic).abs() / fd.abs().max(1e-30);
        println!("{mode:?}: loss {loss:.4e}, dL/dV analytic {analytic:.6e}, central FD {fd:.6e}, relative error {rel:.2e}");
        assert!(rel < 1e-5, "{mode:?}: relative error {rel}");
    }
}
