"""Rod PDEs (20), (22): the 1963 scheme (against a dense oracle, the thesis's Table 1 and the
mode analysis), the converged Galerkin solver (against the modal sum, its own refinements and
the 1963 scheme refined at a fixed k/h^2), the axial force, and bad input."""
import dataclasses

import numpy as np
import pytest

from slidercrank.rod import beam, modal
from slidercrank.reproduction import published
from slidercrank.mechanism import reactions
from slidercrank.cases import TABLE1
from slidercrank.mechanism.kinematics import SliderCrank

S, Z, R, L = TABLE1.S, TABLE1.Z, TABLE1.r, TABLE1.L


def midspan_error(a, b):
    return float(np.max(np.abs(a - b)))


# -- the 1963 scheme ----------------------------------------------------------------------------
@pytest.mark.parametrize("equation", ["22", "20", "exact_tension"])
def test_banded_recursion_equals_dense_oracle(equation):
    """The factor-once banded solve is the recursion (46) with dense matrices built entry by entry."""
    k = np.radians(1.0)
    wb = beam._neubauer1963(S, Z, R, L, equation, 12, 720, k)
    wd = beam._neubauer1963_dense(S, Z, R, L, equation, 12, 720, k)
    assert np.max(np.abs(wb - wd)) < 1e-12 * max(1.0, np.max(np.abs(wd))) * 1e3


@pytest.mark.parametrize("equation", ["22", "20"])
def test_1963_scheme_reproduces_table1_fd_rows(equation):
    """50 intervals, 0.5 deg: Table 1's (20) and (22) rows within the printed angle precision
    (2.5 deg) and 0.002 in, peaks 1-3 (peak 4 of (22) is off by 0.003 in, see the chapter)."""
    sol = beam.solve_beam(S, Z, R, L, equation=equation, scheme="neubauer1963")
    p = sol.peaks()
    assert list(p["kind"]) == ["max", "min", "max", "min"]
    for i in range(3):
        th = published.get(f"neubauer.table1.{equation}.peak{i + 1}_theta").value
        w = published.get(f"neubauer.table1.{equation}.peak{i + 1}_amp").value
        assert abs(p["theta_deg"][i] - th) <= 2.5
        assert abs(p["w"][i] - w) <= 0.002


def test_mode_analysis_is_exact_for_22():
    """Projected on the discrete sine mode m, the 1963 solution of (22) obeys the central
    difference with effective mass M_m = 1 + lam_m k^2/h^4 to round-off."""
    N, d = 20, 0.5
    sol = beam.solve_beam(S, Z, R, L, scheme="neubauer1963", intervals=N, dtheta_deg=d)
    k = np.radians(d)
    h = S ** -0.25 / N
    j = np.arange(1, N)
    props = beam.scheme_mode_properties(S, Z, N, d)
    for m in (1, 2, 3):
        v = np.sin(m * np.pi * j / N)
        q = sol.w[:, 1:-1] @ v / (v @ v)
        lam = 4 * np.sin(m * np.pi / (2 * N)) ** 2
        x = j * h * L * S**0.25
        g = -SliderCrank(R, L).transverse_acceleration(x, sol.theta[:, None], 1.0)
        gm = g @ v / (v @ v)
        f = -(Z / np.sqrt(S)) * np.cos(sol.theta)
        K = lam**2 / h**4 - f * lam / h**2
        M = props.effective_mass[m - 1]
        res = M * (q[2:] - 2 * q[1:-1] + q[:-2]) / k**2 + K[1:-1] * q[1:-1] - gm[1:-1]
        assert np.max(np.abs(res)) < 1e-6 * np.max(np.abs(gm))
        assert M == pytest.approx(1 + lam * k**2 / h**4, rel=1e-14)
    # mode 1 is 37.6 % too heavy at the thesis's mesh, 1.5 % at 10 intervals
    assert beam.scheme_mode_properties(S, Z, 50, 0.5, m=[1]).effective_mass[0] > 1.3
    assert beam.scheme_mode_properties(S, Z, 10, 0.5, m=[1]).effective_mass[0] < 1.02


