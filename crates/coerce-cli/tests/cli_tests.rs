//! The command-line contracts of `coerce project`, end to end through the binary.

use coerce_mesh::garment::{tshirt, TShirtPreset};
use coerce_mesh::obj::{read_obj, write_obj};
use coerce_physics::bench::smooth_displacement;
use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_coerce"))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("coerce_cli_{}_{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Writes REST (the pillow shirt), PRED (a stretched prediction) and TARGET.
fn inputs(dir: &Path, seed: u64) -> (PathBuf, PathBuf, PathBuf) {
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let x = g.pillow_positions(0.1);
    let pred = smooth_displacement(&x, 0.6, 0.25, seed);
    let target = smooth_displacement(&x, 0.6, 0.05, seed + 1);
    let (r, p, t) = (
        dir.join("rest.obj"),
        dir.join("pred.obj"),
        dir.join("target.obj"),
    );
    write_obj(&r, &g.obj_data(&x)).unwrap();
    write_obj(&p, &g.obj_data(&pred)).unwrap();
    write_obj(&t, &g.obj_data(&target)).unwrap();
    (r, p, t)
}

/// Writes `dir/small.obj`, a one-triangle mesh (faces that match no shirt).
fn one_triangle(dir: &Path) -> PathBuf {
    let p = dir.join("small.obj");
    std::fs::write(&p, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    p
}

/// `max_k |a_k − b_k|`, NaN if any difference is (so that a bound on it fails).
fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0f64, |m, d| {
            if d.is_nan() || m.is_nan() {
                f64::NAN
            } else {
                m.max(d)
            }
        })
}

fn run_ok(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).to_string()
}

fn grad(path: &Path) -> Vec<f64> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .flat_map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|s| s.parse().unwrap()).collect();
            assert_eq!(v.len(), 3, "three numbers per line");
            v
        })
        .collect()
}

fn loss_of(out: &Path, target: &Path) -> f64 {
    let r = read_obj(out).unwrap().positions;
    let t = read_obj(target).unwrap().positions;
    0.5 * r.iter().zip(&t).map(|(a, b)| (a - b).powi(2)).sum::<f64>()
}

/// Moves vertex `v` of `pred` by `h` along `axis` and writes it.
fn perturbed(pred: &Path, v: usize, axis: usize, h: f64, out: &Path) {
    let mut d = read_obj(pred).unwrap();
    d.positions[3 * v + axis] += h;
    write_obj(out, &d).unwrap();
}

/// Checks the largest component of `g` along `axis` against a central finite difference of the
/// loss through the command itself: `run(input, output)` runs it on a perturbed prediction.
fn check_grad_through_cli(
    dir: &Path,
    pred: &Path,
    target: &Path,
    g: &[f64],
    axis: usize,
    run: impl Fn(&Path, &Path),
) {
    let v = (0..g.len() / 3)
        .max_by(|&a, &b| {
            g[3 * a + axis]
                .abs()
                .partial_cmp(&g[3 * b + axis].abs())
                .unwrap()
        })
        .unwrap();
    let h = 1e-6;
    let mut loss = [0.0; 2];
    for (k, step) in [h, -h].into_iter().enumerate() {
        let (i, o) = (
            dir.join(format!("fd_in{k}.obj")),
            dir.join(format!("fd_out{k}.obj")),
        );
        perturbed(pred, v, axis, step, &i);
        run(&i, &o);
        loss[k] = loss_of(&o, target);
    }
    let fd = (loss[0] - loss[1]) / (2.0 * h);
    let an = g[3 * v + axis];
    println!("vertex {v}, axis {axis}: grad {an} fd {fd}");
    assert!((fd - an).abs() <= 1e-5 * an.abs());
}

