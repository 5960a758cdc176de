"""The pendulum flow compiled (scipy's DOP853 run by numba, pendulum._quarter_jit) against the
same integrations by scipy's solve_ivp with the Python right-hand side: 200 quarter periods
with the variational equations (the shooting and continuation of the forced response), and
20 sampled periods of orbit_history (the amplitude scans of Figure 4)."""
import numpy as np
from run import Benchmark
from scipy.integrate import solve_ivp

from slidercrank.pendulum import flow
from slidercrank.pendulum.ritz import paper_model

M = paper_model()
W1 = M.linear_modes().frequencies[0]
STATES = [([0.0, 0.0, 0.01 * k, 0.02 * k], (0.5 + 0.01 * k) * W1) for k in range(1, 201)]


def quarters_compiled():
    return [flow._quarter(M, y0, w, 100.0, "sin") for y0, w in STATES]


def quarters_scipy():
    return [flow._quarter_scipy(M, y0, w, 100.0, "sin") for y0, w in STATES]


def periods_compiled():
    return [flow.integrate_period(M, y0, w, 100.0, n_eval=257) for y0, w in STATES[:20]]


def periods_scipy():
    f, _, _ = flow.rhs_functions()
    p = flow._params(M)
    return [solve_ivp(lambda t, y: f(*y, t, *p, w, 100.0), (0, 2 * np.pi), y0, method="DOP853",
                      rtol=flow.RTOL, atol=flow.ATOL, t_eval=np.linspace(0, 2 * np.pi, 257))
            for y0, w in STATES[:20]]


quarters_compiled()                  # load the compiled kernels before timing
BENCHMARKS = [
    Benchmark("pendulum flow: 200 quarter periods with sensitivities, compiled DOP853",
              quarters_compiled, quarters_scipy, "solve_ivp DOP853, Python rhs (_quarter_scipy)"),
    Benchmark("pendulum flow: 20 periods sampled at 257 points, compiled DOP853",
              periods_compiled, periods_scipy, "solve_ivp DOP853 with t_eval, Python rhs"),
]
