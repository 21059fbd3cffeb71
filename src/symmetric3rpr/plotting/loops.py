r"""A loop about a cusp (Section IV): the slice with the loop, the solutions along it, an animation.

Draws what :func:`symmetric3rpr.loops.cusp_loop` (the loop, the pose continued along it)
and :func:`symmetric3rpr.loops.loop_solutions` (the solutions of the direct kinematics of the
manipulator's aspect at every sample) return: nothing here is computed but where to write.
"""

from __future__ import annotations

import numpy as np
from matplotlib import animation

from .._validation import flag
from ..loops import LoopSolutions, example_loop, loop_solutions
from ..planning import PathPlan
from .animation import check_frames, fit_to_poses
from .draw import draw_manipulator, draw_slice, move_manipulator
from .style import (
    CONTENT_WIDTH_PX,
    GLIDE_COLOR,
    PLATFORM_COLOR,
    S1_COLOR,
    WIDTH,
    check_axes,
    drawn_with_gid,
    new_figure,
)

__all__ = ["draw_cusp_loop", "draw_loop_solutions", "draw_loop_margins", "fig_cusp_loop", "animate_cusp_loop"]

_OTHER_COLOR = "0.45"  # the two other solutions of the aspect
_END_COLOR = "tab:cyan"  # the manipulator at the end of the loop
_DET_COLOR = "tab:green"  # det J / (512 b h) along the loop


def _loop_and_solutions(plan):
    """``plan`` (the book's loop for None) and its :class:`LoopSolutions`."""
    plan = example_loop() if plan is None else plan
    if not isinstance(plan, PathPlan):
        raise TypeError(f"plan must be a PathPlan from loops.cusp_loop or None, got {type(plan).__name__}")
    return plan, loop_solutions(plan)


def _loop_arrows(ax, points, color, fractions=(0.3, 0.55, 0.8), reuse=False):
    """Arrows along a polyline at the given fractions of its samples (the direction of travel);
    with ``reuse``, those a previous call drew (gid ``"loop direction"``) moved there."""
    at = [max(1, int(f * (len(points) - 1))) for f in fractions]
    old = drawn_with_gid(ax, "loop direction") if reuse else []
    if len(old) == len(at):
        for arrow, i in zip(old, at, strict=True):
            arrow.xy, arrow.xyann = points[i], points[i - 1]
        return
    for arrow in old:
        arrow.remove()
    for i in at:
        ax.annotate(
            "",
            xy=points[i],
            xytext=points[i - 1],
            arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.2, "mutation_scale": 13},
            zorder=8,
            gid="loop direction",
        )


def draw_cusp_loop(ax, plan, solutions=None, *, pad=0.35, fontsize=9, reuse=False):
    r"""Draw the slice :math:`\rho_1^2 = c` of a loop with the loop about its cusp (Section IV).

    :math:`S_1` (blue) and :math:`S_2` (red) cut at :math:`\rho_1^2 = c` in the
    :math:`(\rho_2^2, \rho_3^2)` plane (:func:`~symmetric3rpr.plotting.draw_slice`, Figs. 5-6),
    the loop ``plan.rho_sq`` (black, with arrows), its start and end (one joint point), and the
    two points where it crosses :math:`S_1`, named by the arc of :math:`C` crossed (the label
    the manipulator leaves or takes, Section V). The view is the loop, widened by ``pad``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    plan : PathPlan
        A loop of :func:`symmetric3rpr.loops.cusp_loop`.
    solutions : LoopSolutions, optional
        :func:`symmetric3rpr.loops.loop_solutions` of ``plan`` (computed if not given).
    pad : float
        Margin about the loop, as a fraction of its size.
    fontsize : float
    reuse : bool
        Give the slice, the loop and its marks that a previous call drew on ``ax`` (found by their
        gids) the new loop's data instead of making new artists: the same picture, sooner (the
        path explorer's loops; ``fontsize`` is the first call's).

    Returns
    -------
    matplotlib.lines.Line2D
        The loop (its data is ``plan.rho_sq[:, 1:]``).
    """
    reuse = flag("reuse", reuse)
    ax = check_axes(ax)
    sols = loop_solutions(plan) if solutions is None else solutions
    c = float(plan.rho_sq[0, 0])
    draw_slice(ax, plan.manipulator, c, legend=False, reuse=reuse)
    pts = plan.rho_sq[:, 1:]
    found = [drawn_with_gid(ax, gid) for gid in ("loop", "start")] if reuse else []
    if found and all(found):
        line, start = found[0][0], found[1][0]
        line.set_data(pts[:, 0], pts[:, 1])
        start.set_data([pts[0, 0]], [pts[0, 1]])
    else:
        (line,) = ax.plot(pts[:, 0], pts[:, 1], color="k", lw=1.4, zorder=7, gid="loop", label="loop")
        ax.plot(*pts[0], "s", color=GLIDE_COLOR, ms=7, zorder=9, gid="start")
    _loop_arrows(ax, pts, "k", reuse=reuse)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    size = float(np.max(hi - lo))
    _name_crossings(ax, plan, pts, sols.crossings[:2], size, fontsize, reuse)
    ax.set_xlim(lo[0] - pad * size, hi[0] + pad * size)
    ax.set_ylim(lo[1] - pad * size, hi[1] + pad * size)
    ax.set_aspect("equal", adjustable="box")
    return line


