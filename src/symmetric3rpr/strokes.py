r"""Changing assembly mode within a stroke: the regular poses whose legs stay inside limits.

A robot's legs only extend between limits, :math:`\rho_{\min,i} \le \rho_i \le \rho_{\max,i}`.
Which assembly modes at a joint point can be joined by a path with :math:`\det J \ne 0` all along
and every leg inside its limits, and how long must the legs be for a change of assembly mode?

**The reduction to one variable.** Take the representative :math:`g > 0` of each pose (the
identification :math:`(\psi, r, g) = (\psi + \pi, -r, -g)` of Section II), so that the workspace is
:math:`\{(\psi, r, g): \psi \in \mathbb{R}/2\pi, g > 0\}`. By Section III,
:math:`\det J = 512\,bh\,g\,(r_\Gamma(\psi) - r)`, so an aspect is one side of :math:`\Gamma` in the
:math:`(\psi, r)` cylinder, times :math:`g > 0`. With :math:`a_1 = 0`, :math:`a_2 = b\cos\psi`,
:math:`a_3 = d\cos\psi + h\sin\psi` and :math:`e_i = a_i - r`, equations (4)-(6) read
:math:`\rho_i^2/4 = e_i^2 + g^2`. For fixed :math:`(\psi, r)` the admissible :math:`g` form an
interval, :math:`\max(0, \max_i(\ell_i - e_i^2)) < g^2 < \min_j(u_j - e_j^2)` with
:math:`\ell_i = \rho_{\min,i}^2/4`, :math:`u_j = \rho_{\max,j}^2/4`; it is not empty if and only if

* :math:`|a_j - r| < \sqrt{u_j}` for each leg :math:`j` (the leg can be short enough), and
* :math:`e_i^2 - e_j^2 = (a_i - a_j)(a_i + a_j - 2r) > \ell_i - u_j` for :math:`i \ne j`
  (:math:`e_i^2 - e_1^2 = \delta_i` of (7)-(8)),

all of which, with the side of :math:`\Gamma`, are intervals or half-lines in :math:`r` (the
products are linear in :math:`r`). So for each :math:`\psi` the admissible :math:`(r, g)` of an
aspect form a set that projects onto one interval :math:`r_{lo}(\psi) < r < r_{hi}(\psi)` of
:math:`r` with an interval of :math:`g` over each of its points: it is contractible or empty. The
admissible set of an aspect therefore deforms onto the set of :math:`\psi` where
:math:`w(\psi) = r_{hi}(\psi) - r_{lo}(\psi) > 0`, an open subset of the circle, and **its connected
components are the arcs of that set** (or the whole circle, an annulus). Two assembly modes of an
aspect can be joined inside the limits exactly when their angles :math:`\psi` lie on one arc.

**Resolution.** :math:`w` is evaluated at :data:`PSI_SAMPLES` equally spaced angles per turn and
at the angles of the poses asked about. A sample with :math:`w \le 0` cuts the circle there (this
is exact, to rounding). Between samples with :math:`w > 0`, every discrete local minimum of
:math:`w` is refined by zooming (33 points over its two neighbouring intervals, then over two spacings
about the best, six times: to :math:`10^{-10}` rad); a refined minimum :math:`\le 0` cuts the circle too. What can be
missed is a dip of :math:`w` below 0 in a region where :math:`w` has more than one local minimum
within one sample interval (:math:`2\pi/4096`); the second method of the tests (a flood fill of a
three-dimensional grid of the workspace) and the replay of every plan check the answer.

**A path inside the limits.** On an arc, the path keeps :math:`\psi` fixed while
:math:`\lambda = (r - r_{lo})/w` and :math:`\mu = (g^2 - g^2_{lo})/(g^2_{hi} - g^2_{lo})` go to
:math:`1/2`, moves :math:`\psi` along the arc on the middle line :math:`\lambda = \mu = 1/2`, then
sets :math:`\lambda, \mu` to the goal's: every point has its legs strictly inside the limits and
:math:`\det J` of the aspect's sign.

**The least stroke of a change of assembly mode** (:func:`mode_change_stroke`). With
:math:`\rho_{\min} = 0` and one upper limit :math:`\rho_{\max} = R` for all legs
(:math:`\ell_i = 0`, :math:`u_j = R^2/4`), the conditions above reduce to
:math:`\max_j |a_j(\psi) - r| < R/2` (the pair conditions follow from it:
:math:`e_j^2 - e_i^2 \le e_j^2 < u`), with :math:`r` on the aspect's side of
:math:`r_\Gamma(\psi)` (equation (11)). So an angle :math:`\psi` is admissible exactly when
:math:`R > \rho_\star(\psi) = 2\inf_r \max_j |a_j(\psi) - r|` over that side: a one-dimensional
minimax whose minimiser is the mid-range of the :math:`a_j`, or the boundary :math:`r_\Gamma`
when the mid-range is on the other side. In closed form (:func:`admissible_stroke`),
:math:`\rho_\star = \max(\max_j a_j - \min_j a_j,\ 2(\max_j a_j - r_\Gamma))` where the aspect is
:math:`r < r_\Gamma`, and :math:`\max(\max_j a_j - \min_j a_j,\ 2(r_\Gamma - \min_j a_j))` where it is
:math:`r > r_\Gamma`; it depends on the geometry and the aspect only, not on the joint point. Two
modes of an aspect at a joint point with longest leg :math:`L` (all its modes have the same legs)
are joined inside :math:`[0, R]` exactly when :math:`R \ge L` and :math:`\rho_\star < R` all along
one of the two arcs of the circle between their angles. A mode's own angle has
:math:`\rho_\star < L` (its :math:`g > 0`), so the arc's maximum that matters is at an interior local
maximum of :math:`\rho_\star`, and the least stroke of the pair is
:math:`\max(L, \min_{\text{arcs}} \max_{\text{peaks on the arc}} \rho_\star)`: joined for every
:math:`R` above it, for none below. The peaks (local maxima) of :math:`\rho_\star` are found on the
:data:`PSI_SAMPLES` angles and refined by the zooms above (to :math:`10^{-10}` rad), once per
aspect for any number of joint points. :math:`\rho_\star` is a maximum of smooth functions of
:math:`\psi`, so its peaks are smooth maxima and their values are exact to rounding. What can be
missed is a peak within one sample interval of a higher one (the zoom keeps the higher), which
matters only for a mode whose angle lies between the two.
"""

from __future__ import annotations

import math
from collections import OrderedDict

import numpy as np

from . import singularities
from ._validation import (
    choice,
    count,
    finite_array,
    finite_vector,
    flag,
    last_axis,
    positive_scalar,
    takes_manipulator,
)
from .cells import slice_cells, solution_count
from .singularities import SINGULAR_TOL, critical_r, critical_r_unchecked, singularity_distances

__all__ = [
    "PSI_SAMPLES",
    "StrokeLimits",
    "stroke_limits",
    "leg_lower_limits",
    "admissible_r",
    "admissible_g_squared",
    "reachable_modes",
    "same_component",
    "stroke_path",
    "least_stroke",
    "NoStrokePath",
    "stroke_bands",
    "admissible_stroke",
    "mode_pair_strokes",
    "mode_change_stroke",
    "mode_change_chart",
]

PSI_SAMPLES = 4096
"""Angles :math:`\\psi` per turn at which :math:`w(\\psi)` is evaluated (see the module docstring)."""

_ZOOM_POINTS = 33  # points of each zoom on a local minimum of w
_ZOOM_LEVELS = 6  # zooms: the spacing shrinks 16 times per zoom, to 2 pi / 4096 / 16**6 ~ 1e-10
_TWO_PI = 2.0 * np.pi
_STROKE_RTOL = 5e-4  # least_stroke brackets the threshold to this relative width (the issue asks 1e-3)
_MAX_PATH_SAMPLES = 10**6  # the most samples of a stroke path
_REFINE_ROUNDS = 60  # rounds of refinement of the dense grid of a stroke path
_MAX_DENSE = 2 * 10**6  # the most points of that dense grid
_DOUBLINGS = 200  # bound on the doublings of rho_max looking for a feasible upper end


