//! `coerce bench inextensible`: our projection against Clarabel on six families of inputs,
//! forward and backward, the peer measured in the same run on the same input.
//!
//! | family | inputs |
//! |---|---|
//! | network | trained-network outputs of the `paper` shirt (OBJ files, `--network`) |
//! | smooth | smooth random displacements of 10–30 % (the shirt, a 55 × 54 grid) |
//! | strong | strong stretches, 40–70 %: half or more of the edges end active |
//! | uniform | a uniform stretch of 15 % plus a wave: nearly every edge ends active |
//! | foreign | a garment mesh that is not ours (`--foreign`), strong and uniform |
//! | size | the grid at 4× and 16× the vertices, smooth and strong |
//!
//! Clarabel runs at its default tolerances (what its users run) for the time, and at tight
//! ones for the optimum our objective is compared with. Its timed solves alternate with ours
//! (`Options::clarabel_repeat` of them), so a drift of the host's speed moves both medians.

use super::{grid, median, paper_shirt, Instance};
use crate::{ExperimentError, Progress, Result};
use coerce_mesh::obj::read_obj;
use coerce_physics::bench::{random_vec, smooth_displacement, stretch_ratios, uniform_stretch};
use coerce_physics::inextensible::reference::{ClarabelAccuracy, ConicForm};
use coerce_physics::{InextensibilityLayer, InextensibleParams, InextensibleStats};
use serde::Serialize;
use std::path::PathBuf;
use std::time::Instant;

/// What to run.
#[derive(Clone, Debug)]
pub struct Options {
    /// Repetitions per instance (the median is reported).
    pub repeat: usize,
    /// Skip the `size` family (the 4× and 16× grids).
    pub small: bool,
    /// Our solver on every edge from the start, without the working set.
    pub working_set: bool,
    /// The active-set Newton method first (the default solver).
    pub active_set: bool,
    /// Trained-network outputs of the `paper` shirt.
    pub network: Vec<NetworkInput>,
    /// A garment mesh that is not ours (OBJ; its positions are its rest state).
    pub foreign: Option<PathBuf>,
    /// Only these families (all when empty).
    pub families: Vec<Family>,
    /// Also time the interior point first (without the active-set Newton method), in the same
    /// run: the solver before it.
    pub compare_interior_point: bool,
    /// Clarabel's timed solves (default tolerances) per instance, each right after one of
    /// ours, so that both medians come from the same minutes (at least 1).
    pub clarabel_repeat: usize,
}

/// One trained-network output of the network family.
#[derive(Clone, Debug)]
pub struct NetworkInput {
    /// The prediction (OBJ, the rest mesh's vertex order).
    pub prediction: PathBuf,
    /// The rest mesh (OBJ, pressed flat, with its faces), e.g. docs/bench_inputs/paper_mh_rest.obj
    /// for the `paper` shirt fitted to the MakeHuman body; `None`: the built-in `paper` shirt.
    pub rest: Option<PathBuf>,
}

/// A family of inputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Family {
    /// Trained-network outputs of the `paper` shirt.
    Network,
    /// Smooth random displacements of 10–30 %.
    Smooth,
    /// Strong stretches of 40–70 %.
    Strong,
    /// A uniform stretch plus a wave.
    Uniform,
    /// A garment mesh that is not ours, strong and uniform.
    Foreign,
    /// The grid at 4× and 16× the vertices.
    Size,
}

impl Family {
    /// Every family, in table order.
    pub const ALL: [Family; 6] = [
        Family::Network,
        Family::Smooth,
        Family::Strong,
        Family::Uniform,
        Family::Foreign,
        Family::Size,
    ];
}

impl std::str::FromStr for Family {
    type Err = ExperimentError;
    fn from_str(s: &str) -> Result<Self> {
        Family::ALL
            .into_iter()
            .find(|f| format!("{f:?}").to_lowercase() == s)
            .ok_or_else(|| {
                ExperimentError::Input(format!(
                    "unknown family {s:?} (network, smooth, strong, uniform, foreign, size)"
                ))
            })
    }
}

/// One instance's figures.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// Its family.
    pub family: Family,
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
    /// Median backward time (s), one VJP (its factorization included).
    pub backward_seconds: f64,
    /// Relative error of a JVP against central differences of the forward pass.
    pub jvp_error: f64,
    /// Clarabel's iterations at its default tolerances.
    pub clarabel_iterations: u32,
    /// Clarabel's time at its default tolerances (s), the median of
    /// [`Row::clarabel_repeats`] solves interleaved with ours.
    pub clarabel_seconds: f64,
    /// How many solves [`Row::clarabel_seconds`] is the median of.
    pub clarabel_repeats: usize,
    /// `(ours − Clarabel's) / Clarabel's` objective, Clarabel at tight tolerances.
    pub objective_vs_clarabel: f64,
    /// With the interior point first: median forward time (s), and its factorizations
    /// (interior point + active pattern), when compared.
    pub interior_point_first: Option<(f64, usize, usize)>,
}

