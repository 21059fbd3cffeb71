"""Changing assembly mode within a stroke (issue 21): reachable_modes, the stroke path, the least stroke.

Checked against methods that do not use the module's reduction to arcs of psi:

* a flood fill of a three-dimensional grid of the workspace (psi, r, g > 0), whose cells are
  admissible when m.leg_lengths_squared is inside the limits and m.jacobian_determinant has the
  aspect's sign: two modes joined on the grid must be joined by reachable_modes;
* two modes that reachable_modes separates have, in each direction around the circle of psi, an
  angle where a dense brute-force grid of (r, g) finds no admissible pose (a wall no path crosses);
* two modes that it joins are joined by a stroke path whose samples are inside the limits (the
  admissible box is convex in rho^2, so the joint segments are too) and whose every segment is
  replayed by the independent continuation of tests/segment_replay.py.
"""

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from symmetric3rpr import Manipulator, canonical_pose, minimal_stroke, plan_path
from symmetric3rpr import strokes as sk
from symmetric3rpr.segments import verify_segments

from .conftest import fewer_examples, geometries, pose_distance
from .segment_replay import replay_segments

TWO_PI = 2 * np.pi


# ----------------------------------------------------------- independent methods
def components(n, u, v):
    """Connected components of a graph on n nodes with edges (u, v): hooking and pointer jumping."""
    parent = np.arange(n)
    for _ in range(10 * n.bit_length() + 10):
        pu, pv = parent[u], parent[v]
        lo, hi = np.minimum(pu, pv), np.maximum(pu, pv)
        if not np.any(lo != hi):
            return parent
        np.minimum.at(parent, hi, lo)
        for _ in range(64):
            nxt = parent[parent]
            if np.array_equal(nxt, parent):
                break
            parent = nxt
    raise AssertionError("components: no convergence")


def inside(m, poses, lim, asp):
    """Admissible poses (..., 3): legs strictly inside the limits, det J of the aspect's sign."""
    rho = m.leg_lengths_squared(poses[..., 0], poses[..., 1], poses[..., 2])
    legs = np.all((rho > lim.lo_sq) & (rho < lim.hi_sq), axis=-1)
    return legs & (np.sign(m.jacobian_determinant(poses[..., 0], poses[..., 1], poses[..., 2])) == asp)


def grid_groups(m, modes, lim, asp, shape=(144, 48, 24)):
    """Component of each mode (g > 0 representatives) on a grid of the workspace; -1 if unattached.

    A mode is attached to the admissible corners of its grid cell that the straight segment from
    it reaches through admissible poses (checked at 16 points)."""
    half = float(np.max(np.sqrt(lim.hi_sq))) / 2
    psi = np.arange(shape[0]) * TWO_PI / shape[0]
    r = np.linspace(-half, half, shape[1])
    g = np.linspace(half / shape[2], half, shape[2])
    P, R, G = np.meshgrid(psi, r, g, indexing="ij")
    ok = inside(m, np.stack([P, R, G], -1), lim, asp)
    ids = np.arange(ok.size).reshape(shape)
    u, v = [], []
    for axis in range(3):
        other = np.roll(ids, -1, axis=axis)
        both = ok & np.roll(ok, -1, axis=axis)
        if axis:  # r and g do not wrap
            sl = [slice(None)] * 3
            sl[axis] = slice(-1, None)
            both[tuple(sl)] = False
        u.append(ids[both])
        v.append(other[both])
    parent = components(ok.size, np.concatenate(u), np.concatenate(v))
    out = []
    for p in modes:
        i = int(np.floor(np.mod(p[0], TWO_PI) / (TWO_PI / shape[0])))
        j = int(np.clip(np.searchsorted(r, p[1]) - 1, 0, shape[1] - 2))
        k = int(np.clip(np.searchsorted(g, p[2]) - 1, 0, shape[2] - 2))
        label = -1
        for di in (0, 1):
            for dj in (0, 1):
                for dk in (0, 1):
                    c = ((i + di) % shape[0], j + dj, k + dk)
                    corner = np.array([psi[c[0]] + (TWO_PI if c[0] < i else 0.0), r[c[1]], g[c[2]]])
                    s = np.linspace(0, 1, 16)[:, None]
                    if ok[c] and np.all(inside(m, p + s * (corner - p), lim, asp)):
                        label = int(parent[ids[c]])
        out.append(label)
    return out


def wall_is_empty(m, psi, lim, asp, n=600):
    """Brute force: no pose (psi, r, g > 0) on an n x n grid of (r, g) is admissible."""
    half = float(np.max(np.sqrt(lim.hi_sq))) / 2
    r = np.linspace(-half, half, n)
    g = np.linspace(half / n, half, n)
    R, G = np.meshgrid(r, g, indexing="ij")
    return not np.any(inside(m, np.stack([np.full_like(R, psi), R, G], -1), lim, asp))


