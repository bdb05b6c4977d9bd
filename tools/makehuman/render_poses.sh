#!/bin/sh
# Renders the MakeHuman body in twelve sampled poses (pose scale 0.45, the `paper` preset's),
# front and back, into docs/images/makehuman_poses.png (a 3 × 4 grid; needs pillow).
set -e
mkdir -p docs/images
bin=${COERCE:-target/release/coerce}
tmp=$(mktemp -d)
for s in 1 2 3 4 5 6 7 8 9 10 11 12; do
  "$bin" body --pose-seed "$s" --pose-scale 0.45 --out "$tmp/pose$s.obj" > /dev/null
  "$bin" render --mesh "$tmp/pose$s.obj" --out "$tmp" --size 300 > /dev/null
done
python3 - "$tmp" docs/images/makehuman_poses.png <<'PY'
import sys
from PIL import Image
d, out = sys.argv[1], sys.argv[2]
ims = [Image.open(f"{d}/pose{i}.png") for i in range(1, 13)]
w, h = ims[0].size
grid = Image.new("RGB", (3 * w, 4 * h), "white")
for k, im in enumerate(ims):
    grid.paste(im, ((k % 3) * w, (k // 3) * h))
grid.save(out, optimize=True)
PY
rm -rf "$tmp"
echo "wrote docs/images/makehuman_poses.png"
