"""Regression tests for the bad-input holes ``tools/fuzz.py`` found in the parameter sets and the
pendulum model: arrays, bools, complex and non-finite values in the frozen data classes, and a
non-string label."""
import numpy as np
import pytest

from slidercrank import cases
from slidercrank.pendulum.model import AnsariKhanModel, paper_model


@pytest.mark.parametrize("kw, match", [
    (dict(E=np.ones((2, 2))), "E must be a single number"),
    (dict(I=np.array([0.02, 0.03])), "I must be a single number"),
    (dict(M3=np.ones(3)), "M3 must be a single number"),
    (dict(area=1.0 + 1.0j), "area must be real"),
    (dict(M4=True), "M4 must be a real number"),
])
def test_neubauer_rod_refuses_arrays(kw, match):
    with pytest.raises(ValueError, match=match):
        cases.NeubauerRod(**kw)


@pytest.mark.parametrize("kw, match", [
    (dict(E=np.ones((2, 2))), "E must be a single number"),
    (dict(L=np.array([6.0, 7.0])), "L must be a single number"),
    (dict(r=float("nan")), "r must be finite"),
])
def test_neubauer_rod_with_refuses_arrays(kw, match):
    with pytest.raises(ValueError, match=match):
        cases.THESIS_ROD.with_(**kw)


@pytest.mark.parametrize("kw, match", [
    (dict(S=np.ones((2, 2)), Z=1.5), "S must be a single number"),
    (dict(S=0.2, Z=np.array([1.0, 1.5])), "Z must be a single number"),
    (dict(S=0.2, Z=1.5, eta=np.zeros(2)), "eta must be a single number"),
    (dict(S=0.2, Z=1.5, eta=float("inf")), "eta must be finite"),
])
def test_neubauer_case_refuses_arrays(kw, match):
    with pytest.raises(ValueError, match=match):
        cases.NeubauerCase(**kw)


@pytest.mark.parametrize("kw, match", [
    (dict(rpm=np.ones((2, 2))), "rpm must be a single number"),
    (dict(stroke_in=np.array([8.0, 9.0])), "stroke_in must be a single number"),
    (dict(ke_lbf_per_ft=np.zeros(2)), "ke_lbf_per_ft must be a single number"),
    (dict(C_lbf_s_per_ft=1.0 + 0.0j), "C_lbf_s_per_ft must be real"),
])
def test_engine_refuses_arrays(kw, match):
    with pytest.raises(ValueError, match=match):
        cases.AnsariKhanEngine(**kw)


@pytest.mark.parametrize("label", [float("nan"), float("inf"), 1.0 + 1.0j, True, None])
def test_model_label_must_be_text(label):
    m = paper_model()
    with pytest.raises(ValueError, match="label must be a string"):
        AnsariKhanModel(Mp=m.Mp, Mc=m.Mc, l=m.l, k=m.k, label=label)


def test_valid_sets_unchanged():
    """The fields of the valid parameter sets are stored exactly as given."""
    rod = cases.NeubauerRod()
    assert (rod.E, rod.I, rod.M3, rod.M4, rod.r, rod.L, rod.area) == (30e6, 0.0208, 0.0022, 0.011,
                                                                      1.0, 6.0, 0.63)
    assert cases.TABLE1.S == 0.2 and cases.TABLE1.Z == 1.5 and cases.TABLE1.label == "Table 1"
    assert AnsariKhanModel(Mp=1.0, Mc=2.0, l=0.5, k=3.0, label="x").label == "x"


@pytest.mark.parametrize("options", [("a", "b"), {"a", "b"}, ["a", "b"]])
@pytest.mark.parametrize("value", [np.ones((2, 2)), np.array(["a", "b"]), [1, 2], "c"])
def test_choice_refuses_arrays_with_named_message(options, value):
    from slidercrank._validate import choice
    with pytest.raises(ValueError, match=r"method must be one of \['a', 'b'\]"):
        choice("method", value, options)


def test_choice_accepts_options():
    from slidercrank._validate import choice
    assert choice("method", "a", ("a", "b")) == "a"
    assert choice("method", "b", {"a", "b"}) == "b"



