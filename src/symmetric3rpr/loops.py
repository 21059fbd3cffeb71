r"""Loops about a cusp (Section IV): the non-singular change of assembly mode, and its solutions.

:func:`cusp_loop` follows a circle about a cusp of a slice :math:`\rho_1^2 = c` by continuation
(:mod:`symmetric3rpr.continuation`), the classical non-singular change of assembly mode;
:func:`cusp_loop_table` sets every such loop of a slice next to the plan of
:func:`symmetric3rpr.planning.plan_path` between the same poses.

A loop of :func:`cusp_loop` stays in a slice :math:`\rho_1^2 = c`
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

import math
from dataclasses import dataclass

import numpy as np

from ._validation import choice, flag, positive_scalar, takes_manipulator
from .assembly_modes import (
    assembly_mode_label,
    inside_deltoid,
)
from .continuation import MAX_SAMPLES, LevelTooLow, Stalled, TooManySamples, continue_poses
from .coordinates import (
    canonical_pose,
    g_squared_from_rho1_sq,
)
from .example import paper_example
from .kinematics import EXACT_DISTANCE
from .planning import DEFAULT_MAX_STEP, PathPlan, plan_path, plan_scale
from .segments import verify_segments
from .singularities import (
    arc_label,
    critical_r,
    cusp_angles,
    cusp_points,
    cusp_radii,
    jacobian_determinant,
)

__all__ = [
    "cusp_loop",
    "cusp_loop_table",
    "LoopSolutions",
    "loop_solutions",
    "example_loop",
    "EXAMPLE_LOOP_RHO1_SQ",
    "EXAMPLE_LOOP_CUSP",
    "LOOP_MATCH",
]

_TWO_PI = 2.0 * np.pi


# ------------------------------------------------------- loops around a cusp
# A circle about a cusp of a slice rho1^2 = c (Section IV), followed by continuation: the classical
# non-singular change of assembly mode. Everything below is cusp_loop and its helpers.
_LOOP_SIDES = 128  # sides of the polygon that stands for a circle about the cusp
_CURVE_SAMPLES = 3072  # samples of C over a half turn of psi (a multiple of 3: the cusps are samples)
_SEARCH_SIDES = 64  # samples of the circles of the default radius search
_RADIUS_GRID = 12  # radii per batch of the default radius search
_RADIUS_BATCHES = 3  # the first batch spans (0, top]; each next one the neighbours of the best so far
_RADIUS_TRIES = 3  # radii tried, best first, until a followed loop passes every check
_RADIUS_CAP = 0.95  # the default radius stays below this fraction of the admissible bound
_SLICE_MAX = 1e10  # largest rho1_sq, relative to plan_scale(m)**2 (see cusp_loop)
_REFINE = 33  # points per round of the vectorised bisections (_narrow): 32 intervals, 5 halvings
_MIN_POINTS = 65  # points per round of the vectorised minimum search (_grid_min): the bracket / 32
_MIN_ROUNDS = 7  # rounds of _grid_min: the bracket of the least sample / 32**7 = 3.4e10
_S2_PSI = np.linspace(0.0, _TWO_PI, 4 * _CURVE_SAMPLES, endpoint=False)  # the samples of S2 (a full turn)
_S2_COS_SIN = (np.cos(_S2_PSI), np.sin(_S2_PSI))  # the same for every slice: computed once
_SWEEPS = 16  # sweeps of the fixed-point iteration of _nearest_roots at most, then step by step
_WINDOW = 24  # samples per sweep of _nearest_roots (each window takes two sweeps, typically)


class _LoopFailed(Exception):
    """A loop about a cusp could not be made or failed a check; the message says why."""


@dataclass(frozen=True, eq=False)
class _CuspSlice:
    """Cusp number ``cusp`` of the slice rho1^2 = ``c`` and how large a circle about it may be."""

    c: float
    cusp: int
    point: np.ndarray  # the cusp of C in the (delta2, delta3) plane, shape (2,)
    runs: tuple  # per branch of S1 at the cusp: (psi, distance to the cusp, arc), distance increasing
    to_s1: float  # distance from the cusp to the rest of S1 in the slice
    to_s2: float  # distance from the cusp to S2 in the slice

    @property
    def limit(self):
        """Circles of a smaller radius meet S1 once on each branch at the cusp, and never S2."""
        return min(self.to_s1, self.to_s2, self.runs[0][1][-1], self.runs[1][1][-1])


def _slice_joint(c, delta):
    r"""Joint points :math:`(c, c + 4\delta_2, c + 4\delta_3)` of the slice :math:`\rho_1^2 = c` (from (7)-(8)).

    The inverse of ``coordinates.nu_delta_from_joint`` at fixed :math:`\rho_1^2`; not
    ``joint_from_nu_delta(nu_from_rho1_sq(c, delta), delta)``, which goes through :math:`\nu`
    and so gives back :math:`c` only to rounding: the loop's first column must be exactly ``c``.
    """
    delta = np.asarray(delta, dtype=float)
    return np.concatenate([np.full(delta.shape[:-1] + (1,), c), c + 4.0 * delta], axis=-1)


# Unchecked forms of equations (7)-(8) and (11) for the inner loops of the searches below, which
# call them a few dozen times per loop on arrays they made themselves: the checks of critical_r,
# deltas and jacobian_determinant cost more than the arithmetic there. Each gives the same floats
# as the checked form, operation for operation (tests/test_loops.py compares them).
def _gamma_r(m, c, s):
    r""":math:`r_\Gamma(\psi)`, equation (11), from ``c, s`` = :math:`\cos\psi, \sin\psi`:
    ``critical_r(m, psi)``, unchecked."""
    b, d, h = m.b, m.d, m.h
    return c / h * ((h * h + b * d - d * d) * c * s + (2 * d - b) * h * c * c + (b - d) * h)


def _phi_of(m, c, s, r):
    r""":math:`\Phi(\psi, r) = (\delta_2, \delta_3)`, equations (7)-(8), from ``c, s`` = :math:`\cos\psi,
    \sin\psi`, as two arrays: ``m.deltas(psi, r)``, unchecked."""
    a2, a3 = m.b * c, m.d * c + m.h * s
    return a2 * a2 - 2.0 * a2 * r, a3 * a3 - 2.0 * a3 * r


def _c_coordinates(m, psi):
    r"""The points :math:`\Phi(\psi, r_\Gamma(\psi))` of :math:`C` at the angles ``psi`` (equations (11),
    (7)-(8)), as two arrays: ``m.deltas(psi, critical_r(m, psi))``, unchecked."""
    c, s = np.cos(psi), np.sin(psi)
    return _phi_of(m, c, s, _gamma_r(m, c, s))


def _distances(x, y, point):
    """Distances from ``point`` (2,) to the points ``(x, y)``: ``np.linalg.norm(points - point, axis=-1)``."""
    x, y = x - point[0], y - point[1]
    return np.sqrt(x * x + y * y)


def _c_distances(m, psi, point):
    """Distances from ``point`` (2,) to the points of C at the angles ``psi``, unchecked: the floats of
    ``np.linalg.norm(m.deltas(psi, critical_r(m, psi)) - point, axis=-1)``."""
    return _distances(*_c_coordinates(m, psi), point)


def _clearance(m, poses):
    r"""Per loop of ``poses`` (R, N, 3): :math:`\min \min(|g|, |r - r_\Gamma(\psi)|)` along it, unchecked:
    the floats of ``np.min(singularity_distances(m, poses), axis=(-2, -1))``."""
    psi, r, g = poses[..., 0], poses[..., 1], poses[..., 2]
    to_s1 = np.abs(r - _gamma_r(m, np.cos(psi), np.sin(psi)))
    return np.minimum(np.min(np.abs(g), axis=-1), np.min(to_s1, axis=-1))


def _det_sign_positive(m, psi, r, g):
    r"""Whether :math:`\det J = 512\,bh\,g\,(r_\Gamma(\psi) - r) > 0` (the aspect +1), unchecked: the
    floats of ``jacobian_determinant(m, psi, r, g) > 0``."""
    return 512.0 * m.b * m.h * g * (_gamma_r(m, np.cos(psi), np.sin(psi)) - r) > 0


def _narrow(lo, hi, holds, rounds):
    """Narrow brackets ``[lo, hi]`` (arrays of one shape) of a change of the predicate ``holds``,
    taken as True at ``lo`` and False at ``hi``, as a bisection does, but vectorised: each round
    evaluates ``holds`` (on an array of shape ``lo.shape + (_REFINE,)``) at ``_REFINE`` equally
    spaced points of each bracket in one call and keeps the interval where it first fails, which
    divides the width by ``_REFINE - 1 = 32`` (five halvings). Stops after ``rounds`` rounds, or
    when no bracket narrows any more (rounding). Returns the narrowed ``(lo, hi)``."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    frac = np.linspace(0.0, 1.0, _REFINE)
    starts = np.arange(lo.size) * _REFINE  # the first point of each bracket in the flattened points
    for _ in range(rounds):
        x = lo[..., None] + (hi - lo)[..., None] * frac
        x[..., -1] = hi
        ok = np.asarray(holds(x), dtype=bool).copy()
        ok[..., 0], ok[..., -1] = True, False
        j = starts + ok.reshape(-1, _REFINE).argmin(axis=-1)  # the first point where it fails (>= 1)
        new_lo, new_hi = x.reshape(-1)[j - 1].reshape(lo.shape), x.reshape(-1)[j].reshape(lo.shape)
        if np.array_equal(new_lo, lo) and np.array_equal(new_hi, hi):
            break
        lo, hi = new_lo, new_hi
    return lo, hi


