"""A sampled mutation score for ``slidercrank.rod`` and ``slidercrank.pendulum``.

Running every mutant of the two elastic-rod / pendulum subpackages (several thousand, with tests
that integrate ODEs) does not fit on a small machine, so this tool measures the score on a seeded,
stratified random sample and reports it as a sample: killed / run per module with a 95 % Wilson
interval, the pooled count, and the population-weighted estimate of the whole score.

Usage (from the repository root)::

    python tools/mutation_sample.py prepare [--workdir DIR]   # copy the tree, generate all mutants
    python tools/mutation_sample.py sample  [--workdir DIR] [--seed S] [--per-module N] [--per-core M]
    python tools/mutation_sample.py run     [--workdir DIR] [--chunk K]   # run the unrun sampled ones
    python tools/mutation_sample.py score   [--workdir DIR] [--markdown] [--sample FILE]
    python tools/mutation_sample.py verify  NAME... --tests TEST...  [--workdir DIR]

``make mutants-sample`` runs the four in turn.  The work happens in a copy of ``src/``, ``tests/``
and ``pyproject.toml`` (default ``_build/mutants-sample/``) whose ``[tool.mutmut]`` section is
replaced by :data:`MUTMUT_SECTION`, so the full ``make mutants`` (configured in the repository's own
``pyproject.toml``) and the shared ``mutants/`` folder are untouched.

Choices, and why:

* ``pendulum/_flow.py`` is not mutated: it is numba-compiled straight-line code generated from the
  Lagrange equations; mutmut's trampolines (plain Python dispatchers) cannot run inside an
  ``@njit`` function.  The code it is generated from (``ritz``, ``symbolic``) is mutated.
* ``process_isolation = "forkserver"``: each mutant runs in a process forked from a server that has
  only *collected* the tests.  With the default ``fork`` the workers would inherit the main
  process's ``functools.lru_cache`` contents (``pendulum.flow``, ``symbolic``, ``harmonic_balance``,
  ``model``), and a mutant inside a memoised function would be scored "survived" without ever
  having run.  A function called at import time still runs un-mutated in the server; the
  survivor list says so where it matters.
* A mutant no selected test reaches ("no tests") counts as surviving, as in ``mutation_score.py``.
* The sample is stratified by module: each module's mutant names (sorted) are permuted by
  ``random.Random(f"{seed}:{module}")`` and the first ``--per-module`` are taken (``--per-core``
  for the numerical cores in :data:`CORES`); a module with fewer mutants is run completely.  A
  larger k extends the sample, it never redraws it, so a run can be extended step by step.
* ``verify NAMES --tests TESTS`` runs survivors against tests written after the mutmut pass (the
  way mutmut does: ``MUTANT_UNDER_TEST`` and the mutated copy's trampolines), after checking that
  those tests pass on the un-mutated copy; ``score`` counts these kills apart from mutmut's.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import random
import re
import shutil
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_WORKDIR = ROOT / "_build" / "mutants-sample"

#: numerical cores: sampled more densely
CORES = (
    "slidercrank.rod.galerkin", "slidercrank.rod.modal", "slidercrank.rod.zones",
    "slidercrank.rod.zone_core", "slidercrank.rod.mathieu", "slidercrank.rod.steady_state",
    "slidercrank.pendulum.model", "slidercrank.pendulum.averaging",
    "slidercrank.pendulum.fullperiod", "slidercrank.pendulum.bifurcation",
    "slidercrank.pendulum.harmonic_balance",
)

#: fast but strong: the unit tests of rod/ and pendulum/ (never the book-building tests)
TEST_SELECTION = (
    "tests/test_rod_model.py", "tests/test_mutants_rod_model.py", "tests/test_beam.py",
    "tests/test_fem.py", "tests/test_modal.py", "tests/test_zones.py", "tests/test_steady_state.py",
    "tests/test_stability.py", "tests/test_design.py", "tests/test_multibody.py",
    "tests/test_multibody_long.py", "tests/test_damped.py", "tests/test_bifurcation.py",
    "tests/test_fullperiod.py", "tests/test_harmonic_balance.py", "tests/test_periodic.py",
    "tests/test_ritz.py", "tests/test_pendulum_corrections.py", "tests/test_pendulum_hangs.py",
    "tests/test_bad_input_core.py", "tests/test_bad_input_pendulum.py",
    "tests/test_pendulum_bad_input_new.py", "tests/test_regressions.py", "tests/test_properties.py",
    "tests/test_mutants_rod.py", "tests/test_mutants_pendulum.py",
    "tests/test_bifurcation_tilted.py", "tests/test_perf_pend.py", "tests/test_extreme_inputs.py",
    "tests/test_boundary_checks.py",
)

#: the integration tests of 4 s and more (each would be run for every surviving mutant it reaches);
#: a mutant only they would kill counts as surviving here
DESELECT = (
    "tests/test_zones.py::test_damped_coupled_radius_against_steady_state_monodromy",
    "tests/test_zones.py::test_damping_shrinks_zones_and_matches_shifted_problem",
    "tests/test_zones.py::test_no_zone_missed_against_brute_force_scan",
    "tests/test_zones.py::test_exact_force_edges_against_solve_ivp_to_1e8",
    "tests/test_zones.py::test_mode_convergence",
    "tests/test_zones.py::test_coupled_eq20_against_stability_coupled_boundaries",
    "tests/test_properties.py::test_hill_and_monodromy_agree_away_from_boundaries",
    "tests/test_properties.py::test_two_floquet_methods_agree",
    "tests/test_properties.py::test_mode_n_is_mode_1_rescaled",
    "tests/test_pendulum_corrections.py::test_force_for_amplitude_returns_every_root",
    "tests/test_regressions.py::test_forced_orbit_far_from_its_branch_finishes",
    "tests/test_steady_state.py::test_transient_settles_on_the_periodic_solution",
    "tests/test_periodic.py::test_backbone_stays_on_the_fundamental_family_for_a_lone_large_amplitude",
    "tests/test_stability.py::test_hill_and_monodromy_agree_on_boundaries[1.0-3]",
    "tests/test_fem.py::test_zone_edges_move_to_larger_S_and_agree_with_hill",
)

MUTMUT_SECTION = """[tool.mutmut]
source_paths = ["src/slidercrank"]
only_mutate = ["src/slidercrank/rod/*", "src/slidercrank/pendulum/*"]
do_not_mutate = ["src/slidercrank/pendulum/_flow.py", "*/__init__.py"]
process_isolation = "forkserver"
pytest_add_cli_args = ["-p", "no:cacheprovider", "-m", "not book", {deselect}]
pytest_add_cli_args_test_selection = [{tests}]
"""

_LINE = re.compile(r"\s*(\S+__mutmut_\d+): (\w[\w ]*)")


def _mutmut(workdir: Path) -> list[str]:
    exe = Path(sys.executable).with_name("mutmut")
    return ["nice", "-n", "19", str(exe)]


def _env(workdir: Path) -> dict:
    env = dict(os.environ)
    env["SLIDERCRANK_CACHE"] = str(workdir / "cache")     # the generated flow modules of mutants
    return env


def prepare(workdir: Path) -> int:
    """Copy the tree into ``workdir`` and generate every mutant (no test runs)."""
    if workdir.exists():
        shutil.rmtree(workdir)
    workdir.mkdir(parents=True)
    shutil.copytree(ROOT / "src", workdir / "src", ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
    shutil.copytree(ROOT / "tests", workdir / "tests", ignore=shutil.ignore_patterns("__pycache__"))
    text = (ROOT / "pyproject.toml").read_text()
    tests = ", ".join(f'"{t}"' for t in TEST_SELECTION if (ROOT / t).exists())
    deselect = ", ".join(f'"--deselect", "{t}"' for t in DESELECT)
    section = MUTMUT_SECTION.format(tests=tests, deselect=deselect)
    text, n = re.subn(r"(?ms)^\[tool\.mutmut\]\n.*?(?=^\[|\Z)", section + "\n", text)
    if n != 1:
        raise SystemExit("pyproject.toml: no [tool.mutmut] section to replace")
    (workdir / "pyproject.toml").write_text(text)
    head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True,
                          text=True).stdout.strip()
    dirty = subprocess.run(["git", "status", "--porcelain", "--", "src", "tests"], cwd=ROOT,
                           capture_output=True, text=True).stdout.strip()
    (workdir / "snapshot.txt").write_text(head + ("+worktree" if dirty else "") + "\n")
    code = (
        "import os\n"
        "from mutmut import __main__ as M\n"
        "from mutmut.configuration import config, get_mutants_dir\n"
        "from mutmut.utils.file_utils import copy_src_dir, copy_also_copy_files, setup_source_paths\n"
        "config(); os.makedirs(get_mutants_dir(), exist_ok=True)\n"
        "copy_src_dir(); copy_also_copy_files(); setup_source_paths()\n"
        "M.set_mutant_under_test('mutant_generation')\n"
        "s = M.create_mutants(1)\n"
        "print('mutated files', s.mutated, 'ignored', s.ignored, 'unmodified', s.unmodified)\n"
    )
    subprocess.run(["nice", "-n", "10", sys.executable, "-c", code], cwd=workdir, check=True,
                   env=_env(workdir))
    return 0


def results(workdir: Path) -> dict[str, str]:
    """``mutant name -> status`` for every generated mutant (``mutmut results --all true``)."""
    out = subprocess.run(_mutmut(workdir) + ["results", "--all", "true"], cwd=workdir, check=True,
                         capture_output=True, text=True, env=_env(workdir)).stdout
    return {m.group(1): m.group(2).strip() for m in map(_LINE.match, out.splitlines()) if m}


def module_of(name: str) -> str:
    return name.partition("__mutmut_")[0].rsplit(".", 1)[0]


def draw(names, seed: int, per_module: int, per_core: int) -> list[str]:
    """Stratified sample: ``per_module`` (``per_core`` for :data:`CORES`) names per module."""
    by = defaultdict(list)
    for name in sorted(names):
        by[module_of(name)].append(name)
    chosen = []
    for module in sorted(by):
        k = per_core if module in CORES else per_module
        # one seeded permutation per module: a larger k extends the sample, never redraws it
        order = list(by[module])
        random.Random(f"{seed}:{module}").shuffle(order)
        chosen += order[:k]
    return chosen


def sample(workdir: Path, seed: int, per_module: int, per_core: int) -> int:
    allr = results(workdir)
    chosen = draw(allr, seed, per_module, per_core)
    population = defaultdict(int)
    for name in allr:
        population[module_of(name)] += 1
    snap = workdir / "snapshot.txt"
    commit = snap.read_text().strip() if snap.exists() else "?"
    (workdir / "sample.json").write_text(json.dumps(
        {"commit": commit, "seed": seed, "per_module": per_module, "per_core": per_core,
         "population": dict(sorted(population.items())), "names": chosen}, indent=1))
    print(f"{len(allr)} mutants in {len(population)} modules; sampled {len(chosen)} (seed {seed})")
    return 0


def run(workdir: Path, chunk: int) -> int:
    """Run the sampled mutants that have no result yet, ``chunk`` names per mutmut call."""
    names = json.loads((workdir / "sample.json").read_text())["names"]
    while True:
        status = results(workdir)
        todo = [n for n in names if status.get(n, "not checked") == "not checked"]
        print(f"{len(names) - len(todo)} / {len(names)} sampled mutants have a result", flush=True)
        if not todo:
            return 0
        batch = todo[:chunk]
        rc = subprocess.run(_mutmut(workdir) + ["run", "--max-children", "1", *batch], cwd=workdir,
                            env=_env(workdir)).returncode
        after = results(workdir)
        if all(after.get(n, "not checked") == "not checked" for n in batch):
            print(f"mutmut run made no progress (exit {rc})")
            return 1


def verify(workdir: Path, names, tests) -> int:
    """Run each mutant in ``names`` against the pytest node ids / files ``tests`` (from the
    repository) directly, the way mutmut does (the trampolines read ``MUTANT_UNDER_TEST``), to
    see whether tests written after the mutmut pass kill it.  Prints ``killed`` / ``SURVIVED``."""
    mdir = workdir / "mutants"
    for t in tests:
        src = ROOT / t.split("::")[0]
        shutil.copy2(src, mdir / t.split("::")[0])
    env = _env(workdir)
    env["PYTHONPATH"] = str(mdir / "src")
    survived = 0
    for name in ["", *names]:
        env["MUTANT_UNDER_TEST"] = name
        rc = subprocess.run(["nice", "-n", "19", sys.executable, "-m", "pytest", "-x", "-q",
                             "-p", "no:cacheprovider", "-p", "no:randomly", *tests],
                            cwd=mdir, env=env, capture_output=True, text=True).returncode
        if not name:       # the un-mutated code must pass, or a "kill" means nothing
            if rc != 0:
                print(f"the tests fail without a mutant (exit {rc}): nothing to verify")
                return 1
            continue
        survived += rc == 0
        print(f"{'SURVIVED' if rc == 0 else 'killed  '} (exit {rc}) {name}", flush=True)
        with open(workdir / "verify.jsonl", "a") as fh:
            fh.write(json.dumps({"name": name, "tests": list(tests), "exit": rc}) + "\n")
    return 0


def wilson(k: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """95 % Wilson score interval of a binomial proportion ``k / n``."""
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


KILLED = ("killed", "timeout")


def _verified(workdir: Path) -> dict:
    """Mutants a ``verify`` run killed (latest record per mutant): name -> the tests."""
    out = {}
    path = workdir / "verify.jsonl"
    if path.exists():
        for line in path.read_text().splitlines():
            rec = json.loads(line)
            if rec["exit"] != 0:
                out[rec["name"]] = " ".join(rec["tests"])
            else:
                out.pop(rec["name"], None)
    return out


def _equivalent(path) -> set:
    """Mutant names marked equivalent in the survivors file (table rows ``| `name` | equivalent |``)."""
    if path is None or not Path(path).exists():
        return set()
    pat = re.compile(r"^\|\s*`([^`]+__mutmut_\d+)`\s*\|\s*equivalent\b")
    return {m.group(1) for m in map(pat.match, Path(path).read_text().splitlines()) if m}


def score(workdir: Path, markdown: bool, equivalent=None, sample_file=None) -> int:
    """Per module and per package: killed / run with the 95 % Wilson interval.  "killed" counts
    mutmut's kills and the ``verify`` kills (tests run on a survivor afterwards), which are
    also shown apart; mutants listed equivalent in ``equivalent`` are counted as survivors in
    the score and their share is shown beside it."""
    meta = json.loads(Path(sample_file or workdir / "sample.json").read_text())
    status = results(workdir)
    pop = meta["population"]
    verified = _verified(workdir)
    equiv = _equivalent(equivalent)
    per = defaultdict(lambda: [0, 0, 0, 0, 0])   # killed, run, sampled, killed by mutmut, equivalent
    survivors, later = [], []
    for name in meta["names"]:
        st = status.get(name, "not checked")
        row = per[module_of(name)]
        row[2] += 1
        if st == "not checked":
            continue
        row[1] += 1
        if st in KILLED:
            row[0] += 1
            row[3] += 1
        elif name in verified:
            row[0] += 1
            later.append((name, "killed by " + verified[name]))
        else:
            row[4] += name in equiv
            survivors.append((name, st + (" (listed equivalent)" if name in equiv else "")))
    if markdown:
        print("| | mutants | sampled and run | killed by mutmut | killed, new tests included "
              "| 95 % Wilson | weighted by module size | equivalent among the rest |")
        print("|---|---:|---:|---:|---:|---|---|---:|")
    else:
        for m in sorted(pop):
            k, n, s, km, eq = per[m]
            lo, hi = wilson(k, n)
            sc = f"{100 * k / n:5.1f} %" if n else "  -  "
            extra = f" ({s - n} sampled, not run)" if s > n else ""
            print(f"{m:<42s} {pop[m]:5d} mutants  {k:3d} / {n:3d} killed  {sc}  "
                  f"[{100 * lo:5.1f}, {100 * hi:5.1f}]{extra}")
    for pkg in ("slidercrank.rod", "slidercrank.pendulum", "slidercrank"):
        mods = [m for m in sorted(pop) if pkg == "slidercrank" or m.startswith(pkg + ".")]
        k, n, _, km, eq = (sum(per[m][i] for m in mods) for i in range(5))
        N = sum(pop[m] for m in mods)
        lo, hi = wilson(k, n)
        lo0, hi0 = wilson(km, n)
        # the population estimate: each module's sampled score weighted by its mutant count
        # (the sample gives every module the same size), normal-approximation 95 % half-width
        w = [(pop[m] / N, per[m][0] / per[m][1], per[m][1], pop[m]) for m in mods if per[m][1]]
        cover = sum(x[0] for x in w) or float("nan")
        est = sum(x[0] * x[1] for x in w) / cover
        half = 1.96 * math.sqrt(sum((x[0] / cover) ** 2 * x[1] * (1 - x[1]) / x[2]
                                    * (1 - x[2] / x[3]) for x in w))
        label = "all" if pkg == "slidercrank" else pkg.removeprefix("slidercrank.") + "/"
        if markdown:
            print(f"| **{label}** | {N} | {n} | {km} ({100 * km / max(n, 1):.1f} %) | {k} "
                  f"({100 * k / max(n, 1):.1f} %) | {100 * lo:.1f}-{100 * hi:.1f} % | "
                  f"{100 * est:.1f} +- {100 * half:.1f} % | {eq} |")
        else:
            print(f"{label}: {N} mutants, sample {n}: mutmut killed {km} = "
                  f"{100 * km / max(n, 1):.1f} % [{100 * lo0:.1f}, {100 * hi0:.1f}]; with the new "
                  f"tests {k} = {100 * k / max(n, 1):.1f} % (Wilson 95 %: {100 * lo:.1f}-"
                  f"{100 * hi:.1f} %), weighted by module size {100 * est:.1f} +- {100 * half:.1f} %; "
                  f"{eq} of the {n - k} left listed equivalent")
    if not markdown:
        print(f"snapshot {meta.get('commit', '?')}, seed {meta['seed']}, "
              f"{meta['per_module']} per module, {meta['per_core']} per core module")
        print(f"{len(later)} survivors of the mutmut pass killed by tests run on them afterwards:")
        for name, st in later:
            print(f"  {name}: {st}")
        print(f"{len(survivors)} sampled survivors")
        for name, st in survivors:
            print(f"  {name}: {st}")
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("step", choices=("prepare", "sample", "run", "score", "verify"))
    ap.add_argument("names", nargs="*", help="verify: mutant names")
    ap.add_argument("--tests", nargs="*", default=[], help="verify: test files or node ids")
    ap.add_argument("--workdir", type=Path, default=DEFAULT_WORKDIR)
    ap.add_argument("--seed", type=int, default=20261216)
    ap.add_argument("--per-module", type=int, default=12)
    ap.add_argument("--per-core", type=int, default=20)
    ap.add_argument("--chunk", type=int, default=2000)
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--sample", type=Path, help="score: this sample file instead of the workdir's")
    ap.add_argument("--equivalent", type=Path, default=ROOT / "tests" / "mutation_survivors.md",
                    help="score: the file listing the equivalent survivors")
    a = ap.parse_intermixed_args(argv)
    wd = a.workdir.resolve()
    if a.step == "prepare":
        return prepare(wd)
    if a.step == "sample":
        return sample(wd, a.seed, a.per_module, a.per_core)
    if a.step == "run":
        return run(wd, a.chunk)
    if a.step == "verify":
        return verify(wd, a.names, a.tests)
    return score(wd, a.markdown, a.equivalent, a.sample)


if __name__ == "__main__":
    sys.exit(main())
