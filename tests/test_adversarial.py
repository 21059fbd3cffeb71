"""Issues 13, 19, 20: every public function and method of the mathematics, fed hostile input.

The public API is read from the package: its modules (every public module that is not a
subpackage: plotting, widgets and symbolic are presentation and proofs), their ``__all__``
lists and :class:`Manipulator`'s public methods, so a new function is covered, or this file
fails until it is given valid arguments below. Each call either returns something finite (or,
where a function documents NaN padding, free of infinities) or raises exactly the exception
stated for that kind of bad value (:data:`BAD`: a wrong type is a TypeError, a bad value of
the right type a ValueError), raised by the package (not by numpy), whose message names the
parameter as a word (``g must ...``, ``rho1_sq = ...``), never "this is a bug"; no input
array is modified. Every boolean flag of the whole public API (a parameter whose default is a
bool) refuses what is not a bool with a TypeError naming it. The planner's robustness tests
are in tests/test_planning.py.
"""

import dataclasses
import importlib
import inspect
import pkgutil
import re
import traceback
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import symmetric3rpr
from symmetric3rpr import Manipulator, widgets
from symmetric3rpr import cells as cl
from symmetric3rpr import singularities as sg
from symmetric3rpr._validation import GEOMETRY_MAX, GEOMETRY_MIN, MAX_ABS
from symmetric3rpr.plotting import fig_deltoid, style

PACKAGE_DIR = Path(symmetric3rpr.__file__).parent
# The mathematics: every public module but the presentation layer (the plotting and widgets
# subpackages, and reporting: text for the book's pages, tested in tests/test_reporting.py).
PRESENTATION = {"reporting"}
MODULES = sorted(
    info.name
    for info in pkgutil.iter_modules(symmetric3rpr.__path__)
    if not info.ispkg and not info.name.startswith("_") and info.name not in PRESENTATION
)
M = Manipulator(1.0, 0.0, 1.0)
START = np.array(symmetric3rpr.example_plan.example_start(M))
GOAL = np.array(symmetric3rpr.example.GOAL_POSE)
# A slice with one cusp (beta_1 < rho1^2 < beta_2 = 0.25): cusp_loop_table's cheapest valid call.
ONE_CUSP = Manipulator(1.0, 1.7, 0.6)

# Valid arguments by parameter name; functions with other needs are in OVERRIDES.
VALID = {
    "m": M,
    "psi": 0.3,
    "r": 0.4,
    "g": 0.5,
    "phi": 1.0,
    "x": 0.2,
    "y": -0.3,
    "t": 0.7,
    "nu": 9.0,
    "rho1_sq": 2.0,
    "delta": np.array([0.1, 0.2]),
    "rho_sq": np.array([5.48, 1.2575, 1.2575]),
    "delta2": 0.1,
    "delta3": 0.2,
    "pose": np.array([0.3, 0.4, 0.5]),
    "poses": np.array([[0.3, 0.4, 0.5]]),
    "a3": 1.0,
    "a2": -2.0,
    "a1": 0.5,
    "a0": 0.3,
    "b": 1.0,
    "d": 0.0,
    "h": 1.0,
    "n": 101,
    "tol": 1e-9,
    "rtol": 1e-12,
    "psi_min": 0.0,
    "psi_max": 6.0,
    "aspect": 1,
    "label": 2,
    "start": START,
    "goal": GOAL,
    "margin": 0.1,
    "max_step": 0.01,
    "name": "start",
    "cusp": 1,
    "scale": 1.0,
    "g_from": 0.5,
    "g_to": 0.7,
    "waypoints": M.deltas(0.3, 0.4) + np.array([[0.0, 0.0], [0.05, 0.02]]),
    "plan": importlib.import_module("symmetric3rpr.loops").example_loop(),
    "cells": cl.slice_cells(M, 1.0),
    "limits": (0.0, 4.0),
    "rho_min": 0.0,
    "pose_a": START,
    "pose_b": GOAL,
    "rho_maxes": np.array([2.5, 3.0]),
    "samples": 181,
}
OMIT = object()
OVERRIDES = {
    "pose_values": {"pose": GOAL},
    "require_regular": {"pose": GOAL, "name": "pose"},
    "classify_pose": {"pose": GOAL},
    "plan_path": {"nu": OMIT, "limits": OMIT},
    "continue_poses": {"rho1_sq": OMIT},  # nu or rho1_sq, not both (tests/test_continuation.py: rho1_sq)
    "cusp_loop": {"rho1_sq": 4.0},
    "cusp_loop_table": {"m": ONE_CUSP, "rho1_sq": 0.1},
}
OPTIONAL_M = {"example_start", "is_paper_example", "manipulator_or_example"}  # None is the paper's example
NAN_PADDED = {
    "direct_kinematics",
    "real_cubic_roots",
    "s1_slice",
    "s2_slice",
    "nu_section",
    "classified_solutions",
    "loop_solutions",
    "psi_r_solutions",
    "mode_pair_strokes",  # NaN where two rows are not modes of one aspect
    "mode_change_stroke",  # NaN where no aspect has two modes
    "mode_change_chart",  # NaN outside the six-solution cells
}
OBJECTS = {"m", "plan", "cells"}  # not numbers: every hostile value is a TypeError
INTEGERS = {name for name, value in VALID.items() if isinstance(value, int) and not isinstance(value, bool)}
NOT_HOSTILE = {"name"}  # a string naming the pose in the messages
NONE_IS_DEFAULT = {
    ("paper_example_plan", "margin")
}  # passed on to plan_path, where None is the default margin

