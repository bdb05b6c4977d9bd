//! `coerce bench`: speed of the physics layers, with the reference measured in the same run
//! ([`coerce_experiments::bench`]). Prints a Markdown table; `--json` also writes the figures.

use super::Terminal;
use coerce_experiments::bench::{self, sweep};
use coerce_experiments::files::write_json;
use coerce_physics::quasistatic::{LinearSolver, Preconditioner};
use std::path::PathBuf;

/// The benchmarks.
#[derive(clap::Subcommand)]
pub enum Bench {
    /// Inextensibility projection: ours vs Clarabel, forward and backward, on six families of
    /// inputs (network outputs, smooth, strong and uniform stretches, a foreign garment, size).
    Inextensible {
        /// Repetitions per instance (the median is reported).
        #[arg(long, default_value_t = 3)]
        repeat: usize,
        /// Skip the `size` family (the 4× and 16× grids).
        #[arg(long)]
        small: bool,
        /// Our solver on every edge from the start, without the working set.
        #[arg(long)]
        no_working_set: bool,
        /// Without the active-set Newton method (the interior point from the start).
        #[arg(long)]
        no_active_set: bool,
        /// Trained-network outputs of the `paper` shirt (OBJ, repeatable; default, where they
        /// exist: docs/bench_inputs/paper_baseline_prediction.obj on the built-in shirt and
        /// the ten docs/bench_inputs/paper_mh_*_pose*.obj on paper_mh_rest.obj).
        #[arg(long)]
        network: Vec<PathBuf>,
        /// The rest mesh of the `--network` outputs (OBJ, pressed flat, with its faces;
        /// default the built-in `paper` shirt).
        #[arg(long)]
        network_rest: Option<PathBuf>,
        /// A garment mesh that is not ours (OBJ; its positions are its rest state), for the
        /// `foreign` family: e.g. the SNUG T-shirt (see docs/BENCHMARKS.md).
        #[arg(long)]
        foreign: Option<PathBuf>,
        /// Only these families (repeatable: network, smooth, strong, uniform, foreign, size).
        #[arg(long)]
        family: Vec<bench::inextensible::Family>,
        /// Also time the interior point first (the solver without the active-set Newton
        /// method) on every instance, in the same run.
        #[arg(long)]
        compare_interior_point: bool,
        /// Clarabel's timed solves per instance (the median is reported), each right after
        /// one of ours: with `--repeat` as large, both medians come from the same minutes.
        #[arg(long, default_value_t = 1)]
        clarabel_repeat: usize,
        /// Write the figures as JSON.
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// Quasistatic layer on the paper shirt, in units of one numeric factorization.
    Quasistatic {
        /// Repetitions (the median is reported).
        #[arg(long, default_value_t = 3)]
        repeat: usize,
        /// Write the figures as JSON.
        #[arg(long)]
        json: Option<PathBuf>,
        /// A prediction (OBJ, in the vertex order of the rest mesh, by default of `coerce
        /// garment --preset paper`) to use as r̂ instead of the synthetic distortion, e.g.
        /// docs/bench_inputs/paper_baseline_prediction.obj (a trained network's output).
        /// Repeatable: with several, the table ends with the median and worst times per
        /// solver and μ.
        #[arg(long)]
        input: Vec<PathBuf>,
        /// The rest mesh of the predictions (OBJ, pressed flat, e.g. a data set's
        /// mesh/rest.obj or docs/bench_inputs/paper_mh_rest.obj); default the built-in `paper`
        /// shirt.
        #[arg(long)]
        rest: Option<PathBuf>,
        /// QuasistaticParams::adjoint_flop_ratio: the budget of the adjoint by block-Jacobi
        /// PCG where the forward pass kept no factorization (0: always factor); default the
        /// library's.
        #[arg(long)]
        adjoint_flop_ratio: Option<f64>,
        /// QuasistaticParams::auto_retries: steps far from r* that Auto may redo by Cholesky
        /// before Cholesky serves every remaining step (0: the first budget failure is final);
        /// default the library's.
        #[arg(long)]
        auto_retries: Option<usize>,
        /// QuasistaticParams::tolerance: the forward pass's relative force residual; default
        /// the library's.
        #[arg(long)]
        tolerance: Option<f64>,
        /// QuasistaticParams::adjoint_pcg_tolerance: the relative residual of the adjoint by
        /// block-Jacobi PCG; default the library's.
        #[arg(long)]
        adjoint_pcg_tolerance: Option<f64>,
        /// QuasistaticParams::adjoint_preconditioner: `ic0`, `ic1`, `ic2` (incomplete Cholesky
        /// with 0, 1, 2 levels of fill) or `jacobi` (block Jacobi); default the library's.
        #[arg(long)]
        adjoint_preconditioner: Option<Preconditioner>,
        /// QuasistaticParams::newton_preconditioner: the Newton steps' PCG preconditioner,
        /// `jacobi` (block Jacobi) or `ic0`, `ic1`, `ic2` (incomplete Cholesky with 0, 1, 2
        /// levels of fill, its factor kept across steps); default the library's.
        #[arg(long)]
        newton_preconditioner: Option<Preconditioner>,
        /// Turn off the extrapolation of full Newton steps (QuasistaticParams::extrapolate).
        #[arg(long)]
        no_extrapolate: bool,
        /// Newton matrix NewtonMatrix::ShiftedExact instead of the definiteness fix.
        #[arg(long)]
        shifted: bool,
        /// Newton matrices on the edge pattern, the bending couplings lumped onto the diagonal
        /// (QuasistaticParams::lump_bending, the simulator's setting).
        #[arg(long)]
        lump_bending: bool,
        /// Only these linear solvers (repeatable: cholesky, reuse, pcg, auto; default all), e.g.
        /// to profile one of them.
        #[arg(long)]
        solver: Vec<LinearSolver>,
        /// Only these μ (repeatable; default 1, 0.1 and 0.01).
        #[arg(long)]
        mu: Vec<f64>,
        /// Write each solve's r* into this folder (`.npy`, float64, one file per input,
        /// solver and μ), for `--against` of another build or setting.
        #[arg(long)]
        solutions: Option<PathBuf>,
        /// Compare each solve's r* with the one a `--solutions` run wrote into this folder:
        /// each row gains `max |r* − r*(against)|` (JSON `delta_r_star`, m).
        #[arg(long)]
        against: Option<PathBuf>,
    },
    /// The inextensibility layer's forward pass over many smooth random displacements: one
    /// line per case (status, factorizations, working-set rounds, objective), the totals.
    InextSweep {
        /// The mesh: shirt (the `paper` shirt), coarse, grid (55 × 53), grid25, grid110.
        #[arg(long, default_value = "shirt")]
        mesh: sweep::SweepMesh,
        /// Seeds FIRST..=LAST of the displacements.
        #[arg(long, default_value_t = 1)]
        first: u64,
        /// See --first.
        #[arg(long, default_value_t = 8)]
        last: u64,
        /// Strain amplitudes (repeatable; default 0.2 and 0.3; wavelength 0.55 m).
        #[arg(long)]
        amplitude: Vec<f64>,
        /// Also solve every case with Clarabel (1–2 s a case) and compare the objectives.
        #[arg(long)]
        clarabel: bool,
        /// Write the cases as JSON.
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// The quasistatic layer's forward pass over smooth random distortions of the inflated
    /// `paper` shirt (seeds 1..=N, amplitudes 0.15 and 0.3) at μ = 1, 0.1 and 0.01.
    QsSweep {
        /// Seeds.
        #[arg(long, default_value_t = 4)]
        seeds: u64,
        /// Write the cases as JSON.
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// One symbolic analysis and six numeric factorizations and solves of the `paper` shirt's
    /// edge pattern (or the grid's, or with the bending pairs: the quasistatic Hessian's), and
    /// its sparse product, cold and in a loop.
    Factor {
        /// The 110 × 108 grid sheet instead of the shirt.
        #[arg(long)]
        grid: bool,
        /// The edges plus the bending pairs.
        #[arg(long)]
        bending: bool,
    },
    /// Training throughput of every mode (synthetic targets on a garment preset's mesh).
    Train {
        /// Garment preset: paper or coarse.
        #[arg(long, default_value = "paper")]
        garment: String,
        /// Batch size.
        #[arg(long, default_value_t = 16)]
        batch: usize,
        /// Timed steps after one warm-up.
        #[arg(long, default_value_t = 4)]
        steps: usize,
    },
}

/// The network family's inputs: the given outputs on their rest mesh, or the committed ones.
fn network_inputs(
    given: Vec<PathBuf>,
    rest: Option<PathBuf>,
) -> Vec<bench::inextensible::NetworkInput> {
    use bench::inextensible::NetworkInput;
    if !given.is_empty() {
        return given
            .into_iter()
            .map(|prediction| NetworkInput {
                prediction,
                rest: rest.clone(),
            })
            .collect();
    }
    let dir = PathBuf::from("docs/bench_inputs");
    let mut out = Vec::new();
    let box_body = dir.join("paper_baseline_prediction.obj");
    if box_body.exists() {
        out.push(NetworkInput {
            prediction: box_body,
            rest: None,
        });
    }
    let mh_rest = dir.join("paper_mh_rest.obj");
    if mh_rest.exists() {
        for run in ["baseline", "early"] {
            for pose in 11..=15 {
                let prediction = dir.join(format!("paper_mh_{run}_pose{pose}.obj"));
                if prediction.exists() {
                    out.push(NetworkInput {
                        prediction,
                        rest: Some(mh_rest.clone()),
                    });
                }
            }
        }
    }
    out
}

/// Runs the command.
pub fn run(b: Bench) -> anyhow::Result<()> {
    let p = Terminal::default();
    match b {
        Bench::Inextensible {
            repeat,
            small,
            no_working_set,
            no_active_set,
            network,
            network_rest,
            foreign,
            family,
            compare_interior_point,
            clarabel_repeat,
            json,
        } => {
            let network = network_inputs(network, network_rest);
            let o = bench::inextensible::Options {
                repeat,
                small,
                working_set: !no_working_set,
                active_set: !no_active_set,
                network,
                foreign,
                families: family,
                compare_interior_point,
                clarabel_repeat,
            };
            let rows = bench::inextensible::run(&o, &p)?;
            save(json, &rows)
        }
        Bench::Quasistatic {
            repeat,
            json,
            input,
            rest,
            adjoint_flop_ratio,
            auto_retries,
            tolerance,
            adjoint_pcg_tolerance,
            adjoint_preconditioner,
            newton_preconditioner,
            no_extrapolate,
            shifted,
            lump_bending,
            solver,
            mu,
            solutions,
            against,
        } => {
            let mut params =
                bench::quasistatic::Options::params(!no_extrapolate, shifted, lump_bending);
            if let Some(k) = adjoint_flop_ratio {
                params.adjoint_flop_ratio = k;
            }
            if let Some(k) = auto_retries {
                params.auto_retries = k;
            }
            if let Some(t) = tolerance {
                params.tolerance = t;
            }
            if let Some(t) = adjoint_pcg_tolerance {
                params.adjoint_pcg_tolerance = t;
            }
            if let Some(a) = adjoint_preconditioner {
                params.adjoint_preconditioner = a;
            }
            if let Some(a) = newton_preconditioner {
                params.newton_preconditioner = a;
            }
            let o = bench::quasistatic::Options {
                repeat,
                rest,
                inputs: input,
                params,
                solvers: solver,
                mus: mu,
                solutions,
                against,
            };
            let rows = bench::quasistatic::run(&o, &p)?;
            save(json, &rows)
        }
        Bench::InextSweep {
            mesh,
            first,
            last,
            amplitude,
            clarabel,
            json,
        } => {
            let o = sweep::InextSweep {
                mesh,
                seeds: (first, last),
                amplitudes: if amplitude.is_empty() {
                    vec![0.2, 0.3]
                } else {
                    amplitude
                },
                clarabel,
            };
            let cases = sweep::inextensible(&o, &p)?;
            save(json, &cases)
        }
        Bench::QsSweep { seeds, json } => {
            let cases = sweep::quasistatic(seeds, &p)?;
            save(json, &cases)
        }
        Bench::Factor { grid, bending } => Ok(bench::factor::run(grid, bending, &p)?),
        Bench::Train {
            garment,
            batch,
            steps,
        } => Ok(bench::train::run(&garment, batch, steps, &p)?),
    }
}

/// Writes `rows` as JSON when asked.
fn save<T: serde::Serialize>(json: Option<PathBuf>, rows: &T) -> anyhow::Result<()> {
    if let Some(path) = json {
        write_json(&path, rows)?;
    }
    Ok(())
}
