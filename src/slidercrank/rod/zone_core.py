"""Floquet core of the rod's modal Hill system under any axial-force model (used by
:mod:`slidercrank.rod.zones`).

``q'' + C q' + (S D + A(theta)) q = 0``, ``D = diag(n^4 pi^4)``, ``A`` from the tension of the
chosen axial-force model (see :mod:`slidercrank.rod.zones`): the coefficient matrix, the
monodromy over a revolution (fourth-order Magnus; undamped through the half-period identity
``M = D Phi(pi)^-1 D Phi(pi)``), and Hill's method (four real symmetric Fourier eigenproblems
whose eigenvalues S are all the edges with multiplier +1 or -1).

Units: dimensionless (S, Z, eta); r and L in any consistent length unit (only r/L matters).
"""
from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.linalg import eigh

from .._validate import choice, finite, in_range, integer_at_least, nonnegative, positive, scalar
from ..mechanism.kinematics import check_crank
from ..floquet import core as _core
from . import axial, galerkin

__all__ = ["AXIAL_FORCE_MODELS", "coefficients", "half_period", "monodromy", "spectral_radius",
           "hill_edges", "tongue_tip"]

PI = np.pi
#: axial-force model names (the canonical names of :mod:`slidercrank.rod.axial`)
AXIAL_FORCE_MODELS = ("thesis", "eq20", "pin", "exact")
#: Magnus steps per half revolution (error ~1e-10 on the monodromy)
STEPS = 256
_FFT = 256           # theta samples for the Fourier coefficients of A


# -- validation -----------------------------------------------------------------------------------
def _model(axial_force):
    return choice("axial_force", axial_force, tuple(AXIAL_FORCE_MODELS))


def _rod(Z, r, L, axial_force):
    r, L = (float(v) for v in check_crank(scalar("r", r), scalar("L", L)))
    lo = 0.0 if axial_force == "thesis" else r / L
    Z = float(in_range("Z", scalar("Z", Z), lo=lo, hi=np.inf, hi_open=True))
    return Z, r, L


# -- the coefficient matrix -------------------------------------------------------------------------
def coefficients(theta, Z, r=2.0, L=12.0, axial_force="exact", modes=1):
    """S-independent part ``A(theta)`` of the stiffness, shape ``theta.shape + (modes, modes)``.

    Parameters
    ----------
    theta : array_like
        Crank angles (rad), 1-D or scalar.
    Z : float
        Mechanism parameter (40), >= 0 for ``"thesis"``, >= r/L otherwise (piston mass >= 0).
    r, L : float
        Crank and rod length, ``0 < r < L``.
    axial_force : {"thesis", "eq20", "pin", "exact"}
        Axial-force model (module docstring).
    modes : int
        Number of sine modes, >= 1.
    """
    axial_force = _model(axial_force)
    Z, r, L = _rod(Z, r, L, axial_force)
    modes = integer_at_least("modes", modes, 1)
    th = np.atleast_1d(finite("theta", theta)).ravel()
    return _A(th, Z, r, L, axial_force, modes).reshape(np.shape(theta) + (modes, modes))


def _A(th, Z, r, L, axial_force, modes):
    """``A(theta)``: the S-free stiffness of :func:`slidercrank.rod.galerkin._core` (the one
    assembly of the modal coefficients, closed-form integrals)."""
    K, _, _ = galerkin._core(0.0, Z, r, L, 0.0, axial.resolve(axial_force), np.arange(1, modes + 1), th)
    return 0.5 * (K + np.swapaxes(K, -1, -2))


def _D(modes):
    n = np.arange(1, modes + 1)
    return n**4 * PI**4


# -- monodromy (on the one Floquet core, slidercrank.floquet.core) --------------------------------------
#: ``A(theta)`` values of every (Z, r, L, model, modes) case met in this process, by angle: the
#: zone searches, charts and spectral radii of one case evaluate ``A`` at the same Magnus nodes,
#: so each value is computed once (the same numbers, not recomputed); at most
#: ``_A_CASES`` cases are kept.
_A_VALUES: dict = {}
_A_CASES = 64


