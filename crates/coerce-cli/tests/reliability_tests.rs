//! Nothing lost, nothing silently wrong (Issue 32): each test is named after what broke when an
//! adversarial user tried it, and runs the release binary's commands the way they did.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_coerce"))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("coerce_rel_{}_{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

fn ok(c: &mut Command) -> String {
    let o = c.output().unwrap();
    assert!(o.status.success(), "{}", text(&o));
    text(&o)
}

/// Fails with exit status 1 (an error, not a panic's 101) and returns what it printed.
fn fails(c: &mut Command) -> String {
    let o = c.output().unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    text(&o)
}

fn generate(out: &Path, counts: [usize; 3], seed: u64) -> Command {
    let mut c = bin();
    c.args([
        "data",
        "generate",
        "--preset",
        "demo",
        "--body",
        "procedural",
    ])
    .args(["--train", &counts[0].to_string()])
    .args(["--val", &counts[1].to_string()])
    .args(["--test", &counts[2].to_string()])
    .args(["--seed", &seed.to_string(), "--threads", "1", "--out"])
    .arg(out);
    c
}

/// The tiny data set every test starts from (demo shirt on the procedural body, 2 / 1 / 1),
/// generated once per test binary; tests that damage it work on a copy.
fn data() -> &'static Path {
    static DATA: OnceLock<PathBuf> = OnceLock::new();
    DATA.get_or_init(|| {
        let d = tmp("shared").join("data");
        ok(&mut generate(&d, [2, 1, 1], 0));
        d
    })
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let t = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &t);
        } else {
            std::fs::copy(e.path(), &t).unwrap();
        }
    }
}

fn train(data: &Path, run: &Path, epochs: usize, extra: &[&str]) -> Command {
    let mut c = bin();
    c.args([
        "train",
        "--mode",
        "baseline",
        "--batch",
        "2",
        "--resolution",
        "8",
    ])
    .args(["--epochs", &epochs.to_string()])
    .args(extra)
    .arg("--data")
    .arg(data)
    .arg("--out")
    .arg(run);
    c
}

fn sha(p: &Path) -> String {
    coerce_mesh::files::sha256_file(p).unwrap()
}

/// The rest mesh and a stretched copy of it for `coerce project`.
fn project_inputs(dir: &Path, faces: &str) -> (PathBuf, PathBuf) {
    let v = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
    let w = "v 0 0 0\nv 1.3 0 0\nv 0 1.2 0.1\nv 1.2 1.3 0\n";
    let (r, p) = (dir.join("rest.obj"), dir.join("pred.obj"));
    std::fs::write(&r, format!("{v}{faces}")).unwrap();
    std::fs::write(&p, format!("{w}{faces}")).unwrap();
    (r, p)
}

fn project(layer: &str, rest: &Path, pred: &Path, out: &Path) -> Command {
    let mut c = bin();
    c.args(["project", layer]);
    if layer == "quasistatic" {
        c.args(["--mu", "0.1"]);
    }
    c.arg("--rest")
        .arg(rest)
        .arg("--input")
        .arg(pred)
        .arg("--out")
        .arg(out);
    c
}

#[test]
fn duplicated_face_gives_a_clear_error_not_a_panic_in_both_layers() {
    let d = tmp("dupface");
    // the same triangle twice, once reversed (a double-sided sheet), and once rotated
    for faces in ["f 1 2 3\nf 2 4 3\nf 3 2 1\n", "f 1 2 3\nf 2 4 3\nf 2 3 1\n"] {
        let (r, p) = project_inputs(&d, faces);
        for layer in ["quasistatic", "inextensible"] {
            let e = fails(&mut project(layer, &r, &p, &d.join("out.obj")));
            assert!(e.contains("same three vertices"), "{layer}: {e}");
        }
    }
    assert!(!d.join("out.obj").exists());
}

#[test]
fn output_naming_a_symlink_or_a_fifo_is_refused_and_left_alone() {
    let d = tmp("special");
    let (r, p) = project_inputs(&d, "f 1 2 3\nf 2 4 3\n");
    std::fs::write(d.join("target.obj"), "keep").unwrap();
    std::os::unix::fs::symlink(d.join("target.obj"), d.join("link.obj")).unwrap();
    let e = fails(&mut project("inextensible", &r, &p, &d.join("link.obj")));
    assert!(e.contains("symbolic link"), "{e}");
    assert_eq!(
        std::fs::read_to_string(d.join("target.obj")).unwrap(),
        "keep"
    );
    assert!(std::fs::symlink_metadata(d.join("link.obj"))
        .unwrap()
        .file_type()
        .is_symlink());
    let fifo = d.join("fifo");
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    let e = fails(&mut project("inextensible", &r, &p, &fifo));
    assert!(e.contains("special file"), "{e}");
    use std::os::unix::fs::FileTypeExt;
    assert!(std::fs::symlink_metadata(&fifo)
        .unwrap()
        .file_type()
        .is_fifo());
    // a device too (without writing to it)
    let e = fails(&mut project("inextensible", &r, &p, Path::new("/dev/full")));
    assert!(e.contains("special file"), "{e}");
}

