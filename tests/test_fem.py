"""Hermite elements + Newmark (rod.fem): agreement with the sine-Galerkin solver on Table 1's
peaks for three axial-force models, observed orders in space (h^4) and time (h^2, and h^4 after
Richardson), the banded solve against a dense one, rotary inertia against the Rayleigh modal
sum and the Rayleigh frequencies, the zone shift, and bad input."""
import numpy as np
import pytest

from slidercrank.cases import TABLE1, THESIS_ROD
from slidercrank.rod import beam, fem, fem_assembly, rotary, stability

S, Z, R, L = TABLE1.S, TABLE1.Z, TABLE1.r, TABLE1.L
K_STUBBY = L / (3.0 * np.sqrt(12.0))           # L/depth = 3, rectangle: k = depth/sqrt(12)


def history_diffs(sols, stride):
    """Max-norm of the midspan difference of successive refinements on the coarsest grid."""
    H = np.array([s.midspan[::st] for s, st in zip(sols, stride)])
    return np.abs(np.diff(H, axis=0)).max(axis=1)


# -- agreement with the Galerkin solver ---------------------------------------------------------
@pytest.mark.parametrize("axial", ["thesis", "eq20", "exact"])
def test_agrees_with_galerkin_on_table1_peaks(axial):
    """32 elements, 2880 + 5760 steps per revolution (Richardson) against the Galerkin solution
    (24 sine modes, Gauss collocation at 0.125 deg): all four peaks within 1e-6 in, their
    angles within 0.01 deg."""
    fe = fem.solve_fem(S, Z, R, L, axial=axial, elements=32, steps_per_rev=2880, richardson=True)
    ga = beam.solve_beam(S, Z, R, L, equation=fem.GALERKIN_EQUATION[axial], dtheta_deg=0.125,
                         modes=24)
    pf, pg = fe.peaks(), ga.peaks()
    assert list(pf["kind"]) == list(pg["kind"]) == ["max", "min", "max", "min"]
    assert np.max(np.abs(pf["value"].values - pg["w"].values)) < 1e-6
    assert np.max(np.abs(pf["theta_deg"].values - pg["theta_deg"].values)) < 0.01


def test_disagrees_with_the_wrong_model():
    """The agreement is not automatic: the eq20 elements differ from Galerkin (22) by far more."""
    fe = fem.solve_fem(S, Z, R, L, axial="eq20", elements=16, steps_per_rev=1440, richardson=True)
    ga = beam.solve_beam(S, Z, R, L, equation="22", dtheta_deg=0.25)
    assert np.max(np.abs(fe.peaks()["value"].values - ga.peaks()["w"].values)) > 1e-3


# -- orders of convergence ----------------------------------------------------------------------
def test_space_order_four():
    sols = [fem.solve_fem(S, Z, R, L, elements=E, steps_per_rev=360) for E in (4, 8, 16, 32)]
    d = history_diffs(sols, [1, 1, 1, 1])
    order = np.log2(d[:-1] / d[1:])
    assert np.all((order > 3.7) & (order < 4.3)), order


