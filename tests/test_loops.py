"""symmetric3rpr.loops: the solutions of one aspect along a loop about a cusp, checked against
the direct kinematics, the leg lengths (4)-(6) and the jacobian of (4)-(6) by numpy."""

import functools

import numpy as np
import pytest

from symmetric3rpr import Manipulator, canonical_pose, paper_example
from symmetric3rpr.loops import EXAMPLE_LOOP_CUSP, EXAMPLE_LOOP_RHO1_SQ, example_loop, loop_solutions
from symmetric3rpr.planning import cusp_loop, paper_example_plan

from .conftest import pose_distance
from .test_planning import rho_sq_and_jacobian


@functools.lru_cache(maxsize=None)
def case(geometry, c, cusp, encircle=True):
    plan = cusp_loop(Manipulator(*geometry), c, cusp, encircle=encircle)
    return plan, loop_solutions(plan)


CASES = [((1.0, 0.0, 1.0), 4.0, k) for k in (1, 2, 3)] + [((1.0, 0.0, 1.0), 1.0, 2), ((1.0, -0.6, 0.9), None, 2)]


def _level(geometry, c):
    """The slice of a case; None: 1.5 beta_3 + b^2 / 2, above the three bifurcation values."""
    m = Manipulator(*geometry)
    return c if c is not None else 1.5 * float(m.bifurcation_values()[2]) + 0.5 * m.b * m.b


def _canonical(poses):
    return np.stack(canonical_pose(poses[..., 0], poses[..., 1], poses[..., 2]), axis=-1)


@pytest.mark.parametrize(("geometry", "c", "cusp"), CASES)
@pytest.mark.parametrize("encircle", [True, False])
def test_solutions_are_those_of_the_direct_kinematics(geometry, c, cusp, encircle):
    m = Manipulator(*geometry)
    plan, sols = case(geometry, _level(geometry, c), cusp, encircle)
    assert sols.poses.shape == (len(plan), 3, 3)
    np.testing.assert_array_equal(sols.poses[:, 0], plan.poses)
    # Every pose shown has the leg lengths of its sample (equations (4)-(6), written out again).
    shown = np.isfinite(sols.poses[..., 0])
    rho = rho_sq_and_jacobian(m, *np.moveaxis(np.where(shown[..., None], sols.poses, 0.0), -1, 0))[0]
    err = np.abs(rho - plan.rho_sq[:, None, :])[shown]
    assert np.max(err) < 1e-8 * (1 + np.max(plan.rho_sq))
    # ... is in the loop's aspect (numpy's determinant of the jacobian of (4)-(6)) ...
    jac = rho_sq_and_jacobian(m, *np.moveaxis(np.where(shown[..., None], sols.poses, 1.0), -1, 0))[1]
    assert np.all(np.sign(np.linalg.det(jac))[shown] == plan.aspect)
    # ... and the three are all the solutions of that aspect: half the real solutions of the DKP.
    dk = m.direct_kinematics(plan.rho_sq)
    real = np.sum(np.isfinite(dk[..., 0]), axis=1)
    np.testing.assert_array_equal(2 * sols.count, real)
    np.testing.assert_array_equal(np.sum(shown, axis=1), sols.count)
    assert set(np.unique(sols.count)) == {1, 3}
    # Each one shown is one of the direct kinematics' (up to (psi + pi, -r, -g)).
    i, j = np.nonzero(shown)
    gaps = pose_distance(dk[i], _canonical(sols.poses[i, j])[:, None, :])
    assert np.max(np.nanmin(gaps, axis=1)) < 1e-8
    assert sols.followed_error < 1e-8
    # The others are distinct from the manipulator's pose, and continuous between the crossings.
    assert np.min(pose_distance(_canonical(sols.poses[i, j][j > 0]), _canonical(plan.poses[i[j > 0]]))) > 1e-6
    steps = np.abs(np.diff(sols.poses[..., 0], axis=0))
    assert np.nanmax(steps) < 0.2


