"""Classical fourth-order Runge-Kutta for linear systems: affine step maps, their prefix scan,
and the one step-stability rule every RK4 user shares.

For ``y' = A(t) y + f(t)`` one RK4 step is an affine map ``y_{k+1} = M_k y_k + b_k``; all
maps are built at once from the coefficients at the step ends and midpoints and composed by an
associative (Hillis-Steele) prefix scan, so a whole sweep costs ``log2(steps)`` array
operations instead of a Python loop over steps.  The result is RK4 exactly (up to round-off).

Step stability.  For the frozen-coefficient system ``y' = A y`` a step multiplies each
eigen-component by ``R(h lam)``, ``R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24``.  The rule
(:func:`check_rk4_step`): every eigenvalue of ``A(t)`` over the period with ``Re(lam) <= 0``
must satisfy ``|R(h lam / MARGIN)| <= 1`` (the step enlarged by ``1/MARGIN`` must still be
stable), and every growing eigenvalue (``Re(lam) > 0``: a physical instability, integrated
accurately only while the step resolves it) ``h |lam| < RK4_LIMIT``.  For an undamped
oscillator (``lam = +- i Omega``) this is ``h Omega < RK4_LIMIT = 2.8`` (RK4 is stable to
``2 sqrt 2``); damping moves the eigenvalues towards the negative real axis, where the limit
falls to ``2.785 MARGIN`` of ``|lam|`` -- and a heavily damped mode has ``|lam| ~ 2 eta Omega``,
so damping lowers the admissible step.
"""
from __future__ import annotations

import numpy as np

from .._validate import positive, scalar, text

__all__ = ["check_rk4_step", "max_stable_step", "RK4_LIMIT", "MARGIN"]

#: Largest ``h Omega`` admitted for an undamped oscillator (RK4 is stable up to 2 sqrt 2).
RK4_LIMIT = 2.8
#: Safety factor on the RK4 stability region (``RK4_LIMIT / (2 sqrt 2)``).
MARGIN = RK4_LIMIT / (2.0 * np.sqrt(2.0))
_TOL = 1e-12
#: A radius outside RK4's stability region (whose farthest point from 0 is at |z| = 2.96).
_OUTSIDE = 4.0
#: RK4's stability region contains the closed left half-disk of this radius (its boundary comes
#: closest to 0, at 2.6156, near arg z = 2.14; checked in the tests): steps with
#: ``h |lam| < SAFE_RADIUS * MARGIN`` pass the rule without evaluating ``R``.
SAFE_RADIUS = 2.5


def _mm(A, B):
    """Matrix products over leading axes; written out for 2 x 2 (np.matmul is slow there)."""
    if A.shape[-1] != 2:
        return A @ B
    out = np.empty(np.broadcast_shapes(A.shape, B.shape))
    out[..., 0, 0] = A[..., 0, 0] * B[..., 0, 0] + A[..., 0, 1] * B[..., 1, 0]
    out[..., 0, 1] = A[..., 0, 0] * B[..., 0, 1] + A[..., 0, 1] * B[..., 1, 1]
    out[..., 1, 0] = A[..., 1, 0] * B[..., 0, 0] + A[..., 1, 1] * B[..., 1, 0]
    out[..., 1, 1] = A[..., 1, 0] * B[..., 0, 1] + A[..., 1, 1] * B[..., 1, 1]
    return out


def _mv(A, v):
    """Matrix times vector over leading axes."""
    if A.shape[-1] != 2:
        return (A @ v[..., None])[..., 0]
    out = np.empty(np.broadcast_shapes(A.shape[:-1], v.shape))
    out[..., 0] = A[..., 0, 0] * v[..., 0] + A[..., 0, 1] * v[..., 1]
    out[..., 1] = A[..., 1, 0] * v[..., 0] + A[..., 1, 1] * v[..., 1]
    return out


