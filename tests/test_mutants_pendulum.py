"""Pins behaviour of ``slidercrank.pendulum`` that the other tests left open.

Each test checks the public contract (a result's ``to_frame`` carries the result's own arrays
under the documented column names; a keyword reaches the computation it names; an error names
the parameter) or an identity of the physics (the printed cubic's ``C1`` grows like ``rf^2``; a
harmonic-balance orbit solved from a guess of another truncation is the orbit solved from
scratch).
"""
import numpy as np
import pytest

from slidercrank.pendulum import fullperiod as fp
from slidercrank.pendulum import harmonic_balance as hb
from slidercrank.pendulum import ritz, variants
from slidercrank.pendulum.ritz import paper_model

M = paper_model()
WL1 = float(M.linear_modes().frequencies[0])


# -- to_frame: the documented columns, holding the result's own values -------------------------
def test_linear_modes_frame_holds_the_modes():
    m = M.linear_modes()
    f = m.to_frame()
    assert list(f.columns) == ["mode", "omega_rad_s", "X", "Phi", "modal_mass", "modal_stiffness"]
    np.testing.assert_array_equal(f["modal_mass"], m.modal_mass)
    np.testing.assert_array_equal(f["modal_stiffness"], m.modal_stiffness)
    # the modal stiffness over the modal mass is the squared frequency (a second route)
    np.testing.assert_allclose(f["modal_stiffness"] / f["modal_mass"], f["omega_rad_s"] ** 2, rtol=1e-10)


def test_backbone_frames_hold_B2():
    w = WL1 * np.array([0.9, 0.95, 0.99])
    for bb in (M.backbone(w), M.printed_backbone(w)):
        f = bb.to_frame()
        assert list(f.columns) == ["omega", "B1", "B2", "phi1", "x1"]
        np.testing.assert_array_equal(f["B2"], bb.B2)
        np.testing.assert_array_equal(f["B1"], bb.B1)
    # the printed second formula is not zero: the column is not trivially the consistent zeros
    assert np.all(np.abs(M.printed_backbone(w).to_frame()["B2"]) > 0)


def test_forced_first_harmonic_frame_carries_F0():
    res = M.forced_first_harmonic([0.5, 2.0], 100.0)
    f = res.to_frame()
    assert set(f.columns) == {"rf", "root", "ra1", "phi1", "x1", "stable", "F0"}
    assert np.all(f["F0"] == 100.0)
    assert len(f) == int(res.n_real.sum())


def test_periodic_orbit_frame_is_one_period_on_an_even_grid():
    o = fp.shoot(M, 100.0, 2.0)
    f = o.to_frame()
    n = o.samples.shape[0] - 1
    np.testing.assert_allclose(np.diff(f["tau"]), 2 * np.pi / n, rtol=1e-12)
    assert f["tau"].iloc[0] == 0.0 and f["tau"].iloc[-1] == pytest.approx(2 * np.pi, rel=1e-14)
    np.testing.assert_allclose(f["t"] * o.omega, f["tau"], rtol=1e-14)
    np.testing.assert_array_equal(f["phi"], o.samples[:, 1])
    np.testing.assert_allclose(f["phidot"], o.omega * o.samples[:, 3], rtol=1e-14)


def test_hb_orbit_frame_amplitudes_are_the_harmonics():
    o = hb.solve(M, 100.0, 2.0, 6)
    f = o.to_frame()
    assert list(f["harmonic"]) == list(range(7))
    assert f["phi"].iloc[1] == pytest.approx(abs(o.phi1), rel=1e-14)
    assert f["x"].iloc[1] == pytest.approx(abs(o.x1), rel=1e-14)
    assert f["phi"].iloc[0] == pytest.approx(abs(o.phi_mean), abs=1e-15)
    # x and phi differ (two coordinates, not one read twice)
    assert not np.allclose(f["x"], f["phi"])


# -- harmonic balance from a guess of another truncation ----------------------------------------
@pytest.mark.parametrize("H_from, H_to", [(4, 8), (8, 5)])
def test_hb_guess_of_another_truncation_converges_to_the_same_orbit(H_from, H_to):
    g = hb.solve(M, 100.0, 2.0, H_from)
    a = hb.solve(M, 100.0, 2.0, H_to, guess=g)
    b = hb.solve(M, 100.0, 2.0, H_to)
    assert a.harmonics == H_to
    np.testing.assert_allclose(a.coefficients, b.coefficients, atol=1e-10)
    # the resized guess is already close: the low harmonics agree with the guess's
    assert a.phi1 == pytest.approx(g.phi1, rel=1e-3)


