r"""Drawing functions: each draws what a mathematics function returns on a given axes.

They never create a figure (the live widgets reuse them, and
:mod:`~symmetric3rpr.plotting.figures` composes them into the paper's
figures) and compute no geometric quantity themselves: the curves are
those of :mod:`~symmetric3rpr.singularities`, :mod:`~symmetric3rpr.cusps`,
:mod:`~symmetric3rpr.surfaces`, :mod:`~symmetric3rpr.assembly_modes` and
:mod:`~symmetric3rpr.planning`; where to write the text is
:mod:`~symmetric3rpr.plotting.labels`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.lines import Line2D

from .._validation import finite_scalar, flag
from ..assembly_modes import assembly_mode_label, characteristic_r, psi_r_label_positions
from ..coordinates import g_squared_from_rho1_sq
from ..cusps import slice_cusps
from ..planning import PathPlan
from ..singularities import aspect, critical_r, cusp_points, cusp_radii, deltoid, deltoid_circle
from ..surfaces import cusp_half_lines, nu_section, s1_points, s1_slice, s2_points, s2_slice
from . import labels as _labels
from .style import (
    ASPECT_LABEL_COLORS,
    BASE_COLOR,
    CHARACTERISTIC_COLOR,
    CUSP_COLOR,
    GLIDE_COLOR,
    LEG_COLOR,
    PI_TICKS,
    PLATFORM_COLOR,
    S1_COLOR,
    S2_COLOR,
    centred_text,
    check_axes,
    check_manipulator,
    check_pose,
    drawn_with_gid,
    extent,
    few_ticks,
    nice_axes,
)


# ------------------------------------------------------------ Figs. 1, 2, 10
def draw_manipulator(
    ax, m, pose, *, color=None, label_points=True, alpha=1.0, base=True, fontsize=10, mathtext=True
):
    r"""Draw the manipulator at a pose: base :math:`A_1A_2A_3`, platform :math:`B_1B_2B_3`, legs.

    The platform is :meth:`Manipulator.platform` (the glide reflection of
    Section II applied to the base, equations (1)-(3)); leg :math:`i` joins
    :math:`A_i` to :math:`B_i` and has length :math:`\rho_i` (equations (4)-(6)).
    Used by Figs. 1, 2 and 10 and by :func:`~symmetric3rpr.plotting.animate_plan`.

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
    TypeError
        If ``m`` is not a Manipulator, ``ax`` not an Axes or a flag not a bool.
    ValueError
        If ``pose`` is not a finite triple or ``alpha`` is outside [0, 1].
    """
    label_points, base = flag("label_points", label_points), flag("base", base)
    mathtext = flag("mathtext", mathtext)
    ax = check_axes(ax)
    m = check_manipulator(m)
    psi, r, g = check_pose(pose)
    alpha = finite_scalar("alpha", alpha)
    if not 0.0 <= alpha <= 1.0:
        raise ValueError(f"alpha must be in [0, 1], got {alpha}")
    color = PLATFORM_COLOR if color is None else color
    A = m.base
    B = m.platform(psi, r, g)
    out = {"labels": [], "base": None}
    if base:
        (out["base"],) = ax.fill(A[:, 0], A[:, 1], fc="0.85", ec=BASE_COLOR, lw=1.5, alpha=alpha, zorder=2)
    (out["platform"],) = ax.fill(B[:, 0], B[:, 1], fc=color, ec="k", lw=1.2, alpha=0.55 * alpha, zorder=3)
    legs = leg_segments(A, B)
    (out["legs"],) = ax.plot(
        legs[:, 0], legs[:, 1], color=LEG_COLOR, lw=2.2, alpha=alpha, solid_capstyle="round", zorder=4
    )
    joints = np.concatenate([A, B])
    (out["joints"],) = ax.plot(
        joints[:, 0], joints[:, 1], "o", ms=4.5, mfc="white", mec="k", alpha=alpha, zorder=5
    )
    if label_points:
        for i, q in enumerate(_label_points(A, B)):
            name, k = "AB"[i // 3], i % 3
            text = f"${name}_{k + 1}$" if mathtext else name + "\u2081\u2082\u2083"[k]
            out["labels"].append(centred_text(ax, q, text, fontsize, alpha=alpha, zorder=6))
    return out


def _label_points(A, B):
    """Where the names of A1, A2, A3, B1, B2, B3 go: each away from its triangle's centre."""
    scale = 0.09 * extent(np.concatenate([A, B]))
    return np.concatenate([_labels.away_from_centre(pts, scale) for pts in (A, B)])


