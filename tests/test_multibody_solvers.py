"""The linear solvers and Newton variants of the Exudyn runs against the old code path.

``linear_solver="eigen_dense"`` changes only the factorisation of each Newton step, so it must
give the default run (Exudyn's own dense LU) to round-off: 1e-11 relative here (pin forces and
strains 1e-9), on runs that do not amplify round-off (measured: ~1e-13, pin forces and strains
~2e-11).  ``newton="reuse"`` keeps the Jacobian over steps and
converges to the same Newton tolerances: 1e-6 relative (measured: ~5e-8).  The defaults of every
variant are the settings of before (Exudyn's dense solver for full Newton, Eigen's sparse LU for
``"per_step"``), so runs that do not ask for another solver are unchanged bit for bit.
"""
from __future__ import annotations

import numpy as np
import pytest

from slidercrank.rod import multibody as mb
from slidercrank.rod import multibody_damping as md
from slidercrank.rod import multibody_long as ml

R, L = 2.0, 12.0


#: Outputs whose round-off is larger than ``rel``: the pin forces (Lagrange multipliers, they
#: carry the Newton residual) and the strains (``|r'| - 1`` and the curvature lose digits to
#: cancellation).
_LOOSE = ("pin_force_x", "pin_force_y", "axial_strain", "curvature")


def _close(a, b, rel):
    """Every output of two runs within ``rel`` of its largest value (``_LOOSE`` ones within
    ``100 rel``)."""
    for name in ("midspan", "chord", "piston") + _LOOSE:
        x, y = getattr(a, name), getattr(b, name)
        assert x.shape == y.shape, name
        tol = rel * (100.0 if name in _LOOSE else 1.0)
        assert np.max(np.abs(x - y)) <= tol * np.max(np.abs(y)), name


def test_settings_solver_of_each_variant():
    import exudyn as exu
    T = exu.LinearSolverType
    assert md._settings(exu, 10, 0.1, 0.9).linearSolver.solverType == T.EXUdense
    assert md._settings(exu, 10, 0.1, 0.9, "per_step").linearSolver.solverType == T.EigenSparse
    reuse = md._settings(exu, 10, 0.1, 0.9, "reuse")
    assert reuse.linearSolver.solverType == T.EigenDense
    assert reuse.timeIntegration.newton.useModifiedNewton
    assert not reuse.timeIntegration.newton.modifiedNewtonJacUpdatePerStep
    full_eigen = md._settings(exu, 10, 0.1, 0.9, "full", "eigen_dense")
    assert full_eigen.linearSolver.solverType == T.EigenDense
    assert not full_eigen.timeIntegration.newton.useModifiedNewton
    assert md._settings(exu, 10, 0.1, 0.9, "per_step", "exudyn_dense").linearSolver.solverType == T.EXUdense


def test_default_solver_is_the_old_one_bit_for_bit():
    """No linear_solver and the variant's own solver named explicitly: the same arithmetic."""
    kw = dict(elements=4, revolutions=0.5)
    a = mb.simulate(0.2, 1.5, R, L, **kw)
    b = mb.simulate(0.2, 1.5, R, L, linear_solver="exudyn_dense", **kw)
    assert a.linear_solver == b.linear_solver == "exudyn_dense"
    np.testing.assert_array_equal(a.midspan, b.midspan)
    np.testing.assert_array_equal(a.curvature, b.curvature)
    c = mb.simulate(0.2, 1.5, R, L, newton="per_step", **kw)
    d = mb.simulate(0.2, 1.5, R, L, newton="per_step", linear_solver="eigen_sparse", **kw)
    assert c.linear_solver == "eigen_sparse"
    np.testing.assert_array_equal(c.midspan, d.midspan)


@pytest.mark.parametrize("kw", [
    # Table 1's default run (the chapter's reference for the linear models)
    dict(S=0.2, Z=1.5),
    # the convergence study's finest run
    dict(S=0.2, Z=1.5, elements=16, dtheta_deg=0.125, revolutions=0.5),
    # nearly inextensible rod, undamped, several revolutions
    dict(S=0.11, Z=1.0, axial_stiffness_factor=100.0, elements=8, dtheta_deg=0.5, revolutions=4),
    # unstrained start (the axial ringing)
    dict(S=0.2, Z=1.5, start="unstrained", revolutions=1),
])
def test_eigen_dense_is_exudyn_dense_to_round_off(kw):
    ref = mb.simulate(r=R, L=L, **kw)
    new = mb.simulate(r=R, L=L, linear_solver="eigen_dense", **kw)
    assert new.linear_solver == "eigen_dense" and new.newton == "full"
    _close(new, ref, 1e-11)
    np.testing.assert_allclose(new.peaks().value, ref.peaks().value, rtol=1e-11, atol=0)


def test_eigen_dense_per_step_is_sparse_per_step_to_round_off():
    """The damped runs of the chapter (per_step): Eigen's dense LU in place of its sparse LU."""
    kw = dict(eta=0.02, elements=4, dtheta_deg=1.0, revolutions=6, newton="per_step")
    ref = mb.simulate(0.11, 1.0, R, L, **kw)
    new = mb.simulate(0.11, 1.0, R, L, linear_solver="eigen_dense", **kw)
    _close(new, ref, 1e-11)


