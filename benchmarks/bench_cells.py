"""Cells: solution_count against direct_kinematics on the same points, and the cells of one slice.

solution_count and Manipulator.direct_kinematics solve the same 200,000 joint points of the
paper's example (b = 1, d = 0, h = 1), interleaved in this one process; the script prints the
median of each and their ratio. Then the time of slice_cells for the paper's slices
rho1^2 = 1 and 4 and of section_cells for nu = 8 (the issue asks for at most 1 s a slice),
of a level 1e-2 above beta_1 where a cusp, an arc end and a crossing cluster, and of a level 1e-4
above beta_2 of a geometry b = 2d whose smallest cell is below rounding (refused before issue 22
part 2, after trying up to a dozen levels; now the arc end is put at the cusp, as at beta_2),
and of the example's section nu = 4 (half of S2 along the edge rho1^2 = 0) and its beta_3 as
computed (2 - 4e-16), both refused before the second round of issue 22 part 2, and its slice
2 - 1e-10 (both arc ends next to the cusp put at it; refused before the third round), its slice
2 - 5.36e-8 without the labels' cuts and its section 4 (1 + 1e-13) (taken as nu = 4), both
refused before the fourth round, the time of refusing 4 (1 - 1e-8), its sections 4 (1 + 5e-5)
and 4 (1 +- 2e-5) (refused before the fifth round: between EDGE_RESOLVED and EDGE_WINDOW), and
4 (1 + 1e-5), 4 (1 +- 1e-6) and 4 (1 + 5e-7) (refused before the sixth round: EDGE_RESOLVED was
2e-5, then 5e-7), and 4 (1 + 1e-7), 4 (1 - 2e-7) (refused before the seventh round: EDGE_RESOLVED
now 5e-8, in the chart (rho3^2, rho1^2) below EDGE_CHART, 5e-7).

Then hard levels: 1e-4, 1e-6 and 1e-8 relative above and below every bifurcation value of
the example and of one random geometry, and at the values themselves: the time of each and
whether it was refused. Last, the refusals that cells' module docstring states: random geometries
in the ranges of the tests' strategy (numpy seed 7) until 16 positive bifurcation values, each
level 1e-2, 1e-4, 1e-6, 1e-8 relative above a value and at it; how many of the 16 were refused;
then the same for thin triangles (|h| from 1e-3 to 1e-2, the values in slice_cells' range).
And, at those levels (and 1e-2, 1e-4, 1e-6, 1e-8 above, 1e-4 below), with and without the labels'
cuts: the largest area bound (over the cells' total) of what putting arc ends at their cusp
(AT_CUSP) changes, which must stay under RESOLUTION (the figure of `_ends_at_cusps`' docstring).
Then seeds 1 to 4, ordinary and thin, 8 distances on both sides of every value, with and without
the labels' cuts (the figures of the cells' module docstring for other seeds).
Then the sections of the family d = 0, h = +-b from 1e-5 to 1e-8 of nu0 = 4 b^2 (relative), with
EDGE_RESOLVED lowered for the run: how many are refused, and the area of the cell under the
middle pass of S2 over rel^2 b^4 (0.43 by its law; the figures of EDGE_RESOLVED's docstring), and
at 2e-7 and 1e-7 in (delta2, delta3), as before the chart (EDGE_CHART lowered too). Then the
sections of geometries next to the family (d = 1.9e-6 to 5e-5, h = b) at 0.6 to 3 times their
variation of nu0, with NEAR_FAMILY_RATIO set to 0 for the run (the figures of its docstring), and
at 1.2 to 5 times with the joins scaled to |eps| as before.

With CELLS_BASELINE set to the `src` directory of another checkout (e.g. `git archive` of
main), the paper's slices and section, and ordinary levels of the random geometries of the
refusals (slices far from every bifurcation value, sections at 2 and 4 times the lowest nu;
those the baseline resolves too), are timed with that version too, interleaved in this one
process (medians and ratios).

Run with `make bench`.
"""

