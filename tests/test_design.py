"""Allowed crank speeds of a physical rod (rod.design)."""
import numpy as np
import pytest

from slidercrank.cases import THESIS_ROD as R
from slidercrank.rod import design, modal, stability, steady_state

ROD = (R.E, R.I, R.M3, R.M4, 2.0, 12.0)


def test_thesis_model_undamped_matches_safe_speed_ranges():
    """Under -K cos(theta), undamped, one mode: the zones of stability.safe_speed_ranges (Hill's
    Mathieu values, another code path)."""
    sr = design.speed_ranges(*ROD, omega_min=800.0, omega_max=2000.0, axial_force="thesis", eta=0.0)
    old = stability.safe_speed_ranges(*ROD, omega_min=800.0, omega_max=2000.0, modes=(1,),
                                      min_width=1e-6)
    bad = sr.to_frame().query("not allowed")[["omega_lo", "omega_hi"]].to_numpy()
    ref = np.array(old.unstable)
    assert bad.shape == ref.shape
    assert np.max(np.abs(bad - ref)) < 1e-6 * 2000


def test_static_speed_thesis_is_eq49_and_exact_is_higher():
    w49 = design.static_speed(*ROD, axial_force="thesis")
    assert abs(w49 - float(modal.max_crank_speed(R.E, R.I, R.M3, R.M4, 2.0, 12.0))) < 1e-6 * w49
    # the exact compressive force at bottom dead centre is smaller than K: a higher limit
    assert design.static_speed(*ROD, axial_force="exact") > 1.05 * w49


def test_ranges_cover_window_and_static_role_is_computed():
    sr = design.speed_ranges(*ROD, eta=0.02)
    f = sr.to_frame()
    assert f.omega_lo.iloc[0] == sr.omega_min and f.omega_hi.iloc[-1] == sr.omega_max
    assert np.allclose(f.omega_hi.values[:-1], f.omega_lo.values[1:])
    role = sr.static_role
    # the roles follow from the table: an unstable range below the static speed and an allowed
    # one above it exist exactly when the flags say so
    assert role["sufficient"] == (role["unstable_below_static"] == 0.0)
    assert role["necessary"] == (role["allowed_above_static"] == 0.0)
    assert sr.omega_allowed == f.query("not allowed").omega_lo.min()
    # damping: fewer unstable speeds than undamped
    und = design.speed_ranges(*ROD, eta=0.0).to_frame().query("not allowed")
    dam = f.query("not allowed")
    assert (dam.omega_hi - dam.omega_lo).sum() < (und.omega_hi - und.omega_lo).sum()


def test_stress_limit_is_a_root():
    sr = design.speed_ranges(*ROD, eta=0.02, sigma_allow=30000.0)
    w = sr.omega_stress
    assert np.isfinite(w)
    rod = R.with_(r=2.0, L=12.0)
    Z = (1 + R.M4 / R.M3) * 2.0 / 12.0
    wl = steady_state.static_speed_limit(Z, 12.0, rod)
    s = steady_state.speed_sweep(Z, 2.0, 12.0, rod, fractions=[w / wl], eta=0.02).stress[0]
    assert abs(s - 30000.0) < 1.0
    assert sr.omega_allowed <= w


def test_family_mass_follows_length():
    fc = design.family_chart([8.0, 12.0], 2.0, R.E, R.I, 4.6e-4, R.M4, 300.0, 3000.0)
    s = fc.to_frame()
    assert np.allclose(s.M3 / s.L_in, 4.6e-4)
    assert np.allclose(s.Z, (1 + R.M4 / s.M3) * 2.0 / s.L_in)
    assert s.omega_zones.iloc[0] > s.omega_zones.iloc[1]       # longer rod, lower speed
    assert set(fc.ranges.L_in) == {8.0, 12.0}


def test_bad_input_speed_ranges():
    with pytest.raises(ValueError, match="axial_force"):
        design.speed_ranges(*ROD, axial_force="K cos")
    with pytest.raises(ValueError, match="eta"):
        design.speed_ranges(*ROD, eta=-0.01)
    with pytest.raises(ValueError, match="E"):
        design.speed_ranges(0.0, *ROD[1:])
    with pytest.raises(ValueError, match="M3"):
        design.speed_ranges(R.E, R.I, -1.0, R.M4, 2.0, 12.0)
    with pytest.raises(ValueError, match="omega_min must be < omega_max"):
        design.speed_ranges(*ROD, omega_min=2000.0, omega_max=1000.0)
    with pytest.raises(ValueError, match="r must be < L"):
        design.speed_ranges(R.E, R.I, R.M3, R.M4, 12.0, 12.0)
    with pytest.raises(ValueError, match="sigma_allow"):
        design.speed_ranges(*ROD, sigma_allow=0.0)


