"""Input validation shared by every module.

Every public function checks its arguments with these helpers so that bad input fails
loudly with a `ValueError` that names the parameter, the value received and the admissible
range, instead of producing a silent NaN curve.
"""
from __future__ import annotations

import contextlib

import numpy as np

__all__ = ["finite", "positive", "nonnegative", "in_range", "integer_at_least", "choice", "scalar", "crank_rod",
           "broadcast", "flag", "text", "not_boolean", "overflow_is_error"]


def _show(value) -> str:
    arr = np.asarray(value)
    if arr.ndim == 0:
        return repr(arr.item())
    return f"array of shape {arr.shape}"


def finite(name: str, value) -> np.ndarray:
    """Return `value` as a float array; raise if it is non-numeric, boolean, complex or has
    NaN/inf.  Booleans and complex numbers are refused rather than read as 1.0 or cut to their
    real part."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be a real number, got the boolean {value!r}")
    try:
        raw = np.asarray(value) if not isinstance(value, (str, bytes)) else None
    except (TypeError, ValueError):   # ragged sequences and the like: reported below
        raw = None
    if raw is not None and raw.dtype.kind == "b":
        raise ValueError(f"{name} must hold real numbers, got a boolean array")
    if raw is not None and raw.dtype.kind == "c":
        raise ValueError(f"{name} must be real, got a complex value ({_show(value)})")
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number or array of real numbers, got {value!r}") from None
    if not np.all(np.isfinite(arr)):
        bad = arr[~np.isfinite(arr)].ravel()[0].item() if arr.ndim else arr.item()
        raise ValueError(f"{name} must be finite, got {bad!r} (in {_show(value)})")
    return arr


def scalar(name: str, value) -> float:
    """A single finite real number as a Python float (arrays, bools, complex refused)."""
    arr = finite(name, value)
    if arr.ndim != 0:
        raise ValueError(f"{name} must be a single number, got an array of shape {arr.shape}")
    return float(arr)


def positive(name: str, value) -> np.ndarray:
    """Finite and > 0 (elementwise)."""
    arr = finite(name, value)
    if np.any(arr <= 0):
        bad = arr[arr <= 0].ravel()[0].item()
        raise ValueError(f"{name} must be > 0, got {bad!r}; admissible range (0, inf)")
    return arr


def nonnegative(name: str, value) -> np.ndarray:
    """Finite and >= 0 (elementwise)."""
    arr = finite(name, value)
    if np.any(arr < 0):
        bad = arr[arr < 0].ravel()[0].item()
        raise ValueError(f"{name} must be >= 0, got {bad!r}; admissible range [0, inf)")
    return arr


def in_range(name: str, value, lo=-np.inf, hi=np.inf, lo_open=False, hi_open=False) -> np.ndarray:
    """Finite and inside [lo, hi] (open ends as requested), elementwise."""
    arr = finite(name, value)
    bad_lo = arr <= lo if lo_open else arr < lo
    bad_hi = arr >= hi if hi_open else arr > hi
    bad = bad_lo | bad_hi
    if np.any(bad):
        v = arr[bad].ravel()[0].item()
        left = "(" if lo_open else "["
        right = ")" if hi_open else "]"
        raise ValueError(f"{name} must lie in {left}{lo}, {hi}{right}, got {v!r}")
    return arr


def integer_at_least(name: str, value, minimum: int) -> int:
    """A Python int >= minimum (bools rejected)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")
    if value < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return int(value)


def choice(name: str, value, options) -> str:
    """One of a fixed set of strings (an array or an unhashable value is refused with the same
    message, not with numpy's ambiguous-truth error)."""
    try:
        ok = bool(value in options)
    except (TypeError, ValueError):
        ok = False
    if not ok:
        shown = _show(value) if isinstance(value, np.ndarray) else repr(value)
        raise ValueError(f"{name} must be one of {sorted(options)!r}, got {shown}")
    return value


