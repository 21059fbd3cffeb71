r"""What the explorers share: the explorer class, its controls, the checks of their values, players.

An explorer (:class:`Explorer`) holds its controls (``ipywidgets`` sliders),
a matplotlib figure rendered to PNG bytes in an :class:`ipywidgets.Image`, a
status line (:class:`ipywidgets.HTML`) and an :meth:`~Explorer.update`
method. A ValueError raised while rendering (the package's message for an
impossible value) becomes the status message, never a traceback.

Every value given to an explorer, by its constructor or by
:meth:`Explorer.set`, is checked against the control that will hold it
(:func:`checked_value`): a number outside the slider's range, NaN,
infinity or an array is a ValueError; a bool, a string or a complex number
is a TypeError; each names the parameter and what it accepts.
"""

from __future__ import annotations

import contextlib
import html
import math
import numbers
import os
import struct
import textwrap
import time
import zlib
from collections import OrderedDict

import ipywidgets as widgets
import matplotlib
import numpy as np
from IPython.display import HTML, display
from matplotlib import axis as maxis
from matplotlib import ft2font
from matplotlib.animation import FuncAnimation
from matplotlib.backends.backend_agg import FigureCanvasAgg, RendererAgg, get_hinting_flag
from matplotlib.cbook import is_math_text
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator
from matplotlib.transforms import IdentityTransform, blended_transform_factory

from .. import plotting
from ..example import GOAL_POSE
from ..plotting.style import CONTENT_WIDTH_PX

DEG = np.pi / 180.0
GOAL_DEGREES = (round(GOAL_POSE[0] / DEG, 9), *GOAL_POSE[1:])
"""The paper's goal pose (Figure 10) as the explorers' sliders show it: (psi in degrees, r, g)."""
MAX_PLAYER_FRAMES = 500  # a player's frames are all rendered at once: a bound on its size and time


def running_under_test() -> bool:
    """True when the environment variable ``SYMMETRIC3RPR_UNDER_TEST`` is set (and not "0").

    ``make nbmake`` sets it, so that notebooks keep their loops short (fewer
    player frames), as in Underactuated's ``running_as_notebook`` pattern.
    """
    return os.environ.get("SYMMETRIC3RPR_UNDER_TEST", "") not in ("", "0")


def player_frames(frames):
    """Frames of a player: as asked (an integer in [2, 500]), or None for 30 (6 under test)."""
    if frames is None:
        return 6 if running_under_test() else 30
    if isinstance(frames, (bool, np.bool_)) or not isinstance(frames, numbers.Integral):
        raise TypeError(f"frames must be an integer in [2, {MAX_PLAYER_FRAMES}] or None, got {frames!r}")
    if not 2 <= frames <= MAX_PLAYER_FRAMES:
        raise ValueError(f"frames must be an integer in [2, {MAX_PLAYER_FRAMES}], got {frames!r}")
    return int(frames)


# ---------------------------------------------------------------- checks of the values
def real_number(name, value, accepted):
    """``value`` as a finite Python float.

    Parameters
    ----------
    name : str
        The parameter, as the messages name it.
    value : object
        A real number (int, float, NumPy integer or float, 0-d array of them).
    accepted : str
        What is accepted, for the messages (e.g. ``"in [0, 2]"``).

    Raises
    ------
    TypeError
        A bool, a string, a complex number or anything else that is not a real number.
    ValueError
        NaN, infinity, a number too large for a float, or a sequence or array.
    """
    if isinstance(value, np.ndarray) and value.dtype.kind in "iuf" and value.ndim == 0:
        value = value.item()
    if isinstance(value, (list, tuple, np.ndarray)):
        raise ValueError(
            f"{name} must be a single number {accepted}, got a sequence of shape "
            f"{np.shape(value) if isinstance(value, np.ndarray) else (len(value),)}"
        )
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number {accepted}, got {value!r}")
    try:
        out = float(value)
    except OverflowError:
        out = float("inf")
    if not np.isfinite(out):
        raise ValueError(f"{name} must be a finite number {accepted}, got {value!r}")
    return out