def canonical(p):
    """The representative g > 0 with psi in [0, 2 pi)."""
    p = np.array(p, dtype=float)
    p = p * [1, -1, -1] + [np.pi, 0, 0] if p[2] < 0 else p
    return np.array([np.mod(p[0], TWO_PI), p[1], p[2]])


def check_separated(m, a, b, lim, asp):
    """Each way around the circle from a to b crosses an angle with no admissible pose (brute force)."""
    for sign in (1, -1):
        turn = np.mod(sign * (b[0] - a[0]), TWO_PI)
        psi = a[0] + sign * np.linspace(0, turn, 4097)
        lo, hi = sk.admissible_r(m, psi, lim, asp)
        k = int(np.argmin(hi - lo))
        if hi[k] - lo[k] > 0:  # the wall is between samples: find it more finely
            fine = a[0] + sign * np.linspace(max(k - 1, 0), min(k + 1, 4096), 4097) * turn / 4096
            lo, hi = sk.admissible_r(m, fine, lim, asp)
            k2 = int(np.argmin(hi - lo))
            psi, k = fine, k2
        assert hi[k] - lo[k] <= 0, "separated modes, but no wall between them"
        assert wall_is_empty(m, psi[k], lim, asp), "the wall has an admissible pose (brute force)"


def check_stroke_path(m, start, goal, lim, max_step=0.05):
    """A stroke path: inside the limits at every sample, verified on its segments, replayed."""
    poses, _ = sk.stroke_path(m, start, goal, lim, max_step, 1.0)
    rho = m.leg_lengths_squared(poses[:, 0], poses[:, 1], poses[:, 2])
    slack = 1e-12 * np.max(lim.hi_sq)
    assert np.all(rho >= lim.lo_sq - slack) and np.all(rho <= lim.hi_sq + slack)
    assert np.all(np.sign(m.jacobian_determinant(*poses.T)) == m.aspect(*start))
    np.testing.assert_allclose(poses[0], start)
    size = 1 + np.max(np.abs(poses))
    assert pose_distance(np.array(canonical_pose(*poses[-1])), np.array(canonical_pose(*goal))) < 1e-9 * size
    check = verify_segments(m, rho, poses)
    assert check.all_ok
    assert np.all(replay_segments(m, rho, poses)[0])
    return poses


def modes_of(m, rho_sq):
    sols = m.direct_kinematics(rho_sq)
    return sols[~np.isnan(sols[:, 0])]


def check_reachable(m, rho_sq, limits, grid=True):
    """reachable_modes against the grid, the walls and the stroke paths."""
    lim = sk.stroke_limits(limits)
    groups = sk.reachable_modes(m, rho_sq, limits)
    sols = modes_of(m, rho_sq)
    assert sorted(i for g in groups for i in g) == list(range(len(sols)))
    label = {i: k for k, g in enumerate(groups) for i in g}
    # singular rows (to the package's SINGULAR_TOL, scaled) are alone, the others have an aspect
    dist = np.min(np.abs([sols[:, 2], sols[:, 1] - m.critical_r(sols[:, 0])]), axis=0)
    singular = dist <= 1e-7 * max(m.b, abs(m.d), abs(m.h))
    for i in np.flatnonzero(singular):
        assert groups[label[i]] == (i,)
    asp = np.where(singular, 0, np.sign(m.jacobian_determinant(sols[:, 0], sols[:, 1], sols[:, 2])))
    for a in (1, -1):
        rows = np.flatnonzero(asp == a)
        if grid and len(rows) > 1:
            gl = grid_groups(m, [canonical(sols[i]) for i in rows], lim, a)
            for x in range(len(rows)):
                for y in range(x):
                    if gl[x] >= 0 and gl[x] == gl[y]:
                        assert label[rows[x]] == label[rows[y]], (
                            "joined on the grid, apart in reachable_modes"
                        )
        for x in range(len(rows)):
            for y in range(x):
                i, j = rows[x], rows[y]
                if label[i] == label[j]:
                    check_stroke_path(m, sols[i], sols[j], lim)
                else:
                    check_separated(m, canonical(sols[i]), canonical(sols[j]), lim, a)
    for i in range(len(sols)):
        for j in range(i):
            if asp[i] != asp[j] or asp[i] == 0:
                assert label[i] != label[j]
    return groups


