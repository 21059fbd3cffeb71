"""Tests of symmetric3rpr.plotting.cells: the cells drawn, annotated and tabulated as symmetric3rpr.cells returns them.

The shading is checked against an independent count: the number of real solutions of the
direct kinematics (:func:`symmetric3rpr.cells.solution_count`, itself checked against a Groebner
basis in tests/test_cells.py) on a grid of the plane, not against the cells' own ``count``.
"""

import re
from collections import Counter

import matplotlib.colors as mcolors
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.patches import PathPatch
from matplotlib.path import Path
from matplotlib.text import Annotation

import symmetric3rpr as s3
from symmetric3rpr import plotting
from symmetric3rpr.cells import section_cells, slice_cells, solution_count
from symmetric3rpr.coordinates import joint_from_nu_delta
from symmetric3rpr.cusps import bifurcation_values, cusp_count
from symmetric3rpr.kinematics import EXACT_DISTANCE
from symmetric3rpr.plotting import cells as pc
from symmetric3rpr.singularities import deltoid
from symmetric3rpr.surfaces import lowest_nu

from ._plotting_helpers import displayed_px_per_point, new_axes, png_width, visible_texts
from .conftest import geometries
from .kinematics_support import distance_to_c, exact_solutions

M = s3.paper_example()
DISTINCT = s3.Manipulator(1.0, -0.3, 0.8)  # three distinct bifurcation values, of the same order


@pytest.fixture(scope="module")
def fig5_cells():
    return slice_cells(M, 1.0)


def _cell_patches(ax):
    return [p for p in ax.patches if isinstance(p, PathPatch) and (p.get_gid() or "").startswith("cellpatch")]


def _colour_at(patches, points):
    """The fill colour (RGB) drawn at each point: that of the patch containing it (None if none)."""
    out = [None] * len(points)
    for p in patches:
        inside = p.get_path().contains_points(points)
        for k in np.flatnonzero(inside):
            out[k] = mcolors.to_rgb(p.get_facecolor())
    return out


@pytest.mark.parametrize(
    ("kind", "level"), [("slice", 1.0), ("slice", 4.0), ("slice", 0.5), ("section", 8.0)]
)
def test_shading_is_the_number_of_solutions(kind, level):
    cells = (slice_cells if kind == "slice" else section_cells)(M, level)
    ax = new_axes()
    plotting.draw_cells(ax, cells, labels=False)
    patches = _cell_patches(ax)
    assert len(patches) == len(cells)
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    X, Y = np.meshgrid(np.linspace(x0, x1, 83)[1:-1], np.linspace(y0, y1, 79)[1:-1])
    xy = np.column_stack([X.ravel(), Y.ravel()])
    joint = (
        np.column_stack([np.full(len(xy), level), xy]) if kind == "slice" else joint_from_nu_delta(level, xy)
    )
    keep = (joint >= 0).all(axis=1)
    counts = solution_count(M, joint[keep])
    drawn = _colour_at(patches, xy[keep])
    expected = [mcolors.to_rgb(pc.CELL_COUNT_COLORS[int(n)]) for n in counts]
    agree = np.mean([d is not None and np.allclose(d, e) for d, e in zip(drawn, expected, strict=True)])
    # Only grid points within rounding of S1 or S2 (or in cells thinner than the grid) may differ.
    assert agree > 0.99, agree
    seen = {tuple(np.round(e, 3)) for e in expected}
    assert len(seen) >= 3  # the test sees several counts


def test_every_cell_is_annotated_with_its_index_and_labels(fig5_cells):
    fig = plotting.fig_cells_slice(rho1_sq=1.0)
    ax = fig.axes[0]
    texts = {t.get_gid(): t for t in ax.texts if (t.get_gid() or "").startswith("cell")}
    assert sorted(texts) == sorted(f"cell{i}" for i in range(len(fig5_cells)))
    for i, cell in enumerate(fig5_cells):
        t = texts[f"cell{i}"]
        words = t.get_text().replace("\n", " ").replace(":", "").split()
        assert words == [str(i), pc.labels_text(cell.labels)]
        # The text, or the end of its leader line, is inside the cell it names.
        anchor = np.asarray(t.xy if isinstance(t, Annotation) else t.get_position(), float)
        assert pc._inside(cell, anchor[None, :])[0], i


