"""Equations (1)-(3): the glide reflection and the rigid motion."""

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from symmetric3rpr import Manipulator, canonical_pose, from_rigid_motion, to_rigid_motion, wrap_psi
from symmetric3rpr.coordinates import (
    g_squared_from_nu,
    g_squared_from_nu_unchecked,
    g_squared_from_rho1_sq,
    joint_from_nu_delta,
    nu_delta_from_joint,
    nu_from_rho1_sq,
    rho1_sq_from_nu,
)

from .conftest import geometries, pose_distance, poses  # noqa: F401


def rotation(phi):
    return np.array([[np.cos(phi), -np.sin(phi)], [np.sin(phi), np.cos(phi)]])


@given(poses())
def test_round_trip(pose):
    psi, r, g = pose
    back = np.array(from_rigid_motion(*to_rigid_motion(psi, r, g)))
    # equal, or (at psi within rounding of pi/2) its other representative (psi - pi, -r, -g)
    assert pose_distance(back, np.array([psi, r, g])) < 1e-12


@given(st.floats(0, 2 * np.pi, exclude_max=True), st.floats(-5, 5), st.floats(-5, 5))
def test_round_trip_from_rigid(phi, x, y):
    psi, r, g = from_rigid_motion(phi, x, y)
    assert -np.pi / 2 <= psi < np.pi / 2
    phi2, x2, y2 = to_rigid_motion(psi, r, g)
    assert abs(np.mod(phi2 - phi + np.pi, 2 * np.pi) - np.pi) < 1e-12
    np.testing.assert_allclose((x2, y2), (x, y), atol=1e-12)


@given(poses())
@example((1.5707963267948963, 0.0, 1.0))  # the float below pi/2 (issue 14: (r, g) flipped for the wrong turn)
def test_identification(pose):
    """(psi, r, g) and (psi + pi, -r, -g) are the same rigid motion."""
    psi, r, g = pose
    a = np.array(to_rigid_motion(psi, r, g))
    b = np.array(to_rigid_motion(psi + np.pi, -r, -g))
    assert abs(np.mod(a[0] - b[0] + np.pi, 2 * np.pi) - np.pi) < 1e-12
    np.testing.assert_allclose(a[1:], b[1:], atol=1e-12)
    for turns in (1, 3, -1):
        c = np.array(canonical_pose(psi + turns * np.pi, -r, -g))
        assert -np.pi / 2 <= c[0] < np.pi / 2
        # the same pose (or, within rounding of psi = pi/2, its other representative)
        assert pose_distance(c, np.array([psi, r, g])) < 1e-11


@given(geometries(), poses())
def test_rigid_motion_carries_platform(m, pose):
    """The rigid motion (phi, x, y) applied to the platform's own coordinates gives S(A_i)."""
    phi, x, y = to_rigid_motion(*pose)
    by_rigid = m.platform_local @ rotation(phi).T + np.array([x, y])
    np.testing.assert_allclose(m.platform(*pose), by_rigid, atol=1e-12)


@given(geometries(), poses())
def test_glide_reflection_geometry(m, pose):
    """B_i = S(A_i): the midpoint of A_i B_i lies on Delta and A_iB_i = 2 dist(A_i, Delta) n + 2g u."""
    psi, r, g = pose
    A, B = m.base, m.platform(*pose)
    n = np.array([np.cos(psi), np.sin(psi)])
    u = np.array([-np.sin(psi), np.cos(psi)])
    mid = (A + B) / 2
    np.testing.assert_allclose(mid @ n, r, atol=1e-12)
    np.testing.assert_allclose((B - A) @ u, 2 * g, atol=1e-12)

    # The platform is congruent to the base by an indirect isometry: same side lengths, opposite orientation.
    def area(P):
        (u1, u2), (v1, v2) = P[1] - P[0], P[2] - P[0]
        return u1 * v2 - u2 * v1

    assert area(B) == pytest.approx(-area(A), abs=1e-12)


def test_wrap_psi_interval():
    x = np.array([-np.pi / 2, np.pi / 2, 3 * np.pi / 2, -7.0, 1e3, np.nextafter(np.pi / 2, 0)])
    w = wrap_psi(x)
    assert np.all(w >= -np.pi / 2) and np.all(w < np.pi / 2)
    assert w[1] == pytest.approx(-np.pi / 2)


