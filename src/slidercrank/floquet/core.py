"""Monodromy and Floquet multipliers of periodic linear systems ``x' = A(t) x``.

One core for every caller, of any size (a single mode, coupled modes, damping), vectorised over
a batch of parameter points (every array operation acts on the whole batch):

* :func:`monodromy` -- the fundamental matrix over ``[t0, t1]`` by a fourth-order Magnus method
  at the two Gauss-Legendre points of each step.  For 2 x 2 systems the classical Magnus-4
  exponent ``Omega = h/2 (A1 + A2) + sqrt(3)/12 h^2 [A2, A1]`` is exponentiated exactly in
  closed form (``expm2``); for larger systems the commutator-free form
  ``exp(h (a1 A1 + a2 A2)) exp(h (a2 A1 + a1 A2))`` (``a1,2 = 1/4 -+ sqrt(3)/6``) uses
  either a general matrix exponential or, for second-order systems
  ``A = [[0, I], [-K, 0]]`` with symmetric ``K``, the exact exponential through the
  eigen-decomposition of ``K`` (``expm_second_order``).  Interval ends may differ per
  batch point and the mesh may be graded towards both ends (``x^2 (3 - 2 x)``), which restores
  an order of about 3 (measured 2.95-2.98 from 64 to 512 steps; about 1.5 on a uniform mesh)
  across a square-root kink of the coefficients at an end.
* :func:`monodromy_rk4` -- the same fundamental matrix by classical RK4 on given coefficient
  samples (step ends and midpoints), for systems integrated by RK4 elsewhere.
* :func:`reversible_monodromy` -- for time-reversible systems (``A(-t) = -D A(t) D`` with
  ``D = diag(1, -1)`` blocks, e.g. an undamped oscillator with an even stiffness), the
  monodromy ``M = D Phi(T/2)^-1 D Phi(T/2)`` from half a period.
* :func:`multipliers`, :func:`spectral_radius`, :func:`periodic_state` (the periodic solution
  of the forced system ``y(T) = M y(0) + p``).

Hill's method (Fourier truncation of the periodic coefficient) is in
:mod:`slidercrank.floquet.hill`.  Units: whatever ``t`` and ``A`` are in.
"""
from __future__ import annotations

import numpy as np

from .._validate import choice, finite, flag, integer_at_least, positive, scalar
from ..numerics.rk4 import compose, rk4_step_maps


def _square(name, M, min_ndim=2):
    M = finite(name, M)
    if M.ndim < min_ndim or M.shape[-1] != M.shape[-2] or M.shape[-1] == 0:
        raise ValueError(f"{name} must be an array of square matrices (..., d, d), got shape {M.shape}")
    return M

__all__ = ["monodromy", "monodromy_rk4", "reversible_monodromy", "multipliers",
           "spectral_radius", "periodic_state"]

#: Offsets of the two Gauss-Legendre nodes from a step's midpoint, in steps: -+ sqrt(3)/6.
GAUSS = np.sqrt(3.0) / 6.0
_CF1, _CF2 = 0.25 - GAUSS, 0.25 + GAUSS


# -- exact exponentials ---------------------------------------------------------------------------
def expm2(o00, o01, o10, o11):
    """Exact exponential of stacked 2 x 2 matrices ``[[o00, o01], [o10, o11]]`` (entries as
    arrays of one broadcast shape); returns the four entries of ``exp``.

    ``exp = e^tau (cosh x I + sinh(x)/x M)`` for ``M`` the traceless part, ``x^2 = -det M``
    (cos and sin where ``x^2 < 0``, the series of ``sinh(x)/x`` below ``x = 1e-8``).  The
    hyperbolic (or the trigonometric) functions are skipped when no entry uses them, and
    ``e^tau`` when every ``tau`` is exactly 0 (a traceless exponent, as for an undamped
    oscillator: every product with ``e^0 = 1`` is exact); the floating-point signals are those
    of evaluating both branches everywhere (the cosh of a huge ``x`` overflows even where the
    cos is used: callers that run under ``overflow_is_error`` report that as a too-large input).
    """
    tau = 0.5 * (o00 + o11)
    traceless = not tau.any()
    m00 = o00 if traceless else o00 - tau          # x - 0.0 is x, bit for bit
    d2 = m00 * m00 + o01 * o10
    x = np.sqrt(np.abs(d2))
    pos = d2 > 0
    if pos.all():
        ch, sn = np.cosh(x), np.sinh(x)
        if not np.isfinite(x).all():
            np.cos(x)       # the unused cos: its invalid-value signal where x is inf
    elif not pos.any():
        ch, sn = np.cos(x), np.sin(x)
        if x.max() > 710.0:
            np.cosh(x)      # the unused cosh: its overflow, raised where the caller asks
    else:
        ch, sn = np.where(pos, np.cosh(x), np.cos(x)), np.where(pos, np.sinh(x), np.sin(x))
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        if x.min() >= 1e-8:                         # no entry takes the series branch
            sh = sn / x
        else:
            sh = np.where(x < 1e-8, 1.0 + d2 / 6.0, sn / x)
    if traceless:
        shm = sh * m00
        return ch + shm, sh * o01, sh * o10, ch - shm
    e = np.exp(tau)
    return e * (ch + sh * m00), e * sh * o01, e * sh * o10, e * (ch - sh * m00)