def test_full_steady_state_passes_the_solver_on():
    kw = dict(eta=0.05, elements=4, newton="per_step")
    ref = ml.full_steady_state(0.3, 1.5, R, L, **kw)
    new = ml.full_steady_state(0.3, 1.5, R, L, linear_solver="eigen_dense", **kw)
    assert new.result.linear_solver == "eigen_dense"
    assert new.revolutions == ref.revolutions
    assert abs(new.amplitude - ref.amplitude) <= 1e-11 * ref.amplitude
    assert abs(new.stress - ref.stress) <= 1e-11 * ref.stress


@pytest.mark.parametrize("kw", [
    dict(S=0.2, Z=1.5),
    dict(S=0.11, Z=1.0, eta=0.02, elements=4, dtheta_deg=1.0, revolutions=6),
    # nearly inextensible rod, undamped (the chapter's thirty-revolution run, shortened)
    dict(S=0.11, Z=1.0, axial_stiffness_factor=100.0, elements=8, dtheta_deg=0.5, revolutions=4),
])
def test_reuse_is_full_newton_to_the_tolerance(kw):
    ref = mb.simulate(r=R, L=L, **kw)
    new = mb.simulate(r=R, L=L, newton="reuse", **kw)
    assert new.newton == "reuse" and new.linear_solver == "eigen_dense"
    _close(new, ref, 1e-6)


@pytest.mark.parametrize("bad", ["dense", "", None.__class__.__name__, True, 1.0, ["eigen_dense"],
                                 np.array(["eigen_dense"])])
def test_linear_solver_bad_input(bad):
    with pytest.raises(ValueError, match="linear_solver must be one of"):
        mb.simulate(0.2, 1.5, R, L, revolutions=0.25, linear_solver=bad)


def test_settings_refuse_unknown_solver():
    import exudyn as exu
    with pytest.raises(ValueError, match="linear_solver must be one of"):
        md._settings(exu, 10, 0.1, 0.9, "full", "lapack")
    with pytest.raises(ValueError, match="newton must be one of"):
        md._settings(exu, 10, 0.1, 0.9, "quasi", "eigen_dense")


def test_full_steady_state_linear_solver_bad_input():
    with pytest.raises(ValueError, match="linear_solver must be one of"):
        ml.full_steady_state(0.3, 1.5, R, L, elements=4, linear_solver="fast")


# -- the shared runs of the chapter and its scorecard rows ------------------------------------
def test_scorecard_runs_are_the_default_runs_to_round_off():
    from slidercrank.cases import TABLE1, FIG11_UNSTABLE_S
    from slidercrank.reproduction.checks import multibody as checks
    t1, s011 = checks.runs()
    assert t1 is checks.table1_run() and s011 is checks.s011_run()      # computed once
    _close(t1, mb.simulate(TABLE1.S, TABLE1.Z, TABLE1.r, TABLE1.L), 1e-11)
    _close(s011, mb.simulate(FIG11_UNSTABLE_S, 1.0, TABLE1.r, TABLE1.L), 1e-11)


def test_accuracy_sweep_peaks_are_the_old_peaks():
    """thesis_analysis._full_peaks (Eigen's dense LU) against its old path (sparse LU) to
    round-off, and against full Newton to the Newton tolerance."""
    from slidercrank.reproduction import thesis_analysis as ta
    for S in (0.2, 0.13):
        old = ta.main_peak_values(mb.simulate(S, 1.0, R, L, newton="per_step"))
        full = ta.main_peak_values(mb.simulate(S, 1.0, R, L))
        np.testing.assert_allclose(ta._full_peaks(S), old, rtol=1e-11, atol=0)
        np.testing.assert_allclose(ta._full_peaks(S), full, rtol=1e-6, atol=0)


def test_scorecard_long_run_is_the_full_newton_run_to_the_tolerance():
    from slidercrank.reproduction.checks import multibody as checks
    new = checks.long_run()
    assert new.newton == checks.LONG_NEWTON
    old = mb.simulate(0.11, 1.0, R, L, eta=checks.LONG_ETA, elements=4, dtheta_deg=1.0,
                      revolutions=checks.LONG_REVOLUTIONS)
    _close(new, old, 1e-6)


def test_speed_limits_reuse_the_sweep_at_the_bracket_ends(monkeypatch):
    """Brent's method starts from the sweep's own speeds: their errors are the sweep's (no new
    full-model run at an S one bit away), and the limit is the old code path's."""
    from scipy.optimize import brentq
    from slidercrank.reproduction import thesis_analysis as ta
    calls = []

    def fake(S, equation):                 # smooth, crossing 5 % inside the sweep
        calls.append(S)
        return 5.0 * ((0.28 if equation == "22" else 0.145) / S) ** 4

    monkeypatch.setattr(ta, "_error_pct", fake)
    out = ta._limits.__wrapped__(5.0)
    sweep = np.array(ta.SWEEP_S)
    for S in calls:
        near = np.abs(sweep / S - 1) < 1e-9
        assert not near.any() or S in ta.SWEEP_S, S
    # the old path: the bracket ends through omega -> S
    omegas = [ta._omega_of_S(S) for S in ta.SWEEP_S]
    for eq in ("22", "exact_tension"):
        i = next(k for k, S in enumerate(ta.SWEEP_S) if fake(S, eq) > 5.0)
        old = brentq(lambda w: fake(ta._S_of_omega(w), eq) - 5.0, omegas[i - 1], omegas[i],
                     xtol=0.5, rtol=1e-6, maxiter=60)
        assert abs(out[eq][0] - old) <= 1e-9 * old, eq