# ------------------------------------------------------------ the paper's example
def test_confirmation_example():
    """Issue 21: at rho^2 = (4, 4, 4), legs <= 2.2 split the three solutions of an aspect into two
    groups, legs <= 2.5 join them. Confirmed by the grid, the walls and the paths."""
    m = Manipulator(1, 0, 1)
    sols = modes_of(m, [4, 4, 4])
    asp = m.aspect(sols[:, 0], sols[:, 1], sols[:, 2])
    tight = check_reachable(m, [4, 4, 4], (0, 2.2))
    loose = check_reachable(m, [4, 4, 4], (0, 2.5))
    for a in (1, -1):
        rows = set(np.flatnonzero(asp == a).tolist())
        assert len(rows) == 3
        assert len([g for g in tight if set(g) <= rows]) == 2
        assert len([g for g in loose if set(g) <= rows]) == 1
    # the grid alone joins them at 2.5 (a second method, not only consistent with the first)
    for a in (1, -1):
        rows = np.flatnonzero(asp == a)
        labels = grid_groups(m, [canonical(sols[i]) for i in rows], sk.stroke_limits((0, 2.5)), a)
        assert min(labels) >= 0 and len(set(labels)) == 1


def test_least_stroke_of_the_example():
    """The least stroke joining the example's two groups is where reachable_modes changes its answer."""
    m = Manipulator(1, 0, 1)
    sols = modes_of(m, [4, 4, 4])
    joined, apart = sk.least_stroke(m, sols[4], sols[0])
    assert apart < joined <= apart * (1 + 1e-3)
    assert 2.2 < apart and joined < 2.5
    assert len(sk.reachable_modes(m, [4, 4, 4], (0, joined))) == 2
    assert len(sk.reachable_modes(m, [4, 4, 4], (0, apart))) == 4
    check_stroke_path(m, sols[4], sols[0], sk.stroke_limits((0, joined)))


# ------------------------------------------------------------------ random cases
@st.composite
def cases(draw):
    """A geometry, a joint point and limits. Half the joint points are inside C (six solutions when
    g is large enough): the pose lies between Gamma and a characteristic curve (Section V)."""
    m = draw(geometries())
    psi, g = draw(st.floats(-np.pi / 2, np.pi / 2)), draw(st.floats(0.05, 1.5))
    if draw(st.booleans()):
        c = m.characteristic_r(psi)[draw(st.sampled_from([0, 1]))]
        r = m.critical_r(psi) + draw(st.floats(0.05, 0.95)) * (c - m.critical_r(psi))
    else:
        r = draw(st.floats(-1.5, 1.5))
    rho_sq = m.leg_lengths_squared(psi, r, g)
    legs = np.sqrt(rho_sq)
    kind = draw(st.sampled_from(["common", "tight", "per-leg", "rho_min"]))
    grow = draw(st.floats(1e-6, 1.0)) if kind == "tight" else draw(st.floats(0.01, 2.0))
    if kind == "per-leg":
        hi = legs * (1 + np.array([grow, draw(st.floats(0.01, 2.0)), draw(st.floats(0.01, 2.0))]))
        lo = legs * np.array([draw(st.floats(0.0, 0.99)) for _ in range(3)])
        limits = np.stack([lo, hi], axis=-1)
    else:
        top = float(np.max(legs)) * (1 + grow)
        low = float(np.min(legs)) * draw(st.floats(0.1, 0.999)) if kind == "rho_min" else 0.0
        limits = (low, top)
    return m, rho_sq, limits


@fewer_examples(20, floor=5)
@given(cases())
def test_reachable_modes_against_grid_walls_and_paths(case):
    m, rho_sq, limits = case
    check_reachable(m, rho_sq, limits)


# the thorough profile's case (session 13): the plan passes next to a cusp of Sigma_1, where the
# replay's end tolerance needed the distance to the other solutions (test below)
NEXT_TO_A_CUSP = (
    Manipulator(0.9281920462542477, 2.340136918344741, 2.699575500376949),
    np.array([6.241327914543589, 2.795166015625, 10.769519302915558]),
    (0.0, 6.563389155890593),
)