def rk4_step_maps(A0, Am, A1, h, f0=None, fm=None, f1=None):
    """Affine maps ``(M, b)`` of RK4 steps of ``y' = A(t) y + f(t)``.

    Parameters
    ----------
    A0, Am, A1 : numpy.ndarray
        ``A`` at the step starts, midpoints and ends, ``(..., d, d)`` (any common leading shape,
        e.g. ``batch + (steps,)``).
    h : float
        Step.
    f0, fm, f1 : numpy.ndarray, optional
        Forcing at the same points, ``(..., d)``; omitted: homogeneous (``b = 0``).

    Returns
    -------
    (M, b) : tuple of numpy.ndarray
        ``(..., d, d)`` and ``(..., d)``: ``y_{k+1} = M y_k + b``.
    """
    d = A0.shape[-1]
    I = np.eye(d)
    K1 = A0
    K2 = _mm(Am, I + 0.5 * h * K1)
    K3 = _mm(Am, I + 0.5 * h * K2)
    K4 = _mm(A1, I + h * K3)
    M = I + h / 6.0 * (K1 + 2 * K2 + 2 * K3 + K4)
    if f0 is None:
        return M, np.zeros(M.shape[:-1])
    g1 = f0
    g2 = _mv(Am, 0.5 * h * g1) + fm
    g3 = _mv(Am, 0.5 * h * g2) + fm
    g4 = _mv(A1, h * g3) + f1
    return M, h / 6.0 * (g1 + 2 * g2 + 2 * g3 + g4)


def affine_prefix_scan(M, b):
    """Inclusive prefix composition of affine maps along axis ``-3`` of ``M`` (``-2`` of ``b``),
    in place: afterwards ``(M[k], b[k])`` maps ``y_0`` to ``y_{k+1}``.

    Composition: ``(M2, b2)`` after ``(M1, b1)`` is ``(M2 M1, M2 b1 + b2)`` (Hillis-Steele, about
    ``log2(steps)`` array operations).  Returns ``(M, b)``.
    """
    N = M.shape[-3]
    s = 1
    while s < N:
        Mn = _mm(M[..., s:, :, :], M[..., :-s, :, :])
        bn = _mv(M[..., s:, :, :], b[..., :-s, :]) + b[..., s:, :]
        M[..., s:, :, :] = Mn
        b[..., s:, :] = bn
        s *= 2
    return M, b


def compose(M, sequential=False):
    """Product ``M[N-1] ... M[1] M[0]`` of matrices along axis ``-3``: by pairwise (tree)
    reduction (``N - 1`` products in about ``log2(N)`` array operations), or, with
    ``sequential=True``, one step after the other (the round-off of a step-by-step recursion)."""
    P = np.asarray(M, dtype=float)
    if sequential:
        out = np.broadcast_to(np.eye(P.shape[-1]), P.shape[:-3] + P.shape[-2:]).copy()
        for k in range(P.shape[-3]):
            out = _mm(P[..., k, :, :], out)
        return out
    while P.shape[-3] > 1:
        if P.shape[-3] % 2:
            last = P[..., -1:, :, :]
            P = np.concatenate([_mm(P[..., 1:-1:2, :, :], P[..., 0:-1:2, :, :]), last], axis=-3)
        else:
            P = _mm(P[..., 1::2, :, :], P[..., 0::2, :, :])
    return P[..., 0, :, :]


def amplification(z):
    """RK4's stability function ``R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24``."""
    z = np.asarray(z)
    return 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)))


def step_ok(h, lam):
    """True per eigenvalue where the step ``h`` obeys the rule of the module docstring."""
    lam = np.asarray(lam, dtype=complex)
    grow = lam.real > 0
    with np.errstate(over="ignore", invalid="ignore"):   # a huge h lam: unstable, not an overflow
        z = h * lam
        w = z / MARGIN
    # RK4's stability region lies inside |w| < 2.96: beyond _OUTSIDE the step is unstable, and
    # R(w) is not evaluated there (it would overflow for a huge step or eigenvalue)
    far = ~(np.abs(w) < _OUTSIDE)
    stable = ~far & (np.abs(amplification(np.where(far, 0.0, w))) <= 1.0 + _TOL)
    return np.where(grow, np.abs(z) < RK4_LIMIT, stable)


