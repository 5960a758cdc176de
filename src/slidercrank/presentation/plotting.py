"""One house style for every figure of the book, and a helper to save figure data as CSV.

Notebooks call :func:`use_style` once and :func:`save_csv` next to each figure so that readers
can download the numbers behind every curve.  No backend is forced here: in notebooks the
inline backend must stay active (forcing Agg drops figure outputs).
"""
from __future__ import annotations

from pathlib import Path

import matplotlib as mpl
import numpy as np
import matplotlib.pyplot as plt
import pandas as pd

from .._validate import flag, positive, scalar, text

__all__ = ["use_style", "STYLE", "COLORS", "OKABE_ITO", "FIGURE_DPI", "save_csv", "deg_axis", "reference_line",
           "tidy_log_axis", "DATA_DIR", "render_png"]

#: The Okabe-Ito palette (Okabe & Ito 2008), distinguishable with every common colour-vision deficiency.
OKABE_ITO = {
    "blue": "#0072B2",
    "orange": "#E69F00",
    "bluish_green": "#009E73",
    "vermillion": "#D55E00",
    "reddish_purple": "#CC79A7",
    "sky_blue": "#56B4E9",
    "yellow": "#F0E442",
    "black": "#000000",
}

#: The roles of the book's curves, each an Okabe-Ito colour (no red/green pair).
COLORS = {
    "computed": OKABE_ITO["blue"],        # the book's own result
    "second": OKABE_ITO["orange"],        # a second, independent method
    "published": OKABE_ITO["black"],      # the seed's numbers (markers)
    "approx": "#767676",                  # an approximation under test (grey, 4.5:1 on white)
    "unstable": OKABE_ITO["vermillion"],
    "reference": "#4d4d4d",               # reference lines (limits, thresholds)
}

#: Nominal figure resolution (CSS px per inch); files and notebook images are rendered at 2x.
FIGURE_DPI = 100

STYLE = {
    "figure.figsize": (7.0, 4.0),
    "figure.dpi": FIGURE_DPI,
    "savefig.dpi": 2 * FIGURE_DPI,
    "savefig.bbox": "tight",
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.prop_cycle": mpl.cycler(color=[OKABE_ITO[k] for k in ("blue", "orange", "bluish_green", "vermillion",
                                                                 "reddish_purple", "sky_blue", "black")]),
    "font.size": 10,
    "legend.frameon": True,
    "legend.framealpha": 0.85,
    "legend.edgecolor": "none",
    "legend.loc": "best",
    "lines.linewidth": 1.6,
    "image.cmap": "viridis",
    "svg.fonttype": "none",
}

#: Where notebooks write figure data (relative to the book/ folder, served by the build).
DATA_DIR = Path("_static") / "data"


def use_style() -> None:
    """Apply the house style to matplotlib's global rcParams.

    In a Jupyter kernel it also asks the inline backend for 2x PNGs ("retina"), so figures shown
    directly by a cell are as sharp as those glued by :func:`slidercrank.presentation.glue.glue_figure`.
    """
    mpl.rcParams.update(STYLE)
    try:
        from IPython import get_ipython
        from matplotlib_inline.backend_inline import set_matplotlib_formats
    except ImportError:  # plain Python: nothing to configure
        return
    shell = get_ipython()
    if shell is not None:
        set_matplotlib_formats("retina")
        _paint_once(shell)


