"""Full-period shooting (slidercrank.pendulum.fullperiod): the compiled flow against scipy's
adaptive DOP853, the monodromy against finite differences, identities of conservative and
symmetric orbits, continuation ends with a stated reason, and bad input."""
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from slidercrank.pendulum import _flow
from slidercrank.pendulum import fullperiod as fp
from slidercrank.pendulum.ritz import paper_model

M = paper_model()
W1 = float(M.linear_modes().frequencies[0])


def _scipy_flow(y0, w, F0, t_end=2 * np.pi):
    k, p, buf = _flow.kernels(), _flow.params(M), np.zeros(4)

    def f(t, y):
        k.core_f(y[0], y[1], y[2], y[3], t, w, F0, p, buf)
        return buf.copy()
    return solve_ivp(f, (0, t_end), y0, method="DOP853", rtol=1e-13, atol=1e-14).y[:, -1]


@pytest.fixture(scope="module")
def orbit():
    return fp.shoot(M, 100.0, 2.0)


@pytest.mark.parametrize("rf", [0.5, 3.4])
def test_fixed_step_flow_matches_adaptive_dop853(rf):
    y0 = np.array([0.01, 0.1, 0.02, 0.3])
    w = rf * W1
    traj = _flow.flow(M, y0, w, 500.0, _flow.steps_for(M, w))
    assert np.max(np.abs(traj[-1, :4] - _scipy_flow(y0, w, 500.0))) < 1e-9


def _reference_flow(y0, w, F0, n, m):
    """The tableau applied row by row to ``core`` (f, J, f_w, f_F0 at ``tau``), in NumPy: what
    the unrolled kernel must reproduce to rounding."""
    k, p, buf = _flow.kernels(), _flow.params(M), np.zeros(28)
    A, B, C = _flow._A, _flow._B, _flow._C

    def deriv(tau, Y):
        k.core(Y[0], Y[1], Y[2], Y[3], tau, w, F0, p, buf)
        J, fw, fF = buf[4:20].reshape(4, 4), buf[20:24], buf[24:28]
        S = J @ Y[4:].reshape(4, 6)
        S[:, 4] += fw
        S[:, 5] += fF
        return np.concatenate((buf[:4], S.ravel()))

    Y = np.concatenate((y0, np.column_stack((np.eye(4), np.zeros((4, 2)))).ravel()))
    h = 2 * np.pi / n
    for j in range(m):
        K = np.zeros((12, 28))
        for s in range(12):
            K[s] = deriv(j * h + C[s] * h, Y + h * (A[s, :s] @ K[:s]))
        Y = Y + h * (B @ K)
    return Y


