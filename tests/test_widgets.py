"""The interactive explorers: every control driven over its range, what is shown checked.

Each explorer is driven programmatically (``explorer.set``), as a reader's
slider would; the checks compare what it shows (status text, drawn artists)
with independent computations of the package or numbers of the paper.
"""

import re

import numpy as np
import pytest

from symmetric3rpr import Manipulator, paper_example
from symmetric3rpr import widgets as w
from symmetric3rpr.assembly_modes import start_with_label
from symmetric3rpr.singularities import is_hypocycloid, singularity_distances
from symmetric3rpr.surfaces import lowest_nu

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def control_values(control, interior=3):
    """min, max and a few interior values of a slider (on its step grid)."""
    lo, hi, step = control.min, control.max, control.step
    inner = np.linspace(lo, hi, interior + 2)[1:-1]
    inner = lo + np.round((inner - lo) / step) * step
    cast = int if isinstance(control.value, int) else float
    return [cast(v) for v in (lo, hi, *inner)]


def numbers(text):
    return [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", text)]


def drive(explorer, name):
    """Set one control over its range; yield after each update."""
    start = explorer.controls[name].value
    for value in control_values(explorer.controls[name]):
        explorer.set(**{name: value})
        assert explorer.error is None, f"{name}={value}: {explorer.error!r}"
        assert bytes(explorer.image.value).startswith(PNG_MAGIC)
        yield value
    explorer.set(**{name: start})


# ----------------------------------------------------------------- helpers of the module
def test_running_under_test(monkeypatch):
    monkeypatch.delenv("SYMMETRIC3RPR_UNDER_TEST", raising=False)
    assert not w.running_under_test()
    monkeypatch.setenv("SYMMETRIC3RPR_UNDER_TEST", "1")
    assert w.running_under_test()
    monkeypatch.setenv("SYMMETRIC3RPR_UNDER_TEST", "0")
    assert not w.running_under_test()


def _harmonics(m, n=1201):
    """Fourier coefficients of delta2 + i delta3 along C, indexed by the power of exp(2 i psi)."""
    z = m.deltoid(n)[:-1] @ np.array([1.0, 1j])
    return np.fft.fft(z) / len(z)


@pytest.mark.parametrize(
    "bdh, expected",
    [((1, 0, 1), True), ((2, 0, 2), True), ((0.7, 0, -0.7), True), ((1, 0.05, 1), False),
     ((1, 0, 1.05), False), ((1, 1, 1), False), ((1, 0.5, np.sqrt(3) / 2), False), ((1, 0.3, 0.7), False)],
)
def test_is_hypocycloid_against_harmonics(bdh, expected):
    """A three-cusped hypocycloid has only two harmonics, e^{-i t} and e^{2i t} (or their mirror)."""
    m = Manipulator(*bdh)
    F = _harmonics(m)
    big = np.abs(F[-1]) + np.abs(F[1])
    pair_a = np.abs(F[1]) + np.abs(F[-2])  # the harmonics carrying b - h + i d
    pair_b = np.abs(F[-1]) + np.abs(F[2])  # those carrying b + h + i d
    only_two = min(pair_a, pair_b) < 1e-9 * big
    assert only_two == expected == is_hypocycloid(m)


@pytest.mark.parametrize("bdh", [(1, 0, 1), (1, 0.5, 0.3), (2, -1, 1.5), (0.5, 1.5, -0.4)])
def test_lowest_nu_is_the_minimum_of_nu(bdh):
    """Brute force over poses, and the section of S2 appears exactly at that level."""
    from symmetric3rpr.surfaces import nu_section

    m = Manipulator(*bdh)
    psi = np.linspace(-np.pi / 2, np.pi / 2, 721)
    scale = max(m.b, abs(m.d), abs(m.h))
    r = np.linspace(-2 * scale, 2 * scale, 801)
    nu = m.leg_lengths_squared(psi[:, None], r[None, :], 0.0).sum(axis=-1)  # g = 0 minimises
    low = lowest_nu(m)
    assert low <= nu.min() + 1e-12
    assert nu.min() - low < 1e-3 * scale**2
    assert np.isnan(nu_section(m, 0.999 * low).s2).all()
    assert np.isfinite(nu_section(m, 1.001 * low + 1e-9).s2).any()


def test_lowest_nu_of_the_example():
    # b = h = 1, d = 0: 8/3 times the least eigenvalue 1/2 of [[1, -1/2], [-1/2, 1]].
    assert lowest_nu(paper_example()) == pytest.approx(4.0 / 3.0)


def test_singularity_distances():
    m = paper_example()
    psi = 0.3
    d = singularity_distances(m, [[psi, m.critical_r(psi) + 0.2, -0.5]])
    np.testing.assert_allclose(d, [[0.5, 0.2]])
    assert m.jacobian_determinant(psi, m.critical_r(psi), 1.0) == pytest.approx(0.0, abs=1e-12)


# ----------------------------------------------------------------- the deltoid explorer
@pytest.fixture(scope="module")
def deltoid():
    return w.deltoid_explorer().explorer


def test_deltoid_explorer_is_a_widget(deltoid):
    import ipywidgets

    box = w.deltoid_explorer()
    assert isinstance(box, ipywidgets.VBox)
    assert box.explorer.image in box.children and box.explorer.status in box.children
    assert set(box.explorer.controls) == {"b", "d", "h"}


def test_deltoid_explorer_opens_on_the_paper_example(deltoid):
    deltoid.set(b=1.0, d=0.0, h=1.0)
    shown = deltoid.shown
    # Cusp angles -5 pi/12, -pi/12, pi/4 and bifurcation values (0.125, 0.125, 2): Section III-C.
    np.testing.assert_allclose(shown["cusp_angles"], [-5 * np.pi / 12, -np.pi / 12, np.pi / 4])
    np.testing.assert_allclose(shown["bifurcation_values"], [0.125, 0.125, 2.0], atol=1e-12)
    assert "-75.00°, -15.00°, 45.00°" in deltoid.status_text
    assert "0.125, 0.125, 2" in deltoid.status_text
    # The circle of the paper: centre (1/4, 1/4), radius sqrt(9/8).
    assert shown["hypocycloid"]
    centre, radius = shown["circle"]
    np.testing.assert_allclose(centre, [0.25, 0.25], atol=1e-12)
    assert radius == pytest.approx(np.sqrt(9 / 8), rel=1e-12)
    assert "radius 1.061" in deltoid.status_text


def test_deltoid_explorer_draws_C_and_its_cusps(deltoid):
    deltoid.set(b=1.3, d=0.4, h=0.7)
    m = Manipulator(1.3, 0.4, 0.7)
    ax = deltoid.axes[0]
    curve = next(line for line in ax.lines if line.get_gid() == "deltoid")
    pts = curve.get_xydata()
    # Every drawn point satisfies the rational parameterisation (12): t = tan psi from the curve.
    t = np.tan(m.cusp_angles()[0] + np.linspace(0, np.pi, len(pts)))
    ok = np.abs(t) < 1e6
    from symmetric3rpr.singularities import deltoid_rational

    np.testing.assert_allclose(pts[ok], deltoid_rational(m, t[ok]), atol=1e-9)
    # The cusps are stationary points of the curve: the speed vanishes there.
    cusps = deltoid.shown["cusps"]
    for c in cusps:
        i = np.argmin(np.hypot(*(pts - c).T))
        assert np.hypot(*(pts[i] - c)) < 1e-9
    assert not deltoid.shown["hypocycloid"] and "circle" not in deltoid.shown
    # The step plot of cusp counts jumps at the bifurcation values, by the number of equal betas.
    step = deltoid.axes[2].lines[0].get_xydata()
    jumps = step[1:, 0][np.diff(step[:, 1]) > 0]
    beta = m.bifurcation_values()
    spacing = step[1, 0] - step[0, 0]
    assert len(jumps) == len(np.unique(beta.round(9)))
    for j in jumps:
        assert np.min(np.abs(beta - j)) <= spacing


@pytest.mark.parametrize("name", ["b", "d", "h"])
def test_deltoid_explorer_controls_over_their_range(deltoid, name):
    for value in drive(deltoid, name):
        values = deltoid.values()
        if values["b"] <= 0 or values["h"] == 0:
            # Degenerate triangle: a message, nothing drawn, no traceback.
            assert deltoid.message
            assert ("b must be positive" in deltoid.message) or ("h must be nonzero" in deltoid.message)
            assert all(not ax.lines for ax in deltoid.axes)
            continue
        m = Manipulator(values["b"], values["d"], values["h"])
        assert deltoid.message is None
        np.testing.assert_allclose(deltoid.shown["bifurcation_values"], m.bifurcation_values())
        printed = numbers(deltoid.status_lines[1].split("=")[-1])
        np.testing.assert_allclose(printed, m.bifurcation_values(), rtol=1e-3, atol=1e-3)
        assert deltoid.shown["hypocycloid"] == (values["d"] == 0 and values["h"] == values["b"]), value


def test_deltoid_explorer_lower_bound_of_h_is_a_message(deltoid):
    deltoid.set(b=1.0, d=0.0, h=deltoid.controls["h"].min)
    assert "h must be nonzero" in deltoid.status_text
    assert "h must be nonzero" in deltoid.status.value
    assert "Traceback" not in deltoid.status.value
    deltoid.set(h=1.0)
    assert deltoid.message is None and deltoid.shown["hypocycloid"]


def test_png_changes_with_the_controls(deltoid):
    deltoid.set(b=1.0, d=0.0, h=1.0)
    first = deltoid.image.value
    deltoid.set(d=0.5)
    assert deltoid.image.value != first
    deltoid.set(d=0.0)


# ----------------------------------------------------------------- the slice explorer
@pytest.fixture(scope="module")
def slices():
    return w.slice_explorer().explorer


@pytest.mark.parametrize("c, cusps", [(1.0, 2), (4.0, 3), (0.05, 0)])
def test_slice_explorer_figures_5_and_6(slices, c, cusps):
    """beta = (1/8, 1/8, 2) for the example: c = 1 (Fig. 5) has 2 cusps, c = 4 (Fig. 6) has 3."""
    slices.set(rho1_sq=c)
    assert slices.shown["cusps_drawn"] == slices.shown["cusp_count"] == cusps
    assert f"{cusps} cusp(s) drawn; Section IV counts {cusps}" in slices.status_text


def test_slice_explorer_rho1_sq_over_its_range(slices):
    m = paper_example()
    beta = m.bifurcation_values()
    for c in drive(slices, "rho1_sq"):
        assert slices.shown["cusp_count"] == m.cusp_count(c)
        if np.min(np.abs(beta - c)) > 1e-6:
            assert slices.shown["cusps_drawn"] == m.cusp_count(c)
            assert "MISMATCH" not in slices.status_text
    # A bifurcation value on the slider's grid (beta_3 = 2): said so, and no mismatch reported.
    slices.set(rho1_sq=2.0)
    assert "bifurcation value" in slices.status_text


def _cusp_in_joint_space(m, nu):
    """Independent: the cusp's joint point at level nu has a real solution of the direct kinematics."""
    from symmetric3rpr.cusps import cusp_points

    out = 0
    for d2, d3 in cusp_points(m):
        rho1 = (nu - 4 * (d2 + d3)) / 3
        rho = np.array([rho1, rho1 + 4 * d2, rho1 + 4 * d3])
        if rho.min() < 0:
            continue
        out += bool(np.isfinite(m.direct_kinematics(rho)[:, 0]).any())
    return out


def test_slice_explorer_nu_over_its_range(slices):
    m = paper_example()
    low = lowest_nu(m)
    values = []
    for nu in drive(slices, "nu"):
        values.append(nu)
        if nu < low:
            assert slices.shown["section_empty"]
            assert "below the joint space" in slices.message
            assert not slices.axes[1].lines
        else:
            assert not slices.shown["section_empty"] and slices.message is None
            assert slices.axes[1].lines
            assert slices.shown["cusps_in_section"] == _cusp_in_joint_space(m, nu)
    assert min(values) < low < max(values)


def test_slice_explorer_section_of_figure_8(slices):
    slices.set(nu=8.0)
    # At nu = 8 the whole deltoid is inside the oval of S2 (Section V): three cusps.
    assert slices.shown["cusps_in_section"] == 3 == _cusp_in_joint_space(paper_example(), 8.0)
    texts = {t.get_text().strip("$ ") for t in slices.axes[1].texts}
    assert {"0", "1", "2", "3"} <= texts


# ----------------------------------------------------------------- the assembly-mode explorer
@pytest.fixture(scope="module")
def modes():
    return w.assembly_mode_explorer().explorer


def test_assembly_mode_explorer_opens_on_the_goal_pose(modes):
    """Section V, Fig. 10: rho ~ (2.34, 1.12, 1.12), nu ~ 7.99, delta ~ (-1.06, -1.06), label 0."""
    modes.set(psi=45.0, r=1.1, g=0.4)
    shown = modes.shown
    np.testing.assert_allclose(np.sqrt(shown["rho_sq"]), [2.34, 1.12, 1.12], atol=0.005)
    assert shown["nu"] == pytest.approx(7.9949, abs=1e-4)
    np.testing.assert_allclose(shown["delta"], [-1.06, -1.06], atol=0.005)
    assert shown["label"] == 0
    assert "ν = 7.995" in modes.status_text and "label 0" in modes.status_text
    assert sum(s["current"] for s in shown["solutions"]) == 1


def _check_solutions(m, shown):
    sols = shown["solutions"]
    for s in sols:
        np.testing.assert_allclose(m.leg_lengths_squared(*s["pose"]), shown["rho_sq"], atol=1e-8)
        if s["aspect"] is not None:
            assert s["aspect"] == np.sign(m.jacobian_determinant(*s["pose"]))
    if shown["joint_point_singular"] or shown["on_characteristic"]:
        return  # the joint point is on S1 or S2: labels are on their boundaries
    regular = [s for s in sols if s["aspect"] is not None]
    # g and -g: the regular solutions come in pairs of opposite aspects with the same label.
    assert sum(s["aspect"] > 0 for s in regular) == sum(s["aspect"] < 0 for s in regular)
    for aspect in (-1, 1):
        labels = [s["label"] for s in regular if s["aspect"] == aspect]
        assert len(labels) == len(set(labels)), labels  # one solution per label in an aspect
    from symmetric3rpr.assembly_modes import inside_deltoid

    if not inside_deltoid(m, shown["delta"]):
        assert all(s["label"] == 0 for s in regular)


@pytest.mark.parametrize("name", ["psi", "r", "g"])
def test_assembly_mode_explorer_controls_over_their_range(modes, name):
    m = paper_example()
    for _ in drive(modes, name):
        v = modes.values()
        psi, r, g = v["psi"] * np.pi / 180, v["r"], v["g"]
        shown = modes.shown
        np.testing.assert_allclose(shown["rho_sq"], m.leg_lengths_squared(psi, r, g))
        if g == 0:
            assert shown["label"] is None and shown["aspect"] is None
            assert "singular" in modes.message and "Σ2" in modes.message
        else:
            assert modes.message is None
            assert shown["aspect"] == np.sign(m.jacobian_determinant(psi, r, g))
            assert shown["label"] == m.assembly_mode_label(psi, r, g)
            assert f"aspect {shown['aspect']:+d}, label {shown['label']}" in modes.status_text
            current = [s for s in shown["solutions"] if s["current"]]
            assert len(current) == 1
            if not shown["on_characteristic"]:
                assert current[0]["label"] == shown["label"]
            else:
                assert "characteristic surface" in modes.status_text
        _check_solutions(m, shown)
        # The joint point is marked in the section through it.
        star = [ln for ln in modes.axes[1].lines if ln.get_marker() == "*"]
        np.testing.assert_allclose(star[0].get_xydata()[0], shown["delta"])


def test_assembly_mode_explorer_on_sigma1(modes):
    """A pose on the jacobian curve: a message, no label."""
    m = paper_example()
    psi = 30.0
    modes.set(psi=psi, r=float(m.critical_r(psi * np.pi / 180)), g=0.5)
    assert modes.shown["label"] is None and "Σ1" in modes.message
    assert modes.error is None


# ----------------------------------------------------------------- the path explorer
@pytest.fixture(scope="module")
def path():
    return w.path_explorer().explorer


def test_path_explorer_opens_on_the_paper_example(path):
    """Section V, Fig. 11: from a label-3 start to the goal (label 0), in one aspect."""
    from symmetric3rpr.planning import example_start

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


def _png_array(data):
    import io

    from PIL import Image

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


# ----------------------------------------------------------------- players
@pytest.mark.parametrize("player", ["deltoid_player", "slice_player", "assembly_mode_player", "path_player"])
def test_players_are_offline_and_scrub(player):
    from IPython.display import HTML

    out = getattr(w, player)(frames=3)
    assert isinstance(out, HTML)
    html = out.data
    assert "http://" not in html and "https://" not in html
    assert html.count("data:image/png;base64") == 3
    assert 'type="range"' in html  # the scrubbing slider


def test_players_keep_short_under_test(monkeypatch):
    monkeypatch.setenv("SYMMETRIC3RPR_UNDER_TEST", "1")
    assert w.deltoid_player().data.count("data:image/png;base64") == 6
    monkeypatch.setenv("SYMMETRIC3RPR_UNDER_TEST", "0")
    with pytest.raises(ValueError, match="frames"):
        w.slice_player(frames=1)


@pytest.mark.parametrize("aspect", [-1, 1])
@pytest.mark.parametrize("label", [0, 1, 2, 3])
def test_start_with_label(aspect, label):
    m = paper_example()
    pose = start_with_label(m, aspect, label)
    assert m.aspect(*pose) == aspect
    assert m.assembly_mode_label(*pose) == label


def test_start_with_label_is_the_papers_start():
    from symmetric3rpr.planning import example_goal, example_start

    m = paper_example()
    np.testing.assert_allclose(start_with_label(m, m.aspect(*example_goal()), 3), example_start(m))
    with pytest.raises(ValueError, match="label"):
        start_with_label(m, 1, 4)
    with pytest.raises(ValueError, match="aspect"):
        start_with_label(m, 0, 1)
