"""symmetric3rpr.widgets._base: the checks of the values given to an explorer, its update machinery."""

import io

import ipywidgets
import numpy as np
import pytest

from symmetric3rpr.widgets import _base


def test_running_under_test(monkeypatch):
    monkeypatch.delenv("SYMMETRIC3RPR_UNDER_TEST", raising=False)
    assert not _base.running_under_test()
    monkeypatch.setenv("SYMMETRIC3RPR_UNDER_TEST", "1")
    assert _base.running_under_test()
    monkeypatch.setenv("SYMMETRIC3RPR_UNDER_TEST", "0")
    assert not _base.running_under_test()


def test_player_frames(monkeypatch):
    monkeypatch.setenv("SYMMETRIC3RPR_UNDER_TEST", "1")
    assert _base.player_frames(None) == 6
    monkeypatch.setenv("SYMMETRIC3RPR_UNDER_TEST", "0")
    assert _base.player_frames(None) == 30
    assert _base.player_frames(np.int64(2)) == 2 and _base.player_frames(500) == 500
    for bad in (1, 0, -3, 501, 10**400):
        with pytest.raises(ValueError, match=r"frames must be an integer in \[2, 500\]"):
            _base.player_frames(bad)
    for bad in (True, 2.0, "3", 3 + 0j, [3]):
        with pytest.raises(TypeError, match="frames"):
            _base.player_frames(bad)


@pytest.mark.parametrize("value", [0, 1, 2, -2, 0.5, np.float32(1.5), np.int8(-1), np.array(1.25)])
def test_number_in_range_accepts_real_numbers_in_range(value):
    out = _base.number_in_range("x", value, -2.0, 2.0)
    assert type(out) is float and out == float(value)


@pytest.mark.parametrize(
    "value, error, match",
    [
        (2.0000001, ValueError, r"x must be a number in \[-2, 2\].*got 2.0000001"),
        (-5, ValueError, r"in \[-2, 2\]"),
        (10**400, ValueError, "finite"),
        (np.nan, ValueError, "finite"),
        (np.inf, ValueError, "finite"),
        (-np.inf, ValueError, "finite"),
        ([1.0], ValueError, "single number"),
        (np.array([1.0, 2.0]), ValueError, r"shape \(2,\)"),
        (True, TypeError, "real number"),
        (np.bool_(False), TypeError, "real number"),
        ("1", TypeError, "real number"),
        (1 + 0j, TypeError, "real number"),
        (np.complex128(1), TypeError, "real number"),
        (None, TypeError, "real number"),
    ],
)
def test_number_in_range_refuses(value, error, match):
    with pytest.raises(error, match=match):
        _base.number_in_range("x", value, -2.0, 2.0)


def test_numbers_in_ranges():
    ranges = [(0.0, 1.0), (-1.0, 1.0)]
    assert _base.numbers_in_ranges("p", (0.5, -1), ranges, "(a, b)") == (0.5, -1.0)
    assert _base.numbers_in_ranges("p", np.array([1.0, 1.0]), ranges, "(a, b)") == (1.0, 1.0)
    with pytest.raises(ValueError, match=r"p must be a sequence of 2 numbers \(a, b\), got shape \(3,\)"):
        _base.numbers_in_ranges("p", [0, 0, 0], ranges, "(a, b)")
    with pytest.raises(ValueError, match=r"shape \(2, 1\)"):
        _base.numbers_in_ranges("p", np.zeros((2, 1)), ranges, "(a, b)")
    with pytest.raises(ValueError, match=r"p\[1\] must be a number in \[-1, 1\]"):
        _base.numbers_in_ranges("p", [0, 2], ranges, "(a, b)")
    with pytest.raises(ValueError, match=r"p\[0\] must be a single number"):
        _base.numbers_in_ranges("p", [[0, 1], 0], ranges, "(a, b)")
    for bad in ("ab", 1.0, None, {0: 1, 1: 1}):
        with pytest.raises(TypeError, match="p must be a sequence of 2 numbers"):
            _base.numbers_in_ranges("p", bad, ranges, "(a, b)")


