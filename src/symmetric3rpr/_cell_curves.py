r"""The curves that cut a slice or a section into cells, and every vertex where they meet.

The branches (:math:`S_1` as arcs of :math:`C`, or :math:`C` whole with the pieces that are
not :math:`S_1` marked; :math:`S_2` as one closed curve or as loops) of a slice
:math:`\rho_1^2 = c` in the :math:`(\rho_2^2, \rho_3^2)` plane and of a section
:math:`\nu = k` in the :math:`(\delta_2, \delta_3)` plane, and their vertices, computed
exactly: the cusps, the ends of the arcs of :math:`S_1` on :math:`S_2`, the touching points,
the self-crossings of :math:`S_2` and its crossings with :math:`C` (the module docstring of
:mod:`symmetric3rpr.cells` says how). :mod:`symmetric3rpr.cells` builds the cells from them
(:mod:`symmetric3rpr._arrangement`).
"""

from __future__ import annotations

from dataclasses import replace

import mpmath
import numpy as np

from ._arrangement import PARAM_TOL, Branch, distinct_values, wrap_into
from .coordinates import g_squared_from_rho1_sq, rho1_sq_from_nu
from .cusps import cusp_angles
from .singularities import critical_r
from .surfaces import s2_section_r

# ------------------------------------------------------------------ the curves


def _bisect_boundary(func, a, b, steps=60):
    """Zeros of ``func`` between a (``func <= 0``) and b (``func > 0``), vectorised.

    Regula falsi with the Illinois modification: the bracket is kept, and shrinks
    superlinearly, so that a dozen evaluations usually reach rounding; at most ``steps``.
    A step is kept at least the final tolerance away from both ends (as in Dekker's and
    Brent's methods): once an end is within rounding of the zero, the next step lands just
    across it and closes the bracket, instead of the other end creeping toward it.
    """
    a, b = np.array(a, dtype=float), np.array(b, dtype=float)
    fa, fb = func(a), func(b)
    side = np.zeros(a.shape, dtype=int)  # which end was kept last: -1 a, +1 b
    for _ in range(steps):
        with np.errstate(invalid="ignore", divide="ignore"):
            x = np.where(fb != fa, b - fb * (b - a) / (fb - fa), 0.5 * (a + b))
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        x = np.where(np.isfinite(x), x, 0.5 * (a + b))
        room = 1.5 * np.finfo(float).eps * (1.0 + np.abs(a))  # within the final tolerance below
        # past an end only by rounding (the ends' values have opposite signs): just inside it
        bracketed = (hi - lo > 4.0 * room) & ((fa <= 0) != (fb <= 0))
        x = np.where(bracketed, np.clip(x, lo + room, hi - room), 0.5 * (a + b))
        fx = func(x)
        low = fx <= 0
        fb = np.where(low & (side == 1), 0.5 * fb, fb)  # the same end kept twice: halve it
        fa = np.where(~low & (side == -1), 0.5 * fa, fa)
        a, fa = np.where(low, x, a), np.where(low, fx, fa)
        b, fb = np.where(low, b, x), np.where(low, fb, fx)
        side = np.where(low, 1, -1)
        if np.all(np.abs(b - a) <= 4.0 * np.finfo(float).eps * (1.0 + np.abs(a))):
            break
    return 0.5 * (a + b)


_EXTREMUM_GRID = 63  # points of each bracket evaluated in one round of _near_zero_extrema


def _refined_extrema(func, s, f, step, small=None):
    """Local extrema of a periodic sampled function, located by golden-section search.

    One evaluation a round (the interior point kept from the previous round), 45 rounds: the
    extremum to about 1e-9 of the sampling step, its value to rounding.
    """
    fp, fn = np.roll(f, 1), np.roll(f, -1)
    is_max = (f >= fp) & (f >= fn)
    idx = np.flatnonzero(is_max | ((f <= fp) & (f <= fn)))
    if small is not None:  # only the extrema near 0 (where a tangency or a close pair may be)
        idx = idx[np.abs(f[idx]) <= small]
    if idx.size == 0:
        return np.empty(0), np.empty(0, dtype=bool)
    sign = np.where(is_max[idx], -1.0, 1.0)  # minimise sign * func
    a, b = s[idx] - step, s[idx] + step
    ratio = (np.sqrt(5.0) - 1.0) / 2.0
    x1, x2 = b - ratio * (b - a), a + ratio * (b - a)
    f1, f2 = sign * func(x1), sign * func(x2)
    for _ in range(45):
        lower = f1 < f2  # the minimum is in [a, x2]
        a, b = np.where(lower, a, x1), np.where(lower, x2, b)
        new = np.where(lower, b - ratio * (b - a), a + ratio * (b - a))
        fnew = sign * func(new)
        x1, x2, f1, f2 = (
            np.where(lower, new, x2),
            np.where(lower, x1, new),
            np.where(lower, fnew, f2),
            np.where(lower, f1, fnew),
        )
    return 0.5 * (a + b), is_max[idx]


def _nonpositive_intervals(func, lo, period, n=720, strict=False, extra=(), magnitude=None):
    r"""Where the periodic function ``func`` is :math:`\le 0`, within :math:`10^{-12}` of its size.

    Its size: ``magnitude(s)``, the size of the terms whose difference ``func`` is at each
    parameter (:math:`r_\Gamma^2 + \rho_1^2/4` for the excess of :math:`\Gamma`), else its
    largest value over the period. The latter is no tolerance for a thin triangle, where
    :math:`r_\Gamma^2` reaches about :math:`1/h^2`: next to :math:`\beta_1` a gap of
    :math:`S_1` whose excess stays under it (bumps of :math:`3\times10^{-8}` for a largest
    :math:`10^{5}`) was not seen.

    Local extrema are located first, so a gap or a piece narrower than the sampling is
    not lost. A maximum within rounding of 0 is a *touching point*: the two sides are one
    interval that touches the boundary there; a piece narrower than ``PARAM_TOL`` is dropped.
    With ``strict``, so is a piece where ``func`` stays within rounding of 0 (a minimum of
    ``func`` within rounding above 0, where it does not change sign: e.g. :math:`C` touching
    the edge :math:`\rho_1^2 = 0` from outside the triangle in the example's section
    :math:`\nu = 4`, a piece of about :math:`10^{-6}` of the period).

    ``extra``: parameters sampled as well (where ``func`` has features narrower than the
    sampling: the extrema of :math:`r_\Gamma^2`, :func:`_gamma_extrema`).

    Returns
    -------
    intervals : list of (a, b)
        ``lo <= a < lo + period``, ``b > a``; ``[(lo, lo + period)]`` if ``func <= 0`` everywhere.
    touches : list of float
    full : bool
    """
    step = period / n
    s = lo + step * np.arange(n)
    f = func(s)
    ext, is_max = _refined_extrema(func, s, f, step)
    fe = func(ext)
    scale = max(float(np.max(np.abs(f))), 1e-300)

    def tol(x):
        return 1e-12 * (scale if magnitude is None else np.maximum(magnitude(x), 1e-300))

    at_ext = np.broadcast_to(tol(ext), np.shape(ext))
    touches = [float(x) for x, v, t, mx in zip(ext, fe, at_ext, is_max, strict=True) if mx and abs(v) <= t]
    s = np.sort(
        np.concatenate([s, wrap_into(lo, period, ext), wrap_into(lo, period, np.asarray(extra, float))])
    )
    values = func(s)
    neg = values <= tol(s)
    if neg.all():
        return [(lo, lo + period)], [float(wrap_into(lo, period, t)) for t in touches], True
    if not neg.any():
        return [], [], False
    nxt = np.roll(np.arange(len(s)), -1)
    s_next = np.where(nxt == 0, s[0] + period, s[nxt])

    # the ends where func crosses its tolerance (the arcs of S1 are then moved to the zeros
    # of the excess itself, _exact_ends)
    up = np.flatnonzero(neg & ~neg[nxt])  # interval ends
    down = np.flatnonzero(~neg & neg[nxt])  # interval starts
    ends = _bisect_boundary(lambda x: func(x) - tol(x), s[up], s_next[up])
    starts = _bisect_boundary(lambda x: func(x) - tol(x), s_next[down], s[down])
    starts, ends = np.sort(wrap_into(lo, period, starts)), np.sort(wrap_into(lo, period, ends))
    # pair each start with the first end after it
    ends = np.where(ends <= starts[0], ends + period, ends)
    ends = np.sort(ends)
    intervals = [(float(a), float(b)) for a, b in zip(starts, ends, strict=True) if b - a > PARAM_TOL]
    if strict:  # only the pieces where func is below 0 by more than rounding
        low = s[values < -tol(s)]
        intervals = [(a, b) for a, b in intervals if np.any(_in_interval(low, a, b, period)[1])]
    return intervals, touches, False


def _in_interval(x, a, b, period):
    """x shifted by a multiple of period into [a, a + period), and whether strictly inside (a, b)."""
    x = a + np.mod(x - a, period)
    return x, (x > a + PARAM_TOL) & (x < b - PARAM_TOL)


def _gamma_extrema(m):
    r"""The angles where :math:`r_\Gamma^2` of (11) has an extremum, with the midpoints between them.

    With :math:`r_\Gamma = (A\cos^2\psi\sin\psi + Bh\cos^3\psi + Ch\cos\psi)/h`,
    :math:`A = h^2 + bd - d^2`, :math:`B = 2d - b`, :math:`C = b - d`, and :math:`t = \tan\psi`:
    :math:`r_\Gamma = 0` at :math:`\cos\psi = 0` and at the real roots of
    :math:`Cht^2 + At + (B + C)h`; :math:`r_\Gamma' = 0` at those of
    :math:`-Cht^3 - 2At^2 - (3B + C)ht + A`. The excess :math:`r_\Gamma^2 - \rho_1^2/4` of a
    slice (:math:`\rho_1^2` constant) has its extrema exactly there, so with them among the
    samples :func:`_nonpositive_intervals` sees every change of sign. In a thin triangle these
    points lie within about :math:`|h/d|` of :math:`\psi = \pi/2`, narrower than the sampling:
    a gap of :math:`S_1` of :math:`10^{-3}` rad between two of them was once lost
    (:math:`b, d, h = 2.97, -1.10, 0.0066` next to :math:`\beta_1`). In a section
    :math:`\rho_1^2` varies with :math:`\psi` too: the points (and the midpoints) are samples
    where the features of :math:`r_\Gamma` are, not its exact extrema there.
    """
    b, d, h = m.b, m.d, m.h
    a, bb, cc = h * h + b * d - d * d, 2.0 * d - b, b - d
    roots = [np.roots([cc * h, a, (bb + cc) * h]), np.roots([-cc * h, -2.0 * a, -(3.0 * bb + cc) * h, a])]
    t = np.concatenate([r[np.abs(r.imag) <= 1e-12 * np.maximum(1.0, np.abs(r.real))].real for r in roots])
    psi = np.sort(np.mod(np.concatenate([np.arctan(t[np.isfinite(t)]), [np.pi / 2]]), np.pi))
    middles = 0.5 * (psi + np.roll(psi, -1) + np.where(np.arange(psi.size) == psi.size - 1, np.pi, 0.0))
    return np.concatenate([psi, middles])


def _s1_branches(m, func, excess, whole_c, shut=None, magnitude=None, reach=None):
    r"""The arcs of :math:`S_1` where ``excess`` (:math:`-g^2` of (4) on :math:`\Gamma`) is :math:`\le 0`.

    Parameter :math:`\psi` over the period :math:`\pi` of :math:`C` (equation (12)). Knots:
    the arc ends (on :math:`S_2`), the cusps strictly inside an arc (equation (14)), and the
    points where the arc touches :math:`S_2` without ending. With ``whole_c`` the rest of
    :math:`C` is kept too: one closed branch whose pieces are :math:`S_1` or ``"C"``.

    Returns
    -------
    branches : list of Branch
    meets : list of (int, float)
        Branch index and parameter of the points where :math:`S_1` meets :math:`S_2` (arc ends
        and touching points).
    touches : list of float
        The parameters of the touching points.
    closed : list of (float, ndarray (2,), float)
        Unless ``shut`` is None (a section), the cusps that touch :math:`S_2`
        (:func:`_touching_cusps`): angle, point and the radius around it of what shrinks to
        it. ``shut``: cusps whose gap between two arcs is closed (:func:`_gaps_at_cusps`).
    """
    cusps = cusp_angles(m)
    lo = float(cusps[0])
    intervals, touches, full = _nonpositive_intervals(
        excess, lo, np.pi, strict=True, extra=_gamma_extrema(m), magnitude=magnitude
    )
    if shut and not full:
        intervals, full, angles = _gaps_at_cusps(intervals, cusps, shut)
        touches = touches + angles
    # a touching point is located to about sqrt(rounding): at a cusp (c a bifurcation value
    # where the cusp is an extremum of r_Gamma) it is the cusp
    touches = [
        next((float(k) for k in cusps if abs(np.mod(t - k + np.pi / 2, np.pi) - np.pi / 2) < 1e-6), t)
        for t in touches
    ]
    if shut:  # a closed gap's cusp may also be a touching point found near it: one meet
        touches = list(distinct_values(touches))
    closed = _touching_cusps(cusps, touches, func, reach) if shut is not None else []
    if whole_c and not full:
        knots = list(cusps) + touches + [x for ab in intervals for x in ab]
        whole = Branch("S1", func, lo, lo + np.pi, True, distinct_values(wrap_into(lo, np.pi, knots)), excess)
        meets = [(0, float(x)) for x in wrap_into(lo, np.pi, touches + [x for ab in intervals for x in ab])]
        return [whole], meets, touches, closed
    branches, meets = [], []
    for a, b in intervals:
        c, inside = _in_interval(cusps, a, b, np.pi)
        t, t_inside = _in_interval(np.array(touches, dtype=float), a, b, np.pi)
        if full:  # the whole of C: every cusp is on it
            inside, t_inside = np.ones(3, dtype=bool), np.ones(len(t), dtype=bool)
        knots = list(c[inside]) + list(t[t_inside])
        here = list(t[t_inside]) + ([] if full else [a, b])
        meets += [(len(branches), float(x)) for x in here]
        if not full:
            knots += [a, b]
        branches.append(Branch("S1", func, a, b, closed=full, knots=distinct_values(knots)))
    return branches, meets, touches, closed


def _gaps_at_cusps(intervals, cusps, shut):
    r"""The gaps between two arcs of :math:`S_1` that hold a cusp of ``shut``, closed.

    Just below a bifurcation value where the cusp is an extremum of :math:`r_\Gamma` (the
    paper's example below :math:`\beta_3 = 2`, the cusp at :math:`\psi = \pi/4`) the arcs on
    both branches of the cusp end on :math:`S_2` near it, and the piece of :math:`C` between
    them (no real :math:`g`) runs round the cusp. Where both ends are within ``AT_CUSP`` of
    the size of :math:`C` from the cusp (:func:`_ends_at_cusps` moves both onto it; ``shut``,
    :func:`_both_ends_at_cusps`), the level is taken as the bifurcation value itself: the two
    arcs are one, through the cusp, which touches :math:`S_2` (a touching point, one vertex;
    what shrinks to it there is dropped, :func:`_touching_cusps`).

    Returns
    -------
    intervals : list of (a, b)
    full : bool
        No gap left: :math:`S_1` is the whole of :math:`C`.
    angles : list of float
        The angles of the cusps whose gap is closed (touching points now).
    """
    n = len(intervals)
    lo = float(cusps[0])
    gone, angles = [], []
    for k in range(n):  # the gap after interval k: from its end to the next start
        end, start = intervals[k][1], intervals[(k + 1) % n][0] + (np.pi if k == n - 1 else 0.0)
        mid, half = 0.5 * (end + start), 0.5 * (start - end)
        for cusp in shut:  # the ends were located to the tolerance: the cusp within 1e-6 of the gap
            if abs(np.mod(cusp - mid + np.pi / 2, np.pi) - np.pi / 2) <= half + 1e-6:
                gone.append(k)
                angles.append(float(wrap_into(lo, np.pi, cusp)))
                break
    if not gone:
        return intervals, False, []
    if len(gone) == n:  # no gap left: S1 is the whole of C
        return [(lo, lo + np.pi)], True, angles
    first = next(k for k in range(n) if k not in gone) + 1  # after a gap that stays
    out, run = [], None
    for i in range(n):  # an interval followed by a closed gap runs on to the end of the next
        k = (first + i) % n
        shift = np.pi if first + i >= n else 0.0
        a, b = intervals[k][0] + shift, intervals[k][1] + shift
        run = [a, b] if run is None else [run[0], b]
        if k not in gone:
            out.append(run)
            run = None
    out = [(a - np.pi, b - np.pi) if a >= lo + np.pi else (a, b) for a, b in out]
    return sorted((float(a), float(b)) for a, b in out), False, angles


