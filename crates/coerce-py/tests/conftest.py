"""Small meshes for the tests: a grid sheet and a closed box (as OBJ too)."""

import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest


def grid(nx=8, ny=7, h=0.05):
    """A flat nx × ny grid sheet of spacing h, alternating diagonals (the Rust bench grid)."""
    x = np.array([[i * h, j * h, 0.0] for j in range(ny) for i in range(nx)])
    f = []
    for j in range(ny - 1):
        for i in range(nx - 1):
            v = j * nx + i
            if (i + j) % 2 == 0:
                f += [[v, v + 1, v + nx + 1], [v, v + nx + 1, v + nx]]
            else:
                f += [[v, v + 1, v + nx], [v + 1, v + nx + 1, v + nx]]
    return x, np.array(f, dtype=np.int64)


def stretched(x, seed, amp=0.3, size=0.35):
    """A smooth random deformation of x (four low-frequency waves of strain amplitude about
    ``amp``, as the Rust benchmarks' `smooth_displacement`): some edges end at their bound."""
    rng = np.random.default_rng(seed)
    out = x.copy()
    for _ in range(4):
        k = np.array([rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-1, 1)])
        d = rng.uniform(-1, 1, 3)
        arg = 2 * np.pi * (x / size) @ k + rng.uniform(0, 2 * np.pi)
        out += amp * size / (2 * np.pi) / 3 * np.outer(np.sin(arg), d)
    return out


@pytest.fixture
def mesh():
    return grid()


def write_obj(path, x, f):
    with open(path, "w") as fh:
        for p in x:
            fh.write(f"v {float(p[0])!r} {float(p[1])!r} {float(p[2])!r}\n")
        for t in f:
            fh.write(f"f {t[0] + 1} {t[1] + 1} {t[2] + 1}\n")


def read_obj_positions(path):
    return np.array([[float(v) for v in line.split()[1:4]] for line in open(path) if line.startswith("v ")])


@pytest.fixture
def coerce_bin():
    """The `coerce` binary: $COERCE_BIN, else a build in the workspace's target/."""
    root = pathlib.Path(__file__).resolve().parents[3]
    candidates = [os.environ.get("COERCE_BIN")] + [str(root / "target" / p / "coerce") for p in ("release", "debug")]
    for c in candidates:
        if c and os.path.exists(c):
            return c
    if shutil.which("cargo"):
        subprocess.run(["cargo", "build", "-q", "-p", "coerce-cli"], cwd=root, check=True)
        return str(root / "target" / "debug" / "coerce")
    pytest.skip("no coerce binary")
