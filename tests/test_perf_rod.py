"""The Newton variants of the rod's multibody runs: the Jacobian once per step with sparse LU must
give the responses of full Newton with the dense solver (the same tolerances)."""
import numpy as np
import pytest

from slidercrank.rod import multibody as mb
from slidercrank.rod import multibody_damping as md


def test_settings_of_the_two_variants():
    import exudyn as exu
    full = md._settings(exu, 100, 0.1, 0.9)
    assert not full.timeIntegration.newton.useModifiedNewton
    assert full.linearSolver.solverType == exu.LinearSolverType.EXUdense
    fast = md._settings(exu, 100, 0.1, 0.9, "per_step")
    assert fast.timeIntegration.newton.useModifiedNewton
    assert fast.timeIntegration.newton.modifiedNewtonJacUpdatePerStep
    assert fast.linearSolver.solverType == exu.LinearSolverType.EigenSparse
    assert fast.timeIntegration.numberOfSteps == 100
    assert fast.timeIntegration.newton.relativeTolerance == full.timeIntegration.newton.relativeTolerance


@pytest.mark.parametrize("kw", [
    # parametrically unstable case (growth amplifies every difference), undamped
    dict(S=0.11, Z=1.0, elements=8, dtheta_deg=0.5, revolutions=4),
    # damped, coarse
    dict(S=0.11, Z=1.0, eta=0.02, elements=4, dtheta_deg=1.0, revolutions=6),
    # nearly inextensible rod (the stiffest Newton problem of the book)
    dict(S=0.11, Z=1.0, axial_stiffness_factor=100.0, elements=8, dtheta_deg=0.5, revolutions=2),
    # Table 1's neighbourhood, default step
    dict(S=0.2, Z=1.0),
])
def test_same_response_as_full_newton_dense(kw):
    fast = mb.simulate(r=2.0, L=12.0, newton="per_step", **kw)
    ref = mb.simulate(r=2.0, L=12.0, **kw)
    assert fast.theta.shape == ref.theta.shape
    scale = np.max(np.abs(ref.midspan))
    assert np.max(np.abs(fast.midspan - ref.midspan)) <= 1e-7 * scale
    kscale = np.max(np.abs(ref.curvature))
    assert np.max(np.abs(fast.curvature - ref.curvature)) <= 1e-7 * kscale
    assert np.max(np.abs(fast.pin_force_y - ref.pin_force_y)) <= 1e-6 * np.max(np.abs(ref.pin_force_y))
    p_fast, p_ref = mb.main_peaks(fast.theta, fast.midspan), mb.main_peaks(ref.theta, ref.midspan)
    np.testing.assert_allclose(p_fast.value, p_ref.value, rtol=1e-7, atol=0)


def test_per_step_is_recorded_and_full_is_the_default():
    fast = mb.simulate(0.2, 1.0, 2.0, 12.0, revolutions=0.25, newton="per_step")
    slow = mb.simulate(0.2, 1.0, 2.0, 12.0, revolutions=0.25)
    assert fast.newton == "per_step" and slow.newton == "full"


@pytest.mark.parametrize("bad", ["modified", "", None, True, 1.0, ["full"]])
def test_newton_bad_input(bad):
    with pytest.raises(ValueError, match="newton must be one of"):
        mb.simulate(0.2, 1.0, 2.0, 12.0, revolutions=0.25, newton=bad)


def test_full_steady_state_newton_bad_input():
    from slidercrank.rod import multibody_long as ml
    with pytest.raises(ValueError, match="newton must be one of"):
        ml.full_steady_state(0.2, 1.0, 2.0, 12.0, elements=4, newton="fast")


def test_settings_refuse_unknown_newton():
    import exudyn as exu
    with pytest.raises(ValueError, match="newton must be one of"):
        md._settings(exu, 10, 0.1, 0.9, "quasi")


def test_shared_A_values_give_the_same_numbers_and_stay_bounded():
    from slidercrank.rod import zone_core as zc
    from slidercrank.rod import zones as zn
    S = np.linspace(0.09, 0.14, 11)
    zc._A_VALUES.clear()
    cold = zn.spectral_radius(S, 1.0, axial_force="exact", eta=0.01)
    assert len(zc._A_VALUES) == 1
    warm = zn.spectral_radius(S, 1.0, axial_force="exact", eta=0.01)
    np.testing.assert_array_equal(cold, warm)
    # a fresh system evaluating A itself, without the shared values
    sysm = zc._sys(1.0, 2.0, 12.0, "exact", 1)
    sysm._cache = {}
    M = sysm.monodromy(S, 0.01)
    np.testing.assert_array_equal(np.max(np.abs(np.linalg.eigvals(M)), axis=-1), warm)
    for Z in np.linspace(0.5, 2.0, zc._A_CASES + 5):
        zc._sys(float(Z), 2.0, 12.0, "thesis", 1).a(0.3)
    assert len(zc._A_VALUES) == zc._A_CASES


def _rk4_loop(A, F, h, nsteps, sub, m):
    """The plain RK4 recursion of q'' = F - A q (grid points and midpoints of A, F)."""
    q, v = np.zeros(m), np.zeros(m)
    out = [q]
    for k in range(nsteps):
        a0, a1, a2 = A[2 * k], A[2 * k + 1], A[2 * k + 2]
        f0, f1, f2 = F[2 * k], F[2 * k + 1], F[2 * k + 2]
        k1q, k1v = v, f0 - a0 @ q
        k2q, k2v = v + 0.5 * h * k1v, f1 - a1 @ (q + 0.5 * h * k1q)
        k3q, k3v = v + 0.5 * h * k2v, f1 - a1 @ (q + 0.5 * h * k2q)
        k4q, k4v = v + h * k3v, f2 - a2 @ (q + h * k3q)
        q = q + h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q)
        v = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        if (k + 1) % sub == 0:
            out.append(q)
    return np.array(out)


@pytest.mark.parametrize("kw", [
    dict(S=0.11, Z=1.0, axial_force="exact", modes=3, revolutions=3),     # more than one chunk
    dict(S=0.082, Z=1.0, axial_force="exact", modes=1, revolutions=4),    # unstable: growth
    dict(S=0.2, Z=1.5, axial_force="thesis", modes=2, revolutions=1, dtheta_deg=1.0),  # substeps
])
def test_linear_response_is_the_plain_rk4_recursion(kw):
    from slidercrank.rod import linear
    res = linear.linear_response(r=2.0, L=12.0, **kw)
    h = res.dtheta_deg * np.pi / 180 / res.substeps
    nsteps = (res.theta.size - 1) * res.substeps
    half = np.arange(2 * nsteps + 1) * (h / 2)
    A, F = linear._linear_coefficients(half, kw["S"], kw["Z"], 2.0, 12.0, kw["axial_force"],
                                       kw["modes"], False)
    ref = _rk4_loop(A, F, h, nsteps, res.substeps, kw["modes"])
    assert nsteps > 0 and res.q.shape == ref.T.shape
    np.testing.assert_allclose(res.q, ref.T, rtol=0, atol=1e-12 * np.max(np.abs(ref)))