# -- scalar parameters: an array is a ValueError naming the parameter, not numpy's TypeError ----
SCALAR_PARAMS = [
    ("pendulum.flow.integrate_period", ("omega", "F0", "periods")),
    ("pendulum.flow.Budget", ("max_seconds",)),
    ("pendulum.orbits.shoot_free", ("phi_max",)),
    ("pendulum.orbits.forced_orbit", ("F0", "rf", "ra1")),
    ("pendulum.orbits.orbit_history", ("periods",)),
    ("pendulum.odd_balance.harmonic_balance_free", ("phi_max",)),
    ("pendulum.response.frequency_response", ("F0", "rf_min", "rf_max", "phi_cap")),
    ("pendulum.variants.variant_response", ("F0",)),
    ("pendulum.variants.variant_fold", ("F0",)),
    ("pendulum.variants.variant_amplitudes", ("F0", "rf")),
    ("pendulum.projection.linear_response", ("F0", "omega")),
    ("pendulum.projection.mode1_nonlinear_force", ("q1", "q2", "omega")),
    ("numerics.continuation.continuation", ("p0", "h0", "h_min", "h_max", "tol")),
    ("rod.fem.solve_fem", ("S", "Z", "r", "L", "radius_of_gyration")),
    ("rod.fem.tension", ("Z", "r", "L")),
    ("rod.fem_assembly.fem_matrices", ("L",)),
    ("rod.fem_assembly.natural_frequencies", ("S", "L", "radius_of_gyration")),
    ("rod.fem_assembly.check_gyration", ("radius_of_gyration", "L")),
    ("rod.fem_convergence.space_convergence", ("S", "Z", "r", "L")),
    ("rod.fem_convergence.time_convergence", ("S", "Z", "r", "L")),
    ("rod.fem_convergence.newmark_phase_error", ("S", "L", "radius_of_gyration")),
    ("rod.rotary.mass_factor", ("radius_of_gyration", "L")),
    ("rod.rotary.frequency_ratio", ("radius_of_gyration", "L", "shear")),
    ("rod.rotary.zone_edges", ("Z", "radius_of_gyration", "L", "S_min", "S_max")),
    ("rod.rotary.modal_sum", ("S", "Z", "r", "L", "radius_of_gyration", "dtheta_deg")),
    ("rod.timoshenko.mode_stiffness", ("S", "Z", "L", "radius_of_gyration", "shear")),
    ("rod.timoshenko.modal_sum", ("S", "Z", "r", "L", "radius_of_gyration", "shear")),
    ("rod.timoshenko.static_limit_S", ("Z", "L", "radius_of_gyration", "shear")),
]


@pytest.fixture(scope="module")
def good():
    """Admissible arguments by name: the ones ``tools/fuzz.py`` calls every function with."""
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
    import fuzz
    return fuzz.good_values()


def _call(qual, good, **override):
    import importlib
    import inspect
    mod, _, name = f"slidercrank.{qual}".rpartition(".")
    func = getattr(importlib.import_module(mod), name)
    kw = {p.name: good[p.name] for p in inspect.signature(func).parameters.values()
          if p.default is inspect.Parameter.empty}
    kw.update(override)
    return func(**kw)


@pytest.mark.parametrize("qual, param", [(q, p) for q, ps in SCALAR_PARAMS for p in ps])
@pytest.mark.parametrize("bad", [np.ones((2, 2)), np.array([0.5, 1.0])], ids=["2-D", "1-D"])
def test_scalar_parameter_refuses_array(good, qual, param, bad):
    with pytest.raises(ValueError, match=rf"^{param} must be a single number"):
        _call(qual, good, **{param: bad})


@pytest.mark.parametrize("gravity_sign, quartic_gravity, match", [
    (np.ones((2, 2)), True, "gravity_sign must be 1 or -1"),
    (1, np.ones((2, 2)), "quartic_gravity must be True or False"),
    ([1], True, "gravity_sign must be 1 or -1"),
])
def test_averaged_lagrangian_unhashable(gravity_sign, quartic_gravity, match):
    """Validated before the cache (which would raise ``TypeError: unhashable``)."""
    from slidercrank.pendulum.symbolic import averaged_lagrangian
    with pytest.raises(ValueError, match=match):
        averaged_lagrangian(gravity_sign, quartic_gravity)


