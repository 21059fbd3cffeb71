"""symmetric3rpr.widgets.path: the path explorer, driven over its controls, and its player.

The plan shown is checked independently (leg lengths of its poses, one aspect
all along, the distances reported against those of the poses); each control is
driven over its range, and the constructor's arguments are checked.
"""

import io

import numpy as np
import pytest
from PIL import Image

from symmetric3rpr import Manipulator, canonical_pose, paper_example, plan_path
from symmetric3rpr.assembly_modes import start_with_label
from symmetric3rpr.example import GOAL_POSE
from symmetric3rpr.example_plan import example_start
from symmetric3rpr.widgets import path as wp

from .widgets_support import drive, numbers, refuses_what_no_control_holds


@pytest.fixture(scope="module")
def path():
    return wp.path_explorer().explorer


def test_path_explorer_opens_on_the_paper_example(path):
    """Section V, Fig. 11: from a label-3 start to the goal (label 0), in one aspect."""

    m = paper_example()
    plan = path.plan
    assert plan is not None and path.message is None
    np.testing.assert_allclose(plan.start, example_start(m))
    assert (plan.start_label, plan.goal_label) == (3, 0)
    assert "start label 3 → goal label 0" in path.status_text
    # Independent checks of the plan shown: leg lengths of the poses, one aspect all along.
    poses = plan.poses
    np.testing.assert_allclose(m.leg_lengths_squared(*poses.T), plan.rho_sq, atol=1e-9)
    assert np.all(np.sign(m.jacobian_determinant(*poses.T)) == plan.aspect)
    # The smallest distances reported are those of the poses.
    gaps = np.stack([np.abs(poses[:, 2]), np.abs(poses[:, 1] - m.critical_r(poses[:, 0]))], axis=-1)
    np.testing.assert_allclose(path.shown["min_distances"], gaps.min(axis=0))
    assert gaps[:, 0].min() >= plan.margin - 1e-12
    printed = numbers(path.status_lines[1])
    assert printed[0] == pytest.approx(gaps[:, 0].min(), rel=2e-3)


def test_path_explorer_frames(path):
    m = paper_example()
    frame = path.controls["frame"]
    assert frame.max == path.play.max == len(path.frames) - 1
    for k in drive(path, "frame"):
        i = path.frames[k]
        plan = path.plan
        assert path.shown["sample"] == i
        np.testing.assert_allclose(path.shown["pose"], plan.poses[i])
        assert path.shown["label"] == plan.labels[i]
        marker = [ln for ln in path.axes[1].lines if ln in path._dynamic][0]
        np.testing.assert_allclose(marker.get_xydata()[0], plan.delta[i])
        platform = [a for a in path._dynamic if a.axes is path.axes[0] and hasattr(a, "get_xy")][-1]
        np.testing.assert_allclose(platform.get_xy()[:3], m.platform(*plan.poses[i]), atol=1e-12)
    path.set(frame=frame.max)
    assert path.shown["sample"] == len(path.plan) - 1
    # The last sample is the goal (psi modulo 2 pi).
    goal = path.plan.goal
    assert np.allclose(path.shown["pose"][1:], goal[1:]) or np.allclose(path.shown["pose"][1:], -goal[1:])


def test_path_explorer_blitted_frame_equals_full_redraw(path):
    path.set(frame=7)
    blitted = np.asarray(_png_array(path.image.value))
    path._background = None
    full = np.asarray(_png_array(path.png()))
    assert np.array_equal(blitted, full)


@pytest.mark.parametrize(
    "options", [{}, {"limits": (0.0, 2.5)}, {"mode": "loop around a cusp", "start_label": 1}]
)
def test_the_frames_moved_are_the_frames_drawn_anew(options):
    """A frame reached by moving the last one's parts (manipulator, point, sample line, title) has the
    pixels of that frame drawn anew on the plan's figure; and every frame moves the same artists."""
    e = wp.PathExplorer(**options)
    moving = list(e._dynamic)
    for k in (5, 1, len(e.frames) - 1):
        e.set(frame=k)
        assert e._dynamic == moving  # moved, not made again
        moved = _png_array(e.image.value)
        for artist in e._dynamic:
            artist.remove()
        e._dynamic, e._moving, e._background = [], None, None
        e._draw_frame(e.plan, k)  # made anew
        assert np.array_equal(_png_array(e.png()), moved)
        moving = list(e._dynamic)


