//! `coerce data`: generate, merge and inspect the ground-truth data set (Issue 5).

use anyhow::{bail, Context};
use coerce_body::{BodyModel, Pose, ProceduralBody};
use coerce_render::{vertex_stretch_colors, Layer, Paint};
use coerce_sim::data::{self, percentiles, DataSet, DataSpec};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;

/// `coerce data …`
#[derive(clap::Subcommand)]
pub enum Data {
    /// Simulate samples (sharded, resumable) and, unsharded, merge them.
    Generate(GenArgs),
    /// Stack the per-sample records of all shards into the split arrays.
    Merge(MergeArgs),
    /// Percentiles of penetration, stretch, settle time and self-collisions, with renders.
    Stats(StatsArgs),
}

/// Arguments of `coerce data generate`.
#[derive(clap::Args)]
pub struct GenArgs {
    /// Starting point: `paper` (the paper's shirt, 1000/200/200) or `demo` (coarse, 40/10/10).
    #[arg(long, default_value = "paper")]
    preset: String,
    /// Garment preset (paper, coarse); overrides the preset's.
    #[arg(long)]
    garment: Option<String>,
    /// Training samples.
    #[arg(long)]
    train: Option<usize>,
    /// Validation samples.
    #[arg(long)]
    val: Option<usize>,
    /// Test samples.
    #[arg(long)]
    test: Option<usize>,
    /// Seed of the pose sampler.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Fraction of the joint ranges the poses are drawn from.
    #[arg(long)]
    pose_scale: Option<f64>,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    /// This shard's index (0-based).
    #[arg(long, default_value_t = 0)]
    shard: usize,
    /// Number of shards.
    #[arg(long, default_value_t = 1)]
    shards: usize,
    /// Threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
}

/// Arguments of `coerce data merge`.
#[derive(clap::Args)]
pub struct MergeArgs {
    /// The data folder every shard wrote into.
    #[arg(long)]
    out: PathBuf,
}

/// Arguments of `coerce data stats`.
#[derive(clap::Args)]
pub struct StatsArgs {
    /// A merged data folder.
    #[arg(long)]
    data: PathBuf,
    /// Where to write stats.md, stats.json and the renders (default: DATA/stats).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Number of rendered samples (chosen at random, seeded).
    #[arg(long, default_value_t = 6)]
    renders: usize,
}

pub fn run(d: Data) -> anyhow::Result<()> {
    match d {
        Data::Generate(a) => generate(a),
        Data::Merge(a) => {
            data::merge(&a.out)?;
            println!("merged {}", a.out.display());
            Ok(())
        }
        Data::Stats(a) => stats(a),
    }
}

fn generate(a: GenArgs) -> anyhow::Result<()> {
    let mut spec = match a.preset.as_str() {
        "paper" => DataSpec::paper(),
        "demo" => DataSpec::demo(),
        p => bail!("unknown preset {p:?} (paper, demo)"),
    };
    if let Some(g) = a.garment {
        spec.garment = g;
    }
    spec.train = a.train.unwrap_or(spec.train);
    spec.val = a.val.unwrap_or(spec.val);
    spec.test = a.test.unwrap_or(spec.test);
    spec.pose_scale = a.pose_scale.unwrap_or(spec.pose_scale);
    spec.seed = a.seed;
    if let Some(t) = a.threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build_global()
            .ok();
    }
    println!(
        "generating {} / {} / {} samples of the {} shirt (shard {} of {}) into {}; the neutral drape first",
        spec.train,
        spec.val,
        spec.test,
        spec.garment,
        a.shard,
        a.shards,
        a.out.display()
    );
    let bar = ProgressBar::new(0);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} samples, {elapsed} elapsed, eta {eta}")
            .unwrap(),
    );
    let rep = data::generate(&a.out, &spec, a.shard, a.shards, &|done, total| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    })?;
    bar.finish_and_clear();
    println!(
        "simulated {} samples ({} already done, {} simulations rejected and redone) in {:.1} s",
        rep.simulated, rep.skipped, rep.rejected, rep.seconds
    );
    if a.shards == 1 {
        data::merge(&a.out)?;
        println!("merged into {}/{{train,val,test}}", a.out.display());
    } else {
        println!(
            "shard done; when every shard is, run `coerce data merge --out {}`",
            a.out.display()
        );
    }
    Ok(())
}

