"""Tests of symmetric3rpr._cell_curves: the curves of a slice or section and their exact vertices.

Every vertex lies on both of its curves; the vertices are compared with an independent
search (dense polylines of the branches and Newton's method), and the roots of the cubic (9)
deflated by a known root with numpy.roots.
"""

from dataclasses import replace

import mpmath
import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from symmetric3rpr import Manipulator
from symmetric3rpr._cell_curves import (
    _s2_spread,
    edge_chart,
    other_roots,
    section_curves,
    section_s2,
    slice_curves,
    third_root,
)
from symmetric3rpr.cells import section_cells
from symmetric3rpr.surfaces import lowest_nu, s2_section_r

from .conftest import fewer_examples, geometries
from .kinematics_support import paper_cubic
from .test_cells import _check_cells, _section_joint


def _cubic_roots(m, delta, double=False):
    """Independent: the real roots (psi, r) of (9) at delta, by numpy.roots, r from (7)-(8).

    With ``double``, a complex pair within 1e-3 of the real axis counts (a double root is
    computed to about the square root of the rounding, as a pair).
    """
    b, d, h = m.b, m.d, m.h
    d2, d3 = delta
    coeffs = paper_cubic(b, d, h, d2, d3)
    roots = np.roots(coeffs)
    psi = np.arctan(roots[np.abs(roots.imag) <= (1e-3 if double else 1e-6) * (1 + np.abs(roots))].real)
    if abs(coeffs[0]) < 1e-14 * max(map(abs, coeffs)):  # degree drop: psi = pi/2 is a root
        psi = np.append(psi, np.pi / 2)
    a2, a3 = b * np.cos(psi), d * np.cos(psi) + h * np.sin(psi)
    return psi, (a2 * (a2 * a2 - d2) + a3 * (a3 * a3 - d3)) / (2 * (a2 * a2 + a3 * a3))


def _on_s2_residuals(m, k, point, double=False):
    """|4 r^2 - rho1^2| / nu of the real roots of (9) at a point of the section, ascending."""
    _, r = _cubic_roots(m, point, double)
    rho1_sq = (k - 4 * (point[0] + point[1])) / 3
    return np.sort(np.abs(4 * r * r - rho1_sq)) / k


def _curve_size(branches):
    pts = np.concatenate([br.func(np.linspace(br.lo, br.hi, 400)) for br in branches])
    return float(np.hypot(*np.ptp(pts, axis=0)))


def _crossing_angle(branches, first, second, step=1e-6):
    """The angle (rad, in [0, pi/2]) between two branches at their parameters."""
    (b1, s1), (b2, s2) = first, second
    t1 = branches[b1].func(np.array([s1 + step]))[0] - branches[b1].func(np.array([s1 - step]))[0]
    t2 = branches[b2].func(np.array([s2 + step]))[0] - branches[b2].func(np.array([s2 - step]))[0]
    return float(np.arcsin(min(1.0, abs(t1[0] * t2[1] - t1[1] * t2[0]) / (np.hypot(*t1) * np.hypot(*t2)))))


def _check_section_vertices(m, k, by_labels):
    """Every vertex on both of its curves (by both branch functions and by numpy.roots of (9))."""
    branches, (links, crossings) = section_curves(m, k, by_labels)
    if not branches:
        return branches, links, crossings
    size = _curve_size(branches)
    # the deltas are differences of terms of the size of (b + |d| + |h|)^2: their rounding is
    # the floor in a small section
    floor = 1e-13 * (m.b + abs(m.d) + abs(m.h)) ** 2
    for (b1, s1), (b2, s2) in links:
        assert branches[b1].surface == "S1" and branches[b2].surface == "S2"
        p, q = branches[b1].func(np.array([s1]))[0], branches[b2].func(np.array([s2]))[0]
        assert np.hypot(*(p - q)) <= 1e-11 * size + floor
        # a double root of (9) (numpy.roots has it to about sqrt(rounding)) with g = 0
        assert _on_s2_residuals(m, k, p, double=True)[0] < 1e-6
    for (b1, s1), (b2, s2), point in crossings:
        # a tangency (the arcs at an angle below 1e-6) is located to about sqrt(rounding)
        tol = 1e-11 if _crossing_angle(branches, (b1, s1), (b2, s2)) > 1e-6 else 1e-7
        for b, s in ((b1, s1), (b2, s2)):
            assert np.hypot(*(branches[b].func(np.array([s]))[0] - point)) <= tol * size + floor
        assert branches[b2].surface == "S2"
        res = _on_s2_residuals(m, k, point)
        # a self-crossing of S2: two distinct roots of (9) with g = 0; S2 x C: one
        assert np.all(res[: 2 if branches[b1].surface == "S2" else 1] < 1e-9)
        if branches[b1].surface == "S1":  # on C: a double root of (9)
            tangents = np.tan(_cubic_roots(m, point)[0])
            assert len(tangents) >= 2 and np.min(np.abs(np.diff(np.sort(tangents)))) < 1e-5 * (
                1 + np.max(np.abs(tangents))
            )
    return branches, links, crossings


