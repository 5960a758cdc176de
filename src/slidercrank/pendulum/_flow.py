"""Compiled flow of Ansari & Khan's eqs (4) with its variational equations (private kernel of
:mod:`slidercrank.pendulum.fullperiod`).

The right-hand side, its Jacobian ``df/dy`` and the sensitivities ``df/dw``, ``df/dF0`` are
derived once with sympy from :func:`slidercrank.pendulum.ritz.lagrange_equations` (the model's
own Lagrange equations, damping included), simplified by common-subexpression elimination,
printed as straight-line Python and compiled with numba.  Time is scaled, ``tau = w t``; the
state is ``y = (x, phi, x', phi')`` with ``' = d/dtau``; the force is ``F0 sin(tau)``.

Integrator: the 12-stage, 8th-order Dormand-Prince tableau (scipy's DOP853 coefficients) with a
fixed step, ``n`` steps per period (even, so that ``tau = pi`` is a grid point).  A fixed step
makes the flow a smooth function of ``(y0, w, F0)``: Newton and finite differences of the
monodromy see no step-size control noise.  :func:`steps_for` chooses ``n`` from the fastest
linear mode; tests check the flow against scipy's adaptive DOP853 at rtol 1e-12.

Cost.  The time goes into the stepping loop (12 stages a step, 28 components with the
sensitivities), so the stages are printed unrolled with the tableau's nonzero coefficients
(50 of the 66) as literals, the right-hand side takes the parameters as scalars and returns its
14 nonzero Jacobian/sensitivity entries as a tuple (rows 1 and 2 of the variational equations are
copies, ``x' = u``, ``phi' = v``), ``sin 2 phi`` and ``cos 2 phi`` come from ``sin phi, cos phi``,
and ``sin tau`` at a stage from the step's ``sin, cos`` by the addition theorem.  The flow equals
the straightforward loop (``core`` and ``A``, ``B`` applied row by row) to rounding; it is about
2.5 times faster with the sensitivities and 3 times faster for the state alone.
"""
from __future__ import annotations

import functools
import hashlib
import importlib.util
import inspect
import os
import sys
from pathlib import Path

import numba
import numpy as np
import sympy as sp
from scipy.integrate._ivp import dop853_coefficients as _dop

from .ritz import _t, lagrange_equations

__all__ = []

_A = np.ascontiguousarray(_dop.A[:12, :12])
_B = np.ascontiguousarray(_dop.B[:12])
_C = np.ascontiguousarray(_dop.C[:12])
NVAR = 4 + 24          # state + 4 x 6 sensitivities (4 initial values, w, F0)


def _symbolic():
    """First-order scaled eqs (4): ``(f, J, f_w, f_F0)`` in the symbols ``x, phi, u, v, tau``."""
    Ex, Ephi = lagrange_equations()
    xf, pf = sp.Function("x")(_t), sp.Function("phi")(_t)
    x, ph, u, v, tau, w, F0, a1, a2 = sp.symbols("x phi u v tau w F_0 a_1 a_2", real=True)
    rep = {xf.diff(_t, 2): w**2 * a1, pf.diff(_t, 2): w**2 * a2,
           xf.diff(_t): w * u, pf.diff(_t): w * v}
    # c_phi: an optional viscous damper at the piston pin (Rayleigh term c_phi phidot^2 / 2,
    # moment c_phi phidot); 0 for the paper's model
    e1 = Ex.subs(rep).subs({xf: x, pf: ph}) - F0 * sp.sin(tau)
    e2 = Ephi.subs(rep).subs({xf: x, pf: ph}) + sp.Symbol("d_pin") * w * v
    sol = sp.solve([e1, e2], [a1, a2], dict=True)[0]
    f = sp.Matrix([u, v, sp.simplify(sol[a1]), sp.simplify(sol[a2])])
    y = sp.Matrix([x, ph, u, v])
    return (x, ph, u, v, tau, w, F0), f, f.jacobian(y), f.diff(w), f.diff(F0)