@fewer_examples(10, floor=5)
@given(cases())
@example(NEXT_TO_A_CUSP)
def test_least_stroke_is_where_they_join(case):
    """Joined at the least stroke, apart just below it; minimal_stroke's verified plan just above it
    (at the threshold the admissible poses join through a singular pose: the passage just above
    it is narrow, so the plan may need a stroke up to 4.8e-4 higher, its docstring)."""
    m, rho_sq, limits = case
    sols = modes_of(m, rho_sq)
    dist = np.min(np.abs([sols[:, 2], sols[:, 1] - m.critical_r(sols[:, 0])]), axis=0)
    sols = sols[dist > 1e-7 * max(m.b, abs(m.d), abs(m.h))]  # the regular ones
    if not len(sols):
        return
    asp = m.aspect(sols[:, 0], sols[:, 1], sols[:, 2])
    rows = np.flatnonzero(asp == asp[0])
    rho_min = np.asarray(limits)[..., 0] if np.ndim(limits) == 2 else limits[0]
    for j in rows[1:2]:
        joined, apart = sk.least_stroke(m, sols[0], sols[j], rho_min)
        assert joined <= apart * (1 + 1e-3)
        lo = np.broadcast_to(rho_min, (3,))
        assert sk.same_component(m, sols[0], sols[j], np.stack([lo, np.full(3, joined)], -1))
        if apart < joined:
            assert not sk.same_component(m, sols[0], sols[j], np.stack([lo, np.full(3, apart)], -1))
        rho_max, plan = minimal_stroke(m, sols[0], sols[j], rho_min=lo)
        assert joined <= rho_max <= joined * (1 + 4.8e-4 + 1e-12)
        assert rho_max <= apart * (1 + 1e-3) or apart == joined
        slack = 1e-12 * rho_max**2
        assert np.all(plan.rho_sq <= rho_max**2 + slack) and np.all(plan.rho_sq >= lo**2 - slack)
        assert np.all(replay_segments(m, plan.rho_sq, plan.poses)[0])


def test_the_replay_next_to_a_cusp_passes_the_plan_and_fails_every_other_solution():
    """The thorough profile's case: minimal_stroke's plan passes 5e-7 (in r) from Sigma_1 next to a
    cusp, det J down to 1.7e-7. The legs fix the pose there only to about 8e-7 (the direct
    kinematics' own solution is that far from the plan's sample), more than a quarter of the
    clearance, which the replay's end tolerance used to cap it: 10,989 of the 59,924 segments
    failed. The other solutions of the legs are 8.5e-4 away or more; the tolerance is now capped
    by a quarter of that. An end moved onto any of them still fails the replay."""
    m, rho_sq, (low, _) = NEXT_TO_A_CUSP
    sols = modes_of(m, rho_sq)
    asp = m.aspect(sols[:, 0], sols[:, 1], sols[:, 2])
    j = np.flatnonzero(asp == asp[0])[1]
    _, plan = minimal_stroke(m, sols[0], sols[j], rho_min=np.full(3, low))
    assert np.all(replay_segments(m, plan.rho_sq, plan.poses)[0])
    det = np.abs(m.jacobian_determinant(*plan.poses[1:].T))
    i = int(np.argmin(det))  # the segment ending nearest to Sigma_1
    assert det[i] < 1e-6
    rho, poses = plan.rho_sq[i : i + 2], plan.poses[i : i + 2]
    weight = np.array([max(m.b, abs(m.d), abs(m.h)), 1.0, 1.0])
    others = modes_of(m, rho[1])
    others = others[np.argsort(np.max(np.abs(others - poses[1]) * weight, axis=1))[1:]]
    assert len(others) == 5
    for other in others:
        assert not replay_segments(m, rho, np.array([poses[0], other]))[0][0]


def test_least_stroke_far_out_on_a_thin_triangle():
    """Found by the thorough profile: legs about 3,000 times h, the passage just above the least
    stroke at r about 80 and 0.02 from Sigma_1, where the plain jacobian's condition is 4e9.
    minimal_stroke refused (no step verified); its plan now verifies and the independent replay
    (extended precision) passes every segment."""
    m = Manipulator(0.3, 3.369696249900616, 0.05)
    hexes = ["0x1.88e508fbacbdbp+14", "0x1.88c4e62c4da83p+14", "0x1.87faed067edaep+14"]
    sols = modes_of(m, [float.fromhex(x) for x in hexes])
    asp = m.aspect(sols[:, 0], sols[:, 1], sols[:, 2])
    j = np.flatnonzero(asp == asp[0])[1]
    joined, apart = sk.least_stroke(m, sols[0], sols[j])
    rho_max, plan = minimal_stroke(m, sols[0], sols[j])
    assert apart < joined <= rho_max <= joined * (1 + 4.8e-4 + 1e-12)
    assert np.all(plan.rho_sq <= rho_max**2 * (1 + 1e-12))
    assert np.all(replay_segments(m, plan.rho_sq, plan.poses)[0])


# ------------------------------------------------------------------ bad limits
@pytest.mark.parametrize(
    "limits",
    [
        (2.0, 1.0),
        (-1.0, 3.0),
        (np.nan, 3.0),
        (0.0, np.inf),
        (0.0, 0.0),
        [[0, 3], [0, 3]],
        (0.0, 1.0),
        (2.1, 3.0),
        [[0, 3]] * 2 + [[0, 1.5]],
    ],
)
def test_bad_limits_name_limits(limits):
    m = Manipulator(1, 0, 1)
    with pytest.raises(ValueError, match="limits"):
        sk.reachable_modes(m, [4, 4, 4], limits)


