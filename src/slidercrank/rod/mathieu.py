"""Floquet stability of one modal equation: Mathieu/Hill charts beyond the static limit.

Neubauer's modal equations (37'), (38'), (42), homogeneous part (primes: d/dtheta),

``q'' + 2 eta Omega_n q' + (n^4 pi^4 S + n^2 pi^2 Z cos(theta)) q = 0``,

are Mathieu equations of period one crank revolution (``2 pi`` in ``theta``); the stiffness is
``slidercrank.rod.galerkin._modal_stiffness`` and the monodromy (eigenvalues: the Floquet
multipliers ``mu``) comes from the one Floquet core, :mod:`slidercrank.floquet.core` (Magnus-4
with exact 2 x 2 exponentials, all points of an (S, Z) grid stacked in one array).  Undamped
(and constant-damping) equations are time-reversible (the coefficient is even in theta), so half
a revolution suffices: with ``Phi(pi) = [[u1, u2], [u1', u2']]`` (``u1`` even, ``u2`` odd) the
monodromy is ``M = D Phi(pi)^-1 D Phi(pi)``, ``D = diag(1, -1)``, and its trace is
``T = 2 (u1 u2' + u1' u2)``; ``T - 2 = 4 u1' u2`` and ``T + 2 = 4 u1 u2'``, so each zone
boundary is a simple zero of one of the four functions ``u1, u1', u2, u2'`` at ``pi``.

With ``theta = 2 tau`` the equation is Mathieu's ``y'' + (a - 2 q cos 2 tau) y = 0``,
``a = 4 n^4 pi^4 S``, ``q = -2 n^2 pi^2 Z`` (the sign of ``q`` is immaterial for the zones:
``tau -> tau + pi/2``; we use ``q = 2 n^2 pi^2 Z > 0``); Hill's method for it is in
:mod:`slidercrank.floquet.hill` and :mod:`slidercrank.rod.zones_hill`.

Units: everything here is dimensionless (S, Z, eta).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .._validate import (broadcast, choice, finite, integer_at_least, nonnegative,
                         overflow_is_error, positive, scalar, text)
from ..floquet import core as floquet
from .galerkin import _bending, _damping_diag, _modal_stiffness, _uniform
from .model import _own_arrays

__all__ = ["mathieu_parameters", "monodromy", "floquet_multipliers", "is_stable",
           "stability_chart", "StabilityChart", "half_period_solutions", "solve_ivp_multipliers",
           "STEPS", "DAMPING"]

PI = np.pi
DAMPING = ("thesis", "constant")
#: default Magnus steps per half revolution; the error falls as steps^-4 (checked in tests)
STEPS = 256


# -- parameters and validation ----------------------------------------------------------------
def _n(n):
    return integer_at_least("n", n, 1)


def _SZ(S, Z):
    S = positive("S", S)
    Z = nonnegative("Z", Z)
    broadcast(S=S, Z=Z)
    return np.broadcast_arrays(S, Z)


def _grid_1d(name, values):
    arr = finite(name, values)
    if arr.ndim != 1 or arr.size == 0:
        raise ValueError(f"{name} must be a non-empty 1-D array, got shape {arr.shape}")
    return np.array(arr, dtype=float)


def _chart_axes(S_values, Z_values):
    """Validated chart axes: 1-D, non-empty, S > 0, Z >= 0 (copies)."""
    S = _grid_1d("S_values", S_values)
    Z = _grid_1d("Z_values", Z_values)
    positive("S_values", S)
    nonnegative("Z_values", Z)
    return S, Z


def mathieu_parameters(S, Z, n=1):
    """Mathieu form of mode ``n``: ``a = 4 n^4 pi^4 S``, ``q = 2 n^2 pi^2 Z``.

    With ``theta = 2 tau``, ``q_n'' + (n^4 pi^4 S + n^2 pi^2 Z cos theta) q_n = 0`` becomes
    ``y'' + (a - 2 q cos 2 tau) y = 0`` after ``tau -> tau + pi/2`` (which flips the sign of
    ``q`` and leaves the zones unchanged).

    Parameters
    ----------
    S : float or array_like
        Speed parameter (39), > 0.
    Z : float or array_like
        Mechanism parameter (40), >= 0.
    n : int
        Mode number, >= 1.

    Returns
    -------
    (a, q) : tuple of numpy.ndarray
    """
    S, Z = _SZ(S, Z)
    n = _n(n)
    return 4.0 * _bending(n, S), 2.0 * _uniform(n, Z)


# -- the modal coefficient matrix and its monodromy ------------------------------------------------
def _A2(k, c):
    """``[[0, 1], [-k, -c]]`` stacked over the broadcast shape of ``k`` and ``c``."""
    k, c = np.broadcast_arrays(k, c)
    A = np.empty(k.shape + (2, 2))
    A[..., 0, 0] = 0.0
    A[..., 0, 1] = 1.0
    A[..., 1, 0] = -k
    A[..., 1, 1] = -c
    return A


def _modal_A(n, S, Z, eta=None, shift=0.0):
    """``A(theta)`` of the homogeneous mode-``n`` equation; ``eta``: the thesis's damping
    ``2 eta Omega_n(theta)``; ``shift``: stiffness lowered by a constant."""
    def A(t):
        k = _modal_stiffness(n, S, Z, t) - shift
        if eta is None:
            return 0.0, 1.0, -k, 0.0
        return 0.0, 1.0, -k, -_damping_diag(k, n, S, eta, False)
    A._vector_t = True             # pointwise in t (floquet.core.monodromy)
    return A


def _half(S, Z, n, steps, shift=0.0):
    """``Phi(pi)`` of the undamped equation (stiffness lowered by ``shift``)."""
    return floquet.monodromy(_modal_A(n, S, Z, shift=shift), 0.0, PI, steps,
                             shape=np.broadcast_shapes(np.shape(S), np.shape(Z)))


def _monodromy(S, Z, n, eta, damping, steps):
    """Unchecked monodromy; S, Z, eta broadcast arrays."""
    kA, kB = _bending(n, S), _uniform(n, Z)
    if damping == "thesis" and np.any(eta > 0):
        A = _modal_A(n, S, Z, eta=eta)
        if not np.any(kB > kA):
            return floquet.monodromy(A, 0.0, 2 * PI, 2 * steps, shape=eta.shape)
        # the clipped damping has a square-root kink where Omega^2 = 0; no step may straddle it
        # (else the order drops to ~1.5): split the revolution there, point by point, on meshes
        # graded towards the kinks
        ratio = np.where(kB > 0, -kA / np.where(kB > 0, kB, 1.0), -2.0)
        theta0 = np.where(np.abs(ratio) < 1, np.arccos(np.clip(ratio, -1, 1)), PI)
        edges = [np.zeros_like(theta0), theta0, 2 * PI - theta0, np.full_like(theta0, 2 * PI)]
        seg_steps = max(8, int(np.ceil(2 * steps / 3)))
        M = None
        for t0, t1 in zip(edges[:-1], edges[1:]):
            seg = floquet.monodromy(A, t0, t1, seg_steps, graded=True, shape=eta.shape)
            M = seg if M is None else seg @ M
        return M
    beta = 0.5 * _damping_diag(0.0, n, S, eta, True)     # c/2 of the constant damping
    Mu = floquet.reversible_monodromy(_half(S, Z, n, steps, shift=beta**2))
    if not np.any(beta > 0):
        return Mu
    # back from u to q: (q, q') = exp(-beta theta) P (u, u'), P = [[1, 0], [-beta, 1]]
    one, zero = np.ones_like(beta), np.zeros_like(beta)
    P = floquet._stack2(one, zero, -beta, one)
    Pinv = floquet._stack2(one, zero, beta, one)
    return np.exp(-2 * PI * beta)[..., None, None] * (P @ Mu @ Pinv)


def half_period_solutions(S, Z, n=1, steps=STEPS):
    """``u1, u1', u2, u2'`` at ``theta = pi`` for the undamped mode-``n`` equation.

    ``u1`` (even) starts at (1, 0), ``u2`` (odd) at (0, 1).  Zone boundaries are the simple
    zeros, as functions of S, of: ``u1'`` (periodic, even), ``u2`` (periodic, odd), ``u1``
    (antiperiodic, even), ``u2'`` (antiperiodic, odd).

    Parameters
    ----------
    S, Z : float or array_like
        Speed parameter (> 0) and mechanism parameter (>= 0), broadcast together.
    n : int
        Mode number, >= 1.
    steps : int
        Magnus steps over ``[0, pi]``, >= 8.

    Returns
    -------
    tuple of four numpy.ndarray (u1, du1, u2, du2), each of the broadcast shape.
    """
    S, Z = _SZ(S, Z)
    n = _n(n)
    steps = integer_at_least("steps", steps, 8)
    with overflow_is_error(S=S, Z=Z):
        Phi = _half(S, Z, n, steps)
    return Phi[..., 0, 0], Phi[..., 1, 0], Phi[..., 0, 1], Phi[..., 1, 1]


def monodromy(S, Z, n=1, eta=0.0, damping="thesis", steps=STEPS):
    """Monodromy matrix over one crank revolution of the homogeneous modal equation.

    ``q'' + c(theta) q' + (n^4 pi^4 S + n^2 pi^2 Z cos theta) q = 0``, state ``(q, q')``.

    Parameters
    ----------
    S : float or array_like
        Speed parameter (39), > 0.
    Z : float or array_like
        Mechanism parameter (40), >= 0.
    n : int
        Mode number, >= 1.
    eta : float or array_like
        Damping ratio, >= 0.
    damping : {"thesis", "constant"}
        ``"thesis"``: ``c = 2 eta Omega_n(theta)`` with the time-varying
        ``Omega_n = sqrt(max(Omega_n^2, 0))`` of (42), as in :mod:`slidercrank.rod.modal`
        (undefined in the thesis where ``Omega_n^2 < 0``; taken as no damping there).
        ``"constant"``: ``c = 2 eta n^2 pi^2 sqrt(S)``, the unloaded natural frequency; then
        ``q = exp(-c theta/2) u`` maps the problem exactly onto an undamped one with stiffness
        lowered by ``c^2/4``.
    steps : int
        Magnus steps per half revolution (a full revolution uses twice as many), >= 8.

    Returns
    -------
    numpy.ndarray
        Shape ``broadcast(S, Z, eta).shape + (2, 2)``.
    """
    S, Z = _SZ(S, Z)
    eta = nonnegative("eta", eta)
    broadcast(S=S, Z=Z, eta=eta)
    S, Z, eta = np.broadcast_arrays(S, Z, eta)
    n = _n(n)
    damping = choice("damping", damping, DAMPING)
    steps = integer_at_least("steps", steps, 8)
    with overflow_is_error(S=S, Z=Z, eta=eta):
        return _monodromy(S, Z, n, eta, damping, steps)


def floquet_multipliers(S, Z, n=1, eta=0.0, damping="thesis", steps=STEPS):
    """The two Floquet multipliers over one crank revolution (eigenvalues of :func:`monodromy`).

    Parameters as in :func:`monodromy`.  Returns a complex array of shape
    ``broadcast.shape + (2,)``, sorted by decreasing modulus.  The response grows by
    ``max |mu|`` per revolution; undamped, ``mu1 mu2 = 1`` and stability means ``|mu| = 1``
    (``|trace| < 2``).
    """
    return floquet.multipliers(monodromy(S, Z, n=n, eta=eta, damping=damping, steps=steps))


def is_stable(S, Z, n=1, eta=0.0, damping="thesis", steps=STEPS):
    """True where every solution stays bounded: ``|trace M| < 2`` undamped,
    ``max |mu| < 1`` damped.

    Parameters as in :func:`monodromy`; returns a bool array (a Python bool for scalars).
    Zone boundaries themselves (``|mu| = 1`` double) count as unstable.
    """
    M = monodromy(S, Z, n=n, eta=eta, damping=damping, steps=steps)
    eta_b = np.broadcast_to(nonnegative("eta", eta), M.shape[:-2])
    tr = np.abs(M[..., 0, 0] + M[..., 1, 1])
    out = np.where(eta_b > 0, floquet.spectral_radius(M) < 1.0, tr < 2.0)
    return bool(out) if out.ndim == 0 else out


@dataclass(frozen=True)
class StabilityChart:
    """Floquet chart on an (S, Z) grid.

    Attributes
    ----------
    S, Z : numpy.ndarray
        The 1-D axes.
    n : int
        Mode number (0 for a coupled chart).
    eta : float
        Damping ratio.
    trace : numpy.ndarray
        Trace of the monodromy matrix, shape ``(Z.size, S.size)``.
    spectral_radius : numpy.ndarray
        ``max |mu|``, the growth factor per revolution, same shape.
    stable : numpy.ndarray of bool
        Same shape.
    method : str
        How it was computed.
    """

    S: np.ndarray
    Z: np.ndarray
    n: int
    eta: float
    trace: np.ndarray
    spectral_radius: np.ndarray
    stable: np.ndarray
    method: str

    def __post_init__(self):
        stable = self.stable
        if not isinstance(stable, np.ndarray) or stable.dtype.kind != "b":
            raise ValueError(f"stable must be a boolean array, got {type(stable).__name__} "
                             f"{getattr(stable, 'dtype', '')}")
        _own_arrays(self, ("S", "Z", "trace", "spectral_radius", "stable"), finite=("S", "Z"),
                    boolean=("stable",))
        S, Z = _grid_1d("S", self.S), _grid_1d("Z", self.Z)
        positive("S", S)
        nonnegative("Z", Z)
        for k in ("trace", "spectral_radius"):
            finite(k, getattr(self, k))
        nonnegative("spectral_radius", self.spectral_radius)
        for k in ("trace", "spectral_radius", "stable"):
            if getattr(self, k).shape != (Z.size, S.size):
                raise ValueError(f"{k} must have the shape (Z.size, S.size) = {(Z.size, S.size)}, "
                                 f"got {getattr(self, k).shape}")
        object.__setattr__(self, "n", integer_at_least("n", self.n, 0))
        object.__setattr__(self, "eta", float(nonnegative("eta", scalar("eta", self.eta))))
        text("method", self.method)

    @property
    def static_safe(self) -> np.ndarray:
        """The thesis's criterion (49) on the same grid: ``Z < pi^2 S``."""
        return self.Z[:, None] < PI**2 * self.S[None, :]

    def to_frame(self) -> pd.DataFrame:
        """Long table, one row per grid point: ``S, Z, trace, spectral_radius, stable,
        static_safe``."""
        SS, ZZ = np.meshgrid(self.S, self.Z)
        return pd.DataFrame({"S": SS.ravel(), "Z": ZZ.ravel(), "trace": self.trace.ravel(),
                             "spectral_radius": self.spectral_radius.ravel(),
                             "stable": self.stable.ravel(), "static_safe": self.static_safe.ravel()})