def test_thin_cells_get_a_leader_line_and_wide_ones_do_not():
    cells = slice_cells(M, 0.05)  # 11 cells, some of area 1e-3 of the window
    fig = plotting.fig_cells_slice(rho1_sq=0.05)
    ax = fig.axes[0]
    window = sum(c.area for c in cells)
    for t in ax.texts:
        gid = t.get_gid() or ""
        if not gid.startswith("cell"):
            continue
        cell = cells[int(gid[4:])]
        if cell.area < 1e-3 * window:
            assert isinstance(t, Annotation) and t.arrow_patch is not None, gid
        if not cell.bounded:
            assert not isinstance(t, Annotation), gid
    callouts = [t for t in ax.texts if isinstance(t, Annotation)]
    assert callouts
    y = sorted(t.xyann[1] for t in callouts)
    assert np.min(np.diff(y)) > 0.02  # the callouts do not overlap


def test_a_text_that_fits_somewhere_in_its_cell_is_written_there():
    """Issue 23: the six-solution cell of fig-cells-6 was labelled outside on a long leader, its
    text being too wide at the point farthest from the boundary though it fits lower down. Now
    each text goes to the first point (farthest first) where its box lies inside the cell: the
    corners of the text's rendered box are inside the cell."""
    cells = slice_cells(M, 4.0)
    fig = plotting.fig_cells_slice(rho1_sq=4.0)
    ax = fig.axes[0]
    FigureCanvasAgg(fig).draw()
    renderer = fig.canvas.get_renderer()
    six = next(i for i, c in enumerate(cells) if c.count == 6)
    texts = {t.get_gid(): t for t in ax.texts}
    assert not isinstance(texts[f"cell{six}"], Annotation)
    for gid, t in texts.items():
        if gid and gid.startswith("cell") and not isinstance(t, Annotation):
            box = t.get_window_extent(renderer).transformed(ax.transData.inverted())
            corners = np.array([[box.x0, box.y0], [box.x0, box.y1], [box.x1, box.y0], [box.x1, box.y1]])
            assert pc._inside(cells[int(gid[4:])], corners).all(), gid


def test_draw_cells_frames_the_window_the_cells_tile(fig5_cells):
    ax = new_axes()
    assert plotting.draw_cells(ax, fig5_cells, labels=False) == {}
    outer = next(c for c in fig5_cells if not c.bounded).boundary[0]
    size = float(np.max(np.ptp(outer, axis=0)))
    np.testing.assert_allclose(ax.get_xlim(), [outer[:, 0].min(), outer[:, 0].max()], atol=1e-12 * size)
    np.testing.assert_allclose(ax.get_ylim(), [outer[:, 1].min(), outer[:, 1].max()], atol=1e-12 * size)
    area = np.ptp(outer[:, 0]) * np.ptp(outer[:, 1])
    assert sum(c.area for c in fig5_cells) == pytest.approx(area, rel=1e-3)


@pytest.mark.parametrize("kind", ["slice", "section"])
def test_draw_cells_draws_the_boundary_and_clips_the_curves(kind):
    """The lines rho_i^2 = 0 in the window are drawn (on the window's edge or inside it, where
    every rho_i^2 >= 0 on one side), and the curves drawn before are clipped to the joint space."""
    ax = new_axes()
    if kind == "slice":
        m, level = M, 1.0
        plotting.draw_slice(ax, m, level, legend=False)
        cells = slice_cells(m, level)
        to_joint = lambda p: np.concatenate([np.full(p.shape[:-1] + (1,), level), p], axis=-1)  # noqa: E731
    else:
        m, level = s3.Manipulator(1.0, 0.3, 0.8), 6.0
        plotting.draw_nu_section(ax, m, level, labels=False, legend=False)
        cells = section_cells(m, level)
        to_joint = lambda d: joint_from_nu_delta(level, d)  # noqa: E731
    curves = list(ax.lines)
    plotting.draw_cells(ax, cells, labels=False)
    edges = [line for line in ax.lines if line.get_gid() == "joint-boundary"]
    assert edges
    for line in edges:  # on a line rho_i^2 = 0: one coordinate of the joint point vanishes at both ends
        ends = to_joint(np.column_stack(line.get_data()))
        scale = np.max(np.abs(ends))
        assert np.any(np.all(np.abs(ends) <= 1e-9 * scale, axis=0))
    assert curves and all(c.get_clip_path() is not None for c in curves)
    clip = curves[0].get_clip_path().get_fully_transformed_path()  # display coordinates
    assert clip.contains_points(ax.transData.transform(np.array([c.position for c in cells]))).all()
    far = np.array([[-1e3, -1e3]])  # some rho_i^2 < 0 there in both planes
    assert not clip.contains_points(ax.transData.transform(far)).any()