class NoStrokePath(ValueError):
    """No admissible path between ``start`` and ``goal``: they are on different arcs (see the module
    docstring), or in different aspects (:func:`least_stroke`). A ValueError, so that a caller's
    refusal of bad poses catches it too."""


_NOT_JOINED = (
    "start and goal are not joined inside the limits: their angles psi lie on different arcs "
    "of the admissible poses, or in different aspects"
)


class StrokeLimits:
    r"""Checked leg-length limits, as squares: ``lo_sq`` and ``hi_sq``, arrays of shape (3,).

    Made by :func:`stroke_limits`; ``rho_min`` and ``rho_max`` give the leg lengths.
    """

    __slots__ = ("lo_sq", "hi_sq")

    def __init__(self, lo_sq, hi_sq):
        self.lo_sq = np.asarray(lo_sq, dtype=float)
        self.hi_sq = np.asarray(hi_sq, dtype=float)

    @property
    def rho_min(self):
        return np.sqrt(self.lo_sq)

    @property
    def rho_max(self):
        return np.sqrt(self.hi_sq)

    def contains(self, rho_sq):
        """Whether each joint point (..., 3) has every leg inside the limits (bounds included, to the
        rounding of squaring a leg length: a relative 1e-14)."""
        rho_sq = np.asarray(rho_sq, dtype=float)
        return np.all((rho_sq >= self.lo_sq * (1 - 1e-14)) & (rho_sq <= self.hi_sq * (1 + 1e-14)), axis=-1)

    def __repr__(self):
        return f"StrokeLimits(rho_min={self.rho_min.tolist()}, rho_max={self.rho_max.tolist()})"


def stroke_limits(limits, rho_sq=None):
    r"""Check leg-length limits: ``(rho_min, rho_max)`` for all legs, or (3, 2) per-leg ``[min, max]``.

    Leg lengths, not squares: :math:`0 \le \rho_{\min} \le \rho_{\max}`, :math:`\rho_{\max} > 0`,
    finite. A :class:`StrokeLimits` is checked by the same rules and returned as it is. With ``rho_sq`` (joint points,
    (..., 3)), every point must have its legs inside the limits.

    Raises
    ------
    ValueError
        Naming ``limits``: wrong shape, NaN or infinite, negative, min > max, max = 0, or a joint
        point of ``rho_sq`` outside them.
    TypeError
        If ``limits`` is not made of real numbers.
    """
    if isinstance(limits, StrokeLimits):
        lim = _checked_limits(limits)
    else:
        arr = _limit_array(limits)
        lim = StrokeLimits(arr[:, 0] ** 2, arr[:, 1] ** 2)
    if rho_sq is not None:
        pts = last_axis("rho_sq", rho_sq, 3).reshape(-1, 3)
        bad = ~lim.contains(pts)
        if np.any(bad):
            legs = np.sqrt(pts[np.flatnonzero(bad)[0]])
            raise ValueError(
                f"limits {lim!r} do not contain the joint point: its legs are "
                f"{legs.tolist()} (rho, not squared)"
            )
    return lim


def _checked_limits(lim):
    """A :class:`StrokeLimits` (made by hand, perhaps) checked as :func:`_limit_array` checks leg lengths."""
    if lim.lo_sq.shape != (3,) or lim.hi_sq.shape != (3,):
        raise ValueError(
            f"limits (a StrokeLimits) must hold lo_sq and hi_sq of shape (3,), got shapes "
            f"{lim.lo_sq.shape} and {lim.hi_sq.shape}"
        )
    squares = np.column_stack([lim.lo_sq, lim.hi_sq])
    with np.errstate(invalid="ignore"):  # NaN stays NaN: _limit_array names it
        _limit_array(np.sign(squares) * np.sqrt(np.abs(squares)))
    return lim


def leg_lower_limits(rho_min):
    r"""The lower limits of the three legs: ``rho_min`` a number (all legs) or of shape (3,), each >= 0.

    Raises
    ------
    ValueError
        Naming ``rho_min``: NaN, infinite, negative or of another shape.
    TypeError
        If ``rho_min`` is not made of real numbers.
    """
    arr = finite_array("rho_min", rho_min)
    if arr.shape not in ((), (3,)):
        raise ValueError(f"rho_min must be a number or an array of shape (3,), got shape {arr.shape}")
    if np.any(arr < 0):
        raise ValueError(f"rho_min must be nonnegative, got {arr.tolist()}")
    return np.broadcast_to(arr, (3,)).astype(float)


def _pose(name, value):
    """A pose (psi, r, g) of shape (3,) as a float array, or a ValueError/TypeError naming it."""
    arr = finite_array(name, value)
    if arr.shape != (3,):
        raise ValueError(f"{name} must be a pose (psi, r, g) of shape (3,), got shape {arr.shape}")
    return arr


def _limit_array(limits):
    try:
        arr = finite_array("limits", limits, max_abs=1e50)
    except ValueError as exc:
        raise ValueError(
            f"limits must be finite leg lengths (rho_min, rho_max) or per leg (3, 2): {exc}"
        ) from exc
    if arr.shape == (2,):
        arr = np.tile(arr, (3, 1))
    if arr.shape != (3, 2):
        raise ValueError(
            f"limits must be (rho_min, rho_max) or an array of shape (3, 2) of per-leg "
            f"[min, max], got shape {arr.shape}"
        )
    if np.any(arr < 0):
        raise ValueError(f"limits must be nonnegative leg lengths, got {arr.tolist()}")
    if np.any(arr[:, 0] > arr[:, 1]):
        raise ValueError(f"limits must have min <= max for each leg, got {arr.tolist()}")
    if np.any(arr[:, 1] == 0):
        raise ValueError(f"limits must have a positive rho_max for each leg, got {arr.tolist()}")
    return arr


def _offsets(m, psi):
    """a_1 = 0, a_2, a_3 of the module docstring (Manipulator.axis_offsets), shape (3, ...)."""
    a2, a3 = m.axis_offsets(psi)
    return np.stack([np.zeros_like(a2), a2, a3])


def _side(m, asp):
    """+1 if the aspect ``asp`` (with g > 0) is r < r_Gamma, -1 if it is r > r_Gamma."""
    return int(asp) * int(np.sign(m.b * m.h))


@takes_manipulator
def admissible_r(m, psi, limits, aspect):
    r"""The interval :math:`r_{lo}(\psi) < r < r_{hi}(\psi)` of the admissible poses of an aspect.

    For the representative :math:`g > 0`: the :math:`r` for which some :math:`g > 0` puts every
    leg strictly inside ``limits``, on the side of :math:`\Gamma` (equation (11)) of aspect
    ``aspect`` (see the module docstring). Empty where ``r_lo >= r_hi``.

    Parameters
    ----------
    m : Manipulator
    psi : array_like
    limits : limits (see :func:`stroke_limits`)
    aspect : {+1, -1}

    Returns
    -------
    r_lo, r_hi : ndarray, shape of ``psi``
    """
    lim = stroke_limits(limits)
    aspect = choice("aspect", aspect, (1, -1))
    return _interval(m, finite_array("psi", psi), lim, _side(m, aspect))


_PAIRS = np.array([(i, j) for i in range(3) for j in range(3) if i != j])


def _interval(m, psi, lim, side):
    """admissible_r without the checks, for an array psi and a side of Gamma (+1: r < r_Gamma)."""
    lower, upper = _bounds(_geometry_at(m, psi), lim, side)
    return lower.reshape(psi.shape), upper.reshape(psi.shape)


def _geometry_at(m, psi):
    """What the interval of r takes from the geometry at the angles ``psi`` (a float array, flattened),
    unchecked: the offsets a_1 = 0, a_2, a_3 (3, n) (the floats of :func:`_offsets`), r_Gamma (n,)
    (of ``critical_r``), and per pair (i, j) of :data:`_PAIRS` a_i + a_j and a_i - a_j (6, n)."""
    flat = np.reshape(psi, -1)
    c, s = np.cos(flat), np.sin(flat)
    a = np.stack([np.zeros_like(c), m.b * c, m.d * c + m.h * s])
    ai, aj = a[_PAIRS[:, 0]], a[_PAIRS[:, 1]]
    return a, critical_r_unchecked(m, flat), ai + aj, ai - aj


