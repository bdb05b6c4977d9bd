"""coerce on a Ray cluster: a data set generated shard by shard on the cluster's workers, and
`coerce eval` fanned out over runs and splits.

    python tools/cluster/coerce_ray.py generate --out data/ --shards 16 -- --preset paper --seed 0
    python tools/cluster/coerce_ray.py eval --run runs/base --run runs/inext --split test --split val

`generate` first computes the neutral drape once (`coerce data generate --prepare-only`) and
ships it to every shard, then runs one Ray task per shard. A task runs `coerce data generate --shard S --shards N`
(the spec is everything after `--`, as `coerce data generate` takes it) into a folder on its
worker's local disk, then returns the shard folder as a tar archive, which the driver unpacks
into OUT/shards/SSSS and marks done. No shared file system is needed. A task that fails or
whose worker is lost is retried (`--retries`); a retry on the same worker resumes the samples
its folder already holds. When every shard is in, the driver runs
`coerce data merge --out OUT OUT/shards/*`, which checks the shards (one spec, every sample
once) and merges them. A driver that was stopped and is started again with the same
arguments reruns only the shards that are not in OUT/shards yet.

Connects with `ray.init(address=...)`: `--address auto` joins the cluster this machine is part
of (`ray start --head` / `ray start --address HEAD:6379`); without `--address` a local cluster
is started on this machine. The `coerce` binary must be on every worker (`--coerce PATH`,
default `coerce` on the PATH).
"""

from __future__ import annotations

import argparse
import hashlib
import io
import json
import os
import shutil
import subprocess
import sys
import tarfile
import tempfile
import threading
import time
from pathlib import Path

import ray

# ---------------------------------------------------------------------------------------
# on the workers


@ray.remote
class Progress:
    """Samples done per shard, reported by the tasks, read by the driver."""

    def __init__(self):
        self.done = {}
        self.attempts = {}

    def report(self, shard, done, total, attempt):
        # (samples done, samples of the shard, when this try started, its samples then)
        now = time.time()
        prev = self.done.get(shard)
        if prev is None or self.attempts.get(shard, 0) < attempt:
            prev = (done, total, now, done)
        self.done[shard] = (done, total, prev[2], prev[3])
        self.attempts[shard] = max(self.attempts.get(shard, 0), attempt)

    def read(self):
        return self.done, self.attempts


def _count_records(folder: Path) -> int:
    return sum(1 for _ in folder.glob("samples/*/*.json"))


@ray.remote(max_retries=2, retry_exceptions=True)
def prepare(coerce: str, spec: list[str]):
    """meta.json and mesh/ of the spec (the neutral drape), as a tar archive: every shard starts
    from them instead of computing the drape again."""
    with tempfile.TemporaryDirectory() as d:
        r = subprocess.run([coerce, "data", "generate", *spec, "--prepare-only", "--out", d], capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"coerce data generate --prepare-only: {r.stderr.strip()[-500:]}")
        buf = io.BytesIO()
        with tarfile.open(fileobj=buf, mode="w") as tar:
            tar.add(Path(d) / "meta.json", arcname="meta.json")
            tar.add(Path(d) / "mesh", arcname="mesh")
        return buf.getvalue()


@ray.remote(max_retries=0)
def generate_shard(coerce: str, spec: list[str], key: str, shard: int, shards: int, total: int, progress, local_dir: str | None, seed: bytes | None):
    """Runs one shard into this worker's local folder and returns the folder as a tar archive.

    The local folder is keyed by the spec and shard, so a retry on the same worker resumes it;
    a new one starts from `seed` (meta.json and mesh/ of the spec) when given.
    """
    local = Path(local_dir or tempfile.gettempdir()) / "coerce-ray" / key / f"{shard:04d}"
    local.mkdir(parents=True, exist_ok=True)
    if seed is not None and not (local / "meta.json").exists():
        with tarfile.open(fileobj=io.BytesIO(seed)) as tar:
            tar.extractall(local, filter="data")
    # which try this is (kept beside the folder, so a retry knows it is one)
    tries = local.parent / f"{shard:04d}.tries"
    attempt = int(tries.read_text()) + 1 if tries.exists() else 1
    tries.write_text(str(attempt))
    cmd = [coerce, "data", "generate", *spec, "--shard", str(shard), "--shards", str(shards), "--out", str(local)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    err = []
    t = threading.Thread(target=lambda: err.extend(proc.stderr.readlines()), daemon=True)
    t.start()
    while proc.poll() is None:
        progress.report.remote(shard, _count_records(local), total, attempt)
        time.sleep(0.5)
    out = proc.stdout.read()
    t.join()
    progress.report.remote(shard, _count_records(local), total, attempt)
    if proc.returncode != 0:
        raise RuntimeError(f"shard {shard}: {' '.join(cmd)} exited with {proc.returncode}: {''.join(err[-5:]).strip() or out.strip()}")
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w") as tar:
        for name in ["meta.json", "mesh", "samples", "shards"]:
            p = local / name
            if p.exists():
                tar.add(p, arcname=name)
    return buf.getvalue()


@ray.remote(max_retries=0)
def eval_run(coerce: str, run_bytes: bytes, data_bytes: bytes | None, name: str, split: str, extra: list[str]):
    """Evaluates one run on one split in a scratch folder and returns its eval.json.

    The run (and the data set, when given) arrive as tar archives through Ray's object store,
    so the workers need no shared file system."""
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        with tarfile.open(fileobj=io.BytesIO(run_bytes)) as tar:
            tar.extractall(d / "run", filter="data")
        cmd = [coerce, "eval", "--run", str(d / "run"), "--split", split, "--out", str(d / "eval"), *extra]
        if data_bytes is not None:
            with tarfile.open(fileobj=io.BytesIO(data_bytes)) as tar:
                tar.extractall(d / "data", filter="data")
            cmd += ["--data", str(d / "data")]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"{name} {split}: {r.stderr.strip()[-500:]}")
        return (d / "eval" / "eval.json").read_text()


