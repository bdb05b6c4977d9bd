#!/usr/bin/env bash
# Samples per second of the plain multi-threaded `coerce data generate` against the Ray driver
# (a local cluster of all cores) with 1, 2 and 4 shards (and 4 with every shard computing the
# drape itself, --no-seed), on the demo preset; checks that every run gives the same arrays. Usage: tools/cluster/bench_ray.sh [SAMPLES] [PYTHON WITH RAY]
set -euo pipefail
n="${1:-64}"
py="${2:-python3}"
root="$(cd "$(dirname "$0")/../.." && pwd)"
bin="$root/target/release/coerce"
spec=(--preset demo --train "$n" --val 0 --test 0)
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
cores="$(nproc)"
t0=$(date +%s.%N)
"$bin" data generate "${spec[@]}" --out "$out/plain" >/dev/null
"$bin" data merge --out "$out/plain" >/dev/null
t1=$(date +%s.%N)
printf 'plain, %s threads: %.2f samples/s (%.1f s)\n' "$cores" "$(echo "$n / ($t1 - $t0)" | bc -l)" "$(echo "$t1 - $t0" | bc -l)"
for run in 1 2 4 4-no-seed; do
    shards="${run%%-*}"
    extra=()
    [ "$shards" -gt 1 ] && extra=(--threads 1)
    seed=()
    [ "$run" = 4-no-seed ] && seed=(--no-seed)
    "$py" "$root/tools/cluster/coerce_ray.py" --num-cpus "$cores" --coerce "$bin" --local-dir "$out/local$run" \
        generate --out "$out/ray$run" --shards "$shards" --progress-every 1000 --summary "$out/s$run.json" "${seed[@]}" \
        -- "${spec[@]}" "${extra[@]}" >"$out/log$run" 2>&1 || { cat "$out/log$run"; exit 1; }
    "$py" -c "import json,sys; s=json.load(open(sys.argv[1])); print(f\"ray, {sys.argv[2]} shards: {s['samples_per_second']:.2f} samples/s ({s['seconds']:.1f} s, {s['failures']} failures)\")" "$out/s$run.json" "$run"
    for f in train/theta.npy train/r_T.npy train/frames.npy; do
        cmp -s "$out/plain/$f" "$out/ray$run/$f" || { echo "$f differs with $run shards" >&2; exit 1; }
    done
done
