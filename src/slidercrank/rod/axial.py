"""Axial-force models of the connecting rod: one registry, one vocabulary.

The rod's transverse equation contains the axial (tensile) force ``N(x, theta)`` only through
``-(N w')'``.  By the axial balance of the rod piece ``[0, x]`` (d'Alembert, thesis eqs 8
and 14), ``N(x) = -Rx(theta) + INT_0^x m3 alpha dxi``, where ``Rx`` is the force of the crank on
the rod along the rod axis and ``alpha`` the rigid-body axial acceleration (3a').  Divided by
``m3 omega^2`` (``m3 = M3/L``) the tension is a quadratic in ``x``::

    tau(x, theta)/L^2 = N/(m3 omega^2 L^2) = T0(theta) + T1(theta) s + T2(theta) s^2,  s = x/L

The four models (canonical names; the old names of :mod:`slidercrank.rod.beam` and
:mod:`slidercrank.rod.multibody` map onto them in :data:`ALIASES`):

=============  ===============================================  =============================  =============
name           N(x, theta)                                      aliases                        needs M4/M3
=============  ===============================================  =============================  =============
``thesis``     ``K cos(theta)``, thesis eq (22)                 ``"22"``, ``"K"``              no
``eq20``       ``K cos(theta) + INT_0^x m3 alpha``, eq (20)     ``"20"``, ``"K_inertia"``      no
``pin``        ``-Rx_exact(theta)``, uniform                    (none)                         yes
``exact``      ``-Rx_exact(theta) + INT_0^x m3 alpha``          ``"exact_tension"``            yes
=============  ===============================================  =============================  =============

``K = (M3 + M4) r omega^2`` (18), so ``K cos / (m3 omega^2) = Z L^2 cos(theta)``;
``INT_0^x alpha/omega^2 = -r x cos(theta + phi) - (x^2/2)(phidot/omega)^2``; ``Rx_exact`` is the
rigid-body pin force of appendix B (eq 13', :mod:`slidercrank.mechanism.reactions`, ``P = 0``)
with ``M4/M3 = Z L/r - 1`` (so ``Z >= r/L``).  ``exact`` is the best linear model.

Their modal (Galerkin) projections are built in :mod:`slidercrank.rod.galerkin`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import broadcast, finite, in_range, nonnegative, positive, scalar
from ..mechanism.kinematics import SliderCrank, _rigid_motion, _rod_angle, check_crank
from ..mechanism.reactions import _reactions

__all__ = ["AxialForceModel", "MODELS", "ALIASES", "NAMES", "resolve", "tension",
           "rigid_axial_force"]


@dataclass(frozen=True)
class AxialForceModel:
    """One axial-force model of the registry.

    Attributes
    ----------
    name : str
        Canonical name (``"thesis"``, ``"eq20"``, ``"pin"``, ``"exact"``).
    description : str
        One line: what ``N(x, theta)`` is.
    axial_inertia : bool
        Whether the rod's own axial inertia ``INT_0^x m3 alpha`` is included (then ``tau``
        varies along the rod and the sine modes couple).
    exact_pin_force : bool
        Whether the crank-pin value is the exact rigid-body ``-Rx`` (needs ``M4/M3 >= 0``)
        instead of ``K cos(theta)``.
    """

    name: str
    description: str
    axial_inertia: bool
    exact_pin_force: bool

    @property
    def uniform(self) -> bool:
        """True when ``tau`` does not depend on ``x`` (the modal equations decouple)."""
        return not self.axial_inertia

    def _coefficients(self, theta, Z, r, L):
        """Unchecked ``(T0, T1, T2)`` of the dimensionless tension
        ``tau/L^2 = N/(m3 omega^2 L^2) = T0 + T1 s + T2 s^2`` with ``s = x/L``, arrays broadcast
        over ``theta`` (and ``Z, r, L``); ``T1 = T2 = 0`` for a uniform model."""
        return _coefficients(self, theta, Z, r, L)


MODELS = {
    "thesis": AxialForceModel("thesis", "N = K cos(theta), thesis eq (22)", False, False),
    "eq20": AxialForceModel("eq20", "N = K cos(theta) + INT_0^x m3 alpha, thesis eq (20)", True, False),
    "pin": AxialForceModel("pin", "N = -Rx of the exact rigid-body motion, uniform along the rod",
                           False, True),
    "exact": AxialForceModel("exact", "N = -Rx_exact + INT_0^x m3 alpha, the exact rigid-body "
                             "axial force (best linear model)", True, True),
}
#: Old names of ``beam.EQUATIONS`` and ``multibody.AXIAL_FORCES`` -> canonical names.
ALIASES = {"22": "thesis", "K": "thesis", "20": "eq20", "K_inertia": "eq20",
           "exact_tension": "exact"}
#: Every accepted name (canonical first).
NAMES = tuple(MODELS) + tuple(ALIASES)


def resolve(axial_force, parameter: str = "axial_force") -> AxialForceModel:
    """The model called ``axial_force`` (canonical or old alias; a model passes through).

    Raises
    ------
    ValueError
        Naming ``parameter`` and every accepted name, for an unknown name.
    """
    if not isinstance(parameter, str):
        raise ValueError(f"parameter must be a string (the caller's name), got {parameter!r}")
    if isinstance(axial_force, AxialForceModel):
        return axial_force
    if isinstance(axial_force, str):
        key = ALIASES.get(axial_force, axial_force)
        if key in MODELS:
            return MODELS[key]
    raise ValueError(f"{parameter} must be one of {sorted(NAMES)!r}, got {axial_force!r}")


# -- unchecked cores ---------------------------------------------------------------------------
def _K_cos(theta, Z):
    """The thesis's uniform tension ``K cos(theta)/(m3 omega^2 L^2) = Z cos(theta)`` (17), (18)."""
    return Z * np.cos(theta)