def _bounds(geometry, lim, side):
    """The interval (r_lo, r_hi) (n,) of :func:`_interval` from :func:`_geometry_at`'s arrays."""
    flat, rg, total, k = geometry
    half = np.sqrt(lim.hi_sq / 4.0)[:, None]
    c = ((lim.lo_sq[_PAIRS[:, 0]] - lim.hi_sq[_PAIRS[:, 1]]) / 4.0)[:, None]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # a tiny k: no bound (+-inf)
        bound = 0.5 * (total - c / k)
    blocked = (k == 0) & (c >= 0)  # the pair's condition fails whatever r
    # the reductions of np.max and np.min, without their wrappers (called on small arrays by the zooms)
    lower = np.maximum.reduce(np.where(k < 0, bound, np.where(blocked, np.inf, -np.inf)), axis=0)
    upper = np.minimum.reduce(np.where(k > 0, bound, np.inf), axis=0)
    lower = np.maximum(lower, np.maximum.reduce(flat - half, axis=0))
    upper = np.minimum(upper, np.minimum.reduce(flat + half, axis=0))
    if side < 0:
        lower = np.maximum(lower, rg)
    else:
        upper = np.minimum(upper, rg)
    return lower, upper


_GRID_KEPT = OrderedDict()  # _geometry_at of the PSI_SAMPLES angles of the grid, by geometry (the last 8)


def _grid_width(m, lim, asp):
    """:func:`_width` at the :data:`PSI_SAMPLES` angles of the grid of :func:`_arcs_of`, with their
    geometry's arrays kept (they do not depend on the limits: least_stroke's bisection and a
    plan's same_component and stroke_path share them)."""
    key = (m.b, m.d, m.h)
    geometry = _GRID_KEPT.get(key)
    if geometry is None:
        geometry = _GRID_KEPT[key] = _geometry_at(m, np.arange(PSI_SAMPLES) * (_TWO_PI / PSI_SAMPLES))
        while len(_GRID_KEPT) > _ARCS_KEEP:
            _GRID_KEPT.popitem(last=False)
    _GRID_KEPT.move_to_end(key)
    lower, upper = _bounds(geometry, lim, _side(m, asp))
    return upper - lower


@takes_manipulator
def admissible_g_squared(m, psi, r, limits):
    r"""The interval :math:`g^2_{lo} < g^2 < g^2_{hi}` that puts every leg inside ``limits`` at :math:`(\psi, r)`.

    :math:`g^2_{lo} = \max(0, \max_i(\rho_{\min,i}^2/4 - e_i^2))`,
    :math:`g^2_{hi} = \min_j(\rho_{\max,j}^2/4 - e_j^2)` (equations (4)-(6)).
    """
    lim = stroke_limits(limits)
    psi, r = finite_array("psi", psi), finite_array("r", r)
    try:
        psi, r = np.broadcast_arrays(psi, r)
    except ValueError as exc:
        raise ValueError(
            f"psi and r must broadcast to one shape (NumPy's rules), got shapes {psi.shape} and {r.shape}"
        ) from exc
    e2 = (_offsets(m, psi) - r) ** 2
    lo = np.maximum(0.0, np.max(lim.lo_sq[:, None] / 4.0 - e2.reshape(3, -1), axis=0)).reshape(psi.shape)
    hi = np.min(lim.hi_sq[:, None] / 4.0 - e2.reshape(3, -1), axis=0).reshape(psi.shape)
    return lo, hi


def _width(m, psi, lim, asp):
    lo, hi = _interval(m, psi, lim, _side(m, asp))
    return hi - lo


def _refined_minima(m, psi, w, lim, asp):
    """The minima of w near each discrete local minimum i of w: (i, angle, value).

    Zoom: w on :data:`_ZOOM_POINTS` points over [psi[i-1], psi[i+1]], then over the two spacings
    about the best point, :data:`_ZOOM_LEVELS` times (all minima together).
    """
    n = len(psi)
    left, right = np.roll(w, 1), np.roll(w, -1)
    idx = np.flatnonzero((w > 0) & (w < left) & (w <= right))
    if not len(idx):
        return idx, np.zeros(0), np.zeros(0)
    lo = psi[idx - 1] - np.where(idx == 0, _TWO_PI, 0.0)
    hi = psi[(idx + 1) % n] + np.where(idx == n - 1, _TWO_PI, 0.0)
    frac = np.linspace(0.0, 1.0, _ZOOM_POINTS)
    best, low = psi[idx], w[idx]
    for _ in range(_ZOOM_LEVELS):
        x = lo[:, None] + frac * (hi - lo)[:, None]
        f = _width(m, x, lim, asp)
        k = np.argmin(f, axis=1)
        rows = np.arange(len(idx))
        better = f[rows, k] < low
        best, low = np.where(better, x[rows, k], best), np.minimum(low, f[rows, k])
        spacing = (hi - lo) / (_ZOOM_POINTS - 1)
        lo, hi = best - spacing, best + spacing
    return idx, np.mod(best, _TWO_PI), low


_ARCS_KEPT = OrderedDict()  # the last _ARCS_KEEP results of _arcs, by geometry, limits, aspect and angles
_ARCS_KEEP = 8


def _arcs(m, lim, asp, extra):
    """Arc label of each angle of ``extra`` (radians): equal labels lie on one admissible arc.

    Returns ``(labels, whole, pos)``: ``labels`` -1 where the angle itself is not admissible;
    ``whole`` if the admissible set is the whole circle (then there is one label); ``pos`` the
    position of each angle counted from a break of the circle (on one arc, the larger position is
    reached from the smaller by increasing psi). The last :data:`_ARCS_KEEP` answers are kept, by
    their exact inputs (:func:`same_component` and then :func:`stroke_path`, as the path explorer
    and ``plan_path(..., limits=...)`` ask, need the same arcs).
    """
    extra = np.mod(np.asarray(extra, dtype=float), _TWO_PI)
    key = (m.b, m.d, m.h, lim.lo_sq.tobytes(), lim.hi_sq.tobytes(), int(asp), extra.tobytes())
    kept = _ARCS_KEPT.get(key)
    if kept is None:
        kept = _ARCS_KEPT[key] = _arcs_of(m, lim, asp, extra)
        while len(_ARCS_KEPT) > _ARCS_KEEP:  # the oldest first
            _ARCS_KEPT.popitem(last=False)
    _ARCS_KEPT.move_to_end(key)
    labels, whole, pos = kept
    return labels.copy(), whole, pos.copy()


def _arcs_of(m, lim, asp, extra):
    """:func:`_arcs` computed, for the angles ``extra`` in [0, 2 pi)."""
    grid = np.arange(PSI_SAMPLES) * (_TWO_PI / PSI_SAMPLES)
    psi = np.concatenate([grid, extra])
    order = np.argsort(psi, kind="stable")
    psi = psi[order]
    where = np.empty(len(order), dtype=int)
    where[order] = np.arange(len(order))
    # w at each angle alone (elementwise): the grid's from its kept geometry, then in the order of psi
    w = np.concatenate([_grid_width(m, lim, asp), _width(m, extra, lim, asp)])[order]
    open_ = w > 0  # open_[i]: sample i admissible
    link = open_ & np.roll(open_, -1)  # link[i]: the interval (psi[i], psi[i+1]) stays admissible
    idx, at, low = _refined_minima(m, psi, w, lim, asp)
    for i, x, v in zip(idx, at, low, strict=True):
        if v <= 0:
            n = len(psi)
            right = (x - psi[i]) % _TWO_PI < (psi[(i + 1) % n] - psi[i]) % _TWO_PI
            link[i if right else (i - 1) % n] = False
    if np.all(link):
        labels = np.zeros(len(extra), dtype=int)
        labels[~open_[where[PSI_SAMPLES:]]] = -1
        return labels, True, where[PSI_SAMPLES:]
    # label runs of linked samples, starting after a break so that no run wraps
    start = (int(np.flatnonzero(~link)[0]) + 1) % len(psi)
    rolled = np.roll(link, -start)
    run = np.concatenate([[0], np.cumsum(~rolled[:-1])])
    labels_all = np.roll(run, start)
    labels = labels_all[where[PSI_SAMPLES:]]
    labels[~open_[where[PSI_SAMPLES:]]] = -1
    return labels, False, (where[PSI_SAMPLES:] - start) % len(psi)


