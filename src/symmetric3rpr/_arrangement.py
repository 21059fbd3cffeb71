r"""The planar arrangement of parametrised curves: their graph, its faces and a point in each.

The cells of a slice or section (:mod:`symmetric3rpr.cells`) are the faces of the planar
graph drawn by pieces of :math:`S_1`, :math:`S_2` and :math:`C`. This module knows nothing of
the manipulator: a curve is a ``Branch``, a function from parameters to points of the
plane with its parameter range and its *knots* (the parameters that must be vertices: cusps,
arc ends, crossings given exactly by the caller). From the branches and their vertices it
builds the graph (every branch cut at its vertices), orders the half-edges around each vertex,
traces the faces by a half-edge traversal, and gives each face its area and a point strictly
inside it.

Where the polylines matter and where they do not. Each edge is also sampled as a polyline
(refined where it turns, graded toward its knots), used to draw it and to place holes in
their faces; every vertex is given by the caller. The
areas (Green's theorem) and the points inside the faces (a step off an edge, by half the
distance to every other curve) are computed on the curves themselves, so that a face thinner
than a polyline's chord error keeps its area and its point.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cmp_to_key

import mpmath
import numpy as np

_N_BASE = 360  # samples of a curve over a parameter range of length 2 pi, before refinement
_TURN = 0.05  # largest turning angle (rad) between consecutive segments, away from cusps
_GRADE = 0.7  # ratio of the samples graded toward a vertex of a curve (cusp, arc end)
_GRADE_STEPS = 26  # down to 1e-4 of the sampling step
_PASSES = 10  # refinement passes
PARAM_TOL = 1e-9  # parameters closer than this are one point of a curve


@dataclass(frozen=True)
class Branch:
    """A parametrised piece of S1 or S2: ``func`` maps parameters (n,) to points (n, 2).

    ``func`` may carry an attribute ``precise``: the same curve in mpmath (a float parameter to
    two ``mpf``), with which the order of curves tangent at a vertex is decided where double
    precision cannot (:func:`_around`).
    """

    surface: str
    func: Callable
    lo: float
    hi: float
    closed: bool
    knots: tuple = ()  # parameters that are vertices (cusps, arc ends, touching points)
    excess: Callable | None = None  # on the whole of C: <= 0 on S1, > 0 on the rest ("C")

    def surface_between(self, a, b):
        """The surface of the piece between the parameters a and b."""
        if self.excess is None:
            return self.surface
        return "S1" if self.excess(np.array([0.5 * (a + b)]))[0] <= 0 else "C"

    @property
    def period(self):
        return self.hi - self.lo


def wrap_into(branch_lo, period, s):
    """Parameters of a closed curve reduced into [lo, lo + period)."""
    out = branch_lo + np.mod(np.asarray(s, dtype=float) - branch_lo, period)
    return np.where(out >= branch_lo + period, branch_lo, out)


def distinct_values(values):
    """Sorted values with those within ``PARAM_TOL`` of a previous one removed."""
    out = []
    for v in sorted(float(x) for x in values):
        if not out or v - out[-1] > PARAM_TOL:
            out.append(v)
    return tuple(out)


def _canonical(branch, s):
    """Parameters of ``branch``: wrapped into [lo, hi) if closed, clipped to [lo, hi] if not."""
    if branch.closed:
        return wrap_into(branch.lo, branch.period, s)
    return np.clip(s, branch.lo, branch.hi)


def _on_curves(funcs, params):
    """``[f(s) for f, s in zip(funcs, params)]``, with one call per distinct function.

    The pieces of one curve (its edges share its function) are evaluated together: the
    functions are elementwise, so the points are those of separate calls, for a fraction of
    the calls' overhead. Each result has the shape of its parameters, plus the axis of the
    two coordinates.
    """
    out = [None] * len(funcs)
    groups = {}
    for i, func in enumerate(funcs):
        groups.setdefault(id(func), (func, []))[1].append(i)
    for func, idx in groups.values():
        flat = [np.asarray(params[i], dtype=float) for i in idx]
        points = func(np.concatenate([x.ravel() for x in flat]))
        cuts = np.cumsum([x.size for x in flat])[:-1]
        for i, x, piece in zip(idx, flat, np.split(points, cuts), strict=True):
            out[i] = piece.reshape(x.shape + (2,))
    return out


def _turning(points, closed):
    """Turning angle at every sample (0 at the ends of an open polyline)."""
    seg = np.diff(points, axis=0)
    if closed:
        seg = np.concatenate([seg, points[:1] - points[-1:]])
        prev = np.roll(seg, 1, axis=0)
    else:
        prev = np.concatenate([seg[:1], seg])
        seg = np.concatenate([seg, seg[-1:]])
    cross = prev[:, 0] * seg[:, 1] - prev[:, 1] * seg[:, 0]
    dot = np.sum(prev * seg, axis=-1)
    return np.abs(np.arctan2(cross, dot))


_OWN_SIZE = 1e-3  # a curve under this fraction of the drawing is sampled to its own size


def _sampling_size(coarse, size):
    r"""The size to which a curve's polyline is refined (its segments under a 120th of it).

    The drawing's ``size``, or the curve's own (the diagonal of the box of its ``coarse``
    points) where that is under ``_OWN_SIZE`` of the drawing: e.g. :math:`S_2` of a thin
    triangle's section just above the lowest :math:`\nu` with the labels' cuts, an oval
    :math:`10^{-8}` across inside a drawing of the whole of :math:`C` (:math:`10^3`), whose
    polyline refined to the drawing's size (135 points) put the oval's area off by half
    :math:`10^{-10}` above the lowest :math:`\nu` (and by up to :math:`6\times10^{-6}` of itself
    :math:`10^{-8}` above it in ordinary geometries; ``cells`` module docstring, "Thin
    triangles' sections").
    """
    own = float(np.hypot(*np.ptp(coarse, axis=0)))
    return own if 0.0 < own < _OWN_SIZE * size else size


def _sample(branch, size):
    """Samples of a branch, refined where it turns, graded toward its knots.

    Returns
    -------
    s : ndarray, the parameters (ascending, in [lo, hi) for a closed branch)
    points : ndarray (n, 2)
    """
    n0 = max(24, int(np.ceil(_N_BASE * branch.period / (2 * np.pi))))
    s = branch.lo + branch.period * np.arange(n0 + (0 if branch.closed else 1)) / n0
    knots = np.asarray(branch.knots, dtype=float)
    if knots.size:
        offs = (branch.period / n0) * _GRADE ** np.arange(1, _GRADE_STEPS)
        graded = (knots[:, None] + np.concatenate([offs, -offs])[None, :]).ravel()
        s = np.concatenate([s, knots, graded])
    s = np.unique(_canonical(branch, s))
    for _ in range(_PASSES):
        points = branch.func(s)
        seg = np.diff(np.concatenate([points, points[:1]]) if branch.closed else points, axis=0)
        bad = (_turning(points, branch.closed) > _TURN) & ~np.isin(s, knots)
        split = np.hypot(seg[:, 0], seg[:, 1]) > size / 120.0
        split |= bad[: len(seg)] | np.roll(bad, -1)[: len(seg)]
        if not split.any() or len(s) > 20000:
            break
        idx = np.flatnonzero(split)
        upper = np.append(s[1:], s[0] + branch.period)[idx] if branch.closed else s[idx + 1]
        s = np.unique(_canonical(branch, np.concatenate([s, 0.5 * (s[idx] + upper)])))
    return s, branch.func(s)


def _with_knots(branches, where):
    """The branches with the parameters ``where`` (pairs (branch, parameter)) added to their knots."""
    extra = {}
    for b, x in where:
        extra.setdefault(b, []).append(x)
    return [
        Branch(
            br.surface,
            br.func,
            br.lo,
            br.hi,
            br.closed,
            distinct_values(list(br.knots) + extra.get(b, [])),
            br.excess,
        )
        for b, br in enumerate(branches)
    ]


def _graph(branches, samples, links, crossings):
    """Vertices and edges: every branch cut at its vertices (knots and crossings).

    Returns
    -------
    vertices : ndarray (nv, 2)
    edges : list of (v_start, v_end, polyline (k, 2), surface, (func, s_start, s_end), parameters (k,))
        The parameters are those of the polyline's points on the branch (its ends: the
        vertices' parameters).
    """
    vertices, entries = [], [[] for _ in branches]

    def add(point, *where):
        vertices.append(np.asarray(point, dtype=float))
        for b, s in where:
            entries[b].append((s, len(vertices) - 1))

    for (b1, s1), (b2, s2) in links:
        add(branches[b1].func(np.array([s1]))[0], (b1, s1), (b2, s2))
    for w1, w2, point, *more in crossings:  # more: other curves through the same vertex
        add(point, w1, w2, *more)
    for b, br in enumerate(branches):
        taken = [s for s, _ in entries[b]]
        for k in br.knots:  # cusps and other knots that are not meets
            if not any(abs(k - t) <= PARAM_TOL for t in taken):
                add(br.func(np.array([k]))[0], (b, k))
        if br.closed and not entries[b]:
            add(br.func(np.array([br.lo]))[0], (b, br.lo))
    edges = []
    for b, br in enumerate(branches):
        s, p = samples[b]
        ent = sorted(entries[b])
        pairs = list(zip(ent[:-1], ent[1:], strict=True))
        if br.closed:
            pairs.append((ent[-1], (ent[0][0] + br.period, ent[0][1])))
        for (sa, va), (sb, vb) in pairs:
            ss = np.concatenate([s, s + br.period]) if br.closed else s
            pp = np.concatenate([p, p]) if br.closed else p
            inner = (ss > sa + PARAM_TOL) & (ss < sb - PARAM_TOL)
            poly = np.concatenate([vertices[va][None], pp[inner], vertices[vb][None]])
            params = np.concatenate([[sa], ss[inner], [sb]])
            edges.append((va, vb, poly, br.surface_between(sa, sb), (br.func, sa, sb), params))
    return np.array(vertices), edges


_EXIT_FRACTIONS = np.concatenate([[0.0], np.logspace(-13, 0, 261)])  # graded toward the vertex


def _walks(edges):
    """Each half-edge evaluated on its curve at parameters graded toward its start vertex.

    Half-edge ``2e`` runs along edge ``e``, ``2e + 1`` against it. The parameters run from the
    start vertex over :data:`_EXIT_FRACTIONS` of the edge (down to :math:`10^{-13}` of it).

    Returns
    -------
    polys : list of ndarray (k, 2), the polyline of each half-edge, in its direction
    walks : ndarray (2E, n, 2), the points; params : ndarray (2E, n), their parameters
    funcs : list of callables, the curve of each half-edge
    """
    polys, params, funcs = [], [], []
    for _, _, poly, _, (func, sa, sb), _ in edges:
        polys += [poly, poly[::-1]]
        params += [sa + (sb - sa) * _EXIT_FRACTIONS, sb + (sa - sb) * _EXIT_FRACTIONS]
        funcs += [func, func]
    params = np.array(params)
    walks = np.array(_on_curves(funcs, params))
    return polys, walks, params, funcs


def _point_at_distance(func, s, walk, eps):
    """The first point of a half-edge at the distance ``eps`` from its start, located on its curve, and its parameter.

    Between the two graded samples that bracket ``eps``, four rounds of 33 evaluations narrow
    the parameter to about :math:`10^{-6}` of the bracket.
    """
    dist = np.hypot(*(walk - walk[0]).T)
    k = max(int(np.argmax(dist >= eps)), 1)
    lo, hi = s[k - 1], s[k]
    for _ in range(4):
        grid = np.linspace(lo, hi, 33)
        j = max(int(np.argmax(np.hypot(*(func(grid) - walk[0]).T) >= eps)), 1)
        lo, hi = grid[j - 1], grid[j]
    return func(np.array([0.5 * (lo + hi)]))[0], 0.5 * (lo + hi)


_TIE = 1e-2  # exit angles closer than this (rad) are compared pairwise (curves tangent at a vertex)


def _around(vertices, edges):
    r"""The half-edges leaving each vertex, in counterclockwise order.

    The exit angle of a half-edge is measured where it first reaches the distance ``eps`` from
    its vertex, ``eps`` a third of the smallest reach of the half-edges there (on its curve,
    :func:`_walks`). Curves tangent at a vertex (an arc of :math:`S_1` ending on :math:`S_2`,
    a cusp) leave it in the same direction; half-edges whose angles are within ``_TIE`` are
    therefore ordered pairwise, each pair where both reach a third of the smaller of their two
    reaches: a tiny edge at the vertex does not force the others to be compared where their
    separation is below rounding.

    Returns
    -------
    polys : list of ndarray (k, 2), the polyline of each half-edge
    around : dict vertex -> list of half-edges
    """
    polys, walks, params, funcs = _walks(edges)
    origin = np.array([e[k] for e in edges for k in (0, 1)])
    reach = np.max(np.hypot(*(walks - walks[:, :1]).transpose(2, 0, 1)), axis=1)
    eps = np.full(len(vertices), np.inf)
    np.minimum.at(eps, origin, reach / 3.0)
    angles = np.empty(len(polys))
    for h, walk in enumerate(walks):  # interpolated between the graded samples
        dist = np.hypot(*(walk - walk[0]).T)
        k = max(int(np.argmax(dist >= eps[origin[h]])), 1)
        d0, d1 = dist[k - 1], dist[k]
        t = (eps[origin[h]] - d0) / (d1 - d0) if d1 > d0 else 1.0
        angles[h] = np.arctan2(*(walk[k - 1] + t * (walk[k] - walk[k - 1]) - walk[0])[::-1])

    def ccw(a, b):  # -1 if b is counterclockwise of a, both measured where both are apart
        e = min(reach[a], reach[b]) / 3.0
        pa, sa = _point_at_distance(funcs[a], params[a], walks[a], e)
        pb, sb = _point_at_distance(funcs[b], params[b], walks[b], e)
        pa, pb = pa - walks[a, 0], pb - walks[b, 0]
        cross = pa[0] * pb[1] - pa[1] * pb[0]
        doubt = _DOUBT * float(np.max(np.abs(walks[a, 0]))) * (np.hypot(*pa) + np.hypot(*pb))
        if abs(cross) <= doubt:  # within the points' rounding: in mpmath where the curves allow
            cross = _precise_cross((funcs[a], params[a][0], sa), (funcs[b], params[b][0], sb), e, cross)
        return -1 if cross > 0 else 1

    around = {}
    for h in np.lexsort((angles, origin)):
        around.setdefault(int(origin[h]), []).append(int(h))
    for v, hs in around.items():
        if len(hs) > 2:
            around[v] = _break_ties(hs, angles, ccw)
    return polys, around


_DOUBT = 16.0 * np.finfo(float).eps  # a cross product under this times |vertex| (|pa| + |pb|) is rounding
_PRECISE_DIGITS = 40


def _precise_cross(half_a, half_b, eps, cross):
    r"""The cross product of two half-edges' points at the distance ``eps`` from their vertex, in mpmath.

    ``half_a``, ``half_b``: (curve, start parameter, parameter near the distance ``eps``). The
    vertex is the first curve at its start. Each point is located at the distance ``eps`` itself
    (60 bisections between the start and twice the given parameter's offset): two curves
    tangent at the vertex are ordered by their curvatures, and points at distances that differ
    by more than that (e.g. the same parameter on circles of radii 1 and :math:`1 - 2^{-26}`)
    would order them by the distances instead. ``_PRECISE_DIGITS`` digits, where both curves
    carry a ``precise`` version (:class:`Branch`); else ``cross`` as given. An arc of :math:`S_1`
    ending tangentially on :math:`S_2` in a thin triangle leaves its vertex at an angle of about
    :math:`2\times10^{-8}` to it, 0.0035 from it in coordinates of :math:`7\times10^5`: a
    separation under their rounding.
    """
    if getattr(half_a[0], "precise", None) is None or getattr(half_b[0], "precise", None) is None:
        return cross
    with mpmath.workdps(_PRECISE_DIGITS):
        vertex = half_a[0].precise(float(half_a[1]))
        eps = mpmath.mpf(float(eps))

        def at_distance(func, s0, s):  # the point of func at the distance eps from the vertex
            lo = mpmath.mpf(float(s0))
            hi = lo + 2 * (mpmath.mpf(float(s)) - lo)
            for _ in range(60):  # bisection on the distance, which grows from the vertex
                mid = (lo + hi) / 2
                p = func.precise(mid)
                if mpmath.hypot(p[0] - vertex[0], p[1] - vertex[1]) < eps:
                    lo = mid
                else:
                    hi = mid
            p = func.precise((lo + hi) / 2)
            return p[0] - vertex[0], p[1] - vertex[1]

        a, b = at_distance(*half_a), at_distance(*half_b)
        return float(a[0] * b[1] - a[1] * b[0])


def _break_ties(hs, angles, ccw):
    """Half-edges sorted by angle, with each run of angles within ``_TIE`` sorted by ``ccw``."""
    a = angles[hs]
    gaps = np.diff(np.append(a, a[0] + 2.0 * np.pi))
    if np.all(gaps < _TIE):
        return sorted(hs, key=cmp_to_key(ccw))
    start = int(np.argmax(gaps)) + 1  # begin after the widest gap: no run wraps around
    hs, gaps = hs[start:] + hs[:start], np.roll(gaps, -start)
    out, run = [], [hs[0]]
    for h, gap in zip(hs[1:], gaps[:-1], strict=True):
        if gap < _TIE:
            run.append(h)
        else:
            out += sorted(run, key=cmp_to_key(ccw))
            run = [h]
    return out + sorted(run, key=cmp_to_key(ccw))


def _cycles(vertices, edges):
    """The boundary cycles of the faces, by a half-edge traversal (each face on the left)."""
    polys, around = _around(vertices, edges)
    n = len(polys)
    position = {h: (v, i) for v, hs in around.items() for i, h in enumerate(hs)}
    seen = np.zeros(n, dtype=bool)
    cycles = []
    for start in range(n):
        if seen[start]:
            continue
        cycle, h = [], start
        for _ in range(n):  # a cycle has at most every half-edge once
            seen[h] = True
            cycle.append(h)
            v, i = position[h ^ 1]  # the twin leaves the end vertex of h
            h = around[v][(i - 1) % len(around[v])]
            if h == start:
                break
        cycles.append(cycle)
    return polys, cycles


def hull_area_bound(pieces):
    r"""An upper bound on the area of any region bounded by pieces of the curves sampled in ``pieces``.

    ``pieces``: arrays (n, 2) of points in order along a smooth curve. The region lies in the
    convex hull of the curves; the hull of the samples (Andrew's monotone chain, about the
    samples' middle point) holds the curves but for what lies within a width :math:`w` of it:
    the curves' deviation from their chords (a quarter of the largest second difference of a
    piece, twice the :math:`|p''|h^2/8` of a smooth curve) plus the points' error (16 roundings
    of the largest coordinate; tests/test_cells.py measures the error of the points of
    :func:`symmetric3rpr._cell_curves.moved_end_regions` against mpmath). Returns the area of
    the hull widened by :math:`w` (Steiner's formula), :math:`A + Pw + \pi w^2`, :math:`A` and
    :math:`P` the hull's area and perimeter.
    """
    points = np.concatenate(pieces)
    origin = points[len(points) // 2]
    local = points - origin
    rounding = 16.0 * np.finfo(float).eps * float(np.max(np.abs(points)))
    sag = max(
        (float(np.max(np.hypot(*np.diff(p, 2, axis=0).T))) / 4.0 for p in pieces if len(p) > 2), default=0.0
    )
    local = local[np.lexsort((local[:, 1], local[:, 0]))]

    def chain(pts):  # one half of the hull, turning left
        out = []
        for q in pts:
            while (
                len(out) >= 2
                and (out[-1][0] - out[-2][0]) * (q[1] - out[-2][1])
                - (out[-1][1] - out[-2][1]) * (q[0] - out[-2][0])
                <= 0
            ):
                out.pop()
            out.append(q)
        return out[:-1]

    hull = np.array(chain(local) + chain(local[::-1])).reshape(-1, 2)
    width = sag + rounding
    if len(hull) == 0:  # the samples are one point
        return float(np.pi * width * width)
    x, y = hull[:, 0], hull[:, 1]
    area = 0.5 * abs(float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)))
    perimeter = float(np.sum(np.hypot(*(np.roll(hull, -1, axis=0) - hull).T)))
    return area + perimeter * width + float(np.pi * width * width)


def point_in_polygon(points, poly):
    """Whether points (n, 2) are inside a closed polygon, by the crossing number."""
    x, y = points[:, 0:1], points[:, 1:2]
    a, b = poly[None, :, :], np.roll(poly, -1, axis=0)[None, :, :]
    ya, yb = a[..., 1], b[..., 1]
    straddle = (ya > y) != (yb > y)
    with np.errstate(invalid="ignore", divide="ignore"):
        xc = a[..., 0] + (y - ya) * (b[..., 0] - a[..., 0]) / (yb - ya)
    return np.count_nonzero(straddle & (x < xc), axis=1) % 2 == 1


def _components(n_vertices, edges):
    """Connected component of every vertex (union-find over the edges)."""
    parent = list(range(n_vertices))

    def root(v):
        while parent[v] != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v

    for a, b, *_ in edges:
        parent[root(a)] = root(b)
    return [root(v) for v in range(n_vertices)]


def _cycle_area(cycle, edges, inner):
    r"""The signed area bounded by a cycle of half-edges, on the curves (Green's theorem).

    The area is :math:`\tfrac12\oint (x\,dy - y\,dx)`, coordinates from the cycle's first
    point, so that a tiny cell far from the origin keeps its digits. On each segment of an
    edge's polyline the integral along the curve is extrapolated (Romberg) from those along
    the chord and along the polygons through the curve's points at the half and the quarters
    of its parameter interval (``inner``): their errors are series in the square of the
    step, and the extrapolation leaves an error of the sixth order in the segment, so that the
    area is to about :math:`10^{-12}` of the cell's own scale, and a face thinner than the
    polyline's own chord error still has its area.
    """
    origin = edges[cycle[0] // 2][2][-(cycle[0] % 2)]
    total = 0.0
    for h in cycle:
        poly = edges[h // 2][2] - origin
        q1, mid, q3 = inner[h // 2] - origin
        p0, p1 = poly[:-1], poly[1:]

        def path(*points):
            return 0.5 * sum(
                a[:, 0] * b[:, 1] - b[:, 0] * a[:, 1] for a, b in zip(points[:-1], points[1:], strict=True)
            )

        one, two, four = path(p0, p1), path(p0, mid, p1), path(p0, q1, mid, q3, p1)
        r1, r2 = (4.0 * two - one) / 3.0, (4.0 * four - two) / 3.0
        area = float(np.sum((16.0 * r2 - r1) / 15.0))
        total += -area if h % 2 else area
    return float(total)


def _faces(vertices, edges):
    """Faces of the planar graph: bounded ones (outer cycle and holes), then the unbounded one.

    The cycles' areas are those of :func:`_cycle_area`. In each connected component the cycle
    of least area (the only negative one) is its outer boundary, clockwise; the others are
    bounded faces. An outer boundary is a hole of the smallest bounded face of another
    component that contains it, or of the unbounded face.

    Returns
    -------
    faces : list of dict(outer=ring or None, holes=[rings], halfedges=[...], area=float)
        The unbounded face is last, with ``outer`` None and ``area`` the sum of its holes'
        (negative) areas.
    face_of : dict half-edge -> face index
    """
    if not edges:
        return [{"outer": None, "holes": [], "halfedges": [], "area": 0.0}], {}
    polys, cycles = _cycles(vertices, edges)
    rings = [np.concatenate([polys[h][:-1] for h in c]) for c in cycles]
    quarters = np.array([0.25, 0.5, 0.75])[:, None]
    inner = _on_curves([e[4][0] for e in edges], [s[:-1] + quarters * np.diff(s) for *_, s in edges])
    areas = [_cycle_area(c, edges, inner) for c in cycles]
    comp = _components(len(vertices), edges)
    cyc_comp = [comp[edges[c[0] // 2][c[0] % 2]] for c in cycles]
    outer = {}
    for i, k in enumerate(cyc_comp):
        if k not in outer or areas[i] < areas[outer[k]]:
            outer[k] = i
    holes = set(outer.values())
    bounded = [i for i in range(len(cycles)) if i not in holes]
    index = {c: f for f, c in enumerate(bounded)}
    faces = [
        {"outer": rings[c], "holes": [], "halfedges": list(cycles[c]), "area": areas[c]} for c in bounded
    ]
    faces.append({"outer": None, "holes": [], "halfedges": [], "area": 0.0})
    for i in sorted(holes):
        probe = rings[i][:1]
        hosts = [c for c in bounded if cyc_comp[c] != cyc_comp[i] and point_in_polygon(probe, rings[c])[0]]
        host = index[min(hosts, key=lambda c: areas[c])] if hosts else len(faces) - 1
        faces[host]["holes"].append(rings[i])
        faces[host]["halfedges"] += cycles[i]
        faces[host]["area"] += areas[i]
    face_of = {h: f for f, face in enumerate(faces) for h in face["halfedges"]}
    return faces, face_of


def segment_table(edges):
    """Every segment of every edge's polyline: its ends, edge, parameters and bulge.

    The bulge is the distance from the curve's point at the middle parameter to the chord's
    middle (:func:`_edge_areas`); the curve stays within about it of the chord.
    """
    a, b, edge, index, t0, t1, bulge = [], [], [], [], [], [], []
    mids = _on_curves([e[4][0] for e in edges], [0.5 * (e[5][:-1] + e[5][1:]) for e in edges])
    for e, ((_, _, poly, _, _, t), mid) in enumerate(zip(edges, mids, strict=True)):
        index.append(np.arange(len(poly) - 1))
        a.append(poly[:-1])
        b.append(poly[1:])
        edge.append(np.full(len(poly) - 1, e))
        t0.append(t[:-1])
        t1.append(t[1:])
        bulge.append(np.hypot(*(mid - 0.5 * (poly[1:] + poly[:-1])).T))
    return tuple(np.concatenate(v) for v in (a, b, edge, index, t0, t1, bulge))


_OFF_FRACTIONS = np.array([0.5, 0.25, 0.75])  # where on an edge a point is stepped off


_OFF_EDGES = 10  # edges of a face tried (the longest in chord)


def _steps_off(halfedges, edges):
    """Points on the face's edges (on their curves), the unit normals into the face, curvatures.

    At most ``_OFF_EDGES`` half-edges, those whose polylines reach farthest. The points of the
    half-edges on one curve are evaluated together (one call of the curve's function for the
    points and their neighbours at 1e-4 of the edge's parameter interval).
    """
    reach = [float(np.max(np.hypot(*(edges[h // 2][2] - edges[h // 2][2][0]).T))) for h in halfedges]
    chosen = []
    for h in [halfedges[i] for i in np.argsort(reach)[::-1][:_OFF_EDGES]]:
        _, _, _, _, (func, sa, sb), _ = edges[h // 2]
        if h % 2:
            sa, sb = sb, sa
        if sb != sa:  # an edge of no length in its parameter: nothing to step off
            chosen.append((h, func, sa + (sb - sa) * _OFF_FRACTIONS, 1e-4 * (sb - sa)))
    if not chosen:
        return np.empty((0, 2)), np.empty((0, 2)), np.empty(0), np.empty(0, dtype=int), np.empty(0, dtype=int)
    evaluated = _on_curves(
        [f for _, f, _, _ in chosen], [np.stack([s, s + ds, s - ds]) for _, _, s, ds in chosen]
    )
    rows = []
    for (h, _, s, ds), (p, fwd, back) in zip(chosen, evaluated, strict=True):
        tangent, second = (fwd - back) / (2.0 * abs(ds)), (fwd - 2.0 * p + back) / (ds * ds)  # along h
        speed = np.hypot(*tangent.T)
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):  # speed 0: no step there
            kappa = np.abs(tangent[:, 0] * second[:, 1] - tangent[:, 1] * second[:, 0]) / speed**3
            normal = np.stack([-tangent[:, 1], tangent[:, 0]], axis=-1) / speed[:, None]  # to the left
        t = edges[h // 2][5]
        k = np.clip(
            np.searchsorted(t, s) - 1 if t[-1] > t[0] else len(t) - 1 - np.searchsorted(t[::-1], s),
            0,
            len(t) - 2,
        )
        rows.append((p, normal, kappa, np.full(len(s), h // 2), k))
    return tuple(np.concatenate(v) for v in zip(*rows, strict=True))


def _curve_distance(edges, points, edge, start, t0, t1):
    """Distance from each point to the piece [t0, t1] of an edge's curve, by Gauss-Newton from ``start``."""
    out = np.empty(len(points))
    for e in np.unique(edge):
        sel = edge == e
        func = edges[e][4][0]
        s, p = start[sel], points[sel]
        lo, hi = np.minimum(t0[sel], t1[sel]), np.maximum(t0[sel], t1[sel])
        for _ in range(12):
            ds = 1e-6 * (1.0 + np.abs(s))
            f, tangent = func(s), (func(s + ds) - func(s - ds)) / (2.0 * ds[:, None])
            step = np.sum((p - f) * tangent, axis=-1) / np.maximum(np.sum(tangent * tangent, axis=-1), 1e-300)
            s = np.clip(s + step, lo, hi)
        out[sel] = np.hypot(*(func(s) - p).T)
    return out


def face_point(halfedges, edges, segments, valid):
    r"""A point strictly inside the face on the left of ``halfedges``, stepped off one of its edges.

    Candidates are points :math:`p` of the face's edges, on their curves, with the unit normal
    :math:`n` into the face (the face is on the left of its half-edges). The step is half of a
    lower bound of the distance from :math:`p` to every other piece of curve (the distance to
    each polyline segment less twice its bulge, :func:`segment_table`; the segments of the
    edge of :math:`p` within two of the one that holds it excluded) and at most a tenth of
    the radius of curvature at :math:`p`: the segment from :math:`p` to :math:`p + t\,n`
    crosses no curve, so it stays in the face, however thin the face is. The candidate with
    the longest step wins, among valid points (``valid``) first.

    Where the bulges hide the clearance (the best step under a tenth of the room that the
    polylines leave the best candidate), the distances to the segments that may be nearer
    than the nearest polyline are taken on the curves themselves (:func:`_curve_distance`),
    for the candidates in order of their room, ``_REFINE`` at a time, until the step found is
    at least a tenth of the room of the candidates left (at most every candidate: e.g. the
    example's slice :math:`\rho_1^2 = 2 - 5.36\times10^{-8}`, a loop of :math:`S_2` 5e-12 wide
    at the corner, whose candidate nearest the tip had the longest step on the polylines, 1e-16).

    Returns
    -------
    ndarray (2,), or None if no candidate has a positive step
    """
    p, normal, kappa, edge, k = _steps_off(halfedges, edges)
    if len(p) == 0:
        return None
    a, b, seg_edge, index, t0, t1, bulge = segments
    dx, dy = b[:, 0] - a[:, 0], b[:, 1] - a[:, 1]  # x and y apart: (candidates, segments) arrays
    wx, wy = p[:, 0, None] - a[None, :, 0], p[:, 1, None] - a[None, :, 1]
    u = np.clip((wx * dx + wy * dy) / np.maximum(dx * dx + dy * dy, 1e-300), 0.0, 1.0)
    raw = np.hypot(wx - u * dx, wy - u * dy)
    near = (seg_edge[None, :] == edge[:, None]) & (np.abs(index[None, :] - k[:, None]) <= 2)
    raw = np.where(near, np.inf, raw)
    dist = raw - 2.0 * bulge
    with np.errstate(invalid="ignore", divide="ignore"):
        limit = 0.1 / kappa
        room = np.minimum(0.5 * np.min(raw, axis=1), limit)  # the step if no bulge hid anything
    room = np.where(np.isfinite(room), room, 0.0)
    step = _best_steps(dist, limit, p, normal, valid)
    order = np.argsort(-room)
    for start in range(0, len(order), _REFINE):  # bounded: every candidate once at most
        rows = order[start : start + _REFINE]
        if not room[rows[0]] > 0 or (step is not None and step[0] >= 0.1 * room[rows[0]]):
            break
        sub = dist[rows]
        i, j = np.nonzero(sub < np.min(raw[rows], axis=1, keepdims=True))
        sub[i, j] = _curve_distance(
            edges, p[rows][i], seg_edge[j], t0[j] + u[rows][i, j] * (t1[j] - t0[j]), t0[j], t1[j]
        )
        refined = _best_steps(sub, limit[rows], p[rows], normal[rows], valid)
        if refined is not None and (step is None or refined[0] > step[0]):
            step = refined
    return None if step is None else step[2]


_REFINE = 4  # candidates whose distances face_point takes on the curves at a time


def _best_steps(dist, limit, p, normal, valid):
    """The longest step off the candidates (half the clearance, at most ``limit``), valid first.

    Returns (step, candidate index, point), or None if no step is positive.
    """
    with np.errstate(invalid="ignore"):
        step = np.minimum(0.5 * np.min(dist, axis=1), limit)
        q = p + step[:, None] * normal
    ok = np.flatnonzero(np.isfinite(step) & (step > 0) & np.all(np.isfinite(q), axis=1))
    if ok.size == 0:
        return None
    pick = ok[valid(q[ok])]
    pick = pick if pick.size else ok
    best = int(pick[np.argmax(step[pick])])
    return float(step[best]), best, q[best]


def _window_point(window, valid):
    """A point of the window when no curve is drawn in it: a valid one of a grid if any, else its centre."""
    gx, gy = np.meshgrid(*(np.linspace(lo, hi, 21)[1:-1] for lo, hi in window.T))
    grid = np.stack([gx.ravel(), gy.ravel()], axis=-1)
    good = grid[valid(grid)]
    centre = window.mean(axis=0)
    return good[np.argmin(np.hypot(*(good - centre).T))] if len(good) else centre


def _rectangle(window):
    (x0, y0), (x1, y1) = window
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])


def _window(samples, fallback):
    """The box around every curve, widened by a tenth of its larger side on each side."""
    pts = np.concatenate([p for _, p in samples]) if samples else np.asarray(fallback, dtype=float)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    margin = 0.1 * max(float(np.max(hi - lo)), 1e-3 * float(np.max(np.abs(pts))))  # to the drawing's scale
    return np.array([lo - margin, hi + margin])


def arrangement(branches, fallback, exact):
    """Samples, graph and faces of the curves; the window.

    ``exact``: the vertices (links, crossings) of the branches, given by the caller (a slice
    or a section of :mod:`symmetric3rpr.cells`); their parameters are added to the knots. A
    link is ``((b1, s1), (b2, s2))``, a vertex at ``branches[b1].func(s1)``; a crossing is
    ``((b1, s1), (b2, s2), point, *more)``, ``more`` further ``(b, s)`` through the same
    point (e.g. a self-crossing of a curve on a line of the boundary).
    """
    links, crossings = exact
    branches = _with_knots(
        branches, [w for lk in links for w in lk] + [w for cr in crossings for w in (*cr[:2], *cr[3:])]
    )
    coarse = [br.func(np.linspace(br.lo, br.hi, 200)) for br in branches]
    box = np.concatenate(coarse) if coarse else np.asarray(fallback, dtype=float)
    size = float(np.hypot(*np.ptp(box, axis=0))) or 1.0
    samples = [_sample(br, _sampling_size(c, size)) for br, c in zip(branches, coarse, strict=True)]
    vertices, edges = _graph(branches, samples, links, crossings) if branches else (np.empty((0, 2)), [])
    edges = [e for e in edges if len(e[2]) > 2 or np.any(e[2][0] != e[2][-1])]
    window = _window(samples, fallback)
    faces, face_of = _faces(vertices, edges)
    return edges, faces, face_of, window
