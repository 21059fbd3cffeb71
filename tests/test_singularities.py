"""Sections III and IV: Gamma (11), the curve C (12), the cusps (13)-(14), the bifurcation values.

Each function is checked against something other than its own formula: finite differences of
Phi, the discriminant of the cubic (9), numerically located stationary points and triple roots,
and cusps counted by brute force on sampled slices.
"""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from symmetric3rpr import Manipulator
from symmetric3rpr.cusps import bifurcation_values_grid, cusp_points, cusp_radii
from symmetric3rpr.singularities import cubic_discriminant, deltoid_rational, jacobian_phi
from symmetric3rpr.surfaces import cusp_half_lines, nu_section, s1_slice, s2_slice

from .conftest import geometries

GEOMETRIES = [
    Manipulator(1.0, 0.0, 1.0),  # the paper's example
    Manipulator(1.0, -0.7, 0.4),  # d < 0
    Manipulator(1.0, 1.6, 0.8),  # d > b
    Manipulator(2.0, 0.9, 0.05),  # small h
    Manipulator(0.7, 0.35, -1.3),  # h < 0, d = b/2
    Manipulator(1.3, 2.2, 2.5),
]


def phi_jacobian_fd(m, psi, r, eps=1e-6):
    """det dPhi/d(psi, r) by central finite differences of m.deltas."""
    dpsi = (m.deltas(psi + eps, r) - m.deltas(psi - eps, r)) / (2 * eps)
    dr = (m.deltas(psi, r + eps) - m.deltas(psi, r - eps)) / (2 * eps)
    return dpsi[..., 0] * dr[..., 1] - dpsi[..., 1] * dr[..., 0]


def discriminant(coef):
    return cubic_discriminant(*np.moveaxis(coef, -1, 0))


def test_cubic_discriminant_is_the_product_of_squared_root_differences():
    rng = np.random.default_rng(11)
    for coef in rng.normal(size=(50, 4)):
        r = np.roots(coef)
        expected = coef[0] ** 4 * np.prod([(r[i] - r[j]) ** 2 for i, j in ((0, 1), (0, 2), (1, 2))]).real
        assert cubic_discriminant(*coef) == pytest.approx(expected, rel=1e-8, abs=1e-10)


def real_root_count(m, delta):
    coef = m.cubic_coefficients(delta[..., 0], delta[..., 1])
    return np.array([np.sum(np.abs(np.roots(c).imag) < 1e-7) for c in coef.reshape(-1, 4)])


def stationary_parameters(m, n=20001):
    """Cusps of C found numerically: the parameters where |d/dpsi Phi(psi, r_Gamma(psi))| is a local minimum ~ 0."""
    psi = np.linspace(-np.pi / 2, np.pi / 2, n, endpoint=False)
    pts = m.deltas(psi, m.critical_r(psi))
    speed = np.linalg.norm(np.roll(pts, -1, axis=0) - np.roll(pts, 1, axis=0), axis=-1)
    idx = np.flatnonzero((speed < np.roll(speed, 1)) & (speed <= np.roll(speed, -1)))
    typical = np.median(speed)
    return psi[idx[speed[idx] < 0.05 * typical]]


# ------------------------------------------------------------------- Gamma
@pytest.mark.parametrize("m", GEOMETRIES, ids=repr)
def test_critical_r_is_where_phi_is_singular(m):
    psi = np.linspace(-np.pi / 2, np.pi / 2, 41)
    r = m.critical_r(psi)
    scale = np.max(np.abs(phi_jacobian_fd(m, psi, r + 1.0)))
    assert np.max(np.abs(phi_jacobian_fd(m, psi, r))) < 1e-6 * scale
    # det changes sign across Gamma
    assert np.all(phi_jacobian_fd(m, psi, r + 0.1) * phi_jacobian_fd(m, psi, r - 0.1) < 0)
    np.testing.assert_allclose(jacobian_phi(m, psi, r + 0.3), phi_jacobian_fd(m, psi, r + 0.3), rtol=1e-6)


@given(geometries(), st.floats(-10, 10))
def test_critical_r_odd_under_half_turn(m, psi):
    """Section III-A: r(psi + pi) = -r(psi)."""
    assert m.critical_r(psi + np.pi) == pytest.approx(-m.critical_r(psi), abs=1e-9)