def _canonical(poses):
    """The representatives g > 0 of poses (n, 3): (psi + pi, -r, -g) where g < 0."""
    poses = np.array(poses, dtype=float).reshape(-1, 3)
    neg = poses[:, 2] < 0
    poses[neg] = poses[neg] * [1.0, -1.0, -1.0] + [np.pi, 0.0, 0.0]
    return poses


@takes_manipulator
def same_component(m, pose_a, pose_b, limits):
    """Whether two regular poses, both inside ``limits``, can be joined inside them.

    A pose on a limit counts as inside (to the rounding of :meth:`StrokeLimits.contains`); poses of
    different aspects are never joined. See the module docstring for the method and its resolution.

    Raises
    ------
    ValueError
        Naming ``limits`` if they are malformed, ``limits`` and ``pose_a`` or ``pose_b`` if they
        do not contain its legs, ``pose_a`` or ``pose_b`` if it is singular or not a pose.
    """
    given = np.stack([_pose("pose_a", pose_a), _pose("pose_b", pose_b)])
    lim = _inside(m, stroke_limits(limits), given, ("pose_a", "pose_b"))
    p = _canonical(given)
    asp = _aspects(m, p, ("pose_a", "pose_b"))
    if asp[0] != asp[1]:
        return False
    labels, _, _ = _arcs(m, lim, asp[0], p[:, 0])
    return bool(labels[0] == labels[1] and labels[0] >= 0) or _same_psi(p)


def _aspects(m, p, names):
    """The aspect of each pose of ``p`` (g > 0), or a ValueError naming the singular one."""
    out = []
    for name, pose in zip(names, p, strict=True):
        try:
            out.append(singularities.aspect(m, *pose))
        except ValueError as exc:
            raise ValueError(
                f"{name} = {pose.tolist()} is singular (det J = 0: g = 0 on Sigma_2, or r = "
                "critical_r(psi) on Sigma_1): it belongs to no aspect"
            ) from exc
    return out


def _inside(m, lim, poses, names):
    """``lim``, if it contains the legs of each of ``poses`` as given; else a ValueError naming the pose."""
    for name, legs_sq in zip(names, _given_legs(m, poses), strict=True):
        if not lim.contains(legs_sq):
            legs = np.sqrt(legs_sq).tolist()
            raise ValueError(f"{name} must have its legs inside limits {lim!r}, got legs {legs}")
    return lim


def _given_legs(m, poses):
    """The squared legs (2, 3) of poses (2, 3) as the caller gave them, not of their representatives
    g > 0: the two round differently (a short leg against a long offset, by 1e-14 of it and more),
    and the caller's check of the limits (``plan_path``'s, the explorer's) is on the poses given."""
    return m.leg_lengths_squared(poses[:, 0], poses[:, 1], poses[:, 2])


def _same_psi(p):
    return bool(abs(np.mod(p[0, 0] - p[1, 0] + np.pi, _TWO_PI) - np.pi) == 0.0)


@takes_manipulator
def reachable_modes(m, rho_sq, limits):
    r"""The assembly modes at ``rho_sq`` grouped by which can be joined inside leg-length ``limits``.

    Two modes are in one group when a path joins them with no singularity (:math:`\det J \ne 0`
    all along, Section III) and every leg inside the limits at every point. Decided as the
    module docstring says: the admissible poses of an aspect deform onto the arcs of angles
    :math:`\psi` where the admissible interval of :math:`r` is not empty, so two modes of one
    aspect are joined when their :math:`\psi` lie on one arc; the arcs are found at
    :data:`PSI_SAMPLES` angles per turn, local minima of the interval's width refined by
    zooms. Singular modes (within ``SINGULAR_TOL * max(b, |d|, |h|)`` of :math:`\Sigma_1` or
    :math:`\Sigma_2`, see :func:`~symmetric3rpr.singularities.singularity_distances`) are alone.

    Parameters
    ----------
    m : Manipulator
    rho_sq : array_like, shape (3,)
        The joint point :math:`(\rho_1^2, \rho_2^2, \rho_3^2)`.
    limits : tuple of float, or array_like, shape (3, 2)
        Leg lengths (not squared): the same for all legs, or per leg ``[min, max]``.

    Returns
    -------
    tuple of tuple of int
        Groups of row indices into the non-NaN rows of ``m.direct_kinematics(rho_sq)`` (in their
        order), each sorted, the groups sorted by their first index; they partition those rows,
        and rows of different aspects are never in one group.

    Raises
    ------
    ValueError
        If ``limits`` is malformed or does not contain ``rho_sq``.

    Examples
    --------
    >>> from symmetric3rpr import Manipulator, reachable_modes
    >>> m = Manipulator(1, 0, 1)
    >>> reachable_modes(m, [4, 4, 4], (0, 2.2))
    ((0, 3), (1, 2), (4,), (5,))
    >>> reachable_modes(m, [4, 4, 4], (0, 2.5))
    ((0, 3, 4), (1, 2, 5))
    """
    rho_sq = last_axis("rho_sq", rho_sq, 3)
    if rho_sq.shape != (3,):
        raise ValueError(f"rho_sq must be one joint point, shape (3,), got shape {rho_sq.shape}")
    lim = stroke_limits(limits, rho_sq)
    sols = m.direct_kinematics(rho_sq)
    sols = _canonical(sols[~np.isnan(sols[:, 0])])
    keys = [(-2, i) for i in range(len(sols))]  # singular rows stay alone
    regular = np.all(singularity_distances(m, sols) > SINGULAR_TOL * m.size, axis=-1)
    for asp in (1, -1):
        mine = np.flatnonzero(regular)
        mine = mine[singularities.aspect(m, *sols[mine].T) == asp] if len(mine) else mine
        if not len(mine):
            continue
        labels, _, _ = _arcs(m, lim, asp, sols[mine, 0])
        for row, lab in zip(mine, labels, strict=True):
            keys[row] = (asp, int(lab)) if lab >= 0 else (-2, int(row))
    groups = {}
    for row, key in enumerate(keys):
        groups.setdefault(key, []).append(row)
    return tuple(sorted(tuple(g) for g in groups.values()))


def _turn(m, lim, asp, psi_s, psi_g):
    """The signed change of psi from psi_s to psi_g along their common arc; NoStrokePath if none."""
    labels, whole, pos = _arcs(m, lim, asp, [psi_s, psi_g])
    ccw = np.mod(psi_g - psi_s, _TWO_PI)
    if ccw == 0.0 or ccw == _TWO_PI or np.mod(psi_s, _TWO_PI) == np.mod(psi_g, _TWO_PI):
        return 0.0  # the same angle (a difference below an ulp of 2 pi rounds to a whole turn)
    if labels[0] < 0 or labels[0] != labels[1]:
        raise NoStrokePath(_NOT_JOINED)
    if whole:
        return float(ccw if ccw <= np.pi else ccw - _TWO_PI)
    return float(ccw if pos[1] > pos[0] else ccw - _TWO_PI)


def _fractions(m, lim, asp, pose):
    """(lambda, mu) of a pose g > 0: its place in the admissible intervals of r and g^2."""
    psi, r, g = pose
    lo, hi = admissible_r(m, psi, lim, asp)
    glo, ghi = admissible_g_squared(m, psi, r, lim)
    lam = (r - lo) / (hi - lo) if hi > lo else 0.5
    mu = (g * g - glo) / (ghi - glo) if ghi > glo else 0.5
    return float(np.clip(lam, 0.0, 1.0)), float(np.clip(mu, 0.0, 1.0))


