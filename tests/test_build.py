"""The parallel book build's pieces: the shared cache between pages and what it shares.

The whole build is tested in tests/test_book.py (marked ``book``); these are unit tests.
"""
from __future__ import annotations

import multiprocessing as mp
import time
from pathlib import Path

import pytest

from slidercrank.presentation import cache
from slidercrank.reproduction import thesis_analysis as ta


def _slow_count(path: str) -> int:
    """Append a line to ``path`` (one line per real computation), then return 7."""
    with open(path, "a") as fh:
        fh.write("computed\n")
    time.sleep(0.5)
    return 7


def _ask(folder: str, log: str, out) -> None:
    out.put(cache.cached(_slow_count, log, name="slow", folder=folder))


def test_parallel_pages_compute_a_shared_result_once(tmp_path):
    """Two kernels asking for the same result at once: the first computes, the second waits for
    it on the lock file and reads it (no second computation)."""
    log = tmp_path / "log.txt"
    ctx = mp.get_context("fork")
    out = ctx.Queue()
    procs = [ctx.Process(target=_ask, args=(str(tmp_path / "c"), str(log), out)) for _ in range(2)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(30)
    assert [out.get(timeout=5), out.get(timeout=5)] == [7, 7]
    assert log.read_text().count("computed") == 1
    # and a third call, later, reads it from disk
    assert cache.cached(_slow_count, str(log), name="slow", folder=tmp_path / "c") == 7
    assert log.read_text().count("computed") == 1


def test_a_different_argument_is_a_different_result(tmp_path):
    log1, log2 = tmp_path / "a.txt", tmp_path / "b.txt"
    cache.cached(_slow_count, str(log1), name="slow", folder=tmp_path)
    cache.cached(_slow_count, str(log2), name="slow", folder=tmp_path)
    assert log1.read_text().count("computed") == 1 and log2.read_text().count("computed") == 1


def test_cached_bad_input(tmp_path):
    with pytest.raises(ValueError, match="fn"):
        cache.cached(42)
    with pytest.raises(ValueError, match="name"):
        cache.cached(_slow_count, "x", name="../escape", folder=tmp_path)
    f = tmp_path / "file"
    f.write_text("")
    with pytest.raises(ValueError, match="folder"):
        cache.cached(_slow_count, "x", name="slow", folder=f)


def test_accuracy_study_bad_input():
    for bad in (0.0, float("nan"), True, 100.0, "5"):
        with pytest.raises(ValueError, match="tol_pct"):
            ta.accuracy_study(bad)


def test_accuracy_study_is_the_limits_and_the_sweep():
    """The shared result holds exactly what the two functions return (the chapters read it)."""
    study = ta.accuracy_study()
    assert study.tol_pct == ta.ACCURACY_TOL_PCT
    assert study.limits.equals(ta.accuracy_speed_limits())
    assert study.sweep.equals(ta.accuracy_sweep())
    assert study.to_frame().equals(study.sweep)
    # the limit of (22) lies inside the sweep interval where its error first exceeds 5 %
    sw = study.sweep
    w22 = float(study.limits.set_index("equation").loc["22", "omega_limit"])
    first_bad = sw.index[sw["err_22_pct"] > study.tol_pct][0]
    assert sw.omega[first_bad - 1] < w22 < sw.omega[first_bad]


def test_balanced_chunks_spread_heavy_pages():
    """Sphinx's equal-length chunks of the sorted page names put the heavy API pages together;
    the balanced chunks hold every page once, heaviest chunk first, and their heaviest chunk is
    no heavier than the heaviest single page or the even share, whichever is larger."""
    from slidercrank.presentation._sphinx import balanced_chunks

    weights = {"api/base": 5, "api/floquet": 40, "api/pendulum": 400, "api/rod": 450,
               "api/reproduction": 60, "intro": 20, "kinematics": 30, "multibody": 90,
               "stability": 80, "synthesis": 25, "scorecard": 10}
    chunks = balanced_chunks(weights, 3)
    flat = [d for c in chunks for d in c]
    assert sorted(flat) == sorted(weights) and len(flat) == len(set(flat))
    loads = [sum(weights[d] for d in c) for c in chunks]
    assert loads == sorted(loads, reverse=True)
    assert max(loads) <= max(max(weights.values()), sum(weights.values()) / 3) + max(weights.values())
    # the two heaviest pages never share a chunk (they would with equal-length sorted chunks)
    assert not any({"api/pendulum", "api/rod"} <= set(c) for c in chunks)
    sorted_names = sorted(weights)
    naive = [sorted_names[i:i + 4] for i in range(0, len(sorted_names), 4)]
    assert max(loads) < max(sum(weights[d] for d in c) for c in naive)
    assert balanced_chunks(weights, 3) == chunks                     # deterministic
    assert balanced_chunks({"a": 1}, 4) == [["a"]]                   # no empty chunks


def _awaiting(tmp_path, pid=None):
    import os

    from slidercrank.presentation._sphinx import PagesReady

    return PagesReady.record(tmp_path / "pages", ["book/a", "book/b"], pid or os.getpid())


def test_a_page_is_read_once_its_notebook_is_cached(tmp_path):
    """The Sphinx phase waits for the build's record of a page: it returns once the page is
    marked done (not before), and stops with the page's name if its notebook failed."""
    import threading

    from slidercrank.presentation._sphinx import PagesReady

    ready = _awaiting(tmp_path)
    # what the Sphinx phase reads back is what the build recorded
    reader = PagesReady(tmp_path / "pages")
    assert reader.pages == ["book/a", "book/b"] and reader.state("book/a") is None
    timer = threading.Timer(0.3, ready.mark, ("book/a", "done"))
    timer.start()
    t = time.perf_counter()
    reader.wait("book/a")
    assert time.perf_counter() - t >= 0.25 and reader.state("book/a") == "done"
    ready.mark("book/b", "failed")
    with pytest.raises(RuntimeError, match="book/b: its notebook raised"):
        reader.wait("book/b")
    with pytest.raises(ValueError, match="state must be 'done' or 'failed'"):
        ready.mark("book/a", "started")


def test_pages_arrive_in_the_order_their_notebooks_are_marked(tmp_path):
    import threading

    ready = _awaiting(tmp_path)
    ready.mark("book/b", "failed")
    timer = threading.Timer(0.3, ready.mark, ("book/a", "done"))
    timer.start()
    t = time.perf_counter()
    assert list(ready.arrivals(["book/a", "book/b"])) == [("book/b", "failed"), ("book/a", "done")]
    assert time.perf_counter() - t >= 0.25


def test_a_reader_does_not_wait_for_a_build_that_ended(tmp_path):
    """A page whose build process has gone is never going to arrive: waiting for it raises."""
    import subprocess
    import sys

    gone = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True).stdout.strip()
    ready = _awaiting(tmp_path, pid=int(gone))
    with pytest.raises(RuntimeError, match=f"build process {gone} ended"):
        ready.wait("book/a")


