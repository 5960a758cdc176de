"""The book build is the integration test: every notebook executes, any warning fails it.

Both tests are marked ``book``; ``make test`` runs them after the unit tests.
"""
from __future__ import annotations

import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
from build_book import toc_files  # noqa: E402  (the one reading of _toc.yml)
JB = str(Path(sys.executable).parent / "jupyter-book")
FLAGS = ["--all", "-W", "-n", "--keep-going"]
HEADER = """---
jupytext:
  text_representation:
    extension: .md
    format_name: myst
    format_version: 0.13
kernelspec:
  display_name: Python 3
  language: python
  name: python3
---
"""

pytestmark = pytest.mark.book




def tiny_book(tmp_path: Path, cell: str) -> Path:
    """A throw-away book with this project's configuration and one chapter."""
    (tmp_path / "book").mkdir()
    shutil.copy(ROOT / "_config.yml", tmp_path / "_config.yml")
    shutil.copy(ROOT / "book" / "references.bib", tmp_path / "book" / "references.bib")
    (tmp_path / "_toc.yml").write_text("format: jb-book\nroot: book/page\n")
    (tmp_path / "book" / "page.md").write_text(
        HEADER + "\n# A page\n\n```{code-cell} ipython3\n" + cell + "\n```\n")
    return tmp_path


CELLS = [
    ("x = 1 + 1", True),
    ("raise RuntimeError('boom')", False),
    # a RuntimeWarning in a chapter kernel is an error (slidercrank._kernel, loaded by the venv's
    # IPython kernel configuration), and so is gluing a number that is not finite
    ("import numpy as np\nx = np.log(np.zeros(1))", False),
    ("from myst_nb import glue\nglue('peak', float('nan'), display=False)", False),
    ("from myst_nb import glue\nglue('peak', 0.25, display=False)", True),
]


BUILD_BOOK = [sys.executable, str(ROOT / "tools" / "build_book.py"), "--jobs", "1", "--root"]


@pytest.fixture(scope="module")
def tiny_builds(tmp_path_factory):
    """Build the throw-away books of CELLS as ``make book`` does (tools/build_book.py), and the
    failing one also as ``make chapter`` does (jupyter-book itself), two builds at a time (each
    is mostly start-up: Sphinx and one kernel); return each build's (exit code, log)."""
    from concurrent.futures import ThreadPoolExecutor

    jobs = [(i, cell, "book") for i, (cell, _) in enumerate(CELLS)] + [(1, CELLS[1][0], "chapter")]

    # the books are written here, in one thread: tmp_path_factory is not thread-safe (two first
    # calls of mktemp from two threads can each create a base folder and fail the other's check)
    books = {(i, how): tiny_book(tmp_path_factory.mktemp(f"tiny{i}{how}"), cell)
             for i, cell, how in jobs}

    def build(key):
        book, how = books[key], key[1]
        cmd = BUILD_BOOK + [str(book), *FLAGS[1:]] if how == "book" else [JB, "build", str(book), *FLAGS]
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
        return key, (proc.returncode, proc.stdout[-3000:] + proc.stderr[-3000:])

    with ThreadPoolExecutor(max_workers=2) as pool:
        return dict(pool.map(build, books))


@pytest.mark.parametrize("i", range(len(CELLS)), ids=[c for c, _ in CELLS])
def test_a_raising_cell_fails_the_build(tiny_builds, i):
    """With this config a cell that raises makes the build exit non-zero (and a clean one does
    not), so a broken chapter cannot hide in a report file."""
    rc, log = tiny_builds[(i, "book")]
    assert (rc == 0) == CELLS[i][1], log


def test_a_raising_cell_fails_a_plain_jupyter_book_build(tiny_builds):
    """The same rule for ``jupyter-book build`` with the project's config (``make chapter``)."""
    rc, log = tiny_builds[(1, "chapter")]
    assert rc != 0, log


def pipelined_book(tmp_path: Path, slow_cell: str) -> Path:
    """A throw-away book of six text pages (Sphinx reads in parallel from six pages on) and two
    notebooks: ``slow`` starts first and ends last, ``fast`` ends first."""
    tiny_book(tmp_path, "x = 1")
    (tmp_path / "book" / "page.md").write_text("# A page\n\nText.\n")
    text = [f"text{i}" for i in range(5)]
    for name in text:
        (tmp_path / "book" / f"{name}.md").write_text(f"# {name}\n\nSome text.\n")
    for name, cell in (("slow", slow_cell), ("fast", "y = 2")):
        (tmp_path / "book" / f"{name}.md").write_text(
            HEADER + f"\n# {name}\n\n```{{code-cell}} ipython3\n{cell}\n```\n")
    files = ["book/slow", "book/fast", *(f"book/{n}" for n in text)]
    (tmp_path / "_toc.yml").write_text("format: jb-book\nroot: book/page\nchapters:\n"
                                       + "".join(f"- file: {f}\n" for f in files))
    return tmp_path