def move_manipulator(artists, m, pose):
    r"""Move what :func:`draw_manipulator` drew to another pose: the same picture as drawing it anew there.

    The platform, the legs, the joints and the names of the vertices (if drawn) take the pose's
    places (equations (1)-(6)); the base stays. A frame of an animation or an explorer then
    changes the data of a few artists instead of making new ones.

    Parameters
    ----------
    artists : dict
        What :func:`draw_manipulator` returned.
    m : Manipulator
        The manipulator it drew.
    pose : array_like, shape (3,)
        :math:`(\psi, r, g)`.

    Raises
    ------
    TypeError
        If ``artists`` is not such a dict or ``m`` not a Manipulator.
    ValueError
        If ``pose`` is not a finite triple.
    """
    if not isinstance(artists, dict) or not {"platform", "legs", "joints", "labels"} <= artists.keys():
        raise TypeError("artists must be the dict draw_manipulator returned")
    m = check_manipulator(m)
    psi, r, g = check_pose(pose)
    A, B = m.base, m.platform(psi, r, g)
    artists["platform"].set_xy(np.concatenate([B, B[:1]]))
    legs = leg_segments(A, B)
    artists["legs"].set_data(legs[:, 0], legs[:, 1])
    joints = np.concatenate([A, B])
    artists["joints"].set_data(joints[:, 0], joints[:, 1])
    if artists["labels"]:
        for text, q in zip(artists["labels"], _label_points(A, B), strict=True):
            text.set_position(q)


def leg_segments(A, B):
    """The three legs A_i B_i as one polyline broken by NaN rows (one Line2D for three legs)."""
    legs = np.full((9, 2), np.nan)
    legs[0::3], legs[1::3] = A, B
    return legs


def _dimension(ax, p, q, text, offset=(0.0, 0.0), *, color="0.1", text_offset=(0.0, 0.0), fontsize=11):
    """A dimension line with arrows at both ends between p and q, shifted by offset."""
    p = np.asarray(p, float) + offset
    q = np.asarray(q, float) + offset
    ax.annotate(
        "",
        xy=q,
        xytext=p,
        arrowprops={
            "arrowstyle": "<|-|>",
            "color": color,
            "lw": 1.0,
            "shrinkA": 0,
            "shrinkB": 0,
            "mutation_scale": 9,
        },
    )
    mid = 0.5 * (p + q) + text_offset
    return centred_text(
        ax, mid, text, fontsize, color=color, bbox={"fc": "white", "ec": "none", "pad": 0.5, "alpha": 0.8}
    )


def draw_triangle_dimensions(ax, origin, u, m, sign, off, color="0.1", say_d_zero=True):
    """Mark b, d, h on a triangle with vertex 1 at origin, side 12 along u (unit) (Fig. 1)."""
    say_d_zero = flag("say_d_zero", say_d_zero)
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


def _axis_delta(psi, r, half_length, centre):
    r"""Two ends of a segment of :math:`\Delta: x\cos\psi + y\sin\psi = r` around a point."""
    n = np.array([np.cos(psi), np.sin(psi)])
    t = np.array([-n[1], n[0]])
    foot = r * n
    s0 = float(np.dot(centre - foot, t))
    return foot + (s0 - half_length) * t, foot + (s0 + half_length) * t


def _draw_mirror(ax, mirror, size, n, show_reflected):
    """The mirror image A'_i of the base (dashed, named), or only A'_1."""
    if show_reflected:
        ax.fill(mirror[:, 0], mirror[:, 1], fc="none", ec="0.45", ls=(0, (3, 2)), lw=1.0, zorder=2)
        for i, q in enumerate(_labels.away_from_centre(mirror, 0.07 * size)):
            centred_text(ax, q, f"$A'_{i + 1}$", 9, color="0.35")
    else:
        ax.plot(*mirror[0], "o", ms=4, mfc="white", mec=GLIDE_COLOR, zorder=5)
        q = mirror[0] + 0.06 * size * n
        centred_text(ax, q, "$A'_1$", 9, color=GLIDE_COLOR)


def _glide_text(ax, xy, text, fontsize, ha, va="center"):
    """A label of the glide reflection's drawing (psi, r, 2g), in its colour."""
    ax.text(xy[0], xy[1], text, color=GLIDE_COLOR, fontsize=fontsize, ha=ha, va=va)


