"""Huge finite inputs: a bound or a ValueError naming the parameter, never a loop that does
not end, an overflow or a silent NaN."""
import numpy as np
import pytest

from slidercrank.floquet import hill
from slidercrank.pendulum import bifurcation, flow, orbits, response
from slidercrank.pendulum.ritz import paper_model
from slidercrank.rod import timoshenko, zones

M = paper_model()


def test_scipy_characteristic_values_not_finite():
    with pytest.raises(ValueError, match="q: scipy's mathieu_a/mathieu_b are not finite"):
        hill.scipy_characteristic_values(1e300, 3)
    # within scipy's range the values are returned as before
    cv = hill.scipy_characteristic_values([0.0, 1.0], 2)
    assert np.allclose(cv.a[0], [0.0, 1.0, 4.0])


@pytest.mark.parametrize("periods", [1e300, 2e4])
def test_periods_bounded(periods):
    with pytest.raises(ValueError, match="periods must be <= 10000 per call"):
        flow.integrate_period(M, np.zeros(4), 1.0, 0.0, periods=periods)


def test_orbit_history_periods_bounded():
    o = orbits.shoot_free(M, 0.3)
    with pytest.raises(ValueError, match="periods must be <= 10000 per call"):
        orbits.orbit_history(M, o, periods=1e300)


@pytest.mark.parametrize("kw, match", [({"rf_max": 1e300}, "rf_max must be <= 1000"),
                                       ({"tol": 1e300}, "tol must be <= 1e-3"),
                                       ({"tol": 0.5}, "tol must be <= 1e-3")])
def test_frequency_response_bounds(kw, match):
    with pytest.raises(ValueError, match=match):
        response.frequency_response(M, 100.0, **kw)


@pytest.mark.parametrize("tol", [1e300, 0.25])
def test_zone_tolerance_below_window(tol):
    with pytest.raises(ValueError, match="tol must be < S_max - S_min"):
        zones.unstable_intervals(1.5, 0.05, 0.3, tol=tol)


@pytest.mark.parametrize("shear", [1e300, 2e3])
def test_timoshenko_shear_bounded(shear):
    with pytest.raises(ValueError, match="shear = E/\\(kappa G\\) must be <= 1000"):
        timoshenko.static_limit_S(1.5, 12.0, 0.3, shear)


def test_shaken_pendulum_threshold_no_crossing_at_large_force():
    # above about 1600 lbf the linear a w exceeds sqrt(2 g l) over the whole range above the
    # resonance: no upward crossing, NaN (a gap in the design chart); an ordinary force has one
    assert np.isnan(bifurcation.shaken_pendulum_threshold(M, 1e300))
    assert np.isnan(bifurcation.shaken_pendulum_threshold(M, 2000.0))
    assert 1.2 < bifurcation.shaken_pendulum_threshold(M, 100.0) < 20
