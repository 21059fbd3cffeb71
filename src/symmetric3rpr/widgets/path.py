r"""The path explorer: a planned path (Section V, Figure 11) or a loop about a cusp (Section IV), played sample by sample.

The plan is :func:`symmetric3rpr.planning.plan_path`'s; the start of a given
label is :func:`symmetric3rpr.assembly_modes.start_with_label`'s; the loop is
:func:`symmetric3rpr.loops.cusp_loop`'s and the solutions along it
:func:`symmetric3rpr.loops.loop_solutions`'; the distances to the critical
surfaces are :func:`symmetric3rpr.singularities.singularity_distances`'. With the
stroke limited, the plan is ``plan_path(..., limits=(rho_min, rho_max))``'s, whether start and
goal can be joined inside the stroke is :func:`symmetric3rpr.strokes.same_component`'s and the
smallest stroke that would join them :func:`symmetric3rpr.strokes.least_stroke`'s. The
explorer only chooses which samples to show (at most ``PathExplorer.max_frames``) and keeps the
last plans and loops it computed (``PathExplorer.cached_plans`` of them).
"""

from __future__ import annotations

import math
from collections import OrderedDict
from typing import NamedTuple

import ipywidgets as widgets
import numpy as np

from .. import plotting
from ..assembly_modes import assembly_mode_label, require_regular, start_with_label
from ..coordinates import canonical_pose
from ..example import START_LABEL, manipulator_or_example
from ..loops import EXAMPLE_LOOP_CUSP, EXAMPLE_LOOP_RHO1_SQ, cusp_loop, loop_solutions
from ..planning import plan_path
from ..plotting.strokes import draw_legs_in_stroke, draw_stroke_box
from ..plotting.style import drawn_with_gid
from ..singularities import aspect, singularity_distances
from ..strokes import PSI_SAMPLES, NoStrokePath, least_stroke, same_component, stroke_limits
from ._base import (
    DEG,
    GOAL_DEGREES,
    Explorer,
    checked_value,
    encode_png,
    numbers_in_ranges,
    player,
    player_frames,
    slider,
)

__all__ = ["PathExplorer", "path_explorer", "path_player"]

_GOAL_RANGES = [(-90.0, 89.0), (-2.0, 2.0), (-2.0, 2.0)]  # the goal sliders: psi (degrees), r, g
_GOAL_WHAT = "(psi in degrees in [-90, 89], r in [-2, 2], g in [-2, 2])"
PLAN, LOOP = "plan", "loop around a cusp"  # the two modes
_PLAN_CONTROLS = (
    "start_by",
    "start_label",
    "start_psi",
    "start_r",
    "start_g",
    "goal_psi",
    "goal_r",
    "goal_g",
    "limit_stroke",
    "rho_min",
    "rho_max",
)
_LOOP_CONTROLS = ("rho1_sq", "cusp", "start_label")
_STROKE_STEP = 0.05  # the step of the stroke sliders (leg lengths)
_STROKE_DEFAULT = (0.0, 2.5)  # where the stroke sliders open (the paper's example: every label joins)


