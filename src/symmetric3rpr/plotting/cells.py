r"""The cells of a slice or a section, shaded by their number of solutions, and their table.

Presentation of :mod:`symmetric3rpr.cells`: :func:`~symmetric3rpr.cells.slice_cells` and
:func:`~symmetric3rpr.cells.section_cells` compute the cells (their boundaries, counts,
labels, samples, areas and neighbours); this module fills each cell's boundary with the colour
of its count (``CELL_COUNT_COLORS``, 0, 2, 4 or 6 real solutions of the direct
kinematics), writes its index and labels (Section V) where they fit and outside, with a leader
line, where they do not, and formats a list of cells as a table. It only decides where text
goes.

Companions of Figures 5, 6 (:func:`fig_cells_slice`) and 8 (:func:`fig_cells_section`), and the
change of the cells as :math:`\rho_1^2` passes the bifurcation values of Section IV
(:func:`fig_cell_transitions`).

A cheaper shading, for an explorer's first drawing of a new level: :func:`draw_count_raster`
colours each pixel of a raster by the number of solutions at its centre
(:func:`symmetric3rpr.cells.solution_count`, exact at each point), in the window the cells
would tile; it draws no cell, so it lists no cell either.
"""

from __future__ import annotations

import html

import matplotlib.colors as mcolors
import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, PathPatch
from matplotlib.path import Path

from .._validation import count, finite_scalar, flag
from ..cells import Cell, section_cells, slice_cells, solution_count
from ..coordinates import joint_from_nu_delta
from ..cusps import bifurcation_values, cusp_count
from ..example import manipulator_or_example
from ..singularities import deltoid
from ..surfaces import s2_section_r, s2_slice
from .draw import draw_nu_section, draw_slice
from .labels import clearance, thin
from .style import CUSP_COLOR, S1_COLOR, S2_COLOR, centred_text, check_axes, geometry_text, new_figure

__all__ = [
    "CELL_COUNT_COLORS",
    "draw_cells",
    "draw_count_raster",
    "count_window",
    "RASTER_PIXELS",
    "cells_table",
    "labels_text",
    "cell_transition_levels",
    "fig_cells_slice",
    "fig_cells_section",
    "fig_cell_transitions",
]

# A discrete, sequential scale: more solutions, darker; none of the curves' colours.
CELL_COUNT_COLORS = {0: "#f4f4f4", 2: "#fbe6a2", 4: "#f2b35b", 6: "#c08a4f"}
CELL_EDGE_COLOR = "0.45"  # cell boundaries not on S1 or S2 (the rest of C): dotted
BOUNDARY_COLOR = "0.2"  # the boundary of the joint space, rho_i^2 = 0
RASTER_PIXELS = 80  # pixels of draw_count_raster along the longer side of the window
PLANES = {
    "slice": (r"$\rho_2^2$", r"$\rho_3^2$", "(ρ2², ρ3²)"),
    "section": (r"$\delta_2$", r"$\delta_3$", "(δ2, δ3)"),
}


def _check_cells(cells):
    """``cells`` as a list of :class:`~symmetric3rpr.cells.Cell`: TypeError (not so), ValueError (empty)."""
    if isinstance(cells, Cell) or not hasattr(cells, "__len__"):
        raise TypeError(
            f"cells must be a list of Cell (from slice_cells or section_cells), got {type(cells).__name__}"
        )
    cells = list(cells)
    if not all(isinstance(c, Cell) for c in cells):
        other = next(type(c).__name__ for c in cells if not isinstance(c, Cell))
        raise TypeError(
            f"cells must be a list of Cell (from slice_cells or section_cells), got one of {other}"
        )
    if not cells:
        raise ValueError("cells must be a non-empty list of Cell (from slice_cells or section_cells)")
    return cells


def labels_text(labels):
    """The labels of a cell as text: ``{1,2,3}``, ``{0}``, or ``∅`` for none."""
    return "{" + ",".join(str(v) for v in labels) + "}" if labels else "∅"


