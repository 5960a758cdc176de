"""Neubauer's 1963 finite-difference scheme for the rod equations, and what it does to each
discrete sine mode (thesis, eqs 43-47).

The rod equation of :mod:`slidercrank.rod.beam`,
``S L^4 w'''' + w.. - (tau w')' = -beta/omega^2`` with pinned ends and a start from rest, on the
dimensionless grid ``xi = x/(L S^(1/4))`` with ``intervals`` space steps and the crank step
``dtheta_deg``: the thesis's implicit "eleven point" recursion (45)-(46),
``A w^(k+1) = B^k w^k - A w^(k-1) - G^k`` with the constant tridiagonal
``A = tridiag(1, -(2 + h^4/k^2), 1)`` (``h = dxi``, ``k = dtheta`` in rad), the pentadiagonal
``B^k`` (diagonal ``2 - 2 h^4/k^2 - 2 h^2 f``, first off-diagonals ``-2 + h^2 f +- h^3 f'/2``,
second off-diagonals 1, ghost rows ``w_-1 = -w_1``, ``w_(n+2) = -w_n``) and ``G^k = h^4 g``.
Start ``w^0 = 0``, ``w^-1 = w^1``.  ``-A`` is factored once (banded Cholesky) and each step is
one banded back-substitution.  ``f = -tau/(L^2 sqrt S)`` comes from an axial-force model of
:mod:`slidercrank.rod.axial`.

Units: lengths in any unit (the thesis: inch); ``w`` comes out in the unit of ``r`` and ``L``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.linalg import cholesky_banded, get_lapack_funcs

from .._validate import integer_at_least, positive, scalar
from ..floquet import core as floquet
from ..mechanism.kinematics import _G, _rod_angle
from ..numerics.rk4 import compose
from . import axial as _axial
from .model import RodProblem

__all__ = ["scheme_mode_properties", "SchemeModes", "scheme_equivalent_mode"]

PI = np.pi


def _transverse(x, theta, r, L):
    """Unchecked rigid-body transverse acceleration ``beta/omega^2 = -r sin(theta + phi)
    + x (r/L) G(theta)`` (4a')."""
    lam = r / L
    return -r * np.sin(theta + _rod_angle(theta, lam)[0]) + x * lam * _G(theta, lam)


# -- the 1963 scheme --------------------------------------------------------------------------------
def _fd_coefficients(S, Z, r, L, equation, intervals, steps, k):
    """f, f' (d/dxi) and g = -beta/omega^2 on the interior nodes, ``(steps + 1, n)``."""
    ell = S ** -0.25                              # rod length in xi
    h = ell / intervals
    xi = h * np.arange(1, intervals)
    x = xi * L * S**0.25
    theta = k * np.arange(steps + 1)[:, None]
    T0, T1, T2 = _axial.resolve(equation, "equation")._coefficients(theta, Z, r, L)
    s = x / L
    # tau/(L^2 sqrt S) = -f;  f' = df/dxi = -(dtau/dx) (dx/dxi)/(L^2 sqrt S) with
    # dtau/dx = alpha/omega^2 = L (T1 + 2 T2 s) (exact, not differenced)
    f = -(T0 + T1 * s + T2 * s**2) / np.sqrt(S)
    fp = -(T1 + 2.0 * T2 * s) * S**0.25 / np.sqrt(S)
    g = -_transverse(x, theta, r, L)
    return h, f, fp, g


def _neubauer1963(S, Z, r, L, equation, intervals, steps, k):
    h, f, fp, g = _fd_coefficients(S, Z, r, L, equation, intervals, steps, k)
    n = intervals - 1
    a = h**4 / k**2
    # -A = tridiag(-1, 2 + a, -1) is symmetric positive definite: factor once (upper banded form)
    ab = np.empty((2, n))
    ab[0, :] = -1.0
    ab[1, :] = 2.0 + a
    cb = cholesky_banded(ab, lower=False)
    pbtrs, = get_lapack_funcs(("pbtrs",), (cb,))
    gam = 2.0 - 2.0 * a - 2.0 * h**2 * f          # diagonal of B^k
    gam[:, 0] -= 1.0                               # ghost w_-1 = -w_1
    gam[:, -1] -= 1.0                              # ghost w_(n+2) = -w_n
    dlt = -2.0 + h**2 * f
    eps = 0.5 * h**3 * fp
    up, lo = dlt + eps, dlt - eps                   # coefficients of w_(j+1), w_(j-1)
    up[:, -1] = 0.0                                 # w_(n+1) = 0
    lo[:, 0] = 0.0                                  # w_0 = 0
    G = h**4 * g
    W = np.zeros((steps + 1, n))
    # step 0 -> 1 with w^0 = 0 and w^-1 = w^1:  2 A w^1 = -G^0
    u, info = pbtrs(cb, G[0], lower=0)              # solves (-A) u = G^0, i.e. u = -A^-1 G^0
    W[1] = 0.5 * u
    wp = np.zeros(n + 4)                             # w_-1 .. w_(n+2)
    # views of wp, made once: wp[2:-2] is w, the others its neighbours
    mid, right, left, right2, left2 = wp[2:-2], wp[3:-1], wp[1:-3], wp[4:], wp[:-4]
    for kk in range(1, steps):
        w = W[kk]
        mid[:] = w          # wp[0], wp[-1] stay 0: the ghosts are folded into gam's -1
        Bw = gam[kk] * w + up[kk] * right + lo[kk] * left + right2 + left2
        # A (w^(k+1) + w^(k-1)) = B w^k - G  ->  (-A) s = G - B w^k
        s, info = pbtrs(cb, G[kk] - Bw, lower=0)
        np.subtract(s, W[kk - 1], out=W[kk + 1])
    full = np.zeros((steps + 1, intervals + 1))
    full[:, 1:-1] = W
    return full


def _neubauer1963_dense(S, Z, r, L, equation, intervals, steps, k):
    """The same recursion with dense matrices and a dense solve per step (benchmark baseline
    and test oracle)."""
    h, f, fp, g = _fd_coefficients(S, Z, r, L, equation, intervals, steps, k)
    n = intervals - 1
    a = h**4 / k**2
    A = np.diag(np.full(n, -(2.0 + a))) + np.diag(np.ones(n - 1), 1) + np.diag(np.ones(n - 1), -1)
    W = np.zeros((steps + 1, n))
    W[1] = 0.5 * np.linalg.solve(A, -h**4 * g[0])
    for kk in range(1, steps):
        B = np.zeros((n, n))
        for j in range(n):
            B[j, j] = 2.0 - 2.0 * a - 2.0 * h**2 * f[kk, j]
            d = -2.0 + h**2 * f[kk, j]
            e = 0.5 * h**3 * fp[kk, j]
            for off, coef in ((1, d + e), (-1, d - e), (2, 1.0), (-2, 1.0)):
                i = j + off
                if 0 <= i < n:
                    B[j, i] += coef
                elif i == -1 or i == n:          # w_0 = w_(n+1) = 0
                    pass
                elif i == -2:                    # w_-1 = -w_1
                    B[j, 0] -= coef
                elif i == n + 1:                 # w_(n+2) = -w_n
                    B[j, n - 1] -= coef
        W[kk + 1] = np.linalg.solve(A, B @ W[kk] - A @ W[kk - 1] - h**4 * g[kk])
    full = np.zeros((steps + 1, intervals + 1))
    full[:, 1:-1] = W
    return full


# -- what the 1963 scheme does to one discrete sine mode --------------------------------------------
@dataclass(frozen=True)
class SchemeModes:
    """Per-mode properties of the 1963 recursion applied to (22) (it is diagonal in the
    discrete sine modes ``sin(m pi j/N)``, which the ghost rows make exact eigenvectors).

    For mode ``m`` with ``lam_m = 4 sin^2(m pi/(2N))`` the recursion is exactly the central
    difference ``M_m (q^(k+1) - 2 q^k + q^(k-1))/k^2 + (lam_m^2/h^4 - f lam_m/h^2) q^k = g_m``
    with the effective mass ``M_m = 1 + lam_m k^2/h^4``; the PDE has mass 1.

    Attributes
    ----------
    m : numpy.ndarray
        Mode numbers.
    effective_mass : numpy.ndarray
        ``M_m`` (dimensionless; 1 is exact).
    stiffness_ratio : numpy.ndarray
        Discrete over continuous stiffness at ``cos(theta) = 0``, ``(lam_m/h^2)^2/(m pi/l)^4``.
    frequency_ratio : numpy.ndarray
        Discrete over exact natural frequency of the mode at ``cos(theta) = 0``, including the
        central-difference dispersion, ``2 arcsin((k/2) sqrt(K/M))/k / (m^2 pi^2 sqrt(S))``.
    stability_ratio : numpy.ndarray
        Largest ``K_m(theta) k^2 / (4 M_m)`` over the crank cycle; the frozen-coefficient
        recursion is stable for values below 1.
    floquet_radius : numpy.ndarray
        Largest modulus of the Floquet multipliers of the mode's recursion over one crank
        revolution (the coefficients are 2 pi-periodic); 1 means bounded, > 1 growth.  NaN
        when ``dtheta_deg`` does not divide 360.
    mesh_ratio : float
        ``k/h`` (crank step over space step, both dimensionless).
    """

    m: np.ndarray
    effective_mass: np.ndarray
    stiffness_ratio: np.ndarray
    frequency_ratio: np.ndarray
    stability_ratio: np.ndarray
    floquet_radius: np.ndarray
    mesh_ratio: float

    def to_frame(self) -> pd.DataFrame:
        """One row per mode."""
        return pd.DataFrame({"m": self.m, "effective_mass": self.effective_mass,
                             "stiffness_ratio": self.stiffness_ratio,
                             "frequency_ratio": self.frequency_ratio,
                             "stability_ratio": self.stability_ratio,
                             "floquet_radius": self.floquet_radius,
                             "mesh_ratio": np.full(self.m.size, self.mesh_ratio)})


def scheme_mode_properties(S, Z, intervals=50, dtheta_deg=0.5, m=None):
    """Effective mass, frequency and stability of each discrete sine mode under the 1963
    recursion for (22) (see :class:`SchemeModes`).

    Parameters
    ----------
    S, Z : float
        Speed and mechanism parameters, > 0.
    intervals : int
        Space intervals ``N``, >= 4.
    dtheta_deg : float
        Crank step (deg), in (0, 10].
    m : array_like of int, optional
        Mode numbers in ``1 .. N-1`` (default: all).

    Returns
    -------
    SchemeModes
    """
    S = float(positive("S", scalar("S", S)))
    Z = float(positive("Z", scalar("Z", Z)))
    N = integer_at_least("intervals", intervals, 4)
    d = float(positive("dtheta_deg", scalar("dtheta_deg", dtheta_deg)))
    if d > 10:
        raise ValueError(f"dtheta_deg must lie in (0, 10], got {d!r}")
    if m is None:
        m = np.arange(1, N)
    m = np.atleast_1d(np.asarray(m))
    if m.dtype.kind not in "iu" or np.any(m < 1) or np.any(m > N - 1):
        raise ValueError(f"m must be integers in [1, {N - 1}], got {m!r}")
    k = np.radians(d)
    h = S ** -0.25 / N
    lam = 4.0 * np.sin(m * PI / (2 * N)) ** 2
    mass = 1.0 + lam * k**2 / h**4
    Kc = lam**2 / h**4
    exact = (m * PI) ** 2 * np.sqrt(S)
    stiff = Kc / exact**2
    arg = 0.5 * k * np.sqrt(Kc / mass)
    freq = np.where(arg < 1, 2.0 * np.arcsin(np.minimum(arg, 1.0)) / k, np.nan) / exact
    # f = -(Z/sqrt S) cos(theta): the largest stiffness is at cos(theta) = 1
    Kmax = Kc + float(_axial._K_cos(0.0, Z) / np.sqrt(S)) * lam / h**2
    stab = Kmax * k**2 / (4.0 * mass)
    steps = int(round(360.0 / d))
    if abs(steps * d - 360.0) > 1e-9:
        rho = np.full(m.shape, np.nan)
    else:
        # one revolution of q^(k+1) = (2 - k^2 K_m(theta_k)/M_m) q^k - q^(k-1), all modes at once
        # (Z/sqrt S) cos = -f of (22): the thesis's K cos(theta) load on the xi grid
        th = k * np.arange(steps)
        f22 = _axial._K_cos(th, Z / np.sqrt(S))
        c = 2.0 - k**2 * (Kc[:, None] + f22[None, :] * (lam / h**2)[:, None]) / mass[:, None]
        # step matrices [[c, -1], [1, 0]] acting on (q^(k+1), q^k), composed by the Floquet core
        step = np.zeros((m.size, steps, 2, 2))
        step[..., 0, 0] = c
        step[..., 0, 1] = -1.0
        step[..., 1, 0] = 1.0
        rho = floquet.spectral_radius(compose(step, sequential=True))
    return SchemeModes(m=m.astype(int), effective_mass=mass, stiffness_ratio=stiff,
                       frequency_ratio=freq, stability_ratio=stab, floquet_radius=rho,
                       mesh_ratio=float(k / h))


def scheme_equivalent_mode(S, Z, r, L, intervals=50, dtheta_deg=0.5, n=1, revolutions=2):
    """Midspan response of one modal equation with the 1963 scheme's effective mass and
    discrete stiffness of mode ``n``: ``M_n q'' + (s4 n^4 pi^4 S + s2 n^2 pi^2 Z cos) q = F_n``.

    ``s4 = (lam_n/h^2)^2/(n pi/l)^4`` and ``s2 = (lam_n/h^2)/(n pi/l)^2`` are the discrete over
    continuous eigenvalues of the two space operators.  If the scheme's disagreement with the
    modal solution is nothing but this mass and stiffness, this reproduces the scheme's
    midspan deflection.  Integrated with :func:`slidercrank.rod.modal.solve_mode` (RK4), using
    ``q(S', Z')/M`` for the linear equation with mass ``M``.

    Parameters
    ----------
    S, Z, r, L, intervals, dtheta_deg, revolutions
        As in :func:`slidercrank.rod.beam.solve_beam`.
    n : int
        Odd mode number, >= 1 (its midspan sign is ``sin(n pi/2)``).

    Returns
    -------
    (theta, midspan) : tuple of numpy.ndarray
        Crank angle (rad) and the mode's contribution at midspan (length unit).
    """
    from . import modal

    Z = float(positive("Z", scalar("Z", Z)))
    p = RodProblem(S=S, Z=Z, r=r, L=L)
    S, r, L = p.S, p.r, p.L
    n = integer_at_least("n", n, 1)
    if n % 2 == 0:
        raise ValueError(f"n must be odd (even modes vanish at midspan), got {n!r}")
    p = scheme_mode_properties(S, Z, intervals, dtheta_deg, m=[n])
    N = intervals
    h = S ** -0.25 / N
    lam = 4.0 * np.sin(n * PI / (2 * N)) ** 2
    s2 = (lam / h**2) / ((n * PI) ** 2 * np.sqrt(S))
    M = float(p.effective_mass[0])
    res = modal.solve_mode(n, S * float(p.stiffness_ratio[0]) / M, Z * s2 / M, r, L,
                           revolutions=revolutions, dtheta_deg=dtheta_deg)
    return res.theta, np.sin(n * PI / 2) * res.q / M
