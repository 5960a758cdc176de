"""Build the whole book from scratch on every core: the notebooks in parallel, Sphinx beside them.

Usage: python tools/build_book.py [--jobs N] [--root DIR] [jupyter-book flags, default -W -n --keep-going]

``--root`` builds another book with the same machinery (the throw-away books of tests/test_book.py);
the default is this repository.

Jupyter Book executes the notebooks one after another while Sphinx reads them, so a clean build
uses one core.  This script (``make book``) runs the same work as two concurrent parts:

1. every page of the table of contents that has code cells is executed from scratch, ``--jobs``
   kernels at a time (default: the number of cores), longest page first (list scheduling, the
   order of :data:`ORDER`), each kernel in ``book/`` with the book build's environment, exactly as
   myst-nb runs it; each executed notebook and its measured wall time (kernel start included) go
   into a fresh jupyter-cache in ``_build/.jupyter_cache``, and the page is then marked done in
   ``_build/.pages`` (:data:`READY`);
2. ``jupyter-book build`` starts at the same time, in a forked child, with the project's
   ``_config.yml`` except ``execute_notebooks: cache`` pointing at that cache (a generated copy in
   ``_build/_config_book.yml``), writing the pages with ``--jobs`` processes.  Its own process
   reads the pages without code while the first kernels run, and each notebook page once it is
   marked done (the book's Sphinx extension, ``slidercrank.presentation._sphinx``, waits for
   it), so Sphinx takes each page's outputs from part 1 and the *Build times* page shows the
   times measured there.  Its output goes to ``_build/sphinx.log`` and is shown once the
   notebooks are done.

A cell that raises stops the build with the traceback and a non-zero exit (the Sphinx part is
stopped, nothing is built); the kernel rules of the venv (RuntimeWarning is an error, glue refuses
NaN: ``slidercrank._kernel``) hold because the kernels are the venv's.  A page whose cached
notebook Sphinx could not match would be executed again by Sphinx (correct, but serial): the
script checks afterwards that every page came from part 1 and fails otherwise.
"""
from __future__ import annotations

import json
import os
import sys
import time
import traceback
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
#: thread-count variables of the BLAS libraries numpy and scipy may use
BLAS_THREADS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
BUILD = ROOT / "_build"
CACHE = BUILD / ".jupyter_cache"
CONFIG = BUILD / "_config_book.yml"
#: the record of executed pages that the Sphinx part reads (presentation._env.PAGES_READY_ENV)
READY = BUILD / ".pages"
SPHINX_LOG = BUILD / "sphinx.log"


def set_root(root: Path) -> None:
    """Build the book in ``root`` (its ``_toc.yml``, ``_config.yml``, ``_build/``)."""
    global ROOT, BUILD, CACHE, CONFIG, READY, SPHINX_LOG
    ROOT = Path(root).resolve()
    BUILD = ROOT / "_build"
    CACHE = BUILD / ".jupyter_cache"
    CONFIG = BUILD / "_config_book.yml"
    READY = BUILD / ".pages"
    SPHINX_LOG = BUILD / "sphinx.log"

#: Pages in the order they are started: longest first (execution times of a clean build on the
#: 2-core development machine), the pages that only gather shared results last; a page not
#: listed here starts first (its time is unknown).
ORDER = [
    "book/multibody",
    "book/pendulum_forced",
    "book/stability",
    "book/finite_differences",
    "book/pendulum_free",
    "book/pendulum_bifurcations",
    "book/kinematics",
    "book/pde_check",
    "book/modal_response",
    "book/elastic_rod",
    "book/related_work",
    # last: they read what the chapters above computed (the accuracy study of multibody, every
    # chapter's scorecard rows) from the build's shared cache
    "book/synthesis",
    "book/intro",
    "book/scorecard",
]


#: Pages executed after all the others: they read the build's record of them
#: (``_build/notebook_times.json``).
LAST = ("book/build_times",)


def toc_files(toc: dict) -> list[str]:
    files = [toc["root"]]
    for part in toc.get("parts", [{"chapters": toc.get("chapters", [])}]):
        for ch in part.get("chapters", []):
            files.append(ch["file"])
            files.extend(s["file"] for s in ch.get("sections", []))
    return files