def test_pages_are_read_while_the_notebooks_execute(tmp_path):
    """The Sphinx phase starts with the kernels and reads each notebook page as its notebook
    arrives: the page that finishes first is read first, both come from the build's execution,
    and the text pages are read before either."""
    book = pipelined_book(tmp_path, "import time\ntime.sleep(8)")
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "build_book.py"), "--jobs", "2",
                           "--root", str(book), *FLAGS[1:]], capture_output=True, text=True,
                          timeout=600)
    log = proc.stdout + proc.stderr
    assert proc.returncode == 0, log[-4000:]
    plain = re.sub(r"\x1b\[[0-9;]*m", "", log)
    read = re.findall(r"reading sources\.\.\. \[\s*\d+%\] (\S+)", plain)
    assert read.index("book/fast") < read.index("book/slow"), read
    assert all(read.index(d) < read.index("book/fast") for d in read if "text" in d or "page" in d), read
    assert log.count("Using cached notebook") == 2, log[-4000:]


def test_a_notebook_that_fails_while_sphinx_reads_stops_the_build(tmp_path):
    """A notebook that raises after the Sphinx phase has started: the build exits non-zero with
    the traceback, and the Sphinx phase is stopped (the build does not hang)."""
    book = pipelined_book(tmp_path, "import time\ntime.sleep(4)\nraise RuntimeError('late boom')")
    t = time.perf_counter()
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "build_book.py"), "--jobs", "2",
                           "--root", str(book), *FLAGS[1:]], capture_output=True, text=True,
                          timeout=600)
    log = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "late boom" in log, log[-4000:]
    assert not (book / "_build" / "html" / "book" / "fast.html").exists()
    assert time.perf_counter() - t < 120


def test_config_makes_the_build_a_real_test():
    cfg = yaml.safe_load((ROOT / "_config.yml").read_text())
    assert cfg["execute"]["execute_notebooks"] == "force"
    assert cfg["execute"]["raise_on_error"] is True
    assert cfg["execute"]["allow_errors"] is False
    assert cfg["repository"]["branch"] == "main"
    for pattern in (".venv/*", "src/*", "tests/*"):
        assert pattern in cfg["exclude_patterns"]
    assert cfg["bibtex_bibfiles"] == ["book/references.bib"]
    n_bib = sum("{bibliography}" in p.read_text() for p in (ROOT / "book").glob("*.md"))
    assert n_bib == 1


def test_the_book_builds_from_scratch():
    """Clean build of the whole book (as ``make book``); every page of the table of contents and
    every figure is produced; the later HTML tests (tests/test_chapters.py,
    tests/test_offline_math.py) judge this one build."""
    shutil.rmtree(ROOT / "_build", ignore_errors=True)
    # as make book: the notebooks in parallel, then jupyter-book from them (tools/build_book.py
    # fails when a page was not taken from that execution)
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "build_book.py"), *FLAGS[1:]],
                          capture_output=True, text=True, timeout=3600)
    log = proc.stdout + proc.stderr
    assert proc.returncode == 0, log[-6000:]
    assert not re.search(r"\bWARNING\b(?!.*Kernel is running over TCP)", "\n".join(
        line for line in log.splitlines() if "Kernel is running over TCP" not in line)), log[-6000:]
    html = ROOT / "_build" / "html"
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    for f in toc_files(toc):
        page = html / (f + ".html")
        assert page.exists(), f"missing page {page}"
        text = page.read_text()
        assert "Traceback" not in text, f"traceback rendered in {page}"
    chapters = [f for f in toc_files(toc) if (ROOT / (f + ".md")).read_text().count("{glue:figure}")]
    for f in chapters:
        n_fig = (ROOT / (f + ".md")).read_text().count("{glue:figure}")
        n_img = (html / (f + ".html")).read_text().count("<img")
        assert n_img >= n_fig, f"{f}: {n_fig} figures declared, {n_img} images rendered"
    # the Build times page shows the times the build measured: one row per notebook page, with
    # the wall and kernel CPU time of that page's execution in tools/build_book.py
    import json

    from bs4 import BeautifulSoup

    measured = json.loads((ROOT / "_build" / "notebook_times.json").read_text())
    soup = BeautifulSoup((html / "book" / "build_times.html").read_text(), "html.parser")
    cells = [[c.get_text(" ").strip() for c in tr.find_all(["td", "th"])] for tr in soup.find_all("tr")]
    # every page but the Build times page itself, which runs once the others' record is written
    names = {p.removeprefix("book/").removesuffix(".md"): p for p in measured["pages"]
             if p != "book/build_times.md"}
    rows = {c[0]: c[1:] for c in cells if c and c[0] in names}
    assert set(rows) == set(names), rows
    for page, (wall, cpu, share) in rows.items():
        assert float(wall) == pytest.approx(measured["pages"][names[page]], abs=0.051), page
        assert float(cpu) == pytest.approx(measured["cpu_s"][names[page]], abs=0.051), page
