r"""Motion planning in the joint space with a change of assembly mode (Section V).

The paper's recipe, for a start and a goal in the same aspect:

1. Raise :math:`\nu = \rho_1^2 + \rho_2^2 + \rho_3^2` at fixed
   :math:`(\delta_2, \delta_3)`, i.e. move along :math:`(1, 1, 1)` in the joint
   space: the pose keeps :math:`(\psi, r)` and :math:`g^2` grows, so no
   singularity is met (and :math:`S_1`, a cylinder on :math:`C`, is never crossed).
2. At a fixed level :math:`\nu`, move in the :math:`(\delta_2, \delta_3)` plane
   from the start's point to the goal's, crossing only arc :math:`\ell` of the
   deltoid :math:`C` to leave it (:math:`\ell` the start's label, see
   :mod:`symmetric3rpr.assembly_modes`), going around :math:`C` outside it, and
   entering through the goal's arc; with equal labels, staying inside
   :math:`C` (or outside it, for label 0).
3. Come down to the goal's :math:`\nu`, again along :math:`(1, 1, 1)`.

Made general here. At a fixed :math:`\nu` the pose's :math:`(\psi, r)` along a
path in the :math:`(\delta_2, \delta_3)` plane does not depend on :math:`\nu`,
and :math:`g^2 = (\nu - 4(\delta_2 + \delta_3))/12 - r^2` (from (4)-(8)). So the
plane path is chosen first, :math:`(\psi, r)` is continued along it by Newton's
method on :math:`\Phi(\psi, r) = (\delta_2, \delta_3)` (equations (7)-(8)) in
small steps, and then :math:`\nu` is chosen so that :math:`g \ge` ``margin``
at all of its samples (between two samples the straight joint segment is verified to keep
:math:`\det J` of one sign, :func:`~symmetric3rpr.segments.verify_segments`, not to keep
:math:`|g| \ge` ``margin``).

Routing in the plane uses two facts about :math:`C` (an affine image of a
deltoid): it is star-shaped about the centroid :math:`o` of its cusps, so the
segment from :math:`o` to an inner point stays inside and the part of a ray
from :math:`o` beyond :math:`C` stays outside; and it lies inside the triangle
of its cusps, so a scaled copy of that triangle goes around it. Arc :math:`k` is
crossed along the ray from :math:`o` through its middle point (radial offsets
are affine-invariant, unlike normals). Where a straight segment would do, it
is used unless it brings the pose much closer to :math:`\Sigma_1` than the
detour (near a cusp of :math:`C` all solutions are close to :math:`\Gamma`).
Every segment is checked exactly against :math:`C` (the discriminant of (9)
along a segment is a quartic in its parameter) and the whole plan is checked
at the end: the continued pose must be the goal, and every step at most
``max_step``.
"""

from __future__ import annotations

import dataclasses
import importlib
from collections import OrderedDict
from dataclasses import dataclass, field

import numpy as np

from ._validation import finite_scalar, last_axis, positive_scalar, takes_manipulator
from .assembly_modes import (
    arc_midpoints,
    assembly_mode_label,
    deltoid_discriminant_unchecked,
    inside_deltoid,
    length_scale,
)
from .continuation import MAX_SAMPLES, LevelTooLow, Stalled, TooManySamples, continue_poses, lift
from .coordinates import (
    g_squared_from_nu,
    nu_delta_from_joint,
    nu_from_rho1_sq,
)
from .kinematics import Manipulator
from .segments import RESOLVED, pose_resolution, verify_segments
from .singularities import (
    aspect,
    critical_r,
    cusp_points,
    deltoid_center,
    jacobian_determinant,
)
from .strokes import PSI_SAMPLES, NoStrokePath, least_stroke, leg_lower_limits, stroke_limits, stroke_path

__all__ = [
    "PathPlan",
    "plan_path",
    "minimal_stroke",
    "plan_scale",
    "MAX_SAMPLES",
    "DEFAULT_MAX_STEP",
]

_TWO_PI = 2.0 * np.pi
_GATES = (0.2, 0.1, 0.05)  # half-widths of the gates through the arcs, relative to the radius of C
_RINGS = (1.15, 1.5, 2.0, 4.0)  # scale factors of the triangle of the cusps that goes round C
DEFAULT_MAX_STEP = 0.01
"""The default ``max_step`` of :func:`plan_path` and :func:`symmetric3rpr.loops.cusp_loop`, relative to
:func:`plan_scale` (the largest step of r or g between samples)."""
_ROUTE_STEP = 0.05  # the step of the route's continuation, relative to the scale
_REFINES = 6  # halvings of the step when a segment of a plan fails verify_segments


