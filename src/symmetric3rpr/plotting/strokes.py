r"""Planning within a stroke (issue 21): the admissible bands of an aspect and the modes they join.

Draws what :func:`symmetric3rpr.strokes.stroke_bands` returns (the intervals of :math:`r` over
:math:`\psi` where some :math:`g > 0` puts every leg inside the limits, their widths,
:math:`\Gamma` and the assembly modes with their groups): nothing here is computed but where to
write. The design chart (:func:`fig_mode_change_chart`) shades what
:func:`symmetric3rpr.strokes.mode_change_chart` returns.
"""

from __future__ import annotations

import numpy as np
from matplotlib.colors import Normalize

from .._validation import flag
from ..example import paper_example
from ..planning import PathPlan
from ..strokes import mode_change_chart, stroke_bands, stroke_limits
from .style import PI_TICKS, S1_COLOR, check_axes, check_manipulator, drawn_with_gid, new_figure

__all__ = [
    "draw_stroke_bands",
    "draw_stroke_widths",
    "fig_stroke_bands",
    "draw_mode_change_chart",
    "fig_mode_change_chart",
    "draw_plan_legs",
    "draw_plan_track",
    "fig_stroke_plans",
    "stroke_box_shadow",
    "draw_stroke_box",
    "draw_legs_in_stroke",
]

_BAND_COLORS = ("#9ecae1", "#08519c")  # the largest stroke light, the smallest dark
_WIDTH_COLORS = ("tab:red", "tab:orange", "tab:blue", "tab:green")
_MODE_MARKERS = ("o", "s", "^", "D", "v", "P")
_FREE_COLOR = "tab:orange"  # a plan without limits
_LIMITED_COLOR = "tab:red"  # a plan inside a stroke
_CHART_CMAP = "viridis"  # the design chart's least strokes
_RATIO_LEVELS = (1.02, 1.05, 1.1, 1.2, 1.3, 1.5, 2.0)  # contours of stroke / the point's longest leg


def _psi_axis(ax, psi):
    ax.set_xlim(psi[0], psi[-1])
    ax.set_xticks(PI_TICKS[0], PI_TICKS[1])
    ax.set_xlabel(r"$\psi$")


def draw_stroke_bands(ax, bands, *, fontsize=9):
    r"""Draw the admissible bands of the smallest and largest limits of ``bands`` in the :math:`(\psi, r)` plane.

    The band of the largest limit light and underneath, that of the smallest dark (a larger stroke
    admits more); :math:`\Gamma` (blue, the boundary of the aspect); each mode marked by its group
    at the smallest limit and named by its row.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    bands : dict
        From :func:`symmetric3rpr.strokes.stroke_bands`.
    fontsize : float
    """
    check_axes(ax)
    psi, tops = bands["psi"], bands["rho_maxes"]
    shown = sorted({int(np.argmax(tops)), int(np.argmin(tops))}, key=lambda i: -tops[i])
    for color, i in zip(_BAND_COLORS[-len(shown) :] if len(shown) == 1 else _BAND_COLORS, shown, strict=True):
        lo, hi = bands["r_lo"][i], bands["r_hi"][i]
        ax.fill_between(
            psi,
            lo,
            hi,
            where=np.isfinite(lo),
            color=color,
            lw=0,
            label=rf"admissible, $\rho \leq {tops[i]:.4g}$",
        )
    ax.plot(psi, bands["critical_r"], color=S1_COLOR, lw=1.4, label=r"$\Gamma$")
    first = bands["groups"][int(np.argmin(tops))]
    for (x, y), row, grp in zip(bands["modes"], bands["rows"], first, strict=True):
        ax.plot(
            [x],
            [y],
            _MODE_MARKERS[grp % len(_MODE_MARKERS)],
            color="black",
            ms=7,
            mfc="white",
            mew=1.5,
            zorder=5,
        )
        ax.annotate(f"{row}", (x, y), xytext=(6, 4), textcoords="offset points", fontsize=fontsize, zorder=6)
    _psi_axis(ax, psi)
    ax.set_ylabel(r"$r$")


