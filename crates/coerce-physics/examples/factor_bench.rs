//! One symbolic analysis (best of 5) and six numeric factorizations and solves of the edge
//! pattern of the `paper` shirt, or with `grid` of the 110 × 108 grid sheet; with `bending`,
//! of the edges plus the bending pairs (the quasistatic Hessian's pattern); also one sparse
//! product:
//! `cargo run --release -p coerce-physics --example factor_bench [grid] [bending]`
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_physics::linalg::{BlockPattern, SymbolicLlt};
use std::time::Instant;
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let topo = if args.iter().any(|a| a == "grid") {
        let (x, f) = coerce_physics::bench::grid_sheet(110, 108, 0.01);
        coerce_mesh::Topology::new(x.len() / 3, &f).unwrap()
    } else {
        tshirt(TShirtPreset::Paper).unwrap().topology().unwrap()
    };
    let mut pairs = topo.edges.clone();
    if args.iter().any(|a| a == "bending") {
        pairs.extend(topo.hinges.iter().map(|h| [h.cd[0], h.cd[1]]));
    }
    let p = BlockPattern::new(topo.n_vertices, &pairs);
    let mut best = f64::MAX;
    let mut s = SymbolicLlt::new(&p).unwrap();
    for _ in 0..5 {
        let t = Instant::now();
        s = SymbolicLlt::new(&p).unwrap();
        best = best.min(t.elapsed().as_secs_f64());
    }
    println!(
        "symbolic {:.2} ms (best of 5), A nnz {}, L nnz {}, flops {:.3e}",
        best * 1e3,
        p.nnz(),
        s.l_nnz(),
        s.factor_flops()
    );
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
        let f = s.factor(&v).unwrap();
        let a = t.elapsed().as_secs_f64();
        let mut r = vec![1.0; 3 * topo.n_vertices];
        let t = Instant::now();
        s.solve_in_place(&f, &mut r);
        let b = t.elapsed().as_secs_f64();
        let mut y = vec![0.0; r.len()];
        let t = Instant::now();
        p.mul(&v, &r, &mut y);
        println!(
            "factor {:.2} ms solve {:.2} ms product {:.3} ms",
            a * 1e3,
            b * 1e3,
            t.elapsed().as_secs_f64() * 1e3
        );
    }
}
