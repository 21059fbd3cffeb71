r"""Interactive explorers of the paper's figures, for JupyterLab, and their kernel-free players.

Each explorer is a small class holding its controls (``ipywidgets`` sliders),
a matplotlib figure rendered to PNG bytes in an :class:`ipywidgets.Image`, a
status line (:class:`ipywidgets.HTML`) and an :meth:`~_Explorer.update`
method. The public functions return the container widget, with the explorer
object reachable as its ``.explorer`` attribute so that a test (or a reader)
can set the controls programmatically and read what is shown.

- :func:`deltoid_explorer`: the curve :math:`C` (Section III-A, Figure 3), the
  jacobian curve :math:`\Gamma` (equation (11)) and the bifurcation values
  :math:`\beta_1 \le \beta_2 \le \beta_3` (Section IV), for any :math:`(b, d, h)`.
- :func:`slice_explorer`: slices :math:`\rho_1^2 = c` of :math:`S_1` and
  :math:`S_2` (Figures 5-6) and sections :math:`\nu = k` (Figure 8).
- :func:`assembly_mode_explorer`: a pose :math:`(\psi, r, g)`, its aspect and
  label (Section V), its point in the :math:`(\delta_2, \delta_3)` plane and
  all the solutions of the direct kinematics at the same leg lengths.
- :func:`path_explorer`: :func:`symmetric3rpr.plan_path` from a start to a
  goal (Figure 11), animated.

Values where nothing exists (a degenerate manipulator, a level below the joint
space, a singular pose) are reported in the status line and in the figure,
never as a traceback. Drawing is done by :mod:`symmetric3rpr.plotting`.

In a static page there is no kernel: :func:`deltoid_player`,
:func:`slice_player`, :func:`assembly_mode_player` and :func:`path_player`
return an offline HTML animation (matplotlib ``jshtml``) that scrubs the main
parameter of each explorer.
"""

from __future__ import annotations

import contextlib
import html
import io
import os
import textwrap
import time

import ipywidgets as widgets
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator, NullLocator

from . import plotting
from .assembly_modes import start_with_label
from .coordinates import canonical_pose
from .cusps import cusp_angles, cusp_points, cusp_radii
from .kinematics import Manipulator
from .singularities import is_hypocycloid, singularity_distances
from .surfaces import lowest_nu

__all__ = [
    "running_under_test",
    "DeltoidExplorer",
    "SliceExplorer",
    "AssemblyModeExplorer",
    "PathExplorer",
    "deltoid_explorer",
    "slice_explorer",
    "assembly_mode_explorer",
    "path_explorer",
    "deltoid_player",
    "slice_player",
    "assembly_mode_player",
    "path_player",
]

_DEG = np.pi / 180.0
_SINGULAR_TOL = 1e-9  # |g| or |r - critical_r(psi)| below this: the pose is singular


def running_under_test() -> bool:
    """True when the environment variable ``SYMMETRIC3RPR_UNDER_TEST`` is set (and not "0").

    ``make nbmake`` sets it, so that notebooks keep their loops short (fewer
    player frames), as in Underactuated's ``running_as_notebook`` pattern.
    """
    return os.environ.get("SYMMETRIC3RPR_UNDER_TEST", "") not in ("", "0")


def _player_frames(frames):
    """Frames of a player: as asked, or 6 under test."""
    if frames is None:
        frames = 6 if running_under_test() else 30
    if not isinstance(frames, (int, np.integer)) or frames < 2:
        raise ValueError(f"frames must be an integer >= 2, got {frames!r}")
    return int(frames)