def test_time_order_two_and_richardson_gain():
    Ns = (360, 720, 1440, 2880)
    sols = [fem.solve_fem(S, Z, R, L, elements=8, steps_per_rev=N) for N in Ns]
    d = history_diffs(sols, [N // Ns[0] for N in Ns])
    order = np.log2(d[:-1] / d[1:])
    assert np.all((order > 1.85) & (order < 2.15)), order
    rich = [fem.solve_fem(S, Z, R, L, elements=8, steps_per_rev=N, richardson=True) for N in Ns[2:]]
    dr = history_diffs(rich, [1, 2])
    assert dr[0] < 0.05 * d[-1]


def test_banded_solve_equals_dense_solve():
    for axial in fem.AXIAL_MODELS:
        a = fem.solve_fem(S, Z, R, L, axial=axial, elements=6, steps_per_rev=90)
        b = fem.solve_fem(S, Z, R, L, axial=axial, elements=6, steps_per_rev=90, dense=True)
        assert np.max(np.abs(a.w - b.w)) < 1e-12


# -- the model layer ----------------------------------------------------------------------------
def test_tension_models():
    x = np.linspace(0.0, L, 7)[None, :]
    th = np.linspace(0.0, 2 * np.pi, 9)[:, None]
    thesis = fem.tension(x, th, Z, R, L, "thesis")
    eq20 = fem.tension(x, th, Z, R, L, "eq20")
    pin = fem.tension(x, th, Z, R, L, "pin")
    exact = fem.tension(x, th, Z, R, L, "exact")
    assert np.allclose(thesis, Z * np.cos(th) * np.ones_like(x))
    assert np.allclose(eq20[:, 0], Z * np.cos(th[:, 0]))
    assert np.allclose(pin, pin[:, :1])                     # constant along the rod
    assert np.allclose(pin[:, 0], exact[:, 0])              # the same pin force at A
    assert np.allclose(exact - pin, eq20 - thesis)          # the same axial inertia
    assert np.max(np.abs(pin - thesis)) > 0.05 * Z          # and a different end force


def test_peaks_and_frame_schema():
    sol = fem.solve_fem(S, Z, R, L, elements=4, steps_per_rev=180)
    p = sol.peaks()
    assert list(p.columns) == ["revolution", "kind", "theta_deg", "value"]
    assert list(sol.to_frame().columns) == ["theta_deg", "midspan"]
    assert sol.integrator == "newmark-average-acceleration" and sol.steps_per_rev == 180


# -- rotary inertia -----------------------------------------------------------------------------
def test_fe_frequencies_are_the_rayleigh_frequencies():
    for k in (0.0, 1.0, K_STUBBY):
        f = fem_assembly.natural_frequencies(S, L, elements=16, radius_of_gyration=k, count=3)
        n = np.arange(1, 4)
        exact = n**2 * np.pi**2 * np.sqrt(S) / np.sqrt(1 + (n * np.pi * k / L) ** 2)
        assert np.max(np.abs(f / exact - 1)) < 1e-4
        assert abs(f[0] / exact[0] - 1) < 2e-6


def test_rotary_fe_agrees_with_rayleigh_modal_sum():
    """The stubby rod (L/depth = 3) under (22): elements with rotary mass against five odd
    Rayleigh modes (RK4 at 0.125 deg) to 1e-6 in; without rotary inertia they differ by 1e-2."""
    fe = fem.solve_fem(S, Z, R, L, elements=32, steps_per_rev=2880, richardson=True,
                       radius_of_gyration=K_STUBBY)
    ms = rotary.modal_sum(S, Z, R, L, K_STUBBY, modes=(1, 3, 5, 7, 9), dtheta_deg=0.125)
    assert np.max(np.abs(fe.peaks()["value"].values - ms.peaks()["value"].values)) < 1e-6
    ms0 = rotary.modal_sum(S, Z, R, L, 0.0, modes=(1, 3, 5, 7, 9), dtheta_deg=0.125)
    assert np.max(np.abs(fe.peaks()["value"].values - ms0.peaks()["value"].values)) > 1e-2


def test_zone_edges_move_to_larger_S_and_agree_with_hill():
    k_tab = np.sqrt(THESIS_ROD.I / THESIS_ROD.area)
    for k in (k_tab, K_STUBBY):
        z = rotary.zone_edges(Z, k, L, S_min=0.1, S_max=0.3, grid=301)
        assert len(z) >= 6
        assert np.all(z["shift"] > 0)
        assert np.max(np.abs(z["S_rayleigh"] - z["S_rayleigh_hill"])) < 1e-6
        # at each Rayleigh edge the Rayleigh mode equation has |trace| = 2
        mu = rotary.mass_factor(1, k, L)
        T = np.trace(stability.monodromy(z["S_rayleigh"].values / mu, Z / mu, 1), axis1=-2, axis2=-1)
        assert np.max(np.abs(np.abs(T) - 2.0)) < 1e-5
    zero = rotary.zone_edges(Z, 0.0, L, S_min=0.1, S_max=0.3, grid=301)
    assert np.max(np.abs(zero["shift"])) < 1e-10


def test_frequency_ratio_timoshenko_limits():
    k = K_STUBBY
    b2 = (np.pi * k / L) ** 2
    assert rotary.frequency_ratio(1, k, L) == pytest.approx(1 / np.sqrt(1 + b2), rel=1e-14)
    assert rotary.frequency_ratio(1, k, L, shear=1e-9) == pytest.approx(1 / np.sqrt(1 + b2), rel=1e-6)
    small = 1e-3
    assert rotary.frequency_ratio(1, small, L, shear=3.0) == pytest.approx(
        1 - 0.5 * (np.pi * small / L) ** 2 * 4.0, rel=1e-9)
    assert rotary.frequency_ratio(1, k, L, shear=3.1) < rotary.frequency_ratio(1, k, L)


# -- bad input ------------------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, match", [
    (dict(elements=1), "elements must be an integer >= 2"),
    (dict(elements=5), "elements must be even"),
    (dict(elements=4.0), "elements must be an integer"),
    (dict(steps_per_rev=0), "steps_per_rev must be an integer >= 8"),
    (dict(steps_per_rev=-720), "steps_per_rev must be an integer >= 8"),
    (dict(axial="K cos"), "axial must be one of"),
    (dict(radius_of_gyration=-0.1), "radius_of_gyration must be >= 0"),
    (dict(radius_of_gyration=6.0), r"radius_of_gyration must be < L/2"),
    (dict(radius_of_gyration=True), "radius_of_gyration must be a real number"),
    (dict(r=12.0), "r must be < L"),
    (dict(L=1.0), "r must be < L"),
    (dict(S=np.nan), "S must be finite"),
    (dict(Z=0.1, axial="exact"), r"Z must be >= r/L"),
    (dict(revolutions=0), "revolutions must be an integer >= 1"),
    (dict(richardson="yes"), "richardson must be True or False"),
])
def test_solve_fem_bad_input(kwargs, match):
    args = dict(S=S, Z=Z, r=R, L=L, elements=4, steps_per_rev=72)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        fem.solve_fem(**args)


