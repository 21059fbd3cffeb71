"""symmetric3rpr.widgets.slices: the slice explorer, driven over its controls, and its player.

What the explorer shows is compared with the mathematics it formats
(:func:`~symmetric3rpr.cusps.cusp_count`, :func:`~symmetric3rpr.cusps.section_cusps`,
:func:`~symmetric3rpr.surfaces.lowest_nu`, :func:`~symmetric3rpr.cells.slice_cells`), which
tests/test_cusps.py, test_surfaces.py and test_cells.py check; the count under the readout
with the direct kinematics' own solutions.
"""

import asyncio
from collections import Counter

import matplotlib.colors as mcolors
import numpy as np
import pytest

from symmetric3rpr import Manipulator, paper_example
from symmetric3rpr.cells import section_cells, slice_cells
from symmetric3rpr.cusps import section_cusps
from symmetric3rpr.plotting import CELL_COUNT_COLORS
from symmetric3rpr.surfaces import lowest_nu
from symmetric3rpr.widgets import slices as ws

from .widgets_support import drive, refuses_what_no_control_holds


@pytest.fixture(scope="module")
def slices():
    return ws.slice_explorer().explorer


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
            assert slices.shown["cusps_in_section"] == section_cusps(m, nu).sum()
            assert f"{slices.shown['cusps_in_section']} of the 3 cusps of C" in slices.status_text
    assert min(values) < low < max(values)


def test_slice_explorer_section_of_figure_8(slices):
    slices.set(nu=8.0)
    # At nu = 8 the whole deltoid is inside the oval of S2 (Section V): three cusps.
    assert slices.shown["cusps_in_section"] == 3
    assert "3 of the 3 cusps of C lie in the joint space" in slices.status_text
    texts = {t.get_text().strip("$ ") for t in slices.axes[1].texts}
    assert {"0", "1", "2", "3"} <= texts


@pytest.mark.parametrize("name", ["rho1_sq", "nu"])
def test_slice_explorer_refuses_values_outside_its_sliders(slices, name):
    hi = slices.controls[name].max  # 8 for rho1^2, 24 for nu (the paper's example)
    for value in (-0.1, hi + 0.5, 1e6):
        with pytest.raises(ValueError, match=rf"{name} must be a number in \[0, {hi:g}\]"):
            ws.slice_explorer(**{name: value})
    refuses_what_no_control_holds(
        name, lambda v: ws.SliceExplorer(**{name: v}), lambda v: ws.slice_explorer(**{name: v})
    )


def test_slice_explorer_ranges_follow_the_manipulator():
    """A manipulator with a larger beta_3 gets longer sliders, and accepts values there."""
    m = Manipulator(2.0, 0.5, 2.0)
    beta3 = m.bifurcation_values()[2]
    e = ws.SliceExplorer(m, rho1_sq=2.4 * beta3, nu=7.0 * beta3)
    assert e.controls["rho1_sq"].max >= 2.5 * beta3 > 8.0
    assert e.error is None and e.values()["rho1_sq"] == pytest.approx(2.4 * beta3)
    with pytest.raises(TypeError, match="^m must be a Manipulator"):
        ws.slice_explorer(m=(2.0, 0.5, 2.0))


def test_slice_player_checks_its_arguments():
    with pytest.raises(TypeError, match="^m must be a Manipulator"):
        ws.slice_player(frames=2, m="example")
    with pytest.raises(ValueError, match="frames"):
        ws.slice_player(frames=1)
    assert ws.slice_player(frames=2).data.count("data:image/png;base64") == 2


# ------------------------------------------------------------------ cells and counts
def _real_solutions(m, joint):
    """Distinct real solutions of the direct kinematics at a joint point (its own solver)."""
    sols = m.direct_kinematics(np.asarray(joint, float))
    return int(np.sum(~np.isnan(sols[..., 0])))