def _window(cells):
    """The window the cells tile: the bounding box (x0, x1, y0, y1) of all their boundaries."""
    pts = np.concatenate([ring for cell in cells for ring in cell.boundary])
    (x0, y0), (x1, y1) = pts.min(axis=0), pts.max(axis=0)
    return float(x0), float(x1), float(y0), float(y1)


def _cell_path(cell):
    """A compound path of a cell: its outer boundary and its holes, each closed."""
    verts, codes = [], []
    for ring in cell.boundary:
        verts += [*ring, ring[0]]
        codes += [Path.MOVETO] + [Path.LINETO] * (len(ring) - 1) + [Path.CLOSEPOLY]
    return Path(np.asarray(verts, float), codes)


def _densified(ring, n=400):
    """About ``n`` points along a closed polygon (k, 2), its vertices among them (for distances to its edges)."""
    closed = np.vstack([ring, ring[:1]])
    edge = np.hypot(*np.diff(closed, axis=0).T)
    step = max(float(edge.sum()) / n, 1e-12)
    pieces = [
        a + np.linspace(0.0, 1.0, int(np.ceil(e / step)), endpoint=False)[:, None] * (b - a)
        for a, b, e in zip(closed[:-1], closed[1:], edge, strict=True)
    ]
    return np.concatenate(pieces)


def _inside(cell, points):
    """Which of points (N, 2) are inside a cell: inside its outer boundary, outside its holes."""
    inside = Path(cell.boundary[0]).contains_points(points)
    for hole in cell.boundary[1:]:
        inside &= ~Path(hole).contains_points(points)
    return inside


def _label_points(cell, n=24, most=40):
    """Where a cell's text may go: points of a grid inside the cell, farthest from its boundary first.

    At most ``most`` of them; the sample itself when no grid point is inside.
    """
    outer = cell.boundary[0]
    rings = thin(np.concatenate([_densified(ring) for ring in cell.boundary]), 1200)
    lo, hi = outer.min(axis=0), outer.max(axis=0)
    X, Y = np.meshgrid(np.linspace(lo[0], hi[0], n)[1:-1], np.linspace(lo[1], hi[1], n)[1:-1])
    cand = np.vstack([np.column_stack([X.ravel(), Y.ravel()]), cell.position[None, :]])
    cand = cand[_inside(cell, cand)]
    if len(cand) == 0:
        return np.asarray(cell.position, float)[None, :]
    return cand[np.argsort(-clearance(cand, rings), kind="stable")[:most]]


def _fits(cell, point, half_w, half_h):
    """Whether a text box of half sizes (data units) centred at point lies inside the cell (on a 7 x 3 grid)."""
    u, v = np.meshgrid(np.linspace(-1.0, 1.0, 7), np.linspace(-1.0, 1.0, 3))
    box = point + np.column_stack([half_w * u.ravel(), half_h * v.ravel()])
    return bool(_inside(cell, box).all())


def _data_per_point(ax):
    """Data units per typographic point along x and y, with the axes' current limits and box."""
    fig = ax.figure
    box = ax.get_position()
    width_pt = box.width * fig.get_figwidth() * 72.0
    height_pt = box.height * fig.get_figheight() * 72.0
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    return abs(x1 - x0) / width_pt, abs(y1 - y0) / height_pt


def _spread(targets, gap, lo=0.02, hi=0.98):
    """Positions (axes fraction) near ``targets`` (sorted), at least ``gap`` apart, within [lo, hi]."""
    y = np.clip(np.asarray(targets, float), lo, hi)
    for k in range(1, len(y)):  # upward sweep, then shift down what went over the top
        y[k] = max(y[k], y[k - 1] + gap)
    over = y[-1] - hi if len(y) else 0.0
    if over > 0:
        y -= over
        for k in range(len(y) - 2, -1, -1):
            y[k] = min(y[k], y[k + 1] - gap)
    return y