def test_averaged_lagrangian_cached():
    from slidercrank.pendulum.symbolic import averaged_lagrangian
    assert averaged_lagrangian() is averaged_lagrangian(1, True)


@pytest.mark.parametrize("terms", [float("nan"), float("inf"), 1.0 + 1.0j, True, ("gravity", 3)])
def test_mode1_nonlinear_force_terms(good, terms):
    with pytest.raises(ValueError, match="terms must be a non-empty selection"):
        _call("pendulum.projection.mode1_nonlinear_force", good, terms=terms)


@pytest.mark.parametrize("method", ["forced_first_harmonic", "printed_forced_first_harmonic"])
@pytest.mark.parametrize("rf", [np.ones((2, 2)), np.full((1, 3), 1.2), np.ones((2, 1, 2))])
def test_first_harmonic_rf_vector(method, rf):
    with pytest.raises(ValueError, match="rf must be a scalar or a 1-D array"):
        getattr(paper_model(), method)(rf, 10.0)


@pytest.mark.parametrize("x, theta", [(np.linspace(0, 12, 5), np.ones((2, 2, 2))),
                                      (np.ones((3, 2)), np.zeros(3)),
                                      (np.zeros(4), np.zeros(3))])
def test_fem_tension_shapes(x, theta):
    from slidercrank.rod.fem import tension
    with pytest.raises(ValueError, match="x(,| and) theta must broadcast together"):
        tension(x, theta, 1.5, 2.0, 12.0)


# --- rod, numerics.rk4, pendulum harmonic balance / fullperiod, mechanism, scorecard --------------
ROD_DATA = (30e6, 0.0208, 0.0022, 0.011, 1.0, 6.0)

from slidercrank.mechanism import kinematics  # noqa: E402
from slidercrank.rod import axial, design, multibody_long, steady_state, zone_core  # noqa: E402


@pytest.mark.parametrize("kw, match", [
    (dict(c=float("nan")), "c must be finite"),
    (dict(c=np.ones(2)), "c must be a single number"),
    (dict(area=True), "area must be a real number"),
    (dict(area=-1.0), "area must be > 0"),
    (dict(area=1.0 + 1.0j), "area must be real"),
])
def test_speed_ranges_validates_section_without_stress_limit(kw, match):
    """c and area were read only when sigma_allow was given: a NaN went into the result."""
    from slidercrank.rod import design
    with pytest.raises(ValueError, match=match):
        design.speed_ranges(*ROD_DATA, omega_min=800.0, omega_max=2000.0, **kw)


@pytest.mark.parametrize("arg, match", [(0, "E must be a single number"),
                                        (2, "M3 must be a single number"),
                                        (4, "r must be a single number"),
                                        (5, "L must be a single number")])
def test_static_speed_refuses_arrays_by_name(arg, match):
    from slidercrank.rod import design
    data = list(ROD_DATA)
    data[arg] = np.ones((2, 2))
    with pytest.raises(ValueError, match=match):
        design.static_speed(*data)


@pytest.mark.parametrize("kw, match", [
    (dict(rtol=float("nan")), "rtol must be finite"),
    (dict(atol=np.ones((2, 2))), "atol must be a single number"),
    (dict(rtol=True), "rtol must be a real number"),
    (dict(atol="x"), "atol must be a real number"),
    (dict(atol=0.0), "atol must be > 0"),
])
def test_solve_mode_checks_tolerances_under_rk4(kw, match):
    """The default fixed-step method used to ignore rtol/atol unchecked."""
    from slidercrank.rod import modal
    with pytest.raises(ValueError, match=match):
        modal.solve_mode(1, 0.2, 1.5, 2.0, 12.0, revolutions=1, dtheta_deg=2.0, **kw)


def test_solve_mode_2d_batch_broadcasts_with_finite_fields():
    """A 2-D batch of S is a valid batch: q finite, spectral_radius NaN by design (not periodic)."""
    from slidercrank.rod import modal
    S = np.full((2, 2), 0.2)
    res = modal.solve_mode(1, S, 1.5, 2.0, 12.0, revolutions=1, dtheta_deg=2.0)
    one = modal.solve_mode(1, 0.2, 1.5, 2.0, 12.0, revolutions=1, dtheta_deg=2.0)
    assert res.q.shape == (2, 2, one.q.size) and np.all(np.isfinite(res.q))
    assert np.array_equal(res.q[1, 0], one.q) and np.isnan(one.spectral_radius)


