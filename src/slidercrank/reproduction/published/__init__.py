"""The seeds' published numbers, each with its source (page, table, figure).

Entries live in one submodule per chapter topic (``neubauer_kinematics``, ``neubauer_modal``,
...), each defining ``ENTRIES``, a list of :class:`Published`.  They are collected here
in a fixed order.

Change log convention (after Exudyn's test suite): a changed reference value keeps a dated
comment saying why.
"""
from __future__ import annotations

import pandas as pd

from . import ansari_khan, neubauer_beam, neubauer_kinematics, neubauer_modal, neubauer_stability
from .record import Published

_MODULES = (ansari_khan, neubauer_beam, neubauer_kinematics, neubauer_modal, neubauer_stability)

__all__ = ["Published", "all_entries", "get", "to_frame"]


def all_entries() -> list[Published]:
    """Every published entry of every topic submodule, in a stable order."""
    entries: list[Published] = []
    for mod in _MODULES:
        entries.extend(mod.ENTRIES)
    keys = [e.key for e in entries]
    dup = {k for k in keys if keys.count(k) > 1}
    if dup:
        raise RuntimeError(f"duplicate published keys: {sorted(dup)}")
    return entries


def get(key: str) -> Published:
    """The entry with this key; ``ValueError`` for a key that is not a non-empty string or that
    no entry has."""
    if not isinstance(key, str) or not key.strip():
        raise ValueError(f"key must be a non-empty string, got {key!r}")
    for e in all_entries():
        if e.key == key:
            return e
    raise ValueError(f"key: no published entry {key!r}")


def to_frame() -> pd.DataFrame:
    """All entries as a DataFrame."""
    return pd.DataFrame([e.__dict__ for e in all_entries()])