def _both_ends_at_cusps(m, meets, touches):
    """The cusps at which two arc ends lie after :func:`_ends_at_cusps` (both ends of a gap).

    An end within rounding of the cusp is not moved by it but counts; the touching points (their
    parameter that of ``touches``, as given or wrapped into the period of :math:`C`) do not.
    """
    cusps = np.asarray(cusp_angles(m), dtype=float)
    touching = {float(t) for t in touches} | {float(t) for t in wrap_into(cusps[0], np.pi, touches)}
    ends = [y for _, y, x in meets if y != x or float(x) not in touching]
    out = []
    for k in cusps:
        at = [y for y in ends if abs(np.mod(y - k + np.pi / 2, np.pi) - np.pi / 2) <= PARAM_TOL]
        if len(at) >= 2:
            out.append(float(k))
    return out


def _touching_cusps(cusps, touches, func, reach=None):
    r"""The cusps among the touching points, with the radius around them of what shrinks to them.

    A cusp that touches :math:`S_2` in a slice is the level taken as its bifurcation value
    (:func:`_gaps_at_cusps`; or the gap between its arcs within rounding of 0, which
    :func:`_nonpositive_intervals` does not see). The crossings of :math:`S_2` with :math:`C`
    and a loop of :math:`S_2` that shrink to the cusp there lie within a few times the
    distance of the arc ends from it, at most ``AT_CUSP`` of the size of :math:`C` (in the
    example just below :math:`\beta_3`: the ends at about :math:`1.7\mu`, the loop and the
    crossings within :math:`2.8\mu` and :math:`4.2\mu`, :math:`\mu = 2 - c`): those within
    ``4 * AT_CUSP`` of the size are dropped by :func:`_slice_vertices`.

    Returns
    -------
    list of (angle, point (2,), radius)
    """
    at = [
        float(k)
        for k in cusps
        if any(abs(np.mod(t - k + np.pi / 2, np.pi) - np.pi / 2) <= PARAM_TOL for t in touches)
    ]
    if not at:
        return []
    size = _size_of_c(cusps, func, reach)
    points = func(np.array(at))
    return [(k, p, 4.0 * AT_CUSP * size) for k, p in zip(at, points, strict=True)]


def _size_of_c(cusps, func, reach=None):
    r"""The size of the curve ``func`` (:math:`C` shifted or scaled) over the period of :math:`C`, at most ``reach``."""
    psi = cusps[0] + np.pi * np.arange(181) / 180
    size = float(np.hypot(*np.ptp(func(psi), axis=0)))
    return size if reach is None else min(size, reach)


def _slice_reach(m, c):
    r"""A bound on the size of the drawing of :math:`S_1` and :math:`S_2` in the slice :math:`\rho_1^2 = c`.

    Both are images of real poses with :math:`4(r^2 + g^2) = c`: :math:`|r| \le \sqrt c/2`, so
    :math:`0 \le \rho_i^2 = 4((a_i - r)^2 + g^2) \le 4(a + \sqrt c/2)^2 + c` with
    :math:`a = \max(b, \sqrt{d^2 + h^2}) \ge |a_i|` (equations (4)-(6)): the diagonal of that
    square. The rest of :math:`C` can be far larger (about :math:`1/h^2` in a thin triangle,
    where a small slice is :math:`10^{-8}` of it): the distances at the cusps are relative to
    this where it is smaller than :math:`C`, also where the rest of :math:`C` is drawn (the
    labels' cuts). The cells that a move at a cusp changes lie among the slice's own curves,
    whatever the size of the drawing: relative to :math:`C` (:math:`10^4` in a thin triangle
    whose slice's curves are 20 across) two arc ends 3.5e-7 and 8.2e-6 from a cusp were both
    put at it, which closed the gap of :math:`S_1` between them (session 11's last refusals,
    tests/test_cells.py::test_tiny_slices_of_thin_triangles_with_the_labels_cuts).
    """
    side = 4.0 * (max(m.b, float(np.hypot(m.d, m.h))) + np.sqrt(c) / 2.0) ** 2 + c
    return float(np.sqrt(2.0) * side)


def section_reach(k):
    r"""The size of the drawing of :math:`S_1` and :math:`S_2` in the section :math:`\nu = k`: at most the triangle's.

    Both are images of real poses, in the triangle :math:`\rho_i^2 \ge 0` of corners
    :math:`(0, k/4)`, :math:`(k/4, 0)`, :math:`(-k/4, -k/4)`, whose longest side is
    :math:`\sqrt 5\,k/4`. :math:`C` does not depend on the level: in a thin triangle it is
    about :math:`1/h^2` across, and a section with poses can be :math:`10^{-8}` of it (as
    :func:`_slice_reach` for slices).
    """
    return float(np.sqrt(5.0) * k / 4.0)


def _slice_functions(m, c):
    r"""The curves of the slice :math:`\rho_1^2 = c`: :math:`S_1` and :math:`S_2` by :math:`\psi`, and the excess on :math:`\Gamma`."""
    half = np.sqrt(c) / 2.0

    def s1(psi):  # the cylinder S1 over C, equations (4)-(8) with r = r_Gamma(psi)
        return c + 4.0 * m.deltas(psi, critical_r(m, psi))

    def s2(psi):  # g = 0, rho1 = 2r (equations (15)-(17))
        return m.leg_lengths_squared(psi, half, 0.0)[..., 1:]

    def excess(psi):  # -g^2 of (4) on Gamma
        return -g_squared_from_rho1_sq(c, critical_r(m, psi))

    b, d, h = (mpmath.mpf(float(x)) for x in (m.b, m.d, m.h))

    def offsets(psi):  # a2, a3 of (5)-(6), and cos, sin, in mpmath
        co, si = mpmath.cos(psi), mpmath.sin(psi)
        return b * co, d * co + h * si, co, si

    def s1_precise(psi):  # s1 in mpmath (the caller's digits), r_Gamma of equation (11) written out
        a2, a3, co, si = offsets(mpmath.mpf(psi))
        r = co / h * ((h * h + b * d - d * d) * co * si + (2 * d - b) * h * co * co + (b - d) * h)
        return tuple(mpmath.mpf(float(c)) + 4 * (a * a - 2 * a * r) for a in (a2, a3))

    def s2_precise(psi):  # s2 in mpmath
        a2, a3, _, _ = offsets(mpmath.mpf(psi))
        r = mpmath.sqrt(mpmath.mpf(float(c))) / 2
        return tuple(4 * (a - r) ** 2 for a in (a2, a3))

    s1.precise, s2.precise = s1_precise, s2_precise
    return s1, s2, excess


def _excess_size(m, rho1_sq_at):
    r"""The size of the terms of the excess :math:`r_\Gamma^2 - \rho_1^2/4` on :math:`\Gamma`, by :math:`\psi`.

    :math:`r_\Gamma^2 + |\rho_1^2|/4`, with ``rho1_sq_at(psi)`` (or its size) the
    :math:`\rho_1^2` of the point: the tolerance of :func:`_nonpositive_intervals` is relative to it.
    """

    def size(psi):
        r = critical_r(m, psi)
        return r * r + np.abs(rho1_sq_at(psi)) / 4.0

    return size


def slice_curves(m, c, whole_c, at_cusp=None):
    r"""The branches of :math:`S_1` and :math:`S_2` in the slice :math:`\rho_1^2 = c`, and their vertices.

    ``at_cusp``: the distance (of the size of :math:`C`, or of the slice's curves where smaller,
    :func:`_slice_reach`) within which an arc end is put at its cusp
    (:func:`_ends_at_cusps`; ``AT_CUSP`` if None).

    Returns
    -------
    branches : list of Branch
    vertices : (links, crossings) of :func:`_slice_vertices`
    """
    s1, s2, excess = _slice_functions(m, c)
    size = _excess_size(m, lambda psi: c)
    reach = _slice_reach(m, c)  # the scale of S1 and S2, also with the whole of C drawn
    shut = []
    for _ in range(2):  # again with the gaps closed whose both ends went onto their cusp
        branches, meets, touches, closed = _s1_branches(m, s1, excess, whole_c, shut, size, reach)
        branches, meets = _exact_ends(branches, meets, excess, touches)
        branches, meets = _ends_at_cusps(m, branches, meets, touches, s1, at_cusp, reach)
        shut = _both_ends_at_cusps(m, meets, touches)
        if not shut:
            break
    branches.append(Branch("S2", s2, -np.pi / 2, 3 * np.pi / 2, closed=True))
    return branches, _slice_vertices(m, c, branches, meets, closed)


def _s2_spread(m, k):
    r"""The spread :math:`w` of :func:`surfaces.s2_section_r` in the eigenbasis of its quadratic form, and where it is :math:`\ge 0`.

    From equations (4)-(6) on :math:`\Sigma_2` (:math:`g = 0`, :math:`\rho_1^2 = 4r^2`),
    :math:`w = (3k - 8q)/36` with :math:`q = a_2^2 - a_2a_3 + a_3^2` the quadratic form of
    :func:`surfaces.lowest_nu` in :math:`(\cos\psi, \sin\psi)`, eigenvalues
    :math:`\lambda_1 \le \lambda_2`, :math:`\psi_1` the direction of :math:`\lambda_1`:

    .. math::
        w = \frac{k - k_0}{12} - \frac{2(\lambda_2 - \lambda_1)}{9}\sin^2(\psi - \psi_1),
        \qquad k_0 = \tfrac83\lambda_1 \ \text{(the lowest } \nu\text{)},

    its coefficients in 40 digits (:math:`k - k_0` keeps its relative precision however close
    :math:`k` is to :math:`k_0`, which a double :math:`k_0` rounds by :math:`10^{-16}k_0`), then
    rounded at the size of :math:`w`'s own two terms (not of :math:`\bar r^2`), so that its
    zeros :math:`\psi_1 \pm \arcsin\sqrt{3(k - k_0)/(8(\lambda_2 - \lambda_1))}` are those of
    the loop to rounding however close :math:`k` is to :math:`k_0`. Where :math:`w` stays within
    :math:`10^{-12}` of :math:`2(\lambda_2 - \lambda_1)/9` of 0 at its least (next to the level
    :math:`\tfrac83\lambda_2` where the loop closes), it is taken as :math:`\ge 0` everywhere, as
    before.

    Returns
    -------
    spread : callable
        :math:`\psi` (array) to :math:`w`.
    intervals : list of (a, b)
        Where :math:`w \ge 0` in :math:`[-\pi/2, \pi/2)` (one interval, or none below
        :math:`k_0`), ``a`` in that range, ``b > a``.
    full : bool
        :math:`w \ge 0` at every angle.
    """
    with mpmath.workdps(40):  # k - k0 to its relative precision however close k is to k0
        b, d, h = (mpmath.mpf(float(x)) for x in (m.b, m.d, m.h))
        p, q, s = b * b - b * d + d * d, d * h - b * h / 2, h * h  # q = p c^2 + 2q cs + s s^2
        half_gap = mpmath.sqrt(((p - s) / 2) ** 2 + q * q)  # (lambda_2 - lambda_1) / 2
        low = (p + s) / 2 - half_gap
        c0 = float((mpmath.mpf(float(k)) - 8 * low / 3) / 12)
        c1 = float(4 * half_gap / 9)
        psi1 = float(mpmath.atan2(q, (p - s) / 2) / 2 + mpmath.pi / 2)

    def spread(psi):
        return c0 - c1 * np.sin(np.asarray(psi, dtype=float) - psi1) ** 2

    if c0 >= c1 * (1.0 - 1e-12):
        return spread, [], True
    if c0 <= 0.0:
        return spread, [], False
    half = float(np.arcsin(np.sqrt(c0 / c1)))
    a = float(wrap_into(-np.pi / 2, np.pi, psi1 - half))
    return spread, [(a, a + 2.0 * half)] if 2.0 * half > PARAM_TOL else [], False


def section_s2(m, k):
    r"""The branches of :math:`S_2` in the section :math:`\nu = k` (:func:`surfaces.s2_section_r`).

    Where :math:`w \ge 0` for every :math:`\psi`, one closed curve :math:`\Phi(\psi, r_+)`,
    :math:`\psi` over a full turn. Otherwise :math:`w \ge 0` on an interval :math:`[a, b]` per
    period :math:`\pi` (:math:`w` is a constant minus a positive quadratic form in
    :math:`(\cos\psi, \sin\psi)`), and the curve is :math:`r_+` from :math:`a` to :math:`b` then
    :math:`r_-` back: parameter :math:`s \in [0, 2)`,
    :math:`\psi = a + (b - a)(1 - \cos\pi s)/2`, :math:`r = \bar r + \operatorname{sign}(\sin\pi s)\sqrt{w}`,
    which is smooth through the turning points.

    :math:`w` is taken in the eigenbasis of its quadratic form (:func:`_s2_spread`), and
    :math:`a`, :math:`b` are its zeros in closed form: the difference of terms of the size of
    :math:`\bar r^2` in :func:`surfaces.s2_section_r` is rounded at about :math:`10^{-16}` of
    them, and the zeros of :math:`w` were located to :math:`10^{-12}` of its largest size. Next to
    the lowest :math:`\nu` the loop was then too long (the ends where :math:`w` is
    :math:`-10^{-12}`), its extra length a spur of no width (:math:`w` clamped to 0): at
    :math:`10^{-8}` above the lowest :math:`\nu`, 14 % of the loop's angles in
    :math:`(1, -1, 0.0625)`, five times the loop in the thin :math:`(2.99, 2.65, 0.0055)`; and
    :math:`r` folded back over the last :math:`4\times10^{-9}` at the turning points of a loop
    :math:`2.8\times10^{-5}` across (tests/test_cells.py::test_sections_next_to_the_lowest_nu,
    tests/test_cell_curves.py::test_s2_spread_and_its_zeros and the fold as an example of its
    polylines' test).

    Returns
    -------
    branches : list of Branch
    poses : list of callables
        For each branch, its parameters (n,) to the angles and :math:`r` (two arrays (n,)) of
        the poses :math:`(\psi, r, 0)` over its points.
    locate : callable
        ``locate(psi, r)``: the branch index and parameter of the point of the pose
        :math:`(\psi, r, 0)` on :math:`\Sigma_2` (:func:`_s2_locator`).
    """

    along = _s2_along_the_edge(m, k)
    if along is not None:
        return along
    spread, intervals, full = _s2_spread(m, k)
    if full:

        def turn(s):
            s = np.asarray(s, dtype=float)
            return s, s2_section_r(m, k, s)[0] + np.sqrt(np.maximum(spread(s), 0.0))

        poses = [turn]
        ranges = [(-np.pi / 2, 3 * np.pi / 2)]
    else:

        def loop(s, a, b):
            s = np.asarray(s, dtype=float)
            psi = a + (b - a) * (1.0 - np.cos(np.pi * s)) / 2.0
            mid = s2_section_r(m, k, psi)[0]
            return psi, mid + np.sign(np.sin(np.pi * s)) * np.sqrt(np.maximum(spread(psi), 0.0))

        poses = [lambda s, a=a, b=b: loop(s, a, b) for a, b in intervals]
        ranges = [(0.0, 2.0)] * len(intervals)
    branches = [
        Branch("S2", lambda s, pose=pose: m.deltas(*pose(s)), lo, hi, closed=True)
        for pose, (lo, hi) in zip(poses, ranges, strict=True)
    ]
    return branches, poses, _s2_locator(m, k, None if full else intervals)


