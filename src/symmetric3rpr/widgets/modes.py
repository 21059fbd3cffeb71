r"""The assembly-mode explorer: a pose, its aspect and label, its joint point, every assembly mode there.

Section V of the paper, Figures 8-10. What it shows comes from
:mod:`symmetric3rpr.kinematics` (leg lengths, :math:`(\delta_2, \delta_3)`,
the direct kinematics, aspects) and :mod:`symmetric3rpr.assembly_modes`
(labels, characteristic surfaces).
"""

from __future__ import annotations

import numpy as np
from matplotlib.ticker import NullLocator

from .. import plotting
from ..assembly_modes import characteristic_r, classified_solutions, classify_pose
from ..coordinates import canonical_pose, nu_delta_from_joint
from ..example import manipulator_or_example
from ..singularities import critical_r, singular_tolerance
from ._base import DEG, GOAL_DEGREES, Explorer, player, player_frames, set_checked, slider

__all__ = ["AssemblyModeExplorer", "assembly_mode_explorer", "assembly_mode_player"]

# A solution of the direct kinematics this close to the pose is the pose shown: psi to this (in
# radians), r and g to this times the manipulator's size max(b, |d|, |h|) (and np.allclose's
# default relative tolerance), so that the manipulator (kb, kd, kh) at (psi, kr, kg) marks the same
# solutions as (b, d, h) at (psi, r, g).
_SAME_POSE = 1e-6
_LABEL_COLOURS = ("tab:gray", "tab:orange", "tab:purple", "tab:brown")


