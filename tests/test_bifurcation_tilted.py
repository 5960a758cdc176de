"""Bifurcations of the tilted (asymmetric) families of the forced pendulum
(slidercrank.pendulum.bifurcation.detect, locate_branch_point): every sign change of a test
function along the 500 lbf tilted family is located; the two zeros of det(M - I) where rf does
not turn are branch points (rank 3 of [M - I | dG/dw], a second family of non-reversible orbits
crosses), not folds; the bracket at the birth of the 100 lbf family compared two different test
functions and is not a bracket; and bad input."""
import functools

import numpy as np
import pytest

from slidercrank.pendulum import _branch_point
from slidercrank.pendulum import bifurcation as bf
from slidercrank.pendulum import fullperiod as fp
from slidercrank.pendulum.ritz import paper_model

M = paper_model()
D = np.array([1.0, 1.0, -1.0, -1.0])


@functools.lru_cache(maxsize=None)
def _sb_point(F0, lo, hi):
    a = fp.shoot(M, F0, lo)
    b = fp.shoot(M, F0, hi, y0=a.y0)
    ta, tb = (bf.test_functions(o)["symmetry-breaking"] for o in (a, b))
    return bf.locate(M, bf._interpolate(M, a, b, ta, tb), "symmetry-breaking", symmetric=True)


