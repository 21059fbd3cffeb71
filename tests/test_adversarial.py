"""Issue 13: every public function and method of the mathematics, fed hostile input.

Every result is finite (or, where a function documents NaN padding, free of infinities), or the
call raises a ValueError or TypeError whose message names the parameter; no input array is
modified. The public API is read from the package's ``__all__`` lists (presentation skipped), so
a new function is covered, or this file fails until it is given valid arguments below.
The planner is also run on near-cusp, near-Sigma_1, near-Sigma_2 starts, thin and scaled
geometries, each plan replayed by the independent continuation of tests/test_planning.py.
"""

import dataclasses
import importlib
import inspect
import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import symmetric3rpr
from symmetric3rpr import Manipulator, plan_path
from symmetric3rpr import assembly_modes as am
from symmetric3rpr import cells as cl
from symmetric3rpr import singularities as sg
from symmetric3rpr._validation import GEOMETRY_MAX, GEOMETRY_MIN, MAX_ABS
from symmetric3rpr.planning import MAX_SAMPLES, plan_scale

from .test_planning import check_plan, check_route

MODULES = ["coordinates", "kinematics", "singularities", "cusps", "surfaces", "assembly_modes", "cells", "continuation",
           "planning", "example", "example_plan", "loops"]
M = Manipulator(1.0, 0.0, 1.0)
START = np.array(symmetric3rpr.example_plan.example_start(M))
GOAL = np.array(symmetric3rpr.example.GOAL_POSE)
# A slice with one cusp (beta_1 < rho1^2 < beta_2 = 0.25): cusp_loop_table's cheapest valid call.
ONE_CUSP = Manipulator(1.0, 1.7, 0.6)

# Valid arguments by parameter name; functions with other needs are in OVERRIDES.
VALID = {
    "m": M, "psi": 0.3, "r": 0.4, "g": 0.5, "phi": 1.0, "x": 0.2, "y": -0.3, "t": 0.7, "nu": 9.0,
    "rho1_sq": 2.0, "delta": np.array([0.1, 0.2]), "rho_sq": np.array([5.48, 1.2575, 1.2575]),
    "delta2": 0.1, "delta3": 0.2, "pose": np.array([0.3, 0.4, 0.5]), "poses": np.array([[0.3, 0.4, 0.5]]),
    "a3": 1.0, "a2": -2.0, "a1": 0.5, "a0": 0.3, "b": 1.0, "d": 0.0, "h": 1.0, "n": 101, "tol": 1e-9,
    "rtol": 1e-12, "psi_min": 0.0, "psi_max": 6.0, "aspect": 1, "label": 2, "start": START, "goal": GOAL,
    "margin": 0.1, "max_step": 0.01, "name": "start", "cusp": 1, "scale": 1.0, "g_from": 0.5, "g_to": 0.7,
    "waypoints": M.deltas(0.3, 0.4) + np.array([[0.0, 0.0], [0.05, 0.02]]),
    "plan": importlib.import_module("symmetric3rpr.loops").example_loop(), "cells": cl.slice_cells(M, 1.0),
}
OMIT = object()
OVERRIDES = {"pose_values": {"pose": GOAL}, "require_regular": {"pose": GOAL, "name": "pose"},
             "classify_pose": {"pose": GOAL}, "plan_path": {"nu": OMIT},
             "cusp_loop": {"rho1_sq": 4.0}, "cusp_loop_table": {"m": ONE_CUSP, "rho1_sq": 0.1}}
OPTIONAL_M = {"example_start", "is_paper_example", "manipulator_or_example"}  # None is the paper's example
FLAGS = {"sort", "leading_axis", "polish", "with_scale", "near_double"}  # options, not data
NAN_PADDED = {"direct_kinematics", "real_cubic_roots", "s1_slice", "s2_slice", "nu_section", "classified_solutions",
              "loop_solutions", "psi_r_solutions"}
NOT_NUMBERS = {"m", "name"}