def _grid_min(f, a, b, rounds):
    """The least value of ``f`` (vectorised) found on ``[a, b]`` by ``rounds`` rounds of
    ``_MIN_POINTS`` equally spaced points, each round on the two intervals next to the least point
    of the one before (the bracket of a unimodal minimum shrinks by ``(_MIN_POINTS - 1) / 2 = 32``
    per round)."""
    best = np.inf
    for _ in range(rounds):
        x = np.linspace(a, b, _MIN_POINTS)
        values = f(x)
        j = int(np.argmin(values))
        best = min(best, float(values[j]))
        a, b = x[max(j - 1, 0)], x[min(j + 1, _MIN_POINTS - 1)]
    return best


def _nearest(dist, grid, mask=None, values=None):
    """Least of ``dist`` (a function of psi) over the samples ``grid`` where ``mask`` holds,
    refined by :func:`_grid_min` at an interior local minimum; inf if the mask is empty.
    ``values``: ``dist(grid)``, if known."""
    values = dist(grid) if values is None else values
    if mask is not None:
        values = np.where(mask, values, np.inf)
    j = int(np.argmin(values))
    if not np.isfinite(values[j]):
        return np.inf
    if 0 < j < len(grid) - 1 and np.isfinite(values[j - 1]) and np.isfinite(values[j + 1]):
        return min(float(values[j]), _grid_min(dist, grid[j - 1], grid[j + 1], _MIN_ROUNDS))
    return float(values[j])


def _cusp_slice(m, c, cusp):
    r"""The geometry of cusp ``cusp`` in the slice :math:`\rho_1^2 = c` (see :func:`cusp_loop`).

    :math:`S_1` in the slice is :math:`\Phi(\psi, r_\Gamma(\psi))` (equations (7)-(8), (11)) where
    :math:`4 r_\Gamma^2 \le c` (equation (4) with real :math:`g`); :math:`S_2` is
    :math:`\Phi(\psi, \sqrt c/2)`, :math:`\psi` over a full turn (:math:`g = 0`). Along each branch
    of :math:`C` from the cusp the distance to the cusp first increases: the two runs stop where it
    stops increasing or where :math:`C` leaves the slice; the rest of :math:`S_1` is what remains.
    """
    psi_k = float(cusp_angles(m)[cusp - 1])
    r_k = float(critical_r(m, psi_k))
    if g_squared_from_rho1_sq(c, r_k) <= 0:
        raise ValueError(
            f"the slice rho1_sq = {c:g} has no cusp number {cusp}: its half-line of cusps starts at "
            f"rho1^2 = 4 r_cusp^2 = {4.0 * r_k * r_k:.6g} (Section IV), so rho1_sq must be larger"
        )
    point = m.deltas(psi_k, r_k)

    def dist(psi):
        return _c_distances(m, psi, point)

    psi = psi_k + np.linspace(0.0, np.pi, _CURVE_SAMPLES + 1)
    cos, sin = np.cos(psi), np.sin(psi)
    r_gamma = _gamma_r(m, cos, sin)
    d = _distances(*_phi_of(m, cos, sin, r_gamma), point)  # dist(psi)
    in_slice = g_squared_from_rho1_sq(c, r_gamma) >= 0

    def run_length(d, ok):
        bad = ~((np.diff(d) > 0) & ok[1:])
        return int(np.argmax(bad)) if bad.any() else len(d) - 1

    i_f = run_length(d, in_slice)
    i_b = _CURVE_SAMPLES - run_length(d[::-1], in_slice[::-1])
    rest = in_slice.copy()
    rest[: i_f + 1] = False
    rest[i_b:] = False
    half = 0.5 * math.sqrt(c)
    forward = _run_to_slice_end(m, c, dist, psi[: i_f + 2], d[: i_f + 1], in_slice[: i_f + 2])
    j = max(i_b - 1, 0)
    backward = _run_to_slice_end(m, c, dist, psi[j:][::-1], d[i_b:][::-1], in_slice[j:][::-1])
    arcs = arc_label(m, np.array([psi[1], psi[-2]]))  # of the two branches at the cusp
    runs = ((*forward, int(arcs[0])), (*backward, int(arcs[1])))
    return _CuspSlice(
        c=c,
        cusp=cusp,
        point=point,
        runs=runs,
        to_s1=_nearest(dist, psi, rest, values=d),
        to_s2=_nearest(
            lambda t: _distances(*_phi_of(m, np.cos(t), np.sin(t), half), point),
            _S2_PSI,
            values=_distances(*_phi_of(m, *_S2_COS_SIN, half), point),
        ),
    )


