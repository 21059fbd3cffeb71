"""The input checks shared by the package: each error names the parameter and the rule."""

import dataclasses
from fractions import Fraction

import numpy as np
import pytest

from symmetric3rpr import Manipulator, plan_path
from symmetric3rpr._validation import (
    MAX_ABS,
    ROOT_BOUNDS,
    finite_array,
    finite_scalar,
    flag,
    last_axis,
    manipulator,
)
from symmetric3rpr.assembly_modes import length_scale
from symmetric3rpr.cells import solution_count
from symmetric3rpr.example import goal_pose
from symmetric3rpr.kinematics import real_cubic_roots
from symmetric3rpr.loops import LOOP_MATCH, cusp_loop, example_loop, loop_solutions
from symmetric3rpr.planning import plan_scale
from symmetric3rpr.plotting import fig_slices
from symmetric3rpr.surfaces import cusp_lines

M = Manipulator(1.0, 0.0, 1.0)


def test_finite_array_and_scalar():
    np.testing.assert_array_equal(finite_array("x", [1, 2]), [1.0, 2.0])
    assert finite_array("x", [1, 2]).dtype == float
    assert finite_scalar("x", np.float32(2.5)) == 2.5 and isinstance(finite_scalar("x", 2), float)
    with pytest.raises(ValueError, match="x must be finite"):
        finite_array("x", [1.0, np.nan])
    with pytest.raises(ValueError, match="x must be finite"):
        finite_scalar("x", -np.inf)
    with pytest.raises(TypeError, match="x must be a real number"):
        finite_array("x", "one")
    with pytest.raises(ValueError, match="x must be a scalar"):
        finite_scalar("x", [1.0, 2.0])


def test_last_axis():
    assert last_axis("p", np.zeros((4, 3)), 3).shape == (4, 3)
    for bad in (1.0, [1.0, 2.0], np.zeros((3, 2))):
        with pytest.raises(ValueError, match=r"p must have shape \(3,\) or \(\.\.\., 3\)"):
            last_axis("p", bad, 3)


# ------------------------------------------------------- issue 20: refusals and checks
def test_flag():
    assert flag("f", np.True_) is True and flag("f", False) is False
    for bad in ("False", None, np.nan, 2, 0, [False], np.array(True)):
        with pytest.raises(TypeError, match=r"^f must be True or False \(a bool\), got "):
            flag("f", bad)


def test_booleans_inside_arrays_are_refused():
    """[True, 2, 3] was read as [1, 2, 3] (issue 20), however deep the boolean."""
    with pytest.raises(TypeError, match=r"^rho_sq must be a real number .* got a list holding bool$"):
        solution_count(M, [True, 2, 3])
    with pytest.raises(TypeError, match=r"^start must be a real number .* got a list holding bool$"):
        plan_path(M, [True, 0.1, 0.5], goal_pose())
    for bad in (
        [[1.0, 2.0, 3.0], [np.True_, 2.0, 3.0]],
        ([1.0, 2.0, 3.0], [1.0, False, 3.0]),
        [np.array([1.0, 2.0, 3.0]), np.array([True, False, True])],
    ):
        with pytest.raises(TypeError, match="^rho_sq must be a real number"):
            M.direct_kinematics(bad)
    with pytest.raises(TypeError, match="got a list holding complex$"):
        finite_array("x", [1.0, 2j])


def test_rho_sq_contract():
    """Ragged: the package's ValueError, not numpy's; Fractions in a list as a scalar one;
    complex: the TypeError the docs promise (issue 20)."""
    for func in (lambda v: solution_count(M, v), M.direct_kinematics):
        with pytest.raises(ValueError, match=r"^rho_sq must be a rectangular array .* rows differ in length"):
            func([[5.48, 1.2575, 1.2575], [1.0, 2.0]])
        with pytest.raises(TypeError, match="^rho_sq must be a real number"):
            func([5.48 + 1j, 1.2575, 1.2575])
        with pytest.raises(TypeError, match="^rho_sq must be a real number"):
            func(np.array([5.48, 1.2575, 1.2575], dtype=complex))
    fractions = [Fraction(548, 100), Fraction(12575, 10000), Fraction(12575, 10000)]
    assert solution_count(M, fractions) == solution_count(M, [5.48, 1.2575, 1.2575])
    np.testing.assert_array_equal(M.direct_kinematics(fractions), M.direct_kinematics([5.48, 1.2575, 1.2575]))
    assert finite_scalar("x", Fraction(1, 3)) == 1 / 3


def test_tiny_slice_of_the_figure_refused_without_a_warning():
    """fig_slices(rho1_sq=1e-300) drew flat surfaces with a RuntimeWarning (issue 20); now refused."""
    with pytest.raises(ValueError, match=r"^rho1_sq must be between .* got rho1_sq = 1e-300$"):
        fig_slices(rho1_sq=1e-300)


def test_length_scale_is_the_planners():
    for geometry in [(1, 0, 1), (1, 0.3, 1e-3), (3, 4, -3)]:
        m = Manipulator(*geometry)
        assert length_scale(m) == plan_scale(m)
        big = Manipulator(*(1000.0 * np.array(geometry)))
        assert length_scale(big) == pytest.approx(1000.0 * length_scale(m), rel=1e-12)