def _path_poses(m, lim, asp, knots, t):
    """Poses (n, 3), g > 0, at parameters t in [0, 3] of the three legs of the module docstring.

    ``knots`` is ``(psi_s, turn, lam_s, mu_s, lam_g, mu_g)``.
    """
    psi_s, turn, lam_s, mu_s, lam_g, mu_g = knots
    a = np.clip(t, 0.0, 1.0)
    c = np.clip(t - 2.0, 0.0, 1.0)
    psi = psi_s + turn * np.clip(t - 1.0, 0.0, 1.0)
    lam = np.where(t <= 1.0, lam_s + a * (0.5 - lam_s), np.where(t < 2.0, 0.5, 0.5 + c * (lam_g - 0.5)))
    mu = np.where(t <= 1.0, mu_s + a * (0.5 - mu_s), np.where(t < 2.0, 0.5, 0.5 + c * (mu_g - 0.5)))
    lo, hi = admissible_r(m, psi, lim, asp)
    r = lo + lam * (hi - lo)
    glo, ghi = admissible_g_squared(m, psi, r, lim)
    return np.stack([psi, r, np.sqrt(glo + mu * (ghi - glo))], axis=-1)


def _clearance(m, poses):
    """min(g, |r - r_Gamma(psi)|): the distance of poses (g > 0) to Sigma_2 and Sigma_1."""
    return np.minimum(poses[:, 2], np.abs(poses[:, 1] - critical_r_unchecked(m, poses[:, 0])))


def _sample(m, lim, asp, knots, max_step, scale):
    """Parameters t of the samples: each step of the pose at most max_step (psi times scale) and a
    quarter of the pose's clearance to the singular surfaces.

    A dense grid of t (geometric near the ends, where the clearance may grow from near 0) is
    refined where a step is more than an eighth of the clearance or a hundredth of ``scale``
    (at most :data:`_REFINE_ROUNDS` rounds, :data:`_MAX_DENSE` points: beyond, or where t cannot
    be split in floating point, a ValueError, :func:`_too_dense`); the samples are then
    spaced evenly in the cost ``step / allowed``. ValueError naming max_step if that needs more
    than :data:`_MAX_PATH_SAMPLES` samples.
    """
    ends = np.geomspace(1e-15, 1.0, 256)
    t = np.unique(np.concatenate([np.linspace(0.0, 3.0, 1537), ends, 3.0 - ends]))
    for _ in range(_REFINE_ROUNDS):
        poses = _path_poses(m, lim, asp, knots, t)
        move = np.max(np.abs(np.diff(poses, axis=0)) * [scale, 1.0, 1.0], axis=1)
        clear = np.minimum(_clearance(m, poses[:-1]), _clearance(m, poses[1:]))
        bad = np.flatnonzero(move > 0.5 * np.minimum(0.25 * clear, 0.01 * scale))
        if not len(bad):
            break
        mid = 0.5 * (t[bad] + t[bad + 1])
        if len(t) + len(bad) > _MAX_DENSE or np.all((mid == t[bad]) | (mid == t[bad + 1])):
            raise _too_dense(poses, move, clear, scale)  # too many points, or t cannot be split further
        t = np.sort(np.concatenate([t, mid]))
    else:  # the rounds ran out: move and clear are of the grid before the last refinement
        raise _too_dense(poses, move, clear, scale)
    allowed = np.maximum(np.minimum(max_step, 0.25 * clear), 1e-300)
    cost = np.concatenate([[0.0], np.cumsum(move / allowed)])
    if not cost[-1] * 1.25 <= _MAX_PATH_SAMPLES:
        raise ValueError(
            f"max_step = {max_step:g} is too small: the path inside the limits would need about "
            f"{cost[-1] * 1.25:.3g} samples, more than {_MAX_PATH_SAMPLES}; use a larger max_step"
        )
    n = int(math.ceil(cost[-1] * 1.25)) + 1
    t_s = np.interp(np.linspace(0.0, cost[-1], n + 1), cost, t)
    t_s[0], t_s[-1] = 0.0, 3.0
    return t_s


def _too_dense(poses, move, clear, scale):
    """The ValueError of :func:`_sample` when its dense grid would pass :data:`_MAX_DENSE` points.

    Either the path is long (a stroke far larger than the poses' legs puts the middle line, where
    the path turns psi, far out: it needs a step of at most a two-hundredth of ``scale`` all
    along), or an end is so near a singularity that steps of a quarter of the clearance are many.
    """
    length = float(np.sum(move))
    if length > 0.25 * _MAX_DENSE * 0.005 * scale:
        return ValueError(
            f"limits are too wide for a path inside them: on its way to the middle of the admissible "
            f"poses and along it the first leg reaches {2.0 * float(np.max(np.hypot(poses[:, 1], poses[:, 2]))):.3g} "
            f"and the path is {length / scale:.3g} times the manipulator's length scale long, more than "
            f"the {_MAX_DENSE} points of its sampling cover; give a rho_max nearer the legs of start and goal"
        )
    return ValueError(
        "start or goal is too close to a singularity for a path inside the limits: next to it the "
        f"path comes within {float(np.min(clear)):.3g} of Sigma_1 or Sigma_2, "
        f"{float(np.min(clear)) / scale:.3g} times the length scale {scale:.3g} of the manipulator"
    )


@takes_manipulator
def stroke_path(m, start, goal, limits, max_step, scale):
    r"""Poses of a path inside ``limits`` from ``start`` to ``goal`` (module docstring), with the start's sign of g.

    Parameters
    ----------
    m : Manipulator
    start, goal : array_like, shape (3,)
        Regular poses of one aspect with their legs inside the limits.
    limits : limits (see :func:`stroke_limits`)
    max_step, scale : float
        The largest step of :math:`r` and :math:`g` between samples, and the length that multiplies a
        step of :math:`\psi`; a step is also at most a quarter of the pose's clearance to
        :math:`\Sigma_1 \cup \Sigma_2`. ``scale`` between 1e-8 and 1e12 times
        :math:`\max(b, |d|, |h|)` (the range of :func:`~symmetric3rpr.planning.plan_scale` over the
        accepted geometries: :math:`5 \cdot 10^{11}` times it at :math:`b = -d = 10^6`, :math:`h = 10^{-6}`).

    Returns
    -------
    poses : ndarray, shape (N, 3)
        The poses, :math:`\psi` continuous; the first is ``start``, the last is ``goal`` up to the
        identification :math:`(\psi, r, g) = (\psi + \pi, -r, -g)` and a whole turn of :math:`\psi`.
    phase : ndarray of int, shape (N,)
        0 on the way from the start to the middle line, 1 along it, 2 on the way to the goal.

    Raises
    ------
    NoStrokePath
        If no admissible path joins them (their angles are on different arcs).
    ValueError
        If the path would need more than a million samples (``max_step`` too small), or an end is
        too close to a singularity.
    """
    lim = stroke_limits(limits)
    given = np.stack([_pose("start", start), _pose("goal", goal)])
    p = _canonical(given)
    _inside(m, lim, given, ("start", "goal"))
    max_step, scale = positive_scalar("max_step", max_step), positive_scalar("scale", scale)
    if not 1e-8 * m.size <= scale <= 1e12 * m.size:
        raise ValueError(
            f"scale must be between 1e-8 and 1e12 times the manipulator's size "
            f"max(b, |d|, |h|) = {m.size:.6g}, got scale = {scale!r}"
        )
    asp = singularities.aspect(m, p[0, 0], p[0, 1], p[0, 2])
    if singularities.aspect(m, p[1, 0], p[1, 1], p[1, 2]) != asp:
        raise NoStrokePath(_NOT_JOINED)
    turn = _turn(m, lim, asp, p[0, 0], p[1, 0])
    knots = (float(p[0, 0]), turn, *_fractions(m, lim, asp, p[0]), *_fractions(m, lim, asp, p[1]))
    t = _sample(m, lim, asp, knots, max_step, scale)
    poses = _path_poses(m, lim, asp, knots, t)
    poses[0], poses[-1] = p[0], (poses[-1, 0], p[1, 1], p[1, 2])
    if np.asarray(start, dtype=float)[2] < 0:
        poses = poses * [1.0, -1.0, -1.0] - [np.pi, 0.0, 0.0]
        poses[0] = start
    return poses, np.where(t < 1.0, 0, np.where(t <= 2.0, 1, 2))


