"""Viscous damping in Ansari & Khan's pendulum: closed response curves, their folds, a stepped
frequency sweep with its jumps and hysteresis, and basins of attraction in the bistable band.

Two dampers.  The paper's model has a piston damper ``C`` (Rayleigh ``C xdot^2``).  The
pendulum mode hardly moves the piston (``X^(1) = g/(l wL1^2) - 1``, about 0.008), so ``C``
damps it very little: :func:`max_piston_damping` finds the largest damping ratio of mode 1 that
any ``C`` gives (a larger ``C`` locks the piston).  :class:`PinDampedModel` adds a viscous
damper at the piston pin, moment ``c_phi phidot`` (Rayleigh ``c_phi phidot^2 / 2``), which
damps the swing directly; :func:`with_damping_ratio` sets it from a damping ratio of mode 1.

Units as in the model: ``c_phi`` in lbf ft s/rad (or N m s/rad), ``C`` in lbf s/ft (or N s/m).
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.optimize import brentq, minimize_scalar

from .._validate import finite, in_range, integer_at_least, nonnegative, positive, scalar
from . import _flow
from .bifurcation import detect
from .fullperiod import _check_model, continue_branch, shoot
from .ritz import AnsariKhanModel

__all__ = ["PinDampedModel", "modal_damping", "max_piston_damping", "with_damping_ratio",
           "damped_response", "sweep", "jump_frequencies", "basins"]


@dataclass(frozen=True)
class PinDampedModel(AnsariKhanModel):
    """:class:`~slidercrank.pendulum.ritz.AnsariKhanModel` with a viscous damper at the piston
    pin.

    Parameters
    ----------
    c_phi : float
        Pin damper (lbf ft s/rad or N m s/rad), >= 0.
    """

    c_phi: float = 0.0

    def __post_init__(self):
        super().__post_init__()
        object.__setattr__(self, "c_phi", float(nonnegative("c_phi", scalar("c_phi", self.c_phi))))


def _state_matrix(model):
    M, Kl, Cl = _flow.linear_matrices(model)
    Mi = np.linalg.inv(M)
    return np.block([[np.zeros((2, 2)), np.eye(2)], [-Mi @ Kl, -Mi @ Cl]])


def modal_damping(model) -> pd.DataFrame:
    """Eigenvalues of the linearised damped eqs (4): per mode ``omega_n = |lambda|`` (rad/s)
    and ``zeta = -Re(lambda)/|lambda|``; an overdamped mode shows two real eigenvalues.

    Returns
    -------
    pandas.DataFrame
        Columns ``lambda_re, lambda_im, omega_n, zeta``, by increasing ``omega_n``.
    """
    _check_model(model)
    lam = np.linalg.eigvals(_state_matrix(model))
    lam = lam[np.lexsort((-lam.imag, np.abs(lam)))]
    lam = lam[lam.imag >= 0]
    return pd.DataFrame({"lambda_re": lam.real, "lambda_im": lam.imag, "omega_n": np.abs(lam),
                         "zeta": -lam.real / np.abs(lam)})


def _zeta1(model):
    lam = np.linalg.eigvals(_state_matrix(model))
    lam = lam[lam.imag > 0]
    w1 = float(model.linear_modes().frequencies[0])
    j = np.argmin(np.abs(np.abs(lam) - w1))
    return float(-lam[j].real / abs(lam[j]))


def max_piston_damping(model):
    """The piston damper ``C`` that maximises the damping ratio of mode 1, and that ratio.

    Returns
    -------
    tuple of float
        ``(C_best, zeta1_max)``.
    """
    _check_model(model)
    res = minimize_scalar(lambda lc: -_zeta1(dataclasses.replace(model, C=float(np.exp(lc)))),
                          bounds=(np.log(1e-2), np.log(1e5)), method="bounded",
                          options={"xatol": 1e-6})
    C = float(np.exp(res.x))
    return C, _zeta1(dataclasses.replace(model, C=C))


def with_damping_ratio(model, zeta1) -> PinDampedModel:
    """A :class:`PinDampedModel` whose mode 1 has damping ratio ``zeta1`` (``C`` kept).

    Parameters
    ----------
    zeta1 : float
        In (0, 0.5).
    """
    _check_model(model)
    zeta1 = float(in_range("zeta1", scalar("zeta1", zeta1), 0.0, 0.5, lo_open=True, hi_open=True))
    fields = {f.name: getattr(model, f.name) for f in dataclasses.fields(AnsariKhanModel)}

    def f(c):
        return _zeta1(PinDampedModel(**fields, c_phi=c)) - zeta1

    hi = 1.0
    while f(hi) < 0:
        hi *= 2
        if hi > 1e8:
            raise ValueError(f"zeta1 = {zeta1!r} is beyond what a pin damper gives this model")
    return PinDampedModel(**fields, c_phi=float(brentq(f, 0.0, hi, xtol=1e-14, rtol=1e-13)))


def damped_response(model, F0, rf_min=0.5, rf_max=2.0, max_steps=300):
    """The closed response curve of the damped symmetric orbits between ``rf_min`` and
    ``rf_max``, and its folds located by :func:`slidercrank.pendulum.bifurcation.detect`.

    Returns
    -------
    tuple
        ``(branch, folds)``: the :class:`~slidercrank.pendulum.fullperiod.Branch` and a
        DataFrame ``rf, phi1, phi_max, stable_before, stable_after`` of its folds.
    """
    _check_model(model)
    F0 = float(positive("F0", scalar("F0", F0)))
    rf_min = float(positive("rf_min", scalar("rf_min", rf_min)))
    rf_max = float(positive("rf_max", scalar("rf_max", rf_max)))
    if not rf_min < rf_max:
        raise ValueError(f"rf_min must be < rf_max, got {rf_min!r} and {rf_max!r}")
    if model.C == 0 and getattr(model, "c_phi", 0.0) == 0:
        raise ValueError("model must be damped (C > 0 or c_phi > 0): without damping the "
                         "response curve does not close")
    br = continue_branch(model, shoot(model, F0, rf_min), 1, rf_min=rf_min, rf_max=rf_max,
                         max_steps=max_steps, label="damped")
    rows = []
    for p, i in detect(model, br):
        if isinstance(p, str) or p.kind != "fold":
            continue
        rows.append(dict(rf=p.orbit.rf, phi1=p.orbit.phi1, phi_max=p.orbit.phi_max,
                         stable_before=br.orbits[i].stable, stable_after=br.orbits[i + 1].stable))
    return br, pd.DataFrame(rows, columns=["rf", "phi1", "phi_max", "stable_before", "stable_after"])


def sweep(model, F0, rf, periods=200, record=20, y0=None) -> pd.DataFrame:
    """Stepped frequency sweep: at each ``rf`` in turn (the order given: increasing for a sweep
    up, decreasing for a sweep down) integrate ``periods`` forcing periods from the state
    reached at the previous frequency and record ``max|phi|`` and ``max|x|`` over the last
    ``record`` periods.

    Returns
    -------
    pandas.DataFrame
        Columns ``rf, phi_amp`` (rad), ``x_amp`` (length unit), ``drift`` (max change of the
        state over the last period, a settling check).
    """
    _check_model(model)
    F0 = float(positive("F0", scalar("F0", F0)))
    r = positive("rf", rf)
    if r.ndim != 1 or r.size < 2:
        raise ValueError("rf must be a 1-D array of at least two frequency ratios")
    d = np.diff(r)
    if not (np.all(d > 0) or np.all(d < 0)):
        raise ValueError("rf must be strictly monotone (a sweep up or a sweep down)")
    periods = integer_at_least("periods", periods, 2)
    record = integer_at_least("record", record, 1)
    if record > periods:
        raise ValueError(f"record must be <= periods = {periods}, got {record}")
    wL1 = float(model.linear_modes().frequencies[0])
    ws = r * wL1
    n = _flow.steps_for(model, float(ws.min()))
    y = np.zeros(4) if y0 is None else finite("y0", y0).astype(float)
    if y.shape != (4,):
        raise ValueError(f"y0 must have shape (4,), got {y.shape}")
    # the kernel keeps tau on the grid 2 pi k / n; the scaled state is re-scaled between
    # frequencies so that the physical velocities carry over: x' = xdot / w
    states, amps = np.empty((ws.size, 4)), np.empty((ws.size, 2))
    k = _flow.kernels()
    p = _flow.params(model)
    drift = np.empty(ws.size)
    for j, w in enumerate(ws):
        if j:
            y = y * np.array([1, 1, ws[j - 1] / w, ws[j - 1] / w])
        st, am = np.empty((1, 4)), np.empty((1, 2))
        k.sweep(y, np.array([w]), F0, p, n, periods - 1, record, st, am)
        out = np.empty((1, 2, 4))
        k.states(st, w, F0, p, n, 1, out)
        drift[j] = float(np.max(np.abs(out[0, 1] - out[0, 0])))
        y = out[0, 1]
        states[j], amps[j] = y, am[0]
    return pd.DataFrame({"rf": r, "phi_amp": amps[:, 0], "x_amp": amps[:, 1], "drift": drift})


def jump_frequencies(frame, factor=1.5) -> pd.DataFrame:
    """The steps of a :func:`sweep` where ``phi_amp`` changes by more than ``factor`` (up or
    down) between neighbouring frequencies.

    Returns
    -------
    pandas.DataFrame
        Columns ``rf_before, rf_after, phi_before, phi_after``.
    """
    if not isinstance(frame, pd.DataFrame) or not {"rf", "phi_amp"} <= set(frame.columns):
        raise ValueError("frame must be a DataFrame from sweep() with columns rf and phi_amp")
    factor = float(in_range("factor", scalar("factor", factor), 1.0, np.inf, lo_open=True))
    a = frame.phi_amp.to_numpy()
    r = frame.rf.to_numpy()
    ratio = np.maximum(a[1:] / a[:-1], a[:-1] / a[1:])
    j = np.nonzero(ratio > factor)[0]
    return pd.DataFrame({"rf_before": r[j], "rf_after": r[j + 1], "phi_before": a[j],
                         "phi_after": a[j + 1]})


def basins(model, F0, rf, attractors, phi_range=(-2.0, 2.0), phidot_range=(-4.0, 4.0), n=21,
           periods=150, radius=0.05) -> pd.DataFrame:
    """Which initial states ``(phi, phidot)`` (with ``x = xdot = 0`` at ``tau = 0``) end on
    which of the given stable orbits.

    Each state is integrated for ``periods`` forcing periods (all at once, compiled, classical
    RK4 with the step of ``slidercrank.pendulum._flow.steps_for``: enough to tell the
    attractors apart, cheaper than the 8th-order tableau) and
    labelled by the attractor whose initial state (the orbit's Poincare point at ``tau = 0``)
    its final state is nearest to, if within ``radius`` times that orbit's amplitude;
    otherwise ``-1`` (not settled).

    Parameters
    ----------
    attractors : sequence of PeriodicOrbit
        Stable orbits at this ``F0`` and ``rf``.
    phidot_range : (float, float)
        rad/s.

    Returns
    -------
    pandas.DataFrame
        Columns ``phi0, phidot0, label, distance``.
    """
    from .fullperiod import PeriodicOrbit
    _check_model(model)
    F0 = float(positive("F0", scalar("F0", F0)))
    rf = float(positive("rf", scalar("rf", rf)))
    if (not isinstance(attractors, (list, tuple)) or len(attractors) < 1
            or not all(isinstance(a, PeriodicOrbit) for a in attractors)):
        raise ValueError("attractors must be a non-empty sequence of PeriodicOrbit")
    for a in attractors:
        if abs(a.rf - rf) > 1e-9 * rf or a.F0 != F0:
            raise ValueError(f"attractors must be orbits at rf = {rf!r}, F0 = {F0!r}; got one at "
                             f"rf = {a.rf!r}, F0 = {a.F0!r}")
    pr, vr = finite("phi_range", phi_range), finite("phidot_range", phidot_range)
    for name, v in (("phi_range", pr), ("phidot_range", vr)):
        if v.shape != (2,) or not v[0] < v[1]:
            raise ValueError(f"{name} must be (lo, hi) with lo < hi, got {v.tolist()!r}")
    n = integer_at_least("n", n, 2)
    periods = integer_at_least("periods", periods, 1)
    radius = float(positive("radius", scalar("radius", radius)))
    w = rf * float(model.linear_modes().frequencies[0])
    P, V = np.meshgrid(np.linspace(*pr, n), np.linspace(*vr, n))
    Y0 = np.zeros((P.size, 4))
    Y0[:, 1], Y0[:, 3] = P.ravel(), V.ravel() / w
    out = np.empty((P.size, periods + 1, 4))
    _flow.kernels().states_rk4(Y0, w, F0, _flow.params(model), _flow.steps_for(model, w), periods,
                              out)
    end = out[:, -1]
    dist = np.empty((P.size, len(attractors)))
    for j, a in enumerate(attractors):
        sc = np.abs(a.samples).max(axis=0)
        dist[:, j] = np.max(np.abs(end - a.y0) / sc, axis=1)
    lab = np.argmin(dist, axis=1)
    dmin = dist[np.arange(P.size), lab]
    lab = np.where(dmin < radius, lab, -1)
    return pd.DataFrame({"phi0": P.ravel(), "phidot0": V.ravel(), "label": lab, "distance": dmin})
