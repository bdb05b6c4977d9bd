//! `coerce eval`: SqrtMSE and MaxDist (mm) on the training, validation and test sets for the
//! network alone and followed by each postprocess, with stretching and compression energies
//! (Tables 1–4 of the paper), as Markdown, CSV and JSON.

use super::Terminal;
use coerce_experiments::evaluate::{csv, eval_markdown, evaluate_splits, run_mu, Output};
use coerce_experiments::files::write_together;
use coerce_experiments::runs::load_run;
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

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    let splits = super::splits(&a.split)?;
    let t = load_run(&a.run, a.data.as_deref())?;
    let mu = run_mu(&t, a.mu);
    let mut outputs = vec![Output::Network];
    if a.postprocess.is_empty() || a.postprocess.contains(&PostArg::Inextensible) {
        outputs.push(Output::Inextensible);
    }
    if a.postprocess.is_empty() || a.postprocess.contains(&PostArg::Quasistatic) {
        outputs.push(Output::Quasistatic);
    }
    let rows = evaluate_splits(&t, &mu, &outputs, &splits, &Terminal::default())?;
    let out = a.out.unwrap_or_else(|| a.run.clone());
    let md = eval_markdown(&a.run, &t, &mu, &rows);
    let json = serde_json::to_string_pretty(&rows)?;
    let (pm, pc, pj) = (
        out.join("eval.md"),
        out.join("eval.csv"),
        out.join("eval.json"),
    );
    let table = csv(&rows);
    write_together(&[
        (&pm, md.as_bytes()),
        (&pc, table.as_bytes()),
        (&pj, json.as_bytes()),
    ])?;
    print!("{md}");
    println!("wrote {}/eval.{{md,csv,json}}", out.display());
    Ok(())
}
