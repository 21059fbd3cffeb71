r"""The planar arrangement of parametrised curves: their graph, its faces and a point in each.

The cells of a slice or section (:mod:`symmetric3rpr.cells`) are the faces of the planar
graph drawn by pieces of :math:`S_1`, :math:`S_2` and :math:`C`. This module knows nothing of
the manipulator: a curve is a :class:`_Branch`, a function from parameters to points of the
plane with its parameter range and its *knots* (the parameters that must be vertices: cusps,
arc ends, crossings given exactly by the caller). From the branches and their vertices it
builds the graph (every branch cut at its vertices), orders the half-edges around each vertex,
traces the faces by a half-edge traversal, and gives each face its area and a point strictly
inside it.

Where the polylines matter and where they do not. Each edge is also sampled as a polyline
(refined where it turns, graded toward its knots), used to draw it, to find crossings that
the caller does not give exactly (:func:`_crossings`), and to place holes in their faces. The
areas and the points inside the faces are computed on the curves themselves.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

_N_BASE = 360  # samples of a curve over a parameter range of length 2 pi, before refinement
_TURN = 0.05  # largest turning angle (rad) between consecutive segments, away from cusps
_GRADE = 0.7  # ratio of the samples graded toward a vertex of a curve (cusp, arc end)
_GRADE_STEPS = 26  # down to 1e-4 of the sampling step
_PASSES = 10  # refinement passes
_NEWTON_STEPS = 40
_PARAM_TOL = 1e-9  # parameters closer than this are one point of a curve
_MERGE_TOL = 1e-7  # relative to the window: intersections this close to a known vertex are it

@dataclass(frozen=True)
class _Branch:
    """A parametrised piece of S1 or S2: ``func`` maps parameters (n,) to points (n, 2)."""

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



def _wrap_into(branch_lo, period, s):
    """Parameters of a closed curve reduced into [lo, lo + period)."""
    out = branch_lo + np.mod(np.asarray(s, dtype=float) - branch_lo, period)
    return np.where(out >= branch_lo + period, branch_lo, out)



def _distinct(values):
    """Sorted values with those within ``_PARAM_TOL`` of a previous one removed."""
    out = []
    for v in sorted(float(x) for x in values):
        if not out or v - out[-1] > _PARAM_TOL:
            out.append(v)
    return tuple(out)



def _canonical(branch, s):
    """Parameters of ``branch``: wrapped into [lo, hi) if closed, clipped to [lo, hi] if not."""
    if branch.closed:
        return _wrap_into(branch.lo, branch.period, s)
    return np.clip(s, branch.lo, branch.hi)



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



def _segments(samples, branches):
    """All segments of all polylines: endpoints, branch, index, parameters at both ends."""
    P, Q, bid, idx, s0, s1, nseg = [], [], [], [], [], [], []
    for b, ((s, p), br) in enumerate(zip(samples, branches, strict=True)):
        if br.closed:
            q, t = np.roll(p, -1, axis=0), np.append(s[1:], s[0] + br.period)
        else:
            p, q, t, s = p[:-1], p[1:], s[1:], s[:-1]
        P.append(p)
        Q.append(q)
        bid.append(np.full(len(p), b))
        idx.append(np.arange(len(p)))
        s0.append(s)
        s1.append(t)
        nseg.append(np.full(len(p), len(p)))
    return tuple(np.concatenate(v) for v in (P, Q, bid, idx, s0, s1, nseg))



def _candidate_crossings(segs, closed):
    """Pairs of segments that intersect, found by a sweep in x; with their local parameters."""
    P, Q, bid, idx, s0, s1, nseg = segs
    order = np.argsort(np.minimum(P[:, 0], Q[:, 0]), kind="stable")
    P, Q, bid, idx, s0, s1, nseg = (v[order] for v in segs)
    lo, hi = np.minimum(P, Q), np.maximum(P, Q)
    pairs_i, pairs_j = [], []
    n = len(P)
    for start in range(0, n, 512):
        rows = np.arange(start, min(n, start + 512))
        stop = int(np.searchsorted(lo[:, 0], hi[rows, 0].max(), side="right"))
        cols = np.arange(start, max(stop, start + 1))
        ov = (cols[None, :] > rows[:, None]) & (lo[None, cols, 0] <= hi[rows, None, 0])
        ov &= (lo[None, cols, 1] <= hi[rows, None, 1]) & (hi[None, cols, 1] >= lo[rows, None, 1])
        i, j = np.nonzero(ov)
        pairs_i.append(rows[i])
        pairs_j.append(cols[j])
    i, j = np.concatenate(pairs_i), np.concatenate(pairs_j)
    gap = np.abs(idx[i] - idx[j])
    same = bid[i] == bid[j]
    adjacent = same & ((gap <= 1) | (closed[bid[i]] & (gap == nseg[i] - 1)))
    i, j = i[~adjacent], j[~adjacent]
    d1, d2, w = Q[i] - P[i], Q[j] - P[j], P[j] - P[i]
    den = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
    with np.errstate(invalid="ignore", divide="ignore"):
        t = (w[:, 0] * d2[:, 1] - w[:, 1] * d2[:, 0]) / den
        u = (w[:, 0] * d1[:, 1] - w[:, 1] * d1[:, 0]) / den
    eps = 1e-9
    hit = (den != 0) & (t >= -eps) & (t <= 1 + eps) & (u >= -eps) & (u <= 1 + eps)
    i, j, t, u = i[hit], j[hit], t[hit], u[hit]
    return bid[i], s0[i] + t * (s1[i] - s0[i]), bid[j], s0[j] + u * (s1[j] - s0[j])



def _derivative(func, s, h=1e-6):
    return (func(s + h) - func(s - h)) / (2.0 * h)



def _newton_crossings(fa, fb, sa, sb):
    """Newton's method on the two parameters of f_a(s_a) = f_b(s_b), vectorised."""
    for _ in range(_NEWTON_STEPS):
        F = fa(sa) - fb(sb)
        da, db = _derivative(fa, sa), _derivative(fb, sb)
        det = db[:, 0] * da[:, 1] - da[:, 0] * db[:, 1]
        with np.errstate(invalid="ignore", divide="ignore"):
            step_a = -(-db[:, 1] * F[:, 0] + db[:, 0] * F[:, 1]) / det
            step_b = -(-da[:, 1] * F[:, 0] + da[:, 0] * F[:, 1]) / det
        ok = np.isfinite(step_a) & np.isfinite(step_b)
        step_a, step_b = np.clip(np.where(ok, step_a, 0.0), -0.05, 0.05), np.clip(np.where(ok, step_b, 0.0), -0.05, 0.05)
        sa, sb = sa + step_a, sb + step_b
        small = np.abs(step_a) + np.abs(step_b) < 1e-13 * (1.0 + np.abs(sa) + np.abs(sb))
        if np.all(small):
            break
    # Converged quadratically: a transversal crossing. Near a cusp or a tangency Newton
    # creeps (linearly) toward the point where the curves touch; that is no crossing.
    residual = np.hypot(*(fa(sa) - fb(sb)).T)
    return sa, sb, np.where(small & ok, residual, np.inf)