def _function(name, exprs):
    S, Cc, ST = sp.symbols("s_phi c_phi s_tau")
    x, ph, u, v, tau = sp.symbols("x phi u v tau", real=True)
    exprs = [e.subs({sp.sin(ph): S, sp.cos(ph): Cc, sp.sin(tau): ST}) for e in exprs]
    repl, red = sp.cse(exprs, symbols=sp.numbered_symbols("c"))
    lines = [f"def {name}(x, phi, u, v, tau, w, F_0, p, out):",
             "    M_p, M_c, l, K, C, g, d_pin = p[0], p[1], p[2], p[3], p[4], p[5], p[6]",
             "    s_phi = math.sin(phi)", "    c_phi = math.cos(phi)", "    s_tau = math.sin(tau)"]
    lines += [f"    {s} = {sp.pycode(e)}" for s, e in repl]
    lines += [f"    out[{i}] = {sp.pycode(e)}" for i, e in enumerate(red)]
    return "\n".join(lines)


def _fast_function(name, exprs):
    """Straight-line source of ``name(x, phi, u, v, s_tau, w, F_0, M_p, ..., d_pin)`` returning
    the tuple ``exprs``: scalar arguments (no array loads), ``sin 2 phi = 2 sin phi cos phi``
    and ``cos 2 phi = cos^2 phi - sin^2 phi`` (two transcendental calls per evaluation), so
    that, inlined into the stage loop, the subexpressions of the parameters alone are
    loop-invariant."""
    S, Cc, ST = sp.symbols("s_phi c_phi s_tau")
    x, ph, u, v, tau = sp.symbols("x phi u v tau", real=True)
    rep2 = {sp.sin(2 * ph): 2 * sp.sin(ph) * sp.cos(ph),
            sp.cos(2 * ph): sp.cos(ph)**2 - sp.sin(ph)**2}
    exprs = [e.subs(rep2).subs({sp.sin(ph): S, sp.cos(ph): Cc, sp.sin(tau): ST}) for e in exprs]
    repl, red = sp.cse(exprs, symbols=sp.numbered_symbols("c"))
    lines = [f"def {name}(x, phi, u, v, s_tau, w, F_0, M_p, M_c, l, K, C, g, d_pin):",
             "    s_phi = math.sin(phi)", "    c_phi = math.cos(phi)"]
    lines += [f"    {s} = {sp.pycode(e)}" for s, e in repl]
    lines += ["    return (" + ", ".join(sp.pycode(e) for e in red) + ",)"]
    return "\n".join(lines)


def _stage_code(var):
    """Source of ``_step_var`` (state and sensitivities) or ``_step_state`` (state only): one
    fixed step of the 8th-order tableau, its 12 stages unrolled with the tableau's nonzero
    coefficients as literals (``K`` the stage derivatives, ``T`` the stage state, ``Y`` the
    state, updated in place; ``st, ct`` the sine and cosine of the step's start time, ``CS, SN``
    those of the stage offsets, so that ``sin tau`` at a stage is one multiply-add)."""
    m, call = (NVAR, "_dvar") if var else (4, "_dstate")
    lines = [f"def {'_step_var' if var else '_step_state'}(Y, K, T, h, st, ct, CS, SN, w, F0, "
             "M_p, M_c, l, Kk, Cd, g, d_pin):"]
    for s in range(12):
        terms = [f"{float(_A[s, r])!r} * K[{r}, q]" for r in range(s) if _A[s, r] != 0.0]
        src = "Y"
        if terms:
            lines += [f"    for q in range({m}):",
                      f"        T[q] = Y[q] + h * ({' + '.join(terms)})"]
            src = "T"
        lines.append(f"    {call}({src}, st * CS[{s}] + ct * SN[{s}], w, F0, M_p, M_c, l, Kk, Cd, "
                     f"g, d_pin, K[{s}])")
    terms = [f"{float(_B[s])!r} * K[{s}, q]" for s in range(12) if _B[s] != 0.0]
    lines += [f"    for q in range({m}):", f"        Y[q] += h * ({' + '.join(terms)})"]
    return "\n".join(lines)


