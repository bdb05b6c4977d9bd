//! The neutral drape: the T-shirt settles from its initial placement on the body under
//! gravity. `cargo run --release -p coerce-sim --example drape [coarse|paper] [seconds]`
use coerce_body::placement::{place_garment, TSHIRT_HEM};
use coerce_body::{BodyModel, Pose, ProceduralBody};
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_render::{vertex_stretch_colors, Camera, Image, Layer, Paint, View};
use coerce_sim::{ClothSim, SimParams};
use std::time::Instant;

fn main() {
    let preset = std::env::args().nth(1).unwrap_or("coarse".into());
    let secs: f64 = std::env::args()
        .nth(2)
        .map(|s| s.parse().unwrap())
        .unwrap_or(1.0);
    let g = tshirt(TShirtPreset::parse(&preset).unwrap()).unwrap();
    let topo = g.topology().unwrap();
    let rest = g.rest_state(&topo).unwrap();
    let m = rest.masses(&topo, &g.faces, 0.15);
    let body = ProceduralBody::new(0.012).unwrap();
    let neutral = Pose::neutral(body.skeleton());
    let posed = body.posed(&neutral).unwrap();
    let mut x = place_garment(&g, &posed, TSHIRT_HEM, 0.01);
    let x0 = x.clone();
    let mut v = vec![0.0; x.len()];
    let sim = ClothSim::new(&topo, &rest, &m, SimParams::default()).unwrap();
    let steps = (secs / sim.params.dt).round() as usize;
    let t = Instant::now();
    for s in 0..steps {
        let st = sim.step(&mut x, &mut v, Some(&posed)).unwrap();
        if s % 20 == 0 || s + 1 == steps {
            println!(
                "step {s}: newton {} strain {} stretch {:.3} contacts {} pen {:.4} speed {:.3}",
                st.newton_iterations,
                st.strain_corrections,
                st.max_stretch,
                st.contacts,
                st.max_penetration,
                st.max_speed
            );
        }
    }
    let el = t.elapsed().as_secs_f64();
    println!(
        "{steps} steps in {el:.2} s ({:.1} ms/step, {} vertices)",
        el / steps as f64 * 1e3,
        g.n_vertices
    );
    let bx = body.skin(&neutral).unwrap();
    let mut imgs = Vec::new();
    for y in [&x0, &x] {
        let c = vertex_stretch_colors(y, &topo.edges, &rest.edge_lengths);
        for view in [View::Front, View::Back] {
            let cam = Camera::framing(view, &bx, 390, 520);
            let mut img = Image::new(cam.width_px, cam.height_px);
            img.draw(
                &cam,
                &Layer {
                    positions: &bx,
                    faces: body.faces(),
                    paint: Paint::Flat([0.8, 0.72, 0.62]),
                },
            )
            .unwrap();
            img.draw(
                &cam,
                &Layer {
                    positions: y,
                    faces: &g.faces,
                    paint: Paint::Vertex(&c),
                },
            )
            .unwrap();
            imgs.push(img);
        }
    }
    let out = imgs[0].beside(&imgs[1]).beside(&imgs[2]).beside(&imgs[3]);
    out.save_png(std::path::Path::new("/tmp/drape.png"))
        .unwrap();
    println!("/tmp/drape.png: placement (front, back), drape (front, back)");
}