# Each hostile value with the exception a real-number parameter must raise and the one an
# integer parameter (INTEGERS) must raise; ACCEPTABLE: the value may also be accepted (a
# number or array of the right type), and if refused it is a ValueError.
ACCEPTABLE = "accepted or ValueError"
BAD = {
    "nan": (np.nan, ValueError, TypeError),
    "inf": (np.inf, ValueError, TypeError),
    "-inf": (-np.inf, ValueError, TypeError),
    "None": (None, TypeError, TypeError),
    "str": ("1", TypeError, TypeError),
    "complex": (1 + 1j, TypeError, TypeError),
    "complex array": (np.array([1 + 0j, 2 + 0j]), TypeError, TypeError),
    "bool": (True, TypeError, TypeError),
    "bool array": (np.array([True, False, True]), TypeError, TypeError),
    "bool in list": ([True, 0.1, 0.5], TypeError, TypeError),
    "object": (object(), TypeError, TypeError),
    "ragged": ([[0.1, 0.2, 0.3], [0.1, 0.2]], ValueError, TypeError),
    "empty": (np.array([]), ACCEPTABLE, TypeError),
    "shape": (np.zeros((2, 2, 5)), ACCEPTABLE, TypeError),
    "int": (2, ACCEPTABLE, ACCEPTABLE),
    "int array": (np.array([1, 2, 3]), ACCEPTABLE, TypeError),
    "float32": (np.float32(0.25), ACCEPTABLE, TypeError),
    "float32 array": (np.array([0.1, 0.2, 0.3], dtype=np.float32), ACCEPTABLE, TypeError),
    "fraction": (Fraction(1, 4), ACCEPTABLE, TypeError),
    "huge": (1e300, ValueError, TypeError),
    "huge int": (10**400, ValueError, ValueError),
    "large": (1e90, ACCEPTABLE, TypeError),
    "tiny": (1e-300, ACCEPTABLE, TypeError),
}
# What a flag refuses (a TypeError naming it), and what it takes.
NOT_FLAGS = {
    "str": "False",
    "None": None,
    "nan": np.nan,
    "int": 2,
    "zero": 0,
    "list": [False],
    "array": np.array(True),
}
FLAGS_TAKEN = (True, False, np.True_, np.False_)


def public_functions():
    """(qualified name, callable) of every public function and Manipulator method of the mathematics."""
    seen, out = set(), []
    for modname in MODULES:
        mod = importlib.import_module(
            f"symmetric3rpr.{modname}"
        )  # not every module is imported by the package
        for name in mod.__all__:
            obj = getattr(mod, name)
            if inspect.isfunction(obj) and obj not in seen:
                seen.add(obj)
                out.append((f"{modname}.{name}", obj))
    for name, _obj in inspect.getmembers(Manipulator, inspect.isfunction):
        if not name.startswith("_"):
            out.append((f"Manipulator.{name}", getattr(M, name)))
    return out


