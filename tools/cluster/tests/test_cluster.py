"""The cluster paths of `coerce data generate`, end to end on this machine: a real local Ray
cluster (a head and a worker node process on 127.0.0.1) running the driver with one shard
killed midway and retried; the Slurm array script's body run with fake SLURM_ARRAY_TASK_IDs;
the Kubernetes Indexed Job manifest parsed and its shard script run with fake
JOB_COMPLETION_INDEXes. Every path ends in arrays byte-identical to one unsharded run.

COERCE_BIN: the coerce binary (default: target/debug/coerce).
"""

import glob
import json
import os
import secrets
import shutil
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[3]
CLUSTER = ROOT / "tools" / "cluster"
COERCE = os.environ.get("COERCE_BIN", str(ROOT / "target" / "debug" / "coerce"))
# 8 samples of the coarse shirt on the fast body: two per shard of four
SPEC = ["--preset", "demo", "--train", "6", "--val", "1", "--test", "1", "--body", "procedural", "--threads", "1"]
ARRAYS = [f"{s}/{a}" for s in ("train", "val", "test") for a in ("theta.npy", "r_T.npy", "r_tilde.npy", "frames.npy", "d_local.npy")]
# (stats.jsonl holds wall times: equal in everything but those)


def same_arrays(a: Path, b: Path):
    for f in ARRAYS + ["meta.json", "mesh/drape.npy"]:
        assert (a / f).read_bytes() == (b / f).read_bytes(), f"{f} differs between {a} and {b}"


