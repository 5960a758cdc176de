"""Apparent rod shortening by bending and the piston error it causes (thesis, app. C).

Units: ``q``, ``r``, ``L`` in one length unit (the thesis: in); ``theta`` in rad.
"""
from __future__ import annotations

import numpy as np

from .._validate import broadcast, finite, flag, positive
from ..mechanism.kinematics import check_crank
from .parameters import _out

__all__ = ["rod_shortening", "piston_error"]

PI = np.pi


def _check_n(n):
    """Mode number(s): an int or an integer array, >= 1 (bools refused); float array out."""
    if isinstance(n, (bool, np.bool_)):
        raise ValueError(f"n must be an integer >= 1, got {n!r}")
    arr = np.asarray(n)
    if arr.dtype.kind not in "iu":
        raise ValueError(f"n must be an integer (or array of integers) >= 1, got {n!r}")
    if np.any(arr < 1):
        raise ValueError(f"n must be an integer >= 1, got {arr[arr < 1].ravel()[0]!r}")
    return arr.astype(float) if arr.ndim else float(arr)


def _shortening(q, L, n):
    """Unchecked ``Delta L = (n pi)^2 q^2/(4 L)``."""
    return (n * PI) ** 2 * q**2 / (4.0 * L)


# -- derived quantities (app. C) -------------------------------------------------------------------
def rod_shortening(q, L, n=1):
    """Apparent rod shortening by bending, ``Delta L = (n pi)^2 q^2 / (4 L)`` (app. C, 1c).

    From ``Delta L = (1/2) INT_0^L w'^2 dx`` with ``w = q sin(n pi x/L)``; the thesis uses the
    first mode, ``Delta L = pi^2 q^2/(4 L)``.

    Parameters
    ----------
    q : array_like
        Modal amplitude (length unit).
    L : float or array_like
        Rod length (same unit), > 0.
    n : int or array_like of int, optional
        Mode number (default 1).
    """
    q = finite("q", q)
    L = positive("L", L)
    n = _check_n(n)
    return _out(_shortening(q, L, n))


def piston_error(q, theta, r, L, n=1, exact=False):
    """Piston displacement error of a rod bent into mode ``n`` with amplitude ``q`` (app. C).

    ``exact=False`` (default): the thesis's formula
    ``Delta X_B = Delta L sqrt(1 - (r/L)^2 sin^2 theta)``, obtained by subtracting
    ``r cos(theta) + L' sqrt(1 - (r/L')^2 sin^2 theta)`` from (1) with ``L' = L - Delta L`` *and*
    ``r/L' ~ r/L``.  ``exact=True``: the difference of the exact piston positions (1) for the
    rod lengths ``L`` and ``L - Delta L`` at the same crank radius; to first order in ``Delta L``
    it is ``Delta L / sqrt(1 - (r/L)^2 sin^2 theta)``, i.e. the thesis's approximation
    ``r/L' ~ r/L`` reverses the sign of the small correction (both differ from ``Delta L`` by
    at most ``(r/L)^2 Delta L`` to first order).

    Parameters
    ----------
    q : array_like
        Modal amplitude (length unit).
    theta : array_like
        Crank angle (rad), broadcast against ``q``.
    r, L : float or array_like
        Crank and rod length, ``0 < r < L``.
    n : int, optional
        Mode number (default 1).
    exact : bool, optional
        Use the exact geometry instead of the thesis's formula.
    """
    theta = finite("theta", theta)
    q = finite("q", q)
    r, L = check_crank(r, L)
    broadcast(q=q, theta=theta, r=r, L=L)
    n = _check_n(n)
    exact = flag("exact", exact)
    dL = _shortening(q, L, n)
    s2 = np.sin(theta) ** 2
    if exact:
        Lp = L - dL
        if np.any(Lp <= r):
            raise ValueError("q too large: the shortened rod L - Delta L must stay longer than r")
        # difference of sqrt(L^2 - r^2 s^2) written without cancellation
        a, b = np.sqrt(L**2 - r**2 * s2), np.sqrt(Lp**2 - r**2 * s2)
        return _out((L**2 - Lp**2) / (a + b))
    return _out(dL * np.sqrt(1.0 - (r / L) ** 2 * s2))