#[test]
fn failed_later_write_leaves_no_partial_outputs_and_no_temporaries() {
    let d = tmp("partial");
    let (r, p) = project_inputs(&d, "f 1 2 3\nf 2 4 3\n");
    std::fs::write(d.join("file"), "").unwrap();
    let e = fails(
        project("quasistatic", &r, &p, &d.join("out.obj"))
            .arg("--stats-json")
            .arg(d.join("file/stats.json")),
    );
    assert!(e.contains("stats.json") || e.contains("file"), "{e}");
    assert!(!d.join("out.obj").exists(), "the mesh was written alone");
    let left: Vec<String> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(left.is_empty(), "temporaries left: {left:?}");
}

#[test]
fn out_dash_writes_the_mesh_to_standard_output() {
    let d = tmp("dash");
    let (r, p) = project_inputs(&d, "f 1 2 3\nf 2 4 3\n");
    let o = project("inextensible", &r, &p, Path::new("-"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", text(&o));
    let m = coerce_mesh::obj::parse_obj(&String::from_utf8_lossy(&o.stdout), "-").unwrap();
    assert_eq!(m.faces.len(), 2);
    assert!(String::from_utf8_lossy(&o.stderr).contains("inextensible:"));
}

#[test]
fn non_finite_or_absurd_training_flags_are_refused_before_anything_is_written() {
    let d = tmp("flags");
    for (flag, v, what) in [
        ("--lr", "inf", "learning rate"),
        ("--lr", "NaN", "learning rate"),
        ("--image-loss", "nan", "image-loss weight"),
        ("--normal-loss=-1", "", "normal-loss weight"),
        ("--mu", "1e300", "μ"),
        ("--mu-lr", "inf", "learning rate of log μ"),
    ] {
        let run = d.join(format!("run{}", flag.len() + v.len()));
        let args: Vec<&str> = [flag, v].into_iter().filter(|a| !a.is_empty()).collect();
        let e = fails(&mut train(data(), &run, 1, &args));
        assert!(e.contains(what), "{flag} {v}: {e}");
        assert!(!run.join("config.json").exists());
    }
}

#[test]
fn corrupted_checkpoint_is_refused_and_best_weights_kept() {
    let d = tmp("corrupt");
    let run = d.join("run");
    ok(&mut train(data(), &run, 1, &[]));
    let best = sha(&run.join("best/model.bpk"));
    // flip bytes in the middle of the saved weights
    let mp = run.join("checkpoint/model.bpk");
    let mut b = std::fs::read(&mp).unwrap();
    let k = b.len() / 2;
    for x in &mut b[k..k + 64] {
        *x ^= 0xa5;
    }
    std::fs::write(&mp, b).unwrap();
    let e = fails(&mut train(data(), &run, 2, &[]));
    assert!(e.contains("model.bpk") && e.contains("corrupted"), "{e}");
    assert_eq!(sha(&run.join("best/model.bpk")), best);
    // optimizer state from another run: refused too
    let other = d.join("other");
    ok(&mut train(data(), &other, 1, &["--seed", "5"]));
    ok(&mut train(data(), &d.join("fresh"), 1, &[]));
    std::fs::copy(
        other.join("checkpoint/optim.bpk"),
        d.join("fresh/checkpoint/optim.bpk"),
    )
    .unwrap();
    let e = fails(&mut train(data(), &d.join("fresh"), 2, &[]));
    assert!(e.contains("optim.bpk"), "{e}");
}

#[test]
fn missing_state_json_is_refused_unless_restart_is_asked_for() {
    let d = tmp("nostate");
    let run = d.join("run");
    ok(&mut train(data(), &run, 1, &[]));
    let best = sha(&run.join("best/model.bpk"));
    std::fs::remove_file(run.join("checkpoint/state.json")).unwrap();
    let e = fails(&mut train(data(), &run, 2, &[]));
    assert!(e.contains("--restart"), "{e}");
    assert_eq!(sha(&run.join("best/model.bpk")), best, "best/ replaced");
    assert_eq!(
        std::fs::read_to_string(run.join("log.jsonl"))
            .unwrap()
            .lines()
            .count(),
        1
    );
    let out = ok(&mut train(data(), &run, 2, &["--restart"]));
    assert!(
        out.contains("epoch 2/2") && !out.contains("resuming"),
        "{out}"
    );
}

#[test]
fn resume_with_another_data_set_is_refused() {
    let d = tmp("otherdata");
    let run = d.join("run");
    ok(&mut train(data(), &run, 1, &[]));
    // the same files under another identity (another seed in meta.json)
    let other = d.join("data2");
    copy_dir(data(), &other);
    let mp = other.join("meta.json");
    let meta = std::fs::read_to_string(&mp).unwrap();
    std::fs::write(&mp, meta.replacen("\"seed\": 0", "\"seed\": 9", 1)).unwrap();
    let e = fails(&mut train(&other, &run, 2, &[]));
    assert!(e.contains("another data set"), "{e}");
}

#[test]
fn non_finite_pose_scale_is_refused_before_meta_json_is_written() {
    let d = tmp("posescale");
    for v in ["nan", "inf", "-0.5", "3"] {
        let e = fails(generate(&d.join("data"), [1, 1, 1], 0).arg(format!("--pose-scale={v}")));
        assert!(e.contains("pose scale"), "{v}: {e}");
        assert!(!d.join("data/meta.json").exists());
    }
}

#[test]
fn data_set_without_validation_samples_is_refused_by_train() {
    let d = tmp("noval");
    let data = d.join("data");
    ok(&mut generate(&data, [1, 0, 1], 3));
    let e = fails(&mut train(&data, &d.join("run"), 1, &[]));
    assert!(e.contains("no validation samples"), "{e}");
    assert!(!d.join("run/best").exists());
}

/// Overwrites the first value of sample 0 in an `.npy` file of `<f8` values.
fn poke_first_value(p: &Path, v: f64) {
    let mut b = std::fs::read(p).unwrap();
    let hl = u16::from_le_bytes([b[8], b[9]]) as usize;
    b[10 + hl..18 + hl].copy_from_slice(&v.to_le_bytes());
    std::fs::write(p, b).unwrap();
}

#[test]
fn absurd_finite_value_in_r_t_is_refused_on_load() {
    let d = tmp("absurd");
    let data = d.join("data");
    copy_dir(self::data(), &data);
    poke_first_value(&data.join("train/r_T.npy"), 1e200);
    let e = fails(&mut train(&data, &d.join("run"), 1, &[]));
    assert!(e.contains("r_T.npy") && e.contains("implausible"), "{e}");
    let e = fails(bin().args(["data", "verify", "--data"]).arg(&data));
    assert!(e.contains("implausible"), "{e}");
}

#[test]
fn all_zero_mass_file_names_the_file_and_the_vertex() {
    let d = tmp("mass");
    let data = d.join("data");
    copy_dir(self::data(), &data);
    let mp = data.join("mesh/masses.npy");
    let mut b = std::fs::read(&mp).unwrap();
    let hl = u16::from_le_bytes([b[8], b[9]]) as usize;
    for x in &mut b[10 + hl..] {
        *x = 0;
    }
    std::fs::write(&mp, b).unwrap();
    let e = fails(&mut train(&data, &d.join("run"), 1, &[]));
    assert!(
        e.contains("masses.npy") && e.contains("vertex 0 has mass 0"),
        "{e}"
    );
}

#[test]
fn corrupt_per_sample_record_is_found_by_verify_and_repaired_by_generate() {
    let d = tmp("records");
    let data = d.join("data");
    copy_dir(self::data(), &data);
    let out = ok(bin().args(["data", "verify", "--data"]).arg(&data));
    assert!(
        out.contains("4 per-sample records good") && out.contains("ok"),
        "{out}"
    );
    let before = std::fs::read(data.join("train/r_T.npy")).unwrap();
    // a finite change inside a record (passes shape and finiteness), and a broken .json
    let rec = data.join("samples/train/000001.npy");
    let mut b = std::fs::read(&rec).unwrap();
    let k = b.len() - 100;
    b[k] ^= 0x01;
    std::fs::write(&rec, b).unwrap();
    std::fs::write(data.join("samples/val/000000.json"), "{\"split\": \"val\"").unwrap();
    let e = fails(bin().args(["data", "verify", "--data"]).arg(&data));
    assert!(e.contains("2 rejected") && e.contains("SHA-256"), "{e}");
    let out = ok(&mut generate(&data, [2, 1, 1], 0));
    assert!(out.contains("simulated 2 samples (2 already done"), "{out}");
    ok(bin().args(["data", "verify", "--data"]).arg(&data));
    assert_eq!(std::fs::read(data.join("train/r_T.npy")).unwrap(), before);
}

#[test]
fn second_writer_into_one_folder_is_refused() {
    let d = tmp("lock");
    let data = d.join("data");
    copy_dir(self::data(), &data);
    let held = coerce_mesh::files::FolderLock::acquire(&data, "generate-0-of-1", "test").unwrap();
    let e = fails(&mut generate(&data, [2, 1, 1], 0));
    assert!(e.contains("another process"), "{e}");
    drop(held);
    let run = d.join("run");
    let held = coerce_mesh::files::FolderLock::acquire(&run, "train", "test").unwrap();
    let e = fails(&mut train(&data, &run, 1, &[]));
    assert!(e.contains("another process"), "{e}");
    drop(held);
    ok(&mut train(&data, &run, 1, &[]));
}

#[test]
fn predict_with_an_absurd_pose_is_refused_and_writes_nothing() {
    let d = tmp("pose");
    let run = d.join("run");
    ok(&mut train(data(), &run, 1, &[]));
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data().join("meta.json")).unwrap()).unwrap();
    let dofs = meta["dof_names"].as_array().unwrap().len();
    let mut pose = vec!["0".to_string(); dofs];
    pose[0] = "1e10".into();
    let out = d.join("shirt.obj");
    let e = fails(
        bin()
            .args(["predict", "--pose", &pose.join(","), "--run"])
            .arg(&run)
            .arg("--out")
            .arg(&out),
    );
    assert!(e.contains("outside its range"), "{e}");
    assert!(!out.exists());
}