@dataclass(frozen=True, eq=False)
class PathPlan:
    r"""A singularity-free path in the joint space from ``start`` to ``goal``.

    Attributes
    ----------
    manipulator : Manipulator
    start, goal : ndarray, shape (3,)
        The poses :math:`(\psi, r, g)` as given.
    rho_sq : ndarray, shape (N, 3)
        The joint-space path :math:`(\rho_1^2, \rho_2^2, \rho_3^2)`, from the leg
        lengths of ``start`` to those of ``goal``.
    poses : ndarray, shape (N, 3)
        The pose at each sample, by continuation along the path. :math:`\psi` is
        not wrapped (the path is continuous) and :math:`g` keeps the sign of the
        start's :math:`g`; ``poses[0]`` is ``start`` and ``poses[-1]`` is ``goal``
        up to the identification :math:`(\psi, r, g) = (\psi + \pi, -r, -g)`.
        Between samples :math:`r` and :math:`g` move by at most ``max_step`` and :math:`\psi`
        by at most ``max_step / scale``.
    delta : ndarray, shape (N, 2)
        :math:`(\delta_2, \delta_3)` at each sample.
    nu_samples : ndarray, shape (N,)
        :math:`\nu = \rho_1^2 + \rho_2^2 + \rho_3^2` at each sample.
    phase : ndarray of int, shape (N,)
        0 while moving along :math:`(1, 1, 1)` at the start's
        :math:`(\delta_2, \delta_3)`, 1 at the working level, 2 coming to the goal's :math:`\nu`.
    labels : ndarray of int, shape (N,)
        The assembly-mode label of each pose.
    nu : float
        The working level.
    waypoints : ndarray, shape (K, 2)
        Corners of the path in the :math:`(\delta_2, \delta_3)` plane, at level ``nu``.
    start_label, goal_label : int
    aspect : int
        The common aspect (sign of :math:`\det J`) of start and goal.
    margin : float
        The lower bound asked for :math:`|g|` at the working level, held at its samples (between
        them only :math:`\det J \ne 0` is verified; far out in :math:`r` on thin triangles a
        straight joint segment can dip below it).
    min_abs_det : float
        :math:`\min |\det J|` along the path: over the samples and the sub-steps with which
        :func:`~symmetric3rpr.segments.verify_segments` followed every segment between them (each
        factor of :math:`\det J` moves by at most half its value over a sub-step, so this is, to
        first order, within a factor 2.25 of the minimum over the continuous path).
    max_step : float
        The largest step of :math:`r` and :math:`g` between samples.
    scale : float
        :func:`plan_scale` of the manipulator: :math:`\psi` steps by at most ``max_step / scale``.
    limits : symmetric3rpr.strokes.StrokeLimits or None
        The leg-length limits the plan keeps (:func:`symmetric3rpr.strokes.stroke_limits`), or None.

    Examples
    --------
    The paper's plan (:func:`symmetric3rpr.example_plan.paper_example_plan`): it rises along
    :math:`(1, 1, 1)`, moves at :math:`\nu = 8`, and comes down by 0.005 to the goal's
    :math:`\nu \approx 7.99`:

    >>> from symmetric3rpr.example_plan import paper_example_plan
    >>> plan = paper_example_plan()
    >>> sorted(set(plan.phase.tolist()))
    [0, 1, 2]
    >>> print(plan.nu_samples[plan.travel].round(6).min(), round(float(plan.nu_samples[-1]), 5))
    8.0 7.99492
    >>> bool(plan.rho_sq.shape == (len(plan), 3))
    True
    """

    manipulator: Manipulator
    start: np.ndarray
    goal: np.ndarray
    rho_sq: np.ndarray
    poses: np.ndarray
    delta: np.ndarray
    nu_samples: np.ndarray
    phase: np.ndarray
    labels: np.ndarray
    nu: float
    waypoints: np.ndarray
    start_label: int
    goal_label: int
    aspect: int
    margin: float
    min_abs_det: float
    max_step: float = field(default=0.01)
    scale: float = field(default=1.0)
    limits: object = field(default=None)

    def __len__(self):
        return len(self.rho_sq)

    @property
    def rho(self):
        r"""Leg lengths :math:`(\rho_1, \rho_2, \rho_3)`, array (N, 3)."""
        return np.sqrt(self.rho_sq)

    @property
    def max_leg_length(self):
        r"""The longest leg :math:`\rho_i` the plan needs: each :math:`\rho_i^2` is linear along a joint
        segment, so its largest value is at a sample."""
        return float(np.sqrt(np.max(self.rho_sq)))

    @property
    def travel(self):
        """Boolean mask of the samples at the working level (phase 1)."""
        return self.phase == 1


# ------------------------------------------------------------- plane geometry
def _segment_crossings(m, a, b):
    r"""Parameters :math:`s \in [0, 1]` where the segment :math:`a + s(b - a)` meets :math:`C`.

    The coefficients of (9) are affine in :math:`(\delta_2, \delta_3)`, so its
    discriminant along the segment is a polynomial of degree 4 in :math:`s`
    (the quartic equation of :math:`C`, Section III-A): it is interpolated
    exactly at Chebyshev nodes and its real roots in :math:`[0, 1]` are returned
    (touching points included, the ends excluded), so no thin part of :math:`C` near a cusp is missed.
    """
    nodes = 0.5 - 0.5 * np.cos(np.pi * (np.arange(9) + 0.5) / 9)
    values = deltoid_discriminant_unchecked(m, a + nodes[:, None] * (b - a))
    scale = np.max(np.abs(values))
    if scale == 0:
        return np.array([0.0])
    coef = np.polyfit(nodes, values / scale, 4)
    roots = np.roots(coef) if np.any(coef[:-1] != 0) else np.array([])
    real = roots[np.abs(roots.imag) < 1e-7].real
    return np.sort(real[(real > 1e-10) & (real < 1 - 1e-10)])


def _all(m, points, inside):
    """Whether a polyline lies entirely inside (or outside) C, never meeting it."""
    points = np.asarray(points, dtype=float)
    for p, q in zip(points[:-1], points[1:], strict=True):
        if len(_segment_crossings(m, p, q)) or bool(inside_deltoid(m, 0.5 * (p + q))) != inside:
            return False
    return True