def _about(branches, ends, steps=1.5):
    """The two branches of a crossing restricted to ``steps`` of _polyline_crossings' parameter steps
    about its parameters (within an open branch's range), as branches of their own."""
    out = []
    for b, s in ends:
        br = branches[b]
        half = steps * br.period / 1500
        lo, hi = s - half, s + half
        if not br.closed:
            lo, hi = max(lo, br.lo), min(hi, br.hi)
        out.append(replace(br, lo=lo, hi=hi, closed=False))
    return out


def _fold(m):
    """How far a closed loop r = mid +- sqrt(w) of S2 may fold back at its turning points: w is
    rounded at the size of the deltas' terms, (b + |d| + |h|)^2, and r moves by its square root."""
    return float(np.sqrt(np.finfo(float).eps)) * (m.b + abs(m.d) + abs(m.h)) ** 2


def _retraces(br, x, y, fold, samples=64):
    """Whether a branch between its parameters x and y (the short way round a closed one) stays
    within ``fold`` of its point at x: a fold back over itself, not a loop with a crossing."""
    if br.closed:
        y = x + (y - x + br.period / 2) % br.period - br.period / 2
    along = br.func(np.linspace(x, y, samples))
    return bool(np.max(np.hypot(*(along - along[0]).T)) <= fold)


def _polyline_crossings(branches, n=1500, fold=0.0):
    """Independent: crossings of dense polylines of the branches, refined by Newton's method.

    A self-crossing of a branch where the branch between its two parameters stays within
    ``fold`` of the point (:func:`_fold`: at a turning point of S2's parameter, where
    r = mid +- sqrt(w) with w at rounding, the computed curve folds back on itself) is dropped."""
    polys = []
    for b, br in enumerate(branches):
        s = np.linspace(br.lo, br.hi, n + 1)
        polys.append((b, s, br.func(s)))
    found = []
    for i, (bi, si, pi) in enumerate(polys):
        for bj, sj, pj in polys[i:]:
            P, dP = pi[:-1], np.diff(pi, axis=0)
            Q, dQ = pj[:-1], np.diff(pj, axis=0)
            w = Q[None] - P[:, None]
            den = dP[:, None, 0] * dQ[None, :, 1] - dP[:, None, 1] * dQ[None, :, 0]
            with np.errstate(invalid="ignore", divide="ignore"):
                t = (w[..., 0] * dQ[None, :, 1] - w[..., 1] * dQ[None, :, 0]) / den
                u = (w[..., 0] * dP[:, None, 1] - w[..., 1] * dP[:, None, 0]) / den
            hit = (t >= 0) & (t < 1) & (u >= 0) & (u < 1)
            if bi == bj:
                gap = np.abs(np.arange(n)[:, None] - np.arange(n)[None, :])
                hit &= (gap > 1) & (gap < n - 1) & (np.arange(n)[:, None] < np.arange(n)[None, :])
            for a, c in zip(*np.nonzero(hit), strict=True):
                found.append(
                    (bi, si[a] + t[a, c] * (si[a + 1] - si[a]), bj, sj[c] + u[a, c] * (sj[c + 1] - sj[c]))
                )
    out = []
    for bi, x, bj, y in found:  # Newton on f_i(x) = f_j(y)
        fi, fj = branches[bi].func, branches[bj].func
        for _ in range(30):
            F = fi(np.array([x]))[0] - fj(np.array([y]))[0]
            da = (fi(np.array([x + 1e-7]))[0] - fi(np.array([x - 1e-7]))[0]) / 2e-7
            db = (fj(np.array([y + 1e-7]))[0] - fj(np.array([y - 1e-7]))[0]) / 2e-7
            step = np.linalg.lstsq(np.stack([da, -db], axis=1), -F, rcond=None)[0]
            x, y = x + step[0], y + step[1]
        size = 1.0 + float(np.max(np.abs(fi(np.array([x]))[0])))
        converged = np.hypot(*(fi(np.array([x]))[0] - fj(np.array([y]))[0])) < 1e-12 * size
        # on an open branch (an arc of S1), Newton may have left it for the rest of C
        within = all(br.closed or br.lo <= z <= br.hi for br, z in ((branches[bi], x), (branches[bj], y)))
        folded = bi == bj and fold > 0 and _retraces(branches[bi], x, y, fold)
        if converged and within and not folded:
            out.append(fi(np.array([x]))[0])
    return np.array(out).reshape(-1, 2)


