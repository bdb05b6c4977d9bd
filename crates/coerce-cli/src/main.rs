//! `coerce`: the command-line front end. It parses arguments, calls the library crates
//! (`coerce-experiments` for the pipelines, benchmarks and postprocesses) and prints.

mod cmd;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "coerce",
    version,
    about = "Coercing learned cloth to be physically accurate"
)]
struct Cli {
    /// What the solvers and the simulator log to stderr, as a `tracing` filter: a level
    /// (error, warn, info, debug, trace) or per-module directives, e.g.
    /// `coerce_physics::inextensible=trace` (every interior-point iteration and polish
    /// round), `coerce_physics::quasistatic=trace` (every Newton iteration),
    /// `coerce_sim=trace` (every settling step).
    #[arg(long, global = true, default_value = "warn")]
    log: String,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run the physics layers end to end on the built-in body and shirt; writes a report.
    Demo(cmd::demo::Args),
    /// Build a garment mesh from its sewing patterns.
    Garment(cmd::garment::Args),
    /// Write a body (MakeHuman, procedural, or your own SMPL model) in a pose as OBJ.
    Body(cmd::body::Args),
    /// Render the shirt on the body (or any OBJ) to PNG.
    Render(cmd::render::Args),
    /// Write glTF 2.0 (.glb): a mesh, a data-set sample, or a run's predictions animated.
    Export(cmd::export::Args),
    /// Apply a physics postprocess to a predicted mesh.
    #[command(subcommand)]
    Project(cmd::project::Project),
    /// Generate, merge and inspect the ground-truth data set.
    #[command(subcommand)]
    Data(cmd::data::Data),
    /// Train the cloth network (baseline or with a physics prior).
    Train(cmd::train::TrainArgs),
    /// Predict the shirt in a pose with a trained network.
    Predict(cmd::train::PredictArgs),
    /// The paper's tables and figures: data, every training variant, evaluation, report.
    Reproduce(cmd::demo::ReproduceArgs),
    /// Evaluate a trained network (alone and with each postprocess) on every split.
    Eval(cmd::eval::Args),
    /// Benchmarks of the physics layers.
    #[command(subcommand)]
    Bench(cmd::bench::Bench),
}

fn main() -> anyhow::Result<()> {
    let cli = Cli::parse();
    let filter = tracing_subscriber::EnvFilter::try_new(&cli.log)
        .map_err(|e| anyhow::anyhow!("--log {:?}: {e}", cli.log))?;
    tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .without_time()
        .with_target(false)
        .init();
    match cli.command {
        Command::Demo(a) => cmd::demo::run(a),
        Command::Garment(a) => cmd::garment::run(a),
        Command::Body(a) => cmd::body::run(a),
        Command::Render(a) => cmd::render::run(a),
        Command::Export(a) => cmd::export::run(a),
        Command::Project(p) => cmd::project::run(p),
        Command::Bench(b) => cmd::bench::run(b),
        Command::Data(d) => cmd::data::run(d),
        Command::Train(a) => cmd::train::train(a),
        Command::Eval(a) => cmd::eval::run(a),
        Command::Reproduce(a) => cmd::demo::reproduce(a),
        Command::Predict(a) => cmd::train::predict(a),
    }
}
