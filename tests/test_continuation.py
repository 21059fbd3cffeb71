"""symmetric3rpr.continuation: the pose continued along a polyline of the (delta2, delta3) plane,
checked against the direct kinematics (the cubic (9), an independent solve) and equations (7)-(8)."""

import math

import numpy as np
import pytest

from symmetric3rpr import Manipulator, canonical_pose, paper_example
from symmetric3rpr import continuation as ct
from symmetric3rpr.assembly_modes import inside_deltoid
from symmetric3rpr.coordinates import g_squared_from_nu, joint_from_nu_delta
from symmetric3rpr.singularities import critical_r, deltoid_center

from .conftest import pose_distance

GEOMETRIES = [(1.0, 0.0, 1.0), (1.0, -0.6, 0.9), (2.0, 0.7, 0.3), (0.5, 0.2, 3.0)]


def level_for(m, delta, r, g_min):
    """A level nu at which g >= g_min at every (delta, r) given (nu of rho1^2 = 4 (r^2 + g_min^2))."""
    delta, r = np.atleast_2d(delta), np.atleast_1d(r)
    return float(np.max(12.0 * (r * r + g_min * g_min) + 4.0 * delta.sum(axis=-1)))


def solutions_at(m, nu, delta):
    """The real solutions (psi, r, g) of the direct kinematics at level nu and delta (NaN rows dropped)."""
    sols = m.direct_kinematics(joint_from_nu_delta(nu, np.asarray(delta)))
    return sols[np.all(np.isfinite(sols), axis=-1)]


def start_off_gamma(m, psi):
    """A pose (psi, r) well off Gamma: r one plan scale above r_Gamma(psi)."""
    return psi, float(critical_r(m, psi)) + max(m.b, abs(m.d), abs(m.h))


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("psi0", [-1.2, 0.3, 1.0])
def test_lands_on_a_direct_kinematics_solution_of_the_end_point(geometry, psi0):
    m = Manipulator(*geometry)
    scale = max(m.b, abs(m.d), abs(m.h))
    psi, r = start_off_gamma(m, psi0)
    a = m.deltas(psi, r)
    b = a + np.array([0.3, -0.2]) * scale**2
    waypoints = np.array([a, 0.5 * (a + b) + [0.1 * scale**2, 0.0], b])
    max_step = 0.01 * scale
    delta, psis, rs = ct.continue_poses(m, waypoints, psi, r, max_step, scale)
    # every sample solves (7)-(8) at its point, to rounding of the terms a_i^2, 2 a_i r
    size = (1.0 + np.abs(rs)) * scale + scale**2
    assert np.all(np.abs(m.deltas(psis, rs) - delta) <= 1e-12 * size[:, None])
    # the corners are samples (a + 1 * (b - a), to rounding), the steps are bounded, the side of Gamma kept
    for w in waypoints:
        assert np.min(np.max(np.abs(delta - w), axis=-1)) <= 4e-16 * (1.0 + np.max(np.abs(waypoints)))
    assert np.all(np.abs(np.diff(rs)) <= max_step * (1 + 1e-12))
    assert np.all(np.abs(np.diff(psis)) * scale <= max_step * (1 + 1e-12))
    assert np.all(rs > critical_r(m, psis))
    # the end is one of the solutions of the direct kinematics at b (at a level where g > 0)
    nu = level_for(m, delta, rs, scale)
    g = math.sqrt(float(g_squared_from_nu(nu, b, rs[-1])))
    end = np.array(canonical_pose(psis[-1], rs[-1], g))
    dist = pose_distance(solutions_at(m, nu, b), end)
    assert dist.min() <= 1e-9 * scale


def test_newton_converges_quadratically():
    m = paper_example()
    psi, r = 0.4, 1.3
    t2, t3 = m.deltas(psi, r)
    x, y = psi + 0.05, r - 0.04
    errors = []
    for _ in range(6):
        errors.append(max(abs(x - psi), abs(y - r)))
        du, dv, _, det = ct._newton_step(m, x, y, t2, t3)
        assert det != 0
        x, y = x + du, y + dv
    errors = np.array(errors)
    big = errors[errors > 1e-7]  # before rounding: e_{k+1} <= K e_k^2 with one K for all steps
    ratios = big[1:] / big[:-1] ** 2
    assert len(big) >= 3 and np.all(big[1:] < big[:-1])
    assert np.max(ratios) < 10.0 * np.min(ratios) + 1.0
    assert errors[-1] <= 1e-14 * (1 + abs(r))
    # at the solution the residual is below the rounding it accounts for
    assert ct._newton_step(m, psi, r, t2, t3)[2] <= 0.0