@pytest.fixture(scope="session")
def reference(tmp_path_factory):
    """One unsharded, multi-threaded run of SPEC."""
    d = tmp_path_factory.mktemp("reference")
    spec = SPEC[:-2]  # without --threads 1: all cores
    subprocess.run([COERCE, "data", "generate", *spec, "--out", str(d)], check=True, capture_output=True)
    subprocess.run([COERCE, "data", "merge", "--out", str(d)], check=True, capture_output=True)
    return d


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture()
def ray_cluster(tmp_path):
    """A head node and a second (worker) node, each its own `ray start` process."""
    ray = shutil.which("ray") or str(Path(sys.executable).parent / "ray")
    port = free_port()
    # Ray's token authentication: one token for every node and the driver
    os.environ["RAY_AUTH_TOKEN"] = secrets.token_hex(32)
    env = dict(os.environ, RAY_USAGE_STATS_ENABLED="0")
    # a short path: Ray's socket paths must stay under 108 bytes
    temp = Path(tempfile.mkdtemp(prefix="ray", dir="/tmp"))
    r = subprocess.run(
        [ray, "start", "--head", f"--port={port}", "--num-cpus=1", "--include-dashboard=false", f"--temp-dir={temp}", "--disable-usage-stats"],
        env=env, capture_output=True, text=True,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    try:
        r = subprocess.run(
            [ray, "start", f"--address=127.0.0.1:{port}", "--num-cpus=1", "--disable-usage-stats"],
            env=env, capture_output=True, text=True,
        )
        assert r.returncode == 0, r.stdout + r.stderr
        yield f"127.0.0.1:{port}"
    finally:
        subprocess.run([ray, "stop", "--force"], env=env, capture_output=True)
        shutil.rmtree(temp, ignore_errors=True)


def test_ray_driver_with_a_killed_shard_retries_it_and_merges_the_unsharded_bytes(ray_cluster, reference, tmp_path):
    out = tmp_path / "data"
    local = tmp_path / "local"
    cmd = [sys.executable, str(CLUSTER / "coerce_ray.py"), "--address", ray_cluster, "--coerce", COERCE, "--local-dir", str(local),
           "generate", "--out", str(out), "--shards", "4", "--progress-every", "1", "--summary", str(tmp_path / "summary.json"), "--", *SPEC]
    driver = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    # kill shard 1's coerce process once it has written its first sample
    killed = False
    deadline = time.time() + 600
    while driver.poll() is None and time.time() < deadline and not killed:
        if glob.glob(str(local / "coerce-ray" / "*" / "0001" / "samples" / "*" / "*.json")):
            r = subprocess.run(["pkill", "-9", "-f", "data generate .*--shard 1 --shards 4"], capture_output=True)
            killed = r.returncode == 0
        time.sleep(0.05)
    text, _ = driver.communicate(timeout=900)
    print(text)
    assert killed, "shard 1 finished before it could be killed"
    assert driver.returncode == 0, text
    assert "shard 1: failed (try 1)" in text and "retrying" in text, text
    assert "samples," in text and "/s" in text, "progress lines"
    same_arrays(out, reference)
    verify = subprocess.run([COERCE, "data", "verify", "--data", str(out)], capture_output=True, text=True)
    assert verify.returncode == 0, verify.stdout + verify.stderr
    # a second driver with the same spec runs nothing again and merges the same bytes
    again = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert again.returncode == 0, again.stdout + again.stderr
    assert "4 already in" in again.stdout and "0 to run" in again.stdout, again.stdout
    same_arrays(out, reference)
    # the same driver fans `coerce eval` out over runs and splits: the rows of a direct eval
    run = tmp_path / "run"
    t = subprocess.run([COERCE, "train", "--data", str(out), "--mode", "baseline", "--epochs", "1", "--batch", "2", "--resolution", "16", "--out", str(run)], capture_output=True, text=True)
    assert t.returncode == 0, t.stdout + t.stderr
    ev = tmp_path / "eval.json"
    e = subprocess.run([sys.executable, str(CLUSTER / "coerce_ray.py"), "--address", ray_cluster, "--coerce", COERCE, "eval", "--run", str(run), "--split", "test", "--split", "val", "--out", str(ev), "--", "--postprocess", "inextensible"], capture_output=True, text=True, timeout=600)
    assert e.returncode == 0, e.stdout + e.stderr
    fanned = json.loads(ev.read_text())[str(run)]
    assert sorted(fanned) == ["test", "val"]
    direct = tmp_path / "direct"
    subprocess.run([COERCE, "eval", "--run", str(run), "--split", "test", "--postprocess", "inextensible", "--out", str(direct)], check=True, capture_output=True)
    rows = json.loads((direct / "eval.json").read_text())
    assert fanned["test"] == rows, (fanned["test"], rows)
    # another spec into the same folder is refused
    other = subprocess.run(cmd[:-len(SPEC)] + [*SPEC, "--seed", "3"], capture_output=True, text=True, timeout=300)
    assert other.returncode != 0 and "another spec" in other.stderr, other.stdout + other.stderr


def test_slurm_array_script_passes_the_task_id_as_the_shard(reference, tmp_path):
    out = tmp_path / "data"
    script = CLUSTER / "slurm_generate.sh"
    env = dict(os.environ, COERCE=COERCE, SHARDS="4", OUT=str(out), LOCAL=str(tmp_path / "node"))
    env.pop("SLURM_CPUS_PER_TASK", None)
    # the neutral drape once, into OUT/seed; every task starts from it
    r = subprocess.run(["bash", str(script), "--", *SPEC], env=dict(env, MODE="prepare"), capture_output=True, text=True)
    assert r.returncode == 0 and (out / "seed" / "mesh" / "drape.npy").exists(), r.stdout + r.stderr
    for task in (2, 0, 3, 1):
        r = subprocess.run(["bash", str(script), "--", *SPEC], env=dict(env, SLURM_ARRAY_TASK_ID=str(task)), capture_output=True, text=True)
        assert r.returncode == 0, r.stdout + r.stderr
        assert (out / "shards-in" / f"{task:04d}" / "shards" / f"{task:04d}-of-0004.json").exists()
    # a finished shard is not run twice
    r = subprocess.run(["bash", str(script), "--", *SPEC], env=dict(env, SLURM_ARRAY_TASK_ID="1"), capture_output=True, text=True)
    assert "already in" in r.stdout, r.stdout + r.stderr
    # without an array task id: a clear error
    r = subprocess.run(["bash", str(script), "--", *SPEC], env=env, capture_output=True, text=True)
    assert r.returncode != 0 and "array job" in r.stderr, r.stderr
    r = subprocess.run(["bash", str(script)], env=dict(env, MODE="merge"), capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    same_arrays(out, reference)


def test_kubernetes_indexed_job_runs_the_shard_script_with_the_completion_index(reference, tmp_path):
    job = yaml.safe_load((CLUSTER / "k8s" / "data-job.yaml").read_text())
    assert job["kind"] == "Job" and job["apiVersion"] == "batch/v1"
    spec = job["spec"]
    assert spec["completionMode"] == "Indexed"
    c = spec["template"]["spec"]["containers"][0]
    env = {e["name"]: e["value"] for e in c["env"]}
    assert int(env["SHARDS"]) == spec["completions"], "SHARDS must equal the completions"
    assert c["command"] == ["/usr/local/bin/coerce-shard"]
    mounts = {m["mountPath"] for m in c["volumeMounts"]}
    assert {"/work", "/out"} <= mounts
    merge = yaml.safe_load((CLUSTER / "k8s" / "merge-job.yaml").read_text())
    assert "coerce data merge --out /out /out/shards-in/" in " ".join(merge["spec"]["template"]["spec"]["containers"][0]["args"])
    docker = (CLUSTER / "k8s" / "Dockerfile").read_text()
    assert "COPY tools/cluster/k8s/shard.sh /usr/local/bin/coerce-shard" in docker
    # the container's script, run here with the index Kubernetes would set
    work, out = tmp_path / "work", tmp_path / "out"
    subprocess.run([COERCE, "data", "generate", *SPEC, "--prepare-only", "--out", str(out / "seed")], check=True, capture_output=True)
    for index in range(4):
        r = subprocess.run(
            ["sh", str(CLUSTER / "k8s" / "shard.sh"), *SPEC],
            env=dict(os.environ, COERCE=COERCE, JOB_COMPLETION_INDEX=str(index), SHARDS="4", WORK=str(work), OUT_DIR=str(out)),
            capture_output=True, text=True,
        )
        assert r.returncode == 0, r.stdout + r.stderr
        assert (out / "shards-in" / f"{index:04d}" / "shards" / f"{index:04d}-of-0004.json").exists()
    folders = sorted(glob.glob(str(out / "shards-in" / "[0-9]*")))
    r = subprocess.run([COERCE, "data", "merge", "--out", str(out), *folders], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "merged 4 shards from 4 folders" in r.stdout, r.stdout
    same_arrays(out, reference)
