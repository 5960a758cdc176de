"""Hermite cubic finite elements for the transverse vibration of the connecting rod, integrated
in time by Newmark's average-acceleration rule: a solver of a different kind from the sine
Galerkin solution of :mod:`slidercrank.rod.beam` and the modal sum of :mod:`slidercrank.rod.modal`.

The equation (Neubauer 1963, eqs 20 and 22, with the axial force of the model chosen), divided
by ``m3 omega^2`` and written with the crank angle ``theta = omega t`` as time (dots:
d/dtheta, primes: d/dx)::

    S L^4 w'''' + w.. - k^2 (w..)'' - (tau w')' = -beta/omega^2 ,   tau = N/(m3 omega^2)

on ``0 <= x <= L``, pinned ends (``w = w'' = 0``), starting straight and at rest.  ``S`` is the
speed parameter (39), ``N(x, theta)`` the axial (tensile) force of the rod of the chosen
model, ``beta`` the rigid-body transverse acceleration (4a') from
:mod:`slidercrank.mechanism.kinematics`, and ``k`` the radius of gyration of the section:
``k = 0`` is the Euler-Bernoulli rod of the thesis, ``k > 0`` adds the rotary inertia of the
sections (a Rayleigh beam, as in Badlani & Kleinhenz 1979).  The rotation of the rigid rod
loads the sections with a moment that is uniform along the rod; in the weak form it meets the
pinned ends only and does no work, so the load is ``-beta`` alone.

Axial-force models (``axial``, from the registry :mod:`slidercrank.rod.axial`):

* ``"thesis"``: ``N = K cos(theta)``, ``K = (M3 + M4) r omega^2`` (eqs 17, 18): equation (22);
* ``"eq20"``: the same end force plus the rod's axial inertia ``INT_0^x m3 alpha``: equation (20);
* ``"pin"``: the exact rigid-body pin force (13') without the axial inertia;
* ``"exact"``: the exact pin force plus the axial inertia.

Space: ``elements`` equal Hermite cubic elements with the nodal deflection and slope as
unknowns (``w = 0`` imposed at both ends, the slopes free: ``w'' = 0`` is the natural
condition).  Every element integral (mass, rotary mass, bending, the geometric stiffness of
``tau`` and the load) is computed by 4-point Gauss-Legendre quadrature, exact for the
polynomial tension of all four models.  Time: the average-acceleration (trapezoidal) Newmark
rule, implicit, second order, unconditionally stable for positive stiffness; each step is one
banded LU solve of ``M + (h^2/4) K(theta)`` (7 diagonals).  Because the rule is symmetric its
global error expands in even powers of the step, so two runs at ``N`` and ``2N`` steps per
revolution combine (Richardson) into a fourth-order answer.  Peaks are located on the quintic
Hermite interpolant of ``w, w., w..`` at midspan.

Units: lengths in any unit (the thesis: inch), ``w`` comes out in the unit of ``r`` and ``L``.
"""
from __future__ import annotations

import inspect
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.linalg import lapack

from .._validate import broadcast, choice, finite, flag, integer_at_least, positive, scalar
from ..mechanism.kinematics import check_crank, SliderCrank
from . import axial as axial_models
from . import beam
from .model import RodProblem
from .fem_assembly import _KL, _band_index, _free_index, _to_band, check_gyration, fem_matrices

__all__ = ["AXIAL_MODELS", "GALERKIN_EQUATION", "FEMSolution", "solve", "solve_fem", "tension"]

PI = np.pi
#: The axial-force models, in the order of the chapter.
AXIAL_MODELS = ("thesis", "eq20", "pin", "exact")
#: The same model's name in :func:`slidercrank.rod.beam.solve_beam` (``"pin"`` has none there).
GALERKIN_EQUATION = {"thesis": "22", "eq20": "20", "exact": "exact_tension"}


# -- input checks ---------------------------------------------------------------------------------
def _check_case(S, Z, r, L):
    S = float(positive("S", scalar("S", S)))
    Z = float(positive("Z", scalar("Z", Z)))
    r = float(positive("r", scalar("r", r)))
    L = float(positive("L", scalar("L", L)))
    check_crank(r, L)
    return S, Z, r, L





def _check_axial(axial, Z, r, L):
    model = axial_models.resolve(axial, parameter="axial")
    if model.exact_pin_force:
        beam.mass_ratio(Z, r, L)          # the exact pin force needs M4/M3 = Z L/r - 1 >= 0
    return model.name