def _run_to_slice_end(m, c, dist, psi, d, in_slice):
    r"""A run of samples of :math:`C` from the cusp (angles ``psi``, one more than the distances
    ``d``), extended to where :math:`C` leaves the slice when it does so before the next sample.

    Just above the slice of the cusp (:math:`c` a little above :math:`4 r_\mathrm{cusp}^2`) the arc
    of :math:`S_1` from the cusp to its end on :math:`S_2` (:math:`4 r_\Gamma^2 = c`, equation (4)
    with :math:`g = 0`) is shorter than the step of the samples (1e-3 in :math:`\psi`): that end,
    found by bisection of :math:`\psi` to rounding, is the run's last point, so that the bound on
    the radius is the true distance to it, not 0.
    """
    n = len(d)
    if n == len(psi) or in_slice[n]:  # the run stopped where the distance stops increasing
        return psi[:n], d
    lo, hi = _narrow(  # in the slice at lo, not at hi; 65 halvings at most, to rounding
        np.array([psi[n - 1]]),
        np.array([psi[n]]),
        lambda t: g_squared_from_rho1_sq(c, _gamma_r(m, np.cos(t), np.sin(t))) >= 0,
        13,
    )
    lo = float(lo[0])
    end = float(dist(np.array([lo]))[0])
    if end <= d[-1]:
        return psi[:n], d
    return np.append(psi[:n], lo), np.append(d, end)


def _branch_points(m, geo, radii):
    """The points of the two branches of C at the cusp (``geo.runs``) at the distances ``radii`` (R,)
    from it, shape (2, R, 2): bisection between the samples of each run, 1e-3 apart in psi, by
    :func:`_narrow` (both branches in one search): 35 halvings leave 3e-14."""
    lo, hi = [], []
    for psi, d, _ in geo.runs:
        i = np.clip(np.searchsorted(d, radii), 1, len(d) - 1)
        lo.append(psi[i - 1])
        hi.append(psi[i])
    both = np.concatenate([radii, radii])[:, None]

    def near(t):
        return _c_distances(m, t, geo.point) < both

    _, hi = _narrow(np.concatenate(lo), np.concatenate(hi), near, 7)
    return np.stack(_c_coordinates(m, hi), axis=-1).reshape(2, len(radii), 2)


def _loop_frames(m, geo, label, radii):
    """Where the circles of ``radii`` (R,) about the cusp cross its two branches, and their wedges.

    Returns, per radius: the angle of the middle of the wedge (the arc of the circle inside C),
    its angular width, the turn (+1 or -1) that goes first to the branch of arc ``label``, and
    whether a point of the circle inside C was found (False: the wedge is thinner than rounding).
    """
    angles = {}
    for run, points in zip(geo.runs, _branch_points(m, geo, radii), strict=True):
        q = points - geo.point
        angles[run[2]] = np.arctan2(q[:, 1], q[:, 0])
    if label not in angles or len(angles) != 2:
        raise _LoopFailed(f"the branches of C at cusp {geo.cusp} are not resolved in floating point")
    a, b = (angles[run[2]] for run in geo.runs)
    width = np.mod(b - a, _TWO_PI)
    mid = a + 0.5 * width

    theta = np.stack([mid, mid + np.pi])  # the middle of the arc between the branches, and its opposite
    inside, opposite = inside_deltoid(
        m, geo.point + radii[:, None] * np.stack([np.cos(theta), np.sin(theta)], axis=-1)
    )
    mid, width = np.where(inside, mid, mid + np.pi), np.where(inside, width, _TWO_PI - width)
    turn = np.where(np.mod(angles[label] - mid + np.pi, _TWO_PI) - np.pi > 0, 1.0, -1.0)
    return mid, width, turn, inside | opposite


def _loop_labels(m, cusp):
    """The labels of the solutions that can go round cusp ``cusp``: the arcs of C that meet there."""
    psi_k = float(cusp_angles(m)[cusp - 1])
    return tuple(sorted(int(k) for k in arc_label(m, psi_k + np.array([1, -1]) * np.pi / 6)))


def _aspect_solutions(m, c, points):
    """The solutions of the direct kinematics at ``points`` (..., 2) of the slice, (..., 6, 3), and
    the mask of those in the aspect det J > 0 (NaN padding excluded)."""
    sols = m.direct_kinematics(_slice_joint(c, points))
    real = np.isfinite(sols[..., 0])
    filled = np.where(real[..., None], sols, 1.0)  # jacobian_determinant refuses NaN
    return sols, real & _det_sign_positive(m, filled[..., 0], filled[..., 1], filled[..., 2])


def _start_picks(m, sols, mine, label):
    """Per point (rows of ``sols`` (R, 6, 3)), the index of the solution of ``label`` in the aspect
    det J > 0, and whether there is exactly one (with all six solutions real: inside C)."""
    labels = np.full(mine.shape, -1)
    rows, cols = np.nonzero(mine)
    if len(rows):
        picked = sols[rows, cols]
        labels[rows, cols] = assembly_mode_label(m, picked[:, 0], picked[:, 1], picked[:, 2])
    pick = labels == label
    return np.argmax(pick, axis=1), (pick.sum(axis=1) == 1) & (np.isfinite(sols[..., 0]).sum(axis=1) == 6)


def _shifted(poses, psi):
    r"""``poses`` (..., 3) written :math:`(\psi + k\pi, (-1)^k r, (-1)^k g)` with :math:`\psi` nearest ``psi``."""
    k = np.round((psi - poses[..., 0]) / np.pi)
    sign = 1.0 - 2.0 * np.mod(k, 2.0)
    return np.stack([poses[..., 0] + k * np.pi, sign * poses[..., 1], sign * poses[..., 2]], axis=-1)


def _nearest_roots(roots, mine, first, psi0):
    r"""The choices of :func:`_tracked_loops`: along each row of ``roots`` (R, N, 6), the :math:`\psi`
    of the solutions (only those where ``mine`` holds count), from column ``first`` (R,) with
    :math:`\psi` ``psi0`` (R,), each next one the root whose :math:`\psi` shifted by a multiple of
    :math:`\pi` (as :func:`_shifted`) is nearest the linear prediction from the last two.

    Returns the picks (R, N), their shifted :math:`\psi` (R, N), and per row whether every choice
    was clear (the nearest less than half as far as the next).

    Each choice depends on the two before, so the choices are those of a step-by-step walk along
    the samples. They are found by sweeps of a fixed-point iteration over a window of the next
    ``_WINDOW`` samples, each sweep making every choice of the window at once from the
    predictions of the sweep before (fresh samples start from the last choice), at most
    ``_SWEEPS`` sweeps, then step by step from where the sweeps stopped. A sweep leaves final
    every choice up to the first it changed, and that one too (its two before were final): up
    to there the choices it started from agreed with their predictions, as the walk's do. So
    each sweep makes at least one more choice final, and the result is the walk's, float for
    float, whatever the sweeps (tests/test_loops.py compares them).
    """
    count, n = roots.shape[0], roots.shape[1]
    flat = np.arange(count) * roots.shape[2]
    by_sample = np.ascontiguousarray(roots.transpose(1, 0, 2))  # (N, R, 6)
    masked = np.where(np.ascontiguousarray(mine.transpose(1, 0, 2)), 0.0, np.inf)  # inf: does not count
    dist = np.empty_like(masked)  # the distances of each final choice's candidates to its prediction
    picks, psis = np.empty((n, count), dtype=int), np.empty((n, count))
    picks[:], psis[:] = first, psi0
    dist[0] = np.inf
    dist[0][np.arange(count), first] = 0.0  # the start: chosen, clearly
    done = 1  # the choices at samples [0, done) are final
    for _ in range(_SWEEPS):
        if done >= n:
            break
        end = min(n, done + _WINDOW)
        if done == 1:  # the first prediction is psi0 itself
            guess = np.concatenate([psis[:1], 2.0 * psis[1 : end - 1] - psis[: end - 2]])
        else:
            guess = 2.0 * psis[done - 1 : end - 1] - psis[done - 2 : end - 2]
        step, pick, psi = _choose(by_sample[done:end], masked[done:end], guess)
        agree = np.all((psi == psis[done:end]) & (pick == picks[done:end]), axis=1)
        final = len(agree) if agree.all() else int(np.argmin(agree)) + 1
        dist[done : done + final] = step[:final]
        picks[done:end], psis[done:end] = pick, psi
        psis[end:] = psi[-1]  # the samples beyond the window start from the last choice in it
        done += final
    for k in range(done, n):  # step by step, from where the sweeps stopped: _choose on one sample
        guess = (2.0 * psis[k - 1] - psis[k - 2] if k > 1 else psis[0])[:, None]
        at = by_sample[k]
        cand = np.rint((guess - at) / np.pi)
        cand *= np.pi
        cand += at
        step = dist[k]
        np.add(masked[k], np.abs(cand - guess), out=step)
        picks[k] = step.argmin(axis=1)
        psis[k] = np.take(cand, flat + picks[k])
    two = np.sort(dist, axis=-1)[..., :2]
    clear = np.all(np.isfinite(two[..., 0]) & (two[..., 0] < 0.5 * two[..., 1]), axis=0)
    return picks.T, psis.T, clear


