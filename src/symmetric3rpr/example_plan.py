r"""The plan of the paper's example (Section V, Figures 10-11): its start pose and the plan.

The paper plans, for :math:`b = h = 1`, :math:`d = 0`, from a start of label 3 with
:math:`\nu \le 7.99` (not given: :func:`example_start` computes one) to the goal
:math:`(\pi/4, 1.1, 0.4)` of Figure 10 (:func:`symmetric3rpr.example.goal_pose`), at the working
level :math:`\nu = 8` (:func:`paper_example_plan`). The constants are those of
:mod:`symmetric3rpr.example`; this module sits above :mod:`symmetric3rpr.planning`, which it calls.
"""

from __future__ import annotations

from . import example
from .assembly_modes import start_with_label
from .planning import plan_path
from .singularities import aspect

__all__ = ["example_start", "paper_example_plan"]


def example_start(m=None):
    r"""A start pose with label 3 for the paper's example, in the goal's aspect, with :math:`\nu \le 7.99`.

    The paper plans from "a position of the manipulator in the same aspect
    [as the goal], with :math:`\nu \le 7.99`" and label :math:`\ell = 3`, without
    giving it. The goal (:func:`symmetric3rpr.example.goal_pose`) has :math:`g > 0` and
    :math:`r > r_\Gamma(\psi)`. This start takes, in that aspect, the middle of the
    label-3 region of the :math:`(\psi, r)` plane (Figure 9): :math:`\psi` at the
    middle of the region's :math:`\psi` range, :math:`r` midway between
    :math:`\Gamma` and the characteristic curve :math:`c_+`, and :math:`g` such
    that :math:`\nu = 6` (or :math:`g = 0.3` if :math:`\nu = 6` would give less).
    :math:`\nu \le 7.99` is guaranteed for the paper's manipulator only.

    For :math:`b = h = 1`, :math:`d = 0` the region is :math:`19\pi/12 < \psi < 9\pi/4`
    above :math:`\Gamma` (Figure 9, :math:`g > 0`), whose middle is the cusp angle :math:`-\pi/12`
    (modulo :math:`2\pi`; there :math:`c_-` touches :math:`\Gamma` and the band between
    :math:`\Gamma` and :math:`c_+` is widest). The start is :math:`\psi = -\pi/12`,
    :math:`r = \sqrt2/8 \approx 0.177`, :math:`g \approx 0.468`, i.e.
    :math:`\rho^2 \approx (1, 3.366, 1.634)`, :math:`\nu = 6`,
    :math:`(\delta_2, \delta_3) \approx (0.592, 0.158)`.

    Parameters
    ----------
    m : Manipulator, optional
        Default: the paper's example, :math:`b = h = 1`, :math:`d = 0`.

    Returns
    -------
    ndarray, shape (3,)
        :math:`(\psi, r, g)` with :math:`\psi \in [-\pi/2, \pi/2)`.

    Examples
    --------
    :math:`\psi = -\pi/12`, :math:`r = \sqrt2/8`, :math:`\nu = 6`:

    >>> from symmetric3rpr import nu_delta_from_joint, paper_example
    >>> from symmetric3rpr.example_plan import example_start
    >>> start = example_start()
    >>> print(start.round(3))
    [-0.262  0.177  0.468]
    >>> round(float(nu_delta_from_joint(paper_example().leg_lengths_squared(*start))[0]), 6)
    6.0
    """
    m = example.manipulator_or_example(m)
    return start_with_label(m, aspect(m, *example.GOAL_POSE), example.START_LABEL, nu=example.START_NU)


def paper_example_plan(margin=0.1):
    r"""The paper's example plan (Section V, Figure 11): :math:`b = h = 1`, :math:`d = 0`, at :math:`\nu = 8`.

    From :func:`example_start` (label 3, :math:`\nu \le 7.99`) to
    :func:`symmetric3rpr.example.goal_pose` (label 0, :math:`\nu \approx 7.99`): rise to
    :math:`\nu = 8`, leave :math:`C` through arc 3, reach
    :math:`(\delta_2, \delta_3) \approx (-1.06, -1.06)`, come down to the goal.

    Examples
    --------
    >>> from symmetric3rpr.example_plan import paper_example_plan
    >>> plan = paper_example_plan()
    >>> plan.start_label, plan.goal_label, plan.nu
    (3, 0, 8.0)
    >>> print(plan.waypoints[-1].round(2))  # the goal's (delta2, delta3)
    [-1.06 -1.06]
    """
    m = example.paper_example()
    return plan_path(m, example_start(m), example.goal_pose(), margin=margin, nu=example.WORKING_NU)
