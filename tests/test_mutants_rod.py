"""Pins behaviour of ``slidercrank.rod`` that the other tests left open.

Each test checks a second method (a chart against the pointwise multipliers it summarises; the
coupled zones against the one-mode tongues they continue), an identity of the physics (the
Rayleigh rod's edges, scaled back by the mass factor, solve the mode's Mathieu equation), or the
public contract (a frame holds the result's own arrays; an error names the parameter and the
limit it broke).
"""
import numpy as np
import pytest

from slidercrank.rod import coupled, fd1963, fem_convergence, rotary, stability, steady_state, zones

Z, L = 1.0, 12.0


# -- coupled chart: the summary of the pointwise multipliers ------------------------------------
@pytest.mark.parametrize("N", [1, 2])
def test_coupled_chart_is_the_pointwise_multipliers(N):
    S = np.array([0.1, 0.108, 0.2])
    Zs = np.array([0.5, 1.0])
    rho = 0.1
    ch = coupled.coupled_stability_chart(S, Zs, rho, N)
    assert ch.trace.shape == ch.spectral_radius.shape == (2, 3)
    for i, z in enumerate(Zs):
        for j, s in enumerate(S):
            mu = coupled.coupled_floquet_multipliers(s, z, rho, N)
            assert mu.shape == (2 * N,)
            assert ch.spectral_radius[i, j] == pytest.approx(np.abs(mu).max(), rel=1e-9)
            assert ch.trace[i, j] == pytest.approx(np.sum(mu).real, abs=1e-7)
    assert np.array_equal(ch.stable, ch.spectral_radius < 1 + 1e-6)
    assert f"({N} modes" in ch.method


# -- coupled zones: labelled by the one-mode tongue they continue -------------------------------
def test_two_mode_zones_carry_the_one_mode_tongue_labels():
    z1 = zones.unstable_intervals(Z, 0.1, 0.3, modes=1, growth=False).frame
    z2 = zones.unstable_intervals(Z, 0.1, 0.3, modes=2, growth=False).frame
    assert len(z2) == len(z1) >= 4
    assert list(z2["k"]) == list(z1["k"])
    # the second mode moves the first mode's tongues in this window by far less than a width
    np.testing.assert_allclose(z2["S_lo"], z1["S_lo"], rtol=1e-3)
    np.testing.assert_allclose(z2["S_hi"], z1["S_hi"], rtol=1e-3)
    # every zone's midpoint is unstable, every gap's midpoint stable (the one-mode chart's
    # spectral radius, a separate integration)
    mids = 0.5 * (z2["S_lo"].values + z2["S_hi"].values)
    gaps = 0.5 * (z2["S_hi"].values[:-1] + z2["S_lo"].values[1:])
    rad = zones.stability_chart(np.r_[mids, gaps], [Z], axial_force="thesis")
    n = len(mids)
    assert np.all(rad[0, :n] > 1.0 + 1e-6) and np.all(rad[0, n:] == 1.0)


# -- Rayleigh rod: the edges solve the mode's Mathieu equation ----------------------------------
def test_rayleigh_zone_edges_solve_the_scaled_mathieu_equation():
    k = 0.6
    z = rotary.zone_edges(Z, k, L, S_min=0.1, S_max=0.16, grid=101)
    assert list(z.columns) == ["n", "Z", "r", "edge", "S_euler", "S_rayleigh", "S_rayleigh_hill",
                               "shift", "speed_ratio"]
    assert len(z) >= 2 and set(z["edge"]) == {"lo", "hi"}
    assert np.all(z["shift"] > 0)                      # rotary inertia lowers the frequency
    np.testing.assert_allclose(z["S_rayleigh"], z["S_rayleigh_hill"], atol=1e-6)
    np.testing.assert_allclose(z["speed_ratio"] ** 2 * z["S_rayleigh"], z["S_euler"], rtol=1e-12)
    mu = rotary.mass_factor(1, k, L)
    T = np.trace(stability.monodromy(z["S_rayleigh"].values / mu, Z / mu, 1), axis1=-2, axis2=-1)
    assert np.max(np.abs(np.abs(T) - 2.0)) < 1e-5
    T = np.trace(stability.monodromy(z["S_euler"].values, Z, 1), axis1=-2, axis2=-1)
    assert np.max(np.abs(np.abs(T) - 2.0)) < 1e-5


