//! One ground-truth sample: the garment on the body, driven from the neutral drape to a pose
//! and settled (Issue 5).
//!
//! A [`Scene`] holds the garment, the body and the simulator. Its neutral drape (the initial
//! placement settled under gravity on the body in the neutral pose) is the shrink-wrap
//! reference of the embedding: r̃(θ) and the local frames come from binding it to the body.
//! [`Scene::simulate`] drives the body along a smooth path from the neutral pose to the target
//! pose, starting from the drape at rest, then settles, with a stronger velocity damping
//! ([`SampleParams::settle_damping`]), until the largest vertex speed is below a threshold.
//! Every sample starts from the same drape, so samples are independent of each other and of
//! the order (or the machine) they are computed in.

use crate::{ClothSim, Result, SimError, SimParams, StepStats, Stepping};
use coerce_body::placement::{place_garment, Outfit};
use coerce_body::{Body, Pose};
use coerce_mesh::garment::Garment;
use coerce_mesh::{RestState, Topology};
use coerce_physics::SolverStatus;
use std::time::Instant;

/// How a sample is driven and settled.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SampleParams {
    /// Duration of the drive from the neutral pose to the target (s).
    pub drive_seconds: f64,
    /// Time step of the drive (s). The default, 0.08 s, drives in 5 steps: on the `paper`
    /// shirt it gives the same rejection rate and penetration as 10 steps of 0.04 s, where 3
    /// steps let the body move through the cloth (docs/BENCHMARKS.md, "Simulator and data set").
    pub drive_dt: f64,
    /// Time step of the settling phase (s). The default, 0.1 s, ends as close to rest as
    /// 0.05 s did (continued settling moves the cloth 1.5 mm RMS against 1.4), where 0.2 s
    /// ends farther from it (2.3 mm; docs/BENCHMARKS.md, "Simulator and data set").
    pub settle_dt: f64,
    /// Settled when the largest vertex speed is below this (m/s).
    pub settle_speed: f64,
    /// Longest settling phase (s); a sample that has not settled by then is reported as such.
    pub max_settle_seconds: f64,
    /// Duration of the neutral drape (s).
    pub drape_seconds: f64,
    /// Time step of the neutral drape (s).
    pub drape_dt: f64,
    /// Velocity damping rate (1/s) of the settling phase; `None`: the simulator's
    /// [`SimParams::damping`], as in data sets from before this field existed. Settling looks
    /// for the rest state, not for dynamics worth resolving: a stronger damping takes the cloth
    /// there in fewer steps (measured in docs/BENCHMARKS.md, "Simulator and data set").
    #[serde(default)]
    pub settle_damping: Option<f64>,
}

impl Default for SampleParams {
    fn default() -> Self {
        SampleParams {
            drive_seconds: 0.4,
            drive_dt: 0.08,
            settle_dt: 0.1,
            settle_speed: 0.05,
            max_settle_seconds: 1.0,
            drape_seconds: 1.5,
            drape_dt: 0.02,
            settle_damping: Some(5.0),
        }
    }
}

/// What one sample did.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub struct SampleStats {
    /// Time steps of the drive.
    pub drive_steps: usize,
    /// Time steps of the settling phase.
    pub settle_steps: usize,
    /// Simulated settling time (s).
    pub settle_seconds: f64,
    /// Whether the largest speed fell below the threshold.
    pub settled: bool,
    /// Largest vertex speed at the end (m/s).
    pub final_speed: f64,
    /// Deepest penetration into the body at the end (m).
    pub max_penetration: f64,
    /// Largest relative edge stretch at the end.
    pub max_stretch: f64,
    /// Self-collision corrections over the whole sample.
    pub self_collisions: usize,
    /// Steps in which the self-collision repulsion acted.
    pub self_collision_steps: usize,
    /// Newton iterations over the whole sample.
    pub newton_iterations: usize,
    /// Steps retried with a halved time step after a failed implicit solve.
    pub retries: usize,
    /// Steps whose implicit solve used its whole Newton budget without reaching the tolerance.
    #[serde(default)]
    pub inexact_steps: usize,
    /// Edge corrections of the final exact strain limiting.
    pub final_corrections: usize,
    /// Vertices in contact with the body at the end.
    pub contacts: usize,
    /// Wall time of the drive (s).
    pub drive_wall_seconds: f64,
    /// Wall time of the settling (s), the final projection excluded.
    pub settle_wall_seconds: f64,
    /// Wall time of the final strain limiting and contact projection (s).
    #[serde(default)]
    pub finalize_wall_seconds: f64,
}

