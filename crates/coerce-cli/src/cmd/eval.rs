//! `coerce eval`: SqrtMSE and MaxDist (mm) on the training, validation and test sets for the
//! network alone and followed by each postprocess, with stretching and compression energies
//! (Tables 1–4 of the paper), as Markdown, CSV and JSON.

use coerce_net::prior::Prior;
use coerce_net::train::{errors, Mode, Trainer};
use coerce_physics::springs::SpringModel;
use coerce_physics::Mu;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Arguments of `coerce eval`.
#[derive(clap::Args)]
pub struct Args {
    /// A run folder (`coerce train`).
    #[arg(long)]
    run: PathBuf,
    /// Data folder (default: the one the run was trained on).
    #[arg(long)]
    data: Option<PathBuf>,
    /// μ of the quasistatic postprocess (default: the run's, learned or fixed; 1 for runs
    /// without one).
    #[arg(long)]
    mu: Option<f64>,
    /// Where to write eval.md, eval.csv and eval.json (default: the run folder).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Postprocesses to measure besides the network alone (repeatable; default both). Each
    /// costs one solve per example: the quasistatic one takes seconds per `paper` prediction.
    #[arg(long, value_enum)]
    postprocess: Vec<PostArg>,
    /// Splits to evaluate (repeatable: train, val, test; default all).
    #[arg(long)]
    split: Vec<String>,
}

/// A postprocess named on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum PostArg {
    /// The inextensibility postprocess.
    Inextensible,
    /// The quasistatic postprocess.
    Quasistatic,
}

/// One row of the evaluation.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Row {
    /// train, val or test.
    pub split: String,
    /// What is measured: `network`, `network + inextensible`, `network + quasistatic`.
    pub output: String,
    /// Mean over examples of `sqrt(mean_i ‖r_i − r_T,i‖²)` (mm).
    pub sqrt_mse_mm: f64,
    /// Mean over examples of `max_i ‖r_i − r_T,i‖` (mm).
    pub max_dist_mm: f64,
    /// Mean stretching energy of the output (J).
    pub stretching: f64,
    /// Mean compression energy of the output (J).
    pub compression: f64,
    /// Mean |E_stretch − E_stretch,T| (J).
    pub stretching_error: f64,
    /// Mean |E_compress − E_compress,T| (J).
    pub compression_error: f64,
    /// Ground truth's mean stretching energy (J).
    pub gt_stretching: f64,
    /// Ground truth's mean compression energy (J).
    pub gt_compression: f64,
    /// Examples whose postprocess failed (left out of the means).
    pub solver_failures: usize,
    /// Which ones (indices in the split), with the solver's error.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub failed_examples: Vec<(usize, String)>,
}

/// The outputs `evaluate_outputs` can measure.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Output {
    /// The network alone.
    Network,
    /// The network followed by the inextensibility postprocess (Eq. 1).
    Inextensible,
    /// The network followed by the quasistatic postprocess (Sec. 5).
    Quasistatic,
}

impl Output {
    /// The row label (`Row::output`).
    pub fn label(self) -> &'static str {
        match self {
            Output::Network => "network",
            Output::Inextensible => "network + inextensible",
            Output::Quasistatic => "network + quasistatic",
        }
    }
}