@pytest.mark.parametrize("c", [0.5, 1.0, 4.0, 7.5])
def test_count_under_the_readout_is_that_of_the_direct_kinematics(slices, c):
    m = paper_example()
    slices.set(rho1_sq=c, nu=8.0)
    x, y = slices.shown["slice_centre"]
    n = _real_solutions(m, [c, x, y])
    assert slices.shown["slice_count_at_centre"] == n
    assert f"{n} solutions at the centre (ρ2², ρ3²) = ({x:.3g}, {y:.3g}) of the slice" in slices.status_text
    # The centre of the drawing: of the box around the curves (their limits, before any margin).
    (x0, x1), (y0, y1) = slices.axes[0].get_xlim(), slices.axes[0].get_ylim()
    assert x0 < x < x1 and y0 < y < y1
    d2, d3 = slices.shown["section_centre"]
    rho1_sq = (8.0 - 4 * (d2 + d3)) / 3  # nu = 3 rho_1^2 + 4 (delta_2 + delta_3), Section V
    centre = _real_solutions(m, [rho1_sq, rho1_sq + 4 * d2, rho1_sq + 4 * d3])
    assert slices.shown["section_count_at_centre"] == centre
    assert f"{centre} solutions at +" in slices.axes[1].get_title()


def test_toggle_shades_the_cells_and_lists_their_counts():
    e = ws.SliceExplorer(rho1_sq=1.0, nu=8.0, shade_cells=True)
    assert e.error is None
    m = paper_example()
    for ax, cells in ((e.axes[0], slice_cells(m, 1.0)), (e.axes[1], section_cells(m, 8.0))):
        patches = [p for p in ax.patches if (p.get_gid() or "").startswith("cellpatch")]
        assert sorted(mcolors.to_hex(p.get_facecolor()) for p in patches) == sorted(
            mcolors.to_hex(CELL_COUNT_COLORS[c.count]) for c in cells
        )
        counts = Counter(c.count for c in cells)
        listed = ", ".join(f"{counts[n]} with {n}" for n in sorted(counts))
        assert f"{len(cells)} cells ({listed} solutions)" in e.status_text
    # Off again: no cell drawn, no cell listed; the cells of a level are kept, not recomputed.
    kept = e.cells("slice", 1.0)
    e.set(shade_cells=False)
    assert not any((p.get_gid() or "").startswith("cellpatch") for ax in e.axes for p in ax.patches)
    assert "cells (" not in e.status_text
    e.set(shade_cells=True)
    assert e.cells("slice", 1.0) is kept


def test_toggle_says_when_there_are_no_cells():
    e = ws.SliceExplorer(rho1_sq=0.0, shade_cells=True)  # c = 0: slice_cells refuses it
    assert e.error is None and e.message is None
    assert "cells not shown (rho1_sq must be positive" in e.status_text


def test_toggle_accepts_only_a_bool(slices):
    for value in ("yes", 1, None):
        with pytest.raises(TypeError, match="^shade_cells must be True or False"):
            ws.SliceExplorer(shade_cells=value)
    with pytest.raises(TypeError, match="^shade_cells must be True or False"):
        slices.set(shade_cells=0)


def test_slice_player_shades_the_cells():
    html = ws.slice_player(frames=2, m=Manipulator(1.0, -0.3, 0.8)).data
    assert html.count("data:image/png;base64") == 2
    plain = ws.slice_player(frames=2, shade_cells=False).data
    assert plain.count("data:image/png;base64") == 2


