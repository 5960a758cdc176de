"""Admissible values for ``tools/fuzz.py``: by parameter name (the Table 1 case, the paper's
engine, the thesis rod) and per function (``__overrides__``: a damped model, a real
symmetry-breaking point, a two-revolution curve, Floquet inputs, result instances built by their
solvers, a scorecard frame, an Agg figure, ...).  :func:`build` returns them as one dict; what
could not be built is listed under ``__unavailable__`` (the fuzz prints it with the skips it
causes)."""
from __future__ import annotations

import numpy as np


def build():
    """The admissible values (built once per process by ``fuzz.good_values``)."""
    return _build_good_values()


def _build_good_values():
    from slidercrank import cases
    unavailable = []          # admissible values whose construction failed (shown with a skip)
    g = dict(S=0.2, Z=1.5, r=2.0, L=12.0, n=1, eta=0.0, theta=np.linspace(0.0, 1.0, 5),
             omega=100.0, E=30e6, I=0.0208, M3=0.0022, M4=0.011, x=np.linspace(0.0, 12.0, 5),
             lam=1.0 / 6.0, revolutions=1, dtheta_deg=1.0, modes=1, rod=cases.THESIS_ROD,
             case=cases.TABLE1, engine=cases.PAPER_ENGINE, F0=10.0, rf=1.2, phi_max=0.3,
             S_values=np.array([0.2, 0.3]), Z_values=np.array([1.0, 1.5]), q=1.0, order=4)
    try:
        from slidercrank.rod.model import RodProblem
        g["problem"] = RodProblem(S=0.2, Z=1.5, r=2.0, L=12.0)
    except Exception as err:               # noqa: BLE001 - shown with the skips it causes
        unavailable.append(f"{type(err).__name__}: {str(err)[:120]}")
    try:
        from slidercrank.pendulum.ritz import paper_model
        g["model"] = paper_model()
        g.update(Mp=g["model"].Mp, Mc=g["model"].Mc, l=g["model"].l, k=g["model"].k)
    except Exception as err:               # noqa: BLE001 - shown with the skips it causes
        unavailable.append(f"{type(err).__name__}: {str(err)[:120]}")
    # pendulum world: the paper's engine at F0 = 10 lbf, rf = 1.2 (ra1: the Ritz root there)
    g.update(y0=np.array([1e-3, 0.0, 0.05, 0.0]), ra1=-2.27, target=0.1, phi1=np.array([0.1, 0.2]),
             x1=np.array([1e-3, 2e-3]), q1=0.01, q2=0.001, method="quartic",
             phi_guess=0.3, rf_guess=0.9)
    try:
        from slidercrank.pendulum.variants import variant_fold
        fold = variant_fold(g["model"], 10.0, "two_coordinate")
        g["phi_guess"], g["rf_guess"] = float(fold.phi1), float(fold.rf)
    except Exception as err:               # noqa: BLE001 - shown with the skips it causes
        unavailable.append(f"{type(err).__name__}: {str(err)[:120]}")
    try:
        from slidercrank.pendulum.orbits import forced_orbit
        g["orbit"] = forced_orbit(g["model"], 10.0, 1.2, -2.27)
    except Exception as err:               # noqa: BLE001 - shown with the skips it causes
        unavailable.append(f"{type(err).__name__}: {str(err)[:120]}")
    # rod world: the thesis rod with a slender section (k = L/120), Timoshenko s = 2 (1 + nu)/kappa
    g.update(elements=4, radius_of_gyration=0.1, shear=2.0 * 1.3 / (5.0 / 6.0), steps_per_rev=720,
             slenderness=100.0)
    try:
        from slidercrank.rod.modal import solve_mode
        g["solution"] = solve_mode(1, 0.2, 1.5, 2.0, 12.0)
    except Exception as err:               # noqa: BLE001 - shown with the skips it causes
        unavailable.append(f"{type(err).__name__}: {str(err)[:120]}")
    # rod world, continued: the coupled projection, S windows, the design chart, reactions
    g.update(rho=1.0 / 6.0, N=2, S_min=0.15, S_max=0.3, mass_per_length=0.0022 / 6.0,
             L_values=np.array([6.0, 7.0]), omega_min=800.0, omega_max=2000.0, K=1.0, Q=0.2,
             mass_ratio=5.0, sigma_allow=3e4, zeta1=0.05)
    try:
        from slidercrank.mechanism.kinematics import SliderCrank
        g["mech"] = SliderCrank(2.0, 12.0)
    except Exception as err:               # noqa: BLE001 - shown with the skips it causes
        unavailable.append(f"{type(err).__name__}: {str(err)[:120]}")
    # per-function admissible values where the shared one does not fit (a damped model, an
    # harmonic-balance orbit, a frequency grid)
    g["__overrides__"] = {}
    try:
        from slidercrank.pendulum import damped, harmonic_balance
        dm = damped.with_damping_ratio(g["model"], 0.05)
        hbo = harmonic_balance.solve(g["model"], 10.0, 1.2, harmonics=4)
        for name in ("damped_response", "basins", "modal_damping", "max_piston_damping"):
            g["__overrides__"][name] = {"model": dm}
        g["__overrides__"]["sweep"] = {"model": dm, "rf": np.array([1.0, 1.2]), "periods": 4,
                                       "record": 2}
        for name in ("locate_hb", "hill_multipliers"):
            g["__overrides__"][name] = {"orbit": hbo}
        g["__overrides__"]["continue_hb"] = {"start": hbo, "direction": 1, "max_steps": 3}
        g["__overrides__"]["jump_frequencies"] = {
            "frame": damped.sweep(dm, 10.0, np.array([1.0, 1.2]), periods=4, record=2)}
    except Exception as err:               # noqa: BLE001 - shown with the skips it causes
        unavailable.append(f"{type(err).__name__}: {str(err)[:120]}")
    try:
        from slidercrank.pendulum import fullperiod
        po = fullperiod.shoot(g["model"], 10.0, 1.2)
        g["periodic_orbit"] = po          # an instance for PeriodicOrbit's methods
        g["__overrides__"]["coefficients_of"] = {"orbit": po, "harmonics": 4}
        g["__overrides__"]["continue_branch"] = {"start": po, "direction": 1, "max_steps": 2}
        g["__overrides__"]["free_orbit"] = {"phi0": 0.3}
        g["__overrides__"]["backbone"] = {"phi0": np.array([0.2, 0.3])}
        g["__overrides__"]["detect"] = {"branch": fullperiod.continue_branch(g["model"], po, 1,
                                                                             max_steps=2)}
        # (no admissible guess for bifurcation.locate here: no fold near rf = 1.2 at 10 lbf, so
        # Newton rightly fails to converge; its validation is in tests/test_fuzz_fixes.py)
    except Exception as err:               # noqa: BLE001 - shown with the skips it causes
        unavailable.append(f"{type(err).__name__}: {str(err)[:120]}")
    try:
        from slidercrank.rod import steady_state
        g["steady_state"] = steady_state.periodic_response(0.2, 1.5, 2.0, 12.0, steps=90)
        g["speed_sweep"] = steady_state.speed_sweep(1.5, 2.0, 12.0, fractions=np.array([0.5, 0.8]),
                                                    steps=90)
    except Exception as err:               # noqa: BLE001 - shown with the skips it causes
        unavailable.append(f"{type(err).__name__}: {str(err)[:120]}")
    g["__overrides__"]["resolve"] = {"axial_force": "exact"}
    g["__overrides__"]["stress_speed_limit"] = {
        "d": dict(E=30e6, I=0.0208, M3=0.0022, M4=0.011, r=1.0, L=6.0), "Z": 0.5,
        "axial_force": "exact", "eta": 0.02, "omega_top": 1000.0, "samples": 4}
    # numerics: continuation of the line G(z, p) = z - p from the origin
    g.update(residual=_line_residual, z0=np.array([0.0]), p0=0.0, direction=1)
    for what, build in _EXTRA:
        try:
            build(g)
        except Exception as err:           # noqa: BLE001 - shown with the skips it causes
            unavailable.append(f"{what}: {type(err).__name__}: {str(err)[:120]}")
    g["__unavailable__"] = unavailable
    return g