def expm_second_order(P, Q):
    """``exp([[0, P I], [-Q, 0]])`` for scalar (or batch-shaped) ``P`` and stacked symmetric ``Q`` (exact, by the
    eigen-decomposition of ``P Q``); shape ``Q.shape[:-2] + (2m, 2m)``."""
    P = np.asarray(P, dtype=float)
    if P.ndim:
        P = P[..., None, None]
    lam, V = np.linalg.eigh(P * Q)
    x = np.sqrt(np.abs(lam))
    pos = lam >= 0
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        c = np.where(pos, np.cos(x), np.cosh(x))
        sx = np.where(x < 1e-8, 1.0, np.where(pos, np.sin(x), np.sinh(x)) / x)
    if not (np.all(np.isfinite(c)) and np.all(np.isfinite(sx))):
        worst = float(np.max(x[~pos])) if np.any(~pos) else float("nan")
        raise ValueError(f"P Q has a negative eigenvalue of size {worst**2:.3g}: the step exponential "
                         f"grows as exp({worst:.3g}) and overflows; use more steps")
    Vt = np.swapaxes(V, -1, -2)
    C = (V * c[..., None, :]) @ Vt
    Sm = (V * sx[..., None, :]) @ Vt
    return np.concatenate([np.concatenate([C, P * Sm], -1),
                           np.concatenate([-Q @ Sm, C], -1)], -2)


def _expm_general(X):
    from scipy.linalg import expm

    return expm(X)


# -- monodromy ------------------------------------------------------------------------------------
def _grade(x):
    return x * x * (3.0 - 2.0 * x)