def test_cusp_lines_refuses_g_of_the_wrong_shape():
    """A (2, 2, 5) g raised numpy's broadcasting error (issue 19)."""
    with pytest.raises(
        ValueError, match=r"^g must be a number or a 1-D array, got an array of shape \(2, 2, 5\)$"
    ):
        cusp_lines(M, np.zeros((2, 2, 5)))
    assert cusp_lines(M, 0.5).shape == (3, 1, 3) and cusp_lines(M, [0.1, 0.2]).shape == (3, 2, 3)


def test_not_a_manipulator_one_rule():
    """A TypeError with the same words wherever a manipulator enters (issue 19)."""
    for bad in (None, "paper", (1, 0, 1)):
        with pytest.raises(TypeError, match=rf"^m must be a Manipulator, got {type(bad).__name__}$"):
            manipulator(bad)
    assert manipulator(None, or_none=True) is None and manipulator(M) is M
    with pytest.raises(
        TypeError, match=r"^start must be a Manipulator \(or None for the paper's example\), got int$"
    ):
        manipulator(1, "start", or_none=True)


def _cubic_at_the_bounds():
    """Cubics whose monic coefficients are at the bounds (and tiny or huge a3): roots up to 1e50."""
    rng = np.random.default_rng(7)
    rows = []
    for a3 in (1e-300, 1e-120, 1.0, 1e100):
        for _ in range(60):
            e = rng.uniform(0.0, 1.0, 3)  # fraction of the bound's exponent
            sign = rng.choice([-1.0, 1.0], 3)
            coef = [sign[k] * abs(a3) * 10.0 ** (np.log10(ROOT_BOUNDS[k]) * e[k]) for k in range(3)]
            if max(abs(c) for c in coef) <= MAX_ABS:
                rows.append((a3, *coef))
        for size in (1.0, 1e10, 1e30, 0.5 * ROOT_BOUNDS[0]):  # roots of about this size
            for _ in range(10):
                c2, c1, c0 = rng.uniform(-1.0, 1.0, 3)
                coef = (a3 * size * c2, a3 * size**2 * c1, a3 * size**3 * c0)
                if max(abs(c) for c in coef) <= MAX_ABS:
                    rows.append((a3, *coef))
    return np.array(rows)


def test_real_cubic_roots_within_the_bounds_never_overflow():
    """No RuntimeWarning (warnings are errors: issue 19's six overflow warnings) and no infinity
    for any cubic within the bounds; where its terms are of comparable size (the root sizes
    |p2|, |p1|^(1/2), |p0|^(1/3) within 1e3 of each other), roots that agree with numpy.roots of
    the monic polynomial in the scaled variable. (Widely spread roots lose accuracy: reported.)"""
    rows = _cubic_at_the_bounds()
    a3, a2, a1, a0 = rows.T
    roots = real_cubic_roots(a3, a2, a1, a0)
    assert not np.any(np.isinf(roots))
    checked = 0
    for k in range(len(rows)):
        p = rows[k, 1:] / rows[k, 0]  # within the bounds: at most 1e150, finite
        sizes = np.array([abs(p[0]), np.sqrt(abs(p[1])), np.cbrt(abs(p[2]))])
        scale = max(1.0, sizes.max())
        if sizes.min() < 1e-3 * sizes.max():
            continue
        checked += 1
        ref = np.roots([1.0, p[0] / scale, p[1] / scale**2, p[2] / scale**3]) * scale
        for x in roots[k][np.isfinite(roots[k])]:
            assert np.min(np.abs(ref - x)) <= 1e-6 * scale, (rows[k], roots[k], ref)
    assert checked >= 20


def test_real_cubic_roots_beyond_the_bounds_are_refused():
    for coefficients, name in (
        ((1e-300, -2.0, 0.5, 0.3), "a2"),
        ((1.0, 1e90, 0.5, 0.3), "a2"),
        ((1e-100, 0.0, 1e1, 0.3), "a1"),
        ((1e-100, 0.0, 0.0, 1e100), "a0"),
    ):
        with pytest.raises(ValueError, match=rf"^{name}/a3 must be at most .* got \|{name}/a3\| = 10\^"):
            real_cubic_roots(*coefficients)


@pytest.mark.parametrize("k", [1e-2, 1.0, 1e3])
def test_loop_solutions_checks_rho_sq_against_the_poses(k):
    """A loop whose rho_sq no longer matches its poses was accepted (issue 20); scaled copies of
    the book's loop are accepted, and refused once their rho_sq moves by 1e-4 (relative) or
    is another slice's."""
    m = Manipulator(k, 0.0, k)
    plan = example_loop() if k == 1.0 else cusp_loop(m, 4.0 * k * k, 1)
    assert loop_solutions(plan).followed_error < LOOP_MATCH * k
    for rho in (
        plan.rho_sq * (1 + 1e-4),
        plan.rho_sq + np.array([0.0, 1e-4, 0.0]) * k * k,
        plan.rho_sq + 0.01 * k * k,
    ):
        with pytest.raises(ValueError, match=r"^plan must be a loop whose poses have its leg lengths: they"):
            loop_solutions(dataclasses.replace(plan, rho_sq=rho))