def _feasible(m, p, lo_sq, rho_max, asp):
    lim = StrokeLimits(lo_sq, np.full(3, rho_max * rho_max))
    labels, _, _ = _arcs(m, lim, asp, p[:, 0])
    return bool(labels[0] >= 0 and labels[0] == labels[1]) or _same_psi(p)


@takes_manipulator
def least_stroke(m, start, goal, rho_min=0.0):
    r"""The least common upper limit :math:`\rho_{\max}` that lets ``start`` reach ``goal`` inside the stroke.

    Bisection on :math:`\rho_{\max}` (the admissible set grows with it) between the legs of the two
    poses and the first doubling that joins them, until the bracket's relative width is at most
    5e-4; every test is :func:`same_component`'s.

    Parameters
    ----------
    m : Manipulator
    start, goal : array_like, shape (3,)
        Regular poses of one aspect.
    rho_min : float or array_like, shape (3,)
        The lower limit of the legs (the same or per leg); the poses' legs must be at least that.

    Returns
    -------
    (joined, apart) : tuple of float
        ``joined`` joins the poses, ``apart`` (smaller, within 5e-4 relative) does not, or equals
        ``joined`` when the poses' own legs already suffice.

    Raises
    ------
    NoStrokePath
        If start and goal are in different aspects: no stroke joins them.
    ValueError
        Naming ``start`` or ``goal`` if it is singular, ``rho_min`` if it is above one of their legs
        (a leg equal to it counts, to the rounding of :meth:`StrokeLimits.contains`).
    """
    given = np.stack([_pose("start", start), _pose("goal", goal)])
    p = _canonical(given)
    lo_sq = leg_lower_limits(rho_min) ** 2
    asp = _aspects(m, p, ("start", "goal"))
    legs_given = _given_legs(m, given)
    shortest = np.min(legs_given, axis=0)
    if not StrokeLimits(lo_sq, np.full(3, np.inf)).contains(shortest):
        raise ValueError(
            f"rho_min must be at most the legs of start and goal, "
            f"{np.sqrt(shortest).tolist()}, got {np.sqrt(lo_sq).tolist()}"
        )
    if asp[0] != asp[1]:
        raise NoStrokePath(
            f"start and goal are in different aspects ({asp[0]:+d} and {asp[1]:+d}: signs of det J): "
            "every path between them meets a singularity, whatever the stroke"
        )
    legs_sq = np.max(legs_given, axis=0)
    low = float(np.sqrt(np.max(legs_sq)))
    if _feasible(m, p, lo_sq, low, asp[0]):
        return low, low
    high = 2.0 * low
    for _ in range(_DOUBLINGS):
        if _feasible(m, p, lo_sq, high, asp[0]):
            break
        low, high = high, 2.0 * high
    else:
        raise NoStrokePath(_NOT_JOINED)
    for _ in range(_DOUBLINGS):  # the bracket halves: 12 rounds from a doubling to 5e-4
        if high - low <= _STROKE_RTOL * high:
            break
        mid = 0.5 * (low + high)
        low, high = (low, mid) if _feasible(m, p, lo_sq, mid, asp[0]) else (mid, high)
    return high, low


@takes_manipulator
def admissible_stroke(m, psi, aspect):
    r"""The least common upper limit :math:`\rho_\star(\psi)` of the legs at which the angle ``psi`` is admissible.

    With :math:`\rho_{\min} = 0`: the angle :math:`\psi` carries an admissible pose of aspect
    ``aspect`` (some :math:`r` on its side of :math:`\Gamma`, equation (11), and :math:`g > 0` with
    every leg of (4)-(6) below :math:`\rho_{\max}`) exactly when :math:`\rho_{\max} > \rho_\star(\psi)`
    (module docstring):

    .. math::
        \rho_\star(\psi) = 2 \inf_{r} \max_j |a_j(\psi) - r|
        = \max\big(\max_j a_j - \min_j a_j,\ 2 s\,(m_s - r_\Gamma(\psi))\big),

    the infimum over the aspect's side, :math:`s = +1` and :math:`m_s = \max_j a_j` where the side
    is :math:`r < r_\Gamma`, :math:`s = -1` and :math:`m_s = \min_j a_j` where it is
    :math:`r > r_\Gamma`.

    Parameters
    ----------
    m : Manipulator
    psi : array_like
        Angles (the representatives :math:`g > 0` of the poses), any shape.
    aspect : {+1, -1}

    Returns
    -------
    ndarray
        :math:`\rho_\star(\psi)`, shaped as ``psi``; :math:`\rho_\star(\psi + \pi)` of one aspect is
        :math:`\rho_\star(\psi)` of the other.
    """
    aspect = choice("aspect", aspect, (1, -1))
    return _admissible_stroke(m, finite_array("psi", psi), _side(m, aspect))


def _admissible_stroke(m, psi, side):
    a = _offsets(m, psi)
    top, bottom = np.max(a, axis=0), np.min(a, axis=0)
    wall = 2.0 * (top - critical_r(m, psi)) if side > 0 else 2.0 * (critical_r(m, psi) - bottom)
    return np.maximum(top - bottom, wall)


def _stroke_peaks(m, side):
    r"""The peaks (local maxima) of :math:`\rho_\star` over one turn: angles in [0, 2 pi) and values.

    The discrete local maxima on :data:`PSI_SAMPLES` angles, each refined as the minima of the
    width are (:func:`_refined_minima`): :data:`_ZOOM_POINTS` points over its two neighbouring
    intervals, then over two spacings about the best, :data:`_ZOOM_LEVELS` times.
    """
    step = _TWO_PI / PSI_SAMPLES
    grid = np.arange(PSI_SAMPLES) * step
    f = _admissible_stroke(m, grid, side)
    idx = np.flatnonzero((f >= np.roll(f, 1)) & (f > np.roll(f, -1)))
    best, high = grid[idx], f[idx]
    lo, hi = best - step, best + step
    frac = np.linspace(0.0, 1.0, _ZOOM_POINTS)
    rows = np.arange(len(idx))
    for _ in range(_ZOOM_LEVELS if len(idx) else 0):
        x = lo[:, None] + frac * (hi - lo)[:, None]
        v = _admissible_stroke(m, x, side)
        k = np.argmax(v, axis=1)
        better = v[rows, k] > high
        best, high = np.where(better, x[rows, k], best), np.maximum(high, v[rows, k])
        spacing = (hi - lo) / (_ZOOM_POINTS - 1)
        lo, hi = best - spacing, best + spacing
    return np.mod(best, _TWO_PI), high


def _regular_modes(m, rho_sq):
    """The solutions (n, 6, 3), representatives g > 0, and the aspect of each row (0: NaN or singular)."""
    sols = m.direct_kinematics(rho_sq).reshape(-1, 6, 3)
    neg = sols[..., 2] < 0
    sols = np.where(neg[..., None], sols * [1.0, -1.0, -1.0] + [np.pi, 0.0, 0.0], sols)
    gap = critical_r(m, np.nan_to_num(sols[..., 0])) - sols[..., 1]
    with np.errstate(invalid="ignore"):
        regular = (sols[..., 2] > SINGULAR_TOL * m.size) & (np.abs(gap) > SINGULAR_TOL * m.size)
    asp = np.where(regular, np.sign(m.b * m.h) * np.sign(np.nan_to_num(gap)), 0).astype(int)
    return sols, asp


_UPPER = np.array([(i, j) for i in range(6) for j in range(i + 1, 6)])  # the 15 pairs of rows


