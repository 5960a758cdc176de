"""Exudyn's Newton variants of the multibody runs: the Jacobian once per step with sparse LU
(``newton="per_step"``) against full Newton with the dense solver (the default), same case.

A damped run at S = 0.11 (4 elements, 1 deg, 20 revolutions, eta = 0.02), as the multibody
chapter's damped long runs, and a two-revolution run of the accuracy sweep (S = 0.14, default
settings).  The ratio (> 1) is how many times faster the per-step variant is.
"""
from run import Benchmark

from slidercrank.rod import multibody

DAMPED = dict(eta=0.02, elements=4, dtheta_deg=1.0, revolutions=20)


def damped_per_step():
    return multibody.simulate(0.11, 1.0, 2.0, 12.0, newton="per_step", **DAMPED)


def damped_full():
    return multibody.simulate(0.11, 1.0, 2.0, 12.0, **DAMPED)


def sweep_per_step():
    return multibody.simulate(0.14, 1.0, 2.0, 12.0, newton="per_step")


def sweep_full():
    return multibody.simulate(0.14, 1.0, 2.0, 12.0)


BENCHMARKS = [
    Benchmark("multibody: damped 20 rev, newton per_step", damped_per_step, damped_full,
              "full Newton, dense", repeat=3),
    Benchmark("multibody: 2 rev sweep run, newton per_step", sweep_per_step, sweep_full,
              "full Newton, dense", repeat=3),
]