@pytest.mark.parametrize("lam", [True, np.bool_(False), np.array([True, False])])
def test_max_stable_step_refuses_booleans(lam):
    from slidercrank.numerics import rk4
    with pytest.raises(ValueError, match="lam must be .*eigenvalues, got a boolean"):
        rk4.max_stable_step(lam)


def test_max_stable_step_takes_complex_eigenvalues():
    from slidercrank.numerics import rk4
    h = rk4.max_stable_step(np.array([-1.0 + 1.0j]))
    assert 0.0 < h < np.inf and rk4.step_ok(0.999 * h, np.array([-1.0 + 1.0j]))


@pytest.mark.parametrize("maxiter", [True, 0, 2.5])
def test_harmonic_balance_maxiter_validated(maxiter):
    from slidercrank.pendulum import harmonic_balance
    from slidercrank.pendulum.ritz import paper_model
    with pytest.raises(ValueError, match="maxiter must be an integer >= 1"):
        harmonic_balance.solve(paper_model(), 10.0, 1.2, harmonics=2, maxiter=maxiter)


@pytest.mark.parametrize("call, match", [
    (lambda: zone_core.spectral_radius(
        0.2, 1.5, r=np.ones((2, 2))), "r must be a single number"),
    (lambda: steady_state.periodic_response(
        0.2, 1.5, 2.0, np.ones(3)), "L must be a single number"),
    (lambda: axial.tension(
        np.linspace(0, 12, 3), np.linspace(0, 1, 3), 1.5, np.ones((2, 2)), 12.0),
     "r must be a single number"),
    (lambda: multibody_long.axial_frequency(
        1.5, np.ones(2), 12.0), "r must be a single number"),
    (lambda: kinematics.SliderCrank(
        np.ones((2, 2)), 12.0), "r must be a single number"),
    (lambda: design.speed_ranges(
        30e6, np.ones(2), 0.0022, 0.011, 1.0, 6.0), "I must be a single number"),
])
def test_scalar_rod_parameters_refuse_arrays_by_name(call, match):
    with pytest.raises(ValueError, match=match):
        call()


@pytest.mark.parametrize("F0, match", [(np.ones((2, 2)), "F0 must be a single number"),
                                       (1.0 + 1.0j, "F0 must be a real number"),
                                       (True, "F0 must be a real number")])
def test_fullperiod_linear_guess_refuses_arrays(F0, match):
    from slidercrank.pendulum import fullperiod
    from slidercrank.pendulum.ritz import paper_model
    with pytest.raises(ValueError, match=match):
        fullperiod.linear_guess(paper_model(), F0, 100.0)


@pytest.mark.parametrize("modes", [float("nan"), 1.0 + 1.0j, np.inf])
def test_safe_speed_ranges_modes_number_refused(modes):
    from slidercrank.rod import parameters
    with pytest.raises(ValueError, match="modes must be a non-empty tuple"):
        parameters.safe_speed_ranges(*ROD_DATA, modes=modes)


@pytest.mark.parametrize("only", [float("nan"), True, 1.0 + 1.0j])
def test_scorecard_only_number_refused(only):
    from slidercrank.reproduction import scorecard
    with pytest.raises(ValueError, match="only must be a list of topic names"):
        scorecard.build(only=only)


@pytest.mark.parametrize("method", ["piston_position", "piston_velocity", "piston_acceleration"])
@pytest.mark.parametrize("approx", [float("nan"), "yes", 1.0 + 1.0j])
def test_piston_approx_must_be_a_flag(method, approx):
    """A truthy non-boolean used to select the binomial approximation silently."""
    sc = kinematics.SliderCrank(2.0, 12.0)
    args = (np.linspace(0.0, 1.0, 3),) if method == "piston_position" else (np.linspace(0.0, 1.0, 3), 100.0)
    with pytest.raises(ValueError, match="approx must be True or False"):
        getattr(sc, method)(*args, approx=approx)


