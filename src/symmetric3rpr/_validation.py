r"""Input checks shared by the package: every error names the parameter and the rule.

What the package accepts (one function here per kind of input):

* **numbers** (:func:`finite_scalar`) and **arrays of numbers** (:func:`finite_array`,
  :func:`last_axis`): Python or NumPy integers and floats of any precision (converted to
  float64), finite, of absolute value at most :data:`MAX_ABS` = 1e100, so that products of
  three of them (the leg lengths (4)-(6), the jacobian determinant, the cubic (9)) stay
  finite. Complex
  numbers and arrays, booleans, strings, ``None`` and other objects are refused with a
  TypeError; NaN, infinities and values beyond :data:`MAX_ABS` with a ValueError.
  Booleans are refused inside arrays and sequences too (``[True, 2, 3]``); a ragged
  sequence is a ValueError (its shape), a sequence of :class:`fractions.Fraction` or other
  real numbers is accepted as a single one is.
* **flags** (:func:`flag`): ``True`` or ``False`` (Python or NumPy booleans); anything else,
  ``None``, ``0``, ``"False"`` or ``[False]`` included, is a TypeError naming the flag.
* **manipulators** (:func:`manipulator`, :func:`takes_manipulator`): a
  :class:`~symmetric3rpr.kinematics.Manipulator`, else a TypeError "m must be a
  Manipulator, got ..." wherever it enters (the mathematics, the plots, the explorers).
* **levels** (:func:`level`): a number in a documented range that scales with the
  manipulator, checked before any work, the message giving the range and the value as
  received.
* **counts** (:func:`count`): integers (not booleans) in a stated range.
* **tolerances** (:func:`tolerance`): nonnegative finite numbers at most 1.
* **geometries** (:func:`geometry`): :math:`b > 0`, :math:`h \neq 0` and
  :data:`GEOMETRY_MIN` :math:`\le b, |h| \le` :data:`GEOMETRY_MAX`,
  :math:`|d| \le` :data:`GEOMETRY_MAX`: the formulas of the paper (equations (9), (11),
  (14)) then stay within floating point (their terms are products of at most four of
  :math:`b, d, h` and the pose).
"""

from __future__ import annotations

import functools
import numbers
import reprlib

import numpy as np

MAX_ABS = 1e100
"""Largest absolute value accepted for a number: products of three such numbers stay finite."""

GEOMETRY_MIN = 1e-6
"""Least accepted :math:`b` and :math:`|h|` of a manipulator."""

GEOMETRY_MAX = 1e6
"""Largest accepted :math:`b`, :math:`|d|` and :math:`|h|` of a manipulator."""

_REAL_KINDS = "iuf"


def _type_error(name, value, what=None):
    what = type(value).__name__ if what is None else what
    return TypeError(f"{name} must be a real number or an array of real numbers, got {what}")


_NOT_REAL = (str, bytes, bool, np.bool_, complex, np.complexfloating)
_PLAIN_NUMBERS = (float, int, np.float64)  # exactly these types (a bool is not an int here)


def _bad_item(value, depth=0):
    """The type name of the first boolean, string, complex or None inside a (nested) list or tuple, or None.

    NumPy turns ``[True, 2, 3]`` into integers and ``[1j, 2]`` into complex numbers; this finds
    what it would hide. The walk is bounded by the sequence (and by 64 levels of nesting).
    """
    if depth > 64:
        return None
    for item in value:
        if item is None or isinstance(item, _NOT_REAL):
            return type(item).__name__
        if isinstance(item, np.ndarray) and item.dtype.kind not in _REAL_KINDS + "O":
            return f"an array of {item.dtype}"
        if isinstance(item, (list, tuple)):
            found = _bad_item(item, depth + 1)
            if found is not None:
                return found
    return None