def test_draw_cells_rejects_what_is_not_cells(fig5_cells):
    for bad, err in (("cells", TypeError), ([], ValueError), (fig5_cells[0], TypeError), ([1, 2], TypeError)):
        with pytest.raises(err, match="^cells must be"):
            plotting.draw_cells(new_axes(), bad)
    with pytest.raises(TypeError, match="^ax must be"):
        plotting.draw_cells("axes", fig5_cells)


# ------------------------------------------------------------------ the table
def _rows(table):
    return [re.findall(r"<td>(.*?)</td>", row) for row in re.findall(r"<tr>(.*?)</tr>", table)[1:]]


@pytest.mark.parametrize("kind", ["slice", "section"])
def test_cells_table_lists_every_cell(kind):
    cells = slice_cells(M, 1.0) if kind == "slice" else section_cells(M, 8.0)
    table = plotting.cells_table(cells, plane=kind)
    rows = _rows(table)
    assert len(rows) == len(cells)
    for i, (row, cell) in enumerate(zip(rows, cells, strict=True)):
        index, count, labels, sample, area, neighbours = row
        assert int(index) == i and int(count) == cell.count
        assert labels == pc.labels_text(cell.labels).replace("∅", "∅")
        x, y = (float(v) for v in re.findall(r"-?[\d.]+(?:e-?\d+)?", sample))
        np.testing.assert_allclose([x, y], cell.position, rtol=5e-3, atol=5e-3)
        assert (area == "outer") == (not cell.bounded)
        if cell.bounded:
            assert float(area) == pytest.approx(cell.area, rel=5e-3)
        # Each neighbour under the curve between them; as many as the record has.
        listed = Counter()
        for part in neighbours.split("; "):
            if part == "boundary":  # the cell reaches the boundary of the joint space
                assert (None, "boundary") in cell.neighbours
                listed["boundary"] += 1
                continue
            surface, idx = part.split(": ")
            for j in idx.split(", "):
                assert (int(j), surface) in cell.neighbours
                listed[surface] += 1
        assert sum(listed.values()) == len(cell.neighbours)
    assert ("(ρ2², ρ3²)" if kind == "slice" else "(δ2, δ3)") in table


def test_cells_table_counts_change_as_the_structure_says(fig5_cells):
    # Independent of the formatting: across S2 the counts in the table differ by 2, across S1 by 4.
    rows = _rows(plotting.cells_table(fig5_cells))
    count = [int(r[1]) for r in rows]
    for i, row in enumerate(rows):
        for part in row[5].split("; "):
            if part == "boundary":
                continue
            surface, idx = part.split(": ")
            for j in map(int, idx.split(", ")):
                assert abs(count[i] - count[j]) == {"S2": 2, "S1": 4, "C": 0}[surface]


def test_cells_table_rejects_bad_arguments(fig5_cells):
    with pytest.raises(ValueError, match="plane"):
        plotting.cells_table(fig5_cells, plane="joint")
    with pytest.raises(ValueError, match="^digits must be"):
        plotting.cells_table(fig5_cells, digits=0)
    with pytest.raises(TypeError, match="^digits must be an integer"):
        plotting.cells_table(fig5_cells, digits=3.0)
    with pytest.raises(TypeError, match="^cells must be"):
        plotting.cells_table("cells")


# ------------------------------------------------------------------ the figures
@pytest.mark.parametrize(
    ("fn", "level", "cells"),
    [
        ("fig_cells_slice", 1.0, slice_cells),
        ("fig_cells_slice", 4.0, slice_cells),
        ("fig_cells_section", 8.0, section_cells),
    ],
)
def test_companion_figures_say_how_many_cells(fn, level, cells):
    fig = getattr(plotting, fn)(None, level)
    n = len(cells(M, level))
    assert f"The {n} cells" in fig.axes[0].get_title()
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert [f"{k} solutions" for k in (0, 2, 4, 6)] == legend[:4]


def test_transition_levels_lie_one_in_each_interval_of_the_bifurcation_values():
    beta = bifurcation_values(DISTINCT)
    assert np.all(np.diff(beta) > 0.1)  # why this geometry: three distinct values
    levels = pc.cell_transition_levels(DISTINCT)
    assert len(levels) == 4
    # Below beta_1, between each pair, above beta_3: 0, 1, 2, 3 cusps (Section IV).
    assert [cusp_count(DISTINCT, c) for c in levels] == [0, 1, 2, 3]
    assert np.all(np.searchsorted(beta, levels) == np.arange(4))
    # The paper's example has beta_1 = beta_2 = 1/8: three intervals, so three levels.
    assert [cusp_count(M, c) for c in pc.cell_transition_levels(M)] == [0, 2, 3]


