"""Direct kinematics: the vectorised closed-form solver against a per-point numpy.roots solver.

Both solve the same 200,000 joint points of the paper's example manipulator (b = 1, d = 0, h = 1)
by the paper's method: the cubic (9) in t = tan(psi), r from (10), g from (4). The baseline
loops over the points in Python and calls numpy.roots on (9) for each. Both run in this one
process, interleaved, and the script prints the median of each and their ratio.

Run with `make bench`.
"""

from __future__ import annotations

import os
import platform
import statistics
import time

import numpy as np

from _joint_points import example_joint_points

N_POINTS = 200_000


def baseline(m, rho_sq):
    """Per-point numpy.roots of (9), then (10) and (4); returns the number of real poses found."""
    b, d, h = m.b, m.d, m.h
    found = 0
    for rho1, rho2, rho3 in rho_sq:
        d2, d3 = (rho2 - rho1) / 4, (rho3 - rho1) / 4
        roots = np.roots(
            [
                d2 * h,
                b * h * h - b * d3 + d2 * d,
                2 * b * d * h - b * b * h + d2 * h,
                -b * d3 + d2 * d + b * d * d - b * b * d,
            ]
        )
        for t in roots[np.abs(roots.imag) < 1e-9].real:
            c = np.cos(np.arctan(t))
            r = 0.5 * (b * c - d2 / (b * c))
            g2 = rho1 / 4 - r * r
            if g2 >= 0:
                g = np.sqrt(g2)
                found += 2 if g > 0 else 1
                _ = (np.arctan(t), r, g), (np.arctan(t), r, -g)
    return found


def main():
    m, rho_sq = example_joint_points(N_POINTS)

    m.direct_kinematics(rho_sq[:1000])  # warm-up (first-call imports and allocations)
    fast_times, slow_times = [], []
    for rep in range(3):
        for _ in range(5):
            t0 = time.perf_counter()
            sols = m.direct_kinematics(rho_sq)
            fast_times.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        found = baseline(m, rho_sq)
        slow_times.append(time.perf_counter() - t0)
        print(f"  round {rep + 1}: baseline {slow_times[-1]:.2f} s, vectorised {fast_times[-1] * 1e3:.1f} ms")

    ours = int(np.sum(~np.isnan(sols[..., 0])))
    fast = statistics.median(fast_times)
    slow = statistics.median(slow_times)
    print(
        f"machine: {platform.machine()}, {os.cpu_count()} cores, {platform.processor() or platform.platform()}"
    )
    print(f"python {platform.python_version()}, numpy {np.__version__}")
    print(f"direct kinematics of {N_POINTS:,} joint points (paper's example b=1, d=0, h=1):")
    print(
        f"  per-point numpy.roots baseline: median {slow:.2f} s over {len(slow_times)} runs"
        f" ({slow / N_POINTS * 1e6:.1f} us per point), {found:,} poses"
    )
    print(
        f"  vectorised Manipulator.direct_kinematics: median {fast * 1e3:.1f} ms over {len(fast_times)} runs,"
        f" {ours:,} poses"
    )
    print(f"  speed-up (ratio of medians): {slow / fast:.0f}x")
    if abs(ours - found) > 1e-3 * found:
        raise SystemExit(f"the two solvers disagree on the number of poses: {ours} vs {found}")


if __name__ == "__main__":
    main()
