"""The flow of Ansari & Khan's eqs (4) in scaled time: the right-hand side and its derivatives
(generated with sympy), the quarter-period integration with the variational equations, the
Floquet multipliers from the quarter-period map, and plain integration over whole periods.

Time is scaled, ``tau = w t`` (``w`` the orbit's angular frequency, rad/s), so every orbit has
period ``2 pi`` in ``tau`` and ``w`` is an ordinary parameter.  State ``y = (x, phi, x', phi')``
with ``' = d/dtau`` (so ``xdot = w x'``).  Integrator: scipy's DOP853, rtol 1e-10, run compiled
(``slidercrank.pendulum._quarter_jit``: the steps of ``solve_ivp`` to rounding).

Every integration runs under a budget (:class:`Budget`): at most ``max_evaluations``
right-hand-side evaluations and ``max_seconds`` of wall time; past either it raises
:class:`IntegrationBudgetExceeded` (a ``RuntimeError``) naming the limit, so that a wild
Newton iterate or a frequency near zero cannot make a solver run for ever.
"""
from __future__ import annotations

import functools
import math
import time
from dataclasses import dataclass

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from .._validate import finite, integer_at_least, positive, scalar
from .averaging import _ro
from .model import check_model

__all__ = ["rhs_functions", "integrate_period", "Budget", "IntegrationBudgetExceeded",
           "PeriodIntegration", "RTOL", "ATOL", "QUARTER", "R_FREE", "R_FORCED"]

RTOL = 1e-10
ATOL = 1e-12
QUARTER = np.pi / 2
_ATOL_AUG = np.concatenate((np.full(4, ATOL), np.full(20, 1e-9), np.full(2, ATOL)))
R_FREE = np.diag([-1.0, -1.0, 1.0, 1.0])     # reversor of free orbits at tau = pi/2
R_FORCED = np.diag([1.0, 1.0, -1.0, -1.0])   # reversor of forced orbits at tau = pi/2


class IntegrationBudgetExceeded(RuntimeError):
    """An integration needed more right-hand-side evaluations or wall time than allowed."""


@dataclass(frozen=True)
class Budget:
    """Caps of one integration: right-hand-side evaluations and wall time (s).

    A quarter period of the paper's engine takes a median 550 and at most 6,600 evaluations
    over the backbone to 2.5 rad and the three forced curves of the book; the default cap
    leaves a factor of 7.5 above that maximum.  :func:`integrate_period` multiplies the default
    by the number of periods.
    """

    max_evaluations: int = 50_000
    max_seconds: float = 60.0

    def __post_init__(self):
        integer_at_least("max_evaluations", self.max_evaluations, 100)
        seconds = scalar("max_seconds", self.max_seconds)
        object.__setattr__(self, "max_seconds", float(positive("max_seconds", seconds)))

    def _wrap(self, fun, what):
        """``fun`` counting its calls; raises :class:`IntegrationBudgetExceeded` past a cap."""
        state = {"n": 0, "t0": time.perf_counter()}
        cap, secs = self.max_evaluations, self.max_seconds

        def counted(t, y):
            state["n"] += 1
            n = state["n"]
            if n > cap:
                raise IntegrationBudgetExceeded(
                    f"{what}: more than max_evaluations = {cap} right-hand-side evaluations "
                    f"(stopped at tau = {t:.6g} of the interval; the state is far from a regular orbit)")
            if n % 1000 == 0 and time.perf_counter() - state["t0"] > secs:
                raise IntegrationBudgetExceeded(
                    f"{what}: more than max_seconds = {secs:g} s of wall time "
                    f"({n} evaluations, stopped at tau = {t:.6g})")
            return fun(t, y)

        return counted


DEFAULT_BUDGET = Budget()


#: Most periods one call integrates (a longer run is a loop of calls, each with its budget).
MAX_PERIODS = 1.0e4


def _check_periods(periods) -> float:
    """A number of periods in (0, MAX_PERIODS] (an unbounded count is a loop that never ends)."""
    periods = float(positive("periods", scalar("periods", periods)))
    if periods > MAX_PERIODS:
        raise ValueError(f"periods must be <= {MAX_PERIODS:g} per call, got {periods!r}")
    return periods


