use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_mesh::obj::{obj_string, parse_obj};
use coerce_mesh::{lumped_masses, validate, MeshError, RestState, Topology, TriMesh};

fn quad() -> TriMesh {
    TriMesh::new(
        vec![0., 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0.],
        vec![[0, 1, 2], [0, 2, 3]],
    )
    .unwrap()
}

#[test]
fn quad_topology() {
    let m = quad();
    let t = Topology::new(4, &m.faces).unwrap();
    assert_eq!(t.edges.len(), 5);
    assert_eq!(t.hinges.len(), 1);
    let h = t.hinges[0];
    assert_eq!(h.ab, [0, 2]);
    let mut cd = h.cd;
    cd.sort();
    assert_eq!(cd, [1, 3]);
    assert_eq!(t.boundary_loops.len(), 1);
    assert_eq!(t.boundary_loops[0].len(), 4);
    assert_eq!(t.vertex_faces(0), &[0, 1]);
    let rest = RestState::from_positions(&t, &m.faces, &m.positions).unwrap();
    assert!((rest.hinge_lengths[0] - 2f64.sqrt()).abs() < 1e-15);
    // diagonals cross at their midpoints
    assert!((rest.hinge_uv[0][0] - 0.5).abs() < 1e-12 && (rest.hinge_uv[0][1] - 0.5).abs() < 1e-12);
}

#[test]
fn masses_sum_to_density_times_area() {
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let topo = g.topology().unwrap();
    let rest = g.rest_state(&topo).unwrap();
    let m = rest.masses(&topo, &g.faces, 0.15);
    let total: f64 = m.iter().sum();
    println!("mass {total} kg, area {} m²", g.area());
    assert!((total - 0.15 * g.area()).abs() < 1e-12 * total);
    assert!(m.iter().all(|&x| x > 0.0));
    // pressed-flat positions reproduce the rest lengths, so they can serve as a rest mesh
    let x = g.pressed_flat_positions();
    let r2 = RestState::from_positions(&topo, &g.faces, &x).unwrap();
    for (a, b) in rest.edge_lengths.iter().zip(&r2.edge_lengths) {
        assert!((a - b).abs() < 1e-12);
    }
    let m2 = lumped_masses(&x, &g.faces, 0.15);
    for (a, b) in m.iter().zip(&m2) {
        assert!((a - b).abs() < 1e-14);
    }
}

#[test]
fn every_seam_is_closed() {
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let topo = g.topology().unwrap();
    // every boundary vertex lies on an opening, and every opening is one loop
    let on_opening: std::collections::HashSet<usize> = g
        .openings
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .collect();
    for lp in &topo.boundary_loops {
        for v in lp {
            assert!(
                on_opening.contains(v),
                "boundary vertex {v} is on an open seam"
            );
        }
    }
    assert_eq!(g.openings.len(), 4);
    for (op, vs) in &g.openings {
        let lp = topo
            .boundary_loops
            .iter()
            .find(|l| l.contains(&vs[0]))
            .unwrap();
        assert_eq!(lp.len(), vs.len(), "{op:?}");
    }
    // seam vertices belong to both panels, and both panels' coordinates agree (shared frame)
    let seam = g.seam_vertices();
    assert!(!seam.is_empty());
    for v in seam {
        let p = &g.vertex_panels[v];
        assert_eq!(p.len(), 2);
        assert!((p[0].1[0] - p[1].1[0]).abs() < 1e-12 && (p[0].1[1] - p[1].1[1]).abs() < 1e-12);
    }
    // outward orientation: consistent winding means every interior edge is used once each way
    let mut dir = std::collections::HashMap::new();
    for t in &g.faces {
        for k in 0..3 {
            *dir.entry((t[k], t[(k + 1) % 3])).or_insert(0) += 1;
        }
    }
    assert!(dir.values().all(|&c| c == 1));
    assert!(
        validate(&g.obj_data(&g.pressed_flat_positions()).mesh().unwrap())
            .non_manifold_edges
            .is_empty()
    );
}

#[test]
fn obj_round_trip_is_exact() {
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let mut x = g.pressed_flat_positions();
    for (k, v) in x.iter_mut().enumerate() {
        *v += 1e-3 * ((k as f64) * 0.7).sin() + 1.0 / 3.0;
    }
    let d = g.obj_data(&x);
    let back = parse_obj(&obj_string(&d), "mem").unwrap();
    assert_eq!(back, d);
}

fn parse_err(text: &str) -> (usize, String) {
    match parse_obj(text, "t.obj") {
        Err(MeshError::Parse { line, msg, .. }) => (line, msg),
        other => panic!("expected a parse error, got {other:?}"),
    }
}

