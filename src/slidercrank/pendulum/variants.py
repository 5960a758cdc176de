"""Three one-harmonic truncations of Ansari & Khan's forced eqs (4), side by side, each traced
along its branch in closed form (the amplitude ``b = phi1`` as the branch parameter):

``"quartic"``
    The consistent Ritz method of :mod:`~slidercrank.pendulum.averaging`: one mode (the first
    linear mode, ``x = X1 l phi``), one harmonic, the Lagrangian expanded to fourth order.
``"exact_average"``
    The same one-mode ansatz, but the Lagrangian averaged exactly (no expansion of
    ``cos(phi)``): with ``phi = b sin(tau)`` the averages are Bessel functions,
    ``<1 - cos phi> = 1 - J0(b)``, ``<cos^2(tau) cos(phi)> = J1(b)/b``.
``"two_coordinate"``
    One-harmonic balance with both coordinates free, ``x = a sin(tau)``, ``phi = b sin(tau)``:
    the Galerkin projections of eqs (4) on ``sin(tau)``, again exact in ``b``
    (``<sin tau sin phi> = J1(b)``, ``<sin^2 tau cos phi> = J0(b) - J1(b)/b``).  The piston
    equation is linear in ``a``; eliminating it leaves a quadratic in ``w^2``.

For each, ``w^2`` is an explicit function of ``b`` (the force ``F0 sin(w t)`` on the piston),
so the fold (the largest ``rf = w/wL1`` of the in-phase branch, ``b > 0``) is a bounded
maximisation, and with ``F0 = 0`` the same formula is the backbone.  Units: those of the model.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.special import j0, j1

from .._validate import in_range, integer_at_least, nonnegative, positive, scalar
from .averaging import _coefficients, _ro
from .model import check_model

__all__ = ["VARIANTS", "VariantBranch", "VariantFold", "variant_response", "variant_fold",
           "variant_amplitudes"]

VARIANTS = ("quartic", "exact_average", "two_coordinate")
#: Largest amplitude b (rad) of the branch searched for the fold.
B_MAX = 3.0


@dataclass(frozen=True)
class VariantBranch:
    """A branch of one truncation: amplitude ``phi1 = b`` and the frequency it runs at.

    Attributes
    ----------
    phi1 : ndarray
        First-harmonic amplitude of ``phi`` (rad), signed (> 0: in phase with the force).
    rf : ndarray
        ``w / wL1``; NaN where the branch has no real frequency at that amplitude.
    x1 : ndarray
        First-harmonic amplitude of ``x`` (length unit).
    method : str
    F0 : float
    """

    phi1: np.ndarray
    rf: np.ndarray
    x1: np.ndarray
    method: str
    F0: float


    def to_frame(self) -> pd.DataFrame:
        return pd.DataFrame({"phi1": self.phi1, "rf": self.rf, "x1": self.x1,
                             "method": self.method, "F0": self.F0})


@dataclass(frozen=True)
class VariantFold:
    """The fold of one truncation's in-phase branch; unpacks as ``rf, phi1``."""

    rf: float
    phi1: float
    x1: float
    method: str
    F0: float

    def __iter__(self):
        return iter((self.rf, self.phi1))

    def __getitem__(self, i):
        return tuple(self)[i]


def _w2(model, b, F0, method):
    """``w^2`` (and ``x1``) along the branch of ``method`` at amplitude ``b`` (no validation)."""
    m = model.linear_modes()
    X1 = m.shapes[0, 0]
    l, Mp, Mc, K, g = model.l, model.Mp, model.Mc, model.K, model.g
    b = np.asarray(b, dtype=float)
    if method == "quartic":
        c0 = _coefficients(model, np.array(0.0))
        c1 = _coefficients(model, np.array(1.0))
        k1 = -4 * float(c0["a1"])
        m1 = 4 * float(c1["a1"]) + k1
        alpha = float(c0["c1"])
        beta = alpha - float(c1["c1"])
        B = l * b
        with np.errstate(divide="ignore", invalid="ignore"):
            s = (k1 * B / 2 - 4 * alpha * B**3 - F0 * X1 / 2) / (m1 * B / 2 - 4 * beta * B**3)
        return s, X1 * B
    if method == "exact_average":
        with np.errstate(divide="ignore", invalid="ignore"):
            num = K * X1**2 * l**2 * b / 2 + Mc * g * l * j1(b) - F0 * X1 * l / 2
            den = l**2 * b * (((Mp + Mc) * X1**2 + Mc) / 2 + Mc * X1 * j0(b))
            s = num / den
        return s, X1 * l * b
    # two coordinates: A s^2 + B s + C = 0, the root that continues the first mode
    M = Mp + Mc
    J1 = j1(b)
    with np.errstate(divide="ignore", invalid="ignore"):
        D = np.where(b == 0, 0.5, j0(b) - J1 / np.where(b == 0, 1.0, b))
        A = l * b * M / 2 - 2 * Mc * l * J1 * D
        Bq = -(g * J1 * M + l * b * K / 2 + D * F0)
        C = g * J1 * K
        disc = Bq**2 - 4 * A * C
        root = np.sqrt(np.where(disc >= 0, disc, np.nan))
        # the smaller-magnitude root (mode 1), written without cancellation: 2C / (-B + sgn root)
        q = -0.5 * (Bq + np.sign(Bq) * root)
        s = C / q
        a = (F0 + 2 * Mc * l * s * J1) / (K - M * s)
    return s, a