@functools.lru_cache(maxsize=None)
def rhs_functions():
    """The scaled eqs (4) and their derivatives, generated with sympy.

    Returns
    -------
    tuple of callables
        ``f(x, phi, u, v, tau, Mp, Mc, l, K, C, g, w, F0)`` -> 4 values of ``y'``;
        ``jac(...)`` -> 4 x 4 ``df/dy``; ``dfdw(...)`` -> 4 values of ``df/dw``.
    """
    x, ph, u, v, tau = sp.symbols("x phi u v tau", real=True)
    Mp, Mc, l, K, C, g, w, F0 = sp.symbols("M_p M_c l K C g w F_0", real=True)
    c, s = sp.cos(ph), sp.sin(ph)
    # w^2 A (u', v') = rhs  (eqs 4 with d/dt = w d/dtau)
    r1 = F0 * sp.sin(tau) - K * x - 2 * C * w * u + Mc * l * w**2 * v**2 * s
    r2 = -g * s
    det = l * (Mp + Mc * s**2)
    ud = (l * r1 - Mc * l * c * r2) / (det * w**2)
    vd = ((Mp + Mc) * r2 - c * r1) / (det * w**2)
    F = sp.Matrix([u, v, ud, vd])
    Y = sp.Matrix([x, ph, u, v])
    args = (x, ph, u, v, tau, Mp, Mc, l, K, C, g, w, F0)
    f = sp.lambdify(args, list(F), "math", cse=True)
    jac = sp.lambdify(args, F.jacobian(Y).tolist(), "math", cse=True)
    dfdw = sp.lambdify(args, list(F.diff(w)), "math", cse=True)
    return f, jac, dfdw


@functools.lru_cache(maxsize=None)
def _combined_function():
    """f, df/dy and df/dw in one generated function of (sin, cos) of phi and tau (fast path).

    Returns a callable ``(x, s, c, u, v, st, Mp, Mc, l, K, C, g, w, F0) -> list of 4 + 16 + 4``.
    """
    x, ph, u, v, tau = sp.symbols("x phi u v tau", real=True)
    Mp, Mc, l, K, C, g, w, F0 = sp.symbols("M_p M_c l K C g w F_0", real=True)
    S, Cc, ST = sp.symbols("s c s_t", real=True)
    c, s = sp.cos(ph), sp.sin(ph)
    r1 = F0 * sp.sin(tau) - K * x - 2 * C * w * u + Mc * l * w**2 * v**2 * s
    r2 = -g * s
    det = l * (Mp + Mc * s**2)
    F = sp.Matrix([u, v, (l * r1 - Mc * l * c * r2) / (det * w**2),
                   ((Mp + Mc) * r2 - c * r1) / (det * w**2)])
    Y = sp.Matrix([x, ph, u, v])
    exprs = list(F) + list(F.jacobian(Y)) + list(F.diff(w))
    exprs = [e.subs({sp.sin(ph): S, sp.cos(ph): Cc, sp.sin(tau): ST}) for e in exprs]
    return sp.lambdify((x, S, Cc, u, v, ST, Mp, Mc, l, K, C, g, w, F0), exprs, "math", cse=True)


def _check_state(name, value, size):
    arr = finite(name, value)
    if arr.shape != (size,):
        raise ValueError(f"{name} must have shape ({size},), got shape {arr.shape}")
    return arr


def _params(model):
    return (model.Mp, model.Mc, model.l, model.K, model.C, model.g)


def _aug_rhs(model, w, F0, quad):
    """RHS of state + 4x4 variational matrix + w-sensitivity (+ 2 Fourier quadratures)."""
    fun = _combined_function()
    p = _params(model)
    sin, cos = math.sin, math.cos
    use_sin = quad == "sin"

    def rhs(tau, Y):
        x, ph, u, v = Y[0], Y[1], Y[2], Y[3]
        st = sin(tau)
        out = fun(x, sin(ph), cos(ph), u, v, st, *p, w, F0)
        J = np.array(out[4:20]).reshape(4, 4)
        dS = J @ Y[4:24].reshape(4, 5)
        dS[:, 4] += out[20:24]
        tr = st if use_sin else cos(tau)
        return np.concatenate((out[:4], dS.ravel(), (x * tr, ph * tr)))

    return rhs


#: Evaluations between two wall-time checks of a compiled integration.
_CHUNK = 5000