/// Runs `cmd` again and again, killing it after each of `delays` (seconds), then lets it
/// finish; returns how many runs were killed before they ended on their own.
fn kill_and_resume(mut cmd: impl FnMut() -> Command, delays: &[f64]) -> usize {
    let mut killed = 0;
    for &t in delays {
        let mut child = cmd()
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(std::time::Duration::from_secs_f64(t));
        if child.try_wait().unwrap().is_none() {
            child.kill().unwrap();
            killed += 1;
        }
        child.wait().unwrap();
    }
    ok(&mut cmd());
    killed
}

/// Delays (s) drawn from a fixed seed: "random moments" that are the same on every run.
fn delays(seed: u64, count: usize, max: f64) -> Vec<f64> {
    let mut z = seed;
    (0..count)
        .map(|_| {
            z = z
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            max * ((z >> 11) as f64 / (1u64 << 53) as f64)
        })
        .collect()
}

#[test]
fn killed_generation_and_training_resume_to_the_same_bytes() {
    let d = tmp("crash");
    let data = d.join("data");
    // moments within the length of an uninterrupted run, measured
    let t = std::time::Instant::now();
    ok(&mut generate(&d.join("reference"), [2, 1, 1], 0));
    let full = t.elapsed().as_secs_f64();
    let killed = kill_and_resume(|| generate(&data, [2, 1, 1], 0), &delays(1, 4, full));
    println!("generation: {killed} runs killed before the last one finished ({full:.1} s whole)");
    assert!(killed > 0, "no run was interrupted");
    for f in ["theta", "r_T", "r_tilde", "frames", "d_local"] {
        for split in ["train", "val", "test"] {
            let p = format!("{split}/{f}.npy");
            assert_eq!(sha(&data.join(&p)), sha(&self::data().join(&p)), "{p}");
        }
    }
    ok(bin().args(["data", "verify", "--data"]).arg(&data));
    let (a, b) = (d.join("a"), d.join("b"));
    let t = std::time::Instant::now();
    ok(&mut train(&data, &a, 12, &[]));
    let full = t.elapsed().as_secs_f64();
    // each resumed run is shorter than the whole: the moments shrink with it
    let moments: Vec<f64> = delays(2, 6, 0.6 * full)
        .iter()
        .enumerate()
        .map(|(k, t)| t / (k + 1) as f64)
        .collect();
    let killed = kill_and_resume(|| train(&data, &b, 12, &[]), &moments);
    println!("training: {killed} runs killed before the last one finished ({full:.1} s whole)");
    assert!(killed > 0, "no run was interrupted");
    // (optim.bpk holds the same moments, but burn writes its map in hash order)
    for f in [
        "best/model.bpk",
        "checkpoint/model.bpk",
        "checkpoint/state.json",
        "best/state.json",
    ] {
        assert_eq!(sha(&a.join(f)), sha(&b.join(f)), "{f}");
    }
}