# -- ritz: the functional form passes its keywords through ----------------------------------------
def test_ritz_coefficients_function_is_the_method_with_its_keywords():
    w = np.array([0.8, 1.0]) * WL1
    for kw in ({}, {"gravity_sign": -1}, {"quartic_gravity": False},
               {"gravity_sign": -1, "quartic_gravity": False}):
        got = ritz.ritz_coefficients(M, w, **kw)
        want = M.ritz_coefficients(w, **kw)
        assert got.keys() == want.keys()
        for k in want:
            np.testing.assert_array_equal(got[k], want[k])
    # the keywords change the coefficients (so passing them through is observable)
    flipped = ritz.ritz_coefficients(M, w, gravity_sign=-1)
    plain = ritz.ritz_coefficients(M, w)
    assert any(not np.allclose(flipped[k], plain[k]) for k in plain)


# -- the printed cubic: C1* = Mc A2^3 B1st^3 wL1^2 rf^2 / (2 l^2) grows like rf^2 --------------
def test_printed_forced_coefficients_depend_on_rf():
    rf = np.array([0.5, 1.0, 2.0])
    c = M.printed_forced_coefficients(rf, 100.0)
    np.testing.assert_allclose(c.C1 / c.C1[1], rf**2, rtol=1e-12)
    assert c.C3[0] == pytest.approx(-100.0)


# -- bad input names the parameter ------------------------------------------------------------------
@pytest.mark.parametrize("maxiter", [0, 2.5, True])
def test_free_orbit_maxiter_is_named(maxiter):
    with pytest.raises(ValueError, match="maxiter must be an integer >= 1"):
        fp.free_orbit(M, 0.5, maxiter=maxiter)


# -- bifurcation: the continuation limits reach both families; a dimensionless criterion --------
def test_symmetric_branches_pass_max_steps_to_both_families():
    from slidercrank.pendulum import bifurcation as bf
    for br in bf.symmetric_branches(M, 100.0, rf_max=10.0, max_steps=4):
        assert len(br.orbits) == 5, br.label
        assert "max_steps" in br.reason, br.label


def test_shaken_pendulum_criterion_is_dimensionless():
    # (x1 omega)^2 / (2 g l) is a pure number: the same in ft-lbf-s and in SI
    from slidercrank.pendulum import bifurcation as bf
    si = paper_model("SI")
    F0_si = 100.0 * 4.4482216152605        # lbf -> N
    a = bf.bifurcation_points(M, 100.0, rf_max=4.0)
    b = bf.bifurcation_points(si, F0_si, rf_max=4.0)
    assert list(a["kind"]) == list(b["kind"])
    np.testing.assert_allclose(a["rf"], b["rf"], rtol=1e-6)
    np.testing.assert_allclose(a["aw2_over_2gl"], b["aw2_over_2gl"], rtol=1e-5)
    assert np.all(a["aw2_over_2gl"] > 0)


@pytest.mark.parametrize("max_steps", [0, 1.5, False])
def test_continue_branch_max_steps_is_named(max_steps):
    with pytest.raises(ValueError, match="max_steps must be an integer >= 1"):
        fp.continue_branch(M, fp.shoot(M, 100.0, 2.0), 1, max_steps=max_steps)


# -- the odd harmonic balance of the free orbit against shooting -----------------------------------
def test_free_balance_against_the_shot_free_orbit():
    from slidercrank.pendulum import odd_balance
    phi0 = 0.5
    b = odd_balance.harmonic_balance_free(M, phi0, harmonics=9)
    o = fp.free_orbit(M, phi0)
    assert b.x.shape == b.phi.shape == (9,)
    assert b.omega == pytest.approx(o.omega, rel=1e-8)
    # at t = 0 every cosine is 1: the coefficient sums are the state where phi is at its extremum
    assert np.sum(b.phi) == pytest.approx(phi0, rel=1e-10)
    assert np.sum(b.x) == pytest.approx(o.samples[0, 0], rel=1e-6)
    w, x, phi = b
    np.testing.assert_array_equal(x, b.x)