def _ray_hit_triangle(o, u, tri):
    """Distance t > 0 along the ray o + t u to the boundary of the triangle tri (o inside).

    An edge parallel to u to rounding (the sine of their angle at most 1e-15) is skipped: a test
    relative to the lengths of u and of the edge, so that the ray and triangle scaled by k (the
    (delta_2, delta_3) plane of the manipulator scaled by sqrt(k)) give k times the distance.
    """
    best = np.inf
    for i in range(3):
        p, q = tri[i], tri[(i + 1) % 3]
        e = q - p
        mat = np.array([[u[0], -e[0]], [u[1], -e[1]]])
        det = np.linalg.det(mat)
        if abs(det) <= 1e-15 * np.hypot(u[0], u[1]) * np.hypot(e[0], e[1]):
            continue
        t, s = np.linalg.solve(mat, p - o)
        if t > 0 and -1e-12 <= s <= 1 + 1e-12:
            best = min(best, t)
    return best


_ROUTE_KEPT = (
    OrderedDict()
)  # by geometry (the last 8): the centre of C, the rings and the gates of the routes


def _kept(m, what, compute):
    """``compute()`` for the geometry ``m``, kept by ``what`` (the route's pieces that depend on the
    geometry only: every plan of a manipulator would compute them again); its arrays read-only."""
    key = (m.b, m.d, m.h)
    table = _ROUTE_KEPT.get(key)
    if table is None:
        table = _ROUTE_KEPT[key] = {}
        while len(_ROUTE_KEPT) > 8:  # the oldest first
            _ROUTE_KEPT.popitem(last=False)
    _ROUTE_KEPT.move_to_end(key)
    if what not in table:
        found = compute()
        for array in found if isinstance(found, tuple) else (found,):
            array.setflags(write=False)
        table[what] = found
    return table[what]


def _centre(m):
    """deltoid_center(m), kept."""
    return _kept(m, "centre", lambda: deltoid_center(m))


def _ring(m, factor):
    """The triangle of the cusps of C scaled by ``factor`` about the centre o of C (kept)."""

    def ring():
        o = deltoid_center(m)
        return o, o + factor * (cusp_points(m) - o)

    return _kept(m, ("ring", factor), ring)


def _outside_options(m, x, y):
    """Candidate waypoints from x to y (both outside C or on it) staying outside C: the segment
    if it does, and the way round C along a scaled copy of the triangle of its cusps.

    The way round goes out from x along the ray from the centre o of C to the ring, along the
    ring, and in along the ray to y. C lies inside the triangle of its cusps and is star-shaped
    about o, so the radial parts stay outside C (they are not checked: near C a numerical check
    would see the touching point as a crossing) and the ring part is checked; rings farther out
    are tried if rounding makes the first one touch C.
    """
    options = [[x, y]] if _all(m, [x, y], False) else []
    for factor in _RINGS:
        o, tri = _ring(m, factor)

        def project(p, o=o, tri=tri):
            u = (p - o) / np.linalg.norm(p - o)
            return o + max(_ray_hit_triangle(o, u, tri), np.linalg.norm(p - o)) * u

        px, py = project(x), project(y)
        ax, ay = np.arctan2(*(px - o)[::-1]), np.arctan2(*(py - o)[::-1])
        turn = np.mod(ay - ax + np.pi, _TWO_PI) - np.pi  # shorter way round
        corners = []
        for v in tri:
            a = np.mod((np.arctan2(*(v - o)[::-1]) - ax) * np.sign(turn), _TWO_PI)
            if 0 < a < abs(turn):
                corners.append((a, v))
        corners.sort(key=lambda av: av[0])
        ring = [px] + [v for _, v in corners] + [py]
        if _all(m, ring, False):
            return options + [[x] + ring + [y]]
    raise ValueError(
        f"the curve C of {m!r} is too close to degenerate in floating point for the planner "
        "(no ring around it is clear of it): choose a less extreme geometry"
    )


def _inside_options(m, x, y):
    """Candidate waypoints from x to y (both inside C or on it) staying inside C: the segment if
    it does, and the way through the centre of C (inside C because C is star-shaped about its
    centre; not checked, since near C a numerical check would see the touching point as a crossing)."""
    options = [[x, y]] if _all(m, [x, y], True) else []
    return options + [[x, _centre(m), y]]


def _arc_gate(m, k):
    """Points just inside and just outside the middle of arc k, on the ray from the centre (kept).

    Gates closer to the arc are tried if rounding makes the first one meet C other than once.
    """
    return _kept(m, ("gate", k), lambda: _new_arc_gate(m, k))


def _new_arc_gate(m, k):
    """:func:`_arc_gate` computed."""
    o = deltoid_center(m)
    p = arc_midpoints(m)[1][k - 1]
    for width in _GATES:
        inner, outer = o + (1 - width) * (p - o), o + (1 + width) * (p - o)
        once = len(_segment_crossings(m, inner, outer)) == 1
        if once and inside_deltoid(m, inner) and not inside_deltoid(m, outer):
            return inner, outer
    raise ValueError(
        f"the curve C of {m!r} is too close to degenerate in floating point for the planner "
        f"(no gate through arc {k} crosses it once): choose a less extreme geometry"
    )


def _clearance(m, psi, r):
    r""":math:`\min |r - r_\Gamma(\psi)|` along a continued path: the distance to :math:`\Sigma_1` in :math:`r`."""
    return float(np.min(np.abs(r - critical_r(m, psi))))