def number_in_range(name, value, lo, hi):
    """``value`` as a float in ``[lo, hi]``, or the error of :func:`real_number` / a ValueError."""
    accepted = f"in [{lo:g}, {hi:g}]"
    out = real_number(name, value, accepted)
    if not lo <= out <= hi:
        raise ValueError(f"{name} must be a number {accepted} (the range of its control), got {value!r}")
    return out


def numbers_in_ranges(name, value, ranges, what):
    """``value``, a sequence of ``len(ranges)`` numbers, as a tuple of floats each in its range.

    ``ranges`` is a list of ``(lo, hi)``; ``what`` says what the entries are,
    for the messages (e.g. ``"(psi in degrees, r, g)"``). TypeError if
    ``value`` is not a list, tuple or array; ValueError for the wrong length or
    an entry outside its range (the entry is named ``name[i]``).
    """
    if not isinstance(value, (list, tuple, np.ndarray)):
        raise TypeError(f"{name} must be a sequence of {len(ranges)} numbers {what}, got {value!r}")
    shape = value.shape if isinstance(value, np.ndarray) else (len(value),)
    if shape != (len(ranges),):
        raise ValueError(f"{name} must be a sequence of {len(ranges)} numbers {what}, got shape {shape}")
    return tuple(
        number_in_range(f"{name}[{i}]", v, lo, hi)
        for i, (v, (lo, hi)) in enumerate(zip(value, ranges, strict=True))
    )


def checked_value(name, control, value):
    """``value`` if the widget ``control`` can hold it as it is, else TypeError or ValueError naming ``name``.

    A slider takes a number in ``[control.min, control.max]`` (an integer for
    an :class:`ipywidgets.IntSlider`); a choice (:class:`ipywidgets.ToggleButtons`)
    takes one of its options, of the same type; a toggle (:class:`ipywidgets.Checkbox`) a bool.
    """
    if isinstance(control, widgets.Checkbox):
        if not isinstance(value, (bool, np.bool_)):
            raise TypeError(f"{name} must be True or False, got {value!r}")
        return bool(value)
    if hasattr(control, "options"):
        options = list(control.options)
        allowed = ", ".join(map(repr, options))
        kind = numbers.Integral if isinstance(options[0], numbers.Integral) else type(options[0])
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, kind):
            raise TypeError(f"{name} must be one of {allowed}, got {value!r}")
        if value not in options:
            raise ValueError(f"{name} must be one of {allowed}, got {value!r}")
        return int(value) if kind is numbers.Integral else value
    if isinstance(control, widgets.IntSlider):
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
            raise TypeError(f"{name} must be an integer in [{control.min}, {control.max}], got {value!r}")
        if not control.min <= value <= control.max:
            raise ValueError(
                f"{name} must be an integer in [{control.min}, {control.max}] "
                f"(the range of its control), got {value!r}"
            )
        return int(value)
    return number_in_range(name, value, control.min, control.max)


def set_checked(controls, values, names=None):
    """Give each control of ``values`` its value, after :func:`checked_value`.

    ``names`` maps a control to the parameter its value came from (for the
    messages; by default the control's own name).
    """
    names = names or {}
    checked = {key: checked_value(names.get(key, key), controls[key], value) for key, value in values.items()}
    for key, value in checked.items():
        controls[key].value = value


