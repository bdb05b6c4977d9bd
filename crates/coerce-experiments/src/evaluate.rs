//! Evaluation (Tables 1–4): SqrtMSE and MaxDist (mm) of a trained network alone and followed
//! by each postprocess, with the stretching and compression energies of the outputs, per split.

use crate::{ExperimentError, Progress, Result};
use coerce_net::prior::Prior;
use coerce_net::train::{errors, Mode, Trainer};
use coerce_physics::quasistatic::Material;
use coerce_physics::springs::SpringModel;
use coerce_physics::Mu;
use coerce_sim::data::{Split, SplitName};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// The outputs an evaluation can measure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Output {
    /// The network alone.
    #[serde(rename = "network")]
    Network,
    /// The network followed by the inextensibility postprocess (Eq. 1).
    #[serde(rename = "network + inextensible")]
    Inextensible,
    /// The network followed by the quasistatic postprocess (Sec. 5).
    #[serde(rename = "network + quasistatic")]
    Quasistatic,
}

impl Output {
    /// The row label: `network`, `network + inextensible`, `network + quasistatic`.
    pub fn label(self) -> &'static str {
        match self {
            Output::Network => "network",
            Output::Inextensible => "network + inextensible",
            Output::Quasistatic => "network + quasistatic",
        }
    }
}

impl std::fmt::Display for Output {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.label())
    }
}

/// One row of the evaluation: one output on one split.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Row {
    /// The split.
    pub split: SplitName,
    /// What is measured.
    pub output: Output,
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

/// The row of `output` on `split`, if evaluated.
pub fn find_row(rows: &[Row], split: SplitName, output: Output) -> Option<&Row> {
    rows.iter().find(|r| r.split == split && r.output == output)
}

/// The layers and the spring model an evaluation measures with.
struct Measures {
    springs: SpringModel,
    inext: Prior,
    qs: Prior,
}

impl Measures {
    fn of(t: &Trainer) -> Result<Measures> {
        let g = coerce_sim::data::garment(&t.data.meta.spec.garment, t.data.meta.spec.body)?;
        let topo = g.topology()?;
        let rest = g.rest_state(&topo)?;
        let masses = &t.data.masses;
        Ok(Measures {
            springs: SpringModel::new(&topo, &rest, masses, &Material::default())?,
            inext: Prior::inextensible(&topo, &rest, masses, t.cfg.eps)?,
            qs: Prior::default_quasistatic(&topo, &rest, masses)?,
        })
    }

    fn prior(&self, o: Output) -> Option<&Prior> {
        match o {
            Output::Network => None,
            Output::Inextensible => Some(&self.inext),
            Output::Quasistatic => Some(&self.qs),
        }
    }
}

/// The eight per-example figures summed into a [`Row`]: SqrtMSE, MaxDist, the output's
/// stretching and compression energies, their errors against the truth, the truth's.
type Figures = [f64; 8];

/// Evaluates a trained network on `splits` (all when empty) for the chosen outputs only (each
/// postprocess costs one solve per example, so a caller that needs one row saves the rest).
/// The quasistatic postprocess uses `mu`.
pub fn evaluate_splits(
    t: &Trainer,
    mu: &Mu,
    outputs: &[Output],
    splits: &[SplitName],
    progress: &dyn Progress,
) -> Result<Vec<Row>> {
    let wanted = |s: SplitName| splits.is_empty() || splits.contains(&s);
    let m = Measures::of(t)?;
    let total: usize = SplitName::ALL
        .into_iter()
        .filter(|&s| wanted(s))
        .map(|s| t.data.split(s).len)
        .sum::<usize>()
        * outputs.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let mut rows = Vec::new();
    for name in SplitName::ALL {
        let split = t.data.split(name);
        if split.len == 0 || !wanted(name) {
            continue;
        }
        let idx: Vec<usize> = (0..split.len).collect();
        let mut preds = Vec::new();
        for c in idx.chunks(32) {
            preds.extend(t.predict(split, c)?);
        }
        for &o in outputs {
            let what = format!("{name}: {o}");
            let outs: Vec<Result<Figures>> = preds
                .par_iter()
                .enumerate()
                .map(|(k, r)| {
                    let f = example_figures(&m, o, r, split, k, mu, t.n());
                    let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                    progress.advance(&what, d, total);
                    f
                })
                .collect();
            rows.push(summarize(name, o, outs, split.len)?);
        }
    }
    progress.finish();
    Ok(rows)
}

