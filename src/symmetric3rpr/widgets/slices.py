r"""The slice explorer: slices :math:`\rho_1^2 = c` (Figures 5-6) and sections :math:`\nu = k` (Figure 8).

What it shows comes from :mod:`symmetric3rpr.surfaces` (the slices and
sections, drawn by :mod:`symmetric3rpr.plotting`, and the lowest level
:func:`~symmetric3rpr.surfaces.lowest_nu`), :mod:`symmetric3rpr.cusps`
(the bifurcation values and the cusp count of Section IV) and
:mod:`symmetric3rpr.cells` (the number of solutions at a point, and the cells,
shaded by :func:`symmetric3rpr.plotting.cells.draw_cells`, or first by the counts at the pixels of
a raster, :func:`~symmetric3rpr.plotting.cells.draw_count_raster`).
"""

from __future__ import annotations

import asyncio
from collections import Counter

import ipywidgets as widgets
import numpy as np

from .. import plotting
from .._validation import flag
from ..cells import section_cells, slice_cells, solution_count
from ..coordinates import joint_from_nu_delta
from ..cusps import bifurcation_values, cusp_count, section_cusps
from ..example import WORKING_NU, manipulator_or_example
from ..plotting.cells import draw_cells, draw_count_raster
from ..surfaces import lowest_nu
from ._base import Explorer, player, player_frames, set_checked, slider, wrap

CACHED_LEVELS = 512  # cells kept per explorer (a slider has at most a few hundred positions)
REST_SECONDS = 0.3  # the controls still this long: the cells of the levels shown are computed

__all__ = ["SliceExplorer", "slice_explorer", "slice_player"]


