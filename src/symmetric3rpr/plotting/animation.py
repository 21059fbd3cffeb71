r"""Animations of the manipulator: artists drawn once, then moved in place at every frame.

:func:`animate_plan` plays a plan of :mod:`~symmetric3rpr.planning` (the
non-singular change of assembly mode of Section V); :func:`fit_to_poses` fixes
the view of any animated manipulator (also used by the path explorer).
"""

from __future__ import annotations

import numpy as np
from matplotlib import animation

from .._validation import count, finite_scalar
from ..singularities import jacobian_determinant
from .draw import draw_manipulator, draw_nu_section, draw_path, move_manipulator
from .style import CONTENT_WIDTH_PX, WIDTH, new_figure, plan_or_example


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


update_manipulator = move_manipulator  # its former name here (the animations' frame update)


def check_frames(frames, interval, dpi):
    """The frame arguments of the animations (:func:`animate_plan` and the loop's), checked.

    Parameters
    ----------
    frames : int
        At least 2.
    interval : float
        Positive: milliseconds between frames.
    dpi : float or None
        Positive; None: the book's content width (``CONTENT_WIDTH_PX`` of
        :mod:`symmetric3rpr.plotting.style`).

    Returns
    -------
    frames, interval, dpi

    Raises
    ------
    TypeError
        ``frames`` not an integer, ``interval`` or ``dpi`` not a real number.
    ValueError
        Naming the argument that is not as above.
    """
    frames = count("frames", frames, 2)
    interval = finite_scalar("interval", interval)
    if interval <= 0:
        raise ValueError(f"interval must be positive, got {interval}")
    dpi = CONTENT_WIDTH_PX / (WIDTH + 0.5) if dpi is None else finite_scalar("dpi", dpi)
    if dpi <= 0:
        raise ValueError(f"dpi must be positive, got {dpi}")
    return int(frames), interval, dpi


def animate_plan(plan=None, *, frames=60, interval=80, dpi=None):
    r"""Animate the manipulator executing a plan: a non-singular change of assembly mode.

    Left, the manipulator at the poses of the plan (:attr:`PathPlan.poses`, by
    continuation); right, the section :math:`\nu = ` ``plan.nu`` (Fig. 8) with the
    path (Fig. 11) and the current point of the joint space in it. The title
    gives the current label (Section V), :math:`\nu` and :math:`\det J`, which
    never vanishes.

    Parameters
    ----------
    plan : PathPlan, optional
        Default :func:`symmetric3rpr.example_plan.paper_example_plan`.
    frames : int
        Number of frames (at least 2), evenly spaced along the plan's samples.
    interval : float
        Milliseconds between frames.
    dpi : float, optional
        Resolution of the frames. Default: one pixel of a frame per CSS pixel
        of the book's content width (``CONTENT_WIDTH_PX``), which the player
        of :func:`~symmetric3rpr.plotting._offline_player.animation_html` fills.

    Returns
    -------
    matplotlib.animation.FuncAnimation
        Turn it into an offline HTML player with
        :func:`~symmetric3rpr.plotting._offline_player.animation_html`.
    """
    plan = plan_or_example(plan)
    frames, interval, dpi = check_frames(frames, interval, dpi)
    m = plan.manipulator
    index = np.unique(np.linspace(0, len(plan) - 1, frames).round().astype(int))
    poses = plan.poses[index]
    # A fixed layout: a layout engine would lay the figure out again at every frame.
    fig = new_figure(3.5, width=WIDTH + 0.5, dpi=dpi)
    fig.subplots_adjust(left=0.08, right=0.99, bottom=0.14, top=0.88, wspace=0.22)
    ax_m, ax_p = fig.subplots(1, 2, width_ratios=(1.0, 1.15))
    arts = draw_manipulator(ax_m, m, poses[0], fontsize=8, mathtext=False)
    fit_to_poses(ax_m, m, poses, pad=0.12)
    draw_nu_section(ax_p, m, plan.nu, legend=False, avoid=plan.delta[plan.travel])
    draw_path(ax_p, plan, annotate=False, color="0.3")
    ax_p.set_aspect("equal", adjustable="box")
    (dot,) = ax_p.plot(*plan.delta[index[0]], "o", color="tab:orange", mec="k", ms=8, zorder=10)
    title = fig.suptitle("", fontsize=10)
    dets = jacobian_determinant(m, poses[:, 0], poses[:, 1], poses[:, 2])
    # Plain unicode, not mathtext: a new string at every frame would be parsed every time.
    phase = ("rising along (1, 1, 1)", f"at \u03bd = {plan.nu:g}", "coming down to the goal")

    def update(k):
        i = index[k]
        move_manipulator(arts, m, poses[k])
        dot.set_data([plan.delta[i, 0]], [plan.delta[i, 1]])
        title.set_text(
            f"label {plan.labels[i]},  \u03bd = {plan.nu_samples[i]:.2f},  "
            f"det J = {dets[k]:.3g}   ({phase[int(plan.phase[i])]})"
        )
        return [arts["platform"], arts["legs"], arts["joints"], dot, title, *arts["labels"]]

    update(0)
    return animation.FuncAnimation(fig, update, frames=len(index), interval=interval, blit=False, repeat=True)
