"""Bifurcations of the forced orbits of Ansari & Khan's eqs (4): folds, symmetry-breaking
branch points and period doublings, detected from test functions on the Floquet multipliers,
located by an augmented (bordered) Newton solve, and followed in two parameters.

Test functions (``P = d Phi_pi / d y0`` the half-period Jacobian of a symmetric orbit,
``M = d Phi_2pi / d y0`` the monodromy; on a symmetric orbit ``M = P^2``, see
:mod:`slidercrank.pendulum.fullperiod`).  A symmetric orbit is a fixed point of the half map
``H(y) = -Phi_pi(y)``, ``H' = -P``:

* fold of the symmetric family: ``H'`` has eigenvalue +1, ``det(P + I) = 0``;
* symmetry-breaking pitchfork: ``H'`` has eigenvalue -1 (a multiplier of ``M`` through +1
  with an antisymmetric eigenvector), ``det(P - I) = 0``;
* period doubling: a multiplier of ``M`` through -1, ``det(M + I) = 0``;
* on an asymmetric orbit: fold ``det(M - I) = 0``, period doubling ``det(M + I) = 0``;
  ``det(M - I)`` also vanishes at a *branch point*, where ``E = [M - I | dG/dw]`` drops to
  rank 3 and two families cross with no turn in ``w`` (generic on the tilted families, which
  are reversible); :func:`detect` tells the two apart by the rank of E and locates a branch
  point by :func:`locate_branch_point` (the fold's augmented system is singular there).

A sign change between two neighbouring orbits of a branch brackets a point.  It is located by
Newton on the augmented system ``R(y0, w) = 0`` (the half-period symmetric residual
``Phi_pi(y0) + y0``, regular at a pitchfork, or the full-period residual), plus ``g(y0, w) = 0``
where ``g`` is the bordered scalar of ``[[A, b], [c^T, 0]] [v; g] = [0; 1]`` (``A`` the
matrix of the test function, ``b, c`` its left and right singular vectors at the start): ``g``
vanishes exactly where ``A`` is singular and is smooth there.  ``R``'s Jacobian is analytic
(variational equations); ``g``'s gradient is a central difference.  Units as in the model.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .._validate import integer_at_least, positive, scalar
from . import _branch_point, _flow, _locus
from ._augmented import _g_only, _system
from .fullperiod import (Branch, PeriodicOrbit, _check_model, continue_branch,
                         _orbit_from_state, shoot)

__all__ = ["Bifurcation", "test_functions", "locate", "locate_branch_point", "detect",
           "switch_branch",
           "symmetric_branches", "bifurcation_points", "symmetry_breaking_points",
           "two_parameter_locus", "shaken_pendulum_threshold", "KINDS"]

KINDS = ("fold", "symmetry-breaking", "period-doubling")
BRANCH_POINT = "branch-point"
_SYMMETRIC_TOL = 1e-7
#: sigma_4 / sigma_1 of the scaled ``[M - I | dG/dw]`` at the fold system's solution below
#: which the zero of ``det(M - I)`` is tried as a branch point (rank 3).  On the tilted family
#: at 500 lbf it is 9e-4 to 5e-2 at the three folds and 3e-6 to 1e-5 where the (singular) fold
#: system stops near the two branch points (about 1e-15 at the branch points themselves)
_RANK_TOL = 1e-4


def test_functions(orbit) -> dict:
    """Values of the test functions of ``orbit`` (a :class:`PeriodicOrbit`).

    Returns
    -------
    dict
        ``fold``, ``symmetry-breaking`` (NaN on an asymmetric orbit) and ``period-doubling``.
    """
    if not isinstance(orbit, PeriodicOrbit):
        raise ValueError(f"orbit must be a PeriodicOrbit, got {type(orbit).__name__}")
    I4 = np.eye(4)
    M = orbit.monodromy
    if orbit.asymmetry < _SYMMETRIC_TOL:
        P = orbit.half
        return {"fold": float(np.linalg.det(P + I4)), "symmetry-breaking": float(np.linalg.det(P - I4)),
                "period-doubling": float(np.linalg.det(M + I4))}
    return {"fold": float(np.linalg.det(M - I4)), "symmetry-breaking": float("nan"),
            "period-doubling": float(np.linalg.det(M + I4))}


@dataclass(frozen=True)
class Bifurcation:
    """A located bifurcation point.

    Attributes
    ----------
    kind : str
        One of ``KINDS``, or ``"branch-point"`` (:func:`locate_branch_point`).
    orbit : PeriodicOrbit
        The orbit at the point.
    null_vector : ndarray, shape (4,)
        Kernel of the test function's matrix (for a pitchfork: the direction of the daughter
        family in ``y0``).
    symmetric : bool
        Located with the half-period (symmetric) residual.
    iterations : int
    g : float
        Final bordered test function (0 at the point; at a branch point the larger of its two
        bordered functions).
    """

    kind: str
    orbit: PeriodicOrbit
    null_vector: np.ndarray
    symmetric: bool
    iterations: int
    g: float

    @property
    def rf(self) -> float:
        return self.orbit.rf


def locate(model, orbit, kind, tol=1e-12, maxiter=40, symmetric=None) -> Bifurcation:
    """Locate a bifurcation of ``kind`` near ``orbit`` by augmented Newton.

    Parameters
    ----------
    model : AnsariKhanModel
    orbit : PeriodicOrbit
        A guess (e.g. interpolated between two orbits that bracket a sign change).
    kind : {"fold", "symmetry-breaking", "period-doubling"}
    tol : float
        On the residual and on the relative Newton step in ``w``.
    symmetric : bool, optional
        Use the symmetric (half-period) system; default: whether ``orbit`` is symmetric.

    Raises
    ------
    RuntimeError
        If Newton does not converge (the message names the kind, rf and residual).
    """
    _check_model(model)
    if not isinstance(orbit, PeriodicOrbit):
        raise ValueError(f"orbit must be a PeriodicOrbit, got {type(orbit).__name__}")
    if not isinstance(kind, str) or kind not in KINDS:
        raise ValueError(f"kind must be one of {list(KINDS)!r}, got {kind!r}")
    tol = float(positive("tol", scalar("tol", tol)))
    maxiter = integer_at_least("maxiter", maxiter, 1)
    if symmetric is None:
        symmetric = orbit.asymmetry < _SYMMETRIC_TOL
    elif not isinstance(symmetric, (bool, np.bool_)):
        raise ValueError(f"symmetric must be True, False or None, got {symmetric!r}")
    symmetric = bool(symmetric)
    if kind == "symmetry-breaking" and not symmetric:
        raise ValueError("kind 'symmetry-breaking' needs a symmetric orbit (symmetric=True)")
    F0 = orbit.F0
    n = orbit.n_steps
    z = np.concatenate((orbit.y0, [orbit.omega]))
    *_, A0 = _system(model, z, F0, kind, symmetric, None, None, n)
    U, _, Vt = np.linalg.svd(A0)
    b, c = U[:, -1], Vt[-1]
    sc = np.concatenate((np.abs(orbit.samples).max(axis=0), [orbit.omega]))
    sc = np.maximum(sc, 1e-8 * sc.max())
    for it in range(1, maxiter + 1):
        R, JR, _, g, v, _ = _system(model, z, F0, kind, symmetric, b, c, n)
        grad = np.empty(5)
        for i in range(5):
            e = np.zeros(5)
            e[i] = 1e-6 * sc[i]
            grad[i] = (_g_only(model, z + e, F0, kind, symmetric, b, c, n)
                       - _g_only(model, z - e, F0, kind, symmetric, b, c, n)) / (2 * e[i])
        Jac = np.vstack((JR, grad))
        d = np.linalg.solve(Jac, -np.concatenate((R, [g])))
        z = z + d
        if abs(d[4]) < tol * z[4] and np.max(np.abs(d[:4]) / sc[:4]) < 1e-8 \
                and np.max(np.abs(R)) < 1e-9 * sc[:4].max():
            o = _orbit_from_state(model, F0, z[4], z[:4], n, it)
            return Bifurcation(kind, o, v / np.linalg.norm(v), symmetric, it, float(g))
    raise RuntimeError(f"locating the {kind} near rf = {orbit.rf:.6g} did not converge in "
                       f"{maxiter} iterations (|R| = {np.max(np.abs(R)):.3g}, g = {g:.3g})")


def _scales(orbit):
    sc = np.concatenate((np.abs(orbit.samples).max(axis=0), [orbit.omega]))
    return np.maximum(sc, 1e-8 * sc.max())


def locate_branch_point(model, orbit, tol=1e-12, maxiter=40) -> Bifurcation:
    """Locate a branch point of the full-period orbits near ``orbit``: where
    ``[M - I | dG/dw]`` has rank 3 (two families cross, ``det(M - I) = 0`` with no fold), by
    Newton on the regular system of ``slidercrank.pendulum._branch_point``.

    Raises
    ------
    RuntimeError
        If Newton does not converge, or converges to a point of the unfolded system with
        ``beta != 0`` (a near-miss, not a branch point of the orbits themselves).
    """
    _check_model(model)
    if not isinstance(orbit, PeriodicOrbit):
        raise ValueError(f"orbit must be a PeriodicOrbit, got {type(orbit).__name__}")
    tol = float(positive("tol", scalar("tol", tol)))
    maxiter = integer_at_least("maxiter", maxiter, 1)
    sc = _scales(orbit)
    z, beta, it, null, g = _branch_point.solve(model, orbit.y0, orbit.omega, orbit.F0,
                                               orbit.n_steps, sc, tol, maxiter)
    if abs(beta) > 1e-9 * sc[:4].max():
        raise RuntimeError(f"branch-point system near rf = {orbit.rf:.6g} converged with the "
                           f"unfolding parameter beta = {beta:.3g} != 0: no branch point here")
    o = _orbit_from_state(model, orbit.F0, z[4], z[:4], orbit.n_steps, it)
    return Bifurcation(BRANCH_POINT, o, null, False, it, g)


def _fold_or_branch_point(model, guess):
    """A zero of ``det(M - I)`` on an asymmetric branch: the fold's augmented Newton, then the
    rank of ``[M - I | dG/dw]`` at its solution decides; where it is (nearly) 3, or the fold
    system does not settle, the point is located by :func:`locate_branch_point`."""
    fold, fold_error = None, "rank 3 at the point"
    try:
        fold = locate(model, guess, "fold", symmetric=False)
        o = fold.orbit
        E = _branch_point.jacobian(model, o.y0, o.omega, o.F0, o.n_steps)[1]
        if _branch_point.rank_ratio(E, _scales(o)) > _RANK_TOL:
            return fold
    except (RuntimeError, np.linalg.LinAlgError) as err:
        fold_error = str(err)
    try:
        return locate_branch_point(model, guess)
    except (RuntimeError, np.linalg.LinAlgError) as err:
        if fold is not None:
            return fold
        raise RuntimeError(f"neither a fold ({fold_error}) nor a branch point ({err})") from err


def _interpolate(model, a, b, ta, tb):
    s = ta / (ta - tb)
    y0 = a.y0 + s * (b.y0 - a.y0)
    w = a.omega + s * (b.omega - a.omega)
    return _orbit_from_state(model, a.F0, w, y0, a.n_steps)


def detect(model, branch) -> list:
    """Every sign change of a test function between neighbouring orbits of ``branch``,
    located (:func:`locate`; a zero of ``det(M - I)`` on an asymmetric branch where
    ``[M - I | dG/dw]`` has rank 3 by :func:`locate_branch_point`).  Neighbours are compared
    only when both are symmetric or both asymmetric (the test functions differ).

    Returns
    -------
    list of (Bifurcation or str, int)
        The point (or, where Newton failed, a message saying so) and the index of the orbit
        before it on the branch.
    """
    _check_model(model)
    if not isinstance(branch, Branch):
        raise ValueError(f"branch must be a Branch, got {type(branch).__name__}")
    out = []
    tests = [test_functions(o) for o in branch.orbits]
    for i in range(len(tests) - 1):
        sym = bool(np.isfinite(tests[i]["symmetry-breaking"]))
        if sym != bool(np.isfinite(tests[i + 1]["symmetry-breaking"])):
            # like with like: the fold test is det(P + I) on a symmetric orbit and det(M - I)
            # on an asymmetric one; at the pitchfork that joins them det(M - I) = 0 exactly
            continue
        for kind in KINDS:
            ta, tb = tests[i][kind], tests[i + 1][kind]
            if not (np.isfinite(ta) and np.isfinite(tb)) or np.sign(ta) == np.sign(tb):
                continue
            guess = _interpolate(model, branch.orbits[i], branch.orbits[i + 1], ta, tb)
            try:
                if kind == "fold" and not sym:
                    out.append((_fold_or_branch_point(model, guess), i))
                else:
                    out.append((locate(model, guess, kind, symmetric=sym), i))
            except (RuntimeError, np.linalg.LinAlgError) as err:
                out.append((f"{kind} between rf = {branch.orbits[i].rf:.6g} and "
                            f"{branch.orbits[i + 1].rf:.6g} not located: {err}", i))
    return out


def switch_branch(model, point, side=1, rf_min=0.1, rf_max=12.0, max_steps=60, h0=0.02,
                  label="daughter") -> Branch:
    """Follow the asymmetric (tilted) family born at a symmetry-breaking point.

    The predictor leaves the point along the kernel ``v`` of ``P - I`` (antisymmetric, so the
    full-period continuation leaves the symmetric family); ``side = -1`` gives the mirror image
    ``S y`` of the same family.  The branch ends for the reasons of
    :func:`~slidercrank.pendulum.fullperiod.continue_branch`.
    """
    _check_model(model)
    if not isinstance(point, Bifurcation) or point.kind != "symmetry-breaking":
        raise ValueError("point must be a Bifurcation of kind 'symmetry-breaking', got "
                         f"{getattr(point, 'kind', type(point).__name__)!r}")
    if (isinstance(side, (bool, np.bool_)) or not isinstance(side, (int, np.integer))
            or side not in (1, -1)):
        raise ValueError(f"side must be +1 or -1, got {side!r}")
    t = np.concatenate((side * point.null_vector, [0.0]))
    return continue_branch(model, point.orbit, 1, rf_min=rf_min, rf_max=rf_max, h0=h0,
                           h_max=0.1, max_steps=max_steps, tangent=t, label=label)


def symmetric_branches(model, F0, rf_max=10.0, rf_min=0.5, max_steps=300) -> list:
    """The two symmetric families at ``F0``: ``"in-phase"`` from ``rf_min`` upwards (through
    its fold, back along the unstable branch until ``max|phi|`` reaches the bound) and
    ``"out-of-phase"`` from rf = 2 up to ``rf_max`` and down towards rf = 1.

    Returns
    -------
    list of Branch
    """
    _check_model(model)
    F0 = float(positive("F0", scalar("F0", F0)))
    rf_max = float(positive("rf_max", scalar("rf_max", rf_max)))
    rf_min = float(positive("rf_min", scalar("rf_min", rf_min)))
    if not rf_min < 1 < rf_max:
        raise ValueError(f"need rf_min < 1 < rf_max, got rf_min = {rf_min!r}, rf_max = {rf_max!r}")
    out = [continue_branch(model, shoot(model, F0, rf_min), 1, rf_min=rf_min, rf_max=rf_max,
                           max_steps=max_steps, label="in-phase")]
    start = min(2.0, 0.5 * (1 + rf_max))
    o = shoot(model, F0, start)
    out.append(continue_branch(model, o, 1, rf_min=1.0, rf_max=rf_max, max_steps=max_steps,
                               label="out-of-phase"))
    return out


def bifurcation_points(model, F0, rf_max=10.0, rf_min=0.5) -> pd.DataFrame:
    """All bifurcations on the symmetric families at ``F0`` (folds, symmetry-breaking points,
    period doublings), located.

    Returns
    -------
    pandas.DataFrame
        Columns ``rf, phi1, x1, kind, branch, stable_before, stable_after, F0, aw2_over_2gl,
        iterations``; ``.attrs["points"]`` holds the :class:`Bifurcation` of each row;
        ``stable_before`` / ``stable_after``: stability of the symmetric orbit just
        before / after the point along its branch, which both families traverse with ``rf``
        increasing (the in-phase branch until its fold B); ``aw2_over_2gl`` is
        ``(x1 omega)^2 / (2 g l)``, the horizontally shaken pendulum's criterion.  The branch
        ends are in ``.attrs["reasons"]``.
    """
    _check_model(model)
    F0 = float(positive("F0", scalar("F0", F0)))
    rf_max = float(positive("rf_max", scalar("rf_max", rf_max)))
    rows, reasons, failed, located = [], {}, [], []
    for br in symmetric_branches(model, F0, rf_max=rf_max, rf_min=rf_min):
        reasons[br.label] = br.reason
        for p, i in detect(model, br):
            if isinstance(p, str):
                failed.append(p)
                continue
            lo, hi = br.orbits[i], br.orbits[i + 1]
            o = p.orbit
            located.append(p)
            rows.append(dict(rf=o.rf, phi1=o.phi1, x1=o.x1, kind=p.kind, branch=br.label,
                             stable_before=lo.stable, stable_after=hi.stable, F0=F0,
                             aw2_over_2gl=(o.x1 * o.omega) ** 2 / (2 * model.g * model.l),
                             iterations=p.iterations))
    df = pd.DataFrame(rows, columns=["rf", "phi1", "x1", "kind", "branch", "stable_before",
                                     "stable_after", "F0", "aw2_over_2gl", "iterations"])
    order = np.argsort(df.rf.to_numpy(), kind="stable")
    df = df.iloc[order].reset_index(drop=True)
    df.attrs["reasons"] = reasons
    df.attrs["not_located"] = failed
    df.attrs["points"] = [located[i] for i in order]
    return df


def symmetry_breaking_points(model, F0, rf_max=10) -> pd.DataFrame:
    """Symmetry-breaking points of the symmetric forced orbits at ``F0`` for ``rf <= rf_max``.

    Parameters
    ----------
    model : AnsariKhanModel
    F0 : float
        Force amplitude (force unit), > 0.
    rf_max : float
        Upper end of the frequency range (``rf = w / wL1``), > 1.

    Returns
    -------
    pandas.DataFrame
        Columns ``rf, phi1, kind, stable_after`` (see :func:`bifurcation_points`), plus
        ``x1, branch, stable_before, aw2_over_2gl``.
    """
    _check_model(model)
    F0 = float(positive("F0", scalar("F0", F0)))
    rf_max = float(positive("rf_max", scalar("rf_max", rf_max)))
    if rf_max <= 1:
        raise ValueError(f"rf_max must be > 1 (the symmetric families are traced from rf = 1 "
                         f"upwards), got {rf_max!r}")
    df = bifurcation_points(model, F0, rf_max=rf_max)
    keep = np.nonzero((df.kind == "symmetry-breaking").to_numpy())[0]
    out = df.iloc[keep].reset_index(drop=True)
    out.attrs = dict(df.attrs, points=[df.attrs["points"][i] for i in keep])
    return out[["rf", "phi1", "kind", "stable_after", "x1", "branch", "stable_before",
                "aw2_over_2gl"]]


def two_parameter_locus(model, point, F0_min, F0_max, h=0.05, max_steps=200) -> pd.DataFrame:
    """Follow a located fold or symmetry-breaking point of the symmetric family in
    ``(rf, F0)`` by pseudo-arclength continuation of the augmented system (unknowns ``y0, w,
    ln F0``; five equations), both ways from ``point`` until ``F0`` leaves
    ``[F0_min, F0_max]``, ``rf`` leaves (0.05, 20) or Newton fails (the reason of each end in
    ``.attrs["reasons"]``).

    Returns
    -------
    pandas.DataFrame
        Columns ``F0, rf, phi1, x1, aw2_over_2gl, kind, side``, ordered along the locus.
    """
    _check_model(model)
    if not isinstance(point, Bifurcation) or not point.symmetric or point.kind == "period-doubling":
        raise ValueError("point must be a located fold or symmetry-breaking Bifurcation of the "
                         "symmetric family")
    F0_min = float(positive("F0_min", scalar("F0_min", F0_min)))
    F0_max = float(positive("F0_max", scalar("F0_max", F0_max)))
    if not F0_min < point.orbit.F0 < F0_max:
        raise ValueError(f"need F0_min < point's F0 = {point.orbit.F0!r} < F0_max, got "
                         f"F0_min = {F0_min!r}, F0_max = {F0_max!r}")
    h = float(positive("h", scalar("h", h)))
    max_steps = integer_at_least("max_steps", max_steps, 1)
    return _locus.follow(model, point.orbit, point.kind, F0_min, F0_max, h, max_steps)


def shaken_pendulum_threshold(model, F0) -> float:
    """Frequency ratio ``rf > 1`` at which the piston's amplitude ``a`` in the *linear* steady
    response of eqs (4) to ``F0 sin(w t)`` reaches the horizontally shaken pendulum's limit
    ``(a w)^2 = 2 g l`` (the downward position of a pendulum whose pivot is shaken fast and
    horizontally with amplitude ``a`` is stable only below it).

    Returns
    -------
    float
        The first ``rf`` in ``[1.2, 0.999 wL2 / wL1]`` where ``a w`` reaches ``sqrt(2 g l)``
        NaN when there is no upward crossing: ``a w`` stays below the limit (small ``F0``), or
        it is above the limit over the whole range (large ``F0``, about 1600 lbf for the
        paper's engine), where the linear criterion places no threshold above the resonance;
        a design chart shows these as gaps.
    """
    from scipy.optimize import brentq
    _check_model(model)
    F0 = float(positive("F0", scalar("F0", F0)))
    wL1, wL2 = (float(v) for v in model.linear_modes().frequencies)
    M, Kl, Cl = _flow.linear_matrices(model)
    target = np.sqrt(2 * model.g * model.l)

    def f(rf):
        w = rf * wL1
        q = np.linalg.solve(Kl - w**2 * M + 1j * w * Cl, np.array([F0, 0.0]))
        return abs(q[0]) * w - target

    # the first crossing above the pendulum resonance (where the linear response diverges):
    # bracketed on a fine grid from rf = 1.2, then located by brentq
    grid = np.geomspace(1.2, 0.999 * wL2 / wL1, 400)
    vals = np.array([f(r) for r in grid])
    up = np.nonzero((vals[:-1] < 0) & (vals[1:] >= 0))[0]
    if up.size == 0:
        return float("nan")
    j = int(up[0])
    return float(brentq(f, grid[j], grid[j + 1], xtol=1e-12))