def _legs(m, d_start, l_start, d_goal, l_goal):
    """The legs of the route: for each, its candidate polylines (see :func:`_plane_route`)."""
    if l_start == l_goal:
        return [(_outside_options if l_start == 0 else _inside_options)(m, d_start, d_goal)]
    legs, here = [], d_start
    if l_start:
        inner, outer = _arc_gate(m, l_start)
        legs += [_inside_options(m, here, inner), [[inner, outer]]]
        here = outer
    if l_goal:
        inner, outer = _arc_gate(m, l_goal)
        legs += [_outside_options(m, here, outer), [[outer, inner]], _inside_options(m, inner, d_goal)]
    else:
        legs += [_outside_options(m, here, d_goal)]
    return legs


def _plane_route(m, pose, d_start, l_start, d_goal, l_goal, step):
    """Corners of the path in the (delta2, delta3) plane (see the module docstring).

    The route is a chain of legs between fixed anchors (start, the gates of the arcs crossed,
    goal). A leg that may be straight or must go round (via the centre of C inside it, along the
    triangle ring outside it) is continued both ways from the pose at its first anchor; the
    straight way is kept unless its distance to Sigma_1 is less than half that of the other.
    ``step`` is ``(max_step, scale)`` of :func:`~symmetric3rpr.continuation.continue_poses`.
    """
    route = [np.asarray(d_start, dtype=float)]
    psi, r = pose
    square = step[1] * step[1]  # delta is a square: a corner is dropped only if the last one to rounding
    for options in _legs(m, d_start, l_start, d_goal, l_goal):
        runs = []
        for opt in options:
            pts = np.array(opt, dtype=float)
            try:
                _, ps, rs = continue_poses(m, pts, psi, r, *step)
            except Stalled:
                continue
            runs.append((_clearance(m, ps, rs), pts, ps[-1], rs[-1]))
        if not runs:
            raise Stalled
        best = runs[0] if runs[0][0] >= 0.5 * max(run[0] for run in runs) else max(runs, key=lambda t: t[0])
        _, pts, psi, r = best
        for p in pts[1:]:
            if np.linalg.norm(p - route[-1]) > 1e-12 * (square + np.linalg.norm(p)):
                route.append(p)
    return np.array(route)


# ------------------------------------------------------------------- planner
def _pose(name, value):
    pose = last_axis(name, value, 3)
    if pose.shape != (3,):
        raise ValueError(f"{name} must be one pose (psi, r, g), shape (3,), got shape {pose.shape}")
    return pose


def _aspect(m, name, pose):
    try:
        return aspect(m, *pose)
    except ValueError as exc:
        raise ValueError(
            f"{name} = {tuple(pose)} is singular (on Sigma_1, r = critical_r(psi), or on Sigma_2, g = 0): "
            "it has no aspect and no singularity-free path leaves or reaches it"
        ) from exc


def _positive_g(pose):
    """The representative with g > 0 of a pose: (psi + pi, -r, -g) if g < 0."""
    psi, r, g = pose
    return (psi + np.pi, -r, -g) if g < 0 else (psi, r, g)


@takes_manipulator
def plan_scale(m):
    """The length scale of ``m`` to which the planner's step and margin are relative.

    It is :func:`symmetric3rpr.assembly_modes.length_scale` (1 for the paper's example), a float.
    """
    return length_scale(m)


