"""Sphinx extension of the book (listed in ``_config.yml``).

* Marks the process as a book build: Jupyter kernels started by myst-nb inherit the environment,
  so :func:`slidercrank.presentation.glue.in_book_build` is true inside the book's notebooks and
  :func:`~slidercrank.presentation.glue.glue_figure` does not display a figure a second time.
* Registers the pybtex style ``authoryear``: the bibliography is labelled and sorted by author and
  year ("Neubauer, 1963", "Ansari and Khan, 1986"), matching the author-year citations in the text
  (``bibtex_reference_style: author_year``), instead of the default alpha labels ("Neu63").
* Declares two extensions that Jupyter Book loads, ``sphinx_jupyterbook_latex`` and
  ``sphinx_multitoc_numbering``, safe for parallel reading (their ``setup`` returns no metadata,
  which Sphinx reads as "unknown": a warning, an error under ``-W``, and a serial read).  Both keep
  no state in the build environment: the first adds node classes and LaTeX-only transforms, the
  second replaces the section numbering that Sphinx runs once, after all documents are read
  and merged.  So Sphinx can read (its own parallel read) and write the pages on every core.
* Adds ``book/_static/vendor`` (the pinned MathJax that ``mathjax_path`` in ``_config.yml`` points
  at) to ``html_static_path`` when the folder exists, so it is copied into ``_build/html/_static``;
  a throw-away book without it still builds (its pages then have no typeset math).
* In a parallel build, imports the package's modules in the main process before the pages are
  read: when Sphinx forks its readers from it (its own parallel read), autodoc's imports (about
  2 s, most of the API pages' reading time) are paid once instead of once per reader (myst-nb's
  execution cache is imported there already, when it opens the cache).
* Balances the parallel read and write: Sphinx cuts the sorted page names into equal-length
  chunks, which put every heavy API page (the autodoc of dozens of modules) into the first
  chunk, handled by one process while the other idles.  The chunks are instead filled heaviest page
  first into the lightest chunk (weight: the page's source, plus the source of each module it
  documents), and handed out heaviest chunk first.  Which process reads a page changes nothing
  in what it produces.
* Numbers the figures from the doctrees still in memory after a serial read (Sphinx unpickles
  every page's doctree again only to walk it: about 1 s between the last read and the first
  write).
* Writes the pages with as many writer processes as ``-j`` (Sphinx's own parallel write uses one
  fewer: its main process resolves the doctrees that the writers render, a lighter share).
* Reads the pages while the build still executes notebooks.  ``tools/build_book.py`` starts the
  Sphinx phase together with the kernels and records in a folder (:data:`PAGES_READY_ENV`) which
  pages' notebooks are in the execution cache.  A page waiting for its notebook is not read
  before the notebook is there (``source-read`` waits for it, and stops the build if the notebook
  failed or the build process is gone).  The Sphinx process reads the other pages first, then
  each awaited page as its notebook arrives, so it never sits waiting while a finished page could
  be read; it reads them itself, not in forked readers (the kernels keep the cores busy, and a
  serial read costs less CPU), and writes them in parallel.  What is read is the same notebook
  the sequential build would read: the cache entry the build wrote.
"""
from __future__ import annotations

import functools
import importlib.util
import json
import os
import re
import time
from pathlib import Path

from ._env import BOOK_BUILD_ENV, PAGES_READY_ENV

__all__: list[str] = []


def _label_styles():
    from pybtex.style.formatting.unsrt import Style as Unsrt
    from pybtex.style.labels import BaseLabelStyle

    class AuthorYearLabels(BaseLabelStyle):
        def format_labels(self, sorted_entries):
            seen: dict[str, int] = {}
            for entry in sorted_entries:
                people = entry.persons.get("author") or entry.persons.get("editor") or []
                names = [" ".join(p.last_names) for p in people]
                if len(names) > 2:
                    who = f"{names[0]} et al."
                elif len(names) == 2:
                    who = f"{names[0]} and {names[1]}"
                else:
                    who = names[0] if names else entry.key
                label = f"{who}, {entry.fields.get('year', 'n.d.')}"
                n = seen.get(label, 0)
                seen[label] = n + 1
                yield label if n == 0 else f"{label}{'abcdefghij'[n]}"

    class AuthorYear(Unsrt):
        default_label_style = AuthorYearLabels
        default_sorting_style = "author_year_title"

    return AuthorYear


VENDOR = Path("book") / "_static" / "vendor"


def _add_vendor_static(app, config):
    vendor = Path(app.confdir) / VENDOR
    paths = list(config.html_static_path)
    if vendor.is_dir() and str(vendor) not in paths and VENDOR.as_posix() not in paths:
        config.html_static_path = paths + [str(vendor)]


#: Extensions loaded by Jupyter Book that keep no environment state but declare nothing.
PARALLEL_SAFE = ("sphinx_jupyterbook_latex", "sphinx_multitoc_numbering")