@pytest.mark.parametrize(("geometry", "c", "cusp"), CASES)
def test_the_other_two_merge_at_each_crossing_and_the_end_is_one_of_them(geometry, c, cusp):
    plan, sols = case(geometry, _level(geometry, c), cusp)
    first, second = sols.crossings
    assert len(sols.crossings) == 2
    assert sols.count[0] == sols.count[-1] == 3 and np.all(sols.count[first + 1:second + 1] == 1)
    # The roots of the two others come together where they vanish and where they are born (a
    # double root of (9)), with opposite g (each meets the mirror image of the other).
    pair_gap = np.abs(sols.poses[:, 1, :2] - sols.poses[:, 2, :2]).max(axis=-1)  # (psi, r)
    assert pair_gap[first] == np.min(pair_gap[:first + 1]) < 0.5 * pair_gap[0]
    assert pair_gap[second + 1] == np.min(pair_gap[second + 1:]) < 0.5 * pair_gap[-1]
    for i in (first, second + 1):
        assert np.sign(sols.poses[i, 1, 2]) == -np.sign(sols.poses[i, 2, 2])
    # The end is the start's solution number arrives_at, not the start: the mode has changed.
    assert sols.arrives_at in (1, 2)
    end, start = _canonical(plan.poses[-1]), _canonical(sols.poses[0])
    assert pose_distance(end, start[sols.arrives_at]) < 1e-8
    assert pose_distance(end, start[0]) > 1e-3
    np.testing.assert_allclose(sols.fraction[[0, -1]], [0.0, 1.0])
    assert np.all(np.diff(sols.fraction) >= 0)


@pytest.mark.parametrize(("geometry", "c", "cusp"), CASES)
def test_det_j_and_g_along_the_loop_never_vanish(geometry, c, cusp):
    m = Manipulator(*geometry)
    plan, sols = case(geometry, _level(geometry, c), cusp)
    # det J / (512 b h) is numpy's determinant of the jacobian of (4)-(6) at the continued pose,
    # scaled: not the factored form (11) the package uses.
    jac = rho_sq_and_jacobian(m, *plan.poses.T)[1]
    det = np.linalg.det(jac) / (512.0 * m.b * m.h)
    scale = np.max(np.abs(det))
    np.testing.assert_allclose(sols.det_j, det, rtol=0, atol=1e-9 * scale)
    np.testing.assert_array_equal(sols.g, plan.poses[:, 2])
    # Neither vanishes along the loop, though the loop crosses S_1 twice: each keeps one sign,
    # det J that of the aspect, and both stay away from 0 (the planner's margins).
    assert np.all(np.sign(sols.det_j) == plan.aspect)
    assert len(np.unique(np.sign(sols.g))) == 1
    np.testing.assert_allclose(np.min(np.abs(sols.det_j)) * 512.0 * m.b * m.h, plan.min_abs_det,
                               rtol=1e-9)
    np.testing.assert_allclose(np.min(np.abs(sols.g)), plan.margin, rtol=1e-9)


@pytest.mark.parametrize(("geometry", "c", "cusp"), CASES[:2])
def test_contrast_loop_comes_back_to_its_start(geometry, c, cusp):
    plan, sols = case(geometry, _level(geometry, c), cusp, False)
    assert sols.arrives_at == 0 and len(sols.crossings) == 2
    assert pose_distance(_canonical(plan.poses[-1]), _canonical(plan.poses[0])) < 1e-8


def test_example_loop():
    """The book's loop: cusp 1 of the slice rho1^2 = 4 (above beta_3 = 2, Section IV)."""
    plan = example_loop()
    assert (EXAMPLE_LOOP_RHO1_SQ, EXAMPLE_LOOP_CUSP) == (4.0, 1)
    assert np.all(plan.rho_sq[:, 0] == 4.0) and 4.0 > paper_example().bifurcation_values()[2]
    np.testing.assert_array_equal(plan.poses, case((1.0, 0.0, 1.0), 4.0, 1)[0].poses)


def test_refusals():
    with pytest.raises(TypeError, match="plan must be a PathPlan"):
        loop_solutions("loop")
    with pytest.raises(ValueError, match="plan must be a loop from planning.cusp_loop"):
        loop_solutions(paper_example_plan())
