"""Section V: the planner, verified by an independent replay of every plan it makes."""

import itertools
import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from symmetric3rpr import Manipulator, canonical_pose, joint_from_nu_delta, paper_example, plan_path, planning
from symmetric3rpr import assembly_modes as am
from symmetric3rpr import singularities as sg
from symmetric3rpr.continuation import LevelTooLow
from symmetric3rpr.example import goal_pose
from symmetric3rpr.example import goal_pose as example_goal
from symmetric3rpr.example_plan import example_start, paper_example_plan
from symmetric3rpr.planning import MAX_SAMPLES, PathPlan, plan_scale
from symmetric3rpr.segments import RESOLVED, pose_resolution

from .conftest import fewer_examples, geometries, pose_distance
from .kinematics_support import exactly_inside_deltoid
from .segment_replay import replay_segments


# --------------------------------------------------------- independent replay
def rho_sq_and_jacobian(m, psi, r, g):
    """Equations (4)-(6) and their jacobian in (psi, r, g), written out again for the replay
    (vectorised: arrays of shape (..., 3) and (..., 3, 3))."""
    c, s = np.cos(psi), np.sin(psi)
    a2, a3 = m.b * c, m.d * c + m.h * s
    da2, da3 = -m.b * s, -m.d * s + m.h * c
    z = 0.0 * psi
    rho = 4 * np.stack([r * r + g * g, (a2 - r) ** 2 + g * g, (a3 - r) ** 2 + g * g], axis=-1)
    jac = 8 * np.stack(
        [
            np.stack([z, r, g], -1),
            np.stack([(a2 - r) * da2, r - a2, g], -1),
            np.stack([(a3 - r) * da3, r - a3, g], -1),
        ],
        axis=-2,
    )
    return rho, jac


def newton_step(m, x, target):
    """One Newton step on rho^2(x) = target in plain floats (Cramer's rule on the 3 x 3 jacobian)."""
    psi, r, g = x
    c, s = math.cos(psi), math.sin(psi)
    a2, a3 = m.b * c, m.d * c + m.h * s
    da2, da3 = -m.b * s, -m.d * s + m.h * c
    e = (
        target[0] - 4 * (r * r + g * g),
        target[1] - 4 * ((a2 - r) ** 2 + g * g),
        target[2] - 4 * ((a3 - r) ** 2 + g * g),
    )
    J = (
        (0.0, 8 * r, 8 * g),
        (8 * (a2 - r) * da2, 8 * (r - a2), 8 * g),
        (8 * (a3 - r) * da3, 8 * (r - a3), 8 * g),
    )

    def det3(A):
        return (
            A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1])
            - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0])
            + A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0])
        )

    d = det3(J)
    step = []
    for k in range(3):
        Ak = [[e[i] if j == k else J[i][j] for j in range(3)] for i in range(3)]
        step.append(det3(Ak) / d)
    return step, max(abs(v) for v in e)


def _newton(m, y, target):
    """Newton's method from y on rho^2 = target; the root and whether it converged."""
    tol = 1e-14 * (1 + max(abs(v) for v in target))
    for _ in range(30):
        step, res = newton_step(m, y, target)
        if res < tol:
            break
        y = [a + b for a, b in zip(y, step, strict=True)]
        if max(abs(v) for v in step) < 1e-15 * (1 + max(abs(v) for v in y)):
            break  # converged to rounding
    return y, newton_step(m, y, target)[1] < 1e3 * tol


def _sub_steps(m, x, a, b, pieces, velocity):
    """Follow rho^2 from a to b in ``pieces`` equal parts from x, each predicted by the secant
    (``velocity``: the last sample's move); None if a part changes the sign of g (it jumped
    across Sigma_2, g = 0, to the mirror pose: the plan never meets g = 0)."""
    v = [u / pieces for u in velocity]
    for k in range(1, pieces + 1):
        target = [p + (q - p) * k / pieces for p, q in zip(a, b, strict=True)]
        y, ok = _newton(m, [p + q for p, q in zip(x, v, strict=True)], target)
        if not ok or y[2] * x[2] <= 0:
            return None
        v = [p - q for p, q in zip(y, x, strict=True)]
        x = y
    return x


def replay(m, start, rho_path, scale=1.0, jump=0.02):
    """Newton continuation of the pose on the full system rho^2(psi, r, g) = rho_path[i], from start.

    Independent of the planner (which continues (psi, r) on Phi and sets g from nu). Between two
    samples the leg lengths are followed in 1, 2, 4, ... 256 equal parts until no part changes
    the sign of g, so the replay cannot jump across Sigma_2 to the mirror pose (the aspect
    along the replay and its agreement with the plan's poses are checked by check_plan). Each part
    is predicted by the secant of the last. A sample whose pose moves by more than ``jump`` in r or g, or ``jump / scale`` in psi, fails the test. Returns the
    poses and |det J| along the way.
    """
    x = [float(v) for v in start]
    out = [list(x)]
    rows = rho_path.tolist()
    velocity = [0.0, 0.0, 0.0]
    for a, b in zip(rows[:-1], rows[1:], strict=True):
        y = next(
            (y for n in (2**k for k in range(9)) if (y := _sub_steps(m, x, a, b, n, velocity)) is not None),
            None,
        )
        assert y is not None, "replay: no subdivision of the step follows the pose without a jump"
        moved = [abs(y[0] - x[0]) * scale, abs(y[1] - x[1]), abs(y[2] - x[2])]
        assert max(moved) < jump, "replay: the pose jumped"
        velocity = [p - q for p, q in zip(y, x, strict=True)]
        x = y
        out.append(list(x))
    poses = np.array(out)
    dets = np.abs(np.linalg.det(rho_sq_and_jacobian(m, poses[:, 0], poses[:, 1], poses[:, 2])[1]))
    return poses, dets