impl Row {
    /// Edges active at our solution, as a fraction.
    pub fn active_fraction(&self) -> f64 {
        self.stats.active_constraints as f64 / self.edges as f64
    }
    /// Clarabel's time over ours.
    pub fn speedup(&self) -> f64 {
        self.clarabel_seconds / self.stats.forward_seconds
    }
}

/// A mesh and one prediction of it.
struct Case {
    family: Family,
    name: String,
    mesh: Instance,
    r_hat: Vec<f64>,
}

const HEADER: &str = "| family | instance | vertices | edges > 1+ε (max stretch) | active at r* | ours: status | ours: interior-point iterations, active-set Newton steps | ours: factorizations (interior point + active pattern) | ours: forward ms | ours: backward ms | JVP vs differences | Clarabel: iterations | Clarabel: ms | speed-up | objective − Clarabel's (rel.) | interior point first: forward ms (factorizations), speed-up |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|";

/// Runs the benchmark; notes the table, then each family's worst speed-up and backward.
pub fn run(o: &Options, progress: &dyn Progress) -> Result<Vec<Row>> {
    let wanted = |f| o.families.is_empty() || o.families.contains(&f);
    progress.note(HEADER);
    let mut rows: Vec<Row> = Vec::new();
    for family in Family::ALL.into_iter().filter(|&f| wanted(f)) {
        for case in cases(family, o)? {
            let row = one(&case, o)?;
            progress.note(&line(&row));
            rows.push(row);
        }
    }
    progress.note(&summary(&rows));
    Ok(rows)
}

/// How a case's prediction is made from its mesh's positions (seed 7).
#[derive(Clone, Copy, Debug)]
enum Stretch {
    /// Smooth random displacements with this strain amplitude (a fraction).
    Smooth(f64),
    /// A uniform stretch by 1.15 plus a wave of 5 %.
    Uniform,
}

impl Stretch {
    fn apply(self, m: &Instance) -> Vec<f64> {
        match self {
            Stretch::Smooth(amp) => smooth_displacement(&m.x, m.size, amp, 7),
            Stretch::Uniform => uniform_stretch(&m.x, 1.15, 0.05, m.size, 7),
        }
    }

    fn label(self) -> String {
        match self {
            Stretch::Smooth(amp) => format!("{:.0} %", 100.0 * amp),
            Stretch::Uniform => "×1.15 + wave".into(),
        }
    }
}

/// The case `"{name}, {stretch}"` of `mesh`.
fn stretched(family: Family, name: &str, mesh: Instance, stretch: Stretch) -> Case {
    Case {
        family,
        name: format!("{name}, {}", stretch.label()),
        r_hat: stretch.apply(&mesh),
        mesh,
    }
}

/// The instances of a family.
fn cases(family: Family, o: &Options) -> Result<Vec<Case>> {
    use Stretch::{Smooth, Uniform};
    type MeshFn = fn() -> Result<Instance>;
    let (grid_55, grid_110, grid_220): (MeshFn, MeshFn, MeshFn) =
        (|| grid(55, 54), || grid(110, 108), || grid(220, 216));
    let plan: Vec<(MeshFn, Stretch)> = match family {
        Family::Network => return network_cases(&o.network),
        Family::Foreign => return o.foreign.as_deref().map_or(Ok(Vec::new()), foreign_cases),
        Family::Size if o.small => return Ok(Vec::new()),
        Family::Smooth => vec![
            (paper_shirt, Smooth(0.15)),
            (paper_shirt, Smooth(0.25)),
            (grid_55, Smooth(0.3)),
        ],
        Family::Strong => vec![
            (paper_shirt, Smooth(0.5)),
            (paper_shirt, Smooth(0.7)),
            (grid_55, Smooth(0.6)),
        ],
        Family::Uniform => vec![(paper_shirt, Uniform), (grid_55, Uniform)],
        Family::Size => vec![
            (grid_110, Smooth(0.3)),
            (grid_110, Smooth(0.6)),
            (grid_220, Smooth(0.6)),
        ],
    };
    plan.into_iter()
        .map(|(mesh, stretch)| {
            let m = mesh()?;
            let name = m.name.clone();
            Ok(stretched(family, &name, m, stretch))
        })
        .collect()
}

