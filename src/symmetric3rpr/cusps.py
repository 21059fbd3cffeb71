r"""Cusps (Sections III-A and IV).

The curve :math:`C` has three cusps, at the angles of equation (14),
:math:`\tan 3\psi = (d^2 - bd - h^2)/((b - 2d)h)`. Over each, the critical
surface :math:`\Sigma_1` carries a line of cusps :math:`(\psi_\mathrm{cusp},
r_\mathrm{cusp}, g)`, whose image in the joint space is a half-line parallel to
:math:`(1, 1, 1)` starting at :math:`g = 0`, where
:math:`\rho_1^2 = 4 r_\mathrm{cusp}^2`: these are the bifurcation values.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from ._validation import finite_array
from .coordinates import wrap_psi
from .singularities import critical_r

__all__ = [
    "cusp_angles",
    "cusp_radii",
    "cusp_points",
    "bifurcation_values",
    "bifurcation_values_grid",
    "cusp_count",
]


def cusp_angles(m):
    r"""The three cusp angles :math:`\psi_\mathrm{cusp}`, equation (14).

    :math:`\psi_\mathrm{cusp} = \tfrac13 \arctan\frac{d^2 - bd - h^2}{(b - 2d)h} + k\frac{\pi}{3}
    \pmod{\pi}`, :math:`k = 0, 1, 2` (Section IV).

    Returns
    -------
    ndarray, shape (3,)
        Ascending, in :math:`[-\pi/2, \pi/2)`.
    """
    b, d, h = m.b, m.d, m.h
    base = np.arctan2(d * d - b * d - h * h, (b - 2 * d) * h) / 3.0
    return np.sort(wrap_psi(base + np.arange(3) * np.pi / 3.0))


def cusp_radii(m):
    r""":math:`r_\mathrm{cusp} = r_\Gamma(\psi_\mathrm{cusp})` (equation (11)) for the three cusp angles."""
    return critical_r(m, cusp_angles(m))


def cusp_points(m):
    r"""The three cusps of :math:`C` in the :math:`(\delta_2, \delta_3)` plane, array (3, 2)."""
    return m.deltas(cusp_angles(m), cusp_radii(m))


def bifurcation_values(m):
    r"""The bifurcation values :math:`\beta_1 \le \beta_2 \le \beta_3` (Section IV).

    They are the :math:`\rho_1^2 = 4 r_\mathrm{cusp}^2` of the origins of the
    three half-lines of cusps.

    Returns
    -------
    ndarray, shape (3,)
    """
    return np.sort(4.0 * cusp_radii(m) ** 2)


def bifurcation_values_grid(b, d, h):
    r"""The bifurcation values for arrays of geometries (the paper's Figure 7), shape (..., 3).

    The formulas of equations (11) and (14) used by :func:`bifurcation_values`
    broadcast over arrays of :math:`(b, d, h)`; this evaluates them on a whole
    grid at once.

    Parameters
    ----------
    b, d, h : array_like
        Geometries, broadcast together; :math:`b > 0`, :math:`h \neq 0`.
    """
    b, d, h = np.broadcast_arrays(*(finite_array(k, v) for k, v in (("b", b), ("d", d), ("h", h))))
    if np.any(b <= 0):
        raise ValueError("b must be positive (the length A1A2)")
    if np.any(h == 0):
        raise ValueError("h must be nonzero: h = 0 makes the base triangle flat")
    return bifurcation_values(SimpleNamespace(b=b[..., None], d=d[..., None], h=h[..., None]))


def cusp_count(m, rho1_sq):
    r"""Number of cusp points in the slice :math:`\rho_1^2 = c` of the joint space.

    0 for :math:`c < \beta_1`, 1 for :math:`\beta_1 < c < \beta_2`, 2 for
    :math:`\beta_2 < c < \beta_3`, 3 for :math:`c > \beta_3` (Section IV); at
    :math:`c = \beta_i` the cusp is the origin of its half-line and is not counted.

    Parameters
    ----------
    m : Manipulator
    rho1_sq : array_like
        :math:`c \ge 0`.

    Returns
    -------
    int or ndarray of int
    """
    c = finite_array("rho1_sq", rho1_sq)
    if np.any(c < 0):
        raise ValueError("rho1_sq must be nonnegative: a slice rho1^2 = c < 0 is outside the joint space")
    count = np.sum(bifurcation_values(m) < c[..., None], axis=-1)
    return int(count) if count.ndim == 0 else count
