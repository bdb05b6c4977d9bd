"""coerce-cloth against cvxpylayers on the inextensibility projection (Eq. 1), in one run:
forward and backward time, and each gradient's error against central differences.

    cargo run --release -p coerce-cli -- garment --preset coarse --out coarse.obj
    cargo run --release -p coerce-cli -- garment --preset paper --out paper.obj
    pip install cvxpylayers
    python crates/coerce-py/examples/bench_cvxpylayers.py coarse.obj paper.obj

For each mesh (its OBJ positions are the rest state, density 0.15 kg/m²) the prediction is a
smooth random stretch (strain amplitude 0.25). cvxpylayers gets the same problem in the same
scaled units our solver uses internally (lengths by the mean edge bound, masses by their
mean), one vectorized second-order-cone constraint over the edges, through diffcp, with
Clarabel or SCS solving the forward pass and diffcp's default derivative (LSQR). The central
differences (h = 1e-6 of the mean edge bound, along a random direction) are of our forward
pass, which matches Clarabel's optimum to its accuracy. Also: our per-call overhead from
Python (the numpy call's wall time minus the Rust solve's own time, and the torch module's
over the numpy call).
"""

import argparse
import statistics
import time

import numpy as np

import coerce_cloth as cc


def smooth_stretch(x, seed, amp=0.25, size=0.55):
    rng = np.random.default_rng(seed)
    out = x.copy()
    for _ in range(4):
        k = np.array([rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-1, 1)])
        d = rng.uniform(-1, 1, 3)
        arg = 2 * np.pi * (x / size) @ k + rng.uniform(0, 2 * np.pi)
        out += amp * size / (2 * np.pi) / 3 * np.outer(np.sin(arg), d)
    return out


def timed(f, repeat=3):
    times, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


def ours(rest, faces, r_hat, g, v, h):
    layer = cc.InextensibilityLayer(rest, faces, density=0.15)
    fwd, res = timed(lambda: layer.forward(r_hat))
    bwd, grad = timed(lambda: res.vjp(g))
    loss = lambda y: float(np.sum(g * layer(y)))
    fd = (loss(r_hat + h * v) - loss(r_hat - h * v)) / (2 * h)
    err = abs(np.sum(grad * v) - fd) / abs(fd)
    # overhead: the Python call against the Rust solve's own time
    walls, inner = [], []
    for _ in range(5):
        t = time.perf_counter()
        r = layer.forward(r_hat)
        walls.append(time.perf_counter() - t)
        inner.append(r.stats["forward_seconds"])
    overhead = statistics.median(w - i for w, i in zip(walls, inner))
    masses = cc.QuasistaticLayer(rest, faces, density=0.15).masses
    objective = 0.5 * float(np.sum(masses[:, None] * (res.r_star - r_hat) ** 2))
    return layer, res, dict(forward=fwd, backward=bwd, grad_error=err, fd=fd, overhead=overhead,
                            objective=objective, iterations=res.stats["iterations"])


def torch_overhead(rest, faces, r_hat, repeat=15):
    """The torch module's forward + backward against the numpy forward + vjp, interleaved
    (the forward's run-to-run spread on a busy machine is larger than the difference)."""
    import torch

    proj = cc.InextensibleProjection(rest, faces, density=0.15)
    layer = cc.InextensibilityLayer(rest, faces, density=0.15)
    t = torch.tensor(r_hat, requires_grad=True)
    ones = np.ones_like(r_hat)
    numpy_times, torch_times = [], []
    for _ in range(repeat):
        s = time.perf_counter()
        layer.forward(r_hat).vjp(ones)
        numpy_times.append(time.perf_counter() - s)
        t.grad = None
        s = time.perf_counter()
        proj(t).sum().backward()
        torch_times.append(time.perf_counter() - s)
    return statistics.median(torch_times), statistics.median(numpy_times)


