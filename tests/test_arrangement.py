"""The planar arrangement of parametrised curves (symmetric3rpr._arrangement), on curves whose
faces are known in closed form: circles that cross, that nest, and thin lenses."""

import numpy as np
import pytest

from symmetric3rpr._arrangement import _arrangement, _Branch


def _circle(cx, cy, radius, knots=()):
    def func(s):
        s = np.asarray(s, dtype=float)
        return np.stack([cx + radius * np.cos(s), cy + radius * np.sin(s)], axis=-1)

    return _Branch("S2", func, 0.0, 2 * np.pi, True, tuple(knots))


def _two_circles(distance, r1=1.0, r2=1.0):
    """Circles centred at (0, 0) and (distance, 0), their crossings given exactly."""
    x = (distance**2 + r1**2 - r2**2) / (2 * distance)
    a1 = np.arccos(x / r1)
    a2 = np.arccos((x - distance) / r2)
    p = np.array([x, r1 * np.sin(a1)])
    q = np.array([x, -r1 * np.sin(a1)])
    crossings = [((0, a1), (1, a2), p), ((0, 2 * np.pi - a1), (1, 2 * np.pi - a2), q)]
    return [_circle(0, 0, r1), _circle(distance, 0, r2)], ([], crossings)


def _lens_area(distance, r1=1.0, r2=1.0):
    d = distance
    part1 = r1**2 * np.arccos((d * d + r1 * r1 - r2 * r2) / (2 * d * r1))
    part2 = r2**2 * np.arccos((d * d + r2 * r2 - r1 * r1) / (2 * d * r2))
    return part1 + part2 - 0.5 * np.sqrt((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2))


def _face_areas(edges, faces, window):
    """Bounded face areas from the module's faces (sorted)."""
    from symmetric3rpr._arrangement import _shoelace

    return sorted(_shoelace(f["outer"]) + sum(_shoelace(h) for h in f["holes"]) for f in faces if f["outer"] is not None)


@pytest.mark.parametrize("distance", [1.0, 1.7, 0.3])
def test_two_crossing_circles_make_a_lens_and_two_crescents(distance):
    branches, exact = _two_circles(distance)
    edges, faces, face_of, window = _arrangement(branches, [], [[0, 0], [1, 1]], exact)
    lens = _lens_area(distance)
    expected = sorted([lens, np.pi - lens, np.pi - lens])
    assert len(faces) == 4  # three bounded, one unbounded
    np.testing.assert_allclose(_face_areas(edges, faces, window), expected, rtol=1e-3)
