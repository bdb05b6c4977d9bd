//! One symbolic analysis (best of 5) and six numeric factorizations and solves of the edge
//! pattern of the `paper` shirt, or with `grid` of the 110 × 108 grid sheet:
//! `cargo run --release -p coerce-physics --example factor_bench [grid]`
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_physics::linalg::{BlockPattern, SymbolicLlt};
use std::time::Instant;
fn main() {
    let topo = if std::env::args().nth(1).as_deref() == Some("grid") {
        let (x, f) = coerce_physics::bench::grid_sheet(110, 108, 0.01);
        coerce_mesh::Topology::new(x.len() / 3, &f).unwrap()
    } else {
        tshirt(TShirtPreset::Paper).unwrap().topology().unwrap()
    };
    let p = BlockPattern::new(topo.n_vertices, &topo.edges);
    let mut best = f64::MAX;
    let mut s = SymbolicLlt::new(&p).unwrap();
    for _ in 0..5 {
        let t = Instant::now();
        s = SymbolicLlt::new(&p).unwrap();
        best = best.min(t.elapsed().as_secs_f64());
    }
    println!(
        "symbolic {:.2} ms (best of 5), A nnz {}, L nnz {}",
        best * 1e3,
        p.nnz(),
        s.l_nnz()
    );
    let mut v = vec![0.0; p.nnz()];
    for i in 0..topo.n_vertices {
        p.add_diag_scalar(&mut v, i, 1.0);
    }
    let k = [[1.0, 0.1, 0.0], [0.1, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for e in 0..topo.edges.len() {
        p.add_edge_block(&mut v, e, &k);
    }
    for _ in 0..6 {
        let t = Instant::now();
        let f = s.factor(&v).unwrap();
        let a = t.elapsed().as_secs_f64();
        let mut r = vec![1.0; 3 * topo.n_vertices];
        let t = Instant::now();
        s.solve_in_place(&f, &mut r);
        println!(
            "factor {:.2} ms solve {:.2} ms",
            a * 1e3,
            t.elapsed().as_secs_f64() * 1e3
        );
    }
}
