#!/bin/sh
# One shard of a Kubernetes Indexed Job: JOB_COMPLETION_INDEX is the shard. The shard is
# generated on the pod's local volume (/work, an emptyDir: a restarted container resumes it),
# then copied into the shared volume (/out) under shards-in/SSSS, or, with UPLOAD set, handed
# to that command as a tar archive on standard input (e.g. UPLOAD='aws s3 cp - s3://bucket/shards/$SHARD.tar').
# Arguments: coerce data generate's spec, the same for every index. WORK, OUT_DIR and COERCE
# override /work, /out and the binary (for a run outside the image).
set -eu
WORK="${WORK:-/work}"
OUT_DIR="${OUT_DIR:-/out}"
: "${JOB_COMPLETION_INDEX:?run as an Indexed Job}"
: "${SHARDS:?set SHARDS (the Job's completions)}"
SHARD="$JOB_COMPLETION_INDEX"
export SHARD
name="$(printf '%04d' "$SHARD")"
# the neutral drape computed once (coerce data generate --prepare-only --out $OUT_DIR/seed)
if [ -e "$OUT_DIR/seed/meta.json" ] && [ ! -e "$WORK/$name/meta.json" ]; then
    mkdir -p "$WORK/$name"
    cp -r "$OUT_DIR/seed/meta.json" "$OUT_DIR/seed/mesh" "$WORK/$name/"
fi
"${COERCE:-coerce}" data generate "$@" --shard "$SHARD" --shards "$SHARDS" --out "$WORK/$name"
if [ -n "${UPLOAD:-}" ]; then
    tar -C "$WORK/$name" -cf - . | sh -c "$UPLOAD"
else
    mkdir -p "$OUT_DIR/shards-in"
    rm -rf "$OUT_DIR/shards-in/.$name.partial"
    cp -r "$WORK/$name" "$OUT_DIR/shards-in/.$name.partial"
    touch "$OUT_DIR/shards-in/.$name.partial/.complete"
    rm -rf "$OUT_DIR/shards-in/$name"
    mv "$OUT_DIR/shards-in/.$name.partial" "$OUT_DIR/shards-in/$name"
fi
echo "shard $SHARD of $SHARDS done"