@takes_manipulator
def plan_path(m, start, goal, *, margin=None, nu=None, max_step=None, limits=None):
    r"""Plan a singularity-free path in the joint space from ``start`` to ``goal`` (Section V).

    Rise along :math:`(1, 1, 1)` to a working level :math:`\nu`, move at that
    level in the :math:`(\delta_2, \delta_3)` plane (leave the deltoid :math:`C`
    through the arc of the start's label, go around :math:`C` outside it, enter
    through the arc of the goal's label; with equal labels stay inside
    :math:`C`, or outside it for label 0), then come down to the goal's
    :math:`\nu`. The pose is continued along the whole path; it is checked to
    arrive at the goal.

    Parameters
    ----------
    m : Manipulator
    start, goal : array_like, shape (3,)
        Poses :math:`(\psi, r, g)`, non-singular and in the same aspect. They are copied.
    margin : float, optional
        Lower bound for :math:`|g|` at the working level (distance to
        :math:`\Sigma_2`, where :math:`\det J = 0`); positive. Default: ``0.1 * plan_scale(m)``
        (0.1 for the paper's example).
    nu : float, optional
        The working level. By default the least level at which :math:`|g| \ge`
        ``margin`` at every sample of the plane path, or the start's or goal's :math:`\nu` if
        higher. The paper's example uses :math:`\nu = 8`.
    max_step : float, optional
        Largest change of :math:`r` or :math:`g` between samples; :math:`\psi` changes by at
        most ``max_step / plan_scale(m)``. Positive and at most ``plan_scale(m)``. Default:
        ``0.01 * plan_scale(m)`` (0.01 for the paper's example).
    limits : tuple of float, or array_like, shape (3, 2), optional
        Leg-length limits (not squared), the same for all legs or per leg ``[min, max]``. With
        them the plan keeps every leg inside the limits at every sample (the admissible box is
        convex in :math:`\rho^2`, so the joint segments between samples are inside too): it
        follows the admissible poses of :mod:`symmetric3rpr.strokes` (a turn of :math:`\psi`
        along the arc that holds start and goal, :math:`r` and :math:`g` in the middle of their
        admissible intervals) instead of the paper's route, so ``margin`` and ``nu`` do not apply;
        its steps are also at most a quarter of the pose's distance to :math:`\Sigma_1 \cup \Sigma_2`.

    Returns
    -------
    PathPlan
        Verified on its segments, with or without limits: every joint segment between samples is
        followed by :func:`~symmetric3rpr.segments.verify_segments` (a sub-stepped continuation
        of the pose, :math:`\det J` of one sign); where a segment fails, the plan is recomputed
        with half the step (at most 6 times) before a ValueError.

    Raises
    ------
    ValueError
        If start or goal is singular, if they are in different aspects (then every path between
        them crosses :math:`\Sigma_1` or :math:`\Sigma_2`), if the given ``nu`` is too low for
        ``margin``, or if ``max_step`` is so small, or ``nu`` or ``margin`` so large, that the
        plan would need more than :data:`~symmetric3rpr.continuation.MAX_SAMPLES` samples (refused before
        the fine samples
        are computed, with the least ``max_step`` or largest value that would do). With ``limits``:
        if they are malformed, do not contain the legs of start or goal, or admit no path
        between them (the message names ``limits`` and the least common ``rho_max`` that would).
    TypeError
        If an argument is not a Manipulator, a pose or a real number.

    Examples
    --------
    The paper's plan (Section V, Figure 11): from a start of label 3
    (:func:`symmetric3rpr.example_plan.example_start`) to the goal of Figure 10, label 0, at
    the working level :math:`\nu = 8`, arriving at the goal's legs
    :math:`\rho \approx (2.34, 1.12, 1.12)`:

    >>> import numpy as np
    >>> from symmetric3rpr import Manipulator, plan_path
    >>> from symmetric3rpr.example_plan import example_start
    >>> m = Manipulator(1, 0, 1)
    >>> plan = plan_path(m, example_start(m), (np.pi / 4, 1.1, 0.4), nu=8.0)
    >>> plan.start_label, plan.goal_label, plan.nu
    (3, 0, 8.0)
    >>> sorted(set(plan.labels.tolist()))  # leaves C through arc 3: no other label on the way
    [0, 3]
    >>> print(plan.rho[-1].round(2))
    [2.34 1.12 1.12]
    """
    if limits is not None:
        return _plan_in_stroke(m, start, goal, limits, margin, nu, max_step)
    start, goal, margin, max_step, scale, asp = _check_plan_inputs(m, start, goal, margin, max_step)
    step, failing = max_step, []
    for _ in range(_REFINES + 1):
        plan = _route_plan(m, start, goal, margin, nu, (max_step, step, scale), asp)
        check = verify_segments(m, plan.rho_sq, plan.poses, scale=scale)
        if check.all_ok:
            return dataclasses.replace(
                plan, min_abs_det=min(plan.min_abs_det, float(np.min(check.min_abs_det, initial=np.inf)))
            )
        failing.append(len(check.failed) / len(check.ok))
        if _everywhere(failing):
            break
        step *= 0.5
    raise ValueError(
        f"the plan from start = {start.tolist()} to goal = {goal.tolist()} fails its verification between samples "
        f"(segments {check.failed[:5].tolist()}, {failing[-1]:.0%} of them) at max_step = {step:g}: the "
        f"sub-stepped continuation could not confirm that the pose stays in its aspect along them for "
        f"{m!r} (a plan is returned only when every segment is confirmed)"
        + (_EVERYWHERE if _everywhere(failing) else "")
        + "; give leg-length limits (limits=) or move the start or the goal"
    )


_EVERYWHERE = (
    "; most segments fail at two steps in a row, so a finer step does not help: along this route "
    "the leg lengths determine the pose only to far more than the check's rounding (thin triangles "
    "far out in r)"
)


def _everywhere(failing):
    """Whether refining stops: more than half the segments failed in each of the last two rounds.

    A pose that leaves its aspect between two samples fails a few segments, and halving the step
    finds a route or keeps failing a few; failures all along the path are the conditioning of
    the poses (the legs far longer than the triangle is high), which a finer step does not cure.
    """
    return len(failing) >= 2 and min(failing[-2:]) > 0.5


def _route_plan(m, start, goal, margin, nu, steps, asp):
    """The plan of the paper's route with samples ``step`` apart (``steps = (max_step, step, scale)``)."""
    asked, max_step, scale = steps
    l_s, l_g = (int(v) for v in assembly_mode_label(m, *np.stack([start, goal], axis=-1)))  # elementwise
    ps, pg = _positive_g(start), _positive_g(goal)
    d_s, d_g = m.deltas(ps[0], ps[1]), m.deltas(pg[0], pg[1])
    nu_s, nu_g = (float(nu_delta_from_joint(m.leg_lengths_squared(*p))[0]) for p in (start, goal))
    try:
        route = _plane_route(m, ps[:2], d_s, l_s, d_g, l_g, (_ROUTE_STEP * scale, scale))
        level, delta, psi, r = _working_level(m, route, (ps, pg), (nu_s, nu_g), nu, margin, (max_step, scale))
    except Stalled as exc:
        raise ValueError(
            f"no path from start = {np.asarray(start).tolist()} to goal = {np.asarray(goal).tolist()} could be continued: it comes within "
            f"rounding of a singularity for {m!r}. Move the start or the goal away from Sigma_1"
        ) from exc
    except TooManySamples as exc:
        raise ValueError(
            f"max_step = {max_step:g} is too small: the plan would need more than MAX_SAMPLES = "
            f"{MAX_SAMPLES} samples; use a larger max_step"
        ) from exc

    # The continued pose must be the goal (psi modulo 2 pi, with g > 0).
    turns = np.round((psi[-1] - pg[0]) / _TWO_PI)
    tol = 1e-8 * (scale + abs(pg[1]))
    if abs(psi[-1] - pg[0] - turns * _TWO_PI) * scale > tol or abs(r[-1] - pg[1]) > tol:
        raise ValueError(
            f"with max_step = {max_step:g} the continuation arrived at (psi, r) = ({psi[-1]:.6g}, {r[-1]:.6g}), "
            f"not at the goal's ({pg[0]:.6g}, {pg[1]:.6g}): it jumped to another solution; use a smaller max_step"
        )
    psi[-1], r[-1], delta[-1] = pg[0] + turns * _TWO_PI, pg[1], d_g
    poses, phase = _assemble(m, start, pg, level, delta, psi, r, max_step)
    rho_sq = m.leg_lengths_squared(poses[:, 0], poses[:, 1], poses[:, 2])
    det = np.abs(jacobian_determinant(m, poses[:, 0], poses[:, 1], poses[:, 2]))
    return _plan_of(
        m,
        (start, goal),
        poses,
        rho_sq,
        phase,
        nu=level,
        waypoints=route,
        start_label=l_s,
        goal_label=l_g,
        aspect=int(asp),
        margin=margin,
        min_abs_det=float(det.min()),
        max_step=asked,
        scale=scale,
    )


