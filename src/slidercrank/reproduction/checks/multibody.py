"""Scorecard rows of the multibody chapter: the thesis's numbers against the full flexible model.

The thesis has no multibody numbers; what it does print is the linear theory's prediction for a
real mechanism.  These rows put the full Exudyn model (no linearisation, exact axial force,
axial stretching) beside the printed numbers of Table 1 ((37'), (20), (22)) and of the S = 0.11 case, with
the tolerances of the modal chapter (1 % of a printed amplitude, 3 % for the "approximately
0.9"), and check that :func:`slidercrank.rod.multibody.physical_data` gives the thesis's speed.
A row that disagrees says why; the chapter ``multibody.md`` measures each cause.

A last row puts the thesis's "S = 0.11 is unstable" against fifty revolutions of the full model
with light damping (eta = 0.01 of the first bending mode, Rayleigh damping): bounded or not.

Runtime: two multibody runs of two revolutions and one of fifty (4 elements, 1 deg), about 1 s.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from ...rod import multibody, multibody_long
from .. import published
from ...cases import FIG11_UNSTABLE_S, TABLE1
from ..rows import Row, row_from_published

SECTION = "multibody"
AMP_REL = 0.01       # as checks.neubauer_modal: 1 % of a printed amplitude
S011_REL = 0.03      # "approximately 0.9"
SPEED_REL = 0.01


#: Factorisation of these runs' Newton steps: Eigen's dense LU gives the default runs' responses
#: to round-off (~1e-13 relative) at a lower cost; none of these runs amplifies round-off.
LINEAR_SOLVER = "eigen_dense"


@lru_cache(maxsize=None)
def table1_run():
    """The Table 1 case, the full model at its converged defaults, 2 revolutions (the multibody
    chapter's default run, shared with it within a kernel)."""
    c = TABLE1
    return multibody.simulate(c.S, c.Z, c.r, c.L, linear_solver=LINEAR_SOLVER)


@lru_cache(maxsize=None)
def s011_run():
    """S = 0.11, Z = 1, the full model at its converged defaults, 2 revolutions."""
    return multibody.simulate(FIG11_UNSTABLE_S, 1.0, TABLE1.r, TABLE1.L, linear_solver=LINEAR_SOLVER)


def runs():
    """(Table 1 case, S = 0.11 case): :func:`table1_run` and :func:`s011_run`."""
    return table1_run(), s011_run()


#: Damping ratio and length of the long S = 0.11 run.
LONG_ETA = 0.01
LONG_REVOLUTIONS = 50
#: Relative change of the revolution maximum over the last five revolutions that counts as
#: settled (a bounded periodic response).
SETTLED = 1e-3


#: Newton variant of the long damped run: the Jacobian kept from step to step (damped, it does
#: not amplify round-off; within ~1e-8 relative of full Newton here).
LONG_NEWTON = "reuse"


@lru_cache(maxsize=None)
def long_run():
    """S = 0.11, Z = 1 with damping LONG_ETA, LONG_REVOLUTIONS revolutions (4 elements, 1 deg;
    the multibody chapter's eta = 0.01 run, shared with it within a kernel)."""
    c = TABLE1
    return multibody.simulate(FIG11_UNSTABLE_S, 1.0, c.r, c.L, eta=LONG_ETA, elements=4,
                              dtheta_deg=1.0, revolutions=LONG_REVOLUTIONS, newton=LONG_NEWTON)


def rows() -> list[Row]:
    out: list[Row] = []
    e = published.get("neubauer.fig11.speed.S0.2")
    omega, _ = multibody.physical_data(0.2, 1.0, TABLE1.r, TABLE1.L)
    out.append(row_from_published(e, omega, SPEED_REL * e.value, section=SECTION,
                                  item="crank speed of the multibody model for S = 0.2 (thesis rod, r = 2, L = 12)"))
    t1, s011 = runs()
    pk = t1.peaks()
    rows_ = (("37'", "neubauer.table1.37p.peak{}.q", "the modal equation (37') with K cos(theta)"),
             ("20", "neubauer.table1.20.peak{}_amp", "eq (20) by the 1963 difference scheme"),
             ("22", "neubauer.table1.22.peak{}_amp", "eq (22) by the 1963 difference scheme"))
    for eq, key, what in rows_:
        for i in range(4):
            e = published.get(key.format(i + 1))
            val = float(pk.value.iloc[i])
            out.append(row_from_published(
                e, val, AMP_REL * abs(e.value), section=SECTION, kind="check",
                item=f"Table 1 main peak {i + 1}: ({eq}) as printed vs the full multibody model",
                note=(f"the printed value is {what}; the full model has the exact axial force "
                      "(K cos(theta) misses the r/L cos(2 theta) part and the rod's axial "
                      "inertia), axial stretching and the geometric nonlinearity: multibody "
                      "chapter, cost of each assumption")))
    e = published.get("neubauer.s011.peak_q")
    sp = s011.peaks()
    val = float(np.max(np.abs(sp.value[sp.revolution == 2])))
    out.append(row_from_published(
        e, val, S011_REL * e.value, section=SECTION, kind="check",
        item="S = 0.11, Z = 1: largest |midspan| in revolution 2, full multibody model",
        note=("the full model is not parametrically unstable at S = 0.11: with the exact axial "
              "force the Floquet multipliers lie on the unit circle; the growth is an artefact of "
              "K cos(theta)")))
    res = long_run()
    env = multibody_long.revolution_envelope(res.theta, res.midspan).max_abs.to_numpy()
    change = float(abs(env[-1] - env[-6]) / env[-1])
    e = published.get("neubauer.stability.s011_stable")
    out.append(row_from_published(
        e, 1.0 if change < SETTLED else 0.0, 0.0, section=SECTION, kind="check",
        item=(f"S = 0.11, Z = 1, damping eta = {LONG_ETA}: full model bounded over "
              f"{LONG_REVOLUTIONS} revolutions (settles at {env[-1]:.3f} in, "
              f"{env[-1] / TABLE1.L * 100:.1f} % of L; change over the last five {change:.1e})"),
        note=("1 = bounded; the thesis's growth is a property of K cos(theta); undamped, the full "
              "model exceeds the linear model's bounded beat through the rod-piston axial mode "
              "(multibody chapter)")))
    return out