# ---------------------------------------------------------------- the common machinery
class _Explorer:
    """Controls, a figure shown as PNG bytes in an Image widget, a status line, :meth:`update`.

    Subclasses define ``_make_axes(fig)`` and ``render(values)``, which draws
    for a dict of control values and returns the status lines; a ValueError
    raised by the package while rendering becomes the message.
    """

    title = ""
    figsize = (9.0, 3.4)
    dpi = 72

    def __init__(self, controls):
        self.controls = dict(controls)
        self.figure = Figure(figsize=self.figsize, dpi=self.dpi)
        FigureCanvasAgg(self.figure)
        self.axes = self._make_axes(self.figure)
        for ax in self.axes:  # few ticks: text is most of the cost of a redraw
            for axis in (ax.xaxis, ax.yaxis):
                if isinstance(axis.get_major_locator(), MaxNLocator):
                    axis.get_major_locator().set_params(nbins=4)
        self.image = widgets.Image(format="png", layout=widgets.Layout(max_width="100%"))
        self.status = widgets.HTML()
        self.message = None  # why something is not shown, or None
        self.error = None  # an unexpected exception (a bug), kept for the tests
        self.status_lines = []
        self.last_update_seconds = float("nan")
        for control in self.controls.values():
            control.observe(self._on_change, names="value")
        self.widget = self._layout()
        self.widget.explorer = self
        self.update()

    # -- to be defined by each explorer
    def _make_axes(self, fig):
        raise NotImplementedError

    def render(self, values):
        raise NotImplementedError

    # -- shared
    def _layout(self):
        header = widgets.HTML(f"<b>{html.escape(self.title)}</b>")
        return widgets.VBox([header, *self._control_rows(), self.image, self.status])

    def _control_rows(self):
        return [widgets.HBox(list(self.controls.values()))]

    def values(self):
        """The current control values, a dict name -> value."""
        return {name: c.value for name, c in self.controls.items()}

    def set(self, **values):
        """Set several controls at once and update once (a test's or a script's entry point)."""
        with self._held():
            for name, value in values.items():
                self.controls[name].value = value
        self.update()

    @contextlib.contextmanager
    def _held(self):
        """Change controls without an update for each."""
        self._hold = True
        try:
            yield
        finally:
            self._hold = False

    _hold = False

    def _on_change(self, change):
        if not self._hold:
            self.update()

    def _clear(self):
        """Remove what was drawn but keep the axes (recreating their ticks is the slow part of a redraw)."""
        for ax in self.axes:
            for artist in [*ax.lines, *ax.patches, *ax.texts, *ax.collections, *ax.images]:
                artist.remove()
            if ax.legend_ is not None:
                ax.legend_.remove()
            ax.set_title("")
            ax.set_autoscale_on(True)
            ax.set_axis_on()

    def _rescale(self):
        """Limits from what is drawn now (autoscaling accumulates, so recompute it)."""
        for ax in self.axes:
            ax.relim()
            ax.autoscale_view()

    def _fail(self, text):
        """Show ``text`` instead of the drawing."""
        self._clear()
        for ax in self.axes:
            ax.set_axis_off()
        self.axes[0].text(
            0.0, 0.5, "\n".join(_wrap(text, 60)), transform=self.axes[0].transAxes,
            ha="left", va="center", fontsize=10, color="darkred",
        )

    def update(self):
        """Compute and redraw for the current control values; report in the status line."""
        start = time.perf_counter()
        self.message = None
        self.error = None
        for ax in self.axes:
            ax.set_axis_on()
        try:
            self.status_lines = list(self.render(self.values()))
            self._rescale()
        except ValueError as exc:  # the package's message for an impossible value
            self.message = str(exc)
            self.status_lines = []
            self._fail(self.message)
        except Exception as exc:  # a bug: shown in the widget, kept for the tests
            self.error = exc
            self.message = f"internal error ({type(exc).__name__}): {exc}"
            self.status_lines = []
            self._fail(self.message)
        self.image.value = self.png()
        self.status.value = self._status_html()
        self.last_update_seconds = time.perf_counter() - start

    def png(self):
        """The figure as PNG bytes (what the Image widget shows)."""
        buffer = io.BytesIO()
        self.figure.savefig(buffer, format="png", dpi=self.dpi, pil_kwargs={"compress_level": 1})
        return buffer.getvalue()

    @property
    def status_text(self):
        """The status line as plain text."""
        lines = list(self.status_lines)
        if self.message:
            lines.insert(0, self.message)
        return "\n".join(lines)

    def _status_html(self):
        parts = []
        if self.message:
            parts.append(f'<span style="color:#a00000"><b>{html.escape(self.message)}</b></span>')
        parts.extend(html.escape(line) for line in self.status_lines)
        return "<br>".join(parts)

    def _render_frame(self, values):
        """Render one frame of a player (no widgets involved); messages go into the figure."""
        for ax in self.axes:
            ax.set_axis_on()
        try:
            self.render(values)
            self._rescale()
        except ValueError as exc:
            self._fail(str(exc))

    def _ipython_display_(self):  # pragma: no cover - display hook
        from IPython.display import display

        display(self.widget)


def _wrap(text, width):
    return textwrap.wrap(text, width) or [""]


def _slider(description, value, lo, hi, step, fmt=".2f"):
    return widgets.FloatSlider(
        value=value, min=lo, max=hi, step=step, description=description,
        readout_format=fmt, continuous_update=True,
        style={"description_width": "initial"}, layout=widgets.Layout(width="260px"),
    )


def _manipulator(m):
    if m is None:
        return Manipulator(1.0, 0.0, 1.0)
    if not isinstance(m, Manipulator):
        raise ValueError(f"m must be a Manipulator (or None for the paper's example), got {m!r}")
    return m


def _player(explorer, frame_values, interval):
    """An offline jshtml player: ``explorer.render`` at each dict of ``frame_values``."""
    from IPython.display import HTML
    from matplotlib.animation import FuncAnimation

    def frame(i):
        explorer._render_frame(frame_values[i])
        return []

    anim = FuncAnimation(explorer.figure, frame, frames=len(frame_values), interval=interval,
                         blit=False, repeat=True)
    return HTML(plotting.animation_html(anim))