@pytest.mark.parametrize("kw, match", [(dict(eta="x"), "eta must be a real number"),
                                       (dict(eta=1.0 + 1.0j), "eta must be real"),
                                       (dict(refine=np.ones((2, 2))), "refine must be True or False")])
def test_zone_edges_chart_validates_eta_and_refine(kw, match):
    from slidercrank.rod import zones
    with pytest.raises(ValueError, match=match):
        zones.zone_edges_chart(np.array([1.0, 1.5]), 0.15, 0.3, **kw)


def test_family_chart_default_window_is_each_rods_own():
    """omega_min/omega_max omitted: each rod gets speed_ranges' default window."""
    ch = design.family_chart(np.array([6.0]), 1.0, 30e6, 0.0208, 0.0022 / 6.0, 0.011)
    one = design.speed_ranges(30e6, 0.0208, 0.0022, 0.011, 1.0, 6.0)
    assert ch.summary.omega_zones.iloc[0] == pytest.approx(one.omega_zones, rel=1e-12)


@pytest.mark.parametrize("call, match", [
    (lambda sc: sc.piston_velocity(np.linspace(0, 1, 5), np.ones(3)), "theta, omega must broadcast"),
    (lambda sc: sc.axial_acceleration(np.linspace(0, 12, 4), np.linspace(0, 1, 5), 100.0),
     "x, theta, omega must broadcast"),
    (lambda sc: __import__("slidercrank.mechanism.reactions", fromlist=["r"]).pin_reactions(
        sc, np.linspace(0, 1, 5), 100.0, np.ones(3), 0.011), "theta, omega, M3, M4, P must broadcast"),
    (lambda sc: __import__("slidercrank.mechanism.reactions", fromlist=["r"]).best_Q(
        sc, np.ones(2), 0.011), "M3 must be a single number"),
])
def test_mechanism_shape_mismatch_names_parameters(call, match):
    """numpy's "operands could not be broadcast" named no parameter."""
    with pytest.raises(ValueError, match=match):
        call(kinematics.SliderCrank(2.0, 12.0))


@pytest.mark.parametrize("call, match", [
    (lambda: axial.tension(np.linspace(0, 12, 4), np.linspace(0, 1, 5), 1.5, 2.0, 12.0),
     "x, theta must broadcast"),
    (lambda: __import__("slidercrank.rod.beam", fromlist=["b"]).axial_force(
        np.linspace(0, 12, 4), np.linspace(0, 1, 5), 1.5, 2.0, 12.0), "x, theta must broadcast"),
    (lambda: __import__("slidercrank.rod.modal", fromlist=["m"]).modal_stiffness(
        1, np.linspace(0, 1, 5), np.ones(3), 1.5), "n, theta, S, Z must broadcast"),
    (lambda: __import__("slidercrank.rod.shortening", fromlist=["s"]).piston_error(
        np.ones(3), np.linspace(0, 1, 5), 2.0, 12.0), "q, theta, r, L must broadcast"),
])
def test_rod_shape_mismatch_names_parameters(call, match):
    with pytest.raises(ValueError, match=match):
        call()


@pytest.mark.parametrize("kw, match", [(dict(phi_bound=float("nan")), "phi_bound must be finite"),
                                       (dict(phi_bound="x"), "phi_bound must be a real number"),
                                       (dict(stability=float("nan")), "stability must be True or False"),
                                       (dict(direction=np.ones((2, 2))), "direction must be"),
                                       (dict(direction=1.0 + 0.0j), "direction must be")])
def test_continue_hb_validates_bound_flag_direction(kw, match):
    """NaN phi_bound and a NaN stability flag ran unchecked; an array direction was numpy's error."""
    from slidercrank.pendulum import harmonic_balance as hb
    from slidercrank.pendulum.ritz import paper_model
    m = paper_model()
    args = dict(direction=1, max_steps=2)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        hb.continue_hb(m, hb.solve(m, 10.0, 1.2, harmonics=2), **args)


@pytest.mark.parametrize("kw, match", [(dict(tol=float("nan")), "tol must be finite"),
                                       (dict(label=float("nan")), "label must be a string"),
                                       (dict(h0=np.ones((2, 2))), "h0 must be a single number"),
                                       (dict(direction=np.ones((2, 2))), "direction must be"),
                                       (dict(direction=1.0 + 0.0j), "direction must be")])
