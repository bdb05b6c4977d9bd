#!/usr/bin/env python3
"""Independent cross-check of the `coerce project inextensible|quasistatic` contracts.

Builds a small random mesh (a 6 x 5 grid with a non-flat rest state and random diagonals),
a stretched and noisy prediction and a target, runs the CLI, and checks it against a separate
numpy implementation of the issue texts (nothing here is shared with the Rust code):

- quasistatic: each energy term of STATS.json against E = sum 1/2 k_L (l - l0)^2 + sum 1/2 k_B
  (l - l0)^2 + sum 1/2 k_A |(1-u) a + u b - (1-v) c - v d|^2 + sum 1/2 mu m_i |r_i - rhat_i|^2,
  with (u, v) from a clamped segment-segment closest-point routine and m_i = density * 1/3 of
  the adjacent rest areas; the force at r* by central differences of that energy; GRAD.txt and
  `dE_dmu` against central differences of the CLI itself;
- inextensible: the constraints and the objective, the KKT conditions at r* (least-squares
  multipliers of the edges at their bound: stationarity residual and their sign), GRAD.txt
  against central differences of the CLI.

Usage: python3 scripts/xref_contract.py [--seed S] [--coerce target/release/coerce]
        [--density D] [--eps E] [--workdir DIR]
Needs numpy. Exits with 1 when a check fails.
"""
import argparse, json, os, subprocess, sys, tempfile
import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("--seed", type=int, default=0)
ap.add_argument("--coerce", default="target/release/coerce")
ap.add_argument("--density", type=float, default=1.0)
ap.add_argument("--eps", type=float, default=0.1)
ap.add_argument("--workdir", default=None)
args = ap.parse_args()
C = args.coerce
rng = np.random.default_rng(args.seed)
D = args.workdir or tempfile.mkdtemp(prefix="coerce_xref_")
os.makedirs(D, exist_ok=True)
failures = []
def check(name, value, bound):
    ok = value <= bound
    print("%-58s %.2e (bound %.0e) %s" % (name, value, bound, "ok" if ok else "FAILED"))
    if not ok:
        failures.append(name)
def write_obj(p, x, f):
    with open(p, "w") as o:
        for v in x: o.write("v %.17g %.17g %.17g\n" % tuple(v))
        for t in f: o.write("f %d %d %d\n" % tuple(t + 1))
def read_obj(p):
    return np.array([[float(t) for t in l.split()[1:4]] for l in open(p) if l.startswith("v ")])
# a 6x5 grid, non-flat rest (a bump), randomly triangulated diagonals
nx, ny, h = 6, 5, 0.1
X = np.array([[i*h, j*h, 0.03*np.sin(i)*np.cos(j)] for j in range(ny) for i in range(nx)])
F = []
for j in range(ny-1):
    for i in range(nx-1):
        a, b, c, d = j*nx+i, j*nx+i+1, (j+1)*nx+i+1, (j+1)*nx+i
        if rng.random() < 0.5: F += [[a, b, c], [a, c, d]]
        else: F += [[a, b, d], [b, c, d]]
F = np.array(F)
n = len(X)
P = X * np.array([1.25, 1.1, 1.0]) + 0.02 * rng.standard_normal(X.shape)   # stretched and noisy
T = X + 0.01 * rng.standard_normal(X.shape)
write_obj(f"{D}/rest.obj", X, F); write_obj(f"{D}/pred.obj", P, F); write_obj(f"{D}/target.obj", T, F)
# topology
edges = {}
for fi, t in enumerate(F):
    for k in range(3):
        i, j = t[k], t[(k+1) % 3]
        edges.setdefault((min(i, j), max(i, j)), []).append((fi, t[(k+2) % 3]))
E = np.array(list(edges.keys()))
hinges = [(e, fs[0][1], fs[1][1]) for e, fs in edges.items() if len(fs) == 2]
area = 0.5*np.linalg.norm(np.cross(X[F[:,1]]-X[F[:,0]], X[F[:,2]]-X[F[:,0]]), axis=1)
density = args.density
m = np.zeros(n)
for t, A in zip(F, area): m[t] += density*A/3
L0 = np.linalg.norm(X[E[:,0]]-X[E[:,1]], axis=1)
def closest(a, b, c, d):
    # closest points of segments ab and cd (clamped), Ericson's algorithm
    d1, d2, r = b-a, d-c, a-c
    A, E_, f = d1@d1, d2@d2, d2@r
    cc, bb = d1@r, d1@d2
    den = A*E_ - bb*bb
    s = np.clip((bb*f - cc*E_)/den, 0, 1) if den > 1e-300 else 0.0
    t = (bb*s + f)/E_
    if t < 0: t, s = 0.0, np.clip(-cc/A, 0, 1)
    elif t > 1: t, s = 1.0, np.clip((bb-cc)/A, 0, 1)
    return s, t
H = []
for (a, b), c, d in hinges:
    u, v = closest(X[a], X[b], X[c], X[d])
    H.append((a, b, c, d, u, v, np.linalg.norm(X[c]-X[d])))