class PathExplorer(Explorer):
    r"""A planned path (Section V, Figure 11) or a loop about a cusp (Section IV), played sample by sample.

    Controls: ``mode`` (``"plan"`` or ``"loop around a cusp"``), ``start_by`` (``"label"`` or ``"pose"``), ``start_label``
    (0-3: a start of that label in the goal's aspect, :func:`start_with_label`),
    ``start_psi`` (degrees), ``start_r``, ``start_g``, ``goal_psi`` (degrees),
    ``goal_r``, ``goal_g``, and ``frame`` (the sample shown, driven by a play
    control). A change of start or goal runs :func:`symmetric3rpr.plan_path`;
    a change of frame only redraws the moving parts. Panels: the manipulator
    at the current sample; the path in the :math:`(\delta_2, \delta_3)` plane at
    the working level; the distances :math:`|g|` and :math:`|r - r_\Gamma(\psi)|`
    to the critical surfaces along the path (:func:`singularity_distances`).

    In the mode ``"loop around a cusp"`` the controls are ``rho1_sq`` (the slice
    :math:`\rho_1^2 = c`), ``cusp`` (1, 2 or 3) and ``start_label`` (one of the two arcs of
    :math:`C` meeting at the cusp); a change runs :func:`symmetric3rpr.loops.cusp_loop`
    and the middle panel shows the slice with the loop
    (:func:`~symmetric3rpr.plotting.draw_cusp_loop`). The loop ends at its start's leg
    lengths in another assembly mode.

    The stroke (mode ``"plan"``): ``limit_stroke`` (off by default: the paper's route, no bound
    on the legs), ``rho_min`` and ``rho_max`` (leg lengths, not squared, the same for the three
    legs, in steps of 0.05). With it on, the plan is ``plan_path(m, start, goal, limits=(rho_min,
    rho_max))``: every sample has its legs inside the stroke. The middle panel adds the shadow of
    the admissible box in the :math:`(\delta_2, \delta_3)` plane
    (:func:`~symmetric3rpr.plotting.strokes.draw_stroke_box`) and the right panel shows the three
    legs along the path over the band of the stroke
    (:func:`~symmetric3rpr.plotting.strokes.draw_legs_in_stroke`) instead of the distances (still
    in the status line). When no path stays inside the stroke the message says so with the
    smallest ``rho_max`` that would allow it (:func:`~symmetric3rpr.strokes.least_stroke`, kept as
    ``needed_rho_max``); an empty stroke (``rho_min > rho_max``) or one that does not hold the
    legs of the start or the goal gets a message too. The last ``cached_plans`` plans and loops (and
    refusals) are kept, by start, goal and stroke (a loop by slice, cusp and start label): coming back
    to a stroke or a slice is not recomputed; so are
    the least strokes, by start, goal and ``rho_min`` (moving ``rho_max`` does not change them).

    Parameters
    ----------
    m : Manipulator, optional
        By default the paper's example.
    start_label : int
        0, 1, 2 or 3.
    goal : tuple of float
        Three numbers (psi in degrees, in [-90, 89]; r, g in [-2, 2]), the ranges of the goal sliders.
    mode : str
        ``"plan"`` or ``"loop around a cusp"``.
    rho1_sq : float
        The slice of the loop, in [0.5, 10].
    cusp : int
        The cusp of the loop, 1, 2 or 3.
    limits : tuple of float, optional
        ``(rho_min, rho_max)``: open with the stroke limited to it (each in the range of its slider,
        from 0 to a little more than the longest leg a pose of the sliders can have); None (the
        default) for no limit.

    Raises
    ------
    TypeError
        ``m`` not a Manipulator (or None), ``start_label`` not an integer,
        ``goal`` not a sequence of real numbers.
    ValueError
        ``start_label`` not a label, ``goal`` of the wrong length or outside the ranges,
        ``mode``, ``rho1_sq`` or ``cusp`` not a value of its control, ``limits`` not two numbers
        in the range of the stroke sliders (an empty stroke, ``rho_min > rho_max``, is a message).
    TypeError
        ``limits`` not a sequence of two real numbers.
    """

    title = "Planning a non-singular change of assembly mode (Section V, Figure 11)"
    figsize = (11.0, 3.6)
    max_frames = 120
    cached_plans = 64

    def __init__(
        self,
        m=None,
        start_label=START_LABEL,
        goal=GOAL_DEGREES,
        *,
        mode=PLAN,
        rho1_sq=EXAMPLE_LOOP_RHO1_SQ,
        cusp=EXAMPLE_LOOP_CUSP,
        limits=None,
    ):
        self.manipulator = m = manipulator_or_example(m)
        goal = numbers_in_ranges("goal", goal, _GOAL_RANGES, _GOAL_WHAT)
        top = _longest_leg(m)
        if limits is not None:
            limits = numbers_in_ranges(
                "limits", limits, [(0.0, top), (_STROKE_STEP, top)], f"(rho_min in [0, {top:g}], rho_max)"
            )
        self.plan = None
        self.needed_rho_max = None  # the least stroke, when no path stays inside the stroke
        # (start, goal, limits) -> PathPlan, or (LOOP, rho1_sq, cusp, label) -> (loop, its solutions); or a _Refusal
        self._plans = OrderedDict()
        self._least = (
            OrderedDict()
        )  # (start, goal, rho_min) -> least_stroke's rho_max (not a function of rho_max)
        self.solutions = None  # loop mode: loops.loop_solutions of the loop shown
        self._plan_key = None
        self._dynamic = []
        self._moving = None  # the moving parts of the frames, made at the first frame of a plan
        self._static_kind = None  # what the static panels show: "plan", "stroke", "loop" or None
        self._background = None  # the static panels, rendered, for the frames to be drawn over
        self.play = widgets.Play(value=0, min=0, max=1, step=1, interval=80, description="play")
        controls = self._controls(goal, top)
        if limits is not None:
            controls["limit_stroke"].value = True
            controls["rho_min"].value, controls["rho_max"].value = limits
        controls["start_label"].value = checked_value("start_label", controls["start_label"], start_label)
        for name, value in (("mode", mode), ("rho1_sq", rho1_sq), ("cusp", cusp)):
            controls[name].value = checked_value(name, controls[name], value)
        start = self._initial_start(m, goal, controls["start_label"].value)
        for name, value in zip(("start_psi", "start_r", "start_g"), start, strict=True):
            controls[name].value = value
        widgets.jslink((self.play, "value"), (controls["frame"], "value"))
        super().__init__(controls)

    @staticmethod
    def _controls(goal, top):
        """The controls, at the goal ``(psi in degrees, r, g)``; the stroke sliders up to ``top``."""
        controls = {
            "mode": widgets.ToggleButtons(
                options=[PLAN, LOOP], value=PLAN, description="mode", style={"button_width": "130px"}
            ),
            "rho1_sq": slider("slice ρ1²", EXAMPLE_LOOP_RHO1_SQ, 0.5, 10.0, 0.1),
            "cusp": widgets.ToggleButtons(
                options=[1, 2, 3], value=EXAMPLE_LOOP_CUSP, description="cusp", style={"button_width": "36px"}
            ),
            "start_by": widgets.ToggleButtons(
                options=["label", "pose"],
                value="label",
                description="start by",
                style={"button_width": "60px"},
            ),
            "start_label": widgets.ToggleButtons(
                options=[0, 1, 2, 3], value=3, description="start label", style={"button_width": "36px"}
            ),
            "start_psi": slider("start ψ (°)", 0.0, -90.0, 89.0, 1.0, ".0f"),
            "start_r": slider("start r", 0.5, -2.0, 2.0, 0.01),
            "start_g": slider("start g", 0.5, -2.0, 2.0, 0.01),
            "goal_psi": slider("goal ψ (°)", goal[0], -90.0, 89.0, 1.0, ".0f"),
            "goal_r": slider("goal r", goal[1], -2.0, 2.0, 0.05),
            "goal_g": slider("goal g", goal[2], -2.0, 2.0, 0.05),
            "limit_stroke": widgets.Checkbox(value=False, description="limit the stroke", indent=False),
            "rho_min": slider("ρ min", min(_STROKE_DEFAULT[0], top), 0.0, top, _STROKE_STEP),
            "rho_max": slider("ρ max", min(_STROKE_DEFAULT[1], top), _STROKE_STEP, top, _STROKE_STEP),
            "frame": widgets.IntSlider(value=0, min=0, max=1, description="sample", continuous_update=True),
        }
        for control in controls.values():  # every slider but the frame's (an IntSlider)
            if isinstance(control, widgets.FloatSlider):
                control.continuous_update = False  # re-plan when the slider is released
        return controls

    @staticmethod
    def _initial_start(m, goal, label):
        """Where the start-pose sliders open: the start of ``label`` in the goal's aspect, if any.

        Clipped to the sliders' ranges; (0°, 0.5, 0.5) if the goal is singular
        (the status line then says why there is no plan).
        """
        try:
            start = start_with_label(m, aspect(m, goal[0] * DEG, goal[1], goal[2]), label)
        except ValueError:
            return 0.0, 0.5, 0.5
        psi, r, g = (float(v) for v in canonical_pose(*start))
        return (
            float(np.clip(round(psi / DEG, 6), -90.0, 89.0)),
            *(float(np.clip(v, -2.0, 2.0)) for v in (r, g)),
        )

    def planning_controls(self):
        """The names of the controls whose change re-plans."""
        return [name for name in self.controls if name != "frame"]

    def _control_rows(self):
        c = self.controls
        return [
            widgets.HBox([c["mode"], c["rho1_sq"], c["cusp"]]),
            widgets.HBox([c["start_by"], c["start_label"]]),
            widgets.HBox([c["start_psi"], c["start_r"], c["start_g"]]),
            widgets.HBox([c["goal_psi"], c["goal_r"], c["goal_g"]]),
            widgets.HBox([c["limit_stroke"], c["rho_min"], c["rho_max"]]),
            widgets.HBox([self.play, c["frame"]]),
        ]

    def _make_axes(self, fig):
        axes = fig.subplots(1, 3, gridspec_kw={"width_ratios": [1.0, 1.0, 1.1]})
        fig.subplots_adjust(left=0.05, right=0.98, bottom=0.13, top=0.86, wspace=0.3)
        return list(axes)

    def _start_and_goal(self, values):
        m = self.manipulator
        goal = np.array([values["goal_psi"] * DEG, values["goal_r"], values["goal_g"]])
        by_label = values["start_by"] == "label"
        self._enable(PLAN, by_label, values["limit_stroke"])
        if by_label:
            require_regular(m, "goal", goal)  # its aspect gives the start's (a message if singular)
            start = start_with_label(m, aspect(m, *goal), int(values["start_label"]))
        else:
            start = np.array([values["start_psi"] * DEG, values["start_r"], values["start_g"]])
        for name, pose in (("start", start), ("goal", goal)):
            require_regular(m, name, pose)
        return start, goal

    def _enable(self, mode, by_label, limited=False):
        """Disable the controls the current mode (way of giving the start, stroke) does not use."""
        used = set(_LOOP_CONTROLS if mode == LOOP else _PLAN_CONTROLS)
        if mode == PLAN:
            used -= {"start_psi", "start_r", "start_g"} if by_label else {"start_label"}
            used -= set() if limited else {"rho_min", "rho_max"}
        for name in (*_PLAN_CONTROLS, *_LOOP_CONTROLS):
            self.controls[name].disabled = name not in used

    def _loop(self, values):
        """The loop of the current controls and its solutions: kept from before, or computed (cusp_loop,
        loop_solutions); a refusal (a ValueError of cusp_loop) is a ValueError, its message."""
        self._enable(LOOP, True)
        key = (LOOP, float(values["rho1_sq"]), int(values["cusp"]), int(values["start_label"]))
        found = self._kept(key, lambda: self._compute_loop(*key[1:]))
        if isinstance(found, _Refusal):
            raise ValueError(found.message)
        return found

    def _compute_loop(self, rho1_sq, cusp, label):
        """``(cusp_loop's loop, its loop_solutions)``, or a refusal (cusp_loop's message)."""
        try:
            plan = cusp_loop(self.manipulator, rho1_sq, cusp, start_label=label)
        except ValueError as exc:
            return _Refusal(str(exc), None)
        return plan, loop_solutions(plan)

    def _kept(self, key, compute):
        """What is kept under ``key`` (a plan, a loop or a refusal), else ``compute()``'s, kept; the
        last ``cached_plans`` are kept."""
        found = self._plans.get(key)
        if found is None:
            found = self._plans[key] = compute()
        self._plans.move_to_end(key)
        while len(self._plans) > max(self.cached_plans, 0):  # the oldest first
            self._plans.popitem(last=False)
        return found

    def render(self, values):
        loop = values["mode"] == LOOP
        names = ("mode", *(_LOOP_CONTROLS if loop else _PLAN_CONTROLS))
        if not values["limit_stroke"]:
            names = tuple(name for name in names if name not in ("rho_min", "rho_max"))
        key = tuple(values[name] for name in names)
        if key != self._plan_key or self.plan is None:
            self._plan_key, self.plan, self.solutions = key, None, None
            self.needed_rho_max = None
            try:
                if loop:
                    self.plan, self.solutions = self._loop(values)
                else:
                    self.plan = self._plan(values)
            except ValueError:
                self._plan_key = None  # try again on the next change
                raise
            self._draw_static(self.plan)
            self._set_frames(len(self.plan))
            values = self.values()
        return self._draw_frame(self.plan, int(values["frame"]))

    def _plan(self, values):
        """The plan of the current controls: kept from before, or computed; a refusal is a ValueError."""
        start, goal = self._start_and_goal(values)
        limits = None
        if values["limit_stroke"]:
            limits = (float(values["rho_min"]), float(values["rho_max"]))
            if limits[0] > limits[1]:
                raise ValueError(
                    f"the stroke is empty: ρ min = {limits[0]:.2f} is above ρ max = {limits[1]:.2f}; "
                    "move ρ min below ρ max (or ρ max above ρ min)"
                )
        key = (tuple(start.tolist()), tuple(goal.tolist()), limits)
        found = self._kept(key, lambda: self._compute_plan(start, goal, limits))
        if isinstance(found, _Refusal):
            self.needed_rho_max = found.least
            raise ValueError(found.message)
        return found

    def forget_plans(self):
        """Drop the plans, loops (and least strokes) kept so far: the next update computes its own (the benchmark's cold updates)."""
        self._plans.clear()
        self._least.clear()

    def _compute_plan(self, start, goal, limits):
        """plan_path's plan, or a refusal (its message, and the least stroke or None)."""
        m = self.manipulator
        try:
            if limits is None:
                return plan_path(m, start, goal)
            lim = stroke_limits(limits)
            _require_inside(m, lim, start, goal)
            if aspect(m, *start) == aspect(m, *goal) and not same_component(m, start, goal, lim):
                return _Refusal(
                    *_no_path_in_stroke(m, start, goal, limits, _longest_leg(m), self._least_stroke)
                )
            return plan_path(m, start, goal, limits=limits)
        except ValueError as exc:
            return _Refusal(str(exc), None)

    def _least_stroke(self, start, goal, rho_min):
        """least_stroke's smallest rho_max (or None: no rho_max joins them), kept by (start, goal, rho_min)."""
        key = (tuple(start.tolist()), tuple(goal.tolist()), rho_min)
        if key not in self._least:
            try:
                self._least[key] = least_stroke(self.manipulator, start, goal, rho_min)[0]
            except NoStrokePath:
                self._least[key] = None
        self._least.move_to_end(key)
        while len(self._least) > max(self.cached_plans, 0):
            self._least.popitem(last=False)
        return self._least.get(key)

    def _set_frames(self, n_samples):
        n = min(n_samples, self.max_frames)
        self.frames = np.unique(np.round(np.linspace(0, n_samples - 1, n)).astype(int))
        frame = self.controls["frame"]
        with self._held():
            frame.max = len(self.frames) - 1
            frame.value = 0
            self.play.max = len(self.frames) - 1
            self.play.value = 0

    def _draw_static(self, plan):
        """The panels that stay while the frames play. A plan after a plan of the same kind (with or
        without a stroke; a loop after a loop) gives the curves, labels and lines already drawn its
        data (``reuse`` of the plotting functions: the same picture as drawn anew,
        ``tests/test_widgets_path.py``); otherwise the panels are cleared and drawn."""
        m = self.manipulator
        ax_pose, ax_plane, ax_dist = self.axes
        kind = "loop" if self.solutions is not None else ("stroke" if plan.limits is not None else "plan")
        reuse = kind == self._static_kind
        if not reuse:
            self._clear()
        self._static_kind = kind
        # Fixed limits for the manipulator: everything it sweeps along the path.
        plotting.fit_to_poses(ax_pose, m, plan.poses, pad=0.08, labels=("x", "y"))
        if self.solutions is None:
            self._plan_in_plane(plan, reuse)
            self._plane_points = plan.delta
            changes = np.flatnonzero(np.diff(plan.phase))
        else:
            _draw_loop_in_slice(ax_plane, plan, self.solutions, reuse)
            self._plane_points = plan.rho_sq[:, 1:]
            changes = self.solutions.crossings  # where the loop crosses S1
        ax_plane.set_aspect("equal", adjustable="box")
        ax_plane.set_autoscale_on(False)  # fixed limits: the frames are drawn over a saved background
        dist = singularity_distances(m, plan.poses)
        self.distances = dist
        self._background = None
        if plan.limits is not None:
            draw_stroke_box(ax_plane, plan.limits, reuse=reuse)
            _draw_legs_panel(ax_dist, plan, changes, reuse)
            return
        _draw_distances(ax_dist, dist, changes, reuse)

    def _plan_in_plane(self, plan, reuse):
        """The section and the path in the middle panel, its limits from them (autoscaled as drawn
        anew: what the last plan left there, the frame's point and the stroke's box, hidden)."""
        ax = self.axes[1]
        hidden = [a for a in ax.get_children() if a in self._dynamic or a.get_gid() == "stroke box"]
        hidden = [a for a in hidden if a.get_visible()]
        for artist in hidden:
            artist.set_visible(False)
        ax.set_autoscale_on(True)
        _draw_plan_in_plane(ax, self.manipulator, plan, reuse)
        ax.relim(visible_only=True)
        ax.autoscale_view()
        for artist in hidden:
            artist.set_visible(True)

    def _draw_frame(self, plan, frame):
        m = self.manipulator
        i = int(self.frames[min(max(frame, 0), len(self.frames) - 1)])
        pose = plan.poses[i]
        loop = self.solutions is not None
        phases = _STROKE_PHASES if plan.limits is not None else _ROUTE_PHASES
        phase = f"{self.solutions.count[i]} solution(s) of its aspect" if loop else phases[plan.phase[i]]
        title = f"sample {i + 1}/{len(plan)}: label {plan.labels[i]}, {phase}"
        if self._moving is None:  # the first frame of this plan: its moving parts made
            self._moving = self._draw_moving(pose, self._plane_points[i], i, title)
        else:  # moved: the same picture as made anew
            manipulator, point, now, text = self._moving
            plotting.move_manipulator(manipulator, m, pose)
            point.set_data(*([v] for v in self._plane_points[i]))
            now.set_xdata([i, i])
            text.set_text(title)
        dist = self.distances
        self.shown = {
            "sample": i,
            "pose": pose,
            "label": int(plan.labels[i]),
            "min_distances": dist.min(axis=0),
            "legs": plan.rho[i],
            "plan": plan,
        }
        legs = ", ".join(f"{v:.3f}" for v in plan.rho[i])
        return [
            self._summary(plan),
            f"smallest distances along the way: |g| ≥ {dist[:, 0].min():.3g} (to Σ2), "
            f"|r − r_Γ(ψ)| ≥ {dist[:, 1].min():.3g} (to Σ1); min |det J| = {plan.min_abs_det:.3g}",
            f"sample {i + 1}: ψ = {pose[0] / DEG:.1f}°, r = {pose[1]:.3f}, g = {pose[2]:.3f}, "
            f"label {plan.labels[i]}, "
            + (
                f"ρ1² = {plan.rho_sq[i, 0]:.4g}"
                if loop
                else f"ν = {plan.nu_samples[i]:.4g}, legs ρ = ({legs})"
            ),
        ]

    def _draw_moving(self, pose, point, i, title):
        """The parts that move with the frames, made (and listed in ``_dynamic``): the manipulator at
        ``pose``, the point of the path in the middle panel, the sample's line in the right one, the title."""
        ax_pose, ax_plane, ax_dist = self.axes
        before = set(ax_pose.get_children())
        manipulator = plotting.draw_manipulator(ax_pose, self.manipulator, pose, label_points=False)
        self._dynamic = [a for a in ax_pose.get_children() if a not in before]
        (marker,) = ax_plane.plot(*point, "o", color="k", ms=7, zorder=10)
        now = ax_dist.axvline(i, color="k", lw=1.0)
        text = ax_pose.text(  # a title that moves with the frames
            0.5, 1.02, title, transform=ax_pose.transAxes, ha="center", va="bottom", fontsize=10
        )
        self._dynamic += [marker, now, text]
        return manipulator, marker, now, text

    def _summary(self, plan):
        """The first status line: what is shown."""
        if self.solutions is None and plan.limits is not None:
            lo, hi = (float(np.max(v)) for v in (plan.limits.rho_min, plan.limits.rho_max))
            return (
                f"plan inside the stroke {lo:.2f} ≤ ρ ≤ {hi:.2f}: start label {plan.start_label} → goal label "
                f"{plan.goal_label}, aspect {plan.aspect:+d}, legs from {float(np.min(plan.rho)):.4g} to "
                f"{plan.max_leg_length:.4g}, {len(plan)} samples"
            )
        if self.solutions is None:
            return (
                f"plan: start label {plan.start_label} → goal label {plan.goal_label}, aspect "
                f"{plan.aspect:+d}, working level ν = {plan.nu:.4g}, longest leg {plan.max_leg_length:.4g}, "
                f"{len(plan)} samples"
            )
        return (
            f"loop around cusp {self.values()['cusp']} of the slice ρ1² = {plan.rho_sq[0, 0]:.4g}: "
            f"label {plan.start_label} → label {plan.goal_label} at the same leg lengths, aspect "
            f"{plan.aspect:+d}, {len(plan)} samples"
        )

    def _clear(self):
        super()._clear()
        self._dynamic = []
        self._moving = None
        self._static_kind = None
        self._background = None

    def _fail(self, text):
        self.plan = None  # (needed_rho_max stays: it belongs to the message)
        self.solutions = None
        self._plan_key = None
        super()._fail(text)
        self._background = None

    def _rescale(self):
        pass  # the limits are fixed when a plan is drawn

    def png(self):
        """PNG bytes: the static panels are rendered once per plan, each frame is drawn over them."""
        if self.plan is None:
            return super().png()
        canvas = self.figure.canvas
        if self._background is None:
            for artist in self._dynamic:
                artist.set_visible(False)
            self._place_labels()
            canvas.draw()
            self._background = canvas.copy_from_bbox(self.figure.bbox)
            for artist in self._dynamic:
                artist.set_visible(True)
        else:
            canvas.restore_region(self._background)
        for artist in sorted(self._dynamic, key=lambda a: a.get_zorder()):
            artist.axes.draw_artist(artist)
        return encode_png(canvas.buffer_rgba())


