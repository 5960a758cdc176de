"""Quantities of the Neubauer (1963) chapters that more than one chapter quotes.

Each is computed here once, so that every chapter glues the same number:

* :func:`printed_table1` and :func:`table1_audit`: all sixteen rows of Table 1 (p. 58) as
  printed, and the test of each printed Delta L and Delta X_B against appendix C, with the
  explanation of the entries that fail (copying slip, unrounded amplitude, a factor
  ``1 - (r/L)^2 sin^2 theta`` in place of its square root);
* :func:`accuracy_speed_limits`: the highest crank speed up to which a linear model stays
  within a given percentage of the full multibody model, found by root-finding;
  :func:`accuracy_study` holds it together with the sweep behind it (:func:`accuracy_sweep`), one
  picklable result that the book computes once and shares between its chapters;
* :func:`unstable_share`: the share of crank speeds between a fixed lower speed and the static
  limit (49) at which the modal equations are parametrically unstable.

Units: inch, lbf, second; angles in degrees where the name says ``_deg``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pandas as pd
from scipy.optimize import brentq

from ..cases import TABLE1, THESIS_ROD
from ..numerics.peaks import main_peaks
from ..rod import beam, modal, multibody, stability
from . import published

__all__ = ["TABLE1_EQUATIONS", "ACCURACY_TOL_PCT", "SHARE_OMEGA_MIN", "printed_table1",
           "table1_audit", "accuracy_speed_limits", "accuracy_sweep", "accuracy_study", "AccuracyStudy", "unstable_share", "main_peak_values",
           "timoshenko_frequency_ratio"]

#: Table 1's solution rows, in the printed order, and the published key prefix of each.
TABLE1_EQUATIONS = {"(20)": "neubauer.table1.20.peak{k}_{f}",
                    "(22)": "neubauer.table1.22.peak{k}_{f}",
                    "(37')": "neubauer.table1.37p.peak{k}.{f}",
                    "(42)": "neubauer.table1.42.peak{k}.{f}"}
_FIELDS = {"theta": ("theta", "theta"), "q": ("amp", "q"), "delta_L": ("delta_L", "delta_L"),
           "delta_XB": ("delta_XB", "delta_XB")}
#: Half of Table 1's 5 deg rounding of the crank angles.
ANGLE_ROUNDING_DEG = 2.5
#: The accuracy criterion of the speed sweeps: largest main-peak error, in % of the full
#: model's largest main peak.
ACCURACY_TOL_PCT = 5.0
#: Lower end of the speed window of :func:`unstable_share` (rad/s): the lowest speed of the
#: stability chapter's design chart for the r = 2 in, L = 12 in rod.
SHARE_OMEGA_MIN = 400.0
#: Speed-parameter grid of the accuracy sweep (Z = 1, r = 2 in, L = 12 in), descending S.
SWEEP_S = (2.0, 1.0, 0.7, 0.5, 0.4, 0.3, 0.26, 0.23, 0.2, 0.18, 0.16, 0.15, 0.14, 0.13, 0.12)


def _decimals(x: float) -> int:
    s = repr(float(x))
    return len(s.split(".")[1]) if "." in s and "e" not in s else 0


def _half_unit(x: float) -> float:
    """Half a unit of the last printed digit of ``x``."""
    return 0.5 * 10.0 ** -_decimals(x)


def printed_table1() -> pd.DataFrame:
    """Every entry of Table 1 (p. 58) as printed: one row per solution and main peak.

    Columns ``equation, peak, theta_deg, q, delta_L, delta_XB, source``.
    """
    recs = []
    for eq, pattern in TABLE1_EQUATIONS.items():
        fd = eq in ("(20)", "(22)")
        for k in range(1, 5):
            vals = {}
            for col, (f_fd, f_modal) in _FIELDS.items():
                e = published.get(pattern.format(k=k, f=f_fd if fd else f_modal))
                vals[col] = float(e.value)
            recs.append({"equation": eq, "peak": k, "theta_deg": vals["theta"], "q": vals["q"],
                         "delta_L": vals["delta_L"], "delta_XB": vals["delta_XB"],
                         "source": e.source})
    return pd.DataFrame.from_records(recs)


def _factor(theta_deg, lam, exact_root=True):
    s2 = np.sin(np.radians(theta_deg)) ** 2
    return np.sqrt(1.0 - lam**2 * s2) if exact_root else 1.0 - lam**2 * s2


def _factor_slope(theta_deg, lam, exact_root=True):
    """|d factor / d theta| (per rad)."""
    t = np.radians(theta_deg)
    sc = abs(np.sin(t) * np.cos(t))
    return lam**2 * sc / np.sqrt(1 - lam**2 * np.sin(t) ** 2) if exact_root else 2 * lam**2 * sc


@lru_cache(maxsize=None)
def _audit() -> pd.DataFrame:
    t = printed_table1()
    lam = TABLE1.r / TABLE1.L
    min_cos_phi = math.sqrt(1.0 - lam**2)
    recs = []
    for rec in t.itertuples():
        q, dL, dX, th = rec.q, rec.delta_L, rec.delta_XB, rec.theta_deg
        uq, uL, uX = _half_unit(q), _half_unit(dL), _half_unit(dX)
        # Delta L against pi^2 q^2 / (4 L) of the printed q
        dL_f = float(modal.rod_shortening(q, TABLE1.L))
        tol_L = uL + 2.0 * dL_f * uq / abs(q)
        dL_ok = abs(dL - dL_f) <= tol_L
        # explanation 1: Delta L from the unrounded amplitude (printed q rounded or truncated)
        q_impl = math.sqrt(4.0 * TABLE1.L * dL) / math.pi
        unrounded = (abs(q) - uq) <= q_impl < (abs(q) + 2.0 * uq)
        # explanation 2: Delta L copied from another entry (equal to all printed digits)
        others = t[(t.index != rec.Index) & (np.isclose(t.delta_L, dL, rtol=0, atol=1e-12))]
        copied_from = ", ".join(f"{e} peak {k}" for e, k in zip(others.equation, others.peak))
        # Delta X_B against Delta L times the appendix C factor, and times 1 - lam^2 sin^2
        fits = {}
        for name, root in (("root", True), ("linear", False)):
            fac = float(_factor(th, lam, root))
            tol = uX + fac * uL + dL * float(_factor_slope(th, lam, root)) * math.radians(ANGLE_ROUNDING_DEG)
            fits[name] = (dL * fac, tol, abs(dL * fac - dX) <= tol)
        ratio = dX / dL
        ratio_max = (dX + uX) / (dL - uL)
        recs.append({"equation": rec.equation, "peak": rec.peak, "theta_deg": th, "q": q,
                     "delta_L": dL, "delta_L_formula": dL_f, "tol_L": tol_L, "delta_L_ok": dL_ok,
                     "q_implied": q_impl, "unrounded_amplitude": bool(unrounded),
                     "copied_from": copied_from,
                     "delta_XB": dX, "factor": float(_factor(th, lam)),
                     "delta_XB_formula": fits["root"][0], "tol_XB": fits["root"][1],
                     "delta_XB_ok": fits["root"][2],
                     "delta_XB_linear": fits["linear"][0], "tol_XB_linear": fits["linear"][1],
                     "linear_factor_ok": fits["linear"][2],
                     "ratio": ratio, "ratio_max": ratio_max, "min_cos_phi": min_cos_phi,
                     "impossible": bool(ratio_max < min_cos_phi)})
    return pd.DataFrame.from_records(recs)


def table1_audit() -> pd.DataFrame:
    """Each printed Delta L and Delta X_B of Table 1 tested against appendix C.

    For every entry: ``delta_L_formula = pi^2 q^2/(4 L)`` of the printed amplitude with its
    printing tolerance ``tol_L`` (half a unit of the last digit of Delta L, plus the effect of
    half a unit of q) and ``delta_L_ok``; two explanations of a failing Delta L,
    ``unrounded_amplitude`` (the amplitude that gives the printed Delta L, ``q_implied``, rounds
    or truncates to the printed q) and ``copied_from`` (other entries with the same printed
    Delta L); ``delta_XB_formula = Delta L sqrt(1 - (r/L)^2 sin^2 theta)`` of the printed
    Delta L and angle with tolerance ``tol_XB`` (printing precision of both numbers and a
    2.5 deg angle rounding) and ``delta_XB_ok``; the same with the factor
    ``1 - (r/L)^2 sin^2 theta`` (``linear_factor_ok``); and ``impossible``: the printed ratio
    Delta X_B / Delta L, even stretched by the printing precision (``ratio_max``), is below
    ``cos phi >= sqrt(1 - (r/L)^2)`` at every crank angle, so no angle makes the entry
    consistent with appendix C.
    """
    return _audit().copy()


def main_peak_values(solution) -> np.ndarray:
    """The four main peaks (revolution 1 max, min; revolution 2 max, min) of a response.

    ``solution`` is a result of :func:`slidercrank.rod.modal.solve_mode` (one case),
    :func:`slidercrank.rod.beam.solve_beam` or :func:`slidercrank.rod.multibody.simulate`.
    """
    if not hasattr(solution, "peaks") or not hasattr(solution, "theta"):
        raise ValueError(f"solution must be a modal, beam or multibody result with peaks(), got "
                         f"{type(solution).__name__}")
    y = getattr(solution, "midspan", None)
    if y is None:
        y = np.asarray(solution.q)
        if y.ndim != 1:
            raise ValueError(f"solution must hold one case, got q of shape {y.shape}")
    pk = main_peaks(np.asarray(solution.theta), np.asarray(y))
    vals = pk["value"].to_numpy()[:4]
    if vals.size != 4:
        raise ValueError(f"solution must cover two revolutions (four main peaks), found {vals.size}")
    return vals


def _omega_of_S(S):
    rod = THESIS_ROD
    return float(modal.crank_speed(rod.E, rod.I, rod.M3, 12.0, S))


def _S_of_omega(omega):
    rod = THESIS_ROD
    return float(modal.speed_parameter(rod.E, rod.I, rod.M3, 12.0, omega))


@lru_cache(maxsize=None)
def _full_peaks(S):
    # two revolutions from the linear start: round-off is not amplified, so the cheaper Newton
    # variant gives the same peaks (to ~1e-8 relative), factorised by Eigen's dense LU (the
    # sparse LU's numbers to round-off, at a lower cost on this small system; the Jacobian kept
    # over steps would be cheaper still, but moves Brent's stopping point of the speed limits,
    # pinned in tests/golden/numbers.toml to 1e-6 rad/s, by a few 1e-6)
    return main_peak_values(multibody.simulate(S, 1.0, 2.0, 12.0, newton="per_step",
                                               linear_solver="eigen_dense"))


@lru_cache(maxsize=None)
def _error_pct(S, equation):
    ref = _full_peaks(S)
    lin = main_peak_values(beam.solve_beam(S, 1.0, 2.0, 12.0, equation=equation))
    return float(100.0 * np.max(np.abs(lin - ref)) / np.max(np.abs(ref)))


@lru_cache(maxsize=None)
def _limits(tol_pct):
    out = {}
    omegas = [_omega_of_S(S) for S in SWEEP_S]
    for equation in ("22", "exact_tension"):
        errs = [_error_pct(S, equation) for S in SWEEP_S]
        bad = [i for i, e in enumerate(errs) if e > tol_pct]
        if not bad:
            out[equation] = (float("inf"), omegas, errs)
            continue
        i = bad[0]
        if i == 0:
            raise ValueError(f"tol_pct = {tol_pct!r}: already exceeded at the slowest speed of "
                             f"the sweep ({omegas[0]:.0f} rad/s)")
        # at the bracket's ends Brent's method evaluates the sweep's own speeds: take their S
        # from the sweep (S -> omega -> S is not exact to the last bit, and each new S would
        # cost a full-model run and a beam solution)
        S_at = dict(zip(omegas, SWEEP_S))
        f = lambda w: _error_pct(S_at[w] if w in S_at else _S_of_omega(w), equation) - tol_pct  # noqa: E731
        w = brentq(f, omegas[i - 1], omegas[i], xtol=0.5, rtol=1e-6, maxiter=60, full_output=True)
        if not w[1].converged:
            raise RuntimeError(f"speed limit of ({equation}) at {tol_pct} %: brentq did not converge")
        out[equation] = (float(w[0]), omegas, errs)
    return out


def accuracy_speed_limits(tol_pct: float = ACCURACY_TOL_PCT) -> pd.DataFrame:
    """The crank speed up to which a linear model stays within ``tol_pct`` of the full model.

    For the thesis's rod with r = 2 in, L = 12 in, Z = 1 (M4 = 0.011 lbf s^2/in), the error of a
    linear model is the largest difference of its four main peaks from those of the full
    multibody model (:func:`slidercrank.rod.multibody.simulate`), in % of the full model's
    largest main peak.  Sweeping up in speed over :data:`SWEEP_S`, the first sweep interval in
    which the error exceeds ``tol_pct`` brackets the limit, which is then found by Brent's
    method (to 0.5 rad/s): the highest speed before the error first reaches ``tol_pct``.  The
    models are (22) with ``-K cos(theta)`` and the linear equation with the exact rigid-body
    axial force (``beam.solve_beam(..., equation="exact_tension")``), both converged.

    Parameters
    ----------
    tol_pct : float
        The accuracy criterion in percent, 0 < tol_pct < 100.

    Returns
    -------
    pandas.DataFrame
        One row per model: ``model, equation, tol_pct, omega_limit, S_limit,
        omega_static, share_of_static``.
    """
    if isinstance(tol_pct, bool) or not isinstance(tol_pct, (int, float)) or not math.isfinite(tol_pct):
        raise ValueError(f"tol_pct must be a finite real number, got {tol_pct!r}")
    if not 0.0 < tol_pct < 100.0:
        raise ValueError(f"tol_pct must lie in (0, 100) percent, got {tol_pct!r}")
    res = _limits(float(tol_pct))
    rod = THESIS_ROD
    w_static = float(modal.max_crank_speed(rod.E, rod.I, rod.M3, rod.M4, 2.0, 12.0))
    recs = []
    for equation, name in (("22", "(22) with -K cos(theta)"),
                           ("exact_tension", "exact axial force")):
        w = res[equation][0]
        recs.append({"model": name, "equation": equation, "tol_pct": float(tol_pct),
                     "omega_limit": w, "S_limit": _S_of_omega(w) if math.isfinite(w) else 0.0,
                     "omega_static": w_static, "share_of_static": w / w_static})
    return pd.DataFrame.from_records(recs)


def accuracy_sweep() -> pd.DataFrame:
    """The sweep behind :func:`accuracy_speed_limits`: error of each model at each S."""
    recs = []
    for S in SWEEP_S:
        recs.append({"S": S, "omega": _omega_of_S(S), "max_abs_full": float(np.max(np.abs(_full_peaks(S)))),
                     "err_22_pct": _error_pct(S, "22"),
                     "err_exact_tension_pct": _error_pct(S, "exact_tension")})
    return pd.DataFrame.from_records(recs)


@dataclass(frozen=True)
class AccuracyStudy:
    """Result of :func:`accuracy_study`.

    Attributes
    ----------
    tol_pct : float
        The accuracy criterion (percent of the full model's largest main peak).
    limits : pandas.DataFrame
        :func:`accuracy_speed_limits` at ``tol_pct``.
    sweep : pandas.DataFrame
        :func:`accuracy_sweep`, the errors at the sweep speeds that bracket the limits.
    """

    tol_pct: float
    limits: pd.DataFrame
    sweep: pd.DataFrame

    def to_frame(self) -> pd.DataFrame:
        """The sweep (one row per speed parameter S of :data:`SWEEP_S`)."""
        return self.sweep.copy()


def accuracy_study(tol_pct: float = ACCURACY_TOL_PCT) -> AccuracyStudy:
    """The speed limits of :func:`accuracy_speed_limits` and the sweep behind them, computed once.

    Both come from the same full-model runs; the book's chapters that show them take this one
    result from the build's shared cache (``presentation.cache.cached``) instead of running the
    multibody model again.

    Parameters
    ----------
    tol_pct : float
        The accuracy criterion in percent, 0 < tol_pct < 100.
    """
    limits = accuracy_speed_limits(tol_pct)                 # validates tol_pct
    return AccuracyStudy(tol_pct=float(tol_pct), limits=limits, sweep=accuracy_sweep())


@lru_cache(maxsize=None)
def _share():
    rod = THESIS_ROD
    sr = stability.safe_speed_ranges(rod.E, rod.I, rod.M3, rod.M4, 2.0, 12.0,
                                     omega_min=SHARE_OMEGA_MIN, omega_max=2000.0, min_width=1e-6)
    ws = float(sr.omega_static)
    inside = [(max(lo, SHARE_OMEGA_MIN), min(hi, ws)) for lo, hi in sr.unstable]
    inside = [(a, b) for a, b in inside if b > a]
    return sr, ws, inside


def unstable_share() -> dict:
    """Share of crank speeds from :data:`SHARE_OMEGA_MIN` up to the static limit (49) at which
    the modal equations (modes 1-3, undamped) are parametrically unstable.

    The thesis's rod with r = 2 in, L = 12 in; zones narrower than 1e-6 in S are ignored (as in
    the stability chapter).  Bands are clipped to the window before their widths are summed.

    Returns
    -------
    dict
        ``share`` (fraction), ``omega_min``, ``omega_static``, ``n_bands``, ``first_band``,
        ``widest_band`` (rad/s pairs).
    """
    sr, ws, inside = _share()
    widths = [b - a for a, b in inside]
    return {"share": float(sum(widths) / (ws - SHARE_OMEGA_MIN)), "omega_min": SHARE_OMEGA_MIN,
            "omega_static": ws, "n_bands": len(inside),
            "first_band": inside[0] if inside else (float("nan"),) * 2,
            "widest_band": inside[int(np.argmax(widths))] if inside else (float("nan"),) * 2}


def timoshenko_frequency_ratio(n, slenderness, shear: bool = True, nu: float = 0.3,
                               kappa: float = 5.0 / 6.0):
    """Natural frequency of mode ``n`` of a pinned-pinned Timoshenko beam over the
    Euler-Bernoulli one, with rotary inertia and (if ``shear``) shear deformation.

    For ``w = W sin(k x)``, ``psi = Psi cos(k x)``, ``k = n pi / L``, the Timoshenko equations give
    ``s g^4 x^2 - (1 + g^2 (1 + s)) x + 1 = 0`` for ``x = omega^2 / omega_EB^2``, with
    ``g = n pi / slenderness`` (``slenderness = L / sqrt(I/A)``) and ``s = E / (kappa G) =
    2 (1 + nu) / kappa`` (``s = 0``: rotary inertia only, ``x = 1 / (1 + g^2)``).  The lower root
    is the bending branch; the ratio returned is ``sqrt(x)``.

    Parameters
    ----------
    n : int or array of int
        Mode numbers, >= 1.
    slenderness : float or array
        ``L / sqrt(I/A)``, > 0.
    shear : bool
        Include shear deformation.
    nu : float
        Poisson's ratio, -1 < nu < 0.5.
    kappa : float
        Shear coefficient of the section, 0 < kappa <= 1 (5/6 for a rectangle).
    """
    n_arr = np.asarray(n)
    if n_arr.dtype == bool or not np.issubdtype(n_arr.dtype, np.integer) or np.any(n_arr < 1):
        raise ValueError(f"n must be an integer mode number >= 1, got {n!r}")
    lam = np.asarray(slenderness)
    if lam.dtype == bool or not np.issubdtype(lam.dtype, np.number) or np.iscomplexobj(lam) \
            or not np.all(np.isfinite(lam)) or np.any(lam <= 0):
        raise ValueError(f"slenderness must be a finite real number > 0, got {slenderness!r}")
    if not isinstance(shear, bool):
        raise ValueError(f"shear must be True or False, got {shear!r}")
    for name, v, lo, hi in (("nu", nu, -1.0, 0.5), ("kappa", kappa, 0.0, 1.0)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ValueError(f"{name} must be a finite real number, got {v!r}")
    if not -1.0 < nu < 0.5:
        raise ValueError(f"nu must lie in (-1, 0.5), got {nu!r}")
    if not 0.0 < kappa <= 1.0:
        raise ValueError(f"kappa must lie in (0, 1], got {kappa!r}")
    g2 = (n_arr * np.pi / lam.astype(float)) ** 2
    if not shear:
        return np.sqrt(1.0 / (1.0 + g2))
    s = 2.0 * (1.0 + nu) / kappa
    b = 1.0 + g2 * (1.0 + s)
    x = 2.0 / (b + np.sqrt(b * b - 4.0 * s * g2 * g2))      # lower root, cancellation-free
    return np.sqrt(x)
