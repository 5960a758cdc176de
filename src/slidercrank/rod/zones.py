"""Parametric-resonance zones of the elastic rod under every axial-force model.

The homogeneous linear transverse equation, projected on ``sin(n pi x/L)``, n = 1..N, is the
Hill system (primes: d/dtheta, one crank revolution = 2 pi)

``q'' + C q' + (S D + A(theta)) q = 0,   D = diag(n^4 pi^4)``,

``A_nm(theta) = (2 / (M3 omega^2)) INT_0^L N(x, theta) phi_n' phi_m' dx`` (symmetric, even in
theta, independent of S) from the rod tension ``N`` of the chosen axial-force model:

* ``"thesis"`` -- ``N = K cos(theta)`` (eq 22; ``A = diag(n^2 pi^2 Z cos theta)``);
* ``"eq20"``   -- ``K cos(theta)`` plus the rod's axial inertia ``INT_0^x m3 alpha`` (eq 20);
* ``"pin"``    -- the exact rigid-body pin force at the crank pin, uniform along the rod;
* ``"exact"``  -- the exact rigid-body axial force distribution (the best linear model).

The tensions are those of :mod:`slidercrank.rod.axial` and the modal matrices those of
:mod:`slidercrank.rod.galerkin` (the same models as
:func:`slidercrank.rod.linear.linear_response`, checked in the tests); ``A`` is affine in Z (the piston mass enters
linearly).  Damping is stiffness-proportional, ``C = 2 eta diag(n^4 pi^2 sqrt(S))``: ratio
``eta`` for the unloaded first mode, ``n^2 eta`` for mode n (the damping of
:mod:`slidercrank.rod.steady_state` and of the Exudyn rod, so that they compare like with like).

Zone search that cannot step over a zone (undamped).  Because ``A`` is even in theta, a
solution with multiplier +1 (-1) is even or odd and periodic (antiperiodic); such solutions
exist exactly at the eigenvalues S of four real symmetric Hill matrices (Fourier bases
``cos k theta``, ``sin k theta``, ``cos (k+1/2) theta``, ``sin (k+1/2) theta``, with the
generalized weight ``D``).  Each matrix gives *all* its eigenvalues below ``S_max`` at once (a
symmetric eigenproblem, no grid, truncation checked by enlarging it).  For one mode, Hill's
oscillation theorem orders them: ``P_0 < A_0 <= A_1 < P_1 <= P_2 < A_2 <= A_3 < ...`` (P
periodic, A antiperiodic), and the unstable sets are exactly ``S < P_0`` (divergence) and the
zones ``k = 1, 2, ...`` between ``A_{k-1}, A_k`` (k odd) or ``P_{k-1}, P_k`` (k even).  Zone k
is the tongue born at ``Z = 0`` from ``n^2 pi^2 sqrt(S) = k/2`` (``S_k = (k / (2 n^2
pi^2))^2``).  So every zone with edges inside the window is listed, however narrow; its
width is exact to the accuracy of the eigenvalues (~1e-12), far below the 1e-6 reporting
threshold.  With N > 1 modes the +1/-1 edges come the same way; the intervals between
consecutive edges are classified by the monodromy at their midpoint.  Combination resonances
(complex multipliers leaving the unit circle) have no +1/-1 edges: they are listed only where
a midpoint shows them (the chapter measures them on a fine scan).

Second, independent method: each edge is refined by a bracketed root finder (scipy's
elementwise ``find_root``) on one of ``u1, u1', u2, u2'`` at ``theta = pi`` (even/odd
fundamental solutions, fourth-order Magnus integration of :mod:`slidercrank.floquet.core`; the
trace of the monodromy is ``tr M = 2 (u1 u2' + u1' u2)`` for one mode; for N modes the
determinant of the matching N x N block of ``Phi(pi)``), which vanishes simply at the edge.
Both methods are reported; they agree to ~1e-10 in S.

Units: dimensionless (S, Z, eta); r and L in any consistent length unit (only r/L matters).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .._validate import finite, flag, in_range, integer_at_least, nonnegative, positive, scalar
from ..floquet import core as _core
from .zone_core import (AXIAL_FORCE_MODELS, PI, STEPS, _model, _rod, _sys, coefficients,
                        half_period, hill_edges, monodromy, spectral_radius, tongue_tip)

__all__ = ["AXIAL_FORCE_MODELS", "coefficients", "half_period", "monodromy", "spectral_radius",
           "hill_edges", "tongue_tip", "unstable_intervals", "ZoneTable", "zone_edges_chart",
           "ZoneChart", "stability_chart"]


def _window(S_min, S_max):
    S_min = float(positive("S_min", scalar("S_min", S_min)))
    S_max = float(positive("S_max", scalar("S_max", S_max)))
    if not S_min < S_max:
        raise ValueError(f"S_min must be < S_max, got S_min = {S_min!r}, S_max = {S_max!r}")
    return S_min, S_max


# -- zone search --------------------------------------------------------------------------------------
_BLOCK = {"u1": (0, 0), "u1'": (1, 0), "u2": (0, 1), "u2'": (1, 1)}


def _family_values(sysm, S, fam_idx):
    """The function of each edge's family at S (vectorised): u1, u1', u2, u2' at pi for one mode,
    the determinant of the matching N x N block of Phi(pi) for N modes."""
    N = sysm.modes
    if N == 1:
        return np.choose(fam_idx, sysm.u(S))
    Phi = sysm.half(S)
    blocks = [np.linalg.det(Phi[..., i * N:(i + 1) * N, j * N:(j + 1) * N])
              for i, j in _BLOCK.values()]
    return np.choose(fam_idx, blocks)


def _refine(sysm, edges):
    """Monodromy root of each Hill edge: a bracketed root finder (scipy's elementwise
    ``find_root``, Chandrupatla's method) on the edge's family function, bracket Hill's edge
    -+ delta, delta below half the distance to the next edge of the same family."""
    from scipy.optimize.elementwise import find_root

    names = list(_BLOCK)
    fam_idx = np.array([names.index(f) for f in edges["family"].values])
    s = edges["S"].values.astype(float)
    delta = np.full(s.size, 1e-6)
    for f in range(4):
        idx = np.flatnonzero(fam_idx == f)
        if idx.size > 1:
            gap = np.diff(s[idx])
            near = np.minimum(np.r_[np.inf, gap], np.r_[gap, np.inf])
            delta[idx] = np.minimum(delta[idx], 0.45 * near)
    out = np.full(s.size, np.nan)
    ok = s - delta > 0                 # edges at S <= 0 (a soft rod's divergence) stay Hill's
    if not np.any(ok):
        return out
    lo, hi, fi = s[ok] - delta[ok], s[ok] + delta[ok], fam_idx[ok]
    flo, fhi = _family_values(sysm, lo, fi), _family_values(sysm, hi, fi)
    if np.any(flo * fhi > 0):
        bad = float(s[ok][np.flatnonzero(flo * fhi > 0)[0]])
        raise RuntimeError(f"edge refinement: the monodromy does not change sign around Hill's "
                           f"edge S = {bad:.12g} (Z = {sysm.Z}, axial_force = {sysm.force!r})")
    res = find_root(lambda x, f: _family_values(sysm, x, f.astype(int)), (lo, hi), args=(fi,),
                    tolerances=dict(xatol=1e-15, xrtol=4e-15, fatol=0.0, frtol=0.0), maxiter=100)
    if not np.all(res.success):
        raise RuntimeError("edge refinement did not converge (find_root) for S = "
                           f"{s[ok][~res.success][:3]} (axial_force = {sysm.force!r}, Z = {sysm.Z})")
    out[ok] = res.x
    return out


def _pairs_one_mode(edges, sysm):
    """Zones of a scalar Hill equation from the oscillation-theorem ordering of its edges."""
    per = (edges.multiplier == 1).to_numpy()
    cols = [edges[c].to_numpy() for c in ("S", "S_mono", "family")]
    P = [c[per] for c in cols]                      # S, S_mono, family of the +1 edges, in order
    A = [c[~per] for c in cols]
    zones = [(0, 1, -np.inf, P[0][0], np.nan, P[1][0], None, P[2][0])]
    k = 1
    while True:
        F, m = (A, -1) if k % 2 else (P, 1)
        i0, i1 = k - 1, k
        if i1 >= len(F[0]):
            break
        zones.append((k, m, F[0][i0], F[0][i1], F[1][i0], F[1][i1], F[2][i0], F[2][i1]))
        k += 1
    # Hill's ordering P0 < A0 <= A1 < P1 <= P2 < A2 <= A3 < ...: check it (truncation, round-off)
    seq = [z[3] for z in zones]
    if np.any(np.diff(seq) < -1e-10):
        raise RuntimeError(f"Hill's edges violate the oscillation ordering (axial_force = "
                           f"{sysm.force!r}, Z = {sysm.Z})")
    return zones


@dataclass(frozen=True)
class ZoneTable:
    """Unstable S intervals of one case (the result of :func:`unstable_intervals`).

    Attributes
    ----------
    Z, r, L, axial_force, modes, eta, S_min, S_max, tol :
        The settings (``tol``: zones of width <= tol are not listed).
    frame : pandas.DataFrame
        See :meth:`to_frame`.
    truncation_change : float
        Largest change of a Hill edge when the Fourier truncation grows by 8 harmonics.
    max_edge_difference : float
        Largest ``|Hill - monodromy|`` over the edges in the window (undamped), NaN if none.
    """

    Z: float
    r: float
    L: float
    axial_force: str
    modes: int
    eta: float
    S_min: float
    S_max: float
    tol: float
    frame: pd.DataFrame
    truncation_change: float
    max_edge_difference: float

    def to_frame(self) -> pd.DataFrame:
        """One row per zone: ``k`` (tongue, mode-1 numbering; -1 if unknown), ``multiplier``
        (+1, -1 at the edges; 0 for a combination zone), ``S_lo, S_hi, width, max_multiplier``
        (clipped to the window), ``S_lo_hill, S_hi_hill`` (Hill's edges, unclipped) and
        ``edge_difference`` (largest ``|Hill - monodromy|`` of the zone's edges; NaN when damped or
        not refined)."""
        return self.frame.copy()


def _max_rho(sysm, eta, intervals, samples=65):
    """Largest max |mu| on each interval (lo, hi): samples in one batch, then a second batch
    around the best sample (two monodromy evaluations for all zones).  Returns (best, argmax)."""
    iv = np.asarray(intervals, float).reshape(-1, 2)
    if iv.size == 0:
        return np.zeros(0), np.zeros(0)
    t = np.linspace(0.0, 1.0, samples)
    x = iv[:, :1] + (iv[:, 1:] - iv[:, :1]) * t
    v = _rho(sysm, x, eta)
    i = np.argmax(v, axis=1)
    h = (iv[:, 1] - iv[:, 0]) / (samples - 1)
    c = x[np.arange(len(iv)), i]
    x2 = np.clip(c[:, None] + h[:, None] * np.linspace(-1.0, 1.0, samples), iv[:, :1], iv[:, 1:])
    v2 = _rho(sysm, x2, eta)
    j = np.argmax(v2, axis=1)
    best = np.maximum(v.max(axis=1), v2.max(axis=1))
    arg = np.where(v2.max(axis=1) >= v.max(axis=1), x2[np.arange(len(iv)), j], c)
    return best, arg


def unstable_intervals(Z, S_min, S_max, axial_force="thesis", modes=1, eta=0.0, r=2.0, L=12.0,
                       tol=1e-6, refine=True, growth=True):
    """Every unstable zone in ``S_min < S < S_max`` wider than ``tol``, edges by root-finding.

    Undamped, the edges are Hill's eigenvalues (complete spectra, module docstring), each
    refined on the monodromy by a bracketed root finder (the reported ``S_lo, S_hi``).
    Damped (stiffness-proportional damping ``2 eta n^4 pi^2 sqrt(S) q_n'``), a damped zone lies
    inside an undamped zone (one mode: the multipliers are exactly ``exp(-2 pi eta pi^2
    sqrt(S))`` times those of the undamped problem at ``S (1 - eta^2)``); each undamped zone is
    searched for ``max |mu| > 1`` (65 samples, then 65 more around the best one) and its damped
    edges are found by a bracketed root finder on ``max |mu| - 1`` (several modes with damping:
    a full-revolution Magnus integration per point, slow).

    Parameters
    ----------
    Z : float
        Mechanism parameter, >= 0 (``"thesis"``) or >= r/L (the others).
    S_min, S_max : float
        Window, ``0 < S_min < S_max``.
    axial_force : {"thesis", "eq20", "pin", "exact"}
        Axial-force model.
    modes : int
        Sine modes, >= 1.
    eta : float
        Damping ratio of the unloaded first mode, in [0, 1).
    r, L : float
        Crank and rod length, ``0 < r < L`` (only r/L matters).
    tol : float
        Zones of width <= tol (in S, after clipping) are not listed; ``0 <= tol < S_max - S_min``.
    refine : bool
        Refine every edge on the monodromy (default).  ``False`` (undamped only): Hill's edges
        alone (``edge_difference`` NaN).
    growth : bool
        Find each zone's largest multiplier (default); ``False``: ``max_multiplier`` NaN.

    Returns
    -------
    ZoneTable
    """
    axial_force = _model(axial_force)
    S_min, S_max = _window(S_min, S_max)
    eta = float(in_range("eta", scalar("eta", eta), 0.0, 1.0, hi_open=True))
    tol = float(nonnegative("tol", scalar("tol", tol)))
    if tol >= S_max - S_min:
        raise ValueError(f"tol must be < S_max - S_min = {S_max - S_min!r} (no zone could be "
                         f"listed), got {tol!r}")
    refine, growth = flag("refine", refine), flag("growth", growth)
    if not growth and eta > 0:
        raise ValueError(f"growth=False needs eta = 0 (damped zones come from the growth), got eta = {eta!r}")
    if not refine and eta > 0:
        raise ValueError(f"refine=False needs eta = 0 (damped edges come from the monodromy), got eta = {eta!r}")
    sysm = _sys(Z, r, L, axial_force, modes)
    # coupled modes: classification and growth with half the steps (monodromy error ~2e-9,
    # far below the 1e-7 threshold and the 4 digits of a growth factor); edges keep STEPS
    fast = sysm if sysm.modes == 1 else _sys(Z, r, L, axial_force, modes, STEPS // 2)
    shrink = 1.0 - eta**2
    cap = 2.0 * S_max + 0.05 if sysm.modes == 1 else 1.1 * S_max + 0.01
    edges = hill_edges(sysm.Z, cap, sysm.r, sysm.L, axial_force, sysm.modes)
    trunc = float(edges["truncation_change"].iloc[0]) if len(edges) else 0.0
    near = (edges.S > S_min * shrink * 0.9) & (edges.S < S_max * shrink * 1.1)
    mono = np.full(len(edges), np.nan)
    sub = edges[near].reset_index()
    if len(sub) and refine and eta == 0.0:    # damped edges come from max |mu| - 1 below
        mono[sub["index"].values] = _refine(sysm, sub)
    edges = edges.assign(S_mono=np.where(np.isnan(mono), edges.S, mono))
    if sysm.modes == 1:
        zones = _pairs_one_mode(edges, sysm)
    else:
        zones = _classify(edges, fast, cap, S_min * shrink * 0.9, S_max * shrink * 1.1)
    cand = []
    for k, m, lo_h, hi_h, lo_m, hi_m, _, _ in zones:
        lo_m = lo_h if np.isnan(lo_m) else lo_m
        lo_s, hi_s = lo_m / shrink, hi_m / shrink              # undamped zone of the damped problem
        if hi_s <= S_min or lo_s >= S_max:
            continue
        diff = (np.nanmax([abs(lo_h - lo_m) if np.isfinite(lo_h) else np.nan, abs(hi_h - hi_m)])
                if refine and eta == 0.0 else np.nan)
        cand.append((k, m, max(lo_s, S_min), min(hi_s, S_max), lo_h / shrink, hi_h / shrink, diff))
    if growth:
        best, arg = _max_rho(fast, eta, [(c[2], c[3]) for c in cand], 65 if sysm.modes == 1 else 33)
    else:
        best = arg = np.full(len(cand), np.nan)
    if eta > 0:
        keep = [i for i, mx in enumerate(best) if mx > 1.0]
        cand = [cand[i] for i in keep]
        best, arg = best[keep], arg[keep]
        edges_d = _damped_edges(fast, eta, [(c[2], c[3]) for c in cand], arg, S_min, S_max)
        cand = [c[:2] + e + c[4:] for c, e in zip(cand, edges_d)]
    rows = []
    for (k, m, a, b, lo_h, hi_h, diff), mx in zip(cand, best):
        if b - a <= tol:
            continue
        rows.append(dict(k=k, multiplier=m, S_lo=a, S_hi=b, width=b - a, max_multiplier=mx,
                         S_lo_hill=lo_h, S_hi_hill=hi_h, edge_difference=diff))
    cols = ["k", "multiplier", "S_lo", "S_hi", "width", "max_multiplier", "S_lo_hill",
            "S_hi_hill", "edge_difference"]
    frame = pd.DataFrame(rows, columns=cols)
    inwin = frame["edge_difference"].dropna()
    return ZoneTable(Z=sysm.Z, r=sysm.r, L=sysm.L, axial_force=axial_force, modes=sysm.modes,
                     eta=eta, S_min=S_min, S_max=S_max, tol=tol, frame=frame,
                     truncation_change=trunc,
                     max_edge_difference=float(inwin.max()) if len(inwin) else float("nan"))


def _rho(sysm, S, eta):
    return np.max(np.abs(np.linalg.eigvals(sysm.monodromy(np.asarray(S, float), eta))), axis=-1)


def _damped_edges(sysm, eta, intervals, peaks, S_min, S_max):
    """Edges of each damped zone inside its undamped zone [a, b]: a bracketed root finder
    (scipy's elementwise ``find_root``, all edges at once) on ``max |mu| - 1`` from the peak to
    each end (at an undamped edge the damped radius is ``exp(-2 pi beta) < 1``; a window end
    where the damped zone is still open is kept)."""
    from scipy.optimize.elementwise import find_root

    if len(intervals) == 0:
        return []
    iv = np.asarray(intervals, float)
    a, b, pk = iv[:, 0], iv[:, 1], np.asarray(peaks, float)
    g = lambda x: _rho(sysm, x, eta) - 1.0  # noqa: E731
    ga, gb = g(a), g(b)
    lo_open = (a == S_min) & (ga > 0)
    hi_open = (b == S_max) & (gb > 0)
    lo_b = np.where(lo_open, pk, a)          # dummy brackets where the edge is the window end
    hi_b = np.where(hi_open, pk, b)
    x_lo = np.r_[lo_b, pk]
    x_hi = np.r_[pk, hi_b]
    active = np.r_[~lo_open, ~hi_open]
    out = np.r_[a, b].astype(float)
    if np.any(active):
        res = find_root(g, (x_lo[active], x_hi[active]),
                        tolerances=dict(xatol=1e-12, xrtol=1e-12, fatol=0.0, frtol=0.0), maxiter=200)
        if not np.all(res.success):
            raise RuntimeError(f"damped zone edges did not converge (find_root) for eta = {eta}, "
                               f"Z = {sysm.Z}, axial_force = {sysm.force!r}")
        out[active] = res.x
    n = len(iv)
    return [(float(out[i]), float(out[n + i])) for i in range(n)]


def _classify(edges, sysm, cap, lo_win, hi_win):
    """Coupled modes: intervals between consecutive +1/-1 edges, unstable where the midpoint's
    monodromy has max |mu| > 1 + 1e-7; adjacent unstable intervals merged.  Only intervals that
    meet [lo_win, hi_win] are evaluated."""
    s = np.sort(edges["S_mono"].values)
    s = s[s < cap]
    bounds = np.r_[-np.inf, s]
    mids = np.array([0.5 * (max(lo, 0.0) + hi) for lo, hi in zip(bounds[:-1], bounds[1:])])
    mids = np.where(mids > 0, mids, 1e-6)
    meet = (bounds[1:] > lo_win) & (bounds[:-1] < hi_win)
    rad = np.zeros(mids.size)
    if np.any(meet):
        rad[meet] = np.max(np.abs(np.linalg.eigvals(sysm.monodromy(mids[meet]))), axis=-1)
    hill = dict(zip(edges["S_mono"].values, edges["S"].values))
    out = [[lo, hi, bool(hi <= 0 or r > 1 + 1e-7)]
           for lo, hi, r in zip(bounds[:-1], bounds[1:], rad)]
    zones, cur = [], None
    for lo, hi, bad in out:
        if bad and cur is not None and cur[1] == lo:
            cur[1] = hi
        elif bad:
            cur = [lo, hi]
            zones.append(cur)
    # label: the tongue k of the one-mode equation (same model) that overlaps the zone most;
    # -1 where none does (a zone of a higher mode, or a combination resonance)
    one = _sys(sysm.Z, sysm.r, sysm.L, sysm.force, 1)
    e1 = hill_edges(sysm.Z, cap * 1.5 + 0.05, sysm.r, sysm.L, sysm.force, 1)
    ref = _pairs_one_mode(e1.assign(S_mono=e1.S), one)
    res = []
    for lo, hi in zones:
        ov = [(min(hi, z[3]) - max(lo, z[2]), z[0]) for z in ref]
        best = max(ov) if ov else (0.0, -1)
        k = best[1] if best[0] > 0 else -1
        if k == -1 and np.isfinite(lo):         # a narrow zone moved off its one-mode twin
            mid = 0.5 * (lo + hi)
            dist = [(abs(mid - 0.5 * (z[2] + z[3])), z[0]) for z in ref[1:]]
            d, kk = min(dist) if dist else (np.inf, -1)
            k = kk if d < 0.01 * mid else -1
        res.append((k, 0, hill.get(lo, lo), hill[hi], lo, hi, None, None))
    return res


# -- charts -------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ZoneChart:
    """Zone edges against Z (one :func:`unstable_intervals` per Z): the lines of an (S, Z) chart.

    Attributes
    ----------
    axial_force, modes, eta, S_min, S_max, r, L : settings
    frame : pandas.DataFrame
        One row per (Z, zone): ``Z, k, S_lo, S_hi, width, max_multiplier``.
    """

    axial_force: str
    modes: int
    eta: float
    S_min: float
    S_max: float
    r: float
    L: float
    frame: pd.DataFrame

    def to_frame(self) -> pd.DataFrame:
        """The edge table (copy)."""
        return self.frame.copy()


def zone_edges_chart(Z_values, S_min, S_max, axial_force="thesis", modes=1, eta=0.0, r=2.0,
                     L=12.0, tol=0.0, refine=False):
    """Zone edges of every tongue for each Z in ``Z_values`` (1-D, non-empty), by root-finding.

    Parameters as in :func:`unstable_intervals` (``refine`` default False: Hill's edges, which
    agree with the monodromy's to ~1e-10).  Returns a :class:`ZoneChart`; a tongue's
    edges ``S_lo(Z)``, ``S_hi(Z)`` drawn against Z are the chart's boundary lines.
    """
    Zs = np.atleast_1d(finite("Z_values", Z_values))
    if Zs.ndim != 1 or Zs.size == 0:
        raise ValueError(f"Z_values must be a non-empty 1-D array, got shape {Zs.shape}")
    eta = float(in_range("eta", scalar("eta", eta), 0.0, 1.0, hi_open=True))
    refine = flag("refine", refine)
    frames = []
    for Z in Zs:
        f = unstable_intervals(float(Z), S_min, S_max, axial_force, modes, eta, r, L, tol,
                               refine=refine, growth=refine or eta > 0).to_frame()
        f.insert(0, "Z", float(Z))
        frames.append(f[["Z", "k", "S_lo", "S_hi", "width", "max_multiplier"]])
    frame = pd.concat(frames, ignore_index=True)
    return ZoneChart(axial_force=_model(axial_force), modes=int(modes), eta=float(eta),
                     S_min=float(S_min), S_max=float(S_max), r=float(r), L=float(L), frame=frame)


def stability_chart(S_values, Z_values, axial_force="exact", r=2.0, L=12.0, eta=0.0, steps=STEPS):
    """``max |mu|`` of the one-mode equation on the grid ``Z_values x S_values`` (shape
    ``(Z.size, S.size)``), one vectorised Magnus pass.

    ``A(theta)`` is affine in Z (the piston mass enters the tension linearly), so the
    coefficients are computed at two values of Z and combined for the whole grid.
    """
    axial_force = _model(axial_force)
    S = np.atleast_1d(positive("S_values", S_values))
    Zs = np.atleast_1d(finite("Z_values", Z_values))
    if S.ndim != 1 or Zs.ndim != 1 or S.size == 0 or Zs.size == 0:
        raise ValueError("S_values and Z_values must be non-empty 1-D arrays")
    eta = float(in_range("eta", scalar("eta", eta), 0.0, 1.0, hi_open=True))
    steps = integer_at_least("steps", steps, 8)
    r, L = float(positive("r", scalar("r", r))), float(positive("L", scalar("L", L)))
    Z0 = 0.0 if axial_force == "thesis" else r / L
    _rod(max(Zs.max(), Z0), r, L, axial_force)               # r < L
    if Zs.min() < Z0:
        raise ValueError(f"Z_values must be >= {Z0!r} for axial_force={axial_force!r} (a piston mass "
                         f">= 0 needs Z >= r/L), got {float(Zs.min())!r}")
    s0, s1 = _sys(Z0, r, L, axial_force, 1, steps), _sys(Z0 + 1.0, r, L, axial_force, 1, steps)
    s0.prefill(PI, steps)
    s1.prefill(PI, steps)
    SS, ZZ = np.meshgrid(S, Zs)
    beta = eta * PI**2 * np.sqrt(SS)
    kS = PI**4 * SS - beta**2
    dZ = ZZ - Z0

    def A(t):
        a0 = s0.a11(t)
        return (0.0, 1.0, -(kS + a0 + dZ * (s1.a11(t) - a0)), 0.0)
    A._vector_t = True

    Phi = _core.monodromy(A, 0.0, PI, steps, shape=SS.shape)
    m00, m01, m10, m11 = Phi[..., 0, 0], Phi[..., 0, 1], Phi[..., 1, 0], Phi[..., 1, 1]
    tr = np.abs(2.0 * (m00 * m11 + m10 * m01))           # |tr M|, det Phi = 1
    rad = 0.5 * (tr + np.sqrt(np.maximum(tr * tr - 4.0, 0.0)))
    rad = np.where(tr > 2.0, rad, 1.0)
    return rad * np.exp(-2 * PI * beta)
