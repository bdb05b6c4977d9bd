//! `report.html`: the report's text and tables (report.md rendered by pulldown-cmark) and an
//! interactive 3D view of chosen test samples: one canvas per output (the truth, the
//! network, each postprocess of the baseline, each trained variant with its postprocess),
//! orbit controls that turn every view together, the stretch colours with their legend, a
//! checkerboard toggle.
//!
//! The page is one self-contained file: the meshes are embedded as base64 arrays in a JSON
//! element and the viewer (three.js and `tools/viewer/src/viewer.js`, bundled by esbuild into
//! `assets/viewer.js`) as a classic script, so it opens by double-click, offline.

use crate::files::write_text;
use crate::pipeline::{Evaluated, PipelineOptions};
use crate::plan::RunKey;
use crate::Result;
use base64::Engine as _;
use coerce_body::{Body, BodyModel, Pose};
use coerce_net::prior::Prior;
use coerce_physics::Mu;
use coerce_render::gltf::{split_at_seams, CornerUvs, SeamSplit};
use coerce_render::vertex_stretch_colors;
use coerce_sim::data::{self, DataSet};
use serde_json::json;
use std::path::PathBuf;

/// The viewer: three.js and our page code, bundled (`npm run build` in tools/viewer).
pub const VIEWER_JS: &str = include_str!("../../assets/viewer.js");

/// How many test samples the 3D view offers.
pub const SAMPLES: usize = 3;

/// Writes `OUT/report.html` from the report's markdown `md` and 3D views of the first
/// [`SAMPLES`] test samples; returns its path.
pub fn write(opts: &PipelineOptions, ds: &DataSet, ev: &Evaluated, md: &str) -> Result<PathBuf> {
    let data = scene_data(opts, ds, ev)?;
    let page = page(md, data.as_ref());
    let path = opts.out.join("report.html");
    write_text(&path, &page)?;
    Ok(path)
}

/// base64 of little-endian values.
fn b64<T: Copy, const K: usize>(
    v: impl Iterator<Item = T>,
    bytes: impl Fn(T) -> [u8; K],
) -> String {
    let raw: Vec<u8> = v.flat_map(bytes).collect();
    base64::engine::general_purpose::STANDARD.encode(raw)
}

/// The positions of `x` at the split vertices, as f32.
fn split_positions(s: &SeamSplit, x: &[f64]) -> String {
    b64(
        s.vertex_of
            .iter()
            .flat_map(|&v| [x[3 * v], x[3 * v + 1], x[3 * v + 2]]),
        |c| (c as f32).to_le_bytes(),
    )
}

/// The labelled outputs shown for test sample `i`: the truth, the baseline network, its
/// postprocesses, and every prior run with its own postprocess.
fn views(
    opts: &PipelineOptions,
    ev: &Evaluated,
    (inext, qs): (&Prior, &Prior),
    i: usize,
) -> Result<Vec<(String, Vec<f64>)>> {
    let test = &ev.runs[0].trainer.data.splits[2];
    let n = ev.runs[0].trainer.data.meta.n_vertices;
    let base = ev.runs[0].trainer.predict(test, &[i])?.remove(0);
    let mut v = vec![
        (
            "ground truth".to_string(),
            test.r_t[3 * n * i..3 * n * (i + 1)].to_vec(),
        ),
        ("network (baseline)".to_string(), base.clone()),
    ];
    if opts.families.inextensible {
        let x = inext.apply(&base, &Mu::Global(1.0))?;
        v.push(("baseline + inextensibility postprocess".into(), x));
    }
    if opts.families.quasistatic {
        let x = qs.apply(&base, &Mu::Global(opts.mu))?;
        v.push((
            format!("baseline + quasistatic postprocess (μ = {})", opts.mu),
            x,
        ));
    }
    for r in &ev.runs[1..] {
        let p = r.trainer.predict(test, &[i])?.remove(0);
        let x = match r.key {
            RunKey::Inextensible => inext.apply(&p, &Mu::Global(1.0))?,
            _ => qs.apply(&p, &r.trainer.mu())?,
        };
        v.push((format!("{} + postprocess", r.name), x));
    }
    Ok(v)
}

