"""Harmonic balance with every harmonic (the mean and the even ones included) for both
coordinates of Ansari & Khan's eqs (4), an analytic Jacobian, pseudo-arclength continuation in
the forcing frequency, Hill's method for the Floquet multipliers, and the location of folds and
symmetry-breaking points: the second method beside shooting
(:mod:`slidercrank.pendulum.fullperiod`, :mod:`slidercrank.pendulum.bifurcation`).

Ansatz, ``tau = w t``: ``q(tau) = a_0 + sum_{k=1..H} (a_k cos k tau + b_k sin k tau)`` for
``q = x`` (length unit) and ``q = phi`` (rad); unknowns ``c = (c_x, c_phi)``, ``2 (2H + 1)``
numbers.  The residuals of the Lagrange equations (derived with sympy from
:func:`slidercrank.pendulum.ritz.lagrange_equations`, ``E_x - F0 sin(tau)`` scaled by
``K l`` and ``E_phi`` by ``Mc g l``) are sampled at ``N`` equidistant phases (alternating
frequency-time, ``N = 4H + 8``) and projected on the same basis.  The Jacobian is exact: the
pointwise partial derivatives of the residuals with respect to ``q, q', q''`` (sympy) are
projected on the basis and its derivatives.

Symmetry ``y(tau) -> -y(tau + pi)``: odd harmonics form an invariant subspace (the symmetric
orbits); at a symmetric orbit the Jacobian splits into an odd block (its singularity: a fold)
and an even block (its singularity: a symmetry-breaking point).

Hill's method: perturbations ``e^{s tau} sum_k p_k e^{i k tau}`` (``|k| <= H``) of the linearised
equations ``A2 q'' + A1 q' + A0 q = 0`` give a quadratic eigenvalue problem for ``s`` with
Toeplitz matrices of the Fourier coefficients of ``A_j(tau)``; of its ``4 (2H + 1)`` roots the four
whose eigenvectors are most concentrated on low harmonics are the Floquet exponents, and the
multipliers are ``exp(2 pi s)``.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import pandas as pd
import scipy.linalg
import sympy as sp

from .._validate import choice, finite, flag, integer_at_least, positive, scalar
from .ritz import SYM, AnsariKhanModel, _t, lagrange_equations

__all__ = ["HBOrbit", "solve", "continue_hb", "hill_multipliers", "locate_hb",
           "symmetry_breaking_hb", "coefficients_of"]


def _check_model(model):
    if not isinstance(model, AnsariKhanModel):
        raise ValueError("model must be a slidercrank.pendulum.ritz.AnsariKhanModel, got "
                         f"{model!r} of type {type(model).__name__}")
    if getattr(model, "c_phi", 0.0) != 0:
        raise ValueError("model must have no pin damper (c_phi = 0): the harmonic balance "
                         "solves eqs (4) as derived, with the piston damper C only")
    return model


@functools.lru_cache(maxsize=None)
def _pointwise():
    """Numpy functions of ``(x, x1, x2, p, p1, p2, tau, w, F0, Mp, Mc, l, K, C, g)`` (``1, 2``:
    first and second tau-derivatives): the two scaled residuals, their 12 partials with respect
    to the six kinematic arguments, and their 2 partials with respect to ``w``."""
    Ex, Ephi = lagrange_equations()
    xf, pf = sp.Function("x")(_t), sp.Function("phi")(_t)
    x, x1, x2, p, p1, p2, tau, w, F0 = sp.symbols("x x1 x2 p p1 p2 tau w F0", real=True)
    Mp, Mc, l, K, C, g = (SYM[n] for n in ("Mp", "Mc", "l", "K", "C", "g"))
    rep = {xf.diff(_t, 2): w**2 * x2, pf.diff(_t, 2): w**2 * p2, xf.diff(_t): w * x1,
           pf.diff(_t): w * p1}
    e1 = (Ex.subs(rep).subs({xf: x, pf: p}) - F0 * sp.sin(tau)) / (K * l)
    e2 = Ephi.subs(rep).subs({xf: x, pf: p}) / (Mc * g * l)
    kin = (x, x1, x2, p, p1, p2)
    exprs = [e1, e2] + [sp.diff(e, v) for e in (e1, e2) for v in kin] + [sp.diff(e, w) for e in (e1, e2)]
    args = kin + (tau, w, F0, Mp, Mc, l, K, C, g)
    return sp.lambdify(args, exprs, "numpy", cse=True), args


@functools.lru_cache(maxsize=None)
def _basis(H):
    N = 4 * H + 8
    tau = 2 * np.pi * np.arange(N) / N
    k = np.arange(1, H + 1)
    c, s = np.cos(np.outer(tau, k)), np.sin(np.outer(tau, k))
    E = np.hstack((np.ones((N, 1)), c, s))
    dE = np.hstack((np.zeros((N, 1)), -s * k, c * k))
    ddE = np.hstack((np.zeros((N, 1)), -c * k**2, -s * k**2))
    P = E.T * np.concatenate(([1.0], np.full(2 * H, 2.0)))[:, None] / N   # projection
    return tau, E, dE, ddE, P


def _params(model):
    return (model.Mp, model.Mc, model.l, model.K, model.C, model.g)


def _pointwise_eval(model, c, w, F0, H):
    fun, _ = _pointwise()
    tau, E, dE, ddE, _ = _basis(H)
    m = 2 * H + 1
    cx, cp = c[:m], c[m:]
    vals = fun(E @ cx, dE @ cx, ddE @ cx, E @ cp, dE @ cp, ddE @ cp, tau, w, F0, *_params(model))
    return [np.broadcast_to(np.asarray(v, float), tau.shape) for v in vals]


def residual(model, c, w, F0, H):
    """``(R, dR/dc, dR/dw)`` of the harmonic balance at coefficients ``c`` (private helper)."""
    tau, E, dE, ddE, P = _basis(H)
    v = _pointwise_eval(model, c, w, F0, H)
    R = np.concatenate((P @ v[0], P @ v[1]))
    J = np.empty((2 * E.shape[1], 2 * E.shape[1]))
    m = E.shape[1]
    for i in range(2):              # equation
        d = v[2 + 6 * i: 8 + 6 * i]
        for j in range(2):          # coordinate
            B = d[3 * j][:, None] * E + d[3 * j + 1][:, None] * dE + d[3 * j + 2][:, None] * ddE
            J[i * m:(i + 1) * m, j * m:(j + 1) * m] = P @ B
    Rw = np.concatenate((P @ v[14], P @ v[15]))
    return R, J, Rw


@dataclass(frozen=True)
class HBOrbit:
    """A harmonic-balance orbit.

    Attributes
    ----------
    coefficients : ndarray, shape (2 (2H + 1),)
        ``(a_0, a_1..a_H, b_1..b_H)`` of ``x`` (length unit), then of ``phi`` (rad).
    omega, F0, rf : float
    harmonics : int
        ``H``.
    residual : float
        Max abs residual.
    """

    coefficients: np.ndarray
    omega: float
    F0: float
    rf: float
    harmonics: int
    residual: float

    def _ab(self, coord):
        H = self.harmonics
        c = self.coefficients[(2 * H + 1) * coord:(2 * H + 1) * (coord + 1)]
        return c[0], c[1:H + 1], c[H + 1:]

    @property
    def phi1(self) -> float:
        """First-harmonic amplitude of ``phi`` (rad), signed like its sine coefficient."""
        _, a, b = self._ab(1)
        return float(np.copysign(np.hypot(a[0], b[0]), b[0]))

    @property
    def x1(self) -> float:
        _, a, b = self._ab(0)
        return float(np.copysign(np.hypot(a[0], b[0]), b[0]))

    @property
    def phi_mean(self) -> float:
        return float(self._ab(1)[0])

    @property
    def phi2(self) -> float:
        _, a, b = self._ab(1)
        return float(np.hypot(a[1], b[1])) if self.harmonics >= 2 else 0.0

    @property
    def asymmetry(self) -> float:
        """Largest even-harmonic coefficient (mean included) over the largest coefficient."""
        idx = _even_index(self.harmonics)
        return float(np.abs(self.coefficients[idx]).max() / np.abs(self.coefficients).max())

    def to_frame(self) -> pd.DataFrame:
        """Amplitudes per harmonic: ``harmonic, x, phi`` (length unit, rad; the mean at 0)."""
        rows = []
        for k in range(self.harmonics + 1):
            amp = []
            for coord in (0, 1):
                a0, a, b = self._ab(coord)
                amp.append(abs(a0) if k == 0 else float(np.hypot(a[k - 1], b[k - 1])))
            rows.append(dict(harmonic=k, x=amp[0], phi=amp[1]))
        return pd.DataFrame(rows)


def _even_index(H):
    m = 2 * H + 1
    k = np.concatenate(([0], np.arange(1, H + 1), np.arange(1, H + 1)))
    one = np.nonzero(k % 2 == 0)[0]
    return np.concatenate((one, one + m))


def _odd_index(H):
    m = 2 * H + 1
    k = np.concatenate(([0], np.arange(1, H + 1), np.arange(1, H + 1)))
    one = np.nonzero(k % 2 == 1)[0]
    return np.concatenate((one, one + m))


def coefficients_of(orbit, harmonics) -> np.ndarray:
    """Harmonic-balance coefficients (``H = harmonics``) of a shooting orbit
    (:class:`~slidercrank.pendulum.fullperiod.PeriodicOrbit`), from its sampled period."""
    from .fullperiod import PeriodicOrbit
    if not isinstance(orbit, PeriodicOrbit):
        raise ValueError(f"orbit must be a PeriodicOrbit, got {type(orbit).__name__}")
    H = integer_at_least("harmonics", harmonics, 1)
    if H > (orbit.samples.shape[0] - 1) // 2:
        raise ValueError(f"harmonics must be <= {(orbit.samples.shape[0] - 1) // 2}, got {H}")
    out = np.zeros(2 * (2 * H + 1))
    for k in range(H + 1):
        a = orbit.harmonic(k)
        for coord in (0, 1):
            base = (2 * H + 1) * coord
            if k == 0:
                out[base] = a[coord].real
            else:
                out[base + k], out[base + H + k] = a[coord].real, -a[coord].imag
    return out


def _initial(model, F0, w, H):
    from .fullperiod import linear_guess
    y = linear_guess(model, F0, w)
    c = np.zeros(2 * (2 * H + 1))
    # q = a1 cos + b1 sin: q(0) = a1, q'(0) = b1
    c[1], c[H + 1] = y[0], y[2]
    c[2 * H + 2], c[2 * H + 2 + H] = y[1], y[3]
    return c


def solve(model, F0, rf, harmonics=12, guess=None, tol=1e-12, maxiter=40,
          symmetric=False) -> HBOrbit:
    """Newton solve of the harmonic balance at ``rf = w / wL1``.

    Parameters
    ----------
    F0 : float
        Force amplitude (force unit), > 0.
    rf : float
        > 0.
    harmonics : int
        ``H >= 1``.
    guess : HBOrbit or array_like, optional
        Start (default: the linear response).
    symmetric : bool
        Solve in the odd-harmonic subspace only (the symmetric orbits).
    """
    _check_model(model)
    F0 = float(positive("F0", scalar("F0", F0)))
    rf = float(positive("rf", scalar("rf", rf)))
    H = integer_at_least("harmonics", harmonics, 1)
    tol = float(positive("tol", scalar("tol", tol)))
    maxiter = integer_at_least("maxiter", maxiter, 1)
    w = rf * float(model.linear_modes().frequencies[0])
    if guess is None:
        c = _initial(model, F0, w, H)
    else:
        c = _resize(guess.coefficients, guess.harmonics, H) if isinstance(guess, HBOrbit) \
            else finite("guess", guess).astype(float)
        if c.shape != (2 * (2 * H + 1),):
            raise ValueError(f"guess must have shape ({2 * (2 * H + 1)},), got {c.shape}")
    symmetric = flag("symmetric", symmetric)
    idx = _odd_index(H) if symmetric else np.arange(c.size)
    if symmetric:
        c[_even_index(H)] = 0.0
    for _ in range(maxiter):
        R, J, _ = residual(model, c, w, F0, H)
        if np.max(np.abs(R)) < tol:
            return HBOrbit(c, w, F0, rf, H, float(np.max(np.abs(R))))
        c[idx] = c[idx] + np.linalg.solve(J[np.ix_(idx, idx)], -R[idx])
    raise RuntimeError(f"harmonic balance did not converge at rf = {rf!r}, F0 = {F0!r}, "
                       f"H = {H} (residual {np.max(np.abs(R)):.3g})")


def _resize(c, H_from, H_to):
    out = np.zeros(2 * (2 * H_to + 1))
    h = min(H_from, H_to)
    for coord in (0, 1):
        src = c[(2 * H_from + 1) * coord:(2 * H_from + 1) * (coord + 1)]
        dst = np.zeros(2 * H_to + 1)
        dst[0] = src[0]
        dst[1:h + 1] = src[1:h + 1]
        dst[H_to + 1:H_to + 1 + h] = src[H_from + 1:H_from + 1 + h]
        out[(2 * H_to + 1) * coord:(2 * H_to + 1) * (coord + 1)] = dst
    return out


def hill_multipliers(model, orbit) -> np.ndarray:
    """Floquet multipliers of an :class:`HBOrbit` by Hill's method (4 complex numbers, by
    decreasing modulus)."""
    _check_model(model)
    if not isinstance(orbit, HBOrbit):
        raise ValueError(f"orbit must be an HBOrbit, got {type(orbit).__name__}")
    H = orbit.harmonics
    v = _pointwise_eval(model, orbit.coefficients, orbit.omega, orbit.F0, H)
    N = v[0].size
    nh = 2 * H + 1
    ks = np.arange(-H, H + 1)
    # A_j[i][c](tau): coefficient of q_c^{(j)} in equation i
    T = [np.zeros((2 * nh, 2 * nh), complex) for _ in range(3)]
    for i in range(2):
        for c in range(2):
            for j in range(3):
                a = np.broadcast_to(v[2 + 6 * i + 3 * c + j], (N,))
                ah = np.fft.fft(a) / N
                idx = (ks[:, None] - ks[None, :]) % N
                T[j][i * nh:(i + 1) * nh, c * nh:(c + 1) * nh] = ah[idx]
    iD = np.diag(np.tile(1j * ks, 2))
    Q2, Q1, Q0 = T[2], 2 * T[2] @ iD + T[1], T[2] @ iD @ iD + T[1] @ iD + T[0]
    n = 2 * nh
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Q0, -Q1]])
    B = np.block([[np.eye(n), np.zeros((n, n))], [np.zeros((n, n)), Q2]])
    s, V = scipy.linalg.eig(A, B)
    ok = np.isfinite(s)
    s, V = s[ok], V[:n, ok]
    weight = np.abs(V) ** 2
    kk = np.abs(np.tile(ks, 2))[:, None]
    spread = (weight * kk).sum(axis=0) / weight.sum(axis=0)
    pick = np.argsort(spread)[:4]
    mu = np.exp(2 * np.pi * s[pick])
    return mu[np.argsort(-np.abs(mu))]


def continue_hb(model, start, direction, rf_min=0.5, rf_max=10.0, h=0.05, max_steps=300,
                phi_bound=3.0, stability=True) -> pd.DataFrame:
    """Pseudo-arclength continuation of the harmonic balance in ``ln rf`` from ``start``.

    Ends when ``rf`` leaves ``[rf_min, rf_max]``, the first-harmonic ``|phi1|`` exceeds
    ``phi_bound``, after ``max_steps`` steps, or when the step falls below 1e-5 (the reason in
    ``.attrs["reason"]``).

    Returns
    -------
    pandas.DataFrame
        ``rf, phi1, x1, phi_mean, phi2, asymmetry, residual, max_multiplier, stable`` (the last
        two from Hill's method when ``stability``), and ``.attrs["orbits"]`` the HBOrbit list.
    """
    _check_model(model)
    if not isinstance(start, HBOrbit):
        raise ValueError(f"start must be an HBOrbit, got {type(start).__name__}")
    if (isinstance(direction, (bool, np.bool_)) or not isinstance(direction, (int, np.integer))
            or direction not in (1, -1)):
        raise ValueError(f"direction must be +1 or -1, got {direction!r}")
    phi_bound = float(positive("phi_bound", scalar("phi_bound", phi_bound)))
    stability = flag("stability", stability)
    rf_min = float(positive("rf_min", scalar("rf_min", rf_min)))
    rf_max = float(positive("rf_max", scalar("rf_max", rf_max)))
    if not rf_min <= start.rf <= rf_max:
        raise ValueError(f"start.rf = {start.rf!r} must lie in [rf_min, rf_max] = [{rf_min}, {rf_max}]")
    h_max = float(positive("h", scalar("h", h)))
    max_steps = integer_at_least("max_steps", max_steps, 1)
    wL1 = float(model.linear_modes().frequencies[0])
    H, F0 = start.harmonics, start.F0
    c, lam = start.coefficients.copy(), np.log(start.rf)
    sc = lambda c: np.full(c.size, max(np.abs(c).max(), 1e-12))  # noqa: E731

    def jac(c, lam):
        R, J, Rw = residual(model, c, wL1 * np.exp(lam), F0, H)
        return R, np.column_stack((J, Rw * wL1 * np.exp(lam)))

    s = sc(c)
    _, A = jac(c, lam)
    t = np.linalg.svd(A * np.append(s, 1.0))[2][-1]
    t = t if np.sign(t[-1]) == direction else -t
    orbits, reason, step = [start], f"max_steps = {max_steps} reached", h_max
    for _ in range(max_steps):
        ok = False
        while step >= 1e-5:
            zp = np.append(c / s, lam) + step * t
            z = zp.copy()
            for it in range(12):
                R, A = jac(z[:-1] * s, z[-1])
                if it and np.max(np.abs(R)) < 1e-11:
                    ok = True
                    break
                M = np.vstack((A * np.append(s, 1.0), t))
                d = np.linalg.solve(M, -np.append(R, t @ (z - zp)))
                if np.max(np.abs(d)) > max(0.5, 3 * step):
                    break
                z = z + d
            if ok:
                t_new = np.linalg.svd(A * np.append(s, 1.0))[2][-1]
                if t_new @ t < 0:
                    t_new = -t_new
                if t_new @ t > 0.8:
                    break
                ok = False
            step /= 2
        if not ok:
            reason = f"step below 1e-5 at rf = {np.exp(lam):.6g}"
            break
        c, lam, t = z[:-1] * s, z[-1], t_new
        s_new = sc(c)
        t = t * np.append(s, 1.0) / np.append(s_new, 1.0)
        t /= np.linalg.norm(t)
        s = s_new
        o = HBOrbit(c.copy(), wL1 * np.exp(lam), F0, float(np.exp(lam)), H, float(np.max(np.abs(R))))
        orbits.append(o)
        step = min(1.5 * step, h_max)
        if not rf_min <= o.rf <= rf_max:
            reason = f"rf = {o.rf:.6g} left [{rf_min:g}, {rf_max:g}]"
            break
        if abs(o.phi1) > phi_bound:
            reason = f"|phi1| = {abs(o.phi1):.3f} rad exceeded phi_bound = {phi_bound:g}"
            break
    rows = []
    for o in orbits:
        row = dict(rf=o.rf, phi1=o.phi1, x1=o.x1, phi_mean=o.phi_mean, phi2=o.phi2,
                   asymmetry=o.asymmetry, residual=o.residual)
        if stability:
            mu = hill_multipliers(model, o)
            row.update(max_multiplier=float(np.abs(mu).max()),
                       stable=bool(np.abs(mu).max() < 1 + 1e-6))
        rows.append(row)
    df = pd.DataFrame(rows)
    df.attrs["reason"] = reason
    df.attrs["orbits"] = orbits
    return df


def _blocks(model, c_odd, w, F0, H, kind):
    """Odd residual, odd Jacobian (with the w column) and the test block."""
    odd, even = _odd_index(H), _even_index(H)
    c = np.zeros(2 * (2 * H + 1))
    c[odd] = c_odd
    R, J, Rw = residual(model, c, w, F0, H)
    blk = J[np.ix_(even, even)] if kind == "symmetry-breaking" else J[np.ix_(odd, odd)]
    return R[odd], np.column_stack((J[np.ix_(odd, odd)], Rw[odd])), blk


def locate_hb(model, orbit, kind="symmetry-breaking", tol=1e-12, maxiter=40) -> HBOrbit:
    """Locate a symmetry-breaking point (the even block of the Jacobian singular) or a fold
    (the odd block singular) of the symmetric harmonic-balance family near ``orbit``, by
    Newton on the odd residuals plus a bordered scalar of the block (its gradient by central
    differences).

    Returns
    -------
    HBOrbit
        The orbit at the point (``rf`` the bifurcation frequency ratio).
    """
    _check_model(model)
    if not isinstance(orbit, HBOrbit):
        raise ValueError(f"orbit must be an HBOrbit, got {type(orbit).__name__}")
    kind = choice("kind", kind, ("symmetry-breaking", "fold"))
    tol = float(positive("tol", scalar("tol", tol)))
    maxiter = integer_at_least("maxiter", maxiter, 1)
    H, F0 = orbit.harmonics, orbit.F0
    wL1 = float(model.linear_modes().frequencies[0])
    odd = _odd_index(H)
    z = np.append(orbit.coefficients[odd], orbit.omega)
    _, _, blk = _blocks(model, z[:-1], z[-1], F0, H, kind)
    U, _, Vt = np.linalg.svd(blk)
    b, cb = U[:, -1], Vt[-1]
    m = blk.shape[0]

    def g_of(z):
        blk = _blocks(model, z[:-1], z[-1], F0, H, kind)[2]
        B = np.zeros((m + 1, m + 1))
        B[:m, :m], B[:m, m], B[m, :m] = blk, b, cb
        return np.linalg.solve(B, np.append(np.zeros(m), 1.0))[m]

    sc = np.maximum(np.abs(z), 1e-6 * np.abs(z).max())
    for _ in range(maxiter):
        R, JR, _ = _blocks(model, z[:-1], z[-1], F0, H, kind)
        g = g_of(z)
        grad = np.empty(z.size)
        for i in range(z.size):
            e = np.zeros(z.size)
            e[i] = 1e-6 * sc[i]
            grad[i] = (g_of(z + e) - g_of(z - e)) / (2 * e[i])
        d = np.linalg.solve(np.vstack((JR, grad)), -np.append(R, g))
        z = z + d
        if abs(d[-1]) < tol * z[-1] and np.max(np.abs(R)) < 1e-10:
            c = np.zeros(2 * (2 * H + 1))
            c[odd] = z[:-1]
            return HBOrbit(c, float(z[-1]), F0, float(z[-1] / wL1), H, float(np.max(np.abs(R))))
    raise RuntimeError(f"harmonic-balance {kind} near rf = {orbit.rf:.6g} not located in "
                       f"{maxiter} iterations")


def symmetry_breaking_hb(model, F0, rf_guess, harmonics=12, guess=None) -> float:
    """Symmetry-breaking frequency ratio near ``rf_guess`` by harmonic balance (the symmetric
    orbit at ``rf_guess`` solved, then :func:`locate_hb`).

    guess : HBOrbit or array_like, optional
        Start of the symmetric solve at ``rf_guess`` (default: the linear response, which
        finds the small-amplitude orbit; seed a large-amplitude branch, e.g. with
        :func:`coefficients_of` of a shooting orbit).

    Returns
    -------
    float
        ``rf`` of the point.
    """
    _check_model(model)
    F0 = float(positive("F0", scalar("F0", F0)))
    rf_guess = float(positive("rf_guess", scalar("rf_guess", rf_guess)))
    H = integer_at_least("harmonics", harmonics, 1)
    o = solve(model, F0, rf_guess, H, guess=guess, symmetric=True)
    return locate_hb(model, o, "symmetry-breaking").rf
