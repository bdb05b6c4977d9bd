//! `coerce bench inextensible`: our projection against Clarabel (quadratic conic form,
//! tight tolerances) on the `paper` shirt and grid sheets, forward and backward.

use super::{grid, median, paper_shirt, Instance};
use crate::{Progress, Result};
use coerce_physics::bench::{random_vec, smooth_displacement, stretch_ratios};
use coerce_physics::inextensible::reference::ConicForm;
use coerce_physics::{InextensibilityLayer, InextensibleParams, InextensibleStats};
use serde::Serialize;
use std::time::Instant;

/// What to run.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// Repetitions per instance (the median is reported).
    pub repeat: usize,
    /// Skip the 4× larger grid.
    pub small: bool,
    /// Our solver on every edge from the start, without the working set.
    pub working_set: bool,
}

/// One instance's figures.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// The instance.
    pub instance: String,
    /// Its vertices.
    pub vertices: usize,
    /// Its edges.
    pub edges: usize,
    /// Edges longer than 1 + ε at the input.
    pub stretched_edges: usize,
    /// The input's largest stretch.
    pub max_stretch: f64,
    /// Our solver's figures (the last repetition's; its `forward_seconds` is the median).
    #[serde(flatten)]
    pub stats: InextensibleStats,
    /// Median backward time (s).
    pub backward_seconds: f64,
    /// Clarabel's iterations.
    pub clarabel_iterations: u32,
    /// Clarabel's time (s).
    pub clarabel_seconds: f64,
}

const HEADER: &str = "| instance | vertices | edges | edges > 1+ε (max stretch) | ours: working set rounds (edges) | ours: iterations | ours: factorizations + solves (polish) | ours: forward ms | ours: backward ms | Clarabel: iterations | Clarabel: ms | speed-up |\n|---|---|---|---|---|---|---|---|---|---|---|---|";

/// Runs the benchmark; notes the table and the growth between the two grids.
pub fn run(o: Options, progress: &dyn Progress) -> Result<Vec<Row>> {
    progress.note(HEADER);
    let mut instances = vec![paper_shirt()?, grid(55, 54)?];
    if !o.small {
        instances.push(grid(110, 108)?);
    }
    let mut rows = Vec::new();
    for inst in instances {
        let row = one(&inst, o)?;
        progress.note(&line(&row));
        rows.push(row);
    }
    if rows.len() >= 3 {
        let (a, b) = (&rows[1], &rows[2]);
        let ratio = b.vertices as f64 / a.vertices as f64;
        let e = (b.stats.forward_seconds / a.stats.forward_seconds).ln() / ratio.ln();
        progress.note(&format!(
            "\nforward cost grows as size^{e:.2} between the two grids"
        ));
    }
    Ok(rows)
}

/// One instance: ours `repeat` times (medians), Clarabel once.
fn one(inst: &Instance, o: Options) -> Result<Row> {
    let params = InextensibleParams::default().with_working_set(o.working_set);
    let layer = InextensibilityLayer::new(&inst.topo, &inst.rest, &inst.masses, params)?;
    let rh = smooth_displacement(&inst.x, inst.size, inst.amp, 7);
    let st = stretch_ratios(&rh, &inst.topo.edges, &inst.rest.edge_lengths);
    let g: Vec<f64> = random_vec(rh.len(), 3);
    let (mut f, mut bw) = (vec![], vec![]);
    let mut stats = InextensibleStats::default();
    for _ in 0..o.repeat {
        let t = Instant::now();
        let sol = layer.forward(&rh)?;
        f.push(t.elapsed().as_secs_f64());
        let t = Instant::now();
        sol.vjp(&g)?;
        bw.push(t.elapsed().as_secs_f64());
        stats = sol.stats;
    }
    let t = Instant::now();
    let c = layer.solve_clarabel(&rh, ConicForm::Quadratic)?;
    let clarabel_seconds = t.elapsed().as_secs_f64();
    stats.forward_seconds = median(f);
    Ok(Row {
        instance: inst.name.clone(),
        vertices: inst.topo.n_vertices,
        edges: inst.topo.edges.len(),
        stretched_edges: st.iter().filter(|&&s| s > 1.1).count(),
        max_stretch: st.iter().cloned().fold(0.0, f64::max),
        stats,
        backward_seconds: median(bw),
        clarabel_iterations: c.iterations,
        clarabel_seconds,
    })
}

/// The table line of a row.
fn line(r: &Row) -> String {
    let s = &r.stats;
    format!(
        "| {} | {} | {} | {} ({:.2}) | {} ({}) | {} | {} + {} ({} + {}) | {:.1} | {:.1} | {} | {:.0} | {:.1}× |",
        r.instance,
        r.vertices,
        r.edges,
        r.stretched_edges,
        r.max_stretch,
        s.working_set_rounds,
        s.working_set_edges,
        s.iterations,
        s.factorizations,
        s.solves,
        s.polish_factorizations,
        s.polish_solves,
        s.forward_seconds * 1e3,
        r.backward_seconds * 1e3,
        r.clarabel_iterations,
        r.clarabel_seconds * 1e3,
        r.clarabel_seconds / s.forward_seconds
    )
}
