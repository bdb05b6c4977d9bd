"""The numpy level: shapes, batches, exact derivatives against central differences, the CLI's
files, and bad input."""

import subprocess

import numpy as np
import pytest

import coerce_cloth as cc
from conftest import grid, read_obj_positions, stretched, write_obj


def central_difference(f, x, v, h=1e-6):
    return (f(x + h * v) - f(x - h * v)) / (2 * h)


def test_inextensible_projection_is_feasible_and_batches_equal_single_calls(mesh):
    x, f = mesh
    layer = cc.InextensibilityLayer(x, f, density=0.15)
    r_hats = np.stack([stretched(x, s) for s in range(3)])
    res = layer.forward(r_hats)
    assert res.r_star.shape == r_hats.shape and len(res.stats) == 3
    for k in range(3):
        r_star, stats = layer.forward(r_hats[k])
        assert np.array_equal(r_star, res.r_star[k])
        assert stats["status"] == "polished" and stats["max_violation"] <= 1e-9
        assert stats["active_constraints"] > 0
    # lengths within the bounds
    e = layer.edges
    lengths = np.linalg.norm(res.r_star[:, e[:, 0]] - res.r_star[:, e[:, 1]], axis=-1)
    assert np.all(lengths <= layer.edge_bounds * (1 + 1e-9))


def test_the_solver_paths_give_the_same_projection(mesh):
    # the active-set Newton method first (default), or the interior point from the start
    x, f = mesh
    r = stretched(x, 2)
    a, sa = cc.InextensibilityLayer(x, f, density=0.15).forward(r)
    b, sb = cc.InextensibilityLayer(x, f, density=0.15, active_set=False).forward(r)
    assert sb["active_set_iterations"] == 0 and sb["iterations"] > 0
    assert np.max(np.abs(a - b)) <= 1e-10 * np.max(np.abs(r))


def test_float32_input_gives_the_float64_solve(mesh):
    x, f = mesh
    layer = cc.InextensibilityLayer(x, f)
    r = stretched(x, 1).astype(np.float32)
    assert np.array_equal(layer(r), layer(r.astype(np.float64)))


def test_inextensible_vjp_and_jvp_match_central_differences(mesh):
    x, f = mesh
    layer = cc.InextensibilityLayer(x, f, density=0.15)
    r = stretched(x, 2)
    rng = np.random.default_rng(5)
    v, w = rng.standard_normal(r.shape), rng.standard_normal(r.shape)
    res = layer.forward(r)
    fd = central_difference(lambda y: layer(y), r, v)
    jvp = res.jvp(v)
    rel = np.abs(jvp - fd).max() / np.abs(fd).max()
    print(f"JVP against central differences: relative error {rel:.2e}")
    assert rel < 1e-5
    # <w, J v> = <Jᵀ w, v>
    lhs, rhs = np.sum(w * jvp), np.sum(res.vjp(w) * v)
    print(f"VJP/JVP adjointness: {abs(lhs - rhs) / abs(lhs):.2e}")
    assert abs(lhs - rhs) <= 1e-9 * abs(lhs)


def test_quasistatic_adjoints_match_central_differences(mesh):
    x, f = mesh
    layer = cc.QuasistaticLayer(x, f, density=0.15, tolerance=1e-13)
    r = stretched(x, 3, amp=0.1)
    mu = 0.1
    rng = np.random.default_rng(7)
    g, v = rng.standard_normal(r.shape), rng.standard_normal(r.shape)
    loss = lambda y, m: np.sum(g * layer(y, m))
    g_r, g_mu, g_mu_i = layer.forward(r, mu).vjp(g)
    fd_r = central_difference(lambda y: loss(y, mu), r, v)
    rel_r = abs(np.sum(g_r * v) - fd_r) / abs(fd_r)
    fd_mu = (loss(r, mu + 1e-7) - loss(r, mu - 1e-7)) / 2e-7
    rel_mu = abs(g_mu - fd_mu) / abs(fd_mu)
    mu_i = np.full(len(x), mu) * (1 + 0.3 * np.sin(np.arange(len(x))))
    _, _, gi = layer.forward(r, mu_i).vjp(g)
    dm = rng.standard_normal(len(x)) * mu_i
    fd_i = central_difference(lambda m: loss(r, m), mu_i, dm, h=1e-7)
    rel_i = abs(np.sum(gi * dm) - fd_i) / abs(fd_i)
    print(f"relative errors: r_hat {rel_r:.2e}, mu {rel_mu:.2e}, mu_i {rel_i:.2e}")
    assert max(rel_r, rel_mu, rel_i) < 1e-5
    # for a global mu, dE/dmu is the sum of the per-vertex terms
    assert np.isclose(g_mu, g_mu_i.sum(), rtol=1e-12)


