"""The full flexible slider-crank in Exudyn, and the linear models it is measured against.

Neubauer's (1963) theory linearises the rod's motion about the rigid-body motion and replaces
the axial force in the rod by ``K cos(theta)`` (appendix B).  This module builds the model
that makes none of these assumptions and the family of linear models that make them one at a
time:

* :func:`simulate` -- planar in-line slider-crank in Exudyn (:cite:`gerstmayr2023`): the crank
  pin A driven kinematically at constant speed (``theta = omega t``), the connecting rod as
  ``elements`` geometrically exact ANCF cable elements (``ObjectANCFCable2D``: axial strain
  ``|r'| - 1``, material curvature, large rotation), moment-free pins at both ends (positions
  constrained, slopes free), the piston a point mass ``M4`` on the rod end constrained to the
  slide line; no gravity or friction; optional stiffness-proportional (Rayleigh) damping of
  the rod, calibrated to a damping ratio ``eta`` of its first bending mode
  (:mod:`slidercrank.rod.multibody_damping`); otherwise no damping but the integrator's (below).
* :func:`~slidercrank.rod.linear.linear_response` -- Galerkin (sine-series) solution of the *linear* transverse
  equation ``EI w'''' + m3 wddot - (N w')' = -m3 beta`` with a choice of axial force ``N(x,
  theta)``: ``"K"`` (``N = K cos theta``, eq 22), ``"K_inertia"`` (``N = K cos theta + INT_0^x
  m3 alpha``, eq 20), ``"pin"`` (the exact rigid-body pin force at A, uniform along the rod)
  and ``"exact"`` (the exact rigid-body axial force distribution, :func:`~slidercrank.rod.axial.rigid_axial_force`).
* :func:`~slidercrank.rod.axial.rigid_axial_force` -- the axial force of the exact rigid-body motion along the rod.

Physical data are the thesis's rod (:data:`slidercrank.cases.THESIS_ROD`: E = 30e6 psi,
I = 0.0208 in^4, A = 0.63 in^2, M3 = 0.0022 lbf s^2/in); for a requested ``(S, Z, r, L)`` the
crank speed and piston mass follow from (39), (40) (:func:`physical_data`).  Units: in, lbf, s.

Sign conventions are those of :mod:`slidercrank.mechanism.kinematics`: ``A = r (cos theta, sin theta)``,
rod frame ``e_x`` from A to B, ``e_y`` = ``e_x`` turned +90 deg; the midspan deflection is the
signed distance of the rod's material midpoint from the chord A-B along ``e_y``, the same sign
as ``w`` in :mod:`slidercrank.rod.modal` and :mod:`slidercrank.rod.beam`.

Time integration: Exudyn's implicit generalized-alpha method (index-3 constraints, full Newton),
second-order accurate; its numerical damping is set by the spectral radius at infinite
frequency ``rho_inf`` (``spectral_radius``, default 0.9; Exudyn requires ``rho_inf < 1`` for
index-3 constraints).  The damping acts only on frequencies approaching the step's limit
(``omega_mode h`` of order 1): the highest modes of the discretised rod.  The bending vibration
(2-6 times the crank speed at Table 1's case, >= 240 steps a period with
:func:`default_step_deg`) and even the rod-piston axial mode (~10 times the crank speed,
``omega_mode h ~ 0.05``) are practically undamped, which the chapter measures.
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .._validate import choice, in_range, integer_at_least, positive, scalar
from ..cases import THESIS_ROD, NeubauerRod
from ..numerics import peaks
from .axial import _axial_force, rigid_axial_force  # noqa: F401  (re-exported)
from ..mechanism.kinematics import SliderCrank
from .linear import (H_OMEGA_MAX, LinearResult, _linear_coefficients, _problem,  # noqa: F401
                     _substeps, floquet_multipliers, linear_response)
from .galerkin import _modal_stiffness
from .model import _omega
from .multibody_damping import DEFAULT_LINEAR_SOLVER, LINEAR_SOLVERS, NEWTON, _settings, rayleigh_beta

__all__ = ["physical_data", "main_peaks", "default_step_deg", "simulate", "MultibodyResult",
           "AXIAL_FORCES", "STARTS"]

PI = np.pi
#: The multibody chapter's names of the axial-force models of :func:`~slidercrank.rod.linear.linear_response` (any
#: name of :data:`slidercrank.rod.axial.NAMES` is accepted: ``"K"`` is ``"thesis"``,
#: ``"K_inertia"`` is ``"eq20"``).  The linear models live in :mod:`slidercrank.rod.linear`
#: and the axial force in :mod:`slidercrank.rod.axial`; the names are re-exported here.
AXIAL_FORCES = ("K", "K_inertia", "pin", "exact")
#: Start states of :func:`simulate`.
STARTS = ("linear", "unstrained")


# --------------------------------------------------------------------------------------------
# inputs
# --------------------------------------------------------------------------------------------
def _check_case(S, Z, r, L):
    """Validate a scalar (S, Z, r, L) case with a piston (Z >= r/L); return floats and the
    mechanism."""
    p = _problem(S, Z, r, L)
    return p.S, p.Z, p.r, p.L, SliderCrank(p.r, p.L)


def physical_data(S, Z, r, L, rod: NeubauerRod = THESIS_ROD):
    """Crank speed and piston mass that give the requested ``S`` and ``Z`` with the thesis's rod.

    ``omega = sqrt(E I / (M3 L^3 S))`` from (39) and ``M4 = M3 (Z L / r - 1)`` from (40).

    Parameters
    ----------
    S : float
        Speed parameter ``E I / (M3 omega^2 L^3)``, > 0.
    Z : float
        Mechanism parameter ``(1 + M4/M3) r/L``, >= r/L (a piston mass >= 0).
    r, L : float
        Crank and rod length (in), ``0 < r < L``.
    rod : NeubauerRod, optional
        E (psi), I (in^4), M3 (lbf s^2/in) of the rod; its own ``r``, ``L``, ``M4`` are ignored.

    Returns
    -------
    omega : float
        Crank speed (rad/s).
    M4 : float
        Piston mass (lbf s^2/in).
    """
    S, Z, r, L, _ = _check_case(S, Z, r, L)
    if not isinstance(rod, NeubauerRod):
        raise ValueError(f"rod must be a NeubauerRod, got {type(rod).__name__}")
    omega = float(_omega(rod.E, rod.I, rod.M3, L, S))
    M4 = float(rod.M3 * (Z * L / r - 1.0))
    return omega, M4


# --------------------------------------------------------------------------------------------
# peaks
# --------------------------------------------------------------------------------------------
#: Re-exported: the peak definition shared with ``modal`` and ``beam``.
main_peaks = peaks.main_peaks


# --------------------------------------------------------------------------------------------
# the multibody model
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class MultibodyResult:
    """Result of :func:`simulate`.

    Attributes
    ----------
    S, Z, r, L : float
        The case (r, L in in).
    omega : float
        Crank speed (rad/s).
    M4 : float
        Piston mass (lbf s^2/in).
    elements, dtheta_deg, spectral_radius, start, axial_stiffness, eta, damp_axial :
        Model and solver settings (``axial_stiffness`` = EA in lbf; ``eta`` the damping ratio
        of the unloaded first bending mode, ``damp_axial`` whether the axial strain rate is
        damped with the same ``beta``).
    theta : numpy.ndarray
        Crank angles (rad), ``omega t``.
    midspan : numpy.ndarray
        Signed distance of the rod's material midpoint from the chord A-B along ``e_y`` (in).
    chord : numpy.ndarray
        Distance A-B (in): ``L`` plus axial stretch minus the bending shortening.
    piston : numpy.ndarray
        Piston position ``X_B`` (in).
    pin_force_x, pin_force_y : numpy.ndarray
        Force of the crank on the rod at A in the chord frame (lbf): along ``e_x`` (the
        thesis's ``Rx``) and ``e_y`` (``Ry``).
    curvature : numpy.ndarray
        Material curvature (1/in) along the rod, shape ``(theta.size, 2 elements + 1)``, at
        ``x = k L / (2 elements)`` (``curvature_x``; at a node, the element to its right);
        the bending stress is ``E c |curvature|``.
    axial_strain : numpy.ndarray
        Axial strain ``|r'| - 1`` at the rod's material midpoint.
    wall_time : float
        Seconds spent in Exudyn's solver (information only).
    newton : str
        The Newton variant the run used (``newton`` of :func:`simulate`).
    linear_solver : str
        The linear solver of its Newton steps (``linear_solver`` of :func:`simulate`).
    """

    S: float
    Z: float
    r: float
    L: float
    omega: float
    M4: float
    elements: int
    dtheta_deg: float
    spectral_radius: float
    start: str
    axial_stiffness: float
    eta: float
    damp_axial: bool
    theta: np.ndarray
    midspan: np.ndarray
    chord: np.ndarray
    piston: np.ndarray
    pin_force_x: np.ndarray
    pin_force_y: np.ndarray
    curvature: np.ndarray
    axial_strain: np.ndarray
    wall_time: float
    newton: str = "full"
    linear_solver: str = "exudyn_dense"

    @property
    def curvature_x(self) -> np.ndarray:
        """Positions (in) of the ``curvature`` samples along the rod."""
        return np.arange(2 * self.elements + 1) * self.L / (2 * self.elements)

    def peaks(self) -> pd.DataFrame:
        """Main peaks of the midspan deflection (:func:`main_peaks`)."""
        return main_peaks(self.theta, self.midspan)

    def to_frame(self) -> pd.DataFrame:
        """One row per crank angle: ``theta_deg, midspan, chord, piston, pin_force_x,
        pin_force_y`` (``curvature`` and ``axial_strain`` are attributes)."""
        return pd.DataFrame({"theta_deg": np.degrees(self.theta), "midspan": self.midspan,
                             "chord": self.chord, "piston": self.piston,
                             "pin_force_x": self.pin_force_x, "pin_force_y": self.pin_force_y})


def _initial_stretch(s, r, L, M3, M4, omega, EA):
    """Axial strain and integrated stretch ``INT_0^s eps`` at theta = 0 (quasi-static).

    At theta = 0 the rigid-body axial force is ``N(x) = N0 - m3 (r w^2 x + (lam w)^2 x^2/2)``
    (``alpha = -r w^2 - x (lam w)^2``), a quadratic that the cubic ANCF elements represent
    exactly once integrated.
    """
    lam = r / L
    m3 = M3 / L
    w2 = omega**2
    N0 = float(_axial_force(0.0, 0.0, r, L, M3, M4, omega))
    N = N0 - m3 * (r * w2 * s + lam**2 * w2 * s**2 / 2)
    u = (N0 * s - m3 * (r * w2 * s**2 / 2 + lam**2 * w2 * s**3 / 6)) / EA
    return N / EA, u


def _name(name, value, options):
    """One of ``options``, and a plain string (an array holding the name is refused too)."""
    if not isinstance(value, str):
        raise ValueError(f"{name} must be one of {sorted(options)!r}, got {value!r}")
    return choice(name, value, options)


def default_step_deg(S, Z):
    """Default time step of :func:`simulate` in crank degrees.

    ``min(0.25, 1.5/Omega_max)`` with ``Omega_max = sqrt(pi^4 S + pi^2 Z)``, the largest first
    bending frequency per crank radian of (37'): at least ~240 steps in its shortest period,
    which converges the main peaks to 4 digits (0.25 deg at Table 1's case; smaller at low
    speed, where the rod vibrates many times per revolution).
    """
    S = float(positive("S", scalar("S", S)))
    Z = float(positive("Z", scalar("Z", Z)))
    return float(min(0.25, 1.5 / np.sqrt(_modal_stiffness(1, S, Z, 0.0))))


def simulate(S, Z, r, L, elements=8, revolutions=2, dtheta_deg=None, spectral_radius=0.9,
             start="linear", axial_stiffness_factor=1.0, eta=0.0, damp_axial=True,
             rod: NeubauerRod = THESIS_ROD, newton="full", linear_solver=None):
    """Run the full flexible slider-crank in Exudyn (ANCF rod, driven crank, sliding piston).

    The crank is a rigid body whose angular velocity is held at ``omega`` by a velocity-level
    constraint (so that no user function is needed and ``theta = omega t`` holds to round-off);
    the rod's first node is pinned to the crank at radius ``r``, its last node carries the
    piston mass and is held on the slide line ``Y = 0``.  Slopes are free at both ends
    (moment-free pins).

    Start states at ``theta = 0`` (head-end dead centre):

    * ``"linear"`` -- the linear theory's ``w = wdot = 0``: the rod straight, every point moving
      with the rigid-body velocity, and axially strained by the quasi-static axial force of the
      rigid-body motion (``N/EA``, :func:`~slidercrank.rod.axial.rigid_axial_force`), so that the axial force starts
      where the rigid-body motion has it.  The piston starts at ``r + L + stretch``.
    * ``"unstrained"`` -- the same velocities but the rod at its rest length: the axial force
      ``(M3 + M4) r omega^2``-sized of the rigid-body motion is then applied suddenly, and rings
      in the rod-piston axial mode (~10 omega at the thesis's cases), which modulates the
      bending stiffness parametrically.

    Parameters
    ----------
    S : float
        Speed parameter (39), > 0.
    Z : float
        Mechanism parameter (40), >= r/L.
    r, L : float
        Crank and rod length (in), ``0 < r < L`` (the thesis: 2, 12).
    elements : int, optional
        Number of ANCF cable elements, >= 2 (8 converges the peaks to ~1e-5 in).
    revolutions : float, optional
        Crank revolutions, > 0.
    dtheta_deg : float, optional
        Time step in crank degrees, in (0, 5]; default :func:`default_step_deg` (0.25 at the
        Table 1 case, which converges its peaks to ~2e-5 in).
    spectral_radius : float, optional
        Generalized-alpha ``rho_inf`` in [0, 1): 1 would be undamped; lower values damp the
        high (axial) frequencies more.
    start : {"linear", "unstrained"}, optional
        Initial state (see above).
    axial_stiffness_factor : float, optional
        Multiplies ``E A`` (> 0): large values approach an inextensible rod (up to ~100; the
        Newton iteration fails beyond ~1000 at the thesis's data).
    eta : float, optional
        Damping ratio of the first bending mode of the unloaded pinned-pinned rod, in [0, 1):
        element damping ``beta E I`` on the curvature rate with ``beta`` from
        :func:`slidercrank.rod.multibody_damping.rayleigh_beta` (stiffness-proportional).
    damp_axial : bool, optional
        Also damp the axial strain rate with ``beta E A`` (Rayleigh damping of the whole
        stiffness; default) -- False leaves the axial vibration undamped.
    rod : NeubauerRod, optional
        E, I, area and M3 of the rod (default: the thesis's, p. 59).
    newton : {"full", "per_step", "reuse"}, optional
        ``"full"`` (default): full Newton with Exudyn's dense solver.  ``"per_step"``: the
        Jacobian once per step and sparse LU, to the same tolerances at a lower cost
        (``benchmarks/bench_multibody_newton.py``);
        it agrees with ``"full"`` to ~1e-8 relative, so use it where round-off is not
        amplified (damped runs, runs of a few revolutions), not for an undamped long run of a
        parametrically unstable case, whose late revolutions depend on every last digit.
        ``"reuse"``: the Jacobian kept from step to step (recomputed when the Newton iteration
        contracts slowly), the cheapest variant, within 1e-8 to 1e-6 relative of ``"full"``; the
        same caveat.
    linear_solver : {"exudyn_dense", "eigen_dense", "eigen_sparse"}, optional
        Factorisation of the Newton steps; default that of the variant (``"full"``: Exudyn's
        dense LU, ``"per_step"``: Eigen's sparse LU, ``"reuse"``: Eigen's dense LU).
        ``"eigen_dense"`` with full Newton reproduces the default run to round-off (~1e-13
        relative) at 50-75 % of its CPU; a run that amplifies round-off (see ``newton``)
        still depends on the choice.

    Returns
    -------
    MultibodyResult

    Raises
    ------
    ValueError
        For invalid input (message names the parameter, its value and the admissible range).
    RuntimeError
        If Exudyn's solver does not converge.
    """
    S, Z, r, L, _ = _check_case(S, Z, r, L)
    N_el = integer_at_least("elements", elements, 2)
    revolutions = float(positive("revolutions", scalar("revolutions", revolutions)))
    if dtheta_deg is None:
        dtheta_deg = default_step_deg(S, Z)
    dtheta_deg = float(in_range("dtheta_deg", scalar("dtheta_deg", dtheta_deg), lo=0.0, hi=5.0, lo_open=True))
    rho = float(in_range("spectral_radius", scalar("spectral_radius", spectral_radius), lo=0.0, hi=1.0, hi_open=True))
    start = choice("start", start, STARTS)
    fac = float(positive("axial_stiffness_factor", scalar("axial_stiffness_factor", axial_stiffness_factor)))
    eta = float(in_range("eta", scalar("eta", eta), lo=0.0, hi=1.0, hi_open=True))
    if not isinstance(damp_axial, (bool, np.bool_)):
        raise ValueError(f"damp_axial must be True or False, got {damp_axial!r}")
    damp_axial = bool(damp_axial)
    newton = _name("newton", newton, NEWTON)
    linear_solver = (DEFAULT_LINEAR_SOLVER[newton] if linear_solver is None
                     else _name("linear_solver", linear_solver, LINEAR_SOLVERS))
    omega, M4 = physical_data(S, Z, r, L, rod)

    import exudyn as exu                     # imported here: heavy, and only this needs it
    from exudyn import itemInterface as ii

    EI = rod.E * rod.I
    EA = rod.E * rod.area * fac
    M3 = rod.M3
    m3 = M3 / L
    le = L / N_el
    beta = rayleigh_beta(eta, L, rod)
    s = np.arange(N_el + 1) * le
    if start == "linear":
        eps, u = _initial_stretch(s, r, L, M3, M4, omega, EA)
    else:
        eps, u = np.zeros_like(s), np.zeros_like(s)
    chord0 = L + u[-1]
    psidot = -r * omega / chord0             # rotation rate of the chord at theta = 0
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    nodes = []
    for i in range(N_el + 1):
        X = r + s[i] + u[i]
        # rigid-body velocity of the chord turning about A (v_B = 0 at dead centre)
        vy = r * omega * (1.0 - (X - r) / chord0)
        nodes.append(mbs.AddNode(ii.NodePoint2DSlope1(
            referenceCoordinates=[r + s[i], 0.0, 1.0, 0.0],
            initialCoordinates=[u[i], 0.0, eps[i], 0.0],
            initialVelocities=[0.0, vy, 0.0, psidot * (1.0 + eps[i])])))
    cables = [mbs.AddObject(ii.ObjectANCFCable2D(
        nodeNumbers=[nodes[i], nodes[i + 1]], length=le, massPerLength=m3,
        bendingStiffness=EI, axialStiffness=EA, bendingDamping=beta * EI,
        axialDamping=beta * EA if damp_axial else 0.0))
        for i in range(N_el)]
    if M4 > 0:
        mbs.AddObject(ii.ObjectMassPoint2D(mass=M4, nodeNumber=nodes[-1]))
    ground = mbs.AddNode(ii.NodePointGround())
    mg = mbs.AddMarker(ii.MarkerNodeCoordinate(nodeNumber=ground, coordinate=0))
    # piston on the slide line Y = 0
    mBy = mbs.AddMarker(ii.MarkerNodeCoordinate(nodeNumber=nodes[-1], coordinate=1))
    mbs.AddObject(ii.ObjectConnectorCoordinate(markerNumbers=[mg, mBy]))
    # crank: rigid body, centre fixed, angular velocity held at omega
    ncrank = mbs.AddNode(ii.NodeRigidBody2D(referenceCoordinates=[0.0, 0.0, 0.0],
                                            initialVelocities=[0.0, 0.0, omega]))
    crank = mbs.AddObject(ii.ObjectRigidBody2D(nodeNumber=ncrank, mass=M3, inertia=M3 * r**2))
    for k in range(2):
        mk = mbs.AddMarker(ii.MarkerNodeCoordinate(nodeNumber=ncrank, coordinate=k))
        mbs.AddObject(ii.ObjectConnectorCoordinate(markerNumbers=[mg, mk]))
    mk = mbs.AddMarker(ii.MarkerNodeCoordinate(nodeNumber=ncrank, coordinate=2))
    mbs.AddObject(ii.ObjectConnectorCoordinate(markerNumbers=[mg, mk], offset=omega,
                                               velocityLevel=True))
    mA = mbs.AddMarker(ii.MarkerBodyPosition(bodyNumber=crank, localPosition=[r, 0.0, 0.0]))
    mA2 = mbs.AddMarker(ii.MarkerNodePosition(nodeNumber=nodes[0]))
    joint = mbs.AddObject(ii.ObjectJointRevolute2D(markerNumbers=[mA, mA2]))
    # sensors: both ends, the material midpoint, the pin force
    kmid = min(int(N_el // 2), N_el - 1)
    pos = exu.OutputVariableType.Position
    sA = mbs.AddSensor(ii.SensorNode(nodeNumber=nodes[0], outputVariableType=pos,
                                     storeInternal=True, writeToFile=False))
    sB = mbs.AddSensor(ii.SensorNode(nodeNumber=nodes[-1], outputVariableType=pos,
                                     storeInternal=True, writeToFile=False))
    sM = mbs.AddSensor(ii.SensorBody(bodyNumber=cables[kmid], localPosition=[L / 2 - kmid * le, 0, 0],
                                     outputVariableType=pos, storeInternal=True, writeToFile=False))
    sF = mbs.AddSensor(ii.SensorObject(objectNumber=joint, outputVariableType=exu.OutputVariableType.Force,
                                       storeInternal=True, writeToFile=False))
    # curvature at x = k L / (2 N_el), k = 0 .. 2 N_el (element starts and midpoints, and B)
    curv_at = [(c, xl) for c in cables for xl in (0.0, 0.5 * le)] + [(cables[-1], le)]
    sK = [mbs.AddSensor(ii.SensorBody(bodyNumber=c, localPosition=[xl, 0, 0],
                                      outputVariableType=exu.OutputVariableType.CurvatureLocal,
                                      storeInternal=True, writeToFile=False)) for c, xl in curv_at]
    sE = mbs.AddSensor(ii.SensorBody(bodyNumber=cables[kmid], localPosition=[L / 2 - kmid * le, 0, 0],
                                     outputVariableType=exu.OutputVariableType.StrainLocal,
                                     storeInternal=True, writeToFile=False))
    mbs.Assemble()

    nsteps = int(round(revolutions * 360.0 / dtheta_deg))
    dtheta_deg = revolutions * 360.0 / nsteps            # the step actually used
    t_end = revolutions * 2 * PI / omega
    ss = _settings(exu, nsteps, t_end, rho, newton, linear_solver)
    t0 = time.perf_counter()
    try:
        ok = mbs.SolveDynamic(ss, solverType=exu.DynamicSolverType.GeneralizedAlpha)
    except Exception as err:                       # exudyn raises its own SolverError
        raise RuntimeError(f"Exudyn's solver failed for S = {S}, Z = {Z}, elements = {N_el}, "
                           f"dtheta_deg = {dtheta_deg}: {err}") from None
    wall = time.perf_counter() - t0
    if ok is False:
        raise RuntimeError(f"Exudyn's solver did not converge for S = {S}, Z = {Z}")
    dA, dB, dM, dF = (np.asarray(mbs.GetSensorStoredData(k)) for k in (sA, sB, sM, sF))
    A, B, P = dA[:, 1:3], dB[:, 1:3], dM[:, 1:3]
    chord = np.linalg.norm(B - A, axis=1)
    ex = (B - A) / chord[:, None]
    ey = np.column_stack([-ex[:, 1], ex[:, 0]])
    midspan = np.einsum("ij,ij->i", P - A, ey)
    # joint force is the force on the second marker's body (the rod) with Exudyn's sign:
    # fix it once by the rigid-body check in the tests (force of crank on rod)
    Fr = -dF[:, 1:3]
    curv = np.column_stack([np.asarray(mbs.GetSensorStoredData(k))[:, 1] for k in sK])
    strain = np.asarray(mbs.GetSensorStoredData(sE))[:, 1]
    return MultibodyResult(S=S, Z=Z, r=r, L=L, omega=omega, M4=M4, elements=N_el,
                           dtheta_deg=dtheta_deg, spectral_radius=rho, start=start,
                           axial_stiffness=EA, eta=eta, damp_axial=damp_axial,
                           theta=omega * dA[:, 0], midspan=midspan,
                           chord=chord, piston=B[:, 0],
                           pin_force_x=np.einsum("ij,ij->i", Fr, ex),
                           pin_force_y=np.einsum("ij,ij->i", Fr, ey), curvature=curv,
                           axial_strain=strain, wall_time=wall, newton=newton,
                           linear_solver=linear_solver)