def stability_chart(S_values, Z_values, n=1, eta=0.0, damping="thesis", steps=STEPS):
    """Floquet chart of mode ``n`` over the grid ``S_values x Z_values``, one array computation.

    Parameters
    ----------
    S_values : array_like
        1-D, non-empty, > 0.
    Z_values : array_like
        1-D, non-empty, >= 0.
    n, eta, damping, steps
        As in :func:`monodromy` (``eta`` a scalar here).

    Returns
    -------
    StabilityChart
    """
    S, Z = _chart_axes(S_values, Z_values)
    eta = float(nonnegative("eta", scalar("eta", eta)))
    n = _n(n)
    damping = choice("damping", damping, DAMPING)
    steps = integer_at_least("steps", steps, 8)
    SS, ZZ, EE = np.broadcast_arrays(S[None, :], Z[:, None], eta)
    with overflow_is_error(S_values=S, Z_values=Z, eta=eta):
        M = _monodromy(SS, ZZ, n, EE, damping, steps)
    tr = M[..., 0, 0] + M[..., 1, 1]
    rho = floquet.spectral_radius(M)
    stable = rho < 1.0 if eta > 0 else np.abs(tr) < 2.0
    return StabilityChart(S=S, Z=Z, n=int(n), eta=eta, trace=tr, spectral_radius=rho,
                          stable=stable, method=f"Magnus-4 monodromy, {steps} steps per half revolution")


