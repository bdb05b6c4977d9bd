//! The data set on small cases (Issue 5): same seed same data, sharding, resume after an
//! interruption, the .npy format, and corrupted-file errors.

use coerce_sim::data::{self, npy, DataSet, DataSpec};
use coerce_sim::SampleParams;
use std::path::{Path, PathBuf};

/// The coarse shirt with short drives and settles: a few seconds per data set.
fn tiny() -> DataSpec {
    DataSpec {
        train: 2,
        val: 1,
        test: 1,
        max_attempts: 3,
        // short phases: these tests are about the data plumbing, not the physics
        max_penetration: 1.0,
        eps: 0.1,
        sample: SampleParams {
            drive_seconds: 0.08,
            drive_dt: 0.04,
            settle_dt: 0.05,
            settle_speed: 0.05,
            max_settle_seconds: 0.1,
            drape_seconds: 0.1,
            drape_dt: 0.05,
            settle_damping: Some(5.0),
        },
        // the fast body: the plumbing is the same for every body
        body: coerce_body::BodyKind::Procedural,
        ..DataSpec::demo()
    }
}

/// Shard `index` of `count`.
fn shard(index: usize, count: usize) -> data::GenerateOptions {
    data::GenerateOptions {
        shard: index,
        shards: count,
        ..Default::default()
    }
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("coerce-data-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn bytes(dir: &Path, f: &str) -> Vec<u8> {
    std::fs::read(dir.join(f)).unwrap()
}

#[test]
fn same_seed_same_data_whatever_the_sharding_or_interruptions() {
    let spec = tiny();
    let a = tmp("a");
    let r = data::generate(&a, &spec, shard(0, 1), &|_, _| {}).unwrap();
    assert_eq!((r.simulated, r.skipped), (4, 0));
    data::merge(&a).unwrap();

    // two shards, as two machines of a batch job would run them
    let b = tmp("b");
    let r0 = data::generate(&b, &spec, shard(0, 2), &|_, _| {}).unwrap();
    let r1 = data::generate(&b, &spec, shard(1, 2), &|_, _| {}).unwrap();
    assert_eq!(r0.simulated + r1.simulated, 4);
    // merging before every shard is done is an error naming what is missing
    let c = tmp("c");
    data::generate(&c, &spec, shard(1, 2), &|_, _| {}).unwrap();
    let e = data::merge(&c).unwrap_err().to_string();
    assert!(e.contains("missing"), "{e}");
    data::merge(&b).unwrap();

    // an interrupted run (only shard 1 done: train 1 and test 0; one record truncated
    // mid-write) resumes: the finished sample is skipped, the broken one redone
    let rec = c.join("samples/test/000000.npy");
    let full = std::fs::read(&rec).unwrap();
    std::fs::write(&rec, &full[..full.len() / 2]).unwrap();
    let r = data::generate(&c, &spec, shard(0, 1), &|_, _| {}).unwrap();
    println!("resume: {r:?}");
    assert_eq!(r.skipped, 1, "one intact record of shard 1 is kept");
    assert_eq!(r.simulated, 3);
    data::merge(&c).unwrap();

    for f in [
        "train/theta.npy",
        "train/r_T.npy",
        "val/r_T.npy",
        "test/d_local.npy",
        "mesh/drape.npy",
    ] {
        assert_eq!(bytes(&a, f), bytes(&b, f), "{f}: sharded run differs");
        assert_eq!(bytes(&a, f), bytes(&c, f), "{f}: resumed run differs");
    }
    // a different seed gives different poses
    let d = tmp("d");
    let spec2 = DataSpec {
        seed: 1,
        val: 0,
        test: 0,
        ..tiny()
    };
    data::generate(&d, &spec2, shard(0, 1), &|_, _| {}).unwrap();
    data::merge(&d).unwrap();
    let (_, t1) = npy::read_f64(&a.join("train/theta.npy")).unwrap();
    let (_, t2) = npy::read_f64(&d.join("train/theta.npy")).unwrap();
    assert_ne!(t1, t2, "another seed, other poses");
    // generating into a folder made with another spec is refused
    let e = data::generate(&a, &spec2, shard(0, 1), &|_, _| {})
        .unwrap_err()
        .to_string();
    assert!(e.contains("another --out"), "{e}");
    // and so is one whose samples came from a simulator with other parameters
    let meta_path = d.join("meta.json");
    let meta = std::fs::read_to_string(&meta_path).unwrap();
    let fp = data::simulator_fingerprint(&coerce_sim::SimParams {
        eps: spec2.eps,
        ..Default::default()
    });
    assert!(
        meta.contains(&fp),
        "meta.json records the simulator: {meta}"
    );
    std::fs::write(&meta_path, meta.replace(&fp, "0123456789abcdef")).unwrap();
    let e = data::generate(&d, &spec2, shard(0, 1), &|_, _| {})
        .unwrap_err()
        .to_string();
    assert!(e.contains("other parameters"), "{e}");

    // what was written loads, and r_T = r̃ + F d_local
    let ds = DataSet::load(&a).unwrap();
    let n = ds.meta.n_vertices;
    let tr = &ds.splits[0];
    assert_eq!(tr.len, 2);
    assert_eq!(tr.r_t.len(), 2 * 3 * n);
    let mut worst: f64 = 0.0;
    for k in 0..2 * n {
        let f = &tr.frames[9 * k..9 * k + 9];
        for r in 0..3 {
            let mut s = tr.r_tilde[3 * k + r];
            for c in 0..3 {
                s += f[3 * r + c] * tr.d_local[3 * k + c];
            }
            worst = worst.max((s - tr.r_t[3 * k + r]).abs());
        }
    }
    println!("|r̃ + F d − r_T| ≤ {worst:.2e}");
    assert!(worst < 1e-12);

    // corrupted files: each error names the file, and the sample where there is one
    let bad = tmp("bad");
    copy_dir(&a, &bad);
    let p = bad.join("train/r_T.npy");
    let full = std::fs::read(&p).unwrap();
    std::fs::write(&p, &full[..full.len() - 8]).unwrap();
    let e = DataSet::load(&bad).unwrap_err().to_string();
    println!("truncated: {e}");
    assert!(e.contains("r_T.npy") && e.contains("truncated"), "{e}");
    std::fs::write(&p, &full).unwrap();
    // NaN in the second training sample
    let (shape, mut v) = npy::read_f64(&p).unwrap();
    v[3 * n + 5] = f64::NAN;
    npy::write_f64(&p, &shape, &v).unwrap();
    let e = DataSet::load(&bad).unwrap_err().to_string();
    println!("nan: {e}");
    assert!(e.contains("sample (row) 1"), "{e}");
    // a vertex count that does not match the mesh
    npy::write_f64(&p, &[2, n - 1, 3], &v[..2 * 3 * (n - 1)]).unwrap();
    let e = DataSet::load(&bad).unwrap_err().to_string();
    println!("shape: {e}");
    assert!(
        e.contains(
            "expected [2, {n}, 3]"
                .replace("{n}", &n.to_string())
                .as_str()
        ),
        "{e}"
    );
    // a per-sample record with the wrong length is reported with its index by merge
    npy::write_f64(&bad.join("samples/test/000000.npy"), &[7], &[0.0; 7]).unwrap();
    let e = data::merge(&bad).unwrap_err().to_string();
    println!("record: {e}");
    assert!(e.contains("test sample 0"), "{e}");
    for d in [a, b, c, d, bad] {
        let _ = std::fs::remove_dir_all(d);
    }
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let t = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &t);
        } else {
            std::fs::copy(e.path(), t).unwrap();
        }
    }
}

