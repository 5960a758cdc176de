"""Finite-difference and Galerkin solutions of the rod equations (20) and (22) (Neubauer 1963,
eqs 43-47), and the axial force of the exact rigid-body motion.

All three equations share one form.  Divided by ``m3 omega^2`` and written with the crank angle
``theta = omega t`` as time (dots: d/dtheta, primes: d/dx)::

    S L^4 w'''' + w.. - (tau w')' = -beta/omega^2 ,     tau = N / (m3 omega^2)

with pinned ends (``w = w'' = 0`` at ``x = 0, L``) and a start from rest.  ``N(x, theta)`` is
the axial (tensile) force in the rod at ``x``; by the axial balance of the rod piece ``[0, x]``
(d'Alembert, thesis eqs 8 and 14) ``N(x) = -Rx + INT_0^x m3 alpha dxi`` where ``Rx`` is the
force of the crank on the rod along the rod axis and ``alpha`` the rigid-body axial
acceleration (3a').  The axial force is a model of :mod:`slidercrank.rod.axial`; the three
historical names of ``equation`` (any name of :data:`slidercrank.rod.axial.NAMES` is accepted):

* ``"22"``: ``N = K cos(theta)``, ``K = (M3 + M4) r omega^2`` (eqs 17, 18): ``tau = Z L^2 cos``.
* ``"20"``: ``N = K cos(theta) + INT_0^x m3 alpha dxi``; expanding ``(tau w')'`` gives exactly
  the two extra terms of (20), ``- w'' INT m3 alpha - w' m3 alpha``.
* ``"exact_tension"``: ``N = -Rx_exact(theta) + INT_0^x m3 alpha dxi`` with ``Rx_exact`` from
  :func:`slidercrank.mechanism.reactions.pin_reactions` (eq 13', rigid body, ``P = 0``); the piston to
  rod mass ratio follows from ``Z = (1 + M4/M3) r/L``, ``M4/M3 = Z L/r - 1`` (so ``Z >= r/L``).

Two schemes:

* ``"neubauer1963"`` (:mod:`slidercrank.rod.fd1963`): the thesis's implicit "eleven point"
  recursion (45)-(46) on the
  dimensionless grid ``xi = x/(L S^(1/4))`` with ``intervals`` space steps and the crank step
  ``dtheta_deg``: ``A w^(k+1) = B^k w^k - A w^(k-1) - G^k`` with the constant tridiagonal
  ``A = tridiag(1, -(2 + h^4/k^2), 1)`` (``h = dxi``, ``k = dtheta`` in rad), the pentadiagonal
  ``B^k`` (diagonal ``2 - 2 h^4/k^2 - 2 h^2 f``, first off-diagonals ``-2 + h^2 f +- h^3 f'/2``,
  second off-diagonals 1, ghost rows ``w_-1 = -w_1``, ``w_(n+2) = -w_n``) and
  ``G^k = h^4 g``.  Start ``w^0 = 0``, ``w^-1 = w^1``.  ``-A`` is factored once (banded
  Cholesky) and each step is one banded back-substitution.
* ``"converged"``: Galerkin projection on ``modes`` sine functions
  (:mod:`slidercrank.rod.galerkin`), every projection computed by Gauss-Legendre quadrature
  (not from the closed-form modal formulas), integrated by the two-stage Gauss
  collocation method (implicit, order 4, A-stable, conserves the energy of the unforced
  frozen-coefficient system exactly).

Units: lengths in any unit (the thesis: inch); ``w`` comes out in the unit of ``r`` and ``L``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .._validate import (broadcast, choice, finite, integer_at_least, overflow_is_error, positive,
                         scalar)
from ..mechanism.kinematics import SliderCrank
from ..numerics.peaks import _peak_records
from . import axial as _axial
from .fd1963 import (SchemeModes, _fd_coefficients, _neubauer1963,  # noqa: F401  (re-exported)
                     _neubauer1963_dense, scheme_equivalent_mode, scheme_mode_properties)
from .galerkin import _core
from .model import RodProblem, _own_arrays, _own_case

__all__ = ["solve_beam", "solve", "BeamSolution", "axial_force", "EQUATIONS", "SCHEMES", "mass_ratio"]

#: The historical names of the three axial forces (``"22"`` = ``"thesis"``, ``"20"`` =
#: ``"eq20"``, ``"exact_tension"`` = ``"exact"`` of :mod:`slidercrank.rod.axial`).
EQUATIONS = ("22", "20", "exact_tension")
SCHEMES = ("converged", "neubauer1963")
PI = np.pi


# -- input checks ---------------------------------------------------------------------------------
def _check_case(S, Z, r, L):
    Z = float(positive("Z", scalar("Z", Z)))
    p = RodProblem(S=S, Z=Z, r=r, L=L)
    return p.S, p.Z, p.r, p.L


def _check_dtheta(dtheta_deg, revolutions):
    d = float(positive("dtheta_deg", scalar("dtheta_deg", dtheta_deg)))
    if d > 10:
        raise ValueError(f"dtheta_deg must lie in (0, 10], got {d!r}")
    span = 360.0 * revolutions
    steps = int(round(span / d))
    if abs(steps * d - span) > 1e-9 * span:
        raise ValueError(f"dtheta_deg must divide 360 * revolutions exactly, got {d!r}")
    return d, steps


def mass_ratio(Z, r, L):
    """Piston-to-rod mass ratio ``M4/M3 = Z L/r - 1`` from ``Z = (1 + M4/M3) r/L`` (40).

    Parameters
    ----------
    Z : float
        Mechanism parameter (dimensionless), ``Z >= r/L`` (a piston of non-negative mass).
    r, L : float
        Crank and rod length (same unit), ``0 < r < L``.
    """
    Z = float(positive("Z", scalar("Z", Z)))
    return RodProblem(S=1.0, Z=Z, r=r, L=L).require_piston()


def axial_force(x, theta, Z, r, L, equation="20"):
    """Axial (tensile) force along the rod, ``N / (m3 omega^2 L^2)`` (dimensionless).

    ``N(x, theta) = -Rx(theta) + INT_0^x m3 alpha dxi``; ``Rx = -K cos(theta)`` for
    ``"22"`` and ``"20"`` (``"22"`` also drops the integral), the exact rigid-body pin force for
    ``"exact_tension"`` (:func:`slidercrank.rod.axial.tension`).  At ``x = 0`` equations (20)
    and (22) give ``Z cos(theta)``.

    Parameters
    ----------
    x : array_like
        Position along the rod from the crank pin, ``0 <= x <= L`` (length unit).
    theta : array_like
        Crank angle (rad), broadcast against ``x``.
    Z : float
        Mechanism parameter (40), > 0.
    r, L : float
        Crank and rod length (same unit as ``x``), ``0 < r < L``.
    equation : str
        ``"22"``, ``"20"``, ``"exact_tension"`` (or any name of
        :data:`slidercrank.rod.axial.NAMES`).

    Returns
    -------
    numpy.ndarray
        ``N/(m3 omega^2 L^2)``, positive in tension.
    """
    model = _axial.resolve(equation, "equation")
    Z = float(positive("Z", scalar("Z", Z)))
    mech = SliderCrank(r, L)
    x = mech._check_x(x)
    theta = finite("theta", theta)
    broadcast(x=x, theta=theta)
    if model.exact_pin_force:
        RodProblem(S=1.0, Z=Z, r=mech.r, L=mech.L).require_piston()
    T0, T1, T2 = model._coefficients(theta, Z, mech.r, mech.L)
    s = x / mech.L
    return T0 + T1 * s + T2 * s**2


# -- result ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class BeamSolution:
    """Transverse vibration ``w(x, theta)`` of the rod.

    Attributes
    ----------
    theta : numpy.ndarray
        Crank angles (rad), ``(nt,)``, from 0.
    x : numpy.ndarray
        Positions along the rod (length unit), ``(intervals + 1,)``, ends included.
    w : numpy.ndarray
        Deflection (length unit), ``(nt, intervals + 1)``.
    S, Z, r, L : float
        The case.
    equation, scheme : str
        As passed to :func:`solve_beam`.
    intervals : int
        Space intervals of the output grid (and of the 1963 scheme).
    dtheta_deg : float
        Crank-angle step (deg).
    modes : int
        Sine functions of the Galerkin solution (0 for the 1963 scheme).
    revolutions : int
        Crank revolutions.
    axial_force : str
        Canonical name of the axial-force model (:mod:`slidercrank.rod.axial`).
    """

    theta: np.ndarray
    x: np.ndarray
    w: np.ndarray
    S: float
    Z: float
    r: float
    L: float
    equation: str
    scheme: str
    intervals: int
    dtheta_deg: float
    modes: int = 0
    revolutions: int = 0
    axial_force: str = ""

    def __post_init__(self):
        _own_arrays(self, ("theta", "x", "w"), float, finite=("theta", "x", "w"))
        _own_case(self)
        object.__setattr__(self, "dtheta_deg",
                           float(positive("dtheta_deg", scalar("dtheta_deg", self.dtheta_deg))))
        choice("equation", self.equation, EQUATIONS + _axial.NAMES)
        choice("scheme", self.scheme, SCHEMES)
        choice("axial_force", self.axial_force, ("",) + _axial.NAMES)
        integer_at_least("intervals", self.intervals, 1)
        integer_at_least("modes", self.modes, 0)
        integer_at_least("revolutions", self.revolutions, 0)
        if self.x.shape != (self.intervals + 1,):
            raise ValueError(f"x must hold intervals + 1 = {self.intervals + 1} positions, got shape "
                             f"{self.x.shape}")
        if self.w.shape != (self.theta.size, self.x.size):
            raise ValueError(f"w must have the shape (theta.size, x.size) = "
                             f"{(self.theta.size, self.x.size)}, got {self.w.shape}")

    @property
    def theta_deg(self) -> np.ndarray:
        """Crank angles in degrees."""
        return np.degrees(self.theta)

    @property
    def midspan(self) -> np.ndarray:
        """Deflection at ``x = L/2`` (length unit), ``(nt,)`` (linear interpolation between
        nodes when ``intervals`` is odd)."""
        n = self.intervals
        if n % 2 == 0:
            return self.w[:, n // 2]
        j = n // 2
        return 0.5 * (self.w[:, j] + self.w[:, j + 1])

    def peaks(self) -> pd.DataFrame:
        """Table 1's main peaks of the midspan deflection: in each revolution the largest
        positive and the largest negative value, located by a parabola through the grid
        extremum and its neighbours, sorted by crank angle.

        Returns
        -------
        pandas.DataFrame
            Columns ``revolution, kind`` ("max"/"min"), ``theta_deg``, ``w`` (length unit) and
            ``value`` (= ``w``: the column every rod solver's peaks share).
        """
        records = [dict(revolution=k, kind=kind, theta_deg=float(np.degrees(t)), w=float(v),
                        value=float(v))
                   for k, kind, t, v in _peak_records(self.theta, self.midspan)]
        return pd.DataFrame.from_records(records).sort_values("theta_deg").reset_index(drop=True)

    def to_frame(self) -> pd.DataFrame:
        """Midspan history: columns ``theta_deg, midspan``."""
        return pd.DataFrame({"theta_deg": self.theta_deg, "midspan": self.midspan})

    def shape_frame(self, theta_deg) -> pd.DataFrame:
        """The deflection along the rod at the grid angles nearest to ``theta_deg``: columns
        ``theta_deg, x, w``."""
        want = np.atleast_1d(finite("theta_deg", theta_deg))
        if want.ndim != 1:
            raise ValueError(f"theta_deg must be one angle or a 1-D array of angles, got shape "
                             f"{want.shape}")
        lo, hi = float(self.theta_deg[0]), float(self.theta_deg[-1])
        if want.size == 0:
            raise ValueError("theta_deg must hold at least one angle, got an empty array")
        if np.any((want < lo) | (want > hi)):
            bad = want[(want < lo) | (want > hi)][0].item()
            raise ValueError(f"theta_deg must lie in the solved range [{lo!r}, {hi!r}], got {bad!r}")
        idx = np.abs(self.theta_deg[None, :] - want[:, None]).argmin(axis=1)
        return pd.DataFrame({
            "theta_deg": np.repeat(self.theta_deg[idx], self.x.size),
            "x": np.tile(self.x, idx.size),
            "w": self.w[idx].ravel(),
        })


# -- the converged scheme: Galerkin sine expansion + Gauss collocation ------------------------------
_GL_A = np.array([[0.25, 0.25 - np.sqrt(3) / 6], [0.25 + np.sqrt(3) / 6, 0.25]])
_GL_C = np.array([0.5 - np.sqrt(3) / 6, 0.5 + np.sqrt(3) / 6])


def _converged(S, Z, r, L, equation, intervals, steps, k, modes):
    nq = 2 * modes + 16
    m = modes
    th0 = k * np.arange(steps)
    # stage angles of every step, (steps, 2); mass-normalised K(theta) and F(theta) by quadrature
    ts = th0[:, None] + _GL_C[None, :] * k
    model = _axial.resolve(equation, "equation")
    # y = (q, v), y' = J(t) y + b(t), J = [[0, I], [-Minv K(t), 0]]
    I = np.eye(m)
    q = np.zeros((steps + 1, m))
    v = np.zeros(m)
    a11, a12, a21, a22 = _GL_A.ravel()
    # stage unknowns Q_i, V_i:  Q_i = q + k sum_j a_ij V_j,  V_i = v + k sum_j a_ij (F_j - K_j Q_j)
    # eliminate V: V_i = (Q_i - q)-linear -> solve for Q = (Q1, Q2) only (2m unknowns)
    # Q_i - q - k sum_j a_ij v = k^2 sum_j sum_l a_ij a_jl (F_l - K_l Q_l)
    A2 = k * k * (_GL_A @ _GL_A)
    c1, c2 = k * (a11 + a12), k * (a21 + a22)
    # the step matrices and the forcing terms depend on the step alone: formed for a block of
    # steps at once (the same numbers as step by step); the recursion itself stays sequential
    # (and K, F pointwise in theta: a block at a time keeps the arrays small)
    block = max(16, 65536 // (m * m))
    for s0 in range(0, steps, block):
        s1 = min(steps, s0 + block)
        Kt, _, MF = _core(S, Z, r, L, 0.0, model, np.arange(1, m + 1), ts[s0:s1], nq=nq)
        K1b, K2b = Kt[:, 0], Kt[:, 1]
        big = np.empty((s1 - s0, 2 * m, 2 * m))
        big[:, :m, :m] = I + A2[0, 0] * K1b
        big[:, :m, m:] = A2[0, 1] * K2b
        big[:, m:, :m] = A2[1, 0] * K1b
        big[:, m:, m:] = I + A2[1, 1] * K2b
        F1, F2 = MF[:, 0], MF[:, 1]
        G00, G01, G10, G11 = A2[0, 0] * F1, A2[0, 1] * F2, A2[1, 0] * F1, A2[1, 1] * F2
        rhs = np.empty(2 * m)
        r1, r2 = rhs[:m], rhs[m:]
        for i, s in enumerate(range(s0, s1)):
            qs = q[s]
            np.add(qs, c1 * v, out=r1)
            r1 += G00[i]
            r1 += G01[i]
            np.add(qs, c2 * v, out=r2)
            r2 += G10[i]
            r2 += G11[i]
            Q = np.linalg.solve(big[i], rhs)
            acc1, acc2 = F1[i] - K1b[i] @ Q[:m], F2[i] - K2b[i] @ Q[m:]
            V1 = v + k * (a11 * acc1 + a12 * acc2)
            V2 = v + k * (a21 * acc1 + a22 * acc2)
            q[s + 1] = qs + 0.5 * k * (V1 + V2)
            v = v + 0.5 * k * (acc1 + acc2)
    xg = np.linspace(0.0, L, intervals + 1)
    return q @ np.sin(np.outer(PI * np.arange(1, m + 1) / L, xg)), q


# -- public solver --------------------------------------------------------------------------------
def solve_beam(S, Z, r, L, equation="22", scheme="converged", intervals=50, dtheta_deg=0.5,
               revolutions=2, modes=16):
    """Solve the rod equation (22), (20) or the exact-tension equation from rest.

    Parameters
    ----------
    S : float
        Speed parameter ``E I/(M3 omega^2 L^3)`` (39), > 0.
    Z : float
        Mechanism parameter ``(1 + M4/M3) r/L`` (40), > 0 (``>= r/L`` for
        ``"exact_tension"``, which needs ``M4/M3 = Z L/r - 1 >= 0``).
    r, L : float
        Crank and rod length (in, or any length unit: ``w`` comes out in it), ``0 < r < L``.
    equation : {"22", "20", "exact_tension"} or any name of :data:`slidercrank.rod.axial.NAMES`
        The axial force in the rod: ``K cos(theta)`` (22); plus the rod's axial inertia
        ``INT_0^x m3 alpha`` (20); or the exact rigid-body pin force plus the axial inertia
        (also ``"pin"``: the exact pin force, uniform).
    scheme : {"converged", "neubauer1963"}
        Galerkin sine expansion with Gauss collocation in time, or the thesis's recursion (46).
    intervals : int
        Space intervals, >= 4: of the 1963 grid, or of the output grid of ``"converged"``.
    dtheta_deg : float
        Crank-angle step (deg), in (0, 10], dividing ``360 * revolutions``.
    revolutions : int
        Crank revolutions, >= 1.
    modes : int
        Sine functions of the Galerkin solution (``"converged"`` only), >= 1.

    Returns
    -------
    BeamSolution
        ``theta`` (rad), ``x``, ``w`` of shape ``(theta.size, intervals + 1)``, ``midspan``.
    """
    S, Z, r, L = _check_case(S, Z, r, L)
    return _solve(RodProblem(S=S, Z=Z, r=r, L=L), equation, scheme, intervals, dtheta_deg,
                  revolutions, modes, "equation")


def solve(problem, axial_force="thesis", scheme="converged", intervals=50, dtheta_deg=0.5,
          revolutions=2, modes=16):
    """:func:`solve_beam` for a :class:`~slidercrank.rod.model.RodProblem` (its ``eta`` is not
    used: the beam schemes are undamped).

    Parameters
    ----------
    problem : RodProblem
        The case (``Z >= r/L`` for the exact axial-force models).
    axial_force : str
        A name of :data:`slidercrank.rod.axial.NAMES`.
    scheme, intervals, dtheta_deg, revolutions, modes
        As in :func:`solve_beam`.

    Returns
    -------
    BeamSolution
    """
    if not isinstance(problem, RodProblem):
        raise ValueError(f"problem must be a RodProblem, got {type(problem).__name__}")
    return _solve(problem, axial_force, scheme, intervals, dtheta_deg, revolutions, modes,
                  "axial_force")


def _solve(p, *options):
    with overflow_is_error(S=p.S, Z=p.Z, r=p.r, L=p.L):
        return _solve_case(p, *options)


def _solve_case(p, equation, scheme, intervals, dtheta_deg, revolutions, modes, parameter):
    S, Z, r, L = p.S, p.Z, p.r, p.L
    model = _axial.resolve(equation, parameter)
    scheme = choice("scheme", scheme, SCHEMES)
    intervals = integer_at_least("intervals", intervals, 4)
    revolutions = integer_at_least("revolutions", revolutions, 1)
    modes = integer_at_least("modes", modes, 1)
    d, steps = _check_dtheta(dtheta_deg, revolutions)
    if model.exact_pin_force:
        p.require_piston()
    k = np.radians(d)
    theta = k * np.arange(steps + 1)
    x = np.linspace(0.0, L, intervals + 1)
    if scheme == "neubauer1963":
        w = _neubauer1963(S, Z, r, L, equation, intervals, steps, k)
        modes = 0
    else:
        w, _ = _converged(S, Z, r, L, equation, intervals, steps, k, modes)
    return BeamSolution(theta=theta, x=x, w=w, S=S, Z=Z, r=r, L=L, equation=equation,
                        scheme=scheme, intervals=intervals, dtheta_deg=d, modes=modes,
                        revolutions=revolutions, axial_force=model.name)