from __future__ import annotations

import importlib.util
import os
import statistics
import time

import numpy as np

from _baseline import load_baseline
from _joint_points import example_joint_points
from symmetric3rpr import Manipulator, _cell_curves
from symmetric3rpr import cells as cells_module
from symmetric3rpr._arrangement import hull_area_bound
from symmetric3rpr.assembly_modes import length_scale
from symmetric3rpr.cells import LEVELS, RESOLUTION, section_cells, slice_cells, solution_count
from symmetric3rpr.surfaces import lowest_nu

N_POINTS = 200_000


def main():
    m, rho_sq = example_joint_points(N_POINTS)
    m.direct_kinematics(rho_sq[:1000])  # warm-up
    solution_count(m, rho_sq[:1000])
    count_times, dk_times = [], []
    for _ in range(7):
        t0 = time.perf_counter()
        counts = solution_count(m, rho_sq)
        t1 = time.perf_counter()
        sols = m.direct_kinematics(rho_sq)
        t2 = time.perf_counter()
        count_times.append(t1 - t0)
        dk_times.append(t2 - t1)
    assert np.array_equal(counts, np.sum(~np.isnan(sols[..., 0]), axis=-1))
    c, d = statistics.median(count_times), statistics.median(dk_times)
    print(f"solution_count     {N_POINTS} points: median {1e3 * c:7.1f} ms")
    print(f"direct_kinematics  {N_POINTS} points: median {1e3 * d:7.1f} ms")
    print(f"ratio direct_kinematics / solution_count: {d / c:.2f}")
    for name, call in (
        ("slice_cells rho1^2 = 1", lambda: slice_cells(m, 1.0)),
        ("slice_cells rho1^2 = 4", lambda: slice_cells(m, 4.0)),
        ("section_cells nu = 8", lambda: section_cells(m, 8.0)),
    ):
        times = []
        for _ in range(3):
            t0 = time.perf_counter()
            cells = call()
            times.append(time.perf_counter() - t0)
        print(f"{name}: {len(cells)} cells, median {statistics.median(times):.3f} s")
    cases = (
        # a level 1e-2 above beta_1 where the cusp, an arc end and a crossing of S2 with C cluster
        ("near beta_1", Manipulator(1.1186260390874414, 0.44773628162423496, -0.445423006879136), 0, 1e-2),
        # b = 2d, 1e-4 above beta_2: the cusp's cell is below rounding (refused before issue 22)
        ("below rounding", Manipulator(2.4735078941125264, 1.2367539470562632, 1.570210405074319), 1, 1e-4),
    )
    for name, near, which, rel in cases:
        level = near.bifurcation_values()[which] * (1 + rel)
        t0 = time.perf_counter()
        try:
            outcome = f"{len(slice_cells(near, level))} cells"
        except ValueError:
            outcome = "refused"
        print(
            f"slice_cells {name} (b, d, h = {near.b:.3g}, {near.d:.3g}, {near.h:.3g}, "
            f"{rel:g} above beta_{which + 1}): {outcome} in {time.perf_counter() - t0:.3f} s"
        )
    # the example's degenerate levels (refused before issue 22 part 2's second round): the section
    # where half of S2 runs along the edge rho1^2 = 0, and beta_3 as computed (2 - 4e-16)
    for name, call in (
        ("section_cells nu = 4 (S2 along the edge)", lambda: section_cells(m, 4.0)),
        ("slice_cells beta_3 as computed", lambda: slice_cells(m, float(m.bifurcation_values()[2]))),
        ("slice_cells 2 - 1e-10 (both arc ends at the cusp)", lambda: slice_cells(m, 2.0 - 1e-10)),
        # a loop of S2 5e-12 wide at the corner, its sample once at its tip (refused before the
        # fourth round)
        ("slice_cells 2 - 5.36e-8 without the labels' cuts", lambda: slice_cells(m, 2.0 - 5.36e-8, False)),
        # next to nu = 4: taken as nu = 4 within NEAR_EDGE (refused before the fourth round), and
        # a level refused between NEAR_EDGE and EDGE_RESOLVED (the time of the refusal)
        ("section_cells nu = 4 (1 + 1e-13) (taken as nu = 4)", lambda: section_cells(m, 4.0 * (1 + 1e-13))),
        ("section_cells nu = 4 (1 - 1e-8) (refused)", lambda: section_cells(m, 4.0 * (1 - 1e-8))),
        # next to nu = 4 from EDGE_RESOLVED to EDGE_WINDOW (refused before the fifth round): the
        # meets joined to the level's own scale, after the ordinary way, which no longer runs there
        ("section_cells nu = 4 (1 + 5e-5)", lambda: section_cells(m, 4.0 * (1 + 5e-5))),
        ("section_cells nu = 4 (1 + 2e-5)", lambda: section_cells(m, 4.0 * (1 + 2e-5))),
        ("section_cells nu = 4 (1 - 2e-5)", lambda: section_cells(m, 4.0 * (1 - 2e-5))),
        (
            "section_cells nu = 4 (1 + 2e-5) without the labels' cuts",
            lambda: section_cells(m, 4.0 * (1 + 2e-5), False),
        ),
        # next to nu = 4 from the new EDGE_RESOLVED (5e-7) to 2e-5 (refused before the sixth round)
        ("section_cells nu = 4 (1 + 1e-5)", lambda: section_cells(m, 4.0 * (1 + 1e-5))),
        ("section_cells nu = 4 (1 + 1e-6)", lambda: section_cells(m, 4.0 * (1 + 1e-6))),
        ("section_cells nu = 4 (1 - 1e-6)", lambda: section_cells(m, 4.0 * (1 - 1e-6))),
        ("section_cells nu = 4 (1 + 5e-7)", lambda: section_cells(m, 4.0 * (1 + 5e-7))),
        (
            "section_cells nu = 4 (1 + 5e-7) without the labels' cuts",
            lambda: section_cells(m, 4.0 * (1 + 5e-7), False),
        ),
        # next to nu = 4 from EDGE_RESOLVED (5e-8) to EDGE_CHART (5e-7), in the chart (rho3^2, rho1^2)
        # (refused before the seventh round: EDGE_RESOLVED was 5e-7)
        ("section_cells nu = 4 (1 + 1e-7)", lambda: section_cells(m, 4.0 * (1 + 1e-7))),
        (
            "section_cells nu = 4 (1 - 2e-7) without the labels' cuts",
            lambda: section_cells(m, 4.0 * (1 - 2e-7), False),
        ),
    ):
        t0 = time.perf_counter()
        try:
            outcome = f"{len(call())} cells"
        except ValueError:
            outcome = "refused"
        print(f"{name}: {outcome} in {time.perf_counter() - t0:.3f} s")


