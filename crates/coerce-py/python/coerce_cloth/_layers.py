"""The numpy level: the layers and their results, inputs converted to float64 arrays."""

from __future__ import annotations

import os
from typing import Any, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native


def as_positions(x: Any) -> np.ndarray:
    """A float64, C-ordered copy (or view) of positions given as an array-like or a tensor."""
    if hasattr(x, "detach"):  # a torch tensor, on any device
        x = x.detach().cpu().numpy()
    return np.ascontiguousarray(x, dtype=np.float64)


def as_faces(f: Any) -> np.ndarray:
    """Faces as a C-ordered int64 (f, 3) array (integers only: a float array is refused)."""
    if hasattr(f, "detach"):
        f = f.detach().cpu().numpy()
    a = np.asarray(f)
    if a.dtype.kind not in "iu":
        raise ValueError(f"faces must be integers, got dtype {a.dtype}")
    return np.ascontiguousarray(a, dtype=np.int64)


class InextensibleResult:
    """The result of :meth:`InextensibilityLayer.forward`.

    Unpacks as ``r_star, stats = layer.forward(r_hat)``. ``stats`` is a dict (a list of dicts
    for a batch) with ``status``, ``iterations``, ``factorizations``, ``primal_residual``,
    ``dual_residual``, ``kkt_residual``, ``active_constraints``, ``objective``,
    ``forward_seconds``, …; :attr:`multipliers` are the λ_e of Eq. 2.
    """

    def __init__(self, native: "_native.InextensibleResult"):
        self._native = native

    @property
    def r_star(self) -> np.ndarray:
        """The projected positions, the shape of the input."""
        return self._native.r_star

    @property
    def stats(self):
        """The solver's figures (a dict, or a list of dicts for a batch)."""
        return self._native.stats

    @property
    def multipliers(self) -> np.ndarray:
        """λ_e per edge (force units), (E,) or (B, E); zero where inactive."""
        return self._native.multipliers

    def vjp(self, g: Any) -> np.ndarray:
        """``∂E/∂r̂`` from ``g = ∂E/∂r*`` (the shape of ``r_star``): exact (Eq. 11)."""
        return self._native.vjp(as_positions(g))

    def jvp(self, dr_hat: Any) -> np.ndarray:
        """``dr*`` from a perturbation ``dr_hat`` of the prediction."""
        return self._native.jvp(as_positions(dr_hat))

    def __iter__(self):
        return iter((self.r_star, self.stats))


class InextensibilityLayer:
    """The inextensibility projection of one mesh (Eq. 1).

    ``rest``: (n, 3) rest positions (they define the rest lengths and the lumped masses,
    ``density`` × one third of the adjacent rest triangle areas); ``faces``: (f, 3) vertex
    indices. ``eps``: the allowed stretch; ``tolerance``: the interior point's (an active-set
    polish then takes the solution to machine precision); ``working_set``: solve on the edges
    near their bound (the same optimum, usually faster); ``active_set``: try the active-set
    Newton method first (the same optimum; most inputs then need no interior point).
    """

    def __init__(
        self,
        rest: Any,
        faces: Any,
        *,
        eps: float = 0.1,
        density: float = 1.0,
        tolerance: float = 1e-8,
        working_set: bool = True,
        active_set: bool = True,
        max_iterations: int = 80,
    ):
        self._native = _native.InextensibilityLayer(
            as_positions(rest),
            as_faces(faces),
            eps=eps,
            density=density,
            tolerance=tolerance,
            working_set=working_set,
            active_set=active_set,
            max_iterations=max_iterations,
        )

    @classmethod
    def from_obj(cls, path: Union[str, os.PathLike], **kwargs) -> "InextensibilityLayer":
        """The layer of the mesh in an OBJ file (its positions are the rest state)."""
        self = cls.__new__(cls)
        self._native = _native.InextensibilityLayer.from_obj(os.fspath(path), **kwargs)
        return self

    @property
    def n_vertices(self) -> int:
        """Number of vertices."""
        return self._native.n_vertices

    @property
    def edges(self) -> np.ndarray:
        """The constrained edges, (E, 2)."""
        return self._native.edges.astype(np.int64)

    @property
    def edge_bounds(self) -> np.ndarray:
        """``(1 + eps) L_e``, (E,)."""
        return self._native.edge_bounds

    def forward(self, r_hat: Any) -> InextensibleResult:
        """Projects ``r_hat``, (n, 3) or (B, n, 3)."""
        return InextensibleResult(self._native.forward(as_positions(r_hat)))

    def __call__(self, r_hat: Any) -> np.ndarray:
        """``r*`` of ``r_hat``."""
        return self.forward(r_hat).r_star

    def vjp(self, r_hat: Any, g: Any) -> np.ndarray:
        """``∂E/∂r̂`` at ``r_hat`` from ``g = ∂E/∂r*`` (solves the forward pass again)."""
        return self.forward(r_hat).vjp(g)

    def jvp(self, r_hat: Any, dr_hat: Any) -> np.ndarray:
        """``dr*`` at ``r_hat`` from ``dr_hat`` (solves the forward pass again)."""
        return self.forward(r_hat).jvp(dr_hat)


def _as_mu(mu: Any):
    if hasattr(mu, "detach"):
        mu = mu.detach().cpu().numpy()
    if np.ndim(mu) == 0:
        return float(mu)
    return np.ascontiguousarray(mu, dtype=np.float64)


