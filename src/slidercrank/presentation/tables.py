"""One table style for the whole book: readable headers with units, no index, sensible precision.

:func:`table` turns a DataFrame into a self-contained HTML table (:class:`Table`) that looks the
same in the built book and in JupyterLab:

* headers are words with their unit, ``"ω (rad/s)"``, never code names;
* no index column; numbers with a stated precision (default 4 significant digits), integers as
  integers, missing values as an en dash; long text wraps instead of being cut;
* verdict columns (``verdict``, ``agrees``) as coloured badges that also carry their word, so the
  colour is never the only cue (Okabe-Ito hues, dark text on pale fills);
* cell padding and a horizontal scroll box when the table is wider than the text column;
* long tables collapse into a ``<details>`` dropdown (the first rows are not hidden: the summary
  line says how many rows there are); ``sortable=True`` adds click-to-sort headers (a few lines of
  inline JavaScript; the table stays readable where scripts do not run, as in JupyterLab).

The HTML has no random ids (pandas' Styler adds them), so two builds render identical pages.
"""
from __future__ import annotations

import html
import math
import numbers
from collections.abc import Callable, Mapping, Sequence

import numpy as np
import pandas as pd

from .._validate import flag

__all__ = ["table", "Table", "BADGES", "VERDICT_COLUMNS", "badge"]

#: Columns rendered as badges unless ``badges=`` says otherwise.
VERDICT_COLUMNS = ("verdict", "agrees")

#: Badge colours (fill, text) by value: pale Okabe-Ito fills with dark text (contrast >= 7:1).
BADGES = {
    "reproduced": ("#c9ece0", "#00452f"),
    "agrees": ("#c9ece0", "#00452f"),
    "yes": ("#c9ece0", "#00452f"),
    "true": ("#c9ece0", "#00452f"),
    "stable": ("#c9ece0", "#00452f"),
    "partly": ("#fbe3b0", "#5a3d00"),
    "not reproduced": ("#f4d4e5", "#5c1d42"),
    "contradicted": ("#f9d0bb", "#6b2600"),
    "disagrees": ("#f9d0bb", "#6b2600"),
    "no": ("#f9d0bb", "#6b2600"),
    "false": ("#f9d0bb", "#6b2600"),
    "unstable": ("#f9d0bb", "#6b2600"),
}
_NEUTRAL = ("#e6e6e6", "#262626")

_CSS = """<style>
.sc-table-wrap{overflow-x:auto;max-width:100%;margin:0.5em 0 1em 0}
table.sc-table{border-collapse:collapse;font-size:0.88em;line-height:1.35;width:auto}
table.sc-table.sc-wide{width:100%}
table.sc-table th,table.sc-table td{padding:0.3em 0.65em;border-bottom:1px solid #d9d9d9;
 vertical-align:top;white-space:normal}
table.sc-table th{text-align:left;border-bottom:2px solid #8c8c8c;font-weight:600}
table.sc-table td.sc-num,table.sc-table th.sc-num{text-align:right;font-variant-numeric:tabular-nums;
 white-space:nowrap}
table.sc-table tbody tr:nth-child(even){background:rgba(127,127,127,0.06)}
table.sc-table caption{caption-side:top;text-align:left;font-style:italic;padding-bottom:0.3em}
.sc-badge{display:inline-block;padding:0.05em 0.55em;border-radius:0.8em;font-size:0.92em;
 white-space:nowrap;font-weight:600}
table.sc-sortable th{cursor:pointer}
details.sc-details>summary{cursor:pointer;font-weight:600;margin:0.3em 0}
</style>"""

_SORT_JS = """<script>
(function(){document.querySelectorAll('table.sc-sortable').forEach(function(t){
 if(t.dataset.scSort)return;t.dataset.scSort='1';
 t.querySelectorAll('thead th').forEach(function(th,i){th.title='sort';th.addEventListener('click',function(){
  var b=t.tBodies[0],rows=Array.from(b.rows),asc=th.dataset.asc!=='1';th.dataset.asc=asc?'1':'0';
  rows.sort(function(x,y){var a=x.cells[i].dataset.v||x.cells[i].textContent,c=y.cells[i].dataset.v||y.cells[i].textContent;
   var na=parseFloat(a),nc=parseFloat(c);var r=(!isNaN(na)&&!isNaN(nc))?na-nc:a.localeCompare(c);return asc?r:-r;});
  rows.forEach(function(r){b.appendChild(r);});});});});})();
</script>"""


class Table:
    """An HTML table for a notebook cell or a glue (``_repr_html_``); ``.html`` holds the markup."""

    def __init__(self, markup: str, frame: pd.DataFrame):
        self.html = markup
        self.frame = frame

    def _repr_html_(self) -> str:
        return self.html

    def __repr__(self) -> str:  # plain-text fallback: the rendered frame, never an object address
        return self.frame.to_string(index=False)

    def __len__(self) -> int:
        return len(self.frame)