def test_ten_intervals_approach_the_first_modal_equation():
    """Figure 7's claim: with 10 intervals the difference solution is closer to mode 1."""
    q1 = modal.solve_mode(1, S, Z, R, L).q
    e = {N: midspan_error(beam.solve_beam(S, Z, R, L, scheme="neubauer1963", intervals=N).midspan, q1)
         for N in (10, 50)}
    assert e[10] < 0.3 * e[50]


def test_stability_at_coarse_steps():
    """5 deg at 50 intervals stays bounded (every mode's Floquet radius is 1); 4 deg at 10
    intervals drives mode 1 into a parametric resonance and the solution grows."""
    assert np.max(beam.scheme_mode_properties(S, Z, 50, 5.0).floquet_radius) < 1 + 1e-9
    rho = beam.scheme_mode_properties(S, Z, 10, 4.0).floquet_radius
    assert rho[0] > 1.1
    sol = beam.solve_beam(S, Z, R, L, scheme="neubauer1963", intervals=10, dtheta_deg=4.0,
                          revolutions=4)
    a = np.abs(sol.midspan)
    assert a[-90:].max() > 2.5 * a[:90].max()
    bounded = beam.solve_beam(S, Z, R, L, scheme="neubauer1963", intervals=50, dtheta_deg=5.0,
                              revolutions=10)
    assert np.max(np.abs(bounded.w)) < 0.5


# -- the converged solver --------------------------------------------------------------------------
def test_converged_22_equals_modal_sum():
    """Sine modes diagonalise (22): Galerkin (quadrature projections, Gauss collocation) equals
    the sum of the modal equations 1, 3, 5 (RK4) at midspan to far better than 1e-3 in."""
    n = np.array([1, 3, 5])
    q = modal.solve_mode(n, S, Z, R, L).q
    modal_mid = (q * np.sin(n * np.pi / 2)[:, None]).sum(axis=0)
    sol = beam.solve_beam(S, Z, R, L, equation="22", modes=16)
    assert midspan_error(sol.midspan, modal_mid) < 1e-4


def test_time_convergence_order_four():
    """Gauss collocation is fourth order (2 modes: no stiff modes to reduce the order)."""
    ref = beam.solve_beam(S, Z, R, L, equation="20", modes=2, dtheta_deg=0.25).midspan[::16]
    e = [midspan_error(beam.solve_beam(S, Z, R, L, equation="20", modes=2, dtheta_deg=d)
                       .midspan[::int(round(4 / d))], ref) for d in (4.0, 2.0, 1.0)]
    orders = np.log2(np.array(e[:-1]) / np.array(e[1:]))
    assert np.all(np.abs(orders - 4.0) < 0.25)


def test_mode_convergence():
    """Adding sine functions changes the midspan by less and less (q_n ~ n^-5 quasi-statically)."""
    ref = beam.solve_beam(S, Z, R, L, equation="20", modes=24, dtheta_deg=1.0).midspan
    e = [midspan_error(beam.solve_beam(S, Z, R, L, equation="20", modes=m, dtheta_deg=1.0).midspan, ref)
         for m in (2, 4, 8)]
    assert e[0] > 8 * e[1] > 8 * 8 * e[2]
    assert e[2] < 2e-6


@pytest.mark.parametrize("equation", ["22", "20"])
def test_1963_scheme_converges_to_galerkin_at_fixed_k_over_h2(equation):
    """Refined with k/h^2 fixed (so k/h -> 0) the 1963 scheme converges to the Galerkin solution
    at second order: an independent finite-difference check of the converged solver."""
    ref = beam.solve_beam(S, Z, R, L, equation=equation, modes=16).midspan
    e = []
    for N, d in ((10, 0.5), (20, 0.125)):
        fd = beam.solve_beam(S, Z, R, L, equation=equation, scheme="neubauer1963", intervals=N,
                             dtheta_deg=d).midspan[::int(round(0.5 / d))]
        e.append(midspan_error(fd, ref))
    assert 3.6 < e[0] / e[1] < 4.6


def test_20_close_to_22_but_different():
    """(20)'s axial inertia changes the converged peaks by a few per cent, not more."""
    a = beam.solve_beam(S, Z, R, L, equation="22").midspan
    b = beam.solve_beam(S, Z, R, L, equation="20").midspan
    d = midspan_error(a, b)
    assert 0.005 < d < 0.1