@pytest.mark.parametrize(
    "options, steps",
    [
        (
            {},
            [{"goal_psi": -40.0}, {"goal_r": 1.0}, {"start_label": 1}, {"goal_g": -1.5}, {"goal_psi": 60.0}],
        ),
        (
            {"limits": (0.0, 2.5)},
            [{"rho_max": 4.0}, {"goal_psi": -40.0}, {"rho_min": 0.2}, {"rho_max": 4.5}, {"start_label": 2}],
        ),
        (
            {"mode": "loop around a cusp", "start_label": 1},
            [
                {"rho1_sq": 6.0},
                {"cusp": 2},
                {"rho1_sq": 2.5},
                {"start_label": 2},
                {"cusp": 3},
                {"rho1_sq": 9.0},
            ],
        ),
    ],
)
def test_a_new_plan_drawn_over_the_last_is_the_plan_drawn_anew(options, steps):
    """Each new plan given to the curves, labels and lines of the last (the plotting functions' reuse):
    the pixels of the same plan drawn on cleared panels, at its first frame and at another; over a
    run of plans, a refusal in between, the stroke off and on, and the loop mode."""
    e, fresh = wp.PathExplorer(**options), wp.PathExplorer(**options)
    steps = [*steps, {"goal_g": 0.0}, {"goal_g": 0.5}, {"limit_stroke": "limits" not in options}]
    steps += [{"mode": "loop around a cusp"}, {"mode": "plan"}, {"goal_psi": 10.0}]
    reused = 0
    for step in steps:
        kind = e._static_kind
        e.set(**step)
        reused += e.plan is not None and kind == e._static_kind
        fresh.set(**e.values())
        fresh._clear()
        fresh.plan = None
        fresh.update()  # drawn anew (at the first frame)
        fresh.set(frame=e.values()["frame"])  # a step that kept the plan kept its frame
        assert e.status_text == fresh.status_text
        assert np.array_equal(_png_array(e.image.value), _png_array(fresh.image.value)), step
        if e.plan is not None:
            e.set(frame=3)
            fresh.set(frame=3)
            assert np.array_equal(_png_array(e.image.value), _png_array(fresh.image.value)), step
    assert reused >= 5
    counts = [len(ax.get_children()) for ax in e.axes]
    assert counts == [len(ax.get_children()) for ax in fresh.axes]  # nothing left behind


def _png_array(data):
    return np.asarray(Image.open(io.BytesIO(bytes(data))))


def test_path_explorer_start_labels(path):
    path.set(start_by="label")
    for label in path.controls["start_label"].options:
        path.set(start_label=label)
        assert path.error is None and path.message is None
        plan = path.plan
        assert plan.start_label == label == plan.labels[0]
        assert plan.goal_label == plan.labels[-1] == paper_example().assembly_mode_label(*plan.goal)
        assert path.controls["start_r"].disabled and not path.controls["start_label"].disabled
    path.set(start_label=3)


@pytest.mark.parametrize("name", ["start_psi", "start_r", "start_g"])
def test_path_explorer_start_pose_over_its_range(path, name):
    m = paper_example()
    path.set(start_by="pose")
    for _ in drive(path, name):
        v = path.values()
        start = np.array([v["start_psi"] * np.pi / 180, v["start_r"], v["start_g"]])
        goal = np.array([v["goal_psi"] * np.pi / 180, v["goal_r"], v["goal_g"]])
        if start[2] == 0:
            assert "singular" in path.message and "Σ2" in path.message and path.plan is None
        elif m.aspect(*start) != m.aspect(*goal):
            assert "different aspects" in path.message and path.plan is None
        elif path.plan is None:
            assert "characteristic surface" in path.message
        else:
            assert path.message is None
            assert path.plan.start_label == m.assembly_mode_label(*start)
            np.testing.assert_allclose(path.plan.start, start)
    path.set(start_by="label")


