r"""The deltoid explorer: the curve :math:`C`, the jacobian curve :math:`\Gamma`, the bifurcation values.

Sections III-IV of the paper, for any base triangle :math:`(b, d, h)`. What
it shows comes from :mod:`symmetric3rpr.singularities` (:math:`C`,
:math:`\Gamma`, whether :math:`C` is a hypocycloid and its circle) and
:mod:`symmetric3rpr.cusps` (the cusp angles of equation (14), the
bifurcation values and the cusp count of a slice); it computes nothing itself
but the grids it samples them on.
"""

from __future__ import annotations

import numpy as np

from .. import plotting
from ..cusps import bifurcation_values, cusp_count
from ..example import GEOMETRY
from ..kinematics import Manipulator
from ..singularities import critical_r, cusp_angles, cusp_points, cusp_radii, deltoid_circle, is_hypocycloid
from ._base import DEG, Explorer, numbers_in_ranges, player, player_frames, set_checked, slider

__all__ = ["DeltoidExplorer", "deltoid_explorer", "deltoid_player"]


class DeltoidExplorer(Explorer):
    r"""The curve :math:`C`, the jacobian curve :math:`\Gamma` and the bifurcation values.

    Controls ``b`` and ``h`` (in :math:`[0, 2]`), ``d`` (in :math:`[-2, 2]`):
    the base triangle :math:`A_2 = (b, 0)`, :math:`A_3 = (d, h)`. Panels:
    :math:`C` in the :math:`(\delta_2, \delta_3)` plane with its three cusps
    (and its circle when it is a hypocycloid, :func:`is_hypocycloid`);
    :math:`\Gamma` in the :math:`(\psi, r)` plane (equation (11)) with the
    cusp angles of equation (14); the number of cusps of the slice
    :math:`\rho_1^2 = c` as a function of :math:`c`, which jumps at
    :math:`\beta_1, \beta_2, \beta_3` (Section IV). At :math:`b = 0` or
    :math:`h = 0` (a degenerate triangle) the status line says so.

    Raises
    ------
    TypeError, ValueError
        A value that is not a real number, or outside its slider's range.
    """

    title = "The curve C, the jacobian curve Gamma and the bifurcation values (Sections III-IV)"
    figsize = (10.5, 3.3)

    def __init__(self, b=GEOMETRY[0], d=GEOMETRY[1], h=GEOMETRY[2]):
        controls = {
            "b": slider("b", GEOMETRY[0], 0.0, 2.0, 0.05),
            "d": slider("d", GEOMETRY[1], -2.0, 2.0, 0.05),
            "h": slider("h", GEOMETRY[2], 0.0, 2.0, 0.05),
        }
        set_checked(controls, {"b": b, "d": d, "h": h})
        super().__init__(controls)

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
        plotting.draw_deltoid(ax_c, m, show_cusps=True, show_circle=hypo)
        ax_c.set_xlabel("δ2")
        ax_c.set_ylabel("δ3")
        ax_c.set_title("C" + (" (hypocycloid)" if hypo else ""), fontsize=10)
        angles = cusp_angles(m)
        self._draw_gamma(ax_gamma, m, angles)
        beta = bifurcation_values(m)
        self._draw_cusp_count(ax_count, m, beta)

        self.shown = {
            "cusps": cusp_points(m),
            "cusp_angles": angles,
            "bifurcation_values": beta,
            "hypocycloid": hypo,
        }
        lines = [
            f"b = {m.b:g}, d = {m.d:g}, h = {m.h:g}: cusp angles ψ = "
            + ", ".join(f"{a / DEG:.2f}°" for a in angles),
            "bifurcation values β1, β2, β3 = " + ", ".join(f"{v:.4g}" for v in beta),
        ]
        if hypo:
            centre, radius = deltoid_circle(m)
            self.shown["circle"] = (centre, radius)
            lines.append(
                f"C is a hypocycloid inscribed in the circle of centre "
                f"({centre[0]:.4g}, {centre[1]:.4g}) and radius {radius:.4g}"
            )
        return lines

    @staticmethod
    def _draw_gamma(ax, m, angles):
        r"""The jacobian curve :math:`r = r_\Gamma(\psi)` (11) and its cusp angles (14)."""
        psi = np.linspace(-np.pi / 2, np.pi / 2, 241)
        ax.plot(psi, critical_r(m, psi), color=plotting.S1_COLOR, lw=1.5)
        ax.plot(angles, cusp_radii(m), "ko", ms=4)
        ax.set_xlim(-np.pi / 2, np.pi / 2)
        ax.set_xticks([-np.pi / 2, -np.pi / 4, 0, np.pi / 4, np.pi / 2], ["-π/2", "-π/4", "0", "π/4", "π/2"])
        ax.set_xlabel("ψ")
        ax.set_ylabel("r")
        ax.set_title("Γ: r = r_Γ(ψ), cusp angles (14)", fontsize=10)

    @staticmethod
    def _draw_cusp_count(ax, m, beta):
        r"""The number of cusps of the slice :math:`\rho_1^2 = c` against :math:`c` (Section IV)."""
        top = 1.25 * beta[2] + 0.5
        c = np.linspace(0.0, top, 400)
        ax.plot(c, cusp_count(m, c), color="k", lw=1.5, drawstyle="steps-post")
        for k, bk in enumerate(beta, start=1):
            ax.axvline(bk, color=plotting.BIFURCATION_COLORS[k - 1], ls="--", lw=1)
            ax.text(
                bk,
                3.05 + 0.12 * (k - 1),
                f" β{k}",
                fontsize=9,
                color=plotting.BIFURCATION_COLORS[k - 1],
                ha="left",
                va="bottom",
            )
        ax.set_xlim(0.0, top)
        ax.set_ylim(-0.2, 3.4)
        ax.set_yticks([0, 1, 2, 3])
        ax.set_xlabel("ρ1² = c")
        ax.set_title("cusps in the slice ρ1² = c", fontsize=10)


def deltoid_explorer(b=GEOMETRY[0], d=GEOMETRY[1], h=GEOMETRY[2]):
    """Live explorer of the curve C, Gamma and the bifurcation values; see :class:`DeltoidExplorer`.

    Returns
    -------
    ipywidgets.VBox
        With the :class:`DeltoidExplorer` as ``.explorer``.

    Raises
    ------
    TypeError, ValueError
        ``b``, ``h`` not a number in [0, 2], or ``d`` not a number in [-2, 2].
    """
    return DeltoidExplorer(b, d, h).widget


def deltoid_player(frames=None, b=GEOMETRY[0], h=GEOMETRY[2], d_range=(-1.0, 2.0)):
    """Offline player scrubbing d (b, h fixed): the curve C, Gamma, the bifurcation values.

    Parameters
    ----------
    frames : int, optional
        In [2, 500]; by default 30 (6 under test, :func:`~symmetric3rpr.widgets._base.running_under_test`).
    b, h : float
        In [0, 2], the ranges of the explorer's sliders.
    d_range : tuple of float
        Two numbers: the first and last d, in [-2, 2].

    Returns
    -------
    IPython.display.HTML
    """
    n = player_frames(frames)
    d0, d1 = numbers_in_ranges("d_range", d_range, [(-2.0, 2.0)] * 2, "(the first and last d)")
    explorer = DeltoidExplorer(b, d0, h)
    b, h = explorer.controls["b"].value, explorer.controls["h"].value
    ds = np.linspace(d0, d1, n)
    return player(explorer, [{"b": b, "d": float(d), "h": h} for d in ds], interval=200)
