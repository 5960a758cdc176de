"""Labelled diagrams of the two models of the book, drawn to scale with matplotlib.

* :func:`slider_crank_diagram`: Neubauer's linkage: crank O–A (length r, angle θ from head-end dead
  centre), connecting rod A–B (length L, angle φ with the line of stroke), piston at B, the rod
  frame (x from A to B, y across) and the rod's transverse deflection w (exaggerated).
* :func:`pendulum_diagram`: Ansari & Khan's equivalent system: the lumped piston mass M_p on a
  spring k (and damper C) moving by x along the line of stroke, the rod as a pendulum of length l
  carrying M_c, swinging by φ from the vertical, the piston force F(t).

Both return a :class:`matplotlib.figure.Figure` (glue it with
:func:`slidercrank.presentation.glue.glue_figure`) and reject bad geometry with ``ValueError``.
"""
from __future__ import annotations

import numpy as np

from .._validate import flag
from .plotting import COLORS, OKABE_ITO

__all__ = ["slider_crank_diagram", "pendulum_diagram"]

_INK = "#1a1a1a"


def _real(value, what: str) -> float:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ValueError(f"{what} must be a real number, got {value!r}")
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"{what} must be finite, got {value!r}")
    return value


def _new_axes(ax, size):
    import matplotlib.pyplot as plt
    from matplotlib.axes import Axes

    if ax is None:
        fig, ax = plt.subplots(figsize=size)
    elif not isinstance(ax, Axes):
        raise ValueError(f"ax must be a matplotlib Axes or None, got {type(ax).__name__}")
    else:
        fig = ax.figure
    ax.set_aspect("equal")
    ax.axis("off")
    return fig, ax


def _arc(ax, centre, radius, a0, a1, label, label_radius=None, color=_INK):
    t = np.linspace(a0, a1, 40)
    ax.plot(centre[0] + radius * np.cos(t), centre[1] + radius * np.sin(t), color=color, lw=1.0)
    tip = np.array([centre[0] + radius * np.cos(a1), centre[1] + radius * np.sin(a1)])
    d = np.sign(a1 - a0) * np.array([-np.sin(a1), np.cos(a1)]) * radius * 0.12
    ax.annotate("", xy=tip, xytext=tip - d, arrowprops=dict(arrowstyle="-|>", color=color, lw=1.0,
                                                            shrinkA=0, shrinkB=0))
    rl = label_radius if label_radius is not None else radius * 1.3
    am = 0.5 * (a0 + a1)
    ax.text(centre[0] + rl * np.cos(am), centre[1] + rl * np.sin(am), label, ha="center", va="center",
            fontsize=12, color=color)


def _ground(ax, x0, x1, y, below=True, n=None):
    ax.plot([x0, x1], [y, y], color=_INK, lw=1.2)
    n = n or max(int((x1 - x0) / 0.08), 3)
    h = 0.07 * (-1 if below else 1)
    for xi in np.linspace(x0, x1, n)[:-1]:
        ax.plot([xi, xi + 0.06], [y, y + h], color=_INK, lw=0.7)


