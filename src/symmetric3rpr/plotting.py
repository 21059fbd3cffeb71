r"""Every figure of the paper, drawn from the package.

This module only draws what the mathematical modules return
(:mod:`~symmetric3rpr.kinematics`, :mod:`~symmetric3rpr.singularities`,
:mod:`~symmetric3rpr.cusps`, :mod:`~symmetric3rpr.surfaces`,
:mod:`~symmetric3rpr.assembly_modes`, :mod:`~symmetric3rpr.planning`); it
samples parameters and never re-derives an equation.

Two layers:

* axes-level helpers ``draw_*`` draw on a given :class:`matplotlib.axes.Axes`
  and never create a figure (the live widgets reuse them);
* ``fig_*`` functions, one per figure of the paper in the paper's order, each
  return a new :class:`matplotlib.figure.Figure`.

Colour code of the paper: :math:`\Sigma_1` and :math:`S_1` blue,
:math:`\Sigma_2` and :math:`S_2` red, characteristic curves green.
"""

from __future__ import annotations

import io
import re

import numpy as np
from matplotlib import animation
from matplotlib.figure import Figure

from ._validation import finite_scalar, last_axis
from .cusps import bifurcation_values_grid, cusp_angles, cusp_points
from .kinematics import Manipulator

__all__ = [
    "PaperFigure",
    "S1_COLOR",
    "S2_COLOR",
    "CHARACTERISTIC_COLOR",
    "draw_manipulator",
    "draw_deltoid",
    "draw_slice",
    "draw_nu_section",
    "draw_assembly_modes",
    "draw_path",
    "fig_manipulator",
    "fig_glide_reflection",
    "fig_deltoid",
    "fig_critical_surfaces",
    "fig_slices",
    "fig_bifurcation_values",
    "fig_nu_section",
    "fig_assembly_modes",
    "fig_goal_pose",
    "fig_path",
    "animate_plan",
    "goal_pose_values",
    "animation_html",
    "fit_to_poses",
]

# The paper's colour code.
S1_COLOR = "tab:blue"  # Sigma_1, S_1, the curve C
S2_COLOR = "tab:red"  # Sigma_2, S_2
CHARACTERISTIC_COLOR = "tab:green"  # characteristic curves (Section V)
CUSP_COLOR = "black"
BASE_COLOR = "0.35"
PLATFORM_COLOR = "tab:orange"
LEG_COLOR = "0.15"
# Fig. 7: green beta_1, yellow beta_2, red beta_3 (Section IV).
BIFURCATION_COLORS = ("tab:green", "gold", "tab:red")
# Fig. 9: labels of the two aspects (the paper prints them in red and green).
ASPECT_LABEL_COLORS = {1: "tab:red", -1: "darkgreen"}

WIDTH = 6.5  # inches: every figure is about this wide
GOAL_POSE = (np.pi / 4, 1.1, 0.4)  # Section V, Fig. 10
DRAWING_POSE = (0.8, 1.2, 0.3)  # Figs. 1 and 2: platform clear of the base
_BIFURCATION_TICK = 3


# --------------------------------------------------------------------- inputs
def _manipulator(m):
    if m is None:
        from . import paper_example

        return paper_example()
    if not isinstance(m, Manipulator):
        raise ValueError(f"m must be a Manipulator or None, got {type(m).__name__}")
    return m


def _pose(pose):
    p = last_axis("pose", pose, 3)
    if p.shape != (3,):
        raise ValueError(f"pose must be one triple (psi, r, g), got shape {p.shape}")
    return float(p[0]), float(p[1]), float(p[2])


def _axes(ax):
    if not hasattr(ax, "plot") or not hasattr(ax, "figure"):
        raise ValueError(f"ax must be a matplotlib Axes, got {type(ax).__name__}")
    return ax


class PaperFigure(Figure):
    """A :class:`matplotlib.figure.Figure` that shows itself in Jupyter with no pyplot backend.

    The figures of this module are not created through :mod:`matplotlib.pyplot`
    (no global state, nothing to close, no figure shown twice), so no backend
    registers a display hook for them; ``_repr_png_`` is that hook. Where the
    inline backend is active its own formatter takes precedence.
    """

    def _repr_png_(self):
        buf = io.BytesIO()
        self.savefig(buf, format="png", dpi=110)
        return buf.getvalue()


def _new_figure(height, width=WIDTH, **kwargs):
    """A figure not attached to pyplot (no global state, no leak in loops)."""
    return PaperFigure(figsize=(width, height), **kwargs)


def _few_ticks(ax, n=4):
    """At most n ticks on every axis of a 3D axes (small panels stay legible)."""
    from matplotlib.ticker import MaxNLocator

    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(n))


def _nice_axes(ax, xlabel, ylabel, *, equal=True):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if equal:
        ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, lw=0.4, alpha=0.4)


# ------------------------------------------------------------ Figs. 1, 2, 10
def draw_manipulator(ax, m, pose, *, color=None, label_points=True, alpha=1.0, base=True,
                     fontsize=10, mathtext=True):
    r"""Draw the manipulator at a pose: base :math:`A_1A_2A_3`, platform :math:`B_1B_2B_3`, legs.

    The platform is :meth:`Manipulator.platform` (the glide reflection of
    Section II applied to the base, equations (1)-(3)); leg :math:`i` joins
    :math:`A_i` to :math:`B_i` and has length :math:`\rho_i` (equations (4)-(6)).
    Used by Figs. 1, 2 and 10 and by :func:`animate_plan`.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Drawn on; no figure is created (fast enough for live widgets).
    m : Manipulator
    pose : array_like, shape (3,)
        :math:`(\psi, r, g)`.
    color : color, optional
        Platform colour (default orange).
    label_points : bool
        Write :math:`A_i` and :math:`B_i` next to the vertices.
    alpha : float
        Opacity of everything drawn, in [0, 1].
    base : bool
        Draw the base triangle (False to overlay a second platform).
    fontsize : float
    mathtext : bool
        Vertex names as mathtext (:math:`A_1`) or as plain unicode (A₁, faster
        to redraw: used by animations and widgets).

    Returns
    -------
    dict
        The artists: ``"base"``, ``"platform"`` (filled polygons), ``"legs"``
        (one Line2D for the three legs), ``"joints"`` and ``"labels"`` (list).

    Raises
    ------
    ValueError
        If ``m`` is not a Manipulator, ``pose`` is not a finite triple or
        ``alpha`` is outside [0, 1].
    """
    ax = _axes(ax)
    if not isinstance(m, Manipulator):
        raise ValueError(f"m must be a Manipulator, got {type(m).__name__}")
    psi, r, g = _pose(pose)
    alpha = finite_scalar("alpha", alpha)
    if not 0.0 <= alpha <= 1.0:
        raise ValueError(f"alpha must be in [0, 1], got {alpha}")
    color = PLATFORM_COLOR if color is None else color
    A = m.base
    B = m.platform(psi, r, g)
    out = {"labels": []}
    if base:
        (out["base"],) = ax.fill(A[:, 0], A[:, 1], fc="0.85", ec=BASE_COLOR, lw=1.5, alpha=alpha,
                                 zorder=2)
    else:
        out["base"] = None
    (out["platform"],) = ax.fill(B[:, 0], B[:, 1], fc=color, ec="k", lw=1.2, alpha=0.55 * alpha,
                                 zorder=3)
    legs = np.full((9, 2), np.nan)
    legs[0::3], legs[1::3] = A, B
    (out["legs"],) = ax.plot(legs[:, 0], legs[:, 1], color=LEG_COLOR, lw=2.2, alpha=alpha,
                             solid_capstyle="round", zorder=4)
    joints = np.concatenate([A, B])
    (out["joints"],) = ax.plot(joints[:, 0], joints[:, 1], "o", ms=4.5, mfc="white", mec="k",
                               alpha=alpha, zorder=5)
    if label_points:
        centre_a, centre_b = A.mean(axis=0), B.mean(axis=0)
        scale = 0.09 * max(np.ptp(np.concatenate([A, B]), axis=0).max(), 1e-9)
        for name, pts, centre in (("A", A, centre_a), ("B", B, centre_b)):
            for i, p in enumerate(pts):
                away = p - centre
                away = away / max(np.hypot(*away), 1e-12)
                q = p + scale * away
                text = f"${name}_{i + 1}$" if mathtext else name + "\u2081\u2082\u2083"[i]
                out["labels"].append(
                    ax.text(q[0], q[1], text, ha="center", va="center",
                            fontsize=fontsize, alpha=alpha, zorder=6)
                )
    return out


