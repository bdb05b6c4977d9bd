//! The report of a pipeline, `report.md` with its figures: the analogues of Tables 1 (or 2),
//! 3 and 4, the energies before and after the postprocesses (Figs. 5 and 9), and the
//! figures of the first test sample ([`figures`]: Figs. 4, 7, 8 and 10); the same as
//! `report.html` with an interactive 3D view of test samples ([`html`]).

pub mod figures;
pub mod html;

use crate::evaluate::{find_row, markdown_rows, Output, Row};
use crate::files::write_text;
use crate::pipeline::{Evaluated, PipelineOptions, TrainedRun};
use crate::plan::RunKey;
use crate::Result;
use coerce_sim::data::{DataSet, SplitName};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

/// One line of a table: its label, the rows it reads and the output it shows.
type Line<'a> = (String, &'a [Row], Output);

/// Writes `OUT/report.md` with its figures, and `OUT/report.html`; returns the markdown's
/// path.
pub fn write(opts: &PipelineOptions, ds: &DataSet, ev: &Evaluated, t0: Instant) -> Result<PathBuf> {
    let mut md = header(opts, ds);
    let f = opts.families;
    if f.inextensible {
        let title = if opts.spec.train >= 8000 {
            "Inextensibility (the analogue of Table 2: 8000 training examples)"
        } else {
            "Inextensibility (the analogue of Table 1)"
        };
        table(&mut md, title, &inextensibility_lines(ev));
    }
    if f.quasistatic {
        table(
            &mut md,
            "Quasistatic (the analogue of Table 3)",
            &quasistatic_lines(ev),
        );
    }
    energies(&mut md, ev);
    energy_charts(&mut md, opts, ev)?;
    figures::first_test_sample(&mut md, opts, ds, ev)?;
    let _ = writeln!(
        md,
        "Total time {:.0} s (runs and data reused from earlier calls count as their load time).",
        t0.elapsed().as_secs_f64()
    );
    let path = opts.out.join("report.md");
    write_text(&path, &md)?;
    html::write(opts, ds, ev, &md)?;
    Ok(path)
}

/// The title and the paragraph on what was run.
fn header(opts: &PipelineOptions, ds: &DataSet) -> String {
    let spec = &opts.spec;
    let s = &opts.schedule;
    let mut md = String::new();
    let _ = writeln!(
        md,
        "# coerce {}\n\nThe whole pipeline: {} simulated samples of the {} T-shirt ({} vertices) on the {} body, split {} / {} / {}; a network trained without a prior (baseline, {} epochs) and networks fine-tuned from it with each physics prior ({} epochs). SqrtMSE and MaxDist are in millimetres, means over the examples of each split. The data set is small and the training short, so the numbers show the pipeline working, not the paper's accuracy.\n",
        if opts.full { "reproduce" } else { "demo" },
        spec.train + spec.val + spec.test,
        spec.garment,
        ds.meta.n_vertices,
        match ds.meta.spec.body {
            coerce_body::BodyKind::Procedural => "procedural",
            coerce_body::BodyKind::MakeHuman => "MakeHuman",
        },
        spec.train,
        spec.val,
        spec.test,
        s.epochs,
        s.prior_epochs
    );
    md
}

/// A table of SqrtMSE and MaxDist on every split.
fn table(md: &mut String, title: &str, lines: &[Line]) {
    let _ = writeln!(
        md,
        "## {title}\n\n| | train SqrtMSE | train MaxDist | val SqrtMSE | val MaxDist | test SqrtMSE | test MaxDist |\n|---|---|---|---|---|---|---|"
    );
    for (label, rows, output) in lines {
        let mut line = format!("| {label} |");
        for split in SplitName::ALL {
            match find_row(rows, split, *output) {
                Some(r) => {
                    let _ = write!(line, " {:.2} | {:.2} |", r.sqrt_mse_mm, r.max_dist_mm);
                }
                None => line.push_str(" – | – |"),
            }
        }
        let _ = writeln!(md, "{line}");
    }
    md.push('\n');
}

/// Table 1's lines: the baseline, its postprocess, the prior run with and without it.
fn inextensibility_lines(ev: &Evaluated) -> Vec<Line<'_>> {
    let base = &ev.runs[0].rows[..];
    let mut lines: Vec<Line> = vec![
        ("network (baseline)".into(), base, Output::Network),
        ("postprocess only".into(), base, Output::Inextensible),
    ];
    // absent only with --report-only
    if let Some(r) = ev.find(RunKey::Inextensible) {
        lines.push(("trained with the prior".into(), &r.rows, Output::Network));
        lines.push((
            "trained with the prior + postprocess".into(),
            &r.rows,
            Output::Inextensible,
        ));
    }
    lines
}