#[test]
fn project_inextensible_contract() {
    let dir = tmp("inext");
    let (rest, pred, target) = inputs(&dir, 1);
    let (out, gradf, stats) = (
        dir.join("out.obj"),
        dir.join("grad.txt"),
        dir.join("stats.json"),
    );
    // `coerce project inextensible --rest REST --input I --out O --density 0.2`, more to add
    let project = |i: &Path, o: &Path| {
        let mut c = bin();
        c.args(["project", "inextensible", "--rest"])
            .arg(&rest)
            .arg("--input")
            .arg(i)
            .arg("--out")
            .arg(o)
            .args(["--density", "0.2"]);
        c
    };
    let msg = run_ok(
        project(&pred, &out)
            .args(["--eps", "0.1", "--target"])
            .arg(&target)
            .arg("--grad-out")
            .arg(&gradf)
            .arg("--stats-json")
            .arg(&stats),
    );
    println!("{msg}");
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&stats).unwrap()).unwrap();
    for k in [
        "iterations",
        "forward_seconds",
        "backward_seconds",
        "active_constraints",
        "max_violation",
        "objective",
        "solver",
    ] {
        assert!(s.get(k).is_some(), "STATS.json lacks {k}");
    }
    assert!(s["max_violation"].as_f64().unwrap() <= 1e-9);
    assert!(s["active_constraints"].as_u64().unwrap() > 0);
    let o = read_obj(&out).unwrap();
    let p = read_obj(&pred).unwrap();
    assert_eq!(o.faces, p.faces);
    assert_eq!(
        o.face_uvs, p.face_uvs,
        "texture coordinates and groups carried over"
    );
    let g = grad(&gradf);
    assert_eq!(g.len(), p.positions.len());
    // the gradient agrees with a finite difference of the whole command
    check_grad_through_cli(&dir, &pred, &target, &g, 0, |i, o| {
        run_ok(&mut project(i, o));
    });
    // the default answered by the active-set Newton method, no interior-point iteration
    assert!(s["active_set_iterations"].as_u64().unwrap() >= 1, "{s}");
    assert_eq!(s["iterations"].as_u64(), Some(0), "{s}");
    // the same projection by the interior point on a working set (--no-active-set) and on
    // every edge from the start (--no-working-set as well)
    let other = |name: &str, flags: &[&str]| {
        let (o2, s2) = (
            dir.join(format!("{name}.obj")),
            dir.join(format!("{name}.json")),
        );
        run_ok(project(&pred, &o2).args(flags).arg("--stats-json").arg(&s2));
        let st: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&s2).unwrap()).unwrap();
        (read_obj(&o2).unwrap(), st)
    };
    let (o_ws, s_ws) = other("working_set", &["--no-active-set"]);
    assert!(s_ws["working_set_rounds"].as_u64().unwrap() >= 1, "{s_ws}");
    assert_eq!(s_ws["active_set_iterations"].as_u64(), Some(0), "{s_ws}");
    let (o_all, s_all) = other("all_edges", &["--no-active-set", "--no-working-set"]);
    assert_eq!(s_all["working_set_rounds"].as_u64(), Some(0), "{s_all}");
    for (name, o2) in [("working set", &o_ws), ("every edge", &o_all)] {
        let d = max_abs_diff(&o.positions, &o2.positions);
        println!("active-set Newton against the interior point on {name}: max |Δr*| {d:.1e}");
        assert!(d <= 1e-9, "{d}");
    }
}