def test_fig_cell_transitions_panels():
    fig = plotting.fig_cell_transitions(DISTINCT)
    levels = pc.cell_transition_levels(DISTINCT)
    panels = [ax for ax in fig.axes if ax.axison]
    assert len(panels) == len(levels)
    for ax, c in zip(panels, levels, strict=True):
        title = ax.get_title()
        assert f"$c = {c:.3g}$" in title
        n = len(slice_cells(DISTINCT, float(c)))
        k = cusp_count(DISTINCT, float(c))
        assert f"{n} cells, {k} cusp" in title
        assert len(_cell_patches(ax)) == n
    with pytest.raises(ValueError, match="levels"):
        plotting.fig_cell_transitions(levels=[1.0, -1.0])
    with pytest.raises(ValueError, match="levels"):
        plotting.fig_cell_transitions(levels=np.linspace(0.1, 1, 7))


@pytest.mark.parametrize(
    "make",
    [
        lambda: plotting.fig_cells_slice(rho1_sq=1.0),
        lambda: plotting.fig_cells_slice(rho1_sq=4.0),
        lambda: plotting.fig_cells_slice(rho1_sq=0.05),
        lambda: plotting.fig_cells_section(nu=8.0),
        lambda: plotting.fig_cell_transitions(DISTINCT),
    ],
    ids=["fig-cells-5", "fig-cells-6", "thin", "fig-cells-8", "transitions"],
)
def test_no_text_smaller_than_9_css_px_in_the_book(make):
    # As tests/test_plotting_figures.py: the PNG is shown at its width, shrunk to the content column.
    fig = make()
    assert 6.0 <= fig.get_figwidth() <= 7.0
    scale = displayed_px_per_point(png_width(fig._repr_png_()), fig.get_figwidth())
    sizes = {t.get_text(): t.get_fontsize() * scale for t in visible_texts(fig)}
    smallest = min(sizes, key=sizes.get)
    assert sizes[smallest] >= plotting.style.MIN_TEXT_PX, (smallest, sizes[smallest])


@pytest.mark.parametrize(
    "make",
    [
        lambda: plotting.fig_cells_slice(rho1_sq=1.0),
        lambda: plotting.fig_cells_section(nu=8.0),
        lambda: plotting.fig_cell_transitions(DISTINCT),
    ],
    ids=["fig-cells-5", "fig-cells-8", "transitions"],
)
def test_the_legend_covers_no_axis_label(make):
    """The figure legend below the panels overlaps none of their tick labels or axis labels
    (the transitions figure once put its legend over the x-labels of its last row)."""
    fig = make()
    renderer = FigureCanvasAgg(fig).get_renderer()
    fig.draw(renderer)
    legends = [leg.get_window_extent(renderer) for leg in fig.legends]
    assert legends
    for ax in fig.axes:
        if not ax.axison:
            continue
        texts = [ax.xaxis.label, *ax.get_xticklabels()]
        for text in texts:
            if text.get_text() and text.get_visible():
                box = text.get_window_extent(renderer)
                assert not any(box.overlaps(leg) for leg in legends), text.get_text()


# ------------------------------------------------------------------ the raster of counts
def _pixel_centres(window, shape):
    """The centres (ny, nx, 2) of the pixels of a raster of ``shape`` over ``window``, as draw_count_raster says."""
    x0, x1, y0, y1 = window
    ny, nx = shape
    X, Y = np.meshgrid(
        x0 + (np.arange(nx) + 0.5) * (x1 - x0) / nx, y0 + (np.arange(ny) + 0.5) * (y1 - y0) / ny
    )
    return np.stack([X, Y], axis=-1)


def _joint_of(kind, level, xy):
    if kind == "slice":
        return np.concatenate([np.full(xy.shape[:-1] + (1,), level), xy], axis=-1)
    return joint_from_nu_delta(level, xy)


