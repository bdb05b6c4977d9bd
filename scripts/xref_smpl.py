#!/usr/bin/env python3
"""Checks `coerce body --model smpl` against a separate numpy implementation of SMPL's posing.

    python3 scripts/xref_smpl.py [--seed S] [--bin target/release/coerce]   # needs numpy

It writes a random SMPL-shaped model (24 joints with SMPL's kintree, 300 vertices, sparse
weights stored in Fortran order, a sparse regressor, pose correctives and shape blend shapes,
uint32 kintree with 2^32 - 1 as the root's parent, savez_compressed), poses it with random
axis-angle rotations through the CLI and here (Rodrigues, v_p = v + P vec(R - I), G chain,
A = G [I | -J]), and prints the largest difference; the rest pose must be v_template exactly.
"""
import argparse
import os
import subprocess
import tempfile

import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("--seed", type=int, default=0)
ap.add_argument("--bin", default="target/release/coerce")
a = ap.parse_args()
rng = np.random.default_rng(a.seed)
K, V = 24, 300
parents = np.array([-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21])
v = rng.normal(size=(V, 3))
w = rng.random((V, K))
w[w < 0.7] = 0
w[np.arange(V), rng.integers(0, K, V)] += 0.5
w /= w.sum(1, keepdims=True)
jr = rng.random((K, V))
jr[jr < 0.9] = 0
jr[:, 0] += 1e-3
jr /= jr.sum(1, keepdims=True)
f = rng.integers(0, V, size=(50, 3)).astype(np.uint32)
kt = np.stack([np.where(parents < 0, 4294967295, parents), np.arange(K)]).astype(np.uint32)
posedirs = rng.normal(scale=0.01, size=(V, 3, 9 * (K - 1)))
shapedirs = rng.normal(size=(V, 3, 10))
d = tempfile.mkdtemp()
model = os.path.join(d, "m.npz")
np.savez_compressed(model, v_template=v, f=f, weights=np.asfortranarray(w), J_regressor=jr,
                    kintree_table=kt, posedirs=posedirs, shapedirs=shapedirs)
pose = rng.normal(scale=0.6, size=3 * K)


def rodrigues(r):
    t = np.linalg.norm(r)
    if t < 1e-12:
        return np.eye(3)
    k = r / t
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(t) * kx + (1 - np.cos(t)) * kx @ kx


R = np.stack([rodrigues(pose[3 * i:3 * i + 3]) for i in range(K)])
J = jr @ v
vp = v + posedirs.reshape(V * 3, -1).dot((R[1:] - np.eye(3)).reshape(-1)).reshape(V, 3)
G = np.zeros((K, 4, 4))
for i in range(K):
    A = np.eye(4)
    A[:3, :3] = R[i]
    A[:3, 3] = J[i] if parents[i] < 0 else J[i] - J[parents[i]]
    G[i] = A if parents[i] < 0 else G[parents[i]] @ A
for i in range(K):
    G[i, :3, 3] -= G[i, :3, :3] @ J[i]
T = np.einsum("vk,kab->vab", w, G)
want = np.einsum("vab,vb->va", T[:, :3, :3], vp) + T[:, :3, 3]


def run(extra, out):
    subprocess.run([a.bin, "body", "--model", "smpl", "--smpl-model", model] + extra + ["--out", out],
                   check=True, capture_output=True)
    lines = open(out).read().splitlines()
    x = np.array([[float(t) for t in l.split()[1:4]] for l in lines if l.startswith("v ")])
    fo = np.array([[int(t) - 1 for t in l.split()[1:4]] for l in lines if l.startswith("f ")])
    return x, fo


got, faces = run(["--pose", ",".join(repr(float(x)) for x in pose)], os.path.join(d, "posed.obj"))
rest, _ = run([], os.path.join(d, "rest.obj"))
print(f"seed {a.seed}: max |coerce - numpy| = {np.abs(got - want).max():.2e} "
      f"(coordinates up to {np.abs(want).max():.2f}); faces equal: {(faces == f).all()}; "
      f"rest pose == v_template exactly: {(rest == v).all()}")
