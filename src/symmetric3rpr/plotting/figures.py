r"""The paper's figures, in the paper's order: each calls the mathematics, then draws.

One ``fig_*`` function per figure (Figs. 1-11), each returning a new
:class:`~symmetric3rpr.plotting.style.PaperFigure` composed from the drawing
functions of :mod:`~symmetric3rpr.plotting.draw`. With ``m=None`` they draw the
paper's example :math:`b = 1, d = 0, h = 1`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.patches import Patch
from matplotlib.ticker import MaxNLocator

from .._validation import count, finite_scalar, flag, level
from ..assembly_modes import length_scale, pose_values
from ..cells import LEVEL_FLOOR, LEVELS
from ..cusps import bifurcation_values_grid
from ..example import GOAL_POSE, manipulator_or_example
from ..surfaces import cusp_lines, sigma1
from .draw import (
    draw_assembly_modes,
    draw_deltoid,
    draw_glide,
    draw_leg_lengths,
    draw_manipulator,
    draw_nu_section,
    draw_path,
    draw_slice,
    draw_slice_3d,
    draw_surface,
    draw_tangency_inset,
    draw_triangle_dimensions,
)
from .style import (
    BIFURCATION_COLORS,
    CUSP_COLOR,
    S1_COLOR,
    S2_COLOR,
    WIDTH,
    check_pose,
    extent,
    few_ticks,
    geometry_text,
    new_figure,
    nice_axes,
    plan_or_example,
)

DRAWING_POSE = (0.8, 1.2, 0.3)  # Figs. 1 and 2: platform clear of the base


def _single_axes_figure(height):
    """A new figure of the usual width with one planar axes, laid out by matplotlib."""
    fig = new_figure(height, layout="constrained")
    return fig, fig.add_subplot()


def _manipulator_and_pose(m, pose, default):
    """The manipulator (the paper's example for None) and the pose (``default`` for None)."""
    return manipulator_or_example(m), default if pose is None else check_pose(pose)


# ------------------------------------------------------------ Figs. 1, 2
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
    m, pose = _manipulator_and_pose(m, pose, DRAWING_POSE)
    fig, ax = _single_axes_figure(5.2)
    draw_manipulator(ax, m, pose, label_points=True)
    B = m.platform(*pose)
    off = 0.07 * extent(np.concatenate([m.base, B]))
    draw_triangle_dimensions(ax, m.base[0], np.array([1.0, 0.0]), m, np.sign(m.h), off)
    u = (B[1] - B[0]) / m.b
    draw_triangle_dimensions(ax, B[0], u, m, -np.sign(m.h), off, say_d_zero=False)
    ax.set_title(f"A symmetric 3-R$\\underline{{P}}$R manipulator ({geometry_text(m)})", fontsize=11)
    nice_axes(ax, "$x$", "$y$")
    ax.margins(x=0.12, y=0.14)
    return fig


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
    m, pose = _manipulator_and_pose(m, pose, DRAWING_POSE)
    fig, ax = _single_axes_figure(5.6)
    draw_manipulator(ax, m, pose)
    draw_glide(ax, m, pose)
    ax.set_title(
        f"Glide reflection $(\\psi, r, g) = ({np.degrees(pose[0]):.0f}^\\circ, {pose[1]:g}, {pose[2]:g})$",
        fontsize=11,
    )
    nice_axes(ax, "$x$", "$y$")
    ax.margins(x=0.08, y=0.1)
    return fig


# ------------------------------------------------------------------- Fig. 3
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
    show_circle = flag("show_circle", show_circle)
    m = manipulator_or_example(m)
    fig, ax = _single_axes_figure(5.6)
    draw_deltoid(ax, m, show_cusps=True, show_circle=show_circle, arc_labels=True, label="$C$")
    nice_axes(ax, r"$\delta_2$", r"$\delta_3$")
    ax.legend(loc="best", fontsize=9, framealpha=0.9)
    ax.set_title(f"The curve $C$ ({geometry_text(m)})", fontsize=11)
    return fig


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
    m = manipulator_or_example(m)
    g_max = finite_scalar("g_max", g_max)
    if g_max <= 0:
        raise ValueError(f"g_max must be positive, got {g_max}")
    fig = new_figure(4.2)
    fig.subplots_adjust(left=-0.06, right=0.96, bottom=-0.03, top=1.02)
    ax = fig.add_subplot(projection="3d")
    psi = np.linspace(-np.pi / 2, np.pi / 2, n_psi)
    P, G = np.meshgrid(psi, np.linspace(-g_max, g_max, n_g))
    s1 = sigma1(m, P, G)
    draw_surface(
        ax, s1[..., 0], s1[..., 1], s1[..., 2], S1_COLOR, alpha=0.6, lw=0.15, edgecolor="navy", strides=(2, 2)
    )
    r_lo, r_hi = float(s1[..., 1].min()), float(s1[..., 1].max())
    pad = 0.25 * (r_hi - r_lo)
    PP, RR = np.meshgrid(psi, np.linspace(r_lo - pad, r_hi + pad, 9))
    draw_surface(
        ax, PP, RR, 0.0 * PP, S2_COLOR, alpha=0.35, lw=0.2, edgecolor="darkred", strides=(2, 6), shade=False
    )
    for ln in cusp_lines(m, np.linspace(-g_max, g_max, 2)):
        ax.plot(ln[:, 0], ln[:, 1], ln[:, 2], color=CUSP_COLOR, lw=2.4, zorder=10)
    ax.set_xlabel(r"$\psi$")
    ax.set_ylabel(r"$r$")
    ax.set_zlabel(r"$g$")
    ax.set_xticks(
        [-np.pi / 2, -np.pi / 4, 0, np.pi / 4, np.pi / 2],
        [r"$-\pi/2$", r"$-\pi/4$", "0", r"$\pi/4$", r"$\pi/2$"],
    )
    ax.yaxis.set_major_locator(MaxNLocator(4))  # r: few enough ticks not to overlap at this angle
    ax.view_init(elev=22, azim=-58)
    ax.set_proj_type("ortho")
    ax.set_box_aspect((1.6, 1.0, 0.8), zoom=1.15)
    fig.suptitle(r"$\Sigma_1$ (blue), $\Sigma_2$ (red) and the lines of cusps (black)", fontsize=10, y=0.97)
    return fig


# -------------------------------------------------------------- Figs. 5, 6
def fig_slices(m=None, rho1_sq=1.0):
    r"""Figs. 5 (:math:`c = 1`) and 6 (:math:`c = 4`): :math:`S_1` (blue) and :math:`S_2` (red) cut at :math:`\rho_1^2 = c`.

    Left: the surfaces in the joint space :math:`(\rho_1^2, \rho_2^2, \rho_3^2)`
    up to the cut, :math:`S_1` parameterised by :math:`(\psi, g)`
    (:func:`symmetric3rpr.surfaces.s1_points`), :math:`S_2` by
    :math:`(\psi, r)` (:func:`~symmetric3rpr.surfaces.s2_points`, equations
    (15)-(17)), with the half-lines of cusps in black. Right: the cut curves in
    the :math:`(\rho_2^2, \rho_3^2)` plane
    (:func:`~symmetric3rpr.plotting.draw_slice`), with an inset magnifying where
    the slice of :math:`S_1` ends, tangent to that of :math:`S_2`, when it has ends
    (:func:`~symmetric3rpr.plotting.draw.draw_tangency_inset`; Fig. 5).

    Parameters
    ----------
    m : Manipulator, optional
    rho1_sq : float
        The level :math:`c > 0`, in the range of :func:`symmetric3rpr.cells.slice_cells`
        (``cells.LEVELS`` times ``length_scale(m)**2``; below, the surfaces of the 3D panel are
        flat in floating point).

    Returns
    -------
    matplotlib.figure.Figure
        Two axes: a 3D one and a planar one.
    """
    m = manipulator_or_example(m)
    c = level("rho1_sq", rho1_sq, LEVELS[1], length_scale(m), "length_scale(m)", LEVELS[0], LEVEL_FLOOR)
    fig = new_figure(3.7, width=WIDTH + 0.5)
    fig.subplots_adjust(left=0.0, right=0.98, bottom=0.13, top=0.92, wspace=0.12)
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    draw_slice_3d(ax3, m, c)
    ax2 = fig.add_subplot(1, 2, 2)
    count = draw_slice(ax2, m, c)
    draw_tangency_inset(ax2, m, c)
    ax2.set_title(f"cut at $\\rho_1^2 = {c:g}$: {count} cusp{'s' if count != 1 else ''}", fontsize=10)
    ax3.set_title(rf"$S_1$, $S_2$ for $\rho_1^2 \leq {c:g}$ ($\rho_1^2$ vertical)", fontsize=10)
    return fig


# ------------------------------------------------------------------- Fig. 7
def _check_ranges(b, d_range, h_range, n):
    """The arguments of Fig. 7 as floats, or ValueError naming the one that is wrong."""
    b = finite_scalar("b", b)
    if b <= 0:
        raise ValueError(f"b must be positive, got {b}")
    d_lo, d_hi = (finite_scalar("d_range", v) for v in d_range)
    h_lo, h_hi = (finite_scalar("h_range", v) for v in h_range)
    if not (d_lo < d_hi and h_lo < h_hi):
        raise ValueError("d_range and h_range must be increasing pairs")
    if h_lo <= 0 < h_hi or h_lo < 0 <= h_hi:
        raise ValueError("h_range must not contain 0 (h = 0 makes the base flat)")
    n = count("n", n, 4)
    return b, (d_lo, d_hi), (h_lo, h_hi)


def _bifurcation_axes(a):
    """Labels (upright), ticks and view shared by the two panels of Fig. 7."""
    a.set_xlabel("$h$", labelpad=-2)
    a.set_ylabel("$d$", labelpad=-2)
    a.set_zlabel(r"$\rho_1^2$", labelpad=-2)
    for axis in (a.xaxis, a.yaxis, a.zaxis):
        axis.set_rotate_label(False)
        axis.label.set_rotation(0)
    a.tick_params(labelsize=8.5, pad=0)
    few_ticks(a, 4)
    a.view_init(elev=24, azim=-130)
    a.set_box_aspect(None, zoom=0.9)


def fig_bifurcation_values(b=1.0, *, d_range=(-0.5, 1.5), h_range=(0.25, 2.0), n=61, z_max=4.0):
    r"""Fig. 7: the bifurcation values :math:`\beta_1 \le \beta_2 \le \beta_3` as functions of :math:`(h, d)`.

    :math:`\beta_k = 4 r_\mathrm{cusp}^2` are the :math:`\rho_1^2` of the
    origins of the half-lines of cusps (Section IV; equations (11) and (14)),
    :func:`symmetric3rpr.cusps.bifurcation_values_grid` on a grid. Green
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
    b, (d_lo, d_hi), (h_lo, h_hi) = _check_ranges(b, d_range, h_range, n)
    fig = new_figure(3.9, width=WIDTH + 0.5)
    fig.subplots_adjust(left=0.04, right=0.96, bottom=0.1, top=0.93, wspace=0.12)
    H, D = np.meshgrid(np.linspace(h_lo, h_hi, n), np.linspace(d_lo, d_hi, n))
    beta = bifurcation_values_grid(b, D, H)
    if z_max is None:
        z_max = float(np.nanpercentile(beta[..., 2], 95))
    z_max = finite_scalar("z_max", z_max)
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    # beta_2 and beta_3 translucent, so that the surfaces below them show through.
    for k, alpha in enumerate((0.95, 0.6, 0.3)):
        z = np.where(beta[..., k] <= z_max, beta[..., k], np.nan)
        ax.plot_surface(
            H,
            D,
            z,
            color=BIFURCATION_COLORS[k],
            alpha=alpha,
            lw=0.1,
            edgecolor="0.3",
            rstride=3,
            cstride=3,
            shade=True,
        )
    ax.set_zlim(0.0, z_max)
    ax.set_title(f"(a) $b = {b:g}$", fontsize=10)
    # (b): detail of beta_1 and beta_2 for 0 <= d <= b.
    axb = fig.add_subplot(1, 2, 2, projection="3d")
    H2, D2 = np.meshgrid(np.linspace(h_lo, h_hi, n), np.linspace(0.0, b, n))
    beta2 = bifurcation_values_grid(b, D2, H2)
    for k in range(2):
        axb.plot_surface(
            H2,
            D2,
            beta2[..., k],
            color=BIFURCATION_COLORS[k],
            alpha=0.85,
            lw=0.15,
            edgecolor="0.3",
            rstride=3,
            cstride=3,
            shade=True,
        )
    axb.set_title(f"(b) $\\beta_1, \\beta_2$ for $0 \\leq d \\leq {b:g}$", fontsize=10)
    for a in (ax, axb):
        _bifurcation_axes(a)
    fig.legend(
        handles=[Patch(color=c_, label=rf"$\beta_{k + 1}$") for k, c_ in enumerate(BIFURCATION_COLORS)],
        loc="lower center",
        ncols=3,
        fontsize=9,
        frameon=False,
    )
    return fig


# ------------------------------------------------------------------- Fig. 8
def fig_nu_section(m=None, nu=8.0):
    r"""Fig. 8: the section :math:`\nu = 8` of the singular surfaces, with the labels 0-3.

    For large :math:`\nu` the section of :math:`S_2` is an oval around the
    deltoid :math:`C` (the section of :math:`S_1`); the arcs of :math:`C` are
    labelled 1, 2, 3 and the region between the two curves 0 (Section V).
    See :func:`~symmetric3rpr.plotting.draw_nu_section`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    m = manipulator_or_example(m)
    fig, ax = _single_axes_figure(5.6)
    sec = draw_nu_section(ax, m, nu)
    ax.set_title(f"The section $\\nu = {sec.nu:g}$ ({geometry_text(m)})", fontsize=11)
    return fig


# ------------------------------------------------------------------- Fig. 9
def fig_assembly_modes(m=None, g=0.4):
    r"""Fig. 9: the four sorts of assembly modes in each aspect, in a section :math:`g` = const.

    See :func:`~symmetric3rpr.plotting.draw_assembly_modes`: :math:`\Gamma`
    (blue) separates the aspects, the characteristic curves (green, Section V)
    delimit the labels 0-3 in each. The paper's figure is drawn for
    :math:`\psi \in [0, 2\pi]`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    m = manipulator_or_example(m)
    fig, ax = _single_axes_figure(4.6)
    draw_assembly_modes(ax, m, g)
    ax.set_title(f"Assembly modes in the section $g = {g:g}$ ({geometry_text(m)})", fontsize=11)
    return fig


# ------------------------------------------------------------------ Fig. 10
goal_pose_values = pose_values
"""The numbers printed in Fig. 10: :func:`symmetric3rpr.assembly_modes.pose_values` (its former name)."""


def _values_text(v):
    """The joint-space values of Fig. 10 as lines of mathtext."""
    return "\n".join(
        [
            rf"$\rho_1 \approx {v['rho'][0]:.2f}$",
            rf"$\rho_2 \approx {v['rho'][1]:.2f}$, $\rho_3 \approx {v['rho'][2]:.2f}$",
            rf"$\nu \approx {v['nu']:.2f}$",
            rf"$\delta_2 \approx {v['delta'][0]:.2f}$, $\delta_3 \approx {v['delta'][1]:.2f}$",
            f"label {v['label']}, aspect {'+' if v['aspect'] > 0 else '-'}1",
        ]
    )


def fig_goal_pose(m=None, pose=GOAL_POSE):
    r"""Fig. 10: the goal position :math:`\psi = 45^\circ, r = 1.1, g = 0.4` with its values.

    The manipulator at the pose, the axis :math:`\Delta` with :math:`\psi`,
    :math:`r` and the translation :math:`2g`, each leg marked with its length
    :math:`\rho_i`, and the joint-space values the paper quotes
    (:math:`\rho_1 \approx 2.34`, :math:`\rho_2 = \rho_3 \approx 1.12`,
    :math:`\nu \approx 7.99`, :math:`\delta_2 = \delta_3 \approx -1.06`, label 0),
    computed by :func:`symmetric3rpr.assembly_modes.pose_values`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    m, pose = _manipulator_and_pose(m, pose, GOAL_POSE)
    v = pose_values(m, pose)
    fig = new_figure(4.6, layout="constrained")
    ax, ax_text = fig.subplots(1, 2, width_ratios=(3.0, 1.3))
    draw_manipulator(ax, m, pose)
    draw_glide(ax, m, pose, show_reflected=False, show_r=True, show_psi=True, values=True)
    draw_leg_lengths(ax, m, pose, v["rho"])
    ax_text.axis("off")
    ax_text.text(
        0.0,
        0.5,
        _values_text(v),
        transform=ax_text.transAxes,
        ha="left",
        va="center",
        fontsize=9.5,
        gid="values",
        linespacing=1.8,
        bbox={"fc": "white", "ec": "0.5", "pad": 5},
    )
    nice_axes(ax, "$x$", "$y$")
    ax.margins(x=0.06, y=0.1)
    psi, r, g = pose
    fig.suptitle(
        f"The goal position $\\psi = {np.degrees(psi):.3g}^\\circ$, $r = {r:g}$, $g = {g:g}$", fontsize=11
    )
    return fig


# ------------------------------------------------------------------ Fig. 11
def fig_path(plan=None):
    r"""Fig. 11: a path from a start with label 3 to the goal, in the section :math:`\nu = 8`.

    The section of :func:`~symmetric3rpr.plotting.draw_nu_section` at the
    plan's working level, with the plan's path
    (:func:`~symmetric3rpr.plotting.draw_path`): from the start it rises along
    :math:`(1, 1, 1)` to :math:`\nu = 8`, leaves the deltoid through arc
    :math:`\ell = 3` only, goes to :math:`(\delta_2, \delta_3) \approx (-1.06, -1.06)`
    and comes down to the goal (Section V).

    Parameters
    ----------
    plan : PathPlan, optional
        Default :func:`symmetric3rpr.example_plan.paper_example_plan`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    plan = plan_or_example(plan)
    m = plan.manipulator
    fig, ax = _single_axes_figure(5.6)
    draw_nu_section(ax, m, plan.nu, avoid=plan.delta[plan.travel])
    draw_path(ax, plan)
    ax.set_title(
        f"A path from a start (label {plan.start_label}) to the goal (label {plan.goal_label}), "
        f"$\\nu = {plan.nu:g}$",
        fontsize=11,
    )
    return fig
