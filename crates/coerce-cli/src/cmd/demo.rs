//! `coerce demo` and `coerce reproduce`: the whole pipeline. The demo runs it on the built-in
//! small preset in a few minutes on two cores: the `demo` data set (coarse shirt, 40 / 10 / 10
//! simulated samples), a baseline network, networks trained with the inextensibility prior
//! and the quasistatic prior (fixed and learned μ), their evaluation, and a report folder with
//! the analogues of Tables 1, 3 and 4 and stretch colour maps (Figs. 4 and 8). `reproduce`
//! runs every variant of the paper's tables (μ = 1, 0.1, 0.01 postprocess-only and trained,
//! learned μ from each, per-vertex μ_i) on the `demo` or `paper` preset, adds the μ sweep
//! (Fig. 7) and the μ_i heat map (Fig. 10). Every stage resumes from what the folder already
//! holds.

use super::eval::{evaluate_splits, markdown, Output, Row};
use super::write_text;
use anyhow::Context as _;
use coerce_body::{BodyModel, Pose, ProceduralBody};
use coerce_net::prior::Prior;
use coerce_net::train::{Mode, MuLearning, TrainConfig, Trainer};
use coerce_physics::Mu;
use coerce_render::{vertex_stretch_colors, Camera, Image, Layer, Paint, View};
use coerce_sim::data::{self, DataSet, DataSpec};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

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

/// Which families of prior runs a pipeline trains, evaluates and reports.
#[derive(Clone, Copy, Debug)]
struct Families {
    inextensible: bool,
    quasistatic: bool,
}

impl Families {
    const ALL: Families = Families {
        inextensible: true,
        quasistatic: true,
    };

    /// From `--only` (empty: every family).
    fn parse(only: &[String]) -> anyhow::Result<Families> {
        if only.is_empty() {
            return Ok(Families::ALL);
        }
        let mut f = Families {
            inextensible: false,
            quasistatic: false,
        };
        for o in only {
            match o.as_str() {
                "inextensible" => f.inextensible = true,
                "quasistatic" => f.quasistatic = true,
                _ => anyhow::bail!("unknown family {o:?} in --only (inextensible, quasistatic)"),
            }
        }
        Ok(f)
    }
}

