"""Feed wrong values to every public callable and sort the outcomes.

Usage: python tools/fuzz.py [--json OUT] [--timeout SECONDS] [--extreme] [module-prefix]

For each public callable of the package (the same list as ``tools/bad_input_coverage.py``:
functions, constructors of data classes that validate their fields, and methods, bound to an
instance of their class found among the admissible values) whose required parameters all have a
known admissible value, each parameter in turn is replaced by wrong values: NaN, infinity, a
string, a complex number, a boolean, a 2-D array where a number is expected, ``None`` for a
required parameter, and (``shape``) its own admissible value resized to 7 entries when another
argument is an array that cannot broadcast with it.

Admissible values (:func:`good_values`, built once per process) are looked up by parameter name,
then per function (``__overrides__``: a damped model, a real symmetry-breaking point located by
``bifurcation.bifurcation_points`` for the bifurcation locators, a two-revolution curve, Floquet
inputs, a scorecard frame, an Agg figure, ...).  A result class's constructor is fuzzed field by
field from an instance its solver built.  Not tried: a wrong value equal to the parameter's default
(``p_max = inf``, NaN for "not recorded"), a boolean for a flag, a string for free text
(``FREE_TEXT``, ``FREE_TEXT_IN``), NaN where it means "not computed" (``NAN_OK``), complex where
eigenvalues are expected (``COMPLEX_OK``).  Every call runs under a wall-clock limit, its standard
output discarded.  Outcomes:

* ``ValueError`` (the documented error) or ``TypeError`` (a wrong type): good;
* ``other``: any other exception (the message names no parameter, or a crash deep inside);
* ``hang``: still running at the limit;
* ``skipped``: not called; the reason is printed (the parameters with no admissible value and
  any admissible value whose construction failed, or ``SKIP``'s reason);
* ``nonfinite``: returned a result holding NaN or infinity;
* ``accepted``: returned a finite result for a wrong value (for NaN, a string, complex: always
  wrong; for a boolean only where the parameter is not itself a flag);
* ``broadcast``: a 2-D array or a 7-entry array accepted and a finite result returned: the
  vectorised functions broadcast over parameters on purpose, so this counts as good.

``--extreme`` adds a huge finite value (1e300) for every parameter, to find overflows (``finite``:
a finite result, good).  The summary line counts cases by outcome; exit status 1 if any case is
not good.
``tests/test_fuzz.py`` is stricter: only a ValueError naming the parameter is good there.
"""
from __future__ import annotations

import contextlib
import importlib
import io
import inspect
import json
import math
import signal
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bad_input_coverage  # noqa: E402


class _Timeout(Exception):
    pass


def _alarm(signum, frame):
    raise _Timeout()


_GOOD = None


def good_values():
    """Admissible values by parameter name (the Table 1 case and the paper's engine); built
    once and shared by every :func:`run` of the process."""
    global _GOOD
    if _GOOD is None:
        _GOOD = _build_good_values()
    return _GOOD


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


#: With ``--extreme`` (not in the tests): a finite but huge value, for overflow (a finite result
#: counts as good, ``finite``; a non-finite one, an overflow error or a hang does not).
EXTREME = 1e300

BAD = {"nan": float("nan"), "inf": float("inf"), "string": "not-a-value", "complex": 1.0 + 1.0j,
       "bool": True, "2-D array": np.ones((2, 2, 2))}

#: Parameters that hold free text (any string is admissible).
FREE_TEXT = {"label", "parameter"}
#: The same, by function (a description of the method that produced a result).
FREE_TEXT_IN = {"StabilityChart": {"method"}, "check_rk4_step": {"where", "remedy"},
                "Claim": {"claim", "source", "section", "reason", "pattern"},   # any regex
                "Published": {"key", "unit", "source", "description"},
                # a row's topic is a label that scorecard.build sets (rows.py cannot import the
                # topic registry: the checks import rows)
                "Row": {"item", "source", "unit", "note", "section", "topic"},
                "row_from_published": {"item", "note", "section"},
                # file and glue names, paths, captions (``folder`` too: any string is a path,
                # so it is not tried: it would create a folder of that name)
                "save_csv": {"name", "folder"}, "cached": {"name", "folder"},
                "glue_number": {"name"}, "glue_text": {"name", "text"}, "glue_figure": {"name"},
                "table": {"caption", "summary"}, "badge": {"value"}}