NEAR_EDGE = 4e-13
r"""Sections within this (relative) of :func:`edge_level` are taken as that level for :math:`S_2`.

The cells between the near-edge half of :math:`S_2` and the edge (module docstring of
:mod:`symmetric3rpr.cells`) have areas of about :math:`2.8|\varepsilon|^{3/2}` and
:math:`0.43\varepsilon^2` times :math:`b^4`, :math:`\varepsilon = \nu/\nu_0 - 1`
(tests/test_cells.py measures the law): under ``RESOLUTION`` (:math:`10^{-18}`) of the
triangle's area :math:`1.5\,b^4` for :math:`|\varepsilon| \le 4\times10^{-13}`."""

EDGE_WINDOW = 1e-3
r"""Sections within this (relative) of :func:`edge_level` have their meets with the boundary joined to their own scale.

Those of the family :math:`d = 0`, :math:`h = \pm b` and the geometries next to it, from
``EDGE_RESOLVED`` (or ``EDGE_CHART``) on (:func:`symmetric3rpr.cells.section_cells`, module docstring there); at
``EDGE_WINDOW`` and beyond, the ordinary tolerances resolve them (from :math:`10^{-4}` on; a
small manipulator, :math:`b = 10^{-3}`, lost a cell at :math:`10^{-4}` while the window's margin
had an absolute floor, fixed in session 10)."""

EDGE_RESOLVED = 5e-8
r"""Sections of :math:`d = 0`, :math:`h = \pm b` from :math:`5\times10^{-8}` (relative) of :func:`edge_level` on are resolved (or refused).

From ``EDGE_WINDOW`` down with the meets joined to the level's own scale, the touching points
of :math:`S_2` on the lines :math:`\rho_i^2 = 0` located as simple zeros of :math:`r - a_i`
(:func:`s2_touches`) and the self-crossings of :math:`S_2` found with :math:`\rho_1^2 = 4r^2`
of the pose; below ``EDGE_CHART`` built in the chart :math:`(\rho_3^2, \rho_1^2)`
(:func:`edge_chart`) and kept only with the shape of the level at ``EDGE_WINDOW`` on the same
side (:func:`symmetric3rpr.cells.section_cells`, module docstring there). Closer (but farther
than ``NEAR_EDGE``) they are refused: the chart keeps :math:`\rho_1^2` to its relative precision
along the edge and :math:`\rho_3^2` at one corner, not :math:`\rho_2^2 = k - \rho_3^2 - \rho_1^2`
at the other, where the structure next to the tip of :math:`S_2` (about
:math:`\varepsilon^2b^2` across) is under the rounding of :math:`\rho_3^2 \approx k` (about
:math:`10^{-15}b^2`) from about :math:`3\times10^{-8}` down. Checked by tests/test_cells.py
(``test_the_sections_next_to_nu_4_resolved``) from :math:`2\times10^{-5}` down to
:math:`10^{-7}` on the example, scaled (:math:`b = 10^{-3}, 0.3, 2, 10^3`) and mirrored: the
raster of the layer along the edge, with and without the labels' cuts, and the laws of the two
small areas; at :math:`\pm5\times10^{-8}` and :math:`\pm7\times10^{-8}`
(``test_the_sections_next_to_nu_4_resolved_or_refused``) those not refused. Measured
(``benchmarks/bench_cells.py``, ``refusals_next_to_the_edge_level``, which re-measures it:
:math:`b = 1, 0.3, 10^{-3}, 10^3`, both signs of :math:`h`, with and without the labels' cuts,
16 sections a distance): none refused from :math:`10^{-5}` down to :math:`10^{-7}`, the area under
the middle pass 0.428 :math:`\varepsilon^2b^4` in the chart (from :math:`3.4\times10^{-7}` down;
0.423 to 0.431 at :math:`5\times10^{-7}`, in :math:`(\delta_2, \delta_3)`); 2 of 16 refused at
:math:`7\times10^{-8}`, 7 at :math:`5\times10^{-8}`, and with ``EDGE_RESOLVED`` lowered 11 at
:math:`3\times10^{-8}`, 13 at :math:`2\times10^{-8}`, 16 at :math:`10^{-8}` (2026-12-21); with it
lowered to ``NEAR_EDGE`` (the bench's setting since 2026-12-22, so that no level is refused by the
bound alone) 7 at :math:`5\times10^{-8}`, 10 at :math:`3\times10^{-8}` (12 before session 13's
closed-form ends of :math:`S_2`'s loop, :func:`_s2_spread`), 13 at :math:`2\times10^{-8}` (14 since session
14's vertices, below), and 16 at each of
:math:`10^{-8}`, :math:`3\times10^{-9}`, :math:`10^{-9}`, :math:`10^{-10}`, :math:`10^{-11}`,
:math:`10^{-12}` (2026-12-22). Without the check of the shape the chart
returns wrong cells at :math:`\pm2\times10^{-8}` and :math:`\pm10^{-8}` (the cell under the middle
pass lost: 6 to 8 cells for 9, without the labels' cuts), passing the structure's checks and the
harness's, failing the layer raster; the check refuses them (tests/test_cells.py). Before the
chart ``EDGE_RESOLVED`` was :math:`5\times10^{-7}`: in :math:`(\delta_2, \delta_3)` the area under the
middle pass comes from coordinates of size :math:`b^2` (the same benchmark, ``chart=False``:
0.417 to 0.455 :math:`\varepsilon^2b^4` at :math:`2\times10^{-7}`, 0.358 to 0.446 at
:math:`10^{-7}`, 3 of 16 refused at both). Since 2026-12-22 (session 14) the chart's arc end of
:math:`S_1` next to the corner :math:`\rho_1^2 = \rho_3^2 = 0` and the crossings of :math:`C`
with the middle pass are located to their relative precision (:func:`section_curves` with
``edge``, :func:`edge_r`: :math:`\rho_1^2` within :math:`10^{-5}\varepsilon^2b^2` of mpmath's from
:math:`5\times10^{-8}` down to :math:`10^{-10}`, and within :math:`10^{-3}\varepsilon^2b^2` for
the crossings, whose angle :math:`\psi \approx \mp\pi/4` is rounded to about :math:`10^{-16}`,
down to :math:`10^{-8}`; they were off by 0.7 to 6.4 :math:`\varepsilon^2b^2` at
:math:`\pm10^{-8}`, some below the edge, ``test_the_charts_vertices_next_to_the_edge_without_edge_were_off``), and the refusals are
those above (the benchmark): what is left is the other corner :math:`\rho_1^2 = \rho_2^2 = 0`,
where the angle of the arc end, :math:`\psi \approx \pi/2 + \varepsilon/2`, is rounded to
about :math:`10^{-16}` and :math:`\rho_1^2` on :math:`C` moves by about :math:`8b^2/3` per
radian: that arc end is :math:`4\times10^{-17}` to :math:`5\times10^{-16}\,b^2` off whatever
:math:`\varepsilon` (:math:`b = 1, 0.3, 10^3`), 0.04 to 0.18 :math:`\varepsilon^2b^2` at
:math:`5\times10^{-8}`, 0.19 to 0.46 at :math:`3\times10^{-8}`, up to 3.7 at :math:`10^{-8}`
(tests/test_cell_curves.py,
``test_the_charts_vertices_next_to_the_edge_to_their_relative_precision``). Neither the chart
:math:`(\rho_3^2, \rho_1^2)` nor the angle :math:`\psi` resolves that corner; its mirror image
(the corner where both do) would, glued along the middle of the edge in a chart centred there
(:math:`\rho_3^2 - k/2` computed from the pose, with :math:`a_2 + a_3 - 2r`, the factor that
vanishes there, from :math:`\sin(\psi \mp \pi/4)` with :math:`\pi/4` to more than double
precision): in the half chart glued to its mirror (notes/attempts-edgefamily2-half-chart.patch)
:math:`X \approx k/2` there is rounded by about the length of the mirror's piece under the
middle pass, and it failed with these vertices too (tried on 2026-12-22, not kept)"""

EDGE_CHART = 5e-7
r"""Sections of :math:`d = 0`, :math:`h = \pm b` below this (relative) of :func:`edge_level` are built in the chart :math:`(\rho_3^2, \rho_1^2)`.

(:func:`edge_chart`, :func:`symmetric3rpr.cells.section_cells`.) It was ``EDGE_RESOLVED``
before the chart; from it on the section's own coordinates :math:`(\delta_2, \delta_3)` resolve
them (the figures of ``EDGE_RESOLVED`` of then: the area under the middle pass within 2 % at
:math:`5\times10^{-7}`), and the geometries within ``NEAR_FAMILY_CLOSE`` of the family (whose
:math:`4(a_2^2 + a_3^2)` is not :math:`4b^2`, which the chart uses) are resolved from it on."""

NEAR_FAMILY_RATIO = 1.5
r"""Sections of a geometry next to the family :math:`d = 0`, :math:`h = \pm b` from 1.5 times its variation of its :func:`edge_level` on are resolved.

The variation :math:`v`: that of :math:`4(a_2^2 + a_3^2)` over the angle, relative to its mean
:math:`\nu_0` (:math:`v \approx 2|d|/b` for :math:`h = b`); with
:math:`k = \nu_0(1 + \varepsilon)`, :math:`4(a_2^2 + a_3^2) - k = \nu_0(\tfrac{v}{2}\sin 2\psi - \varepsilon)`
to first order (:math:`h = b`), whose sign is that of :math:`-\varepsilon` at every angle only
for :math:`|\varepsilon| > v/2`: closer, the near-edge half of :math:`S_2` (its small root, where
that vanishes) touches the edge :math:`\rho_1^2 = 0`, a structure the family does not have. At
the middle of the edge (:math:`\psi = \pm\pi/4`) the level is only :math:`|\varepsilon| - v/2`
from :math:`4(a_2^2 + a_3^2)`: the middle pass of :math:`S_2` dips to the height of the family's at
that distance (:math:`\varepsilon > 0`; for :math:`\varepsilon < 0` the gap between the first and
last passes narrows so), and the crossings of :math:`C` with it close up, so the joins of the
meets are scaled to that distance (``_edge_distance`` of :mod:`symmetric3rpr.cells`). Resolved
(as the family, in :math:`(\delta_2, \delta_3)`) for the geometries with :math:`v \le`
``NEAR_FAMILY_WIDE`` within ``EDGE_WINDOW`` of :math:`\nu_0` from
:math:`\max(` ``EDGE_CHART`` :math:`, 1.5v)` on (``EDGE_CHART`` within ``NEAR_FAMILY_CLOSE`` of the
family); refused closer. Measured (``benchmarks/bench_cells.py``, ``near_family_ratios``, which
re-measures it: :math:`d = 1.9\times10^{-6}, \pm5\times10^{-6}, 2\times10^{-5}, 5\times10^{-5}`,
:math:`h = b`, both sides, with and without the labels' cuts, 20 levels a ratio) against the
family's cells at the same level and the geometry's own at :math:`10^{-3}`: none refused, none
different at :math:`|\varepsilon| = 1.2v, 1.5v, 2v, 3v`; 6 of 20 refused at :math:`v`; at
:math:`0.8v` 10 and at :math:`0.6v` 14 different (11 cells for 9, and with the labels' cuts 11,
12 or 15 for 9 or 13: not checked further; 2026-12-22). tests/test_cells.py checks levels from
:math:`1.6v` on against the layer raster along the edge, with and without the labels' cuts (and
the harness's raster). With the joins scaled to :math:`|\varepsilon|` (before) 3 of 16 levels came
back wrong at :math:`1.2v` and :math:`1.25v`, 4 at :math:`1.32v` (:math:`d = 1.9\times10^{-6}`,
:math:`5\times10^{-6}, 2\times10^{-5}, 5\times10^{-5}`, the :math:`+` side, 12 cells for 13 with the
labels' cuts: the region of no solution under the middle pass held by no cell in the layer raster),
none at :math:`2v` and farther. Computed as any section (as they were beyond :math:`10^{-4}` of
:math:`\nu_0` for :math:`v > 2.2\times10^{-6}`) such wrong cells came back at :math:`3.1v`:
:math:`d = 2\times10^{-5}` at :math:`1.25\times10^{-4}` (tests/test_cells.py). Before
(2026-12-22) :math:`2\times10^{-5}` for :math:`v \le 2.2\times10^{-6}`: the wrong cells then
reported at :math:`5v` (:math:`d = 1.9\times10^{-6}` at :math:`2\times10^{-5}`) were the layer
check's: the sample of a cell within a pixel of its region's boundary (a sliver cut by :math:`C`),
taken in the raster's neighbour region; the cells were right."""

NEAR_FAMILY_WIDE = EDGE_WINDOW / NEAR_FAMILY_RATIO
r"""The geometries whose :math:`4(a_2^2 + a_3^2)` varies by at most this (:math:`6.7\times10^{-4}`) of its mean have their sections next to :func:`edge_level` resolved from ``NEAR_FAMILY_RATIO`` times the variation on.

Within ``EDGE_WINDOW`` of :math:`\nu_0` (:func:`symmetric3rpr.cells.section_cells`); the levels
closer than 1.5 times the variation are refused. Those of a geometry varying by more are
computed as any section (not checked next to :math:`\nu_0`)."""

NEAR_FAMILY_CLOSE = EDGE_CHART / 20.0
r"""Sections of a geometry whose :math:`4(a_2^2 + a_3^2)` varies by at most this of its mean are resolved as the family's, from ``EDGE_CHART`` on.

:math:`2.5\times10^{-8}`: such a geometry's own structure next to the corners (of the size of
the variation) is under :math:`1/20` of :math:`\varepsilon` from ``EDGE_CHART`` on, and its
cells are the family's (:func:`symmetric3rpr.cells.section_cells`, module docstring there).
Checked by tests/test_cells.py (``test_the_sections_next_to_nu_4_close_to_the_family_resolved``)
from :math:`10^{-5}` down to :math:`5\times10^{-7}` for :math:`d = 10^{-12}, 10^{-9}, 10^{-8}`
(:math:`h = b`, the last at the bound: variation :math:`2\times10^{-8}`),
:math:`h = b(1 + 10^{-8})`, :math:`b = 2` with :math:`d = 2\times10^{-8}`, and
:math:`b = 0.3`, :math:`d = -3\times10^{-9}`, :math:`h = -b`: the harness's raster, the layer
raster along the edge with and without the labels' cuts, the cells of the family at the same
level and those of the geometry at :math:`10^{-3}`. Farther from the family it fails:
with the same joins, :math:`d = 10^{-7}` (variation :math:`2\times10^{-7}`) at
:math:`10^{-6}` and :math:`d = 10^{-6}` at :math:`10^{-5}` (:math:`\varepsilon` five times the
variation) came back with a region of the layer (with the labels' cuts) holding no cell, and
:math:`d = 10^{-6}` at :math:`\pm10^{-6}`, :math:`\pm5\times10^{-7}` wrong or refused
(2026-12-21): those were refused below :math:`2\times10^{-5}` then (``NEAR_FAMILY_RATIO`` now)."""


_ROUNDINGS = 16.0 * np.finfo(float).eps  # a few roundings of 4 (a2^2 + a3^2)


def edge_level(m, spread=_ROUNDINGS):
    r"""The section :math:`\nu_0 = 4(a_2^2 + a_3^2)` where that is the same at every angle, else None.

    :math:`a_2^2 + a_3^2 = b^2\cos^2\psi + (d\cos\psi + h\sin\psi)^2` is constant exactly
    for :math:`d = 0`, :math:`h = \pm b` (the paper's example; within a few roundings here),
    :math:`\nu_0 = 4b^2`: there half of :math:`S_2` is the edge :math:`\rho_1^2 = 0`
    (:func:`_s2_along_the_edge`). With ``spread``, its mean where it varies by at most that
    fraction of it (a geometry next to that family, whose :math:`S_2` nearly runs along the edge).
    """
    psi = np.linspace(-np.pi / 2, np.pi / 2, 181)
    a2, a3 = m.axis_offsets(psi)
    four = 4.0 * (a2 * a2 + a3 * a3)
    level = float(np.mean(four))
    return level if np.ptp(four) <= spread * level else None


