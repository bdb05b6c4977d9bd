//! `coerce data stats`: percentiles of a data set's simulation figures, and renders of
//! samples chosen by a seeded shuffle.

use crate::files::write_together;
use crate::{ExperimentError, Result};
use coerce_body::{Body, BodyModel, Pose};
use coerce_render::{front_and_back, vertex_stretch_colors, Layer, Paint};
use coerce_sim::data::{percentiles, DataSet, SampleRecord};
use std::path::Path;

/// The figures summarized, each with how it is read off a record.
type Quantity = (&'static str, fn(&SampleRecord) -> f64);

const QUANTITIES: [Quantity; 12] = [
    ("penetration (mm)", |r| 1e3 * r.sim.max_penetration),
    ("max edge stretch (%)", |r| 100.0 * r.sim.max_stretch),
    ("settle time (s)", |r| r.sim.settle_seconds),
    ("self-collision corrections", |r| {
        r.sim.self_collisions as f64
    }),
    ("steps with self-collisions", |r| {
        r.sim.self_collision_steps as f64
    }),
    ("Newton iterations", |r| r.sim.newton_iterations as f64),
    ("wall time (s)", |r| r.seconds),
    ("  of it: drive, last attempt (s)", |r| {
        r.sim.drive_wall_seconds
    }),
    ("  of it: settle, last attempt (s)", |r| {
        r.sim.settle_wall_seconds
    }),
    ("  of it: final projection, last attempt (s)", |r| {
        r.sim.finalize_wall_seconds
    }),
    ("inexact implicit steps", |r| r.sim.inexact_steps as f64),
    ("attempts", |r| r.attempts as f64),
];

/// `count` training samples chosen by a seeded xorshift shuffle, in index order.
fn picks(len: usize, count: usize) -> Vec<usize> {
    let mut picks: Vec<usize> = (0..len).collect();
    let mut s = 0x2545_F491_4F6C_DD1Du64;
    for i in (1..picks.len()).rev() {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        picks.swap(i, (s % (i as u64 + 1)) as usize);
    }
    picks.truncate(count);
    picks.sort_unstable();
    picks
}

/// Writes `out/stats.md`, `out/stats.json` and `renders` PNGs of the data set in `data`;
/// returns the Markdown.
pub fn write(data: &Path, out: &Path, renders: usize) -> Result<String> {
    let ds = DataSet::load(data)
        .map_err(|e| ExperimentError::Input(format!("loading {}: {e}", data.display())))?;
    let n = ds.meta.n_vertices;
    let all: Vec<&SampleRecord> = ds.splits.iter().flat_map(|s| &s.stats).collect();
    let rows: Vec<(&str, [f64; 5])> = QUANTITIES
        .iter()
        .map(|(name, f)| {
            (
                *name,
                percentiles(&all.iter().map(|r| f(r)).collect::<Vec<_>>()),
            )
        })
        .collect();
    let settled = all.iter().filter(|r| r.sim.settled).count();
    let mut md = format!(
        "# Data set {}\n\n{} shirt, {} vertices; {} / {} / {} samples (train / val / test), seed {}, pose scale {}.\n\
         {settled} of {} samples settled below the speed threshold.\n\n\
         | quantity | min | median | p90 | p99 | max |\n|---|---|---|---|---|---|\n",
        data.display(),
        ds.meta.spec.garment,
        n,
        ds.splits[0].len,
        ds.splits[1].len,
        ds.splits[2].len,
        ds.meta.spec.seed,
        ds.meta.spec.pose_scale,
        all.len()
    );
    for (name, p) in &rows {
        md.push_str(&format!(
            "| {name} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |\n",
            p[0], p[1], p[2], p[3], p[4]
        ));
    }
    md.push_str("\n## Samples (stretch colour map: white 1.0, red 1.25, blue 0.75)\n\n");
    for name in render_samples(&ds, out, renders)? {
        md.push_str(&name);
    }
    let js = serde_json::json!({
        "samples": all.len(),
        "settled": settled,
        "percentiles": ["min", "p50", "p90", "p99", "max"],
        "rows": rows.iter().map(|(k, p)| serde_json::json!({"quantity": k, "values": p})).collect::<Vec<_>>(),
    });
    let json = serde_json::to_string_pretty(&js).map_err(|e| ExperimentError::io(out, e))?;
    let (pm, pj) = (out.join("stats.md"), out.join("stats.json"));
    write_together(&[(&pm, md.as_bytes()), (&pj, json.as_bytes())])?;
    Ok(md)
}

/// Renders the picked training samples on the body; returns their Markdown image lines.
fn render_samples(ds: &DataSet, out: &Path, renders: usize) -> Result<Vec<String>> {
    let n = ds.meta.n_vertices;
    let topo = coerce_mesh::Topology::new(n, &ds.faces)?;
    let rest = coerce_mesh::RestState::from_positions(&topo, &ds.faces, &ds.rest_positions)?;
    let body = Body::new(ds.meta.spec.body, ds.meta.spec.body_resolution)?;
    let dofs = ds.meta.dof_names.len();
    let tr = &ds.splits[0];
    let mut lines = Vec::new();
    for k in picks(tr.len, renders) {
        let pose = Pose(tr.theta[k * dofs..(k + 1) * dofs].to_vec());
        let bx = body.skin(&pose)?;
        let x = &tr.r_t[3 * n * k..3 * n * (k + 1)];
        let c = vertex_stretch_colors(x, &topo.edges, &rest.edge_lengths);
        let cloth = Layer {
            positions: x,
            faces: &ds.faces,
            paint: Paint::Vertex(&c),
        };
        let img = front_and_back(420, Some((&bx, body.faces())), &cloth, &bx)?;
        let name = format!("train_{k:06}.png");
        img.save_png(&out.join(&name))?;
        lines.push(format!("![train sample {k}]({name})\n"));
    }
    Ok(lines)
}
