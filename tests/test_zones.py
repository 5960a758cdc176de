"""Stability zones under every axial-force model: completeness, two methods, convergence."""
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from slidercrank.rod import multibody, stability, zones as zn

MODELS = ("thesis", "eq20", "pin", "exact")
PI = np.pi


@pytest.mark.parametrize("Z", [1.0, 1.5])
def test_thesis_model_matches_mathieu_characteristic_values(Z):
    """-K cos(theta), one mode, is Mathieu's equation: edges = Hill's a_r, b_r of stability."""
    t = zn.unstable_intervals(Z, 0.05, 1.0, "thesis", tol=1e-12).to_frame()
    ref = stability.unstable_intervals(Z, 1, S_min=0.05, S_max=1.0)
    ref = ref[ref.r > 0].set_index("r")
    for _, z in t.iterrows():
        k = int(z.k)
        assert abs(z.S_hi - ref.loc[k, "S_hi_full"]) < 1e-9 or z.S_hi == 1.0
        if z.S_lo > 0.05:
            assert abs(z.S_lo - ref.loc[k, "S_lo_full"]) < 1e-9
    assert set(t.k) == {int(k) for k in ref.index if ref.loc[k, "width"] > 1e-12}


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("Z", [1.0, 1.5])
def test_hill_and_monodromy_edges_agree(model, Z):
    t = zn.unstable_intervals(Z, 0.05, 1.0, model)
    assert t.max_edge_difference < 1e-8
    assert t.truncation_change < 1e-10
    f = t.to_frame()
    assert (f.width > 1e-6).all() and (np.diff(f.S_lo) > 0).all()
    assert (f.max_multiplier > 1.0).all()


def _ivp_family(S, Z, model, fam):
    """u1, u1', u2, u2' at pi by DOP853 on the coefficient function (independent integrator)."""
    a = lambda t: zn.coefficients(np.array([t]), Z, axial_force=model)[0, 0, 0]  # noqa: E731

    def rhs(t, y):
        k = PI**4 * S + a(t)
        return [y[1], -k * y[0], y[3], -k * y[2]]

    y = solve_ivp(rhs, (0, PI), [1, 0, 0, 1], method="DOP853", rtol=1e-12, atol=1e-13).y[:, -1]
    return {"u1": y[0], "u1'": y[1], "u2": y[2], "u2'": y[3]}[fam]


def test_exact_force_edges_against_solve_ivp_to_1e8():
    """The two narrow exact-force zones near S = 0.104 and 0.134: each edge is bracketed within
    -+1e-8 by sign changes of the independent DOP853 family function."""
    e = zn.hill_edges(1.0, 0.14, axial_force="exact")
    e = e[(e.S > 0.1) & (e.S < 0.14)]
    assert len(e) == 4
    for _, row in e.iterrows():
        lo = _ivp_family(row.S - 1e-8, 1.0, "exact", row.family)
        hi = _ivp_family(row.S + 1e-8, 1.0, "exact", row.family)
        assert lo * hi < 0, row


def test_no_zone_missed_against_brute_force_scan():
    """Every unstable point of a 60001-point scan lies in a listed zone, and each listed zone
    contains scan points (where wider than the scan step)."""
    S = np.linspace(0.095, 0.14, 60001)
    rad = zn.stability_chart(S, [1.0], "exact")[0]
    t = zn.unstable_intervals(1.0, 0.095, 0.14, "exact", tol=0.0).to_frame()
    inside = np.zeros(S.size, bool)
    for _, z in t.iterrows():
        inside |= (S >= z.S_lo - 1e-12) & (S <= z.S_hi + 1e-12)
        if z.width > 3 * (S[1] - S[0]):
            assert np.any(rad[(S > z.S_lo) & (S < z.S_hi)] > 1 + 1e-9)
    assert not np.any((rad > 1 + 1e-9) & ~inside)
    assert len(t) == 2                          # zones 6 and 7 of the exact force


