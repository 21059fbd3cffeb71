r"""The paper's example, in one place (Sections III-C and V).

The manipulator :math:`b = 1, d = 0, h = 1` (Section III-C, where :math:`C` is a
hypocycloid), the goal pose :math:`(\psi, r, g) = (\pi/4, 1.1, 0.4)` of Figure 10,
the label 3 of the start of Section V (the paper gives its label and
:math:`\nu \le 7.99`, not the pose), the level :math:`\nu = 6` at which
:func:`symmetric3rpr.example_plan.example_start` places it and the working level
:math:`\nu = 8` of the plan of Figure 11. Every default "the paper's example" of the
package comes from here; the start pose and the plan themselves are computed by
:mod:`symmetric3rpr.example_plan`.
"""

from __future__ import annotations

import numpy as np

from ._validation import manipulator
from .kinematics import Manipulator

__all__ = [
    "GEOMETRY",
    "GOAL_POSE",
    "START_LABEL",
    "START_NU",
    "WORKING_NU",
    "paper_example",
    "goal_pose",
    "is_paper_example",
    "manipulator_or_example",
]

GEOMETRY = (1.0, 0.0, 1.0)
""":math:`(b, d, h)` of the paper's example (Section III-C)."""

GOAL_POSE = (np.pi / 4, 1.1, 0.4)
r"""The goal pose :math:`(\psi, r, g)` of Section V, Figure 10."""

START_LABEL = 3
"""The label of the start of the paper's plan (Section V)."""

START_NU = 6.0
r"""The level :math:`\nu` of the example start (the paper asks only :math:`\nu \le 7.99`)."""

WORKING_NU = 8.0
r"""The working level :math:`\nu` of the paper's plan (Section V, Figure 11)."""


def paper_example():
    """The manipulator of the paper's example (Section III-C): b = 1, d = 0, h = 1.

    Examples
    --------
    >>> from symmetric3rpr import paper_example
    >>> paper_example()
    Manipulator(b=1, d=0, h=1)
    """
    return Manipulator(*GEOMETRY)


def goal_pose():
    r"""The goal pose of Figure 10 as an array (3,): :math:`(\pi/4, 1.1, 0.4)`.

    Examples
    --------
    The paper gives its leg lengths, :math:`\rho_1 \approx 2.34`, :math:`\rho_2 = \rho_3 \approx 1.12`,
    and :math:`\nu \approx 7.99` (Section V):

    >>> import numpy as np
    >>> from symmetric3rpr import nu_delta_from_joint, paper_example
    >>> from symmetric3rpr.example import goal_pose
    >>> rho_sq = paper_example().leg_lengths_squared(*goal_pose())
    >>> print(np.sqrt(rho_sq).round(2))
    [2.34 1.12 1.12]
    >>> round(float(nu_delta_from_joint(rho_sq)[0]), 2)
    7.99
    """
    return np.array(GOAL_POSE)


def is_paper_example(m):
    """Whether ``m`` is the manipulator of the paper's example.

    The example of Section III-C: :math:`b = 1`, :math:`d = 0`, :math:`h = 1`.
    """
    return isinstance(m, Manipulator) and (m.b, m.d, m.h) == GEOMETRY


def manipulator_or_example(m=None, name="m"):
    """``m`` itself, or the paper's example if ``m`` is None; TypeError naming ``name`` otherwise.

    The example of Section III-C: :math:`b = 1`, :math:`d = 0`, :math:`h = 1`. The check is
    ``symmetric3rpr._validation.manipulator``, the one of every entry.
    """
    if m is None:
        return paper_example()
    return manipulator(m, name, or_none=True)