def finite_array(name: str, value, max_abs: float = MAX_ABS) -> np.ndarray:
    """Return ``value`` as a float64 array: finite, real, of absolute value at most ``max_abs``.

    TypeError for ``None``, booleans (alone or inside a sequence or array), strings, complex
    numbers and arrays, and objects that are not numbers; ValueError for a ragged sequence,
    NaN, infinities and values beyond ``max_abs``. The result is a new array (the caller's
    array is never modified through it).
    """
    if type(value) in _PLAIN_NUMBERS and -max_abs <= value <= max_abs:  # a plain number, no array to walk
        return np.array(float(value))  # (NaN and infinities fail the test: the general path's messages)
    if type(value) is np.ndarray and value.dtype == np.float64:  # the common case, checked at once
        arr = value.copy()
        top = float(np.abs(arr).max()) if arr.size else 0.0  # NaN if any is NaN
        if top <= max_abs:
            return arr
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"{name} must be finite (got NaN or infinity)")
        raise ValueError(f"{name} must be at most {max_abs:g} in absolute value, got {top:g}")
    if value is None or isinstance(value, (str, bytes, bool, np.bool_)):
        raise _type_error(name, value)
    if isinstance(value, (list, tuple)):
        found = _bad_item(value)
        if found is not None:
            raise _type_error(name, value, f"a {type(value).__name__} holding {found}")
    try:
        arr = np.array(value)
    except ValueError as exc:  # ragged sequences
        raise ValueError(
            f"{name} must be a rectangular array of real numbers (its rows differ in length)"
        ) from exc
    except (TypeError, OverflowError) as exc:
        raise _type_error(name, value) from exc
    if arr.dtype.kind == "O":
        for item in arr.flat:
            if item is None or isinstance(item, _NOT_REAL) or not isinstance(item, numbers.Real):
                raise _type_error(name, value, f"an array holding {type(item).__name__}")
        try:
            arr = arr.astype(float)
        except OverflowError as exc:  # a Python int beyond the floats
            raise ValueError(
                f"{name} must be at most {max_abs:g} in absolute value, got a number beyond the floats"
            ) from exc
    elif arr.dtype.kind not in _REAL_KINDS:
        raise _type_error(name, value, type(value).__name__ if arr.ndim == 0 else f"an array of {arr.dtype}")
    arr = arr.astype(float, copy=False)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite (got NaN or infinity)")
    if arr.size and np.max(np.abs(arr)) > max_abs:
        raise ValueError(f"{name} must be at most {max_abs:g} in absolute value, got {np.max(np.abs(arr)):g}")
    return arr


def finite_scalar(name: str, value, max_abs: float = MAX_ABS) -> float:
    """Return ``value`` as a Python float (see :func:`finite_array`), or raise."""
    arr = finite_array(name, value, max_abs)
    if arr.ndim != 0:
        raise ValueError(f"{name} must be a scalar, got an array of shape {arr.shape}")
    return float(arr)


def finite_vector(name: str, value, max_abs: float = MAX_ABS) -> np.ndarray:
    """A number or a 1-D array of numbers, as a 1-D float array (see :func:`finite_array`), or raise."""
    arr = finite_array(name, value, max_abs)
    if arr.ndim > 1:
        raise ValueError(f"{name} must be a number or a 1-D array, got an array of shape {arr.shape}")
    return np.atleast_1d(arr)


def positive_scalar(name: str, value, max_abs: float = MAX_ABS) -> float:
    """A finite number > 0 (see :func:`finite_scalar`)."""
    x = finite_scalar(name, value, max_abs)
    if x <= 0:
        raise ValueError(f"{name} must be positive, got {x!r}")
    return x


def last_axis(name: str, value, size: int) -> np.ndarray:
    """Return a finite float array whose last axis has length ``size``."""
    arr = finite_array(name, value)
    if arr.ndim == 0 or arr.shape[-1] != size:
        raise ValueError(f"{name} must have shape ({size},) or (..., {size}), got shape {arr.shape}")
    return arr


def count(name: str, n, minimum: int, maximum: int = 10**7) -> int:
    """An integer (not a boolean) with ``minimum <= n <= maximum``."""
    if isinstance(n, (bool, np.bool_)) or not isinstance(n, (int, np.integer)):
        raise TypeError(f"{name} must be an integer, got {type(n).__name__}")
    if not minimum <= n <= maximum:
        raise ValueError(f"{name} must be an integer >= {minimum} and <= {maximum}, got {n!r}")
    return int(n)


