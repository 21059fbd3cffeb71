"""The least stroke of a change of assembly mode (issue 21's design chart): strokes.admissible_stroke,
mode_pair_strokes, mode_change_stroke and mode_change_chart.

Checked against methods that do not use the closed form of rho_star nor its peaks:

* rho_star(psi) against a brute-force minimisation over a grid of r of the legs at g = 0 (from
  m.leg_lengths_squared), on the side of Gamma given by m.jacobian_determinant, and against the
  admissible interval of r (admissible_r: not empty exactly when rho_max > rho_star);
* each pair's stroke against least_stroke (bisection on same_component, the arcs of w > 0);
* the chart's value against reachable_modes just above it (a pair of one aspect joined) and just
  below it (none joined);
* the example's threshold at rho^2 = (4, 4, 4) against a bottleneck flood fill of a (psi, r) grid
  of the workspace whose cells cost the longest leg at g -> 0 (no reduction to arcs of psi).

Tolerances come from the problem: the grid spacings times a bound of the slopes, the zooms'
resolution (2 pi / PSI_SAMPLES / 16**6 rad) times the slope of rho_star, least_stroke's bracket.
"""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from matplotlib.collections import QuadMesh

from symmetric3rpr import Manipulator, mode_change_stroke
from symmetric3rpr import strokes as sk
from symmetric3rpr.cells import slice_cells, solution_count
from symmetric3rpr.plotting.strokes import draw_mode_change_chart, fig_mode_change_chart
from symmetric3rpr.plotting.style import CONTENT_WIDTH_PX, MIN_TEXT_PX

from ._plotting_helpers import line_with_data, new_axes, visible_texts
from .conftest import fewer_examples, geometries

TWO_PI = 2 * np.pi
EPS = np.finfo(float).eps
ZOOM = TWO_PI / sk.PSI_SAMPLES / 16**6  # the zooms' last spacing (module docstring)


def size(m):
    return max(m.b, abs(m.d), abs(m.h))


def slopes(m, n=1 << 16):
    """The largest |a_j'(psi)| and |r_Gamma'(psi)|, by finite differences on a fine grid (doubled)."""
    psi = np.linspace(0.0, TWO_PI, n + 1)
    a2, a3 = m.axis_offsets(psi)
    step = psi[1] - psi[0]
    d = [np.max(np.abs(np.diff(f))) / step for f in (a2, a3, m.critical_r(psi))]
    return 2.0 * max(d[0], d[1]), 2.0 * d[2]


def slope(m):
    """A bound of |d rho_star / d psi|: rho_star is a maximum of differences of a_j and of 2 (a_j - r_Gamma)."""
    offsets, gamma = slopes(m)
    return 2.0 * (offsets + gamma)


def resolution(m, value):
    """What separates the package's value from the truth: the zooms' resolution times the slope of
    rho_star, and the rounding of the legs (relative eps, times 256 for the formulas)."""
    return 8.0 * slope(m) * ZOOM + 256.0 * EPS * max(value, size(m))


def regular_modes(m, rho_sq):
    """Rows of m.direct_kinematics(rho_sq) with their aspect (0 for NaN or singular rows)."""
    sols = m.direct_kinematics(rho_sq)
    ok = ~np.isnan(sols[:, 0])
    dist = np.full(6, -1.0)
    dist[ok] = np.min(np.abs([sols[ok, 2], sols[ok, 1] - m.critical_r(sols[ok, 0])]), axis=0)
    regular = dist > 1e-7 * size(m)
    asp = np.zeros(6, dtype=int)
    asp[regular] = np.sign(m.jacobian_determinant(*sols[regular].T)).astype(int)
    return sols, asp


# ------------------------------------------------------------------ rho_star itself
@fewer_examples(4, floor=12)
@given(geometries(), st.floats(0.0, TWO_PI), st.sampled_from([1, -1]))
def test_admissible_stroke_is_the_least_leg_at_g_zero(m, psi, aspect):
    """rho_star(psi) = 2 inf over r on the aspect's side of max_j |a_j - r|, by brute force: the
    longest leg at g = 0 (m.leg_lengths_squared), minimised over a grid of r whose det J (at a small
    g > 0) has the aspect's sign. The grid's spacing bounds the error (the legs' slope in r is 2)."""
    value = float(sk.admissible_stroke(m, psi, aspect))
    span = 4.0 * size(m) + abs(float(m.critical_r(psi)))
    r = np.linspace(-span, span, 400_001)
    legs = np.sqrt(np.max(m.leg_lengths_squared(psi, r, 0.0), axis=-1))
    side = np.sign(m.jacobian_determinant(psi, r, 1.0)) == aspect
    brute = float(np.min(legs[side]))
    spacing = r[1] - r[0]
    assert brute - 2.0 * spacing - resolution(m, value) <= value <= brute + resolution(m, value)