def _choose(at, masked, guess):
    r"""For samples ``at`` (K, R, 6) (the :math:`\psi` of the roots) and predictions ``guess`` (K, R):
    each root shifted by the multiple of :math:`\pi` that brings it nearest its prediction (as
    :func:`_shifted`), its distance to it plus ``masked`` (inf: does not count), and the nearest.
    Returns the distances (K, R, 6), the index of the nearest (K, R) and its shifted root (K, R)."""
    guess = guess[..., None]
    cand = np.rint((guess - at) / np.pi)
    cand *= np.pi
    cand += at
    step = masked + np.abs(cand - guess)
    pick = step.argmin(axis=-1)
    return step, pick, cand.reshape(-1)[np.arange(0, cand.size, cand.shape[-1]).reshape(pick.shape) + pick]


def _tracked_loops(m, geo, label, radii, sides, frames):
    r"""The pose followed along each circle of ``radii`` (R,), from the direct kinematics.

    At ``sides + 1`` points of each circle (from the middle of the wedge, turning as
    :func:`cusp_loop`'s loop) the direct kinematics (Section II) gives the solutions of the aspect
    :math:`\det J > 0`; the start is the one of ``label`` and each next pose the solution whose
    :math:`\psi` (modulo :math:`\pi`) is nearest the linear prediction from the last two (in
    one aspect, a root of (9) gives one pose). A radius is kept only if every such choice is
    clear (the nearest less than half as far as the next) and the end is another solution than
    the start. ``frames`` is :func:`_loop_frames`' for these radii. Returns poses (R, sides + 1, 3)
    and that mask.
    """
    mid, _, turn, ok = frames
    ok = ok.copy()
    theta = mid[:, None] + turn[:, None] * np.linspace(0.0, _TWO_PI, sides + 1)
    sols, mine = _aspect_solutions(
        m, geo.c, geo.point + radii[:, None, None] * np.stack([np.cos(theta), np.sin(theta)], axis=-1)
    )
    rows = np.arange(len(radii))
    first, picked = _start_picks(m, sols[:, 0], mine[:, 0], label)
    ok &= picked
    started = ok.copy()
    roots = np.nan_to_num(sols[..., 0])  # only psi decides the choice; the poses are taken after
    pick, psi, clear = _nearest_roots(roots, mine, first, np.where(ok, roots[rows, 0, first], 0.0))
    ok &= clear
    chosen = np.nan_to_num(sols[rows[:, None], np.arange(sides + 1), pick])
    poses = _shifted(chosen, psi)
    poses[:, 0] = np.where(started[:, None], poses[:, 0], 0.0)
    ok &= np.abs(_shifted(poses[:, -1], poses[:, 0, 0])[:, 0] - poses[:, 0, 0]) > 1e-9
    return poses, ok


def _loop_measures(m, geo, label, radii, scale):
    r"""Per radius (R,): the clearance :math:`\min \min(|g|, |r - r_\Gamma(\psi)|)` along the
    loop by :func:`_tracked_loops` (``-inf`` if not tracked) and its length in the metric of
    :func:`~symmetric3rpr.continuation.continue_poses` (an estimate of ``max_step`` times the number of samples). A radius not
    tracked on 64 points is tracked again on 128, then 256 (the pose may move fast in
    :math:`\psi` where it comes back into the wedge, on thin triangles).

    Also returns what :func:`_make_loop` needs of each radius and would otherwise compute again
    (see :func:`_known`): the frames by :func:`_loop_frames` ``(mid, width, turn, ok)`` (arrays
    (R,)) and the tracked loops' first poses (R, 3) (the solution of ``label`` at the middle of
    the wedge, as :func:`_loop_start` finds it), NaN where the loop was not tracked."""
    clear, travel = np.full(len(radii), -np.inf), np.full(len(radii), np.inf)
    starts = np.full((len(radii), 3), np.nan)
    todo = np.arange(len(radii))
    frames = _loop_frames(m, geo, label, radii)
    for sides in (_SEARCH_SIDES, 2 * _SEARCH_SIDES, 4 * _SEARCH_SIDES):
        part = frames if len(todo) == len(radii) else tuple(f[todo] for f in frames)
        poses, ok = _tracked_loops(m, geo, label, radii[todo], sides, part)
        done, poses = todo[ok], poses[ok]
        clear[done] = _clearance(m, poses)
        travel[done] = np.sum(
            np.max(np.abs(np.diff(poses, axis=-2)) * np.array([scale, 1.0, 1.0]), axis=-1), axis=-1
        )
        starts[done] = poses[:, 0]
        todo = todo[~ok]
        if not len(todo):
            break
    return clear, travel, frames, starts


def _known(frames, starts, j):
    """What :func:`_loop_measures` found of the radius ``j`` for :func:`_make_loop`: its frame
    ``(mid, width, turn, ok)`` and its start pose (None: not tracked)."""
    return tuple(f[j] for f in frames), (starts[j].copy() if np.isfinite(starts[j, 0]) else None)


def _best_radii(m, geo, label, scale):
    r"""The radii of the default loop (see :func:`cusp_loop`), best first, with their lengths by
    :func:`_loop_measures`: ``_RADIUS_BATCHES`` batches of ``_RADIUS_GRID`` radii, the first
    spread over :math:`(0, 0.95R]`, each next one between the neighbours of the best so far;
    the clearance of a radius is :math:`\min \min(|g|, |r - r_\Gamma(\psi)|)` along its loop.
    Each radius comes with what :func:`_loop_measures` knows of its loop for :func:`_make_loop`."""
    top = _RADIUS_CAP * geo.limit
    radii = top * np.arange(1, _RADIUS_GRID + 1) / _RADIUS_GRID
    seen_r, seen_c, seen_t, seen_f, seen_s = [], [], [], [], []
    for _ in range(_RADIUS_BATCHES):
        clear, travel, frames, starts = _loop_measures(m, geo, label, radii, scale)
        seen_r.append(radii)
        seen_c.append(clear)
        seen_t.append(travel)
        seen_f.append(frames)
        seen_s.append(starts)
        i = int(np.argmax(clear))
        if not np.isfinite(clear[i]):
            break
        lo = radii[i - 1] if i else 0.5 * radii[0]
        hi = radii[i + 1] if i + 1 < len(radii) else radii[i]
        radii = np.linspace(lo, hi, _RADIUS_GRID + 2)[1:-1]
    radii, clear, travel = np.concatenate(seen_r), np.concatenate(seen_c), np.concatenate(seen_t)
    frames = tuple(np.concatenate(f) for f in zip(*seen_f, strict=True))
    starts = np.concatenate(seen_s)
    order = np.argsort(-clear, kind="stable")
    order = order[np.isfinite(clear[order])][:_RADIUS_TRIES]
    return [(float(radii[j]), float(travel[j]), _known(frames, starts, j)) for j in order]