def _draw_psi_r(ax, pose, size, show_r, show_psi, values):
    r"""The angle :math:`\psi` at :math:`A_1` and the normal of length :math:`r` from it to Delta."""
    psi, r, _ = pose
    n = np.array([np.cos(psi), np.sin(psi)])
    t = np.array([-n[1], n[0]])
    foot = r * n
    if show_psi:
        # The angle psi between the first axis and the normal of Delta, at A_1.
        rad = 0.16 * size
        th = np.linspace(0.0, psi, 30)
        ax.plot(rad * np.cos(th), rad * np.sin(th), color=GLIDE_COLOR, lw=0.9)
        ax.plot([0.0, 1.4 * rad], [0.0, 0.0], color=GLIDE_COLOR, lw=0.9)
        where = 1.25 * rad * np.array([np.cos(psi / 2), np.sin(psi / 2)])
        _glide_text(ax, where, f"$\\psi = {np.degrees(psi):.3g}^\\circ$", 10, "left")
    if show_r:
        # The normal from A_1 to Delta, of length r, with its right angle.
        ax.plot([0.0, foot[0]], [0.0, foot[1]], color=GLIDE_COLOR, lw=1.0)
        e = 0.035 * size
        sq = np.stack([foot - e * n, foot - e * n + e * t, foot + e * t])
        ax.plot(sq[:, 0], sq[:, 1], color=GLIDE_COLOR, lw=0.8)
        mid = 0.62 * foot - 0.05 * size * t
        _glide_text(ax, mid, f"$r = {r:.3g}$" if values else "$r$", 11, "right" if t[0] > 0 else "left")


def draw_glide(ax, m, pose, *, show_reflected=True, show_r=True, show_psi=False, values=False):
    r"""Draw the glide reflection of a pose: the axis :math:`\Delta`, the image :math:`A'_i`, :math:`2g` (Figs. 2, 10).

    The reflection in :math:`\Delta: x\cos\psi + y\sin\psi = r` is
    :meth:`Manipulator.platform` at :math:`g = 0`; the translation
    :math:`2g(-\sin\psi, \cos\psi)` carries :math:`A'_1` to :math:`B_1`
    (Section II).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    m : Manipulator
    pose : (float, float, float)
    show_reflected : bool
        The whole mirror image (dashed) or only :math:`A'_1`.
    show_r, show_psi : bool
        Mark the normal of length :math:`r` and the angle :math:`\psi`.
    values : bool
        Write the values of :math:`r` and :math:`g`, not only their names.

    Returns
    -------
    matplotlib.lines.Line2D
        The axis :math:`\Delta`.
    """
    show_reflected, show_r = flag("show_reflected", show_reflected), flag("show_r", show_r)
    show_psi, values = flag("show_psi", show_psi), flag("values", values)
    psi, r, g = pose
    mirror = m.platform(psi, r, 0.0)  # g = 0: the reflection in Delta alone
    B = m.platform(psi, r, g)
    pts = np.concatenate([m.base, B, mirror])
    size = extent(pts)
    n = np.array([np.cos(psi), np.sin(psi)])
    t = np.array([-n[1], n[0]])
    p, q = _axis_delta(psi, r, 0.75 * size, 0.5 * (pts.mean(axis=0) + r * n))
    (line,) = ax.plot([p[0], q[0]], [p[1], q[1]], "--", color=GLIDE_COLOR, lw=1.3, zorder=1)
    tip = q - 0.04 * size * t
    centred_text(ax, tip + 0.05 * size * n, r"$\Delta$", 12, color=GLIDE_COLOR)
    _draw_mirror(ax, mirror, size, n, show_reflected)
    # The translation 2g(-sin psi, cos psi) carries A'_1 to B_1.
    ax.annotate(
        "",
        xy=B[0],
        xytext=mirror[0],
        arrowprops={"arrowstyle": "-|>", "color": GLIDE_COLOR, "lw": 1.4, "shrinkA": 0, "shrinkB": 0},
    )
    side = n * np.sign(r if r else 1.0)
    mid = 0.5 * (B[0] + mirror[0]) + 0.05 * size * side
    text = f"$2g$, $g = {g:.3g}$" if values else "$2g$"
    _glide_text(ax, mid, text, 11, "left" if side[0] > 0 else "right", "bottom" if side[1] > 0 else "top")
    _draw_psi_r(ax, pose, size, show_r, show_psi, values)
    return line


def draw_leg_lengths(ax, m, pose, rho, *, fontsize=10):
    r"""Write each leg's length :math:`\rho_i` (given, e.g. from equations (4)-(6)) beside it (Fig. 10)."""
    A, B = m.base, m.platform(*pose)
    size = extent(np.concatenate([A, B]))
    for i in range(3):
        mid = 0.5 * (A[i] + B[i])
        u = (B[i] - A[i]) / max(np.hypot(*(B[i] - A[i])), 1e-12)
        q = mid + 0.06 * size * np.array([u[1], -u[0]])
        ax.text(
            q[0],
            q[1],
            f"{rho[i]:.2f}",
            fontsize=fontsize,
            ha="center",
            va="center",
            color=LEG_COLOR,
            gid=f"rho{i + 1}",
            bbox={"fc": "lightyellow", "ec": "0.6", "pad": 1.5, "lw": 0.5},
        )