def _integrate_compiled(Y, t_bound, model, w, F0, use_sin, atol, budget, what, t_eval=None):
    """Integrate from ``tau = 0`` to ``t_bound`` by scipy's DOP853 method (rtol ``RTOL``) run
    compiled (:mod:`slidercrank.pendulum._quarter_jit`; the same steps as ``solve_ivp`` to
    rounding): ``Y`` (4 states or the 26 of :func:`_aug_rhs`) is advanced in place.  Under
    ``budget``: its evaluation cap checked before every evaluation, its wall time every
    ``_CHUNK`` evaluations.  Returns ``(y_eval, nfev)``, ``y_eval`` the states at ``t_eval``
    (ascending, in ``[0, t_bound]``) by scipy's interpolant, or None."""
    from . import _quarter_jit as jit
    p = np.array(_params(model), dtype=float)
    w, F0 = float(w), float(F0)
    cap, t0 = budget.max_evaluations, time.perf_counter()
    if t_eval is None:
        te, y_eval = np.empty(0), np.empty((0, Y.size))
    else:
        te = np.ascontiguousarray(t_eval, dtype=float)
        y_eval = np.empty((te.size, Y.size))
    f = np.empty(Y.size)
    if cap < 2:
        raise IntegrationBudgetExceeded(f"{what}: more than max_evaluations = {cap} right-hand-side "
                                        f"evaluations (stopped at tau = 0 of the interval)")
    h_abs = jit.start(Y, f, t_bound, p, w, F0, use_sin, RTOL, atol)
    t, nfev, ti = 0.0, 2, 0
    while True:
        status, t, h_abs, nfev, ti = jit.run(
            Y, f, t, h_abs, t_bound, p, w, F0, use_sin, RTOL, atol, jit._A, jit._B, jit._C,
            jit._E3, jit._E5, nfev, cap, nfev + _CHUNK, te, ti, y_eval, jit._A_FULL,
            jit._C_FULL, jit._D)
        if status == jit.FINISHED:
            return (None if t_eval is None else y_eval), nfev
        if status == jit.OVER_BUDGET:
            raise IntegrationBudgetExceeded(
                f"{what}: more than max_evaluations = {cap} right-hand-side evaluations "
                f"(stopped at tau = {t:.6g} of the interval; the state is far from a regular orbit)")
        if status == jit.TOO_SMALL_STEP:
            raise RuntimeError(f"{what}: integration failed: Required step size is less than "
                               f"spacing between numbers.")
        if time.perf_counter() - t0 > budget.max_seconds:
            raise IntegrationBudgetExceeded(
                f"{what}: more than max_seconds = {budget.max_seconds:g} s of wall time "
                f"({nfev} evaluations, stopped at tau = {t:.6g})")


def _quarter_start(y0, w):
    """The augmented start: state ``y0``, sensitivities ``[I | 0]`` (4 x 5), quadratures 0."""
    if not (np.all(np.isfinite(y0)) and math.isfinite(w) and w > 0):
        raise RuntimeError(f"quarter-period integration from a non-finite state or frequency "
                           f"(y0 = {list(y0)!r}, omega = {w!r})")
    Y = np.zeros(26)
    Y[:4] = y0
    S0 = np.zeros((4, 5))
    S0[:, :4] = np.eye(4)
    Y[4:24] = S0.ravel()
    return Y


def _quarter(model, y0, w, F0, quad, budget=DEFAULT_BUDGET):
    """Integrate over a quarter period; return y, P = dy/dy0, dy/dw, Fourier quadratures.

    Compiled (:func:`_integrate_compiled`): the same steps as :func:`_quarter_scipy` to
    rounding, DOP853 at rtol ``RTOL``, atol ``_ATOL_AUG``.
    """
    Y = _quarter_start(y0, w)
    _integrate_compiled(Y, QUARTER, model, w, F0, quad == "sin", _ATOL_AUG, budget,
                        f"quarter period at omega = {w:.6g} rad/s")
    S = Y[4:24].reshape(4, 5)
    return Y[:4], S[:, :4], S[:, 4], Y[24:26]