def check_plan(m, plan, start, goal):
    """Everything a plan must satisfy, checked independently of the planner."""
    assert isinstance(plan, PathPlan)
    n = len(plan.rho_sq)
    assert plan.rho_sq.shape == (n, 3) and plan.poses.shape == (n, 3)
    np.testing.assert_allclose(plan.rho_sq[0], m.leg_lengths_squared(*start), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(plan.rho_sq[-1], m.leg_lengths_squared(*goal), rtol=1e-9, atol=1e-9)
    # Sampled finely: r and g move by at most max_step between samples, psi by max_step / scale.
    steps = np.abs(np.diff(plan.poses, axis=0))
    assert np.max(steps[:, 1:], initial=0.0) <= plan.max_step * (1 + 1e-9)
    assert np.max(steps[:, 0], initial=0.0) <= plan.max_step / plan.scale * (1 + 1e-9)
    # The poses reproduce the joint path.
    rho = m.leg_lengths_squared(plan.poses[:, 0], plan.poses[:, 1], plan.poses[:, 2])
    np.testing.assert_allclose(rho, plan.rho_sq, atol=1e-9 * (1 + np.max(np.abs(rho))))
    # Replay from the start: arrive at the goal, det J bounded away from 0, same aspect throughout.
    poses, dets = replay(m, start, plan.rho_sq, plan.scale, 2 * plan.max_step)
    size = 1.0 + np.max(np.abs(poses))  # the replay's Newton tolerance is relative to it
    assert pose_distance(np.array(canonical_pose(*poses[-1])), np.array(canonical_pose(*goal))) < 1e-7 * size
    np.testing.assert_allclose(poses, plan.poses, atol=1e-7 * size)
    # |det J| = 512 |b h| |g| |r - r_Gamma| (Section III) is bounded away from 0: |g| stays above
    # min(margin, |g| at the ends), |r - r_Gamma| above a fraction of its values at the ends and of
    # the half chord of the characteristic curves.
    g_floor = min(plan.margin, abs(start[2]), abs(goal[2]))
    assert np.min(np.abs(poses[:, 2])) >= g_floor * (1 - 1e-9) - 1e-7 * size
    dist = np.abs(poses[:, 1] - m.critical_r(poses[:, 0]))
    half_chord = 0.5 * np.ptp(m.characteristic_r(0.0))
    dist_floor = min(dist[0], dist[-1], half_chord)
    assert dist.min() >= 0.1 * dist_floor
    assert dets.min() >= 0.1 * 512 * abs(m.b * m.h) * (g_floor - 1e-7 * size) * dist_floor
    assert np.all(m.aspect(poses[:, 0], poses[:, 1], poses[:, 2]) == plan.aspect)
    # the poses agree to 1e-7 * size: so do the determinants, to 512 |b h| (max|g| + max dist) 1e-7 size
    det_tol = 512 * abs(m.b * m.h) * (np.max(np.abs(poses[:, 2])) + dist.max()) * 1e-7 * size
    # min_abs_det is the minimum along the path (issue 20), not only at the samples: at most the samples'
    # and, each factor of det J moving by at most half its value per sub-step of the planner's check,
    # at least the minimum over the 16 equal sub-steps of the segment replay over 1.5 ** 2.
    sampled = min(dets.min(), abs(m.jacobian_determinant(*start)))
    assert plan.min_abs_det <= sampled * (1 + 1e-6) + det_tol
    # Every segment replayed in equal sub-steps: the pose exists and det J keeps its sign between samples.
    segments_ok, least = replay_segments(m, plan.rho_sq, plan.poses)
    assert np.all(segments_ok), f"segments {np.flatnonzero(~segments_ok)[:5]} fail the replay"
    assert plan.min_abs_det >= min(least, sampled) / 1.5**2 - det_tol
    assert plan.max_leg_length == pytest.approx(float(np.sqrt(np.max(plan.rho_sq))), rel=1e-15)
    return poses


def test_issue_20_a_plan_is_verified_between_its_samples():
    """Issue 20, wrong answer 2: with max_step = 0.5 the joint points between samples 10 and 11 of the
    old plan had no pose at all (a route segment at constant nu), yet min_abs_det was 104, computed at
    the samples only. Now every segment is verified (and refined until it is) and replayed here."""
    m = Manipulator(1.2632767875479365, -0.7721615139829081, 0.262674236623507)
    start = [-1.072167593417245, 3.470157292224643, -0.48367888038974977]
    goal = [-0.37607013541029244, -0.4038516860291128, 1.4783988912245385]
    plan = plan_path(m, start, goal, max_step=0.5)
    check_plan(m, plan, start, goal)


def crossings(m, plan):
    """Points where the plane path at the working level crosses C, and the arc crossed (by a dense
    sampling of C, independent of the labels; inside or outside decided in exact arithmetic, so a
    start within rounding of C sees no crossing that is not there): list of (index, arc, leaving)."""
    d = plan.delta[plan.travel]
    inside = exactly_inside_deltoid(m, d)
    out = []
    psi = np.linspace(-np.pi / 2, np.pi / 2, 100001, endpoint=False)
    C = m.deltas(psi, m.critical_r(psi))
    C = np.concatenate([C, C[:1]])  # closed
    for i in np.flatnonzero(np.diff(inside.astype(int))):
        # the sides of C crossed by the segment d[i] -> d[i + 1] (a long step of a thin triangle's
        # plan can pass near another arc): the first one when leaving C, the last when entering
        p, q = d[i], d[i + 1]
        u = q - p
        side = u[0] * (C[:, 1] - p[1]) - u[1] * (C[:, 0] - p[0])
        k = np.flatnonzero(np.sign(side[:-1]) != np.sign(side[1:]))
        e = C[k + 1] - C[k]
        w = C[k] - p
        t = (w[:, 0] * e[:, 1] - w[:, 1] * e[:, 0]) / (u[0] * e[:, 1] - u[1] * e[:, 0])
        hits = k[(t >= 0) & (t <= 1)]
        ts = t[(t >= 0) & (t <= 1)]
        j = hits[np.argmin(ts)] if inside[i] else hits[np.argmax(ts)]
        out.append((i, int(am.arc_label(m, psi[j % len(psi)])), bool(inside[i])))
    return out


def check_route(m, plan):
    """Leave C through the start's arc, travel outside, enter through the goal's arc; equal labels:
    stay inside (or outside) C. The label changes only where a characteristic surface is crossed."""
    ls, lg = plan.start_label, plan.goal_label
    cross = crossings(m, plan)
    if ls == lg:
        assert cross == []
    else:
        expected = ([(ls, True)] if ls else []) + ([(lg, False)] if lg else [])
        assert [(arc, leaving) for _, arc, leaving in cross] == expected
    labels = plan.labels
    assert labels[0] == ls and labels[-1] == lg
    p = plan.poses
    c = m.characteristic_r(p[:, 0])
    side = np.sign(p[:, 1:2] - c) * np.sign(p[:, 2:3])
    changed = np.flatnonzero(np.diff(labels))
    crossed = np.any(side[1:] != side[:-1], axis=1)
    assert np.all(crossed[changed])
    runs = [int(k) for i, k in enumerate(labels) if i == 0 or k != labels[i - 1]]
    assert runs == [k for i, k in enumerate([ls, 0, lg]) if i == 0 or k != [ls, 0, lg][i - 1]] or (
        ls == lg and runs == [ls]
    )


# ---------------------------------------------------------------- poses for tests
def pose_with_label(m, label, aspect, rng):
    """A random pose of the given aspect and label, not close to a boundary; random representative."""
    below = aspect == np.sign(m.h)  # with g > 0, r < r_Gamma is the aspect sign(h)
    for _ in range(1000):
        psi = rng.uniform(0, 2 * np.pi)
        lo, hi = m.characteristic_r(psi)
        rg = m.critical_r(psi)
        c = lo if below else hi
        width = hi - lo
        if label == 0:
            r = c + (-1 if below else 1) * rng.uniform(0.05, 0.5) * width
        else:
            if abs(c - rg) < 0.2 * width:
                continue
            r = rg + rng.uniform(0.2, 0.8) * (c - rg)
        g = rng.uniform(0.15, 0.8)
        if m.assembly_mode_label(psi, r, g) == label:
            pose = np.array(canonical_pose(psi, r, g))
            if rng.uniform() < 0.5:
                pose = np.array([pose[0] + np.pi, -pose[1], -pose[2]])
            assert m.aspect(*pose) == aspect
            return pose
    raise AssertionError("no pose found")


# ----------------------------------------------------------------- the paper
def test_paper_example_plan():
    """Section V: b = h = 1, d = 0; goal psi = pi/4, r = 1.1, g = 0.4 (label 0, nu ~ 7.99, delta ~
    (-1.06, -1.06)); a start with label 3 and nu <= 7.99; the path at nu = 8 crosses arc 3 only."""
    m = paper_example()
    plan = paper_example_plan()
    goal = example_goal()
    start = example_start()
    np.testing.assert_allclose(plan.start, start)
    np.testing.assert_allclose(goal, [np.pi / 4, 1.1, 0.4])
    assert plan.nu == 8.0
    assert plan.start_label == 3 and plan.goal_label == 0
    assert m.aspect(*start) == m.aspect(*goal) == plan.aspect
    assert m.leg_lengths_squared(*start).sum() <= 7.99
    rho_goal = np.sqrt(m.leg_lengths_squared(*goal))
    assert rho_goal[0] == pytest.approx(2.34, abs=0.005) and rho_goal[1] == pytest.approx(1.12, abs=0.005)
    np.testing.assert_allclose(plan.waypoints[-1], [-1.06, -1.06], atol=0.005)
    np.testing.assert_allclose(plan.nu_samples[plan.travel], 8.0, atol=1e-9)
    check_plan(m, plan, start, goal)
    check_route(m, plan)
    assert plan.poses[plan.travel, 2].min() >= plan.margin - 1e-12


def test_example_start_documented_properties():
    m = paper_example()
    s = example_start(m)
    assert -np.pi / 2 <= s[0] < np.pi / 2
    assert m.assembly_mode_label(*s) == 3
    assert m.aspect(*s) == m.aspect(*example_goal())
    assert m.leg_lengths_squared(*s).sum() <= 7.99
    np.testing.assert_allclose(example_start(None), s)
    np.testing.assert_allclose(s, [-np.pi / 12, np.sqrt(2) / 8, np.sqrt(0.25 - 1 / 32)], atol=1e-12)
    # another geometry: still label 3, in the aspect of the goal
    other = Manipulator(1.3, 0.4, -0.7)
    s2 = example_start(other)
    assert other.assembly_mode_label(*s2) == 3 and other.aspect(*s2) == other.aspect(*example_goal())


@pytest.mark.parametrize("aspect", [1, -1])
def test_every_pair_of_labels_paper_example(aspect):
    """All 16 (start label, goal label) pairs in each aspect of the paper's manipulator, with the
    level chosen by the margin; every plan is replayed to its goal."""
    m = paper_example()
    rng = np.random.default_rng(11 + aspect)
    for ls, lg in itertools.product(range(4), repeat=2):
        start = pose_with_label(m, ls, aspect, rng)
        goal = pose_with_label(m, lg, aspect, rng)
        plan = plan_path(m, start, goal, margin=0.1)
        assert (plan.start_label, plan.goal_label, plan.aspect) == (ls, lg, aspect)
        check_plan(m, plan, start, goal)
        check_route(m, plan)
        travel_g = np.abs(plan.poses[plan.travel, 2])
        assert travel_g.min() >= 0.1 - 1e-9
        nu_s = m.leg_lengths_squared(*start).sum()
        nu_g = m.leg_lengths_squared(*goal).sum()
        if plan.nu > max(nu_s, nu_g) + 1e-9:  # the level is the least one the margin allows
            assert travel_g.min() == pytest.approx(0.1, abs=2e-3)


@fewer_examples(5)
@given(geometries(), st.integers(0, 2**32 - 1))
@example(Manipulator(0.3, 3.47299, 0.05), 0)  # issue 14: a thin triangle, r ~ 87 along the path
def test_random_geometries(m, seed):
    """Random geometries (any sign of h, thin triangles, d outside [0, b]), random label pairs and
    aspects, random margin; replayed."""
    rng = np.random.default_rng(seed)
    aspect = int(rng.choice([-1, 1]))
    for ls, lg in rng.integers(0, 4, (3, 2)):
        start = pose_with_label(m, ls, aspect, rng)
        goal = pose_with_label(m, lg, aspect, rng)
        margin = rng.uniform(0.05, 0.3)
        plan = plan_path(m, start, goal, margin=margin)
        check_plan(m, plan, start, goal)
        check_route(m, plan)
        assert np.abs(plan.poses[plan.travel, 2]).min() >= margin - 1e-9


def test_named_geometries_all_pairs():
    """A few geometries away from the example: every label pair in one aspect each."""
    rng = np.random.default_rng(5)
    for geometry, aspect in (((1.3, 0.4, -0.7), 1), ((0.8, 2.0, 0.5), -1), ((2.0, -1.0, 0.3), 1)):
        m = Manipulator(*geometry)
        for ls, lg in itertools.product(range(4), repeat=2):
            start = pose_with_label(m, ls, aspect, rng)
            goal = pose_with_label(m, lg, aspect, rng)
            plan = plan_path(m, start, goal)
            check_plan(m, plan, start, goal)
            check_route(m, plan)


# -------------------------------------------------------------------- refusals
def test_different_aspects_are_refused():
    m = paper_example()
    goal = example_goal()
    other = np.array([np.pi / 4, 0.2, 0.4])  # r < r_Gamma(pi/4) = 0.707: the other aspect
    assert m.aspect(*other) != m.aspect(*goal)
    with pytest.raises(ValueError, match="different aspects.*no singularity-free path"):
        plan_path(m, other, goal)


def test_singular_start_or_goal_is_refused():
    m = paper_example()
    goal = example_goal()
    with pytest.raises(ValueError, match="start.*singular"):
        plan_path(m, [0.3, 0.5, 0.0], goal)
    with pytest.raises(ValueError, match="goal.*singular"):
        plan_path(m, example_start(m), [0.3, float(m.critical_r(0.3)), 0.5])


def test_bad_arguments():
    m = paper_example()
    s, g = example_start(m), example_goal()
    with pytest.raises(ValueError, match="nu = 2 is too low"):
        plan_path(m, s, g, nu=2.0)
    with pytest.raises(ValueError, match="margin must be positive"):
        plan_path(m, s, g, margin=0.0)
    with pytest.raises(ValueError, match="start must"):
        plan_path(m, [0.1, 0.2], g)
    with pytest.raises(TypeError, match="m must be a Manipulator"):
        plan_path((1, 0, 1), s, g)


def test_a_plan_from_a_pose_to_itself_is_that_pose():
    """Start = goal: the plan is the pose alone (no segment to verify; it raised numpy's "zero-size
    array" ValueError before)."""
    m = paper_example()
    plan = plan_path(m, example_start(m), example_start(m))
    np.testing.assert_array_equal(plan.poses, [example_start(m)])
    assert plan.min_abs_det == pytest.approx(abs(float(m.jacobian_determinant(*example_start(m)))))


def test_same_pose_different_level():
    """Same (psi, r), different g: the plan only moves along (1, 1, 1)."""
    m = paper_example()
    start = np.array([np.pi / 4, 1.1, 0.2])
    plan = plan_path(m, start, example_goal())
    check_plan(m, plan, start, example_goal())
    np.testing.assert_allclose(plan.delta - plan.delta[0], 0.0, atol=1e-12)
    assert np.all(plan.labels == 0)


def test_exact_inside_deltoid_agrees_with_the_package_away_from_C():
    """The replay's exact inside-C test against the package's floating-point one, where the
    discriminant is far above its rounding (both decide the same), on three geometries."""
    rng = np.random.default_rng(7)
    for m in (Manipulator(1.0, 0.0, 1.0), Manipulator(1.0, -0.7, 0.4), Manipulator(0.7, 0.35, -1.3)):
        points = rng.uniform(-2.0, 2.0, size=(400, 2))
        disc = am.deltoid_discriminant(m, points)
        clear = np.abs(disc) > 1e-6 * np.max(np.abs(disc))
        assert clear.sum() > 300 and np.any(disc[clear] > 0) and np.any(disc[clear] < 0)
        assert np.array_equal(exactly_inside_deltoid(m, points[clear]), am.inside_deltoid(m, points[clear]))


# ------------------------------------------------- robustness (from test_adversarial)
# Issue 13: near-cusp, near-Sigma_1, near-Sigma_2 starts, thin and scaled geometries, each plan
# replayed by the independent continuation above; the planner's bounds and its copies.
M = Manipulator(1.0, 0.0, 1.0)
START = np.array(example_start(M))
GOAL = goal_pose()


def _replayed(m, start, goal, **kw):
    plan = plan_path(m, start, goal, **kw)
    check_plan(m, plan, start, goal)
    check_route(m, plan)
    return plan


def test_reproducer_next_to_a_cusp_line():
    """Issue 13: a start within 1e-7 (in r) of the cusp line psi = -pi/12 of the paper's example."""
    start = [-0.26179938779914935, -0.17677659529663697, 0.4]
    goal = [-1.308996938995747, -0.8838834764831844, -0.3]
    assert abs(start[1] - float(M.critical_r(start[0]))) < 2e-7
    # the start's joint point is on C to 1e-7: check_route would see a crossing at its first
    # sample, so only the replay and the labels are checked
    for a, b in ((start, goal), (goal, start)):
        plan = plan_path(M, a, b)
        check_plan(M, plan, a, b)
        assert plan.labels[0] == M.assembly_mode_label(*a) and plan.labels[-1] == M.assembly_mode_label(*b)


@pytest.mark.parametrize("gap", [1e-6, 1e-7])
def test_starts_near_cusps_sigma1_and_sigma2(gap):
    rng = np.random.default_rng(3)
    for psi_c in sg.cusp_angles(M):
        for side in (1, -1):
            r = float(M.critical_r(psi_c)) + side * gap
            start = np.array([psi_c, r, 0.4])
            goal = am.start_with_label(M, M.aspect(*start), int(rng.integers(0, 4)))
            _replayed(M, start, goal)
    psi = 0.9  # near Sigma_1 away from the cusps, and near Sigma_2
    for start in ([psi, float(M.critical_r(psi)) + gap, 0.5], [psi, 1.3, gap]):
        goal = am.start_with_label(M, M.aspect(*start), 3)
        _replayed(M, np.array(start), goal)


@pytest.mark.parametrize("h", [1e-3, 1e-4, 1e-6])
def test_thin_triangles_every_label_pair(h):
    """At h = 1e-3 every pair plans, in few samples, replayed and its route checked. Thinner (r
    about 1e3 to 1e5 at these starts), a plan is returned only where its segments are confirmed
    (issue 20): every pair plans with its labels or is refused because a segment could not be
    confirmed, never with another error; at h = 1e-4 most pairs plan (25 of 32 when written), at
    h = 1e-6 (r about 1e5) the start's legs do not fix its g in double precision (g^2 is lost
    against r^2), and the planner says so before planning (segments.pose_resolution)."""
    m = Manipulator(1.0, 0.3, h)
    planned = 0
    # At h = 1e-6 each refusal costs the planner two rounds of planning and checking: one pair
    # per aspect there.
    pairs = list(itertools.product(range(4), repeat=2)) if h >= 1e-4 else [(0, 3)]
    for asp in (1, -1):
        for ls, lg in pairs:
            start = am.start_with_label(m, asp, ls)
            goal = am.start_with_label(m, asp, lg, nu=9.0)
            if h < 1e-3:
                try:
                    plan = plan_path(m, start, goal)
                except ValueError as exc:
                    if h >= 1e-4:
                        assert "fails its verification between samples" in str(exc)
                    else:  # refused up front, and rightly: the legs cannot fix the start
                        assert "too close to a singularity for its legs to fix it" in str(exc)
                        assert pose_resolution(m, start) > RESOLVED
                    continue
            else:
                plan = plan_path(m, start, goal)
            planned += 1
            assert (plan.start_label, plan.goal_label) == (ls, lg) and len(plan) < 20_000
            if h >= 1e-3:
                check_plan(m, plan, start, goal)
                check_route(m, plan)
    if h >= 1e-4:
        assert planned == 32 if h >= 1e-3 else planned >= 20


def test_scaled_manipulator_scales_the_plan():
    """x 3000: the defaults scale, so the plan is the original one with r, g and delta scaled."""
    k = 3000.0
    big = Manipulator(k, 0.0, k)
    assert plan_scale(big) == pytest.approx(k * plan_scale(M))
    start, goal = START * [1, k, k], GOAL * [1, k, k]
    plan = _replayed(big, start, goal)
    small = plan_path(M, START, GOAL)
    assert len(plan) == pytest.approx(len(small), rel=0.05)
    np.testing.assert_allclose(plan.waypoints / k**2, small.waypoints, rtol=1e-6, atol=1e-9)


def test_bounds_of_the_planner():
    with pytest.raises(ValueError, match=r"max_step = 1e-15 is too small.*use max_step >="):
        plan_path(M, START, GOAL, max_step=1e-15)
    with pytest.raises(ValueError, match="max_step must be at most"):
        plan_path(M, START, GOAL, max_step=10.0)
    with pytest.raises(ValueError, match=r"^nu = 1e\+80 is too large"):
        plan_path(M, START, GOAL, nu=1e80)
    with pytest.raises(ValueError, match=r"^margin must be at most"):
        plan_path(M, START, GOAL, margin=1e50)
    with pytest.raises(ValueError, match=r"^margin = 100000 is too large"):
        plan_path(M, START, GOAL, margin=1e5)
    for bad, err in ((np.inf, ValueError), (np.nan, ValueError), (1j, TypeError), (True, TypeError)):
        for name in ("nu", "margin", "max_step"):
            with pytest.raises(err, match=name):
                plan_path(M, START, GOAL, **{name: bad})
    # just within the bound on the samples
    plan = plan_path(M, START, GOAL, max_step=0.0005)
    assert len(plan) <= MAX_SAMPLES


def test_plan_copies_the_callers_arrays():
    start, goal = START.copy(), GOAL.copy()
    plan = plan_path(M, start, goal)
    start[:] = 0.0
    goal[:] = 0.0
    np.testing.assert_array_equal(plan.start, START)
    np.testing.assert_array_equal(plan.goal, GOAL)


# ------------------------------------------------------------- a change of unit changes no plan
UNITS = (1e-4, 1e4)  # the manipulator (kb, kd, kh), its poses (psi, kr, kg), levels k^2 nu
# powers of two: scaling rounds nothing, so the plan is the same to a few roundings (a larger
# difference would be an absolute constant somewhere in the planner; assert_exactly_the_same_plan)
EXACT_UNITS = (2.0**-13, 2.0**13)


def scaled(m, k):
    return Manipulator(k * m.b, k * m.d, k * m.h)


def plan_or_refusal(m, start, goal, k, **kw):
    """plan_path of (kb, kd, kh) from and to the poses scaled by k (levels in ``kw`` by k^2): the
    plan's numbers brought back to k = 1, or ``"refused"``."""
    unit = np.array([1.0, k, k])
    kw = {key: value * k * k for key, value in kw.items()}
    try:
        plan = plan_path(scaled(m, k), np.asarray(start) * unit, np.asarray(goal) * unit, **kw)
    except ValueError:
        return "refused"
    return {
        "samples": len(plan),
        "labels": plan.labels.tolist(),
        "ends": (plan.start_label, plan.goal_label),
        "nu": plan.nu / k**2,
        "waypoints": plan.waypoints / k**2,
    }


def assert_same_plan(there, here, m):
    """The same verdict, and the same plan to rounding: levels and corners (squares of lengths)
    to 1e-9 of max(b, |d|, |h|)^2 plus themselves (the continuation's Newton steps stop at
    1e-13 of the problem's size; a 1e-9 margin, and the counts and labels exactly)."""
    assert (there == "refused") == (here == "refused"), (there, here)
    if here == "refused":
        return
    square = max(m.b, abs(m.d), abs(m.h)) ** 2
    assert there["samples"] == here["samples"] and there["labels"] == here["labels"]
    assert there["ends"] == here["ends"]
    assert abs(there["nu"] - here["nu"]) <= 1e-9 * (square + here["nu"])
    assert there["waypoints"].shape == here["waypoints"].shape
    np.testing.assert_allclose(there["waypoints"], here["waypoints"], rtol=1e-9, atol=1e-9 * square)


EXACT_ROUNDINGS = 16 * np.finfo(float).eps  # a few roundings: see assert_exactly_the_same_plan


def assert_exactly_the_same_plan(there, here, m):
    """The same verdict, and the same plan to a few roundings (for a scaling by a power of two):
    the same samples, labels and ends, the level and the corners within 16 roundings of
    themselves (plus max(b, |d|, |h|)^2 for the corners). Not to the last bit: a thorough run
    found the level 1 rounding apart at k = 2^13, (2.367, 2.367, 1.734) (its @example), where
    1e-9 (assert_same_plan, for the rounded factors 1e-4 and 1e4) would hide an absolute
    constant of up to 1e-9 of the problem's size."""
    assert (there == "refused") == (here == "refused"), (there, here)
    if here == "refused":
        return
    square = max(m.b, abs(m.d), abs(m.h)) ** 2
    assert {key: there[key] for key in ("samples", "labels", "ends")} == {
        key: here[key] for key in ("samples", "labels", "ends")
    }
    assert abs(there["nu"] - here["nu"]) <= EXACT_ROUNDINGS * here["nu"]
    assert there["waypoints"].shape == here["waypoints"].shape
    np.testing.assert_allclose(
        there["waypoints"], here["waypoints"], rtol=EXACT_ROUNDINGS, atol=EXACT_ROUNDINGS * square
    )


@fewer_examples(5)
@given(geometries(), st.integers(0, 2**32 - 1), st.sampled_from([1e-3, 1e-5, 1e-7]))
# a level between what the route's coarse samples need and what its fine samples need: refused
# at the scale 1, accepted at 1e-4 before the check's slack scaled with the level (a probe's draw)
@example(Manipulator(0.841638154764887, -0.09801398108565618, 0.061016014053624064), -1, 1e-5)
# a thorough run's: the level 1 rounding apart at k = 2^-13 or 2^13 (b = d), not to the last bit
@example(Manipulator(0.3, 0.3, 1.3765661851376956), 8033, 1e-3)
def test_plans_and_refusals_do_not_change_with_the_unit(m, seed, below):
    """plan_path of the manipulator and the poses scaled by k = 1e-4 and 1e4 is that of k = 1 brought
    to scale (the same samples, labels, level / k^2, corners / k^2), with the default level and
    with a level ``below`` (relative) under it: refused or not as at k = 1. At k = 2^-13 and 2^13
    (exact) the plan is the same to a few roundings. ``seed = -1`` is the example's pair (labels 1 and
    2 from start_with_label at 6 and 9 length_scale(m)^2)."""
    if seed == -1:
        scale = am.length_scale(m)
        start, goal = am.start_with_label(m, 1, 1, 6 * scale**2), am.start_with_label(m, 1, 2, 9 * scale**2)
    else:
        rng = np.random.default_rng(seed)
        aspect = int(rng.choice([-1, 1]))
        ls, lg = rng.integers(0, 4, 2)
        start, goal = pose_with_label(m, ls, aspect, rng), pose_with_label(m, lg, aspect, rng)
    here = plan_or_refusal(m, start, goal, 1.0)
    for k in UNITS:
        assert_same_plan(plan_or_refusal(m, start, goal, k), here, m)
    for k in EXACT_UNITS:
        assert_exactly_the_same_plan(plan_or_refusal(m, start, goal, k), here, m)
    if here == "refused":
        return
    nu = here["nu"] * (1 - below)
    here = plan_or_refusal(m, start, goal, 1.0, nu=nu)
    for k in UNITS:
        assert_same_plan(plan_or_refusal(m, start, goal, k, nu=nu), here, m)
    for k in EXACT_UNITS:
        assert_exactly_the_same_plan(plan_or_refusal(m, start, goal, k, nu=nu), here, m)


def test_a_raised_level_does_not_change_with_the_unit(monkeypatch):
    """When the fine samples need more than the coarse ones promised (continue_poses raises
    LevelTooLow below a level), the planner raises the level step by step: by the same amounts
    relative to the level at every scale (k = 1e-4, 1e4 against 1; exactly at k = 2^-13, 2^13). Here the continuation refuses
    every level below 1.003 times the first it is asked (three raises at the paper's example),
    the pass at the exact level too, so the plan keeps the raised level."""
    real = planning.continue_poses
    first = []

    def picky(m, waypoints, psi, r, max_step, scale, nu=None, **kw):
        if nu is not None:
            first.append(nu) if not first else None
            if nu < 1.003 * first[0]:
                raise LevelTooLow("below the level the test asks")
        return real(m, waypoints, psi, r, max_step, scale, nu, **kw)

    monkeypatch.setattr(planning, "continue_poses", picky)
    m = paper_example()
    levels = []
    for k in (1.0, *UNITS):
        first.clear()
        plan = plan_or_refusal(m, example_start(m), example_goal(), k)
        assert plan != "refused"
        levels.append(plan["nu"])
    assert levels[0] >= 1.003 * first[0] / 1e8  # (first holds the last scale's: k^2 = 1e8)
    np.testing.assert_allclose(levels[1:], levels[0], rtol=1e-9)
    exact = []  # at k = 2^-13 and 2^13 (exact scaling): the same level to a few roundings
    for k in EXACT_UNITS:
        first.clear()
        plan = plan_or_refusal(m, example_start(m), example_goal(), k)
        assert plan != "refused"
        exact.append(plan["nu"])
    np.testing.assert_allclose(exact, levels[0], rtol=EXACT_ROUNDINGS)


def test_a_corner_next_to_the_start_is_kept_at_every_scale():
    """A start 1e-6 (relative) from the inner gate of arc 1 (the paper's example, label 1, nu = 8)
    to a goal of label 0 off the example's axis of symmetry (where the two ways round C are equally
    long, and rounding chooses): the route's corners at the gate and next to it are 1e-6 of C
    apart, which at the scale 1e-4 was within the 1e-12 (absolute) under which a repeated corner
    was dropped: the plan had one corner and 10 samples fewer. Corners are dropped only within
    1e-12 of plan_scale(m)^2 and their size: the same plan at k = 1e-4, 1e-5 and 1e4 as at 1, and
    to a few roundings at k = 2^-13 and 2^13."""
    m = paper_example()
    centre, middle = am.deltoid_center(m), am.arc_midpoints(m)[1][0]
    inner = centre + 0.8 * (middle - centre)  # the first gate (planning._GATES, 0.2 of the radius)
    sols = m.direct_kinematics(joint_from_nu_delta(8.0, inner + 1e-6 * (centre - inner)))
    sols = sols[np.isfinite(sols[:, 0])]
    start = sols[(am.assembly_mode_label(m, *sols.T) == 1) & (m.aspect(*sols.T) == -1)][0]
    goal = np.array([0.9, 1.2, 0.5])
    here = plan_or_refusal(m, start, goal, 1.0)
    for k in (1e-4, 1e-5, 1e4):
        assert_same_plan(plan_or_refusal(m, start, goal, k), here, m)
    for k in EXACT_UNITS:
        assert_exactly_the_same_plan(plan_or_refusal(m, start, goal, k), here, m)


def _exact_ray_hit(o, u, tri):
    """(t, i): the least t > 0 with o + t u on the edge i of tri (from tri[i]), in exact rational
    arithmetic on the floats."""
    o, u = [Fraction(float(v)) for v in o], [Fraction(float(v)) for v in u]
    best = None
    for i in range(3):
        p = [Fraction(float(v)) for v in tri[i]]
        e = [Fraction(float(a)) - b for a, b in zip(tri[(i + 1) % 3], p, strict=True)]
        det = u[1] * e[0] - u[0] * e[1]  # o + t u = p + s e: t u - s e = p - o, by Cramer's rule
        if det == 0:
            continue
        w = [p[0] - o[0], p[1] - o[1]]
        t, s = (w[1] * e[0] - w[0] * e[1]) / det, (u[0] * w[1] - u[1] * w[0]) / det
        if t > 0 and 0 <= s <= 1 and (best is None or t < best[0]):
            best = t, i
    return float(best[0]), best[1]


@pytest.mark.parametrize("k", [1e-4, 1.0, 1e4])
def test_ray_hit_triangle_scales_with_the_triangle(k):
    """planning._ray_hit_triangle, the ring's projection of the way round C: the distance to the
    boundary of a triangle scaled by k (its lengths are those of the (delta_2, delta_3) plane of a
    manipulator scaled by sqrt(k)) from a point inside, against the exact intersection of the same
    floats, to 10 epsilon times the condition number of the 2 x 2 system of the edge hit (its columns
    of length 1). The last ray meets its edge
    at an angle of 5e-12 rad: the absolute test |det| < 1e-15 skipped that edge at k = 1e-4
    (|det| = 5e-16) and found no hit (inf); relative to the edge's length it is kept."""
    tri = k * np.array([[0.0, 0.0], [1.0, 0.0], [0.5, 1.0]])
    rays = [(tri.mean(axis=0), np.array([np.cos(a), np.sin(a)])) for a in np.linspace(0.1, 6.2, 13)]
    tiny = 5e-12
    rays.append((k * np.array([0.1, 0.5 * tiny]), np.array([1.0, -tiny])))  # grazing: hits [0, 1] x {0}
    for o, u in rays:
        got = planning._ray_hit_triangle(o, u, tri)
        want, i = _exact_ray_hit(o, u, tri)
        e = tri[(i + 1) % 3] - tri[i]
        cond = np.linalg.cond(np.column_stack([u / np.linalg.norm(u), e / np.linalg.norm(e)]))
        assert got == pytest.approx(want, rel=10 * np.finfo(float).eps * cond), (o, u)
    assert want == pytest.approx(0.5 * k, rel=1e-6)  # the grazing ray: to x = 0.6 k on the edge y = 0