# ------------------------------------------------------------------- Fig. 3
def draw_deltoid(
    ax, m, *, show_cusps=True, show_circle=False, arc_labels=False, n=301, color=None, label=None, lw=1.8
):
    r"""Draw the curve :math:`C` in the :math:`(\delta_2, \delta_3)` plane (Fig. 3).

    :math:`C = \Phi(\Gamma)` is the base of the cylinder :math:`S_1`
    (parameterisation (12), jacobian curve (11)); its three cusps are at the
    angles of equation (14).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    m : Manipulator
    show_cusps : bool
        Mark the three cusps (:func:`symmetric3rpr.singularities.cusp_points`).
    show_circle : bool
        Draw the circle through the three cusps
        (:func:`symmetric3rpr.singularities.deltoid_circle`; for the paper's
        example the deltoid is a hypocycloid inscribed in the circle of centre
        :math:`(1/4, 1/4)` and radius :math:`\sqrt{9/8}`). None is drawn when the
        cusps are collinear.
    arc_labels : bool
        Number the arcs 1, 2, 3 (Section V's convention).
    n : int
        Number of samples of :func:`symmetric3rpr.singularities.deltoid`.
    color, label, lw :
        Style of the curve (default blue, the colour of :math:`S_1`).

    Returns
    -------
    dict
        ``"curve"`` (the Line2D, data = ``deltoid(m, n)``), ``"cusps"``,
        ``"circle"`` and ``"arc_labels"`` (None or list of artists).
    """
    show_cusps, show_circle = flag("show_cusps", show_cusps), flag("show_circle", show_circle)
    arc_labels = flag("arc_labels", arc_labels)
    ax = check_axes(ax)
    m = check_manipulator(m)
    pts = deltoid(m, n)
    color = S1_COLOR if color is None else color
    (curve,) = ax.plot(pts[:, 0], pts[:, 1], color=color, lw=lw, label=label, zorder=3)
    curve.set_gid("deltoid")
    out = {"curve": curve, "cusps": None, "circle": None, "arc_labels": None}
    cusps = cusp_points(m)
    if show_cusps:
        (out["cusps"],) = ax.plot(
            cusps[:, 0], cusps[:, 1], "o", color=CUSP_COLOR, ms=5, zorder=4, label="cusps"
        )
    if show_circle:
        out["circle"] = _draw_cusp_circle(ax, m)
    if arc_labels:
        _, where = _labels.arc_label_points(m, 0.07 * extent(pts))
        out["arc_labels"] = [_bold_label(ax, xy, str(k + 1), color, 11) for k, xy in enumerate(where)]
    return out


def _bold_label(ax, xy, text, color, fontsize, gid=None):
    """A bold label centred at ``xy`` above the curves (the numbers of arcs and regions)."""
    return centred_text(ax, xy, text, fontsize, color=color, fontweight="bold", zorder=6, gid=gid)


def _bold_labels(ax, names, reused):
    """The bold labels ``names`` (gid, where, text, colour) at 12 points: those of the gids ``reused``
    already on ``ax`` moved there (the others of them removed), the rest written."""
    kept = {gid: drawn_with_gid(ax, gid) for gid in reused}
    for gid, xy, text, color in names:
        found = kept.pop(gid, [])
        if found:
            found[0].set_position(xy)
            found[0].set_text(text)
        else:
            _bold_label(ax, xy, text, color, 12, gid=gid)
    for found in kept.values():
        for artist in found:
            artist.remove()


def _draw_cusp_circle(ax, m):
    """The circle through the cusps of C, dashed, with its centre; None if the cusps are collinear."""
    try:
        centre, radius = deltoid_circle(m)
    except ValueError:
        return None
    th = np.linspace(0.0, 2.0 * np.pi, 200)
    (circle,) = ax.plot(
        centre[0] + radius * np.cos(th),
        centre[1] + radius * np.sin(th),
        color="0.5",
        lw=0.9,
        ls="--",
        zorder=2,
        label="circle through the cusps",
    )
    ax.plot(*centre, "+", color="0.5", ms=7)
    return circle