@pytest.mark.parametrize("args, match", [
    ((1.0, 0.0, Z, R, L, "eq22"), "axial must be one of"),
    ((1.0, 0.0, Z, R, L, None), "axial must be one of"),
    ((13.0, 0.0, Z, R, L, "eq20"), "x must lie on the rod"),
    ((1.0, np.nan, Z, R, L, "pin"), "theta must be finite"),
    ((1.0, 0.0, Z, 12.0, L, "thesis"), "r must be < L"),
    ((1.0, 0.0, 0.1, R, L, "pin"), r"Z must be >= r/L"),
])
def test_tension_bad_input(args, match):
    with pytest.raises(ValueError, match=match):
        fem.tension(*args)


@pytest.mark.parametrize("args, match", [
    ((1, L), "elements must be an integer >= 2"),
    ((2.5, L), "elements must be an integer"),
    ((4, 0.0), "L must be > 0"),
])
def test_fem_matrices_bad_input(args, match):
    with pytest.raises(ValueError, match=match):
        fem_assembly.fem_matrices(*args)


@pytest.mark.parametrize("kwargs, match", [
    (dict(count=20), "count must be <= 2 elements"),
    (dict(S=-1.0), "S must be > 0"),
    (dict(radius_of_gyration=7.0), "radius_of_gyration must be < L/2"),
    (dict(elements=1), "elements must be an integer >= 2"),
])
def test_natural_frequencies_bad_input(kwargs, match):
    args = dict(S=S, L=L, elements=4)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        fem_assembly.natural_frequencies(**args)


@pytest.mark.parametrize("args, match", [
    ((-1.0, L), "radius_of_gyration must be >= 0"),
    ((True, L), "radius_of_gyration must be a real number"),
    ((6.0, L), "radius_of_gyration must be < L/2"),
    ((1.0, -L), "L must be > 0"),
])
def test_check_gyration_bad_input(args, match):
    with pytest.raises(ValueError, match=match):
        fem_assembly.check_gyration(*args)


@pytest.mark.parametrize("args, match", [
    ((0, 1.0, L), "n must be an integer >= 1"),
    ((1, -1.0, L), "radius_of_gyration must be >= 0"),
    ((1, 1.0, -L), "L must be > 0"),
])
def test_mass_factor_bad_input(args, match):
    with pytest.raises(ValueError, match=match):
        rotary.mass_factor(*args)


@pytest.mark.parametrize("args, kwargs, match", [
    ((1, 1.0, L), dict(shear=0.0), "shear must be > 0"),
    ((0, 1.0, L), {}, "n must be an integer >= 1"),
    ((1, np.nan, L), {}, "radius_of_gyration must be finite"),
])
def test_frequency_ratio_bad_input(args, kwargs, match):
    with pytest.raises(ValueError, match=match):
        rotary.frequency_ratio(*args, **kwargs)