def test_checked_value_for_each_kind_of_control():
    ints = ipywidgets.IntSlider(value=0, min=0, max=5)
    assert _base.checked_value("k", ints, np.int16(5)) == 5
    with pytest.raises(ValueError, match=r"k must be an integer in \[0, 5\]"):
        _base.checked_value("k", ints, 6)
    for bad in (2.0, True, "2"):
        with pytest.raises(TypeError, match="k must be an integer"):
            _base.checked_value("k", ints, bad)
    labels = ipywidgets.ToggleButtons(options=[0, 1, 2, 3], value=3)
    assert _base.checked_value("label", labels, np.int64(2)) == 2
    with pytest.raises(ValueError, match="label must be one of 0, 1, 2, 3, got 7"):
        _base.checked_value("label", labels, 7)
    for bad in (True, 1.0, "1", None):
        with pytest.raises(TypeError, match="label must be one of 0, 1, 2, 3"):
            _base.checked_value("label", labels, bad)
    words = ipywidgets.ToggleButtons(options=["label", "pose"], value="label")
    assert _base.checked_value("by", words, "pose") == "pose"
    with pytest.raises(ValueError, match="by must be one of 'label', 'pose'"):
        _base.checked_value("by", words, "goal")
    with pytest.raises(TypeError):
        _base.checked_value("by", words, 1)
    floats = _base.slider("x", 0.0, -1.0, 1.0, 0.1)
    with pytest.raises(ValueError, match=r"x must be a number in \[-1, 1\]"):
        _base.checked_value("x", floats, 1.5)


class _Counter(_base.Explorer):
    """An explorer that draws nothing and counts its renders; ``x`` < 0 is an impossible value."""

    def __init__(self):
        self.renders = 0
        super().__init__(
            {"x": _base.slider("x", 0.5, -1.0, 1.0, 0.1), "k": ipywidgets.IntSlider(value=1, min=0, max=3)}
        )

    def _make_axes(self, fig):
        return [fig.add_subplot()]

    def render(self, values):
        self.renders += 1
        if values["x"] < 0:
            raise ValueError("x must not be negative here")
        if values["k"] == 3:
            raise ZeroDivisionError("unexpected")
        self.axes[0].plot([0, values["x"]], [0, 1])
        return [f"x = {values['x']:g}"]


def test_set_updates_once_and_refuses_bad_values():
    e = _Counter()
    assert e.renders == 1 and e.status_text == "x = 0.5"
    e.set(x=0.25, k=2)
    assert e.renders == 2 and e.values() == {"x": 0.25, "k": 2}
    e.controls["x"].value = 0.75  # a slider moved by the reader: one update
    assert e.renders == 3 and e.status_text == "x = 0.75"
    with pytest.raises(ValueError, match=r"x must be a number in \[-1, 1\]"):
        e.set(k=0, x=5.0)
    with pytest.raises(TypeError, match="unknown control"):
        e.set(y=0.0)
    with pytest.raises(TypeError, match="x must be a real number"):
        e.set(x="0.1")
    assert e.renders == 3 and e.values() == {"x": 0.75, "k": 2}  # nothing changed by a refusal


def test_impossible_values_and_unexpected_errors_become_the_message():
    e = _Counter()
    e.set(x=-0.5)
    assert e.message == "x must not be negative here" and e.error is None
    assert "x must not be negative here" in e.status.value and "Traceback" not in e.status.value
    assert not e.axes[0].lines and e.axes[0].texts  # the message is drawn instead
    e.set(x=0.5, k=3)
    assert isinstance(e.error, ZeroDivisionError) and "internal error" in e.message
    e.set(k=0)
    assert e.message is None and e.error is None and e.axes[0].lines
    assert bytes(e.image.value).startswith(b"\x89PNG\r\n\x1a\n")


