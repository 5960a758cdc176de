"""Compiled quarter-period integration of eqs (4) with the variational equations (private
kernel of :func:`slidercrank.pendulum.flow._quarter`).

The same 26-component system as :func:`slidercrank.pendulum.flow._aug_rhs` (state, the 4 x 5
sensitivity matrix ``d y / d(y0, w)``, two Fourier quadratures), integrated by the same method
as ``scipy.integrate.solve_ivp(method="DOP853")``: the 8th-order Dormand-Prince tableau, scipy's
initial step selection, its error norm (the 5th- and 3rd-order estimators combined), its step
size control (safety 0.9, factors in [0.2, 10], exponent -1/8, no growth after a rejection) and
its last step clipped to the end of the interval.  Only the arithmetic is compiled (numba): the
steps taken and the end state equal scipy's to rounding (tests compare them).

The right-hand side is written out by hand from eqs (4) in scaled time,
``w^2 D (x'', l phi'') = ...`` with ``D = Mp + Mc sin^2 phi``, together with its Jacobian and its
``w``-derivative; tests check them against the sympy derivatives of
:func:`slidercrank.pendulum.flow.rhs_functions`.
"""
from __future__ import annotations

import math

import numba
import numpy as np
from scipy.integrate._ivp import dop853_coefficients as _dop

__all__ = []

N_STAGES = 12
NAUG = 26
_A = np.ascontiguousarray(_dop.A[:N_STAGES, :N_STAGES])
_B = np.ascontiguousarray(_dop.B[:N_STAGES])
_C = np.ascontiguousarray(_dop.C[:N_STAGES])
_E3 = np.ascontiguousarray(_dop.E3)
_E5 = np.ascontiguousarray(_dop.E5)
_A_FULL = np.ascontiguousarray(_dop.A)           # 16 x 16: rows 13-15 the dense-output stages
_C_FULL = np.ascontiguousarray(_dop.C)
_D = np.ascontiguousarray(_dop.D)                # 4 x 16: the interpolant's higher terms
SAFETY, MIN_FACTOR, MAX_FACTOR = 0.9, 0.2, 10.0
ERROR_EXPONENT = -1.0 / 8.0          # -1 / (error estimator order 7 + 1)

# statuses of run()
FINISHED, RUNNING, TOO_SMALL_STEP, OVER_BUDGET = 0, 1, -1, -2


@numba.njit(cache=True)
def rhs(tau, Y, p, w, F0, use_sin, out):
    """``out = dY/dtau`` of the augmented system (state, sensitivities, quadratures), or of
    the state alone when ``out`` has 4 components."""
    Mp, Mc, l, K, C, g = p[0], p[1], p[2], p[3], p[4], p[5]
    x, ph, u, v = Y[0], Y[1], Y[2], Y[3]
    s = math.sin(ph)
    c = math.cos(ph)
    st = math.sin(tau)
    W = w * w
    D = Mp + Mc * s * s
    DW = D * W
    lDW = l * DW
    r1 = F0 * st - K * x - 2.0 * C * w * u + Mc * l * W * v * v * s
    ud = (r1 + Mc * g * c * s) / DW
    vd = (-(Mp + Mc) * g * s - c * r1) / lDW
    Dphi = 2.0 * Mc * s * c
    r1_phi = Mc * l * W * v * v * c
    r1_u = -2.0 * C * w
    r1_v = 2.0 * Mc * l * W * v * s
    r1_w = -2.0 * C * u + 2.0 * Mc * l * w * v * v * s
    j20 = -K / DW
    j21 = (r1_phi + Mc * g * (c * c - s * s)) / DW - ud * Dphi / D
    j22 = r1_u / DW
    j23 = r1_v / DW
    j30 = c * K / lDW
    j31 = (-(Mp + Mc) * g * c + s * r1 - c * r1_phi) / lDW - vd * Dphi / D
    j32 = -c * r1_u / lDW
    j33 = -c * r1_v / lDW
    fw2 = r1_w / DW - 2.0 * ud / w
    fw3 = -c * r1_w / lDW - 2.0 * vd / w
    out[0] = u
    out[1] = v
    out[2] = ud
    out[3] = vd
    if out.shape[0] == 4:                    # the state alone
        return
    for j in range(5):                       # S is 4 x 5, row by row, from Y[4]
        out[4 + j] = Y[14 + j]
        out[9 + j] = Y[19 + j]
        out[14 + j] = j20 * Y[4 + j] + j21 * Y[9 + j] + j22 * Y[14 + j] + j23 * Y[19 + j]
        out[19 + j] = j30 * Y[4 + j] + j31 * Y[9 + j] + j32 * Y[14 + j] + j33 * Y[19 + j]
    out[18] += fw2
    out[23] += fw3
    tr = st if use_sin else math.cos(tau)
    out[24] = x * tr
    out[25] = ph * tr