def _name_crossings(ax, plan, pts, crossings, size, fontsize, reuse):
    """The points where the loop crosses S1, each named by the arc of C it crosses (with ``reuse``,
    the marks and names a previous call drew moved there if there are as many)."""
    names = (plan.start_label, plan.goal_label)
    ends = [0.5 * (pts[i] + pts[i + 1]) for i in crossings]
    marks = drawn_with_gid(ax, "crossing") if reuse else []
    texts = drawn_with_gid(ax, "crossing name") if reuse else []
    if len(marks) != len(ends) or len(texts) != len(ends):
        for artist in marks + texts:
            artist.remove()
        marks, texts = [], []
    for k, q in enumerate(ends):
        left = q[0] <= max(e[0] for e in ends) and len(ends) == 2 and q[0] < ends[1 - k][0]
        t = q + np.array([-0.06 if left else 0.06, -0.06]) * size
        if marks:
            marks[k].set_data([q[0]], [q[1]])
            texts[k].set_position(t)
            texts[k].set_text(f"arc {names[k]}")
            texts[k].set_horizontalalignment("right" if left else "left")
            continue
        ax.plot(*q, "o", ms=5, mfc="white", mec=S1_COLOR, zorder=9, gid="crossing")
        ax.text(
            t[0],
            t[1],
            f"arc {names[k]}",
            color=S1_COLOR,
            fontsize=fontsize,
            ha="right" if left else "left",
            va="top",
            zorder=9,
            bbox={"fc": "white", "ec": "none", "pad": 0.5, "alpha": 0.8},
            gid="crossing name",
        )


def _along(solutions):
    """Where each sample is drawn along the loop: the two parts inside the wedge and the part
    outside C each get their share of the axis (0-1/4, 1/4-3/4, 3/4-1), linear in the samples."""
    n = len(solutions.fraction)
    if len(solutions.crossings) != 2:
        return solutions.fraction, None
    knots = np.array([0.0, solutions.crossings[0] + 0.5, solutions.crossings[1] + 0.5, n - 1.0])
    return np.interp(np.arange(n), knots, [0.0, 0.25, 0.75, 1.0]), (0.25, 0.75)


def _modulo_half_turn(psi_deg):
    """``psi_deg`` (N, 3) modulo 180 in the window [w, w + 180) that the curves cross least
    (whole degrees w), with NaN inserted where a curve still wraps: the same poses, drawn."""
    windows = np.arange(0.0, 180.0)
    wrapped = windows[:, None, None] + np.mod(psi_deg[None] - windows[:, None, None], 180.0)
    jumps = np.nansum(np.abs(np.diff(wrapped, axis=1)) > 90.0, axis=(1, 2))
    out = wrapped[int(np.argmin(jumps))]
    out[1:][np.abs(np.diff(out, axis=0)) > 90.0] = np.nan
    return out


def _loop_axis(ax, solutions):
    """The checked axes and solutions of a drawing along a loop, its plan, abscissae and cuts."""
    ax = check_axes(ax)
    if not isinstance(solutions, LoopSolutions):
        raise TypeError(
            f"solutions must be a LoopSolutions (loops.loop_solutions), got {type(solutions).__name__}"
        )
    s, cuts = _along(solutions)
    return ax, solutions.plan, s, cuts