# -- the 1963 recursion's mode table --------------------------------------------------------------
def test_scheme_modes_frame_holds_the_modes():
    res = fd1963.scheme_mode_properties(0.1, 1.0, intervals=8, dtheta_deg=1.0)
    f = res.to_frame()
    assert list(f.columns) == ["m", "effective_mass", "stiffness_ratio", "frequency_ratio",
                               "stability_ratio", "floquet_radius", "mesh_ratio"]
    assert len(f) == 7
    for c in f.columns[:-1]:
        np.testing.assert_array_equal(f[c].values, getattr(res, c))
    assert np.all(f["mesh_ratio"] == res.mesh_ratio)


# -- errors name the parameter and the limit --------------------------------------------------------
@pytest.mark.parametrize("elements, modes, limit", [(4, (9,), 8), (3, (0,), 6), (5, (1, 11), 10)])
def test_newmark_phase_error_states_the_mode_limit(elements, modes, limit):
    with pytest.raises(ValueError, match=rf"modes must be integers in \[1, 2 elements\] = \[1, {limit}\]"):
        fem_convergence.newmark_phase_error(0.1, L, 360, elements=elements, modes=modes)


@pytest.mark.parametrize("rod, got", [(3.0, "float"), ("steel", "str"), (None, "NoneType")])
def test_consistent_rod_names_the_wrong_type(rod, got):
    with pytest.raises(ValueError, match=rf"rod must be a NeubauerRod, got {got}$"):
        steady_state.consistent_rod(6.0, rod=rod)


# -- the main peaks carry each case's own parameters ---------------------------------------------
def test_modal_peaks_carry_each_case_parameters():
    from slidercrank.rod import modal
    Zs = np.array([[0.5], [1.5]])
    res = modal.solve_mode(1, 0.2, Zs, 2.0, L, revolutions=1, dtheta_deg=1.0)
    pk = res.peaks()
    assert set(pk["case"]) == {0, 1}
    for c, z in enumerate(Zs.ravel()):
        rows = pk[pk["case"] == c]
        assert np.all(rows["Z"] == z) and np.all(rows["S"] == 0.2) and np.all(rows["n"] == 1)
    # the two cases differ: Z enters the response
    assert not np.allclose(pk[pk.case == 0]["q"].values, pk[pk.case == 1]["q"].values)


# -- app. C: the exact piston error is the difference of two exact piston positions ---------------
def test_exact_piston_error_is_the_difference_of_piston_positions():
    from slidercrank.rod import shortening
    r, L_, q = 2.5, 12.0, 0.05
    theta = np.linspace(0.0, np.pi, 7)
    dL = shortening.rod_shortening(q, L_)
    s2 = np.sin(theta) ** 2
    x = lambda length: r * np.cos(theta) + np.sqrt(length**2 - r**2 * s2)  # noqa: E731
    got = shortening.piston_error(q, theta, r, L_, exact=True)
    np.testing.assert_allclose(got, x(L_) - x(L_ - dL), rtol=1e-9)
    # to first order in Delta L: Delta L / sqrt(1 - (r/L)^2 sin^2 theta) (the docstring's claim)
    np.testing.assert_allclose(got, dL / np.sqrt(1 - (r / L_) ** 2 * s2), rtol=2 * dL / L_)


@pytest.mark.parametrize("kw, name", [(dict(r=np.array([2.0, 3.0])), "r"),
                                      (dict(L=np.array([12.0, 13.0])), "L")])
def test_piston_error_names_the_array_that_does_not_broadcast(kw, name):
    from slidercrank.rod import shortening
    args = dict(q=np.zeros(3), theta=np.zeros(3), r=2.0, L=12.0) | kw
    with pytest.raises(ValueError, match=rf"\b{name}\b.*shape"):
        shortening.piston_error(**args)


# -- the speed sweep: its default grid and its resonance table --------------------------------------
def test_speed_sweep_default_grid_and_resonance_speeds():
    sw = steady_state.speed_sweep(1.5, 2.0, 12.0, modes=1)
    # default: 100 speeds from a tenth of the static limit up to it
    assert sw.fraction.size == 100 and sw.fraction[0] == pytest.approx(0.1) and sw.fraction[-1] == 1.0
    res = sw.resonances
    assert list(res.columns) == ["mode", "order", "S", "fraction"]
    assert len(res) > 0 and np.all((res["fraction"] >= 0.1) & (res["fraction"] <= 1.0))
    # a speed's parameter is S = (Z / pi^2) / nu^2 (speeds as fractions nu of the static limit)
    np.testing.assert_allclose(res["S"], (1.5 / np.pi**2) / res["fraction"] ** 2, rtol=1e-10)