@pytest.mark.parametrize("kwargs, match", [
    (dict(Z=0.0), "Z must be > 0"),
    (dict(S_max=0.05), "S_max must be > S_min"),
    (dict(grid=5), "grid must be an integer >= 10"),
    (dict(radius_of_gyration=-1.0), "radius_of_gyration must be >= 0"),
])
def test_zone_edges_bad_input(kwargs, match):
    args = dict(Z=Z, radius_of_gyration=1.0, L=L, S_min=0.1, S_max=0.3, grid=50)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        rotary.zone_edges(**args)


@pytest.mark.parametrize("kwargs, match", [
    (dict(modes=(1, 2)), "modes must be a non-empty list of odd integers"),
    (dict(radius_of_gyration=-1.0), "radius_of_gyration must be >= 0"),
    (dict(r=12.0), "r must be < L"),
    (dict(S=0.0), "S must be > 0"),
])
def test_modal_sum_bad_input(kwargs, match):
    args = dict(S=S, Z=Z, r=R, L=L, radius_of_gyration=1.0)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        rotary.modal_sum(**args)


# -- convergence tables -------------------------------------------------------------------------
from slidercrank.rod import fem_convergence  # noqa: E402


def test_space_convergence_table_order_four():
    t = fem_convergence.space_convergence(S, Z, R, L, "eq20", elements=(4, 8, 16, 32),
                                          steps_per_rev=180)
    assert list(t["elements"]) == [4, 8, 16, 32]
    o = t["order_history"].dropna().values
    assert o.size == 2 and np.all((o > 3.7) & (o < 4.3)), o


def test_time_convergence_table_order_two():
    t = fem_convergence.time_convergence(S, Z, R, L, "thesis", elements=4, steps=(180, 360, 720, 1440))
    o = t["order_history"].dropna().values
    assert np.all((o > 1.8) & (o < 2.2)), o
    assert np.isnan(t["richardson_change"].iloc[1]) and t["richardson_change"].iloc[-1] > 0


def test_phase_lag_is_the_trapezoidal_dispersion():
    """Mode 1: the lag over two revolutions is 4 pi (Omega - (2/h) arctan(Omega h/2)), which
    for small Omega h is 4 pi Omega^3 h^2/12; it falls 4x per doubling."""
    a = fem_convergence.newmark_phase_error(S, L, 720, elements=8, modes=[1])
    b = fem_convergence.newmark_phase_error(S, L, 1440, elements=8, modes=[1])
    Om, h = a["Omega"].iloc[0], 2 * np.pi / 720
    assert a["phase_lag"].iloc[0] == pytest.approx(4 * np.pi * Om**3 * h**2 / 12, rel=1e-3)
    assert a["phase_lag"].iloc[0] / b["phase_lag"].iloc[0] == pytest.approx(4.0, rel=1e-3)


@pytest.mark.parametrize("kwargs, match", [
    (dict(elements=(4, 8)), "elements must be a sequence of at least 3"),
    (dict(elements=(4, 8, 12)), "elements must double"),
    (dict(elements=(1, 2, 4)), "elements must be an integer >= 2"),
    (dict(elements="4816"), "elements must be a sequence"),
])
def test_space_convergence_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        fem_convergence.space_convergence(S, Z, R, L, **kwargs)


@pytest.mark.parametrize("kwargs, match", [
    (dict(steps=(180, 360)), "steps must be a sequence of at least 3"),
    (dict(steps=(180, 360, 540)), "steps must double"),
    (dict(steps=(0, 0, 0)), "steps must be an integer >= 8"),
])
def test_time_convergence_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        fem_convergence.time_convergence(S, Z, R, L, **kwargs)


@pytest.mark.parametrize("kwargs, match", [
    (dict(steps_per_rev=0), "steps_per_rev must be an integer >= 8"),
    (dict(modes=[0]), r"modes must be integers in \[1, 2 elements\]"),
    (dict(modes=[1.5]), r"modes must be integers"),
    (dict(elements=1), "elements must be an integer >= 2"),
])
def test_newmark_phase_error_bad_input(kwargs, match):
    args = dict(S=S, L=L, steps_per_rev=720, elements=4)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        fem_convergence.newmark_phase_error(**args)