def test_continue_branch_validates_tol_label_steps(kw, match):
    """NaN tol and a non-string label ran unchecked; array steps were numpy's TypeError."""
    from slidercrank.pendulum import fullperiod as fp
    from slidercrank.pendulum.ritz import paper_model
    m = paper_model()
    args = dict(direction=1, max_steps=2)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        fp.continue_branch(m, fp.shoot(m, 10.0, 1.2), **args)


@pytest.mark.parametrize("maxiter", [True, float("nan"), np.ones((2, 2))])
def test_free_orbit_maxiter_validated(maxiter):
    from slidercrank.pendulum import fullperiod as fp
    from slidercrank.pendulum.ritz import paper_model
    with pytest.raises(ValueError, match="maxiter must be an integer >= 1"):
        fp.free_orbit(paper_model(), 0.3, maxiter=maxiter)


@pytest.mark.parametrize("kw, match", [(dict(kind=np.ones((2, 2))), "kind must be one of"),
                                       (dict(kind="fold", symmetric=float("nan")),
                                        "symmetric must be True, False or None"),
                                       (dict(kind="fold", symmetric="yes"),
                                        "symmetric must be True, False or None")])
def test_locate_validates_kind_and_symmetric(kw, match):
    """A NaN symmetric flag read as True and ran Newton on NaN; an array kind was numpy's error."""
    from slidercrank.pendulum import bifurcation as bf, fullperiod as fp
    from slidercrank.pendulum.ritz import paper_model
    m = paper_model()
    with pytest.raises(ValueError, match=match):
        bf.locate(m, fp.shoot(m, 10.0, 1.2), **kw)


@pytest.mark.parametrize("parameter", [float("nan"), True, 1.0 + 1.0j])
def test_axial_resolve_parameter_name_must_be_text(parameter):
    with pytest.raises(ValueError, match="parameter must be a string"):
        axial.resolve("exact", parameter)


def test_steady_state_peaks_index_validated():
    res = steady_state.periodic_response(0.2, 1.5, 2.0, 12.0, steps=90)
    with pytest.raises(ValueError, match="index"):
        res.peaks(index=float("nan"))


# -- result classes validate every field (a real instance, one field replaced) -----------------
def _rod_results():
    from slidercrank.rod import beam, linear, mathieu, modal
    return {
        "modal": modal.periodic_response(1, 0.2, 1.5, 2.0, 12.0),
        "beam": beam.solve_beam(0.2, 1.5, 2.0, 12.0, intervals=4, dtheta_deg=5.0, revolutions=1),
        "linear": linear.linear_response(0.2, 1.5, 2.0, 12.0, modes=1, revolutions=1),
        "chart": mathieu.stability_chart(np.array([0.2, 0.3]), np.array([1.0, 1.5])),
    }


def _replace(res, **changes):
    import dataclasses
    kw = {f.name: getattr(res, f.name) for f in dataclasses.fields(res) if f.init}
    return type(res)(**{**kw, **changes})


@pytest.mark.parametrize("kind, change, match", [
    ("modal", dict(S=np.array(np.nan)), "S must be finite"),
    ("modal", dict(n=np.array(True)), "n must hold numbers"),
    ("modal", dict(static_limit_exceeded=np.array(0.0)), "static_limit_exceeded must be a boolean"),
    ("modal", dict(spectral_radius=np.array(np.inf)), "spectral_radius must be >= 0 and finite"),
    ("modal", dict(method="euler"), "method must be one of"),
    ("modal", dict(periodic=1), "periodic must be True or False"),
    ("modal", dict(dtheta_deg=float("inf")), "dtheta_deg must be finite"),
    ("modal", dict(q=np.zeros((2, 3))), r"q must have the shape batch \+ theta"),
    ("beam", dict(S=float("nan")), "S must be finite"),
    ("beam", dict(w=True), "w must hold numbers"),
    ("beam", dict(scheme=None), "scheme must be one of"),
    ("beam", dict(intervals=4.0), "intervals must be an integer"),
    ("beam", dict(w=np.zeros((3, 5))), r"w must have the shape \(theta.size, x.size\)"),
    ("linear", dict(Z=1.0 + 1.0j), "Z must be a real number"),
    ("linear", dict(centripetal=float("nan")), "centripetal must be True or False"),
    ("linear", dict(axial_force="tension"), "axial_force must be one of"),
    ("linear", dict(substeps=True), "substeps must be an integer"),
    ("chart", dict(eta=float("nan")), "eta must be finite"),
    ("chart", dict(trace=np.full((2, 2), np.inf)), "trace must be finite"),
    ("chart", dict(stable=np.zeros((2, 2))), "stable must be a boolean array"),
    ("chart", dict(method=None), "method must be a string"),
    ("chart", dict(spectral_radius=np.ones((3, 2))), r"spectral_radius must have the shape \(Z.size, S.size\)"),
])
def test_rod_results_validate_every_field(kind, change, match):
    res = _rod_results()[kind]
    with pytest.raises(ValueError, match=match):
        _replace(res, **change)


