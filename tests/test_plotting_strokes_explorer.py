"""Tests of what the path explorer draws of a stroke (symmetric3rpr.plotting.strokes, issue 21): the shadow
of the admissible box in the (delta2, delta3) plane and the legs of a plan over the stroke's band.

The shadow is checked against its closed form for common limits and, for per-leg limits, against
brute force (random joint points of the box projected, equations (7)-(8)); the legs against the
plan's own leg lengths.
"""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from matplotlib.path import Path

from symmetric3rpr import paper_example, plan_path
from symmetric3rpr.example import GOAL_POSE
from symmetric3rpr.example_plan import example_start
from symmetric3rpr.plotting.strokes import draw_legs_in_stroke, draw_stroke_box, stroke_box_shadow

from ._plotting_helpers import line_with_data, new_axes


def _project(rho_sq):
    """(delta2, delta3) = ((rho2^2 - rho1^2)/4, (rho3^2 - rho1^2)/4), equations (7)-(8)."""
    return np.stack([(rho_sq[..., 1] - rho_sq[..., 0]) / 4, (rho_sq[..., 2] - rho_sq[..., 0]) / 4], axis=-1)


@pytest.mark.parametrize("lo, hi", [(0.0, 2.5), (1.0, 2.4), (0.3, 7.0)])
def test_the_shadow_of_a_common_box_is_its_hexagon(lo, hi):
    d = (hi * hi - lo * lo) / 4
    expected = {(d, 0.0), (d, d), (0.0, d), (-d, 0.0), (-d, -d), (0.0, -d)}
    corners = stroke_box_shadow((lo, hi))
    assert len(corners) == 6
    assert {tuple(np.round(c / d, 12) * d + 0.0) for c in corners} == {
        tuple(np.round(np.array(e) / d, 12) * d + 0.0) for e in expected
    }
    # counter-clockwise: positive area (shoelace)
    x, y = corners.T
    assert 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) == pytest.approx(3 * d * d)


_legs = st.floats(0.0, 3.0, allow_nan=False)


@given(st.lists(st.tuples(_legs, _legs), min_size=3, max_size=3), st.integers(0, 2**32 - 1))
def test_the_shadow_holds_the_projected_box_and_no_more(pairs, seed):
    """Per-leg limits: every projected point of the box is inside the shadow, each corner of the
    shadow is the projection of a corner of the box (so the shadow is no larger than the box's image)."""
    limits = np.array([sorted(p) for p in pairs])
    limits[:, 1] = np.maximum(limits[:, 1], 1e-3)
    lo_sq, hi_sq = limits[:, 0] ** 2, limits[:, 1] ** 2
    corners = stroke_box_shadow(limits)
    scale = float(np.max(hi_sq))
    box_corners = _project(
        np.array([[(lo_sq, hi_sq)[k][i] for i, k in enumerate(c)] for c in np.ndindex(2, 2, 2)])
    )
    for c in corners:
        assert np.min(np.max(np.abs(box_corners - c), axis=1)) <= 1e-12 * scale
    rng = np.random.default_rng(seed)
    inside = _project(lo_sq + rng.random((400, 3)) * (hi_sq - lo_sq))
    if len(corners) >= 3:
        assert np.all(
            Path(corners).contains_points(inside, radius=-1e-9 * scale) | _on_edges(corners, inside, scale)
        )


def _on_edges(corners, points, scale):
    """Points within rounding of an edge of the polygon (contains_points is undecided there)."""
    a, b = corners, np.roll(corners, -1, axis=0)
    ab = b - a
    t = np.clip(
        np.einsum("kj,nkj->nk", ab, points[:, None, :] - a) / np.maximum(np.sum(ab * ab, 1), 1e-300), 0, 1
    )
    near = a + t[..., None] * ab
    return np.min(np.linalg.norm(points[:, None, :] - near, axis=-1), axis=1) <= 1e-9 * scale


def test_draw_stroke_box_keeps_the_view_and_the_plan_is_inside_it():
    m = paper_example()
    plan = plan_path(m, example_start(m), GOAL_POSE, limits=(0.5, 2.5))
    ax = new_axes()
    ax.plot(plan.delta[:, 0], plan.delta[:, 1])
    ax.set_xlim(-1, 1)
    ax.set_ylim(-1, 1)
    patch = draw_stroke_box(ax, plan.limits)
    assert ax.get_xlim() == (-1, 1) and ax.get_ylim() == (-1, 1)
    np.testing.assert_allclose(patch.get_xy()[:-1], stroke_box_shadow((0.5, 2.5)))
    d = (2.5**2 - 0.5**2) / 4
    # every sample of a plan inside the stroke projects into the shadow: |delta2|, |delta3|, |delta3 - delta2| <= d
    assert np.all(np.abs(plan.delta) <= d * (1 + 1e-12))
    assert np.all(np.abs(plan.delta[:, 1] - plan.delta[:, 0]) <= d * (1 + 1e-12))


def test_draw_legs_in_stroke_draws_the_three_legs_over_the_band():
    m = paper_example()
    plan = plan_path(m, example_start(m), GOAL_POSE, limits=(0.5, 2.5))
    ax = new_axes()
    lines = draw_legs_in_stroke(ax, plan)
    legs = np.sqrt(m.leg_lengths_squared(*plan.poses.T))
    for i, line in enumerate(lines):
        assert line is line_with_data(ax, np.column_stack([np.arange(len(plan)), legs[:, i]]))
    # the band [0.5, 2.5] and its two edges, inside the view
    for y in (0.5, 2.5):
        assert any(np.allclose(ln.get_ydata(), [y, y]) for ln in ax.lines)
    assert ax.get_ylim()[1] >= 2.5 and ax.get_ylim()[0] <= 0.5
    # without limits (a free plan): only the legs
    free = plan_path(m, example_start(m), GOAL_POSE)
    ax = new_axes()
    assert len(draw_legs_in_stroke(ax, free)) == 3 and len(ax.lines) == 3 and not ax.patches


def test_draw_legs_in_stroke_with_per_leg_limits_draws_each_legs_edges():
    m = paper_example()
    limits = np.array([[0.5, 2.5], [0.4, 2.6], [0.3, 2.7]])
    plan = plan_path(m, example_start(m), GOAL_POSE, limits=limits)
    ax = new_axes()
    draw_legs_in_stroke(ax, plan)
    edges = sorted(float(ln.get_ydata()[0]) for ln in ax.lines if len(ln.get_ydata()) == 2)
    np.testing.assert_allclose(edges, np.sort(limits.ravel()))