def render_png(fig, dpi=None, tight=None) -> bytes:
    """The figure as PNG bytes, as ``fig.savefig`` makes them, with its tight crop in half the
    drawing time.

    matplotlib's tight crop draws the figure twice: once to find where its artists are, once to
    paint the cropped image.  Here the figure is painted once, at its full size, and the tight box
    (padded by ``savefig.pad_inches``) is cut out of the pixels: the same image pixel for pixel,
    its edges rounded outwards to whole pixels (``tests/test_presentation.py``).  Where an artist
    reaches past the figure's edge (the tight box is then larger than the canvas), or the canvas
    is not matplotlib's Agg, matplotlib's own tight ``savefig`` makes the image.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    dpi : float, optional
        Pixels per inch (default ``savefig.dpi`` of the house style: twice :data:`FIGURE_DPI`).
    tight : bool, optional
        Crop to the artists (``bbox_inches="tight"``); default: as ``savefig.bbox`` says (the
        house style crops).  False: the whole canvas, drawn once as by ``savefig``.
    """
    import io
    import math

    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from PIL import Image

    if not isinstance(fig, Figure):
        raise ValueError(f"fig must be a matplotlib Figure, got {type(fig).__name__}")
    if dpi is None:
        dpi = mpl.rcParams["savefig.dpi"]
        dpi = fig.dpi if dpi == "figure" else dpi
    dpi = float(positive("dpi", scalar("dpi", dpi)))
    tight = mpl.rcParams["savefig.bbox"] == "tight" if tight is None else flag("tight", tight)

    def savefig_png() -> bytes:
        buf = io.BytesIO()
        with mpl.rc_context({"savefig.bbox": "tight" if tight else None}):
            fig.savefig(buf, format="png", dpi=dpi)
        return buf.getvalue()

    canvas = fig.canvas
    if not tight or not isinstance(canvas, FigureCanvasAgg) \
            or type(canvas).print_png is not FigureCanvasAgg.print_png:
        return savefig_png()
    pad = mpl.rcParams["savefig.pad_inches"]
    saved = fig.dpi, canvas.manager, canvas._device_pixel_ratio, canvas._is_saving
    try:
        # as savefig paints: no window to resize, one device pixel per pixel, "saving"
        canvas.manager, canvas._device_pixel_ratio, canvas._is_saving = None, 1, True
        fig.dpi = dpi
        canvas.draw()
        box = fig.get_tightbbox(canvas.get_renderer()).padded(pad)
        width, height = canvas.get_width_height(physical=True)
        x0, x1 = math.floor(box.x0 * dpi), math.ceil(box.x1 * dpi)
        y0, y1 = math.floor(box.y0 * dpi), math.ceil(box.y1 * dpi)
        if x0 >= 0 and y0 >= 0 and x1 <= width and y1 <= height:
            pixels = np.asarray(canvas.buffer_rgba())[height - y1:height - y0, x0:x1]
            buf = io.BytesIO()
            Image.fromarray(pixels).save(buf, format="png", dpi=(dpi, dpi))
            return buf.getvalue()
    finally:
        fig.dpi, canvas.manager, canvas._device_pixel_ratio, canvas._is_saving = saved
    return savefig_png()                   # an artist outside the canvas: the canvas must grow


def _png_size(png: bytes) -> tuple[int, int]:
    import struct

    return struct.unpack(">II", png[16:24])


