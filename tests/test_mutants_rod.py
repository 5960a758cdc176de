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