def test_warm_starts_by_example_id_reach_the_same_equilibrium(mesh):
    x, f = mesh
    layer = cc.QuasistaticLayer(x, f, density=0.15, tolerance=1e-12)
    r = np.stack([stretched(x, s, amp=0.1) for s in range(2)])
    cold = layer.forward(r, 0.1, ids=[10, 11])
    assert layer.warm_starts == 2
    nearby = r + 1e-4 * np.random.default_rng(0).standard_normal(r.shape)
    warm = layer.forward(nearby, 0.1, ids=[10, 11])
    fresh = layer.forward(nearby, 0.1)
    assert np.abs(warm.r_star - fresh.r_star).max() < 1e-7
    its = lambda res: [s["newton_iterations"] for s in res.stats]
    print("Newton iterations cold", its(cold), "warm", its(warm), "fresh", its(fresh))
    assert sum(its(warm)) < sum(its(fresh))


def test_the_incomplete_cholesky_preconditioners_reach_the_block_jacobi_equilibrium_in_fewer_cg_iterations(mesh):
    x, f = mesh
    r = stretched(x, 5, amp=0.1)
    g = np.random.default_rng(3).standard_normal(r.shape)
    out = {}
    for pc in ["jacobi", "ic0", "ic1", "ic2"]:
        layer = cc.QuasistaticLayer(x, f, density=0.15, tolerance=1e-12, solver="pcg", preconditioner=pc)
        res = layer.forward(r, 0.1)
        out[pc] = (res.r_star, res.stats["cg_iterations"], res.vjp(g)[0])
    for pc in ["ic0", "ic1", "ic2"]:
        dr = np.abs(out[pc][0] - out["jacobi"][0]).max()
        dg = np.abs(out[pc][2] - out["jacobi"][2]).max() / np.abs(out["jacobi"][2]).max()
        print(f"CG iterations jacobi {out['jacobi'][1]}, {pc} {out[pc][1]}; |dr*| {dr:.1e}, gradient {dg:.1e}")
        assert dr < 1e-8 and dg < 1e-6
        assert out[pc][1] < out["jacobi"][1]


def test_results_equal_the_cli_files(tmp_path, mesh, coerce_bin):
    x, f = mesh
    rest, pred, target = tmp_path / "rest.obj", tmp_path / "pred.obj", tmp_path / "target.obj"
    write_obj(rest, x, f)
    r = stretched(x, 4)
    write_obj(pred, r, f)
    write_obj(target, x + 0.01, f)
    t = read_obj_positions(target)
    for kind, layer, extra in [
        ("inextensible", cc.InextensibilityLayer.from_obj(rest, density=0.2, eps=0.1), []),
        ("quasistatic", cc.QuasistaticLayer.from_obj(rest, density=0.2, tolerance=1e-12), ["--mu", "0.3"]),
    ]:
        out, grad = tmp_path / f"{kind}.obj", tmp_path / f"{kind}.txt"
        cmd = [coerce_bin, "project", kind, "--rest", rest, "--input", pred, "--out", out,
               "--density", "0.2", "--target", target, "--grad-out", grad] + extra
        subprocess.run([str(c) for c in cmd], check=True, capture_output=True)
        res = layer.forward(read_obj_positions(pred)) if kind == "inextensible" else layer.forward(read_obj_positions(pred), 0.3)
        r_star = read_obj_positions(out)
        g_cli = np.loadtxt(grad)
        g = res.vjp(res.r_star - t)
        g = g if kind == "inextensible" else g[0]
        print(f"{kind}: |r* − CLI| {np.abs(res.r_star - r_star).max():.1e}, |grad − CLI| {np.abs(g - g_cli).max():.1e}")
        assert np.array_equal(res.r_star, r_star)
        assert np.allclose(g, g_cli, rtol=0, atol=1e-15 * max(1.0, np.abs(g_cli).max()))


def test_bad_input_raises_value_errors_and_failed_solves_solver_errors(mesh):
    x, f = mesh
    layer = cc.InextensibilityLayer(x, f)
    with pytest.raises(ValueError, match="shape"):
        layer.forward(np.zeros((len(x) + 1, 3)))
    bad = stretched(x, 0)
    bad[3, 1] = np.inf
    with pytest.raises(ValueError, match="non-finite"):
        layer.forward(bad)
    with pytest.raises(ValueError, match="out of range"):
        cc.InextensibilityLayer(x, np.array([[0, 1, len(x)]]))
    with pytest.raises(ValueError, match="integers"):
        cc.InextensibilityLayer(x, f.astype(float))
    with pytest.raises(ValueError, match="eps"):
        cc.InextensibilityLayer(x, f, eps=-0.1)
    with pytest.raises(ValueError, match="solver"):
        cc.QuasistaticLayer(x, f, solver="lu")
    with pytest.raises(ValueError, match="preconditioner"):
        cc.QuasistaticLayer(x, f, preconditioner="ilu")
    q = cc.QuasistaticLayer(x, f)
    with pytest.raises(ValueError, match="mu"):
        q.forward(x, np.ones(3))
    with pytest.raises(ValueError):
        q.forward(x, -1.0)
    short = cc.InextensibilityLayer(x, f, max_iterations=1, active_set=False)
    with pytest.raises(cc.SolverError) as e:
        short.forward(np.stack([x, stretched(x, 1)]))
    assert e.value.status == "iteration_limit" and e.value.example == 1 and e.value.iterations == 1