def _along_the_loop(ax, plan, cuts, fontsize):
    """The abscissa along a loop (start, the two arcs crossed, end), its label, ticks and grid."""
    ax.set_xlim(-0.04, 1.04)
    if cuts:
        ax.set_xticks(
            [0.0, *cuts, 1.0], ["start", f"arc {plan.start_label}", f"arc {plan.goal_label}", "end"]
        )
    ax.set_xlabel("along the loop (not to scale)", fontsize=fontsize)
    ax.tick_params(labelsize=fontsize)
    ax.grid(True, axis="y", lw=0.4, alpha=0.4)


def draw_loop_solutions(ax, solutions, *, fontsize=9, legend=True):
    r"""Draw :math:`\psi` of the three solutions of the manipulator's aspect along a loop.

    From :func:`symmetric3rpr.loops.loop_solutions`, sample by sample along the loop: the
    manipulator's pose (orange, continuous) and the two other solutions of its aspect (grey),
    :math:`\psi` modulo :math:`180°` (:math:`(\psi + \pi, -r, -g)` is the same pose),
    which exist inside the cusp's wedge only: they merge on :math:`\Sigma_1` where the loop
    crosses the first branch of :math:`C` and are born again, as a pair, at the second (dotted
    lines). At the end (star) the manipulator is where one of the others was at the start
    (dash-dotted line). The axis is not to scale: the two short parts of the loop inside the
    wedge get a quarter of it each, the part outside :math:`C` the half between.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    solutions : LoopSolutions
    fontsize : float
    legend : bool

    Returns
    -------
    list of matplotlib.lines.Line2D
        The manipulator's curve, then the two others (:math:`\psi` in degrees).
    """
    legend = flag("legend", legend)
    ax, plan, s, cuts = _loop_axis(ax, solutions)
    psi = _modulo_half_turn(np.degrees(solutions.poses[..., 0]))
    lines = ax.plot(s, psi[:, 0], color=PLATFORM_COLOR, lw=2.4, zorder=5, label="manipulator")
    for j in (1, 2):
        lines += ax.plot(
            s, psi[:, j], color=_OTHER_COLOR, lw=1.3, ls="--", zorder=4, label="other two" if j == 1 else None
        )
    for x in cuts or ():
        ax.axvline(x, color=S1_COLOR, lw=0.9, ls=":", zorder=2)
    ax.plot(np.zeros(3), psi[0], "o", ms=5, mfc="white", mec="k", zorder=6)
    ax.axhline(psi[0, solutions.arrives_at], color=GLIDE_COLOR, lw=0.8, ls="-.", zorder=1)
    ax.plot(1.0, psi[-1, 0], "*", color=GLIDE_COLOR, ms=10, zorder=6)
    _along_the_loop(ax, plan, cuts, fontsize)
    ax.set_ylabel("ψ (degrees, modulo 180)", fontsize=fontsize)
    if legend:
        ax.legend(loc="center left", bbox_to_anchor=(0.0, 0.32), fontsize=fontsize, framealpha=0.9)
    return lines


def draw_loop_margins(ax, solutions, *, fontsize=9, legend=True):
    r"""Draw :math:`\det J / (512\,bh)` and :math:`g` of the manipulator along a loop, against 0.

    From :func:`symmetric3rpr.loops.loop_solutions` (``det_j`` and ``g``), on the axis of
    :func:`draw_loop_solutions`: :math:`\det J = 512\,bh\,g\,(r_\Gamma(\psi) - r)` (equation
    (11)) vanishes on :math:`\Sigma_1` and :math:`\Sigma_2`, :math:`g` on :math:`\Sigma_2`.
    Neither curve meets the zero line (black), not even where the loop crosses :math:`S_1`
    (dotted lines): the pose never meets a singularity, though the joint path crosses
    :math:`S_1` twice. The smallest value of each is marked.

    Parameters
    ----------
    ax, solutions, fontsize, legend
        As for :func:`draw_loop_solutions`.

    Returns
    -------
    list of matplotlib.lines.Line2D
        The curves of :math:`\det J / (512\,bh)` and of :math:`g`.
    """
    legend = flag("legend", legend)
    ax, plan, s, cuts = _loop_axis(ax, solutions)
    lines = ax.plot(
        s, solutions.det_j, color=_DET_COLOR, lw=2.0, zorder=5, gid="det_j", label=r"$\det J\,/\,(512\,bh)$"
    )
    lines += ax.plot(s, solutions.g, color=GLIDE_COLOR, lw=1.6, ls="--", zorder=5, gid="g", label="$g$")
    ax.axhline(0.0, color="k", lw=1.0, zorder=3, gid="zero")
    for x in cuts or ():
        ax.axvline(x, color=S1_COLOR, lw=0.9, ls=":", zorder=2)
    for line, values in zip(lines, (solutions.det_j, solutions.g), strict=True):
        i = int(np.argmin(np.abs(values)))
        ax.plot(s[i], values[i], "o", ms=5, mfc="white", mec=line.get_color(), zorder=6)
    top = max(float(np.max(np.abs(solutions.det_j))), float(np.max(np.abs(solutions.g))))
    ax.set_ylim(-0.25 * top, 1.15 * top) if min(
        np.min(solutions.det_j), np.min(solutions.g)
    ) > 0 else ax.set_ylim(-1.15 * top, 1.15 * top)
    _along_the_loop(ax, plan, cuts, fontsize)
    if legend:
        ax.legend(loc="lower center", ncol=2, fontsize=fontsize, framealpha=0.9)
    return lines