def _far_from(points, others, tol):
    if len(others) == 0:
        return np.ones(len(points), dtype=bool)
    return np.min(np.hypot(*(points[:, None] - others[None]).transpose(2, 0, 1)), axis=1) > tol


@settings(max_examples=12)
@given(geometries(), st.floats(-4.0, np.log10(49.0)), st.booleans())
# a thorough run's case: S2 a loop 2.8e-5 across, folded back by 4e-9 at its turning points
@example(Manipulator(1.0, -1.0, 0.0625), -4.0, False)
def test_section_vertices_on_both_curves_and_against_polylines(m, u, by_labels):
    """The exact vertices of a section (cells._section_vertices): each lies on both of its
    curves (both branch functions at its two parameters, and numpy.roots of (9) at its point),
    and they are the crossings of dense polylines of the curves refined by Newton's method."""
    k = lowest_nu(m) * (1 + 10**u)
    branches, links, crossings = _check_section_vertices(m, k, by_labels)
    if not branches:
        return
    size = _curve_size(branches)
    exact = np.array([p for *_, p in crossings]).reshape(-1, 2)
    ends = np.array([branches[b].func(np.array([s]))[0] for (b, s), _ in links]).reshape(-1, 2)
    newton = _polyline_crossings(branches, fold=_fold(m))
    # at the arc ends S1 and S2 are tangent: their polylines may cross near there or not
    s2_size = _curve_size([br for br in branches if br.surface == "S2"])
    newton = newton[_far_from(newton, ends, 1e-3 * s2_size)]
    # and an arc of S1 shorter than 1e-3 rad (its ends about to merge in a touching point) is
    # within rounding of S2 all along: the polylines cross where the curves do not
    tiny = [br for br in branches if not br.closed and br.period < 1e-3]
    for br in tiny:
        along = br.func(np.linspace(br.lo, br.hi, 400))
        step = float(np.max(np.hypot(*np.diff(along, axis=0).T)))
        newton = newton[_far_from(newton, along, step + 1e-3 * s2_size)]
    assert not np.any(_far_from(newton, exact, 1e-6 * size))
    # a crossing the polylines miss (their chords' sag reorders two arcs at a small angle, as in
    # the next test) is found by polylines 100 times finer about it, unless it is a touching point
    for (first, second, point), missed in zip(crossings, _far_from(exact, newton, 1e-6 * size), strict=True):
        if missed and _crossing_angle(branches, first, second) > 1e-6:
            local = _polyline_crossings(_about(branches, (first, second)), n=300, fold=_fold(m))
            assert not _far_from(point[None], local, 1e-6 * size)[0]


def test_section_vertex_at_a_small_angle():
    """b = 2d: S2 crosses itself at 0.005 rad, where the polylines of section_cells missed it
    (the Newton pipeline before the exact vertices); the two arcs do cross there."""
    m = Manipulator(1.3519072676068198, 0.6759536338034099, -1.5942683247636193)
    k = 3.655356730085827
    branches, links, crossings = _check_section_vertices(m, k, False)
    selfs = [c for c in crossings if branches[c[0][0]].surface == branches[c[1][0]].surface == "S2"]
    assert len(selfs) == 1 and len(links) == 2
    (b1, s1), (b2, s2), point = selfs[0]
    f1, f2 = branches[b1].func, branches[b2].func
    tangent = f2(np.array([s2 + 1e-3]))[0] - f2(np.array([s2 - 1e-3]))[0]
    side = [
        np.cross(np.append(tangent, 0.0), np.append(f1(np.array([s1 + e]))[0] - point, 0.0))[2]
        for e in (-1e-3, 1e-3)
    ]
    assert side[0] * side[1] < 0  # the first arc passes from one side of the second to the other
    assert 1e-3 < _crossing_angle(branches, (b1, s1), (b2, s2)) < 1e-2
    _check_cells(m, section_cells(m, k, by_labels=False), _section_joint(k), raster=60, by_labels=False)