# ---------------------------------------------------------------- the explorer
class Explorer:
    """Controls, a figure shown as PNG bytes in an Image widget, a status line, :meth:`update`.

    Subclasses define ``_make_axes(fig)`` and ``render(values)``, which draws
    for a dict of control values and returns the status lines; a ValueError
    raised by the package while rendering becomes the message.
    """

    title = ""
    figsize = (9.0, 3.4)
    dpi = 72

    def __init__(self, controls):
        self.controls = dict(controls)
        self.figure = Figure(figsize=self.figsize, dpi=self.dpi)
        TextCachingCanvas(self.figure)
        self.axes = self._make_axes(self.figure)
        for ax in self.axes:  # few ticks: text is most of the cost of a redraw
            # a fixed title height (no axis on top to clear): no search for it at each draw
            ax.set_title("", y=1.0)
            for axis in (ax.xaxis, ax.yaxis):
                if isinstance(axis.get_major_locator(), MaxNLocator):
                    axis.get_major_locator().set_params(nbins=4)
                quick_axis_draw(axis)
        self.image = widgets.Image(format="png", layout=widgets.Layout(max_width="100%"))
        self.status = widgets.HTML()
        self.message = None  # why something is not shown, or None
        self.error = None  # an unexpected exception, kept for the tests
        self.status_lines = []
        self.last_update_seconds = float("nan")
        for control in self.controls.values():
            control.observe(self._on_change, names="value")
        self.widget = self._layout()
        self.widget.explorer = self
        self.update()

    # -- to be defined by each explorer
    def _make_axes(self, fig):
        raise NotImplementedError

    def render(self, values):
        raise NotImplementedError

    # -- shared
    def _layout(self):
        header = widgets.HTML(f"<b>{html.escape(self.title)}</b>")
        return widgets.VBox([header, *self._control_rows(), self.image, self.status])

    def _control_rows(self):
        return [widgets.HBox(list(self.controls.values()))]

    def values(self):
        """The current control values, a dict name -> value."""
        return {name: c.value for name, c in self.controls.items()}

    def set(self, **values):
        """Set several controls at once and update once (a test's or a script's entry point).

        Raises
        ------
        TypeError
            An unknown control, or a value of the wrong type (:func:`checked_value`).
        ValueError
            A value outside its control's range; nothing is changed then.
        """
        unknown = sorted(set(values) - set(self.controls))
        if unknown:
            raise TypeError(f"unknown control(s) {unknown}; the controls are {list(self.controls)}")
        with self._held():
            set_checked(self.controls, values)
        self.update()

    @contextlib.contextmanager
    def _held(self):
        """Change controls without an update for each."""
        self._hold = True
        try:
            yield
        finally:
            self._hold = False

    _hold = False

    def _on_change(self, change):
        if not self._hold:
            self.update()

    def _clear(self):
        """Remove what was drawn but keep the axes (recreating their ticks is the slow part of a redraw)."""
        for ax in self.axes:
            for artist in [*ax.lines, *ax.patches, *ax.texts, *ax.collections, *ax.images]:
                artist.remove()
            if ax.legend_ is not None:
                ax.legend_.remove()
            ax.set_title("")
            ax.set_autoscale_on(True)
            ax.set_axis_on()

    def _rescale(self):
        """Limits from what is drawn now (autoscaling accumulates, so recompute it).

        Axes whose limits were set by the drawing (autoscaling off on both axes) are left alone.
        """
        for ax in self.axes:
            if ax.get_autoscalex_on() or ax.get_autoscaley_on():
                ax.relim()
                ax.autoscale_view()

    def _fail(self, text):
        """Show ``text`` instead of the drawing."""
        self._clear()
        for ax in self.axes:
            ax.set_axis_off()
        self.axes[0].text(
            0.0,
            0.5,
            "\n".join(wrap(text, 60)),
            transform=self.axes[0].transAxes,
            ha="left",
            va="center",
            fontsize=10,
            color="darkred",
        )

    def update(self):
        """Compute and redraw for the current control values; report in the status line."""
        start = time.perf_counter()
        self.message = None
        self.error = None
        for ax in self.axes:
            ax.set_axis_on()
        try:
            self.status_lines = list(self.render(self.values()))
            self._rescale()
        except ValueError as exc:  # the package's message for an impossible value
            self.message = str(exc)
            self.status_lines = []
            self._fail(self.message)
        except Exception as exc:  # unexpected: shown in the widget, kept for the tests
            self.error = exc
            self.message = f"internal error ({type(exc).__name__}): {exc}"
            self.status_lines = []
            self._fail(self.message)
        self.image.value = self.png()
        self.status.value = self._status_html()
        self.last_update_seconds = time.perf_counter() - start

    def png(self):
        """The figure as PNG bytes (what the Image widget shows): drawn on its canvas, encoded by
        :func:`encode_png`: the pixels ``Figure.savefig`` gives at the figure's dpi, without its
        set-up around the draw and Pillow's slower encoder (``tests/test_widgets_base.py`` compares
        them)."""
        self._place_labels()
        canvas = self.figure.canvas
        canvas.draw()
        return encode_png(canvas.buffer_rgba())

    def _place_labels(self):
        """The axis labels placed for the draw to come (:func:`place_axis_labels`: cheaper than matplotlib's search)."""
        renderer = self.figure.canvas.get_renderer()
        for ax in self.figure.axes:
            place_axis_labels(ax, renderer)

    @property
    def status_text(self):
        """The status line as plain text."""
        lines = list(self.status_lines)
        if self.message:
            lines.insert(0, self.message)
        return "\n".join(lines)

    def _status_html(self):
        parts = []
        if self.message:
            parts.append(f'<span style="color:#a00000"><b>{html.escape(self.message)}</b></span>')
        parts.extend(html.escape(line) for line in self.status_lines)
        return "<br>".join(parts)

    def _render_frame(self, values):
        """Render one frame of a player (no widgets involved); messages go into the figure."""
        for ax in self.axes:
            ax.set_axis_on()
        try:
            self.render(values)
            self._rescale()
        except ValueError as exc:
            self._fail(str(exc))

    def _ipython_display_(self):  # pragma: no cover - display hook
        display(self.widget)


