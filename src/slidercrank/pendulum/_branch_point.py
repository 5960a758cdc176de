"""Branch points of the full-period forced orbits (private kernel of
:func:`slidercrank.pendulum.bifurcation.locate_branch_point`).

At a fold of a family of orbits the Jacobian ``E = [M - I | dG/dw]`` (4 x 5) of the
full-period residual ``G(y0, w) = Phi_2pi(y0) - y0`` keeps rank 4 and the family turns back in
``w``; at a branch point E has rank 3: two families cross and ``w`` passes through it
monotonically along each.  Both make ``det(M - I)`` change sign.  The tilted orbits of eqs (4)
are reversible (``y(pi - tau) = D y(tau)``, ``D = diag(1, 1, -1, -1)``: the equations are
invariant under ``tau -> pi - tau`` with the velocities reversed), and families of reversible
orbits branch generically where a multiplier pair meets at +1 without a fold.  The fold's
augmented system (``G = 0`` and the bordered ``det``) is singular at such a point, so its Newton
steps do not settle; the regular system here is

    G(y0, w) + beta psi = 0,    g_1(y0, w) = g_2(y0, w) = 0

in ``(y0, w, beta)`` (six equations), ``g`` from the bordered matrix
``[[E S, psi], [C^T, 0]]`` (``S`` the scaling, ``psi`` and ``C`` the left and the two right
singular vectors of the smallest singular values at the guess): ``g = 0`` exactly where E has
rank 3, ``beta`` = 0 at a branch point of G itself (the unfolding parameter of the
Moore-Spence-type system).  Units: those of the model.
"""
from __future__ import annotations

import numpy as np

from . import _flow

__all__ = []


def jacobian(model, y0, w, F0, n):
    """``(G, E)``: the full-period residual and ``E = [M - I | dG/dw]``."""
    Y = _flow.flow(model, y0, w, F0, n)[-1]
    S = Y[4:].reshape(4, 6)
    return Y[:4] - y0, np.column_stack((S[:, :4] - np.eye(4), S[:, 4]))


def rank_ratio(E, sc):
    """``sigma_4 / sigma_1`` of the column-scaled ``E``: 0 at a branch point, of order one at a
    fold or a regular orbit."""
    s = np.linalg.svd(E * sc, compute_uv=False)
    return float(s[-1] / s[0])


def _g(E, psi, C, sc):
    B = np.zeros((6, 6))
    B[:4, :5], B[:4, 5], B[4:, :5] = E * sc, psi, C.T
    rhs = np.zeros((6, 2))
    rhs[4:] = np.eye(2)
    return np.linalg.solve(B, rhs)[5]


def solve(model, y0, w, F0, n, sc, tol=1e-12, maxiter=40):
    """Newton on the branch-point system from ``(y0, w)``.

    Returns
    -------
    (z, beta, iterations, null, g)
        ``z = (y0, w)`` at the point, the unfolding parameter, the Newton iterations, the
        kernel of ``M - I`` there (unit vector) and ``max |g|`` there.

    Raises
    ------
    RuntimeError
        If Newton does not converge (the message names the residuals).
    """
    z = np.concatenate((y0, [w])).astype(float)
    _, E = jacobian(model, z[:4], z[4], F0, n)
    U, _, Vt = np.linalg.svd(E * sc)
    psi, C = U[:, -1], Vt[-2:].T
    beta = 0.0
    R = g = np.full(2, np.nan)
    for it in range(1, maxiter + 1):
        R, E = jacobian(model, z[:4], z[4], F0, n)
        g = _g(E, psi, C, sc)
        grad = np.empty((2, 5))
        for i in range(5):
            e = np.zeros(5)
            e[i] = 1e-6 * sc[i]
            gp = _g(jacobian(model, z[:4] + e[:4], z[4] + e[4], F0, n)[1], psi, C, sc)
            gm = _g(jacobian(model, z[:4] - e[:4], z[4] - e[4], F0, n)[1], psi, C, sc)
            grad[:, i] = (gp - gm) / (2 * e[i])
        J = np.zeros((6, 6))
        J[:4, :5], J[:4, 5], J[4:, :5] = E, psi, grad
        d = np.linalg.solve(J, -np.concatenate((R + beta * psi, g)))
        z, beta = z + d[:5], beta + d[5]
        if not np.all(np.isfinite(z)):
            break
        if (abs(d[4]) < tol * abs(z[4]) and np.max(np.abs(d[:4]) / sc[:4]) < 1e-8
                and np.max(np.abs(R)) < 1e-9 * sc[:4].max()):
            _, E = jacobian(model, z[:4], z[4], F0, n)
            null = np.linalg.svd(E[:, :4])[2][-1]
            return (z, float(beta), it, null / np.linalg.norm(null),
                    float(np.max(np.abs(_g(E, psi, C, sc)))))
    raise RuntimeError(f"branch-point Newton did not converge in {maxiter} iterations "
                       f"(|G| = {np.max(np.abs(R)):.3g}, |g| = {np.max(np.abs(g)):.3g})")