BAD = {
    "nan": np.nan, "inf": np.inf, "-inf": -np.inf, "None": None, "str": "1", "complex": 1 + 1j,
    "complex array": np.array([1 + 0j, 2 + 0j]), "bool": True, "empty": np.array([]),
    "shape": np.zeros((2, 2, 5)), "int": 2, "int array": np.array([1, 2, 3]), "float32": np.float32(0.25),
    "float32 array": np.array([0.1, 0.2, 0.3], dtype=np.float32), "huge": 1e300, "huge int": 10**400,
    "large": 1e90, "tiny": 1e-300, "object": object(),
}


def public_functions():
    """(qualified name, callable) of every public function and Manipulator method of the mathematics."""
    seen, out = set(), []
    for modname in MODULES:
        mod = importlib.import_module(f"symmetric3rpr.{modname}")  # not every module is imported by the package
        for name in mod.__all__:
            obj = getattr(mod, name)
            if inspect.isfunction(obj) and obj not in seen:
                seen.add(obj)
                out.append((f"{modname}.{name}", obj))
    for name, _obj in inspect.getmembers(Manipulator, inspect.isfunction):
        if not name.startswith("_"):
            out.append((f"Manipulator.{name}", getattr(M, name)))
    for name in symmetric3rpr.__all__:
        assert hasattr(symmetric3rpr, name)
    return out


FUNCTIONS = public_functions()


def valid_kwargs(qualname, func):
    short = qualname.split(".")[-1]
    kwargs = {}
    for p in inspect.signature(func).parameters.values():
        if p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
            continue
        if p.name in FLAGS or (p.default is not inspect.Parameter.empty and p.name not in VALID):
            continue
        value = OVERRIDES.get(short, {}).get(p.name, VALID[p.name])
        if value is not OMIT:
            kwargs[p.name] = value
    return kwargs


def leaves(value):
    """The numbers of a result, as float arrays (dicts, sequences, dataclasses walked)."""
    if isinstance(value, dict):
        for v in value.values():
            yield from leaves(v)
    elif isinstance(value, (list, tuple)):
        for v in value:
            yield from leaves(v)
    elif dataclasses.is_dataclass(value) and not isinstance(value, type):
        for f in dataclasses.fields(value):
            yield from leaves(getattr(value, f.name))
    elif isinstance(value, (np.ndarray, float, int, np.number)) and not isinstance(value, (bool, np.bool_)):
        arr = np.asarray(value)
        if arr.dtype.kind in "iuf":
            yield arr.astype(float)


def check_result(short, result):
    for arr in leaves(result):
        if short in NAN_PADDED:
            assert not np.any(np.isinf(arr)), f"{short} returned an infinity"
        else:
            assert np.all(np.isfinite(arr)), f"{short} returned a non-finite number"


def call_checked(qualname, func, kwargs, bad_param=None):
    """Call; a clean error must name ``bad_param``; a result must be finite; inputs unmodified."""
    copies = {k: v.copy() for k, v in kwargs.items() if isinstance(v, np.ndarray)}
    try:
        result = func(**kwargs)
    except (ValueError, TypeError) as exc:
        if bad_param is None:
            raise
        assert bad_param in str(exc), f"{qualname}: message {str(exc)!r} does not name {bad_param}"
        assert "this is a bug" not in str(exc)
        return None
    finally:
        for k, v in copies.items():
            np.testing.assert_array_equal(kwargs[k], v, err_msg=f"{qualname} modified {k}")
    check_result(qualname.split(".")[-1], result)
    return result


@pytest.mark.parametrize("qualname, func", FUNCTIONS, ids=[q for q, _ in FUNCTIONS])
def test_valid_call_is_finite(qualname, func):
    call_checked(qualname, func, valid_kwargs(qualname, func))


CASES = [
    (q, f, p, b)
    for q, f in FUNCTIONS
    for p in valid_kwargs(q, f)
    if p not in NOT_NUMBERS
    for b in BAD
]


@pytest.mark.parametrize("qualname, func, param, bad", CASES, ids=[f"{q}-{p}-{b}" for q, _, p, b in CASES])
def test_hostile_argument(qualname, func, param, bad):
    kwargs = valid_kwargs(qualname, func)
    kwargs[param] = BAD[bad]
    call_checked(qualname, func, kwargs, bad_param=param)