def _coefficients(model, theta, Z, r, L):
    """``(T0, T1, T2)`` of ``tau/L^2 = T0 + T1 s + T2 s^2``, ``s = x/L``; broadcasting over
    ``theta`` and the (scalar or batched) ``Z, r, L``."""
    lam = r / L
    if model.exact_pin_force:
        # forces scale with M3 omega^2: take M3 = 1, omega = 1, so m3 = 1/L and tau/L^2 = N/L
        mr = np.maximum(Z * L / r - 1.0, 0.0)
        T0 = -_reactions(r, L, theta, 1.0, 1.0, mr)[0] / L
    else:
        T0 = _K_cos(theta, Z)
    if not model.axial_inertia:
        return T0, np.zeros_like(T0), np.zeros_like(T0)
    # INT_0^x alpha/omega^2 = -r x cos(theta + phi) - (x^2/2) (phidot/omega)^2    (3a')
    phi, cphi = _rod_angle(theta, lam)
    T1 = -lam * np.cos(theta + phi)
    T2 = -0.5 * (lam * np.cos(theta) / cphi) ** 2
    return T0, T1, T2


def _axial_force(x, theta, r, L, M3, M4, omega=1.0):
    """Unchecked exact rigid-body axial force ``N(x, theta)`` (force unit), broadcasting:
    ``N = m3 omega^2 tau = M3 L omega^2 (tau/L^2)`` of the ``"exact"`` model."""
    Z = (1.0 + M4 / M3) * r / L
    T0, T1, T2 = _coefficients(MODELS["exact"], theta, Z, r, L)
    s = x / L
    return M3 * L * omega**2 * (T0 + T1 * s + T2 * s**2)


# -- public -------------------------------------------------------------------------------------
def tension(x, theta, Z, r, L, axial_force="exact"):
    """Dimensionless tension ``N/(m3 omega^2 L^2) = tau/L^2`` of a model, positive in tension.

    Parameters
    ----------
    x : array_like
        Position along the rod from the crank pin, ``0 <= x <= L`` (length unit).
    theta : array_like
        Crank angle (rad), broadcast against ``x``.
    Z : float
        Mechanism parameter (40), >= 0 (``>= r/L`` for ``"pin"`` and ``"exact"``).
    r, L : float
        Crank and rod length (same unit as ``x``), ``0 < r < L``.
    axial_force : str
        A name of :data:`NAMES`.

    Returns
    -------
    numpy.ndarray
        ``tau/L^2``; at ``x = 0`` the thesis's models give ``Z cos(theta)``.
    """
    model = resolve(axial_force)
    Z = float(nonnegative("Z", scalar("Z", Z)))
    mech = SliderCrank(r, L)
    x = mech._check_x(x)
    theta = finite("theta", theta)
    broadcast(x=x, theta=theta)
    if model.exact_pin_force and Z < mech.lam - 1e-12:
        raise ValueError(f"Z must be >= r/L = {mech.lam!r} (M4 >= 0) for the exact axial force, got {Z!r}")
    T0, T1, T2 = _coefficients(model, theta, Z, mech.r, mech.L)
    s = x / mech.L
    return T0 + T1 * s + T2 * s**2


def rigid_axial_force(x, theta, omega, r, L, M3, M4):
    """Axial force (tension positive) along the rod in the exact rigid-body motion (lbf).

    ``N(x) = -Rx(theta) + INT_0^x m3 alpha dxi`` with the pin force ``Rx`` of appendix B
    (eq 13', ``P = 0``) and the rigid-body axial acceleration ``alpha`` (3a'); at the piston
    end it equals ``-M4 xddot_B/cos(phi) - tan(phi) INT_0^L m3 xi beta dxi/L`` (the piston's
    equation of motion and the moment balance of the rod), which the tests check.  The thesis
    approximates ``N(0) = -Rx`` by ``K cos(theta)``.

    Parameters
    ----------
    x : array_like
        Distance from the crank pin along the rod, ``0 <= x <= L`` (in).
    theta : array_like
        Crank angle (rad), broadcast against ``x``.
    omega : float
        Constant crank speed (rad/s), finite.
    r, L : float
        Crank and rod length (in), ``0 < r < L``.
    M3 : float
        Rod mass (lbf s^2/in), > 0.
    M4 : float
        Piston mass (lbf s^2/in), >= 0.

    Returns
    -------
    numpy.ndarray
        ``N(x, theta)`` (lbf), tension positive.
    """
    r, L = (float(v) for v in check_crank(scalar("r", r), scalar("L", L)))
    mech = SliderCrank(r, L)
    x = mech._check_x(x)
    theta = finite("theta", theta)
    broadcast(x=x, theta=theta)
    omega = float(finite("omega", scalar("omega", omega)))
    M3 = float(positive("M3", scalar("M3", M3)))
    M4 = float(in_range("M4", scalar("M4", M4), lo=0.0))
    return _axial_force(x, theta, r, L, M3, M4, omega)


def _piston_end_force(theta, r, L, M3, M4, omega=1.0):
    """``N(L)`` from the piston end (test oracle of :func:`rigid_axial_force`)."""
    m3 = M3 / L
    w2 = omega**2
    phi, cphi, phid2, phidd, xbdd = _rigid_motion(r, L, theta, omega)
    mom = -r * w2 * np.sin(theta + phi) * L**2 / 2 + phidd * L**3 / 3
    return -M4 * xbdd / cphi - np.tan(phi) * m3 * mom / L
