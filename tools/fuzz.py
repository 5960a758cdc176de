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
import fuzz_bases  # noqa: E402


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
        _GOOD = fuzz_bases.build()
    return _GOOD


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
FLAGS_IN = {"locate": {"symmetric"}, "badge": {"value"}, "render_png": {"tight"}}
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