def _write_labels(ax, cells, fontsize, callouts):
    """Write each cell's index and labels: inside if it fits, else (``callouts``) outside with a leader."""
    per_x, per_y = _data_per_point(ax)
    outside = []
    written = {}
    for i, cell in enumerate(cells):
        text = f"{i}: {labels_text(cell.labels)}"
        points = _label_points(cell)
        point = points[0]  # the farthest from the boundary: the leader's end
        # One line, else the index above the labels; about 0.6 em a glyph, and a margin; at the
        # first of the points (farthest from the boundary first) where the text fits
        for shown, lines in ((text, 1), (f"{i}\n{labels_text(cell.labels)}", 2)):
            width = max(len(part) for part in shown.split("\n"))
            half = ((0.3 * width + 0.3) * fontsize * per_x, (0.6 * lines + 0.2) * fontsize * per_y)
            at = next((q for q in points if _fits(cell, q, *half)), None)
            if at is not None:
                written[i] = centred_text(ax, at, shown, fontsize, zorder=7, gid=f"cell{i}", linespacing=1.1)
                break
        if i not in written and callouts:
            outside.append((i, text, point))
    if not outside:
        return written
    y0, y1 = ax.get_ylim()
    outside.sort(key=lambda item: item[2][1])
    targets = [(p[1] - y0) / (y1 - y0) for _, _, p in outside]
    gap = 1.5 * fontsize * per_y / (y1 - y0)
    for (i, text, point), y in zip(outside, _spread(targets, gap), strict=True):
        written[i] = ax.annotate(
            text,
            xy=point,
            xycoords="data",
            xytext=(1.04, y),
            textcoords="axes fraction",
            ha="left",
            va="center",
            fontsize=fontsize,
            zorder=7,
            gid=f"cell{i}",
            annotation_clip=False,
            arrowprops={"arrowstyle": "-", "color": "0.25", "lw": 0.6, "shrinkA": 1, "shrinkB": 0},
        )
    return written


def draw_cells(ax, cells, *, labels=True, callouts=True, fontsize=8, edges=True):
    r"""Shade each cell by its number of solutions; write its index and labels.

    Each cell (:class:`symmetric3rpr.cells.Cell`) is filled, holes excepted, with
    ``CELL_COUNT_COLORS`` ``[cell.count]``; with ``edges`` its boundary is drawn dotted grey,
    which shows the arcs of the rest of :math:`C` (where the labels change and the count does
    not, :mod:`symmetric3rpr.cells`) once the curves :math:`S_1, S_2` are drawn over it. The
    limits become the window the cells tile, at equal scales. The boundary of the joint space
    (the lines :math:`\rho_i^2 = 0` in the window) is drawn solid dark grey and the curves
    already drawn in ``ax`` are clipped to the joint space: outside it (no cell) nothing is
    drawn or shaded. The text of a cell is
    ``"i: {labels}"`` (its index in ``cells`` and its labels in each aspect, Section V), at the
    point of the cell farthest from its boundary when it fits there, else (``callouts``) to the
    right of the axes with a leader line to that point.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Its position in the figure should be final (text is fitted to its size).
    cells : list of Cell
        From :func:`~symmetric3rpr.cells.slice_cells` or :func:`~symmetric3rpr.cells.section_cells`.
    labels : bool
        Write the texts at all.
    callouts : bool
        Write the texts that do not fit outside the axes; otherwise leave them out.
    fontsize : float
    edges : bool

    Returns
    -------
    dict
        ``{index: Text}`` of the texts written.
    """
    labels, callouts, edges = flag("labels", labels), flag("callouts", callouts), flag("edges", edges)
    ax = check_axes(ax)
    cells = _check_cells(cells)
    for i, cell in enumerate(cells):
        # add_artist, not add_patch: the limits are set to the window below, and add_patch's
        # update of the data limits walks every vertex of every polygon in Python
        ax.add_artist(
            PathPatch(
                _cell_path(cell),
                facecolor=CELL_COUNT_COLORS.get(cell.count, "w"),
                edgecolor=CELL_EDGE_COLOR if edges else "none",
                lw=0.7,
                ls=":",
                zorder=0.5,
                gid=f"cellpatch{i}",
            )
        )
    x0, x1, y0, y1 = _window(cells)
    _draw_joint_space(ax, _half_planes(cells), (x0, x1, y0, y1))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal", adjustable="box")
    return _write_labels(ax, cells, fontsize, callouts) if labels else {}