def _check_method(method):
    if not isinstance(method, str) or method not in VARIANTS:
        raise ValueError(f"method must be one of {list(VARIANTS)!r}, got {method!r}")
    return method


def variant_response(model, F0, phi1, method) -> VariantBranch:
    """Branch of a one-harmonic truncation: the frequency at each amplitude ``phi1``.

    Parameters
    ----------
    model : AnsariKhanModel
        With ``C = 0``.
    F0 : float
        Force amplitude (force unit), >= 0 (0: the backbone).
    phi1 : array_like
        Amplitudes ``b`` (rad), non-zero, ``|b| <= B_MAX``; > 0 in phase with the force.
    method : {"quartic", "exact_average", "two_coordinate"}

    Returns
    -------
    VariantBranch
        ``rf`` NaN where ``w^2 < 0`` (no orbit of that truncation at that amplitude).
    """
    check_model(model)
    F0 = float(nonnegative("F0", scalar("F0", F0)))
    b = np.atleast_1d(in_range("phi1", phi1, -B_MAX, B_MAX)).astype(float)
    if np.any(b == 0):
        raise ValueError("phi1 must be non-zero (the branch is parameterised by the amplitude), got 0.0")
    _check_method(method)
    s, x1 = _w2(model, b, F0, method)
    rf = np.where(s >= 0, np.sqrt(np.abs(s)), np.nan) / model.linear_modes().frequencies[0]
    return VariantBranch(_ro(b), _ro(rf), _ro(np.where(np.isfinite(rf), x1, np.nan)), method, F0)


def variant_fold(model, F0, method) -> VariantFold:
    """Fold B of a truncation's in-phase branch: the largest ``rf`` over ``0 < b <= B_MAX``.

    A scan of 600 amplitudes brackets the maximum, a bounded maximisation (convergence
    checked) refines it; a maximum at the end of the range raises ``RuntimeError``.

    Parameters
    ----------
    F0 : float
        Force amplitude (force unit), > 0.
    method : {"quartic", "exact_average", "two_coordinate"}
    """
    from scipy.optimize import minimize_scalar
    check_model(model)
    F0 = float(positive("F0", scalar("F0", F0)))
    _check_method(method)
    w1 = model.linear_modes().frequencies[0]

    def rf_of(b):
        s = float(_w2(model, np.array(b), F0, method)[0])
        return np.sqrt(s) / w1 if s >= 0 else -1.0

    grid = np.linspace(B_MAX / 600, B_MAX, 600)
    vals = np.array([rf_of(b) for b in grid])
    i = int(np.nanargmax(vals))
    if i == 0 or i == grid.size - 1:
        raise RuntimeError(f"variant_fold ({method}, F0 = {F0}): the largest rf lies at the end of "
                           f"the amplitude range (0, {B_MAX}]: no fold inside it")
    res = minimize_scalar(lambda b: -rf_of(b), bounds=(grid[i - 1], grid[i + 1]), method="bounded",
                          options={"xatol": 1e-10})
    if not res.success:
        raise RuntimeError(f"variant_fold ({method}, F0 = {F0}): maximisation failed: {res.message}")
    b = float(res.x)
    s, x1 = _w2(model, np.array(b), F0, method)
    return VariantFold(float(np.sqrt(s) / w1), b, float(x1), method, F0)


def variant_amplitudes(model, F0, rf, method, n_scan=600) -> np.ndarray:
    """Every in-phase amplitude ``0 < b <= B_MAX`` at which a truncation's branch runs at
    ``rf``: the roots of ``rf(b) - rf`` bracketed by a scan of ``n_scan`` amplitudes and refined
    by brentq (convergence checked).  Below the fold there are two (AB and BCD), above it none.

    Parameters
    ----------
    F0 : float
        Force amplitude (force unit), > 0.
    rf : float
        ``w / wL1``, > 0.
    method : {"quartic", "exact_average", "two_coordinate"}
    n_scan : int
        Scan points, >= 50; a pair of roots closer than ``B_MAX / n_scan`` would be missed.

    Returns
    -------
    ndarray
        The amplitudes (rad), ascending; read-only.
    """
    from scipy.optimize import brentq
    check_model(model)
    F0 = float(positive("F0", scalar("F0", F0)))
    rf = float(positive("rf", scalar("rf", rf)))
    _check_method(method)
    n_scan = integer_at_least("n_scan", n_scan, 50)
    w1 = model.linear_modes().frequencies[0]

    def f(b):
        s = float(_w2(model, np.array(b), F0, method)[0])
        return (np.sqrt(s) / w1 if s >= 0 else -1.0) - rf

    grid = np.linspace(B_MAX / n_scan, B_MAX, n_scan)
    vals = np.array([f(b) for b in grid])
    roots = list(grid[vals == 0.0])          # a root on a scan point has no strict sign change
    for i in np.flatnonzero(np.sign(vals[:-1]) * np.sign(vals[1:]) < 0):
        r, info = brentq(f, grid[i], grid[i + 1], xtol=1e-13, full_output=True)
        if not info.converged:
            raise RuntimeError(f"variant_amplitudes ({method}): brentq did not converge: {info.flag}")
        roots.append(r)
    return _ro(sorted(roots))
