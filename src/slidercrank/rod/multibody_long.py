"""Long runs of the full Exudyn model: envelopes, damped steady state, axial vibration.

* :func:`revolution_envelope` -- the largest ``|y|`` in each crank revolution of a response.
* :func:`floquet_prediction` -- what the linear theory predicts for a long undamped run: the
  spectral radius of the monodromy (growth factor per revolution, ``ln`` of it the growth
  rate) and the Floquet frequencies, whose distance from the nearest crank harmonic sets the
  beat period of the response started from rest.
* :func:`full_steady_state` -- the damped full model run until its transient has died out
  (the number of revolutions from the damped linear model's spectral radius), the amplitude
  and the largest bending stress of its last revolution beside the linear periodic solution
  of :mod:`slidercrank.rod.steady_state`.
* :func:`axial_frequency` and :func:`spectrum` -- the rod-piston axial mode and the spectrum
  (in crank orders) of a response, for the interaction of axial and bending vibration.

Units: in, lbf, s; angles in rad (crank orders: frequency over the crank speed).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.optimize import brentq

from .._validate import finite, in_range, integer_at_least, positive, scalar
from ..mechanism.kinematics import check_crank
from ..cases import THESIS_ROD, NeubauerRod
from ..numerics import peaks as _peaks
from . import linear as _linear
from . import multibody as _mb
from . import steady_state as _ss

__all__ = ["revolution_envelope", "floquet_prediction", "FloquetPrediction",
           "full_steady_state", "FullSteadyState", "axial_frequency", "spectrum"]

PI = np.pi


_theta_y = _peaks.check_curve


def revolution_envelope(theta, y) -> pd.DataFrame:
    """Largest ``|y|`` in each crank revolution.

    Parameters
    ----------
    theta : array_like
        Crank angles (rad), increasing, from 0.
    y : array_like
        Response on ``theta`` (e.g. the midspan deflection, in).

    Returns
    -------
    pandas.DataFrame
        ``revolution`` (1, 2, ...) and ``max_abs``; the last sample (``theta = 2 pi n``) counts
        in revolution ``n``.
    """
    theta, y = _theta_y(theta, y)
    n = max(int(np.ceil(theta[-1] / (2 * PI) - 1e-9)), 1)
    rev = np.minimum(np.floor(theta / (2 * PI) + 1e-9).astype(int), n - 1)
    env = np.array([np.max(np.abs(y[rev == k])) if np.any(rev == k) else np.nan for k in range(n)])
    return pd.DataFrame({"revolution": np.arange(1, n + 1), "max_abs": env})


@dataclass(frozen=True)
class FloquetPrediction:
    """Undamped linear prediction for a long run (:func:`floquet_prediction`).

    Attributes
    ----------
    S, Z, r, L, axial_force, modes :
        The case and the linear model.
    multipliers : numpy.ndarray
        Floquet multipliers per revolution, by decreasing modulus.
    spectral_radius : float
        Largest ``|mu|``: the growth factor per revolution of the fastest-growing solution.
    growth_rate : float
        ``ln(spectral_radius)`` per revolution (0 on the unit circle).
    exponents : numpy.ndarray
        Floquet frequencies ``arg(mu) / 2 pi`` in (-1/2, 1/2], one per conjugate pair (>= 0),
        in crank orders modulo 1.
    beat_periods : numpy.ndarray
        ``1 / |exponent|`` (revolutions): the period of the beat between the free vibration
        and the nearest crank harmonic of the forced response.
    """

    S: float
    Z: float
    r: float
    L: float
    axial_force: str
    modes: int
    multipliers: np.ndarray
    spectral_radius: float
    growth_rate: float
    exponents: np.ndarray
    beat_periods: np.ndarray

    def to_frame(self) -> pd.DataFrame:
        """One row per multiplier: ``real, imag, modulus, exponent``."""
        mu = self.multipliers
        return pd.DataFrame({"real": mu.real, "imag": mu.imag, "modulus": np.abs(mu),
                             "exponent": np.angle(mu) / (2 * PI)})


def floquet_prediction(S, Z, r, L, axial_force="exact", modes=3):
    """Floquet multipliers of the undamped linear model and the growth and beat they imply.

    Parameters
    ----------
    S : float
        Speed parameter (39), > 0.
    Z : float
        Mechanism parameter (40), >= r/L.
    r, L : float
        Crank and rod length (in), ``0 < r < L``.
    axial_force : str, optional
        Axial-force model (:mod:`slidercrank.rod.axial`); default the best linear model.
    modes : int, optional
        Sine modes, >= 1.

    Returns
    -------
    FloquetPrediction
    """
    S = float(positive("S", scalar("S", S)))
    res = _ss.periodic_response(S, Z, r, L, axial_force=axial_force, modes=modes, eta=0.0)
    mu = np.asarray(_linear.floquet_multipliers(S, res.Z, res.r, res.L, axial_force=axial_force,
                                                modes=res.modes))
    rad = float(np.max(np.abs(mu)))
    ex = np.angle(mu) / (2 * PI)
    pos = np.unique(np.round(np.abs(ex[np.abs(mu) > 0]), 12))
    with np.errstate(divide="ignore"):
        beats = np.where(pos > 0, 1.0 / pos, np.inf)
    return FloquetPrediction(S=S, Z=res.Z, r=res.r, L=res.L, axial_force=res.axial_force,
                             modes=res.modes, multipliers=mu, spectral_radius=rad,
                             growth_rate=float(np.log(rad)), exponents=pos, beat_periods=beats)


@dataclass(frozen=True)
class FullSteadyState:
    """Damped full model run to its steady state (:func:`full_steady_state`).

    Attributes
    ----------
    S, Z, r, L, eta : float
        The case and the damping ratio.
    revolutions : int
        Revolutions run.
    amplitude : float
        ``max |midspan|`` in the last revolution (in).
    stress : float
        Largest bending stress ``E c |curvature|`` over the last revolution and the rod (psi).
    settled : float
        ``|amplitude - max|midspan| of the revolution before| / amplitude``.
    linear_amplitude, linear_stress : float
        The same from the linear periodic solution (exact axial force, 3 modes).
    result : MultibodyResult
        The run.
    """

    S: float
    Z: float
    r: float
    L: float
    eta: float
    revolutions: int
    amplitude: float
    stress: float
    settled: float
    linear_amplitude: float
    linear_stress: float
    result: _mb.MultibodyResult

    @property
    def difference(self) -> float:
        """``amplitude / linear_amplitude - 1`` (full model against the linear theory)."""
        return self.amplitude / self.linear_amplitude - 1.0

    def peaks(self) -> pd.DataFrame:
        """Main peaks of the last revolution (``theta_deg`` from its start)."""
        th, w = self._last()
        return _peaks.main_peaks(th - th[0], w)

    def _last(self):
        th = self.result.theta
        sel = th >= th[-1] - 2 * PI - 1e-9
        return th[sel], self.result.midspan[sel]

    def to_frame(self) -> pd.DataFrame:
        """The envelope of the run (:func:`revolution_envelope` of the midspan)."""
        return revolution_envelope(self.result.theta, self.result.midspan)


def full_steady_state(S, Z, r, L, eta=0.02, tol=1e-2, max_revolutions=60, elements=8,
                      dtheta_deg=None, rod: NeubauerRod = THESIS_ROD, c=None, newton="full",
                      linear_solver=None):
    """Run the damped full model until the start transient has decayed below ``tol``.

    The transient of the linear model decays by its damped spectral radius ``rho`` per
    revolution; the run lasts ``ceil(ln(tol) / ln(rho)) + 1`` revolutions (at least 3).

    Parameters
    ----------
    S : float
        Speed parameter (39), > 0.
    Z : float
        Mechanism parameter (40), >= r/L.
    r, L : float
        Crank and rod length (in).
    eta : float, optional
        Damping ratio of the first bending mode, in (0, 1).
    tol : float, optional
        Remaining share of the start transient, in (0, 0.5].
    max_revolutions : int, optional
        Cap on the run, >= 3; a ``ValueError`` if the damping is too light for it.
    elements, dtheta_deg, rod, newton, linear_solver :
        As in :func:`slidercrank.rod.multibody.simulate`.
    c : float, optional
        Half depth of the section (in); default :func:`slidercrank.rod.steady_state.half_depth`.

    Returns
    -------
    FullSteadyState
    """
    eta = float(in_range("eta", scalar("eta", eta), lo=0.0, hi=1.0, lo_open=True, hi_open=True))
    tol = float(in_range("tol", scalar("tol", tol), lo=0.0, hi=0.5, lo_open=True))
    nmax = integer_at_least("max_revolutions", max_revolutions, 3)
    if not isinstance(rod, NeubauerRod):
        raise ValueError(f"rod must be a NeubauerRod, got {type(rod).__name__}")
    c = _ss.half_depth(rod) if c is None else float(positive("c", scalar("c", c)))
    lin = _ss.periodic_response(S, Z, r, L, axial_force="exact", modes=3, eta=eta)
    rho = float(lin.spectral_radius[0])
    if rho >= 1.0:
        raise ValueError(f"eta = {eta} does not stabilise S = {S}: the linear spectral radius is "
                         f"{rho:.4f} >= 1, there is no steady state")
    n = max(3, int(np.ceil(np.log(tol) / np.log(rho))) + 1)
    if n > nmax:
        raise ValueError(f"max_revolutions = {nmax} is too few: the transient needs {n} "
                         f"revolutions to decay to tol = {tol} (spectral radius {rho:.4f})")
    res = _mb.simulate(S, Z, r, L, elements=elements, revolutions=n, dtheta_deg=dtheta_deg,
                       eta=eta, rod=rod, newton=newton, linear_solver=linear_solver)
    env = revolution_envelope(res.theta, res.midspan).max_abs.to_numpy()
    last = res.theta >= res.theta[-1] - 2 * PI - 1e-9
    stress = float(rod.E * c * np.max(np.abs(res.curvature[last])))
    return FullSteadyState(S=float(S), Z=lin.Z, r=lin.r, L=lin.L, eta=eta, revolutions=n,
                           amplitude=float(env[-1]), stress=stress,
                           settled=float(abs(env[-1] - env[-2]) / env[-1]),
                           linear_amplitude=float(lin.amplitude[0]),
                           linear_stress=float(rod.E * c * lin.curvature[0]), result=res)


def axial_frequency(Z, r, L, rod: NeubauerRod = THESIS_ROD, axial_stiffness_factor=1.0):
    """First axial mode of the rod (fixed at the crank pin) carrying the piston mass (rad/s).

    ``beta L tan(beta L) = M3 / M4`` with ``M4 = M3 (Z L / r - 1)``, and
    ``omega_a = beta L sqrt(E A / (M3 L))``; without rod mass this is ``sqrt(E A / (L M4))``.

    Parameters
    ----------
    Z : float
        Mechanism parameter (40), > r/L (a piston mass > 0).
    r, L : float
        Crank and rod length (in), ``0 < r < L``.
    rod : NeubauerRod, optional
        E (psi), area (in^2), M3 (lbf s^2/in).
    axial_stiffness_factor : float, optional
        Multiplies ``E A`` (> 0), as in :func:`slidercrank.rod.multibody.simulate`.
    """
    r, L = (float(v) for v in check_crank(scalar("r", r), scalar("L", L)))
    Z = float(in_range("Z", scalar("Z", Z), lo=r / L, lo_open=True))
    if not isinstance(rod, NeubauerRod):
        raise ValueError(f"rod must be a NeubauerRod, got {type(rod).__name__}")
    fac = float(positive("axial_stiffness_factor", scalar("axial_stiffness_factor", axial_stiffness_factor)))
    ratio = 1.0 / (Z * L / r - 1.0)                              # M3 / M4
    bl = brentq(lambda x: x * np.tan(x) - ratio, 1e-12, PI / 2 - 1e-12, xtol=1e-14)
    return float(bl * np.sqrt(rod.E * rod.area * fac / (rod.M3 * L)))


def spectrum(theta, y, first_revolution=0, window=True) -> pd.DataFrame:
    """Amplitude spectrum of a response in crank orders over whole revolutions.

    Parameters
    ----------
    theta : array_like
        Crank angles (rad), uniform, increasing.
    y : array_like
        Response on ``theta``.
    first_revolution : int, optional
        Revolutions skipped at the start (>= 0); the rest, cut to whole revolutions, is used.
    window : bool, optional
        Hann window (amplitude-corrected) against leakage of non-harmonic content.

    Returns
    -------
    pandas.DataFrame
        ``order`` (frequency over the crank speed) and ``amplitude`` (unit of ``y``; the mean
        removed).
    """
    theta, y = _theta_y(theta, y)
    k0 = integer_at_least("first_revolution", first_revolution, 0)
    if not isinstance(window, (bool, np.bool_)):
        raise ValueError(f"window must be True or False, got {window!r}")
    h = theta[1] - theta[0]
    if np.max(np.abs(np.diff(theta) - h)) > 1e-6 * h:
        raise ValueError("theta must be uniform")
    n_rev = int(np.floor((theta[-1] - theta[0]) / (2 * PI) + 1e-9)) - k0
    if n_rev < 1:
        raise ValueError(f"first_revolution = {k0} leaves no whole revolution")
    per = int(round(2 * PI / h))
    i0 = int(round((2 * PI * k0 - theta[0]) / h))
    seg = y[i0:i0 + n_rev * per]
    seg = seg - seg.mean()
    w = np.hanning(seg.size) if window else np.ones(seg.size)
    amp = 2.0 * np.abs(np.fft.rfft(seg * w)) / np.sum(w)
    order = np.fft.rfftfreq(seg.size, d=h) * 2 * PI
    return pd.DataFrame({"order": order, "amplitude": amp})