FUNCTIONS = public_functions()


def flags_of(func):
    """The boolean flags of ``func``: its parameters whose default is a bool."""
    try:
        params = inspect.signature(func).parameters.values()
    except (TypeError, ValueError):
        return []
    return [p.name for p in params if isinstance(p.default, bool)]


def valid_kwargs(qualname, func):
    short = qualname.split(".")[-1]
    kwargs = {}
    flags = flags_of(func)
    for p in inspect.signature(func).parameters.values():
        if p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
            continue
        if p.name in flags or (p.default is not inspect.Parameter.empty and p.name not in VALID):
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


def names(message, param):
    """Whether ``message`` names ``param`` as the messages do: the name as a whole word (``g``
    is not named by "together" nor by "log"), followed by "must", "=", "/", "is" or the end,
    or after "|" (``|a2/a3|``), or in a tuple that is then given (``(psi, r) = (0.3, 2)``)."""
    word = re.escape(param)
    alone = rf"(?<![\w.|]){word}(?= must\b| =|/| is\b|$)|\|{word}\b"
    in_tuple = rf"\((?:\w+, )*{word}(?:, \w+)*\) (?:=|must\b)"
    return re.search(f"{alone}|{in_tuple}", message) is not None


def raised_by_the_package(exc):
    """Whether the innermost frame of ``exc``'s traceback is in the package (not numpy's own error)."""
    frames = traceback.extract_tb(exc.__traceback__)
    return bool(frames) and Path(frames[-1].filename).resolve().is_relative_to(PACKAGE_DIR.resolve())


def call_checked(qualname, func, kwargs, bad_param=None, expected=None):
    """Call; an error must be ``expected`` (ValueError if ACCEPTABLE), raised by the package and
    naming ``bad_param``; a result must be finite, and is only allowed where ``expected`` is
    ACCEPTABLE; inputs unmodified."""
    copies = {k: v.copy() for k, v in kwargs.items() if isinstance(v, np.ndarray)}
    try:
        result = func(**kwargs)
    except (ValueError, TypeError) as exc:
        if bad_param is None:
            raise
        want = ValueError if expected is ACCEPTABLE else expected
        message = str(exc)
        assert isinstance(exc, want), f"{qualname}({bad_param}=...): {exc!r}, not a {want.__name__}"
        assert raised_by_the_package(exc), f"{qualname}: {message!r} was raised outside the package"
        assert names(message, bad_param), f"{qualname}: message {message!r} does not name {bad_param}"
        assert "this is a bug" not in message
        return None
    finally:
        for k, v in copies.items():
            np.testing.assert_array_equal(kwargs[k], v, err_msg=f"{qualname} modified {k}")
    assert bad_param is None or expected is ACCEPTABLE, (
        f"{qualname} accepted {bad_param}={kwargs[bad_param]!r}"
    )
    check_result(qualname.split(".")[-1], result)
    return result


def expected_error(short, param, bad, default):
    value, real, integer = BAD[bad]
    if value is None and (default is None or (short, param) in NONE_IS_DEFAULT):  # None may be taken
        return ACCEPTABLE
    if param in OBJECTS:
        return TypeError
    return integer if param in INTEGERS else real


def test_modules_come_from_the_package():
    """The modules are found, not listed: every public module of the mathematics, each with __all__."""
    assert {"coordinates", "kinematics", "cells", "planning", "loops", "example"} <= set(MODULES)
    for modname in MODULES:
        mod = importlib.import_module(f"symmetric3rpr.{modname}")
        assert mod.__all__, modname
    for name in symmetric3rpr.__all__:
        assert hasattr(symmetric3rpr, name)