def read_notebook(path: Path):
    from myst_nb.core.read import read_myst_markdown_notebook

    return read_myst_markdown_notebook(path.read_text(), path=str(path))


def notebooks() -> list[Path]:
    """The table of contents' pages that are notebooks with code cells, in start order."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    pages = []
    for f in toc_files(toc):
        p = ROOT / (f + ".md")
        if p.exists() and p.read_text().startswith("---") and "```{code-cell}" in p.read_text():
            pages.append(f)
    rank = {f: i for i, f in enumerate(ORDER)}
    pages.sort(key=lambda f: rank.get(f, -1))
    return [ROOT / (f + ".md") for f in pages]


def execute(path: str, timeout: int, zygote: str | None = None
            ) -> tuple[str, float, float, str | None, str | None]:
    """Execute one page as myst-nb does (kernel in its folder); return (path, wall seconds, CPU
    seconds of the kernel, notebook, error).  With ``zygote`` (a socket path) the kernel is
    forked by the zygote of ``tools/kernel_zygote.py`` instead of started from scratch."""
    import nbformat
    from jupyter_cache.executors.utils import single_nb_execution

    p = Path(path)
    nb = read_notebook(p)
    kw, forked = {}, []
    if zygote is not None:
        import kernel_zygote

        kernel_zygote.wait_for(zygote)
        kw["kernel_manager_class"] = kernel_zygote.kernel_manager_class(zygote, forked)
    before = os.times()
    result = single_nb_execution(nb, cwd=str(p.parent), timeout=timeout, allow_errors=False,
                                 meta_override=True, **kw)
    after = os.times()
    # the kernel is a child of this worker, waited for at shutdown: its CPU time, independent of
    # what else the machine runs (the wall time is not); a forked kernel is the zygote's child,
    # which reports its CPU time when it reaps it
    cpu = (after.children_user - before.children_user) + (after.children_system - before.children_system)
    for proc in forked:
        proc.wait(timeout=30)
        cpu += proc.cpu_s
    if result.err is not None:
        return path, result.time, cpu, None, result.exc_string or repr(result.err)
    return path, result.time, cpu, nbformat.writes(nb), None


def _collect(futures, cache, ready, times, cpus, failed, t0) -> None:
    """Store each executed page in the cache as it finishes (its time, its CPU), and mark it in
    ``ready`` (``presentation._sphinx.PagesReady``) for the Sphinx phase."""
    import nbformat
    from jupyter_cache.base import CacheBundleIn

    for fut in as_completed(futures):
        try:
            path, secs, cpu, text, err = fut.result()
        except Exception:                      # the executor itself broke
            failed.append(("?", traceback.format_exc()))
            continue
        rel = Path(path).relative_to(ROOT).as_posix()
        if err is not None:
            failed.append((rel, err))
            ready.mark(docname(Path(path)), "failed")
            print(f"  FAILED {rel} after {secs:.1f} s", flush=True)
            continue
        times[rel] = secs
        cpus[rel] = cpu
        nb = nbformat.reads(text, as_version=4)
        cache.cache_notebook_bundle(CacheBundleIn(nb, path, data={"execution_seconds": secs}),
                                    check_validity=False, overwrite=True)
        ready.mark(docname(Path(path)), "done")
        print(f"  {secs:6.1f} s  {rel}  (kernel CPU {cpu:.1f} s; at {time.perf_counter() - t0:.0f} s)",
              flush=True)


def write_config() -> None:
    cfg = yaml.safe_load((ROOT / "_config.yml").read_text())
    cfg.setdefault("execute", {})
    cfg["execute"]["execute_notebooks"] = "cache"
    cfg["execute"]["cache"] = str(CACHE)
    CONFIG.write_text("# generated by tools/build_book.py from _config.yml: outputs of part 1\n"
                      + yaml.safe_dump(cfg, sort_keys=False))


def jupyter_book(jobs: int, args: list[str]) -> None:
    """``jupyter-book ARGS`` with Sphinx running ``jobs`` processes."""
    import functools

    import jupyter_book.sphinx
    from jupyter_book.cli.main import main as jb_main

    jupyter_book.sphinx.build_sphinx = functools.partial(jupyter_book.sphinx.build_sphinx, jobs=jobs)
    sys.argv = ["jupyter-book", *args]
    jb_main()


def _fork(func, args, log: Path) -> int:
    """Start ``func(*args)`` in a forked child, in a process group of its own, whose stdout and
    stderr go to the file ``log``; return its process id (its exit status: a SystemExit code, 1
    on an exception)."""
    import io
    import threading

    if threading.active_count() != 1:
        raise RuntimeError("build_book: a thread is running; the Sphinx phase cannot be forked")
    sys.stdout.flush()
    sys.stderr.flush()
    out = os.open(log, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    pid = os.fork()
    if pid == 0:                     # the child: Sphinx
        import kernel_zygote

        def run():
            os.setpgid(0, 0)
            os.dup2(out, 1)
            os.dup2(out, 2)
            os.close(out)
            sys.stdout = io.TextIOWrapper(io.FileIO(1, "w", closefd=False), line_buffering=True)
            sys.stderr = sys.stdout
            func(*args)

        kernel_zygote.exit_with(run)
    os.close(out)
    return pid


def _follow(pid: int, log: Path, echo) -> int:
    """Pass each line of ``log`` to ``echo`` as the child ``pid`` writes it; its exit code."""
    with open(log, "rb") as f:
        rest, status = b"", None
        while True:
            data = f.read()
            if data:
                *lines, rest = (rest + data).split(b"\n")
                for line in lines:
                    echo(line.decode(errors="replace") + "\n")
                continue
            if status is not None:   # exited, and everything it wrote has been read
                if rest:
                    echo(rest.decode(errors="replace"))
                return os.waitstatus_to_exitcode(status)
            done, st = os.waitpid(pid, os.WNOHANG)
            if done:
                status = st
            else:
                time.sleep(0.05)


def _stop(pid: int) -> None:
    """End the forked Sphinx phase and its readers (its process group)."""
    import signal

    try:
        os.killpg(pid, signal.SIGTERM)
    except ProcessLookupError:
        pass
    os.waitpid(pid, 0)


def docname(path: Path) -> str:
    """Sphinx's name of the page ``path``."""
    return path.relative_to(ROOT).with_suffix("").as_posix()