@pytest.mark.parametrize("limits", ["(0, 3)", None, (0, 1j)])
def test_limits_of_the_wrong_type(limits):
    with pytest.raises(TypeError, match="limits"):
        sk.reachable_modes(Manipulator(1, 0, 1), [4, 4, 4], limits)


# ------------------------------------------------- plan_path(limits) and minimal_stroke
def check_limited_plan(m, plan, start, goal, lim):
    """A plan inside limits: samples inside, its segments replayed, its ends the poses asked."""
    slack = 1e-12 * np.max(lim.hi_sq)
    assert np.all(plan.rho_sq >= lim.lo_sq - slack) and np.all(plan.rho_sq <= lim.hi_sq + slack)
    assert plan.max_leg_length <= float(np.max(lim.rho_max)) * (1 + 1e-12)
    np.testing.assert_allclose(plan.rho_sq, m.leg_lengths_squared(*plan.poses.T), rtol=1e-12, atol=slack)
    size = 1 + np.max(np.abs(plan.poses))
    np.testing.assert_allclose(plan.poses[0], start)
    assert (
        pose_distance(np.array(canonical_pose(*plan.poses[-1])), np.array(canonical_pose(*goal)))
        < 1e-9 * size
    )
    ok, least = replay_segments(m, plan.rho_sq, plan.poses)
    assert ok.all()
    assert least / 2.25 <= plan.min_abs_det <= least * 2.25  # both sample the minimum along the path
    steps = np.abs(np.diff(plan.poses, axis=0))
    assert np.max(steps[:, 1:]) <= plan.max_step * (1 + 1e-9)
    assert np.max(steps[:, 0]) * plan.scale <= plan.max_step * (1 + 1e-9)


def test_plan_path_with_limits_on_the_example():
    """Issue 21's example: the modes 1 and 5 of (4, 4, 4) are joined inside 2.5, not inside 2.2 (the
    message names limits and the least stroke, which minimal_stroke then achieves)."""
    m = Manipulator(1, 0, 1)
    sols = modes_of(m, [4, 4, 4])
    plan = plan_path(m, sols[1], sols[5], limits=(0, 2.5))
    check_limited_plan(m, plan, sols[1], sols[5], sk.stroke_limits((0, 2.5)))
    with pytest.raises(ValueError, match=r"limits.*smallest common rho_max that allows it .* is 2\.28"):
        plan_path(m, sols[1], sols[5], limits=(0, 2.2))
    rho_max, tight = minimal_stroke(m, sols[1], sols[5])
    assert 2.28 < rho_max < 2.29 and tight.max_leg_length <= rho_max
    check_limited_plan(m, tight, sols[1], sols[5], sk.stroke_limits((0, rho_max)))
    assert not sk.same_component(m, sols[1], sols[5], (0, rho_max * (1 - 1e-3)))
    with pytest.raises(ValueError, match="limits"):
        plan_path(m, sols[1], sols[5], limits=(0, 1.9))  # the poses' legs (2) are outside
    with pytest.raises(ValueError, match="margin and nu"):
        plan_path(m, sols[1], sols[5], limits=(0, 2.5), nu=9.0)
    with pytest.raises(ValueError, match="rho_min"):
        minimal_stroke(m, sols[1], sols[5], rho_min=2.1)


def test_unlimited_plans_report_their_longest_leg():
    m = Manipulator(1, 0, 1)
    plan = plan_path(m, *modes_of(m, [4, 4, 4])[[1, 5]])
    assert plan.limits is None and plan.max_leg_length == float(np.max(plan.rho))


@fewer_examples(10, floor=5)
@given(cases())
def test_plan_path_with_random_limits(case):
    """Random geometries and limits: a plan inside the limits between modes that reachable_modes joins."""
    m, rho_sq, limits = case
    lim = sk.stroke_limits(limits)
    sols = modes_of(m, rho_sq)
    for group in sk.reachable_modes(m, rho_sq, limits):
        if len(group) > 1:
            start, goal = sols[group[0]], sols[group[-1]]
            check_limited_plan(m, plan_path(m, start, goal, limits=limits), start, goal, lim)


def test_the_kept_arcs_are_the_computed_ones(example):
    """strokes._arcs keeps its last answers by their exact inputs: the same as computed afresh, for
    other limits, aspects and angles too; copies (a caller's change does not reach the kept one); bounded."""
    rng = np.random.default_rng(3)
    sk._ARCS_KEPT.clear()
    for _ in range(3 * sk._ARCS_KEEP):
        lim = sk.stroke_limits((rng.uniform(0.0, 1.0), rng.uniform(2.0, 4.0)))
        asp = int(rng.choice([-1, 1]))
        angles = rng.uniform(-7.0, 7.0, 2)
        for _ in range(2):  # computed, then kept
            labels, whole, pos = sk._arcs(example, lim, asp, angles)
            fresh = sk._arcs_of(example, lim, asp, np.mod(angles, 2 * np.pi))
            np.testing.assert_array_equal(labels, fresh[0])
            assert whole == fresh[1]
            np.testing.assert_array_equal(pos, fresh[2])
            labels[:] = 99
        assert len(sk._ARCS_KEPT) <= sk._ARCS_KEEP