def _draw_pose(ax, plan, k, color, fontsize):
    """The manipulator at pose ``k`` of the loop (0: start, -1: end), in the limits of both."""
    m = plan.manipulator
    draw_manipulator(ax, m, plan.poses[k], color=color, label_points=False)
    fit_to_poses(ax, m, plan.poses[[0, -1]], pad=0.08)
    ax.tick_params(labelsize=fontsize)
    ax.xaxis.label.set_fontsize(fontsize)
    ax.yaxis.label.set_fontsize(fontsize)


def fig_cusp_loop(plan=None):
    r"""A loop about a cusp that changes the assembly mode without meeting a singularity (Section IV).

    (a) The slice :math:`\rho_1^2 = c` with the loop (:func:`draw_cusp_loop`); (b) :math:`\psi` of
    the three solutions of the manipulator's aspect along it (:func:`draw_loop_solutions`);
    (c) :math:`\det J / (512\,bh)` and :math:`g` along it, against zero
    (:func:`draw_loop_margins`): neither vanishes; (d), (e) the manipulator at the start and
    at the end of the loop: the same leg lengths, two assembly modes.

    Parameters
    ----------
    plan : PathPlan, optional
        A loop of :func:`symmetric3rpr.loops.cusp_loop`; default
        :func:`symmetric3rpr.loops.example_loop` (cusp 1 of the slice :math:`\rho_1^2 = 4`).

    Returns
    -------
    matplotlib.figure.Figure
    """
    plan, sols = _loop_and_solutions(plan)
    fig = new_figure(6.1, width=WIDTH)
    fig.subplots_adjust(left=0.1, right=0.985, bottom=0.08, top=0.955, hspace=0.4)
    top, bottom = fig.add_gridspec(2, 1, height_ratios=(1.1, 1.0))
    ax_s, ax_psi = (fig.add_subplot(g) for g in top.subgridspec(1, 2, wspace=0.45))
    left, right = bottom.subgridspec(1, 2, width_ratios=(1.0, 1.25), wspace=0.3)
    ax_det = fig.add_subplot(left)
    ax_start, ax_end = (fig.add_subplot(g) for g in right.subgridspec(1, 2, wspace=0.08))
    draw_cusp_loop(ax_s, plan, sols)
    ax_s.tick_params(labelsize=9)
    ax_s.set_title(f"(a) slice $\\rho_1^2 = {plan.rho_sq[0, 0]:g}$", fontsize=10)
    draw_loop_solutions(ax_psi, sols)
    ax_psi.set_xlabel("")
    ax_psi.set_title("(b) the solutions of its aspect", fontsize=10)
    draw_loop_margins(ax_det, sols)
    ax_det.set_title("(c) neither vanishes", fontsize=10)
    _draw_pose(ax_start, plan, 0, None, 9)
    ax_start.set_title(f"(d) start, label {plan.start_label}", fontsize=10)
    _draw_pose(ax_end, plan, -1, _END_COLOR, 9)
    ax_end.set_ylabel("")
    ax_end.tick_params(labelleft=False)
    ax_end.set_title(f"(e) end, label {plan.goal_label}", fontsize=10)
    return fig