#: Optional flags (default None: decided from the data) by function: a boolean is admissible.
FLAGS_IN = {"locate": {"symmetric"}, "badge": {"value"}}
#: Parameters (by function) for which NaN is the documented "not computed" value.
NAN_OK = {"ModalResponse": {"spectral_radius", "dtheta_deg"}, "LinearResult": {"dtheta_deg"}}
#: Callables not fuzzed, with the reason (printed with the skip).
SKIP = {}
#: Parameters (by function) for which a complex value is the intended input (eigenvalues).
COMPLEX_OK = {"max_stable_step": {"lam"}, "step_ok": {"lam"}, "check_rk4_step": {"lam"}}


def _same(default, bad) -> bool:
    try:
        if isinstance(default, float) and isinstance(bad, float) and math.isnan(default):
            return math.isnan(bad)         # NaN as the default ("not given") is admissible
        return type(default) is type(bad) and bool(default == bad)
    except Exception:                      # noqa: BLE001 - arrays and the like: not equal
        return False


def _nonfinite_paths(obj, path="", depth=0) -> set:
    """Where (field/index paths) a result holds NaN or infinity."""
    if depth > 3 or isinstance(obj, (bool, str, type(None))):
        return set()
    if isinstance(obj, (int, float, complex, np.number)):
        return set() if bool(np.all(np.isfinite(obj))) else {path}
    if isinstance(obj, np.ndarray):
        return set() if obj.dtype.kind not in "fc" or bool(np.all(np.isfinite(obj))) else {path}
    if isinstance(obj, (tuple, list)):
        return set().union(*[_nonfinite_paths(o, f"{path}[{i}]", depth + 1) for i, o in enumerate(obj)])
    if hasattr(obj, "__dataclass_fields__"):
        return set().union(*[_nonfinite_paths(getattr(obj, f, None), f"{path}.{f}", depth + 1)
                             for f in obj.__dataclass_fields__])
    return set()


def _finite_result(obj, depth=0) -> bool:
    return not _nonfinite_paths(obj, depth=depth)


def cases_for(func, good, bad_values=None):
    sig = inspect.signature(func)
    params = [p for p in sig.parameters.values() if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)]
    base = {}
    fname = getattr(func, "__name__", "")
    over = dict(good.get("__overrides__", {}).get(fname, {}))
    if inspect.isclass(func) and hasattr(func, "__dataclass_fields__"):
        inst = [v for v in good.values() if type(v) is func]
        if inst:                           # a real instance's fields: an admissible base
            over = dict({f: getattr(inst[0], f) for f, fld in func.__dataclass_fields__.items()
                         if fld.init}, **over)
    missing = []
    for p in params:
        if p.name in over:
            base[p.name] = over[p.name]
        elif p.default is inspect.Parameter.empty:
            if p.name not in good:
                missing.append(p.name)
                continue
            base[p.name] = good[p.name]
    if missing:
        return None, missing
    out = []
    for p in params:
        b = base.get(p.name)
        flag = (isinstance(p.default, bool) or isinstance(b, (bool, np.bool_))
                or (isinstance(b, np.ndarray) and b.dtype.kind == "b")
                or p.name in FLAGS_IN.get(fname, ()))
        for label, bad in (BAD if bad_values is None else bad_values).items():
            if label == "bool" and flag:
                continue
            if label == "string" and (p.name in FREE_TEXT or p.name in FREE_TEXT_IN.get(fname, ())):
                continue
            if label == "nan" and p.name in NAN_OK.get(fname, ()):
                continue
            if label == "complex" and p.name in COMPLEX_OK.get(getattr(func, "__name__", ""), ()):
                continue
            if p.default is not inspect.Parameter.empty and _same(p.default, bad):
                continue                  # the default itself (p_max = inf) is admissible
            out.append((p.name, label, bad))
        if p.default is inspect.Parameter.empty:
            out.append((p.name, "None", None))
        wrong_shape = _mismatched(p.name, base.get(p.name, p.default), base)
        if wrong_shape is not None:
            out.append((p.name, "shape", wrong_shape))
    return base, out