def _plane_kind(kind, level):
    """``kind`` ("slice" or "section") and ``level`` (a positive float) checked."""
    if not isinstance(kind, str):
        raise TypeError(f"kind must be 'slice' or 'section', got {type(kind).__name__}")
    if kind not in PLANES:
        raise ValueError(f"kind must be 'slice' or 'section', got {kind!r}")
    name = "rho1_sq" if kind == "slice" else "nu"
    level = finite_scalar(name, level)
    if level <= 0:
        raise ValueError(f"{name} must be positive, got {level!r}")
    return kind, level


def count_window(m, kind, level):
    r"""The window the cells of a slice or section tile, from the curves alone: (x0, x1, y0, y1).

    As :func:`symmetric3rpr.cells.slice_cells` and :func:`~symmetric3rpr.cells.section_cells`
    make it, without computing the cells: the box around :math:`C` (shifted, in a slice:
    :math:`c + 4C`) and :math:`S_2` (both roots :math:`r_\pm` of
    :func:`symmetric3rpr.surfaces.s2_section_r` in a section), sampled at 721 points each, widened
    by a tenth of its larger side on each side; then the bounding box of its part in the joint
    space (:math:`\rho_i^2 \ge 0`).

    Parameters
    ----------
    m : Manipulator, optional
    kind : {"slice", "section"}
    level : float
        :math:`\rho_1^2 = c > 0` or :math:`\nu = k > 0`.

    Returns
    -------
    tuple of float
    """
    m = manipulator_or_example(m)
    kind, level = _plane_kind(kind, level)
    curve = deltoid(m, 721)
    if kind == "slice":
        pts = [level + 4.0 * curve, s2_slice(m, level, 721)]
    else:
        psi = np.linspace(-np.pi / 2, 3 * np.pi / 2, 721)
        mid, w = s2_section_r(m, level, psi)
        real = w >= 0
        root = np.sqrt(np.where(real, w, 0.0))
        pts = [curve] + [m.deltas(psi[real], (mid + sign * root)[real]) for sign in (1.0, -1.0)]
    pts = np.concatenate(pts)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    margin = 0.1 * max(float(np.max(hi - lo)), 1e-3 * max(1.0, float(np.max(np.abs(pts)))))
    lo, hi = lo - margin, hi + margin
    poly = _clipped_window((lo[0], hi[0], lo[1], hi[1]), _joint_half_planes(kind, level))
    (x0, y0), (x1, y1) = poly.min(axis=0), poly.max(axis=0)
    return float(x0), float(x1), float(y0), float(y1)