def test_bad_input_static_speed():
    with pytest.raises(ValueError, match="axial_force"):
        design.static_speed(*ROD, axial_force="none")
    with pytest.raises(ValueError, match="I"):
        design.static_speed(R.E, 0.0, R.M3, R.M4, 2.0, 12.0)
    with pytest.raises(ValueError, match="M4"):
        design.static_speed(R.E, R.I, R.M3, -0.1, 2.0, 12.0)


def test_bad_input_stress_speed_limit():
    d = dict(E=R.E, I=R.I, M3=R.M3, M4=R.M4, r=2.0, L=12.0)
    with pytest.raises(ValueError, match="d must be a dict"):
        design.stress_speed_limit({"E": 1.0}, 1.0, 3e4, "exact", 0.02, omega_top=1000.0)
    with pytest.raises(ValueError, match="sigma_allow"):
        design.stress_speed_limit(d, 1.0, -3e4, "exact", 0.02, omega_top=1000.0)
    with pytest.raises(ValueError, match="omega_top"):
        design.stress_speed_limit(d, 1.0, 3e4, "exact", 0.02, omega_top=0.0)
    with pytest.raises(ValueError, match="samples"):
        design.stress_speed_limit(d, 1.0, 3e4, "exact", 0.02, omega_top=1000.0, samples=2)


def test_bad_input_family_chart():
    args = (2.0, R.E, R.I, 4.6e-4, R.M4, 300.0, 3000.0)
    with pytest.raises(ValueError, match="L_values"):
        design.family_chart([], *args)
    with pytest.raises(ValueError, match="L_values"):
        design.family_chart([-6.0], *args)
    with pytest.raises(ValueError, match="mass_per_length"):
        design.family_chart([12.0], 2.0, R.E, R.I, 0.0, R.M4, 300.0, 3000.0)
    with pytest.raises(ValueError, match="r must be < L"):
        design.family_chart([1.5], *args)


def test_static_speed_parameter():
    assert abs(design.static_speed_parameter(1.0, "thesis") - 1 / np.pi**2) < 1e-12
    # affine in Z where the minimum sits at bottom dead centre: check against a direct sample
    th = np.linspace(0, 2 * np.pi, 20001)
    from slidercrank.rod import zones
    a = zones.coefficients(th, 1.2, axial_force="exact")[:, 0, 0]
    assert abs(design.static_speed_parameter(1.2, "exact") + a.min() / np.pi**4) < 1e-8
    with pytest.raises(ValueError, match="axial_force"):
        design.static_speed_parameter(1.0, "K0")
    with pytest.raises(ValueError, match="Z"):
        design.static_speed_parameter(-1.0)
    with pytest.raises(ValueError, match="r must be < L"):
        design.static_speed_parameter(1.0, r=3.0, L=2.0)


def test_no_zero_width_range_at_the_window_end():
    # a zone running past omega_max is clipped there; the rounding of sqrt(cS / S) must not leave
    # a stable range of zero width [omega_max, omega_max] after it
    sr = design.speed_ranges(*ROD, omega_max=4000.0)
    widths = sr.frame.omega_hi - sr.frame.omega_lo
    assert widths.min() > 1e-6 * 4000.0
    assert sr.frame.omega_hi.iloc[-1] == pytest.approx(4000.0, rel=1e-12)
    assert not sr.frame.allowed.iloc[-1]        # the window ends inside the k = 2 zone


@pytest.mark.parametrize("axial_force", ["thesis", "eq20", "pin", "exact"])
def test_static_speed_parameter_unchecked_minimum_is_the_checked_one(axial_force):
    """The Brent refinement evaluates A_11 without re-validating the case each time: the same
    numbers as through ``zones.coefficients``."""
    from scipy.optimize import minimize_scalar

    from slidercrank.rod import zones

    for Z in (0.2, 1.0, 1.55):
        th = np.linspace(0.0, 2 * np.pi, 721)
        vals = zones.coefficients(th, Z, 2.0, 12.0, axial_force)[:, 0, 0]
        i = int(np.argmin(vals))
        res = minimize_scalar(lambda t: float(zones.coefficients(np.array([t]), Z, 2.0, 12.0,
                                                                 axial_force)[0, 0, 0]),
                              bounds=(th[max(i - 1, 0)], th[min(i + 1, th.size - 1)]),
                              method="bounded", options={"xatol": 1e-12})
        ref = max(0.0, -min(float(res.fun), float(vals[i])) / np.pi**4)
        assert design.static_speed_parameter(Z, axial_force) == ref