def _mismatched(name, value, base):
    """The parameter's own admissible value resized to 7 entries when another argument is an
    array whose shape cannot broadcast with (7,): only the shape is wrong (``None`` otherwise)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.number, np.ndarray)):
        return None
    arr = np.asarray(value)
    if arr.dtype.kind not in "iuf" or arr.ndim > 1 or arr.size == 7:
        return None
    for k, v in base.items():
        if k != name and isinstance(v, np.ndarray) and v.ndim >= 1 and v.dtype.kind in "iuf":
            try:
                np.broadcast_shapes(v.shape, (7,))
            except ValueError:
                return np.resize(arr, 7)
    return None


def _resolve(qual, good):
    """The callable named ``qual`` (a function, a class whose constructor validates, or a method)
    and a reason string when it cannot be called (no instance of the class to bind to)."""
    parts = qual.split(".")
    for cut in (1, 2):
        mod_name, names = ".".join(parts[:-cut]), parts[-cut:]
        try:
            obj = importlib.import_module(mod_name)
        except ImportError:
            continue
        break
    else:
        return None, "module not importable"
    owner = None
    for n in names:
        owner, obj = obj, getattr(obj, n, None)
        if obj is None:
            return None, "not found"
    if inspect.isclass(owner) and not inspect.ismethod(obj):
        raw = inspect.getattr_static(owner, names[-1])
        if not isinstance(raw, staticmethod):     # a plain method: bind it to a good instance
            inst = [v for v in good.values() if type(v) is owner]
            if not inst:
                return None, f"no admissible {owner.__name__} instance"
            obj = getattr(inst[0], names[-1])
    return obj, ""


def run(prefix="slidercrank", timeout=10.0, extreme=False):
    good = good_values()
    results = []
    signal.signal(signal.SIGALRM, _alarm)
    for qual, _ in bad_input_coverage.public_callables():
        if not qual.startswith(prefix):
            continue
        if qual in SKIP:
            results.append(dict(function=qual, param="", value="", outcome="skipped",
                                message=SKIP[qual]))
            continue
        obj, why = _resolve(qual, good)
        if obj is None:
            results.append(dict(function=qual, param="", value="", outcome="skipped", message=why))
            continue
        base, trials = cases_for(obj, good, dict(BAD, huge=EXTREME) if extreme else BAD)
        if base is None:
            why = "no admissible value for " + ", ".join(trials)
            if good.get("__unavailable__"):
                why += " (not built: " + "; ".join(good["__unavailable__"]) + ")"
            results.append(dict(function=qual, param="", value="", outcome="skipped", message=why))
            continue
        by_design = None     # fields that are NaN for the admissible call too (e.g. "not computed")
        for param, label, bad in trials:
            kwargs = dict(base, **{param: bad})
            t0 = time.perf_counter()
            signal.setitimer(signal.ITIMER_REAL, timeout)
            try:
                with contextlib.redirect_stdout(io.StringIO()):      # glue's display() output
                    res = obj(**kwargs)
                paths = _nonfinite_paths(res)
                if paths and by_design is None:
                    with contextlib.redirect_stdout(io.StringIO()):
                        by_design = _nonfinite_paths(obj(**base))
                outcome = "nonfinite" if paths - (by_design or set()) else (
                    "broadcast" if label in ("2-D array", "shape") else
                    "finite" if label == "huge" else "accepted")
                msg = ""
            except _Timeout:
                outcome, msg = "hang", f"> {timeout} s"
            except ValueError as err:
                outcome, msg = "ValueError", str(err)[:200]
            except TypeError as err:
                outcome, msg = "TypeError", str(err)[:200]
            except Exception as err:          # noqa: BLE001 - sorting every other failure
                outcome, msg = "other", f"{type(err).__name__}: {str(err)[:200]}"
            finally:
                signal.setitimer(signal.ITIMER_REAL, 0)
            results.append(dict(function=qual, param=param, value=label, outcome=outcome, message=msg,
                                seconds=round(time.perf_counter() - t0, 4)))
    return results


def main(argv):
    out = None
    timeout = 10.0
    if "--json" in argv:
        i = argv.index("--json")
        out = argv[i + 1]
        del argv[i:i + 2]
    if "--timeout" in argv:
        i = argv.index("--timeout")
        timeout = float(argv[i + 1])
        del argv[i:i + 2]
    extreme = "--extreme" in argv
    if extreme:
        argv.remove("--extreme")
    prefix = argv[0] if argv else "slidercrank"
    results = run(prefix, timeout, extreme=extreme)
    counts = {}
    for r in results:
        counts[r["outcome"]] = counts.get(r["outcome"], 0) + 1
    bad = [r for r in results if r["outcome"] in ("other", "hang", "nonfinite", "accepted")]
    for r in results:
        if r["outcome"] == "skipped":
            print(f"skipped   {r['function']}: {r['message']}")
    for r in bad:
        print(f"{r['outcome']:9s} {r['function']}({r['param']}={r['value']}): {r['message']}")
    print("fuzz: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))
    if out:
        Path(out).write_text(json.dumps(results, indent=1))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