def wrap(text, width):
    """``text`` cut into lines of at most ``width`` characters (at least one line)."""
    return textwrap.wrap(text, width) or [""]


def slider(description, value, lo, hi, step, fmt=".2f"):
    """A FloatSlider of the explorers' look."""
    control = widgets.FloatSlider(value=value, min=lo, max=hi, step=step, description=description)
    control.readout_format, control.continuous_update = fmt, True
    control.style.description_width = "initial"
    control.layout.width = "260px"
    return control


def player(explorer, frame_values, interval):
    """An offline jshtml player: ``explorer.render`` at each dict of ``frame_values``.

    The book shows the player at the width of its column (``CONTENT_WIDTH_PX``): a figure wider
    than that is made that wide (in inches at its dpi, its shape kept), so that its text is
    shown at its size in points as CSS px, not shrunk with the image.
    """
    width, height = explorer.figure.get_size_inches()
    fit = min(1.0, CONTENT_WIDTH_PX / (width * explorer.figure.dpi))
    explorer.figure.set_size_inches(width * fit, height)

    def frame(i):
        explorer._render_frame(frame_values[i])
        return []

    anim = FuncAnimation(
        explorer.figure, frame, frames=len(frame_values), interval=interval, blit=False, repeat=True
    )
    return HTML(plotting.animation_html(anim))


# ---------------------------------------------------------------- text rendering, kept
TEXT_CACHE_SIZE = 4096  # rendered strings kept (a few kB each: the glyphs' coverage bitmaps)
# (font, size, dpi, string, angle, antialiased, hinting, features, language) -> glyphs, the last used last
_TEXT_CACHE = OrderedDict()
_FONT_METRICS = {}  # (font, size, dpi) -> (ascent, descent, line gap) in pixels
# (font, size, dpi, string) -> (width, height, descent) in pixels, the last used last
_TEXT_SIZES = OrderedDict()
GLYPH_CACHE_SIZE = 8192  # rendered glyphs kept (a few hundred bytes each)
# (font, size, dpi, glyph, hinting, render mode, matrix, sub-pixel offset) -> (coverage, left, top), the last used last
_GLYPHS = OrderedDict()
# matplotlib's glyph API of 3.11 (laid out by FT2Font._layout, rendered glyph by glyph)
_CACHE_API = hasattr(RendererAgg, "_draw_text_glyphs_and_boxes") and all(
    hasattr(ft2font.FT2Font, name) for name in ("_layout", "_render_glyph", "_set_transform")
)