def _baseline():
    """The package of CELLS_BASELINE (a src directory), loaded as ``baseline_symmetric3rpr``, or None."""
    path = os.environ.get("CELLS_BASELINE")
    if not path:
        return None
    return load_baseline(path), importlib.import_module("baseline_symmetric3rpr.cells")


def against_baseline():
    """The paper's slices and section, this version and the baseline's, interleaved."""
    base = _baseline()
    if base is None:
        return
    package, cells = base
    for name, kind, level in (
        ("slice rho1^2 = 1", "slice", 1.0),
        ("slice rho1^2 = 4", "slice", 4.0),
        ("section nu = 8", "section", 8.0),
    ):
        a, b, _ = _interleaved_against(package, cells, kind, [(Manipulator(1, 0, 1), level)])
        print(f"{name}: median {a:.3f} s, baseline {b:.3f} s, ratio {a / b:.2f}")
    a, b, n = _interleaved_against(package, cells, "slice", _ordinary_levels())
    print(
        f"ordinary slices ({n} levels of random geometries, far from their bifurcation "
        f"values): median {a:.3f} s, baseline {b:.3f} s, ratio {a / b:.2f}"
    )
    geometries = dict.fromkeys(m for m, _ in _random_bifurcations())
    levels = [(m, f * float(lowest_nu(m))) for m in geometries for f in (2.0, 4.0)]
    a, b, n = _interleaved_against(package, cells, "section", levels)
    print(
        f"ordinary sections ({n} levels of random geometries, 2 and 4 times their lowest "
        f"nu): median {a:.3f} s, baseline {b:.3f} s, ratio {a / b:.2f}"
    )


