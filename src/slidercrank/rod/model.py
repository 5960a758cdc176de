"""The elastic connecting rod as one frozen, validated problem object.

Neubauer's linearised rod equation, divided by ``m3 omega^2`` and written with the crank angle
``theta = omega t`` as time (dots: d/dtheta, primes: d/dx)::

    S L^4 w'''' + 2 eta (damping) + w.. - (tau w')' = -beta/omega^2 ,   tau = N/(m3 omega^2)

depends on the dimensionless speed parameter ``S = E I/(M3 omega^2 L^3)`` (39), the mechanism
parameter ``Z = (1 + M4/M3) r/L`` (40), the crank and rod length ``r``, ``L`` (the response
comes out in their length unit), the damping ratio ``eta`` of (42) and, through the axial force
``N`` (:mod:`slidercrank.rod.axial`), the piston-to-rod mass ratio ``M4/M3 = Z L/r - 1``.
:class:`RodProblem` holds exactly these numbers, validated once; every solver of
``slidercrank.rod`` takes it (or builds it from its old scalar arguments).

Build it from the dimensionless set, ``RodProblem(S=0.2, Z=1.5, r=2.0, L=12.0)``, or from
physical data, ``RodProblem.from_rod(THESIS_ROD, omega)`` (psi, in^4, lbf s^2/in, in, rad/s).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import finite, nonnegative, not_boolean, positive
from ..cases import NeubauerCase, NeubauerRod
from ..mechanism.kinematics import check_crank

__all__ = ["RodProblem"]


def _own_arrays(obj, names, dtype=None, finite=(), boolean=()):
    """Replace the array fields ``names`` of a frozen result by read-only copies: a result owns
    its arrays (never a view of the caller's input, never changed afterwards).  Every field must
    be numeric and, unless listed in ``boolean``, not boolean (a float conversion would read
    ``True`` as 1.0); those in ``finite`` also free of NaN and inf, ``theta`` (if listed) 1-D."""
    for k in names:
        if k not in boolean:
            not_boolean(k, getattr(obj, k))
    for k in names:
        try:
            a = np.array(getattr(obj, k), dtype=dtype)
        except (TypeError, ValueError):
            raise ValueError(f"{k} must be a numeric array, got {getattr(obj, k)!r}") from None
        if a.dtype.kind not in "biuf":
            raise ValueError(f"{k} must be a numeric array, got dtype {a.dtype}")
        if k in finite and not np.all(np.isfinite(a)):
            raise ValueError(f"{k} must be finite (no NaN or inf)")
        if k == "theta" and a.ndim != 1:
            raise ValueError(f"theta must be a 1-D array of crank angles, got shape {a.shape}")
        a.setflags(write=False)
        object.__setattr__(obj, k, a)


def _own_case(obj):
    """Validate a result's ``S, Z, r, L`` as a :class:`RodProblem` does and store them as the
    floats it keeps."""
    p = RodProblem(S=obj.S, Z=obj.Z, r=obj.r, L=obj.L)
    for k in ("S", "Z", "r", "L"):
        object.__setattr__(obj, k, getattr(p, k))


def _S(E, I, M3, L, omega):
    """Unchecked speed parameter ``S = E I/(M3 omega^2 L^3)`` (39)."""
    return E * I / (M3 * omega**2 * L**3)


def _omega(E, I, M3, L, S):
    """Unchecked inverse of (39): the crank speed ``sqrt(E I/(M3 L^3 S))`` of a speed parameter."""
    return np.sqrt(E * I / (M3 * L**3 * S))


def _Z(M3, M4, r, L):
    """Unchecked mechanism parameter ``Z = (1 + M4/M3) r/L`` (40)."""
    return (1.0 + M4 / M3) * r / L


def _real_scalar(name: str, value) -> float:
    """A real, finite Python float; bools, complex numbers and arrays of size != 1 refused."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be a real number, got the bool {value!r}")
    if isinstance(value, (str, bytes)):
        raise ValueError(f"{name} must be a real number, got the string {value!r}")
    if np.iscomplexobj(value):
        raise ValueError(f"{name} must be a real number, got the complex value {value!r}")
    arr = finite(name, value)
    if arr.ndim != 0:
        raise ValueError(f"{name} must be a scalar, got an array of shape {arr.shape}")
    return float(arr)