def _declare_parallel_safe(app):
    # at builder-inited every extension is loaded (some load after this one)
    for name in PARALLEL_SAFE:
        ext = app.extensions.get(name)
        if ext is not None and ext.parallel_read_safe is None:
            ext.parallel_read_safe = True


def _preload(app):
    if app.parallel > 1:
        from .._modules import import_all

        import_all()


_AUTOMODULE = re.compile(r"^\s*\.\. automodule:: (\S+)", re.M)
#: autodoc's cost per byte of a documented module's source, relative to a byte of page source
#: (measured: the API page of 25 rod modules reads in about as long as ten chapter pages)
AUTODOC_WEIGHT = 4


def _weight(app, docname: str) -> int:
    try:
        text = Path(app.env.doc2path(docname)).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return 0
    w = len(text)
    for mod in _AUTOMODULE.findall(text):
        try:
            origin = importlib.util.find_spec(mod).origin
            w += AUTODOC_WEIGHT * os.path.getsize(origin)
        except (ImportError, AttributeError, TypeError, ValueError, OSError):
            pass
    return w


def balanced_chunks(weights: dict[str, int], n_chunks: int) -> list[list[str]]:
    """``weights`` (page -> weight) dealt heaviest first into the lightest of ``n_chunks``
    chunks (longest-processing-time scheduling); the chunks heaviest first, empty ones dropped."""
    bins: list[list] = [[0, i, []] for i in range(max(1, n_chunks))]
    for name in sorted(weights, key=lambda d: (-weights[d], d)):
        b = min(bins, key=lambda x: (x[0], x[1]))
        b[0] += weights[name]
        b[2].append(name)
    return [b[2] for b in sorted(bins, key=lambda x: (-x[0], x[1])) if b[2]]


def _balance_chunks(app):
    if app.parallel <= 1:
        return
    import sphinx.builders as builders

    original = builders.make_chunks

    def make_chunks(arguments, nproc, maxbatch=10):
        chunks = original(arguments, nproc, maxbatch)
        if not all(isinstance(a, str) for a in arguments) or len(chunks) < 2:
            return chunks
        return balanced_chunks({d: _weight(app, d) for d in arguments}, len(chunks))

    builders.make_chunks = make_chunks


#: seconds between two looks at the build's record of executed pages
POLL_S = 0.05


class PagesReady:
    """The build's record of which pages' notebooks have been executed into the cache.

    ``folder`` holds ``awaited.json`` (``{"pages": [docname, ...], "pid": build process id}``,
    written by :meth:`record` before the Sphinx phase starts) and, as each notebook is cached,
    ``<docname>.done`` (or ``<docname>.failed``), written by :meth:`mark`."""

    @classmethod
    def record(cls, folder, pages, pid: int) -> "PagesReady":
        """Start a record in the new folder ``folder``: the Sphinx phase awaits ``pages``
        (docnames) from the build process ``pid``."""
        folder = Path(folder)
        folder.mkdir()
        (folder / "awaited.json").write_text(json.dumps({"pages": list(pages), "pid": pid}))
        return cls(folder)

    def mark(self, docname: str, state: str) -> None:
        """Record that ``docname``'s notebook is in the cache ("done") or has "failed"."""
        if state not in ("done", "failed"):
            raise ValueError(f"state must be 'done' or 'failed', got {state!r}")
        marker = self.folder / f"{docname}.{state}"
        marker.parent.mkdir(parents=True, exist_ok=True)
        marker.touch()

    def __init__(self, folder):
        self.folder = Path(folder)
        try:
            info = json.loads((self.folder / "awaited.json").read_text())
            self.pages = [str(p) for p in info["pages"]]
            self.pid = int(info["pid"])
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise ValueError(f"{PAGES_READY_ENV}={folder}: no readable awaited.json ({exc})") from None

    def state(self, docname: str) -> str | None:
        """"done", "failed", or None while the page's notebook is still executing."""
        for state in ("done", "failed"):
            if (self.folder / f"{docname}.{state}").exists():
                return state
        return None

    def check_build(self) -> None:
        """Raise if the build process that writes the record has ended."""
        try:
            os.kill(self.pid, 0)
        except ProcessLookupError:
            raise RuntimeError(f"the build process {self.pid} ended before its pages were executed") from None
        except PermissionError:
            pass

    def arrivals(self, docnames):
        """Yield ``(docname, state)`` for each of ``docnames`` as its notebook is marked, in the
        order the marks appear; raise if the build process ends first."""
        pending = list(docnames)
        while pending:
            arrived = [(d, s) for d in pending if (s := self.state(d)) is not None]
            if not arrived:
                self.check_build()
                time.sleep(POLL_S)
            for docname, state in arrived:
                pending.remove(docname)
                yield docname, state

    def wait(self, docname: str) -> None:
        """Return once ``docname``'s notebook is in the cache; raise if it failed."""
        ((_, state),) = self.arrivals([docname])
        if state == "failed":
            raise RuntimeError(f"{docname}: its notebook raised in the build (the traceback is in "
                               "the build's output)")