def draw_count_raster(ax, m, kind, level, *, pixels=RASTER_PIXELS):
    r"""Shade a slice or section by the number of solutions at the centre of each pixel of a raster.

    A cheap first drawing of a level whose cells are not computed yet: the window of the cells
    (:func:`count_window`) is cut into square-ish pixels, ``pixels`` along its longer side, and
    each pixel inside the joint space is filled with ``CELL_COUNT_COLORS`` of
    :func:`symmetric3rpr.cells.solution_count` at its centre (the joint point
    :math:`(c, \rho_2^2, \rho_3^2)` of a slice, :func:`~symmetric3rpr.coordinates.joint_from_nu_delta`
    of a section): exact at that point (up to :data:`~symmetric3rpr.kinematics.EXACT_DISTANCE`
    from :math:`C`), so only the pixels a curve crosses may show the colour of one side for the
    other. Pixels whose centre is outside the joint space are left transparent. The limits
    become the window, at equal scales, and the boundary of the joint space is drawn and the
    curves already drawn are clipped to it, as in :func:`draw_cells`. No cell, no text.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    m : Manipulator, optional
    kind : {"slice", "section"}
    level : float
        :math:`\rho_1^2 = c > 0` or :math:`\nu = k > 0`.
    pixels : int
        Pixels along the longer side, 8 to 2000.

    Returns
    -------
    ndarray of int, shape (ny, nx)
        The counts, row 0 at the bottom (``y0``); -1 outside the joint space.
    """
    ax = check_axes(ax)
    m = manipulator_or_example(m)
    kind, level = _plane_kind(kind, level)
    pixels = count("pixels", pixels, 8, 2000)
    x0, x1, y0, y1 = window = count_window(m, kind, level)
    longer = max(x1 - x0, y1 - y0)
    nx, ny = (max(1, int(round(pixels * (side / longer)))) for side in (x1 - x0, y1 - y0))
    X, Y = np.meshgrid(
        x0 + (np.arange(nx) + 0.5) * (x1 - x0) / nx, y0 + (np.arange(ny) + 0.5) * (y1 - y0) / ny
    )
    xy = np.stack([X, Y], axis=-1)
    joint = (
        np.concatenate([np.full((ny, nx, 1), level), xy], axis=-1)
        if kind == "slice"
        else joint_from_nu_delta(level, xy)
    )
    inside = np.all(joint >= 0.0, axis=-1)
    counts = np.full((ny, nx), -1, dtype=int)
    counts[inside] = solution_count(m, joint[inside])
    table = np.zeros((7, 4), dtype=np.uint8)  # 8-bit RGBA: what Agg draws, without a float image to convert
    for n, colour in CELL_COUNT_COLORS.items():
        table[n] = np.round(255.0 * np.array(mcolors.to_rgba(colour)))
    rgba = np.where(inside[..., None], table[np.maximum(counts, 0)], np.uint8(0))
    ax.imshow(
        rgba,
        origin="lower",
        extent=window,
        interpolation="nearest",
        zorder=0.5,
        gid="count-raster",
        aspect="equal",
    )
    _draw_joint_space(ax, _joint_half_planes(kind, level), window)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal", adjustable="box")
    return counts


def _half_planes(cells):
    r"""The lines :math:`\rho_i^2 = 0` of the plane of the cells, as ``(a, c)`` with :math:`\rho_i^2 \propto a \cdot p + c`.

    A slice (position :math:`(\rho_2^2, \rho_3^2)`, the sample's last two coordinates): the
    axes. A section :math:`\nu = k` (:math:`k` the sum of the sample): the triangle of
    :func:`symmetric3rpr.cells.section_cells`.
    """
    cell = cells[0]
    if np.allclose(cell.position, cell.sample[1:], rtol=1e-12, atol=0.0):
        return _joint_half_planes("slice", None)
    return _joint_half_planes("section", float(np.sum(cell.sample)))


def _joint_half_planes(kind, level):
    r"""The lines :math:`\rho_i^2 = 0` of a slice (the axes) or of the section :math:`\nu = k` (``level``)."""
    if kind == "slice":
        return [((1.0, 0.0), 0.0), ((0.0, 1.0), 0.0)]
    return [((-4.0, -4.0), level), ((8.0, -4.0), level), ((-4.0, 8.0), level)]


def _clipped_window(window, planes):
    """The window's rectangle (x0, x1, y0, y1) clipped by the half-planes ``a . p + c >= 0``: a polygon (k, 2)."""
    x0, x1, y0, y1 = window
    poly = np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], float)
    for a, c in planes:
        value = poly @ np.asarray(a) + c
        out = []
        for i in range(len(poly)):
            p, q, fp, fq = poly[i - 1], poly[i], value[i - 1], value[i]
            if (fp >= 0) != (fq >= 0):
                out.append(p + (q - p) * (fp / (fp - fq)))
            if fq >= 0:
                out.append(q)
        poly = np.array(out) if out else np.empty((0, 2))
    return poly


