r"""The solutions of the direct kinematics along a loop about a cusp (Section IV).

A loop of :func:`symmetric3rpr.planning.cusp_loop` stays in a slice :math:`\rho_1^2 = c`
and goes once round a cusp of it. At a joint point the direct kinematics has a pair of
solutions :math:`(\psi, r, \pm g)` for each real root :math:`\psi` of the cubic (9)
(:math:`r` by (10), :math:`g` by (4)), one in each aspect: three roots inside the cusp's
wedge, one outside :math:`C`, so three solutions of each aspect inside, one outside. Along
the loop the manipulator is in one of its aspect (the pose continued by the planner). The
other two exist only inside the wedge: where the loop crosses a branch of :math:`C` their
roots merge (a double root of (9), on :math:`\Gamma`: :math:`r = r_\Gamma(\psi)`, on
:math:`\Sigma_1`), once as the loop leaves the wedge, and a pair is born again as it comes
back in through the other branch. At the end the manipulator is in one of the two it was
not in at the start: the assembly mode has changed at the same leg lengths.
:func:`loop_solutions` lays this out sample by sample; the plotting and the explorers draw
what it returns.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .example import paper_example
from .planning import PathPlan, cusp_loop
from .planning import _shifted as _near  # (psi + k pi, (-1)^k r, (-1)^k g) with psi nearest a given one
from .singularities import jacobian_determinant

__all__ = ["LoopSolutions", "loop_solutions", "example_loop", "EXAMPLE_LOOP_RHO1_SQ", "EXAMPLE_LOOP_CUSP"]

EXAMPLE_LOOP_RHO1_SQ = 4.0
r"""The slice :math:`\rho_1^2 = 4` of the paper's example, above :math:`\beta_3 = 2`: three cusps."""

EXAMPLE_LOOP_CUSP = 1
"""The cusp of the book's loop (numbered as ``cusp_angles`` numbers them)."""


@dataclass(frozen=True, eq=False)
class LoopSolutions:
    r"""The solutions of one aspect of the direct kinematics at every sample of a loop.

    Attributes
    ----------
    plan : PathPlan
        The loop (from :func:`~symmetric3rpr.planning.cusp_loop`).
    poses : ndarray, shape (N, 3, 3)
        ``poses[i, 0]`` is the pose the manipulator is in (``plan.poses[i]``);
        ``poses[i, 1:]`` are the other solutions of the same aspect at ``plan.rho_sq[i]``
        (one for each of the other two roots of (9)), rows of NaN where there are none
        (outside :math:`C`). Where the loop crosses :math:`C` their :math:`(\psi, r)` merge
        (a double root of (9), on :math:`\Gamma`) and their :math:`g` are opposite: each
        meets there the other's mirror image :math:`g \mapsto -g`, of the other aspect. Each is written
        :math:`(\psi + k\pi, (-1)^k r, (-1)^k g)` (the same pose) with the :math:`k` that
        puts its :math:`\psi` in :math:`(\psi_0, \psi_0 + \pi)`, :math:`\psi_0` the
        manipulator's, and the two are in increasing :math:`\psi`. The three roots of (9)
        are distinct inside the wedge, so they keep their order modulo :math:`\pi`: the
        columns and their :math:`\psi` are continuous between the crossings.
    count : ndarray of int, shape (N,)
        The number of real solutions in the aspect (of real roots of (9)): 3 inside the
        wedge, 1 outside :math:`C`.
    crossings : ndarray of int, shape (K,)
        The samples ``i`` with ``count[i] != count[i + 1]``: where the loop crosses
        :math:`S_1` (twice for a loop of ``cusp_loop``).
    fraction : ndarray, shape (N,)
        The length of the loop travelled in the joint space, as a fraction of the whole
        (0 at the start, 1 at the end).
    arrives_at : int
        Which solution of the start the loop ends in: 0 (back in its start pose), or
        1 or 2 (``poses[0, arrives_at]``, a change of assembly mode).
    followed_error : float
        The largest distance between the manipulator's pose and the nearest solution of the
        direct kinematics: the continued pose is a solution, to this accuracy.
    det_j : ndarray, shape (N,)
        :math:`\det J / (512\,bh) = g\,(r_\Gamma(\psi) - r)` (equation (11)) at the
        manipulator's pose ``poses[:, 0]``: zero on :math:`\Sigma_1` or :math:`\Sigma_2`, of
        the sign of the loop's aspect everywhere else. Unchanged by the identification
        :math:`(\psi, r, g) = (\psi + \pi, -r, -g)`.
    g : ndarray, shape (N,)
        :math:`g` of the manipulator's pose as continued (``plan.poses[:, 2]``): zero on
        :math:`\Sigma_2` only. Continued, it keeps its sign along the loop; written in the
        canonical form (:math:`\psi \in [-\pi/2, \pi/2)`) it may change sign with :math:`r`
        where :math:`\psi` passes :math:`\pm\pi/2` (the same pose).
    """

    plan: PathPlan
    poses: np.ndarray
    count: np.ndarray
    crossings: np.ndarray
    fraction: np.ndarray
    arrives_at: int
    followed_error: float
    det_j: np.ndarray
    g: np.ndarray