def _interleaved_against(package, cells, kind, levels):
    """This version's ``{kind}_cells`` and the baseline's on the ``levels`` (m, level) the baseline
    resolves, interleaved, five rounds: (median of ours, median of the baseline's, levels timed)."""
    theirs = getattr(cells, f"{kind}_cells")
    ours = slice_cells if kind == "slice" else section_cells
    kept = []
    for m, level in levels:
        try:
            theirs(package.Manipulator(m.b, m.d, m.h), level)
            kept.append((m, level))
        except ValueError:
            continue
    new, old = [], []
    for _ in range(5):
        t0 = time.perf_counter()
        for m, level in kept:
            ours(m, level)
        t1 = time.perf_counter()
        for m, level in kept:
            theirs(package.Manipulator(m.b, m.d, m.h), level)
        new.append(t1 - t0)
        old.append(time.perf_counter() - t1)
    return statistics.median(new), statistics.median(old), len(kept)


def _random_bifurcations(count=16, seed=7, thin=False):
    """Random geometries in the ranges of the tests' strategy and ``count`` positive bifurcation values.

    ``thin``: :math:`|h|` from 1e-3 to 1e-2 instead (thin triangles), and only the values in
    the documented range of slice_cells (at least ``LEVELS[0] * length_scale(m)**2``).
    """
    rng = np.random.default_rng(seed)
    betas = []
    for _ in range(1000):  # a bound: far more draws than 16 values need
        if len(betas) >= count:
            break
        h = rng.uniform(*((1e-3, 1e-2) if thin else (0.05, 3.0))) * rng.choice([-1.0, 1.0])
        m = Manipulator(rng.uniform(0.3, 3.0), rng.uniform(-2.5, 4.0), h)
        least = LEVELS[0] * length_scale(m) ** 2 if thin else 0.0
        betas += [(m, float(v)) for v in m.bifurcation_values() if v > least][: count - len(betas)]
    return betas


def _ordinary_levels():
    """Levels of the geometries of :func:`_random_bifurcations` far from their bifurcation values:
    the geometric middles of the intervals they cut (where the ends are a factor 1.5 apart), and
    twice the largest."""
    out = []
    for m in dict.fromkeys(m for m, _ in _random_bifurcations()):
        beta = np.sort([v for v in m.bifurcation_values() if v > 0])
        far = [np.sqrt(lo * hi) for lo, hi in zip(beta[:-1], beta[1:], strict=True) if hi > 1.5 * lo]
        out += [(m, float(c)) for c in [*far, 2.0 * beta[-1]]]
    return out


def hard_levels():
    """Levels near every bifurcation value: time and outcome of each."""
    for m in (Manipulator(1, 0, 1), Manipulator(1.1186260390874414, 0.44773628162423496, -0.445423006879136)):
        for which, beta in enumerate(m.bifurcation_values()):
            for rel in (1e-4, -1e-4, 1e-6, -1e-6, 1e-8, -1e-8, 0.0):
                level = beta * (1 + rel)
                t0 = time.perf_counter()
                try:
                    outcome = f"{len(slice_cells(m, level))} cells"
                except ValueError:
                    outcome = "refused"
                print(
                    f"slice_cells (b, d, h = {m.b:.3g}, {m.d:.3g}, {m.h:.3g}) at beta_{which + 1} "
                    f"* (1 {rel:+g}): {outcome} in {time.perf_counter() - t0:.3f} s"
                )


