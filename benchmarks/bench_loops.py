"""cusp_loop on the path explorer's "new loop" updates (issue 21), side by side with the two steps
every loop needs whatever its radius search: the continuation along its waypoints and the
verification of its segments.

Cases: the paper's example, the explorer's slices rho1^2 = 0.5 .. 10 (20, as its slider spans) and
cusps 1, 2, 3, start label 1 (the explorer's default; label 1 has no loop about cusp 3, a refusal
timed apart). For each loop, in the same run and interleaved: cusp_loop itself, then
``continue_poses`` along the loop's waypoints from its start as cusp_loop calls it (slice, step,
scale, ``carry_step``) and ``verify_segments`` on the loop it returned, the baseline (what is left
when the search of the radius, the frames and the checks cost nothing). CPU times
(``time.process_time``), medians and 95th percentiles over the loops, and the ratios. An update of
the explorer must fit in 150 ms at the 95th percentile, drawing included (bench_widgets.py).

Run with `make bench`.
"""

from __future__ import annotations

import sys
import time

import numpy as np

from symmetric3rpr import Manipulator
from symmetric3rpr.continuation import continue_poses
from symmetric3rpr.loops import cusp_loop
from symmetric3rpr.segments import verify_segments

SLICES = np.linspace(0.5, 10.0, 20)
CUSPS = (1, 2, 3)
LABEL = 1


def cpu(call):
    """CPU seconds of ``call()`` and its result (None for a ValueError)."""
    t0 = time.process_time()
    try:
        out = call()
    except ValueError:
        out = None
    return time.process_time() - t0, out


def baseline(m, loop):
    """The continuation along the loop's waypoints (as cusp_loop runs it) and the segments' check."""
    continue_poses(
        m,
        loop.waypoints,
        float(loop.start[0]),
        float(loop.start[1]),
        loop.max_step,
        loop.scale,
        rho1_sq=float(loop.rho_sq[0, 0]),
        carry_step=True,
    )
    return verify_segments(m, loop.rho_sq, loop.poses, scale=loop.scale)


def main(repeat=2):
    m = Manipulator(1.0, 0.0, 1.0)
    cusp_loop(m, 4.0, 1, start_label=LABEL)  # warm up
    loops, base, refused = [], [], []
    for _ in range(repeat):
        for c in SLICES:
            for cusp in CUSPS:
                spent, loop = cpu(lambda c=c, cusp=cusp: cusp_loop(m, float(c), cusp, start_label=LABEL))
                if loop is None:
                    refused.append(spent)
                    continue
                loops.append(spent)
                spent, check = cpu(lambda loop=loop: baseline(m, loop))
                if check is None or not check.all_ok:
                    raise RuntimeError(f"the loop of slice {c:g}, cusp {cusp} fails its verification")
                base.append(spent)
    loops, base = 1e3 * np.array(loops), 1e3 * np.array(base)
    print(f"bench_loops: cusp_loop on the path explorer's new-loop cases, {repeat} sweeps, CPU ms")
    print(f"{'':44s} {'n':>4s} {'median':>8s} {'p95':>8s}")
    for name, t in (
        ("cusp_loop (a loop)", loops),
        ("baseline: continuation + verify_segments", base),
    ):
        print(f"{name:44s} {len(t):4d} {np.median(t):8.1f} {np.percentile(t, 95):8.1f}")
    if refused:
        r = 1e3 * np.array(refused)
        print(
            f"{'cusp_loop (a refusal: label 1, cusp 3)':44s} {len(r):4d} {np.median(r):8.1f} {np.percentile(r, 95):8.1f}"
        )
    print(
        f"cusp_loop / baseline: median {np.median(loops) / np.median(base):.2f}, "
        f"p95 {np.percentile(loops, 95) / np.percentile(base, 95):.2f} "
        "(the rest: the slice's geometry, the radius search, the frames and the checks)"
    )
    return True


if __name__ == "__main__":
    sys.exit(0 if main(*(int(a) for a in sys.argv[1:2])) else 1)