def test_rod_results_rebuild_from_their_fields():
    """The solvers' own results pass the new checks (the NaN "not computed" markers too)."""
    from slidercrank.rod import modal
    for res in _rod_results().values():
        again = _replace(res)
        assert type(again) is type(res)
    rest = modal.solve_mode(1, 0.2, 1.5, 2.0, 12.0)
    assert np.isnan(rest.spectral_radius) and _replace(rest).periodic is False


@pytest.mark.parametrize("kw, match", [
    (dict(where=float("nan")), "where must be a string"),
    (dict(remedy=None), "remedy must be a string"),
    (dict(parameter=1.0 + 1.0j), "parameter must be a string"),
    (dict(to_parameter="deg"), "to_parameter must be a callable"),
])
def test_check_rk4_step_message_parts(kw, match):
    from slidercrank.numerics.rk4 import check_rk4_step
    with pytest.raises(ValueError, match=match):
        check_rk4_step(0.01, np.array([1j, -1j]), **kw)


@pytest.mark.parametrize("theta_deg", [np.ones((2, 2)), np.zeros((1, 1, 3))])
def test_beam_shape_frame_angles_one_dimensional(theta_deg):
    from slidercrank.rod import beam
    sol = beam.solve_beam(0.2, 1.5, 2.0, 12.0, intervals=4, dtheta_deg=5.0, revolutions=1)
    with pytest.raises(ValueError, match="theta_deg must be one angle or a 1-D array"):
        sol.shape_frame(theta_deg)


# -- shapes that do not broadcast: a ValueError naming the parameters, not numpy's message --------
@pytest.mark.parametrize("call, match", [
    (lambda m, md: m.monodromy(np.array([0.2, 0.3]), np.array([1.0, 1.5, 2.0])),
     r"S, Z must broadcast together, got shapes S \(2,\), Z \(3,\)"),
    (lambda m, md: m.monodromy(np.array([0.2, 0.3]), 1.5, eta=np.array([0.0, 0.1, 0.2])),
     r"S, Z, eta must broadcast together.*eta \(3,\)"),
    (lambda m, md: m.mathieu_parameters(np.array([0.2, 0.3]), np.array([1.0, 1.5, 2.0])),
     "S, Z must broadcast together"),
    (lambda m, md: md.solve_mode(1, np.array([0.2, 0.3]), np.array([1.0, 1.5, 2.0]), 2.0, 12.0),
     r"n, S, Z, r, L, eta must broadcast together.*S \(2,\), Z \(3,\)"),
    (lambda m, md: md.periodic_response(1, 0.2, 1.5, np.array([1.0, 2.0]), np.array([6.0, 8.0, 12.0])),
     r"must broadcast together.*r \(2,\), L \(3,\)"),
    (lambda m, md: md.modal_forcing(np.array([1, 2, 3]), np.zeros(4), 2.0, 12.0),
     r"n, theta, r, L must broadcast together.*n \(3,\), theta \(4,\)"),
])
def test_rod_shapes_named(call, match):
    from slidercrank.rod import mathieu, modal
    with pytest.raises(ValueError, match=match):
        call(mathieu, modal)


