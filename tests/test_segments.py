"""symmetric3rpr.segments: a joint path verified on its segments (issue 20)."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from symmetric3rpr import Manipulator
from symmetric3rpr.example_plan import paper_example_plan
from symmetric3rpr.segments import verify_segments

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