# -- the axial force ------------------------------------------------------------------------------
def tension(x, theta, Z, r, L, axial="thesis"):
    """Axial (tensile) force of the model ``axial``, ``N/(m3 omega^2 L^2)`` (dimensionless):
    :func:`slidercrank.rod.axial.tension` of the model registry.

    Parameters
    ----------
    x : array_like
        Position from the crank pin (length unit), ``0 <= x <= L``.
    theta : array_like
        Crank angle (rad), broadcast against ``x``.
    Z : float
        Mechanism parameter (40), > 0 (``>= r/L`` for ``"pin"`` and ``"exact"``).
    r, L : float
        Crank and rod length (same unit as ``x``), ``0 < r < L``.
    axial : {"thesis", "eq20", "pin", "exact"}
        The axial-force model (the registry's old names are accepted too).

    Returns
    -------
    numpy.ndarray
        ``N/(m3 omega^2 L^2)``, positive in tension.
    """
    Z, r, L = (float(positive(n, scalar(n, v))) for n, v in (("Z", Z), ("r", r), ("L", L)))
    check_crank(r, L)
    name = _check_axial(axial, Z, r, L)
    broadcast(x=finite("x", x), theta=finite("theta", theta))
    return axial_models.tension(x, theta, Z, r, L, axial_force=name)