# ---------------------------------------------------------------- the deltoid explorer
class DeltoidExplorer(_Explorer):
    r"""The curve :math:`C`, the jacobian curve :math:`\Gamma` and the bifurcation values.

    Controls ``b``, ``d``, ``h`` (the base triangle :math:`A_2 = (b, 0)`,
    :math:`A_3 = (d, h)`). Panels: :math:`C` in the :math:`(\delta_2, \delta_3)`
    plane with its three cusps (and its circle when it is a hypocycloid,
    :func:`is_hypocycloid`); :math:`\Gamma` in the :math:`(\psi, r)` plane
    (equation (11)) with the cusp angles of equation (14); the number of
    cusps of the slice :math:`\rho_1^2 = c` as a function of :math:`c`, which
    jumps at :math:`\beta_1, \beta_2, \beta_3` (Section IV).
    """

    title = "The curve C, the jacobian curve Gamma and the bifurcation values (Sections III-IV)"
    figsize = (10.5, 3.3)

    def __init__(self, b=1.0, d=0.0, h=1.0):
        super().__init__({
            "b": _slider("b", b, 0.0, 2.0, 0.05),
            "d": _slider("d", d, -2.0, 2.0, 0.05),
            "h": _slider("h", h, 0.0, 2.0, 0.05),
        })

    def _make_axes(self, fig):
        axes = fig.subplots(1, 3, gridspec_kw={"width_ratios": [1.1, 1.2, 1.0]})
        fig.subplots_adjust(left=0.06, right=0.98, bottom=0.16, top=0.86, wspace=0.32)
        return list(axes)

    def render(self, values):
        m = Manipulator(values["b"], values["d"], values["h"])  # ValueError if b <= 0 or h = 0
        self.manipulator = m
        ax_c, ax_gamma, ax_count = self.axes
        self._clear()
        hypo = is_hypocycloid(m, tol=1e-6)
        drawn = plotting.draw_deltoid(ax_c, m, show_cusps=True, show_circle=hypo)
        ax_c.set_xlabel("δ2")
        ax_c.set_ylabel("δ3")
        ax_c.set_title("C" + (" (hypocycloid)" if hypo else ""), fontsize=10)

        psi = np.linspace(-np.pi / 2, np.pi / 2, 241)
        ax_gamma.plot(psi, m.critical_r(psi), color=plotting.S1_COLOR, lw=1.5)
        angles, radii = cusp_angles(m), cusp_radii(m)
        ax_gamma.plot(angles, radii, "ko", ms=4)
        ax_gamma.set_xlim(-np.pi / 2, np.pi / 2)
        ax_gamma.set_xticks([-np.pi / 2, -np.pi / 4, 0, np.pi / 4, np.pi / 2],
                            ["-π/2", "-π/4", "0", "π/4", "π/2"])
        ax_gamma.set_xlabel("ψ")
        ax_gamma.set_ylabel("r")
        ax_gamma.set_title("Γ: r = r_Γ(ψ), cusp angles (14)", fontsize=10)

        beta = m.bifurcation_values()
        top = 1.25 * beta[2] + 0.5
        c = np.linspace(0.0, top, 400)
        ax_count.plot(c, m.cusp_count(c), color="k", lw=1.5, drawstyle="steps-post")
        for k, bk in enumerate(beta, start=1):
            ax_count.axvline(bk, color=plotting.BIFURCATION_COLORS[k - 1], ls="--", lw=1)
            ax_count.text(bk, 3.05 + 0.12 * (k - 1), f" β{k}", fontsize=8,
                          color=plotting.BIFURCATION_COLORS[k - 1], ha="left", va="bottom")
        ax_count.set_xlim(0.0, top)
        ax_count.set_ylim(-0.2, 3.4)
        ax_count.set_yticks([0, 1, 2, 3])
        ax_count.set_xlabel("ρ1² = c")
        ax_count.set_title("cusps in the slice ρ1² = c", fontsize=10)

        self.shown = {"cusps": cusp_points(m), "cusp_angles": angles, "bifurcation_values": beta,
                      "hypocycloid": hypo}
        lines = [
            f"b = {m.b:g}, d = {m.d:g}, h = {m.h:g}: cusp angles ψ = "
            + ", ".join(f"{a / _DEG:.2f}°" for a in angles),
            "bifurcation values β1, β2, β3 = " + ", ".join(f"{v:.4g}" for v in beta),
        ]
        if hypo and drawn["circle"] is not None:
            circle = np.asarray(drawn["circle"].get_xydata())[:-1]  # closed: last = first
            centre = circle.mean(axis=0)
            radius = float(np.hypot(*(circle[0] - centre)))
            self.shown["circle"] = (centre, radius)
            lines.append(f"C is a hypocycloid inscribed in the circle of centre "
                         f"({centre[0]:.4g}, {centre[1]:.4g}) and radius {radius:.4g}")
        return lines