def _pair_strokes(m, rho_sq):
    """mode_pair_strokes without the checks: (n, 15) over the pairs _UPPER, for points (n, 3)."""
    sols, asp = _regular_modes(m, rho_sq)
    peaks = [_stroke_peaks(m, _side(m, a)) for a in (1, -1)]
    width = max(1, max(len(x) for x, _ in peaks))
    at = np.zeros((2, width))  # padding: value -inf, never the maximum
    value = np.full((2, width), -np.inf)
    for k, (x, v) in enumerate(peaks):
        at[k, : len(x)], value[k, : len(x)] = x, v
    legs = np.sqrt(np.max(rho_sq, axis=-1))[:, None]
    i, j = _UPPER[:, 0], _UPPER[:, 1]
    same = (asp[:, i] != 0) & (asp[:, i] == asp[:, j])
    table = np.where(asp[:, i] > 0, 0, 1)[..., None]  # (n, 15, 1): the aspect's row of the peaks
    start = np.nan_to_num(sols[:, i, 0])[..., None]
    turn = np.mod(np.nan_to_num(sols[:, j, 0])[..., None] - start, _TWO_PI)
    ahead = np.mod(at[table[..., 0]] - start, _TWO_PI) < turn  # the peak on the counterclockwise arc
    vals = value[table[..., 0]]
    ccw = np.max(np.where(ahead, vals, -np.inf), axis=-1)
    cw = np.max(np.where(ahead, -np.inf, vals), axis=-1)
    return np.where(same, np.maximum(legs, np.minimum(ccw, cw)), np.nan)


_CHUNK = 8192  # joint points per block of mode_pair_strokes (its temporaries are (block, 15, peaks))


def _joint(rho_sq):
    rho_sq = last_axis("rho_sq", rho_sq, 3)
    if np.any(rho_sq < 0):
        raise ValueError(f"rho_sq must be nonnegative (squared leg lengths), got a minimum {rho_sq.min()!r}")
    return rho_sq


@takes_manipulator
def mode_pair_strokes(m, rho_sq):
    r"""The least stroke that joins each pair of assembly modes at joint points, with :math:`\rho_{\min} = 0`.

    For two regular modes of one aspect at a joint point whose longest leg is :math:`L`: the
    infimum of the common upper limits :math:`\rho_{\max}` for which a path joins them with no
    singularity and every leg in :math:`[0, \rho_{\max}]`,

    .. math::
        \max\Big(L,\ \min_{\text{two arcs } A} \max_{\psi \in A} \rho_\star(\psi)\Big),

    :math:`A` the two arcs of the circle of :math:`\psi` between their angles and :math:`\rho_\star`
    of :func:`admissible_stroke` (module docstring: the admissible set deforms onto the arcs where
    :math:`\rho_\star < \rho_{\max}`). They are joined for every :math:`\rho_{\max}` above it and
    for none below; at the value itself, only when it is :math:`L` with the arc's maximum below
    :math:`L` (the pose's own legs are then the binding limit). Resolution: the peaks of
    :math:`\rho_\star` on :data:`PSI_SAMPLES` angles, refined to :math:`10^{-10}` rad (module
    docstring), so the values are exact to rounding but for a peak hidden within one sample
    interval of a higher one. :func:`least_stroke` (bisection on :func:`same_component`) finds the
    same within its 5e-4 (tests/test_strokes_chart.py).

    Parameters
    ----------
    m : Manipulator
    rho_sq : array_like, shape (3,) or (..., 3)
        Joint points :math:`(\rho_1^2, \rho_2^2, \rho_3^2)`, nonnegative.

    Returns
    -------
    ndarray, shape (..., 6, 6)
        Symmetric, indexed by the rows of ``m.direct_kinematics(rho_sq)`` (NaN rows included); NaN
        on the diagonal, for rows of different aspects, NaN rows and singular modes (within
        ``SINGULAR_TOL * max(b, |d|, |h|)`` of :math:`\Sigma_1` or :math:`\Sigma_2`, which
        :func:`reachable_modes` leaves alone).

    Examples
    --------
    >>> import numpy as np
    >>> from symmetric3rpr import Manipulator
    >>> from symmetric3rpr.strokes import mode_pair_strokes
    >>> strokes = mode_pair_strokes(Manipulator(1, 0, 1), [4, 4, 4])
    >>> print(np.round(strokes[1, 2], 4), np.round(strokes[1, 5], 4), strokes[0, 1])
    2.0 2.286 nan
    """
    rho_sq = _joint(rho_sq)
    flat = rho_sq.reshape(-1, 3)
    upper = np.concatenate(
        [_pair_strokes(m, flat[k : k + _CHUNK]) for k in range(0, len(flat), _CHUNK)] or [np.zeros((0, 15))]
    )
    out = np.full((len(flat), 6, 6), np.nan)
    out[:, _UPPER[:, 0], _UPPER[:, 1]] = upper
    out[:, _UPPER[:, 1], _UPPER[:, 0]] = upper
    return out.reshape(rho_sq.shape[:-1] + (6, 6))


@takes_manipulator
def mode_change_stroke(m, rho_sq, *, every=False):
    r"""The least stroke that allows a change of assembly mode at joint points, with :math:`\rho_{\min} = 0`.

    The least of :func:`mode_pair_strokes` over the pairs of modes of one aspect: the infimum of
    the common upper limits :math:`\rho_{\max}` of the legs for which some two assembly modes at
    the joint point are joined by a path with no singularity (:math:`\det J \ne 0`, Section III)
    and every leg in :math:`[0, \rho_{\max}]`. With ``every``, the greatest over those pairs
    instead: the least stroke at which every mode can reach every other mode of its aspect (on
    one arc, joining is transitive: the pairs of three modes have two equal largest values).
    Never less than the point's longest leg :math:`L` (the modes' own legs); equal to it where the
    modes join as soon as the legs reach the point. Same resolution as :func:`mode_pair_strokes`;
    vectorised (the peaks of :math:`\rho_\star` are computed once per call, then each point costs
    its direct kinematics and a few comparisons; benchmarks/bench_strokes.py).

    Parameters
    ----------
    m : Manipulator
    rho_sq : array_like, shape (3,) or (..., 3)
        Joint points, nonnegative.
    every : bool
        The stroke that joins every pair of modes of an aspect, not only some pair.

    Returns
    -------
    float or ndarray, shape (...)
        NaN where no aspect has two regular modes.

    Examples
    --------
    The paper's example at :math:`\rho^2 = (4, 4, 4)`, all legs 2: two modes of each aspect are
    joined with legs at most 2 (:func:`reachable_modes` groups them at 2.2), the third joins them
    between 2.2 and 2.5:

    >>> from symmetric3rpr import Manipulator, mode_change_stroke
    >>> m = Manipulator(1, 0, 1)
    >>> print(mode_change_stroke(m, [4, 4, 4]), round(mode_change_stroke(m, [4, 4, 4], every=True), 5))
    2.0 2.28597
    """
    every = flag("every", every)
    pairs = mode_pair_strokes(m, rho_sq)
    flat = pairs.reshape(-1, 36)
    reduce = np.fmax.reduce if every else np.fmin.reduce
    out = reduce(flat, axis=-1) if flat.shape[0] else np.zeros(0)
    out = out.reshape(pairs.shape[:-2])
    return float(out) if out.ndim == 0 else out


