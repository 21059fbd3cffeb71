"""The paper's example (Sections III-C and V): its data, and that every "paper's example" default uses it."""

import numpy as np
import pytest

import symmetric3rpr as s3
from symmetric3rpr import example, example_plan, loops, planning
from symmetric3rpr.example_plan import example_start, paper_example_plan


def test_the_papers_numbers():
    # Section III-C: b = 1, d = 0, h = 1; Section V: goal (pi/4, 1.1, 0.4), start label 3, nu = 8.
    m = example.paper_example()
    assert (m.b, m.d, m.h) == (1.0, 0.0, 1.0)
    assert example.GOAL_POSE == (np.pi / 4, 1.1, 0.4)
    assert example.START_LABEL == 3 and example.WORKING_NU == 8.0
    # the paper asks nu <= 7.99 of the start
    assert example.START_NU <= 7.99


def test_public_names_use_the_example():
    assert s3.paper_example() == example.paper_example()
    m = s3.paper_example()
    start = example_start()
    np.testing.assert_array_equal(start, example_start(m))
    assert m.assembly_mode_label(*start) == example.START_LABEL
    assert m.aspect(*start) == m.aspect(*example.goal_pose())
    assert m.leg_lengths_squared(*start).sum() == pytest.approx(example.START_NU)
    plan = paper_example_plan()
    assert plan.nu == example.WORKING_NU and plan.manipulator == m
    assert plan.start_label == example.START_LABEL


def test_moved_names_still_import_from_planning():
    # issue 19 moved the cusp loops to loops and the example's plan to example_plan; the old
    # imports give the same objects, and planning.example_goal (a copy of example.goal_pose) is gone
    from symmetric3rpr.planning import cusp_loop, cusp_loop_table  # noqa: F401 -- the import is the test

    assert planning.cusp_loop is loops.cusp_loop and planning.cusp_loop_table is loops.cusp_loop_table
    assert planning.example_start is example_plan.example_start
    assert planning.paper_example_plan is example_plan.paper_example_plan
    assert {"cusp_loop", "paper_example_plan"} <= set(dir(planning))
    with pytest.raises(AttributeError, match="example_goal"):
        planning.example_goal  # noqa: B018


def test_is_paper_example_and_default():
    assert example.is_paper_example(s3.Manipulator(1, 0, 1))
    assert not example.is_paper_example(s3.Manipulator(1, 0.1, 1))
    assert not example.is_paper_example((1.0, 0.0, 1.0))
    assert example.manipulator_or_example(None) == s3.Manipulator(1, 0, 1)
    m = s3.Manipulator(2, 0, 1)
    assert example.manipulator_or_example(m) is m
    with pytest.raises(
        TypeError, match=r"^m must be a Manipulator \(or None for the paper's example\), got str$"
    ):
        example.manipulator_or_example("paper")