def monodromy(A, t0=0.0, t1=2 * np.pi, steps=256, graded=False, exponential="general",
              shape=None):
    """Fundamental matrix ``Phi(t1)`` of ``x' = A(t) x``, ``Phi(t0) = I``, by Magnus-4 steps.

    Parameters
    ----------
    A : callable
        ``A(t)`` for ``t`` a float or an array of the batch shape, returning the coefficient
        matrix, shape ``batch + (d, d)`` (or ``(d, d)``, broadcast); for 2 x 2 systems also a
        tuple ``(a00, a01, a10, a11)`` of scalars or batch arrays.  Periodic for a monodromy;
        any ``t0 < t1`` otherwise.  A 2 x 2 tuple-form ``A`` that is pointwise in ``t`` may
        carry the attribute ``_vector_t = True``: it is then also called with an array of
        angles of shape ``(steps,) + (1,) * len(batch)`` and returns entries of that shape
        broadcast against the batch (fewer Python calls for small batches).
    t0, t1 : float or array_like
        Interval ends, scalars or arrays of the batch shape (per-point intervals).
    steps : int
        Magnus steps, >= 1.
    graded : bool
        Mesh graded by ``x^2 (3 - 2 x)`` towards both ends (order about 3 across a square-root
        kink of ``A`` at an end, instead of about 1.5); uniform otherwise.
    exponential : {"general", "second_order"}
        For ``d > 2``: scipy's ``expm``, or the exact exponential of a second-order system
        ``A = [[0, I], [-K, 0]]`` with symmetric ``K`` (``expm_second_order``).
        2 x 2 systems always use the closed form ``expm2``.
    shape : tuple, optional
        Batch shape (default: from ``A(t0)`` and the interval ends).

    Returns
    -------
    numpy.ndarray
        ``batch + (d, d)``.
    """
    if not callable(A):
        raise ValueError(f"A must be a callable t -> coefficient matrix, got {type(A).__name__}")
    t0, t1 = finite("t0", t0), finite("t1", t1)
    if np.any(t1 < t0):
        raise ValueError("t1 must be >= t0 at every point of the batch (t1 = t0: the identity)")
    steps = integer_at_least("steps", steps, 1)
    graded = flag("graded", graded)
    exponential = choice("exponential", exponential, ("general", "second_order"))
    if shape is not None and (not isinstance(shape, tuple) or not all(
            isinstance(s, (int, np.integer)) and not isinstance(s, (bool, np.bool_)) and s >= 0
            for s in shape)):
        raise ValueError(f"shape must be a tuple of non-negative integers (the batch shape), "
                         f"got {shape!r}")
    A0 = A(t0 + 0.0 * (t1 - t0))
    if isinstance(A0, tuple):
        if shape is None:
            shape = np.broadcast_shapes(*(np.shape(a) for a in A0), t0.shape, t1.shape)
        return _magnus2(A, t0, t1, steps, graded, tuple(shape))
    A0 = np.asarray(A0)
    d = A0.shape[-1]
    batch = np.broadcast_shapes(A0.shape[:-2], t0.shape, t1.shape) if shape is None else tuple(shape)
    if d == 2:
        return _magnus2(A, t0, t1, steps, graded, batch)
    m = d // 2
    Phi = np.broadcast_to(np.eye(d), batch + (d, d)).copy()
    size = int(np.prod(batch, dtype=np.int64)) if batch else 1
    if exponential == "second_order" and size <= _SECOND_ORDER_BLOCKED:
        return _second_order_blocked(A, t0, t1, steps, graded, batch, Phi, m)
    for j in range(steps):
        ta, tb, h = _points(t0, t1, j, steps, graded)
        A1, A2 = np.asarray(A(ta)), np.asarray(A(tb))
        hh = h[..., None, None] if np.ndim(h) else h
        if exponential == "second_order":
            # A = [[0, I], [-K, 0]]: h (c A1 + c' A2) = [[0, h/2 I], [-h (c K1 + c' K2), 0]]
            Eb = expm_second_order(0.5 * h, -(hh * (_CF2 * A1 + _CF1 * A2))[..., m:, :m])
            Ea = expm_second_order(0.5 * h, -(hh * (_CF1 * A1 + _CF2 * A2))[..., m:, :m])
        else:
            Eb = _expm_general(hh * (_CF2 * A1 + _CF1 * A2))
            Ea = _expm_general(hh * (_CF1 * A1 + _CF2 * A2))
        Phi = Ea @ (Eb @ Phi)
    return Phi


