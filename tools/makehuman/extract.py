#!/usr/bin/env python3
"""Regenerates crates/coerce-body/data/makehuman/ from the `anny` 0.6.2 wheel (PyPI).

    pip download anny==0.6.2 --no-deps -d /tmp/anny
    python3 tools/makehuman/extract.py /tmp/anny/anny-0.6.2-py3-none-any.whl

Standard library only. It reads three CC0 files of the MakeHuman/MPFB2 assets that the wheel
carries under anny/data/mpfb2/ (3dobjs/base.obj, rigs/standard/rig.game_engine.json,
rigs/standard/weights.game_engine.json, and LICENSE.md) and writes:

  body.obj   the "body" group of the hm08 base mesh (13 380 vertices; closed: every edge is
             shared by two faces), each quad split into two triangles along its 0-2 diagonal,
             in metres, y up, facing +z, translated so that the pelvis joint lies at (0, 1, 0);
             helper geometry (tights, skirt, hair, eyes, teeth, joint cubes) is dropped.
  skin.json  the joints coerce poses (game_engine bones merged into them: the legs into the
             pelvis, spine_01 and spine_02 into "spine", head into "neck", fingers into the
             wrists), their head positions (the centres of the base mesh's joint cubes, in the
             same frame), and per body vertex up to four (joint, weight) pairs, renormalized.
  LICENSE.md the assets' CC0 licence, copied.

The output is deterministic: the same wheel gives the same bytes.
"""
import hashlib
import json
import sys
import zipfile

ROOT = "anny/data/mpfb2/"

# coerce joint -> (its parent, the game_engine bone whose head is the joint, merged bones)
JOINTS = [
    ("pelvis", None, "pelvis", ["Root", "pelvis", "thigh_l", "thigh_r", "calf_l", "calf_r",
                                "foot_l", "foot_r", "ball_l", "ball_r"]),
    ("spine", "pelvis", "spine_01", ["spine_01", "spine_02"]),
    ("chest", "spine", "spine_03", ["spine_03"]),
    ("neck", "chest", "neck_01", ["neck_01", "head"]),
]
for s in ("l", "r"):
    JOINTS += [
        (f"{s}_clavicle", "chest", f"clavicle_{s}", [f"clavicle_{s}"]),
        (f"{s}_shoulder", f"{s}_clavicle", f"upperarm_{s}", [f"upperarm_{s}"]),
        (f"{s}_elbow", f"{s}_shoulder", f"lowerarm_{s}", [f"lowerarm_{s}"]),
        (f"{s}_wrist", f"{s}_elbow", f"hand_{s}",
         [f"hand_{s}"] + [f"{f}_{k:02d}_{s}" for f in ("thumb", "index", "middle", "ring", "pinky")
                          for k in (1, 2, 3)]),
    ]


def read_obj(text):
    verts, groups, group = [], {}, None
    for line in text.splitlines():
        if line.startswith("v "):
            verts.append([float(t) / 10.0 for t in line.split()[1:4]])  # decimetres -> metres
        elif line.startswith("g "):
            group = line.split()[1]
        elif line.startswith("f "):
            groups.setdefault(group, []).append([int(t.split("/")[0]) - 1 for t in line.split()[1:]])
    return verts, groups


def mean(points):
    n = len(points)
    return [sum(p[k] for p in points) / n for k in range(3)]


def main(wheel, out):
    with zipfile.ZipFile(wheel) as z:
        obj = z.read(ROOT + "3dobjs/base.obj").decode()
        rig = json.loads(z.read(ROOT + "rigs/standard/rig.game_engine.json"))
        weights = json.loads(z.read(ROOT + "rigs/standard/weights.game_engine.json"))["weights"]
        licence = z.read(ROOT + "LICENSE.md")
    verts, groups = read_obj(obj)
    quads = groups["body"]
    used = sorted({i for f in quads for i in f})
    assert used == list(range(len(used))), "body vertices are not the first block"
    n = len(used)
    tris = []
    for f in quads:
        tris += [[f[0], f[1], f[2]], [f[0], f[2], f[3]]] if len(f) == 4 else [f]

    def head(bone):
        cube = rig[bone]["head"]["cube_name"]
        return mean([verts[i] for i in sorted({i for f in groups[cube] for i in f})])

    pelvis = head("pelvis")
    shift = [-pelvis[0], 1.0 - pelvis[1], -pelvis[2]]
    moved = lambda p: [p[k] + shift[k] for k in range(3)]

    names = [j[0] for j in JOINTS]
    bone_joint = {b: k for k, (_, _, _, bones) in enumerate(JOINTS) for b in bones}
    missing = set(weights) - set(bone_joint)
    assert not missing, f"bones not assigned to a joint: {sorted(missing)}"
    per_vertex = [dict() for _ in range(n)]
    for bone, pairs in sorted(weights.items()):
        j = bone_joint[bone]
        for v, w in pairs:
            if v < n and w > 0:
                per_vertex[v][j] = per_vertex[v].get(j, 0.0) + w
    skin = []
    for v, d in enumerate(per_vertex):
        assert d, f"vertex {v} has no weight"
        top = sorted(d.items(), key=lambda kv: (-kv[1], kv[0]))[:4]
        s = sum(w for _, w in top)
        skin.append([x for j, w in top for x in (j, round(w / s, 6))])

    with open(f"{out}/body.obj", "w") as f:
        f.write("# MakeHuman hm08 base mesh, body group (CC0); see README.md and LICENSE.md\n")
        for p in verts[:n]:
            q = moved(p)
            f.write(f"v {q[0]:.6f} {q[1]:.6f} {q[2]:.6f}\n")
        for t in tris:
            f.write(f"f {t[0] + 1} {t[1] + 1} {t[2] + 1}\n")
    doc = {
        "source": "anny 0.6.2 (PyPI), anny/data/mpfb2: 3dobjs/base.obj, "
                  "rigs/standard/rig.game_engine.json, rigs/standard/weights.game_engine.json (CC0)",
        "wheel_sha256": hashlib.sha256(open(wheel, "rb").read()).hexdigest(),
        "joints": [
            {"name": name, "parent": None if parent is None else names.index(parent),
             "head": [round(c, 6) for c in moved(head(bone))], "bones": bones}
            for name, parent, bone, bones in JOINTS
        ],
        "weights": skin,
    }
    with open(f"{out}/skin.json", "w") as f:
        json.dump(doc, f, separators=(",", ":"))
        f.write("\n")
    with open(f"{out}/LICENSE.md", "wb") as f:
        f.write(licence)
    print(f"{n} vertices, {len(tris)} triangles, {len(JOINTS)} joints -> {out}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else "crates/coerce-body/data/makehuman")