def _locate(branch, point):
    """The parameter of a point lying on a branch: nearest sample, then Gauss-Newton."""
    s = branch.lo + branch.period * np.arange(2001) / 2000.0
    s = float(s[np.argmin(np.sum((branch.func(s) - point) ** 2, axis=-1))])
    for _ in range(30):
        d = _derivative(branch.func, np.array([s]))[0]
        step = -float(np.dot(branch.func(np.array([s]))[0] - point, d) / max(np.dot(d, d), 1e-300))
        s = float(_canonical(branch, np.array([s + step]))[0])
        if abs(step) < 1e-15 * (1.0 + abs(s)):
            break
    return s



def _with_knots(branches, where):
    """The branches with the parameters ``where`` (pairs (branch, parameter)) added to their knots."""
    extra = {}
    for b, x in where:
        extra.setdefault(b, []).append(x)
    return [
        _Branch(br.surface, br.func, br.lo, br.hi, br.closed, _distinct(list(br.knots) + extra.get(b, [])), br.excess)
        for b, br in enumerate(branches)
    ]



def _with_meets(branches, meets):
    """S2 branches with the points where S1 meets them as knots; the vertex links of the meets."""
    links = []
    s2 = [b for b, br in enumerate(branches) if br.surface == "S2"]
    for b1, s1 in meets:
        point = branches[b1].func(np.array([s1]))[0]
        dist = {b: np.min(np.sum((branches[b].func(np.linspace(branches[b].lo, branches[b].hi, 400)) - point) ** 2, axis=-1)) for b in s2}
        b2 = min(dist, key=dist.get)
        links.append(((b1, s1), (b2, _locate(branches[b2], point))))
    return _with_knots(branches, [lk[1] for lk in links]), links