@pytest.mark.parametrize("bad", [None, "m", (1, 0, 1), 1.0])
@pytest.mark.parametrize("qualname, func", [(q, f) for q, f in FUNCTIONS if "m" in valid_kwargs(q, f)
                                             and q.split(".")[-1] not in OPTIONAL_M],
                         ids=[q for q, f in FUNCTIONS if "m" in valid_kwargs(q, f) and q.split(".")[-1] not in OPTIONAL_M])
def test_not_a_manipulator(qualname, func, bad):
    kwargs = valid_kwargs(qualname, func)
    kwargs["m"] = bad
    with pytest.raises(TypeError, match="m must be a Manipulator"):
        func(**kwargs)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**400, 10**400),
                          st.complex_numbers(), st.booleans(), st.none(), st.text(max_size=3)), max_size=4))
def test_hypothesis_arrays(values):
    """Arbitrary lists of mixed Python values as the array arguments of the coordinate changes."""
    for func, kwargs in ((symmetric3rpr.wrap_psi, {"psi": values}), (M.deltas, {"psi": values, "r": 0.2}),
                         (symmetric3rpr.canonical_pose, {"psi": values, "r": 0.1, "g": 0.2})):
        call_checked(func.__name__, func, kwargs, bad_param="psi")


# ------------------------------------------------------------------ the bounds
def test_geometry_bounds_both_sides():
    for b, d, h in ((GEOMETRY_MIN, 0.0, 1.0), (GEOMETRY_MAX, GEOMETRY_MAX, -GEOMETRY_MAX), (1.0, 0.3, GEOMETRY_MIN)):
        m = Manipulator(b, d, h)
        assert np.all(np.isfinite(sg.cusp_points(m))) and np.all(np.isfinite(m.bifurcation_values()))
    for (b, d, h), name in (((GEOMETRY_MIN / 2, 0, 1), "b"), ((1, 2 * GEOMETRY_MAX, 1), "d"),
                            ((1, 0, GEOMETRY_MIN / 2), "h"), ((1, 0, -2 * GEOMETRY_MAX), "h")):
        with pytest.raises(ValueError, match=f"^{name} must"):
            Manipulator(b, d, h)
    with pytest.raises(TypeError, match="b must be a real number"):
        Manipulator("1", False, True)
    with pytest.raises(TypeError, match="d must be a real number"):
        Manipulator(1, False, True)


def test_value_bound_both_sides():
    assert np.isfinite(M.leg_lengths_squared(0.3, MAX_ABS, MAX_ABS)).all()
    assert np.isfinite(M.jacobian_determinant(0.3, MAX_ABS, MAX_ABS))
    for bad in (1e300, 10**400, 2 * MAX_ABS):
        with pytest.raises(ValueError, match="r must be at most"):
            M.leg_lengths_squared(0.3, bad, 0.1)


def test_aspect_and_label_on_sigma1_with_huge_g():
    """r = r_Gamma(psi) exactly with g = 1e90: singular, refused (not a NaN cast to int)."""
    psi = 0.3
    r = float(M.critical_r(psi))
    for f in (M.aspect, M.assembly_mode_label):
        with pytest.raises(ValueError, match="singular"):
            f(psi, r, 1e90)
    assert M.aspect(psi, r + 1.0, 1e90) in (-1, 1)


# ---------------------------------------------------------------- the planner
def _replayed(m, start, goal, **kw):
    plan = plan_path(m, start, goal, **kw)
    check_plan(m, plan, start, goal)
    check_route(m, plan)
    return plan


def test_reproducer_next_to_a_cusp_line():
    """Issue 13: a start within 1e-7 (in r) of the cusp line psi = -pi/12 of the paper's example."""
    start = [-0.26179938779914935, -0.17677659529663697, 0.4]
    goal = [-1.308996938995747, -0.8838834764831844, -0.3]
    assert abs(start[1] - float(M.critical_r(start[0]))) < 2e-7
    # the start's joint point is on C to 1e-7: check_route would see a crossing at its first
    # sample, so only the replay and the labels are checked
    for a, b in ((start, goal), (goal, start)):
        plan = plan_path(M, a, b)
        check_plan(M, plan, a, b)
        assert plan.labels[0] == M.assembly_mode_label(*a) and plan.labels[-1] == M.assembly_mode_label(*b)