# ------------------------------------------------------------ the text kept by the explorers' renderer
def _drawn(renderer_class, x, y, text, angle, size=10.0, antialiased=True):
    """The pixels of one string drawn by a fresh renderer of ``renderer_class`` at (x, y)."""
    from matplotlib.font_manager import FontProperties

    renderer = renderer_class(160, 120, 72)
    gc = renderer.new_gc()
    gc.set_antialiased(antialiased)
    gc.set_foreground("darkred")
    renderer.draw_text(gc, x, y, text, FontProperties(size=size), angle)
    return np.asarray(renderer.buffer_rgba()).copy()


@pytest.mark.parametrize("angle", [0.0, 90.0, 30.0])
@pytest.mark.parametrize("text", ["0", "−0.25", "δ2 ≥ Σ1 (blue)", "a\u0301b"])
@pytest.mark.parametrize("antialiased", [True, False])
def test_the_kept_text_is_what_agg_draws_at_the_pixel(text, angle, antialiased):
    """At an anchor on the pixel grid the kept glyphs are matplotlib's own Agg rendering, pixel for pixel,
    the first time (rendered) and the next (copied from the cache); off the grid, Agg's rendering at the
    anchor rounded to the nearest pixel."""
    from matplotlib.backends.backend_agg import RendererAgg

    _base._TEXT_CACHE.clear()
    agg = _drawn(RendererAgg, 40.0, 70.0, text, angle, antialiased=antialiased)
    assert agg[..., 3].any()  # something was drawn
    for _ in range(2):  # rendered, then kept
        kept = _drawn(_base.TextCachingRenderer, 40.0, 70.0, text, angle, antialiased=antialiased)
        np.testing.assert_array_equal(kept, agg)
    off = _drawn(_base.TextCachingRenderer, 40.4, 69.6, text, angle, antialiased=antialiased)
    np.testing.assert_array_equal(off, agg)
    assert not np.array_equal(_drawn(_base.TextCachingRenderer, 41.0, 70.0, text, angle), agg)


def test_the_kept_text_is_bounded_and_keyed_by_size(monkeypatch):
    from matplotlib.backends.backend_agg import RendererAgg

    monkeypatch.setattr(_base, "TEXT_CACHE_SIZE", 3)
    _base._TEXT_CACHE.clear()
    for size in (8.0, 9.0, 10.0, 12.0, 14.0):
        kept = _drawn(_base.TextCachingRenderer, 30.0, 60.0, "0.5", 0.0, size=size)
        np.testing.assert_array_equal(kept, _drawn(RendererAgg, 30.0, 60.0, "0.5", 0.0, size=size))
        assert len(_base._TEXT_CACHE) <= 3
    assert sorted(key[1] for key in _base._TEXT_CACHE) == [10.0, 12.0, 14.0]  # the oldest dropped


def test_the_explorers_draw_with_the_kept_text():
    """An explorer's figure, drawn with the kept text, against plain Agg: only text moves, by less than a pixel."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from symmetric3rpr.widgets import PathExplorer

    e = PathExplorer()
    assert isinstance(e.figure.canvas, _base.TextCachingCanvas)
    e.figure.canvas.draw()
    kept = np.asarray(e.figure.canvas.buffer_rgba()).astype(int)
    plain = FigureCanvasAgg(e.figure)
    plain.draw()
    agg = np.asarray(plain.buffer_rgba()).astype(int)
    differ = np.any(kept != agg, axis=-1)
    assert 0 < differ.mean() < 0.05  # text only: a few percent of the pixels
    # every differing pixel is within a pixel of the texts as plain Agg draws them
    from matplotlib.text import Text

    renderer = plain.get_renderer()
    ink = np.zeros(differ.shape, dtype=bool)
    height = ink.shape[0]
    for text in e.figure.findobj(Text):
        if text.get_visible() and text.get_text():
            box = text.get_window_extent(renderer)
            rows = slice(max(int(height - box.y1) - 1, 0), int(height - box.y0) + 2)
            ink[rows, max(int(box.x0) - 1, 0) : int(box.x1) + 2] = True
    near = ink.copy()
    for axis in (0, 1):
        for step in (1, -1):
            near |= np.roll(ink, step, axis=axis)
    assert np.all(near[differ])


@pytest.mark.parametrize("size", [6.0, 9.0, 10.0, 17.5])
@pytest.mark.parametrize("text", ["0", "distances: |g| to Σ2 (red),\n|r − r_Γ(ψ)| to Σ1 (blue)", "a\nb\nc"])
def test_the_kept_font_metrics_lay_text_out_as_agg(text, size):
    """Text laid out with the kept font heights (ascent, descent, line gap) has Agg's boxes, line by line."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg, RendererAgg
    from matplotlib.figure import Figure

    _base._FONT_METRICS.clear()
    fig = Figure(dpi=72)
    FigureCanvasAgg(fig)
    for kwargs in ({}, {"linespacing": 1.6}, {"rotation": 30.0}, {"fontweight": "bold"}):
        artist = fig.text(0.3, 0.4, text, fontsize=size, **kwargs)
        for _ in range(2):  # computed, then kept
            kept = artist._get_layout(_base.TextCachingRenderer(300, 200, 72))
            agg = artist._get_layout(RendererAgg(300, 200, 72))
            np.testing.assert_array_equal(kept[0].bounds, agg[0].bounds)
            assert kept[1] == agg[1]


