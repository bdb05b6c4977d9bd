//! The evaluation cache of a run folder: the rows an earlier evaluation saved in
//! `RUN/eval_{tag}.json`, reused when they belong to the same best checkpoint, μ and outputs
//! (so a stopped `reproduce` does not evaluate again what it already has). It is per split: a
//! call that asks for more splits than the file holds evaluates only the missing ones and adds
//! them to the file.

use crate::evaluate::{evaluate_splits, Output, Row};
use crate::files::write_json;
use crate::{Progress, Result};
use coerce_net::train::Trainer;
use coerce_physics::Mu;
use coerce_sim::data::SplitName;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// What cached rows were computed from.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct EvalKey {
    /// The best checkpoint's epoch…
    pub best_epoch: usize,
    /// …and the bits of its validation score.
    pub best_val_bits: u64,
    /// A fingerprint of the μ of the quasistatic postprocess (its exact printed form).
    pub mu: String,
    /// The outputs evaluated.
    pub outputs: Vec<Output>,
}

impl EvalKey {
    /// The key of an evaluation of `t`'s best checkpoint with `mu` and `outputs`.
    pub fn of(t: &Trainer, mu: &Mu, outputs: &[Output]) -> EvalKey {
        EvalKey {
            best_epoch: t.state.best_epoch,
            best_val_bits: t.state.best_val.to_bits(),
            // f64's Debug form round-trips, so equal strings mean equal μ
            mu: coerce_sim::data::fingerprint(&format!("{mu:?}")),
            outputs: outputs.to_vec(),
        }
    }
}

/// The contents of a cache file.
#[derive(Serialize, Deserialize)]
struct CachedRows {
    key: EvalKey,
    /// The splits the rows cover, in [`SplitName::ALL`] order.
    splits: Vec<SplitName>,
    rows: Vec<Row>,
}

/// The splits `cached` holds for `key` (none when it was computed from something else).
pub fn cached_splits(cached: Option<(&EvalKey, &[SplitName])>, key: &EvalKey) -> Vec<SplitName> {
    match cached {
        Some((k, splits)) if k == key => splits.to_vec(),
        _ => Vec::new(),
    }
}

/// [`evaluate_splits`] of `t` on `splits` (all when empty), through the cache
/// `dir/eval_{tag}.json` (see the module documentation).
pub fn evaluate_cached(
    t: &Trainer,
    (dir, tag): (&Path, &str),
    mu: &Mu,
    outputs: &[Output],
    splits: &[SplitName],
    progress: &dyn Progress,
) -> Result<Vec<Row>> {
    let wanted: Vec<SplitName> = SplitName::ALL
        .into_iter()
        .filter(|s| splits.is_empty() || splits.contains(s))
        .collect();
    let key = EvalKey::of(t, mu, outputs);
    let path = dir.join(format!("eval_{tag}.json"));
    let file = std::fs::read_to_string(&path)
        .ok()
        .and_then(|text| serde_json::from_str::<CachedRows>(&text).ok());
    let mut have = cached_splits(file.as_ref().map(|c| (&c.key, &c.splits[..])), &key);
    let mut rows = match file {
        Some(c) if !have.is_empty() => c.rows,
        _ => Vec::new(),
    };
    let missing: Vec<SplitName> = wanted
        .iter()
        .copied()
        .filter(|s| !have.contains(s))
        .collect();
    if !missing.is_empty() {
        rows.extend(evaluate_splits(t, mu, outputs, &missing, progress)?);
        have.extend(missing);
        have.sort();
        rows.sort_by_key(|r| r.split); // stable: outputs keep their order
        let cached = CachedRows {
            key,
            splits: have,
            rows: rows.clone(),
        };
        write_json(&path, &cached)?;
    }
    rows.retain(|r| wanted.contains(&r.split));
    Ok(rows)
}
