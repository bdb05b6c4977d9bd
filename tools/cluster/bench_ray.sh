#!/usr/bin/env bash
# Samples per second of the plain multi-threaded `coerce data generate` against the Ray driver
# (a local cluster of all cores) with 1, 2 and 4 shards, on the demo preset; checks that every
# run gives the same arrays. Usage: tools/cluster/bench_ray.sh [SAMPLES] [PYTHON WITH RAY]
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
for shards in 1 2 4; do
    extra=()
    [ "$shards" -gt 1 ] && extra=(--threads 1)
    "$py" "$root/tools/cluster/coerce_ray.py" --num-cpus "$cores" --coerce "$bin" --local-dir "$out/local$shards" \
        generate --out "$out/ray$shards" --shards "$shards" --progress-every 1000 --summary "$out/s$shards.json" \
        -- "${spec[@]}" "${extra[@]}" >"$out/log$shards" 2>&1 || { cat "$out/log$shards"; exit 1; }
    "$py" -c "import json,sys; s=json.load(open(sys.argv[1])); print(f\"ray, {s['shards']} shards: {s['samples_per_second']:.2f} samples/s ({s['seconds']:.1f} s, {s['failures']} failures)\")" "$out/s$shards.json"
    for f in train/theta.npy train/r_T.npy train/frames.npy; do
        cmp -s "$out/plain/$f" "$out/ray$shards/$f" || { echo "$f differs with $shards shards" >&2; exit 1; }
    done
done