def test_toggle_names_a_level_that_works_where_cells_are_refused():
    """At a level whose cells are refused (the section nu = 4 + 4e-8 of the paper's example,
    1e-8 relative, under EDGE_RESOLVED, where S2 runs within about 1e-16 of the edge
    rho1^2 = 0; cells' module docstring, not handled) the explorer says so and names the level
    section_cells advises; no error, the curves are still drawn. The section nu = 4 itself (half
    of S2 on the edge) and the slice b = 2d, 1e-4 above beta_2 (its cusp's cell below rounding)
    were refused until issue 22 part 2, nu = 4 + 1e-4 (2.5e-5 relative) until its fifth round,
    nu = 4 + 4e-5 and 4 + 4e-6 (1e-5, 1e-6 relative) until its sixth, nu = 4 + 4e-7 (1e-7)
    until session 12 (the chart of the helper edgecorner); they are shaded now."""
    e = ws.SliceExplorer(Manipulator(1, 0, 1), rho1_sq=4.0, nu=4.00000004, shade_cells=True)
    assert e.error is None and e.message is None
    assert "cells not shown (nu = " in e.status_text and "nearest level that works" in e.status_text
    for nu in (4.0001, 4.00004, 4.000004, 4.0000004):
        e = ws.SliceExplorer(Manipulator(1, 0, 1), rho1_sq=4.0, nu=nu, shade_cells=True)
        assert e.error is None and e.message is None
        assert "cells not shown" not in e.status_text and ": 13 cells" in e.status_text, e.status_text
    e = ws.SliceExplorer(Manipulator(1, 0, 1), rho1_sq=4.0, nu=4.0, shade_cells=True)
    assert e.error is None and e.message is None
    assert "cells not shown" not in e.status_text and "section 4: 7 cells" in e.status_text, e.status_text
    m = Manipulator(2.4735078941125264, 1.2367539470562632, 1.570210405074319)
    level = float(m.bifurcation_values()[1] * (1 + 1e-4))
    e = ws.SliceExplorer(m, rho1_sq=level, shade_cells=True)
    assert e.error is None and e.message is None
    assert "cells not shown (rho1_sq" not in e.status_text and "cells (" in e.status_text


# ------------------------------------------------------------------ the first drawing, the cells at rest
def _cell_patch_count(ax):
    return sum((p.get_gid() or "").startswith("cellpatch") for p in ax.patches)


def test_first_drawing_is_the_raster_then_the_cells_at_rest():
    """With cells_at_rest, a level whose cells are not kept is shaded by the counts at pixel
    centres (draw_count_raster, tested against an exact counter in tests/test_plotting_cells.py)
    and the status says so; settle() computes the cells and draws them as the explorer
    without cells_at_rest does."""
    e = ws.SliceExplorer(rho1_sq=1.0, nu=8.0, shade_cells=True, cells_at_rest=True)
    assert e.error is None and e._timer is None  # no event loop here: nothing scheduled
    for ax, kind in zip(e.axes, ("slice", "section"), strict=True):
        assert _cell_patch_count(ax) == 0
        assert [im.get_gid() for im in ax.images] == ["count-raster"]
        assert e.shown[f"{kind}_cells"] is None
        counts = e.shown[f"{kind}_raster"]
        assert (
            f"{kind} {1.0 if kind == 'slice' else 8.0:.3g}: shaded by the number of solutions"
            in e.status_text
        )
        assert f"{counts.shape[1]} x {counts.shape[0]} raster" in e.status_text
    assert "cells (" not in e.status_text
    e.settle()
    m = paper_example()
    for ax, cells in ((e.axes[0], slice_cells(m, 1.0)), (e.axes[1], section_cells(m, 8.0))):
        assert _cell_patch_count(ax) == len(cells) and not ax.images
        counts = Counter(c.count for c in cells)
        listed = ", ".join(f"{counts[n]} with {n}" for n in sorted(counts))
        assert f"{len(cells)} cells ({listed} solutions)" in e.status_text
    assert "raster" not in e.status_text
    # A level visited before is drawn with its kept cells at once; a new one waits again.
    e.set(rho1_sq=4.0)
    assert _cell_patch_count(e.axes[1]) > 0 and _cell_patch_count(e.axes[0]) == 0
    e.set(rho1_sq=1.0)
    assert _cell_patch_count(e.axes[0]) > 0
    e.forget_cells()
    e.update()
    assert all(_cell_patch_count(ax) == 0 for ax in e.axes)


