"""Shared fixtures and hypothesis strategies."""

import os

import numpy as np
import pytest
from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

from symmetric3rpr import Manipulator

# Three profiles over the same strategies (so the random draws are ones the thorough runs cover).
# ci, the default (`make test`, `make unit`, CI): the same 60 examples on every run, so a user's
# test run never fails at random; dev (`HYPOTHESIS_PROFILE=dev`): 30 new random examples per
# test on every run, to keep finding edge cases; thorough (`HYPOTHESIS_PROFILE=thorough make
# unit`): 2,000 new random examples, to hunt assumptions that do not hold, run before a landing.
_COMMON = {"deadline": None, "suppress_health_check": [HealthCheck.too_slow]}
settings.register_profile("ci", max_examples=60, derandomize=True, database=None, **_COMMON)
settings.register_profile("dev", max_examples=30, **_COMMON)
settings.register_profile("thorough", max_examples=2000, **_COMMON)
PROFILE = os.environ.get("HYPOTHESIS_PROFILE") or "ci"
if PROFILE not in ("ci", "dev", "thorough"):
    raise ValueError(f"HYPOTHESIS_PROFILE must be ci, dev or thorough, not {PROFILE!r}")
settings.load_profile(PROFILE)


def fewer_examples(factor, floor=12):
    """Settings for a slow property test: the profile's max_examples divided by factor, at least floor."""
    return settings(max_examples=max(floor, settings.default.max_examples // factor))


# Named geometries: the paper's example and the cases that stress the formulas.
GEOMETRIES = [
    Manipulator(1.0, 0.0, 1.0),  # the paper's example
    Manipulator(1.0, -0.7, 0.4),  # d < 0
    Manipulator(1.0, 1.6, 0.8),  # d > b
    Manipulator(2.0, 0.9, 0.05),  # small h
    Manipulator(0.7, 0.35, -1.3),  # h < 0, d = b/2
    Manipulator(1.3, 2.2, 2.5),
]


def geometries():
    """Random geometries (b, d, h): d < 0, 0 <= d <= b and d > b, small |h| and either sign of h."""
    return st.tuples(
        st.floats(0.3, 3.0),
        st.floats(-2.5, 4.0),
        st.one_of(st.floats(0.05, 3.0), st.floats(-3.0, -0.05)),
    ).map(lambda t: Manipulator(*t))


def poses():
    """Random poses (psi, r, g) with psi in [-pi/2, pi/2) and moderate r, g."""
    return st.tuples(
        st.floats(-np.pi / 2, np.pi / 2, exclude_max=True),
        st.floats(-3.0, 3.0),
        st.floats(-3.0, 3.0),
    )


@pytest.fixture
def example():
    """The manipulator of the paper's example, b = 1, d = 0, h = 1."""
    return Manipulator(1.0, 0.0, 1.0)


def pose_distance(p, q):
    """Max-norm distance between poses with psi in [-pi/2, pi/2), modulo the identification
    (psi, r, g) = (psi + pi, -r, -g) (which matters for psi near +-pi/2)."""
    p = np.asarray(p, dtype=float)
    q = np.asarray(q, dtype=float)
    dpsi = np.abs(p[..., 0] - q[..., 0])
    same = np.maximum.reduce([dpsi, np.abs(p[..., 1] - q[..., 1]), np.abs(p[..., 2] - q[..., 2])])
    flipped = np.maximum.reduce(
        [np.abs(dpsi - np.pi), np.abs(p[..., 1] + q[..., 1]), np.abs(p[..., 2] + q[..., 2])]
    )
    return np.minimum(same, flipped)
