"""The torch level: gradcheck in float64 for both layers (r̂, global mu, per-vertex mu_i),
batches, dtypes and devices."""

import numpy as np
import pytest

torch = pytest.importorskip("torch")

import coerce_cloth as cc
from conftest import grid, stretched


@pytest.fixture
def small():
    return grid(5, 4, 0.05)


def test_inextensible_projection_passes_gradcheck(small):
    x, f = small
    proj = cc.InextensibleProjection(x, f, eps=0.1, density=0.15)
    r = torch.tensor(stretched(x, 1), dtype=torch.float64, requires_grad=True)
    assert torch.autograd.gradcheck(proj, (r,), eps=1e-6, atol=1e-6, rtol=1e-4)
    assert proj.last_stats["status"] == "polished" and proj.last_stats["active_constraints"] > 0


def test_quasistatic_solve_passes_gradcheck_for_r_hat_mu_and_mu_i(small):
    x, f = small
    qs = cc.QuasistaticSolve(x, f, density=0.15, tolerance=1e-13)
    r = torch.tensor(stretched(x, 2, amp=0.1), dtype=torch.float64, requires_grad=True)
    mu = torch.tensor(0.2, dtype=torch.float64, requires_grad=True)
    assert torch.autograd.gradcheck(qs, (r, mu), eps=1e-6, atol=1e-6, rtol=1e-4)
    mu_i = torch.tensor(0.2 + 0.1 * np.sin(np.arange(len(x))), dtype=torch.float64, requires_grad=True)
    assert torch.autograd.gradcheck(lambda m: qs(r.detach(), m), (mu_i,), eps=1e-7, atol=1e-6, rtol=1e-4)


def test_a_batch_equals_the_single_calls_and_mu_gradients_sum_over_it(small):
    x, f = small
    qs = cc.QuasistaticSolve(x, f, density=0.15, tolerance=1e-12)
    r = torch.tensor(np.stack([stretched(x, s, amp=0.1) for s in range(3)]), requires_grad=True)
    mu = torch.tensor(0.3, dtype=torch.float64, requires_grad=True)
    out = qs(r, mu)
    out.square().sum().backward()
    g_batch = mu.grad.clone()
    total = 0.0
    for k in range(3):
        mu.grad = None
        rk = r.detach()[k].clone().requires_grad_()
        ok = qs(rk, mu)
        assert torch.equal(ok, out[k])
        ok.square().sum().backward()
        total += mu.grad.item()
    assert abs(g_batch.item() - total) <= 1e-10 * abs(total)


@pytest.mark.parametrize("dtype", [torch.float32, torch.float64])
def test_results_come_back_in_the_input_dtype(small, dtype):
    x, f = small
    proj = cc.InextensibleProjection(x, f)
    r = torch.tensor(stretched(x, 3), dtype=dtype, requires_grad=True)
    out = proj(r)
    assert out.dtype == dtype and out.device == r.device
    out.sum().backward()
    assert r.grad.dtype == dtype and torch.isfinite(r.grad).all()
    qs = cc.QuasistaticSolve(x, f)
    out = qs(r.detach(), 0.1)
    assert out.dtype == dtype


def test_errors_reach_python_as_exceptions(small):
    x, f = small
    proj = cc.InextensibleProjection(x, f)
    with pytest.raises(ValueError):
        proj(torch.zeros(len(x) + 2, 3))
    qs = cc.QuasistaticSolve(x, f)
    with pytest.raises(ValueError):
        qs(torch.tensor(x), torch.ones(2, 2))