/// The network family: each OBJ a prediction of the `paper` shirt, on its rest mesh.
fn network_cases(inputs: &[NetworkInput]) -> Result<Vec<Case>> {
    let mut out = Vec::new();
    for NetworkInput {
        prediction: path,
        rest,
    } in inputs
    {
        let shirt = match rest {
            Some(r) => super::from_obj(r)?,
            None => paper_shirt()?,
        };
        let r_hat = read_obj(path)?.positions;
        if r_hat.len() != shirt.x.len() {
            return Err(ExperimentError::Input(format!(
                "{}: {} vertices, its rest mesh has {}",
                path.display(),
                r_hat.len() / 3,
                shirt.x.len() / 3
            )));
        }
        let name = path.file_stem().map(|s| s.to_string_lossy().into_owned());
        out.push(Case {
            family: Family::Network,
            name: name.unwrap_or_default(),
            mesh: shirt,
            r_hat,
        });
    }
    Ok(out)
}

/// The foreign family: the garment in `path` under a strong and a uniform stretch.
fn foreign_cases(path: &std::path::Path) -> Result<Vec<Case>> {
    let name = path.file_stem().map(|s| s.to_string_lossy().into_owned());
    let name = name.unwrap_or_default();
    [Stretch::Smooth(0.5), Stretch::Uniform]
        .into_iter()
        .map(|stretch| {
            Ok(stretched(
                Family::Foreign,
                &name,
                super::from_obj(path)?,
                stretch,
            ))
        })
        .collect()
}

/// One instance: ours `repeat` times (medians), a JVP against central differences, Clarabel
/// once at each accuracy.
fn one(case: &Case, o: &Options) -> Result<Row> {
    let inst = &case.mesh;
    let params = InextensibleParams::default()
        .with_working_set(o.working_set)
        .with_active_set(o.active_set);
    let layer = InextensibilityLayer::new(&inst.topo, &inst.rest, &inst.masses, params)?;
    let rh = &case.r_hat;
    let st = stretch_ratios(rh, &inst.topo.edges, &inst.rest.edge_lengths);
    let g: Vec<f64> = random_vec(rh.len(), 3);
    let (mut f, mut bw, mut peer) = (vec![], vec![], vec![]);
    let mut stats = InextensibleStats::default();
    let mut clarabel_iterations = 0;
    let theirs = o.clarabel_repeat.max(1);
    alternate(
        o.repeat.max(1),
        theirs,
        || {
            let t = Instant::now();
            let sol = layer.forward(rh)?;
            f.push(t.elapsed().as_secs_f64());
            let t = Instant::now();
            sol.vjp(&g)?;
            bw.push(t.elapsed().as_secs_f64());
            stats = sol.stats;
            Ok(())
        },
        || {
            let t = Instant::now();
            let c =
                layer.solve_clarabel_with(rh, ConicForm::Quadratic, ClarabelAccuracy::Default)?;
            peer.push(t.elapsed().as_secs_f64());
            clarabel_iterations = c.iterations;
            Ok(())
        },
    )?;
    stats.forward_seconds = median(f);
    let jvp_error = jvp_error(&layer, rh)?;
    let interior_point_first = match o.compare_interior_point {
        true => Some(interior_point_first(inst, rh, o)?),
        false => None,
    };
    let tight = layer.solve_clarabel(rh, ConicForm::Quadratic)?;
    Ok(Row {
        family: case.family,
        instance: case.name.clone(),
        vertices: inst.topo.n_vertices,
        edges: inst.topo.edges.len(),
        stretched_edges: st.iter().filter(|&&s| s > 1.1).count(),
        max_stretch: st.iter().cloned().fold(0.0, f64::max),
        objective_vs_clarabel: (stats.objective - tight.objective) / tight.objective,
        stats,
        backward_seconds: median(bw),
        jvp_error,
        clarabel_iterations,
        clarabel_seconds: median(peer),
        clarabel_repeats: theirs,
        interior_point_first,
    })
}

/// Runs `ours` `n_ours` times and `theirs` `n_theirs` times, alternating (ours first; the
/// longer one's extra runs at the end), so that a drift of the host's speed reaches both.
fn alternate(
    n_ours: usize,
    n_theirs: usize,
    mut ours: impl FnMut() -> Result<()>,
    mut theirs: impl FnMut() -> Result<()>,
) -> Result<()> {
    for k in 0..n_ours.max(n_theirs) {
        if k < n_ours {
            ours()?;
        }
        if k < n_theirs {
            theirs()?;
        }
    }
    Ok(())
}

