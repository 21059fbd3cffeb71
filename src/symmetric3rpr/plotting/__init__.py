r"""Every figure of the paper, drawn from the package.

Presentation only: the mathematics modules (:mod:`~symmetric3rpr.kinematics`,
:mod:`~symmetric3rpr.singularities`, :mod:`~symmetric3rpr.cusps`,
:mod:`~symmetric3rpr.surfaces`, :mod:`~symmetric3rpr.assembly_modes`,
:mod:`~symmetric3rpr.planning`) compute; these modules draw what they return.

* :mod:`~symmetric3rpr.plotting.style`: the paper's colours, sizes and axes helpers;
* :mod:`~symmetric3rpr.plotting.labels`: where to write text (vertex names, arc numbers, the label 0);
* :mod:`~symmetric3rpr.plotting.draw`: ``draw_*`` functions that draw on a given
  :class:`matplotlib.axes.Axes` and never create a figure (the live widgets reuse them);
* :mod:`~symmetric3rpr.plotting.figures`: ``fig_*``, one per figure of the paper in the
  paper's order, each returning a new :class:`matplotlib.figure.Figure`;
* :mod:`~symmetric3rpr.plotting.cells`: the cells of :mod:`symmetric3rpr.cells` shaded by their
  number of solutions (:func:`~symmetric3rpr.plotting.cells.draw_cells`), their table (:func:`~symmetric3rpr.plotting.cells.cells_table`) and the companions
  of Figs. 5, 6 and 8 (``fig_cells_*``, :func:`~symmetric3rpr.plotting.cells.fig_cell_transitions`);
* :mod:`~symmetric3rpr.plotting.animation`: animations that move their artists in place;
* :mod:`~symmetric3rpr.plotting.loops`: a loop about a cusp (Section IV), its figure and animation;
* :mod:`~symmetric3rpr.plotting.strokes`: planning within a stroke (issue 21): the admissible bands
  of an aspect, their widths, and a plan inside the stroke beside the unlimited one;
* :mod:`~symmetric3rpr.plotting._offline_player`: :func:`~symmetric3rpr.plotting._offline_player.animation_html`, matplotlib's HTML
  player with no network access.

Colour code of the paper: :math:`\Sigma_1` and :math:`S_1` blue,
:math:`\Sigma_2` and :math:`S_2` red, characteristic curves green.
"""

from ._offline_player import animation_html
from .animation import animate_plan, fit_to_poses
from .cells import (
    CELL_COUNT_COLORS,
    cell_transition_levels,
    cells_table,
    draw_cells,
    fig_cell_transitions,
    fig_cells_section,
    fig_cells_slice,
)
from .draw import (
    draw_assembly_modes,
    draw_deltoid,
    draw_manipulator,
    draw_nu_section,
    draw_path,
    draw_slice,
    move_manipulator,
)
from .figures import (
    DRAWING_POSE,
    GOAL_POSE,
    fig_assembly_modes,
    fig_bifurcation_values,
    fig_critical_surfaces,
    fig_deltoid,
    fig_glide_reflection,
    fig_goal_pose,
    fig_manipulator,
    fig_nu_section,
    fig_path,
    fig_slices,
    goal_pose_values,
)
from .loops import animate_cusp_loop, draw_cusp_loop, draw_loop_margins, draw_loop_solutions, fig_cusp_loop
from .strokes import fig_stroke_bands, fig_stroke_plans
from .style import (
    ASPECT_LABEL_COLORS,
    BASE_COLOR,
    BIFURCATION_COLORS,
    CHARACTERISTIC_COLOR,
    CUSP_COLOR,
    LEG_COLOR,
    PI_TICKS,
    PLATFORM_COLOR,
    S1_COLOR,
    S2_COLOR,
    WIDTH,
    PaperFigure,
)

__all__ = [
    "PaperFigure",
    "S1_COLOR",
    "S2_COLOR",
    "CHARACTERISTIC_COLOR",
    "BIFURCATION_COLORS",
    "ASPECT_LABEL_COLORS",
    "draw_manipulator",
    "move_manipulator",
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
    "draw_cells",
    "cells_table",
    "cell_transition_levels",
    "fig_cells_slice",
    "fig_cells_section",
    "fig_cell_transitions",
    "CELL_COUNT_COLORS",
    "animate_plan",
    "draw_cusp_loop",
    "draw_loop_solutions",
    "draw_loop_margins",
    "fig_cusp_loop",
    "fig_stroke_bands",
    "fig_stroke_plans",
    "animate_cusp_loop",
    "goal_pose_values",
    "animation_html",
    "fit_to_poses",
    # constants of the drawing, importable from here as before the split
    "CUSP_COLOR",
    "BASE_COLOR",
    "PLATFORM_COLOR",
    "LEG_COLOR",
    "WIDTH",
    "PI_TICKS",
    "GOAL_POSE",
    "DRAWING_POSE",
]