def _plan_of(m, ends, poses, rho_sq, phase, **fields):
    """The PathPlan of ``poses`` at ``rho_sq``: its planes, levels and labels, and the ``fields`` given
    (``nu`` by default the highest level of the samples; ``start_label`` and ``goal_label`` by
    default those of start and goal, labelled with the samples: the label is elementwise)."""
    start, goal = ends
    nu_samples = nu_delta_from_joint(rho_sq)[0]
    fields.setdefault("nu", float(np.max(nu_samples)))
    if "start_label" in fields:
        labels = assembly_mode_label(m, poses[:, 0], poses[:, 1], poses[:, 2])
    else:
        every = np.concatenate([poses, [start, goal]])
        labels = assembly_mode_label(m, every[:, 0], every[:, 1], every[:, 2])
        fields["start_label"], fields["goal_label"] = int(labels[-2]), int(labels[-1])
        labels = labels[:-2]
    return PathPlan(
        manipulator=m,
        start=start,
        goal=goal,
        rho_sq=rho_sq,
        poses=poses,
        delta=m.deltas(poses[:, 0], poses[:, 1]),
        nu_samples=nu_samples,
        phase=phase.astype(int),
        labels=np.asarray(labels),
        **fields,
    )


def _assemble(m, start, pg, level, delta, psi, r, max_step):
    """The poses of the plan (rise, travel at the level, fall) and their phases."""
    g = np.sqrt(np.maximum(g_squared_from_nu(level, delta, r), 0.0))
    travel = np.stack([psi, r, g], axis=-1)
    ps = _positive_g(start)
    rise = lift(ps[0], ps[1], ps[2], g[0], max_step)
    fall = lift(travel[-1, 0], travel[-1, 1], g[-1], pg[2], max_step)
    poses = np.concatenate([rise, travel[1:], fall[1:]])
    phase = np.concatenate([np.zeros(len(rise)), np.ones(len(travel) - 1), np.full(len(fall) - 1, 2)])
    if start[2] < 0:  # back to the start's representative
        poses = np.stack([poses[:, 0] - np.pi, -poses[:, 1], -poses[:, 2]], axis=-1)
    poses[0] = start
    return poses, phase


def _check_plan_inputs(m, start, goal, margin, max_step):
    """The checked inputs of :func:`plan_path`, its scale and the common aspect of start and goal."""
    scale = plan_scale(m)
    start = _pose("start", start)
    goal = _pose("goal", goal)
    margin = 0.1 * scale if margin is None else positive_scalar("margin", margin)
    if margin > 1e6 * scale:
        raise ValueError(
            f"margin must be at most 1e6 * plan_scale(m) = {1e6 * scale:g} (a level nu beyond "
            f"1e12 times the manipulator's size squared), got {margin:g}"
        )
    max_step = DEFAULT_MAX_STEP * scale if max_step is None else positive_scalar("max_step", max_step)
    if max_step > scale:
        raise ValueError(
            f"max_step must be at most plan_scale(m) = {scale:g} (a step of one radian in psi), "
            f"got {max_step:g}"
        )
    asp_s, asp_g = _aspect(m, "start", start), _aspect(m, "goal", goal)
    both = pose_resolution(m, np.stack([start, goal]))  # elementwise: each pose's own
    for name, pose, unresolved in (("start", start, float(both[0])), ("goal", goal, float(both[1]))):
        if not unresolved <= RESOLVED:
            raise ValueError(
                f"{name} = {pose.tolist()} is too close to a singularity for its legs to fix it: in "
                f"double precision their rounding moves g or r_Gamma(psi) - r (the factors of det J, "
                f"its distances to Sigma_2 and Sigma_1) by {unresolved:.3g} times itself (at most "
                f"{RESOLVED:g} can be verified, symmetric3rpr.segments.pose_resolution); move it "
                "away from the singular surfaces or nearer the base"
            )
    if asp_s != asp_g:
        raise ValueError(
            f"start and goal are in different aspects ({asp_s:+d} and {asp_g:+d}: signs of det J). "
            "The aspects are the connected components of the workspace minus the singular surfaces "
            "Sigma_1 and Sigma_2, so every path from one to the other meets a singularity: "
            "no singularity-free path exists"
        )
    return start, goal, margin, max_step, scale, asp_s


