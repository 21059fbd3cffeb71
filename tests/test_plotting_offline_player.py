"""Tests of symmetric3rpr.plotting._offline_player: matplotlib's HTML player with no network."""

import re

import pytest
from matplotlib.animation import FuncAnimation
from matplotlib.figure import Figure

from symmetric3rpr import plotting

from ._plotting_helpers import player_fills_width


def test_animation_html_is_offline():
    fig = Figure(figsize=(2, 2), dpi=40)
    ax = fig.add_subplot()
    (line,) = ax.plot([0, 1], [0, 0])

    def frame(i):
        line.set_ydata([0, i])
        return [line]

    anim = FuncAnimation(fig, frame, frames=3)
    raw = anim.to_jshtml()
    assert "font-awesome" in raw and 'class="fa' in raw  # what is being fixed
    html = plotting.animation_html(anim)
    assert "http" not in html
    assert "font-awesome" not in html and not re.search(r'<i class="fa', html)
    assert html.count("<button") == raw.count("<button")
    assert "data:image/png;base64" in html


def test_animation_html_rejects_non_animation():
    with pytest.raises(TypeError, match="^anim must be a matplotlib Animation"):
        plotting.animation_html("not an animation")


def test_player_fills_the_width_of_its_column():
    fig = Figure(figsize=(2, 1), dpi=20)
    (line,) = fig.add_subplot().plot([0, 1], [0, 0])
    anim = FuncAnimation(fig, lambda i: [line], frames=2)
    assert not player_fills_width(anim.to_jshtml())  # matplotlib's player keeps the frames' size
    assert player_fills_width(plotting.animation_html(anim))
