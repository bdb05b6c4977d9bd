//! Checkpoints: the run folder's `config.json`, `checkpoint/` (weights, optimizer state,
//! training state, warm starts) and `best/` (the best weights), each written beside the old
//! one and swapped in by renames; and resuming from them.

use super::{io, TrainConfig, TrainState, Trainer};
use crate::prior::WarmStarts;
use crate::{NetError, Result};
use burn::module::Module;
use burn::optim::{AdamConfig, OptimizerRecord};
use burn::store::ModuleRecord;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Which saved weights to load.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Checkpoint {
    /// `checkpoint/`: the last epoch's weights, optimizer state, training state and warm
    /// starts, to continue training (the configuration must match the saved one).
    Latest,
    /// `best/`: the weights of the best validation epoch, for evaluation and prediction
    /// (only the network shape must match).
    Best,
}

impl Checkpoint {
    fn folder(self) -> &'static str {
        match self {
            Checkpoint::Latest => "checkpoint",
            Checkpoint::Best => "best",
        }
    }
}

impl Trainer {
    /// Writes `dir/config.json`, `dir/checkpoint/` (swapped in atomically), `dir/best/` when
    /// `better`, and appends the epoch to `dir/log.jsonl`.
    pub(crate) fn checkpoint(&self, dir: &Path, better: bool, log: &super::EpochLog) -> Result<()> {
        std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
        write_json(&dir.join("config.json"), &self.cfg)?;
        let extra = serde_json::json!({ "sigma": self.sigma });
        write_json(&dir.join("normalization.json"), &extra)?;
        if better {
            self.save(dir, Checkpoint::Best)?;
        }
        self.save(dir, Checkpoint::Latest)?;
        // the log is rewritten whole (atomically) from the previous lines up to this epoch
        let lp = dir.join("log.jsonl");
        let mut lines: Vec<String> = std::fs::read_to_string(&lp)
            .unwrap_or_default()
            .lines()
            .filter(|l| {
                serde_json::from_str::<super::EpochLog>(l).is_ok_and(|e| e.epoch < log.epoch)
            })
            .map(str::to_string)
            .collect();
        lines.push(serde_json::to_string(log).map_err(|e| io(&lp, e))?);
        coerce_mesh::obj::write_atomic(&lp, (lines.join("\n") + "\n").as_bytes())
            .map_err(|e| io(&lp, e))
    }

    /// Writes one of the saved folders into a temporary one, then swaps it in by renames.
    fn save(&self, dir: &Path, which: Checkpoint) -> Result<()> {
        let name = which.folder();
        let latest = which == Checkpoint::Latest;
        let tmp = dir.join(format!(".{name}.tmp"));
        let _ = std::fs::remove_dir_all(&tmp);
        std::fs::create_dir_all(&tmp).map_err(|e| io(&tmp, e))?;
        self.model
            .clone()
            .save_file(tmp.join("model.bpk"))
            .map_err(|e| io(&tmp, format!("{e:?}")))?;
        if latest {
            self.optim
                .to_record()
                .save(tmp.join("optim.bpk"))
                .map_err(|e| io(&tmp, format!("{e:?}")))?;
        }
        write_json(&tmp.join("state.json"), &self.state)?;
        if latest && self.keeps_warm_starts() {
            self.warm_train.write(&tmp.join("warm_train.bin"))?;
            self.warm_val.write(&tmp.join("warm_val.bin"))?;
        }
        Manifest::of(&tmp, self.data.fingerprint())?.write(&tmp)?;
        let fin = dir.join(name);
        let old = dir.join(format!(".{name}.old"));
        let _ = std::fs::remove_dir_all(&old);
        if fin.exists() {
            std::fs::rename(&fin, &old).map_err(|e| io(&fin, e))?;
        }
        std::fs::rename(&tmp, &fin).map_err(|e| io(&fin, e))?;
        let _ = std::fs::remove_dir_all(&old);
        Ok(())
    }

    /// Resumes from `dir/checkpoint` ([`Checkpoint::Latest`]: weights, optimizer state,
    /// epoch, μ and warm starts; the run's configuration must match the saved one but for
    /// the number of epochs) or `dir/best` ([`Checkpoint::Best`]: weights and state; only the
    /// network shape must match).
    pub fn resume(&mut self, dir: &Path, which: Checkpoint) -> Result<()> {
        let saved: TrainConfig = read_json(&dir.join("config.json"))?;
        let latest = which == Checkpoint::Latest;
        if !latest && saved.net != self.cfg.net {
            return Err(NetError::Input(format!(
                "{}: saved network {:?} differs from {:?}",
                dir.display(),
                saved.net,
                self.cfg.net
            )));
        }
        let same = TrainConfig {
            epochs: self.cfg.epochs,
            ..saved
        } == self.cfg;
        if latest && !same {
            return Err(NetError::Input(format!(
                "{} was trained with another configuration; use a new --out or the same options",
                dir.display()
            )));
        }
        let c = dir.join(which.folder());
        if !c.join("state.json").exists() {
            return Err(NetError::Checkpoint {
                path: c.display().to_string(),
                msg: "no saved state (state.json) here".into(),
            });
        }
        let fp = self.data.fingerprint();
        Manifest::check(&c, latest.then_some(fp.as_str()))?;
        let state: TrainState = read_json(&c.join("state.json"))?;
        state.check(self.state.log_mu.len(), which == Checkpoint::Best, &c)?;
        let rec = ModuleRecord::load(c.join("model.bpk")).map_err(|e| io(&c, format!("{e:?}")))?;
        self.model = self
            .model
            .clone()
            .try_load_record(rec)
            .map_err(|e| io(&c, format!("{e:?}")))?;
        if latest {
            let o =
                OptimizerRecord::load(c.join("optim.bpk")).map_err(|e| io(&c, format!("{e:?}")))?;
            self.optim =
                std::mem::replace(&mut self.optim, AdamConfig::new().init()).load_record(o);
        }
        self.state = state;
        if latest && self.keeps_warm_starts() {
            self.read_warm_starts(&c)?;
        }
        Ok(())
    }

