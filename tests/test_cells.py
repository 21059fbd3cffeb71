"""Tests of symmetric3rpr.cells: the count of solutions and the cells of slices and sections."""

import itertools

import mpmath
import numpy as np
import pytest
import sympy
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st

from symmetric3rpr import Manipulator, _arrangement, _cell_curves
from symmetric3rpr._arrangement import hull_area_bound, point_in_polygon
from symmetric3rpr._cell_curves import SMALL_CELL_AT_CUSP, moved_end_regions, slice_curves
from symmetric3rpr.assembly_modes import assembly_mode_label, length_scale
from symmetric3rpr.cells import (
    LEVEL_FLOOR,
    LEVELS,
    RESOLUTION,
    _resolved_or_none,
    _slice_cells_at,
    _solutions_and_labels,
    check_cell_structure,
    section_cells,
    slice_cells,
    solution_count,
)
from symmetric3rpr.coordinates import joint_from_nu_delta
from symmetric3rpr.cusps import cusp_angles
from symmetric3rpr.singularities import critical_r, singular_tolerance
from symmetric3rpr.surfaces import lowest_nu

from .conftest import geometries
from .kinematics_support import exact_solutions, paper_cubic


def roots_count(m, rho):
    """Independent count: companion-matrix eigenvalues of (9) (numpy.roots), then (10) and (4).

    Returns the count and the smallest distance to a degeneracy (a near-double root of (9),
    psi near +-pi/2 where (10) divides by cos psi, or g^2 near 0), to skip points on S1 u S2.
    """
    b, d, h = m.b, m.d, m.h
    d2, d3 = (rho[1] - rho[0]) / 4, (rho[2] - rho[0]) / 4
    roots = np.roots(paper_cubic(b, d, h, d2, d3))
    count, margin = 0, np.inf
    for i in range(len(roots)):  # a near-double root: a point near S1
        for j in range(i):
            margin = min(margin, abs(roots[i] - roots[j]) / (1 + abs(roots[i])))
    for z in roots:
        if abs(z.imag) > 1e-7 * (1 + abs(z)):
            continue
        c = np.cos(np.arctan(z.real))
        margin = min(margin, abs(c))
        r = 0.5 * (b * c - d2 / (b * c))
        g2 = rho[0] / 4 - r * r
        margin = min(margin, abs(g2) / (1 + rho[0]))
        count += 2 * (g2 > 0)
    if len(roots) < 3:  # degree drop: psi = pi/2 is a root
        margin = 0.0
    return count, margin


@settings(max_examples=40)
@given(geometries(), st.integers(0, 2**32 - 1))
def test_solution_count_against_numpy_roots(m, seed):
    rng = np.random.default_rng(seed)
    poses = np.stack(
        [rng.uniform(-np.pi / 2, np.pi / 2, 30), rng.normal(0, 1.5, 30), rng.normal(0, 1.5, 30)], -1
    )
    rho = np.concatenate([m.leg_lengths_squared(*poses.T), rng.uniform(0, 8, (30, 3))])
    got = solution_count(m, rho)
    for point, n in zip(rho, got, strict=True):
        want, margin = roots_count(m, point)
        if margin > 1e-5:
            assert n == want, (m, point)


@pytest.mark.parametrize(
    "m",
    [Manipulator(1, -0.7, 0.9), Manipulator(1, 1.6, 0.8), Manipulator(1.3, 0.4, -0.6), Manipulator(2, 1, 1)],
)
def test_solution_count_special_geometries(m):
    """d < 0, d > b, h < 0 and b = 2d, where (9) or (12) degenerate in places."""
    rng = np.random.default_rng(7)
    poses = np.stack(
        [rng.uniform(-np.pi / 2, np.pi / 2, 400), rng.normal(0, 1.5, 400), rng.normal(0, 1.5, 400)], -1
    )
    rho = m.leg_lengths_squared(*poses.T)
    got = solution_count(m, rho)
    checked = 0
    for point, n in zip(rho, got, strict=True):
        want, margin = roots_count(m, point)
        if margin > 1e-5:
            assert n == want
            checked += 1
    assert checked > 300
    # every joint point of a pose has at least that pose and its mirror g -> -g
    assert np.all(got >= 2)


def test_solution_count_shape_and_direct_kinematics(example):
    rng = np.random.default_rng(3)
    rho = rng.uniform(0, 6, (4, 5, 3))
    got = solution_count(example, rho)
    assert got.shape == (4, 5)
    real = np.sum(~np.isnan(example.direct_kinematics(rho)[..., 0]), axis=-1)
    assert np.array_equal(got, real)
    assert isinstance(solution_count(example, rho[0, 0]), int)


@pytest.mark.parametrize(
    "bad, err",
    [
        ([1j, 1, 1], TypeError),
        ([True, False, True], TypeError),
        ([True, 2, 3], TypeError),
        (["1", "2", "3"], TypeError),
        ([1, 2], ValueError),
        ([[1, 2, 3, 4]], ValueError),
        ([[1, 2, 3], [1, 2]], ValueError),
        ([1, np.nan, 1], ValueError),
        ([1, -1, 1], ValueError),
        (3.0, ValueError),
    ],
)
def test_solution_count_rejects(example, bad, err):
    """Issue 20: the validation's contract (a wrong type is a TypeError, booleans inside too; a
    ragged list a ValueError of the package, not numpy's)."""
    with pytest.raises(err, match=r"^rho_sq must"):
        solution_count(example, bad)


def test_levels_rejected(example):
    for bad in (0.0, -1.0, np.nan):
        with pytest.raises(ValueError, match="rho1_sq"):
            slice_cells(example, bad)
        with pytest.raises(ValueError, match="nu"):
            section_cells(example, bad)


# ------------------------------------------------------------------ cells
def _window_area(cells, to_joint):
    """The area of the window's part of the joint space: the box of the cells' boundaries cut
    by the half-planes rho_i^2 >= 0 (affine in the plane, read off to_joint), by the shoelace
    (in coordinates from a corner of the polygon)."""
    pts = np.concatenate([ring for c in cells for ring in c.boundary])
    (x0, y0), (x1, y1) = pts.min(0), pts.max(0)
    poly = [np.array(p, float) for p in ((x0, y0), (x1, y0), (x1, y1), (x0, y1))]
    base = to_joint(np.zeros((1, 2)))[0]
    grad = np.stack([to_joint(np.eye(2)[k][None])[0] - base for k in range(2)], -1)  # (3, 2)
    for i in range(3):
        val = [float(grad[i] @ p + base[i]) for p in poly]
        out = []
        for k in range(len(poly)):
            p, q, fp, fq = poly[k - 1], poly[k], val[k - 1], val[k]
            if (fp >= 0) != (fq >= 0):
                out.append(p + (q - p) * fp / (fp - fq))
            if fq >= 0:
                out.append(q)
        poly = out
    P = np.array(poly) - poly[0]  # from a corner: far from the origin the products cancel
    return 0.5 * abs(float(np.sum(P[:, 0] * np.roll(P[:, 1], -1) - np.roll(P[:, 0], -1) * P[:, 1])))


def _in_cell(points, cell):
    ok = point_in_polygon(points, cell.boundary[0])
    for hole in cell.boundary[1:]:
        ok &= ~point_in_polygon(points, hole)
    return ok


def _count_structure(cells):
    """The counts' part of the structure: across S2 the count changes by 2, across S1 by 4.

    For cells cut by S1 and S2 only (``by_labels=False``) the labels need not follow the
    rules of check_cell_structure: the rest of C can run through a cell.
    """
    return [
        (i, j, s)
        for i, c in enumerate(cells)
        for j, s in c.neighbours
        if j is not None and abs(cells[j].count - c.count) != {"S1": 4, "S2": 2}[s]
    ]


def _check_cells(m, cells, to_joint, raster=120, by_labels=True):
    """Count and labels at the samples, areas, structure and a raster of solution_count.

    The cells tile the window's part of the joint space (rho_i^2 >= 0): their areas add up to
    its area, every pixel there is in exactly one cell (of the pixel's count, but for a thin
    border), and every sample is in the joint space.
    """
    assert (check_cell_structure(cells) if by_labels else _count_structure(cells)) == []
    assert not cells[0].bounded or all(c.bounded for c in cells)
    assert sum(c.area for c in cells) == pytest.approx(_window_area(cells, to_joint), rel=1e-9)
    assert all(c.area > 0 for c in cells)
    for cell in cells:
        assert np.allclose(to_joint(cell.position[None])[0], cell.sample)
        assert np.all(cell.sample >= 0)
        sols = m.direct_kinematics(cell.sample)
        sols = sols[~np.isnan(sols[:, 0])]
        assert len(sols) == cell.count
        if len(sols):
            aspect = np.atleast_1d(m.aspect(*sols.T))
            label = np.atleast_1d(assembly_mode_label(m, *sols.T))
            assert tuple(sorted(label[aspect > 0])) == cell.labels
            assert tuple(sorted(label[aspect < 0])) == cell.labels_minus == cell.labels
    # raster: every pixel of the window in the joint space inside exactly one cell, of its count
    pts = np.concatenate([ring for c in cells for ring in c.boundary])
    (x0, y0), (x1, y1) = pts.min(0), pts.max(0)
    X, Y = np.meshgrid(np.linspace(x0, x1, raster + 2)[1:-1], np.linspace(y0, y1, raster + 2)[1:-1])
    P = np.stack([X.ravel(), Y.ravel()], -1)
    joint = to_joint(P)
    # pixels on a line rho_i^2 = 0 (the grid of a section can run along one) are on no cell's side
    inside = np.all(joint >= 1e-12 * np.max(np.abs(joint)), axis=-1)
    counts = _raster_counts(m, to_joint, P)
    owner = np.full(len(P), -1)
    for k, cell in enumerate(cells):
        mine = _in_cell(P, cell)
        assert not np.any(mine & (owner >= 0))
        owner[mine] = k
    # pixels within rounding of a curve may disagree: at most a thin border
    assert np.mean(owner[inside] >= 0) > 0.995
    # no cell reaches outside the joint space (but for rounding on its boundary lines)
    assert np.all(to_joint(P[owner >= 0]) >= -1e-12 * np.max(np.abs(to_joint(P))))
    agree = np.array([cells[k].count if k >= 0 else -1 for k in owner[inside]]) == counts[inside]
    assert np.mean(agree) > 0.995
    grid = np.where(inside, counts, -1).reshape(X.shape)
    return _components_of(grid, _links(m, to_joint, X, Y, grid)), owner.reshape(X.shape)


def _raster_counts(m, to_joint, points):
    """solution_count at points of the plane; -1 where a rho_i^2 < 0 (outside the joint space)."""
    joint = to_joint(points)
    valid = np.all(joint >= 0, axis=-1)
    counts = np.full(len(points), -1)
    counts[valid] = solution_count(m, joint[valid])
    return counts


_LINK_POINTS = np.arange(1, 16) / 16  # points between two neighbouring pixels


def _links(m, to_joint, X, Y, grid, values=None):
    """Which neighbouring pixels are linked: same count at both and at 15 points between them
    (``values``: the points (n, 2) to the pixels' values instead of their counts).

    A 4-neighbour fill of equal counts leaks between opposite corners where two curves
    cross (an S2 self-crossing): two pixels on either side of a curve that both have the
    count of the far side are not joined, since a point between them has another count.
    """
    out = []
    for axis in (1, 0):  # horizontal links (i, j)-(i, j+1), then vertical (i, j)-(i+1, j)
        a = [slice(None), slice(None)]
        b = [slice(None), slice(None)]
        a[axis], b[axis] = slice(None, -1), slice(1, None)
        ax, bx, ay, by = X[tuple(a)], X[tuple(b)], Y[tuple(a)], Y[tuple(b)]
        px = ax[..., None] + _LINK_POINTS * (bx - ax)[..., None]
        py = ay[..., None] + _LINK_POINTS * (by - ay)[..., None]
        points = np.stack([px.ravel(), py.ravel()], -1)
        between = (_raster_counts(m, to_joint, points) if values is None else values(points)).reshape(
            px.shape
        )
        here = grid[tuple(a)]
        out.append((here == grid[tuple(b)]) & np.all(between == here[..., None], axis=-1))
    return out


def _components_of(grid, links):
    """Connected components of a grid of pixels, joined only through ``links`` (a flood fill)."""
    right, down = links
    label = np.full(grid.shape, -1)
    rows, cols = grid.shape
    n = 0
    for start in zip(*np.nonzero(label < 0), strict=True):
        if label[start] >= 0:
            continue
        stack = [start]
        label[start] = n
        for _ in range(grid.size):  # bounded: each pixel is pushed once
            if not stack:
                break
            i, j = stack.pop()
            steps = (
                (i, j + 1, j + 1 < cols and right[i, j]),
                (i, j - 1, j > 0 and right[i, j - 1]),
                (i + 1, j, i + 1 < rows and down[i, j]),
                (i - 1, j, i > 0 and down[i - 1, j]),
            )
            for a, b, linked in steps:
                if linked and label[a, b] < 0:
                    label[a, b] = n
                    stack.append((a, b))
        n += 1
    return label


def _raster_regions_hold_cells(components, owner, cells, min_pixels=12):
    """Every raster region of the joint space of more than a few pixels lies in one cell, and
    two such regions lie in two cells (of S1, S2 cells).

    The raster's regions are joined only through the joint space (_links: a link through a
    point outside it, some rho_i^2 < 0, joins nothing), so that two regions that meet only
    through negative values are two regions. A region may lie in several cells of one count
    that come within a pixel of each other: where two branches of S2 cross at a small angle,
    the thin sectors between the opposite sectors, or a neck of another cell between two
    cells, or where S2 touches a line rho_i^2 = 0 (two cells meet at the point), are narrower
    than the spacing of the link points near there, and no raster of that resolution
    separates them; and two regions may lie in one cell that is narrower than a pixel between
    them (the counts of the pixels are checked against the cells anyway; a cell is a face of
    the curves' graph, connected, and _check_cells finds none of its pixels outside the joint
    space). Returns the main cell of each region.
    """
    pts = np.concatenate([ring for c in cells for ring in c.boundary])
    pixel = float(np.hypot(*(np.ptp(pts, axis=0) / components.shape[::-1])))
    main_of = {}
    for k in range(components.max() + 1):
        pix = (components == k) & (owner >= 0)
        if pix.sum() < min_pixels:
            continue
        owners, freq = np.unique(owner[pix], return_counts=True)
        main_of[k] = int(owners[np.argmax(freq)])
        if freq.max() >= 0.9 * pix.sum():
            continue
        main = owners[freq >= 0.05 * pix.sum()]
        assert freq[np.isin(owners, main)].sum() >= 0.9 * pix.sum()
        assert len({cells[i].count for i in main}) == 1
        for i in main[1:]:
            assert _touch(cells[main[0]], cells[i]) < pixel
    return main_of


def _touch(a, b):
    """The smallest distance between the boundary vertices of two cells."""
    pa, pb = np.concatenate(a.boundary), np.concatenate(b.boundary)
    return float(np.min(np.hypot(*(pa[:, None, :] - pb[None, :, :]).transpose(2, 0, 1))))


def _slice_joint(c):
    return lambda xy: np.concatenate([np.full(xy.shape[:-1] + (1,), c), xy], axis=-1)


def _section_joint(k):
    return lambda d: joint_from_nu_delta(k, d)


