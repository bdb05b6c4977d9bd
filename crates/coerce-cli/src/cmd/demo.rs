//! `coerce demo`: the physics layers on the built-in body and coarse shirt, end to end, in a
//! few seconds. For three sampled poses it makes a network-like prediction (the shirt skinned
//! to the pose plus a smooth random distortion that over-stretches and compresses edges),
//! applies both postprocesses, and writes a report folder (Markdown table and PNG figures).

use super::write_text;
use coerce_body::placement::{Outfit, TSHIRT_HEM};
use coerce_body::sampler::sample_pose;
use coerce_body::ProceduralBody;
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_physics::bench::{smooth_displacement, stretch_ratios};
use coerce_physics::springs::SpringModel;
use coerce_physics::{
    InextensibilityLayer, InextensibleParams, Mu, QuasistaticLayer, QuasistaticParams,
};
use coerce_render::{vertex_stretch_colors, Camera, Image, Layer, Paint, View};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `coerce demo`.
#[derive(clap::Args)]
pub struct Args {
    /// Report folder.
    #[arg(long, default_value = "demo_out")]
    out: PathBuf,
    /// Seed of the poses and distortions.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Zero-length spring scaling of the quasistatic postprocess.
    #[arg(long, default_value_t = 0.1)]
    mu: f64,
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    let t0 = Instant::now();
    std::fs::create_dir_all(&a.out)?;
    println!("[1/4] building the coarse T-shirt and the procedural body");
    let g = tshirt(TShirtPreset::Coarse)?;
    let topo = g.topology()?;
    let rest = g.rest_state(&topo)?;
    let masses = rest.masses(&topo, &g.faces, 0.15);
    let body = ProceduralBody::new(0.012)?;
    let outfit = Outfit::new(&body, &g, TSHIRT_HEM, 0.01)?;
    let inext = InextensibilityLayer::new(&topo, &rest, &masses, InextensibleParams::default())?;
    let qs = QuasistaticLayer::new(&topo, &rest, &masses, QuasistaticParams::default())?;
    let springs = SpringModel::new(
        &topo,
        &rest,
        &masses,
        &coerce_physics::quasistatic::Material::default(),
    )?;
    let mut md = String::new();
    let _ = writeln!(md, "# coerce demo\n\nCoarse T-shirt ({} vertices, {} edges) on the procedural body. For each pose, a network-like prediction (the shirt skinned to the pose plus a smooth random distortion) is postprocessed by the inextensibility projection (ε = 0.1) and by the quasistatic solve (μ = {}). Energies use the default spring material; stretch is `l / l_rest`.\n", g.n_vertices, topo.edges.len(), a.mu);
    let _ = writeln!(md, "| pose | result | max stretch | edges > 1.1 | stretching energy (J) | compression energy (J) | time (ms) |\n|---|---|---|---|---|---|---|");
    let mut figures = String::new();
    println!("[2/4] postprocessing three predictions");
    for k in 0..3u64 {
        let pose = sample_pose(&body, a.seed * 10 + k + 1, 0.6)?;
        let (skinned, bx) = outfit.in_pose(&body, &pose)?;
        let pred = smooth_displacement(&skinned, 0.6, 0.1, a.seed * 10 + k + 100);
        let t = Instant::now();
        let ri = inext.forward(&pred)?;
        let ti = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let rq = qs.forward(&pred, &Mu::Global(a.mu))?;
        let tq = t.elapsed().as_secs_f64();
        let mut images = Vec::new();
        for (name, x, secs) in [
            ("prediction", &pred, 0.0),
            ("inextensible", &ri.r_star, ti),
            ("quasistatic", &rq.r_star, tq),
        ] {
            let st = stretch_ratios(x, &topo.edges, &rest.edge_lengths);
            let e = springs.energy_terms(x);
            let _ = writeln!(
                md,
                "| {} | {name} | {:.3} | {} | {:.3e} | {:.3e} | {:.0} |",
                k + 1,
                st.iter().cloned().fold(0.0, f64::max),
                st.iter().filter(|&&s| s > 1.1 + 1e-9).count(),
                e.stretching,
                e.compression,
                secs * 1e3
            );
            let colors = vertex_stretch_colors(x, &topo.edges, &rest.edge_lengths);
            let cam = Camera::framing(View::Front, &bx, 420, 560);
            let mut img = Image::new(cam.width_px, cam.height_px);
            img.draw(
                &cam,
                &Layer {
                    positions: &bx,
                    faces: coerce_body::BodyModel::faces(&body),
                    paint: Paint::Flat([0.8, 0.72, 0.62]),
                },
            )?;
            img.draw(
                &cam,
                &Layer {
                    positions: x,
                    faces: &g.faces,
                    paint: Paint::Vertex(&colors),
                },
            )?;
            images.push(img);
        }
        let strip = images[0].beside(&images[1]).beside(&images[2]);
        let file = format!("pose{}_stretch.png", k + 1);
        strip.save_png(&a.out.join(&file))?;
        let _ = writeln!(
            figures,
            "Pose {}: prediction, inextensible, quasistatic\n\n![pose {}]({file})\n",
            k + 1,
            k + 1
        );
        println!("      pose {}: inextensible {:.0} ms ({} iterations), quasistatic {:.0} ms ({} Newton iterations)", k + 1, ti * 1e3, ri.stats.iterations, tq * 1e3, rq.stats.newton_iterations);
    }
    println!("[3/4] writing the report");
    let _ = writeln!(md, "\n{figures}");
    let _ = writeln!(md, "Colours: white = rest length, red = 1.25× stretched, blue = 0.75× compressed (Fig. 4a of the paper). Neither postprocess sees the body (as in the paper, collisions live only in the network's prediction), so where the quasistatic solve shortens over-stretched regions the body can show through.\n\nTotal time {:.1} s.", t0.elapsed().as_secs_f64());
    write_text(&a.out.join("report.md"), &md)?;
    println!(
        "[4/4] done in {:.1} s: {}",
        t0.elapsed().as_secs_f64(),
        a.out.join("report.md").display()
    );
    Ok(())
}