# ---------------------------------------------------------------------------------------
# the driver


def _spec_key(spec: list[str], shards: int) -> str:
    return hashlib.sha256(json.dumps([spec, shards]).encode()).hexdigest()[:16]


def _connect(address: str | None, num_cpus: int | None):
    if address:
        ray.init(address=address, log_to_driver=False)
    else:
        ray.init(num_cpus=num_cpus, log_to_driver=False)


def _tar_folder(p: Path) -> bytes:
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w") as tar:
        tar.add(p, arcname=".")
    return buf.getvalue()


def _shard_totals(meta: dict, shards: int) -> dict[int, int]:
    """Samples of each shard from a meta.json: sample g of the whole set belongs to shard g mod N."""
    total = sum(meta["spec"][k] for k in ("train", "val", "test"))
    return {s: len(range(s, total, shards)) for s in range(shards)}


def generate(a) -> int:
    out = Path(a.out)
    shard_root = out / "shards-in"
    shard_root.mkdir(parents=True, exist_ok=True)
    spec = a.spec
    key = _spec_key(spec, a.shards)
    # what an earlier driver of the same spec left: finished shards are not run again
    stamp = shard_root / "spec.json"
    if stamp.exists() and json.loads(stamp.read_text()) != {"spec": spec, "shards": a.shards}:
        print(f"{shard_root} holds shards of another spec ({stamp.read_text().strip()}); use another --out", file=sys.stderr)
        return 2
    stamp.write_text(json.dumps({"spec": spec, "shards": a.shards}))
    done = {s for s in range(a.shards) if (shard_root / f"{s:04d}" / ".complete").exists()}
    todo = [s for s in range(a.shards) if s not in done]
    print(f"{a.shards} shards, {len(done)} already in {shard_root}, {len(todo)} to run", flush=True)
    _connect(a.address, a.num_cpus)
    progress = Progress.remote()
    t0 = time.time()
    # the neutral drape once, shipped to every shard (kept beside the shards for a restart)
    seed_file = shard_root / "seed.tar"
    if todo and not a.no_seed:
        if not seed_file.exists():
            data = ray.get(prepare.options(num_cpus=a.cpus_per_shard).remote(a.coerce, spec))
            tmp = seed_file.with_suffix(".partial")
            tmp.write_bytes(data)
            os.replace(tmp, seed_file)
            print(f"the neutral drape: {time.time() - t0:.1f} s", flush=True)
        seed_bytes = seed_file.read_bytes()
        with tarfile.open(fileobj=io.BytesIO(seed_bytes)) as tar:
            totals = _shard_totals(json.load(tar.extractfile("meta.json")), a.shards)
        seed = ray.put(seed_bytes)
    else:
        seed = None
        totals = {s: None for s in range(a.shards)}  # known once the shards report
    pending = {}
    tries = {s: 0 for s in todo}
    failures = []

    def submit(s):
        tries[s] += 1
        ref = generate_shard.options(num_cpus=a.cpus_per_shard).remote(a.coerce, spec, key, s, a.shards, totals[s], progress, a.local_dir, seed)
        pending[ref] = s

    for s in todo:
        submit(s)
    last_print = 0.0
    while pending:
        ready, _ = ray.wait(list(pending), num_returns=1, timeout=1.0)
        for ref in ready:
            s = pending.pop(ref)
            try:
                archive = ray.get(ref)
            except Exception as e:  # a failed task or a lost worker
                msg = str(e).strip().splitlines()[-1] if str(e).strip() else type(e).__name__
                failures.append((s, msg))
                if tries[s] <= a.retries:
                    print(f"shard {s}: failed (try {tries[s]}): {msg}; retrying", flush=True)
                    submit(s)
                    continue
                print(f"shard {s}: failed {tries[s]} times, giving up: {msg}", file=sys.stderr, flush=True)
                continue
            dest = shard_root / f"{s:04d}"
            tmp = shard_root / f".{s:04d}.partial"
            shutil.rmtree(tmp, ignore_errors=True)
            with tarfile.open(fileobj=io.BytesIO(archive)) as tar:
                tar.extractall(tmp, filter="data")
            (tmp / ".complete").write_text(json.dumps({"shard": s, "tries": tries[s]}))
            shutil.rmtree(dest, ignore_errors=True)
            os.replace(tmp, dest)
            done.add(s)
            print(f"shard {s}: in ({len(done)}/{a.shards} shards, {time.time() - t0:.1f} s)", flush=True)
        if time.time() - last_print > a.progress_every:
            last_print = time.time()
            d, _ = ray.get(progress.read.remote())
            running = sorted(pending.values())
            n_done = sum(v[0] for v in d.values())
            rate = n_done / max(time.time() - t0, 1e-9)
            everything = sum(totals.values()) if None not in totals.values() else "?"

            def line(s):
                done_s, _, since, at = d.get(s, (0, None, time.time(), 0))
                total_s = totals[s] if totals[s] is not None else "?"
                r = (done_s - at) / max(time.time() - since, 1e-9)
                return f"{s}: {done_s}/{total_s} ({r:.2f}/s)"

            per = ", ".join(line(s) for s in running)
            print(f"{n_done}/{everything} samples, {rate:.2f}/s; shards in flight {per or '-'}; {len(failures)} failures", flush=True)
    if len(done) < a.shards:
        missing = sorted(set(range(a.shards)) - done)
        print(f"shards {missing} did not finish; run the same command again to retry them", file=sys.stderr)
        return 1
    folders = [str(shard_root / f"{s:04d}") for s in range(a.shards)]
    r = subprocess.run([a.coerce, "data", "merge", "--out", str(out), *folders], text=True)
    if r.returncode != 0:
        return r.returncode
    elapsed = time.time() - t0
    n = sum(_shard_totals(json.loads((out / "meta.json").read_text()), a.shards).values())
    summary = {"shards": a.shards, "samples": n, "seconds": elapsed, "samples_per_second": n / elapsed if elapsed > 0 else None, "failures": len(failures)}
    print(json.dumps(summary), flush=True)
    if a.summary:
        Path(a.summary).write_text(json.dumps(summary, indent=1))
    return 0