@pytest.mark.parametrize("size", [6.0, 10.0, 17.5])
@pytest.mark.parametrize("text", ["0", "−0.25", "1000", "δ2 ≥ Σ1", "lp"])
def test_the_kept_text_sizes_are_agg_s(text, size):
    """The sizes of plain strings the renderer keeps are Agg's, computed then kept, for each size."""
    from matplotlib.backends.backend_agg import RendererAgg
    from matplotlib.font_manager import FontProperties

    _base._TEXT_SIZES.clear()
    prop = FontProperties(size=size)
    agg = RendererAgg(100, 100, 72).get_text_width_height_descent(text, prop, False)
    for _ in range(2):  # computed, then kept
        kept = _base.TextCachingRenderer(100, 100, 72).get_text_width_height_descent(text, prop, False)
        assert kept == agg
    assert len(_base._TEXT_SIZES) == 1


def _label_positions(fig):
    """The x and y labels' anchors of every axes of ``fig``, in pixels."""
    return np.array(
        [
            [axis.label.get_transform().transform(axis.label.get_position()) for axis in (ax.xaxis, ax.yaxis)]
            for ax in fig.axes
        ]
    )


def _automatic(fig):
    """Give the labels of ``fig`` back to matplotlib's own placement and draw: their positions then."""
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            axis._autolabelpos = True
    fig.canvas.draw()
    return _label_positions(fig)