@settings(max_examples=20)
@given(geometries(), st.floats(-4.0, np.log10(49.0)), st.floats(0, 1))
def test_s2_locator_round_trip(m, u, x):
    """The parameter of a pose (psi, r, 0) of S2 (cells._s2_locator), from the pose and from its
    other name (psi + pi, -r, 0): the branch evaluated there is the point of the pose, to the
    square root of rounding (at the turning points of a loop r = mid +- sqrt(w) with w = 0,
    and a rounding of psi moves r by its square root)."""
    k = lowest_nu(m) * (1 + 10**u)
    branches, poses, locate = section_s2(m, k)
    for br, pose in zip(branches, poses, strict=True):
        s = br.lo + br.period * np.array([x, (x + 0.37) % 1.0, (x + 0.71) % 1.0])
        psi, r = pose(s)
        point = br.func(s)
        for p, q in ((psi, r), (psi + np.pi, -r), (psi - 3 * np.pi, -r)):
            j, t = locate(p, q)
            got = np.array([branches[jj].func(np.array([tt]))[0] for jj, tt in zip(j, t, strict=True)])
            assert np.allclose(got, point, rtol=0, atol=1e-7 * (1 + np.max(np.abs(point))))


@settings(max_examples=20)
@given(geometries(), st.floats(-np.pi / 2, np.pi / 2), st.floats(-2.0, 2.0))
def test_deflated_roots_against_numpy_roots(m, psi, r):
    """cells.other_roots (the cubic (9) deflated by a known root) and cells.third_root (the
    simple root at a point of C) against the roots of (9) by numpy.roots."""
    delta = m.deltas(psi, r)
    want_psi, want_r = _cubic_roots(m, delta)
    psi_pm, r_pm, _, disc = other_roots(m, np.array([psi]), np.array([r]))
    if len(want_psi) == 3 and disc[0] > 1e-6:  # three distinct real roots
        got = np.concatenate([[psi], psi_pm[:, 0]])
        # as angles mod pi: (psi + pi, -r) is the same pose
        gap = np.abs(
            np.mod(np.sort(np.mod(got, np.pi))[:, None] - np.mod(want_psi, np.pi)[None, :] + np.pi / 2, np.pi)
            - np.pi / 2
        )
        assert np.all(gap.min(axis=1) < 1e-6)
        for p, q in zip(psi_pm[:, 0], r_pm[:, 0], strict=True):
            assert np.allclose(m.deltas(p, q), delta, atol=1e-9 * (1 + np.max(np.abs(delta))))
    elif len(want_psi) == 1 and disc[0] < -1e-6:
        assert np.mod(psi - want_psi[0] + np.pi / 2, np.pi) == pytest.approx(np.pi / 2, abs=1e-6)
    # the point of C over psi: the double root psi and the simple one
    psi_s, r_s, on_c = third_root(m, np.array([psi]))
    assert np.allclose(m.deltas(psi_s, r_s)[0], on_c[0], atol=1e-9 * (1 + np.max(np.abs(on_c))))
    roots = np.mod(_cubic_roots(m, on_c[0])[0], np.pi)
    gap = np.abs(np.mod(roots - np.mod(psi_s[0], np.pi) + np.pi / 2, np.pi) - np.pi / 2)
    assert gap.min() < 1e-5