@functools.lru_cache(maxsize=None)
def _source():
    """Straight-line Python source of ``core`` (f, J, f_w, f_F0 into ``out[0:28]``),
    ``core_f`` (f only) and of their fast scalar forms ``_rvar`` (the 14 nonzero entries of
    rows 3 and 4 of f, J, f_w, f_F0; rows 1 and 2 are ``x' = u``, ``phi' = v``) and ``_rstate``
    (f rows 3 and 4)."""
    _, f, J, fw, fF = _symbolic()
    rows = [f[2], f[3]] + list(J[2, :]) + list(J[3, :]) + [fw[2], fw[3], fF[2], fF[3]]
    return (_function("core", list(f) + list(J) + list(fw) + list(fF))
            + "\n\n\n@numba.njit(cache=True)\n" + _function("core_f", list(f))
            + "\n\n\n@numba.njit(cache=True)\n" + _fast_function("_rvar", rows)
            + "\n\n\n@numba.njit(cache=True)\n" + _fast_function("_rstate", [f[2], f[3]])
            + "\n\n\n@numba.njit(cache=True)\n" + _stage_code(True)
            + "\n\n\n@numba.njit(cache=True)\n" + _stage_code(False) + "\n")


_KERNELS = r"""

@numba.njit(cache=True)
def _dvar(T, s_tau, w, F0, M_p, M_c, l, Kk, Cd, g, d_pin, out):
    (f2, f3, j20, j21, j22, j23, j30, j31, j32, j33, fw2, fw3, fF2, fF3) = _rvar(
        T[0], T[1], T[2], T[3], s_tau, w, F0, M_p, M_c, l, Kk, Cd, g, d_pin)
    out[0] = T[2]
    out[1] = T[3]
    out[2] = f2
    out[3] = f3
    for j in range(6):
        out[4 + j] = T[16 + j]
        out[10 + j] = T[22 + j]
        out[16 + j] = j20 * T[4 + j] + j21 * T[10 + j] + j22 * T[16 + j] + j23 * T[22 + j]
        out[22 + j] = j30 * T[4 + j] + j31 * T[10 + j] + j32 * T[16 + j] + j33 * T[22 + j]
    out[20] += fw2
    out[21] += fF2
    out[26] += fw3
    out[27] += fF3


@numba.njit(cache=True)
def _dstate(T, s_tau, w, F0, M_p, M_c, l, Kk, Cd, g, d_pin, out):
    f2, f3 = _rstate(T[0], T[1], T[2], T[3], s_tau, w, F0, M_p, M_c, l, Kk, Cd, g, d_pin)
    out[0] = T[2]
    out[1] = T[3]
    out[2] = f2
    out[3] = f3


@numba.njit(cache=True)
def _nodes(h):
    CS = np.empty(12)
    SN = np.empty(12)
    for s in range(12):
        CS[s] = math.cos(Cn[s] * h)
        SN[s] = math.sin(Cn[s] * h)
    return CS, SN


@numba.njit(cache=True)
def flow(y0, w, F0, p, n, m, traj):
    M_p, M_c, l, Kk, Cd, g, d_pin = p[0], p[1], p[2], p[3], p[4], p[5], p[6]
    Y = np.zeros(NVAR)
    Y[:4] = y0
    for i in range(4):
        Y[4 + 6 * i + i] = 1.0
    K = np.zeros((12, NVAR))
    T = np.zeros(NVAR)
    h = 2.0 * np.pi / n
    CS, SN = _nodes(h)
    traj[0] = Y
    for k in range(m):
        _step_var(Y, K, T, h, math.sin(k * h), math.cos(k * h), CS, SN, w, F0, M_p, M_c, l,
                  Kk, Cd, g, d_pin)
        traj[k + 1] = Y


@numba.njit(cache=True)
def states(Y0, w, F0, p, n, periods, out):
    M_p, M_c, l, Kk, Cd, g, d_pin = p[0], p[1], p[2], p[3], p[4], p[5], p[6]
    K = np.zeros((12, 4))
    T = np.zeros(4)
    h = 2.0 * np.pi / n
    CS, SN = _nodes(h)
    for i in range(Y0.shape[0]):
        Y = Y0[i].copy()
        out[i, 0] = Y
        for per in range(periods):
            for k in range(n):
                _step_state(Y, K, T, h, math.sin(k * h), math.cos(k * h), CS, SN, w, F0, M_p,
                            M_c, l, Kk, Cd, g, d_pin)
            out[i, per + 1] = Y


@numba.njit(cache=True)
def states_rk4(Y0, w, F0, p, n, periods, out):
    buf = np.zeros(28)
    h = 2.0 * np.pi / n
    k1 = np.zeros(4)
    k2 = np.zeros(4)
    k3 = np.zeros(4)
    k4 = np.zeros(4)
    tmp = np.zeros(4)
    for i in range(Y0.shape[0]):
        Y = Y0[i].copy()
        out[i, 0] = Y
        for per in range(periods):
            for k in range(n):
                t = k * h
                core_f(Y[0], Y[1], Y[2], Y[3], t, w, F0, p, buf)
                for q in range(4):
                    k1[q] = buf[q]
                    tmp[q] = Y[q] + 0.5 * h * k1[q]
                core_f(tmp[0], tmp[1], tmp[2], tmp[3], t + 0.5 * h, w, F0, p, buf)
                for q in range(4):
                    k2[q] = buf[q]
                    tmp[q] = Y[q] + 0.5 * h * k2[q]
                core_f(tmp[0], tmp[1], tmp[2], tmp[3], t + 0.5 * h, w, F0, p, buf)
                for q in range(4):
                    k3[q] = buf[q]
                    tmp[q] = Y[q] + h * k3[q]
                core_f(tmp[0], tmp[1], tmp[2], tmp[3], t + h, w, F0, p, buf)
                for q in range(4):
                    Y[q] += h * (k1[q] + 2 * k2[q] + 2 * k3[q] + buf[q]) / 6.0
            out[i, per + 1] = Y


@numba.njit(cache=True)
def sweep(y0, ws, F0, p, n, periods, record, out_state, out_amp):
    M_p, M_c, l, Kk, Cd, g, d_pin = p[0], p[1], p[2], p[3], p[4], p[5], p[6]
    K = np.zeros((12, 4))
    T = np.zeros(4)
    h = 2.0 * np.pi / n
    CS, SN = _nodes(h)
    Y = y0.copy()
    for j in range(ws.shape[0]):
        w = ws[j]
        amp_p = 0.0
        amp_x = 0.0
        for per in range(periods):
            for k in range(n):
                _step_state(Y, K, T, h, math.sin(k * h), math.cos(k * h), CS, SN, w, F0,
                            M_p, M_c, l, Kk, Cd, g, d_pin)
                if per >= periods - record:
                    if abs(Y[1]) > amp_p:
                        amp_p = abs(Y[1])
                    if abs(Y[0]) > amp_x:
                        amp_x = abs(Y[0])
        out_amp[j, 0] = amp_p
        out_amp[j, 1] = amp_x
        out_state[j] = Y
"""