def refusals_near_bifurcations(count=16, seed=7):
    """How many levels near bifurcation values slice_cells refuses (cells' module docstring): in
    the ranges of the tests' strategy, then of thin triangles (|h| from 1e-3 to 1e-2)."""
    for thin in (False, True):
        betas = _random_bifurcations(count, seed, thin)
        kind = "thin random geometries (|h| in [1e-3, 1e-2])" if thin else "random geometries"
        for rel in (1e-2, 1e-4, 1e-6, 1e-8, 0.0):
            refused, t0 = 0, time.perf_counter()
            for m, beta in betas:
                try:
                    slice_cells(m, beta * (1 + rel))
                except ValueError:
                    refused += 1
            print(
                f"slice_cells at beta * (1 + {rel:g}), {len(betas)} bifurcation values of {kind} "
                f"(seed {seed}): {refused} refused, {time.perf_counter() - t0:.1f} s"
            )


def refusals_other_seeds(seeds=(1, 2, 3, 4), count=16):
    """The refusals of the cells' module docstring for other seeds: 16 bifurcation values a seed and
    kind (ordinary, thin), 8 distances on both sides (1e-2, 1e-4, 1e-6, 1e-8 above, at, 1e-4,
    1e-6, 1e-8 below), with and without the labels' cuts: 256 levels a seed and kind."""
    for seed in seeds:
        for thin in (False, True):
            refused, t0 = [], time.perf_counter()
            for m, beta in _random_bifurcations(count, seed, thin):
                for rel in (1e-2, 1e-4, 1e-6, 1e-8, 0.0, -1e-4, -1e-6, -1e-8):
                    for by in (True, False):
                        try:
                            slice_cells(m, beta * (1 + rel), by_labels=by)
                        except ValueError:
                            refused.append(((m.b, m.d, m.h), rel, by))
            kind = "thin random geometries" if thin else "random geometries"
            print(
                f"slice_cells near {count} bifurcation values of {kind} (seed {seed}), 8 distances, with and "
                f"without the labels' cuts: {len(refused)} of {count * 16} refused "
                f"{refused[:3]}, {time.perf_counter() - t0:.1f} s"
            )


def section_refusals(seeds=(7, 1), count=8):
    """How many sections section_cells refuses on ``count`` random geometries a seed and kind
    (those of :func:`_random_bifurcations`, ordinary and thin): at 1e-2, 1e-4, 1e-6 and 1e-8 above
    the lowest nu and at 6 random levels from 1 to 20 times it, with and without the labels'
    cuts (160 levels a seed and kind). The levels outside the documented range (poses below
    LEVELS[0] * length_scale(m)^2, which thin triangles have) are counted apart."""
    for seed in seeds:
        for thin in (False, True):
            geometries = list(dict.fromkeys(m for m, _ in _random_bifurcations(3 * count, seed, thin)))[
                :count
            ]
            rng = np.random.default_rng(seed + 100)
            refused, outside, tried, t0 = [], 0, 0, time.perf_counter()
            for m in geometries:
                low = float(lowest_nu(m))
                factors = [1 + r for r in (1e-2, 1e-4, 1e-6, 1e-8)] + list(
                    np.exp(rng.uniform(0, np.log(20), 6))
                )
                for f in factors:
                    for by in (True, False):
                        tried += 1
                        try:
                            section_cells(m, low * f, by_labels=by)
                        except ValueError as exc:
                            if "must be below the lowest nu" in str(exc):
                                outside += 1
                            else:
                                refused.append(((m.b, m.d, m.h), float(f), by))
            kind = "thin random geometries" if thin else "random geometries"
            print(
                f"section_cells of {len(geometries)} {kind} (seed {seed}), 10 levels from the lowest nu, with "
                f"and without the labels' cuts: {len(refused)} of {tried - outside} refused ({outside} outside "
                f"the documented range), {time.perf_counter() - t0:.1f} s"
            )
            for case in refused:  # every refused level: (b, d, h), the factor of the lowest nu, by_labels
                print(f"    refused: {case}")