def _bifurcation_bases(g):
    """A real symmetry-breaking point of the paper's engine at F0 = 500 lbf (located once per
    run): the base of the bifurcation locators, which need a true bifurcation to start from."""
    from slidercrank.pendulum import bifurcation
    pts = bifurcation.bifurcation_points(g["model"], 500.0).attrs["points"]
    sb = next(p for p in pts if p.kind == "symmetry-breaking")
    o = g["__overrides__"]
    o["locate"] = {"orbit": sb.orbit, "kind": sb.kind}
    # a symmetry-breaking pitchfork is a branch point of the full-period family too
    o["locate_branch_point"] = {"orbit": sb.orbit}
    o["switch_branch"] = {"point": sb, "max_steps": 2}
    o["two_parameter_locus"] = {"point": sb, "F0_min": 450.0, "F0_max": 550.0, "max_steps": 2}


def _basins_base(g):
    """The damped engine's stable orbit at F0 = 10 lbf, rf = 1.2 as the one attractor, on a
    3 x 3 grid of starts over 4 periods (the classification, not its resolution, is fuzzed)."""
    from slidercrank.pendulum import fullperiod
    dm = g["__overrides__"]["basins"]["model"]
    g["__overrides__"]["basins"].update(attractors=[fullperiod.shoot(dm, 10.0, 1.2)], n=3,
                                        periods=4)