# ----------------------------------------------- a hostile tester's inputs (session 15)
def test_least_stroke_refuses_poses_of_different_aspects():
    """Modes 0 and 1 of (4, 4, 4) have det J of opposite signs: no stroke joins them. least_stroke
    used the start's aspect for both and answered 2.286 (the stroke of the start's own aspect)."""
    m = Manipulator(1, 0, 1)
    sols = modes_of(m, [4, 4, 4])
    det = m.jacobian_determinant(sols[:, 0], sols[:, 1], sols[:, 2])
    for i, j in ((0, 1), (3, 5), (2, 4)):
        assert np.sign(det[i]) != np.sign(det[j])  # independent of the aspects of the module
        with pytest.raises(sk.NoStrokePath, match="different aspects"):
            sk.least_stroke(m, sols[i], sols[j])
        with pytest.raises(ValueError, match="different aspects"):
            minimal_stroke(m, sols[i], sols[j])
    with pytest.raises(ValueError, match=r"start = .* is singular"):
        sk.least_stroke(m, (0.3, 0.2, 0.0), sols[1])
    with pytest.raises(ValueError, match=r"goal = .* is singular"):
        sk.least_stroke(m, sols[1], (0.3, float(m.critical_r(0.3)), 0.5))


def test_a_lower_limit_at_a_leg_is_inside_the_limits():
    """rho_min equal to a pose's leg is inside the limits (StrokeLimits.contains, to the rounding of
    squaring a leg): least_stroke refused 47 of 200 such poses, and plan_path(limits=(2, 2.2)) at
    (4, 4, 4) (legs 1.9999999999999998 after rounding) gave a message about a rho_min it was not given."""
    m = Manipulator(1, 0, 1)
    rng = np.random.default_rng(1)
    for _ in range(40):
        pose = np.array([rng.uniform(0, TWO_PI), rng.uniform(-1, 1), rng.uniform(0.2, 1)])
        legs = np.sqrt(m.leg_lengths_squared(*pose))
        assert sk.stroke_limits((legs.min(), legs.max() * 2)).contains(m.leg_lengths_squared(*pose))
        assert sk.least_stroke(m, pose, pose, legs.min()) == (legs.max(), legs.max())
        assert sk.least_stroke(m, pose, pose, legs) == (legs.max(), legs.max())  # every leg on its limit
    sols = modes_of(m, [4, 4, 4])
    with pytest.raises(ValueError, match=r"limits .*smallest common rho_max that allows it .* is (\S+) "):
        plan_path(m, sols[0], sols[3], limits=(2.0, 2.2))
    joined, apart = sk.least_stroke(m, sols[0], sols[3], 2.0)
    # the rows of a shorter lower limit: the same threshold to the bracket (the sets grow continuously)
    near, _ = sk.least_stroke(m, sols[0], sols[3], 2.0 * (1 - 1e-9))
    assert abs(near - joined) <= 1e-3 * joined
    assert [0, 3] in [list(g) for g in sk.reachable_modes(m, [4, 4, 4], (2.0, joined))]
    assert [0, 3] not in [list(g) for g in sk.reachable_modes(m, [4, 4, 4], (2.0, apart))]
    rho_max, plan = minimal_stroke(m, sols[0], sols[3], rho_min=2.0)
    check_limited_plan(m, plan, sols[0], sols[3], sk.stroke_limits((2.0, rho_max)))


def test_same_component_refuses_poses_outside_the_limits():
    """A pose with legs 5.29 is not inside the limits (0, 2.2): same_component said True (its angle is
    on the arc of the other's); now a ValueError naming the pose and limits (as stroke_path's)."""
    m = Manipulator(1, 0, 1)
    p = canonical(modes_of(m, [4, 4, 4])[3])
    q = p * [1, 1, 3.0]
    assert not sk.stroke_limits((0, 2.2)).contains(m.leg_lengths_squared(*q))
    with pytest.raises(ValueError, match="pose_b must have its legs inside limits"):
        sk.same_component(m, p, q, (0, 2.2))
    assert sk.same_component(m, p, q, (0, 6.0))  # the same poses inside wider limits
    with pytest.raises(ValueError, match=r"pose_a = .* is singular"):
        sk.same_component(m, (0.3, 0.2, 0.0), p, (0, 3))
    with pytest.raises(TypeError, match="m must be a Manipulator"):
        sk.same_component("m", p, q, (0, 6.0))


