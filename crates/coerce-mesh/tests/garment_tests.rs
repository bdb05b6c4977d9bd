use coerce_mesh::garment::{tshirt, TShirtPreset};

#[test]
fn coarse_shirt_is_a_sphere_with_four_holes() {
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let topo = g.topology().unwrap();
    println!(
        "coarse: {} vertices, {} edges, {} faces, {} hinges, min angle {:.1}°, loops {:?}",
        g.n_vertices,
        topo.edges.len(),
        g.faces.len(),
        topo.hinges.len(),
        g.min_angle_deg,
        topo.boundary_loops
            .iter()
            .map(|l| l.len())
            .collect::<Vec<_>>()
    );
    assert_eq!(topo.euler_characteristic(g.faces.len()), -2);
    assert_eq!(topo.boundary_loops.len(), 4);
    assert!(topo.non_manifold_edges().is_empty());
    assert!((600..=900).contains(&g.n_vertices), "{}", g.n_vertices);
    assert!(g.min_angle_deg >= 25.0, "min angle {}", g.min_angle_deg);
}

#[test]
fn paper_shirt_has_about_3000_vertices() {
    let g = tshirt(TShirtPreset::Paper).unwrap();
    let topo = g.topology().unwrap();
    println!(
        "paper: {} vertices, {} edges, {} interior edges, {} faces, min angle {:.1}°",
        g.n_vertices,
        topo.edges.len(),
        topo.hinges.len(),
        g.faces.len(),
        g.min_angle_deg
    );
    assert!((2700..=3300).contains(&g.n_vertices));
    assert_eq!(topo.euler_characteristic(g.faces.len()), -2);
    assert!(g.min_angle_deg >= 25.0);
}