def theirs(rest, faces, r_hat, g, v, h, layer, solve_method):
    import cvxpy as cp
    import torch
    from cvxpylayers.torch import CvxpyLayer
    from scipy import sparse

    n = len(rest)
    masses = cc.QuasistaticLayer(rest, faces, density=0.15).masses
    e = layer.edges
    bounds = layer.edge_bounds
    ell, kbar = bounds.mean(), masses.mean()
    c = r_hat.mean(axis=0)
    k = masses / kbar
    m = len(e)
    D = sparse.csr_matrix((np.r_[np.ones(m), -np.ones(m)], (np.r_[np.arange(m), np.arange(m)], np.r_[e[:, 0], e[:, 1]])), shape=(m, n))
    r = cp.Variable((n, 3))
    p = cp.Parameter((n, 3))
    objective = 0.5 * cp.sum(cp.multiply(k[:, None], cp.square(r - p)))
    problem = cp.Problem(cp.Minimize(objective), [cp.norm(D @ r, 2, axis=1) <= bounds / ell])
    t = time.perf_counter()
    lay = CvxpyLayer(problem, parameters=[p], variables=[r])
    setup = time.perf_counter() - t
    args = {"solve_method": solve_method}
    scale = lambda y: torch.tensor((y - c) / ell, requires_grad=True)
    def solve(y):
        (x,) = lay(y, solver_args=args)
        return x
    fwd, (x, pt) = timed(lambda: (lambda pt: (solve(pt), pt))(scale(r_hat)))
    gt = torch.tensor(g * ell)  # dE/dx_scaled = dE/dr · ℓ
    def backward():
        pt.grad = None
        x.backward(gt, retain_graph=True)
        return pt.grad.numpy() / ell  # dE/dr̂ = dE/dp / ℓ
    bwd, grad = timed(backward)
    err = abs(np.sum(grad * v) - fd_of(layer, g, r_hat, v, h)) / abs(fd_of(layer, g, r_hat, v, h))
    r_star = x.detach().numpy() * ell + c
    objective = 0.5 * float(np.sum(masses[:, None] * (r_star - r_hat) ** 2))
    viol = float(np.max(np.linalg.norm(r_star[e[:, 0]] - r_star[e[:, 1]], axis=1) / bounds - 1))
    return dict(setup=setup, forward=fwd, backward=bwd, grad_error=err, objective=objective, violation=viol)


def fd_of(layer, g, r_hat, v, h):
    loss = lambda y: float(np.sum(g * layer(y)))
    return (loss(r_hat + h * v) - loss(r_hat - h * v)) / (2 * h)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("meshes", nargs="+", help="OBJ rest meshes")
    ap.add_argument("--solvers", default="Clarabel,SCS",
                    help="cvxpylayers' forward solvers (comma-separated; empty: ours and the overheads only)")
    a = ap.parse_args()
    print("| mesh | vertices | edges | solver | forward ms | backward ms | gradient error vs central differences | objective − ours (relative) | max violation |")
    print("|---|---|---|---|---|---|---|---|---|")
    for path in a.meshes:
        rest, faces = cc.read_obj(path)
        r_hat = smooth_stretch(rest, 7)
        rng = np.random.default_rng(3)
        g, v = rng.standard_normal(rest.shape), rng.standard_normal(rest.shape)
        layer, res, o = ours(rest, faces, r_hat, g, v, 1e-6 * 0.02)
        name = path.rsplit("/", 1)[-1]
        ne = len(layer.edges)
        print(f"| {name} | {len(rest)} | {ne} | coerce-cloth | {o['forward']*1e3:.1f} | {o['backward']*1e3:.2f} | {o['grad_error']:.1e} | 0 | {res.stats['max_violation']:.1e} |", flush=True)
        for solver in filter(None, a.solvers.split(",")):
            try:
                t = theirs(rest, faces, r_hat, g, v, 1e-6 * 0.02, layer, solver)
            except Exception as e:  # a failure is a result of the benchmark
                print(f"| {name} | {len(rest)} | {ne} | cvxpylayers ({solver}) | failed: {type(e).__name__}: {str(e)[:80]} | | | | |", flush=True)
                continue
            rel = (t["objective"] - o["objective"]) / o["objective"]
            print(f"| {name} | {len(rest)} | {ne} | cvxpylayers ({solver}; setup {t['setup']:.1f} s) | {t['forward']*1e3:.0f} | {t['backward']*1e3:.0f} | {t['grad_error']:.1e} | {rel:.1e} | {t['violation']:.1e} |", flush=True)
        over = o["overhead"]
        torch_time, numpy_time = torch_overhead(rest, faces, r_hat)
        print(f"\n{name}: per-call overhead from Python {over*1e3:.3f} ms over the Rust solve ({o['forward']*1e3:.1f} ms); "
              f"the torch module's forward + backward {torch_time*1e3:.2f} ms against the numpy forward + vjp's "
              f"{numpy_time*1e3:.2f} ms (interleaved, medians of 15)\n", flush=True)


if __name__ == "__main__":
    main()
