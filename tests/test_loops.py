"""symmetric3rpr.loops: the loops about a cusp (cusp_loop, cusp_loop_table) and the solutions along them.

The loops are verified by an independent replay of every loop made: it continues the pose by
Newton's method on the full kinematic equations (4)-(6) in (psi, r, g), not on the continuation's
map Phi; the crossings of S1 and S2 are checked by counting the solutions of the direct kinematics
along the loop and by a dense sampling of C. The solutions of one aspect along a loop
(loop_solutions) are checked against the direct kinematics, the leg lengths (4)-(6) and the
jacobian of (4)-(6) by numpy.
"""

import functools
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from symmetric3rpr import Manipulator, canonical_pose, paper_example
from symmetric3rpr import loops as lp
from symmetric3rpr.continuation import MAX_SAMPLES
from symmetric3rpr.example_plan import paper_example_plan
from symmetric3rpr.loops import (
    EXAMPLE_LOOP_CUSP,
    EXAMPLE_LOOP_RHO1_SQ,
    cusp_loop,
    cusp_loop_table,
    example_loop,
    loop_solutions,
)
from symmetric3rpr.planning import PathPlan, plan_scale
from symmetric3rpr.singularities import singularity_distances

from .conftest import GEOMETRIES, fewer_examples, geometries, pose_distance
from .segment_replay import replay_segments
from .test_planning import crossings, newton_step, rho_sq_and_jacobian

MAX_STEP = 0.01  # plan_path's default relative to plan_scale(m), which cusp_loop's follows


# --------------------------------------------------------- independent replay
def _newton(m, guess, target):
    """Newton's method on rho^2(psi, r, g) = target from guess; (pose, converged)."""
    y = list(guess)
    tol = 1e-13 * (1 + max(abs(v) for v in target))
    for _ in range(30):
        step, res = newton_step(m, y, target)
        if res < tol:
            return y, True
        y = [a + b for a, b in zip(y, step, strict=True)]
    return y, newton_step(m, y, target)[1] < 1e2 * tol


def replay(m, start, rho_path, scale=1.0):
    """Continue the pose from ``start`` along the joint path, each interval cut into 1, 2, 4, ...
    (at most 64) sub-steps until every sub-step converges from a tangent prediction (one linear
    solve with the jacobian of (4)-(6) at the last pose) with a correction small against the move
    (a jump to another solution would need a large one), psi weighted by ``scale`` against r and g
    (the manipulator's size). Returns the poses at the samples."""
    weight = (scale, 1.0, 1.0)
    x = [float(v) for v in start]
    out = [list(x)]
    for a, b in zip(rho_path[:-1].tolist(), rho_path[1:].tolist(), strict=True):
        for n in (1, 2, 4, 8, 16, 32, 64):
            y, ok = list(x), True
            for i in range(1, n + 1):
                target = [u + (w - u) * i / n for u, w in zip(a, b, strict=True)]
                guess = [s + t for s, t in zip(y, newton_step(m, y, target)[0], strict=True)]
                z, ok = _newton(m, guess, target)
                move = max(w * abs(s - t) for w, s, t in zip(weight, y, z, strict=True))
                drift = max(w * abs(s - t) for w, s, t in zip(weight, z, guess, strict=True))
                if not ok or drift > 0.25 * move + 1e-12 * scale:
                    ok = False
                    break
                y = z
            if ok:
                break
        assert ok, "replay: no sub-stepping converges"
        x = y
        out.append(list(x))
    return np.array(out)


@functools.lru_cache(maxsize=None)
def loop(geometry, c, cusp, label, encircle=True):
    """cusp_loop, computed once per case."""
    return cusp_loop(Manipulator(*geometry), c, cusp, start_label=label, encircle=encircle)


def arcs_at(cusp):
    """The arcs of C meeting at cusp k: arc k runs from cusp k to cusp k + 1 (assembly_modes)."""
    return {cusp, (cusp - 2) % 3 + 1}


