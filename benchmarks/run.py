"""Time every solver against a plain baseline measured in the same run.

Usage: python benchmarks/run.py [name-filter]

Each ``benchmarks/bench_*.py`` defines ``BENCHMARKS``, a list of :class:`Benchmark`.  For each
one this prints the solver's best time over ``repeat`` runs, the baseline's, and the ratio
baseline/solver (> 1 means the solver is faster), then a machine line.  Nothing is asserted:
this is a measurement, not a test.
"""
from __future__ import annotations

import importlib.util
import os
import platform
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


def main(argv):
    filt = argv[0] if argv else ""
    rows = []
    for b in load():
        if filt not in b.name:
            continue
        t = best_time(b.func, b.repeat)
        tb = best_time(b.baseline, b.repeat)
        rows.append((b.name, t, b.baseline_name, tb, tb / t))
        print(f"{b.name:<48s} {t*1e3:10.2f} ms | baseline {b.baseline_name:<36s} {tb*1e3:10.2f} ms | ratio {tb/t:8.1f}", flush=True)
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, {platform.platform()}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