def test_names_matches_a_word():
    """The check of the messages: ``g`` is not named by numpy's broadcasting error (issue 19)."""
    assert not names("operands could not be broadcast together with shapes (3,1) (2,2,5)", "g")
    assert not names("log of a negative number", "g")
    assert names("g must be a number or a 1-D array, got an array of shape (2, 2, 5)", "g")
    assert names("max_step = 1e-15 is too small", "max_step")
    assert names("(psi, r) = (2, 0.4) must solve", "r")
    assert not names("pose must be one pose (psi, r, g), shape (3,)", "g")
    assert names("a2/a3 must be at most 1e+50", "a3") and names("got |a2/a3| = 10^90", "a2")
    assert not names("rho1_sq must be positive", "rho1") and not names("the plan's rho_sq", "rho")


@pytest.mark.parametrize("qualname, func", FUNCTIONS, ids=[q for q, _ in FUNCTIONS])
def test_valid_call_is_finite(qualname, func):
    call_checked(qualname, func, valid_kwargs(qualname, func))


def _cases():
    for q, f in FUNCTIONS:
        defaults = {p.name: p.default for p in inspect.signature(f).parameters.values()}
        for p in valid_kwargs(q, f):
            if p in NOT_HOSTILE or (p == "m" and q.split(".")[-1] in OPTIONAL_M):
                continue
            for b in BAD:
                yield q, f, p, b, expected_error(q.split(".")[-1], p, b, defaults[p])


CASES = list(_cases())


@pytest.mark.parametrize(
    "qualname, func, param, bad, expected", CASES, ids=[f"{q}-{p}-{b}" for q, _, p, b, _ in CASES]
)
def test_hostile_argument(qualname, func, param, bad, expected):
    kwargs = valid_kwargs(qualname, func)
    kwargs[param] = BAD[bad][0]
    call_checked(qualname, func, kwargs, bad_param=param, expected=expected)


def _everything_public():
    """(qualified name, callable) of every public function and class (its constructor) of the whole package."""
    out = {}
    for info in pkgutil.walk_packages(symmetric3rpr.__path__, "symmetric3rpr."):
        if any(part.startswith("_") for part in info.name.split(".")):
            continue
        mod = importlib.import_module(info.name)
        for name in getattr(mod, "__all__", []):
            obj = getattr(mod, name)
            if inspect.isfunction(obj):
                out.setdefault(obj, f"{info.name}.{name}")
            elif inspect.isclass(obj):
                out.setdefault(obj, f"{info.name}.{name}")
                for key, member in vars(obj).items():  # no public method has a flag today
                    assert key.startswith("_") or not inspect.isfunction(member) or not flags_of(member), key
    return [(q, f) for f, q in out.items()]


FLAG_CASES = [(q, f, p) for q, f in _everything_public() for p in flags_of(f)]


def test_every_flag_is_found():
    """The flags of issue 20 and the plots' are among those checked."""
    found = {(q.split(".")[-1], p) for q, _, p in FLAG_CASES}
    assert {
        ("slice_cells", "by_labels"),
        ("section_cells", "by_labels"),
        ("real_cubic_roots", "sort"),
        ("cusp_loop", "encircle"),
        ("draw_manipulator", "label_points"),
        ("SliceExplorer", "shade_cells"),
        ("cubic_discriminant", "with_scale"),
    } <= found


@pytest.mark.parametrize("qualname, func, flag", FLAG_CASES, ids=[f"{q}-{p}" for q, _, p in FLAG_CASES])
def test_flag_is_a_bool(qualname, func, flag):
    """A flag is True or False (NumPy's too); anything else is a TypeError naming it, checked
    before any other work (the other arguments are valid ones, or a placeholder)."""
    params = inspect.signature(func).parameters
    kwargs = {
        p.name: VALID.get(p.name, object())
        for p in params.values()
        if p.default is inspect.Parameter.empty and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
    }
    for label, bad in NOT_FLAGS.items():
        with pytest.raises(TypeError, match=rf"^{flag} must be True or False \(a bool\), got ") as info:
            func(**kwargs, **{flag: bad})
        assert raised_by_the_package(info.value), label