def _draw_plan_in_plane(ax, m, plan, reuse=False):
    """The section at the plan's working level (Figure 8) and the path in it (Figure 11)."""
    plotting.draw_nu_section(
        ax, m, plan.nu, labels=True, legend=False, avoid=plan.delta[plan.travel], reuse=reuse
    )
    plotting.draw_path(ax, plan, annotate=False, reuse=reuse)
    ax.set_xlabel("δ2")
    ax.set_ylabel("δ3")
    ends = f"start ■ (label {plan.start_label}), goal ★ (label {plan.goal_label})"
    if plan.limits is None:
        ax.set_title(f"ν = {plan.nu:.4g}: {ends}", fontsize=9)
    else:  # the stroke path is at no one level: S2 of its highest; the box's shadow shaded
        ax.set_title(f"{ends}\nshaded: legs inside the stroke; S2 at ν = {plan.nu:.4g}", fontsize=9)


def _draw_legs_panel(ax, plan, changes, reuse=False):
    """The right panel with a stroke: the three legs along the plan over the band of the stroke."""
    draw_legs_in_stroke(ax, plan, reuse=reuse)
    _draw_phase_changes(ax, changes, reuse)
    ax.set_ylabel("leg length ρ")
    ax.set_title("legs ρ1 (green), ρ2 (purple), ρ3 (brown)\ninside the stroke (shaded)", fontsize=9)