@numba.njit(cache=True)
def _rms(a):
    s = 0.0
    for q in range(a.shape[0]):
        s += a[q] * a[q]
    return math.sqrt(s) / a.shape[0] ** 0.5


@numba.njit(cache=True)
def start(Y, f, t_bound, p, w, F0, use_sin, rtol, atol):
    """``f = rhs(0, Y)`` and scipy's initial step (``select_initial_step``, order 7); returns
    ``h_abs`` (2 evaluations)."""
    rhs(0.0, Y, p, w, F0, use_sin, f)
    n = Y.shape[0]
    scale = atol + np.abs(Y) * rtol
    d0 = _rms(Y / scale)
    d1 = _rms(f / scale)
    if d0 < 1e-5 or d1 < 1e-5:
        h0 = 1e-6
    else:
        h0 = 0.01 * d0 / d1
    h0 = min(h0, abs(t_bound))
    y1 = Y + h0 * f
    f1 = np.empty(n)
    rhs(h0, y1, p, w, F0, use_sin, f1)
    d2 = _rms((f1 - f) / scale) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1.0 / 8.0)
    return min(100 * h0, h1, abs(t_bound))


@numba.njit(cache=True)
def run(Y, f, t, h_abs, t_bound, p, w, F0, use_sin, rtol, atol, A, B, Cn, E3, E5, nfev,
        cap, chunk, t_eval, ti, y_eval, AX, CX, D):
    """Steps from ``t`` towards ``t_bound`` (``Y``, ``f`` updated in place).  Stops at the end
    (FINISHED), after a step once ``nfev >= chunk`` (RUNNING), when the step would be smaller
    than 10 ulp of ``t`` (TOO_SMALL_STEP) or before the evaluation that would exceed ``cap``
    (OVER_BUDGET, ``t`` then the time of that evaluation).

    Dense output as scipy's ``t_eval``: after a step from ``t_old`` to ``t`` every ``t_eval[i]``
    (``i >= ti``, ascending) with ``t_eval[i] <= t`` gets ``y_eval[i]`` from scipy's DOP853
    interpolant (three more stages, counted in ``nfev``; ``AX, CX`` the full tableau, ``D`` its
    interpolation matrix).  An empty ``t_eval`` asks for none.
    Returns ``(status, t, h_abs, nfev, ti)``."""
    n = Y.shape[0]
    K = np.zeros((N_STAGES + 4, n))
    F = np.empty((7, n))
    yi = np.empty(n)
    T = np.empty(n)
    y_new = np.empty(n)
    f_new = np.empty(n)
    while True:
        if t >= t_bound:
            return FINISHED, t, h_abs, nfev, ti
        if nfev >= chunk:
            return RUNNING, t, h_abs, nfev, ti
        min_step = 10.0 * abs(np.nextafter(t, np.inf) - t)
        if h_abs < min_step:
            h_abs = min_step
        rejected = False
        while True:
            if h_abs < min_step:
                return TOO_SMALL_STEP, t, h_abs, nfev, ti
            t_new = t + h_abs
            if t_new - t_bound > 0:
                t_new = t_bound
            h = t_new - t
            h_abs = abs(h)
            for q in range(n):
                K[0, q] = f[q]
            for s in range(1, N_STAGES):
                for q in range(n):
                    acc = 0.0
                    for r in range(s):
                        acc += K[r, q] * A[s, r]
                    T[q] = Y[q] + acc * h
                if nfev + 1 > cap:
                    return OVER_BUDGET, t + Cn[s] * h, h_abs, nfev, ti
                nfev += 1
                rhs(t + Cn[s] * h, T, p, w, F0, use_sin, K[s])
            for q in range(n):
                acc = 0.0
                for r in range(N_STAGES):
                    acc += K[r, q] * B[r]
                y_new[q] = Y[q] + h * acc
            if nfev + 1 > cap:
                return OVER_BUDGET, t + h, h_abs, nfev, ti
            nfev += 1
            rhs(t + h, y_new, p, w, F0, use_sin, f_new)
            for q in range(n):
                K[N_STAGES, q] = f_new[q]
            e5 = 0.0
            e3 = 0.0
            for q in range(n):
                sc = atol[q] + max(abs(Y[q]), abs(y_new[q])) * rtol
                a5 = 0.0
                a3 = 0.0
                for r in range(N_STAGES + 1):
                    a5 += K[r, q] * E5[r]
                    a3 += K[r, q] * E3[r]
                a5 /= sc
                a3 /= sc
                e5 += a5 * a5
                e3 += a3 * a3
            if e5 == 0.0 and e3 == 0.0:
                err = 0.0
            else:
                err = h_abs * e5 / math.sqrt((e5 + 0.01 * e3) * n)
            if err < 1.0:
                if err == 0.0:
                    factor = MAX_FACTOR
                else:
                    factor = min(MAX_FACTOR, SAFETY * err ** ERROR_EXPONENT)
                if rejected:
                    factor = min(1.0, factor)
                h_abs *= factor
                break
            factor = SAFETY * err ** ERROR_EXPONENT
            if not factor > MIN_FACTOR:      # as Python's max(0.2, factor): 0.2 for a NaN error
                factor = MIN_FACTOR
            h_abs *= factor
            rejected = True
        if ti < t_eval.shape[0] and t_eval[ti] <= t_new:
            for s in range(N_STAGES + 1, N_STAGES + 4):
                for q in range(n):
                    acc = 0.0
                    for r in range(s):
                        acc += K[r, q] * AX[s, r]
                    T[q] = Y[q] + acc * h
                if nfev + 1 > cap:
                    return OVER_BUDGET, t + CX[s] * h, h_abs, nfev, ti
                nfev += 1
                rhs(t + CX[s] * h, T, p, w, F0, use_sin, K[s])
            for q in range(n):
                dq = y_new[q] - Y[q]
                F[0, q] = dq
                F[1, q] = h * K[0, q] - dq
                F[2, q] = 2 * dq - h * (f_new[q] + K[0, q])
                for i in range(4):
                    acc = 0.0
                    for r in range(N_STAGES + 4):
                        acc += D[i, r] * K[r, q]
                    F[3 + i, q] = h * acc
            while ti < t_eval.shape[0] and t_eval[ti] <= t_new:
                x = (t_eval[ti] - t) / h
                for q in range(n):
                    yi[q] = 0.0
                for i in range(7):
                    for q in range(n):
                        yi[q] += F[6 - i, q]
                        if i % 2 == 0:
                            yi[q] *= x
                        else:
                            yi[q] *= 1 - x
                for q in range(n):
                    y_eval[ti, q] = yi[q] + Y[q]
                ti += 1
        t = t_new
        for q in range(n):
            Y[q] = y_new[q]
            f[q] = f_new[q]