@pytest.mark.parametrize("name", ["goal_psi", "goal_r", "goal_g"])
def test_path_explorer_goal_over_its_range(path, name):
    m = paper_example()
    for _ in drive(path, name):
        v = path.values()
        goal = np.array([v["goal_psi"] * np.pi / 180, v["goal_r"], v["goal_g"]])
        if goal[2] == 0:
            assert "singular" in path.message and path.plan is None
        elif path.plan is None:
            assert "characteristic surface" in path.message or "Σ1" in path.message
        else:
            assert path.message is None
            assert path.plan.goal_label == m.assembly_mode_label(*goal)
            assert path.plan.aspect == m.aspect(*goal)


@pytest.mark.parametrize("label", [-1, 4, 7])
def test_path_explorer_refuses_a_start_label_that_is_no_label(label):
    with pytest.raises(ValueError, match=f"start_label must be one of 0, 1, 2, 3, got {label}"):
        wp.path_explorer(start_label=label)


@pytest.mark.parametrize("label", [True, 3.0, "3", None, [3]])
def test_path_explorer_refuses_a_start_label_of_the_wrong_type(label):
    with pytest.raises(TypeError, match="start_label must be one of 0, 1, 2, 3"):
        wp.path_explorer(start_label=label)


@pytest.mark.parametrize(
    "goal, match",
    [
        ((1, 2), r"goal must be a sequence of 3 numbers .*got shape \(2,\)"),
        ((45.0, 1.1, 0.4, 0.0), r"got shape \(4,\)"),
        (np.zeros((1, 3)), r"got shape \(1, 3\)"),
        ((95.0, 1.1, 0.4), r"goal\[0\] must be a number in \[-90, 89\]"),
        ((45.0, 2.5, 0.4), r"goal\[1\] must be a number in \[-2, 2\]"),
        ((45.0, 1.1, -3.0), r"goal\[2\] must be a number in \[-2, 2\]"),
        ((45.0, np.nan, 0.4), r"goal\[1\] must be a finite number"),
        ((np.inf, 1.1, 0.4), r"goal\[0\] must be a finite number"),
        ((45.0, [1.1], 0.4), r"goal\[1\] must be a single number"),
    ],
)
def test_path_explorer_refuses_a_bad_goal(goal, match):
    with pytest.raises(ValueError, match=match):
        wp.path_explorer(goal=goal)


@pytest.mark.parametrize("goal", ["abc", 45.0, None, (45.0, "1.1", 0.4), (45.0, 1.1, True), (45j, 1.1, 0.4)])
def test_path_explorer_refuses_a_goal_of_the_wrong_type(goal):
    with pytest.raises(TypeError, match="goal"):
        wp.path_explorer(goal=goal)


def test_path_explorer_with_a_singular_goal_says_so():
    """A goal in range but on Sigma2: no traceback, the status says why there is no plan."""
    e = wp.PathExplorer(goal=(45.0, 1.1, 0.0))
    assert e.plan is None and e.error is None and "singular" in e.message
    assert "goal" in e.message  # it said "pose is singular", which pose not named
    with pytest.raises(ValueError, match="no plan to play: .*singular"):
        wp.path_player(frames=2, goal=(45.0, 1.1, 0.0))


def test_path_explorer_start_sliders_open_on_the_labelled_start():
    """The start-pose sliders open on the start of the chosen label (the paper's start for label 3)."""
    e = wp.PathExplorer(start_label=3)
    v = e.values()
    np.testing.assert_allclose(
        [v["start_psi"] * np.pi / 180, v["start_r"], v["start_g"]], example_start(paper_example()), atol=1e-6
    )
    e.set(start_by="pose")  # the same start given as a pose: the same plan
    assert e.message is None and e.plan.start_label == 3


def test_path_explorer_set_refuses_what_its_controls_cannot_hold(path):
    for name in ("goal_r", "start_g"):
        refuses_what_no_control_holds(name, lambda v, name=name: path.set(**{name: v}))
    with pytest.raises(ValueError, match="frame must be an integer in"):
        path.set(frame=path.controls["frame"].max + 1)
    with pytest.raises(ValueError, match="start_by must be one of 'label', 'pose'"):
        path.set(start_by="goal")
    assert path.plan is not None and path.message is None