def _draw_joint_space(ax, planes, window):
    """The boundary of the joint space (the lines of ``planes``) in the window (solid dark grey), and
    the curves drawn before clipped to it: outside (some rho_i^2 < 0) nothing is drawn."""
    x0, x1, y0, y1 = window
    size = max(x1 - x0, y1 - y0)
    poly = _clipped_window(window, planes)
    lines = []
    for a, c in planes:
        on = np.abs(poly @ np.asarray(a) + c) <= 1e-9 * size * np.hypot(*a)
        lines += [
            (poly[i], poly[(i + 1) % len(poly)])
            for i in range(len(poly))
            if on[i] and on[(i + 1) % len(poly)]
        ]
    clip = PathPatch(
        Path(np.vstack([poly, poly[:1]]), closed=True),
        transform=ax.transData,
        facecolor="none",
        edgecolor="none",
    )
    for artist in [*ax.lines, *ax.collections]:
        artist.set_clip_path(clip)
    for p, q in lines:
        ax.plot(
            [p[0], q[0]],
            [p[1], q[1]],
            color=BOUNDARY_COLOR,
            lw=1.4,
            zorder=4,
            gid="joint-boundary",
            solid_capstyle="butt",
        )


def _count_handles(curves=True, cusps=True):
    """Legend entries: the four counts, then the curves drawn over them."""
    handles = [
        Patch(facecolor=CELL_COUNT_COLORS[n], edgecolor="0.5", lw=0.5, label=f"{n} solutions")
        for n in sorted(CELL_COUNT_COLORS)
    ]
    if curves:
        handles += [
            Line2D([], [], color=S1_COLOR, lw=1.8, label="$S_1$"),
            Line2D([], [], color=S2_COLOR, lw=1.8, label="$S_2$"),
            Line2D([], [], color=CELL_EDGE_COLOR, lw=1.0, ls=":", label="rest of $C$"),
            Line2D([], [], color=BOUNDARY_COLOR, lw=1.4, label=r"$\rho_i^2 = 0$"),
        ]
    if cusps:
        handles.append(Line2D([], [], ls="", marker="o", color=CUSP_COLOR, ms=5, label="cusps"))
    return handles


def _neighbours_text(cell):
    """The neighbours of a cell grouped by what separates them: ``"S2: 1, 3; S1: 2"``."""
    parts = []
    for surface in ("S1", "S2", "C"):
        idx = sorted(j for j, s in cell.neighbours if s == surface)
        if idx:
            parts.append(f"{surface}: {', '.join(map(str, idx))}")
    if (None, "boundary") in cell.neighbours:
        parts.append("boundary")
    return "; ".join(parts) or "none"


def cells_table(cells, plane="slice", digits=3):
    r"""The cells as a small HTML table: index, count, labels, sample, area, neighbours.

    One row per cell (its index in ``cells``, as written on the figures of :func:`draw_cells`):
    the number of real solutions, the labels of each aspect (:attr:`Cell.labels`; those of the
    other aspect are the same, :mod:`symmetric3rpr.cells`), the sample point in the plane, the
    area (for a cell that reaches the window's edge, "outer": its area is that of its part in
    the window), and the neighbours grouped by the curve between them: :math:`S_1` (the count
    changes by 4), :math:`S_2` (by 2) or ``C``, the rest of :math:`C` (only the labels
    change), then "boundary" if the cell reaches the boundary of the joint space.

    Parameters
    ----------
    cells : list of Cell
    plane : {"slice", "section"}
        Names the coordinates of the sample: :math:`(\rho_2^2, \rho_3^2)` or :math:`(\delta_2, \delta_3)`.
    digits : int
        Significant digits of the numbers.

    Returns
    -------
    str
        HTML, narrow enough for the book's column (no fixed widths; small type).
    """
    cells = _check_cells(cells)
    if plane not in PLANES:
        raise ValueError(f"plane must be 'slice' or 'section', got {plane!r}")
    digits = count("digits", digits, 1, 12)
    head = ["cell", "solutions", "labels", f"sample {PLANES[plane][2]}", "area", "neighbours (across)"]
    rows = []
    for i, cell in enumerate(cells):
        x, y = cell.position
        area = f"{cell.area:.{digits}g}" if cell.bounded else "outer"
        row = [
            str(i),
            str(cell.count),
            labels_text(cell.labels),
            f"({x:.{digits}g}, {y:.{digits}g})",
            area,
            _neighbours_text(cell),
        ]
        rows.append("<tr>" + "".join(f"<td>{html.escape(v)}</td>" for v in row) + "</tr>")
    header = "<tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in head) + "</tr>"
    return (
        '<table class="cells-table" style="font-size:0.85em; max-width:100%">'
        f"<thead>{header}</thead><tbody>{''.join(rows)}</tbody></table>"
    )