def _loop_waypoints(point, radius, mid, width, turn, encircle, sides=_LOOP_SIDES):
    """The loop in the (delta2, delta3) plane from the middle of the wedge, turning by ``turn``
    (+1 or -1): the circle about the cusp, or (``encircle=False``) its arc across one branch to a
    quarter of the way round the outside of the wedge, closed by the chord back to the start."""
    sweep = _TWO_PI if encircle else 0.5 * np.pi + 0.25 * width
    n = max(8, int(np.ceil(sides * sweep / _TWO_PI)))
    theta = mid + turn * sweep * np.linspace(0.0, 1.0, n + 1)
    pts = point + radius * np.stack([np.cos(theta), np.sin(theta)], axis=-1)
    if encircle:
        pts[-1] = pts[0]
    else:
        pts = np.concatenate([pts, pts[:1]])
    return pts


def _follow(m, c, waypoints, start, max_step, scale):
    r"""Continue the pose along the loop: :math:`(\psi, r)` on :math:`\Phi`
    (:func:`~symmetric3rpr.continuation.continue_poses` in the slice :math:`\rho_1^2 = c`, so that
    :math:`g` too moves by at most ``max_step`` per step: :math:`|dg| = |r\,dr / g|`, the steps
    shorten near :math:`\Sigma_2`), :math:`g = \pm\sqrt{c/4 - r^2}` (equation (4)) with the start's
    sign. Returns delta (n, 2) and poses (n, 3)."""
    try:
        delta, psi, r = continue_poses(
            m, waypoints, float(start[0]), float(start[1]), max_step, scale, rho1_sq=c, carry_step=True
        )
    except LevelTooLow as exc:
        raise _LoopFailed("the continued pose reached g = 0 (Sigma_2)") from exc
    except Stalled as exc:
        raise _LoopFailed("the continuation came within rounding of Sigma_1") from exc
    except TooManySamples as exc:
        raise _LoopFailed(
            f"following it would take more than MAX_SAMPLES = {MAX_SAMPLES} samples (near Sigma_2 the "
            "steps of g bound those of r)"
        ) from exc
    g2 = g_squared_from_rho1_sq(c, r)
    if np.any(g2 <= 0):
        raise _LoopFailed("the continued pose reached g = 0 (Sigma_2)")
    poses = np.stack([psi, r, math.copysign(1.0, start[2]) * np.sqrt(g2)], axis=-1)
    poses[0] = start
    return delta, poses


def _loop_start(m, c, point, label):
    """The solution of the direct kinematics at ``point`` of the slice with ``label`` in aspect +1."""
    sols, mine = _aspect_solutions(m, c, np.asarray(point)[None, :])
    first, ok = _start_picks(m, sols, mine, label)
    if not ok[0]:
        raise _LoopFailed(
            f"the direct kinematics at the loop's start ({float(point[0]):.6g}, {float(point[1]):.6g}), "
            "in the cusp's wedge, does not give six "
            f"real solutions with one of label {label} in the aspect det J > 0: the wedge is not resolved there"
        )
    return sols[0, first[0]]


def _loop_checks(m, geo, label, poses, rho_sq, encircle, step):
    """Raise :class:`_LoopFailed` unless the followed loop is what :func:`cusp_loop` promises: at
    the end the leg lengths (4)-(6) of its start, in another pose (the same, ``encircle=False``),
    labels ``[label, 0, other]`` (``[label, 0, label]``), steps at most ``step = (max_step, scale)``."""
    max_step, scale = step
    goal = np.array(canonical_pose(*poses[-1]))
    size = scale + float(np.max(np.abs(poses[:, 1:])))
    residual = np.max(np.abs(m.leg_lengths_squared(*goal) - rho_sq[-1]))
    if residual > 1e-9 * size * size:
        raise _LoopFailed(f"its last pose misses the leg lengths by {residual:.3g}")
    gap = np.max(np.abs(_shifted(goal, poses[0, 0]) - poses[0]) * np.array([scale, 1.0, 1.0]))
    if (gap < 1e-6 * size) == encircle:
        raise _LoopFailed(f"it {'came back' if encircle else 'did not come back'} to its start pose")
    labels = np.asarray(assembly_mode_label(m, poses[:, 0], poses[:, 1], poses[:, 2]))
    runs = labels[np.concatenate([[0], np.flatnonzero(np.diff(labels)) + 1])].tolist()  # label by label
    if len(runs) != 3 or runs[:2] != [label, 0] or (runs[2] == label) != (not encircle):
        raise _LoopFailed(
            f"the labels along it are {runs}, not [{label}, 0, {'another label' if encircle else label}]"
        )
    steps = np.abs(np.diff(poses, axis=0)) * np.array([scale, 1.0, 1.0])
    if float(np.max(steps)) > max_step * (1 + 1e-9):
        raise _LoopFailed(f"a step of {float(np.max(steps)):g} > max_step = {max_step:g}")
    return goal, labels


def _wedge_note(m, geo, radius):
    r"""Why a wedge is not resolved: its width at ``radius`` (the distance between the points of its
    two branches there) against the distance from :math:`C` within which the direct kinematics
    does not decide the count, :data:`~symmetric3rpr.kinematics.EXACT_DISTANCE`
    :math:`\varepsilon\,(w_C + \max_i\rho_i^2)`. Inside, two solutions of the wedge are one double root."""
    ends = _branch_points(m, geo, np.array([radius]))[:, 0]
    width = float(np.hypot(*(ends[0] - ends[1])))
    curve = m.deltoid(301)
    rho_max = geo.c + 4.0 * max(0.0, float(np.max(geo.point + radius)))
    resolution = EXACT_DISTANCE * np.finfo(float).eps * (float(np.max(np.ptp(curve, axis=0))) + rho_max)
    side = "below" if width < 2 * resolution else "above"
    return (
        f"the circle must stay within {geo.limit:.3g} of the cusp (the distance to S2 and to the rest "
        f"of S1), where its wedge is {width:.3g} wide ({width / radius:.2g} rad of the circle), {side} "
        f"twice the distance {resolution:.3g} from C within which the direct kinematics does not "
        "separate the two solutions that merge on C"
    )


