//! `coerce bench factor`: one symbolic analysis (best of 5) and six numeric factorizations
//! and solves of a mesh's block pattern (the edges, or the edges plus the bending pairs: the
//! quasistatic Hessian's pattern), with one sparse product each (cold: just after the
//! factorization), then the sparse product in a loop, as conjugate gradients apply it.

use crate::{Progress, Result};
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_physics::linalg::{BlockPattern, SymbolicLlt};
use std::time::Instant;

/// Runs it on the `paper` shirt, or with `grid` on the 110 × 108 grid sheet.
pub fn run(grid: bool, bending: bool, progress: &dyn Progress) -> Result<()> {
    let topo = if grid {
        let (x, f) = coerce_physics::bench::grid_sheet(110, 108, 0.01);
        coerce_mesh::Topology::new(x.len() / 3, &f)?
    } else {
        tshirt(TShirtPreset::Paper)?.topology()?
    };
    let mut pairs = topo.edges.clone();
    if bending {
        pairs.extend(topo.hinges.iter().map(|h| [h.cd[0], h.cd[1]]));
    }
    let p = BlockPattern::new(topo.n_vertices, &pairs);
    let mut best = f64::MAX;
    let mut s = SymbolicLlt::new(&p)?;
    for _ in 0..5 {
        let t = Instant::now();
        s = SymbolicLlt::new(&p)?;
        best = best.min(t.elapsed().as_secs_f64());
    }
    progress.note(&format!(
        "symbolic {:.2} ms (best of 5), A nnz {}, L nnz {}, flops {:.3e}",
        best * 1e3,
        p.nnz(),
        s.l_nnz(),
        s.factor_flops()
    ));
    let mut v = vec![0.0; p.nnz()];
    for i in 0..topo.n_vertices {
        p.add_diag_scalar(&mut v, i, 1.0);
    }
    let k = [[1.0, 0.1, 0.0], [0.1, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for e in 0..pairs.len() {
        p.add_edge_block(&mut v, e, &k);
    }
    for _ in 0..6 {
        let t = Instant::now();
        let f = s.factor(&v)?;
        let a = t.elapsed().as_secs_f64();
        let mut r = vec![1.0; 3 * topo.n_vertices];
        let t = Instant::now();
        s.solve_in_place(&f, &mut r);
        let b = t.elapsed().as_secs_f64();
        let mut y = vec![0.0; r.len()];
        let t = Instant::now();
        p.mul(&v, &r, &mut y);
        progress.note(&format!(
            "factor {:.2} ms solve {:.2} ms product {:.3} ms",
            a * 1e3,
            b * 1e3,
            t.elapsed().as_secs_f64() * 1e3
        ));
    }
    // hot products: the median of 20 rounds of 20
    let x: Vec<f64> = (0..3 * topo.n_vertices)
        .map(|k| (k as f64 * 0.37).sin())
        .collect();
    let mut y = vec![0.0; x.len()];
    let rounds: Vec<f64> = (0..20)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..20 {
                p.mul(&v, &x, &mut y);
            }
            t.elapsed().as_secs_f64() / 20.0
        })
        .collect();
    progress.note(&format!(
        "product in a loop: {:.1} µs (median of 20 rounds of 20)",
        super::median(rounds) * 1e6
    ));
    Ok(())
}
