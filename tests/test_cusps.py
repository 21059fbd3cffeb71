"""Section IV: the lines of cusps, the bifurcation values (Figure 7), the cusps of slices and sections.

Checked against cusps counted by brute force on sampled slices of S1, the numbers of the paper,
and the direct kinematics (a cusp of C is a triple root of the cubic (9)).
"""

import numpy as np
import pytest

from symmetric3rpr import Manipulator
from symmetric3rpr import cusps as cu
from symmetric3rpr.cusps import bifurcation_values_grid, cusp_points, cusp_radii
from symmetric3rpr.surfaces import cusp_half_lines, s1_slice

from .conftest import GEOMETRIES


def count_slice_cusps(m, c, n=40001):
    """Brute force: sample the slice of S1 at rho1^2 = c and count the points where the curve turns back."""
    pts = s1_slice(m, c, n)[:-1]  # closed curve: drop the repeated first point
    seg = np.roll(pts, -1, axis=0) - pts
    u, v = seg, np.roll(seg, -1, axis=0)
    cos_turn = np.sum(u * v, axis=-1) / (np.linalg.norm(u, axis=-1) * np.linalg.norm(v, axis=-1))
    return int(np.sum(cos_turn < -0.5))


@pytest.mark.parametrize("m", GEOMETRIES, ids=repr)
def test_bifurcation_values_by_brute_force(m):
    beta = m.bifurcation_values()
    assert beta.shape == (3,) and np.all(np.diff(beta) >= 0) and beta[0] >= 0
    np.testing.assert_allclose(np.sort(4 * cusp_radii(m) ** 2), beta)
    # levels between and around the bifurcation values
    edges = np.concatenate([[0.0], beta, [beta[-1] * 1.5 + 1.0]])
    for lo, hi in zip(edges[:-1], edges[1:], strict=True):
        if hi - lo < 1e-6:
            continue
        c = 0.5 * (lo + hi)
        assert count_slice_cusps(m, c) == m.cusp_count(c)


def test_example_slices_of_figures_5_and_6(example):
    """Report: b = h = 1, d = 0 has beta = (1/8, 1/8, 2); slices rho1^2 = 1 and 4 have 2 and 3 cusps."""
    np.testing.assert_allclose(example.bifurcation_values(), [0.125, 0.125, 2.0], atol=1e-12)
    assert example.cusp_count(1.0) == count_slice_cusps(example, 1.0) == 2
    assert example.cusp_count(4.0) == count_slice_cusps(example, 4.0) == 3
    assert example.cusp_count(0.1) == 0
    np.testing.assert_array_equal(example.cusp_count(np.array([0.1, 1.0, 4.0])), [0, 2, 3])


def test_bifurcation_grid_matches_the_scalar_function():
    d = np.array([-0.5, 0.0, 0.3, 1.0, 1.4])
    h = np.array([0.4, 1.0, 0.7, 1.9, 0.25])
    grid = bifurcation_values_grid(1.0, d, h)
    for k in range(len(d)):
        np.testing.assert_allclose(grid[k], Manipulator(1.0, d[k], h[k]).bifurcation_values())
    np.testing.assert_allclose(bifurcation_values_grid(1.0, 0.0, 1.0), [1 / 8, 1 / 8, 2])
    with pytest.raises(ValueError, match="h"):
        bifurcation_values_grid(1.0, 0.0, 0.0)


@pytest.mark.parametrize("m", GEOMETRIES, ids=repr)
def test_slice_cusps_are_cusps_of_the_slice(m):
    """Count against cusp_count, rho1^2 = c, and each point over a cusp of C: a triple root of (9)."""
    beta = m.bifurcation_values()
    for c in (0.5 * beta[0], 0.5 * (beta[0] + beta[1]), 0.5 * (beta[1] + beta[2]), 1.5 * beta[2] + 0.5):
        pts = cu.slice_cusps(m, c)
        assert pts.shape == (m.cusp_count(c), 3)
        np.testing.assert_allclose(pts[:, 0], c, rtol=1e-12)
        # over a cusp of C (a triple root of (9), tested in test_singularities), on the slice, and
        # its half-line: rho1^2 = 4 (r_cusp^2 + g^2) with g > 0, so rho1^2 > 4 r_cusp^2
        for rho in pts:
            delta = (rho[1:] - rho[0]) / 4
            k = int(np.argmin(np.linalg.norm(cusp_points(m) - delta, axis=-1)))
            np.testing.assert_allclose(delta, cusp_points(m)[k], atol=1e-9 * (1 + c))
            assert c > 4 * cusp_radii(m)[k] ** 2


def test_slice_cusps_of_figures_5_and_6(example):
    """Brute force: the cusps of the sampled slice of S1 (where the curve turns back) are the points found."""
    for c, k in ((1.0, 2), (4.0, 3)):
        pts = cu.slice_cusps(example, c)
        assert len(pts) == k == count_slice_cusps(example, c)
        curve = s1_slice(example, c, 40001)
        for p in pts:
            assert np.nanmin(np.linalg.norm(curve - p[1:], axis=-1)) < 1e-3


@pytest.mark.parametrize("m", GEOMETRIES, ids=repr)
def test_section_cusps_by_the_half_lines(m):
    """Cusp i is in the section nu = k exactly when its half-line of cusps reaches that level."""
    lines = cusp_half_lines(m, np.linspace(0.0, 5.0, 2))  # (3, 2, 3): origin and another point
    nu_origin = lines[:, 0].sum(axis=-1)  # nu grows along the half-line (direction (1, 1, 1))
    for k in np.concatenate([nu_origin - 1e-6, nu_origin + 1e-6, [0.0, 50.0]]):
        np.testing.assert_array_equal(cu.section_cusps(m, k), nu_origin <= k)
    assert cu.section_cusps(m, np.array([0.0, 50.0])).shape == (2, 3)


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda m: m.cusp_count(-1.0), "rho1_sq must be nonnegative"),
        (lambda m: m.cusp_count(np.nan), "rho1_sq must be finite"),
        (lambda m: cu.slice_cusps(m, -1.0), "rho1_sq must be nonnegative"),
        (lambda m: cu.slice_cusps(m, [1.0, 2.0]), "rho1_sq must be a scalar"),
        (lambda m: cu.section_cusps(m, np.nan), "nu must be finite"),
    ],
)
def test_bad_input(example, call, match):
    with pytest.raises(ValueError, match=match):
        call(example)
