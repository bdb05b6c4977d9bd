//! `coerce bench train`: training throughput of every mode on a garment preset (synthetic
//! targets, the real mesh): examples per second and the share of wall time in the physics
//! layers.

use crate::{Progress, Result};
use coerce_net::train::{Mode, MuLearning, TrainConfig, Trainer};
use std::time::Instant;

/// Runs `steps` timed steps (after one warm-up) of batch `batch` in every mode.
pub fn run(garment: &str, batch: usize, steps: usize, progress: &dyn Progress) -> Result<()> {
    let data = coerce_net::synthetic::dataset(garment, batch, 0)?;
    let threads = rayon::current_num_threads();
    progress.note(&format!(
        "{garment}: {} vertices, batch {batch}, {steps} timed steps after one warm-up, {threads} threads",
        data.meta.n_vertices
    ));
    let modes = [
        ("baseline", Mode::Baseline, MuLearning::Fixed, 1.0),
        ("inextensible", Mode::Inextensible, MuLearning::Fixed, 1.0),
        (
            "quasistatic --mu 0.1",
            Mode::Quasistatic,
            MuLearning::Fixed,
            0.1,
        ),
        (
            "quasistatic --learn-mu",
            Mode::Quasistatic,
            MuLearning::Global,
            0.1,
        ),
        (
            "quasistatic --learn-mu-per-vertex",
            Mode::Quasistatic,
            MuLearning::PerVertex,
            0.1,
        ),
    ];
    for (name, mode, learn, mu) in modes {
        let cfg = TrainConfig {
            mode,
            learn_mu: learn,
            mu,
            batch_size: batch,
            ..TrainConfig::default()
        };
        let mut t = Trainer::new(cfg, data.clone())?;
        let idx: Vec<usize> = (0..batch).collect();
        t.step(&idx)?;
        let start = Instant::now();
        let mut phys = 0.0;
        for _ in 0..steps {
            phys += t.step(&idx)?.1;
        }
        let wall = start.elapsed().as_secs_f64();
        progress.note(&format!(
            "{name:36} {:6.1} examples/s  {:6.0} ms/step  physics {:4.0}% of wall time (solver seconds / threads)",
            (steps * batch) as f64 / wall,
            wall / steps as f64 * 1e3,
            100.0 * phys / wall / threads as f64
        ));
    }
    Ok(())
}