/// The garment, the body and the simulator.
pub struct Scene {
    /// The body.
    pub body: Body,
    /// The garment.
    pub garment: Garment,
    /// Its topology.
    pub topo: Topology,
    /// Its rest state.
    pub rest: RestState,
    /// Lumped masses (kg).
    pub masses: Vec<f64>,
    /// The simulator.
    pub sim: ClothSim,
    /// Sample parameters.
    pub params: SampleParams,
    /// The neutral drape bound to the body (the embedding's reference).
    pub outfit: Outfit,
}

/// Area density of the shirt's cloth (kg/m²).
pub const CLOTH_DENSITY: f64 = 0.15;

impl Scene {
    /// Builds the scene and computes the neutral drape from the initial placement
    /// (`hem` height, 1 cm margin), or reuses `drape` when given (for example from a data
    /// set's files).
    pub fn new(
        body: Body,
        garment: Garment,
        hem: f64,
        sim_params: SimParams,
        params: SampleParams,
        drape: Option<Vec<f64>>,
    ) -> Result<Scene> {
        let topo = garment
            .topology()
            .map_err(|e| SimError::Input(e.to_string()))?;
        let rest = garment
            .rest_state(&topo)
            .map_err(|e| SimError::Input(e.to_string()))?;
        let masses = rest.masses(&topo, &garment.faces, CLOTH_DENSITY);
        let sim = ClothSim::new(&topo, &garment.faces, &rest, &masses, sim_params)?;
        let drape = match drape {
            Some(d) => {
                if d.len() != 3 * garment.n_vertices || d.iter().any(|v| !v.is_finite()) {
                    return Err(SimError::Input(format!(
                        "drape: {} values for {} vertices, or not finite",
                        d.len(),
                        garment.n_vertices
                    )));
                }
                d
            }
            None => {
                let neutral = Pose::neutral(coerce_body::BodyModel::skeleton(&body));
                let posed = body.posed(&neutral).map_err(body_err)?;
                let mut x = place_garment(&garment, &posed, hem, 0.01);
                let mut v = vec![0.0; x.len()];
                let steps = (params.drape_seconds / params.drape_dt).round().max(1.0) as usize;
                for _ in 0..steps {
                    step_retrying(
                        &sim,
                        &mut x,
                        &mut v,
                        &posed,
                        Stepping {
                            dt: params.drape_dt,
                            damping: sim.params.damping,
                        },
                        &mut 0,
                    )?;
                }
                sim.finalize(&mut x, Some(&posed));
                x
            }
        };
        let outfit = Outfit::bind(&body, drape).map_err(body_err)?;
        Ok(Scene {
            body,
            garment,
            topo,
            rest,
            masses,
            sim,
            params,
            outfit,
        })
    }

    /// The neutral drape.
    pub fn drape(&self) -> &[f64] {
        &self.outfit.placed
    }

    /// Simulates one sample: from the drape at rest in the neutral pose, along the smooth path
    /// to `target`, then settling. Returns the final positions r_T.
    pub fn simulate(&self, target: &Pose) -> Result<(Vec<f64>, SampleStats)> {
        self.simulate_observed(target, &mut |_, _| {})
    }

