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
along all of it.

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

import math
from dataclasses import dataclass, field

import numpy as np

from . import example
from ._validation import choice, finite_scalar, last_axis, positive_scalar, takes_manipulator
from .assembly_modes import (
    _deltoid_discriminant,
    arc_midpoints,
    assembly_mode_label,
    characteristic_r,
    inside_deltoid,
    start_with_label,
)
from .coordinates import (
    _g_squared,
    canonical_pose,
    g_squared_from_nu,
    g_squared_from_rho1_sq,
    nu_delta_from_joint,
    nu_from_rho1_sq,
)
from .kinematics import EXACT_DISTANCE, Manipulator
from .singularities import (
    arc_label,
    aspect,
    critical_r,
    cusp_angles,
    cusp_points,
    cusp_radii,
    deltoid_center,
    jacobian_determinant,
    singularity_distances,
)

__all__ = [
    "PathPlan",
    "plan_path",
    "plan_scale",
    "MAX_SAMPLES",
    "example_goal",
    "example_start",
    "paper_example_plan",
    "cusp_loop",
    "cusp_loop_table",
]

_TWO_PI = 2.0 * np.pi
_GATES = (0.2, 0.1, 0.05)  # half-widths of the gates through the arcs, relative to the radius of C
_RINGS = (1.15, 1.5, 2.0, 4.0)  # scale factors of the triangle of the cusps that goes round C
MAX_SAMPLES = 10**6
"""The most samples a plan may have. :func:`plan_path` refuses a ``max_step``, ``nu`` or
``margin`` that would need more, with a ValueError naming it."""
_MAX_STEP = 0.01  # default largest step of r or g between samples, relative to the scale
_ROUTE_STEP = 0.05  # the step of the route's continuation, relative to the scale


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
        The lower bound asked for :math:`|g|` at the working level.
    min_abs_det : float
        :math:`\min |\det J|` over the samples.
    max_step : float
        The largest step of :math:`r` and :math:`g` between samples.
    scale : float
        :func:`plan_scale` of the manipulator: :math:`\psi` steps by at most ``max_step / scale``.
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

    def __len__(self):
        return len(self.rho_sq)

    @property
    def rho(self):
        r"""Leg lengths :math:`(\rho_1, \rho_2, \rho_3)`, array (N, 3)."""
        return np.sqrt(self.rho_sq)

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
    values = _deltoid_discriminant(m, a + nodes[:, None] * (b - a))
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
    """Distance t > 0 along the ray o + t u to the boundary of the triangle tri (o inside)."""
    best = np.inf
    for i in range(3):
        p, q = tri[i], tri[(i + 1) % 3]
        e = q - p
        mat = np.array([[u[0], -e[0]], [u[1], -e[1]]])
        det = np.linalg.det(mat)
        if abs(det) < 1e-15:
            continue
        t, s = np.linalg.solve(mat, p - o)
        if t > 0 and -1e-12 <= s <= 1 + 1e-12:
            best = min(best, t)
    return best


def _ring(m, factor):
    """The triangle of the cusps of C scaled by ``factor`` about the centre o of C."""
    o = deltoid_center(m)
    return o, o + factor * (cusp_points(m) - o)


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
    raise ValueError(f"the curve C of {m!r} is too close to degenerate in floating point for the planner "
                     "(no ring around it is clear of it): choose a less extreme geometry")


def _inside_options(m, x, y):
    """Candidate waypoints from x to y (both inside C or on it) staying inside C: the segment if
    it does, and the way through the centre of C (inside C because C is star-shaped about its
    centre; not checked, since near C a numerical check would see the touching point as a crossing)."""
    options = [[x, y]] if _all(m, [x, y], True) else []
    return options + [[x, deltoid_center(m), y]]