class _System:
    """One (Z, r, L, model, modes) case; ``A(theta)`` cached at the (fixed) Magnus nodes."""

    def __init__(self, Z, r, L, axial_force, modes, steps=STEPS):
        self.Z, self.r, self.L, self.force, self.modes = Z, r, L, axial_force, modes
        self.D = _D(modes)
        self.steps = steps
        key = (float(Z), float(r), float(L), axial_force, int(modes))
        if key not in _A_VALUES and len(_A_VALUES) >= _A_CASES:
            _A_VALUES.pop(next(iter(_A_VALUES)))          # the oldest case
        self._cache = _A_VALUES.setdefault(key, {})

    def a(self, t):
        """``A(t)`` (N x N) at a scalar crank angle, cached."""
        key = float(t)
        v = self._cache.get(key)
        if v is None:
            v = _A(np.array([key]), self.Z, self.r, self.L, self.force, self.modes)[0]
            self._cache[key] = v
        return v

    def prefill(self, t1, steps):
        """Compute ``A`` at every Magnus node of ``steps`` uniform steps over ``[0, t1]`` that is
        not cached yet, in one array call (the same numbers as node by node: ``A`` is
        pointwise in theta)."""
        ta, tb, _ = _core._points_block(np.asarray(0.0), np.asarray(float(t1)), range(steps),
                                        steps, False)
        missing = [t for t in dict.fromkeys(ta + tb) if t not in self._cache]
        if missing:
            vals = _A(np.array(missing), self.Z, self.r, self.L, self.force, self.modes)
            self._cache.update(zip(missing, vals))

    def a11(self, t):
        """``A_11`` at a crank angle, or at an array of cached angles (same shape)."""
        if np.ndim(t) == 0:
            return self.a(t)[0, 0]
        return np.array([self.a(x)[0, 0] for x in np.ravel(t).tolist()]).reshape(np.shape(t))

    def _one_mode(self, kS):
        """``t -> (0, 1, -(kS + A_11(t)), 0)``, pointwise in t (also for arrays of angles)."""
        def A(t):
            return (0.0, 1.0, -(kS + self.a11(t)), 0.0)
        A._vector_t = True
        return A

    def _block(self, S, C=None):
        """``t -> [[0, I], [-(S D + A(t)), -C]]`` for a batch of S (N > 1 or damped)."""
        N = self.modes
        base = np.zeros(S.shape + (2 * N, 2 * N))
        base[..., :N, N:] = np.eye(N)
        if C is not None:
            base[..., N:, N:] = -C
        SD = S[..., None, None] * np.diag(self.D)

        def A(t):
            out = base.copy()
            out[..., N:, :N] = -(SD + self.a(t))
            return out
        return A

    def half(self, S):
        """``Phi(pi)`` of the undamped system, batch ``S.shape + (2N, 2N)``."""
        self.prefill(PI, self.steps)
        if self.modes == 1:
            kS = self.D[0] * S
            return _core.monodromy(self._one_mode(kS), 0.0, PI, self.steps, shape=S.shape)
        return _core.monodromy(self._block(S), 0.0, PI, self.steps, exponential="second_order",
                               shape=S.shape)

    def u(self, S):
        """u1, u1', u2, u2' at pi (one mode)."""
        Phi = self.half(np.asarray(S, float))
        return Phi[..., 0, 0], Phi[..., 1, 0], Phi[..., 0, 1], Phi[..., 1, 1]

    def monodromy(self, S, eta=0.0):
        S = np.asarray(S, float)
        N = self.modes
        if eta == 0.0:
            return _core.reversible_monodromy(self.half(S))
        if N == 1:
            # q = exp(-beta t) u maps the damped mode onto an undamped one at S (1 - eta^2)
            beta = eta * PI**2 * np.sqrt(S)
            M = _core.reversible_monodromy(self.half(S - beta**2 / self.D[0]))
            P = np.zeros(S.shape + (2, 2))
            P[..., 0, 0] = P[..., 1, 1] = 1.0
            P[..., 1, 0] = -beta
            Pi = P.copy()
            Pi[..., 1, 0] = beta
            return np.exp(-2 * PI * beta)[..., None, None] * (P @ M @ Pi)
        c = 2 * eta * PI**2 * np.sqrt(S)[..., None] * (np.arange(1, N + 1) ** 4)
        C = c[..., :, None] * np.eye(N)
        self.prefill(2 * PI, 2 * self.steps)
        return _core.monodromy(self._block(S, C), 0.0, 2 * PI, 2 * self.steps, shape=S.shape)


def _sys(Z, r, L, axial_force, modes, steps=STEPS):
    axial_force = _model(axial_force)
    Z, r, L = _rod(Z, r, L, axial_force)
    modes = integer_at_least("modes", modes, 1)
    steps = integer_at_least("steps", steps, 8)
    return _System(Z, r, L, axial_force, modes, steps)


def half_period(S, Z, r=2.0, L=12.0, axial_force="exact", steps=STEPS):
    """``(u1, u1', u2, u2')`` at ``theta = pi`` of the undamped one-mode equation, arrays like S.

    ``u1`` (even) starts at (1, 0), ``u2`` (odd) at (0, 1); the edges of zone k are simple zeros
    of ``u1'``, ``u2`` (k even, multiplier +1) or ``u1``, ``u2'`` (k odd, multiplier -1).
    """
    S = positive("S", S)
    return _sys(Z, r, L, axial_force, 1, steps).u(S)


def monodromy(S, Z, r=2.0, L=12.0, axial_force="exact", modes=1, eta=0.0, steps=STEPS):
    """Monodromy matrix over one crank revolution, shape ``S.shape + (2 modes, 2 modes)``.

    Undamped (or damped with one mode) the half-period identity ``M = D Phi(pi)^-1 D Phi(pi)``
    (``D = diag(I, -I)``) is used; damped with several modes, a full revolution of Magnus 4.
    Parameters as in :func:`slidercrank.rod.zones.unstable_intervals`; ``S`` > 0, scalar or array.
    """
    S = positive("S", S)
    eta = float(nonnegative("eta", scalar("eta", eta)))
    return _sys(Z, r, L, axial_force, modes, steps).monodromy(S, eta)


