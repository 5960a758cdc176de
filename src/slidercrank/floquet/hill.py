"""Hill's method for Mathieu's equation ``y'' + (a - 2 q cos 2 tau) y = 0``.

Its characteristic values ``a_r(q)``, ``b_r(q)`` are eigenvalues of four truncated symmetric
tridiagonal (Hill) matrices on the Fourier bases of ``ce_2k``, ``se_2k+2``, ``ce_2k+1``,
``se_2k+1`` (McLachlan 1947, ch. III); for ``q > 0`` they interlace,
``a_0 < b_1 < a_1 < b_2 < a_2 < ...``, the solutions are unstable for ``a < a_0`` and for
``b_r < a < a_r`` (zone ``r``: multiplier ``(-1)^r`` over the period ``pi`` in ``tau``) and stable
between.  The truncation is checked by enlarging the matrices by half.  Dimensionless.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .._validate import integer_at_least, nonnegative

__all__ = ["CharacteristicValues", "characteristic_values", "scipy_characteristic_values"]


@dataclass(frozen=True)
class CharacteristicValues:
    """Mathieu characteristic values ``a_r(q)``, r = 0..R, and ``b_r(q)``, r = 1..R.

    Attributes
    ----------
    q : numpy.ndarray
        The q values (1-D).
    a : numpy.ndarray
        Shape ``(q.size, R + 1)``: ``a_0 .. a_R``.
    b : numpy.ndarray
        Shape ``(q.size, R + 1)``: column 0 is NaN, then ``b_1 .. b_R``.
    truncation : int
        Size of each Hill matrix.
    truncation_change : float
        Largest change of any returned value when the matrices are enlarged by half: the
        convergence check of the truncation.
    """

    q: np.ndarray
    a: np.ndarray
    b: np.ndarray
    truncation: int
    truncation_change: float

    def to_frame(self) -> pd.DataFrame:
        """One row per q and order: ``q, r, a, b``."""
        R = self.a.shape[1]
        return pd.DataFrame({"q": np.repeat(self.q, R), "r": np.tile(np.arange(R), self.q.size),
                             "a": self.a.ravel(), "b": self.b.ravel()})


def _hill_eigs(q, R, size):
    """a_0..a_R, b_1..b_R from the four tridiagonal Hill matrices of size `size`.

    Symmetric tridiagonal eigenproblems (LAPACK stebz, as scipy's ``eigh_tridiagonal`` with
    ``select="i"`` calls it, without its per-call argument checks), only the lowest
    eigenvalues that are returned are computed."""
    from scipy.linalg import get_lapack_funcs

    stebz, = get_lapack_funcs(("stebz",), (np.zeros(2), np.zeros(1)))

    def eigh_tridiagonal(d, e, eigvals_only, select, select_range):
        if d.size == 1:                                 # scipy's quick exit for 1 x 1
            return np.array([d[0]])
        il, iu = select_range[0] + 1, select_range[1] + 1
        m, w, _, _, info = stebz(d, e, 2, 0.0, 1.0, il, iu, 0.0, "E")
        if info:
            raise RuntimeError(f"LAPACK stebz failed (info = {info}) on a Hill matrix")
        return w[:m]

    q = np.atleast_1d(np.asarray(q, float))
    k = np.arange(size)
    need = {"ce_even": R // 2 + 1, "ce_odd": (R + 1) // 2, "se_even": R // 2, "se_odd": (R + 1) // 2}
    out = {name: np.empty((q.size, max(need[name], 1))) for name in need}
    for i, qi in enumerate(q):
        for name, diag, first in (("ce_even", (2.0 * k) ** 2, None), ("se_even", (2.0 * k + 2) ** 2, None),
                                  ("ce_odd", (2.0 * k + 1) ** 2, +1), ("se_odd", (2.0 * k + 1) ** 2, -1)):
            if need[name] == 0:
                continue
            d = diag.copy()
            if first is not None:
                d[0] += first * qi                  # cos(tau) / sin(tau) fold-back
            e = np.full(size - 1, qi)
            if name == "ce_even":
                e[0] *= np.sqrt(2.0)                # symmetrised cos(0) row
            out[name][i, : need[name]] = eigh_tridiagonal(
                d, e, eigvals_only=True, select="i", select_range=(0, need[name] - 1))
    a = np.empty((q.size, R + 1))
    b = np.full((q.size, R + 1), np.nan)
    a[:, 0::2] = out["ce_even"][:, : need["ce_even"]]
    a[:, 1::2] = out["ce_odd"][:, : need["ce_odd"]]
    if need["se_even"]:
        b[:, 2::2] = out["se_even"][:, : need["se_even"]]
    b[:, 1::2] = out["se_odd"][:, : need["se_odd"]]
    return a, b


def characteristic_values(q, order, truncation=None):
    """Mathieu characteristic values ``a_0..a_R`` and ``b_1..b_R`` by Hill's method.

    Each family (``ce_2k``, ``se_2k+2``, ``ce_2k+1``, ``se_2k+1``) is the spectrum of a
    symmetric tridiagonal matrix on its Fourier basis (McLachlan 1947, ch. III); the infinite
    matrices are truncated and the truncation is checked by enlarging them by half.

    Parameters
    ----------
    q : float or array_like
        Mathieu parameter(s), >= 0 (1-D or scalar).
    order : int
        Highest order R, >= 1.
    truncation : int, optional
        Matrix size; default ``R/2 + 20 + 2 sqrt(q_max)``, enough for the returned orders.

    Returns
    -------
    CharacteristicValues
    """
    qa = np.atleast_1d(nonnegative("q", q))
    if qa.ndim != 1 or qa.size == 0:
        raise ValueError(f"q must be a scalar or a non-empty 1-D array, got shape {qa.shape}")
    R = integer_at_least("order", order, 1)
    if truncation is None:
        truncation = int(R // 2 + 20 + 2 * np.sqrt(qa.max()))
    size = integer_at_least("truncation", truncation, R // 2 + 2)
    a, b = _hill_eigs(qa, R, size)
    a2, b2 = _hill_eigs(qa, R, size + size // 2)
    change = float(max(np.nanmax(np.abs(a2 - a)), np.nanmax(np.abs(b2 - b))))
    return CharacteristicValues(q=qa, a=a, b=b, truncation=size, truncation_change=change)


def _interlaced(cv):
    """Sorted stability boundaries ``a_0, b_1, a_1, b_2, a_2, ...`` per q, shape ``(nq, 2R + 1)``,
    from a :class:`CharacteristicValues`."""
    R = cv.a.shape[1] - 1
    out = np.empty((cv.q.size, 2 * R + 1))
    out[:, 0] = cv.a[:, 0]
    out[:, 1::2] = cv.b[:, 1:]
    out[:, 2::2] = cv.a[:, 1:]
    return out


def scipy_characteristic_values(q, order):
    """``scipy.special.mathieu_a/b`` for orders 0..R (a) and 1..R (b), same layout as
    :class:`CharacteristicValues` (``truncation`` = 0, ``truncation_change`` = NaN).

    A third check only: scipy's values are known to be of the wrong order at large q
    (scipy issues 4479, 14526); compare with :func:`characteristic_values`.
    """
    from scipy.special import mathieu_a, mathieu_b

    qa = np.atleast_1d(nonnegative("q", q))
    if qa.ndim != 1 or qa.size == 0:
        raise ValueError(f"q must be a scalar or a non-empty 1-D array, got shape {qa.shape}")
    R = integer_at_least("order", order, 1)
    r = np.arange(R + 1)
    a = mathieu_a(r[None, :], qa[:, None])
    b = np.full_like(a, np.nan)
    b[:, 1:] = mathieu_b(r[None, 1:], qa[:, None])
    ok = np.all(np.isfinite(a), axis=1) & np.all(np.isfinite(b[:, 1:]), axis=1)
    if not np.all(ok):
        bad = qa[~ok]
        raise ValueError(f"q: scipy's mathieu_a/mathieu_b are not finite at q = {bad[:3].tolist()} "
                         f"(order {R}); use characteristic_values")
    return CharacteristicValues(q=qa, a=a, b=b, truncation=0, truncation_change=float("nan"))