def test_paper_slice_1(example):
    cells = slice_cells(example, 1.0)
    _check_cells(example, cells, _slice_joint(1.0))
    plain = slice_cells(example, 1.0, by_labels=False)
    comps, owner = _check_cells(example, plain, _slice_joint(1.0), by_labels=False)
    _raster_regions_hold_cells(comps, owner, plain)
    counts = sorted((c.count, c.labels) for c in cells)
    # two cusps (beta_2 = 1/8 < 1 < beta_3 = 2): the counts 0, 2, 4, 6 all occur
    assert {c for c, _ in counts} == {0, 2, 4, 6}


def test_paper_slice_4_deltoid_area(example):
    """Above beta_3 = 2 the whole hypocycloid is in the slice: its inside has area 16 * pi / 4.

    The hypocycloid of the example is inscribed in the circle of radius R = sqrt(9/8) (Section
    III-C); a deltoid rolled by a circle of radius a = R/3 has area 2 pi a^2 = pi/4, and the
    slice shows 4C (rho_i^2 = c + 4 delta_i).
    """
    cells = slice_cells(example, 4.0)
    _check_cells(example, cells, _slice_joint(4.0))
    six = [c for c in cells if c.count == 6]
    assert len(six) == 1 and six[0].labels == (1, 2, 3)
    assert six[0].area == pytest.approx(16 * np.pi / 4, rel=1e-11)  # Green's theorem on the curves


def test_paper_section_8(example):
    cells = section_cells(example, 8.0)
    _check_cells(example, cells, _section_joint(8.0))
    # Figure 8: S2 an oval around C; label 0 between them, 1, 2, 3 inside C; outside S2 no
    # solution, in four cells: S2 touches each line rho_i^2 = 0 of the triangle (where
    # r = a_i, rho_i^2 = 4 (r - a_i)^2 on it), that of rho_2^2 and rho_3^2 twice
    assert sorted((c.count, c.labels) for c in cells) == [(0, ())] * 4 + [(2, (0,)), (6, (1, 2, 3))]
    assert all((None, "boundary") in c.neighbours for c in cells if c.count == 0)
    plain = section_cells(example, 8.0, by_labels=False)
    comps, owner = _check_cells(example, plain, _section_joint(8.0), by_labels=False)
    total = sum(c.area for c in plain)
    assert set(_raster_regions_hold_cells(comps, owner, plain).values()) >= {
        i for i, c in enumerate(plain) if c.area > 0.02 * total
    }
    inside = next(c for c in cells if c.count == 6)
    assert inside.area == pytest.approx(np.pi / 4, rel=1e-11)