# ---------------------------------------------------------------- curve C
@pytest.mark.parametrize("m", GEOMETRIES, ids=repr)
def test_deltoid_is_the_discriminant_locus(m):
    """Points of C annul the discriminant of (9); just inside C there are 3 real roots, just outside 1."""
    C = m.deltoid(301)
    assert C.shape == (301, 2)
    np.testing.assert_allclose(C[0], C[-1], atol=1e-12)
    coef = m.cubic_coefficients(C[:, 0], C[:, 1])
    scale = np.max(np.abs(coef), axis=-1) ** 4
    assert np.max(np.abs(discriminant(coef)) / scale) < 1e-9
    # offset along the normal, away from the cusps
    tangent = np.gradient(C, axis=0)
    normal = np.stack([-tangent[:, 1], tangent[:, 0]], -1)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    cusps = cusp_points(m)
    far = np.min(np.linalg.norm(C[:, None, :] - cusps[None], axis=-1), axis=1) > 0.1 * np.ptp(C, axis=0).max()
    eps = 1e-5 * np.ptp(C, axis=0).max()
    counts = np.stack([real_root_count(m, C[far] + eps * normal[far]),
                       real_root_count(m, C[far] - eps * normal[far])], -1)
    assert np.all(np.sort(counts, axis=-1) == [1, 3]), np.sort(counts, axis=-1)[~np.all(np.sort(counts, axis=-1) == [1, 3], axis=1)]


@pytest.mark.parametrize("m", GEOMETRIES, ids=repr)
def test_deltoid_matches_rational_parameterisation(m):
    psi = np.linspace(-1.4, 1.4, 57)
    np.testing.assert_allclose(m.deltas(psi, m.critical_r(psi)), deltoid_rational(m, np.tan(psi)), atol=1e-10)


def test_deltoid_samples_hit_cusps():
    m = GEOMETRIES[1]
    C = m.deltoid(301)
    for cusp in cusp_points(m):
        assert np.min(np.linalg.norm(C - cusp, axis=-1)) < 1e-12


def test_hypocycloid_of_the_example(example):
    """Section III-C: C is a hypocycloid with three cusps inscribed in the circle of centre (1/4, 1/4), radius sqrt(9/8)."""
    C = example.deltoid(3001)
    dist = np.linalg.norm(C - 0.25, axis=-1)
    R = np.sqrt(9 / 8)
    assert dist.max() == pytest.approx(R, rel=1e-9)
    assert dist.min() == pytest.approx(R / 3, rel=1e-5)  # a deltoid's arcs come to R/3 of the centre
    np.testing.assert_allclose(np.linalg.norm(cusp_points(example) - 0.25, axis=-1), R, rtol=1e-12)


# ------------------------------------------------------------------ cusps
@pytest.mark.parametrize("m", GEOMETRIES, ids=repr)
def test_cusp_angles_are_stationary_points(m):
    """Equation (14) against stationary points of the parameterisation located numerically."""
    angles = m.cusp_angles()
    assert angles.shape == (3,) and np.all(np.diff(angles) > 0)
    assert np.all((angles >= -np.pi / 2) & (angles < np.pi / 2))
    found = stationary_parameters(m)
    assert len(found) == 3
    d = np.abs(np.mod(found[:, None] - angles[None, :] + np.pi / 2, np.pi) - np.pi / 2)
    assert np.all(d.min(axis=1) < 1e-3)


@pytest.mark.parametrize("m", GEOMETRIES, ids=repr)
def test_cusps_are_triple_roots_of_the_cubic(m):
    """At a cusp of C the cubic (9) has a triple root t = tan(psi_cusp) (homogeneous form)."""
    for psi, delta in zip(m.cusp_angles(), cusp_points(m), strict=True):
        a3, a2, a1, a0 = m.cubic_coefficients(*delta)
        c, s = np.cos(psi), np.sin(psi)
        # P(c, s) = a0 c^3 + a1 c^2 s + a2 c s^2 + a3 s^3 has (s cos - c sin)^3 as a factor:
        # check P and its first two derivatives along the circle vanish at psi.
        def P(x, a3=a3, a2=a2, a1=a1, a0=a0):
            cx, sx = np.cos(x), np.sin(x)
            return a0 * cx**3 + a1 * cx**2 * sx + a2 * cx * sx**2 + a3 * sx**3
        h = 1e-3
        vals = [P(psi), (P(psi + h) - P(psi - h)) / (2 * h), (P(psi + h) - 2 * P(psi) + P(psi - h)) / h**2]
        third = (P(psi + 2 * h) - 2 * P(psi + h) + 2 * P(psi - h) - P(psi - 2 * h)) / (2 * h**3)
        assert abs(vals[0]) < 1e-12 * (1 + abs(third))
        assert abs(vals[1]) < 1e-6 * (1 + abs(third))
        assert abs(vals[2]) < 1e-4 * (1 + abs(third))
        assert abs(third) > 1e-3
        del c, s