def test_a_branch_that_folds_on_c_stalls_and_the_survivor_lands_outside():
    # inside C three (psi, r) solve Phi = delta; across an arc two of them merge (on Gamma) and
    # vanish, so their continuation stalls; the third reaches the one solution outside C
    m = paper_example()
    o = np.asarray(deltoid_center(m))
    inner = o + np.array([0.05, 0.02])
    assert inside_deltoid(m, inner)
    outer = o + 40.0 * (inner - o)
    assert not inside_deltoid(m, outer)
    nu = 40.0
    starts = solutions_at(m, nu, inner)
    starts = starts[starts[:, 2] > 0]
    assert len(starts) == 3
    ends, stalled = [], 0
    for psi, r, _ in starts:
        try:
            _, psis, rs = ct.continue_poses(m, np.array([inner, outer]), psi, r, 0.01, 1.0)
        except ct.Stalled:
            stalled += 1
        else:
            ends.append((psis[-1], rs[-1]))
    assert stalled == 2 and len(ends) == 1
    ((psi, r),) = ends
    nu_out = level_for(m, outer, r, 1.0)
    g = math.sqrt(float(g_squared_from_nu(nu_out, outer, r)))
    sols = solutions_at(m, nu_out, outer)
    assert len(sols) == 2  # one (psi, r) outside C, with +-g
    assert pose_distance(sols, np.array(canonical_pose(psi, r, g))).min() <= 1e-9


def test_level_too_low_and_too_many_samples(monkeypatch):
    m = paper_example()
    psi, r = start_off_gamma(m, 0.3)
    a = m.deltas(psi, r)
    b = a + np.array([0.0, -1.5])
    _, _, rs = ct.continue_poses(m, np.array([a, b]), psi, r, 0.01, 1.0)
    assert rs[-1] > r  # r grows along this segment: g^2 falls at a fixed level
    nu = level_for(m, a, r, 0.5)
    assert g_squared_from_nu(nu, b, rs[-1]) < 0
    with pytest.raises(ct.LevelTooLow):
        ct.continue_poses(m, np.array([a, b]), psi, r, 0.01, 1.0, nu=nu)
    monkeypatch.setattr(ct, "MAX_SAMPLES", 20)
    with pytest.raises(ct.TooManySamples):
        ct.continue_poses(m, np.array([a, b]), psi, r, 0.01, 1.0)
    assert issubclass(ct.Stalled, ct.ContinuationError) and issubclass(ct.LevelTooLow, ct.ContinuationError)


def test_lift():
    poses = ct.lift(0.3, 0.4, 0.5, 1.23, 0.1)
    assert poses.shape == (9, 3)
    np.testing.assert_array_equal(poses[:, :2], np.tile([0.3, 0.4], (9, 1)))
    assert poses[0, 2] == 0.5 and poses[-1, 2] == 1.23
    assert np.all(np.abs(np.diff(poses[:, 2])) <= 0.1)
    assert ct.lift(0.3, 0.4, 0.5, 0.5, 0.1).shape == (1, 3)
    down = ct.lift(0.3, 0.4, -0.2, -1.0, 0.25)
    assert len(down) == 5 and down[-1, 2] == -1.0


