"""One published number with its source: :class:`Published`."""
from __future__ import annotations

import math
from dataclasses import dataclass

from ..._validate import choice, text

__all__ = ["Published"]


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
        for name in ("key", "unit", "seed", "source", "description", "readout"):
            text(name, getattr(self, name))
        choice("seed", self.seed, ("Neubauer 1963", "Ansari & Khan 1986"))
        if not self.key.strip():
            raise ValueError(f"published entry key must be a non-empty string, got {self.key!r}")
        if isinstance(self.value, bool) or not isinstance(self.value, (int, float)) or not math.isfinite(self.value):
            raise ValueError(f"published entry {self.key!r}: value must be a finite number, got {self.value!r}")
        if not self.source.strip():
            raise ValueError(f"published entry {self.key!r} has no source")
        if self.readout not in ("printed", "figure"):
            raise ValueError(f"readout must be 'printed' or 'figure', got {self.readout!r}")