def test_psi_half_open_at_minus_half_pi():
    psi, r, g = from_rigid_motion(0.0, 1.0, 2.0)  # phi = 0 -> psi = -pi/2
    assert psi == pytest.approx(-np.pi / 2)
    assert to_rigid_motion(psi, r, g)[0] == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("bad", [np.nan, np.inf, "x"])
def test_bad_coordinates(bad):
    with pytest.raises((ValueError, TypeError), match="psi"):
        to_rigid_motion(bad, 0.0, 0.0)
    with pytest.raises((ValueError, TypeError), match="phi"):
        from_rigid_motion(bad, 0.0, 0.0)


def test_broadcasting():
    psi = np.linspace(-1, 1, 5)[:, None]
    phi, x, y = to_rigid_motion(psi, np.array([0.1, 0.2, 0.3]), 0.5)
    assert phi.shape == x.shape == y.shape == (5, 3)
    assert Manipulator(1, 0, 1).leg_lengths_squared(psi, np.array([0.1, 0.2, 0.3]), 0.5).shape == (5, 3, 3)


# ------------------------------------------------------- joint-space coordinates
@given(geometries(), poses())
def test_joint_space_coordinates_against_the_leg_lengths(m, pose):
    """nu, delta and g^2 of a pose from its leg lengths (4)-(6) and its (delta2, delta3) (7)-(8)."""
    psi, r, g = pose
    rho_sq = m.leg_lengths_squared(psi, r, g)
    delta = m.deltas(psi, r)
    nu = rho_sq[0] + rho_sq[1] + rho_sq[2]
    scale = 1.0 + nu
    assert nu_from_rho1_sq(rho_sq[0], delta) == pytest.approx(nu, abs=1e-12 * scale)
    assert rho1_sq_from_nu(nu, delta) == pytest.approx(rho_sq[0], abs=1e-12 * scale)
    assert g_squared_from_nu(nu, delta, r) == pytest.approx(g * g, abs=1e-12 * scale)
    assert g_squared_from_rho1_sq(rho_sq[0], r) == pytest.approx(g * g, abs=1e-12 * scale)
    got_nu, got_delta = nu_delta_from_joint(rho_sq)
    assert got_nu == pytest.approx(nu, abs=1e-12 * scale)
    np.testing.assert_allclose(got_delta, delta, atol=1e-12 * scale)
    np.testing.assert_allclose(joint_from_nu_delta(nu, delta), rho_sq, atol=1e-12 * scale)


def test_joint_space_coordinates_vectorised():
    rng = np.random.default_rng(0)
    rho_sq = rng.uniform(0, 5, (4, 7, 3))
    nu, delta = nu_delta_from_joint(rho_sq)
    assert nu.shape == (4, 7) and delta.shape == (4, 7, 2)
    np.testing.assert_allclose(joint_from_nu_delta(nu, delta), rho_sq, rtol=1e-12, atol=1e-12)
    # a scalar level with many points of the plane broadcasts
    assert joint_from_nu_delta(8.0, delta).shape == (4, 7, 3)


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: nu_from_rho1_sq(1.0, [0.1, 0.2, 0.3]), "delta must have shape"),
        (lambda: rho1_sq_from_nu(np.nan, [0.1, 0.2]), "nu must be finite"),
        (lambda: g_squared_from_nu(8.0, [0.1, 0.2], "r"), "r must be a real number"),
        (lambda: nu_delta_from_joint([1.0, 2.0]), "rho_sq must have shape"),
    ],
)
def test_joint_space_coordinates_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()


def test_g_squared_from_nu_unchecked_is_g_squared_from_nu():
    rng = np.random.default_rng(19)
    nu, delta, r = rng.uniform(0, 20, 50), rng.uniform(-3, 3, (50, 2)), rng.uniform(-2, 2, 50)
    # by hand: rho1^2 = (nu - 4 (delta2 + delta3)) / 3, g^2 = rho1^2 / 4 - r^2
    expected = (nu - 4.0 * delta.sum(-1)) / 12.0 - r * r
    got = g_squared_from_nu_unchecked(nu, delta.sum(-1), r)
    np.testing.assert_allclose(got, expected, rtol=1e-13, atol=1e-13)
    np.testing.assert_array_equal(got, g_squared_from_nu(nu, delta, r))