def _second_order_blocked(A, t0, t1, steps, graded, batch, Phi, m):
    """The second-order Magnus loop of :func:`monodromy` with the coefficients and the step
    exponentials of a block of steps formed at once (a small batch otherwise pays Python per
    step); every exponential is the one of the step-by-step loop and the product is taken in
    the same order, so the result is the same to the last bit."""
    d = 2 * m
    per = int(np.prod(batch, dtype=np.int64)) if batch else 1
    block = max(1, min(steps, _BLOCK_POINTS // (per * d)))  # per <= _SECOND_ORDER_BLOCKED
    shape = tuple(batch) + (d, d)
    for j0 in range(0, steps, block):
        js = range(j0, min(steps, j0 + block))
        ta, tb, h = _points_block(t0, t1, js, steps, graded)
        A1 = np.stack([np.broadcast_to(np.asarray(A(t)), shape) for t in ta])
        A2 = np.stack([np.broadcast_to(np.asarray(A(t)), shape) for t in tb])
        h = np.array(h, dtype=float)                    # (block,) + the shape of one h
        hh = h.reshape(h.shape + (1,) * (A1.ndim - h.ndim))
        P = 0.5 * h                                     # expm_second_order appends (1, 1)
        P = P.reshape(P.shape + (1,) * (A1.ndim - 2 - P.ndim))
        Eb = expm_second_order(P, -(hh * (_CF2 * A1 + _CF1 * A2))[..., m:, :m])
        Ea = expm_second_order(P, -(hh * (_CF1 * A1 + _CF2 * A2))[..., m:, :m])
        for i in range(len(js)):
            Phi = Ea[i] @ (Eb[i] @ Phi)
    return Phi


def _nodes(t0, t1, j, steps, graded):
    """The two Gauss points of step ``j`` (an integer or an array of them) and its length."""
    if graded:
        ts = t0 + (t1 - t0) * _grade(j / steps)
        h = (t1 - t0) * (_grade((j + 1) / steps) - _grade(j / steps))
        ta, tb = ts + h * (0.5 - GAUSS), ts + h * (0.5 + GAUSS)
    else:
        h = (t1 - t0) / steps
        ta, tb = t0 + h * (j + 0.5 - GAUSS), t0 + h * (j + 0.5 + GAUSS)
    return ta, tb, h


def _points(t0, t1, j, steps, graded):
    """The two Gauss points of step ``j`` and its length."""
    ta, tb, h = _nodes(t0, t1, j, steps, graded)
    if np.ndim(h) == 0:
        h, ta, tb = float(h), float(ta), float(tb)
    return ta, tb, h


#: Batch points x steps per block of the step-vectorised 2 x 2 Magnus product (memory bound).
_BLOCK_POINTS = 1 << 12
#: Largest batch whose second-order steps are formed a block at a time (larger batches gain
#: nothing: their per-step arrays are large already).
_SECOND_ORDER_BLOCKED = 128


def _points_block(t0, t1, js, steps, graded):
    """:func:`_points` for the steps ``js`` at once: lists of the Gauss points and step lengths
    (Python floats for scalar interval ends), the same numbers as step by step."""
    if np.ndim(t0) or np.ndim(t1):
        pts = [_points(t0, t1, j, steps, graded) for j in js]
        return [p[0] for p in pts], [p[1] for p in pts], [p[2] for p in pts]
    j = np.arange(js.start, js.stop)
    ta, tb, h = _nodes(t0, t1, j, steps, graded)
    return ta.tolist(), tb.tolist(), np.broadcast_to(h, j.shape).tolist()


def _magnus2(A, t0, t1, steps, graded, batch):
    """2 x 2 Magnus-4 with exact exponentials, component-wise.

    The coefficients at the Gauss points, the Magnus exponents and their exponentials are formed
    for a block of steps at once (one array operation per block instead of one per step, which is
    what a small batch costs); the product of the step exponentials is then taken step by step in
    the order of :func:`_magnus2_stepwise`, with the same floating-point operations, so the result
    is the same to the last bit.
    """
    size = int(np.prod(batch, dtype=np.int64)) if batch else 1
    block = min(steps, _BLOCK_POINTS // max(size, 1))
    if block <= 1:                    # a large batch: the per-step arrays are already large
        return _magnus2_stepwise(A, t0, t1, steps, graded, batch)
    M = None
    for j0 in range(0, steps, block):
        js = range(j0, min(steps, j0 + block))
        ta, tb, h = _points_block(t0, t1, js, steps, graded)
        h = _stack_steps(h, batch)
        s = np.sqrt(3.0) / 12.0 * h * h
        hh = 0.5 * h
        if getattr(A, "_vector_t", False):
            # A takes all the block's angles at once, shaped (steps,) + (1,) * len(batch) (or
            # (steps,) + batch for per-point ends), and is pointwise in t: the same numbers
            tsh = (len(js),) + ((1,) * len(batch) if np.ndim(ta[0]) == 0 else np.shape(ta[0]))
            a, b, c, d = _entries(A(np.array(ta, dtype=float).reshape(tsh)))
            e, f, g, k = _entries(A(np.array(tb, dtype=float).reshape(tsh)))
        else:
            a, b, c, d = (_stack_steps(v, batch) for v in zip(*(_entries(A(t)) for t in ta)))
            e, f, g, k = (_stack_steps(v, batch) for v in zip(*(_entries(A(t)) for t in tb)))
        # Omega = h/2 (A1 + A2) + sqrt(3)/12 h^2 [A2, A1]  (constant 0/1 entries skip work)
        o00 = _add(_mul(hh, _add(a, e)), _mul(s, _sub(_add(_mul(e, a), _mul(f, c)), _add(_mul(a, e), _mul(b, g)))))
        o01 = _add(_mul(hh, _add(b, f)), _mul(s, _sub(_add(_mul(e, b), _mul(f, d)), _add(_mul(a, f), _mul(b, k)))))
        o10 = _add(_mul(hh, _add(c, g)), _mul(s, _sub(_add(_mul(g, a), _mul(k, c)), _add(_mul(c, e), _mul(d, g)))))
        o11 = _add(_mul(hh, _add(d, k)), _mul(s, _sub(_add(_mul(g, b), _mul(k, d)), _add(_mul(c, f), _mul(d, k)))))
        full = (len(js),) + tuple(batch)
        o00, o01, o10, o11 = (np.broadcast_to(o, full) for o in (o00, o01, o10, o11))
        E = np.stack(expm2(o00, o01, o10, o11), axis=1).reshape((len(js), 2, 2) + tuple(batch))
        for i in range(len(js)):
            Ej = E[i]
            if M is None:        # the first step: the product with the identity, as stepwise
                one, zero = np.ones(batch), np.zeros(batch)
                M = np.stack([np.stack([one, zero]), np.stack([zero, one])])
            # (E M)_ik = E_i0 M_0k + E_i1 M_1k: the four sums of the stepwise product at once
            M = Ej[:, 0:1] * M[0:1] + Ej[:, 1:2] * M[1:2]
    return _stack2(M[0, 0], M[0, 1], M[1, 0], M[1, 1])


def _stack_steps(values, batch):
    """Per-step values (floats, or arrays that broadcast to ``batch``) along a new leading axis,
    shaped ``(steps,) + (1, ...) + shape`` to broadcast against ``(steps,) + batch``; a constant
    Python float stays a float, so that the constant entries keep skipping work."""
    v0 = values[0]
    if isinstance(v0, float) and all(isinstance(v, float) and v == v0 for v in values):
        return v0
    shapes = {np.shape(v) for v in values}
    if len(shapes) == 1:
        (shape,) = shapes
        out = np.array(values, dtype=float)
    else:
        shape = np.broadcast_shapes(*shapes)
        out = np.stack([np.broadcast_to(np.asarray(v, dtype=float), shape) for v in values])
    return out.reshape(out.shape[:1] + (1,) * (len(batch) - len(shape)) + shape)


def _magnus2_stepwise(A, t0, t1, steps, graded, batch):
    """:func:`_magnus2` one step at a time (the path of large batches, and the reference form
    the tests compare the blocked product with)."""
    m00 = np.ones(batch)
    m01 = np.zeros(batch)
    m10 = np.zeros(batch)
    m11 = np.ones(batch)
    for j in range(steps):
        ta, tb, h = _points(t0, t1, j, steps, graded)
        s = np.sqrt(3.0) / 12.0 * h * h
        a, b, c, d = _entries(A(ta))
        e, f, g, k = _entries(A(tb))
        # Omega = h/2 (A1 + A2) + sqrt(3)/12 h^2 [A2, A1]  (constant 0/1 entries skip work)
        hh = 0.5 * h
        o00 = _add(_mul(hh, _add(a, e)), _mul(s, _sub(_add(_mul(e, a), _mul(f, c)), _add(_mul(a, e), _mul(b, g)))))
        o01 = _add(_mul(hh, _add(b, f)), _mul(s, _sub(_add(_mul(e, b), _mul(f, d)), _add(_mul(a, f), _mul(b, k)))))
        o10 = _add(_mul(hh, _add(c, g)), _mul(s, _sub(_add(_mul(g, a), _mul(k, c)), _add(_mul(c, e), _mul(d, g)))))
        o11 = _add(_mul(hh, _add(d, k)), _mul(s, _sub(_add(_mul(g, b), _mul(k, d)), _add(_mul(c, f), _mul(d, k)))))
        if not isinstance(o00, np.ndarray) or o00.shape != batch:
            o00, o01, o10, o11 = (np.broadcast_to(o, batch) for o in np.broadcast_arrays(o00, o01, o10, o11))
        e00, e01, e10, e11 = expm2(o00, o01, o10, o11)
        m00, m01, m10, m11 = (e00 * m00 + e01 * m10, e00 * m01 + e01 * m11,
                              e10 * m00 + e11 * m10, e10 * m01 + e11 * m11)
    return _stack2(m00, m01, m10, m11)


def _zero(x):
    return isinstance(x, float) and x == 0.0


def _one(x):
    return isinstance(x, float) and x == 1.0


def _mul(x, y):
    if _zero(x) or _zero(y):
        return 0.0
    if _one(x):
        return y
    if _one(y):
        return x
    return x * y


def _add(x, y):
    if _zero(x):
        return y
    if _zero(y):
        return x
    return x + y


def _sub(x, y):
    if _zero(y):
        return x
    if _zero(x):
        return -y
    return x - y


def _entries(A):
    """The four entries of a 2 x 2 coefficient: an array ``(..., 2, 2)`` or a tuple of four
    (scalars or arrays; constant entries as Python floats save array operations)."""
    if isinstance(A, tuple):
        return A
    A = np.asarray(A)
    return A[..., 0, 0], A[..., 0, 1], A[..., 1, 0], A[..., 1, 1]


def _stack2(m00, m01, m10, m11):
    return np.stack([np.stack([m00, m01], -1), np.stack([m10, m11], -1)], -2)


def monodromy_rk4(A, h):
    """Fundamental matrix over the sampled interval by classical RK4.

    Parameters
    ----------
    A : numpy.ndarray
        Coefficients at the step ends and midpoints, ``batch + (2 N + 1, d, d)`` (even
        indices: the N + 1 step points; odd: the midpoints).
    h : float
        Step.

    Returns
    -------
    numpy.ndarray
        ``batch + (d, d)``: the product of the N RK4 step matrices.
    """
    A = _square("A", A, min_ndim=3)
    if A.shape[-3] < 3 or A.shape[-3] % 2 == 0:
        raise ValueError(f"A must hold 2 N + 1 >= 3 samples (step ends and midpoints) along axis -3, "
                         f"got {A.shape[-3]}")
    h = float(positive("h", scalar("h", h)))
    M, _ = rk4_step_maps(A[..., 0:-1:2, :, :], A[..., 1::2, :, :], A[..., 2::2, :, :], h)
    return compose(M)


def reversible_monodromy(Phi_half):
    """Monodromy ``M = D Phi^-1 D Phi`` of a time-reversible system from ``Phi = Phi(T/2)``.

    ``D = diag(I, -I)`` (positions even, velocities odd); valid when ``A(-t) = -D A(t) D``,
    e.g. ``x = (q, q')`` with an even stiffness and no damping.  ``Phi_half`` has shape
    ``batch + (2m, 2m)``.
    """
    Phi = _square("Phi_half", Phi_half)
    d = Phi.shape[-1]
    if d % 2:
        raise ValueError(f"Phi_half must have an even size 2m (positions, velocities), got {d}")
    if d == 2:
        u1, u2, du1, du2 = Phi[..., 0, 0], Phi[..., 0, 1], Phi[..., 1, 0], Phi[..., 1, 1]
        det = u1 * du2 - u2 * du1
        if np.any(det == 0):
            raise ValueError("Phi_half must be non-singular (a fundamental matrix), got det = 0")
        M00 = (u1 * du2 + u2 * du1) / det
        return _stack2(M00, 2 * u2 * du2 / det, 2 * u1 * du1 / det, M00)
    D = np.diag(np.r_[np.ones(d // 2), -np.ones(d - d // 2)])
    try:
        return D @ np.linalg.solve(Phi, D @ Phi)
    except np.linalg.LinAlgError:
        raise ValueError("Phi_half must be non-singular (a fundamental matrix), got a singular "
                         "matrix") from None


def multipliers(M):
    """Floquet multipliers (eigenvalues of the monodromy ``M``, ``batch + (d, d)``), sorted by
    decreasing modulus; complex, ``batch + (d,)``."""
    mu = np.linalg.eigvals(_square("M", M))
    order = np.argsort(-np.abs(mu), axis=-1)
    return np.take_along_axis(mu, order, axis=-1)


def spectral_radius(M):
    """``max |mu|``: the growth factor per period (``< 1``: every solution decays)."""
    return np.max(np.abs(np.linalg.eigvals(_square("M", M))), axis=-1)


def periodic_state(M, p):
    """Initial state ``y0`` of the periodic solution of ``y(T) = M y(0) + p``:
    ``y0 = (I - M)^-1 p`` (batch over leading axes)."""
    M = _square("M", M)
    p = finite("p", p)
    d = M.shape[-1]
    if p.shape[-1:] != (d,):
        raise ValueError(f"p must have the last dimension d = {d} of M, got shape {p.shape}")
    return np.linalg.solve(np.eye(d) - M, p[..., None])[..., 0]

