"""Planning within a stroke (issue 21): medians of reachable_modes, plan_path with limits and minimal_stroke.

The issue's bounds on this 2-core machine: reachable_modes <= 1 s, a plan with limits <= 2 s,
minimal_stroke <= 10 s, on the paper's example and on geometries nobody tuned the code to. Cases:
the paper's example at rho^2 = (4, 4, 4) (legs <= 2.2, <= 2.5, and 1.9 <= legs <= 2.5), and
random geometries of a fixed seed (b in [0.3, 3], d in [-2.5, 4], |h| in [0.05, 3], either sign)
with a joint point inside C (six solutions) and limits: tight (1e-3 above the joint point's
longest leg), loose (x 1.5), with rho_min > 0, and per leg. A plan with limits joins the first
two modes of an aspect that reachable_modes puts in one group; minimal_stroke joins the first
two modes of an aspect. Side by side in the same run: the unlimited plan_path between the same
poses (the baseline), and direct_kinematics at the joint point (what reachable_modes costs on top
of the solutions). Prints the median and the worst of each case over its calls, and the ratios.

The design chart (strokes.mode_change_chart, mode_change_stroke): the chart of the paper's slices
rho1^2 = 1 and 4 (161 x 161 grid), and, side by side on the same joint points (every 16th point
of the six-solution cell of rho1^2 = 1 on a 41 x 41 grid, where some changes need more than the
points' own legs), mode_change_stroke against its baseline:
least_stroke (bisection on same_component) on every pair of modes of one aspect, the least of
them per point.

Run with `make bench`.
"""

from __future__ import annotations

import statistics
import time

import numpy as np

from symmetric3rpr import Manipulator, minimal_stroke, mode_change_stroke, plan_path, reachable_modes
from symmetric3rpr.cells import slice_cells
from symmetric3rpr.strokes import least_stroke, mode_change_chart

GEOMETRIES = 8  # random geometries (seed 21)