# -- huge finite values (``tools/fuzz.py --extreme``): a ValueError, not an overflow -----------
def test_rk4_step_rule_far_outside_is_unstable_without_overflow():
    from slidercrank.numerics.rk4 import step_ok
    lam = np.array([1j, -1.0, -1.0 + 5j, 1e300j])
    assert step_ok(1e300, lam).tolist() == [False, False, False, False]
    assert step_ok(0.1, lam[:3]).tolist() == [True, True, True]
    # the region's edge: stable just inside 2.96 on its farthest ray, not at 3 (beyond _OUTSIDE nothing)
    from slidercrank.numerics.rk4 import MARGIN, amplification
    assert abs(amplification(4.0 * 1j)) > 1 and not step_ok(4.0 * MARGIN, np.array([1j]))[0]


@pytest.mark.parametrize("kw, match", [
    (dict(h=1e300), "dtheta_deg = .* is beyond the RK4 stability limit"),
    (dict(lam=np.array([1e300j])), "dtheta_deg = .* is beyond the RK4 stability limit"),
    (dict(h=1e300, parameter="step"), "step = .* is beyond the RK4 stability limit"),
])
def test_check_rk4_step_huge(kw, match):
    from slidercrank.numerics.rk4 import check_rk4_step
    args = dict(h=0.01, lam=np.array([1j, -1j]))
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        check_rk4_step(**args)


@pytest.mark.parametrize("kw, match", [
    (dict(eta=1e300), r"eta = 1e\+300 and S = 0.2 give eigenvalues beyond floating point"),
    (dict(S=1e300), "dtheta_deg = .* is beyond the RK4 stability limit"),
    (dict(Z=1e300), "dtheta_deg = .* is beyond the RK4 stability limit"),
])
def test_modal_rk4_huge_case(kw, match):
    from slidercrank.rod import modal
    args = dict(n=1, S=0.2, Z=1.5, r=2.0, L=12.0, eta=0.05)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        modal.solve_mode(**args)


@pytest.mark.parametrize("call, match", [
    (lambda: __import__("slidercrank.mechanism.kinematics", fromlist=["x"]).SliderCrank(2.0, 12.0)
     .piston_acceleration(0.3, 1e300), r"omega too large: the computation overflows"),
    (lambda: __import__("slidercrank.mechanism.kinematics", fromlist=["x"]).SliderCrank(2.0, 12.0)
     .axial_acceleration(6.0, 0.3, 1e300), r"omega too large"),
    (lambda: __import__("slidercrank.rod.mathieu", fromlist=["x"]).monodromy(1e300, 1.5),
     r"S, Z, eta too large"),
    (lambda: __import__("slidercrank.rod.mathieu", fromlist=["x"]).stability_chart([0.2], [1.5], eta=1e300),
     r"S_values, Z_values, eta too large"),
    (lambda: __import__("slidercrank.rod.beam", fromlist=["x"]).solve_beam(0.2, 1.5, 2.0, 1e300),
     r"S, Z, r, L too large"),
    (lambda: __import__("slidercrank.rod.linear", fromlist=["x"]).linear_response(0.2, 1.5, 2.0, 1e300),
     r"S, Z, r, L too large"),
])
def test_huge_inputs_named(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_rk4_limit_far_below_the_hint():
    """The step limit is bracketed from above: for eigenvalues ~1e300 it is ~1e-300, not 0."""
    from slidercrank.numerics.rk4 import max_stable_step, step_ok
    lam = np.array([1e300j])
    h = max_stable_step(lam, h_hint=0.01)
    assert 0 < h < 1e-299 and step_ok(h, lam)[0] and not step_ok(1.01 * h, lam)[0]


@pytest.mark.parametrize("kw, match", [
    (dict(S=1e300), r"S = 1e\+300, Z = 1.5 with 3 modes need .* RK4 substeps"),
    (dict(Z=1e300), r"S = 0.2, Z = 1e\+300 with 3 modes need"),
    (dict(revolutions=1e300), r"revolutions = 1e\+300, dtheta_deg = 0.25 need .* RK4 steps"),
])
def test_linear_step_count_bounded(kw, match):
    from slidercrank.rod import linear
    args = dict(S=0.2, Z=1.5, r=2.0, L=12.0)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        linear.linear_response(**args)
