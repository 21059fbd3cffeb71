r"""Symmetric planar 3-RPR manipulators: kinematics, singular surfaces, cusps and assembly modes.

A companion to M. Coste, P. Wenger, D. Chablat, "Singular surfaces and cusps in
symmetric planar 3-RPR manipulators". Equation numbers in the docstrings are
the paper's.
"""

from .coordinates import canonical_pose, from_rigid_motion, to_rigid_motion, wrap_psi
from .kinematics import Manipulator

__all__ = [
    "Manipulator",
    "to_rigid_motion",
    "from_rigid_motion",
    "wrap_psi",
    "canonical_pose",
    "plan_path",
    "paper_example",
]

__version__ = "0.1.0"


def paper_example():
    """The manipulator of the paper's example (Section III-C): b = 1, d = 0, h = 1."""
    return Manipulator(1.0, 0.0, 1.0)


def __getattr__(name):
    # plan_path lives in symmetric3rpr.planning (Section V); imported on first use.
    if name == "plan_path":
        from .planning import plan_path

        return plan_path
    raise AttributeError(f"module 'symmetric3rpr' has no attribute {name!r}")
