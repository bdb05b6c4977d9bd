//! `coerce bench inext-sweep` and `coerce bench qs-sweep`: the forward pass of a layer over
//! many smooth random displacements, one line per case and the totals. The counts are
//! deterministic, so a sweep also compares builds on a busy machine.

use super::{grid, paper_shirt, Instance};
use crate::{ExperimentError, Progress, Result};
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_physics::bench::smooth_displacement;
use coerce_physics::inextensible::reference::ConicForm;
use coerce_physics::{
    InextensibilityLayer, InextensibleParams, Mu, QuasistaticLayer, QuasistaticParams, SolverStatus,
};
use serde::Serialize;
use std::time::Instant;

/// The meshes a sweep runs on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SweepMesh {
    /// The `paper` shirt.
    Shirt,
    /// The coarse shirt.
    Coarse,
    /// A grid sheet of `n × (n − 2)` vertices.
    Grid(usize),
}

impl std::str::FromStr for SweepMesh {
    type Err = ExperimentError;
    fn from_str(s: &str) -> Result<Self> {
        Ok(match s {
            "shirt" => SweepMesh::Shirt,
            "coarse" => SweepMesh::Coarse,
            "grid" => SweepMesh::Grid(55),
            "grid25" => SweepMesh::Grid(25),
            "grid110" => SweepMesh::Grid(110),
            _ => {
                return Err(ExperimentError::Input(format!(
                    "unknown mesh {s:?} (shirt, coarse, grid, grid25, grid110)"
                )))
            }
        })
    }
}

/// What an inextensibility sweep runs.
#[derive(Clone, Debug)]
pub struct InextSweep {
    /// The mesh.
    pub mesh: SweepMesh,
    /// Seeds `first..=last`.
    pub seeds: (u64, u64),
    /// Strain amplitudes of the displacements (wavelength 0.55 m).
    pub amplitudes: Vec<f64>,
    /// Also solve every case with Clarabel and compare the objectives.
    pub clarabel: bool,
}

/// One case of a sweep.
#[derive(Clone, Debug, Serialize)]
pub struct Case {
    /// Seed of the displacement.
    pub seed: u64,
    /// Its amplitude.
    pub amplitude: f64,
    /// How the solve ended.
    pub status: SolverStatus,
    /// Interior-point factorizations.
    pub factorizations: usize,
    /// Polish factorizations.
    pub polish_factorizations: usize,
    /// Working-set rounds.
    pub rounds: usize,
    /// Edges in the last problem solved.
    pub edges: usize,
    /// The objective.
    pub objective: f64,
    /// The largest violation.
    pub max_violation: f64,
    /// Wall time (s).
    pub seconds: f64,
    /// Our objective minus Clarabel's, relative (with `clarabel`).
    pub clarabel_relative: Option<f64>,
}

fn instance(mesh: SweepMesh) -> Result<Instance> {
    match mesh {
        SweepMesh::Shirt => paper_shirt(),
        SweepMesh::Coarse => {
            let g = tshirt(TShirtPreset::Coarse)?;
            let topo = g.topology()?;
            let rest = g.rest_state(&topo)?;
            let masses = rest.masses(&topo, &g.faces, 0.15);
            Ok(Instance {
                name: "coarse shirt".into(),
                topo,
                rest,
                masses,
                x: g.pressed_flat_positions(),
                size: 0.55,
                amp: 0.25,
            })
        }
        SweepMesh::Grid(n) => grid(n, n - 2),
    }
}

/// Runs an inextensibility sweep; notes a line per case and the totals.
pub fn inextensible(o: &InextSweep, progress: &dyn Progress) -> Result<Vec<Case>> {
    let inst = instance(o.mesh)?;
    let params = InextensibleParams::default();
    let layer = InextensibilityLayer::new(&inst.topo, &inst.rest, &inst.masses, params)?;
    let mut cases = Vec::new();
    for seed in o.seeds.0..=o.seeds.1 {
        for &amp in &o.amplitudes {
            let rh = smooth_displacement(&inst.x, 0.55, amp, seed);
            let t0 = Instant::now();
            let sol = layer.forward(&rh)?;
            let s = &sol.stats;
            let mut c = Case {
                seed,
                amplitude: amp,
                status: s.status,
                factorizations: s.factorizations,
                polish_factorizations: s.polish_factorizations,
                rounds: s.working_set_rounds,
                edges: s.working_set_edges,
                objective: s.objective,
                max_violation: s.max_violation,
                seconds: t0.elapsed().as_secs_f64(),
                clarabel_relative: None,
            };
            progress.note(&format!(
                "seed {seed} amplitude {amp}: {}, {} + {} factorizations, {} rounds on {} edges, objective {:.12e}, max violation {:.1e}, {:.0} ms",
                c.status, c.factorizations, c.polish_factorizations, c.rounds, c.edges, c.objective,
                c.max_violation, c.seconds * 1e3
            ));
            if o.clarabel && !sol.is_identity() {
                let r = layer.solve_clarabel(&rh, ConicForm::Quadratic)?;
                let theirs = layer.objective(&r.r_star, &rh);
                let d = (c.objective - theirs) / theirs;
                progress.note(&format!(
                    "    objective minus Clarabel's, relative: {d:.2e}"
                ));
                c.clarabel_relative = Some(d);
            }
            cases.push(c);
        }
    }
    progress.note(&totals(&inst.name, &cases));
    Ok(cases)
}