def check_loop(m, plan, c, cusp, encircle=True, away=0.1):
    """Everything a loop must satisfy, checked independently of the planner; |det J| stays above
    ``away`` times its least value at the ends."""
    assert isinstance(plan, PathPlan)
    n = len(plan)
    assert plan.rho_sq.shape == (n, 3) and plan.poses.shape == (n, 3)
    assert np.all(plan.rho_sq[:, 0] == c) and np.array_equal(plan.rho_sq[-1], plan.rho_sq[0])
    scale = plan_scale(m)
    assert plan.max_step == pytest.approx(MAX_STEP * scale) and plan.scale == scale
    steps = np.abs(np.diff(plan.poses, axis=0))
    assert np.max(steps[:, 1:]) <= plan.max_step * (1 + 1e-9)
    assert np.max(steps[:, 0]) <= plan.max_step / scale * (1 + 1e-9)
    rho = m.leg_lengths_squared(plan.poses[:, 0], plan.poses[:, 1], plan.poses[:, 2])
    np.testing.assert_allclose(rho, plan.rho_sq, atol=1e-9 * c)  # c = rho1^2 scales with the manipulator
    assert plan.nu == np.sum(plan.rho_sq[0]) and np.all(plan.phase == 1)
    # Replay: arrive at the last pose, a solution of the direct kinematics at the same joint point.
    poses = replay(m, plan.poses[0], plan.rho_sq, scale)
    size = scale + np.max(np.abs(poses))
    np.testing.assert_allclose(poses, plan.poses, atol=1e-7 * size)
    end, start = np.array(canonical_pose(*poses[-1])), np.array(canonical_pose(*poses[0]))
    sols = m.direct_kinematics(plan.rho_sq[-1])
    sols = sols[~np.isnan(sols[:, 0])]
    assert len(sols) == 6
    gap = np.sort(pose_distance(sols, start))[1]  # to the nearest other solution
    # the end is a solution (to the accuracy of the direct kinematics' roots: 1e-8, or on thin
    # triangles, whose roots in the wedge cluster, far less than the gap between solutions)
    assert np.min(pose_distance(sols, end)) < max(1e-8 * size, 1e-3 * gap)
    if encircle:
        assert pose_distance(end, start) > 0.5 * gap
    else:
        assert pose_distance(end, start) < 1e-8 * size
    # |det J| (the jacobian of (4)-(6), by numpy) bounded away from 0, one aspect all along.
    dets = np.linalg.det(rho_sq_and_jacobian(m, poses[:, 0], poses[:, 1], poses[:, 2])[1])
    assert np.all(np.sign(dets) == np.sign(dets[0])) and plan.aspect == np.sign(dets[0]) == 1
    # No closer to a singularity than a tenth of the ends' |det J| (the loops measured reach 0.27).
    assert np.min(np.abs(dets)) >= away * min(abs(dets[0]), abs(dets[-1]))
    # min_abs_det is the minimum along the loop (issue 20): at most the samples', at least the
    # minimum over the equal sub-steps of the independent segment replay over 1.5 ** 2 (each factor
    # of det J moves by at most half its value per sub-step of the package's check)
    sampled = float(np.min(np.abs(dets)))
    assert plan.min_abs_det <= sampled * (1 + 1e-6)
    segments_ok, least = replay_segments(m, plan.rho_sq, plan.poses)
    assert np.all(segments_ok), f"segments {np.flatnonzero(~segments_ok)[:5]} fail the replay"
    assert plan.min_abs_det >= min(least, sampled) / 1.5**2 * (1 - 1e-6)
    # S2 never met, S1 met twice: six real solutions inside the wedge, two outside, and no other
    # change of their number (crossing S2 would change it); none with g near 0.
    all_sols = m.direct_kinematics(plan.rho_sq)
    count = np.sum(~np.isnan(all_sols[:, :, 0]), axis=1)
    runs = [int(k) for i, k in enumerate(count) if i == 0 or k != count[i - 1]]
    assert runs == [6, 2, 6]
    assert np.nanmin(np.abs(all_sols[:, :, 2])) > 1e-3 * math.sqrt(c)
    # Through the two arcs that meet at the cusp (a dense sampling of C), out then in.
    cross = crossings(m, plan)
    assert [leaving for _, _, leaving in cross] == [True, False]
    arcs = [arc for _, arc, _ in cross]
    assert set(arcs) == (arcs_at(cusp) if encircle else {plan.start_label})
    assert arcs == [plan.start_label, plan.goal_label]
    assert plan.labels[0] == plan.start_label == m.assembly_mode_label(*start)
    assert plan.labels[-1] == plan.goal_label == m.assembly_mode_label(*end)
    assert (plan.goal_label != plan.start_label) == encircle


# ----------------------------------------------------------------- the paper
PAPER = (1.0, 0.0, 1.0)
PAPER_CASES = [
    (c, k, label) for c, ks in ((1.0, (1, 2)), (4.0, (1, 2, 3))) for k in ks for label in sorted(arcs_at(k))
]


def test_paper_slices_cusps():
    """The paper's bifurcation values for its example: beta = (1/8, 1/8, 2) (Section IV), so the
    slice rho1^2 = 1 has cusps 1 and 2 and rho1^2 = 4 all three; cusp 3 is refused at rho1^2 = 1."""
    m = paper_example()
    np.testing.assert_allclose(4 * m.critical_r(m.cusp_angles()) ** 2, [1 / 8, 1 / 8, 2], atol=1e-12)
    with pytest.raises(ValueError, match="no cusp number 3"):
        cusp_loop(m, 1.0, 3)


@pytest.mark.parametrize(("c", "cusp", "label"), PAPER_CASES)
def test_paper_example_loops(c, cusp, label):
    plan = loop(PAPER, c, cusp, label)
    check_loop(paper_example(), plan, c, cusp)
    assert plan.start_label == label and plan.goal_label == (arcs_at(cusp) - {label}).pop()


@pytest.mark.parametrize(("c", "cusp", "label"), PAPER_CASES)
def test_paper_example_contrast_loops(c, cusp, label):
    plan = loop(PAPER, c, cusp, label, False)
    check_loop(paper_example(), plan, c, cusp, encircle=False)
    start = loop(PAPER, c, cusp, label)
    np.testing.assert_array_equal(plan.poses[0], start.poses[0])  # the same start


def test_default_start_label():
    """By default the smaller of the two labels that go round the cusp."""
    plan = loop(PAPER, 4.0, 3, None)
    assert plan.start_label == 2
    np.testing.assert_array_equal(plan.poses, loop(PAPER, 4.0, 3, 2).poses)


# ---------------------------------------------------------- other geometries
def _random_geometries():
    rng = np.random.default_rng(20240611)
    named = [(1.0, -0.6, 0.9), (1.0, 1.7, 0.6), (1.3, 0.4, -0.8)]  # d < 0, d > b, h < 0
    drawn = [
        (rng.uniform(0.5, 2.0), rng.uniform(-1.5, 2.5), rng.choice([-1, 1]) * rng.uniform(0.3, 2.0))
        for _ in range(2)
    ]
    return [tuple(float(v) for v in g) for g in named + drawn]


