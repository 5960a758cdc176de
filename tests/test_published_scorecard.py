"""Every published number has a source; scorecard verdicts follow from the numbers."""
import math

import pytest

from slidercrank.reproduction import published, scorecard
from slidercrank.reproduction.scorecard import Row


def test_every_published_entry_has_a_source_and_a_finite_value():
    entries = published.all_entries()
    assert len(entries) > 0
    for e in entries:
        assert e.source.strip(), e.key
        assert e.seed in ("Neubauer 1963", "Ansari & Khan 1986"), e.key
        assert math.isfinite(e.value), e.key
        assert e.unit, e.key


def test_published_keys_are_unique_and_retrievable():
    keys = [e.key for e in published.all_entries()]
    assert len(keys) == len(set(keys))
    assert published.get(keys[0]).key == keys[0]
    with pytest.raises(ValueError, match="key: no published entry"):
        published.get("no.such.key")


def test_published_entry_without_source_is_rejected():
    with pytest.raises(ValueError, match="has no source"):
        published.Published("k", 1.0, "-", "Neubauer 1963", "  ", "d")
    with pytest.raises(ValueError, match="readout must be"):
        published.Published("k", 1.0, "-", "Neubauer 1963", "p. 1", "d", readout="guess")


def test_scorecard_columns_and_reasons():
    card = scorecard.build()
    assert len(card) > 0
    assert card["agrees"].map(type).isin([bool]).all(), "agrees must be a real boolean column"
    assert set(card["verdict"]) <= {"reproduced", "not reproduced", "contradicted"}
    for _, r in card[~card["agrees"]].iterrows():
        assert r["note"].strip(), f"disagreeing row without a reason: {r['item']}"


@pytest.mark.parametrize("computed, kind, verdict", [
    (1.1, "reproduction", "reproduced"),       # exactly at the tolerance: agrees
    (1.1000001, "reproduction", "not reproduced"),
    (0.8999999, "check", "contradicted"),
    (0.9, "check", "reproduced"),
])
def test_row_verdict_at_the_tolerance_edge(computed, kind, verdict):
    r = Row("x", "Neubauer 1963", "p. 1", 1.0, computed, "-", 0.1 + 1e-12, note="reason", kind=kind)
    assert r.verdict == verdict
    assert isinstance(r.agrees, bool)


def test_row_rejects_a_disagreement_without_reason():
    with pytest.raises(ValueError, match="carries no reason"):
        Row("x", "Neubauer 1963", "p. 1", 1.0, 2.0, "-", 0.1)
    Row("x", "Neubauer 1963", "p. 1", 1.0, 2.0, "-", 0.1, note="explained")


@pytest.mark.parametrize("kw, match", [(dict(computed=float("nan")), "computed must be finite"),
                                       (dict(tolerance=-1.0), "tolerance must be >= 0"),
                                       (dict(source=""), "has no source"),
                                       (dict(published="1"), "published must be a float")])
def test_row_bad_input(kw, match):
    args = dict(item="x", seed="Neubauer 1963", source="p. 1", published=1.0, computed=1.0, unit="-", tolerance=0.1)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        Row(**args)


def test_check_rows_that_disagree_contradict():
    r = Row("x", "Neubauer 1963", "p. 1", 1.0, 2.0, "-", 0.1, note="converged answer differs", kind="check")
    assert r.verdict == "contradicted"
    with pytest.raises(ValueError, match="kind must be one of"):
        Row("x", "Neubauer 1963", "p. 1", 1.0, 1.0, "-", 0.1, kind="guess")


def test_build_rejects_unknown_topic():
    with pytest.raises(ValueError, match="unknown topics"):
        scorecard.build(only=["nonsense"])