def draw_stroke_widths(ax, bands, *, fontsize=9):
    r"""Draw the width :math:`w(\psi)` of the admissible interval of :math:`r` for each limit of ``bands``.

    The arcs of the admissible set are where :math:`w > 0`; the modes' angles are marked on the
    zero line, so two modes are joined when no dip below zero separates them (both ways round).
    """
    check_axes(ax)
    psi = bands["psi"]
    for k, (top, w) in enumerate(zip(bands["rho_maxes"], bands["width"], strict=True)):
        groups = len(set(bands["groups"][k].tolist()))
        ax.plot(
            psi,
            w,
            color=_WIDTH_COLORS[k % len(_WIDTH_COLORS)],
            lw=1.3,
            label=rf"$\rho \leq {top:.4g}$: {groups} group" + ("s" if groups != 1 else ""),
        )
    ax.axhline(0.0, color="black", lw=0.8)
    for (x, _), row in zip(bands["modes"], bands["rows"], strict=True):
        ax.plot([x], [0.0], "|", color="black", ms=12, mew=1.5, zorder=5)
        ax.annotate(f"{row}", (x, 0.0), xytext=(3, -12), textcoords="offset points", fontsize=fontsize)
    _psi_axis(ax, psi)
    ax.set_ylabel(r"width $r_{hi} - r_{lo}$")
    ax.legend(fontsize=8, loc="upper right")


def fig_stroke_bands(m=None, rho_sq=(4.0, 4.0, 4.0), rho_maxes=(2.2, 2.5), *, aspect=1, rho_min=0.0):
    r"""The admissible bands of one aspect at ``rho_sq`` and their widths for several strokes.

    Default: the paper's example at :math:`\rho^2 = (4, 4, 4)`, aspect +1, legs at most 2.2 and
    2.5 (issue 21's example): the three modes of the aspect in two groups, then in one.

    Returns
    -------
    matplotlib.figure.Figure
    """
    m = paper_example() if m is None else check_manipulator(m)
    bands = stroke_bands(m, rho_sq, rho_maxes, aspect, rho_min=rho_min)
    fig = new_figure(3.6)
    left, right = fig.subplots(1, 2)
    draw_stroke_bands(left, bands)
    left.legend(fontsize=8, loc="lower left")
    left.set_title(f"aspect {aspect:+d}: where the legs fit", fontsize=10)
    draw_stroke_widths(right, bands)
    right.set_title("width of the admissible interval of r", fontsize=10)
    fig.tight_layout()
    return fig


def draw_mode_change_chart(ax, chart, key="stroke", *, norm=None, fontsize=8):
    r"""Shade one map of :func:`symmetric3rpr.strokes.mode_change_chart` over the :math:`(\rho_2^2, \rho_3^2)` plane.

    ``key`` ``"stroke"`` (the least stroke that allows some change of assembly mode) or ``"every"``
    (that joins every mode of an aspect to every other); the cells' outlines; where the stroke
    exceeds the point's own longest leg, contours of the ratio stroke / leg (what a design must
    add to its legs). Returns the mesh (for a colour bar).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    chart : dict
        From :func:`symmetric3rpr.strokes.mode_change_chart`.
    key : {"stroke", "every"}
    norm : matplotlib.colors.Normalize or None
        The colour scale (shared by two maps); by default that of the values.
    fontsize : float
    """
    check_axes(ax)
    if key not in ("stroke", "every"):
        raise ValueError(f'key must be "stroke" or "every", got {key!r}')
    x, y, value = chart["rho2_sq"], chart["rho3_sq"], chart[key]
    mesh = ax.pcolormesh(x, y, value, cmap=_CHART_CMAP, norm=norm, shading="nearest", rasterized=True)
    for boundary in chart["boundaries"]:
        for ring in boundary:
            closed = np.vstack([ring, ring[:1]])
            ax.plot(closed[:, 0], closed[:, 1], color="black", lw=1.0)
    ratio = chart[f"{key}_ratio"]
    levels = [lev for lev in _RATIO_LEVELS if np.nanmax(ratio, initial=1.0) > lev]
    if levels:
        lines = ax.contour(x, y, ratio, levels=levels, colors="white", linewidths=0.8)
        ax.clabel(lines, fmt=lambda v: f"x{v:.2f}", fontsize=fontsize)
    ax.set_xlabel(r"$\rho_2^2$")
    ax.set_ylabel(r"$\rho_3^2$")
    return mesh