def _crossings(branches, samples, size, known):
    """All intersections of the branches, refined by Newton; those at known vertices are dropped.

    Returns
    -------
    list of ((b1, s1), (b2, s2), point)
    """
    closed = np.array([br.closed for br in branches])
    ba, sa, bb, sb = _candidate_crossings(_segments(samples, branches), closed)
    found = []
    for pair in sorted({(int(x), int(y)) for x, y in zip(ba, bb, strict=True)}):
        sel = (ba == pair[0]) & (bb == pair[1])
        A, B = branches[pair[0]], branches[pair[1]]
        xa, xb, res = _newton_crossings(A.func, B.func, sa[sel], sb[sel])
        good = res < 1e-9 * size
        for br, x in ((A, xa), (B, xb)):
            if not br.closed:
                good &= (x >= br.lo - _PARAM_TOL) & (x <= br.hi + _PARAM_TOL)
        if pair[0] == pair[1]:
            gap = np.abs(xa - xb) if not A.closed else np.abs(np.mod(xa - xb + A.period / 2, A.period) - A.period / 2)
            good &= gap > 1e-6
        xa, xb = _canonical(A, xa[good]), _canonical(B, xb[good])
        for u, v, p in zip(xa, xb, A.func(xa), strict=True):
            if any(np.hypot(*(p - q)) < _MERGE_TOL * size for q in known):
                continue
            if any(np.hypot(*(p - q[2])) < 1e-9 * size for q in found):
                continue
            found.append(((pair[0], float(u)), (pair[1], float(v)), p))
    return found



def _graph(branches, samples, links, crossings):
    """Vertices and edges: every branch cut at its vertices (knots and crossings).

    Returns
    -------
    vertices : ndarray (nv, 2)
    edges : list of (v_start, v_end, polyline (k, 2), surface, (func, s_start, s_end))
    """
    vertices, entries = [], [[] for _ in branches]

    def add(point, *where):
        vertices.append(np.asarray(point, dtype=float))
        for b, s in where:
            entries[b].append((s, len(vertices) - 1))

    for (b1, s1), (b2, s2) in links:
        add(branches[b1].func(np.array([s1]))[0], (b1, s1), (b2, s2))
    for (b1, s1), (b2, s2), point in crossings:
        add(point, (b1, s1), (b2, s2))
    for b, br in enumerate(branches):
        taken = [s for s, _ in entries[b]]
        for k in br.knots:  # cusps and other knots that are not meets
            if not any(abs(k - t) <= _PARAM_TOL for t in taken):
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
            inner = (ss > sa + _PARAM_TOL) & (ss < sb - _PARAM_TOL)
            poly = np.concatenate([vertices[va][None], pp[inner], vertices[vb][None]])
            edges.append((va, vb, poly, br.surface_between(sa, sb), (br.func, sa, sb)))
    return np.array(vertices), edges



_EXIT_FRACTIONS = np.concatenate([[0.0], np.logspace(-13, 0, 261)])  # graded toward the vertex