def test_frequency_ratio_matches_the_synthesis_formula():
    """The related-work computation of the book has its own Timoshenko ratio: the two agree."""
    from slidercrank.reproduction import thesis_analysis as ta
    for slender in (19.05 * np.sqrt(12.0), 3.0 * np.sqrt(12.0)):
        k = L / slender
        assert rotary.frequency_ratio(1, k, L, shear=2 * 1.3 / (5 / 6)) == pytest.approx(
            float(ta.timoshenko_frequency_ratio(1, slender)), rel=1e-12)
        assert rotary.frequency_ratio(1, k, L) == pytest.approx(
            float(ta.timoshenko_frequency_ratio(1, slender, shear=False)), rel=1e-12)


# -- Timoshenko modes ---------------------------------------------------------------------------
from slidercrank.rod import timoshenko  # noqa: E402


def test_timoshenko_mode_frequency_is_the_frequency_ratio():
    """The 2 x 2 stiffness of a sine mode without axial load (cos(theta) = 0) has the lower
    frequency of rotary.frequency_ratio's quadratic: two derivations of one number."""
    for n in (1, 3):
        K = timoshenko.mode_stiffness(S, Z, L, K_STUBBY, 3.12, n=n, theta=np.pi / 2)
        om = np.sqrt(np.linalg.eigvalsh(K)[0]) / (n**2 * np.pi**2 * np.sqrt(S))
        assert om == pytest.approx(rotary.frequency_ratio(n, K_STUBBY, L, shear=3.12), rel=1e-10)


def test_timoshenko_static_limit():
    s_lim = timoshenko.static_limit_S(Z, L, K_STUBBY, 3.12)
    lo = np.linalg.eigvalsh(timoshenko.mode_stiffness(0.999 * s_lim, Z, L, K_STUBBY, 3.12, theta=np.pi))
    hi = np.linalg.eigvalsh(timoshenko.mode_stiffness(1.001 * s_lim, Z, L, K_STUBBY, 3.12, theta=np.pi))
    assert lo[0] < 0 < hi[0]
    assert timoshenko.static_limit_S(Z, L, 1e-6, 3.12) == pytest.approx(Z / np.pi**2, rel=1e-9)
    assert s_lim > 1.2 * Z / np.pi**2


def test_timoshenko_response_tends_to_rayleigh_linearly_in_shear():
    ray = rotary.modal_sum(S, Z, R, L, K_STUBBY, modes=(1, 3), dtheta_deg=0.25).peaks()["value"].values
    d = [np.max(np.abs(timoshenko.modal_sum(S, Z, R, L, K_STUBBY, s, modes=(1, 3),
                                            steps_per_rev=1440).peaks()["value"].values - ray))
         for s in (0.02, 0.01)]
    assert d[0] / d[1] == pytest.approx(2.0, rel=0.1), d


@pytest.mark.parametrize("kwargs, match", [
    (dict(shear=0.0), "shear must be > 0"),
    (dict(radius_of_gyration=0.0), "radius_of_gyration must be > 0 for a Timoshenko rod"),
    (dict(n=0), "n must be an integer >= 1"),
    (dict(theta=np.nan), "theta must be finite"),
])
def test_mode_stiffness_bad_input(kwargs, match):
    args = dict(S=S, Z=Z, L=L, radius_of_gyration=1.0, shear=3.0)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        timoshenko.mode_stiffness(**args)


@pytest.mark.parametrize("kwargs, match", [
    (dict(shear=-1.0), "shear must be > 0"),
    (dict(modes=(2,)), "modes must be a non-empty list of odd integers"),
    (dict(steps_per_rev=10), "steps_per_rev must be an integer >= 36"),
    (dict(r=12.0), "r must be < L"),
])
def test_timoshenko_modal_sum_bad_input(kwargs, match):
    args = dict(S=S, Z=Z, r=R, L=L, radius_of_gyration=1.0, shear=3.0)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        timoshenko.modal_sum(**args)


@pytest.mark.parametrize("kwargs, match", [
    (dict(Z=0.0), "Z must be > 0"),
    (dict(shear=np.inf), "shear must be finite"),
    (dict(radius_of_gyration=7.0), "radius_of_gyration must be < L/2"),
    (dict(n=1.5), "n must be an integer"),
])
def test_static_limit_S_bad_input(kwargs, match):
    args = dict(Z=Z, L=L, radius_of_gyration=1.0, shear=3.0)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        timoshenko.static_limit_S(**args)


