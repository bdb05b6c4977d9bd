//! The benchmarks of `coerce bench`: each prints a Markdown table through
//! [`crate::Progress::note`] and returns its rows (serializable, for `--json`), the peer
//! measured in the same run.
//!
//! | benchmark | what |
//! |---|---|
//! | [`inextensible`] | the projection against Clarabel, forward and backward |
//! | [`quasistatic`] | the quasistatic layer in units of one factorization of its Hessian |
//! | [`sweep`] | the forward pass of either layer over many random inputs: counts and time |
//! | [`factor`] | one symbolic analysis and numeric factorizations of a mesh's pattern |
//! | [`train`] | training throughput of every mode |

pub mod factor;
pub mod inextensible;
pub mod quasistatic;
pub mod sweep;
pub mod train;

use crate::Result;
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_mesh::obj::read_obj;
use coerce_mesh::{RestState, Topology};
use coerce_physics::bench::grid_sheet;

/// The median of `v` (the upper one of an even count).
pub fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// A benchmark mesh: its topology, rest state, masses (density 0.15 kg/m²) and base
/// positions.
pub struct Instance {
    /// Its name in the table.
    pub name: String,
    /// Topology.
    pub topo: Topology,
    /// Rest state.
    pub rest: RestState,
    /// Lumped masses.
    pub masses: Vec<f64>,
    /// Base positions the displacements are added to.
    pub x: Vec<f64>,
    /// Size of the domain (m), the wavelength scale of the displacements.
    pub size: f64,
    /// Strain amplitude of the benchmark displacement (edges stretched by up to about this).
    pub amp: f64,
}

/// The `paper` shirt, pressed flat (exactly at rest lengths; the smooth displacement adds 3D
/// waves).
pub fn paper_shirt() -> Result<Instance> {
    let g = tshirt(TShirtPreset::Paper)?;
    let topo = g.topology()?;
    let rest = g.rest_state(&topo)?;
    let masses = rest.masses(&topo, &g.faces, 0.15);
    Ok(Instance {
        name: "paper shirt".into(),
        topo,
        rest,
        masses,
        x: g.pressed_flat_positions(),
        size: 0.6,
        amp: 0.25,
    })
}

/// A garment mesh from an OBJ file, its positions as the rest state (density 0.15 kg/m²),
/// its displacements scaled to its largest extent.
pub fn from_obj(path: &std::path::Path) -> Result<Instance> {
    let obj = read_obj(path)?;
    let mesh = obj.mesh()?;
    let (topo, rest, masses) = RestState::from_mesh(&mesh.positions, &mesh.faces, 0.15)?;
    let size = (0..3)
        .map(|a| {
            let c = mesh.positions.iter().skip(a).step_by(3);
            let (lo, hi) = c.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            });
            hi - lo
        })
        .fold(0.0, f64::max);
    Ok(Instance {
        name: path.display().to_string(),
        topo,
        rest,
        masses,
        x: mesh.positions,
        size,
        amp: 0.5,
    })
}

/// A flat `nx × ny` grid sheet 0.55 m wide.
pub fn grid(nx: usize, ny: usize) -> Result<Instance> {
    let h = 0.55 / (nx - 1) as f64;
    let (x, f) = grid_sheet(nx, ny, h);
    let topo = Topology::new(x.len() / 3, &f)?;
    let rest = RestState::from_positions(&topo, &f, &x)?;
    let masses = rest.masses(&topo, &f, 0.15);
    Ok(Instance {
        name: format!("grid {nx}×{ny}"),
        topo,
        rest,
        masses,
        x,
        size: 0.55,
        amp: 0.3,
    })
}