@pytest.mark.parametrize("geometry", _random_geometries())
def test_random_geometries(geometry):
    """Every cusp of a slice with three cusps, from every label that goes round it."""
    m = Manipulator(*geometry)
    c = 1.5 * float(m.bifurcation_values()[2]) + 0.5 * m.b * m.b
    for cusp in (1, 2, 3):
        for label in sorted(arcs_at(cusp)):
            check_loop(m, loop(geometry, c, cusp, label), c, cusp)
    check_loop(m, loop(geometry, c, 1, None, False), c, 1, encircle=False)


def test_slice_between_bifurcation_values():
    """A slice with one cusp (beta_1 < c < beta_2): only that cusp has a loop."""
    m = Manipulator(1.0, 1.7, 0.6)
    beta = m.bifurcation_values()
    c = 0.5 * float(beta[0] + beta[1])
    order = np.argsort(4 * m.critical_r(m.cusp_angles()) ** 2)
    first = int(order[0]) + 1
    check_loop(m, loop((1.0, 1.7, 0.6), c, first, None), c, first)
    for other in order[1:] + 1:
        with pytest.raises(ValueError, match=f"no cusp number {other}"):
            cusp_loop(m, c, int(other))


# -------------------------------------------------------------- the radius
def _cusp_and_s2(m, c, cusp):
    """The cusp point in the slice and its distance to S2 (g = 0), by dense sampling of S2 through
    the leg lengths (4)-(6) directly: delta_i = (rho_i^2 - rho_1^2)/4."""
    psi = m.cusp_angles()[cusp - 1]
    rho = m.leg_lengths_squared(psi, m.critical_r(psi), 0.0)
    point = (rho[1:] - rho[0]) / 4
    t = np.linspace(0, 2 * np.pi, 200001)
    s2 = m.leg_lengths_squared(t, math.sqrt(c) / 2, 0.0)
    return point, np.min(np.linalg.norm((s2[:, 1:] - s2[:, :1]) / 4 - point, axis=1))


def test_radius_meeting_s2_is_refused():
    m = paper_example()
    point, to_s2 = _cusp_and_s2(m, 4.0, 3)
    with pytest.raises(ValueError, match="would meet S2"):
        cusp_loop(m, 4.0, 3, radius=1.02 * to_s2)
    plan = cusp_loop(m, 4.0, 3, radius=0.5 * to_s2)
    check_loop(m, plan, 4.0, 3)
    np.testing.assert_allclose(np.linalg.norm(plan.waypoints - point, axis=1), 0.5 * to_s2, rtol=1e-9)


def test_radius_meeting_another_branch_is_refused():
    """At rho1^2 = 40, S2 is far; the arc of C opposite the cusp (all in S1 there) is at the
    distance 4/3 sqrt(9/8) = sqrt(2) (C is a hypocycloid inscribed in the circle of radius
    sqrt(9/8) about (1/4, 1/4), Section III-C, and the middle of an arc is at a third of it)."""
    m = paper_example()
    assert _cusp_and_s2(m, 40.0, 1)[1] > 1.6
    with pytest.raises(ValueError, match="another branch of S1"):
        cusp_loop(m, 40.0, 1, radius=1.02 * math.sqrt(2))
    check_loop(m, cusp_loop(m, 40.0, 1, radius=0.98 * math.sqrt(2)), 40.0, 1)


def test_default_radius_keeps_farthest_from_singularities():
    """The default loop comes no closer to Sigma_1 and Sigma_2 than loops of other radii (below
    the distance to S2, which limits the radius at rho1^2 = 4 for cusp 3)."""
    m = paper_example()
    to_s2 = _cusp_and_s2(m, 4.0, 3)[1]

    def clearance(plan):
        p = plan.poses
        return min(np.min(np.abs(p[:, 2])), np.min(np.abs(p[:, 1] - m.critical_r(p[:, 0]))))

    best = clearance(loop(PAPER, 4.0, 3, 2))
    for f in (0.2, 0.5, 0.8, 0.9):
        assert best >= clearance(cusp_loop(m, 4.0, 3, radius=f * to_s2)) - 1e-3


# --------------------------------------------------------------- refusals
def test_bad_arguments():
    m = paper_example()
    with pytest.raises(TypeError, match="m must be a Manipulator"):
        cusp_loop((1, 0, 1), 4.0, 1)
    for kwargs, error, text in [
        ({"cusp": 4}, ValueError, r"cusp must be one of \(1, 2, 3\)"),
        ({"cusp": 1.0}, TypeError, "cusp must be an integer"),
        ({"cusp": True}, TypeError, "cusp must be an integer"),
        ({"rho1_sq": -1.0}, ValueError, "rho1_sq must be positive"),
        ({"rho1_sq": "4"}, TypeError, "rho1_sq must be a real number"),
        ({"rho1_sq": math.nan}, ValueError, "rho1_sq must be finite"),
        ({"rho1_sq": 1j}, TypeError, "rho1_sq must be a real number"),
        ({"rho1_sq": 2e10}, ValueError, r"rho1_sq must be at most 1e\+10 \* plan_scale\(m\)\^2"),
        ({"start_label": 0}, ValueError, "label 0 is outside C"),
        ({"start_label": 2}, ValueError, "meets Sigma_1 on both branches"),
        ({"start_label": 5}, ValueError, "start_label must be one of"),
        ({"start_label": "1"}, TypeError, "start_label must be an integer"),
        ({"radius": 0.0}, ValueError, "radius must be positive"),
        ({"radius": [0.1]}, ValueError, "radius must be a scalar"),
        ({"max_step": -0.01}, ValueError, "max_step must be positive"),
        ({"max_step": 1.5}, ValueError, r"max_step must be at most plan_scale\(m\) = 1"),
        (
            {"max_step": 1e-9},
            ValueError,
            r"max_step = 1e-09 is too small: the loop would need about .* use max_step >=",
        ),
        ({"encircle": "no"}, TypeError, r"^encircle must be True or False \(a bool\)"),
    ]:
        args = {"rho1_sq": 4.0, "cusp": 1} | kwargs
        with pytest.raises(error, match=text):
            cusp_loop(m, args.pop("rho1_sq"), args.pop("cusp"), **args)


