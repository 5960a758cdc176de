"""Damped periodic steady state of the linear rod models, and the bending stress, against speed.

The linear transverse equation of the rod (:mod:`slidercrank.rod.galerkin`, Galerkin on
``sin(j pi x / L)``, primes: d/dtheta, ``omega = 1``, ``M3 = 1``) with stiffness-proportional
damping is the periodic linear system

``q'' + C q' + A(theta) q = F(theta)``,  ``A(theta + 2 pi) = A(theta)``,  ``F`` likewise,

with ``A = diag(pi^4 j^4 S) + A_N(theta)`` (bending stiffness plus the geometric stiffness of
the chosen axial force) and ``C = beta' diag(pi^4 j^4 S)``.  The damping is calibrated so that
the first bending mode of the unloaded pinned-pinned rod has the damping ratio ``eta``:
``beta' = 2 eta / Omega_1``, ``Omega_1 = pi^2 sqrt(S)``, i.e. ``C_jj = 2 eta pi^2 j^4 sqrt(S)``.
This is the damping of the Exudyn model with ``eta`` (:func:`slidercrank.rod.multibody_damping.rayleigh_beta`:
element damping ``beta E I`` on the curvature rate), so the two are compared like with like.

The steady state is computed directly as the periodic solution, with no transient: with the
state ``x = [q, q']``, ``x' = B(theta) x + f(theta)``, the monodromy ``M`` and the particular
solution ``x_p`` from ``x_p(0) = 0`` over one revolution, the periodic start is
``x0 = (I - M)^-1 x_p(2 pi)``.  ``M`` and ``x_p`` come together from the augmented system
``[x; 1]' = [[B, f], [0, 0]] [x; 1]``, propagated by the fourth-order Magnus method (two Gauss
points, one commutator, exponentials of the 2m+1 matrices by scaling and squaring, ``_expm``),
every speed of a sweep stacked in one array.  The periodic solution exists whenever 1 is not a
multiplier; it is the state the damped rod settles into only when every multiplier lies inside
the unit circle (``SteadyState.spectral_radius`` < 1): inside a parametric zone that
survives the damping it is unstable and not observed.  A second, independent method
(harmonic balance, ``_harmonic_balance``) checks it in the tests.

Outputs: the midspan amplitude ``max |w(L/2, theta)|`` over a revolution (length unit of r, L)
and the largest curvature ``max |w''(x, theta)|`` over the revolution and the rod; the bending
stress is ``sigma = E c |w''|`` with ``c`` the half depth of the section in the bending plane
(:func:`speed_sweep`; psi for E in psi and lengths in in).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .._validate import flag, in_range, integer_at_least, positive, scalar
from ..mechanism.kinematics import check_crank
from ..cases import THESIS_ROD, NeubauerRod
from ..numerics import peaks as _peaks
from . import axial as _axial
from . import galerkin as _galerkin

__all__ = ["periodic_response", "SteadyState", "speed_sweep", "SpeedSweep",
           "static_speed_limit", "half_depth", "consistent_rod", "STEEL_DENSITY", "STEPS"]

PI = np.pi
#: Magnus steps per revolution of :func:`periodic_response` (error ~ steps^-4).
STEPS = 360
#: Mass density of steel, 0.283 lb/in^3 over g = 386.088 in/s^2 (lbf s^2/in^4).
STEEL_DENSITY = 0.283 / 386.088
_G = np.sqrt(3.0) / 6.0
#: Round-off margin on the unit circle: undamped stable multipliers have |mu| = 1 +- 1e-12.
RADIUS_TOL = 1e-9


# --------------------------------------------------------------------------------------------
# validation
# --------------------------------------------------------------------------------------------
def _check(S, Z, r, L, axial_force, modes, eta, centripetal, steps):
    S = np.atleast_1d(positive("S", S)).astype(float)
    if S.ndim != 1:
        raise ValueError(f"S must be a scalar or a 1-D array, got shape {S.shape}")
    r, L = (float(v) for v in check_crank(scalar("r", r), scalar("L", L)))
    Z = float(in_range("Z", scalar("Z", Z), lo=r / L, hi=np.inf, hi_open=True))
    axial_force = _axial.resolve(axial_force).name
    modes = integer_at_least("modes", modes, 1)
    eta = float(in_range("eta", scalar("eta", eta), lo=0.0, hi=1.0, hi_open=True))
    centripetal = flag("centripetal", centripetal)
    steps = integer_at_least("steps", steps, 16)
    return S, Z, r, L, axial_force, modes, eta, bool(centripetal), steps


# --------------------------------------------------------------------------------------------
# the periodic solution
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class SteadyState:
    """Periodic (steady-state) response of a damped linear rod model at one or more speeds.

    Attributes
    ----------
    S : numpy.ndarray
        Speed parameters (39), shape ``(nS,)``.
    Z, r, L : float
        Mechanism parameter (40), crank and rod length (in).
    axial_force, modes, eta, centripetal, steps :
        Model and solver settings (``eta``: damping ratio of the unloaded first bending mode;
        ``steps``: Magnus steps per revolution).
    theta : numpy.ndarray
        Crank angles of one revolution (rad), ``steps + 1`` points.
    q : numpy.ndarray
        Modal amplitudes (in), shape ``(nS, modes, theta.size)``.
    midspan : numpy.ndarray
        ``w(L/2, theta)`` (in), shape ``(nS, theta.size)``.
    amplitude : numpy.ndarray
        ``max |w(L/2, theta)|`` over the revolution (in).
    curvature : numpy.ndarray
        ``max |w''(x, theta)|`` over the revolution and ``0 <= x <= L`` (1/in).
    spectral_radius : numpy.ndarray
        Largest ``|mu|`` of the damped monodromy: < 1 means the periodic solution attracts.
    closure : numpy.ndarray
        ``max |x(2 pi) - x(0)|`` of the computed orbit (in, in/rad): a check of periodicity.
    """

    S: np.ndarray
    Z: float
    r: float
    L: float
    axial_force: str
    modes: int
    eta: float
    centripetal: bool
    steps: int
    theta: np.ndarray
    q: np.ndarray
    midspan: np.ndarray
    amplitude: np.ndarray
    curvature: np.ndarray
    spectral_radius: np.ndarray
    closure: np.ndarray

    @property
    def reachable(self) -> np.ndarray:
        """True where the damped periodic solution is asymptotically stable (observable)."""
        return self.spectral_radius < 1.0 - RADIUS_TOL

    def peaks(self, index: int = 0) -> pd.DataFrame:
        """Main peaks of the steady-state midspan deflection at speed number ``index``."""
        index = integer_at_least("index", index, 0)
        if index >= self.S.size:
            raise ValueError(f"index must be < {self.S.size} (number of speeds), got {index}")
        return _peaks.main_peaks(self.theta, self.midspan[index])

    def to_frame(self) -> pd.DataFrame:
        """One row per speed: ``S, amplitude, curvature, spectral_radius, reachable``."""
        return pd.DataFrame({"S": self.S, "amplitude": self.amplitude,
                             "curvature": self.curvature,
                             "spectral_radius": self.spectral_radius,
                             "reachable": self.reachable})


def _coefficients(theta, Z, r, L, axial_force, modes, centripetal):
    """``A_N(theta)`` (the stiffness without the bending term ``pi^4 j^4 S``) and ``F(theta)``,
    shapes ``(nt, m, m)`` and ``(nt, m)``, from :mod:`slidercrank.rod.galerkin`."""
    K, _, F = _galerkin._core(0.0, Z, r, L, 0.0, _axial.resolve(axial_force),
                              np.arange(1, modes + 1), theta, centripetal=centripetal)
    return K, F


def _generators(S, Z, r, L, axial_force, modes, eta, centripetal, theta):
    """Augmented generators ``[[0, I, 0], [-A, -C, F], [0, 0, 0]]`` at the angles ``theta``.

    Shape ``(nS, theta.size, 2m+1, 2m+1)``.
    """
    A0, F = _coefficients(theta, Z, r, L, axial_force, modes, centripetal)
    m = modes
    j = np.arange(1, m + 1)
    kb = PI**4 * j**4 * S[:, None]                           # (nS, m) bending stiffness
    cd = 2.0 * eta * PI**2 * j**4 * np.sqrt(S)[:, None]      # (nS, m) damping
    n = 2 * m + 1
    G = np.zeros((S.size, theta.size, n, n))
    G[:, :, np.arange(m), m + np.arange(m)] = 1.0
    G[:, :, m:2 * m, :m] = -A0[None]
    G[:, :, m + np.arange(m), np.arange(m)] -= kb[:, None, :]
    G[:, :, m + np.arange(m), m + np.arange(m)] = -cd[:, None, :]
    G[:, :, m:2 * m, 2 * m] = F[None]
    return G


def periodic_response(S, Z, r, L, axial_force="exact", modes=3, eta=0.02, centripetal=False,
                      steps=STEPS):
    """Damped periodic steady state of a linear rod model, vectorised over speeds.

    Parameters
    ----------
    S : float or array_like
        Speed parameter(s) (39), > 0 (1-D).
    Z : float
        Mechanism parameter (40), >= r/L.
    r, L : float
        Crank and rod length (in), ``0 < r < L``.
    axial_force : {"thesis", "eq20", "pin", "exact"}, optional
        Axial-force model (:mod:`slidercrank.rod.axial`; old aliases accepted); ``"exact"``
        (the exact rigid-body axial force, with the rod's axial inertia) is the best linear
        model.
    modes : int, optional
        Sine modes, >= 1.
    eta : float, optional
        Damping ratio of the unloaded first bending mode, in [0, 1); stiffness-proportional
        (mode j gets ``j^2 eta``).  With ``eta = 0`` the periodic solution still exists off the
        resonances but nothing makes the rod settle into it.
    centripetal : bool, optional
        Keep the term ``-m3 phidot^2 w``.
    steps : int, optional
        Magnus steps per revolution, >= 16.

    Returns
    -------
    SteadyState

    Raises
    ------
    ValueError
        For invalid input, or if ``I - M`` is singular (a multiplier at 1: exact resonance).
    """
    S, Z, r, L, axial_force, modes, eta, centripetal, steps = _check(
        S, Z, r, L, axial_force, modes, eta, centripetal, steps)
    m = modes
    n = 2 * m + 1
    h = 2 * PI / steps
    k = np.arange(steps)
    tg = np.empty(2 * steps)
    tg[0::2] = h * (k + 0.5 - _G)
    tg[1::2] = h * (k + 0.5 + _G)
    G = _generators(S, Z, r, L, axial_force, modes, eta, centripetal, tg)
    # balance: with D = diag(I, w I, 1), w ~ the highest modal frequency, D^-1 G D has norm ~ w
    # instead of w^2 (fewer squarings in the exponential); exp(G) = D exp(D^-1 G D) D^-1
    w = PI**2 * m**2 * np.sqrt(S) + 1.0
    d = np.ones((S.size, n))
    d[:, m:2 * m] = w[:, None]
    G = G * (d[:, None, None, :] / d[:, None, :, None])
    G1, G2 = G[:, 0::2], G[:, 1::2]
    Om = 0.5 * h * (G1 + G2) + (np.sqrt(3.0) / 12.0) * h**2 * (G2 @ G1 - G1 @ G2)
    E = _expm(Om) * (d[:, None, :, None] / d[:, None, None, :])    # (nS, steps, n, n)
    P = np.empty((S.size, steps + 1, n, n))
    P[:, 0] = np.eye(n)
    for i in range(steps):
        P[:, i + 1] = E[:, i] @ P[:, i]
    M = P[:, -1, :2 * m, :2 * m]
    xp = P[:, -1, :2 * m, 2 * m]
    mu = np.linalg.eigvals(M)
    rad = np.max(np.abs(mu), axis=-1)
    dist = np.min(np.abs(mu - 1.0), axis=-1)
    if np.any(dist < 1e-10):
        bad = S[np.argmin(dist)]
        raise ValueError(f"I - M is singular at S = {bad!r}: a Floquet multiplier equals 1 "
                         "(exact resonance); no periodic solution")
    x0 = np.linalg.solve(np.eye(2 * m)[None] - M, xp[..., None])[..., 0]
    xa = np.concatenate([x0, np.ones((S.size, 1))], axis=1)
    X = np.einsum("stij,sj->sti", P, xa)                    # (nS, steps+1, n)
    closure = np.max(np.abs(X[:, -1, :2 * m] - X[:, 0, :2 * m]), axis=-1)
    q = np.transpose(X[:, :, :m], (0, 2, 1))                 # (nS, m, nt)
    j = np.arange(1, m + 1)
    midspan = np.einsum("smt,m->st", q, np.sin(j * PI / 2))
    curv = _max_curvature(q, L)
    theta = h * np.arange(steps + 1)
    return SteadyState(S=S, Z=Z, r=r, L=L, axial_force=axial_force, modes=m, eta=eta,
                       centripetal=centripetal, steps=steps, theta=theta, q=q, midspan=midspan,
                       amplitude=np.max(np.abs(midspan), axis=-1), curvature=curv,
                       spectral_radius=rad, closure=closure)


def _expm(X, degree=10):
    """Matrix exponentials of a stack of matrices, vectorised (scaling and squaring).

    The stack is scaled by ``2^-s`` so that every 1-norm is <= 1/2, the Taylor polynomial of
    ``degree`` (relative truncation error <= 2^-11 / 11! ~ 1.2e-11 at 10) is evaluated by
    Horner's rule for the whole stack, and the result squared ``s`` times.
    """
    nrm = float(np.max(np.abs(X).sum(axis=-2)))
    s = max(0, int(np.ceil(np.log2(max(2.0 * nrm, 1e-300)))))
    Xs = X / 2.0**s
    eye = np.eye(X.shape[-1])
    E = eye + Xs / degree
    for k in range(degree - 1, 0, -1):
        E = eye + (Xs @ E) / k
    for _ in range(s):
        E = E @ E
    return E


def _max_curvature(q, L, nx=49):
    """``max |w''|`` over the angles and ``nx`` points of the rod, refined by a parabola."""
    m = q.shape[1]
    j = np.arange(1, m + 1)
    x = np.linspace(0.0, L, nx)
    shape = (j[:, None] * PI / L) ** 2 * np.sin(j[:, None] * PI * x / L)      # (m, nx)
    c = np.abs(np.einsum("smt,mx->stx", q, shape))                            # (nS, nt, nx)
    cx = c.max(axis=1)                                                        # (nS, nx)
    i = np.clip(np.argmax(cx, axis=1), 1, nx - 2)
    s = np.arange(q.shape[0])
    y0, y1, y2 = cx[s, i - 1], cx[s, i], cx[s, i + 1]
    den = y0 - 2 * y1 + y2
    with np.errstate(invalid="ignore", divide="ignore"):
        d = np.where(den < 0, 0.5 * (y0 - y2) / den, 0.0)
    return np.maximum(y1 - 0.25 * (y0 - y2) * d, cx.max(axis=1))


def _harmonic_balance(S, Z, r, L, axial_force="exact", modes=3, eta=0.02, centripetal=False,
                      harmonics=32):
    """Periodic solution by harmonic balance (a second method for the tests).

    ``q = SUM_k Q_k e^{i k theta}``, ``|k| <= harmonics``; the Fourier coefficients of ``A`` and
    ``F`` by FFT on ``8 harmonics`` points; one dense complex solve per speed.  Returns the
    midspan deflection, shape ``(nS, 8 harmonics)``, on ``theta = 2 pi i / (8 harmonics)``.
    """
    S, Z, r, L, axial_force, modes, eta, centripetal, _ = _check(
        S, Z, r, L, axial_force, modes, eta, centripetal, 16)
    H = integer_at_least("harmonics", harmonics, 2)
    m = modes
    nt = 8 * H
    th = 2 * PI * np.arange(nt) / nt
    A0, F = _coefficients(th, Z, r, L, axial_force, m, centripetal)
    Ah = np.fft.fft(A0, axis=0) / nt                         # A0 = SUM_k Ah[k] e^{ik th}
    Fh = np.fft.fft(F, axis=0) / nt
    ks = np.arange(-H, H + 1)
    nk = ks.size
    j = np.arange(1, m + 1)
    big = np.zeros((S.size, nk * m, nk * m), dtype=complex)
    rhs = np.zeros((S.size, nk * m), dtype=complex)
    for a, k in enumerate(ks):
        rhs[:, a * m:(a + 1) * m] = Fh[k % nt]
        for b, l in enumerate(ks):
            big[:, a * m:(a + 1) * m, b * m:(b + 1) * m] = Ah[(k - l) % nt]
        d = (-k**2 + PI**4 * j**4 * S[:, None]
             + 1j * k * 2 * eta * PI**2 * j**4 * np.sqrt(S)[:, None])
        big[:, a * m + np.arange(m), a * m + np.arange(m)] += d
    Q = np.linalg.solve(big, rhs[..., None])[..., 0].reshape(S.size, nk, m)
    mid = np.einsum("skm,m->sk", Q, np.sin(j * PI / 2))
    w = np.real(np.einsum("sk,kt->st", mid, np.exp(1j * np.outer(ks, th))))
    return th, w


# --------------------------------------------------------------------------------------------
# physical sweep
# --------------------------------------------------------------------------------------------
def static_speed_limit(Z, L, rod: NeubauerRod = THESIS_ROD):
    """The thesis's static speed limit (49), ``omega = sqrt(pi^2 E I / (Z M3 L^3))`` (rad/s).

    At this speed ``S = Z / pi^2``: the compressive axial load ``K`` at bottom dead centre
    reaches Euler's load of the pinned rod.  ``rod`` supplies E (psi), I (in^4), M3
    (lbf s^2/in); ``L`` in in, ``Z > 0``.
    """
    Z = float(positive("Z", scalar("Z", Z)))
    L = float(positive("L", scalar("L", L)))
    if not isinstance(rod, NeubauerRod):
        raise ValueError(f"rod must be a NeubauerRod, got {type(rod).__name__}")
    return float(np.sqrt(PI**2 * rod.E * rod.I / (Z * rod.M3 * L**3)))


def half_depth(rod: NeubauerRod = THESIS_ROD):
    """Half depth ``c`` (in) of a rectangular section in the bending plane, ``sqrt(3 I / A)``.

    The thesis's 1 in x 0.63 in section (``I = 0.0208`` in^4, ``A = 0.63`` in^2) bends about its
    wide side: ``c = 0.315`` in.
    """
    if not isinstance(rod, NeubauerRod):
        raise ValueError(f"rod must be a NeubauerRod, got {type(rod).__name__}")
    return float(np.sqrt(3.0 * rod.I / rod.area))


def consistent_rod(L, rod: NeubauerRod = THESIS_ROD, density=STEEL_DENSITY):
    """A rod of the same section and material whose mass follows its length, ``M3 = rho A L``.

    The thesis's ``M3 = 0.0022`` lbf s^2/in belongs to its 6 in rod (p. 59) and is kept by the
    dimensionless cases whatever ``L``; a family of real rods has ``M3`` proportional to ``L``.

    Parameters
    ----------
    L : float
        Rod length (in), > 0.
    rod : NeubauerRod, optional
        Section (I, area) and E; its r, L, M3, M4 are replaced (r = L/6 kept as a default
        only to satisfy the data class; the sweep takes r and Z separately).
    density : float, optional
        Mass density (lbf s^2/in^4), > 0; default steel.

    Returns
    -------
    NeubauerRod
    """
    L = float(positive("L", scalar("L", L)))
    density = float(positive("density", scalar("density", density)))
    if not isinstance(rod, NeubauerRod):
        raise ValueError(f"rod must be a NeubauerRod, got {type(rod).__name__}")
    M3 = density * rod.area * L
    return rod.with_(M3=M3, L=L, r=L / 6.0, M4=M3 * 5.0)


@dataclass(frozen=True)
class SpeedSweep:
    """Steady-state amplitude and bending stress against crank speed (:func:`speed_sweep`).

    Attributes
    ----------
    fraction : numpy.ndarray
        Crank speed over the static limit (49).
    omega : numpy.ndarray
        Crank speed (rad/s).
    omega_limit : float
        Static speed limit (49) (rad/s).
    c : float
        Half depth of the section (in).
    E : float
        Young's modulus (psi).
    stress : numpy.ndarray
        Largest bending stress ``E c max|w''|`` over a revolution and the rod (psi).
    resonances : pandas.DataFrame
        ``mode, order, S, fraction``: speeds where the mean bending frequency of a mode
        (``sqrt`` of the revolution-average of its diagonal stiffness) is ``order`` times the
        crank speed, inside the swept range.
    zones : pandas.DataFrame
        ``fraction_lo, fraction_hi, max_spectral_radius``: speed intervals of the sweep where
        the periodic solution is unstable (spectral radius > 1), edges by bisection
        between sweep points (zones narrower than the sweep spacing can be missed).
    response : SteadyState
        The periodic solutions.
    """

    fraction: np.ndarray
    omega: np.ndarray
    omega_limit: float
    c: float
    E: float
    stress: np.ndarray
    resonances: pd.DataFrame
    zones: pd.DataFrame
    response: SteadyState

    @property
    def amplitude(self) -> np.ndarray:
        """Steady-state midspan amplitude (in)."""
        return self.response.amplitude

    def peaks(self, index: int = 0) -> pd.DataFrame:
        """Main peaks of the steady-state midspan deflection at sweep point ``index``."""
        return self.response.peaks(index)

    def to_frame(self) -> pd.DataFrame:
        """One row per speed: fraction, omega (rad/s), rpm, S, amplitude (in), stress (psi),
        spectral radius, reachable."""
        r = self.response
        return pd.DataFrame({"fraction": self.fraction, "omega_rad_s": self.omega,
                             "rpm": self.omega * 30 / PI, "S": r.S, "amplitude_in": r.amplitude,
                             "stress_psi": self.stress, "spectral_radius": r.spectral_radius,
                             "reachable": r.reachable})


def speed_sweep(Z, r, L, rod: NeubauerRod = THESIS_ROD, fractions=None, axial_force="exact",
                modes=3, eta=0.02, centripetal=False, c=None, steps=STEPS):
    """Steady-state amplitude and bending stress of a physical rod against crank speed.

    Speeds are fractions ``nu`` of the static limit (49); ``S = (Z / pi^2) / nu^2``.

    Parameters
    ----------
    Z : float
        Mechanism parameter (40), >= r/L (fixes the piston mass ``M4 = M3 (Z L/r - 1)``).
    r, L : float
        Crank and rod length (in), ``0 < r < L``.
    rod : NeubauerRod, optional
        E (psi), I (in^4), M3 (lbf s^2/in), area (in^2); its own r, L, M4 are ignored.
    fractions : array_like, optional
        Speeds over the static limit, each in (0, 1]; default 100 points from 0.1 to 1.
    axial_force, modes, eta, centripetal, steps :
        As in :func:`periodic_response`.
    c : float, optional
        Half depth of the section (in), > 0; default :func:`half_depth` (rectangle).

    Returns
    -------
    SpeedSweep
    """
    if not isinstance(rod, NeubauerRod):
        raise ValueError(f"rod must be a NeubauerRod, got {type(rod).__name__}")
    if fractions is None:
        fractions = np.linspace(0.1, 1.0, 100)
    nu = np.atleast_1d(in_range("fractions", fractions, lo=0.0, hi=1.0, lo_open=True))
    if nu.ndim != 1:
        raise ValueError(f"fractions must be a 1-D array, got shape {nu.shape}")
    c = half_depth(rod) if c is None else float(positive("c", scalar("c", c)))
    Z = float(positive("Z", scalar("Z", Z)))
    S = (Z / PI**2) / nu**2
    res = periodic_response(S, Z, r, L, axial_force=axial_force, modes=modes, eta=eta,
                            centripetal=centripetal, steps=steps)
    wlim = static_speed_limit(Z, L, rod)
    stress = rod.E * c * res.curvature
    # resonances: mean modal stiffness = pi^4 n^4 S + mean(A0_nn)
    th = np.linspace(0.0, 2 * PI, 721)[:-1]
    A0, _ = _coefficients(th, res.Z, res.r, res.L, res.axial_force, res.modes, res.centripetal)
    rows = []
    for i in range(res.modes):
        a0 = float(np.mean(A0[:, i, i]))
        n4 = PI**4 * (i + 1) ** 4
        kmax = int(np.ceil(np.sqrt(n4 * S.max() + a0))) + 1
        for k in range(1, kmax + 1):
            Sk = (k**2 - a0) / n4
            if Sk <= 0:
                continue
            f = np.sqrt(Z / PI**2 / Sk)
            if nu.min() <= f <= nu.max():
                rows.append({"mode": i + 1, "order": k, "S": Sk, "fraction": f})
    resonances = pd.DataFrame(rows, columns=["mode", "order", "S", "fraction"])
    zones = _zones(nu, res, Z, r, L, axial_force, modes, eta, centripetal, steps)
    return SpeedSweep(fraction=nu, omega=nu * wlim, omega_limit=wlim, c=c, E=rod.E,
                      stress=stress, resonances=resonances, zones=zones, response=res)


def _zones(nu, res, Z, r, L, axial_force, modes, eta, centripetal, steps, iterations=30):
    """Intervals of ``nu`` with spectral radius >= 1, edges bisected between sweep points."""
    order = np.argsort(nu)
    f = nu[order]
    bad = res.spectral_radius[order] > 1.0 + RADIUS_TOL
    out = []

    def edge(a, b, a_bad):
        for _ in range(iterations):
            mid = 0.5 * (a + b)
            rad = periodic_response((Z / PI**2) / mid**2, Z, r, L, axial_force, modes, eta,
                                    centripetal, steps).spectral_radius[0]
            if (rad > 1.0 + RADIUS_TOL) == a_bad:
                a = mid
            else:
                b = mid
        return 0.5 * (a + b)

    i = 0
    while i < f.size:
        if not bad[i]:
            i += 1
            continue
        j = i
        while j + 1 < f.size and bad[j + 1]:
            j += 1
        lo = f[i] if i == 0 else edge(f[i], f[i - 1], True)
        hi = f[j] if j == f.size - 1 else edge(f[j], f[j + 1], True)
        out.append({"fraction_lo": min(lo, hi), "fraction_hi": max(lo, hi),
                    "max_spectral_radius": float(np.max(res.spectral_radius[order][i:j + 1]))})
        i = j + 1
    return pd.DataFrame(out, columns=["fraction_lo", "fraction_hi", "max_spectral_radius"])