@pytest.mark.parametrize(
    ("kwargs", "exc", "name"),
    [
        ({"waypoints": np.zeros(2)}, ValueError, "waypoints"),
        ({"waypoints": np.zeros((0, 2))}, ValueError, "waypoints"),
        ({"waypoints": np.zeros((2, 3))}, ValueError, "waypoints"),
        ({"waypoints": np.array([[0.0, 0.0], [np.nan, 1.0]])}, ValueError, "waypoints"),
        ({"waypoints": "ab"}, TypeError, "waypoints"),
        ({"psi": np.inf}, ValueError, "psi"),
        ({"r": None}, TypeError, "r"),
        ({"max_step": 0.0}, ValueError, "max_step"),
        ({"scale": -1.0}, ValueError, "scale"),
        ({"nu": np.nan}, ValueError, "nu"),
        ({"m": (1.0, 0.0, 1.0)}, TypeError, "m"),
    ],
)
def test_bad_input_is_refused(kwargs, exc, name):
    m = paper_example()
    psi, r = start_off_gamma(m, 0.3)
    a = m.deltas(psi, r)
    args = {"m": m, "waypoints": np.array([a, a + 0.1]), "psi": psi, "r": r, "max_step": 0.01, "scale": 1.0}
    args.update(kwargs)
    with pytest.raises(exc, match=rf"\b{name}\b"):
        ct.continue_poses(**args)
    with pytest.raises(ValueError, match="g_from and g_to"):
        ct.lift(0.3, 0.4, 0.5, -0.5, 0.1)
    with pytest.raises(ValueError, match="max_step"):
        ct.lift(0.3, 0.4, 0.5, 1.0, 0.0)


def test_a_single_waypoint_is_the_start():
    m = paper_example()
    psi, r = start_off_gamma(m, 0.3)
    delta, psis, rs = ct.continue_poses(m, m.deltas(psi, r)[None, :], psi, r, 0.01, 1.0)
    assert delta.shape == (1, 2) and psis.tolist() == [psi] and rs.tolist() == [r]


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_a_slice_bounds_g_per_step_and_carry_step_takes_fewer_samples(geometry):
    """rho1_sq=c bounds the steps of g = sqrt(c/4 - r^2) (equation (4)) by max_step, as nu= does at
    a level; carry_step=True keeps the step from one segment to the next. Along a polyline of 64
    short segments both land on the same solution as the plain continuation, with every bound kept."""
    m = Manipulator(*geometry)
    scale = max(m.b, abs(m.d), abs(m.h))
    psi, r = start_off_gamma(m, 0.3)
    a = m.deltas(psi, r)
    t = np.linspace(0.0, 1.0, 65)[:, None]
    waypoints = a + t * np.array([0.3, -0.2]) * scale**2 + np.sin(np.pi * t) * [0.1 * scale**2, 0.0]
    max_step = 0.01 * scale
    _, psi0, r0 = ct.continue_poses(m, waypoints, psi, r, max_step, scale)
    c = 4.0 * (float(np.max(r0 * r0)) + (0.02 * scale) ** 2)  # g falls to 0.02 scale on the way
    assert np.max(np.abs(np.diff(np.sqrt(c / 4 - r0 * r0)))) > max_step  # unbounded, g moves faster
    _, psi1, r1 = ct.continue_poses(m, waypoints, psi, r, max_step, scale, rho1_sq=c)
    assert np.all(np.abs(np.diff(np.sqrt(c / 4 - r1 * r1))) <= max_step * (1 + 1e-12))
    _, psi2, r2 = ct.continue_poses(m, waypoints, psi, r, max_step, scale, carry_step=True)
    assert len(psi2) < len(psi0)
    for ps, rs in ((psi1, r1), (psi2, r2)):
        assert np.all(np.abs(np.diff(rs)) <= max_step * (1 + 1e-12))
        assert np.all(np.abs(np.diff(ps)) * scale <= max_step * (1 + 1e-12))
        assert np.all(rs > critical_r(m, ps))  # the side of Gamma kept
        # the same solution at the end (to the convergence of Newton's method, 1e-13 of delta)
        assert abs(ps[-1] - psi0[-1]) * scale <= 1e-9 * scale and abs(rs[-1] - r0[-1]) <= 1e-9 * scale
    low = 4.0 * (float(np.min(r0 * r0)) + float(np.max(r0 * r0))) / 2  # below r^2 part of the way
    with pytest.raises(ct.LevelTooLow, match=r"\brho1_sq\b"):
        ct.continue_poses(m, waypoints, psi, r, max_step, scale, rho1_sq=low)
    with pytest.raises(ValueError, match="nu or rho1_sq"):
        ct.continue_poses(m, waypoints, psi, r, max_step, scale, nu=10.0, rho1_sq=c)
    with pytest.raises(ValueError, match=r"\brho1_sq\b"):
        ct.continue_poses(m, waypoints, psi, r, max_step, scale, rho1_sq=-1.0)
    with pytest.raises(TypeError, match=r"\bcarry_step\b"):
        ct.continue_poses(m, waypoints, psi, r, max_step, scale, carry_step="yes")