def _check_samples(m, poses, delta, psi, r, level, step, who):
    """ValueError naming ``who`` (max_step, nu or margin) if the plan would need more than MAX_SAMPLES.

    Estimated from the coarse samples ``delta, psi, r`` of the route at ``level``: the length of
    the travel in the metric of :func:`~symmetric3rpr.continuation.continue_poses` and of the rise and the fall, over ``max_step``.
    """
    max_step, scale = step
    travel = float(np.sum(np.maximum(np.abs(np.diff(psi)) * scale, np.abs(np.diff(r)))))
    g = np.sqrt(np.maximum(g_squared_from_nu(level, delta, r), 0.0))
    lifts = abs(g[0] - poses[0][2]) + abs(g[-1] - poses[1][2])
    need = (travel + lifts + float(np.sum(np.abs(np.diff(g))))) / max_step
    if need <= MAX_SAMPLES:
        return
    if who[0] == "max_step":
        raise ValueError(
            f"max_step = {max_step:g} is too small: the plan would need about {need:.3g} samples, "
            f"more than MAX_SAMPLES = {MAX_SAMPLES}; use max_step >= {1.01 * need * max_step / MAX_SAMPLES:.3g}"
        )
    name, value = who
    raise ValueError(
        f"{name} = {value:g} is too large: the plan would rise "
        f"by {lifts:.3g} in g, about {need:.3g} samples of max_step = {max_step:g}, more than "
        f"MAX_SAMPLES = {MAX_SAMPLES}; lower {name} or raise max_step"
    )


def _working_level(m, route, poses, nu_ends, nu, margin, step):
    r"""The working level :math:`\nu` and the samples ``delta, psi, r`` of the plane path at it.

    Pass 1 (coarse): the level needed, with slack for what happens between its samples.
    Pass 2 (fine, g limited per step too) at that level; with ``nu`` free, pass 3 at the exact
    level the fine samples need (raising the level afterwards only shortens the g steps).
    ``step`` is ``(max_step, scale)``; the level is raised at most 60 times in pass 2.
    """
    nu_s, nu_g = nu_ends
    ps = poses[0]
    max_step, scale = step
    delta, psi, r = continue_poses(m, route, ps[0], ps[1], _ROUTE_STEP * scale, scale)

    def need(delta, r):
        # the level nu at which g = margin (nu of rho1^2 = 4 (r^2 + margin^2)), and its largest step
        f = nu_from_rho1_sq(4.0 * (r * r + margin * margin), delta)
        return float(np.max(f)), float(np.max(np.abs(np.diff(f)), initial=0.0))

    def too_low(level, needed):
        return ValueError(
            f"nu = {level:g} is too low: |g| would fall below margin = {margin:g} on the way; "
            f"nu >= {needed:.6g} is needed for this path"
        )

    needed, slack = need(delta, r)
    _check_samples(m, poses, delta, psi, r, max(nu_s, nu_g), step, ("max_step", max_step))
    if nu is None:
        level = max(needed + slack, nu_s, nu_g)
        _check_samples(m, poses, delta, psi, r, level, step, ("margin", margin))
        for k in range(60):
            try:
                delta, psi, r = continue_poses(m, route, ps[0], ps[1], max_step, scale, nu=level)
                break
            except LevelTooLow:  # raised by at least 1e-3 of the level (or of scale^2: nu is a square)
                level += max(slack, 1e-3 * (scale * scale + abs(level))) * 2.0**k
        else:
            raise ValueError(f"no working level found for margin = {margin:g}: give nu")
        exact = max(need(delta, r)[0], nu_s, nu_g)
        if exact >= level:
            level = exact  # higher than pass 2's level: only shortens its g steps
        else:
            try:
                fine = continue_poses(m, route, ps[0], ps[1], max_step, scale, nu=exact)
                delta, psi, r = fine
                level = max(exact, need(delta, r)[0])
            except LevelTooLow:
                pass  # keep the samples and the level of pass 2
    else:
        level = finite_scalar("nu", nu)
        if level < needed:
            raise too_low(level, needed)
        _check_samples(m, poses, delta, psi, r, level, step, ("nu", level))
        try:
            delta, psi, r = continue_poses(m, route, ps[0], ps[1], max_step, scale, nu=level)
        except LevelTooLow as exc:
            raise too_low(level, needed + slack) from exc
        if level < need(delta, r)[0] - 1e-9 * (scale * scale + level):  # to rounding, in units of nu
            raise too_low(level, need(delta, r)[0])
    return level, delta, psi, r


# ---------------------------------------------------------- within a stroke
def _stroke_limits_for(m, start, goal, limits):
    """The checked limits, which must contain the legs of start and goal (ValueError naming limits)."""
    return stroke_limits(limits, np.stack([m.leg_lengths_squared(*start), m.leg_lengths_squared(*goal)]))


def _no_stroke_path(m, start, goal, lim):
    """The ValueError of plan_path when no path inside ``lim`` joins start and goal."""
    try:
        needed, _ = least_stroke(m, start, goal, lim.rho_min)
        hint = (
            f"; the smallest common rho_max that allows it (with these lower limits) is {needed:.6g} "
            "(minimal_stroke gives it with its plan)"
        )
    except NoStrokePath:
        hint = ""
    return ValueError(
        f"no singularity-free path from start = {start.tolist()} to goal = {goal.tolist()} keeps every leg inside "
        f"limits {lim!r}: in their aspect, the poses with legs inside the limits form arcs of psi "
        f"(symmetric3rpr.strokes, decided at {PSI_SAMPLES} angles per turn with the narrow passages refined), "
        f"and the two poses are on different arcs{hint}"
    )