class TextCachingRenderer(RendererAgg):
    """Matplotlib's Agg renderer that keeps the glyph bitmaps of the plain strings it has drawn.

    Text is most of the time of an explorer's redraw (the path explorer's figure: about 40 strings,
    some 2-3 ms each to lay out and render with Agg, against a few ms for all its lines and fills);
    the same strings (tick labels, axis labels) come back at every redraw. A string is laid out and
    rendered once, at an anchor on the pixel grid, and kept (the last :data:`TEXT_CACHE_SIZE`
    strings); each later draw copies its glyphs' coverage to the anchor rounded to the nearest pixel (so text may sit up to half a
    pixel from where Agg alone would put it; nothing else changes). A new string (a title with a new
    plan's numbers) is laid out, but its glyphs are rendered only at a fraction of a pixel not
    seen before (the last :data:`GLYPH_CACHE_SIZE` glyphs are kept: two new titles about 1.3 times
    faster, ``benchmarks/bench_widgets.py``, the row "new strings, glyphs kept"). Mathtext, and a matplotlib
    without the glyph API this relies on, are drawn by :class:`RendererAgg` itself. The heights of
    each font (what :class:`matplotlib.text.Text` reads from its tables at every layout) are kept
    too, and so are the sizes of the plain strings it is asked for (the last :data:`TEXT_CACHE_SIZE`).
    All are keyed by the font properties (and the rcParams' font families), as matplotlib's own
    cache of ``findfont`` is, so a kept string or height needs no font lookup at all.
    ``benchmarks/bench_widgets.py`` times the explorers with it against Agg's own text.
    """

    def draw_text(self, gc, x, y, s, prop, angle, ismath=False, mtext=None):
        # docstring inherited
        if ismath or not _CACHE_API:
            return super().draw_text(gc, x, y, s, prop, angle, ismath=ismath, mtext=mtext)
        features = mtext.get_fontfeatures() if mtext is not None else None
        language = mtext.get_language() if mtext is not None else None
        flags = get_hinting_flag()
        key = (
            _font_key(prop),
            prop.get_size_in_points(),
            self.dpi,
            s,
            float(angle),
            bool(gc.get_antialiased()),
            flags,
            None if features is None else tuple(features),
            language,
        )
        glyphs = _TEXT_CACHE.get(key)
        if glyphs is None:
            glyphs = self._render_string(self._prepare_font(prop), key, features, language)
            _TEXT_CACHE[(_font_key(prop.copy()), *key[1:])] = glyphs  # a copy: the text's own may change
            while len(_TEXT_CACHE) > TEXT_CACHE_SIZE:  # the oldest first
                _TEXT_CACHE.popitem(last=False)
        else:
            _TEXT_CACHE.move_to_end(key)
        left, top = round(x), round(self.height - y)  # the anchor on the pixel grid (y upwards)
        height = int(self.height)
        for buffer, dx, dy in glyphs:
            self._renderer.draw_text_image(buffer, left + dx, height - top - dy + buffer.shape[0], 0, gc)

    def get_text_width_height_descent(self, s, prop, ismath):
        # docstring inherited; a plain string's size is kept (place_axis_labels asks for the tick labels' at each draw)
        if ismath:
            return super().get_text_width_height_descent(s, prop, ismath)
        key = (_font_key(prop), prop.get_size_in_points(), self.dpi, s)
        size = _TEXT_SIZES.get(key)
        if size is None:
            size = super().get_text_width_height_descent(s, prop, ismath)
            _TEXT_SIZES[(_font_key(prop.copy()), *key[1:])] = size  # a copy: the text's own may change
            while len(_TEXT_SIZES) > TEXT_CACHE_SIZE:  # the oldest first
                _TEXT_SIZES.popitem(last=False)
        else:
            _TEXT_SIZES.move_to_end(key)
        return size

    def _get_font_height_metrics(self, prop):
        """The ascent, descent and line gap of ``prop``'s font in pixels, as :class:`matplotlib.text.Text`
        computes them from the font's tables (OS/2, else hhea), kept by font and size."""
        key = (_font_key(prop), prop.get_size_in_points(), self.dpi)
        metrics = _FONT_METRICS.get(key)
        if metrics is None:
            font = self._prepare_font(prop)  # matplotlib's own lookup of the font (it keeps its fonts)
            metrics = (None, None, None)
            for table_name, gap, ascent, descent in (
                ("OS/2", "sTypoLineGap", "sTypoAscender", "sTypoDescender"),
                ("hhea", "lineGap", "ascent", "descent"),
            ):
                table = font.get_sfnt_table(table_name)
                if table is not None:
                    scale = (
                        prop.get_size_in_points() * self.dpi / 72 / font.get_sfnt_table("head")["unitsPerEm"]
                    )
                    metrics = (table[ascent] * scale, -table[descent] * scale, table[gap] * scale)
                    break
            _FONT_METRICS[(_font_key(prop.copy()), *key[1:])] = metrics
        return metrics

    def _render_string(self, font, key, features, language):
        """The glyphs of a string at the anchor (0, 0): a list of (coverage bitmap, left, top) in pixels.

        Each glyph is rendered at its place's fraction of a pixel (1/64, FreeType's unit) and kept
        (the last :data:`GLYPH_CACHE_SIZE`): a glyph at the same fraction elsewhere is the same
        bitmap moved by whole pixels, so a new string of known glyphs is only laid out.
        """
        _, size, _, s, angle, antialiased, flags, _, _ = key
        cos, sin = math.cos(math.radians(angle)), math.sin(math.radians(angle))
        matrix = (0x10000 * np.array([[cos, -sin], [sin, cos]])).round().astype(int)
        mode = ft2font.RenderMode.NORMAL if antialiased else ft2font.RenderMode.MONO
        glyphs = []
        for item in font._layout(s, flags=flags, features=features, language=language):
            x = round(0x40 * (item.x * cos - item.y * sin))  # the glyph's place in 1/64 pixel (y up)
            y = round(0x40 * (item.x * sin + item.y * cos))
            (whole_x, part_x), (whole_y, part_y) = divmod(x, 0x40), divmod(y, 0x40)
            glyph_key = (
                item.ft_object,  # the font object itself: kept alive with its glyphs, never mistaken
                size,
                self.dpi,
                item.glyph_index,
                flags,
                mode,
                matrix.tobytes(),
                part_x,
                part_y,
            )
            glyph = _GLYPHS.get(glyph_key)
            if glyph is None:
                glyph = _GLYPHS[glyph_key] = self._render_glyph(
                    item, size, matrix, (part_x, part_y), flags, mode
                )
                while len(_GLYPHS) > GLYPH_CACHE_SIZE:  # the oldest first
                    _GLYPHS.popitem(last=False)
            else:
                _GLYPHS.move_to_end(glyph_key)
            buffer, left, top = glyph
            glyphs.append((buffer, left + whole_x, top + whole_y))
        return glyphs

    def _render_glyph(self, item, size, matrix, offset, flags, mode):
        """One glyph of a layout rendered at ``offset`` (1/64 pixel): (coverage bitmap, left, top)."""
        glyph_font = item.ft_object
        glyph_font.set_size(size, self.dpi)
        glyph_font._set_transform(matrix, list(offset))
        bitmap = glyph_font._render_glyph(item.glyph_index, flags, mode)
        buffer = np.array(bitmap.buffer, dtype=np.uint8)  # a copy: the glyph's memory is FreeType's
        if mode == ft2font.RenderMode.MONO:
            buffer *= 0xFF
        return buffer, int(bitmap.left), int(bitmap.top)