/// Runs `coerce reproduce`.
pub fn reproduce(a: ReproduceArgs) -> anyhow::Result<()> {
    let mut spec = match a.preset.as_str() {
        "paper" => DataSpec::paper(),
        "demo" => DataSpec::demo(),
        p => anyhow::bail!("unknown preset {p:?} (paper, demo)"),
    };
    if let Some(n) = a.train {
        spec.train = n;
    }
    for sp in &a.splits {
        anyhow::ensure!(
            data::SPLITS.contains(&sp.as_str()),
            "unknown split {sp:?} in --splits (train, val, test)"
        );
    }
    let families = Families::parse(&a.only)?;
    pipeline(
        &a.out,
        spec,
        (a.epochs, a.prior_epochs, a.batch_size),
        0.1,
        (true, families),
        &a.splits,
        a.report_only,
    )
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

struct Run {
    key: String,
    name: String,
    trainer: Trainer,
    rows: Vec<Row>,
}

fn train_run(
    name: &str,
    cfg: TrainConfig,
    (ds, data_dir): (&Arc<DataSet>, &Path),
    dir: &Path,
    init: Option<&Trainer>,
    train: bool,
) -> anyhow::Result<Option<Trainer>> {
    let mut t = Trainer::new(cfg, ds.clone())?;
    if !train {
        // --report-only: a finished run or nothing
        if !Trainer::has_checkpoint(dir) {
            println!("      {name}: no run in {}, left out", dir.display());
            return Ok(None);
        }
        t.resume(dir, false)?;
        if t.state.epoch < t.cfg.epochs {
            println!(
                "      {name}: trained {} of {} epochs in {}, left out",
                t.state.epoch,
                t.cfg.epochs,
                dir.display()
            );
            return Ok(None);
        }
        t.resume(dir, true)?;
        println!(
            "      {name}: best validation SqrtMSE {:.2} mm at epoch {} (reused)",
            t.state.best_val, t.state.best_epoch
        );
        return Ok(Some(t));
    }
    // like `coerce train`: the run folder names its data, so `coerce eval --run` works on it
    std::fs::create_dir_all(dir)?;
    write_text(
        &dir.join("data.json"),
        &serde_json::to_string_pretty(&serde_json::json!({
            "data": std::fs::canonicalize(data_dir)?.display().to_string()
        }))?,
    )?;
    if Trainer::has_checkpoint(dir) {
        t.resume(dir, false)?;
    } else if let Some(b) = init {
        t.model = b.model.clone();
    }
    let start = Instant::now();
    let bar = indicatif::ProgressBar::new(0);
    bar.set_style(
        indicatif::ProgressStyle::with_template("      {prefix} {bar:30} {pos}/{len} batches")
            .unwrap(),
    );
    bar.set_prefix(format!("{name}: epoch {}", t.state.epoch + 1));
    let epochs = t.cfg.epochs;
    t.fit(
        dir,
        &mut |log| {
            bar.suspend(|| {
                let its = if log.mean_iterations > 0.0 {
                    format!(", {:.1} solver iterations per example", log.mean_iterations)
                } else {
                    String::new()
                };
                println!(
                    "      {name}: epoch {}/{epochs}, val SqrtMSE {:.2} mm ({:.0} s{its})",
                    log.epoch, log.val_sqrt_mse_mm, log.seconds
                )
            });
            bar.set_prefix(format!("{name}: epoch {}", log.epoch + 1));
        },
        &mut |done, total| {
            bar.set_length(total as u64);
            bar.set_position(done as u64);
        },
    )?;
    bar.finish_and_clear();
    t.resume(dir, true)?;
    println!(
        "      {name}: best validation SqrtMSE {:.2} mm at epoch {} ({:.0} s)",
        t.state.best_val,
        t.state.best_epoch,
        start.elapsed().as_secs_f64()
    );
    Ok(Some(t))
}

/// Rows saved by `evaluate_cached`, with what they were computed from.
#[derive(serde::Serialize, serde::Deserialize)]
struct CachedRows {
    key: String,
    rows: Vec<Row>,
}

/// `evaluate_splits`, reusing the rows an earlier call saved in `dir/eval_{tag}.json` when
/// they belong to the same best checkpoint, μ and outputs (so a stopped `reproduce` does not
/// evaluate again what it already has). The cache is per split: a call that asks for more
/// splits than the file holds evaluates only the missing ones and adds them to the file.
fn evaluate_cached(
    t: &Trainer,
    dir: &Path,
    tag: &str,
    mu: &Mu,
    outputs: &[Output],
    splits: &[String],
) -> anyhow::Result<Vec<Row>> {
    let all = all_splits();
    let wanted: Vec<String> = if splits.is_empty() {
        all.clone()
    } else {
        all.iter().filter(|s| splits.contains(s)).cloned().collect()
    };
    // f64's Debug form round-trips, so equal strings mean equal μ
    let base = format!(
        "best epoch {} val {:016x} mu {} outputs {outputs:?}",
        t.state.best_epoch,
        t.state.best_val.to_bits(),
        coerce_sim::data::fingerprint(&format!("{mu:?}"))
    );
    let path = dir.join(format!("eval_{tag}.json"));
    let (mut have, mut rows) = (Vec::<String>::new(), Vec::<Row>::new());
    if let Some(c) = std::fs::read_to_string(&path)
        .ok()
        .and_then(|text| serde_json::from_str::<CachedRows>(&text).ok())
    {
        if let Some(held) = cached_splits(&c.key, &base) {
            have = held;
            rows = c.rows;
        }
    }
    let missing: Vec<String> = wanted
        .iter()
        .filter(|s| !have.contains(s))
        .cloned()
        .collect();
    if !missing.is_empty() {
        rows.extend(evaluate_splits(t, mu, outputs, &missing)?);
        have.extend(missing);
        let order = |name: &str| all.iter().position(|s| s == name).unwrap_or(usize::MAX);
        have.sort_by_key(|s| order(s));
        rows.sort_by_key(|r| order(&r.split)); // stable: outputs keep their order
        let mut key = base;
        // the key of all splits is the one earlier versions wrote for them
        if have != all {
            let _ = write!(key, " splits {have:?}");
        }
        write_text(
            &path,
            &serde_json::to_string_pretty(&CachedRows {
                key,
                rows: rows.clone(),
            })?,
        )?;
    }
    rows.retain(|r| wanted.contains(&r.split));
    Ok(rows)
}

/// train, val, test, in that order.
fn all_splits() -> Vec<String> {
    coerce_sim::data::SPLITS
        .iter()
        .map(|s| s.to_string())
        .collect()
}

/// The splits a cache file with `key` holds, when it was computed for `base` (checkpoint, μ,
/// outputs): all of them for `base` itself, the listed ones for `base splits [..]`.
fn cached_splits(key: &str, base: &str) -> Option<Vec<String>> {
    let rest = key.strip_prefix(base)?;
    if rest.is_empty() {
        return Some(all_splits());
    }
    let list = rest.strip_prefix(" splits ")?;
    serde_json::from_str::<Vec<String>>(list).ok()
}

/// Front views of the shirt at `items` (positions, per-vertex colours) on the posed body,
/// side by side.
fn draw_strip(
    bx: &[f64],
    body_faces: &[[usize; 3]],
    faces: &[[usize; 3]],
    items: &[(&[f64], Vec<[f32; 3]>)],
) -> anyhow::Result<Image> {
    let cam = Camera::framing(View::Front, bx, 300, 400);
    let paints: Vec<(&[f64], Paint)> = items.iter().map(|(x, c)| (*x, Paint::Vertex(c))).collect();
    draw_strip_with(&cam, bx, body_faces, faces, &paints)
}

/// The shirt at each of `items` (positions, paint) on the posed body, seen by `cam`, side by
/// side.
fn draw_strip_with(
    cam: &Camera,
    bx: &[f64],
    body_faces: &[[usize; 3]],
    faces: &[[usize; 3]],
    items: &[(&[f64], Paint)],
) -> anyhow::Result<Image> {
    let mut strip: Option<Image> = None;
    for (x, paint) in items {
        let mut img = Image::new(cam.width_px, cam.height_px);
        img.draw(
            cam,
            &Layer {
                positions: bx,
                faces: body_faces,
                paint: Paint::Flat([0.8, 0.72, 0.62]),
            },
        )?;
        img.draw(
            cam,
            &Layer {
                positions: x,
                faces,
                paint: *paint,
            },
        )?;
        strip = Some(match strip {
            None => img,
            Some(s) => s.beside(&img),
        });
    }
    strip.ok_or_else(|| anyhow::anyhow!("nothing to draw"))
}

fn get<'a>(rows: &'a [Row], split: &str, output: &str) -> Option<&'a Row> {
    rows.iter().find(|r| r.split == split && r.output == output)
}

