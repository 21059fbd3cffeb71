"""Helpers shared by the tests of symmetric3rpr.plotting (one test file per module of it)."""

import io
import re

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.text import Text
from PIL import Image

from symmetric3rpr.plotting.style import CONTENT_WIDTH_PX


def axes3d(fig):
    return [a for a in fig.axes if a.name == "3d"]


def texts(fig):
    out = []
    for ax in fig.axes:
        out += [t.get_text() for t in ax.texts]
        out.append(ax.get_title())
    return out


def line_with_data(ax, data):
    for line in ax.lines:
        xy = np.column_stack(line.get_data())
        if xy.shape == data.shape and np.allclose(xy, data, equal_nan=True):
            return line
    return None


def new_axes():
    return Figure().add_subplot()


def visible_texts(fig):
    """Every visible, non-empty text of a drawn figure (titles, labels, ticks, legends, annotations)."""
    FigureCanvasAgg(fig).draw()  # ticks and legends exist once drawn
    return [
        t
        for t in fig.findobj(Text)
        if t.get_visible() and t.get_text().strip() and all(a.get_visible() for a in _ancestors(t))
    ]


def _ancestors(t):
    axes = t.axes
    return [axes] if axes is not None else []


def displayed_px_per_point(png_width_px, fig_width_in):
    """CSS px per point of a figure shown in the book: the image is shown at its own width,
    or shrunk to the content column if wider (max-width: 100%)."""
    shown = min(png_width_px, CONTENT_WIDTH_PX)
    return shown / (fig_width_in * 72.0)


def png_width(png_bytes):
    return Image.open(io.BytesIO(png_bytes)).size[0]


def player_fills_width(html):
    """Whether the offline player shows its frames at the full width of its column."""
    return (
        bool(re.search(r'<img id="_anim_img\w*" style="width:100%', html))
        and '<div class="animation" style="display:block">' in html
    )


def reused_and_fresh_pixels(draw, first, second, limits):
    """The pixels of ``draw(ax, second, reuse=True)`` over ``draw(ax, first)`` and of ``draw(ax, second)``
    on a new axes, both at the fixed ``limits`` ((x0, x1), (y0, y1)); and how many artists each left."""
    out = []
    for calls in (((first, False), (second, True)), ((second, False),)):
        fig = Figure(figsize=(4.0, 3.0), dpi=60)
        FigureCanvasAgg(fig)
        ax = fig.add_subplot()
        for value, reuse in calls:
            draw(ax, value, reuse)
        ax.set_xlim(*limits[0])
        ax.set_ylim(*limits[1])
        fig.canvas.draw()
        out.append((np.asarray(fig.canvas.buffer_rgba()).copy(), len(ax.get_children())))
    return out


def assert_reused_is_drawn_anew(draw, first, second, limits):
    """``draw(ax, second, reuse=True)`` over ``draw(ax, first)``: the pixels and the number of artists of
    ``draw(ax, second)`` on a new axes (:func:`reused_and_fresh_pixels`)."""
    (reused, n_reused), (fresh, n_fresh) = reused_and_fresh_pixels(draw, first, second, limits)
    np.testing.assert_array_equal(reused, fresh)
    assert n_reused == n_fresh
