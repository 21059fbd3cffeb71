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

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def control_values(control, interior=3):
    """min, max and a few interior values of a slider (on its step grid)."""
    lo, hi, step = control.min, control.max, control.step
    inner = np.linspace(lo, hi, interior + 2)[1:-1]
    inner = lo + np.round((inner - lo) / step) * step
    return [lo, hi, *(float(v) for v in inner)]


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
    assert only_two == expected == w.is_hypocycloid(m)


@pytest.mark.parametrize("bdh", [(1, 0, 1), (1, 0.5, 0.3), (2, -1, 1.5), (0.5, 1.5, -0.4)])
def test_lowest_nu_is_the_minimum_of_nu(bdh):
    """Brute force over poses, and the section of S2 appears exactly at that level."""
    from symmetric3rpr.surfaces import nu_section

    m = Manipulator(*bdh)
    psi = np.linspace(-np.pi / 2, np.pi / 2, 721)
    scale = max(m.b, abs(m.d), abs(m.h))
    r = np.linspace(-2 * scale, 2 * scale, 801)
    nu = m.leg_lengths_squared(psi[:, None], r[None, :], 0.0).sum(axis=-1)  # g = 0 minimises
    low = w.lowest_nu(m)
    assert low <= nu.min() + 1e-12
    assert nu.min() - low < 1e-3 * scale**2
    assert np.isnan(nu_section(m, 0.999 * low).s2).all()
    assert np.isfinite(nu_section(m, 1.001 * low + 1e-9).s2).any()


def test_lowest_nu_of_the_example():
    # b = h = 1, d = 0: 8/3 times the least eigenvalue 1/2 of [[1, -1/2], [-1/2, 1]].
    assert w.lowest_nu(paper_example()) == pytest.approx(4.0 / 3.0)


def test_singularity_distances():
    m = paper_example()
    psi = 0.3
    d = w.singularity_distances(m, [[psi, m.critical_r(psi) + 0.2, -0.5]])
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