/// Runs `coerce demo`.
pub fn run(a: Args) -> anyhow::Result<()> {
    pipeline(
        &a.out,
        DataSpec::demo(),
        (a.epochs, a.prior_epochs, 8),
        a.mu,
        (false, Families::ALL),
        &[],
        false,
    )
}

/// The pipeline: data, baseline, priors (`(epochs, prior epochs, batch size)`), evaluation
/// on `splits` (all when empty), report; `full` trains every variant of Tables 1 and 3 and
/// draws Figs. 7 and 10, of the prior-run `families` only; `report_only` simulates and trains
/// nothing and leaves out the runs that are not there.
fn pipeline(
    out: &Path,
    spec: DataSpec,
    (epochs, prior_epochs, batch_size): (usize, usize, usize),
    mu0: f64,
    (full, families): (bool, Families),
    splits: &[String],
    report_only: bool,
) -> anyhow::Result<()> {
    let t0 = Instant::now();
    let a = Args {
        out: out.to_path_buf(),
        epochs,
        prior_epochs,
        mu: mu0,
    };
    std::fs::create_dir_all(&a.out)?;
    let dd = a.out.join("data");
    let ds = if report_only {
        println!(
            "[1/5] loading the data set {} (--report-only)",
            dd.display()
        );
        let ds = DataSet::load(&dd)
            .with_context(|| format!("--report-only needs the data set in {}", dd.display()))?;
        anyhow::ensure!(
            ds.meta.spec == spec,
            "{} holds another data set than the preset's ({:?} against {:?})",
            dd.display(),
            ds.meta.spec,
            spec
        );
        Arc::new(ds)
    } else {
        println!(
            "[1/5] simulating the data set ({} / {} / {} samples of the {} shirt) into {}",
            spec.train,
            spec.val,
            spec.test,
            spec.garment,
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
        Arc::new(DataSet::load(&dd)?)
    };
    let runs_dir = a.out.join("runs");
    let verb = if report_only { "loading" } else { "training" };
    println!("[2/5] {verb} the baseline network ({} epochs)", a.epochs);
    let base_cfg = TrainConfig {
        epochs: a.epochs,
        batch_size,
        ..TrainConfig::default()
    };
    let base = train_run(
        "baseline",
        base_cfg.clone(),
        (&ds, &dd),
        &runs_dir.join("baseline"),
        None,
        !report_only,
    )?
    .with_context(|| {
        format!(
            "--report-only needs a finished baseline run in {}",
            runs_dir.join("baseline").display()
        )
    })?;
    println!(
        "[3/5] {verb} the physics-prior runs ({} epochs each, from the baseline)",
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
    // (key, label, mode, μ, learning)
    let mut plan: Vec<(String, String, Mode, f64, MuLearning)> = vec![(
        "inextensible".into(),
        "inextensible".into(),
        Mode::Inextensible,
        1.0,
        MuLearning::Fixed,
    )];
    let mus: Vec<f64> = if full {
        vec![1.0, 0.1, 0.01]
    } else {
        vec![a.mu]
    };
    for &m in &mus {
        plan.push((
            format!("quasistatic-mu{m}"),
            format!("quasistatic μ = {m}"),
            Mode::Quasistatic,
            m,
            MuLearning::Fixed,
        ));
    }
    let starts: Vec<f64> = if full {
        vec![1.0, 0.1, 0.01]
    } else {
        vec![1.0]
    };
    for &m in &starts {
        plan.push((
            format!("quasistatic-learn-mu-from{m}"),
            format!("learned μ from {m}"),
            Mode::Quasistatic,
            m,
            MuLearning::Global,
        ));
    }
    if full {
        plan.push((
            "quasistatic-learn-mu-per-vertex".into(),
            "learned μ_i".into(),
            Mode::Quasistatic,
            0.1,
            MuLearning::PerVertex,
        ));
    }
    plan.retain(|(_, _, mode, _, _)| match mode {
        Mode::Inextensible => families.inextensible,
        _ => families.quasistatic,
    });
    // the baseline's quasistatic postprocess at every μ of Table 3 (its rows, and Fig. 7,
    // belong to the quasistatic family)
    let postprocess_mus = if families.quasistatic {
        mus
    } else {
        Vec::new()
    };
    let mut trained = vec![("baseline".to_string(), "baseline".to_string(), base)];
    for (key, label, mode, mu, learn) in &plan {
        if let Some(t) = train_run(
            label,
            prior_cfg(*mode, *mu, *learn),
            (&ds, &dd),
            &runs_dir.join(key),
            Some(&trained[0].2),
            !report_only,
        )? {
            trained.push((key.clone(), label.clone(), t));
        }
    }
    println!("[4/5] evaluating");
    let mut runs = Vec::new();
    for (key, label, t) in trained {
        // only the rows the report reads: each postprocess is one solve per example
        let (mu, outputs) = match t.cfg.mode {
            Mode::Baseline => {
                let mut o = vec![Output::Network];
                if families.inextensible {
                    o.push(Output::Inextensible);
                }
                if families.quasistatic {
                    o.push(Output::Quasistatic);
                }
                (Mu::Global(a.mu), o)
            }
            Mode::Inextensible => (
                Mu::Global(a.mu),
                vec![Output::Network, Output::Inextensible],
            ),
            Mode::Quasistatic => (t.mu(), vec![Output::Network, Output::Quasistatic]),
        };
        let rows = evaluate_cached(&t, &runs_dir.join(&key), "report", &mu, &outputs, splits)?;
        println!("      {label}: evaluated");
        runs.push(Run {
            key,
            name: label,
            trainer: t,
            rows,
        });
    }
    // the baseline with the quasistatic postprocess at every μ of the table
    let mut post_only: Vec<(f64, Vec<Row>)> = Vec::new();
    for &m in &postprocess_mus {
        let rows = if m == a.mu {
            runs[0].rows.clone()
        } else {
            evaluate_cached(
                &runs[0].trainer,
                &runs_dir.join("baseline"),
                &format!("quasistatic-mu{m}"),
                &Mu::Global(m),
                &[Output::Quasistatic],
                splits,
            )?
        };
        println!("      baseline + quasistatic postprocess (μ = {m}): evaluated");
        post_only.push((m, rows));
    }
    println!("[5/5] writing the report");
    let mut md = String::new();
    let _ = writeln!(
        md,
        "# coerce {}\n\nThe whole pipeline: {} simulated samples of the {} T-shirt ({} vertices) on the procedural body, split {} / {} / {}; a network trained without a prior (baseline, {} epochs) and networks fine-tuned from it with each physics prior ({} epochs). SqrtMSE and MaxDist are in millimetres, means over the examples of each split. The data set is small and the training short, so the numbers show the pipeline working, not the paper's accuracy.\n",
        if full { "reproduce" } else { "demo" },
        spec.train + spec.val + spec.test,
        spec.garment,
        ds.meta.n_vertices,
        spec.train,
        spec.val,
        spec.test,
        a.epochs,
        a.prior_epochs
    );
    let find = |key: &str| runs.iter().find(|r| r.key == key);
    let table = |md: &mut String, title: &str, lines: &[(String, &[Row], &str)]| {
        let _ = writeln!(
            md,
            "## {title}\n\n| | train SqrtMSE | train MaxDist | val SqrtMSE | val MaxDist | test SqrtMSE | test MaxDist |\n|---|---|---|---|---|---|---|"
        );
        for (label, rows, output) in lines {
            let mut line = format!("| {label} |");
            for split in ["train", "val", "test"] {
                match get(rows, split, output) {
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
    let base_rows = &runs[0].rows[..];
    // absent only with --report-only
    let inext_rows = find("inextensible").map(|r| &r.rows[..]);
    let mut lines: Vec<(String, &[Row], &str)> = vec![
        ("network (baseline)".into(), base_rows, "network"),
        (
            "postprocess only".into(),
            base_rows,
            "network + inextensible",
        ),
    ];
    if let Some(rows) = inext_rows {
        lines.push(("trained with the prior".into(), rows, "network"));
        lines.push((
            "trained with the prior + postprocess".into(),
            rows,
            "network + inextensible",
        ));
    }
    if families.inextensible {
        let title = if spec.train >= 8000 {
            "Inextensibility (the analogue of Table 2: 8000 training examples)"
        } else {
            "Inextensibility (the analogue of Table 1)"
        };
        table(&mut md, title, &lines);
    }
    let mut lines: Vec<(String, &[Row], &str)> =
        vec![("network (baseline)".into(), base_rows, "network")];
    for (m, rows) in &post_only {
        lines.push((
            format!("postprocess only (μ = {m})"),
            &rows[..],
            "network + quasistatic",
        ));
        if let Some(r) = find(&format!("quasistatic-mu{m}")) {
            lines.push((
                format!("trained with the prior + postprocess (μ = {m})"),
                &r.rows[..],
                "network + quasistatic",
            ));
        }
    }
    for r in runs
        .iter()
        .filter(|r| r.key.starts_with("quasistatic-learn"))
    {
        let label = if r.key.ends_with("per-vertex") {
            format!(
                "learned μ_i (from 0.1; mean now {:.3}) + postprocess",
                r.trainer.mean_mu()
            )
        } else {
            format!(
                "learned μ (from {}, now {:.3}) + postprocess",
                r.trainer.cfg.mu,
                r.trainer.mean_mu()
            )
        };
        lines.push((label, &r.rows[..], "network + quasistatic"));
    }
    if families.quasistatic {
        table(&mut md, "Quasistatic (the analogue of Table 3)", &lines);
    }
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
    // Figs. 5 and 9: mean test-set energies before and after the postprocesses
    if let Some(gt) = get(base_rows, "test", "network") {
        let qs_key = format!("quasistatic-mu{}", a.mu);
        let qs_rows = find(&qs_key).map(|r| &r.rows[..]);
        let mut bars: Vec<(String, f64, f64)> =
            vec![("ground truth".into(), gt.gt_stretching, gt.gt_compression)];
        let push = |bars: &mut Vec<(String, f64, f64)>,
                    label: String,
                    rows: Option<&[Row]>,
                    output: &str| {
            if let Some(r) = rows.and_then(|rows| get(rows, "test", output)) {
                bars.push((label, r.stretching, r.compression));
            }
        };
        push(&mut bars, "network".into(), Some(base_rows), "network");
        push(
            &mut bars,
            "inextensibility postprocess".into(),
            Some(base_rows),
            "network + inextensible",
        );
        push(
            &mut bars,
            "inextensibility prior + postprocess".into(),
            inext_rows,
            "network + inextensible",
        );
        let n5 = bars.len();
        push(
            &mut bars,
            format!("quasistatic postprocess (μ = {})", a.mu),
            Some(base_rows),
            "network + quasistatic",
        );
        push(
            &mut bars,
            format!("quasistatic prior + postprocess (μ = {})", a.mu),
            qs_rows,
            "network + quasistatic",
        );
        let mut figs = Vec::new();
        if families.inextensible {
            figs.push((
                "energies_inextensible.svg",
                "Edge-spring energies, test-set mean (Fig. 5)",
                n5,
                "inextensibility",
            ));
        }
        if families.quasistatic {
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
            write_text(&a.out.join(file), &chart.to_svg()?)?;
            let _ = writeln!(md, "![energies, {what}]({file})");
        }
        md.push('\n');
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
        // the fixed-μ quasistatic run of the report's μ, else another fixed-μ one (with
        // --report-only, either may be absent, and so may the inextensibility run)
        let qs_run = find(&format!("quasistatic-mu{}", a.mu))
            .or_else(|| runs.iter().find(|r| r.key.starts_with("quasistatic-mu")));
        let mut shots: Vec<(String, Vec<f64>)> = vec![
            ("ground truth".into(), test.r_t[..3 * n].to_vec()),
            ("network".into(), base_pred.clone()),
            (
                "inextensible postprocess".into(),
                inext_l.apply(&base_pred, &Mu::Global(1.0))?,
            ),
        ];
        if let Some(r) = find("inextensible") {
            let p = r.trainer.predict(test, &[0])?.remove(0);
            shots.push((
                "inextensible prior + postprocess".into(),
                inext_l.apply(&p, &Mu::Global(1.0))?,
            ));
        }
        shots.push((
            "quasistatic postprocess".into(),
            qs_l.apply(&base_pred, &Mu::Global(a.mu))?,
        ));
        if let Some(r) = qs_run {
            let p = r.trainer.predict(test, &[0])?.remove(0);
            shots.push((
                "quasistatic prior + postprocess".into(),
                qs_l.apply(&p, &Mu::Global(r.trainer.cfg.mu))?,
            ));
        }
        let stretch = |x: &[f64]| vertex_stretch_colors(x, &topo.edges, &rest.edge_lengths);
        let items: Vec<(&[f64], Vec<[f32; 3]>)> =
            shots.iter().map(|(_, x)| (&x[..], stretch(x))).collect();
        draw_strip(&bx, body.faces(), &g.faces, &items)?
            .save_png(&a.out.join("test0_stretch.png"))?;
        // textured close-ups of the chest: a pattern-space checkerboard shows in-plane
        // distortion; one camera framed on the truth's torso for every shot
        let gt = &shots[0].1;
        let cx = gt.chunks_exact(3).map(|p| p[0]).sum::<f64>() / n as f64;
        let top = gt.chunks_exact(3).map(|p| p[1]).fold(f64::MIN, f64::max);
        let torso: Vec<f64> = gt
            .chunks_exact(3)
            .filter(|p| (p[0] - cx).abs() < 0.11 && p[1] > top - 0.22)
            .flatten()
            .copied()
            .collect();
        let cam = Camera::framing(View::Front, &torso, 260, 260);
        let tex = |uv: [f64; 2]| coerce_render::checkerboard(uv, 0.03);
        let paints: Vec<(&[f64], Paint)> = shots
            .iter()
            .map(|(_, x)| (&x[..], Paint::Texture(&g.corner_uv, &tex)))
            .collect();
        draw_strip_with(&cam, &bx, body.faces(), &g.faces, &paints)?
            .save_png(&a.out.join("test0_closeup.png"))?;
        if full && !postprocess_mus.is_empty() {
            // Fig. 7: the quasistatic postprocess of the baseline at each μ, beside the truth
            // (not drawn under `--only inextensible`: until 2026-12-18 it was, with the truth
            // alone)
            let mut sweep: Vec<(Vec<f64>, String)> =
                vec![(test.r_t[..3 * n].to_vec(), "ground truth".into())];
            for &m in &postprocess_mus {
                sweep.push((qs_l.apply(&base_pred, &Mu::Global(m))?, format!("μ = {m}")));
            }
            let items: Vec<(&[f64], Vec<[f32; 3]>)> =
                sweep.iter().map(|(x, _)| (&x[..], stretch(x))).collect();
            draw_strip(&bx, body.faces(), &g.faces, &items)?
                .save_png(&a.out.join("mu_sweep.png"))?;
            let _ = writeln!(
                md,
                "## μ sweep (Fig. 7)\n\nThe quasistatic postprocess of the baseline's prediction for the first test sample; left to right: {}.\n\n![mu sweep](mu_sweep.png)\n",
                sweep.iter().map(|s| s.1.as_str()).collect::<Vec<_>>().join(", ")
            );
            // Fig. 10: the learned μ_i on the ground-truth shape
            if let Some(r) = find("quasistatic-learn-mu-per-vertex") {
                let logs: Vec<f64> = r.trainer.state.log_mu.clone();
                let (lo, hi) = logs
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                        (a.min(v), b.max(v))
                    });
                let colors: Vec<[f32; 3]> = logs
                    .iter()
                    .map(|&l| {
                        let t = if hi > lo {
                            ((l - lo) / (hi - lo)) as f32
                        } else {
                            0.5
                        };
                        [t, 0.25, 1.0 - t]
                    })
                    .collect();
                let gt = test.r_t[..3 * n].to_vec();
                draw_strip(&bx, body.faces(), &g.faces, &[(&gt[..], colors)])?
                    .save_png(&a.out.join("mu_i.png"))?;
                let _ = writeln!(
                    md,
                    "## Learned μ_i (Fig. 10)\n\nOn the first test sample's ground truth: blue = smallest μ_i ({:.4}), red = largest ({:.4}).\n\n![mu_i](mu_i.png)\n",
                    lo.exp(),
                    hi.exp()
                );
            }
        }
        let _ = writeln!(
            md,
            "## Stretch colour maps (Figs. 4 and 8)\n\nFirst test sample, left to right: {}. White = rest length, red = 1.25× stretched, blue = 0.75× compressed.\n\n![test sample 0](test0_stretch.png)\n\nClose-ups of the chest in the same order, with a pattern-space checkerboard (3 cm squares): distorted squares are in-plane stretch or shear.\n\n![test sample 0, close-ups](test0_closeup.png)\n",
            shots.iter().map(|s| s.0.as_str()).collect::<Vec<_>>().join(", ")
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

#[cfg(test)]
mod tests {
    use super::cached_splits;

    /// `reproduce --splits val,test` followed by an all-splits `reproduce` used to evaluate
    /// val and test again, because the cache key named the split list as a whole.
    #[test]
    fn regression_eval_cache_of_some_splits_was_not_reused_for_all_splits() {
        let base = "best epoch 2 val 4019948a7056baf0 mu 06cdc921a6cb3cb9 outputs [Network]";
        let some = format!("{base} splits [\"val\", \"test\"]");
        assert_eq!(
            cached_splits(&some, base),
            Some(vec!["val".to_string(), "test".to_string()])
        );
        assert_eq!(
            cached_splits(base, base).map(|s| s.len()),
            Some(coerce_sim::data::SPLITS.len())
        );
        // another checkpoint, μ or output list holds nothing
        let other = "best epoch 3 val 4019948a7056baf0 mu 06cdc921a6cb3cb9 outputs [Network]";
        assert_eq!(cached_splits(other, base), None);
        let longer = format!("{base}, Quasistatic]");
        assert_eq!(cached_splits(&longer, base), None);
        assert_eq!(cached_splits(&format!("{base} splits [val"), base), None);
    }
}