@pytest.mark.parametrize("rf, F0", [(0.5, 10.0), (3.4, 500.0)])
def test_unrolled_kernel_equals_the_reference_loop(rf, F0):
    # state and all 24 sensitivities, over one period and over a half period
    y0 = np.array([0.02, 0.8, -0.01, 0.4])
    w = rf * W1
    n = _flow.steps_for(M, w)
    traj = _flow.flow(M, y0, w, F0, n)
    for m in (n // 2, n):
        ref = _reference_flow(y0, w, F0, n, m)
        assert np.max(np.abs(traj[m] - ref) / np.maximum(np.abs(ref), 1.0)) < 1e-12
    # the state-only kernel agrees with the state part
    out = np.empty((1, 2, 4))
    _flow.kernels().states(y0[None], w, F0, _flow.params(M), n, 1, out)
    assert np.max(np.abs(out[0, 1] - traj[-1, :4])) < 1e-13 * max(1.0, np.abs(traj[-1, :4]).max())


def test_monodromy_matches_finite_differences(orbit):
    n, eps = orbit.n_steps, 1e-6
    fd = np.empty((4, 4))
    for j in range(4):
        e = np.zeros(4)
        e[j] = eps
        fd[:, j] = (_flow.flow(M, orbit.y0 + e, orbit.omega, 100.0, n)[-1, :4]
                    - _flow.flow(M, orbit.y0 - e, orbit.omega, 100.0, n)[-1, :4]) / (2 * eps)
    assert np.max(np.abs(fd - orbit.monodromy)) < 1e-6 * np.max(np.abs(orbit.monodromy))


def test_orbit_is_periodic_for_scipy_too(orbit):
    assert np.max(np.abs(_scipy_flow(orbit.y0, orbit.omega, 100.0) - orbit.y0)) < 1e-8


def test_conservative_symmetric_orbit_identities(orbit):
    # Liouville: det M = 1; a stable conservative orbit has |mu| = 1; M = P^2 on a symmetric
    # orbit; its even harmonics (the mean and the second) vanish
    assert abs(np.linalg.det(orbit.monodromy) - 1) < 1e-9
    assert orbit.stable and abs(orbit.max_multiplier - 1) < 1e-8
    assert np.max(np.abs(orbit.half @ orbit.half - orbit.monodromy)) < 1e-9
    assert orbit.asymmetry < 1e-9 and orbit.phi2 < 1e-10 and abs(orbit.phi_mean) < 1e-12
    assert orbit.phi1 < 0          # out of phase above rf = 1


def test_step_doubling_changes_the_orbit_by_less_than_1e9(orbit):
    o2 = fp.shoot(M, 100.0, 2.0, y0=orbit.y0)
    traj = _flow.flow(M, o2.y0, o2.omega, 100.0, 2 * o2.n_steps)
    assert np.max(np.abs(traj[-1, :4] - o2.y0)) < 1e-9


def test_continuation_ends_with_a_stated_reason(orbit):
    br = fp.continue_branch(M, orbit, 1, rf_min=1.0, rf_max=3.0, label="out-of-phase")
    assert br.reason == "reached rf_max = 3"
    df = br.to_frame()
    assert df.rf.iloc[-1] > 3.0 and np.all(np.diff(df.rf) > 0)
    assert (df.residual < 1e-9).all()
    short = fp.continue_branch(M, orbit, 1, rf_min=1.0, rf_max=3.0, max_steps=2)
    assert short.reason.startswith("max_steps = 2") and len(short.orbits) == 3


def test_free_orbit_tends_to_the_linear_frequency():
    o = fp.free_orbit(M, 0.01)
    assert abs(o.omega / W1 - 1) < 1e-4
    bb = fp.backbone(M, np.array([0.2, 0.4, 0.6]))
    assert np.all(np.diff(bb.omega) < 0)               # softening
    assert (bb.max_multiplier_dev.abs() < 1e-6).all()  # free conservative orbits: |mu| = 1


# -------------------------------------------------------------------------------- bad input
def test_bad_input_shoot():
    with pytest.raises(ValueError, match="F0 must be > 0"):
        fp.shoot(M, 0.0, 2.0)
    with pytest.raises(ValueError, match="rf must be finite"):
        fp.shoot(M, 100.0, np.nan)
    with pytest.raises(ValueError, match="model must be"):
        fp.shoot("paper", 100.0, 2.0)
    with pytest.raises(ValueError, match=r"y0 must have shape \(4,\)"):
        fp.shoot(M, 100.0, 2.0, y0=[0.0, 0.0])


def test_bad_input_linear_guess():
    with pytest.raises(ValueError, match="omega must be > 0"):
        fp.linear_guess(M, 1.0, -1.0)
    with pytest.raises(ValueError, match="F0 must be a real number"):
        fp.linear_guess(M, True, 1.0)
    with pytest.raises(ValueError, match="F0 must be finite"):
        fp.linear_guess(M, np.inf, 1.0)


def test_bad_input_continue_branch(orbit):
    with pytest.raises(ValueError, match="direction must be"):
        fp.continue_branch(M, orbit, 0)
    with pytest.raises(ValueError, match="start.rf"):
        fp.continue_branch(M, orbit, 1, rf_min=3.0, rf_max=4.0)
    with pytest.raises(ValueError, match="rf_max must be > 0"):
        fp.continue_branch(M, orbit, 1, rf_max=-1.0)
    with pytest.raises(ValueError, match="start must be a PeriodicOrbit"):
        fp.continue_branch(M, None, 1)
    with pytest.raises(ValueError, match="phi_bound must lie in"):
        fp.continue_branch(M, orbit, 1, phi_bound=4.0)


def test_bad_input_free_orbit():
    with pytest.raises(ValueError, match="phi0 must lie in"):
        fp.free_orbit(M, 3.5)
    with pytest.raises(ValueError, match="phi0 must lie in"):
        fp.free_orbit(M, 0.0)
    with pytest.raises(ValueError, match=r"model.C \(and c_phi\) must be 0"):
        fp.free_orbit(paper_model().__class__(**{**M.__dict__, "C": 1.0}), 0.5)
    with pytest.raises(ValueError, match=r"guess must have shape \(3,\)"):
        fp.free_orbit(M, 0.5, guess=[1.0])


def test_bad_input_backbone():
    with pytest.raises(ValueError, match="phi0 must be a non-empty 1-D array of increasing"):
        fp.backbone(M, np.array([0.5, 0.4]))
    with pytest.raises(ValueError, match="phi0 must be finite"):
        fp.backbone(M, np.array([0.5, np.nan]))
    with pytest.raises(ValueError, match="phi0 must lie in"):
        fp.backbone(M, np.array([0.5, 3.2]))


def test_bad_input_harmonic(orbit):
    with pytest.raises(ValueError, match="k must be an integer"):
        orbit.harmonic(1.5)
    with pytest.raises(ValueError, match="k must be an integer >= 0"):
        orbit.harmonic(-1)
    with pytest.raises(ValueError, match="k must be <="):
        orbit.harmonic(10**6)
