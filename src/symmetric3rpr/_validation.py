"""Input checks shared by the package: every error names the parameter and the rule."""

from __future__ import annotations

import numpy as np


def finite_array(name: str, value) -> np.ndarray:
    """Return ``value`` as a float array, or raise ValueError if it is not finite."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a real number or an array of real numbers") from exc
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite (got NaN or infinity)")
    return arr


def finite_scalar(name: str, value) -> float:
    """Return ``value`` as a Python float, or raise ValueError."""
    arr = finite_array(name, value)
    if arr.ndim != 0:
        raise ValueError(f"{name} must be a scalar, got an array of shape {arr.shape}")
    return float(arr)


def last_axis(name: str, value, size: int) -> np.ndarray:
    """Return a finite float array whose last axis has length ``size``."""
    arr = finite_array(name, value)
    if arr.ndim == 0 or arr.shape[-1] != size:
        raise ValueError(
            f"{name} must have shape ({size},) or (..., {size}), got shape {arr.shape}"
        )
    return arr