def test_exact_tension_tends_to_20_linearly_in_r_over_L():
    """At fixed Z, Rx + K cos(theta) is O(r/L) (and M3/M4 ~ (r/L)/Z): the exact-tension
    solution approaches (20) with the relative difference halving as r/L halves."""
    rel = []
    for r in (0.24, 0.12, 0.06):
        a = beam.solve_beam(0.2, 1.5, r, 12.0, equation="exact_tension", modes=4).midspan
        b = beam.solve_beam(0.2, 1.5, r, 12.0, equation="20", modes=4).midspan
        rel.append(midspan_error(a, b) / np.max(np.abs(b)))
    ratios = np.array(rel[:-1]) / np.array(rel[1:])
    assert np.all((ratios > 1.7) & (ratios < 2.1))
    assert rel[-1] < 0.015


# -- the axial force ---------------------------------------------------------------------------------
def test_axial_force_at_crank_pin_is_z_cos_theta():
    th = np.linspace(0, 2 * np.pi, 37)
    for eq in ("22", "20"):
        assert np.allclose(beam.axial_force(0.0, th, Z, R, L, eq), Z * np.cos(th), atol=1e-14)


def test_axial_force_gradient_is_axial_inertia():
    """dN/dx = m3 alpha (the axial balance of a rod element), by central differences."""
    th = np.linspace(0, 2 * np.pi, 13)[:, None]
    x = np.linspace(1.0, 11.0, 6)
    hx = 1e-4
    for eq in ("20", "exact_tension"):
        dN = (beam.axial_force(x + hx, th, Z, R, L, eq) - beam.axial_force(x - hx, th, Z, R, L, eq)) / (2 * hx)
        alpha = SliderCrank(R, L).axial_acceleration(x, th, 1.0)
        assert np.allclose(dN * L**2, alpha, rtol=1e-7, atol=1e-9)   # N/(m3 w^2 L^2), w = 1
    assert np.allclose(beam.axial_force(x, th, Z, R, L, "22"), Z * np.cos(th))


def test_exact_tension_at_crank_pin_matches_reactions_error():
    """N_exact(0) - N_20(0) = -(Rx + K cos theta)/(M3 w^2 L), so its max over a revolution,
    divided by Z, is the reactions module's max |Rx/K + cos theta|."""
    th = np.linspace(0, 2 * np.pi, 721, endpoint=False)
    diff = beam.axial_force(0.0, th, Z, R, L, "exact_tension") - beam.axial_force(0.0, th, Z, R, L, "20")
    mr = beam.mass_ratio(Z, R, L)
    expect = reactions.axial_approximation_error(R / L, 1.0 / mr, n_theta=721)
    assert np.max(np.abs(diff)) / Z == pytest.approx(float(expect), rel=1e-9)
    assert mr == pytest.approx(Z * L / R - 1)


# -- bad input ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, match", [
    (dict(intervals=3), "intervals must be an integer >= 4"),
    (dict(intervals=10.0), "intervals must be an integer"),
    (dict(dtheta_deg=0.0), "dtheta_deg must be > 0"),
    (dict(dtheta_deg=-0.5), "dtheta_deg must be > 0"),
    (dict(dtheta_deg=0.7), "dtheta_deg must divide 360"),
    (dict(dtheta_deg=20.0), r"dtheta_deg must lie in \(0, 10\]"),
    (dict(equation="21"), "equation must be one of"),
    (dict(scheme="crank-nicolson"), "scheme must be one of"),
    (dict(S=np.nan), "S must be finite"),
    (dict(Z=np.inf), "Z must be finite"),
    (dict(S=-0.2), "S must be > 0"),
    (dict(r=12.0), "r must be < L"),
    (dict(revolutions=0), "revolutions must be an integer >= 1"),
    (dict(modes=0), "modes must be an integer >= 1"),
    (dict(Z=0.1, equation="exact_tension"), r"Z must be >= r/L"),
])
def test_solve_beam_bad_input(kwargs, match):
    args = dict(S=S, Z=Z, r=R, L=L)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        beam.solve_beam(**args)