/// Evaluates a trained network on the named splits (all when `splits` is empty) for the
/// chosen outputs only (each postprocess costs one solve per example, so a caller that needs
/// one row saves the rest).
pub fn evaluate_splits(
    t: &Trainer,
    mu: &Mu,
    outputs: &[Output],
    splits: &[String],
) -> anyhow::Result<Vec<Row>> {
    for s in splits {
        anyhow::ensure!(
            coerce_sim::data::SPLITS.contains(&s.as_str()),
            "unknown split {s:?} (train, val, test)"
        );
    }
    let wanted = |name: &str| splits.is_empty() || splits.iter().any(|s| s == name);
    let spec = &t.data.meta.spec;
    let g = coerce_sim::data::garment(&spec.garment)?;
    let topo = g.topology()?;
    let rest = g.rest_state(&topo)?;
    let masses = &t.data.masses;
    let springs = SpringModel::new(
        &topo,
        &rest,
        masses,
        &coerce_physics::quasistatic::Material::default(),
    )?;
    let inext = Prior::inextensible(&topo, &rest, masses, t.cfg.eps)?;
    let qs = Prior::quasistatic(&topo, &rest, masses)?;
    let n = t.n();
    let mut rows = Vec::new();
    let total: usize = t
        .data
        .splits
        .iter()
        .enumerate()
        .filter(|(si, _)| wanted(coerce_sim::data::SPLITS[*si]))
        .map(|(_, s)| s.len)
        .sum::<usize>()
        * outputs.len();
    let bar = indicatif::ProgressBar::new(total as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("      evaluating {bar:30} {pos}/{len} {msg}")
            .unwrap(),
    );
    for (si, split) in t.data.splits.iter().enumerate() {
        let name = coerce_sim::data::SPLITS[si];
        if split.len == 0 || !wanted(name) {
            continue;
        }
        let idx: Vec<usize> = (0..split.len).collect();
        let mut preds = Vec::new();
        for c in idx.chunks(32) {
            preds.extend(t.predict(split, c)?);
        }
        for &o in outputs {
            let label = o.label();
            bar.set_message(format!("{name}: {label}"));
            let prior = match o {
                Output::Network => None,
                Output::Inextensible => Some(&inext),
                Output::Quasistatic => Some(&qs),
            };
            let outs: Vec<anyhow::Result<[f64; 8]>> = preds
                .par_iter()
                .enumerate()
                .map(|(k, r)| {
                    let x = match prior {
                        None => r.clone(),
                        Some(p) => p.apply(r, mu)?,
                    };
                    bar.inc(1);
                    let tgt = &split.r_t[3 * n * k..3 * n * (k + 1)];
                    let (s, m) = errors(&x, tgt);
                    let e = springs.energy_terms(&x);
                    let et = springs.energy_terms(tgt);
                    Ok([
                        s,
                        m,
                        e.stretching,
                        e.compression,
                        (e.stretching - et.stretching).abs(),
                        (e.compression - et.compression).abs(),
                        et.stretching,
                        et.compression,
                    ])
                })
                .collect();
            let mut sum = [0.0; 8];
            let mut failed = Vec::new();
            for (k, o) in outs.into_iter().enumerate() {
                match o {
                    Ok(o) => {
                        for j in 0..8 {
                            sum[j] += o[j];
                        }
                    }
                    Err(e) => {
                        bar.suspend(|| {
                            eprintln!(
                                "      {name} example {k}: {label}: {e:#} (left out of the means)"
                            )
                        });
                        failed.push((k, format!("{e:#}")));
                    }
                }
            }
            let failures = failed.len();
            if failures == split.len {
                anyhow::bail!("{name}: {label}: the solver failed on every example");
            }
            let c = (split.len - failures) as f64;
            rows.push(Row {
                split: name.into(),
                output: label.into(),
                sqrt_mse_mm: 1e3 * sum[0] / c,
                max_dist_mm: 1e3 * sum[1] / c,
                stretching: sum[2] / c,
                compression: sum[3] / c,
                stretching_error: sum[4] / c,
                compression_error: sum[5] / c,
                gt_stretching: sum[6] / c,
                gt_compression: sum[7] / c,
                solver_failures: failures,
                failed_examples: failed,
            });
        }
    }
    bar.finish_and_clear();
    Ok(rows)
}

/// Markdown table of rows.
pub fn markdown(rows: &[Row]) -> String {
    let mut s = String::from(
        "| split | output | SqrtMSE (mm) | MaxDist (mm) | stretching E (J) | compression E (J) | stretching error (J) | compression error (J) | solver failures |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        s.push_str(&format!(
            "| {} | {} | {:.2} | {:.2} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {} |\n",
            r.split,
            r.output,
            r.sqrt_mse_mm,
            r.max_dist_mm,
            r.stretching,
            r.compression,
            r.stretching_error,
            r.compression_error,
            r.solver_failures
        ));
    }
    s
}

/// CSV of rows.
pub fn csv(rows: &[Row]) -> String {
    let mut s = String::from("split,output,sqrt_mse_mm,max_dist_mm,stretching,compression,stretching_error,compression_error,gt_stretching,gt_compression,solver_failures\n");
    for r in rows {
        s.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{}\n",
            r.split,
            r.output,
            r.sqrt_mse_mm,
            r.max_dist_mm,
            r.stretching,
            r.compression,
            r.stretching_error,
            r.compression_error,
            r.gt_stretching,
            r.gt_compression,
            r.solver_failures
        ));
    }
    s
}

/// The μ of a run's quasistatic postprocess.
pub fn run_mu(t: &Trainer, mu: Option<f64>) -> Mu {
    match mu {
        Some(m) => Mu::Global(m),
        None if t.cfg.mode == Mode::Quasistatic => t.mu(),
        None => Mu::Global(1.0),
    }
}

pub fn run(a: Args) -> anyhow::Result<()> {
    let t = super::train::load_run_with(&a.run, a.data.as_deref())?;
    let mu = run_mu(&t, a.mu);
    let mut outputs = vec![Output::Network];
    if a.postprocess.is_empty() || a.postprocess.contains(&PostArg::Inextensible) {
        outputs.push(Output::Inextensible);
    }
    if a.postprocess.is_empty() || a.postprocess.contains(&PostArg::Quasistatic) {
        outputs.push(Output::Quasistatic);
    }
    let rows = evaluate_splits(&t, &mu, &outputs, &a.split)?;
    let out = a.out.unwrap_or_else(|| a.run.clone());
    let md = format!(
        "# Evaluation of {}\n\nMode {:?}, μ of the quasistatic postprocess {}.\n\n{}",
        a.run.display(),
        t.cfg.mode,
        match &mu {
            Mu::Global(m) => format!("{m}"),
            Mu::PerVertex(v) => format!(
                "per vertex (mean {:.4})",
                v.iter().sum::<f64>() / v.len() as f64
            ),
        },
        markdown(&rows)
    );
    super::write_text(&out.join("eval.md"), &md)?;
    super::write_text(&out.join("eval.csv"), &csv(&rows))?;
    super::write_text(
        &out.join("eval.json"),
        &serde_json::to_string_pretty(&rows)?,
    )?;
    print!("{md}");
    println!("wrote {}/eval.{{md,csv,json}}", out.display());
    Ok(())
}