def spectral_radius(S, Z, r=2.0, L=12.0, axial_force="exact", modes=1, eta=0.0, steps=STEPS):
    """``max |mu|`` over one revolution (growth per revolution), an array like ``S``."""
    M = monodromy(S, Z, r, L, axial_force, modes, eta, steps)
    return np.max(np.abs(np.linalg.eigvals(M)), axis=-1)


def tongue_tip(k, n=1):
    """``S`` at which zone k of mode n touches ``Z = 0``: ``(k / (2 n^2 pi^2))^2``."""
    k = integer_at_least("k", k, 1)
    n = integer_at_least("n", n, 1)
    return (k / (2.0 * n**2 * PI**2)) ** 2


# -- Hill's method -----------------------------------------------------------------------------------
def _fourier(Z, r, L, axial_force, modes):
    """Cosine coefficients a_m (m = 0.._FFT/2) of A(theta): A = SUM_m a_m cos(m theta) (a_0 incl.)."""
    th = 2 * PI * np.arange(_FFT) / _FFT
    A = _A(th, Z, r, L, axial_force, modes)
    c = np.real(np.fft.rfft(A, axis=0)) / _FFT      # coefficient of exp(i m theta), m >= 0
    return c                                         # A = c_0 + 2 SUM c_m cos(m theta)


def _hill_family(c, D, H, shift, parity, S_max):
    """Eigenvalues S < S_max of one Hill family.  Basis cos/sin((k + shift) theta), k >= 0."""
    N = D.size
    k = np.arange(H) + shift
    if parity == "sin" and shift == 0:
        k = k[1:]
    nk = k.size
    cp = np.concatenate([c, np.zeros((2 * nk + 2, N, N))], axis=0)
    d = np.rint(np.abs(k[:, None] - k[None, :])).astype(int)
    s = np.rint(k[:, None] + k[None, :]).astype(int)
    sgn = 1.0 if parity == "cos" else -1.0
    blk = cp[d] + sgn * cp[s]                        # (nk, nk, N, N)
    if shift == 0 and parity == "cos":               # the constant term: symmetrised cos(0) row
        blk[0, 1:] = np.sqrt(2.0) * cp[d[0, 1:]]
        blk[1:, 0] = np.sqrt(2.0) * cp[d[1:, 0]]
        blk[0, 0] = cp[0]
    K = -np.transpose(blk, (0, 2, 1, 3)).copy()      # (nk, N, nk, N)
    K[np.arange(nk), :, np.arange(nk), :] += (k**2)[:, None, None] * np.eye(N)
    K = K.reshape(nk * N, nk * N)
    w = np.tile(1.0 / np.sqrt(D), nk)
    K = 0.5 * (K + K.T) * w[:, None] * w[None, :]
    return eigh(K, eigvals_only=True, subset_by_value=(-np.inf, S_max))


_FAMILIES = (("P", "cos", 0.0, "u1'"), ("P", "sin", 0.0, "u2"),
             ("A", "cos", 0.5, "u1"), ("A", "sin", 0.5, "u2'"))


def hill_edges(Z, S_max, r=2.0, L=12.0, axial_force="exact", modes=1, harmonics=None):
    """Every S < S_max with a multiplier +1 or -1 (undamped), by Hill's method.

    Returns a DataFrame with columns ``S, multiplier, family`` (``"u1'"``, ``"u2"``: +1, even /
    odd; ``"u1"``, ``"u2'"``: -1, even / odd) and ``truncation_change`` (largest shift of any
    returned edge when the Fourier truncation grows by 8 harmonics).
    """
    axial_force = _model(axial_force)
    Z, r, L = _rod(Z, r, L, axial_force)
    modes = integer_at_least("modes", modes, 1)
    S_max = float(positive("S_max", scalar("S_max", S_max)))
    if harmonics is None:
        harmonics = int(modes**2 * PI**2 * np.sqrt(S_max + 2 * Z / PI**2)) + 16
    harmonics = integer_at_least("harmonics", harmonics, 4)
    c = _fourier(Z, r, L, axial_force, modes)
    D = _D(modes)
    rows, change = [], 0.0
    for kind, par, shift, fam in _FAMILIES:
        w = _hill_family(c, D, harmonics, shift, par, S_max)
        w2 = _hill_family(c, D, harmonics + 8, shift, par, S_max)
        if w.size != w2.size:
            raise RuntimeError(f"Hill truncation not converged for axial_force={axial_force!r}, "
                               f"Z = {Z}: {w.size} vs {w2.size} edges below S_max = {S_max}")
        if w.size:
            change = max(change, float(np.max(np.abs(w - w2))))
        rows += [(float(s), 1 if kind == "P" else -1, fam) for s in w]
    df = pd.DataFrame(rows, columns=["S", "multiplier", "family"]).sort_values("S").reset_index(drop=True)
    df["truncation_change"] = change
    return df


