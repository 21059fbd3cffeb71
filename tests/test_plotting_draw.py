"""Tests of symmetric3rpr.plotting.draw: each drawing function draws what the mathematics returns."""

import matplotlib
import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.path import Path

import symmetric3rpr as s3
from symmetric3rpr import plotting
from symmetric3rpr.example_plan import paper_example_plan
from symmetric3rpr.plotting import draw
from symmetric3rpr.surfaces import nu_section, s1_slice, s2_slice

from ._plotting_helpers import line_with_data, new_axes, reused_and_fresh_pixels

M = s3.paper_example()


@pytest.fixture(scope="module")
def plan():
    return paper_example_plan()


def test_draw_manipulator_draws_base_platform_and_legs():
    ax = new_axes()
    pose = (0.3, 1.2, 0.5)
    out = plotting.draw_manipulator(ax, M, pose)
    # The platform polygon is m.platform(pose); the legs join A_i to B_i.
    np.testing.assert_allclose(out["platform"].get_xy()[:3], M.platform(*pose))
    np.testing.assert_allclose(out["base"].get_xy()[:3], M.base)
    legs = np.column_stack(out["legs"].get_data())
    for i in range(3):
        np.testing.assert_allclose(legs[3 * i], M.base[i])
        np.testing.assert_allclose(legs[3 * i + 1], M.platform(*pose)[i])
        # each leg's length is rho_i (equations (4)-(6))
        assert np.hypot(*(legs[3 * i + 1] - legs[3 * i])) == pytest.approx(
            np.sqrt(M.leg_lengths_squared(*pose)[i])
        )
    assert sorted(t.get_text() for t in out["labels"]) == [
        "$A_1$",
        "$A_2$",
        "$A_3$",
        "$B_1$",
        "$B_2$",
        "$B_3$",
    ]
    assert len(ax.figure.axes) == 1  # no new figure or axes


@pytest.mark.parametrize("goal_psi", [-0.7, 0.9])
def test_draw_nu_section_and_draw_path_reused_are_drawn_anew(goal_psi, plan):
    """A section (its curves and labels) and a path given the artists of an earlier drawing (reuse=True):
    the pixels of drawing them on a new axes, and as many artists; the picture did change."""
    other = s3.plan_path(M, plan.start, (goal_psi, *plan.goal[1:]))

    def draw(ax, p, reuse):
        plotting.draw_nu_section(ax, M, p.nu, legend=False, avoid=p.delta[p.travel], reuse=reuse)
        plotting.draw_path(ax, p, annotate=False, reuse=reuse)
        ax.relim()  # the equal aspect (adjustable datalim) reads the data limits: as the docstring says

    limits = ((-8.0, 8.0), (-8.0, 8.0))
    for first, second in ((plan, other), (other, plan)):
        (reused, n_reused), (fresh, n_fresh) = reused_and_fresh_pixels(draw, first, second, limits)
        np.testing.assert_array_equal(reused, fresh)
        assert n_reused == n_fresh
        (before, _), _ = reused_and_fresh_pixels(draw, first, first, limits)
        assert not np.array_equal(before, fresh)


@pytest.mark.parametrize("label_points", [False, True])
def test_move_manipulator_is_drawing_it_anew(label_points):
    """Drawn at one pose and moved to another: the pixels of drawing it at the second pose (base,
    platform, legs, joints and vertex names), on a figure of fixed limits."""

    def pixels(poses):
        fig = Figure(figsize=(3.0, 3.0), dpi=60)
        FigureCanvasAgg(fig)
        ax = fig.add_subplot()
        ax.set_xlim(-3.0, 3.0)
        ax.set_ylim(-3.0, 3.0)
        out = plotting.draw_manipulator(ax, M, poses[0], label_points=label_points, mathtext=False)
        for pose in poses[1:]:
            plotting.move_manipulator(out, M, pose)
        fig.canvas.draw()
        return np.asarray(fig.canvas.buffer_rgba()).copy()

    first, second = (0.3, 1.2, 0.5), (-0.7, -0.4, 0.9)
    moved = pixels([first, second])
    np.testing.assert_array_equal(moved, pixels([second]))
    assert not np.array_equal(moved, pixels([first]))


def test_move_manipulator_rejects_bad_arguments():
    out = plotting.draw_manipulator(new_axes(), M, (0, 1, 1))
    with pytest.raises(TypeError, match="artists"):
        plotting.move_manipulator({"legs": None}, M, (0, 1, 1))
    with pytest.raises(TypeError, match="^m must be a Manipulator"):
        plotting.move_manipulator(out, "not a manipulator", (0, 1, 1))
    with pytest.raises(ValueError, match="pose"):
        plotting.move_manipulator(out, M, (0.1, np.inf, 0.3))