# -- the model entry: one RodProblem, the same solution -------------------------------------------
def test_solve_problem_is_solve_fem():
    from slidercrank.rod.model import RodProblem
    p = RodProblem(S=0.2, Z=1.5, r=2.0, L=12.0)
    a = fem.solve(p, "exact", elements=8, steps_per_rev=180, revolutions=1)
    b = fem.solve_fem(0.2, 1.5, 2.0, 12.0, "exact", elements=8, steps_per_rev=180, revolutions=1)
    assert np.array_equal(a.w, b.w) and a.axial == b.axial == "exact"
    # a different problem gives a different answer (the problem's fields are used)
    c = fem.solve(p.with_(S=0.3), "exact", elements=8, steps_per_rev=180, revolutions=1)
    assert np.max(np.abs(c.w - a.w)) > 1e-3 * np.max(np.abs(a.w))


@pytest.mark.parametrize("problem, kwargs, match", [
    ((0.2, 1.5, 2.0, 12.0), {}, "problem must be a RodProblem"),
    ("eta", {}, "problem.eta must be 0"),
    ("ok", {"steps": 10}, "options must be options of solve_fem"),
    ("Z0", {}, "Z must be"),
    (None, {}, "problem must be a RodProblem"),
    ("ok", {"axial": "nope"}, "axial must be one of"),
    ("ok", {"axial": 3.0}, "axial must be"),
])
def test_solve_problem_bad_input(problem, kwargs, match):
    from slidercrank.rod.model import RodProblem
    cases = {"eta": RodProblem(0.2, 1.5, 2.0, 12.0, eta=0.1), "ok": RodProblem(0.2, 1.5, 2.0, 12.0),
             "Z0": RodProblem(0.2, 0.0, 2.0, 12.0)}
    with pytest.raises(ValueError, match=match):
        fem.solve(cases.get(problem, problem) if isinstance(problem, str) else problem, **kwargs)


@pytest.mark.filterwarnings("error::RuntimeWarning")
def test_unstable_case_is_refused_with_the_reason():
    # S far below the static limit Z / pi^2: the Newmark solution grows without bound; the user
    # gets the ValueError naming the limit, not numpy's overflow warning
    with pytest.raises(ValueError, match="^the Newmark solution is not finite: the case is unstable"):
        fem.solve_fem(0.0005, 1.0, 2.0, L, elements=4, steps_per_rev=90, revolutions=30)


def test_timoshenko_stage_coefficients_at_once_match_the_per_angle_loop():
    """``timoshenko.modal_sum`` forms K and F at the three RK4 stage angles of every step in one
    array call; the per-angle loop it replaced (reference below) gives the same response to
    rounding (scalar and array powers may differ in the last bit of F)."""
    from slidercrank.rod import modal, timoshenko as tim

    S_, Z_, r_, L_, k_, sh = 0.2, 1.5, 2.0, 12.0, 1.2, 3.1
    new = tim.modal_sum(S_, Z_, r_, L_, k_, sh, modes=(1, 3), steps_per_rev=360)
    n = np.array([1, 3])
    Kmax = tim._K(S_, Z_, L_, k_, sh, n[:, None], np.array([1.0]))[:, 0]
    sub = max(1, int(np.ceil(float(np.sqrt(np.max(np.linalg.eigvalsh(Kmax)))) * (2 * np.pi / 360) / 2.0)))
    h = 2 * np.pi / (360 * sub)
    thetas = h * np.arange(360 * sub * 2 + 1)

    def acc(th, y):
        K = tim._K(S_, Z_, L_, k_, sh, n[:, None], np.cos(np.atleast_1d(th)))[:, 0]
        a = -np.einsum("mij,mj->mi", K, y[:, :2])
        a[:, 0] += modal.modal_forcing(n, th, r_, L_)
        return np.concatenate([y[:, 2:], a], axis=1)
    y, out = np.zeros((2, 4)), [np.zeros(2)]
    for s in range(thetas.size - 1):
        t = thetas[s]
        k1 = acc(t, y)
        k2 = acc(t + 0.5 * h, y + 0.5 * h * k1)
        k3 = acc(t + 0.5 * h, y + 0.5 * h * k2)
        k4 = acc(t + h, y + h * k3)
        y = y + (h / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4)
        if (s + 1) % sub == 0:
            out.append(y[:, 0])
    ref = np.array(out) @ np.sin(n * np.pi / 2)
    np.testing.assert_array_equal(new.theta, thetas[::sub])
    np.testing.assert_allclose(new.midspan, ref, rtol=0, atol=1e-13 * np.abs(ref).max())
