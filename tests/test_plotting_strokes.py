"""Tests of symmetric3rpr.plotting.strokes: the admissible bands and widths drawn from strokes' numbers."""

import numpy as np
import pytest

from symmetric3rpr import Manipulator, plotting
from symmetric3rpr.plotting.strokes import (
    draw_legs_in_stroke,
    draw_plan_legs,
    draw_plan_track,
    draw_stroke_widths,
    fig_stroke_bands,
)
from symmetric3rpr.plotting.style import CONTENT_WIDTH_PX, MIN_TEXT_PX
from symmetric3rpr.strokes import stroke_bands

from ._plotting_helpers import assert_reused_is_drawn_anew, line_with_data, new_axes, visible_texts


def test_fig_stroke_bands_draws_the_bands_widths_and_modes():
    m = Manipulator(1, 0, 1)
    fig = fig_stroke_bands(m, (4, 4, 4), (2.2, 2.5))
    bands = stroke_bands(m, (4, 4, 4), (2.2, 2.5), 1)
    left, right = fig.axes
    assert 6.0 <= fig.get_figwidth() <= 7.0
    # Gamma and the three modes of the aspect, each at its (psi, r)
    assert line_with_data(left, np.column_stack([bands["psi"], bands["critical_r"]])) is not None
    for x, y in bands["modes"]:
        assert any(
            np.size(line.get_xdata()) == 1 and np.allclose(np.ravel(line.get_data()), [x, y])
            for line in left.lines
        )
    assert len(bands["modes"]) == 3
    # the two bands, and a width curve per limit; the legend says how many groups
    assert len(left.collections) == 2
    for w in bands["width"]:
        assert line_with_data(right, np.column_stack([bands["psi"], w])) is not None
    legend = [t.get_text() for t in right.get_legend().get_texts()]
    assert any("2 groups" in t for t in legend) and any("1 group" in t for t in legend)
    scale = CONTENT_WIDTH_PX / (fig.get_figwidth() * 72.0)
    assert min(t.get_fontsize() * scale for t in visible_texts(fig)) >= MIN_TEXT_PX


def test_draw_stroke_widths_marks_the_modes_on_the_zero_line():
    m = Manipulator(1.0, -0.7, 0.4)
    rho_sq = m.leg_lengths_squared(0.3, m.critical_r(0.3) + 0.1, 0.8)
    bands = stroke_bands(
        m, rho_sq, (1.5 * float(np.sqrt(rho_sq.max())),), m.aspect(0.3, m.critical_r(0.3) + 0.1, 0.8)
    )
    ax = new_axes()
    draw_stroke_widths(ax, bands)
    for x, _ in bands["modes"]:
        assert any(
            np.size(line.get_xdata()) == 1 and np.allclose(np.ravel(line.get_data()), [x, 0.0])
            for line in ax.lines
        )
    assert plotting.strokes.fig_stroke_bands is fig_stroke_bands


def test_draw_legs_in_stroke_and_the_box_reused_are_drawn_anew():
    """The legs over the band, and the box's shadow, given the artists of an earlier drawing (reuse=True),
    across strokes of the same and of other kinds (one band, per-leg edges, none): the pixels of
    drawing them on a new axes, and as many artists."""
    from symmetric3rpr import paper_example, plan_path
    from symmetric3rpr.example import GOAL_POSE
    from symmetric3rpr.example_plan import example_start

    m = paper_example()
    plans = [
        plan_path(m, example_start(m), GOAL_POSE, limits=limits)
        for limits in ((0.0, 2.5), (0.3, 4.0), [[0.0, 2.6], [0.1, 2.7], [0.0, 2.8]])
    ] + [plan_path(m, example_start(m), GOAL_POSE)]

    def legs(ax, plan, reuse):
        plotting.strokes.draw_legs_in_stroke(ax, plan, reuse=reuse)

    def box(ax, plan, reuse):
        plotting.strokes.draw_stroke_box(ax, plan.limits, reuse=reuse)

    for first in plans:
        for second in plans:
            assert_reused_is_drawn_anew(legs, first, second, ((0, 300), (0, 5)))
            if first.limits is not None and second.limits is not None:
                assert_reused_is_drawn_anew(box, first, second, ((-4, 10), (-4, 10)))


def test_the_plan_drawings_refuse_what_is_not_a_plan():
    """draw_legs_in_stroke, draw_plan_legs and draw_plan_track given another object were an
    AttributeError ('str' object has no attribute 'rho'); a TypeError naming plan, as plotting.draw_path."""
    ax = new_axes()
    for draw in (draw_legs_in_stroke, draw_plan_legs, draw_plan_track):
        with pytest.raises(TypeError, match="plan must be a PathPlan"):
            draw(ax, "plan")
        with pytest.raises(TypeError, match="plan must be a PathPlan"):
            draw(ax, np.zeros((5, 3)))
