r"""The look shared by every figure: the paper's colours, sizes and axes helpers.

Colour code of the paper: :math:`\Sigma_1` and :math:`S_1` blue,
:math:`\Sigma_2` and :math:`S_2` red, characteristic curves green. Also the
checks of the arguments every drawing function takes (an axes, a
manipulator, a pose) and the figure class that shows itself in Jupyter.
"""

from __future__ import annotations

import io

import numpy as np
from matplotlib.figure import Figure
from matplotlib.text import Text
from matplotlib.ticker import MaxNLocator

from .._validation import flag, last_axis, manipulator
from ..example_plan import paper_example_plan
from ..planning import PathPlan

# The paper's colour code.
S1_COLOR = "tab:blue"  # Sigma_1, S_1, the curve C
S2_COLOR = "tab:red"  # Sigma_2, S_2
CHARACTERISTIC_COLOR = "tab:green"  # characteristic curves (Section V)
CUSP_COLOR = "black"
BASE_COLOR = "0.35"
PLATFORM_COLOR = "tab:orange"
LEG_COLOR = "0.15"
GLIDE_COLOR = "tab:purple"  # the axis Delta, r, psi and 2g (Figs. 2 and 10); start and goal
# Fig. 7: green beta_1, yellow beta_2, red beta_3 (Section IV).
BIFURCATION_COLORS = ("tab:green", "gold", "tab:red")
# Fig. 9: labels of the two aspects (the paper prints them in red and green).
ASPECT_LABEL_COLORS = {1: "tab:red", -1: "darkgreen"}

WIDTH = 6.5  # inches: every figure is about this wide
# Width in CSS px at which the book shows a figure: the content column of the page at a
# 1280 px window, measured in headless chromium on a book built with this theme
# (sphinx-book-theme 1.3.0): article 752 px, less 2 x 32 px of padding. Wider windows
# give 790 px, so 688 is the smallest width a reader at 1280 px or more sees.
CONTENT_WIDTH_PX = 688
MIN_TEXT_PX = 9  # no text of a figure smaller than this, as displayed (issue 12)
# The PNG text chunk where a figure records the size of its smallest text, in pixels of the
# image: the browser test (tests/browser) reads it and scales it by the width the page shows.
MIN_TEXT_KEY = "symmetric3rpr:min-text-px"
PNG_DPI = 110  # the resolution of the PNGs the book shows (PaperFigure._repr_png_)
PI_TICKS = (
    np.arange(9) * np.pi / 4,
    ["0", r"$\pi/4$", r"$\pi/2$", r"$3\pi/4$", r"$\pi$", r"$5\pi/4$", r"$3\pi/2$", r"$7\pi/4$", r"$2\pi$"],
)


class PaperFigure(Figure):
    """A :class:`matplotlib.figure.Figure` that shows itself in Jupyter with no pyplot backend.

    The figures of this package are not created through :mod:`matplotlib.pyplot`
    (no global state, nothing to close, no figure shown twice), so no backend
    registers a display hook for them; ``_repr_png_`` is that hook. Where the
    inline backend is active its own formatter takes precedence.
    """

    def _repr_png_(self):
        # Laid out first (tick labels exist only then), so that the smallest text is measured
        # on the artists the PNG will show, and recorded in it (MIN_TEXT_KEY).
        self.draw_without_rendering()
        smallest = smallest_text_px(self, PNG_DPI)
        buf = io.BytesIO()
        self.savefig(buf, format="png", dpi=PNG_DPI, metadata={MIN_TEXT_KEY: f"{smallest:.3f}"})
        return buf.getvalue()


def visible_texts(fig):
    """Every text of a laid-out figure that shows: visible, not empty, in a visible axes."""
    return [
        t
        for t in fig.findobj(Text)
        if t.get_visible() and t.get_text().strip() and (t.axes is None or t.axes.get_visible())
    ]


FRACTION_SHRINK = 0.7  # mathtext sets the numerator and denominator of \\frac at 0.7 of the size


def text_px(text, dpi):
    r"""The size of a text artist in pixels of an image at ``dpi``: font size in points times
    dpi / 72, times 0.7 for a mathtext ``\frac`` (its parts are set smaller, as a script)."""
    shrink = FRACTION_SHRINK if r"\frac" in text.get_text() else 1.0
    return text.get_fontsize() * shrink * dpi / 72.0


def smallest_text_px(fig, dpi=None):
    """The size of the figure's smallest visible text (:func:`text_px`) in pixels of an image at
    ``dpi`` (default the figure's). The figure must have been laid out (drawn or
    ``draw_without_rendering``), or its tick labels are not counted. inf if it has no text."""
    dpi = fig.dpi if dpi is None else dpi
    return min((text_px(t, dpi) for t in visible_texts(fig)), default=float("inf"))


def new_figure(height, width=WIDTH, **kwargs):
    """A :class:`PaperFigure` not attached to pyplot (no global state, no leak in loops)."""
    return PaperFigure(figsize=(width, height), **kwargs)


# --------------------------------------------------------------------- inputs
def check_manipulator(m):
    """``m`` if it is a :class:`~symmetric3rpr.kinematics.Manipulator`, else TypeError naming m."""
    return manipulator(m)


def plan_or_example(plan):
    """``plan`` itself, or the paper's example plan for None; TypeError for anything else."""
    if plan is None:
        return paper_example_plan()
    if not isinstance(plan, PathPlan):
        raise TypeError(
            f"plan must be a PathPlan (from symmetric3rpr.plan_path) or None, got {type(plan).__name__}"
        )
    return plan


def check_pose(pose):
    r"""One finite pose :math:`(\psi, r, g)` as a tuple of floats, else ValueError."""
    p = last_axis("pose", pose, 3)
    if p.shape != (3,):
        raise ValueError(f"pose must be one triple (psi, r, g), got shape {p.shape}")
    return float(p[0]), float(p[1]), float(p[2])


def check_axes(ax):
    """``ax`` if it looks like a matplotlib Axes, else TypeError."""
    if not hasattr(ax, "plot") or not hasattr(ax, "figure"):
        raise TypeError(f"ax must be a matplotlib Axes, got {type(ax).__name__}")
    return ax


# ----------------------------------------------------------------------- axes
def few_ticks(ax, n=4):
    """At most n ticks on every axis of a 3D axes (small panels stay legible)."""
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(n))


def nice_axes(ax, xlabel, ylabel, *, equal=True):
    """Axis labels, a light grid and (by default) equal scales on a planar axes."""
    equal = flag("equal", equal)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if equal:
        ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, lw=0.4, alpha=0.4)


def drawn_with_gid(ax, gid):
    """The artists of ``ax`` whose gid is ``gid``, in the order they were added."""
    return [artist for artist in ax.get_children() if artist.get_gid() == gid]


def centred_text(ax, xy, text, fontsize, **style):
    """Write ``text`` centred at the point ``xy`` (the labels of points, arcs, regions and cells).

    ``style`` goes to :meth:`matplotlib.axes.Axes.text` (color, zorder, gid, ...).
    """
    return ax.text(xy[0], xy[1], text, ha="center", va="center", fontsize=fontsize, **style)


def geometry_text(m):
    """The manipulator's :math:`b, d, h` as mathtext, for titles."""
    return f"$b={m.b:g},\\ d={m.d:g},\\ h={m.h:g}$"


def extent(points):
    """The largest side of the bounding box of points (N, 2), at least 1e-9: the drawing's scale."""
    return max(float(np.ptp(np.asarray(points, float).reshape(-1, 2), axis=0).max()), 1e-9)