@takes_manipulator
def mode_change_chart(m, rho1_sq, *, samples=161):
    r"""A design chart: :func:`mode_change_stroke` over the six-solution cells of the slice :math:`\rho_1^2 = c`.

    The cells of the slice (:func:`symmetric3rpr.cells.slice_cells`) with six solutions (three
    assembly modes in each aspect), sampled on a ``samples`` x ``samples`` grid of the
    :math:`(\rho_2^2, \rho_3^2)` plane over their bounding box; the grid points inside them (their
    polygons, holes excluded, and six solutions by :func:`~symmetric3rpr.cells.solution_count`:
    the polygons' chords may cut a sliver off the cell or add one) get the least stroke that allows a change of assembly mode, and
    the least stroke that joins every mode of an aspect to every other.

    Parameters
    ----------
    m : Manipulator
    rho1_sq : float
        The slice, as for :func:`~symmetric3rpr.cells.slice_cells`.
    samples : int
        Grid points per axis, 2 to 2001.

    Returns
    -------
    dict
        ``rho2_sq``, ``rho3_sq`` (samples,) the grid's axes; ``stroke`` (samples, samples),
        indexed ``[rho3 index, rho2 index]``, :func:`mode_change_stroke`, NaN outside the cells;
        ``every`` the same with ``every=True``; ``legs`` the longest leg :math:`L` of each grid point
        (NaN outside); ``stroke_ratio`` and ``every_ratio`` the strokes over :math:`L` (what a design
        adds to the point's legs); ``legs_suffice`` and ``every_legs_suffice`` where ``stroke``, ``every`` are
        :math:`L` itself (no leg beyond the point's own); ``inside`` the grid points in the cells;
        ``boundaries`` the cells' polygons (:attr:`~symmetric3rpr.cells.Cell.boundary`);
        ``rho1_sq``.

    Raises
    ------
    ValueError
        If the slice has no six-solution cell (naming ``rho1_sq``), or as ``slice_cells``.
    """
    samples = count("samples", samples, 2, 2001)
    six = [cell for cell in slice_cells(m, rho1_sq) if cell.count == 6]
    if not six:
        raise ValueError(f"rho1_sq = {rho1_sq!r} gives a slice with no six-solution cell")
    outer = np.concatenate([cell.boundary[0] for cell in six])
    lo, hi = outer.min(axis=0), outer.max(axis=0)
    x, y = np.linspace(lo[0], hi[0], samples), np.linspace(lo[1], hi[1], samples)
    xy = np.stack(np.meshgrid(x, y), axis=-1).reshape(-1, 2)
    inside = np.zeros((samples, samples), dtype=bool)
    for cell in six:
        inside |= _in_cell(x, y, cell.boundary)
    inside = inside.reshape(-1)
    inside[inside] = (
        solution_count(m, np.column_stack([np.full(int(inside.sum()), float(rho1_sq)), xy[inside]])) == 6
    )
    pts = np.column_stack([np.full(int(inside.sum()), float(rho1_sq)), xy[inside]])
    pairs = mode_pair_strokes(m, pts).reshape(-1, 36)
    out = {key: np.full(len(xy), np.nan) for key in ("stroke", "every", "legs")}
    if len(pts):
        out["stroke"][inside] = np.fmin.reduce(pairs, axis=-1)
        out["every"][inside] = np.fmax.reduce(pairs, axis=-1)
        out["legs"][inside] = np.sqrt(np.max(pts, axis=-1))
    shape = (samples, samples)
    out = {key: value.reshape(shape) for key, value in out.items()}
    return {
        "rho2_sq": x,
        "rho3_sq": y,
        **out,
        "stroke_ratio": out["stroke"] / out["legs"],
        "every_ratio": out["every"] / out["legs"],
        "legs_suffice": out["stroke"] == out["legs"],
        "every_legs_suffice": out["every"] == out["legs"],
        "inside": inside.reshape(shape),
        "boundaries": [cell.boundary for cell in six],
        "rho1_sq": float(rho1_sq),
    }


def _grid_in_polygon(x, y, poly):
    """Whether the points of the grid x (n,) by y (k,) are inside a closed polygon: (k, n), by the
    crossing number (the rule of ``point_in_polygon``), one sorted row of crossings per y."""
    a, b = poly, np.roll(poly, -1, axis=0)
    straddle = (a[:, 1][:, None] > y) != (b[:, 1][:, None] > y)  # (edges, k)
    with np.errstate(invalid="ignore", divide="ignore"):
        xc = a[:, 0][:, None] + (y - a[:, 1][:, None]) * ((b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1]))[:, None]
    xc = np.sort(np.where(straddle, xc, np.inf), axis=0)  # (edges, k), the crossings of each row first
    total = np.count_nonzero(straddle, axis=0)
    beyond = np.stack([total[row] - np.searchsorted(xc[:, row], x, side="right") for row in range(len(y))])
    return beyond % 2 == 1


def _in_cell(x, y, boundary):
    """Whether the grid points x (n,) by y (k,) are inside a cell's outer polygon and outside its holes."""
    inside = _grid_in_polygon(x, y, boundary[0])
    for hole in boundary[1:]:
        inside &= ~_grid_in_polygon(x, y, hole)
    return inside


@takes_manipulator
def stroke_bands(m, rho_sq, rho_maxes, aspect, *, rho_min=0.0, samples=721):
    r"""What a figure of the admissible sets of an aspect shows: bands of :math:`(\psi, r)` and the modes.

    For each common upper limit of ``rho_maxes`` (lower limit ``rho_min``), the admissible interval
    :math:`r_{lo}(\psi) < r < r_{hi}(\psi)` (:func:`admissible_r`) over one turn of :math:`\psi`;
    with :math:`\Gamma` (equation (11)) and the modes of aspect ``aspect`` at ``rho_sq``
    (representatives :math:`g > 0`, :math:`\psi \in [0, 2\pi)`) with their group of
    :func:`reachable_modes` at each limit.

    Returns
    -------
    dict
        ``psi`` (samples,), ``r_lo`` and ``r_hi`` (len(rho_maxes), samples) (NaN where empty),
        ``width`` :math:`w(\psi) = r_{hi} - r_{lo}` (the same shape; clipped to
        :math:`\pm\max(b, |d|, |h|)`: the arcs are where it is positive),
        ``critical_r`` (samples,), ``modes`` (k, 2) of :math:`(\psi, r)`, ``rows`` (k,) their rows
        in ``m.direct_kinematics(rho_sq)`` (non-NaN rows), ``groups`` (len(rho_maxes), k) the
        index of each mode's group, ``rho_maxes``.
    """
    rho_sq = _joint(rho_sq)
    if rho_sq.shape != (3,):
        raise ValueError(f"rho_sq must be one joint point, shape (3,), got shape {rho_sq.shape}")
    aspect = choice("aspect", aspect, (1, -1))
    rho_maxes = finite_vector("rho_maxes", rho_maxes)
    if np.any(rho_maxes <= 0) or np.any(rho_maxes > 1e8 * m.size):
        raise ValueError(
            f"rho_maxes must be positive leg lengths at most 1e8 times the manipulator's "
            f"size {m.size:.6g}, got {rho_maxes.tolist()}"
        )
    rho_min = leg_lower_limits(rho_min)
    samples = count("samples", samples, 2, 10**6)
    legs = np.sqrt(np.max(rho_sq.reshape(-1, 3), axis=0))
    if np.any(rho_maxes < legs.max()):
        raise ValueError(
            f"rho_maxes must be at least the longest leg at rho_sq, {legs.max():.6g}, "
            f"got {rho_maxes.tolist()}"
        )
    if np.any(rho_min > np.sqrt(np.min(rho_sq.reshape(-1, 3), axis=0))):
        raise ValueError(
            f"rho_min must be at most the legs at rho_sq, {np.sqrt(rho_sq).tolist()}, got {rho_min.tolist()}"
        )
    psi = np.linspace(0.0, _TWO_PI, samples)
    sols = m.direct_kinematics(rho_sq)
    sols = _canonical(sols[~np.isnan(sols[:, 0])])
    regular = np.all(singularity_distances(m, sols) > SINGULAR_TOL * m.size, axis=-1)
    rows = np.flatnonzero(regular)
    rows = rows[singularities.aspect(m, *sols[rows].T) == aspect] if len(rows) else rows
    lows, highs, widths, groups = [], [], [], []
    for top in rho_maxes:
        lim = stroke_limits(np.column_stack([rho_min, np.full(3, float(top))]), rho_sq)
        lo, hi = _interval(m, psi, lim, _side(m, aspect))
        lows.append(np.where(hi > lo, lo, np.nan))
        highs.append(np.where(hi > lo, hi, np.nan))
        widths.append(np.clip(hi - lo, -m.size, m.size))
        found = reachable_modes(m, rho_sq, lim)
        groups.append([next(k for k, g in enumerate(found) if row in g) for row in rows])
    return {
        "psi": psi,
        "r_lo": np.array(lows),
        "r_hi": np.array(highs),
        "width": np.array(widths),
        "critical_r": critical_r(m, psi),
        "modes": np.stack([np.mod(sols[rows, 0], _TWO_PI), sols[rows, 1]], axis=-1),
        "rows": rows,
        "groups": np.array(groups, dtype=int).reshape(len(lows), len(rows)),
        "rho_maxes": np.asarray(rho_maxes, dtype=float),
    }
