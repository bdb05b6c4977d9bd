"""The PyTorch level: both physics layers as ``torch.autograd.Function`` s wrapped in
``torch.nn.Module`` s.

- ``InextensibleProjection(rest, faces, eps=0.1, ...)(r_hat)`` → r*;
- ``QuasistaticSolve(rest, faces, k_edge=..., ...)(r_hat, mu)`` → r*, with ``mu`` a float, a
  0-d tensor or an (n,) tensor; gradients flow to ``r_hat`` and to a ``mu`` tensor that
  requires them.

Inputs are (n, 3) or (B, n, 3), any float dtype, on any device: the solve runs in float64 on
the CPU (a batch in parallel, the GIL released) and the result comes back in the input's
dtype and on its device. The backward pass is exact: the derivative on the active set for
the projection (Eq. 7–11), the adjoint with the Hessian at r* for the quasistatic solve
(Eq. 12–16).
"""

from __future__ import annotations

from typing import Any, Optional, Sequence, Union

import numpy as np
import torch

from ._layers import InextensibilityLayer, QuasistaticLayer


def _to_numpy(t: torch.Tensor) -> np.ndarray:
    return np.ascontiguousarray(t.detach().to("cpu", torch.float64).numpy())


def _like(a: Any, like: torch.Tensor) -> torch.Tensor:
    return torch.from_numpy(np.ascontiguousarray(a)).to(dtype=like.dtype, device=like.device)


class _InextensibleFunction(torch.autograd.Function):
    @staticmethod
    def forward(ctx, r_hat: torch.Tensor, layer: InextensibilityLayer, owner):
        res = layer.forward(_to_numpy(r_hat))
        ctx.res = res
        owner.last_stats = res.stats
        return _like(res.r_star, r_hat)

    @staticmethod
    def backward(ctx, g: torch.Tensor):
        return _like(ctx.res.vjp(_to_numpy(g)), g), None, None


class InextensibleProjection(torch.nn.Module):
    """The inextensibility projection of a mesh (Eq. 1) as a module: no edge of the output
    longer than ``(1 + eps)`` its rest length, the vertices moved as little as possible
    (mass-weighted).

    ``rest`` (n, 3) and ``faces`` (f, 3) define the mesh (rest lengths and lumped masses with
    ``density``); the keywords are those of :class:`coerce_cloth.InextensibilityLayer`. After
    each call, ``last_stats`` holds the solver's figures.
    """

    def __init__(
        self,
        rest: Any,
        faces: Any,
        eps: float = 0.1,
        density: float = 1.0,
        tolerance: float = 1e-8,
        working_set: bool = True,
        active_set: bool = True,
        max_iterations: int = 80,
    ):
        super().__init__()
        self.layer = InextensibilityLayer(
            rest,
            faces,
            eps=eps,
            density=density,
            tolerance=tolerance,
            working_set=working_set,
            active_set=active_set,
            max_iterations=max_iterations,
        )
        self.last_stats = None

    def forward(self, r_hat: torch.Tensor) -> torch.Tensor:
        """r* of ``r_hat`` ((n, 3) or (B, n, 3))."""
        return _InextensibleFunction.apply(r_hat, self.layer, self)


class _QuasistaticFunction(torch.autograd.Function):
    @staticmethod
    def forward(ctx, r_hat, mu, layer: QuasistaticLayer, ids, owner):
        m = float(mu) if mu.dim() == 0 else _to_numpy(mu)
        res = layer.forward(_to_numpy(r_hat), m, ids=ids)
        ctx.res, ctx.batched = res, r_hat.dim() == 3
        ctx.save_for_backward(mu)
        owner.last_stats = res.stats
        return _like(res.r_star, r_hat)

    @staticmethod
    def backward(ctx, g):
        (mu,) = ctx.saved_tensors
        g_r, g_mu, g_mu_i = ctx.res.vjp(_to_numpy(g))
        grad_mu = None
        if ctx.needs_input_grad[1]:
            if mu.dim() == 0:
                total = float(np.sum(g_mu))
                grad_mu = torch.tensor(total, dtype=mu.dtype, device=mu.device)
            else:
                per_vertex = np.sum(g_mu_i, axis=0) if ctx.batched else g_mu_i
                grad_mu = _like(per_vertex, mu)
        return _like(g_r, g), grad_mu, None, None, None


class QuasistaticSolve(torch.nn.Module):
    """The quasistatic postprocess of a mesh (Sec. 5) as a module: the equilibrium of edge,
    bending and axial springs plus zero-length springs ``mu_i m_i`` to the prediction.

    ``rest`` (n, 3) and ``faces`` (f, 3) define the mesh; the keywords are those of
    :class:`coerce_cloth.QuasistaticLayer`. Call it as ``module(r_hat, mu, ids=None)``:
    ``mu`` a float, a 0-d tensor or an (n,) tensor (learnable: its gradient is summed over the
    batch); ``ids``, one int per example, warm-start each solve from that example's last
    equilibrium (as the Rust trainer does across epochs). After each call, ``last_stats``
    holds the solver's figures.
    """

    def __init__(
        self,
        rest: Any,
        faces: Any,
        k_edge: Optional[float] = None,
        k_bend: Optional[float] = None,
        k_axial: Optional[float] = None,
        density: float = 1.0,
        tolerance: float = 1e-10,
        solver: str = "auto",
        max_iterations: int = 200,
        preconditioner: str = "jacobi",
    ):
        super().__init__()
        self.layer = QuasistaticLayer(
            rest,
            faces,
            density=density,
            k_edge=k_edge,
            k_bend=k_bend,
            k_axial=k_axial,
            tolerance=tolerance,
            solver=solver,
            max_iterations=max_iterations,
            preconditioner=preconditioner,
        )
        self.last_stats = None

    def forward(
        self,
        r_hat: torch.Tensor,
        mu: Union[float, torch.Tensor],
        ids: Optional[Sequence[int]] = None,
    ) -> torch.Tensor:
        """r* of ``r_hat`` ((n, 3) or (B, n, 3)) at ``mu``."""
        if not torch.is_tensor(mu):
            mu = torch.tensor(float(mu), dtype=torch.float64)
        if mu.dim() not in (0, 1):
            raise ValueError(f"mu must be a float, a 0-d tensor or an (n,) tensor, got shape {tuple(mu.shape)}")
        ids = None if ids is None else [int(k) for k in ids]
        return _QuasistaticFunction.apply(r_hat, mu, self.layer, ids, self)


__all__ = ["InextensibleProjection", "QuasistaticSolve"]