def near_edge_level(level, k):
    """Whether the section ``k`` is within ``NEAR_EDGE`` of :func:`edge_level` ``level`` (a few roundings allowed)."""
    return abs(k - level) <= (NEAR_EDGE + 8.0 * np.finfo(float).eps) * level


def _s2_along_the_edge(m, k):
    r"""The branch of :math:`S_2` of a section where half of it runs along the edge :math:`\rho_1^2 = 0`, or None.

    Where :math:`4(a_2^2 + a_3^2) = k` at every angle (:math:`d = 0`, :math:`h = \pm b`,
    :math:`k = 4b^2`, :func:`edge_level`), :math:`r = 0` is a root of the quadratic of
    :func:`surfaces.s2_section_r` at every angle: :math:`w = \bar r^2`, the roots are 0 and
    :math:`2\bar r`. The poses :math:`(\psi, 0, 0)` have :math:`\rho_1^2 = 0`: they draw the
    edge of the triangle (:math:`\delta_i = a_i^2`) back and forth, part of the boundary of
    the joint space, not a curve inside it. The rest is one loop, :math:`r = 2\bar r` over
    the half-turn :math:`[\psi_a, \psi_a + \pi)` where :math:`\bar r \ge 0`
    (:math:`\psi_a = \operatorname{atan2}(-(b + d), h)`), closed (:math:`r = 0` at both ends,
    the middle :math:`(k/8, k/8)` of the edge, where it touches the edge). Its locator maps a
    pose of the loop to :math:`\psi` brought into that half-turn (:math:`(\psi + \pi, -r)` is
    the same pose), and a pose on the edge (:math:`r` nearer 0 than :math:`2\bar r`) to the
    index -1: on no branch, such a vertex is on the boundary.

    Within ``NEAR_EDGE`` of that level (:math:`0 < |\varepsilon| \le 4\times10^{-13}`,
    :math:`k = 4b^2(1 + \varepsilon)`) the same: the small root
    :math:`r_s = \bar r - \operatorname{sign}(\bar r)\sqrt{\bar r^2 + b^2\varepsilon/3}` has
    :math:`\rho_1^2 = 4r_s^2 \le 4b^2|\varepsilon|/3` and is taken as the edge, and the
    loop is that of :math:`\nu_0`, :math:`r = 2\bar r`, which lies within :math:`5|\varepsilon|b^2`
    of the level's loop :math:`2\bar r - r_s` (in the direction normal to it: the points of
    one angle are up to :math:`2b|r_s|` apart, along the curve near the middle of the edge).

    Returns
    -------
    (branches, poses, locate) as :func:`section_s2`, or None where :math:`r = 0` is not a root
    at every angle (within ``NEAR_EDGE``)
    """
    level = edge_level(m)
    if level is None or not near_edge_level(level, k):
        return None
    lo = float(np.arctan2(-(m.b + m.d), m.h))

    def pose(s):
        s = np.asarray(s, dtype=float)
        return s, 2.0 * s2_section_r(m, k, s)[0]

    def locate(psi, r):
        psi, r = np.broadcast_arrays(np.asarray(psi, dtype=float), np.asarray(r, dtype=float))
        psi, r = psi.ravel(), r.ravel()
        on_loop = np.abs(r - 2.0 * s2_section_r(m, k, psi)[0]) <= np.abs(r)
        return np.where(on_loop, 0, -1), wrap_into(lo, np.pi, psi)

    branch = Branch("S2", lambda s: m.deltas(*pose(s)), lo, lo + np.pi, closed=True)
    return [branch], [pose], locate


def _s2_locator(m, k, intervals):
    r"""The function mapping poses :math:`(\psi, r, 0)` of :math:`\Sigma_2` to points of :func:`section_s2`.

    :math:`(\psi, r)` and :math:`(\psi + \pi, -r)` are one pose, and
    :math:`r_\mp(\psi + \pi) = -r_\pm(\psi)`. On the closed curve (``intervals`` None) the
    parameter is :math:`\psi` if :math:`r \ge \bar r` (it is :math:`r_+`), else
    :math:`\psi + \pi`. On the loop over :math:`[a, b]`, :math:`\psi` is brought into
    :math:`[a, a + \pi)` (changing the sign of :math:`r` with each :math:`\pi`), and
    :math:`s = \arccos(1 - 2(\psi - a)/(b - a))/\pi` on :math:`r_+`, :math:`2 - s` on :math:`r_-`.

    Returns
    -------
    callable ``(psi, r) -> (index, s)``, arrays (n,)
    """

    def locate(psi, r):
        psi, r = np.broadcast_arrays(np.asarray(psi, dtype=float), np.asarray(r, dtype=float))
        psi, r = psi.ravel(), r.ravel()
        if intervals is None:
            plus = r >= s2_section_r(m, k, psi)[0]
            return np.zeros(psi.size, dtype=int), wrap_into(
                -np.pi / 2, 2 * np.pi, np.where(plus, psi, psi + np.pi)
            )
        index, out = np.zeros(psi.size, dtype=int), np.zeros(psi.size)
        for j, (a, b) in enumerate(intervals):  # one interval per period of w: at most one loop
            turns = np.floor((psi - a) / np.pi)
            x, y = psi - np.pi * turns, np.where(np.mod(turns, 2.0) == 1.0, -r, r)
            back = x - b > a + np.pi - x  # nearer the next start: just below a, within rounding
            x, y = np.where(back, x - np.pi, x), np.where(back, -y, y)
            here = (x >= a - 1e-6) & (x <= b + 1e-6)
            s = np.arccos(np.clip(1.0 - 2.0 * (x - a) / (b - a), -1.0, 1.0)) / np.pi
            s = np.where(y >= s2_section_r(m, k, x)[0], s, 2.0 - s)
            index, out = np.where(here, j, index), np.where(here, wrap_into(0.0, 2.0, s), out)
        return index, out

    return locate


def s2_touches(m, k, first):
    r"""A function refining the touching points of :math:`S_2` on the lines :math:`\rho_i^2 = 0` of a section.

    On :math:`S_2` (:math:`g = 0`) :math:`\rho_i = 2(r - a_i)` (:math:`a_1 = 0`), so a touching
    point of the line :math:`\rho_i^2 = 0` is a simple zero of :math:`r - a_i` along the curve,
    which a bisection locates to rounding (the distance to the line, :math:`\rho_i^2` up to a
    factor, is a double zero, located to about the square root of the rounding).

    Used next to the edge level (:func:`symmetric3rpr.cells.section_cells`), where the tip of
    :math:`S_2` next to a corner must be located to rounding, and where the middle pass of
    :math:`S_2` comes within :math:`10^{-12}` of the edge without touching it.

    Returns
    -------
    callable ``(b, x, i) -> x``: the parameter ``x`` of branch ``b`` (the branches of
    :math:`S_2` from index ``first`` on, in the order of :func:`section_s2`) moved to the
    zero of :math:`r - a_i` bracketed next to it (within :math:`10^{-5}`), ``i`` = 0, 1, 2 for
    :math:`\rho_1, \rho_2, \rho_3` (the order of a section's half-planes); kept where
    :math:`r - a_i` is within 1000 roundings of the manipulator's size of 0 there (a
    zero without sign change), else None (no touching point there); other branches' kept.
    """
    _, poses, _ = section_s2(m, k)
    tol = 1e3 * np.finfo(float).eps * m.size

    def offset(j, s, leg):
        psi, r = poses[j](s)
        return r - (0.0 if leg == 0 else m.axis_offsets(psi)[leg - 1])

    def refine(b, x, leg):
        j = b - first
        if not 0 <= j < len(poses):
            return x
        for w in (1e-12, 1e-10, 1e-8, 1e-6, 1e-5):
            lo, hi = np.array([x - w]), np.array([x + w])
            f_lo, f_hi = offset(j, lo, leg)[0], offset(j, hi, leg)[0]
            if (f_lo <= 0) != (f_hi <= 0):
                a, c = (lo, hi) if f_lo <= 0 else (hi, lo)
                return float(_bisect_boundary(lambda y: offset(j, y, leg), a, c, steps=80)[0])
        return x if abs(offset(j, np.array([x]), leg)[0]) <= tol else None

    return refine


def section_curves(m, k, whole_c, precise=False, edge=None):
    r"""The branches of :math:`S_1` and :math:`S_2` in the section :math:`\nu = k`, and their vertices.

    ``precise`` (next to the edge level): the self-crossings of :math:`S_2` found with the
    :math:`\rho_1^2 = 4r^2` of each pose (:func:`_self_crossing_candidates`). ``edge``
    (:math:`\nu_0` of the family, for :func:`edge_chart`): the excess
    :math:`r_\Gamma^2 - \rho_1^2/4` that puts the arc ends of :math:`S_1` takes :math:`\rho_1^2`
    on :math:`C` as :func:`edge_chart` does, :math:`(k - \nu_0 + 8r_\Gamma(a_2 + a_3))/3`
    (equations (4)-(8) with :math:`4(a_2^2 + a_3^2) = \nu_0`), to its relative precision next to
    the edge, not as :math:`(k - 4(\delta_2 + \delta_3))/3`, which keeps only about
    :math:`10^{-16}k` of it: the arc ends next to the corners and the middle of the edge
    (:math:`\rho_1^2 \approx \varepsilon^2 b^2`) were then off by several
    :math:`\varepsilon^2 b^2`, some below the edge, at :math:`\varepsilon = \pm10^{-8}`
    (``EDGE_RESOLVED``'s docstring).

    Returns
    -------
    branches : list of Branch
    vertices : (links, crossings) of :func:`_section_vertices`
    """

    def s1(psi):  # the curve C itself, equation (12)
        return m.deltas(psi, critical_r(m, psi))

    def rho1_sq(psi):  # rho1^2 on C, in the chart's closed form next to the edge level
        if edge is None:
            return rho1_sq_from_nu(k, s1(psi))
        r = edge_r(m, psi)
        a2, a3 = m.axis_offsets(psi)
        return ((k - edge) + 8.0 * r * (a2 + a3)) / 3.0

    def excess(psi):  # -g^2 of (4) on Gamma
        return -g_squared_from_rho1_sq(rho1_sq(psi), (critical_r if edge is None else edge_r)(m, psi))

    s2, poses, locate = section_s2(m, k)
    if not s2:  # below the lowest nu: no pose at all, hence no S1 either
        return [], ([], [])

    def rho1_size(psi):  # the size of (k - 4 (delta2 + delta3)) / 3
        delta = np.abs(s1(psi))
        return (abs(k) + 4.0 * (delta[..., 0] + delta[..., 1])) / 3.0

    reach = section_reach(k)  # the scale of S1 and S2, also with the whole of C drawn
    branches, meets, touches, _ = _s1_branches(
        m, s1, excess, whole_c, None, _excess_size(m, rho1_size), reach
    )
    branches, meets = _exact_ends(branches, meets, excess, touches, edge is not None)
    branches, meets = _ends_at_cusps(m, branches, meets, touches, s1, None, reach)
    branches = branches + s2
    on_c = None if edge is None else rho1_sq
    return branches, _section_vertices(m, k, branches, meets, poses, locate, precise, on_c)


def edge_r(m, psi):
    r"""The jacobian curve :math:`r_\Gamma(\psi)`, equation (11), with :math:`1 - \cos^2\psi` as :math:`\sin^2\psi`.

    :math:`r_\Gamma = \cos\psi\,((h^2 + bd - d^2)\cos\psi\sin\psi/h + (b - d)\sin^2\psi
    + d\cos^2\psi)`: the same as :func:`symmetric3rpr.singularities.critical_r`, without its
    :math:`(b - d)h(1 - \cos^2\psi)`, which at :math:`|\psi| \approx \varepsilon/2` (the arc
    end of :math:`S_1` next to the corner :math:`\rho_1^2 = \rho_3^2 = 0` of a section next to
    the edge level) loses its :math:`b\psi^2 \approx b\varepsilon^2/4` (:math:`\cos\psi`
    rounds to 1), the size of :math:`\rho_1^2` there (:func:`edge_chart`, :func:`section_curves`
    with ``edge``).
    """
    psi = np.asarray(psi, dtype=float)
    c, s = np.cos(psi), np.sin(psi)
    b, d, h = m.b, m.d, m.h
    return c * ((h * h + b * d - d * d) * c * s / h + (b - d) * s * s + d * c * c)


def edge_chart(m, k, branches, exact):
    r"""The curves of a section of the family next to its edge level in the chart :math:`(\rho_3^2, \rho_1^2)`.

    For :math:`d = 0`, :math:`h = \pm b` next to :math:`\nu_0 = 4b^2` the cells along the edge
    :math:`\rho_1^2 = 0` are :math:`\varepsilon^2 b^2` thin (module docstring of
    :mod:`symmetric3rpr.cells`), under the rounding of :math:`(\delta_2, \delta_3)`, whose
    :math:`\rho_1^2 = (k - 4(\delta_2 + \delta_3))/3` keeps only :math:`10^{-16}b^2` of it. In the
    chart :math:`X = \rho_3^2`, :math:`Y = \rho_1^2` (affine in :math:`\delta`:
    :math:`\delta_2 = (k - X - 2Y)/4`, :math:`\delta_3 = (X - Y)/4`, Jacobian 3/16) the points are
    computed from their poses :math:`(\psi, r)` without that loss: on :math:`S_2`
    (:math:`g = 0`) :math:`Y = 4r^2`, :math:`X = 4(r - a_3)^2`, with the small root of the
    quadratic of :func:`surfaces.s2_section_r` as the product of the roots over the other,
    :math:`r_s = (\nu_0 - k)/(12 r_b)` (:math:`4(a_2^2 + a_3^2) = \nu_0` for the family); on
    :math:`C`, :math:`Y = (k - \nu_0 + 8r_\Gamma(a_2 + a_3))/3`,
    :math:`X = Y + 4a_3(a_3 - 2r_\Gamma)`, :math:`r_\Gamma` of :func:`edge_r`. :math:`Y` keeps its
    relative precision along the whole edge, :math:`X` at the corner :math:`\rho_1^2 = \rho_3^2 = 0`
    (not at the other, nor does the angle :math:`\psi \approx \pi/2` there: ``EDGE_RESOLVED``).
    ``branches, exact`` from :func:`section_curves` with ``edge`` (its arc ends and crossings
    located with this :math:`Y`).

    Parameters
    ----------
    m : Manipulator
        Of the family (:func:`edge_level` not None).
    k : float
    branches, exact : from :func:`section_curves` (``precise``)

    Returns
    -------
    branches, exact
        The same curves and vertices (the same parameters), their points in the chart.
    """
    nu0 = 4.0 * m.b * m.b
    _, poses, _ = section_s2(m, k)
    n1 = len(branches) - len(poses)

    def on_c(psi):
        psi = np.asarray(psi, dtype=float)
        r = edge_r(m, psi)
        a2, a3 = m.axis_offsets(psi)
        y = ((k - nu0) + 8.0 * r * (a2 + a3)) / 3.0
        return np.stack([y + 4.0 * a3 * (a3 - 2.0 * r), y], axis=-1)

    def on_s2(s, pose):
        psi, r = pose(s)
        mid, w = s2_section_r(m, k, psi)
        big = mid + np.where(mid >= 0.0, 1.0, -1.0) * np.sqrt(np.maximum(w, 0.0))
        with np.errstate(divide="ignore", invalid="ignore"):
            small = (nu0 - k) / (12.0 * big)
        r = np.where(np.abs(r - small) < np.abs(r - big), small, r)
        _, a3 = m.axis_offsets(psi)
        return np.stack([4.0 * (r - a3) ** 2, 4.0 * r * r], axis=-1)

    out = [replace(br, func=on_c) for br in branches[:n1]]
    out += [
        replace(br, func=lambda s, pose=pose: on_s2(np.asarray(s, dtype=float), pose))
        for br, pose in zip(branches[n1:], poses, strict=True)
    ]
    links, crossings = exact
    crossings = [(w1, w2, out[w1[0]].func(np.array([w1[1]]))[0], *rest) for w1, w2, _, *rest in crossings]
    return out, (links, crossings)


