"""Pseudo-arclength continuation of a fold or symmetry-breaking point of the symmetric family
in ``(rf, F0)`` (private kernel of :func:`slidercrank.pendulum.bifurcation.two_parameter_locus`).

Unknowns ``z = (y0, w, ln F0)``, five equations: the half-period symmetric residual and the
bordered scalar ``g`` of the test function (:mod:`slidercrank.pendulum._augmented`); ``g``'s
gradient is a central difference.  Units: those of the model.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from . import _flow
from ._augmented import _system
from .fullperiod import _orbit_from_state

__all__ = []


def _locus_residual(model, z, kind, b, c, n):
    """Augmented system in ``z = (y0, w, ln F0)``: 5 residuals and their 5 x 6 Jacobian (NaN
    for a Newton iterate outside 1e-6 < F0 < 1e6 or w <= 0, which the corrector rejects)."""
    if not (-14 < z[5] < 14 and z[4] > 0):
        return np.full(5, np.nan), np.full((5, 6), np.nan)
    F0 = float(np.exp(z[5]))
    R, JR, dF, g, _, _ = _system(model, z[:5], F0, kind, True, b, c, n)
    sc = np.maximum(np.abs(z), 1e-3)
    grad = np.empty(6)
    for i in range(6):
        e = np.zeros(6)
        e[i] = 1e-6 * sc[i]
        gp = _system(model, (z + e)[:5], float(np.exp(z[5] + e[5])), kind, True, b, c, n)[3]
        gm = _system(model, (z - e)[:5], float(np.exp(z[5] - e[5])), kind, True, b, c, n)[3]
        grad[i] = (gp - gm) / (2 * e[i])
    J = np.vstack((np.column_stack((JR, dF * F0)), grad))
    return np.concatenate((R, [g])), J


def follow(model, o, kind, F0_min, F0_max, h, max_steps) -> pd.DataFrame:
    """Both ways from the located orbit ``o`` of a ``kind`` point (arguments validated by the
    caller); the reason each way ended is in ``.attrs["reasons"]``."""
    wL1 = float(model.linear_modes().frequencies[0])
    z0 = np.concatenate((o.y0, [o.omega, np.log(o.F0)]))
    *_, A0 = _system(model, z0[:5], o.F0, kind, True, None, None, o.n_steps)
    U, _, Vt = np.linalg.svd(A0)
    b, c = U[:, -1], Vt[-1]
    rows, reasons = [], {}
    for side in (-1, 1):
        z, n = z0.copy(), o.n_steps
        G, J = _locus_residual(model, z, kind, b, c, n)
        t = np.linalg.svd(J)[2][-1]
        t = t if np.sign(t[5]) == side else -t
        pts, reason, step = [], f"max_steps = {max_steps} reached", h
        for _ in range(max_steps):
            ok = False
            while step > 1e-4:
                zp = z + step * t * np.maximum(np.abs(z), 1e-3)
                zc = zp.copy()
                n = _flow.steps_for(model, zp[4])
                for _it in range(12):
                    G, J = _locus_residual(model, zc, kind, b, c, n)
                    if not np.all(np.isfinite(G)):
                        break
                    A = np.vstack((J, t / np.maximum(np.abs(z), 1e-3)))
                    d = np.linalg.solve(A, -np.concatenate((G, [0.0 if _it else 0.0])))
                    zc = zc + d
                    if np.max(np.abs(d) / np.maximum(np.abs(zc), 1e-3)) < 1e-10:
                        ok = True
                        break
                if ok:
                    break
                step /= 2
            if not ok:
                reason = f"Newton failed near F0 = {np.exp(z[5]):.4g}, rf = {z[4] / wL1:.5g}"
                break
            t_new = np.linalg.svd(J)[2][-1]
            t = t_new if t_new @ t >= 0 else -t_new
            z = zc
            step = min(step * 1.5, h)
            of = _orbit_from_state(model, float(np.exp(z[5])), z[4], z[:4], n)
            pts.append(dict(F0=of.F0, rf=of.rf, phi1=of.phi1, x1=of.x1,
                            aw2_over_2gl=(of.x1 * of.omega) ** 2 / (2 * model.g * model.l),
                            kind=kind, side=side))
            if not F0_min <= of.F0 <= F0_max:
                reason = f"F0 = {of.F0:.4g} left [{F0_min:g}, {F0_max:g}]"
                break
            if not 0.05 < of.rf < 20:
                reason = f"rf = {of.rf:.4g} left (0.05, 20)"
                break
        reasons["down" if side < 0 else "up"] = reason
        rows += pts[::-1] if side < 0 else pts
    mid = dict(F0=o.F0, rf=o.rf, phi1=o.phi1, x1=o.x1,
               aw2_over_2gl=(o.x1 * o.omega) ** 2 / (2 * model.g * model.l), kind=kind, side=0)
    k = sum(1 for r in rows if r["side"] < 0)
    rows.insert(k, mid)
    df = pd.DataFrame(rows, columns=["F0", "rf", "phi1", "x1", "aw2_over_2gl", "kind", "side"])
    df.attrs["reasons"] = reasons
    return df