def _draw_distances(ax, dist, changes, reuse=False):
    """The right panel without a stroke: the distances |g| and |r - r_Gamma| along the plan."""
    s = np.arange(len(dist))
    for k, (gid, color) in enumerate((("distance g", plotting.S2_COLOR), ("distance r", plotting.S1_COLOR))):
        found = drawn_with_gid(ax, gid) if reuse else []
        if found:
            found[0].set_data(s, dist[:, k])
        else:
            ax.plot(s, dist[:, k], color=color, lw=1.5, gid=gid)
    _draw_phase_changes(ax, changes, reuse)
    ax.set_ylim(0.0, 1.08 * float(np.max(dist)))
    ax.set_xlim(0, len(dist) - 1)
    ax.set_xlabel("sample")
    ax.set_title("distances: |g| to Σ2 (red),\n|r − r_Γ(ψ)| to Σ1 (blue)", fontsize=9)


def _draw_phase_changes(ax, changes, reuse=False):
    """Dotted lines between the samples where the plan's phase changes (those drawn before moved,
    with ``reuse``, if there are as many)."""
    old = drawn_with_gid(ax, "phase change") if reuse else []
    if len(old) == len(changes):
        for line, k in zip(old, changes, strict=True):
            line.set_xdata([k + 0.5, k + 0.5])
        return
    for line in old:
        line.remove()
    for k in changes:
        ax.axvline(k + 0.5, color="0.6", lw=0.8, ls=":", gid="phase change")


