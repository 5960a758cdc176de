"""Every seed-versus-book comparison in one pandas DataFrame.

Each chapter topic has a submodule of ``slidercrank.checks`` with a function ``rows()``
that computes its numbers with the package and returns a list of :class:`Row`.  The verdict of
a row is *derived* from its numbers: ``agrees = |computed - published| <= tolerance``; nobody
types a verdict.  A row that does not agree must say why in ``note``.

Two kinds of row:

* ``kind="reproduction"``: the book redoes the authors' own computation (their equations, their
  scheme); a disagreement means the number is *not reproduced*.
* ``kind="check"``: the book's independent, converged answer to the question the number answers;
  a disagreement means the book *contradicts* the published number.
"""
from __future__ import annotations

import importlib
import math
import pkgutil
from dataclasses import dataclass, field

import pandas as pd

__all__ = ["Row", "row_from_published", "build", "topics", "summary"]

COLUMNS = ["item", "seed", "source", "published", "computed", "unit", "tolerance",
           "difference", "agrees", "kind", "verdict", "note", "section", "topic"]
KINDS = ("reproduction", "check")
VERDICTS = ("reproduced", "not reproduced", "contradicted")


@dataclass(frozen=True)
class Row:
    """One comparison of a published number with the book's computation.

    ``tolerance`` is absolute, in ``unit``, and states how close counts as agreement (the
    precision of the printed number or of a figure read-out, not a fudge factor).
    """

    item: str
    seed: str
    source: str
    published: float
    computed: float
    unit: str
    tolerance: float
    note: str = ""
    section: str = ""
    topic: str = field(default="")
    kind: str = "reproduction"

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"Row {self.item!r}: kind must be one of {KINDS}, got {self.kind!r}")
        for name in ("published", "computed", "tolerance"):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or isinstance(v, bool):
                raise ValueError(f"Row {self.item!r}: {name} must be a float, got {type(v).__name__}")
            if not math.isfinite(v):
                raise ValueError(f"Row {self.item!r}: {name} must be finite, got {v!r}")
        if self.tolerance < 0:
            raise ValueError(f"Row {self.item!r}: tolerance must be >= 0, got {self.tolerance!r}")
        if not self.source.strip():
            raise ValueError(f"Row {self.item!r} has no source")
        if not self.agrees and not self.note.strip():
            raise ValueError(f"Row {self.item!r} disagrees (|{self.computed} - {self.published}| > "
                             f"{self.tolerance}) and carries no reason in note")

    @property
    def difference(self) -> float:
        return float(self.computed - self.published)

    @property
    def agrees(self) -> bool:
        return abs(self.computed - self.published) <= self.tolerance

    @property
    def verdict(self) -> str:
        if self.agrees:
            return "reproduced"
        return "contradicted" if self.kind == "check" else "not reproduced"

    def as_dict(self) -> dict:
        return {c: getattr(self, c) for c in COLUMNS}


def row_from_published(entry, computed: float, tolerance: float, note: str = "",
                       section: str = "", item: str | None = None, kind: str = "reproduction") -> Row:
    """A :class:`Row` for a :class:`slidercrank.published.Published` entry."""
    from .published import Published
    if not isinstance(entry, Published):
        raise ValueError(f"entry must be a slidercrank.published.Published, got {type(entry).__name__}")
    return Row(item=item or entry.description, seed=entry.seed, source=entry.source,
               published=float(entry.value), computed=float(computed), unit=entry.unit,
               tolerance=float(tolerance), note=note, section=section, kind=kind)


def topics() -> list[str]:
    """Names of the check submodules, in a stable order."""
    from . import checks
    return sorted(i.name for i in pkgutil.iter_modules(checks.__path__))


def build(only: list[str] | None = None) -> pd.DataFrame:
    """Compute every comparison and return them as one DataFrame.

    Parameters
    ----------
    only : list of str, optional
        Restrict to these topics (names from :func:`topics`); all by default.

    Returns
    -------
    pandas.DataFrame
        Columns ``item, seed, source, published, computed, unit, tolerance, difference,
        agrees, verdict, note, section, topic``.
    """
    names = topics()
    if only is not None and (isinstance(only, str) or not all(isinstance(o, str) for o in only)):
        raise ValueError(f"only must be a list of topic names, got {only!r}")
    if only is not None:
        unknown = sorted(set(only) - set(names))
        if unknown:
            raise ValueError(f"only: unknown topics {unknown}; available: {names}")
        names = [n for n in names if n in only]
    records = []
    for name in names:
        mod = importlib.import_module(f"slidercrank.checks.{name}")
        for row in mod.rows():
            d = row.as_dict()
            d["topic"] = name
            records.append(d)
    return pd.DataFrame.from_records(records, columns=COLUMNS)


def summary(frame: pd.DataFrame) -> pd.DataFrame:
    """Counts of rows by seed and verdict."""
    if not isinstance(frame, pd.DataFrame):
        raise ValueError(f"frame must be a pandas DataFrame from build(), got {type(frame).__name__}")
    missing = {"seed", "verdict"} - set(frame.columns)
    if missing:
        raise ValueError(f"frame lacks the columns {sorted(missing)}: pass the DataFrame of build()")
    return (frame.groupby(["seed", "verdict"]).size().unstack(fill_value=0)
            .rename_axis(None, axis=1))