def solve_ivp_multipliers(S, Z, n=1, eta=0.0, rtol=1e-12, atol=1e-14):
    """Multipliers of one (S, Z) point by scipy's DOP853 over a full revolution: the plain
    per-point baseline of the benchmark and the independent check of :func:`monodromy`
    (thesis damping).  Scalar inputs only; returns a complex array of 2, by decreasing
    modulus."""
    from scipy.integrate import solve_ivp

    S = float(positive("S", scalar("S", S)))
    Z = float(nonnegative("Z", scalar("Z", Z)))
    eta = float(nonnegative("eta", scalar("eta", eta)))
    n = _n(n)
    rtol = float(positive("rtol", scalar("rtol", rtol)))
    atol = float(positive("atol", scalar("atol", atol)))

    def rhs(t, y):
        k = _modal_stiffness(n, S, Z, t)
        c = _damping_diag(k, n, S, eta, False)
        return [y[1], -c * y[1] - k * y[0], y[3], -c * y[3] - k * y[2]]

    with overflow_is_error(S=S, Z=Z, eta=eta):
        sol = solve_ivp(rhs, (0.0, 2 * PI), [1.0, 0.0, 0.0, 1.0], method="DOP853", rtol=rtol,
                        atol=atol)
    if not sol.success:
        raise RuntimeError(f"DOP853 did not reach theta = 2 pi for S = {S!r}, Z = {Z!r}: {sol.message}")
    M = np.array([[sol.y[0, -1], sol.y[2, -1]], [sol.y[1, -1], sol.y[3, -1]]])
    return floquet.multipliers(M)
