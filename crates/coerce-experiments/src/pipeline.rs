//! The whole pipeline of `coerce demo` and `coerce reproduce`: the data set, the baseline,
//! the prior runs of the [`Plan`], their evaluation (through the [`cache`](crate::cache)),
//! and the [`report`](crate::report). Every stage resumes from what the output folder holds.
//!
//! The demo runs it on the built-in small preset in a few minutes on two cores: the `demo`
//! data set (coarse shirt, 40 / 10 / 10 simulated samples), a baseline network, networks
//! trained with the inextensibility prior and the quasistatic prior (fixed and learned μ),
//! their evaluation, and a report folder with the analogues of Tables 1, 3 and 4 and stretch
//! colour maps (Figs. 4 and 8). `reproduce` runs every variant of the paper's tables (μ = 1,
//! 0.1, 0.01 postprocess-only and trained, learned μ from each, per-vertex μ_i) on the `demo`
//! or `paper` preset, adds the μ sweep (Fig. 7) and the μ_i heat map (Fig. 10).

use crate::cache::evaluate_cached;
use crate::evaluate::{Output, Row};
use crate::plan::{Families, Plan, RunKey, Schedule};
use crate::runs::{load_finished, train_into, Init};
use crate::{report, ExperimentError, Progress, Result};
use coerce_net::train::{Mode, Trainer};
use coerce_physics::Mu;
use coerce_sim::data::{self, DataSet, DataSpec, GenerateOptions, SplitName};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

/// What a pipeline runs.
#[derive(Clone, Debug)]
pub struct PipelineOptions {
    /// Output folder: data set, runs, report (reused when run again).
    pub out: PathBuf,
    /// The data set.
    pub spec: DataSpec,
    /// Epochs and batch size of the runs.
    pub schedule: Schedule,
    /// The μ of the report's quasistatic postprocess and fixed-μ run (the demo's `--mu`).
    pub mu: f64,
    /// Every variant of Tables 1 and 3 and Figs. 7 and 10 (`reproduce`), or the demo's runs.
    pub full: bool,
    /// The families of prior runs.
    pub families: Families,
    /// The splits evaluated (all when empty).
    pub splits: Vec<SplitName>,
    /// Simulate and train nothing: report on what the folder holds.
    pub report_only: bool,
}

/// A trained run with its evaluation rows.
pub struct TrainedRun {
    /// Which run.
    pub key: RunKey,
    /// Its name in the report.
    pub name: String,
    /// Its trainer, best weights loaded.
    pub trainer: Trainer,
    /// Its evaluation.
    pub rows: Vec<Row>,
}

/// The evaluated runs: the baseline first, then the prior runs present; and the baseline's
/// quasistatic postprocess at each μ of Table 3.
pub struct Evaluated {
    /// The runs.
    pub runs: Vec<TrainedRun>,
    /// `(μ, rows)` of the baseline's quasistatic postprocess.
    pub post_only: Vec<(f64, Vec<Row>)>,
}

impl Evaluated {
    /// The run of `key`, if present.
    pub fn find(&self, key: RunKey) -> Option<&TrainedRun> {
        self.runs.iter().find(|r| r.key == key)
    }
}

/// Runs the pipeline; returns the path of `report.md`.
pub fn run(opts: &PipelineOptions, progress: &dyn Progress) -> Result<PathBuf> {
    let t0 = Instant::now();
    std::fs::create_dir_all(&opts.out).map_err(|e| ExperimentError::io(&opts.out, e))?;
    let (ds, dd) = data_stage(opts, progress)?;
    let trained = train_stage(opts, (&ds, &dd), progress)?;
    progress.note("[4/5] evaluating");
    let ev = evaluate_stage(opts, trained, progress)?;
    progress.note("[5/5] writing the report");
    let path = report::write(opts, &ds, &ev, t0)?;
    progress.note(&format!(
        "done in {:.0} s: {}",
        t0.elapsed().as_secs_f64(),
        path.display()
    ));
    Ok(path)
}

/// `[1/5]`: the data set, simulated (resuming) or, with `report_only`, loaded.
fn data_stage(opts: &PipelineOptions, progress: &dyn Progress) -> Result<(Arc<DataSet>, PathBuf)> {
    let (spec, dd) = (&opts.spec, opts.out.join("data"));
    if opts.report_only {
        progress.note(&format!(
            "[1/5] loading the data set {} (--report-only)",
            dd.display()
        ));
        let ds = DataSet::load(&dd).map_err(|e| {
            ExperimentError::Input(format!(
                "--report-only needs the data set in {}: {e}",
                dd.display()
            ))
        })?;
        if ds.meta.spec != *spec {
            return Err(ExperimentError::Input(format!(
                "{} holds another data set than the preset's ({:?} against {:?})",
                dd.display(),
                ds.meta.spec,
                spec
            )));
        }
        return Ok((Arc::new(ds), dd));
    }
    progress.note(&format!(
        "[1/5] simulating the data set ({} / {} / {} samples of the {} shirt) into {}",
        spec.train,
        spec.val,
        spec.test,
        spec.garment,
        dd.display()
    ));
    let rep = data::generate(&dd, spec, GenerateOptions::default(), &|d, n| {
        if d % 10 == 0 || d == n {
            progress.note(&format!("      {d}/{n} samples"));
        }
    })?;
    data::merge(&dd)?;
    progress.note(&format!(
        "      {} simulated, {} reused, {} rejected and redone ({:.0} s)",
        rep.simulated, rep.skipped, rep.rejected, rep.seconds
    ));
    Ok((Arc::new(DataSet::load(&dd)?), dd))
}