def test_path_player_checks_its_arguments():
    with pytest.raises(ValueError, match=r"goal must be a sequence of 3 numbers"):
        wp.path_player(frames=2, goal=(1, 2))
    with pytest.raises(ValueError, match="start_label must be one of"):
        wp.path_player(frames=2, start_label=7)
    with pytest.raises(TypeError, match="frames"):
        wp.path_player(frames=2.5)
    assert wp.path_player(frames=2).data.count("data:image/png;base64") == 2


# ------------------------------------------------------------ loop around a cusp
@pytest.fixture(scope="module")
def looping():
    return wp.path_explorer(mode="loop around a cusp").explorer


def test_loop_mode_shows_a_loop_that_changes_the_assembly_mode(looping):
    """The loop shown is checked independently: one slice, a closed joint path, the leg lengths of
    its poses, one aspect, and its end another solution of the direct kinematics at its start's point."""
    m = paper_example()
    plan = looping.plan
    assert looping.message is None and looping.error is None
    assert np.all(plan.rho_sq[:, 0] == looping.controls["rho1_sq"].value)
    np.testing.assert_array_equal(plan.rho_sq[0], plan.rho_sq[-1])
    np.testing.assert_allclose(m.leg_lengths_squared(*plan.poses.T), plan.rho_sq, atol=1e-9)
    assert np.all(np.sign(m.jacobian_determinant(*plan.poses.T)) == plan.aspect)
    sols = m.direct_kinematics(plan.rho_sq[0])
    end = np.array(s3_canonical(plan.poses[-1]))
    assert np.min(np.max(np.abs(sols - end), axis=1)) < 1e-8
    assert np.max(np.abs(end - np.array(s3_canonical(plan.poses[0])))) > 1e-3
    assert plan.start_label == looping.controls["start_label"].value != plan.goal_label
    assert f"label {plan.start_label} → label {plan.goal_label}" in looping.status_text
    # Plan controls are disabled, loop controls enabled.
    assert looping.controls["goal_r"].disabled and not looping.controls["cusp"].disabled


def test_loop_mode_frames_follow_the_loop(looping):
    plan = looping.plan
    for k in drive(looping, "frame"):
        i = looping.frames[k]
        assert looping.shown["sample"] == i
        marker = [ln for ln in looping.axes[1].lines if ln in looping._dynamic][0]
        np.testing.assert_allclose(marker.get_xydata()[0], plan.rho_sq[i, 1:])
        platform = [a for a in looping._dynamic if a.axes is looping.axes[0] and hasattr(a, "get_xy")][-1]
        np.testing.assert_allclose(
            platform.get_xy()[:3], paper_example().platform(*plan.poses[i]), atol=1e-12
        )


def test_loop_mode_over_cusps_labels_and_slices(looping):
    m = paper_example()
    beta = 4 * m.critical_r(m.cusp_angles()) ** 2  # where each half-line of cusps starts (Section IV)
    for cusp in (1, 2, 3):
        arcs = {cusp, (cusp - 2) % 3 + 1}  # arc k runs from cusp k to cusp k + 1
        for label in (1, 2, 3):
            for c in (1.0, 4.0):
                looping.set(cusp=cusp, start_label=label, rho1_sq=c)
                assert looping.error is None
                if c <= beta[cusp - 1]:
                    assert f"no cusp number {cusp}" in looping.message or "has no loop" in looping.message
                elif label not in arcs:
                    assert "has no loop" in looping.message and looping.plan is None
                else:
                    assert looping.message is None
                    assert {looping.plan.start_label, looping.plan.goal_label} == arcs
    looping.set(cusp=1, start_label=3, rho1_sq=4.0)


def test_loop_mode_refuses_bad_values():
    with pytest.raises(ValueError, match="mode must be one of 'plan', 'loop around a cusp'"):
        wp.path_explorer(mode="loop")
    with pytest.raises(ValueError, match=r"rho1_sq must be a number in \[0.5, 10\]"):
        wp.path_explorer(mode="loop around a cusp", rho1_sq=20.0)
    with pytest.raises(TypeError, match="cusp must be one of 1, 2, 3"):
        wp.path_explorer(mode="loop around a cusp", cusp=1.0)