_FONT_RC = ("font.serif", "font.sans-serif", "font.cursive", "font.fantasy", "font.monospace")


def _font_key(prop):
    """What picks the font of ``prop``: the properties and the families of the rcParams, as
    matplotlib's own cache of ``findfont`` keys it (so a kept string skips the font lookup)."""
    return prop, tuple(tuple(matplotlib.rcParams[name]) for name in _FONT_RC)


class TextCachingCanvas(FigureCanvasAgg):
    """An Agg canvas that draws with :class:`TextCachingRenderer` (the explorers' figures)."""

    def get_renderer(self):
        # as FigureCanvasAgg.get_renderer, with the renderer that keeps its text
        w, h = self.get_width_height(physical=True)
        key = w, h, self.figure.dpi
        if self._lastKey != key:
            self.renderer = TextCachingRenderer(w, h, self.figure.dpi)
            self._lastKey = key
        return self.renderer


def place_axis_labels(ax, renderer):
    """Put the x and y labels of ``ax`` where matplotlib puts them, and keep them there.

    matplotlib sets an axis label off the bounding boxes of the tick labels and of the spine at
    every draw, for every axis, and computes the tick labels' boxes twice a draw to do it. The same
    place comes cheaper from the tick labels' strings (a full draw of the path explorer's figure
    about 1.2 times faster: ``benchmarks/bench_widgets.py``, the row "draw, labels placed"): the
    left label goes ``labelpad`` beyond the widest y tick label, the bottom one beyond the tallest
    x tick label (at least the font's ``"lp"``, as matplotlib lays out a line), both past the
    ticks' pad and length. The labels stay there (``Axis.set_label_coords``) until
    the next call: call it before each draw whose limits may have changed. Only a bottom x label
    and a left y label are placed (the explorers' axes); an axis whose label is elsewhere, or axes
    switched off, are left to matplotlib. ``tests/test_widgets_base.py`` compares the result with
    matplotlib's own placement, to a tenth of a pixel.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    renderer : matplotlib.backend_bases.RendererBase
        The renderer of the draw to come (its text metrics).
    """
    if not ax.axison:
        return
    ax.apply_aspect()  # the box of an equal-aspect axes is set at the draw: set it now
    box, dpi = ax.bbox, ax.figure.dpi
    for axis, side in ((ax.xaxis, "bottom"), (ax.yaxis, "left")):
        if axis.get_label_position() != side or not axis.get_visible():
            continue
        shown = _shown_ticks(axis)
        tick = axis.get_major_ticks(1)[0]
        out = tick.get_tick_padding() * dpi / 72.0 if shown else 0.0  # the ticks' length outside the axes
        extent = _tick_label_extent(axis, renderer, shown, tick)  # the tick labels' width (y), height (x)
        if extent is not None:
            out = max(out, (tick.get_pad() + tick.get_tick_padding()) * dpi / 72.0 + extent)
        gap = out + axis.labelpad * dpi / 72.0
        x, y = axis.label.get_position()
        if side == "bottom":
            axis.set_label_coords(
                x, box.y0 - gap, transform=blended_transform_factory(ax.transAxes, IdentityTransform())
            )
        else:
            axis.set_label_coords(
                box.x0 - gap, y, transform=blended_transform_factory(IdentityTransform(), ax.transAxes)
            )