# -- basins: the frame of initial states and their labels -----------------------------------------
def test_basins_frame_labels_follow_the_distance():
    from slidercrank.pendulum import damped as dm
    MD = dm.with_damping_ratio(M, 0.05)
    o = fp.shoot(MD, 100.0, 0.5)
    radius = 0.1
    b = dm.basins(MD, 100.0, 0.5, [o], phi_range=(-0.3, 0.3), phidot_range=(-1.0, 1.0), n=3,
                  periods=20, radius=radius)
    assert list(b.columns) == ["phi0", "phidot0", "label", "distance"]
    assert len(b) == 9 and np.all(b["distance"] >= 0)
    np.testing.assert_array_equal(b["label"], np.where(b["distance"] < radius, 0, -1))
    # a radius no state reaches in 20 periods: every state is "not settled" (-1)
    tight = dm.basins(MD, 100.0, 0.5, [o], phi_range=(-0.3, 0.3), phidot_range=(-1.0, 1.0), n=3,
                      periods=20, radius=1e-12)
    assert np.all(tight["distance"] >= 1e-12) and np.all(tight["label"] == -1)


def test_sweep_refuses_a_frequency_list_that_turns():
    from slidercrank.pendulum import damped as dm
    MD = dm.with_damping_ratio(M, 0.02)
    for rf in ([1.0, 0.9, 1.1], [0.8, 0.8, 0.9], [1.2, 1.3, 1.25]):
        with pytest.raises(ValueError, match="^rf must be strictly monotone"):
            dm.sweep(MD, 100.0, rf)


# -- a point Newton cannot locate is reported with the bracket it lies in ------------------------------
def test_detect_reports_an_unlocated_point_with_its_bracket(monkeypatch):
    from slidercrank.pendulum import bifurcation as bf
    br = bf.symmetric_branches(M, 100.0, rf_max=4.0)[0]           # in-phase: folds, a pitchfork
    found = bf.detect(M, br)
    assert len(found) >= 2 and all(isinstance(p, bf.Bifurcation) for p, _ in found)

    def fail(*args, **kwargs):
        raise RuntimeError("Newton did not converge")
    monkeypatch.setattr(bf, "locate", fail)
    monkeypatch.setattr(bf, "_fold_or_branch_point", fail, raising=False)   # asymmetric folds
    failed = bf.detect(M, br)
    assert [i for _, i in failed] == [i for _, i in found]
    for (msg, i), (p, _) in zip(failed, found):
        lo, hi = br.orbits[i].rf, br.orbits[i + 1].rf
        assert msg == (f"{p.kind} between rf = {lo:.6g} and {hi:.6g} not located: "
                       "Newton did not converge")
        # the located point is near its bracket (at a fold the branch turns back in rf, so it
        # need not lie between the two neighbours' rf)
        assert abs(p.rf - lo) < 0.05 and abs(p.rf - hi) < 0.05


# -- the printed backbone starts from zero amplitude where its radicand vanishes --------------------
def test_printed_backbone_starts_continuously_from_zero_amplitude():
    import dataclasses
    # with a soft spring (k / 100) the printed eq (8) has a real root in omega: below it no real
    # B1, above it B1 grows continuously from zero
    soft = dataclasses.replace(M, k=M.k / 100)
    w = np.linspace(1.0, 4.0, 301)
    B1 = soft.printed_backbone(w).B1 / soft.l
    real = np.isfinite(B1)
    first = int(np.argmax(real))
    assert 0 < first and np.all(real[first:]) and not np.any(real[:first])
    assert B1[first] < 0.15                      # one grid step above the root: a small amplitude
    assert np.all(np.diff(B1[first:]) > 0)


def test_forced_first_harmonic_records_its_variant():
    from slidercrank.pendulum.averaging import variant_name
    for gs, qg in ((1, True), (-1, True), (1, False)):
        res = M.forced_first_harmonic([0.5, 2.0], 100.0, gravity_sign=gs, quartic_gravity=qg)
        assert res.variant == variant_name(gs, qg)
    assert M.forced_first_harmonic([0.5], 100.0).variant == "consistent"


def test_shaken_pendulum_threshold_is_nan_for_a_tiny_force_and_inside_its_window():
    from slidercrank.pendulum import bifurcation as bf
    w1, w2 = M.linear_modes().frequencies
    assert np.isnan(bf.shaken_pendulum_threshold(M, 0.01))      # a w stays below sqrt(2 g l)
    for F0 in (1.0, 100.0):
        rf = bf.shaken_pendulum_threshold(M, F0)
        assert 1.2 < rf < w2 / w1


