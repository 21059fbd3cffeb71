"""The planar arrangement of parametrised curves (symmetric3rpr._arrangement), on curves whose
faces are known in closed form: circles that cross (a lens and two crescents), nested circles
(a hole), and lenses thinner than the polylines' own error."""

import mpmath
import numpy as np
import pytest

from symmetric3rpr._arrangement import (
    PARAM_TOL,
    Branch,
    arrangement,
    distinct_values,
    face_point,
    point_in_polygon,
    segment_table,
    wrap_into,
)
from symmetric3rpr._cell_curves import with_domain


def _circle(cx, cy, radius):
    def func(s):
        s = np.asarray(s, dtype=float)
        return np.stack([cx + radius * np.cos(s), cy + radius * np.sin(s)], axis=-1)

    return Branch("S2", func, 0.0, 2 * np.pi, True)


def _two_circles(distance, r1=1.0, r2=1.0):
    """Circles centred at (0, 0) and (distance, 0), their two crossings given exactly."""
    x = (distance**2 + r1**2 - r2**2) / (2 * distance)
    a1, a2 = np.arccos(x / r1), np.arccos((x - distance) / r2)
    y = r1 * np.sin(a1)
    crossings = [
        ((0, a1), (1, a2), np.array([x, y])),
        ((0, 2 * np.pi - a1), (1, 2 * np.pi - a2), np.array([x, -y])),
    ]
    return [_circle(0, 0, r1), _circle(distance, 0, r2)], ([], crossings)


def _lens_area(d, r1=1.0, r2=1.0):
    """Area of the intersection of two discs (closed form)."""
    part1 = r1**2 * np.arccos((d * d + r1 * r1 - r2 * r2) / (2 * d * r1))
    part2 = r2**2 * np.arccos((d * d + r2 * r2 - r1 * r1) / (2 * d * r2))
    return part1 + part2 - 0.5 * np.sqrt((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2))


def _in_disc(points, cx, radius):
    return np.hypot(points[..., 0] - cx, points[..., 1]) < radius


def _faces_and_points(branches, exact):
    edges, faces, _, _ = arrangement(branches, [[0, 0], [1, 1]], exact)
    segments = segment_table(edges)
    everywhere = lambda q: np.ones(len(q), dtype=bool)  # noqa: E731
    points = [face_point(f["halfedges"], edges, segments, everywhere) for f in faces]
    return faces, points


@pytest.mark.parametrize(
    "distance, r1, r2",
    [(1.0, 1.0, 1.0), (1.7, 1.0, 1.0), (0.3, 1.0, 1.0), (1.5, 1.0, 0.8), (1.999, 1.0, 1.0), (0.2, 1.0, 0.85)],
)
def test_two_crossing_circles_make_a_lens_and_two_crescents(distance, r1, r2):
    """Areas to 1e-11 (absolute; the circles have areas about 3) against the closed form; each
    face's point in the right discs."""
    faces, points = _faces_and_points(*_two_circles(distance, r1, r2))
    lens = _lens_area(distance, r1, r2)
    assert len(faces) == 4 and faces[-1]["outer"] is None  # three bounded faces, the unbounded one last
    bounded = sorted(f["area"] for f in faces[:-1])
    np.testing.assert_allclose(
        bounded, sorted([lens, np.pi * r1**2 - lens, np.pi * r2**2 - lens]), rtol=0, atol=1e-11
    )
    # each face's point lies where its area says: the lens in both discs, a crescent in one, outside in none
    for face, point in zip(faces, points, strict=True):
        inside = (_in_disc(point, 0.0, r1), _in_disc(point, distance, r2))
        if face["outer"] is None:
            assert inside == (False, False)
        elif face["area"] == pytest.approx(lens, abs=1e-11):
            assert inside == (True, True)
        else:
            assert sum(inside) == 1
            area = np.pi * (r1**2 if inside[0] else r2**2) - lens
            assert face["area"] == pytest.approx(area, abs=1e-11)


@pytest.mark.parametrize("gap", [1e-2, 1e-5, 1e-8])
def test_a_lens_thinner_than_the_polylines_is_found_and_measured(gap):
    """Two unit circles 2 - gap apart: the lens is about sqrt(gap) long and gap wide, far below
    the polylines' chord error (about 1e-4) for small gaps; its area and a point inside it
    are still right."""
    distance = 2.0 - gap
    faces, points = _faces_and_points(*_two_circles(distance))
    lens = _lens_area(distance)
    areas = [f["area"] for f in faces[:-1]]
    k = int(np.argmin(areas))
    assert areas[k] == pytest.approx(lens, rel=1e-6)
    assert _in_disc(points[k], 0.0, 1.0) and _in_disc(points[k], distance, 1.0)