# ------------------------------------------------ hard cases (issue 13): a loop or a clean refusal
def loop_or_refusal(m, c, cusp, label=None, away=0.1):
    """cusp_loop, checked by check_loop, or None if it refuses with the ValueError that says why."""
    try:
        plan = cusp_loop(m, c, cusp, start_label=label)
    except ValueError as exc:
        assert f"no loop about cusp {cusp}" in str(exc) and "try" in str(exc).lower()
        return None
    check_loop(m, plan, c, cusp, away=away)
    return plan


@pytest.mark.parametrize("h", [1e-3, 1e-4])
def test_thin_triangles(h):
    """b = 1, d = 0.3: cusp 1 (its wedge is wide) has its loops, verified by the replay; cusps 2 and
    3, whose distance to S2 is about 0.005 against joint values of about 1e4 / h, a loop or a
    ValueError."""
    m = Manipulator(1.0, 0.3, h)
    c = 1.5 * float(m.bifurcation_values()[2]) + 0.5
    # |det J| = 512 b h g (r_Gamma - r) (Section III): at the ends |r - r_Gamma| is of the order of
    # r_Gamma ~ 1 / h, along the loop of the order of the loop's size, so the floor goes with h
    # (the loops measured reach 0.033 of the ends' |det J| at h = 1e-3, 0.0071 at h = 1e-4).
    for label in sorted(arcs_at(1)):
        assert loop_or_refusal(m, c, 1, label, away=5 * h) is not None
    for cusp in (2, 3):
        for label in sorted(arcs_at(cusp)):
            loop_or_refusal(m, c, cusp, label, away=5 * h)


def test_scaled_manipulator():
    """x 3000: the loop is the paper's with delta scaled by k^2 and r, g by k (the defaults scale)."""
    k = 3000.0
    big = Manipulator(k, 0.0, k)
    for cusp in (1, 3):
        plan = cusp_loop(big, 4.0 * k * k, cusp)
        check_loop(big, plan, 4.0 * k * k, cusp)
        small = loop(PAPER, 4.0, cusp, None)
        np.testing.assert_allclose(plan.waypoints / k**2, small.waypoints, rtol=1e-6, atol=1e-9)
        assert len(plan) == pytest.approx(len(small), rel=0.05)


@pytest.mark.parametrize("k", [1e-3, 1e-2])
def test_small_manipulators(k):
    """Issue 20: at k = 1e-3 the loop was refused, its last pose missing the leg lengths by 1.56e-14
    (the continuation's Newton tolerance was 1e-13 absolute, 1e-7 of delta there): the tolerances
    scale with the manipulator, and the loop is the paper's with delta scaled by k^2."""
    m = Manipulator(k, 0.0, k)
    plan = cusp_loop(m, 4.0 * k * k, 1)
    check_loop(m, plan, 4.0 * k * k, 1)
    small = loop(PAPER, 4.0, 1, None)
    np.testing.assert_allclose(plan.waypoints / k**2, small.waypoints, rtol=1e-6, atol=1e-9)
    assert len(plan) == pytest.approx(len(small), rel=0.05)


# Default loops refused as "too small for floating point" (issue 20), 0.5 to 1.7 % above the slice
# 4 r_cusp^2 where their cusp appears. The arc of S1 from the cusp to S2 was shorter than the samples
# of C (1e-3 in psi), which gave a bound of 0 on the radius; now it ends where C leaves the slice. The
# wedge is then far wider than rounding: what fails is the search of the radius, which follows the
# pose on at most 256 points of each circle (0.025 rad apart) where the wedge spans 2e-4 to 1e-3 rad.
JUST_ABOVE = [
    ((0.44561289643047236, -0.008102274894131511, 1.254995955988996), 2, 0.005, 2.26e-8),
    ((0.4222430235366019, -2.1830748802734075, -1.9744888791845638), 2, 0.017, 7.0e-4),
]


@pytest.mark.parametrize(("geometry", "cusp", "above", "bound"), JUST_ABOVE)
def test_loops_just_above_their_cusps_slice_are_refused_with_the_true_reason(geometry, cusp, above, bound):
    m = Manipulator(*geometry)
    c = 4.0 * float(m.critical_r(m.cusp_angles()[cusp - 1])) ** 2 * (1.0 + above)
    with pytest.raises(ValueError, match="found no circle on which it is followed") as info:
        cusp_loop(m, c, cusp)
    message = str(info.value)
    assert f"within {bound:.3g} of the cusp" in message and "above twice the distance" in message


def test_a_wedge_below_floating_point_is_refused_with_its_width():
    """0.1 % above the slice of cusp 1: S2 passes within 1e-12 of the cusp, so a circle about it has
    a radius below that, where the wedge is 5e-16 wide: no joint point of it is inside C to
    rounding, and the refusal says so, with the widths."""
    m = Manipulator(2.4735078941125264, 2.751615133287209, -0.8931140712600178)
    c = 4.0 * float(m.critical_r(m.cusp_angles()[0])) ** 2 * 1.001
    with pytest.raises(
        ValueError, match=r"stay within .* of the cusp .* its wedge is .* wide .*, below twice"
    ):
        cusp_loop(m, c, 1)