def test_section_self_tangency_at_d_zero():
    """d = 0: two arcs of S2 touch (for d = +-eps they cross twice, eps apart: a lens that
    shrinks to a point). The touching point is one vertex (a tangency), and the cells are those
    of d = 1e-3 without the lens: the two cells on either side of it touch but stay apart."""
    k = 3 * lowest_nu(Manipulator(1, 0, 0.6))
    branches, links, crossings = _check_section_vertices(Manipulator(1, 0, 0.6), k, False)
    angles = sorted(
        _crossing_angle(branches, a, b) for a, b, _ in crossings if branches[a[0]].surface == "S2"
    )
    assert len(angles) == 2 and angles[0] < 1e-6 < 1e-2 < angles[1]
    near = [section_cells(Manipulator(1, d, 0.6), k, by_labels=False) for d in (-1e-3, 0.0, 1e-3)]
    # the lens lies on the line rho_i^2 = 0 that both arcs touch there: for d = +-eps it cuts a
    # second speck (no solution) off the boundary; away from it the cells are those of d = 0
    assert len(near[0]) == len(near[2]) == len(near[1]) + 2
    assert (
        sorted(c.count for c in near[0] if c.area < 1e-5)
        == sorted(c.count for c in near[2] if c.area < 1e-5)
        == [0, 2]
    )
    for cells in (near[0], near[2]):
        assert sorted(c.count for c in cells if c.area >= 1e-5) == sorted(
            c.count for c in near[1] if c.area >= 1e-5
        )
    _check_cells(
        Manipulator(1, 0, 0.6), section_cells(Manipulator(1, 0, 0.6), k), _section_joint(k), raster=60
    )


@fewer_examples(20)  # about 5 s an example: 12 in the ci profile, 100 in the thorough one
@given(geometries(), st.floats(0.05, 4.0), st.booleans())
# issue 18: an exact crossing within 1e-3 of an arc end, whose polyline crossing the filter of the
# ends removed (it was then reported missed)
@example(Manipulator(0.3125, -0.0078125, 2.625), 0.6484375, True)
def test_slice_vertices_on_both_curves_and_against_polylines(m, scale, by_labels):
    """The exact vertices of a slice (cells._slice_vertices: arc ends, the closed-form
    self-crossings of S2, the crossings of S2 with C from the discriminant along S2): each lies
    on both of its curves, and the crossings of dense polylines of the curves refined by
    Newton's method are among them (away from the arc ends, where S1 and S2 are tangent and the
    polylines may cross where the curves do not); every exact crossing is among the polylines'
    (all of them, near the ends too), unless its two curves are nearly tangent there."""
    c = scale * float(np.max(m.bifurcation_values())) + 1e-3
    branches, (links, crossings) = slice_curves(m, c, by_labels)
    size = _curve_size(branches)
    for (b1, s1), (b2, s2) in links:  # an arc end: the same point of S1 (or C) and of S2
        p, q = branches[b1].func(np.array([s1]))[0], branches[b2].func(np.array([s2]))[0]
        assert np.hypot(*(p - q)) <= 1e-11 * size
    for first, second, point in crossings:
        for b, s in (first, second):
            assert np.hypot(*(branches[b].func(np.array([s]))[0] - point)) <= 1e-9 * size
    exact = np.array([p for *_, p in crossings]).reshape(-1, 2)
    ends = np.array([branches[b].func(np.array([s]))[0] for (b, s), _ in links]).reshape(-1, 2)
    found = _polyline_crossings(branches, fold=_fold(m))
    newton = found[_far_from(found, ends, 1e-3 * size)]
    assert not np.any(_far_from(newton, exact, 1e-6 * size))
    for (first, second, _), missed in zip(crossings, _far_from(exact, found, 1e-6 * size), strict=True):
        assert not missed or _crossing_angle(branches, first, second) < 0.05


@settings(max_examples=40)
@given(geometries(), st.floats(-12.0, 1.0), st.floats(-np.pi / 2, np.pi / 2))
def test_s2_spread_and_its_zeros(m, u, psi):
    """_s2_spread: w of surfaces.s2_section_r in the eigenbasis of its quadratic form. It is
    that w to the rounding of the latter's terms (about r_bar^2), and the ends of its loop are
    the zeros of w = (3k - 8(a2^2 - a2 a3 + a3^2))/36 in 40 digits (mpmath.findroot from each
    end), to 1e-9 of the loop's length and the rounding of an angle: 1e-12 to 10 times the
    lowest nu above it (with a double lowest nu the ends were 1.4e-9 of the loop off at 1e-8)."""
    k = lowest_nu(m) * (1 + 10**u)
    spread, intervals, full = _s2_spread(m, k)
    mid, w = s2_section_r(m, k, np.array([psi]))
    a2, a3 = m.axis_offsets(np.array([psi]))
    terms = mid * mid + (4.0 * (a2 * a2 + a3 * a3) + k) / 12.0
    assert abs(spread(np.array([psi]))[0] - w[0]) <= 1e-14 * terms[0]
    if full:
        return
    ((a, b),) = intervals
    with mpmath.workdps(40):
        B, D, H, K = (mpmath.mpf(float(x)) for x in (m.b, m.d, m.h, k))

        def exact_w(x):
            p2, p3 = B * mpmath.cos(x), D * mpmath.cos(x) + H * mpmath.sin(x)
            return (3 * K - 8 * (p2 * p2 - p2 * p3 + p3 * p3)) / 36

        for end in (a, b):
            zero = mpmath.findroot(exact_w, mpmath.mpf(end))
            # and the rounding of an angle (psi1 and the end are doubles of size up to pi)
            assert abs(float(zero) - end) <= 1e-9 * (b - a) + 8 * np.finfo(float).eps * np.pi