def slider_crank_diagram(r: float = 1.0, L: float = 3.0, theta_deg: float = 55.0, deflection: float = 0.15,
                         ax=None):
    """Draw the slider-crank with its symbols (θ, φ, r, L, x, y, w) and return the figure.

    Parameters
    ----------
    r, L : float
        Crank and rod lengths (any consistent unit; only r/L matters for the drawing), 0 < r < L.
    theta_deg : float
        Crank angle θ shown, in degrees, strictly between 0 and 180 (so that φ is visible).
    deflection : float
        Midspan transverse deflection w drawn on the rod, as a fraction of L, 0 <= w/L <= 0.3
        (exaggerated for visibility; 0 draws the rigid rod only).
    ax : matplotlib.axes.Axes, optional
        Axes to draw on (default: a new figure).

    Returns
    -------
    matplotlib.figure.Figure
    """
    r = _real(r, "r")
    L = _real(L, "L")
    th = _real(theta_deg, "theta_deg")
    dfl = _real(deflection, "deflection")
    if r <= 0:
        raise ValueError(f"r must be > 0, got {r!r}")
    if L <= r:
        raise ValueError(f"L must be > r (a rod shorter than the crank cannot reach the line of stroke), "
                         f"got r={r!r}, L={L!r}")
    if not 0.0 < th < 180.0:
        raise ValueError(f"theta_deg must lie strictly between 0 and 180, got {th!r}")
    if not 0.0 <= dfl <= 0.3:
        raise ValueError(f"deflection must lie in [0, 0.3] (a fraction of L), got {dfl!r}")
    fig, ax = _new_axes(ax, (7.5, 3.6))
    s = 1.0 / r                          # draw with r = 1
    Ld = L * s
    t = np.radians(th)
    phi = np.arcsin(np.sin(t) / Ld)
    O = np.array([0.0, 0.0])
    A = np.array([np.cos(t), np.sin(t)])
    B = np.array([np.cos(t) + Ld * np.cos(phi), 0.0])
    ex = (B - A) / Ld                    # rod frame: x from A to B
    ey = np.array([-ex[1], ex[0]])       # y across the rod, to its left

    # line of stroke, crank circle, ground at O
    ax.plot([-1.4, B[0] + 1.2], [0, 0], color="#9a9a9a", lw=0.8, ls="-.", zorder=0)
    c = np.linspace(0, 2 * np.pi, 200)
    ax.plot(np.cos(c), np.sin(c), color="#b0b0b0", lw=0.8, ls=":", zorder=0)
    _ground(ax, -0.25, 0.25, -0.22)
    ax.plot([0, -0.12, 0.12, 0], [0, -0.22, -0.22, 0], color=_INK, lw=1.0)
    # cylinder walls and piston
    pw, ph = 0.55, 0.42
    for yy in (ph / 2 + 0.03, -ph / 2 - 0.03):
        ax.plot([B[0] - 0.9, B[0] + 1.1], [yy, yy], color=_INK, lw=1.2)
    _ground(ax, B[0] - 0.9, B[0] + 1.1, ph / 2 + 0.03, below=False)
    _ground(ax, B[0] - 0.9, B[0] + 1.1, -ph / 2 - 0.03, below=True)
    from matplotlib.patches import Rectangle

    ax.add_patch(Rectangle((B[0] - pw / 2, -ph / 2), pw, ph, facecolor="#dcdcdc", edgecolor=_INK, lw=1.2,
                           zorder=2))
    ax.text(B[0] + 0.05, -ph / 2 - 0.35, r"piston ($M_4$)", ha="center", va="top", fontsize=9)
    # crank and rigid rod
    ax.plot(*zip(O, A), color=COLORS["computed"], lw=3.0, solid_capstyle="round", zorder=3)
    ax.plot(*zip(A, B), color=_INK, lw=2.2, zorder=3, alpha=0.45 if dfl > 0 else 1.0)
    if dfl > 0:
        xi = np.linspace(0, 1, 60)
        bent = A[None, :] + np.outer(xi * Ld, ex) + np.outer(dfl * Ld * np.sin(np.pi * xi), ey)
        ax.plot(bent[:, 0], bent[:, 1], color=OKABE_ITO["vermillion"], lw=2.0, zorder=4,
                label="deflected rod")
        mid = A + 0.5 * Ld * ex
        tipw = mid + dfl * Ld * ey
        ax.annotate("", xy=tipw, xytext=mid, arrowprops=dict(arrowstyle="<->", color=OKABE_ITO["vermillion"],
                                                             lw=1.0, shrinkA=0, shrinkB=0), zorder=5)
        ax.text(*(mid + 0.55 * dfl * Ld * ey + 0.12 * ex), r"$w(x, t)$", color=OKABE_ITO["vermillion"],
                fontsize=11, ha="left", va="center")
    for P, name, off in ((O, "O", (-0.18, 0.12)), (A, "A", (-0.05, 0.16)), (B, "B", (0.0, 0.3))):
        ax.plot(*P, "o", ms=6, mfc="white", mec=_INK, zorder=6)
        ax.text(P[0] + off[0], P[1] + off[1], name, fontsize=12, ha="center", va="center", weight="bold")
    # lengths
    ax.text(*(0.5 * A + 0.16 * np.array([-np.sin(t), np.cos(t)])), r"$r$", fontsize=12, color=COLORS["computed"],
            ha="center", va="center")
    ax.text(*(A + 0.3 * Ld * ex - 0.2 * ey), r"$L$", fontsize=12, ha="center", va="center")
    # angles
    _arc(ax, O, 0.42, 0.0, t, r"$\theta$")
    _arc(ax, B, 0.9, np.pi, np.pi - phi, r"$\phi$", label_radius=1.15)
    _arc(ax, O, 1.15, t + 0.35, t + 0.95, r"$\omega$", label_radius=1.35)
    # rod frame at A
    for vec, name in ((ex, "x"), (ey, "y")):
        ax.annotate("", xy=A + 0.5 * vec, xytext=A, arrowprops=dict(arrowstyle="-|>", color=OKABE_ITO["bluish_green"],
                                                                     lw=1.3, shrinkA=0, shrinkB=0), zorder=5)
        ax.text(*(A + 0.64 * vec), f"${name}$", color=OKABE_ITO["bluish_green"], fontsize=12, ha="center",
                va="center")
    # piston travel
    ax.annotate("", xy=(B[0], -0.95), xytext=(0, -0.95), arrowprops=dict(arrowstyle="-|>", color=_INK, lw=0.9))
    ax.text(B[0] / 2, -1.08, r"$X_B$", fontsize=12, ha="center", va="top")
    ax.text(-1.35, 0.08, "line of stroke", fontsize=8, color="#6b6b6b", ha="left", va="bottom")
    ax.set_xlim(-1.5, B[0] + 1.3)
    ax.set_ylim(-1.3, max(1.45, A[1] + 0.8))
    return fig