class SliceExplorer(Explorer):
    r"""Slices :math:`\rho_1^2 = c` (Figures 5-6) and sections :math:`\nu = k` (Figure 8).

    Controls ``rho1_sq`` and ``nu``, from 0 to a top that grows with the
    largest bifurcation value of ``m`` (8 and 24 for the paper's example). The
    left panel draws :math:`S_1` (blue) and :math:`S_2` (red) cut at
    :math:`\rho_1^2 = c` in the :math:`(\rho_2^2, \rho_3^2)` plane with the
    cusps of the slice, whose number is compared with
    :func:`~symmetric3rpr.cusps.cusp_count` (Section IV). The right panel draws
    the section :math:`\nu = k` in the :math:`(\delta_2, \delta_3)` plane with
    the labels 0-3 of Section V; it is empty (a message) below :func:`lowest_nu`.

    Under the readout, the number of real solutions of the direct kinematics
    (:func:`symmetric3rpr.cells.solution_count`) at the centre of each panel
    (of the box around its curves), marked ``+`` (not the point of equal legs,
    which for the paper's example lies on :math:`S_2` at :math:`c = 1/2` and 1).
    The toggle ``shade_cells`` shades the cells
    (:func:`symmetric3rpr.cells.slice_cells`, :func:`~symmetric3rpr.cells.section_cells`)
    by their number of solutions and lists how many cells have each count; the cells of a
    level are computed once and kept. Computing them at a new level takes more than the 150 ms
    budget of an update (``benchmarks/bench_widgets.py --slices``, rows "cells shaded"; the
    README has the figures), so with ``cells_at_rest`` an update at a level whose cells are not
    kept shades instead a raster of the number of solutions at each pixel's centre
    (:func:`symmetric3rpr.plotting.cells.draw_count_raster`, exact at each point; the row "first
    drawing", within the budget in CPU time) and says so in the status line; the cells of the
    levels shown are computed and drawn once the controls have rested for ``REST_SECONDS``
    (0.3 s; on the running event loop of a live kernel), or by :meth:`settle`. The toggle is off
    by default: that computation (over the budget, row "at rest") blocks the kernel while it
    runs, so a slider moved again meanwhile waits for it.

    Parameters
    ----------
    m : Manipulator, optional
        By default the paper's example.
    rho1_sq, nu : float
        The levels, in the ranges of their sliders.
    shade_cells : bool
    cells_at_rest : bool or None
        True: the raster first, the cells when the controls rest (:meth:`settle`). False: the
        cells in every update. None (the default): True where an event loop is running (in a
        live kernel), else False (a script, a test, an offline player: every drawing has its
        cells).

    Raises
    ------
    TypeError
        ``m`` not a Manipulator (or None), a value that is not a real number, ``shade_cells``
        not a bool, ``cells_at_rest`` neither a bool nor None.
    ValueError
        ``rho1_sq`` or ``nu`` outside its slider's range.
    """

    title = "Slices rho1^2 = c of S1 and S2 (Figures 5-6) and sections nu = k (Figure 8)"
    figsize = (9.0, 3.9)

    def __init__(self, m=None, rho1_sq=1.0, nu=WORKING_NU, shade_cells=False, cells_at_rest=None):
        shade_cells = flag("shade_cells", shade_cells)
        if cells_at_rest is not None:
            cells_at_rest = flag("cells_at_rest", cells_at_rest)
        self.cells_at_rest = cells_at_rest
        self.manipulator = manipulator_or_example(m)
        self._cells = {}
        self._waiting = set()  # the (kind, level) drawn as a raster, whose cells are still to compute
        self._timer = None
        beta3 = float(bifurcation_values(self.manipulator)[2])
        c_max = float(np.ceil(max(8.0, 2.5 * beta3)))
        nu_max = float(np.ceil(max(16.0, 3.0 * c_max)))
        controls = {
            "rho1_sq": slider("ρ1²", 0.0, 0.0, c_max, 0.05),
            "nu": slider("ν", 0.0, 0.0, nu_max, 0.1),
            "shade_cells": widgets.Checkbox(
                value=False, description="shade cells", indent=False, layout=widgets.Layout(width="120px")
            ),
        }
        set_checked(controls, {"rho1_sq": rho1_sq, "nu": nu, "shade_cells": shade_cells})
        super().__init__(controls)

    def _make_axes(self, fig):
        axes = fig.subplots(1, 2)
        fig.subplots_adjust(left=0.07, right=0.98, bottom=0.13, top=0.88, wspace=0.25)
        return list(axes)

    def render(self, values):
        c, k = float(values["rho1_sq"]), float(values["nu"])
        shade = bool(values.get("shade_cells", False))
        self._clear()
        for ax in self.axes:  # the box around the curves drawn now, not the union with earlier drawings
            ax.ignore_existing_data_limits = True
        self.shown = {}
        return [*self._render_slice(c, shade), *self._render_section(k, shade)]

    def cells(self, kind, level):
        """The cells of the slice (``kind="slice"``) or section at ``level``, computed once.

        Returns the list of :class:`~symmetric3rpr.cells.Cell`, or the message (str) of the
        refusal (:func:`symmetric3rpr.cells.slice_cells`: a level too close to a bifurcation
        value, naming the nearest one that works). The cells returned satisfy
        :func:`symmetric3rpr.cells.check_cell_structure`: ``slice_cells`` and ``section_cells``
        check it before they return.
        """
        key = (kind, float(level))
        if key not in self._cells:
            if len(self._cells) >= CACHED_LEVELS:
                self._cells.pop(next(iter(self._cells)))
            try:
                self._cells[key] = (slice_cells if kind == "slice" else section_cells)(
                    self.manipulator, level
                )
            except ValueError as exc:  # a level whose cells are refused (the message says why)
                self._cells[key] = str(exc)
        return self._cells[key]

    def forget_cells(self):
        """Forget the kept cells (every level is then a first visit: the benchmark's cold updates)."""
        self._cells.clear()

    def _deferred(self):
        """Whether a level without kept cells is drawn as a raster first (``cells_at_rest``)."""
        if self.cells_at_rest is not None:
            return self.cells_at_rest
        return _running_loop() is not None

    def _shade(self, ax, kind, level):
        """Shade the cells of a panel (or, at a level whose cells wait, the raster); the status line."""
        if (kind, float(level)) not in self._cells and self._deferred():
            counts = draw_count_raster(ax, self.manipulator, kind, level)
            self._waiting.add((kind, float(level)))
            self.shown[f"{kind}_cells"] = None
            self.shown[f"{kind}_raster"] = counts
            seen = ", ".join(str(n) for n in sorted(set(counts[counts >= 0].tolist())))
            return (
                f"{kind} {level:.3g}: shaded by the number of solutions at the centre of each pixel "
                f"of a {counts.shape[1]} x {counts.shape[0]} raster ({seen} solutions seen); "
                "the cells follow when the controls rest"
            )
        cells = self.cells(kind, level)
        self.shown[f"{kind}_cells"] = cells
        self.shown[f"{kind}_raster"] = None
        if isinstance(cells, str):
            return f"{kind} {level:.3g}: cells not shown ({cells}): the cells could not be determined at this level"
        draw_cells(ax, cells, labels=False, edges=False)
        counts = Counter(cell.count for cell in cells)
        listed = ", ".join(f"{counts[n]} with {n}" for n in sorted(counts))
        return f"{kind} {level:.3g}: {len(cells)} cells ({listed} solutions)"

    def update(self):
        """Compute and redraw (``Explorer.update``); where a raster stands for cells, wait for rest.

        On a running event loop the cells are computed (:meth:`settle`) ``REST_SECONDS`` after
        the last update, each update putting that moment back.
        """
        self._waiting = set()
        super().update()
        if self._timer is not None:
            self._timer.cancel()
            self._timer = None
        loop = _running_loop()
        if self._waiting and loop is not None:
            self._timer = loop.call_later(REST_SECONDS, self._on_rest)

    def _on_rest(self):
        self._timer = None
        self.settle()

    def settle(self):
        """Compute the cells of the levels drawn as a raster and redraw with them; nothing if none waits."""
        if not self._waiting:
            return
        for kind, level in sorted(self._waiting):
            self.cells(kind, level)
        self.update()

    def _count_at(self, ax, kind, to_joint):
        """Mark the centre of what is drawn (+); the number of solutions there and the status line.

        The centre is that of the box around the curves drawn in ``ax``;
        :func:`symmetric3rpr.cells.solution_count` counts the solutions at its joint point
        (``to_joint(xy)``).
        """
        xy = np.asarray(ax.dataLim.get_points(), float).mean(axis=0)
        n = solution_count(self.manipulator, to_joint(xy))
        ax.plot([xy[0]], [xy[1]], "+", color="k", ms=9, mew=1.5, zorder=8)
        self.shown[f"{kind}_centre"] = xy
        self.shown[f"{kind}_count_at_centre"] = n
        names = "(ρ2², ρ3²)" if kind == "slice" else "(δ2, δ3)"
        return n, f"{n} solutions at the centre {names} = ({xy[0]:.3g}, {xy[1]:.3g}) of the {kind} (+)"

    def _render_slice(self, c, shade=False):
        r"""The slice :math:`\rho_1^2 = c`; its status lines."""
        m, ax = self.manipulator, self.axes[0]
        drawn = plotting.draw_slice(ax, m, c, legend=False)
        ax.set_xlabel("ρ2²")
        ax.set_ylabel("ρ3²")
        expected = cusp_count(m, c)
        beta = bifurcation_values(m)
        self.shown.update(cusps_drawn=drawn, cusp_count=expected)
        ax.set_title(f"ρ1² = {c:.2f}: {drawn} cusp{'s' if drawn != 1 else ''}", fontsize=10)
        # c and beta are squared lengths: the absolute part relative to the size max(b, |d|, |h|) squared
        size = m.size
        at_beta = np.isclose(c, beta, rtol=1e-9, atol=1e-12 * size * size)
        line = (
            f"slice ρ1² = {c:.3g} (S1 blue, S2 red): {drawn} cusp(s) drawn; "
            f"Section IV counts {expected} "
            f"(β = {', '.join(f'{v:.4g}' for v in beta)})"
        )
        if at_beta.any():
            line += "; c is a bifurcation value: the cusp there is the origin of its half-line"
        elif drawn != expected:
            line += " — MISMATCH"
        n, count_line = self._count_at(ax, "slice", lambda xy: np.array([c, xy[0], xy[1]]))
        ax.set_title(
            f"ρ1² = {c:.2f}: {drawn} cusp{'s' if drawn != 1 else ''}, {n} solutions at +", fontsize=10
        )
        lines = [line, count_line]
        if shade:
            lines.append(self._shade(ax, "slice", c))
        return lines

    def _render_section(self, k, shade=False):
        r"""The section :math:`\nu = k`, or why it is empty; its status lines."""
        m, ax = self.manipulator, self.axes[1]
        nu_min = lowest_nu(m)
        self.shown["lowest_nu"] = nu_min
        if k < nu_min:
            ax.set_axis_off()
            text = (
                f"ν = {k:.3g} is below the joint space: every pose has "
                f"ρ1² + ρ2² + ρ3² ≥ {nu_min:.4g}, so the section is empty"
            )
            ax.text(
                0.5,
                0.5,
                "\n".join(wrap(text, 40)),
                transform=ax.transAxes,
                ha="center",
                va="center",
                color="darkred",
                fontsize=10,
            )
            self.shown["section_empty"] = True
            self.message = text
            return []
        plotting.draw_nu_section(ax, m, k, labels=True, legend=False)
        ax.set_xlabel("δ2")
        ax.set_ylabel("δ3")
        inside = int(section_cusps(m, k).sum())
        self.shown.update(section_empty=False, cusps_in_section=inside)
        n, count_line = self._count_at(ax, "section", lambda xy: joint_from_nu_delta(k, xy))
        ax.set_title(f"section ν = {k:.2f}: {n} solutions at +", fontsize=10)
        lines = [
            f"section ν = {k:.3g}: {inside} of the 3 cusps of C lie in the joint space "
            f"(ν ≥ {nu_min:.4g} is needed for a section to exist)",
            count_line,
        ]
        if shade:
            lines.append(self._shade(ax, "section", k))
        return lines


