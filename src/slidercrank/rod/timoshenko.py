"""The pinned Timoshenko rod (rotary inertia and shear) in the sine-mode picture: the response
to the crank motion under (22) and the static limit, after Badlani & Kleinhenz (1979).

Timoshenko's equations with the uniform tension ``N = K cos(theta)`` of (22), divided by
``m3 omega^2`` with the crank angle as time (dots: d/dtheta)::

    w..       = G (w'' - psi') + Z L^2 cos(theta) w'' - beta/omega^2
    k^2 psi.. = S L^4 psi'' + G (w' - psi),        G = kappa G_s A/(m3 omega^2) = S L^4/(s k^2)

with ``s = E/(kappa G_s)`` and ``k`` the radius of gyration.  Pinned ends (``w = 0``,
``psi' = 0``) make ``w = W sin(a x)``, ``psi = Psi cos(a x)``, ``a = n pi/L`` exact: mode ``n``
is the two-degree-of-freedom system in ``(W, P = k Psi)``::

    q.. + K_n(theta) q = (F_n, 0),   K_n = [[G a^2 + Z L^2 a^2 cos(theta), -G a/k],
                                            [-G a/k, (G + S L^4 a^2)/k^2]]

(symmetric), with the load ``F_n`` of the rod equation (the rigid rotation loads only the
uniform rotation ``psi = const``, which no sine mode of ``w`` feels).  The axial force acts on
``w'`` (the rod's slope), one of the usual choices.  ``s -> 0`` gives the Rayleigh rod of
:mod:`slidercrank.rod.rotary` (``P = k a W``), which the tests check.

Units: ``k``, ``r``, ``L`` in one length unit; ``W`` in it; everything else dimensionless.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .._validate import finite, integer_at_least, positive, scalar
from ..mechanism.kinematics import check_crank
from ..numerics.peaks import main_peaks
from . import modal
from .fem_assembly import check_gyration

__all__ = ["mode_stiffness", "TimoshenkoModalSum", "modal_sum", "static_limit_S"]

PI = np.pi


def _check(S, Z, r, L, k, shear):
    S, Z = float(positive("S", scalar("S", S))), float(positive("Z", scalar("Z", Z)))
    r, L = float(positive("r", scalar("r", r))), float(positive("L", scalar("L", L)))
    check_crank(r, L)
    k = check_gyration(k, L)
    if k == 0.0:
        raise ValueError("radius_of_gyration must be > 0 for a Timoshenko rod (k = 0 is the "
                         "Euler-Bernoulli rod)")
    shear = float(positive("shear", scalar("shear", shear)))
    if shear > 1e3:
        # E/(kappa G) is about 2.6 to 3.5 for metals, tens for sandwich sections
        raise ValueError(f"shear = E/(kappa G) must be <= 1000, got {shear!r}")
    return S, Z, r, L, k, shear


def _K(S, Z, L, k, shear, n, c):
    """``K_n`` for cos(theta) = ``c`` (any shape), ``c.shape + (2, 2)``; S may broadcast."""
    a = n * PI / L
    G = S * L**4 / (shear * k * k)
    c = np.asarray(c, dtype=float)
    shp = np.broadcast_shapes(np.shape(S), c.shape, np.shape(a))
    K = np.empty(shp + (2, 2))
    K[..., 0, 0] = G * a * a + Z * L * L * a * a * c
    K[..., 0, 1] = K[..., 1, 0] = -G * a / k
    K[..., 1, 1] = (G + S * L**4 * a * a) / (k * k)
    return K


def mode_stiffness(S, Z, L, radius_of_gyration, shear, n=1, theta=0.0):
    """Stiffness matrix ``K_n(theta)`` of sine mode ``n`` in ``(W, k Psi)`` (per rad^2 of crank
    angle, unit mass): see the module docstring.

    Parameters
    ----------
    S, Z : float
        Speed and mechanism parameters, > 0.
    L : float
        Rod length (length unit), > 0.
    radius_of_gyration : float
        ``k`` (length unit), ``0 < k < L/2``.
    shear : float
        ``E/(kappa G)``, > 0.
    n : int
        Mode number, >= 1.
    theta : array_like
        Crank angle (rad).

    Returns
    -------
    numpy.ndarray
        ``theta.shape + (2, 2)``.
    """
    half_L = 0.5 * float(positive("L", scalar("L", L)))
    S, Z, _, L, k, shear = _check(S, Z, half_L, L, radius_of_gyration, shear)
    n = integer_at_least("n", n, 1)
    return _K(S, Z, L, k, shear, n, np.cos(finite("theta", theta)))


@dataclass(frozen=True)
class TimoshenkoModalSum:
    """Midspan deflection of the pinned Timoshenko rod under (22), summed over odd modes.

    Attributes
    ----------
    theta : numpy.ndarray
        Crank angles (rad).
    midspan : numpy.ndarray
        ``w(L/2, theta)`` (length unit).
    modes : tuple of int
        Odd modes summed.
    S, Z, r, L, radius_of_gyration, shear : float
        The case.
    steps_per_rev : int
        RK4 steps per revolution.
    """

    theta: np.ndarray
    midspan: np.ndarray
    modes: tuple
    S: float
    Z: float
    r: float
    L: float
    radius_of_gyration: float
    shear: float
    steps_per_rev: int

    def peaks(self) -> pd.DataFrame:
        """Main peaks: columns ``revolution, kind, theta_deg, value``."""
        return main_peaks(self.theta, self.midspan)

    def to_frame(self) -> pd.DataFrame:
        """Columns ``theta_deg, midspan``."""
        return pd.DataFrame({"theta_deg": np.degrees(self.theta), "midspan": self.midspan})


def modal_sum(S, Z, r, L, radius_of_gyration, shear, modes=(1, 3, 5, 7, 9), revolutions=2,
              steps_per_rev=1440):
    """Response of the Timoshenko rod from rest: each odd mode's 2-dof system by classical RK4
    (the step is refined automatically below ``2/Omega_max``, the largest shear-branch
    frequency, so that RK4 stays well inside its stability limit).

    Parameters
    ----------
    S, Z : float
        Speed and mechanism parameters, > 0.
    r, L : float
        Crank and rod length (length unit), ``0 < r < L``.
    radius_of_gyration : float
        ``k`` (length unit), ``0 < k < L/2``.
    shear : float
        ``E/(kappa G)``, > 0 (about 3.1 for steel and a rectangle).
    modes : sequence of int
        Odd mode numbers, each >= 1.
    revolutions : int
        Crank revolutions, >= 1.
    steps_per_rev : int
        Least RK4 steps per revolution, >= 36 (a multiple of the output's).

    Returns
    -------
    TimoshenkoModalSum
    """
    S, Z, r, L, k, shear = _check(S, Z, r, L, radius_of_gyration, shear)
    n = np.atleast_1d(finite("modes", modes))
    if n.ndim != 1 or n.size == 0 or np.any(n < 1) or np.any(n % 2 != 1):
        raise ValueError(f"modes must be a non-empty list of odd integers >= 1, got {modes!r}")
    n = n.astype(int)
    revolutions = integer_at_least("revolutions", revolutions, 1)
    N0 = integer_at_least("steps_per_rev", steps_per_rev, 36)
    Kmax = _K(S, Z, L, k, shear, n[:, None], np.array([1.0]))[:, 0]        # (m, 2, 2)
    om_max = float(np.sqrt(np.max(np.linalg.eigvalsh(Kmax))))
    sub = max(1, int(np.ceil(om_max * (2 * PI / N0) / 2.0)))               # h Omega_max <= 2
    h = 2 * PI / (N0 * sub)
    steps = N0 * sub * revolutions
    thetas = h * np.arange(steps + 1)

    # K and F depend on the angle alone: at the three stage angles of every step, at once (the
    # same numbers as one angle at a time; the stage angles are formed as in the loop)
    t0 = thetas[:-1]
    stage = {}
    for key, th in (("0", t0), ("h/2", t0 + 0.5 * h), ("h", t0 + h)):
        Ks = _K(S, Z, L, k, shear, n[:, None], np.cos(th))                 # (m, steps, 2, 2)
        stage[key] = (np.ascontiguousarray(np.swapaxes(Ks, 0, 1)),         # (steps, m, 2, 2)
                      np.ascontiguousarray(modal.modal_forcing(n[:, None], th[None, :], r, L).T))

    def acc(K, F, y):
        a = -np.einsum("mij,mj->mi", K, y[:, :2])
        a[:, 0] += F
        return np.concatenate([y[:, 2:], a], axis=1)

    (K0, F0), (Kh, Fh), (K1, F1) = stage["0"], stage["h/2"], stage["h"]
    y = np.zeros((n.size, 4))
    out = np.zeros((N0 * revolutions + 1, n.size))
    for s in range(steps):
        k1 = acc(K0[s], F0[s], y)
        k2 = acc(Kh[s], Fh[s], y + 0.5 * h * k1)
        k3 = acc(Kh[s], Fh[s], y + 0.5 * h * k2)
        k4 = acc(K1[s], F1[s], y + h * k3)
        y = y + (h / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4)
        if (s + 1) % sub == 0:
            out[(s + 1) // sub] = y[:, 0]
    if not np.all(np.isfinite(out)):
        raise ValueError("the Timoshenko modal response is not finite: check S against the "
                         "static limit")
    mid = out @ np.sin(n * PI / 2)
    return TimoshenkoModalSum(theta=thetas[::sub], midspan=mid, modes=tuple(int(v) for v in n),
                              S=S, Z=Z, r=r, L=L, radius_of_gyration=k, shear=shear,
                              steps_per_rev=N0 * sub)


def static_limit_S(Z, L, radius_of_gyration, shear, n=1):
    """The smallest ``S`` at which mode ``n`` keeps a positive stiffness at every crank angle
    (``K_n(pi)`` positive definite): ``S = Z (1 + s (n pi k/L)^2)/(n pi)^2``.

    ``det K_n(pi) = 0`` reduces exactly to this (rotary inertia drops out of a static limit; shear
    raises it by ``1 + s b^2``); ``s -> 0`` is the thesis's (49), ``Z = n^2 pi^2 S``.

    Parameters
    ----------
    Z : float
        Mechanism parameter, > 0.
    L : float
        Rod length (length unit), > 0.
    radius_of_gyration : float
        ``k`` (length unit), ``0 < k < L/2``.
    shear : float
        ``E/(kappa G)``, > 0.
    n : int
        Mode number, >= 1.

    Returns
    -------
    float
    """
    half_L = 0.5 * float(positive("L", scalar("L", L)))
    _, Z, _, L, k, shear = _check(1.0, Z, half_L, L, radius_of_gyration, shear)
    n = integer_at_least("n", n, 1)
    b2 = (n * PI * k / L) ** 2
    return Z * (1.0 + shear * b2) / (n * PI) ** 2