def _area_inside_c(m, n=2**18):
    """The area inside C (equation (12)) in the (delta2, delta3) plane: the shoelace of a
    polygon of n points of C, extrapolated (Richardson) from n/2 points; independent of the
    cells' own arrangement and quadrature."""

    def shoelace(k):
        psi = np.pi * np.arange(k) / k
        p = m.deltas(psi, critical_r(m, psi))
        return 0.5 * abs(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))

    return (4.0 * shoelace(n) - shoelace(n // 2)) / 3.0


@settings(max_examples=8)
@given(geometries())
def test_the_six_solution_cell_is_the_inside_of_c(m):
    """Far above beta_3 (and in a section of large nu) S1 is the whole of C, inside S2: the one
    cell with six solutions is the inside of C, of area 16 A_C in the slice (rho_i^2 = c + 4
    delta_i) and A_C in the section, A_C from a dense polygon of C."""
    area_c = _area_inside_c(m)
    psi = np.linspace(-np.pi / 2, np.pi / 2, 4001)
    r_sq = float(np.max(critical_r(m, psi) ** 2))  # S1 is all of C where 4 r_Gamma^2 <= rho1^2
    c = 8.0 * r_sq + 10.0 * (m.bifurcation_values()[2] + 1.0)
    six = [cell for cell in slice_cells(m, c) if cell.count == 6]
    assert len(six) == 1 and six[0].area == pytest.approx(16.0 * area_c, rel=1e-10)
    # in a section rho1^2 = (k - 4 (delta2 + delta3)) / 3 on C
    spread = float(np.max(np.abs(np.sum(m.deltas(psi, critical_r(m, psi)), axis=-1))))
    k = 2.0 * (12.0 * r_sq + 4.0 * spread) + 40.0 * (lowest_nu(m) + 1.0)
    six = [cell for cell in section_cells(m, k) if cell.count == 6]
    assert len(six) == 1 and six[0].area == pytest.approx(area_c, rel=1e-10)


def test_labels_split_by_the_rest_of_c():
    """Across the part of C that is not S1 the count stays and a label changes (module docstring)."""
    m = Manipulator(1.26605, 1.21494, -0.999515)
    plain = slice_cells(m, 2.4687717846997086, by_labels=False)
    split = slice_cells(m, 2.4687717846997086)
    assert len(split) > len(plain)
    assert any(s == "C" for c in split for _, s in c.neighbours)
    assert not any(s == "C" for c in plain for _, s in c.neighbours)
    assert check_cell_structure(split) == []
    assert sum(c.area for c in split) == pytest.approx(
        _window_area(split, _slice_joint(2.4687717846997086)), rel=1e-9
    )


_OTHER = [
    Manipulator(1, -0.7, 0.9),
    Manipulator(1, 1.6, 0.8),
    Manipulator(1.3, 0.4, -0.6),
    Manipulator(2, 1, 1),
]


@pytest.mark.parametrize(
    "m, where",
    [(m, w) for m in _OTHER for w in ("below", "between", "above")],
)
def test_other_geometries(m, where):
    """Geometries not tuned to: slices below beta_1 (beta_2 if beta_1 = 0), between, above beta_3."""
    beta = m.bifurcation_values()
    c = {"below": 0.5 * beta[0] + 1e-2, "between": 0.5 * (beta[1] + beta[2]), "above": 1.5 * beta[2] + 0.1}[
        where
    ]
    _check_cells(m, slice_cells(m, c), _slice_joint(c), raster=60)


@pytest.mark.parametrize("m", _OTHER)
def test_other_sections(m):
    _check_cells(m, section_cells(m, 6.0), _section_joint(6.0), raster=60)


def test_slice_at_a_bifurcation_value(example):
    """c = beta_3 = 2 exactly: the cusp at pi/4 lies on S2 (Section IV)."""
    cells = slice_cells(example, 2.0)
    assert check_cell_structure(cells) == []
    assert sum(c.area for c in cells) == pytest.approx(_window_area(cells, _slice_joint(2.0)), rel=1e-9)


@pytest.mark.parametrize("below", [None, 1e-15, 1e-13, 1e-12])
def test_the_example_just_below_beta_3(example, below):
    """beta_3 as computed (2 - 4e-16, once refused) and levels up to 1e-12 below 2: the cusp
    is within 2 - c of the corner rho2^2 = rho3^2 = 0, inside a loop of S2 of that size,
    below rounding (_cell_curves.TINY_LOOP). The cells are those of c = 2, the corner cell
    (no solution, between S2 and both lines, area 3.07) apart from its neighbour of two
    solutions across S2; every check of the harness, the raster of counts included."""
    level = float(example.bifurcation_values()[2]) if below is None else 2.0 - below
    at_beta = slice_cells(example, 2.0)
    for by in (True, False):
        _check_level(example, slice_cells, level, _slice_joint, by)
        cells = slice_cells(example, level, by_labels=by)
        got, want = (sorted((c.count, c.area) for c in cs) for cs in (cells, at_beta))
        assert [k for k, _ in got] == [k for k, _ in want]
        assert [a for _, a in got] == pytest.approx([a for _, a in want], rel=1e-9)  # the window moves with c
    corner = [c for c in cells if c.count == 0 and c.bounded]
    assert len(corner) == 1 and corner[0].area == pytest.approx(3.0678508759, rel=1e-9)
    assert {s for _, s in corner[0].neighbours} == {"S2", "boundary"}


# slices c = beta_3 (1 + rel) of the family d = 0, h = +-b (the example's: beta_3 = 2 b^2, its cusp
# at pi/4 an extremum of r_Gamma, at the corner rho2^2 = rho3^2 = 0): the example's once refused
# (2e-12 to 5e-9 below 2: both arc ends next to the cusp put at it stayed two points of S2), the
# transition to the resolved cells above 5e-9, levels just above, and scaled and mirrored ones
_EXAMPLE = (1.0, 0.0, 1.0)
_NEAR_BETA_3 = [(_EXAMPLE, rel / 2.0) for rel in (-2e-12, -5e-12, -1.5e-11, -5e-11, -2e-10, -1e-9, -3e-9)]
_NEAR_BETA_3 += [(_EXAMPLE, rel / 2.0) for rel in (-4.5e-9, -7e-9, 1e-11, 1e-9, 5e-9)]
# without the labels' cuts refused once: the sample of the loop of S2 at the corner (5e-12 wide)
# fell within rounding of its tip (face_point took the curves' own distances for 4 candidates only)
_NEAR_BETA_3 += [(_EXAMPLE, rel / 2.0) for rel in (-5.36e-8, -5.42e-8, -5.48e-8)]
_NEAR_BETA_3 += [
    ((0.3, 0.0, 0.3), -1e-12),
    ((0.3, 0.0, 0.3), -1e-10),
    ((1.0, 0.0, -1.0), -1e-10),
    ((2.0, 0.0, 2.0), -1e-9),
]


@pytest.mark.parametrize("geometry, rel", _NEAR_BETA_3)
def test_slices_next_to_beta_3_with_the_cusp_at_the_corner(geometry, rel):
    """Slices c = beta_3 (1 + rel), the cusp at pi/4 within |c - beta_3| of the corner
    rho2^2 = rho3^2 = 0: every check of the harness (the structure, the count and labels at the
    samples by the direct kinematics, the areas, a raster of solution_count restricted to the
    quadrant, each of its regions in one cell). Below beta_3 the cells shrinking to the corner
    (counts 2, 4, 4, about mu = beta_3 - c long and mu^1.5 wide) are either resolved or, where
    both arc ends are within AT_CUSP of the cusp, below resolution and the cells are those of
    beta_3: in both cases every other cell has the count and the area of a cell at beta_3, and
    the cells that are not (the small ones) have less than RESOLUTION of the total area."""
    m = Manipulator(*geometry)
    beta = 2.0 * m.b**2  # beta_3 of the family, exactly
    level = beta * (1.0 + rel)
    at_beta = slice_cells(m, beta)
    for by in (True, False):
        _check_level(m, slice_cells, level, _slice_joint, by)
    cells = slice_cells(m, level)
    total = sum(c.area for c in cells)
    big = sorted((c.count, c.area) for c in cells if c.area > 1e-12 * total)
    want = sorted((c.count, c.area) for c in at_beta)
    assert [k for k, _ in big] == [k for k, _ in want]
    # the window and the curves move with c: the areas by O(|c - beta_3|)
    assert [a for _, a in big] == pytest.approx([a for _, a in want], rel=max(1e-8, 4.0 * abs(rel)))
    small = [c for c in cells if c.area <= 1e-12 * total]
    assert sum(c.area for c in small) < 1e-18 * total
    assert sorted(c.count for c in small) in ([], [2, 4, 4])


def test_a_broken_face_is_never_merged(example, monkeypatch):
    """With the tiny loop kept (TINY_LOOP 0, and AT_CUSP 0: no loop dropped around a cusp that
    touches S2), 1e-13 below beta_3 the faces are traced wrongly (one of negative area); once
    such a face was merged as if it were a sliver, and the cell of six solutions vanished into
    its neighbour. Now the level is refused rather than that."""
    monkeypatch.setattr(_cell_curves, "TINY_LOOP", 0.0)
    monkeypatch.setattr(_cell_curves, "AT_CUSP", 0.0)
    with pytest.raises(ValueError, match="too close to the bifurcation value"):
        slice_cells(example, 2.0 - 1e-13)


def test_the_example_section_nu_4(example):
    """nu = 4 of the example (once refused): r = 0 is a root of S2's quadratic at every angle,
    half of S2 is the edge rho1^2 = 0 of the triangle, traced back and forth, and is part of the
    boundary; the rest is a loop touching the edge at its middle (1/2, 1/2), where C touches it
    from outside, and S1 ends at the corners (1, 0) and (0, 1). Every check of the harness (the
    raster of counts restricted to the triangle included); the cells tile the triangle (inside
    the window: area 3 k^2 / 32), and the mirror delta2 <-> delta3 of the example (d = 0, h = b)
    maps them onto one another, labels 2 and 3 exchanged."""
    for by in (True, False):
        _check_level(example, section_cells, 4.0, _section_joint, by, raster=160)
        cells = section_cells(example, 4.0, by_labels=by)
        assert sum(c.area for c in cells) == pytest.approx(3 * 16 / 32, rel=1e-12)
        assert sorted(c.count for c in cells) == [0, 0, 0, 2, 4, 4, 6]
        swap = {1: 1, 2: 3, 3: 2}
        for c in cells:
            mirror = [
                o
                for o in cells
                if o.count == c.count
                and o.labels == tuple(sorted(swap.get(v, v) for v in c.labels))
                and o.area == pytest.approx(c.area, rel=1e-9)
                and _in_cell(c.position[None, ::-1], o)[0]
            ]
            assert len(mirror) == 1


def _near_family_from(m):
    """NEAR_FAMILY_RATIO (1.5) times the variation of 4 (a2^2 + a3^2) over the angle, relative to its
    mean (181 angles, as edge_level samples it), at least EDGE_CHART: where cells resolves from."""
    a2, a3 = m.axis_offsets(np.linspace(-np.pi / 2, np.pi / 2, 181))
    four = 4.0 * (a2 * a2 + a3 * a3)
    return max(_cell_curves.EDGE_CHART, _cell_curves.NEAR_FAMILY_RATIO * float(np.ptp(four) / np.mean(four)))


@pytest.mark.parametrize(
    "geometry, rel",
    [((1.0, d, 1.0), f) for d in (1e-7, 1e-6) for f in (0.8, -0.8)]
    + [((1.0, 5e-5, 1.0), f) for f in (0.4, -0.4)],
)
def test_the_sections_next_to_nu_4_of_geometries_next_to_the_example_are_refused(geometry, rel):
    """Next to d = 0, h = b, S2 nearly runs along the edge next to nu = 4: once 7 cells came back,
    the cell under S2 joined to the two cells of no solution at the corners (the example at
    these levels has nine, tests above). Within NEAR_FAMILY_RATIO (1.5) times the variation v of
    4 (a2^2 + a3^2) (at least EDGE_CHART) of its mean they are refused, naming a level that works
    (checked by _check_or_refused), where v is over NEAR_FAMILY_CLOSE (2.5e-8): here 2e-7, 2e-6 and
    1e-4, at 0.8 and 0.4 of that bound (1.2 v and 0.6 v; at 0.6 v, with the joins of the family,
    11, 12 or 15 cells for 9 or 13: bench_cells.near_family_ratios)."""
    m = Manipulator(*geometry)
    assert _cell_curves.edge_level(m, _cell_curves.NEAR_FAMILY_CLOSE) is None
    rel *= _near_family_from(m)
    k = _cell_curves.edge_level(m, _cell_curves.NEAR_FAMILY_WIDE) * (1.0 + rel)
    for by in (True, False):
        with pytest.raises(ValueError, match="too close to the degenerate section"):
            section_cells(m, k, by_labels=by)
    _check_or_refused(m, section_cells, k, _section_joint, "nu")


# next to the family, 4 (a2^2 + a3^2) varying by v = 2e-7 to 6e-4 of its mean (d, or h, varied; scaled;
# mirrored), at levels from 1.6 v on (1.25e-4 for d = 2e-5: main's ordinary tolerances there returned
# 12 cells for 13 with the labels' cuts; 1.6 v: the joins scaled to |eps| - v / 2, _edge_distance)
_NEAR_THE_FAMILY = [
    ((1.0, 1.9e-6, 1.0), 6.1e-6),
    ((1.0, 2e-5, 1.0), 6.4e-5),
    ((1.0, 5e-5, 1.0), 1.6e-4),
    ((1.0, -5e-6, 1.0), -1.6e-5),
    ((1.0, -5e-6, 1.0), 1.6e-5),
    ((1.0, 0.0, 1.00001), -3.2e-5),
    ((1.0, 3e-4, 1.0), 9.6e-4),
    ((1.0, 1.9e-6, 1.0), 2e-5),
    ((1.0, 1.9e-6, 1.0), 2.2e-5),
    ((1.0, 1.9e-6, 1.0), -1.2e-5),
    ((1.0, 1e-6, 1.0), 1e-5),
    ((1.0, 1e-7, 1.0), 1e-6),
    ((1.0, 2e-5, 1.0), 1.25e-4),
    ((1.0, 2e-5, 1.0), -1.3e-4),
    ((1.0, 5e-5, 1.0), 3.5e-4),
    ((1.0, 1.5e-4, 1.0), -9.9e-4),
    ((1.0, 0.0, 1.000005), 4e-5),
    ((2.0, 4e-6, 2.0), 1.2e-5),
    ((0.3, -3e-7, -0.3), -1.2e-5),
]


def _check_as_the_family(m, edge, rel):
    """The section edge (1 + rel) of a geometry next to the family, with and without the labels'
    cuts: every check of the harness, 13 or 9 cells, the family's cells at the same level (counts,
    labels), the geometry's own shape at 1e-3 on the same side (counts, labels, how many
    neighbours, whether on the boundary) and the layer's regions each one cell's."""
    k = edge * (1.0 + rel)
    family = Manipulator(m.b, 0.0, np.copysign(m.b, m.h))

    def shape(cs):
        return sorted(
            (c.count, c.labels, sum(j is not None for j, _ in c.neighbours), c.neighbours[-1][0] is None)
            for c in cs
        )

    for by in (True, False):
        _check_level(m, section_cells, k, _section_joint, by)
        cells = section_cells(m, k, by_labels=by)
        assert len(cells) == (13 if by and rel > 0 else 9)
        assert _cells_of(cells) == _cells_of(section_cells(family, 4.0 * m.b**2 * (1.0 + rel), by_labels=by))
        assert shape(cells) == shape(section_cells(m, edge * (1.0 + np.sign(rel) * 1e-3), by_labels=by))
        assert _layer_regions_hold_cells(m, k, rel, cells, by) == []


@pytest.mark.parametrize("geometry, rel", _NEAR_THE_FAMILY)
def test_the_sections_next_to_nu_4_near_the_family_resolved_from_1_5_times_the_variation(geometry, rel):
    """Issue 22: the geometries next to the family (4 (a2^2 + a3^2) varying by v, up to
    NEAR_FAMILY_WIDE, of its mean) are resolved from NEAR_FAMILY_RATIO (1.5) times v of their nu0 on
    (refused before within 2e-5, or 1e-4, computed wrong beyond 1e-4 at 1.25e-4 for d = 2e-5, and
    ordinary beyond 1e-3 for v over 1e-4):
    every check of the harness, the regions of the layer along the edge each one cell's, with and
    without the labels' cuts (d = 1.9e-6 at 2e-5 once taken for wrong cells there: the sample of a
    cell within a pixel of its region's boundary, _sample_region), the family's cells at the same
    level (counts, labels) and the geometry's own at 1e-3 on the same side (shape)."""
    m = Manipulator(*geometry)
    edge = _cell_curves.edge_level(m, _cell_curves.NEAR_FAMILY_WIDE)
    assert edge is not None and _cell_curves.edge_level(m, _cell_curves.NEAR_FAMILY_CLOSE) is None
    assert _near_family_from(m) < abs(rel) < _cell_curves.EDGE_WINDOW
    _check_as_the_family(m, edge, rel)


@pytest.mark.parametrize(
    "geometry, rel",
    [(g, rel) for g in [(1.0, 1e-12, 1.0), (1.0, 1e-6, 1.0)] for rel in (5e-5, -5e-5, 3e-5, -3e-5)]
    + [((1.0, d, 1.0), rel) for d in (1e-6, 1.05e-6) for rel in (2e-5, 2.2e-5, -2e-5)],
)
def test_the_sections_next_to_nu_4_of_geometries_next_to_the_example_resolved(geometry, rel):
    """Issue 22: from 2e-5 of their nu0 on, the geometries next to the family (their
    4 (a2^2 + a3^2) within 2.2e-6 of its mean: NEAR_FAMILY_RATIO times that under 2e-5) are resolved as the example:
    every check of the harness, the regions of the layer along the edge each one cell's
    (_layer_regions_hold_cells: the cell under the middle pass of S2 and the one between the
    passes are there, not joined to the corners' cells), and the cells of the example at the
    same level (counts, labels; the small cells' areas within the change of the geometry)."""
    m = Manipulator(*geometry)
    k = _cell_curves.edge_level(m, 1e-4) * (1.0 + rel)
    for by in (True, False):
        _check_level(m, section_cells, k, _section_joint, by)
        cells = section_cells(m, k, by_labels=by)
        twin = section_cells(Manipulator(1.0, 0.0, 1.0), 4.0 * (1.0 + rel), by_labels=by)
        assert _cells_of(cells) == _cells_of(twin)
        if not by:
            assert _layer_regions_hold_cells(m, k, rel, cells) == []


@pytest.mark.parametrize(
    "geometry, rel", [((1.0, 1.9e-6, 1.0), 2e-5), ((1.0, 2e-5, 1.0), 6.4e-5), ((1.0, -5e-6, 1.0), -1.6e-5)]
)
def test_the_layer_raster_near_the_family_is_exact(geometry, rel):
    """The counts of the layer raster (solution_count, as _layer_regions_hold_cells takes them) are
    the exact ones (exact_solutions: the cubic (9) in rationals, its roots in 60 digits) on a
    coarser raster of the same layer (61 columns, 40 rows), next to the family at 1.6 to 5 times
    the variation; and every cell's count is the exact count at its sample."""
    m = Manipulator(*geometry)
    k = _cell_curves.edge_level(m, _cell_curves.NEAR_FAMILY_WIDE) * (1.0 + rel)
    half = min(20.0 * np.sqrt(abs(rel)), 0.4)
    s = np.concatenate([np.linspace(1e-3, 1 - 1e-3, 30), 0.5 + half * np.linspace(-1, 1, 31)])
    S, Y = np.meshgrid(s, m.b**2 * rel * rel * np.geomspace(1e-2, 3.0 / abs(rel), 40))
    joint = np.stack([Y, (1 - S) * (k - Y), S * (k - Y)], -1).reshape(-1, 3)
    fast = np.asarray(solution_count(m, joint))
    assert [exact_solutions(m, p)["count"] for p in joint] == fast.tolist()
    for by in (True, False):
        for cell in section_cells(m, k, by_labels=by):
            assert exact_solutions(m, cell.sample)["count"] == cell.count


def test_the_layer_check_finds_the_ordinary_cells_near_the_family_wrong(monkeypatch):
    """d = 2e-5, h = b (variation 4e-5) at 1.25e-4 of its nu0 with the labels' cuts, computed as any
    section (as main did beyond 1e-4 of nu0 for a variation over 2.2e-6): 12 cells for the family's
    13, passing the structure's checks; the layer check finds a region of no solution holding no
    cell. Now resolved from NEAR_FAMILY_RATIO times the variation with the family's joins (13 cells:
    test_the_sections_next_to_nu_4_near_the_family_resolved_from_1_5_times_the_variation)."""
    from symmetric3rpr import cells as module

    m = Manipulator(1.0, 2e-5, 1.0)
    rel = 1.25e-4
    k = _cell_curves.edge_level(m, _cell_curves.NEAR_FAMILY_WIDE) * (1.0 + rel)
    monkeypatch.setattr(module, "_edge_window", lambda m, k: None)
    cells = section_cells(m, k, by_labels=True)
    assert len(cells) == 12 and check_cell_structure(cells) == []
    assert any("holds the samples of []" in p for p in _layer_regions_hold_cells(m, k, rel, cells, True))


# next to the family, 4 (a2^2 + a3^2) varying by at most NEAR_FAMILY_CLOSE (2.5e-8) of its mean: 2e-24,
# 2e-18, 2e-8 (the bound), 2e-8 (h varied), 2e-8 (scaled), 2e-8 (mirrored)
_CLOSE_TO_THE_FAMILY = [
    (1.0, 1e-12, 1.0),
    (1.0, 1e-9, 1.0),
    (1.0, 1e-8, 1.0),
    (1.0, 0.0, 1.0 + 1e-8),
    (2.0, 2e-8, 2.0),
    (0.3, -3e-9, -0.3),
]


@pytest.mark.parametrize(
    "geometry, rel",
    [(g, rel) for g in _CLOSE_TO_THE_FAMILY[:3] for rel in (1e-5, -3e-6, 1e-6, -1e-6, 5e-7, -5e-7)]
    + [(g, rel) for g in _CLOSE_TO_THE_FAMILY[3:] for rel in (-1e-5, 2e-6, 5e-7, -5e-7)],
)
def test_the_sections_next_to_nu_4_close_to_the_family_resolved(geometry, rel):
    """Issue 22: the geometries whose 4 (a2^2 + a3^2) varies by at most NEAR_FAMILY_CLOSE (2.5e-8)
    of its mean are resolved as the family from EDGE_CHART (5e-7; EDGE_RESOLVED before the chart) of their nu0 on (refused
    below 2e-5 before): every check of the harness (the raster included),
    the regions of the layer along the edge each one cell's (_layer_regions_hold_cells, with and
    without the labels' cuts), the cells of the family (d = 0, h = +-b, same b) at the same level
    (counts, labels) and the geometry's own at 1e-3 on the same side (counts, labels, how many
    neighbours and whether on the boundary: the ordinary tolerances resolve those)."""
    m = Manipulator(*geometry)
    edge = _cell_curves.edge_level(m, _cell_curves.NEAR_FAMILY_CLOSE)
    assert edge is not None and _cell_curves.edge_level(m) is None
    _check_as_the_family(m, edge, rel)


@pytest.mark.parametrize("rel, by", [(1e-6, False), (-1e-6, False), (5e-7, False), (1e-6, True)])
def test_the_layer_check_finds_wrong_joins_close_to_the_family(rel, by):
    """The wrong joins of test_the_layer_check_finds_wrong_joins_next_to_nu_4 on d = 1e-9, h = b
    (close to the family, resolved with the right ones): they return cells passing the structure's
    checks, and the layer check finds them (or, one case with the labels' cuts, their arrangement
    is refused)."""
    from symmetric3rpr import cells as module

    m = Manipulator(1.0, 1e-9, 1.0)
    eps = abs(rel)
    k = _cell_curves.edge_level(m, _cell_curves.NEAR_FAMILY_CLOSE) * (1.0 + rel)
    q = eps**1.5 / (8.0 if by else 32.0)
    join = (q * k, q, 1e-2 * eps * eps if by else 1e-2 * q)
    try:
        cells = module._section_cells_at(m, k, by, join=join)
    except module._Unresolved:
        # with the labels' cuts, since S2's loop has its exact ends (session 13; before, spurs of
        # no width from ends located at w = -1e-12 of its size), the arrangement of these joins
        # has a face on both sides of the boundary: refused, not wrong
        assert by
        return
    cells = module._resolved_or_none(lambda x: module._section_cells_at(m, x, by, join=join), k, by)
    assert cells is not None
    assert (check_cell_structure(cells) if by else _count_structure(cells)) == []
    assert _layer_regions_hold_cells(m, k, rel, cells, by) != []


# the family d = 0, h = +-b (the example, scaled, mirrored), whose section nu0 = 4 b^2 has half of
# S2 on the edge rho1^2 = 0
_EDGE_FAMILY = [(1.0, 0.0, 1.0), (2.0, 0.0, 2.0), (0.3, 0.0, -0.3)]
_TAKEN = [(_EDGE_FAMILY[0], rel) for rel in (1e-14, -1e-14, 1e-13, -1e-13, 4e-13, -4e-13)]
_TAKEN += [(g, rel) for g in _EDGE_FAMILY[1:] for rel in (4e-13, -4e-13)]


def _cells_of(cells):
    return sorted((c.count, c.labels) for c in cells)


@pytest.mark.parametrize("geometry, rel", _TAKEN)
def test_the_sections_next_to_nu_4_taken_as_nu_4(geometry, rel):
    """Within NEAR_EDGE (4e-13, relative) of nu0 = 4 b^2 no refusal: the near-edge half of S2 is
    taken as the edge (cells module docstring) and the cells pass every check of the harness at
    the level itself (the structure, the count and labels at each sample by the direct
    kinematics, the areas adding up to the level's triangle, the raster of solution_count
    restricted to it); they are those of nu0, with the same counts, labels and areas (to the
    change of the triangle, 2 |rel| of it). What is dropped is below RESOLUTION: the law of
    test_the_sections_next_to_nu_4_resolved."""
    m = Manipulator(*geometry)
    k0 = 4.0 * m.b**2
    for by in (True, False):
        _check_level(m, section_cells, k0 * (1.0 + rel), _section_joint, by, raster=100)
        cells, at = section_cells(m, k0 * (1.0 + rel), by_labels=by), section_cells(m, k0, by_labels=by)
        assert _cells_of(cells) == _cells_of(at)
        total = sum(c.area for c in at)
        assert sorted(c.area for c in cells) == pytest.approx(sorted(c.area for c in at), abs=1e-11 * total)


_WINDOW_RELS = [1e-3, -1e-3, 3e-4, -3e-4, 1e-4, -1e-4, 5e-5, -5e-5, 2e-5, -2e-5]
# issue 22 part 2, refused before (EDGE_RESOLVED was 2e-5): down to 5e-7
_WINDOW_RELS += [1e-5, -1e-5, 3e-6, -3e-6, 1e-6, -1e-6, 5e-7, -5e-7]
# refused before the chart (EDGE_RESOLVED was 5e-7): down to EDGE_RESOLVED (1e-7), in the chart
_WINDOW_RELS += [3e-7, -2e-7, 1e-7, -1e-7]


@pytest.mark.parametrize(
    "geometry, rel",
    [(_EDGE_FAMILY[0], rel) for rel in _WINDOW_RELS]
    + [
        (g, rel)
        for g in _EDGE_FAMILY[1:]
        for rel in (3e-4, -1e-4, 5e-5, 2e-5, -2e-5, 3e-6, -1e-6, 5e-7, -5e-7, 1e-7, -1e-7)
    ]
    + [
        (g, rel)
        for g in [(1e-3, 0.0, 1e-3), (1e3, 0.0, -1e3)]
        for rel in (1e-4, 2e-5, -2e-5, 1e-6, 5e-7, -5e-7, 1e-7, -1e-7)
    ],
)
def test_the_sections_next_to_nu_4_resolved(geometry, rel):
    """From EDGE_RESOLVED (1e-7, relative; 5e-7, and 2e-5, before) of nu0 = 4 b^2 on the cells are
    resolved in double precision (below EDGE_WINDOW, 1e-3, with the meets joined to the level's own
    scale, the touching points of S2 on the lines and its self-crossings found precisely; below
    EDGE_CHART, 5e-7, in the chart (rho3^2, rho1^2) of _cell_curves.edge_chart): every
    check of the harness (the raster included), the same cells as at 1e-3 on the same side
    (counts, labels, how many neighbours and whether on the boundary), and the cells that nu0
    does not have (between the near-edge half of S2 and the edge, the smallest) of total area
    under 3 |rel|^1.5 b^4: the law by which NEAR_EDGE drops them (3 NEAR_EDGE^1.5 is under
    RESOLUTION of the triangle, 1.5 b^4). The regions of a raster of the layer along the edge, in
    rho1^2 itself, each hold one cell's sample, of their count (with the labels' cuts, and of the
    labels of the direct kinematics there) and area (_layer_regions_hold_cells: where the cells
    came back wrong before, the one under the middle pass was joined to the corners' cells and
    its region held none). Without the labels' cuts, the one under the
    middle pass has 0.43 rel^2 b^4 (0.40 to 0.46), the one between the passes 2.5 |rel|^1.5 b^4
    above nu0, 2.8 below (2.4 to 2.9; the module docstring's figures); and for d = 0 the mirror
    delta2 <-> delta3 maps the cells onto one another (counts, labels 2 and 3 exchanged, areas)."""
    m = Manipulator(*geometry)
    k0 = 4.0 * m.b**2
    assert 3.0 * _cell_curves.NEAR_EDGE**1.5 < RESOLUTION * 1.5
    for by in (True, False):
        _check_level(m, section_cells, k0 * (1.0 + rel), _section_joint, by)
        cells = section_cells(m, k0 * (1.0 + rel), by_labels=by)
        far = section_cells(m, k0 * (1.0 + np.sign(rel) * 1e-3), by_labels=by)

        def shape(cs):
            return sorted(
                (c.count, c.labels, sum(j is not None for j, _ in c.neighbours), c.neighbours[-1][0] is None)
                for c in cs
            )

        assert shape(cells) == shape(far)
        at = _cells_of(section_cells(m, k0, by_labels=by))
        extra = sorted(cells, key=lambda c: c.area)[: len(cells) - len(at)]
        assert _cells_of(sorted(cells, key=lambda c: c.area)[len(extra) :]) == at
        assert sum(c.area for c in extra) < 3.0 * abs(rel) ** 1.5 * m.b**4
        assert any(
            _mirrored(cells, dict(zip((1, 2, 3), p, strict=True))) for p in itertools.permutations((1, 2, 3))
        )
        assert _layer_regions_hold_cells(m, k0 * (1.0 + rel), rel, cells, by) == []
        if not by:
            under = [c for c in extra if c.count == 0]
            between = [c for c in extra if c.count == 2]
            assert len(under) == len(between) == 1
            assert 0.40 < under[0].area / (rel * rel * m.b**4) < 0.46
            assert 2.4 < between[0].area / (abs(rel) ** 1.5 * m.b**4) < 2.9


def _mirrored(cells, swap):
    """Whether the mirror delta2 <-> delta3 (the arc labels permuted by ``swap``) maps the cells
    onto cells: the same count, the labels permuted, the same area (to 1e-6)."""
    for c in cells:
        labels = tuple(sorted(swap.get(v, v) for v in c.labels))
        if not any(
            o.count == c.count and o.labels == labels and o.area == pytest.approx(c.area, rel=1e-6)
            for o in cells
        ):
            return False
    return True


def _layer_keys(m, joint):
    """At joint points (n, 3), the count of solution_count, and with the labels' cuts (``m`` given
    with ``labels=True``) also the set of labels of the direct kinematics' poses there (as bits):
    16 * count + sum of 2^label; a pose singular to rounding (a pixel on S1 or S2) counts as label 7."""
    counts = np.asarray(solution_count(m, joint)).astype(int)
    poses = m.direct_kinematics(joint)
    real = np.isfinite(poses[..., 0])
    labels = np.zeros(real.shape, dtype=int)
    # a pose on Sigma_1 or Sigma_2 to rounding (det J = 0: a pixel on S1 or S2) has no label: 7
    psi, r, g = (np.where(real, poses[..., i], 1.0) for i in range(3))
    singular = real & ((g == 0.0) | (critical_r(m, psi) == r))
    labels[singular] = 7
    ok = real & ~singular
    labels[ok] = np.atleast_1d(assembly_mode_label(m, *poses[ok].T))
    bits = np.bitwise_or.reduce(np.where(real, 1 << labels, 0), axis=-1)
    return 16 * counts + np.where(counts > 0, bits, 0)


def _layer_regions_hold_cells(m, k, rel, cells, by_labels=False):
    """The raster of the layer along the edge rho1^2 = 0 against the cells; the problems found.

    Its points are the joint points (y, (1 - s)(k - y), s (k - y)): s along the edge from the
    corner rho3^2 = 0 to the corner rho2^2 = 0 (500 columns, and 301 within 20 sqrt|rel| of its
    middle, where the hump of S2 and the crossings of C are), y = rho1^2 itself from 1e-2 rel^2 to
    3 |rel| times b^2 (160 rows, geometric: the pass of S2 at rel^2 b^2 / 2 and the hump at
    4 |rel| b^2 / 3 both resolved), every rho_i^2 kept exactly as it is computed (no coordinate
    of the section near b^2 that would lose them), counted by solution_count. Its regions of one
    count (4-neighbours) that do not reach the top row lie in the layer; each must hold the
    sample of exactly one cell (or, a sample outside the raster, e.g. at a corner, be the one
    cell of its count and area not matched otherwise), of its count and of its area within 15 %
    (the rows 8 % apart); and a cell whose sample is in such a region is matched to it. A cell
    that holds two regions of the layer (the wrong cells of before) leaves one without a cell.
    With ``by_labels`` (cells cut by the rest of C too) a pixel's value is its count and the set
    of labels of the direct kinematics' solutions there (_layer_keys), a region is one of equal
    values, and a cell of it has its count and labels.
    """
    half = min(20.0 * np.sqrt(abs(rel)), 0.4)
    s = np.unique(np.concatenate([np.linspace(1e-3, 1 - 1e-3, 500), 0.5 + half * np.linspace(-1, 1, 301)]))
    y = m.b**2 * rel * rel * np.geomspace(1e-2, 3.0 / abs(rel), 160)
    S, Y = np.meshgrid(s, y)
    joint = np.stack([Y, (1 - S) * (k - Y), S * (k - Y)], -1)
    if by_labels:
        counts = _layer_keys(m, joint.reshape(-1, 3)).reshape(S.shape)
    else:
        counts = np.asarray(solution_count(m, joint.reshape(-1, 3))).reshape(S.shape)

    def key(c):  # a cell's value in the raster
        return 16 * c.count + sum(1 << v for v in c.labels) if by_labels else c.count

    def bounds(x):
        mid = 0.5 * (x[1:] + x[:-1])
        return np.concatenate([[2 * x[0] - mid[0]], mid, [2 * x[-1] - mid[-1]]])

    # the area of a pixel in the section's (delta2, delta3): its Jacobian is 3 (k - y) / 16
    area = 3.0 * (k - Y) / 16.0 * np.diff(bounds(y))[:, None] * np.diff(bounds(s))[None, :]
    label = _components_of(counts, [counts[:, 1:] == counts[:, :-1], counts[1:] == counts[:-1]])
    top = set(np.unique(label[-1]).tolist())
    regions = [r for r in range(label.max() + 1) if r not in top]
    samples = np.array([c.sample for c in cells])
    ss, ys = samples[:, 2] / (samples[:, 1] + samples[:, 2]), samples[:, 0]
    where = (ys >= y[0]) & (ys <= y[-1]) & (ss >= s[0]) & (ss <= s[-1])
    rows = np.clip(np.searchsorted(bounds(y), ys) - 1, 0, len(y) - 1)
    cols = np.clip(np.searchsorted(bounds(s), ss) - 1, 0, len(s) - 1)
    own = _layer_keys(m, samples) if by_labels else np.asarray(solution_count(m, samples)).astype(int)
    problems = [
        f"cell {i}: value {key(c)}, {own[i]} at its sample" for i, c in enumerate(cells) if own[i] != key(c)
    ]
    in_raster = {i: _sample_region(counts, label, rows[i], cols[i], own[i]) for i in np.flatnonzero(where)}
    units = _layer_units(cells, by_labels)
    region_of = {}
    for u, unit in enumerate(units):
        held = {in_raster[i] for i in unit if i in in_raster}
        if len(held) > 1:
            problems.append(f"cells {unit} (one region of the joint space) in the raster's regions {held}")
        elif held:
            region_of[u] = held.pop()
    value = [key(cells[unit[0]]) for unit in units]
    size = [sum(cells[i].area for i in unit) for unit in units]
    free = [u for u in range(len(units)) if region_of.get(u) not in regions]
    matched = set()
    for r in regions:
        pix = label == r
        held = [u for u, q in region_of.items() if q == r]
        count, a = int(counts[pix][0]), float(area[pix].sum())
        if not held and pix.sum() < 20:  # a few pixels at the top rows, 8 % apart
            continue
        if not held:
            held = [u for u in free if value[u] == count and 0.85 < size[u] / a < 1.15][:1]
            free = [u for u in free if u not in held]
        if len(held) != 1:
            problems.append(
                f"region {r} (value {count}, area {a:.3e}) holds the samples of {[units[u] for u in held]}"
            )
            continue
        matched.add(held[0])
        if value[held[0]] != count or not 0.85 < size[held[0]] / a < 1.15:
            problems.append(
                f"region {r} (value {count}, area {a:.3e}): cells {units[held[0]]} {size[held[0]]:.3e}"
            )
    problems += [
        f"cells {units[u]} not matched" for u, q in region_of.items() if q in regions and u not in matched
    ]
    return problems


def _sample_region(counts, label, row, col, value):
    """The region of the layer raster holding a cell's sample: its pixel's, or where that pixel's
    value is not the one at the sample (the sample within a pixel of the region's boundary: a
    sliver of the cut by C a few pixels wide), that of the nearest pixel of that value among the
    neighbours (two rows, three columns either way); the pixel's region if none has it."""
    rows = slice(max(row - 2, 0), row + 3)
    cols = slice(max(col - 3, 0), col + 4)
    if counts[row, col] == value or not (counts[rows, cols] == value).any():
        return int(label[row, col])
    r, c = np.nonzero(counts[rows, cols] == value)
    nearest = np.argmin((r + rows.start - row) ** 2 + (c + cols.start - col) ** 2)
    return int(label[r[nearest] + rows.start, c[nearest] + cols.start])


def _layer_units(cells, by_labels):
    """The cells as regions of the layer raster: each cell, or with ``by_labels`` the cells of no
    solution joined across the rest of C (no label changes there: the raster does not see it)."""
    if not by_labels:
        return [[i] for i in range(len(cells))]
    root = list(range(len(cells)))

    def find(i):
        for _ in range(len(cells)):  # bounded: a path of at most len(cells) links
            if root[i] == i:
                break
            i = root[i]
        return i

    for i, c in enumerate(cells):
        for j, surface in c.neighbours:
            if surface == "C" and c.count == 0 and cells[j].count == 0:
                root[find(i)] = find(j)
    groups = {}
    for i in range(len(cells)):
        groups.setdefault(find(i), []).append(i)
    return list(groups.values())


@pytest.mark.parametrize("rel", [5e-5, 2e-5, -2e-5])
def test_the_layer_check_finds_the_wrong_cells_of_before(example, rel, monkeypatch):
    """The cells of the ordinary way (the meets joined within 1e-7 of the drawing, the levels no
    longer refused), once returned from 5e-5 down: 7 cells, the one under the middle pass of S2
    joined to the corners' cells; they pass the structure and the global raster's checks, not
    _layer_regions_hold_cells (its region holds no cell)."""
    from symmetric3rpr import cells as module

    monkeypatch.setattr(
        module, "_next_to_the_edge_level", lambda m, k, edge, fine, by: module._section_or_none(m, k, by)
    )
    k = 4.0 * (1.0 + rel)
    cells = section_cells(example, k, by_labels=False)
    assert len(cells) == 7 and _count_structure(cells) == []
    assert _layer_regions_hold_cells(example, k, rel, cells) != []


@pytest.mark.parametrize(
    "rel, by, wrong",
    [(1e-6, False, "apart"), (-1e-6, False, "apart"), (1e-6, True, "coarse"), (5e-7, False, "apart")],
)
def test_the_layer_check_finds_wrong_joins_next_to_nu_4(example, rel, by, wrong):
    """Two ways of joining the meets next to the edge level that return wrong cells passing the
    structure's checks (and the global raster's): "apart", the touching points of S2 next to the
    corners (eps^2 / 4 of the edge from them) dropped as at an end of the edge (within a hundredth
    of the join, as before): 7 cells for 9, the one under the middle pass joined to the corners';
    "coarse", the meets joined within eps^1.5 / 8 (not / 32): 13 cells of the wrong shape. The
    layer check finds both."""
    from symmetric3rpr import cells as module

    eps, k = abs(rel), 4.0 * (1.0 + rel)
    q = eps**1.5 / (32.0 if wrong == "apart" else 8.0)
    join = (q * k, q, 1e-2 * q if wrong == "apart" else 1e-2 * eps * eps)
    cells = module._resolved_or_none(lambda x: module._section_cells_at(example, x, by, join=join), k, by)
    assert cells is not None
    assert (check_cell_structure(cells) if by else _count_structure(cells)) == []
    assert _layer_regions_hold_cells(example, k, rel, cells, by) != []


@pytest.mark.parametrize("geometry", [_EDGE_FAMILY[0], _EDGE_FAMILY[2]])
@pytest.mark.parametrize("rel", [3e-8, -3e-8, 1e-8, -1e-8, 1e-11])
def test_the_sections_next_to_nu_4_below_edge_resolved_refused(geometry, rel):
    """Between NEAR_EDGE and EDGE_RESOLVED (5e-8) of nu0 the family's sections are refused, naming a
    level that works (_check_or_refused checks it): there the chart returns wrong cells (6 to 8 cells
    for 9 at +-2e-8 and +-1e-8, passing the structure's checks: the test below), most levels of
    3e-8 are refused by the shape's check, and in (delta2, delta3) some came back wrong (8 cells
    for 9 at 1.7e-8) or with the area under the middle pass 16 % off."""
    m = Manipulator(*geometry)
    k = 4.0 * m.b**2 * (1.0 + rel)
    assert _cell_curves.NEAR_EDGE < abs(rel) < _cell_curves.EDGE_RESOLVED
    for by in (True, False):
        with pytest.raises(ValueError, match="too close to the degenerate section"):
            section_cells(m, k, by_labels=by)
    _check_or_refused(m, section_cells, k, _section_joint, "nu")


def _in_the_chart(m, k, by):
    """The cells of the family's section k in the chart (rho3^2, rho1^2), whatever EDGE_RESOLVED says:
    the joins of _next_to_the_edge_level tried in turn, the first resolved (or None)."""
    from symmetric3rpr import cells as module

    eps = abs(k / (4.0 * m.b**2) - 1.0)
    for q in module._edge_joins(eps):
        cells = module._resolved_or_none(
            lambda x, q=q: module._section_cells_at(m, x, by, join=(q * x, q, 1e-2 * eps * eps), chart=True),
            k,
            by,
        )
        if cells is not None:
            return cells
    return None


@pytest.mark.parametrize("geometry", [*_EDGE_FAMILY, (1e-3, 0.0, 1e-3), (1e3, 0.0, -1e3)])
def test_the_chart_keeps_the_area_under_the_middle_pass(geometry):
    """Below EDGE_CHART (5e-7) the family's sections are built in the chart (rho3^2, rho1^2), whose
    rho1^2 keeps its relative precision along the edge: without the labels' cuts the cell under the
    middle pass of S2 (the smallest of no solution, 0.43 rel^2 b^4) has the same area over
    rel^2 b^4 at +-1e-7 and +-2e-7 as at 1e-6 in (delta2, delta3) (to 2 % there: EDGE_CHART), within
    1 % (in (delta2, delta3) it was 0.36 to 0.45 at +-1e-7: EDGE_RESOLVED's figures)."""
    m = Manipulator(*geometry)
    k0 = 4.0 * m.b**2

    def under(rel):
        cells = section_cells(m, k0 * (1.0 + rel), by_labels=False)
        return min(c.area for c in cells if c.count == 0) / (rel * rel * m.b**4)

    ref = under(1e-6)
    for rel in (1e-7, -1e-7, 2e-7, -2e-7):
        assert under(rel) == pytest.approx(ref, rel=1e-2)


@pytest.mark.parametrize(
    "geometry, rel",
    [
        (_EDGE_FAMILY[2], 1e-8),
        ((1e-3, 0.0, 1e-3), 1e-8),
        ((1e3, 0.0, -1e3), 1e-8),
        (_EDGE_FAMILY[0], -1e-8),
        (_EDGE_FAMILY[0], 2e-8),
        (_EDGE_FAMILY[2], -2e-8),
    ],
)
def test_the_layer_check_finds_the_charts_wrong_cells_below_edge_resolved(geometry, rel, monkeypatch):
    """Why EDGE_RESOLVED is 5e-8 and the chart's cells are kept only with the shape of the level at
    EDGE_WINDOW: at +-1e-8 and +-2e-8 the chart (rho3^2, rho1^2), which does not keep rho2^2 at the
    corner rho1^2 = rho2^2 = 0, returns cells without the labels' cuts that lost the one under the
    middle pass of S2 (6 to 8 for 9), passing the structure's checks and the harness's
    (_check_cells: the raster of counts, the samples, the areas); the layer check finds them, and
    section_cells (EDGE_RESOLVED lowered) refuses them by their shape."""
    from symmetric3rpr import cells as module

    m = Manipulator(*geometry)
    k = 4.0 * m.b**2 * (1.0 + rel)
    cells = _in_the_chart(m, k, False)
    if cells is None:  # since S2's loop has its exact ends (session 13) the chart's arrangement
        # fails here (a face on both sides of the boundary): refused, not wrong
        assert (geometry, rel) == (_EDGE_FAMILY[0], -1e-8)
        return
    assert 6 <= len(cells) < 9
    assert _count_structure(cells) == []
    _check_cells(m, cells, _section_joint(k), by_labels=False)
    assert _layer_regions_hold_cells(m, k, rel, cells) != []
    monkeypatch.setattr(module, "EDGE_RESOLVED", 1e-9)
    with pytest.raises(ValueError, match="too close to the degenerate section"):
        section_cells(m, k, by_labels=False)


@pytest.mark.parametrize("geometry", [*_EDGE_FAMILY, (1e-3, 0.0, 1e-3), (1e3, 0.0, -1e3)])
@pytest.mark.parametrize("rel", [7e-8, -7e-8, 5e-8, -5e-8])
def test_the_sections_next_to_nu_4_resolved_or_refused(geometry, rel):
    """From EDGE_RESOLVED (5e-8) to 1e-7 of nu0 the family's sections are resolved in the chart or
    refused (the chart's cells without the shape of the level at EDGE_WINDOW; the message names a
    level that works: _check_or_refused). Those resolved pass every check of
    test_the_sections_next_to_nu_4_resolved: the harness, the shape of the level at 1e-3, the
    mirror, the layer raster along the edge (with and without the labels' cuts) and the law of the
    area under the middle pass (without them)."""
    m = Manipulator(*geometry)
    k = 4.0 * m.b**2 * (1.0 + rel)
    _check_or_refused(m, section_cells, k, _section_joint, "nu")
    for by in (True, False):
        try:
            cells = section_cells(m, k, by_labels=by)
        except ValueError:
            continue
        far = section_cells(m, 4.0 * m.b**2 * (1.0 + np.sign(rel) * 1e-3), by_labels=by)
        assert _cells_of(cells) == _cells_of(far) and len(cells) == len(far)
        assert any(
            _mirrored(cells, dict(zip((1, 2, 3), p, strict=True))) for p in itertools.permutations((1, 2, 3))
        )
        assert _layer_regions_hold_cells(m, k, rel, cells, by) == []
        if not by:
            under = min(c.area for c in cells if c.count == 0)
            assert 0.40 < under / (rel * rel * m.b**4) < 0.46


def test_section_below_the_lowest_nu(example):
    """Below surfaces.lowest_nu (4/3 for the example) there is no pose: one cell, no solution."""
    for k in (1.0, 1e-300):
        cells = section_cells(example, k)
        # the whole triangle rho_i^2 >= 0, corners (0, k/4), (k/4, 0), (-k/4, -k/4), bounded
        assert len(cells) == 1 and cells[0].count == 0 and cells[0].bounded
        assert cells[0].neighbours == ((None, "boundary"),)
        assert cells[0].area == pytest.approx(3 * k * k / 32, rel=1e-12)
        assert np.all(cells[0].sample >= 0) and solution_count(example, cells[0].sample) == 0


def test_check_cell_structure_rejects():
    for bad in (None, 1.0, "cells", [1, 2], np.zeros(3)):
        with pytest.raises(TypeError, match="cells must be"):
            check_cell_structure(bad)


_KINDS = ["below1", "between12", "between23", "above3", "near", "nearer", "at", "tiny", "large"]


def _level(m, kind, u, which, side):
    """A level of the slice family ``kind`` for the geometry m (None if the family is empty)."""
    b1, b2, b3 = m.bifurcation_values()
    if kind == "below1":
        return b1 * (0.05 + 0.9 * u) if b1 > 1e-9 else None
    if kind == "between12":
        return b1 + (b2 - b1) * (0.05 + 0.9 * u) if b2 - b1 > 1e-9 * b3 else None
    if kind == "between23":
        return b2 + (b3 - b2) * (0.05 + 0.9 * u)
    if kind == "above3":
        return b3 * (1.05 + 2 * u) + 1e-3
    if kind == "near":  # 1e-3 relative of beta_i
        beta = (b1, b2, b3)[which]
        return beta * (1 + side * 1e-3) if beta > 1e-9 else None
    if kind == "nearer":  # 1e-4 to 1e-12 relative of beta_i (issue 22 part 2)
        beta = (b1, b2, b3)[which]
        return beta * (1 + side * 10 ** (-4 - 8 * u)) if beta > 1e-9 else None
    if kind == "at":  # beta_i itself: a cusp on S2
        beta = (b1, b2, b3)[which]
        return beta if beta > 1e-9 else None
    if kind == "tiny":
        return 10 ** (-4 + 2 * u) * max(b3, 1e-3)
    return (5 + 25 * u) * max(b3, 1.0)


def _check_level(m, compute, level, to_joint, by_labels, raster=80):
    """The checks of the harness at one level."""
    cells = compute(m, level, by_labels=by_labels)
    comps, owner = _check_cells(m, cells, to_joint(level), raster=raster, by_labels=by_labels)
    if not by_labels:
        _raster_regions_hold_cells(comps, owner, cells)


def _check_or_refused(m, compute, level, to_joint, name):
    """With and without the labels' cuts: either the cells pass every check, or a ValueError
    names a level whose cells are resolved (their structure holds)."""
    for by in (True, False):
        try:
            _check_level(m, compute, level, to_joint, by)
        except ValueError as exc:
            message = str(exc)
            assert f"{name} = " in message and "too close to" in message, message
            assert "nearest level that works" in message, message
            works = float(message.rsplit("= ", 1)[1])
            # the level named is advice: its cells are resolved (the structure holds)
            cells = compute(m, works, by_labels=by)
            assert (check_cell_structure(cells) if by else _count_structure(cells)) == []
            assert sum(c.area for c in cells) == pytest.approx(_window_area(cells, to_joint(works)), rel=1e-9)


def _closest_vertices(m, level, by_labels):
    """The smallest distance between two vertices of the slice (arc ends, crossings, cusps and
    other knots, from cells' curves), over the size of the curves' box."""
    branches, (links, crossings) = slice_curves(m, level, by_labels)
    points = [branches[b].func(np.array([s]))[0] for (b, s), _ in links] + [p for *_, p in crossings]
    points += [br.func(np.array([k]))[0] for br in branches for k in br.knots]
    points = np.unique(np.round(np.array(points), 15), axis=0)
    box = np.concatenate([br.func(np.linspace(br.lo, br.hi, 400)) for br in branches])
    gaps = np.hypot(*(points[:, None] - points[None]).transpose(2, 0, 1))
    gaps[np.arange(len(points)), np.arange(len(points))] = np.inf
    return float(np.min(gaps)) / float(np.hypot(*np.ptp(box, axis=0)))


@settings(max_examples=20)
@given(geometries(), st.sampled_from(_KINDS), st.floats(0, 1), st.integers(0, 2), st.sampled_from([-1, 1]))
def test_slices_of_random_geometries(m, kind, u, which, side):
    """The checks of the harness on slices of random geometries, every family of levels.

    Levels near and at a bifurcation value ("nearer", "at") are in the families since issue 22
    part 2. A level whose cells fail their own checks is still refused rather than answered
    wrongly; the refusal says it is too close to a degenerate level and names a level that
    passes every check. Whatever is returned passes every check: wrong cells are never accepted.
    (Twenty examples in every profile: each costs two slices with every check and a raster.)
    """
    level = _level(m, kind, u, which, side)
    if level is None or level <= 0:
        return
    s2 = length_scale(m) ** 2
    if not max(LEVELS[0] * s2, LEVEL_FLOOR) <= level <= LEVELS[1] * s2:  # outside the documented range
        with pytest.raises(ValueError, match="^rho1_sq must be between"):
            slice_cells(m, level)
        return
    for by in (True, False):
        try:
            _check_level(m, slice_cells, level, _slice_joint, by)
        except ValueError as exc:
            # a refusal that remains (module docstring, not handled) must still name a level
            # that works
            assert "too close to" in str(exc), str(exc)
            _check_or_refused(m, slice_cells, level, _slice_joint, "rho1_sq")
            return


def test_a_level_near_a_bifurcation_value_once_refused_is_resolved():
    """1e-2 relative above beta_1 of a geometry whose cusp, arc end and crossing of S2 with C
    cluster there: refused while the cells' areas and samples were taken on polylines, now
    resolved, with every check of the harness (structure, counts and labels at the samples by
    the direct kinematics, areas, the raster)."""
    m = Manipulator(1.1186260390874414, 0.44773628162423496, -0.445423006879136)
    level = 1.01 * m.bifurcation_values()[0]
    for by in (True, False):
        _check_level(m, slice_cells, level, _slice_joint, by, raster=160)


# levels of bifurcation_values' harness (benchmarks/bench_cells.py, refusals_near_bifurcations:
# random geometries, seed 7) refused before issue 22 part 2, one of each cause
_ONCE_REFUSED = [
    # 1e-8 above beta_3 and at it: the arc end 5e-16 of the drawing from the cusp, the crossing
    # of S2 with C next to them dropped; at beta_3 the end at the cusp stood apart from it
    ((1.5634243726780461, -0.530289225674462, -2.4726238342291604), 2, 1e-8),
    ((1.5634243726780461, -0.530289225674462, -2.4726238342291604), 2, 0.0),
    # 1e-4 above beta_2: two arcs of 1e-11 of the drawing at the cusp, ordered below rounding
    ((2.98785076527286, 2.652302474889395, 1.5384173639259624), 1, 1e-4),
    # 1e-6 above beta_2: arcs of 1e-11 at the cusp, which lies 3e-3 from the line rho2^2 = 0
    ((0.9881478866661364, 0.3929959882372027, 0.8713555556972814), 1, 1e-6),
    # 1e-3 above beta_1: the cusp near the corner, S2 touching both lines within 1e-6 of it
    ((2.6585943025699073, -2.4657755203237643, 0.9354905404881151), 0, 1e-3),
    # 1e-4 below beta_1: two crossings of C with rho3^2 = 0 and S2 touching it between, 1e-7 apart
    ((2.3943513636620226, -1.036153265061153, 1.8940316264837678), 0, -1e-4),
    # at beta_1 (found by a random sweep): resolved with the meets joined by their points
    ((0.6886116459775067, 0.5221342191779135, 2.428884201628623), 0, 0.0),
]


@pytest.mark.parametrize("geometry, which, rel", _ONCE_REFUSED)
def test_levels_near_bifurcation_values_once_refused(geometry, which, rel):
    """Every check of the harness, with and without the labels' cuts: the structure, the count
    and labels at each sample by the direct kinematics, the areas, and the raster of counts
    restricted to the joint space (each of its regions of more than a few pixels in one cell)."""
    m = Manipulator(*geometry)
    level = m.bifurcation_values()[which] * (1 + rel)
    for by in (True, False):
        _check_level(m, slice_cells, level, _slice_joint, by)


@pytest.mark.parametrize(
    "geometry, level",
    [
        # ordinary levels of extreme geometries once refused (the module docstring named them)
        ((2.43956, 0.0, 0.05), 0.16217),
        ((0.3125, 0.0, -2.5), 0.14494),
        # a small slice of a thin geometry, S1 within the level of a line rho_i^2 = 0
        ((2.0, 0.5, -0.05), 1e-8),
    ],
)
def test_levels_of_extreme_geometries_once_refused(geometry, level):
    """As test_levels_near_bifurcation_values_once_refused: every check, the raster included."""
    m = Manipulator(*geometry)
    for by in (True, False):
        _check_level(m, slice_cells, level, _slice_joint, by)


def test_a_section_with_an_arc_end_next_to_a_corner():
    """An arc end of S1, a crossing of C with rho3^2 = 0 and S2 touching that line, 5e-8 of the
    drawing apart next to the corner (k/4, 0): resolved with the meets joined by their points
    (with_domain's by_point, tried where the first way fails), with every check of the harness."""
    m = Manipulator(2.840716185558874, -0.285539856932691, 2.93598835507694)
    for by in (True, False):
        _check_level(m, section_cells, 32.08940175462041, _section_joint, by)


def test_a_level_whose_cusp_cell_is_below_rounding_is_resolved():
    """b = 2d, 1e-4 relative above beta_2: the cell cut off by the cusp is about 1e-10 wide and
    its edges leave their vertices in directions 1e-6 apart, below rounding. Once refused; now
    the arc end is put at the cusp (the cells of beta_2, without the cell that shrinks to the
    cusp there), and the cells pass every check of the harness, the raster included."""
    m = Manipulator(2.4735078941125264, 1.2367539470562632, 1.570210405074319)
    level = m.bifurcation_values()[1] * (1 + 1e-4)
    for by in (True, False):
        _check_level(m, slice_cells, level, _slice_joint, by, raster=160)


@settings(max_examples=10)
@given(geometries(), st.sampled_from([1e-6, 1e-3, 0.2, 1.0, 4.0, 40.0]), st.floats(0, 1))
def test_sections_of_random_geometries(m, above, u):
    """Sections from just above surfaces.lowest_nu to large: the checks of the harness.

    Not handled: sections just above the lowest nu in some geometries (S2 a small oval);
    section_cells raises a ValueError naming the nearest level that works (checked as in
    test_slices_of_random_geometries).
    """
    k = lowest_nu(m) * (1 + above * (1 + u))
    _check_or_refused(m, section_cells, k, _section_joint, "nu")


def _scaled_or_refused(m, compute, level, s):
    """The cells of ``m`` scaled by ``s`` at the level scaled by ``s**2`` (None where refused)."""
    scaled = Manipulator(s * m.b, s * m.d, s * m.h)
    try:
        return compute(scaled, level * s * s)
    except ValueError:
        return None


def _assert_scaled(cells, ref, s):
    """``cells`` are ``ref`` scaled by ``s`` (lengths; s^2 the joint values, s^4 the areas): the
    same counts, labels, neighbours, and every float scaled to rounding. s is a power of two:
    the scaling itself is exact, and every computation is homogeneous in the lengths, so only
    rounding of the computation differs (none in practice: tests pass bit for bit)."""
    assert len(cells) == len(ref)
    eps = 16 * np.finfo(float).eps
    total = sum(c.area for c in ref)
    size = max(float(np.max(np.abs(np.concatenate([np.ravel(b) for b in c.boundary])))) for c in ref)
    for got, want in zip(cells, ref, strict=True):
        assert (got.count, got.labels, got.labels_minus, got.bounded, got.neighbours) == (
            want.count,
            want.labels,
            want.labels_minus,
            want.bounded,
            want.neighbours,
        )
        assert abs(got.area / s**4 - want.area) <= eps * total
        for a, b in [(got.sample, want.sample), (got.position, want.position)]:
            assert np.all(np.abs(np.asarray(a) / (s * s) - b) <= eps * size)
        assert len(got.boundary) == len(want.boundary)
        for a, b in zip(got.boundary, want.boundary, strict=True):
            assert a.shape == b.shape and np.all(np.abs(a / (s * s) - b) <= eps * size)


@settings(max_examples=15)
@given(
    geometries(),
    st.sampled_from(_KINDS),
    st.floats(0, 1),
    st.integers(0, 2),
    st.sampled_from([-1, 1]),
    st.sampled_from([-15, -7, 10]),
)
def test_cells_scale_with_the_manipulator(m, kind, u, which, side, e):
    """Slices and sections of a manipulator scaled by 2**e (from 3e-5 to 1024), at the level
    scaled by 4**e: the cells scaled, or refused at both scales. Every tolerance must scale with
    the manipulator: the window's margin was at least 1e-4 and the self-crossings of S2 were
    paired within 1e-7 of one plus the drawing's size, and a manipulator of size 1e-5 lost cells
    (regions joined: 4 cells of a section for 6), one of size 1e-3 was refused or given another
    window."""
    s = 2.0**e
    level = _level(m, kind, u, which, side)
    if level is None or level <= 0:
        return
    low = lowest_nu(m)
    for compute, at in ((slice_cells, level), (section_cells, low * (1.0 + 10 ** (4 * u - 3)))):
        ref = _scaled_or_refused(m, compute, at, 1.0)
        got = _scaled_or_refused(m, compute, at, s)
        assert (got is None) == (ref is None), (compute.__name__, at, s)
        if ref is not None:
            _assert_scaled(got, ref, s)


# thin triangles (bench_cells' harness, thin, seed 7) whose slice 1e-4 above a bifurcation value was
# refused: the small cell next to the cusp below resolution, the arc end farther than AT_CUSP from it
_SMALL_CELL_AT_A_CUSP = [
    ((1.5634243726780461, -0.530289225674462, -0.008391055765444896), 1),
    ((0.9881478866661364, 0.3929959882372027, 0.00350583050890696), 2),
    ((2.98785076527286, 2.652302474889395, 0.00554093433062158), 1),
]


@pytest.mark.parametrize("geometry, which", _SMALL_CELL_AT_A_CUSP)
def test_thin_triangles_small_cell_at_a_cusp(geometry, which):
    """1e-4 above beta_2 (beta_3) of thin triangles: the first computation has a cell below
    RESOLUTION (3e-23 of the window in the first) whose count breaks the structure, and no merge
    restores it with the labels' cuts; with the arc end put at its cusp (SMALL_CELL_AT_CUSP) the
    cells are those of the first without it, and pass every check of the harness (counts and
    labels at the samples by the direct kinematics, areas, the raster), with and without labels."""
    m = Manipulator(*geometry)
    level = m.bifurcation_values()[which] * (1 + 1e-4)
    first = _slice_cells_at(m, level, True)  # as first computed, before the checks
    total = sum(c.area for c in first)
    assert any(c.area < 1e-18 * total for c in first)
    cells = slice_cells(m, level)
    assert len(cells) == sum(c.area >= 1e-18 * total for c in first)
    # the region where the retry differs holds the cells it drops: their area is under its bound
    bound = sum(
        hull_area_bound([p for _, p in r]) for r in moved_end_regions(m, level, True, SMALL_CELL_AT_CUSP)
    )
    assert sum(c.area for c in first if c.area < 1e-18 * total) <= bound < RESOLUTION * total
    for by in (True, False):
        _check_level(m, slice_cells, level, _slice_joint, by, raster=160)


# thin triangles (bench_cells' harness, thin, seed 7) whose slice near a bifurcation value was
# refused with no cells to compare a retry with: the first computation fails ("an arc has the same
# cell on both sides", or its cells break the structure), the order of S1 and S2 at the arc end next
# to the cusp being below rounding
_ORDER_AT_THE_ARC_END = [
    ((2.3943513636620226, -1.036153265061153, 0.006625859199442003), 1, 1e-4),
    ((0.9881478866661364, 0.3929959882372027, 0.00350583050890696), 1, 1e-4),
    ((2.6585943025699073, -2.4657755203237643, 0.003701496564201029), 2, 1e-6),
    ((2.6585943025699073, -2.4657755203237643, 0.003701496564201029), 1, 1e-8),
    ((2.6585943025699073, -2.4657755203237643, 0.003701496564201029), 2, 0.0),
]


@pytest.mark.parametrize("geometry, which, rel", _ORDER_AT_THE_ARC_END)
def test_thin_triangles_order_at_the_arc_end_below_rounding(geometry, which, rel):
    """The first computation is not resolved; the slice with the arc end put at its cusp
    (SMALL_CELL_AT_CUSP) is kept because the region where it differs has an area bound under
    RESOLUTION, and its cells pass every check of the harness (counts and labels at the samples by
    the direct kinematics, areas, a raster of 160 by solution_count), with and without labels."""
    m = Manipulator(*geometry)
    level = m.bifurcation_values()[which] * (1 + rel)
    assert _resolved_or_none(lambda x: _slice_cells_at(m, x, True), level, True) is None
    regions = moved_end_regions(m, level, True, SMALL_CELL_AT_CUSP)
    total = sum(c.area for c in slice_cells(m, level))
    assert regions and sum(hull_area_bound([p for _, p in r]) for r in regions) < RESOLUTION * total
    for by in (True, False):
        _check_level(m, slice_cells, level, _slice_joint, by, raster=160)


@pytest.mark.parametrize("geometry, which, rel", _ORDER_AT_THE_ARC_END)
def test_moved_end_regions_points_against_mpmath(geometry, which, rel):
    """The points of the regions (S1 and S2 of the slice at their parameters, equations (4)-(8),
    (11), (15)-(17)) are within the 16 roundings of their largest coordinate that hull_area_bound
    allows, against the same formulas in 40 digits."""
    m = Manipulator(*geometry)
    c = m.bifurcation_values()[which] * (1 + rel)
    with mpmath.workdps(40):
        b, d, h, cm = (mpmath.mpf(float(x)) for x in (m.b, m.d, m.h, c))
        half = mpmath.sqrt(cm) / 2

        def s1(psi):
            co, si = mpmath.cos(psi), mpmath.sin(psi)
            r = co / h * ((h * h + b * d - d * d) * co * si + (2 * d - b) * h * co * co + (b - d) * h)
            return [cm + 4 * (a * a - 2 * a * r) for a in (b * co, d * co + h * si)]

        def s2(psi):
            co, si = mpmath.cos(psi), mpmath.sin(psi)
            return [4 * (a - half) ** 2 for a in (b * co, d * co + h * si)]

        for region in moved_end_regions(m, c, True, SMALL_CELL_AT_CUSP):
            allowed = 16.0 * np.finfo(float).eps * max(float(np.max(np.abs(p))) for _, p in region)
            for (psi, points), curve in zip(region, (s1, s2), strict=True):
                for k in range(0, len(psi), 64):
                    exact = curve(mpmath.mpf(float(psi[k])))
                    assert max(abs(float(points[k, i] - exact[i])) for i in (0, 1)) <= allowed


def _scan_disagrees(m, c, n=2**21):
    """Where the arcs of S1 of the slice c, as found (before the arc ends next to a cusp are put
    at it), and a scan of the sign of g^2 on Gamma (equation (4) at r_Gamma, n points over the
    period) disagree, more than two points from an arc end."""
    s1, _, excess = _cell_curves._slice_functions(m, c)
    size = _cell_curves._excess_size(m, lambda psi: c)
    branches, meets, touches, _ = _cell_curves._s1_branches(m, s1, excess, False, [], size)
    branches, _ = _cell_curves._exact_ends(branches, meets, excess, touches)
    arcs = [(br.lo, br.hi) for br in branches]
    lo = float(cusp_angles(m)[0])
    psi = lo + np.pi * (np.arange(n) + 0.5) / n
    g2 = c / 4.0 - critical_r(m, psi) ** 2
    on_s1 = g2 >= 0.0
    step = np.pi / n
    inside, near_end = np.zeros(n, bool), np.zeros(n, bool)
    for a, b in arcs:
        if b - a >= np.pi - 1e-12:  # the whole of C
            inside[:] = True
            continue
        off = np.mod(psi - a, np.pi)
        inside |= off <= b - a
        near_end |= (off <= 2 * step) | (off >= np.pi - 2 * step) | (np.abs(off - (b - a)) <= 2 * step)
    # the search takes |g^2| within 1e-12 of the size of its terms as 0 (_nonpositive_intervals)
    within_tol = np.abs(g2) <= 1e-12 * (critical_r(m, psi) ** 2 + c / 4.0)
    return np.flatnonzero((inside != on_s1) & ~near_end & ~within_tol)


@settings(max_examples=10)
@given(
    st.floats(1e-3, 2e-2),
    st.sampled_from([1.0, -1.0]),
    st.floats(0.3, 3.0),
    st.floats(-2.5, 4.0),
    st.integers(0, 2),
    st.sampled_from([1e-2, 1e-4, 1e-6, 0.0, -1e-6, -1e-4, -1e-2]),
)
@example(h=0.006599613064970465, sign=1.0, b=2.9701923987410894, d=-1.1004934614686068, which=0, rel=1e-2)
@example(h=0.003475615562873154, sign=-1.0, b=2.0652643745818215, d=-1.4231674522042908, which=0, rel=0.0)
def test_the_arcs_of_s1_of_thin_triangles_against_a_scan(h, sign, b, d, which, rel):
    """The arcs of S1 of slices of thin triangles near their bifurcation values, against a scan of
    2^21 points of the sign of g^2 along Gamma. Next to psi = pi/2 the extrema of r_Gamma^2 lie
    within about |h/d| of one another, narrower than the 720 samples of the arcs' search: the
    first @example's gap of 1e-3 rad between two of them was lost before _gamma_extrema. The
    second's gap (1.5e-4 rad, g^2 down to -3.4e-8) was within the search's tolerance while that
    was 1e-12 of the largest excess over the period (about 1/h^2), not of the terms' size there."""
    m = Manipulator(b, d, sign * h)
    beta = m.bifurcation_values()
    c = float(beta[which]) * (1 + rel)
    assume(c >= LEVELS[0] * length_scale(m) ** 2)
    assert _scan_disagrees(m, c).size == 0


@settings(max_examples=12)
@given(
    st.floats(1e-3, 3.0),
    st.sampled_from([1.0, -1.0]),
    st.floats(0.3, 3.0),
    st.floats(-2.5, 4.0),
    st.integers(0, 2),
    st.sampled_from([1e-2, 1e-4, 1e-6, 1e-8, 0.0, -1e-8, -1e-6]),
    st.booleans(),
)
@example(
    h=0.008391055765444896, sign=-1.0, b=1.5634243726780461, d=-0.530289225674462, which=1, rel=1e-2, by=False
)
def test_arc_ends_put_at_their_cusp_leave_out_less_than_resolution(h, sign, b, d, which, rel, by):
    """Where AT_CUSP puts arc ends at their cusp (the level taken as its bifurcation value), the
    region of what that changes (moved_end_regions with beyond=0) has an area bound under
    RESOLUTION of the cells' total: no cell above resolution is left out. Thin triangles too
    (h from 1e-3). The @example's bound was 8.5e-16 of the window while AT_CUSP was relative to
    the size of C (1e4 times the drawing without the labels' cuts), now 0 (no end that far moved)."""
    m = Manipulator(b, d, sign * h)
    c = float(m.bifurcation_values()[which]) * (1 + rel)
    assume(c >= LEVELS[0] * length_scale(m) ** 2)
    regions = moved_end_regions(m, c, by, _cell_curves.AT_CUSP, beyond=0.0)
    if not regions:  # no end within AT_CUSP of a cusp: nothing put at one
        return
    try:
        total = sum(cell.area for cell in slice_cells(m, c, by_labels=by))
    except ValueError:  # refused: nothing returned to check
        return
    assert sum(hull_area_bound([p for _, p in r]) for r in regions) < RESOLUTION * total


def test_a_thin_triangle_whose_arc_end_is_ordered_in_mpmath(monkeypatch):
    """(1.008, 2.377, -0.0028) at 1.01 beta_2 (8.8e-4 above beta_3): at the arc end next to the
    small cell of beta_3 S1 leaves S2 at an angle of 2e-8, 0.0035 from the vertex in coordinates
    of 7e5, a separation under their rounding. Ordered in mpmath (_arrangement._precise_cross)
    the cells pass every check of the harness; in double precision the first computation had an
    arc with one cell on both sides, and the level was refused."""
    m = Manipulator(1.0082460191929936, 2.377370372095342, -0.0028310971660853467)
    level = m.bifurcation_values()[1] * 1.01
    for by in (True, False):
        _check_level(m, slice_cells, level, _slice_joint, by, raster=120)
    monkeypatch.setattr(_arrangement, "_precise_cross", lambda half_a, half_b, eps, cross: cross)
    with pytest.raises(ValueError):
        _slice_cells_at(m, level, False)


def test_a_thin_triangle_next_to_beta_1_its_lost_gap():
    """The slices of (2.97, -1.10, 0.0066) next to beta_1 (1.4e-4): the gap of S1 between two
    extrema of r_Gamma^2 next to psi = pi/2 (1e-3 rad) was lost (the arcs of the scan test), and
    the levels +-1e-6 and -1e-4 refused; now they pass the harness's checks."""
    m = Manipulator(2.9701923987410894, -1.1004934614686068, 0.006599613064970465)
    beta = m.bifurcation_values()[0]
    for rel in (1e-6, -1e-6, -1e-4):
        for by in (True, False):
            _check_level(m, slice_cells, beta * (1 + rel), _slice_joint, by, raster=120)


@given(st.floats(-1e6, 1e6), st.floats(-1e6, 1e6), st.integers(-40, 20), st.integers(3, 2001))
def test_hull_area_bound_holds_a_disc(x0, y0, e, n):
    """A disc of radius 2^e sampled by its two halves (n points each), far from the origin: the
    samples' polygon is smaller than the disc (and rounded), the bound is not, and it exceeds
    the disc by no more than the band along the perimeter that it adds for the chords' sag and the
    points' rounding (16 roundings of the largest coordinate)."""
    radius = 2.0**e
    t = np.linspace(0.0, np.pi, n)
    pieces = [np.stack([x0 + radius * np.cos(t), y0 + sign * radius * np.sin(t)], -1) for sign in (1, -1)]
    bound = hull_area_bound(pieces)
    disc = np.pi * radius * radius
    rounding = 16.0 * np.finfo(float).eps * float(np.max(np.abs(np.concatenate(pieces))))
    sag = radius * (np.pi / (n - 1)) ** 2 / 4 * (1 + 1e-6)  # the bound's quarter of a second difference
    width = (sag + rounding * 17 / 16) * (1 + 1e-6)  # the second differences carry the points' rounding
    assert bound >= disc
    assert bound <= (disc + 2 * np.pi * radius * width + np.pi * width * width) * (1 + 1e-9)


def _raster_agrees(m, k, cells, n=100, labels=False):
    """Fractions of a raster of the section's triangle in the window (pixels off its edges by more
    than 1e-6 of k, the grid shifted off the lines through the corners) that some cell holds, and
    whose count (solution_count, independent of the cells' curves) is that cell's; with
    ``labels``, whose count and labels (by the direct kinematics, _pixel_keys) are that cell's."""
    to_joint = _section_joint(k)
    axis = np.linspace(-k / 4, k / 4, n + 2)[1:-1]
    X, Y = np.meshgrid(axis + 3.7e-4 * k, axis - 2.9e-4 * k)
    P = np.stack([X.ravel(), Y.ravel()], -1)
    inside = np.all(to_joint(P) >= 1e-6 * k, axis=-1)
    # and in the window (a section larger than its curves is cut by their box, widened): the
    # cells tile the box's part of the triangle, the box is that of the cells' boundaries
    ring = np.concatenate([r for cell in cells for r in cell.boundary])
    inside &= np.all((P >= ring.min(axis=0) + 1e-6 * k) & (P <= ring.max(axis=0) - 1e-6 * k), axis=-1)
    owner = np.full(len(P), -1)
    for i, cell in enumerate(cells):
        owner[_in_cell(P, cell)] = i
    held = inside & (owner >= 0)
    if labels:
        agree = np.array([_cell_key(cells[o]) for o in owner[held]]) == _pixel_keys(m, to_joint(P[held]))
    else:
        agree = np.array([cells[o].count for o in owner[held]]) == _raster_counts(m, to_joint, P)[held]
    return float(np.mean(owner[inside] >= 0)), float(np.mean(agree))


def test_thin_sections_below_resolution_say_so():
    """A thin triangle (h = 1e-3) has sections with poses below LEVELS[0] * length_scale(m)^2,
    where its triangle is under 1e-8 of C: at 1.5 times the lowest nu they came back as one cell
    of no solution, where the raster finds 2 and 4 solutions in more than half the triangle.
    Now refused, naming the range; below the lowest nu the one cell of no solution holds (the
    raster finds none)."""
    m = Manipulator(1.0, -0.5, 1e-3)
    low, least = lowest_nu(m), LEVELS[0] * length_scale(m) ** 2
    assert low < 1.5 * low < least
    counts = _raster_counts(
        m, _section_joint(1.5 * low), np.random.default_rng(0).uniform(-1, 1, (4000, 2)) * low
    )
    assert np.mean(counts[counts >= 0] > 0) > 0.3  # poses in the triangle
    with pytest.raises(
        ValueError, match=r"^nu must be below the lowest nu = .* or at least 1e-10 \* length_scale"
    ):
        section_cells(m, 1.5 * low)
    (cell,) = section_cells(m, 0.5 * low)
    assert cell.count == 0 and _raster_agrees(m, 0.5 * low, [cell]) == (1.0, 1.0)


@settings(max_examples=10)
@given(st.floats(1e-3, 2e-2), st.floats(-1.0, 2.0), st.floats(0, 1), st.sampled_from([1.0, 0.0]))
# a thorough run's: a self-crossing of S2 found from both parameters, its points 2e-7 of the
# curves apart, counted twice (8 cells for 9, 96 % of the raster agreeing) until they were paired
# by their parameters (_cell_curves._same_crossing)
@example(h=0.015625, d=0.0, u=0.1649300747802405, at_least=1.0)
def test_sections_of_thin_triangles(h, d, u, at_least):
    """Sections of thin triangles (h from 1e-3 to 2e-2, b = 1), from the least level with poses
    that section_cells takes up by a factor 1e4: the cells hold the raster's pixels (all but a
    border of 0.5 %), each of its count, or the level is refused as too close to a degenerate
    one. (The harness's raster is not used: its grid runs along the edges of these triangles.)"""
    m = Manipulator(1.0, d, h)
    k = max(LEVELS[0] * length_scale(m) ** 2, 1.01 * lowest_nu(m)) * 10 ** (4 * u * at_least)
    try:
        cells = section_cells(m, k)
    except ValueError as exc:
        assert "too close to" in str(exc), str(exc)
        return
    held, agree = _raster_agrees(m, k, cells)
    assert held > 0.995 and agree > 0.995, (held, agree)


def _refines(fine, coarse):
    """The largest difference, over the bounded cells of ``coarse`` (the cells without the labels'
    cuts, inside both windows), between the cell's area and that of the cells of ``fine`` (with
    the labels' cuts) whose positions lie in it, of the larger total; each of those of its count."""
    inside = np.zeros(len(coarse))
    for cell in fine:
        owners = [j for j, o in enumerate(coarse) if _in_cell(cell.position[None], o)[0]]
        assert len(owners) <= 1
        if owners:
            assert coarse[owners[0]].count == cell.count
            inside[owners[0]] += cell.area
    total = max(sum(c.area for c in coarse), sum(c.area for c in fine))  # the larger window's
    return max((abs(inside[j] - c.area) / total for j, c in enumerate(coarse) if c.bounded), default=0.0)


@pytest.mark.parametrize(
    "geometry, factor",
    [
        # wrong on main until session 12 with the labels' cuts (0-cells joined through the points
        # where S2 touches a line, missed): the areas of the cells without the cuts off by 14 %,
        # 21 % and 11 % of the total
        ((2.3943513636620226, -1.036153265061153, 0.006625859199442003), 6.9785418037115035),
        ((2.3943513636620226, -1.036153265061153, 0.006625859199442003), 9.035992779163966),
        ((0.9881478866661364, 0.3929959882372027, 0.00350583050890696), 15.750793865088111),
        # refused until session 12: with the labels' cuts, without them, both
        ((2.98785076527286, 2.652302474889395, 0.00554093433062158), 2.3947806769646283),
        ((1.5587562683782807, 3.4615905257535395, 0.005633999382442333), 2.0884264778743487),
        ((1.0082460191929936, 2.377370372095342, -0.0028310971660853467), 3.023679760001136),
        ((2.9701923987410894, -1.1004934614686068, 0.006599613064970465), 1.1806466195394811),
        # refused with the labels' cuts until session 13 (bench_cells.section_refusals, seed 7): a
        # crossing of C with a line joined to an arc end of S1 5e-12 from it (7e-8 of the triangle)
        # next to a corner where S2 touches both lines; the cells leaked across the boundary
        ((1.5587562683782807, 3.4615905257535395, 0.005633999382442333), 7.431383370346527),
        # and (seed 1) a tangency of S2 with C taken where F = 4 r_s^2 - rho1^2 had an extremum of
        # -5e-7 (1e-12 of F's largest value on C, 1e6; 0.6 of rho1^2 there): a vertex of both
        # where the curves are 1.5e-7 apart, and an arc with one cell on both sides
        ((0.37440960575628457, 2.397835206386243, 0.004682792227322452), 5.575876165628369),
        # and (seed 3) C crossing the line rho3^2 = 0 twice (once off the segment) within the first
        # of _line_meets' 720 steps, next to the corner (k/4, 0): the crossing was missed
        ((1.067343142121737, 1.7155568460188633, 0.007640540085629442), 1.6289471189236195),
    ],
)
def test_sections_of_thin_triangles_touch_their_lines(geometry, factor):
    """Sections of thin triangles (|h| from 3e-3 to 7e-3, bench_cells' random geometries, levels
    1.2 to 16 times the lowest nu): the triangle is 1e-5 to 1e-4 across, C about 1e3. With the
    labels' cuts the window was the box around the whole of C clipped by the triangle's lines,
    whose corners carried that box's rounding (1e-13), more than S2's distance from the lines it
    touches, so that the touching points were missed and cells on either side joined. Without
    them AT_CUSP was of the size of C (1e-6, a tenth of the triangle), and the meets of C with the
    lines, three in one sample of 720 a period, were not all found. Now: the cells with and without
    the labels' cuts hold a raster of counts (and labels) as the harness's, and those with the
    cuts divide each bounded cell without them (the areas within 1e-8 of the total: each list's
    areas add up to within 1e-9 of its window's, and the cells of S2 split at more vertices differ
    by up to 4e-9 here; the joined cells were off by 0.1 to 0.2)."""
    m = Manipulator(*geometry)
    k = float(lowest_nu(m)) * factor
    both = {by: section_cells(m, k, by) for by in (True, False)}
    for by, cells in both.items():
        held, agree = _raster_agrees(m, k, cells, n=120, labels=by)
        assert held > 0.995 and agree > 0.995, (by, held, agree)
    assert _refines(both[True], both[False]) < 1e-8


THIN_LOWEST = [
    (2.98785076527286, 2.652302474889395, 0.00554093433062158),
    (2.9701923987410894, -1.1004934614686068, 0.006599613064970465),
    (1.5587562683782807, 3.4615905257535395, 0.005633999382442333),
    (1.190275634547549, 2.624786572284628, 0.005843289818973504),
    (2.9479904394633443, 3.750771758814614, -0.0035236788218743595),
]


@pytest.mark.parametrize("geometry", THIN_LOWEST)
def test_thin_sections_just_above_the_lowest_nu(geometry):
    """1e-8 above the lowest nu of thin triangles (bench_cells.section_refusals' refused levels
    until session 13, seeds 7 and 1): S2 is an oval 1e-3 of the triangle across (its area 1e-8 of
    the triangle's) holding poses with g^2 about 5e-8 of rho1^2 / 4, where two roots of (9) are
    4e-4 rad apart: double precision counts none there, the 60-digit roots two. The cells now
    carry the count and labels of those roots. Checks: with the cuts, the raster of the triangle
    (counts and labels); the exact count (sympy, exact_count) at points across the oval through
    its centre (its short axis, a width on each side), each that of the cell holding it but
    within 2 % of the width from its edge; the oval's labels those of 1e-4 above (resolved in
    double precision, its sample's count exact); its area, over nu - lowest nu, that of 1e-4
    above to 1e-3 (the section's image of the ellipsoid of poses next to the minimum grows
    linearly, the next term relative 1e-4), with the cuts as without them to 1e-6 (the oval's
    area with the cuts was off by up to 6e-6 of itself while its polyline was refined to the
    size of C, and by half 1e-10 above)."""
    m = Manipulator(*geometry)
    low = float(lowest_nu(m))
    lens = {}
    for rel in (1e-4, 1e-8):
        k = low * (1 + rel)
        for by in (True, False):
            cells = section_cells(m, k, by)
            assert sorted(c.count for c in cells) == [0, 2]
            (inner,) = [c for c in cells if c.count == 2]
            lens[rel, by] = inner
            if by:  # the window is the triangle (without the cuts, the lens's box: no pixel in it)
                held, agree = _raster_agrees(m, k, cells, n=60, labels=True)
                assert held > 0.995 and agree > 0.995, (rel, held, agree)
    coarse = lens[1e-4, False]
    assert exact_count(m, coarse.sample) == 2
    assert _solutions_and_labels(m, coarse.sample)[1] == coarse.labels
    k = low * (1 + 1e-8)
    for by in (True, False):
        inner = lens[1e-8, by]
        assert inner.labels == coarse.labels == inner.labels_minus and inner.bounded
        assert inner.area / 1e-8 == pytest.approx(coarse.area / 1e-4, rel=1e-3)
        assert inner.area == pytest.approx(lens[1e-8, False].area, rel=1e-6)
        ring = inner.boundary[0]
        centre = ring.mean(axis=0)
        _, _, axes = np.linalg.svd(ring - centre)
        short = axes[1]
        across = (ring - centre) @ short
        width = float(np.max(across) - np.min(across))
        points = centre + np.linspace(-1.0, 1.0, 41)[:, None] * width * short
        a, d = ring, np.roll(ring, -1, axis=0) - ring
        cells = section_cells(m, k, by)
        counts = []
        for p in points:
            owner = [c for c in cells if _in_cell(p[None], c)[0]]
            if not owner:  # outside the window (without the cuts, the lens's box widened by a tenth)
                continue
            (owner,) = owner
            u = np.clip(np.sum((p - a) * d, axis=1) / np.maximum(np.sum(d * d, axis=1), 1e-300), 0.0, 1.0)
            if np.min(np.hypot(*(a + u[:, None] * d - p).T)) > 0.02 * width:
                assert exact_count(m, joint_from_nu_delta(k, p)) == owner.count
                counts.append(owner.count)
        assert 0 in counts and 2 in counts


# ------------------------------------------------------------------ exact vertices of a section


# ------------------------------------------------------------------ counts certain at the samples
def exact_count(m, rho, digits=50):
    """Independent count: the real roots of (9) isolated exactly (sympy, rational coefficients
    from the doubles), each refined to ``digits`` digits, then r of (7)-(8) and g^2 of (4)."""
    b, d, h, r1, r2, r3 = (sympy.Rational(float(x)) for x in (m.b, m.d, m.h, *rho))
    d2, d3 = (r2 - r1) / 4, (r3 - r1) / 4
    t = sympy.Symbol("t")
    poly = sympy.Poly(
        sum(c * t**k for c, k in zip(paper_cubic(b, d, h, d2, d3), (3, 2, 1, 0), strict=True)), t
    )
    with mpmath.workdps(digits + 10):
        angles = [
            mpmath.atan(mpmath.mpf(str(root.evalf(digits + 10)))) for root in set(sympy.real_roots(poly))
        ]
        if poly.degree() < 3:  # psi = pi/2 is a root
            angles.append(mpmath.pi / 2)
        b, d, h, r1, d2, d3 = (
            mpmath.mpf(sympy.Rational(x).p) / sympy.Rational(x).q for x in (b, d, h, r1, d2, d3)
        )
        count = 0
        for psi in angles:
            a2, a3 = b * mpmath.cos(psi), d * mpmath.cos(psi) + h * mpmath.sin(psi)
            r = (a2 * (a2 * a2 - d2) + a3 * (a3 * a3 - d3)) / (2 * (a2 * a2 + a3 * a3))
            count += 2 * bool(r1 / 4 - r * r > 0)
    return count


def test_no_cell_with_a_wrong_count_next_to_a_near_triple_root():
    """Issue 20: 1e-3 below beta_1, a sliver of area 2e-23 between S2 and C next to a cusp had
    count 0 where its sample has 2 solutions (a near-triple root of (9), which double
    precision misses). Below resolution, it is merged into its neighbour; every cell's count
    is the exact count at its sample, and the structure holds."""
    m = Manipulator(3, 4, -3)
    for by in (True, False):
        cells = slice_cells(m, 0.004105045497645147, by_labels=by)
        total = sum(c.area for c in cells)
        assert (check_cell_structure(cells) if by else _count_structure(cells)) == []
        for cell in cells:
            assert cell.count == exact_count(m, cell.sample)
        assert sum(c.area for c in cells) == pytest.approx(total)


# ------------------------------------------------------------------ the boundary of the joint space
@pytest.mark.parametrize(
    "m, kind, level, zeros",
    [
        # issue 22: by the origin, along rho2^2 = 0, along rho3^2 = 0 and the outer one (one
        # cell across negative rho^2 before)
        (Manipulator(1.0, -0.4, 0.6), "slice", 1.8, 4),
        # the paper's slice (Figure 6): the region between S2 and the corner is its own cell
        (Manipulator(1.0, 0.0, 1.0), "slice", 4.0, 2),
        (Manipulator(1.0, 0.3, 0.8), "section", 6.0, 2),
    ],
)
def test_cells_are_regions_of_the_joint_space(m, kind, level, zeros):
    """Each cell is a connected region of the joint space: the raster of counts, joined only
    through points where every rho_i^2 >= 0, has one region of more than a few pixels per
    cell; the areas add up to the window's part of the joint space (_check_cells)."""
    compute, joint = (slice_cells, _slice_joint) if kind == "slice" else (section_cells, _section_joint)
    plain = compute(m, level, by_labels=False)
    comps, owner = _check_cells(m, plain, joint(level), raster=160, by_labels=False)
    main = _raster_regions_hold_cells(comps, owner, plain)
    total = sum(c.area for c in plain)
    assert set(main.values()) >= {i for i, c in enumerate(plain) if c.area > 0.01 * total}
    assert sum(c.count == 0 for c in plain) == zeros
    assert all(np.all(c.sample >= 0) for c in plain)
    _check_cells(m, compute(m, level), joint(level), raster=80)


# ------------------------------------------------ the documented range of levels (issue 20)
EXAMPLE = Manipulator(1.0, 0.0, 1.0)


def test_by_labels_is_a_bool():
    """slice_cells(m, 1.5, by_labels="False") returned the True result (issue 20)."""
    assert len(slice_cells(EXAMPLE, 1.5, by_labels=np.False_)) == len(
        slice_cells(EXAMPLE, 1.5, by_labels=False)
    )
    for bad in ("False", None, np.nan, 2, [False]):
        for func, level_ in ((slice_cells, 1.5), (section_cells, 9.0)):
            with pytest.raises(TypeError, match=r"^by_labels must be True or False \(a bool\), got "):
                func(EXAMPLE, level_, by_labels=bad)


@pytest.mark.parametrize(
    "m, value",
    [
        (Manipulator(2, 1, -0.7), 1e100),
        (EXAMPLE, 1e100),
        (EXAMPLE, 1e-300),
        (EXAMPLE, 1e-10),
        (Manipulator(1e-6, 0, 1e-6), 1e-11),
        (Manipulator(1, 0.3, 1e-3), 1e4),
    ],
)
def test_slice_levels_out_of_range_say_so(m, value):
    """A level outside the documented range is refused up front with the range and the value as
    received: 1e100 was 'too close to the bifurcation value 11.08' or 'got 4e+100' (issue 20)."""
    s = length_scale(m)
    low = max(LEVELS[0] * s * s, LEVEL_FLOOR)
    inside = low <= value <= LEVELS[1] * s * s
    if inside:  # the thin triangle's slice at 1e4 is well inside: it works
        assert slice_cells(m, value)
        return
    with pytest.raises(ValueError) as info:
        slice_cells(m, value)
    message = str(info.value)
    least = f"{LEVELS[0]:g} * length_scale(m)^2"
    if LEVEL_FLOOR > 0:
        least = f"max({least}, {LEVEL_FLOOR:g})"
    assert message.startswith(
        f"rho1_sq must be between {least} = "
        f"{low:.6g} and {LEVELS[1]:g} * length_scale(m)^2 = {LEVELS[1] * s * s:.6g}"
    )
    assert message.endswith(f"got rho1_sq = {value!r}") and "bifurcation" not in message


def test_level_beyond_the_numbers_bound():
    """10**120 is beyond what any number may be (MAX_ABS): said so, with the value."""
    with pytest.raises(ValueError, match=r"^rho1_sq must be at most 1e\+100 in absolute value, got 1e\+120$"):
        slice_cells(EXAMPLE, 10**120)


def test_section_level_out_of_range_says_so():
    """'must be at most 1e+100 ... got 1e+100' (issue 20): the range the section holds, and the value."""
    with pytest.raises(
        ValueError,
        match=r"^nu must be positive and at most 1e\+10 \* length_scale\(m\)\^2 = 1e\+10 "
        r".*got nu = 1e\+100$",
    ):
        section_cells(EXAMPLE, 1e100)
    assert len(section_cells(EXAMPLE, 1e-300)) == 1  # below the lowest nu: one cell without a solution


@pytest.mark.parametrize(
    "geometry",
    [
        (1, 0, 1),
        (2, 1, -0.7),
        (1, 1.7, 0.6),
        (3, 4, -3),
        (1, 0.3, 1e-3),
        (1e-3, 0, 1e-3),
        (1e-6, 0, 1e-6),
        (1e-3, 3e-4, 1e-6),
        (1e3, -500, 2e3),
    ],
)
def test_levels_hold_at_both_ends(geometry):
    """The documented range (cells.LEVELS) is resolved at its ends, on thin, scaled and skewed
    geometries: the cells are returned, pass their own structure check, and agree with a raster
    of solution counts restricted to the joint space (tests/test_cells.py; five of these
    geometries were refused at the small end before issue 22 part 2)."""
    m = Manipulator(*geometry)
    s = length_scale(m)
    for c in (max(LEVELS[0] * s * s, LEVEL_FLOOR), LEVELS[1] * s * s):
        cells = slice_cells(m, c)
        assert cells and check_cell_structure(cells) == []
        _check_cells(m, cells, _slice_joint(c), raster=48)
    k = LEVELS[1] * s * s
    cells = section_cells(m, k)
    assert cells and check_cell_structure(cells) == []
    _check_cells(m, cells, _section_joint(k), raster=48)


def _pixel_keys(m, joints):
    """The count and the labels of aspect +1 (by the direct kinematics) at joint points (n, 3),
    as one integer each: 16 times the count plus a bit per label (0-3, assembly_mode_label)."""
    sols = m.direct_kinematics(joints)  # (n, 6, 3), NaN rows for the missing solutions
    real = ~np.isnan(sols[..., 0])
    keys = 16 * np.sum(real, axis=1).astype(np.int64)
    point, _ = np.nonzero(real)
    flat = sols[real]
    if len(flat):
        plus = np.atleast_1d(m.aspect(*flat.T)) > 0
        bits = 2 ** np.atleast_1d(assembly_mode_label(m, *flat.T)).astype(np.int64)
        seen = np.zeros((len(joints), 4), dtype=bool)  # the label sets, each label once
        seen[point[plus], np.log2(bits[plus]).astype(int)] = True
        keys += seen @ (2 ** np.arange(4))
    return keys


def _cell_key(cell):
    return 16 * cell.count + sum(2**label for label in set(cell.labels))


def _local_raster_holds_cells(m, c, cells, corner, side, n=60):
    """A raster of the box from ``corner`` (2,) of ``side`` in the slice rho1^2 = c, with
    the count and the labels of each pixel by the direct kinematics: every pixel is in a cell;
    a pixel whose cell has another count or labels lies within a pixel of the cells' boundary
    (the boundary is a polyline along the curves); and every region of the raster of more than
    a few pixels (equal keys at the pixels and at 15 points between neighbours) has most of its
    pixels in one cell, of its key. Returns the number of distinct cells so found."""
    axis = (np.arange(n) + 0.5) * side / n
    X, Y = np.meshgrid(corner[0] + axis, corner[1] + axis)
    P = np.stack([X.ravel(), Y.ravel()], -1)
    keys = _pixel_keys(m, _slice_joint(c)(P))
    owner = np.full(len(P), -1)
    for i, cell in enumerate(cells):
        mine = _in_cell(P, cell)
        assert not np.any(mine & (owner >= 0))
        owner[mine] = i
    assert np.all(owner >= 0)
    wrong = np.array([_cell_key(cells[o]) for o in owner]) != keys
    rings = [r for cell in cells for r in cell.boundary]
    pixel = side / n
    for p in P[wrong]:
        gaps = []
        for r in rings:
            a, d = r, np.roll(r, -1, axis=0) - r
            t = np.clip(np.sum((p - a) * d, axis=1) / np.maximum(np.sum(d * d, axis=1), 1e-300), 0.0, 1.0)
            gaps.append(np.min(np.hypot(*(a + t[:, None] * d - p).T)))
        assert min(gaps) < pixel
    grid = keys.reshape(X.shape)
    links = _links(m, _slice_joint(c), X, Y, grid, lambda q: _pixel_keys(m, _slice_joint(c)(q)))
    regions = _components_of(grid, links).ravel()
    found = set()
    for k in range(regions.max() + 1):
        pix = regions == k
        if pix.sum() < 12:
            continue
        owners, freq = np.unique(owner[pix], return_counts=True)
        main = int(owners[np.argmax(freq)])
        assert freq.max() >= 0.9 * pix.sum()
        assert _cell_key(cells[main]) == keys[pix][0]
        found.add(main)
    return len(found)


@pytest.mark.parametrize(
    "geometry, beta",
    [
        ((2.2671134223918457, -1.2786430231170776, -0.0064009047336908865), 7.741143931594176e-05),
        ((1.0903460223337154, -2.490314457192565, 0.007265943970031399), 2.636707349272607e-05),
    ],
)
def test_tiny_slices_of_thin_triangles_with_the_labels_cuts(geometry, beta):
    """The two levels refused in session 11 (bench_cells.refusals_other_seeds, seeds 2 and 3):
    1.01 beta_1 of thin triangles, slices of 8e-5 and 3e-5 whose curves S1, S2 are 20-30 across
    while the whole of C (drawn with the labels' cuts) is 1e4. Two arc ends of S1 lie 3.5e-7
    and 8.2e-6 from a cusp (5e-6 from the corner), 1e-8 and 3e-7 of the slice's curves:
    AT_CUSP of the size of C (1e-5) put both at the cusp, closing the gap of S1 between them,
    and the cells failed their checks. Now AT_CUSP is of the slice's curves (_slice_reach)
    with the labels' cuts too. The cells pass the harness's checks, and rasters of counts and
    labels at the corner (3e-3) and about the cusp (3e-5 to 3e-7), where their structure lies,
    1e-7 to 1e-11 of the drawing. Those of 1.005 and 1.03 beta_1 fail the rasters about the cusp
    (the check sees a level's structure there)."""
    m = Manipulator(*geometry)
    assert m.bifurcation_values()[0] == pytest.approx(beta, rel=1e-12)
    level = beta * 1.01
    for by in (True, False):
        _check_level(m, slice_cells, level, _slice_joint, by, raster=120)
    psi = np.asarray(cusp_angles(m), dtype=float)
    cusps = level + 4.0 * m.deltas(psi, critical_r(m, psi))
    cusp = cusps[np.argmin(np.hypot(*cusps.T))]
    assert np.all(cusp > 0) and np.hypot(*cusp) < 1e-5
    cells = slice_cells(m, level)
    assert _local_raster_holds_cells(m, level, cells, np.zeros(2), 3e-3) >= 4
    for side in (3e-5, 3e-6, 3e-7):
        assert _local_raster_holds_cells(m, level, cells, np.maximum(cusp - side / 2, 0.0), side) >= 2


# ------------------------------------------------------------------ next to the lowest nu
# bench_cells' random thin geometries (seeds 7 and 1) whose sections 1e-8 above the lowest nu
# were refused, and an ordinary one
_NEAR_LOWEST = [
    (2.98785076527286, 2.652302474889395, 0.00554093433062158),
    (1.4429814122259543, 2.880066859832872, 0.0038064830680943694),
    (1.190275634547549, 2.624786572284628, 0.005843289818973504),
    (2.9479904394633443, 3.750771758814614, -0.0035236788218743595),
    (1.0, -1.0, 0.0625),
]


def _rays_about_the_loop(m, k, cells, rays=8):
    """Points on rays from the middle of the cells with solutions (S2's loop, convex) through
    ``rays`` of its boundary's vertices, at 0.9 and 1.1 times the distance: each has the exact
    count (exact_count, sympy) of the cell that holds it (inside the loop, then beyond it)."""
    loop = np.concatenate([r for c in cells if c.count > 0 for r in c.boundary])
    middle = loop.mean(axis=0)
    for v in loop[:: max(1, len(loop) // rays)][:rays]:
        for f in (0.9, 1.1):
            p = middle + f * (v - middle)
            (owner,) = [c for c in cells if _in_cell(p[None], c)[0]]
            assert (owner.count > 0) == (f < 1.0)
            assert owner.count == exact_count(m, joint_from_nu_delta(k, p)), (f, p)


@pytest.mark.parametrize("geometry", _NEAR_LOWEST)
def test_sections_next_to_the_lowest_nu(geometry):
    """Sections a little above the lowest nu k0: S2 is a loop about sqrt(k - k0) across, the poses
    in it within a few times singular_tolerance of Sigma_2 (|g| <= sqrt((k - k0)/12)). Until session
    13 they were refused 1e-8 above k0 in thin triangles: the zeros of S2's w were located to
    1e-12 of its largest size (so the loop had spurs of no width five times its length), and the
    double-precision counts at the cells' samples were wrong (now the 60-digit roots decide the
    counts and labels where the two double counts disagree). Checked: the area of the cells with
    solutions is linear in k - k0 (its ratio that of 1e-4 above k0, resolved in double precision,
    within 1e-3), their labels those of 1e-4, each sample's count the exact one (sympy), and a
    the exact counts on rays through the loop, 0.1 of the way inside and outside it; levels
    1e-8 relative, 3 tol^2 and 48 tol^2 above k0 (|g| at most half and twice the singular
    tolerance)."""
    m = Manipulator(*geometry)
    low, tol = float(lowest_nu(m)), singular_tolerance(m)
    for by in (True, False):
        ref = section_cells(m, low * (1 + 1e-4), by_labels=by)
        ref_ratio = sum(c.area for c in ref if c.count > 0) / (low * 1e-4)
        ref_keys = sorted(_cell_key(c) for c in ref if c.count > 0)
        for k in (low * (1 + 1e-8), low + 3 * tol * tol, low + 48 * tol * tol):
            cells = section_cells(m, k, by_labels=by)
            ratio = sum(c.area for c in cells if c.count > 0) / (k - low)
            assert ratio == pytest.approx(ref_ratio, rel=1e-3), (by, k)
            assert sorted(_cell_key(c) for c in cells if c.count > 0) == ref_keys
            for cell in cells:
                assert cell.count == exact_count(m, cell.sample)
            if not by and k < low + 48 * tol * tol:
                _rays_about_the_loop(m, k, cells)
