use coerce_render::{checkerboard, stretch_color, Camera, Image, Layer, Paint, View};

#[test]
fn stretch_colour_map_matches_the_paper() {
    assert_eq!(stretch_color(1.0), [1.0, 1.0, 1.0]);
    assert_eq!(stretch_color(1.25), [1.0, 0.0, 0.0]);
    assert_eq!(stretch_color(2.0), [1.0, 0.0, 0.0]);
    assert_eq!(stretch_color(0.75), [0.0, 0.0, 1.0]);
    let mid = stretch_color(1.125);
    assert!((mid[0] - 1.0).abs() < 1e-6 && (mid[1] - 0.5).abs() < 1e-6);
    assert_ne!(
        checkerboard([0.01, 0.01], 0.04),
        checkerboard([0.05, 0.01], 0.04)
    );
    assert_eq!(
        checkerboard([0.01, 0.01], 0.04),
        checkerboard([0.05, 0.05], 0.04)
    );
}

#[test]
fn rasterizer_draws_the_nearest_surface_where_it_projects() {
    // two overlapping triangles at different depths
    let x = vec![
        -1.0, -1.0, 0.0, 1.0, -1.0, 0.0, 0.0, 1.0, 0.0, -1.0, -1.0, 0.5, 1.0, -1.0, 0.5, 0.0, 1.0,
        0.5,
    ];
    let f = vec![[0, 1, 2]];
    let cam = Camera {
        view: View::Front,
        center: glam::DVec3::ZERO,
        height: 4.0,
        width_px: 40,
        height_px: 40,
    };
    let mut img = Image::new(40, 40);
    img.draw(
        &cam,
        &Layer {
            positions: &x[..9],
            faces: &f,
            paint: Paint::Flat([1.0, 0.0, 0.0]),
        },
    )
    .unwrap();
    img.draw(
        &cam,
        &Layer {
            positions: &x[9..],
            faces: &f,
            paint: Paint::Flat([0.0, 0.0, 1.0]),
        },
    )
    .unwrap();
    let c = img.pixel(20, 22); // inside, near the centre
    assert!(
        c[2] > 0.3 && c[0] == 0.0,
        "the nearer (blue) triangle wins from the front: {c:?}"
    );
    assert_eq!(img.pixel(2, 2), [0.97, 0.97, 0.97], "background outside");
    let back = Camera {
        view: View::Back,
        ..cam
    };
    let mut img2 = Image::new(40, 40);
    img2.draw(
        &back,
        &Layer {
            positions: &x[..9],
            faces: &f,
            paint: Paint::Flat([1.0, 0.0, 0.0]),
        },
    )
    .unwrap();
    img2.draw(
        &back,
        &Layer {
            positions: &x[9..],
            faces: &f,
            paint: Paint::Flat([0.0, 0.0, 1.0]),
        },
    )
    .unwrap();
    assert!(
        img2.pixel(20, 22)[0] > 0.3,
        "from the back the red one is nearer"
    );
    let dir = std::env::temp_dir().join("coerce_render_test.png");
    img.save_png(&dir).unwrap();
    assert!(std::fs::metadata(&dir).unwrap().len() > 50);
    // bad sizes are errors
    let bad = [[1.0f32, 0.0, 0.0]];
    assert!(img
        .draw(
            &cam,
            &Layer {
                positions: &x[..9],
                faces: &f,
                paint: Paint::Vertex(&bad)
            }
        )
        .is_err());
}