def test_loop_player():
    html = wp.path_player(frames=3, mode="loop around a cusp").data
    assert html.count("data:image/png;base64") == 3 and "http" not in html


def s3_canonical(pose):
    return canonical_pose(*pose)


# ------------------------------------------------------------ the stroke (issue 21)
def _start_goal(explorer):
    """The start and goal of the plan shown, as the explorer's controls give them."""
    return explorer.plan.start, explorer.plan.goal


def _inside(m, plan, lo, hi):
    """Every sample's legs, recomputed from its pose, inside [lo, hi] (to the rounding of squaring)."""
    legs_sq = m.leg_lengths_squared(*plan.poses.T)
    tol = 1e-9 * hi * hi
    return bool(np.all(legs_sq >= lo * lo - tol) and np.all(legs_sq <= hi * hi + tol))


@pytest.fixture(scope="module")
def stroke():
    return wp.path_explorer(limits=(0.0, 2.5)).explorer


def test_the_stroke_is_off_by_default_and_the_plan_is_todays(path):
    m = paper_example()
    assert path.controls["limit_stroke"].value is False
    assert path.controls["rho_min"].disabled and path.controls["rho_max"].disabled
    plan = path.plan
    assert plan.limits is None
    today = plan_path(m, plan.start, plan.goal)
    np.testing.assert_array_equal(plan.rho_sq, today.rho_sq)
    # moving the (disabled) stroke sliders with the stroke off changes nothing
    path.set(rho_max=2.0)
    assert path.message is None and path.plan is plan
    path.set(rho_max=2.5)
    # the right panel shows the distances, not the legs
    assert "distances" in path.axes[2].get_title()


def test_the_stroke_on_plans_inside_it_and_draws_it(stroke):
    m = paper_example()
    assert not stroke.controls["rho_min"].disabled
    for lo, hi in [(0.0, 2.5), (0.5, 3.0), (1.0, 4.0), (0.0, 6.0)]:
        stroke.set(rho_min=lo, rho_max=hi)
        assert stroke.message is None and stroke.error is None
        plan = stroke.plan
        np.testing.assert_allclose(plan.limits.rho_min, lo)
        np.testing.assert_allclose(plan.limits.rho_max, hi)
        assert _inside(m, plan, lo, hi)
        assert np.all(np.sign(m.jacobian_determinant(*plan.poses.T)) == plan.aspect)
        goal = plan.goal
        assert np.allclose(plan.poses[-1, 1:], goal[1:]) or np.allclose(plan.poses[-1, 1:], -goal[1:])
        # drawn: the legs over the band (right), the shadow of the box (middle)
        legs = np.sqrt(m.leg_lengths_squared(*plan.poses.T))
        for i in range(3):
            assert any(
                np.size(ln.get_ydata()) == len(plan) and np.allclose(ln.get_ydata(), legs[:, i])
                for ln in stroke.axes[2].lines
            )
        for y in (lo, hi):
            assert any(np.allclose(ln.get_ydata(), [y, y]) for ln in stroke.axes[2].lines)
        box = [p for p in stroke.axes[1].patches if p.get_gid() == "stroke box"]
        assert len(box) == 1
        d = (hi * hi - lo * lo) / 4
        assert np.max(np.abs(box[0].get_xy())) == pytest.approx(d)
        assert f"{lo:.2f} ≤ ρ ≤ {hi:.2f}" in stroke.status_text
        printed = numbers(stroke.status_lines[0].split("legs from")[1])
        assert printed[:2] == pytest.approx([legs.min(), legs.max()], rel=1e-3)
    stroke.set(rho_min=0.0, rho_max=2.5)


def test_the_stroke_frames_show_the_legs(stroke):
    m = paper_example()
    for k in drive(stroke, "frame"):
        i = stroke.frames[k]
        np.testing.assert_allclose(
            stroke.shown["legs"], np.sqrt(m.leg_lengths_squared(*stroke.plan.poses[i]))
        )
        assert numbers(stroke.status_lines[2].split("legs ρ =")[1]) == pytest.approx(
            stroke.shown["legs"], abs=1e-3
        )