fn stats(a: StatsArgs) -> anyhow::Result<()> {
    let ds = DataSet::load(&a.data).with_context(|| format!("loading {}", a.data.display()))?;
    let out = a.out.unwrap_or_else(|| a.data.join("stats"));
    let n = ds.meta.n_vertices;
    let all: Vec<&data::SampleRecord> = ds.splits.iter().flat_map(|s| &s.stats).collect();
    let topo = coerce_mesh::Topology::new(n, &ds.faces)?;
    let rest = coerce_mesh::RestState::from_positions(&topo, &ds.faces, &ds.rest_positions)?;
    let edges = topo.edges.clone();
    let col = |f: &dyn Fn(&data::SampleRecord) -> f64| -> [f64; 5] {
        percentiles(&all.iter().map(|r| f(r)).collect::<Vec<_>>())
    };
    let rows: Vec<(&str, [f64; 5])> = vec![
        ("penetration (mm)", col(&|r| 1e3 * r.sim.max_penetration)),
        ("max edge stretch (%)", col(&|r| 100.0 * r.sim.max_stretch)),
        ("settle time (s)", col(&|r| r.sim.settle_seconds)),
        (
            "self-collision corrections",
            col(&|r| r.sim.self_collisions as f64),
        ),
        (
            "steps with self-collisions",
            col(&|r| r.sim.self_collision_steps as f64),
        ),
        (
            "Newton iterations",
            col(&|r| r.sim.newton_iterations as f64),
        ),
        ("wall time (s)", col(&|r| r.seconds)),
        (
            "  of it: drive, last attempt (s)",
            col(&|r| r.sim.drive_wall_seconds),
        ),
        (
            "  of it: settle, last attempt (s)",
            col(&|r| r.sim.settle_wall_seconds),
        ),
        (
            "  of it: final projection, last attempt (s)",
            col(&|r| r.sim.finalize_wall_seconds),
        ),
        (
            "inexact implicit steps",
            col(&|r| r.sim.inexact_steps as f64),
        ),
        ("attempts", col(&|r| r.attempts as f64)),
    ];
    let settled = all.iter().filter(|r| r.sim.settled).count();
    let mut md = format!(
        "# Data set {}\n\n{} shirt, {} vertices; {} / {} / {} samples (train / val / test), seed {}, pose scale {}.\n\
         {settled} of {} samples settled below the speed threshold.\n\n\
         | quantity | min | median | p90 | p99 | max |\n|---|---|---|---|---|---|\n",
        a.data.display(),
        ds.meta.spec.garment,
        n,
        ds.splits[0].len,
        ds.splits[1].len,
        ds.splits[2].len,
        ds.meta.spec.seed,
        ds.meta.spec.pose_scale,
        all.len()
    );
    for (name, p) in &rows {
        md.push_str(&format!(
            "| {name} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |\n",
            p[0], p[1], p[2], p[3], p[4]
        ));
    }
    // renders of samples chosen by a seeded shuffle of the training set
    let body = ProceduralBody::new(ds.meta.spec.body_resolution)?;
    let dofs = ds.meta.dof_names.len();
    let tr = &ds.splits[0];
    let mut picks: Vec<usize> = (0..tr.len).collect();
    let mut s = 0x2545_F491_4F6C_DD1Du64;
    for i in (1..picks.len()).rev() {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        picks.swap(i, (s % (i as u64 + 1)) as usize);
    }
    picks.truncate(a.renders);
    picks.sort_unstable();
    md.push_str("\n## Samples (stretch colour map: white 1.0, red 1.25, blue 0.75)\n\n");
    for &k in &picks {
        let pose = Pose(tr.theta[k * dofs..(k + 1) * dofs].to_vec());
        let bx = body.skin(&pose)?;
        let x = &tr.r_t[3 * n * k..3 * n * (k + 1)];
        let c = vertex_stretch_colors(x, &edges, &rest.edge_lengths);
        let img = super::render::draw_views(
            420,
            Some((&bx, body.faces())),
            &Layer {
                positions: x,
                faces: &ds.faces,
                paint: Paint::Vertex(&c),
            },
            &bx,
        )?;
        let name = format!("train_{k:06}.png");
        img.save_png(&out.join(&name))?;
        md.push_str(&format!("![train sample {k}]({name})\n"));
    }
    super::write_text(&out.join("stats.md"), &md)?;
    let js = serde_json::json!({
        "samples": all.len(),
        "settled": settled,
        "percentiles": ["min", "p50", "p90", "p99", "max"],
        "rows": rows.iter().map(|(k, p)| serde_json::json!({"quantity": k, "values": p})).collect::<Vec<_>>(),
    });
    super::write_text(&out.join("stats.json"), &serde_json::to_string_pretty(&js)?)?;
    print!("{md}");
    println!("wrote {}", out.join("stats.md").display());
    Ok(())
}
