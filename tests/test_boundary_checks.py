"""Wrong values at the public boundary of the Floquet core, the reproduction records and the
presentation helpers: each is refused with a ValueError naming the parameter (before these
checks some were accepted as truthy switches, others failed with a bare TypeError or numpy's
ambiguous-truth error)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402

from slidercrank.floquet import core  # noqa: E402
from slidercrank.pendulum import projection  # noqa: E402
from slidercrank.pendulum.ritz import paper_model  # noqa: E402
from slidercrank.presentation import plotting, tables  # noqa: E402
from slidercrank.reproduction import published, rows  # noqa: E402
from slidercrank.reproduction.claims.claim import Claim  # noqa: E402
from slidercrank.reproduction.published.record import Published  # noqa: E402


def _A(t):
    return (0.0, 1.0, -1.0 - 0.1 * np.cos(t), 0.0)


@pytest.mark.parametrize("kw, match", [
    ({"graded": float("nan")}, "graded must be True or False"),
    ({"graded": 1}, "graded must be True or False"),
    ({"exponential": np.ones((2, 2))}, "exponential must be one of"),
    ({"shape": float("nan")}, "shape must be a tuple"),
    ({"shape": (True,)}, "shape must be a tuple"),
    ({"shape": (-1,)}, "shape must be a tuple"),
])
def test_monodromy_options(kw, match):
    with pytest.raises(ValueError, match=match):
        core.monodromy(_A, **kw)


def test_monodromy_graded_switch_still_works():
    # the validated switch keeps its meaning: both meshes converge to the same monodromy
    a = core.monodromy(_A, steps=400, graded=True)
    b = core.monodromy(_A, steps=400, graded=False)
    assert np.max(np.abs(a - b)) < 1e-8


@pytest.mark.parametrize("h, match", [(np.ones((2, 2)), "h must be"), (0.0, "h must be"),
                                      (float("nan"), "h must be")])
def test_monodromy_rk4_step(h, match):
    with pytest.raises(ValueError, match=match):
        core.monodromy_rk4(np.tile(np.eye(2), (5, 1, 1)), h)


@pytest.mark.parametrize("Phi", [np.ones((2, 2)), np.zeros((4, 4)), np.ones((3, 2, 2))])
def test_reversible_monodromy_singular(Phi):
    with pytest.raises(ValueError, match="Phi_half must be non-singular"):
        core.reversible_monodromy(Phi)


@pytest.mark.parametrize("x1, phi1", [(np.ones(7), np.array([0.1, 0.2])),
                                      (np.ones((2, 3)), np.ones(2)), (np.ones(3), np.ones(4))])
def test_modal_q1_shapes(x1, phi1):
    with pytest.raises(ValueError, match="x1.*phi1|phi1.*x1"):
        projection.modal_q1(paper_model(), x1, phi1)


GOOD = dict(key="k", value=1.0, unit="-", seed="Neubauer 1963", source="p. 1", description="d")


@pytest.mark.parametrize("field, value", [("seed", float("nan")), ("source", None),
                                          ("description", True), ("unit", 1 + 1j)])
def test_published_text_fields(field, value):
    with pytest.raises(ValueError, match=f"{field} must be a string"):
        Published(**{**GOOD, field: value})


def test_published_get_unknown_key():
    with pytest.raises(ValueError, match="key: no published entry"):
        published.get("no.such.entry")


@pytest.mark.parametrize("kw, match", [({"computed": None}, "computed must be"),
                                       ({"tolerance": True}, "tolerance must"),
                                       ({"computed": 1 + 1j}, "computed must be"),
                                       ({"tolerance": np.ones(2)}, "tolerance must be")])
def test_row_from_published_numbers(kw, match):
    entry = Published(**GOOD)
    args = {"computed": 1.0, "tolerance": 0.1, **kw}
    with pytest.raises(ValueError, match=match):
        rows.row_from_published(entry, **args)


@pytest.mark.parametrize("kw, match", [({"seed": "Somebody 2000"}, "seed must be one of"),
                                       ({"note": None}, "note must be a string"),
                                       ({"topic": 3.0}, "topic must be a string")])
def test_row_fields(kw, match):
    base = dict(item="i", seed="Neubauer 1963", source="p. 1", published=1.0, computed=1.0,
                unit="-", tolerance=0.1)
    with pytest.raises(ValueError, match=match):
        rows.Row(**{**base, **kw})


@pytest.mark.parametrize("field", ["pattern", "reason", "claim"])
def test_claim_text_fields(field):
    base = dict(seed="Neubauer 1963", claim="c", source="p. 1", section="s", topic="t",
                pattern="x", reason="r")
    with pytest.raises(ValueError, match=f"{field} must be a string"):
        Claim(**{**base, field: None})


def test_plotting_axes_and_names():
    fig, ax = plt.subplots()
    try:
        with pytest.raises(ValueError, match="ax must be a matplotlib Axes"):
            plotting.deg_axis(None)
        with pytest.raises(ValueError, match="axis must be 'x' or 'y'"):
            plotting.reference_line(ax, 1.0, "a", axis=np.array(["x", "y"]))
        with pytest.raises(ValueError, match="ls must be a string"):
            plotting.reference_line(ax, 1.0, "a", ls=np.ones(2))
        with pytest.raises(ValueError, match="which must be 'x', 'y' or 'both'"):
            plotting.tidy_log_axis(ax, which=np.array(["x"]))
        with pytest.raises(ValueError, match="name must be a string"):
            plotting.save_csv(pd.DataFrame({"a": [1]}), float("nan"))
        with pytest.raises(ValueError, match="folder must be a path"):
            plotting.save_csv(pd.DataFrame({"a": [1]}), "x", folder=float("nan"))
    finally:
        plt.close(fig)


@pytest.mark.parametrize("kw, match", [
    ({"columns": float("nan")}, "columns must be a non-empty list of column names"),
    ({"labels": float("nan")}, "labels must be a mapping"),
    ({"units": ["a"]}, "units must be a mapping"),
    ({"formats": 3}, "formats must be a mapping"),
    ({"badges": float("nan")}, "badges must be a list of column names"),
    ({"html_columns": [1, 2]}, "html_columns must be a list of column names"),
])
def test_table_argument_types(kw, match):
    with pytest.raises(ValueError, match=match):
        tables.table(pd.DataFrame({"a": [1.0], "b": ["x"]}), **kw)