def at_cusp_bounds(count=16, seed=7):
    """The largest area bound of what AT_CUSP's moves change, over the levels of the refusals."""
    worst, moved = (0.0, None), 0
    for thin in (False, True):
        for m, beta in _random_bifurcations(count, seed, thin):
            for rel in (1e-2, 1e-4, 1e-6, 1e-8, 0.0, -1e-4):
                for by in (False, True):
                    c = beta * (1 + rel)
                    regions = _cell_curves.moved_end_regions(m, c, by, _cell_curves.AT_CUSP, beyond=0.0)
                    if not regions:
                        continue
                    try:
                        total = sum(cell.area for cell in slice_cells(m, c, by_labels=by))
                    except ValueError:
                        continue
                    moved += 1
                    bound = sum(hull_area_bound([p for _, p in r]) for r in regions) / total
                    worst = max(worst, (bound, ((m.b, m.d, m.h), rel, by)), key=lambda w: w[0])
    print(
        f"arc ends put at their cusp (AT_CUSP) on {moved} levels near bifurcation values (seed {seed}, "
        f"ordinary and thin geometries): largest area bound {worst[0]:.2g} of the cells' total "
        f"(RESOLUTION {RESOLUTION:g}) at {worst[1]}"
    )


EDGE_FAMILY = [(1.0, 0.0, 1.0), (0.3, 0.0, -0.3), (1e-3, 0.0, 1e-3), (1e3, 0.0, -1e3)]


def refusals_next_to_the_edge_level(
    rels=(1e-5, 3e-6, 1e-6, 5e-7, 3.4e-7, 2e-7, 1e-7, 7e-8, 5e-8, 3e-8, 2e-8, 1e-8), chart=True
):
    """The refusals that EDGE_RESOLVED's docstring states: the sections nu0 (1 +- rel) of the family
    d = 0, h = +-b (the example, scaled by 0.3, 1e-3 and 1e3, mirrored), with and without the
    labels' cuts, with EDGE_RESOLVED set to NEAR_EDGE (4e-13) for the run (so that every level
    down to it is tried, not refused by the bound; it was 1e-9, which refused the levels below it
    whatever their cells; below EDGE_CHART, 5e-7, in the chart (rho3^2, rho1^2), kept with the
    shape of the level at EDGE_WINDOW): how many of the 16 were refused at each distance (below
    EDGE_RESOLVED, 5e-8, the cells returned are not checked here). ``chart`` False: in (delta2, delta3)
    at every distance (EDGE_CHART set to NEAR_EDGE too), as before the chart."""
    kept, kept_chart = cells_module.EDGE_RESOLVED, cells_module.EDGE_CHART
    cells_module.EDGE_RESOLVED = _cell_curves.NEAR_EDGE
    if not chart:
        cells_module.EDGE_CHART = _cell_curves.NEAR_EDGE
    try:
        for rel in rels:
            refused, under, t0 = 0, [], time.perf_counter()
            for g in EDGE_FAMILY:
                m = Manipulator(*g)
                for sign in (1.0, -1.0):
                    for by in (True, False):
                        try:
                            found = section_cells(m, 4.0 * m.b**2 * (1.0 + sign * rel), by_labels=by)
                        except ValueError:
                            refused += 1
                            continue
                        if not by:  # the cell under the middle pass: the smallest of no solution
                            least = min(c.area for c in found if c.count == 0)
                            under.append(least / (rel * rel * m.b**4))
            spread = f"{min(under):.3f} to {max(under):.3f}" if under else "none"
            print(
                f"section_cells at nu0 (1 +- {rel:g}){'' if chart else ' in (delta2, delta3)'}, the family "
                f"d = 0, h = +-b (4 geometries, with and "
                f"without the labels' cuts): {refused} of 16 refused, the area under the middle pass "
                f"{spread} rel^2 b^4 (0.43), {time.perf_counter() - t0:.1f} s"
            )
    finally:
        cells_module.EDGE_RESOLVED, cells_module.EDGE_CHART = kept, kept_chart