@pytest.mark.parametrize(
    "limits",
    [
        ((0.0, 1.0), (0.0, 1.0)),
        ((-2.5, 2.5), (-1e4, 3e4)),  # wide y tick labels, with signs
        ((0.0, 1e-3), (-0.123, 0.0)),  # an offset or long decimals
        ((1e6, 1e6 + 1.0), (5.0, 5.0 + 1e-9)),  # the formatter's offset text
    ],
)
@pytest.mark.parametrize("aspect", ["auto", "equal"])
def test_place_axis_labels_puts_them_where_matplotlib_does(limits, aspect):
    """place_axis_labels against matplotlib's own placement (from the tick labels' boxes, at the draw), to a
    tenth of a pixel, on axes of several kinds of tick labels, equal aspect (a box set at the draw), a
    second font size, ticks inward and no ticks at all."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(8.0, 3.0), dpi=72)
    _base.TextCachingCanvas(fig)
    axes = fig.subplots(1, 3)
    for ax in axes:
        ax.set_xlim(*limits[0])
        ax.set_ylim(*limits[1])
        ax.set_aspect(aspect, adjustable="datalim")
        ax.set_xlabel("x label")
        ax.set_ylabel("y label")
    axes[1].tick_params(labelsize=14, direction="in", length=6.0)
    axes[2].set_xticks([])
    axes[2].set_yticks([])
    expected = _automatic(fig)
    renderer = fig.canvas.get_renderer()
    for ax in fig.axes:
        _base.place_axis_labels(ax, renderer)
    fig.canvas.draw()
    np.testing.assert_allclose(_label_positions(fig), expected, atol=0.1)


def _every_explorer():
    """One explorer of each kind, the path explorer in its three ways (plan, stroke, loop)."""
    from symmetric3rpr.widgets import AssemblyModeExplorer, DeltoidExplorer, PathExplorer, SliceExplorer

    return (
        PathExplorer(),
        PathExplorer(limits=(0.0, 2.5)),
        PathExplorer(mode="loop around a cusp", start_label=1),
        DeltoidExplorer(),
        SliceExplorer(),
        AssemblyModeExplorer(),
    )


def test_the_explorers_place_their_labels_as_matplotlib_does():
    """Every explorer's axis labels, after an update, where matplotlib's own placement puts them (to a tenth
    of a pixel); and an axes switched off (a message shown) is left alone."""
    from symmetric3rpr.widgets import PathExplorer

    for e in _every_explorer():
        placed = _label_positions(e.figure)
        np.testing.assert_allclose(placed, _automatic(e.figure), atol=0.1, err_msg=type(e).__name__)
    off = PathExplorer(limits=(2.0, 1.0))  # an empty stroke: a message, the axes off
    assert off.message is not None and not any(ax.axison for ax in off.figure.axes)


@pytest.mark.parametrize("shape", [(1, 1), (259, 792), (7, 3)])
@pytest.mark.parametrize("opaque", [True, False])
def test_encode_png_is_read_back_pixel_for_pixel(shape, opaque):
    """encode_png's bytes, decoded by Pillow (an independent decoder), are the buffer: RGB when opaque, RGBA
    otherwise; and the explorers' frames are (the path explorer's blitted figure)."""
    from PIL import Image

    rng = np.random.default_rng(sum(shape))
    rgba = rng.integers(0, 256, (*shape, 4), dtype=np.uint8)
    if opaque:
        rgba[..., 3] = 255
    image = Image.open(io.BytesIO(_base.encode_png(rgba)))
    assert image.mode == ("RGB" if opaque else "RGBA")
    np.testing.assert_array_equal(np.asarray(image), rgba[..., :3] if opaque else rgba)
    from symmetric3rpr.widgets import PathExplorer

    e = PathExplorer()
    e.controls["frame"].value = 3
    drawn = np.asarray(e.figure.canvas.buffer_rgba())[..., :3]
    np.testing.assert_array_equal(np.asarray(Image.open(io.BytesIO(bytes(e.image.value)))), drawn)


def test_encode_png_refuses():
    for bad in (np.zeros((4, 4, 4)), np.zeros((4, 4, 4), dtype=np.uint16), [[["a"] * 4]]):
        with pytest.raises(TypeError, match="rgba must hold 8-bit unsigned integers"):
            _base.encode_png(bad)
    for bad in (np.zeros((4, 4, 3), np.uint8), np.zeros((4, 4), np.uint8), np.zeros((0, 4, 4), np.uint8)):
        with pytest.raises(ValueError, match=r"rgba must have shape \(height, width, 4\)"):
            _base.encode_png(bad)


def test_an_explorer_s_png_is_what_savefig_gives():
    """Explorer.png (the canvas drawn, encode_png) has the pixels of matplotlib's savefig at the figure's dpi."""
    from PIL import Image

    from symmetric3rpr.widgets import DeltoidExplorer, SliceExplorer

    for e in (DeltoidExplorer(), SliceExplorer()):
        buffer = io.BytesIO()
        e.figure.savefig(buffer, format="png", dpi=e.figure.dpi)
        saved = np.asarray(Image.open(io.BytesIO(buffer.getvalue())).convert("RGB"))
        np.testing.assert_array_equal(np.asarray(Image.open(io.BytesIO(e.png()))), saved)


def test_glyphs_kept_from_other_strings_are_what_agg_draws():
    """A new string whose glyphs were rendered for other strings (at other places, other fractions of a
    pixel) is drawn from the kept glyphs: matplotlib's own Agg rendering, pixel for pixel; with no glyph
    kept too; and the glyphs kept are bounded."""
    from matplotlib.backends.backend_agg import RendererAgg

    _base._GLYPHS.clear()
    _base._TEXT_CACHE.clear()
    for text in ("ν = 13.32; label 3", "sample 1/219: label 3, to the middle of the stroke"):
        _drawn(_base.TextCachingRenderer, 17.0, 50.0, text, 0.0)
        _drawn(_base.TextCachingRenderer, 20.0, 60.0, text, 30.0)
    kept = len(_base._GLYPHS)
    assert kept > 0
    for text, angle in (("label 3: ν = 31.23", 0.0), ("the stroke 1/912, sample", 0.0), ("ν = 13.32", 30.0)):
        _base._TEXT_CACHE.clear()  # the string is new: only its glyphs may be kept
        agg = _drawn(RendererAgg, 40.0, 70.0, text, angle)
        np.testing.assert_array_equal(_drawn(_base.TextCachingRenderer, 40.0, 70.0, text, angle), agg)
    assert len(_base._GLYPHS) > kept  # some glyphs were at new fractions of a pixel, some were kept


def test_the_kept_glyphs_are_bounded(monkeypatch):
    monkeypatch.setattr(_base, "GLYPH_CACHE_SIZE", 5)
    _base._GLYPHS.clear()
    _base._TEXT_CACHE.clear()
    from matplotlib.backends.backend_agg import RendererAgg

    text = "bounded glyphs 0.25"
    np.testing.assert_array_equal(
        _drawn(_base.TextCachingRenderer, 30.0, 60.0, text, 0.0), _drawn(RendererAgg, 30.0, 60.0, text, 0.0)
    )
    assert len(_base._GLYPHS) == 5


def _matplotlib_s_axis_draws(fig):
    """Give the axes of ``fig`` back matplotlib's own ``Axis.draw`` (undo quick_axis_draw)."""
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            axis.__dict__.pop("draw", None)