@pytest.mark.parametrize("k", [1e-3, 1.0, 1e3])
def test_too_wide_limits_say_so_at_every_scale(k):
    """Limits 1e5 times the legs: the path to the middle of the admissible poses is 7e4 times the
    manipulator long. The refusal said "too close to a singularity (clearance 0.5)"; it now names the
    limits. Limits 5 times the legs give a plan, scaled with the manipulator."""
    m = Manipulator(k, 0, k)
    sols = modes_of(m, np.array([4.0, 4.0, 4.0]) * k * k)
    with pytest.raises(ValueError, match="limits are too wide"):
        plan_path(m, sols[0], sols[3], limits=(0, 1e5 * k))
    plan = plan_path(m, sols[0], sols[3], limits=(0, 10 * k))
    check_limited_plan(m, plan, sols[0], sols[3], sk.stroke_limits((0, 10 * k)))
    one = plan_path(Manipulator(1, 0, 1), *modes_of(Manipulator(1, 0, 1), [4, 4, 4])[[0, 3]], limits=(0, 10))
    assert len(plan) == len(one)
    np.testing.assert_allclose(plan.rho_sq / (k * k), one.rho_sq, rtol=1e-6, atol=1e-9)


def test_stroke_bands_and_admissible_g_squared_name_their_inputs():
    """Two joint points to stroke_bands were an IndexError; shapes that do not broadcast to
    admissible_g_squared a message without the parameters' names."""
    m = Manipulator(1, 0, 1)
    with pytest.raises(ValueError, match=r"rho_sq must be one joint point"):
        sk.stroke_bands(m, [[4, 4, 4], [4, 4, 4]], [2.5], 1)
    with pytest.raises(ValueError, match=r"rho_sq must be nonnegative"):
        sk.stroke_bands(m, [-4, 4, 4], [2.5], 1)
    with pytest.raises(ValueError, match=r"psi and r must broadcast"):
        sk.admissible_g_squared(m, [0.1, 0.2], [0.1, 0.2, 0.3], (0, 3))


@pytest.mark.parametrize(
    "lo_sq, hi_sq, rule",
    [
        ((9, 9, 9), (1, 1, 1), "min <= max"),
        ((-1, -1, -1), (9, 9, 9), "nonnegative"),
        ((0, 0, 0), (np.nan,) * 3, "finite"),
        ((0, 0, 0), (np.inf,) * 3, "finite"),
        ((0, 0, 0), (0, 9, 9), "positive rho_max"),
        (0, 9, r"shape \(3,\)"),
        ((0, 0), (9, 9), r"shape \(3,\)"),
    ],
)
def test_hand_made_stroke_limits_are_checked(lo_sq, hi_sq, rule):
    """A StrokeLimits made by hand went through unchecked: negative squares were accepted (grouping
    the modes of (4, 4, 4) as with rho_min = 0), scalars were an IndexError."""
    m = Manipulator(1, 0, 1)
    with pytest.raises(ValueError, match=f"limits.*{rule}"):
        sk.reachable_modes(m, [4, 4, 4], sk.StrokeLimits(lo_sq, hi_sq))
    good = sk.StrokeLimits((0, 0, 0), (6.25, 6.25, 6.25))
    assert sk.stroke_limits(good) is good
    assert sk.reachable_modes(m, [4, 4, 4], good) == sk.reachable_modes(m, [4, 4, 4], (0, 2.5))


def test_plans_in_a_stroke_on_the_extreme_accepted_geometries():
    """plan_scale reaches 5e11 times max(b, |d|, |h|) on accepted geometries (b = -d = 1e6, h = 1e-6),
    beyond stroke_path's old window of 1e8: plan_path(limits=...) on (1e-6, 1e6, 1e-6) refused every
    plan with "scale must be between ...", a parameter the caller never gave."""
    from itertools import product

    from symmetric3rpr.planning import plan_scale

    ratios = [
        plan_scale(g) / g.size
        for g in (Manipulator(*t) for t in product([1e-6, 1, 1e6], [-1e6, 0.0, 1e6], [1e-6, -1e-6, 1e6]))
    ]
    assert 1e11 < max(ratios) <= 1e12  # stroke_path's window holds every plan_scale
    for geo in [(1e-6, 1e6, 1e-6), (1e-3, 1e6, 1e-3), (1e6, -1e6, 1e-6)]:
        m = Manipulator(*geo)
        pose = np.array([0.3, 0.1 * m.size, 0.5 * m.size])
        limits = (0, 3 * float(np.sqrt(np.max(m.leg_lengths_squared(*pose)))))
        if geo[2] / geo[0] < 1e-9:  # h = 1e-12 b: the legs do not fix the pose (a refusal, not scale's)
            with pytest.raises(ValueError, match="could not be verified on its segments"):
                plan_path(m, pose, pose, limits=limits)
            continue
        plan = plan_path(m, pose, pose, limits=limits)
        check_limited_plan(m, plan, pose, pose, sk.stroke_limits(limits))


