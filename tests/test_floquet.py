"""The Floquet core (slidercrank.floquet) on problems with known answers.

Tolerances: exact exponentials make a constant-coefficient monodromy exact to round-off (1e-12);
the Magnus and RK4 monodromies of a Mathieu equation agree with scipy's DOP853 (rtol 1e-12) to
1e-8; Liouville's formula det M = exp(INT tr A) holds to 1e-10.
"""
import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from slidercrank.floquet import core, hill
from slidercrank.numerics import rk4

PI = np.pi


def mathieu_A(a, q, c=0.0):
    """x' = A x for y'' + c y' + (a + q cos t) y = 0, batch over a."""
    a = np.asarray(a, float)

    def A(t):
        out = np.zeros(np.shape(a) + (2, 2))
        out[..., 0, 1] = 1.0
        out[..., 1, 0] = -(a + q * np.cos(t))
        out[..., 1, 1] = -c
        return out
    return A


def dop853_monodromy(a, q, c=0.0):
    def rhs(t, y):
        k = a + q * np.cos(t)
        return [y[1], -c * y[1] - k * y[0], y[3], -c * y[3] - k * y[2]]
    s = solve_ivp(rhs, (0, 2 * PI), [1, 0, 0, 1], method="DOP853", rtol=1e-12, atol=1e-14)
    return np.array([[s.y[0, -1], s.y[2, -1]], [s.y[1, -1], s.y[3, -1]]])