# ---------------------------------------------------------------- the slice explorer
class SliceExplorer(_Explorer):
    r"""Slices :math:`\rho_1^2 = c` (Figures 5-6) and sections :math:`\nu = k` (Figure 8).

    Controls ``rho1_sq`` and ``nu``. The left panel draws :math:`S_1` (blue)
    and :math:`S_2` (red) cut at :math:`\rho_1^2 = c` in the
    :math:`(\rho_2^2, \rho_3^2)` plane with the cusps of the slice, whose
    number is compared with :meth:`Manipulator.cusp_count` (Section IV). The
    right panel draws the section :math:`\nu = k` in the
    :math:`(\delta_2, \delta_3)` plane with the labels 0-3 of Section V; it is
    empty (a message) below :func:`lowest_nu`.
    """

    title = "Slices rho1^2 = c of S1 and S2 (Figures 5-6) and sections nu = k (Figure 8)"
    figsize = (9.0, 3.9)

    def __init__(self, m=None, rho1_sq=1.0, nu=8.0):
        self.manipulator = _manipulator(m)
        beta3 = float(self.manipulator.bifurcation_values()[2])
        c_max = float(np.ceil(max(8.0, 2.5 * beta3)))
        nu_max = float(np.ceil(max(16.0, 3.0 * c_max)))
        super().__init__({
            "rho1_sq": _slider("ρ1²", rho1_sq, 0.0, c_max, 0.05),
            "nu": _slider("ν", nu, 0.0, nu_max, 0.1),
        })

    def _make_axes(self, fig):
        axes = fig.subplots(1, 2)
        fig.subplots_adjust(left=0.07, right=0.98, bottom=0.13, top=0.88, wspace=0.25)
        return list(axes)

    def render(self, values):
        m = self.manipulator
        c, k = float(values["rho1_sq"]), float(values["nu"])
        ax_s, ax_nu = self.axes
        self._clear()
        lines, self.shown = [], {}

        drawn = plotting.draw_slice(ax_s, m, c, legend=False)
        ax_s.set_xlabel("ρ2²")
        ax_s.set_ylabel("ρ3²")
        expected = m.cusp_count(c)
        beta = m.bifurcation_values()
        self.shown.update(cusps_drawn=drawn, cusp_count=expected)
        ax_s.set_title(f"ρ1² = {c:.2f}: {drawn} cusp{'s' if drawn != 1 else ''}", fontsize=10)
        at_beta = np.isclose(c, beta, rtol=1e-9, atol=1e-12)
        line = (f"slice ρ1² = {c:.3g} (S1 blue, S2 red): {drawn} cusp(s) drawn; "
                f"Section IV counts {expected} "
                f"(β = {', '.join(f'{v:.4g}' for v in beta)})")
        if at_beta.any():
            line += "; c is a bifurcation value: the cusp there is the origin of its half-line"
        elif drawn != expected:
            line += " — MISMATCH"
        lines.append(line)

        nu_min = lowest_nu(m)
        self.shown["lowest_nu"] = nu_min
        if k < nu_min:
            ax_nu.set_axis_off()
            text = (f"ν = {k:.3g} is below the joint space: every pose has "
                    f"ρ1² + ρ2² + ρ3² ≥ {nu_min:.4g}, so the section is empty")
            ax_nu.text(0.5, 0.5, "\n".join(_wrap(text, 40)), transform=ax_nu.transAxes,
                       ha="center", va="center", color="darkred", fontsize=10)
            self.shown["section_empty"] = True
            self.message = text
        else:
            plotting.draw_nu_section(ax_nu, m, k, labels=True, legend=False)
            ax_nu.set_xlabel("δ2")
            ax_nu.set_ylabel("δ3")
            inside = self._cusps_inside(m, k)
            self.shown.update(section_empty=False, cusps_in_section=inside)
            ax_nu.set_title(f"section ν = {k:.2f}", fontsize=10)
            lines.append(f"section ν = {k:.3g}: {inside} of the 3 cusps of C lie in the joint space "
                         f"(ν ≥ {nu_min:.4g} is needed for a section to exist)")
        return lines

    @staticmethod
    def _cusps_inside(m, k):
        r"""Cusps of :math:`C` in the section :math:`\nu = k`: where :math:`\rho_1^2 \ge 4 r_\mathrm{cusp}^2`."""
        delta = cusp_points(m)
        rho1_sq = (k - 4.0 * delta.sum(axis=-1)) / 3.0
        return int(np.sum(rho1_sq >= 4.0 * cusp_radii(m) ** 2))


# ---------------------------------------------------------------- the assembly-mode explorer
_LABEL_COLOURS = ("tab:gray", "tab:orange", "tab:purple", "tab:brown")


