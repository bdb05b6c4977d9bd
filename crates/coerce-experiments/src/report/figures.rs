//! The figures of the first test sample: stretch colour maps of every output (Figs. 4 and
//! 8), textured close-ups, the μ sweep (Fig. 7) and the learned μ_i (Fig. 10).

use crate::pipeline::{Evaluated, PipelineOptions};
use crate::plan::{Plan, RunKey};
use crate::Result;
use coerce_body::{Body, BodyModel, Pose};
use coerce_mesh::garment::Garment;
use coerce_net::prior::Prior;
use coerce_physics::Mu;
use coerce_render::{strip, vertex_stretch_colors, Camera, Image, Paint, View};
use coerce_sim::data::{self, DataSet};
use std::fmt::Write as _;

/// The posed body of the first test sample and the garment, for drawing.
struct Scene {
    body: Body,
    bx: Vec<f64>,
    garment: Garment,
    edges: Vec<[usize; 2]>,
    rest_lengths: Vec<f64>,
}

impl Scene {
    /// Front views of the shirt at `items` (positions, per-vertex colours), side by side.
    fn stretch_strip(&self, items: &[(&[f64], Vec<[f32; 3]>)]) -> Result<Image> {
        let cam = Camera::framing(View::Front, &self.bx, 300, 400);
        let paints: Vec<(&[f64], Paint)> =
            items.iter().map(|(x, c)| (*x, Paint::Vertex(c))).collect();
        Ok(strip(
            &cam,
            (&self.bx, self.body.faces()),
            &self.garment.faces,
            &paints,
        )?)
    }

    /// The stretch colours of `x`.
    fn stretch(&self, x: &[f64]) -> Vec<[f32; 3]> {
        vertex_stretch_colors(x, &self.edges, &self.rest_lengths)
    }
}

/// Draws the first test sample's figures into the output folder and their sections into
/// `md` (nothing without a test sample).
pub fn first_test_sample(
    md: &mut String,
    opts: &PipelineOptions,
    ds: &DataSet,
    ev: &Evaluated,
) -> Result<()> {
    let test = &ds.splits[2];
    if test.len == 0 {
        return Ok(());
    }
    let n = ds.meta.n_vertices;
    let body = Body::new(ds.meta.spec.body, ds.meta.spec.body_resolution)?;
    let dofs = ds.meta.dof_names.len();
    let bx = body.skin(&Pose(test.theta[..dofs].to_vec()))?;
    let garment = data::garment(&ds.meta.spec.garment, ds.meta.spec.body)?;
    let topo = garment.topology()?;
    let rest = garment.rest_state(&topo)?;
    let inext = Prior::inextensible(&topo, &rest, &ds.masses, 0.1)?;
    let qs = Prior::default_quasistatic(&topo, &rest, &ds.masses)?;
    let sc = Scene {
        body,
        bx,
        garment,
        edges: topo.edges.clone(),
        rest_lengths: rest.edge_lengths.clone(),
    };
    let truth = test.r_t[..3 * n].to_vec();
    let base_pred = ev.runs[0].trainer.predict(test, &[0])?.remove(0);
    let shots = shots(opts, ev, (&inext, &qs), &truth, &base_pred)?;
    let items: Vec<(&[f64], Vec<[f32; 3]>)> =
        shots.iter().map(|(_, x)| (&x[..], sc.stretch(x))).collect();
    sc.stretch_strip(&items)?
        .save_png(&opts.out.join("test0_stretch.png"))?;
    closeups(&sc, &shots)?.save_png(&opts.out.join("test0_closeup.png"))?;
    let postprocess_mus = Plan::new(opts.full, opts.mu, opts.families).postprocess_mus;
    if opts.full && !postprocess_mus.is_empty() {
        mu_sweep(md, opts, &sc, &qs, (&truth, &base_pred), &postprocess_mus)?;
        if let Some(r) = ev.find(RunKey::LearnedMuPerVertex) {
            mu_i(md, opts, &sc, &r.trainer.state.log_mu, &truth)?;
        }
    }
    let names: Vec<&str> = shots.iter().map(|s| s.0.as_str()).collect();
    let _ = writeln!(
        md,
        "## Stretch colour maps (Figs. 4 and 8)\n\nFirst test sample, left to right: {}. White = rest length, red = 1.25× stretched, blue = 0.75× compressed.\n\n![test sample 0](test0_stretch.png)\n\nClose-ups of the chest in the same order, with a pattern-space checkerboard (3 cm squares): distorted squares are in-plane stretch or shear.\n\n![test sample 0, close-ups](test0_closeup.png)\n",
        names.join(", ")
    );
    Ok(())
}