@dataclass(frozen=True)
class RodProblem:
    """One case of the elastic rod: ``S, Z, r, L, eta`` (and the mass ratio they imply).

    Attributes
    ----------
    S : float
        Speed parameter ``E I/(M3 omega^2 L^3)`` (39), > 0.
    Z : float
        Mechanism parameter ``(1 + M4/M3) r/L`` (40), >= 0.
    r, L : float
        Crank and rod length (any length unit; the thesis: in), ``0 < r < L``.
    eta : float
        Damping ratio of (42), >= 0 (default 0: undamped).

    Raises
    ------
    ValueError
        For a non-real, non-finite or out-of-range field (the message names the field).

    Notes
    -----
    The piston mass enters only the exact axial-force models (:mod:`slidercrank.rod.axial`),
    through ``mass_ratio = M4/M3 = Z L/r - 1``; it must be >= 0 there, i.e. ``Z >= r/L``
    (checked by those models, not here, since (22) and (20) need only ``Z``).
    """

    S: float
    Z: float
    r: float
    L: float
    eta: float = 0.0

    def __post_init__(self):
        S = _real_scalar("S", self.S)
        positive("S", S)
        Z = _real_scalar("Z", self.Z)
        nonnegative("Z", Z)
        r, L = _real_scalar("r", self.r), _real_scalar("L", self.L)
        check_crank(r, L)
        eta = _real_scalar("eta", self.eta)
        nonnegative("eta", eta)
        for k, v in (("S", S), ("Z", Z), ("r", r), ("L", L), ("eta", eta)):
            object.__setattr__(self, k, v)

    # -- derived numbers -------------------------------------------------------------------
    @property
    def lam(self) -> float:
        """Crank-to-rod ratio ``r/L``."""
        return self.r / self.L

    @property
    def mass_ratio(self) -> float:
        """Piston-to-rod mass ratio ``M4/M3 = Z L/r - 1`` from (40); negative when ``Z < r/L``
        (no physical piston: see :meth:`require_piston`)."""
        return self.Z * self.L / self.r - 1.0

    def require_piston(self) -> float:
        """``M4/M3 >= 0`` (clipped at 0 within round-off), or a ValueError naming ``Z``."""
        mr = self.mass_ratio
        if mr < -1e-12:
            raise ValueError(f"Z must be >= r/L = {self.lam!r} (M4 >= 0) for the exact axial force, "
                             f"got {self.Z!r}")
        return max(mr, 0.0)

    @property
    def static_limit_exceeded(self) -> bool:
        """The thesis's static criterion (49) violated: ``Z >= pi^2 S``."""
        return bool(self.Z >= np.pi**2 * self.S)

    def with_(self, **changes) -> "RodProblem":
        """A copy with some fields changed (validated again)."""
        d = dict(S=self.S, Z=self.Z, r=self.r, L=self.L, eta=self.eta)
        d.update(changes)
        return RodProblem(**d)

    # -- constructors ----------------------------------------------------------------------
    @classmethod
    def from_rod(cls, rod: NeubauerRod, omega, eta=0.0) -> "RodProblem":
        """The problem of a physical rod at crank speed ``omega`` (rad/s).

        ``S = E I/(M3 omega^2 L^3)`` (39) and ``Z = (1 + M4/M3) r/L`` (40) from the rod's
        ``E`` (psi), ``I`` (in^4), ``M3``, ``M4`` (lbf s^2/in), ``r``, ``L`` (in).
        """
        if not isinstance(rod, NeubauerRod):
            raise ValueError(f"rod must be a NeubauerRod, got {type(rod).__name__}")
        omega = _real_scalar("omega", omega)
        positive("omega", omega)
        S = _S(rod.E, rod.I, rod.M3, rod.L, omega)
        Z = _Z(rod.M3, rod.M4, rod.r, rod.L)
        return cls(S=S, Z=Z, r=rod.r, L=rod.L, eta=eta)

    @classmethod
    def from_case(cls, case: NeubauerCase) -> "RodProblem":
        """The problem of a :class:`~slidercrank.cases.NeubauerCase` (same fields)."""
        if not isinstance(case, NeubauerCase):
            raise ValueError(f"case must be a NeubauerCase, got {type(case).__name__}")
        return cls(S=case.S, Z=case.Z, r=case.r, L=case.L, eta=case.eta)
