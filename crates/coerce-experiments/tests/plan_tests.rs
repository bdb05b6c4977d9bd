//! The typed plan, rows and cache keys keep the names on disk that earlier versions wrote
//! (run folders, eval.json fields), and the plan holds the runs of Tables 1 and 3.

use coerce_experiments::cache::{cached_splits, EvalKey};
use coerce_experiments::evaluate::{Output, Row};
use coerce_experiments::plan::{Families, Plan, RunKey, Schedule};
use coerce_net::train::{Mode, MuLearning};
use coerce_sim::data::SplitName;

#[test]
fn run_folders_keep_the_names_earlier_versions_wrote() {
    let names: Vec<String> = Plan::new(true, 0.1, Families::ALL)
        .runs
        .iter()
        .map(|k| k.folder())
        .collect();
    assert_eq!(
        names,
        [
            "inextensible",
            "quasistatic-mu1",
            "quasistatic-mu0.1",
            "quasistatic-mu0.01",
            "quasistatic-learn-mu-from1",
            "quasistatic-learn-mu-from0.1",
            "quasistatic-learn-mu-from0.01",
            "quasistatic-learn-mu-per-vertex",
        ]
    );
    assert_eq!(RunKey::Baseline.folder(), "baseline");
}

#[test]
fn the_demo_plan_trains_one_run_of_each_kind_and_families_filter_it() {
    let demo = Plan::new(false, 0.3, Families::ALL);
    assert_eq!(
        demo.runs,
        [
            RunKey::Inextensible,
            RunKey::Quasistatic { mu: 0.3 },
            RunKey::LearnedMu { from: 1.0 },
        ]
    );
    assert_eq!(demo.postprocess_mus, [0.3]);
    let only = Families::from_names(&["inextensible".to_string()]).unwrap();
    let p = Plan::new(true, 0.1, only);
    assert_eq!(p.runs, [RunKey::Inextensible]);
    assert!(p.postprocess_mus.is_empty());
    assert!(Families::from_names(&["quasi".to_string()]).is_err());
}

#[test]
fn prior_runs_fine_tune_with_their_mode_and_mu() {
    let s = Schedule {
        epochs: 30,
        prior_epochs: 2,
        batch_size: 16,
    };
    let c = s.config(RunKey::LearnedMuPerVertex);
    assert_eq!(
        (c.mode, c.learn_mu, c.mu),
        (Mode::Quasistatic, MuLearning::PerVertex, 0.1)
    );
    assert_eq!((c.epochs, c.lr, c.batch_size), (2, 3e-4, 16));
    let b = s.config(RunKey::Baseline);
    assert_eq!((b.mode, b.epochs, b.lr), (Mode::Baseline, 30, 1e-3));
    assert_eq!(
        RunKey::Quasistatic { mu: 0.01 }.label(),
        "quasistatic μ = 0.01"
    );
}

#[test]
fn evaluation_rows_serialize_with_the_names_of_eval_json() {
    let row = Row {
        split: SplitName::Val,
        output: Output::Inextensible,
        sqrt_mse_mm: 1.0,
        max_dist_mm: 2.0,
        stretching: 0.0,
        compression: 0.0,
        stretching_error: 0.0,
        compression_error: 0.0,
        gt_stretching: 0.0,
        gt_compression: 0.0,
        solver_failures: 0,
        failed_examples: Vec::new(),
    };
    let v = serde_json::to_value(&row).unwrap();
    assert_eq!(v["split"], "val");
    assert_eq!(v["output"], "network + inextensible");
    assert!(v.get("failed_examples").is_none());
    let back: Row = serde_json::from_value(v).unwrap();
    assert_eq!(
        (back.split, back.output),
        (SplitName::Val, Output::Inextensible)
    );
}

#[test]
fn cached_rows_serve_only_the_key_they_were_computed_for() {
    let key = EvalKey {
        best_epoch: 2,
        best_val_bits: 7.5f64.to_bits(),
        mu: "06cdc921a6cb3cb9".into(),
        outputs: vec![Output::Network],
    };
    let held = [SplitName::Val, SplitName::Test];
    assert_eq!(cached_splits(Some((&key, &held)), &key), held);
    let other = EvalKey {
        best_epoch: 3,
        ..key.clone()
    };
    assert!(cached_splits(Some((&other, &held)), &key).is_empty());
    let more = EvalKey {
        outputs: vec![Output::Network, Output::Quasistatic],
        ..key.clone()
    };
    assert!(cached_splits(Some((&more, &held)), &key).is_empty());
    assert!(cached_splits(None, &key).is_empty());
}
