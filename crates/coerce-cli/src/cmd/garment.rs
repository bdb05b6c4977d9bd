//! `coerce garment`: build the T-shirt and write it as OBJ.

use anyhow::{bail, Context};
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_mesh::obj::write_obj;
use std::path::PathBuf;

/// Arguments of `coerce garment`.
#[derive(clap::Args)]
pub struct Args {
    /// Resolution preset: `paper` (~3000 vertices) or `coarse` (600–900).
    #[arg(long, default_value = "paper")]
    preset: String,
    /// Output OBJ (positions, the pattern as texture coordinates, one group per panel).
    #[arg(long)]
    out: PathBuf,
    /// Positions to write: `flat` (pressed flat: the rest state, usable as --rest) or
    /// `pillow` (inflated, no body).
    #[arg(long, default_value = "flat")]
    layout: String,
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    let preset = TShirtPreset::parse(&a.preset)
        .with_context(|| format!("unknown preset `{}` (paper, coarse)", a.preset))?;
    let g = tshirt(preset)?;
    let x = match a.layout.as_str() {
        "flat" => g.pressed_flat_positions(),
        "pillow" => g.pillow_positions(0.1),
        other => bail!("unknown layout `{other}` (flat, pillow)"),
    };
    write_obj(&a.out, &g.obj_data(&x))?;
    let topo = g.topology()?;
    println!(
        "{}: {} vertices, {} edges ({} interior), {} faces, {} openings, min angle {:.1}° -> {}",
        g.name,
        g.n_vertices,
        topo.edges.len(),
        topo.hinges.len(),
        g.faces.len(),
        topo.boundary_loops.len(),
        g.min_angle_deg,
        a.out.display()
    );
    Ok(())
}