/// The totals line of a sweep.
fn totals(name: &str, cases: &[Case]) -> String {
    let f: usize = cases
        .iter()
        .map(|c| c.factorizations + c.polish_factorizations)
        .sum();
    let rounds: usize = cases.iter().map(|c| c.rounds).sum();
    let polished = cases
        .iter()
        .filter(|c| c.status == SolverStatus::Polished)
        .count();
    let ms: f64 = cases.iter().map(|c| c.seconds).sum::<f64>() * 1e3;
    let mut line = format!(
        "{name}: {f} factorizations, {rounds} rounds, {polished} of {} polished, {ms:.0} ms",
        cases.len()
    );
    let rel: Vec<f64> = cases.iter().filter_map(|c| c.clarabel_relative).collect();
    if !rel.is_empty() {
        let lo = rel.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = rel.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        line.push_str(&format!(
            "\nobjective minus Clarabel's, relative: from {lo:.2e} to {hi:.2e}"
        ));
    }
    line
}

/// One case of a quasistatic sweep.
#[derive(Clone, Debug, Serialize)]
pub struct QsCase {
    /// μ.
    pub mu: f64,
    /// Seed of the distortion.
    pub seed: u64,
    /// Its amplitude.
    pub amplitude: f64,
    /// Newton iterations, factorizations and CG iterations (absent on failure).
    pub counts: Option<(usize, usize, usize)>,
    /// Wall time (s).
    pub seconds: f64,
    /// The error, on failure.
    pub error: Option<String>,
}

/// Runs the quasistatic sweep: seeds `1..=seeds`, strain amplitudes 0.15 and 0.3 of the
/// inflated `paper` shirt, at μ = 1, 0.1 and 0.01 (default parameters); notes a line per case
/// and the totals per μ.
pub fn quasistatic(seeds: u64, progress: &dyn Progress) -> Result<Vec<QsCase>> {
    let g = tshirt(TShirtPreset::Paper)?;
    let topo = g.topology()?;
    let rest = g.rest_state(&topo)?;
    let masses = rest.masses(&topo, &g.faces, 0.15);
    let layer = QuasistaticLayer::new(&topo, &rest, &masses, QuasistaticParams::default())?;
    let base = g.pillow_positions(0.1);
    let mut cases = Vec::new();
    for mu in [1.0, 0.1, 0.01] {
        let first = cases.len();
        for seed in 1..=seeds {
            for amplitude in [0.15, 0.3] {
                let rh = smooth_displacement(&base, 0.6, amplitude, seed);
                let t0 = Instant::now();
                let out = layer.forward(&rh, &Mu::Global(mu));
                let seconds = t0.elapsed().as_secs_f64();
                let head = format!("μ {mu} seed {seed} amplitude {amplitude}");
                let (counts, error) = match out {
                    Ok(sol) => {
                        let s = &sol.stats;
                        let c = (s.newton_iterations, s.factorizations, s.cg_iterations);
                        progress.note(&format!(
                            "{head}: {} Newton iterations, {} factorizations, {} CG iterations, {:.0} ms",
                            c.0, c.1, c.2, seconds * 1e3
                        ));
                        (Some(c), None)
                    }
                    Err(e) => {
                        progress.note(&format!("{head}: failed: {e}"));
                        (None, Some(e.to_string()))
                    }
                };
                cases.push(QsCase {
                    mu,
                    seed,
                    amplitude,
                    counts,
                    seconds,
                    error,
                });
            }
        }
        let these = &cases[first..];
        let failed = these.iter().filter(|c| c.error.is_some()).count();
        let its: usize = these.iter().filter_map(|c| c.counts).map(|c| c.0).sum();
        let ms: f64 = these
            .iter()
            .filter(|c| c.error.is_none())
            .map(|c| c.seconds)
            .sum::<f64>()
            * 1e3;
        progress.note(&format!(
            "μ {mu}: {} cases, {failed} failed, {its} Newton iterations, {ms:.0} ms",
            these.len()
        ));
    }
    Ok(cases)
}