def broadcast(**arrays) -> tuple:
    """The common shape of the named arrays (numpy's broadcasting rules); raise a ValueError
    naming every parameter and its shape if they do not broadcast together (numpy's own
    message names no parameter).  Call it as ``broadcast(theta=theta, omega=omega)``.

    Returns
    -------
    tuple
        The broadcast shape (``()`` for scalars).
    """
    if not arrays:
        raise ValueError("broadcast needs at least one named array")
    try:
        shapes = [np.shape(a) for a in arrays.values()]
    except ValueError:                    # a ragged sequence has no shape
        bad = [k for k, a in arrays.items() if not _has_shape(a)]
        raise ValueError(f"{', '.join(bad)} must be a regular (non-ragged) array") from None
    try:
        return tuple(np.broadcast_shapes(*shapes))
    except ValueError:
        shown = ", ".join(f"{k} {s}" for k, s in zip(arrays, shapes))
        raise ValueError(f"{', '.join(arrays)} must broadcast together, got shapes {shown}") from None


def _has_shape(value) -> bool:
    try:
        np.shape(value)
    except ValueError:
        return False
    return True


def flag(name: str, value) -> bool:
    """A boolean switch: ``True`` or ``False`` (Python or numpy boolean) as a Python bool.
    Numbers, strings, arrays and ``None`` are refused: a truthy ``1``, ``"no"`` or ``nan``
    must not silently select a branch."""
    if not isinstance(value, (bool, np.bool_)):
        shown = _show(value) if isinstance(value, np.ndarray) else repr(value)
        raise ValueError(f"{name} must be True or False, got {shown}")
    return bool(value)


def not_boolean(name: str, value):
    """Refuse a boolean or an array of booleans where numbers are stored (``True`` would be
    read as 1.0 by a conversion to float); return ``value`` unchanged otherwise."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must hold numbers, got the boolean {value!r}")
    if isinstance(value, np.ndarray) and value.dtype.kind == "b":
        raise ValueError(f"{name} must hold numbers, got a boolean array")
    return value


def text(name: str, value) -> str:
    """A string (free text: a label, a description of a method); anything else, ``None``
    included, is refused."""
    if not isinstance(value, str):
        shown = _show(value) if isinstance(value, np.ndarray) else repr(value)
        raise ValueError(f"{name} must be a string, got {shown}")
    return value


@contextlib.contextmanager
def overflow_is_error(**inputs):
    """Run the block with floating-point overflow raised, and report an overflow as a ValueError
    naming the inputs whose size drives it, e.g. ``with overflow_is_error(omega=omega): ...``:
    a huge but finite input must end neither in inf nor in numpy's bare overflow warning.
    Blocks inside that set their own ``np.errstate`` (an intended overflow) keep it."""
    try:
        with np.errstate(over="raise"):
            yield
    except (FloatingPointError, OverflowError):
        shown = ", ".join(f"{k} = {_show(v)}" for k, v in inputs.items())
        raise ValueError(f"{', '.join(inputs)} too large: the computation overflows floating "
                         f"point ({shown})") from None


def crank_rod(r, L):
    """Crank and rod length finite, positive and ``r < L`` (else the crank cannot turn fully and
    the mechanism locks); broadcasts over arrays; returns both as float arrays.  The one place
    this rule is written (``mechanism.kinematics.check_crank`` is its public face)."""
    r, L = positive("r", r), positive("L", L)
    broadcast(r=r, L=L)
    if np.any(r >= L):
        rb, Lb = np.broadcast_arrays(r, L)
        i = int(np.argmax(rb >= Lb)) if rb.ndim else 0
        rv, Lv = rb.ravel()[i].item(), Lb.ravel()[i].item()
        raise ValueError(f"r must be < L for the crank to turn fully (0 < r < L), got r = {rv!r}, L = {Lv!r}")
    return r, L