def _arc_gate(m, k):
    """Points just inside and just outside the middle of arc k, on the ray from the centre.

    Gates closer to the arc are tried if rounding makes the first one meet C other than once.
    """
    o = deltoid_center(m)
    p = arc_midpoints(m)[1][k - 1]
    for width in _GATES:
        inner, outer = o + (1 - width) * (p - o), o + (1 + width) * (p - o)
        once = len(_segment_crossings(m, inner, outer)) == 1
        if once and inside_deltoid(m, inner) and not inside_deltoid(m, outer):
            return inner, outer
    raise ValueError(f"the curve C of {m!r} is too close to degenerate in floating point for the planner "
                     f"(no gate through arc {k} crosses it once): choose a less extreme geometry")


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
    ``step`` is ``(max_step, scale)`` of :func:`_continue`.
    """
    route = [np.asarray(d_start, dtype=float)]
    psi, r = pose
    for options in _legs(m, d_start, l_start, d_goal, l_goal):
        runs = []
        for opt in options:
            pts = np.array(opt, dtype=float)
            try:
                _, ps, rs = _continue(m, pts, psi, r, *step)
            except _Stalled:
                continue
            runs.append((_clearance(m, ps, rs), pts, ps[-1], rs[-1]))
        if not runs:
            raise _Stalled
        best = runs[0] if runs[0][0] >= 0.5 * max(run[0] for run in runs) else max(runs, key=lambda t: t[0])
        _, pts, psi, r = best
        for p in pts[1:]:
            if np.linalg.norm(p - route[-1]) > 1e-12 * (1.0 + np.linalg.norm(p)):
                route.append(p)
    return np.array(route)


# --------------------------------------------------------------- continuation
def _phi_and_jacobian(m, psi, r):
    r""":math:`\Phi(\psi, r)` (equations (7)-(8)) and its jacobian matrix, as plain floats.

    Returns ``(d2, d3, j11, j12, j21, j22)``; the determinant
    :math:`j_{11}j_{22} - j_{12}j_{21} = 4bh\,(r_\Gamma(\psi) - r)` tells the side of :math:`\Gamma`.
    """
    c, s = math.cos(psi), math.sin(psi)
    a2, a3 = m.b * c, m.d * c + m.h * s
    da2, da3 = -m.b * s, -m.d * s + m.h * c
    return (a2 * a2 - 2 * a2 * r, a3 * a3 - 2 * a3 * r, 2 * da2 * (a2 - r), -2 * a2, 2 * da3 * (a3 - r), -2 * a3)


def _newton_step(m, psi, r, t2, t3):
    r"""One Newton step on Phi(psi, r) = (t2, t3): the correction, the residual and det of the jacobian.

    The residual is what exceeds the rounding of Phi's terms :math:`a_i^2` and :math:`2a_ir` and
    that of :math:`\psi` (they may be much larger than Phi itself, on thin triangles, where
    :math:`r` is large, or far from the origin).
    """
    d2, d3, j11, j12, j21, j22 = _phi_and_jacobian(m, psi, r)
    e2, e3 = t2 - d2, t3 - d3
    noise = j12 * j12 + j22 * j22 + 2.0 * (abs(j12) + abs(j22)) * abs(r) + (1.0 + abs(psi)) * (abs(j11) + abs(j21))
    res = max(abs(e2), abs(e3)) - 8e-16 * noise
    det = j11 * j22 - j12 * j21
    if det == 0:  # on Gamma: no correction (the caller sees det = 0 and shortens its step)
        return 0.0, 0.0, res, 0.0
    return (j22 * e2 - j12 * e3) / det, (j11 * e3 - j21 * e2) / det, res, det


class _LevelTooLow(Exception):
    """g^2 <= 0 on the way at the working level: the level must be raised."""


class _Stalled(Exception):
    """The continuation could not go on (the path meets a singularity, to rounding)."""


class _TooManySamples(Exception):
    """The continuation needs more than :data:`MAX_SAMPLES` samples."""


def _continue(m, waypoints, psi, r, max_step, scale, nu=None):
    r"""Continue :math:`(\psi, r)` along the polyline ``waypoints`` by Newton's method on :math:`\Phi`.

    Each step changes :math:`r` (and :math:`g` at level ``nu`` if given) by at most
    ``max_step`` and :math:`\psi` by at most ``max_step / scale``. A step is halved if Newton's
    method does not converge, if its correction is not small against the step (a jump to
    another solution), or if the pose changes side of :math:`\Gamma` (the sign of the jacobian
    determinant of :math:`\Phi`). Returns arrays delta (n, 2), psi (n,), r (n,). Raises
    :class:`_Stalled` if a step would have to be shorter than rounding, :class:`_TooManySamples`
    beyond :data:`MAX_SAMPLES`, :class:`_LevelTooLow` if :math:`g^2 \le 0` at level ``nu``.
    """
    # delta is a length squared: the tolerances are relative to the waypoints' and the geometry's
    # (b + |d| + |h|)^2 (not to 1, which at the scale 1e-3 was 1e-7 of delta)
    size = (m.b + abs(m.d) + abs(m.h)) ** 2 + float(np.max(np.abs(waypoints)))
    tol = 1e-13 * size
    side = math.copysign(1.0, _newton_step(m, psi, r, 0.0, 0.0)[3])
    out_d, out_psi, out_r = [np.array(waypoints[0], dtype=float)], [psi], [r]
    g_now = math.sqrt(max(g_squared_from_nu(nu, waypoints[0], r), 0.0)) if nu is not None else None
    for a, b in zip(waypoints[:-1], waypoints[1:], strict=True):
        (a2, a3), (b2, b3) = (float(v) for v in a), (float(v) for v in b)
        s, ds = 0.0, 0.01
        # the least step in s: rounding of the points of the segment (and of the pose)
        ds_min = 1e-15 * size / max(abs(b2 - a2), abs(b3 - a3), 1e-300)
        while s < 1.0:
            if len(out_psi) > MAX_SAMPLES:
                raise _TooManySamples
            ds = min(ds, 1.0 - s)
            last = 1.0 - (s + ds) < 1e-12
            t = 1.0 if last else s + ds
            t2, t3 = a2 + t * (b2 - a2), a3 + t * (b3 - a3)
            u, v, _, _ = _newton_step(m, psi, r, t2, t3)  # tangent predictor
            x, y = psi + u, r + v
            ok, det = False, 0.0
            for _ in range(8):
                if not (abs(x) < 1e100 and abs(y) < 1e100):  # Newton diverged
                    break
                cu, cv, res, det = _newton_step(m, x, y, t2, t3)
                if res < tol:
                    ok = True
                    break
                x, y = x + cu, y + cv
            move = max(abs(x - psi) * scale, abs(y - r))
            drift = max(abs(x - psi - u) * scale, abs(y - r - v))
            ok = ok and move <= max_step and drift <= 0.25 * move + 1e-12 * scale and det * side > 0
            if ok and nu is not None:
                g2 = _g_squared(nu, t2 + t3, y)  # scalar fast path of g_squared_from_nu
                if g2 <= 0:
                    raise _LevelTooLow
                ok = abs(math.sqrt(g2) - g_now) <= max_step
            if not ok:
                ds *= 0.5
                if ds < ds_min:
                    raise _Stalled
                continue
            psi, r, s = x, y, t
            if nu is not None:
                g_now = math.sqrt(_g_squared(nu, t2 + t3, r))
            out_d.append((t2, t3))
            out_psi.append(psi)
            out_r.append(r)
            ds *= 1.5
    return np.array(out_d, dtype=float).reshape(-1, 2), np.array(out_psi), np.array(out_r)


def _lift(psi, r, g_from, g_to, max_step):
    """Samples along (1, 1, 1): (psi, r) fixed, g from g_from to g_to (both > 0)."""
    n = max(0, int(np.ceil(abs(g_to - g_from) / max_step - 1e-9)))
    g = np.linspace(g_from, g_to, n + 1)  # a single sample if there is nothing to do
    return np.stack([np.full_like(g, psi), np.full_like(g, r), g], axis=-1)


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
    r"""The length scale of ``m`` for the planner: its step and margin are relative to it.

    The largest of :math:`b`, :math:`|d|`, :math:`|h|` and the half chord
    :math:`(c_+ - c_-)/2` of the characteristic curves (Section V), the width in :math:`r` of
    the regions of the labels (large for thin triangles, where :math:`r_\Gamma` of equation
    (11) grows like :math:`1/h`). It is 1 for the paper's example, and scales with the
    manipulator (``plan_scale`` of :math:`(kb, kd, kh)` is :math:`k` times that of
    :math:`(b, d, h)`).

    Parameters
    ----------
    m : Manipulator

    Returns
    -------
    float
    """
    m = _manipulator(m)
    return float(max(m.b, abs(m.d), abs(m.h), 0.5 * np.ptp(characteristic_r(m, 0.0))))


@takes_manipulator
def plan_path(m, start, goal, *, margin=None, nu=None, max_step=None):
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
        ``margin`` along the plane path, or the start's or goal's :math:`\nu` if
        higher. The paper's example uses :math:`\nu = 8`.
    max_step : float, optional
        Largest change of :math:`r` or :math:`g` between samples; :math:`\psi` changes by at
        most ``max_step / plan_scale(m)``. Positive and at most ``plan_scale(m)``. Default:
        ``0.01 * plan_scale(m)`` (0.01 for the paper's example).

    Returns
    -------
    PathPlan

    Raises
    ------
    ValueError
        If start or goal is singular, if they are in different aspects (then every path between
        them crosses :math:`\Sigma_1` or :math:`\Sigma_2`), if the given ``nu`` is too low for
        ``margin``, or if ``max_step`` is so small, or ``nu`` or ``margin`` so large, that the
        plan would need more than :data:`MAX_SAMPLES` samples (refused before the fine samples
        are computed, with the least ``max_step`` or largest value that would do).
    TypeError
        If an argument is not a Manipulator, a pose or a real number.
    """
    start, goal, margin, max_step, scale, asp = _check_plan_inputs(m, start, goal, margin, max_step)
    l_s, l_g = (int(assembly_mode_label(m, *p)) for p in (start, goal))
    ps, pg = _positive_g(start), _positive_g(goal)
    d_s, d_g = m.deltas(ps[0], ps[1]), m.deltas(pg[0], pg[1])
    nu_s, nu_g = (float(nu_delta_from_joint(m.leg_lengths_squared(*p))[0]) for p in (start, goal))
    try:
        route = _plane_route(m, ps[:2], d_s, l_s, d_g, l_g, (_ROUTE_STEP * scale, scale))
        level, delta, psi, r = _working_level(m, route, (ps, pg), (nu_s, nu_g), nu, margin, (max_step, scale))
    except _Stalled as exc:
        raise ValueError(
            f"no path from start = {tuple(start)} to goal = {tuple(goal)} could be continued: it comes within "
            f"rounding of a singularity for {m!r}. Move the start or the goal away from Sigma_1") from exc
    except _TooManySamples as exc:
        raise ValueError(f"max_step = {max_step:g} is too small: the plan would need more than MAX_SAMPLES = "
                         f"{MAX_SAMPLES} samples; use a larger max_step") from exc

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
    return PathPlan(
        manipulator=m,
        start=start,
        goal=goal,
        rho_sq=rho_sq,
        poses=poses,
        delta=m.deltas(poses[:, 0], poses[:, 1]),
        nu_samples=nu_delta_from_joint(rho_sq)[0],
        phase=phase.astype(int),
        labels=np.asarray(assembly_mode_label(m, poses[:, 0], poses[:, 1], poses[:, 2])),
        nu=level,
        waypoints=route,
        start_label=l_s,
        goal_label=l_g,
        aspect=int(asp),
        margin=margin,
        min_abs_det=float(det.min()),
        max_step=max_step,
        scale=scale,
    )


