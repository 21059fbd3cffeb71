"""Tests of symmetric3rpr.plotting.loops: the loop about a cusp drawn from the package's numbers."""

import numpy as np
import pytest
from matplotlib.animation import FuncAnimation

from symmetric3rpr import plotting
from symmetric3rpr.example_plan import paper_example_plan
from symmetric3rpr.loops import cusp_loop, example_loop, loop_solutions
from symmetric3rpr.plotting.style import CONTENT_WIDTH_PX, MIN_TEXT_PX

from ._plotting_helpers import (
    displayed_px_per_point,
    line_with_data,
    new_axes,
    player_fills_width,
    png_width,
    visible_texts,
)
from .test_planning import rho_sq_and_jacobian


@pytest.fixture(scope="module")
def plan():
    return example_loop()


def _count_changes(plan):
    """Where the number of real solutions of the direct kinematics changes along the loop."""
    dk = plan.manipulator.direct_kinematics(plan.rho_sq)
    return np.flatnonzero(np.diff(np.sum(np.isfinite(dk[..., 0]), axis=1)))


def test_fig_cusp_loop_draws_the_loop_the_solutions_and_both_ends(plan):
    fig = plotting.fig_cusp_loop(plan)
    ax_s, ax_psi, ax_det, ax_start, ax_end = fig.axes
    assert 6.0 <= fig.get_figwidth() <= 7.0
    # (a) the loop in the (rho2^2, rho3^2) plane, and its two crossings of S1 where the number
    # of solutions of the direct kinematics changes, named by the labels left and taken.
    assert line_with_data(ax_s, plan.rho_sq[:, 1:]) is not None
    shown = {t.get_text() for t in ax_s.texts}
    assert {f"arc {plan.start_label}", f"arc {plan.goal_label}"} <= shown
    marks = [
        np.column_stack(ln.get_data())[0]
        for ln in ax_s.lines
        if ln.get_marker() == "o" and len(ln.get_xdata()) == 1
    ]
    for i in _count_changes(plan):
        mid = 0.5 * (plan.rho_sq[i, 1:] + plan.rho_sq[i + 1, 1:])
        assert min(np.hypot(*(q - mid)) for q in marks) < 1e-12
    # (b) the manipulator's psi is that of the continued poses, modulo 180 degrees.
    drawn = ax_psi.lines[0].get_ydata()
    ok = np.isfinite(drawn)
    assert ok.mean() > 0.95
    gap = np.mod(drawn[ok] - np.degrees(plan.poses[ok, 0]) + 90.0, 180.0) - 90.0
    assert np.max(np.abs(gap)) < 1e-9
    # The two others exist only inside the wedge: drawn where the DKP has six solutions.
    dk = plan.manipulator.direct_kinematics(plan.rho_sq)
    six = np.sum(np.isfinite(dk[..., 0]), axis=1) == 6
    for line in ax_psi.lines[1:3]:
        assert not np.any(np.isfinite(line.get_ydata())[~six])
    # (c) start and end: the same leg lengths (measured on the drawn platforms), two poses.
    base = plan.manipulator.base
    start, end = (ax.patches[1].get_xy()[:3] for ax in (ax_start, ax_end))
    for B in (start, end):
        np.testing.assert_allclose(np.sum((B - base) ** 2, axis=1), plan.rho_sq[0], rtol=1e-9)
    assert np.max(np.abs(start - end)) > 0.1


def test_fig_cusp_loop_text_is_at_least_9_css_px(plan):
    fig = plotting.fig_cusp_loop(plan)
    scale = displayed_px_per_point(png_width(fig._repr_png_()), fig.get_figwidth())
    sizes = {t.get_text(): t.get_fontsize() * scale for t in visible_texts(fig)}
    smallest = min(sizes, key=sizes.get)
    assert sizes[smallest] >= MIN_TEXT_PX, (smallest, sizes[smallest])


def test_animate_cusp_loop_moves_round_and_arrives_in_another_mode(plan):
    anim = plotting.animate_cusp_loop(plan, frames=5)
    assert isinstance(anim, FuncAnimation)
    fig = anim._fig
    ax_m, ax_s, _ = fig.axes
    platform = ax_m.patches[-1]
    dot = ax_s.lines[-1]
    index = np.linspace(0, len(plan) - 1, 5).round().astype(int)
    for k in range(5):
        anim._func(k)
        np.testing.assert_allclose(platform.get_xy()[:3], plan.manipulator.platform(*plan.poses[index[k]]))
        np.testing.assert_allclose(np.ravel(dot.get_data()), plan.rho_sq[index[k], 1:])
        assert f"label {plan.labels[index[k]]}" in fig._suptitle.get_text()
    # The last frame: the start's leg lengths, another pose (the faint copy is the start).
    faint = ax_m.patches[0].get_xy()[:3]
    assert np.max(np.abs(platform.get_xy()[:3] - faint)) > 0.1
    assert "back at the start's leg lengths" in fig._suptitle.get_text()
    # One frame pixel per CSS pixel of the column, legible text, an offline player.
    assert round(fig.get_figwidth() * fig.dpi) == CONTENT_WIDTH_PX
    scale = CONTENT_WIDTH_PX / (fig.get_figwidth() * 72.0)
    assert min(t.get_fontsize() * scale for t in visible_texts(fig)) >= MIN_TEXT_PX
    html = plotting.animation_html(plotting.animate_cusp_loop(plan, frames=2, dpi=30))
    assert "http" not in html and html.count("data:image/png;base64") == 2
    assert player_fills_width(html)
    anim._draw_was_started = True