/// Table 3's lines: the baseline, its postprocess and the fixed-μ run at each μ, the
/// learned-μ runs.
fn quasistatic_lines(ev: &Evaluated) -> Vec<Line<'_>> {
    let base = &ev.runs[0].rows[..];
    let mut lines: Vec<Line> = vec![("network (baseline)".into(), base, Output::Network)];
    for (m, rows) in &ev.post_only {
        let label = format!("postprocess only (μ = {m})");
        lines.push((label, &rows[..], Output::Quasistatic));
        if let Some(r) = ev.find(RunKey::Quasistatic { mu: *m }) {
            let label = format!("trained with the prior + postprocess (μ = {m})");
            lines.push((label, &r.rows[..], Output::Quasistatic));
        }
    }
    for r in ev.runs.iter().filter(|r| r.key.learns_mu()) {
        let label = match r.key {
            RunKey::LearnedMuPerVertex => format!(
                "learned μ_i (from 0.1; mean now {:.3}) + postprocess",
                r.trainer.mean_mu()
            ),
            _ => format!(
                "learned μ (from {}, now {:.3}) + postprocess",
                r.trainer.cfg.mu,
                r.trainer.mean_mu()
            ),
        };
        lines.push((label, &r.rows[..], Output::Quasistatic));
    }
    lines
}

/// Table 4: the test-set energies of every evaluated output.
fn energies(md: &mut String, ev: &Evaluated) {
    let _ = writeln!(md, "## Energies on the test set (the analogue of Table 4)\n\nMean stretching and compression energies (J) of the edge springs, and their mean absolute errors against the ground truth.\n");
    let all: Vec<(&TrainedRun, &Row)> = ev
        .runs
        .iter()
        .flat_map(|r| {
            r.rows
                .iter()
                .filter(|x| x.split == SplitName::Test)
                .map(move |x| (r, x))
        })
        .collect();
    md.push_str(&markdown_rows(
        all.iter()
            .map(|(r, x)| (format!("{}: {}", r.name, x.output), *x)),
    ));
    if let Some((_, r)) = all.first() {
        let _ = writeln!(
            md,
            "\nGround truth: stretching {:.3e} J, compression {:.3e} J.\n",
            r.gt_stretching, r.gt_compression
        );
    }
}

/// Adds the test-set energies of `output` in `rows` (when evaluated) as a bar.
fn push(bars: &mut Vec<(String, f64, f64)>, label: String, rows: Option<&[Row]>, output: Output) {
    if let Some(r) = rows.and_then(|rows| find_row(rows, SplitName::Test, output)) {
        bars.push((label, r.stretching, r.compression));
    }
}

/// Figs. 5 and 9: the mean test-set energies before and after the postprocesses, as SVG bar
/// charts.
fn energy_charts(md: &mut String, opts: &PipelineOptions, ev: &Evaluated) -> Result<()> {
    let base = &ev.runs[0].rows[..];
    let Some(gt) = find_row(base, SplitName::Test, Output::Network) else {
        return Ok(());
    };
    let inext = ev.find(RunKey::Inextensible).map(|r| &r.rows[..]);
    let qs = ev
        .find(RunKey::Quasistatic { mu: opts.mu })
        .map(|r| &r.rows[..]);
    let mut bars: Vec<(String, f64, f64)> =
        vec![("ground truth".into(), gt.gt_stretching, gt.gt_compression)];
    push(&mut bars, "network".into(), Some(base), Output::Network);
    push(
        &mut bars,
        "inextensibility postprocess".into(),
        Some(base),
        Output::Inextensible,
    );
    let label = "inextensibility prior + postprocess".into();
    push(&mut bars, label, inext, Output::Inextensible);
    let n5 = bars.len();
    let mu = opts.mu;
    let label = format!("quasistatic postprocess (μ = {mu})");
    push(&mut bars, label, Some(base), Output::Quasistatic);
    let label = format!("quasistatic prior + postprocess (μ = {mu})");
    push(&mut bars, label, qs, Output::Quasistatic);
    let mut figs = Vec::new();
    if opts.families.inextensible {
        figs.push((
            "energies_inextensible.svg",
            "Edge-spring energies, test-set mean (Fig. 5)",
            n5,
            "inextensibility",
        ));
    }
    if opts.families.quasistatic {
        figs.push((
            "energies_quasistatic.svg",
            "Edge-spring energies, test-set mean (Fig. 9)",
            bars.len(),
            "quasistatic",
        ));
    }
    let _ = writeln!(md, "## Energies before and after (Figs. 5 and 9)\n");
    for &(file, title, k, what) in &figs {
        let chart = coerce_render::BarChart {
            title: title.into(),
            y_label: "energy (J)".into(),
            series: bars[..k].iter().map(|b| b.0.clone()).collect(),
            groups: vec![
                ("stretching".into(), bars[..k].iter().map(|b| b.1).collect()),
                (
                    "compression".into(),
                    bars[..k].iter().map(|b| b.2).collect(),
                ),
            ],
        };
        write_text(&opts.out.join(file), &chart.to_svg()?)?;
        let _ = writeln!(md, "![energies, {what}]({file})");
    }
    md.push('\n');
    Ok(())
}