def _curve_bases(g):
    """A response on two uniform revolutions (for the per-revolution envelopes, peaks and
    spectra), an RK4 step, and Floquet inputs: a Mathieu matrix (callable and sampled), a
    half-period fundamental matrix and a monodromy."""
    th = np.linspace(0.0, 4.0 * np.pi, 181)
    y = np.sin(3.0 * th) + 0.2 * np.cos(th)
    for name in ("revolution_envelope", "spectrum", "main_peaks"):
        g["__overrides__"][name] = {"theta": th, "y": y}
    g["__overrides__"]["check_rk4_step"] = {"h": 0.01, "lam": np.array([1j, -1j])}

    def mathieu(t):                        # the 2 x 2 entries; t may be a batch array
        return 0.0, 1.0, -(1.0 + 0.2 * np.cos(t)), 0.0

    ts = np.linspace(0.0, 2.0 * np.pi, 2 * 64 + 1)
    c, sn = np.cos(0.7), np.sin(0.7)
    M = np.array([[c, sn], [-sn, c]]) * 0.9
    g["__overrides__"].update(
        monodromy={"A": mathieu, "steps": 16},
        monodromy_rk4={"A": np.stack([np.reshape(mathieu(t), (2, 2)) for t in ts]),
                       "h": ts[2] - ts[0]},
        reversible_monodromy={"Phi_half": np.array([[c, sn], [-sn, c]])},
        multipliers={"M": M}, spectral_radius={"M": M},
        periodic_state={"M": M, "p": np.array([1.0, 0.0])})


def _result_instances(g):
    """Result objects built by their solvers: their constructors are fuzzed field by field
    from a real instance (:func:`cases_for`), their methods are bound to it."""
    from slidercrank.rod import beam, linear, mathieu, modal
    g["_beam_solution"] = beam.solve_beam(0.2, 1.5, 2.0, 12.0, intervals=4, dtheta_deg=5.0,
                                          revolutions=1)
    g["_linear_result"] = linear.linear_response(0.2, 1.5, 2.0, 12.0, modes=1, revolutions=1)
    g["_stability_chart"] = mathieu.stability_chart(np.array([0.2, 0.3]), np.array([1.0, 1.5]))
    g["_modal_periodic"] = modal.periodic_response(1, 0.2, 1.5, 2.0, 12.0)
    g["__overrides__"]["shape_frame"] = {"theta_deg": np.array([0.0, 90.0])}


def _reproduction_bases(g):
    """A published value, a row built from it, the cheapest topic's scorecard frame and a
    claim of the registry."""
    from slidercrank.reproduction import claims, published, scorecard
    from slidercrank.reproduction.rows import row_from_published
    entry = published.all_entries()[0]
    frame = scorecard.build(only=["neubauer_kinematics"])
    g["_published"] = entry
    g["_row"] = row_from_published(entry, entry.value, 1.0)
    g["_claim"] = next(c for c in claims.CLAIMS if c.topic == "neubauer_kinematics")
    o = g["__overrides__"]
    o["summary"] = {"frame": frame}
    o["verdict_of"] = {"rows": g["_claim"].rows(frame)}
    o["rows"] = {"card": frame}
    o["get"] = {"key": entry.key}
    o["row_from_published"] = {"entry": entry, "computed": entry.value, "tolerance": 1.0}


def _presentation_bases(g):
    """A figure with one axes (Agg backend), a small frame, glue keys and a throw-away folder
    for the files that ``save_csv`` and ``cached`` write."""
    import atexit
    import shutil
    import tempfile

    import matplotlib
    matplotlib.use("Agg")
    import pandas as pd
    from matplotlib.figure import Figure
    fig = Figure()
    ax = fig.add_subplot()
    ax.plot([1.0, 2.0, 3.0], [1.0, 10.0, 100.0])
    ax.set_yscale("log")
    folder = tempfile.mkdtemp(prefix="fuzz-")
    atexit.register(shutil.rmtree, folder, True)
    frame = pd.DataFrame({"theta_deg": [0.0, 90.0], "value": [1.0, -1.0]})
    o = g["__overrides__"]
    o["glue_number"] = {"name": "fuzz_number", "value": 1.5}
    o["glue_text"] = {"name": "fuzz_text", "text": "a text"}
    o["glue_figure"] = {"name": "fuzz_figure", "fig": fig}
    o["save_csv"] = {"frame": frame, "name": "fuzz", "folder": folder}
    o["cached"] = {"fn": _cached_function, "name": "fuzz", "folder": folder}
    for name in ("deg_axis", "tidy_log_axis"):
        o[name] = {"ax": ax}
    o["reference_line"] = {"ax": ax, "value": 2.0, "label": "reference"}
    o["render_png"] = {"fig": fig, "dpi": 50.0}
    o["table"] = {"frame": frame}
    o["badge"] = {"value": "reproduced"}


def _cached_function():
    return 1.0


_EXTRA = [("a symmetry-breaking point", _bifurcation_bases), ("basins' attractor", _basins_base),
          ("curves and Floquet inputs", _curve_bases), ("result instances", _result_instances),
          ("reproduction records", _reproduction_bases), ("figures and frames", _presentation_bases)]


def _line_residual(z, p):
    z = np.asarray(z, dtype=float)
    return z - p, np.eye(z.size), -np.ones(z.size)
