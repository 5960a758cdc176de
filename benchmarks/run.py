"""Time every solver against a plain baseline measured in the same run.

Usage: python benchmarks/run.py [--book] [--quick] [name-filter]

With ``--book`` it also times a clean build of the whole book as ``make book`` runs it (every
notebook executed, on every core), the number that decides how long CI and a reader's
``make book`` take.

Each ``benchmarks/bench_*.py`` defines ``BENCHMARKS``, a list of :class:`Benchmark`.  For each
one this prints the solver's best time over ``repeat`` runs, the baseline's, and the ratio
baseline/solver (> 1 means the solver is faster), then a machine line.  Nothing is asserted:
this is a measurement, not a test.

``--quick`` (what CI runs) times each solver once and skips the baselines, some of which take a
minute: it shows that every benchmark still runs and prints its table.
"""
from __future__ import annotations

import importlib.util
import os
import platform
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

HERE = Path(__file__).resolve().parent


@dataclass(frozen=True)
class Benchmark:
    name: str
    func: Callable[[], object]
    baseline: Callable[[], object]
    baseline_name: str
    repeat: int = 3


def best_time(fn, repeat):
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def load():
    sys.path.insert(0, str(HERE))
    out = []
    for path in sorted(HERE.glob("bench_*.py")):
        spec = importlib.util.spec_from_file_location(path.stem, path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        out.extend(mod.BENCHMARKS)
    return out


def book_build_time() -> float:
    """Seconds for a clean build of the whole book as ``make book`` does it
    (``tools/build_book.py``: the notebooks on every core, then Sphinx; raises if it fails)."""
    root = HERE.parent
    shutil.rmtree(root / "_build", ignore_errors=True)
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, str(root / "tools" / "build_book.py"),
                           "-W", "-n", "--keep-going"], capture_output=True, text=True, cwd=root)
    dt = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError("book build failed:\n" + proc.stdout[-3000:] + proc.stderr[-3000:])
    return dt


def main(argv):
    book = "--book" in argv
    quick = "--quick" in argv
    argv = [a for a in argv if a not in ("--book", "--quick")]
    filt = argv[0] if argv else ""
    rows = []
    benches = [b for b in load() if filt in b.name]
    if not benches:
        print(f"no benchmark matches {filt!r}")
        return 2
    for b in benches:
        if quick:
            t = best_time(b.func, 1)
            rows.append((b.name, t, b.baseline_name, None, None))
            print(f"{b.name:<48s} {t*1e3:10.2f} ms | baseline {b.baseline_name:<36s} (skipped: --quick)", flush=True)
            continue
        t = best_time(b.func, b.repeat)
        tb = best_time(b.baseline, b.repeat)
        rows.append((b.name, t, b.baseline_name, tb, tb / t))
        print(f"{b.name:<48s} {t*1e3:10.2f} ms | baseline {b.baseline_name:<36s} {tb*1e3:10.2f} ms | ratio {tb/t:8.3g}", flush=True)
    if book:
        print(f"{'clean book build (all notebooks executed)':<48s} {book_build_time():10.1f} s", flush=True)
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, {platform.platform()}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