class AssemblyModeExplorer(_Explorer):
    r"""A pose, its aspect and label, its joint point, and all the assembly modes there.

    Controls ``psi`` (degrees, :math:`[-90°, 90°)`), ``r`` and ``g``. Panels:
    the manipulator at the pose; the section :math:`\nu = \rho_1^2 + \rho_2^2 +
    \rho_3^2` of the pose with its point :math:`(\delta_2, \delta_3)` marked
    (Section V); every real solution of the direct kinematics at the same leg
    lengths, with its label and aspect.
    """

    title = "Assembly modes: aspect and label of a pose (Section V, Figures 8-10)"
    figsize = (11.0, 3.6)

    def __init__(self, m=None, psi=45.0, r=1.1, g=0.4):
        self.manipulator = _manipulator(m)
        super().__init__({
            "psi": _slider("ψ (°)", psi, -90.0, 89.0, 1.0, fmt=".0f"),
            "r": _slider("r", r, -2.0, 2.0, 0.05),
            "g": _slider("g", g, -2.0, 2.0, 0.05),
        })

    def _make_axes(self, fig):
        axes = fig.subplots(1, 3)
        fig.subplots_adjust(left=0.02, right=0.99, bottom=0.12, top=0.86, wspace=0.3)
        for ax in (axes[0], axes[2]):  # drawings of the manipulator: no ticks (and less to draw)
            ax.xaxis.set_major_locator(NullLocator())
            ax.yaxis.set_major_locator(NullLocator())
        return list(axes)

    def render(self, values):
        m = self.manipulator
        psi, r, g = float(values["psi"]) * _DEG, float(values["r"]), float(values["g"])
        ax_pose, ax_plane, ax_modes = self.axes
        self._clear()
        lines = []
        rho_sq = m.leg_lengths_squared(psi, r, g)
        delta = m.deltas(psi, r)
        nu = float(rho_sq.sum())
        self.shown = {"rho_sq": rho_sq, "delta": delta, "nu": nu}

        label, aspect = self._classify(m, psi, r, g)
        self.shown.update(label=label, aspect=aspect)
        plotting.draw_manipulator(ax_pose, m, (psi, r, g), fontsize=9, mathtext=False)
        head = f"ψ = {values['psi']:.0f}°, r = {r:.2f}, g = {g:.2f}"
        if aspect is None:
            ax_pose.set_title(head + ": singular", fontsize=10, color="darkred")
        else:
            ax_pose.set_title(f"{head}\naspect {aspect:+d}, label {label}", fontsize=10)
        lines.append(f"pose (ψ, r, g) = ({values['psi']:.0f}°, {r:.3g}, {g:.3g}): "
                     f"ρ² = ({rho_sq[0]:.4g}, {rho_sq[1]:.4g}, {rho_sq[2]:.4g}), ν = {nu:.4g}, "
                     f"(δ2, δ3) = ({delta[0]:.4g}, {delta[1]:.4g})")
        if aspect is not None:
            lines.append(f"aspect {aspect:+d}, label {label}")
        p = canonical_pose(psi, r, g)
        on_characteristic = bool(np.min(np.abs(m.characteristic_r(p[0]) - p[1])) < _SINGULAR_TOL)
        self.shown["on_characteristic"] = on_characteristic
        if on_characteristic and aspect is not None:
            lines.append("the pose is on a characteristic surface, the boundary between two labels "
                         "(its joint point is on S1): the label there is a convention")

        plotting.draw_nu_section(ax_plane, m, nu, labels=True, legend=False)
        ax_plane.set_xlabel("δ2")
        ax_plane.set_ylabel("δ3")
        ax_plane.plot(*delta, marker="*", color="k", ms=12, ls="none", zorder=5)
        ax_plane.set_title(f"section ν = {nu:.3g}, the pose's joint point ★", fontsize=10)

        solutions = self._solutions(m, rho_sq)
        self.shown["solutions"] = solutions
        self.shown["joint_point_singular"] = any(s["aspect"] is None for s in solutions)
        for i, s in enumerate(solutions):
            colour = _LABEL_COLOURS[s["label"]] if s["label"] is not None else "k"
            plotting.draw_manipulator(ax_modes, m, s["pose"], color=colour, label_points=False,
                                      alpha=1.0 if s["current"] else 0.45, base=i == 0)
            centre = m.platform(*s["pose"]).mean(axis=0)
            tag = "S" if s["aspect"] is None else f"{s['label']}{'+' if s['aspect'] > 0 else '−'}"
            ax_modes.text(*centre, tag, ha="center", va="center", fontsize=9,
                          fontweight="bold" if s["current"] else "normal", color=colour)
        ax_modes.set_title(f"{len(solutions)} assembly modes at these leg lengths", fontsize=10)
        plural = "" if len(solutions) == 1 else "s"
        lines.append(f"{len(solutions)} solution{plural} of the direct kinematics: " + "; ".join(
            f"ψ = {s['pose'][0] / _DEG:.1f}°, r = {s['pose'][1] + 0.0:.3g}, g = {s['pose'][2] + 0.0:.3g} → "
            + ("singular" if s["aspect"] is None else f"aspect {s['aspect']:+d}, label {s['label']}")
            + (" (this pose)" if s["current"] else "")
            for s in solutions))
        return lines

    def _classify(self, m, psi, r, g):
        """(label, aspect) of a pose, or (None, None) with a message if it is singular."""
        gap_g, gap_r = singularity_distances(m, [psi, r, g])
        if gap_g < _SINGULAR_TOL or gap_r < _SINGULAR_TOL:
            where = ("on Σ2 (g = 0)" if gap_g < _SINGULAR_TOL else
                     f"on Σ1 (r = r_Γ(ψ) = {m.critical_r(psi):.4g})")
            self.message = (f"this pose is singular, {where}: it belongs to no aspect and has no "
                            f"label; the direct kinematics has a multiple solution here")
            return None, None
        return int(m.assembly_mode_label(psi, r, g)), int(m.aspect(psi, r, g))

    def _solutions(self, m, rho_sq):
        """The distinct real solutions of the direct kinematics at ``rho_sq``, classified."""
        poses = m.direct_kinematics(rho_sq)
        poses = poses[np.isfinite(poses[:, 0])]
        distinct = []
        for p in poses:
            if not any(np.allclose(p, q, atol=1e-9) for q in distinct):
                distinct.append(p)
        current = np.array(canonical_pose(*self._pose_values())).astype(float)
        out = []
        for p in distinct:
            gap = singularity_distances(m, p)
            if gap.min() < 1e-7:
                label = aspect = None
            else:
                label = int(m.assembly_mode_label(*p))
                aspect = int(m.aspect(*p))
            out.append({"pose": tuple(float(v) for v in p), "label": label, "aspect": aspect,
                        "current": bool(np.allclose(p, current, atol=1e-6))})
        return out

    def _pose_values(self):
        v = self._values_now
        return v["psi"] * _DEG, v["r"], v["g"]

    def values(self):
        self._values_now = super().values()
        return self._values_now

    def _render_frame(self, values):
        self._values_now = values
        _Explorer._render_frame(self, values)