class QuasistaticResult:
    """The result of :meth:`QuasistaticLayer.forward`; unpacks as ``r_star, stats``.

    ``stats``: ``status``, ``newton_iterations``, ``factorizations``, ``cg_iterations``,
    ``residual``, the energy terms (``stretching``, ``compression``, ``bending``, ``axial``,
    ``zero_length``), ``forward_seconds``, …
    """

    def __init__(self, native: "_native.QuasistaticResult"):
        self._native = native

    @property
    def r_star(self) -> np.ndarray:
        """The equilibria, the shape of the input."""
        return self._native.r_star

    @property
    def stats(self):
        """The solver's figures (a dict, or a list of dicts for a batch)."""
        return self._native.stats

    def vjp(self, g: Any) -> Tuple[np.ndarray, Any, np.ndarray]:
        """The adjoint of ``g = ∂E/∂r*``: ``(∂E/∂r̂, ∂E/∂mu, ∂E/∂mu_i)``; ``∂E/∂mu`` is a
        float, (B,) for a batch; ``∂E/∂mu_i`` is (n,), (B, n) for a batch."""
        return self._native.vjp(as_positions(g))

    def jvp(self, dr_hat: Any, dmu: Optional[Any] = None) -> np.ndarray:
        """``dr*`` from ``dr_hat`` and optionally ``dmu`` of the per-vertex mu_i."""
        d = None if dmu is None else np.ascontiguousarray(dmu, dtype=np.float64)
        return self._native.jvp(as_positions(dr_hat), d)

    def __iter__(self):
        return iter((self.r_star, self.stats))


class QuasistaticLayer:
    """The quasistatic postprocess of one mesh (Sec. 5).

    Uniform spring constants ``k_edge``, ``k_bend``, ``k_axial`` where given (default: 10, 1
    and 1 s⁻² times the mean vertex mass); Newton to a relative force residual of
    ``tolerance``; ``solver``: ``auto`` (default), ``cholesky``, ``pcg`` or ``reuse``;
    ``preconditioner`` of the Newton steps' CG (and, for an incomplete Cholesky one, of the
    adjoint's): ``jacobi`` (default) or ``ic0``, ``ic1``, ``ic2`` (incomplete Cholesky with 0,
    1, 2 levels of fill: about half the cost of warm-started solves at mu = 0.1 on the paper's
    shirt, ``ic1`` the least at mu <= 0.1, but cold solves of network outputs end in other
    local minima more often).
    """

    def __init__(
        self,
        rest: Any,
        faces: Any,
        *,
        density: float = 1.0,
        k_edge: Optional[float] = None,
        k_bend: Optional[float] = None,
        k_axial: Optional[float] = None,
        tolerance: float = 1e-10,
        solver: str = "auto",
        max_iterations: int = 200,
        preconditioner: str = "jacobi",
    ):
        self._native = _native.QuasistaticLayer(
            as_positions(rest),
            as_faces(faces),
            density=density,
            k_edge=k_edge,
            k_bend=k_bend,
            k_axial=k_axial,
            tolerance=tolerance,
            solver=solver,
            max_iterations=max_iterations,
            preconditioner=preconditioner,
        )

    @classmethod
    def from_obj(cls, path: Union[str, os.PathLike], **kwargs) -> "QuasistaticLayer":
        """The layer of the mesh in an OBJ file (its positions are the rest state)."""
        self = cls.__new__(cls)
        self._native = _native.QuasistaticLayer.from_obj(os.fspath(path), **kwargs)
        return self

    @property
    def n_vertices(self) -> int:
        """Number of vertices."""
        return self._native.n_vertices

    @property
    def masses(self) -> np.ndarray:
        """The lumped masses, (n,)."""
        return self._native.masses

    @property
    def warm_starts(self) -> int:
        """How many examples' equilibria are kept for warm starts."""
        return self._native.warm_starts

    def clear_warm_starts(self) -> None:
        """Forgets every kept equilibrium."""
        self._native.clear_warm_starts()

    def forward(
        self,
        r_hat: Any,
        mu: Any,
        init: Optional[Any] = None,
        ids: Optional[Sequence[int]] = None,
    ) -> QuasistaticResult:
        """The equilibria of ``r_hat`` ((n, 3) or (B, n, 3)) at ``mu`` (a number, or (n,)
        per vertex), from ``init`` when given, else from the kept equilibria of the example
        ``ids`` (one int per example; each solve's result is kept for the next call), else
        from ``r_hat``."""
        i = None if init is None else as_positions(init)
        ids = None if ids is None else [int(k) for k in ids]
        return QuasistaticResult(self._native.forward(as_positions(r_hat), _as_mu(mu), i, ids))

    def __call__(self, r_hat: Any, mu: Any) -> np.ndarray:
        """``r*`` of ``r_hat`` at ``mu``."""
        return self.forward(r_hat, mu).r_star

    def vjp(self, r_hat: Any, mu: Any, g: Any):
        """The adjoint at ``(r_hat, mu)`` (solves the forward pass again)."""
        return self.forward(r_hat, mu).vjp(g)

    def jvp(self, r_hat: Any, mu: Any, dr_hat: Any, dmu: Optional[Any] = None) -> np.ndarray:
        """``dr*`` at ``(r_hat, mu)`` (solves the forward pass again)."""
        return self.forward(r_hat, mu).jvp(dr_hat, dmu)