/// The forward pass with the interior point first: median time, factorizations.
fn interior_point_first(inst: &Instance, rh: &[f64], o: &Options) -> Result<(f64, usize, usize)> {
    let params = InextensibleParams::default()
        .with_working_set(o.working_set)
        .with_active_set(false);
    let layer = InextensibilityLayer::new(&inst.topo, &inst.rest, &inst.masses, params)?;
    let mut times = Vec::new();
    let mut st = InextensibleStats::default();
    for _ in 0..o.repeat.max(1) {
        let t = Instant::now();
        st = layer.forward(rh)?.stats;
        times.push(t.elapsed().as_secs_f64());
    }
    Ok((median(times), st.factorizations, st.polish_factorizations))
}

/// `‖J v − (r*(r̂ + h v) − r*(r̂ − h v)) / 2h‖ / ‖J v‖` along a random direction, `h` a
/// millionth of the mean edge bound.
fn jvp_error(layer: &InextensibilityLayer, rh: &[f64]) -> Result<f64> {
    let v = random_vec(rh.len(), 11);
    let b = layer.edge_bounds();
    let h = 1e-6 * b.iter().sum::<f64>() / b.len() as f64;
    let jv = layer.forward(rh)?.jvp(&v)?;
    let shifted = |s: f64| -> Vec<f64> { rh.iter().zip(&v).map(|(a, d)| a + s * h * d).collect() };
    let (p, m) = (
        layer.forward(&shifted(1.0))?,
        layer.forward(&shifted(-1.0))?,
    );
    let (mut num, mut den) = (0.0f64, 0.0f64);
    for k in 0..rh.len() {
        let fd = (p.r_star[k] - m.r_star[k]) / (2.0 * h);
        num += (jv[k] - fd).powi(2);
        den += jv[k].powi(2);
    }
    Ok((num / den.max(1e-300)).sqrt())
}

/// The table line of a row.
fn line(r: &Row) -> String {
    let s = &r.stats;
    format!(
        "| {:?} | {} | {} | {} ({:.2}) | {:.0} % | {:?} | {}, {} | {} + {} | {:.1} | {:.2} | {:.1e} | {} | {:.0} | {:.1}× | {:.1e} | {} |",
        r.family,
        r.instance,
        r.vertices,
        r.stretched_edges,
        r.max_stretch,
        100.0 * r.active_fraction(),
        s.status,
        s.iterations,
        s.active_set_iterations,
        s.factorizations,
        s.polish_factorizations,
        s.forward_seconds * 1e3,
        r.backward_seconds * 1e3,
        r.jvp_error,
        r.clarabel_iterations,
        r.clarabel_seconds * 1e3,
        r.speedup(),
        r.objective_vs_clarabel,
        match r.interior_point_first {
            Some((t, f, pf)) => format!(
                "{:.1} ({f} + {pf}), {:.1}×",
                t * 1e3,
                r.clarabel_seconds / t
            ),
            None => "–".into(),
        },
    )
}

/// Each family's worst speed-up and slowest backward up to 4500 vertices.
fn summary(rows: &[Row]) -> String {
    let mut out = String::from("\n| family | worst speed-up (instance) | slowest backward ≤ 4500 vertices |\n|---|---|---|");
    for family in Family::ALL {
        let of: Vec<&Row> = rows.iter().filter(|r| r.family == family).collect();
        let Some(worst) = of.iter().min_by(|a, b| a.speedup().total_cmp(&b.speedup())) else {
            continue;
        };
        // (no instance of the family that small, as in `size`: a dash)
        let slowest = of
            .iter()
            .filter(|r| r.vertices <= 4500)
            .map(|r| r.backward_seconds)
            .reduce(f64::max)
            .map_or_else(|| "–".to_string(), |s| format!("{:.2} ms", s * 1e3));
        out += &format!(
            "\n| {family:?} | {:.1}× ({}) | {slowest} |",
            worst.speedup(),
            worst.instance,
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;

    #[test]
    fn our_runs_and_clarabels_alternate_and_the_longer_one_finishes_last() {
        for (a, b, want) in [
            (3, 3, "ababab"),
            (3, 1, "abaa"),
            (1, 3, "abbb"),
            (2, 2, "abab"),
        ] {
            let order = RefCell::new(String::new());
            alternate(
                a,
                b,
                || {
                    order.borrow_mut().push('a');
                    Ok(())
                },
                || {
                    order.borrow_mut().push('b');
                    Ok(())
                },
            )
            .unwrap();
            assert_eq!(order.into_inner(), want, "{a} of ours, {b} of Clarabel's");
        }
    }

    #[test]
    fn a_failing_run_stops_the_alternation_with_its_error() {
        let mut runs = 0;
        let e = alternate(
            3,
            3,
            || {
                runs += 1;
                Err(ExperimentError::Input("solver failed".into()))
            },
            || unreachable!("Clarabel runs after ours"),
        );
        assert!(matches!(e, Err(ExperimentError::Input(_))));
        assert_eq!(runs, 1);
    }
}