def test_constant_coefficients_are_exact():
    A = np.array([[0.0, 1.0], [-3.0, -0.2]])
    M = core.monodromy(lambda t: A, 0.0, 2 * PI, steps=3)
    np.testing.assert_allclose(M, expm(2 * PI * A), rtol=1e-12, atol=1e-12)
    B = np.array([[0.1, 1.0, 0.0], [-2.0, 0.0, 0.3], [0.0, -0.5, -0.1]])
    M3 = core.monodromy(lambda t: B, 0.0, 1.0, steps=2)
    np.testing.assert_allclose(M3, expm(B), rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("c", [0.0, 0.1])
def test_magnus_and_rk4_agree_with_dop853(c):
    a, q = 2.3, 1.7
    ref = dop853_monodromy(a, q, c)
    M = core.monodromy(mathieu_A(a, q, c), steps=512)
    np.testing.assert_allclose(M, ref, rtol=1e-8, atol=1e-8)
    N = 4000
    h = 2 * PI / N
    t = np.arange(2 * N + 1) * (h / 2)
    A = np.stack([mathieu_A(a, q, c)(tt) for tt in t])
    np.testing.assert_allclose(core.monodromy_rk4(A, h), ref, rtol=1e-8, atol=1e-8)


def test_batched_equals_pointwise_and_tuple_form():
    a = np.array([0.3, 1.1, 2.5])
    M = core.monodromy(mathieu_A(a, 0.8), steps=64)
    for i, ai in enumerate(a):
        np.testing.assert_allclose(M[i], core.monodromy(mathieu_A(ai, 0.8), steps=64), rtol=1e-13)
    Mt = core.monodromy(lambda t: (0.0, 1.0, -(a + 0.8 * np.cos(t)), 0.0), steps=64)
    np.testing.assert_allclose(Mt, M, rtol=1e-13, atol=1e-14)


def test_magnus_is_fourth_order():
    A = mathieu_A(1.3, 2.0)
    ref = core.monodromy(A, steps=2048)
    err = [np.abs(core.monodromy(A, steps=s) - ref).max() for s in (32, 64, 128)]
    orders = np.log2(np.array(err[:-1]) / np.array(err[1:]))
    assert np.all((orders > 3.7) & (orders < 4.3)), orders


def test_liouville_and_reversibility():
    c = 0.15
    M = core.monodromy(mathieu_A(1.3, 2.0, c), steps=256)
    assert np.linalg.det(M) == pytest.approx(np.exp(-2 * PI * c), rel=1e-10)
    # undamped, even stiffness: half a period gives the whole monodromy
    A = mathieu_A(1.3, 2.0)
    half = core.monodromy(A, 0.0, PI, steps=256)
    np.testing.assert_allclose(core.reversible_monodromy(half), core.monodromy(A, steps=512),
                               rtol=1e-10, atol=1e-10)


def test_second_order_exponential_and_graded_mesh():
    K = np.array([[3.0, 0.4], [0.4, 7.0]])

    def A(t):
        Kt = K * (1 + 0.3 * np.cos(t))
        return np.block([[np.zeros((2, 2)), np.eye(2)], [-Kt, np.zeros((2, 2))]])
    Mg = core.monodromy(A, steps=400)
    Ms = core.monodromy(A, steps=400, exponential="second_order")
    np.testing.assert_allclose(Ms, Mg, rtol=1e-11, atol=1e-11)
    Mgr = core.monodromy(A, steps=400, graded=True, exponential="second_order")
    np.testing.assert_allclose(Mgr, Mg, rtol=1e-7, atol=1e-7)
    assert np.linalg.det(Ms) == pytest.approx(1.0, abs=1e-10)


def test_multipliers_sorted_and_periodic_state():
    M = np.diag([0.5, -2.0, 1.0])
    mu = core.multipliers(M)
    np.testing.assert_allclose(np.abs(mu), [2.0, 1.0, 0.5])
    assert core.spectral_radius(M) == 2.0
    M2 = np.array([[0.2, 0.1], [0.0, 0.4]])
    p = np.array([1.0, 2.0])
    y0 = core.periodic_state(M2, p)
    np.testing.assert_allclose(M2 @ y0 + p, y0, rtol=1e-14)


def test_unknown_exponential():
    with pytest.raises(ValueError, match="exponential must be one of"):
        core.monodromy(lambda t: np.eye(3), exponential="pade")


def test_hill_mathieu_values_against_scipy_at_small_q():
    cv = hill.characteristic_values(np.array([0.5, 2.0]), 4)
    sc = hill.scipy_characteristic_values(np.array([0.5, 2.0]), 4)
    np.testing.assert_allclose(cv.a, sc.a, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(cv.b[:, 1:], sc.b[:, 1:], rtol=1e-9, atol=1e-9)


# -- the RK4 step rule -----------------------------------------------------------------------------
def test_rk4_rule_undamped_limit_is_h_omega_2p8():
    lam = np.array([1j * 10.0, -1j * 10.0])
    assert rk4.max_stable_step(lam) == pytest.approx(0.28, rel=1e-8)
    rk4.check_rk4_step(0.279, lam)
    with pytest.raises(ValueError, match=r"dtheta_deg = .* beyond the RK4 stability limit"):
        rk4.check_rk4_step(0.281, lam)


def test_rk4_rule_heavy_damping_lowers_the_step():
    w, eta = 10.0, 30.0
    lam = np.roots([1.0, 2 * eta * w, w**2])          # overdamped: one eigenvalue ~ -2 eta w
    h = rk4.max_stable_step(lam)
    assert h < 2.8 / w / 50                           # 60x below the undamped limit
    # and it is where |R| = 1 on the negative real axis (2.785), times the margin
    assert h * np.max(np.abs(lam)) == pytest.approx(2.785293563 * rk4.MARGIN, rel=1e-6)
    # below the limit RK4 decays; beyond it grows
    z = np.max(np.abs(lam)) * np.array([0.99, 1.02]) * h / rk4.MARGIN
    assert abs(rk4.amplification(-z[0])) < 1 < abs(rk4.amplification(-z[1]))


# -- bad input ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("kw, match", [
    (dict(A=np.eye(2)), "A must be a callable"),
    (dict(steps=0), "steps must be an integer >= 1"),
    (dict(t1=-1.0), "t1 must be >= t0"),
    (dict(t0=np.nan), "t0 must be finite"),
    (dict(exponential="pade"), "exponential must be one of"),
])
def test_monodromy_bad_input(kw, match):
    args = dict(A=mathieu_A(1.0, 0.5), t0=0.0, t1=2 * PI, steps=8)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        core.monodromy(**args)


