"""Tests of symmetric3rpr.plotting.animation: the manipulator moves along the plan, artists updated in place."""

import numpy as np
import pytest
from matplotlib.animation import FuncAnimation
from matplotlib.figure import Figure

import symmetric3rpr as s3
from symmetric3rpr import plotting
from symmetric3rpr.example_plan import paper_example_plan
from symmetric3rpr.plotting.animation import check_frames
from symmetric3rpr.plotting.style import CONTENT_WIDTH_PX, MIN_TEXT_PX

from ._plotting_helpers import player_fills_width, visible_texts

M = s3.paper_example()


@pytest.fixture(scope="module")
def plan():
    return paper_example_plan()


def test_animate_plan_moves_the_manipulator_along_the_plan(plan):
    anim = plotting.animate_plan(plan, frames=5)
    assert isinstance(anim, FuncAnimation)
    fig = anim._fig
    ax_m, ax_p = fig.axes
    index = np.linspace(0, len(plan) - 1, 5).round().astype(int)
    platform = ax_m.patches[1]
    dot = ax_p.lines[-1]
    for k in (0, 4):
        anim._func(k)
        np.testing.assert_allclose(platform.get_xy()[:3], M.platform(*plan.poses[index[k]]))
        np.testing.assert_allclose(np.ravel(dot.get_data()), plan.delta[index[k]])
        assert f"label {plan.labels[index[k]]}" in fig._suptitle.get_text()
    # The last frame is the goal pose (up to the identification (psi, r, g) = (psi + pi, -r, -g)).
    np.testing.assert_allclose(platform.get_xy()[:3], M.platform(np.pi / 4, 1.1, 0.4), atol=1e-6)
    with pytest.raises(ValueError, match="frames"):
        plotting.animate_plan(plan, frames=1)
    anim._draw_was_started = True  # frames were drawn by hand: no "deleted without rendering" warning


def test_animation_html_of_a_plan_is_offline(plan):
    html = plotting.animation_html(plotting.animate_plan(plan, frames=2, dpi=30))
    assert "http" not in html and "font-awesome" not in html
    assert html.count("data:image/png;base64") == 2


def test_animation_frames_fill_the_content_width_and_are_legible(plan):
    anim = plotting.animate_plan(plan, frames=3)
    fig = anim._fig
    # One frame pixel per CSS pixel of the book's column, and the player scales frames to it.
    assert round(fig.get_figwidth() * fig.dpi) == CONTENT_WIDTH_PX
    assert player_fills_width(plotting.animation_html(anim))
    scale = CONTENT_WIDTH_PX / (fig.get_figwidth() * 72.0)
    for k in range(3):
        anim._func(k)
        sizes = [t.get_fontsize() * scale for t in visible_texts(fig)]
        assert min(sizes) >= MIN_TEXT_PX, min(sizes)


def test_animate_plan_rejects_bad_dpi(plan):
    with pytest.raises(ValueError, match="dpi"):
        plotting.animate_plan(plan, frames=2, dpi=0)


def test_move_manipulator_moves_the_drawn_platform_to_the_pose(plan):
    ax = Figure().subplots()
    m = plan.manipulator
    arts = plotting.draw_manipulator(ax, m, plan.poses[0])
    pose = plan.poses[len(plan) // 2]
    plotting.move_manipulator(arts, m, pose)
    B = m.platform(*pose)  # the platform's corners by (1)-(3), drawn closed
    np.testing.assert_allclose(arts["platform"].get_xy(), np.vstack([B, B[:1]]))


def test_check_frames():
    assert check_frames(2, 80, 100.0) == (2, 80.0, 100.0)
    assert check_frames(10, 5.0, None)[2] > 0
    for args, name in (
        ((1, 80, None), "frames"),
        ((2.5, 80, None), "frames"),
        ((10, 0, None), "interval"),
        ((10, 80, -1.0), "dpi"),
        ((10, "80", None), "interval"),
    ):
        with pytest.raises((ValueError, TypeError), match=name):
            check_frames(*args)