class _Refusal(NamedTuple):
    """A plan or loop refused, as kept: the message, and the least stroke (rho_max) when it is known."""

    message: str
    least: float | None


_ROUTE_PHASES = ("rising along (1, 1, 1)", "at the working level", "coming down")
_STROKE_PHASES = ("to the middle of the stroke", "turning ψ in the middle", "to the goal")


def _longest_leg(m):
    r"""The top of the stroke sliders: above the longest leg of any pose the sliders reach, to 0.05.

    With :math:`|r|, |g| \le 2` and :math:`|a_i| \le A = \max(|b|, \sqrt{d^2 + h^2})`
    (:math:`a_1 = 0`, :math:`a_2 = b\cos\psi`, :math:`a_3 = d\cos\psi + h\sin\psi`), equations (4)-(6)
    give :math:`\rho_i^2 = 4((a_i - r)^2 + g^2) \le 4((A + 2)^2 + 4)`.
    """
    bound = 2.0 * math.sqrt((max(abs(m.b), math.hypot(m.d, m.h)) + 2.0) ** 2 + 4.0)
    return math.ceil(bound / _STROKE_STEP) * _STROKE_STEP


def _stroke_text(limits):
    return f"[{limits[0]:.2f}, {limits[1]:.2f}]"


def _require_inside(m, lim, start, goal):
    """ValueError (the message) unless the legs of start and goal are inside the stroke ``lim``."""
    rho_sq = {"start": m.leg_lengths_squared(*start), "goal": m.leg_lengths_squared(*goal)}
    outside = [name for name, legs in rho_sq.items() if not lim.contains(legs)]
    if not outside:
        return
    legs = {name: ", ".join(f"{v:.3f}" for v in np.sqrt(v)) for name, v in rho_sq.items()}
    both = np.sqrt(np.stack(list(rho_sq.values())))
    limits = (float(lim.rho_min[0]), float(lim.rho_max[0]))
    raise ValueError(
        f"the stroke {_stroke_text(limits)} does not hold the legs of the {' and of the '.join(outside)}: "
        f"ρ = ({legs['start']}) at the start, ({legs['goal']}) at the goal; a stroke that holds both needs "
        f"ρ min ≤ {float(both.min()):.4g} and ρ max ≥ {float(both.max()):.4g}"
    )


