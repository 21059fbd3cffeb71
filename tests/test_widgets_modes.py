"""symmetric3rpr.widgets.modes: the assembly-mode explorer, driven over its controls, and its player.

What the explorer shows is compared with the mathematics it formats (leg
lengths, aspects, labels) and with properties of the solutions of the direct
kinematics (each at the same leg lengths; in an aspect, one solution per label).
"""

import numpy as np
import pytest

from symmetric3rpr import Manipulator, paper_example
from symmetric3rpr.assembly_modes import characteristic_r, inside_deltoid
from symmetric3rpr.singularities import singular_tolerance
from symmetric3rpr.widgets import modes as wm

from .widgets_support import drive, refuses_what_no_control_holds


@pytest.fixture(scope="module")
def modes():
    return wm.assembly_mode_explorer().explorer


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


@pytest.mark.parametrize("name, lo, hi", [("psi", -90.0, 89.0), ("r", -2.0, 2.0), ("g", -2.0, 2.0)])
def test_assembly_mode_explorer_refuses_values_outside_its_sliders(name, lo, hi):
    for value in (lo - 1.0, hi + 0.001, 1e300):
        with pytest.raises(ValueError, match=rf"{name} must be a number in \[{lo:g}, {hi:g}\]"):
            wm.assembly_mode_explorer(**{name: value})
    refuses_what_no_control_holds(
        name, lambda v: wm.AssemblyModeExplorer(**{name: v}), lambda v: wm.assembly_mode_explorer(**{name: v})
    )
    with pytest.raises(TypeError, match="^m must be a Manipulator"):
        wm.assembly_mode_explorer(m=1.0)


def test_assembly_mode_player_checks_its_arguments():
    with pytest.raises(ValueError, match=r"g must be a number in \[-2, 2\]"):
        wm.assembly_mode_player(frames=2, g=2.5)
    with pytest.raises(TypeError, match="r must be a real number"):
        wm.assembly_mode_player(frames=2, r=1j)
    assert wm.assembly_mode_player(frames=2).data.count("data:image/png;base64") == 2


def _verdicts(explorer):
    """What the explorer tells of its pose: label, aspect, the characteristic surface, the solutions'
    labels, aspects and which is the pose shown (its markers), and the status line's counts."""
    shown = explorer.shown
    solutions = [(s["label"], s["aspect"], s["singular"], s["current"]) for s in shown["solutions"]]
    text = explorer.status_text
    return {
        "pose": (shown["label"], shown["aspect"], shown["on_characteristic"], shown["joint_point_singular"]),
        "solutions": solutions,
        "message": explorer.message is None,
        "this pose": text.count("(this pose)"),
        "characteristic": "characteristic surface" in text,
    }


def _lower_characteristic_zero(m):
    r"""An angle where the lower characteristic curve c_-(psi) is 0 (d > 0: it crosses r = 0)."""
    b, d, h = m.b, m.d, m.h
    a_cos, a_sin = (2 * d + b) * h, h * h + b * d - d * d
    half = np.sqrt((h * h + d * d) * (h * h + d * d + b * b - 2 * b * d))  # 4 |h| times the half-chord
    return float(np.arctan2(a_sin, a_cos) - np.arccos(half / np.hypot(a_cos, a_sin)))


@pytest.mark.parametrize("k", [1e-4, 1e4])
def test_assembly_mode_explorer_verdicts_scale_with_the_manipulator(k):
    """(kb, kd, kh) at (psi, kr, kg) is shown as (b, d, h) at (psi, r, g): the same label, aspect, the
    same solutions (to the widget's 1e-6 of the size) marked the pose shown, the characteristic
    surface said or not. The poses are within a factor 2 of the tolerances (the characteristic
    surfaces within 0.5 and 2 singular tolerances, g of 2 singular tolerances where both copies
    +-g are the pose shown, g = 1e-4 where one is), r and g within 2e-4 where k = 1e4 (the sliders
    reach 2). With the absolute tolerances of before (1e-7, 1e-6), k = 1e-4 and 1e4 differ."""
    base = Manipulator(1.0, 0.5, 1.0)
    scaled = Manipulator(k * base.b, k * base.d, k * base.h)
    psi0 = _lower_characteristic_zero(base)
    c0 = float(characteristic_r(base, psi0)[0])
    assert abs(c0) < 1e-12
    tol = singular_tolerance(base)
    poses = [
        (psi0, c0 + 0.5 * tol, 1e-4),  # on the characteristic surface, one copy of g the pose
        (psi0, c0 + 2.0 * tol, 1e-4),  # off it
        (psi0, c0 - 2.0 * tol, -1e-4),
        (np.pi / 6, 1e-4, 2.0 * tol),  # near Sigma2: both copies +-g are the pose shown
        (np.pi / 4, 1.1, 0.4),  # the goal pose (only where the sliders reach k times it)
        (-np.pi / 3, -0.3, 0.9),
    ]
    poses = [p for p in poses if k * max(abs(p[1]), abs(p[2])) <= 2.0]
    assert len(poses) >= 4
    unit, big = wm.AssemblyModeExplorer(base), wm.AssemblyModeExplorer(scaled)
    seen = set()
    for psi, r, g in poses:
        unit.set(psi=np.degrees(psi), r=r, g=g)
        big.set(psi=np.degrees(psi), r=k * r, g=k * g)
        assert unit.shown["aspect"] is not None and unit.error is None and big.error is None
        expected = _verdicts(unit)
        assert _verdicts(big) == expected, (psi, r, g)
        seen.add((expected["pose"][2], expected["this pose"]))
        got = np.array([s["pose"] for s in big.shown["solutions"]]) / [1.0, k, k]
        want = np.array([s["pose"] for s in unit.shown["solutions"]])
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-6)
    # every case the tolerances decide: on the surface or not, one or two copies the pose shown
    assert {(True, 1), (False, 1), (False, 2)} <= seen