def test_a_path_that_the_dense_grid_cannot_resolve_is_refused_by_name():
    """Found by a fuzzer: start and goal 4.5e-7 of the size from Sigma_2, each with a leg on either
    limit. The path's end corner (lambda = 1, mu = 0) is 3e-14 from Sigma_2, the dense grid of t
    cannot be split there in floating point, the refinement ran out of rounds and NumPy's
    "fp and xp are not of the same length" came out of np.interp."""
    m = Manipulator(0.02128180053443287, 0.01999232992647138, -0.013630564663639747)
    start = np.array([-2.6780635951361322, -0.01554621582809664, -9.537626818431666e-09])
    goal = np.array([0.4635290584536608, 0.015546215828096642, 9.534692032934759e-09])
    limits = (0.006979866831334413, 0.031092431656199133)
    for pose in (start, goal):
        legs = np.sqrt(m.leg_lengths_squared(*pose))
        np.testing.assert_allclose([legs.max(), legs.min()], limits[::-1], rtol=1e-12)  # on both limits
        assert abs(pose[2]) < 1e-6 * m.size  # next to Sigma_2
    with pytest.raises(ValueError, match="too close to a singularity for a path inside the limits"):
        plan_path(m, start, goal, limits=limits)


ONE_ULP_CASES = [  # (manipulator, start, limits); the goal is the start with psi one ulp lower
    (
        Manipulator(1, 0, 1),
        canonical(modes_of(Manipulator(1, 0, 1), [4, 4, 4])[1]) - [TWO_PI, 0, 0],
        (0, 2.2),
    ),
    (  # the fuzzer's: per-leg limits, a scaled geometry
        Manipulator(3645.577731264305, -4197.678980882966, -7466.8407171502195),
        np.array([-1.4400218356650178, 710.1865956070567, 383.84251833034835]),
        [[967.62535661, 2625.53657244], [477.68633639, 1641.65404359], [4280.02193442, 23308.35628492]],
    ),
]


@pytest.mark.parametrize("case", ONE_ULP_CASES)
def test_a_goal_one_ulp_from_the_start_is_not_a_whole_turn(case):
    """Found by a fuzzer: goal = start with psi one ulp lower. np.mod(psi_g - psi_s, 2 pi) rounds to
    2 pi and both angles to one float modulo 2 pi, so the stroke path turned psi a whole turn
    through angles with no admissible pose (g = sqrt of a negative: NaN, a RuntimeWarning)."""
    m, start, limits = case
    goal = start.copy()
    goal[0] = np.nextafter(start[0], -np.inf)
    assert np.mod(goal[0] - start[0], TWO_PI) == TWO_PI  # the rounding that made it a whole turn
    assert np.mod(goal[0], TWO_PI) == np.mod(start[0], TWO_PI)
    lim = sk.stroke_limits(limits)
    lo, hi = sk.admissible_r(m, np.linspace(0, TWO_PI, 721), lim, m.aspect(*start))
    assert np.any(hi <= lo)  # not the whole circle: a whole turn of psi leaves the admissible poses
    assert sk.same_component(m, start, goal, lim)
    plan = plan_path(m, start, goal, limits=lim)
    check_limited_plan(m, plan, start, goal, lim)
    assert np.ptp(plan.poses[:, 0]) <= 1e-12  # psi does not move


def test_the_limits_are_checked_on_the_poses_as_given():
    """Found by a fuzzer: a start with g < 0 and a leg on rho_min. Its legs are inside the limits, those
    of its representative g > 0 (psi + pi, -r, -g) 2e-14 below rho_min (the short leg rounds against
    the long offset a_3 - r): plan_path accepted the limits, stroke_path then refused the start."""
    m = Manipulator(0.04417372984777778, 0.05950229406586761, 0.10583069304130255)
    start = np.array([-2.9608886641338588, -0.0768391600789465, -1.3810388882099359e-06])
    goal = np.array([0.18070398945593502, 0.07683916007894649, 1.3810399038267476e-06])
    limits = (0.0014288064450726206, 0.15367832018271457)
    lim = sk.stroke_limits(limits)
    assert lim.contains(m.leg_lengths_squared(*start))
    assert not lim.contains(m.leg_lengths_squared(*canonical_pose(*start)))  # the rounding
    plan = plan_path(m, start, goal, limits=limits)
    check_limited_plan(m, plan, start, goal, lim)
    assert sk.same_component(m, start, goal, limits)
    joined, _ = sk.least_stroke(m, start, goal, limits[0])
    assert joined <= limits[1]
