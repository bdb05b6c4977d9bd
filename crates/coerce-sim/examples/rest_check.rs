//! How far from rest a sample ends: each pose is simulated with three drive / settle step
//! sizes (0.04 / 0.05 s, the default 0.08 / 0.1 s, and 0.08 / 0.2 s), then settled on in steps
//! of 0.05 s at the settling damping until the largest speed is below 5 mm/s (at most 3 s), and
//! strain-limited again. Prints how far that moved the cloth (RMS and largest vertex motion).
//! `cargo run --release -p coerce-sim --example rest_check -- [poses]`
use coerce_body::placement::TSHIRT_HEM;
use coerce_body::ProceduralBody;
use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_sim::{SampleParams, Scene, SimParams};
fn main() {
    let n: u64 = std::env::args()
        .nth(1)
        .map_or(8, |s| s.parse().expect("poses: a count"));
    let g = tshirt(TShirtPreset::parse("paper").unwrap()).unwrap();
    let body = ProceduralBody::new(0.012).unwrap();
    let mut scenes = vec![];
    for (dd, sd) in [(0.04, 0.05), (0.08, 0.1), (0.08, 0.2)] {
        let pp = SampleParams {
            drive_dt: dd,
            settle_dt: sd,
            ..SampleParams::default()
        };
        scenes.push(
            Scene::new(
                body.clone(),
                g.clone(),
                TSHIRT_HEM,
                SimParams::default(),
                pp,
                None,
            )
            .unwrap(),
        );
    }
    for s in 0..n {
        let pose = coerce_body::sampler::sample_pose(
            &scenes[0].body,
            s,
            coerce_sim::data::DataSpec::paper().pose_scale,
        )
        .unwrap();
        let posed = scenes[0].body.posed(&pose).unwrap();
        let mut line = format!("pose {s}:");
        for sc in &scenes {
            let (x0, st) = sc.simulate(&pose).unwrap();
            let mut x = x0.clone();
            let mut v = vec![0.0; x.len()];
            let mut steps = 0;
            let damping = sc.params.settle_damping.unwrap_or(sc.sim.params.damping);
            for _ in 0..60 {
                let r = sc
                    .sim
                    .step_damped(&mut x, &mut v, Some(&posed), 0.05, damping)
                    .unwrap();
                steps += 1;
                if r.max_speed < 0.005 {
                    break;
                }
            }
            sc.sim.finalize(&mut x, Some(&posed));
            let d: Vec<f64> = (0..x.len() / 3)
                .map(|i| (coerce_mesh::vec3(&x, i) - coerce_mesh::vec3(&x0, i)).length() * 1000.0)
                .collect();
            let rms = (d.iter().map(|a| a * a).sum::<f64>() / d.len() as f64).sqrt();
            let mx = d.iter().cloned().fold(0.0, f64::max);
            line += &format!(
                "  [settled {} v {:.3}] moves rms {rms:.2} max {mx:.1} mm in {steps}",
                st.settled, st.final_speed
            );
        }
        println!("{line}");
    }
}