# -------------------------------------------------------------- Figs. 5, 6
def draw_slice(ax, m, rho1_sq, *, n=1201, legend=True, reuse=False):
    r"""Draw :math:`S_1` (blue) and :math:`S_2` (red) cut at :math:`\rho_1^2 = c` (Figs. 5 and 6).

    The curves are :func:`symmetric3rpr.surfaces.s1_slice` and
    :func:`~symmetric3rpr.surfaces.s2_slice` in the :math:`(\rho_2^2, \rho_3^2)`
    plane; the cusps of the slice are :func:`symmetric3rpr.cusps.slice_cusps`, the
    points of the half-lines of cusps at this level, one for each bifurcation
    value :math:`\beta_k < c` (Section IV).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    m : Manipulator
    rho1_sq : float
        The level :math:`c \ge 0` of :math:`\rho_1^2`.
    n : int
        Samples of each of the two curves.
    legend : bool
    reuse : bool
        Give the curves (and cusps) a previous call drew on ``ax`` (found by their gids) the new
        slice's data instead of making new artists: the same picture, sooner (the path explorer's
        loops). The data limits of ``ax`` are not updated.

    Returns
    -------
    int
        The number of cusps drawn (equal to :func:`symmetric3rpr.cusps.cusp_count`).
    """
    legend, reuse = flag("legend", legend), flag("reuse", reuse)
    ax = check_axes(ax)
    m = check_manipulator(m)
    c = finite_scalar("rho1_sq", rho1_sq)
    s1 = s1_slice(m, c, n)
    s2 = s2_slice(m, c, n)
    cusps = slice_cusps(m, c)
    curves = [
        ("slice s2", s2, {"color": S2_COLOR, "lw": 1.8, "label": "$S_2$"}),
        ("slice s1", s1, {"color": S1_COLOR, "lw": 1.8, "label": "$S_1$"}),
    ]
    if len(cusps):
        style = {"ls": "", "marker": "o", "color": CUSP_COLOR, "ms": 5, "zorder": 5, "label": "cusps"}
        curves.append(("slice cusps", cusps[:, 1:], style))
    elif reuse:
        for artist in drawn_with_gid(ax, "slice cusps"):
            artist.remove()
    for gid, points, style in curves:
        found = drawn_with_gid(ax, gid) if reuse else []
        if found:
            found[0].set_data(points[:, 0], points[:, 1])
        else:
            ax.plot(points[:, 0], points[:, 1], gid=gid, **style)
    nice_axes(ax, r"$\rho_2^2$", r"$\rho_3^2$")
    if legend:
        ax.legend(loc="upper right", fontsize=8, framealpha=0.9)
    return len(cusps)


def draw_tangency_inset(ax, m, rho1_sq, *, bounds=(0.52, 0.3, 0.42, 0.42), n=4001):
    r"""Magnify, in an inset of ``ax``, where the slice of :math:`S_1` ends on that of :math:`S_2` (Fig. 5).

    The slice of :math:`S_1` (:func:`symmetric3rpr.surfaces.s1_slice`) stops where
    :math:`g = 0`, on :math:`S_2`, and is tangent to it there; the inset is centred on
    those ends, found from the curve the mathematics returns.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Holds :func:`draw_slice` at the same level.
    m : Manipulator
    rho1_sq : float
    bounds : (float, float, float, float)
        Position and size of the inset in axes coordinates.
    n : int
        Samples per curve (fine: the inset magnifies them).

    Returns
    -------
    matplotlib.axes.Axes or None
        The inset, or None when the slice of :math:`S_1` has no end (it is all of :math:`C`).
    """
    c = finite_scalar("rho1_sq", rho1_sq)
    ends = _labels.run_ends(s1_slice(m, c, n))
    if len(ends) == 0:
        return None
    inset = ax.inset_axes(bounds)
    draw_slice(inset, m, c, n=n, legend=False)
    x0, x1, y0, y1 = _labels.zoom_window(ends)
    inset.set_xlim(x0, x1)
    inset.set_ylim(y0, y1)
    inset.set_aspect("equal", adjustable="box")
    inset.set_xlabel("")
    inset.set_ylabel("")
    inset.tick_params(labelsize=7)
    ax.indicate_inset_zoom(inset, edgecolor="0.3")
    return inset


def draw_surface(ax, x, y, z, color, *, alpha, lw=0.0, edgecolor=None, strides=(1, 1), shade=True):
    """Draw a surface of the 3D figures (Figs. 4-6) with their settings.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        A 3D axes (``projection="3d"``).
    x, y, z : numpy.ndarray
        The points of the surface, grids of one shape.
    color : str
    alpha : float
    lw : float
        Width of the mesh lines, drawn in ``edgecolor`` (none by default).
    edgecolor : str, optional
    strides : tuple of int
        Rows and columns between mesh lines.
    shade : bool

    Returns
    -------
    mpl_toolkits.mplot3d.art3d.Poly3DCollection
    """
    edges = {} if edgecolor is None else {"edgecolor": edgecolor}
    rstride, cstride = strides
    return ax.plot_surface(
        x, y, z, color=color, alpha=alpha, lw=lw, rstride=rstride, cstride=cstride, shade=shade, **edges
    )