def _plan_in_stroke(m, start, goal, limits, margin, nu, max_step):
    """plan_path with limits: the stroke path of symmetric3rpr.strokes, verified on its segments."""
    if margin is not None or nu is not None:
        raise ValueError(
            "margin and nu set the paper's route (rise to a level nu, keep |g| >= margin); with "
            "limits the plan follows the admissible poses instead: give limits, or margin and nu"
        )
    start, goal, _, max_step, scale, asp = _check_plan_inputs(m, start, goal, None, max_step)
    lim = _stroke_limits_for(m, start, goal, limits)
    step, failing = max_step, []
    for _ in range(_REFINES + 1):
        try:
            poses, phase = stroke_path(m, start, goal, lim, step, scale)
        except NoStrokePath as exc:
            raise _no_stroke_path(m, start, goal, lim) from exc
        rho_sq = m.leg_lengths_squared(poses[:, 0], poses[:, 1], poses[:, 2])
        check = verify_segments(m, rho_sq, poses, scale=scale)
        if check.all_ok:
            break
        failing.append(len(check.failed) / len(check.ok))
        if _everywhere(failing):
            break
        step *= 0.5
    if not check.all_ok:
        raise ValueError(
            f"the path inside limits {lim!r} could not be verified on its segments at "
            f"max_step = {step:g}: it passes too close to a singularity or to a limit (start or "
            f"goal, or a narrow passage of the admissible poses just above the least stroke: a "
            f"larger rho_max widens it)" + (_EVERYWHERE if _everywhere(failing) else "")
        )
    rho_sq = np.clip(rho_sq, lim.lo_sq, lim.hi_sq)  # rounding only: the poses are strictly inside
    corners = np.concatenate([[0], np.flatnonzero(np.diff(phase) != 0) + 1, [len(poses) - 1]])
    return _plan_of(
        m,
        (start, goal),
        poses,
        rho_sq,
        phase,
        waypoints=m.deltas(poses[corners, 0], poses[corners, 1]),
        aspect=int(asp),
        margin=float(np.min(np.abs(poses[:, 2]))),
        min_abs_det=float(np.min(check.min_abs_det)),
        max_step=max_step,
        scale=scale,
        limits=lim,
    )


_STROKE_BUMP, _STROKE_BUMPS = 1.6e-4, 3  # least_stroke's bracket (5e-4) plus 4.8e-4 stays below 1e-3


@takes_manipulator
def minimal_stroke(m, start, goal, *, rho_min=0.0, max_step=None):
    r"""The smallest common upper limit of the legs that lets ``start`` reach ``goal``, with its plan.

    The least :math:`\rho_{\max}` (relative accuracy 1e-3, from above) for which a path with no
    singularity and every leg in :math:`[\rho_{\min}, \rho_{\max}]` joins the two poses:
    :func:`symmetric3rpr.strokes.least_stroke` (a bisection on :math:`\rho_{\max}` of the
    connectivity test of :mod:`symmetric3rpr.strokes`), and the plan of :func:`plan_path` inside
    ``limits = (rho_min, rho_max)``, verified on its segments.

    Just above the threshold the poses join through a narrow passage next to a singularity (the
    admissible set closes at a singular pose there), where the plan's segments may not verify:
    ``rho_max`` is then raised by steps of 1.6e-4 (relative), at most three times, staying within
    the accuracy.

    Parameters
    ----------
    m : Manipulator
    start, goal : array_like, shape (3,)
        Regular poses in the same aspect.
    rho_min : float or array_like, shape (3,)
        The lower limit of the legs (leg lengths, not squared; the same for all or per leg), at most
        the legs of start and goal.
    max_step : float, optional
        As for :func:`plan_path`.

    Returns
    -------
    rho_max : float
        Joined with it, and not with ``rho_max * (1 - 1e-3)`` (unless the legs of start or goal
        already need ``rho_max``: then it is their longest leg).
    plan : PathPlan
        The plan within ``(rho_min, rho_max)``.

    Raises
    ------
    ValueError
        As :func:`plan_path`, or if ``rho_min`` is negative or above a leg of start or goal.
    """
    start, goal, _, max_step, scale, _ = _check_plan_inputs(m, start, goal, None, max_step)
    low = leg_lower_limits(rho_min)  # nonnegative; least_stroke: at most the legs, to rounding
    joined, _ = least_stroke(m, start, goal, low)
    for k in range(_STROKE_BUMPS + 1):
        rho_max = joined * (1.0 + k * _STROKE_BUMP)
        try:
            plan = plan_path(
                m, start, goal, limits=np.stack([low, np.full(3, rho_max)], -1), max_step=max_step
            )
        except NoStrokePath:
            raise
        except ValueError:  # not verified: the passage is narrow just above the threshold
            if k == _STROKE_BUMPS:
                raise
            continue
        return rho_max, plan


# ------------------------------------------------------------- moved names
# Compatibility: the cusp loops moved to symmetric3rpr.loops and the paper's example plan to
# symmetric3rpr.example_plan (issue 19), both above this module, so they cannot be imported here
# at load time. ``from symmetric3rpr.planning import cusp_loop`` keeps working through this
# module-level __getattr__ (PEP 562), which imports the new home when such a name is first asked.
_MOVED = {
    "cusp_loop": "loops",
    "cusp_loop_table": "loops",
    "example_start": "example_plan",
    "paper_example_plan": "example_plan",
}


def __getattr__(name):
    if name in _MOVED:
        return getattr(importlib.import_module(f"{__package__}.{_MOVED[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted([*globals(), *_MOVED])