/// The outputs drawn: the truth, the network, each postprocess of the baseline and each
/// prior run with its postprocess (with `--report-only` either run may be absent).
fn shots(
    opts: &PipelineOptions,
    ev: &Evaluated,
    (inext, qs): (&Prior, &Prior),
    truth: &[f64],
    base_pred: &[f64],
) -> Result<Vec<(String, Vec<f64>)>> {
    let test = &ev.runs[0].trainer.data.splits[2];
    let mut shots: Vec<(String, Vec<f64>)> = vec![
        ("ground truth".into(), truth.to_vec()),
        ("network".into(), base_pred.to_vec()),
        (
            "inextensible postprocess".into(),
            inext.apply(base_pred, &Mu::Global(1.0))?,
        ),
    ];
    if let Some(r) = ev.find(RunKey::Inextensible) {
        let p = r.trainer.predict(test, &[0])?.remove(0);
        shots.push((
            "inextensible prior + postprocess".into(),
            inext.apply(&p, &Mu::Global(1.0))?,
        ));
    }
    shots.push((
        "quasistatic postprocess".into(),
        qs.apply(base_pred, &Mu::Global(opts.mu))?,
    ));
    // the fixed-μ quasistatic run of the report's μ, else another fixed-μ one
    let qs_run = ev.find(RunKey::Quasistatic { mu: opts.mu }).or_else(|| {
        ev.runs
            .iter()
            .find(|r| matches!(r.key, RunKey::Quasistatic { .. }))
    });
    if let Some(r) = qs_run {
        let p = r.trainer.predict(test, &[0])?.remove(0);
        shots.push((
            "quasistatic prior + postprocess".into(),
            qs.apply(&p, &Mu::Global(r.trainer.cfg.mu))?,
        ));
    }
    Ok(shots)
}

/// Textured close-ups of the chest: a pattern-space checkerboard shows in-plane
/// distortion; one camera framed on the truth's torso for every shot.
fn closeups(sc: &Scene, shots: &[(String, Vec<f64>)]) -> Result<Image> {
    let gt = &shots[0].1;
    let n = gt.len() / 3;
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
        .map(|(_, x)| (&x[..], Paint::Texture(&sc.garment.corner_uv, &tex)))
        .collect();
    Ok(strip(
        &cam,
        (&sc.bx, sc.body.faces()),
        &sc.garment.faces,
        &paints,
    )?)
}

/// Fig. 7: the quasistatic postprocess of the baseline at each μ, beside the truth.
fn mu_sweep(
    md: &mut String,
    opts: &PipelineOptions,
    sc: &Scene,
    qs: &Prior,
    (truth, base_pred): (&[f64], &[f64]),
    mus: &[f64],
) -> Result<()> {
    let mut sweep: Vec<(Vec<f64>, String)> = vec![(truth.to_vec(), "ground truth".into())];
    for &m in mus {
        sweep.push((qs.apply(base_pred, &Mu::Global(m))?, format!("μ = {m}")));
    }
    let items: Vec<(&[f64], Vec<[f32; 3]>)> =
        sweep.iter().map(|(x, _)| (&x[..], sc.stretch(x))).collect();
    sc.stretch_strip(&items)?
        .save_png(&opts.out.join("mu_sweep.png"))?;
    let names: Vec<&str> = sweep.iter().map(|s| s.1.as_str()).collect();
    let _ = writeln!(
        md,
        "## μ sweep (Fig. 7)\n\nThe quasistatic postprocess of the baseline's prediction for the first test sample; left to right: {}.\n\n![mu sweep](mu_sweep.png)\n",
        names.join(", ")
    );
    Ok(())
}

/// Fig. 10: the learned μ_i (`log_mu`) on the ground-truth shape, blue the smallest, red the
/// largest.
fn mu_i(
    md: &mut String,
    opts: &PipelineOptions,
    sc: &Scene,
    log_mu: &[f64],
    truth: &[f64],
) -> Result<()> {
    let (lo, hi) = log_mu
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let colors: Vec<[f32; 3]> = log_mu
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
    sc.stretch_strip(&[(truth, colors)])?
        .save_png(&opts.out.join("mu_i.png"))?;
    let _ = writeln!(
        md,
        "## Learned μ_i (Fig. 10)\n\nOn the first test sample's ground truth: blue = smallest μ_i ({:.4}), red = largest ({:.4}).\n\n![mu_i](mu_i.png)\n",
        lo.exp(),
        hi.exp()
    );
    Ok(())
}
