"""Exact periodic orbits of Ansari & Khan's eqs (4) by shooting: free orbits on the fundamental
nonlinear mode (and the backbone traced through them) and symmetric forced orbits, with their
Floquet multipliers; their time histories and harmonics.

Symmetries used to shoot over a quarter period only (``C = 0``):

* eqs (4) are invariant under ``(x, phi) -> (-x, -phi)``; with ``F = F0 sin(tau)`` the symmetric
  orbits satisfy ``y(tau + pi) = -y(tau)`` (odd harmonics only: the second harmonic of the
  paper's ansatz is exactly zero on these orbits, and only on these);
* reversibility: free orbits start at rest (``x' = phi' = 0`` at ``tau = 0``) and pass through
  ``x = phi = 0`` at ``tau = pi/2``; forced orbits pass through ``x = phi = 0`` at ``tau = 0``
  and come to rest at ``tau = pi/2``.

The monodromy matrix follows from the quarter-period one, ``P``: with ``R`` the reversor at
``tau = pi/2``, the half-period map is ``R P^-1 R P`` and the monodromy its square.  Tests check
it against a full-period integration.  The flow and its budget are in
:mod:`slidercrank.pendulum.flow`.

Units: those of the model (``model.units``); amplitudes ``phi1`` (rad) and ``x1`` (length unit)
are first-harmonic sine/cosine coefficients.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from .._validate import finite, in_range, integer_at_least, nonnegative, positive, scalar
from .flow import (ATOL, R_FORCED, R_FREE, _check_budget, _check_periods, _integrate_compiled,
                   _multipliers, _quarter, integrate_period)
from .model import check_model as _check_model

__all__ = ["FreeOrbit", "ForcedOrbit", "shoot_free", "shoot_forced", "forced_orbit",
           "orbit_history", "harmonics", "backbone", "backbone_orbits",
           "BACKBONE_START", "BACKBONE_MAX_STEP", "BACKBONE_JUMP"]


def _check_orbit(orbit):
    if not isinstance(orbit, (ForcedOrbit, FreeOrbit)):
        raise ValueError("orbit must be a ForcedOrbit or a FreeOrbit, got "
                         f"{orbit!r} of type {type(orbit).__name__}")
    return orbit



@dataclass(frozen=True)
class FreeOrbit:
    """A periodic orbit of the free (F0 = 0) eqs (4) on the fundamental nonlinear mode.

    Attributes
    ----------
    phi_max : float
        ``phi`` at rest (``tau = 0``): the orbit's amplitude (rad).
    x0 : float
        ``x`` at rest (length unit).
    omega : float
        Frequency (rad/s).
    phi1, x1 : float
        First-harmonic (cosine) amplitudes (rad, length unit).
    residual : float
        Max abs quarter-period shooting residual.
    multipliers : ndarray
        Floquet multipliers (4, complex).
    iterations : int
        Newton iterations.
    settings : dict
        The shooting controls it ran with (``tol``, ``maxiter``, the budget's caps).
    """

    phi_max: float
    x0: float
    omega: float
    phi1: float
    x1: float
    residual: float
    multipliers: np.ndarray
    iterations: int
    settings: dict = field(default_factory=dict, compare=False, repr=False)

    @property
    def y0(self) -> np.ndarray:
        return np.array([self.x0, self.phi_max, 0.0, 0.0])


@dataclass(frozen=True)
class ForcedOrbit:
    """A symmetric periodic orbit of the forced eqs (4), ``F = F0 sin(w t)``.

    Attributes
    ----------
    omega, F0 : float
        Forcing frequency (rad/s) and amplitude (force unit).
    u0, v0 : float
        ``x'`` and ``phi'`` at ``tau = 0`` (where ``x = phi = 0``), i.e. ``xdot/w``, ``phidot/w``.
    phi1, x1 : float
        First-harmonic (sine) amplitudes (rad, length unit), signed.
    residual : float
    multipliers : ndarray
    stable : bool
        All Floquet multipliers within ``1e-6`` of the unit circle or inside it.
    iterations : int
        Newton iterations.
    settings : dict
        The shooting controls it ran with (``tol``, ``maxiter``, the budget's caps).
    """

    omega: float
    F0: float
    u0: float
    v0: float
    phi1: float
    x1: float
    residual: float
    multipliers: np.ndarray
    iterations: int
    settings: dict = field(default_factory=dict, compare=False, repr=False)

    @property
    def stable(self) -> bool:
        return bool(np.max(np.abs(self.multipliers)) < 1 + 1e-6)

    @property
    def y0(self) -> np.ndarray:
        return np.array([0.0, 0.0, self.u0, self.v0])


def shoot_free(model, phi_max, x0=None, omega=None, tol=1e-11, maxiter=30,
               budget=None) -> FreeOrbit:
    """Newton shooting for the free orbit with ``phi = phi_max`` at rest.

    Unknowns ``(x0, w)``; residual ``(x, phi)(pi/2) = 0``.

    Parameters
    ----------
    model : slidercrank.pendulum.model.AnsariKhanModel
    phi_max : float
        Amplitude (rad), in (0, pi).
    x0, omega : float, optional
        Initial guesses (length unit, rad/s; ``omega`` > 0); default from the first linear
        mode and the Ritz backbone.
    tol : float
        Max-norm tolerance on the shooting residual, > 0.
    maxiter : int
        Newton iterations, >= 1; ``RuntimeError`` if they do not converge.
    budget : slidercrank.pendulum.flow.Budget, optional
        Caps on each integration.
    """
    _check_model(model)
    phi_max = float(in_range("phi_max", scalar("phi_max", phi_max), 0.0, np.pi,
                             lo_open=True, hi_open=True))
    if x0 is not None:
        x0 = _scalar("x0", x0, finite)
    if omega is not None:
        omega = _scalar("omega", omega, positive)
    tol = _scalar("tol", tol, positive)
    maxiter = integer_at_least("maxiter", maxiter, 1)
    budget = _check_budget(budget)
    if model.C != 0:
        raise ValueError(f"model.C must be 0 for free periodic orbits, got {model.C!r}")
    modes = model.linear_modes()
    if omega is None:
        omega = float(model.ritz_frequency(np.array(phi_max)))
        if not np.isfinite(omega):
            omega = modes.frequencies[0] * 0.5
    if x0 is None:
        x0 = modes.shapes[0, 0] * model.l * phi_max
    z = np.array([x0, omega], dtype=float)
    for it in range(1, maxiter + 1):
        y, P, dw, _ = _quarter(model, [z[0], phi_max, 0.0, 0.0], z[1], 0.0, "cos", budget)
        G = y[:2]
        Jz = np.column_stack((P[:2, 0], dw[:2]))
        dz = _newton_step(Jz, G, f"free shooting at phi_max = {phi_max}")
        z = z + dz
        if np.max(np.abs(G)) < tol and np.max(np.abs(dz) / np.maximum(1, np.abs(z))) < 1e-9:
            break
    else:
        raise RuntimeError(f"shooting did not converge for phi_max = {phi_max} in maxiter = "
                           f"{maxiter} Newton iterations (last residual {np.max(np.abs(G)):.3g})")
    if not z[1] > 0:
        raise RuntimeError(f"free shooting at phi_max = {phi_max} converged to a non-positive "
                           f"frequency {z[1]!r}")
    y, P, _, quad = _quarter(model, [z[0], phi_max, 0.0, 0.0], z[1], 0.0, "cos", budget)
    return FreeOrbit(phi_max, float(z[0]), float(z[1]), float(4 / np.pi * quad[1]),
                     float(4 / np.pi * quad[0]), float(np.max(np.abs(y[:2]))),
                     _multipliers(P, R_FREE), it, _settings(tol, maxiter, budget))


def _scalar(name, value, rule):
    """A real scalar (bool, complex and arrays refused) checked by ``rule``."""
    if isinstance(value, (bool, np.bool_)) or np.iscomplexobj(value) or np.ndim(value) != 0:
        raise ValueError(f"{name} must be a real number, got {value!r}")
    return float(rule(name, value))


def _newton_step(J, G, what):
    """Newton step ``-J^-1 G``; a singular or non-finite system raises ``RuntimeError``."""
    try:
        d = np.linalg.solve(J, -G)
    except np.linalg.LinAlgError:
        raise RuntimeError(f"{what}: singular Newton Jacobian") from None
    if not np.all(np.isfinite(d)):
        raise RuntimeError(f"{what}: non-finite Newton step")
    return d


#: Continuation along the backbone starts at this amplitude (rad) and never steps further.
BACKBONE_START = 0.1
BACKBONE_MAX_STEP = 0.1
#: Largest relative frequency change accepted when jumping across a fold of the family.
BACKBONE_JUMP = 0.02


def backbone(model, phi_max) -> np.ndarray:
    """Frequencies (rad/s) of the exact free periodic orbits with ``max|phi| = phi_max``.

    Natural-parameter continuation in ``phi_max``: from ``BACKBONE_START`` in steps of at most
    ``BACKBONE_MAX_STEP`` rad through the requested amplitudes, each orbit shooting from the
    previous one, so that every orbit lies on the fundamental nonlinear mode.

    Parameters
    ----------
    model : slidercrank.pendulum.model.AnsariKhanModel
    phi_max : array_like
        Amplitudes (rad), each in (0, pi).

    Returns
    -------
    ndarray
        Frequencies, same shape as ``phi_max``.
    """
    return np.vectorize(lambda o: o.omega)(backbone_orbits(model, phi_max)) \
        if np.ndim(phi_max) else backbone_orbits(model, phi_max).omega


def backbone_orbits(model, phi_max):
    """Like :func:`backbone` but returning the :class:`FreeOrbit` objects (same shape)."""
    _check_model(model)
    arr = in_range("phi_max", phi_max, 0.0, np.pi, lo_open=True, hi_open=True)
    flat = arr.ravel()
    # March from small amplitude in steps of at most MAX_STEP rad through the requested values:
    # shooting from a far-away orbit can converge to another periodic family (found: phi_max = 2
    # alone gave 12.7 rad/s instead of 3.66 rad/s on the fundamental mode).
    start = min(float(flat.min()), BACKBONE_START)
    n_steps = int(np.ceil((float(flat.max()) - start) / BACKBONE_MAX_STEP))
    grid = np.unique(np.concatenate([start + BACKBONE_MAX_STEP * np.arange(n_steps + 1), flat]))
    grid = grid[grid <= flat.max()]
    solved = {}
    prev = None

    def step(prev, a, depth=0):
        """Shoot at ``a`` from the orbit ``prev``; halve the step where shooting fails (near
        internal resonances the branch bends sharply)."""
        if prev is None:
            return shoot_free(model, a)
        # secant-free predictor: scale the rest offset with the amplitude
        guess = prev.x0 * a / prev.phi_max
        try:
            return shoot_free(model, a, x0=guess, omega=prev.omega)
        except RuntimeError:
            if depth < 4:
                mid = step(prev, 0.5 * (prev.phi_max + a), depth + 1)
                return step(mid, a, depth + 1)
        # Near an internal resonance the family folds in phi_max (x0 swings through a large
        # excursion, several orbits share one amplitude).  Try rest offsets on both sides and
        # keep the orbit whose frequency continues the backbone (within BACKBONE_JUMP).
        for fac in (-1.0, 2.0, -2.0, 4.0, -4.0, 8.0, -8.0):
            try:
                o = shoot_free(model, a, x0=fac * guess, omega=prev.omega)
            except RuntimeError:
                continue
            if abs(o.omega - prev.omega) <= BACKBONE_JUMP * prev.omega:
                return o
        raise RuntimeError(f"no orbit on the fundamental family found at phi_max = {a!r} "
                           f"(last orbit: phi_max = {prev.phi_max!r}, omega = {prev.omega!r})")

    for a in grid:
        prev = solved[a] = step(prev, a)
    out = np.empty(flat.size, dtype=object)
    for i, a in enumerate(flat):
        out[i] = solved[a]
    if arr.ndim == 0:
        return out[0]
    return out.reshape(arr.shape)


def shoot_forced(model, F0, omega, u0=None, v0=None, tol=1e-11, maxiter=30,
                 budget=None) -> ForcedOrbit:
    """Newton shooting for the symmetric forced orbit at fixed ``omega`` (no continuation).

    Unknowns ``(u0, v0)``; residual ``(x', phi')(pi/2) = 0``.  Default guess: the linear
    response of both modes; within about 5 % of the first linear frequency, where that response
    is unbounded, the mode-1 part comes from the smallest real root of the consistent Ritz
    cubic instead (at resonance it is finite: ``ra1 ~ F0^(1/3)``).  Where the guess is still unbounded
    (at the piston mode's resonance) the integration budget ends the search with an error.

    Parameters
    ----------
    F0 : float
        Force amplitude (force unit), >= 0.
    omega : float
        Forcing frequency (rad/s), > 0.
    u0, v0 : float, optional
        Guesses of ``x'`` and ``phi'`` at ``tau = 0``.
    tol, maxiter, budget
        As in :func:`shoot_free`.
    """
    _check_model(model)
    F0 = _scalar("F0", F0, nonnegative)
    omega = _scalar("omega", omega, positive)
    tol = _scalar("tol", tol, positive)
    maxiter = integer_at_least("maxiter", maxiter, 1)
    if u0 is not None:
        u0 = _scalar("u0", u0, finite)
    if v0 is not None:
        v0 = _scalar("v0", v0, finite)
    budget = _check_budget(budget)
    if model.C != 0:
        raise ValueError(f"model.C must be 0 for the symmetric forced orbits, got {model.C!r}")
    if u0 is None or v0 is None:
        u0, v0 = _linear_guess(model, F0, omega)
    z = np.array([u0, v0], dtype=float)
    for it in range(1, maxiter + 1):
        G, Jz, _ = _forced_residual(model, F0, omega, z, budget)
        dz = _newton_step(Jz, G, f"forced shooting at omega = {omega}")
        z = z + dz
        if np.max(np.abs(G)) < tol:
            break
    else:
        raise RuntimeError(f"forced shooting did not converge at omega = {omega} in maxiter = "
                           f"{maxiter} Newton iterations (last residual {np.max(np.abs(G)):.3g})")
    return _forced_orbit(model, F0, omega, z, it, budget, _settings(tol, maxiter, budget))


#: Relative distance |1 - (w/wL1)^2| below which the default guess uses the Ritz root.
RESONANCE_BAND = 0.1


def _linear_guess(model, F0, omega, ritz_near_resonance=True):
    m = model.linear_modes()
    den = m.modal_stiffness - m.modal_mass * omega**2
    with np.errstate(divide="ignore"):
        q = F0 * m.shapes[0] / den
    if ritz_near_resonance and abs(den[0]) < RESONANCE_BAND * m.modal_stiffness[0] and F0 > 0:
        r = model.forced_first_harmonic(omega / m.frequencies[0], F0)
        ra = r.ra1[0][np.isfinite(r.ra1[0])]
        q[0] = ra[np.argmin(np.abs(ra))] * r.B1st
    x1 = float(np.sum(m.shapes[0] * q))
    lph1 = float(np.sum(m.shapes[1] * q))
    return x1, lph1 / model.l


def _forced_residual(model, F0, omega, z, budget=None):
    y, P, dw, _ = _quarter(model, [0.0, 0.0, z[0], z[1]], omega, F0, "sin", _check_budget(budget))
    return y[2:], P[2:, 2:], dw[2:]


def _settings(tol, maxiter, budget):
    return dict(tol=tol, maxiter=maxiter, max_evaluations=budget.max_evaluations,
                max_seconds=budget.max_seconds)


def _forced_orbit(model, F0, omega, z, it, budget=None, settings=None):
    y, P, _, quad = _quarter(model, [0.0, 0.0, z[0], z[1]], omega, F0, "sin",
                             _check_budget(budget))
    return ForcedOrbit(float(omega), float(F0), float(z[0]), float(z[1]),
                       float(4 / np.pi * quad[1]), float(4 / np.pi * quad[0]),
                       float(np.max(np.abs(y[2:]))), _multipliers(P, R_FORCED), it,
                       settings or {})


def forced_orbit(model, F0, rf, ra1, budget=None) -> ForcedOrbit:
    """Exact forced orbit at ``rf`` started from a Ritz root ``ra1`` (mode-1 first harmonic
    over ``B1st``) plus the linear quasi-static response of mode 2.

    Parameters
    ----------
    model : slidercrank.pendulum.model.AnsariKhanModel
    F0 : float
        Force amplitude (force unit), > 0.
    rf : float
        ``wf / wL1``, > 0.
    ra1 : float
        Guess of the modal amplitude ratio (signed), e.g. a root of
        :meth:`~slidercrank.pendulum.model.AnsariKhanModel.forced_first_harmonic`.
    """
    _check_model(model)
    F0 = float(positive("F0", scalar("F0", F0)))
    rf = float(positive("rf", scalar("rf", rf)))
    ra1 = float(finite("ra1", scalar("ra1", ra1)))
    m = model.linear_modes()
    w = rf * m.frequencies[0]
    q1 = ra1 * model.static_deflection(F0)
    q2 = F0 * m.shapes[0, 1] / (m.modal_stiffness[1] - m.modal_mass[1] * w**2)
    u0 = m.shapes[0, 0] * q1 + m.shapes[0, 1] * q2
    v0 = (q1 + q2) / model.l
    return shoot_forced(model, F0, w, u0, v0, budget=budget)


def orbit_history(model, orbit, n=513, periods=1.0):
    """Sampled time history of a :class:`ForcedOrbit` or :class:`FreeOrbit`.

    Returns
    -------
    pandas.DataFrame
        Columns ``t`` (s), ``x`` (length unit), ``phi`` (rad), ``xdot``, ``phidot``.
    """
    _check_model(model)
    _check_orbit(orbit)
    n = integer_at_least("n", n, 8)
    periods = _check_periods(periods)
    F0 = orbit.F0 if isinstance(orbit, ForcedOrbit) else 0.0
    sol = integrate_period(model, orbit.y0, orbit.omega, F0, periods=periods, n_eval=n)
    return pd.DataFrame({"t": sol.t, "x": sol.Y[0], "phi": sol.Y[1], "xdot": sol.Y[2],
                         "phidot": sol.Y[3]})


def harmonics(model, orbit, n=256):
    """Amplitudes of the first ``n/2`` harmonics of ``x`` and ``phi`` over one period (FFT).

    Returns
    -------
    pandas.DataFrame
        Columns ``harmonic, x, phi`` (amplitudes, length unit and rad).
    """
    _check_model(model)
    _check_orbit(orbit)
    n = integer_at_least("n", n, 8)
    F0 = orbit.F0 if isinstance(orbit, ForcedOrbit) else 0.0
    tau = np.arange(n) * 2 * np.pi / n
    # DOP853 at rtol RTOL, atol ATOL (compiled: the steps and interpolant of solve_ivp)
    ys, _ = _integrate_compiled(np.array(orbit.y0, dtype=float), 2 * np.pi, model, orbit.omega,
                                F0, True, np.full(4, ATOL), _check_budget(None), "harmonics",
                                t_eval=tau)
    X = np.abs(np.fft.rfft(ys.T[:2], axis=1)) * 2 / n
    return pd.DataFrame({"harmonic": np.arange(X.shape[1]), "x": X[0], "phi": X[1]})