#[test]
fn bad_obj_files_name_line_and_problem() {
    let (l, m) = parse_err("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
    assert_eq!(l, 4);
    assert!(m.contains("out of range"), "{m}");
    let (l, m) = parse_err("v 0 0 0\nv 1 nan 0\n");
    assert_eq!(l, 2);
    assert!(m.contains("non-finite"), "{m}");
    let (l, m) = parse_err("v 0 0 0\nv 1 inf 0\n");
    assert_eq!(l, 2);
    assert!(m.contains("non-finite"), "{m}");
    let (l, m) = parse_err("v 0 0\n");
    assert_eq!(l, 1);
    assert!(m.contains("3 coordinates"), "{m}");
    let (l, m) = parse_err("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n");
    assert_eq!(l, 4);
    assert!(m.contains("at least 3"), "{m}");
    let (_, m) = parse_err("# nothing\n");
    assert!(m.contains("empty"), "{m}");
    let (_, m) = parse_err("v 0 0 0\n");
    assert!(m.contains("no faces"), "{m}");
    let (l, m) = parse_err("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 x 3\n");
    assert_eq!(l, 4);
    assert!(m.contains("bad face vertex"), "{m}");
    let (l, m) = parse_err("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 1 3\n");
    assert_eq!(l, 4);
    assert!(m.contains("repeats"), "{m}");
    // negative (relative) indices and quads are fine
    let d = parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf -4 -3 -2 -1\n", "q").unwrap();
    assert_eq!(d.faces, vec![[0, 1, 2], [0, 2, 3]]);
}

#[test]
fn validation_finds_each_problem() {
    let m = TriMesh::new(
        vec![
            0., 0., 0., 1., 0., 0., 0., 1., 0., 2., 0., 0., 5., 5., 5., 0., -1., 0.,
        ],
        vec![[0, 1, 2], [0, 1, 3], [1, 0, 5], [2, 1, 0]],
    )
    .unwrap();
    let r = validate(&m);
    println!("{r}");
    assert_eq!(r.zero_area_faces, vec![1]);
    assert_eq!(r.non_manifold_edges, vec![[0, 1]]);
    assert_eq!(r.duplicate_faces, vec![[0, 3]]);
    assert_eq!(r.isolated_vertices, vec![4]);
    assert!(validate(&quad()).is_clean());
}

#[test]
fn zero_area_rest_triangle_is_an_error() {
    let x = vec![0., 0., 0., 1., 0., 0., 2., 0., 0.];
    let t = Topology::new(3, &[[0, 1, 2]]).unwrap();
    assert!(matches!(
        RestState::from_positions(&t, &[[0, 1, 2]], &x),
        Err(MeshError::Degenerate(_))
    ));
    assert!(matches!(
        TriMesh::new(vec![0.0; 9], vec![[0, 1, 3]]),
        Err(MeshError::BadIndex { .. })
    ));
    assert!(matches!(
        TriMesh::new(
            vec![0., 0., f64::NAN, 1., 0., 0., 0., 1., 0.],
            vec![[0, 1, 2]]
        ),
        Err(MeshError::NonFinite(0))
    ));
}

#[test]
fn ply_has_vertices_colours_and_faces() {
    let m = quad();
    let p = std::env::temp_dir().join(format!("coerce_ply_{}.ply", std::process::id()));
    let colors = [[255u8, 0, 0], [0, 255, 0], [0, 0, 255], [9, 9, 9]];
    coerce_mesh::ply::write_ply(&p, &m.positions, &m.faces, &colors).unwrap();
    let text = std::fs::read_to_string(&p).unwrap();
    let body: Vec<&str> = text.split("end_header\n").nth(1).unwrap().lines().collect();
    assert!(text.starts_with("ply\nformat ascii 1.0\n"));
    assert!(text.contains("element vertex 4\n") && text.contains("element face 2\n"));
    assert_eq!(body[1], "1 0 0 0 255 0");
    assert_eq!(body[4], "3 0 1 2");
    assert!(coerce_mesh::ply::write_ply(&p, &m.positions, &m.faces, &colors[..2]).is_err());
}

#[test]
fn repeated_face_in_either_orientation_is_an_error() {
    let x = [0., 0., 0., 1., 0., 0., 0., 1., 0., 1., 1., 0.];
    // the same triangle twice, reversed (a double-sided sheet), and rotated
    for second in [[2, 1, 0], [1, 2, 0], [0, 1, 2]] {
        let faces = [[0, 1, 2], [1, 3, 2], second];
        let e = RestState::from_mesh(&x, &faces, 0.1)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("faces 0 and 2") && e.contains("same three vertices"),
            "{e}"
        );
    }
}

#[test]
fn byte_order_mark_before_the_first_vertex_is_skipped() {
    let d = parse_obj("\u{feff}v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "bom.obj").unwrap();
    assert_eq!(d.positions.len(), 9);
    // one inside the file names its line instead of dropping the vertex
    let (l, m) = parse_err("v 0 0 0\n\u{feff}v 1 0 0\nv 0 1 0\nf 1 2 3\n");
    assert_eq!(l, 2);
    assert!(m.contains("byte-order mark"), "{m}");
}

#[test]
fn ascii_ply_reads_as_a_mesh_and_binary_ply_says_so() {
    let d = std::env::temp_dir().join(format!("coerce-ply-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let x = [0., 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0.25];
    let faces = [[0, 1, 2], [0, 2, 3]];
    let p = d.join("quad.ply");
    coerce_mesh::ply::write_ply(&p, &x, &faces, &[[255, 0, 0]; 4]).unwrap();
    let m = coerce_mesh::obj::read_obj(&p).unwrap();
    assert_eq!(m.positions, x.to_vec());
    assert_eq!(m.faces, faces.to_vec());
    // a quad face is fanned into two triangles
    let q = coerce_mesh::ply::parse_ply(
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n",
        "q.ply",
    )
    .unwrap();
    assert_eq!(q.faces, faces.to_vec());
    let b = d.join("binary.ply");
    std::fs::write(
        &b,
        "ply\nformat binary_little_endian 1.0\nelement vertex 0\nend_header\n",
    )
    .unwrap();
    let e = coerce_mesh::obj::read_obj(&b).unwrap_err().to_string();
    assert!(e.contains("binary_little_endian PLY is not read"), "{e}");
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn rest_coordinates_near_1e300_name_the_vertex_and_the_units() {
    let x = [0., 0., 0., 1e300, 0., 0., 0., 1., 0.];
    let e = RestState::from_mesh(&x, &[[0, 1, 2]], 0.1)
        .unwrap_err()
        .to_string();
    assert!(e.contains("vertex 1") && e.contains("metres"), "{e}");
}