@pytest.mark.parametrize("eps", [1e-2, 1e-4, 1e-6, 1e-9])
def test_slices_just_above_a_bifurcation_value(eps):
    """c = 4 r_cusp^2 (1 + eps): the cusp is there, but S2 passes within about eps^(3/2) of it."""
    m = paper_example()
    beta = 4 * m.critical_r(m.cusp_angles()) ** 2
    results = [loop_or_refusal(m, float(beta[k - 1]) * (1 + eps), k) for k in (1, 3)]
    if eps >= 1e-2:
        assert results[1] is not None  # cusp 3 at rho1^2 = 2.02


def test_max_step_bounds_the_samples():
    """The loop's samples are refused past MAX_SAMPLES, and accepted just within."""
    m = paper_example()
    with pytest.raises(ValueError, match="max_step = 1e-300 is too small"):
        cusp_loop(m, 4.0, 1, max_step=1e-300)
    plan = cusp_loop(m, 4.0, 3, max_step=0.002)
    assert 0.002 * (len(plan) - 1) > 1.0 and len(plan) <= MAX_SAMPLES


# ------------------------------------------------------------------ the table
def test_cusp_loop_table_paper_slice_4():
    """Six loops (three cusps, two labels each); a loop's length in the joint space is that of
    the 128-gon of its radius in the (delta2, delta3) plane, times 4 (rho_i^2 = rho_1^2 + 4 delta_i)."""
    m = paper_example()
    rows = cusp_loop_table(m, 4.0)
    expected = [(k, label) for k in (1, 2, 3) for label in sorted(arcs_at(k))]
    assert [(r["cusp"], r["start_label"]) for r in rows] == expected
    for r in rows:
        assert {r["start_label"], r["end_label"]} == arcs_at(r["cusp"])
        polygon = 128 * 2 * r["radius"] * math.sin(math.pi / 128)
        assert r["loop_length"] == pytest.approx(4 * polygon, rel=1e-9)
        plan = loop(PAPER, 4.0, r["cusp"], r["start_label"])
        assert r["loop_min_abs_det"] == plan.min_abs_det
        assert r["loop_min_abs_g"] == np.min(np.abs(plan.poses[:, 2]))
        assert r["plan_min_abs_det"] > 0 and r["plan_min_abs_g"] > 0 and r["plan_length"] > 0


# ------------------------------------------------- solutions along a loop
@functools.lru_cache(maxsize=None)
def case(geometry, c, cusp, encircle=True):
    plan = cusp_loop(Manipulator(*geometry), c, cusp, encircle=encircle)
    return plan, loop_solutions(plan)


CASES = [((1.0, 0.0, 1.0), 4.0, k) for k in (1, 2, 3)] + [
    ((1.0, 0.0, 1.0), 1.0, 2),
    ((1.0, -0.6, 0.9), None, 2),
]


def _level(geometry, c):
    """The slice of a case; None: 1.5 beta_3 + b^2 / 2, above the three bifurcation values."""
    m = Manipulator(*geometry)
    return c if c is not None else 1.5 * float(m.bifurcation_values()[2]) + 0.5 * m.b * m.b


def _canonical(poses):
    return np.stack(canonical_pose(poses[..., 0], poses[..., 1], poses[..., 2]), axis=-1)


@pytest.mark.parametrize(("geometry", "c", "cusp"), CASES)
@pytest.mark.parametrize("encircle", [True, False])
def test_solutions_are_those_of_the_direct_kinematics(geometry, c, cusp, encircle):
    m = Manipulator(*geometry)
    plan, sols = case(geometry, _level(geometry, c), cusp, encircle)
    assert sols.poses.shape == (len(plan), 3, 3)
    np.testing.assert_array_equal(sols.poses[:, 0], plan.poses)
    # Every pose shown has the leg lengths of its sample (equations (4)-(6), written out again).
    shown = np.isfinite(sols.poses[..., 0])
    rho = rho_sq_and_jacobian(m, *np.moveaxis(np.where(shown[..., None], sols.poses, 0.0), -1, 0))[0]
    err = np.abs(rho - plan.rho_sq[:, None, :])[shown]
    assert np.max(err) < 1e-8 * (1 + np.max(plan.rho_sq))
    # ... is in the loop's aspect (numpy's determinant of the jacobian of (4)-(6)) ...
    jac = rho_sq_and_jacobian(m, *np.moveaxis(np.where(shown[..., None], sols.poses, 1.0), -1, 0))[1]
    assert np.all(np.sign(np.linalg.det(jac))[shown] == plan.aspect)
    # ... and the three are all the solutions of that aspect: half the real solutions of the DKP.
    dk = m.direct_kinematics(plan.rho_sq)
    real = np.sum(np.isfinite(dk[..., 0]), axis=1)
    np.testing.assert_array_equal(2 * sols.count, real)
    np.testing.assert_array_equal(np.sum(shown, axis=1), sols.count)
    assert set(np.unique(sols.count)) == {1, 3}
    # Each one shown is one of the direct kinematics' (up to (psi + pi, -r, -g)).
    i, j = np.nonzero(shown)
    gaps = pose_distance(dk[i], _canonical(sols.poses[i, j])[:, None, :])
    assert np.max(np.nanmin(gaps, axis=1)) < 1e-8
    assert sols.followed_error < 1e-8
    # The others are distinct from the manipulator's pose, and continuous between the crossings.
    assert np.min(pose_distance(_canonical(sols.poses[i, j][j > 0]), _canonical(plan.poses[i[j > 0]]))) > 1e-6
    steps = np.abs(np.diff(sols.poses[..., 0], axis=0))
    assert np.nanmax(steps) < 0.2