def test_the_quick_axis_draw_has_matplotlib_s_pixels():
    """Every explorer drawn with quick_axis_draw (labels placed, no offset) against matplotlib's own Axis.draw:
    the same pixels; and where there is an offset text, or the labels are matplotlib's to place, or an
    axis is hidden, the same pixels too (matplotlib's way)."""
    from matplotlib.figure import Figure

    for e in _every_explorer():
        assert all("draw" in axis.__dict__ for ax in e.figure.axes for axis in (ax.xaxis, ax.yaxis))
        quick = np.frombuffer(e.png(), dtype=np.uint8)
        _matplotlib_s_axis_draws(e.figure)
        assert np.array_equal(np.frombuffer(e.png(), dtype=np.uint8), quick), type(e).__name__
    fig = Figure(figsize=(8.0, 3.0), dpi=72)
    _base.TextCachingCanvas(fig)
    axes = fig.subplots(1, 3)
    axes[0].set_xlim(1e6, 1e6 + 1.0)  # an offset text on both axes
    axes[0].set_ylim(5.0, 5.0 + 1e-9)
    axes[1].yaxis.set_visible(False)
    axes[2].set_xlabel("left to matplotlib")
    for ax in axes:
        for axis in (ax.xaxis, ax.yaxis):
            _base.quick_axis_draw(axis)
    renderer = fig.canvas.get_renderer()
    for ax in axes[:2]:
        _base.place_axis_labels(ax, renderer)
    fig.canvas.draw()
    assert axes[0].xaxis.offsetText.get_text() and axes[0].yaxis.offsetText.get_text()
    quick = np.asarray(fig.canvas.buffer_rgba()).copy()
    _matplotlib_s_axis_draws(fig)
    fig.canvas.draw()
    np.testing.assert_array_equal(np.asarray(fig.canvas.buffer_rgba()), quick)
