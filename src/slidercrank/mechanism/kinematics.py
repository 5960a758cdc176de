"""Rigid-body kinematics of the in-line slider-crank (Neubauer 1963, appendix A).

Geometry: crank O-A of length ``r`` turning at constant speed ``omega`` (crank angle
``theta = omega t``, measured from the head-end dead centre), rod A-B of length ``L``, piston B
on the line through O.  The rod angle ``phi`` satisfies ``sin(phi) = (r/L) sin(theta)`` (5a).

Rod frame (the thesis's Figure 4): ``x`` along the rod from A towards B, unit vector
``e_x = (cos phi, -sin phi)`` in the fixed (X, Y) frame; ``y`` perpendicular,
``e_y = (sin phi, cos phi)``.  The rod frame therefore turns *clockwise* when ``phi`` grows.

Sign convention for the rod's rates (thesis, after eqs 8a and 9a):

* ``rod_angular_velocity`` is ``dphi/dt = (r/L) omega cos(theta)/cos(phi)`` (8a'); it enters
  the axial acceleration only squared.
* ``rod_angular_acceleration`` follows the thesis's counter-clockwise-positive rule, i.e. it is
  the angular acceleration of the rod frame, ``-d2phi/dt2 = (r/L) omega^2 G(theta)`` (10a').
  Only with this sign do ``beta(L) = xddot_B sin(phi)`` and ``alpha(L) = xddot_B cos(phi)``
  hold.

Units: any consistent set (the thesis uses in and s); angles in rad, ``omega`` in rad/s.
Every method broadcasts over ``theta`` (and over ``x`` where it appears).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import broadcast, crank_rod, finite, flag, overflow_is_error, positive, scalar

__all__ = ["SliderCrank", "G_function", "check_crank"]


def check_crank(r, L):
    """Validate crank and rod length: finite, positive and ``r < L`` (else the crank cannot turn
    fully and the mechanism locks); broadcasts over arrays.  The rule itself is
    ``slidercrank._validate.crank_rod``, shared with the parameter sets of ``cases``.

    Returns
    -------
    (r, L) : tuple of numpy.ndarray
        As float arrays (0-d for scalars).

    Raises
    ------
    ValueError
        Naming ``r`` or ``L``, the value and the admissible range ``0 < r < L``.
    """
    return crank_rod(r, L)


def _rod_angle(theta, lam):
    """Unchecked rod angle ``phi = arcsin(lam sin(theta))`` (5a) and ``cos(phi)``; broadcasts.

    The one place the rod-angle formulas are written; every other module takes ``phi`` and
    ``cos(phi)`` from here (or from :func:`_rigid_motion`).
    """
    ls = lam * np.sin(theta)
    return np.arcsin(ls), np.sqrt(1.0 - ls**2)


def _G(theta, lam):
    """Unchecked ``G(theta)``, broadcasting over ``theta`` and ``lam``."""
    s, c = np.sin(theta), np.cos(theta)
    cphi = _rod_angle(theta, lam)[1]
    return s / cphi - lam**2 * c**2 * s / cphi**3


def _rigid_motion(r, L, theta, omega):
    """Unchecked rigid-body rates at constant crank speed, broadcasting over every argument.

    Returns ``phi``, ``cos(phi)``, ``phidot**2`` (8a'), the thesis's ``phiddot`` (10a') and the
    piston acceleration ``xddot_B``: the one place these formulas live, shared by
    :class:`SliderCrank`, :mod:`slidercrank.mechanism.reactions` and :mod:`slidercrank.rod.multibody`.
    """
    lam = r / L
    s, c = np.sin(theta), np.cos(theta)
    phi, cphi = _rod_angle(theta, lam)
    w2 = omega**2
    phidot2 = (lam * c / cphi) ** 2 * w2
    phidd = lam * w2 * _G(theta, lam)
    # d2/dtheta2 of r cos(theta) + L cos(phi), times omega^2
    xbdd = w2 * (-r * c - L * lam**2 * ((c**2 - s**2) / cphi + lam**2 * s**2 * c**2 / cphi**3))
    return phi, cphi, phidot2, phidd, xbdd


def G_function(theta, lam):
    """The thesis's ``G(theta) = sin(theta)/cos(phi) - lam^2 cos^2(theta) sin(theta)/cos^3(phi)``.

    Parameters
    ----------
    theta : array_like
        Crank angle (rad).
    lam : float
        Crank-to-rod ratio ``r/L``, 0 < lam < 1.

    Returns
    -------
    numpy.ndarray
        Dimensionless ``G``; ``phiddot = lam omega^2 G`` in the thesis's convention.
    """
    theta = finite("theta", theta)
    lam = float(finite("lam", scalar("lam", lam)))
    if not 0 < lam < 1:
        raise ValueError(f"lam = r/L must lie in (0, 1), got {lam!r}")
    return _G(theta, lam)


@dataclass(frozen=True)
class SliderCrank:
    """In-line slider-crank with crank length ``r`` and rod length ``L`` (same length unit).

    Raises
    ------
    ValueError
        If ``r`` or ``L`` is not finite and positive, or if ``r >= L`` (the mechanism locks).
    """

    r: float
    L: float

    def __post_init__(self):
        r, L = (float(v) for v in check_crank(scalar("r", self.r), scalar("L", self.L)))
        object.__setattr__(self, "r", r)
        object.__setattr__(self, "L", L)

    @property
    def lam(self) -> float:
        """Crank-to-rod ratio ``r/L`` (dimensionless)."""
        return self.r / self.L

    # -- rod angle and rates -------------------------------------------------------
    def rod_angle(self, theta):
        """Rod angle ``phi = arcsin((r/L) sin(theta))`` (rad), eq (5a)."""
        theta = finite("theta", theta)
        return _rod_angle(theta, self.lam)[0]

    def rod_angular_velocity(self, theta, omega):
        """``dphi/dt = (r/L) omega cos(theta)/cos(phi)`` (rad/s), eq (8a').

        Parameters
        ----------
        theta : array_like
            Crank angle (rad).
        omega : float or array_like
            Crank speed (rad/s), finite.
        """
        theta = finite("theta", theta)
        omega = finite("omega", omega)
        broadcast(theta=theta, omega=omega)
        return self.lam * omega * np.cos(theta) / _rod_angle(theta, self.lam)[1]

    def rod_angular_acceleration(self, theta, omega):
        """Angular acceleration of the rod frame, thesis convention (rad/s^2), eq (10a').

        Equals ``(r/L) omega^2 G(theta)``, which is ``-d2phi/dt2`` at constant crank speed
        (counter-clockwise positive about A while ``phi`` is measured clockwise).
        """
        theta = finite("theta", theta)
        omega = finite("omega", omega)
        broadcast(theta=theta, omega=omega)
        with overflow_is_error(omega=omega):
            return self.lam * omega**2 * G_function(theta, self.lam)

    # -- piston -------------------------------------------------------------------
    def piston_position(self, theta, approx=False):
        """Piston position ``X_B`` measured from the crank axis (length unit), eq (1).

        ``approx=True`` gives the binomial form (1a),
        ``r cos(theta) + L (1 - (r^2/(2 L^2)) sin^2(theta))``.
        """
        theta = finite("theta", theta)
        s = np.sin(theta)
        flag("approx", approx)
        if approx:
            return self.r * np.cos(theta) + self.L * (1.0 - 0.5 * self.lam**2 * s**2)
        return self.r * np.cos(theta) + self.L * _rod_angle(theta, self.lam)[1]

    def piston_velocity(self, theta, omega, approx=False):
        """Piston velocity ``dX_B/dt`` (length/s) at constant crank speed."""
        theta = finite("theta", theta)
        omega = finite("omega", omega)
        broadcast(theta=theta, omega=omega)
        s, c = np.sin(theta), np.cos(theta)
        flag("approx", approx)
        if approx:
            return -self.r * omega * (s + 0.5 * self.lam * np.sin(2 * theta))
        return -self.r * omega * (s + self.lam * s * c / _rod_angle(theta, self.lam)[1])

    def piston_acceleration(self, theta, omega, approx=False):
        """Piston acceleration ``d2X_B/dt2`` (length/s^2) at constant crank speed.

        ``approx=True`` gives (2a'), ``-r omega^2 (cos(theta) + (r/L) cos(2 theta))``.
        """
        theta = finite("theta", theta)
        omega = finite("omega", omega)
        broadcast(theta=theta, omega=omega)
        flag("approx", approx)
        with overflow_is_error(omega=omega):
            if approx:
                return -self.r * omega**2 * (np.cos(theta) + self.lam * np.cos(2 * theta))
            return _rigid_motion(self.r, self.L, theta, omega)[4]

    # -- rod points -----------------------------------------------------------------
    def axial_acceleration(self, x, theta, omega):
        """Rigid-body acceleration of the rod point at ``x`` along the rod, ``alpha`` (3a').

        ``alpha(x) = -r omega^2 cos(theta + phi) - x phidot^2``.

        Parameters
        ----------
        x : array_like
            Distance from the crank pin A along the rod, ``0 <= x <= L`` (length unit).
        theta : array_like
            Crank angle (rad); broadcast against ``x``.
        omega : float
            Crank speed (rad/s).
        """
        x = self._check_x(x)
        theta = finite("theta", theta)
        broadcast(x=x, theta=theta, omega=finite("omega", omega))
        phi = self.rod_angle(theta)
        phidot = self.rod_angular_velocity(theta, omega)
        with overflow_is_error(omega=omega):
            return -self.r * np.square(omega) * np.cos(theta + phi) - x * phidot**2

    def transverse_acceleration(self, x, theta, omega):
        """Rigid-body acceleration of the rod point at ``x`` along ``y``, ``beta`` (4a').

        ``beta(x) = -r omega^2 sin(theta + phi) + x phiddot`` with the thesis's ``phiddot``.
        Same arguments as :meth:`axial_acceleration`.
        """
        x = self._check_x(x)
        theta = finite("theta", theta)
        broadcast(x=x, theta=theta, omega=finite("omega", omega))
        phi = self.rod_angle(theta)
        phidd = self.rod_angular_acceleration(theta, omega)
        with overflow_is_error(omega=omega):
            return -self.r * np.square(omega) * np.sin(theta + phi) + x * phidd

    def _check_x(self, x):
        x = finite("x", x)
        tol = 1e-12 * self.L
        if np.any(x < -tol) or np.any(x > self.L + tol):
            bad = x[(x < -tol) | (x > self.L + tol)].ravel()[0].item()
            raise ValueError(f"x must lie on the rod, in [0, L] = [0, {self.L!r}], got {bad!r}")
        return x