/// The figures of example `k` of `split` for output `o` of prediction `r`.
fn example_figures(
    m: &Measures,
    o: Output,
    r: &[f64],
    split: &Split,
    k: usize,
    mu: &Mu,
    n: usize,
) -> Result<Figures> {
    let x = match m.prior(o) {
        None => r.to_vec(),
        Some(p) => p.apply(r, mu)?,
    };
    let tgt = &split.r_t[3 * n * k..3 * n * (k + 1)];
    let (s, mx) = errors(&x, tgt);
    let e = m.springs.energy_terms(&x);
    let et = m.springs.energy_terms(tgt);
    Ok([
        s,
        mx,
        e.stretching,
        e.compression,
        (e.stretching - et.stretching).abs(),
        (e.compression - et.compression).abs(),
        et.stretching,
        et.compression,
    ])
}

/// The row of one output on one split: means over the examples whose solve succeeded.
fn summarize(name: SplitName, o: Output, outs: Vec<Result<Figures>>, len: usize) -> Result<Row> {
    let mut sum = [0.0; 8];
    let mut failed = Vec::new();
    for (k, f) in outs.into_iter().enumerate() {
        match f {
            Ok(f) => {
                for j in 0..8 {
                    sum[j] += f[j];
                }
            }
            Err(e) => {
                tracing::warn!("{name} example {k}: {o}: {e} (left out of the means)");
                failed.push((k, e.to_string()));
            }
        }
    }
    let failures = failed.len();
    if failures == len {
        return Err(ExperimentError::Input(format!(
            "{name}: {o}: the solver failed on every example"
        )));
    }
    let c = (len - failures) as f64;
    Ok(Row {
        split: name,
        output: o,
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
    })
}

/// Markdown table of rows.
pub fn markdown(rows: &[Row]) -> String {
    markdown_rows(rows.iter().map(|r| (r.output.label().to_string(), r)))
}

/// [`markdown`] of `(label, row)` pairs, the label in the output column.
pub fn markdown_rows<'a>(rows: impl IntoIterator<Item = (String, &'a Row)>) -> String {
    let mut s = String::from(
        "| split | output | SqrtMSE (mm) | MaxDist (mm) | stretching E (J) | compression E (J) | stretching error (J) | compression error (J) | solver failures |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for (label, r) in rows {
        s.push_str(&format!(
            "| {} | {} | {:.2} | {:.2} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {} |\n",
            r.split,
            label,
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

/// The μ of a run's quasistatic postprocess: `mu` when given, else the run's own (learned or
/// fixed) for a quasistatic run, else 1.
pub fn run_mu(t: &Trainer, mu: Option<f64>) -> Mu {
    match mu {
        Some(m) => Mu::Global(m),
        None if t.cfg.mode == Mode::Quasistatic => t.mu(),
        None => Mu::Global(1.0),
    }
}

/// The `eval.md` text of a run: its mode, the μ of the quasistatic postprocess, the table.
pub fn eval_markdown(run: &std::path::Path, t: &Trainer, mu: &Mu, rows: &[Row]) -> String {
    let mu_text = match mu {
        Mu::Global(m) => format!("{m}"),
        Mu::PerVertex(v) => format!(
            "per vertex (mean {:.4})",
            v.iter().sum::<f64>() / v.len() as f64
        ),
    };
    format!(
        "# Evaluation of {}\n\nMode {:?}, μ of the quasistatic postprocess {}.\n\n{}",
        run.display(),
        t.cfg.mode,
        mu_text,
        markdown(rows)
    )
}