def fig_mode_change_chart(m=None, rho1_sq=(1.0, 4.0), *, samples=161):
    r"""The design chart: the least stroke of a change of assembly mode over the six-solution cells of slices.

    One row per slice :math:`\rho_1^2` of ``rho1_sq`` (a number or a sequence of at most four).
    Left, the least common upper limit of the legs (:math:`\rho_{\min} = 0`) that lets some two
    modes of an aspect join; right, the one that joins every mode of the aspect to every other;
    one colour scale, white contours of the ratio to the point's own longest leg. Default: the
    paper's example, the slices of Figures 5 and 6 (:math:`\rho_1^2 = 4` holds
    :math:`\rho^2 = (4, 4, 4)`).

    Returns
    -------
    matplotlib.figure.Figure
    """
    m = paper_example() if m is None else check_manipulator(m)
    levels = np.atleast_1d(np.asarray(rho1_sq, dtype=float)) if not isinstance(rho1_sq, str) else None
    if levels is None or levels.ndim != 1 or not 1 <= len(levels) <= 4:
        raise ValueError(f"rho1_sq must be a number or a sequence of one to four levels, got {rho1_sq!r}")
    charts = [mode_change_chart(m, float(c), samples=samples) for c in levels]
    norm = Normalize(min(np.nanmin(c["legs"]) for c in charts), max(np.nanmax(c["every"]) for c in charts))
    fig = new_figure(2.6 * len(charts) + 0.3)
    axes = np.atleast_2d(fig.subplots(len(charts), 2))
    for (left, right), chart in zip(axes, charts, strict=True):
        mesh = draw_mode_change_chart(left, chart, "stroke", norm=norm)
        left.set_title(rf"$\rho_1^2 = {chart['rho1_sq']:g}$: some change", fontsize=9)
        draw_mode_change_chart(right, chart, "every", norm=norm)
        right.set_title(rf"$\rho_1^2 = {chart['rho1_sq']:g}$: every change", fontsize=9)
    fig.tight_layout(rect=(0.0, 0.0, 0.86, 1.0))
    bar = fig.add_axes((0.88, 0.12, 0.025, 0.76))
    fig.colorbar(mesh, cax=bar, label=r"least stroke $\rho_{\max}$")
    return fig


def _checked_plan(plan):
    """``plan`` if it is a PathPlan, else a TypeError naming it."""
    if not isinstance(plan, PathPlan):
        raise TypeError(f"plan must be a PathPlan (from symmetric3rpr.plan_path), got {type(plan).__name__}")
    return plan


def draw_plan_legs(ax, plan, *, color="black", label=None):
    r"""Draw the three leg lengths :math:`\rho_i` of a plan against the fraction of its samples.

    The longest leg solid, the two others thinner; with the plan's limit (its ``limits``, if any)
    as a dashed line.
    """
    check_axes(ax)
    plan = _checked_plan(plan)
    x = np.linspace(0.0, 1.0, len(plan))
    rho = plan.rho
    ax.plot(x, rho.max(axis=1), color=color, lw=1.8, label=label)
    ax.plot(x, rho.min(axis=1), color=color, lw=0.8, alpha=0.6)
    if plan.limits is not None:
        ax.axhline(float(np.max(plan.limits.rho_max)), color=color, lw=1.0, ls="--")
    ax.set_xlim(0.0, 1.0)
    ax.set_xlabel("fraction of the plan's samples")
    ax.set_ylabel(r"longest and shortest leg $\rho$")


def draw_plan_track(ax, plan, *, color="black", label=None):
    r"""Draw the track :math:`(\psi \bmod 2\pi, r)` of a plan's poses (representatives :math:`g > 0`)."""
    check_axes(ax)
    poses = _checked_plan(plan).poses
    flip = poses[:, 2] < 0
    psi = np.mod(np.where(flip, poses[:, 0] + np.pi, poses[:, 0]), 2 * np.pi)
    r = np.where(flip, -poses[:, 1], poses[:, 1])
    jumps = np.flatnonzero(np.abs(np.diff(psi)) > np.pi)
    for k, part in enumerate(np.split(np.arange(len(psi)), jumps + 1)):
        ax.plot(psi[part], r[part], color=color, lw=2.0, label=label if k == 0 else None, zorder=7)
    ax.plot(psi[[0, -1]], r[[0, -1]], "o", color=color, ms=5, zorder=7)