@pytest.mark.parametrize("n", [0, 1.0, True])
def test_tongue_tip_names_n(n):
    with pytest.raises(ValueError, match="^n must be an integer >= 1"):
        zones.tongue_tip(1, n=n)


# -- more errors that must name their parameter -------------------------------------------------------
@pytest.mark.parametrize("Zbad", [-1.0, 0.0, np.array([1.0, 2.0])])
def test_mass_ratio_names_Z(Zbad):
    from slidercrank.rod import beam
    with pytest.raises(ValueError, match="^Z must be"):
        beam.mass_ratio(Zbad, 2.0, 12.0)


@pytest.mark.parametrize("Lbad", [np.array([12.0, 13.0]), "x", np.nan])
def test_solve_fem_names_L(Lbad):
    from slidercrank.rod import fem
    with pytest.raises(ValueError, match="^L must be"):
        fem.solve_fem(0.2, 1.0, 2.0, Lbad, elements=4, steps_per_rev=90, revolutions=1)


@pytest.mark.parametrize("xbad", [np.nan, np.inf, "a"])
def test_fem_tension_names_x(xbad):
    from slidercrank.rod import fem
    with pytest.raises(ValueError, match="^x must be"):
        fem.tension(xbad, 0.0, 1.0, 2.0, 12.0)


# -- the centripetal option reaches the linear solver ---------------------------------------------------
def test_linear_response_centripetal_term_changes_the_response():
    from slidercrank.rod import linear
    kw = dict(modes=1, revolutions=1, dtheta_deg=1.0)
    a = linear.linear_response(0.2, 1.0, 2.0, 12.0, **kw)
    b = linear.linear_response(0.2, 1.0, 2.0, 12.0, centripetal=True, **kw)
    assert a.centripetal is False and b.centripetal is True
    assert not np.allclose(a.midspan, b.midspan, rtol=1e-6, atol=0.0)


# -- results keep the parameters they ran with -----------------------------------------------------
def test_rayleigh_modal_sum_keeps_S():
    m = rotary.modal_sum(0.2, 1.0, 2.0, 12.0, 0.3, modes=(1,), revolutions=1, dtheta_deg=1.0)
    assert m.S == 0.2 and m.modes == (1,)


# -- Hill's intervals are clipped to the window --------------------------------------------------------
def test_hill_intervals_are_clipped_to_the_window():
    from slidercrank.rod import zones_hill
    full = zones_hill.unstable_intervals(Z, 1, 0.1, 0.2)
    cut = zones_hill.unstable_intervals(Z, 1, 0.106, 0.11)       # inside zone 6 (0.10398-0.11246)
    z6 = full[full.r == 6].iloc[0]
    assert z6.S_lo < 0.106 and z6.S_hi > 0.11
    row = cut[cut.r == 6].iloc[0]
    assert row.S_lo == 0.106 and row.S_hi == 0.11
    assert row.width == pytest.approx(0.004, rel=1e-12)
    assert row.S_lo_full == pytest.approx(z6.S_lo, rel=1e-12) and row.S_hi_full == pytest.approx(z6.S_hi, rel=1e-12)


# -- the monodromy obeys Liouville's formula: det M = exp(-INT_0^2pi trace(C) dtheta) -----------
def test_monodromy_default_is_undamped_and_liouville_holds_with_damping():
    from slidercrank.rod import zone_core
    S = np.array([0.08, 0.15, 0.3])
    # default eta = 0: the undamped flow preserves volume
    np.testing.assert_allclose(np.linalg.det(zone_core.monodromy(S, Z)), 1.0, atol=1e-9)
    np.testing.assert_array_equal(zone_core.monodromy(S, Z), zone_core.monodromy(S, Z, eta=0.0))
    for modes in (1, 2):
        eta = 0.02
        n = np.arange(1, modes + 1)
        c = 2 * eta * np.pi**2 * np.sqrt(S)[:, None] * n**4          # damping of each mode
        want = np.exp(-2 * np.pi * c.sum(axis=1))
        got = np.linalg.det(zone_core.monodromy(S, Z, modes=modes, eta=eta))
        np.testing.assert_allclose(got, want, rtol=1e-7)