# -- result ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class FEMSolution:
    """Transverse vibration of the rod by Hermite elements and Newmark's rule.

    Attributes
    ----------
    theta : numpy.ndarray
        Crank angles (rad), ``(nt,)``, from 0.
    x : numpy.ndarray
        Node positions (length unit), ``(elements + 1,)``.
    w : numpy.ndarray
        Nodal deflections (length unit), ``(nt, elements + 1)``, zero at both ends.
    midspan_rate, midspan_accel : numpy.ndarray
        ``dw/dtheta`` and ``d2w/dtheta2`` at ``x = L/2`` (length unit per rad, per rad^2).
    S, Z, r, L : float
        The case.
    axial : str
        Axial-force model.
    elements, steps_per_rev, revolutions : int
        Resolution and span; with ``richardson`` the run at ``2 steps_per_rev`` was combined
        with this one and the output is on the coarse grid.
    radius_of_gyration : float
        ``k`` (length unit); 0 without rotary inertia.
    richardson : bool
        Whether the output is the Richardson combination of two step sizes.
    integrator : str
        ``"newmark-average-acceleration"``.
    """

    theta: np.ndarray
    x: np.ndarray
    w: np.ndarray
    midspan_rate: np.ndarray
    midspan_accel: np.ndarray
    S: float
    Z: float
    r: float
    L: float
    axial: str
    elements: int
    steps_per_rev: int
    revolutions: int
    radius_of_gyration: float
    richardson: bool
    integrator: str = "newmark-average-acceleration"

    @property
    def theta_deg(self) -> np.ndarray:
        """Crank angles in degrees."""
        return np.degrees(self.theta)

    @property
    def midspan(self) -> np.ndarray:
        """``w(L/2, theta)`` (length unit), ``(nt,)``."""
        return self.w[:, self.elements // 2]

    def peaks(self) -> pd.DataFrame:
        """Table 1's main peaks of the midspan deflection: in each revolution the largest
        positive and the largest negative value, located on the quintic Hermite interpolant of
        ``w, dw/dtheta, d2w/dtheta2`` between steps.

        Returns
        -------
        pandas.DataFrame
            Columns ``revolution, kind`` ("max"/"min"), ``theta_deg``, ``value`` (length unit),
            sorted by angle.
        """
        rec = [dict(revolution=k, kind=kind, theta_deg=float(np.degrees(t)), value=float(v))
               for k, kind, t, v in _quintic_peaks(self.theta, self.midspan, self.midspan_rate,
                                                  self.midspan_accel)]
        return pd.DataFrame.from_records(rec).sort_values("theta_deg").reset_index(drop=True)

    def to_frame(self) -> pd.DataFrame:
        """Midspan history: columns ``theta_deg, midspan`` (length unit)."""
        return pd.DataFrame({"theta_deg": self.theta_deg, "midspan": self.midspan})


# Quintic Hermite on [0, 1]: p(s) = sum c_j s^j from p, p', p'' at both ends (derivatives in s).
_H5 = np.linalg.inv(np.array([
    [1, 0, 0, 0, 0, 0], [0, 1, 0, 0, 0, 0], [0, 0, 2, 0, 0, 0],
    [1, 1, 1, 1, 1, 1], [0, 1, 2, 3, 4, 5], [0, 0, 2, 6, 12, 20]], dtype=float))


def _quintic_extremum(y, v, a, theta, j, sign):
    """Best ``sign * p`` on the intervals next to grid point ``j``: (theta, value)."""
    best_t, best_v = float(theta[j]), float(y[j])
    for i in (j - 1, j):
        if i < 0 or i + 1 >= y.size:
            continue
        h = theta[i + 1] - theta[i]
        c = _H5 @ np.array([y[i], h * v[i], h * h * a[i], y[i + 1], h * v[i + 1], h * h * a[i + 1]])
        dc = c[1:] * np.arange(1, 6)
        roots = np.roots(dc[::-1])
        for s in roots[np.abs(roots.imag) < 1e-9].real:
            if 0.0 <= s <= 1.0:
                val = np.polyval(c[::-1], s)
                if sign * val > sign * best_v:
                    best_t, best_v = float(theta[i] + s * h), float(val)
    return best_t, best_v


def _quintic_peaks(theta, y, v, a):
    rev = np.floor(theta / (2 * PI) + 1e-9).astype(int)
    nrev = max(int(np.ceil(theta[-1] / (2 * PI) - 1e-9)), 1)
    rev = np.minimum(rev, nrev - 1)
    out = []
    for k in range(nrev):
        idx = np.flatnonzero(rev == k)
        for kind, sign in (("max", 1.0), ("min", -1.0)):
            j = idx[np.argmax(sign * y[idx])]
            t, val = _quintic_extremum(y, v, a, theta, j, sign)
            out.append((k + 1, kind, t, val))
    return out


# -- the integrator -------------------------------------------------------------------------------
def _newmark(S, Z, r, L, axial, mats, k, steps, h, dense=False):
    """Average-acceleration Newmark from rest: nodal w, and q, q., q.. at midspan."""
    n = 2 * mats.elements
    Mt = mats.M + k**2 * mats.Mr
    Kb = S * L**4 * mats.Kb
    theta = h * np.arange(steps + 1)
    tau = L**2 * tension(mats.x_gauss[None, :], theta[:, None], Z, r, L, axial)   # length^2
    mech = SliderCrank(r, L)
    g0 = -mech.transverse_acceleration(0.0, theta, 1.0)            # -beta/omega^2 at x = 0
    gL = -mech.transverse_acceleration(L, theta, 1.0)
    F = np.outer(g0, mats.P0) + np.outer((gL - g0) / L, mats.P1)
    q = np.zeros((steps + 1, n))
    v = np.zeros(n)
    a = np.linalg.solve(Mt, F[0])
    vm = np.zeros(steps + 1)
    am = np.zeros(steps + 1)
    mid = mats.mid
    am[0] = a[mid]
    c = 0.25 * h * h
    if dense:
        GT = mats.G.T.tocsr()
        for s in range(steps):
            K = Kb + (GT @ tau[s + 1]).reshape(n, n)
            ustar = q[s] + h * v + c * a
            anew = np.linalg.solve(Mt + c * K, F[s + 1] - K @ ustar)
            q[s + 1] = ustar + c * anew
            v = v + 0.5 * h * (a + anew)
            a = anew
            vm[s + 1], am[s + 1] = v[mid], a[mid]
        return theta, q, vm, am
    brow, bcol, bpos = _band_index(n)
    base_band = _to_band(Mt + c * Kb)
    Gband = mats.G.tocsc()[:, bpos].tocsr()          # band entries only
    gbsv, = lapack.get_lapack_funcs(("gbsv",), (base_band,))
    chunk = 512
    for s0 in range(0, steps, chunk):
        s1 = min(steps, s0 + chunk)
        geo = np.asarray(Gband.T @ tau[s0 + 1: s1 + 1].T).T        # (chunk, nnz band)
        Ac = np.broadcast_to(base_band, (s1 - s0,) + base_band.shape).copy()
        Ac[:, brow, bcol] += c * geo                               # M + (h^2/4) K, banded
        for s in range(s0, s1):
            ustar = q[s] + h * v + c * a
            # (M + c K) u_new = M u* + c F  (the equation of motion at theta_(s+1))
            _, _, unew, info = gbsv(_KL, _KL, Ac[s - s0], Mt @ ustar + c * F[s + 1],
                                    overwrite_ab=1, overwrite_b=1)
            if info != 0:
                raise ValueError(f"the Newmark matrix M + (h^2/4) K is singular at theta = "
                                 f"{theta[s + 1]!r} rad (LAPACK gbsv info = {info}): the rod is "
                                 f"beyond its buckling load there; use more steps_per_rev "
                                 f"or a case with Z < pi^2 S")
            anew = (unew - ustar) / c
            q[s + 1] = unew
            v = v + 0.5 * h * (a + anew)
            a = anew
            vm[s + 1], am[s + 1] = v[mid], a[mid]
    return theta, q, vm, am


def _nodal(q, elements):
    """Free dofs -> nodal deflections (ends included)."""
    fmap = _free_index(elements)
    w = np.zeros((q.shape[0], elements + 1))
    for node in range(1, elements):
        w[:, node] = q[:, fmap[2 * node]]
    return w


def solve_fem(S, Z, r, L, axial="thesis", elements=16, steps_per_rev=720, revolutions=2,
              radius_of_gyration=0.0, richardson=False, dense=False):
    """Solve the rod equation with the axial force ``axial`` by Hermite elements and Newmark.

    Parameters
    ----------
    S : float
        Speed parameter ``E I/(M3 omega^2 L^3)`` (39), > 0.
    Z : float
        Mechanism parameter ``(1 + M4/M3) r/L`` (40), > 0 (``>= r/L`` for ``"pin"``,
        ``"exact"``).
    r, L : float
        Crank and rod length (in, or any length unit), ``0 < r < L``.
    axial : {"thesis", "eq20", "pin", "exact"}
        Axial-force model (see the module docstring).
    elements : int
        Equal Hermite elements, even (midspan is a node), >= 2.
    steps_per_rev : int
        Newmark steps per crank revolution, >= 8.
    revolutions : int
        Crank revolutions from rest, >= 1.
    radius_of_gyration : float
        Radius of gyration ``k`` of the section (length unit), ``0 <= k < L/2``; ``k > 0``
        adds the sections' rotary inertia (Rayleigh beam).
    richardson : bool
        Also run ``2 steps_per_rev`` and return ``(4 fine - coarse)/3`` on the coarse grid.
    dense : bool
        Dense matrices and a dense solve per step (the plain baseline of the benchmark).

    Returns
    -------
    FEMSolution
    """
    S, Z, r, L = _check_case(S, Z, r, L)
    axial = _check_axial(axial, Z, r, L)
    E = integer_at_least("elements", elements, 2)
    if E % 2:
        raise ValueError(f"elements must be even (midspan a node), got {E!r}")
    N = integer_at_least("steps_per_rev", steps_per_rev, 8)
    revolutions = integer_at_least("revolutions", revolutions, 1)
    k = check_gyration(radius_of_gyration, L)
    richardson, dense = flag("richardson", richardson), flag("dense", dense)
    mats = fem_matrices(E, L)
    steps = N * revolutions
    # an unstable case overflows: let it reach the finiteness check below (a ValueError naming
    # the static limit) instead of surfacing as numpy's overflow RuntimeWarning
    with np.errstate(over="ignore", invalid="ignore"):
        theta, q, vm, am = _newmark(S, Z, r, L, axial, mats, k, steps, 2 * PI / N, dense)
        if richardson:
            _, q2, vm2, am2 = _newmark(S, Z, r, L, axial, mats, k, 2 * steps, PI / N, dense)
            q = (4.0 * q2[::2] - q) / 3.0
            vm = (4.0 * vm2[::2] - vm) / 3.0
            am = (4.0 * am2[::2] - am) / 3.0
    if not (np.all(np.isfinite(q)) and np.all(np.isfinite(vm))):
        raise ValueError("the Newmark solution is not finite: the case is unstable at this "
                         "resolution (check S against the static limit Z < pi^2 S)")
    return FEMSolution(theta=theta, x=np.linspace(0.0, L, E + 1), w=_nodal(q, E),
                       midspan_rate=vm, midspan_accel=am, S=S, Z=Z, r=r, L=L, axial=axial,
                       elements=E, steps_per_rev=N, revolutions=revolutions,
                       radius_of_gyration=k, richardson=bool(richardson))


def solve(problem, axial="thesis", **options):
    """:func:`solve_fem` for a :class:`~slidercrank.rod.model.RodProblem` (its ``eta`` must be 0:
    the Newmark solution is undamped).

    Parameters
    ----------
    problem : RodProblem
        The case; ``Z > 0`` (``Z >= r/L`` for the exact pin force).
    axial : str
        A name of :data:`slidercrank.rod.axial.NAMES`.
    **options
        ``elements``, ``steps_per_rev``, ``revolutions``, ``radius_of_gyration``,
        ``richardson``, ``dense``, as in :func:`solve_fem`.

    Returns
    -------
    FEMSolution
    """
    if not isinstance(problem, RodProblem):
        raise ValueError(f"problem must be a RodProblem, got {type(problem).__name__}")
    if problem.eta != 0.0:
        raise ValueError(f"problem.eta must be 0 (the finite-element solution is undamped), "
                         f"got {problem.eta!r}")
    unknown = sorted(set(options) - _FEM_OPTIONS)
    if unknown:
        raise ValueError(f"options must be options of solve_fem, got {unknown}")
    return solve_fem(problem.S, problem.Z, problem.r, problem.L, axial, **options)


#: The solver options of :func:`solve_fem` (its parameters after the case and the axial force).
_FEM_OPTIONS = frozenset(list(inspect.signature(solve_fem).parameters)[5:])
