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
  and merged.  So ``tools/build_book.py`` can read and write the pages on every core.
* Adds ``book/_static/vendor`` (the pinned MathJax that ``mathjax_path`` in ``_config.yml`` points
  at) to ``html_static_path`` when the folder exists, so it is copied into ``_build/html/_static``;
  a throw-away book without it still builds (its pages then have no typeset math).
"""
from __future__ import annotations

import os
from pathlib import Path

from .glue import BOOK_BUILD_ENV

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


def setup(app):
    os.environ[BOOK_BUILD_ENV] = "1"
    app.connect("builder-inited", _declare_parallel_safe)
    app.connect("config-inited", _add_vendor_static)
    from pybtex.plugin import register_plugin

    register_plugin("pybtex.style.formatting", "authoryear", _label_styles(), force=True)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