def draw_slice_3d(ax, m, c, n_psi=121, n_s=16):
    r"""Draw :math:`S_1` and :math:`S_2` in the joint space for :math:`\rho_1^2 \le c`, :math:`\rho_1^2` vertical (Figs. 5, 6).

    :math:`S_1` is :func:`symmetric3rpr.surfaces.s1_points` over :math:`(\psi, g)`,
    :math:`S_2` is :func:`~symmetric3rpr.surfaces.s2_points` over :math:`(\psi, r)`
    (equations (15)-(17)), and the half-lines of cusps
    (:func:`~symmetric3rpr.surfaces.cusp_half_lines`) are drawn up to the cut.
    """
    psi = np.linspace(-np.pi / 2, np.pi / 2, n_psi)
    # S1, parameterised by (psi, g): rho1^2 = 4(r_Gamma^2 + g^2) <= c.
    with np.errstate(invalid="ignore"):
        g_top = np.sqrt(g_squared_from_rho1_sq(c, critical_r(m, psi)))
    s = np.linspace(0.0, 1.0, n_s)
    P, S = np.meshgrid(psi, s)
    G = np.where(np.isnan(g_top), 0.0, g_top) * S
    pts = s1_points(m, P, G)
    pts[:, np.isnan(g_top)] = np.nan
    # Drawn with rho_1^2 vertical, so that the cut is the top face.
    draw_surface(ax, pts[..., 1], pts[..., 2], pts[..., 0], S1_COLOR, alpha=0.7)
    # S2, parameterised by (psi, r) with g = 0: rho1^2 = 4 r^2 <= c.
    Rr = np.linspace(-1.0, 1.0, 2 * n_s) * np.sqrt(c) / 2.0
    P2, R2 = np.meshgrid(psi, Rr)
    q = s2_points(m, P2, R2)
    draw_surface(ax, q[..., 1], q[..., 2], q[..., 0], S2_COLOR, alpha=0.3)
    # Half-lines of cusps, from their origins up to the cut.
    g2 = g_squared_from_rho1_sq(c, cusp_radii(m))
    for k in np.flatnonzero(g2 > 0):
        ln = cusp_half_lines(m, np.linspace(0.0, np.sqrt(g2[k]), 12))[k]
        ax.plot(ln[:, 1], ln[:, 2], ln[:, 0], color=CUSP_COLOR, lw=2.0, zorder=10)
    ax.set_xlabel(r"$\rho_2^2$", labelpad=-4)
    ax.set_ylabel(r"$\rho_3^2$", labelpad=-4)
    ax.tick_params(labelsize=8.5, pad=-2)
    ax.tick_params(axis="z", pad=0)
    few_ticks(ax, 3)
    ax.view_init(elev=28, azim=-52)
    ax.set_box_aspect(None, zoom=0.86)