def _dimension(ax, p, q, text, offset=(0.0, 0.0), *, color="0.1", text_offset=(0.0, 0.0),
               fontsize=11):
    """A dimension line with arrows at both ends between p and q, shifted by offset."""
    p = np.asarray(p, float) + offset
    q = np.asarray(q, float) + offset
    ax.annotate("", xy=q, xytext=p,
                arrowprops={"arrowstyle": "<|-|>", "color": color, "lw": 1.0,
                            "shrinkA": 0, "shrinkB": 0, "mutation_scale": 9})
    mid = 0.5 * (p + q) + text_offset
    return ax.text(mid[0], mid[1], text, ha="center", va="center", fontsize=fontsize, color=color,
                   bbox={"fc": "white", "ec": "none", "pad": 0.5, "alpha": 0.8})


def _triangle_dimensions(ax, origin, u, m, sign, off, color="0.1", say_d_zero=True):
    """Mark b, d, h on a triangle with vertex 1 at origin, side 12 along u (unit)."""
    v = sign * np.array([-u[1], u[0]])  # towards vertex 3
    p1 = origin
    p2 = origin + m.b * u
    foot = origin + m.d * u
    p3 = foot + abs(m.h) * v
    ax.plot(*np.stack([foot, p3]).T, ls=":", color=color, lw=1)
    _dimension(ax, p1, p2, "$b$", -off * v, color=color)
    if abs(m.d) > 1e-3 * m.b:
        ax.plot(*np.stack([p1, foot]).T, ls=":", color=color, lw=1)
        _dimension(ax, p1, foot, "$d$", 0.5 * off * v, color=color, text_offset=0.6 * off * v)
    elif say_d_zero:  # A_3 right above A_1: the dimension d has length zero
        q = p1 - 1.3 * off * u + 0.5 * abs(m.h) * v
        ax.text(q[0], q[1], "$d = 0$", ha="right", va="center", fontsize=10, color=color)
    _dimension(ax, foot, p3, "$h$", 0.0 * v, color=color, text_offset=0.6 * off * u)


def fig_manipulator(m=None, pose=None):
    r"""Fig. 1: a symmetric 3-RPR manipulator, with :math:`b, d, h` marked.

    The base has :math:`A_1 = (0, 0)`, :math:`A_2 = (b, 0)`, :math:`A_3 = (d, h)`;
    the platform has :math:`B_2 = (b, 0)`, :math:`B_3 = (d, -h)` in its own frame
    (Section II), so it is the mirror image of the base. The dimensions are
    marked on both triangles.

    Parameters
    ----------
    m : Manipulator, optional
        Default: the paper's example :math:`b = 1, d = 0, h = 1`.
    pose : array_like, shape (3,), optional
        :math:`(\psi, r, g)`; default :math:`(0.8, 1.2, 0.3)`, where the
        platform stands clear of the base.

    Returns
    -------
    matplotlib.figure.Figure
    """
    m = _manipulator(m)
    pose = DRAWING_POSE if pose is None else _pose(pose)
    fig = _new_figure(5.2, layout="constrained")
    ax = fig.add_subplot()
    draw_manipulator(ax, m, pose, label_points=True)
    B = m.platform(*pose)
    size = max(np.ptp(np.concatenate([m.base, B]), axis=0).max(), 1e-9)
    off = 0.07 * size
    _triangle_dimensions(ax, m.base[0], np.array([1.0, 0.0]), m, np.sign(m.h), off)
    u = (B[1] - B[0]) / m.b
    _triangle_dimensions(ax, B[0], u, m, -np.sign(m.h), off, say_d_zero=False)
    ax.set_title(f"A symmetric 3-R$\\underline{{P}}$R manipulator ({_params(m)})", fontsize=11)
    _nice_axes(ax, "$x$", "$y$")
    ax.margins(x=0.12, y=0.14)
    return fig


def _axis_delta(psi, r, half_length, centre):
    r"""Two ends of a segment of :math:`\Delta: x\cos\psi + y\sin\psi = r` around a point."""
    n = np.array([np.cos(psi), np.sin(psi)])
    t = np.array([-n[1], n[0]])
    foot = r * n
    s0 = float(np.dot(centre - foot, t))
    return foot + (s0 - half_length) * t, foot + (s0 + half_length) * t


def _draw_glide(ax, m, pose, *, show_reflected=True, show_r=True, show_psi=False, values=False):
    """The axis Delta, the mirror image A'_i and the translation 2g (Figs. 2 and 10)."""
    psi, r, g = pose
    A = m.base
    mirror = m.platform(psi, r, 0.0)  # g = 0: the reflection in Delta alone
    B = m.platform(psi, r, g)
    pts = np.concatenate([A, B, mirror])
    size = max(np.ptp(pts, axis=0).max(), 1e-9)
    n = np.array([np.cos(psi), np.sin(psi)])
    t = np.array([-n[1], n[0]])
    foot = r * n
    p, q = _axis_delta(psi, r, 0.75 * size, 0.5 * (pts.mean(axis=0) + foot))
    (line,) = ax.plot([p[0], q[0]], [p[1], q[1]], "--", color="tab:purple", lw=1.3, zorder=1)
    tip = q - 0.04 * size * t
    ax.text(*(tip + 0.05 * size * n), r"$\Delta$", color="tab:purple", fontsize=12, ha="center",
            va="center")
    if show_reflected:
        ax.fill(mirror[:, 0], mirror[:, 1], fc="none", ec="0.45", ls=(0, (3, 2)), lw=1.0, zorder=2)
        centre = mirror.mean(axis=0)
        for i, pt in enumerate(mirror):
            away = pt - centre
            away /= max(np.hypot(*away), 1e-12)
            q2 = pt + 0.07 * size * away
            ax.text(q2[0], q2[1], f"$A'_{i + 1}$", fontsize=9, color="0.35", ha="center",
                    va="center")
    else:
        ax.plot(*mirror[0], "o", ms=4, mfc="white", mec="tab:purple", zorder=5)
        q2 = mirror[0] + 0.06 * size * n
        ax.text(q2[0], q2[1], "$A'_1$", fontsize=9, color="tab:purple", ha="center", va="center")
    # The translation 2g(-sin psi, cos psi) carries A'_1 to B_1.
    ax.annotate("", xy=B[0], xytext=mirror[0],
                arrowprops={"arrowstyle": "-|>", "color": "tab:purple", "lw": 1.4,
                            "shrinkA": 0, "shrinkB": 0})
    side = n * np.sign(r if r else 1.0)
    mid = 0.5 * (B[0] + mirror[0]) + 0.05 * size * side
    ax.text(mid[0], mid[1], f"$2g$, $g = {g:.3g}$" if values else "$2g$", color="tab:purple",
            fontsize=11, ha="left" if side[0] > 0 else "right", va="bottom" if side[1] > 0 else "top")
    if show_psi:
        # The angle psi between the first axis and the normal of Delta, at A_1.
        rad = 0.16 * size
        th = np.linspace(0.0, psi, 30)
        ax.plot(rad * np.cos(th), rad * np.sin(th), color="tab:purple", lw=0.9)
        ax.plot([0.0, 1.4 * rad], [0.0, 0.0], color="tab:purple", lw=0.9)
        where = 1.25 * rad * np.array([np.cos(psi / 2), np.sin(psi / 2)])
        ax.text(where[0], where[1], f"$\\psi = {np.degrees(psi):.3g}^\\circ$", color="tab:purple",
                fontsize=10, ha="left", va="center")
    if show_r:
        # The normal from A_1 to Delta, of length r, with its right angle.
        ax.plot([0.0, foot[0]], [0.0, foot[1]], color="tab:purple", lw=1.0)
        e = 0.035 * size
        sq = np.stack([foot - e * n, foot - e * n + e * t, foot + e * t])
        ax.plot(sq[:, 0], sq[:, 1], color="tab:purple", lw=0.8)
        mid = 0.62 * foot - 0.05 * size * t
        ax.text(mid[0], mid[1], f"$r = {r:.3g}$" if values else "$r$", color="tab:purple",
                fontsize=11, ha="right" if t[0] > 0 else "left", va="center")
    return line