def _assemble(m, start, pg, level, delta, psi, r, max_step):
    """The poses of the plan (rise, travel at the level, fall) and their phases."""
    g = np.sqrt(np.maximum(g_squared_from_nu(level, delta, r), 0.0))
    travel = np.stack([psi, r, g], axis=-1)
    ps = _positive_g(start)
    rise = _lift(ps[0], ps[1], ps[2], g[0], max_step)
    fall = _lift(travel[-1, 0], travel[-1, 1], g[-1], pg[2], max_step)
    poses = np.concatenate([rise, travel[1:], fall[1:]])
    phase = np.concatenate([np.zeros(len(rise)), np.ones(len(travel) - 1), np.full(len(fall) - 1, 2)])
    if start[2] < 0:  # back to the start's representative
        poses = np.stack([poses[:, 0] - np.pi, -poses[:, 1], -poses[:, 2]], axis=-1)
    poses[0] = start
    return poses, phase


def _manipulator(m):
    if not isinstance(m, Manipulator):
        raise TypeError(f"m must be a Manipulator, got {type(m).__name__}")
    return m


def _check_plan_inputs(m, start, goal, margin, max_step):
    """The checked inputs of :func:`plan_path`, its scale and the common aspect of start and goal."""
    scale = plan_scale(m)
    start = _pose("start", start)
    goal = _pose("goal", goal)
    margin = 0.1 * scale if margin is None else positive_scalar("margin", margin)
    if margin > 1e6 * scale:
        raise ValueError(f"margin must be at most 1e6 * plan_scale(m) = {1e6 * scale:g} (a level nu beyond "
                         f"1e12 times the manipulator's size squared), got {margin:g}")
    max_step = _MAX_STEP * scale if max_step is None else positive_scalar("max_step", max_step)
    if max_step > scale:
        raise ValueError(f"max_step must be at most plan_scale(m) = {scale:g} (a step of one radian in psi), "
                         f"got {max_step:g}")
    asp_s, asp_g = _aspect(m, "start", start), _aspect(m, "goal", goal)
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
    the travel in the metric of :func:`_continue` and of the rise and the fall, over ``max_step``.
    """
    max_step, scale = step
    travel = float(np.sum(np.maximum(np.abs(np.diff(psi)) * scale, np.abs(np.diff(r)))))
    g = np.sqrt(np.maximum(g_squared_from_nu(level, delta, r), 0.0))
    lifts = abs(g[0] - poses[0][2]) + abs(g[-1] - poses[1][2])
    need = (travel + lifts + float(np.sum(np.abs(np.diff(g))))) / max_step
    if need <= MAX_SAMPLES:
        return
    if who[0] == "max_step":
        raise ValueError(f"max_step = {max_step:g} is too small: the plan would need about {need:.3g} samples, "
                         f"more than MAX_SAMPLES = {MAX_SAMPLES}; use max_step >= {1.01 * need * max_step / MAX_SAMPLES:.3g}")
    name, value = who
    raise ValueError(f"{name} = {value:g} is too large: the plan would rise "
                     f"by {lifts:.3g} in g, about {need:.3g} samples of max_step = {max_step:g}, more than "
                     f"MAX_SAMPLES = {MAX_SAMPLES}; lower {name} or raise max_step")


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
    delta, psi, r = _continue(m, route, ps[0], ps[1], _ROUTE_STEP * scale, scale)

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
                delta, psi, r = _continue(m, route, ps[0], ps[1], max_step, scale, nu=level)
                break
            except _LevelTooLow:
                level += max(slack, 1e-3 * (1.0 + abs(level))) * 2.0**k
        else:
            raise ValueError(f"no working level found for margin = {margin:g}: give nu")
        exact = max(need(delta, r)[0], nu_s, nu_g)
        if exact >= level:
            level = exact  # higher than pass 2's level: only shortens its g steps
        else:
            try:
                fine = _continue(m, route, ps[0], ps[1], max_step, scale, nu=exact)
                delta, psi, r = fine
                level = max(exact, need(delta, r)[0])
            except _LevelTooLow:
                pass  # keep the samples and the level of pass 2
    else:
        level = finite_scalar("nu", nu)
        if level < needed:
            raise too_low(level, needed)
        _check_samples(m, poses, delta, psi, r, level, step, ("nu", level))
        try:
            delta, psi, r = _continue(m, route, ps[0], ps[1], max_step, scale, nu=level)
        except _LevelTooLow as exc:
            raise too_low(level, needed + slack) from exc
        if level < need(delta, r)[0] - 1e-9 * (1.0 + level):
            raise too_low(level, need(delta, r)[0])
    return level, delta, psi, r


# ------------------------------------------------------------ paper's example
def example_goal():
    r"""The goal pose of the paper's example (Section V, Figure 10): :math:`\psi = \pi/4`, :math:`r = 1.1`, :math:`g = 0.4`.

    For :math:`b = h = 1`, :math:`d = 0` it has label 0, :math:`\rho_1 \approx 2.34`,
    :math:`\rho_2 = \rho_3 \approx 1.12`, :math:`\nu \approx 7.99`.
    """
    return example.goal_pose()


def example_start(m=None):
    r"""A start pose with label 3 for the paper's example, in the goal's aspect, with :math:`\nu \le 7.99`.

    The paper plans from "a position of the manipulator in the same aspect
    [as the goal], with :math:`\nu \le 7.99`" and label :math:`\ell = 3`, without
    giving it. The goal (:func:`example_goal`) has :math:`g > 0` and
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
    """
    m = example.manipulator_or_example(m)
    return start_with_label(m, aspect(m, *example.GOAL_POSE), example.START_LABEL, nu=example.START_NU)


def paper_example_plan(margin=0.1):
    r"""The paper's example plan (Section V, Figure 11): :math:`b = h = 1`, :math:`d = 0`, at :math:`\nu = 8`.

    From :func:`example_start` (label 3, :math:`\nu \le 7.99`) to
    :func:`example_goal` (label 0, :math:`\nu \approx 7.99`): rise to
    :math:`\nu = 8`, leave :math:`C` through arc 3, reach
    :math:`(\delta_2, \delta_3) \approx (-1.06, -1.06)`, come down to the goal.
    """
    m = example.paper_example()
    return plan_path(m, example_start(m), example_goal(), margin=margin, nu=example.WORKING_NU)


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
_STEP_RETRIES = 8  # continuations tried with a shorter step when g moves faster than psi, r
_STEP_FLOOR = 1e-3  # ... but not below this fraction of max_step (it bounds the number of samples)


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


def _golden_min(f, a, b, steps):
    """Golden-section search for a minimum of f on [a, b] (``steps`` steps); returns (x, f(x))."""
    ratio = 0.5 * (math.sqrt(5.0) - 1.0)
    x1, x2 = b - ratio * (b - a), a + ratio * (b - a)
    f1, f2 = f(x1), f(x2)
    for _ in range(steps):
        if f1 <= f2:
            b, x2, f2 = x2, x1, f1
            x1 = b - ratio * (b - a)
            f1 = f(x1)
        else:
            a, x1, f1 = x1, x2, f2
            x2 = a + ratio * (b - a)
            f2 = f(x2)
    return (x1, f1) if f1 <= f2 else (x2, f2)


def _nearest(dist, grid, mask=None):
    """Least of ``dist`` (a function of psi) over the samples ``grid`` where ``mask`` holds,
    refined by golden sections at an interior local minimum; inf if the mask is empty."""
    values = dist(grid)
    if mask is not None:
        values = np.where(mask, values, np.inf)
    j = int(np.argmin(values))
    if not np.isfinite(values[j]):
        return np.inf
    if 0 < j < len(grid) - 1 and np.isfinite(values[j - 1]) and np.isfinite(values[j + 1]):
        return min(float(values[j]), _golden_min(lambda t: float(dist(t)), grid[j - 1], grid[j + 1], 40)[1])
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
        return np.linalg.norm(m.deltas(psi, critical_r(m, psi)) - point, axis=-1)

    psi = psi_k + np.linspace(0.0, np.pi, _CURVE_SAMPLES + 1)
    d = dist(psi)
    in_slice = g_squared_from_rho1_sq(c, critical_r(m, psi)) >= 0

    def run_length(d, ok):
        bad = ~((np.diff(d) > 0) & ok[1:])
        return int(np.argmax(bad)) if bad.any() else len(d) - 1

    i_f = run_length(d, in_slice)
    i_b = _CURVE_SAMPLES - run_length(d[::-1], in_slice[::-1])
    rest = in_slice.copy()
    rest[: i_f + 1] = False
    rest[i_b:] = False
    psi2 = np.linspace(0.0, _TWO_PI, 4 * _CURVE_SAMPLES, endpoint=False)
    half = 0.5 * math.sqrt(c)
    forward = _run_to_slice_end(m, c, dist, psi[: i_f + 2], d[: i_f + 1], in_slice[: i_f + 2])
    j = max(i_b - 1, 0)
    backward = _run_to_slice_end(m, c, dist, psi[j:][::-1], d[i_b:][::-1], in_slice[j:][::-1])
    runs = (
        (*forward, int(arc_label(m, psi[1]))),
        (*backward, int(arc_label(m, psi[-2]))),
    )
    return _CuspSlice(
        c=c,
        cusp=cusp,
        point=point,
        runs=runs,
        to_s1=_nearest(dist, psi, rest),
        to_s2=_nearest(lambda t: np.linalg.norm(m.deltas(t, half) - point, axis=-1), psi2),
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
    lo, hi = float(psi[n - 1]), float(psi[n])  # in the slice at lo, not at hi
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        inside = g_squared_from_rho1_sq(c, float(critical_r(m, mid))) >= 0
        lo, hi = (mid, hi) if inside else (lo, mid)
    end = float(dist(np.array([lo]))[0])
    if end <= d[-1]:
        return psi[:n], d
    return np.append(psi[:n], lo), np.append(d, end)


def _branch_points(m, geo, run, radii):
    """The points of the branch ``run`` of C at the distances ``radii`` (R,) from the cusp (bisection
    between the samples of the run, 1e-3 apart in psi: 32 halvings leave 2e-13)."""
    psi, d, _ = run
    i = np.clip(np.searchsorted(d, radii), 1, len(d) - 1)
    lo, hi = psi[i - 1], psi[i]
    for _ in range(32):
        mid = 0.5 * (lo + hi)
        near = np.linalg.norm(m.deltas(mid, critical_r(m, mid)) - geo.point, axis=-1) < radii
        lo, hi = np.where(near, mid, lo), np.where(near, hi, mid)
    return m.deltas(hi, critical_r(m, hi))


def _loop_frames(m, geo, label, radii):
    """Where the circles of ``radii`` (R,) about the cusp cross its two branches, and their wedges.

    Returns, per radius: the angle of the middle of the wedge (the arc of the circle inside C),
    its angular width, the turn (+1 or -1) that goes first to the branch of arc ``label``, and
    whether a point of the circle inside C was found (False: the wedge is thinner than rounding).
    """
    angles = {}
    for run in geo.runs:
        q = _branch_points(m, geo, run, radii) - geo.point
        angles[run[2]] = np.arctan2(q[:, 1], q[:, 0])
    if label not in angles or len(angles) != 2:
        raise _LoopFailed(f"the branches of C at cusp {geo.cusp} are not resolved in floating point")
    a, b = (angles[run[2]] for run in geo.runs)
    width = np.mod(b - a, _TWO_PI)
    mid = a + 0.5 * width

    def probe(theta):
        return inside_deltoid(m, geo.point + radii[:, None] * np.stack([np.cos(theta), np.sin(theta)], axis=-1))

    inside, opposite = probe(mid), probe(mid + np.pi)
    mid, width = np.where(inside, mid, mid + np.pi), np.where(inside, width, _TWO_PI - width)
    turn = np.where(np.mod(angles[label] - mid + np.pi, _TWO_PI) - np.pi > 0, 1.0, -1.0)
    return mid, width, turn, inside | opposite


def _loop_labels(m, cusp):
    """The labels of the solutions that can go round cusp ``cusp``: the arcs of C that meet there."""
    psi_k = float(cusp_angles(m)[cusp - 1])
    return tuple(sorted(int(arc_label(m, psi_k + s * np.pi / 6)) for s in (1, -1)))


def _aspect_solutions(m, c, points):
    """The solutions of the direct kinematics at ``points`` (..., 2) of the slice, (..., 6, 3), and
    the mask of those in the aspect det J > 0 (NaN padding excluded)."""
    sols = m.direct_kinematics(_slice_joint(c, points))
    real = np.isfinite(sols[..., 0])
    filled = np.where(real[..., None], sols, 1.0)  # jacobian_determinant refuses NaN
    return sols, real & (jacobian_determinant(m, filled[..., 0], filled[..., 1], filled[..., 2]) > 0)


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


def _tracked_loops(m, geo, label, radii, sides):
    r"""The pose followed along each circle of ``radii`` (R,), from the direct kinematics.

    At ``sides + 1`` points of each circle (from the middle of the wedge, turning as
    :func:`cusp_loop`'s loop) the direct kinematics (Section II) gives the solutions of the aspect
    :math:`\det J > 0`; the start is the one of ``label`` and each next pose the solution whose
    :math:`\psi` (modulo :math:`\pi`) is nearest the linear prediction from the last two (in
    one aspect, a root of (9) gives one pose). A radius is kept only if every such choice is
    clear (the nearest less than half as far as the next) and the end is another solution than
    the start. Returns poses (R, sides + 1, 3) and that mask.
    """
    mid, _, turn, ok = _loop_frames(m, geo, label, radii)
    theta = mid[:, None] + turn[:, None] * np.linspace(0.0, _TWO_PI, sides + 1)
    sols, mine = _aspect_solutions(m, geo.c, geo.point + radii[:, None, None] * np.stack(
        [np.cos(theta), np.sin(theta)], axis=-1))
    rows = np.arange(len(radii))
    first, picked = _start_picks(m, sols[:, 0], mine[:, 0], label)
    ok &= picked
    out = [np.where(ok[:, None], sols[rows, 0, first], 0.0)]
    for k in range(1, sides + 1):
        guess = 2.0 * out[-1][:, 0] - out[-2][:, 0] if k > 1 else out[-1][:, 0]  # linear prediction
        cand = _shifted(np.nan_to_num(sols[:, k]), guess[:, None])
        dist = np.where(mine[:, k], np.abs(cand[..., 0] - guess[:, None]), np.inf)
        two = np.sort(dist, axis=1)[:, :2]
        ok &= np.isfinite(two[:, 0]) & (two[:, 0] < 0.5 * two[:, 1])
        out.append(cand[rows, np.argmin(dist, axis=1)])
    poses = np.stack(out, axis=1)
    ok &= np.abs(_shifted(poses[:, -1], poses[:, 0, 0])[:, 0] - poses[:, 0, 0]) > 1e-9
    return poses, ok


def _loop_measures(m, geo, label, radii, scale):
    r"""Per radius (R,): the clearance :math:`\min \min(|g|, |r - r_\Gamma(\psi)|)` along the
    loop by :func:`_tracked_loops` (``-inf`` if not tracked) and its length in the metric of
    :func:`_continue` (an estimate of ``max_step`` times the number of samples). A radius not
    tracked on 64 points is tracked again on 128, then 256 (the pose may move fast in
    :math:`\psi` where it comes back into the wedge, on thin triangles)."""
    clear, travel = np.full(len(radii), -np.inf), np.full(len(radii), np.inf)
    todo = np.arange(len(radii))
    for sides in (_SEARCH_SIDES, 2 * _SEARCH_SIDES, 4 * _SEARCH_SIDES):
        poses, ok = _tracked_loops(m, geo, label, radii[todo], sides)
        done, poses = todo[ok], poses[ok]
        clear[done] = np.min(singularity_distances(m, poses), axis=(-2, -1))
        travel[done] = np.sum(np.max(np.abs(np.diff(poses, axis=-2)) * np.array([scale, 1.0, 1.0]), axis=-1), axis=-1)
        todo = todo[~ok]
        if not len(todo):
            break
    return clear, travel


def _best_radii(m, geo, label, scale):
    r"""The radii of the default loop (see :func:`cusp_loop`), best first, with their lengths by
    :func:`_loop_measures`: ``_RADIUS_BATCHES`` batches of ``_RADIUS_GRID`` radii, the first
    spread over :math:`(0, 0.95R]`, each next one between the neighbours of the best so far;
    the clearance of a radius is :math:`\min \min(|g|, |r - r_\Gamma(\psi)|)` along its loop."""
    top = _RADIUS_CAP * geo.limit
    radii = top * np.arange(1, _RADIUS_GRID + 1) / _RADIUS_GRID
    seen_r, seen_c, seen_t = [], [], []
    for _ in range(_RADIUS_BATCHES):
        clear, travel = _loop_measures(m, geo, label, radii, scale)
        seen_r.append(radii)
        seen_c.append(clear)
        seen_t.append(travel)
        i = int(np.argmax(clear))
        if not np.isfinite(clear[i]):
            break
        lo = radii[i - 1] if i else 0.5 * radii[0]
        hi = radii[i + 1] if i + 1 < len(radii) else radii[i]
        radii = np.linspace(lo, hi, _RADIUS_GRID + 2)[1:-1]
    radii, clear, travel = np.concatenate(seen_r), np.concatenate(seen_c), np.concatenate(seen_t)
    order = [j for j in np.argsort(-clear, kind="stable") if np.isfinite(clear[j])][:_RADIUS_TRIES]
    return [(float(radii[j]), float(travel[j])) for j in order]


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
    r"""Continue the pose along the loop: :math:`(\psi, r)` on :math:`\Phi` (:func:`_continue`),
    :math:`g = \pm\sqrt{c/4 - r^2}` (equation (4)) with the start's sign. The step in
    :math:`(\psi, r)` is shortened (at most ``_STEP_RETRIES`` times) until :math:`g` moves by at
    most ``max_step`` too, and not below ``_STEP_FLOOR * max_step``, nor so far that the samples
    would exceed :data:`MAX_SAMPLES`. Returns delta (n, 2) and poses (n, 3)."""
    sign = math.copysign(1.0, start[2])
    step = max_step
    for _ in range(_STEP_RETRIES):
        try:
            delta, psi, r = _continue(m, waypoints, float(start[0]), float(start[1]), step, scale)
        except _Stalled as exc:
            raise _LoopFailed("the continuation came within rounding of Sigma_1") from exc
        except _TooManySamples as exc:
            raise _LoopFailed(f"following it would take more than MAX_SAMPLES = {MAX_SAMPLES} samples") from exc
        g2 = g_squared_from_rho1_sq(c, r)
        if np.any(g2 <= 0):
            raise _LoopFailed("the continued pose reached g = 0 (Sigma_2)")
        poses = np.stack([psi, r, sign * np.sqrt(g2)], axis=-1)
        poses[0] = start
        jump = float(np.max(np.abs(np.diff(poses[:, 2]))))
        if jump <= max_step:
            return delta, poses
        # |dg| = |r dr / g| (equation (4) at fixed rho1^2): a step in r of max_step min|g| / max|r| will do.
        ratio = float(np.min(np.abs(poses[:, 2])) / np.max(np.abs(r)))
        new = min(0.9 * step * max_step / jump, 0.95 * max_step * min(1.0, ratio))
        if new < _STEP_FLOOR * max_step or len(poses) * step / new > MAX_SAMPLES:
            raise _LoopFailed(
                f"it comes within |g| = {np.min(np.abs(poses[:, 2])):.3g} of Sigma_2: keeping the steps of g "
                f"at most max_step = {max_step:g} would take steps in (psi, r) below {new:.3g}"
            )
        step = new
    raise _LoopFailed(f"g still moves by {jump:g} > max_step = {max_step:g} between samples")


def _loop_start(m, c, point, label):
    """The solution of the direct kinematics at ``point`` of the slice with ``label`` in aspect +1."""
    sols, mine = _aspect_solutions(m, c, np.asarray(point)[None, :])
    first, ok = _start_picks(m, sols, mine, label)
    if not ok[0]:
        raise _LoopFailed(
            f"the direct kinematics at the loop's start ({float(point[0]):.6g}, {float(point[1]):.6g}), in the "
            "cusp's wedge, does not give six "
            f"real solutions with one of label {label} in the aspect det J > 0: the wedge is not resolved there")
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
    runs = [int(k) for i, k in enumerate(labels) if i == 0 or k != labels[i - 1]]
    if len(runs) != 3 or runs[:2] != [label, 0] or (runs[2] == label) != (not encircle):
        raise _LoopFailed(f"the labels along it are {runs}, not [{label}, 0, "
                          f"{'another label' if encircle else label}]")
    steps = np.abs(np.diff(poses, axis=0)) * np.array([scale, 1.0, 1.0])
    if float(np.max(steps)) > max_step * (1 + 1e-9):
        raise _LoopFailed(f"a step of {float(np.max(steps)):g} > max_step = {max_step:g}")
    return goal, labels


def _wedge_note(m, geo, radius):
    r"""Why a wedge is not resolved: its width at ``radius`` (the distance between the points of its
    two branches there) against the distance from :math:`C` within which the direct kinematics
    does not decide the count, :data:`~symmetric3rpr.kinematics.EXACT_DISTANCE`
    :math:`\varepsilon\,(w_C + \max_i\rho_i^2)`. Inside, two solutions of the wedge are one double root."""
    ends = [_branch_points(m, geo, run, np.array([radius]))[0] for run in geo.runs]
    width = float(np.hypot(*(ends[0] - ends[1])))
    curve = m.deltoid(301)
    rho_max = geo.c + 4.0 * max(0.0, float(np.max(geo.point + radius)))
    resolution = EXACT_DISTANCE * np.finfo(float).eps * (float(np.max(np.ptp(curve, axis=0))) + rho_max)
    return (f"the circle must stay within {geo.limit:.3g} of the cusp (the distance to S2 and to the rest of S1), "
            f"where its wedge is {width:.3g} wide ({width / radius:.2g} rad of the circle), "
            f"{'below' if width < 2 * resolution else 'above'} twice the distance {resolution:.3g} from C within "
            "which the direct kinematics does not separate the two solutions that merge on C")


def _make_loop(m, geo, label, radius, step, encircle):
    """The checked loop of ``radius`` from the solution ``label`` in the middle of the wedge."""
    max_step, scale = step
    mid, width, turn, ok = _loop_frames(m, geo, label, np.array([radius]))
    if not ok[0]:
        raise _LoopFailed(f"no point of the circle of radius {radius:g} is found inside C: {_wedge_note(m, geo, radius)}")
    waypoints = _loop_waypoints(geo.point, radius, mid[0], width[0], turn[0], encircle)
    try:
        start = _loop_start(m, geo.c, waypoints[0], label)
    except _LoopFailed as exc:
        raise _LoopFailed(f"{exc} ({_wedge_note(m, geo, radius)})") from exc
    delta, poses = _follow(m, geo.c, waypoints, start, max_step, scale)
    delta[-1] = waypoints[-1]
    rho_sq = _slice_joint(geo.c, delta)
    goal, labels = _loop_checks(m, geo, label, poses, rho_sq, encircle, step)
    det = jacobian_determinant(m, poses[:, 0], poses[:, 1], poses[:, 2])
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
        min_abs_det=float(np.min(np.abs(det))),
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
            "beyond, the joint points (c, c + 4 delta2, c + 4 delta3) of the slice do not resolve the loop")
    max_step = _MAX_STEP * scale if max_step is None else positive_scalar("max_step", max_step)
    if max_step > scale:
        raise ValueError(f"max_step must be at most plan_scale(m) = {scale:g} (a step of one radian in psi), "
                         f"got {max_step:g}")
    return c, max_step, scale


def _check_loop_samples(travel, max_step):
    """ValueError naming max_step if a loop of length ``travel`` (:func:`_loop_measures`) needs more
    than MAX_SAMPLES samples."""
    need = travel / max_step
    if need > MAX_SAMPLES:
        raise ValueError(f"max_step = {max_step:g} is too small: the loop would need about {need:.3g} samples, "
                         f"more than MAX_SAMPLES = {MAX_SAMPLES}; use max_step >= {1.01 * need * max_step / MAX_SAMPLES:.3g}")


def _loop_radii(m, geo, label, radius, scale):
    """The radii to try, best first, each with its length by :func:`_loop_measures` (inf: unknown)."""
    if radius is not None:
        radius = positive_scalar("radius", radius)
        if radius >= geo.limit:
            bound = min((geo.to_s2, "S2"), (geo.to_s1, "another branch of S1"),
                        (min(geo.runs[0][1][-1], geo.runs[1][1][-1]), "a branch of S1 at the cusp a second time"))
            raise ValueError(
                f"radius = {radius:g} is too large: the circle about cusp {geo.cusp} would meet {bound[1]} "
                f"(S2 is at distance {geo.to_s2:.6g} from the cusp, the rest of S1 at {geo.to_s1:.6g}); "
                f"radius < {geo.limit:.6g} is needed")
        return [(radius, float(_loop_measures(m, geo, label, np.array([radius]), scale)[1][0]))]
    tries = _best_radii(m, geo, label, scale)
    if not tries:
        # the search tracks the pose on at most 4 * _SEARCH_SIDES points of each circle
        raise _LoopFailed(
            f"the search of the radius, which follows the pose on {4 * _SEARCH_SIDES} points of each circle, "
            f"found no circle on which it is followed: {_wedge_note(m, geo, _RADIUS_CAP * geo.limit)}")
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
    (equation (4)) with the start's sign; steps as :func:`plan_path`'s. Then it is checked: at the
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
        found on 3072 (resp. 12288) samples of the curves, refined by golden sections. By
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
        ``0.01 * plan_scale(m)``, as :func:`plan_path`'s.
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
        for :func:`plan_path`. ``phase`` is 1 throughout, ``nu`` is :math:`\nu` at the start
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
        more than :data:`MAX_SAMPLES` samples (with the least that would do), or if no loop
        passes its checks: the bound is too small for the wedge to be resolved in floating point
        (a slice just above :math:`4 r_\mathrm{cusp}^2`, or a cusp of a very thin triangle), or
        the loop comes so close to :math:`\Sigma_2` that its steps would have to be shorter
        than ``max_step / 1000``. The message says which, and what to try.
    """
    c, max_step, scale = _check_loop_inputs(m, rho1_sq, max_step)
    cusp = choice("cusp", cusp, (1, 2, 3))
    if not isinstance(encircle, (bool, np.bool_)):
        raise TypeError(f"encircle must be a bool, got {type(encircle).__name__}")
    labels = _loop_labels(m, cusp)
    label = labels[0] if start_label is None else choice("start_label", start_label, (0, 1, 2, 3))
    if label not in labels:
        why = "label 0 is outside C, not in the wedge" if label == 0 else \
            f"the solution of label {label} meets Sigma_1 on both branches at the cusp"
        raise ValueError(f"start_label = {label} has no loop about cusp {cusp}: {why}; the labels that go "
                         f"round it are {labels[0]} and {labels[1]} (the arcs meeting there)")
    geo = _cusp_slice(m, c, cusp)
    reasons = []
    try:
        tries = _loop_radii(m, geo, label, radius, scale)
        for r, travel in tries:
            if np.isfinite(travel):
                _check_loop_samples(travel, max_step)
            try:
                return _make_loop(m, geo, label, r, (max_step, scale), encircle)
            except _LoopFailed as exc:
                reasons.append(f"with radius {r:.4g}, {exc}")
    except _LoopFailed as exc:
        reasons.append(str(exc))
    r_k = float(critical_r(m, cusp_angles(m)[cusp - 1]))
    raise ValueError(
        f"no loop about cusp {cusp} from label {label} in the slice rho1_sq = {c:g} passed its checks: "
        f"{'; '.join(reasons)}. Try a slice farther above rho1^2 = 4 r_cusp^2 = {4 * r_k * r_k:.6g}, where the "
        "cusp's half-line starts" + (", or another radius" if radius is not None else "")
        + (", or a larger max_step" if "Sigma_2" in " ".join(reasons) else ""))


def _joint_length(plan):
    r"""Length of a plan's path in the joint space, coordinates :math:`(\rho_1^2, \rho_2^2, \rho_3^2)`."""
    return float(np.sum(np.linalg.norm(np.diff(plan.rho_sq, axis=0), axis=-1)))


@takes_manipulator
def cusp_loop_table(m, rho1_sq, *, max_step=None):
    r"""Every loop about a cusp of the slice :math:`\rho_1^2 = c` next to :func:`plan_path` between the same poses.

    For each cusp in the slice (Section IV) and each label that goes round it, the default
    :func:`cusp_loop`, and the paper's plan (Section V, :func:`plan_path`) from the loop's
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
        As :func:`cusp_loop` and :func:`plan_path`.
    """
    c, step, _ = _check_loop_inputs(m, rho1_sq, max_step)
    rows = []
    for k in np.flatnonzero(g_squared_from_rho1_sq(c, cusp_radii(m)) > 0) + 1:  # as slice_cusps
        for label in _loop_labels(m, int(k)):
            loop = cusp_loop(m, c, int(k), start_label=label, max_step=step)
            plan = plan_path(m, loop.start, loop.goal, max_step=step)
            row = {"cusp": int(k), "start_label": loop.start_label, "end_label": loop.goal_label,
                   "radius": float(np.linalg.norm(loop.waypoints[0] - cusp_points(m)[k - 1]))}
            for name, p in (("loop", loop), ("plan", plan)):
                row[f"{name}_length"] = _joint_length(p)
                row[f"{name}_min_abs_det"] = p.min_abs_det
                row[f"{name}_min_abs_g"] = float(np.min(np.abs(p.poses[:, 2])))
            rows.append(row)
    return rows