@pytest.mark.parametrize(
    "qualname, func, flag",
    [c for c in FLAG_CASES if c[0].split(".")[1] in MODULES],
    ids=[f"{q}-{p}" for q, _, p in FLAG_CASES if q.split(".")[1] in MODULES],
)
def test_flag_takes_numpy_bools(qualname, func, flag):
    """The mathematics' flags take NumPy's booleans as Python's (the same result)."""
    kwargs = valid_kwargs(qualname, func)
    results = [func(**kwargs, **{flag: value}) for value in FLAGS_TAKEN]
    for python, numpy in ((results[0], results[2]), (results[1], results[3])):
        for a, b in zip(leaves(python), leaves(numpy), strict=True):
            np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("bad", [None, "m", (1, 0, 1), 1.0])
@pytest.mark.parametrize(
    "qualname, func",
    [(q, f) for q, f in FUNCTIONS if "m" in valid_kwargs(q, f) and q.split(".")[-1] not in OPTIONAL_M],
    ids=[q for q, f in FUNCTIONS if "m" in valid_kwargs(q, f) and q.split(".")[-1] not in OPTIONAL_M],
)
def test_not_a_manipulator(qualname, func, bad):
    """One rule, one wording, one exception wherever a manipulator enters (issue 19)."""
    kwargs = valid_kwargs(qualname, func)
    kwargs["m"] = bad
    with pytest.raises(TypeError, match=rf"^m must be a Manipulator, got {type(bad).__name__}$"):
        func(**kwargs)


def test_not_a_manipulator_in_the_plots_and_explorers():
    """The plots and the explorers refuse a manipulator with the same TypeError (they were ValueErrors)."""
    calls = [
        fig_deltoid,
        widgets.slice_explorer,
        widgets.assembly_mode_explorer,
        symmetric3rpr.example.manipulator_or_example,
    ]
    for call in calls:
        with pytest.raises(
            TypeError, match=r"^m must be a Manipulator \(or None for the paper's example\), got str$"
        ):
            call("paper")
    with pytest.raises(TypeError, match=r"^m must be a Manipulator, got tuple$"):
        style.check_manipulator((1, 0, 1))


@settings(max_examples=40, deadline=None)
@given(
    st.lists(
        st.one_of(
            st.floats(allow_nan=True, allow_infinity=True),
            st.integers(-(10**400), 10**400),
            st.complex_numbers(),
            st.booleans(),
            st.none(),
            st.text(max_size=3),
        ),
        max_size=4,
    )
)
def test_hypothesis_arrays(values):
    """Arbitrary lists of mixed Python values as the array arguments of the coordinate changes:
    a boolean, string, None or complex number anywhere is a TypeError; a NaN, infinity or
    integer beyond the bound a ValueError; otherwise the call succeeds."""
    wrong_type = any(v is None or isinstance(v, (bool, str, complex)) for v in values)
    bad_value = any(
        isinstance(v, (int, float)) and not isinstance(v, bool) and not abs(v) <= MAX_ABS for v in values
    )
    expected = TypeError if wrong_type else ValueError if bad_value else ACCEPTABLE
    for func, kwargs in (
        (symmetric3rpr.wrap_psi, {"psi": values}),
        (M.deltas, {"psi": values, "r": 0.2}),
        (symmetric3rpr.canonical_pose, {"psi": values, "r": 0.1, "g": 0.2}),
    ):
        result = call_checked(func.__name__, func, kwargs, bad_param="psi", expected=expected)
        assert (result is not None) == (expected is ACCEPTABLE)


# ------------------------------------------------------------------ the bounds
def test_geometry_bounds_both_sides():
    for b, d, h in (
        (GEOMETRY_MIN, 0.0, 1.0),
        (GEOMETRY_MAX, GEOMETRY_MAX, -GEOMETRY_MAX),
        (1.0, 0.3, GEOMETRY_MIN),
    ):
        m = Manipulator(b, d, h)
        assert np.all(np.isfinite(sg.cusp_points(m))) and np.all(np.isfinite(m.bifurcation_values()))
    for (b, d, h), name in (
        ((GEOMETRY_MIN / 2, 0, 1), "b"),
        ((1, 2 * GEOMETRY_MAX, 1), "d"),
        ((1, 0, GEOMETRY_MIN / 2), "h"),
        ((1, 0, -2 * GEOMETRY_MAX), "h"),
    ):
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