    /// [`Scene::simulate`], calling `frame(positions, pose)` with the drape first, then after
    /// every drive and settling step, and last with r_T (after the final strain limiting and
    /// contact projection): the sample's simulation as frames, for animations.
    pub fn simulate_observed(
        &self,
        target: &Pose,
        frame: &mut dyn FnMut(&[f64], &Pose),
    ) -> Result<(Vec<f64>, SampleStats)> {
        let sk = coerce_body::BodyModel::skeleton(&self.body);
        sk.check(target).map_err(body_err)?;
        let neutral = Pose::neutral(sk);
        let p = &self.params;
        let mut x = self.drape().to_vec();
        let mut v = vec![0.0; x.len()];
        let mut st = SampleStats::default();
        frame(&x, &neutral);
        let t0 = Instant::now();
        let drive = (p.drive_seconds / p.drive_dt).ceil().max(1.0) as usize;
        let note = |s: &StepStats, st: &mut SampleStats| {
            st.newton_iterations += s.newton_iterations;
            st.inexact_steps += (s.solve_status == SolverStatus::BudgetReached) as usize;
            st.self_collisions += s.self_collisions;
            st.self_collision_steps += (s.self_collisions > 0) as usize;
        };
        for k in 1..=drive {
            let pose = coerce_body::sampler::path(&neutral, target, k as f64 / drive as f64);
            let posed = self.body.posed(&pose).map_err(body_err)?;
            let s = step_retrying(
                &self.sim,
                &mut x,
                &mut v,
                &posed,
                Stepping {
                    dt: p.drive_seconds / drive as f64,
                    damping: self.sim.params.damping,
                },
                &mut st.retries,
            )?;
            note(&s, &mut st);
            frame(&x, &pose);
        }
        st.drive_steps = drive;
        st.drive_wall_seconds = t0.elapsed().as_secs_f64();
        let t1 = Instant::now();
        let posed = self.body.posed(target).map_err(body_err)?;
        let settle = (p.max_settle_seconds / p.settle_dt).ceil().max(1.0) as usize;
        let settle_damping = p.settle_damping.unwrap_or(self.sim.params.damping);
        let mut last = StepStats::default();
        for _ in 0..settle {
            last = step_retrying(
                &self.sim,
                &mut x,
                &mut v,
                &posed,
                Stepping {
                    dt: p.settle_dt,
                    damping: settle_damping,
                },
                &mut st.retries,
            )?;
            tracing::trace!("settle {}: {last:?}", st.settle_steps);
            note(&last, &mut st);
            frame(&x, target);
            st.settle_steps += 1;
            if last.max_speed < p.settle_speed {
                st.settled = true;
                break;
            }
        }
        st.settle_seconds = st.settle_steps as f64 * p.settle_dt;
        st.settle_wall_seconds = t1.elapsed().as_secs_f64();
        if tracing::enabled!(tracing::Level::TRACE) {
            trace_stretch(&self.topo, &self.rest, &x, &posed);
        }
        let t2 = Instant::now();
        st.final_corrections = self.sim.finalize(&mut x, Some(&posed));
        frame(&x, target);
        let pen = (0..x.len() / 3)
            .map(|i| -crate::Sdf::eval(&posed, coerce_mesh::vec3(&x, i)).0)
            .fold(0.0, f64::max);
        st.final_speed = last.max_speed;
        st.max_penetration = pen;
        st.max_stretch = self.sim.max_stretch(&x);
        st.contacts = last.contacts;
        st.finalize_wall_seconds = t2.elapsed().as_secs_f64();
        Ok((x, st))
    }
}

/// Prints the most stretched edges and how deep their vertices are (diagnostics).
fn trace_stretch(topo: &Topology, rest: &RestState, x: &[f64], body: &dyn crate::Sdf) {
    let r = coerce_mesh::edge_ratios(x, &topo.edges, &rest.edge_lengths);
    let mut idx: Vec<usize> = (0..r.len()).collect();
    idx.sort_by(|&a, &b| r[b].total_cmp(&r[a]));
    let over = r.iter().filter(|&&v| v > 1.1).count();
    tracing::trace!("before the final projection: {over} edges over 1.1");
    for &e in idx.iter().take(8) {
        let [i, j] = topo.edges[e];
        let p = |k: usize| coerce_mesh::vec3(x, k);
        tracing::trace!(
            "  edge {e} ({i}, {j}) ratio {:.3} at {:.3?}, sdf {:.4} {:.4}",
            r[e],
            p(i),
            body.eval(p(i)).0,
            body.eval(p(j)).0
        );
    }
}

fn body_err(e: coerce_body::BodyError) -> SimError {
    SimError::Input(e.to_string())
}

/// One step of `dt`; a failed implicit solve is retried as two steps of `dt/2` (up to
/// [`crate::SimParams::max_halvings`] halvings) from the same state. The stats are those of the last sub-step, with the
/// iteration and correction counts summed.
fn step_retrying(
    sim: &ClothSim,
    x: &mut [f64],
    v: &mut [f64],
    sdf: &dyn crate::Sdf,
    step: Stepping,
    retries: &mut usize,
) -> Result<StepStats> {
    step_halving(sim, x, v, sdf, step, 0, retries)
}

fn step_halving(
    sim: &ClothSim,
    x: &mut [f64],
    v: &mut [f64],
    sdf: &dyn crate::Sdf,
    step: Stepping,
    depth: usize,
    retries: &mut usize,
) -> Result<StepStats> {
    let (x0, v0) = (x.to_vec(), v.to_vec());
    match sim.step(x, v, Some(sdf), step) {
        Err(_) if depth < sim.params.max_halvings => {
            *retries += 1;
            x.copy_from_slice(&x0);
            v.copy_from_slice(&v0);
            let half = Stepping {
                dt: step.dt / 2.0,
                ..step
            };
            let a = step_halving(sim, x, v, sdf, half, depth + 1, retries)?;
            let b = step_halving(sim, x, v, sdf, half, depth + 1, retries)?;
            Ok(StepStats {
                newton_iterations: a.newton_iterations + b.newton_iterations,
                self_collisions: a.self_collisions + b.self_collisions,
                strain_corrections: a.strain_corrections + b.strain_corrections,
                ..b
            })
        }
        r => r,
    }
}