def test_cusp_angles_of_the_example(example):
    np.testing.assert_allclose(example.cusp_angles(), [-5 * np.pi / 12, -np.pi / 12, np.pi / 4], atol=1e-14)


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


def test_cusp_half_lines_start_at_bifurcation_values(example):
    lines = cusp_half_lines(example, np.linspace(0, 2, 5))
    assert lines.shape == (3, 5, 3)
    np.testing.assert_allclose(np.sort(lines[:, 0, 0]), example.bifurcation_values(), atol=1e-12)
    # parallel to (1, 1, 1)
    step = np.diff(lines, axis=1)
    np.testing.assert_allclose(step[..., 0], step[..., 1], atol=1e-12)
    np.testing.assert_allclose(step[..., 0], step[..., 2], atol=1e-12)


def test_bifurcation_grid_matches_the_scalar_function():
    d = np.array([-0.5, 0.0, 0.3, 1.0, 1.4])
    h = np.array([0.4, 1.0, 0.7, 1.9, 0.25])
    grid = bifurcation_values_grid(1.0, d, h)
    for k in range(len(d)):
        np.testing.assert_allclose(grid[k], Manipulator(1.0, d[k], h[k]).bifurcation_values())
    np.testing.assert_allclose(bifurcation_values_grid(1.0, 0.0, 1.0), [1 / 8, 1 / 8, 2])
    with pytest.raises(ValueError, match="h"):
        bifurcation_values_grid(1.0, 0.0, 0.0)


# ----------------------------------------------------------- the surfaces
@pytest.mark.parametrize("m", GEOMETRIES[:3], ids=repr)
def test_slices_are_singular(m):
    """Points of the S1 and S2 slices are images of singular poses: det J = 0 at some DK solution."""
    for c in (1.0, 4.0):
        for curve in (s1_slice(m, c, 61), s2_slice(m, c, 61)):
            curve = curve[~np.isnan(curve[:, 0])]
            rho = np.column_stack([np.full(len(curve), c), curve])
            sols = m.direct_kinematics(rho)
            det = np.abs(m.jacobian_determinant(np.nan_to_num(sols[..., 0]), np.nan_to_num(sols[..., 1]),
                                                np.nan_to_num(sols[..., 2])))
            det = np.where(np.isnan(sols[..., 0]), np.inf, det)
            assert np.all(np.min(det, axis=-1) < 1e-5 * (1 + c) ** 2)


def test_nu_section_points_are_singular(example):
    sec = nu_section(example, 8.0, 201)
    for curve in (sec.s1, sec.s2):
        pts = curve[~np.isnan(curve[:, 0])]
        rho1 = (8.0 - 4 * pts.sum(axis=-1)) / 3
        rho = np.maximum(np.column_stack([rho1, rho1 + 4 * pts[:, 0], rho1 + 4 * pts[:, 1]]), 0.0)
        assert np.allclose(rho.sum(axis=-1), 8.0)
        sols = example.direct_kinematics(rho)
        # distance of the nearest solution to Sigma_2 (g = 0) or Sigma_1 (r = r_Gamma(psi))
        off = np.minimum(np.abs(sols[..., 2]), np.abs(sols[..., 1] - example.critical_r(np.nan_to_num(sols[..., 0]))))
        assert np.all(np.nanmin(off, axis=-1) < 1e-6)


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda m: m.cusp_count(-1.0), "rho1_sq must be nonnegative"),
        (lambda m: m.cusp_count(np.nan), "rho1_sq must be finite"),
        (lambda m: s1_slice(m, -0.5), "rho1_sq must be nonnegative"),
        (lambda m: s2_slice(m, np.inf), "rho1_sq must be finite"),
        (lambda m: nu_section(m, -2.0), "nu must be nonnegative"),
        (lambda m: m.critical_r(np.nan), "psi must be finite"),
        (lambda m: m.deltoid(2), "n must be an integer >= 4"),
    ],
)
def test_bad_input(example, call, match):
    with pytest.raises(ValueError, match=match):
        call(example)