# ---------------------------------------------------------------- the path explorer
class PathExplorer(_Explorer):
    r"""A planned path from a start to a goal (Section V, Figure 11), played sample by sample.

    Controls: ``start_by`` (``"label"`` or ``"pose"``), ``start_label``
    (0-3: a start of that label in the goal's aspect, :func:`start_with_label`),
    ``start_psi`` (degrees), ``start_r``, ``start_g``, ``goal_psi`` (degrees),
    ``goal_r``, ``goal_g``, and ``frame`` (the sample shown, driven by a play
    control). A change of start or goal runs :func:`symmetric3rpr.plan_path`;
    a change of frame only redraws the moving parts. Panels: the manipulator
    at the current sample; the path in the :math:`(\delta_2, \delta_3)` plane at
    the working level; the distances :math:`|g|` and :math:`|r - r_\Gamma(\psi)|`
    to the critical surfaces along the path (:func:`singularity_distances`).
    """

    title = "Planning a non-singular change of assembly mode (Section V, Figure 11)"
    figsize = (11.0, 3.6)
    max_frames = 120

    def __init__(self, m=None, start_label=3, goal=(45.0, 1.1, 0.4)):
        from .planning import example_start

        self.manipulator = m = _manipulator(m)
        self.plan = None
        self._plan_key = None
        self._dynamic = []
        self._background = None  # the static panels, rendered, for the frames to be drawn over
        start = example_start(m) if m == Manipulator(1.0, 0.0, 1.0) else np.array([0.0, 0.5, 0.5])
        self.play = widgets.Play(value=0, min=0, max=1, step=1, interval=80, description="play")
        controls = {
            "start_by": widgets.ToggleButtons(options=["label", "pose"], value="label",
                                              description="start by", style={"button_width": "60px"}),
            "start_label": widgets.ToggleButtons(options=[0, 1, 2, 3], value=start_label,
                                                 description="start label",
                                                 style={"button_width": "36px"}),
            "start_psi": _slider("start ψ (°)", round(float(start[0]) / _DEG, 6), -90.0, 89.0, 1.0, ".0f"),
            "start_r": _slider("start r", float(start[1]), -2.0, 2.0, 0.01),
            "start_g": _slider("start g", float(start[2]), -2.0, 2.0, 0.01),
            "goal_psi": _slider("goal ψ (°)", goal[0], -90.0, 89.0, 1.0, ".0f"),
            "goal_r": _slider("goal r", goal[1], -2.0, 2.0, 0.05),
            "goal_g": _slider("goal g", goal[2], -2.0, 2.0, 0.05),
            "frame": widgets.IntSlider(value=0, min=0, max=1, description="sample",
                                       continuous_update=True),
        }
        for name in ("start_psi", "start_r", "start_g", "goal_psi", "goal_r", "goal_g"):
            controls[name].continuous_update = False  # re-plan when the slider is released
        widgets.jslink((self.play, "value"), (controls["frame"], "value"))
        super().__init__(controls)

    def planning_controls(self):
        """The names of the controls whose change re-plans."""
        return [name for name in self.controls if name != "frame"]

    def _control_rows(self):
        c = self.controls
        return [
            widgets.HBox([c["start_by"], c["start_label"]]),
            widgets.HBox([c["start_psi"], c["start_r"], c["start_g"]]),
            widgets.HBox([c["goal_psi"], c["goal_r"], c["goal_g"]]),
            widgets.HBox([self.play, c["frame"]]),
        ]

    def _make_axes(self, fig):
        axes = fig.subplots(1, 3, gridspec_kw={"width_ratios": [1.0, 1.0, 1.1]})
        fig.subplots_adjust(left=0.05, right=0.98, bottom=0.13, top=0.86, wspace=0.3)
        return list(axes)

    def _start_and_goal(self, values):
        m = self.manipulator
        goal = np.array([values["goal_psi"] * _DEG, values["goal_r"], values["goal_g"]])
        by_label = values["start_by"] == "label"
        self.controls["start_label"].disabled = not by_label
        for name in ("start_psi", "start_r", "start_g"):
            self.controls[name].disabled = by_label
        if by_label:
            aspect = m.aspect(*goal)  # ValueError (a message) if the goal is singular
            start = start_with_label(m, aspect, int(values["start_label"]))
        else:
            start = np.array([values["start_psi"] * _DEG, values["start_r"], values["start_g"]])
        for name, pose in (("start", start), ("goal", goal)):
            _check_regular(m, name, pose)
        return start, goal

    def render(self, values):
        m = self.manipulator
        key = tuple(values[name] for name in self.planning_controls())
        if key != self._plan_key or self.plan is None:
            self._plan_key, self.plan = key, None
            self._clear()
            self._dynamic = []
            start, goal = self._start_and_goal(values)
            from .planning import plan_path

            try:
                self.plan = plan_path(m, start, goal)
            except ValueError:
                self._plan_key = None  # try again on the next change
                raise
            self._draw_static(self.plan)
            self._set_frames(len(self.plan))
            values = self.values()
        return self._draw_frame(self.plan, int(values["frame"]))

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
        m = self.manipulator
        ax_pose, ax_plane, ax_dist = self.axes
        # Fixed limits for the manipulator: everything it sweeps along the path.
        plotting.fit_to_poses(ax_pose, m, plan.poses, pad=0.08, labels=("x", "y"))
        _draw_plan_in_plane(ax_plane, m, plan)
        ax_plane.relim()
        ax_plane.autoscale_view()
        ax_plane.set_aspect("equal", adjustable="box")
        ax_plane.set_autoscale_on(False)  # fixed limits: the frames are drawn over a saved background
        dist = singularity_distances(m, plan.poses)
        self.distances = dist
        s = np.arange(len(plan))
        ax_dist.plot(s, dist[:, 0], color=plotting.S2_COLOR, lw=1.5)
        ax_dist.plot(s, dist[:, 1], color=plotting.S1_COLOR, lw=1.5)
        for k in np.flatnonzero(np.diff(plan.phase)):
            ax_dist.axvline(k + 0.5, color="0.6", lw=0.8, ls=":")
        ax_dist.set_ylim(0.0, 1.08 * float(np.max(dist)))
        ax_dist.set_xlim(0, len(plan) - 1)
        ax_dist.set_xlabel("sample")
        ax_dist.set_title("distances: |g| to Σ2 (red), |r − r_Γ(ψ)| to Σ1 (blue)", fontsize=9)
        self._background = None

    def _draw_frame(self, plan, frame):
        m = self.manipulator
        ax_pose, ax_plane, ax_dist = self.axes
        for artist in self._dynamic:
            artist.remove()
        self._dynamic = []
        i = int(self.frames[min(max(frame, 0), len(self.frames) - 1)])
        pose = plan.poses[i]
        before = set(ax_pose.get_children())
        plotting.draw_manipulator(ax_pose, m, pose, label_points=False)
        self._dynamic += [a for a in ax_pose.get_children() if a not in before]
        self._dynamic += ax_plane.plot(*plan.delta[i], "o", color="k", ms=7, zorder=7)
        self._dynamic.append(ax_dist.axvline(i, color="k", lw=1.0))
        phase = ("rising along (1, 1, 1)", "at the working level", "coming down")[plan.phase[i]]
        self._dynamic.append(ax_pose.text(  # a title that moves with the frames
            0.5, 1.02, f"sample {i + 1}/{len(plan)}: label {plan.labels[i]}, {phase}",
            transform=ax_pose.transAxes, ha="center", va="bottom", fontsize=10))
        dist = self.distances
        self.shown = {"sample": i, "pose": pose, "label": int(plan.labels[i]),
                      "min_distances": dist.min(axis=0), "plan": plan}
        return [
            f"plan: start label {plan.start_label} → goal label {plan.goal_label}, aspect {plan.aspect:+d}, "
            f"working level ν = {plan.nu:.4g}, {len(plan)} samples",
            f"smallest distances along the way: |g| ≥ {dist[:, 0].min():.3g} (to Σ2), "
            f"|r − r_Γ(ψ)| ≥ {dist[:, 1].min():.3g} (to Σ1); min |det J| = {plan.min_abs_det:.3g}",
            f"sample {i + 1}: ψ = {pose[0] / _DEG:.1f}°, r = {pose[1]:.3f}, g = {pose[2]:.3f}, "
            f"label {plan.labels[i]}, ν = {plan.nu_samples[i]:.4g}",
        ]

    def _clear(self):
        super()._clear()
        self._dynamic = []
        self._background = None

    def _fail(self, text):
        self.plan = None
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
            canvas.draw()
            self._background = canvas.copy_from_bbox(self.figure.bbox)
            for artist in self._dynamic:
                artist.set_visible(True)
        else:
            canvas.restore_region(self._background)
        for artist in sorted(self._dynamic, key=lambda a: a.get_zorder()):
            artist.axes.draw_artist(artist)
        return _encode_png(canvas.buffer_rgba())