def badge(value) -> str:
    """The HTML badge of a verdict (or any short word, or a bool): a coloured pill that carries the word.

    Known words (:data:`BADGES`) get their colour, others a neutral grey.
    """
    if isinstance(value, (bool, np.bool_)):
        word = "yes" if value else "no"
    elif isinstance(value, str):
        word = value.strip()
        if not word:
            raise ValueError("value must be a non-empty word, got an empty string")
        if len(word) > 40:
            raise ValueError(f"value must be a short word (<= 40 characters) for a badge, got {len(word)} characters")
    else:
        raise ValueError(f"value must be a verdict word or a bool, got {type(value).__name__} {value!r}")
    fill, ink = BADGES.get(word.strip().lower(), _NEUTRAL)
    return (f'<span class="sc-badge" style="background:{fill};color:{ink}">'
            f"{html.escape(word)}</span>")


def _is_number(v) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, (bool, np.bool_))


def _fmt_number(v, digits: int) -> str:
    if isinstance(v, (numbers.Integral, np.integer)):
        return f"{int(v):d}"
    v = float(v)
    if math.isnan(v):
        return "–"
    if math.isinf(v):
        return "∞" if v > 0 else "−∞"
    if v == 0:
        return "0"
    if v == int(v) and abs(v) < 1e6:
        return f"{int(v):d}"
    a = abs(v)
    if 1e-3 <= a < 1e6:
        return f"{v:.{digits}g}"
    return f"{v:.{max(digits - 1, 0)}e}"


def _names(what: str, value, non_empty: bool = False) -> list:
    """A list of column names (a list, tuple, Index or 1-D array of strings), or a ValueError."""
    kind = "a non-empty list" if non_empty else "a list"
    if isinstance(value, str):
        raise ValueError(f"{what} must be {kind} of column names, got the string {value!r}")
    if not isinstance(value, (list, tuple, pd.Index, np.ndarray)) or np.ndim(value) != 1 \
            or not all(isinstance(v, str) for v in value) or (non_empty and not len(value)):
        raise ValueError(f"{what} must be {kind} of column names (strings), got {value!r}")
    return list(value)


def _mapping(what: str, value) -> dict:
    """A mapping of column name to text (None: empty), or a ValueError."""
    if value is None:
        return {}
    if not isinstance(value, Mapping):
        raise ValueError(f"{what} must be a mapping of column name to text, got {value!r}")
    return dict(value)


def _check_columns(what: str, keys, frame_cols) -> None:
    missing = [k for k in keys if k not in frame_cols]
    if missing:
        raise ValueError(f"{what} names columns not in the frame: {missing}; columns are {list(frame_cols)}")


