"""``tools/fuzz.py`` over the finished modules: every public callable (functions, validating
constructors, methods) is really fuzzed (none skipped) and every wrong value ends in a
``ValueError`` whose message names the parameter -- no other exception (not even a bare
``TypeError``), no hang, no NaN result, no silent acceptance.  A 2-D or 7-entry array accepted by a
vectorised parameter (``broadcast``) is fine.  Holes found and waiting for a fix in their module
are listed case by case (``PENDING``); every module with public callables is either fuzzed here
or listed in ``NOT_YET`` with the reason."""
import sys
import time
import warnings
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import bad_input_coverage  # noqa: E402
import fuzz  # noqa: E402

MODULES = ["pendulum.model", "pendulum.symbolic", "pendulum.averaging", "pendulum.flow",
           "pendulum.orbits", "pendulum.odd_balance", "pendulum.response", "pendulum.variants",
           "pendulum.accuracy", "pendulum.projection", "pendulum.ritz", "pendulum.periodic",
           "numerics.continuation", "rod.fem", "rod.fem_assembly", "rod.fem_convergence",
           "rod.rotary", "rod.timoshenko", "reproduction.thesis_analysis", "cases",
           "rod.parameters", "rod.zones_hill", "rod.fd1963", "rod.multibody", "rod.multibody_damping",
           "rod.coupled", "rod.zones", "rod.zone_core", "mechanism.kinematics", "mechanism.reactions",
           "rod.shortening", "pendulum.harmonic_balance",
           "pendulum.fullperiod", "rod.steady_state", "rod.axial",
           "rod.design", "rod.modal", "rod.beam", "rod.linear", "rod.mathieu", "rod.multibody_long",
           "numerics.rk4", "pendulum.bifurcation", "pendulum.damped", "reproduction.scorecard",
           "numerics.peaks", "floquet.hill", "rod.galerkin", "rod.model", "presentation.diagram",
           "presentation.glue", "floquet.core", "presentation.plotting", "presentation.tables",
           "presentation.cache", "reproduction.claims", "reproduction.published", "reproduction.rows"]
#: Modules fuzzed by the tool but not held to zero here yet, with the reason (none today).
NOT_YET: dict = {}
#: Holes found and not yet closed in their module (the fix is pending there): these exact cases
#: are excluded from the module's check, every other case of the module must pass.  Once its
#: module validates the value the test warns "closed, remove from PENDING": delete the entry.
PENDING: dict = {}
#: Modules whose public names are only result data classes or re-exports: nothing to fuzz.
NOTHING_TO_FUZZ = {"pendulum.averaging", "pendulum.periodic"}
BAD = ("other", "hang", "nonfinite", "accepted")
PER_CALL = 5.0          # s; the slowest valid call fuzzed here takes well under 1 s
PER_MODULE = 30.0       # s, the whole module's run


@pytest.mark.parametrize("module", MODULES)
def test_fuzz_module(module):
    prefix = f"slidercrank.{module}."
    expected = {q for q, _ in bad_input_coverage.public_callables() if q.startswith(prefix)}
    if module in NOTHING_TO_FUZZ:
        assert not expected
        return
    assert expected, f"no public callables found under {prefix}"
    t0 = time.perf_counter()
    results = fuzz.run(prefix, timeout=PER_CALL)
    elapsed = time.perf_counter() - t0
    pending = PENDING.get(module, set())
    still_bad = {(r["function"], r["param"], r["value"]) for r in results
                 if r["outcome"] != "ValueError" or r["param"] not in r["message"]}
    if pending - still_bad:     # fixed in its module meanwhile: the entry is stale, say so
        warnings.warn(f"closed, remove from PENDING: {sorted(pending - still_bad)}", stacklevel=1)
    results = [r for r in results if (r["function"], r["param"], r["value"]) not in pending]
    skipped = sorted(r["function"] for r in results if r["outcome"] == "skipped")
    assert not skipped, f"not fuzzed: {skipped}"
    fuzzed = {r["function"] for r in results}
    # ``with_(**changes)`` has no named parameter to replace; every other callable has cases
    missing = {q for q in expected - fuzzed if not q.endswith(".with_")}
    assert not missing, f"no fuzz cases for {sorted(missing)}"
    bad = [f"{r['outcome']} {r['function']}({r['param']}={r['value']}): {r['message']}"
           for r in results if r["outcome"] in BAD]
    assert not bad, "\n".join(bad)
    # stricter than the tool: the project's rule is a ValueError naming the parameter
    unnamed = [f"{r['outcome']} {r['function']}({r['param']}={r['value']}): {r['message']}"
               for r in results if r["outcome"] != "broadcast"
               and (r["outcome"] != "ValueError" or r["param"] not in r["message"])]
    assert not unnamed, "\n".join(unnamed)
    assert elapsed < PER_MODULE, f"fuzzing {prefix} took {elapsed:.1f} s"


#: Modules also clean for a huge finite value (``tools/fuzz.py --extreme``): an overflow is a
#: ValueError naming the inputs there, never inf or numpy's bare warning.
EXTREME_CLEAN = ["mechanism.kinematics", "numerics.rk4", "numerics.peaks", "rod.modal", "rod.beam",
                 "rod.linear", "rod.mathieu"]


@pytest.mark.parametrize("module", EXTREME_CLEAN)
def test_fuzz_extreme(module):
    results = [r for r in fuzz.run(f"slidercrank.{module}.", timeout=PER_CALL, extreme=True)
               if r["value"] == "huge"]
    assert results, f"no huge-value cases for {module}"
    bad = [f"{r['outcome']} {r['function']}({r['param']}=huge): {r['message']}" for r in results
           if r["outcome"] not in ("finite", "broadcast")
           and (r["outcome"] != "ValueError" or r["param"] not in r["message"])]
    assert not bad, "\n".join(bad)


def test_every_module_fuzzed_or_listed():
    """A new module with public callables joins MODULES (or NOT_YET, saying why)."""
    listed = set(MODULES) | set(NOT_YET)
    assert not set(MODULES) & set(NOT_YET)
    unlisted = sorted({q for q, _ in bad_input_coverage.public_callables()
                       if not any(q.startswith(f"slidercrank.{m}.") for m in listed)})
    assert not unlisted, f"neither fuzzed nor in NOT_YET: {unlisted}"


def test_validate_helpers_refuse_every_wrong_value():
    """The helpers themselves (not in the public list): each wrong scalar value is a
    ``ValueError`` naming the parameter."""
    from slidercrank import _validate as v
    calls = [(v.scalar, ()), (v.integer_at_least, (1,)), (v.choice, (("a", "b"),)),
             (v.choice, ({"a", "b"},))]
    for label, bad in fuzz.BAD.items():
        for f, extra in calls + [(v.finite, ()), (v.positive, ()), (v.nonnegative, ()),
                                 (v.in_range, (0.0, 1.0))]:
            if label == "2-D array" and f in (v.finite, v.positive, v.nonnegative, v.in_range):
                continue        # elementwise helpers: arrays are their purpose
            with pytest.raises(ValueError, match="par"):
                f("par", bad, *extra)
    for label, bad in fuzz.BAD.items():
        for f, admissible in ((v.flag, "bool"), (v.text, "string")):
            if label == admissible:
                continue
            with pytest.raises(ValueError, match="par must be"):
                f("par", bad)
    with pytest.raises(ValueError, match="par must be"):
        v.flag("par", None)
    with pytest.raises(ValueError, match="par must be"):
        v.text("par", None)