@fewer_examples(4, floor=12)
@given(geometries(), st.floats(0.0, TWO_PI), st.sampled_from([1, -1]), st.floats(0.2, 5.0))
def test_admissible_stroke_is_where_the_interval_of_r_opens(m, psi, aspect, factor):
    """admissible_r's interval (the module's conditions, pair by pair) is not empty exactly when
    rho_max > rho_star, away from equality by the rounding of the bounds."""
    star = float(sk.admissible_stroke(m, psi, aspect))
    top = star * factor
    lo, hi = sk.admissible_r(m, psi, (0.0, top), aspect)
    if abs(top - star) > 1e3 * EPS * max(top, size(m)):
        assert bool(hi > lo) == (top > star)


def test_admissible_stroke_symmetry():
    """rho_star(psi + pi) of one aspect is rho_star(psi) of the other ((psi, r, g) = (psi + pi, -r, -g))."""
    for m in (Manipulator(1, 0, 1), Manipulator(1.3, 2.2, -0.7)):
        psi = np.linspace(0, TWO_PI, 97)
        a, b = sk.admissible_stroke(m, psi, 1), sk.admissible_stroke(m, psi + np.pi, -1)
        assert np.allclose(a, b, rtol=0, atol=64 * EPS * size(m))


# ------------------------------------------------------------------ against least_stroke
def check_pairs_against_least_stroke(m, rho_sq):
    """Each pair of regular modes of one aspect: least_stroke brackets mode_pair_strokes' value."""
    sols, asp = regular_modes(m, rho_sq)
    table = sk.mode_pair_strokes(m, rho_sq)
    checked = 0
    for i in range(6):
        for j in range(6):
            if i == j or asp[i] == 0 or asp[i] != asp[j]:
                assert np.isnan(table[i, j])
                continue
            if j < i:
                continue
            value = table[i, j]
            joined, apart = sk.least_stroke(m, sols[i], sols[j])
            tol = resolution(m, value)
            assert apart - tol <= value <= joined + tol, (i, j, value, joined, apart)
            checked += 1
    assert np.array_equal(np.isnan(table), np.isnan(table.T))
    assert np.allclose(table, table.T, equal_nan=True)
    return checked


def test_example_pairs_against_least_stroke():
    m = Manipulator(1, 0, 1)
    assert check_pairs_against_least_stroke(m, [4, 4, 4]) == 6  # three pairs in each aspect


@st.composite
def six_solution_points(draw):
    """A geometry and a joint point inside C, half of them with six solutions: the pose lies between
    Gamma and a characteristic curve (Section V), with g large enough."""
    m = draw(geometries())
    psi, g = draw(st.floats(-np.pi / 2, np.pi / 2)), draw(st.floats(0.05, 1.5))
    c = m.characteristic_r(psi)[draw(st.sampled_from([0, 1]))]
    r = m.critical_r(psi) + draw(st.floats(0.05, 0.95)) * (c - m.critical_r(psi))
    return m, m.leg_lengths_squared(psi, r, g)


@fewer_examples(10, floor=8)
@given(six_solution_points())
def test_pairs_against_least_stroke(case):
    m, rho_sq = case
    check_pairs_against_least_stroke(m, rho_sq)


# ------------------------------------------------------------------ against reachable_modes
def joined_pairs(groups, rows):
    """How many pairs of the rows (indices into the non-NaN rows) share a group."""
    label = {i: k for k, g in enumerate(groups) for i in g}
    return sum(label[a] == label[b] for x, a in enumerate(rows) for b in rows[:x])