def test_nested_circles_make_an_annulus_with_a_hole():
    """A circle inside another, no crossing: an annulus (with the inner one as its hole), a disc."""
    branches = [_circle(0, 0, 1.0), _circle(0.2, 0.1, 0.5)]
    faces, points = _faces_and_points(branches, ([], []))
    assert len(faces) == 3
    areas = sorted(f["area"] for f in faces[:-1])
    np.testing.assert_allclose(areas, [np.pi * 0.25, np.pi * (1 - 0.25)], rtol=1e-9)
    annulus = next(i for i, f in enumerate(faces[:-1]) if len(f["holes"]) == 1)
    point = points[annulus]
    assert np.hypot(*point) < 1.0 and np.hypot(point[0] - 0.2, point[1] - 0.1) > 0.5


def test_wrap_distinct_and_point_in_polygon():
    """The small helpers the cells use: parameters of a closed curve wrapped into its range,
    values within PARAM_TOL merged, and the crossing-number test against a square."""
    assert np.allclose(wrap_into(1.0, 2.0, [1.0, 3.0, 0.5, -3.5]), [1.0, 1.0, 2.5, 2.5])
    assert distinct_values([0.3, 0.1, 0.3 + PARAM_TOL / 2, 0.2]) == (0.1, 0.2, 0.3)
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    assert list(point_in_polygon(np.array([[0.5, 0.5], [1.5, 0.5], [0.5, -0.1]]), square)) == [
        True,
        False,
        False,
    ]


@pytest.mark.parametrize("distance", [0.0, 0.5])
def test_with_domain_cuts_a_circle_by_the_quadrant(distance):
    """A circle of radius 1 centred at (distance, distance), cut by the quadrant x, y >= 0: the
    window (the box widened by 0.2) clipped to the quadrant, the circle's crossings with the
    axes found, and the faces inside have the areas of the closed form (the part of the disc
    in the quadrant; the rest of the clipped window)."""
    branches = [_circle(distance, distance, 1.0)]
    planes = [((1.0, 0.0), 0.0), ((0.0, 1.0), 0.0)]
    out, exact, polygon = with_domain(branches, ([], []), planes, [[0, 0], [1, 1]])
    assert [b.surface for b in out[1:]].count("boundary") == 2 and len(out) == 5
    lo, hi = distance - 1.2, distance + 1.2
    assert np.allclose(polygon.min(0), [max(lo, 0), max(lo, 0)]) and np.allclose(polygon.max(0), [hi, hi])
    edges, faces, face_of, _ = arrangement(out, polygon, exact)
    domain = [e for e, edge in enumerate(edges) if edge[3] in ("boundary", "window")]
    outside = {len(faces) - 1} | {face_of[2 * e + 1] for e in domain}
    inside = sorted(f["area"] for k, f in enumerate(faces) if k not in outside)
    # the disc's part in the quadrant: a circle centred at (t, t) cut by both axes
    t = distance
    xs = np.linspace(0, t + 1, 200001)
    top = t + np.sqrt(np.clip(1 - (xs - t) ** 2, 0, None))
    bottom = np.maximum(t - np.sqrt(np.clip(1 - (xs - t) ** 2, 0, None)), 0)
    disc = float(np.sum(np.where(top > bottom, top - bottom, 0)[:-1] * np.diff(xs)))
    square = (hi - max(lo, 0)) ** 2
    assert inside == pytest.approx(sorted([disc, square - disc]), rel=1e-4)


def _precise_circle(cx, r, knots):
    """A circle with its mpmath version (the ``precise`` attribute of its function)."""
    branch = _circle(cx, 0.0, r)

    def precise(s):
        s = mpmath.mpf(s)
        return mpmath.mpf(cx) + mpmath.mpf(r) * mpmath.cos(s), mpmath.mpf(r) * mpmath.sin(s)

    branch.func.precise = precise
    return Branch("S2", branch.func, -np.pi, np.pi, True, tuple(knots))


@pytest.mark.parametrize("x", [0.0, 1e3])
@pytest.mark.parametrize("k", [20, 26, 30])
def test_circles_tangent_at_a_vertex_are_ordered_by_their_curvature(x, k):
    """Circles of radii 1 and 1 - 2^-k tangent inside at (x + 1, 0) (exact in floats), with knots
    1e-4 from the vertex so that the half-edges there are short: three faces, the crescent of area
    pi (1 - r^2) and the inner disc, in the right order. Where double precision cannot order the
    half-edges they are ordered in mpmath at equal distances from the vertex (at equal parameters,
    as first written, the crescent came out of negative area for k = 26 and 30 at x = 0)."""
    eps = 2.0**-k
    branches = [_precise_circle(x, 1.0, (-1e-4, 1e-4)), _precise_circle(x + eps, 1.0 - eps, (-1e-4, 1e-4))]
    exact = ([], [((0, 0.0), (1, 0.0), np.array([x + 1.0, 0.0]))])
    _, faces, _, _ = arrangement(branches, [[0, 0], [1, 1]], exact)
    bounded = sorted(f["area"] for f in faces if f["outer"] is not None)
    r2 = (1.0 - eps) ** 2
    want = [np.pi * (1.0 - r2), np.pi * r2]
    assert len(faces) == 3
    rounding = 16 * np.finfo(float).eps * (1.0 + x) ** 2  # Green's theorem about coordinates of 1 + x
    np.testing.assert_allclose(bounded, want, rtol=1e-9, atol=rounding)
