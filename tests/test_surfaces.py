"""The singular surfaces for drawing (Sections III-V): Sigma1, S1, S2, the lines of cusps, slices, sections.

Every point drawn is checked to be the image of a singular pose (det J = 0 at a solution of the
direct kinematics), and the lowest level of nu against a brute-force minimum.
"""

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from symmetric3rpr import Manipulator, paper_example, surfaces
from symmetric3rpr.surfaces import cusp_half_lines, lowest_nu, nu_section, s1_slice, s2_slice

from .conftest import GEOMETRIES, geometries


def test_cusp_half_lines_start_at_bifurcation_values(example):
    lines = cusp_half_lines(example, np.linspace(0, 2, 5))
    assert lines.shape == (3, 5, 3)
    np.testing.assert_allclose(np.sort(lines[:, 0, 0]), example.bifurcation_values(), atol=1e-12)
    # parallel to (1, 1, 1)
    step = np.diff(lines, axis=1)
    np.testing.assert_allclose(step[..., 0], step[..., 1], atol=1e-12)
    np.testing.assert_allclose(step[..., 0], step[..., 2], atol=1e-12)


@pytest.mark.parametrize("m", GEOMETRIES[:3], ids=repr)
def test_slices_are_singular(m):
    """Points of the S1 and S2 slices are images of singular poses: det J = 0 at some DK solution."""
    for c in (1.0, 4.0):
        for curve in (s1_slice(m, c, 61), s2_slice(m, c, 61)):
            curve = curve[~np.isnan(curve[:, 0])]
            rho = np.column_stack([np.full(len(curve), c), curve])
            sols = m.direct_kinematics(rho)
            det = np.abs(
                m.jacobian_determinant(
                    np.nan_to_num(sols[..., 0]), np.nan_to_num(sols[..., 1]), np.nan_to_num(sols[..., 2])
                )
            )
            det = np.where(np.isnan(sols[..., 0]), np.inf, det)
            assert np.all(np.min(det, axis=-1) < 1e-5 * (1 + c) ** 2)


def test_nu_section_points_are_singular(example):
    sec = nu_section(example, 8.0, 201)
    for curve in (sec.s1, sec.s2):
        pts = curve[~np.isnan(curve[:, 0])]
        rho1 = (8.0 - 4 * pts.sum(axis=-1)) / 3
        rho = np.maximum(np.column_stack([rho1, rho1 + 4 * pts[:, 0], rho1 + 4 * pts[:, 1]]), 0.0)
        assert np.allclose(rho.sum(axis=-1), 8.0)
        sols = example.direct_kinematics(rho)
        # distance of the nearest solution to Sigma_2 (g = 0) or Sigma_1 (r = r_Gamma(psi))
        off = np.minimum(
            np.abs(sols[..., 2]), np.abs(sols[..., 1] - example.critical_r(np.nan_to_num(sols[..., 0])))
        )
        assert np.all(np.nanmin(off, axis=-1) < 1e-6)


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


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda m: s1_slice(m, -0.5), "rho1_sq must be nonnegative"),
        (lambda m: s2_slice(m, np.inf), "rho1_sq must be finite"),
        (lambda m: nu_section(m, -2.0), "nu must be nonnegative"),
        (lambda m: s1_slice(m, 1.0, n=3), "n must be an integer >= 4"),
    ],
)
def test_bad_input(example, call, match):
    with pytest.raises(ValueError, match=match):
        call(example)


@pytest.mark.parametrize("c", [1.0, 4.0])
def test_s1_slice_double_solutions_on_the_paper_slices(c):
    double = surfaces.s1_slice_double_solutions(paper_example(), c)
    assert len(double) > 300 and double.all()