@pytest.mark.parametrize("gap", [1e-6, 1e-7])
def test_starts_near_cusps_sigma1_and_sigma2(gap):
    rng = np.random.default_rng(3)
    for psi_c in sg.cusp_angles(M):
        for side in (1, -1):
            r = float(M.critical_r(psi_c)) + side * gap
            start = np.array([psi_c, r, 0.4])
            goal = am.start_with_label(M, M.aspect(*start), int(rng.integers(0, 4)))
            _replayed(M, start, goal)
    psi = 0.9  # near Sigma_1 away from the cusps, and near Sigma_2
    for start in ([psi, float(M.critical_r(psi)) + gap, 0.5], [psi, 1.3, gap]):
        goal = am.start_with_label(M, M.aspect(*start), 3)
        _replayed(M, np.array(start), goal)


@pytest.mark.parametrize("h", [1e-3, 1e-4, 1e-6])
def test_thin_triangles_every_label_pair(h):
    """Every pair plans, in few samples; replayed (and the route checked) where the replay's
    absolute tolerances are meaningful: at h = 1e-6, r is about 1e5 and g about 0.3."""
    m = Manipulator(1.0, 0.3, h)
    for asp in (1, -1):
        for ls, lg in itertools.product(range(4), repeat=2):
            start = am.start_with_label(m, asp, ls)
            goal = am.start_with_label(m, asp, lg, nu=9.0)
            plan = plan_path(m, start, goal)
            assert (plan.start_label, plan.goal_label) == (ls, lg) and len(plan) < 20_000
            if h >= 1e-3:
                check_plan(m, plan, start, goal)
                check_route(m, plan)


def test_scaled_manipulator_scales_the_plan():
    """x 3000: the defaults scale, so the plan is the original one with r, g and delta scaled."""
    k = 3000.0
    big = Manipulator(k, 0.0, k)
    assert plan_scale(big) == pytest.approx(k * plan_scale(M))
    start, goal = START * [1, k, k], GOAL * [1, k, k]
    plan = _replayed(big, start, goal)
    small = plan_path(M, START, GOAL)
    assert len(plan) == pytest.approx(len(small), rel=0.05)
    np.testing.assert_allclose(plan.waypoints / k**2, small.waypoints, rtol=1e-6, atol=1e-9)


def test_bounds_of_the_planner():
    with pytest.raises(ValueError, match=r"max_step = 1e-15 is too small.*use max_step >="):
        plan_path(M, START, GOAL, max_step=1e-15)
    with pytest.raises(ValueError, match="max_step must be at most"):
        plan_path(M, START, GOAL, max_step=10.0)
    with pytest.raises(ValueError, match=r"^nu = 1e\+80 is too large"):
        plan_path(M, START, GOAL, nu=1e80)
    with pytest.raises(ValueError, match=r"^margin must be at most"):
        plan_path(M, START, GOAL, margin=1e50)
    with pytest.raises(ValueError, match=r"^margin = 100000 is too large"):
        plan_path(M, START, GOAL, margin=1e5)
    for bad, err in ((np.inf, ValueError), (np.nan, ValueError), (1j, TypeError), (True, TypeError)):
        for name in ("nu", "margin", "max_step"):
            with pytest.raises(err, match=name):
                plan_path(M, START, GOAL, **{name: bad})
    # just within the bound on the samples
    plan = plan_path(M, START, GOAL, max_step=0.0005)
    assert len(plan) <= MAX_SAMPLES


def test_plan_copies_the_callers_arrays():
    start, goal = START.copy(), GOAL.copy()
    plan = plan_path(M, start, goal)
    start[:] = 0.0
    goal[:] = 0.0
    np.testing.assert_array_equal(plan.start, START)
    np.testing.assert_array_equal(plan.goal, GOAL)