def choice(name: str, value, options) -> int:
    """An integer (not a boolean) among ``options``."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} must be an integer, one of {tuple(options)}, got {type(value).__name__}")
    if value not in options:
        raise ValueError(f"{name} must be one of {tuple(options)}, got {value!r}")
    return int(value)


def tolerance(name: str, value) -> float:
    """A tolerance: a finite number with ``0 <= value <= 1``."""
    x = finite_scalar(name, value)
    if not 0 <= x <= 1:
        raise ValueError(f"{name} must be a tolerance between 0 and 1, got {x!r}")
    return x


def geometry(b, d, h) -> tuple[float, float, float]:
    """The checked geometry ``(b, d, h)`` of a manipulator (see the module docstring for the range)."""
    b = finite_scalar("b", b)
    d = finite_scalar("d", d)
    h = finite_scalar("h", h)
    if b <= 0:
        raise ValueError(f"b must be positive (the length A1A2), got b={b}")
    if h == 0:
        raise ValueError("h must be nonzero: h = 0 makes the base triangle flat")
    for key, value in (("b", b), ("h", abs(h))):
        if not GEOMETRY_MIN <= value <= GEOMETRY_MAX:
            raise ValueError(
                f"{key} must satisfy {GEOMETRY_MIN:g} <= |{key}| <= {GEOMETRY_MAX:g} (beyond, the formulas "
                f"of the paper leave floating point), got {key}={value:g}"
            )
    if abs(d) > GEOMETRY_MAX:
        raise ValueError(f"d must satisfy |d| <= {GEOMETRY_MAX:g}, got d={d:g}")
    return b, d, h


ROOT_BOUNDS = (1e50, 1e100, 1e150)
"""The largest :math:`|a_2/a_3|`, :math:`|a_1/a_3|`, :math:`|a_0/a_3|` of a cubic accepted by
:func:`symmetric3rpr.kinematics.real_cubic_roots`: roots up to about 1e50, whose closed form
(products of up to six monic coefficients' roots) stays within floating point."""


def root_bound(a3, a2, a1, a0) -> None:
    """ValueError naming the coefficients unless ``|a_i| <= ROOT_BOUNDS[k] * |a3|`` (arrays of one shape).

    Checked without dividing (no overflow for any finite coefficients).
    """
    scale = np.abs(a3)
    for name, coef, bound in zip(("a2", "a1", "a0"), (a2, a1, a0), ROOT_BOUNDS, strict=True):
        bad = np.abs(coef) > bound * scale
        if np.any(bad):
            with np.errstate(divide="ignore"):
                ratio = np.max(np.log10(np.abs(coef[bad])) - np.log10(scale[bad]))
            raise ValueError(
                f"{name}/a3 must be at most {bound:g} in absolute value (the roots of the cubic at most "
                f"about {ROOT_BOUNDS[0]:g}; beyond, its closed form leaves floating point), "
                f"got |{name}/a3| = 10^{ratio:.1f}"
            )


def flag(name: str, value) -> bool:
    """``value`` as a bool: ``True`` or ``False`` (NumPy's booleans too), else a TypeError naming ``name``."""
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(
            f"{name} must be True or False (a bool), got {type(value).__name__} {reprlib.repr(value)}"
        )
    return bool(value)


def level(name: str, value, high: float, scale: float, unit: str, low: float = 0.0, floor: float = 0.0):
    """A positive level at most ``high * scale**2`` and at least ``max(low * scale**2, floor)``: a
    range that scales with the manipulator, ``unit`` saying what ``scale`` is (e.g.
    ``"length_scale(m)"``), with an absolute ``floor`` where a computation's resolution does not.

    ValueError naming ``name``, giving the range and the value as received; TypeError as
    :func:`finite_scalar`.
    """
    x = finite_scalar(name, value)
    lo, hi = max(low * scale * scale, floor), high * scale * scale
    if not (x > 0 and lo <= x <= hi):
        least = f"max({low:g} * {unit}^2, {floor:g})" if floor > 0 else f"{low:g} * {unit}^2"
        within = f"between {least} = {lo:.6g} and" if lo > 0 else "positive and at most"
        raise ValueError(
            f"{name} must be {within} {high:g} * {unit}^2 = {hi:.6g} (the range where the computation "
            f"is resolved in floating point), got {name} = {reprlib.repr(value)}"
        )
    return x


class ManipulatorBase:
    """Base class of :class:`symmetric3rpr.kinematics.Manipulator`, so that every layer can check the type."""

    __slots__ = ()


def manipulator(value, name: str = "m", or_none: bool = False):
    """``value`` if it is a Manipulator (or None, with ``or_none``), else a TypeError naming ``name``.

    The one check of a manipulator argument: every entry (the mathematics, the plots, the
    explorers) raises the same TypeError with the same words.
    """
    if value is None and or_none:
        return None
    if not isinstance(value, ManipulatorBase):
        alternative = " (or None for the paper's example)" if or_none else ""
        raise TypeError(f"{name} must be a Manipulator{alternative}, got {type(value).__name__}")
    return value


def takes_manipulator(func):
    """Decorator: TypeError naming ``m`` (:func:`manipulator`) unless the first argument is a Manipulator."""

    @functools.wraps(func)
    def checked(m, *args, **kwargs):
        return func(manipulator(m), *args, **kwargs)

    return checked
