"""Neubauer's uncoupled (modal) equations of the elastic connecting rod, (29)-(42), app. C.

The simplified rod equation (22),
``E I w'''' + m3 w_tt - K cos(theta) w'' = -m3 beta(x, t)`` with pinned ends, is projected on
the sine modes ``sin(n pi x / L)``.  Because those modes are eigenfunctions of both spatial
operators (``d^4/dx^4`` and ``d^2/dx^2``) with the same boundary conditions, the projection
decouples exactly into one damped/undamped Mathieu-type equation per mode (primes: d/dtheta),

``q_n'' + 2 eta Omega_n q_n' + Omega_n^2(theta) q_n = F_n(theta)``,
``Omega_n^2 = n^4 pi^4 S + n^2 pi^2 Z cos(theta)``,

with the dimensionless speed parameter ``S = E I / (M3 omega^2 L^3)`` (39) and mechanism
parameter ``Z = (1 + M4/M3) r/L`` (40).  ``eta = 0`` gives (37') (odd n) and (38') (even n);
``eta > 0`` gives the damped equations (42).  The rod starts straight and at rest,
``q_n(0) = q_n'(0) = 0``.

Two integrators, both vectorised over a batch of cases (n, S, Z, eta, r, L broadcast together):

* ``method="rk4"``: the thesis's classical fourth-order Runge-Kutta at a fixed crank step
  ``dtheta_deg`` (0.5 deg in the thesis).  Because the equation is linear, one RK4 step is an
  affine map ``y_{k+1} = M_k y_k + b_k``; all maps are built at once with numpy and composed by
  an associative (Hillis-Steele) prefix scan (:mod:`slidercrank.numerics.rk4`), so the whole
  sweep costs ``log2(steps)`` array operations instead of a Python loop over steps.  The result
  is RK4 exactly (up to round-off).  The step must obey the RK4 step rule of that module, with
  the damping and the periodic stiffness in it.
* ``method="dop853"``: scipy's adaptive 8th-order Dormand-Prince on the stacked state of all
  cases (one ``solve_ivp`` call), the independent check.

The stiffness, damping and forcing come from :mod:`slidercrank.rod.galerkin` (the thesis's
``K cos(theta)`` by default; ``axial_force="pin"``, the other uniform load, also decouples).
The dimensionless parameters live in :mod:`slidercrank.rod.parameters` and the rod shortening
in :mod:`slidercrank.rod.shortening`; their names are importable from here as before.

Units: ``q`` is in the length unit of ``r`` and ``L`` (the thesis: inch); ``theta`` in rad.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp

from .._validate import (broadcast, choice, crank_rod, finite, flag, integer_at_least, nonnegative,
                         positive, scalar)
from ..floquet import core as floquet
from ..mechanism.kinematics import check_crank
from ..numerics.peaks import _peak_records
from ..numerics.rk4 import (MARGIN, SAFE_RADIUS, _mv, affine_prefix_scan, check_rk4_step,
                            rk4_step_maps, step_ok)
from . import axial as _axial
from .galerkin import _damping_diag, _forcing, _uniform, modal_diagonal
from .parameters import (_out, crank_speed, max_crank_speed,  # noqa: F401  (re-exported)
                         mechanism_parameter, speed_parameter, static_limit_exceeded,
                         static_limit_S)
from .model import _own_arrays
from .shortening import _check_n, piston_error, rod_shortening  # noqa: F401

__all__ = ["modal_stiffness", "modal_forcing", "solve_mode", "solve", "periodic_response",
           "ModalResponse", "rk4_loop"]

PI = np.pi
#: Uniform axial-force models: with them the sine modes decouple.
UNIFORM = tuple(n for n in _axial.NAMES if _axial.resolve(n).uniform)


# -- coefficients ------------------------------------------------------------------------------
def modal_stiffness(n, theta, S, Z):
    """``Omega_n^2(theta) = n^4 pi^4 S + n^2 pi^2 Z cos(theta)`` (dimensionless, per rad^2 of
    crank angle), the time-varying stiffness of (37'), (38'), (42)
    (:mod:`slidercrank.rod.galerkin`).

    Parameters
    ----------
    n : int or array_like of int
        Mode number(s), >= 1.
    theta : array_like
        Crank angle (rad).
    S, Z : float or array_like
        Speed parameter (> 0) and mechanism parameter (>= 0).
    """
    n = _check_n(n)
    theta = finite("theta", theta)
    S, Z = positive("S", S), nonnegative("Z", Z)
    broadcast(n=n, theta=theta, S=S, Z=Z)
    return modal_diagonal(n, S, _axial._K_cos(theta, Z))


def modal_forcing(n, theta, r, L):
    """Modal forcing ``F_n(theta)`` of (37'), (38') (length unit of ``r``).

    The sine-series projection of the rigid-body transverse acceleration,
    ``F_n = -(2/L) INT_0^L (beta/omega^2) sin(n pi x/L) dx`` with
    ``beta/omega^2 = -r sin(theta + phi) + x (r/L) G(theta)`` (4a'):

    * odd n:  ``F_n = (2 r/(n pi)) [2 sin(theta + phi) - G(theta)]``
    * even n: ``F_n = (2 r/(n pi)) G(theta)``

    Parameters
    ----------
    n : int or array_like of int
        Mode number(s), >= 1; broadcast against ``theta``.
    theta : array_like
        Crank angle (rad).
    r, L : float or array_like
        Crank and rod length (same unit), ``0 < r < L``.
    """
    n = _check_n(n)
    theta = finite("theta", theta)
    r, L = check_crank(r, L)
    broadcast(n=n, theta=theta, r=r, L=L)
    return _forcing(n, theta, r, L)


# -- results -------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ModalResponse:
    """Response ``q_n(theta)`` of one or several modal equations on one crank-angle grid.

    Attributes
    ----------
    n, S, Z, eta, r, L : numpy.ndarray
        The cases, all of the batch shape ``shape`` (0-d for a single case).
    theta : numpy.ndarray
        Crank angles (rad), 1-D, from ``theta[0]`` (0 for a start from rest).
    q, dq : numpy.ndarray
        Modal amplitude (length unit of r) and ``dq/dtheta``, shape ``shape + theta.shape``.
    method : str
        ``"rk4"`` (fixed step) or ``"dop853"`` (adaptive).
    static_limit_exceeded : numpy.ndarray of bool
        Where ``Z >= n^2 pi^2 S``: the stiffness turns negative near theta = pi (49).
    dtheta_deg, revolutions, damping, axial_force :
        The settings it ran with (``revolutions = 1`` for a periodic response).
    periodic : bool
        True for a steady-state (periodic) response from :func:`periodic_response`.
    spectral_radius : numpy.ndarray
        Largest modulus of the Floquet multipliers over one revolution (RK4 monodromy); < 1
        means the steady state is attracting.  NaN when not computed.
    """

    n: np.ndarray
    S: np.ndarray
    Z: np.ndarray
    eta: np.ndarray
    r: np.ndarray
    L: np.ndarray
    theta: np.ndarray
    q: np.ndarray
    dq: np.ndarray
    method: str
    static_limit_exceeded: np.ndarray
    periodic: bool = False
    spectral_radius: np.ndarray = field(default_factory=lambda: np.array(np.nan))
    dtheta_deg: float = float("nan")
    revolutions: int = 0
    damping: str = "varying"
    axial_force: str = "thesis"

    def __post_init__(self):
        if not (isinstance(self.static_limit_exceeded, (bool, np.bool_)) or (
                isinstance(self.static_limit_exceeded, np.ndarray)
                and self.static_limit_exceeded.dtype.kind == "b")):
            raise ValueError("static_limit_exceeded must be a boolean array, got "
                             f"{self.static_limit_exceeded!r}")
        _own_arrays(self, ("n", "S", "Z", "eta", "r", "L", "theta", "q", "dq",
                           "static_limit_exceeded", "spectral_radius"),
                    finite=("theta", "q", "dq"), boolean=("static_limit_exceeded",))
        for k in ("n", "S", "Z", "eta", "r", "L"):
            finite(k, getattr(self, k))
        positive("S", self.S)
        nonnegative("Z", self.Z)
        nonnegative("eta", self.eta)
        crank_rod(self.r, self.L)
        if np.any(self.n < 1) or np.any(self.n != np.round(self.n)):
            raise ValueError(f"n must hold integers >= 1 (mode numbers), got {self.n.ravel()[0]!r}")
        rho = self.spectral_radius                    # NaN: not computed
        if np.any(np.isinf(rho)) or np.any(rho < 0):
            raise ValueError(f"spectral_radius must be >= 0 and finite (NaN: not computed), got "
                             f"{rho.ravel()[0]!r}")
        shape = self.S.shape
        for k in ("n", "Z", "eta", "r", "L", "static_limit_exceeded"):
            if getattr(self, k).shape != shape:
                raise ValueError(f"{k} must have the batch shape {shape} of S, got {getattr(self, k).shape}")
        for k in ("q", "dq"):
            if getattr(self, k).shape != shape + self.theta.shape:
                raise ValueError(f"{k} must have the shape batch + theta = {shape + self.theta.shape}, "
                                 f"got {getattr(self, k).shape}")
        broadcast(spectral_radius=self.spectral_radius, S=self.S)
        choice("method", self.method, ("rk4", "dop853"))
        choice("damping", self.damping, ("varying", "mean"))
        choice("axial_force", self.axial_force, _axial.NAMES)
        flag("periodic", self.periodic)
        integer_at_least("revolutions", self.revolutions, 0)
        d = self.dtheta_deg
        if not (isinstance(d, float) and np.isnan(d)):       # NaN: not recorded
            object.__setattr__(self, "dtheta_deg", float(positive("dtheta_deg", scalar("dtheta_deg", d))))

    @property
    def shape(self) -> tuple:
        """Batch shape of the cases."""
        return self.S.shape

    @property
    def theta_deg(self) -> np.ndarray:
        """Crank angles in degrees."""
        return np.degrees(self.theta)

    @property
    def any_static_limit_exceeded(self) -> bool:
        """True if any case violates ``Z < n^2 pi^2 S``."""
        return bool(np.any(self.static_limit_exceeded))

    def max_abs(self, theta_max_deg: float | None = None) -> np.ndarray:
        """``max |q|`` per case over the grid (or up to ``theta_max_deg``, which must lie on or
        beyond the first grid angle)."""
        if theta_max_deg is not None:
            tmax = float(finite("theta_max_deg", scalar("theta_max_deg", theta_max_deg)))
            if tmax < self.theta_deg[0]:
                raise ValueError(f"theta_max_deg must be >= {self.theta_deg[0]!r} (the start), got {tmax!r}")
        q = self.q if theta_max_deg is None else self.q[..., self.theta_deg <= theta_max_deg + 1e-9]
        return np.max(np.abs(q), axis=-1)

    def delta_L(self) -> np.ndarray:
        """Rod shortening ``Delta L = (n pi)^2 q^2 / (4 L)`` along the response (app. C)."""
        return rod_shortening(self.q, self.L[..., None], n=self.n[..., None])

    def delta_XB(self) -> np.ndarray:
        """Piston displacement error ``Delta X_B = Delta L sqrt(1 - (r/L)^2 sin^2 theta)``."""
        return piston_error(self.q, self.theta, self.r[..., None], self.L[..., None],
                            n=self.n[..., None])

    def peaks(self) -> pd.DataFrame:
        """The main peaks: in each crank revolution the largest positive and the largest
        negative value of ``q`` (Table 1's "main peaks"), located to sub-step precision by a
        parabola through the grid extremum and its neighbours.

        Returns
        -------
        pandas.DataFrame
            One row per case and peak, sorted by crank angle within a case; columns ``case``
            (flat index), ``n, S, Z, eta, revolution, kind`` ("max"/"min"), ``theta_deg``,
            ``q``, ``delta_L``, ``delta_XB`` (the last two from app. C at the peak), and
            ``value`` (= ``q``: the column every rod solver's peaks share).
        """
        records = []
        flat = [np.ravel(a) for a in (self.n, self.S, self.Z, self.eta, self.r, self.L)]
        qf = self.q.reshape(-1, self.theta.size)
        for c in range(qf.shape[0]):
            n, S, Z, eta, r, L = (a[c] for a in flat)
            for k, kind, th, qp in _peak_records(self.theta, qf[c]):
                records.append(dict(case=c, n=int(n), S=float(S), Z=float(Z), eta=float(eta),
                                    revolution=k, kind=kind, theta_deg=float(np.degrees(th)),
                                    q=float(qp),
                                    delta_L=float(rod_shortening(qp, L, n=int(n))),
                                    delta_XB=float(piston_error(qp, th, r, L, n=int(n)))))
        df = pd.DataFrame.from_records(records)
        df["value"] = df["q"]
        return df.sort_values(["case", "theta_deg"], kind="stable").reset_index(drop=True)

    def to_frame(self) -> pd.DataFrame:
        """Long table: one row per case and crank angle (``case, n, S, Z, eta, theta_deg, q,
        dq``)."""
        qf = self.q.reshape(-1, self.theta.size)
        dqf = self.dq.reshape(-1, self.theta.size)
        m = qf.shape[0]
        rep = lambda a: np.repeat(np.ravel(a), self.theta.size)  # noqa: E731
        return pd.DataFrame({
            "case": np.repeat(np.arange(m), self.theta.size),
            "n": rep(self.n).astype(int), "S": rep(self.S), "Z": rep(self.Z), "eta": rep(self.eta),
            "theta_deg": np.tile(self.theta_deg, m), "q": qf.ravel(), "dq": dqf.ravel(),
        })


# -- solvers ---------------------------------------------------------------------------------------
def solve_mode(n, S, Z, r, L, eta=0.0, revolutions=2, dtheta_deg=0.5, method="rk4",
               rtol=1e-10, atol=1e-12, damping="varying", axial_force="thesis"):
    """Integrate the modal equation(s) (37'), (38') or (42) from rest over whole revolutions.

    ``q'' + 2 eta Omega_n q' + Omega_n^2 q = F_n(theta)``, ``q(0) = q'(0) = 0``.  All of
    ``n, S, Z, eta, r, L`` broadcast to one batch of cases which is integrated in one call.

    Parameters
    ----------
    n : int or array_like of int
        Mode number(s), >= 1 (odd: (37'), even: (38')).
    S : float or array_like
        Speed parameter (39), > 0.
    Z : float or array_like
        Mechanism parameter (40), >= 0.  ``Z >= n^2 pi^2 S`` is allowed (the thesis computes
        such cases) and flagged in ``static_limit_exceeded``.
    r, L : float or array_like
        Crank and rod length (in, or any length unit: ``q`` comes out in it), ``0 < r < L``.
    eta : float or array_like, optional
        Damping ratio of (42), >= 0 (the thesis uses 0.10).  The damping term uses the
        time-varying ``Omega_n = sqrt(Omega_n^2)``; where ``Omega_n^2 < 0`` (beyond the static
        limit) it is taken as 0 (no damping while the rod is statically unstable).
    revolutions : int, optional
        Number of crank revolutions, >= 1 (Table 1: 2).
    dtheta_deg : float, optional
        Output grid step and, for ``"rk4"``, the integration step (deg), in (0, 10]; the RK4
        step must obey the step rule of :mod:`slidercrank.numerics.rk4` (damping included).
    method : {"rk4", "dop853"}, optional
        Fixed-step classical RK4 (the thesis's method) or scipy's adaptive DOP853.
    rtol, atol : float, optional
        Tolerances of ``"dop853"`` (ignored by ``"rk4"``).
    damping : {"varying", "mean"}, optional
        ``"varying"`` (default): ``2 eta Omega_n(theta)`` as in (42); ``"mean"``: the constant
        ``2 eta n^2 pi^2 sqrt(S)`` (the frequency without axial load), a variant to show how
        much the form of the damping term matters.
    axial_force : {"thesis", "pin", ...}, optional
        A uniform axial-force model of :mod:`slidercrank.rod.axial` (``"thesis"`` = ``"22"``
        = ``"K"``: ``K cos(theta)``; ``"pin"``: the exact rigid-body pin force, needs
        ``Z >= r/L``).  Models with the rod's axial inertia couple the modes: use
        :func:`slidercrank.rod.linear.linear_response` for them.

    Returns
    -------
    ModalResponse
    """
    case = _cases(n, S, Z, r, L, eta, axial_force)
    case["mean_damping"] = choice("damping", damping, ("varying", "mean")) == "mean"
    revolutions = integer_at_least("revolutions", revolutions, 1)
    theta = _grid(revolutions * 2 * PI, dtheta_deg)
    method = choice("method", method, ("rk4", "dop853"))
    rtol = float(positive("rtol", scalar("rtol", rtol)))      # checked whatever the method
    atol = float(positive("atol", scalar("atol", atol)))
    y0 = np.zeros(case["S"].shape + (2,))
    if method == "rk4":
        coef = _coeffs(case, _half_grid(theta))
        _check_rk4_step(case, theta, coef)
        Y, _ = _rk4_scan(case, theta, y0, coef)
    else:
        Y = _dop853(case, theta, y0, rtol, atol)
    return _result(case, theta, Y, method, revolutions)


def solve(problem, modes=1, axial_force="thesis", revolutions=2, dtheta_deg=0.5, method="rk4",
          damping="varying"):
    """:func:`solve_mode` for a :class:`~slidercrank.rod.model.RodProblem`: the uncoupled
    modal equations of ``modes`` (an int N for 1..N, or the mode numbers) with the problem's
    ``S, Z, r, L, eta``, in one batch (``result.q[i]`` is mode ``modes[i]``).

    Returns
    -------
    ModalResponse
    """
    from .galerkin import mode_numbers
    from .model import RodProblem

    if not isinstance(problem, RodProblem):
        raise ValueError(f"problem must be a RodProblem, got {type(problem).__name__}")
    n = mode_numbers(modes)
    p = problem
    return solve_mode(n, p.S, p.Z, p.r, p.L, eta=p.eta, revolutions=revolutions,
                      dtheta_deg=dtheta_deg, method=method, damping=damping,
                      axial_force=axial_force)


def periodic_response(n, S, Z, r, L, eta=0.1, dtheta_deg=0.5, damping="varying",
                      axial_force="thesis"):
    """Steady-state (2 pi-periodic) response of the damped modal equation(s) (42).

    The RK4 map over one revolution is affine, ``y(2 pi) = Phi y(0) + p``; the periodic state
    is ``y0 = (I - Phi)^-1 p`` (:func:`slidercrank.floquet.core.periodic_state`) and is
    integrated over one revolution.  It attracts every start (the thesis's "steady state") when
    the spectral radius of ``Phi`` is below 1, reported in the result.  Parameters as in
    :func:`solve_mode` (the same RK4 step rule); ``eta = 0`` is allowed (the periodic solution
    of (37') then exists but does not attract).
    """
    case = _cases(n, S, Z, r, L, eta, axial_force)
    case["mean_damping"] = choice("damping", damping, ("varying", "mean")) == "mean"
    theta = _grid(2 * PI, dtheta_deg)
    coef = _coeffs(case, _half_grid(theta))
    _check_rk4_step(case, theta, coef)
    y0 = np.zeros(case["S"].shape + (2,))
    _, (Phi, p) = _rk4_scan(case, theta, y0, coef)
    ystar = floquet.periodic_state(Phi, p)
    Y, _ = _rk4_scan(case, theta, ystar, coef)
    rho = floquet.spectral_radius(Phi)
    res = _result(case, theta, Y, "rk4", 1)
    return ModalResponse(**{**res.__dict__, "periodic": True, "spectral_radius": rho})


def rk4_loop(n, S, Z, r, L, eta=0.0, revolutions=2, dtheta_deg=0.5):
    """The same fixed-step RK4 as :func:`solve_mode`, written as a plain Python loop over steps
    and cases (scalar floats on the same coefficient samples): the naive baseline of the
    benchmarks and an independent check of the prefix-scan composition (time-varying damping
    of (42) only).  Returns ``(theta, q)`` with ``q`` of shape ``batch + theta.shape``."""
    case = _cases(n, S, Z, r, L, eta, "thesis")
    revolutions = integer_at_least("revolutions", revolutions, 1)
    theta = _grid(revolutions * 2 * PI, dtheta_deg)
    coef = _coeffs(case, _half_grid(theta))
    _check_rk4_step(case, theta, coef)
    h = float(theta[1] - theta[0])
    m = case["S"].size
    w2s, cs, Fs = (np.broadcast_to(a, case["S"].shape + a.shape[-1:]).reshape(m, -1).tolist()
                   for a in coef)
    out = np.zeros((m, theta.size))
    for c in range(m):
        w2, cc, F = w2s[c], cs[c], Fs[c]
        q = v = 0.0
        for k in range(theta.size - 1):
            i0, im, i1 = 2 * k, 2 * k + 1, 2 * k + 2
            a1, b1 = v, F[i0] - cc[i0] * v - w2[i0] * q
            qq, vv = q + h / 2 * a1, v + h / 2 * b1
            a2, b2 = vv, F[im] - cc[im] * vv - w2[im] * qq
            qq, vv = q + h / 2 * a2, v + h / 2 * b2
            a3, b3 = vv, F[im] - cc[im] * vv - w2[im] * qq
            qq, vv = q + h * a3, v + h * b3
            a4, b4 = vv, F[i1] - cc[i1] * vv - w2[i1] * qq
            q += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
            v += h / 6 * (b1 + 2 * b2 + 2 * b3 + b4)
            out[c, k + 1] = q
    return theta, out.reshape(case["S"].shape + theta.shape)


# -- internals ---------------------------------------------------------------------------------------
def _cases(n, S, Z, r, L, eta, axial_force="thesis"):
    model = _axial.resolve(axial_force)
    if not model.uniform:
        raise ValueError(f"axial_force must be a uniform model {sorted(UNIFORM)!r} for the uncoupled "
                         f"modal equations, got {axial_force!r}; models with the rod's axial "
                         f"inertia couple the modes (use slidercrank.rod.linear.linear_response)")
    n = np.asarray(_check_n(n))
    S = positive("S", S)
    Z = nonnegative("Z", Z)
    r, L = check_crank(r, L)
    eta = nonnegative("eta", eta)
    broadcast(n=n, S=S, Z=Z, r=r, L=L, eta=eta)
    n, S, Z, r, L, eta = np.broadcast_arrays(n, S, Z, r, L, eta)
    if model.exact_pin_force and np.any(Z < r / L - 1e-12):
        i = int(np.argmax(Z < r / L - 1e-12))
        raise ValueError(f"Z must be >= r/L (M4 >= 0) for axial_force = {axial_force!r}, got "
                         f"Z = {Z.ravel()[i]!r} at r/L = {(r / L).ravel()[i]!r}")
    return {"n": n.astype(float), "S": S.astype(float), "Z": Z.astype(float),
            "r": r.astype(float), "L": L.astype(float), "eta": eta.astype(float),
            "model": model}


def _grid(span, dtheta_deg):
    d = float(finite("dtheta_deg", scalar("dtheta_deg", dtheta_deg)))
    if not 0 < d <= 10:
        raise ValueError(f"dtheta_deg must lie in (0, 10], got {d!r}")
    steps = int(round(np.degrees(span) / d))
    if abs(steps * d - np.degrees(span)) > 1e-9 * np.degrees(span):
        raise ValueError(f"dtheta_deg must divide 360 exactly, got {d!r}")
    return np.linspace(0.0, span, steps + 1)


def _half_grid(theta):
    """Step points and midpoints: even indices are the steps, odd the midpoints."""
    return np.linspace(theta[0], theta[-1], 2 * theta.size - 1)


def _coeffs(case, t):
    """Stiffness Omega^2, damping 2 eta Omega and forcing at angles t; shape batch + t.shape
    (from :mod:`slidercrank.rod.galerkin`)."""
    e = (Ellipsis, None)
    n, S, Z, r, L, eta = (case[k][e] for k in ("n", "S", "Z", "r", "L", "eta"))
    T0 = case["model"]._coefficients(t, Z, r, L)[0]
    w2 = modal_diagonal(n, S, T0)
    c = _damping_diag(w2, n, S, eta, case.get("mean_damping", False))
    F = _forcing(n, t, r, L)
    return w2, c, F


def _check_rk4_step(case, theta, coef):
    """The RK4 step rule (:mod:`slidercrank.numerics.rk4`) on the eigenvalues
    ``-c/2 +- sqrt(c^2/4 - Omega^2)`` of every case at every step point and midpoint."""
    h = float(theta[1] - theta[0])
    w2, c, _ = (np.broadcast_to(a, case["S"].shape + coef[0].shape[-1:]) for a in coef)
    with np.errstate(over="ignore", invalid="ignore"):      # a huge damping: reported below
        # |lam| <= c/2 + sqrt(|c^2/4 - Omega^2|): inside the safe half-disk nothing more to check
        if np.all(h * (0.5 * c + np.sqrt(np.abs(0.25 * c * c - w2))) < SAFE_RADIUS * MARGIN):
            return
        disc = np.sqrt((0.25 * c * c - w2).astype(complex))
        lam = np.stack([-0.5 * c + disc, -0.5 * c - disc], axis=-1)
    flat = lam.reshape(-1, lam.shape[-2] * 2)
    if not np.all(np.isfinite(flat)):
        i = int(np.argmax(~np.all(np.isfinite(flat), axis=-1)))
        raise ValueError(f"eta = {float(np.ravel(case['eta'])[i]):g} and S = {float(np.ravel(case['S'])[i]):g} "
                         f"give eigenvalues beyond floating point (mode n = {int(np.ravel(case['n'])[i])})")
    bad = ~np.all(step_ok(h, flat), axis=-1)
    if not np.any(bad):
        return
    i = int(np.argmax(bad))
    n = int(np.ravel(case["n"])[i])
    S = float(np.ravel(case["S"])[i])
    eta = float(np.ravel(case["eta"])[i])
    Z = float(np.ravel(case["Z"])[i])
    where = f"mode n = {n} at S = {S:g}" + (f", eta = {eta:g}" if eta > 0 else "") + f", Z = {Z:g}"
    check_rk4_step(h, flat[i], where=where, remedy="use a smaller step or method='dop853'")


def _rk4_scan(case, theta, y0, coef):
    """Fixed-step RK4 for y' = A(t) y + f(t) over the grid, all cases at once.

    Returns the states (batch + (ntheta, 2)) and the one-sweep affine map (Phi, p).
    """
    h = theta[1] - theta[0]
    w2, c, F = coef
    A = _A(w2, c)
    f = np.stack([np.zeros_like(F), F], axis=-1)
    A0, Am, A1 = A[..., 0:-1:2, :, :], A[..., 1::2, :, :], A[..., 2::2, :, :]
    f0, fm, f1 = f[..., 0:-1:2, :], f[..., 1::2, :], f[..., 2::2, :]
    M, b = rk4_step_maps(A0, Am, A1, h, f0, fm, f1)
    # after the scan (M[k], b[k]) maps y_0 to y_{k+1}
    M, b = affine_prefix_scan(M, b)
    Y = _mv(M, y0[..., None, :]) + b
    Y = np.concatenate([y0[..., None, :], Y], axis=-2)
    return Y, (M[..., -1, :, :], b[..., -1, :])


def _A(w2, c):
    A = np.zeros(np.broadcast_shapes(w2.shape, c.shape) + (2, 2))
    A[..., 0, 1] = 1.0
    A[..., 1, 0] = -w2
    A[..., 1, 1] = -c
    return A


def _dop853(case, theta, y0, rtol, atol):
    shape = case["S"].shape
    m = int(np.prod(shape))
    flat = {k: (v.reshape(m) if isinstance(v, np.ndarray) else v) for k, v in case.items()}

    def rhs(t, y):
        q, v = y[:m], y[m:]
        w2, c, F = (a[..., 0] for a in _coeffs(flat, np.array([t])))
        return np.concatenate([v, F - c * v - w2 * q])

    sol = solve_ivp(rhs, (theta[0], theta[-1]), np.concatenate([y0.reshape(m, 2)[:, 0],
                                                                 y0.reshape(m, 2)[:, 1]]),
                    method="DOP853", t_eval=theta, rtol=rtol, atol=atol)
    if not sol.success:
        raise RuntimeError(f"DOP853 did not reach theta = {theta[-1]!r}: {sol.message}")
    Y = np.stack([sol.y[:m], sol.y[m:]], axis=-1)        # (m, ntheta, 2)
    return Y.reshape(shape + (theta.size, 2))


def _result(case, theta, Y, method, revolutions):
    exceeded = case["Z"] >= _uniform(case["n"], case["S"])       # (49)
    return ModalResponse(n=case["n"].astype(int), S=case["S"], Z=case["Z"], eta=case["eta"],
                         r=case["r"], L=case["L"], theta=theta, q=Y[..., 0], dq=Y[..., 1],
                         method=method, static_limit_exceeded=exceeded,
                         dtheta_deg=float(np.degrees(theta[1] - theta[0])),
                         revolutions=int(revolutions),
                         damping="mean" if case.get("mean_damping", False) else "varying",
                         axial_force=case["model"].name)
