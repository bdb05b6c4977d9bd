//! Property-based fuzzing of the checkpoint's state reader (Issue 32): any `state.json` text,
//! valid or mutated, gives a state or an error, and a state that passes [`TrainState::check`]
//! can be resumed from (finite μ of the right length, a finite best score).

use coerce_net::train::{MuAdam, TrainState};
use proptest::prelude::*;
use std::path::Path;

/// A state.json, as the trainer writes it, with some values replaced by odd ones.
fn state_text() -> impl Strategy<Value = String> {
    let num = prop_oneof![
        any::<f64>().prop_map(|v| v.to_string()),
        Just("null".to_string()),
        Just("1e400".to_string()),
        Just("-1".to_string()),
        Just("[]".to_string()),
        Just("\"x\"".to_string()),
        (0u64..5).prop_map(|v| v.to_string()),
    ];
    (
        prop::collection::vec(num, 9),
        0usize..4,
        prop::option::of(0usize..200),
    )
        .prop_map(|(v, len, cut)| {
            let arr = |x: &str| format!("[{}]", vec![x; len].join(", "));
            let s = format!(
                "{{\"epoch\": {}, \"best_val\": {}, \"best_epoch\": {}, \"log_mu\": {}, \"mu_m\": {}, \"mu_v\": {}, \"mu_t\": {}}}",
                v[0], v[1], v[2], arr(&v[3]), arr(&v[4]), arr(&v[5]), v[6]
            );
            match cut {
                Some(c) if c < s.len() => s[..c].to_string(),
                _ => s,
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 4096, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn state_reader_never_panics_and_checked_states_are_usable(text in state_text()) {
        let Ok(st) = serde_json::from_str::<TrainState>(&text) else { return Ok(()) };
        for n_mu in [1, 2] {
            if st.check(n_mu, false, Path::new("fuzz")).is_ok() {
                prop_assert_eq!(st.log_mu.len(), n_mu);
                prop_assert!(st.log_mu.iter().all(|v| v.is_finite()));
                prop_assert!(st.epoch == 0 || st.best_val.is_finite());
            }
        }
    }
}

#[test]
fn empty_mu_vector_is_refused_with_the_file_named() {
    let st = TrainState {
        epoch: 3,
        best_val: 7.5,
        best_epoch: 2,
        log_mu: vec![],
        mu_adam: MuAdam::new(0),
    };
    let e = st
        .check(1, false, Path::new("run/checkpoint"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("run/checkpoint") && e.contains("0 values of log μ"),
        "{e}"
    );
}