def _running_loop():
    """The running asyncio event loop (a live kernel's), or None (a script, a test)."""
    try:
        return asyncio.get_running_loop()
    except RuntimeError:
        return None


def slice_explorer(m=None, rho1_sq=1.0, nu=WORKING_NU, shade_cells=False):
    """Live explorer of slices rho1^2 = c and sections nu = k; see :class:`SliceExplorer`.

    Returns
    -------
    ipywidgets.VBox
        With the :class:`SliceExplorer` as ``.explorer``.
    """
    return SliceExplorer(m, rho1_sq, nu, shade_cells).widget


def slice_player(frames=None, m=None, shade_cells=True):
    """Offline player scrubbing rho1^2 (and nu with it): Figures 5-6 and 8, cells shaded.

    Each frame is what :class:`SliceExplorer` draws, the titles giving the number of
    solutions at the centre of each panel (marked +).

    Parameters
    ----------
    frames : int, optional
        In [2, 500]; by default 30 (6 under test).
    m : Manipulator, optional
        By default the paper's example.
    shade_cells : bool
        Shade the cells by their number of solutions (slower: each frame computes the cells of its level).

    Returns
    -------
    IPython.display.HTML
    """
    n = player_frames(frames)
    explorer = SliceExplorer(m, shade_cells=shade_cells, cells_at_rest=False)  # every frame its cells
    c_max = explorer.controls["rho1_sq"].max
    cs = np.linspace(0.0, 0.75 * c_max, n)
    nus = np.linspace(2.0, 14.0, n)
    shade = explorer.values()["shade_cells"]
    return player(
        explorer,
        [{"rho1_sq": float(c), "nu": float(k), "shade_cells": shade} for c, k in zip(cs, nus, strict=True)],
        interval=200,
    )