def _exact_ends(branches, meets, excess, touches, fine=False):
    r"""The arc ends of :math:`S_1` bisected to the sign change of ``excess`` itself.

    :func:`_nonpositive_intervals` puts the ends where ``excess`` crosses its tolerance
    (:math:`10^{-12}` of its largest value), up to about :math:`10^{-10}` off the point where
    :math:`4r_\Gamma^2 = \rho_1^2` (:math:`S_1` and :math:`S_2` are tangent there, so the
    pose found from it would be that far from :math:`S_2`). Each end (not a touching point,
    a double zero) is bracketed within :math:`10^{-7}` (widened tenfold up to :math:`10^{-4}`,
    short of the next end) and bisected on the sign; the branches' ends and knots are moved
    with it. ``fine``: then halved on the sign down to adjacent floats (:func:`_halved`; the
    bisection stops at about :math:`3\times10^{-16}` in angle, which at the arc end next to the
    corner :math:`\rho_1^2 = \rho_3^2 = 0` of a section next to the edge level,
    :math:`\psi \approx -\varepsilon/2`, is :math:`\rho_1^2` off by several
    :math:`\varepsilon^2b^2` from :math:`10^{-8}` down).

    Returns
    -------
    branches, meets : as from :func:`_s1_branches`
    """
    moved = {}
    for _, x in meets:
        if any(abs(x - t) <= PARAM_TOL for t in touches):
            continue
        others = [abs(np.mod(x - y + np.pi / 2, np.pi) - np.pi / 2) for _, y in meets if y != x]
        for step in (1e-7, 1e-6, 1e-5, 1e-4):  # the bracket widened, short of the next end
            if 2.0 * step >= min(others, default=np.inf):
                break
            a, b = np.array([x - step]), np.array([x + step])
            fa, fb = excess(a)[0], excess(b)[0]
            if fa * fb < 0:
                lo, hi = (a, b) if fa <= 0 else (b, a)
                moved[x] = float(_bisect_boundary(excess, lo, hi, steps=80)[0])
                if fine:
                    moved[x] = _halved(excess, moved[x])
                break
    if not moved:
        return branches, meets

    def new(v):
        return moved.get(float(v), float(v))

    out = [
        Branch(
            br.surface,
            br.func,
            br.lo if br.closed else new(br.lo),
            br.hi if br.closed else new(br.hi),
            br.closed,
            distinct_values(new(v) for v in br.knots),
            br.excess,
        )
        for br in branches
    ]
    return out, [(b, new(x)) for b, x in meets]


def _halved(func, x, width=1e-15, steps=200):
    """The sign change of ``func`` within ``width`` times :math:`1 + |x|` of ``x``, halved to adjacent floats; else ``x``."""
    span = width * (1.0 + abs(x))
    a, b = x - span, x + span
    fa = func(np.array([a]))[0]
    if (fa <= 0) == (func(np.array([b]))[0] <= 0):
        return x
    for _ in range(steps):
        mid = a + 0.5 * (b - a)
        if mid in (a, b):
            break
        if (func(np.array([mid]))[0] <= 0) == (fa <= 0):
            a = mid
        else:
            b = mid
    return float(a if fa <= 0 else b)


AT_CUSP = 1e-9  # an arc end nearer a cusp than this (of the size of C) is put at the cusp
SMALL_CELL_AT_CUSP = 1e-6  # tried where a cell below resolution breaks the structure (cells.slice_cells)


def _moves_to_cusps(m, meets, touches, func, at_cusp, reach=None):
    """The arc ends (parameters) within ``at_cusp`` of the size of :math:`C` from a cusp, to the cusp's parameter."""
    cusps = np.asarray(cusp_angles(m), dtype=float)
    size = _size_of_c(cusps, func, reach)
    moved = {}
    for _, x in meets:
        if any(abs(x - t) <= PARAM_TOL for t in touches):
            continue
        gap = np.mod(cusps - x + np.pi / 2, np.pi) - np.pi / 2
        k = int(np.argmin(np.abs(gap)))
        target = x + float(gap[k])
        if (
            abs(gap[k]) < 1e-2
            and np.hypot(*(func(np.array([target]))[0] - func(np.array([x]))[0])) <= at_cusp * size
        ):
            moved[x] = target
    return moved


def _ends_at_cusps(m, branches, meets, touches, func, at_cusp=None, reach=None):
    r"""The arc ends of :math:`S_1` within ``AT_CUSP`` of a cusp moved onto it: the level as at its :math:`\beta_i`.

    Just past a bifurcation value :math:`\beta_i` the cusp, an end of its arc (on the
    branch of the cusp that leaves :math:`S_2`) and a crossing of :math:`S_2` with the other
    branch bound a cell. In the normal form of the cusp, :math:`(x, y) \mapsto (x, y^3 + xy)`,
    with :math:`S_2` the image of a line :math:`y = \mu + \lambda x` (:math:`\mu` proportional
    to :math:`c - \beta_i`), the arc end is at :math:`y = \mu`, the crossing at
    :math:`y = -\mu/2` of :math:`\Gamma`: the three points lie within :math:`O(\mu^2)` of one
    another, and the cell between them is :math:`O(\mu^3)` wide, of area :math:`O(\mu^5)`. Where
    the arc end is within ``AT_CUSP`` of the size of :math:`C` (or of the slice's curves,
    ``reach``, where that is smaller) from the cusp, that cell is below rounding in the normal
    form (width under about :math:`10^{-13}`, area under :math:`10^{-22}` of the drawing).
    Measured, as an upper bound of everything the move changes (:func:`moved_end_regions` with
    ``beyond=0``): under ``RESOLUTION`` of the cells' total (at most 3.4e-24) on 163 levels of
    bench_cells' harness near every bifurcation value, thin triangles included, and
    tests/test_cells.py::test_arc_ends_put_at_their_cusp_leave_out_less_than_resolution
    (relative to :math:`C` alone, thin triangles gave up to :math:`8.5\times10^{-16}` without
    the labels' cuts, and with them closed gaps of :math:`S_1`, :func:`_slice_reach`). The arc end is put at the cusp, and the crossing next to it is dropped
    (:func:`_simple_root_on_s2`), which leaves the cells of :math:`c = \beta_i` itself, the
    cusp on :math:`S_2` and the end of its arc, without the cell that has shrunk to it. The
    pose on :math:`S_2` keeps the angle of the arc end (within :math:`O(\mu^2)` of the cusp's
    point, where the pose at the cusp's angle is :math:`O(\mu)` away).

    ``reach``: the size of the slice's curves where smaller than :math:`C`'s (:func:`_slice_reach`).
    ``at_cusp`` instead of ``AT_CUSP`` where given (``SMALL_CELL_AT_CUSP``, tried by
    :func:`symmetric3rpr.cells.slice_cells` where the cell is below resolution but the arc end
    farther, as in thin triangles).

    Returns
    -------
    branches : list of Branch
    meets : list of (int, float, float)
        Branch index, parameter on the branch (the cusp's where moved) and the angle
        :math:`\psi` of the pose :math:`(\psi, r_\Gamma(\psi), 0)` on :math:`S_2` (the arc end's).
    """
    moved = _moves_to_cusps(m, meets, touches, func, AT_CUSP if at_cusp is None else at_cusp, reach)
    if not moved:
        return branches, [(b, x, x) for b, x in meets]

    def new(v):
        return moved.get(float(v), float(v))

    out = [
        replace(
            br,
            lo=br.lo if br.closed else new(br.lo),
            hi=br.hi if br.closed else new(br.hi),
            knots=distinct_values(
                wrap_into(br.lo, br.period, [new(v) for v in br.knots])
                if br.closed
                else [new(v) for v in br.knots]
            ),
        )
        for br in branches
    ]
    on = [(b, new(x), x) for b, x in meets]
    return out, [
        (b, float(wrap_into(out[b].lo, out[b].period, y)) if out[b].closed else y, x) for b, y, x in on
    ]


_REGION_SAMPLES = 4097  # points of each curve's piece in moved_end_regions


def moved_end_regions(m, c, whole_c, at_cusp, beyond=None):
    r"""Where the slice computed with ``at_cusp`` differs from the slice itself: a set of points per arc end moved.

    :func:`_ends_at_cusps` with ``at_cusp`` moves the arc ends within ``at_cusp`` of the size of
    :math:`C` from a cusp onto it, and :func:`_simple_root_on_s2` then drops the crossings of
    :math:`S_2` with :math:`C` within :math:`R = 10^{-6} + 2|x - t|` of the cusp's parameter
    :math:`t` (:math:`x` the arc end's). For each arc end moved with ``at_cusp`` and not with
    ``beyond`` (``AT_CUSP`` if None; 0 for every end ``at_cusp`` moves), everything that
    changes lies in the region bounded by :math:`S_1` from the arc end through the cusp to the
    crossings dropped (the least and the largest of their parameters) and the piece of
    :math:`S_2` between the arc end's pose and the dropped crossings' poses: the points of those
    two pieces (``_REGION_SAMPLES`` each, in order along the curve; their convex hull holds the
    region, :func:`symmetric3rpr._arrangement.hull_area_bound`).

    Returns
    -------
    list of [(psi, points), (psi, points)], or None
        Per arc end moved, the parameters and points of :math:`S_1`, then of :math:`S_2`.
        None where a gap between two arcs would also be closed at a cusp
        (:func:`_both_ends_at_cusps`: loops of :math:`S_2` dropped as well, not bounded here).
    """
    s1, s2, excess = _slice_functions(m, c)
    reach = _slice_reach(m, c)
    branches, meets, touches, _ = _s1_branches(
        m, s1, excess, whole_c, [], _excess_size(m, lambda psi: c), reach
    )
    branches, meets = _exact_ends(branches, meets, excess, touches)
    ordinary = _moves_to_cusps(m, meets, touches, s1, AT_CUSP if beyond is None else beyond, reach)
    wide = _moves_to_cusps(m, meets, touches, s1, at_cusp, reach)
    _, moved = _ends_at_cusps(m, branches, meets, touches, s1, at_cusp, reach)
    if _both_ends_at_cusps(m, moved, touches):
        return None
    zeros, psi_s, r_s, _ = _simple_root_on_s2(m, lambda delta: c, [])
    on_s2 = np.where(r_s > 0, psi_s, psi_s + np.pi)  # the crossings' parameters on S2

    def near(v, at, period):  # v brought within half a period of at
        return at + np.mod(np.asarray(v, dtype=float) - at + period / 2, period) - period / 2

    regions = []
    for x, t in wide.items():
        if x in ordinary:
            continue
        radius = 1e-6 + 2.0 * abs(float(near(x, t, np.pi)) - t)
        dropped = np.abs(near(zeros, t, np.pi) - t) <= radius
        end = float(x if critical_r(m, np.array([x]))[0] > 0 else x + np.pi)  # the arc end's pose on S2
        params = near(on_s2[dropped], end, 2.0 * np.pi)
        lo, hi = min(end, *params, end), max(end, *params, end)
        span = [float(near(x, t, np.pi)), t, *near(zeros[dropped], t, np.pi)]  # arc end, cusp, crossings
        on1 = np.linspace(min(span), max(span), _REGION_SAMPLES)
        on2 = np.linspace(lo, hi, _REGION_SAMPLES)
        regions.append([(on1, s1(on1)), (on2, s2(on2))])
    return regions


# ------------------------------------------------------------------ exact vertices of a section
def _rotated_cubic(m, delta, psi0):
    r"""The cubic (9) at ``delta`` in the angle :math:`\theta = \psi - \psi_0`.

    (9) times :math:`\cos^3\psi` is a homogeneous cubic :math:`P(\cos\psi, \sin\psi)`
    (:meth:`Manipulator.cubic_coefficients`); :math:`P(\cos(\psi_0 + \theta), \sin(\psi_0 + \theta)) =
    q_0 c^3 + q_1 c^2 s + q_2 c s^2 + q_3 s^3` with :math:`c, s = \cos\theta, \sin\theta`.
    A root at :math:`\psi_0` makes :math:`q_0 = P(\cos\psi_0, \sin\psi_0)` vanish, a double
    one :math:`q_1` too. Nothing is at infinity: every root is an angle.

    Returns
    -------
    q0, q1, q2, q3 : ndarray
    """
    p3, p2, p1, p0 = np.moveaxis(m.cubic_coefficients(delta[..., 0], delta[..., 1]), -1, 0)
    c, s = np.cos(psi0), np.sin(psi0)
    cc, ss = c * c, s * s
    q0 = c * (cc * p0 + ss * p2) + s * (cc * p1 + ss * p3)
    q1 = c * (cc * p1 - 2.0 * ss * p1 + 3.0 * ss * p3) + s * (2.0 * cc * p2 - 3.0 * cc * p0 - ss * p2)
    q2 = c * (cc * p2 - 2.0 * ss * p2 + 3.0 * ss * p0) + s * (3.0 * cc * p3 - 2.0 * cc * p1 + ss * p1)
    q3 = c * (cc * p3 + ss * p1) - s * (cc * p2 + ss * p0)
    return q0, q1, q2, q3


def _root_r(m, psi, delta):
    r""":math:`r` of the root :math:`\psi` of (9) at ``delta``: (7)-(8) in least squares.

    :math:`r = (a_2(a_2^2 - \delta_2) + a_3(a_3^2 - \delta_3)) / (2(a_2^2 + a_3^2))`, which is
    (10) when :math:`a_3` vanishes and exact at :math:`\psi = \pm\pi/2` (as in
    :meth:`Manipulator.direct_kinematics`); :math:`a_2^2 + a_3^2 > 0` for every :math:`\psi`.
    """
    a2, a3 = m.axis_offsets(psi)
    return (a2 * (a2 * a2 - delta[..., 0]) + a3 * (a3 * a3 - delta[..., 1])) / (2.0 * (a2 * a2 + a3 * a3))


def third_root(m, psi_c):
    r"""The simple root :math:`(\psi_s, r_s)` of (9) at the points :math:`C(\psi_c)`, and those points.

    At :math:`C(\psi_c)` (equation (12)) :math:`\psi_c` is a double root of (9), so in the
    angle from :math:`\psi_c` (:func:`_rotated_cubic`) :math:`q_0 = q_1 = 0` and the cubic is
    :math:`s^2(q_2 c + q_3 s)`: the third root is
    :math:`\theta = \operatorname{atan2}(-q_2, q_3)` (at a cusp, :math:`q_2 = 0`: the triple
    root :math:`\theta = 0`). :math:`r_s` from (7)-(8) (:func:`_root_r`).
    """
    delta = m.deltas(psi_c, critical_r(m, psi_c))
    _, _, q2, q3 = _rotated_cubic(m, delta, psi_c)
    psi_s = psi_c + np.arctan2(-q2, q3)
    return psi_s, _root_r(m, psi_s, delta), delta