@pytest.mark.parametrize(("geometry", "c", "cusp"), CASES)
def test_the_other_two_merge_at_each_crossing_and_the_end_is_one_of_them(geometry, c, cusp):
    plan, sols = case(geometry, _level(geometry, c), cusp)
    first, second = sols.crossings
    assert len(sols.crossings) == 2
    assert sols.count[0] == sols.count[-1] == 3 and np.all(sols.count[first + 1 : second + 1] == 1)
    # The roots of the two others come together where they vanish and where they are born (a
    # double root of (9)), with opposite g (each meets the mirror image of the other).
    pair_gap = np.abs(sols.poses[:, 1, :2] - sols.poses[:, 2, :2]).max(axis=-1)  # (psi, r)
    assert pair_gap[first] == np.min(pair_gap[: first + 1]) < 0.5 * pair_gap[0]
    assert pair_gap[second + 1] == np.min(pair_gap[second + 1 :]) < 0.5 * pair_gap[-1]
    for i in (first, second + 1):
        assert np.sign(sols.poses[i, 1, 2]) == -np.sign(sols.poses[i, 2, 2])
    # The end is the start's solution number arrives_at, not the start: the mode has changed.
    assert sols.arrives_at in (1, 2)
    end, start = _canonical(plan.poses[-1]), _canonical(sols.poses[0])
    assert pose_distance(end, start[sols.arrives_at]) < 1e-8
    assert pose_distance(end, start[0]) > 1e-3
    np.testing.assert_allclose(sols.fraction[[0, -1]], [0.0, 1.0])
    assert np.all(np.diff(sols.fraction) >= 0)


@pytest.mark.parametrize(("geometry", "c", "cusp"), CASES)
def test_det_j_and_g_along_the_loop_never_vanish(geometry, c, cusp):
    m = Manipulator(*geometry)
    plan, sols = case(geometry, _level(geometry, c), cusp)
    # det J / (512 b h) is numpy's determinant of the jacobian of (4)-(6) at the continued pose,
    # scaled: not the factored form (11) the package uses.
    jac = rho_sq_and_jacobian(m, *plan.poses.T)[1]
    det = np.linalg.det(jac) / (512.0 * m.b * m.h)
    scale = np.max(np.abs(det))
    np.testing.assert_allclose(sols.det_j, det, rtol=0, atol=1e-9 * scale)
    np.testing.assert_array_equal(sols.g, plan.poses[:, 2])
    # Neither vanishes along the loop, though the loop crosses S_1 twice: each keeps one sign,
    # det J that of the aspect, and both stay away from 0 (the planner's margins).
    assert np.all(np.sign(sols.det_j) == plan.aspect)
    assert len(np.unique(np.sign(sols.g))) == 1
    np.testing.assert_allclose(np.min(np.abs(sols.det_j)) * 512.0 * m.b * m.h, plan.min_abs_det, rtol=1e-9)
    np.testing.assert_allclose(np.min(np.abs(sols.g)), plan.margin, rtol=1e-9)


@pytest.mark.parametrize(("geometry", "c", "cusp"), CASES[:2])
def test_contrast_loop_comes_back_to_its_start(geometry, c, cusp):
    plan, sols = case(geometry, _level(geometry, c), cusp, False)
    assert sols.arrives_at == 0 and len(sols.crossings) == 2
    assert pose_distance(_canonical(plan.poses[-1]), _canonical(plan.poses[0])) < 1e-8


def test_example_loop():
    """The book's loop: cusp 1 of the slice rho1^2 = 4 (above beta_3 = 2, Section IV)."""
    plan = example_loop()
    assert (EXAMPLE_LOOP_RHO1_SQ, EXAMPLE_LOOP_CUSP) == (4.0, 1)
    assert np.all(plan.rho_sq[:, 0] == 4.0) and 4.0 > paper_example().bifurcation_values()[2]
    np.testing.assert_array_equal(plan.poses, case((1.0, 0.0, 1.0), 4.0, 1)[0].poses)


def test_refusals():
    with pytest.raises(TypeError, match="plan must be a PathPlan"):
        loop_solutions("loop")
    with pytest.raises(ValueError, match="plan must be a loop from loops.cusp_loop"):
        loop_solutions(paper_example_plan())


# ------------------------------------------- the vectorised searches of a loop's geometry
# cusp_loop's bisections and minimum searches evaluate many points per NumPy call (loops._narrow,
# loops._grid_min); here they are checked against the scalar searches they replace, one call per
# halving or golden-section step, written out again.
def _bisection(holds, lo, hi):
    """Scalar bisection to rounding: ``holds`` True at lo, False at hi."""
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        lo, hi = (mid, hi) if holds(mid) else (lo, mid)
    return lo, hi


def _golden(f, a, b, steps=80):
    """Scalar golden-section search: the least value of f found on [a, b]."""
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
    return min(f1, f2)


def _slice_of(m, cusp, above):
    """A slice with cusp number ``cusp``: c = 4 r_cusp^2 * above plus a hundredth of plan_scale(m)^2."""
    r_k = float(m.critical_r(m.cusp_angles()[cusp - 1]))
    return 4.0 * r_k * r_k * above + 0.01 * plan_scale(m) ** 2


