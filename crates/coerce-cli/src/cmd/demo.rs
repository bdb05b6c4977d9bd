//! `coerce demo`: the whole pipeline on the built-in small preset, in a few minutes on two
//! cores: the `demo` data set (coarse shirt, 40 / 10 / 10 simulated samples), a baseline
//! network, networks trained with the inextensibility prior and the quasistatic prior (fixed
//! and learned μ), their evaluation, and a report folder with the analogues of Tables 1, 3
//! and 4 and stretch colour maps (Figs. 4 and 8). Every stage resumes from what the folder
//! already holds.

use super::eval::{evaluate, markdown, Row};
use super::write_text;
use coerce_body::{BodyModel, Pose, ProceduralBody};
use coerce_net::prior::Prior;
use coerce_net::train::{Mode, MuLearning, TrainConfig, Trainer};
use coerce_physics::Mu;
use coerce_render::{vertex_stretch_colors, Camera, Image, Layer, Paint, View};
use coerce_sim::data::{self, DataSet, DataSpec};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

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

struct Run {
    name: &'static str,
    trainer: Trainer,
    rows: Vec<Row>,
}

fn train_run(
    name: &'static str,
    cfg: TrainConfig,
    ds: &DataSet,
    dir: &Path,
    init: Option<&Trainer>,
) -> anyhow::Result<Trainer> {
    let mut t = Trainer::new(cfg, ds.clone())?;
    if Trainer::has_checkpoint(dir) {
        t.resume(dir, false)?;
    } else if let Some(b) = init {
        t.model = b.model.clone();
    }
    let start = Instant::now();
    t.fit(dir, &mut |_| {}, &mut |_, _| {})?;
    t.resume(dir, true)?;
    println!(
        "      {name}: best validation SqrtMSE {:.2} mm at epoch {} ({:.0} s)",
        t.state.best_val,
        t.state.best_epoch,
        start.elapsed().as_secs_f64()
    );
    Ok(t)
}