#[test]
fn project_quasistatic_contract() {
    let dir = tmp("qs");
    let (rest, pred, target) = inputs(&dir, 2);
    let (out, gradf, stats) = (
        dir.join("out.obj"),
        dir.join("grad.txt"),
        dir.join("stats.json"),
    );
    let args = |i: &Path, o: &Path| {
        let mut c = bin();
        c.args(["project", "quasistatic", "--rest"])
            .arg(&rest)
            .arg("--input")
            .arg(i)
            .arg("--out")
            .arg(o)
            .args([
                "--mu",
                "0.1",
                "--k-edge",
                "5",
                "--k-bend",
                "0.2",
                "--k-axial",
                "0.1",
            ]);
        c
    };
    run_ok(
        args(&pred, &out)
            .arg("--target")
            .arg(&target)
            .arg("--grad-out")
            .arg(&gradf)
            .arg("--stats-json")
            .arg(&stats),
    );
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&stats).unwrap()).unwrap();
    for k in [
        "iterations",
        "forward_seconds",
        "backward_seconds",
        "objective",
        "solver",
        "dE_dmu",
        "newton_iterations",
        "residual",
        "stretching",
        "compression",
        "bending",
        "axial",
        "zero_length",
    ] {
        assert!(s.get(k).is_some(), "STATS.json lacks {k}");
    }
    assert!(s["residual"].as_f64().unwrap() <= 1e-10);
    let total: f64 = [
        "stretching",
        "compression",
        "bending",
        "axial",
        "zero_length",
    ]
    .iter()
    .map(|k| s[k].as_f64().unwrap())
    .sum();
    assert!((total - s["objective"].as_f64().unwrap()).abs() <= 1e-12 * total);
    let g = grad(&gradf);
    check_grad_through_cli(&dir, &pred, &target, &g, 1, |i, o| {
        run_ok(&mut args(i, o));
    });
    // dE/dμ against a finite difference in μ
    let dmu = s["dE_dmu"].as_f64().unwrap();
    let mut lm = [0.0; 2];
    for (k, mu) in ["0.1000001", "0.0999999"].iter().enumerate() {
        let o = dir.join(format!("mu{k}.obj"));
        let mut c = bin();
        c.args(["project", "quasistatic", "--rest"])
            .arg(&rest)
            .arg("--input")
            .arg(&pred)
            .arg("--out")
            .arg(&o)
            .args([
                "--mu",
                mu,
                "--k-edge",
                "5",
                "--k-bend",
                "0.2",
                "--k-axial",
                "0.1",
            ]);
        run_ok(&mut c);
        lm[k] = loss_of(&o, &target);
    }
    let fd = (lm[0] - lm[1]) / 2e-7;
    println!("dE/dmu {dmu} fd {fd}");
    assert!((fd - dmu).abs() <= 1e-5 * dmu.abs());
}

#[test]
fn quasistatic_warm_start_from_a_previous_result() {
    // the next frame of an animation: a slightly moved prediction, solved from the previous
    // frame's result, reaches the equilibrium that a cold solve reaches, in fewer iterations
    let dir = tmp("qs_init");
    let (rest, pred, _) = inputs(&dir, 4);
    let g = tshirt(TShirtPreset::Coarse).unwrap();
    let p1 = read_obj(&pred).unwrap().positions;
    let p2 = smooth_displacement(&p1, 0.6, 0.01, 9);
    let pred2 = dir.join("pred2.obj");
    write_obj(&pred2, &g.obj_data(&p2)).unwrap();
    let solve = |input: &Path, out: &str, init: Option<&Path>| {
        let (o, st) = (dir.join(out), dir.join(format!("{out}.json")));
        let mut c = bin();
        c.args(["project", "quasistatic", "--mu", "0.1", "--rest"])
            .arg(&rest)
            .arg("--input")
            .arg(input)
            .arg("--out")
            .arg(&o)
            .arg("--stats-json")
            .arg(&st);
        if let Some(i) = init {
            c.arg("--init").arg(i);
        }
        run_ok(&mut c);
        let s: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&st).unwrap()).unwrap();
        (read_obj(&o).unwrap().positions, s)
    };
    let (_, _) = solve(&pred, "frame1.obj", None);
    let (cold, sc) = solve(&pred2, "frame2_cold.obj", None);
    let (warm, sw) = solve(&pred2, "frame2_warm.obj", Some(&dir.join("frame1.obj")));
    let its = |s: &serde_json::Value| s["newton_iterations"].as_u64().unwrap();
    let diff = max_abs_diff(&cold, &warm);
    println!(
        "Newton iterations cold {}, warm {}; largest difference {diff:.2e} m",
        its(&sc),
        its(&sw)
    );
    assert_eq!(sw["warm_start"], serde_json::json!(true));
    assert_eq!(sc["warm_start"], serde_json::json!(false));
    assert!(its(&sw) < its(&sc));
    assert!(diff < 1e-6, "{diff}");
    // a start with other faces is refused
    let small = one_triangle(&dir);
    let o = bin()
        .args(["project", "quasistatic", "--mu", "0.1", "--rest"])
        .arg(&rest)
        .arg("--input")
        .arg(&pred2)
        .arg("--out")
        .arg(dir.join("x.obj"))
        .arg("--init")
        .arg(&small)
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--init"));
}