# matplotlib's Axis of 3.11 (the pieces of Axis.draw, called here in its order)
_AXIS_API = all(hasattr(maxis.Axis, name) for name in ("_update_ticks", "_get_ticklabel_bboxes"))


def quick_axis_draw(axis):
    """Draw ``axis`` without the tick labels' boxes when nothing needs them: the same pixels, sooner.

    matplotlib's ``Axis.draw`` computes the boxes of every tick label (a text layout each) for two
    uses: to place the axis label, which :func:`place_axis_labels` has put already (its position
    frozen), and to place the offset text (``1e5`` above an axis), when there is one. Where the
    label is frozen and the formatter has no offset, :func:`_draw_axis` draws the same ticks, label
    and (empty) offset text in the same order without them (a full draw of the path explorer's
    figure about 1.14 times faster: ``benchmarks/bench_widgets.py``, the row "draw, quick axes");
    otherwise, and on a matplotlib without those pieces, it is matplotlib's own draw.
    ``tests/test_widgets_base.py`` compares the pixels with matplotlib's draw on every explorer.
    """
    if _AXIS_API:
        axis.draw = _draw_axis.__get__(axis)


def _draw_axis(axis, renderer):
    """``Axis.draw`` of matplotlib 3.11 without the tick labels' boxes where nothing uses them."""
    if getattr(axis, "_autolabelpos", True) or not axis.get_visible():
        return type(axis).draw(axis, renderer)
    renderer.open_group(maxis.__name__, gid=axis.get_gid())
    ticks = axis._update_ticks()
    offset = axis.major.formatter.get_offset()
    if offset:  # the offset text goes past the tick labels
        axis._update_offset_text_position(*axis._get_ticklabel_bboxes(ticks, renderer))
    for tick in ticks:
        tick.draw(renderer)
    axis.label.draw(renderer)
    axis.offsetText.set_text(offset)
    axis.offsetText.draw(renderer)
    renderer.close_group(maxis.__name__)
    axis.stale = False
    return None