def _make_loop(m, geo, label, radius, known, step, encircle):
    """The checked loop of ``radius`` from the solution ``label`` in the middle of the wedge;
    ``known`` is what :func:`_loop_measures` found of it: its frame and its start (None: not tracked,
    found here by :func:`_loop_start`)."""
    max_step, scale = step
    (mid, width, turn, ok), start = known
    if not ok:
        note = _wedge_note(m, geo, radius)
        raise _LoopFailed(f"no point of the circle of radius {radius:g} is found inside C: {note}")
    waypoints = _loop_waypoints(geo.point, radius, mid, width, turn, encircle)
    if start is None:
        try:
            start = _loop_start(m, geo.c, waypoints[0], label)
        except _LoopFailed as exc:
            raise _LoopFailed(f"{exc} ({_wedge_note(m, geo, radius)})") from exc
    delta, poses = _follow(m, geo.c, waypoints, start, max_step, scale)
    delta[-1] = waypoints[-1]
    rho_sq = _slice_joint(geo.c, delta)
    goal, labels = _loop_checks(m, geo, label, poses, rho_sq, encircle, step)
    det = jacobian_determinant(m, poses[:, 0], poses[:, 1], poses[:, 2])
    check = verify_segments(m, rho_sq, poses, scale=scale)
    if not check.all_ok:
        raise _LoopFailed(f"segment {int(check.failed[0])} fails its verification between samples")
    return PathPlan(
        manipulator=m,
        start=poses[0].copy(),
        goal=goal,
        rho_sq=rho_sq,
        poses=poses,
        delta=delta,
        nu_samples=rho_sq.sum(axis=-1),
        phase=np.ones(len(poses), dtype=int),
        labels=labels,
        nu=float(rho_sq[0].sum()),
        waypoints=waypoints,
        start_label=int(labels[0]),
        goal_label=int(labels[-1]),
        aspect=int(np.sign(det[0])),
        margin=float(np.min(np.abs(poses[:, 2]))),
        min_abs_det=min(float(np.min(np.abs(det))), float(np.min(check.min_abs_det))),
        max_step=max_step,
        scale=scale,
    )


def _check_loop_inputs(m, rho1_sq, max_step):
    """The checked slice and ``max_step`` of :func:`cusp_loop` (default as plan_path's), and the scale."""
    scale = plan_scale(m)
    c = positive_scalar("rho1_sq", rho1_sq)
    if c > _SLICE_MAX * scale * scale:
        raise ValueError(
            f"rho1_sq must be at most {_SLICE_MAX:g} * plan_scale(m)^2 = {_SLICE_MAX * scale * scale:g}, got {c:g}: "
            "beyond, the joint points (c, c + 4 delta2, c + 4 delta3) of the slice do not resolve the loop"
        )
    max_step = DEFAULT_MAX_STEP * scale if max_step is None else positive_scalar("max_step", max_step)
    if max_step > scale:
        raise ValueError(
            f"max_step must be at most plan_scale(m) = {scale:g} (a step of one radian in psi), "
            f"got {max_step:g}"
        )
    return c, max_step, scale


def _check_loop_samples(travel, max_step):
    """ValueError naming max_step if a loop of length ``travel`` (:func:`_loop_measures`) needs more
    than MAX_SAMPLES samples."""
    need = travel / max_step
    if need > MAX_SAMPLES:
        raise ValueError(
            f"max_step = {max_step:g} is too small: the loop would need about {need:.3g} samples, "
            f"more than MAX_SAMPLES = {MAX_SAMPLES}; use max_step >= {1.01 * need * max_step / MAX_SAMPLES:.3g}"
        )


def _loop_radii(m, geo, label, radius, scale):
    """The radii to try, best first, each with its length by :func:`_loop_measures` (inf: unknown) and
    what that knows of its loop (for :func:`_make_loop`)."""
    if radius is not None:
        radius = positive_scalar("radius", radius)
        if radius >= geo.limit:
            bound = min(
                (geo.to_s2, "S2"),
                (geo.to_s1, "another branch of S1"),
                (min(geo.runs[0][1][-1], geo.runs[1][1][-1]), "a branch of S1 at the cusp a second time"),
            )
            raise ValueError(
                f"radius = {radius:g} is too large: the circle about cusp {geo.cusp} would meet {bound[1]} "
                f"(S2 is at distance {geo.to_s2:.6g} from the cusp, the rest of S1 at {geo.to_s1:.6g}); "
                f"radius < {geo.limit:.6g} is needed"
            )
        _, travel, frames, starts = _loop_measures(m, geo, label, np.array([radius]), scale)
        return [(radius, float(travel[0]), _known(frames, starts, 0))]
    tries = _best_radii(m, geo, label, scale)
    if not tries:
        # the search tracks the pose on at most 4 * _SEARCH_SIDES points of each circle
        raise _LoopFailed(
            f"the search of the radius, which follows the pose on {4 * _SEARCH_SIDES} points of each circle, "
            f"found no circle on which it is followed: {_wedge_note(m, geo, _RADIUS_CAP * geo.limit)}"
        )
    return tries