def other_roots(m, psi, r):
    r"""The two other roots of (9) at :math:`\Phi(\psi, r)`: angles, :math:`r`, discriminant.

    In the angle from the known root :math:`\psi` (:func:`_rotated_cubic`, :math:`q_0 = 0`)
    the cubic is :math:`s\,(q_1 c^2 + q_2 cs + q_3 s^2)`: the deflated quadratic, with
    discriminant :math:`D = q_2^2 - 4q_1q_3` (real roots where :math:`D \ge 0`, a double one on
    :math:`C`). Its roots :math:`c/s = (-q_2 \pm \sqrt D)/(2q_1)` are taken in the stable form
    (the one without cancellation, the other as :math:`2q_3/(-q_2 \mp \sqrt D)`), as angles
    :math:`\theta_\pm = \operatorname{atan2}(s, c)`: continuous along a curve where
    :math:`D > 0`, also through :math:`q_1 = 0` (the known root double: :math:`\theta = 0`).

    Returns
    -------
    psi_pm : ndarray (2, n)
        :math:`\psi + \theta_\pm` (:math:`\sqrt{\max(D, 0)}` where :math:`D < 0`).
    r_pm : ndarray (2, n)
    theta : ndarray (2, n)
        :math:`\theta_\pm`, in :math:`(-\pi, \pi]`.
    disc : ndarray (n,)
        :math:`D`, scaled by the size of the coefficients.
    """
    delta = m.deltas(psi, r)
    _, A, B, E = _rotated_cubic(m, delta, psi)
    size = np.maximum(np.maximum(np.abs(A), np.abs(B)), np.abs(E)) + 1e-300
    A, B, E = A / size, B / size, E / size
    disc = B * B - 4.0 * A * E
    root = np.sqrt(np.maximum(disc, 0.0))
    neg = B < 0  # -B + root has no cancellation
    big = np.where(neg, -B + root, -B - root)
    # (c, s) of the + root: (-B + root, 2A), or (2E, -B - root) where B >= 0; of the - root likewise
    plus = np.where(neg, np.arctan2(2.0 * A, big), np.arctan2(big, 2.0 * E))
    minus = np.where(neg, np.arctan2(big, 2.0 * E), np.arctan2(2.0 * A, big))
    theta = np.stack([plus, minus])
    psi_pm = psi + theta
    return psi_pm, _root_r(m, psi_pm, delta), theta, disc


def _periodic_zeros(func, lo, period, n=720, near=None, magnitude=None):
    r"""The zeros of a smooth periodic function, to rounding.

    ``func`` is sampled at ``n`` points and at its local extrema (:func:`_refined_extrema`),
    so that two zeros closer than the sampling are not lost; every sign change between
    consecutive points is bisected (:func:`_bisect_boundary`). An extremum within rounding of
    0 (:math:`10^{-12}` of the largest value) is a *tangency*, a zero without sign change (or
    two zeros within rounding of each other): it is returned once, and the sign changes within
    :math:`10^{-5}` of the period of it are dropped. With ``near``, only the extrema within
    ``near`` times the largest value of 0 are located (fewer evaluations; a pair of zeros
    between two samples needs an extremum near 0). ``magnitude``: the function's size where
    its zeros matter; where it is under :math:`10^{-3}` of the largest value, the tangencies'
    rounding is relative to it (a thin triangle's section, :math:`10^{-11}` of :math:`C`, whose
    function :math:`4r_s^2 - \rho_1^2` reaches :math:`10^6` on :math:`C` far from the triangle:
    :math:`10^{-12}` of that took an extremum of :math:`-5\times10^{-7}`, 0.6 of
    :math:`\rho_1^2` there, for a tangency of :math:`S_2` with :math:`C`, a vertex where the
    curves are :math:`1.5\times10^{-7}` apart).

    Returns
    -------
    zeros : ndarray
        In :math:`[lo, lo + period)`, sorted, the tangencies among them.
    tangent : ndarray of bool
        Which of them are tangencies.
    """
    step = period / n
    s = lo + step * np.arange(n)
    f = func(s)
    big = max(float(np.max(np.abs(f))), 1e-300)
    ext, _ = _refined_extrema(func, s, f, step, None if near is None else near * big)
    tol = 1e-12 * (magnitude if magnitude is not None and magnitude < 1e-3 * big else big)
    touch = wrap_into(lo, period, ext[np.abs(func(ext)) <= tol]) if ext.size else np.empty(0)
    s = np.unique(np.concatenate([s, wrap_into(lo, period, ext)]))
    f = func(s)
    nxt = np.roll(np.arange(len(s)), -1)
    s_next = np.where(nxt == 0, s[0] + period, s[nxt])
    pos = f > 0
    change = pos != pos[nxt]
    neg_end = np.where(pos[change], s_next[change], s[change])
    pos_end = np.where(pos[change], s[change], s_next[change])
    zeros = wrap_into(lo, period, _bisect_boundary(func, neg_end, pos_end))
    if touch.size and zeros.size:
        gap = np.abs(np.mod(zeros[:, None] - touch[None, :] + period / 2, period) - period / 2)
        zeros = zeros[gap.min(axis=1) > 1e-5 * period]
    touch = np.array(distinct_values(touch))
    every = np.concatenate([zeros, touch])
    order = np.argsort(every)
    return every[order], np.concatenate([np.zeros(zeros.size, bool), np.ones(touch.size, bool)])[order]


def _simple_root_on_s2(m, rho1_sq_at, meets, magnitude=None, on_c=None):
    r"""The points :math:`C(\psi_c)` where the simple root of (9) lies on :math:`\Sigma_2`.

    The zeros of :math:`F(\psi_c) = 4r_s^2 - \rho_1^2` over the period :math:`\pi` of
    :math:`C`, :math:`(\psi_s, r_s)` the simple root there (:func:`third_root`) and
    :math:`\rho_1^2` given by ``rho1_sq_at(delta)`` (a constant in a slice, equation (4);
    :math:`(\nu - 4(\delta_2 + \delta_3))/3` in a section), bracketed and bisected by
    :func:`_periodic_zeros` (``magnitude`` its own: :math:`F`'s size where the zeros matter, the
    section's). Zeros within :math:`10^{-6}` of an arc end (``meets``), where the
    double root has :math:`4r_\Gamma^2 = \rho_1^2` instead, are that arc end and dropped.
    ``on_c``: :math:`\rho_1^2` as a function of :math:`\psi_c` instead (the closed form of
    :func:`section_curves` with ``edge``).

    Returns
    -------
    zeros, psi_s, r_s, delta : ndarray
        The angles on :math:`C`, the simple roots there, the points :math:`(\delta_2, \delta_3)`.
    """

    def excess_f(psi_c):
        _, r_s, delta = third_root(m, psi_c)
        return 4.0 * r_s * r_s - (rho1_sq_at(delta) if on_c is None else on_c(psi_c))

    zeros, _ = _periodic_zeros(excess_f, float(cusp_angles(m)[0]), np.pi, magnitude=magnitude)
    ends = np.array([x for _, x, _ in meets], dtype=float)
    # an end moved onto its cusp (_ends_at_cusps) by mu: the crossing next to it is mu / 2 past it
    radius = np.array(
        [1e-6 + 2.0 * abs(np.mod(x - psi + np.pi / 2, np.pi) - np.pi / 2) for _, x, psi in meets]
    )
    if ends.size and zeros.size:
        gap = np.abs(np.mod(zeros[:, None] - ends[None, :] + np.pi / 2, np.pi) - np.pi / 2)
        zeros = zeros[np.all(gap > radius[None, :], axis=1)]
    psi_s, r_s, delta = third_root(m, zeros)
    return zeros, psi_s, r_s, delta


def _s2_c_crossings_section(m, k, s1_branches, meets, locate, on_c=None):
    r"""Where :math:`S_2` of a section crosses :math:`C` away from the arc ends of :math:`S_1`.

    A point :math:`C(\psi_c)` is on :math:`S_2` iff a root of (9) there has
    :math:`4r^2 = \rho_1^2`: the double root :math:`(\psi_c, r_\Gamma)` at the arc ends
    (``meets``), the simple one :math:`(\psi_s, r_s)` (:func:`third_root`) at the zeros of
    :math:`F(\psi_c) = 4r_s^2 - \rho_1^2(C(\psi_c))` over the period :math:`\pi` of :math:`C`
    (:func:`_periodic_zeros`; a zero within :math:`10^{-6}` of an arc end, where both vanish,
    e.g. a cusp on :math:`S_2` at a bifurcation, is that arc end). A tangency of :math:`S_2`
    with :math:`C` (a zero of :math:`F` without sign change) is one vertex. Kept where
    :math:`C` is :math:`S_1` or a branch (the rest of :math:`C`, with ``by_labels``). ``on_c``:
    :math:`\rho_1^2` on :math:`C` by :math:`\psi_c` (:func:`_simple_root_on_s2`).

    Returns
    -------
    list of ((b1, s1), (j, s2), point)
        ``j`` the index among the branches of :math:`S_2`.
    """
    zeros, psi_s, r_s, delta = _simple_root_on_s2(
        m, lambda delta: rho1_sq_from_nu(k, delta), meets, section_reach(k), on_c
    )
    index, s = locate(psi_s, r_s)
    out = []
    for psi_c, j, x, point in zip(zeros, index, s, delta, strict=True):
        on = _on_s1(s1_branches, psi_c)
        if on is not None and j >= 0:  # j -1: a pose on the edge rho1^2 = 0 (_s2_along_the_edge)
            out.append((on, (int(j), float(x)), point))
    return out


def _self_crossing_candidates(m, k, branch, pose, precise=False):
    r"""Points of one branch of :math:`S_2` where another root of (9) is on :math:`\Sigma_2` too.

    Along the branch, the two other roots :math:`(\psi_\pm, r_\pm)` of (9)
    (:func:`other_roots`) are real where :math:`D \ge 0`; the zeros of
    :math:`H_\pm = 4r_\pm^2 - \rho_1^2` there are the self-crossings. :math:`D` changes sign
    where :math:`S_2` crosses :math:`C` (the two other roots merge): over an interval
    :math:`[u, v]` where :math:`D \ge 0`, :math:`H_+` from :math:`u` to :math:`v` then
    :math:`H_-` back is one periodic function of :math:`\tau \in [0, 2)`,
    :math:`s = u + (v - u)(1 - \cos\pi\tau)/2` (as the loops of :func:`section_s2`); where
    :math:`D > 0` all along, :math:`H_+` and :math:`H_-` each are periodic (three distinct real
    roots over a closed curve return to themselves). Zeros by :func:`_periodic_zeros`; those
    with :math:`|\sin\theta_\pm| \le 10^{-6}` are the known root itself (double where
    :math:`S_2` meets an arc end of :math:`S_1`) and are dropped. With ``precise``,
    :math:`\rho_1^2` is :math:`4r^2` of the pose :math:`(\psi, r, 0)` itself (the same on
    :math:`S_2`), not :math:`(k - 4(\delta_2 + \delta_3))/3`, which loses its digits where
    :math:`\rho_1^2` is small (next to the edge level, where it found crossings of the two passes
    of :math:`S_2` next to the corners, :math:`2b\varepsilon^2\sqrt{\rho_i^2}` apart).

    Returns
    -------
    s, psi, r : ndarray
        The parameters on the branch, and the other root :math:`(\psi, r)` on :math:`\Sigma_2`.
    """

    def disc(s):
        return other_roots(m, *pose(s))[3]

    def h_at(s, which):
        psi, r = pose(s)
        psi_pm, r_pm, _, _ = other_roots(m, psi, r)
        r2 = np.where(which == 0, r_pm[0], r_pm[1])
        return (
            4.0 * r2 * r2 - (4.0 * r * r if precise else rho1_sq_from_nu(k, m.deltas(psi, r))),
            np.where(which == 0, psi_pm[0], psi_pm[1]),
            r2,
        )

    intervals, _, full = _nonpositive_intervals(lambda s: -disc(s), branch.lo, branch.period)
    maps = []  # periodic parametrisations: (lo, period, tau -> (s, which))
    if full:
        maps = [(branch.lo, branch.period, lambda t, w=w: (t, np.full(np.shape(t), w))) for w in (0, 1)]
    for u, v in [] if full else intervals:
        maps.append(
            (
                0.0,
                2.0,
                lambda t, u=u, v=v: (
                    u + (v - u) * (1.0 - np.cos(np.pi * t)) / 2.0,
                    (np.sin(np.pi * t) < 0).astype(int),
                ),
            )
        )
    found_s, found_psi, found_r = [], [], []
    for lo, period, to_s in maps:
        zeros, _ = _periodic_zeros(lambda t, to_s=to_s: h_at(*to_s(t))[0], lo, period)
        s, which = to_s(zeros)
        _, psi2, r2 = h_at(s, which)
        keep = np.abs(np.sin(psi2 - pose(s)[0])) > 1e-6  # not the known root itself
        found_s.append(wrap_into(branch.lo, branch.period, s[keep]))
        found_psi.append(psi2[keep])
        found_r.append(r2[keep])
    cat = (np.concatenate(v) if v else np.empty(0) for v in (found_s, found_psi, found_r))
    return tuple(cat)


def _same_crossing(branches, one, other, tol=1e-6):
    r"""Whether two candidates ``(j, s, j_other, s_other)`` are one self-crossing found from both
    of its parameters: each one's parameter is the other's located one, within ``tol`` of the
    branch's period (the candidates' points can be farther apart than :math:`10^{-7}` of the
    curves: 2e-7 seen in a thin triangle, (1, 0, 1/64) at :math:`\nu = 0.00225`, where the
    crossing was then counted twice and two cells came back as one)."""
    (j, s, oj, os_), (q, t, oq, ot) = one, other

    def near(b, u, v):
        period = branches[b].period
        return abs(np.mod(u - v + period / 2, period) - period / 2) <= tol * period

    return q == oj and oq == j and near(q, t, os_) and near(j, ot, s)


def _s2_self_crossings_section(m, k, s2_branches, poses, locate, precise=False):
    r"""The self-crossings of :math:`S_2` in a section, each found from both of its parameters.

    :func:`_self_crossing_candidates` on every branch; the other parameter from the other
    root's pose (``locate``). A crossing is found twice, once from each parameter: the two
    are paired by their point (within :math:`10^{-7}` of the curves' size) or by their
    parameters (:func:`_same_crossing`), each keeping the
    parameter it was found at; one found once keeps the located one.

    Returns
    -------
    list of ((j1, s1), (j2, s2), point)
        ``j`` the index among the branches of :math:`S_2`.
    """
    found = []
    for j, (branch, pose) in enumerate(zip(s2_branches, poses, strict=True)):
        s, psi, r = _self_crossing_candidates(m, k, branch, pose, precise)
        other_j, other_s = locate(psi, r)
        found += [
            (j, x, int(oj), float(os_), branch.func(np.array([x]))[0])
            for x, oj, os_ in zip(s, other_j, other_s, strict=True)
            if oj >= 0  # -1: the other root on the edge rho1^2 = 0 (_s2_along_the_edge)
        ]
    if not found:
        return []
    box = np.concatenate([br.func(np.linspace(br.lo, br.hi, 65)) for br in s2_branches])
    size = float(np.hypot(*np.ptp(box, axis=0)))  # the curves' size (not their distance to 0)
    out, used = [], set()
    for i, (j, x, oj, os_, point) in enumerate(found):
        if i in used:
            continue
        mate = next(
            (
                q
                for q in range(i + 1, len(found))
                if q not in used
                and (
                    np.hypot(*(found[q][4] - point)) < 1e-7 * size
                    or _same_crossing(s2_branches, (j, x, oj, os_), found[q][:4])
                )
            ),
            None,
        )
        if mate is not None:
            used.add(mate)
            oj, os_ = found[mate][0], found[mate][1]
        out.append(((j, float(x)), (oj, float(os_)), point))
    return out