def fig_glide_reflection(m=None, pose=None):
    r"""Fig. 2: the glide reflection sending :math:`A_1A_2A_3` to :math:`B_1B_2B_3`.

    The reflection in the axis :math:`\Delta: x\cos\psi + y\sin\psi - r = 0`
    sends :math:`A_i` to :math:`A'_i`; the translation
    :math:`2g(-\sin\psi, \cos\psi)` along :math:`\Delta` then sends
    :math:`A'_i` to :math:`B_i` (Section II). Drawn with
    :meth:`Manipulator.platform` at :math:`g = 0` and at :math:`g`.

    Parameters
    ----------
    m : Manipulator, optional
    pose : array_like, shape (3,), optional
        Default :math:`(0.8, 1.2, 0.3)`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    m = _manipulator(m)
    pose = DRAWING_POSE if pose is None else _pose(pose)
    fig = _new_figure(5.6, layout="constrained")
    ax = fig.add_subplot()
    draw_manipulator(ax, m, pose)
    _draw_glide(ax, m, pose)
    ax.set_title(
        f"Glide reflection $(\\psi, r, g) = ({np.degrees(pose[0]):.0f}^\\circ, {pose[1]:g}, {pose[2]:g})$",
        fontsize=11)
    _nice_axes(ax, "$x$", "$y$")
    ax.margins(x=0.08, y=0.1)
    return fig


# ------------------------------------------------------------------- Fig. 3
def _circumcircle(points):
    """Centre and radius of the circle through three points (a drawing aid)."""
    (ax_, ay), (bx, by), (cx, cy) = points
    dd = 2.0 * (ax_ * (by - cy) + bx * (cy - ay) + cx * (ay - by))
    if abs(dd) < 1e-14:
        return None
    sa, sb, sc = ax_ * ax_ + ay * ay, bx * bx + by * by, cx * cx + cy * cy
    ux = (sa * (by - cy) + sb * (cy - ay) + sc * (ay - by)) / dd
    uy = (sa * (cx - bx) + sb * (ax_ - cx) + sc * (bx - ax_)) / dd
    centre = np.array([ux, uy])
    return centre, float(np.hypot(*(points[0] - centre)))


def _arc_midpoints(m):
    r"""Points of :math:`C` midway (in :math:`\psi`) between consecutive cusps: arcs 1, 2, 3.

    Convention of Section V (:func:`symmetric3rpr.assembly_modes.arc_midpoints`):
    arc :math:`k` is the image of :math:`\Gamma` for :math:`\psi` between cusp
    :math:`k` and cusp :math:`k + 1` (cusp 4 = cusp 1 + :math:`\pi`).
    """
    from .assembly_modes import arc_midpoints

    return arc_midpoints(m)[1]


def _arc_label_points(m, distance, avoid=None):
    """Where to write the arc numbers: off each arc, along its outward normal.

    At the middle of the arc, unless ``avoid`` (points, e.g. a path) comes
    within ``2 * distance`` of it: then at the sample of the arc, between 20 %
    and 80 % of its parameter range, nearest the middle and clear of ``avoid``.
    """
    from .assembly_modes import arc_midpoints, deltoid_center

    _, mids, normals = arc_midpoints(m)
    where = mids + distance * normals
    if avoid is None or len(avoid) == 0:
        return mids, where
    avoid = np.asarray(avoid, float).reshape(-1, 2)
    avoid = avoid[:: max(1, len(avoid) // 400)]

    def clearance(p):
        return np.hypot(p[..., None, 0] - avoid[:, 0], p[..., None, 1] - avoid[:, 1]).min(axis=-1)

    psi = cusp_angles(m)
    nxt = np.append(psi[1:], psi[0] + np.pi)
    centre = deltoid_center(m)
    for k in range(3):
        if clearance(where[k]) >= 2.0 * distance:
            continue
        frac = np.linspace(0.2, 0.8, 13)
        ang = psi[k] + frac * (nxt[k] - psi[k])
        pts = m.deltas(ang, m.critical_r(ang))
        eps = 1e-4 * (nxt[k] - psi[k])
        tangent = m.deltas(ang + eps, m.critical_r(ang + eps)) - m.deltas(ang - eps, m.critical_r(ang - eps))
        normal = np.stack([-tangent[:, 1], tangent[:, 0]], axis=-1)
        normal /= np.maximum(np.hypot(normal[:, 0], normal[:, 1]), 1e-300)[:, None]
        flip = np.sum((pts - centre) * normal, axis=-1) < 0
        normal[flip] *= -1.0
        cand = pts + distance * normal
        clear = clearance(cand)
        ok = clear >= 2.0 * distance
        # The clear candidate nearest the middle of the arc, else the clearest one.
        best = int(np.argmin(np.where(ok, np.abs(frac - 0.5), np.inf))) if ok.any() else int(np.argmax(clear))
        mids[k], where[k] = pts[best], cand[best]
    return mids, where


def draw_deltoid(ax, m, *, show_cusps=True, show_circle=False, arc_labels=False, n=301,
                 color=None, label=None, lw=1.8):
    r"""Draw the curve :math:`C` in the :math:`(\delta_2, \delta_3)` plane (Fig. 3).

    :math:`C = \Phi(\Gamma)` is the base of the cylinder :math:`S_1`
    (parameterisation (12), jacobian curve (11)); its three cusps are at the
    angles of equation (14).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    m : Manipulator
    show_cusps : bool
        Mark the three cusps (:func:`symmetric3rpr.cusps.cusp_points`).
    show_circle : bool
        Draw the circle through the three cusps (for the paper's example the
        deltoid is a hypocycloid inscribed in the circle of centre
        :math:`(1/4, 1/4)` and radius :math:`\sqrt{9/8}`).
    arc_labels : bool
        Number the arcs 1, 2, 3 (Section V's convention).
    n : int
        Number of samples of :meth:`Manipulator.deltoid`.
    color, label, lw :
        Style of the curve (default blue, the colour of :math:`S_1`).

    Returns
    -------
    dict
        ``"curve"`` (the Line2D, data = ``m.deltoid(n)``), ``"cusps"``,
        ``"circle"`` and ``"arc_labels"`` (None or list of artists).
    """
    ax = _axes(ax)
    if not isinstance(m, Manipulator):
        raise ValueError(f"m must be a Manipulator, got {type(m).__name__}")
    pts = m.deltoid(n)
    color = S1_COLOR if color is None else color
    (curve,) = ax.plot(pts[:, 0], pts[:, 1], color=color, lw=lw, label=label, zorder=3)
    curve.set_gid("deltoid")
    out = {"curve": curve, "cusps": None, "circle": None, "arc_labels": None}
    cusps = cusp_points(m)
    size = max(np.ptp(pts, axis=0).max(), 1e-9)
    if show_cusps:
        (out["cusps"],) = ax.plot(cusps[:, 0], cusps[:, 1], "o", color=CUSP_COLOR, ms=5, zorder=4,
                                  label="cusps")
    if show_circle:
        cc = _circumcircle(cusps)
        if cc is not None:
            centre, radius = cc
            th = np.linspace(0.0, 2.0 * np.pi, 200)
            (out["circle"],) = ax.plot(centre[0] + radius * np.cos(th), centre[1] + radius * np.sin(th),
                                       color="0.5", lw=0.9, ls="--", zorder=2,
                                       label="circle through the cusps")
            ax.plot(*centre, "+", color="0.5", ms=7)
    if arc_labels:
        _, where = _arc_label_points(m, 0.07 * size)
        out["arc_labels"] = [
            ax.text(x, y, str(k + 1), ha="center", va="center", fontsize=11, color=color,
                    fontweight="bold", zorder=6)
            for k, (x, y) in enumerate(where)
        ]
    return out


def fig_deltoid(m=None, *, show_circle=True):
    r"""Fig. 3: the curve :math:`C` in the :math:`(\delta_2, \delta_3)` plane.

    For the paper's example (:math:`b = 1, d = 0, h = 1`) it is a hypocycloid
    with three cusps inscribed in the circle of centre :math:`(1/4, 1/4)` and
    radius :math:`\sqrt{9/8}` (Section III-C), the cusps at
    :math:`\psi = -5\pi/12, -\pi/12, \pi/4` (equation (14)).

    Returns
    -------
    matplotlib.figure.Figure
    """
    m = _manipulator(m)
    fig = _new_figure(5.6, layout="constrained")
    ax = fig.add_subplot()
    draw_deltoid(ax, m, show_cusps=True, show_circle=show_circle, arc_labels=True, label="$C$")
    _nice_axes(ax, r"$\delta_2$", r"$\delta_3$")
    ax.legend(loc="best", fontsize=9, framealpha=0.9)
    ax.set_title(f"The curve $C$ ({_params(m)})", fontsize=11)
    return fig


def _params(m):
    return f"$b={m.b:g},\\ d={m.d:g},\\ h={m.h:g}$"


# ------------------------------------------------------------------- Fig. 4
def fig_critical_surfaces(m=None, *, g_max=1.0, n_psi=91, n_g=9):
    r"""Fig. 4: the critical surfaces :math:`\Sigma_1` (blue) and :math:`\Sigma_2` (red), in 3D.

    In the workspace :math:`(\psi, r, g)`, :math:`\Sigma_1` is the cylinder
    :math:`r = r_\Gamma(\psi)` over the jacobian curve (11)
    (:func:`symmetric3rpr.surfaces.sigma1`) and :math:`\Sigma_2` is the plane
    :math:`g = 0`. The three black lines are the lines of cusps
    :math:`(\psi_\mathrm{cusp}, r_\mathrm{cusp}, g)`
    (:func:`symmetric3rpr.surfaces.cusp_lines`, equation (14)).

    Parameters
    ----------
    m : Manipulator, optional
    g_max : float
        The drawn range is :math:`-g_\max \le g \le g_\max`.
    n_psi, n_g : int
        Sampling of the surfaces.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from .surfaces import cusp_lines, sigma1

    m = _manipulator(m)
    g_max = finite_scalar("g_max", g_max)
    if g_max <= 0:
        raise ValueError(f"g_max must be positive, got {g_max}")
    fig = _new_figure(4.2)
    fig.subplots_adjust(left=-0.06, right=0.96, bottom=-0.03, top=1.02)
    ax = fig.add_subplot(projection="3d")
    psi = np.linspace(-np.pi / 2, np.pi / 2, n_psi)
    g = np.linspace(-g_max, g_max, n_g)
    P, G = np.meshgrid(psi, g)
    s1 = sigma1(m, P, G)
    ax.plot_surface(s1[..., 0], s1[..., 1], s1[..., 2], color=S1_COLOR, alpha=0.6, lw=0.15,
                    edgecolor="navy", rstride=2, cstride=2, shade=True)
    r_all = s1[..., 1]
    r_lo, r_hi = float(r_all.min()), float(r_all.max())
    pad = 0.25 * (r_hi - r_lo)
    R = np.linspace(r_lo - pad, r_hi + pad, 9)
    PP, RR = np.meshgrid(psi, R)
    ax.plot_surface(PP, RR, 0.0 * PP, color=S2_COLOR, alpha=0.35, lw=0.2, edgecolor="darkred",
                    rstride=2, cstride=6, shade=False)
    lines = cusp_lines(m, np.linspace(-g_max, g_max, 2))
    for ln in lines:
        ax.plot(ln[:, 0], ln[:, 1], ln[:, 2], color=CUSP_COLOR, lw=2.4, zorder=10)
    ax.set_xlabel(r"$\psi$")
    ax.set_ylabel(r"$r$")
    ax.set_zlabel(r"$g$")
    ax.set_xticks([-np.pi / 2, -np.pi / 4, 0, np.pi / 4, np.pi / 2],
                  [r"$-\frac{\pi}{2}$", r"$-\frac{\pi}{4}$", "0", r"$\frac{\pi}{4}$", r"$\frac{\pi}{2}$"])
    ax.view_init(elev=22, azim=-58)
    ax.set_proj_type("ortho")
    ax.set_box_aspect((1.6, 1.0, 0.8), zoom=1.15)
    fig.suptitle(r"$\Sigma_1$ (blue), $\Sigma_2$ (red) and the lines of cusps (black)", fontsize=10,
                 y=0.97)
    return fig


# -------------------------------------------------------------- Figs. 5, 6
def _slice_cusps(m, rho1_sq):
    r"""Cusps of the slice :math:`\rho_1^2 = c`: points of the half-lines of cusps at that level."""
    from .surfaces import cusp_half_lines

    radii = m.critical_r(cusp_angles(m))
    g2 = rho1_sq / 4.0 - radii * radii
    keep = g2 > 0  # c > beta_k: at c = beta_k the origin of the half-line is not a cusp
    pts = []
    for k in np.flatnonzero(keep):
        pts.append(cusp_half_lines(m, np.sqrt(g2[k]))[k, 0])
    return np.array(pts).reshape(-1, 3)


def draw_slice(ax, m, rho1_sq, *, n=1201, legend=True):
    r"""Draw :math:`S_1` (blue) and :math:`S_2` (red) cut at :math:`\rho_1^2 = c` (Figs. 5 and 6).

    The curves are :func:`symmetric3rpr.surfaces.s1_slice` and
    :func:`~symmetric3rpr.surfaces.s2_slice` in the :math:`(\rho_2^2, \rho_3^2)`
    plane; the cusps of the slice are the points of the half-lines of cusps
    (:func:`~symmetric3rpr.surfaces.cusp_half_lines`) at this level, one for each
    bifurcation value :math:`\beta_k < c` (Section IV).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    m : Manipulator
    rho1_sq : float
        The level :math:`c \ge 0`.
    n : int
        Samples per curve.
    legend : bool

    Returns
    -------
    int
        The number of cusps drawn (equal to ``m.cusp_count(c)``).
    """
    from .surfaces import s1_slice, s2_slice

    ax = _axes(ax)
    if not isinstance(m, Manipulator):
        raise ValueError(f"m must be a Manipulator, got {type(m).__name__}")
    c = finite_scalar("rho1_sq", rho1_sq)
    s1 = s1_slice(m, c, n)
    s2 = s2_slice(m, c, n)
    ax.plot(s2[:, 0], s2[:, 1], color=S2_COLOR, lw=1.8, label="$S_2$")
    ax.plot(s1[:, 0], s1[:, 1], color=S1_COLOR, lw=1.8, label="$S_1$")
    cusps = _slice_cusps(m, c)
    if len(cusps):
        ax.plot(cusps[:, 1], cusps[:, 2], "o", color=CUSP_COLOR, ms=5, zorder=5, label="cusps")
    ax.set_xlabel(r"$\rho_2^2$")
    ax.set_ylabel(r"$\rho_3^2$")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, lw=0.4, alpha=0.4)
    if legend:
        ax.legend(loc="upper right", fontsize=8, framealpha=0.9)
    return len(cusps)