@pytest.mark.parametrize("args, match", [
    ((13.0, 0.0, Z, R, L, "20"), r"x must lie on the rod"),
    ((1.0, np.nan, Z, R, L, "20"), "theta must be finite"),
    ((1.0, 0.0, Z, R, L, "19"), "equation must be one of"),
    ((1.0, 0.0, -1.0, R, L, "20"), "Z must be > 0"),
])
def test_axial_force_bad_input(args, match):
    with pytest.raises(ValueError, match=match):
        beam.axial_force(*args)


@pytest.mark.parametrize("args, match", [
    ((S, Z, 3, 0.5), "intervals must be an integer >= 4"),
    ((S, Z, 50, 0.0), "dtheta_deg must be > 0"),
    ((S, Z, 50, 12.0), r"dtheta_deg must lie in \(0, 10\]"),
    ((S, Z, 10, 0.5, [10]), r"m must be integers in \[1, 9\]"),
    ((np.nan, Z, 10, 0.5), "S must be finite"),
])
def test_scheme_mode_properties_bad_input(args, match):
    with pytest.raises(ValueError, match=match):
        beam.scheme_mode_properties(*args)


@pytest.mark.parametrize("args, match", [
    ((0.1, 2.0, 12.0), r"Z must be >= r/L"),
    ((1.5, 12.0, 12.0), "r must be < L"),
    ((np.nan, 2.0, 12.0), "Z must be finite"),
])
def test_mass_ratio_bad_input(args, match):
    with pytest.raises(ValueError, match=match):
        beam.mass_ratio(*args)


def test_result_frames():
    sol = beam.solve_beam(S, Z, R, L, scheme="neubauer1963", intervals=10, dtheta_deg=1.0,
                          revolutions=1)
    assert list(sol.to_frame().columns) == ["theta_deg", "midspan"]
    sh = sol.shape_frame([90.0, 180.0])
    assert len(sh) == 2 * 11 and np.allclose(sh["w"].to_numpy()[[0, 10, 11, 21]], 0.0)
    with pytest.raises(ValueError, match="theta_deg must be finite"):
        sol.shape_frame([np.nan])
    with pytest.raises(dataclasses.FrozenInstanceError):
        sol.theta = None


def test_effective_mass_explains_the_1963_scheme():
    """Mode 1 with the scheme's effective mass and discrete stiffness reproduces the 1963
    solution of (22) at midspan (50 intervals: to 1e-3 in, against 0.2 in for plain mode 1)."""
    fd = beam.solve_beam(S, Z, R, L, scheme="neubauer1963").midspan
    _, heavy = beam.scheme_equivalent_mode(S, Z, R, L)
    plain = modal.solve_mode(1, S, Z, R, L).q
    assert midspan_error(fd, heavy) < 1e-3
    assert midspan_error(fd, plain) > 0.1


@pytest.mark.parametrize("kwargs, match", [
    (dict(n=2), "n must be odd"),
    (dict(intervals=3), "intervals must be an integer >= 4"),
    (dict(S=np.nan), "S must be finite"),
    (dict(dtheta_deg=0.0), "dtheta_deg must be > 0"),
])
def test_scheme_equivalent_mode_bad_input(kwargs, match):
    args = dict(S=S, Z=Z, r=R, L=L)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        beam.scheme_equivalent_mode(**args)