@pytest.mark.parametrize("pose", [(0.1, 0.2), (0.1, np.nan, 0.3), [[0.1, 0.2, 0.3]] * 2])
def test_draw_manipulator_rejects_bad_pose(pose):
    with pytest.raises(ValueError, match="pose"):
        plotting.draw_manipulator(new_axes(), M, pose)


def test_draw_manipulator_rejects_bad_arguments():
    with pytest.raises(ValueError, match="alpha"):
        plotting.draw_manipulator(new_axes(), M, (0, 1, 1), alpha=2.0)
    with pytest.raises(TypeError, match="^m must be a Manipulator, got str$"):
        plotting.draw_manipulator(new_axes(), "not a manipulator", (0, 1, 1))
    with pytest.raises(TypeError, match="^ax must be a matplotlib Axes"):
        plotting.draw_manipulator(None, M, (0, 1, 1))


def test_draw_deltoid_line_is_the_deltoid_and_cusps_are_marked():
    ax = new_axes()
    out = plotting.draw_deltoid(ax, M, show_circle=True, arc_labels=True)
    np.testing.assert_allclose(np.column_stack(out["curve"].get_data()), M.deltoid(301))
    cusps = np.column_stack(out["cusps"].get_data())
    np.testing.assert_allclose(cusps, s3.cusps.cusp_points(M))
    # Section III-C: a hypocycloid inscribed in the circle of centre (1/4, 1/4), radius sqrt(9/8).
    circle = np.column_stack(out["circle"].get_data())
    np.testing.assert_allclose(np.hypot(circle[:, 0] - 0.25, circle[:, 1] - 0.25), np.sqrt(9 / 8))
    assert [t.get_text() for t in out["arc_labels"]] == ["1", "2", "3"]


def test_arc_label_points_lie_on_the_arcs_between_consecutive_cusps():
    # The midpoint of arc k is the image of Gamma at the mean of cusp angles k and k + 1.
    mids = s3.assembly_modes.arc_midpoints(M)[1]
    psi = np.array([-5, -1, 3]) * np.pi / 12  # the paper's cusp angles
    mid_psi = 0.5 * (psi + np.append(psi[1:], psi[0] + np.pi))
    np.testing.assert_allclose(mids, M.deltas(mid_psi, M.critical_r(mid_psi)))


@pytest.mark.parametrize("c", [0.05, 1.0, 4.0])
def test_draw_slice_counts_the_cusps_of_section_iv(c):
    ax = new_axes()
    count = plotting.draw_slice(ax, M, c)
    assert count == M.cusp_count(c)  # 0, 2, 3 for beta = (1/8, 1/8, 2)
    assert line_with_data(ax, s1_slice(M, c)).get_color() == plotting.S1_COLOR
    assert line_with_data(ax, s2_slice(M, c)).get_color() == plotting.S2_COLOR


def test_draw_slice_cusps_are_cusps_of_the_cut_s1_curve():
    # Each cusp drawn lies on the S1 slice curve and at rho_1^2 = c on a half-line of cusps.
    ax = new_axes()
    plotting.draw_slice(ax, M, 4.0)
    cusp_line = next(ln for ln in ax.lines if ln.get_label() == "cusps")
    pts = np.column_stack(cusp_line.get_data())
    curve = s1_slice(M, 4.0, 3001)
    for p in pts:
        assert np.nanmin(np.hypot(*(curve - p).T)) < 1e-2
    # and they are 4 delta_cusp + c (rho_i^2 = rho_1^2 + 4 delta_i)
    np.testing.assert_allclose(np.sort(pts, axis=0), np.sort(4.0 + 4.0 * s3.cusps.cusp_points(M), axis=0))


def test_draw_slice_rejects_negative_level():
    with pytest.raises(ValueError, match="rho1_sq"):
        plotting.draw_slice(new_axes(), M, -1.0)


def test_draw_nu_section_draws_s1_s2_and_labels():
    ax = new_axes()
    sec = plotting.draw_nu_section(ax, M, 8.0)
    ref = nu_section(M, 8.0)
    s1 = next(ln for ln in ax.lines if ln.get_gid() == "s1")
    s2 = next(ln for ln in ax.lines if ln.get_gid() == "s2")
    np.testing.assert_allclose(np.column_stack(s1.get_data()), ref.s1, equal_nan=True)
    np.testing.assert_allclose(np.column_stack(s2.get_data()), ref.s2, equal_nan=True)
    assert s1.get_color() == plotting.S1_COLOR and s2.get_color() == plotting.S2_COLOR
    assert sec.nu == 8.0
    labels = {t.get_gid(): t for t in ax.texts}
    assert {labels[f"arc{k}"].get_text() for k in (1, 2, 3)} == {"1", "2", "3"}
    # The label 0 is inside the S2 oval and outside the deltoid.

    zero = labels["region0"].get_position()
    assert Path(ref.s2[np.isfinite(ref.s2).all(axis=1)]).contains_point(zero)
    assert not Path(ref.deltoid).contains_point(zero)