def _draw_slice_3d(ax, m, c, n_psi=121, n_s=16):
    """S1 and S2 in the joint space, for rho1^2 <= c (left panels of Figs. 5 and 6)."""
    from .surfaces import cusp_half_lines, s1_points, s2_points

    psi = np.linspace(-np.pi / 2, np.pi / 2, n_psi)
    # S1, parameterised by (psi, g): rho1^2 = 4(r_Gamma^2 + g^2) <= c.
    r = m.critical_r(psi)
    with np.errstate(invalid="ignore"):
        g_top = np.sqrt(c / 4.0 - r * r)
    s = np.linspace(0.0, 1.0, n_s)
    P, S = np.meshgrid(psi, s)
    G = np.where(np.isnan(g_top), 0.0, g_top) * S
    pts = s1_points(m, P, G)
    pts[:, np.isnan(g_top)] = np.nan
    # Drawn with rho_1^2 vertical, so that the cut is the top face.
    ax.plot_surface(pts[..., 1], pts[..., 2], pts[..., 0], color=S1_COLOR, alpha=0.7, lw=0,
                    rstride=1, cstride=1, shade=True)
    # S2, parameterised by (psi, r) with g = 0: rho1^2 = 4 r^2 <= c.
    Rr = np.linspace(-1.0, 1.0, 2 * n_s) * np.sqrt(c) / 2.0
    P2, R2 = np.meshgrid(psi, Rr)
    q = s2_points(m, P2, R2)
    ax.plot_surface(q[..., 1], q[..., 2], q[..., 0], color=S2_COLOR, alpha=0.3, lw=0,
                    rstride=1, cstride=1, shade=True)
    # Half-lines of cusps, from their origins up to the cut.
    radii = m.critical_r(cusp_angles(m))
    for k in range(3):
        g2 = c / 4.0 - radii[k] ** 2
        if g2 > 0:
            ln = cusp_half_lines(m, np.linspace(0.0, np.sqrt(g2), 12))[k]
            ax.plot(ln[:, 1], ln[:, 2], ln[:, 0], color=CUSP_COLOR, lw=2.0, zorder=10)
    ax.set_xlabel(r"$\rho_2^2$", labelpad=-4)
    ax.set_ylabel(r"$\rho_3^2$", labelpad=-4)
    ax.tick_params(labelsize=7, pad=-2)
    ax.tick_params(axis="z", pad=0)
    _few_ticks(ax, 3)
    ax.view_init(elev=28, azim=-52)
    ax.set_box_aspect(None, zoom=0.86)


