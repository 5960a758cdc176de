"""Symbolic part of Ansari & Khan's model (1986, eqs 2-8): Lagrange's equations of the pendulum
on a sprung piston, the printed eqs (4), and the period average of the Lagrangian under the
two-harmonic Ritz ansatz (eqs 5-7), all derived with sympy.

The symbols are those of the paper: ``M_p, M_c`` (lumped masses), ``l`` (rod length), ``K =
k + ke`` (piston spring), ``C`` (damper), ``g``; ``x(t)`` piston oscillation, ``phi(t)`` rod
angle; Ritz amplitudes ``B_1, B_2``, mode components ``X_1, X_2`` (normalised by ``Phi = 1``).
The numeric model (:mod:`slidercrank.pendulum.model`) evaluates the coefficients generated here.
"""
from __future__ import annotations

import functools

import numpy as np
import sympy as sp

from .._validate import flag

__all__ = ["SYM", "lagrange_equations", "printed_equations", "averaged_lagrangian"]

_t = sp.Symbol("t", real=True)
SYM = dict(zip(("Mp", "Mc", "l", "K", "C", "g"), sp.symbols("M_p M_c l K C g", positive=True)))


@functools.lru_cache(maxsize=None)
def lagrange_equations():
    """Lagrange's equations of T, V and F_R (eqs 2), derived with sympy.

    Returns
    -------
    tuple of sympy.Expr
        ``(E_x, E_phi)``: the left-hand sides ``d/dt dL/dqdot - dL/dq + dF_R/dqdot`` for
        ``q = x`` and ``q = phi`` (set ``E_x = F(t)``, ``E_phi = 0``), functions of
        ``x(t)``, ``phi(t)``.  ``E_phi`` is the moment equation; divided by ``Mc l`` it is the
        paper's second eq (4).
    """
    Mp, Mc, l, K, C, g = (SYM[n] for n in ("Mp", "Mc", "l", "K", "C", "g"))
    x = sp.Function("x")(_t)
    ph = sp.Function("phi")(_t)
    xd, phd = x.diff(_t), ph.diff(_t)
    T = sp.Rational(1, 2) * Mp * xd**2 + sp.Rational(1, 2) * Mc * (
        xd**2 + l**2 * phd**2 + 2 * l * xd * phd * sp.cos(ph))
    V = sp.Rational(1, 2) * K * x**2 + Mc * g * l * (1 - sp.cos(ph))
    FR = C * xd**2
    L = T - V
    out = []
    for q in (x, ph):
        qd = q.diff(_t)
        out.append(sp.expand(sp.diff(L.diff(qd), _t) - L.diff(q) + FR.diff(qd)))
    return tuple(out)


def printed_equations():
    """Eqs (4) as printed (read from the OCR), for comparison with :func:`lagrange_equations`.

    Returns
    -------
    tuple of sympy.Expr
        ``(Mp + Mc) xddot + Mc l (phiddot cos(phi) - phidot^2 sin(phi)) + K x + 2 C xdot`` and
        ``l phiddot + xddot cos(phi) + g sin(phi)``.
    """
    Mp, Mc, l, K, C, g = (SYM[n] for n in ("Mp", "Mc", "l", "K", "C", "g"))
    x = sp.Function("x")(_t)
    ph = sp.Function("phi")(_t)
    return (sp.expand((Mp + Mc) * x.diff(_t, 2)
                      + Mc * l * (ph.diff(_t, 2) * sp.cos(ph) - ph.diff(_t) ** 2 * sp.sin(ph))
                      + K * x + 2 * C * x.diff(_t)),
            sp.expand(l * ph.diff(_t, 2) + x.diff(_t, 2) * sp.cos(ph) + g * sp.sin(ph)))


def _average(expr, z):
    """Mean over one period of a trigonometric polynomial written in ``z = exp(i w t)``."""
    num, den = sp.fraction(sp.together(sp.expand(expr)))
    # den is a monomial c z^n: the mean is the z^n coefficient of num divided by c
    pden = sp.Poly(den, z)
    (n,), c = pden.terms()[0]
    pnum = sp.Poly(sp.expand(num), z)
    return sp.expand(pnum.coeff_monomial(z**n) / c)


