"""Interactive explorers: the time of one update, as a reader moving a control would see it.

For each explorer of the package `symmetric3rpr.widgets` (one module each), drive N updates over the whole range of each of
its controls (a sweep per control, the others at their defaults) with matplotlib's Agg backend,
and time each `explorer.update()` with `time.perf_counter`: the computation, the redraw of the
figure and its PNG encoding (the bytes the Image widget displays). Widget-to-browser transport is
not included. Prints the median and the 95th percentile of the wall time (and of this process's CPU
time, which is what the update costs without the load of other processes) per explorer and whether the 95th
percentile is under the 150 ms budget. For the path explorer, frame updates (the play control)
and re-planning updates (a start or goal control) are reported separately, and so are those of
its mode "loop around a cusp" (frames, and a new loop: slice level or cusp). The path explorer keeps
the plans and loops it computed (by start, goal and stroke; by slice, cusp and label): its re-planning
and new-loop rows are measured cold (the kept plans and loops forgotten before each update, as a
first visit is) and, for comparison, warm (the same sweep again, every plan and loop kept). Its stroke control (issue 21: "limit the stroke", rho min, rho max) has rows
of its own, cold: the whole range of each stroke control and the toggle (most of rho min's range
refuses the start's or the goal's legs: a message, no plan); new plans only (rho max from the
goal's longest leg up); no path (start label 1, legs >= 1, rho max below the least stroke: the
message with strokes.least_stroke's number; and, not cold, a new rho max each time with rho min
kept: the least stroke is kept by start, goal and rho min); re-planning with the stroke on (start and goal
controls); and warm.

The explorers draw with widgets._base.TextCachingCanvas (the glyphs of the strings drawn are kept);
the last rows compare it with matplotlib's own Agg canvas, on two explorers updated in turn.

The verdict at the end says whether every row printed is under the budget, by wall and by CPU 95th
percentile, and names the rows over it (the cells in every update and at rest included; the
baseline rows of Agg's own text, not the package's drawing, are left out).

With WIDGETS_BASELINE set to another checkout's src directory, the path explorer's cold updates
are also timed against that version's, update by update in turn (ratios of CPU medians and 95th
percentiles; these rows are left out of the verdict).

Run with `make bench` or `.venv/bin/python benchmarks/bench_widgets.py [N] [--strict]` (with
--strict the exit status is 1 if a row's wall p95 misses the budget).
"""

from __future__ import annotations

import io
import os
import platform
import sys
import time

import ipywidgets
import matplotlib
import numpy as np

matplotlib.use("Agg")

from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402

from _baseline import load_baseline  # noqa: E402
from symmetric3rpr import widgets  # noqa: E402

LOOP_MODE = "loop around a cusp"

BUDGET = 0.150  # seconds, at the 95th percentile


def _values(control, per):
    """``per`` values spread over the range of a control (its options, both states of a toggle)."""
    if isinstance(control, ipywidgets.Checkbox):
        return ([not control.value, control.value] * per)[:per]
    if hasattr(control, "options"):
        values = (
            [v for _, v in control.options]
            if isinstance(control.options[0], tuple)
            else list(control.options)
        )
        return (values * per)[:per]
    values = np.linspace(control.min, control.max, per)
    if isinstance(control.value, int):
        values = np.round(values).astype(int)
    return values