def test_the_stroke_over_the_range_of_rho_max(stroke):
    m = paper_example()
    for hi in drive(stroke, "rho_max"):
        legs = np.sqrt(
            np.concatenate([m.leg_lengths_squared(*p) for p in (example_start(m), np.array(GOAL_POSE))])
        )
        if hi < legs.max():
            assert "does not hold the legs" in stroke.message and stroke.plan is None
        else:
            assert stroke.message is None and _inside(m, stroke.plan, 0.0, hi)


def test_the_stroke_without_a_path_says_so_with_the_stroke_needed(stroke):
    """Label 1 to the goal with legs in [1, 2.4]: no path; the message gives the least rho_max, which is
    checked independently: plan_path finds a verified plan inside [1, needed] and none just below it."""
    m = paper_example()
    stroke.set(start_label=1, rho_min=1.0, rho_max=2.4)
    assert stroke.plan is None and stroke.error is None
    assert "no singularity-free path" in stroke.message and "[1.00, 2.40]" in stroke.message
    needed = stroke.needed_rho_max
    assert 2.4 < needed < 2.6
    assert f"is {needed:.4g}" in stroke.message and "set ρ max to 2.50 or more" in stroke.message
    start = start_with_label(m, m.aspect(*GOAL_POSE), 1)
    plan = plan_path(m, start, GOAL_POSE, limits=(1.0, needed))
    assert _inside(m, plan, 1.0, needed)
    with pytest.raises(ValueError, match="limits"):
        plan_path(m, start, GOAL_POSE, limits=(1.0, needed * (1 - 1e-3)))
    # the lower limit matters here: without it the legs of start and goal suffice
    free_needed = float(
        np.sqrt(max(m.leg_lengths_squared(*start).max(), m.leg_lengths_squared(*GOAL_POSE).max()))
    )
    assert f"with ρ min = 0 it would be {free_needed:.4g}" in stroke.message
    # another rho_max below it: the same least stroke (kept: it does not depend on rho_max)
    stroke.set(rho_max=2.45)
    assert stroke.plan is None and stroke.needed_rho_max == needed and "[1.00, 2.45]" in stroke.message
    # the stroke the message asks for gives a plan
    stroke.set(rho_max=2.5)
    assert stroke.message is None and stroke.needed_rho_max is None and _inside(m, stroke.plan, 1.0, 2.5)
    stroke.set(start_label=3, rho_min=0.0, rho_max=2.5)


def test_the_stroke_refuses_bad_combinations_with_a_message(stroke):
    m = paper_example()
    stroke.set(rho_min=2.0, rho_max=1.5)
    assert stroke.plan is None and stroke.error is None and "the stroke is empty" in stroke.message
    legs = np.sqrt(np.stack([m.leg_lengths_squared(*p) for p in (example_start(m), np.array(GOAL_POSE))]))
    # rho_min above the start's shortest leg, rho_max below the goal's longest, both: named, with the stroke that holds both
    for lo, hi, who in [(1.05, 3.0, "start"), (0.0, 2.0, "goal"), (1.2, 3.0, "start and of the goal")]:
        stroke.set(rho_min=lo, rho_max=hi)
        assert stroke.plan is None and stroke.error is None
        assert f"does not hold the legs of the {who}" in stroke.message
        assert f"ρ min ≤ {legs.min():.4g} and ρ max ≥ {legs.max():.4g}" in stroke.message
    stroke.set(rho_min=0.0, rho_max=2.5)
    assert stroke.message is None


def test_the_stroke_controls_follow_the_mode(stroke):
    stroke.set(mode="loop around a cusp")
    assert stroke.message is None and stroke.plan.limits is None
    assert all(stroke.controls[n].disabled for n in ("limit_stroke", "rho_min", "rho_max"))
    stroke.set(mode="plan")
    assert not any(stroke.controls[n].disabled for n in ("limit_stroke", "rho_min", "rho_max"))
    stroke.set(limit_stroke=False)
    assert stroke.plan.limits is None and stroke.controls["rho_max"].disabled
    stroke.set(limit_stroke=True)
    assert stroke.plan.limits is not None


