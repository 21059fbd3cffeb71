"""symmetric3rpr.segments: a joint path verified on its segments (issue 20)."""

import itertools

import mpmath
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from symmetric3rpr import Manipulator
from symmetric3rpr.example_plan import paper_example_plan
from symmetric3rpr.segments import pose_resolution, verify_segments

from .conftest import fewer_examples, geometries
from .segment_replay import replay_segments


def test_the_paper_plan_passes_and_its_least_det_is_along_the_path():
    plan = paper_example_plan()
    check = verify_segments(plan.manipulator, plan.rho_sq, plan.poses, scale=plan.scale)
    assert check.all_ok and len(check.ok) == len(plan) - 1
    det = np.abs(plan.manipulator.jacobian_determinant(*plan.poses.T))
    assert np.min(check.min_abs_det) <= det.min() * (1 + 1e-12)
    ok, least = replay_segments(plan.manipulator, plan.rho_sq, plan.poses)
    assert ok.all() and np.min(check.min_abs_det) >= least / 2.25


def test_a_jump_to_another_solution_fails():
    """The next sample's pose is another solution of the direct kinematics at its joint point."""
    m = Manipulator(1, 0, 1)
    poses = np.array([[0.3, 0.1, 0.8], [0.32, 0.1, 0.8]])
    rho = m.leg_lengths_squared(*poses.T)
    sols = m.direct_kinematics(rho[1])
    other = next(
        p
        for p in sols
        if np.isfinite(p[0]) and np.max(np.abs(p - poses[1])) > 0.1 and m.aspect(*p) == m.aspect(*poses[1])
    )
    assert verify_segments(m, rho, poses).all_ok
    assert not verify_segments(m, rho, np.array([poses[0], other])).all_ok


@fewer_examples(3)
@given(geometries(), st.floats(-1.5, 1.5), st.floats(0.05, 1.0), st.floats(0.01, 0.5))
def test_a_segment_across_sigma1_fails(m, psi, g, offset):
    """From one side of Gamma to the other at fixed psi and g: det J changes sign on the way."""
    rg = float(m.critical_r(psi))
    poses = np.array([[psi, rg - offset, g], [psi, rg + offset, g]])
    rho = m.leg_lengths_squared(*poses.T)
    check = verify_segments(m, rho, poses)
    assert not check.all_ok and np.isnan(check.min_abs_det[0])
    assert not replay_segments(m, rho, poses)[0][0]


def test_bad_shapes():
    m = Manipulator(1, 0, 1)
    with pytest.raises(ValueError, match="same shape"):
        verify_segments(m, np.zeros((3, 3)), np.zeros((2, 3)))


# ------------------------------------------------- how finely the legs fix a pose
def _exact_displacement(m, pose, scale, digits=50):
    """max over s in {-1, 1}^3 of the weighted move of the pose when its legs' squares move by s
    times 4 eps of their size: the perturbed systems (4)-(6) solved by Newton's method in mpmath
    at 50 digits (the plain equations, LU solves)."""
    with mpmath.workdps(digits):
        start = mpmath.matrix([float(v) for v in pose])
        b, d, h = (mpmath.mpf(float(v)) for v in (m.b, m.d, m.h))

        def legs_and_jacobian(x):
            p, q, w = x[0], x[1], x[2]
            c, sn = mpmath.cos(p), mpmath.sin(p)
            a, da = (0, b * c, d * c + h * sn), (0, -b * sn, -d * sn + h * c)
            legs = mpmath.matrix([4 * ((ai - q) ** 2 + w**2) for ai in a])
            jac = mpmath.matrix(
                [[8 * (ai - q) * dai, -8 * (ai - q), 8 * w] for ai, dai in zip(a, da, strict=True)]
            )
            return legs, jac

        exact, _ = legs_and_jacobian(start)
        size = 4 * np.finfo(float).eps * float(max(abs(v) for v in exact))
        worst = 0.0
        for signs in itertools.product((-1, 1), repeat=3):
            target = exact + mpmath.matrix([sgn * mpmath.mpf(size) for sgn in signs])
            x = start.copy()
            for _ in range(30):
                legs, jac = legs_and_jacobian(x)
                x = x + mpmath.lu_solve(jac, target - legs)
            legs, _ = legs_and_jacobian(x)
            assert mpmath.norm(legs - target, mpmath.inf) < mpmath.mpf(10) ** (10 - digits) * (
                1 + mpmath.norm(exact, mpmath.inf)
            )
            moved = (abs(x[0] - start[0]) * scale, abs(x[1] - start[1]), abs(x[2] - start[2]))
            worst = max(worst, float(max(moved)))
    return worst


@pytest.mark.parametrize(
    "geometry, pose, scale",
    [
        ((1, 0, 1), [-0.26179938779914935, -0.17677659529663697, 0.4], 1.0),  # 1e-7 from Sigma_1
        ((1, 0, 1), [0.3, 1.0, 0.5], 1.0),
        ((0.3, 3.369696249900616, 0.05), [-0.60835456, 80.65774336, -1.33936402], 51.73),  # far out
        ((1, 0.3, 1e-4), [-1.570732834735196, -1575.000067592593, -0.3], 1575.0),
    ],
)
def test_pose_resolution_against_exact_perturbed_solves(geometry, pose, scale):
    """The linear estimate (row sums of |J^-1| from the reduced rows) is the move of the pose that
    the legs' rounding makes, computed by solving the perturbed legs exactly (to first order: a
    few per cent, less than half as much again where the move is a tenth of the clearance or more),
    over the clearance min(|g|, |r_Gamma - r|)."""
    m = Manipulator(*geometry)
    clearance = min(abs(pose[2]), abs(pose[1] - float(m.critical_r(pose[0]))))
    expected = _exact_displacement(m, pose, scale) / clearance
    estimate = float(pose_resolution(m, pose, scale=scale))
    if expected < 0.1:  # first order holds
        assert estimate == pytest.approx(expected, rel=0.05)
    else:  # a move that is a sizeable part of the clearance: the legs' curvature adds to it
        assert expected / 1.5 <= estimate <= expected