def pages_ready():
    """The build's :class:`PagesReady`, or None outside a build that executes while Sphinx reads."""
    folder = os.environ.get(PAGES_READY_ENV)
    return _pages_ready(folder) if folder else None


@functools.lru_cache(maxsize=1)
def _pages_ready(folder: str) -> PagesReady:
    # read once per process (the readers fork from the Sphinx process that read it): the list of
    # pages and the build's pid do not change; the marks are looked up afresh by ``state``
    return PagesReady(folder)


def _wait_for_notebook(app, docname, source):
    ready = pages_ready()
    if ready is not None and docname in ready.pages:
        from sphinx.errors import ExtensionError

        try:
            ready.wait(docname)
        except RuntimeError as exc:
            raise ExtensionError(str(exc)) from None


def _read_as_ready(builder, docnames: list[str]) -> None:
    """Sphinx's read, in the order the notebooks arrive, in the Sphinx process itself: the pages
    that wait for none first, then each awaited page as soon as its notebook is cached."""
    from sphinx.locale import __
    from sphinx.util import logging
    from sphinx.util.display import status_iterator

    ready = pages_ready()
    names = set(docnames)
    awaited = [d for d in ready.pages if d in names]          # in the order the build starts them
    now = sorted(names.difference(awaited))

    def arrivals():
        yield from now
        # a failed page is read too: its source-read stops the build with the reason
        for docname, _ in ready.arrivals(awaited):
            yield docname

    for docname in status_iterator(arrivals(), __("reading sources... "), "purple", len(names),
                                   builder.app.verbosity):
        builder.events.emit("env-purge-doc", builder.env, docname)
        builder.env.clear_doc(docname)
        builder.read_doc(docname)
    logging.getLogger(__name__).info("")


def _read_pages_as_ready(app):
    if pages_ready() is None:
        return
    # serial even with -j: the kernels keep the cores busy while the pages are read, and forked
    # readers cost CPU that a serial read does not (each reader's environment pickled back and
    # merged, its doctrees unpickled again to be written; measured on two cores with every
    # notebook cached: 25.8 s of CPU against 33.7 s for the same Sphinx phase, 22.5 s of wall
    # against 24.4 s)
    builder = app.builder
    builder._read_serial = lambda docnames: _read_as_ready(builder, docnames)
    builder._read_parallel = lambda docnames, nproc: _read_as_ready(builder, docnames)


def _number_figures_from_memory(app):
    # Sphinx numbers the figures after the read by unpickling every page's doctree only to walk
    # it (about 1 s, serial, between the last page read and the first page written); a page read
    # in this process is still in memory, waiting to be written, and the walk only looks at it
    from sphinx.environment.collectors.toctree import TocTreeCollector

    original = TocTreeCollector.assign_figure_numbers
    if getattr(original, "_from_memory", False):
        return

    def assign_figure_numbers(self, env):
        in_memory = getattr(env, "_write_doc_doctree_cache", None)
        if not in_memory or "get_doctree" in vars(env):
            return original(self, env)
        stored = env.get_doctree
        env.get_doctree = lambda docname: (in_memory[docname] if docname in in_memory
                                           else stored(docname))
        try:
            return original(self, env)
        finally:
            del env.get_doctree

    assign_figure_numbers._from_memory = True
    assign_figure_numbers.__wrapped__ = original
    TocTreeCollector.assign_figure_numbers = assign_figure_numbers


def _write_on_every_process(app):
    # Sphinx writes with -j minus one processes, the main process resolving each page's doctree
    # meanwhile; that leaves one of two cores to the main process's lighter share (measured on
    # two cores, alternating, same cache: write phase 15.2 / 12.8 / 10.8 s with one writer,
    # 11.1 / 9.8 / 13.5 s with two: a small gain on a noisy machine)
    builder = app.builder
    if app.parallel <= 1 or not hasattr(builder, "_write_parallel"):
        return
    write = builder._write_parallel
    builder._write_parallel = lambda docnames, nproc: write(docnames, nproc + 1)


def setup(app):
    os.environ[BOOK_BUILD_ENV] = "1"
    app.connect("builder-inited", _declare_parallel_safe)
    app.connect("builder-inited", _preload)
    app.connect("builder-inited", _balance_chunks)
    app.connect("builder-inited", _read_pages_as_ready)
    app.connect("builder-inited", _write_on_every_process)
    app.connect("builder-inited", _number_figures_from_memory)
    app.connect("source-read", _wait_for_notebook)
    app.connect("config-inited", _add_vendor_static)
    from pybtex.plugin import register_plugin

    register_plugin("pybtex.style.formatting", "authoryear", _label_styles(), force=True)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