class AssemblyModeExplorer(Explorer):
    r"""A pose, its aspect and label, its joint point, and all the assembly modes there.

    Controls ``psi`` (degrees, :math:`[-90°, 89°]`), ``r`` and ``g`` (in
    :math:`[-2, 2]`). Panels: the manipulator at the pose; the section
    :math:`\nu = \rho_1^2 + \rho_2^2 + \rho_3^2` of the pose with its point
    :math:`(\delta_2, \delta_3)` marked (Section V); every real solution of
    the direct kinematics at the same leg lengths, with its label and aspect.
    A singular pose is said so in the status line.

    The sliders' ranges and steps are absolute: they suit manipulators of size
    :math:`\max(b, |d|, |h|)` about 1, as the paper's example (the default). Every
    tolerance is relative to that size (the singular one,
    :func:`~symmetric3rpr.singularities.singular_tolerance`, also for the characteristic
    surfaces; the solution that is the pose shown: :math:`\psi` to :math:`10^{-6}`, r and g to
    :math:`10^{-6}` of the size), so a Manipulator :math:`(kb, kd, kh)` at :math:`(\psi, kr, kg)`
    is shown with the verdicts of :math:`(b, d, h)` at :math:`(\psi, r, g)` (where the sliders'
    ranges hold :math:`kr` and :math:`kg`).

    Raises
    ------
    TypeError
        ``m`` not a Manipulator (or None), a value that is not a real number.
    ValueError
        A value outside its slider's range.
    """

    title = "Assembly modes: aspect and label of a pose (Section V, Figures 8-10)"
    figsize = (11.0, 3.6)

    def __init__(self, m=None, psi=GOAL_DEGREES[0], r=GOAL_DEGREES[1], g=GOAL_DEGREES[2]):
        self.manipulator = manipulator_or_example(m)
        controls = {
            "psi": slider("ψ (°)", 0.0, -90.0, 89.0, 1.0, fmt=".0f"),
            "r": slider("r", 1.0, -2.0, 2.0, 0.05),
            "g": slider("g", 1.0, -2.0, 2.0, 0.05),
        }
        set_checked(controls, {"psi": psi, "r": r, "g": g})
        super().__init__(controls)

    def _make_axes(self, fig):
        axes = fig.subplots(1, 3)
        fig.subplots_adjust(left=0.02, right=0.99, bottom=0.12, top=0.86, wspace=0.3)
        for ax in (axes[0], axes[2]):  # drawings of the manipulator: no ticks (and less to draw)
            ax.xaxis.set_major_locator(NullLocator())
            ax.yaxis.set_major_locator(NullLocator())
        return list(axes)

    def render(self, values):
        m = self.manipulator
        psi, r, g = float(values["psi"]) * DEG, float(values["r"]), float(values["g"])
        self._clear()
        rho_sq = m.leg_lengths_squared(psi, r, g)
        nu, delta = nu_delta_from_joint(rho_sq)
        self.shown = {"rho_sq": rho_sq, "delta": delta, "nu": float(nu)}
        lines = self._render_pose(values, psi, r, g)
        self._render_section(float(nu), delta)
        lines.append(self._render_modes(classified_solutions(m, rho_sq), (psi, r, g)))
        return lines

    def _render_pose(self, values, psi, r, g):
        """The manipulator at the pose, its aspect and label; the status lines."""
        m, ax = self.manipulator, self.axes[0]
        rho_sq, delta, nu = self.shown["rho_sq"], self.shown["delta"], self.shown["nu"]
        label, aspect = self._classify(m, psi, r, g)
        self.shown.update(label=label, aspect=aspect)
        plotting.draw_manipulator(ax, m, (psi, r, g), fontsize=9, mathtext=False)
        head = f"ψ = {values['psi']:.0f}°, r = {r:.2f}, g = {g:.2f}"
        if aspect is None:
            ax.set_title(head + ": singular", fontsize=10, color="darkred")
        else:
            ax.set_title(f"{head}\naspect {aspect:+d}, label {label}", fontsize=10)
        lines = [
            f"pose (ψ, r, g) = ({values['psi']:.0f}°, {r:.3g}, {g:.3g}): "
            f"ρ² = ({rho_sq[0]:.4g}, {rho_sq[1]:.4g}, {rho_sq[2]:.4g}), ν = {nu:.4g}, "
            f"(δ2, δ3) = ({delta[0]:.4g}, {delta[1]:.4g})"
        ]
        if aspect is not None:
            lines.append(f"aspect {aspect:+d}, label {label}")
        p = canonical_pose(psi, r, g)
        # within singular_tolerance(m), as assembly_modes.require_regular: relative to the size of m
        on_characteristic = bool(np.min(np.abs(characteristic_r(m, p[0]) - p[1])) < singular_tolerance(m))
        self.shown["on_characteristic"] = on_characteristic
        if on_characteristic and aspect is not None:
            lines.append(
                "the pose is on a characteristic surface, the boundary between two labels "
                "(its joint point is on S1): the label there is a convention"
            )
        return lines

    def _render_section(self, nu, delta):
        """The section through the pose's joint point, the point marked."""
        ax = self.axes[1]
        plotting.draw_nu_section(ax, self.manipulator, nu, labels=True, legend=False)
        ax.set_xlabel("δ2")
        ax.set_ylabel("δ3")
        ax.plot(*delta, marker="*", color="k", ms=12, ls="none", zorder=5)
        ax.set_title(f"section ν = {nu:.3g}, the pose's joint point ★", fontsize=10)

    def _render_modes(self, solutions, pose):
        """Every solution of the direct kinematics, tagged with its label and aspect; the status line."""
        m, ax = self.manipulator, self.axes[2]
        current = np.array(canonical_pose(*pose), dtype=float)
        size = m.size
        same = _SAME_POSE * np.array([1.0, size, size])  # psi, r, g
        solutions = [{**s, "current": bool(np.allclose(s["pose"], current, atol=same))} for s in solutions]
        self.shown["solutions"] = solutions
        self.shown["joint_point_singular"] = any(s["aspect"] is None for s in solutions)
        for i, s in enumerate(solutions):
            colour = _LABEL_COLOURS[s["label"]] if s["label"] is not None else "k"
            plotting.draw_manipulator(
                ax,
                m,
                s["pose"],
                color=colour,
                label_points=False,
                alpha=1.0 if s["current"] else 0.45,
                base=i == 0,
            )
            centre = m.platform(*s["pose"]).mean(axis=0)
            tag = "S" if s["aspect"] is None else f"{s['label']}{'+' if s['aspect'] > 0 else '−'}"
            plotting.style.centred_text(
                ax, centre, tag, 9, fontweight="bold" if s["current"] else "normal", color=colour
            )
        ax.set_title(f"{len(solutions)} assembly modes at these leg lengths", fontsize=10)
        plural = "" if len(solutions) == 1 else "s"
        return f"{len(solutions)} solution{plural} of the direct kinematics: " + "; ".join(
            f"ψ = {s['pose'][0] / DEG:.1f}°, r = {s['pose'][1] + 0.0:.3g}, g = {s['pose'][2] + 0.0:.3g} → "
            + ("singular" if s["aspect"] is None else f"aspect {s['aspect']:+d}, label {s['label']}")
            + (" (this pose)" if s["current"] else "")
            for s in solutions
        )

    def _classify(self, m, psi, r, g):
        """(label, aspect) of a pose (:func:`classify_pose`), or (None, None) with a message if singular."""
        c = classify_pose(m, (psi, r, g))
        if c["singular"] is not None:
            where = (
                "on Σ2 (g = 0)"
                if c["singular"] == "Sigma2"
                else f"on Σ1 (r = r_Γ(ψ) = {critical_r(m, psi):.4g})"
            )
            self.message = (
                f"this pose is singular, {where}: it belongs to no aspect and has no "
                f"label; the direct kinematics has a multiple solution here"
            )
        return c["label"], c["aspect"]


def assembly_mode_explorer(m=None, psi=GOAL_DEGREES[0], r=GOAL_DEGREES[1], g=GOAL_DEGREES[2]):
    """Live explorer of a pose's aspect, label and assembly modes; see :class:`AssemblyModeExplorer`.

    ``psi`` is in degrees, in [-90, 89]; ``r`` and ``g`` in [-2, 2].

    Returns
    -------
    ipywidgets.VBox
        With the :class:`AssemblyModeExplorer` as ``.explorer``.
    """
    return AssemblyModeExplorer(m, psi, r, g).widget


def assembly_mode_player(frames=None, m=None, r=GOAL_DEGREES[1], g=GOAL_DEGREES[2]):
    """Offline player scrubbing psi over [-90°, 90°) at fixed r and g (each in [-2, 2]).

    Returns
    -------
    IPython.display.HTML
    """
    n = player_frames(frames)
    explorer = AssemblyModeExplorer(m, -90.0, r, g)
    r, g = explorer.controls["r"].value, explorer.controls["g"].value
    psis = np.linspace(-90.0, 90.0, n, endpoint=False)
    return player(explorer, [{"psi": float(p), "r": r, "g": g} for p in psis], interval=250)