#[test]
fn bad_input_gives_clear_errors() {
    let dir = tmp("bad");
    let (rest, pred, _) = inputs(&dir, 3);
    let out = dir.join("out.obj");
    let bad = dir.join("bad.obj");
    std::fs::write(&bad, "v 0 0 0\nv 1 0 0\nv 0 1 nan\nf 1 2 3\n").unwrap();
    let o = bin()
        .args(["project", "inextensible", "--rest"])
        .arg(&rest)
        .arg("--input")
        .arg(&bad)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("bad.obj:3") && e.contains("non-finite"), "{e}");
    // a prediction with other faces
    let small = one_triangle(&dir);
    let o = bin()
        .args(["project", "quasistatic", "--mu", "0.1", "--rest"])
        .arg(&rest)
        .arg("--input")
        .arg(&small)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("vertices"));
    // --target without --grad-out
    let o = bin()
        .args(["project", "inextensible", "--rest"])
        .arg(&rest)
        .arg("--input")
        .arg(&pred)
        .arg("--out")
        .arg(&out)
        .arg("--target")
        .arg(&pred)
        .output()
        .unwrap();
    assert!(!o.status.success());
    // negative mu
    let o = bin()
        .args(["project", "quasistatic", "--mu", "-1", "--rest"])
        .arg(&rest)
        .arg("--input")
        .arg(&pred)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(!out.exists(), "no output written on failure");
}

#[test]
fn data_train_eval_predict_end_to_end() {
    // the commands a user chains, on a tiny data set of the coarse shirt
    let d = tmp("pipeline");
    let data = d.join("data");
    let out = run_ok(
        bin()
            .args([
                "data", "generate", "--preset", "demo", "--train", "2", "--val", "1", "--test",
                "1", "--out",
            ])
            .arg(&data),
    );
    assert!(out.contains("simulated 4 samples"), "{out}");
    // again: everything is skipped
    let out = run_ok(
        bin()
            .args([
                "data", "generate", "--preset", "demo", "--train", "2", "--val", "1", "--test",
                "1", "--out",
            ])
            .arg(&data),
    );
    assert!(out.contains("simulated 0 samples (4 already done"), "{out}");
    let out = run_ok(
        bin()
            .args(["data", "stats", "--renders", "1", "--data"])
            .arg(&data),
    );
    assert!(
        out.contains("| penetration (mm) |") && out.contains("train_000"),
        "{out}"
    );
    assert!(data.join("stats/stats.json").exists());
    let run = d.join("run");
    let train = |extra: &[&str]| {
        let mut c = bin();
        c.args([
            "train",
            "--mode",
            "inextensible",
            "--epochs",
            "2",
            "--batch",
            "2",
        ])
        .args(["--resolution", "16"])
        .args(extra)
        .arg("--data")
        .arg(&data)
        .arg("--out")
        .arg(&run);
        c
    };
    let out = run_ok(&mut train(&[]));
    assert!(
        out.contains("epoch 2/2") && out.contains("best validation SqrtMSE"),
        "{out}"
    );
    let log = std::fs::read_to_string(run.join("log.jsonl")).unwrap();
    assert_eq!(log.lines().count(), 2);
    // a finished run resumes to nothing new
    let out = run_ok(&mut train(&[]));
    assert!(
        out.contains("resuming") && !out.contains("epoch 2/2"),
        "{out}"
    );
    // other options on the same run folder are refused
    let o = train(&["--lr", "0.5"]).output().unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("another configuration"));
    let out = run_ok(bin().args(["eval", "--run"]).arg(&run));
    assert!(out.contains("| test | network + inextensible |"), "{out}");
    let js: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("eval.json")).unwrap()).unwrap();
    let rows = js.as_array().unwrap();
    assert_eq!(rows.len(), 9, "3 splits × 3 outputs");
    for r in rows {
        assert!(r["sqrt_mse_mm"].as_f64().unwrap() > 0.0);
        assert!(r["max_dist_mm"].as_f64().unwrap() >= r["sqrt_mse_mm"].as_f64().unwrap());
    }
    // only the rows asked for, with the same numbers
    let sub = d.join("eval-sub");
    run_ok(
        bin()
            .args([
                "eval",
                "--postprocess",
                "inextensible",
                "--split",
                "test",
                "--run",
            ])
            .arg(&run)
            .arg("--out")
            .arg(&sub),
    );
    let js2: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(sub.join("eval.json")).unwrap()).unwrap();
    let sub_rows = js2.as_array().unwrap();
    assert_eq!(sub_rows.len(), 2, "test × (network, inextensible)");
    for r in sub_rows {
        assert_eq!(r["split"], "test");
        let full = rows
            .iter()
            .find(|f| f["split"] == "test" && f["output"] == r["output"])
            .unwrap();
        assert_eq!(full["sqrt_mse_mm"], r["sqrt_mse_mm"]);
    }
    let o = bin()
        .args(["eval", "--split", "everything", "--run"])
        .arg(&run)
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("unknown split"));
    let obj = d.join("shirt.obj");
    run_ok(
        bin()
            .args([
                "predict",
                "--pose-seed",
                "3",
                "--postprocess",
                "inextensible",
                "--run",
            ])
            .arg(&run)
            .arg("--out")
            .arg(&obj),
    );
    let m = read_obj(&obj).unwrap().mesh().unwrap();
    // the demo's shirt: the coarse preset sized to its body
    let spec = coerce_sim::data::DataSpec::demo();
    let g = coerce_sim::data::garment(&spec.garment, spec.body).unwrap();
    assert_eq!(m.n_vertices(), g.n_vertices);
    // the inextensible postprocess holds the strain limit on the predicted shirt
    let topo = g.topology().unwrap();
    let rest = g.rest_state(&topo).unwrap();
    let worst = coerce_mesh::edge_ratios(&m.positions, &topo.edges, &rest.edge_lengths)
        .into_iter()
        .fold(0.0, f64::max);
    assert!(worst <= 1.1 + 1e-6, "stretch {worst}");
    let _ = std::fs::remove_dir_all(d);
}