@fewer_examples(3)
@given(geometries(), st.integers(1, 3), st.floats(1.02, 4.0), st.floats(0.02, 0.98))
def test_branch_points_are_those_of_a_scalar_bisection(m, cusp, above, fraction):
    """The points of the two branches of C at the cusp at a distance from it (loops._branch_points,
    35 halvings of the run's samples, both branches in one search) are those of a scalar bisection
    to rounding, to the width of the package's last bracket times the speed of C there, plus the
    rounding of Phi's terms (a_i^2, 2 a_i r, of size (plan_scale + |r_Gamma|)^2)."""
    geo = lp._cusp_slice(m, _slice_of(m, cusp, above), cusp)
    radius = fraction * geo.limit
    points = lp._branch_points(m, geo, np.array([radius]))[:, 0]
    eps = np.finfo(float).eps
    for (psi, d, _), point in zip(geo.runs, points, strict=True):
        i = int(np.clip(np.searchsorted(d, radius), 1, len(d) - 1))

        def curve(t):
            return m.deltas(t, m.critical_r(t))

        lo, hi = _bisection(
            lambda t: float(np.linalg.norm(curve(t) - geo.point)) < radius, psi[i - 1], psi[i]
        )
        expected = curve(hi)
        width = (psi[i] - psi[i - 1]) * 2.0**-35
        on_bracket = curve(np.linspace(psi[i - 1], psi[i], 9))
        chord = np.max(np.abs(np.diff(on_bracket, axis=0)))
        speed = 2.0 * chord / ((psi[i] - psi[i - 1]) / 8)  # twice the largest chord speed on the bracket
        size = (plan_scale(m) + float(np.max(np.abs(m.critical_r(psi))))) ** 2
        tol = speed * width + 64 * eps * size
        assert np.max(np.abs(point - expected)) <= tol
        assert abs(float(np.linalg.norm(point - geo.point)) - radius) <= tol


@fewer_examples(3)
@given(geometries(), st.integers(1, 3), st.floats(1.02, 4.0))
def test_distance_to_s2_is_that_of_a_golden_section_search(m, cusp, above):
    """The distance from the cusp to S2 (g = 0, Phi(psi, sqrt(c)/2) over a turn) that bounds the
    loop's radius: the least of the same 12288 samples as cusp_loop's, refined at an interior
    minimum by 80 scalar golden-section steps, to the rounding of Phi's terms (size
    (plan_scale + sqrt(c)/2)^2)."""
    c = _slice_of(m, cusp, above)
    geo = lp._cusp_slice(m, c, cusp)
    half = 0.5 * math.sqrt(c)

    def dist(t):
        return np.linalg.norm(m.deltas(t, half) - geo.point, axis=-1)

    grid = np.linspace(0.0, 2.0 * np.pi, 4 * lp._CURVE_SAMPLES, endpoint=False)
    values = dist(grid)
    j = int(np.argmin(values))
    expected = float(values[j])
    if 0 < j < len(grid) - 1:
        expected = min(expected, _golden(lambda t: float(dist(t)), grid[j - 1], grid[j + 1]))
    size = (plan_scale(m) + half) ** 2
    assert abs(geo.to_s2 - expected) <= 64 * np.finfo(float).eps * size


# ------------------------------------------- the unchecked forms and the sweeps of the radius search
# The radius search of cusp_loop evaluates equations (7)-(8) and (11) through unchecked forms
# (loops._gamma_r, _phi_of, _c_coordinates, _c_distances, _det_sign_positive, _clearance): they
# must give the floats of the checked functions exactly, so that the loops are those the checked
# functions would give. And the choices of its tracked loops (loops._nearest_roots, sweeps of a
# fixed-point iteration) must be those of the step-by-step walk, written out here in scalars.
@fewer_examples(2)
@given(
    geometries(),
    st.lists(st.floats(-10.0, 10.0), min_size=1, max_size=40),
    st.floats(-5.0, 5.0),
    st.floats(-5.0, 5.0),
    st.tuples(st.floats(-20.0, 20.0), st.floats(-20.0, 20.0)),
)
def test_unchecked_forms_give_the_floats_of_the_checked_ones(m, psi, r, g, point):
    psi = np.array(psi)
    r_psi = np.full_like(psi, r) + 0.1 * psi  # a different r at each angle
    g_psi = np.full_like(psi, g) - 0.2 * psi
    point = np.array(point)
    c, s = np.cos(psi), np.sin(psi)
    curve = m.deltas(psi, m.critical_r(psi))
    np.testing.assert_array_equal(lp._gamma_r(m, c, s), m.critical_r(psi))
    np.testing.assert_array_equal(np.stack(lp._phi_of(m, c, s, r_psi), axis=-1), m.deltas(psi, r_psi))
    np.testing.assert_array_equal(np.stack(lp._c_coordinates(m, psi), axis=-1), curve)
    np.testing.assert_array_equal(lp._c_distances(m, psi, point), np.linalg.norm(curve - point, axis=-1))
    np.testing.assert_array_equal(
        lp._det_sign_positive(m, psi, r_psi, g_psi), m.jacobian_determinant(psi, r_psi, g_psi) > 0
    )
    poses = np.stack([psi, r_psi, g_psi], axis=-1)[None]
    np.testing.assert_array_equal(
        lp._clearance(m, poses), np.min(singularity_distances(m, poses), axis=(-2, -1))
    )


