"""Rigid-body pin reactions of the in-line slider-crank (Neubauer 1963, eqs 8-13, appendix B).

The rod is a uniform line of mass ``M3`` from the crank pin A to the piston pin B, the piston a
point mass ``M4`` on the slide line, the crank turns at constant speed ``omega``; ``P`` is the
external force on the piston along +X.  With the vibration ``w = 0`` (the thesis's eq 13'),
d'Alembert's principle gives (inertia forces opposite to the accelerations):

* ``Ry = INT_0^L m3 (1 - xi/L) beta(xi) dxi``                      (11)
* ``N  = [Iy - Ry - (P - Ip) sin(phi)] / cos(phi)``                (12)
* ``Rx = Ix + N sin(phi) - (P - Ip) cos(phi)``                     (8) -> (13)

with ``Ix = INT m3 alpha``, ``Iy = INT m3 beta`` and the piston inertia force
``Ip = M4 xddot_B``.  ``Rx``, ``Ry`` are the components, along the rod frame's ``x`` (from A to
B) and ``y`` axes, of the force that the crank exerts on the rod at A; ``N`` is the slide's
normal force on the piston along +Y.  At head-end dead centre ``Rx = -K``: the rod is pulled
towards the crank, i.e. in tension.

Units: any consistent set; thesis units are in, s, lbf and lbf s^2/in, giving forces in lbf.
"""
from __future__ import annotations

import numpy as np

from .._validate import broadcast, finite, integer_at_least, nonnegative, positive, scalar
from .kinematics import SliderCrank, _rigid_motion

__all__ = ["pin_reactions", "axial_load_constant", "transverse_load_constant",
           "approximations", "axial_approximation_error", "best_Q"]


def _reactions(r, L, theta, omega, M3, M4, P=0.0):
    """Broadcasting core: every argument may be an array."""
    phi, cphi, phidot2, phidd, xbdd = _rigid_motion(r, L, theta, omega)  # phidd: thesis (10a')
    sphi = np.sin(phi)
    w2 = omega**2
    g1 = -r * w2 * np.cos(theta + phi)       # alpha = g1 + x g2   (3a")
    g2 = -phidot2
    g3 = -r * w2 * np.sin(theta + phi)       # beta = g3 + x g4    (4a")
    g4 = phidd
    Ix = M3 * (g1 + 0.5 * L * g2)
    Iy = M3 * (g3 + 0.5 * L * g4)
    Ry = M3 * (0.5 * g3 + L * g4 / 6.0)
    Ip = M4 * xbdd
    N = (Iy - Ry - (P - Ip) * sphi) / cphi
    Rx = Ix + N * sphi - (P - Ip) * cphi
    return Rx, Ry, N


def pin_reactions(mech: SliderCrank, theta, omega, M3, M4, P=0.0):
    """Rigid-body reactions at the crank pin A and the slide (eqs 11-13 with ``w = 0``).

    Parameters
    ----------
    mech : SliderCrank
        Geometry (``r``, ``L``).
    theta : array_like
        Crank angle (rad).
    omega : float
        Constant crank speed (rad/s), finite.
    M3, M4 : float
        Rod and piston masses (mass unit, e.g. lbf s^2/in), ``M3 > 0``, ``M4 >= 0``.
    P : float or array_like, optional
        External piston force along +X (force unit), broadcast against ``theta``.

    Returns
    -------
    Rx, Ry, N : numpy.ndarray
        Force of the crank on the rod at A along the rod (``Rx``) and across it (``Ry``), and
        the normal force of the slide on the piston (``N``), in force units.
    """
    if not isinstance(mech, SliderCrank):
        raise ValueError(f"mech must be a SliderCrank, got {type(mech).__name__}")
    theta = finite("theta", theta)
    omega = finite("omega", omega)
    M3 = positive("M3", M3)
    M4 = nonnegative("M4", M4)
    P = finite("P", P)
    broadcast(theta=theta, omega=omega, M3=M3, M4=M4, P=P)
    return _reactions(mech.r, mech.L, theta, omega, M3, M4, P)