/// `coerce reproduce` on the demo preset cut to 2 training samples, 1 epoch per run, into `out`.
fn reproduce_tiny(out: &Path) -> Command {
    let mut c = bin();
    c.args([
        "reproduce",
        "--preset",
        "demo",
        "--train",
        "2",
        "--epochs",
        "1",
        "--prior-epochs",
        "1",
        "--batch-size",
        "2",
        "--out",
    ])
    .arg(out);
    c
}

#[test]
fn reproduce_on_the_test_split_only_leaves_the_other_columns_empty() {
    // `--splits test`: every table row has test figures and dashes elsewhere, and the saved
    // evaluations hold only the test split; without it, the same folder is evaluated anew on
    // every split (the cached rows of the subset are not taken for the whole)
    let d = tmp("reproduce_splits");
    run_ok(reproduce_tiny(&d).args(["--splits", "test"]));
    let report = std::fs::read_to_string(d.join("report.md")).unwrap();
    let row = report
        .lines()
        .find(|l| l.starts_with("| network (baseline) |"))
        .unwrap();
    println!("{row}");
    assert!(
        row.starts_with("| network (baseline) | – | – | – | – | "),
        "{row}"
    );
    assert!(!row.ends_with("| – | – |"), "{row}");
    let splits_in = |path: &Path| -> Vec<String> {
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        let mut s: Vec<String> = v["rows"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r["split"].as_str().unwrap().to_string())
            .collect();
        s.sort();
        s.dedup();
        s
    };
    let cached = d.join("runs/baseline/eval_report.json");
    assert_eq!(splits_in(&cached), ["test"]);
    run_ok(&mut reproduce_tiny(&d));
    assert_eq!(splits_in(&cached), ["test", "train", "val"]);
    let report = std::fs::read_to_string(d.join("report.md")).unwrap();
    assert!(!report.contains("| network (baseline) | – |"));
    let out = reproduce_tiny(&d)
        .args(["--splits", "tset"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("unknown split \"tset\""));
}

#[test]
fn reproduce_only_inextensible_trains_and_reports_no_quasistatic_run() {
    // `--only inextensible` (Table 2 with --train 8000): the baseline and the inextensibility
    // run only, no quasistatic evaluation in the cached rows, no Table 3 and no Fig. 9
    let d = tmp("reproduce_only");
    run_ok(reproduce_tiny(&d).args(["--splits", "test", "--only", "inextensible"]));
    let mut runs: Vec<String> = std::fs::read_dir(d.join("runs"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    runs.sort();
    assert_eq!(runs, ["baseline", "inextensible"]);
    let cached = std::fs::read_to_string(d.join("runs/baseline/eval_report.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&cached).unwrap();
    let outputs: Vec<&str> = v["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["output"].as_str().unwrap())
        .collect();
    assert_eq!(outputs, ["network", "network + inextensible"]);
    let report = std::fs::read_to_string(d.join("report.md")).unwrap();
    assert!(report.contains("Inextensibility (the analogue of Table 1)"));
    assert!(report.contains("| trained with the prior + postprocess |"));
    assert!(!report.contains("Table 3"), "{report}");
    assert!(report.contains("energies_inextensible.svg"));
    assert!(!report.contains("energies_quasistatic.svg"));
    assert!(!d.join("energies_quasistatic.svg").exists());
    // Fig. 7 (the baseline's quasistatic postprocess at each μ) belongs to the quasistatic
    // family: it used to be drawn here with the ground truth alone
    assert!(!report.contains("Fig. 7"), "{report}");
    assert!(!d.join("mu_sweep.png").exists());
    // report.html: the same tables, and the 3D views of this family only
    let page = std::fs::read_to_string(d.join("report.html")).unwrap();
    assert!(page.contains("Inextensibility (the analogue of Table 1)"));
    assert!(page.contains("<table>"));
    let start = page.find("id=\"coerce-data\">").unwrap() + "id=\"coerce-data\">".len();
    let end = start + page[start..].find("</script>").unwrap();
    let data: serde_json::Value = serde_json::from_str(&page[start..end]).unwrap();
    let samples = data["samples"].as_array().unwrap();
    assert!(!samples.is_empty() && samples.len() <= 3);
    let labels: Vec<&str> = samples[0]["views"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v["label"].as_str().unwrap())
        .collect();
    assert_eq!(
        labels,
        [
            "ground truth",
            "network (baseline)",
            "baseline + inextensibility postprocess",
            "inextensible + postprocess"
        ]
    );
    // the viewer is inlined: the page needs no other file and no network
    assert!(page.contains("window.coerceViewer"));
    assert!(!page.contains("<script src="));
    let out = reproduce_tiny(&d)
        .args(["--only", "quasi"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("unknown family \"quasi\""), "{err}");
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn reproduce_report_only_reports_the_runs_trained_elsewhere_and_trains_nothing() {
    // a reproduction spread over sittings: the data set and some runs made with `coerce data
    // generate` and `coerce train` in reproduce's layout; --report-only reports on those
    // (their configuration must match reproduce's) and leaves the rest out
    let d = tmp("reproduce_report_only");
    let report_only = || {
        let mut c = reproduce_tiny(&d);
        c.args(["--splits", "test", "--report-only"]);
        c
    };
    // nothing there: a clear error, and nothing simulated
    let out = report_only().output().unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--report-only needs the data set"), "{err}");
    assert!(!d.join("data/meta.json").exists());
    let data = d.join("data");
    run_ok(
        bin()
            .args([
                "data", "generate", "--preset", "demo", "--train", "2", "--out",
            ])
            .arg(&data),
    );
    let out = report_only().output().unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("needs a finished baseline run"), "{err}");
    let runs = d.join("runs");
    let train = |args: &[&str], out: &str| {
        run_ok(
            bin()
                .args(["train", "--epochs", "1", "--batch", "2", "--data"])
                .arg(&data)
                .args(args)
                .arg("--out")
                .arg(runs.join(out)),
        );
    };
    train(&["--mode", "baseline"], "baseline");
    let base = runs.join("baseline");
    let base = base.to_str().unwrap();
    train(
        &[
            "--mode",
            "quasistatic",
            "--mu",
            "0.1",
            "--lr",
            "3e-4",
            "--init-from",
            base,
        ],
        "quasistatic-mu0.1",
    );
    let out = run_ok(&mut report_only());
    println!("{out}");
    assert!(out.contains("inextensible: no run in"), "{out}");
    let report = std::fs::read_to_string(d.join("report.md")).unwrap();
    let has_row = |start: &str| report.lines().any(|l| l.starts_with(start));
    assert!(has_row("| network (baseline) | – | – | – | – | "));
    assert!(has_row("| postprocess only |"));
    assert!(has_row(
        "| trained with the prior + postprocess (μ = 0.1) |"
    ));
    assert!(!has_row("| trained with the prior |"), "{report}");
    assert!(!has_row("| trained with the prior + postprocess (μ = 1) |"));
    assert!(!report.contains("learned μ"), "{report}");
    assert!(d.join("test0_stretch.png").exists() && d.join("mu_sweep.png").exists());
    // nothing was trained: only the two runs are there
    let mut kept: Vec<String> = std::fs::read_dir(&runs)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    kept.sort();
    assert_eq!(kept, ["baseline", "quasistatic-mu0.1"]);
}

#[test]
fn body_smpl_contract_poses_a_user_model_file() {
    use coerce_mesh::npy::{write_npz, NpzMember};
    let dir = tmp("smpl");
    // two joints, J0 = (0, 0, 0) and J1 = (0, 1, 0), regressed from two marker vertices
    let v = [0.2, 0.5, 0.0, 0.0, 1.5, 0.3, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0];
    let w = [1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0];
    let jr = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0];
    let model = dir.join("model.npz");
    write_npz(
        &model,
        &[
            NpzMember::F64("v_template", &[4, 3], &v),
            NpzMember::I64("f", &[2, 3], &[0, 1, 2, 0, 2, 3]),
            NpzMember::F64("weights", &[4, 2], &w),
            NpzMember::F64("J_regressor", &[2, 4], &jr),
            NpzMember::I64("kintree_table", &[2, 2], &[-1, 0, 0, 1]),
        ],
    )
    .unwrap();
    let out = dir.join("posed.obj");
    // the contract's order: --pose (whose value may start with a minus sign) before --out
    let smpl = |pose: Option<&str>| {
        let mut c = bin();
        c.args(["body", "--model", "smpl", "--smpl-model"])
            .arg(&model);
        if let Some(p) = pose {
            c.args(["--pose", p]);
        }
        c.arg("--out").arg(&out);
        c
    };
    // no pose: the rest pose, v_template exactly
    run_ok(&mut smpl(None));
    let rest = read_obj(&out).unwrap();
    assert_eq!(rest.positions, v.to_vec());
    assert_eq!(rest.faces, vec![[0, 1, 2], [0, 2, 3]]);
    // root −90° about x, joint 1 +90° about z (a leading minus sign must parse as a value)
    let h = std::f64::consts::FRAC_PI_2;
    run_ok(&mut smpl(Some(&format!("-{h},0,0,0,0,{h}"))));
    let x = read_obj(&out).unwrap().positions;
    // v0 = Rx(−90°)(0.2, 0.5, 0) = (0.2, 0, −0.5); J1 → (0, 0, −1);
    // v1 = Rx(−90°) Rz(90°) (0, 0.5, 0.3) + (0, 0, −1) = (−0.5, 0.3, −1)
    let want = [
        0.2, 0.0, -0.5, -0.5, 0.3, -1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0,
    ];
    let e = max_abs_diff(&x, &want);
    assert!(e < 1e-12, "{x:?}");
    // wrong pose length, no model file: clear errors, nothing written
    std::fs::remove_file(&out).unwrap();
    let o = smpl(Some("0,0,0")).output().unwrap();
    assert!(!o.status.success());
    let msg = String::from_utf8_lossy(&o.stderr);
    assert!(msg.contains("three axis-angle numbers per joint"), "{msg}");
    assert!(!out.exists());
    let o = bin()
        .args(["body", "--model", "smpl", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--smpl-model"));
}