def test_exact_zone_growth_against_multibody_rk4():
    """max |mu| in the zone near S = 0.104 against multibody.floquet_multipliers (RK4 on the
    Galerkin system, another integrator and code)."""
    z = zn.unstable_intervals(1.0, 0.1, 0.11, "exact").to_frame().iloc[0]
    S = 0.5 * (z.S_lo + z.S_hi)
    mine = float(zn.spectral_radius(S, 1.0, axial_force="exact"))
    other = float(np.abs(multibody.floquet_multipliers(S, 1.0, 2.0, 12.0, axial_force="exact",
                                                       modes=1, dtheta_deg=0.25)).max())
    assert abs(mine - other) < 1e-5
    assert 1.02 < z.max_multiplier < 1.03
    # S = 0.11 itself is stable under the exact force, unstable under the thesis's
    assert float(zn.spectral_radius(0.11, 1.0, axial_force="exact")) < 1 + 1e-9
    assert float(zn.spectral_radius(0.11, 1.0, axial_force="thesis")) > 1.5


def test_coupled_eq20_against_stability_coupled_boundaries():
    """The coupled (20) zone edges against stability.coupled_boundaries (separate code)."""
    t = zn.unstable_intervals(1.0, 0.09, 0.2, "eq20", modes=2).to_frame()
    cb = stability.coupled_boundaries(1.0, 1 / 6, 2, S_min=0.09, S_max=0.2).S.values
    for S in np.r_[t.S_lo, t.S_hi]:
        assert np.min(np.abs(cb - S)) < 1e-9


def test_mode_convergence():
    edges = []
    for N in (1, 2, 3):
        f = zn.unstable_intervals(1.0, 0.1, 0.14, "exact", modes=N).to_frame()
        edges.append(np.r_[f.S_lo, f.S_hi])
    assert np.max(np.abs(edges[1] - edges[0])) > 1e-6          # coupling moves the edges
    assert np.max(np.abs(edges[2] - edges[1])) < 1e-6          # converged by three modes


def test_damping_shrinks_zones_and_matches_shifted_problem():
    w = [zn.unstable_intervals(1.0, 0.1, 0.12, "thesis", eta=e).to_frame().width.sum()
         for e in (0.0, 0.01, 0.02)]
    assert w[0] > w[1] > w[2] > 0
    # one mode: mu_damped = exp(-2 pi beta) mu(S (1 - eta^2)), and equals stability's constant damping
    eta, S = 0.02, 0.108
    d = float(zn.spectral_radius(S, 1.0, axial_force="thesis", eta=eta))
    ref = float(np.abs(stability.floquet_multipliers(S, 1.0, eta=eta, damping="constant")).max())
    assert abs(d - ref) < 1e-9
    # coupled damped monodromy with 1 effective mode agrees with the one-mode formula
    dN = float(zn.spectral_radius(S, 1.0, axial_force="thesis", modes=2, eta=eta))
    assert abs(dN - d) < 1e-6
    # the exact force's narrow zones vanish with 1 % damping
    assert zn.unstable_intervals(1.0, 0.1, 0.14, "exact", eta=0.01).to_frame().empty


def test_coefficients_affine_in_Z_and_chart_pointwise():
    th = np.linspace(0, 2 * PI, 7)
    a = [zn.coefficients(th, Z, axial_force="exact", modes=2) for Z in (0.5, 1.0, 1.5)]
    assert np.max(np.abs(a[0] + a[2] - 2 * a[1])) < 1e-12
    S, Z = np.array([0.08, 0.104, 0.2]), np.array([0.7, 1.0])
    R = zn.stability_chart(S, Z, "exact")
    for i, z in enumerate(Z):
        assert np.allclose(R[i], zn.spectral_radius(S, z, axial_force="exact"), atol=1e-9)


def test_tongue_labels_follow_tips():
    t = zn.unstable_intervals(0.05, 0.03, 0.3, "thesis", tol=0.0).to_frame()
    for _, z in t.iterrows():
        tip = zn.tongue_tip(int(z.k))
        assert z.S_lo - 1e-3 < tip < z.S_hi + 1e-3