/// The JSON the viewer reads (None without a test sample).
fn scene_data(
    opts: &PipelineOptions,
    ds: &DataSet,
    ev: &Evaluated,
) -> Result<Option<serde_json::Value>> {
    let test = &ds.splits[2];
    if test.len == 0 {
        return Ok(None);
    }
    let spec = &ds.meta.spec;
    let body = Body::new(spec.body, spec.body_resolution)?;
    let dofs = ds.meta.dof_names.len();
    let garment = data::garment(&spec.garment, spec.body)?;
    let topo = garment.topology()?;
    let rest = garment.rest_state(&topo)?;
    let inext = Prior::inextensible(&topo, &rest, &ds.masses, 0.1)?;
    let qs = Prior::default_quasistatic(&topo, &rest, &ds.masses)?;
    let obj = garment.obj_data(&test.r_t[..3 * ds.meta.n_vertices]);
    let fu = obj
        .face_uvs
        .as_ref()
        .expect("garments have pattern coordinates");
    let split = split_at_seams(
        ds.meta.n_vertices,
        &obj.faces,
        Some(CornerUvs {
            uvs: &obj.uvs,
            face_uvs: fu,
        }),
    )
    .map_err(crate::ExperimentError::Input)?;
    let mut samples = Vec::new();
    for i in 0..test.len.min(SAMPLES) {
        let bx = body.skin(&Pose(test.theta[i * dofs..(i + 1) * dofs].to_vec()))?;
        let mut vs = Vec::new();
        for (label, x) in views(opts, ev, (&inext, &qs), i)? {
            let colors = vertex_stretch_colors(&x, &topo.edges, &rest.edge_lengths);
            let c: Vec<u8> = split
                .vertex_of
                .iter()
                .flat_map(|&v| colors[v].map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8))
                .collect();
            vs.push(json!({
                "label": label,
                "positions": split_positions(&split, &x),
                "colors": base64::engine::general_purpose::STANDARD.encode(c),
            }));
        }
        samples.push(json!({
            "name": format!("test sample {i}"),
            "body": b64(bx.iter().copied(), |c| (c as f32).to_le_bytes()),
            "views": vs,
        }));
    }
    Ok(Some(json!({
        "cloth": {
            "faces": b64(split.faces.iter().copied(), u32::to_le_bytes),
            "uvs": b64(split.uv.iter().flatten().copied(), f32::to_le_bytes),
        },
        "bodyFaces": b64(body.faces().iter().flatten().map(|&v| v as u32), u32::to_le_bytes),
        "checker": { "squareMetres": crate::export::CHECKER_SQUARE },
        "samples": samples,
    })))
}

/// The page: the markdown's HTML with the 3D view after the opening paragraph.
fn page(md: &str, data: Option<&serde_json::Value>) -> String {
    use pulldown_cmark::{html, Options, Parser};
    let mut body = String::new();
    html::push_html(&mut body, Parser::new_ext(md, Options::ENABLE_TABLES));
    let title = md
        .lines()
        .next()
        .and_then(|l| l.strip_prefix("# "))
        .unwrap_or("coerce report");
    let viewer = match data {
        Some(d) => format!(
            "<h2 id=\"3d-view\">3D view</h2>\n<p>Drag to turn, scroll to zoom, right-drag to move; every view follows. Colours: the stretch map of each output against the rest state; the checkerboard shows the pattern's distortion.</p>\n<div id=\"coerce-viewer\"></div>\n<script type=\"application/json\" id=\"coerce-data\">{}</script>\n<script>{}</script>\n",
            // `</` cannot close the element from inside the JSON
            d.to_string().replace("</", "<\\/"),
            VIEWER_JS
        ),
        None => String::new(),
    };
    let at = body.find("</p>").map(|k| k + 4).unwrap_or(0);
    format!(
        "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>body{{font-family:system-ui,sans-serif;max-width:1400px;margin:1.5em auto;padding:0 1em;color:#222}}table{{border-collapse:collapse;margin:0.5em 0}}td,th{{border:1px solid #ccc;padding:2px 8px}}td{{text-align:right}}td:first-child{{text-align:left}}img{{max-width:100%}}.coerce-controls,.coerce-legend{{margin:6px 0}}</style>\n</head>\n<body>\n{}{}{}</body>\n</html>\n",
        title.replace('<', "&lt;"),
        &body[..at],
        viewer,
        &body[at..]
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bundled_viewer_cannot_end_its_script_element_early() {
        assert!(VIEWER_JS.len() > 100_000, "the three.js bundle is missing");
        assert!(!VIEWER_JS.contains("</script"));
        assert!(VIEWER_JS.contains("coerce-data"));
    }

    #[test]
    fn the_page_holds_the_tables_the_data_and_the_viewer() {
        let md = "# coerce demo\n\nWhat was run.\n\n## Table\n\n| | a |\n|---|---|\n| x | 1.00 |\n";
        let d = json!({ "samples": [ { "name": "</script>" } ] });
        let p = page(md, Some(&d));
        assert!(p.contains("<title>coerce demo</title>"));
        assert!(p.contains("<table>"));
        assert!(p.contains("<td>1.00</td>"));
        let viewer = p.find("id=\"coerce-viewer\"").unwrap();
        assert!(p.find("What was run.").unwrap() < viewer);
        assert!(viewer < p.find("<table>").unwrap());
        assert!(
            !p.contains("\"</script>\""),
            "the JSON must not close its element"
        );
        let plain = page(md, None);
        assert!(!plain.contains("coerce-viewer"));
    }
}
