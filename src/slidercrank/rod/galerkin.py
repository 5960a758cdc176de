"""Galerkin (sine-mode) projection of the rod equation: the one place its coefficients are built.

With ``w(x, theta) = SUM_n q_n(theta) sin(n pi x/L)`` (pinned ends) the rod equation of
:mod:`slidercrank.rod.model` projects, mass-normalised, onto (primes: d/dtheta)

``q'' + C(theta) q' + K(theta) q = F(theta)``,

* ``K_nm = n^4 pi^4 S delta_nm + n^2 pi^2 T0 delta_nm + 2 n m pi^2 (T1 I1_nm + T2 I2_nm)``
  (minus ``(phidot/omega)^2 delta_nm`` with the centripetal term): the bending stiffness plus
  the projection ``(2/L) INT tau phi_n' phi_m' dx`` of the tension
  ``tau/L^2 = T0 + T1 s + T2 s^2`` of an axial-force model (:mod:`slidercrank.rod.axial`),
  ``I1_nm = INT_0^1 s cos(n pi s) cos(m pi s) ds``, ``I2_nm = INT_0^1 s^2 cos cos ds``.  For the
  thesis's load ``T0 = Z cos(theta)``, ``T1 = T2 = 0`` this is the modal stiffness
  ``Omega_n^2 = n^4 pi^4 S + n^2 pi^2 Z cos(theta)`` of (37'), (38'), (42);
* ``F_n = -(2/L) INT (beta/omega^2) sin(n pi x/L) dx = (2 r/(n pi)) [2 sin(theta + phi) - G]``
  (odd n) or ``(2 r/(n pi)) G`` (even n) (4a');
* ``C = diag(2 eta Omega_n(theta))`` with ``Omega_n = sqrt(max(K_nn, 0))`` (the time-varying
  damping of (42); no damping where the mode is statically unstable), or the constant
  ``2 eta n^2 pi^2 sqrt(S)`` (``damping="mean"``).

The projections are exact closed forms by default; ``quadrature=nq`` computes every one by
``nq``-point Gauss-Legendre quadrature instead (an independent route, used by the converged
beam solver).  The first-order form ``y' = A(theta) y + f(theta)``, ``y = (q, q')``, is
:func:`first_order`, the input of :func:`slidercrank.floquet.core.monodromy`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import choice, finite, flag, integer_at_least
from ..mechanism.kinematics import _G, _rod_angle
from . import axial as _axial
from .model import RodProblem

__all__ = ["coefficients", "first_order", "GalerkinCoefficients", "FirstOrderSystem",
           "mode_numbers", "inertia_integrals", "DAMPING"]

PI = np.pi
#: Damping forms of (42): time-varying ``2 eta Omega_n(theta)`` or the unloaded mean.
DAMPING = ("varying", "mean")


# -- closed-form building blocks (unchecked) -------------------------------------------------
def _inertia_integrals(n):
    """``I1_nm``, ``I2_nm`` for the mode numbers ``n`` (1-D int array), closed forms."""
    m, k = n[:, None], n[None, :]
    d, s = m - k, m + k
    diag = d == 0
    dd = np.where(diag, 1, d)
    sgn_d, sgn_s = (-1.0) ** d, (-1.0) ** s
    I1 = np.where(diag, 0.25, 0.5 * ((sgn_d - 1) / (dd**2 * PI**2) + (sgn_s - 1) / (s**2 * PI**2)))
    I2 = np.where(diag, 1 / 6 + 1 / (4 * m**2 * PI**2), sgn_d * (1 / (dd**2 * PI**2) + 1 / (s**2 * PI**2)))
    return I1, I2


def _bending(n, S):
    """Bending stiffness ``n^4 pi^4 S`` of the sine modes (S broadcast against n)."""
    return n**4 * PI**4 * S


def _uniform(n, T0):
    """Projection of a uniform tension: ``n^2 pi^2 T0``."""
    return n**2 * PI**2 * T0


def modal_diagonal(n, S, T0):
    """Unchecked ``K_nn`` of a uniform tension: ``n^4 pi^4 S + n^2 pi^2 T0`` (broadcasting);
    with ``T0 = Z cos(theta)`` the modal stiffness of (37'), (38'), (42)."""
    return _bending(n, S) + _uniform(n, T0)


def _modal_stiffness(n, S, Z, theta):
    """Unchecked modal stiffness of the thesis's load, ``Omega_n^2(theta)``
    ``= n^4 pi^4 S + n^2 pi^2 Z cos(theta)`` (37'), (38'), (42); broadcasting."""
    return modal_diagonal(n, S, _axial._K_cos(theta, Z))


def _forcing(n, theta, r, L):
    """Closed-form modal forcing ``F_n(theta)`` (broadcasting n, theta, r, L)."""
    lam = r / L
    phi = _rod_angle(theta, lam)[0]
    G = _G(theta, lam)
    odd = (n % 2) == 1
    bracket = np.where(odd, 2.0 * np.sin(theta + phi) - G, G)
    return 2.0 * r / (n * PI) * bracket


def _damping_diag(Knn, n, S, eta, mean):
    if mean:
        return 2.0 * eta * n**2 * PI**2 * np.sqrt(S) + 0.0 * Knn
    return 2.0 * eta * np.sqrt(np.maximum(Knn, 0.0))


@dataclass(frozen=True)
class _Quadrature:
    """Gauss-Legendre projections on ``[0, L]``, mass-normalised (``M^-1`` applied)."""

    Kb: np.ndarray        # M^-1 (L^4 INT phi'' phi'') / L^4 per unit S: (m, m)
    D: tuple              # M^-1 (2/L-scaled) INT s^p phi' phi' L^2: (m, m) each, p = 0, 1, 2
    P0: np.ndarray        # M^-1 INT phi          (m,)
    P1: np.ndarray        # M^-1 INT x phi        (m,)


def _quadrature(n, L, nq):
    z, wq = np.polynomial.legendre.leggauss(nq)
    x = 0.5 * L * (z + 1.0)
    wq = 0.5 * L * wq
    kn = PI * n / L
    phi = np.sin(np.outer(kn, x))
    dphi = kn[:, None] * np.cos(np.outer(kn, x))
    d2phi = -kn[:, None] ** 2 * phi
    Minv = np.linalg.inv((phi * wq) @ phi.T)
    Kb = Minv @ (L**4 * (d2phi * wq) @ d2phi.T)
    D = tuple(Minv @ (L**2 * (dphi * wq * (x / L) ** p) @ dphi.T) for p in range(3))
    return _Quadrature(Kb=Kb, D=D, P0=Minv @ (phi @ wq), P1=Minv @ (phi @ (wq * x)))


def _core(S, Z, r, L, eta, model, n, theta, damping="varying", centripetal=False, nq=None):
    """Unchecked mass-normalised ``K, C, F`` on ``theta`` for scalar ``S, Z, r, L, eta``.

    Shapes ``theta.shape + (m, m)``, ``theta.shape + (m, m)``, ``theta.shape + (m,)``.
    """
    theta = np.asarray(theta, dtype=float)
    m = n.size
    T0, T1, T2 = model._coefficients(theta, Z, r, L)
    T0, T1, T2 = (np.broadcast_to(T, theta.shape)[..., None, None] for T in (T0, T1, T2))
    idx = np.arange(m)
    if nq is None:
        K = np.zeros(theta.shape + (m, m))
        if model.axial_inertia:
            I1, I2 = _inertia_integrals(n)
            nm = 2.0 * PI**2 * n[:, None] * n[None, :]
            K = K + nm * (T1 * I1 + T2 * I2)
        K[..., idx, idx] += modal_diagonal(n, S, T0[..., 0])
        F = _forcing(n, theta[..., None], r, L)
    else:
        Q = _quadrature(n, L, nq)
        K = S * Q.Kb + T0 * Q.D[0] + T1 * Q.D[1] + T2 * Q.D[2]
        lam = r / L
        th = theta[..., None]
        F = (r * np.sin(th + _rod_angle(th, lam)[0])) * Q.P0 - (lam * _G(th, lam)) * Q.P1
    if centripetal:
        lam = r / L
        K = K - ((lam * np.cos(theta) / _rod_angle(theta, lam)[1]) ** 2)[..., None, None] * np.eye(m)
    C = np.zeros_like(K)
    if eta > 0:
        C[..., idx, idx] = _damping_diag(K[..., idx, idx], n, S, eta, damping == "mean")
    return K, C, F


# -- public -------------------------------------------------------------------------------------
def mode_numbers(modes) -> np.ndarray:
    """Mode numbers from ``modes``: an int N (modes 1..N) or a sequence of distinct ints >= 1."""
    if isinstance(modes, (bool, np.bool_)):
        raise ValueError(f"modes must be an integer >= 1 or a sequence of them, got {modes!r}")
    if isinstance(modes, (int, np.integer)):
        return np.arange(1, integer_at_least("modes", modes, 1) + 1)
    arr = np.atleast_1d(np.asarray(modes))
    if arr.ndim != 1 or arr.size == 0 or arr.dtype.kind not in "iu" or np.any(arr < 1):
        raise ValueError(f"modes must be an integer >= 1 or a non-empty 1-D sequence of integers "
                         f">= 1, got {modes!r}")
    if np.unique(arr).size != arr.size:
        raise ValueError(f"modes must be distinct, got {modes!r}")
    return arr.astype(int)


def inertia_integrals(modes):
    """``I1_nm = INT_0^1 s cos(n pi s) cos(m pi s) ds`` and ``I2_nm = INT_0^1 s^2 cos cos ds``.

    Closed forms: ``I1_nn = 1/4``, ``I2_nn = 1/6 + 1/(4 n^2 pi^2)``; for ``n != m``,
    ``I1 = [((-1)^(n-m) - 1)/(n-m)^2 + ((-1)^(n+m) - 1)/(n+m)^2] / (2 pi^2)``,
    ``I2 = (-1)^(n-m) [1/(n-m)^2 + 1/(n+m)^2] / pi^2``.

    Parameters
    ----------
    modes : int or sequence of int
        As in :func:`mode_numbers`.

    Returns
    -------
    (I1, I2) : tuple of (m, m) numpy.ndarray
    """
    return _inertia_integrals(mode_numbers(modes))


@dataclass(frozen=True)
class GalerkinCoefficients:
    """Mass-normalised coefficients of ``q'' + C q' + K q = F`` on a crank-angle array.

    Attributes
    ----------
    problem : RodProblem
        The case.
    axial_force : str
        Canonical axial-force name (:mod:`slidercrank.rod.axial`).
    modes : numpy.ndarray
        Mode numbers of the basis ``sin(n pi x/L)``.
    theta : numpy.ndarray
        Crank angles (rad), any shape.
    mass : numpy.ndarray
        ``(m, m)`` identity (the projection is mass-normalised).
    damping, stiffness : numpy.ndarray
        ``theta.shape + (m, m)`` (dimensionless, per rad and per rad^2 of crank angle).
    forcing : numpy.ndarray
        ``theta.shape + (m,)`` (length unit of ``r``).
    damping_form : str
        ``"varying"`` or ``"mean"``.
    centripetal : bool
        Whether ``-(phidot/omega)^2`` is in the stiffness.
    quadrature : int
        Gauss-Legendre points, 0 for the closed forms.
    """

    problem: RodProblem
    axial_force: str
    modes: np.ndarray
    theta: np.ndarray
    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    forcing: np.ndarray
    damping_form: str
    centripetal: bool
    quadrature: int


def _check(problem, theta, axial_force, modes, damping, centripetal, quadrature):
    if not isinstance(problem, RodProblem):
        raise ValueError(f"problem must be a RodProblem, got {type(problem).__name__}")
    model = _axial.resolve(axial_force)
    if model.exact_pin_force:
        problem.require_piston()
    n = mode_numbers(modes)
    theta = np.array(finite("theta", theta), dtype=float)
    damping = choice("damping", damping, DAMPING)
    centripetal = flag("centripetal", centripetal)
    nq = None if quadrature is None else integer_at_least("quadrature", quadrature, 2)
    return model, n, theta, damping, bool(centripetal), nq


def coefficients(problem, theta, axial_force="thesis", modes=1, damping="varying",
                 centripetal=False, quadrature=None) -> GalerkinCoefficients:
    """Mass, damping, stiffness and forcing of the Galerkin system at the angles ``theta``.

    Parameters
    ----------
    problem : RodProblem
        The case (``S, Z, r, L, eta``).
    theta : array_like
        Crank angles (rad), any shape.
    axial_force : str, optional
        Axial-force model, a name of :data:`slidercrank.rod.axial.NAMES` (default
        ``"thesis"``, eq (22)).
    modes : int or sequence of int, optional
        ``N`` for the modes 1..N, or the mode numbers themselves (``[2]``: mode 2 alone).
    damping : {"varying", "mean"}, optional
        Form of the modal damping (used when ``problem.eta > 0``).
    centripetal : bool, optional
        Keep ``-m3 phidot^2 w`` (dropped by the thesis's assumption 6).
    quadrature : int, optional
        Gauss-Legendre points for every projection (default: closed forms).

    Returns
    -------
    GalerkinCoefficients
    """
    model, n, theta, damping, centripetal, nq = _check(problem, theta, axial_force, modes,
                                                       damping, centripetal, quadrature)
    p = problem
    K, C, F = _core(p.S, p.Z, p.r, p.L, p.eta, model, n, theta, damping, centripetal, nq)
    return GalerkinCoefficients(problem=p, axial_force=model.name, modes=n, theta=theta,
                                mass=np.eye(n.size), damping=C, stiffness=K, forcing=F,
                                damping_form=damping, centripetal=centripetal,
                                quadrature=0 if nq is None else nq)


@dataclass(frozen=True)
class FirstOrderSystem:
    """``y' = A(theta) y + f(theta)`` with ``y = (q_1..q_m, q_1'..q_m')``, period ``2 pi``.

    Attributes
    ----------
    A : numpy.ndarray
        ``theta.shape + (2m, 2m)``: ``[[0, I], [-K, -C]]``.
    f : numpy.ndarray
        ``theta.shape + (2m,)``: ``(0, F)``.
    coefficients : GalerkinCoefficients
        The second-order coefficients it was built from (settings included).
    """

    A: np.ndarray
    f: np.ndarray
    coefficients: GalerkinCoefficients


def _first_order(K, C, F):
    m = K.shape[-1]
    A = np.zeros(K.shape[:-2] + (2 * m, 2 * m))
    A[..., :m, m:] = np.eye(m)
    A[..., m:, :m] = -K
    A[..., m:, m:] = -C
    f = np.zeros(F.shape[:-1] + (2 * m,))
    f[..., m:] = F
    return A, f


def first_order(problem, theta, axial_force="thesis", modes=1, damping="varying",
                centripetal=False, quadrature=None) -> FirstOrderSystem:
    """The periodic first-order system ``y' = A(theta) y + f(theta)`` of the Galerkin model.

    ``y = (q, q')`` with ``q`` the amplitudes of ``sin(n pi x/L)``; ``A = [[0, I], [-K, -C]]``
    and ``f = (0, F)`` from :func:`coefficients` (same parameters).  ``A`` is ``2 pi``-periodic
    in ``theta``; its monodromy (:func:`slidercrank.floquet.core.monodromy`) decides parametric
    stability, and with ``f`` it gives the forced response.

    Example: ``first_order(RodProblem(0.2, 1.5, 2.0, 12.0, eta=0.1), theta, "exact", 3).A``.

    Returns
    -------
    FirstOrderSystem
    """
    c = coefficients(problem, theta, axial_force, modes, damping, centripetal, quadrature)
    A, f = _first_order(c.stiffness, c.damping, c.forcing)
    return FirstOrderSystem(A=A, f=f, coefficients=c)