@pytest.mark.parametrize("bad", [np.array([1.0, 2.0]), [3.0, 4.0]])
def test_continue_hb_names_rf_max(bad):
    with pytest.raises(ValueError, match="^rf_max must be a single number"):
        hb.continue_hb(M, hb.solve(M, 100.0, 2.0, 4), 1, rf_max=bad)


def test_sweep_may_record_every_period():
    from slidercrank.pendulum import damped as dm
    MD = dm.with_damping_ratio(M, 0.05)
    s = dm.sweep(MD, 100.0, [0.5, 0.6], periods=3, record=3)
    assert len(s) == 2 and np.all(np.isfinite(s.select_dtypes("number").values))


# -- the exact forced response against single shooting (a second method) ---------------------------
def test_frequency_response_amplitudes_agree_with_shooting():
    from slidercrank.pendulum import response
    r = response.frequency_response(M, 100.0, rf_min=0.5, rf_max=2.0, max_steps=6)
    f = r.frame if hasattr(r, "frame") else r
    assert set(f.branch) == {"in-phase", "out-of-phase"}
    for i in (1, len(f) - 3):
        o = fp.shoot(M, 100.0, float(f.rf.iloc[i]))
        assert f.phi1.iloc[i] == pytest.approx(o.phi1, rel=1e-6)
        assert f.x1.iloc[i] == pytest.approx(o.x1, rel=1e-6)


@pytest.mark.parametrize("bad", [np.array([10.0, 20.0]), [50.0, 60.0]])
def test_two_parameter_locus_names_F0_min(bad):
    from slidercrank.pendulum import bifurcation as bf
    br = bf.symmetric_branches(M, 100.0, rf_max=4.0)[0]
    point = next(p for p, _ in bf.detect(M, br) if p.kind == "fold")
    with pytest.raises(ValueError, match="^F0_min must be a single number"):
        bf.two_parameter_locus(M, point, bad, 200.0)


def test_printed_backbone_x1_is_X1_B1():
    w = WL1 * np.array([0.9, 1.1])
    bb = M.printed_backbone(w)
    S = M.linear_modes().shapes
    np.testing.assert_allclose(bb.x1, S[0, 0] * bb.B1, rtol=1e-14)
    np.testing.assert_array_equal(bb.to_frame()["x1"], bb.x1)


def test_switch_branch_names_the_kind_it_got():
    from slidercrank.pendulum import bifurcation as bf
    br = bf.symmetric_branches(M, 100.0, rf_max=4.0)[0]
    fold = next(p for p, _ in bf.detect(M, br) if p.kind == "fold")
    with pytest.raises(ValueError, match="kind 'symmetry-breaking', got 'fold'"):
        bf.switch_branch(M, fold)
    with pytest.raises(ValueError, match="got 'str'"):
        bf.switch_branch(M, "point")


def test_branch_frame_holds_each_orbit():
    br = fp.continue_branch(M, fp.shoot(M, 100.0, 2.0), 1, rf_max=3.0, max_steps=3)
    f = br.to_frame()
    for col in ("rf", "phi1", "x1", "asymmetry", "max_multiplier", "residual"):
        np.testing.assert_array_equal(f[col], [getattr(o, col) for o in br.orbits])


def test_variant_branch_frame_columns():
    from slidercrank.pendulum import variants
    v = variants.variant_response(M, 100.0, np.array([0.1, 0.2]), "quartic")
    f = v.to_frame()
    assert "method" in f.columns and set(f["method"]) == {"quartic"}
    assert np.all(f["F0"] == 100.0)


def test_root_exactly_on_a_scan_point_is_found():
    M = paper_model()
    F0, method, n_scan = 100.0, "exact_average", 60
    grid = np.linspace(variants.B_MAX / n_scan, variants.B_MAX, n_scan)
    b = grid[7]
    w1 = M.linear_modes().frequencies[0]
    # the frequency of the branch at amplitude b, computed the way the scan computes it, so that
    # the scan value at grid[7] is exactly 0.0
    rf = float(variants.variant_response(M, F0, np.array([b]), method).rf[0])
    s = float(variants._w2(M, np.array(b), F0, method)[0])
    assert np.sqrt(s) / w1 - rf == 0.0
    roots = variants.variant_amplitudes(M, F0, rf, method, n_scan=n_scan)
    assert np.any(np.abs(roots - b) < 1e-9), roots
    # and only once (a bracket test with <= 0 would also return it from both neighbours)
    assert np.all(np.diff(roots) > 1e-9), roots