def _paint_once(shell) -> None:
    """Make the kernel's retina PNG of a figure (what a cell shows, what myst-nb glues) with
    :func:`render_png`, when the inline backend's formatter is IPython's standard retina one with
    its standard options; otherwise leave it."""
    from binascii import b2a_base64

    from matplotlib.figure import Figure

    png = shell.display_formatter.formatters["image/png"]
    standard = png.lookup_by_type(Figure)
    keywords = getattr(standard, "keywords", None)
    if getattr(standard, "func", None) is None or standard.func.__name__ != "retina_figure" \
            or keywords is None or set(keywords) - {"base64", "bbox_inches"} \
            or keywords.get("bbox_inches", "tight") != "tight":
        return

    def retina_png(fig):
        if not fig.axes and not fig.lines:            # as IPython: an empty figure shows nothing
            return None
        data = render_png(fig, 2 * fig.dpi, tight=True)
        w, h = _png_size(data)
        if keywords.get("base64", False):
            data = b2a_base64(data, newline=False).decode("ascii")
        return data, {"width": w // 2, "height": h // 2}

    retina_png.standard = standard
    png.for_type(Figure, retina_png)


def _check_ax(ax) -> None:
    """``ax`` must be a matplotlib Axes (named in the error)."""
    from matplotlib.axes import Axes

    if not isinstance(ax, Axes):
        raise ValueError(f"ax must be a matplotlib Axes, got {type(ax).__name__}")


def _finite_real(value, what):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ValueError(f"{what} must be a real number, got {value!r}")
    if not np.isfinite(value):
        raise ValueError(f"{what} must be finite, got {value!r}")
    return float(value)


def reference_line(ax, value, label: str, *, axis: str = "x", color: str | None = None, ls: str = "--",
                   where: float = 0.97):
    """Draw a labelled reference line (a limit, a threshold, a published value) on ``ax``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    value : float
        Position in data coordinates: an x value for ``axis="x"`` (vertical line), a y value for
        ``axis="y"`` (horizontal line).
    label : str
        Text written along the line, near the edge of the axes (fraction ``where`` of the way).
    axis : {"x", "y"}
    color : str, optional
        Default :data:`COLORS` ``["reference"]``.
    ls : str
        Line style.
    where : float
        Position of the label along the line, as a fraction of the axes (0 to 1).

    Returns
    -------
    matplotlib.lines.Line2D
    """
    _check_ax(ax)
    v = _finite_real(value, "value")
    if not isinstance(label, str) or not label.strip():
        raise ValueError(f"label must be a non-empty string, got {label!r}")
    if not isinstance(axis, str) or axis not in ("x", "y"):
        raise ValueError(f"axis must be 'x' or 'y', got {axis!r}")
    text("ls", ls)
    w = _finite_real(where, "where")
    if not 0.0 <= w <= 1.0:
        raise ValueError(f"where must lie in [0, 1], got {where!r}")
    color = COLORS["reference"] if color is None else color
    if axis == "x":
        line = ax.axvline(v, color=color, ls=ls, lw=0.9)
        ax.text(v, w, " " + label, transform=ax.get_xaxis_transform(), rotation=90, va="top",
                ha="right", color=color, fontsize=8)
    else:
        line = ax.axhline(v, color=color, ls=ls, lw=0.9)
        ax.text(w, v, label, transform=ax.get_yaxis_transform(), va="bottom", ha="right",
                color=color, fontsize=8)
    return line


class SavedPath(type(Path())):
    """The path of a written data file; a notebook cell ending with it shows nothing.

    A plain :class:`~pathlib.Path` as the last value of a cell prints ``PosixPath('...')`` under
    the figure, in the book and in Jupyter; this one is a path in every other respect.
    """

    def _ipython_display_(self):  # IPython calls this instead of printing the repr
        return None


def save_csv(frame: pd.DataFrame, name: str, folder: str | Path | None = None) -> Path:
    """Write ``frame`` to ``<folder>/<name>.csv`` (default :data:`DATA_DIR`) and return the path.

    The name must be a plain file stem (letters, digits, ``-``, ``_``). The path returned is a
    :class:`SavedPath`: a cell ending with ``save_csv(...)`` leaves no stray output.
    """
    text("name", name)
    if folder is not None and not isinstance(folder, (str, Path)):
        raise ValueError(f"folder must be a path, got {folder!r}")
    if not name or not all(ch.isalnum() or ch in "-_" for ch in name):
        raise ValueError(f"name must be a plain file stem of letters, digits, '-' or '_', got {name!r}")
    if not isinstance(frame, pd.DataFrame):
        raise ValueError(f"frame must be a pandas DataFrame, got {type(frame).__name__}")
    folder = Path(folder) if folder is not None else DATA_DIR
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}.csv"
    frame.to_csv(path, index=False, float_format="%.10g")
    return SavedPath(path)


def deg_axis(ax, revolutions: float = 2.0, step: int = 90) -> None:
    """Label an x axis in crank degrees with ticks every ``step`` degrees."""
    _check_ax(ax)
    if not isinstance(revolutions, (int, float)) or isinstance(revolutions, bool) or not np.isfinite(revolutions) or revolutions <= 0:
        raise ValueError(f"revolutions must be a finite number > 0, got {revolutions!r}")
    if isinstance(step, bool) or not isinstance(step, int) or step <= 0:
        raise ValueError(f"step must be an integer number of degrees > 0, got {step!r}")
    ax.set_xlim(0, 360 * revolutions)
    ax.set_xticks(range(0, int(360 * revolutions) + 1, step))
    ax.set_xlabel("crank angle θ (deg)")


def tidy_log_axis(ax, which: str = "both", numticks: int = 6) -> None:
    """Label only the decades of a log axis (no crowded minor labels such as "2×10⁻²  3×10⁻²").

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    which : {"x", "y", "both"}
        The axes to tidy; each must be on a log scale.
    numticks : int
        Most major ticks on an axis, 2 to 12.
    """
    from matplotlib import ticker

    _check_ax(ax)
    if not isinstance(which, str) or which not in ("x", "y", "both"):
        raise ValueError(f"which must be 'x', 'y' or 'both', got {which!r}")
    if isinstance(numticks, bool) or not isinstance(numticks, (int, np.integer)) or not 2 <= numticks <= 12:
        raise ValueError(f"numticks must be an integer from 2 to 12, got {numticks!r}")
    axes = [ax.xaxis, ax.yaxis] if which == "both" else [ax.xaxis if which == "x" else ax.yaxis]
    for axis in axes:
        if axis.get_scale() != "log":
            raise ValueError(f"which={which!r}: the {axis.axis_name} axis is not on a log scale")
        axis.set_major_locator(ticker.LogLocator(base=10, numticks=numticks))
        axis.set_minor_locator(ticker.LogLocator(base=10, subs=np.arange(2, 10) * 0.1, numticks=100))
        axis.set_minor_formatter(ticker.NullFormatter())
