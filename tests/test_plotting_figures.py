"""Tests of symmetric3rpr.plotting.figures: every figure of the paper is drawn, from the package's numbers."""

import inspect

import matplotlib
import numpy as np
import pytest
from matplotlib.figure import Figure

import symmetric3rpr as s3
from symmetric3rpr import plotting
from symmetric3rpr.example_plan import paper_example_plan
from symmetric3rpr.plotting import figures

from ._plotting_helpers import axes3d, displayed_px_per_point, line_with_data, png_width, texts, visible_texts

M = s3.paper_example()


@pytest.fixture(scope="module")
def plan():
    return paper_example_plan()


def test_fig_manipulator_marks_b_d_h():
    fig = plotting.fig_manipulator()
    assert isinstance(fig, Figure) and len(fig.axes) == 1
    shown = texts(fig)
    assert shown.count("$b$") == 2 and shown.count("$h$") == 2  # on the base and on the platform
    assert "$d = 0$" in shown  # the paper's example has d = 0
    fig = plotting.fig_manipulator(s3.Manipulator(1.0, 0.3, 0.8))
    assert texts(fig).count("$d$") == 2


def test_fig_glide_reflection_shows_delta_mirror_and_2g():
    pose = (0.8, 1.2, 0.3)
    fig = plotting.fig_glide_reflection(pose=pose)
    ax = fig.axes[0]
    shown = texts(fig)
    for label in (r"$\Delta$", "$2g$", "$r$", "$A'_1$", "$A'_2$", "$A'_3$"):
        assert label in shown
    # The dashed triangle is the reflection of the base in Delta (g = 0), and Delta is
    # the line x cos psi + y sin psi = r.
    mirror = [p for p in ax.patches if p.get_linestyle() != "solid"]
    assert len(mirror) == 1
    A_prime = mirror[0].get_xy()[:3]
    np.testing.assert_allclose(A_prime, M.platform(pose[0], pose[1], 0.0))
    mid = 0.5 * (A_prime + M.base)  # midpoints of A_i A'_i lie on Delta
    np.testing.assert_allclose(mid @ [np.cos(pose[0]), np.sin(pose[0])], pose[1])
    delta = next(ln for ln in ax.lines if ln.get_linestyle() == "--")
    xy = np.column_stack(delta.get_data())
    np.testing.assert_allclose(xy @ [np.cos(pose[0]), np.sin(pose[0])], pose[1])


def test_fig_deltoid():
    fig = plotting.fig_deltoid()
    assert len(fig.axes) == 1
    assert line_with_data(fig.axes[0], M.deltoid(301)) is not None
    assert fig.axes[0].get_xlabel() == r"$\delta_2$" and fig.axes[0].get_ylabel() == r"$\delta_3$"


def test_fig_critical_surfaces_has_sigma1_sigma2_and_three_cusp_lines():
    fig = plotting.fig_critical_surfaces()
    (ax,) = axes3d(fig)
    assert len(ax.collections) == 2  # Sigma_1 and Sigma_2
    black = [ln for ln in ax.lines if ln.get_color() == "black"]
    assert len(black) == 3
    for ln, psi in zip(black, np.array([-5, -1, 3]) * np.pi / 12, strict=True):
        x, y, z = ln.get_data_3d()
        np.testing.assert_allclose(x, psi)  # equation (14)
        np.testing.assert_allclose(y, M.critical_r(psi))  # equation (11)


@pytest.mark.parametrize(("c", "cusps"), [(1.0, 2), (4.0, 3)])
def test_fig_slices_two_panels(c, cusps):
    fig = plotting.fig_slices(rho1_sq=c)
    assert len(fig.axes) == 2 and len(axes3d(fig)) == 1
    assert f"{cusps} cusps" in fig.axes[1].get_title()
    # Every point drawn in 3D is at or below the cut.
    ax3 = axes3d(fig)[0]
    for ln in ax3.lines:
        assert np.all(ln.get_data_3d()[2] <= c + 1e-9)


def test_fig_slices_rejects_bad_level():
    with pytest.raises(ValueError, match="rho1_sq"):
        plotting.fig_slices(rho1_sq=0.0)