@pytest.mark.parametrize("A, h, match", [
    (np.zeros((4, 2, 2)), 0.1, "A must hold 2 N"), (np.zeros((3, 2, 3)), 0.1, "A must be an array of square"),
    (np.zeros((3, 2, 2)), 0.0, "h must be > 0"), (np.full((3, 2, 2), np.nan), 0.1, "A must be finite")])
def test_monodromy_rk4_bad_input(A, h, match):
    with pytest.raises(ValueError, match=match):
        core.monodromy_rk4(A, h)


@pytest.mark.parametrize("func", [core.multipliers, core.spectral_radius, core.reversible_monodromy])
@pytest.mark.parametrize("M, match", [(np.zeros((2, 3)), "must be an array of square"),
                                      (np.array([[np.nan, 0], [0, 1.0]]), "must be finite"),
                                      (np.zeros(3), "must be an array of square")])
def test_matrix_functions_bad_input(func, M, match):
    with pytest.raises(ValueError, match=match):
        func(M)


def test_reversible_needs_even_size_and_periodic_state_shapes():
    with pytest.raises(ValueError, match="Phi_half must have an even size"):
        core.reversible_monodromy(np.eye(3))
    for M, p, match in ((np.eye(2) * 0.5, np.ones(3), "p must have the last dimension"),
                        (np.eye(2) * 0.5, np.array([np.nan, 1.0]), "p must be finite"),
                        (np.ones((2, 3)), np.ones(2), "M must be an array of square")):
        with pytest.raises(ValueError, match=match):
            core.periodic_state(M, p)


@pytest.mark.parametrize("args, match", [((0.0, [1j]), "h must be > 0"), ((0.1, [np.nan]), "lam must be finite"),
                                         ((0.1, ["a"]), "lam must be an array"), ((np.inf, [1j]), "h must be finite")])
def test_rk4_rule_bad_input(args, match):
    with pytest.raises(ValueError, match=match):
        rk4.check_rk4_step(*args)


@pytest.mark.parametrize("kw, match", [(dict(lam=[np.inf]), "lam must be finite"), (dict(lam=["x"]), "lam must be an array"),
                                       (dict(lam=[1j], h_hint=-1.0), "h_hint must be > 0")])
def test_max_stable_step_bad_input(kw, match):
    with pytest.raises(ValueError, match=match):
        rk4.max_stable_step(**kw)


def test_rk4_region_contains_the_safe_half_disk():
    """The shortcut of the step rule: |R(z)| <= 1 on the closed left half-disk of radius
    SAFE_RADIUS, and not on a slightly larger one (the boundary comes to 2.6156)."""
    a = np.linspace(PI / 2, PI, 721)[:, None]
    z = np.linspace(0.0, rk4.SAFE_RADIUS, 2001)[None, :] * np.exp(1j * a)
    assert np.all(np.abs(rk4.amplification(z)) <= 1 + 1e-12)
    z2 = 2.62 * np.exp(1j * a)
    assert np.any(np.abs(rk4.amplification(z2)) > 1)


def _magnus2_cases():
    rng = np.random.default_rng(7)
    S = np.linspace(0.02, 0.6, 41)
    SS, ZZ = np.meshgrid(np.linspace(0.02, 0.4, 23), np.linspace(0.0, 2.0, 11))
    kS = PI**4 * SS
    und = lambda t: (0.0, 1.0, -(kS + PI**2 * ZZ * np.cos(t)), 0.0)                # noqa: E731
    damp = lambda t: (0.0, 1.0, -(kS + PI**2 * ZZ * np.cos(t)),                     # noqa: E731
                      -0.1 * np.sqrt(np.abs(kS + PI**2 * ZZ * np.cos(t))))
    M = rng.normal(size=(7, 2, 2))
    t0 = rng.uniform(0.0, 1.0, SS.shape)
    return [
        (lambda t: (0.0, 1.0, -(PI**4 * S - 40.0 * np.cos(t)), 0.0), 0.0, PI, 256, False, S.shape),
        (lambda t: (0.0, 1.0, -(0.3 + 2.0 * np.cos(t)), 0.0), 0.0, 2 * PI, 100, False, ()),
        (und, 0.0, PI, 64, False, SS.shape),
        (damp, 0.0, 2 * PI, 64, False, SS.shape),
        (damp, t0, t0 + 1.5, 40, True, SS.shape),                       # per-point ends, graded
        (damp, 0.3, 2.0, 40, True, SS.shape),
        (lambda t: M * np.cos(t) + 0.3, 0.0, 2 * PI, 33, False, (7,)),    # full arrays, tau != 0
        (lambda t: np.broadcast_to(M * np.sin(t), (3, 7, 2, 2)), 0.0, 1.0, 17, True, (3, 7)),
        (lambda t: (0.0, 1.0, -(np.linspace(-30.0, 30.0, 5000) + 5 * np.cos(t)), 0.0),
         0.0, PI, 16, False, (5000,)),                                    # large batch: stepwise
    ]


