#!/usr/bin/env bash
# A coerce data set on Slurm: one array task per shard, each into a folder of its own on the
# node's local disk, copied to shared storage when it is finished; then one merge job.
#
#   sbatch --export=ALL,MODE=prepare,SHARDS=16,OUT=/shared/data tools/cluster/slurm_generate.sh -- --preset paper --seed 0
#   sbatch --dependency=afterok:<prepare job id> --array=0-15 --export=ALL,SHARDS=16,OUT=/shared/data tools/cluster/slurm_generate.sh -- --preset paper --seed 0
#   sbatch --dependency=afterok:<array job id> --export=ALL,MODE=merge,SHARDS=16,OUT=/shared/data tools/cluster/slurm_generate.sh
#
# MODE=prepare computes the neutral drape once into OUT/seed (optional: without it every task
# computes it again); SLURM_ARRAY_TASK_ID is the shard. A task that was preempted or failed resumes the samples its
# local folder holds when it is requeued on the same node (`sbatch --requeue`), else starts
# over; a finished shard is never run twice. Everything after `--` is coerce data generate's
# spec (the same on every task). COERCE: the binary (default: coerce on the PATH); LOCAL: the
# node-local folder (default: $TMPDIR or /tmp).
#SBATCH --job-name=coerce-data
#SBATCH --cpus-per-task=8
#SBATCH --time=04:00:00
#SBATCH --output=coerce-data-%A_%a.out
set -euo pipefail
COERCE="${COERCE:-coerce}"
MODE="${MODE:-generate}"
: "${SHARDS:?set SHARDS, the number of shards (the size of the array)}"
: "${OUT:?set OUT, the data-set folder on shared storage}"
if [ "${1:-}" = "--" ]; then shift; fi
shards_dir="$OUT/shards-in"
case "$MODE" in
generate)
    : "${SLURM_ARRAY_TASK_ID:?run as an array job (sbatch --array=0-$((SHARDS - 1)))}"
    shard="$SLURM_ARRAY_TASK_ID"
    name="$(printf '%04d' "$shard")"
    if [ -e "$shards_dir/$name/.complete" ]; then
        echo "shard $shard of $SHARDS is already in $shards_dir/$name"
        exit 0
    fi
    local_dir="${LOCAL:-${TMPDIR:-/tmp}}/coerce-data-$SHARDS/$name"
    mkdir -p "$local_dir" "$shards_dir"
    if [ -e "$OUT/seed/meta.json" ] && [ ! -e "$local_dir/meta.json" ]; then
        cp -r "$OUT/seed/meta.json" "$OUT/seed/mesh" "$local_dir/"
    fi
    "$COERCE" data generate "$@" --shard "$shard" --shards "$SHARDS" \
        ${SLURM_CPUS_PER_TASK:+--threads "$SLURM_CPUS_PER_TASK"} --out "$local_dir"
    # into place in one rename: a half-copied shard is never taken for a finished one
    tmp="$shards_dir/.$name.partial.$$"
    rm -rf "$tmp"
    cp -r "$local_dir" "$tmp"
    touch "$tmp/.complete"
    rm -rf "${shards_dir:?}/$name"
    mv "$tmp" "$shards_dir/$name"
    echo "shard $shard of $SHARDS done: $shards_dir/$name"
    ;;
prepare)
    "$COERCE" data generate "$@" --prepare-only --out "$OUT/seed"
    ;;
merge)
    folders=()
    for s in $(seq 0 $((SHARDS - 1))); do folders+=("$shards_dir/$(printf '%04d' "$s")"); done
    "$COERCE" data merge --out "$OUT" "${folders[@]}"
    ;;
*)
    echo "MODE must be prepare, generate or merge, not $MODE" >&2
    exit 2
    ;;
esac