def _spring(ax, x0, x1, y, n=7, amp=0.09):
    xs = np.linspace(x0, x1, 2 * n + 3)
    ys = np.full_like(xs, y)
    ys[1:-1:2] += amp
    ys[2:-1:2] -= amp
    ys[1], ys[-2] = y, y
    ax.plot(xs, ys, color=_INK, lw=1.1)


def pendulum_diagram(l: float = 1.6, phi_deg: float = 25.0, x: float = 0.35, damper: bool = True, ax=None):
    """Draw Ansari & Khan's pendulum-on-a-spring model with its symbols and return the figure.

    Parameters
    ----------
    l : float
        Pendulum (rod) length drawn, in units of the piston block's width, 0.5 <= l <= 4.
    phi_deg : float
        Pendulum angle φ from the downward vertical, in degrees, 5 <= abs(φ) <= 60.
    x : float
        Piston displacement drawn, in the same unit as l, 0 < x <= 1.
    damper : bool
        Draw the damper C beside the spring.
    ax : matplotlib.axes.Axes, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    l = _real(l, "l")
    p = _real(phi_deg, "phi_deg")
    x = _real(x, "x")
    if not 0.5 <= l <= 4.0:
        raise ValueError(f"l must lie in [0.5, 4] (block widths), got {l!r}")
    if not 5.0 <= abs(p) <= 60.0:
        raise ValueError(f"phi_deg must satisfy 5 <= |phi_deg| <= 60, got {p!r}")
    if not 0.0 < x <= 1.0:
        raise ValueError(f"x must lie in (0, 1], got {x!r}")
    damper = flag("damper", damper)
    from matplotlib.patches import Circle, Rectangle

    fig, ax = _new_axes(ax, (6.0, 4.2))
    wall, x_eq = 0.0, 2.2                 # wall position and the piston's rest position (block centre)
    xc = x_eq + x
    bw, bh = 1.0, 0.55
    y0 = 0.0
    # wall and floor
    ax.plot([wall, wall], [-0.45, bh / 2 + 0.02], color=_INK, lw=1.5)
    for yy in np.linspace(-0.4, bh / 2, 7):
        ax.plot([wall, wall - 0.08], [yy, yy - 0.08], color=_INK, lw=0.7)
    _ground(ax, wall, xc + 1.5, bh / 2 + 0.02, below=False)   # the guide the piston slides along
    # spring (upper) and damper (lower)
    ys, yd = (0.15, -0.15) if damper else (0.0, None)
    _spring(ax, wall, xc - bw / 2, ys)
    ax.text(wall + 0.3 * (xc - bw / 2 - wall), ys - 0.2 if damper else ys - 0.25, r"$k$", fontsize=12,
            ha="center", va="center")
    if damper:
        xm = (wall + xc - bw / 2) / 2
        ax.plot([wall, xm - 0.05], [yd, yd], color=_INK, lw=1.1)
        ax.plot([xm - 0.05, xm - 0.05], [yd - 0.08, yd + 0.08], color=_INK, lw=1.1)
        ax.plot([xm - 0.2, xm + 0.25, xm + 0.25, xm - 0.2], [yd + 0.11, yd + 0.11, yd - 0.11, yd - 0.11],
                color=_INK, lw=1.1)
        ax.plot([xm + 0.25, xc - bw / 2], [yd, yd], color=_INK, lw=1.1)
        ax.text(xm + 0.02, yd - 0.2, r"$C$", fontsize=12, ha="center", va="top")
    ax.add_patch(Rectangle((xc - bw / 2, y0 - bh / 2), bw, bh, facecolor="#dcdcdc", edgecolor=_INK, lw=1.2,
                           zorder=2))
    ax.text(xc, y0 + 0.1, r"$M_p$", fontsize=11, ha="center", va="center", zorder=3)
    # displacement x from the rest position
    ax.plot([x_eq, x_eq], [0.35, 0.95], color="#8c8c8c", lw=0.8, ls="--")
    ax.plot([xc, xc], [0.35, 0.95], color="#8c8c8c", lw=0.8, ls="--")
    ax.annotate("", xy=(xc, 0.85), xytext=(x_eq, 0.85), arrowprops=dict(arrowstyle="-|>", color=_INK, lw=1.0,
                                                                        shrinkA=0, shrinkB=0))
    ax.text((x_eq + xc) / 2, 0.92, r"$x$", fontsize=12, ha="center", va="bottom")
    # piston force
    ax.annotate("", xy=(xc + bw / 2, 0.0), xytext=(xc + bw / 2 + 0.7, 0.0),
                arrowprops=dict(arrowstyle="-|>", color=OKABE_ITO["vermillion"], lw=1.6))
    ax.text(xc + bw / 2 + 0.75, 0.06, r"$F(t)$", color=OKABE_ITO["vermillion"], fontsize=11, va="bottom")
    # pendulum from the piston pin
    pin = np.array([xc, y0 - 0.05])
    ph = np.radians(p)
    bob = pin + l * np.array([np.sin(ph), -np.cos(ph)])
    ax.plot([pin[0], pin[0]], [pin[1], pin[1] - l * 1.05], color="#8c8c8c", lw=0.8, ls="--", zorder=1)
    ax.plot(*zip(pin, bob), color=COLORS["computed"], lw=2.4, zorder=3)
    ax.add_patch(Circle(bob, 0.16, facecolor=COLORS["computed"], edgecolor=_INK, zorder=4))
    ax.text(bob[0] + 0.25, bob[1] - 0.05, r"$M_c$", fontsize=11, va="center")
    ax.plot(*pin, "o", ms=5, mfc="white", mec=_INK, zorder=5)
    _arc(ax, pin, 0.4 * l, -np.pi / 2, -np.pi / 2 + ph, r"$\phi$", label_radius=0.3 * l)
    ax.text(*(pin + 0.62 * l * np.array([np.sin(ph), -np.cos(ph)]) + 0.2 * np.array([np.cos(ph), np.sin(ph)])),
            r"$l$", fontsize=12, ha="center", va="center", color=COLORS["computed"])
    ax.annotate("", xy=(xc + 1.4, y0 - 0.9), xytext=(xc + 1.4, y0 - 0.4),
                arrowprops=dict(arrowstyle="-|>", color="#6b6b6b", lw=1.0))
    ax.text(xc + 1.5, y0 - 0.65, r"$g$", fontsize=11, va="center", color="#6b6b6b")
    ax.set_xlim(wall - 0.3, xc + 2.0)
    ax.set_ylim(min(bob[1], -l) - 0.6, 1.25)
    return fig