def test_the_record_of_pages_must_exist(tmp_path):
    from slidercrank.presentation._sphinx import PagesReady

    with pytest.raises(ValueError, match="no readable awaited.json"):
        PagesReady(tmp_path)
    (tmp_path / "awaited.json").write_text('{"pages": ["book/a"]}')
    with pytest.raises(ValueError, match="no readable awaited.json"):
        PagesReady(tmp_path)


def _writer():
    import sys

    for i in range(3):
        print(f"line {i} θ", flush=True)
        sys.stdout.write("part")
        sys.stdout.flush()
        time.sleep(0.05)
        print("ial", flush=True)
    sys.stdout.write("last, without a newline")
    raise SystemExit(3)


def _sleeper(pidfile):
    import os

    if os.fork() == 0:              # a reader of the Sphinx phase
        time.sleep(60)
        os._exit(0)
    Path(pidfile).write_text("ready")
    time.sleep(60)


def test_the_forked_phase_is_shown_whole_and_stopped_whole(tmp_path):
    """The Sphinx phase's log is passed on line by line as written (a line written in two parts
    is one line, the last line without a newline too) with the child's exit code; stopping it
    ends its whole process group, readers included."""
    import sys

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
    import build_book

    lines = []
    pid = build_book._fork(_writer, (), tmp_path / "a.log")
    assert build_book._follow(pid, tmp_path / "a.log", lines.append) == 3
    assert lines == ["line 0 θ\n", "partial\n", "line 1 θ\n", "partial\n", "line 2 θ\n",
                     "partial\n", "last, without a newline"]
    flag = tmp_path / "ready"
    pid = build_book._fork(_sleeper, (str(flag),), tmp_path / "b.log")
    while not flag.exists():
        time.sleep(0.02)
    t = time.perf_counter()
    build_book._stop(pid)
    assert time.perf_counter() - t < 10
    # no process of the group is left running (an orphaned reader may stay a zombie until the
    # system reaps it)
    def running(group):
        left = []
        for stat in Path("/proc").glob("[0-9]*/stat"):
            try:
                fields = stat.read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[2]) == group and fields[0] != "Z":
                left.append(stat.parent.name)
        return left

    deadline = time.perf_counter() + 5
    while running(pid) and time.perf_counter() < deadline:
        time.sleep(0.05)
    assert not running(pid)