kL, kB, kA, mu = 3.0, 0.02, 0.5, 0.1
def energy_terms(x, rh):
    l = np.linalg.norm(x[E[:,0]]-x[E[:,1]], axis=1)
    es = 0.5*kL*(l-L0)**2
    st, co = es[l > L0].sum(), es[l <= L0].sum()
    be = sum(0.5*kB*(np.linalg.norm(x[c]-x[d])-lb)**2 for a, b, c, d, u, v, lb in H)
    ax = sum(0.5*kA*np.sum(((1-u)*x[a]+u*x[b]-(1-v)*x[c]-v*x[d])**2) for a, b, c, d, u, v, lb in H)
    zl = 0.5*mu*np.sum(m[:,None]*(x-rh)**2)
    return dict(stretching=st, compression=co, bending=be, axial=ax, zero_length=zl)
def energy(x, rh): return sum(energy_terms(x, rh).values())
def grad_fd(fun, x, hh=1e-6):
    g = np.zeros_like(x)
    for i in range(x.shape[0]):
        for a in range(3):
            xp, xm = x.copy(), x.copy(); xp[i,a] += hh; xm[i,a] -= hh
            g[i,a] = (fun(xp)-fun(xm))/(2*hh)
    return g
def run(kind, pred, extra=[], mu_=None):
    write_obj(f"{D}/p.obj", pred, F)
    cmd = [C, "project", kind, "--rest", f"{D}/rest.obj", "--input", f"{D}/p.obj", "--out", f"{D}/o.obj", "--stats-json", f"{D}/s.json"] + extra
    if kind == "quasistatic": cmd += ["--mu", repr(mu if mu_ is None else mu_), "--k-edge", str(kL), "--k-bend", str(kB), "--k-axial", str(kA)]
    cmd += ["--density", str(density)]
    if kind == "inextensible": cmd += ["--eps", str(eps)]
    subprocess.run(cmd, check=True, capture_output=True)
    return read_obj(f"{D}/o.obj"), json.load(open(f"{D}/s.json"))
# --- quasistatic
xo, st = run("quasistatic", P, ["--target", f"{D}/target.obj", "--grad-out", f"{D}/g.txt"])
mine = energy_terms(xo, P)
check("quasistatic: energy terms, relative difference", max(abs(st[k]-mine[k])/max(abs(mine[k]), 1e-30) for k in mine), 1e-10)
dE_dmu = st["dE_dmu"]
g = grad_fd(lambda x: energy(x, P), xo, 1e-7)
check("quasistatic: |force| at r* / |zero-length force|", np.abs(g).max()/np.abs(mu*m[:,None]*(xo-P)).max(), 1e-6)
G = np.loadtxt(f"{D}/g.txt")
loss = lambda xo: 0.5*np.sum((xo-T)**2)
hh = 1e-6; fd = np.zeros_like(P)
for i in range(n):
    for a in range(3):
        pp, pm = P.copy(), P.copy(); pp[i,a] += hh; pm[i,a] -= hh
        fd[i,a] = (loss(run("quasistatic", pp)[0]) - loss(run("quasistatic", pm)[0]))/(2*hh)
check("quasistatic: GRAD.txt against central differences", np.abs(G-fd).max()/np.abs(fd).max(), 1e-6)
hm = 1e-3*mu   # (dE/dmu is small: smaller steps drown in the solves' round-off)
fdm = (loss(run("quasistatic", P, mu_=mu+hm)[0]) - loss(run("quasistatic", P, mu_=mu-hm)[0]))/(2*hm)
check("quasistatic: dE_dmu against central differences", abs(dE_dmu-fdm)/abs(fdm), 1e-6)
# --- inextensible
eps = args.eps
xo, st = run("inextensible", P, ["--target", f"{D}/target.obj", "--grad-out", f"{D}/g.txt"])
l = np.linalg.norm(xo[E[:,0]]-xo[E[:,1]], axis=1)
viol = (l/((1+eps)*L0)-1).max()
check("inextensible: max violation (relative)", max(viol, 0.0), 1e-9)
check("inextensible: stats max_violation against numpy's", abs(viol-st["max_violation"]), 1e-12)
obj = 0.5*np.sum(m[:,None]*(xo-P)**2)
check("inextensible: objective against numpy's, relative", abs(obj-st["objective"])/obj, 1e-10)
act = np.where(l > (1+eps)*L0*(1-1e-9))[0]
J = np.zeros((len(act), 3*n))
for r, e in enumerate(act):
    i, j = E[e]; dvec = (xo[i]-xo[j])/l[e]
    J[r, 3*i:3*i+3] = dvec; J[r, 3*j:3*j+3] = -dvec
gr = (m[:,None]*(xo-P)).ravel()
lam, *_ = np.linalg.lstsq(J.T, -gr, rcond=None)
print("inextensible: %d edges at their bound, smallest multiplier %.3e" % (len(act), lam.min()))
check("inextensible: KKT stationarity residual (relative)", np.abs(J.T@lam+gr).max()/np.abs(gr).max(), 1e-9)
check("inextensible: multipliers >= 0 (-min / max)", max(-lam.min(), 0.0)/lam.max(), 1e-9)
G = np.loadtxt(f"{D}/g.txt")
fd = np.zeros_like(P)
for i in range(n):
    for a in range(3):
        pp, pm = P.copy(), P.copy(); pp[i,a] += hh; pm[i,a] -= hh
        fd[i,a] = (loss(run("inextensible", pp)[0]) - loss(run("inextensible", pm)[0]))/(2*hh)
check("inextensible: GRAD.txt against central differences", np.abs(G-fd).max()/np.abs(fd).max(), 1e-6)
print("all checks passed" if not failures else "FAILED: " + ", ".join(failures))
sys.exit(1 if failures else 0)
