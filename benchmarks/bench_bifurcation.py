"""Pendulum at bifurcation grade: the exact backbone (20 free orbits) and three forced response
analyses (10, 100, 500 lbf: both symmetric families by full-period shooting with compiled
variational equations, Floquet stability at every point, every fold / symmetry-breaking /
period-doubling point detected and located by augmented Newton), against a plain full-period
shooting: scipy fsolve (finite-difference Jacobian) on solve_ivp DOP853 flows, a fixed grid,
natural parameter, no stability, no detection, one forced curve of 40 points (three would take
minutes)."""
import warnings

import numpy as np
from run import Benchmark
from scipy.integrate import solve_ivp
from scipy.optimize import fsolve

from slidercrank.pendulum import _flow, bifurcation, fullperiod
from slidercrank.pendulum.ritz import paper_model

MODEL = paper_model()
W1 = float(MODEL.linear_modes().frequencies[0])
PHI = np.linspace(0.05, 2.0, 20)
FORCES = (10.0, 100.0, 500.0)
_flow.kernels()                                  # compile / load the cached machine code once


def solver():
    out = [fullperiod.backbone(MODEL, PHI)]
    out += [bifurcation.bifurcation_points(MODEL, F0) for F0 in FORCES]
    return out


def _flow_scipy(y0, w, F0):
    k, p, buf = _flow.kernels(), _flow.params(MODEL), np.zeros(4)

    def f(t, y):
        k.core_f(y[0], y[1], y[2], y[3], t, w, F0, p, buf)
        return buf.copy()
    return solve_ivp(f, (0, 2 * np.pi), y0, method="DOP853", rtol=1e-10, atol=1e-12).y[:, -1]


def baseline():
    # natural-parameter fsolve cannot pass the folds: near the resonance it stops "not making
    # good progress"; counted and reported (its time is a lower bound for the plain method)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", RuntimeWarning)
        out = _baseline()
    bad = sum(issubclass(w.category, RuntimeWarning) for w in caught)
    print(f"  (baseline: fsolve reported no convergence {bad} times out of 60 solves)", flush=True)
    return out


def _baseline():
    out = []
    z = np.array([0.0, W1])
    for phi in PHI:
        z = fsolve(lambda z: (_flow_scipy([z[0], phi, 0, 0], z[1], 0.0) - [z[0], phi, 0, 0])[[0, 2]],
                   z, xtol=1e-10)
        out.append(z[1])
    y = np.zeros(4)
    for rf in np.geomspace(0.5, 10, 40):
        y = fsolve(lambda y: _flow_scipy(y, rf * W1, 10.0) - y, y, xtol=1e-10)
        out.append(y.copy())
    return out


BENCHMARKS = [
    Benchmark("bifurcation: backbone (20) + 3 forced analyses (stability, bifurcations located)",
              solver, baseline, "fsolve + solve_ivp full-period shooting, 20 free + 40 forced points",
              repeat=1),
]