def fig_stroke_plans(unlimited, limited, bands):
    r"""A plan without limits beside one inside a stroke: their legs, and their tracks over the admissible band.

    Parameters
    ----------
    unlimited, limited : PathPlan
        From :func:`symmetric3rpr.plan_path` without and with ``limits``.
    bands : dict
        :func:`symmetric3rpr.strokes.stroke_bands` of the limited plan's aspect and stroke.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = new_figure(3.4)
    left, right = fig.subplots(1, 2)
    draw_plan_legs(left, unlimited, color=_FREE_COLOR, label="without limits")
    draw_plan_legs(left, limited, color=_LIMITED_COLOR, label="inside the stroke")
    left.legend(fontsize=8, loc="upper left")
    draw_stroke_bands(right, bands)
    draw_plan_track(right, unlimited, color=_FREE_COLOR)
    draw_plan_track(right, limited, color=_LIMITED_COLOR)
    right.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    return fig


# ------------------------------------------------- the path explorer's stroke (issue 21)
_LEG_COLORS = ("tab:green", "tab:purple", "tab:brown")  # legs 1, 2, 3
_STROKE_FILL = "#c7e9c0"  # the admissible band of the legs, the shadow of the admissible box


def stroke_box_shadow(limits):
    r"""The shadow of the admissible box of ``limits`` in the :math:`(\delta_2, \delta_3)` plane: a hexagon.

    The box :math:`\rho_{\min,i}^2 \le \rho_i^2 \le \rho_{\max,i}^2` projected along
    :math:`(1, 1, 1)` by :math:`\delta_i = (\rho_i^2 - \rho_1^2)/4` (equations (7)-(8)): the
    :math:`(\delta_2, \delta_3)` of the joint points with every leg inside the limits at some level
    :math:`\nu`. A linear image of a box is the convex hull of the images of its eight corners (a
    zonotope: the slabs of :math:`\delta_2`, :math:`\delta_3` and :math:`\delta_3 - \delta_2`).

    Parameters
    ----------
    limits : tuple of float, array_like of shape (3, 2), or StrokeLimits
        As :func:`symmetric3rpr.strokes.stroke_limits` takes them.

    Returns
    -------
    ndarray, shape (K, 2)
        The corners of the hexagon, counter-clockwise, the first not repeated (K <= 6; fewer when
        the box is degenerate).
    """
    lim = stroke_limits(limits)
    corners = np.array([[a, b, c] for a in (0, 1) for b in (0, 1) for c in (0, 1)])  # which end of each leg
    ends = np.stack([lim.lo_sq, lim.hi_sq])  # (2, 3)
    rho_sq = ends[corners, np.arange(3)]  # (8, 3)
    return _convex_hull((rho_sq[:, 1:] - rho_sq[:, :1]) / 4.0)


def _convex_hull(points):
    """The convex hull of points (n, 2), counter-clockwise (Andrew's monotone chain)."""
    # exact duplicates only (the corners are computed alike): rounding to fixed decimals would
    # move the corners of a small box by more than their own rounding
    pts = np.unique(np.asarray(points, dtype=float), axis=0)
    if len(pts) <= 2:
        return pts

    def half(seq):
        out = []
        for p in seq:
            while len(out) >= 2 and _turn(out[-2], out[-1], p) <= 0:
                out.pop()
            out.append(p)
        return out[:-1]

    return np.array(half(pts) + half(pts[::-1]))


def _draw_stroke_band(ax, limits, reuse):
    """The band of the stroke behind the legs (its edges dashed; per leg, in the leg's colour, when
    the legs' limits differ); with ``reuse``, the band and edges of a previous call moved if of the
    same kind, else removed and made anew."""
    band = drawn_with_gid(ax, "stroke band") if reuse else []
    edges = drawn_with_gid(ax, "stroke edge") if reuse else []
    if limits is None:
        for artist in band + edges:
            artist.remove()
        return
    lim = stroke_limits(limits)
    lo, hi = lim.rho_min, lim.rho_max
    same = bool(np.all(lo == lo[0]) and np.all(hi == hi[0]))
    ys = [lo[0], hi[0]] if same else [y for i in range(3) for y in (lo[i], hi[i])]
    if len(edges) == len(ys) and bool(band) == same:
        if same:
            band[0].set_y(lo[0])
            band[0].set_height(hi[0] - lo[0])
        for edge, y in zip(edges, ys, strict=True):
            edge.set_ydata([y, y])
        return
    for artist in band + edges:
        artist.remove()
    if same:
        ax.axhspan(lo[0], hi[0], color=_STROKE_FILL, lw=0, zorder=0.5, label="the stroke", gid="stroke band")
    colors = ["0.3"] * 2 if same else [c for c in _LEG_COLORS for _ in range(2)]
    for y, color in zip(ys, colors, strict=True):
        ax.axhline(y, color=color, lw=1.0, ls="--", zorder=1, gid="stroke edge")


def _turn(o, a, b):
    """The cross product of a - o and b - o: positive for a left turn."""
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def draw_stroke_box(ax, limits, *, label="legs inside the stroke (any ν)", reuse=False):
    r"""Draw the shadow of the admissible box (:func:`stroke_box_shadow`) in the :math:`(\delta_2, \delta_3)` plane.

    Shaded, with a dashed outline, under everything else; it does not change the limits of ``ax``.
    With ``reuse``, the shadow a previous call drew on ``ax`` (its gid ``"stroke box"``) is given
    the new corners instead of a new patch being made (the path explorer's redraws).

    Returns
    -------
    matplotlib.patches.Polygon
    """
    reuse = flag("reuse", reuse)
    check_axes(ax)
    corners = stroke_box_shadow(limits)
    found = drawn_with_gid(ax, "stroke box") if reuse else []
    if found:
        found[0].set_xy(corners)
        found[0].set_label(label)
        return found[0]
    auto = ax.get_autoscale_on()
    ax.set_autoscale_on(False)
    (patch,) = ax.fill(corners[:, 0], corners[:, 1], facecolor=_STROKE_FILL, edgecolor="0.3", lw=1.0)
    patch.set_linestyle("--")
    patch.set_zorder(0.5)
    patch.set_label(label)
    patch.set_gid("stroke box")
    ax.set_autoscale_on(auto)
    return patch


def draw_legs_in_stroke(ax, plan, limits=None, *, reuse=False):
    r"""Draw the leg lengths :math:`\rho_1, \rho_2, \rho_3` of a plan sample by sample, over the stroke's band.

    The band :math:`[\rho_{\min}, \rho_{\max}]` shaded with dashed edges (per leg, in the leg's
    colour, when the legs' limits differ); ``limits`` by default the plan's own
    (:attr:`~symmetric3rpr.planning.PathPlan.limits`), none drawn if it has none. The vertical axis
    holds the legs and the band. With ``reuse``, the lines and band a previous call drew on ``ax``
    (found by their gids) are given the new plan's data instead of new artists being made (the
    path explorer's redraws; the band and its edges are made anew when their kind changes).

    Returns
    -------
    list of matplotlib.lines.Line2D
        The three legs' lines (their data: sample index, ``plan.rho[:, i]``).
    """
    reuse = flag("reuse", reuse)
    check_axes(ax)
    plan = _checked_plan(plan)
    limits = plan.limits if limits is None else limits
    s = np.arange(len(plan))
    rho = plan.rho
    top = float(np.max(rho))
    if limits is not None:
        top = max(top, float(np.max(stroke_limits(limits).rho_max)))
    _draw_stroke_band(ax, limits, reuse)
    found = [drawn_with_gid(ax, f"leg {i + 1}") for i in range(3)] if reuse else []
    if found and all(found):
        lines = [artists[0] for artists in found]
        for i, line in enumerate(lines):
            line.set_data(s, rho[:, i])
    else:
        lines = [
            ax.plot(
                s,
                rho[:, i],
                color=_LEG_COLORS[i],
                lw=1.5,
                label=rf"$\rho_{i + 1}$",
                zorder=3,
                gid=f"leg {i + 1}",
            )[0]
            for i in range(3)
        ]
    ax.set_xlim(0, max(len(plan) - 1, 1))
    ax.set_ylim(0.0, 1.08 * top)
    ax.set_xlabel("sample")
    return lines
