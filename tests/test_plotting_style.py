"""Tests of symmetric3rpr.plotting.style: the shared figure class, argument checks and sizes."""

import io

import numpy as np
import pytest
from matplotlib.figure import Figure
from PIL import Image

import symmetric3rpr as s3
from symmetric3rpr import plotting
from symmetric3rpr.plotting import style


def test_figures_display_themselves_in_jupyter_without_pyplot():
    # No pyplot backend registers a display hook for these figures: _repr_png_ is it.
    fig = plotting.fig_deltoid()
    assert isinstance(fig, plotting.PaperFigure) and isinstance(fig, Figure)
    png = fig._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"


def test_argument_checks_name_the_argument():
    with pytest.raises(TypeError, match="^m must be a Manipulator, got str$"):
        style.check_manipulator("paper")
    with pytest.raises(ValueError, match="pose"):
        style.check_pose((0.1, 0.2))
    with pytest.raises(TypeError, match="^ax must be a matplotlib Axes"):
        style.check_axes(None)
    with pytest.raises(TypeError, match="^plan must be a PathPlan"):
        style.plan_or_example("plan")
    assert style.check_pose(np.array([0.1, 0.2, 0.3])) == (0.1, 0.2, 0.3)


def test_new_figures_are_not_attached_to_pyplot():
    import matplotlib.pyplot as plt

    before = plt.get_fignums()
    fig = style.new_figure(2.0)
    assert isinstance(fig, style.PaperFigure) and fig.get_size_inches().tolist() == [style.WIDTH, 2.0]
    assert plt.get_fignums() == before


def test_extent_and_geometry_text():
    assert style.extent([[0, 0], [3, 1], [1, -1]]) == 3.0  # the larger side of the bounding box
    assert style.extent([[1, 1], [1, 1]]) == 1e-9  # never zero: it divides
    assert style.geometry_text(s3.Manipulator(1.0, 0.3, 0.8)) == "$b=1,\\ d=0.3,\\ h=0.8$"


def test_every_public_name_is_importable_from_the_package():
    for name in plotting.__all__:
        assert getattr(plotting, name) is not None
    assert plotting.goal_pose_values is s3.assembly_modes.pose_values
    assert plotting.GOAL_POSE == s3.example.GOAL_POSE


def test_png_records_the_size_of_its_smallest_text():
    # The PNG the book shows records its smallest text in pixels of the image (the browser test
    # scales it by the width shown): 6 pt at 110 dpi is 9.17 px; a \frac is set at 0.7 of that.
    fig = plotting.style.new_figure(3.0)
    ax = fig.add_subplot()
    ax.tick_params(labelsize=12)
    ax.xaxis.label.set_fontsize(12)
    ax.set_title("title", fontsize=12)
    ax.text(0.5, 0.5, "small", fontsize=6)
    recorded = float(Image.open(io.BytesIO(fig._repr_png_())).info[plotting.style.MIN_TEXT_KEY])
    assert recorded == pytest.approx(6 * plotting.style.PNG_DPI / 72, abs=1e-3)
    ax.text(0.2, 0.2, r"$\frac{\pi}{4}$", fontsize=10)
    recorded = float(Image.open(io.BytesIO(fig._repr_png_())).info[plotting.style.MIN_TEXT_KEY])
    assert recorded == pytest.approx(min(6, 0.7 * 10) * plotting.style.PNG_DPI / 72, abs=1e-3)
    ax.texts[0].set_visible(False)  # hidden text is not counted
    recorded = float(Image.open(io.BytesIO(fig._repr_png_())).info[plotting.style.MIN_TEXT_KEY])
    assert recorded == pytest.approx(7 * plotting.style.PNG_DPI / 72, abs=1e-3)


def test_centred_text_is_centred_at_the_point_with_its_style():
    ax = Figure().add_subplot()
    t = style.centred_text(ax, np.array([0.25, 0.75]), "x", 9, color="r", gid="label")
    assert t.get_position() == (0.25, 0.75) and t.get_fontsize() == 9 and t.get_gid() == "label"
    assert (t.get_ha(), t.get_va(), t.get_color()) == ("center", "center", "r")