def test_the_stroke_keeps_its_plans_and_forgets_them():
    e = wp.PathExplorer(limits=(0.0, 2.5))
    first = e.plan
    e.set(rho_max=3.0)
    e.set(rho_max=2.5)
    assert e.plan is first  # kept
    e.forget_plans()
    e.set(rho_max=3.0)
    e.set(rho_max=2.5)
    assert e.plan is not first and np.array_equal(e.plan.rho_sq, first.rho_sq)  # recomputed, the same
    e.cached_plans = 1
    kept = e.plan
    e.set(rho_max=3.0)
    e.set(rho_max=2.5)
    assert e.plan is not kept


def test_the_stroke_limits_argument_is_checked():
    with pytest.raises(ValueError, match=r"limits must be a sequence of 2 numbers"):
        wp.path_explorer(limits=(2.5,))
    with pytest.raises(ValueError, match=r"limits\[1\] must be a number in"):
        wp.path_explorer(limits=(0.0, 100.0))
    with pytest.raises(ValueError, match=r"limits\[0\] must be a number in"):
        wp.path_explorer(limits=(-1.0, 2.0))
    with pytest.raises(TypeError, match="limits"):
        wp.path_explorer(limits=("0", 2.0))
    with pytest.raises(TypeError, match="limits"):
        wp.path_explorer(limits=2.5)
    e = wp.PathExplorer(limits=(3.0, 2.0))  # in range, but empty: a message
    assert e.plan is None and "the stroke is empty" in e.message
    refuses_what_no_control_holds("rho_max", lambda v: e.set(rho_max=v))
    with pytest.raises(TypeError, match="limit_stroke must be True or False"):
        e.set(limit_stroke=1)


def test_the_stroke_sliders_reach_every_leg_of_the_sliders_poses():
    """The top of the stroke sliders holds the longest leg of any pose of the start and goal sliders
    (brute force over the corners and a grid of psi), for the paper's example and a larger manipulator."""
    for m in (paper_example(), Manipulator(3.0, 1.0, 2.0)):
        e = wp.PathExplorer(m)
        psi = np.linspace(-np.pi / 2, np.pi / 2, 721)
        r, g = np.meshgrid([-2.0, 2.0], [-2.0, 2.0])
        legs = np.sqrt(m.leg_lengths_squared(psi[:, None], r.ravel()[None], g.ravel()[None]))
        assert legs.max() <= e.controls["rho_max"].max < legs.max() + 0.05 + 0.5


def test_the_stroke_player():
    html = wp.path_player(frames=2, limits=(0.0, 2.5)).data
    assert html.count("data:image/png;base64") == 2
    with pytest.raises(ValueError, match="no plan to play: no singularity-free path"):
        wp.path_player(frames=2, start_label=1, limits=(1.0, 2.4))


def test_the_loops_are_kept_and_forgotten():
    """A loop (and a refusal) is kept by slice, cusp and label: coming back to it is not recomputed;
    forget_plans drops it, and the loop recomputed is the same."""
    e = wp.PathExplorer(mode="loop around a cusp", start_label=1)
    first, solutions = e.plan, e.solutions
    e.set(start_label=2)  # label 2 does not go round cusp 1 (arcs 1 and 3 meet there): a refusal, kept too
    refusal = e.message
    assert e.plan is None and "has no loop" in refusal
    e.set(start_label=1)
    assert e.plan is first and e.solutions is solutions  # kept
    e.set(start_label=2)
    assert e.message == refusal
    e.set(start_label=1)
    e.set(mode="plan")
    e.set(mode="loop around a cusp", rho1_sq=4.0)
    assert e.plan is first
    e.forget_plans()
    e.set(rho1_sq=4.1)
    e.set(rho1_sq=4.0)
    assert e.plan is not first and np.array_equal(e.plan.rho_sq, first.rho_sq)  # recomputed, the same
    np.testing.assert_array_equal(e.solutions.count, solutions.count)
