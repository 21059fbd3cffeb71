r"""Symmetric planar 3-RPR manipulators: kinematics, singular surfaces, cusps and assembly modes.

A companion to M. Coste, P. Wenger, D. Chablat, "Singular surfaces and cusps in
symmetric planar 3-RPR manipulators". Equation numbers in the docstrings are
the paper's.
"""

from . import (
    assembly_modes,
    cells,
    coordinates,
    cusps,
    example,
    kinematics,
    loops,
    planning,
    segments,
    singularities,
    strokes,
    surfaces,
)
from .coordinates import *  # noqa: F403 -- the names of coordinates.__all__, listed below
from .example import GOAL_POSE, paper_example
from .kinematics import Manipulator
from .planning import PathPlan, minimal_stroke, plan_path
from .strokes import mode_change_stroke, reachable_modes

__all__ = [
    "Manipulator",
    *coordinates.__all__,
    "plan_path",
    "PathPlan",
    "reachable_modes",
    "minimal_stroke",
    "mode_change_stroke",
    "paper_example",
    "GOAL_POSE",
    "coordinates",
    "kinematics",
    "singularities",
    "cusps",
    "surfaces",
    "assembly_modes",
    "cells",
    "planning",
    "segments",
    "strokes",
    "loops",
    "example",
]

__version__ = "0.1.0"