def test_contrast_loop_is_drawn_back_in_its_start(plan):
    loop = cusp_loop(plan.manipulator, 4.0, 1, encircle=False)
    fig = plotting.fig_cusp_loop(loop)
    start, end = (ax.patches[1].get_xy()[:3] for ax in fig.axes[3:5])
    np.testing.assert_allclose(start, end, atol=1e-8)


def test_fig_cusp_loop_panel_c_shows_det_j_and_g_away_from_zero(plan):
    fig = plotting.fig_cusp_loop(plan)
    ax_det = fig.axes[2]
    m = plan.manipulator
    by_gid = {ln.get_gid(): ln for ln in ax_det.lines if ln.get_gid()}
    # det J of the continued poses: numpy's determinant of the jacobian of (4)-(6), scaled; and g.
    jac = rho_sq_and_jacobian(m, *plan.poses.T)[1]
    expected = np.linalg.det(jac) / (512.0 * m.b * m.h)
    det = np.asarray(by_gid["det_j"].get_ydata())
    np.testing.assert_allclose(det, expected, rtol=0, atol=1e-9 * np.max(np.abs(expected)))
    g = plan.poses[:, 2]
    np.testing.assert_array_equal(by_gid["g"].get_ydata(), g)
    # The zero line is drawn and inside the view; both curves stay on one side of it.
    zero = by_gid["zero"]
    assert np.all(np.asarray(zero.get_ydata()) == 0.0)
    lo, hi = ax_det.get_ylim()
    assert lo < 0.0 < hi
    assert np.all(det > 0) or np.all(det < 0)
    assert np.all(g > 0) or np.all(g < 0)


def test_refusals(plan):
    with pytest.raises(TypeError, match="^plan must be a PathPlan"):
        plotting.fig_cusp_loop("loop")
    with pytest.raises(ValueError, match="plan must be a loop"):
        plotting.animate_cusp_loop(paper_example_plan(), frames=2)
    with pytest.raises(TypeError, match="^solutions must be a LoopSolutions"):
        plotting.draw_loop_solutions(new_axes(), plan)
    with pytest.raises(ValueError, match="^frames must be an integer >= 2"):
        plotting.animate_cusp_loop(plan, frames=1)
    with pytest.raises(TypeError, match="^frames must be an integer"):
        plotting.animate_cusp_loop(plan, frames=2.0)
    assert len(plotting.draw_loop_solutions(new_axes(), loop_solutions(plan))) == 3
    with pytest.raises(TypeError, match="^solutions must be a LoopSolutions"):
        plotting.draw_loop_margins(new_axes(), plan)
    assert len(plotting.draw_loop_margins(new_axes(), loop_solutions(plan))) == 2


def test_draw_cusp_loop_reused_is_drawn_anew():
    """A loop and its slice given the artists of an earlier loop's drawing (reuse=True), across slices,
    cusps and a slice with no cusp drawn: the pixels of drawing it on a new axes, and as many artists."""
    from symmetric3rpr import paper_example
    from symmetric3rpr.loops import cusp_loop

    from ._plotting_helpers import assert_reused_is_drawn_anew

    m = paper_example()
    loops = [cusp_loop(m, 4.0, 1, start_label=1), cusp_loop(m, 6.0, 2), cusp_loop(m, 2.5, 1, start_label=1)]

    def draw(ax, loop, reuse):
        plotting.draw_cusp_loop(ax, loop, reuse=reuse)
        ax.set_autoscale_on(False)

    for first in loops:
        for second in loops:
            assert_reused_is_drawn_anew(draw, first, second, ((0, 9), (0, 9)))

    def draw_slice(ax, level, reuse):
        plotting.draw_slice(ax, m, level, legend=False, reuse=reuse)
        ax.relim()  # the equal aspect (adjustable datalim) reads the data limits: as the docstring says

    for first in (0.1, 1.0, 4.0):  # no cusp (below beta_1 = 0.125), two, three
        for second in (0.1, 1.0, 4.0):
            assert_reused_is_drawn_anew(draw_slice, first, second, ((0, 9), (0, 9)))
