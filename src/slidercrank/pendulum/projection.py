"""Modal projections of first harmonics of Ansari & Khan's model, used to explain where the
one-mode Ritz response departs from the exact orbits: the mode-1 coordinate of a first
harmonic, the exact linear response of both modes, and the mode-1 projection of the nonlinear
terms of eqs (4) along a two-mode motion.

Coordinates ``(x, l phi)``; modes normalised by ``Phi^(j) = 1`` (``x = X^(j) q_j``,
``l phi = q_j``).  Units: those of the model.
"""
from __future__ import annotations

import numpy as np

from .._validate import broadcast, finite, integer_at_least, nonnegative, positive, scalar
from .model import check_model

__all__ = ["modal_q1", "linear_response", "mode1_nonlinear_force", "NONLINEAR_TERMS"]

#: The nonlinear terms of eqs (4) that :func:`mode1_nonlinear_force` can include.
NONLINEAR_TERMS = ("inertia", "gravity", "piston row")


def modal_q1(model, x1, phi1):
    """Mode-1 coordinate of a first harmonic ``(x1, phi1)``: ``q1 = (x1 - X2 l phi1)/(X1 - X2)``.

    Parameters
    ----------
    x1 : array_like
        Piston first harmonic (length unit).
    phi1 : array_like
        Angle first harmonic (rad).

    Returns
    -------
    ndarray
        ``q1`` (length unit); as in :func:`slidercrank.pendulum.response.frequency_response`.
    """
    check_model(model)
    x1 = finite("x1", x1)
    phi1 = finite("phi1", phi1)
    broadcast(x1=x1, phi1=phi1)
    X1, X2 = model.linear_modes().shapes[0]
    return (x1 - X2 * model.l * phi1) / (X1 - X2)


def linear_response(model, F0, omega):
    """Exact linear response of both modes to ``F0 sin(w t)`` on the piston:
    ``q_j = F0 X^(j) / (k_j - m_j w^2)``.

    Parameters
    ----------
    F0 : float
        Force amplitude (force unit), >= 0.
    omega : float
        Forcing frequency (rad/s), > 0 and not a linear natural frequency.

    Returns
    -------
    ndarray, shape (2,)
        ``(q1, q2)`` (length unit).
    """
    check_model(model)
    F0 = float(nonnegative("F0", scalar("F0", F0)))
    omega = float(positive("omega", scalar("omega", omega)))
    m = model.linear_modes()
    den = m.modal_stiffness - m.modal_mass * omega**2
    if np.any(np.abs(den) < 1e-12 * m.modal_stiffness):
        raise ValueError(f"omega must differ from the linear natural frequencies "
                         f"{m.frequencies.tolist()!r} rad/s, got {omega!r}")
    return F0 * m.shapes[0] / den


def mode1_nonlinear_force(model, q1, q2, omega, terms=NONLINEAR_TERMS, n_time=256) -> float:
    """Sine coefficient of ``X1 N_x + N_s``, the mode-1 projection of the nonlinear terms of
    eqs (4), along ``x = (X1 q1 + X2 q2) sin(w t)``, ``l phi = (q1 + q2) sin(w t)``.

    Parameters
    ----------
    q1, q2 : float
        Modal amplitudes (length unit).
    omega : float
        Frequency (rad/s), > 0.
    terms : sequence of str
        Any of ``NONLINEAR_TERMS``: ``"inertia"`` (``xddot (cos phi - 1)`` in the pendulum
        equation), ``"gravity"`` (``g (sin phi - phi)``), ``"piston row"`` (the ``Mc l`` terms
        of the piston equation, weighted by ``X1``).
    n_time : int
        Quadrature points over one period.

    Returns
    -------
    float
        Force (force unit).
    """
    check_model(model)
    q1 = float(finite("q1", scalar("q1", q1)))
    q2 = float(finite("q2", scalar("q2", q2)))
    omega = float(positive("omega", scalar("omega", omega)))
    if isinstance(terms, str):
        terms = (terms,)
    try:
        terms = tuple(terms)
    except TypeError:
        raise ValueError(f"terms must be a non-empty selection of {list(NONLINEAR_TERMS)!r}, "
                         f"got {terms!r}") from None
    unknown = [t for t in terms if not isinstance(t, str) or t not in NONLINEAR_TERMS]
    if unknown or not terms:
        raise ValueError(f"terms must be a non-empty selection of {list(NONLINEAR_TERMS)!r}, got {terms!r}")
    n_time = integer_at_least("n_time", n_time, 16)
    X1, X2 = model.linear_modes().shapes[0]
    tau = (np.arange(n_time) + 0.5) * 2 * np.pi / n_time
    s = np.sin(tau)
    a, b = X1 * q1 + X2 * q2, (q1 + q2) / model.l          # amplitudes of x and phi
    ph, phd, phdd, xdd = b * s, b * omega * np.cos(tau), -b * omega**2 * s, -a * omega**2 * s
    parts = {"inertia": model.Mc * xdd * (np.cos(ph) - 1),  # xddot cos(phi), phi equation
             "gravity": model.Mc * model.g * (np.sin(ph) - ph),
             "piston row": X1 * model.Mc * model.l * (phdd * (np.cos(ph) - 1) - phd**2 * np.sin(ph))}
    return float(2 * np.mean(sum(parts[t] for t in terms) * s))