def averaged_lagrangian(gravity_sign: int = 1, quartic_gravity: bool = True):
    """Average over one period of the Lagrangian under the Ritz ansatz (5)-(6), with sympy.

    Parameters
    ----------
    gravity_sign : {1, -1}
        +1: the potential ``+Mc g l (1 - cos(phi))`` of eqs (2) (consistent); -1: its sign
        flipped, the reading that reproduces the printed formulas (8), (10)-(12).
    quartic_gravity : bool
        Keep the ``-phi^4/24`` term of ``1 - cos(phi)`` (consistent) or drop it (printed).

    Returns
    -------
    sympy.Expr
        ``Lbar`` in the symbols ``M_p, M_c, l, K, g, w, B_1, B_2, X_1, X_2`` (``X_j`` the piston
        components of the modes with ``Phi^(j) = 1``), to fourth order in ``B``.
    """
    _check_variant(gravity_sign, quartic_gravity)
    return _averaged_lagrangian(gravity_sign, quartic_gravity)


@functools.lru_cache(maxsize=None)
def _averaged_lagrangian(gravity_sign, quartic_gravity):
    """:func:`averaged_lagrangian` once per (validated) variant."""
    Mp, Mc, l, K, g = (SYM[n] for n in ("Mp", "Mc", "l", "K", "g"))
    w, B1, B2, X1, X2 = sp.symbols("w B_1 B_2 X_1 X_2", real=True)
    z = sp.Symbol("z")
    s1, c1 = (z - 1 / z) / (2 * sp.I), (z + 1 / z) / 2
    s2, c2 = (z**2 - z**-2) / (2 * sp.I), (z**2 + z**-2) / 2
    q1, q2 = B1 * s1, B2 * s2
    q1d, q2d = B1 * w * c1, B2 * 2 * w * c2
    x, xd = X1 * q1 + X2 * q2, X1 * q1d + X2 * q2d
    ph, phd = (q1 + q2) / l, (q1d + q2d) / l
    cos_T = 1 - ph**2 / 2                                  # kinetic coupling, 4th order overall
    one_minus_cos = ph**2 / 2 - (ph**4 / 24 if quartic_gravity else 0)
    T = sp.Rational(1, 2) * (Mp + Mc) * xd**2 + sp.Rational(1, 2) * Mc * l**2 * phd**2 \
        + Mc * l * xd * phd * cos_T
    V = sp.Rational(1, 2) * K * x**2 + gravity_sign * Mc * g * l * one_minus_cos
    return sp.simplify(_average(T - V, z))


@functools.lru_cache(maxsize=None)
def _coefficient_functions(gravity_sign: int, quartic_gravity: bool):
    Lbar = averaged_lagrangian(gravity_sign, quartic_gravity)
    Mp, Mc, l, K, g = (SYM[n] for n in ("Mp", "Mc", "l", "K", "g"))
    w, B1, B2, X1, X2 = sp.symbols("w B_1 B_2 X_1 X_2", real=True)
    P = sp.Poly(Lbar, B1, B2)
    allowed = {(2, 0), (0, 2), (4, 0), (2, 2), (0, 4)}
    extra = [m for m in P.monoms() if m not in allowed and P.coeff_monomial(B1**m[0] * B2**m[1]) != 0]
    if extra:  # the symmetry argument of the module docstring says there are none
        raise RuntimeError(f"unexpected terms in the averaged Lagrangian: {extra}")
    names = {"a1": (2, 0), "a2": (0, 2), "c1": (4, 0), "c12": (2, 2), "c2": (0, 4)}
    args = (Mp, Mc, l, K, g, X1, X2, w)
    return {n: sp.lambdify(args, P.coeff_monomial(B1**m[0] * B2**m[1]), "numpy")
            for n, m in names.items()}


def _check_variant(gravity_sign, quartic_gravity):
    """Validate the switches of :func:`averaged_lagrangian` (before they reach the cache)."""
    if isinstance(gravity_sign, (bool, np.bool_)) or not isinstance(
            gravity_sign, (int, float, np.integer, np.floating)) or gravity_sign not in (1, -1):
        raise ValueError(f"gravity_sign must be 1 or -1, got {gravity_sign!r}")
    quartic_gravity = flag("quartic_gravity", quartic_gravity)