fn get<'a>(rows: &'a [Row], split: &str, output: &str) -> Option<&'a Row> {
    rows.iter().find(|r| r.split == split && r.output == output)
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    let t0 = Instant::now();
    std::fs::create_dir_all(&a.out)?;
    let dd = a.out.join("data");
    let spec = DataSpec::demo();
    println!(
        "[1/5] simulating the demo data set ({} / {} / {} samples of the coarse shirt) into {}",
        spec.train,
        spec.val,
        spec.test,
        dd.display()
    );
    let rep = data::generate(&dd, &spec, 0, 1, &|d, n| {
        if d % 10 == 0 || d == n {
            println!("      {d}/{n} samples");
        }
    })?;
    data::merge(&dd)?;
    println!(
        "      {} simulated, {} reused, {} rejected and redone ({:.0} s)",
        rep.simulated, rep.skipped, rep.rejected, rep.seconds
    );
    let ds = DataSet::load(&dd)?;
    let runs_dir = a.out.join("runs");
    println!("[2/5] training the baseline network ({} epochs)", a.epochs);
    let base_cfg = TrainConfig {
        epochs: a.epochs,
        batch_size: 8,
        ..TrainConfig::default()
    };
    let base = train_run(
        "baseline",
        base_cfg.clone(),
        &ds,
        &runs_dir.join("baseline"),
        None,
    )?;
    println!(
        "[3/5] training with the physics priors ({} epochs each, from the baseline)",
        a.prior_epochs
    );
    let prior_cfg = |mode, mu, learn| TrainConfig {
        mode,
        mu,
        learn_mu: learn,
        epochs: a.prior_epochs,
        lr: 3e-4,
        ..base_cfg.clone()
    };
    let inext = train_run(
        "inextensible",
        prior_cfg(Mode::Inextensible, 1.0, MuLearning::Fixed),
        &ds,
        &runs_dir.join("inextensible"),
        Some(&base),
    )?;
    let qs = train_run(
        "quasistatic",
        prior_cfg(Mode::Quasistatic, a.mu, MuLearning::Fixed),
        &ds,
        &runs_dir.join("quasistatic"),
        Some(&base),
    )?;
    let learned = train_run(
        "quasistatic, learned μ",
        prior_cfg(Mode::Quasistatic, 1.0, MuLearning::Global),
        &ds,
        &runs_dir.join("quasistatic-learn-mu"),
        Some(&base),
    )?;
    println!("[4/5] evaluating");
    let mut runs = Vec::new();
    for (name, t) in [
        ("baseline", base),
        ("inextensible", inext),
        ("quasistatic", qs),
        ("learned μ", learned),
    ] {
        let mu = match t.cfg.mode {
            Mode::Quasistatic => t.mu(),
            _ => Mu::Global(a.mu),
        };
        let rows = evaluate(&t, &mu)?;
        runs.push(Run {
            name,
            trainer: t,
            rows,
        });
    }
    println!("[5/5] writing the report");
    let mut md = String::new();
    let _ = writeln!(
        md,
        "# coerce demo\n\nThe whole pipeline on the built-in small preset: {} simulated samples of the coarse T-shirt ({} vertices) on the procedural body, split {} / {} / {}; a network trained without a prior (baseline, {} epochs) and networks fine-tuned from it with each physics prior ({} epochs). SqrtMSE and MaxDist are in millimetres, means over the examples of each split. The data set is small and the training short, so the numbers show the pipeline working, not the paper's accuracy.\n",
        spec.train + spec.val + spec.test,
        ds.meta.n_vertices,
        spec.train,
        spec.val,
        spec.test,
        a.epochs,
        a.prior_epochs
    );
    let table = |md: &mut String, title: &str, lines: &[(&str, usize, &str)]| {
        let _ = writeln!(
            md,
            "## {title}\n\n| | train SqrtMSE | train MaxDist | val SqrtMSE | val MaxDist | test SqrtMSE | test MaxDist |\n|---|---|---|---|---|---|---|"
        );
        for (label, k, output) in lines {
            let mut line = format!("| {label} |");
            for split in ["train", "val", "test"] {
                match get(&runs[*k].rows, split, output) {
                    Some(r) => {
                        let _ = write!(line, " {:.2} | {:.2} |", r.sqrt_mse_mm, r.max_dist_mm);
                    }
                    None => line.push_str(" – | – |"),
                }
            }
            let _ = writeln!(md, "{line}");
        }
        md.push('\n');
    };
    table(
        &mut md,
        "Inextensibility (the analogue of Table 1)",
        &[
            ("network (baseline)", 0, "network"),
            ("postprocess only", 0, "network + inextensible"),
            ("trained with the prior", 1, "network"),
            (
                "trained with the prior + postprocess",
                1,
                "network + inextensible",
            ),
        ],
    );
    let mu_learned = runs[3].trainer.mean_mu();
    let l_qs = format!("postprocess only (μ = {})", a.mu);
    let l_tr = format!("trained with the prior + postprocess (μ = {})", a.mu);
    let l_ml = format!("learned μ (from 1, now {mu_learned:.3}) + postprocess");
    table(
        &mut md,
        "Quasistatic (the analogue of Table 3)",
        &[
            ("network (baseline)", 0, "network"),
            (&l_qs, 0, "network + quasistatic"),
            (&l_tr, 2, "network + quasistatic"),
            (&l_ml, 3, "network + quasistatic"),
        ],
    );
    let _ = writeln!(md, "## Energies on the test set (the analogue of Table 4)\n\nMean stretching and compression energies (J) of the edge springs, and their mean absolute errors against the ground truth.\n");
    let mut all = Vec::new();
    for r in &runs {
        for row in r.rows.iter().filter(|x| x.split == "test") {
            let mut row = row.clone();
            row.output = format!("{}: {}", r.name, row.output);
            all.push(row);
        }
    }
    md.push_str(&markdown(&all));
    if let Some(r) = all.first() {
        let _ = writeln!(
            md,
            "\nGround truth: stretching {:.3e} J, compression {:.3e} J.\n",
            r.gt_stretching, r.gt_compression
        );
    }
    // figures: the first test sample
    let test = &ds.splits[2];
    if test.len > 0 {
        let n = ds.meta.n_vertices;
        let body = ProceduralBody::new(ds.meta.spec.body_resolution)?;
        let dofs = ds.meta.dof_names.len();
        let pose = Pose(test.theta[..dofs].to_vec());
        let bx = body.skin(&pose)?;
        let g = data::garment(&ds.meta.spec.garment)?;
        let topo = g.topology()?;
        let rest = g.rest_state(&topo)?;
        let inext_l = Prior::inextensible(&topo, &rest, &ds.masses, 0.1)?;
        let qs_l = Prior::quasistatic(&topo, &rest, &ds.masses)?;
        let base_pred = runs[0].trainer.predict(test, &[0])?.remove(0);
        let inext_pred = runs[1].trainer.predict(test, &[0])?.remove(0);
        let qs_pred = runs[2].trainer.predict(test, &[0])?.remove(0);
        let shots: Vec<(&str, Vec<f64>)> = vec![
            ("ground truth", test.r_t[..3 * n].to_vec()),
            ("network", base_pred.clone()),
            (
                "inextensible postprocess",
                inext_l.apply(&base_pred, &Mu::Global(1.0))?,
            ),
            (
                "inextensible prior + postprocess",
                inext_l.apply(&inext_pred, &Mu::Global(1.0))?,
            ),
            (
                "quasistatic postprocess",
                qs_l.apply(&base_pred, &Mu::Global(a.mu))?,
            ),
            (
                "quasistatic prior + postprocess",
                qs_l.apply(&qs_pred, &Mu::Global(a.mu))?,
            ),
        ];
        let mut strip: Option<Image> = None;
        for (_, x) in &shots {
            let colors = vertex_stretch_colors(x, &topo.edges, &rest.edge_lengths);
            let cam = Camera::framing(View::Front, &bx, 300, 400);
            let mut img = Image::new(cam.width_px, cam.height_px);
            img.draw(
                &cam,
                &Layer {
                    positions: &bx,
                    faces: body.faces(),
                    paint: Paint::Flat([0.8, 0.72, 0.62]),
                },
            )?;
            img.draw(
                &cam,
                &Layer {
                    positions: x,
                    faces: &g.faces,
                    paint: Paint::Vertex(&colors),
                },
            )?;
            strip = Some(match strip {
                None => img,
                Some(s) => s.beside(&img),
            });
        }
        if let Some(s) = strip {
            s.save_png(&a.out.join("test0_stretch.png"))?;
        }
        let _ = writeln!(
            md,
            "## Stretch colour maps (Figs. 4 and 8)\n\nFirst test sample, left to right: {}. White = rest length, red = 1.25× stretched, blue = 0.75× compressed.\n\n![test sample 0](test0_stretch.png)\n",
            shots.iter().map(|s| s.0).collect::<Vec<_>>().join(", ")
        );
    }
    let _ = writeln!(
        md,
        "Total time {:.0} s (runs and data reused from earlier calls count as their load time).",
        t0.elapsed().as_secs_f64()
    );
    write_text(&a.out.join("report.md"), &md)?;
    println!(
        "done in {:.0} s: {}",
        t0.elapsed().as_secs_f64(),
        a.out.join("report.md").display()
    );
    Ok(())
}