def timed(call, repeat=3):
    """Median of ``repeat`` timings of ``call()``; None if it raised a ValueError."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        try:
            call()
        except ValueError:
            return None
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def random_cases(seed=21):
    """(name, m, rho_sq, limits) for random geometries with a joint point inside C."""
    rng = np.random.default_rng(seed)
    found = 0
    for _ in range(1000):
        if found == GEOMETRIES:
            return
        b, d, h = rng.uniform(0.3, 3.0), rng.uniform(-2.5, 4.0), rng.uniform(0.05, 3.0) * rng.choice([-1, 1])
        m = Manipulator(b, d, h)
        psi, g = rng.uniform(-np.pi / 2, np.pi / 2), rng.uniform(0.3, 1.5)
        c = m.characteristic_r(psi)[rng.integers(2)]
        r = m.critical_r(psi) + rng.uniform(0.2, 0.8) * (c - m.critical_r(psi))
        rho_sq = m.leg_lengths_squared(psi, r, g)
        if np.sum(~np.isnan(m.direct_kinematics(rho_sq)[:, 0])) != 6:
            continue
        found += 1
        legs = np.sqrt(rho_sq)
        top = float(legs.max())
        name = f"m = ({b:.2f}, {d:.2f}, {h:.2f})"
        yield f"{name}, tight", m, rho_sq, (0.0, top * 1.001)
        yield f"{name}, x 1.5", m, rho_sq, (0.0, top * 1.5)
        yield f"{name}, rho_min", m, rho_sq, (0.5 * float(legs.min()), top * 1.5)
        yield f"{name}, per leg", m, rho_sq, np.stack([0.5 * legs, legs * [1.2, 1.5, 2.0]], axis=-1)


def paper_cases():
    m = Manipulator(1.0, 0.0, 1.0)
    for limits in ((0.0, 2.2), (0.0, 2.5), (1.9, 2.5)):
        yield f"paper (4, 4, 4), limits {limits}", m, np.array([4.0, 4.0, 4.0]), limits


def pairs(m, rho_sq, groups):
    """The first two modes of an aspect in one group (for plan_path), and of an aspect (minimal_stroke)."""
    sols = m.direct_kinematics(rho_sq)
    sols = sols[~np.isnan(sols[:, 0])]
    joined = next(((sols[g[0]], sols[g[1]]) for g in groups if len(g) > 1), None)
    asp = np.sign(m.jacobian_determinant(sols[:, 0], sols[:, 1], sols[:, 2]))
    rows = np.flatnonzero(asp == asp[0])
    return joined, (sols[rows[0]], sols[rows[1]]) if len(rows) > 1 else None


def report(title, rows):
    print(f"\n{title}")
    print(f"  {'case':46s} {'median':>9s} {'baseline':>9s} {'ratio':>7s}")
    for name, t, base in rows:
        if t is None:
            print(f"  {name:46s} {'refused':>9s}")
            continue
        ratio = f"{t / base:7.1f}" if base else "      -"
        print(
            f"  {name:46s} {1e3 * t:7.1f}ms {1e3 * base:7.1f}ms {ratio}"
            if base
            else f"  {name:46s} {1e3 * t:7.1f}ms {'-':>9s} {ratio}"
        )
    times = [t for _, t, _ in rows if t is not None]
    if times:
        print(
            f"  median of the cases {1e3 * statistics.median(times):.1f} ms, worst {1e3 * max(times):.1f} ms"
        )


def baseline_stroke(m, rho_sq):
    """The least stroke of some change of assembly mode by least_stroke on every pair of one aspect."""
    sols = m.direct_kinematics(rho_sq)
    sols = sols[~np.isnan(sols[:, 0])]
    asp = np.sign(m.jacobian_determinant(sols[:, 0], sols[:, 1], sols[:, 2]))
    pairs = [(i, j) for i in range(len(sols)) for j in range(i) if asp[i] == asp[j]]
    return min(least_stroke(m, sols[i], sols[j])[0] for i, j in pairs)


def chart_report():
    m = Manipulator(1.0, 0.0, 1.0)
    print("\nthe design chart, paper's example (medians of 3)")
    for c in (1.0, 4.0):
        t = timed(lambda c=c: mode_change_chart(m, c, samples=161))
        cells = timed(lambda c=c: slice_cells(m, c))
        chart = mode_change_chart(m, c, samples=161)
        x, y = np.meshgrid(chart["rho2_sq"], chart["rho3_sq"])
        pts = np.stack([np.full_like(x, c), x, y], axis=-1)[chart["inside"]]
        alone = timed(lambda p=pts: mode_change_stroke(m, p))
        print(
            f"  mode_change_chart rho1^2 = {c:g}, 161 x 161 grid ({len(pts)} points in the cell): "
            f"{1e3 * t:.1f} ms, of which slice_cells {1e3 * cells:.1f} ms; "
            f"mode_change_stroke alone on those points {1e3 * alone:.1f} ms"
        )
    chart = mode_change_chart(m, 1.0, samples=41)
    x, y = np.meshgrid(chart["rho2_sq"], chart["rho3_sq"])
    pts = np.stack([np.full_like(x, 1.0), x, y], axis=-1)[chart["inside"]][::16]
    fast = timed(lambda: mode_change_stroke(m, pts))
    slow = timed(lambda: [baseline_stroke(m, p) for p in pts], repeat=1)
    ours, theirs = mode_change_stroke(m, pts), np.array([baseline_stroke(m, p) for p in pts])
    print(
        f"  {len(pts)} joint points: mode_change_stroke {1e3 * fast:.1f} ms, least_stroke on every pair "
        f"{1e3 * slow:.0f} ms: {slow / fast:.0f}x; largest relative difference {np.max(np.abs(ours / theirs - 1)):.1e} "
        f"(least_stroke's bracket is 5e-4); {int(np.sum(ours > np.sqrt(pts.max(axis=1))))} need more than their legs"
    )


def main():
    rm_rows, plan_rows, stroke_rows = [], [], []
    for name, m, rho_sq, limits in [*paper_cases(), *random_cases()]:
        rm_rows.append(
            (
                name,
                timed(lambda m=m, x=rho_sq, lim=limits: reachable_modes(m, x, lim)),
                timed(lambda m=m, x=rho_sq: m.direct_kinematics(x)),
            )
        )
        groups = reachable_modes(m, rho_sq, limits)
        joined, same_aspect = pairs(m, rho_sq, groups)
        if joined is not None:
            s, g = joined
            plan_rows.append(
                (
                    name,
                    timed(lambda m=m, s=s, g=g, lim=limits: plan_path(m, s, g, limits=lim)),
                    timed(lambda m=m, s=s, g=g: plan_path(m, s, g)),
                )
            )
        if same_aspect is not None and (name.endswith("tight") or name.startswith("paper")):
            s, g = same_aspect
            rho_min = float(np.min(np.asarray(limits)[..., 0]))
            stroke_rows.append(
                (
                    name,
                    timed(lambda m=m, s=s, g=g, lo=rho_min: minimal_stroke(m, s, g, rho_min=lo), repeat=1),
                    None,
                )
            )
    report("reachable_modes (baseline: direct_kinematics at the joint point); issue's bound 1 s", rm_rows)
    report("plan_path with limits (baseline: plan_path without limits); issue's bound 2 s", plan_rows)
    report("minimal_stroke (one call each); issue's bound 10 s", stroke_rows)
    chart_report()


if __name__ == "__main__":
    main()
