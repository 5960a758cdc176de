"""A claim of a seed and the rule that derives its verdict from the scorecard rows.

A :class:`Claim` names the scorecard rows that carry its evidence (by topic and a regular
expression on the row's ``item``).  Its verdict follows from those rows and is never typed:

* ``reproduced``: every row agrees;
* ``partly``: some rows agree, some do not;
* ``contradicted``: no row agrees and at least one is an independent ``check``;
* ``not reproduced``: no row agrees and all are reproductions of the authors' computation.

The ``reason`` says, in words, why the book reaches its verdict; it is the synthesis of the
chapter named in ``section``.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..._validate import choice, text
from .. import checks

__all__ = ["Claim", "verdict_of", "VERDICTS"]

VERDICTS = ("reproduced", "partly", "not reproduced", "contradicted")


@dataclass(frozen=True)
class Claim:
    """One claim of a seed and where the book's evidence for it lives.

    Attributes
    ----------
    seed : str
        ``"Neubauer 1963"`` or ``"Ansari & Khan 1986"``.
    claim : str
        The claim, quoted or closely paraphrased.
    source : str
        Where the seed makes it.
    section : str
        The chapter (document name in ``book/``) with the evidence.
    topic : str
        Scorecard topic holding the evidence rows.
    pattern : str
        Regular expression matched (``re.search``) against the rows' ``item``.
    reason : str
        The book's explanation of the verdict.
    """

    seed: str
    claim: str
    source: str
    section: str
    topic: str
    pattern: str
    reason: str

    def __post_init__(self):
        for name in ("seed", "claim", "source", "section", "topic", "pattern", "reason"):
            text(name, getattr(self, name))
            if not getattr(self, name).strip():
                raise ValueError(f"Claim {self.claim!r}: {name} must not be empty")
        choice("topic", self.topic, tuple(checks.TOPICS))
        try:
            re.compile(self.pattern)
        except re.error as err:
            raise ValueError(f"Claim {self.claim!r}: pattern is not a valid regular expression ({err})") from None
        if self.seed not in ("Neubauer 1963", "Ansari & Khan 1986"):
            raise ValueError(f"Claim {self.claim!r}: seed must be 'Neubauer 1963' or 'Ansari & Khan 1986', got {self.seed!r}")

    def rows(self, card: pd.DataFrame) -> pd.DataFrame:
        """The scorecard rows that carry this claim's evidence."""
        _check_card(card)
        rx = re.compile(self.pattern)
        hit = card["item"].map(lambda item: rx.search(item) is not None).astype(bool)
        return card[(card["topic"] == self.topic) & hit]


def _check_card(card, columns=("topic", "item", "agrees", "kind"), name="card"):
    if not isinstance(card, pd.DataFrame):
        raise ValueError(f"{name} must be a pandas DataFrame from scorecard.build(), got {type(card).__name__}")
    missing = set(columns) - set(card.columns)
    if missing:
        raise ValueError(f"{name} lacks the columns {sorted(missing)}: pass the DataFrame of scorecard.build()")
    if "agrees" in columns:
        # a real boolean column: the string "False", 0/1 or NaN must not pass for agreement
        bad = [v for v in card["agrees"] if not isinstance(v, (bool, np.bool_))]
        if bad:
            raise ValueError(f"{name}: column 'agrees' must hold booleans, got {bad[0]!r} "
                             f"({type(bad[0]).__name__})")


def verdict_of(rows: pd.DataFrame) -> str:
    """Verdict of a claim from its evidence rows (see the module docstring)."""
    _check_card(rows, ("agrees", "kind"), name="rows")
    if len(rows) == 0:
        raise ValueError("rows is empty: a claim needs at least one scorecard row as evidence")
    agree = rows["agrees"].to_numpy(dtype=bool)
    if agree.all():
        return "reproduced"
    if agree.any():
        return "partly"
    return "contradicted" if (rows["kind"] == "check").any() else "not reproduced"