@takes_manipulator
def cusp_loop(m, rho1_sq, cusp, *, start_label=None, radius=None, max_step=None, encircle=True):
    r"""A loop about a cusp of the slice :math:`\rho_1^2 = c` that changes the assembly mode (Section IV).

    In the slice :math:`\rho_1^2 = c` of the joint space (coordinates :math:`(\delta_2, \delta_3)`,
    equations (7)-(8)), :math:`S_1` is the part of the deltoid :math:`C` where
    :math:`4 r_\Gamma(\psi)^2 \le c` and :math:`S_2` the curve :math:`\Phi(\psi, \sqrt c/2)`
    (:math:`g = 0`). Cusp number ``cusp`` (numbered as :func:`~symmetric3rpr.cusps.cusp_angles`
    numbers them, equation (14)) is in the slice when :math:`c > 4 r_\mathrm{cusp}^2`. The loop is
    a circle about it (a polygon of 128 sides inscribed in it) from the middle of the cusp's
    wedge (the arc of the circle inside :math:`C`). Inside the wedge the cubic (9) has three
    roots near the cusp's; of the three solutions of one aspect, the two whose labels are the arcs
    meeting at the cusp can go round: the solution with label :math:`\ell` leaves the wedge
    through arc :math:`\ell` (where the other two merge on :math:`\Gamma`), is the one solution
    outside :math:`C`, and comes back in through the other arc as the outer one of the pair born
    there: another solution at the same joint point, reached without meeting a singularity. The
    third solution meets :math:`\Gamma` on both branches and has no such loop.

    The pose is continued, not picked: :math:`(\psi, r)` by Newton's method on
    :math:`\Phi(\psi, r) = (\delta_2, \delta_3)` (equations (7)-(8)), :math:`g = \pm\sqrt{c/4 - r^2}`
    (equation (4)) with the start's sign; steps as :func:`~symmetric3rpr.planning.plan_path`'s. Then it is
    checked: at the
    end the leg lengths of the start in another pose (the start's, ``encircle=False``), labels
    :math:`\ell`, 0, then the other arc's (:math:`\ell` again), every step at most ``max_step``.

    Parameters
    ----------
    m : Manipulator
    rho1_sq : float
        The slice :math:`c = \rho_1^2 > 0`, at most :math:`10^{10}` ``plan_scale(m)**2`` (beyond,
        :math:`c + 4\delta_i` no longer resolves the loop in floating point).
    cusp : int
        1, 2 or 3.
    start_label : int, optional
        Label (Section V) of the start, one of the two arcs of :math:`C` meeting at the cusp;
        by default the smaller. The start is the solution with that label in the aspect
        :math:`\det J > 0`; the loop from the same label in the other aspect is its mirror
        image :math:`g \mapsto -g`.
    radius : float, optional
        Radius of the circle in the :math:`(\delta_2, \delta_3)` plane. It must be less than
        the bound :math:`R`: the distance from the cusp to :math:`S_2` and to the rest of
        :math:`S_1` in the slice (all of it but the two branches from the cusp up to where
        their distance to the cusp stops increasing), so that the circle meets :math:`S_1`
        once on each branch at the cusp and never meets :math:`S_2`. Both distances are
        found on 3072 (resp. 12288) samples of the curves, refined near the least (rounds of 65 points). By
        default the radius in :math:`(0, 0.95R]` that maximises the smallest distance of the
        pose to :math:`\Sigma_1` and :math:`\Sigma_2` along the loop,
        :math:`\min \min(|g|, |r - r_\Gamma(\psi)|)` (``singularity_distances``), evaluated on
        64 points of each circle where the pose is the solution of the direct kinematics
        (Section II) nearest the one before (no continuation): 12 radii :math:`0.95R\,i/12`, then
        twice 12 radii between the neighbours of the best so far. If the loop of the best radius
        fails a check, the next best is tried (three at most).
    max_step : float, optional
        Largest change of :math:`r` or :math:`g` between samples; :math:`\psi` changes by at most
        ``max_step / plan_scale(m)``. Positive and at most ``plan_scale(m)``; default
        ``0.01 * plan_scale(m)``, as :func:`~symmetric3rpr.planning.plan_path`'s.
    encircle : bool
        False gives the contrast loop, from the same start, which does not enclose the cusp:
        the arc of the same circle across the start's branch to a quarter of the way round the
        outside of the wedge, closed by the chord back to the start. It crosses that branch
        twice and comes back to the start pose.

    Returns
    -------
    PathPlan
        ``rho_sq`` has first column ``rho1_sq`` and last row equal to the first; ``start``
        and ``goal`` are the first and last poses (``goal`` with :math:`\psi` in
        :math:`[-\pi/2, \pi/2)`), two solutions of the direct kinematics at the same joint
        point (the same one with ``encircle=False``); ``labels``, ``min_abs_det``, ``scale`` as
        for :func:`~symmetric3rpr.planning.plan_path`. ``phase`` is 1 throughout, ``nu`` is :math:`\nu` at
        the start
        and end (it is not constant in a slice: ``nu_samples``), ``margin`` is :math:`\min |g|`
        along the loop and ``waypoints`` the polygon in the :math:`(\delta_2, \delta_3)` plane.

    Raises
    ------
    TypeError
        If ``m`` is not a Manipulator or an argument has the wrong type.
    ValueError
        If an argument is out of its range (above), if the slice has no cusp number ``cusp``
        (:math:`c \le 4 r_\mathrm{cusp}^2`), if ``start_label`` has no loop about it, if
        ``radius`` is not below the bound, if ``max_step`` is so small that the loop would need
        more than :data:`~symmetric3rpr.continuation.MAX_SAMPLES` samples (with the least that would do),
        or if no loop
        passes its checks: the bound is too small for the wedge to be resolved in floating point
        (a slice just above :math:`4 r_\mathrm{cusp}^2`, or a cusp of a very thin triangle), or
        the loop comes so close to :math:`\Sigma_2` that its steps (which keep those of :math:`g`
        within ``max_step``) would exceed :data:`~symmetric3rpr.continuation.MAX_SAMPLES`. The
        message says which, and what to try.

    Examples
    --------
    The book's loop: about cusp 1 of the slice :math:`\rho_1^2 = 4` of the paper's example
    (above :math:`\beta_3 = 2`, three cusps). It leaves the wedge with label 1, goes round
    outside :math:`C` (label 0) and comes back with label 3: the same leg lengths, another pose
    of the same aspect, and no singularity on the way.

    >>> import numpy as np
    >>> from symmetric3rpr import Manipulator
    >>> from symmetric3rpr.loops import cusp_loop
    >>> m = Manipulator(1, 0, 1)
    >>> loop = cusp_loop(m, 4.0, 1)
    >>> loop.start_label, loop.goal_label, sorted(set(loop.labels.tolist()))
    (1, 3, [0, 1, 3])
    >>> bool(np.allclose(loop.rho_sq[0], loop.rho_sq[-1]))  # back at the start's legs
    True
    >>> m.aspect(*loop.start), m.aspect(*loop.goal)
    (1, 1)
    >>> bool(loop.min_abs_det > 0)
    True
    """
    c, max_step, scale = _check_loop_inputs(m, rho1_sq, max_step)
    cusp = choice("cusp", cusp, (1, 2, 3))
    encircle = flag("encircle", encircle)
    labels = _loop_labels(m, cusp)
    label = labels[0] if start_label is None else choice("start_label", start_label, (0, 1, 2, 3))
    if label not in labels:
        why = (
            "label 0 is outside C, not in the wedge"
            if label == 0
            else f"the solution of label {label} meets Sigma_1 on both branches at the cusp"
        )
        raise ValueError(
            f"start_label = {label} has no loop about cusp {cusp}: {why}; the labels that go "
            f"round it are {labels[0]} and {labels[1]} (the arcs meeting there)"
        )
    geo = _cusp_slice(m, c, cusp)
    reasons = []
    try:
        tries = _loop_radii(m, geo, label, radius, scale)
        for r, travel, known in tries:
            if np.isfinite(travel):
                _check_loop_samples(travel, max_step)
            try:
                return _make_loop(m, geo, label, r, known, (max_step, scale), encircle)
            except _LoopFailed as exc:
                reasons.append(f"with radius {r:.4g}, {exc}")
    except _LoopFailed as exc:
        reasons.append(str(exc))
    r_k = float(critical_r(m, cusp_angles(m)[cusp - 1]))
    raise ValueError(
        f"no loop about cusp {cusp} from label {label} in the slice rho1_sq = {c:g} passed its checks: "
        f"{'; '.join(reasons)}. Try a slice farther above rho1^2 = 4 r_cusp^2 = {4 * r_k * r_k:.6g}, where the "
        "cusp's half-line starts"
        + (", or another radius" if radius is not None else "")
        + (", or a larger max_step" if "Sigma_2" in " ".join(reasons) else "")
    )


def _joint_length(plan):
    r"""Length of a plan's path in the joint space, coordinates :math:`(\rho_1^2, \rho_2^2, \rho_3^2)`."""
    return float(np.sum(np.linalg.norm(np.diff(plan.rho_sq, axis=0), axis=-1)))


@takes_manipulator
def cusp_loop_table(m, rho1_sq, *, max_step=None):
    r"""Every loop about a cusp of the slice :math:`\rho_1^2 = c` next to
    :func:`~symmetric3rpr.planning.plan_path` between the same poses.

    For each cusp in the slice (Section IV) and each label that goes round it, the default
    :func:`cusp_loop`, and the paper's plan (Section V, :func:`~symmetric3rpr.planning.plan_path`) from the
    loop's
    start to its end (same aspect, two labels).

    Parameters
    ----------
    m : Manipulator
    rho1_sq, max_step : float
        As for :func:`cusp_loop` (both loop and plan use ``max_step``).

    Returns
    -------
    list of dict
        One per loop: ``cusp``, ``start_label``, ``end_label``, ``radius``; and for the
        loop and the plan (prefixes ``loop_`` and ``plan_``): ``length`` (in the joint space,
        coordinates :math:`(\rho_1^2, \rho_2^2, \rho_3^2)`), ``min_abs_det``, ``min_abs_g``.
        Empty if the slice has no cusp (:math:`c` below every :math:`4 r_\mathrm{cusp}^2`).

    Raises
    ------
    TypeError, ValueError
        As :func:`cusp_loop` and :func:`~symmetric3rpr.planning.plan_path`.
    """
    c, step, _ = _check_loop_inputs(m, rho1_sq, max_step)
    rows = []
    for k in np.flatnonzero(g_squared_from_rho1_sq(c, cusp_radii(m)) > 0) + 1:  # as slice_cusps
        for label in _loop_labels(m, int(k)):
            loop = cusp_loop(m, c, int(k), start_label=label, max_step=step)
            plan = plan_path(m, loop.start, loop.goal, max_step=step)
            row = {
                "cusp": int(k),
                "start_label": loop.start_label,
                "end_label": loop.goal_label,
                "radius": float(np.linalg.norm(loop.waypoints[0] - cusp_points(m)[k - 1])),
            }
            for name, p in (("loop", loop), ("plan", plan)):
                row[f"{name}_length"] = _joint_length(p)
                row[f"{name}_min_abs_det"] = p.min_abs_det
                row[f"{name}_min_abs_g"] = float(np.min(np.abs(p.poses[:, 2])))
            rows.append(row)
    return rows


