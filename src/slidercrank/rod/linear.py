"""Linear Galerkin models of the rod, one per axial-force model, integrated by RK4.

``EI w'''' + m3 wddot - (N(x, t) w')' = -m3 beta`` (pinned ends, the linear theory's start
``w = wdot = 0`` at ``theta = 0``), projected on ``sin(j pi x/L)``, ``j = 1..modes``
(:mod:`slidercrank.rod.galerkin`, every projection by 32-point Gauss-Legendre quadrature), and
integrated in ``theta`` by classical RK4 at a fixed step:

``q_i'' + pi^4 i^4 S q_i + SUM_j (2/(m3 L omega^2)) INT_0^L N phi_i' phi_j' dx q_j = F_i``.

With ``axial_force="thesis"`` and one mode this is the thesis's first modal equation (37');
``"eq20"`` is the sine-series form of (20); ``"pin"`` puts the exact rigid-body pin force
``-Rx`` (uniform) in place of ``K cos(theta)``; ``"exact"`` uses the exact rigid-body axial
force of :func:`slidercrank.rod.axial.rigid_axial_force`, the best linear model.  Any name of
:data:`slidercrank.rod.axial.NAMES` is accepted (the multibody chapter's ``"K"``,
``"K_inertia"`` included).

Units: in (or the length unit of ``r`` and ``L``); theta in rad.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .._validate import (choice, flag, in_range, integer_at_least, overflow_is_error, positive,
                         scalar)
from ..floquet import core as floquet
from ..numerics.peaks import main_peaks
from . import axial as _axial
from .galerkin import _bending, _core, _first_order, mode_numbers
from .model import RodProblem, _own_arrays, _own_case

__all__ = ["linear_response", "solve", "floquet_multipliers", "LinearResult", "H_OMEGA_MAX"]

PI = np.pi
#: Gauss-Legendre points of the projections.
NQ = 32
#: Largest ``h Omega`` allowed in the RK4 integration (RK4 is stable up to 2.83; 0.5 keeps the
#: highest Galerkin mode accurate to ~1e-4 per period).
H_OMEGA_MAX = 0.5
#: Most RK4 steps one call integrates (beyond it: a ValueError naming the case, not an array
#: too large for memory).
MAX_STEPS = 10**7


@dataclass(frozen=True)
class LinearResult:
    """Galerkin solution of the linear transverse equation.

    Attributes
    ----------
    S, Z, r, L : float
        The case (r, L in in).
    axial_force : str
        The axial-force name as passed (see :mod:`slidercrank.rod.axial`).
    modes : int
        Number of sine modes.
    centripetal : bool
        Whether the term ``-m3 phidot^2 w`` (dropped by assumption 6 of the thesis) is kept.
    theta : numpy.ndarray
        Crank angles (rad).
    q : numpy.ndarray
        Modal amplitudes (in), shape ``(modes, theta.size)``.
    midspan : numpy.ndarray
        ``w(L/2, theta) = SUM_j q_j sin(j pi/2)`` (in).
    dtheta_deg : float
        Output step (deg); ``substeps`` RK4 steps per output step.
    substeps : int
        RK4 steps per output step.
    """

    S: float
    Z: float
    r: float
    L: float
    axial_force: str
    modes: int
    centripetal: bool
    theta: np.ndarray
    q: np.ndarray
    midspan: np.ndarray
    dtheta_deg: float = float("nan")
    substeps: int = 1

    def __post_init__(self):
        _own_arrays(self, ("theta", "q", "midspan"), float, finite=("theta", "q", "midspan"))
        _own_case(self)
        choice("axial_force", self.axial_force, _axial.NAMES)
        integer_at_least("modes", self.modes, 1)
        integer_at_least("substeps", self.substeps, 1)
        flag("centripetal", self.centripetal)
        d = self.dtheta_deg
        if not (isinstance(d, float) and np.isnan(d)):       # NaN: not recorded
            object.__setattr__(self, "dtheta_deg", float(positive("dtheta_deg", scalar("dtheta_deg", d))))
        if self.q.shape != (self.modes, self.theta.size):
            raise ValueError(f"q must have the shape (modes, theta.size) = {(self.modes, self.theta.size)}, "
                             f"got {self.q.shape}")
        if self.midspan.shape != self.theta.shape:
            raise ValueError(f"midspan must have the shape of theta {self.theta.shape}, got "
                             f"{self.midspan.shape}")

    @property
    def theta_deg(self) -> np.ndarray:
        """Crank angles in degrees."""
        return np.degrees(self.theta)

    def peaks(self) -> pd.DataFrame:
        """Main peaks of the midspan deflection
        (:func:`slidercrank.numerics.peaks.main_peaks`): columns ``revolution, kind,
        theta_deg, value``."""
        return main_peaks(self.theta, self.midspan)

    def to_frame(self) -> pd.DataFrame:
        """``theta_deg``, ``midspan`` and ``q1 .. q<modes>``, one row per crank angle."""
        d = {"theta_deg": np.degrees(self.theta), "midspan": self.midspan}
        d.update({f"q{j + 1}": self.q[j] for j in range(self.modes)})
        return pd.DataFrame(d)


# -- unchecked cores ----------------------------------------------------------------------------
def _linear_coefficients(theta, S, Z, r, L, axial_force, modes, centripetal, nq=NQ):
    """Stiffness ``A(theta)`` (nt, modes, modes) with ``q'' = F - A q`` and forces ``F``
    (nt, modes), from :mod:`slidercrank.rod.galerkin` (quadrature projections)."""
    model = _axial.resolve(axial_force)
    K, _, F = _core(S, Z, r, L, 0.0, model, np.arange(1, modes + 1), theta, "varying",
                    centripetal, nq)
    return K, F


def _substeps(h, S, Z, r, L, axial_force, modes, centripetal):
    """RK4 substeps per output step so that ``h Omega_max <= H_OMEGA_MAX``.

    ``Omega_max^2`` is the largest eigenvalue of the stiffness over a revolution (sampled every
    2.5 deg); without this, many modes at a large ``S`` would make RK4 blow up.
    """
    A, _ = _linear_coefficients(np.linspace(0, 2 * PI, 145), S, Z, r, L, axial_force, modes,
                                centripetal)
    om = np.sqrt(max(float(np.max(np.linalg.eigvalsh(0.5 * (A + A.transpose(0, 2, 1))))), 0.0))
    need = h * om / H_OMEGA_MAX
    if not need <= MAX_STEPS:
        raise ValueError(f"S = {S!r}, Z = {Z!r} with {modes} modes need {need:.3g} RK4 substeps per "
                         f"output step (h Omega <= {H_OMEGA_MAX}), more than {MAX_STEPS}")
    return max(1, int(np.ceil(need)))


def _check_steps(nsteps, **case):
    if nsteps > MAX_STEPS:
        shown = ", ".join(f"{k} = {v!r}" for k, v in case.items())
        raise ValueError(f"{shown} need {nsteps} RK4 steps, more than {MAX_STEPS}")


def _problem(S, Z, r, L):
    """Public-boundary validation of a scalar case: a RodProblem with a piston (Z >= r/L)."""
    p = RodProblem(S=S, Z=Z, r=r, L=L)
    in_range("Z", p.Z, lo=p.lam, hi=np.inf, lo_open=False, hi_open=True)
    return p


def _steps(revolutions, dtheta_deg):
    """Validated revolutions and the number of output steps."""
    revolutions = float(positive("revolutions", scalar("revolutions", revolutions)))
    nout = int(round(revolutions * 360.0 / dtheta_deg))
    _check_steps(nout, revolutions=revolutions, dtheta_deg=dtheta_deg)
    if nout < 1:
        raise ValueError(f"revolutions must cover at least one step of dtheta_deg = {dtheta_deg!r} "
                         f"deg, got {revolutions!r}")
    return revolutions, nout


def _options(axial_force, modes, centripetal, dtheta_deg):
    model = _axial.resolve(axial_force)
    m = mode_numbers(integer_at_least("modes", modes, 1)).size
    centripetal = flag("centripetal", centripetal)
    dtheta_deg = float(in_range("dtheta_deg", scalar("dtheta_deg", dtheta_deg), lo=0.0, hi=5.0, lo_open=True))
    return model, m, bool(centripetal), dtheta_deg


# -- public -------------------------------------------------------------------------------------
def linear_response(S, Z, r, L, axial_force="exact", modes=3, centripetal=False,
                    revolutions=2, dtheta_deg=0.25):
    """Linear transverse vibration of the rod from the linear theory's start state.

    Solves the Galerkin system of the module docstring by classical RK4 (coefficients on the
    step and midpoint grid evaluated in one vectorised call).

    Parameters
    ----------
    S : float
        Speed parameter (39), > 0.
    Z : float
        Mechanism parameter (40), >= r/L.
    r, L : float
        Crank and rod length (in), ``0 < r < L``.
    axial_force : str, optional
        Axial-force model, a name of :data:`slidercrank.rod.axial.NAMES` (default
        ``"exact"``).
    modes : int, optional
        Number of sine modes, >= 1 (3 converges the midspan deflection to ~1e-5 in at the
        thesis's cases; the even modes are forced by ``G``).
    centripetal : bool, optional
        Keep the linear term ``-m3 phidot^2 w`` of the transverse acceleration that the thesis
        drops (its assumption 6).
    revolutions : float, optional
        Crank revolutions to integrate, > 0.
    dtheta_deg : float, optional
        Output grid and RK4 step (deg), in (0, 5]; the step is subdivided automatically where
        the highest mode needs it (``h Omega_max <= 0.5``).

    Returns
    -------
    LinearResult
    """
    p = _problem(S, Z, r, L)
    model, modes, centripetal, dtheta_deg = _options(axial_force, modes, centripetal, dtheta_deg)
    revolutions, nout = _steps(revolutions, dtheta_deg)
    return _linear_response(p, model, axial_force, modes, centripetal, revolutions, nout)


def solve(problem, axial_force="exact", modes=3, centripetal=False, revolutions=2,
          dtheta_deg=0.25):
    """:func:`linear_response` for a :class:`~slidercrank.rod.model.RodProblem` (undamped: its
    ``eta`` is not used).  ``Z >= r/L`` is needed only by the exact axial-force models.

    Returns
    -------
    LinearResult
    """
    if not isinstance(problem, RodProblem):
        raise ValueError(f"problem must be a RodProblem, got {type(problem).__name__}")
    model, modes, centripetal, dtheta_deg = _options(axial_force, modes, centripetal, dtheta_deg)
    if model.exact_pin_force:
        problem.require_piston()
    revolutions, nout = _steps(revolutions, dtheta_deg)
    return _linear_response(problem, model, axial_force, modes, centripetal, revolutions, nout)


#: RK4 steps whose affine maps are formed together (bounds the memory of many modes).
_CHUNK = 2048


def _rk4_matrix(A, F, idx, m):
    """``[[0, I, 0], [-A, 0, F], [0, 0, 0]]`` at the coefficient rows ``idx``: the linear
    equation ``q'' = F - A q`` as ``y' = M y`` for ``y = (q, v, 1)``."""
    M = np.zeros((idx.size, 2 * m + 1, 2 * m + 1))
    M[:, :m, m:2 * m] = np.eye(m)
    M[:, m:2 * m, :m] = -A[idx]
    M[:, m:2 * m, -1] = F[idx]
    return M


def _linear_response(p, *options):
    with overflow_is_error(S=p.S, Z=p.Z, r=p.r, L=p.L):
        return _linear_case(p, *options)


def _linear_case(p, model, name, modes, centripetal, revolutions, nout):
    S, Z, r, L = p.S, p.Z, p.r, p.L
    H = revolutions * 2 * PI / nout
    sub = _substeps(H, S, Z, r, L, model, modes, centripetal)
    nsteps = nout * sub
    _check_steps(nsteps, revolutions=revolutions, S=S, Z=Z)
    h = H / sub
    half = np.arange(2 * nsteps + 1) * (h / 2)          # grid and midpoints for RK4
    A, F = _linear_coefficients(half, S, Z, r, L, model, modes, centripetal)
    m = modes
    n = 2 * m + 1                                  # the affine state y = (q, v, 1)
    y = np.zeros(n)
    y[-1] = 1.0
    Q = np.empty((nout + 1, m))
    Q[0] = 0.0
    # RK4 of the linear equation is an affine map per step, y_{k+1} = T_k y_k: the maps of a
    # chunk of steps are formed at once (batched products), then applied in turn
    for k0 in range(0, nsteps, _CHUNK):
        ks = np.arange(k0, min(nsteps, k0 + _CHUNK))
        M0, M1, M2 = (_rk4_matrix(A, F, j, m) for j in (2 * ks, 2 * ks + 1, 2 * ks + 2))
        eye = np.broadcast_to(np.eye(n), M0.shape)
        K2 = M1 @ (eye + 0.5 * h * M0)
        K3 = M1 @ (eye + 0.5 * h * K2)
        K4 = M2 @ (eye + h * K3)
        T = eye + h / 6 * (M0 + 2 * K2 + 2 * K3 + K4)
        for j, k in enumerate(ks):
            y = T[j] @ y
            if (k + 1) % sub == 0:
                Q[(k + 1) // sub] = y[:m]
    theta = half[:: 2 * sub]
    jj = np.arange(1, modes + 1)
    midspan = Q @ np.sin(jj * PI / 2)
    return LinearResult(S=S, Z=Z, r=r, L=L, axial_force=name, modes=modes,
                        centripetal=centripetal, theta=theta, q=Q.T.copy(), midspan=midspan,
                        dtheta_deg=360.0 * revolutions / nout, substeps=sub)


def floquet_multipliers(S, Z, r, L, axial_force="exact", modes=1, centripetal=False,
                        dtheta_deg=0.25):
    """Floquet multipliers over one crank revolution of the homogeneous linear equation.

    The monodromy matrix of ``q'' + A(theta) q = 0`` (the left side of
    :func:`linear_response`), propagated by the same RK4 scheme
    (:func:`slidercrank.floquet.core.monodromy_rk4`); vectorised over ``S``.  A multiplier of
    modulus > 1 means parametric instability (growth by that factor per revolution); with no
    damping the multipliers of a stable case lie on the unit circle.

    Parameters
    ----------
    S : float or array_like
        Speed parameter(s) (39), > 0; a 1-D array gives one row per value.
    Z, r, L, axial_force, modes, centripetal, dtheta_deg :
        As in :func:`linear_response` (scalars).

    Returns
    -------
    numpy.ndarray
        Complex multipliers, shape ``S.shape + (2 modes,)``, sorted by decreasing modulus.
    """
    S_arr = positive("S", S)
    p = _problem(float(np.max(S_arr)), Z, r, L)
    model, m, centripetal, dtheta_deg = _options(axial_force, modes, centripetal, dtheta_deg)
    with overflow_is_error(S=S, Z=p.Z, r=p.r, L=p.L):
        return _multipliers(S_arr, p, model, m, centripetal, dtheta_deg)


def _multipliers(S_arr, p, model, m, centripetal, dtheta_deg):
    nout = int(round(360.0 / dtheta_deg))
    sub = _substeps(2 * PI / nout, p.S, p.Z, p.r, p.L, model, m, centripetal)
    nsteps = nout * sub
    _check_steps(nsteps, S=float(np.max(S_arr)), Z=p.Z)
    h = 2 * PI / nsteps
    half = np.arange(2 * nsteps + 1) * (h / 2)
    # the stiffness without the S term (S enters only the diagonal pi^4 j^4 S): at S = 0
    K0, _ = _linear_coefficients(half, 0.0, p.Z, p.r, p.L, model, m, centripetal)
    Sf = S_arr.ravel()
    jj = np.arange(1, m + 1)
    K = K0[None] + _bending(jj, Sf[:, None])[:, None, None, :] * np.eye(m)
    A, _ = _first_order(K, np.zeros_like(K), np.zeros(K.shape[:-1]))
    M = floquet.monodromy_rk4(A, h)
    return floquet.multipliers(M).reshape(S_arr.shape + (2 * m,))

