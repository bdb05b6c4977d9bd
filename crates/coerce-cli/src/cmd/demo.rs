//! `coerce demo` and `coerce reproduce`: the whole pipeline
//! ([`coerce_experiments::pipeline`]) on the built-in small preset, or every variant of the
//! paper's tables on the `paper` or `demo` preset.

use super::Terminal;
use coerce_experiments::pipeline::{self, PipelineOptions};
use coerce_experiments::plan::{Families, Schedule};
use coerce_sim::data::DataSpec;
use std::path::PathBuf;

/// Arguments of `coerce reproduce`.
#[derive(clap::Args)]
pub struct ReproduceArgs {
    /// Data-set preset: `paper` (the paper's shirt, 1000 / 200 / 200) or `demo`.
    #[arg(long, default_value = "paper")]
    preset: String,
    /// Training samples (the paper's Table 2 uses 8000).
    #[arg(long)]
    train: Option<usize>,
    /// Output folder (data set, runs, report; reused when run again).
    #[arg(long, default_value = "results")]
    out: PathBuf,
    /// Epochs of the baseline network.
    #[arg(long, default_value_t = 30)]
    epochs: usize,
    /// Epochs of each prior run (fine-tuned from the baseline).
    #[arg(long, default_value_t = 2)]
    prior_epochs: usize,
    /// Minibatch size of every run (the same as `coerce train`'s default, so a baseline
    /// trained with `coerce train` can be put in `OUT/runs/baseline` and reused).
    #[arg(long, default_value_t = 16)]
    batch_size: usize,
    /// Evaluate only these splits (comma-separated: train, val, test; default all). The
    /// tables show `–` for the others; the energies and figures need `test`. Evaluation is
    /// one solve per example and postprocess, so `--splits test` cuts it by 7× on the
    /// `paper` preset.
    #[arg(long, value_delimiter = ',')]
    splits: Vec<String>,
    /// Simulate and train nothing: report on the data set and the runs already in OUT (the
    /// baseline must be there, trained to the end). Runs that are missing or unfinished are
    /// left out of the tables and figures; evaluations are still done (and saved) as needed.
    /// For a reproduction spread over several sittings, or runs trained elsewhere with `coerce
    /// train` into `OUT/runs/KEY`.
    #[arg(long)]
    report_only: bool,
    /// Train, evaluate and report only these families of prior runs (comma-separated:
    /// inextensible, quasistatic; default both); the baseline is always trained. `--only
    /// inextensible` trains no quasistatic run and evaluates no quasistatic postprocess
    /// except for the figures: with `--train 8000`, the analogue of the paper's Table 2.
    #[arg(long, value_delimiter = ',')]
    only: Vec<String>,
}

/// Runs `coerce reproduce`.
pub fn reproduce(a: ReproduceArgs) -> anyhow::Result<()> {
    let mut spec = DataSpec::preset(&a.preset)?;
    if let Some(n) = a.train {
        spec.train = n;
    }
    let opts = PipelineOptions {
        out: a.out,
        spec,
        schedule: Schedule {
            epochs: a.epochs,
            prior_epochs: a.prior_epochs,
            batch_size: a.batch_size,
        },
        mu: 0.1,
        full: true,
        families: Families::from_names(&a.only)?,
        splits: super::splits(&a.splits)?,
        report_only: a.report_only,
    };
    pipeline::run(&opts, &Terminal::default())?;
    Ok(())
}

/// Arguments of `coerce demo`.
#[derive(clap::Args)]
pub struct Args {
    /// Report folder (also holds the data set and the runs; reused when run again).
    #[arg(long, default_value = "demo_out")]
    out: PathBuf,
    /// Epochs of the baseline network.
    #[arg(long, default_value_t = 40)]
    epochs: usize,
    /// Epochs of each prior run (fine-tuned from the baseline).
    #[arg(long, default_value_t = 8)]
    prior_epochs: usize,
    /// μ of the fixed-μ quasistatic run.
    #[arg(long, default_value_t = 0.1)]
    mu: f64,
}

/// Runs `coerce demo`.
pub fn run(a: Args) -> anyhow::Result<()> {
    let opts = PipelineOptions {
        out: a.out,
        spec: DataSpec::demo(),
        schedule: Schedule {
            epochs: a.epochs,
            prior_epochs: a.prior_epochs,
            batch_size: 8,
        },
        mu: a.mu,
        full: false,
        families: Families::ALL,
        splits: Vec::new(),
        report_only: false,
    };
    pipeline::run(&opts, &Terminal::default())?;
    Ok(())
}