def test_edges_chart_lines():
    c = zn.zone_edges_chart([1.0, 1.5], 0.1, 0.2, "exact").to_frame()
    t = zn.unstable_intervals(1.5, 0.1, 0.2, "exact").to_frame()
    row = c[(c.Z == 1.5) & (c.k == 6)].iloc[0]
    assert abs(row.S_lo - t[t.k == 6].S_lo.iloc[0]) < 1e-8


# -- bad input ----------------------------------------------------------------------------------------
def test_bad_input_unstable_intervals():
    with pytest.raises(ValueError, match="axial_force"):
        zn.unstable_intervals(1.0, 0.05, 1.0, axial_force="K")
    with pytest.raises(ValueError, match="eta"):
        zn.unstable_intervals(1.0, 0.05, 1.0, eta=-0.1)
    with pytest.raises(ValueError, match="S_min"):
        zn.unstable_intervals(1.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="S_min must be < S_max"):
        zn.unstable_intervals(1.0, 0.5, 0.2)
    with pytest.raises(ValueError, match="Z"):
        zn.unstable_intervals(0.1, 0.05, 1.0, axial_force="exact")     # Z < r/L: negative piston
    with pytest.raises(ValueError, match="r must be < L"):
        zn.unstable_intervals(1.0, 0.05, 1.0, r=12.0, L=12.0)
    with pytest.raises(ValueError, match="modes"):
        zn.unstable_intervals(1.0, 0.05, 1.0, modes=0)
    with pytest.raises(ValueError, match="refine"):
        zn.unstable_intervals(1.0, 0.05, 1.0, eta=0.01, refine=False)


def test_bad_input_core_functions():
    for f in (lambda **k: zn.monodromy(0.1, 1.0, **k), lambda **k: zn.spectral_radius(0.1, 1.0, **k)):
        with pytest.raises(ValueError, match="axial_force"):
            f(axial_force="exactly")
        with pytest.raises(ValueError, match="eta"):
            f(eta=-1.0)
        with pytest.raises(ValueError, match="modes"):
            f(modes=True)
    with pytest.raises(ValueError, match="S"):
        zn.monodromy(-0.1, 1.0)
    with pytest.raises(ValueError, match="S"):
        zn.spectral_radius(np.nan, 1.0)
    for bad, msg in (({"axial_force": "x"}, "axial_force"), ({"r": -1.0}, "r"), ({"steps": 2}, "steps")):
        with pytest.raises(ValueError, match=msg):
            zn.half_period(0.1, 1.0, **bad)
    for bad, msg in ((dict(S_max=-1.0), "S_max"), (dict(S_max=1.0, modes=0), "modes"),
                     (dict(S_max=1.0, axial_force="pinned"), "axial_force")):
        with pytest.raises(ValueError, match=msg):
            zn.hill_edges(1.0, **bad)
    for args, msg in (((0,), "k"), ((1, 0), "n"), ((1.5,), "k")):
        with pytest.raises(ValueError, match=msg):
            zn.tongue_tip(*args)
    th = np.linspace(0, 1, 3)
    for kw, msg in ((dict(Z=-1.0), "Z"), (dict(Z=1.0, modes=0), "modes"), (dict(Z=1.0, L=1.0), "r must be < L")):
        with pytest.raises(ValueError, match=msg):
            zn.coefficients(th, **kw)


def test_bad_input_charts():
    with pytest.raises(ValueError, match="Z_values"):
        zn.zone_edges_chart([], 0.1, 0.2)
    with pytest.raises(ValueError, match="S_min must be < S_max"):
        zn.zone_edges_chart([1.0], 0.2, 0.1)
    with pytest.raises(ValueError, match="axial_force"):
        zn.zone_edges_chart([1.0], 0.1, 0.2, axial_force="none")
    with pytest.raises(ValueError, match="S_values"):
        zn.stability_chart([0.0, 0.1], [1.0])
    with pytest.raises(ValueError, match="eta"):
        zn.stability_chart([0.1], [1.0], eta=1.5)
    with pytest.raises(ValueError, match="Z_values"):
        zn.stability_chart([0.1], [0.01], axial_force="pin")
    with pytest.raises(ValueError, match="Z_values"):
        zn.stability_chart([0.1], [np.nan])