#[test]
fn npy_round_trip_and_header() {
    let d = tmp("npy");
    let p = d.join("x.npy");
    let v: Vec<f64> = (0..24).map(|k| k as f64 * 0.5 - 3.0).collect();
    npy::write_f64(&p, &[2, 3, 4], &v).unwrap();
    let raw = std::fs::read(&p).unwrap();
    assert_eq!(&raw[..8], b"\x93NUMPY\x01\x00");
    let hlen = u16::from_le_bytes([raw[8], raw[9]]) as usize;
    assert_eq!((10 + hlen) % 64, 0, "data aligned to 64 bytes");
    let h = std::str::from_utf8(&raw[10..10 + hlen]).unwrap();
    assert!(
        h.contains("'descr': '<f8'") && h.contains("'shape': (2, 3, 4)"),
        "{h}"
    );
    assert_eq!(npy::read_f64(&p).unwrap(), (vec![2, 3, 4], v));
    let q = d.join("i.npy");
    npy::write_i64(&q, &[3], &[-1, 0, 7]).unwrap();
    assert_eq!(npy::read_i64(&q).unwrap(), (vec![3], vec![-1, 0, 7]));
    // 1-D shape is written as a one-element tuple, 0-D as ()
    let raw = String::from_utf8_lossy(&std::fs::read(&q).unwrap()).to_string();
    assert!(raw.contains("'shape': (3,)"), "{raw}");
    // wrong dtype, bad magic and a wrong length are errors
    assert!(npy::read_f64(&q)
        .unwrap_err()
        .to_string()
        .contains("float array"));
    std::fs::write(&q, b"hello world, not numpy").unwrap();
    assert!(npy::read_i64(&q).unwrap_err().to_string().contains("magic"));
    assert!(npy::write_f64(&p, &[5], &[1.0; 4]).is_err());
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn a_setting_where_every_sample_fails_stops_early_with_a_clear_error() {
    // no penetration at all is accepted: every sample is rejected
    let spec = DataSpec {
        train: 20,
        val: 0,
        test: 0,
        max_penetration: -1.0,
        max_attempts: 1,
        ..tiny()
    };
    let d = tmp("failfast");
    let simulated = std::sync::atomic::AtomicUsize::new(0);
    let e = data::generate(&d, &spec, shard(0, 1), &|n, _| {
        simulated.fetch_max(n, std::sync::atomic::Ordering::Relaxed);
    })
    .unwrap_err()
    .to_string();
    let n = simulated.into_inner();
    println!("{e}\n{n} of 20 samples simulated");
    assert!(e.contains("stopped") && e.contains("none succeeded"), "{e}");
    // it stopped after `fail_fast` failures (samples already running on other threads finish)
    let fail_fast = data::GenerateOptions::default().fail_fast;
    assert!(
        n >= fail_fast && n <= fail_fast + rayon::current_num_threads(),
        "{n}"
    );
    let tried = std::fs::read_dir(d.join("samples/train"))
        .map(|r| r.count())
        .unwrap_or(0);
    assert_eq!(tried, 0, "nothing was written");
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn the_simulator_fingerprint_of_earlier_data_sets_is_kept() {
    use coerce_sim::SimParams;
    // the fingerprint the demo and paper data sets recorded before SimParams grew fields
    assert_eq!(
        data::simulator_fingerprint(&SimParams::default()),
        "1053cf2a34a99d9c"
    );
    // a field added since changes it only where it differs from its default
    let p = SimParams {
        max_halvings: 5,
        ..SimParams::default()
    };
    assert_ne!(data::simulator_fingerprint(&p), "1053cf2a34a99d9c");
    assert!(format!("{p:?}").ends_with("max_halvings: 5 }"), "{p:?}");
}

#[test]
fn shards_in_folders_of_their_own_gather_into_the_unsharded_bytes() {
    // three machines without a shared file system: each shard into its own folder; the
    // folders gathered into a new one give the arrays of one unsharded run
    let spec = tiny();
    let whole = tmp("gather-whole");
    data::generate(&whole, &spec, shard(0, 1), &|_, _| {}).unwrap();
    data::merge(&whole).unwrap();
    // the drape once, copied into every shard folder before it starts (what the cluster
    // drivers do): the same drape as a run that computes it itself
    let seed = tmp("gather-seed-folder");
    data::prepare(&seed, &spec).unwrap();
    assert_eq!(
        bytes(&seed, "mesh/drape.npy"),
        bytes(&whole, "mesh/drape.npy")
    );
    assert!(!seed.join("samples").exists(), "prepare simulates nothing");
    let parts: Vec<PathBuf> = (0..3).map(|s| tmp(&format!("gather-part{s}"))).collect();
    for (s, p) in parts.iter().enumerate() {
        std::fs::create_dir_all(p.join("mesh")).unwrap();
        std::fs::copy(seed.join("meta.json"), p.join("meta.json")).unwrap();
        for f in std::fs::read_dir(seed.join("mesh")).unwrap() {
            let f = f.unwrap().path();
            std::fs::copy(&f, p.join("mesh").join(f.file_name().unwrap())).unwrap();
        }
        data::generate(p, &spec, shard(s, 3), &|_, _| {}).unwrap();
        let marks = data::finished_shards(p).unwrap();
        assert_eq!(marks.len(), 1);
        assert_eq!((marks[0].shard, marks[0].shards), (s, 3));
    }
    let out = tmp("gather-out");
    let r = data::gather(&out, &parts).unwrap();
    assert_eq!((r.shards, r.folders, r.samples, r.copied), (3, 3, 4, 4));
    for f in [
        "train/theta.npy",
        "train/r_T.npy",
        "train/frames.npy",
        "val/r_T.npy",
        "test/d_local.npy",
        "mesh/drape.npy",
        "meta.json",
    ] {
        assert_eq!(
            bytes(&whole, f),
            bytes(&out, f),
            "{f}: gathered shards differ"
        );
    }
    assert!(data::verify(&out).unwrap().ok());
    // refusals, each naming what is wrong
    let e = data::gather(&tmp("gather-x"), &parts[..2])
        .unwrap_err()
        .to_string();
    assert!(e.contains("shards [2] of 3 are in none"), "{e}");
    let twice = vec![parts[0].clone(), parts[0].clone()];
    let e = data::gather(&tmp("gather-y"), &twice)
        .unwrap_err()
        .to_string();
    assert!(e.contains("given twice"), "{e}");
    let other = tmp("gather-seed");
    let spec2 = DataSpec { seed: 7, ..tiny() };
    data::generate(&other, &spec2, shard(2, 3), &|_, _| {}).unwrap();
    let mixed = vec![parts[0].clone(), parts[2].clone(), other.clone()];
    let e = data::gather(&tmp("gather-z"), &mixed)
        .unwrap_err()
        .to_string();
    assert!(e.contains("another spec"), "{e}");
    let four = tmp("gather-four");
    data::generate(&four, &spec, shard(3, 4), &|_, _| {}).unwrap();
    let e = data::gather(&tmp("gather-w"), &[parts[0].clone(), four.clone()])
        .unwrap_err()
        .to_string();
    assert!(e.contains("one shard count"), "{e}");
    // a sample of shard 0 found in shard 2's folder as well
    let stray = parts[2].join("samples/train/000000.npy");
    std::fs::create_dir_all(parts[2].join("samples/train")).unwrap();
    std::fs::copy(parts[0].join("samples/train/000000.npy"), &stray).unwrap();
    let e = data::gather(
        &tmp("gather-v"),
        &[parts[0].clone(), parts[2].clone(), parts[1].clone()],
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("is also in"), "{e}");
    std::fs::remove_file(&stray).unwrap();
    // into one of the shard folders: the same arrays
    let r = data::gather(&parts[1], &parts).unwrap();
    assert_eq!(r.copied, 4 - 1, "shard 1's own sample stays where it is");
    assert_eq!(
        bytes(&whole, "train/r_T.npy"),
        bytes(&parts[1], "train/r_T.npy")
    );
    // a finished shard whose record went missing (val 0 is sample 2 of all: shard 2)
    std::fs::remove_file(parts[2].join("samples/val/000000.json")).unwrap();
    let e = data::gather(&tmp("gather-u"), &[parts[0].clone(), parts[2].clone()])
        .unwrap_err()
        .to_string();
    assert!(e.contains("shards [1] of 3"), "{e}");
    let e = data::gather(
        &tmp("gather-t"),
        &[parts[0].clone(), parts[2].clone(), tmp_shard1(&spec)],
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("missing from"), "{e}");
    for d in parts.iter().chain([&whole, &out, &other, &four, &seed]) {
        let _ = std::fs::remove_dir_all(d);
    }
}

/// A fresh folder holding shard 1 of 3 of `spec`.
fn tmp_shard1(spec: &DataSpec) -> PathBuf {
    let d = tmp("gather-shard1");
    data::generate(&d, spec, shard(1, 3), &|_, _| {}).unwrap();
    d
}