def _check_regular(m, name, pose):
    r"""ValueError (shown as the message) if a pose is singular or its joint point is on :math:`S_1`.

    A pose on a characteristic surface (:math:`r = c_\pm(\psi)`, Section V) is
    regular, but its joint point lies on :math:`C`, where another solution of
    the direct kinematics is singular and the label changes: no plan starts or
    ends there.
    """
    gap_g, gap_r = singularity_distances(m, pose)
    if gap_g < _SINGULAR_TOL:
        raise ValueError(f"the {name} pose is singular: g = 0, on Σ2. Move g away from 0")
    if gap_r < _SINGULAR_TOL:
        raise ValueError(f"the {name} pose is singular: r = r_Γ(ψ), on Σ1. Move r")
    p = canonical_pose(*pose)
    if np.min(np.abs(m.characteristic_r(p[0]) - p[1])) < 1e-6:
        raise ValueError(f"the {name} pose is on a characteristic surface: its joint point is on S1 "
                         f"(the curve C), the boundary between two labels. Move r or ψ")


def _encode_png(rgba):
    """PNG bytes of an RGBA buffer (fast compression: the images are small and short-lived)."""
    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(np.asarray(rgba)).save(buffer, format="png", compress_level=1)
    return buffer.getvalue()


def _draw_plan_in_plane(ax, m, plan):
    """The section at the plan's working level (Figure 8) and the path in it (Figure 11)."""
    plotting.draw_nu_section(ax, m, plan.nu, labels=True, legend=False, avoid=plan.delta[plan.travel])
    plotting.draw_path(ax, plan, annotate=False)
    ax.set_xlabel("δ2")
    ax.set_ylabel("δ3")
    ax.set_title(f"ν = {plan.nu:.4g}: start ■ (label {plan.start_label}), goal ★ (label {plan.goal_label})",
                 fontsize=9)