def _exit_angles(vertices, edges):
    """Angle at which each half-edge leaves its vertex, measured where it first leaves a small circle.

    Half-edge ``2e`` runs along edge ``e``, ``2e + 1`` against it. Curves tangent at a vertex
    (an arc of S1 ending on S2) leave it in the same direction: the angles are taken where
    each half-edge first reaches the distance ``eps`` from the vertex, ``eps`` a third of the
    smallest reach of the half-edges there, where they are apart. Each half-edge is evaluated
    on its own curve at parameters graded geometrically toward the vertex (down to
    :math:`10^{-13}` of the edge), not read off the polyline, so that a tiny edge or a tangency
    is resolved.
    """
    polys, walks = [], []
    for _, _, poly, _, (func, sa, sb) in edges:
        polys += [poly, poly[::-1]]
        walks += list(func(np.concatenate([sa + (sb - sa) * _EXIT_FRACTIONS, sb + (sa - sb) * _EXIT_FRACTIONS])).reshape(2, -1, 2))
    origin = np.array([e[k] for e in edges for k in (0, 1)])
    reach = np.array([np.max(np.hypot(*(walk - walk[0]).T)) for walk in walks])
    eps = np.full(len(vertices), np.inf)
    np.minimum.at(eps, origin, reach / 3.0)
    angles = np.empty(len(polys))
    for h, walk in enumerate(walks):
        dist = np.hypot(*(walk - walk[0]).T)
        k = max(int(np.argmax(dist >= eps[origin[h]])), 1)
        d0, d1 = dist[k - 1], dist[k]
        t = (eps[origin[h]] - d0) / (d1 - d0) if d1 > d0 else 1.0
        point = walk[k - 1] + t * (walk[k] - walk[k - 1])
        angles[h] = np.arctan2(*(point - walk[0])[::-1])
    return polys, origin, angles



def _cycles(vertices, edges):
    """The boundary cycles of the faces, by a half-edge traversal (each face on the left)."""
    polys, origin, angles = _exit_angles(vertices, edges)
    n = len(polys)
    around = {}
    for h in np.lexsort((angles, origin)):
        around.setdefault(int(origin[h]), []).append(int(h))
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



def _shoelace(poly):
    """Signed area of a closed polygon (first point not repeated): positive if counterclockwise."""
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))



def _inside(points, poly):
    """Whether points (n, 2) are inside a closed polygon, by the crossing number."""
    x, y = points[:, 0:1], points[:, 1:2]
    a, b = poly[None, :, :], np.roll(poly, -1, axis=0)[None, :, :]
    ya, yb = a[..., 1], b[..., 1]
    straddle = (ya > y) != (yb > y)
    with np.errstate(invalid="ignore", divide="ignore"):
        xc = a[..., 0] + (y - ya) * (b[..., 0] - a[..., 0]) / (yb - ya)
    return np.count_nonzero(straddle & (x < xc), axis=1) % 2 == 1



def _distance(points, rings):
    """Distance from points (n, 2) to the closed polygons ``rings``."""
    a = np.concatenate(rings)
    d = np.concatenate([np.roll(r, -1, axis=0) for r in rings]) - a
    w = points[:, None, :] - a[None]
    t = np.clip(np.sum(w * d, axis=-1) / np.maximum(np.sum(d * d, axis=-1), 1e-300), 0.0, 1.0)
    return np.min(np.hypot(*(w - t[..., None] * d).transpose(2, 0, 1)), axis=1)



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