def axial_load_constant(M3, M4, r, omega):
    """The thesis's ``K = (M3 + M4) r omega^2`` (18), amplitude of ``Rx ~ -K cos(theta)`` (force).

    Parameters
    ----------
    M3, M4 : float or array_like
        Rod and piston mass, ``M3 > 0``, ``M4 >= 0``.
    r : float or array_like
        Crank length, ``r > 0``.
    omega : float or array_like
        Crank speed (rad/s), finite.
    """
    M3 = positive("M3", M3)
    M4 = nonnegative("M4", M4)
    r = positive("r", r)
    omega = finite("omega", omega)
    return (M3 + M4) * r * omega**2


def transverse_load_constant(M3, r, omega):
    """``Q = M3 r omega^2 / 3``, the small-``r/L`` amplitude of ``Ry ~ -Q sin(theta)``.

    From (11) with ``beta ~ -r omega^2 sin(theta) (1 - x/L)`` for ``r/L -> 0``; the thesis's
    printed constant is illegible in the OCR.  Units as :func:`axial_load_constant`.
    """
    M3 = positive("M3", M3)
    r = positive("r", r)
    omega = finite("omega", omega)
    return M3 * r * omega**2 / 3.0


def approximations(theta, K, Q):
    """The thesis's approximations ``Rx ~ -K cos(theta)`` (17) and ``Ry ~ -Q sin(theta)``."""
    theta = finite("theta", theta)
    K = finite("K", K)
    Q = finite("Q", Q)
    broadcast(theta=theta, K=K, Q=Q)
    return -K * np.cos(theta), -Q * np.sin(theta)


def axial_approximation_error(lam, mass_ratio, n_theta: int = 721):
    """``max_theta |Rx/K + cos(theta)|`` over one revolution, broadcast over ``lam`` and the
    mass ratio.

    The ratio ``Rx/K`` depends only on ``lam = r/L`` and ``M3/M4`` (``omega``, ``r`` and the
    mass scale cancel), so this is the whole error map of (17).

    Parameters
    ----------
    lam : array_like
        ``r/L`` in (0, 1).
    mass_ratio : array_like
        ``M3/M4`` > 0.
    n_theta : int
        Number of crank angles on [0, 2 pi).
    """
    lam = finite("lam", lam)
    if np.any((lam <= 0) | (lam >= 1)):
        raise ValueError(f"lam = r/L must lie in (0, 1), got {lam[(lam <= 0) | (lam >= 1)].ravel()[0]!r}")
    mass_ratio = positive("mass_ratio", mass_ratio)
    n_theta = integer_at_least("n_theta", n_theta, 8)
    broadcast(lam=lam, mass_ratio=mass_ratio)
    lam, mass_ratio = np.broadcast_arrays(lam, mass_ratio)
    theta = np.linspace(0.0, 2 * np.pi, int(n_theta), endpoint=False)
    # Rx is linear in the masses (no piston force): Rx = M3 A(lam, theta) + M4 B(lam, theta),
    # so the kinematics are evaluated once per distinct lam, not once per (lam, mass ratio);
    # with r = omega = M4 = 1, K = M3 + M4 and Rx/K = (m A + B)/(m + 1), m = M3/M4
    lam_u, inverse = np.unique(lam, return_inverse=True)
    L = 1.0 / lam_u[:, None]
    A = _reactions(1.0, L, theta, 1.0, 1.0, 0.0)[0]
    B = _reactions(1.0, L, theta, 1.0, 0.0, 1.0)[0]
    m = mass_ratio.reshape(-1, 1)
    idx = inverse.reshape(-1)
    err = np.max(np.abs((m * A[idx] + B[idx]) / (m + 1.0) + np.cos(theta)), axis=-1)
    return err.reshape(lam.shape)[()]


def best_Q(mech: SliderCrank, M3, M4, n_theta: int = 721):
    """Least-squares constant ``Q`` in ``Ry ~ -Q sin(theta)``, per unit ``omega^2`` (force s^2).

    Returns ``Q / omega^2``; compare with ``M3 r / 3`` of :func:`transverse_load_constant`.
    """
    n_theta = integer_at_least("n_theta", n_theta, 8)
    M3, M4 = scalar("M3", M3), scalar("M4", M4)
    theta = np.linspace(0.0, 2 * np.pi, n_theta, endpoint=False)
    _, Ry, _ = pin_reactions(mech, theta, 1.0, M3, M4)
    s = np.sin(theta)
    return float(-np.sum(Ry * s) / np.sum(s * s))