# ------------------------------------------------------------------ figures
def _cells_figure(cells, draw_curves, plane, title):
    """A figure of one slice or section: curves, shaded cells, texts, legend below."""
    fig = new_figure(5.2)
    ax = fig.add_axes((0.09, 0.22, 0.62, 0.7))
    draw_curves(ax)
    draw_cells(ax, cells)
    ax.set_xlabel(PLANES[plane][0])
    ax.set_ylabel(PLANES[plane][1])
    ax.grid(False)
    fig.legend(
        handles=_count_handles(cusps=plane == "slice"),
        loc="lower center",
        ncols=4,
        fontsize=8,
        frameon=False,
        bbox_to_anchor=(0.45, 0.0),
    )
    ax.set_title(title, fontsize=10)
    return fig


def fig_cells_slice(m=None, rho1_sq=1.0):
    r"""Companion of Figs. 5 (:math:`c = 1`) and 6 (:math:`c = 4`): the cells of the slice :math:`\rho_1^2 = c`.

    The curves of :func:`~symmetric3rpr.plotting.draw_slice` over the cells of
    :func:`symmetric3rpr.cells.slice_cells` (:func:`draw_cells`): each shaded by its number of
    real solutions, with its index and labels.

    Parameters
    ----------
    m : Manipulator, optional
        Default: the paper's example.
    rho1_sq : float
        :math:`c > 0`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    m = manipulator_or_example(m)
    c = finite_scalar("rho1_sq", rho1_sq)
    cells = slice_cells(m, c)
    return _cells_figure(
        cells,
        lambda ax: draw_slice(ax, m, c, legend=False),
        "slice",
        f"The {len(cells)} cells of the slice $\\rho_1^2 = {c:g}$ ({geometry_text(m)})",
    )


def fig_cells_section(m=None, nu=8.0):
    r"""Companion of Fig. 8: the cells of the section :math:`\nu = k` in the :math:`(\delta_2, \delta_3)` plane.

    The curves of :func:`~symmetric3rpr.plotting.draw_nu_section` (without its labels) over
    the cells of :func:`symmetric3rpr.cells.section_cells` (:func:`draw_cells`).

    Parameters
    ----------
    m : Manipulator, optional
        Default: the paper's example (whose section :math:`\nu = 8` is Fig. 8).
    nu : float
        The level :math:`k > 0` of the section.

    Returns
    -------
    matplotlib.figure.Figure
        One panel: the section's curves, its cells shaded and annotated.
    """
    m = manipulator_or_example(m)
    k = finite_scalar("nu", nu)
    cells = section_cells(m, k)
    return _cells_figure(
        cells,
        lambda ax: draw_nu_section(ax, m, k, labels=False, legend=False),
        "section",
        f"The {len(cells)} cells of the section $\\nu = {k:g}$ ({geometry_text(m)})",
    )


def cell_transition_levels(m):
    r"""Levels :math:`c` of :math:`\rho_1^2` below, between and above the bifurcation values.

    The distinct values among :math:`\beta_1 \le \beta_2 \le \beta_3`
    (:func:`symmetric3rpr.cusps.bifurcation_values`, Section IV) cut :math:`c > 0` into
    intervals with 0, 1, 2, 3 cusps; one level in each: half the first value, the midpoints,
    and the last value plus half the last gap (plus half of it if it is alone).

    Returns
    -------
    ndarray, shape (k,)
        Increasing, positive; k = 1 + the number of distinct positive values.
    """
    m = manipulator_or_example(m)
    beta = np.asarray(bifurcation_values(m), float)
    beta = beta[beta > 0]
    distinct = (
        beta[np.concatenate([[True], np.diff(beta) > 1e-9 * max(1.0, beta[-1])])] if len(beta) else beta
    )
    if len(distinct) == 0:
        return np.array([1.0])
    last_gap = distinct[-1] - distinct[-2] if len(distinct) > 1 else distinct[-1]
    return np.concatenate(
        [[distinct[0] / 2], (distinct[:-1] + distinct[1:]) / 2, [distinct[-1] + last_gap / 2]]
    )


def _interval_text(c, beta):
    """Where c lies among the bifurcation values, as mathtext: ``\\beta_1 < c < \\beta_2``."""
    below = int(np.sum(beta < c))
    if below == 0:
        return r"$c < \beta_1$"
    if below == len(beta):
        return rf"$c > \beta_{below}$"
    return rf"$\beta_{below} < c < \beta_{below + 1}$"


def fig_cell_transitions(m=None, levels=None):
    r"""The cells of the slice :math:`\rho_1^2 = c` as :math:`c` passes :math:`\beta_1, \beta_2, \beta_3` (Section IV).

    Small multiples: one panel per level (by default :func:`cell_transition_levels`), the
    curves of :func:`~symmetric3rpr.plotting.draw_slice` over the cells of
    :func:`symmetric3rpr.cells.slice_cells`, shaded by count, each titled with its :math:`c`,
    where it lies among the bifurcation values, its number of cells and of cusps
    (:func:`symmetric3rpr.cusps.cusp_count`).

    Parameters
    ----------
    m : Manipulator, optional
        Default: the paper's example (where :math:`\beta_1 = \beta_2`: three intervals).
    levels : array_like of float, optional
        At most 6 positive levels.

    Returns
    -------
    matplotlib.figure.Figure
    """
    m = manipulator_or_example(m)
    levels = cell_transition_levels(m) if levels is None else np.atleast_1d(np.asarray(levels, float))
    if (
        levels.ndim != 1
        or not 1 <= len(levels) <= 6
        or not np.all(np.isfinite(levels))
        or np.any(levels <= 0)
    ):
        raise ValueError("levels must be 1 to 6 finite positive values of rho1^2")
    beta = np.asarray(bifurcation_values(m), float)
    ncols = 2 if len(levels) in (2, 4) else min(3, len(levels))
    nrows = int(np.ceil(len(levels) / ncols))
    height = 3.0 * nrows + 1.3
    fig = new_figure(height)
    # bottom: the tick labels and x-labels of the last row, then the two rows of the legend
    fig.subplots_adjust(
        left=0.08, right=0.98, bottom=1.15 / height, top=1.0 - 0.75 / height, wspace=0.28, hspace=0.5
    )
    axes = fig.subplots(nrows, ncols, squeeze=False).ravel()
    for ax, c in zip(axes, levels, strict=False):
        cells = slice_cells(m, float(c))
        draw_slice(ax, m, float(c), legend=False)
        draw_cells(ax, cells, labels=False)
        ax.grid(False)
        ax.tick_params(labelsize=8)
        ax.set_xlabel(r"$\rho_2^2$", fontsize=9, labelpad=1)
        ax.set_ylabel(r"$\rho_3^2$", fontsize=9, labelpad=1)
        k = cusp_count(m, float(c))
        ax.set_title(
            f"$c = {c:.3g}$, {_interval_text(c, beta)}\n{len(cells)} cells, {k} cusp{'s' if k != 1 else ''}",
            fontsize=9,
        )
    for ax in axes[len(levels) :]:
        ax.set_axis_off()
    fig.legend(handles=_count_handles(), loc="lower center", ncols=4, fontsize=8, frameon=False)
    fig.suptitle(f"Cells of the slices $\\rho_1^2 = c$ ({geometry_text(m)})", fontsize=10)
    return fig