def _reversibility_defect(o):
    """``max |y(pi - tau) - D y(tau)|`` over the period, relative to the orbit's size: 0 on an
    orbit symmetric under the reversor ``tau -> pi - tau``, velocities reversed."""
    s = o.samples[:-1]
    n = s.shape[0]
    return float(np.max(np.abs(s[(n // 2 - np.arange(n)) % n] * D - s)) / np.abs(s).max())


def _rank_ratio(o):
    E = _branch_point.jacobian(M, o.y0, o.omega, o.F0, o.n_steps)[1]
    return _branch_point.rank_ratio(E, bf._scales(o))


@pytest.fixture(scope="module")
def tilted500():
    p = _sb_point(500.0, 3.3, 3.4)
    # the chapter's tilted family (one of the mirror pair)
    d = bf.switch_branch(M, p, side=1, rf_min=2.8, rf_max=4.2, max_steps=60)
    return d, bf.detect(M, d)


def test_every_sign_change_on_the_tilted_family_is_located(tilted500):
    d, found = tilted500
    assert found and not [q for q, _ in found if isinstance(q, str)]
    kinds = sorted((q.kind, round(q.rf, 4)) for q, _ in found)
    assert [k for k, _ in kinds].count("branch-point") == 2
    assert [k for k, _ in kinds].count("fold") == 3
    folds = sorted(q.rf for q, _ in found if q.kind == "fold")
    assert abs(folds[-1] - 3.4632) < 1e-4            # where the family turns back first
    for q, i in found:                               # each inside its own bracket's neighbours
        lo, hi = sorted((d.orbits[i].rf, d.orbits[i + 1].rf))
        if q.kind == "branch-point":
            assert lo < q.rf < hi
        assert abs(np.linalg.det(q.orbit.monodromy - np.eye(4))) < 1e-8 or q.kind == "period-doubling"


def test_branch_points_are_not_folds(tilted500):
    d, found = tilted500
    for q, i in found:
        a, b = d.orbits[i].rf, d.orbits[i + 1].rf
        if q.kind == "branch-point":
            # rank 3: two families cross; rf passes through monotonically along this one
            assert _rank_ratio(q.orbit) < 1e-12
            assert (a - q.rf) * (b - q.rf) < 0
            assert q.orbit.residual < 1e-10
        elif q.kind == "fold":
            # rank 4 and the family turns: both neighbours on one side of the fold's rf
            assert _rank_ratio(q.orbit) > 1e-4
            assert (a - q.rf) * (b - q.rf) > 0


def test_a_second_family_of_non_reversible_orbits_crosses_at_the_branch_points(tilted500):
    d, found = tilted500
    assert max(_reversibility_defect(o) for o in d.orbits) < 1e-7   # the tilted family is reversible
    for q, i in found:
        if q.kind != "branch-point":
            continue
        o = q.orbit
        sc = bf._scales(o)
        E = _branch_point.jacobian(M, o.y0, o.omega, o.F0, o.n_steps)[1]
        N = np.linalg.svd(E * sc)[2][-2:]            # the 2-D kernel (scaled)
        a, b = d.orbits[i], d.orbits[i + 1]
        chord = (np.append(b.y0, b.omega) - np.append(a.y0, a.omega)) / sc
        t = N.T @ (N @ chord)
        t /= np.linalg.norm(t)
        other = N.T @ N[:, 0]
        other -= (other @ t) * t
        v = other / np.linalg.norm(other) * sc
        second = fp.continue_branch(M, o, 1, rf_min=2.5, rf_max=4.0, h0=0.01, h_max=0.05,
                                    max_steps=3, tangent=np.append(v[:4], v[4] / o.omega))
        defects = [_reversibility_defect(x) for x in second.orbits[1:]]
        assert all(x.residual < 1e-9 for x in second.orbits)
        assert min(defects) > 1e-2 and np.all(np.diff(defects) > 0)


def test_branch_point_converged_in_steps_and_from_the_mirror_family(tilted500):
    d, found = tilted500
    bps = sorted(q.rf for q, _ in found if q.kind == "branch-point")
    q = next(q for q, _ in found if q.kind == "branch-point")
    o = q.orbit
    finer = fp._orbit_from_state(M, o.F0, o.omega, o.y0, 2 * o.n_steps)
    assert abs(bf.locate_branch_point(M, finer).rf - q.rf) < 1e-7
    mirror = bf.switch_branch(M, _sb_point(500.0, 3.3, 3.4), side=-1, rf_min=2.8, rf_max=4.2,
                              max_steps=45)
    mb = sorted(p.rf for p, _ in bf.detect(M, mirror)
                if not isinstance(p, str) and p.kind == "branch-point")
    assert len(mb) == 2 and np.max(np.abs(np.array(mb) - bps)) < 1e-9


def test_birth_of_the_100_lbf_family_is_not_a_bracket():
    p = _sb_point(100.0, 8.8, 9.0)
    d = bf.switch_branch(M, p, side=1, rf_min=8.0, rf_max=10.0, max_steps=8)
    o0, o1 = d.orbits[0], d.orbits[1]
    assert o0.symmetric and not o1.symmetric
    # the two orbits carry different fold tests: det(P + I) > 0 at the symmetric birth orbit,
    # det(M - I) < 0 on the tilted one; det(M - I) itself vanishes at the pitchfork (its
    # multiplier +1) and keeps one sign along the tilted family
    assert bf.test_functions(o0)["fold"] > 1 and bf.test_functions(o1)["fold"] < 0
    dets = [np.linalg.det(o.monodromy - np.eye(4)) for o in d.orbits]
    assert abs(dets[0]) < 1e-10 and all(x < 0 for x in dets[1:])
    assert bf.detect(M, d) == []


# -------------------------------------------------------------------------------- bad input
def test_bad_input_locate_branch_point(tilted500):
    d, _ = tilted500
    with pytest.raises(ValueError, match="orbit must be a PeriodicOrbit"):
        bf.locate_branch_point(M, 2.94)
    with pytest.raises(ValueError, match="model must be"):
        bf.locate_branch_point("paper", d.orbits[1])
    with pytest.raises(ValueError, match="tol must be > 0"):
        bf.locate_branch_point(M, d.orbits[1], tol=0.0)
    with pytest.raises(ValueError, match="maxiter must be an integer"):
        bf.locate_branch_point(M, d.orbits[1], maxiter=0)


def test_locate_branch_point_refuses_a_fold(tilted500):
    # at a fold E keeps rank 4: the branch-point system has no solution there
    _, found = tilted500
    fold = max((q for q, _ in found if q.kind == "fold"), key=lambda q: q.rf)
    with pytest.raises(RuntimeError, match="branch-point"):
        bf.locate_branch_point(M, fold.orbit)