# -- the converged solver's blocked form against the step-by-step one --------------------------------
def _converged_stepwise(S, Z, r, L, equation, intervals, steps, k, modes):
    """The Gauss-collocation recursion as first written: every step's matrices formed in the
    loop (the reference the blocked :func:`beam._converged` must equal bit for bit)."""
    from slidercrank.rod import axial
    from slidercrank.rod.galerkin import _core

    nq, m = 2 * modes + 16, modes
    ts = (k * np.arange(steps))[:, None] + beam._GL_C[None, :] * k
    Kt, _, MF = _core(S, Z, r, L, 0.0, axial.resolve(equation, "equation"), np.arange(1, m + 1),
                      ts, nq=nq)
    I = np.eye(m)
    q = np.zeros((steps + 1, m))
    v = np.zeros(m)
    a11, a12, a21, a22 = beam._GL_A.ravel()
    for s in range(steps):
        K1, K2 = Kt[s, 0], Kt[s, 1]
        A2 = k * k * (beam._GL_A @ beam._GL_A)
        big = np.block([[I + A2[0, 0] * K1, A2[0, 1] * K2], [A2[1, 0] * K1, I + A2[1, 1] * K2]])
        rhs = np.concatenate([
            q[s] + k * (a11 + a12) * v + A2[0, 0] * MF[s, 0] + A2[0, 1] * MF[s, 1],
            q[s] + k * (a21 + a22) * v + A2[1, 0] * MF[s, 0] + A2[1, 1] * MF[s, 1]])
        Q = np.linalg.solve(big, rhs)
        acc1, acc2 = MF[s, 0] - K1 @ Q[:m], MF[s, 1] - K2 @ Q[m:]
        V1 = v + k * (a11 * acc1 + a12 * acc2)
        V2 = v + k * (a21 * acc1 + a22 * acc2)
        q[s + 1] = q[s] + 0.5 * k * (V1 + V2)
        v = v + 0.5 * k * (acc1 + acc2)
    xg = np.linspace(0.0, L, intervals + 1)
    return q @ np.sin(np.outer(np.pi * np.arange(1, m + 1) / L, xg)), q


@pytest.mark.parametrize("equation, modes, dtheta_deg", [("20", 2, 0.25), ("22", 16, 0.5),
                                                        ("exact_tension", 16, 1.0), ("20", 33, 2.0),
                                                        ("20", 1, 5.0)])
def test_blocked_gauss_collocation_is_bitwise_the_stepwise_recursion(equation, modes, dtheta_deg):
    k = np.radians(dtheta_deg)
    steps = int(round(720 / dtheta_deg))
    w_ref, q_ref = _converged_stepwise(S, Z, R, L, equation, 50, steps, k, modes)
    w, q = beam._converged(S, Z, R, L, equation, 50, steps, k, modes)
    assert np.array_equal(q, q_ref) and np.array_equal(w, w_ref)


def _neubauer1963_sliced(S, Z, r, L, equation, intervals, steps, k):
    """The banded recursion as first written (fresh slices of the padded vector every step)."""
    from scipy.linalg import cholesky_banded, get_lapack_funcs

    h, f, fp, g = beam._fd_coefficients(S, Z, r, L, equation, intervals, steps, k)
    n = intervals - 1
    a = h**4 / k**2
    ab = np.empty((2, n))
    ab[0, :], ab[1, :] = -1.0, 2.0 + a
    cb = cholesky_banded(ab, lower=False)
    pbtrs, = get_lapack_funcs(("pbtrs",), (cb,))
    gam = 2.0 - 2.0 * a - 2.0 * h**2 * f
    gam[:, 0] -= 1.0
    gam[:, -1] -= 1.0
    dlt, eps = -2.0 + h**2 * f, 0.5 * h**3 * fp
    up, lo = dlt + eps, dlt - eps
    up[:, -1] = 0.0
    lo[:, 0] = 0.0
    G = h**4 * g
    W = np.zeros((steps + 1, n))
    W[1] = 0.5 * pbtrs(cb, G[0], lower=0)[0]
    wp = np.zeros(n + 4)
    for kk in range(1, steps):
        w = W[kk]
        wp[2:-2] = w
        Bw = gam[kk] * w + up[kk] * wp[3:-1] + lo[kk] * wp[1:-3] + wp[4:] + wp[:-4]
        W[kk + 1] = pbtrs(cb, G[kk] - Bw, lower=0)[0] - W[kk - 1]
    full = np.zeros((steps + 1, intervals + 1))
    full[:, 1:-1] = W
    return full


@pytest.mark.parametrize("equation, intervals, dtheta_deg", [("22", 40, 0.25), ("20", 20, 0.5),
                                                             ("exact_tension", 50, 1.0)])
def test_banded_recursion_is_bitwise_the_sliced_loop(equation, intervals, dtheta_deg):
    k = np.radians(dtheta_deg)
    steps = int(round(720 / dtheta_deg))
    ref = _neubauer1963_sliced(S, Z, R, L, equation, intervals, steps, k)
    assert np.array_equal(beam._neubauer1963(S, Z, R, L, equation, intervals, steps, k), ref)
