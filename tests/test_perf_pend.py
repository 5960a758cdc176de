"""The compiled DOP853 of the pendulum flow (pendulum._quarter_jit) against scipy's solve_ivp:
its right-hand side against the sympy derivatives, and the integrations step for step (the same
number of evaluations, the same end state to rounding, the same budget failures)."""
import dataclasses

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from slidercrank.pendulum import _quarter_jit as jit
from slidercrank.pendulum import flow, periodic
from slidercrank.pendulum.flow import Budget, IntegrationBudgetExceeded
from slidercrank.pendulum.ritz import paper_model

M = paper_model()
W1 = M.linear_modes().frequencies[0]
M_DAMPED = dataclasses.replace(M, C=0.3)          # a damper, so the C terms are checked too


@pytest.mark.parametrize("model", [M, M_DAMPED])
def test_rhs_matches_the_sympy_derivatives(model):
    f, jac, dfdw = flow.rhs_functions()
    p = flow._params(model)
    rng = np.random.default_rng(3)
    for _ in range(20):
        y = rng.normal(size=4) * np.array([0.05, 1.0, 0.1, 2.0])
        tau, w, F0 = rng.uniform(0, 6), rng.uniform(0.3, 3) * W1, rng.uniform(0, 500)
        Y = np.concatenate((y, rng.normal(size=20), [0.0, 0.0]))
        out = np.empty(26)
        jit.rhs(tau, Y, np.array(p), w, F0, True, out)
        J = np.array(jac(*y, tau, *p, w, F0))
        S = Y[4:24].reshape(4, 5)
        dS = J @ S
        dS[:, 4] += np.array(dfdw(*y, tau, *p, w, F0))
        ref = np.concatenate((f(*y, tau, *p, w, F0), dS.ravel(), y[:2] * np.sin(tau)))
        assert np.allclose(out, ref, rtol=1e-12, atol=1e-12 * np.max(np.abs(ref)))
        out4 = np.empty(4)
        jit.rhs(tau, Y[:4], np.array(p), w, F0, True, out4)
        assert np.array_equal(out4, out[:4])


CASES = [([0.0, 0.0, 0.01, 0.02], 1.3 * W1, 100.0, "sin"),
         ([0.001, 0.3, 0.0, 0.0], 0.9 * W1, 0.0, "cos"),
         ([0.0, 0.0, 0.5, 1.2], 0.4 * W1, 500.0, "sin")]


@pytest.mark.parametrize("y0, w, F0, quad", CASES)
def test_quarter_equals_solve_ivp(y0, w, F0, quad):
    a = flow._quarter(M, y0, w, F0, quad)
    b = flow._quarter_scipy(M, y0, w, F0, quad)
    for x, y in zip(a, b):
        assert np.max(np.abs(x - y)) <= 1e-12 * np.max(np.abs(y))


def _evaluations(fn):
    """Smallest max_evaluations under which fn(budget) succeeds (bisection on the cap)."""
    lo, hi = 100, 50_000
    while hi - lo > 1:
        mid = (lo + hi) // 2
        try:
            fn(Budget(max_evaluations=mid))
            hi = mid
        except IntegrationBudgetExceeded:
            lo = mid
    return hi


@pytest.mark.parametrize("y0, w, F0, quad", CASES[:2])
def test_quarter_takes_the_steps_of_solve_ivp(y0, w, F0, quad):
    """The same evaluation count: one fewer than it needs fails the budget, in both."""
    n_jit = _evaluations(lambda b: flow._quarter(M, y0, w, F0, quad, b))
    n_scipy = _evaluations(lambda b: flow._quarter_scipy(M, y0, w, F0, quad, b))
    assert n_jit == n_scipy > 300
    with pytest.raises(IntegrationBudgetExceeded, match=f"max_evaluations = {n_jit - 1} "):
        flow._quarter(M, y0, w, F0, quad, Budget(max_evaluations=n_jit - 1))


@pytest.mark.parametrize("F0, periods, n", [(10.0, 1.0, 257), (100.0, 3.7, 1201)])
def test_integrate_period_equals_solve_ivp_with_t_eval(F0, periods, n):
    o = periodic.shoot_forced(M, F0, W1 * 1.1)
    got = periodic.integrate_period(M, o.y0, o.omega, F0, periods=periods, n_eval=n)
    f, _, _ = flow.rhs_functions()
    p = flow._params(M)
    t_end = 2 * np.pi * periods
    sol = solve_ivp(lambda t, y: f(*y, t, *p, o.omega, F0), (0, t_end), o.y0, method="DOP853",
                    rtol=flow.RTOL, atol=flow.ATOL, t_eval=np.linspace(0, t_end, n))
    assert got.nfev == sol.nfev                    # dense-output stages included
    assert np.array_equal(got.tau, sol.t)
    assert np.max(np.abs(got.y - sol.y)) <= 1e-12 * np.max(np.abs(sol.y))


def test_harmonics_of_a_forced_orbit_are_odd():
    o = periodic.shoot_forced(M, 10.0, W1)
    h = periodic.harmonics(M, o, n=128)
    assert np.max(np.abs(h.phi[::2])) < 1e-12 * h.phi[1]     # the symmetric orbit: odd only
    assert h.phi[1] == pytest.approx(abs(o.phi1), rel=1e-9)


def test_compiled_quarter_budget_caps_wall_time():
    with pytest.raises(IntegrationBudgetExceeded, match="max_seconds"):
        flow._quarter(M, [0.0, 0.0, 0.01, 0.02], 1e-9, 10.0, "sin",
                      Budget(max_evaluations=10**9, max_seconds=0.2))