def near_family_ratios(
    ds=(1.9e-6, 5e-6, -5e-6, 2e-5, 5e-5), ratios=(0.6, 0.8, 1.0, 1.2, 1.5, 2.0, 3.0), scaled=True
):
    """The figures of NEAR_FAMILY_RATIO's docstring: the sections nu0 (1 +- ratio v) of d, h = b
    (v = 2 d / b the variation of 4 (a2^2 + a3^2) over its mean), with NEAR_FAMILY_RATIO set to 0 for
    the run (every level down to EDGE_CHART tried with the family's joins), with and without the
    labels' cuts: per ratio, how many of the levels were refused, and how many returned cells whose
    counts and labels are not the family's (d = 0) at the same level or whose shape (count, labels,
    neighbours, boundary) is not the geometry's own at 1e-3 on the same side (the wrong cells: 12
    for 13 with the labels' cuts; tests/test_cells.py checks the resolved ones against the layer
    raster). ``scaled`` False: the joins scaled to |eps| (as before), not |eps| - v / 2."""

    def shape(cells):
        return sorted(
            (c.count, c.labels, sum(j is not None for j, _ in c.neighbours), c.neighbours[-1][0] is None)
            for c in cells
        )

    kept, distance = cells_module.NEAR_FAMILY_RATIO, cells_module._edge_distance
    cells_module.NEAR_FAMILY_RATIO = 0.0
    if not scaled:
        cells_module._edge_distance = lambda m, eps: eps
    try:
        for ratio in ratios:
            refused, wrong, tried, t0 = 0, [], 0, time.perf_counter()
            for d in ds:
                m = Manipulator(1.0, d, 1.0)
                edge = _cell_curves.edge_level(m, _cell_curves.NEAR_FAMILY_WIDE)
                for sign in (1.0, -1.0):
                    rel = sign * ratio * 2.0 * abs(d)
                    for by in (True, False):
                        tried += 1
                        try:
                            found = section_cells(m, edge * (1.0 + rel), by_labels=by)
                        except ValueError:
                            refused += 1
                            continue
                        family = section_cells(Manipulator(1.0, 0.0, 1.0), 4.0 * (1.0 + rel), by_labels=by)
                        far = section_cells(m, edge * (1.0 + sign * 1e-3), by_labels=by)
                        same = sorted((c.count, c.labels) for c in found) == sorted(
                            (c.count, c.labels) for c in family
                        )
                        if not same or shape(found) != shape(far):
                            where = f"d = {d:g} at {rel:+g}{' with labels' if by else ''}"
                            wrong.append(f"{where}: {len(found)} cells")
            print(
                f"section_cells at nu0 (1 +- {ratio:g} v){'' if scaled else ' joined to |eps|'}, d = {', '.join(f'{d:g}' for d in ds)}, h = b, with "
                f"and without the labels' cuts: {refused} of {tried} refused, {len(wrong)} not the family's "
                f"or of another shape than at 1e-3 {wrong}, {time.perf_counter() - t0:.1f} s"
            )
    finally:
        cells_module.NEAR_FAMILY_RATIO, cells_module._edge_distance = kept, distance


if __name__ == "__main__":
    main()
    against_baseline()
    hard_levels()
    refusals_near_bifurcations()
    refusals_other_seeds()
    section_refusals()
    at_cusp_bounds()
    refusals_next_to_the_edge_level()
    refusals_next_to_the_edge_level(rels=(2e-7, 1e-7), chart=False)
    near_family_ratios()
    near_family_ratios(
        ds=(1.9e-6, 5e-6, 2e-5, 5e-5), ratios=(1.2, 1.25, 1.32, 2.0, 2.5, 3.0, 5.0), scaled=False
    )