# ------------------------------------------------------- solutions along a loop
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
        The loop (from :func:`cusp_loop`).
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
        direct kinematics, in the metric of the loop's steps (the largest of :math:`|\Delta\psi|`
        times ``plan.scale``, :math:`|\Delta r|`, :math:`|\Delta g|`: a length, that of
        :math:`(kb, kd, kh)` is :math:`k` times that of :math:`(b, d, h)`): the continued pose is a
        solution, to this accuracy.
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


LOOP_MATCH = 1e-6
"""How closely :func:`loop_solutions` wants the poses of a loop to have its leg lengths
``rho_sq``, relative to ``size**2`` (``size`` = ``plan_scale(m)`` + the largest :math:`|r|`,
:math:`|g|` of the poses): far above what the continuation reaches (its poses meet the leg
lengths to 1e-9 of ``size**2`` and better, :func:`cusp_loop` checks it at the end), far
below what another slice or loop differs by (tests/test_validation.py)."""


def _check_loop(plan):
    """``plan`` if it is a loop in a slice (first column constant, closed, all at phase 1: a plan of
    ``plan_path`` starts at phase 0), else TypeError/ValueError."""
    if not isinstance(plan, PathPlan):
        raise TypeError(f"plan must be a PathPlan from loops.cusp_loop, got {type(plan).__name__}")
    rho = plan.rho_sq
    if not (np.all(plan.phase == 1) and np.all(rho[:, 0] == rho[0, 0]) and np.array_equal(rho[0], rho[-1])):
        raise ValueError(
            "plan must be a loop from loops.cusp_loop: a closed path in a slice "
            "rho1^2 = const (a plan of plan_path is not)"
        )
    m = plan.manipulator
    size = plan_scale(m) + float(np.max(np.abs(plan.poses[:, 1:])))
    miss = float(np.max(np.abs(m.leg_lengths_squared(*plan.poses.T) - rho)))
    if miss > LOOP_MATCH * size * size:
        raise ValueError(
            f"plan must be a loop whose poses have its leg lengths: they miss plan.rho_sq by "
            f"{miss:.3g}, more than LOOP_MATCH * size^2 = {LOOP_MATCH * size * size:.3g} "
            "(size = plan_scale(m) + the largest |r|, |g| of its poses)"
        )
    return plan


def loop_solutions(plan):
    r"""The three solutions of the manipulator's aspect followed along a loop about a cusp.

    One per root of the cubic (9): the manipulator's, and the two whose roots merge at each
    branch of :math:`C` the loop crosses.

    At each sample the direct kinematics (Section II: the real roots of the cubic (9),
    :math:`r` by (10), :math:`\pm g` by (4)) gives up to six poses; the aspect is the sign
    of :math:`\det J = 512\,bh\,g\,(r_\Gamma(\psi) - r)` (equation (11)). Of those in the
    loop's aspect, the one nearest the continued pose ``plan.poses[i]`` (in the metric of the
    steps, :math:`\psi` times ``plan.scale``) is the
    manipulator's; the others (two inside the wedge, none outside :math:`C`) are the two
    that merge on :math:`\Sigma_1` at each branch of :math:`C`.

    Parameters
    ----------
    plan : PathPlan
        A loop of :func:`cusp_loop` (or its contrast loop).

    Returns
    -------
    LoopSolutions

    Raises
    ------
    TypeError
        If ``plan`` is not a PathPlan.
    ValueError
        If ``plan`` is not a closed path in a slice :math:`\rho_1^2 = c` (e.g. a plan of
        ``plan_path``), or its poses do not have its leg lengths ``plan.rho_sq`` (to
        ``LOOP_MATCH`` of the squared size; e.g. a loop whose ``rho_sq`` was replaced).

    Examples
    --------
    Along the book's loop (:func:`example_loop`) the aspect has three solutions inside the
    wedge and one outside :math:`C`: the count changes twice, and the loop arrives at another
    solution of the start's leg lengths than the one it left (``arrives_at`` is not 0).

    >>> from symmetric3rpr.loops import example_loop, loop_solutions
    >>> sols = loop_solutions(example_loop())
    >>> int(sols.count[0]), int(sols.count.min()), len(sols.crossings)
    (3, 1, 2)
    >>> sols.arrives_at != 0
    True
    """
    plan = _check_loop(plan)
    m = plan.manipulator
    psi_f = plan.poses[:, 0]
    sols = _shifted(m.direct_kinematics(plan.rho_sq), psi_f[:, None])  # (N, 6, 3)
    real = np.isfinite(sols[..., 0])
    filled = np.where(real[..., None], sols, 1.0)  # jacobian_determinant refuses NaN
    det = jacobian_determinant(m, filled[..., 0], filled[..., 1], filled[..., 2])
    mine = real & (np.sign(det) == plan.aspect)
    # in the metric of the loop's steps (psi times plan.scale, r, g): lengths at every scale
    metric = np.array([plan.scale, 1.0, 1.0])
    dist = np.where(mine, np.max(np.abs(sols - plan.poses[:, None, :]) * metric, axis=-1), np.inf)
    followed = np.argmin(dist, axis=1)
    rows = np.arange(len(plan))
    others = mine.copy()
    others[rows, followed] = False
    # The others written with psi in (psi_f, psi_f + pi): distinct roots of (9) keep their
    # cyclic order modulo pi, so this order and these values are continuous along the loop.
    ahead = _shifted(sols, psi_f[:, None] + 0.5 * np.pi)
    key = np.where(others, ahead[..., 0], np.inf)
    order = np.argsort(key, axis=1)[:, :2]
    pair = np.take_along_axis(ahead, order[..., None], axis=1)
    pair[~np.isfinite(np.take_along_axis(key, order, axis=1))] = np.nan
    poses = np.concatenate([plan.poses[:, None, :], pair], axis=1)
    steps = np.linalg.norm(np.diff(plan.rho_sq, axis=0), axis=-1)
    travelled = np.concatenate([[0.0], np.cumsum(steps)])
    count = np.sum(mine, axis=1)
    end = poses[-1, 0]
    gaps = np.max(np.abs(_shifted(poses[0], end[0]) - end) * metric, axis=-1)  # to each solution of the start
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
    r"""The book's loop: :func:`cusp_loop` about cusp 1 of the slice

    Section IV and the introduction: why cusps matter.
    :math:`\rho_1^2 = 4` of the paper's example (:math:`b = 1, d = 0, h = 1`), default start and radius."""
    return cusp_loop(paper_example(), EXAMPLE_LOOP_RHO1_SQ, EXAMPLE_LOOP_CUSP)