def test_draw_nu_section_rejects_negative_level():
    with pytest.raises(ValueError, match="nu"):
        plotting.draw_nu_section(new_axes(), M, -2.0)


def test_draw_assembly_modes_curves_and_labels():
    ax = new_axes()
    written = plotting.draw_assembly_modes(ax, M, g=0.4)
    psi = np.linspace(0.0, 2 * np.pi, 721)
    gamma = next(ln for ln in ax.lines if ln.get_gid() == "gamma")
    np.testing.assert_allclose(gamma.get_ydata(), M.critical_r(psi))
    assert gamma.get_color() == plotting.S1_COLOR
    for j in range(2):
        ln = next(ln for ln in ax.lines if ln.get_gid() == f"characteristic{j}")
        np.testing.assert_allclose(ln.get_ydata(), M.characteristic_r(psi)[:, j])
        assert ln.get_color() == plotting.CHARACTERISTIC_COLOR
    # All four labels in both aspects (Section V), each the label of the pose it is written at.
    for aspect in (1, -1):
        assert {lab for _, _, lab, a in written if a == aspect} == {0, 1, 2, 3}
    for (p, r, lab, a), text in zip(written, ax.texts, strict=True):
        assert text.get_text() == str(lab) == str(M.assembly_mode_label(p, r, 0.4))
        assert M.aspect(p, r, 0.4) == a
        assert matplotlib.colors.same_color(text.get_color(), plotting.ASPECT_LABEL_COLORS[a])
    assert ax.get_xlim() == (0.0, 2 * np.pi)


def test_draw_assembly_modes_negative_g_and_singular_section():
    written = plotting.draw_assembly_modes(new_axes(), M, g=-0.4)
    for p, r, lab, a in written:
        assert M.assembly_mode_label(p, r, -0.4) == lab and M.aspect(p, r, -0.4) == a
        assert 0.0 <= p <= 2 * np.pi
    with pytest.raises(ValueError, match="g must be nonzero"):
        plotting.draw_assembly_modes(new_axes(), M, g=0.0)


def test_draw_path_draws_the_plans_path(plan):
    ax = new_axes()
    line = plotting.draw_path(ax, plan)
    np.testing.assert_allclose(np.column_stack(line.get_data()), plan.delta)
    # delta is (rho_i^2 - rho_1^2) / 4 along the joint-space path (equations (7)-(8)).
    np.testing.assert_allclose(plan.delta, (plan.rho_sq[:, 1:] - plan.rho_sq[:, :1]) / 4.0, atol=1e-9)
    start = next(ln for ln in ax.lines if ln.get_gid() == "start")
    goal = next(ln for ln in ax.lines if ln.get_gid() == "goal")
    np.testing.assert_allclose(np.ravel(start.get_data()), plan.delta[0])
    np.testing.assert_allclose(np.ravel(goal.get_data()), M.deltas(np.pi / 4, 1.1))  # (-1.06, -1.06)
    texts = {t.get_gid(): t.get_text() for t in ax.texts}
    assert texts["start_text"] == "Start (label 3)" and texts["goal_text"] == "Goal (label 0)"
    with pytest.raises(TypeError, match="^plan must be a PathPlan"):
        plotting.draw_path(ax, plan.delta)


def test_draw_arrows_point_along_the_polyline():
    ax = new_axes()
    t = np.linspace(0.0, np.pi, 20)
    points = np.column_stack([np.cos(t), np.sin(t)])
    draw.draw_arrows(ax, points, [1, 10, 19], "r")
    arrows = [c for c in ax.texts if getattr(c, "arrow_patch", None) is not None]
    assert len(arrows) == 3
    for a, i in zip(arrows, [1, 10, 19], strict=True):
        assert np.allclose(a.xy, points[i]) and np.allclose(a.xyann, points[i - 1])


def test_draw_surface_keeps_the_figures_settings():
    fig = matplotlib.figure.Figure()
    ax = fig.add_subplot(projection="3d")
    X, Y = np.meshgrid(np.linspace(0, 1, 5), np.linspace(0, 1, 4))
    plain = draw.draw_surface(ax, X, Y, X * Y, "b", alpha=0.3)
    meshed = draw.draw_surface(ax, X, Y, -X, "r", alpha=0.6, lw=0.5, edgecolor="navy", strides=(2, 2))
    assert plain.get_alpha() == 0.3 and meshed.get_alpha() == 0.6
    assert np.allclose(meshed.get_edgecolor()[0][:3], matplotlib.colors.to_rgb("navy"))
    assert np.allclose(meshed.get_linewidth(), 0.5) and np.allclose(plain.get_linewidth(), 0.0)