def test_the_search_index_stems_with_the_compiled_stemmer_and_the_same_stems():
    """Sphinx's English search index stems every word of the book with snowballstemmer, which
    uses the compiled PyStemmer when it is installed (about 100 times faster); its porter stems
    are those of the pure-Python stemmer, word for word."""
    import re

    import snowballstemmer
    from snowballstemmer.porter_stemmer import PorterStemmer

    compiled = snowballstemmer.stemmer("porter")
    assert type(compiled).__module__ == "Stemmer"
    root = Path(__file__).resolve().parents[1]
    text = " ".join(p.read_text(encoding="utf-8") for p in sorted((root / "book").glob("*.md")))
    words = sorted(set(re.findall(r"[a-z]{2,}", text.lower())))
    assert len(words) > 2000
    assert compiled.stemWords(words) == PorterStemmer().stemWords(words)


def _figure_project(root: Path, pages: int = 3) -> None:
    root.mkdir()
    (root / "conf.py").write_text("extensions = ['slidercrank.presentation._sphinx']\nnumfig = True\n"
                                  "exclude_patterns = ['_build']\n")
    (root / "index.rst").write_text("Index\n=====\n\n.. toctree::\n   :numbered:\n\n"
                                    + "".join(f"   p{i}\n" for i in range(pages)))
    img = root / "dot.png"
    img.write_bytes(bytes.fromhex("89504e470d0a1a0a0000000d4948445200000001000000010806000000"
                                  "1f15c4890000000d49444154789c6360000002000100e527de5e0000000049454e44ae426082"))
    for i in range(pages):
        figs = "".join(f".. figure:: dot.png\n   :name: f{i}-{k}\n\n   Figure {k} of page {i}.\n\n"
                       for k in range(i + 1))
        (root / f"p{i}.rst").write_text(f"Page {i}\n======\n\n{figs}See :numref:`f{i}-0`.\n")


def test_figures_numbered_from_memory_as_from_the_pickles(tmp_path, monkeypatch):
    """After a serial read the figure numbers come from the doctrees in memory (no doctree is
    unpickled for them), and they are the numbers Sphinx's own walk over the pickles gives."""
    from sphinx.application import Sphinx
    from sphinx.environment import BuildEnvironment
    from sphinx.environment.collectors.toctree import TocTreeCollector

    root = tmp_path / "src"
    _figure_project(root)
    unpickled = []
    get = BuildEnvironment.get_doctree
    monkeypatch.setattr(BuildEnvironment, "get_doctree",
                        lambda self, docname: unpickled.append(docname) or get(self, docname))
    app = Sphinx(str(root), str(root), str(tmp_path / "html"), str(tmp_path / "doctrees"), "html",
                 status=None, warning=None, freshenv=True)
    numbering = TocTreeCollector.assign_figure_numbers
    assert getattr(numbering, "_from_memory", False)
    during = []

    def spy(self, env):
        n = len(unpickled)
        try:
            return numbering(self, env)
        finally:
            during.append(unpickled[n:])

    monkeypatch.setattr(TocTreeCollector, "assign_figure_numbers", spy)
    app.build()
    assert during == [[]]                      # ran once, unpickling nothing
    numbers = {d: dict(v["figure"]) for d, v in app.env.toc_fignumbers.items()}
    # page i has the figures (i+1).1 ... (i+1).(i+1)
    assert numbers == {f"p{i}": {f"f{i}-{k}": (i + 1, k + 1) for k in range(i + 1)} for i in range(3)}
    # Sphinx's own numbering, from the pickles, gives the same
    app.env.toc_fignumbers = {}
    numbering.__wrapped__(TocTreeCollector(), app.env)
    assert {d: dict(v["figure"]) for d, v in app.env.toc_fignumbers.items()} == numbers
    assert len(unpickled) >= 4                 # index and the three pages, this time
    html = (tmp_path / "html" / "p2.html").read_text()
    assert "Fig. 3.1" in html and "Fig. 3.3" in html