def _eigenvalues(lam):
    try:
        kind = np.asarray(lam).dtype.kind
    except (TypeError, ValueError):
        kind = "O"
    if isinstance(lam, (bool, np.bool_)) or kind == "b":
        raise ValueError(f"lam must be (complex) eigenvalues, got a boolean ({lam!r})")
    try:
        lam = np.asarray(lam, dtype=complex).ravel()
    except (TypeError, ValueError):
        raise ValueError(f"lam must be an array of (complex) eigenvalues, got {lam!r}") from None
    if not np.all(np.isfinite(lam)):
        raise ValueError("lam must be finite (no NaN or inf eigenvalues)")
    return lam


def max_stable_step(lam, h_hint=None):
    """Largest step admitted by the rule for every eigenvalue in ``lam`` (bisection to 1e-10
    relative; RK4's region along a ray is an interval from 0 for these directions).

    Parameters
    ----------
    lam : array_like of complex
        Frozen-coefficient eigenvalues (any shape); complex values are the intended input,
        booleans are refused.
    h_hint : float, optional
        A step known to violate the rule (speeds up the bracket).

    Returns
    -------
    float
        ``inf`` when every eigenvalue is 0.
    """
    lam = _eigenvalues(lam)
    if h_hint is not None:
        h_hint = float(positive("h_hint", scalar("h_hint", h_hint)))
    big = float(np.max(np.abs(lam))) if lam.size else 0.0
    if big == 0.0:
        return float("inf")
    hi = 4.0 / big if h_hint is None else float(h_hint)
    while np.all(step_ok(hi, lam)):
        hi *= 2.0
    lo = hi / 2.0               # bracket from above: the limit may lie many octaves below h_hint
    while not np.all(step_ok(lo, lam)):
        hi, lo = lo, lo / 2.0
        if lo == 0.0:
            return 0.0
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if np.all(step_ok(mid, lam)):
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-10 * hi:
            break
    return lo


def check_rk4_step(h, lam, parameter="dtheta_deg", to_parameter=np.degrees, where="",
                   remedy="use a smaller step or an adaptive method"):
    """Raise if the RK4 step ``h`` violates the stability rule for an eigenvalue in ``lam``.

    Parameters
    ----------
    h : float
        The step (in the units of ``1/lam``).
    lam : array_like of complex
        Eigenvalues of the frozen coefficient matrix ``A(t)`` over the period (any shape);
        damping and every periodic term must be in them.
    parameter : str
        The caller's name of the step (for the message).
    to_parameter : callable
        Converts a step into the caller's units (default: rad -> deg).
    where : str
        Which case limits the step (for the message), e.g. ``"mode n = 1 at S = 0.2"``.
    remedy : str
        What to do instead (end of the message).

    Raises
    ------
    ValueError
        Naming ``parameter``, its value and the largest admissible value.
    """
    h = float(positive("h", scalar("h", h)))
    lam = _eigenvalues(lam)
    for name, value in (("parameter", parameter), ("where", where), ("remedy", remedy)):
        text(name, value)                  # parts of the message: a NaN must not be printed
    if not callable(to_parameter):
        raise ValueError(f"to_parameter must be a callable (step -> the caller's units), got "
                         f"{to_parameter!r}")
    if np.all(step_ok(h, lam)):
        return
    limit = max_stable_step(lam, h_hint=h)
    at = f" for {where}" if where else ""
    raise ValueError(f"{parameter} = {to_parameter(h):.6g} is beyond the RK4 stability limit{at}: "
                     f"need {parameter} < {to_parameter(limit):.4g} (the RK4 step rule with damping "
                     f"and the periodic stiffness: h Omega < {RK4_LIMIT} undamped; largest "
                     f"eigenvalue |lam| = {float(np.max(np.abs(lam))):.4g}); {remedy}")
