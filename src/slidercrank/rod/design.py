"""Allowed crank speeds of a physical rod: stability zones, the static criterion, bending stress.

From the rod's data (E in psi, I in in^4, M3 and M4 in lbf s^2/in, r and L in in) the speed
parameter is ``S = E I / (M3 L^3 omega^2)`` (39) and the mechanism parameter
``Z = (1 + M4/M3) r/L`` (40).  A crank speed is *unstable* where the rod's linear equation,
under the chosen axial-force model (default the exact rigid-body force) and damping, has a
Floquet multiplier outside the unit circle (:func:`slidercrank.rod.zones.unstable_intervals`:
every zone in the window is found, edges by root-finding); each unstable range carries its
reason (parametric zone k, its growth per revolution).  Optionally a stress limit: the damped
steady-state bending stress ``sigma = E c max|w''|`` (:mod:`slidercrank.rod.steady_state`)
must stay below an allowable stress, and the lowest speed where it reaches it is found by
root-finding.

The static criterion is reported, not used: the thesis's (49), ``Z < pi^2 S``, and the same
idea for the chosen model (the first-mode stiffness ``pi^4 S + A_11(theta)`` positive at every
crank angle).  Whether it is necessary or sufficient is a result
(:attr:`SpeedRanges.static_role`), computed from the zones: zones below the static speed make it
insufficient, stable speeds above it make it unnecessary.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.optimize import brentq, minimize_scalar

from .._validate import in_range, integer_at_least, positive, scalar
from ..mechanism.kinematics import check_crank
from . import zones as _zones
from .zone_core import _A, _model, _rod

__all__ = ["speed_ranges", "SpeedRanges", "static_speed", "static_speed_parameter",
           "family_chart", "FamilyChart", "stress_speed_limit"]

PI = np.pi


def _rod_data(E, I, M3, M4, r, L):
    vals = {}
    for k, v in (("E", E), ("I", I), ("M3", M3), ("r", r), ("L", L)):
        vals[k] = float(positive(k, scalar(k, v)))
    vals["M4"] = float(in_range("M4", scalar("M4", M4), lo=0.0))
    check_crank(vals["r"], vals["L"])
    return vals


def _params(d):
    c = d["E"] * d["I"] / (d["M3"] * d["L"] ** 3)          # S = c / omega^2
    Z = (1.0 + d["M4"] / d["M3"]) * d["r"] / d["L"]
    return c, Z


def static_speed_parameter(Z, axial_force="exact", r=2.0, L=12.0):
    """Speed parameter S at which the first-mode stiffness ``pi^4 S + A_11(theta)`` first
    touches zero on the revolution (the static criterion of the model): ``-min A_11 / pi^4``
    (0 if ``A_11`` never goes negative).  ``"thesis"``: ``Z / pi^2``, eq (49).

    The minimum over theta: a 721-point sample, refined by bounded Brent around the best sample.
    """
    axial_force = _model(axial_force)
    th = np.linspace(0.0, 2 * PI, 721)
    vals = _zones.coefficients(th, Z, r, L, axial_force)[:, 0, 0]     # validates Z, r, L
    i = int(np.argmin(vals))
    Zc, rc, Lc = _rod(Z, r, L, axial_force)          # the checked values coefficients used
    a = lambda t: float(_A(np.array([float(t)]), Zc, rc, Lc, axial_force, 1)[0, 0, 0])  # noqa: E731
    res = minimize_scalar(a, bounds=(th[max(i - 1, 0)], th[min(i + 1, th.size - 1)]),
                          method="bounded", options={"xatol": 1e-12})
    amin = min(float(res.fun), float(vals[i]))
    return max(0.0, -amin / PI**4)


def static_speed(E, I, M3, M4, r, L, axial_force="exact"):
    """Crank speed (rad/s) at which the first-mode stiffness first reaches zero somewhere on the
    revolution (:func:`static_speed_parameter`); ``"thesis"`` gives (49),
    ``omega = sqrt(pi^2 E I / (Z M3 L^3))``.  Infinite if the stiffness never vanishes.
    """
    d = _rod_data(E, I, M3, M4, r, L)
    axial_force = _model(axial_force)
    c, Z = _params(d)
    S_static = static_speed_parameter(Z, axial_force, d["r"], d["L"])
    return float("inf") if S_static == 0.0 else float(np.sqrt(c / S_static))


@dataclass(frozen=True)
class SpeedRanges:
    """Allowed and unstable crank-speed ranges of one rod (:func:`speed_ranges`).

    Attributes
    ----------
    frame : pandas.DataFrame
        One row per range, ascending: ``omega_lo, omega_hi`` (rad/s), ``allowed``, ``reason``,
        ``k`` (tongue), ``max_multiplier`` (growth per revolution), ``S_lo, S_hi``.
    omega_min, omega_max : float
        The window (rad/s).
    omega_static_thesis, omega_static : float
        Static limits (rad/s): (49) and that of the chosen model (:func:`static_speed`).
    omega_stress : float
        Lowest speed where the steady-state bending stress reaches the allowable stress (NaN if
        no stress limit was asked for or it is not reached in the window).
    omega_zones : float
        Lowest unstable speed of the window (its upper end if there is none).
    omega_allowed : float
        Highest speed up to which every speed of the window is allowed (the lower of
        ``omega_zones`` and ``omega_stress``).
    limit_reason : str
        What sets ``omega_allowed``.
    S, Z : tuple / float
        Parameters: ``Z`` and the S window ``(S_min, S_max)``.
    axial_force, eta, modes : settings
    """

    frame: pd.DataFrame
    omega_min: float
    omega_max: float
    omega_static_thesis: float
    omega_static: float
    omega_stress: float
    omega_zones: float
    omega_allowed: float
    limit_reason: str
    S: tuple
    Z: float
    axial_force: str
    eta: float
    modes: int

    def to_frame(self) -> pd.DataFrame:
        """The ranges (copy of :attr:`frame`)."""
        return self.frame.copy()

    @property
    def static_role(self) -> dict:
        """Whether the model's static limit is sufficient (no unstable speed below it) and
        necessary (no allowed speed above it) in the window, from the computed ranges."""
        f = self.frame
        below = f[(~f.allowed) & (f.omega_lo < self.omega_static)]
        above = f[f.allowed & (f.omega_hi > self.omega_static)]
        return {"sufficient": below.empty, "necessary": above.empty,
                "unstable_below_static": float((np.minimum(below.omega_hi, self.omega_static)
                                                - below.omega_lo).sum()),
                "allowed_above_static": float((above.omega_hi - np.maximum(above.omega_lo,
                                                                           self.omega_static)).sum())}


def speed_ranges(E, I, M3, M4, r, L, omega_min=None, omega_max=None, axial_force="exact",
                 eta=0.02, modes=1, sigma_allow=None, c=None, area=None, tol=1e-6):
    """Allowed and unstable crank-speed ranges of a physical rod, with the reason for each.

    Parameters
    ----------
    E, I : float
        Young's modulus (psi) and second moment of area (in^4), > 0.
    M3, M4 : float
        Rod mass (> 0) and piston mass (>= 0), lbf s^2/in.
    r, L : float
        Crank and rod length (in), ``0 < r < L``.
    omega_min, omega_max : float, optional
        Window (rad/s), ``0 < omega_min < omega_max``; default 0.25 and 2 times (49).
    axial_force : {"thesis", "eq20", "pin", "exact"}
        Axial-force model (default the exact rigid-body force).
    eta : float
        Damping ratio of the first mode, in [0, 1) (default 0.02).
    modes : int
        Sine modes of the stability analysis, >= 1.
    sigma_allow : float, optional
        Allowable bending stress (psi), > 0; then the steady-state stress limit is included.
    c, area : float, optional
        Half depth of the section (in) and its area (in^2), > 0, for the stress (default: the
        thesis's 0.63 in^2 rectangle, ``c = sqrt(3 I / area)``).
    tol : float
        Unstable zones narrower than tol in S are ignored, >= 0.

    Returns
    -------
    SpeedRanges
    """
    d = _rod_data(E, I, M3, M4, r, L)
    axial_force = _model(axial_force)
    eta = float(in_range("eta", scalar("eta", eta), 0.0, 1.0, hi_open=True))
    modes = integer_at_least("modes", modes, 1)
    cS, Z = _params(d)
    w49 = float(np.sqrt(PI**2 * cS / Z))
    omega_min = 0.25 * w49 if omega_min is None else float(positive("omega_min", scalar("omega_min", omega_min)))
    omega_max = 2.0 * w49 if omega_max is None else float(positive("omega_max", scalar("omega_max", omega_max)))
    if not omega_min < omega_max:
        raise ValueError(f"omega_min must be < omega_max, got {omega_min!r}, {omega_max!r}")
    if sigma_allow is not None:
        sigma_allow = float(positive("sigma_allow", scalar("sigma_allow", sigma_allow)))
    if c is not None:
        c = float(positive("c", scalar("c", c)))
    if area is not None:
        area = float(positive("area", scalar("area", area)))
    S_lo, S_hi = cS / omega_max**2, cS / omega_min**2
    iv = _zones.unstable_intervals(Z, S_lo, S_hi, axial_force, modes, eta, d["r"], d["L"],
                                   tol=tol).to_frame()
    w = lambda S: float(np.sqrt(cS / S))  # noqa: E731
    rows = []
    for _, z in iv.iterrows():
        reason = ("divergence (no oscillation)" if z.k == 0 else
                  f"parametric zone k = {int(z.k)} of mode 1 (bending frequency ~ {int(z.k)}/2 "
                  f"per revolution), growth {z.max_multiplier:.4f} per revolution")
        rows.append(dict(omega_lo=w(z.S_hi), omega_hi=w(z.S_lo), allowed=False, reason=reason,
                         k=int(z.k), max_multiplier=float(z.max_multiplier), S_lo=z.S_lo, S_hi=z.S_hi))
    rows.sort(key=lambda x: x["omega_lo"])
    # zone edges clipped to the window come back through sqrt(cS / S) with rounding: a gap of
    # a few ulps is not a stable range
    gap = 1e-12 * omega_max
    full, start = [], omega_min
    for row in rows:
        if row["omega_lo"] > start + gap:
            full.append(dict(omega_lo=start, omega_hi=row["omega_lo"], allowed=True,
                             reason="stable", k=-1, max_multiplier=np.nan,
                             S_lo=cS / row["omega_lo"] ** 2, S_hi=cS / start**2))
        full.append(row)
        start = max(start, row["omega_hi"])
    if start < omega_max - gap:
        full.append(dict(omega_lo=start, omega_hi=omega_max, allowed=True, reason="stable", k=-1,
                         max_multiplier=np.nan, S_lo=cS / omega_max**2, S_hi=cS / start**2))
    frame = pd.DataFrame(full)
    w_stress = float("nan")
    if sigma_allow is not None:
        w_stress = stress_speed_limit(d, Z, sigma_allow, axial_force, eta, c, area,
                                      min(omega_max, w49))
    first_bad = min([r["omega_lo"] for r in rows], default=omega_max)
    allowed, reason = first_bad, (rows[0]["reason"] if rows else "window end")
    if np.isfinite(w_stress) and w_stress < allowed:
        allowed, reason = w_stress, f"bending stress reaches {sigma_allow:g} psi (steady state, eta = {eta:g})"
    return SpeedRanges(frame=frame, omega_min=omega_min, omega_max=omega_max,
                       omega_static_thesis=w49,
                       omega_static=static_speed(E, I, M3, M4, r, L, axial_force),
                       omega_stress=w_stress, omega_zones=float(first_bad),
                       omega_allowed=float(allowed), limit_reason=reason,
                       S=(S_lo, S_hi), Z=Z, axial_force=axial_force, eta=eta, modes=modes)


def _stress_at(d, Z, omega, axial_force, eta, c, area):
    """Largest steady-state bending stress (psi) over a revolution and the rod at each speed:
    ``E c max|w''|`` of :func:`slidercrank.rod.steady_state.periodic_response` (3 modes)."""
    from ..cases import THESIS_ROD
    from . import steady_state

    area = THESIS_ROD.area if area is None else float(positive("area", scalar("area", area)))
    c = float(np.sqrt(3.0 * d["I"] / area)) if c is None else float(positive("c", scalar("c", c)))
    S = d["E"] * d["I"] / (d["M3"] * d["L"] ** 3) / np.atleast_1d(omega) ** 2
    res = steady_state.periodic_response(S, Z, d["r"], d["L"], axial_force=axial_force, modes=3,
                                         eta=eta)
    return d["E"] * c * res.curvature


def stress_speed_limit(d, Z, sigma_allow, axial_force, eta, c=None, area=None, omega_top=None,
                       samples=40):
    """Lowest crank speed (rad/s) below ``omega_top`` at which the damped steady-state bending
    stress reaches ``sigma_allow`` (psi): a sweep of ``samples`` speeds from 0.1 of
    ``omega_top`` brackets the first crossing, ``brentq`` refines it; NaN if never reached.

    ``d`` is the dict of rod data of :func:`speed_ranges` (validated there).
    """
    if not isinstance(d, dict) or not {"E", "I", "M3", "M4", "r", "L"} <= set(d):
        raise ValueError("d must be a dict with keys E, I, M3, M4, r, L (see speed_ranges)")
    sigma_allow = float(positive("sigma_allow", scalar("sigma_allow", sigma_allow)))
    omega_top = float(positive("omega_top", scalar("omega_top", omega_top)))
    samples = integer_at_least("samples", samples, 4)
    om = np.linspace(0.1, 1.0, samples) * omega_top
    s = _stress_at(d, Z, om, axial_force, eta, c, area)
    over = np.flatnonzero(s >= sigma_allow)
    if over.size == 0:
        return float("nan")
    i = int(over[0])
    if i == 0:
        return float(om[0])
    f = lambda w: float(_stress_at(d, Z, w, axial_force, eta, c, area)[0]) - sigma_allow  # noqa: E731
    return float(brentq(f, om[i - 1], om[i], xtol=1e-6))


@dataclass(frozen=True)
class FamilyChart:
    """Allowed speeds of a family of rods against length (:func:`family_chart`).

    Attributes
    ----------
    summary : pandas.DataFrame
        One row per L: ``L_in, M3, Z, omega_zones, omega_allowed, limit_reason,
        omega_static_thesis, omega_static, omega_stress``.
    ranges : pandas.DataFrame
        Every range of every rod: ``L_in`` plus the columns of :meth:`SpeedRanges.to_frame`.
    """

    summary: pd.DataFrame
    ranges: pd.DataFrame

    def to_frame(self) -> pd.DataFrame:
        """The summary (copy)."""
        return self.summary.copy()


def family_chart(L_values, r, E, I, mass_per_length, M4, omega_min=None, omega_max=None, axial_force="exact",
                 eta=0.02, modes=1, sigma_allow=None, c=None, area=None, tol=1e-6):
    """:func:`speed_ranges` for rods of one section whose mass follows their length,
    ``M3 = mass_per_length * L`` (lbf s^2/in^2), on a fixed crank r (in) and piston M4.

    ``L_values``: 1-D, each > r (in).  Other parameters as in :func:`speed_ranges` (``omega_min``,
    ``omega_max`` default to each rod's own window, 0.25 and 2 times (49)).
    """
    Ls = np.atleast_1d(positive("L_values", L_values))
    if Ls.ndim != 1 or Ls.size == 0:
        raise ValueError(f"L_values must be a non-empty 1-D array, got shape {Ls.shape}")
    mpl = float(positive("mass_per_length", scalar("mass_per_length", mass_per_length)))
    rows, ranges = [], []
    for L in Ls:
        sr = speed_ranges(E, I, mpl * L, M4, r, float(L), omega_min, omega_max, axial_force, eta,
                          modes, sigma_allow, c, area, tol)
        rows.append(dict(L_in=float(L), M3=mpl * L, Z=sr.Z, omega_zones=sr.omega_zones,
                         omega_allowed=sr.omega_allowed,
                         limit_reason=sr.limit_reason, omega_static_thesis=sr.omega_static_thesis,
                         omega_static=sr.omega_static, omega_stress=sr.omega_stress))
        f = sr.to_frame()
        f.insert(0, "L_in", float(L))
        ranges.append(f)
    return FamilyChart(summary=pd.DataFrame(rows), ranges=pd.concat(ranges, ignore_index=True))