def _faces(vertices, edges):
    """Faces of the planar graph: bounded ones (outer cycle and holes), then the unbounded one.

    A connected component's outer boundary is its one clockwise cycle; it is a hole of the
    smallest bounded face of another component that contains it, or of the unbounded face.

    Returns
    -------
    faces : list of dict(outer=ring or None, holes=[rings], halfedges=[...])
        The unbounded face is last, with ``outer`` None.
    face_of : dict half-edge -> face index
    """
    if not edges:
        return [{"outer": None, "holes": [], "halfedges": []}], {}
    polys, cycles = _cycles(vertices, edges)
    rings = [np.concatenate([polys[h][:-1] for h in c]) for c in cycles]
    areas = [_shoelace(r) for r in rings]
    comp = _components(len(vertices), edges)
    cyc_comp = [comp[edges[c[0] // 2][c[0] % 2]] for c in cycles]
    bounded = [i for i, a in enumerate(areas) if a > 0]
    index = {c: f for f, c in enumerate(bounded)}
    faces = [{"outer": rings[c], "holes": [], "halfedges": list(cycles[c])} for c in bounded]
    faces.append({"outer": None, "holes": [], "halfedges": []})
    for i, a in enumerate(areas):
        if a > 0:
            continue
        probe = rings[i][:1]
        hosts = [c for c in bounded if cyc_comp[c] != cyc_comp[i] and _inside(probe, rings[c])[0]]
        host = index[min(hosts, key=lambda c: areas[c])] if hosts else len(faces) - 1
        faces[host]["holes"].append(rings[i])
        faces[host]["halfedges"] += cycles[i]
    face_of = {h: f for f, face in enumerate(faces) for h in face["halfedges"]}
    return faces, face_of



def _interior_point(outer, holes, window, valid):
    """A point strictly inside a face, far from its boundary: a step off an edge into the face.

    Candidates step to the left (into the face) of boundary segments by distances from the
    size of the face down to a thousandth of the segment, plus, for the unbounded face, a
    grid over the window; those in the face (point-in-polygon) and valid (a joint point)
    compete by their distance to the boundary.
    """
    rings = ([outer] if outer is not None else []) + list(holes)
    rings = rings or [_rectangle(window)]  # no curve at all (a section below the lowest nu)
    a = np.concatenate(rings)
    seg = np.concatenate([np.roll(r, -1, axis=0) for r in rings]) - a
    length = np.hypot(seg[:, 0], seg[:, 1])
    pick = np.unique(np.concatenate([np.argsort(length)[-24:], np.linspace(0, len(a) - 1, 24).astype(int)]))
    mid = a[pick] + 0.5 * seg[pick]
    normal = np.stack([-seg[pick, 1], seg[pick, 0]], axis=-1) / np.maximum(length[pick, None], 1e-300)
    area = abs(_shoelace(outer)) if outer is not None else float(np.prod(np.ptp(window, axis=0)))
    steps = np.concatenate([np.sqrt(area) * np.array([0.3, 0.1, 0.03, 0.01]), [0.0] * 6])
    rel = np.array([0.0] * 4 + [1.0, 0.3, 0.1, 0.03, 0.01, 0.001])
    dist = steps[None, :] + rel[None, :] * length[pick, None]
    cand = (mid[:, None, :] + dist[..., None] * normal[:, None, :]).reshape(-1, 2)
    if outer is None:
        gx, gy = np.meshgrid(*(np.linspace(lo, hi, 21)[1:-1] for lo, hi in window.T))
        cand = np.concatenate([cand, np.stack([gx.ravel(), gy.ravel()], axis=-1)])
        ok = _inside(cand, _rectangle(window))
    else:
        ok = _inside(cand, outer)
    for hole in holes:
        ok &= ~_inside(cand, hole)
    joint = ok & valid(cand)
    cand = cand[joint] if joint.any() else cand[ok]  # a face outside the joint space: any point
    if len(cand) == 0:
        return None
    clear = _distance(cand, rings)
    return cand[int(np.argmax(clear))]



def _rectangle(window):
    (x0, y0), (x1, y1) = window
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])



def _window(samples, fallback):
    """The box around every curve, widened by a tenth of its larger side on each side."""
    pts = np.concatenate([p for _, p in samples]) if samples else np.asarray(fallback, dtype=float)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    margin = 0.1 * max(float(np.max(hi - lo)), 1e-3 * max(1.0, float(np.max(np.abs(pts)))))
    return np.array([lo - margin, hi + margin])



def _arrangement(branches, meets, fallback, exact=None):
    """Samples, graph and faces of the curves; the window.

    ``exact``: the vertices (links, crossings) when they are known (a slice,
    :func:`_slice_vertices`); otherwise the meets are located on S2 and the crossings found on
    the polylines and refined by Newton's method (:func:`_crossings`).
    """
    if exact is None:
        branches, links = _with_meets(branches, meets)
        crossings = None
    else:
        links, crossings = exact
        branches = _with_knots(branches, [w for lk in links for w in lk] + [w for cr in crossings for w in cr[:2]])
    coarse = [br.func(np.linspace(br.lo, br.hi, 200)) for br in branches]
    box = np.concatenate(coarse) if coarse else np.asarray(fallback, dtype=float)
    size = float(np.hypot(*np.ptp(box, axis=0))) or 1.0
    samples = [_sample(br, size) for br in branches]
    if crossings is None:
        known = [br.func(np.array([k]))[0] for br in branches for k in br.knots]
        crossings = _crossings(branches, samples, size, known) if branches else []
    vertices, edges = _graph(branches, samples, links, crossings) if branches else (np.empty((0, 2)), [])
    edges = [e for e in edges if len(e[2]) > 2 or np.any(e[2][0] != e[2][-1])]
    faces, face_of = _faces(vertices, edges)
    return edges, faces, face_of, _window(samples, fallback)



