"""Stiffness-proportional (Rayleigh) damping of the Exudyn rod, and its free-decay calibration.

Exudyn's ANCF cable element (``ObjectANCFCable2D``) takes viscous damping of its two strain
measures: ``bendingDamping`` ``d_b`` with the virtual work ``INT d_b kappa_dot delta kappa dx``
and ``axialDamping`` ``d_a`` with ``INT d_a eps_dot delta eps dx``.  With ``d_b = beta E I`` and
``d_a = beta E A`` this is stiffness-proportional Rayleigh damping ``C = beta K``: every mode of
the free rod gets the damping ratio ``beta omega_n / 2``.  (Mass-proportional damping would act
on the absolute velocities and brake the rigid-body motion of the rod, so it is not used.)
Calibration: ``beta = 2 eta / omega_1`` with the first bending frequency of the unloaded
pinned-pinned rod, ``omega_1 = pi^2 sqrt(E I / (M3 L^3))``, gives that mode the damping ratio
``eta``; bending mode ``n`` then has ``n^2 eta`` and the rod-piston axial mode
``eta omega_axial / omega_1``.  The linear models of
:mod:`slidercrank.rod.steady_state` use the same damping (``C_jj = 2 eta pi^2 j^4 sqrt(S)``
per crank radian).

:func:`free_decay` checks the calibration by measurement: the rod alone, pinned at both ends
(one end free to slide axially), released from its first mode shape, in the same Exudyn
elements and integrator as :func:`slidercrank.rod.multibody.simulate`; the logarithmic
decrement of the midspan deflection gives the damping ratio, the zero crossings the frequency.
Units: in, lbf, s.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .._validate import in_range, integer_at_least, positive, scalar
from ..cases import THESIS_ROD, NeubauerRod
from ..numerics import peaks as _peaks

__all__ = ["rayleigh_beta", "first_bending_frequency", "free_decay", "FreeDecay"]

PI = np.pi
#: Newton variants of the Exudyn runs (``newton`` of :func:`slidercrank.rod.multibody.simulate`).
NEWTON = ("full", "per_step", "reuse")
#: Linear solvers of the Newton steps (``linear_solver`` of
#: :func:`slidercrank.rod.multibody.simulate`): Exudyn's own dense LU, Eigen's dense LU with
#: partial pivoting, Eigen's sparse LU.
LINEAR_SOLVERS = ("exudyn_dense", "eigen_dense", "eigen_sparse")
#: The linear solver each Newton variant uses unless told otherwise.
DEFAULT_LINEAR_SOLVER = {"full": "exudyn_dense", "per_step": "eigen_sparse", "reuse": "eigen_dense"}


def _settings(exu, nsteps, t_end, rho, newton="full", linear_solver=None):
    """Exudyn's generalized-alpha settings of every run of the rod: ``nsteps`` steps to ``t_end``
    (s), spectral radius ``rho``, sensors at every step, no files, one thread.

    ``newton="full"``: full Newton (the Jacobian at every iteration), by default with Exudyn's
    dense solver.
    ``newton="per_step"``: the Jacobian once per step (Exudyn's modified Newton with
    ``modifiedNewtonJacUpdatePerStep``, recomputed whenever the iteration contracts slowly), by
    default with Eigen's sparse LU, to the same Newton tolerances at a lower cost (a quarter to
    a third less CPU in the book's runs, ``benchmarks/bench_multibody_newton.py``); the
    responses agree with full Newton to ~1e-8 relative (``tests/test_perf_rod.py``), which only
    a run that amplifies round-off (an undamped run over many revolutions of a parametrically
    unstable case) can turn into a visible difference.
    ``newton="reuse"``: Exudyn's modified Newton with the Jacobian kept from step to step and
    recomputed only when the iteration contracts slowly (by default with Eigen's dense LU):
    the same Newton tolerances again, responses within 1e-8 to 1e-6 relative of full Newton
    (``tests/test_multibody_solvers.py``), the cheapest variant for runs that do not amplify round-off.

    ``linear_solver`` (a name of :data:`LINEAR_SOLVERS`, default
    :data:`DEFAULT_LINEAR_SOLVER` of the variant) changes only the factorisation: Eigen's dense
    LU gives full Newton's responses to round-off (~1e-13 relative) at 50-75 % of the CPU
    of Exudyn's dense solver on these small systems.
    """
    if newton not in NEWTON:
        raise ValueError(f"newton must be one of {NEWTON!r}, got {newton!r}")
    if linear_solver is None:
        linear_solver = DEFAULT_LINEAR_SOLVER[newton]
    if linear_solver not in LINEAR_SOLVERS:
        raise ValueError(f"linear_solver must be one of {LINEAR_SOLVERS!r}, got {linear_solver!r}")
    ss = exu.SimulationSettings()
    ss.timeIntegration.numberOfSteps = nsteps
    ss.timeIntegration.endTime = t_end
    ss.timeIntegration.verboseMode = 0
    ss.timeIntegration.generalizedAlpha.spectralRadius = rho
    if newton == "full":
        ss.timeIntegration.newton.useModifiedNewton = False
    else:
        ss.timeIntegration.newton.useModifiedNewton = True
        ss.timeIntegration.newton.modifiedNewtonJacUpdatePerStep = newton == "per_step"
    ss.linearSolver.solverType = {"exudyn_dense": exu.LinearSolverType.EXUdense,
                                  "eigen_dense": exu.LinearSolverType.EigenDense,
                                  "eigen_sparse": exu.LinearSolverType.EigenSparse}[linear_solver]
    ss.solution.file.write = False
    ss.solution.sensors.writePeriod = t_end / nsteps
    ss.show.statistics = False
    ss.show.computationTime = False
    ss.parallel.numberOfThreads = 1
    return ss


def _rod(rod):
    if not isinstance(rod, NeubauerRod):
        raise ValueError(f"rod must be a NeubauerRod, got {type(rod).__name__}")
    return rod


def first_bending_frequency(L, rod: NeubauerRod = THESIS_ROD):
    """``omega_1 = pi^2 sqrt(E I / (M3 L^3))`` (rad/s) of the unloaded pinned-pinned rod.

    ``rod`` supplies E (psi), I (in^4) and the rod mass M3 (lbf s^2/in); ``L`` (in) > 0.
    In crank radians this is ``pi^2 sqrt(S) omega``.
    """
    L = float(positive("L", scalar("L", L)))
    rod = _rod(rod)
    return float(PI**2 * np.sqrt(rod.E * rod.I / (rod.M3 * L**3)))


def rayleigh_beta(eta, L, rod: NeubauerRod = THESIS_ROD):
    """Stiffness-proportional damping coefficient ``beta = 2 eta / omega_1`` (s).

    Parameters
    ----------
    eta : float
        Damping ratio of the first bending mode of the unloaded pinned-pinned rod, in [0, 1).
    L : float
        Rod length (in), > 0.
    rod : NeubauerRod, optional
        E, I and M3 of the rod.

    Returns
    -------
    float
        ``beta`` (s): element damping ``beta E I`` (bending) and ``beta E A`` (axial).
    """
    eta = float(in_range("eta", scalar("eta", eta), lo=0.0, hi=1.0, hi_open=True))
    return 2.0 * eta / first_bending_frequency(L, rod)


@dataclass(frozen=True)
class FreeDecay:
    """Free decay of the first bending mode of the pinned-pinned rod (:func:`free_decay`).

    Attributes
    ----------
    eta : float
        Requested damping ratio.
    L : float
        Rod length (in).
    elements, steps_per_period, spectral_radius : int, int, float
        Exudyn model and integrator settings.
    t : numpy.ndarray
        Time (s).
    midspan : numpy.ndarray
        Transverse deflection of the rod's material midpoint (in).
    eta_measured : float
        Damping ratio from the logarithmic decrement of successive maxima,
        ``delta / sqrt(4 pi^2 + delta^2)``, ``delta`` fitted over all maxima.
    omega_measured : float
        Damped frequency from the mean spacing of the maxima (rad/s).
    omega_theory : float
        ``omega_1`` of :func:`first_bending_frequency` (rad/s).
    """

    eta: float
    L: float
    elements: int
    steps_per_period: int
    spectral_radius: float
    t: np.ndarray
    midspan: np.ndarray
    eta_measured: float
    omega_measured: float
    omega_theory: float

    def peaks(self) -> pd.DataFrame:
        """Largest maximum and minimum of the midspan deflection in each period of
        ``omega_1`` (:func:`slidercrank.numerics.peaks.main_peaks` on the phase
        ``omega_1 t``; ``theta_deg`` is that phase in degrees)."""
        return _peaks.main_peaks(self.omega_theory * self.t, self.midspan)

    def to_frame(self) -> pd.DataFrame:
        """``t, midspan``, one row per stored step."""
        return pd.DataFrame({"t": self.t, "midspan": self.midspan})


def free_decay(eta, L=12.0, rod: NeubauerRod = THESIS_ROD, elements=8, periods=12,
               steps_per_period=200, spectral_radius=0.9, amplitude=1e-3):
    """Measure the damping ratio of the first bending mode of the damped Exudyn rod.

    The rod (``elements`` ANCF cable elements, ``d_b = beta E I``, ``d_a = beta E A``,
    ``beta`` from :func:`rayleigh_beta`) is pinned at ``x = 0``, held at ``y = 0`` and free
    to slide axially at ``x = L``, and released at rest from ``w = amplitude sin(pi x / L)``.

    Parameters
    ----------
    eta : float
        Damping ratio the calibration should give, in [0, 1).
    L : float, optional
        Rod length (in), > 0.
    rod : NeubauerRod, optional
        E, I, area, M3.
    elements : int, optional
        ANCF elements, >= 2.
    periods : int, optional
        Periods of ``omega_1`` to integrate, >= 3.
    steps_per_period : int, optional
        Time steps per period, >= 20.
    spectral_radius : float, optional
        Generalized-alpha ``rho_inf`` in [0, 1).
    amplitude : float, optional
        Initial midspan deflection (in), in (0, 0.01 L] (small: a linear vibration).

    Returns
    -------
    FreeDecay

    Raises
    ------
    ValueError
        For invalid input.
    RuntimeError
        If Exudyn's solver fails or fewer than three maxima are found.
    """
    eta = float(in_range("eta", scalar("eta", eta), lo=0.0, hi=1.0, hi_open=True))
    L = float(positive("L", scalar("L", L)))
    rod = _rod(rod)
    N_el = integer_at_least("elements", elements, 2)
    periods = integer_at_least("periods", periods, 3)
    spp = integer_at_least("steps_per_period", steps_per_period, 20)
    rho = float(in_range("spectral_radius", scalar("spectral_radius", spectral_radius), lo=0.0, hi=1.0, hi_open=True))
    a = float(in_range("amplitude", scalar("amplitude", amplitude), lo=0.0, hi=0.01 * L, lo_open=True))

    import exudyn as exu
    from exudyn import itemInterface as ii

    om1 = first_bending_frequency(L, rod)
    beta = rayleigh_beta(eta, L, rod)
    EI, EA = rod.E * rod.I, rod.E * rod.area
    le = L / N_el
    s = np.arange(N_el + 1) * le
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    nodes = [mbs.AddNode(ii.NodePoint2DSlope1(
        referenceCoordinates=[s[i], 0.0, 1.0, 0.0],
        initialCoordinates=[0.0, a * np.sin(PI * s[i] / L), 0.0, a * PI / L * np.cos(PI * s[i] / L)]))
        for i in range(N_el + 1)]
    cables = [mbs.AddObject(ii.ObjectANCFCable2D(
        nodeNumbers=[nodes[i], nodes[i + 1]], length=le, massPerLength=rod.M3 / L,
        bendingStiffness=EI, axialStiffness=EA, bendingDamping=beta * EI,
        axialDamping=beta * EA)) for i in range(N_el)]
    ground = mbs.AddNode(ii.NodePointGround())
    mg = mbs.AddMarker(ii.MarkerNodeCoordinate(nodeNumber=ground, coordinate=0))
    for node, coords in ((nodes[0], (0, 1)), (nodes[-1], (1,))):
        for k in coords:
            mk = mbs.AddMarker(ii.MarkerNodeCoordinate(nodeNumber=node, coordinate=k))
            mbs.AddObject(ii.ObjectConnectorCoordinate(markerNumbers=[mg, mk]))
    kmid = min(N_el // 2, N_el - 1)
    sM = mbs.AddSensor(ii.SensorBody(bodyNumber=cables[kmid], localPosition=[L / 2 - kmid * le, 0, 0],
                                     outputVariableType=exu.OutputVariableType.Position,
                                     storeInternal=True, writeToFile=False))
    mbs.Assemble()
    nsteps = periods * spp
    t_end = periods * 2 * PI / om1
    ss = _settings(exu, nsteps, t_end, rho)
    try:
        ok = mbs.SolveDynamic(ss, solverType=exu.DynamicSolverType.GeneralizedAlpha)
    except Exception as err:
        raise RuntimeError(f"Exudyn's solver failed in the free decay (eta = {eta}): {err}") from None
    if ok is False:
        raise RuntimeError(f"Exudyn's solver did not converge in the free decay (eta = {eta})")
    d = np.asarray(mbs.GetSensorStoredData(sM))
    t, w = d[:, 0], d[:, 2]
    # maxima by a parabola through each discrete local maximum
    i = np.flatnonzero((w[1:-1] > w[:-2]) & (w[1:-1] >= w[2:]) & (w[1:-1] > 0)) + 1
    if i.size < 3:
        raise RuntimeError(f"free decay: fewer than three maxima found (eta = {eta})")
    y0, y1, y2 = w[i - 1], w[i], w[i + 1]
    den = y0 - 2 * y1 + y2
    dx = 0.5 * (y0 - y2) / den
    tp = t[i] + dx * (t[1] - t[0])
    wp = y1 - 0.25 * (y0 - y2) * dx
    k = np.arange(wp.size)
    delta = -np.polyfit(k, np.log(wp), 1)[0]
    eta_m = float(delta / np.sqrt(4 * PI**2 + delta**2))
    omega_m = float(2 * PI / np.mean(np.diff(tp)))
    return FreeDecay(eta=eta, L=L, elements=N_el, steps_per_period=spp, spectral_radius=rho,
                     t=t, midspan=w, eta_measured=eta_m, omega_measured=omega_m,
                     omega_theory=om1)
