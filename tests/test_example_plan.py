"""symmetric3rpr.example_plan: the paper's start pose and plan (Section V, Figures 10-11), against
the numbers the docstrings print (from the paper's data by hand: r = sqrt(2)/8 midway between Gamma
and c_+ at the cusp angle -pi/12, nu = 6) and the paper's description of the plan."""

import numpy as np
import pytest

from symmetric3rpr import example
from symmetric3rpr.example_plan import example_start, paper_example_plan


def test_example_start_is_the_documented_pose():
    m = example.paper_example()
    s = example_start()
    np.testing.assert_array_equal(s, example_start(m))
    assert s[0] == pytest.approx(-np.pi / 12, abs=1e-12)
    assert s[1] == pytest.approx(np.sqrt(2.0) / 8.0, abs=1e-12)
    rho_sq = m.leg_lengths_squared(*s)
    np.testing.assert_allclose(rho_sq, [1.0, 3.366, 1.634], atol=1e-3)
    assert rho_sq.sum() == pytest.approx(example.START_NU, rel=1e-12)  # nu = 6 <= 7.99
    np.testing.assert_allclose(m.deltas(s[0], s[1]), [0.592, 0.158], atol=1e-3)
    assert m.assembly_mode_label(*s) == example.START_LABEL
    assert m.aspect(*s) == m.aspect(*example.goal_pose())


def test_paper_example_plan_is_the_papers():
    plan = paper_example_plan()
    assert plan.manipulator == example.paper_example() and plan.nu == example.WORKING_NU
    assert (plan.start_label, plan.goal_label) == (3, 0)
    np.testing.assert_array_equal(plan.start, example_start())
    np.testing.assert_array_equal(plan.goal, example.goal_pose())
    # at the working level the path reaches (delta2, delta3) ~ (-1.06, -1.06) outside C
    travel = plan.delta[plan.travel]
    assert np.min(np.max(np.abs(travel - [-1.06, -1.06]), axis=-1)) < 0.01
    assert plan.margin == 0.1 and paper_example_plan(margin=0.2).margin == 0.2
