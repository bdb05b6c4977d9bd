"""coerce-cloth: differentiable physics layers that make learned cloth physically accurate.

Two layers of Geng, Johnson & Fedkiw, *Coercing Machine Learning to Output Physically Accurate
Results*, built once per mesh and applied to many predictions:

- :class:`InextensibilityLayer` — the projection of Eq. 1: move vertices as little as
  possible (mass-weighted) so that no edge is longer than ``(1 + eps)`` its rest length; exact
  vector–Jacobian and Jacobian–vector products (Eq. 7–11).
- :class:`QuasistaticLayer` — the equilibrium of edge, bending and axial springs plus
  zero-length springs ``mu_i m_i`` to the prediction (Sec. 5), with adjoints for the
  prediction, a global ``mu`` and per-vertex ``mu_i`` (Eq. 12–16).

Predictions are ``(n, 3)`` or ``(B, n, 3)`` arrays of any float dtype; a batch is solved in
parallel with the GIL released. The PyTorch modules :class:`InextensibleProjection` and
:class:`QuasistaticSolve` (in :mod:`coerce_cloth.torch`, importable from here when torch is
installed) wrap them as autograd functions.

Bad input raises ``ValueError``; a failed solve raises :class:`SolverError` with its
``status``, ``iterations``, ``residual`` and ``example`` (index in the batch).
"""

from ._layers import InextensibilityLayer, QuasistaticLayer, InextensibleResult, QuasistaticResult
from ._native import SolverError, read_obj

__all__ = [
    "InextensibilityLayer",
    "QuasistaticLayer",
    "InextensibleResult",
    "QuasistaticResult",
    "SolverError",
    "read_obj",
    "InextensibleProjection",
    "QuasistaticSolve",
]

__version__ = "0.1.0"


def __getattr__(name):
    # the torch modules, without importing torch for numpy-only users
    if name in ("InextensibleProjection", "QuasistaticSolve"):
        from . import torch as _torch

        return getattr(_torch, name)
    raise AttributeError(f"module 'coerce_cloth' has no attribute {name!r}")