def test_fig_bifurcation_values_colours_and_panels():
    fig = plotting.fig_bifurcation_values()
    a, b = axes3d(fig)
    assert len(a.collections) == 3 and len(b.collections) == 2
    green, yellow, red = (matplotlib.colors.to_rgb(c) for c in plotting.BIFURCATION_COLORS)
    assert np.allclose(a.collections[0].get_facecolor()[0][:3], green, atol=0.35)
    with pytest.raises(ValueError, match="h_range"):
        plotting.fig_bifurcation_values(h_range=(-1.0, 1.0))
    with pytest.raises(ValueError, match="b"):
        plotting.fig_bifurcation_values(b=0.0)


def test_fig_nu_section():
    fig = plotting.fig_nu_section()
    assert len(fig.axes) == 1
    assert "nu = 8" in fig.axes[0].get_title()


def test_bad_manipulator_is_rejected_by_figures():
    for fn in (
        plotting.fig_manipulator,
        plotting.fig_deltoid,
        plotting.fig_critical_surfaces,
        plotting.fig_nu_section,
        plotting.fig_assembly_modes,
        plotting.fig_goal_pose,
    ):
        with pytest.raises(TypeError, match="^m must be a Manipulator"):
            fn("paper")


def test_fig_assembly_modes():
    fig = plotting.fig_assembly_modes()
    assert len(fig.axes) == 1
    assert fig.axes[0].get_xlabel() == r"$\psi$" and fig.axes[0].get_ylabel() == "$r$"


def test_goal_pose_values_are_the_papers():
    v = plotting.goal_pose_values(M, (np.pi / 4, 1.1, 0.4))
    # Section V: rho_1 ~ 2.34, rho_2 = rho_3 ~ 1.12, nu ~ 7.99, delta ~ (-1.06, -1.06), label 0.
    np.testing.assert_allclose(v["rho"], [2.34, 1.12, 1.12], atol=0.005)
    assert v["nu"] == pytest.approx(7.99, abs=0.005)
    np.testing.assert_allclose(v["delta"], [-1.06, -1.06], atol=0.005)
    assert v["label"] == 0


def test_fig_goal_pose_prints_the_computed_values():
    fig = plotting.fig_goal_pose()
    ax, ax_text = fig.axes
    box = next(t for t in ax_text.texts if t.get_gid() == "values").get_text()
    for number in ("2.34", "1.12", "7.99", "-1.06", "label 0"):
        assert number in box
    legs = sorted(t.get_text() for t in ax.texts if (t.get_gid() or "").startswith("rho"))
    assert legs == ["1.12", "1.12", "2.34"]
    shown = texts(fig) + [fig.get_suptitle()]
    assert any("45" in t for t in shown) and any("r = 1.1" in t for t in shown)
    assert any("g = 0.4" in t for t in shown)
    # A different pose gives different numbers: nothing is typed in.
    fig2 = plotting.fig_goal_pose(pose=(0.2, 0.9, 0.7))
    box2 = next(t for t in fig2.axes[1].texts if t.get_gid() == "values").get_text()
    rho = np.sqrt(M.leg_lengths_squared(0.2, 0.9, 0.7))
    assert f"{rho[0]:.2f}" in box2 and "2.34" not in box2


def test_fig_path_labels_stay_clear_of_the_path(plan):
    fig = plotting.fig_path(plan)
    assert len(fig.axes) == 1
    ax = fig.axes[0]
    assert "label 3" in ax.get_title() and "nu = 8" in ax.get_title()
    path = plan.delta[plan.travel]
    for t in ax.texts:
        if (t.get_gid() or "").startswith(("arc", "region")):
            gap = np.hypot(*(path - np.array(t.get_position())).T).min()
            assert gap > 0.1, t.get_gid()
    with pytest.raises(TypeError, match="^plan must be a PathPlan"):
        plotting.fig_path("plan")


def test_figures_are_about_6_to_7_inches_wide():
    for name in FIGURES:
        assert 6.0 <= getattr(plotting, name)().get_figwidth() <= 7.0, name


# ------------------------------------------------------------- legibility
# The paper's figures: every fig_ function of plotting.figures (each draws with no argument).
FIGURES = [
    name
    for name, f in vars(figures).items()
    if name.startswith("fig_") and inspect.isfunction(f) and f.__module__ == figures.__name__
]


