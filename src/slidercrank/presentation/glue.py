"""Glue numbers, text and figures into the book, and show figures when a chapter runs as a notebook.

Every number quoted in a chapter's prose is glued here and cited with a ``{glue:text}`` role (the
glue name, optionally followed by a format such as ``:.3f``); every figure is glued with
:func:`glue_figure` and placed with a ``{glue:figure}`` directive.

* :func:`glue_number` refuses what is not a finite real number (NaN, inf, bool, complex,
  strings, arrays of more than one element): a glued NaN would print "nan" in the prose.
* :func:`glue_figure` stores the figure as a 2x PNG (sharp on high-DPI screens, shown at its
  nominal size) and closes it.  When the chapter is opened as a notebook (JupyterLab, VS Code,
  ``jupyter nbconvert --execute``) it also *displays* the figure, so the reader sees it under the
  cell; during a book build (the Sphinx extension ``slidercrank.presentation._sphinx`` sets
  :data:`BOOK_BUILD_ENV`) the figure appears only where the ``{glue:figure}`` directive puts it.
"""
from __future__ import annotations

import math
import numbers
import os
import re

import numpy as np

from .._validate import flag
from . import _env
from .plotting import FIGURE_DPI

__all__ = ["glue_number", "glue_text", "glue_figure", "in_book_build", "BOOK_BUILD_ENV", "FIGURE_DPI"]

#: Environment variable set (to "1") by the book build; its kernels inherit it.
BOOK_BUILD_ENV = _env.BOOK_BUILD_ENV


_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")


def _check_name(name) -> str:
    if not isinstance(name, str) or not _NAME.match(name):
        raise ValueError(f"name must be a glue key of letters, digits, '-', '_', '.' (not starting with "
                         f"a symbol), got {name!r}")
    return name


def in_book_build() -> bool:
    """True while the book (or one chapter) is being built by Jupyter Book."""
    return os.environ.get(BOOK_BUILD_ENV) == "1"


def _glue(name, variable) -> None:
    from myst_nb import glue  # imported here: the package must not need myst-nb to compute

    glue(name, variable, display=False)


def _as_real(value, what: str = "value"):
    """A finite Python int or float from ``value`` (numpy scalars and 1-element arrays accepted)."""
    if isinstance(value, np.ndarray):
        if value.size != 1:
            raise ValueError(f"{what} must be a single number, got an array of shape {value.shape}")
        value = value.reshape(()).item()
    elif isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{what} must be a real number, got the bool {value!r}")
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, numbers.Complex) and not isinstance(value, numbers.Real):
        raise ValueError(f"{what} must be a real number, got the complex {value!r}")
    if not isinstance(value, numbers.Real):
        raise ValueError(f"{what} must be a real number, got {type(value).__name__} {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{what} must be finite, got {value!r}")
    return value


def glue_number(name: str, value, fmt: str | None = None) -> None:
    """Glue a finite real number under ``name`` (nothing is displayed, nothing returned).

    Parameters
    ----------
    name : str
        The glue key, cited in the prose with a ``{glue:text}`` role.
    value : int, float, numpy scalar or 1-element array
        The number.  NaN, inf, bool, complex, strings and longer arrays raise ``ValueError``.
    fmt : str, optional
        A format spec (``".3f"``, ``".2e"``, ``",d"``, ``".0%"``).  Given: the formatted *string* is
        glued, and the role cites the name alone.  Omitted: the Python number is glued, and the
        role may format it (name followed by ``:.3f``).

    Nothing is returned, so a call as the last line of a cell leaves no stray output.
    """
    _check_name(name)
    number = _as_real(value, f"value of {name!r}")
    if fmt is None:
        out = number
    else:
        if not isinstance(fmt, str) or not fmt:
            raise ValueError(f"fmt must be a non-empty format spec such as '.3f', got {fmt!r}")
        try:
            out = format(number, fmt)
        except (ValueError, TypeError) as exc:
            raise ValueError(f"fmt {fmt!r} is not a valid format spec for {number!r}: {exc}") from None
    _glue(name, out)


def glue_text(name: str, text: str) -> None:
    """Glue a non-empty string (a list of names, a formatted range, a verdict); returns nothing."""
    _check_name(name)
    if not isinstance(text, str) or not text.strip():
        raise ValueError(f"text of {name!r} must be a non-empty string, got {text!r}")
    if re.search(r"\b(nan|inf)\b", text, flags=re.I):
        raise ValueError(f"text of {name!r} contains a non-finite number: {text!r}")
    _glue(name, text)


def _png_2x(fig):
    from IPython.display import Image

    from .plotting import render_png

    return Image(data=render_png(fig, 2 * FIGURE_DPI), format="png", retina=True)


def glue_figure(name: str, fig, *, close: bool = True) -> None:
    """Glue a matplotlib figure for a ``{glue:figure}`` directive, and show it in a notebook.

    The figure is stored as a PNG at twice :data:`~slidercrank.presentation.plotting.FIGURE_DPI`, marked to display at half its pixel
    size (sharp on high-DPI screens).  Outside a book build it is also displayed under the cell.

    Parameters
    ----------
    name : str
        The glue key (also, by convention, the figure's ``:name:`` label).
    fig : matplotlib.figure.Figure
        The figure; it must have at least one axes.
    close : bool
        Close the figure afterwards (default), so it is not shown a second time by the inline backend.

    Nothing is returned (a returned image would be displayed a second time as the cell's value).
    """
    from matplotlib.figure import Figure

    _check_name(name)
    if not isinstance(fig, Figure):
        raise ValueError(f"fig must be a matplotlib Figure, got {type(fig).__name__}")
    if not fig.axes:
        raise ValueError(f"fig {name!r} has no axes: nothing to show")
    close = flag("close", close)
    image = _png_2x(fig)
    _glue(name, image)
    if not in_book_build():
        from IPython.display import display

        display(image)
    if close:
        import matplotlib.pyplot as plt

        plt.close(fig)