def evaluate(a) -> int:
    _connect(a.address, a.num_cpus)
    # each archive enters the object store once; every task on a node reads the same copy
    data_bytes = ray.put(_tar_folder(Path(a.data))) if a.data else None
    refs = {}
    for run in a.run:
        rb = ray.put(_tar_folder(Path(run)))
        for split in a.split:
            refs[eval_run.options(num_cpus=a.cpus_per_shard, max_retries=a.retries, retry_exceptions=True).remote(a.coerce, rb, data_bytes, run, split, a.extra)] = (run, split)
    failed = 0
    results = {}
    for ref, (run, split) in refs.items():
        try:
            results.setdefault(run, {})[split] = json.loads(ray.get(ref))
            print(f"{run} {split}: evaluated", flush=True)
        except Exception as e:
            failed += 1
            print(f"{run} {split}: failed: {e}", file=sys.stderr)
    out = Path(a.out)
    tmp = out.with_suffix(".tmp")
    tmp.write_text(json.dumps(results, indent=1))
    os.replace(tmp, out)
    print(f"wrote {out}")
    return 1 if failed else 0


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    extra = []
    if "--" in argv:
        k = argv.index("--")
        argv, extra = argv[:k], argv[k + 1 :]
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--address", help="Ray cluster address (`auto`, HOST:PORT, ray://HOST:10001); default: start a local one")
    p.add_argument("--num-cpus", type=int, help="CPUs of the local cluster started without --address")
    p.add_argument("--coerce", default="coerce", help="the coerce binary on the workers")
    p.add_argument("--retries", type=int, default=3, help="retries of a failed or lost task")
    p.add_argument("--cpus-per-shard", type=float, default=1, help="CPUs Ray reserves for each task")
    p.add_argument("--local-dir", help="where the workers keep their shard folders (default: their temporary folder)")
    sub = p.add_subparsers(dest="cmd", required=True)
    g = sub.add_parser("generate", help="a data set, one task per shard; the spec (coerce data generate's options) after --")
    g.add_argument("--out", required=True)
    g.add_argument("--shards", type=int, required=True)
    g.add_argument("--progress-every", type=float, default=5.0, help="seconds between progress lines")
    g.add_argument("--summary", help="write the timing summary as JSON here")
    g.add_argument("--no-seed", action="store_true", help="let every shard compute the neutral drape itself")
    e = sub.add_parser("eval", help="coerce eval of every --run on every --split; more eval options after --")
    e.add_argument("--run", action="append", required=True)
    e.add_argument("--split", action="append", default=None)
    e.add_argument("--data", help="the data set (default: each run's own)")
    e.add_argument("--out", default="eval_ray.json")
    a = p.parse_args(argv)
    if a.cmd == "generate":
        bad = {"--shard", "--shards", "--out"} & set(extra)
        if bad:
            p.error(f"{sorted(bad)} are the driver's; give the spec only after --")
        if a.shards < 1:
            p.error("--shards must be at least 1")
        a.spec = extra
        return generate(a)
    a.split = a.split or ["test"]
    a.extra = extra
    return evaluate(a)


if __name__ == "__main__":
    sys.exit(main())
