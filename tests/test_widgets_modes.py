"""symmetric3rpr.widgets.modes: the assembly-mode explorer, driven over its controls, and its player.

What the explorer shows is compared with the mathematics it formats (leg
lengths, aspects, labels) and with properties of the solutions of the direct
kinematics (each at the same leg lengths; in an aspect, one solution per label).
"""

import numpy as np
import pytest

from symmetric3rpr import paper_example
from symmetric3rpr.assembly_modes import inside_deltoid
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