def _quarter_scipy(model, y0, w, F0, quad, budget=DEFAULT_BUDGET):
    """:func:`_quarter` by ``scipy.integrate.solve_ivp`` and the Python right-hand side
    :func:`_aug_rhs` (the reference the compiled integration is tested against)."""
    Y0 = _quarter_start(y0, w)
    # the orbit and its Fourier quadratures at atol 1e-12; the variational entries (only
    # Newton's Jacobian and the multipliers use them) at 1e-9, which saves steps
    rhs = budget._wrap(_aug_rhs(model, w, F0, quad), f"quarter period at omega = {w:.6g} rad/s")
    sol = solve_ivp(rhs, (0.0, QUARTER), Y0, method="DOP853", rtol=RTOL, atol=_ATOL_AUG)
    if not sol.success:
        raise RuntimeError(f"integration failed: {sol.message}")
    Y = sol.y[:, -1]
    S = Y[4:24].reshape(4, 5)
    return Y[:4], S[:, :4], S[:, 4], Y[24:26]


def _multipliers(P, R):
    half = R @ np.linalg.solve(P, R @ P)
    return np.linalg.eigvals(half) ** 2


@dataclass(frozen=True)
class PeriodIntegration:
    """Result of :func:`integrate_period` (behaves like scipy's ``OdeResult`` for ``t``,
    ``y``, ``Y``, ``tau``).

    Attributes
    ----------
    t : ndarray
        Time (s), ``tau / omega``.
    tau : ndarray
        Scaled time.
    y : ndarray, shape (4, n)
        Scaled state ``(x, phi, x', phi')``.
    Y : ndarray, shape (4, n)
        Physical state ``(x, phi, xdot, phidot)``.
    omega, F0, periods : float
        The settings.
    nfev : int
    """

    t: np.ndarray
    tau: np.ndarray
    y: np.ndarray
    Y: np.ndarray
    omega: float
    F0: float
    periods: float
    nfev: int
    success: bool = True



def integrate_period(model, y0, omega, F0=0.0, periods=1.0, n_eval=None,
                     budget: Budget | None = None) -> PeriodIntegration:
    """Integrate eqs (4) over ``periods`` periods from ``y0`` (scaled state, tau = w t).

    Parameters
    ----------
    model : AnsariKhanModel
    y0 : array_like, shape (4,)
        Scaled initial state.
    omega : float
        Frequency of the scaling (rad/s), > 0.
    F0 : float
        Force amplitude (force unit).
    periods : float
        Number of periods 2 pi / omega, in (0, ``MAX_PERIODS``].
    n_eval : int, optional
        Number of equally spaced output points (>= 2); default: the solver's steps.
    budget : Budget, optional
        Caps on evaluations and wall time (default :class:`Budget()`).

    Returns
    -------
    PeriodIntegration
        ``t`` in seconds (``tau / w``), ``y`` the scaled state, and ``Y`` with physical
        velocities.  Used for periodicity residuals and time histories.
    """
    check_model(model)
    y0 = _check_state("y0", y0, 4)
    omega = float(positive("omega", scalar("omega", omega)))
    F0 = float(finite("F0", scalar("F0", F0)))
    periods = _check_periods(periods)
    if n_eval is not None:
        n_eval = integer_at_least("n_eval", n_eval, 2)
    if budget is None:
        budget = Budget(max_evaluations=DEFAULT_BUDGET.max_evaluations * int(np.ceil(periods)))
    budget = _check_budget(budget)
    t_end = 2 * np.pi * periods
    what = f"integrate_period at omega = {omega:.6g} rad/s"
    if n_eval is not None:       # compiled, the same steps and interpolant as solve_ivp
        tau = np.linspace(0, t_end, n_eval)
        ys, nfev = _integrate_compiled(np.array(y0, dtype=float), t_end, model, omega, F0,
                                       True, np.full(4, ATOL), budget, what, t_eval=tau)
        y = ys.T
    else:
        f, _, _ = rhs_functions()
        p = _params(model)
        rhs = budget._wrap(lambda t, y: f(*y, t, *p, omega, F0), what)
        sol = solve_ivp(rhs, (0, t_end), y0, method="DOP853", rtol=RTOL, atol=ATOL)
        if not sol.success:
            raise RuntimeError(f"integrate_period: integration failed: {sol.message}")
        tau, y, nfev = sol.t, sol.y, sol.nfev
    return PeriodIntegration(_ro(tau / omega), _ro(tau), _ro(y),
                             _ro(y * np.array([1, 1, omega, omega])[:, None]), omega, F0,
                             periods, int(nfev))


def _check_budget(budget):
    if budget is None:
        return DEFAULT_BUDGET
    if not isinstance(budget, Budget):
        raise ValueError(f"budget must be a slidercrank.pendulum.flow.Budget or None, got {budget!r}")
    return budget