def test_the_paper_figures_are_all_listed_and_exported():
    assert len(FIGURES) == 10 and set(FIGURES) <= set(plotting.__all__)


@pytest.mark.parametrize("name", FIGURES)
def test_no_text_smaller_than_9_css_px_in_the_book(name):
    # The book shows the PNG of PaperFigure._repr_png_ at its own width, shrunk to the content
    # column (style.CONTENT_WIDTH_PX, measured in the built theme) when wider: a point of text
    # is then shown / (figure width in inches * 72) CSS px.
    fig = getattr(plotting, name)()
    scale = displayed_px_per_point(png_width(fig._repr_png_()), fig.get_figwidth())
    sizes = {t.get_text(): t.get_fontsize() * scale for t in visible_texts(fig)}
    smallest = min(sizes, key=sizes.get)
    assert sizes[smallest] >= plotting.style.MIN_TEXT_PX, (name, smallest, sizes[smallest])


def test_legibility_check_sees_small_text():
    # The check above can fail: a 6 pt text in a 7 inch figure is 8.2 CSS px at 688 px.
    fig = plotting.fig_deltoid()
    fig.axes[0].text(0, 0, "tiny", fontsize=6)
    scale = displayed_px_per_point(png_width(fig._repr_png_()), fig.get_figwidth())
    assert min(t.get_fontsize() * scale for t in visible_texts(fig)) < plotting.style.MIN_TEXT_PX


# ------------------------------------------------------- Figs. 5 and 7 details
def test_fig_5_inset_magnifies_where_s1_ends_on_s2():
    fig = plotting.fig_slices(rho1_sq=1.0)
    ax2 = fig.axes[1]
    (inset,) = ax2.child_axes
    s1 = s3.surfaces.s1_slice(M, 1.0, 4001)
    # Independently: the ends of the S1 slice are where g = 0, i.e. 4 r_Gamma(psi)^2 = c (equation (4));
    # there the point is also on S2 (rho_1^2 = 4 r^2, g = 0: equations (15)-(17)).
    psi = np.linspace(-np.pi / 2, np.pi / 2, 200001)
    gap = 4 * s3.singularities.critical_r(M, psi) ** 2 - 1.0
    roots = psi[np.flatnonzero(np.sign(gap[1:]) != np.sign(gap[:-1]))]
    ends = M.leg_lengths_squared(roots, s3.singularities.critical_r(M, roots), 0.0)[:, 1:]
    assert len(ends) == 2
    (x0, x1), (y0, y1) = inset.get_xlim(), inset.get_ylim()
    for x, y in ends:
        assert x0 < x < x1 and y0 < y < y1
    # The window is a magnification: much smaller than the S1 curve.
    assert (x1 - x0) < 0.5 * np.nanmax(np.ptp(s1[np.isfinite(s1).all(axis=1)], axis=0))
    assert plotting.fig_slices(rho1_sq=4.0).axes[1].child_axes == []  # the whole deltoid: no end


def test_fig_7a_shows_beta1_and_beta2_and_labels_are_upright():
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig = plotting.fig_bifurcation_values()
    FigureCanvasAgg(fig).draw()
    img = np.asarray(fig.canvas.buffer_rgba())[..., :3] / 255.0
    a = fig.axes[0]
    box = a.get_window_extent()
    panel = img[int(img.shape[0] - box.y1) : int(img.shape[0] - box.y0), int(box.x0) : int(box.x1)]
    hsv = matplotlib.colors.rgb_to_hsv(panel)
    for k, colour in enumerate(plotting.BIFURCATION_COLORS[:2]):
        hue = matplotlib.colors.rgb_to_hsv(np.array(matplotlib.colors.to_rgb(colour)))[0]
        seen = (np.abs(hsv[..., 0] - hue) < 0.04) & (hsv[..., 1] > 0.15) & (hsv[..., 2] > 0.25)
        assert seen.mean() > 0.01, f"beta_{k + 1} hardly visible in panel (a): {seen.mean():.4f}"
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            assert axis.label.get_rotation() == 0.0
