"""Planner time bounds (issue 13): medians of plan_path and cusp_loop with the default step and margin.

plan_path: the paper's example plan, a start within 1e-7 of a cusp line (the issue's reproducer),
thin triangles (b = 1, d = 0.3, h = 1e-4 and 1e-6, every label pair in both aspects) and the
paper's manipulator scaled by 3000. cusp_loop (default radius, every cusp and start label of
the slice): the paper's slice rho1^2 = 4 (the path explorer's "new loop" is one of these), the
thin triangles b = 1, d = 0.3, h = 1e-3 and 1e-4, the paper's manipulator x 3000 (slice 4 k^2),
and slices just above a cusp's bifurcation value, rho1^2 = 4 r_cusp^2 (1 + eps) (a loop or a
ValueError, timed either way). Prints the median and the worst time of each case, the number of
samples of its plans (0 for a refusal), and how many calls were refused; the issue asks for a
plan within a second on ordinary inputs.

Run with `make bench`.
"""

from __future__ import annotations

import itertools
import statistics
import time

import numpy as np

from symmetric3rpr import Manipulator, plan_path
from symmetric3rpr.assembly_modes import start_with_label
from symmetric3rpr.example import goal_pose as example_goal
from symmetric3rpr.example_plan import example_start
from symmetric3rpr.loops import cusp_loop
from symmetric3rpr.singularities import arc_label, critical_r, cusp_angles


def timed(call, repeat=3):
    """Median and worst of ``repeat`` timings of ``call()``, and the result's length (0: a ValueError)."""
    times, n = [], 0
    for _ in range(repeat):
        t0 = time.perf_counter()
        try:
            n = len(call())
        except ValueError:
            n = 0
        times.append(time.perf_counter() - t0)
    return statistics.median(times), max(times), n


def loop_cases():
    """cusp_loop with its defaults: every cusp and label of a slice, per geometry."""
    paper = Manipulator(1.0, 0.0, 1.0)
    k = 3000.0
    big = Manipulator(k, 0.0, k)
    thin = [Manipulator(1.0, 0.3, h) for h in (1e-3, 1e-4)]
    slices = [
        ("cusp_loop: paper, rho1^2 = 4", paper, 4.0, (1, 2, 3)),
        *[
            (
                f"cusp_loop: thin h = {m.h:g}, rho1^2 = 1.5 beta3 + 0.5",
                m,
                1.5 * float(m.bifurcation_values()[2]) + 0.5,
                (1, 2, 3),
            )
            for m in thin
        ],
        ("cusp_loop: paper x 3000, rho1^2 = 4 k^2", big, 4.0 * k * k, (1, 2, 3)),
    ]
    beta = 4.0 * critical_r(paper, cusp_angles(paper)) ** 2
    for eps in (1e-2, 1e-4, 1e-6):
        slices.append((f"cusp_loop: paper, 4 r_cusp^2 (1 + {eps:g})", paper, None, (1, 3), eps))
    for name, m, c, cusps, *eps in slices:
        calls = []
        for cusp in cusps:
            level = c if c is not None else float(beta[cusp - 1]) * (1 + eps[0])
            psi_k = float(cusp_angles(m)[cusp - 1])
            for label in sorted({int(arc_label(m, psi_k + s * np.pi / 6)) for s in (1, -1)}):
                calls.append(
                    lambda m=m, level=level, cusp=cusp, label=label: cusp_loop(
                        m, level, cusp, start_label=label
                    )
                )
        yield name, calls


def cases():
    m = Manipulator(1.0, 0.0, 1.0)
    start, goal = example_start(m), example_goal()
    yield "paper example (default level)", [lambda: plan_path(m, start, goal)]
    near = [-0.26179938779914935, -0.17677659529663697, 0.4]
    far = [-1.308996938995747, -0.8838834764831844, -0.3]
    yield "start 1e-7 from a cusp line", [lambda: plan_path(m, near, far), lambda: plan_path(m, far, near)]
    for h in (1e-4, 1e-6):
        thin = Manipulator(1.0, 0.3, h)
        calls = []
        for asp, ls, lg in itertools.product((1, -1), range(4), range(4)):
            s, g = start_with_label(thin, asp, ls), start_with_label(thin, asp, lg, nu=9.0)
            calls.append(lambda thin=thin, s=s, g=g: plan_path(thin, s, g))
        yield f"thin triangle h = {h:g} (32 label pairs)", calls
    k = 3000.0
    big = Manipulator(k, 0.0, k)
    yield "paper example x 3000", [lambda: plan_path(big, start * [1, k, k], goal * [1, k, k])]


def main():
    print(f"{'case':52s} {'median s':>9s} {'worst s':>8s} {'samples':>8s} {'refused':>8s}")
    for name, calls in itertools.chain(cases(), loop_cases()):
        results = [timed(c) for c in calls]
        med = statistics.median(r[0] for r in results)
        worst = max(r[1] for r in results)
        n = int(np.max([r[2] for r in results]))
        refused = sum(r[2] == 0 for r in results)
        print(f"{name:52s} {med:9.3f} {worst:8.3f} {n:8d} {refused:5d}/{len(results)}")


if __name__ == "__main__":
    main()