@settings(max_examples=max(12, settings.default.max_examples // 6), deadline=None)
@given(
    m=geometries(),
    kind=st.sampled_from(["slice", "section"]),
    above=st.floats(0.05, 3.0),
    seed=st.integers(0, 2**32 - 1),
)
def test_count_raster_is_the_exact_count_at_each_pixel_centre(m, kind, above, seed):
    """Against the exact counter of tests/kinematics_support.py (exact discriminant, 60-digit
    roots), at 25 random pixels inside the joint space: only pixels whose centre is within the
    bound of EXACT_DISTANCE of C, or with g^2 within rounding of 0 (on S2), are left out."""
    beta = float(max(np.max(bifurcation_values(m)), 1e-3))
    level = above * beta if kind == "slice" else lowest_nu(m) * (1.0 + above)
    ax = new_axes()
    counts = pc.draw_count_raster(ax, m, kind, level, pixels=40)
    window = pc.count_window(m, kind, level)
    assert (ax.get_xlim(), ax.get_ylim()) == ((window[0], window[1]), (window[2], window[3]))
    joint = _joint_of(kind, level, _pixel_centres(window, counts.shape))
    inside = np.all(joint >= 0, axis=-1)
    assert np.array_equal(counts < 0, ~inside)
    image = next(im for im in ax.images if im.get_gid() == "count-raster")
    rgba = np.asarray(image.get_array())
    assert rgba.dtype == np.uint8  # 8-bit RGBA, as Agg draws it
    assert np.all(rgba[~inside][:, 3] == 0)  # outside the joint space: transparent
    for n in np.unique(counts[inside]):  # the colour of the count, to the nearest of 256 levels
        colour = np.array(mcolors.to_rgba(pc.CELL_COUNT_COLORS[int(n)]))
        assert np.all(np.abs(rgba[counts == n] / 255.0 - colour) <= 0.5 / 255.0)
    w_c = float(np.max(np.ptp(deltoid(m, 721), axis=0)))
    rng = np.random.default_rng(seed)
    rows, cols = np.nonzero(inside)
    checked = 0
    for i in rng.choice(len(rows), size=min(25, len(rows)), replace=False):
        point = joint[rows[i], cols[i]]
        delta = (point[1:] - point[0]) / 4.0
        bound = EXACT_DISTANCE * np.finfo(float).eps * (w_c + float(np.max(point)))
        if distance_to_c(m, delta) <= bound:
            continue
        exact = exact_solutions(m, point)
        if any(abs(g) <= 1e3 * np.finfo(float).eps * (point[0] + 1.0) for g in exact["g2"]):
            continue  # on S2 within rounding
        assert counts[rows[i], cols[i]] == exact["count"], (m, kind, level, point)
        checked += 1
    assert checked >= min(20, len(rows))


@pytest.mark.parametrize(("kind", "level"), [("slice", 1.0), ("slice", 4.0), ("section", 8.0)])
def test_count_raster_agrees_with_the_cells(kind, level):
    """The raster (a count per point) and the cells (from the curves) give the same count at
    every pixel centre but those a curve passes through: at least 97 % of 80 x 80."""
    cells = (slice_cells if kind == "slice" else section_cells)(M, level)
    counts = pc.draw_count_raster(new_axes(), M, kind, level)
    assert max(counts.shape) == pc.RASTER_PIXELS
    window = pc.count_window(M, kind, level)
    pts = np.concatenate([ring for cell in cells for ring in cell.boundary])  # the cells' window
    tiled = (pts[:, 0].min(), pts[:, 0].max(), pts[:, 1].min(), pts[:, 1].max())
    assert np.allclose(window, tiled, rtol=0.0, atol=1e-3 * (window[1] - window[0]))
    xy = _pixel_centres(window, counts.shape).reshape(-1, 2)
    of_cell = np.full(len(xy), -1)
    for cell in cells:  # inside its outer boundary, outside its holes
        holes = [Path(ring).contains_points(xy) for ring in cell.boundary[1:]]
        of_cell[Path(cell.boundary[0]).contains_points(xy) & ~np.any(holes, axis=0)] = cell.count
    inside = counts.ravel() >= 0
    assert np.mean(of_cell[inside] == counts.ravel()[inside]) > 0.97
    assert np.all(of_cell[~inside] == -1)  # no cell outside the joint space


def test_count_raster_rejects_bad_arguments():
    ax = new_axes()
    with pytest.raises(ValueError, match="^kind must be 'slice' or 'section'"):
        pc.draw_count_raster(ax, M, "cut", 1.0)
    with pytest.raises(TypeError, match="^kind must be"):
        pc.draw_count_raster(ax, M, 3, 1.0)
    with pytest.raises(ValueError, match="^rho1_sq must be positive"):
        pc.draw_count_raster(ax, M, "slice", 0.0)
    with pytest.raises(ValueError, match="^nu must be positive"):
        pc.draw_count_raster(ax, M, "section", -1.0)
    with pytest.raises(ValueError, match="^pixels"):
        pc.draw_count_raster(ax, M, "slice", 1.0, pixels=2)
    with pytest.raises(TypeError, match="^m must be a Manipulator"):
        pc.draw_count_raster(ax, "example", "slice", 1.0)