def _shown_ticks(axis):
    """The tick labels' strings of the major ticks ``axis`` draws (those in its view, to rounding)."""
    locs = axis.get_majorticklocs()
    texts = axis.get_major_formatter().format_ticks(locs)
    lo, hi = sorted(axis.get_view_interval())
    slack = 1e-10 * (hi - lo)  # as matplotlib: the ticks within the view, to rounding
    return [t for v, t in zip(locs, texts, strict=True) if lo - slack <= v <= hi + slack]


def _tick_label_extent(axis, renderer, shown, tick):
    """The widest (y axis) or tallest (x axis) of the tick labels ``shown``, in pixels, or None."""
    shown = [t for t in shown if t]
    if not shown or not tick.label1.get_visible():
        return None
    prop = tick.label1.get_fontproperties()
    sizes = [renderer.get_text_width_height_descent(t, prop, ismath=is_math_text(t)) for t in shown]
    if axis.axis_name == "y":
        return max(w for w, _, _ in sizes)
    lp = renderer.get_text_width_height_descent("lp", prop, ismath=False)[1]
    return max(max(h, lp) for _, h, _ in sizes)


def encode_png(rgba):
    """PNG bytes of an RGBA buffer of shape (height, width, 4), 8 bits a channel.

    Written here with :mod:`zlib` (fast compression, level 1, and no row filter: the images are
    small and short-lived, and a figure's flat areas compress as well without one). An opaque
    buffer (every alpha 255, as an explorer's figure with its white face) is encoded as RGB: the
    same picture, a quarter fewer bytes to compress. About twice as fast as Pillow's encoder at
    its fastest level on the path explorer's frames, for files of about the same size
    (``benchmarks/bench_widgets.py``, the row "PNG of a frame"); tests decode the bytes with
    Pillow and compare every pixel.

    Raises
    ------
    TypeError
        ``rgba`` not of 8-bit unsigned integers.
    ValueError
        ``rgba`` not of shape (height, width, 4) with both sides at least 1.
    """
    pixels = np.asarray(rgba)
    if pixels.dtype != np.uint8:
        raise TypeError(f"rgba must hold 8-bit unsigned integers, got dtype {pixels.dtype}")
    if pixels.ndim != 3 or pixels.shape[-1] != 4 or 0 in pixels.shape:
        raise ValueError(
            f"rgba must have shape (height, width, 4), both sides >= 1; got shape {pixels.shape}"
        )
    color_type = 6  # RGBA
    if bool((pixels[..., 3] == 255).all()):
        pixels, color_type = pixels[..., :3], 2  # RGB
    height, width, channels = pixels.shape
    rows = np.zeros((height, 1 + width * channels), dtype=np.uint8)  # each row: filter type 0, its bytes
    rows[:, 1:] = pixels.reshape(height, -1)
    header = struct.pack(">IIBBBBB", width, height, 8, color_type, 0, 0, 0)
    return b"".join(
        [
            b"\x89PNG\r\n\x1a\n",
            _png_chunk(b"IHDR", header),
            _png_chunk(b"IDAT", zlib.compress(rows.tobytes(), 1)),
            _png_chunk(b"IEND", b""),
        ]
    )


def _png_chunk(kind, data):
    """A PNG chunk: length, type, data and the CRC-32 of type and data."""
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