def fig_slices(m=None, rho1_sq=1.0):
    r"""Figs. 5 (:math:`c = 1`) and 6 (:math:`c = 4`): :math:`S_1` (blue) and :math:`S_2` (red) cut at :math:`\rho_1^2 = c`.

    Left: the surfaces in the joint space :math:`(\rho_1^2, \rho_2^2, \rho_3^2)`
    up to the cut, :math:`S_1` parameterised by :math:`(\psi, g)`
    (:func:`symmetric3rpr.surfaces.s1_points`), :math:`S_2` by
    :math:`(\psi, r)` (:func:`~symmetric3rpr.surfaces.s2_points`, equations
    (15)-(17)), with the half-lines of cusps in black. Right: the cut curves in
    the :math:`(\rho_2^2, \rho_3^2)` plane (:func:`draw_slice`).

    Parameters
    ----------
    m : Manipulator, optional
    rho1_sq : float
        The level :math:`c > 0`.

    Returns
    -------
    matplotlib.figure.Figure
        Two axes: a 3D one and a planar one.
    """
    m = _manipulator(m)
    c = finite_scalar("rho1_sq", rho1_sq)
    if c <= 0:
        raise ValueError(f"rho1_sq must be positive (a slice of the joint space), got {c}")
    fig = _new_figure(3.7, width=WIDTH + 0.5)
    fig.subplots_adjust(left=0.0, right=0.98, bottom=0.13, top=0.92, wspace=0.12)
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    _draw_slice_3d(ax3, m, c)
    ax2 = fig.add_subplot(1, 2, 2)
    count = draw_slice(ax2, m, c)
    ax2.set_title(f"cut at $\\rho_1^2 = {c:g}$: {count} cusp{'s' if count != 1 else ''}", fontsize=10)
    ax3.set_title(rf"$S_1$, $S_2$ for $\rho_1^2 \leq {c:g}$ ($\rho_1^2$ vertical)", fontsize=10)
    return fig


# ------------------------------------------------------------------- Fig. 7
def fig_bifurcation_values(b=1.0, *, d_range=(-0.5, 1.5), h_range=(0.25, 2.0), n=61, z_max=10.0):
    r"""Fig. 7: the bifurcation values :math:`\beta_1 \le \beta_2 \le \beta_3` as functions of :math:`(h, d)`.

    :math:`\beta_k = 4 r_\mathrm{cusp}^2` are the :math:`\rho_1^2` of the
    origins of the half-lines of cusps (Section IV; equations (11) and (14)),
    :func:`symmetric3rpr.cusps.bifurcation_values` evaluated on a grid. Green
    :math:`\beta_1`, yellow :math:`\beta_2`, red :math:`\beta_3`. (a) over the
    whole range; (b) detail of :math:`\beta_1, \beta_2` for :math:`0 \le d \le b`.

    Parameters
    ----------
    b : float
        Fixed base length (the paper takes :math:`b = 1`).
    d_range, h_range : (float, float)
        Ranges of (a); :math:`h` must not cross 0.
    n : int
        Grid size per axis.
    z_max : float, optional
        Upper limit of the vertical axis of (a) (values above are not drawn);
        None for the 95th percentile of :math:`\beta_3`.

    Returns
    -------
    matplotlib.figure.Figure
        Two 3D axes, (a) and (b).
    """
    b = finite_scalar("b", b)
    if b <= 0:
        raise ValueError(f"b must be positive, got {b}")
    d_lo, d_hi = (finite_scalar("d_range", v) for v in d_range)
    h_lo, h_hi = (finite_scalar("h_range", v) for v in h_range)
    if not (d_lo < d_hi and h_lo < h_hi):
        raise ValueError("d_range and h_range must be increasing pairs")
    if h_lo <= 0 < h_hi or h_lo < 0 <= h_hi:
        raise ValueError("h_range must not contain 0 (h = 0 makes the base flat)")
    if not isinstance(n, (int, np.integer)) or n < 4:
        raise ValueError(f"n must be an integer >= 4, got {n!r}")
    fig = _new_figure(3.9, width=WIDTH + 0.5)
    fig.subplots_adjust(left=0.04, right=0.96, bottom=0.1, top=0.93, wspace=0.12)
    H, D = np.meshgrid(np.linspace(h_lo, h_hi, n), np.linspace(d_lo, d_hi, n))
    beta = bifurcation_values_grid(b, D, H)
    if z_max is None:
        z_max = float(np.nanpercentile(beta[..., 2], 95))
    z_max = finite_scalar("z_max", z_max)
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    for k in range(3):
        z = np.where(beta[..., k] <= z_max, beta[..., k], np.nan)
        ax.plot_surface(H, D, z, color=BIFURCATION_COLORS[k], alpha=0.75, lw=0.1, edgecolor="0.3",
                        rstride=3, cstride=3, shade=True)
    ax.set_zlim(0.0, z_max)
    ax.set_title(f"(a) $b = {b:g}$", fontsize=10)
    # (b): detail of beta_1 and beta_2 for 0 <= d <= b.
    axb = fig.add_subplot(1, 2, 2, projection="3d")
    H2, D2 = np.meshgrid(np.linspace(h_lo, h_hi, n), np.linspace(0.0, b, n))
    beta2 = bifurcation_values_grid(b, D2, H2)
    for k in range(2):
        axb.plot_surface(H2, D2, beta2[..., k], color=BIFURCATION_COLORS[k], alpha=0.85, lw=0.15,
                         edgecolor="0.3", rstride=3, cstride=3, shade=True)
    axb.set_title(f"(b) $\\beta_1, \\beta_2$ for $0 \\leq d \\leq {b:g}$", fontsize=10)
    for a in (ax, axb):
        a.set_xlabel("$h$", labelpad=-2)
        a.set_ylabel("$d$", labelpad=-2)
        a.set_zlabel(r"$\rho_1^2$", labelpad=-2)
        a.tick_params(labelsize=7, pad=0)
        _few_ticks(a, 5)
        a.view_init(elev=24, azim=-130)
        a.set_box_aspect(None, zoom=0.9)
    from matplotlib.patches import Patch

    fig.legend(handles=[Patch(color=c_, label=rf"$\beta_{k + 1}$") for k, c_ in enumerate(BIFURCATION_COLORS)],
               loc="lower center", ncols=3, fontsize=9, frameon=False)
    return fig