def test_s1_slice_double_solutions_off_s1_finds_none(monkeypatch):
    """Points moved off the slice of S1 (by 0.05 along rho_2^2) have only simple solutions."""
    right = surfaces.s1_slice
    monkeypatch.setattr(surfaces, "s1_slice", lambda m, c, n: right(m, c, n) + [0.05, 0.0])
    assert not surfaces.s1_slice_double_solutions(paper_example(), 4.0).any()
    with pytest.raises(ValueError, match=r"\bgap\b must be in"):
        surfaces.s1_slice_double_solutions(paper_example(), 4.0, gap=0.5)


def test_s1_slice_turn_backs_against_the_bifurcation_values():
    """Counted on the samples, the cusps of the example's slices are those of cusps.cusp_count (0, 2, 3)."""
    m = paper_example()
    for c in (0.05, 1.0, 4.0):  # below beta_1 = beta_2 = 1/8, between 1/8 and 2, above beta_3 = 2
        assert surfaces.s1_slice_turn_backs(m, c) == int(m.cusp_count(c))


def test_s1_slice_turn_backs_counts_reversals(monkeypatch):
    """A zigzag: two reversals inside (at (2, 0) and (1, 2)); closing it back at its start adds the
    turn across the closing point ((-1, -0.5) then (1, 0) again); NaN samples count for nothing."""
    path = np.array([[0, 0], [1, 0], [2, 0], [1, 0], [1, 1], [1, 2], [1, 1], [1, 0.5]], float)
    for curve, expected in (
        (path, 2),
        (np.vstack([path, [[0, 0]]]), 3),
        (np.vstack([path[:3], [[np.nan, np.nan]], path[4:]]), 1),
    ):
        monkeypatch.setattr(surfaces, "s1_slice", lambda m, c, n, curve=curve: curve)
        assert surfaces.s1_slice_turn_backs(paper_example(), 1.0) == expected


def test_turn_backs_on_random_geometries_compare_the_two_counts(monkeypatch):
    """The check of Section IV on random geometries: every slice agrees; a turn-back counter that
    is always wrong agrees on none (the function compares, it does not count slices alone)."""
    agree, total = surfaces.turn_backs_on_random_geometries(n_geometries=5, seed=1, samples=2000)
    assert agree == total >= 5
    monkeypatch.setattr(surfaces, "s1_slice_turn_backs", lambda m, c, n: -1)
    assert surfaces.turn_backs_on_random_geometries(n_geometries=5, seed=1, samples=2000) == (0, total)
    with pytest.raises(TypeError, match="^n_geometries must be an integer"):
        surfaces.turn_backs_on_random_geometries(n_geometries=2.5)
    with pytest.raises(ValueError, match="^samples must be an integer >= 4"):
        surfaces.turn_backs_on_random_geometries(samples=3)


@given(geometries(), st.floats(0.0, 3.0))
@example(Manipulator(0.8125, 0.8125, 0.8125), 1.6553278512277502e-18)  # the thorough run's
def test_s1_slice_double_solutions_do_not_change_with_the_unit(m, level):
    """s1_slice_double_solutions of (kb, kd, kh) at the slice k^2 c is that of (b, d, h) at c, for
    k = 2^-13 and 2^13 (about 1e-4 and 1e4): the same samples kept (those near a cusp of the slice
    left out, at a distance that scales with the joint space's squares) and the same verdicts, for
    c from 0 to 3 times the last bifurcation value plus max(b, |d|, |h|)^2 (slices with 0 to 3
    cusps). Powers of two scale the inputs exactly, so that the verdicts agree at every level, also
    where rounding decides them (1e-4 failed a thorough run at c = 1.7e-18 of (0.8125, 0.8125,
    0.8125), a slice far below what the legs resolve)."""
    c = level * (float(m.bifurcation_values()[-1]) + max(m.b, abs(m.d), abs(m.h)) ** 2)
    here = surfaces.s1_slice_double_solutions(m, c, n=101)
    for k in (2.0**-13, 2.0**13):
        there = surfaces.s1_slice_double_solutions(Manipulator(k * m.b, k * m.d, k * m.h), c * k * k, n=101)
        np.testing.assert_array_equal(there, here)