def sweep(explorer, names, n, cold=False, values=None):
    """Wall and CPU times of ``n`` updates spread over the ranges of the controls ``names``.

    ``values`` maps a control to the values to sweep instead of its range; with ``cold`` the
    explorer's kept plans are forgotten before each update (``forget_plans``). ``explorer`` may be
    a list of explorers: each value is then given to each in turn (interleaved, under the same
    load), and the times are one pair of arrays per explorer.
    """
    explorers = explorer if isinstance(explorer, list) else [explorer]
    times, cpu = [[] for _ in explorers], [[] for _ in explorers]
    per = max(2, n // len(names))
    for name in names:
        chosen = (values or {}).get(name)
        first = explorers[0].controls[name]
        starts = [e.controls[name].value for e in explorers]
        for value in _values(first, per) if chosen is None else np.linspace(*chosen, per):
            value = value.item() if hasattr(value, "item") else value
            for k, e in enumerate(explorers):
                cpu[k].append(_one_update(e, name, value, cold))
                times[k].append(e.last_update_seconds)
        for e, start in zip(explorers, starts, strict=True):
            e.controls[name].value = start
    out = [(np.array(t), np.array(c)) for t, c in zip(times, cpu, strict=True)]
    return out if isinstance(explorer, list) else out[0]


def _one_update(explorer, name, value, cold):
    """The CPU time of one update of ``explorer`` with its control ``name`` set to ``value``."""
    control = explorer.controls[name]
    if cold:
        explorer.forget_plans()
    c0 = time.process_time()
    if control.value == value:
        explorer.update()
    else:
        control.value = value  # the observer calls update(), as a slider does
    spent = time.process_time() - c0
    if explorer.error is not None:
        raise RuntimeError(f"{type(explorer).__name__} {name}={value}: {explorer.error!r}")
    return spent


ROWS = []  # (name, wall p95, CPU p95) of every row reported: the verdict at the end is taken from them


def report(name, times, cpu, counted=True):
    """Print a row; ``counted=False`` for a baseline row (not the package's code), left out of the verdict."""
    median, p95 = np.median(times), np.percentile(times, 95)
    cpu_p95 = np.percentile(cpu, 95)
    verdict = "under" if p95 < BUDGET else "OVER"
    print(
        f"{name:36s} n={len(times):3d}  wall median {1e3 * median:6.1f} ms  p95 {1e3 * p95:6.1f} ms  "
        f"{verdict} {1e3 * BUDGET:.0f} ms  | CPU median {1e3 * np.median(cpu):6.1f} ms  "
        f"p95 {1e3 * cpu_p95:6.1f} ms{'' if cpu_p95 < BUDGET else '  CPU OVER'}"
    )
    if counted:
        ROWS.append((name, float(p95), float(cpu_p95)))
    return p95 < BUDGET


def verdict():
    """Print whether every row reported is within the budget, by wall and by CPU p95, naming those
    over it; True if every row's wall p95 is under the budget."""
    for kind, k in (("wall", 1), ("CPU", 2)):
        over = [f"{row[0]} ({1e3 * row[k]:.0f} ms)" for row in ROWS if not row[k] < BUDGET]
        print(
            f"every row under the {1e3 * BUDGET:.0f} ms budget ({kind} p95): "
            + ("yes" if not over else f"no, {len(over)} of {len(ROWS)} over: " + "; ".join(over))
        )
    return all(row[1] < BUDGET for row in ROWS)


def main(n=60):
    print(f"load average: {os.getloadavg()[0]:.2f}")
    print(
        f"bench_widgets: {platform.python_version()}, matplotlib {matplotlib.__version__}, "
        f"{os.cpu_count()} CPUs, backend {matplotlib.get_backend()}, {n} updates per explorer"
    )
    ok = True
    path = widgets.PathExplorer()
    loop = widgets.PathExplorer(mode="loop around a cusp", start_label=1)
    stroke = widgets.PathExplorer(limits=(0.0, 2.5))
    no_path = widgets.PathExplorer(start_label=1, limits=(1.0, 2.4))
    stroke_names = ["limit_stroke", "rho_min", "rho_max"]
    old = [name for name in path.planning_controls() if name not in stroke_names]
    longest = 2.35  # above the longest leg of the paper's start (label 3) and goal, 2.341
    cases = [
        ("deltoid (b, d, h)", widgets.DeltoidExplorer(), ["b", "d", "h"]),
        ("slice (rho1^2, nu)", widgets.SliceExplorer(), ["rho1_sq", "nu"]),
        ("assembly_mode (psi, r, g)", widgets.AssemblyModeExplorer(), ["psi", "r", "g"]),
        ("path: frames (play)", path, ["frame"]),
        ("path: re-planning (cold)", path, old, {"cold": True}),
        ("path: re-planning (warm)", path, old, {}),
        ("path stroke: frames (play)", stroke, ["frame"]),
        ("path stroke: new stroke (cold)", stroke, stroke_names, {"cold": True}),
        (
            "path stroke: new plan (cold)",
            stroke,
            ["rho_max"],
            {"cold": True, "values": {"rho_max": (longest, 7.0)}},
        ),
        (
            "path stroke: no path (cold)",
            no_path,
            ["rho_max"],
            {"cold": True, "values": {"rho_max": (2.35, 2.45)}},
        ),
        # a new rho max each time, rho min kept: the least stroke (not a function of rho max) is kept, the plans are new
        ("path stroke: no path, new rho max", no_path, ["rho_max"], {"values": {"rho_max": (2.36, 2.44)}}),
        ("path stroke: re-planning (cold)", stroke, old, {"cold": True}),
        ("path stroke: new stroke (warm)", stroke, stroke_names, {}),
        ("path loop: frames (play)", loop, ["frame"]),
        ("path loop: new loop (cold)", loop, ["rho1_sq", "cusp"], {"cold": True}),
        ("path loop: new loop (warm)", loop, ["rho1_sq", "cusp"], {}),
    ]
    for name, explorer, names, *options in cases:
        options = options[0] if options else {}
        if name.endswith("(warm)"):
            sweep(explorer, names, n)  # the same sweep once before: every plan of it is kept
        else:
            sweep(explorer, names, 4)  # warm up caches and fonts
        ok &= report(name, *sweep(explorer, names, n, **options))
    ok &= slice_shading(n)
    ok &= compare_text(n, old, stroke_names)
    compare_drawing(n)
    against_baseline(n, old, stroke_names)
    print(
        f"load average at the end: {os.getloadavg()[0]:.2f} (wall times include other processes' load; "
        "CPU time is this process's)"
    )
    return ok


def slice_shading(n=60):
    """The slice explorer with "shade cells" on, cold: every update a first visit to its levels.

    Before each update the kept cells are forgotten (``forget_cells``), so that both panels
    compute theirs, as the first drawing of a level (or a player's frame, which moves both
    levels) does; ``n`` updates, half over the range of rho1_sq, half over that of nu. Rows: the
    cells in every update (``cells_at_rest=False``, what a script or a player gets); the first
    drawing of a live kernel (``cells_at_rest=True``: a raster of solution counts where the
    cells are not kept); and the cells once the controls rest (``settle()`` after that first
    drawing: both panels' cells and the redraw); and, for comparison, the explorer not shaded.
    Runs with an older tree too (PYTHONPATH), which has no first drawing.
    """
    ok = True
    rows = [("slice, not shaded (for comparison)", {"shade_cells": False})]
    if "cells_at_rest" in widgets.SliceExplorer.__init__.__code__.co_varnames:
        rows.append(("slice, cells shaded (cold)", {"cells_at_rest": False}))
        rows.append(("slice, cells shaded: first drawing", {"cells_at_rest": True}))
    else:
        rows.append(("slice, cells shaded (cold)", {}))
    for name, options in rows:
        explorer = widgets.SliceExplorer(**{"shade_cells": True, **options})
        forget = getattr(explorer, "forget_cells", explorer._cells.clear)  # an older tree: its dict
        times, cpu, rest, rest_cpu = [], [], [], []
        for control in ("rho1_sq", "nu"):
            start = explorer.controls[control].value
            values = _values(explorer.controls[control], max(2, n // 2))
            for value in [values[1], values[-2], *values]:  # two to warm up, then the sweep
                forget()
                c0 = time.process_time()
                explorer.controls[control].value = float(value)
                cpu.append(time.process_time() - c0)
                times.append(explorer.last_update_seconds)
                if explorer.error is not None:
                    raise RuntimeError(f"{name} {control}={value}: {explorer.error!r}")
                if options.get("cells_at_rest"):
                    c0, t0 = time.process_time(), time.perf_counter()
                    explorer.settle()
                    rest_cpu.append(time.process_time() - c0)
                    rest.append(time.perf_counter() - t0)
            del times[-len(values) - 2 : -len(values)], cpu[-len(values) - 2 : -len(values)]
            if rest:
                del rest[-len(values) - 2 : -len(values)], rest_cpu[-len(values) - 2 : -len(values)]
            explorer.controls[control].value = start
        ok &= report(name, np.array(times), np.array(cpu))
        if rest:
            ok &= report("slice, cells shaded: at rest", np.array(rest), np.array(rest_cpu))
    return ok


def compare_text(n, old, stroke_names):
    """The explorers' kept text (widgets._base.TextCachingCanvas) against Agg's own text drawing.

    Two path explorers built alike, the baseline given matplotlib's FigureCanvasAgg (every string
    laid out and rendered at each draw); each value of a sweep goes to one then the other (the
    same load for both), cold (kept plans forgotten). Prints both rows and the ratios of the CPU
    medians and 95th percentiles.
    """
    print("kept text against Agg's own text (the baseline), interleaved update by update, cold:")
    ok = True
    cases = [
        ("path: re-planning", lambda: widgets.PathExplorer(), old),
        ("path stroke: new stroke", lambda: widgets.PathExplorer(limits=(0.0, 2.5)), stroke_names),
        (
            "path loop: new loop",
            lambda: widgets.PathExplorer(mode=LOOP_MODE, start_label=1),
            ["rho1_sq", "cusp"],
        ),
        ("deltoid", lambda: widgets.DeltoidExplorer(), ["b", "d", "h"]),
    ]
    for name, make, names in cases:
        base, new = make(), make()
        FigureCanvasAgg(base.figure)  # the baseline: Agg draws every string itself
        cold = hasattr(new, "forget_plans")
        sweep([base, new], names, 4)
        (tb, cb), (tn, cn) = sweep([base, new], names, n, cold=cold)
        report(f"{name}, Agg text", tb, cb, counted=False)
        ok &= report(f"{name}, kept text", tn, cn)
        print(
            f"{'':36s} CPU ratio Agg / kept: median {np.median(cb) / np.median(cn):.2f}x, "
            f"p95 {np.percentile(cb, 95) / np.percentile(cn, 95):.2f}x"
        )
    return ok


def _baseline_widgets():
    """The widgets of the package under WIDGETS_BASELINE (a src directory, e.g. an older checkout's),
    loaded as ``baseline_symmetric3rpr``; None if the variable is not set."""
    path = os.environ.get("WIDGETS_BASELINE")
    if not path:
        return None
    return load_baseline(path, "widgets").widgets


def against_baseline(n, old, stroke_names):
    """The path explorer's cold updates, this version against the baseline's (WIDGETS_BASELINE),
    update by update in turn (the same load for both); rows left out of the verdict."""
    base = _baseline_widgets()
    if base is None:
        return
    print(f"this version against the baseline under {os.environ['WIDGETS_BASELINE']}, interleaved, cold:")
    longest = 2.35
    cases = [
        ("path: re-planning", {}, old, None),
        ("path stroke: new stroke", {"limits": (0.0, 2.5)}, stroke_names, None),
        ("path stroke: new plan", {"limits": (0.0, 2.5)}, ["rho_max"], {"rho_max": (longest, 7.0)}),
        ("path stroke: re-planning", {"limits": (0.0, 2.5)}, old, None),
        ("path loop: new loop", {"mode": LOOP_MODE, "start_label": 1}, ["rho1_sq", "cusp"], None),
        ("path: frames (play)", {}, ["frame"], None),
    ]
    for name, options, names, values in cases:
        explorers = [base.PathExplorer(**options), widgets.PathExplorer(**options)]
        cold = names != ["frame"]
        sweep(explorers, names, 4, values=values)
        (tb, cb), (tn, cn) = sweep(explorers, names, n, cold=cold, values=values)
        report(f"{name}, baseline", tb, cb, counted=False)
        report(f"{name}, this version", tn, cn, counted=False)
        print(
            f"{'':36s} CPU ratio baseline / this: median {np.median(cb) / np.median(cn):.2f}x, "
            f"p95 {np.percentile(cb, 95) / np.percentile(cn, 95):.2f}x"
        )


def _pillow_png(rgba):
    """The baseline PNG: Pillow's encoder at its fastest level, on the three channels (what the
    path explorer used before widgets._base.encode_png)."""
    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(np.asarray(rgba)[..., :3]).save(buffer, format="png", compress_level=1)
    return buffer.getvalue()


def compare_drawing(n):
    """Two parts of a redraw against their baselines, interleaved (the same load for both).

    "PNG of a frame": widgets._base.encode_png against Pillow's encoder (_pillow_png) on the path
    explorer's figure at ``n`` frames of its plan. "draw, labels placed": a full draw of the path
    explorer's figure (its three panels) with the axis labels placed by
    widgets._base.place_axis_labels against matplotlib's own placement (which computes the tick
    labels' boxes at each draw). Prints the CPU medians and their ratio.
    """
    from PIL import Image

    explorer = widgets.PathExplorer()
    canvas = explorer.figure.canvas
    frames = np.linspace(0, explorer.controls["frame"].max, n).round().astype(int)
    mine, baseline, sizes = [], [], []
    for frame in frames:
        explorer.controls["frame"].value = int(frame)
        rgba = canvas.buffer_rgba()
        c0 = time.process_time()
        ours = widgets._base.encode_png(rgba)
        c1 = time.process_time()
        theirs = _pillow_png(rgba)
        c2 = time.process_time()
        mine.append(c1 - c0)
        baseline.append(c2 - c1)
        sizes.append((len(ours), len(theirs)))
    same = np.array_equal(np.asarray(Image.open(io.BytesIO(ours))), np.asarray(rgba)[..., :3])
    size_ratio = np.median([a / b for a, b in sizes])
    _ratio_row(
        "PNG of a frame", baseline, mine, f"same pixels: {same}; bytes ours / Pillow's {size_ratio:.2f}"
    )
    mine, baseline = [], []
    for _ in range(n):
        for ax in explorer.figure.axes:  # matplotlib's own placement, at the draw
            for axis in (ax.xaxis, ax.yaxis):
                axis._autolabelpos = True
        c0 = time.process_time()
        canvas.draw()
        c1 = time.process_time()
        explorer._place_labels()
        canvas.draw()
        c2 = time.process_time()
        baseline.append(c1 - c0)
        mine.append(c2 - c1)
    _ratio_row("draw, labels placed", baseline, mine, "a full draw of the path explorer's figure")
    explorer._place_labels()
    axes = [axis for ax in explorer.figure.axes for axis in (ax.xaxis, ax.yaxis)]
    mine, baseline = [], []
    for _ in range(n):
        for axis in axes:  # matplotlib's own Axis.draw
            axis.__dict__.pop("draw", None)
        c0 = time.process_time()
        canvas.draw()
        c1 = time.process_time()
        for axis in axes:
            widgets._base.quick_axis_draw(axis)
        canvas.draw()
        c2 = time.process_time()
        baseline.append(c1 - c0)
        mine.append(c2 - c1)
    _ratio_row(
        "draw, quick axes", baseline, mine, "a full draw, labels placed, against matplotlib's Axis.draw"
    )
    _new_strings(n)


def _new_strings(n):
    """A string not drawn before (a title of a new plan), its glyphs kept from other strings
    (widgets._base._GLYPHS) against none kept (every glyph rendered, as before)."""
    renderer = widgets._base.TextCachingRenderer(400, 100, 72)
    gc = renderer.new_gc()
    props = [
        matplotlib.font_manager.FontProperties(size=size) for size in (10, 9)
    ]  # as the path explorer's titles
    kept = widgets._base.GLYPH_CACHE_SIZE
    mine, baseline = [], []
    try:
        for k in range(n):
            for size, times in ((0, baseline), (kept, mine)):
                widgets._base.GLYPH_CACHE_SIZE = size
                c0 = time.process_time()
                for prop in props:
                    text = f"sample 1/{1000 + 2 * k + (size > 0)}: label 3, to the middle of the stroke"
                    renderer.draw_text(gc, 10.0, 50.0, text, prop, 0.0)
                times.append(time.process_time() - c0)
    finally:
        widgets._base.GLYPH_CACHE_SIZE = kept
    _ratio_row(
        "new strings, glyphs kept", baseline, mine, "two of 50 characters, at 10 and 9 points, no new glyph"
    )


def _ratio_row(name, baseline, mine, note):
    """Print the CPU medians of a comparison and their ratio."""
    b, m = np.median(baseline), np.median(mine)
    print(
        f"{name:36s} n={len(mine):3d}  CPU median {1e3 * m:6.2f} ms against {1e3 * b:6.2f} ms (baseline): "
        f"{b / m:.2f}x; {note}"
    )


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a not in ("--strict", "--slices")]
    count = int(args[0]) if args else 60
    if "--slices" in sys.argv:  # the slice explorer's shading only
        print(f"load average: {os.getloadavg()[0]:.2f}")
        ok = slice_shading(count)
        print(f"load average at the end: {os.getloadavg()[0]:.2f}")
    else:
        main(count)
    ok = verdict()
    # Wall times depend on the machine's load: only --strict turns a miss into a failure.
    sys.exit(0 if ok or "--strict" not in sys.argv else 1)