def _check_loop(plan):
    """``plan`` if it is a loop in a slice (first column constant, closed, all at phase 1: a plan of
    ``plan_path`` starts at phase 0), else TypeError/ValueError."""
    if not isinstance(plan, PathPlan):
        raise TypeError(f"plan must be a PathPlan from planning.cusp_loop, got {type(plan).__name__}")
    rho = plan.rho_sq
    if not (np.all(plan.phase == 1) and np.all(rho[:, 0] == rho[0, 0]) and np.array_equal(rho[0], rho[-1])):
        raise ValueError("plan must be a loop from planning.cusp_loop: a closed path in a slice "
                         "rho1^2 = const (a plan of plan_path is not)")
    return plan


def loop_solutions(plan):
    r"""The three solutions of the manipulator's aspect followed along a loop about a cusp.

    One per root of the cubic (9): the manipulator's, and the two whose roots merge at each
    branch of :math:`C` the loop crosses.

    At each sample the direct kinematics (Section II: the real roots of the cubic (9),
    :math:`r` by (10), :math:`\pm g` by (4)) gives up to six poses; the aspect is the sign
    of :math:`\det J = 512\,bh\,g\,(r_\Gamma(\psi) - r)` (equation (11)). Of those in the
    loop's aspect, the one nearest the continued pose ``plan.poses[i]`` is the
    manipulator's; the others (two inside the wedge, none outside :math:`C`) are the two
    that merge on :math:`\Sigma_1` at each branch of :math:`C`.

    Parameters
    ----------
    plan : PathPlan
        A loop of :func:`symmetric3rpr.planning.cusp_loop` (or its contrast loop).

    Returns
    -------
    LoopSolutions

    Raises
    ------
    TypeError
        If ``plan`` is not a PathPlan.
    ValueError
        If ``plan`` is not a closed path in a slice :math:`\rho_1^2 = c` (e.g. a plan of
        ``plan_path``).
    """
    plan = _check_loop(plan)
    m = plan.manipulator
    psi_f = plan.poses[:, 0]
    sols = _near(m.direct_kinematics(plan.rho_sq), psi_f[:, None])  # (N, 6, 3)
    real = np.isfinite(sols[..., 0])
    filled = np.where(real[..., None], sols, 1.0)  # jacobian_determinant refuses NaN
    det = jacobian_determinant(m, filled[..., 0], filled[..., 1], filled[..., 2])
    mine = real & (np.sign(det) == plan.aspect)
    dist = np.where(mine, np.max(np.abs(sols - plan.poses[:, None, :]), axis=-1), np.inf)
    followed = np.argmin(dist, axis=1)
    rows = np.arange(len(plan))
    others = mine.copy()
    others[rows, followed] = False
    # The others written with psi in (psi_f, psi_f + pi): distinct roots of (9) keep their
    # cyclic order modulo pi, so this order and these values are continuous along the loop.
    ahead = _near(sols, psi_f[:, None] + 0.5 * np.pi)
    key = np.where(others, ahead[..., 0], np.inf)
    order = np.argsort(key, axis=1)[:, :2]
    pair = np.take_along_axis(ahead, order[..., None], axis=1)
    pair[~np.isfinite(np.take_along_axis(key, order, axis=1))] = np.nan
    poses = np.concatenate([plan.poses[:, None, :], pair], axis=1)
    steps = np.linalg.norm(np.diff(plan.rho_sq, axis=0), axis=-1)
    travelled = np.concatenate([[0.0], np.cumsum(steps)])
    count = np.sum(mine, axis=1)
    end = poses[-1, 0]
    gaps = np.max(np.abs(_near(poses[0], end[0]) - end), axis=-1)  # to each solution of the start
    return LoopSolutions(
        plan=plan,
        poses=poses,
        count=count,
        crossings=np.flatnonzero(np.diff(count)),
        fraction=travelled / travelled[-1],
        arrives_at=int(np.nanargmin(gaps)),
        followed_error=float(np.max(dist[rows, followed])),
        det_j=jacobian_determinant(m, psi_f, plan.poses[:, 1], plan.poses[:, 2]) / (512.0 * m.b * m.h),
        g=plan.poses[:, 2].copy(),
    )


def example_loop():
    r"""The book's loop: :func:`~symmetric3rpr.planning.cusp_loop` about cusp 1 of the slice

    Section IV and the introduction: why cusps matter.
    :math:`\rho_1^2 = 4` of the paper's example (:math:`b = 1, d = 0, h = 1`), default start and radius."""
    return cusp_loop(paper_example(), EXAMPLE_LOOP_RHO1_SQ, EXAMPLE_LOOP_CUSP)