def table(frame: pd.DataFrame, *, columns: Sequence[str] | None = None,
          labels: Mapping[str, str] | None = None, units: Mapping[str, str] | None = None,
          formats: Mapping[str, str | Callable] | None = None, digits: int = 4,
          badges: Sequence[str] | None = None, html_columns: Sequence[str] = (),
          caption: str | None = None, collapse_after: int | None = 15, summary: str | None = None,
          sortable: bool = False, wide: bool = False) -> Table:
    """Render ``frame`` as the book's table.

    Parameters
    ----------
    frame : pandas.DataFrame
        The data; its index is dropped (reset it first if it carries information).
    columns : sequence of str, optional
        Columns to show, in order (default: all).
    labels : mapping, optional
        Header text by column (default: the column name with ``_`` read as a space).
    units : mapping, optional
        Unit by column, appended to the header in parentheses: ``"ω (rad/s)"``.
    formats : mapping, optional
        Format by column: a format spec (``".3f"``, ``".2e"``, ``".1%"``) or a callable returning a
        string.  Other numeric columns get ``digits`` significant digits.
    digits : int
        Significant digits of unformatted numeric columns (1 to 15).
    badges : sequence of str, optional
        Columns shown as verdict badges (default: those of :data:`VERDICT_COLUMNS` present).
    html_columns : sequence of str
        Columns whose cells are trusted HTML (links); all other text is escaped.
    caption : str, optional
        A caption above the table.
    collapse_after : int or None
        Tables with more rows than this are wrapped in a ``<details>`` dropdown, closed (default 15;
        ``None`` never collapses).
    summary : str, optional
        Text of the dropdown's summary line (default "Show all N rows").
    sortable : bool
        Click a header to sort by that column (numbers numerically).
    wide : bool
        Span the full text width (fewer wrapped lines for tables of sentences).

    Returns
    -------
    Table
        Displays as HTML in a notebook and in the book; ``glue`` it like any output.
    """
    if not isinstance(frame, pd.DataFrame):
        raise ValueError(f"frame must be a pandas DataFrame, got {type(frame).__name__}")
    if frame.columns.has_duplicates:
        raise ValueError(f"frame has duplicate column names: {list(frame.columns[frame.columns.duplicated()])}")
    if columns is not None:
        columns = _names("columns", columns, non_empty=True)
        _check_columns("columns", columns, frame.columns)
        frame = frame[list(columns)]
    if frame.shape[1] == 0:
        raise ValueError("frame has no columns to show")
    labels, units, formats = (_mapping("labels", labels), _mapping("units", units),
                              _mapping("formats", formats))
    for what, mapping in (("labels", labels), ("units", units), ("formats", formats)):
        if not isinstance(mapping, dict):
            raise ValueError(f"{what} must be a mapping of column name to text")
        _check_columns(what, mapping, frame.columns)
    for col, f in formats.items():
        if not (callable(f) or (isinstance(f, str) and f)):
            raise ValueError(f"format of column {col!r} must be a format spec or a callable, got {f!r}")
    if isinstance(digits, (bool, np.bool_)) or not isinstance(digits, (int, np.integer)) or not 1 <= digits <= 15:
        raise ValueError(f"digits must be an integer from 1 to 15, got {digits!r}")
    if badges is None:
        badges = [c for c in VERDICT_COLUMNS if c in frame.columns]
    else:
        badges = _names("badges", badges)
        _check_columns("badges", badges, frame.columns)
    html_columns = _names("html_columns", html_columns)
    _check_columns("html_columns", html_columns, frame.columns)
    if collapse_after is not None and (isinstance(collapse_after, bool) or not isinstance(collapse_after, int)
                                       or collapse_after < 1):
        raise ValueError(f"collapse_after must be a positive integer or None, got {collapse_after!r}")
    if summary is not None and (not isinstance(summary, str) or not summary.strip()):
        raise ValueError(f"summary must be a non-empty string or None, got {summary!r}")
    if caption is not None and not isinstance(caption, str):
        raise ValueError(f"caption must be a string or None, got {caption!r}")
    sortable, wide = flag("sortable", sortable), flag("wide", wide)

    frame = frame.reset_index(drop=True)
    numeric = {c: pd.api.types.is_numeric_dtype(frame[c]) and not pd.api.types.is_bool_dtype(frame[c])
               for c in frame.columns}

    def min_width(c) -> str:
        """Text columns get a minimum width from their longest cell, so that a wide table scrolls
        sideways instead of squeezing a sentence into a column one word wide."""
        if numeric[c] or c in badges or not len(frame):
            return ""
        longest = int(frame[c].map(lambda v: len(str(v)) if v is not None else 0).max())
        if c in html_columns:
            longest = min(longest, 20)
        em = 18 if longest > 80 else 12 if longest > 40 else 7 if longest > 14 else 0
        return f' style="min-width:{em}em"' if em else ""

    def header(c) -> str:
        text = labels.get(c, str(c).replace("_", " "))
        if c in units and units[c]:
            text = f"{text} ({units[c]})"
        cls = ' class="sc-num"' if numeric[c] and c not in badges else ""
        return f"<th{cls}{min_width(c)}>{html.escape(text)}</th>"

    def cell(c, v) -> str:
        if c in badges:
            if v is None or v is pd.NA or (_is_number(v) and math.isnan(float(v))) or (isinstance(v, str) and not v.strip()):
                return "<td>–</td>"
            return f"<td>{badge(v if isinstance(v, (str, bool, np.bool_)) else str(v))}</td>"
        if c in formats:
            f = formats[c]
            if _is_number(v) and not isinstance(v, (numbers.Integral, np.integer)) and math.isnan(float(v)):
                text = "–"
            else:
                try:
                    text = f(v) if callable(f) else format(v, f)
                except (ValueError, TypeError) as exc:
                    raise ValueError(f"formats[{c!r}] = {f!r} fails on {v!r}: {exc}") from None
            body = text if c in html_columns else html.escape(str(text))
        elif _is_number(v):
            text = _fmt_number(v, digits)
            attr = "" if math.isnan(float(v)) else f' data-v="{float(v)!r}"'
            return f'<td class="sc-num"{attr}>{text}</td>'
        elif v is None or (isinstance(v, float) and math.isnan(v)) or v is pd.NA:
            body = "–"
        elif isinstance(v, (bool, np.bool_)):
            body = "yes" if v else "no"
        else:
            body = str(v) if c in html_columns else html.escape(str(v))
        cls = ' class="sc-num"' if numeric[c] else ""
        return f"<td{cls}>{body}</td>"

    head = "".join(header(c) for c in frame.columns)
    rows = "\n".join("<tr>" + "".join(cell(c, v) for c, v in zip(frame.columns, rec)) + "</tr>"
                     for rec in frame.itertuples(index=False, name=None))
    cls = "sc-table" + (" sc-sortable" if sortable else "") + (" sc-wide" if wide else "")
    cap = f"<caption>{html.escape(caption)}</caption>" if caption else ""
    markup = (f'{_CSS}<div class="sc-table-wrap"><table class="{cls}">{cap}<thead><tr>{head}</tr></thead>'
              f"<tbody>\n{rows}\n</tbody></table></div>")
    if sortable:
        markup += _SORT_JS
    if collapse_after is not None and len(frame) > collapse_after:
        text = summary if summary else f"Show all {len(frame)} rows"
        markup = (f'<details class="sc-details"><summary>{html.escape(text)}</summary>{markup}</details>')
    return Table(markup, frame)