# ------------------------------------------------------------- Figs. 8, 11
def draw_nu_section(ax, m, nu, *, labels=True, n=1201, legend=True, avoid=None, reuse=False):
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
    reuse : bool
        Give the curves and labels a previous call drew on ``ax`` (found by their gids) the new
        section's data instead of making new artists: the same picture, sooner (the path
        explorer's redraws). The data limits of ``ax`` are not updated: call
        :meth:`~matplotlib.axes.Axes.relim` to autoscale on them.

    Returns
    -------
    NuSection
        What was drawn (:class:`symmetric3rpr.surfaces.NuSection`).
    """
    labels, legend, reuse = flag("labels", labels), flag("legend", legend), flag("reuse", reuse)
    ax = check_axes(ax)
    m = check_manipulator(m)
    sec = nu_section(m, nu, n)
    outside = "$C$ outside the joint space" if np.isnan(sec.s1).any() else None
    curves = (
        ("deltoid", sec.deltoid, {"ls": ":", "color": "0.55", "lw": 1.0, "zorder": 2, "label": outside}),
        ("s2", sec.s2, {"color": S2_COLOR, "lw": 1.8, "label": "$S_2$", "zorder": 3}),
        ("s1", sec.s1, {"color": S1_COLOR, "lw": 1.8, "label": "$S_1$", "zorder": 4}),
    )
    for gid, points, style in curves:
        found = drawn_with_gid(ax, gid) if reuse else []
        if found:
            found[0].set_data(points[:, 0], points[:, 1])
            found[0].set_label(style["label"])
        else:
            (line,) = ax.plot(points[:, 0], points[:, 1], **style)
            line.set_gid(gid)
    names = []  # (gid, where, text, colour) of the labels
    if labels:
        _, where = _labels.arc_label_points(m, 0.07 * extent(sec.deltoid), avoid)
        names += [(f"arc{k + 1}", xy, str(k + 1), S1_COLOR) for k, xy in enumerate(where)]
        zero = _labels.between_curves_point(sec.deltoid, sec.s2, avoid)
        if zero is not None:
            names.append(("region0", zero, "0", "k"))
    _bold_labels(ax, names, ("arc1", "arc2", "arc3", "region0") if reuse else ())
    nice_axes(ax, r"$\delta_2$", r"$\delta_3$")
    if legend:
        ax.legend(loc="upper right", fontsize=8, framealpha=0.9)
    return sec


def _aspect_legend(ax):
    """The legend of Fig. 9: the curves drawn and the colours of the labels of each aspect."""
    handles = ax.get_legend_handles_labels()[0] + [
        Line2D(
            [],
            [],
            ls="",
            marker="$0$",
            color=ASPECT_LABEL_COLORS[a],
            ms=7,
            label=f"labels, aspect $\\det J {'>' if a > 0 else '<'} 0$",
        )
        for a in (1, -1)
    ]
    ax.legend(
        handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncols=2, fontsize=8, frameon=False
    )


def draw_assembly_modes(ax, m, g=0.4, *, n=721, legend=True, shade=True):
    r"""Draw the four sorts of assembly modes in the section :math:`g` = const of the workspace (Fig. 9).

    In the :math:`(\psi, r)` plane, :math:`\psi \in [0, 2\pi]`: the section of
    :math:`\Sigma_1`, the jacobian curve :math:`\Gamma` (equation (11), blue),
    separates the two aspects; the sections of the characteristic surfaces
    (:func:`symmetric3rpr.assembly_modes.characteristic_r`, Section V, green)
    cut each aspect into regions of labels 0, 1, 2, 3. Each label is
    :func:`~symmetric3rpr.assembly_modes.assembly_mode_label` evaluated at the
    position given by :func:`~symmetric3rpr.assembly_modes.psi_r_label_positions`,
    written in the colour of its aspect.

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
    legend, shade = flag("legend", legend), flag("shade", shade)
    ax = check_axes(ax)
    m = check_manipulator(m)
    g = finite_scalar("g", g)
    if g == 0:
        raise ValueError("g must be nonzero: the section g = 0 is the singular surface Sigma_2")
    psi = np.linspace(0.0, 2.0 * np.pi, n)
    rg = critical_r(m, psi)
    chars = characteristic_r(m, psi)
    lo, hi = float(chars[:, 0].min()), float(chars[:, 1].max())
    pad = 0.25 * (hi - lo)
    lo, hi = lo - pad, hi + pad
    if shade:
        for a, b, step in ((rg, hi, 1.0), (lo, rg, -1.0)):  # above and below Gamma
            side = aspect(m, psi[0], rg[0] + step * pad, g)
            ax.fill_between(psi, a, b, color=ASPECT_LABEL_COLORS[int(side)], alpha=0.06, lw=0)
    (gamma,) = ax.plot(psi, rg, color=S1_COLOR, lw=2.0, label=r"$\Gamma$ (section of $\Sigma_1$)")
    gamma.set_gid("gamma")
    for j in range(2):
        (line,) = ax.plot(
            psi,
            chars[:, j],
            color=CHARACTERISTIC_COLOR,
            lw=1.6,
            label="characteristic curves" if j == 0 else None,
        )
        line.set_gid(f"characteristic{j}")
    written = []
    for p, r, _, _ in psi_r_label_positions(m, 0.0, 2.0 * np.pi):
        if g < 0:  # (psi, r, g) = (psi + pi, -r, -g): the same picture, turned
            p, r = np.mod(p + np.pi, 2.0 * np.pi), -r
        label = int(assembly_mode_label(m, p, r, g))
        sign = int(aspect(m, p, r, g))
        ax.text(
            p,
            r,
            str(label),
            ha="center",
            va="center",
            fontsize=12,
            fontweight="bold",
            color=ASPECT_LABEL_COLORS[sign],
            zorder=6,
            bbox={"fc": "white", "ec": "none", "pad": 0.6, "alpha": 0.75},
        )
        written.append((float(p), float(r), label, sign))
    ax.set_xlim(0.0, 2.0 * np.pi)
    ax.set_ylim(lo, hi)
    ax.set_xticks(*PI_TICKS)
    nice_axes(ax, r"$\psi$", r"$r$", equal=False)
    if legend:
        _aspect_legend(ax)
    return written