@pytest.mark.parametrize("model,old", [("thesis", "K"), ("eq20", "K_inertia"), ("pin", "pin"),
                                       ("exact", "exact")])
def test_coefficients_against_multibody_quadrature(model, old):
    """The closed-form modal matrices against multibody's Gauss quadrature of the tension."""
    th = np.linspace(0, 2 * PI, 19)
    A = zn.coefficients(th, 1.3, axial_force=model, modes=3)
    B, _ = multibody._linear_coefficients(th, 0.0, 1.3, 2.0, 12.0, old, 3, False)
    assert np.max(np.abs(A - B)) < 1e-10


def test_damped_coupled_radius_against_steady_state_monodromy():
    """Damped two-mode monodromy against rod.steady_state's augmented-system Magnus (its code)."""
    from slidercrank.rod import steady_state

    S = np.array([0.1044, 0.2])
    mine = zn.spectral_radius(S, 1.0, axial_force="exact", modes=2, eta=0.02)
    other = steady_state.periodic_response(S, 1.0, 2.0, 12.0, axial_force="exact", modes=2,
                                           eta=0.02).spectral_radius
    assert np.allclose(mine, other, atol=1e-7)


@pytest.mark.parametrize("axial_force", ["thesis", "eq20", "pin", "exact"])
@pytest.mark.parametrize("modes", [1, 2])
def test_prefilled_coefficients_are_bitwise_the_node_by_node_ones(axial_force, modes):
    """``_System.prefill`` computes A(theta) at all Magnus nodes in one array call: the same
    numbers as one node at a time, so the monodromy is unchanged to the last bit."""
    from slidercrank.rod import zone_core

    sysm = zone_core._System(1.3, 2.0, 12.0, axial_force, modes, steps=64)
    sysm._cache = {}                                   # a private cache for this test
    sysm.prefill(np.pi, 64)
    sysm.prefill(2 * np.pi, 128)
    assert len(sysm._cache) >= 2 * 128             # the Gauss nodes of both meshes
    for t, v in sysm._cache.items():
        assert np.array_equal(v, zone_core._A(np.array([t]), 1.3, 2.0, 12.0, axial_force, modes)[0])
    S = np.array([0.08, 0.11, 0.2])
    lazy = zone_core._System(1.3, 2.0, 12.0, axial_force, modes, steps=64)
    lazy._cache = {}
    lazy.prefill = lambda t1, steps: None             # the old path: A node by node
    for eta in (0.0, 0.02):
        assert np.array_equal(sysm.monodromy(S, eta), lazy.monodromy(S, eta))


def _pairs_one_mode_pandas(edges):
    """The zone pairing as first written, row by row with pandas (reference)."""
    P = edges[edges.multiplier == 1].reset_index(drop=True)
    A = edges[edges.multiplier == -1].reset_index(drop=True)
    zones = [(0, 1, -np.inf, P.loc[0, "S"], np.nan, P.loc[0, "S_mono"], None, P.loc[0, "family"])]
    k = 1
    while True:
        F, m = (A, -1) if k % 2 else (P, 1)
        if k >= len(F):
            break
        lo, hi = F.loc[k - 1], F.loc[k]
        zones.append((k, m, lo.S, hi.S, lo.S_mono, hi.S_mono, lo.family, hi.family))
        k += 1
    return zones


@pytest.mark.parametrize("axial_force, Z", [("thesis", 1.0), ("exact", 1.5), ("eq20", 0.4)])
def test_zone_pairing_on_arrays_equals_the_pandas_rows(axial_force, Z):
    from slidercrank.rod import zone_core

    e = zn.hill_edges(Z, 1.2, axial_force=axial_force)
    e = e.assign(S_mono=e.S + 1e-13)
    sysm = zone_core._sys(Z, 2.0, 12.0, axial_force, 1)
    new, ref = zn._pairs_one_mode(e, sysm), _pairs_one_mode_pandas(e)
    assert len(new) == len(ref) > 5
    for a, b in zip(new, ref):
        assert len(a) == len(b)
        for x, y in zip(a, b):
            assert (x == y) or (x is None and y is None) or (np.isnan(x) and np.isnan(y))