# ---------------------------------------------------------------- public functions
def deltoid_explorer(b=1.0, d=0.0, h=1.0):
    """Live explorer of the curve C, Gamma and the bifurcation values; see :class:`DeltoidExplorer`.

    Returns
    -------
    ipywidgets.VBox
        With the :class:`DeltoidExplorer` as ``.explorer``.
    """
    return DeltoidExplorer(b, d, h).widget


def slice_explorer(m=None, rho1_sq=1.0, nu=8.0):
    """Live explorer of slices rho1^2 = c and sections nu = k; see :class:`SliceExplorer`."""
    return SliceExplorer(m, rho1_sq, nu).widget


def path_explorer(m=None, start_label=3, goal=(45.0, 1.1, 0.4)):
    """Live explorer of planned paths; see :class:`PathExplorer`. ``goal`` is (psi in degrees, r, g)."""
    return PathExplorer(m, start_label, goal).widget


def assembly_mode_explorer(m=None, psi=45.0, r=1.1, g=0.4):
    """Live explorer of a pose's aspect, label and assembly modes; see :class:`AssemblyModeExplorer`.

    ``psi`` is in degrees.
    """
    return AssemblyModeExplorer(m, psi, r, g).widget


# ---------------------------------------------------------------- players
def deltoid_player(frames=None, b=1.0, h=1.0, d_range=(-1.0, 2.0)):
    """Offline player scrubbing d (b, h fixed): the curve C, Gamma, the bifurcation values.

    Returns
    -------
    IPython.display.HTML
    """
    n = _player_frames(frames)
    explorer = DeltoidExplorer(b, d_range[0], h)
    ds = np.linspace(d_range[0], d_range[1], n)
    return _player(explorer, [{"b": b, "d": float(d), "h": h} for d in ds], interval=200)


def slice_player(frames=None, m=None):
    """Offline player scrubbing rho1^2 (and nu with it): Figures 5-6 and 8."""
    n = _player_frames(frames)
    explorer = SliceExplorer(m)
    c_max = explorer.controls["rho1_sq"].max
    cs = np.linspace(0.0, 0.75 * c_max, n)
    nus = np.linspace(2.0, 14.0, n)
    return _player(explorer, [{"rho1_sq": float(c), "nu": float(k)} for c, k in zip(cs, nus, strict=True)],
                   interval=200)


def assembly_mode_player(frames=None, m=None, r=1.1, g=0.4):
    """Offline player scrubbing psi over [-90°, 90°) at fixed r and g."""
    n = _player_frames(frames)
    explorer = AssemblyModeExplorer(m, -90.0, r, g)
    psis = np.linspace(-90.0, 90.0, n, endpoint=False)
    return _player(explorer, [{"psi": float(p), "r": r, "g": g} for p in psis], interval=250)


def path_player(frames=None, m=None, start_label=3, goal=(45.0, 1.1, 0.4)):
    """Offline player of a planned path (by default the paper's example, Figure 11), sample by sample."""
    n = _player_frames(frames)
    explorer = PathExplorer(m, start_label, goal)
    if explorer.plan is None:
        raise ValueError(f"no plan to play: {explorer.message}")
    values = explorer.values()
    picks = np.unique(np.round(np.linspace(0, len(explorer.frames) - 1, n)).astype(int))
    return _player(explorer, [{**values, "frame": int(k)} for k in picks], interval=150)