def _cache_dir() -> Path:
    root = os.environ.get("SLIDERCRANK_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "slidercrank")
    path = Path(root)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError:                      # no writable home: a per-user temporary folder
        import tempfile
        path = Path(tempfile.gettempdir()) / f"slidercrank-{os.getuid()}"
        path.mkdir(parents=True, exist_ok=True)
    return path


def _module_source():
    header = ("import math\nimport numba\nimport numpy as np\n"
              f"NVAR = {NVAR}\n"
              f"A = np.array({_A.tolist()!r})\nB = np.array({_B.tolist()!r})\n"
              f"Cn = np.array({_C.tolist()!r})\n\n\n@numba.njit(cache=True)\n")
    return header + _source() + "\n" + _KERNELS


@functools.lru_cache(maxsize=None)
def kernels():
    """The compiled kernels.

    The generated source (``core`` from sympy plus the fixed-step integrators) is written to a
    file named by its hash in the cache folder (``$SLIDERCRANK_CACHE``, default
    ``~/.cache/slidercrank``) so that numba can cache the machine code: about 10 s to compile
    once per machine, well under a second to load afterwards.

    Returns
    -------
    module
        ``flow(y0, w, F0, p, n, traj)``: state and sensitivities at every step (``traj`` of
        shape ``(n + 1, 28)``); ``states(Y0, w, F0, p, n, periods, out)``: many initial
        states, states only, at the end of each period; ``sweep(y0, ws, F0, p, n, periods,
        record, out_state, out_amp)``: a stepped frequency sweep.
    """
    # the sympy derivation takes seconds: the file is named by a hash of its inputs (the
    # Lagrange equations, the generator and the kernels), so it is derived once per machine
    key = "".join((sp.srepr(lagrange_equations()), inspect.getsource(_symbolic),
                   inspect.getsource(_source), inspect.getsource(_fast_function),
                   inspect.getsource(_stage_code), _KERNELS, repr((_A.tolist(), _B.tolist()))))
    digest = hashlib.sha1(key.encode()).hexdigest()[:16]
    path = _cache_dir() / f"ansari_khan_flow_{digest}.py"
    if not path.exists():
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(_module_source())
        os.replace(tmp, path)
    name = path.stem
    if name not in sys.modules:   # numba's cache needs the module importable by its name
        spec = importlib.util.spec_from_file_location(name, path)
        mod = importlib.util.module_from_spec(spec)
        sys.modules[name] = mod
        spec.loader.exec_module(mod)
    return sys.modules[name]


def params(model):
    """``(Mp, Mc, l, K, C, g, c_phi)`` of a model as a float array (``c_phi``, the pin damper
    of :class:`slidercrank.pendulum.damped.PinDampedModel`, is 0 for a plain model)."""
    return np.array([model.Mp, model.Mc, model.l, model.K, model.C, model.g,
                     getattr(model, "c_phi", 0.0)], dtype=float)


def linear_matrices(model):
    """Mass, stiffness and damping matrices of the linearised eqs (4) in ``(x, phi)``."""
    M = np.array([[model.Mp + model.Mc, model.Mc * model.l], [model.Mc * model.l, model.Mc * model.l**2]])
    Kl = np.diag([model.K, model.Mc * model.g * model.l])
    Cl = np.diag([2 * model.C, getattr(model, "c_phi", 0.0)])
    return M, Kl, Cl


_FASTEST = {}


def _fastest(model):
    """Largest ``|Im lambda|`` and ``|lambda|`` of the linearised (damped) eqs (4), rad/s
    (computed once per parameter set: :func:`steps_for` asks for it at every shooting step)."""
    key = tuple(params(model).tolist())
    if key not in _FASTEST:
        M, Kl, Cl = linear_matrices(model)
        Mi = np.linalg.inv(M)
        A = np.block([[np.zeros((2, 2)), np.eye(2)], [-Mi @ Kl, -Mi @ Cl]])
        lam = np.linalg.eigvals(A)
        if len(_FASTEST) > 1024:
            _FASTEST.clear()
        _FASTEST[key] = (float(np.max(np.abs(lam.imag))), float(np.max(np.abs(lam))))
    return _FASTEST[key]


def steps_for(model, w, per_fast=24, minimum=64):
    """Even number of fixed steps per forcing period ``2 pi / w``: ``per_fast`` steps per
    period of the fastest linear oscillation, at least ``minimum``, and ``h |lambda| <= 4``
    for the fastest (with a stiff damper, real) linear eigenvalue, inside the stability region
    of the 8th-order tableau."""
    osc, fast = _fastest(model)
    n = max(int(minimum), int(np.ceil(per_fast * max(osc / w, 1.0))),
            int(np.ceil(2 * np.pi * fast / (4.0 * w))))
    return n + (n % 2)


def flow(model, y0, w, F0, n, m=None):
    """``m`` steps (default ``n``: one period) of size ``2 pi / n`` from ``y0``: ``traj`` of
    shape ``(m + 1, 28)`` (state, then the 4 x 6 sensitivity matrix ``d y / d(y0, w, F0)`` row
    by row)."""
    m = n if m is None else m
    traj = np.empty((m + 1, NVAR))
    kernels().flow(np.asarray(y0, dtype=float), float(w), float(F0), params(model), int(n),
                   int(m), traj)
    return traj