def animate_cusp_loop(plan=None, *, frames=60, interval=80, dpi=None):
    r"""Animate the manipulator going round a cusp and arriving in another assembly mode.

    Left, the manipulator at the poses of the loop (continued, ``plan.poses``), over a faint
    copy of its start pose; middle, the slice with the loop (:func:`draw_cusp_loop`) and the
    current joint point; right, :math:`\psi` of the solutions of its aspect
    (:func:`draw_loop_solutions`) with the current sample. The title gives the label, the
    number of solutions of the aspect and :math:`\det J / (512\,bh)`, which never vanishes. At the last
    frame the leg lengths are those of the first and the pose is another.

    Parameters
    ----------
    plan : PathPlan, optional
        A loop of :func:`symmetric3rpr.loops.cusp_loop`; default
        :func:`symmetric3rpr.loops.example_loop`.
    frames : int
        Number of frames (at least 2), evenly spaced along the loop's samples.
    interval : float
        Milliseconds between frames.
    dpi : float, optional
        Default: one pixel of a frame per CSS pixel of the book's content width.

    Returns
    -------
    matplotlib.animation.FuncAnimation
        The artists are drawn once and moved in place at every frame.
    """
    plan, sols = _loop_and_solutions(plan)
    frames, interval, dpi = check_frames(frames, interval, dpi)
    m = plan.manipulator
    index = np.unique(np.linspace(0, len(plan) - 1, frames).round().astype(int))
    poses = plan.poses[index]
    fig = new_figure(3.0, width=CONTENT_WIDTH_PX / dpi, dpi=dpi)
    fig.subplots_adjust(left=0.06, right=0.99, bottom=0.17, top=0.82, wspace=0.36)
    ax_m, ax_s, ax_psi = fig.subplots(1, 3, width_ratios=(1.0, 1.0, 1.1))
    draw_manipulator(ax_m, m, plan.poses[0], label_points=False, alpha=0.25, base=False)
    arts = draw_manipulator(ax_m, m, poses[0], label_points=False)
    fit_to_poses(ax_m, m, plan.poses, pad=0.08)
    draw_cusp_loop(ax_s, plan, sols, fontsize=8)
    draw_loop_solutions(ax_psi, sols, fontsize=8, legend=False)
    for ax in (ax_m, ax_s, ax_psi):
        ax.tick_params(labelsize=8)
        ax.xaxis.label.set_fontsize(8)
        ax.yaxis.label.set_fontsize(8)
    (dot,) = ax_s.plot(*plan.rho_sq[index[0], 1:], "o", color="tab:orange", mec="k", ms=7, zorder=10)
    along = _along(sols)[0]
    shown = ax_psi.lines[0].get_ydata()  # the manipulator's psi as drawn (modulo 180 degrees)
    (now,) = ax_psi.plot(
        [along[index[0]]], [shown[index[0]]], "o", color="tab:orange", mec="k", ms=7, zorder=10
    )
    for ax, name in (
        (ax_m, "the manipulator (start: faint)"),
        (ax_s, f"slice \u03c1\u2081\u00b2 = {plan.rho_sq[0, 0]:g}"),
        (ax_psi, "\u03c8 of the solutions of its aspect"),
    ):
        ax.set_title(name, fontsize=8)
    title = fig.suptitle("", fontsize=9)
    dets = sols.det_j[index]  # det J / (512 b h) of the poses shown

    def update(k):
        i = index[k]
        move_manipulator(arts, m, poses[k])
        dot.set_data([plan.rho_sq[i, 1]], [plan.rho_sq[i, 2]])
        now.set_data([along[i]], [shown[i]])
        where = (
            "back at the start's leg lengths"
            if k == len(index) - 1
            else f"{sols.count[i]} solution{'s' if sols.count[i] > 1 else ''} in its aspect"
        )
        title.set_text(
            f"\u03c1\u2081\u00b2 = {plan.rho_sq[i, 0]:g}: label {plan.labels[i]}, "
            f"det J/(512bh) = {dets[k]:.3f}  ({where})"
        )
        return [arts["platform"], arts["legs"], arts["joints"], dot, now, title]

    update(0)
    return animation.FuncAnimation(fig, update, frames=len(index), interval=interval, blit=False, repeat=True)
