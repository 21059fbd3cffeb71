"""The path explorer's computations (issue 21's 150 ms budget), interleaved with a baseline src tree.

What one update of the path explorer (symmetric3rpr.widgets.path) computes before it draws, on the
paper's example, over the values bench_widgets.py sweeps:

* "stroke: new plan": ``same_component`` then ``plan_path(m, start, goal, limits=(0, rho_max))``,
  start label 3, the paper's goal, rho_max from 2.35 to 7.0;
* "stroke: no path": ``same_component`` (false), then ``least_stroke`` (the explorer's message),
  start label 1, limits (1.0, rho_max), rho_max from 2.35 to 2.45;
* "stroke: re-planning": ``same_component`` and ``plan_path`` with limits (0, 2.5), every start label
  and goals over the goal sliders' psi and r;
* "re-planning": ``plan_path`` without limits, the same starts and goals;
* "new loop": ``cusp_loop`` and ``loop_solutions``, slices rho1^2 = 0.5 .. 10 and cusps 1, 2, 3,
  start label 1 (a refusal is timed too).

With ``PLANS_BASELINE`` set to a src directory (for example an older checkout's ``src``), that
tree's package is loaded beside this one and each call is timed with both, in turn (the order
alternating), under the same load: CPU medians and 95th percentiles (``time.process_time``) and
their ratios (this tree over the baseline); the machine's speed drifts, so the comparison is only
fair interleaved. The results are compared too: the plans' poses and joint points must be the same
floats (``same floats: yes``). Without it, this tree's times alone.

Run with `PLANS_BASELINE=/path/to/src .venv/bin/python benchmarks/bench_explorer_plans.py [rounds]`.
"""

from __future__ import annotations

import os
import sys
import time

import numpy as np

import symmetric3rpr
from _baseline import load_baseline

DEG = np.pi / 180.0


def _load(path):
    """The package of the src directory ``path`` as ``baseline_symmetric3rpr``."""
    return load_baseline(path, "strokes", "loops", "assembly_modes", "example")


def _poses(pkg, label, goals, limits):
    """(start, goal, limits) of the explorer: the start of ``label`` in the goal's aspect."""
    m = pkg.Manipulator(1.0, 0.0, 1.0)
    out = []
    for goal in goals:
        goal = np.asarray(goal, dtype=float)
        asp = pkg.singularities.aspect(m, *goal)
        out.append((pkg.assembly_modes.start_with_label(m, asp, label), goal, limits))
    return m, out


def cases(pkg):
    """(name, [call() -> result]) for the package ``pkg``."""
    goal = pkg.example.goal_pose()
    m = pkg.Manipulator(1.0, 0.0, 1.0)
    strokes, loops = pkg.strokes, pkg.loops

    def stroke_plan(s, g, lim):
        if not strokes.same_component(m, s, g, strokes.stroke_limits(lim)):
            return None
        return pkg.plan_path(m, s, g, limits=lim)

    def no_path(s, g, lim):
        joined = strokes.same_component(m, s, g, strokes.stroke_limits(lim))
        return joined, strokes.least_stroke(m, s, g, lim[0])

    def loop(c, cusp):
        try:
            found = loops.cusp_loop(m, c, cusp, start_label=1)
        except ValueError as exc:
            return str(exc)
        return found, loops.loop_solutions(found)

    goals = [(psi * DEG, r, 0.4) for psi in np.linspace(-60.0, 80.0, 8) for r in (0.6, 1.1)]
    goals = [g for g in goals if abs(pkg.singularities.critical_r(m, g[0]) - g[1]) > 0.1]
    _, new_plan = _poses(pkg, 3, [goal], None)
    s3, g3 = new_plan[0][:2]
    _, no = _poses(pkg, 1, [goal], None)
    s1, g1 = no[0][:2]
    sweeps = [(label, _poses(pkg, label, goals, None)[1]) for label in range(4)]
    yield (
        "stroke: new plan",
        [lambda t=t: stroke_plan(s3, g3, (0.0, float(t))) for t in np.linspace(2.35, 7.0, 24)],
    )
    yield (
        "stroke: no path",
        [lambda t=t: no_path(s1, g1, (1.0, float(t))) for t in np.linspace(2.35, 2.45, 12)],
    )
    yield (
        "stroke: re-planning",
        [
            lambda s=s, g=g: _refused(lambda: stroke_plan(s, g, (0.0, 2.5)))
            for _, calls in sweeps
            for s, g, _ in calls
        ],
    )
    yield (
        "re-planning",
        [lambda s=s, g=g: _refused(lambda: pkg.plan_path(m, s, g)) for _, c in sweeps for s, g, _ in c],
    )
    yield (
        "new loop",
        [lambda c=c, k=k: loop(float(c), k) for c in np.linspace(0.5, 10.0, 12) for k in (1, 2, 3)],
    )


def _refused(call):
    try:
        return call()
    except ValueError as exc:
        return str(exc)


def _floats(result):
    """The arrays of a result that must agree bit for bit (poses, joint points), as bytes."""
    if result is None or isinstance(result, (str, bool, float)):
        return [repr(result)]
    if isinstance(result, tuple):
        return [b for part in result for b in _floats(part)]
    out = []
    for name in ("poses", "rho_sq", "min_abs_det", "solutions"):
        value = getattr(result, name, None)
        if value is not None:
            out.append(np.asarray(value).tobytes())
    return out or [repr(result)]


def _row(name, ours, theirs=None):
    ours = np.array(ours)
    text = f"{name:22s} n={len(ours):3d}  CPU median {1e3 * np.median(ours):7.1f} ms  p95 {1e3 * np.percentile(ours, 95):7.1f} ms"
    if theirs is not None:
        theirs = np.array(theirs)
        text += (
            f"  | baseline median {1e3 * np.median(theirs):7.1f} ms  p95 {1e3 * np.percentile(theirs, 95):7.1f} ms"
            f"  | ratio median {np.median(ours) / np.median(theirs):5.2f}  p95 "
            f"{np.percentile(ours, 95) / np.percentile(theirs, 95):5.2f}"
        )
    print(text)


def main(rounds=2):
    path = os.environ.get("PLANS_BASELINE")
    base = _load(path) if path else None
    mine = list(cases(symmetric3rpr))
    theirs = list(cases(base)) if base else [(name, [None] * len(calls)) for name, calls in mine]
    print(f"load average {os.getloadavg()[0]:.2f}; baseline {path or '(none)'}; {rounds} rounds")
    same = True
    for (name, calls), (_, base_calls) in zip(mine, theirs, strict=True):
        ours, old = [], []
        for k in range(rounds):
            for i, (call, base_call) in enumerate(zip(calls, base_calls, strict=True)):
                pair = (
                    [(call, ours), (base_call, old)] if (i + k) % 2 == 0 else [(base_call, old), (call, ours)]
                )
                results = []
                for f, times in pair:
                    if f is None:
                        continue
                    t0 = time.process_time()
                    results.append(f())
                    times.append(time.process_time() - t0)
                if len(results) == 2 and k == 0:
                    same &= _floats(results[0]) == _floats(results[1])
        _row(name, ours, old if base else None)
    if base:
        print(
            f"same floats (poses, joint points, min |det J|, loop solutions) as the baseline: {'yes' if same else 'NO'}"
        )


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 2)
