"""The planar arrangement of parametrised curves (symmetric3rpr._arrangement), on curves whose
faces are known in closed form: circles that cross (a lens and two crescents), nested circles
(a hole), and lenses thinner than the polylines' own error."""

import numpy as np
import pytest

from symmetric3rpr._arrangement import _arrangement, _Branch, _face_point, _segment_table


def _circle(cx, cy, radius):
    def func(s):
        s = np.asarray(s, dtype=float)
        return np.stack([cx + radius * np.cos(s), cy + radius * np.sin(s)], axis=-1)

    return _Branch("S2", func, 0.0, 2 * np.pi, True)


def _two_circles(distance, r1=1.0, r2=1.0):
    """Circles centred at (0, 0) and (distance, 0), their two crossings given exactly."""
    x = (distance**2 + r1**2 - r2**2) / (2 * distance)
    a1, a2 = np.arccos(x / r1), np.arccos((x - distance) / r2)
    y = r1 * np.sin(a1)
    crossings = [((0, a1), (1, a2), np.array([x, y])), ((0, 2 * np.pi - a1), (1, 2 * np.pi - a2), np.array([x, -y]))]
    return [_circle(0, 0, r1), _circle(distance, 0, r2)], ([], crossings)


def _lens_area(d, r1=1.0, r2=1.0):
    """Area of the intersection of two discs (closed form)."""
    part1 = r1**2 * np.arccos((d * d + r1 * r1 - r2 * r2) / (2 * d * r1))
    part2 = r2**2 * np.arccos((d * d + r2 * r2 - r1 * r1) / (2 * d * r2))
    return part1 + part2 - 0.5 * np.sqrt((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2))


def _in_disc(points, cx, radius):
    return np.hypot(points[..., 0] - cx, points[..., 1]) < radius


def _faces_and_points(branches, exact):
    edges, faces, _, _ = _arrangement(branches, [[0, 0], [1, 1]], exact)
    segments = _segment_table(edges)
    everywhere = lambda q: np.ones(len(q), dtype=bool)  # noqa: E731
    points = [_face_point(f["halfedges"], edges, segments, everywhere) for f in faces]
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
    np.testing.assert_allclose(bounded, sorted([lens, np.pi * r1**2 - lens, np.pi * r2**2 - lens]), rtol=0, atol=1e-11)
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