def _walk(roots, mine, first, psi0):
    """The step-by-step walk of loops._nearest_roots in scalars: per row, from ``first`` at ``psi0``,
    each next root shifted by the multiple of pi nearest the linear prediction, the nearest chosen
    (the first of equals); clear if the nearest is less than half as far as the next."""
    rows, n, width = roots.shape
    picks, psis, clear = np.zeros((rows, n), dtype=int), np.zeros((rows, n)), np.ones(rows, dtype=bool)
    for i in range(rows):
        picks[i, 0], psis[i, 0] = first[i], psi0[i]
        for k in range(1, n):
            guess = psis[i, 0] if k == 1 else 2.0 * psis[i, k - 1] - psis[i, k - 2]
            dist, cand = [], []
            for j in range(width):
                root = float(roots[i, k, j])
                cand.append(root + round((guess - root) / math.pi) * math.pi)
                dist.append(abs(cand[-1] - guess) if mine[i, k, j] else math.inf)
            best = min(range(width), key=lambda j: dist[j])
            second = min((dist[j] for j in range(width) if j != best), default=math.inf)
            clear[i] &= math.isfinite(dist[best]) and dist[best] < 0.5 * second
            picks[i, k], psis[i, k] = best, cand[best]
    return picks, psis, clear


@given(
    st.integers(1, 4),
    st.integers(2, 90),
    st.integers(0, 2**32 - 1),
    st.floats(0.0, 0.5),
    st.sampled_from([(16, 24), (1, 24), (0, 24), (40, 3), (3, 65)]),
)
def test_nearest_roots_are_those_of_the_step_by_step_walk(rows, n, seed, drift, sweeps):
    """Random roots (smooth tracks plus noise, or jumps: drift 0 is pure noise), masks and starts,
    with the package's sweeps and window and others (none, few, tiny windows): the same picks and
    angles float for float, and the same verdicts, as the walk."""
    rng = np.random.default_rng(seed)
    tracks = np.cumsum(rng.normal(0.0, drift + 1e-3, (rows, n, 6)), axis=1) + rng.uniform(-1.5, 1.5, 6)
    roots = np.where(rng.random((rows, n, 6)) < 0.2, rng.uniform(-1.6, 1.6, (rows, n, 6)), tracks)
    mine = rng.random((rows, n, 6)) < 0.6
    first = rng.integers(0, 6, rows)
    psi0 = roots[np.arange(rows), 0, first]
    saved = lp._SWEEPS, lp._WINDOW
    try:
        lp._SWEEPS, lp._WINDOW = sweeps
        got = lp._nearest_roots(roots, mine, first, psi0)
    finally:
        lp._SWEEPS, lp._WINDOW = saved
    for a, b in zip(got, _walk(roots, mine, first, psi0), strict=True):
        np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("geometry", [g for g in GEOMETRIES if abs(g.h) > 0.1])  # not the thin one: refusals
@pytest.mark.parametrize("cusp", [1, 2, 3])
@pytest.mark.parametrize("which", [0, 1])
def test_loop_start_is_the_solution_of_its_label_at_its_first_point(geometry, cusp, which):
    """cusp_loop takes its start from the radius search's tracked loop: it is the solution of the
    start label in the aspect det J > 0 of the direct kinematics at the loop's first joint point,
    found again here (loops._loop_start), and that solution has the label (assembly_mode_label)."""
    m = geometry
    c = _slice_of(m, cusp, 2.0)
    label = lp._loop_labels(m, cusp)[which]
    plan = cusp_loop(m, c, cusp, start_label=label)
    np.testing.assert_array_equal(plan.start, lp._loop_start(m, c, plan.waypoints[0], label))
    assert m.assembly_mode_label(*plan.start) == label and m.aspect(*plan.start) == 1


@fewer_examples(10)
@given(geometries(), st.sampled_from([1, 2, 3]))
def test_loops_and_their_solutions_do_not_change_with_the_unit(m, cusp):
    """cusp_loop and loop_solutions of (kb, kd, kh) in the slice k^2 c are those of (b, d, h) in c
    brought to scale, for k = 1e-4 and 1e4 (c = 1.5 beta_3 + plan_scale(m)^2 / 2: three cusps):
    refused or not, the same samples and labels, counts, crossings and end solution, and a
    followed error (a length) k times that at k = 1 to rounding: within 10 times it plus 1e3 eps
    times the loop's size (plan_scale(m) and the largest |r|, |g|). Before, the error mixed psi
    (radians) with r and g: at k = 1e-5 it was 3e4 times k times that at k = 1."""
    scale = plan_scale(m)
    c = 1.5 * float(m.bifurcation_values()[2]) + 0.5 * scale * scale

    def loop_and_solutions(k):
        try:
            plan = cusp_loop(Manipulator(k * m.b, k * m.d, k * m.h), c * k * k, cusp)
        except ValueError:
            return None
        return plan, loop_solutions(plan)

    here = loop_and_solutions(1.0)
    for k in (1e-4, 1e4):
        there = loop_and_solutions(k)
        assert (there is None) == (here is None)
        if here is None:
            continue
        (plan, sols), (plan_k, sols_k) = here, there
        assert len(plan_k) == len(plan) and plan_k.labels.tolist() == plan.labels.tolist()
        assert sols_k.count.tolist() == sols.count.tolist()
        assert sols_k.crossings.tolist() == sols.crossings.tolist() and sols_k.arrives_at == sols.arrives_at
        size = scale + float(np.max(np.abs(plan.poses[:, 1:])))
        assert sols_k.followed_error / k <= 10 * sols.followed_error + 1e3 * np.finfo(float).eps * size