# ------------------------------------------------------------- Figs. 8, 11
def _outer_label_point(inner, outer, avoid=None):
    """A point between two curves, where they are farthest apart (for the label 0).

    Candidates closer than a tenth of the drawing to a point of ``avoid``
    (e.g. a path drawn over the section) are not used, when others remain.
    """
    inner = inner[np.all(np.isfinite(inner), axis=1)]
    outer = outer[np.all(np.isfinite(outer), axis=1)]
    if len(inner) == 0 or len(outer) == 0:
        return None
    outer = outer[:: max(1, len(outer) // 240)]
    inner = inner[:: max(1, len(inner) // 240)]
    dist = np.hypot(outer[:, None, 0] - inner[None, :, 0], outer[:, None, 1] - inner[None, :, 1])
    nearest = dist.argmin(axis=1)
    gap = dist[np.arange(len(outer)), nearest]
    mids = 0.5 * (outer + inner[nearest])
    if avoid is not None and len(avoid):
        avoid = np.asarray(avoid, float).reshape(-1, 2)
        avoid = avoid[:: max(1, len(avoid) // 400)]
        size = np.ptp(outer, axis=0).max()
        clearance = np.hypot(mids[:, None, 0] - avoid[None, :, 0], mids[:, None, 1] - avoid[None, :, 1])
        near = clearance.min(axis=1) < 0.1 * size
        if not near.all():
            gap = np.where(near, -np.inf, gap)
    return mids[int(gap.argmax())]


def draw_nu_section(ax, m, nu, *, labels=True, n=1201, legend=True, avoid=None):
    r"""Draw the section :math:`\nu = \rho_1^2 + \rho_2^2 + \rho_3^2 = k` in the :math:`(\delta_2, \delta_3)` plane (Fig. 8).

    From :func:`symmetric3rpr.surfaces.nu_section`: the section of :math:`S_2`
    (red), the part of the deltoid :math:`C` inside the joint space, which is
    the section of :math:`S_1` (blue), and the rest of :math:`C` (dotted
    grey). The arcs of :math:`C` are numbered 1, 2, 3 and the region between
    :math:`C` and :math:`S_2` is labelled 0 (Section V).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    m : Manipulator
    nu : float
        The level :math:`k \ge 0`.
    labels : bool
        Write the arc numbers and the label 0.
    n : int
        Samples per curve.
    legend : bool
    avoid : array_like, shape (K, 2), optional
        Points (e.g. a path) the labels should keep clear of.

    Returns
    -------
    NuSection
        What was drawn (:class:`symmetric3rpr.surfaces.NuSection`).
    """
    from .surfaces import nu_section

    ax = _axes(ax)
    if not isinstance(m, Manipulator):
        raise ValueError(f"m must be a Manipulator, got {type(m).__name__}")
    sec = nu_section(m, nu, n)
    ax.plot(sec.deltoid[:, 0], sec.deltoid[:, 1], ls=":", color="0.55", lw=1.0, zorder=2,
            label="$C$ outside the joint space" if np.isnan(sec.s1).any() else None)
    (s2_line,) = ax.plot(sec.s2[:, 0], sec.s2[:, 1], color=S2_COLOR, lw=1.8, label="$S_2$", zorder=3)
    s2_line.set_gid("s2")
    (s1_line,) = ax.plot(sec.s1[:, 0], sec.s1[:, 1], color=S1_COLOR, lw=1.8, label="$S_1$", zorder=4)
    s1_line.set_gid("s1")
    if labels:
        size = max(np.ptp(sec.deltoid, axis=0).max(), 1e-9)
        _, where = _arc_label_points(m, 0.07 * size, avoid)
        for k, (x, y) in enumerate(where):
            ax.text(x, y, str(k + 1), ha="center", va="center", fontsize=12, color=S1_COLOR,
                    fontweight="bold", zorder=6, gid=f"arc{k + 1}")
        zero = _outer_label_point(sec.deltoid, sec.s2, avoid)
        if zero is not None:
            ax.text(zero[0], zero[1], "0", ha="center", va="center", fontsize=12, color="k",
                    fontweight="bold", zorder=6, gid="region0")
    _nice_axes(ax, r"$\delta_2$", r"$\delta_3$")
    if legend:
        ax.legend(loc="upper right", fontsize=8, framealpha=0.9)
    return sec


def fig_nu_section(m=None, nu=8.0):
    r"""Fig. 8: the section :math:`\nu = 8` of the singular surfaces, with the labels 0-3.

    For large :math:`\nu` the section of :math:`S_2` is an oval around the
    deltoid :math:`C` (the section of :math:`S_1`); the arcs of :math:`C` are
    labelled 1, 2, 3 and the region between the two curves 0 (Section V).
    See :func:`draw_nu_section`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    m = _manipulator(m)
    fig = _new_figure(5.6, layout="constrained")
    ax = fig.add_subplot()
    sec = draw_nu_section(ax, m, nu)
    ax.set_title(f"The section $\\nu = {sec.nu:g}$ ({_params(m)})", fontsize=11)
    return fig


# ---------------------------------------------------------------- Fig. 9
PI_TICKS = (np.arange(9) * np.pi / 4,
            ["0", r"$\frac{\pi}{4}$", r"$\frac{\pi}{2}$", r"$\frac{3\pi}{4}$", r"$\pi$",
             r"$\frac{5\pi}{4}$", r"$\frac{3\pi}{2}$", r"$\frac{7\pi}{4}$", r"$2\pi$"])


def draw_assembly_modes(ax, m, g=0.4, *, n=721, legend=True, shade=True):
    r"""Draw the four sorts of assembly modes in the section :math:`g` = const of the workspace (Fig. 9).

    In the :math:`(\psi, r)` plane, :math:`\psi \in [0, 2\pi]`: the section of
    :math:`\Sigma_1`, the jacobian curve :math:`\Gamma` (equation (11), blue),
    separates the two aspects; the sections of the characteristic surfaces
    (:meth:`Manipulator.characteristic_r`, Section V, green) cut each aspect
    into regions of labels 0, 1, 2, 3. Each label is
    :meth:`Manipulator.assembly_mode_label` evaluated at the position given by
    :func:`symmetric3rpr.assembly_modes.psi_r_label_positions`, written in
    the colour of its aspect.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    m : Manipulator
    g : float
        The section; nonzero (:math:`g = 0` is :math:`\Sigma_2`, singular).
    n : int
        Samples in :math:`\psi`.
    legend, shade : bool
        Legend; light tint of the two aspects.

    Returns
    -------
    list of tuple (psi, r, label, aspect)
        The labels written.
    """
    from .assembly_modes import psi_r_label_positions

    ax = _axes(ax)
    if not isinstance(m, Manipulator):
        raise ValueError(f"m must be a Manipulator, got {type(m).__name__}")
    g = finite_scalar("g", g)
    if g == 0:
        raise ValueError("g must be nonzero: the section g = 0 is the singular surface Sigma_2")
    psi = np.linspace(0.0, 2.0 * np.pi, n)
    rg = m.critical_r(psi)
    chars = m.characteristic_r(psi)
    lo, hi = float(chars[:, 0].min()), float(chars[:, 1].max())
    pad = 0.25 * (hi - lo)
    lo, hi = lo - pad, hi + pad
    if shade:
        for a, b, step in ((rg, hi, 1.0), (lo, rg, -1.0)):  # above and below Gamma
            aspect = m.aspect(psi[0], rg[0] + step * pad, g)
            ax.fill_between(psi, a, b, color=ASPECT_LABEL_COLORS[int(aspect)], alpha=0.06, lw=0)
    (gamma,) = ax.plot(psi, rg, color=S1_COLOR, lw=2.0, label=r"$\Gamma$ (section of $\Sigma_1$)")
    gamma.set_gid("gamma")
    for j in range(2):
        (line,) = ax.plot(psi, chars[:, j], color=CHARACTERISTIC_COLOR, lw=1.6,
                          label="characteristic curves" if j == 0 else None)
        line.set_gid(f"characteristic{j}")
    written = []
    for p, r, _, _ in psi_r_label_positions(m, 0.0, 2.0 * np.pi):
        if g < 0:  # (psi, r, g) = (psi + pi, -r, -g): the same picture, turned
            p, r = np.mod(p + np.pi, 2.0 * np.pi), -r
        label = int(m.assembly_mode_label(p, r, g))
        aspect = int(m.aspect(p, r, g))
        ax.text(p, r, str(label), ha="center", va="center", fontsize=12, fontweight="bold",
                color=ASPECT_LABEL_COLORS[aspect], zorder=6,
                bbox={"fc": "white", "ec": "none", "pad": 0.6, "alpha": 0.75})
        written.append((float(p), float(r), label, aspect))
    ax.set_xlim(0.0, 2.0 * np.pi)
    ax.set_ylim(lo, hi)
    ax.set_xticks(*PI_TICKS)
    ax.set_xlabel(r"$\psi$")
    ax.set_ylabel(r"$r$")
    ax.grid(True, lw=0.4, alpha=0.4)
    if legend:
        from matplotlib.lines import Line2D

        handles = ax.get_legend_handles_labels()[0] + [
            Line2D([], [], ls="", marker="$0$", color=ASPECT_LABEL_COLORS[a], ms=7,
                   label=f"labels, aspect $\\det J {'>' if a > 0 else '<'} 0$")
            for a in (1, -1)
        ]
        ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncols=2,
                  fontsize=8, frameon=False)
    return written


def fig_assembly_modes(m=None, g=0.4):
    r"""Fig. 9: the four sorts of assembly modes in each aspect, in a section :math:`g` = const.

    See :func:`draw_assembly_modes`: :math:`\Gamma` (blue) separates the
    aspects, the characteristic curves (green, Section V) delimit the labels
    0-3 in each. The paper's figure is drawn for :math:`\psi \in [0, 2\pi]`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    m = _manipulator(m)
    fig = _new_figure(4.6, layout="constrained")
    ax = fig.add_subplot()
    draw_assembly_modes(ax, m, g)
    ax.set_title(f"Assembly modes in the section $g = {g:g}$ ({_params(m)})", fontsize=11)
    return fig


# --------------------------------------------------------------- Fig. 10
def goal_pose_values(m, pose):
    r"""The numbers printed in Fig. 10 for a pose, all computed.

    :math:`\rho_i` from equations (4)-(6), :math:`\nu = \sum\rho_i^2`,
    :math:`(\delta_2, \delta_3)` from equations (7)-(8), the label of Section V
    and the aspect.

    Returns
    -------
    dict
        ``rho`` (3,), ``nu``, ``delta`` (2,), ``label``, ``aspect``.
    """
    psi, r, g = _pose(pose)
    rho_sq = m.leg_lengths_squared(psi, r, g)
    return {
        "rho": np.sqrt(rho_sq),
        "nu": float(rho_sq.sum()),
        "delta": m.deltas(psi, r),
        "label": int(m.assembly_mode_label(psi, r, g)),
        "aspect": int(m.aspect(psi, r, g)),
    }


def fig_goal_pose(m=None, pose=GOAL_POSE):
    r"""Fig. 10: the goal position :math:`\psi = 45^\circ, r = 1.1, g = 0.4` with its values.

    The manipulator at the pose, the axis :math:`\Delta` with :math:`\psi`,
    :math:`r` and the translation :math:`2g`, each leg marked with its length
    :math:`\rho_i`, and the joint-space values the paper quotes
    (:math:`\rho_1 \approx 2.34`, :math:`\rho_2 = \rho_3 \approx 1.12`,
    :math:`\nu \approx 7.99`, :math:`\delta_2 = \delta_3 \approx -1.06`, label 0),
    computed by :func:`goal_pose_values`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    m = _manipulator(m)
    pose = _pose(pose)
    v = goal_pose_values(m, pose)
    fig = _new_figure(4.6, layout="constrained")
    ax, ax_text = fig.subplots(1, 2, width_ratios=(3.0, 1.3))
    draw_manipulator(ax, m, pose)
    _draw_glide(ax, m, pose, show_reflected=False, show_r=True, show_psi=True, values=True)
    A, B = m.base, m.platform(*pose)
    size = max(np.ptp(np.concatenate([A, B]), axis=0).max(), 1e-9)
    for i in range(3):
        mid = 0.5 * (A[i] + B[i])
        u = (B[i] - A[i]) / max(np.hypot(*(B[i] - A[i])), 1e-12)
        q = mid + 0.06 * size * np.array([u[1], -u[0]])
        ax.text(q[0], q[1], f"{v['rho'][i]:.2f}", fontsize=10, ha="center", va="center",
                color=LEG_COLOR, gid=f"rho{i + 1}",
                bbox={"fc": "lightyellow", "ec": "0.6", "pad": 1.5, "lw": 0.5})
    lines = [
        rf"$\rho_1 \approx {v['rho'][0]:.2f}$",
        rf"$\rho_2 \approx {v['rho'][1]:.2f}$, $\rho_3 \approx {v['rho'][2]:.2f}$",
        rf"$\nu \approx {v['nu']:.2f}$",
        rf"$\delta_2 \approx {v['delta'][0]:.2f}$, $\delta_3 \approx {v['delta'][1]:.2f}$",
        f"label {v['label']}, aspect {'+' if v['aspect'] > 0 else '-'}1",
    ]
    ax_text.axis("off")
    ax_text.text(0.0, 0.5, "\n".join(lines), transform=ax_text.transAxes, ha="left", va="center",
                 fontsize=9.5, gid="values", linespacing=1.8,
                 bbox={"fc": "white", "ec": "0.5", "pad": 5})
    _nice_axes(ax, "$x$", "$y$")
    ax.margins(x=0.06, y=0.1)
    psi, r, g = pose
    fig.suptitle(f"The goal position $\\psi = {np.degrees(psi):.3g}^\\circ$, $r = {r:g}$, $g = {g:g}$",
                 fontsize=11)
    return fig


# --------------------------------------------------------------- Fig. 11
def _plan(plan):
    if plan is None:
        from .planning import paper_example_plan

        return paper_example_plan()
    from .planning import PathPlan

    if not isinstance(plan, PathPlan):
        raise ValueError(f"plan must be a PathPlan (from symmetric3rpr.plan_path) or None, got "
                         f"{type(plan).__name__}")
    return plan


def draw_path(ax, plan, *, color="k", annotate=True):
    r"""Draw a plan's path in the :math:`(\delta_2, \delta_3)` plane, start and goal marked (Fig. 11).

    The path is :attr:`PathPlan.delta` (equations (7)-(8) along the plan of
    :func:`symmetric3rpr.plan_path`). Its first and last parts move along
    :math:`(1, 1, 1)` in the joint space, which keeps :math:`(\delta_2, \delta_3)`
    fixed: in this plane they are the start and goal points (Section V).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    plan : PathPlan
    color : color
    annotate : bool
        Write "Start" and "Goal" with their labels.

    Returns
    -------
    matplotlib.lines.Line2D
        The path (its data is ``plan.delta``).
    """
    ax = _axes(ax)
    from .planning import PathPlan

    if not isinstance(plan, PathPlan):
        raise ValueError(f"plan must be a PathPlan, got {type(plan).__name__}")
    delta = plan.delta
    (line,) = ax.plot(delta[:, 0], delta[:, 1], color=color, lw=1.6, zorder=7, label="path")
    line.set_gid("path")
    # Direction arrows halfway along each leg between waypoints.
    travel = np.flatnonzero(plan.travel)
    if len(travel) > 2:
        seg = delta[travel]
        length = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(seg, axis=0).T))])
        for frac in (0.25, 0.5, 0.75):
            i = int(np.searchsorted(length, frac * length[-1]))
            i = min(max(i, 1), len(seg) - 1)
            ax.annotate("", xy=seg[i], xytext=seg[i - 1],
                        arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.2,
                                    "mutation_scale": 14}, zorder=7)
    start, goal = delta[0], delta[-1]
    ax.plot(*start, "s", color="tab:purple", ms=7, zorder=8, gid="start")
    ax.plot(*goal, "*", color="tab:purple", ms=12, zorder=8, gid="goal")
    if annotate:
        # Put each name where it is farthest from every curve already drawn.
        drawn = np.concatenate([np.column_stack(ln.get_data()) for ln in ax.lines]).astype(float)
        drawn = drawn[np.all(np.isfinite(drawn), axis=1)]
        drawn = drawn[:: max(1, len(drawn) // 2000)]
        size = max(np.ptp(drawn, axis=0).max(), 1e-9)
        angles = np.linspace(0.0, 2.0 * np.pi, 16, endpoint=False)
        ring = 0.11 * size * np.stack([np.cos(angles), 0.6 * np.sin(angles)], axis=-1)
        for name, pt, lab in (("Start", start, plan.start_label), ("Goal", goal, plan.goal_label)):
            cand = pt + ring
            gap = np.hypot(cand[:, None, 0] - drawn[:, 0], cand[:, None, 1] - drawn[:, 1]).min(axis=1)
            q = cand[int(np.argmax(gap))]
            ax.annotate(f"{name} (label {lab})", xy=pt, xytext=q, fontsize=9, ha="center",
                        va="center", color="tab:purple", zorder=9, gid=name.lower() + "_text",
                        bbox={"fc": "white", "ec": "none", "pad": 1, "alpha": 0.85})
    return line


def fig_path(plan=None):
    r"""Fig. 11: a path from a start with label 3 to the goal, in the section :math:`\nu = 8`.

    The section of :func:`draw_nu_section` at the plan's working level, with
    the plan's path (:func:`draw_path`): from the start it rises along
    :math:`(1, 1, 1)` to :math:`\nu = 8`, leaves the deltoid through arc
    :math:`\ell = 3` only, goes to :math:`(\delta_2, \delta_3) \approx (-1.06, -1.06)`
    and comes down to the goal (Section V).

    Parameters
    ----------
    plan : PathPlan, optional
        Default :func:`symmetric3rpr.planning.paper_example_plan`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    plan = _plan(plan)
    m = plan.manipulator
    fig = _new_figure(5.6, layout="constrained")
    ax = fig.add_subplot()
    draw_nu_section(ax, m, plan.nu, avoid=plan.delta[plan.travel])
    draw_path(ax, plan)
    ax.set_title(f"A path from a start (label {plan.start_label}) to the goal (label {plan.goal_label}), "
                 f"$\\nu = {plan.nu:g}$", fontsize=11)
    return fig


# --------------------------------------------------------------- animation
def _svg_icon(body):
    """A 1em inline SVG icon (no font, no namespace URL needed inside HTML)."""
    return (f'<svg viewBox="0 0 16 16" width="1em" height="1em" fill="currentColor" '
            f'style="vertical-align:-0.125em">{body}</svg>')


# Inline SVG for the icons of matplotlib's jshtml player (font-awesome class -> icon): they
# draw the same in every browser, with no icon font and no glyph that a system font may lack.
_FA_ICONS = {
    "fa-minus": _svg_icon('<rect x="2" y="7" width="12" height="2"/>'),
    "fa-fast-backward": _svg_icon('<rect x="0.5" y="2" width="1.5" height="12"/>'
                                  '<polygon points="8.5,2 2,8 8.5,14"/><polygon points="15,2 8.5,8 15,14"/>'),
    "fa-step-backward": _svg_icon('<rect x="2" y="2" width="3" height="12"/><polygon points="14,2 5,8 14,14"/>'),
    "fa-play fa-flip-horizontal": _svg_icon('<polygon points="12,2 2,8 12,14"/>'),
    "fa-pause": _svg_icon('<rect x="3" y="2" width="3.5" height="12"/><rect x="9.5" y="2" width="3.5" height="12"/>'),
    "fa-play": _svg_icon('<polygon points="4,2 14,8 4,14"/>'),
    "fa-step-forward": _svg_icon('<polygon points="2,2 11,8 2,14"/><rect x="11" y="2" width="3" height="12"/>'),
    "fa-fast-forward": _svg_icon('<polygon points="1,2 7.5,8 1,14"/><polygon points="7.5,2 14,8 7.5,14"/>'
                                 '<rect x="14" y="2" width="1.5" height="12"/>'),
    "fa-plus": _svg_icon('<rect x="2" y="7" width="12" height="2"/><rect x="7" y="2" width="2" height="12"/>'),
}


def fit_to_poses(ax, m, poses, *, pad=0.1, labels=("$x$", "$y$")):
    r"""Fixed, equal-aspect limits of ``ax`` that hold the base and the platform at every pose.

    For animations: the view does not move while the manipulator does.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    m : Manipulator
    poses : array_like, shape (N, 3)
        Poses :math:`(\psi, r, g)` the manipulator goes through.
    pad : float
        Margin, as a fraction of the largest extent.
    labels : (str, str)
        Axis labels.
    """
    poses = np.asarray(poses, dtype=float).reshape(-1, 3)
    pts = np.concatenate([m.base, m.platform(poses[:, 0], poses[:, 1], poses[:, 2]).reshape(-1, 2)])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    margin = pad * (hi - lo).max()
    ax.set_xlim(lo[0] - margin, hi[0] + margin)
    ax.set_ylim(lo[1] - margin, hi[1] + margin)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])


def animation_html(anim):
    r"""The animation as a self-contained HTML player that works with no network.

    :meth:`matplotlib.animation.Animation.to_jshtml` links the font-awesome
    style sheet from a CDN for the icons of its buttons. This removes that
    ``<link>`` and replaces each ``<i class="fa ...">`` icon by an inline SVG
    drawing, so the player scrubs in any browser, offline, whatever its fonts.

    Parameters
    ----------
    anim : matplotlib.animation.Animation

    Returns
    -------
    str
        HTML (frames embedded as base64 images), with no ``http`` URL.
    """
    if not isinstance(anim, animation.Animation):
        raise ValueError(f"anim must be a matplotlib Animation, got {type(anim).__name__}")
    html = anim.to_jshtml()
    html = re.sub(r"<link[^>]*font-awesome[^>]*>", "", html, flags=re.S)

    def icon(match):
        classes = " ".join(c for c in match.group(1).split() if c != "fa")
        return f'<span aria-hidden="true">{_FA_ICONS.get(classes, "&#8226;")}</span>'

    html = re.sub(r'<i class="fa ([^"]*)"\s*>\s*</i>', icon, html)
    # Any remaining absolute URL would break offline reading: refuse rather than ship it.
    if re.search(r"https?://", html):
        raise RuntimeError("animation HTML still references a network URL")
    return html


def _update_manipulator(artists, m, pose):
    """Move the artists of :func:`draw_manipulator` to a new pose (no new artists)."""
    B = m.platform(*pose)
    A = m.base
    artists["platform"].set_xy(np.vstack([B, B[:1]]))
    legs = np.full((9, 2), np.nan)
    legs[0::3], legs[1::3] = A, B
    artists["legs"].set_data(legs[:, 0], legs[:, 1])
    joints = np.concatenate([A, B])
    artists["joints"].set_data(joints[:, 0], joints[:, 1])
    labels = artists["labels"]
    if len(labels) == 6:
        centre = B.mean(axis=0)
        scale = 0.09 * max(np.ptp(np.concatenate([A, B]), axis=0).max(), 1e-9)
        for i, p in enumerate(B):
            away = p - centre
            away = away / max(np.hypot(*away), 1e-12)
            labels[3 + i].set_position(p + scale * away)


def animate_plan(plan=None, *, frames=60, interval=80, dpi=72):
    r"""Animate the manipulator executing a plan: a non-singular change of assembly mode.

    Left, the manipulator at the poses of the plan (:attr:`PathPlan.poses`, by
    continuation); right, the section :math:`\nu = ` ``plan.nu`` (Fig. 8) with the
    path (Fig. 11) and the current point of the joint space in it. The title
    gives the current label (Section V), :math:`\nu` and :math:`\det J`, which
    never vanishes.

    Parameters
    ----------
    plan : PathPlan, optional
        Default :func:`symmetric3rpr.planning.paper_example_plan`.
    frames : int
        Number of frames (at least 2), evenly spaced along the plan's samples.
    interval : float
        Milliseconds between frames.
    dpi : float
        Resolution of the frames (kept low: the frames are embedded in HTML).

    Returns
    -------
    matplotlib.animation.FuncAnimation
        Turn it into an offline HTML player with :func:`animation_html`.
    """
    plan = _plan(plan)
    if not isinstance(frames, (int, np.integer)) or frames < 2:
        raise ValueError(f"frames must be an integer >= 2, got {frames!r}")
    interval = finite_scalar("interval", interval)
    if interval <= 0:
        raise ValueError(f"interval must be positive, got {interval}")
    m = plan.manipulator
    index = np.unique(np.linspace(0, len(plan) - 1, int(frames)).round().astype(int))
    poses = plan.poses[index]
    # A fixed layout: a layout engine would lay the figure out again at every frame.
    fig = _new_figure(3.5, width=WIDTH + 0.5, dpi=dpi)
    fig.subplots_adjust(left=0.08, right=0.99, bottom=0.14, top=0.88, wspace=0.22)
    ax_m, ax_p = fig.subplots(1, 2, width_ratios=(1.0, 1.15))
    arts = draw_manipulator(ax_m, m, poses[0], fontsize=8, mathtext=False)
    fit_to_poses(ax_m, m, poses, pad=0.12)
    draw_nu_section(ax_p, m, plan.nu, legend=False, avoid=plan.delta[plan.travel])
    draw_path(ax_p, plan, annotate=False, color="0.3")
    ax_p.set_aspect("equal", adjustable="box")
    (dot,) = ax_p.plot(*plan.delta[index[0]], "o", color="tab:orange", mec="k", ms=8, zorder=10)
    title = fig.suptitle("", fontsize=10)
    dets = m.jacobian_determinant(poses[:, 0], poses[:, 1], poses[:, 2])

    def update(k):
        i = index[k]
        _update_manipulator(arts, m, poses[k])
        dot.set_data([plan.delta[i, 0]], [plan.delta[i, 1]])
        # Plain unicode, not mathtext: a new string at every frame would be parsed every time.
        phase = ("rising along (1, 1, 1)", f"at \u03bd = {plan.nu:g}", "coming down to the goal")
        title.set_text(f"label {plan.labels[i]},  \u03bd = {plan.nu_samples[i]:.2f},  "
                       f"det J = {dets[k]:.3g}   ({phase[int(plan.phase[i])]})")
        return [arts["platform"], arts["legs"], arts["joints"], dot, title, *arts["labels"]]

    update(0)
    return animation.FuncAnimation(fig, update, frames=len(index), interval=interval, blit=False,
                                   repeat=True)