def main(argv: list[str]) -> int:
    jobs = os.cpu_count() or 1
    if "--jobs" in argv:
        i = argv.index("--jobs")
        jobs = int(argv[i + 1])
        del argv[i:i + 2]
    if jobs < 1:
        print(f"--jobs must be at least 1, got {jobs}")
        return 2
    if "--root" in argv:
        i = argv.index("--root")
        set_root(Path(argv[i + 1]))
        del argv[i:i + 2]
        if not (ROOT / "_toc.yml").exists():
            print(f"--root: no _toc.yml in {ROOT}")
            return 2
    flags = argv or ["-W", "-n", "--keep-going"]
    if CACHE.exists():
        print(f"{CACHE} exists: start from a clean _build (make book removes it)")
        return 2
    BUILD.mkdir(exist_ok=True)
    cfg = yaml.safe_load((ROOT / "_config.yml").read_text())
    timeout = int(cfg.get("execute", {}).get("timeout", 600))

    # the kernels inherit this: presentation.glue.in_book_build() (as under presentation._sphinx)
    from slidercrank.presentation._env import BOOK_BUILD_ENV, PAGES_READY_ENV
    os.environ[BOOK_BUILD_ENV] = "1"
    # ``jobs`` kernels already share the cores: BLAS threads of their own would only oversubscribe
    # them (measured: the stability page 22.4 -> 17.1 s CPU with one thread), and one thread per
    # kernel makes the arithmetic independent of the machine's core count
    for var in BLAS_THREADS:
        os.environ.setdefault(var, "1")

    pages = notebooks()
    last = [p for p in pages if docname(p) in LAST]
    pages = [p for p in pages if p not in last]
    t0 = time.perf_counter()
    # kernels forked from one process that imported the libraries once (tools/kernel_zygote.py)
    import kernel_zygote

    kernel_zygote.skip_unused()          # before nbformat is imported here (and in the Sphinx phase)
    zygote = None
    if kernel_zygote.enabled() and len(pages) > 1:
        zygote = kernel_zygote.Zygote()
        zygote.start()
    import nbformat  # noqa: F401  (the workers fork from here: one import for all)
    from jupyter_cache import get_cache
    from jupyter_cache.executors.utils import single_nb_execution  # noqa: F401

    from slidercrank.presentation._sphinx import PagesReady

    cache = get_cache(str(CACHE))
    cache.list_cache_records()       # creates the database before the Sphinx phase opens it
    cache.db.dispose()               # no database connection crosses the fork

    # the Sphinx phase starts now, in a child that imports jupyter-book, Sphinx and the package
    # while the zygote imports; it reads each page once the page's notebook is cached, which this
    # process records in READY (presentation._sphinx)
    write_config()
    ready = PagesReady.record(READY, [docname(p) for p in pages + last], os.getpid())
    args = ["build", str(ROOT), "--all", "--config", str(CONFIG), *flags]
    print(f"build_book: jupyter-book {' '.join(args)}  (Sphinx on {jobs} processes, from now on;"
          f" its output follows the notebooks')", flush=True)
    os.environ[PAGES_READY_ENV] = str(READY)
    c1 = os.times()
    sphinx = _fork(jupyter_book, (jobs, args), SPHINX_LOG)
    del os.environ[PAGES_READY_ENV]

    times: dict[str, float] = {}
    cpus: dict[str, float] = {}
    failed = []
    print(f"build_book: executing {len(pages) + len(last)} notebooks, {jobs} at a time"
          + (", kernels forked from a preloaded process" if zygote else ""), flush=True)
    try:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            futures = [pool.submit(execute, str(p), timeout, zygote.sock if zygote else None)
                       for p in pages]
            _collect(futures, cache, ready, times, cpus, failed, t0)
            zcpu = zygote.wait_ready().get("cpu_s", 0.0) if zygote else 0.0
            record = BUILD / "notebook_times.json"

            def write_record():
                record.write_text(json.dumps({"wall_s": time.perf_counter() - t0, "jobs": jobs,
                                              "pages": times, "cpu_s": cpus, "zygote_cpu_s": zcpu},
                                             indent=1))

            # the pages that report on the others run once the others are done
            if last and not failed:
                write_record()
                _collect([pool.submit(execute, str(p), timeout, zygote.sock if zygote else None)
                          for p in last], cache, ready, times, cpus, failed, t0)
    except BaseException:
        _stop(sphinx)
        raise
    finally:
        if zygote:
            zygote.stop()
    wall = time.perf_counter() - t0
    for rel, err in failed:
        print(f"\n--- {rel} raised ---\n{err}")
    if failed:
        _stop(sphinx)
        print(f"build_book: {len(failed)} notebook(s) failed; the book is not built")
        return 1
    print(f"build_book: notebooks {sum(times.values()):.1f} s of kernel time"
          f" ({sum(cpus.values()):.1f} s CPU"
          + (f", plus {zcpu:.1f} s for the zygote's imports" if zygote else "")
          + f") in {wall:.1f} s wall", flush=True)
    write_record()
    pages += last

    hits = 0

    def echo(line: str) -> None:
        nonlocal hits
        sys.stdout.write(line)
        hits += "Using cached notebook" in line

    rc = _follow(sphinx, SPHINX_LOG, echo)
    sys.stdout.flush()
    c2 = os.times()
    # every process of the build is a reaped descendant by now: the kernels (reaped by the zygote
    # or by their workers), the zygote, the workers and the Sphinx phase
    children = (c2.children_user - c1.children_user) + (c2.children_system - c1.children_system)
    print(f"build_book: Sphinx done {time.perf_counter() - t0:.1f} s from the start,"
          f" {time.perf_counter() - t0 - wall:.1f} s after the last notebook (Sphinx and the"
          f" notebook workers: {children - sum(cpus.values()) - zcpu:.1f} s CPU)", flush=True)
    if rc != 0:
        return rc
    # every page must have come from part 1: a miss means Sphinx executed it again, serially
    if hits != len(pages) or len(cache.list_cache_records()) != len(pages):
        print(f"build_book: {hits} of {len(pages)} pages came from the parallel execution"
              f" ({len(cache.list_cache_records())} cached notebooks): Sphinx executed the rest")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