def _no_path_in_stroke(m, start, goal, limits, top, least):
    """The refusal ``(message, least rho_max)`` when start and goal are on different admissible arcs.

    ``least(start, goal, rho_min)`` is :func:`~symmetric3rpr.strokes.least_stroke`'s smallest
    ``rho_max``, or None if no ``rho_max`` joins them.
    """
    lo = limits[0]
    labels = tuple(int(assembly_mode_label(m, *p)) for p in (start, goal))
    head = (
        f"no singularity-free path from the start (label {labels[0]}) to the goal (label {labels[1]}) keeps "
        f"every leg inside the stroke {_stroke_text(limits)}"
    )
    why = (
        "In their aspect the poses with their legs inside the stroke form separate arcs of ψ, and the two "
        f"lie on different ones (symmetric3rpr.strokes, {PSI_SAMPLES} angles per turn, narrow passages refined)."
    )
    needed = least(start, goal, lo)
    if needed is None:
        return f"{head}, and no ρ max joins them with ρ min = {lo:.2f}. {why}", None
    step_up = math.ceil(needed / _STROKE_STEP - 1e-9) * _STROKE_STEP
    advice = (
        f"set ρ max to {step_up:.2f} or more" if step_up <= top else f"beyond this slider (up to {top:.2f})"
    )
    text = (
        f"{head}. The smallest ρ max that allows this motion with ρ min = {lo:.2f} is {needed:.4g} "
        f"(strokes.least_stroke, to 5e-4): {advice}"
    )
    if lo > 0:
        free = least(start, goal, 0.0)
        if free is not None and free < needed * (1 - 1e-3):
            text += f"; with ρ min = 0 it would be {free:.4g}"
    return f"{text}. {why}", float(needed)