def _mp_family(m, k, digits=60):
    """Independent, in mpmath: r_Gamma (equation (11)), rho1^2 and rho3^2 on C (equations (4)-(8),
    (12)) and the small root r of S2 (g = 0: 4 r^2 + 4 (r - a2)^2 + 4 (r - a3)^2 = k) by psi."""
    ctx = mpmath.mp.clone()
    ctx.dps = digits
    b, d, h, kk = (ctx.mpf(x) for x in (m.b, m.d, m.h, k))

    def offsets(psi):
        c, s = ctx.cos(psi), ctx.sin(psi)
        return b * c, d * c + h * s

    def on_c(psi):
        c, s = ctx.cos(psi), ctx.sin(psi)
        r = c / h * ((h * h + b * d - d * d) * c * s + (2 * d - b) * h * c * c + (b - d) * h)
        a2, a3 = offsets(psi)
        y = (kk - 4 * (a2 * a2 + a3 * a3) + 8 * r * (a2 + a3)) / 3
        return r, y, y + 4 * a3 * (a3 - 2 * r)

    def s2_small(psi, near):
        a2, a3 = offsets(psi)
        p, q = -8 * (a2 + a3) / 12, (4 * (a2 * a2 + a3 * a3) - kk) / 12
        w = ctx.sqrt(p * p / 4 - q)
        return min((-p / 2 + w, -p / 2 - w), key=lambda r: abs(r - near))

    return ctx, offsets, on_c, s2_small


