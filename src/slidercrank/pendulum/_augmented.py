"""The augmented (bordered) system of a bifurcation of the forced orbits (private kernel of
:mod:`slidercrank.pendulum.bifurcation` and of its two-parameter continuation).

``_system`` returns the residual of the periodic orbit (the half-period symmetric residual
``Phi_pi(y0) + y0`` or the full-period ``Phi_2pi(y0) - y0``), its analytic Jacobian from the
variational equations, its derivative in ``F0``, the bordered scalar ``g`` of the test
function's matrix ``A`` and ``A`` itself.  Units: those of the model.
"""
from __future__ import annotations

import numpy as np

from . import _flow

__all__ = []


def _bordered(A, b, c):
    B = np.zeros((5, 5))
    B[:4, :4], B[:4, 4], B[4, :4] = A, b, c
    sol = np.linalg.solve(B, np.array([0, 0, 0, 0, 1.0]))
    return sol[4], sol[:4]


def _system(model, z, F0, kind, symmetric, b, c, n):
    """``(R, dR/d(y0, w), dR/dF0, g, v)`` of the augmented system at ``z = (y0, w)``."""
    y0, w = z[:4], z[4]
    if symmetric:
        Y = _flow.flow(model, y0, w, F0, n, n // 2)[-1]
        S = Y[4:].reshape(4, 6)
        R = Y[:4] + y0
        J = S[:, :4] + np.eye(4)
        A = S[:, :4] + (np.eye(4) if kind == "fold" else -np.eye(4))
        if kind == "period-doubling":
            A = S[:, :4] @ S[:, :4] + np.eye(4)
    else:
        Y = _flow.flow(model, y0, w, F0, n)[-1]
        S = Y[4:].reshape(4, 6)
        R = Y[:4] - y0
        J = S[:, :4] - np.eye(4)
        A = S[:, :4] + (np.eye(4) if kind == "period-doubling" else -np.eye(4))
    if b is None:
        return None, None, None, None, None, A
    g, v = _bordered(A, b, c)
    return R, np.column_stack((J, S[:, 4])), S[:, 5], g, v, A


def _g_only(model, z, F0, kind, symmetric, b, c, n):
    return _system(model, z, F0, kind, symmetric, b, c, n)[3]