def _draw_loop_in_slice(ax, plan, solutions, reuse=False):
    """The slice of the loop with the loop about its cusp (Section IV)."""
    plotting.draw_cusp_loop(ax, plan, solutions, reuse=reuse)
    ax.set_xlabel("ρ2²")
    ax.set_ylabel("ρ3²")
    ax.set_title(
        f"slice ρ1² = {plan.rho_sq[0, 0]:.4g}: label {plan.start_label} → {plan.goal_label} at ■", fontsize=9
    )


def path_explorer(m=None, start_label=START_LABEL, goal=GOAL_DEGREES, **loop):
    """Live explorer of planned paths and loops; see :class:`PathExplorer`. ``goal`` is (psi in
    degrees, r, g); ``loop`` holds ``mode``, ``rho1_sq``, ``cusp`` and ``limits`` (the stroke).

    Returns
    -------
    ipywidgets.VBox
        With the :class:`PathExplorer` as ``.explorer``.
    """
    return PathExplorer(m, start_label, goal, **loop).widget


def path_player(frames=None, m=None, start_label=START_LABEL, goal=GOAL_DEGREES, **loop):
    """Offline player of a planned path (by default the paper's example, Figure 11), sample by sample.

    With ``mode="loop around a cusp"`` (and ``rho1_sq``, ``cusp``, as :class:`PathExplorer`), the
    loop about that cusp instead (by default cusp 1 of the slice ρ1² = 4). With ``limits=(rho_min,
    rho_max)``, the plan inside that stroke, its legs shown over the stroke's band.

    Returns
    -------
    IPython.display.HTML

    Raises
    ------
    ValueError
        As :class:`PathExplorer`, or if there is no plan between the start and the goal (why not:
        with ``limits``, the message with the smallest ``rho_max`` that would allow one).
    """
    n = player_frames(frames)
    explorer = PathExplorer(m, start_label, goal, **loop)
    if explorer.plan is None:
        raise ValueError(f"no plan to play: {explorer.message}")
    values = explorer.values()
    picks = np.unique(np.round(np.linspace(0, len(explorer.frames) - 1, n)).astype(int))
    return player(explorer, [{**values, "frame": int(k)} for k in picks], interval=150)