@pytest.mark.parametrize("geometry", [(1.0, 0.0, 1.0), (1e3, 0.0, -1e3), (0.3, 0.0, -0.3)])
@pytest.mark.parametrize("rel", [5e-8, 3e-8, -2e-8, 1e-8, -1e-8, 1e-10])
def test_the_charts_vertices_next_to_the_edge_to_their_relative_precision(geometry, rel):
    """The arc end of S1 next to the corner rho1^2 = rho3^2 = 0 (psi ~ -eps/2) and the crossings
    of C with the middle pass of S2 (rho1^2 ~ eps^2 b^2 / 2) in the chart (rho3^2, rho1^2) of a
    section next to the edge level, with ``edge`` (section_curves), against mpmath at 60 digits:
    rho1^2 within 1e-5 eps^2 b^2 of the arc end's (the root of r_Gamma^2 - rho1^2 / 4 along C),
    within 1e-3 eps^2 b^2 of the crossing's (C(psi_c) = S2(psi_s), both unknowns solved; the
    rounding of psi_c ~ -+pi/4, from 1e-8 up). Without ``edge`` they were
    off by 0.7 to 6.4 eps^2 b^2 at +-1e-8 (some below the edge): rho1^2 = (k - 4 (delta2 + delta3))
    / 3 in the excess and in the crossings, and r_Gamma's (b - d) h (1 - cos^2 psi). The arc end
    next to the other corner (psi ~ pi/2 + eps/2, rounded to about 1e-16) is off by 4e-17 to
    5e-16 b^2 whatever eps (0.04 eps^2 b^2 and more at 5e-8, up to 3.7 at 1e-8; farther than
    5 eps^2 b^2 at 1e-10, not checked there): the chart keeps no precision there (EDGE_RESOLVED)."""
    m = Manipulator(*geometry)
    k = 4.0 * m.b**2 * (1.0 + rel)
    scale = rel * rel * m.b**2
    branches, exact = section_curves(m, k, True, True, 4.0 * m.b**2)
    branches, (links, crossings) = edge_chart(m, k, branches, exact)
    _, poses, _ = section_s2(m, k)
    n1 = len(branches) - len(poses)
    ctx, offsets, on_c, s2_small = _mp_family(m, k)
    near_corner = far_corner = middle = 0
    for (b1, psi), _ in links:  # the arc ends of S1 on S2, by their angle on C
        x, y = branches[b1].func(np.array([psi]))[0]
        if y > 5.0 * scale:
            continue
        root = ctx.findroot(lambda p: on_c(p)[0] ** 2 - on_c(p)[1] / 4, ctx.mpf(psi))
        err = abs(y - float(on_c(root)[1])) / scale
        if x < k / 2:
            assert err <= 1e-5, (psi, y / scale, float(on_c(root)[1]) / scale)
            near_corner += 1
        else:  # at the rounding of psi ~ pi/2 (1e-16) times the slope of rho1^2 (8 b^2 / 3)
            assert 4e-17 <= err * scale / m.b**2 <= 5e-16
            far_corner += 1
    for (b1, psi_c), (b2, s), point, *_ in crossings:
        if branches[b1].surface == "S2" or branches[b2].surface != "S2" or point[1] > 5.0 * scale:
            continue
        psi_s, r_s = (float(v[0]) for v in poses[b2 - n1](np.array([s])))

        def system(pc, ps, r_s=r_s):
            r = s2_small(ps, r_s)
            _, y, x = on_c(pc)
            return [y - 4 * r * r, x - 4 * (r - offsets(ps)[1]) ** 2]

        pc, _ = ctx.findroot(system, (ctx.mpf(psi_c), ctx.mpf(psi_s)))
        # psi_c ~ -+pi/4 is rounded to about 1e-16, where rho1^2 on C moves by about sqrt(eps) b^2
        # per radian: 2e-4 eps^2 b^2 at 5e-8 (and 3 to 40 % at 1e-9, 1e-10: not checked there)
        if abs(rel) >= 1e-8:
            assert abs(point[1] - float(on_c(pc)[1])) <= 1e-3 * scale, (
                point[1] / scale,
                float(on_c(pc)[1]) / scale,
            )
        middle += 1
    assert near_corner == 1
    assert middle == (2 if rel > 0 else 0)
    assert far_corner <= 1 and (far_corner == 1 or abs(rel) <= 1e-8)


@pytest.mark.parametrize("rel", [1e-8, -1e-8])
def test_the_charts_vertices_next_to_the_edge_without_edge_were_off(rel):
    """Why section_curves has ``edge``: without it (rho1^2 on C as (k - 4 (delta2 + delta3)) / 3,
    critical_r with its 1 - cos^2 psi, the arc ends bisected to about 3e-16 in angle) the arc end
    next to the corner rho1^2 = rho3^2 = 0 of the example's section nu0 (1 +- 1e-8) is 4.0 to 6.4
    eps^2 b^2 off mpmath's (at the angle found so, in the chart), and the crossings of C with the
    middle pass 0.68 to 0.71 eps^2 b^2 (one of them under the edge)."""
    m = Manipulator(1.0, 0.0, 1.0)
    k = 4.0 * (1.0 + rel)
    scale = rel * rel
    branches, exact = section_curves(m, k, True, True)
    branches, (links, crossings) = edge_chart(m, k, branches, exact)
    ctx, _, on_c, _ = _mp_family(m, k)
    near = []
    for (b1, psi), _ in links:
        x, y = branches[b1].func(np.array([psi]))[0]
        if x < k / 2 and abs(y) < 10.0 * scale:
            root = ctx.findroot(lambda p: on_c(p)[0] ** 2 - on_c(p)[1] / 4, ctx.mpf(psi) * (1 + 1e-8))
            near.append(abs(y - float(on_c(root)[1])) / scale)
    assert len(near) == 1 and 3.5 <= near[0] <= 7.0
    middle = [
        p[1] / scale
        for (b1, _), (b2, _), p, *_ in crossings
        if {branches[b1].surface, branches[b2].surface} == {"S1", "S2"}
        and abs(p[1]) < 10.0 * scale
        and abs(p[0] - k / 2) < 1e-2 * k
    ]
    assert len(middle) == (2 if rel > 0 else 0)
    assert all(0.6 <= abs(y - 0.5) <= 0.8 for y in middle)  # mpmath's: 0.5 (the test above)