def check_against_reachable_modes(m, rho_sq):
    """Just above the stroke a pair of one aspect is joined (every pair with every=True), just
    below none is (some pair is not): reachable_modes' arcs of w > 0, not the peaks of rho_star."""
    sols, asp = regular_modes(m, rho_sq)
    finite = ~np.isnan(sols[:, 0])
    index = np.cumsum(finite) - 1  # rows of direct_kinematics -> rows of reachable_modes
    aspects = [index[asp == a].tolist() for a in (1, -1)]
    legs = float(np.sqrt(np.max(rho_sq)))
    some, every = mode_change_stroke(m, rho_sq), mode_change_stroke(m, rho_sq, every=True)
    if max(len(rows) for rows in aspects) < 2:
        assert np.isnan(some) and np.isnan(every)
        return
    assert legs <= some <= every
    pairs = sum(len(r) * (len(r) - 1) // 2 for r in aspects)
    for value, wanted in ((some, 1), (every, pairs)):
        margin = 4.0 * resolution(m, value)
        above = sk.reachable_modes(m, rho_sq, (0.0, value + margin))
        assert sum(joined_pairs(above, rows) for rows in aspects) >= wanted
        if value - margin > legs * (1 + 4 * EPS):
            below = sk.reachable_modes(m, rho_sq, (0.0, value - margin))
            assert sum(joined_pairs(below, rows) for rows in aspects) < wanted
        elif value == legs:  # the point's own legs suffice
            at = sk.reachable_modes(m, rho_sq, (0.0, legs))
            assert sum(joined_pairs(at, rows) for rows in aspects) >= wanted


def test_example_against_reachable_modes():
    check_against_reachable_modes(Manipulator(1, 0, 1), np.array([4.0, 4.0, 4.0]))


@fewer_examples(5, floor=12)
@given(six_solution_points())
def test_against_reachable_modes(case):
    check_against_reachable_modes(*case)


# ------------------------------------------------------------------ the example's threshold
def bottleneck(cost, start, goal):
    """The least c such that the cells of cost <= c join start and goal (4-neighbours, psi periodic):
    cells added by increasing cost, joined by union-find, until start and goal meet."""
    k, n = cost.shape
    order = np.argsort(cost, axis=None)
    parent = np.arange(k * n)
    alive = np.zeros(k * n, dtype=bool)

    def find(x):
        root = x
        while parent[root] != root:
            root = parent[root]
        while parent[x] != root:
            parent[x], x = root, parent[x]
        return root

    for cell in order:
        if not np.isfinite(cost.flat[cell]):
            break
        alive[cell] = True
        i, j = divmod(int(cell), n)
        for ni, nj in (((i + 1) % k, j), ((i - 1) % k, j), (i, j + 1), (i, j - 1)):
            if 0 <= nj < n and alive[ni * n + nj]:
                parent[find(ni * n + nj)] = find(int(cell))
        if find(start) == find(goal):
            return float(cost.flat[cell])
    raise AssertionError("bottleneck: start and goal never meet")


def test_example_threshold_by_a_bottleneck_on_the_workspace():
    """At rho^2 = (4, 4, 4) of the paper's example, re-derived on a grid of the (psi, r) cylinder of
    aspect +1 (det J > 0 at g > 0): a cell's cost is its longest leg at g -> 0 (a path through it
    needs a stroke above that), the least stroke of a pair is max(2, the bottleneck of the grid
    between the modes). Grid error: at most the slope bound times the spacings."""
    m = Manipulator(1, 0, 1)
    sols, asp = regular_modes(m, [4, 4, 4])
    rows = np.flatnonzero(asp == 1)
    k, n = 2048, 512
    psi = np.arange(k) * (TWO_PI / k)
    r = np.linspace(-1.2, 1.2, n)  # a leg at most 2.4 needs |r - a_1| = |r| < 1.2
    P, R = np.meshgrid(psi, r, indexing="ij")
    cost = np.sqrt(np.max(m.leg_lengths_squared(P, R, 0.0), axis=-1))
    cost[np.sign(m.jacobian_determinant(P, R, 1.0)) != 1] = np.inf
    canon = np.where(sols[:, 2:3] < 0, sols * [1, -1, -1] + [np.pi, 0, 0], sols)
    cells = [
        int(np.rint(np.mod(canon[i, 0], TWO_PI) / (TWO_PI / k)) % k) * n
        + int(np.rint((canon[i, 1] + 1.2) / (r[1] - r[0])))
        for i in rows
    ]
    grid = [max(2.0, bottleneck(cost, cells[a], cells[b])) for a in range(3) for b in range(a)]
    # a path's cost moves by at most 2 |a_j'| dpsi + 2 dr between neighbours (the legs 2 |a_j - r|),
    # and the grid's side of Gamma is within |r_Gamma'| dpsi + dr of the true one
    offsets, gamma = slopes(m)
    dpsi, dr = TWO_PI / k, r[1] - r[0]
    tol = 2.0 * (offsets * dpsi + dr) + 2.0 * (gamma * dpsi + dr)
    some, every = mode_change_stroke(m, [4, 4, 4]), mode_change_stroke(m, [4, 4, 4], every=True)
    assert abs(some - min(grid)) <= tol and abs(every - max(grid)) <= tol
    assert some == 2.0  # two modes of each aspect join inside the point's own legs
    assert 2.2 < every < 2.5  # issue 21: split at 2.2, joined at 2.5
    table = sk.mode_pair_strokes(m, [4, 4, 4])
    assert np.allclose(
        sorted(table[np.ix_(rows, rows)][np.triu_indices(3, 1)]), sorted(grid), rtol=0, atol=tol
    )


# ------------------------------------------------------------------ shapes and the chart
def test_vectorised_like_point_by_point():
    m = Manipulator(1.3, 2.2, 2.5)
    rng = np.random.default_rng(21)
    pts = rng.uniform(0.0, 30.0, (4, 5, 3))
    out = mode_change_stroke(m, pts)
    assert out.shape == (4, 5)
    each = np.array([mode_change_stroke(m, p) for p in pts.reshape(-1, 3)]).reshape(4, 5)
    assert np.array_equal(np.isnan(out), np.isnan(each))
    assert np.allclose(out, each, equal_nan=True, rtol=0, atol=0)
    assert sk.mode_pair_strokes(m, pts).shape == (4, 5, 6, 6)
    assert mode_change_stroke(m, np.zeros((0, 3))).shape == (0,)


def test_chart_of_the_example():
    """The chart's points are the grid points of the six-solution cell (solution_count 6 there, and
    inside the cell's polygon), its values mode_change_stroke's there, NaN elsewhere."""
    m = Manipulator(1, 0, 1)
    chart = sk.mode_change_chart(m, 4.0, samples=41)
    x, y = np.meshgrid(chart["rho2_sq"], chart["rho3_sq"])
    pts = np.stack([np.full_like(x, 4.0), x, y], axis=-1)
    inside = chart["inside"]
    # the grid points count the cell's area to its perimeter times a spacing (the cell is the deltoid)
    (cell,) = [c for c in slice_cells(m, 4.0) if c.count == 6]
    dx, dy = np.diff(chart["rho2_sq"][:2])[0], np.diff(chart["rho3_sq"][:2])[0]
    ring = cell.boundary[0]
    perimeter = np.sum(np.linalg.norm(np.diff(np.vstack([ring, ring[:1]]), axis=0), axis=1))
    assert abs(inside.sum() * dx * dy - cell.area) <= perimeter * (dx + dy)
    assert np.all(solution_count(m, pts[inside]) == 6)
    assert np.all(np.isnan(chart["stroke"][~inside])) and np.all(np.isfinite(chart["stroke"][inside]))
    assert np.array_equal(chart["stroke"][inside], mode_change_stroke(m, pts[inside]))
    assert np.array_equal(chart["every"][inside], mode_change_stroke(m, pts[inside], every=True))
    assert np.array_equal(chart["legs"][inside], np.sqrt(np.max(pts[inside], axis=-1)))
    assert np.array_equal(chart["legs_suffice"], chart["stroke"] == chart["legs"])


def test_chart_refuses_a_slice_without_six_solutions():
    with pytest.raises(ValueError, match="rho1_sq"):
        sk.mode_change_chart(Manipulator(1.0, -0.7, 0.4), 1e-4)  # cells of 0, 2 and 4 solutions only
    m = Manipulator(1, 0, 1)
    with pytest.raises(ValueError, match="samples"):
        sk.mode_change_chart(m, 4.0, samples=1)
    with pytest.raises(TypeError, match="every"):
        mode_change_stroke(m, [4, 4, 4], every=1)
    with pytest.raises(ValueError, match="rho_sq"):
        mode_change_stroke(m, [-1, 4, 4])


# ------------------------------------------------------------------ the figure (plotting.strokes)
def test_fig_mode_change_chart_shades_the_chart():
    """Each panel's mesh holds the chart's values (NaN outside the cells), the cells are outlined,
    one colour scale for all panels, every text readable (the book's size rule)."""
    m = Manipulator(1, 0, 1)
    fig = fig_mode_change_chart(m, (1.0, 4.0), samples=31)
    panels = fig.axes[:4]  # the subplots, then the colour bar
    charts = [sk.mode_change_chart(m, c, samples=31) for c in (1.0, 4.0)]
    meshes = [next(c for c in ax.collections if isinstance(c, QuadMesh)) for ax in panels[:4]]
    for mesh, (chart, key) in zip(meshes, [(c, k) for c in charts for k in ("stroke", "every")], strict=True):
        shown = np.ma.filled(np.ma.masked_invalid(mesh.get_array()).astype(float), np.nan).reshape(31, 31)
        assert np.array_equal(np.isnan(shown), np.isnan(chart[key]))
        assert np.allclose(shown, chart[key], equal_nan=True, rtol=0, atol=0)
    assert len({(mesh.norm.vmin, mesh.norm.vmax) for mesh in meshes}) == 1
    for ax, chart in zip(panels[::2], charts, strict=True):
        ring = chart["boundaries"][0][0]
        assert line_with_data(ax, np.vstack([ring, ring[:1]])) is not None
    scale = CONTENT_WIDTH_PX / (fig.get_figwidth() * 72.0)
    assert min(t.get_fontsize() * scale for t in visible_texts(fig)) >= MIN_TEXT_PX
    with pytest.raises(ValueError, match="key"):
        draw_mode_change_chart(new_axes(), charts[0], "some")
    with pytest.raises(ValueError, match="rho1_sq"):
        fig_mode_change_chart(m, [1.0] * 5)