def _section_vertices(m, k, branches, meets, poses, locate, precise=False, on_c=None):
    r"""Every vertex of a section, exactly: where S1 meets S2, S2 crosses C, S2 crosses itself.

    In the format of :func:`_slice_vertices`: ``branches`` are those of :math:`S_1`
    (:func:`_s1_branches`) followed by those of :math:`S_2`, with their ``poses`` and
    ``locate``, in the order of :func:`section_s2`.

    * Arc ends and touching points (``meets``, where :math:`4r_\Gamma^2 = \rho_1^2` on
      :math:`C`): the pose :math:`(\psi, r_\Gamma(\psi), 0)` is on :math:`\Sigma_2`; its
      branch and parameter from ``locate`` (:func:`_s2_locator`).
    * :math:`S_2` crossing :math:`C` (:func:`_s2_c_crossings_section`: the zeros of the
      closed-form :math:`F` along :math:`C`; ``on_c`` its :math:`\rho_1^2` on :math:`C`).
    * Self-crossings of :math:`S_2` (:func:`_s2_self_crossings_section`: the zeros of
      :math:`H_\pm` along :math:`S_2`).

    Every zero is bisected to rounding; only the sampling that brackets them (720 points per
    period and every local extremum) is not exact.

    Returns
    -------
    links : list of ((b1, s1), (b2, s2))
    crossings : list of ((b1, s1), (b2, s2), point)
    """
    n1 = len(branches) - len(poses)
    s1_branches, s2_branches = branches[:n1], branches[n1:]
    links = []
    if meets:
        psi = np.array([p for _, _, p in meets], dtype=float)
        index, s = locate(psi, critical_r(m, psi))
        links = [  # an arc end on the edge rho1^2 = 0 and on no branch (index -1): on the boundary
            ((b1, float(s1)), (n1 + int(j), float(x)))
            for (b1, s1, _), j, x in zip(meets, index, s, strict=True)
            if j >= 0
        ]
    crossings = [
        (on, (n1 + j, x), p)
        for on, (j, x), p in _s2_c_crossings_section(m, k, s1_branches, meets, locate, on_c)
    ]
    for (j1, x1), (j2, x2), p in _s2_self_crossings_section(m, k, s2_branches, poses, locate, precise):
        crossings.append(((n1 + j1, x1), (n1 + j2, x2), p))
    return links, crossings


# ------------------------------------------------------------------ exact vertices of a slice
def _s2_self_crossings(m, half):
    r"""The pairs of angles :math:`\psi_1 \ne \psi_2` where :math:`S_2` of a slice crosses itself.

    :math:`S_2` is :math:`\psi \mapsto \Phi(\psi, \rho)`, :math:`\rho = \sqrt c/2`, and
    :math:`\delta_i = (a_i - \rho)^2 - \rho^2` (equations (7)-(8)), :math:`a_2 = b\cos\psi`,
    :math:`a_3 = d\cos\psi + h\sin\psi`. Equal points need
    :math:`a_i(\psi_1) - \rho = \pm(a_i(\psi_2) - \rho)` for both :math:`i`; besides
    :math:`\psi_1 = \psi_2`, three pairs of signs:

    * both minus: :math:`\cos\psi_1 + \cos\psi_2 = 2\rho/b = U` and
      :math:`\sin\psi_1 + \sin\psi_2 = (2\rho - dU)/h = V`, two unit vectors of sum
      :math:`(U, V)`: :math:`\psi_{1,2} = \operatorname{atan2}(V, U) \pm \arccos(|(U, V)|/2)`;
    * :math:`a_2` equal, :math:`a_3` opposite: :math:`\psi_2 = -\psi_1`, :math:`\cos\psi_1 = \rho/d`;
    * :math:`a_2` opposite, :math:`a_3 = R\cos(\psi - \theta)` equal: :math:`\psi_2 = 2\theta - \psi_1`,
      :math:`\cos(\psi_1 - \theta) = \rho/(b\cos\theta)`.

    So at most three crossings, each from a strict inequality (an equality is a tangency of
    two branches, not counted); two cases can give the same pair (where :math:`a_3 = \rho` at
    both), counted once.
    """
    b, d, h = m.b, m.d, m.h
    u = 2.0 * half / b
    v = (2.0 * half - d * u) / h
    theta = float(np.arctan2(h, d))
    centres, cosines = [float(np.arctan2(v, u)), 0.0, theta], [0.5 * np.hypot(u, v), 2.0, 2.0]
    if abs(d) > half:  # else |cos psi_1| = rho / |d| > 1: no crossing of this kind
        cosines[1] = half / d
    if abs(b * np.cos(theta)) > half:
        cosines[2] = half / (b * np.cos(theta))
    pairs = []
    for t, q in zip(centres, cosines, strict=True):
        pair = np.sort(np.mod([t + np.arccos(q), t - np.arccos(q)], 2.0 * np.pi)) if abs(q) < 1.0 else None
        # two cases give one pair where a_3 = rho at both (rho_3^2 = 0; e.g. d(b - d) = h^2)
        if pair is not None and not any(np.allclose(pair, p, rtol=0.0, atol=1e-9) for p in pairs):
            pairs.append(pair)
    return [(float(p), float(q)) for p, q in pairs]


TINY_LOOP = 1e-12  # a loop of S2 within this (of the drawing's size) of its self-crossing is no loop


def _loops_above_rounding(s2, pairs):
    r"""The self-crossings ``pairs`` of :math:`S_2` but those whose loop is below rounding.

    The loop of a self-crossing :math:`(\psi_1, \psi_2)` is the shorter piece of :math:`S_2`
    between them. Where it stays within ``TINY_LOOP`` of the drawing's size (the box of
    :math:`S_2`) from the crossing, its cells are below rounding (of area under
    :math:`10^{-24}` of the drawing, under ``RESOLUTION`` of :mod:`symmetric3rpr.cells`) and
    their vertices cannot be ordered: the crossing is dropped, as at the level where the loop
    shrinks to a point (e.g. the paper's example just below :math:`\beta_3 = 2`, where
    :math:`S_2` makes a loop of the size of :math:`2 - c` at the corner, around the cusp:
    :math:`\beta_3` as computed, :math:`2 - 4\times10^{-16}`, is taken as :math:`c = 2`).
    """
    if not pairs:
        return pairs
    box = s2.func(np.linspace(s2.lo, s2.hi, 181))
    size = float(np.hypot(*np.ptp(box, axis=0)))
    out = []
    for p, q in pairs:
        loop = s2.func(_loop_params(s2, p, q))
        if float(np.max(np.hypot(*(loop - loop[0]).T))) > TINY_LOOP * size:
            out.append((p, q))
    return out


def _loop_params(s2, p, q, n=65):
    """Parameters along the loop of the self-crossing (p, q) of S2: the shorter piece between them."""
    gap = float(np.mod(q - p, s2.period))
    start, length = (p, gap) if gap <= s2.period / 2 else (q, s2.period - gap)
    return start + length * np.linspace(0.0, 1.0, n)


def _on_s1(branches, psi):
    """The S1 branch (index, parameter) holding the angle ``psi`` of C, or None (rest of C)."""
    for i, br in enumerate(branches):
        if br.surface != "S1":
            continue
        x = br.lo + np.mod(psi - br.lo, np.pi)
        if br.closed:
            return i, float(wrap_into(br.lo, br.period, x))
        if x <= br.hi + PARAM_TOL:
            return i, float(min(x, br.hi))
        if x >= br.lo + np.pi - PARAM_TOL:
            return i, float(br.lo)
    return None


def _slice_vertices(m, c, branches, meets, closed=()):
    r"""Every vertex of a slice, exactly: where S1 meets S2, S2 crosses itself, S2 crosses C.

    * Arc ends and touching points (``meets``, where :math:`4r_\Gamma^2 = c`): the pose
      :math:`(\psi, r_\Gamma(\psi), 0)` is on :math:`S_2`, at the angle :math:`\psi` of
      :math:`S_2` if :math:`r_\Gamma > 0`, else :math:`\psi + \pi`.
    * Self-crossings of :math:`S_2`: closed form (:func:`_s2_self_crossings`).
    * :math:`S_2` crossing :math:`C` (:func:`_s2_c_crossings_along_c`), kept where :math:`C` is
      :math:`S_1` or is a branch (with ``by_labels``).

    Where a gap of :math:`S_1` is closed at a cusp (``closed``, :func:`_gaps_at_cusps`: the
    level taken as its bifurcation value), the self-crossings whose loop and the crossings
    with :math:`C` that lie within the radius of that cusp are dropped: at the bifurcation
    value they have shrunk to it.

    Returns
    -------
    links : list of ((b1, s1), (b2, s2))
    crossings : list of ((b1, s1), (b2, s2), point)
    """
    half = np.sqrt(c) / 2.0
    i2 = len(branches) - 1
    s2 = branches[i2]

    def on_s2(psi):
        psi = np.asarray(psi, dtype=float)
        return wrap_into(s2.lo, s2.period, np.where(critical_r(m, psi) > 0, psi, psi + np.pi))

    links = [((b1, s), (i2, float(on_s2(psi)))) for b1, s, psi in meets]
    crossings = []

    def shrunk(points):  # within the radius of a closed cusp: gone at the bifurcation value
        return any(np.max(np.hypot(*(points - at).T)) <= radius for _, at, radius in closed)

    for p, q in _loops_above_rounding(s2, _s2_self_crossings(m, half)):
        p, q = wrap_into(s2.lo, s2.period, [p, q])
        if closed and shrunk(s2.func(_loop_params(s2, p, q))):
            continue
        crossings.append(((i2, float(p)), (i2, float(q)), s2.func(np.array([p]))[0]))
    for x, psi_c, point in zip(*_s2_c_crossings_along_c(m, c, s2, meets), strict=True):
        on = _on_s1(branches[:i2], psi_c)
        if on is not None and not (closed and shrunk(point[None])):
            crossings.append((on, (i2, float(x)), point))
    return links, crossings


def _s2_c_crossings_along_c(m, c, s2, meets):
    r"""Where :math:`S_2` of a slice crosses :math:`C`, found along :math:`C`: S2 and C parameters, points.

    As in a section (:func:`_s2_c_crossings_section`): :math:`C(\psi_c)` is on :math:`S_2` iff
    the simple root :math:`(\psi_s, r_s)` of (9) there (:func:`third_root`) has
    :math:`4r_s^2 = c`; the zeros of :math:`F(\psi_c) = 4r_s^2 - c` over the period of
    :math:`C` (:func:`_periodic_zeros`), away from the arc ends (where the double root has
    :math:`4r_\Gamma^2 = c` instead). :math:`F` keeps its digits where the discriminant of (9)
    along :math:`S_2` has lost them (small slices: the discriminant is a quartic in the small
    :math:`\delta`). The parameter on :math:`S_2` is :math:`\psi_s` if :math:`r_s > 0`, else
    :math:`\psi_s + \pi`.
    """

    zeros, psi_s, r_s, delta = _simple_root_on_s2(m, lambda delta: c, meets)
    on_s2 = wrap_into(s2.lo, s2.period, np.where(r_s > 0, psi_s, psi_s + np.pi))
    return on_s2, zeros, c + 4.0 * delta


# ------------------------------------------------------------------ the boundary of the joint space
def _clip(polygon, half_planes):
    """A convex polygon (counterclockwise) clipped by half-planes ``a . p + c >= 0`` (Sutherland-Hodgman)."""
    for a, c in half_planes:
        a = np.asarray(a, dtype=float)
        value = polygon @ a + c
        out = []
        for i in range(len(polygon)):
            p, q, fp, fq = polygon[i - 1], polygon[i], value[i - 1], value[i]
            if (fp >= 0) != (fq >= 0):  # the edge crosses the line: its point there
                out.append(p + (q - p) * (fp / (fp - fq)))
            if fq >= 0:
                out.append(q)
        polygon = np.array(out) if out else np.empty((0, 2))
        if len(polygon) < 3:
            return np.empty((0, 2))
    return polygon


def _segment(p, q):
    def func(u):
        u = np.asarray(u, dtype=float)
        return p + u[..., None] * (q - p)

    def precise(u):  # the same point in mpmath
        u = mpmath.mpf(u)
        return tuple(
            mpmath.mpf(float(a)) + u * (mpmath.mpf(float(z)) - mpmath.mpf(float(a)))
            for a, z in zip(p, q, strict=True)
        )

    func.precise = precise
    return func


def _near_zero_extrema(dist, f, s, period, big, change):
    """The zeros that :func:`_line_meets` finds at local minima of ``|f|`` without a sign change.

    ``s``: the samples (increasing, over ``period``). The extremum is searched between the
    sample's neighbours, where the sign is the sample's. One within rounding of 0 is a tangency
    (one zero); one past 0 is a pair of zeros, each bisected between the extremum and a
    neighbour. Returns the lists of zeros and of their lines.
    """
    before = np.concatenate([[s[-1] - period], s[:-1]])  # each sample's neighbours
    after = np.concatenate([s[1:], [s[0] + period]])
    zeros, lines = [], []
    size_f = np.abs(f)
    is_min = (size_f <= np.roll(size_f, 1, axis=1)) & (size_f <= np.roll(size_f, -1, axis=1))
    is_min &= (size_f <= 1e-2 * big[:, None]) & ~change & ~np.roll(change, 1, axis=1)
    jm, im = np.nonzero(is_min)
    if jm.size:
        sign = np.where(f[jm, im] > 0, 1.0, -1.0)
        left, right = before[im], after[im]
        lo, hi = left, right
        frac = np.linspace(0.0, 1.0, _EXTREMUM_GRID + 2)
        rows, line_of = np.arange(jm.size), np.repeat(jm, frac.size)
        for _ in range(5):  # a grid search on sign * distance (to 3e-8 of the step), one call a round
            grid = lo[:, None] + (hi - lo)[:, None] * frac[None, :]
            values = sign[:, None] * dist(grid.ravel(), line_of).reshape(grid.shape)
            k = np.clip(np.argmin(np.where(np.isnan(values), np.inf, values), axis=1), 1, _EXTREMUM_GRID)
            lo, hi = grid[rows, k - 1], grid[rows, k + 1]
        ext = 0.5 * (lo + hi)
        value = dist(ext, jm)
        touch = np.abs(value) <= 1e-12 * big[jm]
        zeros.append(ext[touch])
        lines.append(jm[touch])
        past = ~touch & (sign * value < 0)
        if past.any():
            jp, ep, sp, lp, rp = jm[past], ext[past], sign[past], left[past], right[past]
            left = _bisect_boundary(lambda x: dist(x, jp), np.where(sp > 0, ep, lp), np.where(sp > 0, lp, ep))
            right = _bisect_boundary(
                lambda x: dist(x, jp), np.where(sp > 0, ep, rp), np.where(sp > 0, rp, ep)
            )
            zeros += [left, right]
            lines += [jp, jp]
    return zeros, lines


def _line_samples(branch, tips, n):
    r"""The parameters at which :func:`_line_meets` samples a closed branch against segments with ends ``tips``.

    ``n`` a period, the branch's knots with the middles between them (where its features are),
    and each step with an end within the segments' box widened by its diagonal 64 times finer
    (where the curve is much larger than the segments).
    """
    s = branch.lo + branch.period / n * np.arange(n)
    if branch.knots:
        knots = np.unique(wrap_into(branch.lo, branch.period, np.asarray(branch.knots, dtype=float)))
        middles = 0.5 * (knots + np.append(knots[1:], knots[0] + branch.period))
        s = np.unique(np.concatenate([s, knots, wrap_into(branch.lo, branch.period, middles)]))
    lo_box, hi_box = tips.min(axis=0), tips.max(axis=0)
    pts = branch.func(s)
    near = np.max(np.maximum(lo_box - pts, pts - hi_box), axis=1) <= float(np.hypot(*(hi_box - lo_box)))
    if near.any() and not near.all():
        nxt = np.append(s[1:], s[0] + branch.period)
        idx = np.flatnonzero(near | np.roll(near, 1))
        extra = (s[idx, None] + (nxt[idx] - s[idx])[:, None] * (np.arange(1, 64) / 64)[None, :]).ravel()
        s = np.unique(np.concatenate([s, wrap_into(branch.lo, branch.period, extra)]))
    return s


