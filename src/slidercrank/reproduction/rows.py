"""One comparison of a published number with the book's computation: :class:`Row`.

The verdict of a row is *derived* from its numbers: ``agrees = |computed - published| <=
tolerance``; nobody types a verdict.  A row that does not agree must say why in ``note``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from .._validate import choice, scalar, text
from .published.record import Published

__all__ = ["Row", "row_from_published", "COLUMNS", "KINDS", "VERDICTS"]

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
        for name in ("item", "seed", "source", "unit", "note", "section", "topic", "kind"):
            text(name, getattr(self, name))
        choice("seed", self.seed, ("Neubauer 1963", "Ansari & Khan 1986"))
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
    """A :class:`Row` for a :class:`slidercrank.reproduction.published.Published` entry."""
    if not isinstance(entry, Published):
        raise ValueError(f"entry must be a slidercrank.reproduction.published.Published, got {type(entry).__name__}")
    computed, tolerance = scalar("computed", computed), scalar("tolerance", tolerance)
    return Row(item=entry.description if item is None else text("item", item), seed=entry.seed, source=entry.source,
               published=float(entry.value), computed=float(computed), unit=entry.unit,
               tolerance=float(tolerance), note=note, section=section, kind=kind)
