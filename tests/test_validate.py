"""The shared validation helpers of ``slidercrank._validate`` that the modules call for shapes,
switches, free text and stored numbers: every wrong value is a ``ValueError`` naming the
parameter, every admissible value passes unchanged."""
import numpy as np
import pytest

from slidercrank._validate import broadcast, flag, not_boolean, text
from slidercrank.mechanism.kinematics import SliderCrank


# -- broadcast ------------------------------------------------------------------------------------
@pytest.mark.parametrize("arrays, match", [
    (dict(theta=np.zeros(3), omega=np.zeros(4)), r"theta, omega must broadcast together, got shapes theta \(3,\), omega \(4,\)"),
    (dict(x=np.zeros((2, 3)), theta=np.zeros(2)), r"x, theta must broadcast together.*x \(2, 3\), theta \(2,\)"),
    (dict(q=np.zeros(5), theta=np.zeros(5), r=np.zeros(2)), r"q, theta, r must broadcast together.*r \(2,\)"),
    (dict(theta=[[0.0, 1.0], [2.0]], omega=1.0), r"theta must be a regular \(non-ragged\) array"),
])
def test_broadcast_refuses_shapes(arrays, match):
    with pytest.raises(ValueError, match=match):
        broadcast(**arrays)


def test_broadcast_returns_the_common_shape():
    assert broadcast(theta=np.zeros(3), omega=2.0) == (3,)
    assert broadcast(x=np.zeros((4, 1)), theta=np.zeros(3)) == (4, 3)
    assert broadcast(a=1.0, b=2.0) == ()
    with pytest.raises(ValueError, match="at least one named array"):
        broadcast()


# -- flag -----------------------------------------------------------------------------------------
@pytest.mark.parametrize("value, shown", [
    (1, "1"), (0.0, "0.0"), ("no", "'no'"), (None, "None"), (float("nan"), "nan"),
    (np.array([True, False]), r"array of shape \(2,\)"),
])
def test_flag_refuses_non_booleans(value, shown):
    with pytest.raises(ValueError, match=rf"approx must be True or False, got {shown}"):
        flag("approx", value)


def test_flag_accepts_booleans():
    assert flag("approx", True) is True
    assert flag("approx", np.bool_(False)) is False


# -- text -----------------------------------------------------------------------------------------
@pytest.mark.parametrize("value, shown", [
    (None, "None"), (float("nan"), "nan"), (1.0 + 1.0j, r"\(1\+1j\)"), (True, "True"),
    (np.array(["a", "b"]), r"array of shape \(2,\)"),
])
def test_text_refuses_non_strings(value, shown):
    with pytest.raises(ValueError, match=rf"where must be a string, got {shown}"):
        text("where", value)


def test_text_accepts_strings():
    assert text("where", "") == ""
    assert text("where", "mode n = 1") == "mode n = 1"


# -- not_boolean ----------------------------------------------------------------------------------
@pytest.mark.parametrize("value, match", [
    (True, "w must hold numbers, got the boolean True"),
    (np.bool_(False), "w must hold numbers, got the boolean"),
    (np.array([True, False]), "w must hold numbers, got a boolean array"),
    (np.ones((2, 2), dtype=bool), "w must hold numbers, got a boolean array"),
])
def test_not_boolean_refuses_booleans(value, match):
    with pytest.raises(ValueError, match=match):
        not_boolean("w", value)


def test_not_boolean_passes_numbers_unchanged():
    a = np.arange(3.0)
    assert not_boolean("w", a) is a
    assert not_boolean("w", 1) == 1


# -- the helpers at work in the kinematics (their first user) -------------------------------------
@pytest.mark.parametrize("approx", [1, "yes", None, np.array([True])])
def test_kinematics_approx_is_a_flag(approx):
    m = SliderCrank(2.0, 12.0)
    with pytest.raises(ValueError, match="approx must be True or False"):
        m.piston_position(0.3, approx=approx)


@pytest.mark.parametrize("method", ["rod_angular_velocity", "rod_angular_acceleration",
                                    "piston_velocity", "piston_acceleration"])
def test_kinematics_shapes_named(method):
    m = SliderCrank(2.0, 12.0)
    with pytest.raises(ValueError, match=r"theta, omega must broadcast together"):
        getattr(m, method)(np.zeros(3), np.ones(4))


@pytest.mark.parametrize("r, L", [(np.array([1.0, 2.0]), np.array([6.0, 8.0, 12.0])),
                                  (np.ones((2, 3)), np.full(2, 6.0)),
                                  (np.ones(4), np.full((3, 1, 5), 6.0))])
def test_crank_rod_shapes_named(r, L):
    from slidercrank._validate import crank_rod
    with pytest.raises(ValueError, match=r"r, L must broadcast together, got shapes r \("):
        crank_rod(r, L)


# -- overflow_is_error ------------------------------------------------------------------------------
@pytest.mark.parametrize("compute, inputs, match", [
    (lambda: np.array(1e300) ** 2, dict(omega=1e300), r"omega too large: the computation overflows floating point \(omega = 1e\+300\)"),
    (lambda: 1e300 ** 2, dict(L=1e300), r"L too large: .*\(L = 1e\+300\)"),
    (lambda: np.cosh(np.array([1.0, 1e3])), dict(S=np.array([1.0, 1e3])), r"S too large: .*\(S = array of shape \(2,\)\)"),
    (lambda: np.exp(np.array(800.0)) * 0.0, dict(S=1.0, Z=2.0), r"S, Z too large: .*\(S = 1.0, Z = 2.0\)"),
])
def test_overflow_is_error(compute, inputs, match):
    from slidercrank._validate import overflow_is_error
    with pytest.raises(ValueError, match=match):
        with overflow_is_error(**inputs):
            compute()


def test_overflow_is_error_passes_results_and_inner_errstate():
    from slidercrank._validate import overflow_is_error
    with overflow_is_error(x=1.0):
        y = np.exp(np.array(10.0))
        with np.errstate(over="ignore"):      # an intended overflow keeps its own rule
            z = np.exp(np.array(800.0))
    assert y == pytest.approx(np.exp(10.0)) and np.isinf(z)
    with pytest.raises(KeyError):              # other errors pass through unchanged
        with overflow_is_error(x=1.0):
            raise KeyError("x")