@pytest.mark.parametrize("bad", [np.array([0.5, 1.0]), [1.0, 2.0]])
def test_window_and_damping_must_be_single_numbers(bad):
    from slidercrank.rod import zone_core
    with pytest.raises(ValueError, match="^S_max must be a single number"):
        zone_core.hill_edges(Z, bad)
    with pytest.raises(ValueError, match="^eta must be a single number"):
        zones.unstable_intervals(Z, 0.1, 0.2, eta=bad)


def test_speed_sweep_without_resonances_keeps_the_columns():
    sw = steady_state.speed_sweep(1.5, 2.0, 12.0, fractions=[0.99, 1.0], modes=1)
    assert len(sw.resonances) == 0
    assert list(sw.resonances.columns) == ["mode", "order", "S", "fraction"]


@pytest.mark.parametrize("Lbad", [-12.0, 0.0, -1e-9])
def test_timoshenko_modal_sum_names_L(Lbad):
    from slidercrank.rod import timoshenko
    with pytest.raises(ValueError, match="^L must be > 0"):
        timoshenko.modal_sum(0.2, 1.0, 2.0, Lbad, 0.3, 3.0)


# -- more results that must keep their settings and document their columns ------------------------
def test_modal_result_keeps_its_method_and_peaks_use_the_mode():
    from slidercrank.rod import modal, shortening
    for method in ("rk4", "dop853"):
        assert modal.solve_mode(1, 0.2, 1.0, 2.0, L, revolutions=1, dtheta_deg=1.0,
                                method=method).method == method
    # delta_XB of a mode-3 peak is app. C for mode 3 (the shortening grows like n^2)
    res = modal.solve_mode(3, 0.2, 1.0, 2.0, L, revolutions=1, dtheta_deg=1.0)
    pk = res.peaks()
    want = [shortening.piston_error(q, np.radians(t), 2.0, L, n=3) for q, t in zip(pk.q, pk.theta_deg)]
    np.testing.assert_allclose(pk.delta_XB, want, rtol=1e-12)
    np.testing.assert_allclose(pk.delta_L, shortening.rod_shortening(pk.q.values, L, n=3), rtol=1e-12)


def test_damped_single_zone_lies_inside_its_undamped_zone():
    und = zones.unstable_intervals(Z, 0.1, 0.12).frame
    dam = zones.unstable_intervals(Z, 0.1, 0.12, eta=0.01).frame
    assert len(und) == len(dam) == 1
    assert und.S_lo[0] < dam.S_lo[0] < dam.S_hi[0] < und.S_hi[0]
    # edge_difference compares Hill with the monodromy: not defined for damped zones
    assert np.isfinite(und.edge_difference[0]) and np.isnan(dam.edge_difference[0])


def test_hill_intervals_frame_columns():
    from slidercrank.rod import zones_hill
    f = zones_hill.unstable_intervals(Z, 1, 0.1, 0.2)
    assert set(f.columns) == {"n", "Z", "r", "multiplier", "S_lo", "S_hi", "width", "S_lo_full",
                              "S_hi_full"}
    assert np.all(f["Z"] == Z) and np.all(f["n"] == 1)



def test_time_convergence_default_model_is_the_thesis_model():
    from slidercrank.rod import fem_convergence
    kw = dict(elements=4, steps=(90, 180, 360))
    a = fem_convergence.time_convergence(0.2, 1.0, 2.0, L, **kw)
    b = fem_convergence.time_convergence(0.2, 1.0, 2.0, L, axial="thesis", **kw)
    assert a.equals(b)


@pytest.mark.parametrize("bad", [np.array([0.0, 0.1]), [0.01, 0.02]])
def test_mathieu_chart_names_eta(bad):
    from slidercrank.rod import mathieu
    with pytest.raises(ValueError, match="^eta must be a single number"):
        mathieu.stability_chart([0.1, 0.2], [1.0], eta=bad)


def test_timoshenko_modal_sum_of_one_mode():
    from slidercrank.rod import timoshenko
    kw = dict(revolutions=1, steps_per_rev=360)
    one = timoshenko.modal_sum(0.2, 1.0, 2.0, L, 0.3, 3.0, modes=(1,), **kw)
    two = timoshenko.modal_sum(0.2, 1.0, 2.0, L, 0.3, 3.0, modes=(1, 3), **kw)
    assert one.modes == (1,) and np.all(np.isfinite(one.midspan))
    # mode 3 adds a small correction to mode 1's midspan response
    assert 0 < np.max(np.abs(two.midspan - one.midspan)) < 0.2 * np.max(np.abs(one.midspan))