def _line_meets(branch, b, segments, size, n=720, ends=False, apart=1e-9, refine=None):
    r"""Where a closed branch meets the segments ``(e, p, q)`` (edges of the domain): crossings.

    The zeros of the signed distance from the branch to each line through ``p`` and ``q``,
    all lines at once: sampled at ``n`` points per period and at the branch's knots (cusps, arc
    ends, touching points) with the middles between them (in a thin triangle :math:`C` crosses a
    section's line three times within one of the ``n`` steps next to the arcs of :math:`S_1`),
    every sign change bisected to
    rounding (:func:`_bisect_boundary`), and every local minimum of the distance's size
    within a hundredth of its largest value located by a grid search (:func:`_near_zero_extrema`), where an
    extremum within rounding of 0 (:math:`10^{-12}` of the largest value) is a tangency, a
    vertex of both (:math:`S_2` touches every line :math:`\rho_i^2 = 0`, on which
    :math:`\rho_i^2 = 4(r - a_i)^2` is a square), and one past 0 a pair of zeros between two
    samples (each bisected). Two zeros of one line within :math:`10^{-5}` of the period with
    the curve within rounding of the line between them are a tangency within rounding: one
    vertex at their middle. A curve that comes farther past the line crosses it twice: e.g.
    :math:`C` in a small slice, which reaches :math:`\rho_2^2 = c` at :math:`\psi = \pi/2`
    (where :math:`r_\Gamma = 0`) from outside the quadrant (:math:`b(2d - b) < 0`), within
    :math:`10^{-5}` of the period. Kept where they fall strictly inside the segment, past
    ``apart`` of its length from its ends (with ``ends``, also at its ends, within
    :math:`10^{-9}` of its length: a curve through a corner). With ``refine``
    (:func:`s2_touches`), each zero ``x`` of the ``j``-th segment's line is moved to
    ``refine(b, x, j)``, and dropped where that is None. The steps with an end within the
    segments' box widened by its diagonal are sampled 64 times finer (:func:`_line_samples`; where the curve is much
    larger than the segments, as :math:`C` about a thin triangle's section: it crossed the line
    :math:`\rho_3^2 = 0` twice, once off the segment, within one of the 720 steps, and the
    crossing on it was missed).
    """
    start = np.array([p for _, p, _ in segments])
    d = np.array([q - p for _, p, q in segments])
    length = np.hypot(d[:, 0], d[:, 1])
    s = _line_samples(branch, np.concatenate([start, start + d]), n)

    def dist(x, j):
        pts = branch.func(x) - start[j]
        return (d[j, 0] * pts[..., 1] - d[j, 1] * pts[..., 0]) / length[j]

    pts = branch.func(s)
    f = (
        d[:, 0, None] * (pts[None, :, 1] - start[:, 1, None])
        - d[:, 1, None] * (pts[None, :, 0] - start[:, 0, None])
    ) / length[:, None]
    big = np.maximum(np.max(np.abs(f), axis=1), 1e-300)
    pos = f > 0
    change = pos != np.roll(pos, -1, axis=1)
    jj, ii = np.nonzero(change)
    s_next = np.append(s[1:], s[0] + branch.period)[ii]
    zeros = (
        [
            _bisect_boundary(
                lambda x: dist(x, jj),
                np.where(pos[jj, ii], s_next, s[ii]),
                np.where(pos[jj, ii], s[ii], s_next),
            )
        ]
        if jj.size
        else []
    )
    lines = [jj]
    more_zeros, more_lines = _near_zero_extrema(dist, f, s, branch.period, big, change)
    zeros += more_zeros
    lines += more_lines
    if not zeros:
        return []
    zeros, lines = np.concatenate(zeros), np.concatenate(lines)
    out = []
    for j, (e, p, q) in enumerate(segments):
        z = np.sort(wrap_into(branch.lo, branch.period, zeros[lines == j]))

        def flat(x0, x1, j=j):  # a pair within 1e-5 of the period, the curve within rounding between
            if x1 - x0 > 1e-5 * branch.period:
                return False
            return abs(float(dist(np.array([0.5 * (x0 + x1)]), np.array([j]))[0])) <= 1e-12 * big[j]

        merged = []
        for x in z:  # a tangency within rounding: one vertex
            if merged and flat(merged[-1][-1], x):
                merged[-1].append(x)
            else:
                merged.append([x])
        if len(merged) > 1 and flat(merged[-1][-1], merged[0][0] + branch.period):
            merged[0] = [x - branch.period for x in merged.pop()] + merged[0]
        for group in merged:
            x = float(wrap_into(branch.lo, branch.period, 0.5 * (group[0] + group[-1])))
            if refine is not None:  # a touching point located by a simple zero (s2_touches)
                x = refine(b, x, j)
                if x is None:  # the curve within rounding of the line, not on it
                    continue
                x = float(wrap_into(branch.lo, branch.period, x))
            point = branch.func(np.array([x]))[0]
            u = float(np.dot(point - p, q - p) / (length[j] * length[j]))
            if apart < u < 1.0 - apart or (ends and -1e-9 <= u <= 1.0 + 1e-9):
                out.append(((b, x), (e, min(max(u, 0.0), 1.0)), point))
    return out


def _ends_on_lines(branches, segments, tol):
    r"""The ends of the open branches within ``tol`` of a segment ``(e, p, q)``, as meets with it.

    E.g. the arcs of :math:`S_1` of the example's section :math:`\nu = 4`, which end at the
    corners of the triangle on the edge :math:`\rho_1^2 = 0` (their poses have :math:`r = 0`,
    on the part of :math:`S_2` that runs along the edge, :func:`_s2_along_the_edge`): the end
    is a vertex of the boundary.
    """
    out = []
    for b, br in enumerate(branches):
        if br.closed:
            continue
        for x in (br.lo, br.hi):
            point = br.func(np.array([x]))[0]
            for e, p, q in segments:
                d = q - p
                u = float(np.dot(point - p, d) / np.dot(d, d))
                gap = abs(d[0] * (point[1] - p[1]) - d[1] * (point[0] - p[0])) / float(np.hypot(*d))
                if gap <= tol and -1e-9 <= u <= 1.0 + 1e-9:
                    out.append(((b, float(x)), (e, min(max(u, 0.0), 1.0)), point))
    return out


def with_domain(branches, exact, half_planes, fallback, by_point=False, join=None, refine=None):
    r"""The curves with the boundary of the window's part of the joint space added as branches.

    The window is the box around the curves (a coarse sampling; ``fallback`` points if there
    are none) widened by a tenth of its larger side on each side, then clipped by the
    half-planes :math:`\rho_i^2 \ge 0` (``half_planes``, affine in the plane): a convex
    polygon, counterclockwise. It is clipped twice, the second time in its own box (widened by
    :math:`10^{-9}`), so that its corners carry the rounding of its own size: with the labels'
    cuts a section's triangle can be :math:`10^{-8}` of the box around the whole of :math:`C`,
    and corners clipped from that box lay off their lines by more than :math:`S_2` from the
    lines it touches (the touching points were missed, and cells on either side joined:
    tests/test_cells.py::test_sections_of_thin_triangles_touch_their_lines). Each of its edges is an open branch (parameter in [0, 1]),
    ``"boundary"`` where it lies on a line :math:`\rho_i^2 = 0`, else ``"window"``; its
    corners link consecutive edges. The closed curves meet only the boundary (the window is
    wider than they are): where :math:`C` leaves the joint space (its part with no real
    :math:`g`; :math:`S_1` and :math:`S_2` are images of real poses, :math:`\rho_i^2 \ge 0`
    on them) and where :math:`S_2` touches a line (:func:`_line_meets`).

    ``join``: ``(tol, same, apart)``, the meets within ``tol`` of each other and within ``same``
    of their curve's period are one vertex (:func:`_joined`), and a meet is kept within
    ``apart`` (of the edge's length) of an end of its edge (:func:`_line_meets`); by default
    :math:`10^{-7}` of the window's size, :math:`10^{-7}` and :math:`10^{-9}`. The window's size
    is the box's diagonal, or the polygon's where the lines cut the box to under :math:`10^{-3}`
    of it (a thin triangle's section with the whole of :math:`C`, about :math:`10^{-8}` of it:
    :math:`10^{-7}` of the box was more than the triangle). ``refine``: a
    function ``(b, x, i) -> x`` (:func:`s2_touches`) moving a meet of branch ``b`` at ``x``
    with the line of half-plane ``i`` onto the curve's touching point there, or None where there
    is none (the curve within rounding of the line, not on it).

    Returns
    -------
    branches : list of Branch, the curves then the polygon's edges
    exact : (links, crossings), with the corners and the meets added
    polygon : ndarray (n, 2)
    """
    pts = [br.func(np.linspace(br.lo, br.hi, 721)) for br in branches]
    pts = np.concatenate(pts) if pts else np.asarray(fallback, dtype=float)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    margin = 0.1 * max(float(np.max(hi - lo)), 1e-3 * float(np.max(np.abs(pts))))  # to the drawing's scale
    lo, hi = lo - margin, hi + margin
    box = np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]])
    polygon = _clip(box, half_planes)
    size = float(np.hypot(*(hi - lo)))
    # clipped again in its own box, so that its corners carry the rounding of its own size, not
    # the box's: a section's triangle can be 1e-8 of the box around the whole of C, and its
    # corners, clipped from that box, were off its lines by more than S2 from the lines it touches
    # (that box widened by 1e-9 of its size, so that no corner of the polygon is one of its own)
    if len(polygon):
        lo, hi = polygon.min(axis=0), polygon.max(axis=0)
        lo, hi = lo - 1e-9 * float(np.hypot(*(hi - lo))), hi + 1e-9 * float(np.hypot(*(hi - lo)))
        polygon = _clip(
            np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]]), half_planes
        )
    # the window's size: the box's, or the polygon's where the lines cut the box to under 1e-3 of
    # it (the whole of C drawn about a thin triangle's section: 1e-8 of C, where 1e-7 of the box
    # was larger than the triangle)
    own = float(np.hypot(*(hi - lo)))
    if own < 1e-3 * size:
        size = own
    # meets within tol of each other (and within same of their curve's period) are one vertex:
    # 1e-7 of the window's size, or as given (next to the edge level, cells module docstring)
    tol, same, apart = (1e-7 * size, 1e-7, 1e-9) if join is None else join
    n = len(branches)
    links, crossings, meets, segments, lines = list(exact[0]), list(exact[1]), [], [], []
    out = list(branches)
    for i in range(len(polygon)):
        p, q = polygon[i], polygon[(i + 1) % len(polygon)]
        line = next(  # the half-plane whose line the edge lies on, if any
            (
                j
                for j, (a, c) in enumerate(half_planes)
                if max(abs(p @ np.asarray(a) + c), abs(q @ np.asarray(a) + c))
                <= 1e-12 * size * (1.0 + np.hypot(*a))
            ),
            None,
        )
        on_line = line is not None
        out.append(Branch("boundary" if on_line else "window", _segment(p, q), 0.0, 1.0, False, (0.0, 1.0)))
        links.append(((n + i, 1.0), (n + (i + 1) % len(polygon), 0.0)))
        if on_line:
            segments.append((n + i, p, q))
            lines.append(line)
    for b, br in enumerate(branches):
        if br.closed and segments:
            meets += _line_meets(
                br,
                b,
                segments,
                size,
                ends=by_point,
                apart=min(apart, 1e-2 * same),
                refine=None if refine is None else (lambda b, x, j: refine(b, x, lines[j])),
            )
    if by_point and segments:
        meets += _ends_on_lines(branches, segments, tol)
    links, crossings = _joined(branches, links, crossings, meets, tol, by_point, out[n:], same)
    return out, (links, crossings), polygon


def chart_domain(branches, exact, k, join, refine):
    r"""The curves of :func:`edge_chart` with the triangle's edges added as branches (as :func:`with_domain`).

    The domain is the whole triangle :math:`X, Y \ge 0`, :math:`X + Y \le k` of the chart
    :math:`(X, Y) = (\rho_3^2, \rho_1^2)` (the window holds it next to the edge level), corners
    :math:`(0, 0)`, :math:`(k, 0)`, :math:`(0, k)` counterclockwise; its edges lie on the lines
    :math:`\rho_1^2, \rho_2^2, \rho_3^2 = 0` in that order (``refine``'s index, :func:`s2_touches`),
    all ``"boundary"``. The meets of the closed curves with them as in :func:`with_domain`
    (:func:`_line_meets`, joined by :func:`_joined`), ``join`` its ``(tol, same, apart)``.

    Returns
    -------
    branches, exact, polygon : as :func:`with_domain`
    """
    tol, same, apart = join
    polygon = np.array([[0.0, 0.0], [k, 0.0], [0.0, k]])
    n = len(branches)
    links, crossings = list(exact[0]), list(exact[1])
    edges, segments = [], []
    for i in range(3):
        p, q = polygon[i], polygon[(i + 1) % 3]
        edges.append(Branch("boundary", _segment(p, q), 0.0, 1.0, False, (0.0, 1.0)))
        links.append(((n + i, 1.0), (n + (i + 1) % 3, 0.0)))
        segments.append((n + i, p, q))
    meets = []
    for b, br in enumerate(branches):
        if br.closed:
            meets += _line_meets(
                br, b, segments, float(np.hypot(k, k)), apart=min(apart, 1e-2 * same), refine=refine
            )
    links, crossings = _joined(branches, links, crossings, meets, tol, False, edges, same)
    return list(branches) + edges, (links, crossings), polygon


def _joined(branches, links, crossings, meets, tol, by_point=False, domain=(), same_point=1e-7):
    r"""The meets of the curves with the boundary added to the vertices, one vertex per point.

    A meet within ``tol`` of a vertex already there, at the same point of its curve (within
    :math:`10^{-7}` of the curve's period: a touching point is located to about the square
    root of the rounding), joins it, with the branches it does not already hold: e.g. where
    :math:`S_2` crosses itself on a line :math:`\rho_i^2 = 0`, as when :math:`d(b - d) = h^2`
    (both branches touch the line there), or a meet found twice. Meets of other points of the
    curves stay apart however near: next to a bifurcation value a cusp of :math:`C` often
    lies within :math:`10^{-8}` of the drawing from a line (two crossings of :math:`C` with
    the line, and :math:`S_2` touching it between them), or :math:`S_2` touches both lines
    near the corner. With ``by_point``, a meet within ``tol`` of a vertex joins it whatever
    its point on the curve: a cluster of such points is one vertex (:mod:`symmetric3rpr.cells`
    tries it where the first way fails its checks: e.g. an arc end of :math:`S_1`, a crossing
    of :math:`C` with a line and a touching point of :math:`S_2` on it within
    :math:`5\times10^{-8}` of the drawing, next to a corner of a section); the corners of the
    polygon (the links of its edges, ``domain``) are then vertices that a meet joins too (a
    curve through a corner, as :math:`C` and the ends of :math:`S_1` in the example's section
    :math:`\nu = 4`).

    Returns
    -------
    links, crossings : in the format of :func:`symmetric3rpr._arrangement.arrangement`
    """
    vertices = [[cr[2], [cr[0], cr[1], *cr[3:]]] for cr in crossings]
    kept = []
    for lk in links:
        if lk[0][0] >= len(branches) and lk[1][0] >= len(branches):  # a corner of the window
            if by_point:  # a vertex that a curve through the corner joins
                (e, u), _ = lk
                vertices.append([domain[e - len(branches)].func(np.array([u]))[0], list(lk)])
            else:
                kept.append(lk)
        else:
            (b, s), _ = lk
            vertices.append([branches[b].func(np.array([s]))[0], list(lk)])

    def same(w, b, s):  # the point of parameter s of branch b
        if w[0] != b:
            return False
        gap = abs(w[1] - s)
        if branches[b].closed:
            gap = abs(np.mod(gap + branches[b].period / 2, branches[b].period) - branches[b].period / 2)
        return gap <= same_point * branches[b].period

    for (b, s), (e, u), point in meets:
        near = next(
            (
                v
                for v in vertices
                if np.hypot(*(v[0] - point)) <= tol and (by_point or any(same(w, b, s) for w in v[1]))
            ),
            None,
        )
        if near is None:
            vertices.append([point, [(b, s), (e, u)]])
            continue
        held = {w[0] for w in near[1]}
        near[1] += [w for w in ((b, s), (e, u)) if w[0] not in held]
    return kept, [(ws[0], ws[1], point, *ws[2:]) for point, ws in vertices]