def test_on_a_running_event_loop_the_cells_follow_when_the_controls_rest():
    """In a live kernel (an asyncio loop runs) the default draws the raster first and computes
    the cells REST_SECONDS after the last change: of the last level only."""

    async def drag():
        e = ws.SliceExplorer(rho1_sq=1.0, nu=8.0, shade_cells=True)
        assert e._deferred() and e._timer is not None
        e.controls["rho1_sq"].value = 2.5
        e.controls["rho1_sq"].value = 3.0
        assert not e._cells and _cell_patch_count(e.axes[0]) == 0
        for _ in range(100):  # at most 10 s
            await asyncio.sleep(0.1)
            if e._timer is None:
                break
        return e

    e = asyncio.run(drag())
    assert e.error is None
    assert sorted(e._cells) == [("section", 8.0), ("slice", 3.0)]
    assert _cell_patch_count(e.axes[0]) == len(slice_cells(paper_example(), 3.0))
    assert "raster" not in e.status_text


def test_cells_at_rest_accepts_a_bool_or_none():
    for value in ("yes", 1):
        with pytest.raises(TypeError, match="^cells_at_rest must be True or False"):
            ws.SliceExplorer(cells_at_rest=value)
    assert ws.SliceExplorer().cells_at_rest is None


def test_the_centre_is_that_of_the_curves_drawn_now():
    """The readout's centre does not depend on the levels shown before (the data limits of the
    earlier drawings are not kept)."""
    fresh = ws.SliceExplorer(rho1_sq=0.5, nu=6.0)
    moved = ws.SliceExplorer(rho1_sq=8.0, nu=20.0, shade_cells=True)
    moved.set(rho1_sq=0.5, nu=6.0, shade_cells=False)
    for key in ("slice_centre", "section_centre"):
        assert np.allclose(moved.shown[key], fresh.shown[key], rtol=1e-12, atol=0.0)


@pytest.mark.parametrize("k", [1e-4, 1e4])
@pytest.mark.parametrize("geometry", [(1.0, 0.5, 1.0), (1.0, -0.5, 1.0)])
def test_bifurcation_values_are_said_at_every_scale(k, geometry):
    """The slice of (kb, kd, kh) at k^2 c is said to be at a bifurcation value exactly where that of
    (b, d, h) at c is, with the same cusps drawn and counted (off beta itself). At size 1, within 1e-9 (relative) or
    1e-12 (absolute) of beta: at beta, 1e-10 (relative) and 5e-13 off it, yes; 1e-6 (relative, beta
    not about 0) and 1e-6 off it, no. (1, 0.5, 1) has beta_1 = 0 (to 4e-33), where the absolute part
    decides. With the absolute 1e-12 of before, at k = 1e-4 (beta about 1e-8) c 1e-6 off beta was
    said to be at it, and at k = 1e4 c = 5e-13 k^2 was not said to be at beta_1 = 0."""
    base = Manipulator(*geometry)
    scaled = Manipulator(k * base.b, k * base.d, k * base.h)
    unit, big = ws.SliceExplorer(base), ws.SliceExplorer(scaled, nu=k * k * 8.0)
    said = []
    for beta in base.bifurcation_values():
        cases = [(0.0, 0.0, True), (1e-10, 0.0, True), (0.0, 5e-13, True), (0.0, 1e-6, False)]
        if beta > 1e-3:
            cases += [(-1e-6, 0.0, False), (1e-6, 0.0, False)]
        for rel, off, expected in cases:
            c = float(beta * (1.0 + rel) + off)
            unit.set(rho1_sq=c)
            big.set(rho1_sq=k * k * c)
            at = rel == off == 0.0  # at beta itself rounding decides the count of cusps (k^2 beta vs beta)
            verdicts = [
                ("bifurcation value" in e.status_text, at or (e.shown["cusps_drawn"], e.shown["cusp_count"]))
                for e in (unit, big)
            ]
            assert verdicts[0] == verdicts[1], (beta, rel, off)
            assert verdicts[0][0] == expected, (beta, rel, off)
            said.append(expected)
    assert True in said and False in said