    /// The kept solutions of a checkpoint folder (checkpoints from before warm starts have
    /// none: the next solves start cold).
    fn read_warm_starts(&mut self, c: &Path) -> Result<()> {
        let len = 3 * self.n();
        for (name, split, slot) in [
            ("warm_train.bin", 0, &mut self.warm_train),
            ("warm_val.bin", 1, &mut self.warm_val),
        ] {
            let p = c.join(name);
            if p.exists() {
                let count = self.data.splits.get(split).map_or(0, |s| s.len);
                *slot = WarmStarts::read(&p, count, len)?;
            }
        }
        Ok(())
    }

    /// Whether this run keeps (and checkpoints) warm starts.
    fn keeps_warm_starts(&self) -> bool {
        self.cfg.warm_start && self.prior.takes_warm_starts()
    }

    /// Completes a save that a crash interrupted between its two renames (the old folder moved
    /// aside, the new one not yet in place): the old folder is put back, and resuming redoes
    /// the epoch it was saving. Nothing happens when no save was interrupted.
    pub fn recover_interrupted_save(dir: &Path) -> Result<()> {
        for which in [Checkpoint::Latest, Checkpoint::Best] {
            let name = which.folder();
            let (fin, old) = (dir.join(name), dir.join(format!(".{name}.old")));
            if !fin.exists() && old.join("state.json").exists() {
                std::fs::rename(&old, &fin).map_err(|e| io(&fin, e))?;
            }
        }
        Ok(())
    }

    /// Whether `dir` holds a checkpoint to resume from.
    pub fn has_checkpoint(dir: &Path) -> bool {
        dir.join("checkpoint/state.json").exists()
    }
}

/// `manifest.json` of a saved folder: the SHA-256 of every other file in it and the
/// fingerprint of the data set it was trained on. Resuming checks both, so a corrupted file,
/// a file copied in from another run or another `--data` is refused instead of loaded.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
struct Manifest {
    /// The data set's fingerprint ([`coerce_sim::data::DataSet::fingerprint`]).
    data: String,
    /// File name → SHA-256 (hex).
    files: std::collections::BTreeMap<String, String>,
}

impl Manifest {
    /// The manifest of the files now in folder `c`.
    fn of(c: &Path, data: String) -> Result<Manifest> {
        let mut files = std::collections::BTreeMap::new();
        for e in std::fs::read_dir(c).map_err(|e| io(c, e))? {
            let e = e.map_err(|e| io(c, e))?;
            let name = e.file_name().to_string_lossy().to_string();
            if name == "manifest.json" || name.starts_with('.') {
                continue;
            }
            let sha = coerce_mesh::files::sha256_file(&e.path()).map_err(|e| io(c, e))?;
            files.insert(name, sha);
        }
        Ok(Manifest { data, files })
    }

    fn write(&self, c: &Path) -> Result<()> {
        write_json(&c.join("manifest.json"), self)
    }

    /// Checks folder `c` against its manifest, and with `data` the data set it was trained on
    /// (folders saved before manifests have none and are taken as they are).
    fn check(c: &Path, data: Option<&str>) -> Result<()> {
        let mp = c.join("manifest.json");
        if !mp.exists() {
            return Ok(());
        }
        let bad = |msg: String| NetError::Checkpoint {
            path: c.display().to_string(),
            msg,
        };
        let saved: Manifest = read_json(&mp)?;
        if let Some(data) = data.filter(|d| *d != saved.data) {
            return Err(bad(format!(
                "trained on another data set (fingerprint {} here, {data} given); use the run's own --data, or a new --out",
                saved.data
            )));
        }
        let now = Manifest::of(c, String::new())?;
        for (name, sha) in &saved.files {
            match now.files.get(name) {
                None => return Err(bad(format!("{name} is missing"))),
                Some(s) if s != sha => {
                    return Err(bad(format!(
                        "{name} is not the file saved with this checkpoint (corrupted or replaced); start over with --restart or restore it"
                    )))
                }
                _ => {}
            }
        }
        Ok(())
    }
}

fn write_json<T: Serialize>(p: &Path, v: &T) -> Result<()> {
    let s = serde_json::to_string_pretty(v).map_err(|e| io(p, e))?;
    coerce_mesh::obj::write_atomic(p, s.as_bytes()).map_err(|e| io(p, e))
}

/// Reads a JSON file.
pub fn read_json<T: for<'de> Deserialize<'de>>(p: &Path) -> Result<T> {
    let s = std::fs::read_to_string(p).map_err(|e| io(p, e))?;
    serde_json::from_str(&s).map_err(|e| io(p, e))
}

/// The run folder layout: where a run's files are.
pub fn run_file(dir: &Path, name: &str) -> PathBuf {
    dir.join(name)
}