@pytest.mark.parametrize("block", [core._BLOCK_POINTS, 64])
def test_step_vectorised_magnus2_is_bitwise_the_stepwise_product(block, monkeypatch):
    """The 2 x 2 Magnus product formed a block of steps at a time (and the large-batch path with
    its exponential) gives the same bits as the one-step-at-a-time reference: the same
    floating-point operations in the same order."""
    monkeypatch.setattr(core, "_BLOCK_POINTS", block)
    for A, t0, t1, steps, graded, shape in _magnus2_cases():
        t0, t1 = np.asarray(t0, float), np.asarray(t1, float)
        ref = core._magnus2_stepwise(A, t0, t1, steps, graded, shape)
        new = core._magnus2(A, t0, t1, steps, graded, shape)
        assert new.shape == ref.shape
        assert np.array_equal(new, ref), (shape, steps, graded, float(np.max(np.abs(new - ref))))


def _reference_expm2(o00, o01, o10, o11):
    """``expm2`` as first written: both branches evaluated everywhere, ``e^tau`` always."""
    tau = 0.5 * (o00 + o11)
    m00 = o00 - tau
    d2 = m00 * m00 + o01 * o10
    x = np.sqrt(np.abs(d2))
    pos = d2 > 0
    ch = np.where(pos, np.cosh(x), np.cos(x))
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        sh = np.where(x < 1e-8, 1.0 + d2 / 6.0, np.where(pos, np.sinh(x), np.sin(x)) / x)
    e = np.exp(tau)
    return e * (ch + sh * m00), e * sh * o01, e * sh * o10, e * (ch - sh * m00)


def test_trimmed_expm2_is_bitwise_expm2():
    rng = np.random.default_rng(3)
    for sign, scale in ((1.0, 1.0), (-1.0, 1.0), (0.0, 1.0), (0.0, 1e-9), (-1.0, 1e-9)):
        # all d2 > 0, all < 0, mixed; scale 1e-9: entries with x < 1e-8 (the series branch)
        o00 = rng.normal(size=500) * 0.3 * scale
        o01 = rng.uniform(0.1, 1.0, 500) * scale
        o10 = (sign * rng.uniform(0.1, 4.0, 500) if sign else rng.normal(size=500) * 3) * scale
        for o11 in (-o00, rng.normal(size=500)):  # traceless (tau = 0) and not
            for a, b in zip(core.expm2(o00, o01, o10, o11), _reference_expm2(o00, o01, o10, o11)):
                assert np.array_equal(a, b)