def test_hill_intervals_against_the_monodromy_zones():
    # second method: the zones of unstable_intervals (Hill edges refined on the monodromy)
    from slidercrank.rod import zones_hill
    hill = zones_hill.unstable_intervals(Z, 1, 0.1, 0.3)
    mono = zones.unstable_intervals(Z, 0.1, 0.3, modes=1, growth=False).frame
    assert list(hill["r"]) == list(mono["k"])
    np.testing.assert_allclose(hill["S_lo"], mono["S_lo"], rtol=1e-6)
    np.testing.assert_allclose(hill["S_hi"], mono["S_hi"], rtol=1e-6)


@pytest.mark.parametrize("omega_max", [None, 4200.0])     # 4200: the range ends in a stable gap
def test_speed_ranges_S_follows_the_crank_speed(omega_max):
    from slidercrank.cases import THESIS_ROD as rod
    from slidercrank.rod import design
    t = design.speed_ranges(rod.E, rod.I, rod.M3, rod.M4, rod.r, rod.L, omega_max=omega_max)
    t = t.frame if hasattr(t, "frame") else t
    assert len(t) >= 3 and set(t.allowed) == {True, False}
    # S is proportional to 1 / omega^2 (eq 39): S omega^2 is one constant; the fast end of a
    # range has the small S
    cS = t.S_lo.iloc[0] * t.omega_hi.iloc[0] ** 2
    np.testing.assert_allclose(t.S_lo * t.omega_hi**2, cS, rtol=1e-9)
    np.testing.assert_allclose(t.S_hi * t.omega_lo**2, cS, rtol=1e-9)


def test_modal_delta_XB_is_app_C_on_the_whole_history():
    from slidercrank.rod import modal, shortening
    res = modal.solve_mode(3, 0.2, 1.0, 2.0, L, revolutions=1, dtheta_deg=1.0)
    want = shortening.piston_error(res.q, res.theta, 2.0, L, n=3)
    np.testing.assert_allclose(res.delta_XB(), want, rtol=1e-12)


def test_time_convergence_columns():
    from slidercrank.rod import fem_convergence
    t = fem_convergence.time_convergence(0.2, 1.0, 2.0, L, elements=4, steps=(90, 180, 360))
    for c in ("steps_per_rev", "peak4", "change_history", "change_peaks", "order_history",
              "order_peaks", "richardson_change", "richardson_gain"):
        assert c in t.columns, c


@pytest.mark.parametrize("eta", [1.0, 1.5, 0.0])
def test_full_steady_state_eta_is_a_damping_ratio_below_one(eta):
    from slidercrank.rod import multibody_long
    with pytest.raises(ValueError, match="^eta must"):
        multibody_long.full_steady_state(0.2, 1.0, 2.0, L, eta=eta)


@pytest.mark.parametrize("bad", [np.array([1.0, 2.0]), [3.0, 3.1]])
def test_frequency_ratio_names_shear(bad):
    with pytest.raises(ValueError, match="^shear must be a single number"):
        rotary.frequency_ratio(1, 0.3, L, shear=bad)


@pytest.mark.parametrize("S, Zs", [([], [1.0]), ([0.1], []), ([[0.1, 0.2]], [1.0])])
def test_zone_chart_refuses_empty_or_2d_axes(S, Zs):
    with pytest.raises(ValueError, match="S_values|Z_values"):
        zones.stability_chart(S, Zs, axial_force="thesis")


def test_boundaries_monodromy_uses_its_steps():
    from slidercrank.rod import zones_hill
    a = zones_hill.boundaries_monodromy(Z, 1, 0.1, 0.2, grid=101, steps=64)
    b = zones_hill.boundaries_monodromy(Z, 1, 0.1, 0.2, grid=101, steps=512)
    sa, sb = (x.select_dtypes("number").to_numpy(float) for x in (a, b))
    assert sa.shape == sb.shape
    d = np.nanmax(np.abs(sa - sb))
    assert 0 < d < 1e-3          # a coarser integration moves the edges, a little
