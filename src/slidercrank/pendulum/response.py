"""The forced response of Ansari & Khan's eqs (4) from exact periodic orbits: the frequency
response traced by pseudo-arclength continuation through the fold, the fold B itself, the
force that gives an orbit a wanted amplitude (every root), and the amplitudes at the linear
resonance over the force.

Units: those of the model; ``rf = wf / wL1``; amplitudes ``phi1`` (rad), ``x1`` (length unit).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from .._validate import in_range, integer_at_least, positive, scalar
from ..numerics.continuation import continuation
from .averaging import _ro
from .flow import R_FORCED, _multipliers, _quarter
from .model import check_model as _check_model
from .orbits import (_forced_orbit, _linear_guess, _newton_step, _scalar, forced_orbit,
                     orbit_history, shoot_forced)

__all__ = ["frequency_response", "forced_fold", "force_for_amplitude", "resonance_amplitudes",
           "orbit_on_branch",
           "ResponseFrame", "ExactFold", "AmplitudeForces", "ResonanceAmplitudes"]


class ResponseFrame(pd.DataFrame):
    """The table of :func:`frequency_response` (a ``pandas.DataFrame``) with two attributes:
    ``settings`` (the arguments it ran with) and ``ends`` (one row per traced segment: branch,
    segment, the reason the continuation ended and its message)."""

    _metadata = ["settings", "ends"]

    @property
    def _constructor(self):
        return ResponseFrame

    def to_frame(self) -> pd.DataFrame:
        return pd.DataFrame(self)


def frequency_response(model, F0, rf_min=0.1, rf_max=10.0, phi_cap=1.5, h_max=0.3, h_min=2e-3,
                       max_steps=80, tol=1e-12) -> ResponseFrame:
    """Exact forced response: first-harmonic amplitudes of the symmetric periodic orbits of
    eqs (4) with ``F = F0 sin(wf t)``, traced by pseudo-arclength continuation in ``ln(rf)``.

    Two branches: ``"in-phase"`` started at ``rf_min`` (passes the fold B and returns along the
    unstable branch until ``|phi| > phi_cap`` or ``rf < rf_min``) and ``"out-of-phase"`` started
    at ``rf_max`` and traced downwards.

    Parameters
    ----------
    model : slidercrank.pendulum.model.AnsariKhanModel
        With ``C = 0``.
    F0 : float
        Force amplitude (model force unit), > 0.
    rf_min, rf_max : float
        Range of ``rf = wf / wL1``, ``0 < rf_min < 1 < rf_max <= 1000``.
    phi_cap : float
        Stop a branch when the first-harmonic ``|phi1|`` exceeds this (rad).

    h_max, h_min, max_steps, tol
        Continuation controls (arclength in ``(asinh(z/eps), ln rf)``), see
        ``slidercrank.numerics.continuation.continuation``; ``tol`` <= 1e-3.

    Returns
    -------
    ResponseFrame
        Columns ``rf, phi1, x1, ra1, stable, branch, segment, max_multiplier, residual``;
        ``ra1`` is the modal first-harmonic amplitude over ``B1st`` (as in eq 10); ``segment``
        numbers the pieces of a branch (a restart leaves a gap, see above).  ``.ends`` says
        why each segment ended (``p_min``/``p_max``: the rf range, ``stop``: ``phi_cap``,
        ``step_failed``: the corrector failed, with its message; ``max_steps``).
    """
    _check_model(model)
    F0 = float(positive("F0", scalar("F0", F0)))
    rf_min = float(positive("rf_min", scalar("rf_min", rf_min)))
    rf_max = float(positive("rf_max", scalar("rf_max", rf_max)))
    if not rf_min < 1.0 < rf_max:
        raise ValueError(f"rf_min and rf_max must satisfy rf_min < 1 < rf_max, got "
                         f"rf_min = {rf_min!r}, rf_max = {rf_max!r}")
    if rf_max > 1e3:
        raise ValueError(f"rf_max must be <= 1000 (far above the piston mode), got {rf_max!r}")
    phi_cap = float(in_range("phi_cap", scalar("phi_cap", phi_cap), 0.0, np.pi,
                             lo_open=True, hi_open=True))
    h_max = _scalar("h_max", h_max, positive)
    h_min = _scalar("h_min", h_min, positive)
    if not h_min <= h_max:
        raise ValueError(f"h_min must be <= h_max = {h_max!r}, got {h_min!r}")
    max_steps = integer_at_least("max_steps", max_steps, 1)
    tol = _scalar("tol", tol, positive)
    if tol > 1e-3:
        raise ValueError(f"tol must be <= 1e-3 (a Newton tolerance on scaled amplitudes), got {tol!r}")
    modes = model.linear_modes()
    wL1 = modes.frequencies[0]
    # unknowns s = asinh(z / eps): amplitudes from static (s ~ 1) to resonant (s ~ 6) get
    # comparable steps, and the in-phase and out-of-phase branches (opposite signs of z) lie
    # far apart, so the predictor cannot hop from one to the other across rf = 1
    eps = np.array([F0 / model.K, abs(model.static_deflection(F0)) / model.l])
    memo = {}

    def evaluate(z, lam):
        key = (float(z[0]), float(z[1]), float(lam))
        if key not in memo:       # accepted points are re-used for their multipliers
            memo[key] = _quarter(model, [0.0, 0.0, z[0], z[1]], wL1 * np.exp(lam), F0, "sin")
        return memo[key]

    def residual(s, lam):
        z = eps * np.sinh(s)
        y, P, dw, _ = evaluate(z, lam)
        return y[2:], P[2:, 2:] * (eps * np.cosh(s)), dw[2:] * wL1 * np.exp(lam)

    def stop(s, lam):
        return abs(eps[1] * np.sinh(s[1])) > phi_cap

    rows, ends = [], []

    def trace(branch, rf0, direction, segment):
        o = shoot_forced(model, F0, wL1 * rf0)
        pts = continuation(residual, np.arcsinh(np.array([o.u0, o.v0]) / eps), np.log(rf0),
                           direction, h0=h_max, h_max=h_max, h_min=h_min,
                           p_min=np.log(rf_min) - 1e-9, p_max=np.log(rf_max) + 1e-9, stop=stop,
                           tol=tol, max_steps=max_steps)
        ends.append(dict(branch=branch, segment=segment, rf_end=float(np.exp(pts[-1][1])),
                         reason=pts.reason, message=pts.message, points=len(pts)))
        for s, lam in pts:
            z = eps * np.sinh(s)
            y, P, _, quad = evaluate(z, lam)
            mult = _multipliers(P, R_FORCED)
            rows.append(dict(rf=float(np.exp(lam)), phi1=float(4 / np.pi * quad[1]),
                             x1=float(4 / np.pi * quad[0]),
                             stable=bool(np.max(np.abs(mult)) < 1 + 1e-6), branch=branch,
                             segment=segment, max_multiplier=float(np.max(np.abs(mult))),
                             residual=float(np.max(np.abs(y[2:])))))
        return float(np.exp(pts[-1][1])), abs(eps[1] * np.sinh(pts[-1][0][1]))

    trace("in-phase", rf_min, +1, 0)
    # the out-of-phase branch, downwards from rf_max; where the continuation cannot go on (a
    # thin internal resonance (2n+1) wf = wL2, or |phi| > phi_cap near the piston mode's
    # resonance rf = wL2/wL1) while rf > 1.2, restart a little lower from a fresh orbit
    rf0, segment = rf_max, 0
    while True:
        rf_end, phi_end = trace("out-of-phase", rf0, -1, segment)
        if rf_end < 1.2 or segment >= 3:
            break
        rf0, segment = rf_end / 1.15, segment + 1
        try:
            shoot_forced(model, F0, wL1 * rf0)
        except RuntimeError as exc:
            ends.append(dict(branch="out-of-phase", segment=segment, rf_end=float(rf0),
                             reason="restart_failed", message=str(exc), points=0))
            break
    fr = ResponseFrame(rows)
    S = modes.shapes
    # modal coordinate of the first harmonic: x = X1 q1 + X2 q2, l phi = q1 + q2
    q1 = (fr["x1"] - S[0, 1] * model.l * fr["phi1"]) / (S[0, 0] - S[0, 1])
    fr["ra1"] = q1 / model.static_deflection(F0)
    out = ResponseFrame(fr[["rf", "phi1", "x1", "ra1", "stable", "branch", "segment",
                            "max_multiplier", "residual"]])
    out.settings = dict(F0=F0, rf_min=rf_min, rf_max=rf_max, phi_cap=phi_cap, h_max=h_max,
                        h_min=h_min, max_steps=max_steps, tol=tol)
    out.ends = pd.DataFrame(ends)
    return out


# --------------------------------------------------------------------------------------------
# harmonic balance: the second method
# --------------------------------------------------------------------------------------------


# --------------------------------------------------------------------------------------------
# the fold B of the exact in-phase branch
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ExactFold:
    """The fold B of the exact in-phase branch; unpacks as ``rf, phi1``.

    Attributes
    ----------
    rf : float
        ``wf / wL1`` at the fold (the maximum of rf along the branch).
    phi1 : float
        First-harmonic amplitude of ``phi`` there (rad).
    v0 : float
        ``phi'(0)`` of the fold orbit (the branch parameter).
    F0 : float
    evaluations : int
        Inner Newton solves done by the maximisation.
    """

    rf: float
    phi1: float
    v0: float
    F0: float
    evaluations: int

    def __iter__(self):
        return iter((self.rf, self.phi1))

    def __getitem__(self, i):
        return tuple(self)[i]


#: Newton iterations and tolerance of the inner solve of :func:`forced_fold`.
FOLD_NEWTON_MAXITER = 30
FOLD_NEWTON_TOL = 1e-12


def forced_fold(model, F0, phi_guess, rf_guess, width=0.5) -> ExactFold:
    """Fold B of the exact in-phase branch: the maximum of ``rf`` along the branch.

    Along the in-phase branch ``phi'(0) = v0`` grows monotonically, so the branch is a graph
    ``rf(v0)``: for each ``v0`` Newton solves ``(x', phi')(pi/2) = 0`` for ``(u0, w)`` (at most
    ``FOLD_NEWTON_MAXITER`` iterations to ``FOLD_NEWTON_TOL``, else ``RuntimeError``), and a
    bounded scalar maximisation finds the fold.

    Parameters
    ----------
    F0 : float
        Force amplitude (force unit), > 0.
    phi_guess, rf_guess : float
        A point near the fold (e.g. the top of a :func:`frequency_response` branch); > 0.
    width : float
        Relative half-width of the search interval in ``v0``, in (0, 1).

    Returns
    -------
    ExactFold
        Unpacks as ``(rf_B, phi1_B)``.
    """
    from scipy.optimize import minimize_scalar
    _check_model(model)
    F0 = _scalar("F0", F0, positive)
    phi_guess = _scalar("phi_guess", phi_guess, positive)
    rf_guess = _scalar("rf_guess", rf_guess, positive)
    width = float(in_range("width", scalar("width", width), 0.0, 1.0, lo_open=True, hi_open=True))
    wL1 = model.linear_modes().frequencies[0]
    guess = _linear_guess(model, F0, rf_guess * wL1, ritz_near_resonance=False)
    state = {"z": np.array([guess[0], rf_guess * wL1]), "n": 0}

    def rf_of(v0):
        z = state["z"].copy()
        for _ in range(FOLD_NEWTON_MAXITER):
            y, P, dw, _ = _quarter(model, [0.0, 0.0, z[0], v0], z[1], F0, "sin")
            G = y[2:]
            dz = _newton_step(np.column_stack((P[2:, 2], dw[2:])), G,
                              f"fold search at F0 = {F0}, v0 = {v0}")
            z = z + dz
            if np.max(np.abs(G)) < FOLD_NEWTON_TOL:
                break
        else:
            raise RuntimeError(f"fold search at F0 = {F0}: Newton for (u0, omega) at v0 = {v0!r} "
                               f"did not reach {FOLD_NEWTON_TOL:g} in {FOLD_NEWTON_MAXITER} "
                               f"iterations (last residual {np.max(np.abs(G)):.3g})")
        state["z"] = z
        state["n"] += 1
        return z[1] / wL1

    res = minimize_scalar(lambda v: -rf_of(v), bounds=(phi_guess * (1 - width), phi_guess * (1 + width)),
                          method="bounded", options={"xatol": 1e-7 * phi_guess})
    if not res.success:
        raise RuntimeError(f"fold search at F0 = {F0}: bounded maximisation failed: {res.message}")
    lo, hi = phi_guess * (1 - width), phi_guess * (1 + width)
    if min(res.x - lo, hi - res.x) < 1e-5 * phi_guess:
        raise RuntimeError(f"fold search at F0 = {F0}: the maximum of rf lies at the edge of the "
                           f"search interval v0 in ({lo:.6g}, {hi:.6g}); widen it or move phi_guess")
    rfB = rf_of(res.x)
    orb = _forced_orbit(model, F0, rfB * wL1, state["z"][[0]].tolist() + [res.x], 0)
    return ExactFold(float(rfB), float(orb.phi1), float(res.x), F0, state["n"])


# --------------------------------------------------------------------------------------------
# amplitudes at a fixed frequency as functions of the force
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ResonanceAmplitudes:
    """Amplitudes of the exact orbit at a fixed ``rf`` over the force, on the branch through the
    smallest-magnitude Ritz root (at ``rf = 1`` the only one: out of phase).

    Attributes
    ----------
    rf : float
    F0 : ndarray
        Forces (force unit).
    x_max, phi_max : ndarray
        ``max|x|`` (length unit) and ``max|phi|`` (rad) over one period.
    x1, phi1 : ndarray
        Signed first-harmonic amplitudes.
    """

    rf: float
    F0: np.ndarray
    x_max: np.ndarray
    phi_max: np.ndarray
    x1: np.ndarray
    phi1: np.ndarray


    @property
    def ratio(self) -> np.ndarray:
        """``max|x| / max|phi|`` (length unit per rad)."""
        return self.x_max / self.phi_max

    def to_frame(self) -> pd.DataFrame:
        return pd.DataFrame({"F0": self.F0, "x_max": self.x_max, "phi_max": self.phi_max,
                             "x1": self.x1, "phi1": self.phi1, "ratio": self.ratio})


def _orbit_on_branch(model, F0, rf):
    r = model.forced_first_harmonic(rf, F0)
    ra = r.ra1[0][np.isfinite(r.ra1[0])]
    return forced_orbit(model, F0, rf, ra[np.argmin(np.abs(ra))])


def orbit_on_branch(model, F0, rf):
    """The exact forced orbit at ``rf`` shot from the smallest-magnitude root of the consistent
    Ritz cubic (at ``rf = 1`` the only root: the out-of-phase orbit).

    Parameters
    ----------
    F0 : float
        Force amplitude (force unit), > 0.
    rf : float
        ``wf / wL1``, > 0.

    Returns
    -------
    ForcedOrbit
    """
    _check_model(model)
    F0 = _scalar("F0", F0, positive)
    rf = _scalar("rf", rf, positive)
    return _orbit_on_branch(model, F0, rf)


def _amplitudes(model, F0, rf):
    o = _orbit_on_branch(model, F0, rf)
    h = orbit_history(model, o, n=257)
    return float(h.x.abs().max()), float(h.phi.abs().max()), o


def resonance_amplitudes(model, F0, rf=1.0) -> ResonanceAmplitudes:
    """``max|x|`` and ``max|phi|`` of the exact orbit at ``rf`` for each force ``F0``.

    Parameters
    ----------
    F0 : array_like
        Forces (force unit), > 0.
    rf : float
        ``wf / wL1``, > 0 (default the linear resonance).
    """
    _check_model(model)
    F = np.atleast_1d(positive("F0", F0)).astype(float)
    if F.ndim != 1:
        raise ValueError(f"F0 must be a scalar or a 1-D array, got shape {F.shape}")
    rf = _scalar("rf", rf, positive)
    out = [_amplitudes(model, f, rf) for f in F]
    return ResonanceAmplitudes(rf, _ro(F), _ro([a[0] for a in out]), _ro([a[1] for a in out]),
                               _ro([a[2].x1 for a in out]), _ro([a[2].phi1 for a in out]))


@dataclass(frozen=True)
class AmplitudeForces:
    """Every force ``F0`` at which the exact orbit at ``rf`` has ``max|quantity| = target``.

    Attributes
    ----------
    roots : ndarray
        The forces (force unit), ascending; empty if none in the range.
    rf, target, quantity, F_range, per_decade
        The settings.
    extrema : ndarray
        Forces of the refined interior extrema of the amplitude (the breakpoints between the
        monotone pieces searched by brentq).
    scan : pandas.DataFrame
        The scan: ``F0`` and ``amplitude``.
    """

    roots: np.ndarray
    rf: float
    target: float
    quantity: str
    F_range: tuple
    per_decade: int
    extrema: np.ndarray
    scan: pd.DataFrame = field(repr=False)


    def __len__(self):
        return self.roots.size

    def to_frame(self) -> pd.DataFrame:
        return pd.DataFrame({"F0": self.roots, "rf": self.rf, "quantity": self.quantity,
                             "target": self.target})


def force_for_amplitude(model, rf, target, quantity="phi", F_bracket=(1e-6, 1e3),
                        per_decade=6) -> AmplitudeForces:
    """Every force ``F0`` whose exact orbit at ``rf`` has ``max|quantity| = target``.

    The orbit is the one through the smallest-magnitude Ritz root (at ``rf = 1`` the only one,
    out of phase).  Its amplitude is not monotone in ``F0`` (at ``rf = 1`` the piston's
    quasi-static motion and the pendulum mode's part of ``x`` cancel near 3 lbf for the paper's
    engine), so one bracket is not enough.  Method: a scan at ``per_decade`` points per decade
    of ``F0``; every interior extremum of the scan is refined by a bounded maximisation or
    minimisation on its two neighbouring intervals; between consecutive breakpoints (ends and
    refined extrema) the amplitude is monotone, and brentq (convergence checked) finds the
    root of each piece whose ends differ in sign.  The resolution is adequate when doubling
    ``per_decade`` finds the same roots (a test checks it for the paper's engine).

    Parameters
    ----------
    rf : float
        ``wf / wL1``, > 0.
    target : float
        Wanted amplitude: rad for ``"phi"``, model length unit for ``"x"``; > 0.
    quantity : {"phi", "x"}
    F_bracket : (float, float)
        Force range ``0 < lo < hi`` searched.
    per_decade : int
        Scan points per decade, >= 2.

    Returns
    -------
    AmplitudeForces
    """
    from scipy.optimize import brentq, minimize_scalar
    _check_model(model)
    rf = _scalar("rf", rf, positive)
    target = _scalar("target", target, positive)
    if not isinstance(quantity, str) or quantity not in ("phi", "x"):
        raise ValueError(f"quantity must be one of ['phi', 'x'], got {quantity!r}")
    F_bracket = positive("F_bracket", F_bracket)
    if F_bracket.shape != (2,) or not F_bracket[0] < F_bracket[1]:
        raise ValueError(f"F_bracket must be two forces (lo, hi) with 0 < lo < hi, got {F_bracket.tolist()!r}")
    per_decade = integer_at_least("per_decade", per_decade, 2)
    k = 0 if quantity == "x" else 1
    cache = {}

    def amp(lnF):
        if lnF not in cache:
            cache[lnF] = _amplitudes(model, float(np.exp(lnF)), rf)[k]
        return cache[lnF] - target

    lo, hi = np.log(F_bracket)
    n = int(np.ceil((hi - lo) / np.log(10) * per_decade)) + 1
    grid = np.linspace(lo, hi, n)
    a = np.array([amp(g) for g in grid])
    breaks = [grid[0]]
    for i in range(1, n - 1):
        if (a[i] - a[i - 1]) * (a[i + 1] - a[i]) < 0:          # an interior extremum
            sign = 1.0 if a[i] > a[i - 1] else -1.0             # +1: a maximum
            res = minimize_scalar(lambda s: -sign * amp(s), bounds=(grid[i - 1], grid[i + 1]),
                                  method="bounded", options={"xatol": 1e-6})
            if not res.success:
                raise RuntimeError(f"force_for_amplitude: refining the extremum near F0 = "
                                   f"{np.exp(grid[i]):.4g} failed: {res.message}")
            breaks.append(float(res.x))
    breaks.append(grid[-1])
    roots = []
    for u, v in zip(breaks[:-1], breaks[1:]):
        fu, fv = amp(u), amp(v)
        if fu == 0.0:
            roots.append(u)
        elif fu * fv < 0:
            r, info = brentq(amp, u, v, xtol=1e-10, rtol=1e-10, full_output=True)
            if not info.converged:
                raise RuntimeError(f"force_for_amplitude: brentq did not converge: {info.flag}")
            roots.append(r)
    if amp(breaks[-1]) == 0.0:
        roots.append(breaks[-1])
    scan = pd.DataFrame({"F0": np.exp(grid), "amplitude": a + target})
    return AmplitudeForces(_ro(np.exp(np.unique(roots))), rf, target, quantity,
                           tuple(float(f) for f in F_bracket), per_decade,
                           _ro(np.exp(np.array(breaks[1:-1]))), scan)
