"""The seeds' published numbers, each with its source (page, table, figure).

Entries live in one submodule per chapter topic (``neubauer_kinematics``, ``neubauer_modal``,
...), each defining ``ENTRIES``, a list of :class:`Published`.  They are collected here by
discovery so that chapters can add their numbers without touching a shared file.

Change log convention (after Exudyn's test suite): a changed reference value keeps a dated
comment saying why.
"""
from __future__ import annotations

import importlib
import math
import pkgutil
from dataclasses import dataclass

import pandas as pd

__all__ = ["Published", "all_entries", "get", "to_frame"]


@dataclass(frozen=True)
class Published:
    """One published number.

    Attributes
    ----------
    key : str
        Unique identifier, e.g. ``"neubauer.table1.37.peak1_amp"``.
    value : float
        The number as printed (or as read from a figure).
    unit : str
        Its unit ("in", "deg", "rad/s", "-", ...).
    seed : str
        ``"Neubauer 1963"`` or ``"Ansari & Khan 1986"``.
    source : str
        Where it is printed: page, table, figure, equation.
    description : str
        What the number is, in words.
    readout : str
        How it was obtained: ``"printed"`` (typed in the text or a table) or ``"figure"``
        (read off a plot, so less precise).
    """

    key: str
    value: float
    unit: str
    seed: str
    source: str
    description: str
    readout: str = "printed"

    def __post_init__(self):
        if not isinstance(self.key, str) or not self.key.strip():
            raise ValueError(f"published entry key must be a non-empty string, got {self.key!r}")
        if isinstance(self.value, bool) or not isinstance(self.value, (int, float)) or not math.isfinite(self.value):
            raise ValueError(f"published entry {self.key!r}: value must be a finite number, got {self.value!r}")
        if not self.source.strip():
            raise ValueError(f"published entry {self.key!r} has no source")
        if self.readout not in ("printed", "figure"):
            raise ValueError(f"readout must be 'printed' or 'figure', got {self.readout!r}")


def all_entries() -> list[Published]:
    """Every published entry of every topic submodule, in a stable order."""
    entries: list[Published] = []
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda i: i.name):
        mod = importlib.import_module(f"{__name__}.{info.name}")
        entries.extend(getattr(mod, "ENTRIES"))
    keys = [e.key for e in entries]
    dup = {k for k in keys if keys.count(k) > 1}
    if dup:
        raise RuntimeError(f"duplicate published keys: {sorted(dup)}")
    return entries


def get(key: str) -> Published:
    """The entry with this key; ``ValueError`` for a key that is not a non-empty string,
    ``KeyError`` if no entry has it."""
    if not isinstance(key, str) or not key.strip():
        raise ValueError(f"key must be a non-empty string, got {key!r}")
    for e in all_entries():
        if e.key == key:
            return e
    raise KeyError(f"no published entry {key!r}")


def to_frame() -> pd.DataFrame:
    """All entries as a DataFrame."""
    return pd.DataFrame([e.__dict__ for e in all_entries()])
