"""symmetric3rpr.widgets.deltoid: the deltoid explorer, driven over its controls, and its player.

The explorer is driven programmatically (``explorer.set``), as a reader's
slider would; what it shows (status text, drawn artists) is compared with the
mathematics functions it formats, or with numbers of the paper.
"""

import ipywidgets
import numpy as np
import pytest

from symmetric3rpr import Manipulator
from symmetric3rpr.singularities import deltoid_rational
from symmetric3rpr.widgets import deltoid as wd

from .widgets_support import drive, numbers, refuses_what_no_control_holds


@pytest.fixture(scope="module")
def deltoid():
    return wd.deltoid_explorer().explorer


def test_deltoid_explorer_is_a_widget(deltoid):

    box = wd.deltoid_explorer()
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


@pytest.mark.parametrize("name, lo, hi", [("b", 0.0, 2.0), ("d", -2.0, 2.0), ("h", 0.0, 2.0)])
def test_deltoid_explorer_refuses_values_outside_its_sliders(name, lo, hi):
    """Out of range: a ValueError naming the parameter and the range, never a clamp."""
    for value in (lo - 0.01, hi + 1e-9, 5.0, -5.0):
        with pytest.raises(ValueError, match=rf"{name} must be a number in \[{lo:g}, {hi:g}\]"):
            wd.deltoid_explorer(**{name: value})
    refuses_what_no_control_holds(
        name, lambda v: wd.DeltoidExplorer(**{name: v}), lambda v: wd.deltoid_explorer(**{name: v})
    )
    e = wd.DeltoidExplorer(**{name: hi})  # the ends of the range are accepted, as they are
    assert e.controls[name].value == hi


def test_deltoid_player_checks_its_arguments():
    with pytest.raises(ValueError, match=r"b must be a number in \[0, 2\]"):
        wd.deltoid_player(frames=2, b=3.0)
    with pytest.raises(ValueError, match=r"d_range\[1\] must be a number in \[-2, 2\]"):
        wd.deltoid_player(frames=2, d_range=(0.0, 2.5))
    with pytest.raises(ValueError, match="d_range must be a sequence of 2 numbers"):
        wd.deltoid_player(frames=2, d_range=(0.0, 1.0, 2.0))
    with pytest.raises(TypeError, match="d_range must be a sequence"):
        wd.deltoid_player(frames=2, d_range=1.0)
    with pytest.raises(TypeError, match="h must be a real number"):
        wd.deltoid_player(frames=2, h="1")
    with pytest.raises(ValueError, match="frames"):
        wd.deltoid_player(frames=1)


def test_deltoid_player_scrubs_d():
    html = wd.deltoid_player(frames=3, d_range=(0.0, 1.0)).data
    assert html.count("data:image/png;base64") == 3