/// `[2/5]` and `[3/5]`: the baseline and the plan's prior runs, trained (resuming) or, with
/// `report_only`, loaded where finished. The baseline is first.
fn train_stage(
    opts: &PipelineOptions,
    data: (&Arc<DataSet>, &Path),
    progress: &dyn Progress,
) -> Result<Vec<(RunKey, Trainer)>> {
    let verb = if opts.report_only {
        "loading"
    } else {
        "training"
    };
    let s = &opts.schedule;
    progress.note(&format!(
        "[2/5] {verb} the baseline network ({} epochs)",
        s.epochs
    ));
    let base_dir = opts.out.join("runs").join("baseline");
    let base = one_run(opts, RunKey::Baseline, data, None, progress)?.ok_or_else(|| {
        ExperimentError::Input(format!(
            "--report-only needs a finished baseline run in {}",
            base_dir.display()
        ))
    })?;
    progress.note(&format!(
        "[3/5] {verb} the physics-prior runs ({} epochs each, from the baseline)",
        s.prior_epochs
    ));
    let mut trained = vec![(RunKey::Baseline, base)];
    for key in Plan::new(opts.full, opts.mu, opts.families).runs {
        if let Some(t) = one_run(opts, key, data, Some(&trained[0].1), progress)? {
            trained.push((key, t));
        }
    }
    Ok(trained)
}

/// One run: trained from `init` into `OUT/runs/KEY`, or with `report_only` loaded when
/// finished (`None` when not, reported as left out).
fn one_run(
    opts: &PipelineOptions,
    key: RunKey,
    data: (&Arc<DataSet>, &Path),
    init: Option<&Trainer>,
    progress: &dyn Progress,
) -> Result<Option<Trainer>> {
    let (name, dir) = (key.label(), opts.out.join("runs").join(key.folder()));
    let cfg = opts.schedule.config(key);
    if opts.report_only {
        let t = match load_finished(cfg, data.0, &dir)? {
            Ok(t) => t,
            Err(why) => {
                progress.note(&format!("      {name}: {why}, left out"));
                return Ok(None);
            }
        };
        progress.note(&format!(
            "      {name}: best validation SqrtMSE {:.2} mm at epoch {} (reused)",
            t.state.best_val, t.state.best_epoch
        ));
        return Ok(Some(t));
    }
    let start = Instant::now();
    let epochs = cfg.epochs;
    let init = init.map_or(Init::Fresh, Init::From);
    let mut on_epoch = |log: &coerce_net::train::EpochLog| {
        let its = if log.mean_iterations > 0.0 {
            format!(", {:.1} solver iterations per example", log.mean_iterations)
        } else {
            String::new()
        };
        progress.note(&format!(
            "      {name}: epoch {}/{epochs}, val SqrtMSE {:.2} mm ({:.0} s{its})",
            log.epoch, log.val_sqrt_mse_mm, log.seconds
        ));
    };
    let t = train_into(cfg, data, &dir, init, &mut on_epoch, progress)?;
    progress.note(&format!(
        "      {name}: best validation SqrtMSE {:.2} mm at epoch {} ({:.0} s)",
        t.state.best_val,
        t.state.best_epoch,
        start.elapsed().as_secs_f64()
    ));
    Ok(Some(t))
}

/// `[4/5]`: the rows the report reads (each postprocess is one solve per example), through
/// each run folder's cache.
fn evaluate_stage(
    opts: &PipelineOptions,
    trained: Vec<(RunKey, Trainer)>,
    progress: &dyn Progress,
) -> Result<Evaluated> {
    let runs_dir = opts.out.join("runs");
    let f = opts.families;
    let mut runs = Vec::new();
    for (key, t) in trained {
        let (mu, outputs) = match t.cfg.mode {
            Mode::Baseline => {
                let mut o = vec![Output::Network];
                if f.inextensible {
                    o.push(Output::Inextensible);
                }
                if f.quasistatic {
                    o.push(Output::Quasistatic);
                }
                (Mu::Global(opts.mu), o)
            }
            Mode::Inextensible => (
                Mu::Global(opts.mu),
                vec![Output::Network, Output::Inextensible],
            ),
            Mode::Quasistatic => (t.mu(), vec![Output::Network, Output::Quasistatic]),
        };
        let dir = runs_dir.join(key.folder());
        let rows = evaluate_cached(&t, (&dir, "report"), &mu, &outputs, &opts.splits, progress)?;
        progress.note(&format!("      {}: evaluated", key.label()));
        runs.push(TrainedRun {
            key,
            name: key.label(),
            trainer: t,
            rows,
        });
    }
    // the baseline with the quasistatic postprocess at every μ of the table
    let mut post_only = Vec::new();
    let plan = Plan::new(opts.full, opts.mu, f);
    for &m in &plan.postprocess_mus {
        let rows = if m == opts.mu {
            runs[0].rows.clone()
        } else {
            let (dir, tag) = (runs_dir.join("baseline"), format!("quasistatic-mu{m}"));
            let out = [Output::Quasistatic];
            let trainer = &runs[0].trainer;
            evaluate_cached(
                trainer,
                (&dir, &tag),
                &Mu::Global(m),
                &out,
                &opts.splits,
                progress,
            )?
        };
        progress.note(&format!(
            "      baseline + quasistatic postprocess (μ = {m}): evaluated"
        ));
        post_only.push((m, rows));
    }
    Ok(Evaluated { runs, post_only })
}