def _direction_arrows(ax, plan, color, reuse=False):
    """Arrows a quarter, half and three quarters of the way along the plan's travel in the plane
    (with ``reuse``, those a previous call drew moved there if there are as many)."""
    travel = np.flatnonzero(plan.travel)
    old = drawn_with_gid(ax, "direction") if reuse else []
    seg, at = plan.delta[travel], []
    if len(travel) > 2:
        length = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(seg, axis=0).T))])
        at = np.clip(np.searchsorted(length, np.array([0.25, 0.5, 0.75]) * length[-1]), 1, len(seg) - 1)
    if old and len(old) == len(at):
        for arrow, i in zip(old, at, strict=True):
            arrow.xy, arrow.xyann = seg[i], seg[i - 1]
        return
    for arrow in old:
        arrow.remove()
    for arrow in draw_arrows(ax, seg, at, color):
        arrow.set_gid("direction")


def draw_arrows(ax, points, at, color, *, size=14, zorder=7):
    """Arrowheads along a polyline, from ``points[i - 1]`` to ``points[i]`` for each ``i`` of ``at``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    points : numpy.ndarray
        The polyline, shape (N, 2).
    at : list of int
        Indices from 1 to N - 1: the direction of travel at these samples.
    color : str
    size : float
        The arrowheads' size in points.
    zorder : float

    Returns
    -------
    list of matplotlib.text.Annotation
    """
    return [
        ax.annotate(
            "",
            xy=points[i],
            xytext=points[i - 1],
            arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.2, "mutation_scale": size},
            zorder=zorder,
        )
        for i in at
    ]


def _name_ends(ax, plan):
    """Write "Start" and "Goal" with their labels where they are farthest from every curve drawn."""
    drawn = np.concatenate([np.column_stack(ln.get_data()) for ln in ax.lines]).astype(float)
    drawn = _labels.thin(drawn[np.all(np.isfinite(drawn), axis=1)], 2000)
    angles = np.linspace(0.0, 2.0 * np.pi, 16, endpoint=False)
    ring = 0.11 * extent(drawn) * np.stack([np.cos(angles), 0.6 * np.sin(angles)], axis=-1)
    ends = (("Start", plan.delta[0], plan.start_label), ("Goal", plan.delta[-1], plan.goal_label))
    for name, pt, lab in ends:
        q = _labels.farthest_from(pt + ring, drawn)
        ax.annotate(
            f"{name} (label {lab})",
            xy=pt,
            xytext=q,
            fontsize=9,
            ha="center",
            va="center",
            color=GLIDE_COLOR,
            zorder=9,
            gid=name.lower() + "_text",
            bbox={"fc": "white", "ec": "none", "pad": 1, "alpha": 0.85},
        )


def draw_path(ax, plan, *, color="k", annotate=True, reuse=False):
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
    reuse : bool
        Give the path, its arrows and its ends that a previous call drew on ``ax`` (found by their
        gids) the new plan's data instead of making new artists: the same picture, sooner (the
        path explorer's redraws; ``color`` is the first call's). The data limits of ``ax`` are not
        updated: call :meth:`~matplotlib.axes.Axes.relim` to autoscale on them.

    Returns
    -------
    matplotlib.lines.Line2D
        The path (its data is ``plan.delta``).
    """
    annotate, reuse = flag("annotate", annotate), flag("reuse", reuse)
    ax = check_axes(ax)
    if not isinstance(plan, PathPlan):
        raise TypeError(f"plan must be a PathPlan, got {type(plan).__name__}")
    delta = plan.delta
    found = [drawn_with_gid(ax, gid) for gid in ("path", "start", "goal")] if reuse else []
    if found and all(found):
        line, start, goal = (artists[0] for artists in found)
        line.set_data(delta[:, 0], delta[:, 1])
        _direction_arrows(ax, plan, color, reuse=True)
        start.set_data([delta[0, 0]], [delta[0, 1]])
        goal.set_data([delta[-1, 0]], [delta[-1, 1]])
    else:
        (line,) = ax.plot(delta[:, 0], delta[:, 1], color=color, lw=1.6, zorder=7, label="path")
        line.set_gid("path")
        _direction_arrows(ax, plan, color)
        ax.plot(*delta[0], "s", color=GLIDE_COLOR, ms=7, zorder=8, gid="start")
        ax.plot(*delta[-1], "*", color=GLIDE_COLOR, ms=12, zorder=8, gid="goal")
    if reuse:
        for artist in drawn_with_gid(ax, "start_text") + drawn_with_gid(ax, "goal_text"):
            artist.remove()
    if annotate:
        _name_ends(ax, plan)
    return line