def test_hill_eigs_direct_stebz_is_bitwise_scipy_eigh_tridiagonal():
    """``_hill_eigs`` calls LAPACK stebz as ``scipy.linalg.eigh_tridiagonal(select="i")`` does:
    the same eigenvalues to the last bit as through scipy's wrapper."""
    from scipy.linalg import eigh_tridiagonal

    from slidercrank.floquet import hill

    q = np.array([0.0, 0.7, 19.7, 59.2, 240.0])
    for R, size in ((1, 3), (6, 24), (20, 40)):
        a, b = hill._hill_eigs(q, R, size)
        k = np.arange(size)
        for i, qi in enumerate(q):
            for diag, first, sqrt2, col, bcol in (((2.0 * k) ** 2, None, True, a[i, 0::2], None),
                                                  ((2.0 * k + 1) ** 2, +1, False, a[i, 1::2], None),
                                                  ((2.0 * k + 2) ** 2, None, False, None, b[i, 2::2]),
                                                  ((2.0 * k + 1) ** 2, -1, False, None, b[i, 1::2])):
                want = (col if col is not None else bcol)
                if want.size == 0:
                    continue
                d = diag.copy()
                if first is not None:
                    d[0] += first * qi
                e = np.full(size - 1, qi)
                if sqrt2:
                    e[0] *= np.sqrt(2.0)
                ref = eigh_tridiagonal(d, e, eigvals_only=True, select="i",
                                       select_range=(0, want.size - 1))
                assert np.array_equal(want, ref)


def test_blocked_second_order_steps_are_bitwise_the_step_loop(monkeypatch):
    """Small batches of second-order systems form a block of step exponentials at once: the
    same monodromy, bit for bit, as the step-by-step loop (uniform, graded, per-point ends)."""
    K = np.array([[3.0, 0.4], [0.4, 7.0]])
    s = np.array([0.5, 1.0, 2.0])[:, None, None]

    def A(t):
        t = np.asarray(t)
        Kt = s * K * (1 + 0.3 * np.cos(t))[..., None, None]
        out = np.zeros(Kt.shape[:-2] + (4, 4))
        out[..., :2, 2:] = np.eye(2)
        out[..., 2:, :2] = -Kt
        return out
    t0 = np.array([0.0, 0.2, 0.5])
    runs = [dict(t0=0.0, t1=2 * PI, steps=96), dict(t0=0.0, t1=PI, steps=64, graded=True),
            dict(t0=t0, t1=t0 + 2.0, steps=40, graded=True)]
    for kw in runs:
        new = core.monodromy(A, exponential="second_order", **kw)
        monkeypatch.setattr(core, "_SECOND_ORDER_BLOCKED", 0)
        ref = core.monodromy(A, exponential="second_order", **kw)
        monkeypatch.undo()
        assert new.shape == (3, 4, 4) and np.array_equal(new, ref), kw


def test_vector_t_coefficients_give_bitwise_the_pointwise_calls():
    """A 2 x 2 coefficient flagged ``_vector_t`` is called once per block of steps with an
    array of angles: the same monodromy, bit for bit, as calling it angle by angle."""
    from slidercrank.rod import mathieu

    SS, ZZ = np.meshgrid(np.linspace(0.02, 0.4, 9), np.linspace(0.0, 2.0, 4))
    cases = [(mathieu._modal_A(1, SS, ZZ), 0.0, PI, 64, False),
             (mathieu._modal_A(2, SS, ZZ, eta=np.full(SS.shape, 0.05)), 0.0, 2 * PI, 80, False),
             (mathieu._modal_A(1, SS, ZZ, eta=np.full(SS.shape, 0.1)), 0.2 + 0 * SS, 1.9 + SS, 30,
              True),
             (mathieu._modal_A(1, 0.11, 1.0), 0.0, PI, 256, False)]
    for A, t0, t1, steps, graded in cases:
        assert A._vector_t
        shape = np.broadcast_shapes(np.shape(t0), np.shape(t1), SS.shape if np.ndim(A(0.0)[2]) else ())
        new = core.monodromy(A, t0, t1, steps, graded=graded, shape=shape)
        ref = core.monodromy(lambda t: A(t), t0, t1, steps, graded=graded, shape=shape)
        assert np.array_equal(new, ref)


def test_trimmed_expm2_signals_overflow_like_expm2():
    """A huge stiffness overflows the cosh of the reference form even where the cos is used;
    expm2, which skips the unused branch, raises the same FloatingPointError under
    ``over="raise"``."""
    x = np.full(3, 1e4)
    args = (np.zeros(3), x, -x, np.zeros(3))           # d2 = -1e8 < 0: the cos branch
    for f in (_reference_expm2, core.expm2):
        with np.errstate(over="raise"):
            with pytest.raises(FloatingPointError):
                f(*args)
