//! `coerce data`: generate, merge and inspect the ground-truth data set.

use super::Terminal;
use coerce_experiments::Progress;
use coerce_sim::data::{self, DataSpec, GenerateOptions};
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
    /// Check every per-sample record and the merged arrays (exit status 1 when anything is
    /// wrong; `coerce data generate` with the same options makes rejected samples again).
    Verify(VerifyArgs),
}

/// Arguments of `coerce data verify`.
#[derive(clap::Args)]
pub struct VerifyArgs {
    /// The data folder.
    #[arg(long)]
    data: PathBuf,
    /// Print the findings as JSON.
    #[arg(long)]
    json: bool,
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
    /// The body (makehuman, procedural); overrides the preset's.
    #[arg(long)]
    body: Option<String>,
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
    /// Write meta.json and mesh/ (the neutral drape) and simulate nothing: copy the folder
    /// into every shard's folder first, and no shard computes the drape again.
    #[arg(long)]
    prepare_only: bool,
}

/// Arguments of `coerce data merge`.
#[derive(clap::Args)]
pub struct MergeArgs {
    /// The data folder: every shard wrote into it, or (with SHARD_DIR…) the data set the
    /// shard folders are gathered into (new, or one of them).
    #[arg(long)]
    out: PathBuf,
    /// Shard folders, each written by `coerce data generate --shard S --shards N` on its own
    /// (checked: same spec and simulator, one shard count, every sample exactly once).
    #[arg(value_name = "SHARD_DIR")]
    shard_dirs: Vec<PathBuf>,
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

/// Runs the command.
pub fn run(d: Data) -> anyhow::Result<()> {
    match d {
        Data::Generate(a) => generate(a),
        Data::Merge(a) if a.shard_dirs.is_empty() => {
            data::merge(&a.out)?;
            println!("merged {}", a.out.display());
            Ok(())
        }
        Data::Merge(a) => {
            let r = data::gather(&a.out, &a.shard_dirs)?;
            println!(
                "merged {} shards from {} folders into {} ({} samples, {} records copied)",
                r.shards,
                r.folders,
                a.out.display(),
                r.samples,
                r.copied
            );
            Ok(())
        }
        Data::Verify(a) => verify(a),
        Data::Stats(a) => {
            let out = a.out.unwrap_or_else(|| a.data.join("stats"));
            let md = coerce_experiments::data_stats::write(&a.data, &out, a.renders)?;
            print!("{md}");
            println!("wrote {}", out.join("stats.md").display());
            Ok(())
        }
    }
}

fn generate(a: GenArgs) -> anyhow::Result<()> {
    let mut spec = DataSpec::preset(&a.preset)?;
    if let Some(g) = a.garment {
        spec.garment = g;
    }
    spec.train = a.train.unwrap_or(spec.train);
    spec.val = a.val.unwrap_or(spec.val);
    spec.test = a.test.unwrap_or(spec.test);
    spec.pose_scale = a.pose_scale.unwrap_or(spec.pose_scale);
    if let Some(b) = &a.body {
        spec.body = coerce_body::BodyKind::parse(b)?;
    }
    spec.seed = a.seed;
    if let Some(t) = a.threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build_global()
            .ok();
    }
    if a.prepare_only {
        data::prepare(&a.out, &spec)?;
        println!(
            "wrote {} and {} (the neutral drape): seed each shard's folder with them",
            a.out.join("meta.json").display(),
            a.out.join("mesh").display()
        );
        return Ok(());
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
    let opts = GenerateOptions {
        shard: a.shard,
        shards: a.shards,
        ..Default::default()
    };
    let bars = Terminal::default();
    let rep = data::generate(&a.out, &spec, opts, &|done, total| {
        bars.advance("samples", done, total)
    })?;
    bars.finish();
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

fn verify(a: VerifyArgs) -> anyhow::Result<()> {
    let rep = data::verify(&a.data)?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rep)?);
    } else {
        println!(
            "{}: {} per-sample records good, {} missing, {} rejected",
            a.data.display(),
            rep.records_ok,
            rep.records_missing,
            rep.records_bad.len()
        );
        for b in rep.records_bad.iter().take(10) {
            println!("  rejected: {b}");
        }
        match &rep.merged_error {
            None => println!(
                "merged arrays: load; d_local agrees to {:.1e} m; {} samples differ from their record",
                rep.max_d_local_mismatch,
                rep.merged_differs.len()
            ),
            Some(e) => println!("merged arrays: {e}"),
        }
    }
    if !rep.ok() {
        anyhow::bail!(
            "{} is not a complete, consistent data set; `coerce data generate` with its options makes rejected samples again and merges",
            a.data.display()
        );
    }
    println!("ok");
    Ok(())
}
